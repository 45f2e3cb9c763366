//! Fuzzing the scenario parser and the simulator behind it with proptest (cargo-fuzz
//! needs a nightly toolchain): random key/value trees, random mutations of every shipped
//! `scenarios/**/*.toml` (values replaced by NaN, inf, huge or wrongly typed ones, keys
//! deleted or invented, arrays grown or shrunk), and byte-level mutations of the TOML
//! text.
//!
//! What must hold: parsing never panics and every rejection is a [`ScenarioError`] with
//! a message; text and value give the same result; an accepted scenario runs (with its
//! duration, rate and substeps cut down so that a case stays cheap) without a panic,
//! stops no later than its duration, and reports finite metrics and a finite state
//! unless it says it diverged.
//!
//! Case count: `PROPTEST_CASES` (default modest, for CI). A long run:
//! `PROPTEST_CASES=20000 cargo test --release -p arm_dyn --test scenario fuzz_scenario::`.

use std::path::PathBuf;

use arm_dyn::control::config::ControllerConfig;
use arm_dyn::scenario::{Scenario, ScenarioError};
use arm_dyn::sim::outcome::StopReason;
use proptest::prelude::*;
use proptest::test_runner::Config;
use toml::Value;

use crate::common::{proptest_config, shipped};

/// `PROPTEST_CASES` (default `default`) cases, and more shrinking than the others: the
/// inputs here are large trees.
fn config(default: u32) -> Config {
    Config {
        max_shrink_iters: 2048,
        ..proptest_config(default)
    }
}

fn shipped_texts() -> Vec<(PathBuf, String)> {
    let files: Vec<(PathBuf, String)> = shipped()
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            (p, text)
        })
        .collect();
    assert!(
        files.len() >= 10,
        "shipped scenarios found: {}",
        files.len()
    );
    files
}

/// Every key of the schema, and a few that are not.
const KEYS: &[&str] = &[
    "name",
    "description",
    "arm",
    "preset",
    "lengths",
    "radius",
    "friction",
    "gravity",
    "torque_limits",
    "masses",
    "com",
    "inertias",
    "rotor_inertias",
    "controller",
    "kind",
    "E",
    "K",
    "Dm",
    "Df",
    "d_a",
    "kd",
    "kp",
    "eta",
    "rho0",
    "rho_min",
    "sink_strength",
    "eps",
    "grid",
    "contour_level",
    "simplify_tol",
    "max_panel_len",
    "domain",
    "lo",
    "hi",
    "start",
    "q",
    "qdot",
    "goal",
    "obstacles",
    "shape",
    "center",
    "half_extents",
    "angle",
    "vertices",
    "motion",
    "velocity",
    "times",
    "points",
    "angular_velocity",
    "phase",
    "sim",
    "duration",
    "control_rate",
    "substeps",
    "integrator",
    "goal_tolerance",
    "settle_speed",
    "settle_time",
    "stall_speed",
    "stall_time",
    "sensing_range",
    "near_distance",
    "stop_on_settle",
    "stop_on_stall",
    "stop_on_collision",
    "detect_self_collision",
    "self_collision_exclusion",
    "record",
    "replan_period",
    "limits",
    "q2",
    "min",
    "max",
    "stop",
    "stiffness",
    "damping",
    "torque_rate_limit",
    "torque_filter_time_constant",
    "",
    "bogus",
    "Q",
    "kind ",
];

/// Every tag value of the schema, and some that are not.
const WORDS: &[&str] = &[
    "paper",
    "physical",
    "fuzzy",
    "pd_gravity",
    "khatib",
    "harmonic",
    "disk",
    "box",
    "polygon",
    "static",
    "constant_velocity",
    "waypoints",
    "circular",
    "rk4",
    "semi_implicit_euler",
    "spring_damper",
    "inelastic",
    "",
    "Fuzzy",
    "nan",
    "inf",
    "\u{0}",
    "\u{1F980}",
];

const FLOATS: &[f64] = &[
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.3,
    -2.6,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MAX,
    f64::MIN,
    f64::MIN_POSITIVE,
    5e-324,
    1e300,
    -1e300,
    1e-12,
    std::f64::consts::PI,
];

const INTS: &[i64] = &[
    0,
    1,
    -1,
    2,
    8,
    96,
    u32::MAX as i64,
    u32::MAX as i64 + 1,
    i64::MAX,
    i64::MIN,
];

