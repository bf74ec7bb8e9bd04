//! The simulation endpoints: one run (`/api/run`), the controllers compared
//! (`/api/compare`), a program played back (`/api/playback`) and a program written as
//! `servolab teach` writes it (`/api/program`).

use crate::body::{self, Fields};
use crate::design::blocking;
use crate::error::ApiError;
use crate::Lab;
use axum::body::Bytes;
use axum::extract::rejection::BytesRejection;
use axum::extract::State;
use axum::Json;
use serde_json::{json, Map, Value};
use servolab::program::teach::{Command, Pendant, Timing};
use servolab::program::{parse_program, program_model, Program};
use servolab::report;
use servolab::scenario::{load_scenario_as, parse_scenario_as};
use servolab::sim::{Simulator, Trace};
use servolab::study::{self, compare as cmp, summarize};
use std::sync::Arc;
use std::time::Instant;

/// Points per trace column by default (`max_points`).
pub const DEFAULT_POINTS: usize = 2000;

/// The most points per trace column a request may ask for.
pub const MAX_POINTS: usize = 200_000;

/// `trace`'s columns keyed like trace.csv, each thinned to at most `max` evenly spread
/// samples (the first and last kept; [`study::sweep::thin`]).
pub fn trace_json(trace: &Trace, max: usize) -> Value {
    let idx = study::sweep::thin(trace.time.len(), max);
    let mut m = Map::new();
    for (name, values) in trace.columns() {
        m.insert(name, json!(idx.iter().map(|&i| values[i]).collect::<Vec<f64>>()));
    }
    Value::Object(m)
}

/// `max_points` of a request (default [`DEFAULT_POINTS`], 2 … [`MAX_POINTS`]).
pub fn max_points(f: &Fields) -> Result<usize, ApiError> {
    match f.usize("max_points")? {
        None => Ok(DEFAULT_POINTS),
        Some(n) if (2..=MAX_POINTS).contains(&n) => Ok(n),
        Some(n) => Err(ApiError::bad(format!("max_points: expected a count from 2 to {MAX_POINTS}, found {n}"))),
    }
}

/// `{KEY: value}` (the sweep's keys, `KEY[N]` included) as pairs in the object's order.
pub fn overrides(f: &Fields) -> Result<Vec<(String, f64)>, ApiError> {
    let Some(m) = f.object("overrides")? else { return Ok(Vec::new()) };
    m.iter().map(|(k, v)| Ok((k.clone(), body::number(k, v)?))).collect()
}

/// `POST /api/run` `{"scenario", "overrides"?, "max_points"?}`: `run --json`'s run object,
/// its `warnings`, the `trace` and `server_ms`. A run that diverges is an answer
/// (`completed` false, `failure` set).
pub async fn run(State(lab): State<Arc<Lab>>, body: Result<Bytes, BytesRejection>) -> Result<Json<Value>, ApiError> {
    let start = Instant::now();
    let (scenario, set, max) = {
        let f = body::object(body)?;
        let r = (f.need_str("scenario")?, overrides(&f)?, max_points(&f)?);
        f.finish()?;
        r
    };
    blocking(move || {
        let src = lab.root.scenario_with("scenario", &scenario, &set)?;
        let s = &src.scenario;
        let out = Simulator::new(s).run();
        let rows = summarize(s, &out);
        let mut v = report::run::run_json(&s.name, s, &out, &rows);
        v["warnings"] = json!(study::design_warnings(s));
        v["trace"] = trace_json(&out.trace, max);
        v["server_ms"] = json!(start.elapsed().as_secs_f64() * 1e3);
        Ok(Json(v))
    })
    .await
}

