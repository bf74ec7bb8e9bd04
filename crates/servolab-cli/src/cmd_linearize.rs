//! `servolab linearize SCENARIO [--at Q1,…] [--json]`: the scenario's closed loop (robot,
//! drives, P/PD/PID) linearized exactly at a pose; its eigenvalues beside the poles the design
//! placed for each joint alone.

use crate::args::parse_list;
use crate::output::print;
use anyhow::Result;
use servolab::report::couple as report;
use servolab::scenario::load_scenario;
use servolab::study::couple::linearize_scenario;
use std::path::PathBuf;

/// `servolab linearize`
#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (TOML): model, drives, controller (p, pd or pid).
    pub scenario: PathBuf,
    /// The pose to linearize at, one number per joint [rad or m] (default: the scenario's
    /// initial pose).
    #[arg(long, value_name = "Q1,…", allow_hyphen_values = true)]
    pub at: Option<String>,
    /// Print one JSON object: states, A, B (row-major), eigenvalues and independent_poles
    /// ([re, im]), min_damping_ratio, and more.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: Args) -> Result<()> {
    let at = a.at.as_deref().map(|t| parse_list(t).map_err(|e| anyhow::anyhow!("--at: {e}"))).transpose()?;
    let s = load_scenario(&a.scenario)?;
    crate::args::print_warnings(&s.model);
    let cl = linearize_scenario(&s, at.as_deref()).map_err(|e| {
        // the pose is a flag here
        if e.item == "at" || e.item.starts_with("at[") {
            anyhow::anyhow!("--{}: {}", e.item, e.message)
        } else {
            anyhow::anyhow!("{}: {e}", a.scenario.display())
        }
    })?;
    let at = at.unwrap_or_else(|| s.initial_q.clone());
    if a.json {
        print(&format!(
            "{}\n",
            serde_json::to_string_pretty(&report::linearize_json(&cl, s.controller.kind.name(), &at))?
        ));
    } else {
        let title = format!(
            "{} ({}, {}) at q = [{}]",
            s.name,
            s.model.name(),
            s.controller.kind.name(),
            crate::args::list_text(&at)
        );
        print(&report::linearize_text(&cl, &title));
    }
    Ok(())
}
