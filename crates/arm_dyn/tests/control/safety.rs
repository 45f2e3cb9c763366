//! The safety filter (`arm_dyn::control::safety`): the projection is the nearest feasible
//! torque whenever one exists (checked against a brute-force search), the filtered torque
//! satisfies every barrier row whenever the filter reports it feasible, and the rows'
//! model of `h'` and `h''` agrees with finite differences of the sensed clearance.

use arm_dyn::control::safety::{project, HalfPlane, SafetyConfig, SafetyFilter, SafetyState};
use arm_dyn::control::ControlInput;
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::geometry::proximity::{sense, Proximity};
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::{ArmState, Point, Trig, Vec2};
use proptest::prelude::*;

fn input<'a>(
    arm: &TwoLinkArm,
    state: ArmState,
    t: f64,
    proximity: &'a Proximity,
) -> ControlInput<'a> {
    let trig = Trig::new(state.q);
    ControlInput {
        t,
        state,
        goal: Vec2::zeros(),
        trig,
        segments: arm.link_segments_at(&trig),
        proximity,
    }
}

fn sensed(arm: &TwoLinkArm, q: Vec2, obstacles: &[Obstacle], t: f64) -> Proximity {
    sense(
        &arm.link_segments(q),
        arm.radius(),
        obstacles,
        t,
        f64::INFINITY,
    )
}

fn arm() -> TwoLinkArm {
    TwoLinkArm::paper()
        .with_torque_limits([150.0, 40.0])
        .unwrap()
}

/// Nearest feasible point of a fine grid over the box (the brute-force reference).
fn brute_force(rows: &[HalfPlane], tau0: [f64; 2], lo: [f64; 2], hi: [f64; 2]) -> Option<f64> {
    let n = 600;
    let mut best: Option<f64> = None;
    for i in 0..=n {
        for j in 0..=n {
            let x = [
                lo[0] + (hi[0] - lo[0]) * i as f64 / n as f64,
                lo[1] + (hi[1] - lo[1]) * j as f64 / n as f64,
            ];
            if rows.iter().all(|r| r.a[0] * x[0] + r.a[1] * x[1] >= r.c) {
                let d = ((x[0] - tau0[0]).powi(2) + (x[1] - tau0[1]).powi(2)).sqrt();
                best = Some(best.map_or(d, |b: f64| b.min(d)));
            }
        }
    }
    best
}

/// A feasible point of [`brute_force`]'s grid among the 4 x 4 around `x`, if any.
fn feasible_grid_point_near(
    rows: &[HalfPlane],
    x: [f64; 2],
    lo: [f64; 2],
    hi: [f64; 2],
) -> Option<[f64; 2]> {
    let n = 600;
    let cell = |k: usize| (hi[k] - lo[k]) / n as f64;
    let base = |k: usize| ((x[k] - lo[k]) / cell(k)).floor() as i64;
    let mut out = None;
    for di in -1..=2 {
        for dj in -1..=2 {
            let (i, j) = (base(0) + di, base(1) + dj);
            if !(0..=n as i64).contains(&i) || !(0..=n as i64).contains(&j) {
                continue;
            }
            let q = [lo[0] + cell(0) * i as f64, lo[1] + cell(1) * j as f64];
            if rows.iter().all(|r| r.a[0] * q[0] + r.a[1] * q[1] >= r.c) {
                out = Some(q);
            }
        }
    }
    out
}

