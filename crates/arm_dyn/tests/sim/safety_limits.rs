//! The limits of the safety filter and of evasion (docs/design.md section 8), each with its
//! scenario in `scenarios/limits/`, tested *as limits* like those of `limits.rs`: the fold
//! corner a slow mover makes of the filter's smallest torque change, and the corner no
//! constant joint velocity leaves. Traced with the robust preset's untuned defaults
//! (`common::untuned_robust_gains`, `common::untuned_robust_safety`, pinned in the files
//! that run it); each test also asserts what the preset does now, with its tuned defaults.

use arm_dyn::control::config::ControllerConfig;
use arm_dyn::control::fuzzy_reactive::FuzzyGains;
use arm_dyn::control::pd_gravity::PdGains;
use arm_dyn::control::safety::config::{EvasionSearch, ReturnSearch};
use arm_dyn::control::safety::SafetyConfig;
use arm_dyn::model::kinematics::Link;
use arm_dyn::sim::outcome::StopReason;

use crate::common::{
    load, run, untuned_robust_gains, untuned_robust_safety, with_tuned_robust_preset,
};
use crate::limits::report;

/// docs/design.md section 8: the safety filter keeps the clearance by the smallest change of
/// torque, which folds the light link 2 first; a slow disk rising under the folded arm then
/// corners it at the elbow stop, where joint 1 alone cannot open the gap within its limit.
/// PD plus gravity meets it with or without the swept barriers, the robust preset without
/// them; with them the robust preset gets out of the disk's path and does not collide, but
/// is still on its way at the end of the scene, and with the constant-velocity evasion as
/// well (the preset before the space-time search) it reaches its goal. The preset with the
/// space-time search and return's straight course only (no sweep) does not collide either
/// but ends parked folded beside the static disk, 2.7 rad from its goal: a local minimum
/// after the escape. Return's search (the preset now) leads out of it to the goal (this
/// scene is of suite seed 2, on which the sweep time and the evasion horizon were chosen,
/// not return's search: SUITE.md has the held-out measurements).
#[test]
fn a_slow_mover_corners_the_folded_arm_behind_the_safety_filter() {
    let s = load("limits/filter_fold_corner.toml");
    assert!(s.safety.is_some(), "the scenario runs the filter");
    // Traced with the robust preset's defaults before its tuned set (the preset now: at
    // the end).
    let robust = ControllerConfig::Fuzzy(untuned_robust_gains());
    let untuned = |c: Option<SafetyConfig>| c.map(untuned_robust_safety);
    let with_sweep = |t: f64| {
        let mut c = s.safety.unwrap();
        c.sweep_time = Some(t);
        // Without evasion: the corner as the barriers alone meet it.
        c.evasion_horizon = Some(0.0);
        Some(c)
    };
    for (label, controller, safety) in [
        ("PD plus gravity + filter", s.controller, s.safety),
        (
            "PD plus gravity + swept filter",
            s.controller,
            with_sweep(1.0),
        ),
        (
            "robust preset without sweep",
            robust,
            untuned(with_sweep(0.0)),
        ),
    ] {
        let mut scene = s.clone();
        scene.controller = controller;
        scene.safety = safety;
        let r = run(&scene);
        report(&format!("fold corner, {label}"), &r);
        let m = &r.metrics;
        assert!(
            matches!(m.stop_reason, StopReason::Collision { obstacle: 2, .. }),
            "{label}: {:?}",
            m.stop_reason
        );
        // Folded onto the elbow stop (2.6 rad) when the disk arrives, after the filter
        // could not hold its rows within the torque limits for a long while.
        assert!(
            r.final_state.q.y.abs() > 2.55,
            "{label}: q2 {}",
            r.final_state.q.y
        );
        let infeasible = m.safety_infeasible_ticks.expect("filter metrics");
        assert!(infeasible > 100, "{label}: {infeasible} infeasible ticks");
    }
    // The robust preset with the swept barriers but without evasion leaves the disk's path
    // and does not collide, still on its way at the end; with the constant-velocity evasion
    // too (the previous preset: the look ahead sees the disk's path while the arm still
    // waits in it) it reaches its goal. Both were chosen on suite seed 2, of which this
    // scene is one.
    let mut scene = s.clone();
    scene.controller = robust;
    scene.safety = untuned(with_sweep(1.0));
    let r = run(&scene);
    report(
        "fold corner, robust preset (swept barriers, no evasion)",
        &r,
    );
    assert!(
        !r.metrics.collided && !r.metrics.success,
        "{:?}",
        r.metrics.stop_reason
    );
    scene.safety = untuned(s.safety.map(|c| SafetyConfig {
        evasion_horizon: None,
        ..previous_preset(c)
    }));
    let r = run(&scene);
    report(
        "fold corner, the previous robust preset (swept barriers, constant-velocity evasion)",
        &r,
    );
    assert!(
        !r.metrics.collided && r.metrics.success,
        "{:?}",
        r.metrics.stop_reason
    );
    scene.safety = untuned(s.safety.map(|c| SafetyConfig {
        sweep_time: None,
        evasion_horizon: None,
        ..c
    }));
    let r = run(&scene);
    report("fold corner, robust preset before its tuned set", &r);
    let m = &r.metrics;
    assert!(
        !m.collided && m.success,
        "{:?}, final error {}",
        m.stop_reason,
        m.final_error
    );
    let searched = m.time_to_goal.expect("success");
    // Without return's search (its straight course only) the arm stays clear of the disk
    // and, after the escape, waits folded beside the static disk: it parked there for good
    // before evasion's 8 s hold tier (2026-12-24); now it reaches the goal at 21.5 s, long
    // after return's search (7.1 s).
    scene.safety = scene.safety.map(|c| SafetyConfig {
        return_search: Some(ReturnSearch::Straight),
        ..c
    });
    let r = run(&scene);
    report(
        "fold corner, robust preset with return's straight course only",
        &r,
    );
    let m = &r.metrics;
    assert!(
        !m.collided && m.time_to_goal.is_none_or(|t| t > searched + 5.0),
        "{:?}, final error {}",
        m.stop_reason,
        m.final_error
    );
    // The preset now (its tuned gains and filter, never tuned on this scene): the barriers
    // alone no longer fold the arm into the corner (no contact, though still on its way at
    // the end), and the whole preset reaches the goal.
    scene.controller = ControllerConfig::Fuzzy(FuzzyGains::robust());
    for (label, safety, reaches) in [
        ("robust preset without sweep", with_sweep(0.0), false),
        ("robust preset", s.safety, true),
    ] {
        scene.safety = safety;
        let r = run(&scene);
        report(&format!("fold corner, {label}"), &r);
        let m = &r.metrics;
        assert!(
            !m.collided && !m.self_collided && m.success == reaches,
            "{label}: {:?}, final error {}",
            m.stop_reason,
            m.final_error
        );
    }
}

