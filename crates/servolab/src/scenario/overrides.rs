//! [`with_override`]: the same scenario text with one numeric key set, for sweeps.
//!
//! A key is one of [`NUMERIC_KEYS`], or a per-joint one with a joint: `KEY[N]`, N the
//! joint's number 1 … n or its name (`controller.kd[2]`, `initial.q[elbow_joint]`,
//! `drives.gear_ratio[2]`): only that joint changes. A per-joint key written as one number
//! is first expanded to a list of n; one the file does not write takes its default for the
//! other joints (initial.q: the resolved initial pose; zeta 1, ki_margin 10, initial.qd and
//! the disturbance 0), or is an error when it has none (gains, omega, targets, limits:
//! write the key in the file). A drive field `drives.FIELD` sets every joint's field in the
//! scenario's `[drives]` table (and in its joint tables that set it); `drives.FIELD[N]`
//! sets joint N's in `[drives.NAME]`; `drives = "FILE"` becomes `drives = { file = "FILE" }`
//! first.
//!
//! The text is edited in place — the value replaced where it is written, or one line added
//! where its table is — so comments and line numbers elsewhere stay as they were, and the
//! errors of the edited text still point into the file the user wrote. Every edit is
//! checked: the edited text must parse to exactly the original document with that one key
//! set, or the next way of writing it is tried.

use crate::error::InputError;
use crate::model::toml_span::{key_segment, toml_error};

/// How a numeric key's value is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NumericKind {
    /// A number.
    Number,
    /// A number for every joint, or a list of one per joint (an override writes one number).
    PerJoint,
    /// An integer ≥ 0.
    Integer,
    /// A drive field ([`crate::model::drives::DRIVE_FIELDS`]) in the scenario's `[drives]`
    /// table: every joint (`drives.FIELD`), or joint N (`drives.FIELD[N]`).
    Drive,
}

/// The numeric keys of the schema, which [`with_override`] can set.
pub const NUMERIC_KEYS: &[(&str, NumericKind)] = &[
    ("simulation.duration", NumericKind::Number),
    ("simulation.dt", NumericKind::Number),
    ("simulation.rtol", NumericKind::Number),
    ("simulation.atol", NumericKind::Number),
    ("simulation.control_rate", NumericKind::Number),
    ("simulation.record_rate", NumericKind::Number),
    ("initial.q", NumericKind::PerJoint),
    ("initial.qd", NumericKind::PerJoint),
    ("controller.derivative_filter", NumericKind::Number),
    ("controller.tracking_time", NumericKind::Number),
    ("controller.kp", NumericKind::PerJoint),
    ("controller.kd", NumericKind::PerJoint),
    ("controller.ki", NumericKind::PerJoint),
    ("controller.tune.omega", NumericKind::PerJoint),
    ("controller.tune.zeta", NumericKind::PerJoint),
    ("controller.tune.ki_margin", NumericKind::PerJoint),
    ("controller.tune.samples", NumericKind::Integer),
    ("controller.tune.seed", NumericKind::Integer),
    ("controller.model.mass_scale", NumericKind::Number),
    ("controller.model.payload_mass", NumericKind::Number),
    ("controller.lqr.q_pos", NumericKind::PerJoint),
    ("controller.lqr.q_vel", NumericKind::PerJoint),
    ("controller.lqr.r", NumericKind::PerJoint),
    ("controller.lqr.max_error", NumericKind::PerJoint),
    ("controller.lqr.max_velocity_error", NumericKind::PerJoint),
    ("controller.lqr.max_voltage", NumericKind::PerJoint),
    ("reference.target", NumericKind::PerJoint),
    ("reference.at", NumericKind::Number),
    ("reference.duration", NumericKind::Number),
    ("reference.max_velocity", NumericKind::PerJoint),
    ("reference.max_acceleration", NumericKind::PerJoint),
    ("reference.blend", NumericKind::Number),
    ("reference.acceleration_time", NumericKind::Number),
    ("disturbance.torque", NumericKind::PerJoint),
    ("disturbance.start", NumericKind::Number),
    ("disturbance.sine_amplitude", NumericKind::PerJoint),
    ("disturbance.sine_frequency", NumericKind::Number),
    ("payload.mass", NumericKind::Number),
    ("drives.gear_ratio", NumericKind::Drive),
    ("drives.rotor_inertia", NumericKind::Drive),
    ("drives.viscous_friction", NumericKind::Drive),
    ("drives.coulomb_pos", NumericKind::Drive),
    ("drives.coulomb_neg", NumericKind::Drive),
    ("drives.torque_constant", NumericKind::Drive),
    ("drives.back_emf", NumericKind::Drive),
    ("drives.resistance", NumericKind::Drive),
    ("drives.inductance", NumericKind::Drive),
    ("drives.voltage_limit", NumericKind::Drive),
    ("drives.current_limit", NumericKind::Drive),
    ("drives.coulomb_scale", NumericKind::Number),
    ("plant.inertia", NumericKind::Number),
    ("plant.damping", NumericKind::Number),
    ("plant.gain", NumericKind::Number),
    ("plant.voltage_limit", NumericKind::Number),
    ("plant.gear_ratio", NumericKind::Number),
];

