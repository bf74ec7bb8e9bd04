//! `servolab.Setup`, `servolab.run` → `Run`, `servolab.compare`, `servolab.playback`.

use crate::convert::{to_py, to_toml};
use crate::errors::input;
use numpy::PyArray1;
use pyo3::exceptions::{PyTypeError, PyUserWarning};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use servolab::program::{load_program, parse_program};
use servolab::report;
use servolab::scenario::{parse_scenario, parse_scenario_as};
use servolab::sim::{RunOutput, Simulator, Trace};
use servolab::study::{self, compare as cmp, design_warnings, summarize, JointSummary};
use std::path::{Path, PathBuf};

/// Says each line by `warnings.warn` (the CLI's stderr warnings).
pub fn warn_all<'a>(py: Python<'_>, lines: impl IntoIterator<Item = &'a str>) -> PyResult<()> {
    for w in lines {
        let text = std::ffi::CString::new(w.replace('\0', " ")).unwrap_or_default();
        PyErr::warn(py, &py.get_type::<PyUserWarning>(), &text, 1)?;
    }
    Ok(())
}

/// A simulation set-up: the scenario (model and drives or a bare plant, controller,
/// reference, disturbance, payload, integration) as its TOML text, parsed and checked.
///
/// Build one from keyword arguments named like the scenario file's keys and tables —
/// ``Setup(model="builtin:puma560", controller={"type": "pd", "tune": {"omega": 40}},
/// reference={"target": [0, 0.5, 0, 0, 0, 0]}, simulation={"duration": 1.0})`` — or from a
/// file (``Setup.from_file``) or TOML text (``Setup.from_toml``). Relative paths inside (a
/// URDF, a drives file) are taken from ``base_dir`` (default: the current directory).
#[pyclass(module = "servolab", name = "Setup", frozen)]
#[derive(Clone)]
pub struct Setup {
    /// The scenario's TOML text.
    pub text: String,
    /// Where its relative paths are taken from.
    pub base_dir: PathBuf,
    /// The parsed scenario.
    pub inner: servolab::sim::Setup,
}

impl Setup {
    /// Parses `text` (relative paths from `base_dir`; `file` names it in errors).
    pub fn parse(text: String, base_dir: PathBuf, file: Option<&Path>) -> PyResult<Self> {
        let inner = parse_scenario(&text, &base_dir).map_err(|e| match (e, file) {
            (servolab::Error::Input(i), Some(f)) => input(i.in_file(f)),
            (e, _) => input(e),
        })?;
        Ok(Setup { text, base_dir, inner })
    }

    /// Reads and parses a scenario file.
    pub fn read(path: &Path) -> PyResult<Self> {
        let text = servolab::input::read_text(path).map_err(input)?;
        let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).map_or(PathBuf::from("."), Path::to_path_buf);
        // as `servolab run` loads it: the name defaults to the file stem, errors name the file
        let inner = servolab::scenario::load_scenario(path).map_err(input)?;
        Ok(Setup { text, base_dir: dir, inner })
    }

    /// The same scenario with each (key, value) of `overrides` set (the sweep's keys,
    /// `KEY[N]` included).
    pub fn overridden(&self, overrides: &[(String, f64)]) -> PyResult<Self> {
        if overrides.is_empty() {
            return Ok(self.clone());
        }
        let params: Vec<(String, Vec<f64>)> = overrides.iter().map(|(k, v)| (k.clone(), vec![*v])).collect();
        study::sweep::check_params_in(&self.text, &self.base_dir, &params).map_err(input)?;
        let variant = study::sweep::Variant { params: overrides.to_vec(), label: String::new() };
        let joints = servolab::scenario::OverrideJoints::of(&self.inner);
        let text = study::sweep::variant_text_for(&self.text, &variant, Some(&joints)).map_err(input)?;
        let mut s = Self::parse(text, self.base_dir.clone(), self.inner.path.as_deref())?;
        // still the same scenario: its name and file
        s.inner.name = self.inner.name.clone();
        s.inner.path = self.inner.path.clone();
        Ok(s)
    }
}