fn row() -> impl Strategy<Value = HalfPlane> {
    (-1.0..1.0f64, -1.0..1.0f64, -30.0..30.0f64)
        .prop_map(|(a0, a1, c)| HalfPlane { a: [a0, a1], c })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn projection_is_the_nearest_feasible_torque_and_reports_infeasibility(
        rows in prop::collection::vec(row(), 0..=3),
        t0 in -60.0..60.0f64, t1 in -60.0..60.0f64,
    ) {
        let (lo, hi) = ([-50.0, -20.0], [50.0, 20.0]);
        let p = project(&rows, [t0, t1], lo, hi);
        let grid = brute_force(&rows, [t0, t1], lo, hi);
        // Grid spacing 1/6 x 1/15 N m: a feasible region thinner than that may be missed,
        // so the grid bounds the projection from below only through a feasible grid point
        // next to it.
        if p.feasible {
            for r in &rows {
                let v = r.a[0] * p.tau[0] + r.a[1] * p.tau[1];
                prop_assert!(v >= r.c - 1e-9 * (1.0 + r.c.abs()), "row {:?} violated: {}", r, v);
            }
            for i in 0..2 {
                prop_assert!(p.tau[i] >= lo[i] - 1e-9 && p.tau[i] <= hi[i] + 1e-9);
            }
            let d = ((p.tau[0] - t0).powi(2) + (p.tau[1] - t1).powi(2)).sqrt();
            if let Some(g) = grid {
                prop_assert!(d <= g + 1e-9, "projection {} farther than a grid point {}", d, g);
                if let Some(q) = feasible_grid_point_near(&rows, p.tau, lo, hi) {
                    // g <= |q - tau0| <= d + |q - tau|.
                    let near = ((q[0] - p.tau[0]).powi(2) + (q[1] - p.tau[1]).powi(2)).sqrt();
                    prop_assert!(d >= g - near - 1e-9, "projection {} much nearer than the grid {}", d, g);
                }
            }
        } else {
            prop_assert!(grid.is_none(), "reported infeasible, but the grid found {:?}", grid);
            for i in 0..2 {
                prop_assert!(p.tau[i] >= lo[i] - 1e-9 && p.tau[i] <= hi[i] + 1e-9);
            }
        }
    }

    #[test]
    fn filter_constraint_holds_whenever_it_is_feasible(
        q1 in -3.0..3.0f64, q2 in -2.4..2.4f64,
        v1 in -2.0..2.0f64, v2 in -3.0..3.0f64,
        ox in -1.8..1.8f64, oy in -1.8..1.8f64, r in 0.05..0.3f64,
        tau0 in -200.0..200.0f64, tau1 in -60.0..60.0f64,
    ) {
        let arm = arm();
        let obstacles = [Obstacle::disk(Point::new(ox, oy), r).unwrap()];
        let state = ArmState::new(Vec2::new(q1, q2), Vec2::new(v1, v2));
        let prox = sensed(&arm, state.q, &obstacles, 0.0);
        let filter = SafetyFilter::new(arm, SafetyConfig::default(), Some([-2.6, 2.6])).unwrap();
        let inp = input(&arm, state, 0.0, &prox);
        let (rows, n, _) = filter.barriers(&mut SafetyState::default(), &inp, &obstacles, f64::INFINITY);
        let (tau, report) = filter.filter(&mut SafetyState::default(), &inp, &obstacles, f64::INFINITY, Vec2::new(tau0, tau1));
        prop_assert!(tau.x.abs() <= 150.0 + 1e-9 && tau.y.abs() <= 40.0 + 1e-9);
        if !report.infeasible {
            for r in &rows[..n] {
                let v = r.a[0] * tau.x + r.a[1] * tau.y;
                prop_assert!(v >= r.c - 1e-9 * (1.0 + r.c.abs()), "row {:?}: {} < {}", r, v, r.c);
            }
        }
        let saturated = arm.saturate(Vec2::new(tau0, tau1));
        let nominal_ok = rows[..n].iter().all(|r| r.a[0] * saturated.x + r.a[1] * saturated.y >= r.c);
        if nominal_ok {
            prop_assert!(!report.active);
            prop_assert_eq!(tau, saturated);
        }
    }
}

/// `h(q)`: the signed clearance of the link nearest the disk, minus the margin.
fn barrier(arm: &TwoLinkArm, q: Vec2, obstacles: &[Obstacle], link: usize, margin: f64) -> f64 {
    sensed(arm, q, obstacles, 0.0).links[link]
        .unwrap()
        .separation
        .signed_distance()
        - margin
}

