//! The general engine's formulas with hand-computed values: every input term (and the
//! height), every hedge, every T-norm and S-norm, and the evaluation rules (weights,
//! WeightedAverage / WeightedSum, aggregation of one term's activations, `any`, disabled
//! variables, range locks, default and nothing-fired).

use fuzzy_core::engine::*;
use fuzzy_core::format::from_fll;

fn t(kind: TermKind, p: &[f64]) -> InputTerm {
    InputTerm::new(kind, p, 1.0).unwrap()
}

fn close(a: f64, b: f64) {
    assert!((a - b).abs() <= 1e-15 * b.abs().max(1.0), "{a} != {b}");
}

#[test]
fn every_input_term_by_hand() {
    use TermKind::*;
    close(t(Triangle, &[0.0, 1.0, 2.0]).membership(0.5), 0.5);
    close(t(Triangle, &[0.0, 1.0, 2.0]).membership(1.0), 1.0);
    close(t(Triangle, &[0.0, 1.0, 2.0]).membership(2.5), 0.0);
    close(
        InputTerm::new(Triangle, &[0.0, 1.0, 2.0], 0.5)
            .unwrap()
            .membership(0.5),
        0.25,
    );
    close(t(Trapezoid, &[0.0, 1.0, 2.0, 3.0]).membership(2.5), 0.5);
    close(
        t(Trapezoid, &[f64::NEG_INFINITY, f64::NEG_INFINITY, 2.0, 3.0]).membership(-1e300),
        1.0,
    );
    close(t(Rectangle, &[1.0, -1.0]).membership(0.0), 1.0);
    close(t(Rectangle, &[1.0, -1.0]).membership(2.0), 0.0);
    close(t(Ramp, &[0.0, 2.0]).membership(0.5), 0.25);
    close(t(Ramp, &[2.0, 0.0]).membership(0.5), 0.75);
    close(t(Ramp, &[0.0, 2.0]).membership(5.0), 1.0);
    assert!(
        t(Ramp, &[1.0, 1.0]).membership(0.0).is_nan(),
        "fuzzylite: NaN when start = end"
    );
    close(t(Gaussian, &[0.0, 1.0]).membership(1.0), (-0.5f64).exp());
    close(
        t(GaussianProduct, &[0.0, 1.0, 2.0, 1.0]).membership(1.0),
        1.0,
    );
    close(
        t(GaussianProduct, &[0.0, 1.0, 2.0, 1.0]).membership(3.0),
        (-0.5f64).exp(),
    );
    close(t(Bell, &[0.0, 1.0, 1.0]).membership(1.0), 0.5);
    close(
        t(Bell, &[0.0, 2.0, 3.0]).membership(1.0),
        1.0 / (1.0 + 0.5f64.powi(6)),
    );
    close(t(Sigmoid, &[0.0, 2.0]).membership(0.0), 0.5);
    let sig = |x: f64, i: f64, s: f64| 1.0 / (1.0 + (-s * (x - i)).exp());
    close(
        t(SigmoidDifference, &[-1.0, 5.0, 5.0, 1.0]).membership(0.0),
        (sig(0.0, -1.0, 5.0) - sig(0.0, 1.0, 5.0)).abs(),
    );
    close(
        t(SigmoidProduct, &[-1.0, 5.0, -5.0, 1.0]).membership(0.0),
        sig(0.0, -1.0, 5.0) * sig(0.0, 1.0, -5.0),
    );
    close(t(SShape, &[0.0, 2.0]).membership(0.5), 0.125);
    close(t(SShape, &[0.0, 2.0]).membership(1.5), 0.875);
    close(t(ZShape, &[0.0, 2.0]).membership(0.5), 0.875);
    close(t(ZShape, &[0.0, 2.0]).membership(1.5), 0.125);
    close(t(PiShape, &[0.0, 1.0, 2.0, 3.0]).membership(0.5), 0.5);
    close(t(PiShape, &[0.0, 1.0, 2.0, 3.0]).membership(1.5), 1.0);
    close(t(Cosine, &[0.0, 2.0]).membership(0.5), 0.5);
    close(t(Cosine, &[0.0, 2.0]).membership(0.0), 1.0);
    close(t(Cosine, &[0.0, 2.0]).membership(1.5), 0.0);
    close(t(Spike, &[0.0, 10.0]).membership(1.0), (-1.0f64).exp());
    close(t(Concave, &[0.0, 1.0]).membership(0.0), 0.5);
    close(t(Concave, &[0.0, 1.0]).membership(2.0), 1.0);
    close(t(Concave, &[1.0, 0.0]).membership(1.0), 0.5);
    close(t(Binary, &[0.0, 1.0]).membership(0.0), 1.0);
    close(t(Binary, &[0.0, 1.0]).membership(-1.0), 0.0);
    close(t(Binary, &[0.0, -1.0]).membership(-1.0), 1.0);
    for k in TermKind::ALL {
        let p = vec![0.5; k.arity()];
        assert!(
            t(k, &p).membership(f64::NAN).is_nan(),
            "{k}: NaN in, NaN out"
        );
        assert_eq!(k.name().parse::<TermKind>(), Ok(k));
    }
    assert!(InputTerm::new(Triangle, &[0.0, 1.0], 1.0).is_err());
    assert!(InputTerm::new(Triangle, &[0.0, f64::NAN, 1.0], 1.0).is_err());
}