#[pymethods]
impl Setup {
    #[new]
    #[pyo3(signature = (base_dir=None, **fields))]
    fn new(base_dir: Option<PathBuf>, fields: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let table = match fields {
            Some(f) => to_toml("", f.as_any())?,
            None => toml::Value::Table(Default::default()),
        };
        let text = toml::to_string(&table).map_err(|e| input(format!("setup: {e}")))?;
        Self::parse(text, base_dir.unwrap_or_else(|| PathBuf::from(".")), None)
    }

    /// A scenario file.
    #[staticmethod]
    fn from_file(path: PathBuf) -> PyResult<Self> {
        Self::read(&path)
    }

    /// Scenario TOML text (relative paths from ``base_dir``, default the current directory).
    #[staticmethod]
    #[pyo3(signature = (text, base_dir=None))]
    fn from_toml(text: String, base_dir: Option<PathBuf>) -> PyResult<Self> {
        Self::parse(text, base_dir.unwrap_or_else(|| PathBuf::from(".")), None)
    }

    /// The same scenario with keys set: ``{"controller.kd[2]": 30.0, "drives.gear_ratio": 50}``.
    fn with_overrides(&self, overrides: &Bound<'_, PyDict>) -> PyResult<Self> {
        self.overridden(&overrides_of(Some(overrides))?)
    }

    /// Where the scenario's relative paths are taken from.
    #[getter]
    fn base_dir(&self) -> PathBuf {
        self.base_dir.clone()
    }

    /// The scenario as TOML text.
    #[getter]
    fn toml(&self) -> &str {
        &self.text
    }

    #[getter]
    fn name(&self) -> &str {
        &self.inner.name
    }

    /// The number of joints.
    #[getter]
    fn nv(&self) -> usize {
        self.inner.model.nv()
    }

    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.inner.model.joints().iter().map(|j| j.name.clone()).collect()
    }

    /// Simulated time [s].
    #[getter]
    fn duration(&self) -> f64 {
        self.inner.simulation.duration
    }

    /// The controller type (``"pd"``, ``"pid"``, ``"computed-torque"``, …).
    #[getter]
    fn controller(&self) -> &'static str {
        self.inner.controller.kind.name()
    }

    /// The model as simulated (drives and payload applied).
    #[getter]
    fn model(&self) -> crate::models::Model {
        crate::models::Model { inner: std::sync::Arc::new(self.inner.model.clone()) }
    }

    /// The design checks of the linear loops (Routh, K_d < 0, voltage, holding torque), one
    /// line each, as ``servolab run`` warns them.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        design_warnings(&self.inner)
    }

    fn __repr__(&self) -> String {
        format!(
            "<servolab.Setup '{}': {} on {}>",
            self.inner.name,
            self.inner.controller.kind.name(),
            self.inner.model.name()
        )
    }
}

/// `{key: value}` as (key, value) pairs in the dict's order.
pub fn overrides_of(d: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<(String, f64)>> {
    let Some(d) = d else { return Ok(Vec::new()) };
    d.iter()
        .map(|(k, v)| {
            let key: String = k.extract()?;
            let value: f64 = v.extract().map_err(|_| input(format!("{key}: expected a number")))?;
            Ok((key, value))
        })
        .collect()
}

/// A scenario argument: a `Setup`, a path (str or PathLike) or TOML text.
pub fn resolve(scenario: &Bound<'_, PyAny>) -> PyResult<Setup> {
    if let Ok(s) = scenario.cast::<Setup>() {
        return Ok(s.get().clone());
    }
    if let Ok(text) = scenario.extract::<String>() {
        let looks_like_toml = text.contains('\n') || (text.contains('=') && !Path::new(&text).exists());
        if looks_like_toml {
            return Setup::parse(text, PathBuf::from("."), None);
        }
        return Setup::read(Path::new(&text));
    }
    match scenario.extract::<PathBuf>() {
        Ok(p) => Setup::read(&p),
        Err(_) => Err(PyTypeError::new_err("scenario: expected a Setup, a path or TOML text")),
    }
}

/// A trace as a dict of numpy arrays keyed like trace.csv's columns.
pub fn trace_dict<'py>(py: Python<'py>, t: &Trace) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (name, values) in t.columns() {
        d.set_item(name, PyArray1::from_slice(py, values))?;
    }
    Ok(d)
}

