//! `POST /api/sweep`: the variants of a grid run in parallel, streamed as JSON lines as they
//! finish. A client that goes away cancels the sweep: the response body is dropped, which
//! sets the sweep's cancel flag (running variants stop at their next control sample, the
//! others are skipped, [`study::sweep::run_sweep_each`]).

use crate::body::{self, kind};
use crate::design::blocking;
use crate::error::ApiError;
use crate::Lab;
use axum::body::{Body, Bytes};
use axum::extract::rejection::BytesRejection;
use axum::extract::State;
use axum::http::header;
use axum::response::{IntoResponse, Response};
use serde_json::{json, Value};
use servolab::report;
use servolab::sim::Trace;
use servolab::study::sweep::{self, VariantResult};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

/// The most variants one lab sweep runs.
pub const MAX_LAB_VARIANTS: usize = 2000;

/// Points per column of each variant's trace.
pub const SWEEP_POINTS: usize = 500;

/// Sets the sweep's cancel flag when the response body is dropped: the client went away
/// (or the sweep ended, when the flag no longer matters).
struct CancelOnDrop {
    cancel: Arc<AtomicBool>,
    finished: Arc<AtomicBool>,
    lab: Arc<Lab>,
}

impl Drop for CancelOnDrop {
    fn drop(&mut self) {
        if !self.finished.load(Ordering::SeqCst) {
            self.cancel.store(true, Ordering::SeqCst);
            self.lab.stats.sweeps_cancelled.fetch_add(1, Ordering::SeqCst);
        }
    }
}

/// The joint of interest's time, q, error and voltage, thinned to `max` samples.
fn joint_trace(t: &Trace, j: usize, max: usize) -> Value {
    let idx = sweep::thin(t.time.len(), max);
    let pick = |v: &[f64]| idx.iter().map(|&i| v[i]).collect::<Vec<f64>>();
    let col = |v: &Vec<Vec<f64>>| v.get(j).map(|x| pick(x)).unwrap_or_default();
    json!({ "time": pick(&t.time), "q": col(&t.q), "error": col(&t.error), "voltage": col(&t.command) })
}

/// The grid `{KEY: [values] | "LIST"}` in the object's order.
fn grid(m: serde_json::Map<String, Value>) -> Result<Vec<(String, Vec<f64>)>, ApiError> {
    let mut params = Vec::new();
    for (key, v) in m {
        let values = match &v {
            Value::String(spec) => {
                sweep::parse_values(spec).map_err(|e| ApiError::bad(format!("grid.{key}: {}", e.message)))?
            }
            Value::Array(_) => body::numbers(&format!("grid.{key}"), &v)?,
            v => return Err(ApiError::bad(format!("grid.{key}: expected a list of numbers, found {}", kind(v)))),
        };
        if values.is_empty() {
            return Err(ApiError::bad(format!("grid.{key}: expected at least one value")));
        }
        params.push((key, values));
    }
    if params.is_empty() {
        return Err(ApiError::bad("grid: expected at least one key with its values"));
    }
    match sweep::grid_size(&params) {
        Some(n) if n <= MAX_LAB_VARIANTS => Ok(params),
        _ => Err(ApiError::bad(format!("grid: more than {MAX_LAB_VARIANTS} variants (the lab's limit)"))),
    }
}