#[test]
fn barrier_rows_match_finite_differences_of_the_clearance() {
    // At rest (qdot = 0) the row's h'' = -g . qddot is exact; its h' = -g . qdot (obstacle
    // at rest, first tick) is exact for any qdot. Both against central differences of the
    // sensed clearance along q(s) = q + qdot s + qddot s^2 / 2.
    let arm = arm();
    let cfg = SafetyConfig::default();
    let filter = SafetyFilter::new(arm, cfg, None).unwrap(); // no joint row
    let cases = [
        (Vec2::new(0.4, 0.6), Point::new(1.2, -0.4), 0.15),
        (Vec2::new(-0.8, -0.9), Point::new(-1.1, -0.2), 0.1),
        (Vec2::new(1.5, 1.0), Point::new(0.9, -0.2), 0.2),
        (Vec2::new(0.1, 0.3), Point::new(0.35, -0.6), 0.12),
    ];
    for (q, centre, r) in cases {
        let obstacles = [Obstacle::disk(centre, r).unwrap()];
        let prox = sensed(&arm, q, &obstacles, 0.0);
        for link in 0..2 {
            if prox.links[link].is_none() {
                continue;
            }
            // The row of this link: rows are sorted by h, one per link for one disk.
            let only = prox;
            let row_of = |rows: &[HalfPlane], n: usize| -> HalfPlane {
                let other = 1 - link;
                let h_other = prox.links[other].map(|l| l.separation.signed_distance());
                let h_this = prox.links[link].unwrap().separation.signed_distance();
                // Two rows (one per link) ordered by h; pick this link's position.
                if n >= 2 && h_other.is_some_and(|ho| ho < h_this) {
                    rows[1]
                } else {
                    rows[0]
                }
            };
            let tau = Vec2::new(7.0, -3.0);
            let at_rest = ArmState::at_rest(q);
            let (rows, n, _) = filter.barriers(
                &mut SafetyState::default(),
                &input(&arm, at_rest, 0.0, &only),
                &obstacles,
                f64::INFINITY,
            );
            assert!(n >= 1);
            let row = row_of(&rows, n);
            let qddot = arm.forward_dynamics(q, Vec2::zeros(), tau);
            let hs = |s: f64| {
                barrier(
                    &arm,
                    q + qddot * (0.5 * s * s),
                    &obstacles,
                    link,
                    cfg.margin(),
                )
            };
            let e = 1e-4;
            let h2_fd = (hs(e) - 2.0 * hs(0.0) + hs(-e)) / (e * e);
            // a . tau - c = h'' + k1 h' + k0 h at rest (h' = 0).
            let h = hs(0.0);
            let h2_row = row.a[0] * tau.x + row.a[1] * tau.y - row.c - cfg.k0() * h;
            assert!(
                (h2_row - h2_fd).abs() <= 1e-4 * (1.0 + h2_fd.abs()),
                "q {q:?} link {link}: h'' row {h2_row} vs finite differences {h2_fd}"
            );
            // h' = -g . qdot: the row's c holds -k1 h'; compare through two velocities.
            let qdot = Vec2::new(0.3, -0.7);
            let moving = ArmState::new(q, qdot);
            let (rows_v, n_v, _) = filter.barriers(
                &mut SafetyState::default(),
                &input(&arm, moving, 0.0, &only),
                &obstacles,
                f64::INFINITY,
            );
            let row_v = row_of(&rows_v, n_v);
            let h1_fd = (barrier(&arm, q + qdot * e, &obstacles, link, cfg.margin())
                - barrier(&arm, q - qdot * e, &obstacles, link, cfg.margin()))
                / (2.0 * e);
            // a = -M^-1 g, so g = -M a: the row's gradient of h.
            let g = -(arm.mass_matrix(q) * Vec2::new(row_v.a[0], row_v.a[1]));
            let h1_row = -g.dot(&qdot);
            assert!(
                (h1_row - h1_fd).abs() <= 1e-6 * (1.0 + h1_fd.abs()),
                "q {q:?} link {link}: h' row {h1_row} vs finite differences {h1_fd}"
            );
        }
    }
}

