//! Case 2 of the paper (scenarios/paper_case2.toml, docs/design.md section 5): the paper's
//! arm from `q = (1.0, 0.3)` to `q_d = (-1.0, 0.3)` rad past a static box and disk and a
//! disk rising at 0.3 m/s, fuzzy reactive control with the file's gains, RK4 at 1 kHz for
//! at most 20 s, and the simulator's default stop rules (`SimConfig::default()`).

use arm_dyn::control::fuzzy_reactive::{FuzzyGains, FuzzyReactive};
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::{ArmError, ArmState, Point, Vec2};

/// Control period (s): 1 kHz.
pub const DT: f64 = 1e-3;
/// Ticks: 20 s.
pub const TICKS: usize = 20_000;
/// Goal tolerance `|q_d - q|_inf` (rad).
pub const GOAL_TOLERANCE: f64 = 0.05;
/// Settled speed `|qdot|_inf` (rad/s).
pub const SETTLE_SPEED: f64 = 0.05;
/// Ticks the settled condition must hold (0.5 s).
pub const SETTLE_TICKS: usize = 500;
/// Stall speed (rad/s).
pub const STALL_SPEED: f64 = 0.01;
/// Ticks a stall must last (3 s).
pub const STALL_TICKS: usize = 3000;
/// Self-collision: the length of link 2 left out at the elbow, in capsule radii
/// (`arm_dyn::geometry::self_collision::DEFAULT_EXCLUSION_RADII`).
pub const EXCLUSION_RADII: f64 = 6.0;

/// The scenario file's `[controller]` table.
pub const GAINS: FuzzyGains = FuzzyGains {
    e_range: [1.5, 3.0],
    torque_gain: [15.0, 70.0],
    d_mid: [0.05, 0.20],
    d_far: [0.15, 0.35],
    approach: [0.15, 0.15],
    kd: [8.0, 15.0],
    kp_attract: [0.0, 0.0],
    table: None,
    // The paper preset: no robust mechanism (and no safety filter in this loop).
    ..FuzzyGains::paper_defaults()
};

/// Start state (rad, rad/s).
pub fn start() -> ArmState {
    ArmState::at_rest(Vec2::new(1.0, 0.3))
}

/// Goal `q_d` (rad).
pub fn goal() -> Vec2 {
    Vec2::new(-1.0, 0.3)
}

/// The plant: the paper's arm.
pub fn arm() -> TwoLinkArm {
    TwoLinkArm::paper()
}

/// The controller: the paper's arm model and [`GAINS`].
pub fn controller() -> Result<FuzzyReactive, ArmError> {
    FuzzyReactive::new(arm(), GAINS)
}

/// The three obstacles, in the file's order: box, static disk, rising disk.
pub fn obstacles() -> Result<[Obstacle; 3], ArmError> {
    Ok([
        Obstacle::boxed(Point::new(1.3, 0.5), Vec2::new(0.25, 0.08), 0.0)?,
        Obstacle::disk(Point::new(-1.3, 0.25), 0.15)?,
        Obstacle::disk(Point::new(-0.5, -2.6), 0.12)?
            .with_motion(Motion::constant_velocity(Vec2::new(0.0, 0.3))?)?,
    ])
}

/// Case 2 plus a fourth obstacle (a static disk at (0, 1.6) m, radius 0.1 m, beyond the
/// arm's reach of 1.794 m plus radius only near the top), for the cost of a tick with 4
/// obstacles.
pub fn obstacles4() -> Result<[Obstacle; 4], ArmError> {
    let [a, b, c] = obstacles()?;
    Ok([a, b, c, Obstacle::disk(Point::new(0.0, 1.6), 0.1)?])
}
