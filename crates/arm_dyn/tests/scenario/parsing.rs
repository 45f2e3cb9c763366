//! Scenario files: every shipped file parses from text and from a `toml::Value` to the same
//! result; malformed and invalid input is rejected with the key path and what was expected.

use arm_dyn::control::config::ControllerConfig;
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::Shape;
use arm_dyn::integrate::Scheme;
use arm_dyn::model::arm_config::ArmConfig;
use arm_dyn::scenario::{Scenario, ScenarioError};
use arm_dyn::sim::config::SimConfig;
use std::path::Path;

use crate::common::shipped;

const MINIMAL: &str = r#"
[controller]
kind = "fuzzy"
[start]
q = [1.0, 0.3]
[goal]
q = [-1.0, 0.3]
"#;

fn err(text: &str) -> ScenarioError {
    Scenario::from_toml_str(text).expect_err("should be rejected")
}

fn with(extra: &str) -> String {
    format!("{MINIMAL}\n{extra}")
}

#[track_caller]
fn parse_error(text: &str, key: &str, needle: &str) {
    match err(text) {
        ScenarioError::Parse { key: k, message } => {
            assert_eq!(k, key, "{message}");
            assert!(message.contains(needle), "{key}: {message}");
        }
        other => panic!("expected a parse error at {key}, got {other:?}"),
    }
}

#[track_caller]
fn invalid(text: &str, key: &str, needle: &str) {
    match err(text) {
        ScenarioError::Invalid {
            key: k, message, ..
        } => {
            assert_eq!(k, key, "{message}");
            assert!(message.contains(needle), "{key}: {message}");
        }
        other => panic!("expected an invalid value at {key}, got {other:?}"),
    }
}

#[test]
fn every_shipped_scenario_parses_identically_from_text_and_from_a_value() {
    let files = shipped();
    assert!(files.len() >= 13, "{files:?}");
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        let a =
            Scenario::from_toml_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let value = toml::Value::Table(toml::from_str(&text).unwrap());
        let b = Scenario::from_value(&value).unwrap();
        assert_eq!(a, b, "{}", path.display());
        assert!(
            !a.name.is_empty() && !a.description.trim().is_empty(),
            "{}",
            path.display()
        );
        assert_eq!(
            Some(a.name.as_str()),
            Path::new(&path).file_stem().and_then(|s| s.to_str()),
            "name and file name differ"
        );
    }
}

#[test]
fn the_minimal_scenario_takes_the_documented_defaults() {
    let s = Scenario::from_toml_str(MINIMAL).unwrap();
    assert_eq!(s.sim_config().unwrap(), SimConfig::default());
    assert_eq!(s.arm, ArmConfig::default());
    assert!(s.obstacles.is_empty() && s.name.is_empty());
    assert_eq!(s.start_state().qdot, arm_dyn::Vec2::zeros());
    let ControllerConfig::Fuzzy(f) = &s.controller else {
        panic!()
    };
    assert_eq!(
        *f,
        arm_dyn::control::fuzzy_reactive::FuzzyGains::paper_defaults()
    );
    assert!(s.plant_limits().unwrap().q2.is_none());
}

