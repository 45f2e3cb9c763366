//! The FLL and FIS readers never panic: random lines built from the formats' own
//! vocabulary (keys, term kinds, norms, hedges, numbers, rule words, brackets) and
//! random text give an engine or an error, and every engine read this way writes back
//! to the same text and evaluates without panicking. Random *valid* engines (every term
//! kind, hedges, and/or with parentheses, every norm, weights, locks, defaults) read,
//! write back to the same text, and give bit-identical outputs after the round trip.

use fuzzy_core::format::{from_fis, from_fll, to_fis, to_fll};
use proptest::prelude::*;

const FLL_WORDS: &[&str] = &[
    "Engine:",
    "InputVariable:",
    "OutputVariable:",
    "RuleBlock:",
    "range:",
    "term:",
    "lock-range:",
    "enabled:",
    "default:",
    "aggregation:",
    "defuzzifier:",
    "conjunction:",
    "disjunction:",
    "activation:",
    "rule:",
    "true",
    "false",
    "x",
    "y",
    "z",
    "a",
    "b",
    "c",
    "Triangle",
    "Trapezoid",
    "Ramp",
    "Gaussian",
    "Bell",
    "Cosine",
    "Concave",
    "Binary",
    "Constant",
    "Linear",
    "WeightedAverage",
    "WeightedSum",
    "Minimum",
    "Maximum",
    "AlgebraicProduct",
    "NormalizedSum",
    "General",
    "none",
    "if",
    "then",
    "is",
    "and",
    "or",
    "with",
    "not",
    "very",
    "any",
    "somewhat",
    "(",
    ")",
    "0",
    "1",
    "-1",
    "0.5",
    "2",
    "nan",
    "inf",
    "-inf",
    "1e300",
    "#",
];

const FIS_WORDS: &[&str] = &[
    "[System]",
    "[Input1]",
    "[Input2]",
    "[Output1]",
    "[Rules]",
    "Name='x'",
    "Name='y'",
    "Type='sugeno'",
    "NumInputs=1",
    "NumOutputs=1",
    "NumRules=1",
    "AndMethod='prod'",
    "OrMethod='max'",
    "DefuzzMethod='wtaver'",
    "Range=[0 1]",
    "NumMFs=1",
    "MF1='a':'trimf',[0 0.5 1]",
    "MF1='c':'constant',[1]",
    "MF2='l':'linear',[1 0]",
    "MF1='g':'gaussmf',[0.2 0.5 0 0]",
    "Enabled=0",
    "Default=0.5",
    "LockRange=1",
    "1, 1 (1) : 1",
    "-1.2, 1.3 (0.5) : 2",
    "0, 1 (1) : 1",
    "1 1, 1 (1) : 1",
    "%",
    "=",
    "[",
    "]",
];

fn lines(words: &'static [&'static str]) -> impl Strategy<Value = String> {
    prop::collection::vec(
        prop::collection::vec(prop::sample::select(words), 1..6).prop_map(|w| w.join(" ")),
        0..25,
    )
    .prop_map(|l| l.join("\n"))
}

fn exercise(e: &fuzzy_core::engine::Engine) {
    let n = e.inputs().len();
    for x in [0.0, 0.5, 1.0, -3.0, f64::NAN, f64::INFINITY] {
        let _ = e.evaluate(&vec![x; n]).unwrap();
    }
    let _ = fuzzy_core::codegen::to_rust(e, fuzzy_core::codegen::FloatType::F32);
    let _ = fuzzy_core::codegen::to_c(e, "fuzz");
}

const KINDS: &[(&str, usize)] = &[
    ("Triangle", 3),
    ("Trapezoid", 4),
    ("Rectangle", 2),
    ("Ramp", 2),
    ("Gaussian", 2),
    ("GaussianProduct", 4),
    ("Bell", 3),
    ("Sigmoid", 2),
    ("SigmoidDifference", 4),
    ("SigmoidProduct", 4),
    ("SShape", 2),
    ("ZShape", 2),
    ("PiShape", 4),
    ("Cosine", 2),
    ("Spike", 2),
    ("Concave", 2),
    ("Binary", 2),
];
const TNORMS: &[&str] = &[
    "Minimum",
    "AlgebraicProduct",
    "BoundedDifference",
    "DrasticProduct",
    "EinsteinProduct",
    "HamacherProduct",
    "NilpotentMinimum",
];
const SNORMS: &[&str] = &[
    "Maximum",
    "AlgebraicSum",
    "BoundedSum",
    "DrasticSum",
    "EinsteinSum",
    "HamacherSum",
    "NilpotentMaximum",
    "NormalizedSum",
    "UnboundedSum",
];
const HEDGES: &[&str] = &[
    "",
    "not ",
    "very ",
    "somewhat ",
    "extremely ",
    "seldom ",
    "very not ",
];
const NUMS: &[&str] = &[
    "-2", "-1", "-0.5", "0", "0.25", "0.5", "1", "1.5", "3", "0.1",
];

