//! Teach-and-playback programs: named joint configurations recorded on a robot, the motion
//! between them, and their timing — the file `servolab teach` writes and `servolab playback`
//! runs.
//!
//! # Format
//!
//! ```toml
//! model = "builtin:puma560"     # the robot it was taught on: builtin:NAME, or a path relative to this file
//! drives = "drives.toml"        # optional drives file, relative to this file
//! frame = "link6"               # optional: the tool frame of the recorded poses (default: the model's tool frame)
//! joints = ["joint1", "joint2", "joint3", "joint4", "joint5", "joint6"]  # the order of every point's q
//!
//! [motion]
//! type = "ptp"                  # "ptp": stop at every point | "via": one blended path through the points
//! profile = "quintic"           # ptp: "cubic" | "quintic" | "lspb"
//! max_velocity = 1.0            # [rad/s or m/s] > 0, number or one per joint (in `joints` order)
//! max_acceleration = 4.0        # [rad/s² or m/s²] > 0, number or one per joint (ptp)
//! acceleration_time = 0.2       # [s] > 0: the blend time at each via point (via)
//! tolerance = 0.001             # [rad or m] > 0: a point is reached when every joint is this close at its check
//!
//! [[points]]
//! name = "home"                 # optional; default "p1", "p2", … (names must be unique)
//! q = [0.0, 0.785, -3.14, 0.0, 0.785, 0.0]   # one value per joint, in `joints` order, within the limits
//! tool = [0.4, 0.1, 0.3, 0.0, 3.14, 0.0]     # optional: the tool pose when recorded, x y z [m] roll pitch yaw [rad]
//! dwell = 0.5                   # [s] ≥ 0: how long to stay after arriving (ptp, and the last point of via)
//! speed = 1.0                   # (0, 1]: the move into this point at this fraction of the speed limits
//! duration = 1.5                # [s] > 0: the move into this point takes this long (instead of the limits; ptp)
//! ```
//!
//! The program starts at its first point, at rest; the first point takes no `speed` or
//! `duration`. Joints may be listed in any order; every movable joint of the model must be
//! listed once. Unknown keys, wrong types, unknown joints, wrong counts and angles beyond the
//! limits are errors naming the point, the key and the line.
//!
//! # Timing ([`Program::schedule`])
//!
//! - **ptp**: each move is a [`PointToPoint`] of `profile`, the shortest within
//!   `speed · max_velocity` and `speed² · max_acceleration` (the same path, slowed down in
//!   time), or `duration` long. Point k is *planned* to arrive when its move ends; it is
//!   *checked* when its dwell ends (the moment the next move starts, or the end of the run).
//! - **via**: one [`ViaPath`] from the first point through the others, segment times from
//!   `max_velocity` (scaled by each point's `speed`), blends of `acceleration_time`; an
//!   interior point is passed (near, not through) at its knot time, which is its planned
//!   arrival and its check. Only the first and last points may dwell.

pub mod pendant;
mod raw;
pub(crate) mod write;

/// The teach pendant under its earlier path: [`pendant`], re-exported.
pub mod teach {
    pub use super::pendant::*;
}

use crate::error::{Error, InputError};
use crate::model::toml_span::toml_error;
use crate::model::{JointKind, Model};
use crate::trajectory::{PointToPoint, Profile, Sequence, Trajectory, ViaPath, ViaTiming};
use std::path::Path;
use toml::Spanned;

/// Defaults of the program file.
pub const DEFAULT_MAX_VELOCITY: f64 = 1.0;
/// Default `max_acceleration` [rad/s²].
pub const DEFAULT_MAX_ACCELERATION: f64 = 4.0;
/// Default `acceleration_time` [s].
pub const DEFAULT_ACCELERATION_TIME: f64 = 0.2;
/// Default `tolerance` [rad].
pub const DEFAULT_TOLERANCE: f64 = 1e-3;

/// How the robot moves between the points.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MotionKind {
    /// Point-to-point: stop at every point.
    PointToPoint,
    /// One blended path through the points.
    Via,
}

