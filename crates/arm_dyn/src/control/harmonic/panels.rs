//! Uniform line-source panels and the Kim-Khosla density solve (paper section III.B,
//! "obstacles of arbitrary shape ... represented by a number of panels", ref. \[3\]).
//!
//! # One panel
//!
//! A panel is a segment `[a, b]` of the configuration plane `z` (rad, see
//! [`crate::control::harmonic::cspace`]) of length `L`, unit tangent `t = (b - a) / L`, carrying a uniform
//! density `lambda`. Its potential is the 2-D harmonic kernel of eq. (9) integrated along
//! the segment:
//!
//! ```text
//! j_p(z) = lambda Phi(z),   Phi(z) = int_0^L log|z - a - s t| ds
//!        = (L - u) log r_b + u log r_a - L + v beta
//! grad Phi(z) = log(r_a / r_b) t + beta n_l
//! ```
//!
//! with `u = (z - a) . t`, `v = (z - a) . n_l`, `n_l = (-t_y, t_x)` the left normal,
//! `r_a = |z - a|`, `r_b = |z - b|` and `beta = atan2(cross(a - z, b - z),
//! dot(a - z, b - z))` the signed angle the panel subtends at `z`. `Phi` is harmonic off
//! the segment and continuous across it; its normal derivative jumps by `2 pi` across
//! the segment: approaching the midpoint from the right (the side of the outward normal
//! `n = -n_l`), `n . grad Phi -> pi`.
//!
//! Sign convention: like the sink `c_g log r` (`c_g > 0` attracts), a panel with
//! `lambda < 0` repels (a source of the flow `-grad j`), `lambda > 0` attracts. The
//! solve below picks the signs; a closed obstacle gets zero net strength (its far field
//! is a dipole), as the flux balance of a Neumann obstacle requires.
//!
//! # The Kim-Khosla condition
//!
//! Given an external field `j_e` (the goal sink), the densities make every panel
//! boundary a streamline of `j = j_e + sum_k lambda_k Phi_k`, i.e. no flow enters the
//! C-obstacle, imposed at the panel midpoints `m_i` from the free side:
//!
//! ```text
//! n_i . grad j(m_i) = 0,   i = 1..N:   pi lambda_i + sum_{k != i} lambda_k n_i . grad Phi_k(m_i)
//!                                        = -n_i . grad j_e(m_i)
//! ```
//!
//! a dense `N x N` system solved once by LU (SVD least squares as a fallback when it is
//! singular, e.g. a free pocket enclosed by an obstacle, whose interior Neumann problem
//! fixes the densities only up to a null space).
//!
//! # Cost
//!
//! Evaluating all panels at one point costs one `ln` per vertex (closed loops share
//! vertices) and one `atan2` per panel, no allocation. Building costs `O(N^2)` kernel
//! evaluations plus an `O(N^3)` factorisation.

use nalgebra::{DMatrix, DVector};

use crate::control::harmonic::lu;
use crate::error::ArmError;
use crate::model::state::Vec2;

/// Below this squared distance (rad^2) a vertex is treated as this close, so that the
/// kernel stays finite on the panel ends (its `u log r` terms vanish there anyway).
const R2_FLOOR: f64 = 1e-60;

/// One uniform line-source panel `[a, b]` of the configuration plane `z` (rad).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SourcePanel {
    /// Start point (rad, `z` coordinates).
    pub a: Vec2,
    /// End point (rad, `z` coordinates). Closed loops run with the obstacle on the left.
    pub b: Vec2,
    /// Density `lambda` (units of j per rad of panel; negative repels).
    pub density: f64,
}

impl SourcePanel {
    /// A panel with zero density.
    pub fn new(a: Vec2, b: Vec2) -> Self {
        Self { a, b, density: 0.0 }
    }

    /// Length `L` (rad).
    pub fn length(&self) -> f64 {
        (self.b - self.a).norm()
    }

    /// Midpoint `m` (rad), the collocation point.
    pub fn midpoint(&self) -> Vec2 {
        (self.a + self.b) * 0.5
    }

