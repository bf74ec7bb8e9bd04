//! `[payload]`: a mass welded to a frame of the model, before anything reads the inertias.

use super::check::{finite, table_line, vec3, Ctx};
use super::defaults::DEFAULTS;
use super::{raw, PayloadSettings};
use crate::error::InputError;
use crate::model::payload::add_payload;
use crate::model::Model;
use crate::spatial::{Mat3, Vec3};
use toml::Spanned;

/// The payload as welded: what a controller's believed payload is scaled from.
pub(super) struct Welded {
    /// Index of the frame it is welded to.
    pub(super) frame: usize,
    /// Mass [kg].
    pub(super) mass: f64,
    /// Centre of mass in the frame [m].
    pub(super) com: Vec3,
    /// Inertia about the centre of mass, in the frame [kg·m²].
    pub(super) inertia: Mat3,
}

pub(super) fn payload(
    cx: &Ctx,
    model: &mut Model,
    p: &raw::RawPayload,
) -> Result<(PayloadSettings, Welded), InputError> {
    let Some(mass_v) = &p.mass else {
        return Err(cx.at_table("payload.mass", "expected mass = … [kg] ≥ 0 in [payload], found none", "payload"));
    };
    let mass = finite(cx, "payload.mass", mass_v)?;
    let com = match &p.com {
        Some(c) => vec3(cx, "payload.com", c)?,
        None => DEFAULTS.payload_com,
    };
    let inertia = match &p.inertia {
        None => Mat3::zeros(),
        Some(v) => match v.get_ref()[..] {
            _ if v.get_ref().iter().any(|x| !x.is_finite()) => {
                return Err(cx.at("payload.inertia", "expected finite numbers", v));
            }
            [ixx, iyy, izz] => Mat3::from_diagonal(&Vec3::new(ixx, iyy, izz)),
            [ixx, iyy, izz, ixy, iyz, ixz] => Mat3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz),
            _ => {
                return Err(cx.at(
                    "payload.inertia",
                    format!(
                        "expected 3 numbers [Ixx, Iyy, Izz] or 6 [Ixx, Iyy, Izz, Ixy, Iyz, Ixz], found a list of {}",
                        v.get_ref().len()
                    ),
                    v,
                ))
            }
        },
    };
    let frame = frame_index(cx, model, "payload.frame", p.frame.as_ref(), "payload")?;
    add_payload(model, frame, mass, Vec3::from(com), inertia).map_err(|e| {
        let line = match e.item.as_str() {
            "payload.mass" => Some(mass_v.span()),
            "payload.com" => p.com.as_ref().map(|v| v.span()),
            "payload.inertia" => p.inertia.as_ref().map(|v| v.span()),
            _ => p.frame.as_ref().map(|v| v.span()),
        };
        match line {
            Some(s) => e.at_line(cx.src.line_of(s.start)),
            None => e.at_line(table_line(cx.text, "payload")),
        }
    })?;
    let welded = Welded { frame, mass, com: Vec3::from(com), inertia };
    Ok((PayloadSettings { frame: model.frames()[frame].name.clone(), mass, com }, welded))
}

/// The frame named by `v`, or the model's default tool frame.
pub(super) fn frame_index(
    cx: &Ctx,
    model: &Model,
    key: &str,
    v: Option<&Spanned<String>>,
    table: &str,
) -> Result<usize, InputError> {
    let Some(v) = v else {
        if model.frames().is_empty() {
            return Err(cx.at_table(key, "expected a frame name; the model has no frames", table));
        }
        return Ok(model.default_tool_frame());
    };
    model.frame_index(v.get_ref()).ok_or_else(|| {
        let names: Vec<&str> = model.frames().iter().map(|f| f.name.as_str()).collect();
        cx.at(
            key,
            format!("expected a frame of model '{}' ({}), found '{}'", model.name(), names.join(", "), v.get_ref()),
            v,
        )
    })
}
