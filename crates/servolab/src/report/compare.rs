//! A controller comparison ([`Comparison`]) presented: the metrics, sweep and gains tables
//! (and the same as fixed-width text), the error and command overlays, the speed charts,
//! compare.json and the HTML report — every file of `servolab compare` as names and bytes
//! ([`files`]) for the caller to write.

use super::run::run_json;
use crate::format::file_safe;
use crate::format::{format_sig, sci_or_dash, sig_or_dash};
use crate::report::html::{Figure, Report, Section, Table};
use crate::report::plot::{self, Chart, HLine, Series};
use crate::scenario::Scenario;
use crate::sim::Trace;
use crate::study::compare::{error_finding, saturation_findings, Comparison, Run};
use crate::study::design_warnings;
use crate::study::sweep;
use crate::study::tracking::{TrackedRun, TrackingMetrics};
use serde_json::{json, Value};

/// Why the comparison's files could not be made.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// A chart could not be drawn.
    #[error("plot {stem}: {message}")]
    Plot {
        /// The chart's file stem (`error_shoulder`, `speed_max_error`, …).
        stem: String,
        /// What the plotting library said.
        message: String,
    },
    /// A trace or compare.json could not be serialized.
    #[error("{0}")]
    Io(#[from] std::io::Error),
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
                sci_or_dash(m.rms_error),
                sci_or_dash(m.max_error),
                sig_or_dash(1e3 * m.rms_tool_error),
                sig_or_dash(1e3 * m.max_tool_error),
                sci_or_dash(m.final_error),
                format!("{:.2}", m.peak_voltage),
                sig_or_dash(m.energy),
                sig_or_dash(m.saturated_time),
                format!("{:.1}", 100.0 * m.saturated_fraction),
                max_disturbance(t).map_or("-".into(), |d| format!("{d:.2}")),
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
const METRIC_HEADERS: [&str; 11] = [
    "rms error [rad]",
    "max error [rad]",
    "rms tool error [mm]",
    "max tool error [mm]",
    "final error [rad]",
    "peak command",
    "energy [J]",
    "time saturated [s]",
    "saturated [%]",
    "max |d| [N·m]",
    "completed",
];

/// The largest |d_k| over the joints and the run (coupling + velocity + gravity + the
/// external load, [`RunOutput::max_disturbance`](crate::sim::RunOutput)) [N·m].
fn max_disturbance(t: &TrackedRun) -> Option<f64> {
    t.output.max_disturbance.iter().copied().filter(|d| d.is_finite()).reduce(f64::max)
}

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
                [format_sig(r.speed, 4), sig_or_dash(r.move_time()), r.kind.name().to_string()]
                    .into_iter()
                    .chain(metric_cells(r))
                    .collect()
            })
            .collect(),
    }
}

