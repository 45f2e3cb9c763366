//! The arm's clearance to a scene sampled on the harmonic field's grid, with the static
//! obstacles' part computed once and kept for the field's rebuilds among moving obstacles.
//!
//! A rebuild at time `t` needs the grid of `c(q) = min_o min_link d(link(q), o(t))`
//! ([`crate::control::harmonic::cspace::arm_clearance`]). The static obstacles' part
//! `S(q) = min_{o static} ...` does not change with `t`, so [`SceneClearance`] samples it
//! once; a rebuild evaluates only the moving obstacles, node by node:
//!
//! ```text
//! c(q) = min(S(q), min_{o moving} min_link d(link(q), o(t)))
//! ```
//!
//! and skips a link-obstacle distance when its lower bound
//! `|axis(link), p_o(t)| - R_o - r - 1e-6 m` (`p_o` the obstacle's reference point, `R_o`
//! its bounding radius, `r` the link radius; the shape lies inside the disk `R_o` about
//! `p_o`, and the margin covers rounding) is already at least the running minimum: that
//! distance cannot lower it. `min` is exact and does not depend on the order of its
//! operands (the only difference, the sign of a zero, changes neither the level test nor
//! the interpolation of the contours), and the clamp of [`ClearanceGrid`] commutes with
//! `min`, so the grid is bit-identical to sampling `arm_clearance` from scratch.

use crate::control::harmonic::cspace::{point_segment_distance, ClearanceGrid, Domain};
use crate::error::ArmError;
use crate::geometry::capsule::LinkCapsule;
use crate::geometry::distance::capsule_obstacle_at;
use crate::geometry::motion::Motion;
use crate::geometry::obstacle::Obstacle;
use crate::model::arm::TwoLinkArm;
use crate::model::state::Vec2;

/// Slack (m) of the lower bound that lets a rebuild skip a link-obstacle distance.
const BOUND_SLACK: f64 = 1e-6;

/// The static obstacles' clearance `S(q)` on a grid, for one arm and one list of obstacles
/// (module docs).
#[derive(Clone, Debug)]
pub struct SceneClearance {
    obstacles: Vec<Obstacle>,
    domain: Domain,
    n: [usize; 2],
    statics: ClearanceGrid,
}

impl SceneClearance {
    /// Samples the static obstacles of `obstacles` (those with [`Motion::Static`]) on
    /// `n[0] x n[1]` nodes over `domain` (see [`ClearanceGrid::sample`]).
    pub fn new(
        arm: &TwoLinkArm,
        obstacles: &[Obstacle],
        domain: Domain,
        n: [usize; 2],
    ) -> Result<Self, ArmError> {
        let statics = ClearanceGrid::sample(domain, n, |q| {
            let caps = capsules(arm, q);
            let mut c = f64::INFINITY;
            for o in obstacles.iter().filter(|o| is_static(o)) {
                let p = o.position_at(0.0);
                for cap in &caps {
                    c = c.min(capsule_obstacle_at(cap, o, p).signed_distance());
                }
            }
            c
        })?;
        Ok(Self {
            obstacles: obstacles.to_vec(),
            domain,
            n,
            statics,
        })
    }

    /// True when `obstacles`, `domain` and `n` are the ones this was sampled for.
    pub fn matches(&self, obstacles: &[Obstacle], domain: Domain, n: [usize; 2]) -> bool {
        self.domain == domain && self.n == n && self.obstacles == obstacles
    }

    /// The grid of the whole scene's clearance with the obstacles posed at `t` (s):
    /// bit-identical to `ClearanceGrid::sample(domain, n, |q| arm_clearance(arm,
    /// obstacles, t, q))` for the obstacles this was built for (module docs).
    pub fn grid_at(&self, arm: &TwoLinkArm, t: f64) -> Result<ClearanceGrid, ArmError> {
        let moving: Vec<(&Obstacle, Vec2, f64)> = self
            .obstacles
            .iter()
            .filter(|o| !is_static(o))
            .map(|o| {
                (
                    o,
                    o.position_at(t).coords,
                    o.bounding_radius() + arm.radius(),
                )
            })
            .collect();
        let statics = self.statics.values();
        ClearanceGrid::sample_indexed(self.domain, self.n, |idx, q| {
            let mut c = statics[idx];
            if moving.is_empty() {
                return c;
            }
            let segments = arm.link_segments(q);
            let caps = segments.map(|s| LinkCapsule::from_segment(&s, arm.radius()));
            for &(o, p, reach) in &moving {
                for (cap, (a, b)) in caps.iter().zip(&segments) {
                    let bound = point_segment_distance(p, a.coords, b.coords) - reach - BOUND_SLACK;
                    if bound >= c {
                        continue;
                    }
                    c = c.min(capsule_obstacle_at(cap, o, p.into()).signed_distance());
                }
            }
            c
        })
    }
}

fn is_static(o: &Obstacle) -> bool {
    *o.motion() == Motion::Static
}

fn capsules(arm: &TwoLinkArm, q: Vec2) -> [LinkCapsule; 2] {
    arm.link_segments(q)
        .map(|s| LinkCapsule::from_segment(&s, arm.radius()))
}
