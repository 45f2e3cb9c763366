//! Criterion benches of the harmonic-potential controller (eq. 16): one `torque` call
//! (a sweep over the panels: one `ln` per vertex and one `atan2` per panel, plus G(q)),
//! the construction of the field (grid sampling, contours, dense solve), and a chain of rebuilds among moving obstacles (replanning).
//!
//! Run: `cargo bench -p arm_dyn --bench harmonic -- --warm-up-time 1 --measurement-time 3`.

use std::hint::black_box;

use arm_dyn::control::harmonic::{HarmonicController, HarmonicParams};
use arm_dyn::control::{ControlInput, Controller};
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::geometry::proximity::sense;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::Trig;
use arm_dyn::{ArmState, Point, Vec2};
use criterion::{criterion_group, criterion_main, Criterion};

fn scene(box_centre: (f64, f64)) -> Vec<Obstacle> {
    vec![
        Obstacle::boxed(
            Point::new(box_centre.0, box_centre.1),
            Vec2::new(0.25, 0.08),
            0.0,
        )
        .unwrap(),
        Obstacle::disk(Point::new(-1.3, 0.25), 0.15).unwrap(),
    ]
}

fn bench_harmonic(c: &mut Criterion) {
    let arm = TwoLinkArm::paper();
    let goal = Vec2::new(-1.0, 0.3);
    for (name, bc) in [("1a", (0.739, -1.531)), ("1b", (1.3, 0.5))] {
        let obstacles = scene(bc);
        let ctrl =
            HarmonicController::new(arm, &obstacles, goal, HarmonicParams::default()).unwrap();
        let state = ArmState::new(Vec2::new(0.4, 0.9), Vec2::new(-0.3, 0.2));
        let trig = Trig::new(state.q);
        let segments = arm.link_segments_at(&trig);
        let proximity = sense(&segments, arm.radius(), &obstacles, 0.0, f64::INFINITY);
        let input = ControlInput {
            t: 0.0,
            state,
            goal,
            trig,
            segments,
            proximity: &proximity,
        };
        let panels = ctrl.source_panels().len();
        c.bench_function(
            &format!("harmonic_torque_case_{name}_{panels}_panels"),
            |b| b.iter(|| black_box(&ctrl).torque(&mut (), black_box(&input))),
        );
        c.bench_function(&format!("harmonic_build_case_{name}"), |b| {
            b.iter(|| {
                HarmonicController::new(arm, black_box(&obstacles), goal, HarmonicParams::default())
                    .unwrap()
            })
        });
    }
}

/// Replanning among movers as `Scenario::run` does it with `sim.replan_period = 0.25`:
/// Case 2's scene (the disk rising at 0.3 m/s), the field built at t = 4 s, then a chain
/// of 8 rebuilds at 4.25, 4.5, ..., 6 s (the disk inside the workspace), each from the
/// previous controller. Only public API that predates the rebuild cache, so the same
/// file benches the old and the new code.
fn bench_replan(c: &mut Criterion) {
    let arm = TwoLinkArm::paper();
    let goal = Vec2::new(-1.0, 0.3);
    let mut obstacles = scene((1.3, 0.5));
    obstacles.push(
        Obstacle::disk(Point::new(-0.5, -2.6), 0.12)
            .unwrap()
            .with_motion(
                arm_dyn::geometry::motion::Motion::constant_velocity(Vec2::new(0.0, 0.3)).unwrap(),
            )
            .unwrap(),
    );
    let first = HarmonicController::with_obstacles_at(
        arm,
        &obstacles,
        4.0,
        goal,
        HarmonicParams::default(),
    )
    .unwrap();
    c.bench_function("harmonic_replan_case_2_chain_of_8", |b| {
        b.iter(|| {
            let mut ctrl = first.rebuilt_at(black_box(&obstacles), 4.25).unwrap();
            for k in 2..=8 {
                ctrl = ctrl.rebuilt_at(&obstacles, 4.0 + 0.25 * k as f64).unwrap();
            }
            ctrl
        })
    });
}

criterion_group!(benches, bench_harmonic, bench_replan);
criterion_main!(benches);
