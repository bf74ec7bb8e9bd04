//! Tracking metrics (`servolab::study::tracking_metrics`) on hand-built traces against values
//! computed by hand — a constant error, a sine error, constant power, a command at its limit
//! half the time, the tool error of a known rotation — and on a real Puma 560 run, where they
//! must agree with `summarize`.

use servolab::scenario::{parse_scenario, Scenario};
use servolab::sim::{Failure, RunOutput, Simulator, StepStats, Trace};
use servolab::study::{summarize, tracking_metrics};
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

/// The two-link planar arm (l1 = l2 = 1 m, no drives: torque sources) at rest at q = 0.
fn planar2() -> Scenario {
    let text = r#"
model = "builtin:planar2"
[simulation]
duration = 0.1
[controller]
type = "pd"
kp = [100.0, 100.0]
kd = [10.0, 10.0]
[reference]
target = [0.0, 0.0]
"#;
    parse_scenario(text, Path::new(".")).expect("planar2 scenario")
}

/// A trace of `n` joints at `samples` evenly spaced times over [0, `t_end`], all zero.
fn zero_trace(n: usize, samples: usize, t_end: f64) -> Trace {
    let mut tr = Trace::new((1..=n).map(|k| format!("j{k}")).collect(), samples);
    tr.time = (0..samples).map(|i| t_end * i as f64 / (samples - 1) as f64).collect();
    let z = vec![vec![0.0; samples]; n];
    (tr.q, tr.qd, tr.reference, tr.error, tr.command, tr.torque) =
        (z.clone(), z.clone(), z.clone(), z.clone(), z.clone(), z.clone());
    tr.current = z;
    tr.command_unit = vec!["V".into(); n];
    tr
}

/// Sets q = q_ref − e with q_ref = 0, keeping `error` consistent.
fn set_error(tr: &mut Trace, k: usize, e: impl Fn(f64) -> f64) {
    for i in 0..tr.len() {
        let v = e(tr.time[i]);
        tr.error[k][i] = v;
        tr.q[k][i] = tr.reference[k][i] - v;
    }
}

fn output(trace: Trace) -> RunOutput {
    RunOutput { trace, failure: None, stats: StepStats::default(), max_disturbance: vec![0.0; 2] }
}

#[test]
fn constant_error_gives_rms_equal_max_equal_the_error() {
    let s = planar2();
    let mut tr = zero_trace(2, 101, 1.0);
    for k in 0..2 {
        set_error(&mut tr, k, |_| -0.01);
    }
    let m = tracking_metrics(&s, &output(tr), "test");
    assert_eq!(m.controller, "test");
    for v in [m.rms_error, m.max_error, m.final_error, m.rms_error_joint[0], m.rms_error_joint[1], m.max_error_joint[1]]
    {
        assert!((v - 0.01).abs() < 1e-15, "{v} != 0.01");
    }
    assert!(m.completed);
}

#[test]
fn sine_error_gives_rms_amplitude_over_root_two() {
    let s = planar2();
    let a = 0.3;
    let mut tr = zero_trace(2, 10_001, 2.0);
    set_error(&mut tr, 0, |t| a * (2.0 * PI * 3.0 * t).sin()); // 6 whole periods
    let m = tracking_metrics(&s, &output(tr), "sine");
    assert!((m.rms_error_joint[0] - a / 2f64.sqrt()).abs() < 1e-4, "{}", m.rms_error_joint[0]);
    assert_eq!(m.rms_error_joint[1], 0.0);
    // over both joints: sqrt(mean of (e_1² + 0)/2) = a/2
    assert!((m.rms_error - a / 2.0).abs() < 1e-4, "{}", m.rms_error);
    assert!((m.max_error - a).abs() < 1e-6 && m.max_error <= a, "{}", m.max_error);
    assert_eq!(m.max_error_joint, vec![m.max_error, 0.0]);
    assert!(m.final_error.abs() < 1e-12, "sin(12π) = 0, got {}", m.final_error);
}

#[test]
fn constant_voltage_and_current_give_v_i_t() {
    let s = planar2();
    let (v, i, t) = (12.0, 1.5, 0.8);
    let mut tr = zero_trace(2, 57, t);
    tr.command[0] = vec![v; 57];
    tr.current[0] = vec![i; 57];
    // joint 2 a torque source: τ q̇ = −2 N·m × 0.5 rad/s (braking) counts negative
    tr.current[1] = vec![f64::NAN; 57];
    tr.torque[1] = vec![-2.0; 57];
    tr.qd[1] = vec![0.5; 57];
    let m = tracking_metrics(&s, &output(tr), "power");
    let expected = v * i * t - 2.0 * 0.5 * t;
    assert!((m.energy - expected).abs() < 1e-12, "energy {} != {expected}", m.energy);
    assert_eq!(m.peak_voltage, v);
    assert_eq!(m.peak_voltage_joint, vec![v, 0.0]);
}

#[test]
fn energy_is_the_trapezoid_of_the_power() {
    let s = planar2();
    // P = u i = t·1 over [0, 2]: ∫ t dt = 2, exact for the trapezoid rule on a linear power
    let mut tr = zero_trace(2, 5, 2.0);
    tr.command[0] = tr.time.clone();
    tr.current[0] = vec![1.0; 5];
    let m = tracking_metrics(&s, &output(tr), "ramp");
    assert!((m.energy - 2.0).abs() < 1e-12, "{}", m.energy);
}

