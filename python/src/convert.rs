//! Conversions between Python objects and the library's values: JSON objects to dicts and
//! lists, keyword dicts to TOML text, numpy arguments to slices.

use crate::errors::input;
use numpy::{AllowTypeChange, PyArrayLike1, PyArrayLike2, PyUntypedArrayMethods};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde_json::Value;
use std::borrow::Cow;

/// A JSON value as the Python object `json.loads` would give (null → None, numbers → int or
/// float, objects → dict in key order).
pub fn to_py<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Value::Number(n) => {
            if let Some(i) = n.as_i64() {
                i.into_pyobject(py)?.into_any()
            } else if let Some(u) = n.as_u64() {
                u.into_pyobject(py)?.into_any()
            } else {
                PyFloat::new(py, n.as_f64().unwrap_or(f64::NAN)).into_any()
            }
        }
        Value::String(s) => PyString::new(py, s).into_any(),
        Value::Array(a) => {
            let items: Vec<Bound<'py, PyAny>> = a.iter().map(|x| to_py(py, x)).collect::<PyResult<_>>()?;
            PyList::new(py, items)?.into_any()
        }
        Value::Object(o) => {
            let d = PyDict::new(py);
            for (k, x) in o {
                d.set_item(k, to_py(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// A Python value (dict, list, tuple, str, bool, int, float, numpy scalar or array) as a TOML
/// value; `what` names it in errors (`controller.tune.omega`).
pub fn to_toml(what: &str, x: &Bound<'_, PyAny>) -> PyResult<toml::Value> {
    if x.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(x.extract()?));
    }
    if x.is_instance_of::<PyInt>() {
        if let Ok(i) = x.extract::<i64>() {
            return Ok(toml::Value::Integer(i));
        }
    }
    if x.is_instance_of::<PyString>() {
        return Ok(toml::Value::String(x.extract()?));
    }
    if let Ok(d) = x.cast::<PyDict>() {
        let mut t = toml::map::Map::new();
        for (k, v) in d.iter() {
            let key: String = k.extract().map_err(|_| PyTypeError::new_err(format!("{what}: keys must be strings")))?;
            if v.is_none() {
                continue; // None: leave the key out (the scenario's default)
            }
            let path = if what.is_empty() { key.clone() } else { format!("{what}.{key}") };
            t.insert(key, to_toml(&path, &v)?);
        }
        return Ok(toml::Value::Table(t));
    }
    if x.is_instance_of::<PyList>() || x.is_instance_of::<PyTuple>() || x.hasattr("tolist")? {
        let list = if x.hasattr("tolist")? { x.call_method0("tolist")? } else { x.clone() };
        if !(list.is_instance_of::<PyList>() || list.is_instance_of::<PyTuple>()) {
            return to_toml(what, &list); // a numpy scalar
        }
        let items: Vec<toml::Value> = list
            .try_iter()?
            .enumerate()
            .map(|(i, v)| to_toml(&format!("{what}[{i}]"), &v?))
            .collect::<PyResult<_>>()?;
        return Ok(toml::Value::Array(items));
    }
    if let Ok(f) = x.extract::<f64>() {
        if !f.is_finite() {
            return Err(input(format!("{what}: expected a finite number, found {f}")));
        }
        return Ok(toml::Value::Float(f));
    }
    Err(PyTypeError::new_err(format!(
        "{what}: expected a number, string, bool, list or dict, found {}",
        x.get_type().name()?
    )))
}

/// A 1-D float64 argument, contiguous (copied when it is a strided view).
pub fn slice1<'a>(a: &'a PyArrayLike1<'_, f64, AllowTypeChange>) -> Cow<'a, [f64]> {
    match a.as_slice() {
        Ok(s) => Cow::Borrowed(s),
        Err(_) => Cow::Owned(a.as_array().iter().copied().collect()),
    }
}

/// A 2-D float64 argument of shape (N, `cols`), row-major contiguous (copied when not);
/// `name` names it in the error for another shape. Finiteness is the caller's to check
/// (the batches check each row in their parallel pass, see `first_non_finite`).
pub fn rows2<'a>(
    name: &str,
    a: &'a PyArrayLike2<'_, f64, AllowTypeChange>,
    cols: usize,
) -> PyResult<(usize, Cow<'a, [f64]>)> {
    let shape = a.shape();
    if shape[1] != cols {
        return Err(input(format!(
            "{name}: expected shape (N, {cols}) (the model has {cols} joints), found ({}, {})",
            shape[0], shape[1]
        )));
    }
    let data = match a.as_slice() {
        Ok(s) => Cow::Borrowed(s),
        Err(_) => Cow::Owned(a.as_array().iter().copied().collect()),
    };
    Ok((shape[0], data))
}

/// The error for the first non-finite entry of a row-major (N, `cols`) argument, if any.
pub fn first_non_finite(name: &str, data: &[f64], cols: usize) -> PyResult<()> {
    match data.iter().position(|x| !x.is_finite()) {
        Some(i) => {
            Err(input(format!("{name}[{}, {}]: expected a finite number, found {}", i / cols, i % cols, data[i])))
        }
        None => Ok(()),
    }
}
