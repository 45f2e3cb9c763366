//! The space-time search of evasion (`evasion_search = "space_time"`) and of return
//! (`return_search = "space_time"`): the joint velocity to track found by a search over
//! joint-space cells and time, instead of the 25 constant velocities of
//! [`crate::control::safety::evasion`] (and of leaving a blocked return to the controller).
//!
//! A constant joint velocity held for the whole horizon cannot turn a corner: between a
//! rising and a crossing disk, or a disk and a static box, every one of them can meet an
//! obstacle while a course that first moves one way and then another stays clear
//! (docs/design.md section 8, "The evasion corner"). The search looks at every such course
//! on a grid. With `q` the joint angles now (rad), `h` = [`SEARCH_CELL`], `v_s` the
//! search speed (rad/s, evasion's `EVASION_SPEED`) and `T_e` the horizon (s):
//!
//! ```text
//! cells    q + h (i, j),  |i|, |j| <= W = SEARCH_HALF_WIDTH
//! layers   tau_k = k h / v_s,  k = 1..K,  K = clamp(ceil(T_e v_s / h), 1, W)
//! R_0 = { (0, 0) },   R_k = N(R_{k-1}) ∩ F_k(m)
//! ```
//!
//! where `N` adds each cell's eight neighbours (each joint moves by at most one cell per
//! layer: `|qdot_i| <= v_s`) and a cell is in `F_k(m)` when its q2 lies inside joint 2's
//! range less the joint margin and both link capsules keep a signed clearance of at least
//! `m` (m) from every sensed obstacle, each moved to `x_j + u_j tau_k` at its sensed
//! velocity `u_j` (static and untracked obstacles checked once per cell). A cell of the last
//! layer counts only if, held still, it also stays `m` clear of the movers at
//! `tau_K + 0.25 s n` up to [`SEARCH_HOLD`] more seconds: a course that ends where a mover
//! arrives next is no way out. Clearances are checked at the layer times only: between two
//! layers a diagonal step moves the tip by up to about 0.4 m, and an obstacle thinner than
//! that may lie between the samples (the margins and the barriers are the guard).
//!
//! The choice: the deepest layer reached and, in it, the cell nearest the goal `q_d`
//! (`|q - q_d|_1`; on ties the first in scan order, `i` outer and `j` inner, both
//! ascending). When that layer is the last, the cells that, held still, stay clear of the
//! movers [`SEARCH_LONG_HOLD`] more seconds come first: the nearest of them if there is
//! one, else the nearest of those that hold [`SEARCH_HOLD`]. The long hold is for goals in
//! a mover's path: the cell nearest the goal that clears the mover for 3 s tends to lie
//! just ahead of it, and an arm that keeps retreating so is caught between a crossing disk
//! and its own joint range or a static obstacle (on suite seeds 3-17, 10 of two_movers'
//! 1,500 scenes at up to 0.4 m/s; docs/design.md section 8, "The squeeze"). The velocity
//! tracked is `v_s` times the first step of a course to the chosen cell. Every reached
//! cell carries one first step: of those its reached predecessors carry, the one nearest
//! the mean step `(i, j) / k` from the start (on ties, the predecessor first in the
//! `STEPS` order: the cell itself, then offsets (0, -1), (0, 1), (-1, 0), (-1, -1),
//! (-1, 1), (1, 0), (1, -1), (1, 1)), so the arm heads straight for where it is going
//! rather than along an arbitrary one of the equally short courses. Two passes,
//! [`EVADE_MARGINS`]: a course through every layer at 0.16 m, else the deepest at 0.06 m
//! (the wider first margin leaves room for the tracking's lag behind the planned course
//! near a mover). `Miss::Leave` (no step at all is free) leaves the choice to the caller.
//!
//! **Return's aim** (`Aim::Return`, `return_search = "space_time"`, from
//! [`crate::control::safety::evasion`]'s return when its straight course is blocked): the
//! same layers, at the caller's speed and horizon (return's 0.6 rad/s over all `W` layers),
//! but the choice is the cell nearest the goal in *any* layer reached (the earliest layer on
//! ties: its label is then the first step of a shortest course to it) among those that,
//! held still, stay clear of the movers to the last layer and [`SEARCH_HOLD`] beyond. Its
//! passes are at [`RETURN_MARGINS`] (0.12 then 0.06 m). The first pass answers when a
//! course goes through every layer and its choice is a step; when it has none (no cell
//! holds) or its step is to stay (the arm's own cell is the nearest, or the course must
//! wait for a mover), the second pass is asked, and it answers `Miss::Leave` for a stay
//! and `Miss::Swept` when no cell it reaches holds (the movers will sweep every place a
//! course could lead to: the caller then takes evasion's aim if its course goes through
//! every layer, `Course::through`, rather than leave the arm to its controller).
//! `Miss::Leave` also when the goal pose itself is within the first margin of a static
//! obstacle (the cells cannot reach it; the controller can). The cost `|q - q_d|_1` is
//! compared in floating point without a tolerance, so between cells whose costs are equal
//! in exact arithmetic (a step that shortens one joint's error by what it lengthens the
//! other's) rounding decides.
//!
//! Cost: at most `sum_k (2k + 1)^2` (about 20,000 for K = 24) cells per pass, each two
//! capsules against every sensed obstacle (a lower bound first, one point-segment
//! distance; the separation only when it is within `m`), and for a last-layer cell that
//! could be the best, up to 32 more checks against the movers (the hold tiers, every cell
//! until one holds the long hold, then only those nearer the goal; return's aim: every cell
//! nearer the goal than the best so far, up to 35 checks); a `49 x 49` byte array (the
//! static checks), two `51 x 51` ones (two layers' labels, with a border of unreached
//! cells), the layer's 49 mean steps and each joint's 49 sines and cosines on the stack
//! (9.6 KB). No allocation. Measured:
//! BENCHMARKS.md ("Evasion's space-time search").

