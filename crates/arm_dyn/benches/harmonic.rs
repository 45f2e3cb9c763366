//! Criterion benches of the harmonic-potential controller (eq. 16): one `torque` call
//! (a sweep over the panels: one `ln` per vertex and one `atan2` per panel, plus G(q)),
//! and the construction of the field (grid sampling, contours, dense solve).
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
            |b| b.iter(|| black_box(&ctrl).torque(black_box(&input))),
        );
        c.bench_function(&format!("harmonic_build_case_{name}"), |b| {
            b.iter(|| {
                HarmonicController::new(arm, black_box(&obstacles), goal, HarmonicParams::default())
                    .unwrap()
            })
        });
    }
}

criterion_group!(benches, bench_harmonic);
criterion_main!(benches);