/// What a per-joint key `KEY[N]` needs from the scenario: its joints' names, and the
/// initial pose (the default of `initial.q` when the file does not write it).
#[derive(Clone, Debug, PartialEq)]
pub struct OverrideJoints {
    /// The model's joint names, in model order.
    pub names: Vec<String>,
    /// The resolved `initial.q` [rad or m], one per joint.
    pub initial_q: Vec<f64>,
}

impl OverrideJoints {
    /// The joints of a resolved scenario.
    pub fn of(s: &super::Scenario) -> Self {
        Self { names: s.model.joints().iter().map(|j| j.name.clone()).collect(), initial_q: s.initial_q.clone() }
    }

    /// The joints of the scenario `text` (relative paths from `base_dir`), resolved; the
    /// error names `key` (the key that needs them).
    pub fn resolve(text: &str, base_dir: &std::path::Path, key: &str) -> Result<Self, InputError> {
        super::parse_scenario(text, base_dir).map(|s| Self::of(&s)).map_err(|e| {
            InputError::new(key, format!("needs the scenario's joints, but the scenario does not resolve: {e}"))
        })
    }

    /// The 0-based joint `sel` names (a number 1 … n, or a name) for key `key`.
    pub fn index(&self, key: &str, sel: &str) -> Result<usize, InputError> {
        let n = self.names.len();
        if let Some(k) = self.names.iter().position(|x| x == sel) {
            return Ok(k);
        }
        match sel.parse::<usize>() {
            Ok(k) if (1..=n).contains(&k) => Ok(k - 1),
            Ok(k) => Err(InputError::new(
                key,
                format!("expected a joint number 1 … {n} (the model has {n} joints), found {k}"),
            )),
            Err(_) => Err(InputError::new(
                key,
                format!("expected a joint number 1 … {n} or a joint name ({}), found '{sel}'", self.names.join(", ")),
            )),
        }
    }
}

/// `KEY[N]` → (`KEY`, `Some(N)`), `KEY` → (`KEY`, `None`). Errors: an empty or unclosed
/// selector.
pub fn split_joint(key: &str) -> Result<(&str, Option<&str>), InputError> {
    let Some(open) = key.find('[') else {
        return Ok((key, None));
    };
    let sel = key[open + 1..].strip_suffix(']').map(str::trim).map(|s| s.trim_matches(|c| c == '"' || c == '\''));
    match sel {
        Some(s) if !s.is_empty() && !s.contains(['[', ']']) => Ok((&key[..open], Some(s))),
        _ => Err(InputError::new(
            key,
            "expected KEY[N] with N a joint number 1 … n or a joint name (controller.kd[2], drives.gear_ratio[elbow])",
        )),
    }
}

/// The kind of `key` (with or without a joint), checked: a `[N]` only on a per-joint or
/// drive key. The joint itself is checked by [`OverrideJoints::index`].
pub fn key_kind(key: &str) -> Result<NumericKind, InputError> {
    let (base, sel) = split_joint(key)?;
    let kind = numeric_kind(base).map_err(|e| InputError::new(key, e.message))?;
    if sel.is_some() && !matches!(kind, NumericKind::PerJoint | NumericKind::Drive) {
        let per_joint: Vec<&str> = NUMERIC_KEYS
            .iter()
            .filter(|(_, k)| matches!(k, NumericKind::PerJoint | NumericKind::Drive))
            .map(|(k, _)| *k)
            .collect();
        return Err(InputError::new(
            key,
            format!(
                "'{base}' is not a per-joint key (one value for the whole scenario): give it without [N]; \
                 per-joint keys: {}",
                per_joint.join(", ")
            ),
        ));
    }
    Ok(kind)
}

