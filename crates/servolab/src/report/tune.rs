//! A joint's design ([`crate::study::tune::JointDesign`]) as text, as one JSON value (the keys
//! of `servolab tune --json`, the same for every front end), and its Bode diagram and root
//! locus as CSV.

use crate::analysis::{Complex, StepInfo};
use crate::control::tuning::{bode_table, ki_root_locus, Design, LoopReport};
use crate::format::{format_sig, json_opt};
use crate::joint::InertiaStats;
use crate::report::html::Table;
use crate::report::plot::{Chart, HLine, Marker, NamedChart, Series, VLine};
use crate::study::tune::{JointContext, JointDesign};
use serde_json::{json, Value};

/// The CSV of [`bode_table`]: `omega`, then `NAME_db,NAME_deg` for `pd_loop`, `pd_closed`,
/// `pid_loop` and `pid_closed` (magnitude [dB], phase [deg]).
pub fn bode_csv(d: &Design) -> String {
    let mut s = String::from("omega");
    for name in ["pd_loop", "pd_closed", "pid_loop", "pid_closed"] {
        s += &format!(",{name}_db,{name}_deg");
    }
    s.push('\n');
    for r in bode_table(d) {
        s += &format!("{}", r.omega);
        for c in [&r.pd_loop, &r.pd_closed, &r.pid_loop, &r.pid_closed] {
            s += &format!(",{},{}", c.magnitude_db, c.phase_deg);
        }
        s.push('\n');
    }
    s
}

/// The CSV of [`ki_root_locus`]: `ki`, then the real and imaginary parts of the three poles.
pub fn root_locus_csv(d: &Design) -> String {
    let mut s = String::from("ki,p1_re,p1_im,p2_re,p2_im,p3_re,p3_im\n");
    for row in ki_root_locus(d) {
        s += &format!("{}", row.ki);
        for r in row.poles.iter().take(3) {
            s += &format!(",{},{}", r.re, r.im);
        }
        s.push('\n');
    }
    s
}

fn pair(c: &Complex) -> Value {
    json!([c.re, c.im])
}

