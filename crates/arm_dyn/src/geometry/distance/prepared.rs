//! [`Prepared`]: the per-capsule quantities shared by every obstacle of one query,
//! computed once per link and tick.

use crate::geometry::capsule::LinkCapsule;
use crate::geometry::math::fclamp;
use crate::model::state::{Point, Vec2};

/// Per-capsule quantities shared by every obstacle of one query (computed once per link
/// and tick by [`crate::geometry::proximity::sense`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Prepared {
    pub(crate) cap: LinkCapsule,
    /// `b - a`.
    pub(crate) d: Vec2,
    /// `1 / |b - a|^2`, 0 for a point.
    pub(crate) inv_dd: f64,
}

impl Prepared {
    #[inline(always)]
    pub(crate) fn new(cap: &LinkCapsule) -> Self {
        let d = cap.b - cap.a;
        let dd = d.norm_squared();
        let inv_dd = if dd > 0.0 { 1.0 / dd } else { 0.0 };
        Self {
            cap: *cap,
            d,
            inv_dd,
        }
    }

    /// Both links' capsules (`segments` = `[(base, elbow), (elbow, tip)]`, m) of `radius`
    /// (m), prepared.
    #[inline(always)]
    pub(crate) fn links(segments: &[(Point, Point); 2], radius: f64) -> [Self; 2] {
        segments.map(|s| Self::new(&LinkCapsule::from_segment(&s, radius)))
    }

    /// The point of the axis closest to `q`: `a + lambda d`,
    /// `lambda = clamp((q - a).d / |d|^2, 0, 1)`; `lambda == 0` gives exactly `a`.
    #[inline(always)]
    pub(crate) fn closest(&self, q: Point) -> Point {
        let lambda = fclamp((q - self.cap.a).dot(&self.d) * self.inv_dd, 0.0, 1.0);
        self.cap.a + self.d * lambda
    }
}
