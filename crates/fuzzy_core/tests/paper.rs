//! Laws of the paper preset (section IV.C, Table 2, docs/design.md section 3).

#![allow(clippy::needless_range_loop)] // index loops mirror the table notation

use fuzzy_core::paper::{self, TABLE_2};
use fuzzy_core::{paper_rule_base, FuzzyError, Membership, PaperFis, D_LABELS, E_LABELS};
use proptest::prelude::*;

/// The two per-joint parameter sets of docs/design.md section 3 plus a lopsided one.
const PARAMS: [(f64, f64, f64); 3] = [(1.5, 0.05, 0.15), (3.0, 0.20, 0.35), (0.7, 0.3, 2.9)];

fn fis(k: usize) -> PaperFis<f64> {
    let (e, m, f) = PARAMS[k];
    paper_rule_base(e, m, f).unwrap()
}

fn fis32(k: usize) -> PaperFis<f32> {
    let (e, m, f) = PARAMS[k];
    paper_rule_base(e as f32, m as f32, f as f32).unwrap()
}

/// Table 2 typed in again from the paper, independently of the crate's constant.
const PRINTED: [[f64; 6]; 5] = [
    [0.1, -0.3, -0.5, 0.5, 0.3, 0.3],
    [0.1, -0.001, -0.3, 0.3, 0.3, 0.1],
    [0.0, 0.0, -0.1, 0.1, 0.0, 0.0],
    [-0.1, -0.3, -0.3, 0.3, 0.001, -0.1],
    [-0.3, -0.3, -0.5, 0.5, 0.3, -0.1],
];

/// Peak of each e set, and of each d set with the sign of zero that selects it.
fn e_peaks(e: f64) -> [f64; 5] {
    [-e, -e / 2.0, 0.0, e / 2.0, e]
}
fn d_peaks(m: f64, f: f64) -> [f64; 6] {
    [-f, -m, -0.0, 0.0, m, f]
}

/// Rounding tolerance for comparing two evaluations of the same law: a few ulp
/// of the largest consequent (0.5).
fn tol<T: num_traits::Float>(ulps: f64) -> f64 {
    ulps * T::epsilon().to_f64().unwrap() * 0.5
}

#[test]
fn table_constant_is_table_2_as_printed_and_table_1_in_labels() {
    assert_eq!(TABLE_2, PRINTED);
    use paper::{LB, LS, LVB, LVS, RB, RS, RVB, RVS, Z};
    assert_eq!(
        [LVB, LB, LS, LVS, Z, RVS, RS, RB, RVB],
        [0.5, 0.3, 0.1, 0.001, 0.0, -0.001, -0.1, -0.3, -0.5]
    );
    // Table 1, row BN: LS RB RVB LVB LB LB.
    assert_eq!(TABLE_2[0], [LS, RB, RVB, LVB, LB, LB]);
    assert_eq!(E_LABELS, ["BN", "SN", "Z", "SP", "BP"]);
    assert_eq!(D_LABELS, ["FL", "L", "CL", "CR", "R", "FR"]);
    assert_eq!(fis(0).grid().table(), &PRINTED);
}

#[test]
fn exact_values_at_grid_peaks_equal_table_2() {
    for k in 0..PARAMS.len() {
        let (e, m, f) = PARAMS[k];
        let (fis, fis32) = (fis(k), fis32(k));
        for (i, &ei) in e_peaks(e).iter().enumerate() {
            for (j, &dj) in d_peaks(m, f).iter().enumerate() {
                let want = PRINTED[i][j];
                let at = format!("{}/{} at e = {ei}, d = {dj}", E_LABELS[i], D_LABELS[j]);
                assert_eq!(fis.eval(ei, dj), want, "fast {at}");
                assert_eq!(fis.eval_full(ei, dj), want, "full {at}");
                assert_eq!(fis.grid().eval(ei, dj), want, "grid {at}");
                let w32 = want as f32;
                let (e32, d32) = (ei as f32, dj as f32);
                assert_eq!(fis32.eval(e32, d32), w32, "f32 fast {at}");
                assert_eq!(fis32.eval_full(e32, d32), w32, "f32 full {at}");
            }
        }
    }
}

