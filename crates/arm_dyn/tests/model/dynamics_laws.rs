//! Laws the arm's dynamics and integrators must obey (paper eq. 1-3, section V; docs/design.md
//! section 2). Each test is named after the law it guards.

use arm_dyn::integrate::rk4::Rk4;
use arm_dyn::integrate::semi_implicit_euler::SemiImplicitEuler;
use arm_dyn::integrate::{Integrator, Scheme};
use arm_dyn::model::arm::{PhysicalParams, TwoLinkArm};
use arm_dyn::{ArmState, Mat2, Vec2};
use proptest::prelude::*;

use crate::{angles, max_abs};

/// Random valid physical arms: masses 0.1-20 kg, lengths 0.1-2 m, COM anywhere on the link
/// (strictly inside for link 2 so that `M` stays regular), inertias 0-5 kg m^2, rotor
/// inertias 0-2 kg m^2, friction 0-3 N m s.
fn physical_arm() -> impl Strategy<Value = TwoLinkArm> {
    (
        (0.1..20.0f64, 0.1..20.0f64),
        (0.1..2.0f64, 0.1..2.0f64),
        (0.0..=1.0f64, 0.05..=1.0f64),
        (0.0..5.0f64, 0.0..5.0f64),
        (0.0..2.0f64, 0.0..2.0f64),
        (0.0..3.0f64, 0.0..3.0f64),
    )
        .prop_map(|(m, l, f, i, r, fr)| {
            TwoLinkArm::from_physical(PhysicalParams {
                masses: [m.0, m.1],
                lengths: [l.0, l.1],
                com: [f.0 * l.0, f.1 * l.1],
                inertias: [i.0, i.1],
                rotor_inertias: [r.0, r.1],
                friction: [fr.0, fr.1],
                gravity: 9.81,
            })
            .expect("valid physical parameters")
        })
}

/// The paper's arm or a random physical one.
fn any_arm() -> impl Strategy<Value = TwoLinkArm> {
    prop_oneof![Just(TwoLinkArm::paper()), physical_arm()]
}

fn rates() -> impl Strategy<Value = Vec2> {
    (-5.0..5.0f64, -5.0..5.0f64).prop_map(|(a, b)| Vec2::new(a, b))
}

fn relative_close(a: Vec2, b: Vec2, rel: f64) -> bool {
    (a - b).norm() <= rel * (1.0 + a.norm().max(b.norm()))
}

