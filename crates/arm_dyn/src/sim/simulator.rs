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
//!    ([`TwoLinkArm::saturate`]). The result is held over the tick (zero-order hold).
//! 3. **Record** the row (state, torques, errors, observation, tip, clearances,
//!    potential, Lyapunov function) and update the streaming [`Metrics`].
//! 4. **Stop checks** on the state at `t_k`: settled at the goal, stalled, time limit.
//! 5. **Integrate** `substeps` plant steps of `h = dt / substeps` with the chosen
//!    [`crate::integrate::Scheme`] (RK4 by default), with the optional `q2` stop ([`crate::model::joint_limit::JointLimit`]) inside the
//!    dynamics or as a projection. After every substep: divergence (non-finite state),
//!    then contacts with the obstacles posed at that substep's time (penetration of a link
//!    capsule) and self-collision ([`crate::geometry::self_collision`]).
//!
//! Contacts are never passed through silently: when a point of the arm or an obstacle can
//! move more than one capsule radius within a substep (bound: `h (|q1dot| (l1 + l2) +
//! |q2dot| l2 + v_max)`, joint speeds the larger of the two end states, `v_max` the
//! largest speed any obstacle's motion ever reaches), the substep is
//! also checked at evenly spaced intermediate instants (linear interpolation of the
//! state), at most [`MAX_SWEEP_CHECKS`] of them, so that every check is less than a
//! radius apart. At the default 1 ms step this only triggers above about 28 rad/s or
//! 50 m/s.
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
//! * **diverged**: a non-finite state or commanded torque;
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

use crate::control::{ControlInput, ControlOutput, Controller, Observation};
use crate::error::{finite, ArmError};
use crate::geometry::distance::point_obstacle;
use crate::geometry::motion::Motion;
use crate::geometry::obstacle::Obstacle;
use crate::geometry::proximity::{self, Proximity};
use crate::geometry::self_collision::{self_separation, DEFAULT_EXCLUSION_RADII};
use crate::integrate::Integrator;
use crate::model::arm::TwoLinkArm;
use crate::model::joint_limit::StopModel;
use crate::model::kinematics::Link;
use crate::model::state::{ArmState, Point, Vec2};
use crate::model::trig::Trig;
use crate::sim::config::{Limits, SimConfig, MAX_SWEEP_CHECKS};
use crate::sim::metrics::{Metrics, MetricsAccumulator};
use crate::sim::outcome::{CollisionEvent, Contact, StopReason};
use crate::sim::torque_shaping::TorqueShaper;
use crate::sim::trajectory::{Sample, Trajectory};

/// The outcome of [`Simulator::run`].
#[derive(Clone, Debug, PartialEq)]
pub struct SimResult {
    /// The metrics (always computed).
    pub metrics: Metrics,
    /// The recorded rows (empty when recording is off).
    pub trajectory: Trajectory,
    /// The state when the run stopped.
    pub final_state: ArmState,
    /// The controller's name ([`Controller::name`]).
    pub controller: &'static str,
}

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
}

/// Open contact episodes and the list of all of them.
struct ContactTracker {
    events: Vec<CollisionEvent>,
    open: [Option<(usize, usize)>; 2],
    self_open: Option<usize>,
}

impl ContactTracker {
    fn new() -> Self {
        Self {
            events: Vec::new(),
            open: [None; 2],
            self_open: None,
        }
    }

    fn close(&mut self, index: usize, t: f64) {
        self.events[index].end_time = Some(t);
    }

    fn open_event(&mut self, t: f64, contact: Contact, depth: f64) -> usize {
        self.events.push(CollisionEvent {
            time: t,
            contact,
            depth,
            max_depth: depth,
            end_time: None,
        });
        self.events.len() - 1
    }

