//! Helpers shared by arm_dyn's integration test targets (`model`, `geometry`, `control`,
//! `sim`, `scenario`). Each target compiles its own copy of this module
//! (`#[path = "../common/mod.rs"] mod common;`) and uses only part of it.
#![allow(dead_code)]

pub mod counting_alloc;
