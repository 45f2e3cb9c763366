//! Tests of [`super`]: the evasion search and return's search against a reference written
//! independently (layer sets kept whole, parry's separations).

use std::collections::BTreeSet;

use super::labels::STEPS;
use super::*;
use crate::geometry::capsule::LinkCapsule;
use crate::geometry::distance::capsule_obstacle_parry;
use crate::geometry::motion::Motion;
use crate::test_rng::uniform;

type Cell = (i64, i64);
/// A pass of return's reference: its layer sets, margin (m) and choice (cell, layer).
type Pass = (Vec<BTreeSet<Cell>>, f64, Option<(Cell, usize)>);

/// The reference: layer sets kept whole (`BTreeSet`s), every pair separated by parry
/// at the obstacle's true pose `t + tau` (the movers move as sensed).
struct Reference<'a> {
    arm: &'a TwoLinkArm,
    band: [f64; 2],
    obstacles: &'a [Obstacle],
    t: f64,
    q: Vec2,
    dt: f64,
    layers: usize,
    /// Whether a last-layer cell must hold for 3 s (evasion's aim; return's holds its
    /// chosen cell instead).
    last_hold: bool,
}

impl Reference<'_> {
    fn pose(&self, c: Cell) -> Vec2 {
        self.q + Vec2::new(c.0 as f64, c.1 as f64) * SEARCH_CELL
    }

    fn clear_at(&self, c: Cell, tau: f64, margin: f64, movers_only: bool) -> bool {
        let segments = self.arm.link_segments(self.pose(c));
        self.obstacles.iter().all(|o| {
            let moving = o.motion() != &Motion::Static;
            if movers_only && !moving {
                return true;
            }
            let at = if moving { self.t + tau } else { self.t };
            segments.iter().all(|s| {
                let cap = LinkCapsule::from_segment(s, self.arm.radius());
                capsule_obstacle_parry(&cap, o, at)
                    .unwrap()
                    .signed_distance()
                    >= margin
            })
        })
    }

    fn free(&self, c: Cell, k: usize, margin: f64) -> bool {
        let (lo, hi) = (self.band[0], self.band[1]);
        let q2 = self.pose(c).y;
        let tau = k as f64 * self.dt;
        let last = k == self.layers;
        q2 >= lo
            && q2 <= hi
            && self.clear_at(c, tau, margin, false)
            && (!last || !self.last_hold || self.holds(c, tau, 12, margin))
    }

    /// Whether cell `c`, held still from `tau`, stays `margin` clear of the movers at
    /// `tau + 0.25 n`, `n = 1..=steps`.
    fn holds(&self, c: Cell, tau: f64, steps: usize, margin: f64) -> bool {
        (1..=steps).all(|n| self.clear_at(c, tau + n as f64 * 0.25, margin, true))
    }

    fn grow(
        &self,
        from: &BTreeSet<Cell>,
        k: usize,
        margin: f64,
        within: Option<&BTreeSet<Cell>>,
    ) -> BTreeSet<Cell> {
        let mut out = BTreeSet::new();
        for &(i, j) in from {
            for (di, dj) in STEPS {
                let c = (i + di, j + dj);
                let ok = match within {
                    Some(r) => r.contains(&c),
                    None => self.free(c, k, margin),
                };
                if ok {
                    out.insert(c);
                }
            }
        }
        out
    }

    /// The layer sets `R_1..R_d` up to the deepest non-empty one.
    fn layers(&self, margin: f64) -> Vec<BTreeSet<Cell>> {
        let mut sets: Vec<BTreeSet<Cell>> = Vec::new();
        let mut cur: BTreeSet<Cell> = [(0, 0)].into();
        for k in 1..=self.layers {
            let next = self.grow(&cur, k, margin, None);
            if next.is_empty() {
                break;
            }
            sets.push(next.clone());
            cur = next;
        }
        sets
    }
}