    /// Updates the episodes at time `t`; returns the stop reason of the first new contact.
    fn update(&mut self, t: f64, truth: &Proximity, self_sep: f64) -> Option<StopReason> {
        let mut first = None;
        for (i, link) in Link::ALL.iter().enumerate() {
            let overlap = truth.links[i]
                .filter(|lp| lp.separation.penetration > 0.0)
                .map(|lp| (lp.obstacle, lp.separation.penetration));
            match (overlap, self.open[i]) {
                (Some((o, depth)), Some((open_o, idx))) if o == open_o => {
                    let e = &mut self.events[idx];
                    e.max_depth = e.max_depth.max(depth);
                }
                (Some((o, depth)), current) => {
                    if let Some((_, idx)) = current {
                        self.close(idx, t);
                    }
                    let contact = Contact::Obstacle {
                        link: *link,
                        obstacle: o,
                    };
                    let idx = self.open_event(t, contact, depth);
                    self.open[i] = Some((o, idx));
                    first.get_or_insert(StopReason::Collision {
                        time: t,
                        link: *link,
                        obstacle: o,
                        depth,
                    });
                }
                (None, Some((_, idx))) => {
                    self.close(idx, t);
                    self.open[i] = None;
                }
                (None, None) => {}
            }
        }
        if self_sep < 0.0 {
            let depth = -self_sep;
            match self.self_open {
                Some(idx) => {
                    let e = &mut self.events[idx];
                    e.max_depth = e.max_depth.max(depth);
                }
                None => {
                    self.self_open = Some(self.open_event(t, Contact::SelfCollision, depth));
                    first.get_or_insert(StopReason::SelfCollision { time: t, depth });
                }
            }
        } else if let Some(idx) = self.self_open.take() {
            self.close(idx, t);
        }
        first
    }
}

/// Where a run's loop ended.
struct Ending {
    reason: StopReason,
    settled_since: Option<f64>,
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

    fn self_sep(&self, segments: &[(Point, Point); 2], exclusion: f64) -> f64 {
        if !self.config.detect_self_collision {
            return f64::INFINITY;
        }
        // Cheap exit: with |q2| <= 90 deg the nearest point of link 1 to any point of link 2
        // is the elbow, so nothing beyond an exclusion longer than 2 r can overlap.
        let (base, elbow) = segments[0];
        let tip = segments[1].1;
        let r = self.arm.radius();
        if exclusion > 2.0 * r && (elbow - base).dot(&(tip - elbow)) >= 0.0 {
            return f64::INFINITY;
        }
        self_separation(segments, r, exclusion)
    }

    /// One row from the state at `t`, the sensed truth, the controller's observation and
    /// the (commanded, applied) torques.
    fn sample(
        &self,
        t: f64,
        state: &ArmState,
        segments: &[(Point, Point); 2],
        truth: &Proximity,
        observation: &Observation,
        (tau_command, tau): (Vec2, Vec2),
    ) -> Sample {
        let tip = segments[1].1;
        let tip_clearance = self.tip_clearance(tip, truth.links[1].map(|l| l.obstacle), t);
        let link_clearance = truth
            .links
            .map(|l| l.map_or(f64::INFINITY, |l| l.separation.distance));
        let potential = observation.potential.unwrap_or(f64::NAN);
        let lyapunov = if potential.is_nan() {
            f64::NAN
        } else {
            potential + self.arm.kinetic_energy(state.q, state.qdot)
        };
        // Tip velocity J(q) qdot from the link geometry (no trigonometry): column i of J
        // is rot90(tip - joint_i).
        let (base, elbow) = segments[0];
        let (r1, r2) = (tip - base, tip - elbow);
        let v = Vec2::new(
            -r1.y * state.qdot.x - r2.y * state.qdot.y,
            r1.x * state.qdot.x + r2.x * state.qdot.y,
        );
        let e = self.goal - state.q;
        Sample {
            t,
            q: state.q.into(),
            qdot: state.qdot.into(),
            tau: tau.into(),
            tau_command: tau_command.into(),
            e: e.into(),
            observed_e: observation.e.into(),
            observed_d: observation.d,
            tip: [tip.x, tip.y],
            tip_speed: (v.x * v.x + v.y * v.y).sqrt(),
            tip_clearance,
            link_clearance,
            potential,
            lyapunov,
        }
    }

