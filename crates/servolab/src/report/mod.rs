//! Plots and the HTML report. Reads finished [`Trace`](crate::sim::Trace)s and plain numbers,
//! never the live simulator.
//!
//! - [`plot`]: line charts ([`plot::Chart`]) and range charts ([`plot::RangeChart`]) to SVG or
//!   PNG, with builders from a trace (step response, error, command, sweep family). Text uses
//!   the embedded DejaVu Sans, so no system font is needed.
//! - [`html`]: one self-contained HTML file (inline CSS, figures inlined as SVG, no external
//!   references) with a table of contents, paragraphs, tables and figures.
//! - [`run`], [`sweep`], [`monte_carlo`], [`playback`]: what the front ends show of a run, a
//!   sweep, a Monte-Carlo study and a playback — the JSON objects, the tables as text, the
//!   charts ([`plot::NamedChart`]: a chart with its file stem and caption) and the HTML
//!   report of each.
//!
//! Everything returns values (strings, bytes, JSON, charts); the caller writes files
//! (atomically).
//!
//! ```
//! use servolab::report::{html, plot};
//!
//! let t: Vec<f64> = (0..200).map(|k| k as f64 * 0.01).collect();
//! let chart = plot::Chart {
//!     title: "Step response".into(),
//!     x_label: "time t [s]".into(),
//!     y_label: "position q [rad]".into(),
//!     series: vec![plot::Series {
//!         label: "q".into(),
//!         x: t.clone(),
//!         y: t.iter().map(|t| 1.0 - (-5.0 * t).exp()).collect(),
//!         dashed: false,
//!     }],
//!     ..plot::Chart::default() // no horizontal or vertical lines, no markers
//! };
//! let svg = chart.svg().unwrap();
//! let report = html::Report {
//!     title: "Joint 1".into(),
//!     subtitle: "PD, K_P = 100".into(),
//!     sections: vec![html::Section {
//!         heading: "Response".into(),
//!         paragraphs: vec!["Overshoot < 5 %.".into()],
//!         tables: vec![],
//!         figures: vec![html::Figure { caption: "q(t)".into(), svg }],
//!     }],
//! };
//! assert!(report.render().contains("Overshoot &lt; 5 %."));
//! ```

pub mod compare;
pub mod couple;
mod decimate;
mod font;
pub mod html;
pub mod ik;
pub mod joints;
pub mod model;
pub mod monte_carlo;
pub mod playback;
pub mod plot;
mod render;
pub mod run;
pub mod sweep;
mod text;
pub mod tune;

/// Each chart of `charts` as `STEM.svg` and `STEM.png` (900 × 500 px), as (file name,
/// contents) to write.
pub fn chart_files(charts: &[plot::NamedChart]) -> Result<Vec<(String, Vec<u8>)>, compare::ReportError> {
    let mut files = Vec::new();
    for c in charts {
        compare::push_chart(&mut files, &c.stem, &c.chart)?;
    }
    Ok(files)
}