use crate::control::safety::state::TRACKED;
use crate::elementary::sin_cos;
use crate::geometry::distance::{lower_bound, separation_prepared, Prepared};
use crate::geometry::obstacle::Obstacle;
use crate::model::arm::TwoLinkArm;
use crate::model::state::{Point, Vec2};
use crate::Trig;
pub use labels::SEARCH_HALF_WIDTH;
use labels::{offset, step_of, Labels, Means, N, START, W};

mod labels;

/// Cell size (rad) on both joints.
pub const SEARCH_CELL: f64 = 0.15;
/// Clearances (m) of evasion's two passes: through every layer, then the deepest (the
/// first chosen on suite seeds 3-17 among 0.12, 0.14, 0.16 and 0.2 m).
pub const EVADE_MARGINS: [f64; 2] = [0.16, 0.06];
/// Clearances (m) of return's two passes, and of its goal-pose test.
pub const RETURN_MARGINS: [f64; 2] = [0.12, 0.06];
/// Seconds a last-layer cell must stay clear of the movers when held still.
pub const SEARCH_HOLD: f64 = 3.0;
/// Seconds a last-layer cell of evasion's, held still, stays clear of the movers to rank
/// above those that stay clear only [`SEARCH_HOLD`] (chosen on suite seeds 3-17 between 8
/// and 15 s, which chose alike).
pub const SEARCH_LONG_HOLD: f64 = 8.0;
/// Step (s) of that check.
const HOLD_STEP: f64 = 0.25;

