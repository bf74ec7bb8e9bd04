//! Pinocchio-style dynamics and kinematics: `rnea`, `crba`, `aba`, `coriolis`, `gravity`,
//! `rnea_derivatives`, `aba_derivatives`,
//! `fk`, `jacobian`, `ik`, and the batches over (N, nv) arrays on every core.

use crate::convert::{first_non_finite, rows2, slice1, to_py};
use crate::errors::input;
use crate::models::{Data, Model};
use numpy::{AllowTypeChange, PyArray1, PyArray2, PyArray3, PyArrayLike1, PyArrayLike2, PyArrayMethods};
use pyo3::prelude::*;
use rayon::prelude::*;
use servolab::dynamics::{self as dyn_, states::check_vector};
use servolab::nalgebra::DMatrix;
use servolab::{ik as ik_, kinematics, report};
use std::sync::atomic::{AtomicBool, Ordering};

type Vector<'py> = Bound<'py, PyAny>;
type Matrix<'py> = PyArrayLike2<'py, f64, AllowTypeChange>;

/// Checks a state argument: `n` finite numbers. A contiguous float64 array is read in place
/// (the common case, and the one a tight Python loop pays for on every call); anything else
/// numpy can turn into a vector of floats (a list, an int array, a strided view) is copied.
fn state<'a>(name: &str, a: &'a Vector<'_>, n: usize) -> PyResult<std::borrow::Cow<'a, [f64]>> {
    // SAFETY: the GIL is held for the whole call and no Python code runs while the slice
    // lives, so nothing can resize or write the array meanwhile; numpy's borrow flags (what
    // `as_slice` on a readonly view would check) guard only against native code that released
    // the GIL, which is what Pinocchio's bindings accept as well.
    let fast = a.cast::<PyArray1<f64>>().ok().and_then(|arr| unsafe { arr.as_slice() }.ok());
    let v = match fast {
        Some(s) => std::borrow::Cow::Borrowed(s),
        None => {
            let like: PyArrayLike1<'_, f64, AllowTypeChange> = a.extract().map_err(|e| {
                pyo3::exceptions::PyTypeError::new_err(format!("{name}: expected a vector of numbers ({e})"))
            })?;
            std::borrow::Cow::Owned(slice1(&like).into_owned())
        }
    };
    check_vector(name, &v, n).map_err(input)?;
    Ok(v)
}

/// A matrix as a new row-major numpy array.
fn matrix<'py>(py: Python<'py>, m: &DMatrix<f64>) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (r, c) = m.shape();
    let mut v = Vec::with_capacity(r * c);
    for i in 0..r {
        for j in 0..c {
            v.push(m[(i, j)]);
        }
    }
    PyArray1::from_vec(py, v).reshape([r, c])
}

/// τ = D(q) q̈ + C(q, q̇) q̇ + g(q) by the recursive Newton–Euler algorithm [N·m or N]; with
/// ``drives=True`` the reflected rotor inertia and viscous friction are added.
#[pyfunction]
#[pyo3(signature = (model, data, q, v, a, drives=false))]
fn rnea<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: Vector<'py>,
    v: Vector<'py>,
    a: Vector<'py>,
    drives: bool,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    data.check_for(model)?;
    let n = model.inner.nv();
    let (q, v, a) = (state("q", &q, n)?, state("v", &v, n)?, state("a", &a, n)?);
    let tau = if drives {
        dyn_::rnea_with_drives(&model.inner, &mut data.inner, &q, &v, &a)
    } else {
        dyn_::rnea(&model.inner, &mut data.inner, &q, &v, &a)
    };
    Ok(PyArray1::from_slice(py, tau))
}

