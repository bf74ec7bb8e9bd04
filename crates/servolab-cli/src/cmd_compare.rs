//! `servolab compare SCENARIO.toml [--controllers LIST] [--speeds LIST] [--out DIR] [--json]`:
//! the same scenario under several controllers (its `controller.type` replaced, the gains
//! tuned from the same ζ and ω), run in parallel, and the same path at growing speed under
//! each — one table of tracking metrics, the errors and voltages overlaid, the speed sweep,
//! compare.json and report.html.

use crate::cmd_run::{design_warnings, run_json};
use crate::interrupt::Interrupted;
use crate::output::file_safe;
use crate::output::{print, write_atomic};
use crate::RunFailed;
use anyhow::{anyhow, bail, Context, Result};
use serde_json::{json, Value};
use servolab::report::html::{Figure, Report, Section, Table};
use servolab::report::plot::{self, Chart, HLine, Series};
use servolab::scenario::{load_scenario, load_scenario_as, parse_scenario_as, ControllerKind, Scenario};
use servolab::sim::Trace;
use servolab::study::sweep::{self, format_sig};
use servolab::study::tracking::{run_tracked_cancellable, TrackedRun};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::time::Instant;

/// The controllers compared when `--controllers` is not given.
pub const DEFAULT_CONTROLLERS: &str = "pid,pd-gravity,feedforward,computed-torque";
/// The speed factors of the sweep when `--speeds` is not given.
pub const DEFAULT_SPEEDS: &str = "0.5,1,2,4";
/// Most speed factors a sweep may have.
pub const MAX_SPEEDS: usize = 50;

/// `servolab compare`
#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (TOML); its gains must be tuned ([controller.tune]), so that every
    /// controller gets its gains from the same ζ and ω.
    pub scenario: PathBuf,
    /// The controllers, a comma list of controller types: p, pd, pid, pd-gravity,
    /// feedforward, computed-torque.
    #[arg(long, value_name = "LIST", default_value = DEFAULT_CONTROLLERS)]
    pub controllers: String,
    /// Speed factors for the sweep: the same path this many times as fast (its motion's
    /// duration divided by the factor, the settle time after it kept); a comma list or
    /// START:STOP:N[:log], every factor > 0.
    #[arg(long, value_name = "LIST", default_value = DEFAULT_SPEEDS, allow_hyphen_values = true)]
    pub speeds: String,
    /// Output directory (default: out/compare-NAME, NAME the scenario's name).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print the metrics at speed 1 as a JSON list (one object per controller) instead of
    /// the tables.
    #[arg(long)]
    pub json: bool,
}

/// One run of a comparison: a controller at a speed factor, and what it gave.
pub struct Run {
    /// The controller type.
    pub kind: ControllerKind,
    /// The speed factor (1: the scenario's own timing).
    pub speed: f64,
    /// The scenario as run (its controller and reference at this speed).
    pub scenario: Scenario,
    /// The metrics and summary (the trace kept at speed 1 only), or why it could not run.
    pub outcome: Result<TrackedRun, String>,
    /// Ctrl-C came before the run finished: it never started (`outcome` is
    /// [`NOT_RUN`]) or it stopped part-way (measured up to there).
    pub interrupted: bool,
}

/// The outcome of a run that Ctrl-C came before.
pub const NOT_RUN: &str = "not run: the comparison was interrupted first";

impl Run {
    /// Whether the run reached its end.
    pub fn completed(&self) -> bool {
        self.outcome.as_ref().is_ok_and(|r| r.metrics.completed)
    }

    /// The reference motion's duration [s] (the move time at this speed).
    pub fn move_time(&self) -> f64 {
        self.scenario.reference.trajectory.duration()
    }

    /// `ok`, `diverged at t = … s, joint …: …`, `could not run: …` or `interrupted …`.
    pub fn status(&self) -> String {
        if self.interrupted {
            return match &self.outcome {
                Ok(r) => format!("interrupted at t = {:.4} s", r.output.failure.as_ref().map_or(f64::NAN, |f| f.time)),
                Err(_) => "interrupted before it started".to_string(),
            };
        }
        match &self.outcome {
            Ok(r) => r.output.failure.as_ref().map_or_else(|| "ok".to_string(), |f| format!("diverged {f}")),
            Err(e) => format!("could not run: {e}"),
        }
    }
}

/// Every run of a comparison: speed 1 for each controller, and the sweep.
pub struct Comparison {
    /// The controllers, in the order given.
    pub kinds: Vec<ControllerKind>,
    /// The sweep's speed factors, ascending.
    pub speeds: Vec<f64>,
    /// For each speed of the sweep and 1 (ascending), each controller (in order).
    pub runs: Vec<Run>,
    /// Wall-clock time of the runs [s].
    pub elapsed: f64,
}

