//! `servolab ik`: negative numbers in both flag spellings, and the diagnosis of a target it
//! refuses (exit 1): the distance beyond the reach, or the joint whose limit blocks it.

mod common;

use common::{json_of, repo, servolab, tmpdir, write};
use serde_json::Value;
use std::process::Output;

/// A refused target: exit 1, the JSON on stdout (when `--json`), the one-line error.
fn refused(out: &Output) -> String {
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(1), "expected exit 1 (not reached), got {:?}: {err}", out.status.code());
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(err.lines().count(), 1, "one error line: {err}");
    assert!(err.starts_with("error: target not reached: "), "{err}");
    err
}

/// Two 1 m links in the x–y plane, joint 2 limited to [0.5, 2.5] rad: the tool reaches
/// radii √(2 + 2 cos q2) from 0.632 m to 1.937 m around the base.
const PLANAR: &str = r#"
name = "planar-limited"
convention = "standard"

[[links]]
name = "upper"
a = 1.0
alpha = 0.0
d = 0.0
theta = 0.0
qlim = [-2.0, 2.0]

[[links]]
name = "fore"
a = 1.0
alpha = 0.0
d = 0.0
theta = 0.0
qlim = [0.5, 2.5]
"#;

#[test]
fn negative_numbers_parse_in_both_spellings() {
    let urdf = repo("examples/urdf/ur5_robot.urdf");
    let seed = "-0.1,-1.2,1.0,-0.5,-1.5,0.0";
    for args in [
        vec!["ik", &urdf, "--target=-0.3,0.1,0.5", "--seed=-0.1,-1.2,1.0,-0.5,-1.5,0.0", "--json"],
        vec!["ik", &urdf, "--target", "-0.3,0.1,0.5", "--seed", seed, "--json"],
        vec!["ik", &urdf, "--target", "-0.3,-0.1,0.5,-0.2,0.1,-3.0", "--json"],
    ] {
        let v = json_of(&servolab(&args));
        assert_eq!(v["reached"], true, "{args:?}");
        assert!(v["position_error"].as_f64().unwrap() <= 1e-9 && v["orientation_error"].as_f64().unwrap() <= 1e-9);
        assert!(v.get("diagnosis").is_none(), "a reached target has no diagnosis: {v}");
        for key in ["q", "reached", "position_error", "orientation_error", "iterations"] {
            assert!(v.get(key).is_some(), "key {key} missing: {v}");
        }
    }
}

#[test]
fn an_out_of_reach_target_prints_its_distance() {
    // the UR5 stays within 0.950 m of its shoulder-pan axis point (0, 0, 0.089): (5, 0, 0)
    // lies 5.001 m from it, 4.051 m beyond
    let urdf = repo("examples/urdf/ur5_robot.urdf");
    let out = servolab(&["ik", &urdf, "--target", "5,0,0"]);
    let err = refused(&out);
    assert!(err.contains("the target is 4.051 m beyond the reach of frame 'tool0'"), "{err}");
    assert!(err.contains("'shoulder_pan_joint'") && err.contains("(0.000, 0.000, 0.089)"), "{err}");
    assert!(String::from_utf8_lossy(&out.stdout).contains("NOT reached"));

    let out = servolab(&["ik", &urdf, "--target", "5,0,0", "--json"]);
    let err = refused(&out);
    let v: Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    assert_eq!(v["reached"], false);
    let diagnosis = v["diagnosis"].as_str().unwrap();
    assert!(diagnosis.starts_with("the target is 4.051 m beyond the reach"), "{diagnosis}");
    assert!(err.contains(diagnosis), "the error line is the diagnosis: {err}");

    // the planar arm: 2.5 m is 0.5 m beyond its 2 m
    let dir = tmpdir("ik-reach");
    let model = write(&dir, "planar.toml", PLANAR);
    let err = refused(&servolab(&["ik", &model, "--target", "2.5,0,0"]));
    assert!(err.contains("0.500 m beyond the reach") && err.contains("within 2.000 m"), "{err}");
}

#[test]
fn a_limit_blocked_target_names_the_joint() {
    // r = 1.99 m needs |q2| = acos((1.99² − 2) / 2) = 0.200 rad, below joint 2's 0.5
    let dir = tmpdir("ik-limits");
    let model = write(&dir, "planar.toml", PLANAR);
    let out = servolab(&["ik", &model, "--target", "1.99,0,0", "--json"]);
    let err = refused(&out);
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["reached"], false);
    assert_eq!(
        v["diagnosis"],
        "reachable only outside the joint limits: joint 'joint2' would need 0.200 rad, beyond its lower limit 0.500 rad"
    );
    assert!(err.contains("joint 'joint2' would need 0.200 rad"), "{err}");

    // Puma 560: the wrist centre of q = (0, 0, 1.6, 0, 0, 0) (its forward kinematics to
    // 1e-6 m), folded closer to the shoulder than joint 3's range [−225°, 45°] allows
    // (servolab/tests/ik.rs, PumaElbow, proves it unreachable)
    let out = servolab(&["ik", "builtin:puma560", "--target=-0.000409,-0.150050,0.679513", "--json"]);
    refused(&out);
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let d = v["diagnosis"].as_str().unwrap();
    assert!(
        d.starts_with("reachable only outside the joint limits: ") && d.contains("joint 'joint3' would need"),
        "{d}"
    );
}