#[test]
fn every_hedge_by_hand() {
    close(Hedge::Very.apply(0.5), 0.25);
    close(Hedge::Somewhat.apply(0.25), 0.5);
    close(Hedge::Extremely.apply(0.25), 0.125);
    close(Hedge::Extremely.apply(0.75), 0.875);
    close(Hedge::Seldom.apply(0.5), 0.5);
    close(Hedge::Seldom.apply(0.82), 0.7);
    close(Hedge::Not.apply(0.3), 0.7);
    close(Hedge::Any.apply(f64::NAN), 1.0);
    for h in Hedge::ALL {
        assert_eq!(h.name().parse::<Hedge>(), Ok(h));
    }
}

#[test]
fn every_norm_by_hand() {
    use SNormKind as S;
    use TNormKind as T;
    let (a, b) = (0.5, 0.8);
    close(T::Minimum.compute(a, b), 0.5);
    close(T::AlgebraicProduct.compute(a, b), 0.4);
    close(T::BoundedDifference.compute(a, b), 0.5 + 0.8 - 1.0);
    close(T::DrasticProduct.compute(a, b), 0.0);
    close(T::DrasticProduct.compute(1.0, 0.3), 0.3);
    close(T::EinsteinProduct.compute(a, b), 0.4 / (2.0 - (1.3 - 0.4)));
    close(T::HamacherProduct.compute(a, b), 0.4 / (1.3 - 0.4));
    close(T::HamacherProduct.compute(0.0, 0.0), 0.0);
    close(T::NilpotentMinimum.compute(a, b), 0.5);
    close(T::NilpotentMinimum.compute(0.2, 0.3), 0.0);
    close(S::Maximum.compute(a, b), 0.8);
    close(S::AlgebraicSum.compute(a, b), 1.3 - 0.4);
    close(S::BoundedSum.compute(a, b), 1.0);
    close(S::DrasticSum.compute(a, b), 1.0);
    close(S::DrasticSum.compute(0.0, 0.3), 0.3);
    close(S::EinsteinSum.compute(a, b), 1.3 / 1.4);
    close(S::HamacherSum.compute(a, b), (1.3 - 0.8) / (1.0 - 0.4));
    close(S::HamacherSum.compute(1.0, 1.0), 1.0);
    close(S::NilpotentMaximum.compute(a, b), 1.0);
    close(S::NilpotentMaximum.compute(0.2, 0.3), 0.3);
    close(S::NormalizedSum.compute(a, b), 1.0);
    close(S::NormalizedSum.compute(0.2, 0.3), 0.5);
    close(S::UnboundedSum.compute(a, b), 1.3);
    // numpy's NaN rules: minimum/maximum propagate NaN
    assert!(T::Minimum.compute(f64::NAN, 0.5).is_nan());
    assert!(S::Maximum.compute(0.5, f64::NAN).is_nan());
    for n in T::ALL {
        assert_eq!(n.name().parse::<T>(), Ok(*n));
    }
    for n in S::ALL {
        assert_eq!(n.name().parse::<S>(), Ok(*n));
    }
}

const BASE: &str = "Engine: e
InputVariable: x
  range: 0 1
  lock-range: LOCKX
  term: low Ramp 1 0
  term: high Ramp 0 1
  term: mid Triangle 0.25 0.5 0.75
