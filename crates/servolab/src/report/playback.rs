//! A playback's results as the front ends present them: the per-point JSON objects
//! (`servolab playback --json`, `playback.json`'s `points`), `playback.json`, the table as
//! text, the charts (tool path projections, each joint with its points marked, each
//! command) and the HTML report. Everything returns values; the caller writes the files.

use super::html::{Figure, Report, Section, Table};
use super::plot::{self, Chart, Marker, NamedChart, Series, VLine};
use crate::format::{file_safe, json_num as num, sci_or_dash};
use crate::program::Program;
use crate::study::playback::PlaybackOutput;
use serde_json::{json, Value};

/// The per-point results as JSON objects: `{index, name, planned_arrival, arrival,
/// arrival_time, check_time, joint_error, final_joint_error, joint_errors, tool_error,
/// tool_position_error, peak_voltage, reached}`; non-finite errors are null.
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

/// playback.json: `{program (the point names), motion, tolerance, duration, completed,
/// failure, points: [`[`points_json`]`]}`.
pub fn summary_json(program: &Program, out: &PlaybackOutput) -> Value {
    json!({
        "program": program.points.iter().map(|p| p.name.clone()).collect::<Vec<_>>(),
        "motion": program.motion.kind.name(),
        "tolerance": program.motion.tolerance,
        "duration": out.scenario.simulation.duration,
        "completed": out.run.failure.is_none(),
        "failure": out.run.failure,
        "points": points_json(out),
    })
}

/// The per-point table as text (a header, one line per point) and a last line with how
/// many points were reached.
pub fn table_text(out: &PlaybackOutput, program: &Program) -> String {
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

/// A vertical line at each point's planned arrival, labelled with its name.
fn arrival_lines(out: &PlaybackOutput) -> Vec<VLine> {
    out.points.iter().map(|p| VLine { x: p.planned_arrival, label: p.name.clone() }).collect()
}

/// Joint j's trace with the points marked at their checks.
fn joint_chart(out: &PlaybackOutput, program: &Program, j: usize) -> Chart {
    let tr = &out.run.trace;
    let name = &tr.joint_names[j];
    let mut c = plot::step_response(tr, j);
    c.title = format!("Position and reference, {}, points marked", plot::joint_label(j, name));
    c.vlines = arrival_lines(out);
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

/// The playback's charts: the tool path's x–y and x–z projections (`path_xy`, `path_xz`),
/// then per joint its position with the points marked (`joint_NAME`) and its command with
/// the arrivals marked (`voltage_NAME`), NAME the joint's [`file_safe`] name. Each caption
/// is the chart's title.
pub fn charts(out: &PlaybackOutput, program: &Program) -> Vec<NamedChart> {
    let mut charts: Vec<(String, Chart)> =
        vec![("path_xy".into(), path_chart(out, program, 0, 1)), ("path_xz".into(), path_chart(out, program, 0, 2))];
    for j in 0..out.scenario.model.nv() {
        let name = file_safe(&out.run.trace.joint_names[j]);
        charts.push((format!("joint_{name}"), joint_chart(out, program, j)));
        let mut v = plot::command(&out.run.trace, j);
        v.vlines = arrival_lines(out);
        charts.push((format!("voltage_{name}"), v));
    }
    charts
        .into_iter()
        .map(|(stem, chart)| NamedChart { caption: chart.title.clone(), what: stem.clone(), stem, chart })
        .collect()
}

/// The report of a playback: the per-point table, then the tool path and the joints'
/// `figures` (those of [`charts`], in its order; a figure goes under "Tool path" when its
/// caption starts so).
pub fn report(program: &Program, out: &PlaybackOutput, figures: Vec<Figure>) -> Report {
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
                    sci_or_dash(p.joint_error),
                    sci_or_dash(p.tool_error),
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

/// Every file of a playback, as (file name, contents) in the order to write them:
/// trace.csv, playback.json ([`summary_json`]), each chart of [`charts`] as SVG and PNG,
/// then report.html — what `servolab playback` writes into its output folder.
pub fn files(program: &Program, out: &PlaybackOutput) -> Result<Vec<(String, Vec<u8>)>, super::compare::ReportError> {
    let mut files = Vec::new();
    let mut csv = Vec::new();
    out.run.trace.write_csv(&mut csv)?;
    files.push(("trace.csv".to_string(), csv));
    let summary = summary_json(program, out);
    let text = format!("{}\n", serde_json::to_string_pretty(&summary).map_err(std::io::Error::from)?);
    files.push(("playback.json".to_string(), text.into_bytes()));
    let mut figures = Vec::new();
    for chart in charts(out, program) {
        let svg = super::compare::push_chart(&mut files, &chart.stem, &chart.chart)?;
        figures.push(Figure { caption: chart.caption, svg });
    }
    files.push(("report.html".to_string(), report(program, out, figures).render().into_bytes()));
    Ok(files)
}
