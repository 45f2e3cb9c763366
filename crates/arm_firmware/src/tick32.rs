//! The single-precision control tick (the M4F's FPU is single precision; f64 is software
//! on it): the same law and sensing as arm_dyn's f64 tick, every quantity in f32, maths
//! in the FPU ([`crate::fmath`]).
//!
//! Per tick, from the joint state `(q, qdot)` read at `t`:
//!
//! 1. `sin`, `cos` of `q1`, `q2` ([`crate::fmath::sin_cos`], f32 in the FPU), the addition formulas for `q1 + q2`,
//!    the link segments `base -> elbow -> tip` (arm_dyn `model/kinematics.rs`);
//! 2. each link's nearest obstacle (capsule of the arm's radius; unlimited range): a disk in
//!    closed form (point-segment distance, arm_dyn `capsule_disk.rs`), disks first; a box,
//!    skipped when its bounding circle is farther than the best so far, in closed form when
//!    separated (arm_dyn `capsule_box.rs`), else as the convex polygon of its corners
//!    through [`segment_polygon`] (arm_dyn `capsule_polygon_closed.rs`); ties go to the
//!    lower index, as in arm_dyn's `sense`;
//! 3. the joint distances and sides (arm_dyn `proximity::joint_distances`, `side`) and eq. (11)
//!    `d_i = side_i max(d_o,i - d_a,i, +0)`;
//! 4. eq. (17): `T = G(q) + K .* t(q - q_d, d) - K_D qdot + K_pa (q_d - q)` with
//!    `fuzzy_core::paper_rule_base::<f32>` (the same Table 2 and partitions);
//! 5. the plant's torque limits (f64, `TwoLinkArm::saturate`; Case 2 has none).
//!
//! Obstacles: static or constant-velocity disks and boxes (Case 2's kinds), at most
//! [`MAX_OBSTACLES`]; others are refused at construction.

use arm_dyn::control::fuzzy_reactive::FuzzyGains;
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::{Obstacle, Shape};
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::{ArmError, ArmState, Vec2};
use fuzzy_core::{paper_rule_base, PaperFis};

use crate::closed_loop::Tick;
use crate::fmath::{sin_cos, sqrt};

/// Most obstacles a [`Tick32`] holds.
pub const MAX_OBSTACLES: usize = 8;

/// A 2-D vector (m) in f32.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct V2 {
    /// x (m).
    pub x: f32,
    /// y (m).
    pub y: f32,
}

impl V2 {
    #[inline(always)]
    const fn new(x: f32, y: f32) -> Self {
        Self { x, y }
    }
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y)
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y)
    }
    #[inline(always)]
    fn scale(self, k: f32) -> Self {
        Self::new(self.x * k, self.y * k)
    }
    #[inline(always)]
    fn dot(self, o: Self) -> f32 {
        self.x * o.x + self.y * o.y
    }
    #[inline(always)]
    fn cross(self, o: Self) -> f32 {
        self.x * o.y - self.y * o.x
    }
    #[inline(always)]
    fn norm2(self) -> f32 {
        self.dot(self)
    }
}

/// The smaller of `a` and `b` by one comparison (`f32::min` is a call to `fminf` on an
/// FPv4 FPU, which has no min instruction); `b` when either is NaN.
#[inline(always)]
fn fmin(a: f32, b: f32) -> f32 {
    if a < b {
        a
    } else {
        b
    }
}

/// `x` limited to `[lo, hi]` (`lo <= hi`): `f32::clamp`'s value (NaN stays NaN) without its
/// `lo <= hi` assertion, whose panic message would link float formatting (about 25 KiB of
/// flash) whenever the bounds are not constants.
#[inline(always)]
fn clamp(x: f32, lo: f32, hi: f32) -> f32 {
    let y = if x < lo { lo } else { x };
    if y > hi {
        hi
    } else {
        y
    }
}

/// The point of the segment `a`-`b` closest to `q` (`a` for a point).
#[inline(always)]
fn closest_on_segment(a: V2, b: V2, q: V2) -> V2 {
    let d = b.sub(a);
    let dd = d.norm2();
    if dd > 0.0 {
        a.add(d.scale((q.sub(a).dot(d) / dd).clamp(0.0, 1.0)))
    } else {
        a
    }
}

