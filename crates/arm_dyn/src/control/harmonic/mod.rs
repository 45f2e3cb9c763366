//! The harmonic-potential baseline (paper eq. 9 and 16; Kim and Khosla panels; docs/design.md
//! section 4): the field `j_art` and the controller `T = G(q) - grad_q j_art(q) - K_D qdot`.
//!
//! # The field
//!
//! In the configuration plane `z = S q` of [`crate::control::harmonic::cspace`] (rad), with `r = |z - z_d|`,
//! `rho = r / eps`:
//!
//! ```text
//! j_art(z) = j_g(r) + w(rho) (J(z) - J(z_d))
//! j_g(r)   = c_g (ln(r / eps) + 1/2)      r >= eps   (the sink of eq. 9, shifted)
//!          = c_g rho^2 / 2                r <  eps   (quadratic well: a linear spring)
//! J(z)     = sum_k lambda_k int_{panel k} ln|z - s| ds            (crate::control::harmonic::panels)
//! w(rho)   = 3 rho^2 - 2 rho^3 (rho < 1),  1 (rho >= 1)           (C1 bump, 1 - w)
//! ```
//!
//! * **Regularisation of the sink.** `c_g ln r` is singular at the goal; it is replaced
//!   by `c_g ln max(r, eps)` made C1 by the quadratic well inside the *goal ball*
//!   `r < eps`: value `c_g / 2` and slope `c_g / eps` match at `r = eps`. This equals
//!   `c_g (ln eps + (r^2 / eps^2 - 1) / 2)` (docs/design.md section 4's `r -> max(r, eps)`) up to the constant
//!   `c_g (ln eps - 1/2)`, chosen so that `j_art(q_d) = 0`. Inside the ball the sink is a
//!   spring of stiffness `c_g / eps^2` in `z` (`S (c_g / eps^2) S` in `q`). The ball must
//!   contain no C-obstacle (checked at construction).
//! * **Obstacles.** Closed panel loops on the contour `c(q) = c_0` of the arm's signed
//!   clearance `c` (m), densities from the Kim-Khosla condition `n . grad (j_g + J) = 0`
//!   at the panel midpoints, so that the C-obstacle boundary is a streamline of the flow
//!   `-grad j_art` (no flow into the obstacle). `J` is harmonic off the panels and the
//!   sink is harmonic off the ball, so outside the ball `j_art` has no local minimum.
//! * **Cancellation at the goal.** The obstacle field has a non-zero gradient at the goal,
//!   which would move the equilibrium away from `q_d` (0.57 rad in Case 1b in the
//!   prototype). The bump `w` switches `J` off towards the goal: `j_art` equals the pure
//!   well near `z_d` (`w ~ 3 rho^2`, so the obstacle term is `O(r^3)`), the minimum is
//!   exactly at `z_d` with Hessian `c_g / eps^2 I`, and outside the ball (`w = 1`) the
//!   field is untouched. Construction checks that `j_art` increases along every ray from
//!   the goal inside the ball (the sink dominates there); a too large `eps` is rejected.
//!
//! `j_art >= 0 = j_art(q_d)` over free space is what Appendix B's Lyapunov argument needs
//! (`V = j_art + qdot^T M qdot / 2`, `Vdot = -qdot^T (K_D + F_d) qdot`); it is tested on a
//! grid, not proved: the Neumann condition holds exactly only at the midpoints.
//! `c_g` scales the whole field (the densities are linear in it), so it acts as a gain.
//!
//! Units: `j_art` in J (N m), so that `grad_q j_art` is a torque (N m); `c_g` in J.
//!
//! # Limits
//!
//! * **Static scenes only.** The field is compiled from the obstacles' poses at one time;
//!   Appendix B's proof covers exactly that. Moving obstacles need
//!   [`HarmonicController::rebuilt_at`] (milliseconds), never done per tick.
//! * **A streamline, not a barrier.** `j_art` is finite on the C-obstacle boundary, so
//!   the arm's inertia can carry it across the contour into the clearance margin
//!   `contour_level`; across a panel `grad j_art` jumps (`2 pi lambda`), and there the
//!   zero-order-held torque makes V rise. With the defaults the reference scenes (docs/design.md section 5) stay clear;
//!   `c_g = 8 J` cuts into the margin in Case 1b (tested as a limit), and a stronger
//!   sink (16 J, `eps = 0.3`, a 0.03 m margin) collided in Case 1b (-0.007 m).
//! * **Collocation.** The no-flow condition is exact at the midpoints only; between them
//!   (quarter points) the normal flow is on average 2-5 % of the sink's, and up to about
//!   1.1 times it at the sharp tips of thin C-obstacles (Case 1a's box).
//! * **Goal behaviour.** Inside the ball the sink is a spring on an inertia near
//!   11 kg m^2 with `K_D,1 = 8`: the arm overshoots (about 0.5 rad in Case 1b) and settles
//!   in 13-18 s on the reference scenes (docs/design.md section 5).
//! * Angles are not wrapped and only C-obstacles inside the domain are represented.

