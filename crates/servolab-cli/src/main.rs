//! `servolab`: parses, validates, dispatches. No numerics here (STYLE.md §10).

mod args;
mod cmd_bench;
mod cmd_compare;
mod cmd_couple;
mod cmd_demo;
mod cmd_dynamics;
mod cmd_ik;
mod cmd_joints;
mod cmd_lab;
mod cmd_linearize;
mod cmd_model;
mod cmd_montecarlo;
mod cmd_playback;
mod cmd_run;
mod cmd_sweep;
mod cmd_teach;
mod cmd_tune;
// the test binary's global allocator counts, for the allocation-free tests
#[cfg(test)]
#[path = "../../servolab/tests/common/counting_alloc.rs"]
mod counting_alloc;
mod interrupt;
mod output;

use anyhow::Result;
use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Robot joint control, from dynamics and motors to gains, simulation and report.
#[derive(Parser)]
#[command(name = "servolab", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Summary of a model: joints, limits, links, masses, DoF.
    Model(cmd_model::Args),
    /// Rigid-body dynamics τ, D, C, g (and q̈) for states read as JSON lines.
    Dynamics(cmd_dynamics::Args),
    /// Nanoseconds per call of the core algorithms.
    Bench(cmd_bench::Args),
    /// Inverse kinematics: joint angles that put a frame at a position or pose.
    Ik(cmd_ik::Args),
    /// PD/PID design of one joint: gains from ζ and ω, poles, Routh bound, e_ss, step
    /// metrics, voltage.
    Tune(Box<cmd_tune::Args>),
    /// The independent-joint model of every joint: J_eff over the workspace, rotor share,
    /// B_eff, K.
    Joints(cmd_joints::Args),
    /// The closed loop of a scenario (robot, drives, P/PD/PID) linearized exactly at a pose:
    /// A, B, its eigenvalues beside each joint's designed poles, the worst damping ratio.
    Linearize(cmd_linearize::Args),
    /// How good is the independent-joint design? The coupled loop linearized at random poses
    /// and along a gear-ratio sweep, against the design: damping, pole shifts, plots.
    Couple(cmd_couple::Args),
    /// Simulate a scenario: summary table, trace.csv, summary.json, plots, report.html.
    Run(cmd_run::Args),
    /// Sweep gains or any numeric key of a scenario: every variant of the grid in parallel,
    /// a table, family plots, summary.json, report.html.
    Sweep(cmd_sweep::Args),
    /// Monte-Carlo robustness study: N variants with keys drawn from normal or uniform
    /// distributions, run in parallel; the spread of the metrics (mean, sd, percentiles),
    /// histograms, family plots, summary.json, report.html.
    Montecarlo(cmd_montecarlo::Args),
    /// Compare controllers on one scenario: PID and the model-based laws on the same path,
    /// in parallel, and the same path at growing speed; tracking metrics, overlaid errors
    /// and voltages, compare.json, report.html.
    Compare(cmd_compare::Args),
    /// Play a taught program back on the simulated robot: per point arrival, joint and tool
    /// error, peak voltage, reached; trace, plots, report.html.
    Playback(cmd_playback::Args),
    /// The teach pendant: jog the robot joint by joint or the tool in x/y/z, record points,
    /// save a program for `playback` (commands on a terminal or piped on stdin).
    Teach(cmd_teach::Args),
    /// The browser lab: a local web page to design a joint, run, sweep, compare, teach and
    /// play back, over a JSON API with the keys of `--json` (until Ctrl-C).
    Lab(cmd_lab::Args),
    /// The main job with no input files: the lecture's study on the Puma 560, predicted and
    /// simulated, with a report.
    Demo(cmd_demo::Args),
}

/// A failure of the run itself (exit code 1), as opposed to bad input (exit code 2).
#[derive(Debug)]
pub struct RunFailed(pub String);

impl std::fmt::Display for RunFailed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for RunFailed {}

/// `text`'s non-empty lines joined by "; ": an error is one line on stderr.
fn one_line(text: &str) -> String {
    text.lines().map(str::trim).filter(|l| !l.is_empty()).collect::<Vec<_>>().join("; ")
}

/// clap's usage error as one line: the message and its tips (`error: invalid value 'x' for
/// '--omega <OMEGA>': …`, `error: the following required arguments were not provided:
/// --omega <OMEGA>`), without the usage block that follows.
fn usage_error_line(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let mut line = String::new();
    for part in text.lines().map(str::trim).filter(|l| !l.is_empty()) {
        if part.starts_with("Usage:") || part.starts_with("For more information") {
            break;
        }
        // clap's "tip: to pass '-x' as a value, use '-- -x'": no servolab command takes a
        // value that way, so the tip misleads
        if part.starts_with("tip: to pass '") && part.contains("as a value, use '-- ") {
            continue;
        }
        if !line.is_empty() {
            line.push_str(if line.ends_with(':') { " " } else { "; " });
        }
        line.push_str(part);
    }
    line
}

fn main() -> ExitCode {
    // a negative number is a value wherever one is expected (`--joint -2` is a bad joint, not
    // an unknown flag with clap's tip "to pass '-2' as a value, use '-- -2'")
    let parsed = <Cli as clap::CommandFactory>::command()
        .mut_subcommands(|s| s.allow_negative_numbers(true))
        .try_get_matches()
        .and_then(|m| <Cli as clap::FromArgMatches>::from_arg_matches(&m));
    let cli = match parsed {
        Ok(cli) => cli,
        Err(e) => {
            // --help, --version and a bare `servolab` print their text; a usage error is one line
            let help = e.kind() == clap::error::ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand;
            if e.use_stderr() && !help {
                eprintln!("{}", usage_error_line(&e));
            } else {
                let _ = e.print();
            }
            return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
        }
    };
    let result: Result<()> = match cli.command {
        Command::Model(a) => cmd_model::run(a),
        Command::Dynamics(a) => cmd_dynamics::run(a),
        Command::Bench(a) => cmd_bench::run(a),
        Command::Ik(a) => cmd_ik::run(a),
        Command::Tune(a) => cmd_tune::run(*a),
        Command::Joints(a) => cmd_joints::run(a),
        Command::Linearize(a) => cmd_linearize::run(a),
        Command::Couple(a) => cmd_couple::run(a),
        Command::Run(a) => cmd_run::run(a),
        Command::Sweep(a) => cmd_sweep::run(a),
        Command::Montecarlo(a) => cmd_montecarlo::run(a),
        Command::Compare(a) => cmd_compare::run(a),
        Command::Playback(a) => cmd_playback::run(a),
        Command::Teach(a) => cmd_teach::run(a),
        Command::Demo(a) => cmd_demo::run(a),
        Command::Lab(a) => cmd_lab::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.downcast_ref::<interrupt::Interrupted>().is_some() => {
            eprintln!("{e}");
            ExitCode::from(interrupt::EXIT_CODE)
        }
        Err(e) => {
            // one line: the error and its causes
            let mut msg = format!("error: {e}");
            for cause in e.chain().skip(1) {
                // a typed error that wraps its source prints it already
                let c = cause.to_string();
                if !msg.contains(&c) {
                    msg.push_str(&format!(": {c}"));
                }
            }
            eprintln!("{}", one_line(&msg));
            if e.downcast_ref::<RunFailed>().is_some() {
                ExitCode::from(1)
            } else {
                ExitCode::from(2)
            }
        }
    }
}
