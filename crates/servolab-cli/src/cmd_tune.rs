//! `servolab tune`: PD/PID design of one joint, or the analysis of given gains.

use crate::args::{load_model, parse_list, samples};
use crate::output::print;
use anyhow::{anyhow, bail, Result};
use servolab::analysis::{StepInfoOptions, StepRule};
use servolab::control::tuning::{Derivative, DesignOptions, Gains};
use servolab::model::Model;
use servolab::report::tune;
use servolab::study::tune::{design_joint, DesignInertia, JointDesignRequest, JointSource, MoveRequest, PlantSource};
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

fn finite(name: &str, x: f64) -> Result<f64> {
    if x.is_finite() {
        Ok(x)
    } else {
        bail!("{name}: expected a finite number, found {x}")
    }
}

/// Joint `spec` (1-based number or name) → 0-based index.
fn joint_index(model: &Model, spec: &str) -> Result<usize> {
    let n = model.nv();
    if let Ok(k) = spec.trim().parse::<i64>() {
        if k < 1 || k as usize > n {
            bail!("--joint {k}: out of range: {} has joints 1 … {n}", model.name());
        }
        return Ok(k as usize - 1);
    }
    model.joint_index(spec).ok_or_else(|| {
        let names: Vec<&str> = model.joints().iter().map(|j| j.name.as_str()).collect();
        anyhow!("--joint {spec}: no such joint in {}; its joints are {}", model.name(), names.join(", "))
    })
}

/// Library input errors name the quantity ([`InputError::field`]); on the command line that is
/// the flag. Errors about anything else (a joint's drive) are said as they are.
fn flag_error(e: InputError) -> anyhow::Error {
    let Some(field) = e.field else { return anyhow!("{e}") };
    let flag = match field {
        DesignField::Inertia => "--inertia",
        DesignField::Damping => "--damping",
        DesignField::Gain => "--gain",
        DesignField::Zeta => "--zeta",
        DesignField::Omega => "--omega",
        DesignField::Kp => "--kp",
        DesignField::Kd => "--kd",
        DesignField::Ki => "--ki",
        DesignField::KiMargin => "--ki-margin",
        DesignField::Step => "--step",
        DesignField::VoltageLimit => "--vmax",
        DesignField::Joint => "--joint",
        DesignField::Samples => "--samples",
        DesignField::InertiaAt => "--inertia-at",
        DesignField::MoveFrom => "--move-from",
        DesignField::MoveTo => "--move-to",
        DesignField::MoveTime => "--move-time",
        // no flag sets N: the drive's
        DesignField::GearRatio => return anyhow!("{e}"),
    };
    anyhow!("{flag}: {}", e.message)
}

pub fn run(a: Args) -> Result<()> {
    print(&report(&a)?);
    Ok(())
}