/// `pandas.DataFrame(trace)`; an ImportError that says how to get pandas.
pub fn data_frame<'py>(py: Python<'py>, columns: Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let pandas = py.import("pandas").map_err(|_| {
        pyo3::exceptions::PyImportError::new_err("to_pandas() needs pandas: pip install pandas (or servolab[pandas])")
    })?;
    pandas.getattr("DataFrame")?.call1((columns,))
}

/// Writes `files` into `dir` as one set, as the CLI does (`servolab::output::write_set`:
/// each file atomically, under the directory's lock, with the set's list `.servolab-files`;
/// the previous set's files this one does not write are removed, said by `warnings.warn`);
/// returns the paths written.
pub fn write_into(py: Python<'_>, dir: &Path, files: &[(String, Vec<u8>)]) -> PyResult<Vec<PathBuf>> {
    let report = py.detach(|| servolab::output::write_set(dir, files)).map_err(input)?;
    if !report.removed.is_empty() {
        let msg = format!(
            "{}: removed {} file(s) of the previous run there that this run does not write ({})",
            dir.display(),
            report.removed.len(),
            report.removed.join(", ")
        );
        PyErr::warn(py, &py.get_type::<PyUserWarning>(), &std::ffi::CString::new(msg).unwrap_or_default(), 1)?;
    }
    Ok(files.iter().map(|(n, _)| dir.join(n)).collect())
}

/// One simulated run: the trace, the summary (``summary.json``'s run object) and the files
/// ``servolab run`` writes.
#[pyclass(module = "servolab", name = "Run", frozen)]
pub struct Run {
    setup: Setup,
    out: RunOutput,
    rows: Vec<JointSummary>,
}

#[pymethods]
impl Run {
    /// The recorded signals, a dict of numpy arrays keyed like trace.csv's columns:
    /// ``time``, then per joint ``q_NAME``, ``qd_NAME``, ``ref_NAME``, ``error_NAME``,
    /// ``voltage_NAME``, ``current_NAME``, ``torque_NAME``.
    #[getter]
    fn trace<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        trace_dict(py, &self.out.trace)
    }

    /// The run as ``summary.json`` holds it: name, model, duration, integrator, completed,
    /// failure, stats and per joint the design's prediction beside the simulation (``kp``,
    /// ``kd``, ``ki``, ``ess_predicted``, ``ess_simulated``, ``overshoot``, ``status``, …).
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &report::run::run_json(&self.setup.inner.name, &self.setup.inner, &self.out, &self.rows))
    }

    /// Whether the run reached its end (no divergence).
    #[getter]
    fn completed(&self) -> bool {
        self.out.failure.is_none()
    }

    /// Why the run stopped early (one line), or None.
    #[getter]
    fn failure(&self) -> Option<String> {
        self.out.failure.as_ref().map(|f| f.to_string())
    }

    /// The set-up that ran.
    #[getter]
    fn setup(&self) -> Setup {
        self.setup.clone()
    }

    /// The trace as a pandas DataFrame (needs pandas).
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        data_frame(py, self.trace(py)?.into_any())
    }

    /// Writes what ``servolab run`` writes — trace.csv, summary.json, the plots (SVG and
    /// PNG) and report.html — into ``dir``; returns the paths.
    fn write(&self, py: Python<'_>, dir: PathBuf) -> PyResult<Vec<PathBuf>> {
        let files = py.detach(|| report::run::files(&self.setup.inner, &self.out, &self.rows)).map_err(input)?;
        write_into(py, &dir, &files)
    }

    fn __repr__(&self) -> String {
        let state = self.failure().map_or("completed".to_string(), |f| format!("failed: {f}"));
        format!("<servolab.Run '{}': {} s, {state}>", self.setup.inner.name, self.setup.inner.simulation.duration)
    }
}