/// The robust preset's `[safety]` as it was before the space-time search: 1 s swept
/// barriers, the 25 constant velocities, no return (each key set, so the preset's present
/// defaults do not fill them).
pub(crate) fn previous_preset(c: SafetyConfig) -> SafetyConfig {
    SafetyConfig {
        sweep_time: Some(1.0),
        evasion_search: Some(EvasionSearch::Velocities),
        return_clearance: Some(0.0),
        ..c
    }
}

/// docs/design.md section 8, evasion's limit: a corner that no constant joint velocity
/// leaves. A disk crossing just under the shoulder makes link 1 swing ahead of it until it
/// lies above the disk's path, where link 2 hangs into that path below the static disk;
/// every one of evasion's 25 candidate velocities then collides within its rollout, the best
/// of them is to stand still, and the crossing disk touches link 2 (the robust preset as it
/// was, [`previous_preset`]; the preset now searches cells and time instead and leads out,
/// `space_time_search_leads_out_of_the_evasion_corner`). Without evasion the same preset
/// folds link 2 up behind the disk and reaches the goal, as Khatib's controller does; the
/// paper's law and PD plus gravity are hit by link 1 much earlier. (Suite seed 2, on which
/// evasion's settings were chosen: a limit of the design, not luck of a held-out scene.)
#[test]
fn evasion_holds_still_in_a_corner_no_constant_velocity_leaves() {
    let mut s = load("limits/evasion_corner_two_movers.toml");
    assert!(
        s.safety.is_some(),
        "the scenario runs the robust preset's filter"
    );
    s.safety = s.safety.map(previous_preset);
    let r = run(&s);
    report("evasion corner, the previous robust preset", &r);
    let m = &r.metrics;
    assert!(
        matches!(
            m.stop_reason,
            StopReason::Collision {
                link: Link::Second,
                obstacle: 3,
                ..
            }
        ),
        "{:?}",
        m.stop_reason
    );
    let evading = m.safety_evasion_fraction.expect("filter metrics");
    assert!(evading > 0.1, "evading in {evading} of the ticks");

    let mut no_evasion = s.clone();
    no_evasion.safety = s.safety.map(|c| SafetyConfig {
        evasion_horizon: Some(0.0),
        ..c
    });
    let r = run(&no_evasion);
    report("evasion corner, robust preset without evasion", &r);
    assert!(
        r.metrics.success && !r.metrics.collided,
        "{:?}",
        r.metrics.stop_reason
    );

    for (label, controller) in [
        (
            "the paper's law",
            ControllerConfig::Fuzzy(FuzzyGains::default()),
        ),
        (
            "PD plus gravity",
            ControllerConfig::PdGravity(PdGains::default()),
        ),
    ] {
        let mut scene = s.clone();
        scene.controller = controller;
        scene.safety = None;
        let r = run(&scene);
        report(&format!("evasion corner, {label}"), &r);
        assert!(
            matches!(
                r.metrics.stop_reason,
                StopReason::Collision {
                    link: Link::First,
                    obstacle: 3,
                    ..
                }
            ),
            "{label}: {:?}",
            r.metrics.stop_reason
        );
    }
}