/// `POST /api/sweep` `{"scenario", "grid": {KEY: [values]}, "joint"?: N}` →
/// `application/x-ndjson`: `{"total", "variants"}`, then per finished variant `{"done",
/// "variant" (summary.json's entry), "trace" (the joint of interest)}`, then `{"finished":
/// true, "summary"}` (summary.json).
pub async fn sweep(State(lab): State<Arc<Lab>>, body: Result<Bytes, BytesRejection>) -> Result<Response, ApiError> {
    let (scenario, grid_spec, joint) = {
        let f = body::object(body)?;
        let grid_spec = f.object("grid")?.ok_or_else(|| ApiError::bad("grid: missing (expected {KEY: [values]})"))?;
        let r = (f.need_str("scenario")?, grid_spec, f.usize("joint")?);
        f.finish()?;
        r
    };
    let lab2 = lab.clone();
    let (src, params, joints) = blocking(move || {
        if joint == Some(0) {
            return Err(ApiError::bad("joint: expected a joint number from 1"));
        }
        let params = grid(grid_spec)?;
        let src = lab2.root.scenario("scenario", &scenario)?;
        sweep::check_params_in(&src.text, &src.base_dir, &params).map_err(ApiError::bad)?;
        // the CLI's bound on the results' bytes, before any variant runs: each variant's
        // results are kept, and a trace lives while its variant streams (one per thread)
        let n = sweep::grid_size(&params).unwrap_or(usize::MAX);
        sweep::check_sweep_bytes(&src.scenario, n, sweep::threads().min(n))
            .map_err(|e| ApiError::bad(format!("grid: {}", e.message)))?;
        let joints = sweep::joints_of_interest(&src.scenario, joint)
            .map_err(|e| ApiError::bad(format!("joint: {}", e.message)))?;
        Ok((src, params, joints))
    })
    .await?;
    let variants = sweep::grid(&params);
    let (tx, rx) = tokio::sync::mpsc::unbounded_channel::<Bytes>();
    let line = |v: Value| Bytes::from(format!("{v}\n"));
    let _ = tx.send(line(json!({
        "total": variants.len(),
        "variants": variants
            .iter()
            .enumerate()
            .map(|(i, v)| json!({
                "variant": i + 1,
                "label": v.label,
                "params": v.params.iter().map(|(k, x)| (k.clone(), json!(x))).collect::<serde_json::Map<_, _>>(),
            }))
            .collect::<Vec<_>>(),
    })));
    let cancel = Arc::new(AtomicBool::new(false));
    let finished = Arc::new(AtomicBool::new(false));
    lab.stats.sweeps_started.fetch_add(1, Ordering::SeqCst);
    lab.stats.sweeps_running.fetch_add(1, Ordering::SeqCst);
    let guard = CancelOnDrop { cancel: cancel.clone(), finished: finished.clone(), lab: lab.clone() };
    let j = joints.first().copied().unwrap_or(0);
    let (lab3, fin) = (lab.clone(), finished.clone());
    tokio::task::spawn_blocking(move || {
        let done = AtomicUsize::new(0);
        let each = |i: usize, r: &mut VariantResult| {
            lab3.stats.sweep_variants_run.fetch_add(1, Ordering::SeqCst);
            if lab3.stopping.load(Ordering::SeqCst) {
                cancel.store(true, Ordering::SeqCst);
            }
            let trace = match &mut r.outcome {
                Ok((_, out, _)) => {
                    let t = joint_trace(&out.trace, j, SWEEP_POINTS);
                    // the summary needs no trace: keep memory flat over a large grid
                    let mut empty = Trace::new(out.trace.joint_names.clone(), 0);
                    empty.command_unit = std::mem::take(&mut out.trace.command_unit);
                    empty.command_limit = std::mem::take(&mut out.trace.command_limit);
                    out.trace = empty;
                    t
                }
                Err(_) => Value::Null,
            };
            let k = done.fetch_add(1, Ordering::SeqCst) + 1;
            let v = json!({ "done": k, "variant": report::sweep::variant_json(i, r, false), "trace": trace });
            if tx.send(line(v)).is_err() {
                cancel.store(true, Ordering::SeqCst);
            }
        };
        let results = sweep::run_sweep_each(&src.text, &src.base_dir, &variants, &|_| true, &each, &cancel);
        let summary = report::sweep::summary_json(&src.scenario, &results, &params, &joints, &[]);
        fin.store(!cancel.load(Ordering::SeqCst), Ordering::SeqCst);
        let _ = tx.send(line(json!({ "finished": true, "summary": summary })));
        lab3.stats.sweeps_running.fetch_sub(1, Ordering::SeqCst);
    });
    let stream = futures_util::stream::unfold((rx, guard), |(mut rx, guard)| async move {
        let b = rx.recv().await?;
        Some((Ok::<Bytes, std::convert::Infallible>(b), (rx, guard)))
    });
    Ok(([(header::CONTENT_TYPE, "application/x-ndjson")], Body::from_stream(stream)).into_response())
}