    /// Unit tangent `t`.
    pub fn tangent(&self) -> Vec2 {
        (self.b - self.a) / self.length()
    }

    /// Outward unit normal `n = (t_y, -t_x)` (right of the direction of travel: out of
    /// the obstacle for loops oriented with the obstacle on the left).
    pub fn normal(&self) -> Vec2 {
        let t = self.tangent();
        Vec2::new(t.y, -t.x)
    }

    /// `Phi(z)` and `grad Phi(z)` for unit density (see the module docs).
    #[inline]
    pub fn unit_potential_gradient(&self, z: Vec2) -> (f64, Vec2) {
        let ra = z - self.a;
        let log_ra = 0.5 * ra.norm_squared().max(R2_FLOOR).ln();
        let log_rb = 0.5 * (z - self.b).norm_squared().max(R2_FLOOR).ln();
        unit_kernel(self.a, self.b, z, log_ra, log_rb)
    }
}

/// `Phi` and `grad Phi` of the unit panel `[a, b]` at `z`, given `log|z - a|` and
/// `log|z - b|` (so that loops can share the vertex logarithms).
#[inline]
fn unit_kernel(a: Vec2, b: Vec2, z: Vec2, log_ra: f64, log_rb: f64) -> (f64, Vec2) {
    let d = b - a;
    let len = d.norm();
    if len == 0.0 {
        return (0.0, Vec2::zeros());
    }
    let za = z - a;
    kernel(
        &Geom { t: d / len, len },
        za,
        za.norm_squared(),
        log_ra,
        log_rb,
    )
}

/// Per-panel constants of the kernel: unit tangent and length.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Geom {
    t: Vec2,
    len: f64,
}

impl Geom {
    fn of(p: &SourcePanel) -> Self {
        let d = p.b - p.a;
        let len = d.norm();
        let t = if len > 0.0 { d / len } else { Vec2::zeros() };
        Self { t, len }
    }
}

/// The kernel from `za = z - a`, `|za|^2` and the two vertex logarithms. With
/// `u = za . t`, `v = cross(t, za)`: `cross(a - z, b - z) = L v` and
/// `dot(a - z, b - z) = |za|^2 - L u`, so `beta` needs no further vector.
#[inline(always)]
fn kernel(g: &Geom, za: Vec2, ra2: f64, log_ra: f64, log_rb: f64) -> (f64, Vec2) {
    let t = g.t;
    let len = g.len;
    let u = za.x * t.x + za.y * t.y;
    let v = t.x * za.y - t.y * za.x;
    let beta = (len * v).atan2(ra2 - len * u);
    let phi = (len - u) * log_rb + u * log_ra - len + v * beta;
    let dl = log_ra - log_rb;
    // t dl + n_l beta, n_l = (-t_y, t_x).
    let grad = Vec2::new(t.x * dl - t.y * beta, t.y * dl + t.x * beta);
    (phi, grad)
}

/// `lambda int_[a,b] log|z - s| ds`: the potential of a uniform line source.
pub fn line_source_potential(a: Vec2, b: Vec2, lambda: f64, z: Vec2) -> f64 {
    lambda * SourcePanel::new(a, b).unit_potential_gradient(z).0
}

/// The closed-form gradient of [`line_source_potential`] with respect to `z`.
pub fn line_source_gradient(a: Vec2, b: Vec2, lambda: f64, z: Vec2) -> Vec2 {
    SourcePanel::new(a, b).unit_potential_gradient(z).1 * lambda
}

/// What the Kim-Khosla solve achieved.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolveReport {
    /// Number of panels (unknowns).
    pub panels: usize,
    /// Largest `|n_i . grad j(m_i)|` after the solve (units of j per rad).
    pub max_normal_flow: f64,
    /// Largest `|n_i . grad j_e(m_i)|` before it, for scale.
    pub max_external_normal_flow: f64,
    /// True when LU failed and the SVD least-squares fallback was used.
    pub used_least_squares: bool,
}