#[test]
fn preset_is_built_from_the_specified_sets() {
    let (e, m, f) = PARAMS[0];
    let g = *fis(0).grid();
    let h = e / 2.0;
    assert_eq!(
        g.sets_a(),
        &[
            Membership::left_shoulder(-e, -h).unwrap(),
            Membership::triangle(-e, -h, 0.0).unwrap(),
            Membership::triangle(-h, 0.0, h).unwrap(),
            Membership::triangle(0.0, h, e).unwrap(),
            Membership::right_shoulder(h, e).unwrap(),
        ]
    );
    assert_eq!(
        g.sets_b(),
        &[
            Membership::left_shoulder(-f, -m).unwrap(),
            Membership::triangle(-f, -m, 0.0).unwrap(),
            Membership::triangle(-m, 0.0, 0.0).unwrap(),
            Membership::triangle(0.0, 0.0, m).unwrap(),
            Membership::triangle(0.0, m, f).unwrap(),
            Membership::right_shoulder(m, f).unwrap(),
        ]
    );
    // The generic grid recognises both partitions, d split at zero between CL and CR.
    let (pe, pd) = g.partitions().expect("fast path");
    assert_eq!(pe.split(), None);
    assert_eq!(pd.split(), Some(2));
}

#[test]
fn each_side_of_d_and_all_of_e_are_partitions_of_unity() {
    let (e, _, f) = PARAMS[1];
    let g = *fis(1).grid();
    let n = 4001;
    for k in 0..n {
        let x = -1.5 * e + 3.0 * e * k as f64 / (n - 1) as f64;
        let s: f64 = g.sets_a().iter().map(|s| s.eval(x)).sum();
        assert!((s - 1.0).abs() <= 2.0 * f64::EPSILON, "e = {x}: {s}");
        let d = -1.5 * f + 3.0 * f * k as f64 / (n - 1) as f64;
        let mu: Vec<f64> = g.sets_b().iter().map(|s| s.eval(d)).collect();
        let s: f64 = mu.iter().sum();
        assert!((s - 1.0).abs() <= 2.0 * f64::EPSILON, "d = {d}: {s}");
        // Left sets never fire right of zero and vice versa.
        if d > 0.0 {
            assert_eq!(mu[0] + mu[1] + mu[2], 0.0, "d = {d}");
        } else if d < 0.0 {
            assert_eq!(mu[3] + mu[4] + mu[5], 0.0, "d = {d}");
        }
    }
}

#[test]
fn zero_clearance_takes_its_side_never_the_average() {
    for k in 0..PARAMS.len() {
        let fis = fis(k);
        let (e, _, _) = PARAMS[k];
        for &ei in &e_peaks(e) {
            let left = fis.eval(ei, -0.0);
            let right = fis.eval(ei, 0.0);
            let i = e_peaks(e).iter().position(|&p| p == ei).unwrap();
            assert_eq!(left, PRINTED[i][2]);
            assert_eq!(right, PRINTED[i][3]);
            assert_ne!(left, right);
            // The side's limit: continuous from the left into -0.0, from the right into +0.0.
            assert!((fis.eval(ei, -1e-12) - left).abs() < 1e-9);
            assert!((fis.eval(ei, 1e-12) - right).abs() < 1e-9);
            let w = fis.eval_with_weights(ei, -0.0);
            assert_eq!(w.weights[i][3], 0.0, "CR must not fire at -0.0");
            let w = fis.eval_with_weights(ei, 0.0);
            assert_eq!(w.weights[i][2], 0.0, "CL must not fire at +0.0");
        }
    }
}

