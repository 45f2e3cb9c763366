//! The parameters of the harmonic field and controller (the `[controller]` table of
//! `kind = "harmonic"`) and the bounds that keep construction finite.

use serde::{Deserialize, Serialize};

use crate::control::harmonic::cspace::Domain;
use crate::error::{non_negative, positive, ArmError};
use crate::model::arm::PAPER_KD;
use crate::model::per_joint::per_joint;

/// Parameters of the harmonic field and controller: the `[controller]` table of
/// `kind = "harmonic"` (every key optional, [`HarmonicParams::default`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct HarmonicParams {
    /// Damping gains K_D (N m s / rad). They both damp the arm in (16) and define the
    /// C-space scaling `z = diag(sqrt(K_D,i / K_D,1)) q`.
    #[serde(deserialize_with = "per_joint")]
    pub kd: [f64; 2],
    /// Sink strength `c_g` (J): the torque far from the goal is about `c_g / r`.
    pub sink_strength: f64,
    /// Radius of the goal ball `eps` (rad, in `z`): the well's radius and the bump's.
    pub eps: f64,
    /// Clearance samples per axis over the domain (>= 8).
    pub grid: usize,
    /// The clearance level `c_0` (m) whose contour bounds the C-obstacles; a small
    /// positive margin, since the arm's inertia lets it cut streamlines.
    pub contour_level: f64,
    /// Douglas-Peucker tolerance of the contour simplification (rad, in `z`).
    pub simplify_tol: f64,
    /// Longest panel after simplification (rad, in `z`).
    pub max_panel_len: f64,
    /// The joint box the C-obstacles are sampled on (default `[-pi, pi]^2`).
    pub domain: Domain,
}

impl Default for HarmonicParams {
    /// The values tuned on docs/design.md section 5's scenes (tests/harmonic_closed_loop.rs):
    /// paper `K_D`, `c_g = 4 J`, `eps = 0.4 rad`, a 96 x 96 grid, a 0.06 m margin, panels
    /// of at most 0.1 rad (about 200-250 panels for those scenes). Cases 1a and 1b reach
    /// the goal (0.05 rad) in about 17.6 s and 13.3 s with 0.074 m and 0.196 m of
    /// clearance.
    fn default() -> Self {
        Self {
            kd: PAPER_KD,
            sink_strength: 4.0,
            eps: 0.4,
            grid: 96,
            contour_level: 0.06,
            simplify_tol: 0.01,
            max_panel_len: 0.1,
            domain: Domain::default(),
        }
    }
}

/// Largest clearance grid per axis accepted by [`HarmonicParams::validate`].
pub const MAX_GRID: usize = 512;
/// Most source panels [`crate::control::harmonic::HarmonicField::from_clearance`] builds (the dense density solve:
/// 32 MiB and about 3e9 flops at this size); more is refused naming `panels`.
pub const MAX_PANELS: usize = 2048;
/// Smallest `max_panel_len` (rad) accepted by [`HarmonicParams::validate`].
pub const MIN_PANEL_LEN: f64 = 0.01;

impl HarmonicParams {
    /// Checks every parameter (finite, signs, counts, and the bounds [`MAX_GRID`] and
    /// [`MIN_PANEL_LEN`] that keep construction within milliseconds to seconds).
    pub fn validate(&self) -> Result<(), ArmError> {
        positive("kd[0]", self.kd[0])?;
        positive("kd[1]", self.kd[1])?;
        positive("sink_strength", self.sink_strength)?;
        positive("eps", self.eps)?;
        if self.grid < 8 {
            return Err(ArmError::TooFew {
                name: "grid",
                got: self.grid,
                min: 8,
            });
        }
        // Bounds that keep construction finite: the clearance grid is grid^2 samples and
        // the density solve is dense in the panel count (about perimeter / max_panel_len).
        if self.grid > MAX_GRID {
            return Err(ArmError::OutOfRange {
                name: "grid",
                value: self.grid as f64,
                expected: "<= 512 samples per axis",
            });
        }
        non_negative("contour_level", self.contour_level)?;
        non_negative("simplify_tol", self.simplify_tol)?;
        positive("max_panel_len", self.max_panel_len)?;
        if self.max_panel_len < MIN_PANEL_LEN {
            return Err(ArmError::OutOfRange {
                name: "max_panel_len",
                value: self.max_panel_len,
                expected: ">= 0.01 rad",
            });
        }
        self.domain.validate()
    }
}