pub mod cspace;
pub(crate) mod lu;
pub mod panels;
pub mod params;
pub mod scene_clearance;

pub use params::{HarmonicParams, MAX_GRID, MAX_PANELS, MIN_PANEL_LEN};

use std::sync::Arc;

use crate::control::harmonic::cspace::{
    arm_clearance, point_segment_distance, simplify_loop, split_count, split_long_edges,
    CSpaceScale, ClearanceGrid, Domain,
};
use crate::control::harmonic::panels::{KimKhoslaSystem, PanelSet, SolveReport, SourcePanel};
use crate::control::harmonic::scene_clearance::SceneClearance;
use crate::control::{ControlInput, ControlOutput, Controller, Observation};
use crate::error::ArmError;
use crate::geometry::motion::Motion;
use crate::geometry::obstacle::Obstacle;
use crate::model::arm::TwoLinkArm;
use crate::model::state::{ArmState, Vec2};

/// What construction found (for logs and plots).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FieldReport {
    /// Closed C-obstacle loops.
    pub loops: usize,
    /// The Kim-Khosla solve.
    pub solve: SolveReport,
    /// Sampled clearance at the goal (m).
    pub goal_clearance: f64,
    /// Distance (rad, in `z`) from the goal to the nearest panel; > `eps`.
    pub goal_to_panels: f64,
    /// Smallest sampled clearance over the domain (m).
    pub min_grid_clearance: f64,
}

/// The artificial potential `j_art` of the module docs, built once for a static scene.
#[derive(Clone, Debug)]
pub struct HarmonicField {
    kd: Vec2,
    scale: CSpaceScale,
    goal: Vec2,
    goal_z: Vec2,
    sink_strength: f64,
    eps: f64,
    panels: PanelSet,
    obstacle_at_goal: f64,
    report: FieldReport,
}

impl HarmonicField {
    /// Builds the field for goal `goal` (rad) from the arm's signed clearance to the
    /// scene `clearance(q)` (m, negative = penetration depth), static.
    ///
    /// Cost: `grid^2` clearance calls, marching squares, and a dense `N x N` solve for
    /// `N` panels (milliseconds for `grid = 96`, `N ~ 100-300`). Allocates.
    ///
    /// Errors: invalid parameters; `goal` outside the domain (`goal[0]`/`goal[1]`) or not
    /// in free space (`goal`, value = its clearance); a C-obstacle within `eps` of the goal
    /// or an obstacle field that overpowers the sink in the goal ball (`eps`).
    pub fn from_clearance(
        goal: Vec2,
        params: &HarmonicParams,
        clearance: impl Fn(Vec2) -> f64,
    ) -> Result<Self, ArmError> {
        let sample = |dom, n| ClearanceGrid::sample(dom, n, &clearance).map(|g| (g, ()));
        Self::from_sampled(goal, params, &clearance, sample, None).map(|(f, ..)| f)
    }