#[test]
fn far_field_drives_toward_the_goal_when_fed_q_minus_qd() {
    // Erratum: with e_f = q - q_d the far columns must push q back toward q_d,
    // i.e. the torque has the sign of -e_f (positive torque increases q).
    let fis = fis(0);
    for &e_f in &[-2.0, -1.0, -0.3, 0.3, 1.0, 2.0] {
        for d in [f64::NEG_INFINITY, -1.0, 1.0, f64::INFINITY] {
            let t = fis.eval(e_f, d);
            assert!(t * e_f < 0.0, "e_f = {e_f}, d = {d}: t = {t}");
        }
        let t = fis.eval_unsensed(e_f);
        assert!(t * e_f < 0.0, "unsensed e_f = {e_f}: t = {t}");
    }
}

#[test]
fn inputs_outside_universe_saturate() {
    for k in 0..PARAMS.len() {
        let (e, m, f) = PARAMS[k];
        let fis = fis(k);
        let ep = e_peaks(e);
        let dp = d_peaks(m, f);
        for (i, far_e) in [
            (0, -1e3 * e),
            (0, f64::NEG_INFINITY),
            (4, 7.0 * e),
            (4, f64::INFINITY),
        ] {
            for &dj in &dp {
                let want = fis.eval(ep[i], dj);
                assert_eq!(fis.eval(far_e, dj), want);
                assert_eq!(fis.eval_full(far_e, dj), want);
            }
        }
        for (j, far_d) in [
            (0, -10.0 * f),
            (0, f64::NEG_INFINITY),
            (5, 1e9),
            (5, f64::INFINITY),
        ] {
            for (i, &ei) in ep.iter().enumerate() {
                assert_eq!(fis.eval(ei, far_d), PRINTED[i][j]);
                assert_eq!(fis.eval_full(ei, far_d), PRINTED[i][j]);
            }
        }
        // Interpolated e, saturated d.
        let x = 0.3 * e;
        assert_eq!(fis.eval(x, 5.0 * f), fis.eval(x, f));
        assert_eq!(fis.eval(x, f64::INFINITY), fis.eval(x, f));
    }
}

#[test]
fn nan_input_never_yields_nan() {
    let fis = fis(0).with_fallback(0.25).unwrap();
    for (e, d) in [
        (f64::NAN, 0.0),
        (0.1, f64::NAN),
        (f64::NAN, f64::NAN),
        (f64::NAN, -0.0),
    ] {
        assert_eq!(fis.eval(e, d), 0.25);
        assert_eq!(fis.eval_full(e, d), 0.25);
        assert_eq!(fis.grid().eval(e, d), 0.25);
        assert_eq!(fis.eval_checked(e, d), None);
        let w = fis.eval_with_weights(e, d);
        assert!(!w.fired);
        assert_eq!(w.output, 0.25);
        assert_eq!(w.weight_sum, 0.0);
    }
    assert_eq!(fis.eval_unsensed(f64::NAN), 0.25);
    assert_eq!(fis.eval_checked(0.1, 0.0), Some(fis.eval(0.1, 0.0)));
    // Default fallback is zero.
    assert_eq!(
        paper_rule_base(1.0, 0.1, 0.2).unwrap().eval(f64::NAN, 1.0),
        0.0
    );
    assert_eq!(fis32(0).eval(f32::NAN, 1.0), 0.0);
    assert!(matches!(
        fis.with_fallback(f64::NAN),
        Err(FuzzyError::NonFinite {
            param: "fallback",
            ..
        })
    ));
}

