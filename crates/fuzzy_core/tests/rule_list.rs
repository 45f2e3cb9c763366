//! Laws of the general rule list: agreement with the grid, min AND, first-order
//! consequents, don't-care inputs, fallback, validation.

#![allow(clippy::needless_range_loop)] // index loops mirror the table notation

use fuzzy_core::{paper_rule_base, Consequent, FuzzyError, Membership, Rule, RuleList, TNorm};
use proptest::prelude::*;

fn tri(a: f64, b: f64, c: f64) -> Membership<f64> {
    Membership::triangle(a, b, c).unwrap()
}

/// The paper's 30 rules as a rule list (product AND), next to the grid.
fn paper_as_rules(tnorm: TNorm) -> (fuzzy_core::PaperFis<f64>, RuleList<f64, 2, 6, 32>) {
    let fis = paper_rule_base(1.5, 0.05, 0.15).unwrap();
    let g = *fis.grid();
    let mut rules = Vec::new();
    for i in 0..5 {
        for j in 0..6 {
            rules.push(Rule::constant([Some(i), Some(j)], g.table()[i][j]));
        }
    }
    let list = RuleList::new([&g.sets_a()[..], &g.sets_b()[..]], &rules, tnorm).unwrap();
    (fis, list)
}

fn paper_input(range: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        10 => -1.3 * range..1.3 * range,
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
    ]
}

#[test]
fn rule_list_agrees_with_the_grid_for_the_same_rules_on_a_dense_grid() {
    let (fis, list) = paper_as_rules(TNorm::Product);
    assert_eq!(list.rules().len(), 30);
    let mut worst = 0.0f64;
    for a in 0..=200 {
        for b in 0..=200 {
            let e = -2.0 + 4.0 * a as f64 / 200.0;
            let d = -0.2 + 0.4 * b as f64 / 200.0;
            for d in [d, -d] {
                let y = list.eval([e, d]);
                worst = worst.max((y - fis.eval_full(e, d)).abs());
                worst = worst.max((y - fis.eval(e, d)).abs());
            }
        }
    }
    assert!(worst <= 4.0 * f64::EPSILON, "worst {worst:e}");
}

#[test]
fn rule_list_weights_equal_grid_weights() {
    let (fis, list) = paper_as_rules(TNorm::Product);
    for &(e, d) in &[(0.3, -0.02), (-1.0, 0.1), (0.0, -0.0), (2.0, 0.0)] {
        let wl = list.eval_with_weights([e, d]);
        let wg = fis.eval_with_weights(e, d);
        for i in 0..5 {
            for j in 0..6 {
                assert_eq!(wl.weights[i * 6 + j], wg.weights[i][j]);
            }
        }
        assert_eq!(wl.weights[30..], [0.0, 0.0]);
        assert!(wl.fired && wg.fired);
        assert!((wl.weight_sum - wg.weight_sum).abs() <= 4.0 * f64::EPSILON);
    }
}

#[test]
fn min_and_weighted_average_by_hand() {
    // x in [0, 2]: sets low = tri(-1, 0, 2), high = tri(0, 2, 3); y: two shoulders.
    let xs = [tri(-1.0, 0.0, 2.0), tri(0.0, 2.0, 3.0)];
    let ys = [
        Membership::left_shoulder(0.0, 1.0).unwrap(),
        Membership::right_shoulder(0.0, 1.0).unwrap(),
    ];
    let rules = [
        Rule::constant([Some(0), Some(0)], 1.0),
        Rule::constant([Some(1), Some(0)], 2.0),
        Rule::constant([Some(0), Some(1)], 3.0),
        Rule::constant([Some(1), Some(1)], 4.0),
    ];
    let min = RuleList::<f64, 2, 2, 4>::new([&xs, &ys], &rules, TNorm::Min).unwrap();
    let prod = RuleList::<f64, 2, 2, 4>::new([&xs, &ys], &rules, TNorm::Product).unwrap();
    assert_eq!(min.tnorm(), TNorm::Min);
    // x = 0.5: mu_low = 0.75, mu_high = 0.25; y = 0.2: mu_0 = 0.8, mu_1 = 0.2.
    let w = [
        0.75f64.min(0.8),
        0.25f64.min(0.8),
        0.75f64.min(0.2),
        0.25f64.min(0.2),
    ];
    let want = (w[0] * 1.0 + w[1] * 2.0 + w[2] * 3.0 + w[3] * 4.0) / w.iter().sum::<f64>();
    let ev = min.eval_with_weights([0.5, 0.2]);
    assert_eq!(ev.weights, w);
    assert!((ev.output - want).abs() <= 4.0 * f64::EPSILON);
    assert!((min.eval([0.5, 0.2]) - want).abs() <= 4.0 * f64::EPSILON);
    // Product AND on the same partition is bilinear; min AND is not.
    let bilinear = 0.8 * (0.75 * 1.0 + 0.25 * 2.0) + 0.2 * (0.75 * 3.0 + 0.25 * 4.0);
    assert!((prod.eval([0.5, 0.2]) - bilinear).abs() <= 4.0 * f64::EPSILON);
    assert!((min.eval([0.5, 0.2]) - bilinear).abs() > 1e-3);
}