/// [`with_override`] for any key, `KEY[N]` included, with the scenario's joints given
/// (`joints`: needed by `KEY[N]` only; `None` resolves them from `text` with paths taken
/// from the current directory).
pub fn with_override_for(
    text: &str,
    key: &str,
    value: f64,
    joints: Option<&OverrideJoints>,
) -> Result<String, InputError> {
    let kind = key_kind(key)?;
    let (base, sel) = split_joint(key)?;
    if !value.is_finite() {
        return Err(InputError::new(key, format!("expected a finite number to set, found {value}")));
    }
    let resolved;
    let joints = match (sel, joints) {
        (None, _) => None,
        (Some(_), Some(j)) => Some(j),
        (Some(_), None) => {
            resolved = OverrideJoints::resolve(text, std::path::Path::new("."), key)?;
            Some(&resolved)
        }
    };
    match (kind, sel, joints) {
        (NumericKind::Drive, sel, joints) => {
            let field = &base["drives.".len()..];
            let mut t = drives_as_table(text).map_err(|m| InputError::new(key, m))?;
            match (sel, joints) {
                (Some(sel), Some(j)) => {
                    let k = j.index(key, sel)?;
                    let name = j.names[k].clone();
                    t = set_number(&t, &["drives", &name, field], value).map_err(|m| InputError::new(key, m))?;
                }
                _ => {
                    t = set_number(&t, &["drives", field], value).map_err(|m| InputError::new(key, m))?;
                    // the joint tables that set the field too: "every joint" means them as well
                    let doc: toml::Table = toml::from_str(&t).map_err(|e| toml_error(&t, &e, &[]))?;
                    let names: Vec<String> = match doc.get("drives") {
                        Some(toml::Value::Table(d)) => d
                            .iter()
                            .filter(|(_, v)| matches!(v, toml::Value::Table(jt) if jt.contains_key(field)))
                            .map(|(n, _)| n.clone())
                            .collect(),
                        _ => Vec::new(),
                    };
                    for name in names {
                        t = set_number(&t, &["drives", &name, field], value).map_err(|m| InputError::new(key, m))?;
                    }
                }
            }
            Ok(t)
        }
        (NumericKind::PerJoint, Some(sel), Some(j)) => {
            let k = j.index(key, sel)?;
            let n = j.names.len();
            let original: toml::Table = toml::from_str(text).map_err(|e| toml_error(text, &e, &[]))?;
            let segments: Vec<&str> = base.split('.').collect();
            let mut list = match lookup(&original, &segments) {
                Some(toml::Value::Float(x)) => vec![*x; n],
                Some(toml::Value::Integer(x)) => vec![*x as f64; n],
                Some(toml::Value::Array(xs)) => {
                    let xs: Option<Vec<f64>> = xs
                        .iter()
                        .map(|x| match x {
                            toml::Value::Float(f) => Some(*f),
                            toml::Value::Integer(i) => Some(*i as f64),
                            _ => None,
                        })
                        .collect();
                    match xs {
                        Some(xs) if xs.len() == n => xs,
                        Some(xs) => {
                            return Err(InputError::new(
                                key,
                                format!(
                                    "expected {base} to be a number or a list of {n} (one per joint) in the file, \
                                     found a list of {}",
                                    xs.len()
                                ),
                            ))
                        }
                        None => {
                            return Err(InputError::new(
                                key,
                                format!("expected {base} to be a list of numbers in the file"),
                            ))
                        }
                    }
                }
                Some(_) => {
                    return Err(InputError::new(key, format!("expected {base} to be a number or a list in the file")))
                }
                None => match default_of(base, j) {
                    Some(d) => d,
                    None => {
                        return Err(InputError::new(
                            key,
                            format!(
                                "sets one joint of {base}, but the file does not give {base} (no default to keep for \
                                 the other joints); write {base} = … (a number or a list of {n}) in the file"
                            ),
                        ))
                    }
                },
            };
            list[k] = value;
            set_list(text, &segments, &list).map_err(|m| InputError::new(key, m))
        }
        _ => with_override(text, base, value),
    }
}

