//! Given gains get the analysis and the checks a design gets (issue 14, points 1 and 2):
//! `control::tuning::analyze` on a bare plant, and a run with given gains judged by the same
//! Routh–Hurwitz, K_d and holding-torque checks as a tuned one.

use servolab::analysis::StepRule;
use servolab::control::tuning::{
    analyze, floor_sig, holding_command, holding_warning, DesignOptions, Gains, Plant, WarningScope,
};
use servolab::scenario::parse_scenario;
use servolab::study::tune::{design_joint, JointDesignRequest};
use servolab::study::{design_warnings, linear_checks, summarize};
use std::path::Path;

fn opts(ki: Option<f64>) -> DesignOptions {
    let mut o = DesignOptions::new(1.0);
    o.ki = ki;
    o
}

/// The lecture's plant K / (J s² + B s) with J = B = K = 1.
fn lecture_plant() -> Plant {
    Plant::new(1.0, 1.0, 1.0).unwrap()
}

#[test]
fn given_pid_gains_past_the_routh_bound_are_unstable_and_say_so() {
    // Ω₂ = s³ + (1 + 19) s² + 100 s + 5000: Routh bound (B + K K_d) K_p / J = 20·100 = 2000
    let g = Gains { kp: 100.0, kd: 19.0, ki: 0.0 };
    let d = analyze(&lecture_plant(), &g, &opts(Some(5000.0))).unwrap();
    assert!(d.given);
    assert_eq!(d.ki_max, 2000.0);
    assert!(d.pd.stable && !d.pid.stable);
    assert!(d.pid.poles.iter().any(|p| p.re > 0.0), "a right-half-plane pole: {:?}", d.pid.poles);
    // the Routh array's first column 1, 20, (20·100 − 5000)/20 = −150, 5000: two sign changes
    assert_eq!(d.routh.sign_changes(), 2);
    assert!(d.pid.step.is_err(), "no step metrics for an unstable loop");
    let w: Vec<_> = d.warnings.iter().filter(|w| w.limit == "stability").collect();
    assert_eq!(w.len(), 1, "{:?}", d.warnings);
    assert_eq!(w[0].scope, WarningScope::Pid);
    assert!(w[0].message.contains("Routh–Hurwitz bound") && w[0].message.contains("2.000000e3"), "{}", w[0].message);
    // the PD loop: Ω = s² + 20 s + 100 = (s + 10)²: ω_n = 10, ζ = 1, e_ss = r/(K K_p) = 0.01
    assert!((d.omega - 10.0).abs() < 1e-12 && (d.zeta - 1.0).abs() < 1e-12);
    assert!((d.ess_per_unit_disturbance - 0.01).abs() < 1e-15);
    assert!(d.pd.step.is_ok());
}

#[test]
fn given_gains_below_the_bound_are_stable_and_match_the_design_of_the_same_poles() {
    // K_p = 100, K_d = 13: Ω = s² + 14 s + 100, ζ = 0.7, ω = 10 — the design at ζ = 0.7, ω = 10
    let g = Gains { kp: 100.0, kd: 13.0, ki: 0.0 };
    let d = analyze(&lecture_plant(), &g, &opts(None)).unwrap();
    let designed = {
        let mut o = DesignOptions::new(10.0);
        o.zeta = 0.7;
        servolab::control::design(&lecture_plant(), &o).unwrap()
    };
    assert!((d.zeta - 0.7).abs() < 1e-12 && (d.omega - 10.0).abs() < 1e-12);
    assert!(d.warnings.is_empty(), "{:?}", d.warnings);
    let (a, b) = (d.pd.step.as_ref().unwrap(), designed.pd.step.as_ref().unwrap());
    assert!((a.overshoot - b.overshoot).abs() < 1e-9);
    // overshoot 100 exp(−πζ/√(1 − ζ²)) = 4.5990 % (the underdamped second-order step)
    let want = 100.0 * (-std::f64::consts::PI * 0.7 / (1.0f64 - 0.49).sqrt()).exp();
    assert!((a.overshoot - want).abs() < 1e-3, "{} vs {want}", a.overshoot);
    // K_i defaults to the bound / 10 = (1 + 13)·100/10 = 140
    assert!((d.pid.gains.ki - 140.0).abs() < 1e-9 && d.pid.stable);
}

#[test]
fn an_unstable_pd_gets_no_step_metrics_and_a_warning() {
    // K_d = −2: B + K K_d = −1 < 0, Ω = s² − s + 100 has its poles at ½ ± j√399/2
    let d = analyze(&lecture_plant(), &Gains { kp: 100.0, kd: -2.0, ki: 0.0 }, &opts(Some(10.0))).unwrap();
    assert!(!d.pd.stable && !d.pid.stable);
    assert!(d.pd.step.is_err() && d.pd.peak_voltage.is_none());
    assert!(d.warnings.iter().any(|w| w.limit == "stability" && w.scope == WarningScope::Pd));
    assert!(d.warnings.iter().any(|w| w.limit == "stability" && w.scope == WarningScope::Pid));
}

#[test]
fn bad_given_gains_name_the_gain() {
    let e = analyze(&lecture_plant(), &Gains { kp: f64::NAN, kd: 1.0, ki: 0.0 }, &opts(None)).unwrap_err();
    assert_eq!(e.field, Some(servolab::DesignField::Kp));
    let e = analyze(&lecture_plant(), &Gains { kp: 1.0, kd: f64::INFINITY, ki: 0.0 }, &opts(None)).unwrap_err();
    assert_eq!(e.field, Some(servolab::DesignField::Kd));
}

