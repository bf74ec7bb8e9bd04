//! `servolab tune`: PD/PID design of one joint, or the analysis of given gains.

use crate::args::{load_model, parse_list};
use crate::output::print;
use anyhow::{anyhow, Result};
use servolab::report::tune;
use servolab::study::tune::{design_joint, TuneQuery};
use servolab::{DesignField, InputError};
use std::path::PathBuf;

/// `servolab tune`
#[derive(clap::Args)]
pub struct Args {
    /// A model (.urdf, DH .toml, builtin:NAME) to design for one of its joints; leave out
    /// for a bare plant given by --inertia, --damping and --gain.
    pub model: Option<String>,
    #[command(flatten)]
    pub check: crate::args::InertiaArg,
    /// The joint: its number, 1 … n in model order (as the lecture counts), or its name.
    #[arg(long)]
    pub joint: Option<String>,
    /// Bare plant: inertia J [kg·m²] of K / (J s² + B s).
    #[arg(long, allow_hyphen_values = true)]
    pub inertia: Option<f64>,
    /// Bare plant: damping B [N·m·s/rad] (default 0).
    #[arg(long, allow_hyphen_values = true)]
    pub damping: Option<f64>,
    /// Bare plant: gain K [N·m/V].
    #[arg(long, allow_hyphen_values = true)]
    pub gain: Option<f64>,
    /// Closed-loop natural frequency ω [rad/s] to design for (needed unless --kp and --kd
    /// are given; not together with them).
    #[arg(long, allow_hyphen_values = true)]
    pub omega: Option<f64>,
    /// Damping ratio ζ to design for (default 1: critically damped; not with --kp/--kd).
    #[arg(long, allow_hyphen_values = true)]
    pub zeta: Option<f64>,
    /// Analyse this given proportional gain K_p [V/rad, motor side] instead of designing
    /// (with --kd; --omega and --zeta are then refused: the loop's own ω_n and ζ are
    /// reported).
    #[arg(long, allow_hyphen_values = true)]
    pub kp: Option<f64>,
    /// The given derivative gain K_d [V·s/rad] (with --kp).
    #[arg(long, allow_hyphen_values = true)]
    pub kd: Option<f64>,
    /// Integral gain of the PID loop (default: the Routh bound / --ki-margin), designed or
    /// given gains alike.
    #[arg(long, allow_hyphen_values = true)]
    pub ki: Option<f64>,
    /// Margin of the default K_i below the Routh–Hurwitz bound.
    #[arg(long, default_value_t = 10.0, allow_hyphen_values = true)]
    pub ki_margin: f64,
    /// Step size for the voltage check [rad; at the joint for a model, N times it at the motor].
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub step: f64,
    /// Voltage limit V_max [V] (a model joint: overrides its drive's).
    #[arg(long, allow_hyphen_values = true)]
    pub vmax: Option<f64>,
    /// Model joint: which J_eff to design for: min, mean, max (over the sampled workspace),
    /// or q=Q1,Q2,… (one configuration).
    #[arg(long, default_value = "mean")]
    pub inertia_at: String,
    /// Workspace samples for J_eff's range (1 … 1000000).
    #[arg(long, default_value_t = 1000, allow_hyphen_values = true)]
    pub samples: usize,
    /// Seed of the workspace sampling.
    #[arg(long, default_value_t = 1, allow_hyphen_values = true)]
    pub seed: u64,
    /// Derivative placement of the PID loop: error (the lecture's C(s) = K_p + K_d s + K_i/s)
    /// or measurement. The PD loop's derivative is always on the measurement.
    #[arg(long, default_value = "error")]
    pub derivative: String,
    /// Step-metric rules: exact (the default: rise, settling and peak found as crossings of
    /// the continuous response) or python-control (step_info's rules on its default sampled
    /// time grid, 1–3 % off; ζ = 0.7, ω = 35: rise 0.0607 s exact, 0.0598 s sampled).
    #[arg(long, default_value = "exact")]
    pub rule: String,
    /// Settling band, a fraction of the final value.
    #[arg(long, default_value_t = 0.02)]
    pub settling_threshold: f64,
    /// Rise-time limits, fractions of the final value.
    #[arg(long, default_value = "0.1,0.9")]
    pub rise_limits: String,
    /// Model joint: evaluate the disturbance d_k along a quintic move to this configuration.
    #[arg(long, allow_hyphen_values = true)]
    pub move_to: Option<String>,
    /// Start of that move (default: the configuration J_eff is taken at, or all zeros
    /// moved into the limits).
    #[arg(long, allow_hyphen_values = true)]
    pub move_from: Option<String>,
    /// Duration of that move [s].
    #[arg(long, default_value_t = 1.0)]
    pub move_time: f64,
    /// Also design the per-joint LQR on the same motor-side plant, states (θ, θ̇): weights
    /// Q = diag(QPOS, QVEL) [1/rad², s²/rad²], R = R [1/V²] (QPOS > 0, QVEL ≥ 0, R > 0). Its
    /// gains k_θ, k_θ̇ and poles are printed (JSON: lqr{k, poles}); without --omega (and
    /// --kp/--kd) the PD/PID analysis is of the LQR's gains (K_p = k_θ, K_d = k_θ̇).
    #[arg(long, value_name = "QPOS,QVEL,R", allow_hyphen_values = true)]
    pub lqr: Option<String>,
    /// A drives file to attach motors to the model's joints (URDF models have none).
    #[arg(long)]
    pub drives: Option<PathBuf>,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Write the Bode diagram of both loop gains C(s)·K/(Js² + Bs) and both closed loops to
    /// this CSV file (omega [rad/s], magnitude [dB] and phase [deg] per transfer function;
    /// 400 log-spaced frequencies two decades around ω).
    #[arg(long)]
    pub bode: Option<PathBuf>,
    /// Write the PID loop's root locus over K_i from 0 to 2× the Routh bound to this CSV file
    /// (ki, then re/im of each closed-loop pole).
    #[arg(long)]
    pub root_locus: Option<PathBuf>,
    /// Write the design's plots into this directory, each as SVG and PNG: the Bode gain and
    /// phase (bode_gain, bode_phase), the root locus over K_i (root_locus) and the predicted
    /// step responses (step).
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
}