/// Simulates ``scenario`` (a ``Setup``, a scenario file path or TOML text) with
/// ``overrides`` (``{key: value}``, the sweep's keys) set: robot, drives, digital
/// controllers, saturation and friction, as ``servolab run``. A run that diverges is a
/// result (``Run.completed`` False, ``Run.failure`` says why), not an exception; bad input
/// raises ``servolab.InputError``.
#[pyfunction]
#[pyo3(signature = (scenario, overrides=None))]
fn run(py: Python<'_>, scenario: &Bound<'_, PyAny>, overrides: Option<&Bound<'_, PyDict>>) -> PyResult<Run> {
    let setup = resolve(scenario)?.overridden(&overrides_of(overrides)?)?;
    warn_all(
        py,
        setup.inner.model.warnings().iter().map(|w| w.to_string()).collect::<Vec<_>>().iter().map(String::as_str),
    )?;
    warn_all(py, design_warnings(&setup.inner).iter().map(String::as_str))?;
    // Simulator::try_new: the one check every run passes (work limits included)
    let (out, rows) = py
        .detach(|| {
            let out = Simulator::try_new(&setup.inner)?.run();
            let rows = summarize(&setup.inner, &out);
            Ok::<_, servolab::error::InputError>((out, rows))
        })
        .map_err(input)?;
    Ok(Run { setup, out, rows })
}

/// Controllers side by side on one scenario (``servolab compare``).
#[pyclass(module = "servolab", name = "Comparison", frozen)]
pub struct Comparison {
    inner: cmp::Comparison,
}

#[pymethods]
impl Comparison {
    /// ``compare.json``: per controller and speed the tracking metrics, gains and status.
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &report::compare::compare_json(&self.inner))
    }

    /// The runs at speed 1, one dict per controller (``servolab compare --json``).
    #[getter]
    fn runs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let items: Vec<Bound<'py, PyAny>> =
            self.inner.at_one().iter().map(|r| to_py(py, &report::compare::run_object(r))).collect::<PyResult<_>>()?;
        PyList::new(py, items)
    }

    /// The trace of ``controller`` at speed 1 (a dict of numpy arrays), or None when it did
    /// not run.
    fn trace<'py>(&self, py: Python<'py>, controller: &str) -> PyResult<Option<Bound<'py, PyDict>>> {
        let kind = cmp::parse_controllers(controller).map_err(input)?;
        let Some(k) = kind.first() else { return Ok(None) };
        match self.inner.get(*k, 1.0).map(|r| &r.outcome) {
            Some(Ok(t)) => Ok(Some(trace_dict(py, &t.output.trace)?)),
            _ => Ok(None),
        }
    }

    /// One row per controller and speed as a pandas DataFrame.
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let rows: Vec<Bound<'py, PyAny>> =
            self.inner.runs.iter().map(|r| to_py(py, &report::compare::run_object(r))).collect::<PyResult<_>>()?;
        data_frame(py, PyList::new(py, rows)?.into_any())
    }

    /// Writes what ``servolab compare`` writes into ``dir``; returns the paths.
    fn write(&self, py: Python<'_>, dir: PathBuf) -> PyResult<Vec<PathBuf>> {
        let files = py.detach(|| report::compare::files(&self.inner)).map_err(input)?;
        write_into(py, &dir, &files)
    }
}

/// Runs ``scenario`` under each of ``controllers`` (``"pid"``, ``"pd-gravity"``,
/// ``"feedforward"``, ``"computed-torque"``, …; a list or a comma string) at each speed factor
/// of ``speeds`` (1: the scenario's timing), as ``servolab compare``.
#[pyfunction]
#[pyo3(signature = (scenario, controllers=None, speeds=None, overrides=None))]
fn compare(
    py: Python<'_>,
    scenario: &Bound<'_, PyAny>,
    controllers: Option<&Bound<'_, PyAny>>,
    speeds: Option<&Bound<'_, PyAny>>,
    overrides: Option<&Bound<'_, PyDict>>,
) -> PyResult<Comparison> {
    let joined = |x: Option<&Bound<'_, PyAny>>, default: &str| -> PyResult<String> {
        match x {
            None => Ok(default.to_string()),
            Some(x) => match x.extract::<String>() {
                Ok(s) => Ok(s),
                Err(_) => {
                    let items: Vec<String> = x
                        .try_iter()?
                        .map(|i| i.and_then(|i| i.str().map(|s| s.to_string())))
                        .collect::<PyResult<_>>()?;
                    Ok(items.join(","))
                }
            },
        }
    };
    let kinds =
        cmp::parse_controllers(&joined(controllers, "pid,pd-gravity,feedforward,computed-torque")?).map_err(input)?;
    let speeds = cmp::parse_speeds(&joined(speeds, "1")?).map_err(input)?;
    let setup = resolve(scenario)?.overridden(&overrides_of(overrides)?)?;
    cmp::check_tuned(&setup.inner, &setup.inner.name).map_err(input)?;
    let (text, dir) = (setup.text.clone(), setup.base_dir.clone());
    let c = py
        .detach(|| {
            cmp::compare(
                &|kind| parse_scenario_as(&text, &dir, kind),
                &kinds,
                &speeds,
                None,
                &std::sync::atomic::AtomicBool::new(false),
            )
        })
        .map_err(input)?;
    Ok(Comparison { inner: c })
}

