//! `servolab playback PROGRAM.toml [--scenario S.toml] [--out DIR] [--json]`: run a taught
//! program on the simulated robot and report every point.

use crate::output::{file_safe, json_num as num, print, write_atomic};
use crate::RunFailed;
use anyhow::{Context, Result};
use serde_json::{json, Value};
use servolab::program::{load_program, Program};
use servolab::report::html::{Figure, Report, Section, Table};
use servolab::report::plot::{self, Chart, Marker, Series, VLine};
use servolab::scenario::load_scenario;
use servolab::study::playback::{default_setup, play, PlaybackOutput};
use std::path::{Path, PathBuf};

/// `servolab playback`
#[derive(clap::Args)]
pub struct Args {
    /// The program file (written by `servolab teach`, or by hand).
    pub program: PathBuf,
    /// A scenario giving the drives, the controller, the integrator and any disturbance or
    /// payload (its reference and duration are replaced by the program's). Default: the
    /// program's model with its drives, PID tuned at ω = 40 rad/s, ζ = 1, RK4 at 0.1 ms.
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Output directory for trace.csv, playback.json, the plots and report.html (default:
    /// out/NAME, NAME the program's file stem).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print the per-point results as a JSON list instead of the table.
    #[arg(long)]
    pub json: bool,
}

fn stem(path: &Path) -> String {
    path.file_stem().map_or("program".into(), |s| s.to_string_lossy().into_owned())
}

/// The per-point results as JSON objects.
pub fn points_json(out: &PlaybackOutput) -> Vec<Value> {
    out.points
        .iter()
        .enumerate()
        .map(|(k, p)| {
            json!({
                "index": k,
                "name": p.name,
                "planned_arrival": p.planned_arrival,
                "arrival": p.arrival,
                "arrival_time": p.arrival,
                "check_time": p.check_time,
                "joint_error": num(p.joint_error),
                "final_joint_error": num(p.joint_error),
                "joint_errors": p.joint_errors.iter().map(|&e| num(e)).collect::<Vec<_>>(),
                "tool_error": num(p.tool_error),
                "tool_position_error": num(p.tool_error),
                "peak_voltage": num(p.peak_voltage),
                "reached": p.reached,
            })
        })
        .collect()
}

fn table_text(out: &PlaybackOutput, program: &Program) -> String {
    let mut s = format!(
        "{:<14} {:>9} {:>9} {:>12} {:>12} {:>9} {:>8}\n",
        "point", "planned", "arrived", "joint err", "tool err", "peak u", "reached"
    );
    for p in &out.points {
        s += &format!(
            "{:<14} {:>8.3}s {:>9} {:>8.3e} rad {:>10.3e} m {:>9.3} {:>8}\n",
            p.name,
            p.planned_arrival,
            p.arrival.map_or("never".to_string(), |t| format!("{t:.3}s")),
            p.joint_error,
            p.tool_error,
            p.peak_voltage,
            if p.reached { "yes" } else { "NO" }
        );
    }
    let reached = out.points.iter().filter(|p| p.reached).count();
    s += &format!(
        "\n{reached} of {} points reached within {} rad ({} motion, {:.3} s)\n",
        out.points.len(),
        program.motion.tolerance,
        program.motion.kind.name(),
        out.schedule.end
    );
    s
}

pub fn run(a: Args) -> Result<()> {
    let (scenario, program) = match &a.scenario {
        Some(sp) => {
            let s = load_scenario(sp)?;
            crate::args::print_warnings(&s.model);
            let (p, _) = load_program(&a.program, Some(&s.model))?;
            (s, p)
        }
        None => {
            let (p, model) = load_program(&a.program, None)?;
            let s = default_setup(&p, model, &stem(&a.program)).map_err(|e| e.in_file(&a.program))?;
            (s, p)
        }
    };
    let out = play(&scenario, &program).map_err(|e| servolab::Error::Input(e.in_file(&a.program)))?;
    let dir = a.out.clone().unwrap_or_else(|| PathBuf::from("out").join(file_safe(&stem(&a.program))));
    write_outputs(&dir, &program, &out)?;
    if a.json {
        print(&format!("{}\n", serde_json::to_string_pretty(&Value::Array(points_json(&out)))?));
    } else {
        let mut s = format!(
            "{}: {} points on {} ({} s simulated)\n\n",
            a.program.display(),
            program.points.len(),
            out.scenario.model.name(),
            out.scenario.simulation.duration
        );
        s += &table_text(&out, &program);
        s += &format!("wrote {}/trace.csv, playback.json, plots and report.html\n", dir.display());
        print(&s);
    }
    if let Some(f) = &out.run.failure {
        return Err(
            RunFailed(format!("the simulation diverged {f} (the trace up to then is in {})", dir.display())).into()
        );
    }
    let missed: Vec<&str> = out.points.iter().filter(|p| !p.reached).map(|p| p.name.as_str()).collect();
    if !missed.is_empty() {
        return Err(RunFailed(format!(
            "{} of {} points not reached within {} rad: {}",
            missed.len(),
            out.points.len(),
            program.motion.tolerance,
            missed.join(", ")
        ))
        .into());
    }
    Ok(())
}

/// A vertical line at each point's planned arrival, labelled with its name.
fn arrival_lines(out: &PlaybackOutput) -> Vec<VLine> {
    out.points.iter().map(|p| VLine { x: p.planned_arrival, label: p.name.clone() }).collect()
}

/// Joint j's trace with the points marked at their checks.
fn joint_chart(out: &PlaybackOutput, program: &Program, j: usize) -> Chart {
    let tr = &out.run.trace;
    let name = &tr.joint_names[j];
    let mut c = plot::step_response(tr, j);
    c.title = format!("Joint {} ({name}): position and reference, points marked", j + 1);
    c.vlines = out.points.iter().map(|p| VLine { x: p.planned_arrival, label: p.name.clone() }).collect();
    c.markers = out
        .points
        .iter()
        .zip(&program.points)
        .map(|(r, p)| Marker { x: r.check_time, y: p.q[j], label: String::new() })
        .collect();
    c
}

/// The tool path projected on two base axes (0 x, 1 y, 2 z), the points marked.
fn path_chart(out: &PlaybackOutput, program: &Program, a: usize, b: usize) -> Chart {
    let axis = ["x", "y", "z"];
    Chart {
        title: format!("Tool path ({}), {}–{} projection", program.frame, axis[a], axis[b]),
        x_label: format!("{} [m]", axis[a]),
        y_label: format!("{} [m]", axis[b]),
        series: vec![Series {
            label: "tool path (simulated)".into(),
            x: out.tool_path.iter().map(|p| p[a]).collect(),
            y: out.tool_path.iter().map(|p| p[b]).collect(),
            dashed: false,
        }],
        markers: out
            .tool_points
            .iter()
            .zip(&program.points)
            .map(|(t, p)| Marker { x: t[a], y: t[b], label: p.name.clone() })
            .collect(),
        ..Chart::default()
    }
}

fn write_outputs(dir: &Path, program: &Program, out: &PlaybackOutput) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("{}: cannot create the output directory", dir.display()))?;
    let mut csv = Vec::new();
    out.run.trace.write_csv(&mut csv)?;
    write_atomic(&dir.join("trace.csv"), &csv)?;
    let summary = json!({
        "program": program.points.iter().map(|p| p.name.clone()).collect::<Vec<_>>(),
        "motion": program.motion.kind.name(),
        "tolerance": program.motion.tolerance,
        "duration": out.scenario.simulation.duration,
        "completed": out.run.failure.is_none(),
        "failure": out.run.failure,
        "points": points_json(out),
    });
    write_atomic(&dir.join("playback.json"), format!("{}\n", serde_json::to_string_pretty(&summary)?).as_bytes())?;
    let n = out.scenario.model.nv();
    let mut figures = Vec::new();
    let mut charts: Vec<(String, Chart)> =
        vec![("path_xy".into(), path_chart(out, program, 0, 1)), ("path_xz".into(), path_chart(out, program, 0, 2))];
    for j in 0..n {
        let name = file_safe(&out.run.trace.joint_names[j]);
        charts.push((format!("joint_{name}"), joint_chart(out, program, j)));
        let mut v = plot::command(&out.run.trace, j);
        v.vlines = arrival_lines(out);
        charts.push((format!("voltage_{name}"), v));
    }
    for (stem, chart) in charts {
        let svg = chart.svg().map_err(|e| anyhow::anyhow!("plot {stem}: {e}"))?;
        let png = chart.png(900, 500).map_err(|e| anyhow::anyhow!("plot {stem}: {e}"))?;
        write_atomic(&dir.join(format!("{stem}.svg")), svg.as_bytes())?;
        write_atomic(&dir.join(format!("{stem}.png")), &png)?;
        figures.push(Figure { caption: chart.title.clone(), svg });
    }
    let html = report(program, out, figures).render();
    write_atomic(&dir.join("report.html"), html.as_bytes())?;
    Ok(())
}