    /// [`HarmonicField::from_clearance`] with the grid sampled by `sample(domain, [grid,
    /// grid])` (which also returns a value of the caller's, passed back), and the
    /// Kim-Khosla solve reusing `previous` (see [`PanelSet::solve_kim_khosla_reusing`]).
    /// `sample` must give the grid of `clearance`; then the field is bit-identical to
    /// [`HarmonicField::from_clearance`]'s. Also returns the solved system.
    pub(crate) fn from_sampled<S>(
        goal: Vec2,
        params: &HarmonicParams,
        clearance: &impl Fn(Vec2) -> f64,
        sample: impl FnOnce(Domain, [usize; 2]) -> Result<(ClearanceGrid, S), ArmError>,
        previous: Option<&KimKhoslaSystem>,
    ) -> Result<(Self, S, KimKhoslaSystem), ArmError> {
        params.validate()?;
        let scale = CSpaceScale::from_kd(params.kd)?;
        crate::error::finite("goal[0]", goal.x)?;
        crate::error::finite("goal[1]", goal.y)?;
        let dom = params.domain;
        if goal.x < dom.lo.x || goal.x > dom.hi.x {
            return Err(ArmError::OutOfRange {
                name: "goal[0]",
                value: goal.x,
                expected: "inside domain [lo[0], hi[0]]",
            });
        }
        if goal.y < dom.lo.y || goal.y > dom.hi.y {
            return Err(ArmError::OutOfRange {
                name: "goal[1]",
                value: goal.y,
                expected: "inside domain [lo[1], hi[1]]",
            });
        }
        let goal_clearance = clearance(goal);
        if goal_clearance.is_nan() || goal_clearance <= params.contour_level {
            return Err(ArmError::OutOfRange {
                name: "goal",
                value: goal_clearance,
                expected: "a clearance > contour_level (goal in free space)",
            });
        }

        let (grid, sampled) = sample(dom, [params.grid, params.grid])?;
        let simplified: Vec<Vec<Vec2>> = grid
            .contours(params.contour_level)
            .iter()
            .map(|l| {
                let lz: Vec<Vec2> = l.iter().map(|&q| scale.to_z(q)).collect();
                simplify_loop(&lz, params.simplify_tol)
            })
            .collect();
        // The dense solve needs N^2 floats and N^3 / 3 flops: count the panels before
        // splitting any edge (a wide `domain` holds many copies of every C-obstacle).
        let panel_count: f64 = simplified
            .iter()
            .map(|l| split_count(l, params.max_panel_len))
            .sum();
        if panel_count > MAX_PANELS as f64 {
            return Err(ArmError::OutOfRange {
                name: "panels",
                value: panel_count,
                expected: "<= 2048 (MAX_PANELS: a smaller domain or a larger max_panel_len)",
            });
        }
        let loops: Vec<Vec<Vec2>> = simplified
            .iter()
            .map(|l| split_long_edges(l, params.max_panel_len))
            .collect();
        let mut panels = PanelSet::from_loops(&loops);

        let goal_z = scale.to_z(goal);
        let eps = params.eps;
        let goal_to_panels = panels
            .panels()
            .iter()
            .map(|p| point_segment_distance(goal_z, p.a, p.b))
            .fold(f64::INFINITY, f64::min);
        let ball_free = goal_to_panels > eps
            && ball_samples(goal_z, eps).all(|z| clearance(scale.to_q(z)) > params.contour_level);
        if !ball_free {
            return Err(ArmError::OutOfRange {
                name: "eps",
                value: eps,
                expected: "< the distance (in z) from the goal to the nearest C-obstacle",
            });
        }

        let c_g = params.sink_strength;
        let (solve, system) =
            panels.solve_kim_khosla_reusing(|z| sink_gradient(z, goal_z, c_g, eps), previous)?;
        let obstacle_at_goal = panels.potential_gradient(goal_z).0;
        let field = Self {
            kd: Vec2::new(params.kd[0], params.kd[1]),
            scale,
            goal,
            goal_z,
            sink_strength: c_g,
            eps,
            panels,
            obstacle_at_goal,
            report: FieldReport {
                loops: loops.len(),
                solve,
                goal_clearance,
                goal_to_panels,
                min_grid_clearance: grid.min_value(),
            },
        };
        // The sink must dominate inside the ball: j_art rises along every ray.
        let sink_dominates = ball_samples(goal_z, eps).all(|z| {
            let d = z - goal_z;
            field.potential_gradient_z(z).1.dot(&d) > 0.0
        });
        if !sink_dominates {
            return Err(ArmError::OutOfRange {
                name: "eps",
                value: eps,
                expected:
                    "small enough that the goal sink dominates the obstacle field in the goal ball",
            });
        }
        Ok((field, sampled, system))
    }

    /// The goal `q_d` (rad).
    pub fn goal(&self) -> Vec2 {
        self.goal
    }

    /// The damping gains `K_D` the scaling was built for (N m s / rad).
    pub fn kd(&self) -> Vec2 {
        self.kd
    }

