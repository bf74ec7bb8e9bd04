//! Writing results: atomically to files (temp name, then rename), or to stdout without
//! panicking on a closed pipe.

use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use servolab::report::plot::NamedChart;
use std::io::IsTerminal;
use std::io::Write;
use std::path::Path;

/// Writes `bytes` to `path` through a temporary file in the same directory and a rename,
/// so an interrupted run never leaves a half-written file under the final name.
///
/// The temporary file is `.NAME.tmpPID` beside `path`. A run killed while writing (SIGKILL,
/// power loss) leaves it behind, hidden; the next successful write of the same `path`
/// removes those of processes that no longer exist (where `/proc` tells).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => std::path::PathBuf::from("."),
    };
    let name = path.file_name().with_context(|| format!("{}: not a file name", path.display()))?;
    let tmp = dir.join(format!(".{}.tmp{}", name.to_string_lossy(), std::process::id()));
    let result = (|| -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(e).with_context(|| format!("{}: cannot write", path.display()));
    }
    remove_stale_temps(&dir, &name.to_string_lossy());
    Ok(())
}

/// Removes the `.NAME.tmpPID` files in `dir` whose process is gone (`/proc/PID` missing),
/// left by runs killed while writing `NAME`. Does nothing where there is no `/proc`.
fn remove_stale_temps(dir: &Path, name: &str) {
    let proc = Path::new("/proc");
    if !proc.join("self").exists() {
        return;
    }
    let prefix = format!(".{name}.tmp");
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for entry in entries.flatten() {
        let file = entry.file_name();
        let Some(pid) = file.to_str().and_then(|f| f.strip_prefix(&prefix)) else { continue };
        let dead = pid.parse::<u32>().is_ok_and(|p| p != std::process::id() && !proc.join(pid).exists());
        if dead {
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

/// Prints to stdout; a closed pipe (`| head`) ends quietly instead of panicking.
pub fn print(text: &str) {
    let mut out = std::io::stdout().lock();
    if out.write_all(text.as_bytes()).and_then(|_| out.flush()).is_err() {
        std::process::exit(0);
    }
}

pub use servolab::format::{file_safe, json_num};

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

/// Writes `c`'s chart into `dir` as STEM.svg and STEM.png (900 × 500 px); returns the SVG,
/// for the report. An error names the chart (`plot WHAT: …`).
/// Creates `dir` and writes each chart into it ([`write_chart`]).
pub fn write_charts(dir: &Path, charts: &[NamedChart]) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("{}: cannot create the output directory", dir.display()))?;
    for c in charts {
        write_chart(dir, c)?;
    }
    Ok(())
}

pub fn write_chart(dir: &Path, c: &NamedChart) -> Result<String> {
    let svg = c.chart.svg().map_err(|e| anyhow::anyhow!("plot {}: {e}", c.what))?;
    let png = c.chart.png(900, 500).map_err(|e| anyhow::anyhow!("plot {}: {e}", c.what))?;
    write_atomic(&dir.join(format!("{}.svg", c.stem)), svg.as_bytes())?;
    write_atomic(&dir.join(format!("{}.png", c.stem)), &png)?;
    Ok(svg)
}
