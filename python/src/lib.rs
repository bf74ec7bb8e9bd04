//! `servolab._servolab`: the Python bindings of the servolab library (PyO3 + numpy).
//!
//! A thin layer: every number comes from the library, every JSON-shaped result is the
//! library's own `serde_json` object converted to Python, every error the library's
//! message. The Python package `servolab` re-exports these names and adds the study
//! engines (local, Ray) in Python.

// PyO3's argument extraction returns PyResult everywhere; the lints below flag its idioms.
#![allow(clippy::too_many_arguments, clippy::useless_conversion)]

use pyo3::prelude::*;

mod convert;
mod couple;
mod design;
mod dynamics;
mod errors;
mod models;
mod sim;
mod study;

#[pymodule]
fn _servolab(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("InputError", py.get_type::<errors::InputError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    models::register(m)?;
    dynamics::register(m)?;
    design::register(m)?;
    sim::register(m)?;
    study::register(m)?;
    couple::register(m)?;
    Ok(())
}
