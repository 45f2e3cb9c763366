//! [`Collider`]: the collision data precomputed once per obstacle: the parameters of the
//! closed forms (a box's `cos`, `sin`), a polygon's parry shape (with `std`; its vertices
//! for the closed form without), and the bounding radius.
//!
//! Built from the shape's parameters alone (the obstacle maps its `Shape` onto
//! [`Collider::disk`], [`Collider::boxed`], [`Collider::polygon`]), so this file knows
//! nothing of obstacles; [`crate::geometry::obstacle`] stores one and
//! [`crate::geometry::distance`] reads it. The parry shapes are built here; parry's
//! queries run in `distance/capsule_polygon.rs` and `distance/parry_reference.rs`.

#[cfg(feature = "std")]
use parry2d_f64::math::Isometry;
#[cfg(feature = "std")]
use parry2d_f64::shape::{Ball, ConvexPolygon, Cuboid, Shape as ParryShape};

use crate::elementary::sin_cos;
use crate::error::ArmError;
use crate::geometry::lists::PointList;
#[cfg(feature = "std")]
use crate::model::state::Point;
use crate::model::state::Vec2;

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
        radius: f64,
    },
    /// `cos`, `sin` of the box angle (the rotation from the box frame to the base frame).
    Box {
        half_extents: Vec2,
        #[cfg_attr(not(feature = "std"), allow(dead_code))]
        angle: f64,
        cos: f64,
        sin: f64,
    },
    /// With `std` parry's polygon (GJK/EPA, as the crate always did); without, the
    /// vertices for the closed form (`distance/capsule_polygon_closed.rs`).
    Polygon {
        #[cfg(feature = "std")]
        polygon: ConvexPolygon,
        #[cfg(not(feature = "std"))]
        vertices: PointList,
    },
}

impl Collider {
    /// A disk of `radius` (m) about the reference point. Bounding radius: `radius`.
    pub(crate) fn disk(radius: f64) -> Self {
        Self {
            kind: Kind::Disk { radius },
            bounding_radius: radius,
        }
    }

    /// A box with half side lengths `half_extents` (m) rotated by `angle` (rad, CCW).
    /// Bounding radius: `|half_extents|`.
    pub(crate) fn boxed(half_extents: Vec2, angle: f64) -> Self {
        let (sin, cos) = sin_cos(angle);
        Self {
            kind: Kind::Box {
                half_extents,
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
    /// edge), reported as `NotConvex`; without `std` it cannot fail.
    pub(crate) fn polygon(vertices: &PointList) -> Result<Self, ArmError> {
        let bounding_radius = vertices.iter().map(|v| v.coords.norm()).fold(0.0, f64::max);
        #[cfg(feature = "std")]
        let kind = Kind::Polygon {
            polygon: ConvexPolygon::from_convex_polyline_unmodified(vertices.to_vec()).ok_or(
                ArmError::NotConvex {
                    name: "vertices",
                    index: 0,
                },
            )?,
        };
        #[cfg(not(feature = "std"))]
        let kind = Kind::Polygon { vertices };
        Ok(Self {
            kind,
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

    /// `f` of the parry shape and its placement with the reference point at `position`
    /// (a disk's `Ball` and a box's `Cuboid` are built on the stack for the call).
    #[cfg(feature = "std")]
    pub(crate) fn with_parry<R>(
        &self,
        position: Point,
        f: impl FnOnce(&dyn ParryShape, &Isometry<f64>) -> R,
    ) -> R {
        let at = Isometry::translation(position.x, position.y);
        match &self.kind {
            Kind::Disk { radius } => f(&Ball::new(*radius), &at),
            Kind::Box {
                half_extents,
                angle,
                ..
            } => f(
                &Cuboid::new(*half_extents),
                &Isometry::new(position.coords, *angle),
            ),
            Kind::Polygon { polygon } => f(polygon, &at),
        }
    }
}
