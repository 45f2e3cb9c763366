//! Laws of the runtime-sized engines (feature `alloc`): `DynSugenoGrid` and
//! `DynRuleList` give bit for bit the numbers of the const-generic engine of the same
//! size, for every size they accept; accessors return what was given; errors name
//! the offending parameter.

#![cfg(feature = "alloc")]

use fuzzy_core::{
    paper_rule_base, DynRule, DynRuleList, DynSugenoGrid, FuzzyError, Membership, Rule, RuleList,
    SugenoGrid, TNorm, GRID_MAX_SETS, RULES_MAX_INPUTS, RULES_MAX_RULES, RULES_MAX_SETS,
};
use proptest::prelude::*;

/// Same bits (outputs are never NaN, so this is plain equality that also tells
/// `-0.0` from `0.0`).
fn same(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits()
}

fn same_all(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(&x, &y)| same(x, y))
}

fn tri(a: f64, b: f64, c: f64) -> Membership<f64> {
    Membership::triangle(a, b, c).unwrap()
}

/// An input: mostly in the sets' range, sometimes a value every engine must survive.
fn input() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => -8.0..8.0f64,
        1 => proptest::sample::select(
            &[0.0, -0.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300, 5e-324][..]
        ),
    ]
}

/// One valid set of any of the six shapes: the parameters are increasing points
/// `start, start + g0, start + g0 + g1, ...` with positive gaps.
fn any_set() -> impl Strategy<Value = Membership<f64>> {
    (
        0usize..6,
        -5.0..5.0f64,
        proptest::array::uniform3(0.01..3.0f64),
    )
        .prop_map(|(kind, start, g)| {
            let p = [
                start,
                start + g[0],
                start + g[0] + g[1],
                start + g[0] + g[1] + g[2],
            ];
            match kind {
                0 => Membership::triangle(p[0], p[1], p[2]),
                1 => Membership::trapezoid(p[0], p[1], p[2], p[3]),
                2 => Membership::left_shoulder(p[0], p[1]),
                3 => Membership::right_shoulder(p[0], p[1]),
                4 => Membership::singleton(p[0]),
                _ => Membership::gaussian(p[0], g[1]),
            }
            .unwrap()
        })
}

/// A triangular partition of unity over `n` increasing peaks (shoulder ends), the
/// sets for which the grid takes its bilinear fast path.
fn partition(n: usize) -> impl Strategy<Value = Vec<Membership<f64>>> {
    (-5.0..0.0f64, proptest::collection::vec(0.05..3.0f64, n)).prop_map(move |(start, gaps)| {
        let mut peaks = vec![start];
        for g in &gaps[1..] {
            peaks.push(peaks.last().unwrap() + g);
        }
        if n == 1 {
            return vec![tri(start - 1.0, start, start + 1.0)];
        }
        (0..n)
            .map(|i| match i {
                0 => Membership::left_shoulder(peaks[0], peaks[1]).unwrap(),
                i if i == n - 1 => Membership::right_shoulder(peaks[i - 1], peaks[i]).unwrap(),
                i => tri(peaks[i - 1], peaks[i], peaks[i + 1]),
            })
            .collect()
    })
}

/// `n` sets: a partition half the time, arbitrary shapes otherwise.
fn sets(n: usize) -> impl Strategy<Value = Vec<Membership<f64>>> {
    prop_oneof![partition(n), proptest::collection::vec(any_set(), n),]
}

/// A grid case: sets of both inputs, a row-major table, a fallback, inputs.
type GridCase = (
    Vec<Membership<f64>>,
    Vec<Membership<f64>>,
    Vec<f64>,
    f64,
    Vec<(f64, f64)>,
);

fn grid_case() -> impl Strategy<Value = GridCase> {
    (1..=GRID_MAX_SETS, 1..=GRID_MAX_SETS).prop_flat_map(|(na, nb)| {
        (
            sets(na),
            sets(nb),
            proptest::collection::vec(-10.0..10.0f64, na * nb),
            -1.0..1.0f64,
            proptest::collection::vec((input(), input()), 12),
        )
    })
}

