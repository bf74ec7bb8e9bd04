//! The study layer's pieces the Python engines assemble: the variants of a grid (and of a
//! Monte-Carlo draw), and the running of variants — on every core here, or one per task of
//! a distributed engine — each giving the same per-variant summary (`summary.json`'s entry).

use crate::convert::to_py;
use crate::errors::input;
use crate::sim::{resolve, Setup};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};
use servolab::report;
use servolab::study::sweep::{self, Variant};

/// A variant as Python sees it: ``(params, label)``, params a list of ``(key, value)``.
fn variant_py<'py>(py: Python<'py>, v: &Variant) -> PyResult<Bound<'py, PyTuple>> {
    let params = PyList::new(py, v.params.iter().map(|(k, x)| (k.clone(), *x)))?;
    PyTuple::new(py, [params.into_any(), v.label.clone().into_pyobject(py)?.into_any()])
}

/// ``(params, label)`` back into a [`Variant`].
fn variant_of(x: &Bound<'_, PyAny>) -> PyResult<Variant> {
    let (params, label): (Vec<(String, f64)>, String) = x.extract()?;
    Ok(Variant { params, label })
}

/// The variants of ``grid`` (``{key: values}``, the first key varying slowest, as ``servolab
/// sweep``) on ``scenario``, each ``(params, label)``; the keys checked against the scenario.
#[pyfunction]
fn sweep_variants<'py>(
    py: Python<'py>,
    scenario: &Bound<'py, PyAny>,
    grid: &Bound<'py, PyDict>,
) -> PyResult<Bound<'py, PyList>> {
    let setup = resolve(scenario)?;
    let mut params: Vec<(String, Vec<f64>)> = Vec::new();
    for (k, v) in grid.iter() {
        let key: String = k.extract()?;
        let values: Vec<f64> = match v.extract::<String>() {
            Ok(spec) => sweep::parse_values(&spec).map_err(|e| input(format!("{key}: {}", e.message)))?,
            Err(_) => v.extract().map_err(|_| input(format!("{key}: expected a list of numbers or a LIST string")))?,
        };
        if values.is_empty() {
            return Err(input(format!("{key}: expected at least one value")));
        }
        if let Some(x) = values.iter().find(|x| !x.is_finite()) {
            return Err(input(format!("{key}: expected finite values, found {x}")));
        }
        params.push((key, values));
    }
    if params.is_empty() {
        return Err(input("grid: expected at least one key with its values"));
    }
    let n = match sweep::grid_size(&params) {
        Some(n) if n <= sweep::MAX_VARIANTS => n,
        _ => return Err(input(format!("grid: more than {} variants", sweep::MAX_VARIANTS))),
    };
    // the CLI's bound on the memory the variants' results take, before any runs
    sweep::check_sweep_bytes(&setup.inner, n, 0).map_err(|e| input(format!("grid: {}", e.message)))?;
    sweep::check_params_in(&setup.text, &setup.base_dir, &params).map_err(input)?;
    let variants: Vec<Bound<'py, PyTuple>> =
        sweep::grid(&params).iter().map(|v| variant_py(py, v)).collect::<PyResult<_>>()?;
    PyList::new(py, variants)
}

/// Runs ``variants`` of ``setup`` on every core (the GIL released) and returns each one's
/// summary — ``summary.json``'s entry of a sweep, numbered from ``first`` + 1 — in order. A
/// variant that diverges or cannot run is a summary too (``completed`` False, ``failure`` or
/// ``error`` set).
#[pyfunction]
#[pyo3(signature = (setup, variants, first=0))]
fn run_variants<'py>(
    py: Python<'py>,
    setup: &Setup,
    variants: &Bound<'py, PyList>,
    first: usize,
) -> PyResult<Bound<'py, PyList>> {
    let variants: Vec<Variant> = variants.iter().map(|v| variant_of(&v)).collect::<PyResult<_>>()?;
    let (text, dir) = (&setup.text, &setup.base_dir);
    let summaries: Vec<serde_json::Value> = py.detach(|| {
        let results = sweep::run_sweep_keeping(text, dir, &variants, &|_| false, &|| {});
        results.iter().enumerate().map(|(i, r)| report::sweep::variant_json(first + i, r, false)).collect()
    });
    let items: Vec<Bound<'py, PyAny>> = summaries.iter().map(|s| to_py(py, s)).collect::<PyResult<_>>()?;
    PyList::new(py, items)
}

/// ``n`` variants of ``scenario`` with each key of ``distributions`` (``{key: ("normal",
/// mean, sd) | ("uniform", lo, hi)}``) drawn from ``seed``: variant i's values depend only on
/// (seed, i, the key's position), on every platform. The keys are checked against the
/// scenario as a sweep's are.
#[pyfunction]
fn monte_carlo_variants<'py>(
    py: Python<'py>,
    scenario: &Bound<'py, PyAny>,
    distributions: &Bound<'py, PyDict>,
    n: usize,
    seed: u64,
) -> PyResult<Bound<'py, PyList>> {
    use servolab::study::monte_carlo::{check_samples, draw, drawn_values, Distribution};
    let setup = resolve(scenario)?;
    let mut params: Vec<(String, Distribution)> = Vec::new();
    for (k, v) in distributions.iter() {
        let key: String = k.extract()?;
        let expected = || input(format!("{key}: expected (\"normal\", MEAN, SD) or (\"uniform\", LO, HI)"));
        let (kind, a, b): (String, f64, f64) = v.extract().map_err(|_| expected())?;
        let d = match kind.as_str() {
            "normal" => Distribution::normal(a, b),
            "uniform" => Distribution::uniform(a, b),
            _ => return Err(expected()),
        }
        .map_err(|e| input(format!("{key}: {}", e.message)))?;
        params.push((key, d));
    }
    let named = |e: servolab::InputError| match e.item.as_str() {
        "--samples" => input(format!("n: {}", e.message)),
        "--param" => input(format!("distributions: {}", e.message)),
        _ => input(e),
    };
    // the CLI's guard (the sample count, the 2 GiB bound on the results), before any drawing
    check_samples(&setup.inner, n, 0).map_err(named)?;
    let variants = draw(&params, n, seed).map_err(named)?;
    sweep::check_params_in(&setup.text, &setup.base_dir, &drawn_values(&params, &variants)).map_err(input)?;
    let items: Vec<Bound<'py, PyTuple>> = variants.iter().map(|v| variant_py(py, v)).collect::<PyResult<_>>()?;
    PyList::new(py, items)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(monte_carlo_variants, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_variants, m)?)?;
    m.add_function(wrap_pyfunction!(run_variants, m)?)?;
    Ok(())
}