#[test]
fn first_order_consequent_case() {
    // Two rules over one input blend two lines: y = w0 (1 + 2x) + w1 (3 - x).
    let xs = [
        Membership::left_shoulder(0.0, 1.0).unwrap(),
        Membership::right_shoulder(0.0, 1.0).unwrap(),
    ];
    let rules = [
        Rule::affine([Some(0)], 1.0, [2.0]),
        Rule::affine([Some(1)], 3.0, [-1.0]),
    ];
    let list = RuleList::<f64, 1, 2, 2>::new([&xs], &rules, TNorm::Product).unwrap();
    for k in -20..=40 {
        let x = k as f64 / 20.0;
        let w1 = x.clamp(0.0, 1.0);
        let w0 = 1.0 - w1;
        let want = w0 * (1.0 + 2.0 * x) + w1 * (3.0 - x);
        assert!((list.eval([x]) - want).abs() <= 1e-14, "x = {x}");
    }
    // A single don't-care rule returns its affine function exactly.
    let one = [Rule::affine([None, None, None], 0.5, [1.0, -2.0, 0.25])];
    let sets: [&[Membership<f64>]; 3] = [&[], &[], &[]];
    let plane = RuleList::<f64, 3, 1, 1>::new(sets, &one, TNorm::Min).unwrap();
    assert_eq!(plane.eval([1.0, 2.0, 4.0]), 0.5 + 1.0 - 4.0 + 1.0);
    let ev = plane.eval_with_weights([0.0, 0.0, 0.0]);
    assert_eq!((ev.weights, ev.weight_sum, ev.output), ([1.0], 1.0, 0.5));
    assert_eq!(
        Consequent::Affine {
            bias: 1.0,
            coeffs: [2.0, 3.0]
        }
        .eval(&[1.0, 1.0]),
        6.0
    );
}

#[test]
fn dont_care_inputs_contribute_membership_one() {
    let xs = [tri(0.0, 1.0, 2.0)];
    let ys = [tri(0.0, 1.0, 2.0)];
    let rules = [
        Rule::constant([Some(0), None], 10.0),
        Rule::constant([Some(0), Some(0)], 20.0),
    ];
    let list = RuleList::<f64, 2, 1, 2>::new([&xs, &ys], &rules, TNorm::Product).unwrap();
    let ev = list.eval_with_weights([0.5, 1.5]);
    assert_eq!(ev.weights, [0.5, 0.25]);
    assert!((ev.output - (0.5 * 10.0 + 0.25 * 20.0) / 0.75).abs() <= 1e-14);
    // With y outside its set only the don't-care rule fires.
    assert_eq!(list.eval([0.5, 7.0]), 10.0);
}

#[test]
fn no_rule_fired_returns_fallback_not_nan() {
    let xs = [tri(0.0, 1.0, 2.0)];
    let rules = [Rule::constant([Some(0)], 3.0)];
    let list = RuleList::<f64, 1, 4, 4>::new([&xs], &rules, TNorm::Product).unwrap();
    assert_eq!(list.eval([5.0]), 0.0);
    let list = list.with_fallback(-1.5).unwrap();
    assert_eq!(list.fallback(), -1.5);
    assert_eq!(list.eval([5.0]), -1.5);
    assert_eq!(list.eval_checked([5.0]), None);
    let ev = list.eval_with_weights([5.0]);
    assert!(!ev.fired);
    assert_eq!((ev.output, ev.weight_sum), (-1.5, 0.0));
    assert_eq!(list.eval_checked([1.0]), Some(3.0));
    assert!(list.with_fallback(f64::NAN).is_err());
}

