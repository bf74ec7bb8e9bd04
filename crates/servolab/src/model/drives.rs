//! Drives file: DC-motor drives ([`Drive`]) for the joints of any model, kept beside it.
//!
//! A URDF has no place for a joint's motor and gearbox, so they live in a small TOML file
//! of their own, keyed by joint name. The same file can override the drives a DH table
//! (`[links.drive]`) or a built-in model brings. Strict: unknown keys, wrong types and
//! impossible values are errors that name the key path (`drives.elbow_joint.gear_ratio`)
//! and the 1-based line; a joint the model does not have is an error that lists the
//! joints it has.
//!
//! # Schema
//!
//! ```toml
//! # Drives for ur5_robot.urdf
//! [default]                  # optional: fills every field a [drives.NAME] table leaves out
//! rotor_inertia = 1e-5       # J_m [kg·m²] (motor side), ≥ 0, default 0
//! viscous_friction = 1e-5    # B_m [N·m·s/rad] (motor side), ≥ 0, default 0
//! coulomb_pos = 0.0          # T_c+ [N·m] (motor side), ≥ 0, default 0
//! coulomb_neg = 0.0          # T_c− [N·m] (motor side), ≤ 0 (signed, as the toolbox holds it)
//! torque_constant = 0.1      # optional K_t [N·m/A], > 0
//! back_emf = 0.1             # optional K_b [V·s/rad], > 0
//! resistance = 1.0           # optional R_a [Ω], > 0
//! inductance = 0.0           # optional L_a [H], ≥ 0 (0: neglected)
//! voltage_limit = 48.0       # optional V_max [V], > 0
//! current_limit = 10.0       # optional I_max [A], > 0
//!
//! [drives.shoulder_pan_joint]   # one table per joint, keyed by the joint's name in the model
//! gear_ratio = 101.0            # N = θ_m / q, signed, non-zero (required here or in [default])
//! rotor_inertia = 1.3e-5        # any field of [default] may be given (and wins) here
//!
//! [drives.elbow_joint]
//! gear_ratio = -101.0
//! ```
//!
//! The fields, their names and units are those of [`Drive`] (and of a DH table's
//! `[links.drive]`). Integers are accepted where a number is expected; `inf` and `nan` are
//! rejected. A joint name that is not a bare TOML key is quoted: `[drives."arm/joint.1"]`.
//!
//! # What applying a file does
//!
//! - A joint with a `[drives.NAME]` table gets its drive **modified field by field**: the
//!   fields the table gives, then the `[default]` fields it leaves out, replace those of the
//!   joint's drive (a DH table's or a built-in's); the fields neither gives keep their
//!   value. A table with only `gear_ratio = 50` changes the gear ratio and nothing else.
//! - A joint that has no drive in the model gets one made of the fields given and the
//!   [`Drive`] defaults (0 or absent) for the rest: it then needs a `gear_ratio` (here or in
//!   `[default]`; an error naming the key and the table's line otherwise), and a simulation
//!   needs its K_t and R_a (reported where the scenario's actuators are made).
//! - A joint the file does not list keeps whatever drive it had (a DH table's, or none).
//!   `[default]` applies only to the joints the file lists.
//! - The model's armature N² J_m is updated with each drive ([`Model::set_drive`]).
//! - Drives are keyed by *movable* joint: a URDF's fixed joints are welded into their links
//!   and are not joints of the model, so a drive for one is an error, as is a link's name.
//! - An empty file (or one with only comments) is valid and changes nothing.

use super::toml_span::{cut_to_unknown_key, key_segment, toml_error, Source};
use super::Model;
use crate::actuator::Drive;
use crate::error::{Error, InputError};
use serde::de::{MapAccess, Visitor};
use serde::{Deserialize, Deserializer};
use std::fmt;
use std::path::Path;
use toml::Spanned;

/// The fields of a [`Drive`] as the drives file (and a scenario's `drives.FIELD` keys) name
/// them, in the order of the struct.
pub const DRIVE_FIELDS: [&str; 11] = [
    "rotor_inertia",
    "viscous_friction",
    "coulomb_pos",
    "coulomb_neg",
    "gear_ratio",
    "torque_constant",
    "back_emf",
    "resistance",
    "inductance",
    "voltage_limit",
    "current_limit",
];

/// Field `name` (one of [`DRIVE_FIELDS`]) of `drive`: `None` for an absent optional field
/// or an unknown name.
pub fn drive_field(drive: &Drive, name: &str) -> Option<f64> {
    match name {
        "rotor_inertia" => Some(drive.rotor_inertia),
        "viscous_friction" => Some(drive.viscous_friction),
        "coulomb_pos" => Some(drive.coulomb_pos),
        "coulomb_neg" => Some(drive.coulomb_neg),
        "gear_ratio" => Some(drive.gear_ratio),
        "torque_constant" => drive.torque_constant,
        "back_emf" => drive.back_emf,
        "resistance" => drive.resistance,
        "inductance" => drive.inductance,
        "voltage_limit" => drive.voltage_limit,
        "current_limit" => drive.current_limit,
        _ => None,
    }
}