/// The search's choice is a first step of a course that reaches the deepest layer the
/// reference reaches, ending at the reference's best cell there: of the cells that, held
/// still, stay clear of the movers 8 s more if any (else 3 s), the nearest to the goal;
/// `None` exactly when the reference has no free first step; the whole-horizon pass is
/// taken exactly when the reference reaches the last layer at 0.16 m.
#[test]
fn space_time_search_steps_onto_a_deepest_course_a_reference_search_finds() {
    let arm = TwoLinkArm::paper()
        .with_torque_limits([150.0, 40.0])
        .unwrap();
    let band = [-2.55, 2.55];
    let search = SpaceTime {
        arm: &arm,
        q2_band: Some(band),
        speed: 1.2,
    };
    let mut seed = 0x2545_f491_4f6c_dd1d;
    let (mut whole, mut deepest, mut none, mut moved, mut held_away, mut ties) = (0, 0, 0, 0, 0, 0);
    let mut shallow = 0;
    for case in 0..400 {
        let q = Vec2::new(uniform(&mut seed, -3.0, 3.0), uniform(&mut seed, -2.4, 2.4));
        let goal = Vec2::new(uniform(&mut seed, -2.0, 2.0), uniform(&mut seed, -1.5, 1.5));
        let horizon = uniform(&mut seed, 0.4, 1.6);
        let tip = arm.link_segments(q)[1].1;
        let mut velocity = [Vec2::zeros(); TRACKED];
        let obstacles: Vec<Obstacle> = (0..3)
            .map(|j| {
                let at = Point::new(
                    tip.x + uniform(&mut seed, -0.8, 0.8),
                    tip.y + uniform(&mut seed, -0.8, 0.8),
                );
                let o = if j == 2 {
                    let half = Vec2::new(uniform(&mut seed, 0.05, 0.3), 0.08);
                    Obstacle::boxed(at, half, uniform(&mut seed, 0.0, 3.0)).unwrap()
                } else {
                    Obstacle::disk(at, uniform(&mut seed, 0.05, 0.2)).unwrap()
                };
                if j < 2 {
                    let u = (tip - at) * uniform(&mut seed, 0.2, 0.8);
                    velocity[j] = u;
                    o.with_motion(Motion::constant_velocity(u).unwrap())
                        .unwrap()
                } else {
                    o
                }
            })
            .collect();
        let t = 0.0;
        let scene = Scene::new(&obstacles, t, &|_| true, &velocity);
        let chosen = search.plan(&scene, q, goal, horizon, Aim::Evade);
        assert_eq!(
            search.search(&scene, q, goal, horizon, Aim::Evade),
            chosen.map(|p| Course {
                velocity: Vec2::new(p.step.0 as f64, p.step.1 as f64) * 1.2,
                through: p.through
            })
        );
        // Evasion's aim never answers Swept (that is return's).
        assert!(
            chosen != Err(Miss::Swept),
            "case {case}: evasion answered Swept"
        );
        let dt = SEARCH_CELL / 1.2;
        let reference = Reference {
            arm: &arm,
            band,
            obstacles: &obstacles,
            t,
            q,
            dt,
            layers: ((horizon / dt).ceil() as usize).clamp(1, W),
            last_hold: true,
        };
        let at_whole = reference.layers(EVADE_MARGINS[0]);
        let (sets, margin) = if at_whole.len() == reference.layers {
            whole += 1;
            (at_whole, EVADE_MARGINS[0])
        } else {
            (reference.layers(EVADE_MARGINS[1]), EVADE_MARGINS[1])
        };
        let Some(last) = sets.last() else {
            none += 1;
            assert_eq!(
                chosen,
                Err(Miss::Leave),
                "case {case}: no free first step, yet {chosen:?}"
            );
            continue;
        };
        deepest += usize::from(margin == EVADE_MARGINS[1]);
        let cost = |c: Cell| {
            let e = reference.pose(c) - goal;
            e.x.abs() + e.y.abs()
        };
        // The last layer's cells that hold 8 s (32 steps of 0.25 s) if any, else all of
        // them (each holds 3 s: `free`'s last-layer test).
        let tau = sets.len() as f64 * dt;
        let long: BTreeSet<Cell> = if sets.len() == reference.layers {
            last.iter()
                .copied()
                .filter(|&c| reference.holds(c, tau, 32, margin))
                .collect()
        } else {
            BTreeSet::new()
        };
        let pool = if long.is_empty() { last } else { &long };
        let nearest =
            |set: &BTreeSet<Cell>| set.iter().map(|&c| cost(c)).fold(f64::INFINITY, f64::min);
        let best = nearest(pool);
        // The first cell at that cost in scan order (a BTreeSet of (i, j) iterates so).
        let first = pool.iter().copied().find(|&c| cost(c) == best);
        // Not vacuous: the long hold changes the choice, and ties occur.
        held_away += usize::from(!long.is_empty() && best > nearest(last));
        ties += usize::from(pool.iter().filter(|&&c| cost(c) == best).count() > 1);
        let Plan {
            step,
            target,
            through,
        } = chosen.unwrap_or_else(|_| panic!("case {case}: the reference has a course"));
        assert_eq!(
            through,
            sets.len() == reference.layers,
            "case {case}: through {through}, the reference's depth {} of {}",
            sets.len(),
            reference.layers
        );
        shallow += usize::from(!through);
        moved += usize::from(step != (0, 0));
        assert_eq!(
            Some(target),
            first,
            "case {case}: chose {target:?} at cost {}, the best is {best} (depth {}, {} hold 8 s)",
            cost(target),
            sets.len(),
            long.len()
        );
        // Follow the chosen step through the reference's layers to the chosen cell.
        let mut from: BTreeSet<Cell> = [step].into_iter().filter(|c| sets[0].contains(c)).collect();
        for set in &sets[1..] {
            from = reference.grow(&from, 0, margin, Some(set));
        }
        assert!(
            from.contains(&target),
            "case {case}: step {step:?} does not lead to {target:?}"
        );
    }
    // Not vacuous: both passes, steps other than holding still, and choices the long hold
    // moved away from the nearest cell.
    assert!(
        whole > 50
            && deepest > 50
            && moved > 50
            && held_away > 20
            && ties > 5
            && shallow > 5
            && none > 5,
        "{whole} whole, {deepest} deepest, {none} none, {moved} moved, {held_away} held away, \
         {ties} ties, {shallow} not through every layer"
    );
}

