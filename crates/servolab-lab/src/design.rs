//! The design endpoints: the listing (`/api/models`), a model's summary (`/api/model`), its
//! frames for the 3D view (`/api/kinematics`), the joint design (`/api/tune`) and inverse
//! kinematics (`/api/ik`). Each reads its request, calls the library and returns its JSON.

use crate::body::{self, Fields};
use crate::error::ApiError;
use crate::Lab;
use axum::body::Bytes;
use axum::extract::rejection::BytesRejection;
use axum::extract::{Query, State};
use axum::Json;
use serde_json::{json, Value};
use servolab::ik::{solve_query, IkQuery};
use servolab::kinematics::forward_kinematics;
use servolab::model::FrameKind;
use servolab::report;
use servolab::study::tune::{design_joint, TuneQuery};
use servolab::{Data, DesignField, InputError};
use std::collections::HashMap;
use std::sync::Arc;
use std::time::Instant;

/// Samples of the predicted step curves `/api/tune` returns (intervals; one more point).
pub const CURVE_INTERVALS: usize = 300;

/// Runs `f` on the blocking pool (the library's work is CPU-bound).
pub async fn blocking<T: Send + 'static>(
    f: impl FnOnce() -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    tokio::task::spawn_blocking(f)
        .await
        .map_err(|e| ApiError::internal(format!("internal error (please report): {e}")))?
}

/// `GET /api/models`: the built-in models and the files under the lab's folder.
pub async fn models(State(lab): State<Arc<Lab>>) -> Result<Json<Value>, ApiError> {
    let lab2 = lab.clone();
    let listing = blocking(move || Ok(lab2.root.list())).await?;
    let initial = match &lab.initial {
        None => Value::Null,
        Some(s) if listing.scenarios.iter().any(|x| x == s) || s.ends_with(".toml") && looks_scenario(&lab, s) => {
            json!({ "scenario": s })
        }
        Some(s) => json!({ "model": s }),
    };
    Ok(Json(json!({
        "builtins": servolab::model::builtin::NAMES.iter().map(|n| format!("builtin:{n}")).collect::<Vec<_>>(),
        "models": listing.models,
        "drives": listing.drives,
        "scenarios": listing.scenarios,
        "programs": listing.programs,
        "initial": initial,
        "root": lab.root.dir().display().to_string(),
    })))
}

fn looks_scenario(lab: &Lab, s: &str) -> bool {
    lab.root.scenario("scenario", s).is_ok()
}

/// `GET /api/status`: the counters ([`crate::Stats`]).
pub async fn status(State(lab): State<Arc<Lab>>) -> Json<Value> {
    Json(lab.stats.json())
}

/// `GET /api/model?source=S[&drives=F]`: `servolab model --json`.
pub async fn model(
    State(lab): State<Arc<Lab>>,
    Query(q): Query<HashMap<String, String>>,
) -> Result<Json<Value>, ApiError> {
    if let Some(k) = q.keys().find(|k| *k != "source" && *k != "drives") {
        return Err(ApiError::bad(format!("{k}: unknown parameter (expected source, drives)")));
    }
    let source = q.get("source").cloned().ok_or_else(|| ApiError::bad("source: missing (expected a model)"))?;
    let drives = q.get("drives").cloned();
    blocking(move || {
        let m = lab.root.model(&source, drives.as_deref())?;
        Ok(Json(report::model::json(&m)))
    })
    .await
}

/// `POST /api/kinematics` `{"model", "drives"?, "q"?}`: every frame's world pose (4×4, row
/// major) and every joint's axis and origin in world, what the 3D view draws.
pub async fn kinematics(
    State(lab): State<Arc<Lab>>,
    body: Result<Bytes, BytesRejection>,
) -> Result<Json<Value>, ApiError> {
    let (source, drives, q) = {
        let f = body::object(body)?;
        let r = (f.need_str("model")?, f.str("drives")?, f.list("q")?);
        f.finish()?;
        r
    };
    blocking(move || {
        let m = lab.root.model(&source, drives.as_deref())?;
        let q = match q {
            Some(q) if q.len() == m.nv() => q,
            Some(q) => {
                return Err(ApiError::bad(format!(
                    "q: expected {} joint values (one per joint), found {}",
                    m.nv(),
                    q.len()
                )))
            }
            None => m.joints().iter().map(|j| 0.0f64.clamp(j.limits.lower, j.limits.upper)).collect(),
        };
        let mut data = Data::new(&m);
        forward_kinematics(&m, &mut data, &q);
        let matrix = |t: &servolab::spatial::Transform| -> Vec<[f64; 4]> {
            (0..3)
                .map(|r| [t.rot[(r, 0)], t.rot[(r, 1)], t.rot[(r, 2)], t.trans[r]])
                .chain(std::iter::once([0.0, 0.0, 0.0, 1.0]))
                .collect()
        };
        let frames: Vec<Value> = m
            .frames()
            .iter()
            .zip(&data.frame_pose)
            .map(|(f, pose)| {
                json!({
                    "name": f.name,
                    "joint": f.body,
                    "kind": match f.kind { FrameKind::Link => "link", FrameKind::Tool => "tool" },
                    "mass": f.mass,
                    "pose": matrix(pose),
                })
            })
            .collect();
        let joints: Vec<Value> = m
            .joints()
            .iter()
            .zip(&data.body_pose)
            .map(|(j, pose)| {
                // the body frame's z is the joint axis (servolab::dynamics)
                let z = pose.rot.column(2);
                json!({
                    "name": j.name,
                    "axis_world": [z[0], z[1], z[2]],
                    "origin_world": [pose.trans[0], pose.trans[1], pose.trans[2]],
                    "lower": finite(j.limits.lower),
                    "upper": finite(j.limits.upper),
                })
            })
            .collect();
        Ok(Json(json!({
            "q": q,
            "frames": frames,
            "joints": joints,
            "tool_frame": m.frames()[m.default_tool_frame()].name,
        })))
    })
    .await
}

