//! Fuzzing the inference engines with proptest (cargo-fuzz needs a nightly toolchain,
//! which the project does not require): random membership parameters, random tables and
//! rule lists, and inputs that include NaN, +-inf, signed zeros, subnormals and values
//! near `MAX`, for `f64` and `f32`.
//!
//! What must hold for every case: constructors either succeed or return a typed
//! [`FuzzyError`] (never panic); a valid set's membership is a number in `[0, 1]`; an
//! engine's output is never NaN; a zero-order engine's output lies within its
//! consequents' range (it is a weighted average) or is the fallback; `eval`,
//! `eval_checked`, `eval_with_weights` and `eval_slice` agree.
//!
//! Case count: `PROPTEST_CASES` (proptest's own variable) sets it for every property
//! here; the default is modest so that `cargo test` stays quick. A long local run:
//! `PROPTEST_CASES=100000 cargo test --release -p fuzzy_core --test fuzz_inference`.

use fuzzy_core::{
    paper_rule_base, Consequent, FuzzyError, Membership, PaperFis, Rule, RuleList, SugenoGrid,
    TNorm,
};
use proptest::prelude::*;
use proptest::test_runner::Config;

/// The case count: `PROPTEST_CASES` if set, else `default`.
fn config(default: u32) -> Config {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default);
    Config {
        cases,
        max_shrink_iters: 4096,
        ..Config::default()
    }
}

/// Values a careless caller or a broken sensor produces.
const SPECIAL_F64: [f64; 20] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MAX,
    f64::MIN,
    f64::MIN_POSITIVE,
    -f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    1e-310,
    f64::EPSILON,
    1e300,
    -1e300,
    0.05,
    0.15,
    1.5,
];

/// Any `f64`: special values, small "sensible" values, and proptest's full range
/// (normal, subnormal, zero, infinite, NaN).
fn nasty() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => proptest::sample::select(&SPECIAL_F64[..]),
        4 => -3.0..3.0f64,
        3 => proptest::num::f64::ANY,
    ]
}

/// Mostly finite parameters (so that many constructions succeed), sometimes nasty.
fn param() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => -2.0..2.0f64,
        1 => -1e6..1e6f64,
        2 => nasty(),
    ]
}

/// A membership from one of the six constructors with random parameters, as the
/// constructor's result (errors included).
fn any_membership() -> impl Strategy<Value = Result<Membership<f64>, FuzzyError>> {
    (0usize..6, proptest::array::uniform4(param())).prop_map(|(kind, p)| {
        let mut s = p;
        // Sort half the time, so that ordered (valid) shapes are common.
        if kind % 2 == 0 && s.iter().all(|v| !v.is_nan()) {
            s.sort_by(|a, b| a.partial_cmp(b).unwrap());
        }
        match kind {
            0 => Membership::triangle(s[0], s[1], s[2]),
            1 => Membership::trapezoid(s[0], s[1], s[2], s[3]),
            2 => Membership::left_shoulder(s[0], s[1]),
            3 => Membership::right_shoulder(s[0], s[1]),
            4 => Membership::singleton(s[0]),
            _ => Membership::gaussian(s[0], s[1].abs()),
        }
    })
}

/// A membership that constructs (falls back to a plain triangle otherwise). Gaussians
/// narrower than `1 / MAX` are left out: see `tiny_sigma_gaussian_in_engine`.
fn valid_membership() -> impl Strategy<Value = Membership<f64>> {
    any_membership().prop_map(|m| match m {
        Ok(Membership::Gaussian { sigma, .. }) if sigma < 1e-300 => Membership::Triangle {
            a: -1.0,
            b: 0.0,
            c: 1.0,
        },
        Ok(m) => m,
        Err(_) => Membership::Triangle {
            a: -1.0,
            b: 0.0,
            c: 1.0,
        },
    })
}

/// Largest consequent magnitude fuzzed by the properties: `MAX / 81 / 2` would do for
/// a 9 x 9 grid; see `huge_consequents_overflow` for what happens above it.
const BIG: f64 = 1e300;

/// A consequent table entry: sensible, large, tiny or non-finite (rejected).
fn table_entry() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => -1.0..1.0f64,
        1 => proptest::sample::select(&[BIG, -BIG, 5e-324, f64::MIN_POSITIVE, -1e-310][..]),
        1 => nasty().prop_map(|v| if v.is_finite() { v.clamp(-BIG, BIG) } else { v }),
    ]
}

