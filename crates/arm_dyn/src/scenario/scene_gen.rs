//! Seeded random scenes: obstacles, start and goal drawn from a tiny own PRNG, so a seed
//! gives the same [`Scenario`] on every machine and every run (no dependency, no global
//! state).
//!
//! [`random_scene`] draws, in this order: the start and goal configurations (uniform in
//! [`SceneGenConfig::q_range`], redrawn until they are at least
//! [`SceneGenConfig::min_goal_distance`] apart), the number of obstacles, then each
//! obstacle (shape, size, position uniform in an annulus about the base, optional constant
//! velocity). An obstacle is kept only if at `t = 0` both link capsules have at least
//! [`SceneGenConfig::clearance`] to it at the start *and* at the goal configuration (so the
//! scene never starts in contact and the goal is not inside an obstacle); otherwise it is
//! redrawn, up to [`SceneGenConfig::max_attempts`] draws per obstacle, after which the scene
//! simply has fewer obstacles. Moving obstacles may of course reach the arm later: that is
//! the point of them.

use crate::control::config::ControllerConfig;
use crate::error::{finite, non_negative, positive, ArmError};
use crate::geometry::capsule::LinkCapsule;
use crate::geometry::distance::capsule_obstacle;
use crate::geometry::motion::Motion;
use crate::geometry::obstacle::Obstacle;
use crate::geometry::obstacle::{ObstacleConfig, Shape};
use crate::geometry::self_collision::{self_separation, DEFAULT_EXCLUSION_RADII};
use crate::model::arm::TwoLinkArm;
use crate::model::arm_config::ArmConfig;
use crate::model::state::Vec2;
use crate::model::state::{ArmState, Point};
use crate::scenario::{Goal, Scenario};
use crate::sim::config::{Limits, SimConfig};