InputVariable: off
  enabled: false
  range: 0 1
  term: all Rectangle -10 10
OutputVariable: y
  range: 0 10
  lock-range: LOCKY
  aggregation: AGG
  defuzzifier: DEFUZZ
  default: DEFAULT
  term: small Constant 2
  term: big Constant 8
  term: lin Linear 4 0 1
RuleBlock: r
  conjunction: Minimum
  disjunction: Maximum
  rule: if x is low then y is small
  rule: if x is high then y is big with 0.5
  rule: if x is mid then y is big
  rule: if off is all then y is lin
";

fn engine(lockx: bool, locky: bool, agg: &str, defuzz: &str, default: &str) -> Engine {
    let text = BASE
        .replace("LOCKX", if lockx { "true" } else { "false" })
        .replace("LOCKY", if locky { "true" } else { "false" })
        .replace("AGG", agg)
        .replace("DEFUZZ", defuzz)
        .replace("DEFAULT", default);
    from_fll(&text).unwrap()
}

#[test]
fn weighted_average_with_weights_and_aggregation() {
    let e = engine(false, false, "none", "WeightedAverage", "nan");
    // x = 0.25: low 0.75, high 0.25 (weight 0.5 -> 0.125), mid 0; `off` is disabled (0).
    // Terms: small 0.75; big: 0.125 + 0 summed (no aggregation); lin (4 x + 1) weight 0.
    let y = e.evaluate(&[0.25, 0.0]).unwrap()[0];
    close(
        y,
        (0.75 * 2.0 + 0.125 * 8.0 + 0.0 * 2.0) / (0.75 + 0.125 + 0.0),
    );
    // x = 0.5: low 0.5, high 0.5 * 0.5, mid 1: big aggregated by Maximum -> max(0.25, 1).
    let e = engine(false, false, "Maximum", "WeightedAverage", "nan");
    close(
        e.evaluate(&[0.5, 0.0]).unwrap()[0],
        (0.5 * 2.0 + 1.0 * 8.0) / 1.5,
    );
    let e = engine(false, false, "none", "WeightedAverage", "nan");
    close(
        e.evaluate(&[0.5, 0.0]).unwrap()[0],
        (0.5 * 2.0 + 1.25 * 8.0) / 1.75,
    );
    // WeightedSum: fuzzylite's (sum wz / sum w) * sum w
    let e = engine(false, false, "none", "WeightedSum", "nan");
    let (ws, sw) = (0.5 * 2.0 + 1.25 * 8.0, 1.75);
    assert_eq!(e.evaluate(&[0.5, 0.0]).unwrap()[0], (ws / sw) * sw);
}

#[test]
fn range_locks_default_and_nothing_fired() {
    // Unlocked: x = 2 is beyond the range: high = 1 (ramp), low = 0.
    let e = engine(false, false, "none", "WeightedAverage", "nan");
    close(e.evaluate(&[2.0, 0.0]).unwrap()[0], 8.0);
    // NaN input: every degree NaN -> output NaN (no default)...
    assert!(e.evaluate(&[f64::NAN, 0.0]).unwrap()[0].is_nan());
    // ... or the default, clamped into the range if the output locks it.
    let e = engine(false, false, "none", "WeightedAverage", "12");
    assert_eq!(e.evaluate(&[f64::NAN, 0.0]).unwrap()[0], 12.0);
    let e = engine(false, true, "none", "WeightedAverage", "12");
    assert_eq!(e.evaluate(&[f64::NAN, 0.0]).unwrap()[0], 10.0);
    // Locked input: x = -3 is clamped to 0 (low = 1).
    let e = engine(true, false, "none", "WeightedAverage", "nan");
    close(e.evaluate(&[-3.0, 0.0]).unwrap()[0], 2.0);
    // Nothing fires with weights 0: Ramp gives 0 for both only outside; use an engine
    // with a gap.
    let gap = from_fll(
        "InputVariable: x\n  range: 0 1\n  term: a Rectangle 0 0.2\nOutputVariable: y\n  \
         range: 0 1\n  defuzzifier: WeightedAverage\n  default: nan\n  term: c Constant 1\n\
         RuleBlock:\n  rule: if x is a then y is c\n",
    )
    .unwrap();
    assert!(gap.evaluate(&[0.5]).unwrap()[0].is_nan());
    let mut out = [0.0];
    assert_eq!(gap.evaluate_into(&[0.1], &mut out).unwrap(), 1, "fired");
    assert_eq!(
        gap.evaluate_into(&[0.5], &mut out).unwrap(),
        0,
        "nothing fired"
    );
}

