//! `servolab sweep SCENARIO.toml --param KEY --values LIST [--param KEY2 --values LIST2 …]
//! [--out DIR] [--joint N] [--json]`: every variant of the grid (the cartesian product of
//! the lists) simulated in parallel, a table of their metrics, one family plot per signal
//! and joint of interest, summary.json and report.html.

use crate::cmd_run::{design_warnings, run_json};
use crate::interrupt::Interrupted;
use crate::output::file_safe;
use crate::output::{print, write_atomic};
use crate::RunFailed;
use anyhow::{anyhow, bail, Context, Result};
use serde_json::{json, Map, Value};
use servolab::report::html::{Figure, Report, Section, Table};
use servolab::report::plot;
use servolab::scenario::{load_scenario, Scenario};
use servolab::sim::{Failure, RunOutput, Trace};
use servolab::study::sweep::{self, format_sig, Variant, VariantResult};
use servolab::study::JointSummary;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Most runs drawn in one family plot (the plots' palette has 10 colours); a larger sweep
/// shows this many, evenly chosen, the first and last included.
pub const MAX_SERIES: usize = 10;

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

/// One-line status of a variant: `ok`, `diverged at t = … s (…)`, `invalid: …`.
fn status(r: &VariantResult) -> String {
    match &r.outcome {
        Ok((_, out, _)) => out.failure.as_ref().map_or_else(|| "ok".to_string(), diverged),
        Err(e) => format!("invalid: {e}"),
    }
}

fn diverged(f: &Failure) -> String {
    let joint = f.joint.map_or(String::new(), |j| format!("joint {}, ", j + 1));
    format!("diverged at t = {:.4} s ({joint}{}: {})", f.time, f.quantity, f.cause)
}

/// The params as a JSON object `{key: value}`.
fn params_json(v: &Variant) -> Value {
    let mut m = Map::new();
    for (k, x) in &v.params {
        m.insert(k.clone(), json!(x));
    }
    Value::Object(m)
}

/// summary.json's entry for variant `i` (0-based; `variant` is 1-based, the table's `#`):
/// `servolab run`'s run object with `variant`, `params`, `error`, `warnings` and `plotted`,
/// or, for a variant that could not run, the same keys with `completed: false`, `error` and
/// no joints.
fn variant_json(i: usize, r: &VariantResult, plotted: bool) -> Value {
    let v = &r.variant;
    let mut obj = match &r.outcome {
        Ok((s, out, rows)) => {
            let mut o = run_json(&v.label, s, out, rows);
            if let Value::Object(m) = &mut o {
                m.insert("error".into(), Value::Null);
                m.insert("warnings".into(), json!(design_warnings(s)));
            }
            o
        }
        Err(e) => json!({
            "name": v.label, "completed": false, "failure": Value::Null, "error": e,
            "warnings": [], "joints": [],
        }),
    };
    if let Value::Object(m) = &mut obj {
        m.insert("variant".into(), json!(i + 1));
        m.insert("params".into(), params_json(v));
        m.insert("plotted".into(), json!(plotted));
    }
    obj
}

/// The joints of interest, 0-based: `--joint N`, or every joint whose reference moves (to its
/// target, or through a via point; every joint when none does).
fn joints_of_interest(s: &Scenario, joint: Option<usize>) -> Result<Vec<usize>> {
    let n = s.model.nv();
    if let Some(j) = joint {
        if j == 0 || j > n {
            bail!("--joint: expected a joint number 1 … {n} (model {} has {n} joints), found {j}", s.model.name());
        }
        return Ok(vec![j - 1]);
    }
    let moving: Vec<usize> = (0..n).filter(|&k| s.reference.step(k) != 0.0).collect();
    Ok(if moving.is_empty() { (0..n).collect() } else { moving })
}

/// The (key, values) pairs of the command line, checked against the scenario text.
fn sweep_params(a: &Args, text: &str) -> Result<Vec<(String, Vec<f64>)>> {
    if a.params.len() != a.values.len() {
        bail!(
            "expected one --values after each --param, found {} --param and {} --values",
            a.params.len(),
            a.values.len()
        );
    }
    let mut params = Vec::new();
    for (key, spec) in a.params.iter().zip(&a.values) {
        let values =
            sweep::parse_values(spec).map_err(|e| anyhow!("--values '{spec}' of --param {key}: {}", e.message))?;
        params.push((key.clone(), values));
    }
    sweep::check_params(text, &params).map_err(|e| {
        if e.item.starts_with("--") {
            anyhow!("{}: {}", e.item, e.message)
        } else {
            anyhow!("--param {}: {}", e.item, e.message)
        }
    })?;
    Ok(params)
}

/// `v` for a table cell, or `-`.
fn cell(v: Option<f64>, unit: &str) -> String {
    match v {
        Some(v) if v.is_finite() => format!("{}{unit}", format_sig(v, 4)),
        _ => "-".into(),
    }
}

/// The cells of one joint's summary: the gains, overshoot, rise, settling, e_ss, peak
/// command (all `-` for a variant that did not run).
fn metrics(rows: Option<&JointSummary>) -> [String; 8] {
    match rows {
        Some(r) => [
            cell(Some(r.kp), ""),
            cell(Some(r.kd), ""),
            cell(Some(r.ki), ""),
            cell(r.overshoot, "%"),
            cell(r.rise_time, "s"),
            r.settling_time.map_or("never".into(), |t| format!("{}s", format_sig(t, 4))),
            format!("{:.3e}", r.ess_simulated),
            format!("{:.2}", r.peak_voltage),
        ],
        None => std::array::from_fn(|_| "-".to_string()),
    }
}

const METRIC_HEADERS: [&str; 8] = ["kp", "kd", "ki", "overshoot", "rise", "settling", "e_ss [rad]", "peak u"];

/// The finished variants (all of them unless the sweep was interrupted), with their index in
/// the grid.
fn finished(results: &[VariantResult]) -> impl Iterator<Item = (usize, &VariantResult)> {
    results.iter().enumerate().filter(|(_, r)| r.finished())
}

/// The printed table for joint `j`: one row per finished variant.
fn table_text(results: &[VariantResult], params: &[(String, Vec<f64>)], j: usize, name: &str) -> String {
    let widths: Vec<usize> = params.iter().map(|(k, _)| k.chars().count().max(10)).collect();
    let mut s = format!("joint {} '{name}':\n{:>5}", j + 1, "#");
    for ((k, _), w) in params.iter().zip(&widths) {
        s += &format!(" {k:>w$}");
    }
    for h in METRIC_HEADERS {
        s += &format!(" {h:>10}");
    }
    s += "  status\n";
    for (i, r) in finished(results) {
        s += &format!("{:>5}", i + 1);
        for ((_, x), w) in r.variant.params.iter().zip(&widths) {
            s += &format!(" {:>w$}", format_sig(*x, 6));
        }
        let row = r.outcome.as_ref().ok().and_then(|(_, _, rows)| rows.get(j));
        for m in metrics(row) {
            s += &format!(" {m:>10}");
        }
        s += &format!("  {}\n", status(r));
    }
    s
}

/// What the plots and the report say about thinning.
fn shown_note(shown: usize, total: usize) -> String {
    if shown < total {
        format!(" ({shown} of {total} runs shown, evenly chosen)")
    } else {
        String::new()
    }
}

/// The swept keys, for titles: `controller.ki`, `controller.kd × controller.ki`.
fn keys_text(params: &[(String, Vec<f64>)]) -> String {
    params.iter().map(|(k, _)| k.as_str()).collect::<Vec<_>>().join(" × ")
}

/// One gain of a joint's summary.
type GainOf = fn(&JointSummary) -> f64;

/// Writes the family plots of joint `j` into `dir`; returns the figures for the report.
fn write_families(
    dir: &Path,
    results: &[VariantResult],
    plotted: &[usize],
    params: &[(String, Vec<f64>)],
    j: usize,
    name: &str,
) -> Result<Vec<Figure>> {
    let ran: Vec<(&VariantResult, &RunOutput, &JointSummary)> = plotted
        .iter()
        .filter(|&&i| results[i].finished())
        .filter_map(|&i| match &results[i].outcome {
            Ok((_, out, rows)) => rows.get(j).map(|row| (&results[i], out, row)),
            Err(_) => None,
        })
        .collect();
    // gains that a swept key changes without naming them (controller.tune.*), in the legend
    let gains: [(&str, &str, GainOf); 3] = [("kp", "K_p", |r| r.kp), ("kd", "K_d", |r| r.kd), ("ki", "K_i", |r| r.ki)];
    let varying: Vec<(&str, GainOf)> = gains
        .iter()
        .filter(|(key, _, g)| {
            !params.iter().any(|(k, _)| k == &format!("controller.{key}"))
                && ran.iter().any(|(_, _, row)| g(row) != g(ran[0].2))
        })
        .map(|&(_, name, g)| (name, g))
        .collect();
    let runs: Vec<(String, &Trace)> = ran
        .iter()
        .map(|(r, out, row)| {
            let mut label = r.variant.label.clone();
            if !varying.is_empty() {
                let g: Vec<String> =
                    varying.iter().map(|(name, g)| format!("{name} = {}", format_sig(g(row), 3))).collect();
                label += &format!(" ({})", g.join(", "));
            }
            if let Some(f) = &out.failure {
                label += &format!(", diverged at {} s", format_sig(f.time, 3));
            }
            (label, &out.trace)
        })
        .collect();
    if runs.is_empty() {
        return Ok(Vec::new());
    }
    let note = shown_note(runs.len(), finished(results).count());
    let keys = keys_text(params);
    let mut figures = Vec::new();
    for (file, signal, what) in
        [("q", "q", "Step response"), ("error", "error", "Tracking error"), ("voltage", "command", "Actuator command")]
    {
        let title = format!("{what}, joint {name}, as {keys} varies{note}");
        let chart = plot::family(&title, &runs, j, signal);
        let svg = chart.svg().map_err(|e| anyhow!("plot family {file} {name}: {e}"))?;
        let png = chart.png(900, 500).map_err(|e| anyhow!("plot family {file} {name}: {e}"))?;
        let stem = format!("family_{file}_{}", file_safe(name));
        write_atomic(&dir.join(format!("{stem}.svg")), svg.as_bytes())?;
        write_atomic(&dir.join(format!("{stem}.png")), &png)?;
        figures.push(Figure { caption: format!("{name} — {what} for each {keys}{note}"), svg });
    }
    Ok(figures)
}

/// The report: what was swept, every run's metrics per joint of interest, the failures,
/// the families.
fn report(
    base: &Scenario,
    results: &[VariantResult],
    params: &[(String, Vec<f64>)],
    joints: &[usize],
    figures: Vec<(usize, Vec<Figure>)>,
    shown: usize,
) -> Report {
    let total = results.len();
    let n = finished(results).count();
    let ran = finished(results).filter(|(_, r)| r.outcome.is_ok()).count();
    let completed = finished(results).filter(|(_, r)| r.completed()).count();
    let mut paragraphs = Vec::new();
    if n < total {
        paragraphs.push(format!(
            "INTERRUPTED (Ctrl-C): {n} of the {total} variants finished; the others were not run or were stopped \
             part-way, and are left out of everything below."
        ));
    }
    paragraphs.push(format!(
        "{n} variants of scenario {} (model {}), {}: {completed} completed, {} diverged, {} could not run.",
        base.name,
        base.model.name(),
        params
            .iter()
            .map(|(k, v)| format!(
                "{k} over {} values from {} to {}",
                v.len(),
                format_sig(v[0], 4),
                format_sig(v[v.len() - 1], 4)
            ))
            .collect::<Vec<_>>()
            .join(" × "),
        ran - completed,
        n - ran
    ));
    let sim = &base.simulation;
    paragraphs.push(format!(
        "Each run: {} s with {} (dt {} s), control {}.",
        sim.duration,
        sim.integrator.name(),
        sim.dt,
        sim.control_period.map_or("at every integrator step".to_string(), |p| format!("at {:.1} Hz", 1.0 / p))
    ));
    if shown < n {
        paragraphs.push(format!("The plots show {shown} of the {n} runs, evenly chosen along the grid."));
    }
    let mut headers: Vec<String> = vec!["#".into()];
    headers.extend(params.iter().map(|(k, _)| k.clone()));
    headers.extend(
        ["K_p", "K_d", "K_i", "overshoot [%]", "rise [s]", "settling [s]", "e_ss [rad]", "peak command", "status"]
            .iter()
            .map(|h| h.to_string()),
    );
    let tables = joints
        .iter()
        .map(|&j| Table {
            caption: format!("Joint {} — {}: every run", j + 1, base.model.joint(j).name),
            headers: headers.clone(),
            rows: finished(results)
                .map(|(i, r)| {
                    let mut row = vec![(i + 1).to_string()];
                    row.extend(r.variant.params.iter().map(|(_, x)| format_sig(*x, 6)));
                    let js = r.outcome.as_ref().ok().and_then(|(_, _, rows)| rows.get(j));
                    row.extend(metrics(js).into_iter().map(|c| c.trim_end_matches(['%', 's']).to_string()));
                    row.push(status(r));
                    row
                })
                .collect(),
        })
        .collect();
    let mut sections = vec![Section { heading: "Sweep".into(), paragraphs, tables, figures: Vec::new() }];
    let failed: Vec<(usize, &VariantResult)> = finished(results).filter(|(_, r)| !r.completed()).collect();
    let warned: Vec<(usize, &VariantResult, Vec<String>)> = finished(results)
        .filter_map(|(i, r)| r.outcome.as_ref().ok().map(|(s, _, _)| (i, r, design_warnings(s))))
        .filter(|(_, _, w)| !w.is_empty())
        .collect();
    if !failed.is_empty() || !warned.is_empty() {
        let mut tables = Vec::new();
        if !failed.is_empty() {
            tables.push(Table {
                caption: "Variants that diverged or could not run".into(),
                headers: vec!["#".into(), "variant".into(), "what happened".into()],
                rows: failed
                    .iter()
                    .map(|(i, r)| vec![(i + 1).to_string(), r.variant.label.clone(), status(r)])
                    .collect(),
            });
        }
        if !warned.is_empty() {
            tables.push(Table {
                caption: "Design warnings of tuned variants".into(),
                headers: vec!["#".into(), "variant".into(), "warnings".into()],
                rows: warned
                    .iter()
                    .map(|(i, r, w)| vec![(i + 1).to_string(), r.variant.label.clone(), w.join("; ")])
                    .collect(),
            });
        }
        let paragraphs = if failed.is_empty() {
            Vec::new()
        } else {
            vec![format!(
                "{} of {n} variants did not complete. A diverged run is a result (its trace up to the failure is \
                 plotted when chosen); an invalid one never ran.",
                failed.len()
            )]
        };
        sections.push(Section { heading: "Failures and warnings".into(), paragraphs, tables, figures: Vec::new() });
    }
    for (j, figs) in figures {
        sections.push(Section {
            heading: format!("Joint {} — {}", j + 1, base.model.joint(j).name),
            paragraphs: Vec::new(),
            tables: Vec::new(),
            figures: figs,
        });
    }
    Report {
        title: format!("servolab sweep — {}", base.name),
        subtitle: format!("{} over {total} variants, model {}", keys_text(params), base.model.name()),
        sections,
    }
}

pub fn run(a: Args) -> Result<()> {
    let base = load_scenario(&a.scenario)?;
    crate::args::print_warnings(&base.model);
    let text =
        std::fs::read_to_string(&a.scenario).with_context(|| format!("{}: cannot read", a.scenario.display()))?;
    let dir_of = a.scenario.parent().map(Path::to_path_buf).unwrap_or_default();
    let base_dir = if dir_of.as_os_str().is_empty() { PathBuf::from(".") } else { dir_of };
    let params = sweep_params(&a, &text)?;
    let joints = joints_of_interest(&base, a.joint)?;
    let variants = sweep::grid(&params);
    if variants.is_empty() {
        bail!("no variants: every --param needs at least one value");
    }
    let n = variants.len();
    let plotted = sweep::thin(n, MAX_SERIES);

    let bar = crate::output::progress_bar(n, "variants");
    let start = Instant::now();
    let keep = |i: usize| plotted.binary_search(&i).is_ok();
    let cancel = crate::interrupt::flag();
    let results = sweep::run_sweep_cancellable(&text, &base_dir, &variants, &keep, &|| bar.inc(1), cancel);
    let elapsed = start.elapsed().as_secs_f64();
    bar.finish_and_clear();

    // an interrupted sweep writes the variants that finished, and says so
    let done = finished(&results).count();
    let interrupted = done < n;
    let ran = finished(&results).filter(|(_, r)| r.outcome.is_ok()).count();
    let completed = finished(&results).filter(|(_, r)| r.completed()).count();
    let dir = a.out.clone().unwrap_or_else(|| PathBuf::from("out").join(format!("{}-sweep", file_safe(&base.name))));
    std::fs::create_dir_all(&dir).with_context(|| format!("{}: cannot create the output directory", dir.display()))?;

    let mut summary = json!({
        "scenario": base.name,
        "params": params.iter().map(|(k, v)| json!({"key": k, "values": v})).collect::<Vec<_>>(),
        "variants": n,
        "interrupted": interrupted,
        "finished": done,
        "completed": completed,
        "diverged": ran - completed,
        "invalid": done - ran,
        "joints": joints.iter().map(|j| j + 1).collect::<Vec<_>>(),
        "runs": finished(&results).map(|(i, r)| variant_json(i, r, keep(i))).collect::<Vec<_>>(),
    });
    if interrupted {
        summary["unfinished"] = results
            .iter()
            .enumerate()
            .filter(|(_, r)| !r.finished())
            .map(|(i, r)| json!({"variant": i + 1, "name": r.variant.label, "params": params_json(&r.variant)}))
            .collect();
    }
    let summary_text = format!("{}\n", serde_json::to_string_pretty(&summary)?);
    write_atomic(&dir.join("summary.json"), summary_text.as_bytes())?;
    let mut figures = Vec::new();
    for &j in &joints {
        let name = &base.model.joint(j).name;
        figures.push((j, write_families(&dir, &results, &plotted, &params, j, name)?));
    }
    let plots = figures.iter().any(|(_, f)| !f.is_empty());
    let shown = plotted.iter().filter(|&&i| results[i].finished() && results[i].outcome.is_ok()).count();
    let html = report(&base, &results, &params, &joints, figures, shown).render();
    write_atomic(&dir.join("report.html"), html.as_bytes())?;

    let warned = finished(&results)
        .filter(|(_, r)| r.outcome.as_ref().is_ok_and(|(s, _, _)| !design_warnings(s).is_empty()))
        .count();
    if warned > 0 {
        eprintln!("warning: {warned} of {done} variants' tuned designs have warnings (see summary.json, report.html)");
    }
    if a.json {
        print(&summary_text);
    } else {
        let mut out = format!(
            "{}: {n} variants of {} s of {} ({}), {} on {} threads in {elapsed:.2} s\n\n",
            base.name,
            base.simulation.duration,
            base.model.name(),
            base.simulation.integrator.name(),
            keys_text(&params),
            sweep::threads()
        );
        for &j in &joints {
            out += &table_text(&results, &params, j, &base.model.joint(j).name);
            out += "\n";
        }
        if interrupted {
            out += &format!("interrupted: {done} of {n} variants finished, the others are left out\n");
        }
        out += &format!(
            "{completed} completed, {} diverged, {} could not run; wrote {}/summary.json, {}report.html\n",
            ran - completed,
            done - ran,
            dir.display(),
            if plots { "family plots and " } else { "" }
        );
        print(&out);
    }
    if interrupted {
        return Err(Interrupted(format!(
            "interrupted: wrote the {done} of {n} variants that finished ({}/summary.json, report.html)",
            dir.display()
        ))
        .into());
    }
    if ran == 0 {
        let first = results.first().map(status).unwrap_or_default();
        return Err(RunFailed(format!("no variant could run (the first: {first})")).into());
    }
    if ran < n {
        eprintln!("warning: {} of {n} variants could not run (see the status column)", n - ran);
    }
    Ok(())
}
