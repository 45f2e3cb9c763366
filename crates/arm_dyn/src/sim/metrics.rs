//! Per-run metrics, computed online (streaming, O(1) memory besides the contact list), so
//! they exist with the trajectory recording turned off.
//!
//! Conventions (all sampled at the control ticks plus the final row, the same rows a
//! [`crate::sim::trajectory::Trajectory`] holds):
//!
//! * **Near / far.** A row is *near* when the arm is within `near_distance` (default 0.3 m)
//!   of an obstacle: `min(link clearances) <= near_distance`; *far* otherwise (and always
//!   far without obstacles). An interval `[t_k, t_k+1]` belongs to the class of its start.
//! * **Norms.** Joint speed is the 2-norm `|qdot|` (rad/s); tip speed `|J(q) qdot|` (m/s);
//!   joint path length sums the 2-norm of the joint increments between rows (rad);
//!   `final_error` is the inf-norm `max_i |q_d,i - q_i|` (rad), the norm of the goal
//!   tolerance.
//! * **Approach rate** (rad/s): `sum(|e_k| - |e_k+1|) / sum(t_k+1 - t_k)` over the intervals
//!   of a class, `e = q_d - q` in the 2-norm: the mean rate at which the distance to the
//!   goal shrinks (negative when it grows).
//! * **Torques** (N m) count the torques actually applied over a tick (not the final row):
//!   `peak_torque` and `rms_torque` per joint, `max_torque_step` the largest inf-norm
//!   change between consecutive ticks.
//! * **Lyapunov.** `max_lyapunov_rise = max_k (V_k - min_{j <= k} V_j)` (J): 0 when `V`
//!   never increases; `None` for controllers without a potential.
//!
//! * **Safety filter** ([`crate::control::safety`], only with one): the fraction of control
//!   ticks on which it changed the torque, the ticks on which its constraints could not all
//!   hold within the torque limits, and the smallest barrier value `h = clearance - margin`
//!   (m) it saw. `None` without a filter.
//!
//! Options are `None` when a class never occurred (e.g. never near an obstacle).

use crate::control::safety::SafetyReport;
use crate::sim::outcome::{CollisionEvent, Contact, StopReason};
use crate::sim::trajectory::Sample;

