//! Evasion (`evasion_horizon`): a short look ahead that takes over the nominal torque when
//! holding the arm's course would run it into a sensed obstacle's predicted path.
//!
//! The barriers keep a clearance from what is near now; they cannot see that the arm waits
//! in a mover's path until the mover is close, nor that the nearest way out leads into a
//! corner (docs/design.md section 8, the fold corner). Every [`EVASION_PERIOD`] seconds
//! (in the tick, or in the caller's task with `evaluation_delay`:
//! [`crate::control::safety::SafetyFilter::evaluate`],
//! [`crate::control::safety::evaluation_task`]), with `T_e` the horizon (s):
//!
//! ```text
//! c(v) = min over tau = T_e k / S (k = 1..S), links, sensed obstacles j of
//!        s( capsules at q + v tau  (q2 clamped inside its range and joint margin),
//!           obstacle j at x_j + u_j tau )                               (m, signed)
//! ```
//!
//! a kinematic rollout at constant joint velocity `v` (rad/s) against every sensed obstacle
//! moved at its sensed velocity `u_j` (the backward difference of its sensed position, 0 for
//! an untracked one; `S` = [`EVASION_SAMPLES`]). If holding the course keeps the moving
//! obstacles (a sensed velocity other than zero) farther than [`EVASION_CLEARANCE`], the
//! nominal torque is kept: near static obstacles the controller and the barriers are
//! enough. Otherwise each `v` of the grid
//! `v_max {-1, -1/2, 0, 1/2, 1}^2` ([`EVASION_SPEED`] = `v_max`) is scored by
//! `100 min(c(v), 0.15) - |q + v T_e - q_d|_1` (clearance first, up to 0.15 m; then
//! progress toward the goal `q_d`), and the best one, if it keeps more clearance than
//! holding the course, is tracked until the next evaluation:
//!
//! ```text
//! tau_nom = G(q) + K_v (v - qdot),   K_v = EVASION_GAIN = (60, 20) N m s/rad
//! ```
//!
//! and the barriers filter it as any nominal torque. The controller's own torque comes
//! back as soon as an evaluation finds the course clear.
//!
//! **Space-time search** (`evasion_search = "space_time"`): the same trigger, the same
//! tracking, but the velocity comes from a search over joint-space cells and time
//! ([`crate::control::safety::space_time`]): the first step of a course that may bend,
//! where the 25 constant velocities cannot (the evasion corner, docs/design.md section 8).
//! About 0.3-0.4 ms per evaluation against 10 us (BENCHMARKS.md, two benches on differently
//! loaded machines).
//!
//! **Return** (`return_clearance` `c_r` > 0 m; off unless set, 0.1 m behind the robust
//! preset): an evaluation that finds
//! the course clear of movers, with the goal more than [`RETURN_MIN_ERROR`] away, also rolls
//! out the straight joint-space course to the goal,
//!
//! ```text
//! v_r = e / max(T_e, |e|_inf / RETURN_SPEED),   e = q_d - q   (rad/s)
//! ```
//!
//! and tracks it (the same `tau_nom` as above) while `c(v_r) > c_r` against every sensed
//! obstacle, static ones included; else the controller's torque. After an evasion has
//! carried the arm away, the fuzzy law's way back is slow (Table 2 near an obstacle, joint
//! 2's weak pull within a few tenths of a radian); return takes the straight course when
//! it is clear. One more rollout per evaluation. With `return_search = "space_time"` (the
//! robust preset's, [`ROBUST_RETURN_SEARCH`]) a blocked straight course hands the choice to
//! the space-time search toward the goal ([`crate::control::safety::space_time`], return's
//! aim: [`RETURN_SPEED`] over [`RETURN_SEARCH_HORIZON`]), whose first step is tracked the same
//! way; it leads the arm round the static obstacles out of the parks an escape leaves it in
//! (about 0.46 ms per evaluation that plans, BENCHMARKS.md). When that search finds no cell
//! that, held still, stays clear of the movers (`Miss::Swept`: they will sweep every place
//! a way back leads to) and evasion's search is the space-time one, evasion's search
//! chooses instead of the controller when its course goes through its whole horizon (else
//! the controller keeps the arm, as before; docs/design.md section 8, "Swept returns").
//! Cost: one rollout (`S` poses, `2 n` separations each) per evaluation while nothing is
//! near, 26 when evading, pruned without changing the choice (`Evasion::choose`; about 2
//! and 20 us with 4 obstacles, measured: BENCHMARKS.md); nothing between evaluations. No
//! allocation.

