//! FLL and FIS: errors name the line and what was expected (duplicates and unsupported
//! features by name), round trips text -> engine -> text -> engine give the same engine
//! and bit-identical outputs, and the paper's rule base survives FLL and FIS.

use fuzzy_core::engine::{paper_engine, Engine, EngineError};
use fuzzy_core::format::{from_fis, from_fll, to_fis, to_fll};
use std::path::Path;

fn data(sub: &str) -> Vec<(String, String)> {
    let dir = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data")).join(sub);
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .map(|p| {
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read_to_string(&p).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

fn sample(e: &Engine) -> Vec<Vec<f64>> {
    let mut pts = Vec::new();
    for k in 0..300 {
        pts.push(
            e.inputs()
                .iter()
                .enumerate()
                .map(|(i, v)| {
                    let u = ((k * 7919 + i * 104_729) % 1000) as f64 / 999.0;
                    v.minimum - 0.2 * (v.maximum - v.minimum) + 1.4 * (v.maximum - v.minimum) * u
                })
                .collect(),
        );
    }
    pts
}

fn same_outputs(a: &Engine, b: &Engine) {
    for p in sample(a) {
        let (ya, yb) = (a.evaluate(&p).unwrap(), b.evaluate(&p).unwrap());
        for (x, y) in ya.iter().zip(&yb) {
            assert!(
                x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan()),
                "{p:?}: {x} vs {y}"
            );
        }
    }
}

#[test]
fn fll_round_trip_is_exact() {
    for (name, text) in data("fll") {
        let a = from_fll(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        let written = to_fll(&a);
        let b = from_fll(&written).unwrap_or_else(|e| panic!("{name} rewritten: {e}\n{written}"));
        assert_eq!(
            written,
            to_fll(&b),
            "{name}: the same engine (NaN defaults compare by text)"
        );
        same_outputs(&a, &b);
    }
}

#[test]
fn fis_round_trip_is_exact() {
    for (name, text) in data("fis") {
        let a = from_fis(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        let written = to_fis(&a).unwrap();
        let b = from_fis(&written).unwrap_or_else(|e| panic!("{name} rewritten: {e}\n{written}"));
        assert_eq!(a, b, "{name}");
        same_outputs(&a, &b);
        // FIS -> FLL -> engine: the same engine too.
        let c = from_fll(&to_fll(&a)).unwrap();
        assert_eq!(a, c, "{name} through FLL");
        same_outputs(&a, &c);
    }
}

#[test]
fn fis_import_reads_matlab_parameter_orders() {
    let text = &data("fis")
        .into_iter()
        .find(|(n, _)| n == "tipper_sugeno.fis")
        .unwrap()
        .1;
    let e = from_fis(text).unwrap();
    let service = &e.inputs()[0].terms;
    assert_eq!(
        service[0].1.params(),
        &[0.0, 1.5],
        "gaussmf [sigma c] -> Gaussian c sigma"
    );
    assert_eq!(
        service[1].1.params(),
        &[5.0, 2.0, 3.0],
        "gbellmf [a b c] -> Bell c a b"
    );
    assert_eq!(service[2].1.params(), &[8.0, 1.0, 10.0, 2.0], "gauss2mf");
    let food = &e.inputs()[1].terms;
    assert_eq!(
        food[0].1.params(),
        &[3.0, -2.0],
        "sigmf [a c] -> Sigmoid c a"
    );
    assert_eq!(
        food[1].1.params(),
        &[2.0, 3.0, 2.0, 7.0],
        "dsigmf [a1 c1 a2 c2]"
    );
    assert_eq!(
        e.outputs()[0].default,
        15.0,
        "MATLAB: the middle of the range"
    );
    match &e.outputs()[0].terms[1].1 {
        fuzzy_core::engine::OutputTerm::Linear {
            coefficients,
            constant,
        } => {
            assert_eq!(coefficients, &[0.5, 0.25, -0.01]);
            assert_eq!(*constant, 10.0, "linear: the constant last");
        }
        t => panic!("{t:?}"),
    }
}

#[test]
fn paper_rule_base_through_fll_and_fis() {
    let (em, dm, df) = (1.5, 0.05, 0.15);
    let paper = fuzzy_core::paper_rule_base(em, dm, df).unwrap();
    let e = paper_engine(em, dm, df).unwrap();
    let via_fll = from_fll(&to_fll(&e)).unwrap();
    let via_fis = from_fis(&to_fis(&e).unwrap()).unwrap();
    assert_eq!(e, via_fll);
    same_outputs(&e, &via_fis);
    // The FIS text carries MATLAB's operators and no block name; the numbers are the same.
    assert_eq!(to_fis(&via_fis).unwrap(), to_fis(&e).unwrap());
    let mut worst = 0.0_f64;
    for i in 0..=120 {
        for j in 0..=120 {
            let x = -1.2 * em + 2.4 * em * i as f64 / 120.0;
            let d = -1.2 * df + 2.4 * df * j as f64 / 120.0;
            if d == 0.0 {
                continue; // FLL/FIS have no signed zero rule (see paper_engine)
            }
            let want = paper.eval_full(x, d);
            for g in [&e, &via_fll, &via_fis] {
                let y = g.evaluate(&[x, d]).unwrap()[0];
                worst = worst.max((y - want).abs());
            }
        }
    }
    println!("paper via FLL/FIS: max |engine - PaperFis| = {worst:e}");
    assert!(worst <= 1e-15, "{worst}");
    // At the peaks the numbers are exact.
    assert_eq!(e.evaluate(&[1.5, 0.15]).unwrap()[0], paper.eval(1.5, 0.15));
    // At d = 0 the general engine averages the CL and CR columns.
    let y0 = e.evaluate(&[0.0, 0.0]).unwrap()[0];
    assert_eq!(y0, 0.5 * (paper.eval(0.0, -0.0) + paper.eval(0.0, 0.0)));
}

fn err_fll(text: &str) -> EngineError {
    from_fll(text).expect_err("must be rejected")
}

#[test]
fn fll_errors_name_the_line_and_what_was_expected() {
    let head = "Engine: e\nInputVariable: x\n  range: 0 1\n  term: a Triangle 0 0.5 1\n";
    let out =
        "OutputVariable: y\n  range: 0 1\n  defuzzifier: WeightedAverage\n  term: c Constant 1\n";
    let cases: Vec<(String, usize, &str)> = vec![
        (
            format!("{head}  term: a Ramp 0 1\n"),
            5,
            "duplicate term name 'a'",
        ),
        (
            format!("{head}  term: b Triangle 0 1\n"),
            5,
            "expected 3 parameters for Triangle (or 4 including the height)",
        ),
        (
            format!("{head}  term: b Discrete 0 1 1 0\n"),
            5,
            "unsupported: term 'Discrete'",
        ),
        (
            format!("{head}  range: 0\n"),
            5,
            "expected a range of two numbers",
        ),
        (
            format!("{head}  lock-range: yes\n"),
            5,
            "expected 'true' or 'false', found 'yes'",
        ),
        (
            format!("{head}  colour: red\n"),
            5,
            "expected a key of InputVariable",
        ),
        (
            format!("{head}  term: b Triangle 0 x 1\n"),
            5,
            "expected a number (term parameter), found 'x'",
        ),
        (
            format!("{head}OutputVariable: y\n  defuzzifier: Centroid 100\n"),
            6,
            "unsupported: defuzzifier 'Centroid'",
        ),
        (
            format!("{head}OutputVariable: y\n  lock-previous: true\n"),
            6,
            "unsupported: lock-previous: true",
        ),
        (
            format!("{head}OutputVariable: y\n  term: t Triangle 0 1 2\n"),
            6,
            "unsupported: output term 'Triangle'",
        ),
        (
            format!("{head}OutputVariable: x\n"),
            5,
            "duplicate variable name 'x'",
        ),
        (
            format!("{head}{out}RuleBlock:\n  activation: Highest 2\n"),
            10,
            "unsupported: activation 'Highest'",
        ),
        (
            format!("{head}{out}RuleBlock:\n  conjunction: Product\n"),
            10,
            "expected a T-norm (Minimum, AlgebraicProduct",
        ),
        (
            format!("{head}{out}RuleBlock:\n  rule: if x is b then y is c\n"),
            10,
            "unknown term 'b' of input 'x'",
        ),
        (
            format!("{head}{out}RuleBlock:\n  rule: if z is a then y is c\n"),
            10,
            "unknown input variable 'z'",
        ),
        (
            format!("{head}{out}RuleBlock:\n  rule: if x is a y is c\n"),
            10,
            "expected keyword 'then'",
        ),
        (
            format!("{head}{out}RuleBlock:\n  rule: if x a then y is c\n"),
            10,
            "expected keyword 'is', found 'a'",
        ),
        (
            format!("{head}{out}RuleBlock:\n  rule: if x is a and x is a then y is c\n"),
            10,
            "no conjunction",
        ),
        (
            format!("{head}{out}RuleBlock:\n  rule: if x is a then y is c with w\n"),
            10,
            "expected a number (rule weight)",
        ),
        (
            format!("{head}{out}RuleBlock:\n  rule: if y is c then y is c\n"),
            10,
            "unsupported: output variable 'y' in an antecedent",
        ),
        ("rule: if\n".to_string(), 1, "expected a section"),
    ];
    for (text, line, msg) in cases {
        let e = err_fll(&text);
        assert_eq!(e.line(), Some(line), "{e} (for {msg})");
        assert!(e.to_string().contains(msg), "'{e}' should contain '{msg}'");
        assert!(e.to_string().starts_with(&format!("line {line}: ")), "{e}");
    }
}

#[test]
fn fis_errors_name_the_line_and_what_was_expected() {
    let sys = "[System]\nName='e'\nType='sugeno'\nNumInputs=1\nNumOutputs=1\nAndMethod='prod'\n";
    let input = "[Input1]\nName='x'\nRange=[0 1]\nNumMFs=1\nMF1='a':'trimf',[0 0.5 1]\n";
    let output = "[Output1]\nName='y'\nRange=[0 1]\nNumMFs=1\nMF1='c':'constant',[1]\n";
    let cases: Vec<(String, usize, &str)> = vec![
        (
            "[System]\nType='mamdani'\n".into(),
            2,
            "unsupported: Type='mamdani'",
        ),
        (
            format!("{sys}DefuzzMethod='centroid'\n"),
            7,
            "unsupported: DefuzzMethod='centroid'",
        ),
        (
            format!("{sys}AndMethod='and'\n"),
            7,
            "expected AndMethod 'prod' or 'min'",
        ),
        (
            format!("{sys}{input}MF2='a':'trimf',[0 1 2]\n"),
            12,
            "duplicate term name 'a'",
        ),
        (
            format!("{sys}[Input1]\nName='x'\nRange=[0 1]\nMF1='a':'foomf',[0 1]\n"),
            10,
            "expected a membership function (trimf",
        ),
        (
            format!("{sys}[Input1]\nName='x'\nRange=[0 1]\nMF1='a':'gaussmf',[1]\n"),
            10,
            "expected 2 parameters for gaussmf",
        ),
        (
            format!("{sys}{input}{output}[Rules]\n1, 1.99 (1) : 1\n"),
            18,
            "unsupported: 'any' (code .99) on an output",
        ),
        (
            format!("{sys}{input}{output}[Rules]\n1.7, 1 (1) : 1\n"),
            18,
            "hedge fraction",
        ),
    ];
    for (text, line, msg) in cases {
        let e = from_fis(&text).expect_err(msg);
        assert_eq!(e.line(), Some(line), "{e} (for {msg})");
        assert!(e.to_string().contains(msg), "'{e}' should contain '{msg}'");
    }
}

#[test]
fn fis_export_refuses_what_fis_cannot_express() {
    let all_terms = &data("fll")
        .into_iter()
        .find(|(n, _)| n == "all_terms.fll")
        .unwrap()
        .1;
    let e = from_fll(all_terms).unwrap();
    let err = to_fis(&e).unwrap_err();
    assert!(matches!(err, EngineError::Unsupported { .. }), "{err}");
    assert!(err.to_string().contains("no FIS equivalent"), "{err}");
    let locked = "InputVariable: p\n  range: 0 1\n  lock-range: true\n  term: a Ramp 0 1\n\
                  OutputVariable: y\n  range: 0 1\n  defuzzifier: WeightedAverage\n  \
                  term: c Constant 1\nRuleBlock:\n  rule: if p is a then y is c\n";
    let err = to_fis(&from_fll(locked).unwrap()).unwrap_err();
    assert!(err.to_string().contains("lock-range on input 'p'"), "{err}");
    let two = format!("{locked}RuleBlock:\n  rule: if p is a then y is c\n")
        .replace("lock-range: true", "lock-range: false");
    let err = to_fis(&from_fll(&two).unwrap()).unwrap_err();
    assert!(err.to_string().contains("2 rule blocks"), "{err}");
}

#[test]
fn fis_reads_matlab_padding_names_and_fuzzylite_keys() {
    // MATLAB pads parameter vectors with zeros; names become identifiers as in fuzzylite;
    // fuzzylite's FIS keys Enabled / Default / LockRange are honoured.
    let text = "[System]\nName='pad'\nType='sugeno'\nNumInputs=1\nNumOutputs=1\nNumRules=1\n\
                AndMethod='prod'\nDefuzzMethod='wtaver'\n\n[Input1]\nName='Food-Quality'\n\
                Enabled=1\nRange=[0 1]\nNumMFs=1\nMF1='so-so':'gbellmf',[0.5 2 0.5 0]\n\n\
                [Output1]\nName='tip'\nRange=[0 30]\nDefault=7\nLockRange=1\nNumMFs=1\n\
                MF1='k':'constant',[40 0 0]\n\n[Rules]\n1, 1 (1) : 1\n";
    let e = from_fis(text).unwrap();
    assert_eq!(e.inputs()[0].name, "FoodQuality");
    assert_eq!(e.inputs()[0].terms[0].0, "soso");
    assert_eq!(e.inputs()[0].terms[0].1.params(), &[0.5, 0.5, 2.0]);
    let o = &e.outputs()[0];
    assert_eq!((o.default, o.lock_range), (7.0, true));
    assert_eq!(
        e.evaluate(&[0.5]).unwrap(),
        vec![30.0],
        "40, clamped into [0, 30]"
    );
    let bad = text.replace("[0.5 2 0.5 0]", "[0.5 2 0.5 1]");
    let err = from_fis(&bad).unwrap_err();
    assert!(
        err.to_string()
            .contains("line 15: expected 3 parameters for gbellmf"),
        "{err}"
    );
    let err = from_fis(&text.replace("LockRange=1", "LockPrevious=1")).unwrap_err();
    assert!(
        err.to_string().contains("unsupported: LockPrevious=1"),
        "{err}"
    );
}
