//! Laws of the generic two-input grid: fast path vs full evaluation, fallback,
//! NaN, saturation, range of the output, validation.

#![allow(clippy::needless_range_loop)] // index loops mirror the table notation

use fuzzy_core::{FuzzyError, Membership, SugenoGrid};
use num_traits::Float;
use proptest::prelude::*;

fn tri<T: Float>(a: f64, b: f64, c: f64) -> Membership<T> {
    Membership::triangle(cast(a), cast(b), cast(c)).unwrap()
}
fn cast<T: Float>(x: f64) -> T {
    T::from(x).unwrap()
}

/// Non-uniform partition with shoulder ends (saturating).
fn sets_a<T: Float>() -> [Membership<T>; 4] {
    [
        Membership::left_shoulder(cast(-2.0), cast(-0.5)).unwrap(),
        tri(-2.0, -0.5, 0.7),
        tri(-0.5, 0.7, 3.0),
        Membership::right_shoulder(cast(0.7), cast(3.0)).unwrap(),
    ]
}

/// Partition with triangular ends: one with a sloped outer side, one one-sided.
fn sets_b<T: Float>() -> [Membership<T>; 5] {
    [
        tri(-1.5, -1.0, 0.0),
        tri(-1.0, 0.0, 0.2),
        tri(0.0, 0.2, 1.0),
        tri(0.2, 1.0, 2.5),
        tri(1.0, 2.5, 2.5),
    ]
}

const TABLE: [[f64; 5]; 4] = [
    [0.3, -1.2, 2.5, 0.0, 4.0],
    [-3.0, 0.7, 1.1, -0.4, 2.2],
    [5.0, 0.05, -2.0, 3.3, -1.0],
    [0.9, 1.9, -0.6, 0.0, 1.4],
];
const MAX_ABS: f64 = 5.0;

fn grid<T: Float>() -> SugenoGrid<T, 4, 5> {
    SugenoGrid::new(sets_a(), sets_b(), TABLE.map(|r| r.map(cast::<T>)))
        .unwrap()
        .with_fallback(cast(42.0))
        .unwrap()
}

fn tol<T: Float>(ulps: f64) -> f64 {
    ulps * T::epsilon().to_f64().unwrap() * MAX_ABS
}

#[test]
fn fast_path_detected_only_for_partitions() {
    assert!(grid::<f64>().has_fast_path());
    assert!(grid::<f32>().has_fast_path());
    let mut a = sets_a::<f64>();
    a[1] = Membership::gaussian(-0.5, 0.5).unwrap();
    assert!(!SugenoGrid::new(a, sets_b(), TABLE).unwrap().has_fast_path());
    let mut a = sets_a::<f64>();
    a[2] = tri(-0.5, 0.7, 2.9); // right foot misses the next peak
    assert!(!SugenoGrid::new(a, sets_b(), TABLE).unwrap().has_fast_path());
    let mut a = sets_a::<f64>();
    a[2] = Membership::trapezoid(-0.5, 0.6, 0.8, 3.0).unwrap(); // a plateau
    assert!(!SugenoGrid::new(a, sets_b(), TABLE).unwrap().has_fast_path());
    let mut b = sets_b::<f64>();
    b.swap(1, 2); // unsorted
    assert!(!SugenoGrid::new(sets_a(), b, TABLE).unwrap().has_fast_path());
    // A trapezoid without plateau counts as a triangle.
    let mut a = sets_a::<f64>();
    a[2] = Membership::trapezoid(-0.5, 0.7, 0.7, 3.0).unwrap();
    assert!(SugenoGrid::new(a, sets_b(), TABLE).unwrap().has_fast_path());
}

fn dense_worst<T: Float>() -> f64 {
    let g = grid::<T>();
    let n = 401;
    let mut worst = 0.0f64;
    for i in 0..n {
        let a = -3.0 + 7.0 * i as f64 / (n - 1) as f64;
        for j in 0..n {
            let b = -2.0 + 5.0 * j as f64 / (n - 1) as f64;
            let (a, b) = (cast::<T>(a), cast::<T>(b));
            let fast = g.eval(a, b);
            let full = g.eval_full(a, b);
            assert_eq!(
                g.eval_checked(a, b).is_some(),
                g.eval_with_weights(a, b).fired,
                "fired flags differ at ({:?}, {:?})",
                a.to_f64(),
                b.to_f64()
            );
            worst = worst.max((fast - full).abs().to_f64().unwrap());
        }
    }
    worst
}

#[test]
fn fast_path_agrees_with_full_evaluation_on_a_dense_grid() {
    let w64 = dense_worst::<f64>();
    let w32 = dense_worst::<f32>();
    eprintln!("generic grid fast vs full: f64 worst {w64:e}, f32 worst {w32:e}");
    assert!(w64 <= tol::<f64>(8.0), "f64 worst {w64:e}");
    assert!(w32 <= tol::<f32>(8.0), "f32 worst {w32:e}");
}

