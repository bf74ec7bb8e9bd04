//! The scenario file as written: every key optional (the resolver in `super` says what is
//! required, with the line), every leaf value with its place in the text, unknown keys
//! rejected by serde (whose message lists the allowed keys).

use crate::model::drives::{Patch, DRIVE_FIELDS};
use serde::de::{self, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer};
use std::fmt;
use toml::Spanned;

/// A leaf value and where it is written.
pub(super) type S<T> = Option<Spanned<T>>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawScenario {
    pub name: S<String>,
    pub model: S<String>,
    /// `[plant]`: a bare plant K / (J s² + B s) instead of a model.
    pub plant: Option<RawPlant>,
    /// A drives file's path, or a `[drives]` table.
    pub drives: Option<RawDrives>,
    pub gravity: S<Vec<f64>>,
    pub inertia_check: S<String>,
    pub simulation: Option<RawSimulation>,
    pub initial: Option<RawInitial>,
    pub controller: Option<RawController>,
    pub reference: Option<RawReference>,
    pub disturbance: Option<RawDisturbance>,
    pub payload: Option<RawPayload>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawSimulation {
    pub duration: S<f64>,
    pub dt: S<f64>,
    pub integrator: S<String>,
    pub rtol: S<f64>,
    pub atol: S<f64>,
    pub control_rate: S<NumOrStr>,
    pub record_rate: S<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawInitial {
    pub q: S<PerJoint>,
    pub qd: S<PerJoint>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawController {
    #[serde(rename = "type")]
    pub kind: S<String>,
    pub derivative: S<String>,
    pub derivative_filter: S<f64>,
    pub anti_windup: S<String>,
    pub tracking_time: S<f64>,
    pub kp: S<PerJoint>,
    pub kd: S<PerJoint>,
    pub ki: S<PerJoint>,
    pub tune: Option<RawTune>,
    /// `[controller.model]`: the model-based controller's own model.
    pub model: Option<RawControllerModel>,
    /// `[controller.lqr]`: the LQR's weights.
    pub lqr: Option<RawLqr>,
}

/// `[controller.lqr]`: Q = diag(q_pos, q_vel) and R = r, or Bryson's rule.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawLqr {
    pub q: S<Vec<f64>>,
    pub q_pos: S<PerJoint>,
    pub q_vel: S<PerJoint>,
    pub r: S<PerJoint>,
    pub max_error: S<PerJoint>,
    pub max_velocity_error: S<PerJoint>,
    pub max_voltage: S<PerJoint>,
    pub coupled: S<bool>,
    pub at: S<PerJoint>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawControllerModel {
    pub mass_scale: S<f64>,
    pub payload_mass: S<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawTune {
    pub omega: S<PerJoint>,
    pub zeta: S<PerJoint>,
    pub inertia_at: S<String>,
    pub ki_margin: S<PerJoint>,
    pub samples: S<i64>,
    pub seed: S<i64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawReference {
    #[serde(rename = "type")]
    pub kind: S<String>,
    pub target: S<PerJoint>,
    pub at: S<f64>,
    pub duration: S<f64>,
    pub max_velocity: S<PerJoint>,
    pub max_acceleration: S<PerJoint>,
    pub blend: S<f64>,
    /// Via points, each with its place (for `reference.points[j]` errors).
    pub points: S<Vec<Spanned<PerJoint>>>,
    pub segment_times: S<Vec<f64>>,
    pub acceleration_time: S<f64>,
    pub cartesian: Option<RawCartesian>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawCartesian {
    pub position: S<Vec<f64>>,
    pub rpy: S<Vec<f64>>,
    pub frame: S<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawDisturbance {
    pub torque: S<PerJoint>,
    pub start: S<f64>,
    pub sine_amplitude: S<PerJoint>,
    pub sine_frequency: S<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawPayload {
    pub mass: S<f64>,
    pub com: S<Vec<f64>>,
    pub inertia: S<Vec<f64>>,
    pub frame: S<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawPlant {
    pub inertia: S<f64>,
    pub damping: S<f64>,
    pub gain: S<f64>,
    pub voltage_limit: S<f64>,
    pub gear_ratio: S<f64>,
}

/// `drives = "FILE"` or a `[drives]` table.
pub(super) enum RawDrives {
    /// A drives file's path (its place is found in the text: a string has no span here).
    File(String),
    /// `[drives]`: fields for every joint, per-joint tables, a file, the Coulomb scale.
    Table(RawDrivesTable),
}

/// The scenario's `[drives]` table as written.
#[derive(Default)]
pub(super) struct RawDrivesTable {
    /// `file = "…"`: a drives file applied first.
    pub file: S<String>,
    /// `coulomb_scale = …`: a factor on every joint's T_c±.
    pub coulomb_scale: S<f64>,
    /// `FIELD = number or per-joint list`, in file order.
    pub fields: Vec<(&'static str, Spanned<PerJoint>)>,
    /// `[drives.JOINT]` tables (a joint's name or number), in file order.
    pub joints: Vec<(Spanned<String>, Patch)>,
}

impl<'de> Deserialize<'de> for RawDrives {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = RawDrives;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str(
                    "a drives file's path or a [drives] table (file, coulomb_scale, drive fields, joint tables)",
                )
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<RawDrives, E> {
                Ok(RawDrives::File(v.to_string()))
            }
            fn visit_map<A: de::MapAccess<'de>>(self, mut map: A) -> Result<RawDrives, A::Error> {
                let mut t = RawDrivesTable::default();
                while let Some(key) = map.next_key::<Spanned<String>>()? {
                    match key.get_ref().as_str() {
                        "file" => t.file = Some(map.next_value()?),
                        "coulomb_scale" => t.coulomb_scale = Some(map.next_value()?),
                        k => match DRIVE_FIELDS.iter().find(|f| **f == k) {
                            Some(f) => t.fields.push((f, map.next_value()?)),
                            None => t.joints.push((key, map.next_value()?)),
                        },
                    }
                }
                Ok(RawDrives::Table(t))
            }
        }
        d.deserialize_any(V)
    }
}

/// A per-joint value: one number for every joint, or a list of one number per joint.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum PerJoint {
    All(f64),
    Each(Vec<f64>),
}

impl<'de> Deserialize<'de> for PerJoint {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = PerJoint;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number (for every joint) or a list of numbers (one per joint)")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<PerJoint, E> {
                Ok(PerJoint::All(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<PerJoint, E> {
                Ok(PerJoint::All(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<PerJoint, E> {
                Ok(PerJoint::All(v as f64))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<PerJoint, A::Error> {
                let mut out = Vec::new();
                while let Some(x) = seq.next_element::<f64>()? {
                    out.push(x);
                }
                Ok(PerJoint::Each(out))
            }
        }
        d.deserialize_any(V)
    }
}

/// A number or a string (`control_rate = 1000.0` or `"continuous"`).
#[derive(Clone, Debug, PartialEq)]
pub(super) enum NumOrStr {
    Num(f64),
    Str(String),
}

impl<'de> Deserialize<'de> for NumOrStr {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = NumOrStr;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number or a string")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<NumOrStr, E> {
                Ok(NumOrStr::Num(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<NumOrStr, E> {
                Ok(NumOrStr::Num(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<NumOrStr, E> {
                Ok(NumOrStr::Num(v as f64))
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<NumOrStr, E> {
                Ok(NumOrStr::Str(v.to_string()))
            }
        }
        d.deserialize_any(V)
    }
}