/// The design report of `a`: the text, or the JSON when `a.json`.
fn report(a: &Args) -> Result<String> {
    let given = match (a.kp, a.kd) {
        (Some(kp), Some(kd)) => {
            if a.omega.is_some() || a.zeta.is_some() {
                bail!(
                    "--kp/--kd: give either given gains (--kp KP --kd KD) or a design (--omega W [--zeta Z]), not both"
                );
            }
            Some((finite("--kp", kp)?, finite("--kd", kd)?))
        }
        (Some(_), None) => bail!("--kp: needs --kd too (the given PD gains K_p and K_d)"),
        (None, Some(_)) => bail!("--kd: needs --kp too (the given PD gains K_p and K_d)"),
        (None, None) => None,
    };
    let omega = match (a.omega, given) {
        (Some(w), _) => w,
        // not used by the analysis of given gains
        (None, Some(_)) => 1.0,
        (None, None) => bail!("--omega: expected the natural frequency ω [rad/s] to design for (or --kp KP --kd KD)"),
    };
    let zeta = a.zeta.unwrap_or(1.0);
    for (name, x) in [("--omega", omega), ("--zeta", zeta), ("--step", a.step), ("--ki-margin", a.ki_margin)] {
        finite(name, x)?;
    }
    samples(a.samples)?;
    let derivative = match a.derivative.as_str() {
        "error" => Derivative::Error,
        "measurement" => Derivative::Measurement,
        other => bail!("--derivative: expected error or measurement, found '{other}'"),
    };
    let rule = match a.rule.as_str() {
        "python-control" => StepRule::PythonControl,
        "exact" => StepRule::Exact,
        other => bail!("--rule: expected python-control or exact, found '{other}'"),
    };
    let rise = parse_list(&a.rise_limits).map_err(|m| anyhow!("--rise-limits: {m}"))?;
    if rise.len() != 2 || !(0.0 <= rise[0] && rise[0] < rise[1] && rise[1] <= 1.0) {
        bail!("--rise-limits: expected two fractions LOW,HIGH with 0 ≤ LOW < HIGH ≤ 1, found {}", a.rise_limits);
    }
    if !(a.settling_threshold > 0.0 && a.settling_threshold < 1.0) {
        bail!("--settling-threshold: expected a fraction in (0, 1), found {}", a.settling_threshold);
    }
    let options = DesignOptions {
        zeta,
        omega,
        ki: a.ki,
        ki_margin: a.ki_margin,
        step: a.step,
        pid_derivative: derivative,
        step_options: StepInfoOptions {
            settling_threshold: a.settling_threshold,
            rise_limits: (rise[0], rise[1]),
            rule,
            ..StepInfoOptions::default()
        },
    };
    let model: Model;
    let plant = match (&a.model, a.inertia, a.gain) {
        (Some(_), Some(_), _) | (Some(_), _, Some(_)) => {
            bail!("give either MODEL --joint N (the plant from the model) or --inertia/--damping/--gain (a bare plant), not both")
        }
        (Some(spec), None, None) => {
            model = load_model(spec, None, a.drives.as_deref(), a.check)?;
            PlantSource::Joint(joint_source(&model, a)?)
        }
        (None, Some(_), Some(_)) if a.joint.is_some() => bail!("--joint needs a MODEL"),
        (None, Some(inertia), Some(gain)) => PlantSource::Bare { inertia, damping: a.damping.unwrap_or(0.0), gain },
        (None, _, _) => bail!(
            "a bare plant needs --inertia J and --gain K (and --damping B, default 0); or give a MODEL and --joint N"
        ),
    };
    let gains = given.map(|(kp, kd)| Gains { kp, kd, ki: 0.0 });
    let d = design_joint(&JointDesignRequest { plant, options, voltage_limit: a.vmax, gains }).map_err(flag_error)?;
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

/// MODEL's joint as the flags choose it: which joint, which J_eff, the move d_k is taken along.
fn joint_source<'m>(model: &'m Model, a: &Args) -> Result<JointSource<'m>> {
    let Some(jspec) = &a.joint else { bail!("--joint N is needed with a MODEL (1 … {})", model.nv()) };
    let joint = JointSource::new(model, joint_index(model, jspec)?).map_err(flag_error)?;
    let inertia_at = match a.inertia_at.as_str() {
        "mean" => DesignInertia::Mean,
        "min" => DesignInertia::Min,
        "max" => DesignInertia::Max,
        other => {
            let Some(list) = other.strip_prefix("q=") else {
                bail!("--inertia-at: expected min, mean, max or q=Q1,Q2,…, found '{other}'")
            };
            DesignInertia::At(parse_list(list).map_err(|m| anyhow!("--inertia-at: {m}"))?)
        }
    };
    let motion = match &a.move_to {
        None => None,
        Some(to) => {
            let to = parse_list(to).map_err(|m| anyhow!("--move-to: {m}"))?;
            let from = a.move_from.as_deref().map(parse_list).transpose().map_err(|m| anyhow!("--move-from: {m}"))?;
            Some(MoveRequest { from, to, duration: a.move_time })
        }
    };
    Ok(JointSource {
        inertia_at,
        inertia_at_label: Some(a.inertia_at.clone()),
        samples: a.samples,
        seed: a.seed,
        motion,
        ..joint
    })
}