    /// The C-space scaling `z = S q`.
    pub fn scale(&self) -> CSpaceScale {
        self.scale
    }

    /// The sink strength `c_g` (J).
    pub fn sink_strength(&self) -> f64 {
        self.sink_strength
    }

    /// The goal-ball radius `eps` (rad, in `z`).
    pub fn eps(&self) -> f64 {
        self.eps
    }

    /// The source panels, in `z` coordinates (rad); map endpoints with
    /// [`CSpaceScale::to_q`] to plot them over joint angles.
    pub fn source_panels(&self) -> &[SourcePanel] {
        self.panels.panels()
    }

    /// The panel loops (index ranges into [`Self::source_panels`]).
    pub fn panel_loops(&self) -> &[(usize, usize)] {
        self.panels.loops()
    }

    /// What construction found.
    pub fn report(&self) -> FieldReport {
        self.report
    }

    /// `j_art` and `grad_z j_art` at `z` (rad). No allocation.
    pub fn potential_gradient_z(&self, z: Vec2) -> (f64, Vec2) {
        let c = self.sink_strength;
        let eps2 = self.eps * self.eps;
        let d = z - self.goal_z;
        let r2 = d.norm_squared();
        let (jo, go) = self.panels.potential_gradient(z);
        let jo = jo - self.obstacle_at_goal;
        if r2 >= eps2 {
            let jg = c * (0.5 * (r2 / eps2).ln() + 0.5);
            (jg + jo, d * (c / r2) + go)
        } else {
            let rho = (r2 / eps2).sqrt();
            let w = rho * rho * (3.0 - 2.0 * rho);
            // grad w = w'(rho) grad rho = 6 rho (1 - rho) d / (r eps) = 6 (1 - rho) d / eps^2.
            let grad_w = d * (6.0 * (1.0 - rho) / eps2);
            let j = 0.5 * c * r2 / eps2 + w * jo;
            (j, d * (c / eps2) + go * w + grad_w * jo)
        }
    }

    /// `j_art(q)` (J): bounded below, zero at `q_d`. Defined on the whole plane; the
    /// C-obstacles are only those inside the sampled domain.
    pub fn potential(&self, q: Vec2) -> f64 {
        self.potential_gradient_z(self.scale.to_z(q)).0
    }

    /// `grad_q j_art(q) = S grad_z j_art` (N m).
    pub fn gradient(&self, q: Vec2) -> Vec2 {
        self.scale
            .gradient_to_q(self.potential_gradient_z(self.scale.to_z(q)).1)
    }

    /// `j_art(q)` and `grad_q j_art(q)` in one pass (one panel sweep). No allocation.
    pub fn potential_gradient(&self, q: Vec2) -> (f64, Vec2) {
        let (j, g) = self.potential_gradient_z(self.scale.to_z(q));
        (j, self.scale.gradient_to_q(g))
    }

    /// The flow `n . grad_z j_art` through panel `i` at its midpoint, from the free
    /// side (zero after the solve up to rounding).
    pub fn normal_flow_at_midpoint(&self, i: usize) -> f64 {
        let (gz, c, eps) = (self.goal_z, self.sink_strength, self.eps);
        self.panels
            .normal_flow_at_midpoint(i, |z| sink_gradient(z, gz, c, eps))
    }
}

/// Gradient of the regularised sink `j_g` (see the module docs).
pub fn sink_gradient(z: Vec2, goal_z: Vec2, c_g: f64, eps: f64) -> Vec2 {
    let d = z - goal_z;
    let r2 = d.norm_squared();
    if r2 >= eps * eps {
        d * (c_g / r2)
    } else {
        d * (c_g / (eps * eps))
    }
}

/// The regularised sink `j_g(r)` (J) of the module docs, `r = |z - z_d|` (rad).
pub fn sink_potential(r: f64, c_g: f64, eps: f64) -> f64 {
    if r >= eps {
        c_g * ((r / eps).ln() + 0.5)
    } else {
        0.5 * c_g * (r / eps) * (r / eps)
    }
}

/// Points of the goal ball checked at construction: 8 radii x 24 directions.
fn ball_samples(centre: Vec2, eps: f64) -> impl Iterator<Item = Vec2> {
    (1..=8).flat_map(move |i| {
        let r = eps * i as f64 / 8.0;
        (0..24).map(move |k| {
            let a = core::f64::consts::TAU * (k as f64 + 0.5 * (i % 2) as f64) / 24.0;
            centre + Vec2::new(a.cos(), a.sin()) * r
        })
    })
}

