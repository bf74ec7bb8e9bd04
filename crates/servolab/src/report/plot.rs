//! Line charts and range charts, rendered to SVG or PNG with plotters and the embedded font.
//!
//! A [`Chart`] is plain data (series, horizontal lines, labels); [`Chart::svg`] and
//! [`Chart::png`] draw it. The builders [`step_response`], [`error`], [`command`] and
//! [`family`] make charts from a finished [`Trace`]. Drawing is robust to bad data:
//! non-finite samples leave gaps, empty or constant data get a padded axis range, and long
//! series are decimated per pixel column (see [`decimate`]) so that a 10⁶-sample trace gives
//! a small SVG quickly with its peaks intact.

pub use super::decimate::decimate;
use super::render::{draw_chart, draw_range_chart, render_png, render_svg, Joins};
use crate::sim::setup::ReferenceKind;
use crate::sim::Trace;

/// Default SVG width [px] used by [`Chart::svg`] and [`RangeChart::svg`].
pub const SVG_WIDTH: u32 = 900;
/// Default SVG height [px] used by [`Chart::svg`] and [`RangeChart::svg`].
pub const SVG_HEIGHT: u32 = 520;
/// Smallest accepted image side [px].
pub const MIN_SIDE: u32 = 16;
/// Largest accepted image side [px] (keeps the PNG buffer bounded: ≤ 8192² · 3 bytes).
pub const MAX_SIDE: u32 = 8192;

/// One line of a chart: `y` against `x`, paired up to the shorter length.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Series {
    /// Legend text (e.g. "q (measured)", "K_P = 400").
    pub label: String,
    /// Abscissae (usually time [s]).
    pub x: Vec<f64>,
    /// Ordinates; NaN or infinite values are skipped and leave a gap.
    pub y: Vec<f64>,
    /// Draw dashed (e.g. a reference) instead of solid. A dashed line longer on screen than
    /// 25 image widths (dense noise) is drawn solid and lighter instead, to keep SVGs small.
    pub dashed: bool,
}

/// A horizontal line across the whole chart, e.g. the voltage limit ±V_max.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct HLine {
    /// Ordinate of the line (same unit as the chart's y axis).
    pub y: f64,
    /// Legend text.
    pub label: String,
}

/// A vertical line across the whole chart, e.g. the time a point of a program is due.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VLine {
    /// Abscissa of the line (same unit as the chart's x axis).
    pub x: f64,
    /// Text drawn at its top (e.g. the point's name); may be empty.
    pub label: String,
}

/// A marked point: a filled circle with a label beside it, e.g. a taught point on a tool path.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Marker {
    /// Abscissa.
    pub x: f64,
    /// Ordinate.
    pub y: f64,
    /// Text beside it; may be empty.
    pub label: String,
}

/// A line chart: several series and horizontal lines on shared axes, linear or logarithmic.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Chart {
    /// Title above the plot.
    pub title: String,
    /// x-axis description, with its unit (e.g. "time t [s]").
    pub x_label: String,
    /// y-axis description, with its unit (e.g. "position q [rad]").
    pub y_label: String,
    /// Lines, drawn in order with a colour each.
    pub series: Vec<Series>,
    /// Horizontal lines, drawn dash-dotted after the series.
    pub hlines: Vec<HLine>,
    /// Vertical lines, drawn dotted in grey behind the series, labelled at the top.
    pub vlines: Vec<VLine>,
    /// Marked points, drawn last, labelled.
    pub markers: Vec<Marker>,
    /// Logarithmic x axis: ticks at 1, 2, 5 × 10^k labelled with the value; x ≤ 0 is not drawn.
    pub log_x: bool,
    /// Logarithmic y axis, likewise.
    pub log_y: bool,
    /// Leave 5 % of the x span free at both ends, as charts with markers do: for series drawn
    /// as glyphs (a complex plane's poles) whose outermost points would sit on the frame.
    pub pad_x: bool,
}

/// A chart as a report builder gives it: the file stem it is written under (`STEM.svg`,
/// `STEM.png`), its caption as a report figure, and what it is in an error message.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NamedChart {
    /// File name without extension (`step_shoulder`).
    pub stem: String,
    /// The figure's caption in the report.
    pub caption: String,
    /// What the chart is, for an error drawing it (`step shoulder`).
    pub what: String,
    /// The chart.
    pub chart: Chart,
}

/// A range chart: per category (e.g. per joint) a bar from `min` to `max` and a marker at `mean`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RangeChart {
    /// Title above the plot.
    pub title: String,
    /// y-axis description, with its unit (e.g. "J_eff [kg·m²]").
    pub y_label: String,
    /// Category names on the x axis, one per bar.
    pub categories: Vec<String>,
    /// Lower ends of the bars (index = category; missing or non-finite entries are skipped).
    pub min: Vec<f64>,
    /// Markers (index = category).
    pub mean: Vec<f64>,
    /// Upper ends of the bars (index = category).
    pub max: Vec<f64>,
    /// Logarithmic y axis (non-positive values cannot be shown and are skipped).
    pub log_y: bool,
}