#[test]
fn nan_input_never_yields_nan() {
    // A don't-care rule would fire on its own; a NaN input still gives the fallback.
    let xs = [tri(0.0, 1.0, 2.0)];
    let rules = [
        Rule::constant([Some(0), None], 1.0),
        Rule::affine([None, None], 0.0, [1.0, 1.0]),
    ];
    let list = RuleList::<f64, 2, 1, 2>::new([&xs, &[]], &rules, TNorm::Product)
        .unwrap()
        .with_fallback(9.0)
        .unwrap();
    assert_eq!(list.eval([f64::NAN, 1.0]), 9.0);
    assert_eq!(list.eval([1.0, f64::NAN]), 9.0);
    assert!(!list.eval_with_weights([1.0, f64::NAN]).fired);
    // Opposite infinite affine consequents: inf - inf is undefined -> fallback.
    let opposite = [
        Rule::affine([None], 0.0, [1.0]),
        Rule::affine([None], 0.0, [-1.0]),
    ];
    let list = RuleList::<f64, 1, 1, 2>::new([&[]], &opposite, TNorm::Min)
        .unwrap()
        .with_fallback(9.0)
        .unwrap();
    assert_eq!(list.eval([f64::INFINITY]), 9.0);
    assert!(!list.eval_with_weights([f64::INFINITY]).fired);
    assert_eq!(list.eval([2.0]), 0.0);
    // A zero coefficient ignores an infinite input instead of making 0 * inf.
    let c = Consequent::Affine {
        bias: 1.0,
        coeffs: [0.0, 2.0],
    };
    assert_eq!(c.eval(&[f64::INFINITY, 1.0]), 3.0);
}

#[test]
fn bad_rule_lists_rejected_with_the_right_error() {
    let xs = [tri(0.0, 1.0, 2.0), tri(1.0, 2.0, 3.0)];
    let ok = [Rule::constant([Some(1)], 1.0)];
    assert_eq!(
        RuleList::<f64, 1, 1, 4>::new([&xs], &ok, TNorm::Product).unwrap_err(),
        FuzzyError::Capacity {
            param: "sets",
            len: 2,
            capacity: 1
        }
    );
    assert_eq!(
        RuleList::<f64, 1, 2, 4>::new([&xs], &[], TNorm::Product).unwrap_err(),
        FuzzyError::Empty { param: "rules" }
    );
    let three = [ok[0]; 3];
    assert_eq!(
        RuleList::<f64, 1, 2, 2>::new([&xs], &three, TNorm::Product).unwrap_err(),
        FuzzyError::Capacity {
            param: "rules",
            len: 3,
            capacity: 2
        }
    );
    let bad_index = [ok[0], Rule::constant([Some(2)], 1.0)];
    assert_eq!(
        RuleList::<f64, 1, 4, 2>::new([&xs], &bad_index, TNorm::Product).unwrap_err(),
        FuzzyError::SetIndex {
            rule: 1,
            input: 0,
            index: 2,
            sets: 2
        }
    );
    let bad_c = [Rule::affine([Some(0)], 0.0, [f64::INFINITY])];
    assert!(matches!(
        RuleList::<f64, 1, 2, 2>::new([&xs], &bad_c, TNorm::Product),
        Err(FuzzyError::NonFinite {
            param: "consequent",
            ..
        })
    ));
    let bad_set = [Membership::Gaussian {
        mean: 0.0,
        sigma: -1.0,
    }];
    assert!(matches!(
        RuleList::<f64, 1, 2, 2>::new([&bad_set], &ok, TNorm::Product),
        Err(FuzzyError::NotPositive { param: "sigma", .. })
    ));
}

#[test]
fn accessors_return_what_was_given() {
    let xs = [tri(0.0, 1.0, 2.0)];
    let rules = [Rule::constant([Some(0)], 1.0)];
    let list = RuleList::<f32, 1, 3, 5>::new(
        [&[Membership::triangle(0.0, 1.0, 2.0).unwrap()]],
        &[Rule::constant([Some(0)], 1.0f32)],
        TNorm::Min,
    )
    .unwrap();
    assert_eq!(list.rules().len(), 1);
    assert_eq!(list.sets(0).unwrap().len(), 1);
    assert!(list.sets(1).is_none());
    let list64 = RuleList::<f64, 1, 3, 5>::new([&xs], &rules, TNorm::default()).unwrap();
    assert_eq!(list64.tnorm(), TNorm::Product);
    assert_eq!(list64.rules(), &rules);
    assert_eq!(list64.sets(0).unwrap(), &xs);
}

