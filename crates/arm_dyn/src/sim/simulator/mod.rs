//! The fixed-rate simulation loop: controller, torque post-processing, plant, obstacles,
//! contact detection, recording and metrics.
//!
//! # One control tick (`dt = 1 / control_rate`, default 1 ms)
//!
//! At `t_k = k dt` (computed as `k * dt`, never accumulated):
//!
//! 1. **Sense.** The obstacles are posed at `t_k` (they move on their own, the controller
//!    never sees their motion) and [`proximity::sense`] finds each link's nearest obstacle.
//!    The controller gets only the obstacles within `sensing_range` (m, default infinite).
//! 2. **Control.** [`Controller::torque`] returns the command; [`TorqueShaper`] applies the
//!    optional low-pass, rate limit and the plant's torque limits
//!    ([`TwoLinkArm::saturate`]). With a safety filter ([`Simulator::with_safety`],
//!    [`crate::control::safety`]) the shaped command is then projected onto the barrier
//!    constraints within the torque limits (it senses every obstacle within
//!    `sensing_range`, not only each link's nearest);
//!    the filter comes last so that nothing after it undoes its constraint (a filter that
//!    defers its evaluations, `[safety] evaluation_delay`, has its evaluating task played
//!    around it: [`EvaluationTask`] delivers before it and evaluates after it). The result is
//!    held over the tick (zero-order hold); `tau_command` records the controller's command.
//! 3. **Record** the row (state, torques, errors, observation, tip, clearances,
//!    potential, Lyapunov function) and update the streaming [`crate::sim::metrics::Metrics`].
//! 4. **Stop checks** on the state at `t_k`: settled at the goal, stalled, time limit.
//! 5. **Integrate** `substeps` plant steps of `h = dt / substeps` with the chosen
//!    [`crate::integrate::Scheme`] (RK4 by default), with the optional `q2` stop ([`crate::model::joint_limit::JointLimit`]) inside the
//!    dynamics or as a projection. After every substep: divergence (non-finite state),
//!    then contacts with the obstacles posed at that substep's time (penetration of a link
//!    capsule) and self-collision ([`crate::geometry::self_collision`]).
//!
//! Contacts are never passed through silently: a substep along which the arm or an
//! obstacle may move more than one capsule radius is also checked at evenly spaced
//! intermediate instants (the bound and the count: the `contacts` module, at most
//! [`crate::sim::config::MAX_SWEEP_CHECKS`]). At the default 1 ms step this only triggers above about 28 rad/s
//! or 50 m/s; a substep that would need more than 1,024 checks (about 28,000 rad/s) stops
//! the run as **too fast** instead.
//!
//! # Stopping
//!
//! With `e = q_d - q`, `|.|_inf` the largest component:
//! * **goal reached**: `|e|_inf <= goal_tolerance` (default 0.05 rad) and
//!   `|qdot|_inf <= settle_speed` (default 0.05 rad/s) held at every tick for
//!   `settle_time` (default 0.5 s); `time_to_goal` is the start of that window;
//! * **collision** / **self-collision**: the first substep with an overlap (if
//!   `stop_on_collision`, the default; otherwise every episode is logged and the run goes
//!   on);
//! * **diverged**: a non-finite state or commanded torque (not recorded: the run ends on
//!   the last finite state, so the final state and every row are finite);
//! * **too fast**: a substep's travel bound exceeds [`crate::sim::config::MAX_SWEEP_CHECKS`] capsule radii, so
//!   its contacts cannot be checked; the run ends on the last checked state;
//! * **stalled**: `|e|_inf > goal_tolerance` and `|qdot|_inf < stall_speed` (default
//!   0.01 rad/s) for `stall_time` (default 3 s): a local minimum or deadlock, reported as
//!   stuck, never as success;
//! * **time limit**: `t = duration` (default 30 s).
//!
//! `stop_on_settle = false` and `stop_on_stall = false` run to the time limit (fixed-length
//! runs for benchmarks and plots); success is then "settled at the end".
//!
//! # Variants
//!
//! [`Simulator::run`] is the plain run. [`Simulator::run_reusing`] records into a previous
//! run's trajectory storage (sweeps: no allocation, no page faults).
//! [`Simulator::run_replanning`] offers the controller to a closure every
//! [`SimConfig::replan_period`] so that an obstacle-dependent controller (the harmonic
//! field) can be rebuilt for the obstacles' current poses; the controller itself stays
//! `&self` and never sees obstacle motion.
//!
//! # Cost
//!
//! Per tick: one `sense` (a few ns per disk, about 10 ns per box, hundreds per polygon, per
//! link), the controller, one end-effector distance query, `substeps` integrator steps (4
//! dynamics evaluations for RK4, ~15 ns each) each followed by a `sense`, and 14 column
//! pushes into preallocated vectors. No allocation in the loop, except for a new entry
//! in the contact list.

