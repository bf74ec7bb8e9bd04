//! `servolab dynamics MODEL --input IN.jsonl [--output OUT.jsonl] [--with-actuators] [--derivatives]`

use crate::args::load_model;
use anyhow::{bail, Context, Result};
use servolab::dynamics::states::{parse_state, State};
use servolab::dynamics::{
    aba, aba_derivatives, aba_derivatives_with_drives, aba_with_drives, coriolis, crba, crba_with_drives, gravity,
    rnea, rnea_derivatives, rnea_derivatives_with_drives, rnea_with_drives,
};
use servolab::input::Lines;
use servolab::InputError;
use servolab::{Data, Model};
use std::fmt::Write as _;
use std::io::Write;
use std::path::PathBuf;

/// `servolab dynamics`
#[derive(clap::Args)]
pub struct Args {
    /// A .urdf file, a DH table .toml file, or builtin:NAME.
    pub model: String,
    #[command(flatten)]
    pub check: crate::args::InertiaArg,
    /// JSON lines, one state each: {"q":[…],"qd":[…],"qdd":[…]} and optionally "tau":[…]
    /// ("tau_in" is read too, so Pinocchio reference files can be fed as they are); `-` reads
    /// standard input. Streamed: any number of lines, each at most 16 MB.
    #[arg(long)]
    pub input: PathBuf,
    /// Output JSON lines (default: stdout), one per input state as it is computed. Written
    /// atomically: nothing appears under the name when an input line is refused.
    #[arg(long)]
    pub output: Option<PathBuf>,
    /// Add the drives' reflected rotor inertia and friction (docs/theory.md §2).
    #[arg(long, alias = "with-drives")]
    pub with_actuators: bool,
    /// Add the analytical derivatives (Carpentier & Mansard): dtau_dq, dtau_dqd, dqdd_dq,
    /// dqdd_dqd, dqdd_dtau, row-major nested lists. dtau_* are taken at the line's qdd;
    /// dqdd_* at the q̈ that its tau gives (at qdd's τ when the line has no tau).
    #[arg(long)]
    pub derivatives: bool,
    /// Gravity in the base frame, m/s² (default 0,0,-9.81).
    #[arg(long, value_parser = crate::args::parse_vec3, allow_hyphen_values = true)]
    pub gravity: Option<[f64; 3]>,
    /// A drives file attaching DC motors to the model's joints (for --with-actuators on a URDF).
    #[arg(long)]
    pub drives: Option<std::path::PathBuf>,
}

/// The first output entry that is not a finite number (overflow: `tau[2]`, `mass[0][1]`),
/// kept while a line is written so the line is refused instead of printing `null`.
type Overflow = Option<String>;

fn push_vec(out: &mut String, key: &str, v: &[f64], bad: &mut Overflow) {
    let _ = write!(out, "\"{key}\":");
    out.push('[');
    for (i, x) in v.iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        if !x.is_finite() && bad.is_none() {
            *bad = Some(format!("{key}[{i}]"));
        }
        push_num(out, *x);
    }
    out.push(']');
}

fn push_num(out: &mut String, x: f64) {
    match serde_json::Number::from_f64(x) {
        // serde_json's float formatting (shortest round-trip), written in place: no allocation
        Some(n) => {
            let _ = write!(out, "{n}");
        }
        None => out.push_str("null"),
    }
}

/// The most bytes one output line can take for `n` joints: every number at most 24
/// characters (ryu's longest) and a separator, the brackets and the keys. Reserved once, so
/// that writing a line never grows the buffer.
fn line_capacity(n: usize) -> usize {
    let entries = 4 * n + 7 * n * n; // tau, gravity, qdd (n each), mass, coriolis, 5 derivatives (n² each)
    entries * 25 + 9 * (n + 2) + 256
}