proptest! {
    #[test]
    fn mass_matrix_is_symmetric_positive_definite(arm in any_arm(), q in angles()) {
        let m = arm.mass_matrix(q);
        prop_assert_eq!(m[(0, 1)], m[(1, 0)]);
        prop_assert!(m[(0, 0)] > 0.0);
        prop_assert!(m.determinant() > 0.0);
        prop_assert!(m.cholesky().is_some());
        // The closed-form inverse is the inverse.
        let id = m * arm.inverse_mass_matrix(q);
        prop_assert!(max_abs(&(id - Mat2::identity())) < 1e-12);
    }

    #[test]
    fn mdot_minus_2c_is_skew_symmetric(arm in any_arm(), q in angles(), qdot in rates()) {
        // Mdot along the trajectory direction by central finite differences of M.
        let eps = 1e-6;
        let mdot_fd = (arm.mass_matrix(q + qdot * eps) - arm.mass_matrix(q - qdot * eps)) / (2.0 * eps);
        let scale = 1.0 + max_abs(&mdot_fd);
        prop_assert!(max_abs(&(mdot_fd - arm.mass_matrix_derivative(q, qdot))) < 1e-6 * scale);
        let n = mdot_fd - arm.coriolis_matrix(q, qdot) * 2.0;
        prop_assert!(max_abs(&(n + n.transpose())) < 1e-6 * scale, "N + N^T = {}", n + n.transpose());
        // Exactly, with the analytic Mdot.
        let n = arm.mass_matrix_derivative(q, qdot) - arm.coriolis_matrix(q, qdot) * 2.0;
        prop_assert!(max_abs(&(n + n.transpose())) <= 1e-12 * scale);
        // C qdot agrees with the matrix form.
        let cq = arm.coriolis_matrix(q, qdot) * qdot;
        prop_assert!(relative_close(cq, arm.coriolis_torque(q, qdot), 1e-13));
    }

    #[test]
    fn gravity_is_gradient_of_potential_energy(arm in any_arm(), q in angles()) {
        let eps = 1e-6;
        let dp = |e: Vec2| (arm.potential_energy(q + e * eps) - arm.potential_energy(q - e * eps)) / (2.0 * eps);
        let grad = Vec2::new(dp(Vec2::x()), dp(Vec2::y()));
        let g = arm.gravity(q);
        prop_assert!((grad - g).norm() < 1e-6 * (1.0 + g.norm()), "grad P = {grad}, G = {g}");
    }

    #[test]
    fn inverse_dynamics_inverts_forward_dynamics(
        arm in any_arm(), q in angles(), qdot in rates(),
        tau in (-100.0..100.0f64, -100.0..100.0f64).prop_map(|(a, b)| Vec2::new(a, b)),
    ) {
        let arm = arm.with_friction([0.7, 0.2]).unwrap();
        let qddot = arm.forward_dynamics(q, qdot, tau);
        prop_assert!(relative_close(arm.inverse_dynamics(q, qdot, qddot), tau, 1e-12));
        let back = arm.forward_dynamics(q, qdot, arm.inverse_dynamics(q, qdot, qddot));
        prop_assert!(relative_close(back, qddot, 1e-11));
    }

    #[test]
    fn forward_dynamics_matches_a_generic_linear_solve(
        arm in any_arm(), q in angles(), qdot in rates(),
        tau in (-100.0..100.0f64, -100.0..100.0f64).prop_map(|(a, b)| Vec2::new(a, b)),
    ) {
        let rhs = tau - arm.coriolis_matrix(q, qdot) * qdot - arm.gravity(q) - arm.friction(qdot);
        let expected = arm.mass_matrix(q).lu().solve(&rhs).unwrap();
        prop_assert!(relative_close(arm.forward_dynamics(q, qdot, tau), expected, 1e-12));
    }

    #[test]
    fn energy_rate_is_power_of_torque_minus_friction(
        arm in any_arm(), q in angles(), qdot in rates(),
        tau in (-50.0..50.0f64, -50.0..50.0f64).prop_map(|(a, b)| Vec2::new(a, b)),
    ) {
        // dE/dt = qdot^T (tau - F_d qdot) along the solution: central difference of E over
        // two tiny RK4 steps, forward and backward in time.
        let arm = arm.with_friction([0.4, 0.9]).unwrap();
        let s = ArmState::new(q, qdot);
        let h = 1e-5;
        let e = |s: &ArmState| arm.total_energy(s.q, s.qdot);
        let fwd = arm.step(&Rk4, &s, tau, h);
        let bwd = arm.step(&Rk4, &s, tau, -h);
        let rate_fd = (e(&fwd) - e(&bwd)) / (2.0 * h);
        let rate = arm.energy_rate(qdot, tau);
        prop_assert!((rate_fd - rate).abs() < 1e-5 * (1.0 + rate.abs() + e(&s).abs()), "{rate_fd} vs {rate}");
    }
}

/// The paper arm swinging freely from `q = (1.0, 0.3)` (the scenarios' start) with
/// `qdot = (0.5, -1.0)`: plenty of coupling, `E0 ~ 50 J`.
fn free_swing() -> (TwoLinkArm, ArmState) {
    (
        TwoLinkArm::paper(),
        ArmState::new(Vec2::new(1.0, 0.3), Vec2::new(0.5, -1.0)),
    )
}

/// Largest relative energy deviation `max |E(t) - E0| / E0` over `steps` steps of `h` with
/// zero torque, and the final state.
fn energy_drift<I: Integrator>(
    integrator: &I,
    arm: &TwoLinkArm,
    s0: ArmState,
    h: f64,
    steps: usize,
) -> (f64, ArmState) {
    let e0 = arm.total_energy(s0.q, s0.qdot);
    let mut s = s0;
    let mut worst = 0.0f64;
    for _ in 0..steps {
        s = arm.step(integrator, &s, Vec2::zeros(), h);
        worst = worst.max((arm.total_energy(s.q, s.qdot) - e0).abs() / e0);
    }
    (worst, s)
}