impl MotionKind {
    /// `"ptp"` or `"via"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::PointToPoint => "ptp",
            Self::Via => "via",
        }
    }
}

/// The `[motion]` table.
#[derive(Clone, Debug, PartialEq)]
pub struct Motion {
    /// ptp or via.
    pub kind: MotionKind,
    /// The point-to-point profile (cubic, quintic or LSPB).
    pub profile: Profile,
    /// Per joint, model order [rad/s or m/s].
    pub max_velocity: Vec<f64>,
    /// Per joint, model order [rad/s² or m/s²].
    pub max_acceleration: Vec<f64>,
    /// Via blend time [s].
    pub acceleration_time: f64,
    /// Joint tolerance of "reached" [rad or m].
    pub tolerance: f64,
}

impl Motion {
    /// The defaults for `n` joints: ptp, quintic, 1 rad/s, 4 rad/s², 0.2 s, 1e-3 rad.
    pub fn defaults(n: usize) -> Self {
        Self {
            kind: MotionKind::PointToPoint,
            profile: Profile::Quintic,
            max_velocity: vec![DEFAULT_MAX_VELOCITY; n],
            max_acceleration: vec![DEFAULT_MAX_ACCELERATION; n],
            acceleration_time: DEFAULT_ACCELERATION_TIME,
            tolerance: DEFAULT_TOLERANCE,
        }
    }
}

/// One recorded point.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// Unique name.
    pub name: String,
    /// Joint positions, model order [rad or m].
    pub q: Vec<f64>,
    /// The tool pose when recorded: x, y, z [m], roll, pitch, yaw [rad] (for the record).
    pub tool: Option<[f64; 6]>,
    /// Time to stay after arriving [s].
    pub dwell: f64,
    /// Fraction of the speed limits for the move into this point, (0, 1].
    pub speed: f64,
    /// Given duration of the move into this point [s].
    pub duration: Option<f64>,
    /// 1-based line of its `[[points]]` header, when parsed from a file.
    pub line: Option<usize>,
}

impl Point {
    /// A point at `q` with no dwell, full speed, named `name`.
    pub fn new(name: impl Into<String>, q: Vec<f64>) -> Self {
        Self { name: name.into(), q, tool: None, dwell: 0.0, speed: 1.0, duration: None, line: None }
    }
}

/// A program, resolved against a model: every `q` in the model's joint order.
#[derive(Clone, Debug, PartialEq)]
pub struct Program {
    /// The `model` key as written (builtin:NAME or a path relative to the program file).
    pub model: String,
    /// The `drives` key as written, if any.
    pub drives: Option<String>,
    /// The tool frame of the recorded poses.
    pub frame: String,
    /// The model's joint names, in model order (the order of every `q`).
    pub joints: Vec<String>,
    /// The motion between the points.
    pub motion: Motion,
    /// The points, in order.
    pub points: Vec<Point>,
}

/// The timing of a program: its reference and when each point is due.
#[derive(Clone, Debug, PartialEq)]
pub struct Schedule {
    /// The joint reference, from the first point at t = 0 to the last.
    pub trajectory: Trajectory,
    /// Per point: when the reference arrives there (ptp: its move ends; via: its knot) [s].
    pub arrivals: Vec<f64>,
    /// Per point: when it is checked — the end of its dwell [s].
    pub checks: Vec<f64>,
    /// Per point: when the move into it starts (0 for the first point) [s].
    pub departures: Vec<f64>,
    /// When the program ends: the last point's check [s].
    pub end: f64,
}

impl Program {
    /// An empty program for `model` (default motion), taught with tool frame `frame`.
    pub fn new(model_spec: impl Into<String>, model: &Model, frame: usize) -> Self {
        Self {
            model: model_spec.into(),
            drives: None,
            frame: model.frames()[frame].name.clone(),
            joints: model.joints().iter().map(|j| j.name.clone()).collect(),
            motion: Motion::defaults(model.nv()),
            points: Vec::new(),
        }
    }

