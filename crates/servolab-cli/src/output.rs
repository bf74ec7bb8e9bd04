//! Writing results: atomically to files (temp name, then rename), or to stdout without
//! panicking on a closed pipe.

use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use servolab::report::plot::NamedChart;
use std::io::IsTerminal;
use std::io::Write;
use std::path::Path;

/// [`servolab::output::write_atomic`], its error naming the file.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    servolab::output::write_atomic(path, bytes).with_context(|| format!("{}: cannot write", path.display()))
}

/// Creates `dir` and writes `files` into it as one set ([`servolab::output::write_set`]:
/// atomically each, under the directory's lock, the previous set's leftovers removed), and
/// says so on stderr when it removed a previous run's files or the directory holds others.
pub fn write_all(dir: &Path, files: &[(String, Vec<u8>)]) -> Result<()> {
    let mut set = Set::open(dir)?;
    for (name, bytes) in files {
        set.write(name, bytes)?;
    }
    set.finish()
}

/// An output set being written one file at a time ([`servolab::output::OutputSet`]: under
/// the directory's lock, each file atomically; [`Set::finish`] removes the previous set's
/// leftovers), for the commands that make their files as they go (a study's plots): a
/// second run into the same directory waits, saying so, and the directory never mixes two
/// runs' files.
pub struct Set(servolab::output::OutputSet);

impl Set {
    /// Creates and locks `dir`; while another run is writing there, says so on stderr (one
    /// line) and waits for it.
    pub fn open(dir: &Path) -> Result<Self> {
        let waiting =
            || eprintln!("note: {}: another run is writing its files there; waiting for it to finish", dir.display());
        let set = servolab::output::OutputSet::open(dir, waiting)
            .map_err(|e| anyhow::anyhow!("{}: cannot create the output directory: {e}", dir.display()))?;
        Ok(Set(set))
    }

    /// Writes the set's file `name`.
    pub fn write(&mut self, name: &str, bytes: &[u8]) -> Result<()> {
        Ok(self.0.write(name, bytes)?)
    }

    /// Writes the set's file `name` from what `fill` writes, never holding it whole
    /// ([`servolab::output::OutputSet::write_with`]).
    pub fn write_with(&mut self, name: &str, fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> Result<()> {
        Ok(self.0.write_with(name, fill)?)
    }

    /// Writes `c`'s chart as STEM.svg and STEM.png (900 × 500 px); returns the SVG, for the
    /// report. An error names the chart (`plot WHAT: …`).
    pub fn chart(&mut self, c: &NamedChart) -> Result<String> {
        let svg = c.chart.svg().map_err(|e| anyhow::anyhow!("plot {}: {e}", c.what))?;
        let png = c.chart.png(900, 500).map_err(|e| anyhow::anyhow!("plot {}: {e}", c.what))?;
        self.write(&format!("{}.svg", c.stem), svg.as_bytes())?;
        self.write(&format!("{}.png", c.stem), &png)?;
        Ok(svg)
    }

    /// Ends the set (the previous set's leftovers removed, the list replaced) and says on
    /// stderr what it removed and what else the directory holds.
    pub fn finish(self) -> Result<()> {
        let dir = self.0.dir().to_path_buf();
        let report = self.0.finish()?;
        let list = |names: &[String]| {
            let shown: Vec<&str> = names.iter().take(5).map(String::as_str).collect();
            format!("{}{}", shown.join(", "), if names.len() > 5 { ", …" } else { "" })
        };
        if !report.removed.is_empty() {
            eprintln!(
                "note: {}: removed {} file(s) of the previous run there that this run does not write ({})",
                dir.display(),
                report.removed.len(),
                list(&report.removed)
            );
        }
        if !report.foreign.is_empty() {
            eprintln!(
                "note: {}: also holds {} file(s) this run did not write ({})",
                dir.display(),
                report.foreign.len(),
                list(&report.foreign)
            );
        }
        Ok(())
    }
}

/// [`servolab::output::check_output_dir`] before a run's work, its error saying so.
pub fn check_dir(dir: &Path) -> Result<()> {
    servolab::output::check_output_dir(dir)
        .map_err(|e| anyhow::anyhow!("{}: cannot create the output directory: {e}", dir.display()))
}

/// Prints to stdout; a closed pipe (`| head`) ends quietly instead of panicking.
pub fn print(text: &str) {
    let mut out = std::io::stdout().lock();
    if out.write_all(text.as_bytes()).and_then(|_| out.flush()).is_err() {
        std::process::exit(0);
    }
}

/// Prints what `fill` writes to stdout (buffered); a closed pipe ends quietly, as [`print`].
pub fn print_with(fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) {
    let mut out = std::io::BufWriter::with_capacity(1 << 16, std::io::stdout().lock());
    if fill(&mut out).and_then(|_| out.flush()).is_err() {
        std::process::exit(0);
    }
}

pub use servolab::format::file_safe;

/// A progress bar of `n` `items` (runs, variants) on stderr when it is a terminal; hidden
/// otherwise.
pub fn progress_bar(n: usize, items: &str) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(n as u64);
    let template = format!("{{elapsed_precise}} [{{bar:40}}] {{pos}}/{{len}} {items}, eta {{eta}}");
    if let Ok(style) = ProgressStyle::with_template(&template) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

/// Creates `dir` and writes each chart into it as one set ([`Set::chart`]: STEM.svg and
/// STEM.png).
pub fn write_charts(dir: &Path, charts: &[NamedChart]) -> Result<()> {
    let mut set = Set::open(dir)?;
    for c in charts {
        set.chart(c)?;
    }
    set.finish()
}
