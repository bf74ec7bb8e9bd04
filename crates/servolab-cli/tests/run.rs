//! `servolab run`: the outputs a user (and pandas) reads, bad scenarios, unwritable output,
//! and a diverging run (exit 1, the trace up to the failure kept).

mod common;
use common::{assert_bad_input, example, servolab, tmpdir};

use serde_json::Value;

#[test]
fn run_writes_trace_summary_plots_and_report() {
    let dir = tmpdir("ok");
    let out = servolab(&["run", &example("single-joint.toml"), "--out", dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("e_ss pred") && stdout.contains("joint1"), "{stdout}");
    let csv = std::fs::read_to_string(dir.join("trace.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        header[..8],
        [
            "time",
            "q_joint1",
            "qd_joint1",
            "ref_joint1",
            "error_joint1",
            "voltage_joint1",
            "current_joint1",
            "torque_joint1"
        ]
    );
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|x| x.parse().unwrap()).collect()).collect();
    assert!(rows.len() > 100 && rows.iter().all(|r| r.len() == header.len()));
    // error = ref − q in every row
    assert!(rows.iter().all(|r| (r[4] - (r[3] - r[1])).abs() < 1e-12));
    let summary: Value = serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let j = &summary["runs"][0]["joints"][0];
    for key in [
        "controller",
        "kp",
        "kd",
        "ki",
        "ess_predicted",
        "ess_simulated",
        "overshoot",
        "rise_time",
        "settling_time",
        "peak_voltage",
        "saturated_fraction",
    ] {
        assert!(j.get(key).is_some(), "summary.json lacks {key}");
    }
    // the linear prediction holds on this single joint (constant J, no coupling, no friction)
    let (p, s) = (j["ess_predicted"].as_f64().unwrap(), j["ess_simulated"].as_f64().unwrap());
    assert!((p - s).abs() <= 0.01 * p.abs(), "{p} vs {s}");
    for f in ["report.html", "step_joint1.svg", "step_joint1.png", "voltage_joint1.svg", "error_joint1.png"] {
        assert!(dir.join(f).is_file(), "missing {f}");
    }
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(!html.contains("https://") && !html.contains("<script src"));
    // no temporary files left behind
    assert!(std::fs::read_dir(&dir).unwrap().all(|e| !e.unwrap().file_name().to_string_lossy().contains(".tmp")));
}

#[test]
fn bad_scenarios_are_one_line_and_exit_2() {
    let dir = tmpdir("bad");
    let w = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_string_lossy().into_owned()
    };
    let base = "model = \"builtin:puma560\"\n[simulation]\nduration = 1.0\n[controller.tune]\nomega = 40.0\n[reference]\ntarget = [0.0, 0.1, -0.1, 0.0, 0.0, 0.0]\n";
    assert_bad_input(
        &servolab(&["run", &w("unknown.toml", &format!("{base}[simulation.extra]\nfoo = 1\n"))]),
        &["unknown.toml"],
    );
    assert_bad_input(
        &servolab(&["run", &w("typo.toml", &base.replace("duration", "duraton"))]),
        &["duraton", "typo.toml"],
    );
    assert_bad_input(
        &servolab(&["run", &w("dt.toml", &base.replace("duration = 1.0", "duration = 1.0\ndt = -1e-3"))]),
        &["dt"],
    );
    assert_bad_input(
        &servolab(&["run", &w("len.toml", &base.replace("0.0, 0.1, -0.1, 0.0, 0.0, 0.0", "0.1, 0.2"))]),
        &["target", "6"],
    );
    assert_bad_input(
        &servolab(&["run", &w("nomodel.toml", &base.replace("builtin:puma560", "nowhere.urdf"))]),
        &["nowhere.urdf"],
    );
    assert_bad_input(&servolab(&["run", &w("garbage.toml", "\u{0}\u{1}binary\u{ff}")]), &["garbage.toml"]);
    assert_bad_input(&servolab(&["run", &dir.join("absent.toml").to_string_lossy()]), &["absent.toml"]);
    // an output directory that cannot be created (a regular file is in the way)
    let blocker = w("file", "x");
    let out = servolab(&["run", &example("single-joint.toml"), "--out", &format!("{blocker}/sub")]);
    assert_bad_input(&out, &["cannot create"]);
}

