//! The safety filter's per-tick problem: the smallest change of a nominal torque that
//! satisfies up to [`MAX_BARRIERS`] linear barrier constraints inside the torque box.
//!
//! ```text
//! minimise   |tau - tau_0|^2                         (N m)^2
//! subject to a_j . tau >= c_j,   j < m <= MAX_BARRIERS  (barrier rows, units of h'')
//!            lo <= tau <= hi                         (torque limits, N m; may be infinite)
//! ```
//!
//! # Method (exact, bounded, no heap)
//!
//! A convex quadratic programme in two variables: its optimum is the Euclidean projection
//! of `tau_0` onto a face of the feasible polygon, so it is one of the candidate points
//! "projection of `tau_0` onto the line of one constraint" or "intersection of the lines of
//! two constraints" (an active set of size 0, 1 or 2), and every feasible candidate is at
//! least as far from `tau_0` as the optimum. Of the `n <= MAX_BARRIERS + 4 = 11`
//! constraints (barrier rows plus finite box sides), at least one active at the optimum is
//! violated at `tau_0` (were all of them satisfied there, `tau_0` would be the optimum), so
//! the solver evaluates `tau_0` itself, then the projections onto the `v` violated lines
//! (the projection onto one violated line is at most as far as the optimum, so the first
//! feasible one is the optimum and ends the search; most active ticks end here), then the
//! intersections of each violated line with every other line, keeping the nearest feasible
//! one: at most `1 + v + v (n - 1)` candidates (67 if all 11 lines were violated; with one
//! violated row, 1 + 1 + 10), each checked against the `n` lines. Feasibility
//! is checked with a tolerance of `1e-9 (1 + |c_j|)` in the constraint's own units.
//!
//! # Infeasible case
//!
//! When no candidate is feasible the barrier rows cannot all hold inside the torque box.
//! The solver then returns the best it can: the torque of the box minimising the largest
//! shortfall `max_j (c_j - a_j . tau)` (units of h''), found among the box corners, the
//! points of the box sides where two shortfalls are equal, and the points where three are
//! equal (a piecewise-linear convex function on a polygon has its minimum at such a
//! vertex). Without torque limits the box of that search is `tau_0 +- 1e4` N m.

/// Most link-obstacle rows per tick (the pairs with the smallest barrier values).
pub const MAX_OBSTACLE_ROWS: usize = 6;
/// Most barrier rows per tick: the link-obstacle rows plus joint 2's range.
pub const MAX_BARRIERS: usize = MAX_OBSTACLE_ROWS + 1;
/// Constraint lines: the barrier rows and the four sides of the torque box.
const MAX_LINES: usize = MAX_BARRIERS + 4;
/// Lines where two barrier shortfalls are equal (infeasible case).
const MAX_TIES: usize = MAX_BARRIERS * (MAX_BARRIERS - 1) / 2;

/// Half-width (N m) of the search box of the infeasible case when the arm has no torque
/// limits.
const UNLIMITED_BOX: f64 = 1.0e4;

/// One linear constraint `a . tau >= c`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfPlane {
    /// Row `a` (units of h'' per N m).
    pub a: [f64; 2],
    /// Bound `c` (units of h'').
    pub c: f64,
}

impl HalfPlane {
    /// The row `0 . tau >= 0`, which every torque satisfies: the filler of row arrays
    /// whose first `n` entries are in use.
    pub const NONE: HalfPlane = HalfPlane {
        a: [0.0; 2],
        c: 0.0,
    };

    #[inline]
    fn value(&self, x: [f64; 2]) -> f64 {
        self.a[0] * x[0] + self.a[1] * x[1]
    }

    #[inline]
    fn holds(&self, x: [f64; 2]) -> bool {
        self.value(x) >= self.c - 1e-9 * (1.0 + self.c.abs())
    }
}

/// What [`project`] found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    /// The filtered torque (N m).
    pub tau: [f64; 2],
    /// `false` when the constraints cannot all hold in the box (the torque is then the
    /// smallest-worst-shortfall one, module docs).
    pub feasible: bool,
}

/// Fixed-capacity list of constraints (barrier rows, then finite box sides).
struct Set {
    rows: [HalfPlane; MAX_LINES],
    n: usize,
}

impl Set {
    fn push(&mut self, h: HalfPlane) {
        if self.n < self.rows.len() {
            self.rows[self.n] = h;
            self.n += 1;
        }
    }

    fn all(&self) -> &[HalfPlane] {
        &self.rows[..self.n]
    }