/// Return's choice by the reference at `margin`: the layer sets and, if any, the cell
/// nearest the goal over every layer (the earliest on ties) among those that, held still,
/// stay clear of the movers to the last layer and 3 s beyond, with its layer.
fn return_target(
    reference: &Reference<'_>,
    goal: Vec2,
    margin: f64,
) -> (Vec<BTreeSet<Cell>>, Option<(Cell, usize)>) {
    let sets = reference.layers(margin);
    let cost = |c: Cell| {
        let e = reference.pose(c) - goal;
        e.x.abs() + e.y.abs()
    };
    let target = sets
        .iter()
        .enumerate()
        .flat_map(|(k, set)| set.iter().map(move |&c| (c, k + 1)))
        .filter(|&(c, k)| reference.holds(c, k as f64 * reference.dt, W - k + 12, margin))
        .min_by(|a, b| cost(a.0).total_cmp(&cost(b.0)).then(a.1.cmp(&b.1)));
    (sets, target)
}

/// Whether a course through `sets` from `first_step` (a cell of layer 1) is at `target`
/// at layer `k`.
fn reaches(
    reference: &Reference<'_>,
    sets: &[BTreeSet<Cell>],
    margin: f64,
    first_step: Cell,
    (target, k): (Cell, usize),
) -> bool {
    if !sets[0].contains(&first_step) {
        return false;
    }
    let mut from: BTreeSet<Cell> = [first_step].into_iter().collect();
    for set in &sets[1..k] {
        from = reference.grow(&from, 0, margin, Some(set));
    }
    from.contains(&target)
}