/// What one run achieved (module docs for the conventions).
///
/// Written (serde) as a flat table: every field under its name, except `stop_reason`,
/// which becomes two keys: `stop_reason`, its name (`"goal_reached"`, ...), and `stop`,
/// the reason with its details (`{ kind, time, ... }`).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Metrics {
    /// Settled at the goal (as [`StopReason::GoalReached`] defines it) without any
    /// collision or self-collision.
    pub success: bool,
    /// At least one link-obstacle penetration.
    pub collided: bool,
    /// At least one self-collision.
    pub self_collided: bool,
    /// Why the run stopped.
    #[serde(flatten, serialize_with = "stop_fields")]
    pub stop_reason: StopReason,
    /// Start of the final settled window at the goal (s), when `success`.
    pub time_to_goal: Option<f64>,
    /// First time a stall was detected (s), whether or not the run stopped on it.
    pub stalled_at: Option<f64>,
    /// Simulated time (s).
    pub final_time: f64,
    /// `|q_d - q|_inf` at the end (rad).
    pub final_error: f64,
    /// Smallest gap between either link capsule and any obstacle (m), over every plant
    /// substep; 0 when they touched or overlapped; `INFINITY` without obstacles.
    pub min_clearance: f64,
    /// Smallest distance from the end effector to an obstacle (m), over the rows.
    pub min_tip_clearance: f64,
    /// Deepest penetration of a link into an obstacle (m), 0 without collision.
    pub max_penetration: f64,
    /// Every contact episode, obstacles and self-collisions, in time order.
    pub collisions: Vec<CollisionEvent>,
    /// Number of link-obstacle episodes in `collisions`.
    pub collision_count: usize,
    /// Number of self-collision episodes in `collisions`.
    pub self_collision_count: usize,
    /// Joint-space path length (rad), sum of `|q_k+1 - q_k|`.
    pub joint_path_length: f64,
    /// Tip path length (m), sum of `|tip_k+1 - tip_k|`.
    pub tip_path_length: f64,
    /// Largest applied `|tau_i|` per joint (N m).
    pub peak_torque: [f64; 2],
    /// Root mean square of the applied torque per joint (N m).
    pub rms_torque: [f64; 2],
    /// Largest change of the applied torque between ticks, inf-norm (N m per tick).
    pub max_torque_step: f64,
    /// Time spent near an obstacle (s).
    pub time_near: f64,
    /// Time spent far from obstacles (s).
    pub time_far: f64,
    /// Largest joint speed `|qdot|` near an obstacle (rad/s).
    pub peak_speed_near: Option<f64>,
    /// Largest joint speed `|qdot|` far from obstacles (rad/s).
    pub peak_speed_far: Option<f64>,
    /// Largest tip speed near an obstacle (m/s).
    pub peak_tip_speed_near: Option<f64>,
    /// Largest tip speed far from obstacles (m/s).
    pub peak_tip_speed_far: Option<f64>,
    /// Mean tip speed over the near rows (m/s).
    pub tip_speed_near: Option<f64>,
    /// Mean tip speed over the far rows (m/s).
    pub tip_speed_far: Option<f64>,
    /// Mean rate of decrease of `|q_d - q|` near an obstacle (rad/s).
    pub approach_rate_near: Option<f64>,
    /// Mean rate of decrease of `|q_d - q|` far from obstacles (rad/s).
    pub approach_rate_far: Option<f64>,
    /// Largest rise of the Lyapunov function above its running minimum (J); `None`
    /// without a potential.
    pub max_lyapunov_rise: Option<f64>,
    /// Control ticks executed (torques applied).
    pub ticks: usize,
    /// Fraction of the control ticks on which the safety filter changed the torque;
    /// `None` without a filter.
    pub safety_active_fraction: Option<f64>,
    /// Control ticks on which the filter's barrier constraints could not all hold within
    /// the torque limits (it then applied the least-violating torque); `None` without a
    /// filter.
    pub safety_infeasible_ticks: Option<usize>,
    /// Smallest link-obstacle barrier value `h = clearance - margin` (m) the filter saw
    /// (negative: inside the margin; `INFINITY`: nothing sensed); `None` without a filter.
    /// With swept barriers (`[safety] sweep_time`) a mover's clearance is to the region it
    /// sweeps, so `h` may be far below `-margin` without any contact.
    pub min_barrier: Option<f64>,
    /// Fraction of the control ticks on which evasion (`[safety] evasion_horizon`) replaced
    /// the nominal torque; `None` without a filter.
    pub safety_evasion_fraction: Option<f64>,
}

/// `sqrt(x^2 + y^2)` without `hypot`'s overflow guard (the magnitudes here are far from
/// overflow) and at a fraction of its cost.
/// `stop_reason` (the name) and `stop` (the details) of [`Metrics::stop_reason`].
fn stop_fields<S: serde::Serializer>(r: &StopReason, s: S) -> Result<S::Ok, S::Error> {
    #[derive(serde::Serialize)]
    struct StopFields<'a> {
        stop_reason: &'static str,
        stop: &'a StopReason,
    }
    serde::Serialize::serialize(
        &StopFields {
            stop_reason: r.name(),
            stop: r,
        },
        s,
    )
}

#[inline(always)]
fn norm2(x: f64, y: f64) -> f64 {
    (x * x + y * y).sqrt()
}

#[derive(Clone, Copy, Debug, Default)]
struct ClassStats {
    rows: usize,
    peak_speed: f64,
    peak_tip_speed: f64,
    tip_speed_sum: f64,
    time: f64,
    progress: f64,
}