fn push_mat(out: &mut String, key: &str, m: &servolab::nalgebra::DMatrix<f64>, bad: &mut Overflow) {
    let _ = write!(out, "\"{key}\":[");
    for r in 0..m.nrows() {
        if r > 0 {
            out.push(',');
        }
        out.push('[');
        for c in 0..m.ncols() {
            if c > 0 {
                out.push(',');
            }
            if !m[(r, c)].is_finite() && bad.is_none() {
                *bad = Some(format!("{key}[{r}][{c}]"));
            }
            push_num(out, m[(r, c)]);
        }
        out.push(']');
    }
    out.push(']');
}

/// Computes one output line for one parsed state into `out` (reserved with
/// [`line_capacity`]); `tau_buf` (len nv) holds the τ of the derivatives. Allocation-free
/// but for an overflow: `Err(entry)` names the first output that is not a finite number.
fn evaluate(
    model: &Model,
    data: &mut Data,
    s: &State,
    flags: (bool, bool),
    tau_buf: &mut [f64],
    out: &mut String,
) -> Result<(), String> {
    let (drives, derivatives) = flags;
    let mut bad = None;
    let tau = if drives {
        rnea_with_drives(model, data, &s.q, &s.qd, &s.qdd)
    } else {
        rnea(model, data, &s.q, &s.qd, &s.qdd)
    };
    out.push('{');
    push_vec(out, "tau", tau, &mut bad);
    let m = if drives { crba_with_drives(model, data, &s.q) } else { crba(model, data, &s.q) };
    out.push(',');
    push_mat(out, "mass", m, &mut bad);
    let c = coriolis(model, data, &s.q, &s.qd);
    out.push(',');
    push_mat(out, "coriolis", c, &mut bad);
    let g = gravity(model, data, &s.q);
    out.push(',');
    push_vec(out, "gravity", g, &mut bad);
    if let Some(t) = &s.tau {
        let qdd = if drives { aba_with_drives(model, data, &s.q, &s.qd, t) } else { aba(model, data, &s.q, &s.qd, t) };
        out.push(',');
        push_vec(out, "qdd", qdd, &mut bad);
    }
    if derivatives {
        let r = if drives {
            rnea_derivatives_with_drives(model, data, &s.q, &s.qd, &s.qdd)
        } else {
            rnea_derivatives(model, data, &s.q, &s.qd, &s.qdd)
        };
        for (key, m) in [("dtau_dq", r.dtau_dq), ("dtau_dqd", r.dtau_dqd)] {
            out.push(',');
            push_mat(out, key, m, &mut bad);
        }
        // without a tau on the line, forward dynamics at the τ of the line's q̈
        tau_buf.copy_from_slice(s.tau.as_deref().unwrap_or(data.tau.as_slice()));
        let a = if drives {
            aba_derivatives_with_drives(model, data, &s.q, &s.qd, tau_buf)
        } else {
            aba_derivatives(model, data, &s.q, &s.qd, tau_buf)
        };
        for (key, m) in [("dqdd_dq", a.dqdd_dq), ("dqdd_dqd", a.dqdd_dqd), ("dqdd_dtau", a.dqdd_dtau)] {
            out.push(',');
            push_mat(out, key, m, &mut bad);
        }
    }
    out.push_str("}\n");
    bad.map_or(Ok(()), Err)
}

/// Reads the states of `input` one line at a time and writes each result line to `w` as it
/// is computed: memory stays that of one line, whatever the number of states.
fn stream(model: &Model, input: &mut Lines, drives: bool, derivatives: bool, w: &mut dyn Write) -> Result<()> {
    let n = model.nv();
    let name = input.path().to_path_buf();
    let mut data = Data::new(model);
    let mut out = String::with_capacity(line_capacity(n));
    let mut tau_buf = vec![0.0; n];
    let mut first = true;
    loop {
        if input.will_wait() {
            w.flush().map_err(Written)?; // answers out before waiting on a pipe
        }
        let Some(line) = input.next_line() else { break };
        let (k, line) = line?;
        if line.trim().is_empty() {
            continue;
        }
        let state = parse_state(line, n, first).map_err(|e| anyhow::Error::new(e.at_line(k).in_file(&name)))?;
        first = false;
        if let Some(s) = state {
            out.clear();
            if let Err(entry) = evaluate(model, &mut data, &s, (drives, derivatives), &mut tau_buf, &mut out) {
                let e = InputError::new(
                    entry,
                    "overflowed (not a finite number): the state's values are too large for this model",
                );
                return Err(e.at_line(k).in_file(&name).into());
            }
            w.write_all(out.as_bytes()).map_err(Written)?;
        }
    }
    w.flush().map_err(Written)?;
    Ok(())
}

