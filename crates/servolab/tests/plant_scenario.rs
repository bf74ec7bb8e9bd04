//! The bare plant K / (J s² + B s) in scenarios (`[plant]`, issue 14 point 6): the lecture's
//! Simulink example, J = B = K = 1, run and swept like a robot. Reference values: the
//! design rule K_p = ω² J / K, K_d = (2ζω J − B) / K (docs/theory.md §4); the overshoot of
//! the continuous second-order loop, exp(−πζ / √(1 − ζ²)) = 4.60 % at ζ = 0.7; the PD error
//! to a constant load e_ss = d / (K K_p) and the Routh–Hurwitz bound K_i < (B + K K_d) K_p / J
//! (docs/theory.md §5).

use servolab::scenario::{parse_scenario, with_override, Scenario};
use servolab::sim::{RunOutput, Simulator};
use servolab::study::sweep::{grid, resolve_params, run_sweep};
use std::path::{Path, PathBuf};

fn scenarios() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios")
}

const PLANT_PD: &str = r#"
[plant]
inertia = 1.0
damping = 1.0
gain = 1.0

[simulation]
duration = 2.0
dt = 1e-4
control_rate = "continuous"

[controller]
type = "pd"
derivative = "measurement"

[controller.tune]
omega = 10.0
zeta = 0.7

[reference]
target = 1.0
"#;