#[test]
fn bad_parameters_rejected_with_the_right_error_naming_the_parameter() {
    use FuzzyError::*;
    let inf = f64::INFINITY;
    assert_eq!(
        paper_rule_base(0.0, 0.1, 0.2).unwrap_err(),
        NotPositive {
            param: "E",
            value: 0.0
        }
    );
    assert_eq!(
        paper_rule_base(-1.0, 0.1, 0.2).unwrap_err(),
        NotPositive {
            param: "E",
            value: -1.0
        }
    );
    assert_eq!(
        paper_rule_base(inf, 0.1, 0.2).unwrap_err(),
        NonFinite {
            param: "E",
            value: inf
        }
    );
    assert!(matches!(
        paper_rule_base(f64::NAN, 0.1, 0.2),
        Err(NonFinite { param: "E", .. })
    ));
    assert_eq!(
        paper_rule_base(1.0, 0.0, 0.2).unwrap_err(),
        NotPositive {
            param: "Dm",
            value: 0.0
        }
    );
    assert_eq!(
        paper_rule_base(1.0, -0.1, 0.2).unwrap_err(),
        NotPositive {
            param: "Dm",
            value: -0.1
        }
    );
    assert!(matches!(
        paper_rule_base(1.0, f64::NAN, 0.2),
        Err(NonFinite { param: "Dm", .. })
    ));
    let unordered = |df: f64| Unordered {
        param: "Df",
        value: df,
        bound_param: "Dm",
        bound: 0.2,
    };
    assert_eq!(paper_rule_base(1.0, 0.2, 0.2).unwrap_err(), unordered(0.2));
    assert_eq!(paper_rule_base(1.0, 0.2, 0.1).unwrap_err(), unordered(0.1));
    assert_eq!(
        paper_rule_base(1.0, 0.2, inf).unwrap_err(),
        NonFinite {
            param: "Df",
            value: inf
        }
    );
    assert!(matches!(
        paper_rule_base(1.0, 0.2, f64::NAN),
        Err(NonFinite { param: "Df", .. })
    ));
    // Too small for the inverse widths to be finite.
    assert!(matches!(
        paper_rule_base(1e-310, 0.1, 0.2),
        Err(NonFinite { param: "2/E", .. })
    ));
    let dm = 3e-308_f64;
    let df = f64::from_bits(dm.to_bits() + 1); // Df - Dm is the smallest subnormal
    assert!(matches!(
        paper_rule_base(1.0, dm, df),
        Err(NonFinite {
            param: "1/(Df - Dm)",
            ..
        })
    ));
    assert!(paper_rule_base(1.0, 1.0, 1.0 + f64::EPSILON).is_ok());
    assert!(matches!(
        paper_rule_base(1e-39_f32, 0.1, 0.2),
        Err(NonFinite { param: "2/E", .. })
    ));
    // The message names the parameter.
    assert!(paper_rule_base(1.0, 0.2, 0.1)
        .unwrap_err()
        .to_string()
        .contains("`Df`"));
}

#[test]
fn eval_unsensed_is_the_mean_of_the_far_columns() {
    for k in 0..PARAMS.len() {
        let fis = fis(k);
        let (e, _, _) = PARAMS[k];
        for (i, &ei) in e_peaks(e).iter().enumerate() {
            assert_eq!(fis.eval_unsensed(ei), (PRINTED[i][0] + PRINTED[i][5]) / 2.0);
        }
        for n in 0..=400 {
            let x = -1.2 * e + 2.4 * e * n as f64 / 400.0;
            let mean = 0.5 * (fis.eval(x, f64::NEG_INFINITY) + fis.eval(x, f64::INFINITY));
            assert!((fis.eval_unsensed(x) - mean).abs() <= 1e-15, "e = {x}");
            assert_eq!(fis.eval_unsensed(-x), -fis.eval_unsensed(x));
        }
    }
    // Neither side is favoured: differs from both far columns where they differ.
    let fis = fis(0);
    assert_ne!(fis.eval_unsensed(-1.5), fis.eval(-1.5, -1.0));
    assert_ne!(fis.eval_unsensed(-1.5), fis.eval(-1.5, 1.0));
}

