//! The workspace: obstacle shapes and their motions, the arm's links as capsules, the
//! closed-form capsule-obstacle separations, what each link senses (the side rule and the
//! signed clipped distance of eq. 11), and the self-collision of link 2 with link 1.
//!
//! Bottom-up, each file depending only on those above it (checked by
//! `tools/check_layout.py`):
//!
//! * `math`: the 2-D cross product, NaN-unaware `min`/`max`/`clamp`.
//! * [`capsule`]: [`capsule::LinkCapsule`], a link as a capsule.
//! * [`separation`]: [`separation::Separation`], the result of every query.
//! * [`lists`]: `Vec`s with `std`, `'static` slices without (polygon vertices, waypoints).
//! * `collider`: the collision data precomputed per obstacle (parry shapes, a box's
//!   `cos`/`sin`, the bounding radius), built from a shape's parameters.
//! * [`motion`], [`obstacle`]: how an obstacle moves; [`obstacle::Obstacle`], a validated
//!   shape with its motion and its collider.
//! * [`distance`]: capsule-obstacle separations, one pair query per file (disk, box,
//!   polygon; the parry calls live in its polygon and reference files), and their
//!   dispatch.
//! * [`proximity`]: the nearest obstacle per link and joint.
//! * [`self_collision`]: link 2 against link 1 (needs only the segments).

pub mod capsule;
pub(crate) mod collider;
pub mod distance;
pub mod lists;
pub(crate) mod math;
pub mod motion;
pub mod obstacle;
pub mod proximity;
pub mod self_collision;
pub mod separation;