/// Checks the runtime-sized grid against `SugenoGrid<f64, A, B>` built from the same
/// data, call by call, bit for bit.
fn check_grid<const A: usize, const B: usize>(case: &GridCase) -> Result<(), TestCaseError> {
    let (sa, sb, table, fallback, xs) = case;
    let dynamic = DynSugenoGrid::new(sa, sb, table)
        .unwrap()
        .with_fallback(*fallback)
        .unwrap();
    let fixed = SugenoGrid::<f64, A, B>::new(
        core::array::from_fn(|i| sa[i]),
        core::array::from_fn(|j| sb[j]),
        core::array::from_fn(|i| core::array::from_fn(|j| table[i * B + j])),
    )
    .unwrap()
    .with_fallback(*fallback)
    .unwrap();
    prop_assert_eq!(dynamic.shape(), (A, B));
    prop_assert_eq!(dynamic.has_fast_path(), fixed.has_fast_path());
    prop_assert_eq!(dynamic.sets_a(), &sa[..]);
    prop_assert_eq!(dynamic.sets_b(), &sb[..]);
    prop_assert!(same_all(dynamic.table(), table));
    prop_assert!(same(dynamic.fallback(), *fallback));
    for &(a, b) in xs {
        prop_assert!(same(dynamic.eval(a, b), fixed.eval(a, b)), "eval({a}, {b})");
        prop_assert!(same(dynamic.eval_full(a, b), fixed.eval_full(a, b)));
        prop_assert_eq!(
            dynamic.eval_checked(a, b).map(f64::to_bits),
            fixed.eval_checked(a, b).map(f64::to_bits)
        );
        let (d, f) = (
            dynamic.eval_with_weights(a, b),
            fixed.eval_with_weights(a, b),
        );
        prop_assert!(same(d.output, f.output));
        prop_assert!(same(d.weight_sum, f.weight_sum));
        prop_assert_eq!(d.fired, f.fired);
        prop_assert!(same_all(&d.weights, f.weights.as_flattened()));
    }
    let (a, b): (Vec<f64>, Vec<f64>) = xs.iter().copied().unzip();
    let (mut out_d, mut out_f) = (vec![0.0; a.len()], vec![0.0; a.len()]);
    dynamic.eval_slice(&a, &b, &mut out_d).unwrap();
    fixed.eval_slice(&a, &b, &mut out_f).unwrap();
    prop_assert!(same_all(&out_d, &out_f));
    Ok(())
}

/// `check_grid::<A, B>` for the case's sizes: all 81 of them.
macro_rules! check_grid_sized {
    ($case:expr; $($a:literal)*) => {{
        let (na, nb) = ($case.0.len(), $case.1.len());
        match na {
            $($a => check_grid_sized!(@cols $a, nb, $case; 1 2 3 4 5 6 7 8 9),)*
            _ => unreachable!("sizes drawn from 1..=9"),
        }
    }};
    (@cols $a:literal, $nb:expr, $case:expr; $($b:literal)*) => {
        match $nb {
            $($b => check_grid::<$a, $b>($case),)*
            _ => unreachable!("sizes drawn from 1..=9"),
        }
    };
}

/// A rule-list case: sets per input, rules, t-norm, fallback, input vectors.
type RulesCase = (
    Vec<Vec<Membership<f64>>>,
    Vec<DynRule<f64>>,
    TNorm,
    f64,
    Vec<Vec<f64>>,
);

fn rule(set_counts: Vec<usize>) -> impl Strategy<Value = DynRule<f64>> {
    let n = set_counts.len();
    let antecedent: Vec<_> = set_counts
        .iter()
        .map(|&k| proptest::option::weighted(0.8, 0..k))
        .collect();
    (
        antecedent,
        -10.0..10.0f64,
        proptest::option::of(proptest::collection::vec(
            prop_oneof![1 => Just(0.0), 3 => -3.0..3.0f64],
            n,
        )),
    )
        .prop_map(|(antecedent, bias, coeffs)| match coeffs {
            None => DynRule::constant(antecedent, bias),
            Some(c) => DynRule::affine(antecedent, bias, c),
        })
}

