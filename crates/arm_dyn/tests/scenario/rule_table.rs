//! The fuzzy controller's optional `table` key: absent is Table 2 bit for bit; one 5 x 6
//! table or one per joint is read, run, written back and read back equal; bad shapes and
//! non-finite entries are rejected naming the key.

use arm_dyn::control::config::ControllerConfig;
use arm_dyn::control::fuzzy_reactive::{FuzzyGains, FuzzyReactive};
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::scenario::paper::PaperCase;
use arm_dyn::scenario::{Scenario, ScenarioError};
use arm_dyn::Vec2;
use fuzzy_core::paper::TABLE_2;

const BASE: &str = r#"
[start]
q = [1.0, 0.3]
[goal]
q = [-1.0, 0.3]
[sim]
duration = 0.5
"#;

fn rows(t: &[[f64; 6]; 5]) -> String {
    let r: Vec<String> = t
        .iter()
        .map(|r| format!("[{}]", r.map(|v| format!("{v:?}")).join(", ")))
        .collect();
    format!("[{}]", r.join(", "))
}

fn scaled(k: f64) -> [[f64; 6]; 5] {
    TABLE_2.map(|r| r.map(|v| v * k))
}

fn scenario(table: &str) -> Result<Scenario, ScenarioError> {
    Scenario::from_toml_str(&format!(
        "[controller]\nkind = \"fuzzy\"\ntable = {table}\n{BASE}"
    ))
}

fn gains(s: &Scenario) -> FuzzyGains {
    match s.controller {
        ControllerConfig::Fuzzy(g) => g,
        other => panic!("not fuzzy: {other:?}"),
    }
}

#[test]
fn the_paper_preset_has_no_table_and_table_2_given_explicitly_runs_bit_identically() {
    let paper = PaperCase::Case2.scenario();
    assert_eq!(gains(&paper).table, None);
    assert!(!paper.to_toml_string().unwrap().contains("table"));
    let mut explicit = paper.clone();
    if let ControllerConfig::Fuzzy(g) = &mut explicit.controller {
        g.table = Some([TABLE_2, TABLE_2]);
    }
    explicit.sim.duration = 3.0;
    let mut plain = paper;
    plain.sim.duration = 3.0;
    let (a, b) = (plain.run().unwrap(), explicit.run().unwrap());
    // Debug text: equal bits, NaN columns (no potential) included.
    assert!(format!("{:?}", a.trajectory) == format!("{:?}", b.trajectory));
    assert!(!a.trajectory.t.is_empty());
}

#[test]
fn one_table_for_both_joints_or_one_per_joint_is_read_and_written_back_equal() {
    let both = scenario(&rows(&scaled(0.5))).unwrap();
    assert_eq!(gains(&both).table, Some([scaled(0.5), scaled(0.5)]));
    let per = scenario(&format!(
        "[{}, {}]",
        rows(&scaled(0.5)),
        rows(&scaled(-2.0))
    ))
    .unwrap();
    assert_eq!(gains(&per).table, Some([scaled(0.5), scaled(-2.0)]));
    for s in [both, per] {
        let text = s.to_toml_string().unwrap();
        assert!(text.contains("table"), "{text}");
        assert_eq!(Scenario::from_toml_str(&text).unwrap(), s);
        assert_eq!(Scenario::from_value(&s.to_value().unwrap()).unwrap(), s);
    }
    // Integers are numbers too.
    let ints = [[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]; 5];
    let text = format!("[{}]", ["[1, 2, 3, 4, 5, 6]"; 5].join(", "));
    assert_eq!(gains(&scenario(&text).unwrap()).table, Some([ints, ints]));
}

#[test]
fn the_table_is_what_the_controller_outputs_at_the_peaks() {
    let t0 = scaled(0.5);
    let t1 = scaled(-1.5);
    let g = FuzzyGains {
        table: Some([t0, t1]),
        ..FuzzyGains::paper_defaults()
    };
    let c = FuzzyReactive::new(TwoLinkArm::paper(), g).unwrap();
    let [k0, k1] = g.torque_gain;
    let [e0, e1] = g.e_range;
    // Row BP (e_f = E), column FR (d = Df).
    let tau = c.fuzzy_torque(Vec2::new(e0, e1), [Some(g.d_far[0]), Some(g.d_far[1])]);
    assert_eq!(tau, Vec2::new(k0 * t0[4][5], k1 * t1[4][5]));
    // Row SN (e_f = -E/2), column CL (d = -0.0).
    let tau = c.fuzzy_torque(Vec2::new(-e0 / 2.0, -e1 / 2.0), [Some(-0.0), Some(-0.0)]);
    assert_eq!(tau, Vec2::new(k0 * t0[1][2], k1 * t1[1][2]));
    assert_eq!(c.rule_bases()[1].table(), &t1);
}

#[track_caller]
fn rejected(table: &str, key: &str, needle: &str) {
    let e = scenario(table).expect_err("should be rejected");
    assert_eq!(e.key(), key, "{e}");
    assert!(e.to_string().contains(needle), "{e}");
}

#[test]
fn wrong_shapes_and_non_finite_entries_are_rejected_naming_the_key() {
    rejected("[[1, 2, 3, 4, 5, 6]]", "controller.table", "5 x 6");
    rejected("1.0", "controller.table", "5 x 6");
    rejected(
        &format!("[{}]", ["[1, 2, 3, 4, 5]"; 5].join(", ")),
        "controller.table[0]",
        "5 x 6",
    );
    rejected(
        &format!(
            "[{}, {}, {}]",
            rows(&TABLE_2),
            rows(&TABLE_2),
            rows(&TABLE_2)
        ),
        "controller.table",
        "5 x 6",
    );
    let mut t = TABLE_2;
    t[2][3] = f64::NAN;
    let text = format!("[{}, {}]", rows(&TABLE_2), rows(&t)).replace("NaN", "nan");
    rejected(&text, "controller.table[1]", "finite");
}