use crate::control::safety::config::{EvasionSearch, ReturnSearch, SafetyConfig};
use crate::control::safety::space_time::{
    Aim, Miss, Scene, SpaceTime, SEARCH_CELL, SEARCH_HALF_WIDTH,
};
use crate::control::safety::state::{SafetyState, TRACKED};
use crate::control::ControlInput;
use crate::geometry::distance::{lower_bound, separation_prepared, Prepared};
use crate::geometry::obstacle::Obstacle;
use crate::model::arm::TwoLinkArm;
use crate::model::state::{Point, Vec2};
use crate::Trig;

/// Seconds between evaluations (defined with the settings, which bound
/// `evaluation_delay` by it).
pub use crate::control::safety::config::EVASION_PERIOD;

/// Whether an evaluation is due at `t` (s) when the last was at `last` (s; NaN before the
/// first): the first tick, then once [`EVASION_PERIOD`] has passed (or time went back). The
/// schedule of the tick's own evaluations, and the one a caller's task keeps with
/// `evaluation_delay` ([`crate::control::safety::evaluation_task::EvaluationTask`]'s, the
/// simulator's).
pub fn evaluation_due(last: f64, t: f64) -> bool {
    !(0.0..EVASION_PERIOD).contains(&(t - last))
}
/// Poses per rollout.
pub const EVASION_SAMPLES: usize = 10;
/// Clearance (m) below which holding the course calls for evasion.
pub const EVASION_CLEARANCE: f64 = 0.08;
/// Largest joint speed (rad/s) of the candidate velocities.
pub const EVASION_SPEED: f64 = 1.2;
/// Velocity-tracking gains (N m s/rad) of the evasive torque.
pub const EVASION_GAIN: [f64; 2] = [60.0, 20.0];
/// Largest joint speed (rad/s) of the return course (`return_clearance`; chosen on suite
/// seed 2 between 0.6 and 1.2).
pub const RETURN_SPEED: f64 = 0.6;
/// Seconds the return's search looks ahead (`return_search = "space_time"`): every layer of
/// the grid ([`SEARCH_HALF_WIDTH`] of them) at [`RETURN_SPEED`], 0.25 s apart.
pub const RETURN_SEARCH_HORIZON: f64 = SEARCH_HALF_WIDTH as f64 * SEARCH_CELL / RETURN_SPEED;
/// Goal error (rad, `|q_d - q|_1`) within which return leaves the arm to its controller
/// (the robust preset's goal fade acts within 0.3 rad too).
pub const RETURN_MIN_ERROR: f64 = 0.3;
/// Clearance (m) beyond which a candidate's score counts only its progress.
const SCORE_CAP: f64 = 0.15;
/// Weight (rad per m) of clearance against progress in the score.
const SCORE_WEIGHT: f64 = 100.0;
/// Slack (m) of the rollout's cull over the rounding of the lower bound.
const CULL_SLACK: f64 = 1e-9;

pub use super::config::{
    ROBUST_EVASION_HORIZON, ROBUST_EVASION_SEARCH, ROBUST_RETURN_CLEARANCE, ROBUST_RETURN_SEARCH,
};

/// What evasion reads of the filter: its arm model, settings and joint 2's range.
#[derive(Clone, Copy)]
pub(crate) struct Evasion<'a> {
    pub(crate) arm: &'a TwoLinkArm,
    pub(crate) config: &'a SafetyConfig,
    pub(crate) q2_range: Option<[f64; 2]>,
}

