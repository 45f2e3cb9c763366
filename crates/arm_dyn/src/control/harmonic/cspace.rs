//! The configuration space of the harmonic-potential controller (paper section III.B,
//! docs/design.md section 4): the damping-scaled coordinates `z`, the joint domain, the sampled
//! signed clearance field and its C-obstacle contours.
//!
//! # Coordinates
//!
//! The harmonic field is built in `z = S q`, `S = diag(s_1, s_2)`,
//! `s_i = sqrt(K_D,i / K_D,1)` (dimensionless, `s_1 = 1`; `z` is in rad). With the
//! control law (16) the quasi-static motion is `K_D qdot = -grad_q j`; since
//! `grad_q j = S grad_z j`, it becomes `zdot = S qdot = -S K_D^-1 S grad_z j
//! = -(1 / K_D,1) grad_z j`: an *isotropic* gradient flow in `z`. The streamlines of a
//! harmonic field in `z` are therefore the paths the damped arm follows; in plain joint
//! coordinates the anisotropic damping would bend the motion across the obstacle boundary.
//!
//! # Domain
//!
//! The C-obstacles are sampled on a box of joint angles, by default `q in [-pi, pi]^2`
//! ([`Domain::default`]). Angles are *not* wrapped: the field lives on the plane, and
//! configurations that differ by `2 pi` are different points of it. Only the part of a
//! C-obstacle inside the domain is represented: a C-obstacle cut by the domain border
//! is closed *along the border* (the grid is padded with a ring of free samples whose
//! crossings are placed on the border nodes), so every contour is a closed loop.
//!
//! # Contours
//!
//! [`ClearanceGrid::contours`] runs marching squares on the sampled signed clearance
//! `c(q)` (m, negative = penetration depth) at a level `c_0 > 0`; the C-obstacle is
//! `{q : c(q) < c_0}`. Every loop is oriented with the obstacle on its *left*, so outer
//! boundaries run counter-clockwise and the right-hand normal `(t_y, -t_x)` of each edge
//! points out of the obstacle into free space. Saddle cells are resolved by the mean of
//! their four corners. [`simplify_closed`] then reduces a loop with Douglas-Peucker and
//! splits long edges, so the panel count stays moderate.
//!
//! Cost: sampling is `n_x n_y` clearance evaluations; contouring and simplification are
//! linear in the number of cells and loop vertices. Everything here runs once, at
//! construction of the controller, and allocates.

use crate::error::{finite, positive, ArmError};
use crate::geometry::capsule::LinkCapsule;
use crate::geometry::distance::capsule_obstacle;
use crate::geometry::obstacle::Obstacle;
use crate::model::arm::TwoLinkArm;
use crate::model::state::Vec2;

/// The arm's signed clearance to the scene at joint angles `q` (rad) with the obstacles
/// posed at time `t` (s): the smallest signed distance (m) between either link capsule
/// and any obstacle, negative = penetration depth, `f64::INFINITY` without obstacles.
///
/// This is the smooth field `c(q)` whose contour bounds the C-obstacles. Cost: two
/// capsule distances per obstacle; no allocation.
pub fn arm_clearance(arm: &TwoLinkArm, obstacles: &[Obstacle], t: f64, q: Vec2) -> f64 {
    let segments = arm.link_segments(q);
    let caps = segments.map(|s| LinkCapsule::from_segment(&s, arm.radius()));
    let mut c = f64::INFINITY;
    for o in obstacles {
        for cap in &caps {
            c = c.min(capsule_obstacle(cap, o, t).signed_distance());
        }
    }
    c
}

/// The diagonal scaling `z = S q`, `s_i = sqrt(K_D,i / K_D,1)` (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CSpaceScale {
    s: Vec2,
}

impl CSpaceScale {
    /// The scaling for damping gains `kd` (N m s/rad, both > 0).
    pub fn from_kd(kd: [f64; 2]) -> Result<Self, ArmError> {
        let k1 = positive("kd[0]", kd[0])?;
        let k2 = positive("kd[1]", kd[1])?;
        Ok(Self {
            s: Vec2::new(1.0, (k2 / k1).sqrt()),
        })
    }

    /// The factors `(s_1, s_2)`.
    pub fn factors(&self) -> Vec2 {
        self.s
    }

    /// `z = S q` (rad).
    #[inline]
    pub fn to_z(&self, q: Vec2) -> Vec2 {
        q.component_mul(&self.s)
    }

