//! `servolab sweep SCENARIO.toml --param KEY --values LIST [--param KEY2 --values LIST2 …]
//! [--out DIR] [--joint N] [--json]`: every variant of the grid (the cartesian product of
//! the lists) simulated in parallel, a table of their metrics, one family plot per signal
//! and joint of interest, summary.json and report.html.

use crate::interrupt::Interrupted;
use crate::output::{file_safe, print, write_atomic, write_chart};
use crate::RunFailed;
use anyhow::{bail, Context, Result};
use servolab::report::html::Figure;
use servolab::report::sweep::{self as report, MAX_SERIES};
use servolab::scenario::load_scenario;
use servolab::study::sweep::{self, SweepCounts};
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
    let cancel = crate::interrupt::flag();
    let base = load_scenario(&a.scenario)?;
    crate::args::print_warnings(&base.model);
    let text =
        std::fs::read_to_string(&a.scenario).with_context(|| format!("{}: cannot read", a.scenario.display()))?;
    let dir_of = a.scenario.parent().map(Path::to_path_buf).unwrap_or_default();
    let base_dir = if dir_of.as_os_str().is_empty() { PathBuf::from(".") } else { dir_of };
    let params = sweep::resolve_params_in(&a.params, &a.values, &text, &base_dir)?;
    let joints = sweep::joints_of_interest(&base, a.joint)?;
    let variants = sweep::grid(&params);
    if variants.is_empty() {
        bail!("no variants: every --param needs at least one value");
    }
    let n = variants.len();
    let plotted = sweep::thin(n, MAX_SERIES);

    let bar = crate::output::progress_bar(n, "variants");
    let start = Instant::now();
    let keep = |i: usize| plotted.binary_search(&i).is_ok();
    let results = sweep::run_sweep_cancellable(&text, &base_dir, &variants, &keep, &|| bar.inc(1), cancel);
    let elapsed = start.elapsed().as_secs_f64();
    bar.finish_and_clear();

    // an interrupted sweep writes the variants that finished, and says so
    let c = SweepCounts::of(&results);
    let (done, ran, completed) = (c.finished, c.ran, c.completed);
    let dir = a.out.clone().unwrap_or_else(|| PathBuf::from("out").join(format!("{}-sweep", file_safe(&base.name))));
    std::fs::create_dir_all(&dir).with_context(|| format!("{}: cannot create the output directory", dir.display()))?;

    let summary = report::summary_json(&base, &results, &params, &joints, &plotted);
    let summary_text = format!("{}\n", serde_json::to_string_pretty(&summary)?);
    write_atomic(&dir.join("summary.json"), summary_text.as_bytes())?;
    let mut figures = Vec::new();
    for &j in &joints {
        let mut figs = Vec::new();
        for chart in report::family_charts(&results, &plotted, &params, j, &base.model.joint(j).name) {
            let svg = write_chart(&dir, &chart)?;
            figs.push(Figure { caption: chart.caption, svg });
        }
        figures.push((j, figs));
    }
    let plots = figures.iter().any(|(_, f)| !f.is_empty());
    let shown = report::shown(&results, &plotted);
    let html = report::report(&base, &results, &params, &joints, figures, shown).render();
    write_atomic(&dir.join("report.html"), html.as_bytes())?;

    for (w, which) in sweep::grouped_warnings(&results) {
        eprintln!("warning: {w} ({})", sweep::variants_text(&which, ran));
    }
    if a.json {
        print(&summary_text);
    } else {
        // the variants' own durations: a swept simulation.duration shows as its range
        let durations = results.iter().filter_map(|r| r.outcome.as_ref().ok().map(|o| o.0.simulation.duration));
        let (lo, hi) = durations.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), d| (a.min(d), b.max(d)));
        let duration = if lo < hi {
            format!("{lo}–{hi}")
        } else {
            format!("{}", if lo.is_finite() { lo } else { base.simulation.duration })
        };
        let mut out = format!(
            "{}: {n} variants of {duration} s of {} ({}), {} on {} threads in {elapsed:.2} s\n\n",
            base.name,
            base.model.name(),
            base.simulation.integrator.name(),
            report::keys_text(&params),
            sweep::threads()
        );
        for &j in &joints {
            out += &report::table_text(&results, &params, j, &base.model.joint(j).name);
            out += "\n";
        }
        if c.interrupted() {
            out += &format!("interrupted: {done} of {n} variants finished, the others are left out\n");
        }
        out += &format!(
            "{completed} completed, {} diverged, {} could not run; wrote {}/summary.json, {}report.html\n",
            c.diverged(),
            c.invalid(),
            dir.display(),
            if plots { "family plots and " } else { "" }
        );
        print(&out);
    }
    if c.interrupted() {
        return Err(Interrupted(format!(
            "interrupted: wrote the {done} of {n} variants that finished ({}/summary.json, report.html)",
            dir.display()
        ))
        .into());
    }
    if ran == 0 {
        let first = results.first().map(report::status).unwrap_or_default();
        return Err(RunFailed(format!("no variant could run (the first: {first})")).into());
    }
    if ran < n {
        eprintln!("warning: {} of {n} variants could not run (see the status column)", n - ran);
    }
    Ok(())
}
