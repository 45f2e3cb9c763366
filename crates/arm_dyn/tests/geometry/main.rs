//! Integration tests of `arm_dyn::geometry`: obstacles and their motions, capsule-obstacle
//! separations, sensing.

mod capsules;
mod obstacles;
mod proximity;
