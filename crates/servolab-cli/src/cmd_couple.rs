//! `servolab couple MODEL --drives FILE --omega W [--zeta Z] [--samples N] [--seed S]
//! [--out DIR] [--json]`: how good the independent-joint design is on this robot — the
//! coupled loop linearized at random poses and along a gear-ratio sweep, against the design.

use crate::args::{load_model, parse_list, samples};
use crate::output::{print, Set};
use anyhow::{anyhow, Result};
use servolab::control::ControllerKind;
use servolab::report::couple as report;
use servolab::study::couple::{couple, CoupleOptions};
use std::path::PathBuf;

/// `servolab couple`
#[derive(clap::Args)]
pub struct Args {
    /// A .urdf file, a DH table .toml file, or builtin:NAME.
    pub model: String,
    #[command(flatten)]
    pub check: crate::args::InertiaArg,
    /// A drives file for the model's joints.
    #[arg(long)]
    pub drives: Option<PathBuf>,
    /// Design ω [rad/s] of every joint.
    #[arg(long, allow_hyphen_values = true)]
    pub omega: f64,
    /// Design ζ of every joint.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub zeta: f64,
    /// The controller on every joint: p, pd or pid.
    #[arg(long, default_value = "pd")]
    pub controller: String,
    /// Random poses within the joint limits (1 … 1000000).
    #[arg(long, default_value_t = 200, allow_hyphen_values = true)]
    pub samples: usize,
    /// Seed of the poses and of the design's workspace sample.
    #[arg(long, default_value_t = 1, allow_hyphen_values = true)]
    pub seed: u64,
    /// The gear ratios |N| of the sweep (every drive's, re-tuned at each).
    #[arg(long, value_name = "N1,…", allow_hyphen_values = true)]
    pub gear_ratios: Option<String>,
    /// The pose of the nominal comparison and of the sweep (default: 0 within the limits).
    #[arg(long, value_name = "Q1,…", allow_hyphen_values = true)]
    pub at: Option<String>,
    /// Output directory for the plots, couple.json and report.html (default: out/MODEL-couple).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print couple.json instead of the tables.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: Args) -> Result<()> {
    samples(a.samples)?;
    let list = |flag: &str, t: &Option<String>| {
        t.as_deref().map(|t| parse_list(t).map_err(|e| anyhow!("--{flag}: {e}"))).transpose()
    };
    let at = list("at", &a.at)?;
    let gear_ratios = list("gear-ratios", &a.gear_ratios)?;
    let kind = ControllerKind::parse(&a.controller)
        .filter(|k| k.is_independent())
        .ok_or_else(|| anyhow!("--controller: expected p, pd or pid, found '{}'", a.controller))?;
    let model = load_model(&a.model, None, a.drives.as_deref(), a.check)?;
    let mut opts = CoupleOptions::new(a.omega);
    opts.kind = kind;
    opts.zeta = a.zeta;
    opts.samples = a.samples;
    opts.seed = a.seed;
    opts.at = at;
    if let Some(g) = gear_ratios {
        opts.gear_ratios = g;
    }
    let dir = a
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(format!("{}-couple", crate::output::file_safe(model.name()))));
    crate::output::check_dir(&dir)?;
    let study = couple(&model, &opts).map_err(|e| {
        // the options are flags here
        let flag = e.item.split('[').next().unwrap_or("").replace('_', "-");
        if ["omega", "zeta", "samples", "gear-ratios", "at", "controller"].contains(&flag.as_str()) {
            anyhow!("--{}: {}", e.item.replace('_', "-"), e.message)
        } else {
            anyhow!("{e}")
        }
    })?;
    // one set: a second run into the directory waits, a previous set's leftovers go
    let mut set = Set::open(&dir)?;
    for chart in &report::charts(&study) {
        set.chart(chart)?;
    }
    let json = format!("{}\n", serde_json::to_string_pretty(&report::json(&study))?);
    set.write("couple.json", json.as_bytes())?;
    let html = report::html(&study).map_err(|e| anyhow!("report: {e}"))?;
    set.write("report.html", html.as_bytes())?;
    set.finish()?;
    if a.json {
        print(&json);
    } else {
        print(&format!("{}\nwrote {}/couple.json, plots and report.html\n", report::text(&study), dir.display()));
    }
    Ok(())
}
