//! Setup shared by the geometry and control benches. Each bench is its own crate and
//! includes this module with `mod common;` (a subdirectory, so cargo does not take it for
//! a bench target).

use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::{Point, Vec2};

/// docs/design.md section 5's Case 2 obstacles (m, base frame): box at (1.3, 0.5) with half
/// extents (0.25, 0.08); disk at (-1.3, 0.25), r 0.15; disk r 0.12 from (-0.5, -2.6)
/// moving up at 0.3 m/s. Each bench appends its own fourth obstacle.
pub fn case2_obstacles() -> Vec<Obstacle> {
    vec![
        Obstacle::boxed(Point::new(1.3, 0.5), Vec2::new(0.25, 0.08), 0.0).unwrap(),
        Obstacle::disk(Point::new(-1.3, 0.25), 0.15).unwrap(),
        Obstacle::disk(Point::new(-0.5, -2.6), 0.12)
            .unwrap()
            .with_motion(Motion::constant_velocity(Vec2::new(0.0, 0.3)).unwrap())
            .unwrap(),
    ]
}

/// The next index of a cycle of `len` items: a compare, not `%` (whose integer division
/// would add about 10 ns to every measured iteration).
#[inline(always)]
pub fn next(i: usize, len: usize) -> usize {
    if i + 1 >= len {
        0
    } else {
        i + 1
    }
}
