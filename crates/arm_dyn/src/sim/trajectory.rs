//! The recorded trajectory of a simulation, stored column by column.
//!
//! One row per control tick `k` (time `t_k = k / control_rate`), plus a final row at the
//! instant the run stopped (a plant substep when it stopped on a collision or a
//! divergence). Columns are plain `Vec<f64>` and `Vec<[f64; 2]>` (joint 1, joint 2 or
//! x, y), contiguous, so the Python binding hands them to numpy as `(n,)` and `(n, 2)`
//! arrays without a per-row conversion. Capacity is reserved for the whole run up front,
//! so the simulation loop never reallocates.
//!
//! Missing values: `observed_d` is `f64::INFINITY` for a joint that sensed nothing;
//! clearances are `f64::INFINITY` without obstacles; `potential` and `lyapunov` are NaN
//! for controllers without a potential (the fuzzy law, docs/design.md section 6).

/// Every recorded column (module docs). All columns have [`Trajectory::len`] rows.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trajectory {
    /// Time (s).
    pub t: Vec<f64>,
    /// Joint angles `q` (rad).
    pub q: Vec<[f64; 2]>,
    /// Joint velocities `qdot` (rad/s).
    pub qdot: Vec<[f64; 2]>,
    /// Torque applied from `t` on (N m), after rate limit, filter and saturation. In the
    /// final row: the torque computed (stop at a tick) or held (stop inside a tick).
    pub tau: Vec<[f64; 2]>,
    /// Torque the controller commanded (N m), before post-processing.
    pub tau_command: Vec<[f64; 2]>,
    /// Tracking error `e = q_d - q` (rad), eq. (12).
    pub e: Vec<[f64; 2]>,
    /// The joint error the controller reported acting on (rad), in the convention of `e`,
    /// `q_d - q`, for every controller (docs/design.md section 1; the fuzzy law's own input
    /// is `e_f = q - q_d = -observed_e`, the erratum).
    pub observed_e: Vec<[f64; 2]>,
    /// The distance input per joint the controller reported (m): the fuzzy controller's
    /// signed clipped distance (negative = obstacle on the left), `f64::INFINITY` when
    /// nothing was sensed.
    pub observed_d: Vec<[f64; 2]>,
    /// End-effector (tip) position (m, base frame).
    pub tip: Vec<[f64; 2]>,
    /// End-effector speed `|J(q) qdot|` (m/s).
    pub tip_speed: Vec<f64>,
    /// End effector's distance to the nearest obstacle (m; 0 inside one; the paper's
    /// figures 11-14).
    pub tip_clearance: Vec<f64>,
    /// Each link capsule's gap to its nearest obstacle (m; 0 when touching or
    /// overlapping).
    pub link_clearance: Vec<[f64; 2]>,
    /// The controller's artificial potential `j_art(q)` (J), NaN when it has none.
    pub potential: Vec<f64>,
    /// `V = j_art(q) + 1/2 qdot^T M(q) qdot` (J), the Lyapunov function of Appendix B
    /// (proof 2), NaN without a potential.
    pub lyapunov: Vec<f64>,
}

/// One row of a [`Trajectory`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// See [`Trajectory::t`].
    pub t: f64,
    /// See [`Trajectory::q`].
    pub q: [f64; 2],
    /// See [`Trajectory::qdot`].
    pub qdot: [f64; 2],
    /// See [`Trajectory::tau`].
    pub tau: [f64; 2],
    /// See [`Trajectory::tau_command`].
    pub tau_command: [f64; 2],
    /// See [`Trajectory::e`].
    pub e: [f64; 2],
    /// See [`Trajectory::observed_e`].
    pub observed_e: [f64; 2],
    /// See [`Trajectory::observed_d`].
    pub observed_d: [f64; 2],
    /// See [`Trajectory::tip`].
    pub tip: [f64; 2],
    /// See [`Trajectory::tip_speed`].
    pub tip_speed: f64,
    /// See [`Trajectory::tip_clearance`].
    pub tip_clearance: f64,
    /// See [`Trajectory::link_clearance`].
    pub link_clearance: [f64; 2],
    /// See [`Trajectory::potential`].
    pub potential: f64,
    /// See [`Trajectory::lyapunov`].
    pub lyapunov: f64,
}