#[test]
fn an_absent_fuzzy_key_takes_its_presets_value_and_a_written_table_reads_back_equal() {
    use arm_dyn::control::fuzzy_preset::FuzzyPreset;
    use arm_dyn::control::fuzzy_reactive::FuzzyGains;
    let fuzzy = |s: &Scenario| match s.controller {
        ControllerConfig::Fuzzy(g) => g,
        other => panic!("{other:?}"),
    };
    for (preset, defaults) in [
        ("paper", FuzzyGains::paper_defaults()),
        ("robust", FuzzyGains::robust()),
    ] {
        let text = MINIMAL.replace(
            "kind = \"fuzzy\"",
            &format!("kind = \"fuzzy\"\npreset = \"{preset}\""),
        );
        assert_eq!(fuzzy(&Scenario::from_toml_str(&text).unwrap()), defaults);
        // A key given changes that key only, whatever the preset.
        let text = text.replace("[start]", "K = 20\nlookahead = 0.1\n[start]");
        assert_eq!(
            fuzzy(&Scenario::from_toml_str(&text).unwrap()),
            FuzzyGains {
                torque_gain: [20.0, 20.0],
                lookahead: 0.1,
                ..defaults
            }
        );
        // Every key away from both presets' values: written, it reads back equal.
        let mut s = Scenario::from_toml_str(&text).unwrap();
        let every = FuzzyGains {
            e_range: [1.1, 2.2],
            torque_gain: [11.0, 22.0],
            d_mid: [0.07, 0.17],
            d_far: [0.27, 0.37],
            approach: [0.01, 0.02],
            kd: [3.0, 4.0],
            kp_attract: [0.5, 0.6],
            table: Some([[[0.1; 6]; 5], [[-0.2; 6]; 5]]),
            preset: defaults.preset,
            self_avoidance: Some(false),
            anticipation: Some(true),
            fold_angle: 2.1,
            lookahead: 0.33,
            rate_smoothing: 0.044,
            goal_fade: Some(0.2),
        };
        s.controller = ControllerConfig::Fuzzy(every);
        let back = Scenario::from_toml_str(&s.to_toml_string().unwrap()).unwrap();
        assert_eq!(fuzzy(&back), every, "{preset}");
    }
    // The presets' gains differ (the robust one's are tuned), their E and Dm do not; each
    // preset's table holding the other's values writes them and reads them back.
    let (p, r) = (FuzzyGains::paper_defaults(), FuzzyGains::robust());
    for swapped in [
        FuzzyGains {
            preset: FuzzyPreset::Robust,
            ..p
        },
        FuzzyGains {
            preset: FuzzyPreset::Paper,
            ..r
        },
    ] {
        let mut s = Scenario::from_toml_str(MINIMAL).unwrap();
        s.controller = ControllerConfig::Fuzzy(swapped);
        let back = Scenario::from_value(&s.to_value().unwrap()).unwrap();
        assert_eq!(fuzzy(&back), swapped);
    }
    assert_eq!(
        (r.preset, r.e_range, r.d_mid),
        (FuzzyPreset::Robust, p.e_range, p.d_mid)
    );
    assert!(r.torque_gain != p.torque_gain && r.d_far != p.d_far && r.kd != p.kd);
}

#[test]
fn values_from_a_dict_with_integers_and_scalars_are_accepted() {
    // What a Python dict converted to toml::Value may look like: integers for floats, a
    // scalar for both joints.
    let text = with(
        r#"
[[obstacles]]
shape = "disk"
center = [0, -2]
radius = 1e-1
[sim]
duration = 5
integrator = "semi_implicit_euler"
sensing_range = inf
"#,
    )
    .replace("kind = \"fuzzy\"", "kind = \"fuzzy\"\nd_a = 0.1\nkd = 8");
    let s = Scenario::from_toml_str(&text).unwrap();
    let ControllerConfig::Fuzzy(f) = &s.controller else {
        panic!()
    };
    assert_eq!(f.approach, [0.1, 0.1]);
    assert_eq!(f.kd, [8.0, 8.0]);
    let c = s.sim_config().unwrap();
    assert_eq!(c.duration, 5.0);
    assert_eq!(c.integrator, Scheme::SemiImplicitEuler);
    assert_eq!(c.sensing_range, f64::INFINITY);
    assert!(matches!(s.obstacles[0].shape, Shape::Disk { .. }));
    assert_eq!(s.obstacles[0].center, Some(arm_dyn::Point::new(0.0, -2.0)));
}