impl Evasion<'_> {
    /// The nominal torque after evasion (module docs) and whether evasion replaced it.
    /// Updates the evasion's memory in `state`; needs the obstacles' sensed velocities,
    /// which the filter's barriers of this tick have just stored.
    pub(crate) fn evade(
        &self,
        state: &mut SafetyState,
        input: &ControlInput<'_>,
        obstacles: &[Obstacle],
        sensing_range: f64,
        tau: Vec2,
    ) -> (Vec2, bool) {
        let Some(horizon) = self.horizon() else {
            return (tau, false);
        };
        let t = input.t;
        // With `evaluation_delay` the caller evaluates (SafetyFilter::evaluate) and
        // delivers (SafetyState::deliver); the tick only tracks.
        let deferred = self.config.evaluation_delay.is_some();
        if !deferred && evaluation_due(state.evasion_at, t) {
            state.evasion_at = t;
            state.evasion = self.choose::<true>(state, input, obstacles, sensing_range, horizon);
        }
        match state.evasion {
            Some(v) => {
                let qdot = input.state.qdot;
                let g = self.arm.gravity_at(&input.trig);
                let track = Vec2::new(
                    EVASION_GAIN[0] * (v.x - qdot.x),
                    EVASION_GAIN[1] * (v.y - qdot.y),
                );
                (g + track, true)
            }
            None => (tau, false),
        }
    }

    /// An evaluation alone (`SafetyFilter::evaluate`): the velocity [`Self::evade`]'s own
    /// evaluation at `input` would choose from `state`; `None` when evasion is off.
    pub(crate) fn evaluate(
        &self,
        state: &SafetyState,
        input: &ControlInput<'_>,
        obstacles: &[Obstacle],
        sensing_range: f64,
    ) -> Option<Vec2> {
        self.horizon()
            .and_then(|h| self.choose::<true>(state, input, obstacles, sensing_range, h))
    }

    /// The horizon `T_e` (s) when evasion is on (NaN-safe: only a positive one), else `None`.
    pub(crate) fn horizon(&self) -> Option<f64> {
        self.config
            .evasion_horizon
            .filter(|h| h.partial_cmp(&0.0) == Some(core::cmp::Ordering::Greater))
    }

    /// Joint 2's range less the joint margin (rad), `[lo + jm, max(hi - jm, lo + jm)]`: the
    /// q2 a rollout is clamped to and the cells the space-time search may use.
    fn q2_band(&self) -> Option<[f64; 2]> {
        let jm = self.config.joint_margin;
        self.q2_range
            .map(|[lo, hi]| [lo + jm, (hi - jm).max(lo + jm)])
    }

    /// The velocity to track, or `None` to keep the nominal torque (module docs). `PRUNE`
    /// skips what cannot change the choice (rollouts that can no longer win, poses beyond
    /// the clearance so far); off, every pose of every candidate is separated (the test's
    /// reference).
    fn choose<const PRUNE: bool>(
        &self,
        state: &SafetyState,
        input: &ControlInput<'_>,
        obstacles: &[Obstacle],
        sensing_range: f64,
        horizon: f64,
    ) -> Option<Vec2> {
        let (q, qdot) = (input.state.q, input.state.qdot);
        let now = Prepared::links(&input.segments, self.arm.radius());
        let rollout = |v: Vec2, hopeless: &dyn Fn(f64) -> bool| {
            self.rollout::<PRUNE>(
                state,
                &now,
                q,
                v,
                horizon,
                obstacles,
                input.t,
                sensing_range,
                hopeless,
            )
        };
        // `evasion_search` and `return_search = "space_time"`: the first step of
        // crate::control::safety::space_time's search at `speed` (rad/s) over `horizon` (s),
        // among the obstacles sensed now (bounding circle within `sensing_range` of a link)
        // at their sensed velocities.
        let space_time = |speed: f64, horizon: f64, aim: Aim| {
            let search = SpaceTime {
                arm: self.arm,
                q2_band: self.q2_band(),
                speed,
            };
            let is_sensed = |j: usize| {
                let o = &obstacles[j];
                sensed(&now, o, o.position_at(input.t), sensing_range)
            };
            let scene = Scene::new(obstacles, input.t, &is_sensed, &state.velocity);
            search.search(&scene, q, input.goal, horizon, aim)
        };
        let evades_in_space_time = self.config.evasion_search == Some(EvasionSearch::SpaceTime);
        let (keep, keep_moving) = rollout(qdot, &|_| false);
        // Only a mover's predicted path calls for evasion: near static obstacles the
        // controller and the barriers are enough (and a goal beside one stays reachable).
        if keep_moving.partial_cmp(&EVASION_CLEARANCE) != Some(core::cmp::Ordering::Less) {
            return match self.return_course(input, horizon, |v| rollout(v, &|_| false).0) {
                Return::Clear(v) => Some(v),
                Return::Blocked if self.config.return_search == Some(ReturnSearch::SpaceTime) => {
                    match space_time(RETURN_SPEED, RETURN_SEARCH_HORIZON, Aim::Return) {
                        Ok(c) => Some(c.velocity),
                        // No place a way back leads to stays clear of the movers: evasion's
                        // search keeps the arm rather than its controller, if it finds a way
                        // out through its whole horizon.
                        Err(Miss::Swept) if evades_in_space_time => {
                            space_time(EVASION_SPEED, horizon, Aim::Evade)
                                .ok()
                                .filter(|c| c.through)
                                .map(|c| c.velocity)
                        }
                        Err(_) => None,
                    }
                }
                Return::Off | Return::Blocked => None,
            };
        }
        if evades_in_space_time {
            return space_time(EVASION_SPEED, horizon, Aim::Evade)
                .ok()
                .map(|c| c.velocity);
        }
        let steps = [-1.0, -0.5, 0.0, 0.5, 1.0];
        let mut best: Option<(f64, f64, Vec2)> = None;
        for a in steps {
            for b in steps {
                let v = Vec2::new(a, b) * EVASION_SPEED;
                let end = q + v * horizon - input.goal;
                let progress = end.x.abs() + end.y.abs();
                let score = |c: f64| SCORE_WEIGHT * c.min(SCORE_CAP) - progress;
                // The score only falls as the rollout's clearance does: once it cannot
                // beat the best so far the rest of the rollout is skipped (same choice).
                let (c, _) = match best {
                    Some((s, _, _)) => rollout(v, &|c| score(c) <= s),
                    None => rollout(v, &|_| false),
                };
                let score = score(c);
                if best.is_none_or(|(s, _, _)| score > s) {
                    best = Some((score, c, v));
                }
            }
        }
        best.filter(|&(_, c, _)| c > keep).map(|(_, _, v)| v)
    }

    /// Return (`return_clearance` > 0, module docs): the straight joint-space course to the
    /// goal, `v = e / max(T_e, |e|_inf / RETURN_SPEED)` with `e = q_d - q` (it reaches the
    /// goal at the horizon's end or moves at `RETURN_SPEED` on the farther joint), when the
    /// goal is more than [`RETURN_MIN_ERROR`] away (`|e|_1`) and `c(v)`, from `clearance`,
    /// keeps more than `return_clearance` from every sensed obstacle; else `None`.
    fn return_course(
        &self,
        input: &ControlInput<'_>,
        horizon: f64,
        clearance: impl Fn(Vec2) -> f64,
    ) -> Return {
        let keep = self.config.return_clearance.unwrap_or(0.0);
        // NaN-safe: only a positive clearance returns.
        if keep.partial_cmp(&0.0) != Some(core::cmp::Ordering::Greater) {
            return Return::Off;
        }
        let e = input.goal - input.state.q;
        if e.x.abs() + e.y.abs() <= RETURN_MIN_ERROR {
            return Return::Off;
        }
        let v = e / horizon.max(e.x.abs().max(e.y.abs()) / RETURN_SPEED);
        if clearance(v) > keep {
            Return::Clear(v)
        } else {
            Return::Blocked
        }
    }

    /// `c(v)` of the module docs: the smallest signed clearance (m) of the rollout at joint
    /// velocity `v` over `horizon` seconds from `q`, against the obstacles sensed at `t`
    /// (those whose bounding circle is within `sensing_range` of a link in `now`), and the
    /// same against the moving ones alone (a sensed velocity other than zero). Stops early
    /// once `hopeless` holds for the smallest clearance so far (the result is then an upper
    /// bound for which `hopeless` holds). A pose whose bounding circle is beyond the
    /// smallest clearance so far is not separated (it cannot lower it).
    #[allow(clippy::too_many_arguments)]
    fn rollout<const PRUNE: bool>(
        &self,
        state: &SafetyState,
        now: &[Prepared; 2],
        q: Vec2,
        v: Vec2,
        horizon: f64,
        obstacles: &[Obstacle],
        t: f64,
        sensing_range: f64,
        hopeless: &dyn Fn(f64) -> bool,
    ) -> (f64, f64) {
        let band = self.q2_band();
        // The rollout's poses, each capsule prepared once.
        let poses: [(f64, [Prepared; 2]); EVASION_SAMPLES] = core::array::from_fn(|k| {
            let tau = horizon * (k + 1) as f64 / EVASION_SAMPLES as f64;
            let mut qk = q + v * tau;
            if let Some([lo, hi]) = band {
                qk.y = qk.y.clamp(lo, hi);
            }
            let segments = self.arm.link_segments_at(&Trig::new(qk));
            (tau, Prepared::links(&segments, self.arm.radius()))
        });
        let (mut least, mut least_moving) = (f64::INFINITY, f64::INFINITY);
        for (j, obstacle) in obstacles.iter().enumerate() {
            // Each obstacle posed, tested for sensing and given its velocity once.
            let position = obstacle.position_at(t);
            if !sensed(now, obstacle, position, sensing_range) {
                continue;
            }
            let u = if j < TRACKED {
                state.velocity[j]
            } else {
                Vec2::zeros()
            };
            let moving = u != Vec2::zeros();
            for (tau, preps) in &poses {
                let at = position + u * *tau;
                for prep in preps {
                    // The pair can lower `least` (and, moving, `least_moving`) only if its
                    // lower bound (within rounding) is below it.
                    let floor = if moving { least_moving } else { least };
                    if PRUNE && lower_bound(prep, obstacle, at) > floor + CULL_SLACK {
                        continue;
                    }
                    let c = separation_prepared(prep, obstacle, at).signed_distance();
                    least = least.min(c);
                    if moving {
                        least_moving = least_moving.min(c);
                    }
                    if PRUNE && hopeless(least) {
                        return (least, least_moving);
                    }
                }
            }
        }
        (least, least_moving)
    }
}