impl Comparison {
    /// The number of runs that finished (all of them unless Ctrl-C came first).
    pub fn finished(&self) -> usize {
        self.runs.iter().filter(|r| !r.interrupted).count()
    }
}

impl Comparison {
    /// The runs at speed 1, one per controller, in order.
    pub fn at_one(&self) -> Vec<&Run> {
        self.runs.iter().filter(|r| r.speed == 1.0).collect()
    }

    /// The sweep's runs: for each speed factor (ascending), each controller.
    pub fn sweep(&self) -> Vec<&Run> {
        self.runs.iter().filter(|r| self.speeds.contains(&r.speed)).collect()
    }

    /// The run of `kind` at `speed`, if any.
    pub fn get(&self, kind: ControllerKind, speed: f64) -> Option<&Run> {
        self.runs.iter().find(|r| r.kind == kind && r.speed == speed)
    }

    /// The scenario at speed 1 under the first controller (what the runs share).
    pub fn base(&self) -> &Scenario {
        &self.at_one()[0].scenario
    }
}

/// `--controllers`: each a controller type, once; an unknown name lists the valid ones.
pub fn parse_controllers(list: &str) -> Result<Vec<ControllerKind>> {
    let valid = || ControllerKind::ALL.iter().map(|k| k.name()).collect::<Vec<_>>().join(", ");
    let mut kinds = Vec::new();
    for name in list.split(',').map(str::trim) {
        if name.is_empty() {
            bail!("--controllers: expected a comma list of controller types ({}), found '{list}'", valid());
        }
        let kind = ControllerKind::parse(name)
            .ok_or_else(|| anyhow!("--controllers: unknown controller '{name}'; expected one of {}", valid()))?;
        if kinds.contains(&kind) {
            bail!("--controllers: '{name}' is given twice");
        }
        kinds.push(kind);
    }
    Ok(kinds)
}

/// `--speeds`: factors > 0, at most [`MAX_SPEEDS`], returned ascending without repeats.
pub fn parse_speeds(spec: &str) -> Result<Vec<f64>> {
    let mut v = sweep::parse_values(spec).map_err(|e| anyhow!("--speeds '{spec}': {}", e.message))?;
    if let Some(bad) = v.iter().find(|&&x| x <= 0.0) {
        bail!("--speeds '{spec}': expected speed factors > 0 (2 = twice as fast), found {bad}");
    }
    v.sort_by(f64::total_cmp);
    v.dedup();
    if v.len() > MAX_SPEEDS {
        bail!("--speeds '{spec}': {} factors; at most {MAX_SPEEDS}", v.len());
    }
    Ok(v)
}

/// Refuses a scenario whose gains are given: a comparison tunes every controller from the
/// same ζ and ω.
pub fn check_tuned(s: &Scenario, what: &str) -> Result<()> {
    if !s.controller.designs.is_empty() && s.controller.designs.iter().all(Option::is_none) {
        bail!(
            "{what}: expected the gains tuned ([controller.tune] with omega, zeta), found them given (controller.kp, \
             kd, ki): compare gives every controller gains from the same ζ and ω, and given gains fit one controller \
             only ({}'s K_p in V/rad means nothing to computed torque, whose K_p is ω² in 1/s²)",
            s.controller.kind.name()
        );
    }
    Ok(())
}