/// The joint-space inertia matrix D(q), full and symmetric (nv × nv), by the composite rigid
/// body algorithm; with ``drives=True`` plus the reflected rotor inertias N² J_m.
#[pyfunction]
#[pyo3(signature = (model, data, q, drives=false))]
fn crba<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: Vector<'py>,
    drives: bool,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    data.check_for(model)?;
    let q = state("q", &q, model.inner.nv())?;
    let m = if drives {
        dyn_::crba_with_drives(&model.inner, &mut data.inner, &q)
    } else {
        dyn_::crba(&model.inner, &mut data.inner, &q)
    };
    matrix(py, m)
}

/// q̈ = D(q)⁻¹ (τ − C(q, q̇) q̇ − g(q)) by the articulated body algorithm, O(n); with
/// ``drives=True`` on the robot with its drives' rotor inertia and viscous friction.
#[pyfunction]
#[pyo3(signature = (model, data, q, v, tau, drives=false))]
fn aba<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: Vector<'py>,
    v: Vector<'py>,
    tau: Vector<'py>,
    drives: bool,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    data.check_for(model)?;
    let n = model.inner.nv();
    let (q, v, tau) = (state("q", &q, n)?, state("v", &v, n)?, state("tau", &tau, n)?);
    let qdd = if drives {
        dyn_::aba_with_drives(&model.inner, &mut data.inner, &q, &v, &tau)
    } else {
        dyn_::aba(&model.inner, &mut data.inner, &q, &v, &tau)
    };
    Ok(PyArray1::from_slice(py, qdd))
}

/// The Coriolis matrix C(q, q̇) of the Christoffel symbols (so that Ḋ − 2C is skew), as
/// Pinocchio's ``computeCoriolisMatrix``.
#[pyfunction]
fn coriolis<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: Vector<'py>,
    v: Vector<'py>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    data.check_for(model)?;
    let n = model.inner.nv();
    let (q, v) = (state("q", &q, n)?, state("v", &v, n)?);
    matrix(py, dyn_::coriolis(&model.inner, &mut data.inner, &q, &v))
}

/// The analytical derivatives of τ = rnea(q, v, a) (Carpentier & Mansard, RSS 2018), as
/// Pinocchio's ``computeRNEADerivatives``: a tuple ``(dtau_dq, dtau_dv, dtau_da)`` of
/// (nv × nv) arrays, ``dtau_da`` = D(q) full and symmetric; with ``drives=True`` of
/// ``rnea(..., drives=True)`` (N² J_m on dtau_da's diagonal, N² B_m on dtau_dv's).
#[pyfunction]
#[pyo3(signature = (model, data, q, v, a, drives=false))]
#[allow(clippy::type_complexity)]
fn rnea_derivatives<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: Vector<'py>,
    v: Vector<'py>,
    a: Vector<'py>,
    drives: bool,
) -> PyResult<(Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>)> {
    data.check_for(model)?;
    let n = model.inner.nv();
    let (q, v, a) = (state("q", &q, n)?, state("v", &v, n)?, state("a", &a, n)?);
    let r = if drives {
        dyn_::rnea_derivatives_with_drives(&model.inner, &mut data.inner, &q, &v, &a)
    } else {
        dyn_::rnea_derivatives(&model.inner, &mut data.inner, &q, &v, &a)
    };
    Ok((matrix(py, r.dtau_dq)?, matrix(py, r.dtau_dqd)?, matrix(py, r.dtau_dqdd)?))
}

/// The analytical derivatives of q̈ = aba(q, v, tau), as Pinocchio's
/// ``computeABADerivatives``: a tuple ``(ddq_dq, ddq_dv, ddq_dtau)`` of (nv × nv) arrays,
/// ``ddq_dtau`` = D(q)⁻¹; ddq_dq = −D⁻¹ ∂τ/∂q and ddq_dv = −D⁻¹ ∂τ/∂v at q̈ = aba(q, v, tau).
/// With ``drives=True`` of ``aba(..., drives=True)``.
#[pyfunction]
#[pyo3(signature = (model, data, q, v, tau, drives=false))]
#[allow(clippy::type_complexity)]
fn aba_derivatives<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: Vector<'py>,
    v: Vector<'py>,
    tau: Vector<'py>,
    drives: bool,
) -> PyResult<(Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>)> {
    data.check_for(model)?;
    let n = model.inner.nv();
    let (q, v, tau) = (state("q", &q, n)?, state("v", &v, n)?, state("tau", &tau, n)?);
    let r = if drives {
        dyn_::aba_derivatives_with_drives(&model.inner, &mut data.inner, &q, &v, &tau)
    } else {
        dyn_::aba_derivatives(&model.inner, &mut data.inner, &q, &v, &tau)
    };
    Ok((matrix(py, r.dqdd_dq)?, matrix(py, r.dqdd_dqd)?, matrix(py, r.dqdd_dtau)?))
}