/// Sets field `name` (one of [`DRIVE_FIELDS`]) of `drive` to `value` (unit of the field);
/// false for an unknown name. The drive is not validated here ([`Drive::validate`]).
pub fn set_drive_field(drive: &mut Drive, name: &str, value: f64) -> bool {
    let slot = match name {
        "rotor_inertia" => &mut drive.rotor_inertia,
        "viscous_friction" => &mut drive.viscous_friction,
        "coulomb_pos" => &mut drive.coulomb_pos,
        "coulomb_neg" => &mut drive.coulomb_neg,
        "gear_ratio" => &mut drive.gear_ratio,
        _ => {
            let opt = match name {
                "torque_constant" => &mut drive.torque_constant,
                "back_emf" => &mut drive.back_emf,
                "resistance" => &mut drive.resistance,
                "inductance" => &mut drive.inductance,
                "voltage_limit" => &mut drive.voltage_limit,
                "current_limit" => &mut drive.current_limit,
                _ => return false,
            };
            *opt = Some(value);
            return true;
        }
    };
    *slot = value;
    true
}

/// A parsed drives file: one drive per joint name, `[default]` already merged in, and the
/// fields each entry gives (which [`apply_drives`] writes into the model's drive). Two
/// files are equal when they give the same drives in the same order, wherever written.
#[derive(Clone, Debug, Default)]
pub struct DrivesFile {
    /// Joint name → the drive its fields make on their own (the fields the table and
    /// `[default]` give, the [`Drive`] defaults for the rest; a gear ratio of 1 when
    /// neither gives one), in file order.
    pub drives: Vec<(String, Drive)>,
    /// The fields each entry gives (parallel to `drives`; [`DrivesFile::new`]: every field).
    given: Vec<Vec<&'static str>>,
    /// 1-based line of each entry's table in the file (parallel to `drives`; may be
    /// shorter when the file was built in code), for [`apply_drives`]'s errors.
    lines: Vec<usize>,
}

impl DrivesFile {
    /// A drives file built in code: joint name → drive, every field given (applying it
    /// replaces the joint's drive; errors in [`apply_drives`] then name no line).
    pub fn new(drives: Vec<(String, Drive)>) -> Self {
        let given = vec![DRIVE_FIELDS.to_vec(); drives.len()];
        Self { drives, given, lines: Vec::new() }
    }

    /// The drive the file's fields make for joint `name` on their own, if it names it.
    pub fn get(&self, name: &str) -> Option<&Drive> {
        self.drives.iter().find(|(n, _)| n == name).map(|(_, d)| d)
    }

    /// The fields the file gives joint `name` (its table's and `[default]`'s), if it
    /// names it.
    pub fn fields(&self, name: &str) -> Option<&[&'static str]> {
        self.drives.iter().position(|(n, _)| n == name).map(|k| self.given[k].as_slice())
    }

    /// Whether the file gives no drive at all.
    pub fn is_empty(&self) -> bool {
        self.drives.is_empty()
    }
}

impl PartialEq for DrivesFile {
    fn eq(&self, other: &Self) -> bool {
        self.drives == other.drives
    }
}

/// Reads a drives file from TOML text (schema in the module docs), merging `[default]`
/// into every `[drives.NAME]` table and validating each drive ([`Drive::validate`]).
/// Errors name the key path and, where known, the 1-based line. The joint names are
/// checked against a model only by [`apply_drives`].
pub fn parse_drives(text: &str) -> Result<DrivesFile, InputError> {
    let raw: RawFile = toml::from_str(text).map_err(|e| cut_to_unknown_key(toml_error(text, &e, &[])))?;
    let src = Source::new(text);
    let default = raw.default.as_ref();
    // an error about field `field` of [default], at the line of its value
    let in_default = |d: &Patch, field: &str, msg: String| {
        let e = InputError::new(format!("default.{field}"), msg);
        match d.field(field) {
            Some(v) => e.at_line(src.line_of(v.span().start)),
            None => e,
        }
    };
    if let Some(d) = default {
        // the defaults alone must be possible values (a placeholder ratio when none is given)
        let n = d.gear_ratio.as_ref().map_or(1.0, |n| *n.get_ref());
        merge(d, None, n).validate().map_err(|(field, m)| in_default(d, field, m))?;
    }
    let mut file = DrivesFile::default();
    for (name, patch) in raw.drives.map(|t| t.0).unwrap_or_default() {
        let key = format!("drives.{}", key_segment(name.get_ref()));
        let header = name.span().start;
        let given = patch.gear_ratio.as_ref().or(default.and_then(|d| d.gear_ratio.as_ref()));
        // no ratio: the model's drive keeps its own (apply_drives refuses a joint without one)
        let gear_ratio = given.map_or(1.0, |n| *n.get_ref());
        let drive = merge(&patch, default, gear_ratio);
        drive.validate().map_err(|(field, m)| match (patch.field(field), default) {
            (Some(v), _) => src.err_at(&format!("{key}.{field}"), m, v.span()),
            (None, Some(d)) => in_default(d, field, format!("{m} (used by {key})")),
            (None, None) => src.err_at(&format!("{key}.{field}"), m, header..header),
        })?;
        let fields = DRIVE_FIELDS
            .iter()
            .copied()
            .filter(|f| patch.field(f).is_some() || default.is_some_and(|d| d.field(f).is_some()))
            .collect();
        file.lines.push(src.line_of(header));
        file.given.push(fields);
        file.drives.push((name.into_inner(), drive));
    }
    Ok(file)
}

