//! A collision is always detected: obstacles (disks and rotated boxes) are thrown at a
//! random point of the arm at random speeds, from slow to far beyond what any controller
//! can dodge (0.1 to 60 m/s), and the simulator's contact report is compared with an
//! independent check: the recorded trajectory is sampled at 16 sub-instants per control
//! tick (joint angles interpolated linearly between the recorded rows, the obstacle posed
//! from its own motion at each instant) and each link capsule's signed distance computed
//! with `distance::capsule_obstacle`.
//!
//! What must hold (runs with `stop_on_collision = false`, so every episode is logged):
//! * every sampled instant where a capsule penetrates the obstacle deeper than the
//!   detection tolerance lies inside a logged contact episode of that link (widened by
//!   one tick); the tolerance is half the distance a point of the arm or the obstacle can
//!   travel between two of the simulator's checks (`min(travel per substep, radius) / 2`:
//!   a shallower overlap can begin and end between two checks), plus 1e-9 m;
//! * conversely every logged episode starts where the sampled distance is (nearly)
//!   non-positive, so no contact is invented.
//!
//! Case count: `PROPTEST_CASES` (default modest, for CI).

use arm_dyn::control::any_controller::AnyController;
use arm_dyn::control::fuzzy_reactive::FuzzyReactive;
use arm_dyn::control::pd_gravity::PdGravity;
use arm_dyn::geometry::capsule::LinkCapsule;
use arm_dyn::geometry::distance::capsule_obstacle;
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::model::kinematics::Link;
use arm_dyn::sim::config::SimConfig;
use arm_dyn::sim::outcome::Contact;
use arm_dyn::sim::simulator::{SimResult, Simulator};
use arm_dyn::{ArmState, Point, Vec2};
use proptest::prelude::*;

use crate::common::proptest_config;

const SUBSAMPLES: usize = 16;

#[derive(Clone, Debug)]
struct Throw {
    q0: [f64; 2],
    goal: [f64; 2],
    /// Which link is aimed at, and where along it (0..1).
    link: usize,
    s: f64,
    /// Direction the obstacle comes from (rad), its distance from the aim point at t = 0.
    heading: f64,
    distance: f64,
    speed: f64,
    /// Disk radius, or box half extents and angle.
    disk: bool,
    size: [f64; 3],
    fuzzy: bool,
    substeps: u32,
}

fn throw() -> impl Strategy<Value = Throw> {
    (
        (
            proptest::array::uniform2(-2.0..2.0f64),
            proptest::array::uniform2(-2.0..2.0f64),
            0usize..2,
            0.0..1.0f64,
        ),
        (
            -std::f64::consts::PI..std::f64::consts::PI,
            0.3..2.0f64,
            prop_oneof![3 => 0.1..2.0f64, 3 => 2.0..8.0f64, 1 => 8.0..60.0f64],
        ),
        (
            any::<bool>(),
            (0.02..0.25f64, 0.01..0.2f64, 0.0..3.2f64),
            any::<bool>(),
            prop_oneof![3 => Just(1u32), 1 => 2u32..5],
        ),
    )
        .prop_map(
            |((q0, goal, link, s), (heading, distance, speed), (disk, size, fuzzy, substeps))| {
                Throw {
                    q0,
                    goal,
                    link,
                    s,
                    heading,
                    distance,
                    speed,
                    disk,
                    size: [size.0, size.1, size.2],
                    fuzzy,
                    substeps,
                }
            },
        )
}

fn build(th: &Throw) -> Option<(Simulator<AnyController>, Obstacle)> {
    let arm = TwoLinkArm::paper();
    let q0 = Vec2::from(th.q0);
    let segs = arm.link_segments(q0);
    let (a, b) = segs[th.link];
    let aim = a + (b - a) * th.s;
    let dir = Vec2::new(th.heading.cos(), th.heading.sin());
    let center: Point = aim + dir * th.distance;
    let velocity = -dir * th.speed;
    let shape = if th.disk {
        Obstacle::disk(center, th.size[0])
    } else {
        Obstacle::boxed(center, Vec2::new(th.size[0], th.size[1]), th.size[2])
    }
    .ok()?;
    let obstacle = shape
        .with_motion(Motion::constant_velocity(velocity).ok()?)
        .ok()?;
    // Not overlapping at the start (that case is its own test in simulator_behaviour).
    for seg in &segs {
        let sep = capsule_obstacle(
            &LinkCapsule::from_segment(seg, arm.radius()),
            &obstacle,
            0.0,
        );
        if sep.signed_distance() <= 0.0 {
            return None;
        }
    }
    let controller = if th.fuzzy {
        AnyController::Fuzzy(FuzzyReactive::paper())
    } else {
        AnyController::PdGravity(PdGravity::paper())
    };
    let cfg = SimConfig {
        duration: 1.5,
        substeps: th.substeps,
        stop_on_collision: false,
        stop_on_settle: false,
        stop_on_stall: false,
        detect_self_collision: false,
        ..SimConfig::default()
    };
    let sim = Simulator::new(
        arm,
        controller,
        vec![obstacle.clone()],
        ArmState::at_rest(q0),
        Vec2::from(th.goal),
    )
    .ok()?
    .with_config(cfg)
    .ok()?;
    Some((sim, obstacle))
}

