//! Obstacles: a rigid convex shape (disk, oriented box, convex polygon) whose reference
//! point follows a [`Motion`].
//!
//! Frames (docs/design.md section 1): base frame, x right, y up, metres; angles in rad, CCW
//! positive from +x. A shape is described in the obstacle's local frame, whose origin is
//! the obstacle's reference point (its "center") and whose axes are the base axes rotated
//! by the shape's angle (`Box::angle`; 0 for disks and polygons). Obstacles translate
//! only: the angle does not change with time.
//!
//! A local point `v` is at `position_at(t) + R(angle) v` in the base frame, with
//! `R(a) = [[cos a, -sin a], [sin a, cos a]]`.
//!
//! Construction validates every parameter (naming it in the [`ArmError`]) and
//! precomputes the collision data used by [`crate::geometry::distance`] (including the parry
//! shape), so per-tick queries neither allocate nor rebuild anything. Construction may
//! allocate (the polygon's vertex list).

use crate::elementary::atan2;
use crate::error::{finite, positive, ArmError};
use crate::geometry::collider::Collider;
use crate::geometry::lists::PointList;
use crate::geometry::motion::Motion;
use crate::model::state::{Point, Vec2};

/// The geometry of an obstacle, in its local frame (see the module docs). In a file:
/// `shape = "disk"` with `radius`, `shape = "box"` with `half_extents` and `angle` (0), or
/// `shape = "polygon"` with `vertices`, beside the obstacle's `center`.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "std", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "std", serde(rename_all = "snake_case", deny_unknown_fields))]
pub enum Shape {
    /// A disk centred on the reference point.
    Disk {
        /// Radius (m), > 0.
        radius: f64,
    },
    /// A rectangle centred on the reference point, with half side lengths
    /// `half_extents` along its own axes, rotated by `angle` (rad, CCW) from the base
    /// axes (axis aligned when `angle == 0`).
    Box {
        /// Half side lengths (m) along the box's local x and y axes, both > 0.
        half_extents: Vec2,
        /// Orientation (rad, CCW from +x), finite.
        #[cfg_attr(feature = "std", serde(default, skip_serializing_if = "is_zero"))]
        angle: f64,
    },
    /// A convex polygon: vertices (m) relative to the reference point, counter-clockwise,
    /// strictly convex (no three consecutive collinear vertices), at least 3. The
    /// reference point need not be inside.
    Polygon {
        /// The vertices, counter-clockwise.
        vertices: PointList,
    },
}

impl Shape {
    /// Checks the invariants documented on each variant. Errors name the parameter:
    /// `"radius"` (`NotPositive`/`NonFinite`), `"half_extents"` (`NotPositive`/
    /// `NonFinite`), `"angle"` (`NonFinite`), `"vertices"` (`TooFew` below 3,
    /// `NonFinite`, `NotConvex` with the index of the first vertex where the boundary
    /// fails to turn strictly left, or where the total turning exceeds one full turn).
    pub fn validate(&self) -> Result<(), ArmError> {
        match self {
            Shape::Disk { radius } => positive("radius", *radius).map(|_| ()),
            Shape::Box {
                half_extents,
                angle,
            } => {
                for &h in half_extents.iter() {
                    positive("half_extents", h)?;
                }
                finite("angle", *angle).map(|_| ())
            }
            Shape::Polygon { vertices } => validate_convex_ccw(vertices),
        }
    }

    /// Orientation of the local frame (rad): the box's angle, 0 for disks and polygons.
    pub fn angle(&self) -> f64 {
        match self {
            Shape::Box { angle, .. } => *angle,
            Shape::Disk { .. } | Shape::Polygon { .. } => 0.0,
        }
    }

    /// Radius (m) of the smallest disk about the reference point containing the shape:
    /// `radius`, `|half_extents|`, or the largest vertex norm.
    pub fn bounding_radius(&self) -> f64 {
        match self {
            Shape::Disk { radius } => *radius,
            Shape::Box { half_extents, .. } => half_extents.norm(),
            Shape::Polygon { vertices } => {
                vertices.iter().map(|v| v.coords.norm()).fold(0.0, f64::max)
            }
        }
    }
}

