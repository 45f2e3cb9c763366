//! Laws of the membership functions: values, vertical edges, the signed zero
//! rule, saturation, NaN, and parameter validation.

#![allow(clippy::needless_range_loop)] // index loops mirror the table notation

use fuzzy_core::{FuzzyError, Membership};
use proptest::prelude::*;

fn tri(a: f64, b: f64, c: f64) -> Membership<f64> {
    Membership::triangle(a, b, c).unwrap()
}

#[test]
fn triangle_is_piecewise_linear_and_exact_at_peak_and_feet() {
    let t = tri(-1.0, 1.0, 2.0);
    assert_eq!(t.eval(-2.0), 0.0);
    assert_eq!(t.eval(-1.0), 0.0);
    assert_eq!(t.eval(0.0), 0.5);
    assert_eq!(t.eval(1.0), 1.0);
    assert_eq!(t.eval(1.5), 0.5);
    assert_eq!(t.eval(2.0), 0.0);
    assert_eq!(t.eval(3.0), 0.0);
    assert_eq!(t.eval(f64::INFINITY), 0.0);
    assert_eq!(t.eval(f64::NEG_INFINITY), 0.0);
}

#[test]
fn right_angled_triangle_has_a_vertical_edge_at_its_peak() {
    // Lies left of a vertical edge at 2: the edge point belongs to the set.
    let left = tri(0.0, 2.0, 2.0);
    assert_eq!(left.eval(1.0), 0.5);
    assert_eq!(left.eval(2.0), 1.0);
    assert_eq!(left.eval(2.0 + 1e-12), 0.0);
    let right = tri(2.0, 2.0, 4.0);
    assert_eq!(right.eval(2.0 - 1e-12), 0.0);
    assert_eq!(right.eval(2.0), 1.0);
    assert_eq!(right.eval(3.0), 0.5);
}

#[test]
fn signed_zero_rule_cl_and_cr() {
    let cl = tri(-0.05, 0.0, 0.0);
    let cr = tri(0.0, 0.0, 0.05);
    assert_eq!(cl.eval(-0.0), 1.0);
    assert_eq!(cl.eval(0.0), 0.0);
    assert_eq!(cr.eval(0.0), 1.0);
    assert_eq!(cr.eval(-0.0), 0.0);
    // Just off zero the sets behave as their side's limit says.
    assert!(cl.eval(-1e-300) > 0.999);
    assert_eq!(cl.eval(1e-300), 0.0);
    assert!(cr.eval(1e-300) > 0.999);
    assert_eq!(cr.eval(-1e-300), 0.0);
    // The same holds in f32.
    let cl32 = Membership::triangle(-0.05_f32, 0.0, 0.0).unwrap();
    assert_eq!(cl32.eval(-0.0), 1.0);
    assert_eq!(cl32.eval(0.0), 0.0);
}

#[test]
fn signed_zero_rule_applies_to_shoulders_and_trapezoids() {
    let ls = Membership::left_shoulder(0.0, 0.0).unwrap();
    assert_eq!(ls.eval(-0.0), 1.0);
    assert_eq!(ls.eval(0.0), 0.0);
    assert_eq!(ls.eval(-5.0), 1.0);
    let rs = Membership::right_shoulder(0.0, 0.0).unwrap();
    assert_eq!(rs.eval(0.0), 1.0);
    assert_eq!(rs.eval(-0.0), 0.0);
    assert_eq!(rs.eval(5.0), 1.0);
    let trap_right_of_zero = Membership::trapezoid(0.0, 0.0, 1.0, 2.0).unwrap();
    assert_eq!(trap_right_of_zero.eval(0.0), 1.0);
    assert_eq!(trap_right_of_zero.eval(-0.0), 0.0);
    let trap_left_of_zero = Membership::trapezoid(-2.0, -1.0, 0.0, 0.0).unwrap();
    assert_eq!(trap_left_of_zero.eval(-0.0), 1.0);
    assert_eq!(trap_left_of_zero.eval(0.0), 0.0);
}

#[test]
fn sets_without_a_vertical_edge_at_zero_ignore_the_sign_of_zero() {
    for m in [
        tri(-1.0, 0.0, 1.0),
        Membership::trapezoid(-1.0, -0.5, 0.5, 1.0).unwrap(),
        Membership::singleton(0.0).unwrap(),
        Membership::gaussian(0.0, 1.0).unwrap(),
        Membership::left_shoulder(0.0, 1.0).unwrap(),
        Membership::right_shoulder(-1.0, 0.0).unwrap(),
    ] {
        assert_eq!(m.eval(0.0), 1.0, "{m:?}");
        assert_eq!(m.eval(-0.0), 1.0, "{m:?}");
    }
}