impl Chart {
    /// The chart as a standalone SVG document of [`SVG_WIDTH`] × [`SVG_HEIGHT`] px.
    ///
    /// Text is emitted as `<text>` in the font family "DejaVu Sans, sans-serif" (the layout is
    /// measured with the embedded DejaVu Sans). The only URL in it is the SVG namespace.
    pub fn svg(&self) -> Result<String, String> {
        self.svg_sized(SVG_WIDTH, SVG_HEIGHT)
    }

    /// The chart as an SVG document of `width` × `height` px.
    pub fn svg_sized(&self, width: u32, height: u32) -> Result<String, String> {
        render_svg(width, height, |root| draw_chart(self, root, Joins::Renderer))
    }

    /// The chart as a PNG image (8-bit RGB) of `width` × `height` px.
    pub fn png(&self, width: u32, height: u32) -> Result<Vec<u8>, String> {
        render_png(width, height, |root| draw_chart(self, root, Joins::Separate))
    }
}

impl RangeChart {
    /// The chart as a standalone SVG document of [`SVG_WIDTH`] × [`SVG_HEIGHT`] px.
    pub fn svg(&self) -> Result<String, String> {
        self.svg_sized(SVG_WIDTH, SVG_HEIGHT)
    }

    /// The chart as an SVG document of `width` × `height` px.
    pub fn svg_sized(&self, width: u32, height: u32) -> Result<String, String> {
        render_svg(width, height, |root| draw_range_chart(self, root))
    }

    /// The chart as a PNG image (8-bit RGB) of `w` × `h` px.
    pub fn png(&self, w: u32, h: u32) -> Result<Vec<u8>, String> {
        render_png(w, h, |root| draw_range_chart(self, root))
    }
}

// ---------------------------------------------------------------------------------------------
// Builders from a Trace
// ---------------------------------------------------------------------------------------------

/// Joint `j`'s name, or its index if the trace has no such joint.
fn joint_name(trace: &Trace, j: usize) -> String {
    trace.joint_names.get(j).cloned().unwrap_or_else(|| format!("#{j}"))
}

/// How a title names joint `j` (0-based) called `name`: "joint 2", and its name when that
/// says more than the number ("joint 2 (shoulder)"; a name `joint2` or `j2` is not repeated).
pub fn joint_label(j: usize, name: &str) -> String {
    let n = j + 1;
    let plain = name.to_ascii_lowercase().replace(['_', ' ', '-'], "");
    if name.is_empty() || plain == format!("joint{n}") || plain == format!("j{n}") || plain == format!("#{j}") {
        format!("joint {n}")
    } else {
        format!("joint {n} ({name})")
    }
}

/// The title of a response chart for a reference of this kind: "Step response", "Response
/// to a quintic move", …
pub fn response_title(kind: ReferenceKind) -> &'static str {
    match kind {
        ReferenceKind::Step { .. } => "Step response",
        ReferenceKind::Cubic => "Response to a cubic move",
        ReferenceKind::Quintic => "Response to a quintic move",
        ReferenceKind::Lspb => "Response to an LSPB move (trapezoidal velocity)",
        ReferenceKind::Via => "Response along a via-point path",
        ReferenceKind::Program => "Response to a played-back program",
    }
}

/// Signal `sig[j]` against `trace.time` (empty if joint `j` was not recorded).
fn signal_series(trace: &Trace, sig: &[Vec<f64>], j: usize, label: String, dashed: bool) -> Series {
    Series { label, x: trace.time.clone(), y: sig.get(j).cloned().unwrap_or_default(), dashed }
}

/// Unit of joint `j`'s command ("V" unless the trace says otherwise).
fn command_unit(trace: &Trace, j: usize) -> String {
    match trace.command_unit.get(j) {
        Some(u) if !u.is_empty() => u.clone(),
        _ => "V".to_string(),
    }
}

/// y-axis description for joint `j`'s command.
fn command_axis(trace: &Trace, j: usize) -> String {
    let unit = command_unit(trace, j);
    if unit == "V" {
        "voltage u [V]".to_string()
    } else {
        format!("command u [{unit}]")
    }
}

/// `±limit` lines for joint `j`'s command, if the trace has a finite limit.
fn limit_lines(trace: &Trace, j: usize) -> Vec<HLine> {
    match trace.command_limit.get(j).copied().flatten() {
        Some(l) if l.is_finite() => {
            let unit = command_unit(trace, j);
            let l = l.abs();
            vec![
                HLine { y: l, label: format!("+limit {l} {unit}") },
                HLine { y: -l, label: format!("\u{2212}limit \u{2212}{l} {unit}") },
            ]
        }
        _ => Vec::new(),
    }
}