/// The harmonic-potential controller, eq. (16):
///
/// ```text
/// T = G(q) - grad_q j_art(q) - K_D qdot,   grad_q = S grad_z,  S = diag(sqrt(K_D,i / K_D,1))
/// ```
///
/// with `j_art` the [`HarmonicField`] of a *static* scene, built once at construction
/// (milliseconds) from the obstacles' poses at one time. Appendix B's Lyapunov argument
/// (`V = j_art + qdot^T M qdot / 2` non-increasing) covers that static case only: moving
/// obstacles need the field rebuilt ([`HarmonicController::rebuilt_at`]), which this
/// controller never does per tick (a `&self` controller, and a rebuild costs a
/// `grid^2` clearance sampling and a dense solve).
///
/// Per tick ([`Controller::torque`]): one sweep over the panels (one `ln` per panel vertex
/// and one `atan2` per panel) plus `G(q)`; no allocation. The sensed proximity is not
/// used (the obstacles are compiled into the field): the observation reports
/// `d = [INFINITY; 2]`, `e = q_d - q` and `potential = Some(j_art(q))`.
///
/// **Goal.** The field is built for one goal `q_d`. The controller always steers to that
/// goal and ignores [`ControlInput::goal`]: a different goal needs a new controller
/// (a new field), and [`HarmonicController::goal`] says which goal it serves.
#[derive(Clone, Debug)]
pub struct HarmonicController {
    arm: TwoLinkArm,
    params: HarmonicParams,
    field: HarmonicField,
    /// What a rebuild reuses, for a field built among moving obstacles (None otherwise).
    rebuild: Option<Arc<RebuildCache>>,
}

/// What [`HarmonicController::rebuilt_at`] reuses: the static obstacles' clearance grid
/// and the last solved Kim-Khosla system. Construction data, never touched per tick.
struct RebuildCache {
    scene: Arc<SceneClearance>,
    system: KimKhoslaSystem,
}

impl core::fmt::Debug for RebuildCache {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "RebuildCache {{ panels: {} }}", self.system.len())
    }
}

impl HarmonicController {
    /// The controller for `arm`, the static scene `obstacles` posed at `t = 0`, and the
    /// goal `goal` (rad). See [`HarmonicField::from_clearance`] for the cost and errors.
    pub fn new(
        arm: TwoLinkArm,
        obstacles: &[Obstacle],
        goal: Vec2,
        params: HarmonicParams,
    ) -> Result<Self, ArmError> {
        Self::with_obstacles_at(arm, obstacles, 0.0, goal, params)
    }

    /// As [`HarmonicController::new`] with the obstacles posed at time `t` (s), frozen
    /// there: the field of a snapshot of a moving scene.
    ///
    /// When an obstacle moves, the controller keeps the static obstacles' clearance grid
    /// and the solved panel system (about `N^2` floats for `N` panels) so that
    /// [`HarmonicController::rebuilt_at`] is cheaper; the field is the same either way.
    pub fn with_obstacles_at(
        arm: TwoLinkArm,
        obstacles: &[Obstacle],
        t: f64,
        goal: Vec2,
        params: HarmonicParams,
    ) -> Result<Self, ArmError> {
        crate::error::finite("t", t)?;
        if obstacles.iter().all(|o| *o.motion() == Motion::Static) {
            let field = HarmonicField::from_clearance(goal, &params, |q| {
                arm_clearance(&arm, obstacles, t, q)
            })?;
            return Ok(Self {
                arm,
                params,
                field,
                rebuild: None,
            });
        }
        Self::build_among_movers(arm, obstacles, t, goal, params, None)
    }