fn step_json(s: &Result<StepInfo, String>) -> Value {
    match s {
        Ok(s) => json!({
            "rise_time": json_opt(s.rise_time),
            "settling_time": json_opt(s.settling_time),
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
        "peak_voltage": json_opt(l.peak_voltage),
        "margins": {
            "gain_margin": json_opt(l.margins.gain_margin), "gain_margin_db": json_opt(l.margins.gain_margin_db),
            "phase_crossover": json_opt(l.margins.phase_crossover), "phase_margin": json_opt(l.margins.phase_margin),
            "gain_crossover": json_opt(l.margins.gain_crossover),
        },
        "closed_loop": {"num": l.closed_loop.num.coeffs(), "den": l.closed_loop.den.coeffs()},
    })
}

fn joint_json(c: &JointContext, d: &Design) -> Value {
    let s = &c.stats;
    let r = 1.0 / c.plant.actuator.gear_ratio;
    let disturbance = c.motion.as_ref().map(|m| {
        let s = &m.stats;
        json!({
            "move_from": m.from, "move_to": m.to, "move_time": m.duration, "shape": "quintic",
            "max_coupling": s.max_abs.coupling, "max_velocity": s.max_abs.velocity,
            "max_gravity": s.max_abs.gravity, "max_total": s.max_abs.total, "rms_total": s.rms,
            "time_of_max": s.time_of_max,
        })
    });
    json!({
        "model": c.model, "number": c.plant.joint + 1, "index": c.plant.joint, "name": c.plant.name,
        "gear_ratio": c.plant.actuator.gear_ratio, "rotor_inertia": c.plant.actuator.inertia,
        "inertia_at": c.inertia_at, "q": c.q, "link_inertia": c.plant.link_inertia,
        "j_eff": c.plant.j_eff, "b_eff": c.plant.actuator.damping, "k": c.plant.actuator.gain,
        "rotor_share": c.plant.rotor_share(),
        "j_eff_min": s.min, "j_eff_mean": s.mean, "j_eff_max": s.max, "samples": s.samples,
        "gravity_max": s.gravity_max,
        "ess_joint_per_unit_disturbance": d.ess_per_unit_disturbance * r,
        "ess_gravity_max": d.ess_per_unit_disturbance * r * s.gravity_max,
        "disturbance": disturbance,
    })
}

/// The design as one JSON object: the PD loop's keys at the top, `pid`, `plant`, `warnings`
/// and, for a model joint, `joint` (`servolab tune --json`).
pub fn json(jd: &JointDesign) -> Value {
    let d = &jd.design;
    let mut v = loop_json(&d.pd);
    let o = v.as_object_mut().expect("object");
    o.insert("ki_max".into(), json!(d.ki_max));
    // no steady state for an unstable loop
    o.insert("ess_per_unit_disturbance".into(), json_opt(Some(d.ess_per_unit_disturbance).filter(|_| d.pd.stable)));
    o.insert("given".into(), json!(d.given));
    o.insert("zeta".into(), json_opt(Some(d.zeta).filter(|x| x.is_finite())));
    o.insert("omega".into(), json_opt(Some(d.omega).filter(|x| x.is_finite())));
    o.insert("step_size".into(), json!(d.step));
    o.insert("step_size_motor".into(), json!(d.step_motor));
    o.insert("omega_max".into(), json_opt(d.omega_max));
    o.insert("step_max".into(), json_opt(d.step_max));
    o.insert("rule".into(), json!(jd.rule.name()));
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
    p.insert("step_max".into(), json_opt(d.pid_step_max));
    p.insert("routh_first_column".into(), json!(d.routh.first_column()));
    p.insert("routh_sign_changes".into(), json!(d.routh.sign_changes()));
    o.insert("pid".into(), pid);
    o.insert("warnings".into(), serde_json::to_value(&d.warnings).expect("serializable"));
    if let Some(c) = &jd.joint {
        o.insert("joint".into(), joint_json(c, d));
        o.insert("inertia_range".into(), inertia_range_json(c, d));
    }
    if let Some(l) = &jd.lqr {
        o.insert("lqr".into(), l.to_json());
    }
    v
}

/// The LQR's lines of [`text`]: weights, gains, poles with their ζ and ω_n.
fn lqr_text(l: &crate::control::JointLqr) -> String {
    let w = &l.weights;
    let poles: Vec<String> = l
        .poles
        .iter()
        .map(|p| {
            let wn = p.norm();
            let im = if p.im == 0.0 {
                String::new()
            } else {
                format!(" {} {:.6}i", if p.im < 0.0 { '−' } else { '+' }, p.im.abs())
            };
            format!("{:.6}{im} (ζ = {:.4}, ω_n = {:.4} rad/s)", p.re, -p.re / wn, wn)
        })
        .collect();
    format!(
        "\nLQR on the motor-side states (θ, θ̇), Q = diag({}, {}), R = {}: u = k_θ (θ_d − θ) + k_θ̇ (θ̇_d − θ̇)\n  \
         k_θ = {:.6e} V/rad, k_θ̇ = {:.6e} V·s/rad\n  poles: {}\n",
        w.q_pos,
        w.q_vel,
        w.r,
        l.k[0],
        l.k[1],
        poles.join(", ")
    )
}

fn poles_text(l: &LoopReport) -> String {
    l.modes
        .iter()
        .map(|m| {
            let p = m.pole;
            let z = if p.im.abs() > 0.0 { format!(" (ω_n {}, ζ {:.4})", ff(m.wn, 4), m.zeta) } else { String::new() };
            format!("{}{}j{z}", ff(p.re, 5), signed(p.im, 5))
        })
        .collect::<Vec<_>>()
        .join(", ")
}

fn margins_text(l: &LoopReport) -> String {
    let m = &l.margins;
    let gm = match (m.gain_margin_db, m.phase_crossover) {
        (Some(db), Some(w)) => format!("gain margin {db:.2} dB at {} rad/s", ff(w, 4)),
        _ => "gain margin ∞ (the phase never reaches −180°)".to_string(),
    };
    let pm = match (m.phase_margin, m.gain_crossover) {
        (Some(p), Some(w)) => format!("phase margin {p:.2}° at {} rad/s", ff(w, 4)),
        _ => "no gain crossover".to_string(),
    };
    format!("  loop gain C(s)·K/(Js² + Bs): {gm}, {pm}\n")
}

fn step_text(s: &Result<StepInfo, String>) -> String {
    match s {
        Ok(s) => {
            let t = |x: Option<f64>, never: &str| x.map_or(never.to_string(), |v| format!("{} s", ff(v, 4)));
            // without overshoot the largest sample is the horizon's, below the final value: not a peak
            let peak = if s.overshoot > 0.0 {
                format!("peak {} at {} s", ff(s.peak, 4), ff(s.peak_time, 4))
            } else {
                "no peak (approaches the final value from below)".to_string()
            };
            format!(
                "rise {}, settling {}, overshoot {:.3} %, {peak}, final {:.4}",
                t(s.rise_time, "never reached"),
                t(s.settling_time, "never settles (within the horizon)"),
                s.overshoot,
                s.steady_state
            )
        }
        Err(e) => format!("no step metrics: {e}"),
    }
}

fn joint_header(c: &JointContext) -> String {
    let st = &c.stats;
    let mut s = format!(
        "joint {} '{}' of {} — independent-joint model, motor side (N = {}, r = 1/N = {:.6})\n",
        c.plant.joint + 1,
        c.plant.name,
        c.model,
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
    if let Some(q) = &c.q {
        s += &format!("  at q = [{}]\n", q.iter().map(|x| format!("{x:.4}")).collect::<Vec<_>>().join(", "));
    }
    s
}

/// What the joint's steady-state error and its disturbance along the move come to.
fn joint_errors(c: &JointContext, d: &Design) -> String {
    let r = 1.0 / c.plant.actuator.gear_ratio;
    let mut s = format!(
        "  at the joint: {:.6e} rad per N·m; the largest gravity torque sampled, {:.4} N·m, leaves {:.6e} rad\n",
        d.ess_per_unit_disturbance * r,
        c.stats.gravity_max,
        (d.ess_per_unit_disturbance * r * c.stats.gravity_max).abs()
    );
    if let Some(m) = &c.motion {
        let st = &m.stats;
        s += &format!(
            "  disturbance d_k along a {:.3} s quintic move: max |d_k| = {:.4} N·m at t = {:.3} s (RMS {:.4}); \
             parts' max: coupling {:.4}, velocity {:.4}, gravity {:.4} N·m\n",
            m.duration,
            st.max_abs.total,
            st.time_of_max,
            st.rms,
            st.max_abs.coupling,
            st.max_abs.velocity,
            st.max_abs.gravity
        );
    }
    s
}

/// The design as text: the plant, the PD loop (gains, poles, margins, step, e_ss, voltage),
/// the PID loop (K_i, Routh, poles, margins, zeros, step) and the warnings (`servolab tune`).
pub fn text(jd: &JointDesign) -> String {
    let d = &jd.design;
    let ctx = jd.joint.as_ref();
    let rule = jd.rule.name();
    let mut s = String::new();
    let p = &d.plant;
    let unit_v = "V";
    match ctx {
        Some(c) => s += &joint_header(c),
        None => s += "bare plant K / (J s² + B s)\n",
    }
    s += &format!(
        "  J = {:.4e} kg·m², B = {:.4e} N·m·s/rad, K = {:.4e} N·m/V{}\n",
        p.inertia,
        p.damping,
        p.gain,
        p.voltage_limit.map_or(String::new(), |v| format!(", V_max = {v} V"))
    );
    if d.given {
        s += &format!(
            "given gains: the PD loop's ζ = (B + K K_d)/(2√(J K K_p)) = {:.4}, ω_n = √(K K_p/J) = {:.4} rad/s \
             (step metrics: {rule} rules, unit step)\n\n",
            d.zeta, d.omega
        );
        s += &format!(
            "PD, derivative on the measurement: K_p = {:.6e} {unit_v}/rad, K_d = {:.6e} {unit_v}·s/rad (given) — {}\n",
            d.pd.gains.kp,
            d.pd.gains.kd,
            if d.pd.stable { "stable" } else { "UNSTABLE" }
        );
    } else {
        s += &format!("design: ζ = {}, ω = {} rad/s (step metrics: {rule} rules, unit step)\n\n", d.zeta, d.omega);
        s += &format!(
            "PD, derivative on the measurement: K_p = ω²J/K = {:.6e} {unit_v}/rad, K_d = (2ζωJ − B)/K = {:.6e} {unit_v}·s/rad\n",
            d.pd.gains.kp, d.pd.gains.kd
        );
    }
    s += &format!("  poles: {}\n", poles_text(&d.pd));
    s += &margins_text(&d.pd);
    s += &format!("  step: {}\n", step_text(&d.pd.step));
    if d.pd.stable {
        s += &format!(
            "  steady-state error per unit constant disturbance: r/(K K_p) = {:.6e} rad{}\n",
            d.ess_per_unit_disturbance,
            if ctx.is_some() { " (motor) per N·m at the joint" } else { " per N·m at the shaft" }
        );
        if let Some(c) = ctx {
            s += &joint_errors(c, d);
        }
    } else {
        s += "  steady-state error: none (the loop is unstable: no steady state)\n";
    }
    if let Some(v) = d.pd.peak_voltage {
        s += &format!("  peak voltage for a {} rad step: {} {unit_v}\n", d.step, ff(v, 4));
    }
    if let (Some(w), Some(st)) = (d.omega_max, d.step_max) {
        s += &format!(
            "  within V_max: ω ≤ {} rad/s for this step, or a step ≤ {} rad at this ω\n",
            crate::control::tuning::floor_sig(w),
            crate::control::tuning::floor_sig(st)
        );
    }
    s += &format!(
        "\nPID, derivative on the {}: K_i = {:.6e} {unit_v}/(rad·s); Routh–Hurwitz bound K_i < (B + K K_d) K_p / J = {:.6e} — {}\n",
        d.pid.derivative.name(),
        d.pid.gains.ki,
        d.ki_max,
        if d.pid.stable { "stable" } else { "UNSTABLE" }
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
            d.pid.zeros.iter().map(|z| format!("{}{}j", ff(z.re, 5), signed(z.im, 5))).collect::<Vec<_>>().join(", ")
        );
    }
    s += &format!("  step: {}\n", step_text(&d.pid.step));
    if let Some(v) = d.pid.peak_voltage {
        s += &format!(
            "  peak voltage for a {} rad step (derivative on the measurement): {} {unit_v}\n",
            d.step,
            ff(v, 4)
        );
    }
    if d.pid.stable {
        s += "  steady-state error to a step or a constant disturbance: 0 (integral action)\n";
    } else {
        s += "  steady-state error: none (the loop is unstable: no steady state)\n";
    }
    if let Some(c) = ctx {
        s += &inertia_range_text(c, d);
    }
    if let Some(l) = &jd.lqr {
        s += &lqr_text(l);
    }
    if !d.warnings.is_empty() {
        s += "\n";
        for w in &d.warnings {
            s += &format!("warning: {}: {}\n", w.limit, w.message);
        }
    }
    s
}

// ---------------------------------------------------------------------------------------------
// Plots

/// The design's figures (`servolab tune --plot DIR`, and reports that show a design), each
/// with its file stem: the Bode magnitude (`bode_gain`) and phase (`bode_phase`) of both loop
/// gains C(s)·K/(Js² + Bs) and both closed loops Θ/Θ_d against ω on a logarithmic axis; the PID's root locus
/// over K_i from 0 to twice the Routh bound (`root_locus`), the design's K_i and the bound
/// marked; and the exact predicted unit-step responses of the PD and PID loops (`step`).
pub fn plots(d: &Design) -> Vec<NamedChart> {
    let rows = bode_table(d);
    let x: Vec<f64> = rows.iter().map(|r| r.omega).collect();
    let names =
        ["PD loop gain", "PD closed loop \u{398}/\u{398}_d", "PID loop gain", "PID closed loop \u{398}/\u{398}_d"];
    let pick = |r: &crate::control::tuning::BodeRow, k: usize| [r.pd_loop, r.pd_closed, r.pid_loop, r.pid_closed][k];
    let bode = |db: bool| -> Vec<Series> {
        (0..4)
            .map(|k| Series {
                label: names[k].to_string(),
                x: x.clone(),
                y: rows.iter().map(|r| if db { pick(r, k).magnitude_db } else { pick(r, k).phase_deg }).collect(),
                dashed: k % 2 == 1,
            })
            .collect()
    };
    let design_w = VLine { x: d.omega, label: format!("\u{3c9} = {} rad/s", format_sig(d.omega, 3)) };
    let gain = Chart {
        title: format!(
            "Bode diagram, gain (\u{3b6} = {}, \u{3c9} = {} rad/s)",
            format_sig(d.zeta, 3),
            format_sig(d.omega, 3)
        ),
        x_label: "frequency \u{3c9} [rad/s]".into(),
        y_label: "magnitude [dB]".into(),
        series: bode(true),
        hlines: vec![HLine { y: 0.0, label: "0 dB".into() }],
        vlines: vec![design_w.clone()],
        log_x: true,
        ..Chart::default()
    };
    let phase = Chart {
        title: "Bode diagram, phase".into(),
        x_label: gain.x_label.clone(),
        y_label: "phase [deg]".into(),
        series: bode(false),
        hlines: vec![HLine { y: -180.0, label: "\u{2212}180\u{b0}".into() }],
        vlines: vec![design_w],
        log_x: true,
        ..Chart::default()
    };
    // Root locus: each pole as dots (branches may be sorted differently from row to row).
    let locus = ki_root_locus(d);
    let dots = |k: usize, part: fn(&Complex) -> f64| -> Vec<f64> {
        locus.iter().flat_map(|r| [r.poles.get(k).map_or(f64::NAN, part), f64::NAN]).collect()
    };
    let series: Vec<Series> = (0..3)
        .map(|k| Series {
            label: if k == 0 {
                format!("poles, K_i = 0 \u{2026} {}", format_sig(2.0 * d.ki_max, 3))
            } else {
                String::new()
            },
            x: dots(k, |c| c.re),
            y: dots(k, |c| c.im),
            dashed: false,
        })
        .collect();
    let mut markers: Vec<Marker> = d
        .pid
        .poles
        .iter()
        .enumerate()
        .map(|(k, p)| Marker {
            x: p.re,
            y: p.im,
            label: if k == 0 { format!("design K_i = {}", format_sig(d.pid.gains.ki, 3)) } else { String::new() },
        })
        .collect();
    // at the bound: the pair on the imaginary axis, s = ± j √(K K_p / J)
    let w_cross = (d.plant.gain * d.pd.gains.kp / d.plant.inertia).sqrt();
    markers.push(Marker { x: 0.0, y: w_cross, label: format!("Routh bound K_i = {}", format_sig(d.ki_max, 3)) });
    markers.push(Marker { x: 0.0, y: -w_cross, label: String::new() });
    let root_locus = Chart {
        title: "Root locus of the PID loop over K_i (K_p, K_d of the design)".into(),
        x_label: "real part [1/s]".into(),
        y_label: "imaginary part [rad/s]".into(),
        series: one_colour(series),
        vlines: vec![VLine { x: 0.0, label: String::new() }],
        markers,
        ..Chart::default()
    };
    // Predicted steps, exact (the library's response of each closed loop).
    let (t, pd, pid) = step_curves(d, 1000);
    let step_series = |l: &LoopReport, name: &str, y: Vec<f64>| Series {
        label: match &l.step {
            Ok(s) => format!("{name}: overshoot {} %", format_sig(s.overshoot, 3)),
            Err(_) => format!("{name}: unstable"),
        },
        x: t.clone(),
        y,
        dashed: false,
    };
    let step = Chart {
        title: "Predicted unit-step responses of the designed loops".into(),
        x_label: "time t [s]".into(),
        y_label: "\u{398}/\u{398}_d step response [1]".into(),
        series: vec![step_series(&d.pd, "PD", pd), step_series(&d.pid, "PID", pid)],
        hlines: vec![HLine { y: 1.0, label: String::new() }],
        ..Chart::default()
    };
    [
        ("bode_gain", "Bode diagram: gain of the loop gains and closed loops", gain),
        ("bode_phase", "Bode diagram: phase", phase),
        ("root_locus", "Root locus of the PID loop over K_i from 0 to twice the Routh bound", root_locus),
        ("step", "Predicted step responses (exact, linear design)", step),
    ]
    .into_iter()
    .map(|(stem, caption, chart)| NamedChart {
        stem: stem.to_string(),
        caption: caption.to_string(),
        what: stem.replace('_', " "),
        chart,
    })
    .collect()
}

/// The exact predicted unit-step responses of the PD and PID closed loops (the `step` plot
/// of [`plots`]): `intervals + 1` times from 0 to the later settling time (at least 8/ω)
/// [s], and θ/θ_d of each loop at them [1] (empty for an unstable loop).
pub fn step_curves(d: &Design, intervals: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let horizon = [&d.pd, &d.pid]
        .iter()
        .filter_map(|l| l.step.as_ref().ok().map(|s| s.t_final))
        .fold(0.0f64, f64::max)
        .max(8.0 / d.omega);
    let n = intervals.max(1);
    let t: Vec<f64> = (0..=n).map(|k| horizon * k as f64 / n as f64).collect();
    let y = |l: &LoopReport| if l.stable { l.closed_loop.step_response(&t).unwrap_or_default() } else { Vec::new() };
    let (pd, pid) = (y(&d.pd), y(&d.pid));
    (t, pd, pid)
}

/// The root locus's branches as one series (NaN-separated), so they share a colour and a
/// legend entry.
fn one_colour(series: Vec<Series>) -> Vec<Series> {
    let mut it = series.into_iter();
    let Some(mut first) = it.next() else { return Vec::new() };
    for s in it {
        first.x.push(f64::NAN);
        first.y.push(f64::NAN);
        first.x.extend(s.x);
        first.y.extend(s.y);
    }
    vec![first]
}

// ---------------------------------------------------------------------------------------------
// One design across the J_eff range

/// The design's gains (K_p, K_d and K_i fixed) on the plant with J_eff at the sampled
/// workspace's `min`, `mean` and `max` (B, K as designed): the PD loop's and the PID loop's
/// closed-loop poles, their smallest ζ, and whether each loop is stable. The design holds
/// exactly at the J_eff it was made for; elsewhere the poles move (docs/theory.md §3, §4).
pub fn inertia_range(c: &JointContext, d: &Design) -> Vec<(&'static str, f64, LoopReport, LoopReport)> {
    inertia_range_over(&c.stats, d)
}

/// [`inertia_range`] over J_eff's range `stats` (the sampled workspace of a tuned run).
pub fn inertia_range_over(stats: &InertiaStats, d: &Design) -> Vec<(&'static str, f64, LoopReport, LoopReport)> {
    let opts = crate::analysis::StepInfoOptions::default();
    [("min", stats.min), ("mean", stats.mean), ("max", stats.max)]
        .into_iter()
        .filter(|(_, j)| j.is_finite() && *j > 0.0)
        .map(|(at, j)| {
            let plant = crate::control::Plant { inertia: j, ..d.plant };
            let pd = LoopReport::analyse(&plant, d.pd.gains, d.pd.derivative, d.step_motor, &opts);
            let pid = LoopReport::analyse(&plant, d.pid.gains, d.pid.derivative, d.step_motor, &opts);
            (at, j, pd, pid)
        })
        .collect()
}

/// The smallest ζ of a loop's modes (NaN with none).
fn min_zeta(l: &LoopReport) -> f64 {
    l.modes.iter().map(|m| m.zeta).fold(f64::NAN, f64::min)
}

/// `inertia_range` of `servolab tune --json`: `[{at, j_eff, pd: {poles, zeta_min, stable},
/// pid: {poles, zeta_min, stable}}]` for `min`, `mean`, `max`.
pub fn inertia_range_json(c: &JointContext, d: &Design) -> Value {
    inertia_range_json_over(&c.stats, d)
}

/// [`inertia_range_json`] over J_eff's range `stats`.
pub fn inertia_range_json_over(stats: &InertiaStats, d: &Design) -> Value {
    let lp = |l: &LoopReport| {
        json!({
            "poles": l.poles.iter().map(pair).collect::<Vec<_>>(),
            "zeta_min": json_opt(Some(min_zeta(l)).filter(|z| z.is_finite())),
            "stable": l.stable,
        })
    };
    inertia_range_over(stats, d)
        .iter()
        .map(|(at, j, pd, pid)| json!({"at": at, "j_eff": j, "pd": lp(pd), "pid": lp(pid)}))
        .collect()
}

/// [`inertia_range_over`] as a report table for joint `name`: per J_eff (min, mean, max) the
/// poles, smallest ζ and stability of the loop in use (the PID loop if `pid`, else the PD).
pub fn inertia_range_table(name: &str, stats: &InertiaStats, d: &Design, pid: bool) -> Table {
    let poles =
        |l: &LoopReport| l.poles.iter().map(|p| format!("{:.4}{:+.4}j", p.re, p.im)).collect::<Vec<_>>().join(", ");
    let which = if pid { "PID" } else { "PD" };
    Table {
        caption: format!(
            "{name}: the {which} gains across J_eff's range over {} sampled configurations (designed at J_eff = {})",
            stats.samples,
            format_sig(d.plant.inertia, 4)
        ),
        headers: ["J_eff", "J_eff [kg·m²]", "closed-loop poles [1/s]", "smallest ζ", "stable"]
            .iter()
            .map(|h| h.to_string())
            .collect(),
        rows: inertia_range_over(stats, d)
            .iter()
            .map(|(at, j, pd, pid_l)| {
                let l = if pid { pid_l } else { pd };
                vec![
                    at.to_string(),
                    format!("{j:.4e}"),
                    poles(l),
                    format_sig(min_zeta(l), 3),
                    if l.stable { "yes" } else { "no" }.to_string(),
                ]
            })
            .collect(),
    }
}

/// The same as text: one line per J_eff with the poles and ζ of each loop.
pub fn inertia_range_text(c: &JointContext, d: &Design) -> String {
    let poles =
        |l: &LoopReport| l.poles.iter().map(|p| format!("{:.4}{:+.4}j", p.re, p.im)).collect::<Vec<_>>().join(", ");
    let mut s = String::from("\nthe same gains across J_eff's range (poles; smallest ζ):\n");
    for (at, j, pd, pid) in inertia_range(c, d) {
        s += &format!(
            "  J_eff {at:<4} = {j:.4e}: PD {} (ζ {}); PID {} (ζ {}){}\n",
            poles(&pd),
            format_sig(min_zeta(&pd), 3),
            poles(&pid),
            format_sig(min_zeta(&pid), 3),
            if pid.stable { "" } else { ", PID unstable" }
        );
    }
    s
}

/// [`crate::format::format_fixed`]: fixed decimals where they show the value, else scientific.
fn ff(v: f64, decimals: usize) -> String {
    crate::format::format_fixed(v, decimals)
}

/// [`ff`] with its sign always written (`+1.5`, `-2e-7`), for an imaginary part.
fn signed(v: f64, decimals: usize) -> String {
    let s = ff(v, decimals);
    if s.starts_with('-') {
        s
    } else {
        format!("+{s}")
    }
}