fn rules_case() -> impl Strategy<Value = RulesCase> {
    proptest::collection::vec(1..=6usize, 1..=RULES_MAX_INPUTS).prop_flat_map(|counts| {
        let n = counts.len();
        (
            counts.iter().map(|&k| sets(k)).collect::<Vec<_>>(),
            proptest::collection::vec(rule(counts.clone()), 1..=24),
            prop_oneof![Just(TNorm::Product), Just(TNorm::Min)],
            -1.0..1.0f64,
            proptest::collection::vec(proptest::collection::vec(input(), n), 12),
        )
    })
}

/// Checks the runtime-sized rule list against `RuleList<f64, N, S, R>` built from
/// the same data, for the capacity `DynRuleList` uses and a tight one (capacity
/// does not change the numbers), call by call, bit for bit.
fn check_rules<const N: usize>(case: &RulesCase) -> Result<(), TestCaseError> {
    let (sets, rules, tnorm, fallback, xs) = case;
    let dynamic = DynRuleList::new(sets, rules, *tnorm)
        .unwrap()
        .with_fallback(*fallback)
        .unwrap();
    let sized: Vec<Rule<f64, N>> = rules
        .iter()
        .map(|r| {
            let ante: [Option<usize>; N] = r.antecedent.clone().try_into().unwrap();
            match &r.consequent {
                fuzzy_core::DynConsequent::Constant(c) => Rule::constant(ante, *c),
                fuzzy_core::DynConsequent::Affine { bias, coeffs } => {
                    Rule::affine(ante, *bias, coeffs.clone().try_into().unwrap())
                }
            }
        })
        .collect();
    let set_refs: [&[Membership<f64>]; N] = core::array::from_fn(|n| sets[n].as_slice());
    let wide = RuleList::<f64, N, RULES_MAX_SETS, RULES_MAX_RULES>::new(set_refs, &sized, *tnorm)
        .unwrap()
        .with_fallback(*fallback)
        .unwrap();
    let tight = RuleList::<f64, N, 6, 24>::new(set_refs, &sized, *tnorm)
        .unwrap()
        .with_fallback(*fallback)
        .unwrap();
    prop_assert_eq!(dynamic.n_inputs(), N);
    prop_assert_eq!(dynamic.tnorm(), *tnorm);
    prop_assert!(same(dynamic.fallback(), *fallback));
    prop_assert_eq!(dynamic.rule_count(), rules.len());
    prop_assert_eq!(&dynamic.rules(), rules);
    for (n, s) in sets.iter().enumerate() {
        prop_assert_eq!(dynamic.sets(n), Some(&s[..]));
    }
    prop_assert_eq!(dynamic.sets(N), None);
    for x in xs {
        let xa: [f64; N] = x.clone().try_into().unwrap();
        for fixed in [wide.eval_with_weights(xa), {
            let t = tight.eval_with_weights(xa);
            fuzzy_core::Evaluation {
                output: t.output,
                weights: core::array::from_fn(|r| t.weights.get(r).copied().unwrap_or(0.0)),
                weight_sum: t.weight_sum,
                fired: t.fired,
            }
        }] {
            let d = dynamic.eval_with_weights(x);
            prop_assert!(same(d.output, fixed.output), "x = {:?}", x);
            prop_assert!(same(d.weight_sum, fixed.weight_sum));
            prop_assert_eq!(d.fired, fixed.fired);
            prop_assert!(same_all(&d.weights, &fixed.weights[..rules.len()]));
        }
        prop_assert!(same(dynamic.eval(x), wide.eval(xa)));
        prop_assert!(same(dynamic.eval(x), tight.eval(xa)));
        prop_assert_eq!(
            dynamic.eval_checked(x).map(f64::to_bits),
            wide.eval_checked(xa).map(f64::to_bits)
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn dyn_grid_equals_the_const_grid_of_its_size_bit_for_bit(case in grid_case()) {
        check_grid_sized!(&case; 1 2 3 4 5 6 7 8 9)?;
    }

    #[test]
    fn dyn_rule_list_equals_the_const_rule_list_bit_for_bit(case in rules_case()) {
        match case.0.len() {
            1 => check_rules::<1>(&case)?,
            2 => check_rules::<2>(&case)?,
            3 => check_rules::<3>(&case)?,
            _ => check_rules::<4>(&case)?,
        }
    }
}

#[test]
fn dyn_grid_from_the_paper_grid_evaluates_like_it() {
    let fis = paper_rule_base(1.5, 0.05, 0.15).unwrap();
    let grid = *fis.grid();
    let dynamic = DynSugenoGrid::from(grid);
    assert_eq!(dynamic.shape(), (5, 6));
    assert!(dynamic.has_fast_path());
    assert_eq!(dynamic.table(), grid.table().as_flattened());
    for e in [-2.0, -0.7, 0.0, 0.3, 1.5] {
        for d in [-0.2, -0.05, -0.0, 0.0, 0.01, 0.15] {
            assert!(same(dynamic.eval(e, d), grid.eval(e, d)));
            assert!(same(dynamic.eval_full(e, d), grid.eval_full(e, d)));
        }
    }
}

#[test]
fn dyn_rule_list_from_a_const_rule_list_of_any_capacity_keeps_its_rules() {
    let sets = [tri(-1.0, 0.0, 1.0), tri(0.0, 1.0, 2.0)];
    let rules = [
        Rule::constant([Some(0)], 2.0),
        Rule::affine([Some(1)], 1.0, [0.5]),
    ];
    let fixed = RuleList::<f64, 1, 2, 2>::new([&sets[..]], &rules, TNorm::Min).unwrap();
    let dynamic = DynRuleList::from(fixed);
    assert_eq!(dynamic.n_inputs(), 1);
    assert_eq!(dynamic.tnorm(), TNorm::Min);
    assert_eq!(dynamic.rules(), rules.map(DynRule::from).to_vec());
    for x in [-1.0, -0.25, 0.5, 1.0, 1.75, 3.0, f64::NAN] {
        assert!(same(dynamic.eval(&[x]), fixed.eval([x])));
    }
}

#[test]
fn clones_are_independent_and_with_fallback_changes_only_the_fallback() {
    let sets = [tri(0.0, 1.0, 2.0)];
    let grid = DynSugenoGrid::new(&sets, &sets, &[4.0]).unwrap();
    let moved = grid.clone().with_fallback(-3.0).unwrap();
    assert_eq!((grid.fallback(), moved.fallback()), (0.0, -3.0));
    assert_eq!(grid.eval(5.0, 5.0), 0.0);
    assert_eq!(moved.eval(5.0, 5.0), -3.0);
    assert_eq!(moved.eval(1.0, 1.0), 4.0);

    let list = DynRuleList::new(
        &[&sets[..]],
        &[DynRule::constant(vec![Some(0)], 4.0)],
        TNorm::Product,
    )
    .unwrap();
    let moved = list.clone().with_fallback(2.5).unwrap();
    assert_eq!((list.eval(&[9.0]), moved.eval(&[9.0])), (0.0, 2.5));
    assert_eq!(moved.eval_checked(&[9.0]), None);
    assert!(format!("{list:?}").starts_with("RuleList"));
    assert!(format!("{grid:?}").starts_with("SugenoGrid"));
}

#[test]
fn dyn_engines_work_for_f32_like_the_const_ones() {
    let s: [Membership<f32>; 2] = [
        Membership::left_shoulder(-1.0, 1.0).unwrap(),
        Membership::right_shoulder(-1.0, 1.0).unwrap(),
    ];
    let table = [[0.5f32, -1.0], [2.0, 0.25]];
    let fixed = SugenoGrid::new(s, s, table).unwrap();
    let dynamic = DynSugenoGrid::new(&s, &s, table.as_flattened()).unwrap();
    let list = DynRuleList::new(
        &[s, s],
        &[
            DynRule::affine(vec![Some(0), None], 1.0f32, vec![0.0, 3.0]),
            DynRule::constant(vec![None, Some(1)], -2.0),
        ],
        TNorm::Min,
    )
    .unwrap();
    for a in [-1.5f32, -0.3, 0.0, 0.9, 4.0] {
        for b in [-2.0f32, 0.1, 0.7] {
            assert_eq!(dynamic.eval(a, b).to_bits(), fixed.eval(a, b).to_bits());
            assert!(list.eval(&[a, b]).is_finite());
        }
    }
}

#[test]
#[should_panic(expected = "3 inputs given to a rule list of 2 inputs")]
fn dyn_rule_list_eval_with_the_wrong_number_of_inputs_panics() {
    let s = [tri(-1.0, 0.0, 1.0)];
    let list = DynRuleList::new(
        &[s, s],
        &[DynRule::constant(vec![Some(0), None], 1.0)],
        TNorm::Product,
    )
    .unwrap();
    list.eval(&[0.0, 0.0, 0.0]);
}

#[test]
fn dyn_grid_errors_name_the_offending_parameter() {
    let s = [tri(-1.0, 0.0, 1.0)];
    let ten = [tri(-1.0, 0.0, 1.0); GRID_MAX_SETS + 1];
    let none: [Membership<f64>; 0] = [];
    assert_eq!(
        DynSugenoGrid::new(&none, &none, &[]).unwrap_err(),
        FuzzyError::Empty { param: "sets_a" }
    );
    assert_eq!(
        DynSugenoGrid::new(&s, &none, &[]).unwrap_err(),
        FuzzyError::Empty { param: "sets_b" }
    );
    assert_eq!(
        DynSugenoGrid::new(&ten, &s, &[0.0; 10]).unwrap_err(),
        FuzzyError::Capacity {
            param: "sets_a",
            len: 10,
            capacity: GRID_MAX_SETS
        }
    );
    assert_eq!(
        DynSugenoGrid::new(&s, &ten, &[0.0; 10]).unwrap_err(),
        FuzzyError::Capacity {
            param: "sets_b",
            len: 10,
            capacity: GRID_MAX_SETS
        }
    );
    let two = [tri(-1.0, 0.0, 1.0), tri(0.0, 1.0, 2.0)];
    assert_eq!(
        DynSugenoGrid::new(&two, &s, &[0.0; 3]).unwrap_err(),
        FuzzyError::LengthMismatch {
            param: "table",
            len: 3,
            expected: 2
        }
    );
    assert!(matches!(
        DynSugenoGrid::new(&two, &s, &[0.0, f64::NAN]).unwrap_err(),
        FuzzyError::NonFinite { param: "table", .. }
    ));
    let unordered = Membership::Triangle {
        a: 1.0,
        b: 0.0,
        c: 2.0,
    };
    assert!(matches!(
        DynSugenoGrid::new(&[unordered], &s, &[0.0]).unwrap_err(),
        FuzzyError::Unordered { param: "b", .. }
    ));
    assert!(matches!(
        DynSugenoGrid::new(&s, &s, &[0.0])
            .unwrap()
            .with_fallback(f64::INFINITY)
            .unwrap_err(),
        FuzzyError::NonFinite {
            param: "fallback",
            ..
        }
    ));
}

#[test]
fn dyn_rule_list_errors_name_the_offending_parameter() {
    let s = vec![tri(-1.0, 0.0, 1.0)];
    let one = [DynRule::constant(vec![Some(0)], 1.0)];
    let no_sets: [Vec<Membership<f64>>; 0] = [];
    let new = |sets: &[Vec<Membership<f64>>], rules: &[DynRule<f64>]| {
        DynRuleList::new(sets, rules, TNorm::Product).unwrap_err()
    };
    assert_eq!(new(&no_sets, &one), FuzzyError::Empty { param: "sets" });
    let five = vec![s.clone(); RULES_MAX_INPUTS + 1];
    assert_eq!(
        new(&five, &[DynRule::constant(vec![None; 5], 1.0)]),
        FuzzyError::Capacity {
            param: "inputs",
            len: 5,
            capacity: RULES_MAX_INPUTS
        }
    );
    assert_eq!(
        new(std::slice::from_ref(&s), &[]),
        FuzzyError::Empty { param: "rules" }
    );
    assert_eq!(
        new(&[vec![tri(-1.0, 0.0, 1.0); RULES_MAX_SETS + 1]], &one),
        FuzzyError::Capacity {
            param: "sets",
            len: 17,
            capacity: RULES_MAX_SETS
        }
    );
    assert_eq!(
        new(
            std::slice::from_ref(&s),
            &vec![one[0].clone(); RULES_MAX_RULES + 1]
        ),
        FuzzyError::Capacity {
            param: "rules",
            len: 257,
            capacity: RULES_MAX_RULES
        }
    );
    let two = [s.clone(), s.clone()];
    assert_eq!(
        new(
            &two,
            &[
                DynRule::constant(vec![None, None], 0.0),
                DynRule::constant(vec![Some(0)], 1.0)
            ]
        ),
        FuzzyError::RuleArity {
            rule: 1,
            part: "antecedent",
            len: 1,
            expected: 2
        }
    );
    assert_eq!(
        new(
            &two,
            &[DynRule::affine(
                vec![None, Some(0)],
                0.0,
                vec![1.0, 2.0, 3.0]
            )]
        ),
        FuzzyError::RuleArity {
            rule: 0,
            part: "coeffs",
            len: 3,
            expected: 2
        }
    );
    assert_eq!(
        new(&two, &[DynRule::constant(vec![None, Some(1)], 0.0)]),
        FuzzyError::SetIndex {
            rule: 0,
            input: 1,
            index: 1,
            sets: 1
        }
    );
    assert!(matches!(
        new(
            std::slice::from_ref(&s),
            &[DynRule::constant(vec![Some(0)], f64::NAN)]
        ),
        FuzzyError::NonFinite {
            param: "consequent",
            ..
        }
    ));
    assert!(matches!(
        DynRuleList::new(&[s], &one, TNorm::Min)
            .unwrap()
            .with_fallback(f64::NAN)
            .unwrap_err(),
        FuzzyError::NonFinite {
            param: "fallback",
            ..
        }
    ));
    let msg = FuzzyError::RuleArity {
        rule: 1,
        part: "antecedent",
        len: 1,
        expected: 2,
    }
    .to_string();
    assert_eq!(
        msg,
        "rule 1: `antecedent` has 1 entries, expected one per input (2)"
    );
}

#[test]
fn check_input_count_is_the_first_check_of_dyn_rule_list_new() {
    use fuzzy_core::dynamic::check_input_count;
    assert_eq!(
        check_input_count(0),
        Err(FuzzyError::Empty { param: "sets" })
    );
    for n in 1..=RULES_MAX_INPUTS {
        assert_eq!(check_input_count(n), Ok(()));
    }
    let five = FuzzyError::Capacity {
        param: "inputs",
        len: 5,
        capacity: RULES_MAX_INPUTS,
    };
    assert_eq!(check_input_count(5), Err(five));
    // Before the rules' arity: a rule of the wrong length still gets the input error.
    let s = vec![tri(-1.0, 0.0, 1.0)];
    let bad_rule = [DynRule::constant(vec![Some(0)], 1.0)];
    let err = DynRuleList::new(&vec![s; 5], &bad_rule, TNorm::Product).unwrap_err();
    assert_eq!(err, five);
}
