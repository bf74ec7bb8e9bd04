//! One run's results as the front ends present them: the JSON object (`summary.json`'s run,
//! `servolab run --json`), the summary table as text, the response charts and the HTML
//! report. Everything returns values; the caller writes the files.
//!
//! ```
//! use servolab::report::run::{run_json, summary_text};
//! use servolab::scenario::parse_scenario;
//! use servolab::sim::Simulator;
//! use servolab::study::summarize;
//!
//! # fn main() -> Result<(), servolab::Error> {
//! let text = "model = \"builtin:planar2\"\n[simulation]\nduration = 0.05\n\
//!             [controller]\ntype = \"pd\"\n[controller.tune]\nomega = 20.0\n\
//!             [reference]\ntarget = [0.1, 0.0]\n";
//! let s = parse_scenario(text, std::path::Path::new("."))?;
//! let out = Simulator::new(&s).run();
//! let rows = summarize(&s, &out);
//! let json = run_json(&s.name, &s, &out, &rows);
//! assert_eq!(json["joints"].as_array().unwrap().len(), 2);
//! assert_eq!(summary_text(&rows).lines().count(), 3); // a header and one row per joint
//! # Ok(())
//! # }
//! ```

use super::compare::{push_chart, ReportError};
use super::html::{Figure, Report, Section, Table};
use super::plot::{self, NamedChart};
use crate::actuator::ActuatorSpec;
use crate::control::spec::ControllerKind;
use crate::control::tuning::closed_loop;
use crate::format::format_sig;
use crate::format::{file_safe, json_num as num, json_opt as opt};
use crate::joint::InertiaStats;
use crate::sim::setup::ReferenceKind;
use crate::sim::{RunOutput, Setup, Trace};
use crate::study::summary::tuned_inertia;
use crate::study::sweep::VariantSetup;
use crate::study::JointSummary;
use serde_json::{json, Value};

/// One run's JSON object: `{name, model, duration, integrator, control_period, completed,
/// failure, stats, joints: [{joint, controller, kp, kd, ki, ess_predicted, ess_simulated,
/// overshoot, rise_time, settling_time, ess_friction_bound, status, linear_stable, peak_voltage,
/// saturated_fraction, max_disturbance, inertia_range}, …]}`; non-finite numbers are null (e_ss
/// predicted for an unstable loop, e_ss simulated and settling time unless `status` is
/// `settled`). `inertia_range` is `servolab tune`'s (the design's gains at J_eff's min, mean
/// and max over the tuning's workspace sample, [`tuned_inertia`]) for a tuned P/PD/PID joint
/// of a model, else null. Type `lqr` adds `lqr: {q_pos, q_vel, r, k: [k_θ, k_θ̇], poles}`.
pub fn run_json(name: &str, s: &Setup, out: &RunOutput, rows: &[JointSummary]) -> Value {
    let ranges = tuned_inertia(s);
    let range = |k: usize| match (ranges.get(k), s.controller.designs.get(k)) {
        (Some(Some(st)), Some(Some(d))) => super::tune::inertia_range_json_over(st, d),
        _ => Value::Null,
    };
    let sim = &s.simulation;
    run_json_parts(name, s.model.name(), sim.duration, sim.integrator.name(), sim.control_period, &range, out, rows)
}

/// [`run_json`] of a sweep's variant, from what the sweep kept of its scenario
/// ([`VariantSetup`]): the same object.
pub fn variant_run_json(name: &str, v: &VariantSetup, out: &RunOutput, rows: &[JointSummary]) -> Value {
    let range = |k: usize| v.inertia_range.get(k).cloned().unwrap_or(Value::Null);
    run_json_parts(name, &v.model, v.duration, v.integrator.name(), v.control_period, &range, out, rows)
}

