//! Integration tests of `arm_dyn::geometry`: obstacles and their motions, capsule-obstacle
//! separations, sensing.

mod capsules;
mod obstacles;
mod polygon_closed_form;
mod proximity;

use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::Point;

fn pt(x: f64, y: f64) -> Point {
    Point::new(x, y)
}

fn close_pt(a: Point, b: Point, tol: f64) -> bool {
    (a - b).norm() <= tol
}

/// A static disk of radius `r` centred at `(x, y)`.
fn disk(x: f64, y: f64, r: f64) -> Obstacle {
    Obstacle::disk(pt(x, y), r).unwrap()
}