impl ClassStats {
    fn peak_speed(&self) -> Option<f64> {
        (self.rows > 0).then_some(self.peak_speed)
    }
    fn peak_tip_speed(&self) -> Option<f64> {
        (self.rows > 0).then_some(self.peak_tip_speed)
    }
    fn tip_speed(&self) -> Option<f64> {
        (self.rows > 0).then(|| self.tip_speed_sum / self.rows as f64)
    }
    fn approach_rate(&self) -> Option<f64> {
        (self.time > 0.0).then(|| self.progress / self.time)
    }
}

/// What the safety filter did over a run.
#[derive(Clone, Copy, Debug)]
struct SafetyCounts {
    ticks: usize,
    active: usize,
    infeasible: usize,
    min_barrier: f64,
    evading: usize,
}

#[derive(Clone, Copy, Debug)]
struct Previous {
    t: f64,
    q: [f64; 2],
    tip: [f64; 2],
    error_norm: f64,
    near: bool,
}

/// The streaming accumulator behind [`Metrics`]. Feed it every row ([`Self::observe`]),
/// every applied torque ([`Self::observe_torque`]) and every substep clearance
/// ([`Self::observe_clearance`]), then [`Self::finish`]. No allocation.
#[derive(Clone, Debug)]
pub struct MetricsAccumulator {
    near_distance: f64,
    prev: Option<Previous>,
    near: ClassStats,
    far: ClassStats,
    joint_path: f64,
    tip_path: f64,
    min_clearance: f64,
    min_tip_clearance: f64,
    ticks: usize,
    peak_torque: [f64; 2],
    sum_sq_torque: [f64; 2],
    prev_torque: Option<[f64; 2]>,
    max_step: f64,
    v_min: f64,
    v_rise: Option<f64>,
    safety: Option<SafetyCounts>,
}

impl MetricsAccumulator {
    /// A fresh accumulator; `near_distance` (m) splits near from far.
    pub fn new(near_distance: f64) -> Self {
        Self {
            near_distance,
            prev: None,
            near: ClassStats::default(),
            far: ClassStats::default(),
            joint_path: 0.0,
            tip_path: 0.0,
            min_clearance: f64::INFINITY,
            min_tip_clearance: f64::INFINITY,
            ticks: 0,
            peak_torque: [0.0; 2],
            sum_sq_torque: [0.0; 2],
            prev_torque: None,
            max_step: 0.0,
            v_min: f64::INFINITY,
            v_rise: None,
            safety: None,
        }
    }

    /// One recorded row.
    pub fn observe(&mut self, s: &Sample) {
        let clearance = s.link_clearance[0].min(s.link_clearance[1]);
        self.observe_clearance(clearance);
        self.min_tip_clearance = self.min_tip_clearance.min(s.tip_clearance);
        let near = clearance <= self.near_distance;
        let error_norm = norm2(s.e[0], s.e[1]);
        if let Some(p) = self.prev {
            self.joint_path += norm2(s.q[0] - p.q[0], s.q[1] - p.q[1]);
            self.tip_path += norm2(s.tip[0] - p.tip[0], s.tip[1] - p.tip[1]);
            let class = if p.near {
                &mut self.near
            } else {
                &mut self.far
            };
            class.time += s.t - p.t;
            class.progress += p.error_norm - error_norm;
        }
        let speed = norm2(s.qdot[0], s.qdot[1]);
        let class = if near { &mut self.near } else { &mut self.far };
        class.rows += 1;
        class.peak_speed = class.peak_speed.max(speed);
        class.peak_tip_speed = class.peak_tip_speed.max(s.tip_speed);
        class.tip_speed_sum += s.tip_speed;
        if s.lyapunov.is_finite() {
            self.v_min = self.v_min.min(s.lyapunov);
            let rise = s.lyapunov - self.v_min;
            self.v_rise = Some(self.v_rise.map_or(rise, |r: f64| r.max(rise)));
        }
        self.prev = Some(Previous {
            t: s.t,
            q: s.q,
            tip: s.tip,
            error_norm,
            near,
        });
    }