    /// `q = S^-1 z` (rad).
    #[inline]
    pub fn to_q(&self, z: Vec2) -> Vec2 {
        z.component_div(&self.s)
    }

    /// Chain rule for a gradient: `grad_q j = S grad_z j` (units of j per rad).
    #[inline]
    pub fn gradient_to_q(&self, grad_z: Vec2) -> Vec2 {
        grad_z.component_mul(&self.s)
    }
}

/// An axis-aligned box of joint angles `lo <= q <= hi` (rad), not wrapped. In a file:
/// `domain = { lo = [..], hi = [..] }`, both required.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Domain {
    /// Lower corner (rad).
    pub lo: Vec2,
    /// Upper corner (rad).
    pub hi: Vec2,
}

impl Default for Domain {
    /// `[-pi, pi]^2`.
    fn default() -> Self {
        Self {
            lo: Vec2::new(-core::f64::consts::PI, -core::f64::consts::PI),
            hi: Vec2::new(core::f64::consts::PI, core::f64::consts::PI),
        }
    }
}

impl Domain {
    /// Checks that the corners are finite and `lo < hi` on both axes.
    pub fn validate(&self) -> Result<(), ArmError> {
        finite("domain.lo[0]", self.lo.x)?;
        finite("domain.lo[1]", self.lo.y)?;
        finite("domain.hi[0]", self.hi.x)?;
        finite("domain.hi[1]", self.hi.y)?;
        if self.hi.x <= self.lo.x {
            return Err(ArmError::OutOfRange {
                name: "domain.hi[0]",
                value: self.hi.x,
                expected: "> domain.lo[0]",
            });
        }
        if self.hi.y <= self.lo.y {
            return Err(ArmError::OutOfRange {
                name: "domain.hi[1]",
                value: self.hi.y,
                expected: "> domain.lo[1]",
            });
        }
        Ok(())
    }

    /// True when `q` lies in the closed box.
    pub fn contains(&self, q: Vec2) -> bool {
        q.x >= self.lo.x && q.x <= self.hi.x && q.y >= self.lo.y && q.y <= self.hi.y
    }
}

/// Values beyond this magnitude are clamped when sampled (an obstacle-free scene may
/// report an infinite clearance).
const CLAMP: f64 = 1e9;

/// The signed clearance `c(q)` (m) sampled on a regular grid of joint angles.
///
/// Node `(i, j)` sits at `q = lo + (i dq_1, j dq_2)`, `i < n[0]`, `j < n[1]`, with the
/// corner nodes on the domain corners.
#[derive(Clone, Debug)]
pub struct ClearanceGrid {
    domain: Domain,
    n: [usize; 2],
    step: Vec2,
    values: Vec<f64>,
}

impl ClearanceGrid {
    /// Samples `clearance` on `n[0] x n[1]` nodes (each >= 3) over `domain`.
    ///
    /// Errors when the domain is invalid, a count is below 3, or a sample is NaN.
    /// Infinite samples are clamped to +-1e9 m. Cost: `n[0] n[1]` calls.
    pub fn sample(
        domain: Domain,
        n: [usize; 2],
        clearance: impl Fn(Vec2) -> f64,
    ) -> Result<Self, ArmError> {
        Self::sample_indexed(domain, n, |_, q| clearance(q))
    }

    /// [`ClearanceGrid::sample`] with the node's index `j n[0] + i` passed beside `q`
    /// (the order of [`ClearanceGrid::values`]), so that a caller can combine cached
    /// per-node data (the static obstacles' part) with fresh evaluations.
    pub fn sample_indexed(
        domain: Domain,
        n: [usize; 2],
        clearance: impl Fn(usize, Vec2) -> f64,
    ) -> Result<Self, ArmError> {
        domain.validate()?;
        for (k, name) in [(0, "grid[0]"), (1, "grid[1]")] {
            if n[k] < 3 {
                return Err(ArmError::TooFew {
                    name,
                    got: n[k],
                    min: 3,
                });
            }
        }
        let step = Vec2::new(
            (domain.hi.x - domain.lo.x) / (n[0] - 1) as f64,
            (domain.hi.y - domain.lo.y) / (n[1] - 1) as f64,
        );
        let mut values = Vec::with_capacity(n[0] * n[1]);
        for j in 0..n[1] {
            for i in 0..n[0] {
                let q = domain.lo + Vec2::new(i as f64 * step.x, j as f64 * step.y);
                let c = clearance(values.len(), q);
                if c.is_nan() {
                    return Err(ArmError::NonFinite {
                        name: "clearance(q)",
                        value: c,
                    });
                }
                values.push(c.clamp(-CLAMP, CLAMP));
            }
        }
        Ok(Self {
            domain,
            n,
            step,
            values,
        })
    }