/// Signed distance `delta` of the segment `a`-`b` from a convex CCW polygon (absolute
/// vertices), the point on the segment and the unit normal toward the polygon: arm_dyn's
/// `capsule_polygon_closed` in f32 (its module docs give the method).
pub fn segment_polygon(a: V2, b: V2, v: &[V2]) -> (f32, V2, V2) {
    let n = v.len();
    let (mut pen, mut normal) = (f32::INFINITY, V2::new(1.0, 0.0));
    for i in 0..n {
        let (p0, p1) = (v[i], v[(i + 1) % n]);
        let e = p1.sub(p0);
        let outward = V2::new(e.y, -e.x).scale(1.0 / sqrt(e.norm2()));
        let depth = p0.dot(outward) - fmin(a.dot(outward), b.dot(outward));
        if depth < pen {
            (pen, normal) = (depth, outward.scale(-1.0));
        }
    }
    let d = b.sub(a);
    let dl = sqrt(d.norm2());
    if dl > 0.0 {
        let m = V2::new(-d.y, d.x).scale(1.0 / dl);
        for u in [m, m.scale(-1.0)] {
            let lowest = v.iter().map(|p| p.dot(u)).fold(f32::INFINITY, fmin);
            let depth = a.dot(u) - lowest;
            if depth < pen {
                (pen, normal) = (depth, u);
            }
        }
    }
    if pen > 0.0 {
        let p = if b.dot(normal) > a.dot(normal) { b } else { a };
        return (-pen, p, normal);
    }
    let mut best = (f32::INFINITY, a, a);
    for i in 0..n {
        let (p0, p1) = (v[i], v[(i + 1) % n]);
        for end in [a, b] {
            let o = closest_on_segment(p0, p1, end);
            let dist2 = o.sub(end).norm2();
            if dist2 < best.0 {
                best = (dist2, end, o);
            }
        }
        let p = closest_on_segment(a, b, p0);
        let dist2 = p0.sub(p).norm2();
        if dist2 < best.0 {
            best = (dist2, p, p0);
        }
    }
    let (dist2, p, o) = best;
    let delta = sqrt(dist2);
    if delta > 0.0 {
        normal = o.sub(p).scale(1.0 / delta);
    }
    (delta, p, normal)
}

/// An obstacle in f32: its index in the scene, its reference point at `t = 0`, its
/// velocity, its bounding radius and its shape (a disk's radius, or a box's half extents,
/// `cos`, `sin` of its angle and corners relative to the reference point).
#[derive(Clone, Copy, Debug, Default)]
struct Obs32 {
    index: usize,
    center: V2,
    velocity: V2,
    bound: f32,
    /// 0 for a disk (radius `bound`), 4 for a box.
    corners_len: usize,
    half: V2,
    cos: f32,
    sin: f32,
    corners: [V2; 4],
}

/// Segment `a`-`b` against a box (half extents `h`) in the box's frame, when the two are
/// separated: arm_dyn's `capsule_box.rs` separated branch in f32 (the closest pair is an
/// end against its clamp into the box, or the segment against the corner on either side of
/// it). `None` when they overlap (then [`segment_polygon`] on the corners).
#[inline(always)]
fn segment_box_separated(a: V2, b: V2, h: V2) -> Option<(f32, V2, V2)> {
    let d = b.sub(a);
    let dd = d.norm2();
    let (min_x, max_x) = if a.x <= b.x { (a.x, b.x) } else { (b.x, a.x) };
    let (min_y, max_y) = if a.y <= b.y { (a.y, b.y) } else { (b.y, a.y) };
    let sep = fmin(
        fmin(h.x - min_x, max_x + h.x),
        fmin(h.y - min_y, max_y + h.y),
    );
    let w = V2::new(-d.y, d.x);
    let sw = w.dot(a);
    let ew = h.x * w.x.abs() + h.y * w.y.abs();
    if !(sep <= 0.0 || (dd > 0.0 && sw.abs() >= ew)) {
        return None;
    }
    let into = |p: V2| V2::new(clamp(p.x, -h.x, h.x), clamp(p.y, -h.y, h.y));
    let (qa, qb) = (into(a), into(b));
    let (mut best, mut p, mut o) = (a.sub(qa).norm2(), a, qa);
    let db = b.sub(qb).norm2();
    if db < best {
        (best, p, o) = (db, b, qb);
    }
    let k = V2::new(
        if w.x >= 0.0 { h.x } else { -h.x },
        if w.y >= 0.0 { h.y } else { -h.y },
    );
    for k in [k, k.scale(-1.0)] {
        let pk = closest_on_segment(a, b, k);
        let dk = k.sub(pk).norm2();
        if dk < best {
            (best, p, o) = (dk, pk, k);
        }
    }
    let delta = sqrt(best);
    if delta > 0.0 {
        Some((delta, p, o.sub(p).scale(1.0 / delta)))
    } else {
        None
    }
}

