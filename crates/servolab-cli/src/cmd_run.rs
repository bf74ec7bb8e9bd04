//! `servolab run SCENARIO.toml [--out DIR]`: simulate, print the summary table, write the
//! trace, the summary, the plots and the report.

use crate::output::{file_safe, json_num as num, print, write_atomic};
use crate::RunFailed;
use anyhow::{Context, Result};
use serde_json::{json, Value};
use servolab::report::html::{Figure, Report, Section, Table};
use servolab::report::plot;
use servolab::scenario::{load_scenario, ActuatorSpec, Scenario};
use servolab::sim::{RunOutput, Simulator};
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

fn opt(x: Option<f64>) -> Value {
    match x {
        Some(v) if v.is_finite() => json!(v),
        _ => Value::Null,
    }
}

/// One run's JSON object: `{name, failure, stats, joints: [{controller, kp, kd, ki,
/// ess_predicted, ess_simulated, overshoot, rise_time, settling_time, peak_voltage,
/// saturated_fraction, max_disturbance}, …]}`.
pub fn run_json(name: &str, s: &Scenario, out: &RunOutput, rows: &[JointSummary]) -> Value {
    let joints: Vec<Value> = rows
        .iter()
        .map(|r| {
            json!({
                "joint": r.joint, "controller": r.controller, "kp": r.kp, "kd": r.kd, "ki": r.ki,
                "ess_predicted": num(r.ess_predicted), "ess_simulated": num(r.ess_simulated),
                "overshoot": opt(r.overshoot), "rise_time": opt(r.rise_time), "settling_time": opt(r.settling_time),
                "ess_friction_bound": num(r.ess_friction_bound),
                "peak_voltage": num(r.peak_voltage), "saturated_fraction": r.saturated_fraction,
                "max_disturbance": num(r.max_disturbance),
            })
        })
        .collect();
    json!({
        "name": name,
        "model": s.model.name(),
        "duration": s.simulation.duration,
        "integrator": s.simulation.integrator.name(),
        "control_period": s.simulation.control_period,
        "completed": out.failure.is_none(),
        "failure": out.failure,
        "stats": out.stats,
        "joints": joints,
    })
}

/// The summary table as text.
pub fn summary_text(rows: &[JointSummary]) -> String {
    let f = |x: Option<f64>, unit: &str| x.map_or("-".to_string(), |v| format!("{v:.4}{unit}"));
    let mut s = format!(
        "{:<12} {:>4} {:>11} {:>11} {:>11} {:>12} {:>11} {:>12} {:>9} {:>9} {:>10} {:>9} {:>6} {:>9}\n",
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
        "peak u",
        "sat",
        "max |d|"
    );
    for r in rows {
        s += &format!(
            "{:<12} {:>4} {:>11.4e} {:>11.4e} {:>11.4e} {:>12.4e} {:>11.3e} {:>12.4e} {:>9} {:>9} {:>10} {:>9.3} {:>5.1}% {:>9.3}\n",
            r.joint,
            r.controller,
            r.kp,
            r.kd,
            r.ki,
            r.ess_predicted,
            r.ess_friction_bound,
            r.ess_simulated,
            f(r.overshoot, "%"),
            f(r.rise_time, "s"),
            match (r.settling_time, r.overshoot) {
                (Some(v), _) => format!("{v:.4}s"),
                (None, Some(_)) => "never".to_string(),
                (None, None) => "-".to_string(), // the joint did not move
            },
            r.peak_voltage,
            100.0 * r.saturated_fraction,
            r.max_disturbance,
        );
    }
    s
}

/// Writes trace.csv, summary.json, the plots and report.html into `dir`.
pub fn write_outputs(dir: &Path, s: &Scenario, out: &RunOutput, rows: &[JointSummary]) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("{}: cannot create the output directory", dir.display()))?;
    let mut csv = Vec::new();
    out.trace.write_csv(&mut csv)?;
    write_atomic(&dir.join("trace.csv"), &csv)?;
    let summary = json!({"scenario": s.name, "runs": [run_json(&s.name, s, out, rows)]});
    write_atomic(&dir.join("summary.json"), format!("{}\n", serde_json::to_string_pretty(&summary)?).as_bytes())?;
    let mut figures = Vec::new();
    for j in 0..s.model.nv() {
        let name = &out.trace.joint_names[j];
        for (kind, chart) in [
            ("step", response_chart(s, out, j)),
            ("error", plot::error(&out.trace, j)),
            ("voltage", plot::command(&out.trace, j)),
        ] {
            let svg = chart.svg().map_err(|e| anyhow::anyhow!("plot {kind} {name}: {e}"))?;
            let png = chart.png(900, 500).map_err(|e| anyhow::anyhow!("plot {kind} {name}: {e}"))?;
            let stem = format!("{kind}_{}", file_safe(name));
            write_atomic(&dir.join(format!("{stem}.svg")), svg.as_bytes())?;
            write_atomic(&dir.join(format!("{stem}.png")), &png)?;
            figures.push((j, Figure { caption: format!("{} — {kind}", name), svg }));
        }
    }
    let html = report(s, out, rows, figures).render();
    write_atomic(&dir.join("report.html"), html.as_bytes())?;
    Ok(())
}

/// Joint j's position and reference: "Step response" for a step, else named by the motion.
fn response_chart(s: &Scenario, out: &RunOutput, j: usize) -> plot::Chart {
    let mut c = plot::step_response(&out.trace, j);
    if !matches!(s.reference.kind, servolab::scenario::ReferenceKind::Step { .. }) {
        c.title = c.title.replacen("Step response", &format!("Tracking a {} reference", s.reference.kind.name()), 1);
    }
    c
}

fn report(s: &Scenario, out: &RunOutput, rows: &[JointSummary], figures: Vec<(usize, Figure)>) -> Report {
    let g = |x: f64| format!("{x:.5e}");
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
                    match (r.settling_time, r.overshoot) {
                        (Some(v), _) => format!("{v:.4}"),
                        (None, Some(_)) => "never".into(),
                        (None, None) => "-".into(),
                    },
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
    for j in 0..s.model.nv() {
        sections.push(Section {
            heading: format!("Joint {} — {}", j + 1, s.model.joint(j).name),
            paragraphs: Vec::new(),
            tables: Vec::new(),
            figures: figures.iter().filter(|(k, _)| *k == j).map(|(_, f)| f.clone()).collect(),
        });
    }
    Report { title: format!("servolab — {}", s.name), subtitle: format!("model {}", s.model.name()), sections }
}

/// The tuned designs' warnings (saturation, stability, K_d < 0), one line each.
pub fn design_warnings(s: &Scenario) -> Vec<String> {
    let mut out = Vec::new();
    for (k, d) in s.controller.designs.iter().enumerate() {
        if let Some(d) = d {
            for w in &d.warnings {
                out.push(format!("joint {} '{}': {}: {}", k + 1, s.model.joint(k).name, w.limit, w.message));
            }
        }
    }
    out
}

pub fn run(a: Args) -> Result<()> {
    let s = load_scenario(&a.scenario)?;
    crate::args::print_warnings(&s.model);
    for w in design_warnings(&s) {
        eprintln!("warning: {w}");
    }
    let out = Simulator::new(&s).run();
    let rows = summarize(&s, &out);
    let dir = a.out.clone().unwrap_or_else(|| PathBuf::from("out").join(file_safe(&s.name)));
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
    if let Some(f) = &out.failure {
        return Err(
            RunFailed(format!("the simulation diverged {f} (the trace up to then is in {})", dir.display())).into()
        );
    }
    Ok(())
}