#[test]
fn huge_consequents_neither_overflow_nor_leave_their_range() {
    // Overlapping sets: the raw weight sum is 2, the raw weighted sum 2 * MAX = inf.
    let t = tri(-1.0, 0.0, 1.0);
    let big = [
        Rule::constant([Some(0)], f64::MAX),
        Rule::constant([Some(1)], f64::MAX),
    ];
    let list = RuleList::<f64, 1, 2, 2>::new([&[t, t]], &big, TNorm::Product).unwrap();
    assert_eq!(list.eval([0.0]), f64::MAX);
    let mixed = [
        Rule::constant([Some(0)], f64::MAX),
        Rule::constant([Some(1)], f64::MAX),
        Rule::constant([Some(0)], f64::MIN),
        Rule::constant([Some(1)], f64::MIN),
    ];
    let list = RuleList::<f64, 1, 2, 4>::new([&[t, t]], &mixed, TNorm::Min).unwrap();
    let y = list.eval([0.3]);
    assert!(y.is_finite() && y.abs() <= 1e-300 * f64::MAX, "{y}");
    // Affine consequents with huge coefficients stay a number.
    let affine = [
        Rule::affine([Some(0)], f64::MAX, [f64::MAX]),
        Rule::affine([Some(1)], f64::MIN, [f64::MIN]),
    ];
    let list = RuleList::<f64, 1, 2, 2>::new([&[t, t]], &affine, TNorm::Product).unwrap();
    assert!(!list.eval([0.0]).is_nan());
    // f32 too.
    let t32 = Membership::triangle(-1.0f32, 0.0, 1.0).unwrap();
    let big32 = [
        Rule::constant([Some(0)], f32::MAX),
        Rule::constant([Some(1)], f32::MAX),
    ];
    let list = RuleList::<f32, 1, 2, 2>::new([&[t32, t32]], &big32, TNorm::Product).unwrap();
    assert_eq!(list.eval([0.0]), f32::MAX);
}

proptest! {
    #[test]
    fn rule_list_agrees_with_the_grid_for_the_same_rules(e in paper_input(1.5), d in paper_input(0.15)) {
        let (fis, list) = paper_as_rules(TNorm::Product);
        let y = list.eval([e, d]);
        prop_assert!((y - fis.eval_full(e, d)).abs() <= 4.0 * f64::EPSILON);
        prop_assert!((y - fis.eval(e, d)).abs() <= 4.0 * f64::EPSILON);
    }

    #[test]
    fn min_and_output_stays_within_fired_consequents(e in paper_input(1.5), d in paper_input(0.15)) {
        let (fis, list) = paper_as_rules(TNorm::Min);
        let ev = list.eval_with_weights([e, d]);
        prop_assert!(ev.fired);
        let t = fis.grid().table();
        let fired: Vec<f64> = (0..30).filter(|&r| ev.weights[r] > 0.0).map(|r| t[r / 6][r % 6]).collect();
        let lo = fired.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = fired.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        prop_assert!(ev.output >= lo - 1e-15 && ev.output <= hi + 1e-15);
    }

    #[test]
    fn first_order_output_is_a_convex_blend_of_the_lines(x in -2.0..3.0f64, b0 in -5.0..5.0f64, c0 in -5.0..5.0f64, b1 in -5.0..5.0f64, c1 in -5.0..5.0f64) {
        let xs = [
            Membership::left_shoulder(0.0, 1.0).unwrap(),
            Membership::right_shoulder(0.0, 1.0).unwrap(),
        ];
        let rules = [Rule::affine([Some(0)], b0, [c0]), Rule::affine([Some(1)], b1, [c1])];
        let list = RuleList::<f64, 1, 2, 2>::new([&xs], &rules, TNorm::Product).unwrap();
        let (y0, y1) = (b0 + c0 * x, b1 + c1 * x);
        let y = list.eval([x]);
        prop_assert!(y >= y0.min(y1) - 1e-12 && y <= y0.max(y1) + 1e-12);
    }
}

#[test]
fn tnorm_names_round_trip_through_display_and_from_str() {
    for t in TNorm::ALL {
        assert_eq!(t.to_string(), t.name());
        assert_eq!(t.name().parse::<TNorm>(), Ok(t));
    }
    assert_eq!(TNorm::Product.name(), "product");
    assert_eq!(TNorm::Min.name(), "min");
}

#[test]
fn unknown_tnorm_names_are_rejected_with_the_accepted_names() {
    for bad in ["", "max", "Product", "MIN", " min", "prod"] {
        let e = bad.parse::<TNorm>().unwrap_err();
        assert_eq!(e, fuzzy_core::ParseTNormError);
        assert_eq!(e.to_string(), "unknown t-norm, expected 'product' or 'min'");
    }
}
