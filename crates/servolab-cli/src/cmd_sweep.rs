//! `servolab sweep SCENARIO.toml --param KEY --values LIST [--param KEY2 --values LIST2 …]
//! [--out DIR] [--joint N] [--json]`: every variant of the grid (the cartesian product of
//! the lists) simulated in parallel, a table of their metrics, one family plot per signal
//! and joint of interest, summary.json and report.html. [`Study`] and the writing helpers
//! below are shared with `servolab montecarlo`.

use crate::interrupt::Interrupted;
use crate::output::{file_safe, print, Set};
use crate::RunFailed;
use anyhow::{bail, Result};
use serde_json::Value;
use servolab::report::html::Figure;
use servolab::report::plot::NamedChart;
use servolab::report::sweep::{self as report, MAX_SERIES};
use servolab::scenario::load_scenario;
use servolab::sim::Setup;
use servolab::study::sweep::{self, SweepCounts, Variant, VariantResult};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// `servolab sweep`
#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (TOML), the base of every variant.
    pub scenario: PathBuf,
    /// A numeric key of the scenario to vary (controller.kd, controller.ki,
    /// controller.tune.omega, simulation.dt, disturbance.torque, …); repeat it, each with its
    /// --values, for a grid (the cartesian product, the first key varying slowest).
    #[arg(long = "param", value_name = "KEY", required = true)]
    pub params: Vec<String>,
    /// The values of the --param before it: a comma list (1,2,4,8; -0.5,0,0.5), a range
    /// START:STOP:N (N points, both ends included) or START:STOP:N:log (geometric), or a
    /// comma list of numbers and ranges.
    #[arg(long = "values", value_name = "LIST", required = true, allow_hyphen_values = true)]
    pub values: Vec<String>,
    /// Output directory (default: out/NAME-sweep, NAME the scenario's name).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// The joint of interest, 1 … n in model order (default: every joint whose reference
    /// moves).
    #[arg(long, value_name = "N")]
    pub joint: Option<usize>,
    /// Print summary.json instead of the table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: Args) -> Result<()> {
    // the handler first: a Ctrl-C while the scenario loads still writes what finished
    crate::interrupt::flag();
    let study = Study::load(&a.scenario)?;
    let params = sweep::resolve_params_in(&a.params, &a.values, &study.text, &study.base_dir)?;
    let joints = sweep::joints_of_interest(&study.base, a.joint)?;
    let variants = sweep::grid(&params);
    if variants.is_empty() {
        bail!("no variants: every --param needs at least one value");
    }
    let n = variants.len();
    let plotted = sweep::thin(n, MAX_SERIES);
    sweep::check_sweep_bytes(&study.base, n, plotted.len())?; // before any variant runs
    let dir =
        a.out.clone().unwrap_or_else(|| PathBuf::from("out").join(format!("{}-sweep", file_safe(&study.base.name))));
    crate::output::check_dir(&dir)?; // before the variants run, not after
    let (results, elapsed) = study.run(&variants, &plotted);
    let base = &study.base;

    // one set: a second run into the directory waits, a previous set's leftovers go
    let mut set = Set::open(&dir)?;
    let summary = report::summary_head(base, &results, &params, &joints);
    write_summary(&mut set, &summary, &results, &plotted)?;
    let figures = write_joint_charts(&mut set, &joints, |j| {
        report::family_charts(&results, &plotted, &params, j, &base.model.joint(j).name)
    })?;
    let plots = figures.iter().any(|(_, f)| !f.is_empty());
    let shown = report::shown(&results, &plotted);
    let html = report::report_streamed(base, &results, &params, &joints, figures, shown);
    set.write_with("report.html", |w| html.write_to(w))?;
    set.finish()?;

    print_warnings(&results);
    if a.json {
        print_summary(&summary, &results, &plotted);
    } else {
        print(&format!(
            "{}: {n} variants of {} s of {} ({}), {} on {} threads in {elapsed:.2} s\n\n",
            base.name,
            durations_text(base, &results),
            base.model.name(),
            base.simulation.integrator.name(),
            report::keys_text(&params),
            sweep::threads()
        ));
        // one joint's table at a time: 200 joints of 1000 variants are 30 MB of text
        for &j in &joints {
            print(&format!("{}\n", report::table_text(&results, &params, j, &base.model.joint(j).name)));
        }
        print(&counts_text(&results, &dir, if plots { "family plots and " } else { "" }));
    }
    finish(&results, &dir)
}

/// The scenario of a study (a sweep, a Monte-Carlo study): its setup, its text (each
/// variant's base) and the directory its relative paths are taken from.
pub struct Study {
    pub base: Setup,
    pub text: String,
    pub base_dir: PathBuf,
}

impl Study {
    /// Loads the scenario file (its model's load warnings printed).
    pub fn load(path: &Path) -> Result<Self> {
        let base = load_scenario(path)?;
        crate::args::print_warnings(&base.model);
        let text = servolab::input::read_text(path)?;
        let dir_of = path.parent().map(Path::to_path_buf).unwrap_or_default();
        let base_dir = if dir_of.as_os_str().is_empty() { PathBuf::from(".") } else { dir_of };
        Ok(Self { base, text, base_dir })
    }

