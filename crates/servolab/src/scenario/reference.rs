//! `[reference]`: a step, a point-to-point move (cubic, quintic, LSPB) to a joint or
//! Cartesian target (solved by IK), or a via path; the trajectory the simulator samples.

use super::check::{
    choice, misplaced_key, non_negative, or_list, per_joint, positive, table_line, vec3, within_limits, Ctx,
};
use super::defaults::DEFAULTS;
use super::payload::frame_index;
use super::raw::PerJoint;
use super::{raw, IkReport, ReferenceKind, ReferenceSettings};
use crate::error::InputError;
use crate::ik::{explain_miss, solve_ik, IkOptions, IkTarget};
use crate::model::Model;
use crate::sim::setup::kind_at;
use crate::spatial::{rot_rpy, Vec3};
use crate::trajectory::{PointToPoint, Profile, Sequence, Trajectory, TrajectoryError, ViaPath, ViaTiming};
use crate::Data;
use toml::Spanned;

/// The `[reference]` keys that apply to some types only: the key, the types it applies to
/// (as written in the error) and what it is for.
pub(super) const TYPE_KEYS: &[(&str, &[ReferenceKind], &str)] = &[
    ("at", &[ReferenceKind::Step { at: 0.0 }], "the time of the step; the other types start moving at t = 0"),
    (
        "duration",
        &[ReferenceKind::Cubic, ReferenceKind::Quintic, ReferenceKind::Lspb],
        "the move time; a step's time is `at`, a via path is timed by max_velocity or segment_times",
    ),
    (
        "max_velocity",
        &[ReferenceKind::Cubic, ReferenceKind::Quintic, ReferenceKind::Lspb, ReferenceKind::Via],
        "the joint speed limits that set the move time; a step is a jump",
    ),
    (
        "max_acceleration",
        &[ReferenceKind::Cubic, ReferenceKind::Quintic, ReferenceKind::Lspb],
        "with max_velocity, the acceleration limits of the shortest move; a via path's blends take \
         acceleration_time",
    ),
    ("blend", &[ReferenceKind::Lspb], "the blend time of a trapezoidal move of a given duration"),
    ("points", &[ReferenceKind::Via], "the via points of a path; the other types go straight to target"),
    ("segment_times", &[ReferenceKind::Via], "the time of each segment of a via path"),
    ("acceleration_time", &[ReferenceKind::Via], "the blend time around each via point"),
];

/// `"a"`, `"a" or "b"`, `"a", "b" or "c"`.
pub(super) fn type_list(kinds: &[ReferenceKind]) -> String {
    or_list(kinds.iter().map(|k| k.name()))
}

/// How a point-to-point move is timed.
pub(super) enum MoveTiming {
    /// The duration T [s] and, for LSPB, the blend time [s].
    Duration(f64, Option<f64>),
    /// Per-joint limits: velocity, and acceleration when given.
    Limits(Vec<f64>, Option<Vec<f64>>),
}