/// The nearest obstacle of one link: signed distance of the capsule, point on the axis,
/// normal toward the obstacle.
#[derive(Clone, Copy)]
struct Near {
    signed: f32,
    point: V2,
    normal: V2,
}

/// The f32 tick (module docs).
pub struct Tick32 {
    lengths: [f32; 2],
    radius: f32,
    /// `g b1`, `g b2` (N m): `G(q) = (g b1 s1 + g b2 s12, g b2 s12)`.
    gravity: [f32; 2],
    torque_gain: [f32; 2],
    approach: [f32; 2],
    kd: [f32; 2],
    kp: [f32; 2],
    fis: [PaperFis<f32>; 2],
    obstacles: [Obs32; MAX_OBSTACLES],
    count: usize,
    goal: [f32; 2],
    plant: TwoLinkArm,
}

impl Tick32 {
    /// The tick of the fuzzy law with `gains` on the controller's model `arm`, among
    /// `obstacles` (static or constant-velocity disks and boxes, at most [`MAX_OBSTACLES`]),
    /// toward `goal`; `plant` gives the torque limits. Errors: `TooFew` naming
    /// `"obstacles"` when there are too many (`min` is then the capacity), `OutOfRange`
    /// naming `"table"` for a custom consequent table, `"motion"` or `"shape"` for a kind the f32 tick does not sense, or the rule
    /// base's error (`OutOfRange` naming `"gains"`).
    pub fn new(
        arm: &TwoLinkArm,
        gains: &FuzzyGains,
        obstacles: &[Obstacle],
        goal: Vec2,
        plant: TwoLinkArm,
    ) -> Result<Self, ArmError> {
        gains.validate()?;
        if gains.table.is_some() {
            // The f32 rule bases are Table 2's (`paper_rule_base`); a custom consequent
            // table is not ported.
            return Err(ArmError::OutOfRange {
                name: "table",
                value: f64::NAN,
                expected: "none (Table 2) for the f32 tick",
            });
        }
        let f = |x: [f64; 2]| [x[0] as f32, x[1] as f32];
        let fis = |i: usize| {
            paper_rule_base::<f32>(
                gains.e_range[i] as f32,
                gains.d_mid[i] as f32,
                gains.d_far[i] as f32,
            )
            .map_err(|_| ArmError::OutOfRange {
                name: "gains",
                value: gains.e_range[i],
                expected: "a valid f32 rule base",
            })
        };
        if obstacles.len() > MAX_OBSTACLES {
            return Err(ArmError::TooFew {
                name: "obstacles",
                got: obstacles.len(),
                min: MAX_OBSTACLES,
            });
        }
        let mut list = [Obs32::default(); MAX_OBSTACLES];
        for (slot_index, (slot, o)) in list.iter_mut().zip(obstacles).enumerate() {
            let velocity = match o.motion() {
                Motion::Static => V2::default(),
                Motion::ConstantVelocity { velocity } => {
                    V2::new(velocity.x as f32, velocity.y as f32)
                }
                _ => {
                    return Err(ArmError::OutOfRange {
                        name: "motion",
                        value: f64::NAN,
                        expected: "static or constant_velocity",
                    })
                }
            };
            let c = o.center();
            *slot = Obs32 {
                index: slot_index,
                center: V2::new(c.x as f32, c.y as f32),
                velocity,
                bound: o.bounding_radius() as f32,
                ..Obs32::default()
            };
            match o.shape() {
                Shape::Disk { .. } => {}
                Shape::Box {
                    half_extents,
                    angle,
                } => {
                    let (s, co) = libm::sincos(*angle);
                    let (hx, hy) = (half_extents.x, half_extents.y);
                    let corner =
                        |x: f64, y: f64| V2::new((co * x - s * y) as f32, (s * x + co * y) as f32);
                    slot.corners = [
                        corner(hx, -hy),
                        corner(hx, hy),
                        corner(-hx, hy),
                        corner(-hx, -hy),
                    ];
                    slot.corners_len = 4;
                    slot.half = V2::new(hx as f32, hy as f32);
                    (slot.cos, slot.sin) = (co as f32, s as f32);
                }
                Shape::Polygon { .. } => {
                    return Err(ArmError::OutOfRange {
                        name: "shape",
                        value: f64::NAN,
                        expected: "disk or box",
                    })
                }
            }
        }
        // Disks first (then by index): their exact distances, one point-segment distance
        // each, then cull the boxes by their bounding circles. Ties keep the lower index.
        // Two stable passes (a slice sort would link 850 bytes of sorting code).
        let mut sorted = [Obs32::default(); MAX_OBSTACLES];
        let mut n = 0;
        for boxes in [false, true] {
            for o in list[..obstacles.len()]
                .iter()
                .filter(|o| (o.corners_len > 0) == boxes)
            {
                sorted[n] = *o;
                n += 1;
            }
        }
        let c = arm.coefficients();
        let g = arm.gravity_acceleration();
        Ok(Self {
            lengths: f(arm.lengths()),
            radius: arm.radius() as f32,
            gravity: [(g * c.b1) as f32, (g * c.b2) as f32],
            torque_gain: f(gains.torque_gain),
            approach: f(gains.approach),
            kd: f(gains.kd),
            kp: f(gains.kp_attract),
            fis: [fis(0)?, fis(1)?],
            obstacles: sorted,
            count: obstacles.len(),
            goal: [goal.x as f32, goal.y as f32],
            plant,
        })
    }