fn parse(text: &str) -> Scenario {
    parse_scenario(text, Path::new(".")).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

fn run(s: &Scenario) -> RunOutput {
    let out = Simulator::new(s).run();
    assert!(out.failure.is_none(), "{:?}", out.failure);
    out
}

#[test]
fn the_plant_is_exactly_the_lectures() {
    let s = parse(PLANT_PD);
    assert_eq!(s.model.nv(), 1);
    let d = s.controller.designs[0].as_ref().unwrap();
    assert_eq!((d.plant.inertia, d.plant.damping, d.plant.gain, d.plant.gear_ratio), (1.0, 1.0, 1.0, 1.0));
    // K_p = ω² J / K = 100, K_d = (2ζωJ − B) / K = 13
    let g = s.controller.gains[0];
    assert!((g.kp - 100.0).abs() < 1e-12, "K_p {}", g.kp);
    assert!((g.kd - 13.0).abs() < 1e-12, "K_d {}", g.kd);
    // no gravity torque: the joint's axis is vertical
    let mut data = servolab::Data::new(&s.model);
    assert_eq!(servolab::dynamics::gravity(&s.model, &mut data, &[0.7])[0], 0.0);
}

#[test]
fn pd_at_zeta_07_overshoots_by_4_6_percent() {
    let s = parse(PLANT_PD);
    let out = run(&s);
    let peak = out.trace.q[0].iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let want = (-std::f64::consts::PI * 0.7 / (1.0f64 - 0.49).sqrt()).exp(); // 0.04599
    let overshoot = peak - 1.0;
    assert!((overshoot - want).abs() < 2e-4, "overshoot {:.4} % vs {:.4} %", overshoot * 100.0, want * 100.0);
    // the end: at the target (no load, no friction)
    let last = *out.trace.q[0].last().unwrap();
    assert!((last - 1.0).abs() < 1e-4, "q(2 s) = {last}");
    // with a gear ratio the joint-side step is the same loop (J_eff, B_eff, K unchanged)
    let geared = parse(&with_override(PLANT_PD, "plant.gear_ratio", 10.0).unwrap());
    assert_eq!(geared.controller.gains, s.controller.gains);
}

#[test]
fn plant_and_model_together_or_neither_is_an_error() {
    let both = format!("model = \"builtin:puma560\"\n{PLANT_PD}");
    let e = parse_scenario(&both, Path::new(".")).unwrap_err().to_string();
    assert!(e.contains("model") && e.contains("[plant]") && e.contains("both"), "{e}");
    let cases: &[(&str, &str, &[&str])] = &[
        ("inertia = 1.0\n", "", &["plant.inertia", "found none"]),
        ("damping = 1.0", "damping = 0.0", &["plant.damping", "> 0", "line 4"]),
        ("gain = 1.0", "gain = -2", &["plant.gain", "> 0"]),
        ("gain = 1.0", "gain = 1.0\ngear_ratio = 0", &["plant.gear_ratio", "non-zero"]),
        ("gain = 1.0", "gain = 1.0\nvoltage_limit = 0", &["plant.voltage_limit", "> 0"]),
        ("gain = 1.0", "gain = 1.0\nmass = 3", &["mass", "inertia"]),
    ];
    for (from, to, says) in cases {
        let text = PLANT_PD.replacen(from, to, 1);
        let e = parse_scenario(&text, Path::new(".")).err().unwrap_or_else(|| panic!("accepted:\n{text}")).to_string();
        for s in *says {
            assert!(e.contains(s), "{to:?}: {e} (expected {s:?})");
        }
    }
    let none = PLANT_PD.replace("[plant]\ninertia = 1.0\ndamping = 1.0\ngain = 1.0\n", "");
    let e = parse_scenario(&none, Path::new(".")).unwrap_err().to_string();
    assert!(e.contains("model") && e.contains("[plant]"), "{e}");
}

#[test]
fn the_shipped_kd_and_ki_sweeps_run() {
    // K_d sweep: ζ = (1 + K_d) / 20; ζ = 0.05 oscillates, ζ = 5 is sluggish (not at 1 rad by 1 s)
    let text = std::fs::read_to_string(scenarios().join("plant-kd-sweep.toml")).unwrap();
    let text = with_override(&text, "simulation.duration", 1.0).unwrap();
    let params = resolve_params(&["controller.kd".into()], &["0,13,99".into()], &text).unwrap();
    let results = run_sweep(&text, &scenarios(), &grid(&params), &|| {});
    let peaks: Vec<f64> = results
        .iter()
        .map(|r| {
            let (_, out, _) = r.outcome.as_ref().unwrap();
            out.trace.q[0].iter().cloned().fold(f64::NEG_INFINITY, f64::max)
        })
        .collect();
    // ζ = 0.05: overshoot exp(−π 0.05 / √(1 − 0.0025)) = 85.4 %
    assert!((peaks[0] - 1.854).abs() < 2e-3, "ζ = 0.05 peak {}", peaks[0]);
    assert!((peaks[1] - 1.046).abs() < 1e-3, "ζ = 0.7 peak {}", peaks[1]);
    // ζ = 5: the slow pole −ω (ζ − √(ζ² − 1)) = −1.0102 s⁻¹: about 1 − e^{−1} of the way at 1 s
    assert!(peaks[2] < 0.7, "ζ = 5 peak {}", peaks[2]);

    // K_i sweep: the PD error to the 10 N·m load is d / (K K_p) = 0.1 rad; K_i = 1000 (half
    // the Routh bound 2000) removes it; 3000 is past the bound and grows
    let text = std::fs::read_to_string(scenarios().join("plant-ki-sweep.toml")).unwrap();
    let text = with_override(&text, "simulation.duration", 4.0).unwrap();
    let params = resolve_params(&["controller.ki".into()], &["0,1000,3000".into()], &text).unwrap();
    let results = run_sweep(&text, &scenarios(), &grid(&params), &|| {});
    let errors: Vec<Vec<f64>> = results.iter().map(|r| r.outcome.as_ref().unwrap().1.trace.error[0].clone()).collect();
    let end = |e: &Vec<f64>| *e.last().unwrap();
    assert!((end(&errors[0]) - 0.1).abs() < 1e-6, "PD e_ss {}", end(&errors[0]));
    assert!(end(&errors[1]).abs() < 1e-3, "PID e_ss {}", end(&errors[1]));
    let amplitude = |e: &[f64]| e.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let n = errors[2].len();
    assert!(
        amplitude(&errors[2][3 * n / 4..]) > amplitude(&errors[2][n / 4..n / 2]),
        "K_i = 3000 (past the bound 2000) should grow"
    );
}