/// Return's search: `None` when the goal pose is within the first margin of a static
/// obstacle; else the first pass (0.12 m) answers when a course goes through every layer
/// and its choice is a step, the second (0.06 m) otherwise. A pass's choice is the
/// reference's [`return_target`]: `None` when there is none or it is the arm's own cell
/// (a stay), else a first step from which a course through the reference's layers is at
/// that cell at its layer (a shortest way to it, around the obstacles if need be); with
/// movers that course may begin with a stay, which the search also answers with `None`.
/// Static scenes, then scenes with movers heading for the arm.
#[test]
fn return_search_steps_onto_a_shortest_course_to_the_cell_nearest_the_goal() {
    let arm = TwoLinkArm::paper()
        .with_torque_limits([150.0, 40.0])
        .unwrap();
    let band = [-2.55, 2.55];
    let speed = 0.6;
    let search = SpaceTime {
        arm: &arm,
        q2_band: Some(band),
        speed,
    };
    let horizon = W as f64 * SEARCH_CELL / speed;
    let mut seed = 0x6a09_e667_f3bc_c908;
    let (mut goal_blocked, mut home, mut moved, mut detours, mut second, mut waits) =
        (0, 0, 0, 0, 0, 0);
    let (mut swept, mut swept_reached) = (0, 0);
    for case in 0..100 {
        let with_movers = case >= 60;
        let q = Vec2::new(uniform(&mut seed, -3.0, 3.0), uniform(&mut seed, -2.4, 2.4));
        let goal = q + Vec2::new(uniform(&mut seed, -2.5, 2.5), uniform(&mut seed, -2.0, 2.0));
        let mid = arm.link_segments((q + goal) * 0.5)[1].1;
        let tip = arm.link_segments(q)[1].1;
        let mut velocity = [Vec2::zeros(); TRACKED];
        let goal_tip = arm.link_segments(goal)[1].1;
        let obstacles: Vec<Obstacle> = (0..if with_movers { 5 } else { 3 })
            .map(|j| {
                let at = Point::new(
                    mid.x + uniform(&mut seed, -0.6, 0.6),
                    mid.y + uniform(&mut seed, -0.6, 0.6),
                );
                if j == 2 {
                    let half = Vec2::new(uniform(&mut seed, 0.05, 0.3), 0.08);
                    Obstacle::boxed(at, half, uniform(&mut seed, 0.0, 3.0)).unwrap()
                } else if j >= 3 {
                    // Movers from 0.8-2 m away heading for the arm's tip (j = 3) and for
                    // the goal pose's tip (j = 4, arriving in 3-8 s: after a course could
                    // be there, before the hold ends).
                    let aim = if j == 3 { tip } else { goal_tip };
                    let dir =
                        Vec2::new(uniform(&mut seed, -1.0, 1.0), uniform(&mut seed, -1.0, 1.0));
                    let d = uniform(&mut seed, 0.8, 2.0);
                    let from = aim + dir.normalize() * d;
                    let speed = if j == 3 {
                        uniform(&mut seed, 0.1, 0.4)
                    } else {
                        d / uniform(&mut seed, 3.0, 8.0)
                    };
                    let u = (aim - from).normalize() * speed;
                    velocity[j] = u;
                    Obstacle::disk(from, uniform(&mut seed, 0.08, 0.15))
                        .unwrap()
                        .with_motion(Motion::constant_velocity(u).unwrap())
                        .unwrap()
                } else {
                    Obstacle::disk(at, uniform(&mut seed, 0.05, 0.2)).unwrap()
                }
            })
            .collect();
        let scene = Scene::new(&obstacles, 0.0, &|_| true, &velocity);
        let chosen = search.search(&scene, q, goal, horizon, Aim::Return);
        let reference = Reference {
            arm: &arm,
            band,
            obstacles: &obstacles,
            t: 0.0,
            q,
            dt: SEARCH_CELL / speed,
            layers: W,
            last_hold: false,
        };
        let goal_clear = arm.link_segments(goal).iter().all(|s| {
            obstacles
                .iter()
                .filter(|o| o.motion() == &Motion::Static)
                .all(|o| {
                    let cap = LinkCapsule::from_segment(s, arm.radius());
                    capsule_obstacle_parry(&cap, o, 0.0)
                        .unwrap()
                        .signed_distance()
                        >= RETURN_MARGINS[0]
                })
        });
        if !goal_clear {
            goal_blocked += 1;
            assert_eq!(
                chosen,
                Err(Miss::Leave),
                "case {case}: the goal is blocked, yet {chosen:?}"
            );
            continue;
        }
        // Each pass in order: (sets, margin, target); the first only with a course
        // through every layer.
        let mut passes: Vec<Pass> = Vec::new();
        let (sets, target) = return_target(&reference, goal, RETURN_MARGINS[0]);
        if sets.len() == W {
            passes.push((sets, RETURN_MARGINS[0], target));
        }
        let (sets, target) = return_target(&reference, goal, RETURN_MARGINS[1]);
        passes.push((sets, RETURN_MARGINS[1], target));
        // What a pass may answer: None (no target, home, or a course that must begin
        // with a stay) or a step onto a course to its target.
        let moves = |(sets, margin, target): &Pass, step: Cell| {
            target.is_some_and(|t| t.0 != (0, 0) && reaches(&reference, sets, *margin, step, t))
        };
        let may_stay = |(sets, margin, target): &Pass| {
            target.is_none_or(|t| t.0 == (0, 0) || reaches(&reference, sets, *margin, (0, 0), t))
        };
        match chosen.map(|c| c.velocity) {
            Ok(v) => {
                let step = ((v.x / speed).round() as i64, (v.y / speed).round() as i64);
                assert!(step != (0, 0), "case {case}: a stay is not a step");
                // The first pass answers, or it had nothing to say and the second does.
                let first = &passes[0];
                let by_second = passes.len() == 2 && may_stay(first) && moves(&passes[1], step);
                assert!(
                    moves(first, step) || by_second,
                    "case {case}: step {step:?} leads to neither pass's target"
                );
                second += usize::from(!moves(first, step));
                moved += 1;
                let (_, _, target) = if moves(first, step) {
                    first
                } else {
                    &passes[1]
                };
                let (cell, k) = target.unwrap();
                detours += usize::from(k > cell.0.abs().max(cell.1.abs()) as usize);
            }
            Err(miss) => {
                assert!(
                    passes.iter().all(may_stay),
                    "case {case}: {miss:?}, yet a pass has a course: {:?}",
                    passes.iter().map(|p| p.2).collect::<Vec<_>>()
                );
                // Swept exactly when the last pass has no cell that holds.
                let none_holds = passes.last().is_some_and(|p| p.2.is_none());
                assert_eq!(
                    miss == Miss::Swept,
                    none_holds,
                    "case {case}: {miss:?}, the last pass's target {:?}",
                    passes.last().map(|p| p.2)
                );
                swept += usize::from(none_holds);
                // Of those, cells reached and none held (not merely no free first step).
                swept_reached +=
                    usize::from(none_holds && passes.last().is_some_and(|p| !p.0.is_empty()));
                let homed = passes.iter().any(|p| p.2.is_some_and(|t| t.0 == (0, 0)));
                home += usize::from(homed);
                waits += usize::from(!homed && with_movers);
            }
        }
    }
    // Not vacuous: blocked goals, moves, ways around obstacles, and movers.
    assert!(
        goal_blocked > 2 && moved > 20 && detours > 2 && swept_reached > 0,
        "{goal_blocked} goals blocked, {home} at home, {moved} moved ({second} by the second \
         pass), {detours} detours, {waits} waits, {swept} swept ({swept_reached} with cells reached)"
    );
}