    /// Link `a`-`b`'s nearest obstacle at `t` (s); `None` without obstacles.
    #[inline(always)]
    fn nearest(&self, a: V2, b: V2, t: f32) -> Option<Near> {
        let r = self.radius;
        let mut best: Option<(Near, usize)> = None;
        // Per link, as arm_dyn's `Prepared`: `d = b - a`, `1 / |d|^2` (0 for a point).
        let d = b.sub(a);
        let dd = d.norm2();
        let inv_dd = if dd > 0.0 { 1.0 / dd } else { 0.0 };
        for o in &self.obstacles[..self.count] {
            let c = o.center.add(o.velocity.scale(t));
            let p = a.add(d.scale((c.sub(a).dot(d) * inv_dd).clamp(0.0, 1.0)));
            let v = c.sub(p);
            let len = sqrt(v.norm2());
            // A lower bound for a box, exact for a disk.
            let lower = len - o.bound - r;
            if best.is_some_and(|(n, _)| lower > n.signed) {
                continue;
            }
            let near = if o.corners_len == 0 {
                let normal = if len > 0.0 {
                    v.scale(1.0 / len)
                } else {
                    let d = b.sub(a);
                    let dl = sqrt(d.norm2());
                    if dl > 0.0 {
                        V2::new(-d.y, d.x).scale(1.0 / dl)
                    } else {
                        V2::new(1.0, 0.0)
                    }
                };
                Near {
                    signed: lower,
                    point: p,
                    normal,
                }
            } else {
                let (co, si) = (o.cos, o.sin);
                let local = |v: V2| V2::new(co * v.x + si * v.y, co * v.y - si * v.x);
                let world = |v: V2| V2::new(co * v.x - si * v.y, si * v.x + co * v.y);
                let (delta, point, normal) =
                    match segment_box_separated(local(a.sub(c)), local(b.sub(c)), o.half) {
                        Some((delta, p, n)) => (delta, c.add(world(p)), world(n)),
                        None => {
                            let mut corners = o.corners;
                            for k in corners.iter_mut() {
                                *k = k.add(c);
                            }
                            segment_polygon(a, b, &corners)
                        }
                    };
                Near {
                    signed: delta - r,
                    point,
                    normal,
                }
            };
            let nearer = best.is_none_or(|(n, i)| {
                near.signed < n.signed || (near.signed == n.signed && o.index < i)
            });
            if nearer {
                best = Some((near, o.index));
            }
        }
        best.map(|(n, _)| n)
    }