fn finite(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::Null
    }
}

/// The keyword that sets `field` (as Python's `servolab.tune` names it).
fn keyword(field: DesignField) -> String {
    match field {
        DesignField::VoltageLimit => "vmax".into(),
        f => f.name().into(),
    }
}

/// A design error, said with the keyword of the quantity.
fn keyword_error(e: InputError) -> ApiError {
    match e.field {
        Some(DesignField::GearRatio) | None => ApiError::bad(e),
        Some(f) => ApiError::bad(format!("{}: {}", keyword(f), e.message)),
    }
}

/// The [`TuneQuery`] (and model, drives) of a `/api/tune` body; keys as Python's
/// `servolab.tune` keywords.
pub fn tune_query(f: &Fields) -> Result<(TuneQuery, Option<String>, Option<String>), ApiError> {
    let d = TuneQuery::default();
    let query = TuneQuery {
        joint: f.name_or_number("joint")?,
        inertia: f.f64("inertia")?,
        damping: f.f64("damping")?,
        gain: f.f64("gain")?,
        omega: f.f64("omega")?,
        zeta: f.f64("zeta")?,
        kp: f.f64("kp")?,
        kd: f.f64("kd")?,
        ki: f.f64("ki")?,
        ki_margin: f.f64("ki_margin")?.unwrap_or(d.ki_margin),
        step: f.f64("step")?.unwrap_or(d.step),
        vmax: f.f64("vmax")?,
        inertia_at: f.str("inertia_at")?.unwrap_or(d.inertia_at),
        samples: f.usize("samples")?.unwrap_or(d.samples),
        seed: f.usize("seed")?.map_or(d.seed, |s| s as u64),
        derivative: f.str("derivative")?.unwrap_or(d.derivative),
        rule: f.str("rule")?.unwrap_or(d.rule),
        settling_threshold: f.f64("settling_threshold")?.unwrap_or(d.settling_threshold),
        rise_limits: f.list("rise_limits")?.unwrap_or(d.rise_limits),
        move_to: f.list("move_to")?,
        move_from: f.list("move_from")?,
        move_time: f.f64("move_time")?.unwrap_or(d.move_time),
        lqr: f.list("lqr")?,
    };
    Ok((query, f.str("model")?, f.str("drives")?))
}

/// `POST /api/tune`: `servolab tune --json` plus `curves` (the predicted unit-step
/// responses of the PD and PID loops, [`report::tune::step_curves`]) and `server_ms`.
pub async fn tune(State(lab): State<Arc<Lab>>, body: Result<Bytes, BytesRejection>) -> Result<Json<Value>, ApiError> {
    let start = Instant::now();
    let (query, model, drives) = {
        let f = body::object(body)?;
        let r = tune_query(&f)?;
        f.finish()?;
        r
    };
    blocking(move || {
        let model = model.map(|m| lab.root.model(&m, drives.as_deref())).transpose()?;
        let request = query.request(model.as_ref(), &keyword).map_err(keyword_error)?;
        let d = design_joint(&request).map_err(keyword_error)?;
        let mut out = report::tune::json(&d);
        let (t, pd, pid) = report::tune::step_curves(&d.design, CURVE_INTERVALS);
        out["curves"] = json!({ "time": t, "pd": pd, "pid": pid });
        out["server_ms"] = json!(start.elapsed().as_secs_f64() * 1e3);
        Ok(Json(out))
    })
    .await
}

/// `POST /api/ik` `{"model", "drives"?, "target": [3 or 6], "frame"?, "seed"?}`: `servolab ik
/// --json` (a missed target is an answer, `reached` false with its `diagnosis`).
pub async fn ik(State(lab): State<Arc<Lab>>, body: Result<Bytes, BytesRejection>) -> Result<Json<Value>, ApiError> {
    let (source, drives, target, frame, seed) = {
        let f = body::object(body)?;
        let r = (f.need_str("model")?, f.str("drives")?, f.need_list("target")?, f.str("frame")?, f.list("seed")?);
        f.finish()?;
        r
    };
    blocking(move || {
        let m = lab.root.model(&source, drives.as_deref())?;
        let query = IkQuery { target: &target, frame: frame.as_deref(), seed: seed.as_deref() };
        let a = solve_query(&m, &query).map_err(|e| ApiError::bad(format!("{}: {}", e.item, e.message)))?;
        Ok(Json(report::ik::json(&m, &a)))
    })
    .await
}