    /// The end effector's distance (m) to the nearest obstacle at `t`, 0 inside one,
    /// `INFINITY` without obstacles; the same value as [`proximity::nearest_to_point`].
    /// The obstacle nearest to link 2 (`hint`) is measured first, and any other obstacle
    /// whose centre is farther than the best distance plus its bounding radius is skipped
    /// without an exact query.
    fn tip_clearance(&self, tip: Point, hint: Option<usize>, t: f64) -> f64 {
        let exact = |o: &Obstacle| point_obstacle(tip, o, t).distance;
        let mut best = hint.map_or(f64::INFINITY, |i| exact(&self.obstacles[i]));
        for (i, o) in self.obstacles.iter().enumerate() {
            if Some(i) == hint {
                continue;
            }
            let bound = (tip - o.position_at(t)).norm() - o.bounding_radius();
            if bound < best {
                best = best.min(exact(o));
            }
        }
        best
    }

    /// The row of a non-finite state: no geometric query is made on it.
    fn diverged_sample(&self, t: f64, state: &ArmState, tau: Vec2) -> Sample {
        let tip = self.arm.tip(state.q);
        let e = self.goal - state.q;
        Sample {
            t,
            q: state.q.into(),
            qdot: state.qdot.into(),
            tau: tau.into(),
            tau_command: tau.into(),
            e: e.into(),
            observed_e: e.into(),
            observed_d: [f64::INFINITY; 2],
            tip: [tip.x, tip.y],
            tip_speed: f64::NAN,
            tip_clearance: f64::NAN,
            link_clearance: [f64::NAN; 2],
            potential: f64::NAN,
            lyapunov: f64::NAN,
        }
    }

    fn control(
        &self,
        controller: &C,
        t: f64,
        state: ArmState,
        trig: Trig,
        segments: [(Point, Point); 2],
        truth: &Proximity,
    ) -> ControlOutput {
        let sensed = self.sensed(truth);
        controller.torque(&ControlInput {
            t,
            state,
            goal: self.goal,
            trig,
            segments,
            proximity: &sensed,
        })
    }