/// Library input errors name the quantity ([`InputError::field`]); on the command line that is
/// the flag. Errors about anything else (a joint's drive) are said as they are.
fn flag_error(e: InputError) -> anyhow::Error {
    match e.field {
        // no flag sets N: the drive's
        Some(DesignField::GearRatio) | None => anyhow!("{e}"),
        Some(field) => anyhow!("{}: {}", flag(field), e.message),
    }
}

pub fn run(a: Args) -> Result<()> {
    print(&report(&a)?);
    Ok(())
}

/// The flag that sets `field`.
fn flag(field: DesignField) -> String {
    match field {
        DesignField::VoltageLimit => "--vmax".into(),
        f => format!("--{}", f.name().replace('_', "-")),
    }
}

/// The design report of `a`: the text, or the JSON when `a.json`.
fn report(a: &Args) -> Result<String> {
    let list =
        |flag: &str, s: &Option<String>| s.as_deref().map(parse_list).transpose().map_err(|m| anyhow!("{flag}: {m}"));
    let rise = parse_list(&a.rise_limits).map_err(|m| anyhow!("--rise-limits: {m}"))?;
    let query = TuneQuery {
        joint: a.joint.clone(),
        inertia: a.inertia,
        damping: a.damping,
        gain: a.gain,
        omega: a.omega,
        zeta: a.zeta,
        kp: a.kp,
        kd: a.kd,
        ki: a.ki,
        ki_margin: a.ki_margin,
        step: a.step,
        vmax: a.vmax,
        inertia_at: a.inertia_at.clone(),
        samples: a.samples,
        seed: a.seed,
        derivative: a.derivative.clone(),
        rule: a.rule.clone(),
        settling_threshold: a.settling_threshold,
        rise_limits: rise,
        move_to: list("--move-to", &a.move_to)?,
        move_from: list("--move-from", &a.move_from)?,
        move_time: a.move_time,
        lqr: list("--lqr", &a.lqr)?,
    };
    let model = match &a.model {
        Some(spec) => Some(load_model(spec, None, a.drives.as_deref(), a.check)?),
        None => None,
    };
    let request = query.request(model.as_ref(), &flag).map_err(flag_error)?;
    let d = design_joint(&request).map_err(flag_error)?;
    if let Some(path) = &a.bode {
        crate::output::write_atomic(path, tune::bode_csv(&d.design).as_bytes())?;
    }
    if let Some(dir) = &a.plot {
        crate::output::write_charts(dir, &tune::plots(&d.design))?;
    }
    if let Some(path) = &a.root_locus {
        crate::output::write_atomic(path, tune::root_locus_csv(&d.design).as_bytes())?;
    }
    if a.json {
        // the object holds them too; stderr tells a reader who only sees the terminal
        for w in &d.design.warnings {
            eprintln!("warning: {}: {}", w.limit, w.message);
        }
        Ok(format!("{}\n", serde_json::to_string_pretty(&tune::json(&d))?))
    } else {
        Ok(tune::text(&d))
    }
}