fn range_of(values: impl IntoIterator<Item = f64>) -> (f64, f64) {
    values
        .into_iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        })
}

/// `y` is a weighted average of consequents in `[lo, hi]` (with rounding slack) or
/// the fallback.
fn in_hull(y: f64, lo: f64, hi: f64, fallback: f64) -> bool {
    if y == fallback {
        return true;
    }
    let slack = 1e-9 * lo.abs().max(hi.abs()).max(1.0);
    // Near MAX the slack itself may overflow the range; an infinite output is outside.
    y.is_finite() && y >= lo - slack && y <= hi + slack
}

proptest! {
    #![proptest_config(config(2000))]

    /// Constructors never panic; valid sets give memberships in [0, 1] for any input.
    #[test]
    fn membership_is_total(m in any_membership(), xs in proptest::collection::vec(nasty(), 8)) {
        if let Ok(m) = m {
            prop_assert!(m.validate().is_ok());
            let (lo, hi) = m.support();
            prop_assert!(!lo.is_nan() && !hi.is_nan(), "{m:?} support {lo} {hi}");
            for x in xs {
                let mu = m.eval(x);
                prop_assert!((0.0..=1.0).contains(&mu), "{m:?}({x}) = {mu}");
                if x.is_nan() {
                    prop_assert_eq!(mu, 0.0);
                }
            }
        }
    }

    /// Hand-written (unvalidated) variants are rejected by `validate` with a typed
    /// error exactly when the constructor would reject them.
    #[test]
    fn validate_matches_constructors(p in proptest::array::uniform4(param())) {
        let cases = [
            (Membership::Triangle { a: p[0], b: p[1], c: p[2] }, Membership::triangle(p[0], p[1], p[2]).map(|_| ())),
            (Membership::Trapezoid { a: p[0], b: p[1], c: p[2], d: p[3] }, Membership::trapezoid(p[0], p[1], p[2], p[3]).map(|_| ())),
            (Membership::LeftShoulder { a: p[0], b: p[1] }, Membership::left_shoulder(p[0], p[1]).map(|_| ())),
            (Membership::RightShoulder { a: p[0], b: p[1] }, Membership::right_shoulder(p[0], p[1]).map(|_| ())),
            (Membership::Singleton { x: p[0] }, Membership::singleton(p[0]).map(|_| ())),
            (Membership::Gaussian { mean: p[0], sigma: p[1] }, Membership::gaussian(p[0], p[1]).map(|_| ())),
        ];
        for (m, built) in cases {
            // Debug strings: the errors carry the value, and NaN != NaN.
            prop_assert_eq!(format!("{:?}", m.validate()), format!("{built:?}"));
        }
    }

    /// A 3 x 4 grid of arbitrary sets and tables: never NaN, within the table's range or
    /// the fallback, and every entry point agrees.
    #[test]
    fn grid_3x4_is_total(
        sa in proptest::array::uniform3(valid_membership()),
        sb in proptest::array::uniform4(valid_membership()),
        table in proptest::array::uniform3(proptest::array::uniform4(table_entry())),
        fallback in table_entry(),
        inputs in proptest::collection::vec((nasty(), nasty()), 16),
    ) {
        check_grid(sa, sb, table, fallback, &inputs)?;
    }

    /// The largest grid (9 x 9), where overlapping sets stack up the most weight.
    #[test]
    fn grid_9x9_is_total(
        // Vectors, not nested array strategies: those value trees overflow the test
        // thread's stack.
        sa in proptest::collection::vec(valid_membership(), 9),
        sb in proptest::collection::vec(valid_membership(), 9),
        table in proptest::collection::vec(table_entry(), 81),
        inputs in proptest::collection::vec((nasty(), nasty()), 8),
    ) {
        let sa: [Membership<f64>; 9] = sa.try_into().unwrap();
        let sb: [Membership<f64>; 9] = sb.try_into().unwrap();
        let table: [[f64; 9]; 9] = std::array::from_fn(|i| std::array::from_fn(|j| table[9 * i + j]));
        check_grid(sa, sb, table, 0.0, &inputs)?;
    }

    /// Triangular partitions of unity (the fast path): the fast and the full
    /// evaluation agree to rounding for finite inputs, and both stay in range.
    #[test]
    fn partition_fast_path_agrees(
        steps_a in proptest::array::uniform4(1e-3..2.0f64),
        steps_b in proptest::array::uniform4(1e-3..2.0f64),
        start in -3.0..3.0f64,
        table in proptest::array::uniform5(proptest::array::uniform5(-1.0..1.0f64)),
        inputs in proptest::collection::vec((nasty(), nasty()), 16),
    ) {
        let sa = partition(start, steps_a);
        let sb = partition(-start, steps_b);
        let g = SugenoGrid::new(sa, sb, table).unwrap();
        prop_assert!(g.has_fast_path());
        let (lo, hi) = range_of(table.iter().flatten().copied());
        for &(a, b) in &inputs {
            let fast = g.eval(a, b);
            let full = g.eval_full(a, b);
            prop_assert!(in_hull(fast, lo, hi, 0.0), "fast {a} {b} -> {fast}");
            prop_assert!(in_hull(full, lo, hi, 0.0), "full {a} {b} -> {full}");
            if a.is_finite() && b.is_finite() {
                prop_assert!((fast - full).abs() <= 1e-9, "{a} {b}: fast {fast} full {full}");
            }
        }
    }

    /// The paper's preset with random (E, Dm, Df): construction is typed, outputs stay
    /// within the output singletons [-0.5, 0.5] for any input.
    #[test]
    fn paper_preset_is_total(
        e in param(), dm in param(), df in param(),
        inputs in proptest::collection::vec((nasty(), nasty()), 16),
    ) {
        match paper_rule_base(e, dm, df) {
            Err(err) => {
                // Every rejection names one of the three parameters (or a width of them).
                let named = matches!(
                    err,
                    FuzzyError::NonFinite { .. } | FuzzyError::NotPositive { .. } | FuzzyError::Unordered { .. }
                );
                prop_assert!(named, "{err:?}");
            }
            Ok(fis) => check_paper(&fis, &inputs)?,
        }
    }

    /// A rule list of 3 inputs with random sets and rules (constant or affine, product
    /// or min): typed rejection of bad indices and consequents, never a NaN output.
    #[test]
    fn rule_list_is_total(
        sets in proptest::array::uniform3(proptest::collection::vec(valid_membership(), 0..6)),
        rules in proptest::collection::vec(
            (
                proptest::array::uniform3(proptest::option::of(0usize..7)),
                any::<bool>(),
                table_entry(),
                proptest::array::uniform3(table_entry()),
            ),
            0..20,
        ),
        min in any::<bool>(),
        inputs in proptest::collection::vec(proptest::array::uniform3(nasty()), 12),
    ) {
        let rules: Vec<Rule<f64, 3>> = rules
            .into_iter()
            .map(|(ante, affine, c, k)| if affine { Rule::affine(ante, c, k) } else { Rule::constant(ante, c) })
            .collect();
        let tnorm = if min { TNorm::Min } else { TNorm::Product };
        let built = RuleList::<f64, 3, 8, 16>::new([&sets[0], &sets[1], &sets[2]], &rules, tnorm);
        let rl = match built {
            Err(e) => {
                let typed = matches!(
                    e,
                    FuzzyError::Empty { .. } | FuzzyError::Capacity { .. } | FuzzyError::SetIndex { .. } | FuzzyError::NonFinite { .. }
                );
                prop_assert!(typed, "{e:?}");
                return Ok(());
            }
            Ok(rl) => rl,
        };
        let zero_order = rules.iter().all(|r| matches!(r.consequent, Consequent::Constant(_)));
        let (lo, hi) = range_of(rules.iter().filter_map(|r| match r.consequent {
            Consequent::Constant(c) => Some(c),
            _ => None,
        }));
        for x in inputs {
            let y = rl.eval(x);
            prop_assert!(!y.is_nan(), "{x:?} -> NaN");
            let ev = rl.eval_with_weights(x);
            prop_assert!(ev.output.to_bits() == y.to_bits() || (ev.output == y), "{x:?}: {} vs {y}", ev.output);
            prop_assert_eq!(rl.eval_checked(x).is_some(), ev.fired);
            prop_assert!(ev.weights.iter().all(|w| (0.0..=1.0).contains(w)), "{:?}", ev.weights);
            if zero_order {
                prop_assert!(in_hull(y, lo, hi, 0.0), "{x:?} -> {y} outside [{lo}, {hi}]");
            }
        }
    }

    /// The same laws in `f32` (narrower range: overflow comes sooner).
    #[test]
    fn grid_f32_is_total(
        p in proptest::array::uniform12(param()),
        table in proptest::array::uniform2(proptest::array::uniform3(prop_oneof![
            -1.0f32..1.0f32,
            proptest::sample::select(&[1e35f32, -1e35f32, 1e-45, f32::MIN_POSITIVE][..]),
        ])),
        inputs in proptest::collection::vec((proptest::num::f32::ANY, proptest::num::f32::ANY), 16),
    ) {
        let p: Vec<f32> = p.iter().map(|&v| v as f32).collect();
        let tri = |i: usize| {
            let mut s = [p[i], p[i + 1], p[i + 2]];
            if s.iter().all(|v| !v.is_nan()) {
                s.sort_by(|a, b| a.partial_cmp(b).unwrap());
            }
            Membership::triangle(s[0], s[1], s[2]).unwrap_or(Membership::Triangle { a: -1.0, b: 0.0, c: 1.0 })
        };
        let g = SugenoGrid::new([tri(0), tri(3)], [tri(6), tri(9), tri(1)], table).unwrap();
        let (lo, hi) = table.iter().flatten().fold((f32::INFINITY, f32::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
        for (a, b) in inputs {
            for y in [g.eval(a, b), g.eval_full(a, b)] {
                prop_assert!(!y.is_nan(), "{a} {b} -> NaN");
                let slack = 1e-5 * lo.abs().max(hi.abs()).max(1.0);
                prop_assert!(y == 0.0 || (y.is_finite() && y >= lo - slack && y <= hi + slack), "{a} {b} -> {y}");
            }
        }
        if let Ok(fis) = PaperFis::new(p[0].abs(), p[1].abs(), p[1].abs() + p[2].abs()) {
            for (e, d) in [(f32::NAN, 0.0), (f32::INFINITY, -0.0), (f32::MAX, f32::MIN), (1e-45, -1e-45)] {
                let y = fis.eval(e, d);
                prop_assert!((-0.5..=0.5).contains(&y), "{e} {d} -> {y}");
            }
        }
    }
}

/// A triangular partition of unity of 5 sets: shoulders at the ends.
fn partition(start: f64, steps: [f64; 4]) -> [Membership<f64>; 5] {
    let mut p = [start; 5];
    for i in 0..4 {
        p[i + 1] = p[i] + steps[i];
    }
    [
        Membership::left_shoulder(p[0], p[1]).unwrap(),
        Membership::triangle(p[0], p[1], p[2]).unwrap(),
        Membership::triangle(p[1], p[2], p[3]).unwrap(),
        Membership::triangle(p[2], p[3], p[4]).unwrap(),
        Membership::right_shoulder(p[3], p[4]).unwrap(),
    ]
}

fn check_grid<const A: usize, const B: usize>(
    sa: [Membership<f64>; A],
    sb: [Membership<f64>; B],
    table: [[f64; B]; A],
    fallback: f64,
    inputs: &[(f64, f64)],
) -> Result<(), TestCaseError> {
    let g = match SugenoGrid::new(sa, sb, table) {
        Ok(g) => g,
        Err(e) => {
            // Only a non-finite consequent can be wrong here (the sets are valid).
            prop_assert!(
                matches!(e, FuzzyError::NonFinite { param: "table", .. }),
                "{e:?}"
            );
            prop_assert!(table.iter().flatten().any(|c| !c.is_finite()));
            return Ok(());
        }
    };
    let g = match g.with_fallback(fallback) {
        Ok(g) => g,
        Err(e) => {
            let named = matches!(
                e,
                FuzzyError::NonFinite {
                    param: "fallback",
                    ..
                }
            );
            prop_assert!(named, "{e:?}");
            prop_assert!(!fallback.is_finite());
            return Ok(());
        }
    };
    let (lo, hi) = range_of(table.iter().flatten().copied());
    let (a_in, b_in): (Vec<f64>, Vec<f64>) = inputs.iter().copied().unzip();
    let mut out = vec![0.0; inputs.len()];
    g.eval_slice(&a_in, &b_in, &mut out).unwrap();
    for (k, &(a, b)) in inputs.iter().enumerate() {
        let y = g.eval(a, b);
        let full = g.eval_full(a, b);
        let ev = g.eval_with_weights(a, b);
        for (what, v) in [("eval", y), ("eval_full", full), ("weights", ev.output)] {
            prop_assert!(
                in_hull(v, lo, hi, fallback),
                "{what}({a}, {b}) = {v}, table range [{lo}, {hi}], fallback {fallback}, sets {sa:?} {sb:?}"
            );
        }
        prop_assert_eq!(out[k].to_bits(), y.to_bits());
        prop_assert_eq!(g.eval_checked(a, b).is_some(), ev.fired);
        prop_assert!(
            ev.weights.iter().flatten().all(|w| (0.0..=1.0).contains(w)),
            "{:?}",
            ev.weights
        );
        if a.is_nan() || b.is_nan() {
            prop_assert_eq!(y, fallback);
        }
    }
    // A slice of the wrong length is a typed error, not a panic.
    let mut short = vec![0.0; inputs.len().saturating_sub(1)];
    let r = g.eval_slice(&a_in, &b_in, &mut short);
    let typed = matches!(r, Err(FuzzyError::LengthMismatch { param: "out", .. }));
    prop_assert!(typed || inputs.is_empty(), "{r:?}");
    Ok(())
}

fn check_paper(fis: &PaperFis<f64>, inputs: &[(f64, f64)]) -> Result<(), TestCaseError> {
    let (e_in, d_in): (Vec<f64>, Vec<f64>) = inputs.iter().copied().unzip();
    let mut out = vec![0.0; inputs.len()];
    fis.eval_slice(&e_in, &d_in, &mut out).unwrap();
    for (k, &(e, d)) in inputs.iter().enumerate() {
        let y = fis.eval(e, d);
        let full = fis.eval_full(e, d);
        let unsensed = fis.eval_unsensed(e);
        for v in [y, full, unsensed, out[k]] {
            prop_assert!(
                (-0.5..=0.5).contains(&v),
                "E {} Dm {} Df {}: ({e}, {d}) -> {v}",
                fis.e_max(),
                fis.d_m(),
                fis.d_f()
            );
        }
        if e.is_finite() && d.is_finite() {
            prop_assert!(
                (y - full).abs() <= 1e-9,
                "E {} Dm {} Df {}: ({e}, {d}) fast {y} full {full}",
                fis.e_max(),
                fis.d_m(),
                fis.d_f()
            );
        }
    }
    Ok(())
}

/// Regression (was a bug): a `SugenoGrid` whose consequents are near `MAX` and whose
/// sets overlap (weights summing to more than 1 per input) overflowed in the weighted
/// sum: `inf`, or NaN when rows of opposite signs both overflowed. Fixed by summing a
/// table scaled by a power of two and clamping into the consequents' range.
#[test]
fn huge_consequents_overflow() {
    let t = Membership::triangle(-1.0, 0.0, 1.0).unwrap();
    let g = SugenoGrid::new([t, t], [t, t], [[f64::MAX, f64::MAX], [f64::MIN, f64::MIN]]).unwrap();
    let y = g.eval(0.0, 0.0);
    assert!(!y.is_nan(), "NaN from finite inputs and a valid table");
    let g = SugenoGrid::new([t], [t, t], [[f64::MAX, f64::MAX]]).unwrap();
    let y = g.eval(0.0, 0.0);
    assert!(y <= f64::MAX, "{y}: outside the consequents' range");
}

/// Regression (was a bug): the engines' compiled kernel stored `1 / sigma`, `inf` for a
/// subnormal `sigma`, and computed `0 * inf = NaN` at `x == mean`. It now divides by
/// `sigma`, as `Membership::eval` does.
#[test]
fn tiny_sigma_gaussian_in_engine() {
    let g = Membership::gaussian(0.0_f64, 5e-324).unwrap();
    assert_eq!(g.eval(0.0), 1.0);
    let t = Membership::triangle(-1.0, 0.0, 1.0).unwrap();
    let grid = SugenoGrid::new([g], [t], [[1.0]]).unwrap();
    let ev = grid.eval_with_weights(0.0, 0.0);
    assert!(!ev.weights[0][0].is_nan(), "NaN weight");
    assert_eq!(grid.eval(0.0, 0.0), 1.0, "the only rule fires fully");
}