impl Trajectory {
    /// An empty trajectory with room for `rows` rows in every column.
    pub fn with_capacity(rows: usize) -> Self {
        Self {
            t: Vec::with_capacity(rows),
            q: Vec::with_capacity(rows),
            qdot: Vec::with_capacity(rows),
            tau: Vec::with_capacity(rows),
            tau_command: Vec::with_capacity(rows),
            e: Vec::with_capacity(rows),
            observed_e: Vec::with_capacity(rows),
            observed_d: Vec::with_capacity(rows),
            tip: Vec::with_capacity(rows),
            tip_speed: Vec::with_capacity(rows),
            tip_clearance: Vec::with_capacity(rows),
            link_clearance: Vec::with_capacity(rows),
            potential: Vec::with_capacity(rows),
            lyapunov: Vec::with_capacity(rows),
        }
    }

    /// Removes every row, keeping the storage.
    pub fn clear(&mut self) {
        self.for_each_column(|c| c.clear(), |c| c.clear());
    }

    /// Makes room for at least `rows` rows in total in every column (no-op when there is).
    pub fn reserve(&mut self, rows: usize) {
        let n = self.len();
        let extra = rows.saturating_sub(n);
        self.for_each_column(|c| c.reserve_exact(extra), |c| c.reserve_exact(extra));
    }

    fn for_each_column(
        &mut self,
        mut one: impl FnMut(&mut Vec<f64>),
        mut two: impl FnMut(&mut Vec<[f64; 2]>),
    ) {
        for c in [
            &mut self.t,
            &mut self.tip_speed,
            &mut self.tip_clearance,
            &mut self.potential,
            &mut self.lyapunov,
        ] {
            one(c);
        }
        for c in [
            &mut self.q,
            &mut self.qdot,
            &mut self.tau,
            &mut self.tau_command,
            &mut self.e,
            &mut self.observed_e,
            &mut self.observed_d,
            &mut self.tip,
            &mut self.link_clearance,
        ] {
            two(c);
        }
    }

    /// Number of rows.
    #[inline]
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// True when nothing was recorded.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Appends one row to every column.
    #[inline]
    pub fn push(&mut self, s: &Sample) {
        self.t.push(s.t);
        self.q.push(s.q);
        self.qdot.push(s.qdot);
        self.tau.push(s.tau);
        self.tau_command.push(s.tau_command);
        self.e.push(s.e);
        self.observed_e.push(s.observed_e);
        self.observed_d.push(s.observed_d);
        self.tip.push(s.tip);
        self.tip_speed.push(s.tip_speed);
        self.tip_clearance.push(s.tip_clearance);
        self.link_clearance.push(s.link_clearance);
        self.potential.push(s.potential);
        self.lyapunov.push(s.lyapunov);
    }

    /// Row `i`, `None` out of range.
    pub fn sample(&self, i: usize) -> Option<Sample> {
        (i < self.len()).then(|| Sample {
            t: self.t[i],
            q: self.q[i],
            qdot: self.qdot[i],
            tau: self.tau[i],
            tau_command: self.tau_command[i],
            e: self.e[i],
            observed_e: self.observed_e[i],
            observed_d: self.observed_d[i],
            tip: self.tip[i],
            tip_speed: self.tip_speed[i],
            tip_clearance: self.tip_clearance[i],
            link_clearance: self.link_clearance[i],
            potential: self.potential[i],
            lyapunov: self.lyapunov[i],
        })
    }

    /// Iterator over the rows.
    pub fn samples(&self) -> impl Iterator<Item = Sample> + '_ {
        (0..self.len()).filter_map(|i| self.sample(i))
    }

    /// True when `other` has exactly the same rows, compared bit for bit (so NaN equals
    /// NaN and `0.0` differs from `-0.0`): the determinism check.
    pub fn bitwise_eq(&self, other: &Self) -> bool {
        fn col1(a: &[f64], b: &[f64]) -> bool {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
        }
        fn col2(a: &[[f64; 2]], b: &[[f64; 2]]) -> bool {
            a.len() == b.len()
                && a.iter().zip(b).all(|(x, y)| {
                    x[0].to_bits() == y[0].to_bits() && x[1].to_bits() == y[1].to_bits()
                })
        }
        col1(&self.t, &other.t)
            && col2(&self.q, &other.q)
            && col2(&self.qdot, &other.qdot)
            && col2(&self.tau, &other.tau)
            && col2(&self.tau_command, &other.tau_command)
            && col2(&self.e, &other.e)
            && col2(&self.observed_e, &other.observed_e)
            && col2(&self.observed_d, &other.observed_d)
            && col2(&self.tip, &other.tip)
            && col1(&self.tip_speed, &other.tip_speed)
            && col1(&self.tip_clearance, &other.tip_clearance)
            && col2(&self.link_clearance, &other.link_clearance)
            && col1(&self.potential, &other.potential)
            && col1(&self.lyapunov, &other.lyapunov)
    }
}