#[test]
fn fast_path_agrees_with_full_evaluation_on_a_dense_grid() {
    let mut worst64 = 0.0f64;
    let mut worst32 = 0.0f64;
    for k in 0..PARAMS.len() {
        let (e, _, f) = PARAMS[k];
        let (fis, fis32) = (fis(k), fis32(k));
        let n = 301;
        for a in 0..n {
            let x = -1.2 * e + 2.4 * e * a as f64 / (n - 1) as f64;
            for b in 0..n {
                let d = -1.2 * f + 2.4 * f * b as f64 / (n - 1) as f64;
                for d in [d, if d == 0.0 { -0.0 } else { d }] {
                    let fast = fis.eval(x, d);
                    let full = fis.eval_full(x, d);
                    let grid = fis.grid().eval(x, d);
                    worst64 = worst64.max((fast - full).abs()).max((grid - full).abs());
                    let (x32, d32) = (x as f32, d as f32);
                    let diff = (fis32.eval(x32, d32) - fis32.eval_full(x32, d32)).abs() as f64;
                    worst32 = worst32.max(diff);
                }
            }
        }
    }
    eprintln!("fast vs full, dense grid: f64 worst {worst64:e}, f32 worst {worst32:e}");
    assert!(worst64 <= tol::<f64>(8.0), "f64 worst {worst64:e}");
    assert!(worst32 <= tol::<f32>(8.0), "f32 worst {worst32:e}");
}

#[test]
fn at_peaks_exactly_one_rule_fires() {
    let (e, m, f) = PARAMS[0];
    let fis = fis(0);
    for (i, &ei) in e_peaks(e).iter().enumerate() {
        for (j, &dj) in d_peaks(m, f).iter().enumerate() {
            let w = fis.eval_with_weights(ei, dj);
            for (r, row) in w.weights.iter().enumerate() {
                for (c, &x) in row.iter().enumerate() {
                    assert_eq!(x, if (r, c) == (i, j) { 1.0 } else { 0.0 });
                }
            }
        }
    }
}

#[test]
fn eval_slice_matches_eval_and_checks_lengths() {
    let fis = fis(1);
    let e = [-4.0, -0.5, 0.0, 0.7, f64::NAN];
    let d = [-0.0, 0.0, 0.1, -0.3, 1.0];
    let mut out = [9.0; 5];
    fis.eval_slice(&e, &d, &mut out).unwrap();
    for k in 0..5 {
        assert_eq!(out[k], fis.eval(e[k], d[k]));
    }
    assert_eq!(
        fis.eval_slice(&e, &d[..4], &mut out),
        Err(FuzzyError::LengthMismatch {
            param: "b",
            len: 4,
            expected: 5
        })
    );
    assert_eq!(
        fis.eval_slice(&e, &d, &mut out[..3]),
        Err(FuzzyError::LengthMismatch {
            param: "out",
            len: 3,
            expected: 5
        })
    );
}

#[test]
fn output_is_continuous_along_lines_not_crossing_d_zero() {
    // Lipschitz bound of bilinear interpolation on each side: the largest step of
    // the table between neighbouring peaks over the smallest peak spacing.
    for k in 0..PARAMS.len() {
        let (e, m, f) = PARAMS[k];
        let fis = fis(k);
        let mut de = 0.0f64;
        let mut dd = 0.0f64;
        for i in 0..5 {
            for j in 0..6 {
                if i + 1 < 5 {
                    de = de.max((PRINTED[i + 1][j] - PRINTED[i][j]).abs());
                }
                if j + 1 < 6 && j != 2 {
                    dd = dd.max((PRINTED[i][j + 1] - PRINTED[i][j]).abs());
                }
            }
        }
        let le = de / (e / 2.0);
        let ld = dd / m.min(f - m);
        // Lines from (e0, d0) to (e1, d1) with d0, d1 of one sign.
        let lines = [
            (-2.0 * e, 0.5 * m, 2.0 * e, 3.0 * f),
            (2.0 * e, -3.0 * f, -2.0 * e, -1e-9),
            (-0.3 * e, -0.0, 0.9 * e, -2.0 * f),
            (0.1 * e, 0.0, -0.7 * e, 1.5 * f),
            (-e, -m, e, -m),
            (0.25 * e, 1e-12, 0.25 * e, 2.0 * f),
        ];
        for (e0, d0, e1, d1) in lines {
            let steps = 5000;
            let mut prev = fis.eval(e0, d0);
            for s in 1..=steps {
                let t = s as f64 / steps as f64;
                let (x, d) = (e0 + t * (e1 - e0), d0 + t * (d1 - d0));
                // Keep the sign of d along the line (its ends' sign).
                let d = if d == 0.0 { d0.signum() * 0.0 } else { d };
                let y = fis.eval(x, d);
                let bound = le * ((e1 - e0) / steps as f64).abs()
                    + ld * ((d1 - d0) / steps as f64).abs()
                    + 1e-12;
                assert!((y - prev).abs() <= bound, "jump {} at ({x}, {d})", y - prev);
                prev = y;
            }
        }
    }
}

