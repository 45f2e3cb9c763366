//! `paper_rule_base_with_table` and `paper_engine_with_table`: the paper's partitions with
//! another consequent table (a fitted rule base).

use fuzzy_core::engine::{paper_engine, paper_engine_with_table};
use fuzzy_core::paper::TABLE_2;
use fuzzy_core::{paper_rule_base, paper_rule_base_with_table, FuzzyError};

/// A table with no symmetry and no entry equal to a paper singleton.
fn odd_table() -> [[f64; 6]; 5] {
    let mut t = [[0.0; 6]; 5];
    for (i, row) in t.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = 0.37 * (i as f64) - 0.21 * (j as f64) + 0.013 * ((i * j) as f64) - 0.4;
        }
    }
    t
}

fn inputs() -> Vec<(f64, f64)> {
    let mut v = Vec::new();
    for a in -40..=40 {
        for b in -30..=30 {
            v.push((a as f64 * 0.05 + 0.0123, b as f64 * 0.0137 + 0.0031));
        }
    }
    v
}

#[test]
fn table_2_through_the_table_constructor_is_the_paper_preset_bit_for_bit() {
    let a = paper_rule_base(1.5_f64, 0.05, 0.15).unwrap();
    let b = paper_rule_base_with_table(1.5_f64, 0.05, 0.15, TABLE_2).unwrap();
    assert_eq!(a, b);
    assert_eq!(b.table(), &TABLE_2);
}

#[test]
fn a_custom_table_is_reproduced_at_the_peaks_and_interpolated_between_them() {
    let t = odd_table();
    let (e, m, f) = (1.5, 0.05, 0.15);
    let fis = paper_rule_base_with_table(e, m, f, t).unwrap();
    let ep = [-e, -e / 2.0, 0.0, e / 2.0, e];
    let dp = [-f, -m, -0.0, 0.0, m, f];
    for (i, &x) in ep.iter().enumerate() {
        for (j, &y) in dp.iter().enumerate() {
            assert_eq!(fis.eval(x, y), t[i][j], "peak ({i}, {j})");
        }
    }
    for (x, y) in inputs() {
        assert!((fis.eval(x, y) - fis.eval_full(x, y)).abs() < 1e-12);
    }
    // Unsensed: the mean of the far columns.
    assert_eq!(fis.eval_unsensed(e), (t[4][0] + t[4][5]) / 2.0);
}

#[test]
fn a_non_finite_entry_is_rejected_naming_the_table() {
    let mut t = TABLE_2;
    t[3][4] = f64::NAN;
    let err = paper_rule_base_with_table(1.5, 0.05, 0.15, t).unwrap_err();
    assert!(
        matches!(err, FuzzyError::NonFinite { param: "table", .. }),
        "{err:?}"
    );
}

#[test]
fn the_exported_engine_runs_the_custom_table() {
    // Table 2 gives the paper engine exactly; a custom table evaluates like the preset
    // away from d = 0 (where FLL has no signed zero).
    let (e, m, f) = (1.5, 0.05, 0.15);
    let paper = paper_engine(e, m, f).unwrap();
    let same = paper_engine_with_table(e, m, f, &TABLE_2).unwrap();
    assert_eq!(
        fuzzy_core::format::to_fll(&paper),
        fuzzy_core::format::to_fll(&same)
    );
    let t = odd_table();
    let engine = paper_engine_with_table(e, m, f, &t).unwrap();
    let fis = paper_rule_base_with_table(e, m, f, t).unwrap();
    for (x, y) in inputs() {
        let out = engine.evaluate(&[x, y]).unwrap()[0];
        assert!(
            (out - fis.eval(x, y)).abs() < 1e-12,
            "({x}, {y}): {out} vs {}",
            fis.eval(x, y)
        );
    }
    // And it survives FLL.
    let back = fuzzy_core::format::from_fll(&fuzzy_core::format::to_fll(&engine)).unwrap();
    assert_eq!(
        back.evaluate(&[0.3, 0.07]).unwrap(),
        engine.evaluate(&[0.3, 0.07]).unwrap()
    );
}