#[test]
fn shoulders_saturate_towards_their_side() {
    let ls = Membership::left_shoulder(-1.0, 1.0).unwrap();
    assert_eq!(ls.eval(f64::NEG_INFINITY), 1.0);
    assert_eq!(ls.eval(-1e300), 1.0);
    assert_eq!(ls.eval(-1.0), 1.0);
    assert_eq!(ls.eval(0.0), 0.5);
    assert_eq!(ls.eval(1.0), 0.0);
    assert_eq!(ls.eval(f64::INFINITY), 0.0);
    let rs = Membership::right_shoulder(-1.0, 1.0).unwrap();
    assert_eq!(rs.eval(f64::INFINITY), 1.0);
    assert_eq!(rs.eval(1.0), 1.0);
    assert_eq!(rs.eval(0.0), 0.5);
    assert_eq!(rs.eval(-1.0), 0.0);
    assert_eq!(rs.eval(f64::NEG_INFINITY), 0.0);
}

#[test]
fn trapezoid_has_a_plateau() {
    let t = Membership::trapezoid(0.0, 1.0, 3.0, 5.0).unwrap();
    assert_eq!(t.eval(0.5), 0.5);
    assert_eq!(t.eval(1.0), 1.0);
    assert_eq!(t.eval(2.0), 1.0);
    assert_eq!(t.eval(3.0), 1.0);
    assert_eq!(t.eval(4.0), 0.5);
    assert_eq!(t.eval(5.0), 0.0);
    // A rectangle: both edges vertical, closed.
    let r = Membership::trapezoid(1.0, 1.0, 2.0, 2.0).unwrap();
    assert_eq!(r.eval(1.0), 1.0);
    assert_eq!(r.eval(2.0), 1.0);
    assert_eq!(r.eval(0.999), 0.0);
    assert_eq!(r.eval(2.001), 0.0);
}

#[test]
fn singleton_and_gaussian_values() {
    let s = Membership::singleton(0.25).unwrap();
    assert_eq!(s.eval(0.25), 1.0);
    assert_eq!(s.eval(0.25 + 1e-15), 0.0);
    let g = Membership::gaussian(1.0, 2.0).unwrap();
    assert_eq!(g.eval(1.0), 1.0);
    assert!((g.eval(3.0) - (-0.5f64).exp()).abs() < 1e-15);
    assert!((g.eval(-1.0) - (-0.5f64).exp()).abs() < 1e-15);
    assert_eq!(g.eval(f64::INFINITY), 0.0);
    assert_eq!(g.eval(f64::NEG_INFINITY), 0.0);
}

#[test]
fn nan_has_membership_zero_for_every_shape() {
    for m in [
        tri(-1.0, 0.0, 1.0),
        tri(-1.0, 0.0, 0.0),
        Membership::trapezoid(-1.0, 0.0, 1.0, 2.0).unwrap(),
        Membership::left_shoulder(0.0, 1.0).unwrap(),
        Membership::right_shoulder(0.0, 1.0).unwrap(),
        Membership::singleton(0.0).unwrap(),
        Membership::gaussian(0.0, 1.0).unwrap(),
    ] {
        assert_eq!(m.eval(f64::NAN), 0.0, "{m:?}");
    }
}

#[test]
fn support_bounds_the_nonzero_region() {
    assert_eq!(tri(-1.0, 0.0, 2.0).support(), (-1.0, 2.0));
    assert_eq!(
        Membership::left_shoulder(0.0, 1.0).unwrap().support(),
        (f64::NEG_INFINITY, 1.0)
    );
}