fn report(program: &Program, out: &PlaybackOutput, figures: Vec<Figure>) -> Report {
    let e = |x: f64| if x.is_finite() { format!("{x:.3e}") } else { "-".into() };
    let table = Table {
        caption: format!(
            "Per point: arrival, error at the check (end of the dwell), peak command on the way; tolerance {} rad",
            program.motion.tolerance
        ),
        headers: [
            "point",
            "planned [s]",
            "arrived [s]",
            "checked [s]",
            "joint error [rad]",
            "tool error [m]",
            "peak u",
            "reached",
        ]
        .iter()
        .map(|h| h.to_string())
        .collect(),
        rows: out
            .points
            .iter()
            .map(|p| {
                vec![
                    p.name.clone(),
                    format!("{:.3}", p.planned_arrival),
                    p.arrival.map_or("never".into(), |t| format!("{t:.3}")),
                    format!("{:.3}", p.check_time),
                    e(p.joint_error),
                    e(p.tool_error),
                    format!("{:.3}", p.peak_voltage),
                    if p.reached { "yes".into() } else { "NO".into() },
                ]
            })
            .collect(),
    };
    let s = &out.scenario;
    let mut paragraphs = vec![format!(
        "{} points, {} motion; {} s simulated with {} (dt {} s), {} controller, model {}.",
        program.points.len(),
        program.motion.kind.name(),
        s.simulation.duration,
        s.simulation.integrator.name(),
        s.simulation.dt,
        s.controller.kind.name(),
        s.model.name()
    )];
    if let Some(f) = &out.run.failure {
        paragraphs.push(format!("The run STOPPED EARLY {f}; everything up to then is shown."));
    }
    let (paths, joints): (Vec<Figure>, Vec<Figure>) =
        figures.into_iter().partition(|f| f.caption.starts_with("Tool path"));
    Report {
        title: format!(
            "servolab playback — {}",
            program.points.iter().map(|p| p.name.as_str()).collect::<Vec<_>>().join(" → ")
        ),
        subtitle: format!("model {}", s.model.name()),
        sections: vec![
            Section { heading: "Points".into(), paragraphs, tables: vec![table], figures: Vec::new() },
            Section { heading: "Tool path".into(), paragraphs: Vec::new(), tables: Vec::new(), figures: paths },
            Section { heading: "Joints".into(), paragraphs: Vec::new(), tables: Vec::new(), figures: joints },
        ],
    }
}
