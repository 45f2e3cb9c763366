//! What the contact checks cannot follow is reported, never passed off as collision-free
//! (issue 17 items 8 and 9): a substep whose travel bound exceeds
//! [`MAX_SWEEP_CHECKS`] capsule radii stops the run as `TooFast` at the last checked
//! instant; a run that diverges ends on its last finite state with a finite record.

use arm_dyn::scenario::Scenario;
use arm_dyn::sim::config::MAX_SWEEP_CHECKS;
use arm_dyn::sim::outcome::StopReason;

/// A free arm (no torque but gravity compensation off: `kp = 0`, default damping) spun at
/// `w` rad/s about joint 1, a small disk on link 1's circle, one tick.
fn spinning(w: f64, duration: f64) -> Scenario {
    Scenario::from_toml_str(&format!(
        r#"
name = "spinning"
[controller]
kind = "pd_gravity"
kp = [0.0, 0.0]
[start]
q = [0.0, 0.0]
qdot = [{w:e}, 0.0]
[goal]
q = [0.0, 0.0]
[sim]
duration = {duration:e}
detect_self_collision = false
[[obstacles]]
shape = "disk"
center = [0.0, 0.5]
radius = 0.02
"#
    ))
    .unwrap()
}

#[test]
fn an_arm_faster_than_the_checks_can_follow_stops_as_too_fast_not_collision_free() {
    // 6.45e6 rad/s: the arm turns about 1,000 times per 1 ms substep through a disk on
    // link 1's circle. With the checks capped at 1,024 and aliased to nearly the same angle,
    // the run used to end at its time limit with no collision logged.
    let r = spinning(6_451_973.244_147_157, 0.001).run().unwrap();
    let m = &r.metrics;
    match m.stop_reason {
        StopReason::TooFast { time, travel } => {
            assert_eq!(time, 0.0);
            assert!(travel > MAX_SWEEP_CHECKS as f64 * 0.05, "{travel}");
        }
        other => panic!("reported {other:?}"),
    }
    assert!(!m.success);
    assert!(r.final_state.is_finite());
    assert!(m.final_error.is_finite());
}

#[test]
fn an_arm_within_the_check_budget_is_checked_along_its_path() {
    // 1.5e4 rad/s: 15 rad per substep, a travel bound of several hundred capsule radii
    // (joint 2 is flung out too), within the 1,024 checks: the crossing of the disk is found.
    let r = spinning(1.5e4, 0.001).run().unwrap();
    assert!(
        matches!(r.metrics.stop_reason, StopReason::Collision { .. }),
        "{:?}",
        r.metrics.stop_reason
    );
}

#[test]
fn a_diverged_run_ends_on_its_last_finite_state_with_finite_metrics() {
    let s = Scenario::from_toml_str(
        r#"
name = "diverging"
[controller]
kind = "pd_gravity"
kp = [1e150, 1e150]
[start]
q = [0.0, 0.0]
[goal]
q = [1.0, 1.0]
[sim]
duration = 1.0
"#,
    )
    .unwrap();
    let r = s.run().unwrap();
    let m = &r.metrics;
    assert!(
        matches!(
            m.stop_reason,
            StopReason::Diverged { .. } | StopReason::TooFast { .. }
        ),
        "{:?}",
        m.stop_reason
    );
    assert!(r.final_state.is_finite(), "{:?}", r.final_state);
    let t = &r.trajectory;
    assert!(!t.is_empty());
    for k in 0..t.len() {
        let row = t.q[k]
            .iter()
            .chain(&t.qdot[k])
            .chain(&t.tau[k])
            .chain(&t.e[k]);
        assert!(row.clone().all(|v| v.is_finite()), "row {k}");
    }
    assert!(m.final_error.is_finite(), "{}", m.final_error);
}