/// Runs `kinds` at speed 1 and at each of `speeds` in parallel. `resolve(kind)` gives the
/// scenario under `kind` (an error there is bad input: nothing runs); `progress` is called
/// as each run finishes. Only the speed-1 runs keep their traces. Once `cancel` is set the
/// runs not started are skipped and the running ones stop at their next sample (both
/// [`Run::interrupted`]).
pub fn compare(
    resolve: &dyn Fn(ControllerKind) -> Result<Scenario>,
    kinds: &[ControllerKind],
    speeds: &[f64],
    progress: &(dyn Fn() + Sync),
    cancel: &AtomicBool,
) -> Result<Comparison> {
    if kinds.is_empty() {
        bail!("--controllers: expected at least one controller type");
    }
    let mut speeds = speeds.to_vec();
    speeds.sort_by(f64::total_cmp);
    speeds.dedup();
    let mut all_speeds = speeds.clone();
    if !all_speeds.contains(&1.0) {
        all_speeds.push(1.0);
    }
    all_speeds.sort_by(f64::total_cmp);
    let mut at_one = Vec::new();
    for &kind in kinds {
        let s = resolve(kind).with_context(|| format!("controller '{}'", kind.name()))?;
        check_tuned(&s, &format!("{} (as '{}')", s.name, kind.name()))?;
        at_one.push(s);
    }
    let mut scenarios = Vec::new();
    for &speed in &all_speeds {
        for (&kind, s) in kinds.iter().zip(&at_one) {
            let at = if speed == 1.0 {
                s.clone()
            } else {
                s.at_speed(speed).map_err(|e| anyhow!("--speeds {}: {e}", format_sig(speed, 6)))?
            };
            scenarios.push((kind, speed, at));
        }
    }
    let labelled: Vec<(&str, &Scenario)> = scenarios.iter().map(|(k, _, s)| (k.name(), s)).collect();
    let start = Instant::now();
    let outcomes = run_tracked_cancellable(&labelled, &|i| scenarios[i].1 == 1.0, progress, cancel);
    let elapsed = start.elapsed().as_secs_f64();
    let runs = scenarios
        .into_iter()
        .zip(outcomes)
        .map(|((kind, speed, scenario), outcome)| {
            let interrupted = match &outcome {
                None => true,
                Some(Ok(t)) => t.output.failure.as_ref().is_some_and(|f| f.is_interruption()),
                Some(Err(_)) => false,
            };
            let outcome = outcome.unwrap_or_else(|| Err(NOT_RUN.to_string()));
            Run { kind, speed, scenario, outcome, interrupted }
        })
        .collect();
    Ok(Comparison { kinds: kinds.to_vec(), speeds, runs, elapsed })
}

// ---------------------------------------------------------------------------------------
// Numbers as text

/// `v` with 4 significant digits, or `-` when not finite.
fn sig(v: f64) -> String {
    if v.is_finite() {
        format_sig(v, 4)
    } else {
        "-".into()
    }
}

/// `v` in scientific notation (3 decimals), or `-`.
fn sci(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.3e}")
    } else {
        "-".into()
    }
}

/// The unit of the commands: `V`, `N·m`, or `V or N·m` for a mix.
fn command_unit(s: &Scenario) -> &'static str {
    let units: Vec<&str> = s.actuators.iter().map(|a| a.actuator().linear().command_unit).collect();
    if units.iter().all(|u| *u == "V") {
        "V"
    } else if units.iter().all(|u| *u != "V") {
        "N·m"
    } else {
        "V or N·m"
    }
}

/// The cells of one run's metrics, in the order of [`METRIC_HEADERS`].
fn metric_cells(r: &Run) -> Vec<String> {
    match &r.outcome {
        Ok(t) => {
            let m = &t.metrics;
            vec![
                sci(m.rms_error),
                sci(m.max_error),
                sig(1e3 * m.rms_tool_error),
                sig(1e3 * m.max_tool_error),
                sci(m.final_error),
                format!("{:.2}", m.peak_voltage),
                sig(m.energy),
                sig(m.saturated_time),
                format!("{:.1}", 100.0 * m.saturated_fraction),
                if m.completed { "yes".into() } else { r.status() },
            ]
        }
        Err(_) => {
            let mut cells = vec!["-".to_string(); METRIC_HEADERS.len() - 1];
            cells.push(r.status());
            cells
        }
    }
}

/// The metric columns (the peak command's unit filled in by [`headers`]).
const METRIC_HEADERS: [&str; 10] = [
    "rms error [rad]",
    "max error [rad]",
    "rms tool error [mm]",
    "max tool error [mm]",
    "final error [rad]",
    "peak command",
    "energy [J]",
    "time saturated [s]",
    "saturated [%]",
    "completed",
];

fn headers(unit: &str, first: &[&str]) -> Vec<String> {
    first
        .iter()
        .map(|h| h.to_string())
        .chain(METRIC_HEADERS.iter().map(|h| {
            if *h == "peak command" {
                format!("peak command [{unit}]")
            } else {
                h.to_string()
            }
        }))
        .collect()
}

/// The metrics at speed 1: one row per controller.
pub fn metrics_table(c: &Comparison) -> Table {
    Table {
        caption: "Tracking metrics at speed 1, one row per controller (errors e = q_ref − q over every joint and \
                  recorded sample; the tool error at the model's tool frame)"
            .into(),
        headers: headers(command_unit(c.base()), &["controller"]),
        rows: c
            .at_one()
            .iter()
            .map(|r| std::iter::once(r.kind.name().to_string()).chain(metric_cells(r)).collect())
            .collect(),
    }
}