/// [`run_json`] of its parts: `range(k)` is joint k's `inertia_range`.
#[allow(clippy::too_many_arguments)]
fn run_json_parts(
    name: &str,
    model: &str,
    duration: f64,
    integrator: &str,
    control_period: Option<f64>,
    range: &dyn Fn(usize) -> Value,
    out: &RunOutput,
    rows: &[JointSummary],
) -> Value {
    let joints: Vec<Value> = rows
        .iter()
        .enumerate()
        .map(|(k, r)| {
            let range = range(k);
            let mut o = json!({
                "joint": r.joint, "controller": r.controller, "kp": r.kp, "kd": r.kd, "ki": r.ki,
                "ess_predicted": num(r.ess_predicted), "ess_simulated": num(r.ess_simulated),
                "overshoot": opt(r.overshoot), "rise_time": opt(r.rise_time), "settling_time": opt(r.settling_time),
                "ess_friction_bound": num(r.ess_friction_bound),
                "status": r.status.as_str(), "linear_stable": r.linear_stable,
                "peak_voltage": num(r.peak_voltage), "saturated_fraction": r.saturated_fraction,
                "max_disturbance": num(r.max_disturbance),
                "inertia_range": range,
            });
            if let Some(l) = &r.lqr {
                o["lqr"] = serde_json::to_value(l).expect("serializable");
            }
            o
        })
        .collect();
    json!({
        "name": name,
        "model": model,
        "duration": duration,
        "integrator": integrator,
        "control_period": control_period,
        "completed": out.failure.is_none(),
        "interrupted": out.failure.as_ref().is_some_and(|f| f.is_interruption()),
        "failure": out.failure,
        "stats": out.stats,
        "joints": joints,
    })
}

/// `summary.json` of a run: `{scenario, runs: [`[`run_json`]`]}`.
pub fn summary_json(s: &Setup, out: &RunOutput, rows: &[JointSummary]) -> Value {
    json!({"scenario": s.name, "runs": [run_json(&s.name, s, out, rows)]})
}

/// The summary table as text: a header line and one line per joint (`-` where a value is not
/// defined: no steady state, no settling, no step, a failed run).
pub fn summary_text(rows: &[JointSummary]) -> String {
    let f = |x: Option<f64>, unit: &str| x.map_or("-".to_string(), |v| format!("{v:.4}{unit}"));
    let e = |x: f64, w: usize, p: usize| if x.is_finite() { format!("{x:>w$.p$e}") } else { format!("{:>w$}", "-") };
    let mut s = format!(
        "{:<12} {:>4} {:>11} {:>11} {:>11} {:>12} {:>11} {:>12} {:>9} {:>9} {:>10} {:>11} {:>9} {:>6} {:>9}\n",
        "joint",
        "ctl",
        "kp",
        "kd",
        "ki",
        "e_ss pred",
        "± friction",
        "e_ss sim",
        "overshoot",
        "rise",
        "settling",
        "status",
        "peak u",
        "sat",
        "max |d|"
    );
    for r in rows {
        s += &format!(
            "{:<12} {:>4} {:>11.4e} {:>11.4e} {:>11.4e} {} {} {} {:>9} {:>9} {:>10} {:>11} {:>9.3} {:>5.1}% {:>9.3}\n",
            r.joint,
            r.controller,
            r.kp,
            r.kd,
            r.ki,
            e(r.ess_predicted, 12, 4),
            e(r.ess_friction_bound, 11, 3),
            e(r.ess_simulated, 12, 4),
            f(r.overshoot, "%"),
            f(r.rise_time, "s"),
            f(r.settling_time, "s"),
            r.status.as_str(),
            r.peak_voltage,
            100.0 * r.saturated_fraction,
            r.max_disturbance,
        );
    }
    s
}

/// Joint `j`'s position and reference, titled by the reference ([`plot::response_title`]).
/// For a step of a P/PD/PID loop whose design is known, the linear prediction is drawn
/// over it: the designed loop's exact step response Θ/Θ_d (docs/theory.md §4) from the
/// step's start to its target, and the predicted rest position q_d − e_ss (± the friction
/// band when there is Coulomb friction).
pub fn response_chart(s: &Setup, out: &RunOutput, j: usize) -> plot::Chart {
    response_chart_with(s, out, j, None)
}