/// Closed loops of panels in `z` (consecutive panels share a vertex, the last panel
/// ends on the first one's start), with their densities.
#[derive(Clone, Debug, Default)]
pub struct PanelSet {
    panels: Vec<SourcePanel>,
    geom: Vec<Geom>,
    loops: Vec<(usize, usize)>,
}

impl PanelSet {
    /// Panels from closed loops of vertices (each with >= 3 vertices; shorter ones are
    /// skipped), densities zero.
    pub fn from_loops(loops: &[Vec<Vec2>]) -> Self {
        let mut panels = Vec::new();
        let mut ranges = Vec::new();
        for poly in loops.iter().filter(|p| p.len() >= 3) {
            let start = panels.len();
            for k in 0..poly.len() {
                panels.push(SourcePanel::new(poly[k], poly[(k + 1) % poly.len()]));
            }
            ranges.push((start, panels.len()));
        }
        let geom = panels.iter().map(Geom::of).collect();
        Self {
            panels,
            geom,
            loops: ranges,
        }
    }

    /// The panels, loop after loop.
    pub fn panels(&self) -> &[SourcePanel] {
        &self.panels
    }

    /// Index ranges `[start, end)` of the loops in [`Self::panels`].
    pub fn loops(&self) -> &[(usize, usize)] {
        &self.loops
    }

    /// True when there is no panel.
    pub fn is_empty(&self) -> bool {
        self.panels.is_empty()
    }

    /// `J(z) = sum_k lambda_k Phi_k(z)` and its gradient. No allocation; one `ln` per
    /// vertex and one `atan2` per panel.
    pub fn potential_gradient(&self, z: Vec2) -> (f64, Vec2) {
        let mut j = 0.0;
        let mut g = Vec2::zeros();
        for &(s, e) in &self.loops {
            let za_first = z - self.panels[s].a;
            let r2_first = za_first.norm_squared();
            let log_first = 0.5 * r2_first.max(R2_FLOOR).ln();
            let (mut za, mut r2_a, mut log_a) = (za_first, r2_first, log_first);
            for k in s..e {
                let (p, geom) = (&self.panels[k], &self.geom[k]);
                // The loop is closed: the last panel ends on the first one's start.
                let (zb, r2_b, log_b) = if k + 1 == e {
                    (za_first, r2_first, log_first)
                } else {
                    let zb = z - p.b;
                    let r2 = zb.norm_squared();
                    (zb, r2, 0.5 * r2.max(R2_FLOOR).ln())
                };
                let (phi, grad) = kernel(geom, za, r2_a, log_a, log_b);
                j += p.density * phi;
                g += grad * p.density;
                (za, r2_a, log_a) = (zb, r2_b, log_b);
            }
        }
        (j, g)
    }

    /// `n_i . grad (J + j_e)` at midpoint `i`, as the one-sided limit from the free side
    /// (the panel's own term is `pi lambda_i`).
    pub fn normal_flow_at_midpoint(
        &self,
        i: usize,
        external_gradient: impl Fn(Vec2) -> Vec2,
    ) -> f64 {
        let pi = &self.panels[i];
        let (m, n) = (pi.midpoint(), pi.normal());
        let mut flow = n.dot(&external_gradient(m)) + core::f64::consts::PI * pi.density;
        for (k, p) in self.panels.iter().enumerate() {
            if k != i {
                flow += p.density * n.dot(&p.unit_potential_gradient(m).1);
            }
        }
        flow
    }

    /// Solves the Kim-Khosla condition `n_i . grad (j_e + J)(m_i) = 0` for the densities,
    /// given the external field's gradient `grad j_e` (see the module docs). Allocates an
    /// `N x N` matrix.
    ///
    /// Errors with [`ArmError::NonFinite`] (`"panel densities"`) when the solve yields a
    /// non-finite density (degenerate geometry).
    pub fn solve_kim_khosla(
        &mut self,
        external_gradient: impl Fn(Vec2) -> Vec2,
    ) -> Result<SolveReport, ArmError> {
        self.solve_kim_khosla_reusing(external_gradient, None)
            .map(|(report, _)| report)
    }