/// A random valid FLL engine from a seed (a tiny deterministic generator keeps the
/// strategy simple: proptest shrinks the seed).
fn valid_fll(seed: u64) -> String {
    let mut s = seed | 1;
    let mut r = move |n: usize| {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s % n as u64) as usize
    };
    let ni = 1 + r(3);
    let mut t = String::from("Engine: fuzz\n");
    let mut terms = Vec::new();
    for i in 0..ni {
        t += &format!(
            "InputVariable: x{i}\n  range: -1 1\n  lock-range: {}\n",
            r(2) == 0
        );
        let nt = 1 + r(3);
        for k in 0..nt {
            let (kind, ar) = KINDS[r(KINDS.len())];
            let ps: Vec<&str> = (0..ar).map(|_| NUMS[r(NUMS.len())]).collect();
            let h = if r(3) == 0 { " 0.75" } else { "" };
            t += &format!("  term: t{k} {kind} {}{h}\n", ps.join(" "));
        }
        terms.push(nt);
    }
    let no = 1 + r(2);
    for o in 0..no {
        let agg = if r(2) == 0 {
            "none"
        } else {
            SNORMS[r(SNORMS.len())]
        };
        let d = ["WeightedAverage", "WeightedSum"][r(2)];
        let default = ["nan", "0", "2"][r(3)];
        t += &format!(
            "OutputVariable: y{o}\n  range: -1 1\n  lock-range: {}\n  aggregation: {agg}\n  \
             defuzzifier: {d} TakagiSugeno\n  default: {default}\n  term: c0 Constant {}\n  \
             term: c1 Linear {} 0.5\n",
            r(2) == 0,
            NUMS[r(NUMS.len())],
            vec!["0.5"; ni].join(" ")
        );
    }
    t += &format!(
        "RuleBlock: b\n  conjunction: {}\n  disjunction: {}\n",
        TNORMS[r(TNORMS.len())],
        SNORMS[r(SNORMS.len())]
    );
    for _ in 0..1 + r(6) {
        let prop = |r: &mut dyn FnMut(usize) -> usize| {
            let i = r(ni);
            if r(8) == 0 {
                format!("x{i} is {}any", HEDGES[r(2)])
            } else {
                format!("x{i} is {}t{}", HEDGES[r(HEDGES.len())], r(terms[i]))
            }
        };
        let mut ante = prop(&mut r);
        for _ in 0..r(3) {
            let op = ["and", "or"][r(2)];
            ante = if r(3) == 0 {
                format!("({ante}) {op} {}", prop(&mut r))
            } else {
                format!(
                    "{ante} {op} ({} {} {})",
                    prop(&mut r),
                    ["and", "or"][r(2)],
                    prop(&mut r)
                )
            };
        }
        let o = r(no);
        let w = if r(3) == 0 { " with 0.5" } else { "" };
        t += &format!(
            "  rule: if {ante} then y{o} is {}c{}{w}\n",
            HEDGES[r(3)],
            r(2)
        );
    }
    t
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn random_valid_engines_round_trip(seed in any::<u64>()) {
        let text = valid_fll(seed);
        let e = from_fll(&text).map_err(|err| TestCaseError::fail(format!("{err}\n{text}")))?;
        let written = to_fll(&e);
        let back = from_fll(&written).expect("written FLL reads back");
        prop_assert_eq!(to_fll(&back), written.clone());
        for k in 0..20 {
            let x: Vec<f64> = (0..e.inputs().len()).map(|i| -1.3 + 0.13 * ((k * 7 + i * 3) % 21) as f64).collect();
            let (a, b) = (e.evaluate(&x).unwrap(), back.evaluate(&x).unwrap());
            for (p, q) in a.iter().zip(&b) {
                prop_assert!(p.to_bits() == q.to_bits() || (p.is_nan() && q.is_nan()), "{}", written);
            }
        }
        exercise(&e);
    }

    #[test]
    fn fll_never_panics(text in lines(FLL_WORDS)) {
        if let Ok(e) = from_fll(&text) {
            let written = to_fll(&e);
            let back = from_fll(&written).expect("written FLL reads back");
            prop_assert_eq!(to_fll(&back), written);
            exercise(&e);
            let _ = to_fis(&e);
        }
    }

    #[test]
    fn fis_never_panics(text in lines(FIS_WORDS)) {
        if let Ok(e) = from_fis(&text) {
            if let Ok(written) = to_fis(&e) {
                let back = from_fis(&written).expect("written FIS reads back");
                prop_assert_eq!(to_fis(&back).unwrap(), written);
            }
            exercise(&e);
        }
    }

    #[test]
    fn arbitrary_text_never_panics(text in "\\PC{0,300}") {
        let _ = from_fll(&text);
        let _ = from_fis(&text);
    }
}
