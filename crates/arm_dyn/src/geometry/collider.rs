//! [`Collider`]: the collision data precomputed once per obstacle: the parameters of the
//! closed forms (a box's `cos`, `sin`), the parry shape, and the bounding radius.
//!
//! Built from the shape's parameters alone (the obstacle maps its `Shape` onto
//! [`Collider::disk`], [`Collider::boxed`], [`Collider::polygon`]), so this file knows
//! nothing of obstacles; [`crate::geometry::obstacle`] stores one and
//! [`crate::geometry::distance`] reads it. The parry shapes are built here; parry's
//! queries run in `distance/capsule_polygon.rs` and `distance/parry_reference.rs`.

use parry2d_f64::math::Isometry;
use parry2d_f64::shape::{Ball, ConvexPolygon, Cuboid, Shape as ParryShape};

use crate::error::ArmError;
use crate::model::state::{Point, Vec2};

/// Precomputed collision data of an obstacle's shape: the fast-path parameters and the
/// parry shape. Built once by the obstacle's constructors.
#[derive(Clone, Debug)]
pub(crate) struct Collider {
    kind: Kind,
    bounding_radius: f64,
}

/// The shape-specific part of a [`Collider`], matched on by the distance dispatch.
#[derive(Clone, Debug)]
pub(crate) enum Kind {
    Disk {
        ball: Ball,
    },
    /// `cos`, `sin` of the box angle (the rotation from the box frame to the base frame).
    Box {
        cuboid: Cuboid,
        angle: f64,
        cos: f64,
        sin: f64,
    },
    Polygon {
        polygon: ConvexPolygon,
    },
}

impl Collider {
    /// A disk of `radius` (m) about the reference point. Bounding radius: `radius`.
    pub(crate) fn disk(radius: f64) -> Self {
        Self {
            kind: Kind::Disk {
                ball: Ball::new(radius),
            },
            bounding_radius: radius,
        }
    }

    /// A box with half side lengths `half_extents` (m) rotated by `angle` (rad, CCW).
    /// Bounding radius: `|half_extents|`.
    pub(crate) fn boxed(half_extents: Vec2, angle: f64) -> Self {
        let (sin, cos) = angle.sin_cos();
        Self {
            kind: Kind::Box {
                cuboid: Cuboid::new(half_extents),
                angle,
                cos,
                sin,
            },
            bounding_radius: half_extents.norm(),
        }
    }

    /// A convex polygon with `vertices` (m) relative to the reference point, already
    /// checked strictly convex and counter-clockwise (kept as given). Bounding radius:
    /// the largest vertex norm. Errors only if parry rejects the polygon (a zero-length
    /// edge), reported as `NotConvex`.
    pub(crate) fn polygon(vertices: &[Point]) -> Result<Self, ArmError> {
        let bounding_radius = vertices.iter().map(|v| v.coords.norm()).fold(0.0, f64::max);
        let polygon = ConvexPolygon::from_convex_polyline_unmodified(vertices.to_vec()).ok_or(
            ArmError::NotConvex {
                name: "vertices",
                index: 0,
            },
        )?;
        Ok(Self {
            kind: Kind::Polygon { polygon },
            bounding_radius,
        })
    }

    /// The shape-specific data.
    #[inline(always)]
    pub(crate) fn kind(&self) -> &Kind {
        &self.kind
    }

    /// True for a disk: the cheapest exact query, visited first by
    /// [`crate::geometry::proximity::sense`] so that its distance can cull boxes and
    /// polygons.
    #[inline(always)]
    pub(crate) fn is_disk(&self) -> bool {
        matches!(self.kind, Kind::Disk { .. })
    }

    /// Radius (m) of the smallest disk about the reference point containing the shape.
    #[inline]
    pub(crate) fn bounding_radius(&self) -> f64 {
        self.bounding_radius
    }

    /// The parry shape and its placement with the reference point at `position`.
    pub(crate) fn parry_posed(&self, position: Point) -> (&dyn ParryShape, Isometry<f64>) {
        match &self.kind {
            Kind::Disk { ball } => (ball, Isometry::translation(position.x, position.y)),
            Kind::Box { cuboid, angle, .. } => (cuboid, Isometry::new(position.coords, *angle)),
            Kind::Polygon { polygon } => (polygon, Isometry::translation(position.x, position.y)),
        }
    }
}
