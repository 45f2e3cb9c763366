//! Criterion benches of the geometry a controller tick needs (obstacles, link capsules,
//! proximity).
//!
//! Run: `cargo bench -p arm_dyn --bench geometry -- --warm-up-time 1 --measurement-time 3`.
//! Goal: `sense` + `joint_distances` + both signed clipped distances, both links vs the
//! 4 obstacles below (8 pairs), <= 150 ns median.

use std::hint::black_box;

use arm_dyn::geometry::capsule::LinkCapsule;
use arm_dyn::geometry::distance::{capsule_obstacle, capsule_obstacle_parry};
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::geometry::proximity::{joint_distances, sense, signed_clipped_distance};
use arm_dyn::{Point, Vec2};
use criterion::{criterion_group, criterion_main, Criterion};

mod common;

const L1: f64 = 0.8938;
const L2: f64 = 0.9;
const RADIUS: f64 = 0.05;
const D_A: f64 = 0.15;

/// docs/design.md section 5, Case 2 (box, disk, the moving disk) plus a rotated box.
fn scene() -> Vec<Obstacle> {
    let mut obstacles = common::case2_obstacles();
    obstacles.push(Obstacle::boxed(Point::new(0.739, -1.531), Vec2::new(0.25, 0.08), 0.5).unwrap());
    obstacles
}

/// Link segments for a few configurations along the Case 2 path and some folded ones:
/// elbow = l1 (sin q1, -cos q1), tip = elbow + l2 (sin(q1+q2), -cos(q1+q2)).
fn configurations() -> Vec<[(Point, Point); 2]> {
    (0..16)
        .map(|k| {
            let k = f64::from(k);
            let (q1, q2) = (1.0 - 2.0 * k / 15.0, 0.3 + 0.8 * k.sin());
            let base = Point::new(0.0, 0.0);
            let elbow = Point::new(L1 * q1.sin(), -L1 * q1.cos());
            let tip = elbow + Vec2::new(L2 * (q1 + q2).sin(), -L2 * (q1 + q2).cos());
            [(base, elbow), (elbow, tip)]
        })
        .collect()
}

fn bench_tick(c: &mut Criterion) {
    let obstacles = scene();
    let configs = configurations();
    let mut i = 0usize;
    c.bench_function("sense_joint_distances_2links_4obstacles", |b| {
        b.iter(|| {
            i = common::next(i, configs.len());
            let segs = black_box(&configs[i]);
            let t = black_box(i as f64 * 0.5);
            let p = sense(segs, RADIUS, black_box(&obstacles), t, f64::INFINITY);
            let jd = joint_distances(segs, &p);
            jd.map(|j| j.map(|j| signed_clipped_distance(&j, D_A)))
        })
    });
    let mut i = 0usize;
    c.bench_function("sense_only_2links_4obstacles", |b| {
        b.iter(|| {
            i = common::next(i, configs.len());
            sense(
                black_box(&configs[i]),
                RADIUS,
                black_box(&obstacles),
                black_box(i as f64 * 0.5),
                f64::INFINITY,
            )
        })
    });
}

fn bench_pairs(c: &mut Criterion) {
    let cap = LinkCapsule::new(Point::new(0.0, 0.0), Point::new(0.77, -0.45), RADIUS);
    let disk = Obstacle::disk(Point::new(-1.3, 0.25), 0.15).unwrap();
    let boxed = Obstacle::boxed(Point::new(0.739, -1.531), Vec2::new(0.25, 0.08), 0.5).unwrap();
    let (s, co) = 0.5f64.sin_cos();
    let corner = |x: f64, y: f64| Point::new(co * x - s * y, s * x + co * y);
    let polygon = Obstacle::polygon(
        Point::new(0.739, -1.531),
        vec![
            corner(-0.25, -0.08),
            corner(0.25, -0.08),
            corner(0.25, 0.08),
            corner(-0.25, 0.08),
        ],
    )
    .unwrap();
    // A capsule crossing the box: the penetration branch.
    let through = LinkCapsule::new(Point::new(0.5, -1.2), Point::new(0.9, -1.8), RADIUS);

    c.bench_function("pair_capsule_disk", |b| {
        b.iter(|| capsule_obstacle(black_box(&cap), black_box(&disk), 0.0))
    });
    c.bench_function("pair_capsule_box", |b| {
        b.iter(|| capsule_obstacle(black_box(&cap), black_box(&boxed), 0.0))
    });
    c.bench_function("pair_capsule_box_overlapping", |b| {
        b.iter(|| capsule_obstacle(black_box(&through), black_box(&boxed), 0.0))
    });
    c.bench_function("pair_capsule_polygon_parry", |b| {
        b.iter(|| capsule_obstacle(black_box(&cap), black_box(&polygon), 0.0))
    });
    c.bench_function("pair_capsule_polygon_parry_overlapping", |b| {
        b.iter(|| capsule_obstacle(black_box(&through), black_box(&polygon), 0.0))
    });
    c.bench_function("pair_capsule_box_parry_reference", |b| {
        b.iter(|| capsule_obstacle_parry(black_box(&cap), black_box(&boxed), 0.0))
    });
}

criterion_group!(benches, bench_tick, bench_pairs);
criterion_main!(benches);
