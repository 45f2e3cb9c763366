//! A safety filter around any controller: an exponential control barrier function (CBF)
//! per sensed link-obstacle pair, and optionally on joint 2's range, enforced each tick as
//! the smallest change of the nominal torque within the torque limits.
//!
//! # Barriers (per tick, from this tick's sensing and the filter's own history)
//!
//! For every link `i` and every obstacle `j` within the sensing range (not only the
//! nearest: an escape from one obstacle must not run into another): `p` the closest point
//! on the link's axis, `n` the unit normal from the link toward the obstacle, `s_ij` the
//! capsule's signed clearance (m, [`crate::geometry::separation::Separation::signed_distance`]):
//!
//! ```text
//! h_ij   = s_ij - margin                                         barrier (m)
//! g_ij   = J_p(q)^T n,  g_k = cross(p - joint_k, n)              (m per rad; 0 for k = 2 on link 1)
//! h_ij'  = -r_ij      (closing speed of the pair's sensed history: backward difference of
//!                      s_ij, low-pass T_r; -g . qdot, i.e. obstacle at rest, until it exists)
//! h_ij'' = -g . qddot - n . a_drift,   qddot = M^-1 tau + qddot_0,   qddot_0 = M^-1 (-C qdot - G - F qdot)
//! a_drift = qdot_1 rot90(p') [+ qdot_2 rot90(p' - e')]           centripetal part of p'' (m/s^2)
//! ```
//!
//! (`p' = J_p qdot`, `e'` the elbow's velocity, `rot90(x, y) = (-y, x)`.) Where `p` lies
//! inside the link's axis, `n` turns with the link at `omega` (`qdot_1`, or `qdot_1 + qdot_2`
//! for link 2), which adds `-omega^2 (o - p) . n - 2 omega rot90(n) . p'` to `h''` (`o` the
//! obstacle's closest point; its velocity is unknown and taken as 0 there); at an end of the
//! axis `n` turns with the relative motion, which only adds a non-negative term, left out.
//! The sliding of `p` and the obstacle's acceleration are neglected; the obstacle's velocity
//! enters through the sensed `h'`. The exponential CBF condition of relative degree
//! two,
//!
//! ```text
//! h'' + k1 h' + k0 h >= 0        (k0 1/s^2, k1 1/s; poles of s^2 + k1 s + k0 in the left half-plane)
//! ```
//!
//! is linear in the torque: `a . tau >= c` with `a = -M^-1 g` and
//! `c = g . qddot_0 + n . a_drift - k1 h' - k0 h` (m/s^2). The [`MAX_OBSTACLE_ROWS`] pairs
//! with the smallest `h` make rows. With `joint_range` and a q2 range `[lo, hi]`, the bound
//! q2 is nearer to adds the exact barrier `h_q = hi - margin_q - q2` (or
//! `q2 - lo - margin_q`), rad, `h_q' = -/+ qdot_2`, `h_q'' = -/+ qddot_2`: the arm never
//! drives itself into its stop (nor folds link 2 onto link 1, which lies beyond it).
//!
//! # Swept barriers of moving obstacles (`sweep_time`)
//!
//! With `sweep_time = T_s > 0` a tracked obstacle's velocity is sensed as the backward
//! difference of its sensed position, `v = (x(k) - x(k-1)) / dt` (zero for a static one),
//! and the pair's `s_ij` becomes the smallest signed clearance of the link to the obstacle
//! posed along its next `T_s` seconds, at `x + v T_s m / SWEEP_SAMPLES`, `m = 0 ..
//! SWEEP_SAMPLES` ([`SWEEP_SAMPLES`] = 4), with that pose's closest points and normal in
//! the row. The barrier is then the clearance to the region the obstacle sweeps: a link
//! standing in a mover's path is pushed out of the path (the nearest way out of the swept
//! region is across it), not along it ahead of the mover, which is where a plain distance
//! barrier slides it and where the mover keeps catching up (the fold corner,
//! docs/design.md section 8). Everything else (the history of `s`, `h''`) is unchanged.
//! Cost per pair with a moving obstacle: `SWEEP_SAMPLES` more signed distances (closed
//! form for disks and boxes, the nearest pose's whole separation once; parry's whole
//! separation at every pose for polygons). Behind the robust preset `T_s` is
//! [`ROBUST_SWEEP_TIME`] (5.6 ms, the tuned set's) unless `[safety]` sets it.
//!
//! The history ([`SafetyState`]) is kept for the first [`TRACKED`] obstacles (by index);
//! beyond them `h'` is the obstacle-at-rest value `-g . qdot`, which misses the obstacle's
//! own motion: list moving obstacles first.
//!
//! # The per-tick problem
//!
//! `min |tau - tau_nom|^2` subject to the rows above and the arm's torque limits
//! ([`projection::project`]: exact enumeration of the active sets of size <= 2, no heap).
//! When the rows cannot all hold within the limits the tick is reported infeasible and the
//! obstacles come first: the projection onto the obstacle rows alone if they can hold (the
//! joint has its own stop), else the torque that minimises the worst obstacle-row
//! shortfall.
//!
//! # Settings ([`SafetyConfig`], the `[safety]` table of a scenario)
//!
//! (Evasion's keys, `evasion_horizon`, `evasion_search`, `return_clearance`,
//! `return_search` and `evaluation_delay`: [`config::SafetyConfig`] and [`evasion`]; the
//! task that evaluates out of the tick with `evaluation_delay`: [`evaluation_task`].)
//! `enabled`, `k0`, `k1`, `margin` (m), `joint_range` (bool), `joint_margin` (rad),
//! `rate_smoothing` (s, `T_r` of the closing-speed estimate). Defaults: `k1 = 12` 1/s,
//! `k0 = 36` 1/s^2 (a double pole at -6 1/s: an approach at 0.4 m/s is answered from about
//! 0.13 m on), `margin = 0.02` m, `joint_range = true`, `joint_margin = 0.05` rad,
//! `rate_smoothing = 0`, `sweep_time` (s, below; absent = 0), `torque_bound = [500, 200]` N m (the projection's box for an arm
//! without torque limits, widened to hold the nominal torque). The q2 range is the scenario's `[limits.q2]`, or
//! [`DEFAULT_Q2_RANGE`] without one (inside the geometric fold of link 2 onto link 1,
//! about 2.8 rad for the paper's arm).
//! Behind the robust preset the absent keys take the preset's values instead
//! ([`SafetyConfig::with_robust_defaults`]): `k0 = 199.1` 1/s^2, `k1 = 6.190` 1/s (complex
//! poles `-3.09 +- 13.8i` 1/s: `h` may dip into the margin), `margin = 0.0472` m,
//! `sweep_time` [`ROBUST_SWEEP_TIME`] (5.6 ms), with evasion's space-time searches on.
//!
//! Cost: one `M^-1`, one forward dynamics at zero torque, `2 n` capsule-obstacle
//! separations for `n` obstacles (a pair whose bounding circle is beyond the sensing range
//! at every pose it is taken at costs one point-segment distance instead; a pair sensed at
//! the last tick goes straight to its separations), the rows; when
//! the nominal torque already satisfies every row (most ticks) the projection ends after
//! one check. No allocation. [`crate::control::filtered::Filtered::tick`] also takes the
//! controller's sensing from these separations.