/// The sweep: one row per speed and controller.
pub fn sweep_table(c: &Comparison) -> Table {
    Table {
        caption: "The same path at each speed factor, under each controller".into(),
        headers: headers(command_unit(c.base()), &["speed ×", "move [s]", "controller"]),
        rows: c
            .sweep()
            .iter()
            .map(|r| {
                [format_sig(r.speed, 4), sig(r.move_time()), r.kind.name().to_string()]
                    .into_iter()
                    .chain(metric_cells(r))
                    .collect()
            })
            .collect(),
    }
}

/// The gains each controller got (per joint K_p, K_d, K_i).
fn gains_table(c: &Comparison) -> Table {
    let base = c.base();
    let mut headers = vec!["controller".to_string(), "gains".to_string()];
    headers.extend((0..base.model.nv()).map(|k| base.model.joint(k).name.clone()));
    let mut rows = Vec::new();
    for r in c.at_one() {
        let g = &r.scenario.controller.gains;
        for (what, pick) in [("K_p", 0), ("K_d", 1), ("K_i", 2)] {
            let values: Vec<f64> = g.iter().map(|g| [g.kp, g.kd, g.ki][pick]).collect();
            if pick == 2 && values.iter().all(|v| *v == 0.0) {
                continue;
            }
            let mut row = vec![r.kind.name().to_string(), what.to_string()];
            row.extend(values.iter().map(|v| format!("{v:.4e}")));
            rows.push(row);
        }
    }
    Table {
        caption: "The gains (P, PD, PID, PD + gravity, feedforward: motor side, V/rad, V·s/rad, V/(rad·s); \
                  computed torque: joint-side K_p = ω² [1/s²], K_d = 2ζω [1/s])"
            .into(),
        headers,
        rows,
    }
}

/// The terminal's shorter name of a column.
fn short_header(h: &str) -> String {
    h.replace(" error", " e")
        .replace("rms tool e", "rms tool")
        .replace("max tool e", "max tool")
        .replace("peak command", "peak u")
        .replace("time saturated", "sat")
        .replace("saturated [%]", "sat [%]")
}

/// A table as fixed-width text (the shorter column names).
pub fn table_text(t: &Table) -> String {
    let headers: Vec<String> = t.headers.iter().map(|h| short_header(h)).collect();
    let mut widths: Vec<usize> = headers.iter().map(|h| h.chars().count()).collect();
    for row in &t.rows {
        for (w, cell) in widths.iter_mut().zip(row) {
            *w = (*w).max(cell.chars().count());
        }
    }
    let line = |cells: &[String]| {
        let mut s = String::new();
        for (i, (cell, w)) in cells.iter().zip(&widths).enumerate() {
            let pad = w.saturating_sub(cell.chars().count());
            if i == 0 {
                s += &format!("{cell}{}", " ".repeat(pad));
            } else if i + 1 == cells.len() {
                s += &format!("  {cell}");
            } else {
                s += &format!("  {}{cell}", " ".repeat(pad));
            }
        }
        s.trim_end().to_string() + "\n"
    };
    let mut s = line(&headers);
    for row in &t.rows {
        s += &line(row);
    }
    s
}

/// Where each controller first reaches the command limit along the sweep, one sentence each.
pub fn saturation_findings(c: &Comparison) -> Vec<String> {
    let Some(&top) = c.speeds.last() else {
        return Vec::new();
    };
    let limited = c.base().actuators.iter().any(|a| a.actuator().linear().command_limit.is_some_and(f64::is_finite));
    c.kinds
        .iter()
        .map(|&kind| {
            let runs: Vec<&Run> = c.speeds.iter().filter_map(|&v| c.get(kind, v)).collect();
            let name = kind.name();
            let first_bad = runs.iter().find(|r| !r.completed());
            let first_sat = runs.iter().find_map(|r| match &r.outcome {
                Ok(t) if t.metrics.saturated_fraction > 0.0 => Some((r, &t.metrics)),
                _ => None,
            });
            let mut s = match first_sat {
                Some((r, m)) => format!(
                    "{name} first reaches the limit at {}× (move {} s): {:.1} % of the run ({} s) at the limit, \
                     largest error {} rad",
                    format_sig(r.speed, 4),
                    sig(r.move_time()),
                    100.0 * m.saturated_fraction,
                    sig(m.saturated_time),
                    sci(m.max_error)
                ),
                None if limited => format!("{name} stays within the limit up to {}×", format_sig(top, 4)),
                None => format!("{name}: no joint has a command limit"),
            };
            if let Some(r) = first_bad {
                s += &format!("; at {}× the run {}", format_sig(r.speed, 4), r.status());
            }
            s + "."
        })
        .collect()
}

