//! What `ik` shows of an answer: the JSON object (stable keys) and one line of text.

use crate::ik::IkAnswer;
use crate::model::Model;
use serde_json::{json, Value};

/// `{"q", "reached", "position_error", "orientation_error", "iterations", "frame"}`, and
/// `"diagnosis"` (why, in one line) when the target was missed.
pub fn json(model: &Model, a: &IkAnswer) -> Value {
    let s = &a.solution;
    let mut v = json!({
        "q": s.q,
        "reached": s.reached,
        "position_error": s.position_error,
        "orientation_error": s.orientation_error,
        "iterations": s.iterations,
        "frame": model.frames()[a.frame].name,
    });
    if let Some(d) = &a.diagnosis {
        v["diagnosis"] = Value::from(d.as_str());
    }
    v
}

/// `frame F: reached — position error …, orientation error …, N iterations` and the q line.
pub fn text(model: &Model, a: &IkAnswer) -> String {
    let s = &a.solution;
    let q: Vec<String> = s.q.iter().map(|x| format!("{x:.6}")).collect();
    format!(
        "frame {}: {} — position error {:.3e} m, orientation error {:.3e} rad, {} iterations\nq = [{}]\n",
        model.frames()[a.frame].name,
        if s.reached { "reached" } else { "NOT reached" },
        s.position_error,
        s.orientation_error,
        s.iterations,
        q.join(", ")
    )
}
