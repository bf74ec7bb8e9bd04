//! `servolab playback`: the example program under PID, the JSON contract, bad programs.

mod common;

use common::{assert_bad_input, json_of, servolab, tmpdir, write};
use std::path::PathBuf;

fn program_example(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/programs").join(name).to_string_lossy().into_owned()
}

#[test]
fn the_example_pick_and_place_reaches_every_point() {
    let dir = tmpdir("playback-example");
    let out_dir = dir.join("out");
    let out =
        servolab(&["playback", &program_example("puma-pick-place.toml"), "--out", out_dir.to_str().unwrap(), "--json"]);
    let v = json_of(&out);
    let points = v.as_array().expect("a JSON list");
    assert!(points.len() >= 6, "a pick-and-place cycle has several points");
    for p in points {
        for key in ["name", "arrival", "joint_error", "tool_error", "peak_voltage", "reached"] {
            assert!(p.get(key).is_some(), "key {key} missing in {p}");
        }
        assert_eq!(p["reached"], true, "{p}");
        assert!(p["joint_error"].as_f64().unwrap() <= 3e-3, "the example's tolerance: {p}");
        assert!(p["arrival"].as_f64().unwrap() <= p["check_time"].as_f64().unwrap() + 1e-9, "{p}");
        // within the drives' 40 V
        assert!(p["peak_voltage"].as_f64().unwrap() <= 40.0 + 1e-9, "{p}");
    }
    for f in ["trace.csv", "playback.json", "report.html", "path_xy.svg", "path_xz.svg", "joint_joint1.svg"] {
        assert!(out_dir.join(f).is_file(), "{f} not written");
    }
    let html = std::fs::read_to_string(out_dir.join("report.html")).unwrap();
    assert!(html.contains("Tool path") && html.contains("x–z projection"));
}

#[test]
fn table_output_and_a_missed_point_exit_1() {
    let dir = tmpdir("playback-missed");
    // a P controller cannot hold the arm against gravity within 1e-6 rad
    let scenario = write(
        &dir,
        "p.toml",
        r#"model = "builtin:puma560"
[simulation]
duration = 1.0
[controller]
type = "pd"
[controller.tune]
omega = 20.0
[reference]
target = [0.0, 0.785, -3.14, 0.0, 0.785, 0.0]
[initial]
q = [0.0, 0.785, -3.14, 0.0, 0.785, 0.0]
"#,
    );
    let program = write(
        &dir,
        "prog.toml",
        r#"model = "builtin:puma560"
[motion]
tolerance = 1e-6
[[points]]
name = "a"
q = [0.0, 0.785, -3.14, 0.0, 0.785, 0.0]
[[points]]
name = "b"
q = [0.2, 0.7, -3.0, 0.0, 0.785, 0.0]
dwell = 0.2
"#,
    );
    let out = servolab(&["playback", &program, "--scenario", &scenario, "--out", dir.join("o").to_str().unwrap()]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("reached") && text.contains("\nb "), "{text}");
    assert_eq!(out.status.code(), Some(1), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stderr).contains("not reached"));
}

#[test]
fn bad_programs_are_refused_with_the_point_and_field() {
    let dir = tmpdir("playback-bad");
    let good = std::fs::read_to_string(program_example("puma-pick-place.toml")).unwrap();
    let first_q = good.lines().find(|l| l.starts_with("q = ")).unwrap().to_string();
    let cases: Vec<(&str, String, Vec<&str>)> = vec![
        ("unknown-joint.toml", good.replacen("\"joint6\"", "\"joint7\"", 1), vec!["joints[5]", "joint7", "joint6"]),
        (
            "count.toml",
            good.replacen(&first_q, "q = [0.0, 0.5]", 1),
            vec!["points[0]", ".q", "expected 6 joint positions", "found 2"],
        ),
        (
            "limits.toml",
            good.replacen(&first_q, "q = [0.0, 0.5, 9.5, 0.0, 0.0, 0.0]", 1),
            vec!["points[0]", ".q[2]", "joint3", "limits"],
        ),
        ("corrupt.toml", good[..good.len() / 2].to_string() + "\n[[points]\nq = ", vec!["corrupt.toml:"]),
        ("garbage.toml", "\u{0}\u{1}binary\u{7f}garbage [[[".to_string(), vec!["garbage.toml"]),
        ("empty.toml", String::new(), vec!["empty.toml", "model"]),
    ];
    for (name, text, needles) in cases {
        let p = write(&dir, name, &text);
        let out = servolab(&["playback", &p, "--out", dir.join("o").to_str().unwrap()]);
        let mut n = needles.clone();
        n.push(name);
        assert_bad_input(&out, &n);
    }
    let out = servolab(&["playback", dir.join("missing.toml").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn a_scenario_for_another_robot_is_refused() {
    let dir = tmpdir("playback-other-robot");
    let scenario = common::example("single-joint.toml");
    let out = servolab(&[
        "playback",
        &program_example("puma-pick-place.toml"),
        "--scenario",
        &scenario,
        "--out",
        dir.join("o").to_str().unwrap(),
    ]);
    assert_bad_input(&out, &["puma-pick-place.toml", "no frame 'link6'", "one-joint"]);
}
