//! `servolab tune`: PD/PID design of one joint, or the analysis of given gains.

use crate::args::{load_model, parse_list, samples};
use crate::output::print;
use anyhow::{anyhow, bail, Result};
use serde_json::{json, Value};
use servolab::analysis::{Complex, StepInfo, StepInfoOptions, StepRule};
use servolab::control::tuning::{design, Derivative, Design, DesignOptions, LoopReport, Plant};
use servolab::joint::{self, InertiaStats, JointPlant};
use servolab::model::Model;
use servolab::trajectory::{PointToPoint, Profile};
use servolab::Data;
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
    /// Closed-loop natural frequency ω [rad/s].
    #[arg(long, allow_hyphen_values = true)]
    pub omega: f64,
    /// Damping ratio ζ (default 1: critically damped).
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub zeta: f64,
    /// Integral gain of the PID loop (default: the Routh bound / --ki-margin).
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
    /// Step-metric rules: python-control (step_info on its default time grid) or exact
    /// (crossings found on the continuous response).
    #[arg(long, default_value = "python-control")]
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
}

impl Args {
    /// The defaults of the command line, for joint `joint` (1-based) of `model` at `omega`.
    pub fn for_joint(model: &str, joint: usize, omega: f64) -> Self {
        Self {
            model: Some(model.to_string()),
            check: crate::args::InertiaArg { inertia_check: Default::default() },
            joint: Some(joint.to_string()),
            inertia: None,
            damping: None,
            gain: None,
            omega,
            zeta: 1.0,
            ki: None,
            ki_margin: 10.0,
            step: 1.0,
            vmax: None,
            inertia_at: "mean".into(),
            samples: 1000,
            seed: 1,
            derivative: "error".into(),
            rule: "python-control".into(),
            settling_threshold: 0.02,
            rise_limits: "0.1,0.9".into(),
            move_to: None,
            move_from: None,
            move_time: 1.0,
            drives: None,
            json: false,
            bode: None,
            root_locus: None,
        }
    }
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

/// Library input errors name the quantity; on the command line that is the flag.
fn flag_error(e: servolab::InputError) -> anyhow::Error {
    let flag = match e.item.as_str() {
        "inertia" => "--inertia",
        "damping" => "--damping",
        "gain" => "--gain",
        "zeta" => "--zeta",
        "omega" => "--omega",
        "ki" => "--ki",
        "ki_margin" => "--ki-margin",
        "step" => "--step",
        "voltage_limit" => "--vmax",
        other => return anyhow!("{}", servolab::InputError { item: other.to_string(), ..e }),
    };
    anyhow!("{flag}: {}", e.message)
}

struct JointContext {
    model_name: String,
    plant: JointPlant,
    inertia_at: String,
    stats: InertiaStats,
    q_design: Option<Vec<f64>>,
    disturbance: Option<(Value, String)>,
}

pub fn run(a: Args) -> Result<()> {
    let (text, _) = report(&a)?;
    print(&text);
    Ok(())
}

/// The design report of `a`: the text (or JSON when `a.json`) and the design.
pub fn report(a: &Args) -> Result<(String, Design)> {
    for (name, x) in [("--omega", a.omega), ("--zeta", a.zeta), ("--step", a.step), ("--ki-margin", a.ki_margin)] {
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
    let mut ctx = None;
    let mut plant = match (&a.model, a.inertia, a.gain) {
        (Some(_), Some(_), _) | (Some(_), _, Some(_)) => {
            bail!("give either MODEL --joint N (the plant from the model) or --inertia/--damping/--gain (a bare plant), not both")
        }
        (Some(spec), None, None) => {
            let c = joint_context(spec, a)?;
            let p = Plant::from_joint(&c.plant);
            ctx = Some(c);
            p
        }
        (None, Some(j), Some(k)) => {
            if a.joint.is_some() {
                bail!("--joint needs a MODEL");
            }
            Plant::new(j, a.damping.unwrap_or(0.0), k).map_err(flag_error)?
        }
        (None, _, _) => bail!(
            "a bare plant needs --inertia J and --gain K (and --damping B, default 0); or give a MODEL and --joint N"
        ),
    };
    if let Some(v) = a.vmax {
        plant.voltage_limit = Some(v);
    }
    let opts = DesignOptions {
        zeta: a.zeta,
        omega: a.omega,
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
    let d = design(&plant, &opts).map_err(flag_error)?;
    if let Some(path) = &a.bode {
        crate::output::write_atomic(path, bode_csv(&d).as_bytes())?;
    }
    if let Some(path) = &a.root_locus {
        crate::output::write_atomic(path, root_locus_csv(&d).as_bytes())?;
    }
    let text = if a.json {
        // the object holds them too; stderr tells a reader who only sees the terminal
        for w in &d.warnings {
            eprintln!("warning: {}: {}", w.limit, w.message);
        }
        format!("{}\n", serde_json::to_string_pretty(&design_json(&d, ctx.as_ref(), &a.rule))?)
    } else {
        design_text(&d, ctx.as_ref(), &a.rule)
    };
    Ok((text, d))
}

fn joint_context(spec: &str, a: &Args) -> Result<JointContext> {
    let model = load_model(spec, None, a.drives.as_deref(), a.check)?;
    let Some(jspec) = &a.joint else { bail!("--joint N is needed with a MODEL (1 … {})", model.nv()) };
    let k = joint_index(&model, jspec)?;
    let motor = joint::dc_motor(&model, k)?;
    let mut data = Data::new(&model);
    let stats = joint::inertia_stats(&model, &mut data, a.samples, a.seed).swap_remove(k);
    let (d_kk, q_design) = match a.inertia_at.as_str() {
        "mean" => (stats.link_mean, None),
        "min" => (stats.link_min, Some(stats.q_min.clone())),
        "max" => (stats.link_max, Some(stats.q_max.clone())),
        other => {
            let Some(list) = other.strip_prefix("q=") else {
                bail!("--inertia-at: expected min, mean, max or q=Q1,Q2,…, found '{other}'")
            };
            let q = parse_list(list).map_err(|m| anyhow!("--inertia-at: {m}"))?;
            if q.len() != model.nv() {
                bail!("--inertia-at: expected {} joint values, found {}", model.nv(), q.len());
            }
            (joint::effective_inertia(&model, &mut data, k, &q).1, Some(q))
        }
    };
    let plant = JointPlant::new(&model, k, &motor, d_kk);
    let disturbance = match &a.move_to {
        None => None,
        Some(to) => {
            let q1 = parse_list(to).map_err(|m| anyhow!("--move-to: {m}"))?;
            let q0 = match &a.move_from {
                Some(from) => parse_list(from).map_err(|m| anyhow!("--move-from: {m}"))?,
                None => q_design.clone().unwrap_or_else(|| {
                    model.joints().iter().map(|j| 0.0f64.clamp(j.limits.lower, j.limits.upper)).collect()
                }),
            };
            for (flag, q) in [("--move-from", &q0), ("--move-to", &q1)] {
                if q.len() != model.nv() {
                    bail!("{flag}: expected {} joint values, found {}", model.nv(), q.len());
                }
            }
            let m =
                PointToPoint::new(Profile::Quintic, &q0, &q1, a.move_time).map_err(|e| anyhow!("--move-time: {e}"))?;
            let n = model.nv();
            let steps = 400;
            type State = (f64, Vec<f64>, Vec<f64>, Vec<f64>);
            let states: Vec<State> = (0..=steps)
                .map(|i| {
                    let t = m.duration() * i as f64 / steps as f64;
                    let (mut q, mut qd, mut qdd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
                    m.sample(t, &mut q, &mut qd, &mut qdd);
                    (t, q, qd, qdd)
                })
                .collect();
            let s = joint::disturbance_along(
                &model,
                &mut data,
                k,
                states.iter().map(|(t, q, qd, qdd)| (*t, q.as_slice(), qd.as_slice(), qdd.as_slice())),
            );
            let v = json!({
                "move_from": q0, "move_to": q1, "move_time": a.move_time, "shape": "quintic",
                "max_coupling": s.max_abs.coupling, "max_velocity": s.max_abs.velocity,
                "max_gravity": s.max_abs.gravity, "max_total": s.max_abs.total, "rms_total": s.rms,
                "time_of_max": s.time_of_max,
            });
            let text =
                format!(
                "  disturbance d_k along a {:.3} s quintic move: max |d_k| = {:.4} N·m at t = {:.3} s (RMS {:.4}); \
                 parts' max: coupling {:.4}, velocity {:.4}, gravity {:.4} N·m\n",
                a.move_time, s.max_abs.total, s.time_of_max, s.rms, s.max_abs.coupling, s.max_abs.velocity,
                s.max_abs.gravity
            );
            Some((v, text))
        }
    };
    Ok(JointContext {
        model_name: model.name().to_string(),
        plant,
        inertia_at: a.inertia_at.clone(),
        stats,
        q_design,
        disturbance,
    })
}

/// The Bode table of the design: loop gains and closed loops of the PD and the PID.
fn bode_csv(d: &Design) -> String {
    use servolab::control::tuning::open_loop;
    let omegas: Vec<f64> = (0..400).map(|i| d.omega * 10f64.powf(-2.0 + 4.0 * i as f64 / 399.0)).collect();
    let tfs = [
        ("pd_loop", open_loop(&d.plant, &d.pd.gains)),
        ("pd_closed", d.pd.closed_loop.clone()),
        ("pid_loop", open_loop(&d.plant, &d.pid.gains)),
        ("pid_closed", d.pid.closed_loop.clone()),
    ];
    let columns: Vec<Vec<servolab::analysis::BodePoint>> = tfs.iter().map(|(_, tf)| tf.bode(&omegas)).collect();
    let mut s = String::from("omega");
    for (name, _) in &tfs {
        s += &format!(",{name}_db,{name}_deg");
    }
    s.push('\n');
    for (i, w) in omegas.iter().enumerate() {
        s += &format!("{w}");
        for c in &columns {
            s += &format!(",{},{}", c[i].magnitude_db, c[i].phase_deg);
        }
        s.push('\n');
    }
    s
}

/// The PID's closed-loop poles for K_i from 0 to twice the Routh bound.
fn root_locus_csv(d: &Design) -> String {
    use servolab::analysis::{root_locus, Poly};
    let p = &d.plant;
    let g = &d.pd.gains;
    // Ω₂ = J s³ + (B + K K_d) s² + K K_p s + K K_i: a(s) + K_i b(s)
    let a = Poly::new(vec![p.inertia, p.damping + p.gain * g.kd, p.gain * g.kp, 0.0]);
    let b = Poly::new(vec![p.gain]);
    let gains: Vec<f64> = (0..=200).map(|i| 2.0 * d.ki_max * i as f64 / 200.0).collect();
    let mut s = String::from("ki,p1_re,p1_im,p2_re,p2_im,p3_re,p3_im\n");
    for (k, roots) in gains.iter().zip(root_locus(&a, &b, &gains)) {
        s += &format!("{k}");
        for r in roots.iter().take(3) {
            s += &format!(",{},{}", r.re, r.im);
        }
        s.push('\n');
    }
    s
}

fn pair(c: &Complex) -> Value {
    json!([c.re, c.im])
}

fn opt(x: Option<f64>) -> Value {
    match x {
        Some(v) if v.is_finite() => json!(v),
        _ => Value::Null,
    }
}

fn step_json(s: &Result<StepInfo, String>) -> Value {
    match s {
        Ok(s) => json!({
            "rise_time": opt(s.rise_time),
            "settling_time": opt(s.settling_time),
            "settles": s.settling_time.is_some(),
            "settling_min": s.settling_min,
            "settling_max": s.settling_max,
            "overshoot": s.overshoot,
            "undershoot": s.undershoot,
            "peak": s.peak,
            "peak_time": s.peak_time,
            "steady_state": s.steady_state,
            "horizon": s.t_final,
        }),
        Err(_) => Value::Null,
    }
}

fn loop_json(l: &LoopReport) -> Value {
    json!({
        "kp": l.gains.kp,
        "kd": l.gains.kd,
        "ki": l.gains.ki,
        "derivative": l.derivative.name(),
        "poles": l.poles.iter().map(pair).collect::<Vec<_>>(),
        "zeros": l.zeros.iter().map(pair).collect::<Vec<_>>(),
        "modes": l.modes.iter().map(|m| json!({"pole": pair(&m.pole), "wn": m.wn, "zeta": m.zeta})).collect::<Vec<_>>(),
        "stable": l.stable,
        "step": step_json(&l.step),
        "step_error": l.step.as_ref().err(),
        "peak_voltage": opt(l.peak_voltage),
        "margins": {
            "gain_margin": opt(l.margins.gain_margin), "gain_margin_db": opt(l.margins.gain_margin_db),
            "phase_crossover": opt(l.margins.phase_crossover), "phase_margin": opt(l.margins.phase_margin),
            "gain_crossover": opt(l.margins.gain_crossover),
        },
        "closed_loop": {"num": l.closed_loop.num.coeffs(), "den": l.closed_loop.den.coeffs()},
    })
}

fn design_json(d: &Design, ctx: Option<&JointContext>, rule: &str) -> Value {
    let mut v = loop_json(&d.pd);
    let o = v.as_object_mut().expect("object");
    o.insert("ki_max".into(), json!(d.ki_max));
    o.insert("ess_per_unit_disturbance".into(), json!(d.ess_per_unit_disturbance));
    o.insert("zeta".into(), json!(d.zeta));
    o.insert("omega".into(), json!(d.omega));
    o.insert("step_size".into(), json!(d.step));
    o.insert("step_size_motor".into(), json!(d.step_motor));
    o.insert("omega_max".into(), opt(d.omega_max));
    o.insert("step_max".into(), opt(d.step_max));
    o.insert("rule".into(), json!(rule));
    o.insert(
        "plant".into(),
        json!({
            "inertia": d.plant.inertia, "damping": d.plant.damping, "gain": d.plant.gain,
            "gear_ratio": d.plant.gear_ratio, "voltage_limit": d.plant.voltage_limit,
            "num": d.plant.transfer_function().num.coeffs(), "den": d.plant.transfer_function().den.coeffs(),
        }),
    );
    let mut pid = loop_json(&d.pid);
    let p = pid.as_object_mut().expect("object");
    p.insert("ki_max".into(), json!(d.ki_max));
    p.insert("step_max".into(), opt(d.pid_step_max));
    p.insert("routh_first_column".into(), json!(d.routh.first_column()));
    p.insert("routh_sign_changes".into(), json!(d.routh.sign_changes()));
    o.insert("pid".into(), pid);
    o.insert("warnings".into(), serde_json::to_value(&d.warnings).expect("serializable"));
    if let Some(c) = ctx {
        let s = &c.stats;
        let r = 1.0 / c.plant.actuator.gear_ratio;
        o.insert(
            "joint".into(),
            json!({
                "model": c.model_name, "number": c.plant.joint + 1, "index": c.plant.joint, "name": c.plant.name,
                "gear_ratio": c.plant.actuator.gear_ratio, "rotor_inertia": c.plant.actuator.inertia,
                "inertia_at": c.inertia_at, "q": c.q_design, "link_inertia": c.plant.link_inertia,
                "j_eff": c.plant.j_eff, "b_eff": c.plant.actuator.damping, "k": c.plant.actuator.gain,
                "rotor_share": c.plant.rotor_share(),
                "j_eff_min": s.min, "j_eff_mean": s.mean, "j_eff_max": s.max, "samples": s.samples,
                "gravity_max": s.gravity_max,
                "ess_joint_per_unit_disturbance": d.ess_per_unit_disturbance * r,
                "ess_gravity_max": d.ess_per_unit_disturbance * r * s.gravity_max,
                "disturbance": c.disturbance.as_ref().map(|x| x.0.clone()),
            }),
        );
    }
    v
}

fn poles_text(l: &LoopReport) -> String {
    l.modes
        .iter()
        .map(|m| {
            let p = m.pole;
            let z = if p.im.abs() > 0.0 { format!(" (ω_n {:.4}, ζ {:.4})", m.wn, m.zeta) } else { String::new() };
            format!("{:.5}{:+.5}j{z}", p.re, p.im)
        })
        .collect::<Vec<_>>()
        .join(", ")
}

fn margins_text(l: &LoopReport) -> String {
    let m = &l.margins;
    let gm = match (m.gain_margin_db, m.phase_crossover) {
        (Some(db), Some(w)) => format!("gain margin {db:.2} dB at {w:.4} rad/s"),
        _ => "gain margin ∞ (the phase never reaches −180°)".to_string(),
    };
    let pm = match (m.phase_margin, m.gain_crossover) {
        (Some(p), Some(w)) => format!("phase margin {p:.2}° at {w:.4} rad/s"),
        _ => "no gain crossover".to_string(),
    };
    format!("  loop gain C(s)·K/(Js² + Bs): {gm}, {pm}\n")
}

fn step_text(s: &Result<StepInfo, String>) -> String {
    match s {
        Ok(s) => {
            let t = |x: Option<f64>, never: &str| x.map_or(never.to_string(), |v| format!("{v:.4} s"));
            format!(
                "rise {}, settling {}, overshoot {:.3} %, peak {:.4} at {:.4} s, final {:.4}",
                t(s.rise_time, "never reached"),
                t(s.settling_time, "never settles (within the horizon)"),
                s.overshoot,
                s.peak,
                s.peak_time,
                s.steady_state
            )
        }
        Err(e) => format!("no step metrics: {e}"),
    }
}

fn design_text(d: &Design, ctx: Option<&JointContext>, rule: &str) -> String {
    let mut s = String::new();
    let p = &d.plant;
    let unit_v = "V";
    if let Some(c) = ctx {
        let st = &c.stats;
        s += &format!(
            "joint {} '{}' of {} — independent-joint model, motor side (N = {}, r = 1/N = {:.6})\n",
            c.plant.joint + 1,
            c.plant.name,
            c.model_name,
            c.plant.actuator.gear_ratio,
            1.0 / c.plant.actuator.gear_ratio
        );
        s += &format!(
            "  J_eff = J_m + d_kk/N² = {:.4e} + {:.4e}/{:.1} = {:.4e} kg·m² ({}); over {} samples {:.4e} … {:.4e} \
             (×{:.2}); rotor share {:.1} %\n",
            c.plant.actuator.inertia,
            c.plant.link_inertia,
            c.plant.actuator.gear_ratio.powi(2),
            c.plant.j_eff,
            c.inertia_at,
            st.samples,
            st.min,
            st.max,
            st.variation(),
            100.0 * c.plant.rotor_share()
        );
        if let Some(q) = &c.q_design {
            s += &format!("  at q = [{}]\n", q.iter().map(|x| format!("{x:.4}")).collect::<Vec<_>>().join(", "));
        }
    } else {
        s += "bare plant K / (J s² + B s)\n";
    }
    s += &format!(
        "  J = {:.4e} kg·m², B = {:.4e} N·m·s/rad, K = {:.4e} N·m/V{}\n",
        p.inertia,
        p.damping,
        p.gain,
        p.voltage_limit.map_or(String::new(), |v| format!(", V_max = {v} V"))
    );
    s += &format!("design: ζ = {}, ω = {} rad/s (step metrics: {rule} rules, unit step)\n\n", d.zeta, d.omega);
    s += &format!(
        "PD, derivative on the measurement: K_p = ω²J/K = {:.6e} {unit_v}/rad, K_d = (2ζωJ − B)/K = {:.6e} {unit_v}·s/rad\n",
        d.pd.gains.kp, d.pd.gains.kd
    );
    s += &format!("  poles: {}\n", poles_text(&d.pd));
    s += &margins_text(&d.pd);
    s += &format!("  step: {}\n", step_text(&d.pd.step));
    s += &format!(
        "  steady-state error per unit constant disturbance: r/(K K_p) = {:.6e} rad{}\n",
        d.ess_per_unit_disturbance,
        if ctx.is_some() { " (motor) per N·m at the joint" } else { " per N·m at the shaft" }
    );
    if let Some(c) = ctx {
        let r = 1.0 / c.plant.actuator.gear_ratio;
        s += &format!(
            "  at the joint: {:.6e} rad per N·m; the largest gravity torque sampled, {:.4} N·m, leaves {:.6e} rad\n",
            d.ess_per_unit_disturbance * r,
            c.stats.gravity_max,
            (d.ess_per_unit_disturbance * r * c.stats.gravity_max).abs()
        );
        if let Some((_, text)) = &c.disturbance {
            s += text;
        }
    }
    if let Some(v) = d.pd.peak_voltage {
        s += &format!("  peak voltage for a {} rad step: {:.4} {unit_v}\n", d.step, v);
    }
    if let (Some(w), Some(st)) = (d.omega_max, d.step_max) {
        s += &format!("  within V_max: ω ≤ {w:.4} rad/s for this step, or a step ≤ {st:.4} rad at this ω\n");
    }
    s += &format!(
        "\nPID, derivative on the {}: K_i = {:.6e} {unit_v}/(rad·s); Routh–Hurwitz bound K_i < (B + K K_d) K_p / J = {:.6e}\n",
        d.pid.derivative.name(),
        d.pid.gains.ki,
        d.ki_max
    );
    s += &format!(
        "  Routh first column: [{}] — {}\n",
        d.routh.first_column().iter().map(|x| format!("{x:.4e}")).collect::<Vec<_>>().join(", "),
        if d.routh.is_stable() {
            "no sign change: stable".to_string()
        } else {
            format!("{} sign changes: unstable", d.routh.sign_changes())
        }
    );
    s += &format!("  poles: {}\n", poles_text(&d.pid));
    s += &margins_text(&d.pid);
    if !d.pid.zeros.is_empty() {
        s += &format!(
            "  zeros: {}\n",
            d.pid.zeros.iter().map(|z| format!("{:.5}{:+.5}j", z.re, z.im)).collect::<Vec<_>>().join(", ")
        );
    }
    s += &format!("  step: {}\n", step_text(&d.pid.step));
    if let Some(v) = d.pid.peak_voltage {
        s += &format!("  peak voltage for a {} rad step (derivative on the measurement): {:.4} {unit_v}\n", d.step, v);
    }
    s += "  steady-state error to a step or a constant disturbance: 0 (integral action)\n";
    if !d.warnings.is_empty() {
        s += "\n";
        for w in &d.warnings {
            s += &format!("warning: {}: {}\n", w.limit, w.message);
        }
    }
    s
}
