//! `servolab.load`, `servolab.Model`, `servolab.Data`.

use crate::convert::to_py;
use crate::errors::input;
use pyo3::exceptions::{PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyList;
use servolab::model::{self, InertiaCheck, LoadOptions};
use servolab::report;
use std::path::PathBuf;
use std::sync::Arc;

/// A robot model: a kinematic tree of 1-DoF joints with their drives (DC motors and
/// gearboxes), built and checked once by ``servolab.load``.
#[pyclass(module = "servolab", name = "Model", frozen)]
pub struct Model {
    pub inner: Arc<model::Model>,
}

#[pymethods]
impl Model {
    /// The model's name.
    #[getter]
    fn name(&self) -> &str {
        self.inner.name()
    }

    /// The number of joints (velocity dimension; every joint has one degree of freedom).
    #[getter]
    fn nv(&self) -> usize {
        self.inner.nv()
    }

    /// The number of position coordinates (equal to ``nv``).
    #[getter]
    fn nq(&self) -> usize {
        self.inner.nv()
    }

    /// The joints' names in model order (joint k is ``joint_names[k - 1]`` in the lecture's
    /// 1-based numbering).
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.inner.joints().iter().map(|j| j.name.clone()).collect()
    }

    /// The frames' names (links and tools), as ``fk``, ``jacobian`` and ``ik`` accept them.
    #[getter]
    fn frames(&self) -> Vec<String> {
        self.inner.frames().iter().map(|f| f.name.clone()).collect()
    }

    /// The default tool frame: the last link or tool of the chain.
    #[getter]
    fn tool_frame(&self) -> String {
        self.inner.frames()[self.inner.default_tool_frame()].name.clone()
    }

    /// Gravity in the base frame [m/s²].
    #[getter]
    fn gravity(&self) -> [f64; 3] {
        let g = self.inner.gravity();
        [g.x, g.y, g.z]
    }

    /// Whether any joint has a drive.
    #[getter]
    fn has_drives(&self) -> bool {
        self.inner.has_drives()
    }

    /// The drives, one dict per joint (``None`` for a joint without one), with the fields of
    /// ``servolab model --json`` (``gear_ratio``, ``rotor_inertia``, ``viscous_friction``,
    /// ``torque_constant``, ``back_emf``, ``resistance``, ``inductance``, ``voltage_limit``, …);
    /// an empty list when no joint has a drive.
    #[getter]
    fn drives<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let json = report::model::json(&self.inner);
        let drives: Vec<Bound<'py, PyAny>> = if self.inner.has_drives() {
            json["joints"].as_array().into_iter().flatten().map(|j| to_py(py, &j["drive"])).collect::<PyResult<_>>()?
        } else {
            Vec::new()
        };
        PyList::new(py, drives)
    }

    /// What the loader accepted with a warning (one line each).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.inner.warnings().iter().map(|w| w.to_string()).collect()
    }

    /// The model as ``servolab model --json`` prints it (name, joints, links, tools, masses).
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &report::model::json(&self.inner))
    }

    fn __repr__(&self) -> String {
        format!("<servolab.Model '{}': {} joints>", self.inner.name(), self.inner.nv())
    }

    fn __str__(&self) -> String {
        report::model::text(&self.inner)
    }
}

/// Scratch buffers and outputs of the algorithms for one model (Pinocchio's ``Data``):
/// build one with ``Data(model)`` and pass it to every call on that model.
#[pyclass(module = "servolab", name = "Data")]
pub struct Data {
    pub inner: servolab::Data,
    /// The model it was built for (identity).
    pub model: Arc<model::Model>,
}

#[pymethods]
impl Data {
    #[new]
    fn new(model: &Model) -> Self {
        Data { inner: servolab::Data::new(&model.inner), model: model.inner.clone() }
    }

    fn __repr__(&self) -> String {
        format!("<servolab.Data for '{}'>", self.model.name())
    }
}

impl Data {
    /// Refuses a `Data` built for another model (its buffers have other sizes and meanings).
    pub fn check_for(&self, model: &Model) -> PyResult<()> {
        if Arc::ptr_eq(&self.model, &model.inner) {
            Ok(())
        } else {
            Err(PyValueError::new_err(format!(
                "data: built for the model '{}', not for '{}' (make one with servolab.Data(model))",
                self.model.name(),
                model.inner.name()
            )))
        }
    }
}

/// Parses `inertia_check`.
pub fn inertia_check(policy: &str) -> PyResult<InertiaCheck> {
    InertiaCheck::parse(policy)
        .ok_or_else(|| input(format!("inertia_check: expected default, strict, warn or off, found '{policy}'")))
}

/// Loads a model: ``source`` a ``.urdf`` path, a DH table ``.toml`` path or ``"builtin:NAME"``
/// (``puma560``, ``planar2``, ``stanford``, …); ``drives`` a drives file (TOML) whose tables
/// modify the joints' drives field by field; ``gravity`` (x, y, z) [m/s²];
/// ``inertia_check`` ``"default"``, ``"strict"``, ``"warn"`` or ``"off"``. What the loader
/// accepts with a warning is also said by ``warnings.warn``. Bad input raises
/// ``servolab.InputError`` with the CLI's message.
#[pyfunction]
#[pyo3(signature = (source, drives=None, gravity=None, inertia_check="default"))]
fn load(
    py: Python<'_>,
    source: &Bound<'_, PyAny>,
    drives: Option<PathBuf>,
    gravity: Option<[f64; 3]>,
    inertia_check: &str,
) -> PyResult<Model> {
    load_py(py, source, drives, gravity, inertia_check)
}

/// [`load`], for the other bindings that take a model or its source.
pub fn load_py(
    py: Python<'_>,
    source: &Bound<'_, PyAny>,
    drives: Option<PathBuf>,
    gravity: Option<[f64; 3]>,
    inertia_check: &str,
) -> PyResult<Model> {
    let spec: String = match source.extract::<String>() {
        Ok(s) => s,
        Err(_) => source.extract::<PathBuf>()?.to_string_lossy().into_owned(),
    };
    if let Some(g) = gravity {
        if g.iter().any(|x| !x.is_finite()) {
            return Err(input(format!("gravity: expected three finite numbers, found {g:?}")));
        }
    }
    let opts = LoadOptions {
        gravity: gravity.map(|g| servolab::spatial::Vec3::new(g[0], g[1], g[2])),
        drives,
        inertia_check: self::inertia_check(inertia_check)?,
    };
    let m = py.detach(|| model::load(&spec, &opts)).map_err(input)?;
    for w in m.warnings() {
        PyErr::warn(
            py,
            &py.get_type::<PyUserWarning>(),
            &std::ffi::CString::new(w.to_string()).unwrap_or_default(),
            1,
        )?;
    }
    Ok(Model { inner: Arc::new(m) })
}

/// The names of the built-in models (``load("builtin:NAME")``).
#[pyfunction]
fn builtins() -> Vec<String> {
    model::builtin::NAMES.iter().map(|s| s.to_string()).collect()
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Model>()?;
    m.add_class::<Data>()?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(builtins, m)?)?;
    Ok(())
}