/// The obstacles as the search sees them at the evaluation's time `t`.
pub(crate) struct Scene<'a> {
    /// Every obstacle of the scene.
    obstacles: &'a [Obstacle],
    /// The evaluation's time (s).
    t: f64,
    /// Whether obstacle `j` is sensed (its bounding circle within the sensing range).
    sensed: &'a dyn Fn(usize) -> bool,
    /// Sensed velocities (m/s) of the tracked obstacles (zero: static for the search).
    velocity: &'a [Vec2; TRACKED],
    /// The tracked obstacles' positions at `t` if sensed (asked once, not per cell).
    tracked: [Option<Point>; TRACKED],
}

impl<'a> Scene<'a> {
    pub(crate) fn new(
        obstacles: &'a [Obstacle],
        t: f64,
        sensed: &'a dyn Fn(usize) -> bool,
        velocity: &'a [Vec2; TRACKED],
    ) -> Self {
        let tracked = core::array::from_fn(|j| {
            (j < obstacles.len() && sensed(j)).then(|| obstacles[j].position_at(t))
        });
        Self {
            obstacles,
            t,
            sensed,
            velocity,
            tracked,
        }
    }

    /// Obstacle `j`'s position at `t` if it is sensed.
    fn posed(&self, j: usize) -> Option<Point> {
        if j < TRACKED {
            self.tracked[j]
        } else {
            (self.sensed)(j).then(|| self.obstacles[j].position_at(self.t))
        }
    }

    fn velocity(&self, j: usize) -> Vec2 {
        if j < TRACKED {
            self.velocity[j]
        } else {
            Vec2::zeros()
        }
    }

    /// Whether both capsules keep `margin` from every sensed obstacle without a sensed
    /// velocity (static and untracked ones, and tracked ones sensed at rest), where it is
    /// now.
    fn clear_of_statics(&self, preps: &[Prepared; 2], margin: f64) -> bool {
        for (j, obstacle) in self.obstacles.iter().enumerate() {
            if self.velocity(j) != Vec2::zeros() {
                continue;
            }
            let Some(now) = self.posed(j) else {
                continue;
            };
            if !pair_clear(preps, obstacle, now, margin) {
                return false;
            }
        }
        true
    }

    /// The sensed movers (a velocity other than zero; tracked obstacles only) posed at
    /// `x_j + u_j tau`, once for every cell of a layer (or hold step).
    fn movers_at(&self, tau: f64) -> Movers {
        let mut movers = Movers {
            at: [(0, Point::origin()); TRACKED],
            n: 0,
        };
        for j in 0..self.obstacles.len().min(TRACKED) {
            let u = self.velocity[j];
            if u == Vec2::zeros() {
                continue;
            }
            let Some(now) = self.tracked[j] else {
                continue;
            };
            movers.at[movers.n] = (j, now + u * tau);
            movers.n += 1;
        }
        movers
    }

    /// Whether both capsules keep `margin` from the movers posed at `movers` (of
    /// [`Self::movers_at`]).
    #[inline(always)]
    fn clear_of(&self, preps: &[Prepared; 2], movers: &Movers, margin: f64) -> bool {
        for &(j, at) in &movers.at[..movers.n] {
            if !pair_clear(preps, &self.obstacles[j], at, margin) {
                return false;
            }
        }
        true
    }
}

/// The sensed movers posed at one time: `(index, position)`, the first `n` entries.
#[derive(Clone, Copy)]
struct Movers {
    at: [(usize, Point); TRACKED],
    n: usize,
}

/// Whether both capsules keep `margin` from `obstacle` posed at `at` (a lower bound first;
/// the separation only when it is within `margin`; NaN is not clear).
#[inline(always)]
fn pair_clear(preps: &[Prepared; 2], obstacle: &Obstacle, at: Point, margin: f64) -> bool {
    for prep in preps {
        if lower_bound(prep, obstacle, at) >= margin {
            continue;
        }
        let s = separation_prepared(prep, obstacle, at).signed_distance();
        if s.partial_cmp(&margin) == Some(core::cmp::Ordering::Less) || s.is_nan() {
            return false;
        }
    }
    true
}

