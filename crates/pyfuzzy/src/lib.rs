//! PyO3 bindings of fuzzy_core and arm_dyn: conversion and error mapping only.
//!
//! The Python package `pyfuzzy` (python/pyfuzzy) re-exports everything defined here from
//! its `_native` extension module and adds the CLI, the plots and the sweeps.

use pyo3::prelude::*;

mod arm;
mod control_output;
mod controller_state;
mod controllers;
mod convert;
mod engine;
mod errors;
mod fis;
mod geometry;
mod safety_filter;
mod scenario;
mod scene_objects;
mod scenes;
mod sim;
mod travel;
mod value;

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    fis::register(m)?;
    arm::register(m)?;
    geometry::register(m)?;
    controllers::register(m)?;
    safety_filter::register(m)?;
    scenario::register(m)?;
    sim::register(m)?;
    scenes::register(m)?;
    engine::register(m)?;
    Ok(())
}