    /// The sampled domain.
    pub fn domain(&self) -> Domain {
        self.domain
    }

    /// Node counts per axis.
    pub fn size(&self) -> [usize; 2] {
        self.n
    }

    /// Node spacing `(dq_1, dq_2)` (rad).
    pub fn step(&self) -> Vec2 {
        self.step
    }

    /// Joint angles of node `(i, j)`.
    pub fn node(&self, i: usize, j: usize) -> Vec2 {
        self.domain.lo + Vec2::new(i as f64 * self.step.x, j as f64 * self.step.y)
    }

    /// The sample at node `(i, j)` (m).
    pub fn value(&self, i: usize, j: usize) -> f64 {
        self.values[j * self.n[0] + i]
    }

    /// The samples (m, clamped), node `(i, j)` at index `j n[0] + i`.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The smallest sample (m).
    pub fn min_value(&self) -> f64 {
        self.values.iter().copied().fold(f64::INFINITY, f64::min)
    }

    /// Closed contours of `{q : c(q) < level}` in joint angles (rad), oriented with
    /// the obstacle on the left (outward normal = right-hand normal of each edge).
    ///
    /// Marching squares over the grid padded by one ring of free samples: loops cut by
    /// the domain border run along it. A vertex is the linear interpolation of the
    /// level crossing on a grid edge. Consecutive duplicate vertices are removed; every
    /// returned loop has at least 3 vertices (the last one connects back to the first).
    pub fn contours(&self, level: f64) -> Vec<Vec<Vec2>> {
        let (nx, ny) = (self.n[0], self.n[1]);
        // Padded grid: index I = i + 1, J = j + 1.
        let (px, py) = (nx + 2, ny + 2);
        let pad = |ii: usize, jj: usize| ii == 0 || jj == 0 || ii == px - 1 || jj == py - 1;
        let val = |ii: usize, jj: usize| {
            if pad(ii, jj) {
                f64::INFINITY
            } else {
                self.value(ii - 1, jj - 1)
            }
        };
        // Padding nodes take the position of the nearest border node, so crossings
        // toward the padding land exactly on the border.
        let pos = |ii: usize, jj: usize| {
            let i = ii.clamp(1, nx) - 1;
            let j = jj.clamp(1, ny) - 1;
            self.node(i, j)
        };
        let inside = |ii: usize, jj: usize| val(ii, jj) < level;
        let h_id = |ii: usize, jj: usize| jj * px + ii;
        let v_id = |ii: usize, jj: usize| px * py + jj * px + ii;
        let crossing = |(ia, ja): (usize, usize), (ib, jb): (usize, usize)| {
            let (fa, fb) = (val(ia, ja), val(ib, jb));
            let (pa, pb) = (pos(ia, ja), pos(ib, jb));
            if fb.is_infinite() {
                return pa;
            }
            if fa.is_infinite() {
                return pb;
            }
            let t = ((level - fa) / (fb - fa)).clamp(0.0, 1.0);
            pa + (pb - pa) * t
        };

        const NONE: usize = usize::MAX;
        let n_edges = 2 * px * py;
        let mut next = vec![NONE; n_edges];
        let mut point = vec![Vec2::zeros(); n_edges];
        for jj in 0..py - 1 {
            for ii in 0..px - 1 {
                // Corners counter-clockwise: BL, BR, TR, TL; edge k runs corner k -> k+1.
                let corners = [(ii, jj), (ii + 1, jj), (ii + 1, jj + 1), (ii, jj + 1)];
                let ins = corners.map(|(a, b)| inside(a, b));
                if ins.iter().all(|&b| b) || ins.iter().all(|&b| !b) {
                    continue;
                }
                let edges = [
                    h_id(ii, jj),
                    v_id(ii + 1, jj),
                    h_id(ii, jj + 1),
                    v_id(ii, jj),
                ];
                let mut crossing_edges = [0usize; 4];
                let mut m = 0;
                for k in 0..4 {
                    if ins[k] != ins[(k + 1) % 4] {
                        point[edges[k]] = crossing(corners[k], corners[(k + 1) % 4]);
                        crossing_edges[m] = k;
                        m += 1;
                    }
                }
                // An "exit" edge leaves the obstacle going counter-clockwise round the
                // cell; the segment runs from an exit crossing to an enter crossing.
                let is_exit = |k: usize| ins[k] && !ins[(k + 1) % 4];
                if m == 2 {
                    let (a, b) = (crossing_edges[0], crossing_edges[1]);
                    let (from, to) = if is_exit(a) { (a, b) } else { (b, a) };
                    next[edges[from]] = edges[to];
                } else {
                    // Saddle: all four edges cross, exits and enters alternate.
                    let mean = corners.iter().map(|&(a, b)| val(a, b)).sum::<f64>() / 4.0;
                    let centre_inside = mean < level;
                    for k in 0..4 {
                        if is_exit(k) {
                            let to = if centre_inside {
                                (k + 1) % 4
                            } else {
                                (k + 3) % 4
                            };
                            next[edges[k]] = edges[to];
                        }
                    }
                }
            }
        }

        let mut loops = Vec::new();
        let mut visited = vec![false; n_edges];
        for start in 0..n_edges {
            if next[start] == NONE || visited[start] {
                continue;
            }
            let mut poly: Vec<Vec2> = Vec::new();
            let mut e = start;
            while !visited[e] && next[e] != NONE {
                visited[e] = true;
                let p = point[e];
                if poly.last().is_none_or(|l| (l - p).norm() > 1e-12) {
                    poly.push(p);
                }
                e = next[e];
            }
            while poly.len() > 1 && (poly[0] - poly[poly.len() - 1]).norm() <= 1e-12 {
                poly.pop();
            }
            if poly.len() >= 3 {
                loops.push(poly);
            }
        }
        loops
    }
}

