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
        let n = self.panels.len();
        if n == 0 {
            return Ok(SolveReport {
                panels: 0,
                max_normal_flow: 0.0,
                max_external_normal_flow: 0.0,
                used_least_squares: false,
            });
        }
        let mut a = DMatrix::<f64>::zeros(n, n);
        let mut rhs = DVector::<f64>::zeros(n);
        for i in 0..n {
            let pi = &self.panels[i];
            let (m, nrm) = (pi.midpoint(), pi.normal());
            rhs[i] = -nrm.dot(&external_gradient(m));
            for (k, p) in self.panels.iter().enumerate() {
                a[(i, k)] = if k == i {
                    core::f64::consts::PI
                } else {
                    nrm.dot(&p.unit_potential_gradient(m).1)
                };
            }
        }
        let max_external_normal_flow = rhs.amax();
        let mut used_least_squares = false;
        let lu_solution = a.clone().lu().solve(&rhs).filter(|x| {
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
        Ok(SolveReport {
            panels: n,
            max_normal_flow,
            max_external_normal_flow,
            used_least_squares,
        })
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