#[test]
fn exact_at_peaks_on_both_paths() {
    let g = grid::<f64>();
    let pa = [-2.0, -0.5, 0.7, 3.0];
    let pb = [-1.0, 0.0, 0.2, 1.0, 2.5];
    for (i, &a) in pa.iter().enumerate() {
        for (j, &b) in pb.iter().enumerate() {
            assert_eq!(g.eval(a, b), TABLE[i][j]);
            assert_eq!(g.eval_full(a, b), TABLE[i][j]);
        }
    }
}

#[test]
fn inputs_outside_universe_saturate() {
    // Shoulders saturate: far out equals the end peak, for every b.
    let g = grid::<f64>();
    for &b in &[-1.0, -0.3, 0.0, 0.5, 2.0, 2.5] {
        for far in [-3.0, -1e9, f64::NEG_INFINITY] {
            assert_eq!(g.eval(far, b), g.eval(-2.0, b));
            assert_eq!(g.eval_full(far, b), g.eval(-2.0, b));
        }
        for far in [3.5, 1e9, f64::INFINITY] {
            assert_eq!(g.eval(far, b), g.eval(3.0, b));
            assert_eq!(g.eval_full(far, b), g.eval(3.0, b));
        }
    }
}

#[test]
fn triangular_end_sets_fall_to_zero_and_the_fallback_applies() {
    let g = grid::<f64>();
    // Between the sloped outer foot (-1.5) and the first peak (-1.0) only set 0 of
    // b is active: the output equals its value at the peak.
    for &a in &[-2.0, 0.1, 2.0] {
        assert!((g.eval(a, -1.25) - g.eval(a, -1.0)).abs() <= tol::<f64>(4.0));
        assert!((g.eval_full(a, -1.25) - g.eval(a, -1.0)).abs() <= tol::<f64>(4.0));
        // Beyond it, and beyond the one-sided end at 2.5, nothing fires.
        for b in [
            -1.5,
            -7.0,
            2.5 + 1e-12,
            9.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ] {
            assert_eq!(g.eval(a, b), 42.0, "b = {b}");
            assert_eq!(g.eval_full(a, b), 42.0, "b = {b}");
            assert_eq!(g.eval_checked(a, b), None);
        }
    }
}

#[test]
fn split_at_zero_in_a_generic_grid_follows_the_sign_of_zero() {
    let a = [
        Membership::left_shoulder(-1.0, -0.5).unwrap(),
        tri(-1.0, -0.5, 0.0),
        tri(-0.5, 0.0, 0.0),
        tri(0.0, 0.0, 1.0),
        Membership::right_shoulder(0.0, 1.0).unwrap(),
    ];
    let b = [
        Membership::left_shoulder(0.0, 1.0).unwrap(),
        Membership::right_shoulder(0.0, 1.0).unwrap(),
    ];
    let table = [[1.0, 2.0], [3.0, 4.0], [5.0, 6.0], [7.0, 8.0], [9.0, 10.0]];
    let g = SugenoGrid::new(a, b, table).unwrap();
    assert_eq!(g.partitions().unwrap().0.split(), Some(2));
    assert_eq!(g.eval(-0.0, 0.0), 5.0);
    assert_eq!(g.eval(0.0, 0.0), 7.0);
    assert_eq!(g.eval_full(-0.0, 0.5), 5.5);
    assert_eq!(g.eval_full(0.0, 0.5), 7.5);
    for k in -400..=400 {
        let x = k as f64 / 300.0;
        for x in [x, -x] {
            for y in [0.0, 0.25, 1.0] {
                assert!((g.eval(x, y) - g.eval_full(x, y)).abs() <= 8.0 * f64::EPSILON * 10.0);
            }
        }
    }
}

#[test]
fn no_rule_fired_returns_fallback_not_nan() {
    // Sets with a gap: nothing covers a = 2.5.
    let a = [tri(0.0, 1.0, 2.0), tri(3.0, 4.0, 5.0)];
    let b = [Membership::left_shoulder(0.0, 1.0).unwrap()];
    let g = SugenoGrid::new(a, b, [[1.0], [2.0]]).unwrap();
    assert!(!g.has_fast_path());
    assert_eq!(g.fallback(), 0.0);
    assert_eq!(g.eval(2.5, 0.0), 0.0);
    let g = g.with_fallback(7.5).unwrap();
    assert_eq!(g.eval(2.5, 0.0), 7.5);
    assert_eq!(g.eval_full(2.5, 0.0), 7.5);
    assert_eq!(g.eval_checked(2.5, 0.0), None);
    let w = g.eval_with_weights(2.5, 0.0);
    assert!(!w.fired);
    assert_eq!(w.output, 7.5);
    assert_eq!(w.weight_sum, 0.0);
    assert_eq!(w.weights, [[0.0], [0.0]]);
    // Input b outside its only set: nothing fires either.
    assert_eq!(g.eval(1.0, 1.5), 7.5);
    // Where something fires, it is reported.
    assert_eq!(g.eval_checked(1.0, 0.0), Some(1.0));
    assert!(g.eval_with_weights(1.0, 0.0).fired);
    assert!(matches!(
        g.with_fallback(f64::INFINITY),
        Err(FuzzyError::NonFinite {
            param: "fallback",
            ..
        })
    ));
}