/// Twice the signed area of a closed polygon (positive when counter-clockwise).
pub fn signed_area2(poly: &[Vec2]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|k| {
            let (a, b) = (poly[k], poly[(k + 1) % n]);
            a.x * b.y - a.y * b.x
        })
        .sum()
}

/// Simplifies a closed loop: Douglas-Peucker with tolerance `tol` (same units as the
/// points), then every edge longer than `max_len` is split into equal pieces.
///
/// The orientation is kept. A loop that would collapse below 3 vertices is returned
/// unsimplified (only split), so small C-obstacles are never dropped.
pub fn simplify_closed(poly: &[Vec2], tol: f64, max_len: f64) -> Vec<Vec2> {
    split_long_edges(&simplify_loop(poly, tol), max_len)
}

/// The Douglas-Peucker step of [`simplify_closed`] alone (no edge is split).
pub fn simplify_loop(poly: &[Vec2], tol: f64) -> Vec<Vec2> {
    let n = poly.len();
    if n < 3 {
        return poly.to_vec();
    }
    // Split the loop at vertex 0 and the vertex farthest from it.
    let far = (1..n)
        .max_by(|&a, &b| {
            let da = (poly[a] - poly[0]).norm_squared();
            let db = (poly[b] - poly[0]).norm_squared();
            da.total_cmp(&db)
        })
        .unwrap_or(1);
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[far] = true;
    let chain1: Vec<usize> = (0..=far).collect();
    let chain2: Vec<usize> = (far..n).chain(core::iter::once(0)).collect();
    douglas_peucker(poly, &chain1, tol, &mut keep);
    douglas_peucker(poly, &chain2, tol, &mut keep);
    let mut simplified: Vec<Vec2> = (0..n).filter(|&k| keep[k]).map(|k| poly[k]).collect();
    if simplified.len() < 3 {
        simplified = poly.to_vec();
    }
    simplified
}

/// How many vertices [`simplify_closed`] gives the closed loop `poly` (already simplified
/// by [`simplify_loop`]) when it splits edges longer than `max_len`: counted without
/// allocating, as `f64` so that no count overflows.
pub fn split_count(poly: &[Vec2], max_len: f64) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|k| {
            let (a, b) = (poly[k], poly[(k + 1) % n]);
            if max_len > 0.0 && max_len.is_finite() {
                ((b - a).norm() / max_len).ceil().max(1.0)
            } else {
                1.0
            }
        })
        .sum()
}