    /// eq. (11) for the joint at `joint` on `link` from its nearest obstacle.
    #[inline(always)]
    fn distance(&self, i: usize, joint: V2, link: (V2, V2), near: &Near) -> f32 {
        let lever = {
            let r = near.point.sub(joint);
            if r == V2::default() {
                link.1.sub(link.0)
            } else {
                r
            }
        };
        let side = if lever.cross(near.normal) > 0.0 {
            -1.0
        } else {
            1.0
        };
        let clearance = if near.signed > 0.0 { near.signed } else { 0.0 };
        let excess = clearance - self.approach[i];
        side * if excess > 0.0 { excess } else { 0.0 }
    }

    /// The torque (N m, f32) for `q`, `qdot` (rad, rad/s) at `t` (s).
    #[inline(always)]
    pub fn torque32(&self, t: f32, q: [f32; 2], qdot: [f32; 2]) -> [f32; 2] {
        let (s1, c1) = sin_cos(q[0]);
        let (s2, c2) = sin_cos(q[1]);
        let (s12, c12) = (s1 * c2 + c1 * s2, c1 * c2 - s1 * s2);
        let [l1, l2] = self.lengths;
        let base = V2::default();
        let elbow = V2::new(l1 * s1, -l1 * c1);
        let tip = V2::new(elbow.x + l2 * s12, elbow.y - l2 * c12);
        let n1 = self.nearest(base, elbow, t);
        let n2 = self.nearest(elbow, tip, t);
        // Joint 1: the nearer of the two links' nearest (link 1 on ties); joint 2: link 2's.
        let d1 = match (n1, n2) {
            (Some(a), Some(b)) if b.signed < a.signed => {
                Some(self.distance(0, base, (elbow, tip), &b))
            }
            (Some(a), _) => Some(self.distance(0, base, (base, elbow), &a)),
            (None, Some(b)) => Some(self.distance(0, base, (elbow, tip), &b)),
            (None, None) => None,
        };
        let d2 = n2.map(|b| self.distance(1, elbow, (elbow, tip), &b));
        let e = [q[0] - self.goal[0], q[1] - self.goal[1]];
        let t_i = |i: usize, d: Option<f32>| {
            let out = match d {
                Some(d) => self.fis[i].eval(e[i], d),
                None => self.fis[i].eval_unsensed(e[i]),
            };
            self.torque_gain[i] * out
        };
        let g2 = self.gravity[1] * s12;
        let g = [self.gravity[0] * s1 + g2, g2];
        [
            g[0] + t_i(0, d1) + (-self.kd[0] * qdot[0] - self.kp[0] * e[0]),
            g[1] + t_i(1, d2) + (-self.kd[1] * qdot[1] - self.kp[1] * e[1]),
        ]
    }
}

impl Tick for Tick32 {
    #[inline(never)]
    fn tick(&mut self, t: f64, state: &ArmState) -> Vec2 {
        let q = [state.q.x as f32, state.q.y as f32];
        let qdot = [state.qdot.x as f32, state.qdot.y as f32];
        let tau = self.torque32(t as f32, q, qdot);
        self.plant
            .saturate(Vec2::new(f64::from(tau[0]), f64::from(tau[1])))
    }
}
