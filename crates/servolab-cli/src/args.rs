//! What several commands parse the same way: number lists, vectors, `--inertia-check`,
//! and loading MODEL with its options (warnings and notes said once on stderr).

use anyhow::{bail, Result};
use servolab::joint;
use servolab::model::{load, InertiaCheck, LoadOptions, Model};

pub use servolab::format::parse_list;

/// Parses `x,y,z`.
pub fn parse_vec3(s: &str) -> Result<[f64; 3], String> {
    let v = parse_list(s)?;
    <[f64; 3]>::try_from(v.as_slice()).map_err(|_| format!("expected three numbers x,y,z, found {}", v.len()))
}

/// `v` as `a, b, c` with 4 decimals.
pub fn list_text(v: &[f64]) -> String {
    v.iter().map(|x| format!("{x:.4}")).collect::<Vec<_>>().join(", ")
}

/// `--inertia-check`, on every command that loads a model.
#[derive(clap::Args, Clone, Copy, Debug)]
pub struct InertiaArg {
    /// How link inertias are checked: `default` refuses what cannot be simulated (negative
    /// mass, an indefinite tensor) and loads what is physically impossible but simulates
    /// (triangle inequality broken, mass 0 with a tensor) with a warning; `strict` refuses
    /// both, `warn` loads both with warnings, `off` loads both silently.
    #[arg(long = "inertia-check", value_name = "POLICY", default_value = "default", value_parser = parse_inertia_check)]
    pub inertia_check: InertiaCheck,
}

fn parse_inertia_check(s: &str) -> Result<InertiaCheck, String> {
    InertiaCheck::parse(s).ok_or_else(|| format!("expected default, strict, warn or off, found '{s}'"))
}

/// Loads MODEL with the common options (gravity, a drives file, the inertia check) and
/// says on stderr what the loader accepted with a warning.
pub fn load_model(
    spec: &str,
    gravity: Option<[f64; 3]>,
    drives: Option<&std::path::Path>,
    inertia: InertiaArg,
) -> Result<Model> {
    let opts = LoadOptions {
        gravity: gravity.map(Into::into),
        drives: drives.map(Into::into),
        inertia_check: inertia.inertia_check,
    };
    let model = load(spec, &opts)?;
    print_warnings(&model);
    for j in model.joints() {
        if let Some(note) = &j.note {
            eprintln!("note: joint '{}': {note}", j.name);
        }
    }
    Ok(model)
}

/// One stderr line per problem the model's loader accepted.
pub fn print_warnings(model: &Model) {
    for w in model.warnings() {
        eprintln!("warning: {w}");
    }
}

/// `--samples`: 1 … [`joint::MAX_SAMPLES`].
pub fn samples(n: usize) -> Result<usize> {
    if (1..=joint::MAX_SAMPLES).contains(&n) {
        Ok(n)
    } else {
        bail!("--samples: expected a count from 1 to at most {}, found {n}", joint::MAX_SAMPLES)
    }
}