fn douglas_peucker(poly: &[Vec2], chain: &[usize], tol: f64, keep: &mut [bool]) {
    if chain.len() < 3 {
        return;
    }
    let (a, b) = (poly[chain[0]], poly[chain[chain.len() - 1]]);
    let (mut worst, mut worst_d) = (0, -1.0);
    for (k, &idx) in chain.iter().enumerate().take(chain.len() - 1).skip(1) {
        let d = point_segment_distance(poly[idx], a, b);
        if d > worst_d {
            worst = k;
            worst_d = d;
        }
    }
    if worst_d > tol {
        keep[chain[worst]] = true;
        douglas_peucker(poly, &chain[..=worst], tol, keep);
        douglas_peucker(poly, &chain[worst..], tol, keep);
    }
}

/// Distance from `p` to the segment `[a, b]`.
pub fn point_segment_distance(p: Vec2, a: Vec2, b: Vec2) -> f64 {
    let ab = b - a;
    let l2 = ab.norm_squared();
    let t = if l2 > 0.0 {
        ((p - a).dot(&ab) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + ab * t)).norm()
}

pub(crate) fn split_long_edges(poly: &[Vec2], max_len: f64) -> Vec<Vec2> {
    let n = poly.len();
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        let (a, b) = (poly[k], poly[(k + 1) % n]);
        let pieces = if max_len > 0.0 && max_len.is_finite() {
            ((b - a).norm() / max_len).ceil().max(1.0) as usize
        } else {
            1
        };
        for p in 0..pieces {
            out.push(a + (b - a) * (p as f64 / pieces as f64));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scale_maps_gradients_by_the_chain_rule() {
        let s = CSpaceScale::from_kd([8.0, 15.0]).unwrap();
        let q = Vec2::new(0.3, -0.7);
        assert!((s.to_q(s.to_z(q)) - q).norm() < 1e-15);
        // j(z) = a . z  =>  j(q) = a . S q, grad_q = S a.
        let a = Vec2::new(2.0, -1.0);
        assert!((s.gradient_to_q(a) - a.component_mul(&s.factors())).norm() < 1e-15);
        assert!((s.factors().y - (15.0f64 / 8.0).sqrt()).abs() < 1e-15);
    }

    #[test]
    fn disk_contour_is_closed_counter_clockwise_with_outward_normals() {
        let c = Vec2::new(0.4, -0.2);
        let grid =
            ClearanceGrid::sample(Domain::default(), [64, 64], |q| (q - c).norm() - 0.8).unwrap();
        let loops = grid.contours(0.05);
        assert_eq!(loops.len(), 1);
        let poly = &loops[0];
        assert!(signed_area2(poly) > 0.0);
        for k in 0..poly.len() {
            let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
            let t = (b - a).normalize();
            let n = Vec2::new(t.y, -t.x);
            let m = (a + b) * 0.5;
            assert!(n.dot(&(m - c).normalize()) > 0.9);
            assert!(((m - c).norm() - 0.85).abs() < 0.01);
        }
    }

    #[test]
    fn border_cut_obstacle_is_closed_along_the_border() {
        // Half plane q1 > 2 is an obstacle: the loop must run along the border.
        let grid = ClearanceGrid::sample(Domain::default(), [40, 40], |q| 2.0 - q.x).unwrap();
        let loops = grid.contours(0.0);
        assert_eq!(loops.len(), 1);
        let poly = &loops[0];
        assert!(signed_area2(poly) > 0.0);
        let area = signed_area2(poly) / 2.0;
        let expected = (core::f64::consts::PI - 2.0) * 2.0 * core::f64::consts::PI;
        assert!(
            (area - expected).abs() < 0.05 * expected,
            "{area} vs {expected}"
        );
        let s = simplify_closed(poly, 1e-6, f64::INFINITY);
        assert_eq!(s.len(), 4, "{s:?}");
    }

    #[test]
    fn two_disks_and_a_saddle_give_consistent_loops() {
        let c1 = Vec2::new(-1.0, 0.0);
        let c2 = Vec2::new(1.0, 0.0);
        let f = |q: Vec2| ((q - c1).norm() - 0.7).min((q - c2).norm() - 0.7);
        let grid = ClearanceGrid::sample(Domain::default(), [33, 33], f).unwrap();
        let loops = grid.contours(0.0);
        assert_eq!(loops.len(), 2);
        for l in &loops {
            assert!(signed_area2(l) > 0.0);
        }
    }
}
