//! `servolab tune … --lqr QPOS,QVEL,R` and `controller.type = "lqr"` through `run` and
//! `compare`: the JSON shapes, the closed form of the second-order plant's LQR (k_θ = √(q_θ/r),
//! k_θ̇ = (√(B² + 2JK k_θ + K² q_θ̇/r) − B)/K, docs/theory.md §8), and the refusals.

mod common;
use common::{assert_bad_input, json_of, servolab, tmpdir, write};
use std::path::PathBuf;

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

#[test]
fn tune_lqr_prints_the_gains_and_poles_of_the_closed_form() {
    // J = 2e-3, B = 1e-2, K = 0.5; Q = diag(400, 3), R = 0.01
    let (j, b, k, qp, qv, r): (f64, f64, f64, f64, f64, f64) = (2e-3, 1e-2, 0.5, 400.0, 3.0, 0.01);
    let out =
        servolab(&["tune", "--inertia", "2e-3", "--damping", "1e-2", "--gain", "0.5", "--lqr", "400,3,0.01", "--json"]);
    let v = json_of(&out);
    let k_pos: f64 = (qp / r).sqrt();
    let k_vel = ((b * b + 2.0 * j * k * k_pos + k * k * qv / r) - 0.0f64).sqrt() / k - b / k;
    let got = v["lqr"]["k"].as_array().unwrap();
    assert!((f(&got[0]) - k_pos).abs() < 1e-9 * k_pos && (f(&got[1]) - k_vel).abs() < 1e-9 * k_vel, "{}", v["lqr"]);
    // poles: roots of J s² + (B + K k_θ̇) s + K k_θ, as [re, im]
    let poles = v["lqr"]["poles"].as_array().unwrap();
    assert_eq!(poles.len(), 2);
    let (s1, s2) = (&poles[0], &poles[1]);
    let sum = f(&s1[0]) + f(&s2[0]);
    assert!((sum + (b + k * k_vel) / j).abs() < 1e-9 * (b + k * k_vel) / j, "{poles:?}");
    // without --omega the PD analysis is the LQR's loop: K_p = k_θ, K_d = k_θ̇
    assert!((f(&v["kp"]) - k_pos).abs() < 1e-9 * k_pos && (f(&v["kd"]) - k_vel).abs() < 1e-9 * k_vel);
    // with --omega the PD design is its own and lqr sits beside it; the text says both
    let v2 = json_of(&servolab(&[
        "tune",
        "--inertia",
        "2e-3",
        "--damping",
        "1e-2",
        "--gain",
        "0.5",
        "--omega",
        "40",
        "--lqr",
        "400,3,0.01",
        "--json",
    ]));
    assert_eq!(v2["lqr"]["k"], v["lqr"]["k"]);
    assert!((f(&v2["kp"]) - 1600.0 * j / k).abs() < 1e-12);
    let text = servolab(&["tune", "--inertia", "2e-3", "--damping", "1e-2", "--gain", "0.5", "--lqr", "400,3,0.01"]);
    let text = String::from_utf8(text.stdout).unwrap();
    assert!(text.contains("LQR on the motor-side states") && text.contains("k_θ = 2.000000e2 V/rad"), "{text}");
    // no --lqr, no lqr key
    assert!(json_of(&servolab(&["tune", "--inertia", "1", "--gain", "1", "--omega", "2", "--json"]))
        .get("lqr")
        .is_none());
}

#[test]
fn bad_lqr_weights_name_the_flag() {
    for (arg, word) in [
        ("1,2", "three weights"),
        ("1,2,3,4", "three weights"),
        ("-1,0,1", "q_pos > 0"),
        ("1,-1,1", "q_vel ≥ 0"),
        ("1,0,0", "r > 0"),
        ("nan,0,1", "number"),
        ("1,inf,1", "number"),
        ("x", "number"),
    ] {
        let out = servolab(&["tune", "--inertia", "1", "--gain", "1", "--lqr", arg, "--json"]);
        assert_bad_input(&out, &["--lqr", word]);
    }
    // a model joint too
    assert_bad_input(&servolab(&["tune", "builtin:puma560", "--joint", "2", "--lqr", "0,1,1"]), &["--lqr"]);
}

fn tracking() -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/tracking.toml").to_string_lossy().into_owned()
}

#[test]
fn compare_runs_lqr_beside_pid_and_computed_torque() {
    let dir = tmpdir("lqr-compare");
    let out = servolab(&[
        "compare",
        &tracking(),
        "--controllers",
        "pid,lqr,computed-torque",
        "--speeds",
        "1",
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let v = json_of(&out);
    let list = v.as_array().unwrap();
    let names: Vec<&str> = list.iter().map(|o| o["controller"].as_str().unwrap()).collect();
    assert_eq!(names, ["pid", "lqr", "computed-torque"]);
    let get = |c: &str, k: &str| f(&list.iter().find(|o| o["controller"] == c).unwrap()[k]);
    for c in names {
        assert_eq!(list.iter().find(|o| o["controller"] == c).unwrap()["completed"], true);
        assert!(get(c, "peak_voltage") < 40.0);
    }
    // no integral action: LQR holds gravity with a steady error that PID's integral removes
    assert!(get("lqr", "final_error") > 10.0 * get("pid", "final_error"));
    assert!(get("computed-torque", "max_error") < get("lqr", "max_error") / 100.0);
}

#[test]
fn run_lqr_writes_its_gains_in_the_summary() {
    let dir = tmpdir("lqr-run");
    let scenario = write(
        &dir,
        "lqr.toml",
        "model = \"builtin:puma560\"\n[simulation]\nduration = 0.5\n[reference]\ntarget = [0.03, 0.02, -0.04, 0.05, 0.0, \
         -0.05]\n[controller]\ntype = \"lqr\"\n[controller.lqr]\nmax_error = 0.01\n",
    );
    let out_dir = dir.join("out");
    let out = servolab(&["run", &scenario, "--out", out_dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("summary.json")).unwrap()).unwrap();
    let joints = summary["runs"][0]["joints"].as_array().unwrap();
    assert_eq!(joints.len(), 6);
    for j in joints {
        assert_eq!(j["controller"], "lqr");
        assert_eq!(j["lqr"]["k"][0], j["kp"]);
        assert_eq!(j["lqr"]["k"][1], j["kd"]);
        assert!(j["lqr"]["poles"].as_array().unwrap().iter().all(|p| f(&p[0]) < 0.0));
    }
    // a bad key: one line, exit 2
    let bad =
        write(&dir, "bad.toml", &std::fs::read_to_string(&scenario).unwrap().replace("max_error = 0.01", "q = [1.0]"));
    assert_bad_input(
        &servolab(&["run", &bad, "--out", out_dir.to_str().unwrap()]),
        &["bad.toml:9: controller.lqr.q", "list of 1"],
    );
}