#[test]
fn crossing_d_zero_is_the_cl_cr_jump() {
    // The complementary law: the only discontinuity is at d = 0, of size CR - CL.
    let fis = fis(0);
    for &x in &[-1.5, -0.4, 0.0, 0.2, 1.5] {
        let jump = fis.eval(x, 0.0) - fis.eval(x, -0.0);
        let cl = fis.eval(x, -0.0);
        assert!(jump > 0.1, "e = {x}: jump {jump}, CL {cl}");
    }
}

fn input(range: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        10 => -1.3 * range..1.3 * range,
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(range),
        1 => Just(-range),
        1 => Just(range / 2.0),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
    ]
}

fn params() -> impl Strategy<Value = (f64, f64, f64)> {
    (0.01..10.0f64, 0.001..1.0f64, 0.001..2.0f64).prop_map(|(e, m, extra)| (e, m, m + extra))
}

proptest! {
    #[test]
    fn paper_table_is_antisymmetric(k in 0..3usize, e in input(3.0), d in input(0.4)) {
        // t(-e, -d) = -t(e, d), with -(+0.0) = -0.0 mapping CR onto CL.
        let fis = fis(k);
        prop_assert_eq!(fis.eval(-e, -d), -fis.eval(e, d));
        prop_assert!((fis.eval_full(-e, -d) + fis.eval_full(e, d)).abs() <= tol::<f64>(4.0));
        let f32s = fis32(k);
        let (e, d) = (e as f32, d as f32);
        prop_assert_eq!(f32s.eval(-e, -d), -f32s.eval(e, d));
    }

    #[test]
    fn fast_path_agrees_with_full_evaluation(p in params(), u in -1.3..1.3f64, v in -1.3..1.3f64, neg_zero in any::<bool>()) {
        let (e_max, m, f) = p;
        let fis = paper_rule_base(e_max, m, f).unwrap();
        let mut d = v * f;
        if d == 0.0 && neg_zero { d = -0.0; }
        let e = u * e_max;
        let full = fis.eval_full(e, d);
        prop_assert!((fis.eval(e, d) - full).abs() <= tol::<f64>(8.0), "fast {} full {}", fis.eval(e, d), full);
        prop_assert!((fis.grid().eval(e, d) - full).abs() <= tol::<f64>(8.0));
        let fis32 = paper_rule_base(e_max as f32, m as f32, f as f32).unwrap();
        let (e, d) = (e as f32, d as f32);
        prop_assert!(((fis32.eval(e, d) - fis32.eval_full(e, d)).abs() as f64) <= tol::<f32>(8.0));
    }

    #[test]
    fn output_stays_within_consequents(k in 0..3usize, e in input(3.0), d in input(0.4)) {
        // Within the range of the fired rules' consequents (up to rounding).
        let fis = fis(k);
        let w = fis.eval_with_weights(e, d);
        prop_assert!(w.fired);
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        let mut fired = 0;
        for (i, row) in w.weights.iter().enumerate() {
            for (j, &x) in row.iter().enumerate() {
                if x > 0.0 {
                    fired += 1;
                    lo = lo.min(PRINTED[i][j]);
                    hi = hi.max(PRINTED[i][j]);
                }
            }
        }
        prop_assert!((1..=4).contains(&fired), "{} rules fired", fired);
        prop_assert!((w.weight_sum - 1.0).abs() <= 4.0 * f64::EPSILON);
        for y in [fis.eval(e, d), fis.eval_full(e, d), w.output] {
            prop_assert!(y >= lo - tol::<f64>(2.0) && y <= hi + tol::<f64>(2.0), "{} not in [{}, {}]", y, lo, hi);
        }
    }
}