/// What the search looks for (module docs): a way out for evasion, or a way back to the
/// goal for return.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Aim {
    /// The deepest layer, then the cell nearest the goal.
    Evade,
    /// The cell nearest the goal in any layer, held to the end (return's search).
    Return,
}

/// The search of the module docs.
pub(crate) struct SpaceTime<'a> {
    pub(crate) arm: &'a TwoLinkArm,
    /// Joint 2's range less the joint margin (rad), if any.
    pub(crate) q2_band: Option<[f64; 2]>,
    /// The search speed `v_s` (rad/s).
    pub(crate) speed: f64,
}

impl SpaceTime<'_> {
    /// The course to follow from `q` toward `goal` over `horizon` seconds, or why there is
    /// none ([`Miss`]; module docs).
    pub(crate) fn search(
        &self,
        scene: &Scene<'_>,
        q: Vec2,
        goal: Vec2,
        horizon: f64,
        aim: Aim,
    ) -> Result<Course, Miss> {
        self.plan(scene, q, goal, horizon, aim).map(|plan| {
            let (di, dj) = plan.step;
            Course {
                velocity: Vec2::new(di as f64, dj as f64) * self.speed,
                through: plan.through,
            }
        })
    }

    /// [`Self::search`]'s choice as cells: the first step and the chosen cell.
    fn plan(
        &self,
        scene: &Scene<'_>,
        q: Vec2,
        goal: Vec2,
        horizon: f64,
        aim: Aim,
    ) -> Result<Plan, Miss> {
        let [whole, deepest] = match aim {
            Aim::Evade => EVADE_MARGINS,
            Aim::Return => RETURN_MARGINS,
        };
        if aim == Aim::Return {
            let at = Trig::new(goal);
            let preps = Prepared::links(&self.arm.link_segments_at(&at), self.arm.radius());
            if !scene.clear_of_statics(&preps, whole) {
                return Err(Miss::Leave);
            }
        }
        // Each joint's sin and cos per cell offset, once for both passes (Trig::new per
        // cell, bit for bit).
        let trig = Tables {
            q1: core::array::from_fn(|i| sin_cos(q.x + offset(i) * SEARCH_CELL)),
            q2: core::array::from_fn(|j| sin_cos(q.y + offset(j) * SEARCH_CELL)),
        };
        self.pass(scene, &trig, q, goal, horizon, whole, true, aim)
            .or_else(|_| self.pass(scene, &trig, q, goal, horizon, deepest, false, aim))
    }

    /// One pass at clearance `margin`; with `whole`, no answer unless a course reaches the
    /// last layer.
    #[allow(clippy::too_many_arguments)]
    fn pass(
        &self,
        scene: &Scene<'_>,
        trig: &Tables,
        q: Vec2,
        goal: Vec2,
        horizon: f64,
        margin: f64,
        whole: bool,
        aim: Aim,
    ) -> Result<Plan, Miss> {
        let dt = SEARCH_CELL / self.speed;
        // ceil(T_e / dt) without `f64::ceil` (core has none); a NaN horizon gives one layer.
        let x = horizon / dt;
        let floor = x as usize;
        let layers = floor
            .saturating_add(usize::from((floor as f64) < x))
            .clamp(1, W);
        // 0 unknown, 1 clear, 2 blocked: each cell's static obstacles, checked once.
        let mut statics = [[0u8; N]; N];
        // The layer before and the layer being built, swapped after each layer (not
        // copied): layer k writes every cell of its square, which holds every cell the
        // buffer's layer k - 2 reached.
        let (mut before, mut building) = (Labels::EMPTY, Labels::EMPTY);
        let (mut reached, mut next) = (&mut before, &mut building);
        reached.set(W, W, START);
        let mut best: Option<Best> = None;
        // The deepest layer reached (evasion's best cell is always in it).
        let mut depth = 0;
        for k in 1..=layers {
            let tau = k as f64 * dt;
            let mean = Means::of_layer(k);
            let movers = scene.movers_at(tau);
            let mut any = false;
            // (i, j) is a cell: it indexes the labels, the trig tables and the static checks.
            #[allow(clippy::needless_range_loop)]
            for i in (W - k)..=(W + k) {
                for j in (W - k)..=(W + k) {
                    let label = reached.inherited(i, j, &mean);
                    // Unreached unless it passes every check below.
                    next.set(i, j, 0);
                    if label == 0 {
                        continue;
                    }
                    let qc = q + Vec2::new(offset(i), offset(j)) * SEARCH_CELL;
                    if self
                        .q2_band
                        .is_some_and(|[lo, hi]| !(lo..=hi).contains(&qc.y))
                    {
                        continue;
                    }
                    let at = Trig::from_sin_cos(trig.q1[i], trig.q2[j]);
                    let preps = Prepared::links(&self.arm.link_segments_at(&at), self.arm.radius());
                    if statics[i][j] == 0 {
                        statics[i][j] = if scene.clear_of_statics(&preps, margin) {
                            1
                        } else {
                            2
                        };
                    }
                    if statics[i][j] == 2 || !scene.clear_of(&preps, &movers, margin) {
                        continue;
                    }
                    let e = qc - goal;
                    let cost = e.x.abs() + e.y.abs();
                    let found = |tier: u8| Best {
                        layer: k,
                        tier,
                        cost,
                        label,
                        cell: (i, j),
                    };
                    // Evasion's ranking: a deeper layer, then (in the last layer) a higher
                    // hold tier, then a nearer cell. Before the last layer every best has
                    // tier 0, so there it is the deepest layer, then the nearest.
                    let beats = |tier: u8| {
                        best.is_none_or(|b| {
                            b.layer < k || tier > b.tier || (tier == b.tier && cost < b.cost)
                        })
                    };
                    match aim {
                        Aim::Return => {
                            // Any layer; the earliest on ties (strictly nearer only). The
                            // cell, held still, must stay clear of the movers to the last
                            // layer and SEARCH_HOLD beyond it.
                            let rest = (layers - k) as f64 * dt + SEARCH_HOLD;
                            if best.is_none_or(|b| cost < b.cost)
                                && holds(scene, &preps, tau, rest, margin)
                            {
                                best = Some(found(0));
                            }
                        }
                        Aim::Evade if k == layers => {
                            // A cell that cannot beat the best of its layer is not needed
                            // (nothing grows from the last layer): its hold is not checked
                            // past what could matter.
                            if !beats(LONG) {
                                continue;
                            }
                            let tier = hold_tier(scene, &preps, tau, margin);
                            if tier == 0 || !beats(tier) {
                                continue;
                            }
                            best = Some(found(tier));
                        }
                        Aim::Evade => {
                            if beats(0) {
                                best = Some(found(0));
                            }
                        }
                    }
                    next.set(i, j, label);
                    any = true;
                }
            }
            if !any {
                break;
            }
            depth = k;
            core::mem::swap(&mut reached, &mut next);
        }
        if whole && depth < layers {
            return Err(Miss::Leave);
        }
        let Some(Best {
            label,
            cell: (i, j),
            ..
        }) = best
        else {
            // Return's aim keeps only the cells that hold: none did.
            return Err(match aim {
                Aim::Return => Miss::Swept,
                Aim::Evade => Miss::Leave,
            });
        };
        let step = step_of(label);
        if aim == Aim::Return && step == (0, 0) {
            return Err(Miss::Leave);
        }
        Ok(Plan {
            step,
            target: (i as i64 - W as i64, j as i64 - W as i64),
            through: depth == layers,
        })
    }
}