#[test]
fn schema_errors_name_the_key_and_what_was_expected() {
    parse_error(
        &format!("colour = \"red\"\n{MINIMAL}"),
        "colour",
        "unknown key `colour`",
    );
    parse_error(
        &with("colour = \"red\""),
        "goal.colour",
        "expected one of `q`",
    );
    parse_error(
        &MINIMAL.replace("kind = \"fuzzy\"", "kind = \"fuzy\""),
        "controller.kind",
        "\"fuzzy\"",
    );
    parse_error(
        &MINIMAL.replace("kind = \"fuzzy\"", "kind = \"fuzzy\"\nKp = 1"),
        "controller.Kp",
        "`E`",
    );
    parse_error(
        &MINIMAL.replace("kind = \"fuzzy\"", "kind = \"fuzzy\"\nE = [1, 2, 3]"),
        "controller.E",
        "2 numbers",
    );
    parse_error(
        &MINIMAL.replace("kind = \"fuzzy\"", "kind = \"fuzzy\"\nE = \"wide\""),
        "controller.E",
        "2 numbers",
    );
    parse_error(
        &MINIMAL.replace("[controller]\nkind = \"fuzzy\"\n", ""),
        "controller",
        "missing",
    );
    parse_error(
        &MINIMAL.replace("q = [1.0, 0.3]", "q = [1.0]"),
        "start.q",
        "length",
    );
    parse_error(
        &MINIMAL.replace("q = [1.0, 0.3]", "qq = [1.0, 0.3]"),
        "start.qq",
        "unknown key",
    );
    parse_error(
        &with("[[obstacles]]\nshape = \"disk\"\ncenter = [0, 1]\nradius = 0.1\n[[obstacles]]\nshape = \"disk\"\ncenter = [0, 1]\nradius = \"big\""),
        "obstacles[1].radius",
        "expected f64",
    );
    parse_error(
        &with("[[obstacles]]\nshape = \"circle\"\ncenter = [0, 1]"),
        "obstacles[0].shape",
        "\"disk\"",
    );
    parse_error(
        &with("[[obstacles]]\ncenter = [0, 1]"),
        "obstacles[0].shape",
        "missing",
    );
    parse_error(
        &with("[[obstacles]]\nshape = \"disk\"\ncenter = [0, 1]\nradius = 0.1\nmotion = { kind = \"orbit\" }"),
        "obstacles[0].motion.kind",
        "\"circular\"",
    );
    parse_error(
        &with("[[obstacles]]\nshape = \"disk\"\ncenter = [0, 1]\nradius = 0.1\nmotion = { kind = \"constant_velocity\", speed = 1 }"),
        "obstacles[0].motion.speed",
        "unknown key",
    );
    parse_error(
        &with("[sim]\nintegrator = \"euler\""),
        "sim.integrator",
        "\"rk4\"",
    );
    parse_error(&with("[sim]\nsubsteps = -2"), "sim.substeps", "u32");
    parse_error(
        &with("[arm]\npreset = \"paper\"\nmasses = [1, 1]"),
        "arm.masses",
        "unknown key",
    );
    parse_error(
        &with("[arm]\npreset = \"physical\"\nmasses = [1, 1]"),
        "arm.lengths",
        "missing",
    );
    parse_error(
        &with("[limits]\nq2 = { min = -1, max = 1, stop = \"soft\" }"),
        "limits.q2.stop",
        "\"inelastic\"",
    );
}

#[test]
fn invalid_values_name_the_key() {
    invalid(
        &with("[arm]\npreset = \"physical\"\nmasses = [1, -1]\nlengths = [1, 1]\ncom = [0.5, 0.5]\ninertias = [0.1, 0.1]"),
        "arm.masses[1]",
        "> 0",
    );
    invalid(&with("[arm]\nradius = 0"), "arm.radius", "> 0");
    invalid(
        &with("[arm]\ntorque_limits = [10, -1]"),
        "arm.torque_limits[1]",
        "> 0",
    );
    invalid(
        &MINIMAL.replace("kind = \"fuzzy\"", "kind = \"fuzzy\"\nDm = 0.5"),
        "controller.Df[0]",
        "> Dm",
    );
    invalid(
        &MINIMAL.replace("kind = \"fuzzy\"", "kind = \"fuzzy\"\nK = [15, -70]"),
        "controller.K[1]",
        ">= 0",
    );
    invalid(
        &MINIMAL.replace("kind = \"fuzzy\"", "kind = \"khatib\"\nrho0 = 0.01"),
        "controller.rho0",
        "> rho_min",
    );
    invalid(
        &with("[[obstacles]]\nshape = \"disk\"\ncenter = [0, 2]\nradius = -0.1"),
        "obstacles[0].radius",
        "> 0",
    );
    invalid(
        &with("[[obstacles]]\nshape = \"polygon\"\ncenter = [0, 2]\nvertices = [[0, 0], [0, 1], [1, 0]]"),
        "obstacles[0].vertices",
        "convex",
    );
    invalid(
        &with("[[obstacles]]\nshape = \"box\"\ncenter = [0, 2]\nhalf_extents = [0.1, 0.1]\nmotion = { kind = \"waypoints\", times = [0, 2, 1], points = [[0, 2], [1, 2], [0, 2]] }"),
        "obstacles[0].motion.times",
        "increasing",
    );
    invalid(&with("[sim]\nduration = -1"), "sim.duration", "> 0");
    invalid(
        &with("[sim]\nsensing_range = -1"),
        "sim.sensing_range",
        ">= 0",
    );
    invalid(
        &with("[limits]\nq2 = { min = 1, max = -1 }"),
        "limits.q2.max",
        "> q2.min",
    );
    parse_error(
        &with("[limits]\nq2 = { min = -1, max = 1, stop = \"inelastic\", stiffness = 5 }"),
        "limits.q2.stiffness",
        "`stop = \"inelastic\"` takes no other key",
    );
    invalid(
        &with("[limits]\ntorque_rate_limit = [0, 10]"),
        "limits.torque_rate_limit[0]",
        "> 0",
    );
    invalid(
        &with("[[obstacles]]\nshape = \"disk\"\ncenter = [0.75, -0.48]\nradius = 0.1"),
        "start.q",
        "overlaps obstacles[0]",
    );
    invalid(
        &MINIMAL.replace("q = [1.0, 0.3]", "q = [0.0, 3.1]"),
        "start.q",
        "self-collision",
    );
}