/// One sentence with each controller's largest error at speed 1, and how it compares with the
/// first controller's.
pub fn error_finding(c: &Comparison) -> String {
    let at_one = c.at_one();
    let parts: Vec<String> = at_one
        .iter()
        .map(|r| match &r.outcome {
            Ok(t) => format!("{} {} rad", r.kind.name(), sci(t.metrics.max_error)),
            Err(_) if r.interrupted => format!("{} not run (interrupted)", r.kind.name()),
            Err(_) => format!("{} could not run", r.kind.name()),
        })
        .collect();
    format!("Largest joint error at speed 1: {}.", parts.join(", "))
}

/// One sentence on the runs at `speed`: which controllers reach the command limit, and each
/// one's largest joint error.
pub fn speed_finding(c: &Comparison, speed: f64) -> String {
    let runs: Vec<&Run> = c.kinds.iter().filter_map(|&k| c.get(k, speed)).collect();
    let saturated = |r: &Run| r.outcome.as_ref().is_ok_and(|t| t.metrics.saturated_fraction > 0.0);
    let names = |rs: Vec<&Run>| rs.iter().map(|r| r.kind.name()).collect::<Vec<_>>().join(", ");
    let (sat, within): (Vec<&Run>, Vec<&Run>) = runs.iter().partition(|r| saturated(r));
    let limit = match (sat.is_empty(), within.is_empty()) {
        (true, _) => "none reaches the command limit".to_string(),
        (false, true) => "every controller reaches the command limit".to_string(),
        (false, false) => format!(
            "{} {} the command limit, {} {} within it",
            names(sat.clone()),
            if sat.len() == 1 { "reaches" } else { "reach" },
            names(within.clone()),
            if within.len() == 1 { "stays" } else { "stay" }
        ),
    };
    let errors: Vec<String> = runs
        .iter()
        .map(|r| match &r.outcome {
            Ok(t) => format!("{} {}", r.kind.name(), sci(t.metrics.max_error)),
            Err(_) => format!("{} -", r.kind.name()),
        })
        .collect();
    format!("at {}× speed {limit}; largest errors {} rad", format_sig(speed, 4), errors.join(", "))
}

// ---------------------------------------------------------------------------------------
// Plots

/// The speed-1 runs as labelled traces (a diverged one says where).
fn traces(c: &Comparison) -> Vec<(String, &Trace)> {
    c.at_one()
        .into_iter()
        .filter_map(|r| {
            let t = r.outcome.as_ref().ok()?;
            let mut label = r.kind.name().to_string();
            if let Some(f) = &t.output.failure {
                label += &format!(", diverged at {} s", format_sig(f.time, 3));
            }
            Some((label, &t.output.trace))
        })
        .collect()
}

/// Joint `j`'s tracking error under every controller, at speed 1.
pub fn error_overlay(c: &Comparison, j: usize) -> Chart {
    let name = &c.base().model.joint(j).name;
    plot::family(&format!("Tracking error, joint {name}, each controller"), &traces(c), j, "error")
}

/// Joint `j`'s command under every controller, at speed 1, with the ±limit lines.
pub fn voltage_overlay(c: &Comparison, j: usize) -> Chart {
    let name = &c.base().model.joint(j).name;
    plot::family(&format!("Actuator command, joint {name}, each controller"), &traces(c), j, "command")
}

/// One series per controller of `f(metrics)` against the speed factor.
fn speed_series(c: &Comparison, f: impl Fn(&servolab::study::TrackingMetrics) -> f64) -> Vec<Series> {
    c.kinds
        .iter()
        .map(|&kind| {
            let runs: Vec<&Run> = c.speeds.iter().filter_map(|&v| c.get(kind, v)).collect();
            Series {
                label: kind.name().to_string(),
                x: runs.iter().map(|r| r.speed).collect(),
                y: runs.iter().map(|r| r.outcome.as_ref().map_or(f64::NAN, |t| f(&t.metrics))).collect(),
                dashed: false,
            }
        })
        .collect()
}

/// log10 of the largest joint error against the speed factor, one series per controller.
pub fn speed_error_chart(c: &Comparison) -> Chart {
    Chart {
        title: "Largest joint error as the same path runs faster".into(),
        x_label: "speed factor (× the scenario's speed)".into(),
        y_label: "log10 of the largest joint error |e| [log10 rad]".into(),
        series: speed_series(c, |m| m.max_error.log10()),
        ..Chart::default()
    }
}