/// [`response_chart`] with the predicted rest position from `row` (the joint's summary).
pub fn response_chart_with(s: &Setup, out: &RunOutput, j: usize, row: Option<&JointSummary>) -> plot::Chart {
    let mut c = plot::step_response(&out.trace, j);
    c.title = c.title.replacen("Step response", plot::response_title(s.reference.kind), 1);
    if let Some(p) = predicted_step(s, out, j) {
        c.series.push(p);
    }
    if let (Some(r), Some(&target)) = (row, s.reference.target.get(j)) {
        if matches!(s.reference.kind, ReferenceKind::Step { .. }) {
            c.series.extend(ess_lines(&out.trace, target, -1.0, r));
        }
    }
    c
}

/// Joint `j`'s tracking error, with the predicted e_ss (± the friction band) from `row`.
pub fn error_chart(s: &Setup, out: &RunOutput, j: usize, row: Option<&JointSummary>) -> plot::Chart {
    let mut c = plot::error(&out.trace, j);
    if let Some(r) = row {
        if matches!(s.reference.kind, ReferenceKind::Step { .. }) {
            c.series.extend(ess_lines(&out.trace, 0.0, 1.0, r));
        }
    }
    c
}

/// Horizontal lines at `base + sign · e_ss` and, when the friction band is not 0, at its
/// edges, over the trace's time span; none when e_ss is not finite.
fn ess_lines(trace: &Trace, base: f64, sign: f64, r: &JointSummary) -> Vec<plot::Series> {
    let (Some(&t0), Some(&t1)) = (trace.time.first(), trace.time.last()) else { return Vec::new() };
    if !r.ess_predicted.is_finite() {
        return Vec::new();
    }
    let line = |y: f64, label: String| plot::Series { label, x: vec![t0, t1], y: vec![y, y], dashed: true };
    let centre = base + sign * r.ess_predicted;
    let what = if sign < 0.0 { "q_d \u{2212} e_ss" } else { "e_ss" };
    let mut v = vec![line(centre, format!("{what}, e_ss = {} rad (design)", format_sig(r.ess_predicted, 3)))];
    let band = r.ess_friction_bound;
    if band.is_finite() && band > 0.0 {
        v.push(line(centre + band, format!("\u{b1} friction ({} rad)", format_sig(band, 3))));
        v.push(line(centre - band, String::new()));
    }
    v
}

/// The designed loop's step response for joint `j` of a step reference, scaled from the
/// step's start to its target, on the trace's time span (at most 2000 points); `None` for
/// another reference, a model-based controller, a joint without a design or that does not move.
fn predicted_step(s: &Setup, out: &RunOutput, j: usize) -> Option<plot::Series> {
    let ReferenceKind::Step { at } = s.reference.kind else { return None };
    if !matches!(s.controller.kind, ControllerKind::P | ControllerKind::Pd | ControllerKind::Pid | ControllerKind::Lqr)
    {
        return None;
    }
    let design = s.controller.designs.get(j)?.as_ref()?;
    let gains = s.controller.gains.get(j)?;
    let (q0, q1) = (*s.reference.start.get(j)?, *s.reference.target.get(j)?);
    if q1 == q0 {
        return None;
    }
    let cl = closed_loop(&design.plant, gains, s.controller.derivative);
    if !cl.is_stable() {
        return None;
    }
    let (t0, t1) = (*out.trace.time.first()?, *out.trace.time.last()?);
    let n = 2000;
    let t: Vec<f64> = (0..=n).map(|k| t0 + (t1 - t0) * k as f64 / n as f64).collect();
    let tau: Vec<f64> = t.iter().map(|&t| (t - at).max(0.0)).collect();
    let y = cl.step_response(&tau).ok()?;
    let y = t.iter().zip(y).map(|(&t, y)| if t < at { q0 } else { q0 + (q1 - q0) * y }).collect();
    Some(plot::Series { label: "linear design".into(), x: t, y, dashed: true })
}

