//! `servolab.tune` and `servolab.joints`: the joint design of `servolab tune` and the
//! independent-joint survey of `servolab joints`.

use crate::convert::to_py;
use crate::errors::input;
use crate::models::Model;
use numpy::{AllowTypeChange, Complex64, PyArray1, PyArray2, PyArrayLike2};
use pyo3::prelude::*;
use servolab::control::lqr::care;
use servolab::nalgebra::DMatrix;
use servolab::study::tune::{design_joint, TuneQuery};
use servolab::{joint, report, DesignField, InputError};
use std::path::PathBuf;

/// The keyword argument that sets `field`.
fn keyword(field: DesignField) -> String {
    match field {
        DesignField::VoltageLimit => "vmax".into(),
        f => f.name().into(),
    }
}

/// A design error, said with the keyword that sets the quantity.
fn keyword_error(e: InputError) -> PyErr {
    match e.field {
        Some(DesignField::GearRatio) | None => input(e),
        Some(f) => input(format!("{}: {}", keyword(f), e.message)),
    }
}

/// The PD/PID design of one joint, as ``servolab tune`` makes it, returned as the dict of
/// ``tune --json`` (``kp``, ``kd``, ``ki``, ``ki_max``, ``poles``, ``stable``, ``pid``,
/// ``ess_per_unit_disturbance``, step metrics, ``warnings``, …).
///
/// The plant is a model's joint (``model`` a ``Model`` or a source string, ``joint`` its
/// number 1 … n or name) or a bare plant K / (J s² + B s) (``inertia``, ``damping``,
/// ``gain``). Design for ``omega`` [rad/s] and ``zeta`` (default 1), or analyse given gains
/// ``kp`` and ``kd``; ``ki`` the PID's integral gain (default: the Routh bound /
/// ``ki_margin``). ``rule="exact"`` (default) or ``"python-control"`` for the step metrics.
/// ``plot`` a directory to write the Bode, root-locus and step plots into. ``lqr=(q_pos,
/// q_vel, r)`` adds the per-joint LQR of the same plant (``servolab tune --lqr``): the dict's
/// ``lqr`` holds ``k`` = [k_θ, k_θ̇] and ``poles``; without ``omega`` or given gains the PD
/// analysis is of the LQR's gains.
#[pyfunction]
#[pyo3(signature = (
    model=None, *, joint=None, inertia=None, damping=None, gain=None, omega=None, zeta=None,
    kp=None, kd=None, ki=None, ki_margin=10.0, step=1.0, vmax=None, inertia_at="mean",
    samples=1000, seed=1, derivative="error", rule="exact", settling_threshold=0.02,
    rise_limits=(0.1, 0.9), move_to=None, move_from=None, move_time=1.0, drives=None,
    inertia_check="default", plot=None, lqr=None
))]
fn tune<'py>(
    py: Python<'py>,
    model: Option<&Bound<'py, PyAny>>,
    joint: Option<&Bound<'py, PyAny>>,
    inertia: Option<f64>,
    damping: Option<f64>,
    gain: Option<f64>,
    omega: Option<f64>,
    zeta: Option<f64>,
    kp: Option<f64>,
    kd: Option<f64>,
    ki: Option<f64>,
    ki_margin: f64,
    step: f64,
    vmax: Option<f64>,
    inertia_at: &str,
    samples: usize,
    seed: u64,
    derivative: &str,
    rule: &str,
    settling_threshold: f64,
    rise_limits: (f64, f64),
    move_to: Option<Vec<f64>>,
    move_from: Option<Vec<f64>>,
    move_time: f64,
    drives: Option<PathBuf>,
    inertia_check: &str,
    plot: Option<PathBuf>,
    lqr: Option<Vec<f64>>,
) -> PyResult<Bound<'py, PyAny>> {
    let joint = match joint {
        None => None,
        Some(j) => Some(match j.extract::<i64>() {
            Ok(k) => k.to_string(),
            Err(_) => j.extract::<String>()?,
        }),
    };
    let query = TuneQuery {
        joint,
        inertia,
        damping,
        gain,
        omega,
        zeta,
        kp,
        kd,
        ki,
        ki_margin,
        step,
        vmax,
        inertia_at: inertia_at.to_string(),
        samples,
        seed,
        derivative: derivative.to_string(),
        rule: rule.to_string(),
        settling_threshold,
        rise_limits: vec![rise_limits.0, rise_limits.1],
        move_to,
        move_from,
        move_time,
        lqr,
    };
    let owned;
    let model: Option<&servolab::Model> = match model {
        None => None,
        Some(m) => match m.cast::<Model>() {
            Ok(m) => {
                owned = m.get().inner.clone();
                Some(&*owned)
            }
            Err(_) => {
                let loaded = crate::models::load_py(py, m, drives, None, inertia_check)?;
                owned = loaded.inner;
                Some(&*owned)
            }
        },
    };
    let d = py.detach(|| query.request(model, &keyword).and_then(|r| design_joint(&r))).map_err(keyword_error)?;
    if let Some(dir) = plot {
        let files = report::chart_files(&report::tune::plots(&d.design)).map_err(input)?;
        servolab::output::write_files(&dir, &files).map_err(input)?;
    }
    to_py(py, &report::tune::json(&d))
}

