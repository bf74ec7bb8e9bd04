//! The coupled loop against the independent-joint design: ``linearize`` (``servolab
//! linearize --json``) and ``couple`` (``servolab couple --json``).

use crate::convert::to_py;
use crate::errors::input;
use crate::models::Model;
use crate::sim::resolve;
use pyo3::prelude::*;
use servolab::control::ControllerKind;
use servolab::report::couple as report;
use servolab::study::couple::{couple as study, linearize_scenario, CoupleOptions};

/// A scenario's closed loop linearized at rest at ``at`` (default: its initial pose), as
/// ``servolab linearize --json`` prints it: ``states``, ``A``, ``B`` (nested lists,
/// row-major), ``eigenvalues`` and ``independent_poles`` (``[re, im]``),
/// ``min_damping_ratio``, …
#[pyfunction]
#[pyo3(signature = (scenario, at=None))]
fn linearize<'py>(py: Python<'py>, scenario: &Bound<'py, PyAny>, at: Option<Vec<f64>>) -> PyResult<Bound<'py, PyAny>> {
    let setup = resolve(scenario)?;
    let s = &setup.inner;
    let cl = linearize_scenario(s, at.as_deref()).map_err(input)?;
    let at = at.unwrap_or_else(|| s.initial_q.clone());
    to_py(py, &report::linearize_json(&cl, s.controller.kind.name(), &at))
}

/// The workspace study and the gear-ratio sweep of ``servolab couple``, as its ``--json``
/// prints it (no files written).
#[pyfunction]
#[pyo3(signature = (model, omega, zeta=1.0, controller="pd", samples=200, seed=1, gear_ratios=None, at=None))]
fn couple<'py>(
    py: Python<'py>,
    model: &Model,
    omega: f64,
    zeta: f64,
    controller: &str,
    samples: usize,
    seed: u64,
    gear_ratios: Option<Vec<f64>>,
    at: Option<Vec<f64>>,
) -> PyResult<Bound<'py, PyAny>> {
    let kind = ControllerKind::parse(controller)
        .filter(|k| k.is_independent())
        .ok_or_else(|| input(format!("controller: expected p, pd or pid, found '{controller}'")))?;
    let mut opts = CoupleOptions::new(omega);
    opts.kind = kind;
    opts.zeta = zeta;
    opts.samples = samples;
    opts.seed = seed;
    opts.at = at;
    if let Some(g) = gear_ratios {
        opts.gear_ratios = g;
    }
    let m = model.inner.clone();
    let s = py.detach(|| study(&m, &opts)).map_err(input)?;
    to_py(py, &report::json(&s))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(linearize, m)?)?;
    m.add_function(wrap_pyfunction!(couple, m)?)?;
    Ok(())
}