/// The gravity torques g(q) [N·m or N].
#[pyfunction]
fn gravity<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: Vector<'py>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    data.check_for(model)?;
    let q = state("q", &q, model.inner.nv())?;
    Ok(PyArray1::from_slice(py, dyn_::gravity(&model.inner, &mut data.inner, &q)))
}

/// A frame by name (or index).
fn frame_index(model: &Model, frame: Option<&Bound<'_, PyAny>>) -> PyResult<usize> {
    let m = &model.inner;
    let Some(frame) = frame.filter(|f| !f.is_none()) else { return Ok(m.default_tool_frame()) };
    if let Ok(i) = frame.extract::<usize>() {
        if i < m.frames().len() {
            return Ok(i);
        }
        return Err(input(format!("frame: expected an index below {}, found {i}", m.frames().len())));
    }
    let name: String = frame.extract()?;
    m.frame_named(&name).map_err(input)
}

/// The pose of ``frame`` (a name or index; default: the tool frame) in the base frame, a 4 × 4
/// homogeneous transform.
#[pyfunction]
#[pyo3(signature = (model, data, q, frame=None))]
fn fk<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: Vector<'py>,
    frame: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    data.check_for(model)?;
    let q = state("q", &q, model.inner.nv())?;
    let f = frame_index(model, frame)?;
    let t = kinematics::frame_pose(&model.inner, &mut data.inner, &q, f);
    let mut m = DMatrix::<f64>::identity(4, 4);
    for i in 0..3 {
        for j in 0..3 {
            m[(i, j)] = t.rot[(i, j)];
        }
        m[(i, 3)] = t.trans[i];
    }
    matrix(py, &m)
}

/// The Jacobian of ``frame`` (6 × nv: linear velocity of its origin over angular velocity, in
/// the base frame; Pinocchio's ``LOCAL_WORLD_ALIGNED``).
#[pyfunction]
#[pyo3(signature = (model, data, q, frame=None))]
fn jacobian<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: Vector<'py>,
    frame: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    data.check_for(model)?;
    let q = state("q", &q, model.inner.nv())?;
    let f = frame_index(model, frame)?;
    matrix(py, kinematics::frame_jacobian(&model.inner, &mut data.inner, &q, f))
}

/// Inverse kinematics: joint positions that put ``frame`` (default: the tool frame) at
/// ``target`` — (x, y, z) [m] or (x, y, z, roll, pitch, yaw) [rad] — from ``seed`` (default
/// 0 moved into the limits). Returns the dict of ``servolab ik --json``: ``q``, ``reached``,
/// ``position_error``, ``orientation_error``, ``iterations``, ``frame`` and, when missed,
/// ``diagnosis``.
#[pyfunction]
#[pyo3(signature = (model, target, frame=None, seed=None))]
fn ik<'py>(
    py: Python<'py>,
    model: &Model,
    target: Vec<f64>,
    frame: Option<String>,
    seed: Option<Vec<f64>>,
) -> PyResult<Bound<'py, PyAny>> {
    let query = ik_::IkQuery { target: &target, frame: frame.as_deref(), seed: seed.as_deref() };
    let m = model.inner.clone();
    let answer = py.detach(|| ik_::solve_query(&m, &query)).map_err(input)?;
    to_py(py, &report::ik::json(&m, &answer))
}

