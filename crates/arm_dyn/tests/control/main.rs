//! Integration tests of `arm_dyn::control`: the fuzzy reactive controller, the baselines
//! (PD plus gravity, Khatib, harmonic potential) and `control_tick`.

#[path = "../common/mod.rs"]
mod common;

// The harmonic tick's allocation check (`harmonic::alloc`) counts with it.
#[global_allocator]
static GLOBAL: common::counting_alloc::Counting = common::counting_alloc::Counting;

mod control_tick;
mod fuzzy_reactive;
mod harmonic;
mod khatib;
mod pd_gravity;