    fn feasible(&self, x: [f64; 2]) -> bool {
        x[0].is_finite() && x[1].is_finite() && self.all().iter().all(|h| h.holds(x))
    }
}

/// The finite sides of the box `[lo, hi]` as lines `e . tau >= c`, in the order
/// `lo[0]`, `hi[0]`, `lo[1]`, `hi[1]`.
fn box_sides(lo: [f64; 2], hi: [f64; 2]) -> impl Iterator<Item = HalfPlane> {
    (0..2).flat_map(move |i| {
        let mut e = [0.0; 2];
        e[i] = 1.0;
        let low = HalfPlane { a: e, c: lo[i] };
        e[i] = -1.0;
        let high = HalfPlane { a: e, c: -hi[i] };
        [(lo[i].is_finite(), low), (hi[i].is_finite(), high)]
            .into_iter()
            .filter_map(|(finite, h)| finite.then_some(h))
    })
}

/// Intersection of the lines `a_i . x = c_i` and `a_j . x = c_j`; `None` when (nearly)
/// parallel.
#[inline]
fn intersect(p: &HalfPlane, q: &HalfPlane) -> Option<[f64; 2]> {
    let det = p.a[0] * q.a[1] - p.a[1] * q.a[0];
    let scale = (p.a[0].abs() + p.a[1].abs()) * (q.a[0].abs() + q.a[1].abs());
    if det.abs().partial_cmp(&(1e-12 * scale)) != Some(core::cmp::Ordering::Greater) {
        return None;
    }
    Some([
        (p.c * q.a[1] - q.c * p.a[1]) / det,
        (p.a[0] * q.c - q.a[0] * p.c) / det,
    ])
}

#[inline]
fn dist2(x: [f64; 2], y: [f64; 2]) -> f64 {
    let (dx, dy) = (x[0] - y[0], x[1] - y[1]);
    dx * dx + dy * dy
}

/// Whether the finite `x` satisfies every finite side of the box `[lo, hi]` as
/// [`box_sides`]' lines test it ([`HalfPlane::holds`]), without building them: for a
/// finite `x` the side `e_i . x >= lo_i` has the value `1 x_i + 0 x_j = x_i` and the side
/// `-e_i . x >= -hi_i` the value `-x_i` (up to the sign of a zero, which no comparison
/// sees), so each test is the line's own comparison.
#[inline(always)]
fn box_holds(x: [f64; 2], lo: [f64; 2], hi: [f64; 2]) -> bool {
    let tolerance = |c: f64| c - 1e-9 * (1.0 + c.abs());
    (0..2).all(|i| {
        (!lo[i].is_finite() || x[i] >= tolerance(lo[i]))
            && (!hi[i].is_finite() || -x[i] >= tolerance(-hi[i]))
    })
}

/// Solves the problem of the module docs for `rows` (at most [`MAX_BARRIERS`]; extra rows
/// are ignored), nominal `tau0` and the box `[lo, hi]` (N m; `lo <= hi`, infinite sides
/// allowed). Never panics; a non-finite input gives `tau0` back, reported feasible only
/// if `tau0` satisfies every row. Inlined: most ticks end in its first check (`tau0`
/// satisfies every line); the search is out of line.
#[inline]
pub fn project(rows: &[HalfPlane], tau0: [f64; 2], lo: [f64; 2], hi: [f64; 2]) -> Projection {
    let barriers = rows.len().min(MAX_BARRIERS);
    // Most ticks: `tau0` already satisfies every line (the same test as `Set::feasible`
    // below, without building the set).
    if tau0[0].is_finite()
        && tau0[1].is_finite()
        && rows[..barriers].iter().all(|h| h.holds(tau0))
        && box_holds(tau0, lo, hi)
    {
        return Projection {
            tau: tau0,
            feasible: true,
        };
    }
    search(&rows[..barriers], tau0, lo, hi)
}

