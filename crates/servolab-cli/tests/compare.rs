//! `servolab compare`: the JSON list (one object per controller at speed 1, the metric keys),
//! the claims of examples/tracking.toml (model-based control tracks far better than PID at
//! its speed, nothing saturates there, everything at 4×), the files written, a run that
//! diverges beside others that finish (exit 0; exit 1 when every run fails), and bad input —
//! an unknown controller, given gains, a bad speed — as one line with exit 2; and Ctrl-C:
//! the finished runs written, the others marked, exit 130.

mod common;
use common::{assert_bad_input, json_of, servolab, tmpdir, torque_joint, write};

use serde_json::Value;
use std::path::PathBuf;

/// examples/tracking.toml.
fn tracking() -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/tracking.toml").to_string_lossy().into_owned()
}

/// The keys every metrics object has.
const KEYS: [&str; 18] = [
    "controller",
    "rms_error",
    "max_error",
    "rms_error_joint",
    "max_error_joint",
    "rms_tool_error",
    "max_tool_error",
    "final_error",
    "peak_voltage",
    "peak_voltage_joint",
    "energy",
    "saturated_fraction",
    "saturated_time",
    "completed",
    "speed",
    "move_duration",
    "failure",
    "error",
];

fn f(v: &Value, key: &str) -> f64 {
    v[key].as_f64().unwrap_or_else(|| panic!("{key} is not a number in {v}"))
}

/// The object of `controller` in a list.
fn of<'a>(list: &'a [Value], controller: &str) -> &'a Value {
    list.iter().find(|o| o["controller"] == controller).unwrap_or_else(|| panic!("no {controller}"))
}

#[test]
fn tracking_example_json_report_and_sweep() {
    let dir = tmpdir("compare-tracking");
    let out = servolab(&["compare", &tracking(), "--json", "--speeds", "1,4", "--out", dir.to_str().unwrap()]);
    let v = json_of(&out);
    let list = v.as_array().expect("a JSON list");
    let names: Vec<&str> = list.iter().map(|o| o["controller"].as_str().unwrap()).collect();
    assert_eq!(names, ["pid", "pd-gravity", "feedforward", "computed-torque"]);
    for o in list {
        for k in KEYS {
            assert!(o.get(k).is_some(), "{k} missing in {o}");
        }
        assert_eq!(o["speed"], 1.0);
        assert_eq!(o["completed"], true);
        assert_eq!(o["max_error_joint"].as_array().unwrap().len(), 6);
        // the example's claim: nothing saturates at speed 1 (the drives give 40 V)
        assert_eq!(f(o, "saturated_fraction"), 0.0, "{o}");
        assert!(f(o, "peak_voltage") < 40.0 && f(o, "energy") > 0.0, "{o}");
        assert!(f(o, "rms_error") <= f(o, "max_error") && f(o, "final_error") <= f(o, "max_error"));
        assert!(f(o, "rms_tool_error") <= f(o, "max_tool_error"));
    }
    // model-based control tracks the fast move far better than independent PID (joint errors in rad)
    let pid = f(of(list, "pid"), "max_error");
    for c in ["feedforward", "computed-torque"] {
        let e = f(of(list, c), "max_error");
        assert!(e < pid / 10.0, "{c}: max error {e} rad, PID's {pid} rad");
        assert!(f(of(list, c), "max_tool_error") < f(of(list, "pid"), "max_tool_error") / 10.0);
    }
    assert!(pid > 1e-3 && pid < 0.1, "PID lags by millirad–centirad on this move: {pid}");

    // the files
    for file in [
        "compare.json",
        "report.html",
        "error_joint2.svg",
        "error_joint2.png",
        "voltage_joint2.svg",
        "speed_max_error.svg",
        "speed_peak_voltage.png",
        "trace_pid.csv",
        "trace_computed-torque.csv",
    ] {
        let p = dir.join(file);
        assert!(p.is_file() && std::fs::metadata(&p).unwrap().len() > 0, "{file} missing");
    }
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    for needle in ["Comparison at speed 1", "Speed sweep", "computed-torque", "first reaches the limit", "logarithmic"]
    {
        assert!(html.contains(needle), "report.html lacks {needle:?}");
    }
    let c: Value = serde_json::from_slice(&std::fs::read(dir.join("compare.json")).unwrap()).unwrap();
    assert_eq!(c["controllers"].as_array().unwrap().len(), 4);
    assert_eq!(c["controllers"][0]["max_error"], list[0]["max_error"]);
    assert_eq!(c["controllers"][0]["run"]["joints"].as_array().unwrap().len(), 6);
    let speeds = c["speeds"].as_array().unwrap();
    assert_eq!(speeds.len(), 8, "speeds 1 and 4 × 4 controllers");
    // at 4× the same path hits the 40 V limit, under every controller, and the move takes a quarter
    for o in speeds.iter().filter(|o| o["speed"] == 4.0) {
        assert!(f(o, "saturated_fraction") > 0.0 && f(o, "saturated_time") > 0.0, "{o}");
        assert!((f(o, "peak_voltage") - 40.0).abs() < 1e-9, "{o}");
        assert!((f(o, "move_duration") - 0.25).abs() < 1e-12, "{o}");
        assert!(f(o, "max_error") > f(of(speeds, o["controller"].as_str().unwrap()), "max_error"));
    }
}

