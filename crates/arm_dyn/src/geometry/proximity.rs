//! What the controllers sense: the nearest obstacle to each link, the per-joint
//! distance and side (docs/design.md sections 1 and 3), and the signed clipped distance of
//! eq. (11).
//!
//! Frames: base frame, x right, y up, metres. Links are given as segments
//! `[(base, elbow), (elbow, tip)]` (link 1, link 2) plus one capsule radius, so this
//! module needs nothing from the arm model.
//!
//! # Side convention
//!
//! A positive (counter-clockwise) torque at joint `i` turns the links it drives about
//! the joint axis `J_i`; a point `p` of those links moves along `rot90(p - J_i)`, with
//! `rot90(x, y) = (-y, x)`. The obstacle is on the *left* when that motion approaches
//! it: `rot90(p - J_i) . (o - p) = cross(p - J_i, o - p) > 0`, with `o` the closest point
//! of the obstacle, and then `side = -1` (eq. 11's `d < 0`); when the cross is `< 0` it
//! is on the *right* (`side = +1`).
//!
//! The implementation evaluates `cross(p - J_i, n)` with `n` the [`Separation::normal`]:
//! whenever the link's axis is outside the obstacle `n = (o - p)/|o - p|`, so the sign is
//! exactly docs/design.md's; when the axis is inside the obstacle (`o - p` meaningless) `n` is the
//! direction of the minimum translation. Degenerate cases, deterministic:
//! * `p == J_i` (the closest point is the joint itself, e.g. an obstacle behind the
//!   elbow for joint 2): `p - J_i` is replaced by the link's direction `b - a`, the
//!   limit of `p - J_i` as `p` approaches the joint along the link;
//! * the cross product is exactly 0 (the obstacle lies straight along the ray from the
//!   joint through `p`, where joint motion neither approaches nor recedes): right,
//!   `side = +1`. Measure-zero, and it does not flip under mirroring.

use crate::error::ArmError;
use crate::geometry::capsule::LinkCapsule;
use crate::geometry::distance::{lower_bound, quick, separation_prepared, Prepared, Quick};
use crate::geometry::math::cross;
use crate::geometry::obstacle::Obstacle;
use crate::geometry::separation::Separation;
use crate::model::state::{Point, Vec2};

/// The nearest obstacle to one link.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LinkProximity {
    /// Index of the obstacle in the slice given to [`sense`].
    pub obstacle: usize,
    /// Its separation from the link's capsule.
    pub separation: Separation,
}

/// The nearest sensed obstacle to each link at one time: `links[0]` for link 1
/// (base-elbow), `links[1]` for link 2 (elbow-tip); `None` when no obstacle is within
/// the sensing range.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Proximity {
    /// Per link.
    pub links: [Option<LinkProximity>; 2],
}

/// Running minimum of the signed distance among sensed obstacles for one link: only the
/// index, pose and signed distance during the scan (updated with selects, not branches:
/// which obstacle is nearest changes from tick to tick and would defeat the branch
/// predictor); the winner's full separation is computed once at the end unless it was
/// already computed and kept here: the likely winner's by [`scan`]'s pass 2, or a
/// polygon's by parry in pass 3.
#[derive(Clone, Copy)]
struct Nearest {
    /// Index of the nearest so far; `usize::MAX` while none.
    index: usize,
    /// Its position.
    position: Point,
    /// Its signed distance (`INFINITY` while none).
    signed: f64,
    /// A full separation already computed, valid for obstacle `full_index`.
    full: Option<Separation>,
    full_index: usize,
}

impl Nearest {
    const NONE: Self = Self {
        index: usize::MAX,
        position: Point::new(0.0, 0.0),
        signed: f64::INFINITY,
        full: None,
        full_index: usize::MAX,
    };

    /// Signed distance above which an obstacle can neither be sensed nor win.
    #[inline(always)]
    fn cutoff(&self, sensing_range: f64) -> f64 {
        sensing_range.min(self.signed)
    }

    /// Keeps obstacle `i` (signed distance `s`, posed at `position`) when sensed (gap
    /// `max(s, 0) <= sensing_range`) and nearer: a smaller signed distance, or an equal
    /// one and a lower index (obstacles are not visited in index order). Returns whether
    /// it was kept.
    #[inline(always)]
    fn offer(&mut self, i: usize, position: Point, s: f64, sensing_range: f64) -> bool {
        let gap = if s > 0.0 { s } else { 0.0 };
        let nearer = (s < self.signed) | ((s == self.signed) & (i < self.index));
        let take = (gap <= sensing_range) & nearer;
        self.index = if take { i } else { self.index };
        self.position = if take { position } else { self.position };
        self.signed = if take { s } else { self.signed };
        take
    }

