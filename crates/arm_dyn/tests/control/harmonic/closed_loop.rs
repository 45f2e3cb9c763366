//! Closed-loop laws of the harmonic-potential controller (eq. 16) on docs/design.md section 5's
//! static scenes: paper arm, RK4, h = 1 ms, torque held over each tick (zero-order hold,
//! as a 1 kHz digital controller applies it).
//!
//! # The tolerance on V
//!
//! Appendix B: along exact solutions of (2) under (16), with `F_d = 0` (paper preset) and
//! `V = j_art(q) + qdot^T M qdot / 2`, `Vdot = -qdot^T K_D qdot <= 0`. With the torque held
//! at its tick-start value `tau_k`, and `tau(q, qdot)` the continuous law:
//!
//! ```text
//! Vdot = qdot^T (tau_k - tau(q, qdot)) - qdot^T K_D qdot
//! dV   = -h w^T K_D w - (h^2 / 2) a^T K_D w + (h^2 / 2) w^T (H_j - dG/dq) w + O(h^3)
//! ```
//!
//! over one tick, with `w = qdot_k`, `a = qddot_k`. The last term is dominated by the
//! first (`h |H| / 2 << K_D`); the middle one can win only when `|w| <~ h |a|`, and its
//! maximum over `w` is `K_D,max h^3 |a|^2 / 16`. So a tick may raise V by at most
//! `tol_k = 2 K_D,max h^3 max(|a_k|, |a_k+1|)^2 / 16` (factor 2: safety for the neglected
//! terms), plus the rounding floor of evaluating j_art (~250 panel terms of a few J,
//! ~1e-13 J), taken as 1e-12 J. RK4's own local error is O(h^5) and far below both.
//! The measured rises are reported next to this bound.

use arm_dyn::control::harmonic::cspace::arm_clearance;
use arm_dyn::control::harmonic::{HarmonicController, HarmonicParams};
use arm_dyn::control::{ControlInput, Controller};
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::geometry::proximity::sense;
use arm_dyn::integrate::rk4::Rk4;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::scenario::paper::PaperCase;
use arm_dyn::Trig;
use arm_dyn::{ArmState, Vec2};

use crate::common::{paper_obstacles, PAPER_GOAL, PAPER_START};

const H: f64 = 1e-3;
const ROUNDING_FLOOR: f64 = 1e-12;

#[derive(Debug)]
struct Run {
    /// Largest V(t_k+1) - V(t_k) (J).
    v_max_rise: f64,
    /// Largest rise over its bound tol_k.
    v_rise_over_bound: f64,
    /// V(0) and V(T) (J).
    v0: f64,
    v_end: f64,
    /// Trapezoidal integral of qdot^T K_D qdot (J).
    dissipated: f64,
    /// First time after which |q - q_d| < 0.05 rad for good (s).
    reached_at: Option<f64>,
    final_error: f64,
    /// Smallest arm clearance over the run (m).
    min_clearance: f64,
    /// Joint-space path length until `reached_at`, and in total (rad).
    path_to_goal: f64,
    path_total: f64,
}