pub(super) fn reference(
    cx: &Ctx,
    model: &Model,
    raw: Option<&raw::RawReference>,
    start: &[f64],
) -> Result<ReferenceSettings, InputError> {
    let n = model.nv();
    let Some(r) = raw else {
        return Err(InputError::new(
            "reference",
            "expected a [reference] table with target = [...] (one per joint) or a [reference.cartesian] table, \
             found none",
        )
        .at_line(1));
    };
    let kind = match &r.kind {
        Some(v) => choice(
            cx,
            "reference.type",
            v,
            &[
                ("step", ReferenceKind::Step { at: 0.0 }),
                ("cubic", ReferenceKind::Cubic),
                ("quintic", ReferenceKind::Quintic),
                ("lspb", ReferenceKind::Lspb),
                ("trapezoidal", ReferenceKind::Lspb),
                ("via", ReferenceKind::Via),
            ],
        )?,
        None => DEFAULTS.reference,
    };
    let type_of = |k: ReferenceKind| std::mem::discriminant(&k);

    // keys of another type: the first one written is the error (spans in TYPE_KEYS's order)
    let spans = [
        r.at.as_ref().map(Spanned::span),
        r.duration.as_ref().map(Spanned::span),
        r.max_velocity.as_ref().map(Spanned::span),
        r.max_acceleration.as_ref().map(Spanned::span),
        r.blend.as_ref().map(Spanned::span),
        r.points.as_ref().map(Spanned::span),
        r.segment_times.as_ref().map(Spanned::span),
        r.acceleration_time.as_ref().map(Spanned::span),
    ];
    let applies = |kinds: &[ReferenceKind]| kinds.iter().any(|k| type_of(*k) == type_of(kind));
    misplaced_key(cx, "reference", TYPE_KEYS, &spans, applies, type_list, kind.name())?;

    let profile = match kind {
        ReferenceKind::Step { .. } => Profile::Step,
        ReferenceKind::Cubic => Profile::Cubic,
        ReferenceKind::Quintic => Profile::Quintic,
        ReferenceKind::Lspb => Profile::Lspb,
        // (no file names a program)
        ReferenceKind::Via | ReferenceKind::Program => return via(cx, model, r, start),
    };

    // the move's timing (before the target: an IK solve takes longer than these checks)
    let timing = match profile {
        Profile::Step => None,
        _ => Some(move_timing(cx, r, kind, n)?),
    };
    let kind = match kind {
        ReferenceKind::Step { .. } => ReferenceKind::Step {
            at: match &r.at {
                Some(v) => non_negative(cx, "reference.at", " [s]", v)?,
                None => kind_at(DEFAULTS.reference),
            },
        },
        other => other,
    };

    let (target, ik) = match (&r.target, &r.cartesian) {
        (Some(t), Some(_)) => {
            return Err(cx.at(
                "reference.target",
                format!(
                "expected either target = [...] or a [reference.cartesian] table, found both (the table at line {})",
                table_line(cx.text, "reference.cartesian")
            ),
                t,
            ))
        }
        (None, None) => {
            return Err(cx.at_table(
                "reference.target",
                "expected target = [...] (one per joint) or a [reference.cartesian] table, found neither",
                "reference",
            ))
        }
        (Some(t), None) => {
            let q = per_joint(cx, "reference.target", t, n)?;
            within_limits(cx, "reference.target", model, &q, Some(t))?;
            (q, None)
        }
        (None, Some(c)) => {
            let (q, report) = cartesian(cx, model, c, start)?;
            (q, Some(report))
        }
    };

    let built = match timing {
        // a step: the jump (duration 0) as the one piece of a sequence starting at `at`
        None => PointToPoint::new(Profile::Step, start, &target, 0.0)
            .and_then(|m| Sequence::new(kind_at(kind), m.into()))
            .map(Trajectory::from),
        Some(MoveTiming::Duration(t, Some(blend))) => {
            PointToPoint::lspb(start, &target, t, blend).map(Trajectory::from)
        }
        Some(MoveTiming::Duration(t, None)) => PointToPoint::new(profile, start, &target, t).map(Trajectory::from),
        Some(MoveTiming::Limits(v, a)) => {
            PointToPoint::with_limits(profile, start, &target, &v, a.as_deref()).map(Trajectory::from)
        }
    };
    let trajectory = built.map_err(|e| trajectory_error(cx, r, e))?;
    Ok(ReferenceSettings { kind, start: start.to_vec(), target, trajectory, ik })
}

/// A per-joint limit (`reference.max_velocity`, `reference.max_acceleration`): `n` values > 0.
pub(super) fn per_joint_limit(
    cx: &Ctx,
    key: &str,
    unit: &str,
    v: &Spanned<PerJoint>,
    n: usize,
) -> Result<Vec<f64>, InputError> {
    let xs = per_joint(cx, key, v, n)?;
    match xs.iter().enumerate().find(|(_, x)| **x <= 0.0) {
        Some((k, x)) => Err(cx.at(key, format!("expected values > 0 {unit}, found {x} for joint {}", k + 1), v)),
        None => Ok(xs),
    }
}