#[test]
fn text_output_has_both_tables() {
    let dir = tmpdir("compare-text");
    let out = servolab(&[
        "compare",
        &tracking(),
        "--controllers",
        "pid,computed-torque",
        "--speeds",
        "2",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}{}", String::from_utf8_lossy(&out.stderr));
    assert!(stdout.contains("at speed 1:") && stdout.contains("speed sweep:"), "{stdout}");
    assert!(stdout.contains("computed-torque") && !stdout.contains("feedforward"), "{stdout}");
    let c: Value = serde_json::from_slice(&std::fs::read(dir.join("compare.json")).unwrap()).unwrap();
    // speed 1 is always run; the sweep holds the speeds asked for
    assert_eq!(c["controllers"].as_array().unwrap().len(), 2);
    assert!(c["speeds"].as_array().unwrap().iter().all(|o| o["speed"] == 2.0));
}

#[test]
fn unknown_controller_lists_the_valid_ones() {
    let out = servolab(&["compare", &tracking(), "--controllers", "pid,mpc"]);
    assert_bad_input(&out, &["mpc", "p, pd, pid, pd-gravity, feedforward, computed-torque, lqr"]);
    let out = servolab(&["compare", &tracking(), "--controllers", "pid,pid"]);
    assert_bad_input(&out, &["twice"]);
}

#[test]
fn bad_speeds_are_refused() {
    assert_bad_input(&servolab(&["compare", &tracking(), "--speeds", "0,1"]), &["--speeds", "> 0"]);
    assert_bad_input(&servolab(&["compare", &tracking(), "--speeds", "1,fast"]), &["--speeds", "fast"]);
}

#[test]
fn given_gains_are_refused_with_the_reason() {
    let dir = tmpdir("compare-given");
    let text = std::fs::read_to_string(tracking()).unwrap().replace(
        "[controller.tune]\nomega = 40.0                 # [rad/s]\nzeta = 1.0\n",
        "kp = 10.0\nkd = 0.2\nki = 1.0\n",
    );
    assert!(text.contains("kp = 10.0"), "the example's tune table moved");
    let path = write(&dir, "given.toml", &text);
    assert_bad_input(&servolab(&["compare", &path]), &["given.toml", "[controller.tune]", "given", "ζ"]);
}

/// K_i at 20× the Routh bound: the PID diverges; the model-based laws have no integral.
const UNSTABLE_PID: &str = "model = \"arm.toml\"\n[simulation]\nduration = 1.0\n[controller]\ntype = \"pid\"\n\
     [controller.tune]\nomega = 30.0\nki_margin = 0.05\n[reference]\ntype = \"quintic\"\nduration = 0.5\n\
     target = 0.5\n";

#[test]
fn a_diverging_run_is_reported_and_the_others_finish() {
    let dir = tmpdir("compare-diverge");
    write(&dir, "arm.toml", &torque_joint());
    let path = write(&dir, "unstable.toml", UNSTABLE_PID);
    let out_dir = dir.join("out");
    let out = servolab(&[
        "compare",
        &path,
        "--controllers",
        "pid,computed-torque",
        "--speeds",
        "1",
        "--json",
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    let v = json_of(&out);
    let list = v.as_array().unwrap();
    let pid = of(list, "pid");
    assert_eq!(pid["completed"], false, "{pid}");
    assert!(pid["failure"]["time"].as_f64().unwrap() < 1.0, "{pid}");
    assert!(f(pid, "max_error").is_finite(), "metrics up to the failure: {pid}");
    let ct = of(list, "computed-torque");
    assert_eq!(ct["completed"], true);
    assert!(f(ct, "max_error") < 1e-3, "{ct}");
    assert!(String::from_utf8_lossy(&out.stderr).contains("warning: pid at 1×: diverged"));
    // every run failing is a failed run: exit 1
    let out =
        servolab(&["compare", &path, "--controllers", "pid", "--speeds", "1", "--out", out_dir.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no run completed"));
}

#[test]
fn ctrl_c_writes_what_finished_marks_the_rest_and_exits_130() {
    use std::process::{Command, Stdio};
    use std::time::{Duration, Instant};
    let dir = tmpdir("compare-interrupt");
    let out_dir = dir.join("out");
    // 4 controllers at 8 speeds (1 among them): 32 runs of the Puma, seconds on two cores
    let mut child = Command::new(env!("CARGO_BIN_EXE_servolab"))
        .args(["compare", &tracking(), "--speeds", "0.5:4:8", "--out", out_dir.to_str().unwrap()])
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(dir.join("stderr")).unwrap())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(1000));
    assert!(Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap().success());
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > Duration::from_secs(30) {
            let _ = child.kill();
            panic!("compare did not stop within 30 s of Ctrl-C");
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let err = std::fs::read_to_string(dir.join("stderr")).unwrap();
    assert_eq!(status.code(), Some(130), "{err}");
    let v: Value = serde_json::from_slice(&std::fs::read(out_dir.join("compare.json")).unwrap()).unwrap();
    assert_eq!(v["interrupted"], true);
    let (finished, runs) = (v["finished"].as_u64().unwrap(), v["runs"].as_u64().unwrap());
    assert!(finished < runs && runs == 32, "{finished} of {runs}");
    assert!(err.contains(&format!("interrupted: wrote the {finished} of 32 runs that finished")), "{err}");
    // every run object says whether it finished; an unfinished one is never `completed`
    let all: Vec<&Value> = v["controllers"].as_array().unwrap().iter().chain(v["speeds"].as_array().unwrap()).collect();
    assert!(all.iter().any(|r| r["interrupted"] == true));
    for r in &all {
        if r["interrupted"] == true {
            assert_eq!(r["completed"], false, "{r}");
        }
    }
    assert!(std::fs::read_to_string(out_dir.join("report.html")).unwrap().contains("INTERRUPTED"));
}