fn simulate(ctrl: &HarmonicController, obstacles: &[Obstacle], t_end: f64, h: f64) -> Run {
    let arm = *ctrl.arm();
    let kd = ctrl.params().kd;
    let kd_max = kd[0].max(kd[1]);
    let kd = Vec2::new(kd[0], kd[1]);
    let mut state = ArmState::at_rest(PAPER_START);
    let mut v = ctrl.lyapunov(&state);
    let v0 = v;
    let mut run = Run {
        v_max_rise: f64::NEG_INFINITY,
        v_rise_over_bound: f64::NEG_INFINITY,
        v0,
        v_end: v0,
        dissipated: 0.0,
        reached_at: None,
        final_error: 0.0,
        min_clearance: arm_clearance(&arm, obstacles, 0.0, state.q),
        path_to_goal: 0.0,
        path_total: 0.0,
    };
    let mut path_at_reach = None;
    let steps = (t_end / h).round() as usize;
    for k in 0..steps {
        let t = k as f64 * h;
        let segments = arm.link_segments(state.q);
        let proximity = sense(&segments, arm.radius(), obstacles, t, f64::INFINITY);
        let input = ControlInput {
            t,
            state,
            goal: PAPER_GOAL,
            trig: Trig::new(state.q),
            segments,
            proximity: &proximity,
        };
        let tau = ctrl.torque(&mut (), &input).tau;
        let a_k = arm.forward_dynamics(state.q, state.qdot, tau).norm();
        let next = arm.step(&Rk4, &state, tau, h);
        let a_k1 = arm.forward_dynamics(next.q, next.qdot, tau).norm();
        let p = |w: Vec2| w.dot(&kd.component_mul(&w));
        run.dissipated += 0.5 * h * (p(state.qdot) + p(next.qdot));
        run.path_total += (next.q - state.q).norm();
        state = next;

        let v_next = ctrl.lyapunov(&state);
        let tol = 2.0 * kd_max * h.powi(3) * a_k.max(a_k1).powi(2) / 16.0 + ROUNDING_FLOOR;
        run.v_max_rise = run.v_max_rise.max(v_next - v);
        run.v_rise_over_bound = run.v_rise_over_bound.max((v_next - v) / tol);
        v = v_next;

        run.min_clearance = run
            .min_clearance
            .min(arm_clearance(&arm, obstacles, t + h, state.q));
        if (PAPER_GOAL - state.q).norm() < 0.05 {
            if run.reached_at.is_none() {
                run.reached_at = Some(t + h);
                path_at_reach = Some(run.path_total);
            }
        } else {
            run.reached_at = None;
            path_at_reach = None;
        }
    }
    run.v_end = v;
    run.final_error = (PAPER_GOAL - state.q).norm();
    run.path_to_goal = path_at_reach.unwrap_or(f64::NAN);
    run
}

/// Appendix B on static scenes: V = j_art + qdot^T M qdot / 2 never rises (within the
/// zero-order-hold bound of the module docs), V(0) - V(T) equals the energy K_D
/// dissipated, and (the outcome docs/design.md section 5 asks for) the arm reaches the goal
/// within 0.05 rad without touching an obstacle.
#[test]
fn lyapunov_v_never_rises_on_static_scenes() {
    let arm = TwoLinkArm::paper();
    for case in [PaperCase::Case1a, PaperCase::Case1b] {
        let name = case.name();
        let obstacles = paper_obstacles(case);
        let t0 = std::time::Instant::now();
        let ctrl = HarmonicController::new(arm, &obstacles, PAPER_GOAL, HarmonicParams::default())
            .unwrap();
        let build = t0.elapsed();
        let r = simulate(&ctrl, &obstacles, 30.0, H);
        println!(
            "case {name}: build {build:.1?}, {} panels; reached at {:?} s, final error {:.1e} rad, \
             min clearance {:.3} m (contour level {}), path {:.2} rad to the goal ({:.2} in total); \
             V {:.3} -> {:.2e} J, dissipated {:.4} J; max V rise {:.2e} J = {:.2e} of its bound",
            ctrl.source_panels().len(),
            r.reached_at,
            r.final_error,
            r.min_clearance,
            ctrl.params().contour_level,
            r.path_to_goal,
            r.path_total,
            r.v0,
            r.v_end,
            r.dissipated,
            r.v_max_rise,
            r.v_rise_over_bound,
        );
        assert!(r.v_rise_over_bound <= 1.0, "case {name}: {r:?}");
        // V(0) - V(T) = int qdot^T K_D qdot dt up to the zero-order hold's O(h) share
        // (G and grad j_art evaluated at the tick start): halving h halves the mismatch.
        let balance = (r.v0 - r.v_end - r.dissipated).abs();
        let half = simulate(&ctrl, &obstacles, 30.0, H / 2.0);
        let balance_half = (half.v0 - half.v_end - half.dissipated).abs();
        println!("case {name}: energy balance mismatch {balance:.2e} J at h, {balance_half:.2e} J at h/2");
        assert!(
            balance <= 5e-3 * r.v0,
            "case {name}: energy balance off by {balance} J"
        );
        assert!(
            balance_half <= 0.6 * balance,
            "case {name}: mismatch not O(h): {balance} -> {balance_half}"
        );
        assert!(
            half.v_rise_over_bound <= 1.0,
            "case {name} at h/2: {half:?}"
        );
        assert!(
            r.reached_at.is_some(),
            "case {name}: goal not reached: {r:?}"
        );
        assert!(r.min_clearance > 0.0, "case {name}: collision: {r:?}");
    }
}