/// `vertices` is a strictly convex, counter-clockwise, simple polygon with >= 3
/// finite vertices.
///
/// Every turn `cross(v[i] - v[i-1], v[i+1] - v[i])` must be > 0 (so no repeated or
/// collinear vertices and no clockwise turn), and the exterior angles must add up to
/// exactly one turn (2 pi; a pentagram turns left everywhere but twice around).
fn validate_convex_ccw(vertices: &[Point]) -> Result<(), ArmError> {
    let n = vertices.len();
    if n < 3 {
        return Err(ArmError::TooFew {
            name: "vertices",
            got: n,
            min: 3,
        });
    }
    for v in vertices {
        for &c in v.coords.iter() {
            finite("vertices", c)?;
        }
    }
    let edge = |i: usize| vertices[(i + 1) % n] - vertices[i % n];
    let mut turning = 0.0;
    for i in 0..n {
        let (e0, e1) = (edge(i), edge(i + 1));
        let cross = e0.perp(&e1);
        let index = (i + 1) % n;
        if cross <= 0.0 {
            return Err(ArmError::NotConvex {
                name: "vertices",
                index,
            });
        }
        turning += atan2(cross, e0.dot(&e1));
        // One full turn is 2 pi; allow rounding, reject a second turn (>= 4 pi in exact
        // arithmetic for a star, since each turn is in (0, pi)).
        if turning > 3.0 * core::f64::consts::PI {
            return Err(ArmError::NotConvex {
                name: "vertices",
                index,
            });
        }
    }
    Ok(())
}

#[cfg(feature = "std")]
fn is_zero(x: &f64) -> bool {
    *x == 0.0 && x.is_sign_positive()
}

#[cfg(feature = "std")]
fn is_static(m: &Motion) -> bool {
    *m == Motion::Static
}

/// An obstacle as plain data: one `[[obstacles]]` entry of a scenario file, from which
/// [`ObstacleConfig::build`] makes the validated [`Obstacle`] with its collision data.
///
/// `center` is the reference point at `t = 0` (m): required for a disk and a box (checked
/// by the scenario, which names the key), `[0, 0]` for a polygon when absent. `name` is a
/// label for plots and tables.
///
/// Two configs are equal when they describe the same obstacle: the same reference point
/// ([`ObstacleConfig::reference_point`]: a polygon without `center` equals one at the
/// origin), shape, motion and name.
#[cfg(feature = "std")]
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObstacleConfig {
    /// Reference point at `t = 0` (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub center: Option<Point>,
    /// The shape (its keys sit beside `center` in a file).
    pub shape: Shape,
    /// How it moves (static).
    #[serde(default, skip_serializing_if = "is_static")]
    pub motion: Motion,
    /// A label.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
}

/// Why an [`ObstacleConfig`] could not be built, by the part it is about (so a scenario
/// can name the key).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ObstacleConfigError {
    /// A disk or a box without a `center`.
    MissingCenter,
    /// The center or the shape ([`Obstacle::new`]).
    Shape(ArmError),
    /// The motion ([`Obstacle::with_motion`]).
    Motion(ArmError),
}

#[cfg(feature = "std")]
impl PartialEq for ObstacleConfig {
    fn eq(&self, other: &Self) -> bool {
        self.reference_point() == other.reference_point()
            && self.shape == other.shape
            && self.motion == other.motion
            && self.name == other.name
    }
}

#[cfg(feature = "std")]
impl ObstacleConfig {
    /// The description of a built obstacle (with an optional label) that builds it back
    /// exactly: `ObstacleConfig::of(&o, None).build() == Ok(o)`.
    pub fn of(obstacle: &Obstacle, name: Option<String>) -> Self {
        Self {
            center: Some(obstacle.center()),
            shape: obstacle.shape().clone(),
            motion: obstacle.motion().clone(),
            name,
        }
    }

    /// The reference point at `t = 0`: `center`, or the origin for a polygon without one;
    /// `None` for a disk or a box without a center.
    pub fn reference_point(&self) -> Option<Point> {
        match (self.center, &self.shape) {
            (Some(c), _) => Some(c),
            (None, Shape::Polygon { .. }) => Some(Point::origin()),
            (None, Shape::Disk { .. } | Shape::Box { .. }) => None,
        }
    }

    /// The validated obstacle (errors as [`Obstacle::new`] and [`Obstacle::with_motion`],
    /// by part).
    pub fn build(&self) -> Result<Obstacle, ObstacleConfigError> {
        let center = self
            .reference_point()
            .ok_or(ObstacleConfigError::MissingCenter)?;
        Obstacle::new(center, self.shape.clone())
            .map_err(ObstacleConfigError::Shape)?
            .with_motion(self.motion.clone())
            .map_err(ObstacleConfigError::Motion)
    }
}

