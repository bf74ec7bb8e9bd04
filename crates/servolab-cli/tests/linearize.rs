//! `servolab linearize` and `servolab couple`: the JSON shapes outside checks rely on, the
//! files the study writes, and one test per kind of bad input (exit 2, one line).

mod common;

use common::{assert_bad_input, example, json_of, repo, servolab, tmpdir, write};

#[test]
fn linearize_json_has_the_contract_keys_and_shapes() {
    let v = json_of(&servolab(&["linearize", &example("puma-pid-step.toml"), "--json"]));
    for key in ["states", "A", "B", "eigenvalues", "independent_poles", "min_damping_ratio"] {
        assert!(v.get(key).is_some(), "missing {key}: {v}");
    }
    // PID on the Puma: q, q̇ and an integral per joint
    let states = v["states"].as_array().unwrap();
    assert_eq!(states.len(), 18);
    assert_eq!(states[0], "q[joint1]");
    assert_eq!(states[12], "z[joint1]");
    let a = v["A"].as_array().unwrap();
    assert_eq!(a.len(), 18);
    assert!(a.iter().all(|r| r.as_array().unwrap().len() == 18));
    // row-major: q̇ = q̇, so row 0 has its 1 in column 6
    assert_eq!(a[0][6], 1.0);
    let b = v["B"].as_array().unwrap();
    assert!(b.len() == 18 && b.iter().all(|r| r.as_array().unwrap().len() == 6));
    assert_eq!(v["eigenvalues"].as_array().unwrap().len(), 18);
    // three designed poles per joint, each [re, im]
    let p = v["independent_poles"].as_array().unwrap();
    assert_eq!(p.len(), 18);
    assert!(p.iter().all(|z| z.as_array().unwrap().len() == 2));
    let zeta = v["min_damping_ratio"].as_f64().unwrap();
    assert!(zeta > 0.0 && zeta <= 1.0, "{zeta}");
}

#[test]
fn linearize_at_a_pose_and_as_a_table() {
    let out = servolab(&["linearize", &example("puma-pd-step.toml"), "--at", "0,0.5,-2,0,0.5,0"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("designed pole") && text.contains("worst damping ratio"), "{text}");
    let v = json_of(&servolab(&["linearize", &example("puma-pd-step.toml"), "--at", "0,0.5,-2,0,0.5,0", "--json"]));
    assert_eq!(v["at"][1], 0.5);
    assert_eq!(v["states"].as_array().unwrap().len(), 12);
}

#[test]
fn linearize_bad_inputs() {
    let s = example("puma-pd-step.toml");
    assert_bad_input(&servolab(&["linearize", &s, "--at", "0,0.5"]), &["--at", "expected 6 numbers"]);
    assert_bad_input(&servolab(&["linearize", &s, "--at", "0,0.5,-2,0,0.5,nan"]), &["--at", "nan"]);
    assert_bad_input(&servolab(&["linearize", &s, "--at", "0,0.5,-2,0,0.5,inf"]), &["--at"]);
    // a model-based controller is not linearized: the error names controller.type
    let dir = tmpdir("linearize-ct");
    let text = std::fs::read_to_string(&s)
        .unwrap()
        .replace("type = \"pd\"", "type = \"computed-torque\"")
        .replace("derivative = \"measurement\"", "");
    let ct = write(&dir, "ct.toml", &text);
    assert_bad_input(&servolab(&["linearize", &ct]), &["controller.type", "computed-torque"]);
    assert_bad_input(&servolab(&["linearize", "/nonexistent/x.toml"]), &["x.toml"]);
}

#[test]
fn couple_json_files_and_plots() {
    let dir = tmpdir("couple");
    let out_dir = dir.join("out");
    let v = json_of(&servolab(&[
        "couple",
        &repo("examples/urdf/ur5_robot.urdf"),
        "--drives",
        &repo("examples/drives/ur5-drives.toml"),
        "--omega",
        "20",
        "--zeta",
        "0.7",
        "--samples",
        "10",
        "--gear-ratios",
        "1,10,100,400",
        "--out",
        &out_dir.to_string_lossy(),
        "--json",
    ]));
    for key in ["min_damping_ratio", "max_pole_shift", "max_relative_pole_shift"] {
        let s = &v[key];
        let (lo, mid, hi) = (s["min"].as_f64().unwrap(), s["median"].as_f64().unwrap(), s["max"].as_f64().unwrap());
        assert!(lo <= mid && mid <= hi, "{key}: {s}");
    }
    let sweep = v["gear_sweep"].as_array().unwrap();
    assert_eq!(sweep.len(), 4);
    assert_eq!(v["least_damped"].as_array().unwrap().len(), 5);
    for f in ["couple.json", "report.html", "poles.png", "poles.svg", "damping_vs_gear.png", "shift_vs_gear.png"] {
        assert!(out_dir.join(f).is_file(), "{f} not written");
    }
}

#[test]
fn couple_bad_inputs() {
    let puma = "builtin:puma560";
    assert_bad_input(&servolab(&["couple", puma, "--omega", "-1"]), &["--omega", "> 0"]);
    assert_bad_input(&servolab(&["couple", puma, "--omega", "20", "--zeta", "nan"]), &["--zeta"]);
    assert_bad_input(
        &servolab(&["couple", puma, "--omega", "20", "--controller", "lqr-ish"]),
        &["--controller", "lqr-ish"],
    );
    assert_bad_input(&servolab(&["couple", puma, "--omega", "20", "--samples", "0"]), &["--samples"]);
    assert_bad_input(&servolab(&["couple", puma, "--omega", "20", "--gear-ratios", "1,0"]), &["--gear-ratios"]);
    assert_bad_input(&servolab(&["couple", puma, "--omega", "20", "--at", "1,2"]), &["--at", "expected 6"]);
    assert_bad_input(&servolab(&["couple", puma]), &["--omega"]);
}