/// Why a search gives no velocity to track.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Miss {
    /// The arm is left to its controller: (evasion's aim) no first step is free, or
    /// (return's aim) the goal pose is within the first margin of a static obstacle or the
    /// step is to stay.
    Leave,
    /// Return's aim: the last pass has no cell that, held still, stays clear of the movers
    /// (none holds, or none is reached): the movers will sweep every place a course could
    /// lead to. The caller asks evasion's search for a course through every layer before
    /// it leaves the arm to its controller.
    Swept,
}

/// The best cell of a pass so far.
#[derive(Clone, Copy)]
struct Best {
    /// Its layer `k`.
    layer: usize,
    /// Its hold tier (evasion's last layer: [`SHORT`] or [`LONG`]; 0 elsewhere).
    tier: u8,
    /// Its goal distance `|q - q_d|_1` (rad).
    cost: f64,
    /// Its label (the first step of a course to it).
    label: u8,
    /// Its indices in the grid.
    cell: (usize, usize),
}

/// A pass's choice, in cells from the arm's: the first step (each joint -1, 0 or 1) of a
/// course to the chosen cell `target`, and whether the pass reached the last layer (for
/// evasion's aim, whose cell is in the deepest layer, whether the course goes through every
/// layer; return's cell may lie in an earlier layer).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Plan {
    step: (i64, i64),
    target: (i64, i64),
    through: bool,
}