    #[inline(always)]
    fn offer_quick(&mut self, i: usize, position: Point, q: Quick, sensing_range: f64) {
        match q {
            Quick::Signed(s) => {
                self.offer(i, position, s, sensing_range);
            }
            Quick::Full(sep) => {
                if self.offer(i, position, sep.signed_distance(), sensing_range) {
                    self.full = Some(sep);
                    self.full_index = i;
                }
            }
            Quick::Beyond => {}
        }
    }

    #[inline(always)]
    fn result(&self, prep: &Prepared, obstacles: &[Obstacle]) -> Option<LinkProximity> {
        let obstacle = obstacles.get(self.index)?;
        let separation = match self.full {
            Some(sep) if self.full_index == self.index => sep,
            _ => full_separation(prep, obstacle, self.position),
        };
        Some(LinkProximity {
            obstacle: self.index,
            separation,
        })
    }
}

/// The winner's separation, out of line (called at most twice per [`sense`]).
#[inline(never)]
fn full_separation(prep: &Prepared, obstacle: &Obstacle, position: Point) -> Separation {
    separation_prepared(prep, obstacle, position)
}

/// The non-disk obstacle with the smallest lower bound for one link, visited first in
/// full by [`scan`].
#[derive(Clone, Copy)]
struct Likely {
    /// Index; `usize::MAX` while none.
    index: usize,
    position: Point,
    /// Its lower bound (m; `INFINITY` while none).
    bound: f64,
}

impl Likely {
    const NONE: Self = Self {
        index: usize::MAX,
        position: Point::new(0.0, 0.0),
        bound: f64::INFINITY,
    };
}

/// The nearest sensed obstacle to each of `N` prepared capsules at time `t`, in three
/// passes over the obstacles (every choice below changes only the work, never the
/// result, which is the nearest by [`Nearest::offer`]'s rule):
///
/// 1. Pose every obstacle once. Disks: their exact signed distance (~5 ns, closed form).
///    Boxes and polygons: only the bounding-circle lower bound, remembering per capsule
///    the one with the smallest bound, the likely winner.
/// 2. Per capsule, the likely winner's whole separation (kept, so the usual winner is
///    computed once, not once to rank it and again for its witnesses), unless its
///    bound already exceeds the best disk or the sensing range.
/// 3. Only when there are two or more boxes/polygons: the others, posed again, each
///    skipped when its bounding circle is beyond the best distance so far (usually the
///    likely winner's) and else ranked by signed distance alone.
///
/// Then the winners' whole separations where not kept (a disk, or a winner of pass 3).
#[inline(always)]
fn scan<const N: usize>(
    preps: &[Prepared; N],
    obstacles: &[Obstacle],
    t: f64,
    sensing_range: f64,
) -> [Option<LinkProximity>; N] {
    let mut nearest = [Nearest::NONE; N];
    let mut likely = [Likely::NONE; N];
    let mut others = 0usize;
    for (i, obstacle) in obstacles.iter().enumerate() {
        let position = obstacle.position_at(t);
        if obstacle.collider().is_disk() {
            for (prep, near) in preps.iter().zip(nearest.iter_mut()) {
                let q = quick(prep, obstacle, position, near.cutoff(sensing_range));
                near.offer_quick(i, position, q, sensing_range);
            }
        } else {
            others += 1;
            for (prep, l) in preps.iter().zip(likely.iter_mut()) {
                let bound = lower_bound(prep, obstacle, position);
                if bound < l.bound {
                    *l = Likely {
                        index: i,
                        position,
                        bound,
                    };
                }
            }
        }
    }
    for ((prep, near), l) in preps.iter().zip(nearest.iter_mut()).zip(likely.iter()) {
        if let Some(obstacle) = obstacles.get(l.index) {
            if l.bound <= near.cutoff(sensing_range) {
                let sep = full_separation(prep, obstacle, l.position);
                near.offer_quick(l.index, l.position, Quick::Full(sep), sensing_range);
            }
        }
    }
    if others > 1 {
        for (i, obstacle) in obstacles.iter().enumerate() {
            if obstacle.collider().is_disk() {
                continue;
            }
            let position = obstacle.position_at(t);
            for ((prep, near), l) in preps.iter().zip(nearest.iter_mut()).zip(likely.iter()) {
                if i != l.index {
                    let q = quick(prep, obstacle, position, near.cutoff(sensing_range));
                    near.offer_quick(i, position, q, sensing_range);
                }
            }
        }
    }
    let mut out = [None; N];
    for ((o, near), prep) in out.iter_mut().zip(nearest.iter()).zip(preps.iter()) {
        *o = near.result(prep, obstacles);
    }
    out
}

