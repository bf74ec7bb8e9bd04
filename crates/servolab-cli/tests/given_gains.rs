//! Issue 14 on the command line: `tune` analyses given gains, exact step metrics by default,
//! no warning at tune's own suggested limit; `run` reads the commanded step's overshoot and
//! each joint's status; `sweep` says a shared warning once.

mod common;
use common::{assert_bad_input, example, json_of, servolab, tmpdir};

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("expected a number, found {v}"))
}

#[test]
fn tune_analyses_given_gains_past_the_routh_bound() {
    // J = B = K = 1, K_p = 100, K_d = 19: the Routh bound (B + K K_d) K_p / J = 20 · 100 = 2000
    let out = servolab(&[
        "tune",
        "--inertia",
        "1",
        "--damping",
        "1",
        "--gain",
        "1",
        "--kp",
        "100",
        "--kd",
        "19",
        "--ki",
        "5000",
        "--json",
    ]);
    let v = json_of(&out);
    assert_eq!(f(&v["ki_max"]), 2000.0);
    assert_eq!(v["stable"], true);
    assert_eq!(v["pid"]["stable"], false);
    assert_eq!(v["given"], true);
    assert!(v["pid"]["poles"].as_array().unwrap().iter().any(|p| f(&p[0]) > 0.0), "a right-half-plane pole");
    assert!(v["pid"]["step"].is_null(), "no step metrics for the unstable loop");
    assert_eq!(f(&v["kp"]), 100.0);
    assert_eq!(f(&v["kd"]), 19.0);
    // Ω = s² + 20 s + 100 = (s + 10)²: ω_n = 10, ζ = 1
    assert!((f(&v["omega"]) - 10.0).abs() < 1e-12 && (f(&v["zeta"]) - 1.0).abs() < 1e-12);
    let w = v["warnings"].as_array().unwrap();
    assert!(
        w.iter().any(|w| w["limit"] == "stability" && w["message"].as_str().unwrap().contains("Routh–Hurwitz bound")),
        "{w:?}"
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("Routh–Hurwitz bound"));
    // the text names it too, and prints no step metrics for the PID
    let text = servolab(&[
        "tune",
        "--inertia",
        "1",
        "--damping",
        "1",
        "--gain",
        "1",
        "--kp",
        "100",
        "--kd",
        "19",
        "--ki",
        "5000",
    ]);
    assert!(text.status.success());
    let t = String::from_utf8_lossy(&text.stdout);
    assert!(t.contains("UNSTABLE") && t.contains("no step metrics") && t.contains("warning: stability"), "{t}");
}

#[test]
fn given_gains_and_a_design_do_not_mix() {
    let plant = ["tune", "--inertia", "1", "--damping", "1", "--gain", "1"];
    let with = |extra: &[&str]| servolab(&[&plant[..], extra].concat());
    assert_bad_input(&with(&["--kp", "100", "--kd", "19", "--omega", "10"]), &["--kp", "not both"]);
    assert_bad_input(&with(&["--kp", "100"]), &["--kp", "--kd"]);
    assert_bad_input(&with(&["--kd", "19"]), &["--kd", "--kp"]);
    assert_bad_input(&with(&[]), &["--omega"]);
    assert_bad_input(&with(&["--kp", "nan", "--kd", "1"]), &["--kp"]);
}

/// 10–90 % rise time of the second-order step 1 − e^{−ζωt}(cos ω_d t + ζ/√(1−ζ²) sin ω_d t).
fn exact_rise(zeta: f64, w: f64) -> f64 {
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let y =
        |t: f64| 1.0 - (-zeta * w * t).exp() * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin());
    let cross = |level: f64| {
        let (mut lo, mut hi) = (0.0, std::f64::consts::PI / wd);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if y(mid) < level {
                lo = mid
            } else {
                hi = mid
            }
        }
        lo
    };
    cross(0.9) - cross(0.1)
}