/// The run's charts, each with its joint (0-based): per joint the response
/// (`step_NAME`), the tracking error (`error_NAME`) and the command (`voltage_NAME`), NAME
/// the joint's [`file_safe`] name.
pub fn charts(s: &Setup, out: &RunOutput) -> Vec<(usize, NamedChart)> {
    charts_with(s, out, &[])
}

/// [`charts`] with the design's predictions drawn on the step and error charts (see
/// [`response_chart_with`], [`error_chart`]) and, for a tuned P/PD/PID joint, its design's
/// Bode gain (`bode_gain_NAME`) and root locus (`root_locus_NAME`); `rows` are the run's
/// summaries, one per joint.
pub fn charts_with(s: &Setup, out: &RunOutput, rows: &[JointSummary]) -> Vec<(usize, NamedChart)> {
    let mut charts = Vec::new();
    for j in 0..s.model.nv() {
        let name = &out.trace.joint_names[j];
        for (kind, chart) in [
            ("step", response_chart_with(s, out, j, rows.get(j))),
            ("error", error_chart(s, out, j, rows.get(j))),
            ("voltage", plot::command(&out.trace, j)),
        ] {
            charts.push((
                j,
                NamedChart {
                    stem: format!("{kind}_{}", file_safe(name)),
                    caption: format!("{} — {kind}", name),
                    what: format!("{kind} {name}"),
                    chart,
                },
            ));
        }
        // a tuned P/PD/PID joint: its design's Bode gain and root locus
        let tuned = matches!(s.controller.kind, ControllerKind::P | ControllerKind::Pd | ControllerKind::Pid);
        if let (true, false, Some(Some(d))) = (tuned, rows.is_empty(), s.controller.designs.get(j)) {
            for c in super::tune::plots(d).into_iter().filter(|c| c.stem == "bode_gain" || c.stem == "root_locus") {
                charts.push((
                    j,
                    NamedChart {
                        stem: format!("{}_{}", c.stem, file_safe(name)),
                        caption: format!("{name} — the design: {}", c.caption),
                        what: format!("{} {name}", c.what),
                        chart: c.chart,
                    },
                ));
            }
        }
    }
    charts
}

/// Joint `j`'s [`super::tune::inertia_range_table`] for the loop the run uses, if `ranges`
/// ([`tuned_inertia`] of `s`) has its J_eff range.
pub fn inertia_range_table(s: &Setup, ranges: &[Option<InertiaStats>], j: usize) -> Option<Table> {
    let st = ranges.get(j)?.as_ref()?;
    let d = s.controller.designs.get(j)?.as_ref()?;
    let pid = s.controller.kind == ControllerKind::Pid;
    Some(super::tune::inertia_range_table(&format!("Joint {}", j + 1), st, d, pid))
}