#[test]
fn at_the_limit_half_the_time_is_half_saturated() {
    let s = planar2();
    let mut tr = zero_trace(2, 100, 1.98);
    tr.command_limit = vec![Some(40.0), None];
    // joint 1 at −40 V for the first 25 samples and +40 V (within 1e-9) for 25 more;
    // joint 2 far above 40 but without a limit: it never counts
    for i in 0..100 {
        tr.command[0][i] = match i {
            0..=24 => -40.0,
            25..=49 => 40.0 * (1.0 - 5e-10),
            _ => 39.9,
        };
        tr.command[1][i] = 1e3;
    }
    let m = tracking_metrics(&s, &output(tr), "sat");
    assert_eq!(m.saturated_fraction, 0.5);
    assert!((m.saturated_time - 0.99).abs() < 1e-12, "{}", m.saturated_time);
    assert_eq!(m.peak_voltage, 1e3);
}

#[test]
fn tool_error_is_zero_on_the_reference_and_the_chord_of_a_rotation() {
    let s = planar2();
    let mut tr = zero_trace(2, 11, 1.0);
    for k in 0..2 {
        for i in 0..11 {
            let q = 0.3 * tr.time[i] + k as f64;
            tr.q[k][i] = q;
            tr.reference[k][i] = q;
        }
    }
    let m = tracking_metrics(&s, &output(tr.clone()), "exact");
    assert!(m.rms_tool_error.abs() < 1e-15 && m.max_tool_error.abs() < 1e-15, "{m:?}");
    // joint 1 lagging by δ with q2 = 0: the tool (2 m from the first axis) is off by the
    // chord 2 · 2 m · sin(δ/2)
    let delta = 0.1;
    for i in 0..11 {
        tr.q[1][i] = 0.0;
        tr.reference[1][i] = 0.0;
        tr.q[0][i] = tr.reference[0][i] - delta;
    }
    let m = tracking_metrics(&s, &output(tr), "lagging");
    let chord = 4.0 * (delta / 2.0).sin();
    assert!((m.max_tool_error - chord).abs() < 1e-12, "{} != {chord}", m.max_tool_error);
    assert!((m.rms_tool_error - chord).abs() < 1e-12, "{} != {chord}", m.rms_tool_error);
}

#[test]
fn a_failed_run_is_not_completed_and_an_empty_trace_is_nan() {
    let s = planar2();
    let mut out = output(zero_trace(2, 3, 1.0));
    out.failure = Some(Failure {
        time: 1.0,
        joint: Some(0),
        quantity: servolab::sim::FailureKind::Velocity,
        cause: "test".into(),
    });
    assert!(!tracking_metrics(&s, &out, "x").completed);
    let empty = output(Trace::new(vec!["a".into(), "b".into()], 0));
    let m = tracking_metrics(&s, &empty, "empty");
    assert!(m.rms_error.is_nan() && m.max_error.is_nan() && m.peak_voltage.is_nan());
    assert_eq!((m.energy, m.saturated_fraction, m.saturated_time), (0.0, 0.0, 0.0));
}

#[test]
fn a_puma_run_is_finite_and_agrees_with_summarize() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios");
    let text = std::fs::read_to_string(dir.join("puma-cartesian.toml")).unwrap();
    let text = text.replace("duration = 2.0 ", "duration = 0.6 ").replace("duration = 1.0 ", "duration = 0.4 ");
    let s = parse_scenario(&text, &dir).expect("puma-cartesian");
    assert_eq!(s.simulation.duration, 0.6);
    let out = Simulator::new(&s).run();
    assert!(out.failure.is_none(), "{:?}", out.failure);
    let rows = summarize(&s, &out);
    let m = tracking_metrics(&s, &out, "pid");
    let finite = [
        m.rms_error,
        m.max_error,
        m.rms_tool_error,
        m.max_tool_error,
        m.final_error,
        m.peak_voltage,
        m.energy,
        m.saturated_fraction,
        m.saturated_time,
    ];
    assert!(finite.iter().all(|v| v.is_finite()), "{m:?}");
    assert!(m.completed);
    // the same peaks and saturation as the per-joint summary
    let peak = rows.iter().fold(0.0f64, |a, r| a.max(r.peak_voltage));
    assert_eq!(m.peak_voltage, peak);
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(m.peak_voltage_joint[k], r.peak_voltage);
        assert!(m.saturated_fraction >= r.saturated_fraction);
        let max_e = out.trace.error[k].iter().fold(0.0f64, |a, e| a.max(e.abs()));
        assert_eq!(m.max_error_joint[k], max_e);
        // e_ss simulated is read only for a joint at rest (NaN otherwise)
        assert!(r.ess_simulated.is_nan() || r.ess_simulated.abs() <= m.final_error);
    }
    assert!(m.saturated_fraction <= rows.iter().map(|r| r.saturated_fraction).sum::<f64>() + 1e-12);
    // orderings that hold for any trace
    assert!(m.rms_error <= m.max_error && m.rms_tool_error <= m.max_tool_error && m.final_error <= m.max_error);
    // a PID on a quintic move lags by a little: mm at the tool, not metres
    assert!(m.max_error > 0.0 && m.max_error < 0.05, "{}", m.max_error);
    assert!(m.max_tool_error > 0.0 && m.max_tool_error < 0.05, "{}", m.max_tool_error);
    // the motors hold the arm against gravity all along: i² R > 0, the energy drawn is positive
    assert!(m.energy > 0.0, "{}", m.energy);
}