/// The peak command against the speed factor, with the drives' limits as horizontal lines.
pub fn speed_voltage_chart(c: &Comparison) -> Chart {
    let base = c.base();
    let unit = command_unit(base);
    // one line per distinct limit, naming its joints
    let mut limits: Vec<(f64, Vec<usize>)> = Vec::new();
    for (k, a) in base.actuators.iter().enumerate() {
        if let Some(l) = a.actuator().linear().command_limit.filter(|l| l.is_finite()) {
            match limits.iter_mut().find(|(v, _)| *v == l.abs()) {
                Some((_, joints)) => joints.push(k + 1),
                None => limits.push((l.abs(), vec![k + 1])),
            }
        }
    }
    let n = base.model.nv();
    let hlines = limits
        .into_iter()
        .map(|(l, joints)| HLine {
            y: l,
            label: if joints.len() == n {
                format!("limit {} {unit}", format_sig(l, 4))
            } else {
                let j: Vec<String> = joints.iter().map(|j| j.to_string()).collect();
                format!("limit {} {unit} (joints {})", format_sig(l, 4), j.join(", "))
            },
        })
        .collect();
    Chart {
        title: "Peak command as the same path runs faster".into(),
        x_label: "speed factor (× the scenario's speed)".into(),
        y_label: format!("largest |u| over the joints [{unit}]"),
        series: speed_series(c, |m| m.peak_voltage),
        hlines,
        ..Chart::default()
    }
}

/// Writes `chart` as `stem.svg` and `stem.png` into `dir`; returns the SVG.
fn write_chart(dir: &Path, stem: &str, chart: &Chart) -> Result<String> {
    let svg = chart.svg().map_err(|e| anyhow!("plot {stem}: {e}"))?;
    let png = chart.png(900, 500).map_err(|e| anyhow!("plot {stem}: {e}"))?;
    write_atomic(&dir.join(format!("{stem}.svg")), svg.as_bytes())?;
    write_atomic(&dir.join(format!("{stem}.png")), &png)?;
    Ok(svg)
}

// ---------------------------------------------------------------------------------------
// JSON

/// The keys of a [`TrackingMetrics`](servolab::study::TrackingMetrics) object.
const METRIC_KEYS: [&str; 14] = [
    "controller",
    "rms_error",
    "max_error",
    "rms_error_joint",
    "max_error_joint",
    "rms_tool_error",
    "max_tool_error",
    "final_error",
    "peak_voltage",
    "peak_voltage_joint",
    "energy",
    "saturated_fraction",
    "saturated_time",
    "completed",
];

/// One run's object: the [`TrackingMetrics`](servolab::study::TrackingMetrics) keys (non-finite
/// values null) with `speed`, `move_duration`, `failure` and `error` (why it could not run).
pub fn run_object(r: &Run) -> Value {
    let mut obj = match &r.outcome {
        Ok(t) => serde_json::to_value(&t.metrics).unwrap_or(Value::Null),
        // a run that could not run has every key, null
        Err(_) => {
            let mut m: serde_json::Map<String, Value> =
                METRIC_KEYS.iter().map(|k| (k.to_string(), Value::Null)).collect();
            m.insert("controller".into(), json!(r.kind.name()));
            m.insert("completed".into(), json!(false));
            Value::Object(m)
        }
    };
    if let Value::Object(m) = &mut obj {
        m.insert("speed".into(), json!(r.speed));
        m.insert("move_duration".into(), json!(r.move_time()));
        let failure = r.outcome.as_ref().ok().and_then(|t| t.output.failure.as_ref());
        m.insert("failure".into(), json!(failure));
        m.insert("error".into(), json!(r.outcome.as_ref().err()));
        m.insert("interrupted".into(), json!(r.interrupted));
    }
    obj
}

/// compare.json: the scenario, the speed-1 objects (each with `servolab run`'s run object
/// and the design warnings), the speed sweep.
fn compare_json(c: &Comparison) -> Value {
    let base = c.base();
    let controllers: Vec<Value> = c
        .at_one()
        .iter()
        .map(|r| {
            let mut o = run_object(r);
            if let (Value::Object(m), Ok(t)) = (&mut o, &r.outcome) {
                m.insert("run".into(), run_json(r.kind.name(), &r.scenario, &t.output, &t.summary));
                m.insert("warnings".into(), json!(design_warnings(&r.scenario)));
            }
            o
        })
        .collect();
    json!({
        "scenario": base.name,
        "model": base.model.name(),
        "reference": base.reference.kind.name(),
        "move_duration": base.reference.trajectory.duration(),
        "duration": base.simulation.duration,
        "interrupted": c.finished() < c.runs.len(),
        "finished": c.finished(),
        "runs": c.runs.len(),
        "controllers": controllers,
        "speeds": c.sweep().iter().map(|r| run_object(r)).collect::<Vec<_>>(),
    })
}