/// The timing of a cubic, quintic or LSPB move: duration (and blend), or the limits.
pub(super) fn move_timing(
    cx: &Ctx,
    r: &raw::RawReference,
    kind: ReferenceKind,
    n: usize,
) -> Result<MoveTiming, InputError> {
    let name = kind.name();
    match (&r.duration, &r.max_velocity) {
        (Some(d), Some(v)) => Err(cx.at(
            "reference.duration",
            format!(
                "expected either duration (the move time) or max_velocity (the shortest move within the limits), \
                 found both (max_velocity at line {})",
                cx.src.line_of(v.span().start)
            ),
            d,
        )),
        (None, None) => Err(cx.at_table(
            "reference.duration",
            format!(
                "expected duration = … [s] > 0 or max_velocity = … [rad/s or m/s] > 0 for type = \"{name}\", \
                 found neither"
            ),
            "reference",
        )),
        (Some(d), None) => {
            if let Some(a) = &r.max_acceleration {
                return Err(cx.at(
                    "reference.max_acceleration",
                    "max_acceleration applies with max_velocity only (the shortest move within the limits); \
                     with duration the move time is given",
                    a,
                ));
            }
            let t = positive(cx, "reference.duration", " [s]", d)?;
            let blend = match &r.blend {
                Some(b) => {
                    let x = *b.get_ref();
                    if !(x.is_finite() && x > 0.0 && x <= t / 2.0) {
                        return Err(cx.at(
                            "reference.blend",
                            format!("expected 0 < blend ≤ duration/2 = {} s, found {x} s", t / 2.0),
                            b,
                        ));
                    }
                    Some(x)
                }
                None if kind == ReferenceKind::Lspb => Some(t * DEFAULTS.blend_fraction),
                None => None,
            };
            Ok(MoveTiming::Duration(t, blend))
        }
        (None, Some(v)) => {
            if let Some(b) = &r.blend {
                return Err(cx.at(
                    "reference.blend",
                    "blend applies with duration only; with max_velocity and max_acceleration the limits set the \
                     blend time",
                    b,
                ));
            }
            let vmax = per_joint_limit(cx, "reference.max_velocity", "[rad/s or m/s]", v, n)?;
            let amax = match &r.max_acceleration {
                Some(a) => Some(per_joint_limit(cx, "reference.max_acceleration", "[rad/s² or m/s²]", a, n)?),
                None if kind == ReferenceKind::Lspb => {
                    return Err(cx.at(
                        "reference.max_acceleration",
                        "expected max_acceleration = … [rad/s² or m/s²] > 0 with max_velocity for type = \"lspb\" \
                         (a trapezoid needs both limits), found none",
                        v,
                    ))
                }
                None => None,
            };
            Ok(MoveTiming::Limits(vmax, amax))
        }
    }
}

/// A via path: `points` from `start`, timed by `max_velocity` or `segment_times`.
pub(super) fn via(
    cx: &Ctx,
    model: &Model,
    r: &raw::RawReference,
    start: &[f64],
) -> Result<ReferenceSettings, InputError> {
    let n = model.nv();
    if let Some(t) = &r.target {
        return Err(cx.at(
            "reference.target",
            "target does not apply to type = \"via\": the last of points is the target",
            t,
        ));
    }
    if r.cartesian.is_some() {
        let table = "reference.cartesian";
        return Err(cx.at_table(
            table,
            "[reference.cartesian] does not apply to type = \"via\": the via points are joint angles \
             (points = [[...], ...], one value per joint)",
            table,
        ));
    }
    let Some(points_v) = &r.points else {
        return Err(cx.at_table(
            "reference.points",
            "expected points = [[...], ...] for type = \"via\" (the via points after initial.q, one value per \
             joint each), found none",
            "reference",
        ));
    };
    if points_v.get_ref().is_empty() {
        return Err(cx.at("reference.points", "expected at least one via point, found an empty list", points_v));
    }
    let mut points = Vec::with_capacity(points_v.get_ref().len());
    for (j, p) in points_v.get_ref().iter().enumerate() {
        let key = format!("reference.points[{j}]");
        let q = per_joint(cx, &key, p, n)?;
        within_limits(cx, &key, model, &q, Some(p))?;
        points.push(q);
    }
    let acceleration_time = match &r.acceleration_time {
        Some(v) => positive(cx, "reference.acceleration_time", " [s]", v)?,
        None => DEFAULTS.acceleration_time,
    };
    let timing = match (&r.max_velocity, &r.segment_times) {
        (Some(v), Some(t)) => {
            return Err(cx.at(
                "reference.max_velocity",
                format!(
                    "expected either max_velocity (segment times from the slowest joint) or segment_times, found \
                     both (segment_times at line {})",
                    cx.src.line_of(t.span().start)
                ),
                v,
            ))
        }
        (None, None) => {
            return Err(cx.at_table(
                "reference.max_velocity",
                "expected max_velocity = … [rad/s or m/s] > 0 or segment_times = [...] [s] for type = \"via\", \
                 found neither",
                "reference",
            ))
        }
        (Some(v), None) => {
            ViaTiming::MaxVelocity(per_joint_limit(cx, "reference.max_velocity", "[rad/s or m/s]", v, n)?)
        }
        (None, Some(t)) => {
            let times = t.get_ref();
            if times.len() != points.len() {
                return Err(cx.at(
                    "reference.segment_times",
                    format!("expected {} values (one per via point), found a list of {}", points.len(), times.len()),
                    t,
                ));
            }
            if let Some((j, x)) = times.iter().enumerate().find(|(_, x)| !(x.is_finite() && **x >= acceleration_time)) {
                return Err(cx.at(
                    "reference.segment_times",
                    format!(
                        "expected times ≥ acceleration_time = {acceleration_time} s (finite), found {x} s for \
                         segment {} (to points[{j}])",
                        j + 1
                    ),
                    t,
                ));
            }
            ViaTiming::SegmentTimes(times.clone())
        }
    };
    let path = ViaPath::new(start, &points, &timing, acceleration_time).map_err(|e| trajectory_error(cx, r, e))?;
    let target = points.last().cloned().unwrap_or_else(|| start.to_vec());
    Ok(ReferenceSettings { kind: ReferenceKind::Via, start: start.to_vec(), target, trajectory: path.into(), ik: None })
}