#[test]
fn filter_keeps_a_fast_approaching_disk_from_touching_a_held_arm() {
    // The arm holds its pose with a stiff PD; a disk comes at link 2 at 0.4 m/s. Without the
    // filter it hits; with it the arm gives way and the barrier h >= 0 is kept.
    use arm_dyn::geometry::motion::Motion;
    let arm = arm();
    let q_hold = Vec2::new(0.3, 0.4);
    let tip = arm.link_segments(q_hold)[1].1;
    let disk = Obstacle::disk(Point::new(tip.x + 0.9, tip.y - 0.1), 0.12)
        .unwrap()
        .with_motion(Motion::constant_velocity(Vec2::new(-0.4, 0.0)).unwrap())
        .unwrap();
    let obstacles = [disk];
    let filter = SafetyFilter::new(arm, SafetyConfig::default(), Some([-2.6, 2.6])).unwrap();
    let run = |filtered: bool| {
        let mut state = ArmState::at_rest(q_hold);
        let mut memory = SafetyState::default();
        let mut min_clearance = f64::INFINITY;
        for k in 0..4000 {
            let t = k as f64 * 1e-3;
            let prox = sensed(&arm, state.q, &obstacles, t);
            let nominal = arm.gravity(state.q) + (q_hold - state.q) * 200.0 - state.qdot * 30.0;
            let tau = if filtered {
                filter
                    .filter(
                        &mut memory,
                        &input(&arm, state, t, &prox),
                        &obstacles,
                        f64::INFINITY,
                        nominal,
                    )
                    .0
            } else {
                arm.saturate(nominal)
            };
            state = arm.step(&arm_dyn::integrate::rk4::Rk4, &state, tau, 1e-3);
            let c = sensed(&arm, state.q, &obstacles, t + 1e-3)
                .links
                .iter()
                .flatten()
                .map(|l| l.separation.signed_distance())
                .fold(f64::INFINITY, f64::min);
            min_clearance = min_clearance.min(c);
        }
        min_clearance
    };
    assert!(run(false) < 0.0, "the scene must hit an unfiltered arm");
    let with = run(true);
    assert!(
        with > 0.0,
        "filtered arm touched the disk: min clearance {with}"
    );
}

