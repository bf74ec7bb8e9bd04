//! `servolab sweep`: the outputs and summary.json (one run per variant, `servolab run`'s
//! per-joint keys), the table, diverged and invalid variants, exit codes, bad --param and
//! --values as one line with exit 2, no progress-bar escape codes when stderr is a pipe, and
//! Ctrl-C: what finished is written and said, exit 130.

mod common;
use common::{assert_bad_input, example, servolab, tmpdir, torque_joint, write};

use serde_json::Value;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn assert_no_escape_codes(out: &Output) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains('\u{1b}') && !err.contains('\r'), "stderr is not a terminal, yet: {err:?}");
}

#[test]
fn sweep_writes_summary_families_and_report() {
    let dir = tmpdir("outputs");
    let out = servolab(&[
        "sweep",
        &example("single-joint.toml"),
        "--param",
        "controller.tune.zeta",
        "--values",
        "0.5:1:3",
        "--param",
        "disturbance.torque",
        "--values",
        "-10,10",
        "--param",
        "simulation.duration",
        "--values",
        "0.6",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "exit {:?}: {}", out.status.code(), String::from_utf8_lossy(&out.stderr));
    assert_no_escape_codes(&out);
    for f in ["summary.json", "report.html"].into_iter().map(String::from).chain(
        ["q", "error", "voltage"]
            .iter()
            .flat_map(|k| ["svg", "png"].iter().map(move |e| format!("family_{k}_joint1.{e}"))),
    ) {
        let p = dir.join(&f);
        assert!(p.is_file() && std::fs::metadata(&p).unwrap().len() > 0, "{f} missing");
    }
    let v: Value = serde_json::from_slice(&std::fs::read(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(v["scenario"], "single-joint");
    assert_eq!(v["params"].as_array().unwrap().len(), 3);
    assert_eq!(v["params"][0]["key"], "controller.tune.zeta");
    assert_eq!(v["params"][0]["values"], serde_json::json!([0.5, 0.75, 1.0]));
    let runs = v["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 6, "one run per variant");
    // the first key varies slowest
    let zetas: Vec<f64> = runs.iter().map(|r| r["params"]["controller.tune.zeta"].as_f64().unwrap()).collect();
    assert_eq!(zetas, [0.5, 0.5, 0.75, 0.75, 1.0, 1.0]);
    assert_eq!(runs[1]["params"]["disturbance.torque"], 10.0);
    assert_eq!(runs[1]["name"], "controller.tune.zeta = 0.5, disturbance.torque = 10, simulation.duration = 0.6");
    for r in runs {
        assert_eq!(r["completed"], true, "{r}");
        assert!(r["failure"].is_null() && r["error"].is_null());
        assert_eq!(r["duration"], 0.6);
        let j = &r["joints"][0];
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
            assert!(j.get(key).is_some(), "joint summary lacks {key}: {j}");
        }
    }
    // ζ = 0.5 overshoots more than ζ = 1, and the load's sign gives e_ss's sign
    let os = |i: usize| runs[i]["joints"][0]["overshoot"].as_f64().unwrap();
    assert!(os(0) > os(4), "{} vs {}", os(0), os(4));
    let ess = |i: usize| runs[i]["joints"][0]["ess_simulated"].as_f64().unwrap();
    assert!(ess(0) * ess(1) < 0.0);
    // the table: a row per variant with its params and status
    assert!(stdout.contains("joint 1 'joint1'"), "{stdout}");
    // (the status column reads each run's joint status: at rest at the end)
    assert_eq!(stdout.lines().filter(|l| l.trim_end().ends_with(" settled")).count(), 6, "{stdout}");
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(html.contains("\u{3b6} = 0.75"), "legends name the swept values, short (ζ for controller.tune.zeta)");
    assert!(html.matches("<figure").count() >= 3);
}

#[test]
fn diverging_and_invalid_variants_are_results_exit_0() {
    let dir = tmpdir("diverge");
    write(&dir, "arm.toml", &torque_joint());
    let scenario = write(
        &dir,
        "pd.toml",
        "model = \"arm.toml\"\n[simulation]\nduration = 1.0\n[controller]\ntype = \"pd\"\nkp = 100.0\nkd = 5.0\n\
         [reference]\ntarget = 0.05\n",
    );
    let out_dir = dir.join("out");
    let out = servolab(&[
        "sweep",
        &scenario,
        "--param",
        "controller.kd",
        "--values",
        "-5,0:10:3",
        "--out",
        out_dir.to_str().unwrap(),
        "--joint",
        "1",
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}{}", String::from_utf8_lossy(&out.stderr));
    assert!(stdout.contains("diverged at t = "), "{stdout}");
    let v: Value = serde_json::from_slice(&std::fs::read(out_dir.join("summary.json")).unwrap()).unwrap();
    let runs = v["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 4);
    assert_eq!(runs[0]["completed"], false);
    assert!(runs[0]["failure"]["time"].as_f64().unwrap() < 1.0);
    // which joint, what quantity and why, in summary.json and in the status column
    let f = &runs[0]["failure"];
    assert_eq!(f["joint"], 0, "{f}");
    let (quantity, cause) = (f["quantity"].as_str().unwrap(), f["cause"].as_str().unwrap());
    assert!(stdout.contains(&format!("joint 1, {quantity}: {cause}")), "{stdout}");
    assert!(runs[0]["error"].is_null());
    assert_eq!(runs[3]["completed"], true);
    assert_eq!(v["diverged"], 1, "only K_d < 0 diverges (K_d = 0 oscillates, undamped): {v}");
    assert_eq!(v["completed"], 3);

    // an invalid variant carries its error; the others run: exit 0
    let out = servolab(&[
        "sweep",
        &scenario,
        "--param",
        "simulation.dt",
        "--values",
        "-1e-4,1e-3",
        "--out",
        out_dir.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let v: Value = serde_json::from_slice(&out.stdout).expect("--json prints summary.json");
    assert_eq!(v["invalid"], 1);
    assert!(v["runs"][0]["error"].as_str().unwrap().contains("simulation.dt"), "{}", v["runs"][0]);
    assert_eq!(v["runs"][0]["joints"], serde_json::json!([]));
    assert_eq!(v["runs"][1]["completed"], true);

    // every variant invalid: the run failed, exit 1 (the outputs are still written)
    let out = servolab(&[
        "sweep",
        &scenario,
        "--param",
        "simulation.dt",
        "--values",
        "-1,-2",
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(1), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no variant could run"));
    assert_no_escape_codes(&out);
}

#[test]
fn bad_params_and_values_are_one_line_exit_2() {
    let dir = tmpdir("bad");
    let s = example("single-joint.toml");
    let o = dir.to_str().unwrap();
    let sweep = |p: &str, v: &str| servolab(&["sweep", &s, "--param", p, "--values", v, "--out", o]);
    assert_bad_input(&sweep("controller.gain", "1,2"), &["controller.gain", "controller.ki", "simulation.dt"]);
    assert_bad_input(&sweep("controller.type", "1"), &["controller.type", "not a numeric key"]);
    assert_bad_input(&sweep("controller.kd", "1:2"), &["--values", "1:2"]);
    assert_bad_input(&sweep("controller.kd", "a,b"), &["--values", "'a'"]);
    assert_bad_input(&sweep("controller.kd", "1:2:0"), &["point count"]);
    assert_bad_input(&sweep("controller.kd", "-1:1:3:log"), &["log range"]);
    assert_bad_input(&sweep("controller.tune.samples", "1.5"), &["controller.tune.samples", "integer"]);
    assert_bad_input(&sweep("controller.kd", "0:1:100000,0:1:100000"), &["variants", "at most"]);
    let two =
        servolab(&["sweep", &s, "--param", "controller.kd", "--param", "controller.ki", "--values", "1", "--out", o]);
    assert_bad_input(&two, &["--param", "--values"]);
    let twice = servolab(&[
        "sweep",
        &s,
        "--param",
        "controller.kd",
        "--values",
        "1",
        "--param",
        "controller.kd",
        "--values",
        "2",
        "--out",
        o,
    ]);
    assert_bad_input(&twice, &["controller.kd", "twice"]);
    let joint =
        servolab(&["sweep", &s, "--param", "controller.tune.zeta", "--values", "1", "--joint", "2", "--out", o]);
    assert_bad_input(&joint, &["--joint", "1 … 1"]);
    let missing = servolab(&["sweep", &dir.join("nope.toml").to_string_lossy(), "--param", "a", "--values", "1"]);
    assert_bad_input(&missing, &["nope.toml"]);
    let bad_file = write(&dir, "bad.toml", "model = \"builtin:puma560\"\n[simulation]\nduration = -1.0\n");
    let bad = servolab(&["sweep", &bad_file, "--param", "controller.kd", "--values", "1", "--out", o]);
    assert_bad_input(&bad, &["bad.toml", "simulation.duration"]);
    // nothing was written for bad input
    assert!(!dir.join("summary.json").exists());
}

/// Asserts that every output under its final name in `dir` is whole: JSON parses, SVG ends
/// with `</svg>`, PNG with its IEND chunk, HTML with `</html>`.
fn assert_outputs_whole(dir: &Path) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if name.starts_with('.') {
            continue; // a temporary name, never read as a result
        }
        let bytes = std::fs::read(&path).unwrap();
        let text = || String::from_utf8_lossy(&bytes).trim_end().to_string();
        match path.extension().and_then(|e| e.to_str()) {
            Some("json") => assert!(serde_json::from_slice::<Value>(&bytes).is_ok(), "{name} does not parse"),
            Some("svg") => assert!(text().ends_with("</svg>"), "{name} is cut short"),
            Some("html") => assert!(text().ends_with("</html>"), "{name} is cut short"),
            Some("png") => {
                assert!(bytes.ends_with(&[0, 0, 0, 0, b'I', b'E', b'N', b'D', 0xAE, 0x42, 0x60, 0x82]), "{name}")
            }
            _ => panic!("unexpected output {name}"),
        }
    }
}

#[test]
fn ctrl_c_writes_the_variants_that_finished_and_exits_130() {
    let dir = tmpdir("interrupt");
    let out_dir = dir.join("out");
    // 200 variants of 2 s at dt = 1e-5: timed alone first, so that Ctrl-C comes when several
    // have finished and far from all, however loaded the machine is
    let args = |zeta: &str| {
        [
            "sweep".to_string(),
            example("single-joint.toml"),
            "--param".into(),
            "simulation.dt".into(),
            "--values".into(),
            "1e-5".into(),
            "--param".into(),
            "simulation.duration".into(),
            "--values".into(),
            "2".into(),
            "--param".into(),
            "controller.tune.zeta".into(),
            "--values".into(),
            zeta.to_string(),
        ]
    };
    let t0 = Instant::now();
    let one = Command::new(env!("CARGO_BIN_EXE_servolab"))
        .args(args("0.5"))
        .args(["--out", dir.join("one").to_str().unwrap()])
        .output()
        .unwrap();
    assert!(one.status.success(), "{}", String::from_utf8_lossy(&one.stderr));
    let one_variant = t0.elapsed();
    let stdout = std::fs::File::create(dir.join("stdout")).unwrap();
    let stderr = std::fs::File::create(dir.join("stderr")).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_servolab"))
        .args(args("0.5:1:200"))
        .args(["--out", out_dir.to_str().unwrap()])
        .stdin(Stdio::null())
        .stdout(stdout)
        .stderr(stderr)
        .spawn()
        .unwrap();
    // about 3 variants' time per worker (one alone included start-up and writing)
    std::thread::sleep((one_variant * 3).max(Duration::from_millis(1000)));
    let sent = Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(sent.success(), "kill -INT failed");
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > Duration::from_secs(30) {
            let _ = child.kill();
            panic!("the sweep did not stop within 30 s of Ctrl-C");
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let err = std::fs::read_to_string(dir.join("stderr")).unwrap();
    let out = std::fs::read_to_string(dir.join("stdout")).unwrap();
    assert_eq!(status.code(), Some(130), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    // it stopped soon: the running variants at their next sample, the rest never started
    assert!(start.elapsed() < Duration::from_secs(10), "took {:?} after Ctrl-C", start.elapsed());

    let v: Value = serde_json::from_slice(&std::fs::read(out_dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(v["interrupted"], true);
    assert_eq!(v["variants"], 200);
    let finished = v["finished"].as_u64().unwrap() as usize;
    assert!(0 < finished && finished < 200, "finished {finished} of 200");
    let runs = v["runs"].as_array().unwrap();
    assert_eq!(runs.len(), finished, "runs holds the finished variants only");
    assert_eq!(v["unfinished"].as_array().unwrap().len(), 200 - finished);
    for r in runs {
        assert_eq!(r["completed"], true, "a finished variant ran to its end: {r}");
    }
    let mut numbers: Vec<u64> =
        runs.iter().chain(v["unfinished"].as_array().unwrap()).map(|r| r["variant"].as_u64().unwrap()).collect();
    numbers.sort_unstable();
    assert_eq!(numbers, (1..=200).collect::<Vec<u64>>(), "every variant is finished or listed unfinished");
    assert!(
        err.contains(&format!("interrupted: wrote the {finished} of 200 variants that finished")),
        "stderr says so: {err}"
    );
    assert!(out.contains(&format!("interrupted: {finished} of 200 variants finished")), "{out}");
    // a row per finished variant, its status column the joint's status
    let row = |l: &str| [" settled", " not-settled", " oscillating"].iter().any(|s| l.trim_end().ends_with(s));
    assert_eq!(out.lines().filter(|l| row(l)).count(), finished, "{out}");
    let html = std::fs::read_to_string(out_dir.join("report.html")).unwrap();
    assert!(html.contains("INTERRUPTED"), "the report says so");
    assert!(out_dir.join("family_q_joint1.svg").is_file());
    assert_outputs_whole(&out_dir);
}

#[test]
fn the_header_says_the_variants_own_durations() {
    let dir = tmpdir("durations");
    let out = servolab(&[
        "sweep",
        &example("single-joint.toml"),
        "--param",
        "simulation.duration",
        "--values",
        "0.5,1.5",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.lines().next().unwrap().contains("2 variants of 0.5–1.5 s"), "{text}");
}

/// summary.json is now written variant by variant, never built whole in memory (main held a
/// `serde_json::Value` of every variant and its pretty text: 1000 variants of a 200-joint
/// chain peaked at 1.4 GB): its bytes are still main's. `tests/data/summary-golden/` holds
/// main's output (commit 1fd488f, `--json` and the file alike) for a sweep and a Monte-Carlo
/// study of a copy of `single-joint.toml` with finished, plotted and invalid (ζ < 0)
/// variants; both are compared byte for byte, on stdout and in the file.
#[test]
fn summary_json_is_streamed_with_mains_bytes() {
    let dir = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/summary-golden");
    let scenario = dir.join("single-joint.toml").to_string_lossy().into_owned();
    let out = tmpdir("summary-golden");
    let runs: [(&str, Vec<&str>); 2] = [
        (
            "sweep.json",
            vec!["sweep", &scenario, "--param", "controller.tune.zeta", "--values", "0.5,1,-0.5", "--param"],
        ),
        (
            "montecarlo.json",
            vec!["montecarlo", &scenario, "--param", "controller.tune.zeta", "--dist", "normal:0.7,0.5", "--param"],
        ),
    ];
    for (golden, mut args) in runs {
        let into = out.join(golden.trim_end_matches(".json")).to_string_lossy().into_owned();
        if golden == "sweep.json" {
            args.extend(["simulation.duration", "--values", "0.02,0.05"]);
        } else {
            args.extend(["simulation.duration", "--dist", "uniform:0.02,0.05", "--samples", "6"]);
        }
        args.extend(["--json", "--out", &into]);
        let o = servolab(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let expected = std::fs::read(dir.join(golden)).unwrap();
        assert!(o.stdout == expected, "{golden}: stdout differs from main's");
        let file = std::fs::read(Path::new(&into).join("summary.json")).unwrap();
        assert!(file == expected, "{golden}: summary.json differs from main's");
    }
}