/// An obstacle: a validated [`Shape`] whose reference point starts at `center` and
/// moves by a [`Motion`], with its collision data precomputed.
///
/// Fields are private so that the precomputed data can never disagree with the shape;
/// read them with [`Obstacle::shape`], [`Obstacle::center`], [`Obstacle::motion`].
#[derive(Clone, Debug)]
pub struct Obstacle {
    shape: Shape,
    center: Point,
    motion: Motion,
    collider: Collider,
}

impl PartialEq for Obstacle {
    /// Equal shape, initial center and motion (the collision data follows from them).
    fn eq(&self, other: &Self) -> bool {
        self.shape == other.shape && self.center == other.center && self.motion == other.motion
    }
}

impl Obstacle {
    /// A static obstacle of any shape with its reference point at `center` (m).
    /// Errors: `NonFinite` naming `"center"`, or the shape's error
    /// (see [`Shape::validate`]).
    pub fn new(center: Point, shape: Shape) -> Result<Self, ArmError> {
        for &c in center.coords.iter() {
            finite("center", c)?;
        }
        shape.validate()?;
        let collider = match &shape {
            Shape::Disk { radius } => Collider::disk(*radius),
            Shape::Box {
                half_extents,
                angle,
            } => Collider::boxed(*half_extents, *angle),
            Shape::Polygon { vertices } => Collider::polygon(vertices)?,
        };
        Ok(Self {
            shape,
            center,
            motion: Motion::Static,
            collider,
        })
    }

    /// A static disk of `radius` (m, > 0) centred at `center` (m).
    pub fn disk(center: Point, radius: f64) -> Result<Self, ArmError> {
        Self::new(center, Shape::Disk { radius })
    }

    /// A static box centred at `center` (m) with half side lengths `half_extents`
    /// (m, > 0) along its own axes, rotated by `angle` (rad, CCW; 0 = axis aligned).
    pub fn boxed(center: Point, half_extents: Vec2, angle: f64) -> Result<Self, ArmError> {
        Self::new(
            center,
            Shape::Box {
                half_extents,
                angle,
            },
        )
    }

    /// A static convex polygon: `vertices` (m, counter-clockwise, strictly convex, >= 3)
    /// relative to the reference point `center` (m).
    pub fn polygon(center: Point, vertices: impl Into<PointList>) -> Result<Self, ArmError> {
        Self::new(
            center,
            Shape::Polygon {
                vertices: vertices.into(),
            },
        )
    }

    /// The same obstacle moving by `motion` (validated, see [`Motion::validate`]).
    pub fn with_motion(mut self, motion: Motion) -> Result<Self, ArmError> {
        motion.validate()?;
        self.motion = motion;
        Ok(self)
    }

    /// The shape, in the local frame.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }

    /// The reference point's initial position (m): where a `Static` or
    /// `ConstantVelocity` obstacle is at t = 0.
    pub fn center(&self) -> Point {
        self.center
    }

    /// The motion of the reference point.
    pub fn motion(&self) -> &Motion {
        &self.motion
    }

    /// Radius (m) of the smallest disk about the reference point containing the shape
    /// (precomputed, see [`Shape::bounding_radius`]).
    #[inline]
    pub fn bounding_radius(&self) -> f64 {
        self.collider.bounding_radius()
    }

    /// Position (m, base frame) of the reference point at time `t` (s).
    #[inline]
    pub fn position_at(&self, t: f64) -> Point {
        self.motion.position_at(self.center, t)
    }

    /// Pose at time `t` (s): the reference point's position (m, base frame) and the
    /// orientation of the local frame (rad, CCW; constant, see [`Shape::angle`]).
    #[inline]
    pub fn pose_at(&self, t: f64) -> (Point, f64) {
        (self.position_at(t), self.shape.angle())
    }

    /// Velocity (m/s, base frame) of the reference point, hence of every point of the
    /// obstacle (it does not rotate), at time `t` (s).
    #[inline]
    pub fn velocity_at(&self, t: f64) -> Vec2 {
        self.motion.velocity_at(t)
    }

    /// The precomputed collision data.
    #[inline]
    pub(crate) fn collider(&self) -> &Collider {
        &self.collider
    }
}
