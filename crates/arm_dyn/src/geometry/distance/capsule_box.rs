//! Capsule against an oriented box, closed form in the box frame (about 21 ns): when the
//! separating axis theorem (SAT, axes: the two box axes and the segment normal) finds a
//! separating axis, the distance is the smallest of the two endpoint-to-box distances
//! and of the distances from the two corners extreme across the segment to it (the
//! closest pair of two disjoint convex polygons always involves a vertex of one of
//! them); otherwise the penetration depth is the smallest SAT overlap (exact for convex
//! polygons in the plane).

use crate::elementary::sqrt;
use crate::geometry::distance::prepared::Prepared;
use crate::geometry::math::{fclamp, fmax, fmin};
use crate::geometry::separation::{finish, Separation};
use crate::model::state::{Point, Vec2};

/// Oriented box centred at `c` with half extents `h`, rotated by the angle whose
/// cosine and sine are `cos`, `sin`. Works in the box frame (`v_local = R^T (v - c)`),
/// see [`segment_box_local`], and maps the result back (`v = c + R v_local`).
#[inline(always)]
pub(crate) fn capsule_box(prep: &Prepared, c: Point, h: Vec2, cos: f64, sin: f64) -> Separation {
    let to_local = |v: Vec2| Vec2::new(cos * v.x + sin * v.y, cos * v.y - sin * v.x);
    let to_world = |v: Vec2| Vec2::new(cos * v.x - sin * v.y, sin * v.x + cos * v.y);
    let a = to_local(prep.cap.a - c);
    let d = to_local(prep.d);
    let (delta, p, o, n) = segment_box_local(a, d, h, prep.inv_dd);
    finish(
        prep.cap.radius,
        delta,
        c + to_world(p),
        c + to_world(o),
        to_world(n),
    )
}

