//! `servolab montecarlo SCENARIO.toml --param KEY --dist SPEC [--param KEY2 --dist SPEC2 …]
//! --samples N [--seed S] [--out DIR] [--joint N] [--json]`: N variants with the keys drawn
//! from their distributions, simulated in parallel like a sweep's; the spread of their
//! metrics printed, and the sweep's files (summary.json with the spread, family plots of a
//! thinned subset, histograms of the key metrics, report.html).

use crate::cmd_sweep::{counts_text, durations_text, finish, print_summary, write_joint_charts, write_summary, Study};
use crate::output::{file_safe, print, Set};
use anyhow::Result;
use servolab::report::monte_carlo as report;
use servolab::report::sweep::{self as sweep_report, MAX_SERIES};
use servolab::study::monte_carlo as mc;
use servolab::study::sweep;
use std::path::PathBuf;

/// `servolab montecarlo`
#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (TOML), the base of every variant.
    pub scenario: PathBuf,
    /// A numeric key of the scenario to draw (controller.kd, payload.mass,
    /// drives.gear_ratio[2], …: the keys of `servolab sweep`); repeat it, each with its --dist.
    #[arg(long = "param", value_name = "KEY", required = true)]
    pub params: Vec<String>,
    /// The distribution of the --param before it: normal:MEAN,SD or uniform:LO,HI.
    #[arg(long = "dist", value_name = "SPEC", required = true, allow_hyphen_values = true)]
    pub dists: Vec<String>,
    /// The number of variants to draw (1 … 100000).
    #[arg(long, value_name = "N")]
    pub samples: usize,
    /// The seed of the draws: the same seed gives the same variants.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// Output directory (default: out/NAME-montecarlo, NAME the scenario's name).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// The joint of interest, 1 … n in model order (default: every joint whose reference
    /// moves).
    #[arg(long, value_name = "N")]
    pub joint: Option<usize>,
    /// Print summary.json instead of the spread tables.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: Args) -> Result<()> {
    // the handler first: a Ctrl-C while the scenario loads still writes what finished
    crate::interrupt::flag();
    let study = Study::load(&a.scenario)?;
    let params = mc::resolve_params_in(&a.params, &a.dists, &study.text, &study.base_dir)?;
    let joints = sweep::joints_of_interest(&study.base, a.joint)?;
    let n = a.samples;
    let plotted = sweep::thin(n, MAX_SERIES);
    mc::check_samples(&study.base, n, plotted.len())?; // before drawing, before any variant runs
    let variants = mc::draw(&params, n, a.seed)?;
    let dir = a
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(format!("{}-montecarlo", file_safe(&study.base.name))));
    crate::output::check_dir(&dir)?; // before the variants run, not after
    let (results, elapsed) = study.run(&variants, &plotted);
    let base = &study.base;

    // one set: a second run into the directory waits, a previous set's leftovers go
    let mut set = Set::open(&dir)?;
    let summary = report::summary_head(base, &results, &params, a.seed, &joints);
    write_summary(&mut set, &summary, &results, &plotted)?;
    let name = |j: usize| &base.model.joint(j).name;
    let families =
        write_joint_charts(&mut set, &joints, |j| report::family_charts(&results, &plotted, &params, j, name(j)))?;
    let histograms = write_joint_charts(&mut set, &joints, |j| report::histograms(&results, j, name(j)))?;
    let plots = families.iter().chain(&histograms).any(|(_, f)| !f.is_empty());
    let shown = sweep_report::shown(&results, &plotted);
    let html = report::report_streamed(base, &results, &params, a.seed, &joints, histograms, families, shown);
    set.write_with("report.html", |w| html.write_to(w))?;
    set.finish()?;

    // one line per joint and kind of warning: the variants' numbers differ
    for line in report::warning_lines(&results) {
        eprintln!("warning: {line}");
    }
    if a.json {
        print_summary(&summary, &results, &plotted);
    } else {
        let mut out = format!(
            "{}: {n} samples (seed {}) of {} s of {} ({}) on {} threads in {elapsed:.2} s\n{}\n",
            base.name,
            a.seed,
            durations_text(base, &results),
            base.model.name(),
            base.simulation.integrator.name(),
            sweep::threads(),
            report::params_text(&params, &results),
        );
        for &j in &joints {
            out += &report::spread_text(&mc::spread(&results, j), name(j));
            out += "\n";
        }
        out += &counts_text(&results, &dir, if plots { "family plots, histograms and " } else { "" });
        print(&out);
    }
    finish(&results, &dir)
}