#[test]
fn eval_with_weights_reports_products_of_memberships() {
    let g = grid::<f64>();
    for &(a, b) in &[(0.1, 0.1), (-2.5, 2.0), (1.9, -1.2), (0.7, 0.2)] {
        let w = g.eval_with_weights(a, b);
        let mut sum = 0.0;
        for i in 0..4 {
            for j in 0..5 {
                // The engine's compiled memberships agree with Membership::eval
                // to a few ulp, and exactly where a membership is 0.
                let want = g.sets_a()[i].eval(a) * g.sets_b()[j].eval(b);
                if want == 0.0 {
                    assert_eq!(w.weights[i][j], 0.0);
                } else {
                    assert!((w.weights[i][j] - want).abs() <= 4.0 * f64::EPSILON);
                }
                sum += want;
            }
        }
        assert!(w.fired);
        assert!((w.weight_sum - sum).abs() <= 4.0 * f64::EPSILON);
        assert_eq!(w.output, g.eval_full(a, b));
        assert!(w.weights.iter().flatten().filter(|&&x| x > 0.0).count() <= 4);
    }
}

#[test]
fn grid_rejects_bad_tables_and_sets() {
    let mut t = TABLE;
    t[2][3] = f64::NAN;
    assert!(matches!(
        SugenoGrid::new(sets_a(), sets_b(), t),
        Err(FuzzyError::NonFinite { param: "table", .. })
    ));
    t[2][3] = f64::NEG_INFINITY;
    assert!(matches!(
        SugenoGrid::new(sets_a(), sets_b(), t),
        Err(FuzzyError::NonFinite { param: "table", .. })
    ));
    let mut a = sets_a::<f64>();
    a[1] = Membership::Triangle {
        a: 0.0,
        b: -1.0,
        c: 1.0,
    };
    assert_eq!(
        SugenoGrid::new(a, sets_b(), TABLE).unwrap_err(),
        FuzzyError::Unordered {
            param: "b",
            value: -1.0,
            bound_param: "a",
            bound: 0.0
        }
    );
    assert_eq!(
        SugenoGrid::<f64, 0, 5>::new([], sets_b(), []).unwrap_err(),
        FuzzyError::Empty { param: "sets_a" }
    );
    assert_eq!(
        SugenoGrid::<f64, 4, 0>::new(sets_a(), [], [[]; 4]).unwrap_err(),
        FuzzyError::Empty { param: "sets_b" }
    );
}

#[test]
fn huge_consequents_neither_overflow_nor_leave_their_range() {
    // Overlapping sets (weights sum to 2 per input) and consequents at +-MAX.
    let t = tri::<f64>(-1.0, 0.0, 1.0);
    let g = SugenoGrid::new([t, t], [t, t], [[f64::MAX, f64::MAX], [f64::MIN, f64::MIN]]).unwrap();
    for x in [-0.7, 0.0, 0.2] {
        let y = g.eval(x, 0.1);
        assert!(y.is_finite(), "{y}");
        assert!(y.abs() <= 1e-300 * f64::MAX, "{y}: the rows cancel");
    }
    let g = SugenoGrid::new([t], [t, t], [[f64::MAX, f64::MAX]]).unwrap();
    assert_eq!(g.eval(0.0, 0.0), f64::MAX);
    assert_eq!(g.eval_with_weights(0.3, -0.2).output, f64::MAX);
    // On the fast path, interpolating between MAX and MAX must not round up to inf.
    let g = SugenoGrid::new(sets_a(), sets_b(), [[f64::MAX; 5]; 4]).unwrap();
    assert!(g.has_fast_path());
    for k in 0..1000 {
        let (a, b) = (-2.5 + 0.006 * k as f64, -1.2 + 0.0037 * k as f64);
        assert_eq!(g.eval(a, b), f64::MAX, "({a}, {b})");
        assert_eq!(g.eval_full(a, b), f64::MAX, "({a}, {b})");
    }
    let t32 = tri::<f32>(-1.0, 0.0, 1.0);
    let g = SugenoGrid::new([t32, t32], [t32], [[f32::MAX], [f32::MAX]]).unwrap();
    assert_eq!(g.eval(0.0, 0.0), f32::MAX);
    // Scaling is by a power of two: exact, so peaks stay exact for ordinary tables.
    let g = SugenoGrid::new(sets_a(), sets_b(), TABLE.map(|r| r.map(|c| c * 1e300))).unwrap();
    assert_eq!(g.eval(0.7, 0.2), TABLE[2][2] * 1e300);
    assert_eq!(g.eval_full(0.7, 0.2), TABLE[2][2] * 1e300);
}