/// The independent-joint model of every joint over the workspace, as ``servolab joints
/// --json`` gives it: one dict per joint (``number``, ``gear_ratio``, ``rotor_inertia``,
/// ``j_eff_min``/``mean``/``max``, ``rotor_share``, ``b_eff``, ``k``, ``holding_voltage``, …).
#[pyfunction]
#[pyo3(signature = (model, samples=1000, seed=1))]
fn joints<'py>(py: Python<'py>, model: &Model, samples: usize, seed: u64) -> PyResult<Bound<'py, PyAny>> {
    if !(1..=joint::MAX_SAMPLES).contains(&samples) {
        return Err(input(format!(
            "samples: expected a count from 1 to at most {}, found {samples}",
            joint::MAX_SAMPLES
        )));
    }
    let m = model.inner.clone();
    let survey = py.detach(|| joint::survey(&m, samples, seed));
    to_py(py, &report::joints::json(&survey)["joints"])
}

/// A 2-D argument as a matrix (row-major in numpy, column-major in nalgebra).
fn matrix(a: &PyArrayLike2<'_, f64, AllowTypeChange>) -> DMatrix<f64> {
    let view = a.as_array();
    DMatrix::from_fn(view.nrows(), view.ncols(), |i, j| view[[i, j]])
}

fn ndarray<'py>(py: Python<'py>, m: &DMatrix<f64>) -> Bound<'py, PyArray2<f64>> {
    let rows: Vec<Vec<f64>> = m.row_iter().map(|r| r.iter().copied().collect()).collect();
    PyArray2::from_vec2(py, &rows).expect("rows of equal length")
}

/// The continuous-time linear-quadratic regulator of ẋ = A x + B u minimizing
/// ∫ xᵀQx + uᵀRu dt, as python-control's ``lqr(A, B, Q, R)``: returns ``(K, X, E)``, the gain
/// K = R⁻¹BᵀX (u = −K x), the stabilizing solution X of the algebraic Riccati equation
/// AᵀX + XA − XBR⁻¹BᵀX + Q = 0, and the closed-loop eigenvalues E of A − BK (complex,
/// sorted). Solved by the matrix sign function of the Hamiltonian, refined by a
/// Newton–Kleinman step (``servolab tune --lqr`` and ``controller.type = "lqr"`` use the same
/// solver). Raises ``InputError`` naming the matrix for wrong shapes, NaN, an asymmetric Q or
/// R, Q not positive semidefinite, R not positive definite, or a mode of A that is not
/// stabilizable or not detectable.
#[pyfunction]
#[pyo3(signature = (a, b, q, r))]
#[allow(clippy::type_complexity)]
fn lqr<'py>(
    py: Python<'py>,
    a: PyArrayLike2<'py, f64, AllowTypeChange>,
    b: PyArrayLike2<'py, f64, AllowTypeChange>,
    q: PyArrayLike2<'py, f64, AllowTypeChange>,
    r: PyArrayLike2<'py, f64, AllowTypeChange>,
) -> PyResult<(Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>, Bound<'py, PyArray1<Complex64>>)> {
    let (a, b, q, r) = (matrix(&a), matrix(&b), matrix(&q), matrix(&r));
    let s = py.detach(|| care(&a, &b, &q, &r)).map_err(input)?;
    let poles: Vec<Complex64> = s.poles.iter().map(|p| Complex64::new(p.re, p.im)).collect();
    Ok((ndarray(py, &s.k), ndarray(py, &s.x), PyArray1::from_vec(py, poles)))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(lqr, m)?)?;
    m.add_function(wrap_pyfunction!(tune, m)?)?;
    m.add_function(wrap_pyfunction!(joints, m)?)?;
    Ok(())
}