use std::sync::atomic::{AtomicBool, Ordering};

use crate::control::safety::evaluation_task::EvaluationTask;
use crate::control::safety::{SafetyFilter, SafetyReport, SafetyState};
use crate::control::{ControlInput, ControlOutput, Controller};
use crate::error::{finite, ArmError};
use crate::geometry::obstacle::Obstacle;
use crate::geometry::proximity::{self, Proximity};
use crate::integrate::Integrator;
use crate::model::arm::TwoLinkArm;
use crate::model::joint_limit::StopModel;
use crate::model::state::{ArmState, Point, Vec2};

mod sample;
use crate::model::trig::Trig;
use crate::sim::config::cancel_poll_ticks;
use crate::sim::config::{Limits, SimConfig};
use crate::sim::contacts::{max_obstacle_speed, sweep_checks, travel_bound, ContactTracker};
use crate::sim::metrics::MetricsAccumulator;
use crate::sim::outcome::StopReason;
use crate::sim::result::Recorder;
pub use crate::sim::result::SimResult;
use crate::sim::torque_shaping::TorqueShaper;
use crate::sim::trajectory::Trajectory;

/// A simulation setup: the plant, a controller, the obstacles, start, goal, settings and
/// limits. [`Simulator::run`] takes `&self`, so one setup can be run repeatedly; runs are
/// deterministic (bit-identical).
#[derive(Clone, Debug)]
pub struct Simulator<C> {
    arm: TwoLinkArm,
    controller: C,
    obstacles: Vec<Obstacle>,
    start: ArmState,
    goal: Vec2,
    config: SimConfig,
    limits: Limits,
    safety: Option<SafetyFilter>,
}

/// The arm at time `t`: its state, the sines and cosines, the link segments and each
/// link's nearest obstacle (unlimited range).
#[derive(Clone, Copy)]
pub(super) struct Pose {
    t: f64,
    state: ArmState,
    trig: Trig,
    segments: [(Point, Point); 2],
    truth: Proximity,
}

/// Where a run's loop ended.
struct Ending {
    reason: StopReason,
    settled_since: Option<f64>,
}

impl Ending {
    /// An ending outside a settled window.
    fn at(reason: StopReason) -> Self {
        Self {
            reason,
            settled_since: None,
        }
    }
}

impl<C: Controller> Simulator<C> {
    /// A setup with [`SimConfig::default`] and no limits. `arm` is the plant (its torque
    /// limits apply; the controller carries its own model). Errors: `NonFinite` naming
    /// `"start.q"`, `"start.qdot"` or `"goal"`.
    pub fn new(
        arm: TwoLinkArm,
        controller: C,
        obstacles: Vec<Obstacle>,
        start: ArmState,
        goal: Vec2,
    ) -> Result<Self, ArmError> {
        for &v in start.q.iter() {
            finite("start.q", v)?;
        }
        for &v in start.qdot.iter() {
            finite("start.qdot", v)?;
        }
        for &v in goal.iter() {
            finite("goal", v)?;
        }
        Ok(Self {
            arm,
            controller,
            obstacles,
            start,
            goal,
            config: SimConfig::default(),
            limits: Limits::default(),
            safety: None,
        })
    }

