//! The reader's toolkit: where an error is (the text, its spans, the line of a table), and
//! the checks every section uses — finite, positive, per-joint lists of the model's length,
//! choices among names, integers, positions within the joint limits, files that exist.

use super::raw::PerJoint;
use crate::error::{Error, InputError};
use crate::model::toml_span::{cut_to_unknown_key, Source};
use crate::model::{JointKind, Model};
use std::path::{Path, PathBuf};
use toml::Spanned;

/// Where the text is, for errors.
pub(super) struct Ctx<'a> {
    pub(super) text: &'a str,
    pub(super) src: Source<'a>,
}

impl Ctx<'_> {
    /// An error about `key` at the line of `span`.
    pub(super) fn at<T>(&self, key: &str, msg: impl Into<String>, v: &Spanned<T>) -> InputError {
        self.src.err_at(key, msg, v.span())
    }

    /// An error about `key`, at the line where the table (or key) `path` is written (line 1
    /// when it is not).
    pub(super) fn at_table(&self, key: &str, msg: impl Into<String>, path: &str) -> InputError {
        InputError::new(key, msg).at_line(table_line(self.text, path))
    }
}

/// An unknown key (`[controler.tune]` is reported as `controler`, see [`cut_to_unknown_key`]),
/// in the schema's words: "unknown key `controler`; expected one of …".
pub(super) fn unknown_key_path(e: InputError) -> InputError {
    let mut e = cut_to_unknown_key(e);
    let unknown = e.message.strip_prefix("unknown field `").and_then(|r| r.split('`').next()).map(str::to_string);
    if let Some(key) = unknown {
        e.message = format!("unknown key `{key}`; {}", e.message.split_once(", ").map_or("", |(_, rest)| rest));
        if e.message.ends_with("; ") {
            e.message.truncate(e.message.len() - 2);
        }
    }
    e
}

/// A file named by `key`, relative to `base_dir`, that must exist.
pub(super) fn existing_file(
    cx: &Ctx,
    key: &str,
    what: &str,
    v: &Spanned<String>,
    base_dir: &Path,
) -> Result<PathBuf, Error> {
    let given = v.get_ref();
    if given.trim().is_empty() {
        return Err(cx.at(key, format!("expected a {what} path, found an empty string"), v).into());
    }
    let path = base_dir.join(given);
    if !path.is_file() {
        let why = if path.exists() { "is not a file" } else { "does not exist" };
        return Err(cx
            .at(
                key,
                format!("{what} '{}' {why} (paths are relative to the scenario file's directory)", path.display()),
                v,
            )
            .into());
    }
    Ok(path)
}

pub(super) fn finite(cx: &Ctx, key: &str, v: &Spanned<f64>) -> Result<f64, InputError> {
    let x = *v.get_ref();
    if x.is_finite() {
        Ok(x)
    } else {
        Err(cx.at(key, format!("expected a finite number, found {x}"), v))
    }
}

pub(super) fn positive(cx: &Ctx, key: &str, unit: &str, v: &Spanned<f64>) -> Result<f64, InputError> {
    let x = *v.get_ref();
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(cx.at(key, format!("expected a finite number > 0{unit}, found {x}"), v))
    }
}

pub(super) fn non_negative(cx: &Ctx, key: &str, unit: &str, v: &Spanned<f64>) -> Result<f64, InputError> {
    let x = *v.get_ref();
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(cx.at(key, format!("expected a finite number ≥ 0{unit}, found {x}"), v))
    }
}

/// A per-joint value as `n` finite numbers.
pub(super) fn per_joint(cx: &Ctx, key: &str, v: &Spanned<PerJoint>, n: usize) -> Result<Vec<f64>, InputError> {
    let out = match v.get_ref() {
        PerJoint::All(x) => vec![*x; n],
        PerJoint::Each(xs) if xs.len() == n => xs.clone(),
        PerJoint::Each(xs) => {
            return Err(cx.at(
                key,
                format!(
                    "expected {n} values (one per joint of the model) or a single number, found a list of {}",
                    xs.len()
                ),
                v,
            ))
        }
    };
    if let Some((k, x)) = out.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        return Err(cx.at(key, format!("expected finite numbers, found {x} for joint {}", k + 1), v));
    }
    Ok(out)
}

pub(super) fn vec3(cx: &Ctx, key: &str, v: &Spanned<Vec<f64>>) -> Result<[f64; 3], InputError> {
    match v.get_ref()[..] {
        [x, y, z] if x.is_finite() && y.is_finite() && z.is_finite() => Ok([x, y, z]),
        [_, _, _] => Err(cx.at(key, format!("expected three finite numbers, found {:?}", v.get_ref()), v)),
        _ => Err(cx.at(key, format!("expected 3 numbers [x, y, z], found a list of {}", v.get_ref().len()), v)),
    }
}

