//! The laws the harmonic field obeys (paper eq. 9, Kim-Khosla panels, docs/design.md section 4):
//! closed-form panel gradients, a C1 regularised sink, a streamline boundary after the
//! density solve, and a potential whose minimum over free space is the goal.

use arm_dyn::control::harmonic::cspace::{arm_clearance, point_segment_distance, Domain};
use arm_dyn::control::harmonic::panels::{
    line_source_gradient, line_source_potential, SourcePanel,
};
use arm_dyn::control::harmonic::{
    sink_gradient, sink_potential, HarmonicController, HarmonicField, HarmonicParams,
};
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::scenario::paper::PaperCase;
use arm_dyn::{ArmError, Vec2};
use proptest::prelude::*;

use crate::common::{paper_obstacles, PAPER_GOAL};

/// docs/design.md section 5's Case 1a: box obstacle 1 across the straight path, disk obstacle 2.
fn case_1a() -> Vec<Obstacle> {
    paper_obstacles(PaperCase::Case1a)
}

/// Case 1b: the box moved out of the way.
fn case_1b() -> Vec<Obstacle> {
    paper_obstacles(PaperCase::Case1b)
}

fn controller(obstacles: &[Obstacle]) -> HarmonicController {
    HarmonicController::new(
        TwoLinkArm::paper(),
        obstacles,
        PAPER_GOAL,
        HarmonicParams::default(),
    )
    .unwrap()
}

/// Simpson quadrature of `lambda int log|z - s| ds` with `n` (even) intervals.
fn quadrature(a: Vec2, b: Vec2, lambda: f64, z: Vec2, n: usize) -> f64 {
    let len = (b - a).norm();
    let f = |s: f64| (z - (a + (b - a) * s)).norm().ln();
    let mut sum = f(0.0) + f(1.0);
    for k in 1..n {
        let w = if k % 2 == 1 { 4.0 } else { 2.0 };
        sum += w * f(k as f64 / n as f64);
    }
    lambda * len * sum / (3.0 * n as f64)
}

fn point() -> impl Strategy<Value = Vec2> {
    (-2.0..2.0f64, -2.0..2.0f64).prop_map(|(x, y)| Vec2::new(x, y))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// grad [lambda int log|z - s| ds] = lambda (log(r_a / r_b) t + beta n_l): checked
    /// against central differences of the closed-form potential, which is itself checked
    /// against quadrature of its defining integral.
    #[test]
    fn panel_gradient_matches_finite_differences(
        a in point(), b in point(), z in point(), lambda in -5.0..5.0f64,
    ) {
        prop_assume!((b - a).norm() > 1e-2);
        prop_assume!(point_segment_distance(z, a, b) > 1e-2);
        let phi = line_source_potential(a, b, lambda, z);
        let q = quadrature(a, b, lambda, z, 2000);
        prop_assert!((phi - q).abs() <= 1e-7 * (1.0 + q.abs()), "potential {} vs quadrature {}", phi, q);
        let g = line_source_gradient(a, b, lambda, z);
        let h = 1e-6;
        let fd = Vec2::new(
            (line_source_potential(a, b, lambda, z + Vec2::x() * h)
                - line_source_potential(a, b, lambda, z - Vec2::x() * h)) / (2.0 * h),
            (line_source_potential(a, b, lambda, z + Vec2::y() * h)
                - line_source_potential(a, b, lambda, z - Vec2::y() * h)) / (2.0 * h),
        );
        prop_assert!((g - fd).norm() <= 1e-6 * (1.0 + g.norm()), "gradient {:?} vs fd {:?}", g, fd);
    }
}

/// The same law for the assembled field `j_art` (sink + panels + bump), in joint
/// coordinates, away from the panels (where the gradient jumps) and including the
/// goal ball, where the bump mixes the obstacle field in.
#[test]
fn field_gradient_matches_finite_differences() {
    for obstacles in [case_1a(), case_1b()] {
        let c = controller(&obstacles);
        let f = c.field();
        let s = f.scale();
        let mut checked = 0;
        let eps = f.eps();
        let around_goal = (0..64).map(|k| {
            let a = k as f64 * 0.7;
            let r = eps * (0.05 + 1.1 * (k as f64 / 64.0));
            s.to_q(s.to_z(PAPER_GOAL) + Vec2::new(a.cos(), a.sin()) * r)
        });
        let grid = (0..30).flat_map(|i| {
            (0..30).map(move |j| Vec2::new(-3.0 + 0.2 * i as f64 + 0.013, -3.0 + 0.2 * j as f64))
        });
        for q in around_goal.chain(grid) {
            let z = s.to_z(q);
            let near_panel = f
                .source_panels()
                .iter()
                .any(|p| point_segment_distance(z, p.a, p.b) < 1e-3);
            if near_panel {
                continue;
            }
            let g = c.gradient(q);
            let h = 1e-6;
            let fd = Vec2::new(
                (c.potential(q + Vec2::x() * h) - c.potential(q - Vec2::x() * h)) / (2.0 * h),
                (c.potential(q + Vec2::y() * h) - c.potential(q - Vec2::y() * h)) / (2.0 * h),
            );
            assert!(
                (g - fd).norm() <= 1e-5 * (1.0 + g.norm()),
                "q {q:?}: {g:?} vs {fd:?}"
            );
            checked += 1;
        }
        assert!(checked > 900);
    }
}