/// A failed write of the output (as opposed to bad input).
#[derive(Debug)]
struct Written(std::io::Error);

impl std::fmt::Display for Written {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0.fmt(f)
    }
}

impl std::error::Error for Written {}

pub fn run(a: Args) -> Result<()> {
    let model = load_model(&a.model, a.gravity, a.drives.as_deref(), a.check)?;
    if a.with_actuators && !model.joints().iter().any(|j| j.drive.is_some()) {
        bail!("{}: --with-actuators: the model has no drive data (give [links.drive] tables in the DH file, or a drives file with --drives FILE)", a.model);
    }
    let mut input = servolab::input::lines(&a.input)?;
    match &a.output {
        Some(path) => {
            // the input's error, when one stopped the writing (nothing is left under `path`)
            let mut failed = None;
            let written = servolab::output::write_atomic_with(path, |w| {
                stream(&model, &mut input, a.with_actuators, a.derivatives, w).map_err(|e| {
                    match e.downcast::<Written>() {
                        Ok(Written(io)) => io,
                        Err(e) => {
                            failed = Some(e);
                            std::io::Error::other("stopped by bad input")
                        }
                    }
                })
            });
            if let Some(e) = failed {
                return Err(e);
            }
            written.with_context(|| format!("{}: cannot write", path.display()))?;
        }
        None => {
            let mut w = std::io::BufWriter::with_capacity(1 << 16, std::io::stdout().lock());
            if let Err(e) = stream(&model, &mut input, a.with_actuators, a.derivatives, &mut w) {
                if e.downcast_ref::<Written>().is_some() {
                    std::process::exit(0); // a closed pipe (`| head`) ends quietly
                }
                let _ = w.flush();
                return Err(e);
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::counting_alloc::allocations;

    /// Computing and writing a line allocates nothing once the buffers exist (the state's
    /// parse, serde_json's, is apart), with the derivatives and a tau, on the UR5.
    #[test]
    fn a_line_is_computed_and_written_without_allocating() {
        assert!(allocations(|| drop(std::hint::black_box(vec![1u8; 64]))) > 0);
        let urdf = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/urdf/ur5_robot.urdf");
        let model = servolab::model::load(urdf, &Default::default()).unwrap();
        let n = model.nv();
        let mut data = Data::new(&model);
        let mut out = String::with_capacity(line_capacity(n));
        let mut tau_buf = vec![0.0; n];
        // large-magnitude numbers, the longest to print
        let v = |k: f64| (0..n).map(|i| -1.234_567_890_123_4e-7 * (k + i as f64)).collect::<Vec<_>>();
        let with_tau = State { q: v(1.0), qd: v(2.0), qdd: v(3.0), tau: Some(v(4.0)) };
        let without = State { tau: None, ..with_tau.clone() };
        for s in [&with_tau, &without] {
            for flags in [(false, true), (false, false)] {
                let count = allocations(|| {
                    out.clear();
                    evaluate(&model, &mut data, s, flags, &mut tau_buf, &mut out).unwrap();
                });
                assert_eq!(count, 0, "{flags:?}: {count} allocations");
                assert!(out.len() <= line_capacity(n), "{} > {}", out.len(), line_capacity(n));
            }
        }
        // the line is what serde_json reads back
        let line: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(line["tau"].as_array().unwrap().len(), n);
    }
}