    /// The same setup with validated `config`.
    pub fn with_config(mut self, config: SimConfig) -> Result<Self, ArmError> {
        config.validate()?;
        self.config = config;
        Ok(self)
    }

    /// The same setup with validated `limits`.
    pub fn with_limits(mut self, limits: Limits) -> Result<Self, ArmError> {
        limits.validate()?;
        self.limits = limits;
        Ok(self)
    }

    /// The same setup with a safety filter ([`crate::control::safety`]) after the torque
    /// shaping: every tick's torque is the filter's projection of the shaped command (see
    /// the module docs); `None` removes it.
    pub fn with_safety(mut self, filter: Option<SafetyFilter>) -> Self {
        self.safety = filter;
        self
    }

    /// The safety filter, if any.
    pub fn safety(&self) -> Option<&SafetyFilter> {
        self.safety.as_ref()
    }

    /// The plant.
    pub fn arm(&self) -> &TwoLinkArm {
        &self.arm
    }

    /// The controller.
    pub fn controller(&self) -> &C {
        &self.controller
    }

    /// The obstacles.
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// The initial state.
    pub fn start(&self) -> ArmState {
        self.start
    }

    /// The goal `q_d` (rad).
    pub fn goal(&self) -> Vec2 {
        self.goal
    }

    /// The settings.
    pub fn config(&self) -> &SimConfig {
        &self.config
    }

    /// The limits.
    pub fn limits(&self) -> &Limits {
        &self.limits
    }

    /// Every obstacle's reference-point position at time `t` (s), m (for plots).
    pub fn obstacle_positions_at(&self, t: f64) -> Vec<Point> {
        self.obstacles.iter().map(|o| o.position_at(t)).collect()
    }

    #[inline]
    fn sense_all(&self, segments: &[(Point, Point); 2], t: f64) -> Proximity {
        proximity::sense(
            segments,
            self.arm.radius(),
            &self.obstacles,
            t,
            f64::INFINITY,
        )
    }

    /// What the controller senses: each link's nearest obstacle if within range (the
    /// nearest overall has the smallest gap, so this equals sensing with the range).
    #[inline]
    fn sensed(&self, truth: &Proximity) -> Proximity {
        let range = self.config.sensing_range;
        if range == f64::INFINITY {
            return *truth;
        }
        Proximity {
            links: truth
                .links
                .map(|l| l.filter(|lp| lp.separation.distance <= range)),
        }
    }

    #[inline]
    fn plant_step(&self, state: &ArmState, tau: Vec2, h: f64) -> ArmState {
        let scheme = self.config.integrator;
        match self.limits.q2 {
            Some(limit) => {
                let next = match limit.model {
                    StopModel::SpringDamper { .. } => scheme.step(state, h, |s| {
                        let stop = Vec2::new(0.0, limit.torque(s.q.y, s.qdot.y));
                        self.arm.forward_dynamics(s.q, s.qdot, tau + stop)
                    }),
                    StopModel::Inelastic => self.arm.step(&scheme, state, tau, h),
                };
                limit.project(&self.arm, next)
            }
            None => self.arm.step(&scheme, state, tau, h),
        }
    }

    /// The arm in `state` at `t`, and what it senses.
    #[inline]
    fn pose_at(&self, t: f64, state: ArmState) -> Pose {
        let trig = Trig::new(state.q);
        let segments = self.arm.link_segments_at(&trig);
        let truth = self.sense_all(&segments, t);
        Pose {
            t,
            state,
            trig,
            segments,
            truth,
        }
    }