/// Segment `a`-`b` (`b = a + d`) against the box `[-h.x, h.x] x [-h.y, h.y]`, all in the
/// box frame; `inv_dd = 1/|d|^2` (0 for a point).
/// Returns `(delta, p, o, n)`: the axis' signed distance, the point on the segment, the
/// point on the box boundary and the unit normal from segment to box (see [`Separation`]).
///
/// SAT axes and overlaps, for escaping (moving the segment) along `+axis` / `-axis`:
/// x: `h.x - min x`, `max x + h.x`; y alike; the segment normal `u = rot90(d)/|d|`:
/// `e - u.a`, `u.a + e`, `e = h.x |u.x| + h.y |u.y|` the box's half-width along `u`.
/// The segment and the box intersect iff all six are > 0; the depth is then the
/// smallest (box axes win ties), and the normal is minus the escape direction.
///
/// When disjoint, the closest pair is an endpoint with its clamp onto the box, or a
/// corner with its projection onto the segment. In the second case the pair's difference
/// is perpendicular to the segment, so the corner is the box's extreme point toward the
/// segment's line, `k = sgn(w.a) (h.x sgn w.x, h.y sgn w.y)` with `w = rot90(d)`; and if
/// that line crosses the box the pair involves an endpoint anyway (the box then contains
/// a chord of the line beyond an endpoint, and the triangle of that chord and the corner
/// is nearer to the endpoint than the corner is to the segment). So the two endpoints and
/// that corner suffice; the code tests both corners `+-(h.x sgn w.x, h.y sgn w.y)`, which
/// do not wait for the sign of `w.a` (shorter dependency chain, measured faster).
#[inline(always)]
fn segment_box_local(a: Vec2, d: Vec2, h: Vec2, inv_dd: f64) -> (f64, Vec2, Vec2, Vec2) {
    let b = a + d;
    let proper = inv_dd > 0.0;
    let (min_x, max_x) = if a.x <= b.x { (a.x, b.x) } else { (b.x, a.x) };
    let (min_y, max_y) = if a.y <= b.y { (a.y, b.y) } else { (b.y, a.y) };
    let sep = [h.x - min_x, max_x + h.x, h.y - min_y, max_y + h.y];
    // Segment normal axis, unnormalised: w = rot90(d); the segment projects to w.a,
    // the box to [-ew, ew].
    let w = Vec2::new(-d.y, d.x);
    let sw = w.dot(&a);
    let ew = h.x * w.x.abs() + h.y * w.y.abs();
    let separated_box = fmin(fmin(sep[0], sep[1]), fmin(sep[2], sep[3])) <= 0.0;
    let separated_w = proper && sw.abs() >= ew;

    if separated_box || separated_w {
        // Disjoint or touching.
        let clamp = |p: Vec2| Vec2::new(fclamp(p.x, -h.x, h.x), fclamp(p.y, -h.y, h.y));
        let (qa, qb) = (clamp(a), clamp(b));
        let (mut best, mut p, mut o) = ((a - qa).norm_squared(), a, qa);
        let db = (b - qb).norm_squared();
        if db < best {
            (best, p, o) = (db, b, qb);
        }
        // The corners extreme along +w and -w (one of them is the one toward the line;
        // testing both keeps them independent of w.a, which is shorter in latency).
        let k_plus = Vec2::new(
            if w.x >= 0.0 { h.x } else { -h.x },
            if w.y >= 0.0 { h.y } else { -h.y },
        );
        for k in [k_plus, -k_plus] {
            let lambda = fclamp((k - a).dot(&d) * inv_dd, 0.0, 1.0);
            let pk = a + d * lambda;
            let dk = (k - pk).norm_squared();
            if dk < best {
                (best, p, o) = (dk, pk, k);
            }
        }
        let delta = sqrt(best);
        let n = if delta > 0.0 {
            (o - p) / delta
        } else if separated_box {
            // Touching: the separating box axis, pointing from segment to box.
            let i = (0..4).find(|&i| sep[i] <= 0.0).unwrap_or(0);
            [-Vec2::x(), Vec2::x(), -Vec2::y(), Vec2::y()][i]
        } else {
            let u = w * sqrt(inv_dd);
            if sw > 0.0 {
                -u
            } else {
                u
            }
        };
        return (delta, p, o, n);
    }

    // Intersecting: minimum translation by SAT.
    let (mut depth, mut axis) = (sep[0], 0usize);
    for (i, &s) in sep.iter().enumerate().skip(1) {
        if s < depth {
            (depth, axis) = (s, i);
        }
    }
    let mut u_axis = None;
    if proper {
        let inv_len = sqrt(inv_dd);
        let (su, e) = (sw * inv_len, ew * inv_len);
        let u = w * inv_len;
        for (s, sign) in [(e - su, 1.0), (su + e, -1.0)] {
            if s < depth {
                depth = s;
                u_axis = Some((u, sign));
            }
        }
    }
    let (p, o, n) = match u_axis {
        Some((u, sign)) => {
            // Escape along sign*u; the box's extreme corner along sign*u.
            let su = u * sign;
            let k = Vec2::new(
                if su.x >= 0.0 { h.x } else { -h.x },
                if su.y >= 0.0 { h.y } else { -h.y },
            );
            let lambda = fclamp((k - a).dot(&d) * inv_dd, 0.0, 1.0);
            (a + d * lambda, k, -su)
        }
        None => {
            // Box axis k (0 = x, 1 = y), escape sign s: normal -s e_k. The segment's
            // extreme point minimising s x_k; the box face x_k = s h_k.
            let (k, s) = (axis / 2, if axis % 2 == 0 { 1.0 } else { -1.0 });
            let j = 1 - k;
            let sd = s * d[k];
            let lambda = if sd > 0.0 {
                0.0
            } else if sd < 0.0 {
                1.0
            } else if d[j] != 0.0 {
                // The whole segment is extreme: take the middle of its part within the face.
                let (lo, hi) = if a[j] <= b[j] {
                    (a[j], b[j])
                } else {
                    (b[j], a[j])
                };
                let m = 0.5 * (fmax(lo, -h[j]) + fmin(hi, h[j]));
                fclamp((m - a[j]) / d[j], 0.0, 1.0)
            } else {
                0.0
            };
            let p = a + d * lambda;
            let mut o = p;
            o[k] = s * h[k];
            o[j] = fclamp(p[j], -h[j], h[j]);
            let mut n = Vec2::zeros();
            n[k] = -s;
            (p, o, n)
        }
    };
    (-depth, p, o, n)
}