/// The default of per-joint key `key` for every joint, when the file does not write it.
fn default_of(key: &str, j: &OverrideJoints) -> Option<Vec<f64>> {
    let n = j.names.len();
    match key {
        "initial.q" => Some(j.initial_q.clone()),
        "initial.qd" | "disturbance.torque" | "disturbance.sine_amplitude" => Some(vec![0.0; n]),
        "controller.tune.zeta" => Some(vec![super::DEFAULTS.zeta; n]),
        "controller.tune.ki_margin" => Some(vec![super::DEFAULTS.ki_margin; n]),
        "controller.lqr.q_vel" => Some(vec![0.0; n]),
        "controller.lqr.r" => Some(vec![1.0; n]),
        _ => None,
    }
}

fn lookup<'a>(t: &'a toml::Table, path: &[&str]) -> Option<&'a toml::Value> {
    let (last, tables) = path.split_last()?;
    let mut t = t;
    for seg in tables {
        t = t.get(*seg)?.as_table()?;
    }
    t.get(*last)
}

/// `text` with `drives = "FILE"` written as `drives = { file = "FILE" }` (so that drive
/// fields can be added); any other text unchanged.
fn drives_as_table(text: &str) -> Result<String, String> {
    let doc: toml::Table = toml::from_str(text).map_err(|e| toml_error(text, &e, &[]).to_string())?;
    let Some(toml::Value::String(file)) = doc.get("drives") else {
        return Ok(text.to_string());
    };
    let mut expected = doc.clone();
    let mut table = toml::Table::new();
    table.insert("file".into(), toml::Value::String(file.clone()));
    expected.insert("drives".into(), toml::Value::Table(table));
    for (a, b) in value_spans(text, "drives") {
        let candidate = format!("{}{{ file = {} }}{}", &text[..a], &text[a..b], &text[b..]);
        if toml::from_str::<toml::Table>(&candidate).is_ok_and(|t| t == expected) {
            return Ok(candidate);
        }
    }
    Err("could not write drives = \"FILE\" as a [drives] table in this file's layout; write [drives] with \
         file = \"FILE\" instead"
        .into())
}

fn set_number(text: &str, path: &[&str], value: f64) -> Result<String, String> {
    set_value(text, path, format!("{value:?}"), toml::Value::Float(value))
}

fn set_list(text: &str, path: &[&str], xs: &[f64]) -> Result<String, String> {
    let literal = format!("[{}]", xs.iter().map(|x| format!("{x:?}")).collect::<Vec<_>>().join(", "));
    set_value(text, path, literal, toml::Value::Array(xs.iter().map(|x| toml::Value::Float(*x)).collect()))
}

/// `text` with `path` set to `parsed`, written as `literal` (see [`with_override`]).
fn set_value(text: &str, path: &[&str], literal: String, parsed: toml::Value) -> Result<String, String> {
    let original: toml::Table = toml::from_str(text).map_err(|e| toml_error(text, &e, &[]).to_string())?;
    let mut expected = original.clone();
    set(&mut expected, path, parsed)?;
    for candidate in candidates(text, path, &literal) {
        if toml::from_str::<toml::Table>(&candidate).is_ok_and(|t| t == expected) {
            return Ok(candidate);
        }
    }
    Err("could not set the key in this file's layout; write the key once in the file (any value) and override it"
        .into())
}

/// Keys of the schema that are not numbers (or are fixed-size lists), for the error.
const OTHER_KEYS: &[(&str, &str)] = &[
    ("name", "a string"),
    ("model", "a string"),
    ("drives", "a drives file's path, or a [drives] table whose fields are the drives.FIELD keys"),
    ("gravity", "a list of 3 numbers"),
    ("simulation.integrator", "a string"),
    ("controller.type", "a string"),
    ("controller.derivative", "a string"),
    ("controller.anti_windup", "a string"),
    ("controller.tune.inertia_at", "a string"),
    ("reference.type", "a string"),
    ("reference.points", "a list of via points, each a number or a list of one per joint"),
    ("reference.segment_times", "a list of numbers, one per via point"),
    ("reference.cartesian.position", "a list of 3 numbers"),
    ("reference.cartesian.rpy", "a list of 3 numbers"),
    ("reference.cartesian.frame", "a string"),
    ("payload.com", "a list of 3 numbers"),
    ("payload.inertia", "a list of 3 or 6 numbers"),
    ("payload.frame", "a string"),
];