/// Step response of joint `j`: q_j (solid) and its reference q_d (dashed) against time [s], [rad].
///
/// A joint index out of range gives a chart without series (and says so in the title).
pub fn step_response(trace: &Trace, j: usize) -> Chart {
    let name = joint_name(trace, j);
    Chart {
        title: with_missing(format!("Step response, {}", joint_label(j, &name)), trace, j),
        x_label: "time t [s]".to_string(),
        y_label: "position q [rad]".to_string(),
        series: present(
            trace,
            j,
            vec![
                signal_series(trace, &trace.q, j, "q (simulated)".to_string(), false),
                signal_series(trace, &trace.reference, j, "q_d (reference)".to_string(), true),
            ],
        ),
        hlines: Vec::new(),
        ..Chart::default()
    }
}

/// Tracking error e = q_d − q of joint `j` against time [s], [rad].
pub fn error(trace: &Trace, j: usize) -> Chart {
    let name = joint_name(trace, j);
    Chart {
        title: with_missing(format!("Tracking error, {}", joint_label(j, &name)), trace, j),
        x_label: "time t [s]".to_string(),
        y_label: "error e = q_d \u{2212} q [rad]".to_string(),
        series: present(trace, j, vec![signal_series(trace, &trace.error, j, "e (simulated)".to_string(), false)]),
        hlines: Vec::new(),
        ..Chart::default()
    }
}

/// Actuator command of joint `j` (after saturation) against time [s], [V] (or the trace's
/// unit), with the ±limit as horizontal lines if the trace has one.
pub fn command(trace: &Trace, j: usize) -> Chart {
    let name = joint_name(trace, j);
    Chart {
        title: with_missing(format!("Actuator command, {}", joint_label(j, &name)), trace, j),
        x_label: "time t [s]".to_string(),
        y_label: command_axis(trace, j),
        series: present(
            trace,
            j,
            vec![signal_series(trace, &trace.command, j, "u (after saturation)".to_string(), false)],
        ),
        hlines: limit_lines(trace, j),
        ..Chart::default()
    }
}

/// Picks one signal (`[joint][sample]`) out of a trace.
type SignalOf = fn(&Trace) -> &Vec<Vec<f64>>;

/// A sweep family: one series per `(label, trace)` of joint `j`'s `signal`, each labelled with
/// its run's label (e.g. the gain it used).
///
/// `signal` is one of "q" (adds the first run's reference q_d once, dashed), "qd", "error",
/// "command" (adds the first run's ±limit lines, if any), "current", "torque" or
/// "disturbance" (d_k). An unknown
/// signal gives a chart without series that names the problem in its title.
pub fn family(title: &str, runs: &[(String, &Trace)], j: usize, signal: &str) -> Chart {
    let first = runs.first().map(|(_, t)| *t);
    let (y_label, pick): (String, SignalOf) = match signal {
        "q" => ("position q [rad]".to_string(), |t| &t.q),
        "qd" => ("velocity q\u{307} [rad/s]".to_string(), |t| &t.qd),
        "error" => ("error e = q_d \u{2212} q [rad]".to_string(), |t| &t.error),
        "command" => (first.map_or_else(|| "voltage u [V]".to_string(), |t| command_axis(t, j)), |t| &t.command),
        "current" => ("current i [A]".to_string(), |t| &t.current),
        "torque" => ("joint torque \u{3c4} [N\u{b7}m]".to_string(), |t| &t.torque),
        "disturbance" => ("disturbance d_k [N\u{b7}m]".to_string(), |t| &t.disturbance),
        other => {
            return Chart {
                title: format!("{title} (unknown signal \u{201c}{other}\u{201d})"),
                x_label: "time t [s]".to_string(),
                y_label: String::new(),
                series: Vec::new(),
                hlines: Vec::new(),
                ..Chart::default()
            }
        }
    };
    let mut series: Vec<Series> =
        runs.iter().map(|(label, t)| signal_series(t, pick(t), j, label.clone(), false)).collect();
    let mut hlines = Vec::new();
    if let Some(t) = first {
        match signal {
            "q" => series.push(signal_series(t, &t.reference, j, "q_d (reference)".to_string(), true)),
            "command" => hlines = limit_lines(t, j),
            _ => {}
        }
    }
    Chart { title: title.to_string(), x_label: "time t [s]".to_string(), y_label, series, hlines, ..Chart::default() }
}

/// `title`, with a note if joint `j` is not in `trace`.
fn with_missing(title: String, trace: &Trace, j: usize) -> String {
    if j < trace.joints() {
        title
    } else {
        format!("{title} (no joint {j}: the trace has {})", trace.joints())
    }
}

/// `series` if joint `j` exists in `trace`, else none.
fn present(trace: &Trace, j: usize, series: Vec<Series>) -> Vec<Series> {
    if j < trace.joints() {
        series
    } else {
        Vec::new()
    }
}

// ---------------------------------------------------------------------------------------------
// Rendering
// ---------------------------------------------------------------------------------------------