/// A search's answer: the joint velocity (rad/s) to track, the search speed times the first
/// step, and [`Plan`]'s `through` (evasion's aim: whether its course goes through every
/// layer, which its second pass need not; read only for evasion's aim).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Course {
    pub(crate) velocity: Vec2,
    pub(crate) through: bool,
}

/// `(sin, cos)` of each joint at each cell offset: `q1[i]` of `q.x + offset(i) h`, `q2[j]`
/// of `q.y + offset(j) h`.
struct Tables {
    q1: [(f64, f64); N],
    q2: [(f64, f64); N],
}

/// Evasion's hold tiers: a last-layer cell that, held still, stays clear of the movers
/// [`SEARCH_HOLD`] seconds (`SHORT`) or [`SEARCH_LONG_HOLD`] (`LONG`); 0 for less.
const SHORT: u8 = 1;
const LONG: u8 = 2;

/// The hold tier of a last-layer cell at `tau` (s): 0, [`SHORT`] or [`LONG`] as it stays
/// `margin` clear of the movers at `tau + n HOLD_STEP` for every `n` up to
/// `SEARCH_HOLD / HOLD_STEP` (12), or up to `SEARCH_LONG_HOLD / HOLD_STEP` (32).
fn hold_tier(scene: &Scene<'_>, preps: &[Prepared; 2], tau: f64, margin: f64) -> u8 {
    let short = (SEARCH_HOLD / HOLD_STEP) as usize;
    let long = (SEARCH_LONG_HOLD / HOLD_STEP) as usize;
    match held_steps(scene, preps, tau, long, margin) {
        n if n == long => LONG,
        n if n >= short => SHORT,
        _ => 0,
    }
}

/// Whether a cell, held still, stays `margin` clear of the movers at `tau + n HOLD_STEP`
/// for `n = 1..=floor(seconds / HOLD_STEP)` (return's chosen cell).
fn holds(scene: &Scene<'_>, preps: &[Prepared; 2], tau: f64, seconds: f64, margin: f64) -> bool {
    let steps = (seconds / HOLD_STEP) as usize;
    held_steps(scene, preps, tau, steps, margin) == steps
}

/// How many of the checks at `tau + n HOLD_STEP`, `n = 1..=steps`, a cell held still
/// passes before the first it fails (`margin` clear of the movers): `steps` if all.
fn held_steps(
    scene: &Scene<'_>,
    preps: &[Prepared; 2],
    tau: f64,
    steps: usize,
    margin: f64,
) -> usize {
    (1..=steps)
        .take_while(|&n| {
            scene.clear_of(preps, &scene.movers_at(tau + n as f64 * HOLD_STEP), margin)
        })
        .count()
}

#[cfg(test)]
mod tests;