#[test]
fn bad_parameters_rejected_with_the_right_error_naming_the_parameter() {
    use FuzzyError::*;
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    let cases: [(Result<Membership<f64>, FuzzyError>, FuzzyError); 16] = [
        (
            Membership::triangle(2.0, 1.0, 3.0),
            Unordered {
                param: "b",
                value: 1.0,
                bound_param: "a",
                bound: 2.0,
            },
        ),
        (
            Membership::triangle(0.0, 2.0, 1.0),
            Unordered {
                param: "c",
                value: 1.0,
                bound_param: "b",
                bound: 2.0,
            },
        ),
        (
            Membership::triangle(1.0, 1.0, 1.0),
            ZeroWidth {
                param: "c",
                value: 1.0,
            },
        ),
        (
            Membership::triangle(0.0, inf, 1.0),
            NonFinite {
                param: "b",
                value: inf,
            },
        ),
        (
            Membership::triangle(0.0, 1.0, -inf),
            NonFinite {
                param: "c",
                value: -inf,
            },
        ),
        (
            Membership::triangle(-1e308, 0.0, 1e308),
            NonFinite {
                param: "c - a",
                value: inf,
            },
        ),
        (
            Membership::trapezoid(0.0, 2.0, 1.0, 3.0),
            Unordered {
                param: "c",
                value: 1.0,
                bound_param: "b",
                bound: 2.0,
            },
        ),
        (
            Membership::trapezoid(0.0, 1.0, 2.0, 1.5),
            Unordered {
                param: "d",
                value: 1.5,
                bound_param: "c",
                bound: 2.0,
            },
        ),
        (
            Membership::trapezoid(3.0, 3.0, 3.0, 3.0),
            ZeroWidth {
                param: "d",
                value: 3.0,
            },
        ),
        (
            Membership::left_shoulder(1.0, 0.0),
            Unordered {
                param: "b",
                value: 0.0,
                bound_param: "a",
                bound: 1.0,
            },
        ),
        (
            Membership::right_shoulder(1.0, -1.0),
            Unordered {
                param: "b",
                value: -1.0,
                bound_param: "a",
                bound: 1.0,
            },
        ),
        (
            Membership::right_shoulder(-inf, 0.0),
            NonFinite {
                param: "a",
                value: -inf,
            },
        ),
        (
            Membership::singleton(inf),
            NonFinite {
                param: "x",
                value: inf,
            },
        ),
        (
            Membership::gaussian(0.0, 0.0),
            NotPositive {
                param: "sigma",
                value: 0.0,
            },
        ),
        (
            Membership::gaussian(0.0, -1.0),
            NotPositive {
                param: "sigma",
                value: -1.0,
            },
        ),
        (
            Membership::gaussian(0.0, inf),
            NonFinite {
                param: "sigma",
                value: inf,
            },
        ),
    ];
    for (i, (got, want)) in cases.into_iter().enumerate() {
        assert_eq!(got, Err(want), "case {i}");
    }
    // NaN never compares equal, so match on the variant and the name.
    match Membership::triangle(nan, 0.0, 1.0) {
        Err(NonFinite { param: "a", value }) => assert!(value.is_nan()),
        other => panic!("{other:?}"),
    }
    match Membership::gaussian(nan, 1.0) {
        Err(NonFinite { param: "mean", .. }) => {}
        other => panic!("{other:?}"),
    }
    // A hand-built invalid variant is caught by validate().
    assert!(matches!(
        Membership::Triangle {
            a: 1.0,
            b: 0.0,
            c: 2.0
        }
        .validate(),
        Err(Unordered { param: "b", .. })
    ));
}

#[test]
fn errors_display_the_parameter_name() {
    let e = Membership::gaussian(0.0, -1.0).unwrap_err();
    let text = e.to_string();
    assert!(text.contains("sigma") && text.contains("-1"), "{text}");
    let e = Membership::triangle(0.0, 2.0, 1.0).unwrap_err().to_string();
    assert!(e.contains("`c`") && e.contains("`b`"), "{e}");
    // It is a std error (boxed through the trait object).
    let boxed: Box<dyn std::error::Error> = Box::new(Membership::singleton(f64::NAN).unwrap_err());
    assert!(boxed.to_string().contains("`x`"));
}

/// Any valid set (parameters sorted from random draws) and any input.
fn any_set() -> impl Strategy<Value = Membership<f64>> {
    let pts = prop::array::uniform4(-10.0..10.0f64).prop_map(|mut p| {
        p.sort_by(f64::total_cmp);
        p
    });
    (0..6usize, pts, 0.01..5.0f64).prop_map(|(kind, p, s)| {
        let m = match kind {
            0 => Membership::triangle(p[0], p[1], p[3]),
            1 => Membership::trapezoid(p[0], p[1], p[2], p[3]),
            2 => Membership::left_shoulder(p[0], p[2]),
            3 => Membership::right_shoulder(p[1], p[3]),
            4 => Membership::singleton(p[1]),
            _ => Membership::gaussian(p[2], s),
        };
        m.unwrap()
    })
}

fn any_input() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => -12.0..12.0f64,
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
    ]
}

proptest! {
    #[test]
    fn membership_stays_in_unit_interval(m in any_set(), x in any_input()) {
        let y = m.eval(x);
        prop_assert!((0.0..=1.0).contains(&y), "{m:?} at {x} gave {y}");
    }

    #[test]
    fn membership_is_zero_outside_support(m in any_set(), x in -12.0..12.0f64) {
        let (lo, hi) = m.support();
        if x < lo || x > hi {
            prop_assert_eq!(m.eval(x), 0.0);
        }
    }

    #[test]
    fn adjacent_triangles_sum_to_one(a in -5.0..0.0f64, w1 in 0.01..5.0f64, w2 in 0.01..5.0f64, f in 0.0..=1.0f64) {
        // Two triangles sharing peak and foot: memberships on [b, c] sum to 1.
        let b = a + w1;
        let c = b + w2;
        let t1 = Membership::triangle(a, b, c).unwrap();
        let t2 = Membership::triangle(b, c, c + 1.0).unwrap();
        let x = b + f * (c - b);
        let s = t1.eval(x) + t2.eval(x);
        prop_assert!((s - 1.0).abs() <= 4.0 * f64::EPSILON, "sum {s}");
    }
}
