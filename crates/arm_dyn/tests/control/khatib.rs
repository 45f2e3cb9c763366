//! Laws Khatib's FIRAS controller with a quadratic goal well must obey (eq. 16 with
//! Khatib's potential). Each test is named after the law it guards.

use arm_dyn::control::khatib::{Khatib, KhatibGains};
use arm_dyn::control::pd_gravity::{PdGains, PdGravity};
use arm_dyn::control::{ControlInput, Controller};
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::geometry::proximity::{sense, Proximity};
use arm_dyn::model::arm::{TwoLinkArm, PAPER_KD};
use arm_dyn::model::kinematics::Link;
use arm_dyn::Trig;
use arm_dyn::{ArmError, ArmState, Point, Vec2};

use crate::tick;

/// Obstacles around the arm's reach (~1.8 m): disks and boxes, one rotated.
fn scene() -> Vec<Obstacle> {
    vec![
        Obstacle::disk(Point::new(0.9, -1.0), 0.15).unwrap(),
        Obstacle::disk(Point::new(-1.3, 0.25), 0.15).unwrap(),
        Obstacle::boxed(Point::new(0.2, -1.75), Vec2::new(0.25, 0.08), 0.0).unwrap(),
        Obstacle::boxed(Point::new(-0.8, -1.1), Vec2::new(0.12, 0.1), 0.5).unwrap(),
        Obstacle::disk(Point::new(1.2, 0.6), 0.2).unwrap(),
    ]
}

/// A deterministic stream of numbers in [0, 1) (64-bit LCG).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn khatib_repulsion_matches_finite_difference_of_its_potential() {
    // Without gravity and at rest, T = -K_p (q - q_d) + sum J^T F = -grad j_art.
    let arm = TwoLinkArm::paper().with_gravity(0.0).unwrap();
    let c = Khatib::new(arm, KhatibGains::defaults()).unwrap();
    let g = *c.gains();
    let obstacles = scene();
    let goal = Vec2::new(-1.0, 0.3);
    let potential = |q: Vec2| {
        let (out, prox) = tick(&c, &arm, ArmState::at_rest(q), goal, &obstacles, 0.0);
        (out.observation.potential.unwrap(), prox)
    };
    let h = 1e-6;
    let mut rng = Lcg(7);
    let (mut checked, mut guarded) = (0, 0);
    for _ in 0..20_000 {
        let q = Vec2::new(-3.2 + 6.4 * rng.next(), -3.0 + 6.0 * rng.next());
        let (out, prox) = tick(&c, &arm, ArmState::at_rest(q), goal, &obstacles, 0.0);
        let rhos: Vec<f64> = prox
            .links
            .iter()
            .flatten()
            .map(|l| l.separation.signed_distance())
            .collect();
        // Repulsion active somewhere, no contact (the penetration branch is not smooth in q).
        if !rhos.iter().any(|&r| r < g.rho0) || rhos.iter().any(|&r| r <= 1e-4) {
            continue;
        }
        let mut grad = Vec2::zeros();
        let mut switched = false;
        for j in 0..2 {
            let mut dq = Vec2::zeros();
            dq[j] = h;
            let (up, pu) = potential(q + dq);
            let (down, pd) = potential(q - dq);
            let same = |a: &Proximity| {
                a.links
                    .iter()
                    .zip(prox.links.iter())
                    .all(|(x, y)| x.map(|x| x.obstacle) == y.map(|y| y.obstacle))
            };
            switched |= !same(&pu) || !same(&pd);
            grad[j] = (up - down) / (2.0 * h);
        }
        if switched {
            continue;
        }
        checked += 1;
        if rhos.iter().any(|&r| r < g.rho_min) {
            guarded += 1;
        }
        for j in 0..2 {
            let tol = 1e-5 * (1.0 + out.tau[j].abs());
            assert!(
                (out.tau[j] + grad[j]).abs() <= tol,
                "q = {q:?}, rho = {rhos:?}: tau = {:?}, -grad = {:?}",
                out.tau,
                -grad
            );
        }
    }
    assert!(checked > 200, "only {checked} configurations checked");
    assert!(guarded > 5, "only {guarded} configurations inside rho_min");
}