/// A block (or a row) of a batch: the model, a worker's scratch, the inputs, the output.
type BlockFn<'a, W> = dyn Fn(&servolab::model::Model, &mut W, &[&[f64]], &mut [f64]) + Sync + 'a;

/// Runs `f(model, worker, block_inputs, block_out)` over blocks of rows on every core, with
/// one `worker` (from `init`) per rayon task, the GIL released. Each block's inputs are
/// checked finite in the same parallel pass (the block's numbers are still computed: a NaN
/// stays in its row); when one was not, the error names the first such entry, scanning
/// `inputs` in order as `names` name them.
fn batch<W>(
    py: Python<'_>,
    model: &Model,
    (names, inputs): (&[&str], &[&[f64]]),
    rows: usize,
    out_len: usize,
    init: &(dyn Fn(&servolab::model::Model) -> W + Sync),
    f: &BlockFn<'_, W>,
) -> PyResult<Vec<f64>> {
    // rows per rayon task: enough work per task that the split and the per-task scratch
    // cost nothing next to the dynamics (a UR5 rnea is a few hundred ns)
    const BLOCK: usize = 512;
    let n = model.inner.nv();
    let m = &*model.inner;
    let mut out = vec![0.0; rows * out_len];
    let width = out_len.max(1);
    let non_finite = AtomicBool::new(false);
    let one_block = |w: &mut W, (b, o): (usize, &mut [f64])| {
        // at most three inputs (q, v, a): no allocation per block
        let block = b * BLOCK..b * BLOCK + o.len() / width;
        let mut x: [&[f64]; 3] = [&[]; 3];
        let mut finite = true;
        for (r, input) in x.iter_mut().zip(inputs) {
            *r = &input[block.start * n..block.end * n];
            // no early exit: the scan vectorizes
            finite &= r.iter().fold(true, |ok, x| ok & x.is_finite());
        }
        if !finite {
            non_finite.store(true, Ordering::Relaxed);
        }
        f(m, w, &x[..inputs.len()], o);
    };
    py.detach(|| match servolab::study::parallel::pool() {
        // the library's pool: fewer threads when all cannot start, none (this thread) at worst
        Some(pool) => pool.install(|| {
            out.par_chunks_mut(width * BLOCK).enumerate().for_each_init(|| init(m), one_block);
        }),
        None => {
            let mut w = init(m);
            out.chunks_mut(width * BLOCK).enumerate().for_each(|b| one_block(&mut w, b));
        }
    });
    if non_finite.into_inner() {
        for (name, x) in names.iter().zip(inputs) {
            first_non_finite(name, x, n)?;
        }
    }
    Ok(out)
}

/// Checks that every batch input has the same number of rows.
fn same_rows(names: &[&str], rows: &[usize]) -> PyResult<usize> {
    match rows.iter().position(|&r| r != rows[0]) {
        None => Ok(rows[0]),
        Some(i) => Err(input(format!("{}: expected {} rows (as {}), found {}", names[i], rows[0], names[0], rows[i]))),
    }
}

/// ``rnea`` over the rows of Q, V, A (each N × nv) on every core, four rows at a time, the GIL
/// released: an N × nv array, each row bit for bit the single call's.
#[pyfunction]
#[pyo3(signature = (model, q, v, a, drives=false))]
fn rnea_batch<'py>(
    py: Python<'py>,
    model: &Model,
    q: Matrix<'py>,
    v: Matrix<'py>,
    a: Matrix<'py>,
    drives: bool,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let n = model.inner.nv();
    let ((nq, q), (nv_, v), (na, a)) = (rows2("Q", &q, n)?, rows2("V", &v, n)?, rows2("A", &a, n)?);
    let rows = same_rows(&["Q", "V", "A"], &[nq, nv_, na])?;
    let out = batch(py, model, (&["Q", "V", "A"], &[&q, &v, &a]), rows, n, &dyn_::BatchData::new, &|m, bd, x, o| {
        if drives {
            dyn_::rnea_batch_with_drives(m, bd, x[0], x[1], x[2], o)
        } else {
            dyn_::rnea_batch(m, bd, x[0], x[1], x[2], o)
        }
    })?;
    PyArray1::from_vec(py, out).reshape([rows, n])
}