#[test]
fn any_not_any_and_hedge_order() {
    let e = from_fll(
        "InputVariable: x\n  range: 0 1\n  term: a Triangle 0 0.5 1\nOutputVariable: y\n  \
         range: 0 1\n  defuzzifier: WeightedSum\n  term: c Constant 1\nOutputVariable: z\n  \
         range: 0 1\n  defuzzifier: WeightedSum\n  term: c Constant 1\nRuleBlock:\n  \
         conjunction: AlgebraicProduct\n  rule: if x is very not a then y is c\n  \
         rule: if x is any then z is c\n",
    )
    .unwrap();
    // x = 0.25: a = 0.5, very(not(0.5)) = 0.25; `any` is 1.
    let y = e.evaluate(&[0.25]).unwrap();
    close(y[0], 0.25);
    close(y[1], 1.0);
    // Consequent hedges modify the degree, and the change carries to later conclusions.
    let e = from_fll(
        "InputVariable: x\n  range: 0 1\n  term: a Ramp 0 1\nOutputVariable: y\n  range: 0 1\n  \
         defuzzifier: WeightedSum\n  term: c Constant 1\nOutputVariable: z\n  range: 0 1\n  \
         defuzzifier: WeightedSum\n  term: c Constant 1\nRuleBlock:\n  \
         rule: if x is a then y is very c and z is c\n",
    )
    .unwrap();
    let y = e.evaluate(&[0.5]).unwrap();
    close(y[0], 0.25);
    close(y[1], 0.25);
}

#[test]
fn engine_limits() {
    let mut inputs = Vec::new();
    for i in 0..9 {
        inputs.push(InputVariable::new(format!("x{i}"), 0.0, 1.0));
    }
    let out = vec![OutputVariable::new("y", 0.0, 1.0)];
    assert!(matches!(
        Engine::new("e", inputs.clone(), out.clone(), vec![]),
        Err(EngineError::Capacity {
            what: "inputs",
            len: 9,
            ..
        })
    ));
    inputs.truncate(8);
    assert!(Engine::new("e", inputs, out, vec![]).is_ok());
}

#[test]
fn nan_and_infinite_activations_are_stored_as_fuzzylite_stores_them() {
    // Ramp 0.5 0.5 is NaN everywhere (fuzzylite's formula); fuzzylite's Activated.degree
    // setter turns a NaN activation into 0 (and -inf into 0, +inf into 1), so the rule
    // activates nothing instead of making the output NaN.
    let e = from_fll(
        "InputVariable: x\n  range: 0 1\n  term: broken Ramp 0.5 0.5\n  term: up Ramp 0 1\n\
         OutputVariable: y\n  range: 0 10\n  defuzzifier: WeightedAverage\n  \
         term: a Constant 2\n  term: b Constant 8\nRuleBlock:\n  \
         rule: if x is broken then y is a\n  rule: if x is up then y is b\n  \
         rule: if x is broken then y is b\n",
    )
    .unwrap();
    assert!(t(TermKind::Ramp, &[0.5, 0.5]).membership(0.3).is_nan());
    // a: NaN -> 0; b: 0.3, then + (NaN -> 0): 0.3 (checked against pyfuzzylite: 8.0)
    close(e.evaluate(&[0.3]).unwrap()[0], 8.0);
    let e2 = from_fll(
        "InputVariable: x\n  range: 0 1\n  term: broken Ramp 0.5 0.5\n  term: up Ramp 0 1\n\
         OutputVariable: y\n  range: 0 10\n  defuzzifier: WeightedAverage\n  \
         term: a Constant 2\n  term: b Constant 8\nRuleBlock:\n  \
         rule: if x is broken then y is a\n  rule: if x is up then y is b\n",
    )
    .unwrap();
    close(e2.evaluate(&[0.3]).unwrap()[0], 8.0);
    close(kernels::activation(f64::INFINITY), 1.0);
    close(kernels::activation(f64::NEG_INFINITY), 0.0);
    close(kernels::activation(f64::NAN), 0.0);
}