#[test]
fn khatib_force_vanishes_beyond_rho0() {
    let arm = TwoLinkArm::paper();
    let g = KhatibGains::defaults();
    let c = Khatib::new(arm, g).unwrap();
    let pd = PdGravity::new(arm, PdGains { kp: g.kp, kd: g.kd }).unwrap();
    let q = Vec2::new(0.6, 0.3);
    let state = ArmState::new(q, Vec2::new(0.2, -0.4));
    let goal = Vec2::new(-1.0, 0.3);
    // A disk whose gap to the nearer link is exactly rho0, and farther ones.
    let tip = arm.tip(q);
    for extra in [0.0, 1e-9, 0.01, 0.3, 2.0] {
        let obstacle = Obstacle::disk(
            tip + Vec2::new(0.0, -(arm.radius() + g.rho0 + extra + 0.1)),
            0.1,
        )
        .unwrap();
        let (out, prox) = tick(&c, &arm, state, goal, std::slice::from_ref(&obstacle), 0.0);
        let nearest = prox
            .links
            .iter()
            .flatten()
            .map(|l| l.separation.distance)
            .fold(f64::INFINITY, f64::min);
        assert!(nearest >= g.rho0 - 1e-12, "{nearest}");
        if nearest < g.rho0 {
            continue; // rounding put it just inside
        }
        let (pd_out, _) = tick(&pd, &arm, state, goal, std::slice::from_ref(&obstacle), 0.0);
        assert_eq!(
            out.tau, pd_out.tau,
            "beyond rho0 the law is PD plus gravity"
        );
        assert_eq!(out.observation.potential, Some(c.goal_potential(q, goal)));
        assert_eq!(
            out.observation.d[1],
            prox.links[1].unwrap().separation.distance
        );
    }
    // Continuous at rho0: F and U vanish there, from below too.
    assert_eq!(c.force_magnitude(g.rho0), 0.0);
    assert_eq!(c.repulsive_potential(g.rho0), 0.0);
    assert!(c.force_magnitude(g.rho0 * (1.0 - 1e-9)) < 1e-4);
    assert!(c.repulsive_potential(g.rho0 * (1.0 - 1e-9)) < 1e-12);
    assert_eq!(c.force_magnitude(f64::INFINITY), 0.0);
}

#[test]
fn khatib_force_is_bounded_monotone_and_the_potential_slope() {
    let c = Khatib::paper();
    let g = *c.gains();
    let f_max = g.eta * (1.0 / g.rho_min - 1.0 / g.rho0) / (g.rho_min * g.rho_min);
    let mut last = f64::INFINITY;
    let h = 1e-7;
    for k in 0..=400 {
        let rho = -0.1 + k as f64 * 0.001; // -0.1 (inside) .. 0.3 (beyond rho0)
        let f = c.force_magnitude(rho);
        assert!(
            f <= f_max * (1.0 + 1e-12) && f >= 0.0 && f <= last,
            "rho {rho}: {f}"
        );
        last = f;
        if rho <= g.rho_min {
            assert_eq!(f, f_max, "guard at rho {rho}");
        }
        // -dU/drho = F (C1 potential, linear continuation below rho_min).
        let slope = (c.repulsive_potential(rho + h) - c.repulsive_potential(rho - h)) / (2.0 * h);
        assert!(
            (slope + f).abs() <= 1e-4 * (1.0 + f),
            "rho {rho}: dU = {slope}, F = {f}"
        );
    }
}