fn float() -> impl Strategy<Value = f64> {
    prop_oneof![
        2 => proptest::sample::select(FLOATS),
        2 => -3.0..3.0f64,
        1 => proptest::num::f64::ANY,
    ]
}

/// A random leaf value.
fn leaf() -> impl Strategy<Value = Value> {
    prop_oneof![
        3 => float().prop_map(Value::Float),
        1 => proptest::sample::select(INTS).prop_map(Value::Integer),
        1 => any::<bool>().prop_map(Value::Boolean),
        2 => proptest::sample::select(WORDS).prop_map(|s| Value::String(s.to_owned())),
        2 => proptest::collection::vec(float(), 0..4)
            .prop_map(|v| Value::Array(v.into_iter().map(Value::Float).collect())),
        1 => proptest::collection::vec(proptest::collection::vec(float(), 2), 0..5).prop_map(|v| {
            Value::Array(
                v.into_iter()
                    .map(|p| Value::Array(p.into_iter().map(Value::Float).collect()))
                    .collect(),
            )
        }),
    ]
}

/// A random key/value tree (tables of schema keys, arrays, leaves), depth <= 4.
fn tree() -> impl Strategy<Value = Value> {
    leaf().prop_recursive(4, 48, 8, |inner| {
        prop_oneof![
            3 => proptest::collection::vec((proptest::sample::select(KEYS), inner.clone()), 0..8)
                .prop_map(|kv| {
                    Value::Table(kv.into_iter().map(|(k, v)| (k.to_owned(), v)).collect())
                }),
            1 => proptest::collection::vec(inner, 0..4).prop_map(Value::Array),
        ]
    })
}

/// One edit of a value tree. `at` picks the node (modulo the node count).
#[derive(Clone, Debug)]
enum Mutation {
    Replace {
        at: usize,
        with: Value,
    },
    Delete {
        at: usize,
    },
    Insert {
        at: usize,
        key: &'static str,
        with: Value,
    },
    Scale {
        at: usize,
        by: f64,
    },
    Duplicate {
        at: usize,
    },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let at = any::<usize>();
    prop_oneof![
        4 => (at, leaf()).prop_map(|(at, with)| Mutation::Replace { at, with }),
        2 => at.prop_map(|at| Mutation::Delete { at }),
        2 => (at, proptest::sample::select(KEYS), leaf())
            .prop_map(|(at, key, with)| Mutation::Insert { at, key, with }),
        3 => (at, float()).prop_map(|(at, by)| Mutation::Scale { at, by }),
        1 => at.prop_map(|at| Mutation::Duplicate { at }),
    ]
}

/// Number of nodes of `v` (itself included), preorder.
fn count(v: &Value) -> usize {
    1 + match v {
        Value::Table(t) => t.values().map(count).sum(),
        Value::Array(a) => a.iter().map(count).sum(),
        _ => 0,
    }
}

/// The `n`-th node of `v` in preorder.
fn node_mut(v: &mut Value, n: usize) -> Option<&mut Value> {
    fn go<'a>(v: &'a mut Value, n: &mut usize) -> Option<&'a mut Value> {
        if *n == 0 {
            return Some(v);
        }
        *n -= 1;
        match v {
            Value::Table(t) => t.iter_mut().find_map(|(_, c)| go(c, n)),
            Value::Array(a) => a.iter_mut().find_map(|c| go(c, n)),
            _ => None,
        }
    }
    let mut n = n;
    go(v, &mut n)
}

fn apply(v: &mut Value, m: &Mutation) {
    let n = count(v);
    match m {
        Mutation::Replace { at, with } => {
            // Never the root: a non-table document is tested by `tree_values`.
            if let Some(node) = node_mut(v, 1 + at % (n - 1).max(1)) {
                *node = with.clone();
            }
        }
        Mutation::Delete { at } => {
            if let Some(node) = node_mut(v, at % n) {
                match node {
                    Value::Table(t) if !t.is_empty() => {
                        let k = t.keys().nth(at % t.len()).unwrap().clone();
                        t.remove(&k);
                    }
                    Value::Array(a) if !a.is_empty() => {
                        a.remove(at % a.len());
                    }
                    _ => {}
                }
            }
        }
        Mutation::Insert { at, key, with } => {
            if let Some(node) = node_mut(v, at % n) {
                match node {
                    Value::Table(t) => {
                        t.insert((*key).to_owned(), with.clone());
                    }
                    Value::Array(a) => a.push(with.clone()),
                    _ => {}
                }
            }
        }
        Mutation::Scale { at, by } => {
            if let Some(node) = node_mut(v, at % n) {
                match node {
                    Value::Float(x) => *x *= by,
                    Value::Integer(i) => *node = Value::Float(*i as f64 * by),
                    _ => {}
                }
            }
        }
        Mutation::Duplicate { at } => {
            if let Some(Value::Array(a)) = node_mut(v, at % n) {
                if let Some(first) = a.first().cloned() {
                    a.push(first);
                }
            }
        }
    }
}