/// [`project`] past its first check: `rows` at most [`MAX_BARRIERS`].
#[inline(never)]
fn search(rows: &[HalfPlane], tau0: [f64; 2], lo: [f64; 2], hi: [f64; 2]) -> Projection {
    let barriers = rows.len();
    let mut set = Set {
        rows: [HalfPlane::NONE; MAX_LINES],
        n: 0,
    };
    for r in &rows[..barriers] {
        set.push(*r);
    }
    for h in box_sides(lo, hi) {
        set.push(h);
    }
    if set.feasible(tau0) {
        return Projection {
            tau: tau0,
            feasible: true,
        };
    }
    // At the optimum at least one active line is violated at tau0 (were every active line
    // satisfied there, tau0 itself would solve the problem restricted to them), so only
    // the lines violated at tau0 start a candidate. The projection onto one violated line
    // is a lower bound on the distance to the feasible set: when it is feasible it is the
    // optimum, and the search ends there.
    let n = set.n;
    let mut violated = [0usize; MAX_LINES];
    let mut nv = 0;
    for (i, h) in set.all().iter().enumerate() {
        if !h.holds(tau0) {
            violated[nv] = i;
            nv += 1;
        }
    }
    for &i in &violated[..nv] {
        let h = set.rows[i];
        let nn = h.a[0] * h.a[0] + h.a[1] * h.a[1];
        if nn > 0.0 {
            let s = (h.c - h.value(tau0)) / nn;
            let x = [tau0[0] + s * h.a[0], tau0[1] + s * h.a[1]];
            if set.feasible(x) {
                return Projection {
                    tau: x,
                    feasible: true,
                };
            }
        }
    }
    let mut best: Option<([f64; 2], f64)> = None;
    for (k, &i) in violated[..nv].iter().enumerate() {
        let h = set.rows[i];
        for j in 0..n {
            // A pair of two violated lines is met once, from its first one.
            if j == i || violated[..k].contains(&j) {
                continue;
            }
            if let Some(x) = intersect(&h, &set.rows[j]) {
                if set.feasible(x) {
                    let d = dist2(x, tau0);
                    if best.is_none_or(|(_, bd)| d < bd) {
                        best = Some((x, d));
                    }
                }
            }
        }
    }
    match best {
        Some((tau, _)) => Projection {
            tau,
            feasible: true,
        },
        None => Projection {
            tau: least_shortfall(&set.rows[..barriers], tau0, lo, hi),
            feasible: false,
        },
    }
}

/// The torque of the box minimising `max_j (c_j - a_j . tau)` (module docs).
fn least_shortfall(rows: &[HalfPlane], tau0: [f64; 2], lo: [f64; 2], hi: [f64; 2]) -> [f64; 2] {
    if rows.is_empty() || !(tau0[0].is_finite() && tau0[1].is_finite()) {
        return tau0;
    }
    let side = |v: f64, t: f64, s: f64| {
        if v.is_finite() {
            v
        } else {
            t + s * UNLIMITED_BOX
        }
    };
    let lo = [side(lo[0], tau0[0], -1.0), side(lo[1], tau0[1], -1.0)];
    let hi = [side(hi[0], tau0[0], 1.0), side(hi[1], tau0[1], 1.0)];
    let worst = |x: [f64; 2]| {
        rows.iter()
            .map(|h| h.c - h.value(x))
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let inside = |x: [f64; 2]| {
        (0..2).all(|i| {
            x[i] >= lo[i] - 1e-9 * (1.0 + lo[i].abs()) && x[i] <= hi[i] + 1e-9 * (1.0 + hi[i].abs())
        })
    };
    let mut best = (tau0, f64::INFINITY);
    let mut offer = |x: [f64; 2]| {
        if x[0].is_finite() && x[1].is_finite() && inside(x) {
            let x = [x[0].clamp(lo[0], hi[0]), x[1].clamp(lo[1], hi[1])];
            let w = worst(x);
            if w < best.1 {
                best = (x, w);
            }
        }
    };
    // Box corners.
    for x0 in [lo[0], hi[0]] {
        for x1 in [lo[1], hi[1]] {
            offer([x0, x1]);
        }
    }
    // Lines where two shortfalls are equal: (a_j - a_k) . x = c_j - c_k.
    let m = rows.len();
    let mut ties = [HalfPlane::NONE; MAX_TIES];
    let mut nt = 0;
    for j in 0..m {
        for k in j + 1..m {
            if nt < ties.len() {
                ties[nt] = HalfPlane {
                    a: [rows[j].a[0] - rows[k].a[0], rows[j].a[1] - rows[k].a[1]],
                    c: rows[j].c - rows[k].c,
                };
                nt += 1;
            }
        }
    }
    let box_sides = [
        HalfPlane {
            a: [1.0, 0.0],
            c: lo[0],
        },
        HalfPlane {
            a: [1.0, 0.0],
            c: hi[0],
        },
        HalfPlane {
            a: [0.0, 1.0],
            c: lo[1],
        },
        HalfPlane {
            a: [0.0, 1.0],
            c: hi[1],
        },
    ];
    for t in &ties[..nt] {
        for b in &box_sides {
            if let Some(x) = intersect(t, b) {
                offer(x);
            }
        }
        for u in &ties[..nt] {
            if let Some(x) = intersect(t, u) {
                offer(x);
            }
        }
    }
    best.0
}