    /// The field for `obstacles` posed at `t` through a [`SceneClearance`] (reused from
    /// `previous` when it was sampled for the same obstacles and grid), keeping what the
    /// next rebuild reuses. Bit-identical to the plain construction.
    fn build_among_movers(
        arm: TwoLinkArm,
        obstacles: &[Obstacle],
        t: f64,
        goal: Vec2,
        params: HarmonicParams,
        previous: Option<&RebuildCache>,
    ) -> Result<Self, ArmError> {
        let sample = |dom: Domain, n: [usize; 2]| {
            let scene = match previous {
                Some(p) if p.scene.matches(obstacles, dom, n) => Arc::clone(&p.scene),
                _ => Arc::new(SceneClearance::new(&arm, obstacles, dom, n)?),
            };
            Ok((scene.grid_at(&arm, t)?, scene))
        };
        let clearance = |q| arm_clearance(&arm, obstacles, t, q);
        let (field, scene, system) = HarmonicField::from_sampled(
            goal,
            &params,
            &clearance,
            sample,
            previous.map(|p| &p.system),
        )?;
        Ok(Self {
            arm,
            params,
            field,
            rebuild: Some(Arc::new(RebuildCache { scene, system })),
        })
    }

    /// A controller from a field built elsewhere (e.g. from a custom clearance closure
    /// with [`HarmonicField::from_clearance`]). `params` must be the ones the field was
    /// built with; its `kd` is the damping of (16).
    pub fn from_field(arm: TwoLinkArm, field: HarmonicField, params: HarmonicParams) -> Self {
        Self {
            arm,
            params,
            field,
            rebuild: None,
        }
    }

    /// The same arm, goal and parameters with the field rebuilt for `obstacles` posed at
    /// time `t` (s). Costs a construction; not meant for every tick. When this
    /// controller was built among moving obstacles (the same `obstacles`), the rebuild
    /// samples only the moving obstacles and reuses the matrix entries of the panels that
    /// did not move (the whole solve when no panel moved): the field is bit-identical to
    /// a construction from scratch, at a fraction of the cost
    /// ([`crate::control::harmonic::scene_clearance`], [`PanelSet::solve_kim_khosla_reusing`]).
    pub fn rebuilt_at(&self, obstacles: &[Obstacle], t: f64) -> Result<Self, ArmError> {
        match &self.rebuild {
            Some(cache) => {
                crate::error::finite("t", t)?;
                let goal = self.field.goal();
                Self::build_among_movers(self.arm, obstacles, t, goal, self.params, Some(cache))
            }
            None => Self::with_obstacles_at(self.arm, obstacles, t, self.field.goal(), self.params),
        }
    }

    /// The goal `q_d` (rad) the field was built for.
    pub fn goal(&self) -> Vec2 {
        self.field.goal()
    }

    /// The arm model (its `G(q)` is compensated).
    pub fn arm(&self) -> &TwoLinkArm {
        &self.arm
    }

    /// The parameters.
    pub fn params(&self) -> &HarmonicParams {
        &self.params
    }

    /// The field `j_art`.
    pub fn field(&self) -> &HarmonicField {
        &self.field
    }

    /// `j_art(q)` (J), bounded below, minimum 0 at `q_d`.
    pub fn potential(&self, q: Vec2) -> f64 {
        self.field.potential(q)
    }

    /// `grad_q j_art(q)` (N m).
    pub fn gradient(&self, q: Vec2) -> Vec2 {
        self.field.gradient(q)
    }

    /// The source panels in `z` (rad), for plotting (see [`HarmonicField::source_panels`]).
    pub fn source_panels(&self) -> &[SourcePanel] {
        self.field.source_panels()
    }

    /// Appendix B's Lyapunov function `V = j_art(q) + qdot^T M(q) qdot / 2` (J).
    pub fn lyapunov(&self, state: &ArmState) -> f64 {
        self.field.potential(state.q) + self.arm.kinetic_energy(state.q, state.qdot)
    }
}

impl Controller for HarmonicController {
    /// Memoryless: the law is a function of this tick's input only.
    type State = ();

    /// `T = G(q) - grad_q j_art(q) - K_D qdot` (N m). Uses its own goal, not
    /// `input.goal` (see the type docs). No allocation.
    fn torque(&self, _memory: &mut (), input: &ControlInput<'_>) -> ControlOutput {
        let q = input.state.q;
        let (j, grad) = self.field.potential_gradient(q);
        let tau = self.arm.gravity_at(&input.trig)
            - grad
            - self.field.kd.component_mul(&input.state.qdot);
        ControlOutput {
            tau,
            observation: Observation {
                e: self.field.goal() - q,
                d: [f64::INFINITY; 2],
                potential: Some(j),
            },
        }
    }

    fn name(&self) -> &'static str {
        "harmonic"
    }
}