/// `POST /api/compare` `{"scenario", "controllers"?, "speeds"?, "overrides"?, "max_points"?}`:
/// `compare.json` plus `traces` (per controller, the run at speed 1) and `server_ms`.
pub async fn compare(
    State(lab): State<Arc<Lab>>,
    body: Result<Bytes, BytesRejection>,
) -> Result<Json<Value>, ApiError> {
    let start = Instant::now();
    let (scenario, controllers, speeds, set, max) = {
        let f = body::object(body)?;
        let r = (
            f.need_str("scenario")?,
            f.joined("controllers")?.unwrap_or_else(|| cmp::DEFAULT_CONTROLLERS.to_string()),
            f.joined("speeds")?.unwrap_or_else(|| "1".to_string()),
            overrides(&f)?,
            max_points(&f)?,
        );
        f.finish()?;
        r
    };
    blocking(move || {
        let kinds =
            cmp::parse_controllers(&controllers).map_err(|e| ApiError::bad(format!("controllers: {}", e.message)))?;
        let speeds = cmp::parse_speeds(&speeds).map_err(|e| ApiError::bad(format!("speeds: {}", e.message)))?;
        let src = lab.root.scenario_with("scenario", &scenario, &set)?;
        cmp::check_tuned(&src.scenario, &src.scenario.name).map_err(ApiError::bad)?;
        let (text, dir) = (&src.text, &src.base_dir);
        let file = src.file.as_deref().filter(|_| set.is_empty());
        let resolve = |kind| match file {
            // the file as `servolab compare` loads it (its name, errors naming it)
            Some(p) => load_scenario_as(p, kind),
            None => parse_scenario_as(text, dir, kind),
        };
        let c = cmp::compare(&resolve, &kinds, &speeds, None, &lab.stopping)
            .map_err(|e| ApiError::bad(lab.root.relative(&e.to_string())))?;
        let mut v = report::compare::compare_json(&c);
        let mut traces = Map::new();
        for r in c.at_one() {
            if let Ok(t) = &r.outcome {
                traces.insert(r.kind.name().to_string(), trace_json(&t.output.trace, max));
            }
        }
        v["traces"] = Value::Object(traces);
        v["server_ms"] = json!(start.elapsed().as_secs_f64() * 1e3);
        Ok(Json(v))
    })
    .await
}

/// `POST /api/playback` `{"program": TOML text, "scenario"?, "max_points"?}`: `playback.json`
/// plus `points` (`playback --json`), `trace` and `server_ms`. Without a scenario the
/// program's own model is played (PID at ω = 40 rad/s, as `servolab playback`).
pub async fn playback(
    State(lab): State<Arc<Lab>>,
    body: Result<Bytes, BytesRejection>,
) -> Result<Json<Value>, ApiError> {
    let start = Instant::now();
    let (text, scenario, max) = {
        let f = body::object(body)?;
        let r = (f.need_str("program")?, f.str("scenario")?, max_points(&f)?);
        f.finish()?;
        r
    };
    blocking(move || {
        let in_program = |e: servolab::InputError| ApiError::bad(format!("program: {e}"));
        let (setup, prog) = match scenario {
            Some(sc) => {
                let s = lab.root.scenario("scenario", &sc)?.scenario;
                let p = parse_program(&text, &s.model).map_err(in_program)?;
                (s, p)
            }
            None => {
                let (model, drives) = program_model(&text).map_err(in_program)?;
                let m = lab.root.model(&model, drives.as_deref())?;
                let p = parse_program(&text, &m).map_err(in_program)?;
                let s = study::playback::default_setup(&p, m, "program").map_err(in_program)?;
                (s, p)
            }
        };
        let out = study::playback::play(&setup, &prog).map_err(in_program)?;
        let mut v = report::playback::summary_json(&prog, &out);
        v["points"] = Value::Array(report::playback::points_json(&out));
        v["trace"] = trace_json(&out.run.trace, max);
        v["server_ms"] = json!(start.elapsed().as_secs_f64() * 1e3);
        Ok(Json(v))
    })
    .await
}

/// A pendant command's error, said with the request's part.
fn said(what: &str) -> impl Fn(String) -> ApiError + '_ {
    move |m| ApiError::bad(format!("{what}: {m}"))
}

