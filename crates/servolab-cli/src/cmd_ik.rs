//! `servolab ik MODEL --target X,Y,Z[,ROLL,PITCH,YAW] [--frame NAME] [--seed Q1,Q2,…] [--json]`

use crate::args::load_model;
use crate::args::parse_list;
use crate::output::print;
use crate::RunFailed;
use anyhow::Result;
use servolab::ik::{solve_query, IkQuery};
use servolab::report::ik as report;

/// `servolab ik`
#[derive(clap::Args)]
pub struct Args {
    /// A .urdf file, a DH table .toml file, or builtin:NAME.
    pub model: String,
    #[command(flatten)]
    pub check: crate::args::InertiaArg,
    /// Target in the base frame: X,Y,Z [m] for a position, or X,Y,Z,ROLL,PITCH,YAW [rad]
    /// for a pose (URDF's R = Rz(yaw)·Ry(pitch)·Rx(roll)).
    #[arg(long, allow_hyphen_values = true)]
    pub target: String,
    /// The frame to place (default: the last link or tool of the chain).
    #[arg(long)]
    pub frame: Option<String>,
    /// Start configuration, one value per joint (default: 0, moved into the limits).
    #[arg(long, allow_hyphen_values = true)]
    pub seed: Option<String>,
    /// Print {"q", "reached", "position_error", "orientation_error", "iterations", "frame"},
    /// and "diagnosis" (why, in one line) when the target is not reached.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: Args) -> Result<()> {
    let model = load_model(&a.model, None, None, a.check)?;
    let target = parse_list(&a.target).map_err(|m| anyhow::anyhow!("--target: {m}"))?;
    let seed = a.seed.as_deref().map(parse_list).transpose().map_err(|m| anyhow::anyhow!("--seed: {m}"))?;
    let query = IkQuery { target: &target, frame: a.frame.as_deref(), seed: seed.as_deref() };
    // the library names the query's part; on the command line that is the flag
    let answer = solve_query(&model, &query).map_err(|e| anyhow::anyhow!("--{}: {}", e.item, e.message))?;
    if a.json {
        print(&format!("{}\n", report::json(&model, &answer)));
    } else {
        print(&report::text(&model, &answer));
    }
    match answer.diagnosis {
        Some(d) => Err(RunFailed(format!("target not reached: {d}")).into()),
        None => Ok(()),
    }
}
