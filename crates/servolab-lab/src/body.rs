//! Reading a request's JSON object field by field, each error naming its key
//! (`omega: expected a number, found "x"`), and refusing keys the endpoint does not know.

use crate::error::ApiError;
use axum::body::Bytes;
use axum::extract::rejection::BytesRejection;
use axum::http::StatusCode;
use serde_json::{Map, Value};
use std::cell::RefCell;

/// The body as a JSON object, or the error: 413 over the size limit, 400 when it is not
/// JSON or not an object.
pub fn object(body: Result<Bytes, BytesRejection>) -> Result<Fields, ApiError> {
    let bytes = body.map_err(|r| {
        if r.status() == StatusCode::PAYLOAD_TOO_LARGE {
            ApiError {
                status: StatusCode::PAYLOAD_TOO_LARGE,
                message: format!("request body: larger than the limit of {} bytes", crate::MAX_BODY),
            }
        } else {
            ApiError::bad(format!("request body: {}", r.body_text()))
        }
    })?;
    let value: Value = serde_json::from_slice(&bytes)
        .map_err(|e| ApiError::bad(format!("request body: expected a JSON object: {e}")))?;
    match value {
        Value::Object(map) => Ok(Fields { map, used: RefCell::new(Vec::new()) }),
        other => Err(ApiError::bad(format!("request body: expected a JSON object, found {}", kind(&other)))),
    }
}

/// What a JSON value is, for messages.
pub fn kind(v: &Value) -> String {
    match v {
        Value::Null => "null".into(),
        Value::Bool(b) => format!("{b}"),
        Value::Number(n) => format!("{n}"),
        Value::String(s) => format!("{s:?}"),
        Value::Array(_) => "a list".into(),
        Value::Object(_) => "an object".into(),
    }
}

/// A request's fields; [`Fields::finish`] refuses the ones nothing asked for.
pub struct Fields {
    map: Map<String, Value>,
    used: RefCell<Vec<String>>,
}

impl Fields {
    /// Wraps an object (a nested one: `motion`, `overrides`).
    pub fn of(map: Map<String, Value>) -> Self {
        Self { map, used: RefCell::new(Vec::new()) }
    }

    fn get(&self, key: &str) -> Option<&Value> {
        self.used.borrow_mut().push(key.to_string());
        self.map.get(key).filter(|v| !v.is_null())
    }

    /// A finite number, if given.
    pub fn f64(&self, key: &str) -> Result<Option<f64>, ApiError> {
        self.get(key).map(|v| number(key, v)).transpose()
    }

    /// A count ≥ 0, if given.
    pub fn usize(&self, key: &str) -> Result<Option<usize>, ApiError> {
        match self.get(key) {
            None => Ok(None),
            Some(v) => v
                .as_u64()
                .and_then(|n| usize::try_from(n).ok())
                .map(Some)
                .ok_or_else(|| ApiError::bad(format!("{key}: expected a whole number ≥ 0, found {}", kind(v)))),
        }
    }

    /// A string, if given.
    pub fn str(&self, key: &str) -> Result<Option<String>, ApiError> {
        match self.get(key) {
            None => Ok(None),
            Some(Value::String(s)) => Ok(Some(s.clone())),
            Some(v) => Err(ApiError::bad(format!("{key}: expected a string, found {}", kind(v)))),
        }
    }

    /// A string that must be given.
    pub fn need_str(&self, key: &str) -> Result<String, ApiError> {
        self.str(key)?.ok_or_else(|| ApiError::bad(format!("{key}: missing (expected a string)")))
    }

    /// A string or a number (a joint: its number or name), as text.
    pub fn name_or_number(&self, key: &str) -> Result<Option<String>, ApiError> {
        match self.get(key) {
            None => Ok(None),
            Some(Value::String(s)) => Ok(Some(s.clone())),
            Some(Value::Number(n)) if n.is_u64() => Ok(Some(n.to_string())),
            Some(v) => Err(ApiError::bad(format!("{key}: expected a number 1 … n or a name, found {}", kind(v)))),
        }
    }

    /// A list of finite numbers, if given.
    pub fn list(&self, key: &str) -> Result<Option<Vec<f64>>, ApiError> {
        self.get(key).map(|v| numbers(key, v)).transpose()
    }

    /// A list of finite numbers that must be given.
    pub fn need_list(&self, key: &str) -> Result<Vec<f64>, ApiError> {
        self.list(key)?.ok_or_else(|| ApiError::bad(format!("{key}: missing (expected a list of numbers)")))
    }

    /// A list of strings or a comma-separated string, as one comma-separated string.
    pub fn joined(&self, key: &str) -> Result<Option<String>, ApiError> {
        match self.get(key) {
            None => Ok(None),
            Some(Value::String(s)) => Ok(Some(s.clone())),
            Some(Value::Number(n)) => Ok(Some(n.to_string())),
            Some(Value::Array(items)) => items
                .iter()
                .map(|i| match i {
                    Value::String(s) => Ok(s.clone()),
                    Value::Number(n) => Ok(n.to_string()),
                    v => Err(ApiError::bad(format!("{key}: expected strings or numbers, found {}", kind(v)))),
                })
                .collect::<Result<Vec<_>, _>>()
                .map(|v| Some(v.join(","))),
            Some(v) => {
                Err(ApiError::bad(format!("{key}: expected a list or a comma-separated string, found {}", kind(v))))
            }
        }
    }

    /// An object, if given.
    pub fn object(&self, key: &str) -> Result<Option<Map<String, Value>>, ApiError> {
        match self.get(key) {
            None => Ok(None),
            Some(Value::Object(m)) => Ok(Some(m.clone())),
            Some(v) => Err(ApiError::bad(format!("{key}: expected an object, found {}", kind(v)))),
        }
    }

    /// A list, if given.
    pub fn array(&self, key: &str) -> Result<Option<Vec<Value>>, ApiError> {
        match self.get(key) {
            None => Ok(None),
            Some(Value::Array(a)) => Ok(Some(a.clone())),
            Some(v) => Err(ApiError::bad(format!("{key}: expected a list, found {}", kind(v)))),
        }
    }

    /// Refuses every key nothing asked for, naming the first and the known ones.
    pub fn finish(self) -> Result<(), ApiError> {
        let used = self.used.into_inner();
        match self.map.keys().find(|k| !used.contains(k)) {
            None => Ok(()),
            Some(k) => Err(ApiError::bad(format!("{k}: unknown key (expected one of {})", used.join(", ")))),
        }
    }
}

/// `v` as a finite number, the error naming `key`.
pub fn number(key: &str, v: &Value) -> Result<f64, ApiError> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        _ => Err(ApiError::bad(format!("{key}: expected a number, found {}", kind(v)))),
    }
}

/// `v` as a list of finite numbers, the error naming `key`.
pub fn numbers(key: &str, v: &Value) -> Result<Vec<f64>, ApiError> {
    match v {
        Value::Array(items) => items.iter().enumerate().map(|(i, x)| number(&format!("{key}[{i}]"), x)).collect(),
        v => Err(ApiError::bad(format!("{key}: expected a list of numbers, found {}", kind(v)))),
    }
}