/// For sweeps: the same scenario text with the numeric key `key_path` (dotted:
/// `"controller.kd"`, `"controller.tune.omega"`, `"simulation.dt"`, `"disturbance.torque"`;
/// one of [`NUMERIC_KEYS`]) set to `value`. A number replaces a number or a whole per-joint
/// list; a key the text does not have is added to its table (the table is added when
/// missing). The rest of the text — comments, layout, line numbers — is kept.
///
/// `KEY[N]` and the drive keys: see the module docs and [`with_override_for`] (here `KEY[N]`
/// resolves the scenario, paths from the current directory, to name its joints).
///
/// Errors name the key: not a numeric key of the schema (the message lists them), a value
/// that is not finite (or not an integer ≥ 0 for `samples` and `seed`), or a text that is
/// not valid TOML (with the line). The edited text is not validated as a scenario here:
/// [`super::parse_scenario`] does that, with lines that still match the original's.
pub fn with_override(text: &str, key_path: &str, value: f64) -> Result<String, InputError> {
    if key_path.contains('[') || key_kind(key_path)? == NumericKind::Drive {
        return with_override_for(text, key_path, value, None);
    }
    let kind = numeric_kind(key_path)?;
    if !value.is_finite() {
        return Err(InputError::new(key_path, format!("expected a finite number to set, found {value}")));
    }
    let (literal, parsed) = match kind {
        NumericKind::Integer => {
            if value < 0.0 || value.fract() != 0.0 || value > 9.007_199_254_740_992e15 {
                return Err(InputError::new(key_path, format!("expected an integer ≥ 0, found {value}")));
            }
            let i = value as i64;
            (i.to_string(), toml::Value::Integer(i))
        }
        _ => (format!("{value:?}"), toml::Value::Float(value)),
    };
    let original: toml::Table = toml::from_str(text).map_err(|e| toml_error(text, &e, &[]))?;
    let segments: Vec<&str> = key_path.split('.').collect();
    let mut expected = original.clone();
    set(&mut expected, &segments, parsed).map_err(|m| InputError::new(key_path, m))?;

    for candidate in candidates(text, &segments, &literal) {
        if toml::from_str::<toml::Table>(&candidate).is_ok_and(|t| t == expected) {
            return Ok(candidate);
        }
    }
    Err(InputError::new(
        key_path,
        "could not set the key in this file's layout; write the key once in the file (any value) and override it",
    ))
}

fn numeric_kind(key_path: &str) -> Result<NumericKind, InputError> {
    if let Some((_, k)) = NUMERIC_KEYS.iter().find(|(k, _)| *k == key_path) {
        return Ok(*k);
    }
    let numeric: Vec<&str> = NUMERIC_KEYS.iter().map(|(k, _)| *k).collect();
    let msg = match OTHER_KEYS.iter().find(|(k, _)| *k == key_path) {
        Some((_, what)) => format!("is not a numeric key (it takes {what}); numeric keys: {}", numeric.join(", ")),
        None => format!("expected a numeric key of the scenario schema ({}), found '{key_path}'", numeric.join(", ")),
    };
    Err(InputError::new(key_path, msg))
}

/// Sets `path` in `table` to `value`, creating the tables on the way.
fn set(table: &mut toml::Table, path: &[&str], value: toml::Value) -> Result<(), String> {
    let (last, tables) = path.split_last().ok_or("empty key")?;
    let mut t = table;
    for (i, seg) in tables.iter().enumerate() {
        let entry = t.entry(seg.to_string()).or_insert_with(|| toml::Value::Table(toml::Table::new()));
        t = match entry {
            toml::Value::Table(inner) => inner,
            _ => return Err(format!("'{}' is not a table in this file", path[..=i].join("."))),
        };
    }
    t.insert(last.to_string(), value);
    Ok(())
}

