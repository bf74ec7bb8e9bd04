//! The program file as written, and its resolution against a model.

use super::{check_limits, Motion, MotionKind, Point, Program};
use crate::error::InputError;
use crate::model::toml_span::Source;
use crate::model::Model;
use crate::trajectory::Profile;
use serde::Deserialize;
use toml::Spanned;

type S<T> = Option<Spanned<T>>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawProgram {
    pub model: S<String>,
    pub drives: S<String>,
    pub frame: S<String>,
    pub joints: S<Vec<Spanned<String>>>,
    pub motion: Option<RawMotion>,
    pub points: Option<Vec<RawPoint>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawMotion {
    #[serde(rename = "type")]
    pub kind: S<String>,
    pub profile: S<String>,
    pub max_velocity: S<PerJoint>,
    pub max_acceleration: S<PerJoint>,
    pub acceleration_time: S<f64>,
    pub tolerance: S<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawPoint {
    pub name: S<String>,
    pub q: S<Vec<f64>>,
    pub tool: S<Vec<f64>>,
    pub dwell: S<f64>,
    pub speed: S<f64>,
    pub duration: S<f64>,
}

#[derive(Deserialize)]
#[serde(untagged)]
pub(super) enum PerJoint {
    All(f64),
    Each(Vec<f64>),
}

/// toml's and serde's wording in plain words, on one line (a per-joint value that is
/// neither a number nor a list said so).
pub(super) fn plain(e: InputError) -> InputError {
    let mut e = crate::model::toml_span::plain(e);
    e.message = e
        .message
        .replace("data did not match any variant of untagged enum PerJoint", "expected a number or a list of numbers");
    e
}

/// 1-based lines of the `[[points]]` headers, in order.
fn header_lines(text: &str) -> Vec<usize> {
    text.lines()
        .enumerate()
        .filter(|(_, l)| {
            let t = l.trim_start();
            t.strip_prefix("[[").and_then(|r| r.split("]]").next()).is_some_and(|h| h.trim() == "points")
        })
        .map(|(i, _)| i + 1)
        .collect()
}

struct Cx<'a> {
    src: Source<'a>,
}

impl Cx<'_> {
    fn at<T>(&self, key: &str, msg: impl Into<String>, v: &Spanned<T>) -> InputError {
        self.src.err_at(key, msg, v.span())
    }
}

fn positive(cx: &Cx, key: &str, v: &Spanned<f64>) -> Result<f64, InputError> {
    let x = *v.get_ref();
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(cx.at(key, format!("expected a finite number > 0, found {x}"), v))
    }
}

/// A per-joint limit in `joints` order, returned in model order.
fn per_joint(cx: &Cx, key: &str, v: &Spanned<PerJoint>, order: &[usize]) -> Result<Vec<f64>, InputError> {
    let n = order.len();
    let given = match v.get_ref() {
        PerJoint::All(x) => vec![*x; n],
        PerJoint::Each(xs) if xs.len() == n => xs.clone(),
        PerJoint::Each(xs) => {
            return Err(cx.at(key, format!("expected {n} values (one per joint) or one number, found {}", xs.len()), v))
        }
    };
    if let Some((k, x)) = given.iter().enumerate().find(|(_, x)| !(x.is_finite() && **x > 0.0)) {
        return Err(cx.at(&format!("{key}[{k}]"), format!("expected a finite number > 0, found {x}"), v));
    }
    let mut out = vec![0.0; n];
    for (k, &i) in order.iter().enumerate() {
        out[i] = given[k];
    }
    Ok(out)
}