/// The same corner with `evasion_search = "space_time"`: a course that bends (cells and
/// time, not one velocity held) leads out and the arm is never hit, keeping more than the
/// search's deepest margin (0.06 m; 0.0995 m measured, 0.16 m before evasion's 8 s hold
/// tier) from every obstacle, where the constant-velocity search above is hit. With the 1 s swept
/// barriers and no return it then parks folded beside the static disk (the local minimum
/// of docs/design.md section 6, 3 rad from the goal at the time limit); the robust preset
/// (the search, return, no sweep) reaches the goal. The search's settings were chosen on
/// suite seeds 1 and 3-9, not on this scene (seed 2).
#[test]
fn space_time_search_leads_out_of_the_evasion_corner() {
    let s = load("limits/evasion_corner_two_movers.toml");
    let mut searched = s.clone();
    searched.safety = s.safety.map(|c| SafetyConfig {
        evasion_search: Some(EvasionSearch::SpaceTime),
        ..previous_preset(c)
    });
    let r = run(&searched);
    report(
        "evasion corner, space-time search, swept barriers, no return",
        &r,
    );
    let m = &r.metrics;
    assert!(
        !m.collided && !m.self_collided && !m.success,
        "{:?}",
        m.stop_reason
    );
    assert!(
        m.min_clearance > 0.06,
        "min clearance {} m",
        m.min_clearance
    );
    let evading = m.safety_evasion_fraction.expect("filter metrics");
    assert!(evading > 0.05, "evading in {evading} of the ticks");

    // The scene's robust preset (its defaults before the tuned set) and the preset now (the
    // tuned gains and filter; seed 2 gave the tuning its training scenes, this one not among
    // them) both reach the goal.
    let tuned = with_tuned_robust_preset(&s);
    for (label, scene) in [
        ("robust preset before its tuned set", &s),
        ("robust preset", &tuned),
    ] {
        let r = run(scene);
        report(&format!("evasion corner, {label}"), &r);
        assert!(
            r.metrics.success && !r.metrics.collided && !r.metrics.self_collided,
            "{label}: {:?}",
            r.metrics.stop_reason
        );
    }
}