/// Signed distances of both capsules to the obstacle at `q`, `t`.
fn gaps(arm: &TwoLinkArm, obstacle: &Obstacle, q: Vec2, t: f64) -> [f64; 2] {
    arm.link_segments(q).map(|seg| {
        capsule_obstacle(&LinkCapsule::from_segment(&seg, arm.radius()), obstacle, t)
            .signed_distance()
    })
}

/// Logged episodes of link `i`: (start, end) times.
fn episodes(r: &SimResult, link: Link) -> Vec<(f64, f64)> {
    r.metrics
        .collisions
        .iter()
        .filter(|e| matches!(e.contact, Contact::Obstacle { link: l, .. } if l == link))
        .map(|e| (e.time, e.end_time.unwrap_or(f64::INFINITY)))
        .collect()
}

fn check(th: &Throw) -> Result<bool, TestCaseError> {
    let Some((sim, obstacle)) = build(th) else {
        return Ok(false);
    };
    let arm = *sim.arm();
    let r = sim.run();
    let traj = &r.trajectory;
    prop_assert!(traj.len() >= 2);
    let dt = sim.config().dt();
    let h = dt / f64::from(th.substeps);
    let [l1, l2] = arm.lengths();
    let eps = arm.radius();
    let logged = [episodes(&r, Link::First), episodes(&r, Link::Second)];
    let mut overlapped = false;
    for k in 0..traj.len() - 1 {
        let (t0, t1) = (traj.t[k], traj.t[k + 1]);
        let (qa, qb) = (Vec2::from(traj.q[k]), Vec2::from(traj.q[k + 1]));
        let w1 = traj.qdot[k][0].abs().max(traj.qdot[k + 1][0].abs());
        let w2 = traj.qdot[k][1].abs().max(traj.qdot[k + 1][1].abs());
        let travel = (w1 * (l1 + l2) + w2 * l2 + th.speed) * h;
        let tolerance = 0.5 * travel.min(eps) + 1e-9;
        for j in 0..=SUBSAMPLES {
            let f = j as f64 / SUBSAMPLES as f64;
            let t = t0 + f * (t1 - t0);
            let g = gaps(&arm, &obstacle, qa + (qb - qa) * f, t);
            for (i, &gap) in g.iter().enumerate() {
                if gap < 0.0 {
                    overlapped = true;
                }
                if gap < -tolerance {
                    let inside = logged[i]
                        .iter()
                        .any(|&(s, e)| t >= s - dt - 1e-12 && t <= e + dt + 1e-12);
                    prop_assert!(
                        inside,
                        "link {} penetrates {:.6} m (tolerance {:.6}) at t = {t:.6} s, \
                         not in a logged episode {:?}; stop {:?}",
                        i + 1,
                        -gap,
                        tolerance,
                        logged[i],
                        r.metrics.stop_reason
                    );
                    prop_assert!(r.metrics.collided);
                }
            }
        }
    }
    // No invented contact: at each episode's start the capsule (nearly) touches.
    for (i, eps_i) in logged.iter().enumerate() {
        for &(s, _) in eps_i {
            let k = traj.t.partition_point(|&t| t < s).min(traj.len() - 1);
            let lo = k.saturating_sub(1);
            let best = (lo..=k.min(traj.len() - 1))
                .map(|k| gaps(&arm, &obstacle, Vec2::from(traj.q[k]), traj.t[k])[i])
                .fold(f64::INFINITY, f64::min);
            let travel = (th.speed + 20.0) * dt;
            prop_assert!(
                best <= travel,
                "episode of link {} at {s} but gap {best} around it",
                i + 1
            );
        }
    }
    Ok(overlapped)
}

proptest! {
    #![proptest_config(proptest_config(200))]

    #[test]
    fn thrown_obstacles_are_always_detected(th in throw()) {
        check(&th)?;
    }
}

/// The generator does hit the arm: over a fixed set of throws, most overlap somewhere and
/// every one of those is detected (the property above checks the details).
#[test]
fn fixed_throws_hit_and_are_detected() {
    let mut hits = 0;
    for (k, speed) in [0.5, 2.0, 5.0, 8.0, 20.0, 60.0].into_iter().enumerate() {
        for link in 0..2 {
            let th = Throw {
                q0: [1.0, 0.3],
                goal: [-1.0, 0.3],
                link,
                s: 0.7,
                heading: 0.3 + k as f64,
                distance: 0.6,
                speed,
                disk: k % 2 == 0,
                size: [0.1, 0.05, 0.4],
                fuzzy: link == 0,
                substeps: 1,
            };
            if check(&th).unwrap() {
                hits += 1;
            }
        }
    }
    assert!(hits >= 8, "only {hits} of 12 throws overlapped");
}
