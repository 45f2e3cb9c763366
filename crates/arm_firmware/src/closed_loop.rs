//! The closed loop: a control tick every [`DT`] and the plant in between, with the stop
//! rules of arm_dyn's simulator (its module docs), in the same order and arithmetic, so
//! that with the same maths a run here equals `Scenario::run` of the host bit for bit:
//!
//! 1. at `t_k = k dt` the tick turns the state into a torque (held over the tick);
//! 2. settled (`|e|_inf <= GOAL_TOLERANCE`, `|qdot|_inf <= SETTLE_SPEED` for
//!    [`SETTLE_TICKS`]) ends the run as goal reached, a non-finite torque as diverged, a stall
//!    for [`STALL_TICKS`] as stalled, `k = TICKS` as the time limit;
//! 3. one RK4 step of `dt`; a non-finite state is divergence;
//! 4. the arm at `t_{k+1}` against every obstacle (unlimited range): the least gap feeds the
//!    minimum clearance, a penetration is a collision, link 2 folded onto link 1 a
//!    self-collision (checked also at `t = 0`).
//!
//! The simulator's swept checks within a step (when the arm or an obstacle may move more
//! than a capsule radius in one step) are left out: they start above about 28 rad/s, far
//! beyond Case 2 (the host comparison would show it).

use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::geometry::proximity::{sense, Proximity};
use arm_dyn::geometry::self_collision::self_separation;
use arm_dyn::integrate::Scheme;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::{ArmState, Trig, Vec2};

use crate::case2::{
    DT, EXCLUSION_RADII, GOAL_TOLERANCE, SETTLE_SPEED, SETTLE_TICKS, STALL_SPEED, STALL_TICKS,
    TICKS,
};
use crate::report::{Outcome, Report};

/// One control tick: the state read at `t` (s) in, the torque to hold (N m) out.
pub trait Tick {
    /// Torque for the state at `t`.
    fn tick(&mut self, t: f64, state: &ArmState) -> Vec2;
}

/// The least gap (m) of either link to any obstacle, and the first contact: the link
/// (1, 2) and obstacle index of a penetration, or link 0 for a self-collision.
fn check(
    arm: &TwoLinkArm,
    obstacles: &[Obstacle],
    t: f64,
    state: &ArmState,
) -> (f64, Option<(u8, usize)>) {
    let segments = arm.link_segments_at(&Trig::new(state.q));
    let truth: Proximity = sense(&segments, arm.radius(), obstacles, t, f64::INFINITY);
    let mut gap = f64::INFINITY;
    let mut hit = None;
    for (i, link) in truth.links.iter().enumerate() {
        if let Some(l) = link {
            gap = gap.min(l.separation.distance);
            if l.separation.penetration > 0.0 && hit.is_none() {
                hit = Some((i as u8 + 1, l.obstacle));
            }
        }
    }
    if hit.is_none() {
        let (base, elbow) = segments[0];
        let tip = segments[1].1;
        let r = arm.radius();
        let exclusion = EXCLUSION_RADII * r;
        let folded = !(exclusion > 2.0 * r && (elbow - base).dot(&(tip - elbow)) >= 0.0);
        if folded && self_separation(&segments, r, exclusion) < 0.0 {
            hit = Some((0, 0));
        }
    }
    (gap, hit)
}

fn contact(time: f64, (link, obstacle): (u8, usize)) -> Outcome {
    if link == 0 {
        Outcome::SelfCollision { time }
    } else {
        Outcome::Collision {
            time,
            link,
            obstacle,
        }
    }
}

/// Runs the loop from `start` toward `goal` with `tick` on `plant` among `obstacles`
/// (module docs). `on_tick` sees every tick's index (for cost probes).
pub fn run<T: Tick>(
    plant: &TwoLinkArm,
    obstacles: &[Obstacle],
    start: ArmState,
    goal: Vec2,
    tick: &mut T,
) -> Report {
    let mut state = start;
    let (gap, hit) = check(plant, obstacles, 0.0, &state);
    let mut min_clearance = gap;
    let mut settle_start: Option<usize> = None;
    let mut stall_start: Option<usize> = None;
    let mut k = 0usize;
    let outcome = 'run: {
        if let Some(h) = hit {
            break 'run contact(0.0, h);
        }
        loop {
            let t = k as f64 * DT;
            let tau = tick.tick(t, &state);
            let error = (goal - state.q).amax();
            let speed = state.qdot.amax();
            if error <= GOAL_TOLERANCE && speed <= SETTLE_SPEED {
                settle_start.get_or_insert(k);
            } else {
                settle_start = None;
            }
            if error > GOAL_TOLERANCE && speed < STALL_SPEED {
                stall_start.get_or_insert(k);
            } else {
                stall_start = None;
            }
            if !(tau.x.is_finite() && tau.y.is_finite()) {
                break 'run Outcome::Diverged { time: t };
            }
            if let Some(s) = settle_start.filter(|&s| k - s >= SETTLE_TICKS) {
                break 'run Outcome::GoalReached {
                    time: t,
                    time_to_goal: s as f64 * DT,
                };
            }
            if stall_start.is_some_and(|s| k - s >= STALL_TICKS) {
                break 'run Outcome::Stalled { time: t };
            }
            if k >= TICKS {
                break 'run Outcome::TimeLimit { time: t };
            }
            let t1 = (k + 1) as f64 * DT;
            state = plant.step(&Scheme::Rk4, &state, tau, DT);
            if !state.is_finite() {
                break 'run Outcome::Diverged { time: t1 };
            }
            let (gap, hit) = check(plant, obstacles, t1, &state);
            min_clearance = min_clearance.min(gap);
            if let Some(h) = hit {
                break 'run contact(t1, h);
            }
            k += 1;
        }
    };
    Report {
        outcome,
        ticks: k,
        state,
        min_clearance,
    }
}