    /// Bound (m) on how far any point of the arm moves relative to any obstacle within a
    /// substep of `h` seconds from state `a` to state `b` (joint speeds: the larger of the
    /// two ends), obstacles moving at most `obstacle_speed` (m/s).
    fn travel_bound(&self, a: &ArmState, b: &ArmState, h: f64, obstacle_speed: f64) -> f64 {
        let [l1, l2] = self.arm.lengths();
        let w1 = a.qdot.x.abs().max(b.qdot.x.abs());
        let w2 = a.qdot.y.abs().max(b.qdot.y.abs());
        (w1 * (l1 + l2) + w2 * l2 + obstacle_speed) * h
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
    /// SPEC.md section 4). The recorded potential and Lyapunov function are the current
    /// controller's, so they jump at a replan. Replanning is the only place the loop may
    /// allocate heavily; it is the caller's choice.
    pub fn run_replanning<F>(&self, replan: F) -> SimResult
    where
        F: FnMut(&C, &[Obstacle], f64) -> Option<C>,
    {
        self.run_impl(replan, Trajectory::default())
    }

    /// [`Simulator::run`] recording into `buffer`'s storage: the buffer is cleared and its
    /// columns reused (grown only if too small), so repeated runs (sweeps, benchmarks) skip
    /// the allocation and the first-touch page faults of a fresh multi-megabyte trajectory
    /// (20 s at 1 kHz is 20 001 rows, about 3.7 MB). Pass the previous result's
    /// `trajectory` back in. Same results as [`Simulator::run`], bit for bit.
    pub fn run_reusing(&self, buffer: Trajectory) -> SimResult {
        self.run_impl(|_, _, _| None, buffer)
    }

    fn run_impl<F>(&self, mut replan: F, mut buffer: Trajectory) -> SimResult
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
        let h = dt / substeps as f64;
        let radius = self.arm.radius();
        let exclusion = cfg
            .self_collision_exclusion
            .unwrap_or(DEFAULT_EXCLUSION_RADII * radius);
        let settle_ticks = (cfg.settle_time * cfg.control_rate).round() as usize;
        let stall_ticks = ((cfg.stall_time * cfg.control_rate).round() as usize).max(1);
        let obstacle_speed = self
            .obstacles
            .iter()
            .map(|o| max_speed(o.motion()))
            .fold(0.0, f64::max);

        buffer.clear();
        let mut trajectory = if cfg.record {
            buffer.reserve(n_ticks + 1);
            buffer
        } else {
            Trajectory::default()
        };
        let mut acc = MetricsAccumulator::new(cfg.near_distance);
        let mut contacts = ContactTracker::new();
        let mut shaper = TorqueShaper::new(&self.limits.torque, dt);

        let mut state = self.start;
        let mut trig = Trig::new(state.q);
        let mut segments = self.arm.link_segments_at(&trig);
        let mut truth = self.sense_all(&segments, 0.0);
        let mut settle_start: Option<usize> = None;
        let mut stall_start: Option<usize> = None;
        let mut stalled_at: Option<f64> = None;

        let record = |s: &Sample, acc: &mut MetricsAccumulator, traj: &mut Trajectory| {
            acc.observe(s);
            if cfg.record {
                traj.push(s);
            }
        };

        // A start inside an obstacle (or folded) is reported at t = 0.
        acc.observe_clearance(truth.links.iter().fold(f64::INFINITY, |m, l| {
            m.min(l.map_or(f64::INFINITY, |l| l.separation.distance))
        }));
        let initial_contact = contacts.update(0.0, &truth, self.self_sep(&segments, exclusion));

        let ending = 'run: {
            if let (Some(reason), true) = (initial_contact, cfg.stop_on_collision) {
                let ctl = &self.controller;
                let out = self.control(ctl, 0.0, state, trig, segments, &truth);
                let s = self.sample(
                    0.0,
                    &state,
                    &segments,
                    &truth,
                    &out.observation,
                    (out.tau, out.tau),
                );
                record(&s, &mut acc, &mut trajectory);
                break 'run Ending {
                    reason,
                    settled_since: None,
                };
            }
            let mut k = 0usize;
            loop {
                let t = k as f64 * dt;
                if replan_ticks.is_some_and(|n| k > 0 && k % n == 0) {
                    let current = replanned.as_ref().unwrap_or(&self.controller);
                    if let Some(c) = replan(current, &self.obstacles, t) {
                        replanned = Some(c);
                    }
                }
                let ctl = replanned.as_ref().unwrap_or(&self.controller);
                let out = self.control(ctl, t, state, trig, segments, &truth);
                let tau = shaper.apply(out.tau, &self.arm);
                let s = self.sample(
                    t,
                    &state,
                    &segments,
                    &truth,
                    &out.observation,
                    (out.tau, tau),
                );
                record(&s, &mut acc, &mut trajectory);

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
                if !(tau.x.is_finite() && tau.y.is_finite()) {
                    break 'run Ending {
                        reason: StopReason::Diverged { time: t },
                        settled_since: None,
                    };
                }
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
                        break 'run Ending {
                            reason: StopReason::Stalled { time: t, error },
                            settled_since: None,
                        };
                    }
                }
                if k >= n_ticks {
                    break 'run Ending {
                        reason: StopReason::TimeLimit { time: t },
                        settled_since,
                    };
                }
                acc.observe_torque(tau.into());

                for j in 0..substeps {
                    let t0 = t + j as f64 * h;
                    let t1 = if j + 1 == substeps {
                        (k + 1) as f64 * dt
                    } else {
                        t + (j + 1) as f64 * h
                    };
                    let prev = state;
                    state = self.plant_step(&prev, tau, h);
                    if !state.is_finite() {
                        // Recorded (the blow-up is worth seeing) but kept out of the metrics.
                        if cfg.record {
                            trajectory.push(&self.diverged_sample(t1, &state, tau));
                        }
                        break 'run Ending {
                            reason: StopReason::Diverged { time: t1 },
                            settled_since: None,
                        };
                    }
                    // Intermediate checks when the substep is long compared to the radius.
                    let travel = self.travel_bound(&prev, &state, h, obstacle_speed);
                    if travel > radius {
                        let n = ((travel / radius).ceil() as usize).min(MAX_SWEEP_CHECKS);
                        for i in 1..n {
                            let f = i as f64 / n as f64;
                            let ti = t0 + f * (t1 - t0);
                            let si = ArmState::new(
                                prev.q + (state.q - prev.q) * f,
                                prev.qdot + (state.qdot - prev.qdot) * f,
                            );
                            let trig_i = Trig::new(si.q);
                            let seg_i = self.arm.link_segments_at(&trig_i);
                            let truth_i = self.sense_all(&seg_i, ti);
                            acc.observe_clearance(min_gap(&truth_i));
                            let hit =
                                contacts.update(ti, &truth_i, self.self_sep(&seg_i, exclusion));
                            if let (Some(reason), true) = (hit, cfg.stop_on_collision) {
                                state = si;
                                let out = self.control(ctl, ti, si, trig_i, seg_i, &truth_i);
                                let s = self.sample(
                                    ti,
                                    &si,
                                    &seg_i,
                                    &truth_i,
                                    &out.observation,
                                    (tau, tau),
                                );
                                record(&s, &mut acc, &mut trajectory);
                                break 'run Ending {
                                    reason,
                                    settled_since: None,
                                };
                            }
                        }
                    }
                    trig = Trig::new(state.q);
                    segments = self.arm.link_segments_at(&trig);
                    truth = self.sense_all(&segments, t1);
                    acc.observe_clearance(min_gap(&truth));
                    let hit = contacts.update(t1, &truth, self.self_sep(&segments, exclusion));
                    if let (Some(reason), true) = (hit, cfg.stop_on_collision) {
                        let out = self.control(ctl, t1, state, trig, segments, &truth);
                        let s = self.sample(
                            t1,
                            &state,
                            &segments,
                            &truth,
                            &out.observation,
                            (tau, tau),
                        );
                        record(&s, &mut acc, &mut trajectory);
                        break 'run Ending {
                            reason,
                            settled_since: None,
                        };
                    }
                }
                k += 1;
            }
        };

        let final_error = (self.goal - state.q).amax();
        let metrics = acc.finish(
            ending.reason,
            ending.settled_since,
            stalled_at,
            final_error,
            contacts.events,
        );
        SimResult {
            metrics,
            trajectory,
            final_state: state,
            controller: self.controller.name(),
        }
    }
}

/// The largest speed (m/s) an obstacle ever has under `motion`: 0, `|v|`, `radius |w|`,
/// or the fastest waypoint segment.
fn max_speed(motion: &Motion) -> f64 {
    match motion {
        Motion::Static => 0.0,
        Motion::ConstantVelocity { velocity } => velocity.norm(),
        Motion::Circular {
            radius,
            angular_velocity,
            ..
        } => radius * angular_velocity.abs(),
        Motion::Waypoints { times, points } => times
            .windows(2)
            .zip(points.windows(2))
            .map(|(t, p)| (p[1] - p[0]).norm() / (t[1] - t[0]))
            .fold(0.0, f64::max),
    }
}

/// The smaller of the two links' gaps (m), `INFINITY` without obstacles.
#[inline]
fn min_gap(p: &Proximity) -> f64 {
    p.links.iter().fold(f64::INFINITY, |m, l| {
        m.min(l.map_or(f64::INFINITY, |l| l.separation.distance))
    })
}