/// Explicit (forward) Euler and the explicit midpoint rule (order 2), to show that the
/// energy tolerances below catch a poorer integrator.
struct ExplicitEuler;
struct Midpoint;

impl Integrator for ExplicitEuler {
    fn step<F: FnMut(&ArmState) -> Vec2>(
        &self,
        state: &ArmState,
        h: f64,
        mut accel: F,
    ) -> ArmState {
        ArmState::new(state.q + state.qdot * h, state.qdot + accel(state) * h)
    }
    fn name(&self) -> &'static str {
        "explicit_euler"
    }
    fn order(&self) -> u32 {
        1
    }
    fn stages(&self) -> u32 {
        1
    }
}

impl Integrator for Midpoint {
    fn step<F: FnMut(&ArmState) -> Vec2>(
        &self,
        state: &ArmState,
        h: f64,
        mut accel: F,
    ) -> ArmState {
        let k1 = accel(state);
        let mid = ArmState::new(
            state.q + state.qdot * (0.5 * h),
            state.qdot + k1 * (0.5 * h),
        );
        let k2 = accel(&mid);
        ArmState::new(state.q + mid.qdot * h, state.qdot + k2 * h)
    }
    fn name(&self) -> &'static str {
        "midpoint"
    }
    fn order(&self) -> u32 {
        2
    }
    fn stages(&self) -> u32 {
        2
    }
}

/// Measured (x86_64, glibc libm): max relative energy drift 2.2e-11 over 10 s at h = 1 ms
/// (paper arm, zero torque, zero friction; E0 = 45.6 J), and it stays near that over 20 s.
/// Tolerance 2e-10, a 9x margin; the second-order midpoint rule reaches 4.8e-6 and
/// explicit Euler 6.2e-2, so any scheme that is not fourth order fails it.
const RK4_ENERGY_TOL: f64 = 2e-10;

#[test]
fn rk4_conserves_energy_without_torque_or_friction() {
    let (arm, s0) = free_swing();
    let (drift, s) = energy_drift(&Rk4, &arm, s0, 1e-3, 10_000);
    println!("rk4: max relative energy drift over 10 s at h = 1 ms: {drift:e}");
    assert!(drift < RK4_ENERGY_TOL, "rk4 drift {drift:e}");
    assert!(s.is_finite());
    // The tolerance is tight enough to catch a lower-order integrator.
    let (midpoint, _) = energy_drift(&Midpoint, &arm, s0, 1e-3, 10_000);
    let (euler, _) = energy_drift(&ExplicitEuler, &arm, s0, 1e-3, 10_000);
    println!("midpoint: {midpoint:e}, explicit euler: {euler:e}");
    assert!(midpoint > 100.0 * RK4_ENERGY_TOL);
    assert!(euler > 100.0 * RK4_ENERGY_TOL);
}

/// Measured: max relative deviation 3.6e-3 over 10 s at h = 1 ms; it wanders with the
/// trajectory (7.8e-3 at worst over 100 s) but does not grow secularly, unlike explicit
/// Euler (6.2e-2 after 10 s, rising). Tolerance 1e-2 over 10 s.
#[test]
fn semi_implicit_euler_energy_stays_bounded() {
    let (arm, s0) = free_swing();
    let (worst, s) = energy_drift(&SemiImplicitEuler, &arm, s0, 1e-3, 10_000);
    println!("semi-implicit euler: max relative energy deviation over 10 s: {worst:e}");
    assert!(worst < 1e-2, "semi-implicit Euler deviation {worst:e}");
    assert!(s.is_finite());
    let (euler, _) = energy_drift(&ExplicitEuler, &arm, s0, 1e-3, 10_000);
    assert!(
        euler > 3.0 * 1e-2,
        "explicit Euler {euler:e} should be far worse"
    );
}

