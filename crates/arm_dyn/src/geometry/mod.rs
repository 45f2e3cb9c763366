//! The workspace: obstacle shapes and their motions, the arm's links as capsules, the
//! closed-form capsule-obstacle separations, what each link senses (the side rule and the
//! signed clipped distance of eq. 11), and the self-collision of link 2 with link 1.
//!
//! Bottom-up: [`obstacle`] and [`motion`] (the obstacles), [`link_capsules`] (separation
//! queries; the only module that calls parry), [`proximity`] (nearest obstacle per link
//! and joint), [`self_collision`].

pub mod link_capsules;
pub mod motion;
pub mod obstacle;
pub mod proximity;
pub mod self_collision;