/// Ways to write `path = literal` into `text`, the most natural first.
fn candidates<'a>(text: &'a str, path: &'a [&'a str], literal: &'a str) -> impl Iterator<Item = String> + 'a {
    let key = path.join(".");
    let tables = &path[..path.len() - 1];
    // 1. the value where it is written
    let replaced =
        value_spans(text, &key).into_iter().map(move |(a, b)| format!("{}{literal}{}", &text[..a], &text[b..]));
    // 2. a line after the header of the deepest table on the path that has one
    let headers = (1..=tables.len()).rev().filter_map(move |k| {
        let at = header_end(text, &tables[..k])?;
        let rest = path[k..].iter().map(|s| key_segment(s)).collect::<Vec<_>>().join(".");
        let nl = if at > 0 && !text[..at].ends_with('\n') { "\n" } else { "" };
        Some(format!("{}{nl}{rest} = {literal}\n{}", &text[..at], &text[at..]))
    });
    // 3. inside an inline table on the path
    let inline = (1..=tables.len()).rev().flat_map(move |k| {
        let table = tables[..k].join(".");
        let rest = path[k..].iter().map(|s| key_segment(s)).collect::<Vec<_>>().join(".");
        value_spans(text, &table)
            .into_iter()
            .filter(|&(a, _)| text[a..].starts_with('{'))
            .map(move |(a, _)| {
                let empty = text[a + 1..].trim_start().starts_with('}');
                let sep = if empty { " " } else { ", " };
                format!("{}{{ {rest} = {literal}{sep}{}", &text[..a], text[a + 1..].trim_start())
            })
            .collect::<Vec<_>>()
    });
    // 4. a new table at the end, or a dotted key at the top
    let appended = (1..=tables.len()).rev().map(move |k| {
        let header = tables[..k].iter().map(|s| key_segment(s)).collect::<Vec<_>>().join(".");
        let rest = path[k..].iter().map(|s| key_segment(s)).collect::<Vec<_>>().join(".");
        let nl = if text.is_empty() || text.ends_with('\n') { "" } else { "\n" };
        format!("{text}{nl}\n[{header}]\n{rest} = {literal}\n")
    });
    let full = path.iter().map(|s| key_segment(s)).collect::<Vec<_>>().join(".");
    let top = std::iter::once(format!("{full} = {literal}\n{text}"));
    replaced.chain(headers).chain(inline).chain(appended).chain(top)
}

/// Byte ranges of the values assigned to the dotted key `key` (full path), wherever a key
/// can start: at a line's start or after `{` or `,` of an inline table.
fn value_spans(text: &str, key: &str) -> Vec<(usize, usize)> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut table = String::new();
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let trimmed = line.trim_start();
        let indent = line.len() - trimmed.len();
        if trimmed.starts_with('[') {
            table = header_name(trimmed).unwrap_or_default();
        } else {
            // key starts on this line: the first token, then after each `{` or `,`
            let mut starts = vec![offset + indent];
            for (i, c) in line.char_indices() {
                if c == '#' {
                    break;
                }
                if c == '{' || c == ',' {
                    let after = line[i + 1..].len() - line[i + 1..].trim_start().len();
                    starts.push(offset + i + 1 + after);
                }
            }
            for s in starts {
                let rest = &text[s..];
                let token: String = rest.chars().take_while(|&c| is_bare(c) || c == '.' || c == ' ').collect();
                let after = &rest[token.len()..];
                if token.trim().is_empty() || !after.starts_with('=') {
                    continue;
                }
                // the path of the key at s, with the inline tables and header above it
                let written: String = token.split('.').map(str::trim).collect::<Vec<_>>().join(".");
                let prefix = inline_prefix(&text[offset..s]);
                let mut parts: Vec<String> = Vec::new();
                if !table.is_empty() {
                    parts.push(table.clone());
                }
                parts.extend(prefix);
                parts.push(written);
                if parts.join(".") != key {
                    continue;
                }
                let mut a = s + token.len() + 1;
                while a < bytes.len() && (bytes[a] == b' ' || bytes[a] == b'\t') {
                    a += 1;
                }
                if let Some(b) = value_end(text, a) {
                    out.push((a, b));
                }
            }
        }
        offset += line.len();
    }
    out
}

fn is_bare(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_' || c == '-'
}

/// `[a.b]` or `[[a.b]]` → `a.b`.
fn header_name(line: &str) -> Option<String> {
    let h = line.trim_start_matches('[');
    let name = h.split(']').next()?;
    Some(name.split('.').map(str::trim).collect::<Vec<_>>().join("."))
}

