//! `servolab joints`: the independent-joint model of every joint over the workspace.

use crate::args::{load_model, samples};
use crate::output::print;
use anyhow::Result;
use servolab::joint;
use servolab::report::joints;
use std::path::PathBuf;

/// `servolab joints`
#[derive(clap::Args)]
pub struct Args {
    /// A .urdf file, a DH table .toml file, or builtin:NAME.
    pub model: String,
    #[command(flatten)]
    pub check: crate::args::InertiaArg,
    /// Workspace samples (1 … 1000000).
    #[arg(long, default_value_t = 1000, allow_hyphen_values = true)]
    pub samples: usize,
    /// Seed of the sampling.
    #[arg(long, default_value_t = 1, allow_hyphen_values = true)]
    pub seed: u64,
    /// A drives file for the model's joints.
    #[arg(long)]
    pub drives: Option<PathBuf>,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// With --json, print each joint's extreme configurations (`q_min`, `q_max`) on any model;
    /// by default only up to 64 joints (`configurations_omitted` says which).
    #[arg(long)]
    pub configurations: bool,
}

pub fn run(a: Args) -> Result<()> {
    print(&report(&a)?);
    Ok(())
}

/// The `joints` table (or JSON when `a.json`).
fn report(a: &Args) -> Result<String> {
    samples(a.samples)?;
    let model = load_model(&a.model, None, a.drives.as_deref(), a.check)?;
    let configurations = a.json && (a.configurations || model.nv() <= joint::SURVEY_CONFIGURATIONS_MAX_JOINTS);
    let survey = joint::survey_with(&model, a.samples, a.seed, configurations);
    Ok(if a.json {
        format!("{}\n", serde_json::to_string_pretty(&joints::json(&survey))?)
    } else {
        joints::text(&survey)
    })
}