/// The nearest obstacle to each link at time `t` (s) among those whose gap
/// ([`Separation::distance`]) is `<= sensing_range` (m; `f64::INFINITY` = unlimited,
/// overlapping obstacles are always sensed; NaN senses nothing).
///
/// "Nearest" = smallest signed distance (so the deepest of several overlapping
/// obstacles); ties go to the lower obstacle index. `segments` = `[(base, elbow),
/// (elbow, tip)]` (m, finite), `radius` the links' capsule radius (m, >= 0).
/// The separations are exactly those of [`crate::geometry::distance::capsule_obstacle`].
///
/// Cost: disks exactly (closed form, ~5 ns per link); per link the box or polygon with
/// the nearest bounding circle in full (closed form for boxes, parry for polygons); the
/// other boxes and polygons only when their bounding circle is nearer than the best so
/// far (then posed a second time: keep motions cheap, and list the obstacles that matter
/// most as disks or boxes). No allocation. About 120 ns for 2 links x 4 disks/boxes
/// (benches/geometry.rs).
pub fn sense(
    segments: &[(Point, Point); 2],
    radius: f64,
    obstacles: &[Obstacle],
    t: f64,
    sensing_range: f64,
) -> Proximity {
    Proximity {
        links: scan(
            &Prepared::links(segments, radius),
            obstacles,
            t,
            sensing_range,
        ),
    }
}

/// The nearest obstacle to one capsule at time `t` (same rules and method as [`sense`]).
pub fn nearest_to_capsule(
    capsule: &LinkCapsule,
    obstacles: &[Obstacle],
    t: f64,
    sensing_range: f64,
) -> Option<LinkProximity> {
    let [near] = scan(&[Prepared::new(capsule)], obstacles, t, sensing_range);
    near
}

/// The obstacle nearest to the point `p` (m) at time `t` and the separation
/// (`distance` = the point's clearance, 0 inside; e.g. the end effector's distance to
/// the nearest obstacle, docs/design.md section 5's figures). `None` without obstacles.
pub fn nearest_to_point(p: Point, obstacles: &[Obstacle], t: f64) -> Option<LinkProximity> {
    nearest_to_capsule(&LinkCapsule::point(p), obstacles, t, f64::INFINITY)
}

/// Each link's clearance (m): the gap between its capsule and the nearest obstacle at
/// time `t`, 0 when touching or overlapping, `f64::INFINITY` without obstacles.
pub fn link_clearances(
    segments: &[(Point, Point); 2],
    radius: f64,
    obstacles: &[Obstacle],
    t: f64,
) -> [f64; 2] {
    let p = sense(segments, radius, obstacles, t, f64::INFINITY);
    p.links
        .map(|l| l.map_or(f64::INFINITY, |l| l.separation.distance))
}

/// The distance one joint controller sees (docs/design.md section 3).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct JointDistance {
    /// `d_o` (m): gap between the link capsule and the obstacle, >= 0 (0 when touching or
    /// overlapping).
    pub clearance: f64,
    /// -1.0 when the obstacle is on the left of the joint (a positive torque moves the
    /// link toward it), +1.0 on the right (module docs).
    pub side: f64,
    /// Which link the nearest obstacle is nearest to: 0 (link 1) or 1 (link 2).
    pub link: usize,
    /// Index of the obstacle.
    pub obstacle: usize,
    /// `p` (m): closest point on that link's axis.
    pub point_on_link: Point,
    /// `o` (m): closest point on the obstacle's boundary.
    pub point_on_obstacle: Point,
}

/// The side (-1.0 left, +1.0 right) of an obstacle for the joint at `joint`, seen from
/// `point_on_link` on `link = (a, b)` with `normal` pointing from the link to the
/// obstacle. `sign` of `cross(p - J, n)`, negated; degenerate cases in the module docs.
#[inline]
pub fn side(joint: Point, link: &(Point, Point), point_on_link: Point, normal: Vec2) -> f64 {
    let r = point_on_link - joint;
    let lever = if r == Vec2::zeros() {
        link.1 - link.0
    } else {
        r
    };
    if cross(lever, normal) > 0.0 {
        -1.0
    } else {
        1.0
    }
}