/// docs/design.md section 5's qualitative contrast: in 1a the arm folds its elbow and goes the long
/// way round, in 1b it goes (nearly) straight; the path to the goal is longer in 1a.
#[test]
fn case_1a_path_is_longer_than_case_1b() {
    let arm = TwoLinkArm::paper();
    let run = |case| {
        let obstacles = paper_obstacles(case);
        let c = HarmonicController::new(arm, &obstacles, PAPER_GOAL, HarmonicParams::default())
            .unwrap();
        simulate(&c, &obstacles, 30.0, H)
    };
    let (a, b) = (run(PaperCase::Case1a), run(PaperCase::Case1b));
    assert!(
        a.path_to_goal > b.path_to_goal + 0.3,
        "1a {} vs 1b {}",
        a.path_to_goal,
        b.path_to_goal
    );
}

/// A limit, not a success: the field is finite at the C-obstacle boundary (a streamline,
/// not a barrier), so with a strong sink the arm's inertia carries it across the panel
/// contour into the clearance margin. There grad j_art jumps (the panels' normal
/// derivative jumps by 2 pi lambda), the held torque is briefly wrong by that jump, and V
/// rises by far more than the smooth-case bound. The default sink strength (4 J) keeps
/// clear of this; 8 J does not.
#[test]
fn limit_a_strong_sink_cuts_into_the_margin_and_v_rises() {
    let arm = TwoLinkArm::paper();
    let obstacles = paper_obstacles(PaperCase::Case1b);
    let params = HarmonicParams {
        sink_strength: 8.0,
        ..HarmonicParams::default()
    };
    let ctrl = HarmonicController::new(arm, &obstacles, PAPER_GOAL, params).unwrap();
    let r = simulate(&ctrl, &obstacles, 30.0, H);
    println!("limit (1b, c_g = 8 J): {r:?}");
    assert!(r.min_clearance < params.contour_level, "{r:?}");
    assert!(r.v_rise_over_bound > 100.0, "{r:?}");
}

/// The torque is eq. (16) for the goal the controller was built for, whatever
/// `ControlInput::goal` says, and the observation reports e = q_d - q, no sensed
/// distance and j_art(q).
#[test]
fn torque_is_eq_16_for_its_own_goal() {
    let arm = TwoLinkArm::paper();
    let obstacles = paper_obstacles(PaperCase::Case1a);
    let ctrl =
        HarmonicController::new(arm, &obstacles, PAPER_GOAL, HarmonicParams::default()).unwrap();
    let state = ArmState::new(Vec2::new(0.4, 0.9), Vec2::new(-0.3, 0.2));
    let segments = arm.link_segments(state.q);
    let proximity = sense(&segments, arm.radius(), &obstacles, 0.0, f64::INFINITY);
    let mk = |goal| ControlInput {
        t: 0.0,
        state,
        goal,
        trig: Trig::new(state.q),
        segments,
        proximity: &proximity,
    };
    let out = ctrl.torque(&mut (), &mk(PAPER_GOAL));
    let expected = arm.gravity(state.q)
        - ctrl.gradient(state.q)
        - Vec2::new(8.0 * state.qdot.x, 15.0 * state.qdot.y);
    assert!((out.tau - expected).norm() < 1e-12);
    assert_eq!(out.observation.e, PAPER_GOAL - state.q);
    assert_eq!(out.observation.d, [f64::INFINITY; 2]);
    assert_eq!(out.observation.potential, Some(ctrl.potential(state.q)));
    let other = ctrl.torque(&mut (), &mk(Vec2::new(0.5, -0.5)));
    assert_eq!(other, out);
    assert_eq!(ctrl.goal(), PAPER_GOAL);
    assert_eq!(ctrl.name(), "harmonic");
    // A rebuilt controller for the same static scene is the same field.
    let again = ctrl.rebuilt_at(&obstacles, 3.0).unwrap();
    assert_eq!(again.torque(&mut (), &mk(PAPER_GOAL)), out);
}