    /// [`PanelSet::solve_kim_khosla`] that reuses what it can of the system `previous`
    /// solved for an earlier panel set (a rebuild of the field for moved obstacles), and
    /// returns this set's system for the next rebuild. The result is bit-identical to
    /// solving from scratch:
    ///
    /// * the matrix entry `A_ik = n_i . grad Phi_k(m_i)` depends only on the end points of
    ///   panels `i` and `k`, so for two panels found with bit-identical end points in
    ///   `previous` it is copied from there instead of evaluated (one `atan2` and two `ln`);
    /// * when the panels and the right-hand side are bit-identical to `previous`'s, the
    ///   densities and the report are `previous`'s (no factorisation);
    /// * otherwise the matrix is factored by `control::harmonic::lu`, which gives
    ///   nalgebra's LU bit for bit, faster.
    pub fn solve_kim_khosla_reusing(
        &mut self,
        external_gradient: impl Fn(Vec2) -> Vec2,
        previous: Option<&KimKhoslaSystem>,
    ) -> Result<(SolveReport, KimKhoslaSystem), ArmError> {
        let n = self.panels.len();
        let keys: Vec<PanelKey> = self.panels.iter().map(panel_key).collect();
        let mut rhs = DVector::<f64>::zeros(n);
        for (i, pi) in self.panels.iter().enumerate() {
            rhs[i] = -pi.normal().dot(&external_gradient(pi.midpoint()));
        }
        if n == 0 {
            let report = SolveReport {
                panels: 0,
                max_normal_flow: 0.0,
                max_external_normal_flow: 0.0,
                used_least_squares: false,
            };
            return Ok((
                report,
                KimKhoslaSystem::new(keys, DMatrix::zeros(0, 0), rhs, DVector::zeros(0), report),
            ));
        }
        if let Some(prev) = previous.filter(|p| p.keys == keys && bits_equal(&p.rhs, &rhs)) {
            for (p, &l) in self.panels.iter_mut().zip(prev.solution.iter()) {
                p.density = l;
            }
            return Ok((prev.report, prev.clone()));
        }
        let cached: Vec<Option<usize>> = match previous {
            Some(prev) => keys.iter().map(|k| prev.index.get(k).copied()).collect(),
            None => vec![None; n],
        };
        let mut a = DMatrix::<f64>::zeros(n, n);
        let mut logs = vec![0.0; n];
        let next = self.next_vertex();
        let any_uncached = cached.iter().any(Option::is_none);
        for i in 0..n {
            let pi = &self.panels[i];
            let (m, nrm) = (pi.midpoint(), pi.normal());
            let row_cached = previous.zip(cached[i]);
            // Rows whose every entry is cached need no logarithm at all.
            if row_cached.is_none() || any_uncached {
                self.vertex_logs(m, &mut logs);
            }
            for k in 0..n {
                a[(i, k)] = if k == i {
                    core::f64::consts::PI
                } else {
                    match (row_cached, cached[k]) {
                        (Some((prev, oi)), Some(ok)) if oi != ok => prev.matrix[(oi, ok)],
                        _ => nrm.dot(&self.unit_gradient_with_logs(k, next[k], m, &logs)),
                    }
                };
            }
        }
        let max_external_normal_flow = rhs.amax();
        let mut used_least_squares = false;
        let lu_solution = lu::solve(&a, &rhs).filter(|x| {
            let r = &a * x - &rhs;
            x.iter().all(|v| v.is_finite()) && r.amax() <= 1e-9 * (1.0 + max_external_normal_flow)
        });
        let x = match lu_solution {
            Some(x) => x,
            None => {
                used_least_squares = true;
                let svd = a.clone().svd(true, true);
                let tol = 1e-12 * svd.singular_values.max();
                svd.solve(&rhs, tol).map_err(|_| ArmError::NonFinite {
                    name: "panel densities",
                    value: f64::NAN,
                })?
            }
        };
        if let Some(bad) = x.iter().copied().find(|v| !v.is_finite()) {
            return Err(ArmError::NonFinite {
                name: "panel densities",
                value: bad,
            });
        }
        for (p, &l) in self.panels.iter_mut().zip(x.iter()) {
            p.density = l;
        }
        let max_normal_flow = (&a * &x - &rhs).amax();
        let report = SolveReport {
            panels: n,
            max_normal_flow,
            max_external_normal_flow,
            used_least_squares,
        };
        Ok((report, KimKhoslaSystem::new(keys, a, rhs, x, report)))
    }
}