// ---------------------------------------------------------------------------------------
// The report

fn report(c: &Comparison, figures: &[(usize, Vec<Figure>)], speed_figures: Vec<Figure>) -> Report {
    let base = c.base();
    let sim = &base.simulation;
    let design = base.controller.designs.iter().flatten().next();
    let mut paragraphs = vec![
        format!(
            "{} controllers on scenario {} (model {}): a {} reference, the motion {} s long, {} s simulated with {} \
             (dt {} s), control {}.",
            c.kinds.len(),
            base.name,
            base.model.name(),
            base.reference.kind.name(),
            sig(base.reference.trajectory.duration()),
            sim.duration,
            sim.integrator.name(),
            sim.dt,
            sim.control_period.map_or("at every integrator step".to_string(), |p| format!("at {:.1} Hz", 1.0 / p))
        ),
        match design {
            Some(d) => format!(
                "Every controller's gains come from the same design, ζ = {}, ω = {} rad/s ([controller.tune]).",
                format_sig(d.zeta, 4),
                format_sig(d.omega, 4)
            ),
            None => "Every controller's gains come from the same [controller.tune] design.".into(),
        },
        error_finding(c),
    ];
    if c.finished() < c.runs.len() {
        paragraphs.insert(
            0,
            format!(
                "INTERRUPTED (Ctrl-C): {} of the {} runs finished; the others were not run or were stopped part-way \
                 (marked interrupted below, measured up to where they stopped).",
                c.finished(),
                c.runs.len()
            ),
        );
    }
    for r in c.at_one() {
        if !r.completed() {
            paragraphs.push(format!("{}: {}; its metrics are up to then.", r.kind.name(), r.status()));
        }
    }
    let mut sections = vec![Section {
        heading: "Comparison at speed 1".into(),
        paragraphs,
        tables: vec![metrics_table(c), gains_table(c)],
        figures: Vec::new(),
    }];
    let moves: Vec<String> =
        c.speeds.iter().filter_map(|&v| c.get(c.kinds[0], v)).map(|r| sig(r.move_time())).collect();
    let mut sweep_paragraphs = vec![format!(
        "The same path at {}× the scenario's speed (move times {} s; the settle time after the motion kept). Where \
         each controller first reaches its drives' limit:",
        c.speeds.iter().map(|v| format_sig(*v, 4)).collect::<Vec<_>>().join(", "),
        moves.join(", ")
    )];
    sweep_paragraphs.extend(saturation_findings(c));
    sweep_paragraphs.push(
        "The error chart plots log10 of the largest joint error (the chart's axes are linear): one unit up is ten \
         times the error."
            .into(),
    );
    sections.push(Section {
        heading: "Speed sweep".into(),
        paragraphs: sweep_paragraphs,
        tables: vec![sweep_table(c)],
        figures: speed_figures,
    });
    for (j, figs) in figures {
        sections.push(Section {
            heading: format!("Joint {} — {}", j + 1, base.model.joint(*j).name),
            paragraphs: Vec::new(),
            tables: Vec::new(),
            figures: figs.clone(),
        });
    }
    Report {
        title: format!("servolab compare — {}", base.name),
        subtitle: format!(
            "{} on model {}",
            c.kinds.iter().map(|k| k.name()).collect::<Vec<_>>().join(", "),
            base.model.name()
        ),
        sections,
    }
}

/// Writes compare.json, the traces at speed 1, the plots and report.html into `dir`; returns
/// compare.json's text.
pub fn write_outputs(dir: &Path, c: &Comparison) -> Result<String> {
    std::fs::create_dir_all(dir).with_context(|| format!("{}: cannot create the output directory", dir.display()))?;
    let text = format!("{}\n", serde_json::to_string_pretty(&compare_json(c))?);
    write_atomic(&dir.join("compare.json"), text.as_bytes())?;
    for r in c.at_one() {
        if let Ok(t) = &r.outcome {
            let mut csv = Vec::new();
            t.output.trace.write_csv(&mut csv)?;
            write_atomic(&dir.join(format!("trace_{}.csv", file_safe(r.kind.name()))), &csv)?;
        }
    }
    let base = c.base();
    let mut figures = Vec::new();
    for j in 0..base.model.nv() {
        let name = base.model.joint(j).name.clone();
        let safe = file_safe(&name);
        let mut figs = Vec::new();
        for (kind, chart) in [("error", error_overlay(c, j)), ("voltage", voltage_overlay(c, j))] {
            let svg = write_chart(dir, &format!("{kind}_{safe}"), &chart)?;
            figs.push(Figure { caption: format!("{name} — {kind}, every controller at speed 1"), svg });
        }
        figures.push((j, figs));
    }
    let speed_figures = vec![
        Figure {
            caption: "log10 of the largest joint error vs the speed factor".into(),
            svg: write_chart(dir, "speed_max_error", &speed_error_chart(c))?,
        },
        Figure {
            caption: "Peak command vs the speed factor, the drives' limit as a line".into(),
            svg: write_chart(dir, "speed_peak_voltage", &speed_voltage_chart(c))?,
        },
    ];
    write_atomic(&dir.join("report.html"), report(c, &figures, speed_figures).render().as_bytes())?;
    Ok(text)
}