#[test]
fn rk4_is_fourth_order() {
    // Error after 1 s against a fine-step reference; halving h divides it by ~16.
    let (arm, s0) = free_swing();
    let tau = Vec2::new(3.0, -1.0);
    let run = |h: f64| {
        let n = (1.0 / h).round() as usize;
        (0..n).fold(s0, |s, _| arm.step(&Rk4, &s, tau, h))
    };
    let reference = run(1.0 / 16_000.0);
    let err = |h: f64| {
        let s = run(h);
        ((s.q - reference.q).norm().powi(2) + (s.qdot - reference.qdot).norm().powi(2)).sqrt()
    };
    let (e1, e2) = (err(1.0 / 250.0), err(1.0 / 500.0));
    let ratio = e1 / e2;
    println!("rk4 error ratio for h/2: {ratio}");
    assert!(
        (12.0..20.0).contains(&ratio),
        "ratio {ratio}, errors {e1:e} {e2:e}"
    );
}

#[test]
fn semi_implicit_euler_is_first_order() {
    let (arm, s0) = free_swing();
    let tau = Vec2::new(3.0, -1.0);
    let run = |integrator: &dyn Fn(&ArmState, f64) -> ArmState, h: f64| {
        let n = (1.0 / h).round() as usize;
        (0..n).fold(s0, |s, _| integrator(&s, h))
    };
    let rk4 = |s: &ArmState, h: f64| arm.step(&Rk4, s, tau, h);
    let sie = |s: &ArmState, h: f64| arm.step(&SemiImplicitEuler, s, tau, h);
    let reference = run(&rk4, 1e-4);
    let err = |h: f64| (run(&sie, h).q - reference.q).norm();
    let ratio = err(1e-3) / err(5e-4);
    assert!((1.7..2.3).contains(&ratio), "ratio {ratio}");
}

#[test]
fn scheme_dispatches_to_the_same_integrators() {
    let (arm, s0) = free_swing();
    let tau = Vec2::new(1.0, 2.0);
    assert_eq!(
        arm.step(&Scheme::Rk4, &s0, tau, 1e-3),
        arm.step(&Rk4, &s0, tau, 1e-3)
    );
    assert_eq!(
        arm.step(&Scheme::SemiImplicitEuler, &s0, tau, 1e-3),
        arm.step(&SemiImplicitEuler, &s0, tau, 1e-3)
    );
    for scheme in Scheme::ALL {
        assert_eq!(scheme.name().parse::<Scheme>(), Ok(scheme));
    }
    assert!("euler".parse::<Scheme>().is_err());
    assert_eq!((Rk4.order(), Rk4.stages()), (4, 4));
    assert_eq!(
        (SemiImplicitEuler.order(), SemiImplicitEuler.stages()),
        (1, 1)
    );
}

#[test]
fn friction_dissipates_energy() {
    let arm = TwoLinkArm::paper().with_friction([0.5, 0.3]).unwrap();
    let mut s = ArmState::new(Vec2::new(1.0, 0.3), Vec2::new(0.5, -1.0));
    let e0 = arm.total_energy(s.q, s.qdot);
    let mut e_prev = e0;
    for _ in 0..10_000 {
        s = arm.step(&Rk4, &s, Vec2::zeros(), 1e-3);
        let e = arm.total_energy(s.q, s.qdot);
        // Never rises (beyond round-off, 1e-12 E0 per step).
        assert!(e <= e_prev + 1e-12 * e0, "energy rose from {e_prev} to {e}");
        e_prev = e;
    }
    assert!(
        e_prev < 0.5 * e0,
        "10 s of friction left {e_prev} of {e0} J"
    );
    assert!(arm.energy_rate(s.qdot, Vec2::zeros()) <= 0.0);
}