/// Parses `value` both ways, checks the invariants, runs an accepted scenario.
fn check_value(value: &Value) -> Result<(), TestCaseError> {
    let from_value = Scenario::from_value(value);
    if let Err(e) = &from_value {
        prop_assert!(!e.to_string().is_empty());
        let typed = !matches!(e, ScenarioError::Syntax { .. } | ScenarioError::Io { .. });
        prop_assert!(typed, "{e:?}");
    }
    // The same document as text (when TOML can spell it: a table at the root).
    if let Value::Table(t) = value {
        if let Ok(text) = toml::to_string(t) {
            let from_text = Scenario::from_toml_str(&text);
            match (&from_value, &from_text) {
                (Ok(a), Ok(b)) => {
                    prop_assert_eq!(format!("{a:?}"), format!("{b:?}"));
                }
                (Err(a), Err(b)) => {
                    // Same key and kind; messages may differ where the text carries a
                    // type the value does not (e.g. an integer written as a float).
                    prop_assert_eq!(a.key(), b.key(), "{} vs {}", a, b);
                }
                _ => prop_assert!(false, "value {from_value:?} but text {from_text:?}\n{text}"),
            }
        }
    }
    if let Ok(s) = from_value {
        run_cheaply(s)?;
    }
    Ok(())
}