/// ``aba`` over the rows of Q, V, TAU (each N × nv) on every core, four rows at a time, the
/// GIL released: an N × nv array of q̈, each row bit for bit the single call's.
#[pyfunction]
#[pyo3(signature = (model, q, v, tau, drives=false))]
fn aba_batch<'py>(
    py: Python<'py>,
    model: &Model,
    q: Matrix<'py>,
    v: Matrix<'py>,
    tau: Matrix<'py>,
    drives: bool,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let n = model.inner.nv();
    let ((nq, q), (nv_, v), (nt, t)) = (rows2("Q", &q, n)?, rows2("V", &v, n)?, rows2("TAU", &tau, n)?);
    let rows = same_rows(&["Q", "V", "TAU"], &[nq, nv_, nt])?;
    let out = batch(py, model, (&["Q", "V", "TAU"], &[&q, &v, &t]), rows, n, &dyn_::BatchData::new, &|m, bd, x, o| {
        if drives {
            dyn_::aba_batch_with_drives(m, bd, x[0], x[1], x[2], o)
        } else {
            dyn_::aba_batch(m, bd, x[0], x[1], x[2], o)
        }
    })?;
    PyArray1::from_vec(py, out).reshape([rows, n])
}

/// ``crba`` over the rows of Q (N × nv) on every core, four rows at a time where the CRBA takes
/// body coordinates, the GIL released: an N × nv × nv array, each D bit for bit the single
/// call's.
#[pyfunction]
#[pyo3(signature = (model, q, drives=false))]
fn crba_batch<'py>(
    py: Python<'py>,
    model: &Model,
    q: Matrix<'py>,
    drives: bool,
) -> PyResult<Bound<'py, PyArray3<f64>>> {
    let n = model.inner.nv();
    let (rows, q) = rows2("Q", &q, n)?;
    let out = batch(py, model, (&["Q"], &[&q]), rows, n * n, &dyn_::BatchData::new, &|m, bd, x, o| {
        if drives {
            dyn_::crba_batch_with_drives(m, bd, x[0], o)
        } else {
            dyn_::crba_batch(m, bd, x[0], o)
        }
    })?;
    PyArray1::from_vec(py, out).reshape([rows, n, n])
}

/// ``gravity`` over the rows of Q (N × nv) on every core, four rows at a time: an N × nv
/// array, each row bit for bit the single call's.
#[pyfunction]
fn gravity_batch<'py>(py: Python<'py>, model: &Model, q: Matrix<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let n = model.inner.nv();
    let (rows, q) = rows2("Q", &q, n)?;
    let out = batch(py, model, (&["Q"], &[&q]), rows, n, &dyn_::BatchData::new, &|m, bd, x, o| {
        dyn_::gravity_batch(m, bd, x[0], o)
    })?;
    PyArray1::from_vec(py, out).reshape([rows, n])
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    for f in [
        wrap_pyfunction!(rnea, m)?,
        wrap_pyfunction!(crba, m)?,
        wrap_pyfunction!(aba, m)?,
        wrap_pyfunction!(coriolis, m)?,
        wrap_pyfunction!(gravity, m)?,
        wrap_pyfunction!(rnea_derivatives, m)?,
        wrap_pyfunction!(aba_derivatives, m)?,
        wrap_pyfunction!(fk, m)?,
        wrap_pyfunction!(jacobian, m)?,
        wrap_pyfunction!(ik, m)?,
        wrap_pyfunction!(rnea_batch, m)?,
        wrap_pyfunction!(aba_batch, m)?,
        wrap_pyfunction!(crba_batch, m)?,
        wrap_pyfunction!(gravity_batch, m)?,
    ] {
        m.add_function(f)?;
    }
    Ok(())
}