#[test]
fn a_diverging_run_exits_1_and_keeps_the_trace_up_to_the_failure() {
    let dir = tmpdir("diverge");
    // one joint about the vertical, a motor without a voltage limit, K_i far above the Routh bound
    std::fs::write(
        dir.join("one.toml"),
        "convention = \"standard\"\n[[links]]\na = 0.5\nalpha = 0.0\nd = 0.0\ntheta = 0.0\nmass = 2.0\ncom = [-0.25, 0.0, 0.0]\ninertia = [0.01, 0.05, 0.05]\n[links.drive]\nrotor_inertia = 2e-4\nviscous_friction = 8e-4\ngear_ratio = 50.0\ntorque_constant = 0.2\nresistance = 2.0\n",
    )
    .unwrap();
    let scenario = dir.join("unstable.toml");
    std::fs::write(
        &scenario,
        "model = \"one.toml\"\n[simulation]\nduration = 30.0\n[controller]\ntype = \"pid\"\nanti_windup = \"none\"\nkp = 1.0\nkd = 0.01\nki = 500.0\n[reference]\ntarget = 0.1\n",
    )
    .unwrap();
    let out_dir = dir.join("out");
    let out = servolab(&["run", &scenario.to_string_lossy(), "--out", out_dir.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("diverged") && err.contains("joint 1"), "{err}");
    let csv = std::fs::read_to_string(out_dir.join("trace.csv")).unwrap();
    assert!(csv.lines().count() > 10);
    let summary: Value = serde_json::from_str(&std::fs::read_to_string(out_dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["runs"][0]["completed"], false);
    assert!(summary["runs"][0]["failure"]["time"].as_f64().unwrap() > 0.0);
}

/// Two joints about the vertical; the second moves a link without an `<inertial>` (a
/// massless tip, as CAD exports write tool links) and has no drive: D(q) is singular.
const MASSLESS_TIP: &str = r#"<?xml version="1.0"?>
<robot name="massless-tip">
  <link name="base"/>
  <link name="upper">
    <inertial><origin xyz="0.25 0 0"/><mass value="2.0"/>
      <inertia ixx="0.01" iyy="0.05" izz="0.05" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="tip"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <joint name="wrist" type="revolute">
    <parent link="upper"/><child link="tip"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
</robot>
"#;

#[test]
fn a_singular_mass_matrix_exits_1_naming_the_joint_with_the_outputs_written() {
    let dir = tmpdir("singular");
    std::fs::write(dir.join("tip.urdf"), MASSLESS_TIP).unwrap();
    let scenario = dir.join("tip.toml");
    std::fs::write(
        &scenario,
        "model = \"tip.urdf\"\n[simulation]\nduration = 1.0\n[controller]\ntype = \"pd\"\nkp = 100.0\nkd = 5.0\n\
         [reference]\ntarget = [0.05, 0.1]\n",
    )
    .unwrap();
    let out_dir = dir.join("out");
    let out = servolab(&["run", &scenario.to_string_lossy(), "--out", out_dir.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(
        err.contains(
            "at t = 0.000000 s, joint 2, acceleration: not finite — the mass matrix is singular (the links this joint \
             moves have no mass or inertia)"
        ),
        "{err}"
    );
    let summary: Value = serde_json::from_str(&std::fs::read_to_string(out_dir.join("summary.json")).unwrap()).unwrap();
    let f = &summary["runs"][0]["failure"];
    assert_eq!(
        (f["joint"].as_u64(), f["quantity"].as_str(), f["time"].as_f64()),
        (Some(1), Some("acceleration"), Some(0.0))
    );
    // the initial sample, once
    let csv = std::fs::read_to_string(out_dir.join("trace.csv")).unwrap();
    assert_eq!(csv.lines().count(), 2, "{csv}");
    for f in ["report.html", "step_wrist.svg", "step_wrist.png", "error_shoulder.svg"] {
        assert!(out_dir.join(f).is_file(), "{f} missing");
    }
}