/// j_g = c_g ln max(r, eps) made C1 by the quadratic well: value and slope agree at
/// r = eps, and the assembled field's gradient is continuous across the ball boundary
/// (where the C1 bump ends).
#[test]
fn sink_gradient_is_continuous_at_eps() {
    let (c_g, eps) = (4.0, 0.4);
    let d = 1e-9;
    let (inside, outside) = (eps * (1.0 - d), eps * (1.0 + d));
    assert!((sink_potential(inside, c_g, eps) - sink_potential(outside, c_g, eps)).abs() < 1e-8);
    let zd = Vec2::new(0.2, -0.1);
    let u = Vec2::new(0.6, 0.8);
    let gi = sink_gradient(zd + u * inside, zd, c_g, eps);
    let go = sink_gradient(zd + u * outside, zd, c_g, eps);
    assert!((gi - go).norm() < 1e-7, "{gi:?} vs {go:?}");
    assert!((gi.norm() - c_g / eps).abs() < 1e-7);
    // The slope of the potential is the gradient's magnitude on both sides.
    for r in [0.3 * eps, inside, outside, 2.0 * eps] {
        let h = 1e-7;
        let slope = (sink_potential(r + h, c_g, eps) - sink_potential(r - h, c_g, eps)) / (2.0 * h);
        let g = sink_gradient(zd + u * r, zd, c_g, eps);
        // The second derivative jumps by 2 c_g / eps^2 at eps: central differences that
        // straddle it err by O(h c_g / eps^2) ~ 1e-6.
        assert!((slope - g.dot(&u)).abs() < 1e-5, "r {r}: {slope} vs {g:?}");
    }
    // Whole field across the goal ball's boundary, in every direction.
    for obstacles in [case_1a(), case_1b()] {
        let c = controller(&obstacles);
        let f = c.field();
        let zg = f.scale().to_z(PAPER_GOAL);
        for k in 0..32 {
            let a = core::f64::consts::TAU * k as f64 / 32.0;
            let u = Vec2::new(a.cos(), a.sin());
            let (ji, gi) = f.potential_gradient_z(zg + u * f.eps() * (1.0 - d));
            let (jo, go) = f.potential_gradient_z(zg + u * f.eps() * (1.0 + d));
            assert!((ji - jo).abs() < 1e-7);
            assert!(
                (gi - go).norm() < 1e-6 * (1.0 + gi.norm()),
                "{gi:?} vs {go:?}"
            );
        }
    }
}

/// After the Kim-Khosla solve the C-obstacle boundary is a streamline:
/// n_i . grad j_art(m_i) = 0 at every panel midpoint, seen from the free side, while
/// the sink alone pushes flow through it.
#[test]
fn boundary_is_a_streamline() {
    // A synthetic round C-obstacle, and both paper scenes.
    let disk = |q: Vec2| (q - Vec2::new(0.8, -0.5)).norm() - 0.6;
    let synthetic =
        HarmonicField::from_clearance(PAPER_GOAL, &HarmonicParams::default(), disk).unwrap();
    let a = controller(&case_1a());
    let b = controller(&case_1b());
    for f in [&synthetic, a.field(), b.field()] {
        let report = f.report();
        assert!(report.loops >= 1 && !report.solve.used_least_squares);
        let scale = report.solve.max_external_normal_flow;
        assert!(
            scale > 1.0,
            "the sink alone must cross the boundary: {scale}"
        );
        let mut worst: f64 = 0.0;
        let (mut leak_max, mut leak_sum): (f64, f64) = (0.0, 0.0);
        for (i, p) in f.source_panels().iter().enumerate() {
            let n = p.normal();
            // Discrete residual of the solved system.
            worst = worst.max(f.normal_flow_at_midpoint(i).abs());
            // The field itself, a hair outside the midpoint (one-sided limit).
            let z = p.midpoint() + n * (1e-9 * p.length());
            let flow = n.dot(&f.potential_gradient_z(z).1);
            assert!(
                flow.abs() <= 1e-6 * scale,
                "panel {i}: normal flow {flow} (scale {scale})"
            );
            // Between collocation points the condition holds only approximately
            // (piecewise-constant densities): measured, not asserted.
            for t in [0.25, 0.75] {
                let zq = p.a + (p.b - p.a) * t + n * (1e-9 * p.length());
                let leak = n.dot(&f.potential_gradient_z(zq).1).abs();
                leak_max = leak_max.max(leak);
                leak_sum += leak;
            }
        }
        assert!(worst <= 1e-9 * scale, "residual {worst}");
        let panels = f.source_panels().len();
        println!(
            "panels {panels}: max |n.grad j| at midpoints {worst:.2e}; at quarter points max {:.3}, mean {:.3} of the sink's {scale:.3}",
            leak_max / scale,
            leak_sum / (2 * panels) as f64 / scale
        );
    }
}