/// Runs an accepted scenario cut down to at most 0.25 s, 2 kHz, 4 substeps (a coarse
/// harmonic field), and checks what it reports.
fn run_cheaply(mut s: Scenario) -> Result<(), TestCaseError> {
    let sim = &mut s.sim;
    sim.duration = sim.duration.min(0.25);
    sim.control_rate = sim.control_rate.min(2000.0);
    sim.substeps = sim.substeps.min(4);
    if let ControllerConfig::Harmonic(h) = &mut s.controller {
        h.grid = h.grid.clamp(8, 32);
        h.max_panel_len = h.max_panel_len.max(0.05);
        sim.replan_period = sim.replan_period.map(|p| p.max(0.1));
    }
    let duration = sim.duration;
    let dt = 1.0 / sim.control_rate;
    match s.run() {
        Err(e) => prop_assert!(!e.to_string().is_empty()),
        Ok(r) => {
            let m = &r.metrics;
            let t = m.stop_reason.time();
            prop_assert!(
                t.is_finite() && t <= duration + dt + 1e-9,
                "{t} > {duration}"
            );
            if !matches!(m.stop_reason, StopReason::Diverged { .. }) {
                prop_assert!(r.final_state.is_finite(), "{:?}", r.final_state);
                prop_assert!(!m.final_error.is_nan());
                for x in [m.joint_path_length, m.tip_path_length, m.max_torque_step]
                    .into_iter()
                    .chain(m.peak_torque)
                    .chain(m.rms_torque)
                {
                    prop_assert!(x.is_finite(), "metrics {m:?}");
                }
                prop_assert!(!m.min_clearance.is_nan() && !m.max_penetration.is_nan());
                let traj = &r.trajectory;
                for k in 0..traj.len() {
                    let ok = traj.q[k].iter().chain(&traj.tau[k]).all(|v| v.is_finite());
                    prop_assert!(ok, "row {k}: q {:?} tau {:?}", traj.q[k], traj.tau[k]);
                }
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(256))]

    /// Random key/value trees, at the root or under the schema's required keys.
    #[test]
    fn tree_values(root in tree(), controller in tree(), start in tree(), goal in tree()) {
        check_value(&root)?;
        let mut t = toml::Table::new();
        t.insert("controller".into(), controller);
        t.insert("start".into(), start);
        t.insert("goal".into(), goal);
        check_value(&Value::Table(t))?;
    }

    /// One to four mutations of a shipped scenario.
    #[test]
    fn mutated_shipped_scenarios(
        file in any::<usize>(),
        mutations in proptest::collection::vec(mutation(), 1..5),
    ) {
        let files = shipped_texts();
        let (_, text) = &files[file % files.len()];
        let mut value = Value::Table(toml::from_str(text).unwrap());
        for m in &mutations {
            apply(&mut value, m);
        }
        check_value(&value)?;
    }

    /// Byte edits of a shipped scenario's text: only typed errors (mostly `Syntax`, with
    /// a line and column inside the text).
    #[test]
    fn mutated_text(
        file in any::<usize>(),
        edits in proptest::collection::vec((any::<usize>(), any::<u8>(), 0u8..3), 1..8),
    ) {
        let files = shipped_texts();
        let mut bytes = files[file % files.len()].1.clone().into_bytes();
        for (at, byte, op) in edits {
            let i = at % (bytes.len() + 1);
            match op {
                0 => bytes.insert(i, byte),
                1 if i < bytes.len() => { bytes.remove(i); }
                _ if i < bytes.len() => bytes[i] = byte,
                _ => {}
            }
        }
        let text = String::from_utf8_lossy(&bytes).into_owned();
        match Scenario::from_toml_str(&text) {
            Err(ScenarioError::Syntax { line, column, message }) => {
                prop_assert!(!message.is_empty());
                prop_assert!(line <= text.lines().count() + 1, "line {line}");
                prop_assert!(column <= text.len() + 1);
            }
            Err(e) => prop_assert!(!e.to_string().is_empty()),
            Ok(s) => run_cheaply(s)?,
        }
    }
}

#[test]
fn shipped_scenarios_survive_the_harness() {
    // The harness itself accepts every shipped file unchanged.
    for (path, text) in shipped_texts() {
        let s = Scenario::from_toml_str(&text).unwrap_or_else(|e| panic!("{path:?}: {e}"));
        run_cheaply(s).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    }
}

const MINIMAL: &str =
    "[controller]\nkind = \"fuzzy\"\n[start]\nq = [1.0, 0.3]\n[goal]\nq = [-1.0, 0.3]\n";

/// Found by this fuzzing: `substeps` had no upper bound, so `substeps = 4294967295`
/// validated and made a run of 4e12 plant steps per simulated second (an effectively
/// infinite loop). Now `duration * control_rate * substeps <= 1e9` (MAX_PLANT_STEPS).
#[test]
fn unbounded_plant_work_is_rejected() {
    for sim in [
        "substeps = 4294967295",
        "duration = 1e5\ncontrol_rate = 1000.0\nsubsteps = 1000",
    ] {
        let e = Scenario::from_toml_str(&format!("{MINIMAL}[sim]\n{sim}\n")).unwrap_err();
        assert!(
            matches!(&e, ScenarioError::Invalid { key, .. } if key == "sim.substeps"),
            "{e:?}"
        );
    }
    // The bound leaves room: 30 s at 1 kHz with 1000 substeps is 3e7 steps.
    Scenario::from_toml_str(&format!("{MINIMAL}[sim]\nsubsteps = 1000\n")).unwrap();
}

/// Found by this fuzzing: `random_scene` drew start and goal configurations in a `loop`
/// until one was not folded onto link 1, so a `q_range` holding only folded
/// configurations never returned. Now it gives up after `max_attempts` draws and the
/// scene fails validation instead.
#[test]
fn random_scene_with_only_folded_configurations_terminates() {
    use arm_dyn::scenario::scene_gen::{random_scene, SceneGenConfig};
    let pi = std::f64::consts::PI;
    let config = SceneGenConfig {
        q_range: [(0.0, 0.0), (pi, pi)],
        ..SceneGenConfig::default()
    };
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(random_scene(7, &config));
    });
    let scene = rx
        .recv_timeout(std::time::Duration::from_secs(20))
        .expect("random_scene returned");
    let e = scene.validate().unwrap_err();
    assert!(e.to_string().contains("self-collision"), "{e}");
    // Sensible configurations are unaffected.
    random_scene(7, &SceneGenConfig::default())
        .validate()
        .unwrap();
}

/// `grid = 1000000` (1e12 clearance samples) or `max_panel_len = 1e-300` once validated
/// and then exhausted memory or time; they are now typed errors (MAX_GRID, MIN_PANEL_LEN).
#[test]
fn unbounded_harmonic_field_is_rejected() {
    for extra in ["grid = 1000000", "max_panel_len = 1e-300"] {
        let text = MINIMAL.replace("kind = \"fuzzy\"", &format!("kind = \"harmonic\"\n{extra}"));
        assert!(Scenario::from_toml_str(&text).is_err(), "{extra} accepted");
    }
}