/// SplitMix64 (Steele, Lea and Flood, 2014; the seeding generator of the xoshiro family):
/// a 64-bit state advanced by the golden-ratio increment and scrambled by two
/// multiply-xorshift rounds. Period 2^64, passes BigCrush; plenty for drawing scenes, not
/// for cryptography.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator seeded with `seed` (any value, 0 included).
    pub fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`: the top 53 bits scaled by 2^-53.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in `[lo, hi)` (`lo` when `hi <= lo`).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        if hi <= lo {
            lo
        } else {
            lo + (hi - lo) * self.next_f64()
        }
    }

    /// Uniform integer in `[lo, hi]` (inclusive; `lo` when `hi <= lo`). Modulo bias below
    /// 2^-50 for the small ranges used here.
    pub fn range_inclusive(&mut self, lo: usize, hi: usize) -> usize {
        if hi <= lo {
            lo
        } else {
            lo + (self.next_u64() % (hi - lo + 1) as u64) as usize
        }
    }
}

/// What [`random_scene`] draws from. Units: m, rad, m/s. `Default` in the field docs;
/// every field optional when read (a range is `[lo, hi]`).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SceneGenConfig {
    /// Number of obstacles, inclusive range (1, 4).
    pub obstacles: (usize, usize),
    /// Probability that an obstacle is a box rather than a disk (0.5).
    pub box_probability: f64,
    /// Disk radius range (0.08, 0.2) m.
    pub disk_radius: (f64, f64),
    /// Box half side range (0.04, 0.25) m, per side; boxes get a uniform angle in [0, pi).
    pub box_half_extent: (f64, f64),
    /// Distance of obstacle centres from the base (0.5, 2.0) m.
    pub center_distance: (f64, f64),
    /// Probability that an obstacle moves (0.0).
    pub moving_probability: f64,
    /// Largest speed of a moving obstacle (0.3 m/s); direction uniform, speed uniform in
    /// `[0, max_speed)`.
    pub max_speed: f64,
    /// Ranges of `q1` and `q2` for the start and the goal ((-1.5, 1.5) each, rad).
    pub q_range: [(f64, f64); 2],
    /// Smallest `|q_d - q_0|` (2-norm), 0.5 rad.
    pub min_goal_distance: f64,
    /// Smallest link clearance to every obstacle at the start and goal configurations at
    /// `t = 0` (0.1 m).
    pub clearance: f64,
    /// Draws per obstacle before giving up on it (200).
    pub max_attempts: usize,
    /// The controller of the scene (fuzzy, paper gains).
    pub controller: ControllerConfig,
    /// Simulation settings of the scene (defaults).
    pub sim: SimConfig,
}

impl Default for SceneGenConfig {
    fn default() -> Self {
        Self {
            obstacles: (1, 4),
            box_probability: 0.5,
            disk_radius: (0.08, 0.2),
            box_half_extent: (0.04, 0.25),
            center_distance: (0.5, 2.0),
            moving_probability: 0.0,
            max_speed: 0.3,
            q_range: [(-1.5, 1.5), (-1.5, 1.5)],
            min_goal_distance: 0.5,
            clearance: 0.1,
            max_attempts: 200,
            controller: ControllerConfig::default(),
            sim: SimConfig::default(),
        }
    }
}

/// Most obstacles [`random_scene`] draws ([`SceneGenConfig::validate`] refuses more).
pub const MAX_SCENE_OBSTACLES: usize = 256;
/// Largest [`SceneGenConfig::max_attempts`]: with at most [`MAX_SCENE_OBSTACLES`]
/// obstacles and one shared budget for start and goal, a scene takes at most
/// `(3 + MAX_SCENE_OBSTACLES) * MAX_SCENE_ATTEMPTS` draws (about 2.6e8 in the worst case;
/// each draw is a few distance queries).
pub const MAX_SCENE_ATTEMPTS: usize = 1_000_000;

impl SceneGenConfig {
    /// Checks the settings: finite values, ranges with `lo <= hi`, positive sizes,
    /// probabilities in [0, 1], non-negative speed, distances and clearance,
    /// `obstacles.0 <= obstacles.1 <= MAX_SCENE_OBSTACLES` and
    /// `max_attempts <= MAX_SCENE_ATTEMPTS`. The error names the field
    /// (`"disk_radius[0]"`, ...).
    pub fn validate(&self) -> Result<(), ArmError> {
        fn ordered(name: [&'static str; 2], (lo, hi): (f64, f64)) -> Result<(), ArmError> {
            finite(name[0], lo)?;
            finite(name[1], hi)?;
            if lo > hi {
                return Err(ArmError::OutOfRange {
                    name: name[0],
                    value: lo,
                    expected: "<= the upper end of its range",
                });
            }
            Ok(())
        }
        fn probability(name: &'static str, p: f64) -> Result<(), ArmError> {
            if !(0.0..=1.0).contains(&finite(name, p)?) {
                return Err(ArmError::OutOfRange {
                    name,
                    value: p,
                    expected: "in [0, 1]",
                });
            }
            Ok(())
        }
        if self.obstacles.0 > self.obstacles.1 {
            return Err(ArmError::OutOfRange {
                name: "obstacles[0]",
                value: self.obstacles.0 as f64,
                expected: "<= obstacles[1]",
            });
        }
        if self.obstacles.1 > MAX_SCENE_OBSTACLES {
            return Err(ArmError::OutOfRange {
                name: "obstacles[1]",
                value: self.obstacles.1 as f64,
                expected: "<= 256 (MAX_SCENE_OBSTACLES)",
            });
        }
        if self.max_attempts > MAX_SCENE_ATTEMPTS {
            return Err(ArmError::OutOfRange {
                name: "max_attempts",
                value: self.max_attempts as f64,
                expected: "<= 1000000 (MAX_SCENE_ATTEMPTS)",
            });
        }
        probability("box_probability", self.box_probability)?;
        probability("moving_probability", self.moving_probability)?;
        ordered(["disk_radius[0]", "disk_radius[1]"], self.disk_radius)?;
        positive("disk_radius[0]", self.disk_radius.0)?;
        ordered(
            ["box_half_extent[0]", "box_half_extent[1]"],
            self.box_half_extent,
        )?;
        positive("box_half_extent[0]", self.box_half_extent.0)?;
        ordered(
            ["center_distance[0]", "center_distance[1]"],
            self.center_distance,
        )?;
        non_negative("center_distance[0]", self.center_distance.0)?;
        ordered(["q_range[0][0]", "q_range[0][1]"], self.q_range[0])?;
        ordered(["q_range[1][0]", "q_range[1][1]"], self.q_range[1])?;
        non_negative("max_speed", self.max_speed)?;
        non_negative("min_goal_distance", self.min_goal_distance)?;
        non_negative("clearance", self.clearance)?;
        Ok(())
    }
}

/// The smallest signed distance (m) from either link at `q` to `obstacle` at `t = 0`.
fn arm_gap(arm: &TwoLinkArm, q: Vec2, obstacle: &Obstacle) -> f64 {
    arm.link_segments(q)
        .iter()
        .map(|s| capsule_obstacle(&LinkCapsule::from_segment(s, arm.radius()), obstacle, 0.0))
        .map(|s| s.signed_distance())
        .fold(f64::INFINITY, f64::min)
}

/// A random scene for `seed` (module docs), on the paper's arm. Deterministic: the same
/// seed and config give the same scenario. The result validates
/// ([`Scenario::validate`]) when `config` is sensible (positive sizes within reach).
pub fn random_scene(seed: u64, config: &SceneGenConfig) -> Scenario {
    let mut rng = SplitMix64::new(seed);
    let arm = TwoLinkArm::paper();
    let exclusion = DEFAULT_EXCLUSION_RADII * arm.radius();
    let [r1, r2] = config.q_range;
    // One budget of redraws for the start and the goal together (linear in
    // `max_attempts`, never its square): while it lasts the draws are exactly those of a
    // separate budget per draw, so scenes that find their start and goal are unchanged.
    let mut redraws = 3 * config.max_attempts;
    let mut draw_q = |rng: &mut SplitMix64| {
        let mut q = Vec2::new(rng.uniform(r1.0, r1.1), rng.uniform(r2.0, r2.1));
        // Never start or aim folded onto link 1; after `max_attempts` draws (a `q_range`
        // with only folded configurations) the last draw stands, and the scenario fails
        // validation (self-collision at the start) instead of looping forever.
        for _ in 0..config.max_attempts {
            if self_separation(&arm.link_segments(q), arm.radius(), exclusion) > 0.0 {
                break;
            }
            if redraws == 0 {
                break;
            }
            redraws -= 1;
            q = Vec2::new(rng.uniform(r1.0, r1.1), rng.uniform(r2.0, r2.1));
        }
        q
    };
    let start = draw_q(&mut rng);
    let mut goal = draw_q(&mut rng);
    for _ in 0..config.max_attempts {
        if (goal - start).norm() >= config.min_goal_distance {
            break;
        }
        goal = draw_q(&mut rng);
    }

    let n = rng.range_inclusive(config.obstacles.0, config.obstacles.1);
    let mut obstacles = Vec::with_capacity(n.min(MAX_SCENE_OBSTACLES));
    for _ in 0..n {
        for _ in 0..config.max_attempts {
            let dist = rng.uniform(config.center_distance.0, config.center_distance.1);
            let dir = rng.uniform(-std::f64::consts::PI, std::f64::consts::PI);
            let center = [dist * dir.cos(), dist * dir.sin()];
            let is_box = rng.next_f64() < config.box_probability;
            let (lo, hi) = config.box_half_extent;
            let size = if is_box {
                [
                    rng.uniform(lo, hi),
                    rng.uniform(lo, hi),
                    rng.uniform(0.0, std::f64::consts::PI),
                ]
            } else {
                [
                    rng.uniform(config.disk_radius.0, config.disk_radius.1),
                    0.0,
                    0.0,
                ]
            };
            let motion = if rng.next_f64() < config.moving_probability {
                let speed = rng.uniform(0.0, config.max_speed);
                let heading = rng.uniform(-std::f64::consts::PI, std::f64::consts::PI);
                Motion::ConstantVelocity {
                    velocity: Vec2::new(speed * heading.cos(), speed * heading.sin()),
                }
            } else {
                Motion::Static
            };
            let shape = if is_box {
                Shape::Box {
                    half_extents: Vec2::new(size[0], size[1]),
                    angle: size[2],
                }
            } else {
                Shape::Disk { radius: size[0] }
            };
            let spec = ObstacleConfig {
                center: Some(Point::new(center[0], center[1])),
                shape,
                motion,
                name: None,
            };
            let Ok(built) = spec.build() else {
                continue;
            };
            if arm_gap(&arm, start, &built) >= config.clearance
                && arm_gap(&arm, goal, &built) >= config.clearance
            {
                obstacles.push(spec);
                break;
            }
        }
    }

    Scenario {
        name: format!("random_{seed}"),
        description: format!(
            "Random scene from seed {seed} ({} obstacles), scene_gen::random_scene.",
            obstacles.len()
        ),
        arm: ArmConfig::default(),
        controller: config.controller,
        start: ArmState::new(start, Vec2::zeros()),
        goal: Goal { q: goal },
        obstacles,
        sim: config.sim,
        limits: Limits::default(),
        safety: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_reference_values() {
        // First outputs for seed 0 (the published reference sequence).
        let mut r = SplitMix64::new(0);
        assert_eq!(r.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(r.next_u64(), 0x6E78_9E6A_A1B9_65F4);
        assert_eq!(r.next_u64(), 0x06C4_5D18_8009_454F);
    }

    #[test]
    fn hopeless_search_is_linear_in_max_attempts() {
        // Issue 17 item 6: only folded start/goal configurations and an unreachable goal
        // distance used to cost max_attempts^2 draws (4e8 here: minutes); now 4e4.
        let config = SceneGenConfig {
            q_range: [(0.0, 0.0), (3.1, 3.13)],
            min_goal_distance: 100.0,
            max_attempts: 10_000,
            obstacles: (0, 0),
            ..SceneGenConfig::default()
        };
        config.validate().unwrap();
        let t = std::time::Instant::now();
        let _ = random_scene(1, &config);
        assert!(t.elapsed().as_secs_f64() < 5.0, "{:?}", t.elapsed());
    }

    #[test]
    fn huge_counts_are_refused_by_name() {
        // Issue 17 item 5: (2^64 - 1) obstacles overflowed the capacity (a panic).
        let huge = SceneGenConfig {
            obstacles: (usize::MAX, usize::MAX),
            ..SceneGenConfig::default()
        };
        assert!(matches!(
            huge.validate(),
            Err(ArmError::OutOfRange {
                name: "obstacles[1]",
                ..
            })
        ));
        let attempts = SceneGenConfig {
            max_attempts: MAX_SCENE_ATTEMPTS + 1,
            ..SceneGenConfig::default()
        };
        assert!(matches!(
            attempts.validate(),
            Err(ArmError::OutOfRange {
                name: "max_attempts",
                ..
            })
        ));
    }

    #[test]
    fn unit_interval() {
        let mut r = SplitMix64::new(42);
        for _ in 0..10_000 {
            let x = r.next_f64();
            assert!((0.0..1.0).contains(&x));
        }
    }
}