/// The inheritance rule as first written: every predecessor's distance computed, bounds
/// checked, in [`STEPS`] order (the reference of [`Labels::inherited`]'s shortcuts).
fn inherited_in_full(reached: &[[u8; N]; N], i: usize, j: usize, k: usize) -> u8 {
    let (mi, mj) = (offset(i) / k as f64, offset(j) / k as f64);
    let mut best: Option<(f64, u8)> = None;
    for (di, dj) in STEPS {
        let (pi, pj) = (i as i64 + di, j as i64 + dj);
        if !(0..N as i64).contains(&pi) || !(0..N as i64).contains(&pj) {
            continue;
        }
        let label = match reached[pi as usize][pj as usize] {
            0 => continue,
            START => 1 + 3 * (i as i64 - W as i64 + 1) as u8 + (j as i64 - W as i64 + 1) as u8,
            l => l,
        };
        let (si, sj) = step_of(label);
        let (si, sj) = (si as f64 - mi, sj as f64 - mj);
        let d = si * si + sj * sj;
        if best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, label));
        }
    }
    best.map_or(0, |(_, l)| l)
}

#[test]
fn a_cells_inherited_label_is_the_full_rules_on_random_layers() {
    let mut seed = 0x3c6e_f372_fe94_f82b;
    let mut nonzero = 0;
    for case in 0..400 {
        let k = 1 + case % W;
        // Layer k - 1's labels: sparse, dense, or patches of one label, as a search makes.
        let density = [0.1, 0.5, 0.95][case % 3];
        let mut full = [[0u8; N]; N];
        let mut grid = Labels::EMPTY;
        if k == 1 {
            full[W][W] = START;
            grid.set(W, W, START);
        } else {
            let r = k - 1;
            let patch = 1 + (uniform(&mut seed, 0.0, 9.0) as u8).min(8);
            // (i, j) is a cell of both grids.
            #[allow(clippy::needless_range_loop)]
            for i in (W - r)..=(W + r) {
                for j in (W - r)..=(W + r) {
                    if uniform(&mut seed, 0.0, 1.0) < density {
                        let l = if case % 2 == 0 {
                            patch
                        } else {
                            1 + (uniform(&mut seed, 0.0, 9.0) as u8).min(8)
                        };
                        full[i][j] = l;
                        grid.set(i, j, l);
                    }
                }
            }
        }
        let mean = Means::of_layer(k);
        for i in (W - k)..=(W + k) {
            for j in (W - k)..=(W + k) {
                let want = inherited_in_full(&full, i, j, k);
                assert_eq!(
                    grid.inherited(i, j, &mean),
                    want,
                    "case {case}, layer {k}, cell ({i}, {j})"
                );
                nonzero += usize::from(want != 0);
            }
        }
    }
    assert!(nonzero > 10_000, "only {nonzero} cells inherited a label");
}