/// The keys of the inline tables open at the end of `prefix` (the text of a line before a
/// key): `controller = { tune = { ` → [controller, tune].
fn inline_prefix(prefix: &str) -> Vec<String> {
    let mut stack: Vec<String> = Vec::new();
    let mut current: Option<String> = None;
    let mut word = String::new();
    for c in prefix.chars() {
        if is_bare(c) || c == '.' {
            word.push(c);
            continue;
        }
        match c {
            '=' if !word.is_empty() => current = Some(std::mem::take(&mut word)),
            '{' => stack.extend(current.take()),
            '}' => {
                stack.pop();
            }
            ',' => current = None,
            _ => {}
        }
        if !c.is_whitespace() {
            word.clear();
        }
    }
    stack
}

/// One past the end of the TOML value starting at byte `a`: a bracketed list or inline
/// table (nesting, strings and comments skipped), a string, or a bare token.
fn value_end(text: &str, a: usize) -> Option<usize> {
    let b = text.as_bytes();
    match *b.get(a)? {
        b'[' | b'{' => {
            let mut depth = 0usize;
            let mut i = a;
            while i < b.len() {
                match b[i] {
                    b'[' | b'{' => depth += 1,
                    b']' | b'}' => {
                        depth -= 1;
                        if depth == 0 {
                            return Some(i + 1);
                        }
                    }
                    b'"' | b'\'' => i = string_end(b, i)? - 1,
                    b'#' => {
                        while i < b.len() && b[i] != b'\n' {
                            i += 1;
                        }
                    }
                    _ => {}
                }
                i += 1;
            }
            None
        }
        b'"' | b'\'' => string_end(b, a),
        _ => {
            let end = text[a..].find(|c: char| c.is_whitespace() || matches!(c, ',' | '}' | ']' | '#'));
            Some(end.map_or(text.len(), |e| a + e))
        }
    }
}

/// One past the closing quote of the string starting at `a`.
fn string_end(b: &[u8], a: usize) -> Option<usize> {
    let q = b[a];
    let mut i = a + 1;
    while i < b.len() {
        if q == b'"' && b[i] == b'\\' {
            i += 2;
            continue;
        }
        if b[i] == q {
            return Some(i + 1);
        }
        i += 1;
    }
    None
}

/// One past the end of the line holding the header `[a.b]` of `tables`, if written.
fn header_end(text: &str, tables: &[&str]) -> Option<usize> {
    let want = tables.join(".");
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let t = line.trim_start();
        if t.starts_with('[') && !t.starts_with("[[") && header_name(t).as_deref() == Some(want.as_str()) {
            return Some(offset + line.len());
        }
        offset += line.len();
    }
    None
}

#[cfg(test)]
mod tests {
    use super::super::raw::RawScenario;
    use super::*;

    #[test]
    fn numeric_keys_are_schema_keys() {
        // each key, set in an otherwise empty document, must be accepted by the schema
        for (key, _) in NUMERIC_KEYS {
            let text = with_override("", key, 1.0).unwrap();
            toml::from_str::<RawScenario>(&text).unwrap_or_else(|e| panic!("{key}: {e}"));
        }
    }

    #[test]
    fn edits_keep_the_layout() {
        let t = "model = \"m\" # the robot\n[simulation]\nduration = 1.0 # s\n[controller]\nkd = [1, 2]\n";
        assert_eq!(
            with_override(t, "simulation.duration", 2.5).unwrap(),
            "model = \"m\" # the robot\n[simulation]\nduration = 2.5 # s\n[controller]\nkd = [1, 2]\n"
        );
        assert!(with_override(t, "controller.kd", 3.0).unwrap().contains("kd = 3.0\n"));
        assert!(with_override(t, "simulation.dt", 1e-3).unwrap().contains("[simulation]\ndt = 0.001\nduration"));
        let s = with_override(t, "controller.tune.omega", 30.0).unwrap();
        assert!(s.contains("[controller]\ntune.omega = 30.0\n"), "{s}");
        let inline = "simulation = { duration = 1 }\n";
        assert_eq!(with_override(inline, "simulation.dt", 0.5).unwrap(), "simulation = { dt = 0.5, duration = 1 }\n");
        let dotted = "simulation.duration = 1\n";
        let s = with_override(dotted, "simulation.duration", 4.0).unwrap();
        assert_eq!(s, "simulation.duration = 4.0\n");
    }
}
