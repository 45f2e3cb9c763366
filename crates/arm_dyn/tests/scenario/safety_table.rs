//! The `[safety]` table and the robust preset in scenarios: which runs get the filter,
//! the filter's metrics, its errors by key, the TOML round trip, and what it does to a
//! controller that collides without it.

use arm_dyn::control::config::ControllerConfig;
use arm_dyn::control::fuzzy_preset::ROBUST_GOAL_FADE;
use arm_dyn::control::fuzzy_reactive::FuzzyGains;
use arm_dyn::control::pd_gravity::PdGains;
use arm_dyn::control::safety::config::{EvasionSearch, ReturnSearch};
use arm_dyn::control::safety::evasion::{
    ROBUST_EVASION_HORIZON, ROBUST_EVASION_SEARCH, ROBUST_RETURN_CLEARANCE, ROBUST_RETURN_SEARCH,
};
use arm_dyn::control::safety::{
    SafetyConfig, DEFAULT_K1, ROBUST_K0, ROBUST_K1, ROBUST_MARGIN, ROBUST_SWEEP_TIME,
};
use arm_dyn::scenario::Scenario;

use crate::common::load;

fn robust(mut s: Scenario) -> Scenario {
    s.controller = ControllerConfig::Fuzzy(FuzzyGains::robust());
    s
}

#[test]
fn the_filter_runs_with_a_safety_table_or_the_robust_preset_and_never_else() {
    let paper = load("paper_case2.toml");
    assert_eq!(paper.safety_config(), None);
    let r = paper.run().unwrap();
    assert_eq!(r.metrics.safety_active_fraction, None);
    assert_eq!(r.metrics.safety_infeasible_ticks, None);
    assert_eq!(r.metrics.min_barrier, None);

    let rob = robust(load("paper_case2.toml"));
    // The defaults, with the robust preset's barrier gains and margin, its evasion (the
    // space-time search, return and its search) and its swept barriers (5.6 ms).
    let preset = SafetyConfig {
        k0: Some(ROBUST_K0),
        k1: Some(ROBUST_K1),
        margin: Some(ROBUST_MARGIN),
        sweep_time: Some(ROBUST_SWEEP_TIME),
        evasion_horizon: Some(ROBUST_EVASION_HORIZON),
        evasion_search: Some(ROBUST_EVASION_SEARCH),
        return_clearance: Some(ROBUST_RETURN_CLEARANCE),
        return_search: Some(ROBUST_RETURN_SEARCH),
        ..SafetyConfig::default()
    };
    assert_eq!(rob.safety_config(), Some(preset));
    assert_eq!(SafetyConfig::robust(), preset);
    // A [safety] table that sets sweep_time keeps it (1 s switches the sweep on); one that
    // does not gets the preset's.
    let mut swept = rob.clone();
    swept.safety = Some(SafetyConfig {
        sweep_time: Some(1.0),
        ..SafetyConfig::default()
    });
    assert_eq!(swept.safety_config().unwrap().sweep_time, Some(1.0));
    // So do the search and return: a table's choice survives the preset's filling.
    let mut previous = rob.clone();
    previous.safety = Some(SafetyConfig {
        evasion_search: Some(EvasionSearch::Velocities),
        return_clearance: Some(0.0),
        return_search: Some(ReturnSearch::Straight),
        ..SafetyConfig::default()
    });
    let cfg = previous.safety_config().unwrap();
    assert_eq!(
        (
            cfg.evasion_search,
            cfg.return_clearance,
            cfg.return_search,
            cfg.evasion_horizon
        ),
        (
            Some(EvasionSearch::Velocities),
            Some(0.0),
            Some(ReturnSearch::Straight),
            Some(ROBUST_EVASION_HORIZON)
        )
    );
    let mut no_evasion = rob.clone();
    no_evasion.safety = Some(SafetyConfig {
        evasion_horizon: Some(0.0),
        ..SafetyConfig::default()
    });
    let cfg = no_evasion.safety_config().unwrap();
    assert_eq!(
        (cfg.evasion_horizon, cfg.sweep_time),
        (Some(0.0), Some(ROBUST_SWEEP_TIME))
    );
    let mut margin = rob.clone();
    margin.safety = Some(SafetyConfig {
        margin: Some(0.03),
        ..SafetyConfig::default()
    });
    let cfg = margin.safety_config().unwrap();
    assert_eq!(
        (cfg.sweep_time, cfg.k0, cfg.k1, cfg.margin),
        (
            Some(ROBUST_SWEEP_TIME),
            Some(ROBUST_K0),
            Some(ROBUST_K1),
            Some(0.03)
        )
    );
    let mut off = rob.clone();
    off.safety = Some(SafetyConfig {
        enabled: false,
        ..SafetyConfig::default()
    });
    assert_eq!(off.safety_config(), None);
    assert_eq!(off.run().unwrap().metrics.safety_active_fraction, None);

    let mut pd = load("paper_case2.toml");
    pd.controller = ControllerConfig::PdGravity(PdGains::default());
    pd.safety = Some(SafetyConfig::default());
    // No sweep, no evasion, no return behind another controller unless asked for.
    let cfg = pd.safety_config().unwrap();
    assert_eq!(cfg.sweep_time, None);
    assert_eq!(cfg.evasion_horizon, None);
    assert_eq!((cfg.evasion_search, cfg.return_clearance), (None, None));
    let m = pd.run().unwrap().metrics;
    let active = m.safety_active_fraction.expect("a filter ran");
    assert!(active > 0.0 && active < 1.0, "{active}");
    assert!(m.min_barrier.is_some());
}