pub mod config;
pub mod evaluation_task;
pub mod evasion;
pub mod projection;
pub mod space_time;
pub mod state;

/// The q2 range (rad) of the joint barrier when a scenario has no `[limits.q2]`: the
/// suite's realistic elbow range, below the angle (about 2.8 rad for the paper's arm) where
/// link 2's capsule meets link 1's.
pub const DEFAULT_Q2_RANGE: [f64; 2] = [-2.6, 2.6];

use crate::control::ControlInput;
use crate::error::{finite, ArmError};
use crate::geometry::distance::{lower_bound, nearest_on_sweep, separation_prepared, Prepared};
use crate::geometry::math::cross;
use crate::geometry::obstacle::Obstacle;
use crate::geometry::proximity::{LinkProximity, Proximity};
use crate::model::arm::TwoLinkArm;
use crate::model::state::{ArmState, Vec2};
use crate::Trig;
pub use config::{
    SafetyConfig, DEFAULT_K0, DEFAULT_K1, DEFAULT_MARGIN, ROBUST_K0, ROBUST_K1, ROBUST_MARGIN,
    ROBUST_SWEEP_TIME,
};
pub use projection::{project, HalfPlane, Projection, MAX_BARRIERS, MAX_OBSTACLE_ROWS};
pub use state::{SafetyState, TRACKED};

/// Slack (m) of the sensing-range cull: a pair is skipped only when its lower bound
/// exceeds the range by more than any rounding of the separation could.
const CULL_SLACK: f64 = 1e-9;