    /// Runs `variants` in parallel with a progress bar on a terminal, keeping the traces of
    /// the `plotted` ones (ascending); the first Ctrl-C stops the runs (see
    /// [`crate::interrupt`]). Returns the results in order and the wall time [s].
    pub fn run(&self, variants: &[Variant], plotted: &[usize]) -> (Vec<VariantResult>, f64) {
        let bar = crate::output::progress_bar(variants.len(), "variants");
        let start = Instant::now();
        let keep = |i: usize| plotted.binary_search(&i).is_ok();
        let cancel = crate::interrupt::flag();
        let results = sweep::run_sweep_cancellable(&self.text, &self.base_dir, variants, &keep, &|| bar.inc(1), cancel);
        // the results say whether the runs were interrupted; from here a new signal stops the
        // plotting ([`write_figures`])
        crate::interrupt::rearm();
        let elapsed = start.elapsed().as_secs_f64();
        bar.finish_and_clear();
        (results, elapsed)
    }
}

/// Writes the set's `summary.json`: `head` ([`report::summary_head`] or a study's) with the
/// variants' runs streamed into it ([`report::write_summary`]: pretty, then a final newline),
/// never the whole text in memory.
pub fn write_summary(set: &mut Set, head: &Value, results: &[VariantResult], plotted: &[usize]) -> Result<()> {
    set.write_with("summary.json", |w| {
        report::write_summary(w, head, results, plotted)?;
        w.write_all(b"\n")
    })
}

/// Prints what [`write_summary`] writes (`--json`), streamed the same way.
pub fn print_summary(head: &Value, results: &[VariantResult], plotted: &[usize]) {
    crate::output::print_with(|w| {
        report::write_summary(w, head, results, plotted)?;
        w.write_all(b"\n")
    });
}

/// Writes the charts `charts(j)` of every joint of interest `j` (SVG and PNG; e.g. the
/// family plots) and returns them as report figures, per joint.
pub fn write_joint_charts(
    set: &mut Set,
    joints: &[usize],
    charts: impl Fn(usize) -> Vec<NamedChart>,
) -> Result<Vec<(usize, Vec<Figure>)>> {
    let mut out = Vec::new();
    for &j in joints {
        // after a signal not even the next joint's charts are made
        let figures = if crate::interrupt::interrupted() { Vec::new() } else { write_figures(set, &charts(j))? };
        out.push((j, figures));
    }
    Ok(out)
}

/// Writes `charts` (SVG and PNG) and returns them as report figures; after Ctrl-C or
/// SIGTERM ([`crate::interrupt::interrupted`]) no further chart is made (rendering a study's
/// plots can take long), the report showing those written.
pub fn write_figures(set: &mut Set, charts: &[NamedChart]) -> Result<Vec<Figure>> {
    charts
        .iter()
        .take_while(|_| !crate::interrupt::interrupted())
        .map(|chart| Ok(Figure { caption: chart.caption.clone(), svg: set.chart(chart)? }))
        .collect()
}

/// Prints the design warnings of the variants, each distinct one once with its variants.
pub fn print_warnings(results: &[VariantResult]) {
    let ran = SweepCounts::of(results).ran;
    for (w, which) in sweep::grouped_warnings(results) {
        eprintln!("warning: {w} ({})", sweep::variants_text(&which, ran));
    }
}

/// The variants' own simulated durations: one number, or a swept simulation.duration's
/// range `lo–hi`.
pub fn durations_text(base: &Setup, results: &[VariantResult]) -> String {
    let durations = results.iter().filter_map(|r| r.outcome.as_ref().ok().map(|o| o.0.duration));
    let (lo, hi) = durations.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), d| (a.min(d), b.max(d)));
    if lo < hi {
        format!("{lo}–{hi}")
    } else {
        format!("{}", if lo.is_finite() { lo } else { base.simulation.duration })
    }
}

/// The closing lines of the table: an interruption, then the counts and the files written
/// (`plots`: what plots, e.g. `"family plots and "`, or empty).
pub fn counts_text(results: &[VariantResult], dir: &Path, plots: &str) -> String {
    let c = SweepCounts::of(results);
    let mut out = String::new();
    if c.interrupted() {
        out += &format!("interrupted: {} of {} variants finished, the others are left out\n", c.finished, c.variants);
    }
    out += &format!(
        "{} completed, {} diverged, {} could not run; wrote {}/summary.json, {plots}report.html\n",
        c.completed,
        c.diverged(),
        c.invalid(),
        dir.display(),
    );
    out
}

/// How a study ends once its files are written: interrupted (exit 130), no variant could
/// run (exit 1), else success, with a warning when some could not run.
pub fn finish(results: &[VariantResult], dir: &Path) -> Result<()> {
    let c = SweepCounts::of(results);
    let n = c.variants;
    if crate::interrupt::interrupted() && !c.interrupted() {
        return Err(Interrupted(format!(
            "interrupted while plotting: all {n} variants finished; wrote {}/summary.json and report.html with \
             the plots made by then",
            dir.display()
        ))
        .into());
    }
    if c.interrupted() {
        return Err(Interrupted(format!(
            "interrupted: wrote the {} of {n} variants that finished ({}/summary.json, report.html)",
            c.finished,
            dir.display()
        ))
        .into());
    }
    if c.ran == 0 {
        let first = results.first().map(report::status).unwrap_or_default();
        return Err(RunFailed(format!("no variant could run (the first: {first})")).into());
    }
    if c.ran < n {
        eprintln!("warning: {} of {n} variants could not run (see the status column)", n - c.ran);
    }
    Ok(())
}