/// The report of a run: the summary and model tables, then one section per joint with its
/// J_eff-range table (a tuned joint of a model) and its `figures` (each tagged with its
/// joint, 0-based, as [`charts`] gives them).
pub fn report(s: &Setup, out: &RunOutput, rows: &[JointSummary], figures: Vec<(usize, Figure)>) -> Report {
    let g = |x: f64| if x.is_finite() { format!("{x:.5e}") } else { "-".into() };
    let o = |x: Option<f64>| x.map_or("-".into(), |v| format!("{v:.4}"));
    let summary = Table {
        caption: "Per joint: the linear design's prediction beside the simulation".into(),
        headers: [
            "joint",
            "controller",
            "K_p",
            "K_d",
            "K_i",
            "e_ss predicted [rad]",
            "± friction [rad]",
            "e_ss simulated [rad]",
            "overshoot [%]",
            "rise [s]",
            "settling [s]",
            "status",
            "peak command",
            "time saturated",
            "max |d_k| [N·m]",
        ]
        .iter()
        .map(|h| h.to_string())
        .collect(),
        rows: rows
            .iter()
            .map(|r| {
                vec![
                    r.joint.clone(),
                    r.controller.clone(),
                    g(r.kp),
                    g(r.kd),
                    g(r.ki),
                    g(r.ess_predicted),
                    g(r.ess_friction_bound),
                    g(r.ess_simulated),
                    o(r.overshoot),
                    o(r.rise_time),
                    o(r.settling_time),
                    r.status.as_str().to_string(),
                    format!("{:.3}", r.peak_voltage),
                    format!("{:.1} %", 100.0 * r.saturated_fraction),
                    format!("{:.3}", r.max_disturbance),
                ]
            })
            .collect(),
    };
    let model = Table {
        caption: format!("Model {} and its actuators", s.model.name()),
        headers: ["joint", "actuator", "N", "J_m [kg·m²]", "B_eff", "K", "limit"]
            .iter()
            .map(|h| h.to_string())
            .collect(),
        rows: s
            .actuators
            .iter()
            .enumerate()
            .map(|(k, a)| {
                let lin = a.actuator().linear();
                vec![
                    s.model.joint(k).name.clone(),
                    match a {
                        ActuatorSpec::Motor(_) => "DC motor".to_string(),
                        ActuatorSpec::Torque(_) => "torque source".to_string(),
                    },
                    format!("{}", lin.gear_ratio),
                    g(lin.inertia),
                    g(lin.damping),
                    g(lin.gain),
                    lin.command_limit.map_or("-".into(), |l| format!("{l} {}", lin.command_unit)),
                ]
            })
            .collect(),
    };
    let sim = &s.simulation;
    let mut paragraphs = vec![format!(
        "{} s simulated with {} (dt {} s), control {}.",
        sim.duration,
        sim.integrator.name(),
        sim.dt,
        sim.control_period.map_or("at every integrator step".to_string(), |p| format!("at {:.1} Hz", 1.0 / p))
    )];
    if let Some(f) = &out.failure {
        paragraphs.push(format!("The run STOPPED EARLY {f}; everything up to then is shown."));
    }
    let mut sections =
        vec![Section { heading: "Summary".into(), paragraphs, tables: vec![summary, model], figures: Vec::new() }];
    let ranges = tuned_inertia(s);
    for j in 0..s.model.nv() {
        sections.push(Section {
            heading: format!("Joint {} — {}", j + 1, s.model.joint(j).name),
            paragraphs: Vec::new(),
            tables: inertia_range_table(s, &ranges, j).into_iter().collect(),
            figures: figures.iter().filter(|(k, _)| *k == j).map(|(_, f)| f.clone()).collect(),
        });
    }
    Report { title: format!("servolab — {}", s.name), subtitle: format!("model {}", s.model.name()), sections }
}

/// Every file of a run, as (file name, contents) in the order to write them: trace.csv,
/// summary.json ([`summary_json`]), each chart of [`charts_with`] as SVG and PNG, then
/// report.html — what `servolab run` writes into its output folder.
pub fn files(s: &Setup, out: &RunOutput, rows: &[JointSummary]) -> Result<Vec<(String, Vec<u8>)>, ReportError> {
    let mut files = Vec::new();
    let mut csv = Vec::new();
    out.trace.write_csv(&mut csv)?;
    files.push(("trace.csv".to_string(), csv));
    let summary = summary_json(s, out, rows);
    let text = format!("{}\n", serde_json::to_string_pretty(&summary).map_err(std::io::Error::from)?);
    files.push(("summary.json".to_string(), text.into_bytes()));
    let mut figures = Vec::new();
    for (j, c) in charts_with(s, out, rows) {
        let svg = push_chart(&mut files, &c.stem, &c.chart)?;
        figures.push((j, Figure { caption: c.caption, svg }));
    }
    files.push(("report.html".to_string(), report(s, out, rows, figures).render().into_bytes()));
    Ok(files)
}
