//! `servolab run SCENARIO.toml [--out DIR]`: simulate, print the summary table, write the
//! trace, the summary, the plots and the report.

use crate::output::{file_safe, print};
use crate::RunFailed;
use anyhow::Result;
use servolab::report::run::{self as report, run_json, summary_text};
use servolab::scenario::{load_scenario, Scenario};
use servolab::sim::{RunOutput, Simulator};
use servolab::study::design_warnings;
use servolab::study::{summarize, JointSummary};
use std::path::{Path, PathBuf};

/// `servolab run`
#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (TOML; schema in the README and crates/servolab/src/scenario).
    pub scenario: PathBuf,
    /// Output directory (default: out/NAME, NAME the scenario's name).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print the summary as JSON instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// Writes trace.csv, summary.json, the plots and report.html into `dir`.
pub fn write_outputs(dir: &Path, s: &Scenario, out: &RunOutput, rows: &[JointSummary]) -> Result<()> {
    crate::output::write_all(dir, &report::files(s, out, rows)?)
}

pub fn run(a: Args) -> Result<()> {
    // Ctrl-C or SIGTERM stops the run at its next control sample; what ran is written, as a
    // divergence's trace is (see crate::interrupt)
    let cancel = crate::interrupt::flag();
    let s = load_scenario(&a.scenario)?;
    crate::args::print_warnings(&s.model);
    for w in design_warnings(&s) {
        eprintln!("warning: {w}");
    }
    let dir = a.out.clone().unwrap_or_else(|| PathBuf::from("out").join(file_safe(&s.name)));
    crate::output::check_dir(&dir)?; // before the simulation, not after
    let out = Simulator::new(&s).run_cancellable(cancel);
    let rows = summarize(&s, &out);
    write_outputs(&dir, &s, &out, &rows)?;
    if a.json {
        print(&format!("{}\n", serde_json::to_string_pretty(&run_json(&s.name, &s, &out, &rows))?));
    } else {
        let mut text = format!(
            "{}: {} s of {} ({})\n\n",
            s.name,
            s.simulation.duration,
            s.model.name(),
            s.simulation.integrator.name()
        );
        text += &summary_text(&rows);
        text += &format!("\nwrote {}/trace.csv, summary.json, plots and report.html\n", dir.display());
        print(&text);
    }
    if let Some(f) = out.failure.as_ref().filter(|f| f.is_interruption()) {
        return Err(crate::interrupt::Interrupted(format!(
            "interrupted at t = {} s of {} s: wrote the run up to then ({}/trace.csv, summary.json, plots and \
             report.html)",
            servolab::format::format_sig(f.time, 6),
            servolab::format::format_sig(s.simulation.duration, 6),
            dir.display()
        ))
        .into());
    }
    if let Some(f) = &out.failure {
        return Err(
            RunFailed(format!("the simulation diverged {f} (the trace up to then is in {})", dir.display())).into()
        );
    }
    Ok(())
}