/// Resolves the raw file against `model` (see the module docs for the rules).
pub(super) fn resolve(raw: RawProgram, text: &str, model: &Model) -> Result<Program, InputError> {
    let cx = Cx { src: Source::new(text) };
    let n = model.nv();
    let Some(spec) = &raw.model else {
        return Err(
            InputError::new("model", "expected model = \"builtin:NAME\" or a model file path, found none").at_line(1)
        );
    };
    if spec.get_ref().trim().is_empty() {
        return Err(cx.at("model", "expected a model, found an empty string", spec));
    }
    let frame = match &raw.frame {
        Some(f) => match model.frame_index(f.get_ref()) {
            Some(_) => f.get_ref().clone(),
            None => {
                let names: Vec<&str> = model.frames().iter().map(|f| f.name.as_str()).collect();
                return Err(cx.at(
                    "frame",
                    format!(
                        "no frame '{}' in model '{}'; its frames are: {}",
                        f.get_ref(),
                        model.name(),
                        names.join(", ")
                    ),
                    f,
                ));
            }
        },
        None => model.frames()[model.default_tool_frame()].name.clone(),
    };

    // joints: file position k → model index order[k]
    let names: Vec<&str> = model.joints().iter().map(|j| j.name.as_str()).collect();
    let order: Vec<usize> = match &raw.joints {
        None => (0..n).collect(),
        Some(list) => {
            let mut order = Vec::with_capacity(n);
            for (k, name) in list.get_ref().iter().enumerate() {
                let Some(i) = model.joint_index(name.get_ref()) else {
                    return Err(cx.at(
                        &format!("joints[{k}]"),
                        format!(
                            "no joint '{}' in model '{}'; its joints are: {}",
                            name.get_ref(),
                            model.name(),
                            names.join(", ")
                        ),
                        name,
                    ));
                };
                if order.contains(&i) {
                    return Err(cx.at(
                        &format!("joints[{k}]"),
                        format!("joint '{}' is listed twice", name.get_ref()),
                        name,
                    ));
                }
                order.push(i);
            }
            if let Some(missing) = (0..n).find(|i| !order.contains(i)) {
                return Err(cx.at(
                    "joints",
                    format!(
                        "expected all {n} joints of model '{}', found {}: joint '{}' is not listed",
                        model.name(),
                        order.len(),
                        names[missing]
                    ),
                    list,
                ));
            }
            order
        }
    };

    // motion
    let mut motion = Motion::defaults(n);
    if let Some(m) = &raw.motion {
        if let Some(k) = &m.kind {
            motion.kind = match k.get_ref().as_str() {
                "ptp" => MotionKind::PointToPoint,
                "via" => MotionKind::Via,
                s => return Err(cx.at("motion.type", format!("expected \"ptp\" or \"via\", found \"{s}\""), k)),
            };
        }
        let via = motion.kind == MotionKind::Via;
        if let Some(p) = &m.profile {
            if via {
                return Err(cx.at("motion.profile", "applies to type = \"ptp\" only (a via path has blends)", p));
            }
            motion.profile = match Profile::parse(p.get_ref()) {
                Some(Profile::Step) | None => {
                    return Err(cx.at(
                        "motion.profile",
                        format!("expected \"cubic\", \"quintic\" or \"lspb\", found \"{}\"", p.get_ref()),
                        p,
                    ))
                }
                Some(p) => p,
            };
        }
        if let Some(v) = &m.max_velocity {
            motion.max_velocity = per_joint(&cx, "motion.max_velocity", v, &order)?;
        }
        if let Some(v) = &m.max_acceleration {
            if via {
                return Err(cx.at(
                    "motion.max_acceleration",
                    "applies to type = \"ptp\" only (a via path's accelerations follow from acceleration_time)",
                    v,
                ));
            }
            motion.max_acceleration = per_joint(&cx, "motion.max_acceleration", v, &order)?;
        }
        if let Some(v) = &m.acceleration_time {
            if !via {
                return Err(cx.at("motion.acceleration_time", "applies to type = \"via\" only", v));
            }
            motion.acceleration_time = positive(&cx, "motion.acceleration_time", v)?;
        }
        if let Some(v) = &m.tolerance {
            motion.tolerance = positive(&cx, "motion.tolerance", v)?;
        }
    }

    // points
    let raw_points = raw.points.unwrap_or_default();
    if raw_points.is_empty() {
        return Err(InputError::new("points", "expected at least one [[points]] table, found none").at_line(1));
    }
    let headers = header_lines(text);
    let mut points: Vec<Point> = Vec::with_capacity(raw_points.len());
    // name → index, so that a long program is not compared name by name (O(n²) per parse)
    let mut seen: std::collections::HashMap<String, usize> = std::collections::HashMap::new();
    let last = raw_points.len() - 1;
    for (k, p) in raw_points.iter().enumerate() {
        let line = headers.get(k).copied();
        let name = match &p.name {
            Some(s) if s.get_ref().trim().is_empty() => {
                return Err(cx.at(&format!("points[{k}].name"), "expected a non-empty name", s))
            }
            Some(s) => s.get_ref().clone(),
            None => format!("p{}", k + 1),
        };
        let item = |key: &str| format!("points[{k}] ('{name}').{key}");
        let here = |key: &str, msg: String| {
            let e = InputError::new(item(key), msg);
            match line {
                Some(l) => e.at_line(l),
                None => e,
            }
        };
        if let Some(&other) = seen.get(&name) {
            let e = format!("the name is already used by points[{other}]: names must be unique");
            return Err(match &p.name {
                Some(s) => cx.at(&item("name"), e, s),
                None => here("name", e),
            });
        }
        let Some(qv) = &p.q else {
            return Err(here("q", format!("expected q = [...] with {n} joint positions, found none")));
        };
        let given = qv.get_ref();
        if given.len() != n {
            return Err(cx.at(
                &item("q"),
                format!("expected {n} joint positions (one per joint in `joints`), found {}", given.len()),
                qv,
            ));
        }
        let mut q = vec![0.0; n];
        for (j, &i) in order.iter().enumerate() {
            q[i] = given[j];
        }
        if let Err((i, m)) = check_limits(model, &q) {
            let j = order.iter().position(|&o| o == i).unwrap_or(i); // its place in the file
            return Err(cx.at(&format!("{}[{j}]", item("q")), m, qv));
        }
        let tool = match &p.tool {
            None => None,
            Some(t) => match t.get_ref()[..] {
                [a, b, c, d, e, f] if t.get_ref().iter().all(|x| x.is_finite()) => Some([a, b, c, d, e, f]),
                _ => {
                    return Err(cx.at(
                        &item("tool"),
                        format!("expected 6 finite numbers [x, y, z, roll, pitch, yaw], found {:?}", t.get_ref()),
                        t,
                    ))
                }
            },
        };
        let dwell = match &p.dwell {
            None => 0.0,
            Some(d) => {
                let x = *d.get_ref();
                if !(x.is_finite() && x >= 0.0) {
                    return Err(cx.at(&item("dwell"), format!("expected a finite number ≥ 0 [s], found {x}"), d));
                }
                if x > 0.0 && motion.kind == MotionKind::Via && k != 0 && k != last {
                    return Err(cx.at(
                        &item("dwell"),
                        "a via path does not stop at its interior points: dwell applies to the first and last \
                         points (or use motion type = \"ptp\")",
                        d,
                    ));
                }
                x
            }
        };
        let first_point = |key: &str, v: &Spanned<f64>| {
            cx.at(&item(key), "the first point is where the program starts: nothing moves into it", v)
        };
        let speed = match &p.speed {
            None => 1.0,
            Some(s) if k == 0 => return Err(first_point("speed", s)),
            Some(s) => {
                let x = *s.get_ref();
                if !(x.is_finite() && x > 0.0 && x <= 1.0) {
                    return Err(cx.at(&item("speed"), format!("expected a fraction in (0, 1], found {x}"), s));
                }
                x
            }
        };
        let duration = match &p.duration {
            None => None,
            Some(d) if k == 0 => return Err(first_point("duration", d)),
            Some(d) if motion.kind == MotionKind::Via => {
                return Err(cx.at(
                    &item("duration"),
                    "applies to motion type = \"ptp\" (a via path's segment times come from max_velocity)",
                    d,
                ))
            }
            Some(d) => Some(positive(&cx, &item("duration"), d)?),
        };
        seen.insert(name.clone(), k);
        points.push(Point { name, q, tool, dwell, speed, duration, line });
    }
    let program = Program {
        model: spec.get_ref().clone(),
        drives: raw.drives.map(Spanned::into_inner),
        frame,
        joints: names.iter().map(|s| s.to_string()).collect(),
        motion,
        points,
    };
    // the timing must be buildable (e.g. via segments vs the acceleration time)
    program.schedule()?;
    Ok(program)
}