    /// The first unused default name: "p1", "p2", ….
    pub fn next_name(&self) -> String {
        // one pass marking the numbers of the names "pK" (K ≤ n + 1: the smallest free one is among
        // them): O(n) per call, where comparing each candidate with every name was O(n²)
        let n = self.points.len();
        let mut used = vec![false; n + 2];
        for p in &self.points {
            let k = p.name.strip_prefix('p').filter(|d| !d.starts_with('0') && d.bytes().all(|b| b.is_ascii_digit()));
            if let Some(k) = k.and_then(|d| d.parse::<usize>().ok()).filter(|&k| k <= n + 1) {
                used[k] = true;
            }
        }
        let k = (1..=n + 1).find(|&k| !used[k]).unwrap_or(n + 1);
        format!("p{k}")
    }

    /// The reference and the timing of every point (see the module docs).
    ///
    /// Errors name the point: a move that cannot be built (e.g. a via segment shorter than
    /// the acceleration time), or an empty program.
    pub fn schedule(&self) -> Result<Schedule, InputError> {
        let Some(first) = self.points.first() else {
            return Err(InputError::new("points", "expected at least one [[points]] entry, found none"));
        };
        let n = first.q.len();
        let at = |k: usize, key: &str, msg: String| {
            let p = &self.points[k];
            let e = InputError::new(format!("points[{k}] ('{}'){key}", p.name), msg);
            match p.line {
                Some(l) => e.at_line(l),
                None => e,
            }
        };
        let m = &self.motion;
        let count = self.points.len();
        match m.kind {
            MotionKind::PointToPoint => {
                let mut arrivals = vec![0.0];
                let mut departures = vec![0.0];
                let mut checks = vec![first.dwell];
                let hold = PointToPoint::new(Profile::Step, &first.q, &first.q, 0.0).map_err(|e| at(0, ".q", e.0))?;
                let mut seq = Sequence::new(0.0, hold.into()).map_err(|e| at(0, "", e.0))?;
                for k in 1..count {
                    let (a, b) = (&self.points[k - 1], &self.points[k]);
                    let mv = match b.duration {
                        Some(d) => match m.profile {
                            Profile::Lspb => PointToPoint::lspb(&a.q, &b.q, d, d / 3.0),
                            p => PointToPoint::new(p, &a.q, &b.q, d),
                        }
                        .map_err(|e| at(k, ".duration", e.0))?,
                        None => {
                            let v: Vec<f64> = m.max_velocity.iter().map(|v| v * b.speed).collect();
                            let acc: Vec<f64> = m.max_acceleration.iter().map(|x| x * b.speed * b.speed).collect();
                            PointToPoint::with_limits(m.profile, &a.q, &b.q, &v, Some(&acc))
                                .map_err(|e| at(k, "", e.0))?
                        }
                    };
                    let start = checks[k - 1];
                    let len = mv.duration();
                    seq.push(a.dwell, mv.into()).map_err(|e| at(k, "", e.0))?;
                    departures.push(start);
                    arrivals.push(start + len);
                    checks.push(start + len + b.dwell);
                }
                let end = *checks.last().unwrap_or(&0.0);
                Ok(Schedule { trajectory: seq.into(), arrivals, checks, departures, end })
            }
            MotionKind::Via => {
                if count < 2 {
                    let hold =
                        PointToPoint::new(Profile::Step, &first.q, &first.q, 0.0).map_err(|e| at(0, ".q", e.0))?;
                    return Ok(Schedule {
                        trajectory: hold.into(),
                        arrivals: vec![0.0],
                        checks: vec![first.dwell],
                        departures: vec![0.0],
                        end: first.dwell,
                    });
                }
                let points: Vec<Vec<f64>> = self.points[1..].iter().map(|p| p.q.clone()).collect();
                // segment j's time from the limits scaled by its point's speed (ViaTiming per segment)
                let times: Vec<f64> = self.points[1..]
                    .iter()
                    .zip(&self.points[..count - 1])
                    .map(|(b, a)| {
                        let t =
                            (0..n).map(|i| (b.q[i] - a.q[i]).abs() / (m.max_velocity[i] * b.speed)).fold(0.0, f64::max);
                        t.max(m.acceleration_time)
                    })
                    .collect();
                let path = ViaPath::new(&first.q, &points, &ViaTiming::SegmentTimes(times), m.acceleration_time)
                    .map_err(|e| InputError::new("motion", e.0))?;
                let start = first.dwell;
                let mut arrivals = vec![0.0];
                let mut departures = vec![0.0];
                arrivals.extend(path.knot_times().iter().map(|t| t + start));
                *arrivals.last_mut().unwrap_or(&mut 0.0) = start + path.duration();
                departures.resize(count, start);
                let mut checks = arrivals.clone();
                checks[0] = start;
                let last = self.points[count - 1].dwell;
                checks[count - 1] += last;
                let end = checks[count - 1];
                let seq = Sequence::new(start, path.into()).map_err(|e| InputError::new("motion", e.0))?;
                Ok(Schedule { trajectory: seq.into(), arrivals, checks, departures, end })
            }
        }
    }
}