/// The gains each controller got (per joint K_p, K_d, K_i; the K_i row left out when all
/// are zero).
pub fn gains_table(c: &Comparison) -> Table {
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

/// A table as fixed-width text (the shorter column names): the first column left-aligned,
/// the last one unpadded, the others right-aligned.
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

/// The terminal's summary: one line on the comparison (with the threads and the wall-clock
/// time), the metrics at speed 1, the error finding, the sweep and the saturation findings.
pub fn summary_text(c: &Comparison) -> String {
    let b = c.base();
    let mut out = format!(
        "{}: {} controllers on {}, a {} s {} move ({} s simulated, {}); {} runs on {} threads in {:.2} s\n\n",
        b.name,
        c.kinds.len(),
        b.model.name(),
        sig_or_dash(b.reference.trajectory.duration()),
        b.reference.kind.name(),
        b.simulation.duration,
        b.simulation.integrator.name(),
        c.runs.len(),
        sweep::threads(),
        c.elapsed
    );
    out += "at speed 1:\n";
    out += &table_text(&metrics_table(c));
    out += &format!("\n{}\n\nspeed sweep:\n", error_finding(c));
    out += &table_text(&sweep_table(c));
    out += "\n";
    for f in saturation_findings(c) {
        out += &format!("  - {f}\n");
    }
    out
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
    overlay(c, j, "Tracking error", "error")
}

/// Joint `j`'s command under every controller, at speed 1, with the ±limit lines.
pub fn voltage_overlay(c: &Comparison, j: usize) -> Chart {
    overlay(c, j, "Actuator command", "command")
}

/// Joint `j`'s disturbance d_k (coupling + velocity + gravity + the external load, as the
/// trace records it) under every controller, at speed 1; its largest |·| is the run's
/// `max_disturbance` of the joint.
pub fn disturbance_overlay(c: &Comparison, j: usize) -> Chart {
    overlay(c, j, "Disturbance d_k", "disturbance")
}

/// Joint `j`'s `signal` ([`plot::family`]) under every controller, at speed 1, titled `what`.
fn overlay(c: &Comparison, j: usize, what: &str, signal: &str) -> Chart {
    let name = &c.base().model.joint(j).name;
    plot::family(&format!("{what}, {}, each controller", plot::joint_label(j, name)), &traces(c), j, signal)
}

/// One series per controller of `f(metrics)` against the speed factor.
fn speed_series(c: &Comparison, f: impl Fn(&TrackingMetrics) -> f64) -> Vec<Series> {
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

/// The largest |d_k| (coupling + velocity + gravity + external load) of each joint against
/// its number 1 … n, one series (with markers) per controller, at speed 1.
pub fn disturbance_chart(c: &Comparison) -> Chart {
    let series = c
        .at_one()
        .iter()
        .filter_map(|r| {
            let t = r.outcome.as_ref().ok()?;
            let d = &t.output.max_disturbance;
            Some(Series {
                label: r.kind.name().to_string(),
                x: (1..=d.len()).map(|k| k as f64).collect(),
                y: d.clone(),
                dashed: false,
            })
        })
        .collect();
    Chart {
        title: "Largest disturbance |d_k| per joint, each controller".into(),
        x_label: "joint number k".into(),
        y_label: "max |d_k| over the run [N\u{b7}m]".into(),
        series,
        ..Chart::default()
    }
}

/// The largest joint error (on a logarithmic axis) against the speed factor, one series per
/// controller.
pub fn speed_error_chart(c: &Comparison) -> Chart {
    Chart {
        title: "Largest joint error as the same path runs faster".into(),
        x_label: "speed factor (× the scenario's speed)".into(),
        y_label: "largest joint error |e| [rad]".into(),
        series: speed_series(c, |m| m.max_error),
        log_y: true,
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

// ---------------------------------------------------------------------------------------
// JSON

/// The keys of a [`TrackingMetrics`] object.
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

/// One run's object: the [`TrackingMetrics`] keys (non-finite values null) with `speed`,
/// `move_duration`, `failure`, `error` (why it could not run) and `interrupted`.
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
        let t = r.outcome.as_ref().ok();
        m.insert("max_disturbance".into(), json!(t.and_then(max_disturbance)));
        m.insert("max_disturbance_joint".into(), json!(t.map(|t| &t.output.max_disturbance)));
    }
    obj
}

/// compare.json: the scenario, the speed-1 objects ([`run_object`], each that ran with the
/// `run` object of `servolab run` ([`run_json`]) and its design warnings), the speed sweep.
pub fn compare_json(c: &Comparison) -> Value {
    let base = c.base();
    let controllers: Vec<Value> = c
        .at_one()
        .iter()
        .map(|r| {
            let mut o = run_object(r);
            if let (Value::Object(m), Ok(t)) = (&mut o, &r.outcome) {
                let (run, warnings) =
                    (run_json(r.kind.name(), &r.scenario, &t.output, &t.summary), design_warnings(&r.scenario));
                m.insert("run".into(), run);
                m.insert("warnings".into(), json!(warnings));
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

/// The HTML report: the comparison at speed 1 (what ran, the design, the error finding,
/// the metrics and gains tables), the speed sweep (its findings, table and
/// `speed_figures`), then one section per joint of `figures` (joint index, its figures).
pub fn html_report(c: &Comparison, figures: &[(usize, Vec<Figure>)], speed_figures: Vec<Figure>) -> Report {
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
            sig_or_dash(base.reference.trajectory.duration()),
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
        c.speeds.iter().filter_map(|&v| c.get(c.kinds[0], v)).map(|r| sig_or_dash(r.move_time())).collect();
    let mut sweep_paragraphs = vec![format!(
        "The same path at {}× the scenario's speed (move times {} s; the settle time after the motion kept). Where \
         each controller first reaches its drives' limit:",
        c.speeds.iter().map(|v| format_sig(*v, 4)).collect::<Vec<_>>().join(", "),
        moves.join(", ")
    )];
    sweep_paragraphs.extend(saturation_findings(c));
    sweep_paragraphs.push("The error chart's error axis is logarithmic: each decade up is ten times the error.".into());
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

/// `chart` as `stem.svg` and `stem.png` (900 × 500) appended to `files`; returns the SVG.
pub(crate) fn push_chart(files: &mut Vec<(String, Vec<u8>)>, stem: &str, chart: &Chart) -> Result<String, ReportError> {
    let plot_error = |message| ReportError::Plot { stem: stem.to_string(), message };
    let svg = chart.svg().map_err(plot_error)?;
    let png = chart.png(900, 500).map_err(plot_error)?;
    files.push((format!("{stem}.svg"), svg.clone().into_bytes()));
    files.push((format!("{stem}.png"), png));
    Ok(svg)
}

/// Every file of the comparison, as (file name, contents) in the order to write them:
/// compare.json (see [`compare_json`]), the traces
/// at speed 1 (`trace_CONTROLLER.csv`), the error, command and d_k overlays of each joint
/// (`error_JOINT`, `voltage_JOINT`, `disturbance_JOINT`), the speed charts (`speed_max_error`,
/// `speed_peak_voltage`) and the largest |d_k| per joint (`max_disturbance`) as SVG and PNG, then report.html.
pub fn files(c: &Comparison) -> Result<Vec<(String, Vec<u8>)>, ReportError> {
    let mut files = Vec::new();
    let text = format!("{}\n", serde_json::to_string_pretty(&compare_json(c)).map_err(std::io::Error::from)?);
    files.push(("compare.json".to_string(), text.into_bytes()));
    for r in c.at_one() {
        if let Ok(t) = &r.outcome {
            let mut csv = Vec::new();
            t.output.trace.write_csv(&mut csv)?;
            files.push((format!("trace_{}.csv", file_safe(r.kind.name())), csv));
        }
    }
    let base = c.base();
    let mut figures = Vec::new();
    for j in 0..base.model.nv() {
        let name = base.model.joint(j).name.clone();
        let safe = file_safe(&name);
        let mut figs = Vec::new();
        for (kind, chart) in [
            ("error", error_overlay(c, j)),
            ("voltage", voltage_overlay(c, j)),
            ("disturbance", disturbance_overlay(c, j)),
        ] {
            let svg = push_chart(&mut files, &format!("{kind}_{safe}"), &chart)?;
            figs.push(Figure { caption: format!("{name} — {kind}, every controller at speed 1"), svg });
        }
        figures.push((j, figs));
    }
    let speed_figures = vec![
        Figure {
            caption: "Largest joint error (logarithmic axis) vs the speed factor".into(),
            svg: push_chart(&mut files, "speed_max_error", &speed_error_chart(c))?,
        },
        Figure {
            caption: "Peak command vs the speed factor, the drives' limit as a line".into(),
            svg: push_chart(&mut files, "speed_peak_voltage", &speed_voltage_chart(c))?,
        },
        Figure {
            caption: "Largest |d_k| of each joint under each controller, at speed 1".into(),
            svg: push_chart(&mut files, "max_disturbance", &disturbance_chart(c))?,
        },
    ];
    files.push(("report.html".to_string(), html_report(c, &figures, speed_figures).render().into_bytes()));
    Ok(files)
}