#[test]
fn tune_reads_exact_step_metrics_by_default() {
    // ζ = 0.7, ω = 35 on J = 1, B = 0, K = 1: the PD closed loop is ω²/(s² + 2ζω s + ω²)
    let args = ["tune", "--inertia", "1", "--gain", "1", "--omega", "35", "--zeta", "0.7", "--json"];
    let v = json_of(&servolab(&args));
    assert_eq!(v["rule"], "exact");
    let want = exact_rise(0.7, 35.0); // 0.0607 s
    let got = f(&v["step"]["rise_time"]);
    assert!((got - want).abs() < 1e-6, "exact rise {got} vs {want}");
    // python-control's sampled rule reads it on its grid: 0.0598 s, 1.5 % short
    let v = json_of(&servolab(&[&args[..], &["--rule", "python-control"]].concat()));
    assert_eq!(v["rule"], "python-control");
    let sampled = f(&v["step"]["rise_time"]);
    assert!((sampled - 0.0598).abs() < 5e-5 && (sampled - want).abs() > 5e-4, "{sampled}");
    let help = String::from_utf8_lossy(&servolab(&["tune", "--help"]).stdout).to_string();
    assert!(help.contains("exact") && help.contains("python-control"), "{help}");
}

#[test]
fn tune_does_not_warn_at_its_own_suggested_omega() {
    let out = servolab(&["tune", "builtin:puma560", "--joint", "2", "--omega", "40"]);
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    let w = text
        .split("lower ω to ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .unwrap_or_else(|| panic!("a suggested ω: {text}"));
    let out = servolab(&["tune", "builtin:puma560", "--joint", "2", "--omega", w]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(!text.contains("voltage: PD"), "a PD voltage warning at ω = {w}, tune's own suggestion:\n{text}");
}

#[test]
fn run_reads_the_commanded_steps_overshoot_and_status() {
    // 100 exp(−πζ/√(1 − ζ²)) at ζ = 0.7: 4.599 %; the load at 0.5 s no longer moves it
    let dir = tmpdir("honest-run");
    let out = servolab(&["run", &example("single-joint.toml"), "--out", dir.to_str().unwrap(), "--json"]);
    let v = json_of(&out);
    let j = &v["joints"][0];
    assert!((f(&j["overshoot"]) - 4.599).abs() < 0.05, "{j}");
    assert_eq!(j["status"], "settled");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["runs"][0]["joints"][0]["status"], "settled");
    let out = servolab(&["run", &example("single-joint.toml"), "--out", dir.to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&out.stdout).contains("settled"));
}

#[test]
fn a_sweep_says_a_shared_warning_once() {
    // a 1 rad step on single-joint's PD (ω = 30) asks K_p N Δq ≈ 670 V of a 40 V drive in
    // every variant: one line, "all 2 variants", not one per variant
    let dir = tmpdir("grouped-warnings");
    let scenario = dir.join("big-step.toml");
    let text = std::fs::read_to_string(example("single-joint.toml"))
        .unwrap()
        .replace("model = \"one-joint.toml\"", &format!("model = {:?}", example("one-joint.toml")))
        .replace("target = 0.05 ", "target = 1.0 ");
    std::fs::write(&scenario, text).unwrap();
    let out = servolab(&[
        "sweep",
        scenario.to_str().unwrap(),
        "--param",
        "simulation.duration",
        "--values",
        "0.2,0.3",
        "--out",
        dir.join("out").to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    let lines: Vec<&str> = err.lines().filter(|l| l.contains("voltage: PD")).collect();
    assert_eq!(lines.len(), 1, "{err}");
    assert!(lines[0].contains("(all 2 variants)"), "{err}");
    assert!(!err.contains("PID"), "a PD sweep says no PID warning: {err}");
}

#[test]
fn joints_shows_the_voltage_that_holds_gravity() {
    // r·|g|max/K per joint; the Puma's joint 2 at its 107.8:1 gearbox needs ~3.9 V, N times
    // that (~424 V) in direct drive, against its 40 V drive
    let v = json_of(&servolab(&["joints", "builtin:puma560", "--json"]));
    let j = &v["joints"][1];
    let (g, n, k) = (f(&j["gravity_max"]), f(&j["gear_ratio"]), f(&j["k"]));
    let hold = f(&j["holding_voltage"]);
    assert!((hold - g / n / k).abs() < 1e-12 * hold, "{j}");
    assert!(hold < 40.0 && (hold * n - 424.0).abs() < 5.0, "{hold} V, direct drive {} V", hold * n);
    let text = String::from_utf8_lossy(&servolab(&["joints", "builtin:puma560"]).stdout).to_string();
    assert!(text.contains("hold [V]"), "{text}");
}
