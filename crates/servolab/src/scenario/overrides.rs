//! [`with_override`]: the same scenario text with one numeric key set, for sweeps.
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
    ("controller.tune.ki_margin", NumericKind::Number),
    ("controller.tune.samples", NumericKind::Integer),
    ("controller.tune.seed", NumericKind::Integer),
    ("controller.model.mass_scale", NumericKind::Number),
    ("controller.model.payload_mass", NumericKind::Number),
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
];

/// Keys of the schema that are not numbers (or are fixed-size lists), for the error.
const OTHER_KEYS: &[(&str, &str)] = &[
    ("name", "a string"),
    ("model", "a string"),
    ("drives", "a string"),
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
/// Errors name the key: not a numeric key of the schema (the message lists them), a value
/// that is not finite (or not an integer ≥ 0 for `samples` and `seed`), or a text that is
/// not valid TOML (with the line). The edited text is not validated as a scenario here:
/// [`super::parse_scenario`] does that, with lines that still match the original's.
pub fn with_override(text: &str, key_path: &str, value: f64) -> Result<String, InputError> {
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