/// A taught program played on the simulated drives (``servolab playback``).
#[pyclass(module = "servolab", name = "Playback", frozen)]
pub struct Playback {
    program: servolab::program::Program,
    out: study::playback::PlaybackOutput,
}

#[pymethods]
impl Playback {
    /// ``playback.json``: the program, the run and per point whether it was reached.
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &report::playback::summary_json(&self.program, &self.out))
    }

    /// Per point: name, time, the error on arrival, reached (``playback --json``).
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &serde_json::Value::Array(report::playback::points_json(&self.out)))
    }

    /// The recorded signals (a dict of numpy arrays keyed like trace.csv's columns).
    #[getter]
    fn trace<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        trace_dict(py, &self.out.run.trace)
    }

    /// The trace as a pandas DataFrame.
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        data_frame(py, self.trace(py)?.into_any())
    }

    /// Writes what ``servolab playback`` writes into ``dir``; returns the paths.
    fn write(&self, py: Python<'_>, dir: PathBuf) -> PyResult<Vec<PathBuf>> {
        let files = py.detach(|| report::playback::files(&self.program, &self.out)).map_err(input)?;
        write_into(py, &dir, &files)
    }
}

/// Plays ``program`` (a program file written by ``servolab teach``, or its TOML text with
/// ``scenario`` given) on the simulated drives of ``scenario`` (its reference and duration
/// replaced by the program's; default: the program's model, PID at ω = 40 rad/s).
#[pyfunction]
#[pyo3(signature = (program, scenario=None))]
fn playback(py: Python<'_>, program: &Bound<'_, PyAny>, scenario: Option<&Bound<'_, PyAny>>) -> PyResult<Playback> {
    let path: Option<PathBuf> = match program.extract::<String>() {
        Ok(s) if s.contains('\n') => None,
        Ok(s) => Some(PathBuf::from(s)),
        Err(_) => Some(program.extract::<PathBuf>()?),
    };
    let (setup, prog) = match scenario {
        Some(sc) => {
            let s = resolve(sc)?;
            let p = match &path {
                Some(p) => load_program(p, Some(&s.inner.model)).map_err(input)?.0,
                None => parse_program(&program.extract::<String>()?, &s.inner.model).map_err(input)?,
            };
            (s.inner, p)
        }
        None => {
            let Some(p) = &path else {
                return Err(input("program: TOML text needs a scenario (for its model); give a program file"));
            };
            let (prog, model) = load_program(p, None).map_err(input)?;
            let stem = p.file_stem().map_or("program".into(), |s| s.to_string_lossy().into_owned());
            let s = study::playback::default_setup(&prog, model, &stem).map_err(|e| input(e.in_file(p)))?;
            (s, prog)
        }
    };
    let out = py.detach(|| study::playback::play(&setup, &prog)).map_err(|e| match &path {
        Some(p) => input(e.in_file(p)),
        None => input(e),
    })?;
    Ok(Playback { program: prog, out })
}

/// A scenario argument (a ``Setup``, a path or TOML text) as a ``Setup``.
#[pyfunction]
#[pyo3(name = "_resolve")]
fn resolve_py(scenario: &Bound<'_, PyAny>) -> PyResult<Setup> {
    resolve(scenario)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(resolve_py, m)?)?;
    m.add_class::<Setup>()?;
    m.add_class::<Run>()?;
    m.add_class::<Comparison>()?;
    m.add_class::<Playback>()?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(compare, m)?)?;
    m.add_function(wrap_pyfunction!(playback, m)?)?;
    Ok(())
}