/// Poses along a swept obstacle's path besides its current one (`sweep_time`).
pub const SWEEP_SAMPLES: usize = 4;

/// What the filter did in one tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SafetyReport {
    /// The torque was changed.
    pub active: bool,
    /// The rows could not all hold within the torque limits.
    pub infeasible: bool,
    /// Smallest link-obstacle barrier value `h_i` (m) this tick; `INFINITY` when nothing
    /// is sensed.
    pub barrier_min: f64,
    /// Evasion replaced the nominal torque ([`evasion`]).
    pub evading: bool,
}

/// The filter: settings, the arm model (M, C, G, friction, torque limits) and joint 2's
/// range, all fixed; per-run memory in [`SafetyState`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SafetyFilter {
    arm: TwoLinkArm,
    config: SafetyConfig,
    q2_range: Option<[f64; 2]>,
}

impl SafetyFilter {
    /// A filter for `arm` with validated `config`; `q2_range` (rad, `[lo, hi]`, finite,
    /// `lo < hi`) is the joint's range, used when `config.joint_range`.
    pub fn new(
        arm: TwoLinkArm,
        config: SafetyConfig,
        q2_range: Option<[f64; 2]>,
    ) -> Result<Self, ArmError> {
        config.validate()?;
        if let Some([lo, hi]) = q2_range {
            finite("q2.min", lo)?;
            finite("q2.max", hi)?;
            if hi <= lo {
                return Err(ArmError::OutOfRange {
                    name: "q2.max",
                    value: hi,
                    expected: "> q2.min",
                });
            }
        }
        // The values in effect, so that `config()` shows them.
        let config = config.with_values_in_effect();
        Ok(Self {
            arm,
            config,
            q2_range,
        })
    }

    /// Whether evasion's evaluations are left to the caller (`evaluation_delay` set,
    /// [`SafetyConfig::evaluation_delay`]; also with evasion off, when an evaluation
    /// answers `None`).
    pub fn defers_evaluations(&self) -> bool {
        self.config.evaluation_delay.is_some()
    }

    /// Evasion's evaluation (evasion's module docs: the trigger, the searches, return) of
    /// the filter's arm at `state` toward `goal` (rad) at time `t` (s), among `obstacles`
    /// within `sensing_range` (m), from `memory` as a tick at `t` left it (the obstacles'
    /// sensed velocities): the joint velocity (rad/s) to track until the next evaluation,
    /// or `None` for the nominal torque (also when evasion is off). Bit for bit the choice
    /// the tick at `t` makes in its own evaluation (a tick's evaluation reads only those
    /// velocities of the memory, which that tick's barriers have just written), when that
    /// tick posed this filter's arm (`Filtered::tick` poses the `arm` it is given: the same
    /// model there). A loop of its own copies the memory (`SafetyState` is `Copy`) for a
    /// task that evaluates while the ticks go on; [`evaluation_task::EvaluationTask`] keeps
    /// the schedule and the delivery (the simulator's). Cost: one
    /// evaluation (up to a few ms with the space-time searches); no allocation.
    pub fn evaluate(
        &self,
        memory: &SafetyState,
        state: ArmState,
        goal: Vec2,
        t: f64,
        obstacles: &[Obstacle],
        sensing_range: f64,
    ) -> Option<Vec2> {
        let unsensed = Proximity::default();
        let input = self.posed(state, goal, t, &unsensed);
        self.evasion()
            .evaluate(memory, &input, obstacles, sensing_range)
    }

    /// The settings (`k0`, `k1` and `margin` the values in effect).
    pub fn config(&self) -> &SafetyConfig {
        &self.config
    }