/// A string naming one of `options` (name → value).
pub(super) fn choice<T: Copy>(
    cx: &Ctx,
    key: &str,
    v: &Spanned<String>,
    options: &[(&str, T)],
) -> Result<T, InputError> {
    let s = v.get_ref();
    options.iter().find(|(name, _)| name == s).map(|(_, t)| *t).ok_or_else(|| {
        let names: Vec<String> = options.iter().map(|(n, _)| format!("\"{n}\"")).collect();
        cx.at(key, format!("expected one of {}, found \"{s}\"", names.join(", ")), v)
    })
}

pub(super) fn integer(cx: &Ctx, key: &str, min: i64, v: &Spanned<i64>) -> Result<i64, InputError> {
    let x = *v.get_ref();
    if x >= min {
        Ok(x)
    } else {
        Err(cx.at(key, format!("expected an integer ≥ {min}, found {x}"), v))
    }
}

pub(super) fn unit(kind: JointKind) -> &'static str {
    match kind {
        JointKind::Revolute => "rad",
        JointKind::Prismatic => "m",
    }
}

/// Every q_k within joint k's limits; the error names the joint, the value and the limits.
pub(super) fn within_limits<T>(
    cx: &Ctx,
    key: &str,
    model: &Model,
    q: &[f64],
    v: Option<&Spanned<T>>,
) -> Result<(), InputError> {
    for (k, (j, &x)) in model.joints().iter().zip(q).enumerate() {
        let l = &j.limits;
        if x < l.lower || x > l.upper {
            let u = unit(j.kind);
            let msg = format!(
                "joint {} '{}': expected a value within its limits [{}, {}] {u}, found {x} {u}",
                k + 1,
                j.name,
                l.lower,
                l.upper
            );
            let e = InputError::new(key, msg);
            return Err(match v {
                Some(v) => e.at_line(cx.src.line_of(v.span().start)),
                None => e.at_line(table_line(cx.text, key)),
            });
        }
    }
    Ok(())
}

/// The names quoted: `"a"`, `"a" or "b"`, `"a", "b" or "c"`.
pub(super) fn or_list<'a>(names: impl Iterator<Item = &'a str>) -> String {
    let names: Vec<String> = names.map(|n| format!("\"{n}\"")).collect();
    match names.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
        _ => names.concat(),
    }
}

/// 1-based line where the table `path` (`controller.tune`) is written: its header, or the
/// first key that defines it (dotted or inline); 1 when the text has neither.
pub(super) fn table_line(text: &str, path: &str) -> usize {
    let mut table = String::new();
    for (i, line) in text.lines().enumerate() {
        let code = line.split('#').next().unwrap_or("").trim();
        if let Some(h) = code.strip_prefix('[') {
            let h = h.trim_start_matches('[');
            let name: String =
                h.split(']').next().unwrap_or("").split('.').map(str::trim).collect::<Vec<_>>().join(".");
            if name == path || name.starts_with(&format!("{path}.")) {
                return i + 1;
            }
            table = name;
            continue;
        }
        let Some((key, _)) = code.split_once('=') else { continue };
        let key: String = key.split('.').map(str::trim).collect::<Vec<_>>().join(".");
        let full = if table.is_empty() { key } else { format!("{table}.{key}") };
        if full == path || full.starts_with(&format!("{path}.")) {
            return i + 1;
        }
    }
    1
}

/// The keys of `table` that apply to some types only, checked against the type in use:
/// `keys` lists each key with the types it applies to and what it is for, `spans` where each
/// is written (`None`: not written), `applies` whether a key's types include the one in use.
/// The first misplaced key in the text is the error: "KEY applies to type = … only (WHAT),
/// found type "NAME"" at its line, the types listed by `list`.
pub(super) fn misplaced_key<K>(
    cx: &Ctx,
    table: &str,
    keys: &[(&str, &[K], &str)],
    spans: &[Option<std::ops::Range<usize>>],
    applies: impl Fn(&[K]) -> bool,
    list: impl Fn(&[K]) -> String,
    name: &str,
) -> Result<(), InputError> {
    let misplaced = keys
        .iter()
        .zip(spans)
        .filter_map(|(entry, span)| span.clone().map(|span| (entry, span)))
        .filter(|((_, kinds, _), _)| !applies(kinds))
        .min_by_key(|(_, span)| span.start);
    match misplaced {
        Some(((key, kinds, what), span)) => Err(cx.src.err_at(
            &format!("{table}.{key}"),
            format!("{key} applies to type = {} only ({what}), found type \"{name}\"", list(kinds)),
            span,
        )),
        None => Ok(()),
    }
}