/// The nearest feasible candidate over every active set of size <= 2 (no pruning): each
/// line's projection and each pair's intersection, the lines being the rows and the box
/// sides. The reference for the solver's pruned search.
fn exhaustive(rows: &[HalfPlane], tau0: [f64; 2], lo: [f64; 2], hi: [f64; 2]) -> Option<[f64; 2]> {
    let mut lines: Vec<HalfPlane> = rows.to_vec();
    for i in 0..2 {
        let mut e = [0.0; 2];
        e[i] = 1.0;
        lines.push(HalfPlane { a: e, c: lo[i] });
        e[i] = -1.0;
        lines.push(HalfPlane { a: e, c: -hi[i] });
    }
    let ok = |x: [f64; 2]| {
        lines
            .iter()
            .all(|h| h.a[0] * x[0] + h.a[1] * x[1] >= h.c - 1e-9 * (1.0 + h.c.abs()))
    };
    let mut cands = vec![tau0];
    for (i, p) in lines.iter().enumerate() {
        let nn = p.a[0] * p.a[0] + p.a[1] * p.a[1];
        let s = (p.c - (p.a[0] * tau0[0] + p.a[1] * tau0[1])) / nn;
        cands.push([tau0[0] + s * p.a[0], tau0[1] + s * p.a[1]]);
        for q in &lines[i + 1..] {
            let det = p.a[0] * q.a[1] - p.a[1] * q.a[0];
            if det.abs() > 1e-9 {
                cands.push([
                    (p.c * q.a[1] - q.c * p.a[1]) / det,
                    (p.a[0] * q.c - q.a[0] * p.c) / det,
                ]);
            }
        }
    }
    cands.into_iter().filter(|&x| ok(x)).min_by(|x, y| {
        let d = |z: &[f64; 2]| (z[0] - tau0[0]).powi(2) + (z[1] - tau0[1]).powi(2);
        d(x).total_cmp(&d(y))
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// The solver only starts candidates from lines violated at the nominal torque and stops
    /// at the first feasible single projection; the optimum must be the one of the search
    /// over every active set of size <= 2, with up to the most barrier rows a tick has.
    #[test]
    fn pruned_projection_is_the_optimum_of_the_search_over_every_active_set(
        rows in prop::collection::vec(row(), 0..=arm_dyn::control::safety::MAX_BARRIERS),
        t0 in -60.0..60.0f64, t1 in -60.0..60.0f64,
    ) {
        let (lo, hi) = ([-50.0, -20.0], [50.0, 20.0]);
        let p = project(&rows, [t0, t1], lo, hi);
        match exhaustive(&rows, [t0, t1], lo, hi) {
            Some(x) => {
                prop_assert!(p.feasible, "the search over every active set found {:?}", x);
                let d = ((p.tau[0] - x[0]).powi(2) + (p.tau[1] - x[1]).powi(2)).sqrt();
                prop_assert!(d <= 1e-6 * (1.0 + x[0].abs() + x[1].abs()), "{:?} vs {:?}", p.tau, x);
            }
            None => prop_assert!(!p.feasible, "reported feasible at {:?}", p.tau),
        }
    }
}

/// The smallest barrier value of the second of two ticks 1 ms apart (the first gives the
/// sensed velocity), the arm held at rest at `q`, with `sweep_time`.
fn second_tick_barrier(
    obstacles: &[Obstacle],
    q: Vec2,
    sweep_time: Option<f64>,
) -> (f64, Vec<HalfPlane>) {
    let arm = arm();
    let config = SafetyConfig {
        sweep_time,
        ..SafetyConfig::default()
    };
    let filter = SafetyFilter::new(arm, config, Some([-2.6, 2.6])).unwrap();
    let mut memory = SafetyState::default();
    let state = ArmState::at_rest(q);
    let mut out = (f64::NAN, Vec::new());
    for t in [0.0, 1e-3] {
        let prox = sensed(&arm, q, obstacles, t);
        let (rows, n, h) = filter.barriers(
            &mut memory,
            &input(&arm, state, t, &prox),
            obstacles,
            f64::INFINITY,
        );
        out = (h, rows[..n].to_vec());
    }
    out
}

#[test]
fn swept_barrier_answers_a_mover_heading_for_the_link_by_its_path_and_leaves_the_rest_alone() {
    use arm_dyn::geometry::motion::Motion;
    let q = Vec2::new(0.3, 0.4);
    let tip = arm().link_segments(q)[1].1;
    let at = Point::new(tip.x + 0.9, tip.y);
    let disk = |v: f64| {
        let d = Obstacle::disk(at, 0.12).unwrap();
        if v == 0.0 {
            d
        } else {
            d.with_motion(Motion::constant_velocity(Vec2::new(v, 0.0)).unwrap())
                .unwrap()
        }
    };
    // Heading for the tip at 0.4 m/s: with T_s = 1 s the barrier is the clearance to where
    // the disk will be within 1 s, about 0.4 m nearer than where it is.
    let (plain, _) = second_tick_barrier(&[disk(-0.4)], q, None);
    let (swept, _) = second_tick_barrier(&[disk(-0.4)], q, Some(1.0));
    assert!(
        (plain - swept - 0.4).abs() < 0.01,
        "plain {plain}, swept {swept}: the swept barrier must be 0.4 m smaller"
    );
    // Receding, or at rest: the swept region starts where the disk is, nothing changes.
    for v in [0.4, 0.0] {
        let (p, rows_p) = second_tick_barrier(&[disk(v)], q, None);
        let (s, rows_s) = second_tick_barrier(&[disk(v)], q, Some(1.0));
        assert_eq!(p, s, "v = {v}");
        assert_eq!(rows_p, rows_s, "v = {v}: the rows must be the same");
    }
}