    /// What evasion reads of the filter.
    pub(crate) fn evasion(&self) -> evasion::Evasion<'_> {
        evasion::Evasion {
            arm: &self.arm,
            config: &self.config,
            q2_range: self.q2_range,
        }
    }

    /// The arm model (M, C, G, friction, torque limits, link geometry).
    pub fn arm(&self) -> &TwoLinkArm {
        &self.arm
    }

    /// Joint 2's range (rad, `[lo, hi]`) of the joint barrier, if any.
    pub fn q2_range(&self) -> Option<[f64; 2]> {
        self.q2_range
    }

    /// [`Self::filter`] for a state read from a plant: the filter's arm posed at `state.q`,
    /// toward `goal` (rad; evasion's progress term). For a loop outside the simulator, e.g.
    /// the Python `SafetyFilter`.
    #[allow(clippy::too_many_arguments)]
    pub fn filter_state(
        &self,
        memory: &mut SafetyState,
        state: ArmState,
        goal: Vec2,
        t: f64,
        obstacles: &[Obstacle],
        sensing_range: f64,
        tau: Vec2,
    ) -> (Vec2, SafetyReport) {
        let unsensed = Proximity::default();
        let input = self.posed(state, goal, t, &unsensed);
        self.filter(memory, &input, obstacles, sensing_range, tau)
    }

    /// The input of a tick at `t` (s) for a state read from a plant: the filter's arm
    /// posed at `state.q`, toward `goal` (rad), the controller's sensing `unsensed` (the
    /// filter senses for itself).
    fn posed<'a>(
        &self,
        state: ArmState,
        goal: Vec2,
        t: f64,
        unsensed: &'a Proximity,
    ) -> ControlInput<'a> {
        let trig = Trig::new(state.q);
        ControlInput {
            t,
            state,
            goal,
            trig,
            segments: self.arm.link_segments_at(&trig),
            proximity: unsensed,
        }
    }

    /// Whether the rows end with joint 2's range barrier.
    #[inline]
    fn joint_row(&self) -> bool {
        self.config.joint_range && self.q2_range.is_some()
    }

    /// The barrier rows `a . tau >= c` of this tick (module docs) over the `obstacles`
    /// posed at `input.t` whose gap is within `sensing_range` (m), and the smallest
    /// link-obstacle barrier value (m); updates the clearance history.
    pub fn barriers(
        &self,
        state: &mut SafetyState,
        input: &ControlInput<'_>,
        obstacles: &[Obstacle],
        sensing_range: f64,
    ) -> ([HalfPlane; MAX_BARRIERS], usize, f64) {
        let mut rows = [HalfPlane::NONE; MAX_BARRIERS];
        let mut unsensed = Proximity::default();
        let (n, barrier_min) = self.barriers_sensing::<false>(
            state,
            input,
            obstacles,
            sensing_range,
            &mut rows,
            &mut unsensed,
        );
        (rows, n, barrier_min)
    }

    /// [`Self::barriers`] written into `rows` (its first `n` entries; the rest untouched),
    /// returning `n` and the smallest barrier value, and, with `SENSE`, into `sensed` what
    /// [`crate::geometry::proximity::sense`] returns for `input.segments`, `obstacles` at
    /// `input.t` and `sensing_range`, bit for bit, from the same separations (the
    /// nearest sensed obstacle of each link by signed distance, the lower index on ties);
    /// `input.proximity` is not read. Without `SENSE` `sensed` is left as it is. Out
    /// parameters rather than a returned tuple: the caller's arrays are filled in place,
    /// not copied out.
    pub(crate) fn barriers_sensing<const SENSE: bool>(
        &self,
        state: &mut SafetyState,
        input: &ControlInput<'_>,
        obstacles: &[Obstacle],
        sensing_range: f64,
        rows: &mut [HalfPlane; MAX_BARRIERS],
        sensed: &mut Proximity,
    ) -> (usize, f64) {
        if SENSE {
            *sensed = Proximity::default();
        }
        // The nearest signed distance so far per link (`sense`'s rule; obstacles are
        // visited in index order, so a tie keeps the earlier one).
        let mut nearest = [f64::INFINITY; 2];
        let cfg = &self.config;
        let (k0, k1, margin) = (cfg.k0(), cfg.k1(), cfg.margin());
        let dt = input.t - state.t_last;
        let advanced = dt > 0.0 && dt.is_finite();
        state.t_last = input.t;
        let (q, qdot) = (input.state.q, input.state.qdot);
        // `input.trig` holds q's sines and cosines: no trigonometry here.
        let minv = self.arm.inverse_mass_matrix_at(&input.trig);
        let qddot0 = self
            .arm
            .forward_dynamics_at(&input.trig, qdot, Vec2::zeros());
        let (base, elbow) = input.segments[0];
        let rot = |v: Vec2| Vec2::new(-v.y, v.x);
        let elbow_vel = rot(elbow - base) * qdot.x;
        // The MAX_OBSTACLE_ROWS smallest barriers, kept sorted by h.
        let mut hs = [f64::INFINITY; MAX_OBSTACLE_ROWS];
        let mut n_rows = 0;
        let mut barrier_min = f64::INFINITY;
        // Each capsule's constants once, each obstacle posed once.
        let preps = Prepared::links(&input.segments, self.arm.radius());
        // Positions are kept only when the sweep or evasion is on (off, the tick does no
        // extra work); evasion is on by the rule its own evaluations use.
        let t_s = cfg.sweep_time.unwrap_or(0.0);
        let evading = self.evasion().horizon().is_some();
        for (j, obstacle) in obstacles.iter().enumerate() {
            let position = obstacle.position_at(input.t);
            // The sensed velocity (a backward difference of the sensed position), for the
            // swept barrier. The sweep keeps its own expression of the difference (its rows
            // are bit for bit those from before evasion).
            let mut sweep = Vec2::zeros();
            if j < TRACKED && (t_s > 0.0 || evading) {
                let last = state.position[j];
                state.position[j] = position;
                let known = advanced && last.x.is_finite() && last.y.is_finite();
                if known && t_s > 0.0 {
                    sweep = (position - last) * (t_s / dt);
                }
                if evading {
                    state.velocity[j] = if known {
                        (position - last) / dt
                    } else {
                        Vec2::zeros()
                    };
                }
            }
            // The cull's pose and reach (below).
            let (middle, reach) = if sweep == Vec2::zeros() {
                (position, sensing_range + CULL_SLACK)
            } else {
                (
                    position + sweep * 0.5,
                    sensing_range + CULL_SLACK + 0.5 * sweep.norm(),
                )
            };
            for (i, (segment, prep)) in input.segments.iter().zip(&preps).enumerate() {
                // A pair whose bounding circle is beyond the sensing range (by more than
                // rounding) at every pose it is taken at is neither sensed nor a row: one
                // point-segment distance instead of the separations. Swept, the poses lie
                // within half the sweep of its middle (the distance is 1-Lipschitz). The
                // cull only saves work (the separations below drop such a pair too), so a
                // pair sensed at the last tick, likely within range again, skips it.
                if !state.was_sensed(i, j) && lower_bound(prep, obstacle, middle) > reach {
                    state.lose(i, j);
                    continue;
                }
                let mut sep = separation_prepared(prep, obstacle, position);
                if SENSE {
                    let s = sep.signed_distance();
                    let gap = if s > 0.0 { s } else { 0.0 };
                    if gap <= sensing_range && s < nearest[i] {
                        nearest[i] = s;
                        sensed.links[i] = Some(LinkProximity {
                            obstacle: j,
                            separation: sep,
                        });
                    }
                }
                if sweep != Vec2::zeros() {
                    sep = nearest_on_sweep(prep, obstacle, position, sweep, SWEEP_SAMPLES, sep);
                }
                if matches!(
                    sep.distance.partial_cmp(&sensing_range),
                    None | Some(core::cmp::Ordering::Greater)
                ) {
                    state.lose(i, j);
                    continue;
                }
                let s = sep.signed_distance();
                let sensed_rate = state.update(i, j, s, dt, advanced, cfg.rate_smoothing);
                let h = s - margin;
                barrier_min = barrier_min.min(h);
                if n_rows == MAX_OBSTACLE_ROWS
                    && h.partial_cmp(&hs[n_rows - 1]) != Some(core::cmp::Ordering::Less)
                {
                    continue;
                }
                let (p, n) = (sep.point_on_link, sep.normal);
                let r1 = p - base;
                let (g, p_vel, drift, omega);
                if i == 0 {
                    g = Vec2::new(cross(r1, n), 0.0);
                    p_vel = rot(r1) * qdot.x;
                    drift = rot(p_vel) * qdot.x;
                    omega = qdot.x;
                } else {
                    g = Vec2::new(cross(r1, n), cross(p - elbow, n));
                    p_vel = rot(r1) * qdot.x + rot(p - elbow) * qdot.y;
                    drift = rot(p_vel) * qdot.x + rot(p_vel - elbow_vel) * qdot.y;
                    omega = qdot.x + qdot.y;
                }
                // Where p is inside the link's axis the normal turns with the link (rate
                // omega): n'' . (o - p) = -omega^2 |o - p| and 2 n' . (o' - p') with the
                // obstacle's o' unknown (taken as 0). At an end of the axis (the elbow, the
                // tip, the base) n turns with the relative motion instead, which adds
                // |v_t|^2 / |o - p| >= 0 to h'': left out, the row stays conservative.
                let inside = (p - segment.0).norm_squared() > 1e-18
                    && (p - segment.1).norm_squared() > 1e-18;
                let turning = if inside {
                    -omega * omega * (sep.point_on_obstacle - p).dot(&n)
                        - 2.0 * omega * rot(n).dot(&p_vel)
                } else {
                    0.0
                };
                let h_dot = sensed_rate.map_or(-g.dot(&qdot), |r| -r);
                let a = -(minv * g);
                let c = g.dot(&qddot0) + n.dot(&drift) - turning - k1 * h_dot - k0 * h;
                let row = HalfPlane { a: [a.x, a.y], c };
                // Insert in order of h, dropping the largest when full.
                let mut k = n_rows.min(MAX_OBSTACLE_ROWS - 1);
                while k > 0 && hs[k - 1] > h {
                    hs[k] = hs[k - 1];
                    rows[k] = rows[k - 1];
                    k -= 1;
                }
                hs[k] = h;
                rows[k] = row;
                n_rows = (n_rows + 1).min(MAX_OBSTACLE_ROWS);
            }
        }
        if let (true, Some([lo, hi])) = (self.joint_row(), self.q2_range) {
            // The bound q2 is nearer to; s = +1 for the upper one (h = hi - m - q2).
            let s = if q.y >= 0.5 * (lo + hi) { 1.0 } else { -1.0 };
            let h = if s > 0.0 { hi - q.y } else { q.y - lo } - cfg.joint_margin;
            let h_dot = -s * qdot.y;
            let row2 = Vec2::new(minv[(1, 0)], minv[(1, 1)]);
            let a = -row2 * s;
            let c = s * qddot0.y - k1 * h_dot - k0 * h;
            rows[n_rows] = HalfPlane { a: [a.x, a.y], c };
            n_rows += 1;
        }
        (n_rows, barrier_min)
    }

    /// The filtered torque (N m) for the nominal `tau` of this tick, sensing `obstacles`
    /// within `sensing_range` (m) as [`Self::barriers`], and what the filter did. Never allocates; NaN in gives NaN out (reported infeasible).
    pub fn filter(
        &self,
        state: &mut SafetyState,
        input: &ControlInput<'_>,
        obstacles: &[Obstacle],
        sensing_range: f64,
        tau: Vec2,
    ) -> (Vec2, SafetyReport) {
        let (rows, n, barrier_min) = self.barriers(state, input, obstacles, sensing_range);
        self.guard(
            state,
            input,
            obstacles,
            sensing_range,
            &rows[..n],
            barrier_min,
            tau,
        )
    }

    /// The second half of a tick, after its `rows` (from [`Self::barriers`], the joint row
    /// last when there is one) are built: evasion of the nominal `tau`, then the
    /// projection; the filtered torque and the report.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub(crate) fn guard(
        &self,
        state: &mut SafetyState,
        input: &ControlInput<'_>,
        obstacles: &[Obstacle],
        sensing_range: f64,
        rows: &[HalfPlane],
        barrier_min: f64,
        tau: Vec2,
    ) -> (Vec2, SafetyReport) {
        let (tau, evading) = self
            .evasion()
            .evade(state, input, obstacles, sensing_range, tau);
        let n = rows.len();
        let n_obstacle_rows = n - usize::from(self.joint_row());
        // Saturation alone is not the filter's doing (the simulator saturates anyway).
        let tau = self.arm.saturate(tau);
        // Without torque limits the box is `torque_bound`, widened to hold the nominal.
        let [b1, b2] = self.arm.torque_limits().unwrap_or([
            self.config.torque_bound[0].max(tau.x.abs()),
            self.config.torque_bound[1].max(tau.y.abs()),
        ]);
        let (lo, hi) = ([-b1, -b2], [b1, b2]);
        let nominal = [tau.x, tau.y];
        let mut out = project(&rows[..n], nominal, lo, hi);
        let infeasible = !out.feasible;
        if infeasible && n > n_obstacle_rows {
            // The obstacles first: without the joint row (the last one; the joint has its
            // own stop), the nearest torque for the obstacle rows alone, or their least
            // worst shortfall.
            out = project(&rows[..n_obstacle_rows], nominal, lo, hi);
        }
        let filtered = Vec2::new(out.tau[0], out.tau[1]);
        (
            filtered,
            SafetyReport {
                active: out.tau != nominal,
                infeasible,
                barrier_min,
                evading,
            },
        )
    }
}