pub fn run(a: Args) -> Result<()> {
    let kinds = parse_controllers(&a.controllers)?;
    let speeds = parse_speeds(&a.speeds)?;
    let base = load_scenario(&a.scenario)?;
    crate::args::print_warnings(&base.model);
    check_tuned(&base, &a.scenario.display().to_string())?;
    let n_runs = kinds.len() * (speeds.len() + usize::from(!speeds.contains(&1.0)));
    let bar = crate::output::progress_bar(n_runs, "runs");
    let path = a.scenario.clone();
    let cancel = crate::interrupt::flag();
    let c = compare(&|kind| Ok(load_scenario_as(&path, kind)?), &kinds, &speeds, &|| bar.inc(1), cancel)?;
    bar.finish_and_clear();

    let dir = a.out.clone().unwrap_or_else(|| PathBuf::from("out").join(format!("compare-{}", file_safe(&base.name))));
    write_outputs(&dir, &c)?;
    let warned = c.at_one().iter().map(|r| design_warnings(&r.scenario).len()).sum::<usize>();
    if warned > 0 {
        eprintln!(
            "warning: the tuned designs have {warned} warning{} (in compare.json; its voltage check assumes a step to \
             the target, not the path)",
            if warned == 1 { "" } else { "s" }
        );
    }
    let completed = c.runs.iter().filter(|r| r.completed()).count();
    let failed: Vec<&Run> = c.runs.iter().filter(|r| !r.completed() && !r.interrupted).collect();
    if !failed.is_empty() && completed > 0 {
        for r in &failed {
            eprintln!("warning: {} at {}×: {}", r.kind.name(), format_sig(r.speed, 4), r.status());
        }
    }
    if a.json {
        let list: Vec<Value> = c.at_one().iter().map(|r| run_object(r)).collect();
        print(&format!("{}\n", serde_json::to_string_pretty(&list)?));
    } else {
        let b = c.base();
        let mut out = format!(
            "{}: {} controllers on {}, a {} s {} move ({} s simulated, {}); {} runs on {} threads in {:.2} s\n\n",
            b.name,
            kinds.len(),
            b.model.name(),
            sig(b.reference.trajectory.duration()),
            b.reference.kind.name(),
            b.simulation.duration,
            b.simulation.integrator.name(),
            c.runs.len(),
            sweep::threads(),
            c.elapsed
        );
        out += "at speed 1:\n";
        out += &table_text(&metrics_table(&c));
        out += &format!("\n{}\n\nspeed sweep:\n", error_finding(&c));
        out += &table_text(&sweep_table(&c));
        out += "\n";
        for f in saturation_findings(&c) {
            out += &format!("  - {f}\n");
        }
        out += &format!("\nwrote {}/compare.json, traces, plots and report.html\n", dir.display());
        print(&out);
    }
    if c.finished() < c.runs.len() {
        return Err(Interrupted(format!(
            "interrupted: wrote the {} of {} runs that finished ({}/compare.json, report.html)",
            c.finished(),
            c.runs.len(),
            dir.display()
        ))
        .into());
    }
    if completed == 0 {
        let first = c.runs.first().map(Run::status).unwrap_or_default();
        return Err(RunFailed(format!("no run completed (the first: {first})")).into());
    }
    Ok(())
}

/// For the demo: the scenario `text` (relative paths from `base_dir`) under each of `kinds`.
pub fn compare_text(text: &str, base_dir: &Path, kinds: &[ControllerKind], speeds: &[f64]) -> Result<Comparison> {
    compare(&|kind| Ok(parse_scenario_as(text, base_dir, kind)?), kinds, speeds, &|| {}, &AtomicBool::new(false))
}