#[test]
fn hanging_arm_at_rest_stays_at_rest() {
    let arm = TwoLinkArm::paper();
    assert_eq!(arm.gravity(Vec2::zeros()), Vec2::zeros());
    assert_eq!(arm.potential_energy(Vec2::zeros()), 0.0);
    assert_eq!(
        arm.forward_dynamics(Vec2::zeros(), Vec2::zeros(), Vec2::zeros()),
        Vec2::zeros()
    );
    // Holding torque G(q) keeps any configuration still (the gravity compensation of eq. 14, 17).
    let q = Vec2::new(1.0, 0.3);
    assert!(
        arm.forward_dynamics(q, Vec2::zeros(), arm.gravity(q))
            .norm()
            < 1e-14
    );
}

#[test]
fn torque_limits_saturate() {
    let free = TwoLinkArm::paper();
    let tau = Vec2::new(30.0, -12.0);
    assert_eq!(free.saturate(tau), tau);
    assert!(free.within_torque_limits(tau));

    let limited = free.with_torque_limits([10.0, 5.0]).unwrap();
    assert_eq!(limited.torque_limits(), Some([10.0, 5.0]));
    assert_eq!(limited.saturate(tau), Vec2::new(10.0, -5.0));
    assert_eq!(limited.saturate(-tau), Vec2::new(-10.0, 5.0));
    assert_eq!(limited.saturate(Vec2::new(3.0, -4.0)), Vec2::new(3.0, -4.0));
    assert!(!limited.within_torque_limits(tau));
    assert!(limited.within_torque_limits(limited.saturate(tau)));

    // An infinite limit leaves that joint free.
    let one = free.with_torque_limits([f64::INFINITY, 5.0]).unwrap();
    assert_eq!(one.saturate(tau), Vec2::new(30.0, -5.0));
    assert_eq!(limited.without_torque_limits().saturate(tau), tau);
}

/// Parameters of a rigid arm (no rotor inertia) matching every paper coefficient a rigid
/// arm can match: `a2 = m2 l1 lc2 = 1.01`, `b2 = m2 lc2 = 1.13`, `b1 = m1 lc1 + m2 l1 = 8.1`,
/// `a1 = 9.77`, `a4 = I2 + m2 lc2^2 = 1.12`. Then `a3 = a4 = 1.12`, not the paper's 1.26.
fn rigid_paper_like() -> PhysicalParams {
    let l1 = 1.01 / 1.13;
    let (l2, lc2) = (0.9, 0.45);
    let m2 = 1.13 / lc2;
    let i2 = 1.12 - m2 * lc2 * lc2;
    let lc1 = 0.5 * l1;
    let m1 = (8.1 - m2 * l1) / lc1;
    let i1 = 9.77 - (m1 * lc1 * lc1 + i2 + m2 * (l1 * l1 + lc2 * lc2));
    assert!(
        m1 > 0.0 && i1 >= 0.0 && i2 >= 0.0,
        "m1 {m1} I1 {i1} I2 {i2}"
    );
    PhysicalParams {
        masses: [m1, m2],
        lengths: [l1, l2],
        com: [lc1, lc2],
        inertias: [i1, i2],
        rotor_inertias: [0.0, 0.0],
        friction: [0.0, 0.0],
        gravity: 9.81,
    }
}

#[test]
fn physical_constructor_reproduces_paper_c_and_g_exactly_and_m_up_to_rotor_term() {
    let paper = TwoLinkArm::paper();
    let rigid = TwoLinkArm::from_physical(rigid_paper_like()).unwrap();
    let (p, r) = (paper.coefficients(), rigid.coefficients());
    for (name, a, b) in [
        ("a1", p.a1, r.a1),
        ("a2", p.a2, r.a2),
        ("a4", p.a4, r.a4),
        ("b1", p.b1, r.b1),
        ("b2", p.b2, r.b2),
    ] {
        assert!((a - b).abs() < 1e-12, "{name}: paper {a}, physical {b}");
    }
    assert!((rigid.l1() - paper.l1()).abs() < 1e-15);
    // The only entry a rigid arm with diagonal rotor inertias cannot reproduce:
    // M12 = a3 + a2 cos q2 with a3 <= a4 = 1.12, the paper's a3 is 1.26 (0.14 more).
    assert!((p.a3 - r.a3 - 0.14).abs() < 1e-12);
    for k in 0..50 {
        let t = k as f64 * 0.37;
        let q = Vec2::new(3.0 * t.sin(), 2.5 * (1.3 * t).cos());
        let qdot = Vec2::new(2.0 * (0.7 * t).cos(), -1.5 * t.sin());
        let dc = rigid.coriolis_matrix(q, qdot) - paper.coriolis_matrix(q, qdot);
        assert!(max_abs(&dc) < 1e-12, "C differs by {dc}");
        assert!((rigid.gravity(q) - paper.gravity(q)).norm() < 1e-12);
        let dm = paper.mass_matrix(q) - rigid.mass_matrix(q);
        assert!(
            dm[(0, 0)].abs() < 1e-12 && dm[(1, 1)].abs() < 1e-12,
            "diagonal differs: {dm}"
        );
        assert!(
            (dm[(0, 1)] - 0.14).abs() < 1e-12 && (dm[(1, 0)] - 0.14).abs() < 1e-12,
            "M12: {dm}"
        );
    }
}