#[test]
fn toml_syntax_errors_give_the_line() {
    match err("[controller]\nkind = \"fuzzy\"\n[start\nq = [1, 2]\n") {
        ScenarioError::Syntax {
            line,
            column,
            message,
        } => {
            assert_eq!(line, 3, "{message}");
            assert!(column >= 1);
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        Scenario::from_value(&toml::Value::Integer(3)),
        Err(ScenarioError::Parse { .. })
    ));
    assert!(matches!(
        Scenario::from_file("/nonexistent/x.toml"),
        Err(ScenarioError::Io { .. })
    ));
}

#[test]
fn every_schema_part_builds() {
    let text = r#"
name = "everything"
[arm]
preset = "physical"
masses = [10, 2]
lengths = [0.9, 0.9]
com = [0.45, 0.4]
inertias = [0.7, 0.15]
rotor_inertias = [0.2, 0.05]
friction = 0.1
gravity = 9.81
radius = 0.04
torque_limits = [150, 40]
[controller]
kind = "harmonic"
kd = [8, 15]
sink_strength = 4
eps = 0.4
grid = 48
contour_level = 0.06
simplify_tol = 0.01
max_panel_len = 0.1
domain = { lo = [-3.1, -3.1], hi = [3.1, 3.1] }
[start]
q = [1.0, 0.3]
qdot = [0.0, 0.1]
[goal]
q = [-1.0, 0.3]
[[obstacles]]
shape = "polygon"
center = [1.2, 0.6]
vertices = [[0, 0], [0.2, 0], [0.1, 0.2]]
motion = "static"
[[obstacles]]
shape = "box"
center = [-1.3, 0.25]
half_extents = [0.1, 0.05]
angle = 0.3
motion = { kind = "circular", center = [-1.3, 0.4], radius = 0.1, angular_velocity = 1.0 }
[sim]
duration = 1.0
substeps = 2
record = false
replan_period = 0.5
[limits]
q2 = { min = -2.5, max = 2.5, stiffness = 2e4, damping = 50 }
torque_rate_limit = 5000
torque_filter_time_constant = 0.002
"#;
    let s = Scenario::from_toml_str(text).unwrap();
    assert!(matches!(
        s.obstacles[1].motion,
        Motion::Circular { phase, .. } if phase == 0.0
    ));
    let r = s.run().unwrap();
    assert_eq!(r.controller, "harmonic");
    assert!(r.trajectory.is_empty());
    assert!(r.metrics.final_time > 0.0);
}

#[test]
fn scenarios_round_trip_through_to_value_and_to_toml_string() {
    for path in shipped() {
        let s = Scenario::from_file(&path).unwrap();
        let back = Scenario::from_value(&s.to_value().unwrap()).unwrap();
        assert_eq!(back, s, "{}", path.display());
        let text = s.to_toml_string().unwrap();
        let again = Scenario::from_toml_str(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(again, s, "{}", path.display());
    }
}

#[test]
fn writing_keeps_every_required_key_of_limits_physical_arms_polygons_and_motions() {
    let text = r#"
[arm]
preset = "physical"
masses = [4.0, 2.0]
lengths = [0.9, 0.8]
com = [0.45, 0.4]
inertias = [0.3, 0.1]
[controller]
kind = "pd_gravity"
[start]
q = [1.0, 0.3]
[goal]
q = [-1.0, 0.3]
[[obstacles]]
shape = "polygon"
vertices = [[1.5, 0.5], [1.8, 0.5], [1.7, 0.9]]
[[obstacles]]
shape = "disk"
center = [-1.3, 0.25]
radius = 0.15
motion = { kind = "waypoints", times = [0.0, 2.0], points = [[-1.3, 0.25], [-1.2, 0.3]] }
[sim]
duration = 1.0
"#;
    for q2 in [
        "q2 = { min = -2.6, max = 2.6 }",
        "q2 = { min = -2.6, max = 2.6, stiffness = 2e4 }",
        "q2 = { min = -2.5, max = 2.5, stop = \"inelastic\" }",
    ] {
        let s = Scenario::from_toml_str(&format!("{text}[limits]\n{q2}\n")).unwrap();
        let written = s.to_toml_string().unwrap();
        let back = Scenario::from_toml_str(&written).unwrap_or_else(|e| panic!("{e}\n{written}"));
        assert_eq!(back, s, "{q2}\n{written}");
        assert!(written.contains("min = "), "{written}");
    }
}
