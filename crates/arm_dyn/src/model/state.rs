//! Shared small value types: 2-vectors, 2x2 matrices, points and the joint state.

/// A 2-vector (joint space: rad, rad/s, N m; workspace: m), fixed size, on the stack.
pub type Vec2 = nalgebra::Vector2<f64>;
/// A 2x2 matrix (e.g. the mass matrix, kg m^2).
pub type Mat2 = nalgebra::Matrix2<f64>;
/// A point of the workspace plane (m), base frame: x right, y up.
pub type Point = nalgebra::Point2<f64>;

/// Joint state of the two-link arm: positions `q` (rad, from the downward vertical,
/// counter-clockwise positive) and velocities `qdot` (rad/s).
///
/// The `[start]` table of a scenario file: `q` required, `qdot` optional (zero).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArmState {
    /// Joint angles (rad).
    pub q: Vec2,
    /// Joint velocities (rad/s).
    #[serde(default = "Vec2::zeros")]
    pub qdot: Vec2,
}

impl ArmState {
    /// A state from angles and velocities.
    pub fn new(q: Vec2, qdot: Vec2) -> Self {
        Self { q, qdot }
    }

    /// At rest at `q`.
    pub fn at_rest(q: Vec2) -> Self {
        Self {
            q,
            qdot: Vec2::zeros(),
        }
    }

    /// True when every component is finite.
    pub fn is_finite(&self) -> bool {
        self.q.iter().chain(self.qdot.iter()).all(|v| v.is_finite())
    }
}
