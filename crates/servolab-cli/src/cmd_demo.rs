//! `servolab demo [--out DIR]`: the lecture's study on the Puma 560, with no input files
//! (the study is [`servolab::study::demo`]).

use crate::output::print;
use anyhow::Result;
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
    crate::output::check_dir(&dir)?; // before the study, not after
    let out = servolab::study::demo::demo()?;
    // one set: a second demo into the directory waits, a previous set's leftovers go
    crate::output::write_all(&dir, &out.files)?;
    print(&format!("{}\nreport: {}\n", out.text, dir.join("report.html").display()));
    Ok(())
}