const NO_GEAR_RATIO: &str =
    "expected a gear ratio N = θ_m / q (signed, non-zero) in this table or in [default], found none";

/// Reads the drives file at `path` (see [`parse_drives`]).
///
/// Errors: [`Error::Io`] naming the path when the file cannot be read, otherwise
/// [`Error::Input`] with the file (and, where known, the line) set.
pub fn load_drives(path: &Path) -> Result<DrivesFile, Error> {
    let text = crate::error::read_text(path)?;
    parse_drives(&text).map_err(|e| Error::Input(e.in_file(path)))
}

/// Modifies the drive of each joint the file names, field by field (see the module docs):
/// the fields the file gives replace the model's, the others are kept; a joint without a
/// drive gets the one the file's fields make ([`Model::set_drive`] keeps the armature
/// N² J_m in step). Joints the file does not name keep theirs.
///
/// Everything is checked before anything changes: on `Err` (a name that is not a movable
/// joint of the model, listing the model's joints; a joint without a drive in the model
/// and no `gear_ratio` in the file; a merged drive that is not possible, naming the field)
/// the model is untouched. The error has the entry's line but no file; [`load_drives`]'s
/// caller adds it with [`InputError::in_file`].
pub fn apply_drives(model: &mut Model, file: &DrivesFile) -> Result<(), InputError> {
    let mut targets = Vec::with_capacity(file.drives.len());
    for (k, (name, drive)) in file.drives.iter().enumerate() {
        let at_line = |err: InputError| match file.lines.get(k) {
            Some(&line) => err.at_line(line),
            None => err,
        };
        let key = format!("drives.{}", key_segment(name));
        let Some(i) = model.joint_index(name) else {
            let is_link = model.frames().iter().any(|f| &f.name == name);
            let hint = if is_link {
                format!("; '{name}' is a link: drives are keyed by the name of the joint that moves it")
            } else {
                "; a URDF's fixed joints are welded into their links and take no drive".to_string()
            };
            let joints: Vec<&str> = model.joints().iter().map(|j| j.name.as_str()).collect();
            let msg = format!(
                "expected a movable joint of model '{}' ({}), found '{name}'{hint}",
                model.name(),
                if joints.is_empty() { "it has none".to_string() } else { joints.join(", ") }
            );
            return Err(at_line(InputError::new(key, msg)));
        };
        let given = file.given.get(k).map_or(&DRIVE_FIELDS[..], |g| g.as_slice());
        let merged = match &model.joint(i).drive {
            Some(old) => {
                let mut d = old.clone();
                for f in given {
                    match drive_field(drive, f) {
                        Some(v) => set_drive_field(&mut d, f, v),
                        // an optional field given as absent (a drive built in code)
                        None => {
                            clear_field(&mut d, f);
                            true
                        }
                    };
                }
                d
            }
            None if !given.contains(&"gear_ratio") => {
                return Err(at_line(InputError::new(
                    format!("{key}.gear_ratio"),
                    format!("joint '{name}' has no drive in model '{}': {NO_GEAR_RATIO}", model.name()),
                )));
            }
            None => drive.clone(),
        };
        merged.validate().map_err(|(field, m)| {
            at_line(InputError::new(
                format!("{key}.{field}"),
                format!("{m} (the model's drive with this table's fields)"),
            ))
        })?;
        targets.push((i, merged));
    }
    for (i, drive) in targets {
        model.set_drive(i, Some(drive));
    }
    Ok(())
}

/// Makes the optional field `name` absent (the others are left as they are).
fn clear_field(drive: &mut Drive, name: &str) {
    match name {
        "torque_constant" => drive.torque_constant = None,
        "back_emf" => drive.back_emf = None,
        "resistance" => drive.resistance = None,
        "inductance" => drive.inductance = None,
        "voltage_limit" => drive.voltage_limit = None,
        "current_limit" => drive.current_limit = None,
        _ => {}
    }
}