    /// A torque applied over one control tick (N m).
    pub fn observe_torque(&mut self, tau: [f64; 2]) {
        self.ticks += 1;
        for (i, &v) in tau.iter().enumerate() {
            self.peak_torque[i] = self.peak_torque[i].max(v.abs());
            self.sum_sq_torque[i] += v * v;
        }
        if let Some(p) = self.prev_torque {
            self.max_step = self
                .max_step
                .max((tau[0] - p[0]).abs().max((tau[1] - p[1]).abs()));
        }
        self.prev_torque = Some(tau);
    }

    /// What the safety filter did at one control tick.
    pub fn observe_safety(&mut self, report: &SafetyReport) {
        let s = self.safety.get_or_insert(SafetyCounts {
            ticks: 0,
            active: 0,
            infeasible: 0,
            min_barrier: f64::INFINITY,
            evading: 0,
        });
        s.ticks += 1;
        s.active += usize::from(report.active);
        s.infeasible += usize::from(report.infeasible);
        s.min_barrier = s.min_barrier.min(report.barrier_min);
        s.evading += usize::from(report.evading);
    }

    /// The smaller link clearance (m) at a plant substep.
    #[inline]
    pub fn observe_clearance(&mut self, clearance: f64) {
        self.min_clearance = self.min_clearance.min(clearance);
    }

    /// The metrics of the run. `settled_since` is the start of the settled window the run
    /// ended in (s), if any; `final_error` the final `|q_d - q|_inf` (rad).
    pub fn finish(
        self,
        stop_reason: StopReason,
        settled_since: Option<f64>,
        stalled_at: Option<f64>,
        final_error: f64,
        collisions: Vec<CollisionEvent>,
    ) -> Metrics {
        let self_collision_count = collisions
            .iter()
            .filter(|c| c.contact == Contact::SelfCollision)
            .count();
        let collision_count = collisions.len() - self_collision_count;
        let max_penetration = collisions
            .iter()
            .filter(|c| c.contact != Contact::SelfCollision)
            .fold(0.0, |m: f64, c| m.max(c.max_depth));
        let clean = collisions.is_empty();
        let success = clean && settled_since.is_some();
        let n = self.ticks.max(1) as f64;
        Metrics {
            success,
            collided: collision_count > 0,
            self_collided: self_collision_count > 0,
            stop_reason,
            time_to_goal: if success { settled_since } else { None },
            stalled_at,
            final_time: stop_reason.time(),
            final_error,
            min_clearance: self.min_clearance,
            min_tip_clearance: self.min_tip_clearance,
            max_penetration,
            collisions,
            collision_count,
            self_collision_count,
            joint_path_length: self.joint_path,
            tip_path_length: self.tip_path,
            peak_torque: self.peak_torque,
            rms_torque: [
                (self.sum_sq_torque[0] / n).sqrt(),
                (self.sum_sq_torque[1] / n).sqrt(),
            ],
            max_torque_step: self.max_step,
            time_near: self.near.time,
            time_far: self.far.time,
            peak_speed_near: self.near.peak_speed(),
            peak_speed_far: self.far.peak_speed(),
            peak_tip_speed_near: self.near.peak_tip_speed(),
            peak_tip_speed_far: self.far.peak_tip_speed(),
            tip_speed_near: self.near.tip_speed(),
            tip_speed_far: self.far.tip_speed(),
            approach_rate_near: self.near.approach_rate(),
            approach_rate_far: self.far.approach_rate(),
            max_lyapunov_rise: self.v_rise,
            ticks: self.ticks,
            safety_active_fraction: self.safety.map(|s| s.active as f64 / s.ticks.max(1) as f64),
            safety_infeasible_ticks: self.safety.map(|s| s.infeasible),
            min_barrier: self.safety.map(|s| s.min_barrier),
            safety_evasion_fraction: self
                .safety
                .map(|s| s.evading as f64 / s.ticks.max(1) as f64),
        }
    }
}