    /// Moves `pose` to `state` at `t` in place (no copy of a whole new pose).
    #[inline]
    fn move_to(&self, pose: &mut Pose, t: f64, state: ArmState) {
        pose.t = t;
        pose.state = state;
        pose.trig = Trig::new(state.q);
        pose.segments = self.arm.link_segments_at(&pose.trig);
        pose.truth = self.sense_all(&pose.segments, t);
    }

    /// The loop's one contact check (start, substep ends, sweep instants): records the
    /// contacts of `pose` ([`ContactTracker::record`]); if they stop the run, also its last
    /// row (torque `held`, or at the start the command at `pose`) and returns the reason.
    #[inline(always)]
    fn contact_stop(
        &self,
        (controller, mut memory): (&C, C::State),
        pose: &Pose,
        held: Option<Vec2>,
        contacts: &mut ContactTracker,
        rec: &mut Recorder,
    ) -> Option<StopReason> {
        let reason = contacts.record(pose.t, &pose.segments, &pose.truth, &mut rec.acc)?;
        let out = self.control(controller, &mut memory, pose);
        let tau = held.unwrap_or(out.tau);
        rec.row(&self.sample(pose, &out.observation, (tau, tau)));
        Some(reason)
    }

    /// What the controller (and the safety filter) get at `pose`, sensing `sensed`.
    #[inline]
    fn input<'a>(&self, pose: &Pose, sensed: &'a Proximity) -> ControlInput<'a> {
        ControlInput {
            t: pose.t,
            state: pose.state,
            goal: self.goal,
            trig: pose.trig,
            segments: pose.segments,
            proximity: sensed,
        }
    }

    fn control(&self, controller: &C, memory: &mut C::State, pose: &Pose) -> ControlOutput {
        let sensed = self.sensed(&pose.truth);
        controller.torque(memory, &self.input(pose, &sensed))
    }

    /// The safety filter's torque for the shaped command `tau` at `pose` and its report
    /// (`tau` unchanged and no report without a filter).
    #[inline]
    fn safe(
        &self,
        memory: &mut SafetyState,
        deferred: Option<&mut EvaluationTask>,
        pose: &Pose,
        tau: Vec2,
    ) -> (Vec2, Option<SafetyReport>) {
        let Some(filter) = &self.safety else {
            return (tau, None);
        };
        let sensed = self.sensed(&pose.truth);
        let input = self.input(pose, &sensed);
        let range = self.config.sensing_range;
        let Some(task) = deferred else {
            let (tau, report) = filter.filter(memory, &input, &self.obstacles, range, tau);
            return (tau, Some(report));
        };
        task.deliver(memory, pose.t);
        let (tau, report) = filter.filter(memory, &input, &self.obstacles, range, tau);
        // The tick's own input (its arm's pose), as an in-tick evaluation reads it.
        let evasion = || {
            filter
                .evasion()
                .evaluate(memory, &input, &self.obstacles, range)
        };
        task.evaluate(pose.t, evasion);
        (tau, Some(report))
    }

    /// Runs the simulation (module docs). Deterministic: the same setup gives
    /// bit-identical results. Ignores [`SimConfig::replan_period`] (see
    /// [`Simulator::run_replanning`]).
    pub fn run(&self) -> SimResult {
        self.run_replanning(|_, _, _| None)
    }

    /// Runs the simulation, and every [`SimConfig::replan_period`] seconds (at the first
    /// tick at or after each multiple of it, `t > 0`) offers the current controller, the
    /// obstacles and the time to `replan`; a returned controller replaces the current one
    /// from that tick on (e.g. a harmonic field rebuilt for the obstacles' poses at `t`,
    /// docs/design.md section 4). The recorded potential and Lyapunov function are the current
    /// controller's, so they jump at a replan. Replanning is the only place the loop may
    /// allocate heavily; it is the caller's choice.
    pub fn run_replanning<F>(&self, replan: F) -> SimResult
    where
        F: FnMut(&C, &[Obstacle], f64) -> Option<C>,
    {
        self.run_impl(replan, Trajectory::default(), None)
    }

    /// [`Simulator::run`] recording into `buffer`'s storage: the buffer is cleared and its
    /// columns reused (grown only if too small), so repeated runs (sweeps, benchmarks) skip
    /// the allocation and the first-touch page faults of a fresh multi-megabyte trajectory
    /// (20 s at 1 kHz is 20 001 rows, about 3.7 MB). Pass the previous result's
    /// `trajectory` back in. Same results as [`Simulator::run`], bit for bit.
    pub fn run_reusing(&self, buffer: Trajectory) -> SimResult {
        self.run_impl(|_, _, _| None, buffer, None)
    }

    /// The loop; with `cancel`, the flag is read every [`cancel_poll_ticks`] ticks and a
    /// set flag ends the run there (the partial result is the caller's to drop).
    pub(crate) fn run_impl<F>(
        &self,
        mut replan: F,
        mut buffer: Trajectory,
        cancel: Option<&AtomicBool>,
    ) -> SimResult
    where
        F: FnMut(&C, &[Obstacle], f64) -> Option<C>,
    {
        let cfg = self.config;
        let replan_ticks = cfg
            .replan_period
            .map(|p| ((p * cfg.control_rate).round() as usize).max(1));
        let mut replanned: Option<C> = None;
        let dt = cfg.dt();
        let n_ticks = cfg.ticks();
        let substeps = cfg.substeps as usize;
        let poll = cancel_poll_ticks(substeps);
        let h = dt / substeps as f64;
        let radius = self.arm.radius();
        let settle_ticks = (cfg.settle_time * cfg.control_rate).round() as usize;
        let stall_ticks = ((cfg.stall_time * cfg.control_rate).round() as usize).max(1);
        let obstacle_speed = max_obstacle_speed(&self.obstacles);

        buffer.clear();
        let trajectory = if cfg.record {
            buffer.reserve(n_ticks + 1);
            buffer
        } else {
            Trajectory::default()
        };
        let mut rec = Recorder {
            acc: MetricsAccumulator::new(cfg.near_distance),
            trajectory,
            record: cfg.record,
        };
        let mut contacts = ContactTracker::new(&cfg, radius);
        let mut shaper = TorqueShaper::new(&self.limits.torque, dt);

        let mut state = self.start;
        let mut memory = C::State::default();
        let mut safety_memory = SafetyState::default();
        let mut deferred = self.safety.as_ref().and_then(EvaluationTask::of);
        let mut cur = self.pose_at(0.0, state);
        let mut settle_start: Option<usize> = None;
        let mut stall_start: Option<usize> = None;
        let mut stalled_at: Option<f64> = None;

        let ending = 'run: {
            // A start inside an obstacle (or folded) is reported at t = 0.
            let first = (&self.controller, memory);
            let start = self.contact_stop(first, &cur, None, &mut contacts, &mut rec);
            if let Some(reason) = start {
                break 'run Ending::at(reason);
            }
            let mut k = 0usize;
            loop {
                let t = k as f64 * dt;
                debug_assert!(cur.t.to_bits() == t.to_bits() && cur.state == state);
                if replan_ticks.is_some_and(|n| k > 0 && k % n == 0) {
                    let current = replanned.as_ref().unwrap_or(&self.controller);
                    if let Some(c) = replan(current, &self.obstacles, t) {
                        replanned = Some(c);
                    }
                }
                let ctl = replanned.as_ref().unwrap_or(&self.controller);
                let out = self.control(ctl, &mut memory, &cur);
                let now = (ctl, memory); // a contact row's observation uses a copy
                let tau = shaper.apply(out.tau, &self.arm);
                let (tau, safety) = self.safe(&mut safety_memory, deferred.as_mut(), &cur, tau);
                if !(tau.x.is_finite() && tau.y.is_finite()) {
                    // Not recorded: every returned row and the final state stay finite.
                    break 'run Ending::at(StopReason::Diverged { time: t });
                }
                rec.row(&self.sample(&cur, &out.observation, (out.tau, tau)));

                let error = (self.goal - state.q).amax();
                let speed = state.qdot.amax();
                if error <= cfg.goal_tolerance && speed <= cfg.settle_speed {
                    settle_start.get_or_insert(k);
                } else {
                    settle_start = None;
                }
                if error > cfg.goal_tolerance && speed < cfg.stall_speed {
                    stall_start.get_or_insert(k);
                } else {
                    stall_start = None;
                }
                let settled_since = settle_start
                    .filter(|&s| k - s >= settle_ticks)
                    .map(|s| s as f64 * dt);
                if let (Some(since), true) = (settled_since, cfg.stop_on_settle) {
                    break 'run Ending {
                        reason: StopReason::GoalReached {
                            time: t,
                            time_to_goal: since,
                        },
                        settled_since,
                    };
                }
                if stall_start.is_some_and(|s| k - s >= stall_ticks) {
                    stalled_at.get_or_insert(t);
                    if cfg.stop_on_stall {
                        break 'run Ending::at(StopReason::Stalled { time: t, error });
                    }
                }
                if cancel.is_some_and(|c| k % poll == 0 && c.load(Ordering::Relaxed)) {
                    break 'run Ending::at(StopReason::TimeLimit { time: t });
                }
                if k >= n_ticks {
                    break 'run Ending {
                        reason: StopReason::TimeLimit { time: t },
                        settled_since,
                    };
                }
                rec.acc.observe_torque(tau.into());
                if let Some(report) = &safety {
                    rec.acc.observe_safety(report);
                }

                for j in 0..substeps {
                    let t0 = t + j as f64 * h;
                    let t1 = if j + 1 == substeps {
                        (k + 1) as f64 * dt
                    } else {
                        t + (j + 1) as f64 * h
                    };
                    let prev = state;
                    let next = self.plant_step(&prev, tau, h);
                    if !next.is_finite() {
                        // The run ends on the last finite state (the final state and every
                        // row stay finite); the stop reason says when it blew up.
                        break 'run Ending::at(StopReason::Diverged { time: t1 });
                    }
                    // Intermediate checks when the substep is long compared to the radius;
                    // beyond what MAX_SWEEP_CHECKS can follow the run stops unverified.
                    let travel = travel_bound(self.arm.lengths(), &prev, &next, h, obstacle_speed);
                    let Some(n) = sweep_checks(travel, radius) else {
                        break 'run Ending::at(StopReason::TooFast { time: t0, travel });
                    };
                    state = next;
                    for i in 1..n {
                        let f = i as f64 / n as f64;
                        let si = ArmState::new(
                            prev.q + (state.q - prev.q) * f,
                            prev.qdot + (state.qdot - prev.qdot) * f,
                        );
                        let pose = self.pose_at(t0 + f * (t1 - t0), si);
                        let hit = self.contact_stop(now, &pose, Some(tau), &mut contacts, &mut rec);
                        if let Some(reason) = hit {
                            state = si;
                            break 'run Ending::at(reason);
                        }
                    }
                    self.move_to(&mut cur, t1, state);
                    let hit = self.contact_stop(now, &cur, Some(tau), &mut contacts, &mut rec);
                    if let Some(reason) = hit {
                        break 'run Ending::at(reason);
                    }
                }
                k += 1;
            }
        };

        // NaN ("not defined", None in Python) rather than an overflowed inf.
        let final_error = Some((self.goal - state.q).amax())
            .filter(|e| e.is_finite())
            .unwrap_or(f64::NAN);
        let metrics = rec.acc.finish(
            ending.reason,
            ending.settled_since,
            stalled_at,
            final_error,
            contacts.into_events(),
        );
        SimResult {
            metrics,
            trajectory: rec.trajectory,
            final_state: state,
            controller: self.controller.name(),
        }
    }
}