/// What return finds (`Evasion::return_course`).
enum Return {
    /// Return is off, or the goal is within [`RETURN_MIN_ERROR`].
    Off,
    /// The straight course to the goal, clear: its joint velocity (rad/s).
    Clear(Vec2),
    /// The straight course meets a sensed obstacle within `return_clearance`.
    Blocked,
}

/// Whether `obstacle` at `position` is sensed from the links `now`: its bounding circle is
/// within `sensing_range` of a link (not beyond it from both).
fn sensed(now: &[Prepared; 2], obstacle: &Obstacle, position: Point, sensing_range: f64) -> bool {
    !now.iter()
        .all(|p| lower_bound(p, obstacle, position) > sensing_range)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::motion::Motion;
    use crate::geometry::proximity::Proximity;
    use crate::model::state::{ArmState, Point};
    use crate::test_rng::uniform;

    #[test]
    fn pruned_search_chooses_what_the_exhaustive_search_does() {
        let arm = TwoLinkArm::paper()
            .with_torque_limits([150.0, 40.0])
            .unwrap();
        let config = SafetyConfig {
            evasion_horizon: Some(ROBUST_EVASION_HORIZON),
            ..SafetyConfig::default()
        };
        let evasion = Evasion {
            arm: &arm,
            config: &config,
            q2_range: Some([-2.6, 2.6]),
        };
        let mut seed = 0x9e37_79b9_7f4a_7c15;
        let (mut evading, mut cases) = (0, 0);
        for _ in 0..400 {
            let q = Vec2::new(uniform(&mut seed, -3.0, 3.0), uniform(&mut seed, -2.5, 2.5));
            let qdot = Vec2::new(uniform(&mut seed, -1.0, 1.0), uniform(&mut seed, -1.0, 1.0));
            let goal = Vec2::new(uniform(&mut seed, -2.0, 2.0), uniform(&mut seed, -1.0, 1.0));
            let tip = arm.link_segments(q)[1].1;
            let mut state = SafetyState::default();
            // Up to four obstacles near the arm, movers heading for its tip and static ones.
            let n = 1 + (uniform(&mut seed, 0.0, 4.0) as usize).min(3);
            let obstacles: Vec<Obstacle> = (0..n)
                .map(|j| {
                    let at = Point::new(
                        tip.x + uniform(&mut seed, -0.9, 0.9),
                        tip.y + uniform(&mut seed, -0.9, 0.9),
                    );
                    let o = if j % 2 == 0 {
                        Obstacle::disk(at, uniform(&mut seed, 0.05, 0.2)).unwrap()
                    } else {
                        let half = Vec2::new(uniform(&mut seed, 0.05, 0.3), 0.08);
                        Obstacle::boxed(at, half, uniform(&mut seed, 0.0, 3.0)).unwrap()
                    };
                    if j < 2 {
                        let u = (tip - at) * uniform(&mut seed, 0.1, 0.5);
                        state.velocity[j] = u;
                        o.with_motion(Motion::constant_velocity(u).unwrap())
                            .unwrap()
                    } else {
                        o
                    }
                })
                .collect();
            let trig = Trig::new(q);
            let unsensed = Proximity::default();
            let input = ControlInput {
                t: 0.0,
                state: ArmState { q, qdot },
                goal,
                trig,
                segments: arm.link_segments_at(&trig),
                proximity: &unsensed,
            };
            let h = ROBUST_EVASION_HORIZON;
            let pruned = evasion.choose::<true>(&state, &input, &obstacles, 1.0, h);
            let full = evasion.choose::<false>(&state, &input, &obstacles, 1.0, h);
            assert_eq!(
                pruned.map(|v| [v.x.to_bits(), v.y.to_bits()]),
                full.map(|v| [v.x.to_bits(), v.y.to_bits()]),
                "q {q:?} qdot {qdot:?} goal {goal:?} obstacles {obstacles:?}"
            );
            cases += 1;
            evading += usize::from(full.is_some());
        }
        // Not vacuous: a good share of the cases evade.
        assert!(evading * 5 > cases, "{evading} of {cases} evade");
    }
}