#[test]
fn the_study_analyses_given_gains_with_exact_step_metrics_by_default() {
    let d = design_joint(&JointDesignRequest::bare(1.0, 1.0, 1.0, 1.0).with_gains(100.0, 19.0, Some(5000.0))).unwrap();
    assert_eq!(d.rule, StepRule::Exact);
    assert_eq!(d.design.ki_max, 2000.0);
    assert!(!d.design.pid.stable);
}

#[test]
fn holding_gravity_is_r_g_over_k() {
    // r |g| / K with N = 1, |g| = 100 N·m, K = 0.25 N·m/V: 400 V against 40 V
    let p = Plant { gear_ratio: 1.0, voltage_limit: Some(40.0), ..Plant::new(1.0, 0.0, 0.25).unwrap() };
    assert_eq!(holding_command(&p, 100.0), 400.0);
    let w = holding_warning(&p, 100.0, "here").unwrap();
    assert_eq!(w.limit, "holding");
    assert_eq!(w.scope, WarningScope::Plant);
    // N = 100: 4 V, within the limit
    let geared = Plant { gear_ratio: 100.0, ..p.clone() };
    assert!((holding_command(&geared, 100.0) - 4.0).abs() < 1e-12);
    assert!(holding_warning(&geared, 100.0, "here").is_none());
    // exactly at the limit: no warning
    assert!(holding_warning(&p, 10.0, "here").is_none());
}

#[test]
fn the_puma_shoulder_in_direct_drive_cannot_hold_the_arm() {
    // builtin Puma 560 joint 2 with its own drive: r·|g|max/K, every value from `joints`' own
    // survey, against the drive's V_max
    let model = servolab::model::load("builtin:puma560", &Default::default()).unwrap();
    let d = design_joint(&JointDesignRequest::for_joint(&model, 1, 40.0).unwrap()).unwrap();
    let c = d.joint.as_ref().unwrap();
    let need = c.stats.gravity_max / c.plant.actuator.gear_ratio / c.plant.actuator.gain;
    // with its 107.8:1 gearbox the drive holds the arm: no holding warning
    assert!(need < 40.0, "{need}");
    assert!(!d.design.warnings.iter().any(|w| w.limit == "holding"));
    // direct drive (N = 1): N times the command, r·|g|max/K = |g|max/K — the lecture's ~424 V
    let direct = need * c.plant.actuator.gear_ratio;
    assert!(direct > 400.0 && direct < 450.0, "{direct}");
}

#[test]
fn a_printed_limit_is_rounded_down() {
    assert_eq!(floor_sig(4.271384239196777), 4.2713);
    assert_eq!(floor_sig(0.062747), 0.062747);
    assert_eq!(floor_sig(0.0627479), 0.062747);
    assert!(floor_sig(123456.7) <= 123456.7);
}

fn one_joint_scenario(controller: &str) -> servolab::scenario::Scenario {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios");
    let text = format!(
        "model = \"one-joint.toml\"\n[simulation]\nduration = 0.3\ndt = 1e-4\nintegrator = \"rk4\"\n\
         control_rate = \"continuous\"\nrecord_rate = 1000.0\n[controller]\n{controller}\n\
         [reference]\ntype = \"step\"\ntarget = 0.05\n"
    );
    parse_scenario(&text, &dir).unwrap()
}

#[test]
fn a_run_with_given_gains_past_the_bound_is_warned_and_predicts_no_e_ss() {
    // single-joint.toml's tuned PD gains (ζ = 0.7, ω = 30) with K_i = 1e6, far past the bound
    let s = one_joint_scenario("type = \"pid\"\nderivative = \"measurement\"\nkp = 6.2219\nkd = 0.054832\nki = 1e6");
    let checks = linear_checks(&s);
    let d = checks[0].as_ref().expect("a PID on a DC motor is checked");
    let p = &d.plant;
    // the Routh bound (B + K K_d) K_p / J of the joint's plant (J_eff at the mean)
    assert!((d.ki_max - (p.damping + p.gain * 0.054832) * 6.2219 / p.inertia).abs() < 1e-9 * d.ki_max);
    assert!(!d.pid.stable);
    let w = design_warnings(&s);
    assert!(w.iter().any(|w| w.contains("stability") && w.contains("Routh–Hurwitz bound")), "{w:?}");
    let out = servolab::sim::Simulator::new(&s).run();
    let rows = summarize(&s, &out);
    assert!(rows[0].ess_predicted.is_nan(), "no steady state to predict: {}", rows[0].ess_predicted);
    assert_eq!(rows[0].linear_stable, Some(false));
    let json = servolab::report::run::run_json(&s.name, &s, &out, &rows);
    assert!(json["joints"][0]["ess_predicted"].is_null());
}

#[test]
fn a_pd_run_says_no_pid_warning_and_a_stable_given_pd_none() {
    // the PD the tuned single-joint uses, given: no warning at all
    let s = one_joint_scenario("type = \"pd\"\nkp = 6.2219\nkd = 0.054832");
    assert!(design_warnings(&s).is_empty(), "{:?}", design_warnings(&s));
    // tuned PD: its design's PID (K_i = bound/10) is not in use, so none of its warnings
    let s = one_joint_scenario("type = \"pd\"\n[controller.tune]\nomega = 30.0\nzeta = 0.7");
    assert!(design_warnings(&s).iter().all(|w| !w.contains("PID")));
}
