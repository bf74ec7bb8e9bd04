//! One entry point for every model source: a `.urdf` file, a DH `.toml` file, or
//! `builtin:NAME`, optionally with a drives file ([`super::drives`]) applied on top.

use super::{builtin, dh, drives, urdf, InertiaCheck, Model};
use crate::error::{Error, InputError};
use crate::spatial::Vec3;
use std::path::{Path, PathBuf};

/// Options that apply to every model source. Build with `..Default::default()` so that
/// new options do not break the literal.
#[derive(Clone, Debug, Default)]
pub struct LoadOptions {
    /// Gravity in the base frame [m/s²]; `None`: the source's value, else (0, 0, −9.81).
    pub gravity: Option<Vec3>,
    /// A drives file (TOML, schema in [`super::drives`]) whose tables modify, field by
    /// field, the drives of the joints it names, after the model is built; `None`: the
    /// source's drives only.
    pub drives: Option<PathBuf>,
    /// What to refuse, warn about or accept among the links' inertias (URDF and DH files;
    /// the built-ins are sound). Warnings land in [`Model::warnings`].
    pub inertia_check: InertiaCheck,
}

/// Loads a model from `spec`: `builtin:NAME`, a path ending in `.urdf` (or holding XML),
/// or a DH table `.toml`; then applies `opts` (gravity, drives file).
///
/// Errors about the drives file name that file (and the line), not the model's.
pub fn load(spec: &str, opts: &LoadOptions) -> Result<Model, Error> {
    let mut model = if let Some(name) = spec.strip_prefix("builtin:") {
        builtin::load(name)?
    } else {
        let path = Path::new(spec);
        let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("urdf") | Some("xml") => {
                let urdf_opts = urdf::UrdfOptions {
                    gravity: opts.gravity,
                    inertia_check: opts.inertia_check,
                    ..Default::default()
                };
                urdf::load_urdf(path, &urdf_opts)?
            }
            Some("toml") => dh::load_dh_checked(path, opts.inertia_check)?,
            _ => {
                return Err(InputError::new(
                    spec,
                    "expected a model: a .urdf file, a DH table .toml file, or builtin:NAME (builtin:puma560, …)",
                )
                .into())
            }
        }
    };
    if let Some(g) = opts.gravity {
        model.set_gravity(g);
    }
    if let Some(path) = &opts.drives {
        let file = drives::load_drives(path)?;
        drives::apply_drives(&mut model, &file).map_err(|e| Error::Input(e.in_file(path)))?;
    }
    Ok(model)
}