/// `POST /api/program` `{"model", "drives"?, "frame"?, "points": [{"name", "q", "dwell"?,
/// "speed"?, "duration"?}], "motion"?: {"type", "profile", "max_velocity",
/// "max_acceleration", "acceleration_time", "tolerance"}}` → `{"toml"}`: the program as
/// `servolab teach` writes it, built by the same teach pendant (each point's joints set,
/// then recorded with its tool pose).
pub async fn program(
    State(lab): State<Arc<Lab>>,
    body: Result<Bytes, BytesRejection>,
) -> Result<Json<Value>, ApiError> {
    struct P {
        name: String,
        q: Vec<f64>,
        timing: Timing,
    }
    let (source, drives, frame, points, motion) = {
        let f = body::object(body)?;
        let source = f.need_str("model")?;
        let drives = f.str("drives")?;
        let frame = f.str("frame")?;
        let raw = f.array("points")?.unwrap_or_default();
        let mut points = Vec::new();
        for (k, v) in raw.into_iter().enumerate() {
            let Value::Object(m) = v else {
                return Err(ApiError::bad(format!("points[{k}]: expected an object {{\"name\", \"q\"}}")));
            };
            let p = Fields::of(m);
            let key = |s: &str| format!("points[{k}].{s}");
            let name = p.str("name").map_err(|e| ApiError::bad(format!("points[{k}].{e}")))?;
            let q = p.list("q").map_err(|e| ApiError::bad(format!("points[{k}].{e}")))?;
            let dwell = p.f64("dwell").map_err(|e| ApiError::bad(format!("points[{k}].{e}")))?;
            let speed = p.f64("speed").map_err(|e| ApiError::bad(format!("points[{k}].{e}")))?;
            let duration = p.f64("duration").map_err(|e| ApiError::bad(format!("points[{k}].{e}")))?;
            p.finish().map_err(|e| ApiError::bad(format!("points[{k}].{e}")))?;
            let q = q.ok_or_else(|| ApiError::bad(format!("{}: missing (expected a list of numbers)", key("q"))))?;
            let name = name.unwrap_or_else(|| format!("p{}", k + 1));
            points.push(P { name, q, timing: Timing { dwell, speed, duration: duration.map(Some) } });
        }
        let motion = f.object("motion")?;
        f.finish()?;
        (source, drives, frame, points, motion)
    };
    blocking(move || {
        let m = lab.root.model(&source, drives.as_deref())?;
        let frame = match &frame {
            None => m.default_tool_frame(),
            Some(name) => m
                .frame_index(name)
                .ok_or_else(|| ApiError::bad(format!("frame: no frame '{name}' in model '{}'", m.name())))?,
        };
        let mut program = Program::new(source.clone(), &m, frame);
        program.drives = drives.clone();
        let start = points.first().map(|p| p.q.clone());
        if let Some(q) = &start {
            if q.len() != m.nv() {
                return Err(ApiError::bad(format!(
                    "points[0].q: expected {} joint values (one per joint), found {}",
                    m.nv(),
                    q.len()
                )));
            }
        }
        let mut pendant = Pendant::new(&m, program, start.as_deref()).map_err(said("points[0].q"))?;
        if let Some(motion) = motion {
            let f = Fields::of(motion);
            let mut lines = Vec::new();
            if let Some(t) = f.str("type").map_err(|e| ApiError::bad(format!("motion.{e}")))? {
                lines.push(("type", format!("motion {t}")));
            }
            if let Some(p) = f.str("profile").map_err(|e| ApiError::bad(format!("motion.{e}")))? {
                lines.push(("profile", format!("profile {p}")));
            }
            for (key, cmd) in [
                ("max_velocity", "vmax"),
                ("max_acceleration", "amax"),
                ("acceleration_time", "blend"),
                ("tolerance", "tol"),
            ] {
                if let Some(x) = f.f64(key).map_err(|e| ApiError::bad(format!("motion.{e}")))? {
                    lines.push((key, format!("{cmd} {x:?}")));
                }
            }
            f.finish().map_err(|e| ApiError::bad(format!("motion.{e}")))?;
            for (key, line) in lines {
                pendant.execute(&line).map_err(|e| ApiError::bad(format!("motion.{key}: {e}")))?;
            }
        }
        for (k, p) in points.into_iter().enumerate() {
            if p.q.len() != m.nv() {
                return Err(ApiError::bad(format!(
                    "points[{k}].q: expected {} joint values (one per joint), found {}",
                    m.nv(),
                    p.q.len()
                )));
            }
            for (j, x) in p.q.iter().enumerate() {
                let set = Command::SetJoint { joint: (j + 1).to_string(), value: format!("{x:?}") };
                pendant.run(set).map_err(|e| ApiError::bad(format!("points[{k}].q[{j}]: {e}")))?;
            }
            pendant
                .run(Command::Record { name: Some(p.name), timing: p.timing })
                .map_err(|e| ApiError::bad(format!("points[{k}]: {e}")))?;
        }
        Ok(Json(json!({ "toml": pendant.program().to_toml() })))
    })
    .await
}
