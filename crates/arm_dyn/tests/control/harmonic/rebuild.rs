//! Rebuilding the harmonic field among moving obstacles (`HarmonicController::rebuilt_at`)
//! reuses the static obstacles' clearance grid and the solved panel system: the law
//! guarded here is that the rebuilt field is bit-identical to a field built from scratch
//! (`HarmonicField::from_clearance` over `arm_clearance`) at every replanning time.

use arm_dyn::control::harmonic::cspace::arm_clearance;
use arm_dyn::control::harmonic::{HarmonicController, HarmonicField, HarmonicParams};
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::scenario::paper::PaperCase;
use arm_dyn::{Point, Vec2};

use crate::common::{paper_obstacles, PAPER_GOAL};

fn same_bits(a: &HarmonicField, b: &HarmonicField, what: &str) {
    let (pa, pb) = (a.source_panels(), b.source_panels());
    assert_eq!(pa.len(), pb.len(), "{what}: panel count");
    for (k, (x, y)) in pa.iter().zip(pb).enumerate() {
        let bits = |p: &arm_dyn::control::harmonic::panels::SourcePanel| {
            [p.a.x, p.a.y, p.b.x, p.b.y, p.density].map(f64::to_bits)
        };
        assert_eq!(bits(x), bits(y), "{what}: panel {k}");
    }
    assert_eq!(a.report().solve, b.report().solve, "{what}: solve report");
    for q in [
        Vec2::new(0.4, 0.9),
        Vec2::new(-2.0, 1.5),
        Vec2::new(1.2, -0.7),
    ] {
        let (ja, ga) = a.potential_gradient(q);
        let (jb, gb) = b.potential_gradient(q);
        assert_eq!(
            [ja, ga.x, ga.y].map(f64::to_bits),
            [jb, gb.x, gb.y].map(f64::to_bits),
            "{what}: field at {q:?}"
        );
    }
}

fn check_chain(obstacles: &[Obstacle], times: impl Iterator<Item = f64>, label: &str) {
    let arm = TwoLinkArm::paper();
    let params = HarmonicParams::default();
    let mut ctrl =
        HarmonicController::with_obstacles_at(arm, obstacles, 0.0, PAPER_GOAL, params).unwrap();
    let mut rebuilt = 0;
    for t in times {
        let scratch = HarmonicField::from_clearance(PAPER_GOAL, &params, |q| {
            arm_clearance(&arm, obstacles, t, q)
        });
        match (ctrl.rebuilt_at(obstacles, t), scratch) {
            (Ok(next), Ok(field)) => {
                same_bits(next.field(), &field, &format!("{label} t = {t}"));
                ctrl = next;
                rebuilt += 1;
            }
            (Err(a), Err(b)) => assert_eq!(a, b, "{label} t = {t}: the same error"),
            (a, b) => panic!(
                "{label} t = {t}: rebuild {:?} vs scratch {:?}",
                a.err(),
                b.err()
            ),
        }
    }
    assert!(rebuilt > 3, "{label}: only {rebuilt} rebuilds succeeded");
}

#[test]
fn rebuilt_fields_among_movers_are_bit_identical_to_fields_built_from_scratch() {
    // Case 2: the disk rises through the workspace at 0.3 m/s; rebuilds every 0.5 s.
    let case2 = paper_obstacles(PaperCase::Case2);
    check_chain(&case2, (1..=24).map(|k| 0.5 * k as f64), "case 2");

    // Two movers (a crossing box and a rising disk) and a static disk; a chain that
    // jumps back in time too (the cache holds no assumption about the order of calls).
    let movers = vec![
        Obstacle::disk(Point::new(-1.3, 0.25), 0.15).unwrap(),
        Obstacle::boxed(Point::new(2.4, -1.0), Vec2::new(0.1, 0.06), 0.3)
            .unwrap()
            .with_motion(Motion::constant_velocity(Vec2::new(-0.5, 0.0)).unwrap())
            .unwrap(),
        Obstacle::disk(Point::new(0.9, -2.6), 0.12)
            .unwrap()
            .with_motion(Motion::constant_velocity(Vec2::new(0.0, 0.4)).unwrap())
            .unwrap(),
    ];
    let times = [1.0, 2.5, 3.0, 3.25, 6.0, 4.0, 8.0, 9.5];
    check_chain(&movers, times.into_iter(), "two movers");
}

#[test]
fn a_rebuild_for_other_obstacles_is_a_plain_construction() {
    // The cache belongs to the obstacles it was built for: other obstacles get their own field.
    let arm = TwoLinkArm::paper();
    let params = HarmonicParams::default();
    let case2 = paper_obstacles(PaperCase::Case2);
    let ctrl = HarmonicController::with_obstacles_at(arm, &case2, 0.0, PAPER_GOAL, params).unwrap();
    let other = paper_obstacles(PaperCase::Case1b);
    let next = ctrl.rebuilt_at(&other, 5.0).unwrap();
    let scratch =
        HarmonicField::from_clearance(PAPER_GOAL, &params, |q| arm_clearance(&arm, &other, 5.0, q))
            .unwrap();
    same_bits(next.field(), &scratch, "case 1b after case 2");
}