impl PanelSet {
    /// `log|z - a_k|` for every panel start `a_k` into `logs` (the end of panel `k` is
    /// the start of the next one in its loop, so these are all the vertex logarithms),
    /// computed as [`SourcePanel::unit_potential_gradient`] computes them.
    fn vertex_logs(&self, z: Vec2, logs: &mut [f64]) {
        for (l, p) in logs.iter_mut().zip(&self.panels) {
            *l = 0.5 * (z - p.a).norm_squared().max(R2_FLOOR).ln();
        }
    }

    /// `grad Phi_k(z)` from the vertex logarithms of [`PanelSet::vertex_logs`]:
    /// bit-identical to `panels[k].unit_potential_gradient(z).1` (the same operations on
    /// the same values; a closed loop's panel ends exactly where the next one starts).
    fn unit_gradient_with_logs(&self, k: usize, next: usize, z: Vec2, logs: &[f64]) -> Vec2 {
        let p = &self.panels[k];
        let geom = &self.geom[k];
        if geom.len == 0.0 {
            return p.unit_potential_gradient(z).1;
        }
        let log_b = if self.panels[next].a == p.b {
            logs[next]
        } else {
            0.5 * (z - p.b).norm_squared().max(R2_FLOOR).ln()
        };
        let za = z - p.a;
        kernel(geom, za, za.norm_squared(), logs[k], log_b).1
    }

    /// For every panel, the index of the panel that starts where it ends (the next one in
    /// its loop, the first after the last).
    fn next_vertex(&self) -> Vec<usize> {
        let mut next: Vec<usize> = (1..=self.panels.len()).collect();
        for &(s, e) in &self.loops {
            if e > s {
                next[e - 1] = s;
            }
        }
        next
    }
}

/// A panel's end points as bits: two panels with equal keys have equal matrix rows and
/// columns.
type PanelKey = [u64; 4];

fn panel_key(p: &SourcePanel) -> PanelKey {
    [
        p.a.x.to_bits(),
        p.a.y.to_bits(),
        p.b.x.to_bits(),
        p.b.y.to_bits(),
    ]
}

fn bits_equal(a: &DVector<f64>, b: &DVector<f64>) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b.iter())
            .all(|(x, y)| x.to_bits() == y.to_bits())
}

/// A solved Kim-Khosla system (panels by their end points, matrix, right-hand side,
/// densities, report), kept by a field built for moving obstacles so that the next
/// rebuild can reuse it ([`PanelSet::solve_kim_khosla_reusing`]). Holds `N^2` floats.
#[derive(Clone, Debug)]
pub struct KimKhoslaSystem {
    keys: Vec<PanelKey>,
    index: std::collections::HashMap<PanelKey, usize>,
    matrix: DMatrix<f64>,
    rhs: DVector<f64>,
    solution: DVector<f64>,
    report: SolveReport,
}

impl KimKhoslaSystem {
    fn new(
        keys: Vec<PanelKey>,
        matrix: DMatrix<f64>,
        rhs: DVector<f64>,
        solution: DVector<f64>,
        report: SolveReport,
    ) -> Self {
        let index = keys.iter().enumerate().map(|(i, &k)| (k, i)).collect();
        Self {
            keys,
            index,
            matrix,
            rhs,
            solution,
            report,
        }
    }

    /// Number of panels (unknowns).
    pub fn len(&self) -> usize {
        self.keys.len()
    }