#[test]
fn rotor_inertias_add_to_the_diagonal_only() {
    let base = rigid_paper_like();
    let with_rotors = PhysicalParams {
        rotor_inertias: [0.3, 0.2],
        ..base
    };
    let (a, b) = (
        TwoLinkArm::from_physical(base).unwrap(),
        TwoLinkArm::from_physical(with_rotors).unwrap(),
    );
    let q = Vec2::new(0.4, -1.1);
    let dm = b.mass_matrix(q) - a.mass_matrix(q);
    assert!(
        max_abs(&(dm - Mat2::new(0.3, 0.0, 0.0, 0.2))) < 1e-14,
        "{dm}"
    );
}

proptest! {
    /// The Euler-Lagrange coefficients against the energies computed directly from the
    /// links' centre-of-mass motion: K = sum 1/2 m |v_c|^2 + 1/2 I w^2 (+ rotors),
    /// P = sum m g y_c (relative to hanging down).
    #[test]
    fn physical_energies_match_link_com_kinematics(
        m in (0.1..20.0f64, 0.1..20.0f64), l in (0.1..2.0f64, 0.1..2.0f64),
        f in (0.0..=1.0f64, 0.05..=1.0f64), i in (0.0..5.0f64, 0.0..5.0f64),
        r in (0.0..2.0f64, 0.0..2.0f64), q in angles(), qdot in rates(),
    ) {
        let p = PhysicalParams {
            masses: [m.0, m.1], lengths: [l.0, l.1], com: [f.0 * l.0, f.1 * l.1],
            inertias: [i.0, i.1], rotor_inertias: [r.0, r.1], friction: [0.0; 2], gravity: 9.81,
        };
        let arm = TwoLinkArm::from_physical(p).unwrap();
        let (lc1, lc2, l1) = (p.com[0], p.com[1], p.lengths[0]);
        let (q1, q12) = (q.x, q.x + q.y);
        let (w1, w12) = (qdot.x, qdot.x + qdot.y);
        let v1 = Vec2::new(lc1 * q1.cos(), lc1 * q1.sin()) * w1;
        let v2 = Vec2::new(l1 * q1.cos(), l1 * q1.sin()) * w1 + Vec2::new(lc2 * q12.cos(), lc2 * q12.sin()) * w12;
        let k = 0.5 * (m.0 * v1.norm_squared() + m.1 * v2.norm_squared() + i.0 * w1 * w1 + i.1 * w12 * w12)
            + 0.5 * (r.0 * qdot.x * qdot.x + r.1 * qdot.y * qdot.y);
        let y1 = -lc1 * q1.cos();
        let y2 = -l1 * q1.cos() - lc2 * q12.cos();
        let pe = 9.81 * (m.0 * (y1 + lc1) + m.1 * (y2 + l1 + lc2));
        prop_assert!((arm.kinetic_energy(q, qdot) - k).abs() < 1e-10 * (1.0 + k));
        prop_assert!((arm.potential_energy(q) - pe).abs() < 1e-10 * (1.0 + pe.abs()));
    }
}
