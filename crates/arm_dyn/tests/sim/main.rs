//! Integration tests of `arm_dyn::sim`: the simulation loop's contract, contact detection,
//! the known limits of the method, allocation-free ticks and random simulations.

#[path = "../common/mod.rs"]
mod common;

// The allocation checks (`firmware_loop`, `fuzz_simulator`) count with it.
#[global_allocator]
static GLOBAL: common::counting_alloc::Counting = common::counting_alloc::Counting;

mod collision_thrown_obstacles;
mod firmware_loop;
mod fuzz_simulator;
mod limits;
mod reach;
mod safety_limits;
mod simulator_behaviour;
mod squeeze;
