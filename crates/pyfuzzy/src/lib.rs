//! PyO3 bindings of fuzzy_core and arm_dyn: conversion and error mapping only.
//!
//! The Python package `pyfuzzy` (python/pyfuzzy) re-exports everything defined here from
//! its `_native` extension module and adds the CLI, the plots and the sweeps.

use pyo3::prelude::*;

mod convert;
mod errors;
mod fis;

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    fis::register(m)?;
    Ok(())
}