// ---------------------------------------------------------------------------------------
// The schema

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    #[serde(default)]
    default: Option<Patch>,
    #[serde(default)]
    drives: Option<Tables>,
}

/// The `[drives]` table's entries, in file order, each with the place of its key.
/// (Not `Spanned<Patch>`: toml has no span for a table made of dotted keys.)
struct Tables(Vec<(Spanned<String>, Patch)>);

impl<'de> Deserialize<'de> for Tables {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Tables;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a table of drive tables keyed by joint name ([drives.NAME])")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Tables, A::Error> {
                let mut out = Vec::new();
                while let Some(entry) = map.next_entry()? {
                    out.push(entry);
                }
                Ok(Tables(out))
            }
        }
        d.deserialize_map(V)
    }
}

/// One drive table as written: every [`Drive`] field, each optional, with its place.
#[derive(Deserialize)]
#[serde(deny_unknown_fields, expecting = "a drive table (gear_ratio = …, rotor_inertia = …, …)")]
pub(crate) struct Patch {
    rotor_inertia: Option<Spanned<f64>>,
    viscous_friction: Option<Spanned<f64>>,
    coulomb_pos: Option<Spanned<f64>>,
    coulomb_neg: Option<Spanned<f64>>,
    gear_ratio: Option<Spanned<f64>>,
    torque_constant: Option<Spanned<f64>>,
    back_emf: Option<Spanned<f64>>,
    resistance: Option<Spanned<f64>>,
    inductance: Option<Spanned<f64>>,
    voltage_limit: Option<Spanned<f64>>,
    current_limit: Option<Spanned<f64>>,
}

impl Patch {
    /// The field [`Drive::validate`] calls `name`, if the table gives it.
    pub(crate) fn field(&self, name: &str) -> Option<&Spanned<f64>> {
        match name {
            "rotor_inertia" => self.rotor_inertia.as_ref(),
            "viscous_friction" => self.viscous_friction.as_ref(),
            "coulomb_pos" => self.coulomb_pos.as_ref(),
            "coulomb_neg" => self.coulomb_neg.as_ref(),
            "gear_ratio" => self.gear_ratio.as_ref(),
            "torque_constant" => self.torque_constant.as_ref(),
            "back_emf" => self.back_emf.as_ref(),
            "resistance" => self.resistance.as_ref(),
            "inductance" => self.inductance.as_ref(),
            "voltage_limit" => self.voltage_limit.as_ref(),
            "current_limit" => self.current_limit.as_ref(),
            _ => None,
        }
    }
}

/// The drive `patch` gives, its missing fields taken from `default`, then the [`Drive`]
/// defaults (0 or absent).
fn merge(patch: &Patch, default: Option<&Patch>, gear_ratio: f64) -> Drive {
    let pick = |f: fn(&Patch) -> &Option<Spanned<f64>>| {
        f(patch).as_ref().or_else(|| default.and_then(|d| f(d).as_ref())).map(|v| *v.get_ref())
    };
    // exhaustive on purpose: a new `Drive` field must be added to `Patch` too
    Drive {
        rotor_inertia: pick(|p| &p.rotor_inertia).unwrap_or(0.0),
        viscous_friction: pick(|p| &p.viscous_friction).unwrap_or(0.0),
        coulomb_pos: pick(|p| &p.coulomb_pos).unwrap_or(0.0),
        coulomb_neg: pick(|p| &p.coulomb_neg).unwrap_or(0.0),
        gear_ratio,
        torque_constant: pick(|p| &p.torque_constant),
        back_emf: pick(|p| &p.back_emf),
        resistance: pick(|p| &p.resistance),
        inductance: pick(|p| &p.inductance),
        voltage_limit: pick(|p| &p.voltage_limit),
        current_limit: pick(|p| &p.current_limit),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `Patch` knows every field `Drive` serializes, and no other.
    #[test]
    fn patch_fields_match_drive() {
        let mut d = Drive::with_gear(2.0);
        d.torque_constant = Some(1.0);
        d.back_emf = Some(1.0);
        d.resistance = Some(1.0);
        d.inductance = Some(1.0);
        d.voltage_limit = Some(1.0);
        d.current_limit = Some(1.0);
        let json = serde_json::to_value(&d).unwrap();
        let fields: Vec<&String> = json.as_object().unwrap().keys().collect();
        let text: String = fields.iter().map(|f| format!("{f} = 3.0\n")).collect();
        let patch: Patch = toml::from_str(&text).unwrap();
        for f in &fields {
            assert_eq!(patch.field(f).map(|v| *v.get_ref()), Some(3.0), "{f}");
        }
    }
}