#[test]
fn eval_slice_matches_eval() {
    let g = grid::<f32>();
    let a = [-3.0, 0.0, 0.5, f32::NAN];
    let b = [0.0, -0.0, 9.0, 0.1];
    let mut out = [0.0; 4];
    g.eval_slice(&a, &b, &mut out).unwrap();
    for k in 0..4 {
        assert_eq!(out[k], g.eval(a[k], b[k]));
    }
    assert_eq!(out[3], 42.0);
}

fn any_set() -> impl Strategy<Value = Membership<f64>> {
    let pts = prop::array::uniform4(-3.0..3.0f64).prop_map(|mut p| {
        p.sort_by(f64::total_cmp);
        p
    });
    (0..6usize, pts, 0.05..2.0f64).prop_map(|(kind, p, s)| {
        match kind {
            0 => Membership::triangle(p[0], p[1], p[3]),
            1 => Membership::trapezoid(p[0], p[1], p[2], p[3]),
            2 => Membership::left_shoulder(p[0], p[2]),
            3 => Membership::right_shoulder(p[1], p[3]),
            4 => Membership::triangle(p[0], p[0], p[2]),
            _ => Membership::gaussian(p[2], s),
        }
        .unwrap()
    })
}

fn any_grid() -> impl Strategy<Value = SugenoGrid<f64, 3, 4>> {
    (
        prop::array::uniform3(any_set()),
        prop::array::uniform4(any_set()),
        prop::array::uniform3(prop::array::uniform4(-2.0..2.0f64)),
        -1.0..1.0f64,
    )
        .prop_map(|(a, b, t, fb)| SugenoGrid::new(a, b, t).unwrap().with_fallback(fb).unwrap())
}

fn any_input() -> impl Strategy<Value = f64> {
    prop_oneof![
        10 => -4.0..4.0f64,
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
    ]
}

proptest! {
    #[test]
    fn fast_path_agrees_with_full_evaluation(a in any_input(), b in any_input()) {
        let g = grid::<f64>();
        let (fast, full) = (g.eval(a, b), g.eval_full(a, b));
        prop_assert!((fast - full).abs() <= tol::<f64>(8.0), "({}, {}): fast {} full {}", a, b, fast, full);
        let g = grid::<f32>();
        let (a, b) = (a as f32, b as f32);
        let (fast, full) = (g.eval(a, b), g.eval_full(a, b));
        prop_assert!(((fast - full).abs() as f64) <= tol::<f32>(8.0), "f32 ({}, {}): fast {} full {}", a, b, fast, full);
    }

    #[test]
    fn output_stays_within_consequents(g in any_grid(), a in any_input(), b in any_input()) {
        let w = g.eval_with_weights(a, b);
        let y = g.eval(a, b);
        prop_assert_eq!(y, g.eval_full(a, b));
        if w.fired {
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for (i, row) in w.weights.iter().enumerate() {
                for (j, &x) in row.iter().enumerate() {
                    if x > 0.0 {
                        lo = lo.min(g.table()[i][j]);
                        hi = hi.max(g.table()[i][j]);
                    }
                }
            }
            let slack = 16.0 * f64::EPSILON * 2.0;
            prop_assert!(y >= lo - slack && y <= hi + slack, "{} not in [{}, {}]", y, lo, hi);
        } else {
            prop_assert_eq!(y, g.fallback());
        }
    }

    #[test]
    fn nan_input_never_yields_nan(g in any_grid(), x in any_input(), which in 0..3usize) {
        let (a, b) = match which {
            0 => (f64::NAN, x),
            1 => (x, f64::NAN),
            _ => (f64::NAN, f64::NAN),
        };
        prop_assert_eq!(g.eval(a, b), g.fallback());
        prop_assert_eq!(g.eval_full(a, b), g.fallback());
        prop_assert_eq!(g.eval_checked(a, b), None);
        let w = g.eval_with_weights(a, b);
        prop_assert!(!w.fired && w.output == g.fallback());
        prop_assert!(!w.weights.iter().flatten().any(|v| v.is_nan()));
        // And no finite or infinite input gives NaN either.
        prop_assert!(!g.eval(x, x).is_nan());
    }
}