#[inline]
fn joint_distance(
    joint: Point,
    segment: &(Point, Point),
    link: usize,
    lp: &LinkProximity,
) -> JointDistance {
    let s = &lp.separation;
    JointDistance {
        clearance: s.distance,
        side: side(joint, segment, s.point_on_link, s.normal),
        link,
        obstacle: lp.obstacle,
        point_on_link: s.point_on_link,
        point_on_obstacle: s.point_on_obstacle,
    }
}

/// Per-joint distances from a [`Proximity`] of the same `segments`.
///
/// * Joint 1 (axis at the base, `segments[0].0`) drives both links: it sees the nearer
///   (smaller signed distance; link 1 on ties) of the two links' nearest obstacles.
/// * Joint 2 (axis at the elbow, `segments[1].0`) sees link 2's nearest obstacle only.
///
/// `None` for a joint that senses no obstacle. No allocation.
#[inline]
pub fn joint_distances(
    segments: &[(Point, Point); 2],
    proximity: &Proximity,
) -> [Option<JointDistance>; 2] {
    let j1 = match (&proximity.links[0], &proximity.links[1]) {
        (Some(l1), Some(l2)) => {
            if l2.separation.signed_distance() < l1.separation.signed_distance() {
                Some((1, l2))
            } else {
                Some((0, l1))
            }
        }
        (Some(l1), None) => Some((0, l1)),
        (None, Some(l2)) => Some((1, l2)),
        (None, None) => None,
    };
    [
        j1.map(|(link, lp)| joint_distance(segments[0].0, &segments[link], link, lp)),
        proximity.links[1]
            .as_ref()
            .map(|lp| joint_distance(segments[1].0, &segments[1], 1, lp)),
    ]
}

/// Eq. (11) with the clearance clipped at zero (docs/design.md section 3):
/// `d = side * max(d_o - d_a, 0)` (m), `d_a` the minimum approach distance (m).
///
/// Keeps the IEEE sign of zero: within `d_a` the result is `-0.0` on the left and
/// `+0.0` on the right, and the fuzzy rule base reads the sign bit there
/// (`f64::is_sign_negative`).
#[inline]
pub fn signed_clipped_distance(jd: &JointDistance, d_a: f64) -> f64 {
    let excess = jd.clearance - d_a;
    // An explicit +0.0 (not `f64::max`, whose choice between -0.0 and +0.0 is unspecified).
    jd.side * if excess > 0.0 { excess } else { 0.0 }
}

/// Checks a sensing range (m): `>= 0`, `f64::INFINITY` for unlimited; NaN is refused.
/// The one check behind [`crate::sim::config::SimConfig::sensing_range`] and every front's
/// argument of that name.
pub fn check_sensing_range(range: f64) -> Result<f64, ArmError> {
    if range.is_nan() || range < 0.0 {
        return Err(ArmError::OutOfRange {
            name: "sensing_range",
            value: range,
            expected: ">= 0 (inf for unlimited)",
        });
    }
    Ok(range)
}

/// Checks minimum approach distances `d_a` (m) per joint: finite and `>= 0`; errors name
/// `names[i]` (the caller's key, e.g. `"d_a[1]"`).
pub fn check_approach(approach: [f64; 2], names: [&'static str; 2]) -> Result<[f64; 2], ArmError> {
    for i in 0..2 {
        crate::error::non_negative(names[i], approach[i])?;
    }
    Ok(approach)
}

/// The distance inputs of the fuzzy law for both joints, as the controller and the
/// trajectory report them: `d` the signed clipped distance of eq. (11)
/// ([`signed_clipped_distance`] with `approach[i]`), `clearance` the unclipped gap (m), and
/// `side` (-1 left, +1 right); for a joint that senses nothing `d` and `clearance` are
/// `f64::INFINITY` and `side` is 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DistanceInputs {
    /// Signed clipped distance per joint (m).
    pub d: [f64; 2],
    /// Clearance per joint (m).
    pub clearance: [f64; 2],
    /// Side per joint (-1, +1, or 0 when nothing is sensed).
    pub side: [f64; 2],
}

/// [`DistanceInputs`] from [`joint_distances`]'s result. No allocation.
pub fn distance_inputs(joints: &[Option<JointDistance>; 2], approach: [f64; 2]) -> DistanceInputs {
    let mut out = DistanceInputs {
        d: [f64::INFINITY; 2],
        clearance: [f64::INFINITY; 2],
        side: [0.0; 2],
    };
    for (i, j) in joints.iter().enumerate() {
        if let Some(j) = j {
            out.d[i] = signed_clipped_distance(j, approach[i]);
            out.clearance[i] = j.clearance;
            out.side[i] = j.side;
        }
    }
    out
}