/// The `model = "…"` of a program text (for loading the robot it names).
pub fn program_model(text: &str) -> Result<(String, Option<String>), InputError> {
    let raw: raw::RawProgram = toml::from_str(text).map_err(|e| raw::plain(toml_error(text, &e, &["points"])))?;
    let Some(m) = raw.model else {
        return Err(
            InputError::new("model", "expected model = \"builtin:NAME\" or a model file path, found none").at_line(1)
        );
    };
    Ok((m.into_inner(), raw.drives.map(Spanned::into_inner)))
}

/// Reads a program from TOML text against `model` (the robot it will run on).
pub fn parse_program(text: &str, model: &Model) -> Result<Program, InputError> {
    let raw: raw::RawProgram = toml::from_str(text).map_err(|e| raw::plain(toml_error(text, &e, &["points"])))?;
    raw::resolve(raw, text, model)
}

/// Reads the program at `path`. With `model` = `None` it loads the model the program names
/// (paths relative to the program file) and returns it.
pub fn load_program(path: &Path, model: Option<&Model>) -> Result<(Program, Model), Error> {
    let text = crate::error::read_text(path)?;
    let base = path.parent().unwrap_or(Path::new("."));
    let model = match model {
        Some(m) => m.clone(),
        None => {
            let (spec, drives) = program_model(&text).map_err(|e| Error::Input(e.in_file(path)))?;
            let spec = if spec.starts_with("builtin:") { spec } else { base.join(spec).to_string_lossy().into_owned() };
            let opts = crate::model::LoadOptions { drives: drives.map(|d| base.join(d)), ..Default::default() };
            crate::model::load(&spec, &opts).map_err(|e| match e {
                Error::Input(e) if e.file.is_none() => {
                    let line = e.line;
                    let mut e = InputError::new("model", format!("{}: {}", e.item, e.message)).in_file(path);
                    e.line = line;
                    Error::Input(e)
                }
                other => other,
            })?
        }
    };
    let program = parse_program(&text, &model).map_err(|e| Error::Input(e.in_file(path)))?;
    Ok((program, model))
}

/// Checks `q` (model order) against the joint limits; the error is the first offending
/// joint's index and a message naming it.
pub(crate) fn check_limits(model: &Model, q: &[f64]) -> Result<(), (usize, String)> {
    for (i, (j, &x)) in model.joints().iter().zip(q).enumerate() {
        let l = &j.limits;
        if !x.is_finite() {
            return Err((i, format!("joint '{}': expected a finite number, found {x}", j.name)));
        }
        if x < l.lower || x > l.upper {
            let u = if j.kind == JointKind::Revolute { "rad" } else { "m" };
            return Err((
                i,
                format!(
                    "joint '{}': expected a value within its limits [{}, {}] {u}, found {x} {u}",
                    j.name, l.lower, l.upper
                ),
            ));
        }
    }
    Ok(())
}