#[test]
fn khatib_repulsion_is_jacobian_transpose_of_force_pointing_away() {
    let arm = TwoLinkArm::paper();
    let c = Khatib::paper();
    let obstacles = scene();
    let mut rng = Lcg(11);
    let mut seen = [0usize; 2];
    for _ in 0..5000 {
        let q = Vec2::new(-3.2 + 6.4 * rng.next(), -3.0 + 6.0 * rng.next());
        let segments = arm.link_segments(q);
        let prox = sense(&segments, arm.radius(), &obstacles, 0.0, f64::INFINITY);
        for link in Link::ALL {
            let Some(lp) = prox.links[link.index()] else {
                continue;
            };
            let r = c.repulsion(&segments, link, &lp);
            let j = arm.attached_point_jacobian(q, link, lp.separation.point_on_link);
            let want = j.transpose() * r.force;
            assert!(
                (r.torque - want).norm() <= 1e-9 * (1.0 + want.norm()),
                "{:?} vs {want:?}",
                r.torque
            );
            assert!(
                (r.force.norm() - c.force_magnitude(lp.separation.signed_distance())).abs()
                    <= 1e-9 * (1.0 + r.force.norm())
            );
            if r.force.norm() > 0.0 {
                seen[link.index()] += 1;
                // From the obstacle toward the link.
                assert!(r.force.dot(&lp.separation.normal) < 0.0);
            }
        }
    }
    assert!(seen[0] > 20 && seen[1] > 20, "{seen:?}");
    // Penetration: the guarded maximum force, straight out.
    let q = Vec2::new(0.6, 0.3);
    let inside = Obstacle::disk(arm.tip(q) + Vec2::new(0.03, 0.0), 0.1).unwrap();
    let segments = arm.link_segments(q);
    let prox = sense(
        &segments,
        arm.radius(),
        std::slice::from_ref(&inside),
        0.0,
        f64::INFINITY,
    );
    let lp = prox.links[1].unwrap();
    assert!(lp.separation.penetration > 0.0);
    let r = c.repulsion(&segments, Link::Second, &lp);
    assert_eq!(r.force.norm(), c.force_magnitude(c.gains().rho_min));
    assert!(r.torque.iter().all(|t| t.is_finite()));
}

#[test]
fn khatib_defaults_validation_and_observation() {
    let g = KhatibGains::defaults();
    assert_eq!(KhatibGains::default(), g);
    assert_eq!(g.kd, PAPER_KD);
    assert_eq!(g.kp, PdGains::paper_defaults().kp);
    let c = Khatib::paper();
    assert_eq!(c.name(), "khatib");
    assert_eq!(c.gains(), &g);
    assert_eq!(c.arm(), &TwoLinkArm::paper());
    let arm = TwoLinkArm::paper();
    let name = |g: KhatibGains| match Khatib::new(arm, g) {
        Err(ArmError::NonFinite { name, .. })
        | Err(ArmError::NotPositive { name, .. })
        | Err(ArmError::Negative { name, .. })
        | Err(ArmError::OutOfRange { name, .. }) => name,
        other => panic!("expected an error, got {other:?}"),
    };
    assert_eq!(
        name(KhatibGains {
            kp: [1.0, -1.0],
            ..g
        }),
        "kp[1]"
    );
    assert_eq!(
        name(KhatibGains {
            kd: [f64::NAN, 1.0],
            ..g
        }),
        "kd[0]"
    );
    assert_eq!(name(KhatibGains { eta: -1.0, ..g }), "eta");
    assert_eq!(name(KhatibGains { rho_min: 0.0, ..g }), "rho_min");
    assert_eq!(name(KhatibGains { rho0: 0.01, ..g }), "rho0");
    assert_eq!(
        name(KhatibGains {
            rho0: f64::INFINITY,
            ..g
        }),
        "rho0"
    );
    // Observation: e = q_d - q, per-joint clearances, j_art.
    let q = Vec2::new(0.6, 0.3);
    let goal = Vec2::new(-1.0, 0.3);
    let near_tip = Obstacle::disk(arm.tip(q) + Vec2::new(0.0, -0.25), 0.1).unwrap();
    let (out, prox) = tick(
        &c,
        &arm,
        ArmState::at_rest(q),
        goal,
        std::slice::from_ref(&near_tip),
        0.0,
    );
    assert_eq!(out.observation.e, goal - q);
    let d2 = prox.links[1].unwrap().separation.distance;
    let d1 = prox.links[0].unwrap().separation.distance.min(d2);
    assert_eq!(out.observation.d, [d1, d2]);
    let j = c.goal_potential(q, goal)
        + prox
            .links
            .iter()
            .flatten()
            .map(|l| c.repulsive_potential(l.separation.signed_distance()))
            .sum::<f64>();
    assert!((out.observation.potential.unwrap() - j).abs() < 1e-12);
    // Non-finite state: non-finite torque, no panic.
    let segments = arm.link_segments(q);
    let out = c.torque(
        &mut (),
        &ControlInput {
            t: 0.0,
            state: ArmState::new(Vec2::new(f64::NAN, 0.3), Vec2::zeros()),
            goal,
            trig: Trig::new(Vec2::new(f64::NAN, 0.3)),
            segments,
            proximity: &prox,
        },
    );
    assert!(out.tau.iter().any(|v| !v.is_finite()));
}
