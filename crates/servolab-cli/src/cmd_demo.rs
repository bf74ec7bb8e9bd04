//! `servolab demo [--out DIR]`: the lecture's study on the Puma 560, with no input files
//! (the study is [`servolab::study::demo`]).

use crate::output::{print, write_atomic};
use anyhow::{Context, Result};
use std::path::PathBuf;

/// `servolab demo [--out DIR]`
#[derive(clap::Args)]
pub struct Args {
    /// Output directory for the report, plots and summary (default: out/demo).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

pub fn run(a: Args) -> Result<()> {
    let dir = a.out.unwrap_or_else(|| PathBuf::from("out/demo"));
    std::fs::create_dir_all(&dir).with_context(|| format!("{}: cannot create the output directory", dir.display()))?;
    let out = servolab::study::demo::demo()?;
    for (name, bytes) in &out.files {
        write_atomic(&dir.join(name), bytes)?;
    }
    print(&format!("{}\nreport: {}\n", out.text, dir.join("report.html").display()));
    Ok(())
}