#[test]
fn potential_has_its_minimum_at_the_goal() {
    let arm = TwoLinkArm::paper();
    for obstacles in [case_1a(), case_1b()] {
        let c = controller(&obstacles);
        let level = c.params().contour_level;
        assert_eq!(c.potential(PAPER_GOAL), 0.0);
        assert!(c.gradient(PAPER_GOAL).norm() < 1e-12);
        let dom = Domain::default();
        let n = 241;
        let mut free = 0;
        let mut best = (f64::INFINITY, Vec2::zeros());
        for i in 0..n {
            for j in 0..n {
                let q = dom.lo
                    + (dom.hi - dom.lo).component_mul(&Vec2::new(i as f64, j as f64))
                        / (n - 1) as f64;
                if arm_clearance(&arm, &obstacles, 0.0, q) <= level {
                    continue;
                }
                free += 1;
                let v = c.potential(q);
                if v < best.0 {
                    best = (v, q);
                }
                if (q - PAPER_GOAL).norm() > 1e-9 {
                    assert!(v > 0.0, "j_art({q:?}) = {v} <= j_art(q_d) = 0");
                }
            }
        }
        assert!(free > n * n / 2);
        let step = (dom.hi - dom.lo) / (n - 1) as f64;
        assert!(
            (best.1 - PAPER_GOAL).abs().max() <= step.max(),
            "grid minimum at {:?}",
            best.1
        );
        // Strict minimum: j_art rises along every ray from the goal through the ball.
        let s = c.field().scale();
        for k in 0..16 {
            let a = core::f64::consts::TAU * k as f64 / 16.0;
            let u = Vec2::new(a.cos(), a.sin());
            let mut prev = 0.0;
            for m in 1..=30 {
                let r = c.field().eps() * 1.5 * m as f64 / 30.0;
                let v = c.potential(s.to_q(s.to_z(PAPER_GOAL) + u * r));
                assert!(v > prev, "j_art must rise along the ray {a} at r = {r}");
                prev = v;
            }
        }
    }
}

/// The goal ball `|z - z_d| < eps` must hold no C-obstacle, and the goal must be free.
#[test]
fn construction_rejects_a_goal_ball_that_holds_a_c_obstacle() {
    let arm = TwoLinkArm::paper();
    let obstacles = case_1b();
    let big = HarmonicParams {
        eps: 0.9,
        ..HarmonicParams::default()
    };
    let err = HarmonicController::new(arm, &obstacles, PAPER_GOAL, big).unwrap_err();
    assert!(
        matches!(err, ArmError::OutOfRange { name: "eps", .. }),
        "{err}"
    );
    // Goal inside the disk's C-obstacle: link 2 through the disk at (-1.3, 0.25).
    let mut inside = None;
    for i in 0..200 {
        for j in 0..200 {
            let q = Vec2::new(-3.0 + 0.03 * i as f64, -3.0 + 0.03 * j as f64);
            if arm_clearance(&arm, &obstacles, 0.0, q) < -0.05 {
                inside = Some(q);
            }
        }
    }
    let err = HarmonicController::new(arm, &obstacles, inside.unwrap(), HarmonicParams::default())
        .unwrap_err();
    assert!(
        matches!(err, ArmError::OutOfRange { name: "goal", .. }),
        "{err}"
    );
    let outside = HarmonicController::new(
        arm,
        &obstacles,
        Vec2::new(4.0, 0.0),
        HarmonicParams::default(),
    )
    .unwrap_err();
    assert!(matches!(
        outside,
        ArmError::OutOfRange {
            name: "goal[0]",
            ..
        }
    ));
    let bad = HarmonicParams {
        sink_strength: -1.0,
        ..HarmonicParams::default()
    };
    assert!(HarmonicController::new(arm, &obstacles, PAPER_GOAL, bad).is_err());
}

/// Panels are oriented with the obstacle on the left: outward normals point to
/// larger clearance.
#[test]
fn panel_normals_point_out_of_the_c_obstacle() {
    let arm = TwoLinkArm::paper();
    let obstacles = case_1a();
    let c = controller(&obstacles);
    let s = c.field().scale();
    let mut agree = 0;
    let panels: &[SourcePanel] = c.source_panels();
    for p in panels {
        let m = p.midpoint();
        let out = arm_clearance(&arm, &obstacles, 0.0, s.to_q(m + p.normal() * 0.02));
        let inn = arm_clearance(&arm, &obstacles, 0.0, s.to_q(m - p.normal() * 0.02));
        if out > inn {
            agree += 1;
        }
    }
    assert_eq!(agree, panels.len());
}