/// The goal fade of the built controller (rad).
fn goal_fade_of(s: &Scenario) -> f64 {
    let arm = s.build_arm().unwrap();
    let obstacles = s.build_obstacles().unwrap();
    match s.build_controller(&arm, &obstacles).unwrap() {
        arm_dyn::control::any_controller::AnyController::Fuzzy(f) => f.gains().goal_fade_width(),
        _ => panic!("not fuzzy"),
    }
}

#[test]
fn the_robust_preset_fades_near_the_goal_only_behind_its_filter_unless_told() {
    let rob = robust(load("paper_case2.toml"));
    assert_eq!(goal_fade_of(&rob), ROBUST_GOAL_FADE);
    // Filter switched off: nothing would keep the clearance near the goal, no fade.
    let mut off = rob.clone();
    off.safety = Some(SafetyConfig {
        enabled: false,
        ..SafetyConfig::default()
    });
    assert_eq!(goal_fade_of(&off), 0.0);
    // An explicit goal_fade is kept either way.
    off.controller = ControllerConfig::Fuzzy(FuzzyGains {
        goal_fade: Some(0.2),
        ..FuzzyGains::robust()
    });
    assert_eq!(goal_fade_of(&off), 0.2);
    // The paper preset never fades.
    assert_eq!(goal_fade_of(&load("paper_case2.toml")), 0.0);
}

#[test]
fn the_filter_keeps_pd_gravity_off_the_obstacles_it_hits_in_case_1a_and_case_2() {
    for name in ["paper_case1a.toml", "paper_case2.toml"] {
        let mut pd = load(name);
        pd.controller = ControllerConfig::PdGravity(PdGains::default());
        let bare = pd.run().unwrap().metrics;
        assert!(
            bare.collided,
            "{name}: PD plus gravity collides without the filter"
        );
        pd.safety = Some(SafetyConfig::default());
        let m = pd.run().unwrap().metrics;
        assert!(
            !m.collided && !m.self_collided,
            "{name}: {:?}",
            m.stop_reason
        );
        assert_eq!(m.safety_infeasible_ticks, Some(0), "{name}");
        assert!(
            m.min_barrier.unwrap() >= -1e-3,
            "{name}: {:?}",
            m.min_barrier
        );
    }
}

#[test]
fn safety_table_round_trips_and_its_errors_name_the_key() {
    let text = r#"
        [controller]
        kind = "fuzzy"
        preset = "robust"
        anticipation = false
        [start]
        q = [1.0, 0.3]
        [goal]
        q = [-1.0, 0.3]
        [safety]
        k0 = 25.0
        margin = 0.03
    "#;
    let s = Scenario::from_toml_str(text).unwrap();
    let c = s.safety.unwrap();
    assert_eq!((c.k0, c.k1, c.margin), (Some(25.0), None, Some(0.03)));
    assert_eq!((c.k0(), c.k1(), c.margin()), (25.0, DEFAULT_K1, 0.03));
    let back = Scenario::from_toml_str(&s.to_toml_string().unwrap()).unwrap();
    assert_eq!(back, s);
    // An empty [safety] table stays (it switches the filter on).
    let empty =
        Scenario::from_toml_str(&text.replace("k0 = 25.0\n        margin = 0.03", "")).unwrap();
    assert_eq!(empty.safety, Some(SafetyConfig::default()));
    let written = empty.to_toml_string().unwrap();
    assert!(written.contains("[safety]"), "{written}");
    assert_eq!(Scenario::from_toml_str(&written).unwrap(), empty);

    let e = Scenario::from_toml_str(&text.replace("k0 = 25.0", "k3 = 1.0")).unwrap_err();
    assert!(e.to_string().contains("safety.k3"), "{e}");
    let e = Scenario::from_toml_str(&text.replace("k0 = 25.0", "k0 = -1.0")).unwrap_err();
    assert!(
        e.to_string().contains("safety") && e.to_string().contains("k0"),
        "{e}"
    );
    let e = Scenario::from_toml_str(&text.replace("preset = \"robust\"", "preset = \"sturdy\""))
        .unwrap_err();
    assert!(e.to_string().contains("controller.preset"), "{e}");
    let e = Scenario::from_toml_str(&text.replace("anticipation = false", "lookahead = -0.1"))
        .unwrap_err();
    assert!(e.to_string().contains("lookahead"), "{e}");
}