/// A trajectory constructor's error, about the `[reference]` key its message names
/// (`max_velocity[2]: …` → `reference.max_velocity`, `points[1]…` → `reference.points[1]`), at
/// that key's line (the table's when the key is not written).
pub(super) fn trajectory_error(cx: &Ctx, r: &raw::RawReference, e: TrajectoryError) -> InputError {
    let msg = e.0;
    let name: String = msg.chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect();
    let index: Option<usize> =
        msg[name.len()..].strip_prefix('[').and_then(|rest| rest.split(']').next()).and_then(|i| i.parse().ok());
    let (key, span) = match name.as_str() {
        "duration" => (name, r.duration.as_ref().map(Spanned::span)),
        "blend" => (name, r.blend.as_ref().map(Spanned::span)),
        "max_velocity" => (name, r.max_velocity.as_ref().map(Spanned::span)),
        "max_acceleration" => (name, r.max_acceleration.as_ref().map(Spanned::span)),
        "segment_times" => (name, r.segment_times.as_ref().map(Spanned::span)),
        "acceleration_time" => (name, r.acceleration_time.as_ref().map(Spanned::span)),
        "q1" => ("target".to_string(), r.target.as_ref().map(Spanned::span)),
        "points" => match (index, &r.points) {
            (Some(j), Some(p)) if j < p.get_ref().len() => (format!("points[{j}]"), Some(p.get_ref()[j].span())),
            (_, p) => (name, p.as_ref().map(Spanned::span)),
        },
        // q0 is initial.q, checked before: anything else is about the table
        _ => return cx.at_table("reference", msg, "reference"),
    };
    let key = format!("reference.{key}");
    match span {
        Some(s) => cx.src.err_at(&key, msg, s),
        None => cx.at_table(&key, msg, "reference"),
    }
}

pub(super) fn cartesian(
    cx: &Ctx,
    model: &Model,
    c: &raw::RawCartesian,
    start: &[f64],
) -> Result<(Vec<f64>, IkReport), InputError> {
    let table = "reference.cartesian";
    let Some(pos) = &c.position else {
        return Err(cx.at_table(
            "reference.cartesian.position",
            "expected position = [x, y, z] [m] in [reference.cartesian], found none",
            table,
        ));
    };
    let position = Vec3::from(vec3(cx, "reference.cartesian.position", pos)?);
    let orientation = match &c.rpy {
        Some(v) => {
            let [r, p, y] = vec3(cx, "reference.cartesian.rpy", v)?;
            Some(rot_rpy(r, p, y))
        }
        None => None,
    };
    let frame = frame_index(cx, model, "reference.cartesian.frame", c.frame.as_ref(), table)?;
    let mut data = Data::new(model);
    let target = IkTarget { position, orientation };
    let sol = solve_ik(model, &mut data, frame, &target, start, &IkOptions::default())
        .map_err(|e| cx.at_table(table, format!("{}: {}", e.item, e.message), table))?;
    let frame_name = model.frames()[frame].name.clone();
    if !sol.reached {
        let why = explain_miss(model, &mut data, frame, &target, &sol, &IkOptions::default())
            .map_or_else(|e| format!("{}: {}", e.item, e.message), |m| m.to_string());
        return Err(cx.at_table(table, format!("the target cannot be reached: {why}"), table));
    }
    let report = IkReport {
        frame: frame_name,
        position_error: sol.position_error,
        orientation_error: sol.orientation_error,
        iterations: sol.iterations,
    };
    Ok((sol.q, report))
}