    /// True when the system has no panel.
    pub fn is_empty(&self) -> bool {
        self.keys.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kernel_is_continuous_across_the_panel_with_a_normal_jump_of_two_pi() {
        let p = SourcePanel::new(Vec2::new(0.1, 0.2), Vec2::new(0.7, 0.5));
        let m = p.midpoint();
        let n = p.normal();
        let (phi_out, g_out) = p.unit_potential_gradient(m + n * 1e-9);
        let (phi_in, g_in) = p.unit_potential_gradient(m - n * 1e-9);
        assert!((phi_out - phi_in).abs() < 1e-8);
        assert!((n.dot(&g_out) - core::f64::consts::PI).abs() < 1e-6);
        assert!((n.dot(&g_in) + core::f64::consts::PI).abs() < 1e-6);
    }

    #[test]
    fn the_assembled_matrix_is_the_per_panel_kernel_bit_for_bit() {
        // Two loops (one with a split edge), assembled with shared vertex logarithms and
        // then again reusing the first system for a set where one loop moved: every entry
        // equals n_i . grad Phi_k(m_i) evaluated panel by panel.
        let square = |c: Vec2, h: f64| {
            vec![
                c + Vec2::new(-h, -h),
                c + Vec2::new(0.0, -h),
                c + Vec2::new(h, -h),
                c + Vec2::new(h, h),
                c + Vec2::new(-h, h),
            ]
        };
        let tri = vec![
            Vec2::new(2.0, 0.1),
            Vec2::new(2.7, 0.4),
            Vec2::new(2.2, 0.9),
        ];
        let ext = |z: Vec2| Vec2::new(z.x - 0.3, z.y + 0.2) * 0.7;
        let mut first = PanelSet::from_loops(&[square(Vec2::new(0.0, 0.0), 0.4), tri.clone()]);
        let (_, sys1) = first.solve_kim_khosla_reusing(ext, None).unwrap();
        let mut moved = PanelSet::from_loops(&[square(Vec2::new(0.1, -0.2), 0.4), tri]);
        let (_, sys2) = moved.solve_kim_khosla_reusing(ext, Some(&sys1)).unwrap();
        let mut scratch = moved.clone();
        let r_scratch = scratch.solve_kim_khosla(ext).unwrap();
        for (set, sys) in [(&first, &sys1), (&moved, &sys2)] {
            let ps = set.panels();
            for (i, pi) in ps.iter().enumerate() {
                for (k, pk) in ps.iter().enumerate() {
                    let want = if i == k {
                        core::f64::consts::PI
                    } else {
                        pi.normal()
                            .dot(&pk.unit_potential_gradient(pi.midpoint()).1)
                    };
                    assert_eq!(sys.matrix[(i, k)].to_bits(), want.to_bits(), "({i}, {k})");
                }
            }
        }
        for (a, b) in moved.panels().iter().zip(scratch.panels()) {
            assert_eq!(a.density.to_bits(), b.density.to_bits());
        }
        assert_eq!(sys2.report, r_scratch);
        // The same panels again: the densities come back without a solve, unchanged.
        let mut again = moved.clone();
        let (r3, _) = again.solve_kim_khosla_reusing(ext, Some(&sys2)).unwrap();
        assert_eq!(r3, r_scratch);
        for (a, b) in again.panels().iter().zip(scratch.panels()) {
            assert_eq!(a.density.to_bits(), b.density.to_bits());
        }
    }

    #[test]
    fn shared_vertex_evaluation_matches_per_panel_evaluation() {
        let square = vec![
            Vec2::new(0.0, 0.0),
            Vec2::new(1.0, 0.0),
            Vec2::new(1.0, 1.0),
            Vec2::new(0.0, 1.0),
        ];
        let mut set = PanelSet::from_loops(&[square]);
        for (k, p) in set.panels.iter_mut().enumerate() {
            p.density = 0.3 * k as f64 - 0.4;
        }
        let z = Vec2::new(2.1, -0.4);
        let (j, g) = set.potential_gradient(z);
        let (mut j2, mut g2) = (0.0, Vec2::zeros());
        for p in set.panels() {
            let (phi, grad) = p.unit_potential_gradient(z);
            j2 += p.density * phi;
            g2 += grad * p.density;
        }
        assert!((j - j2).abs() < 1e-13 && (g - g2).norm() < 1e-13);
    }
}
