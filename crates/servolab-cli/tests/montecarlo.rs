//! `servolab montecarlo`: the outputs (summary.json with one run per sample, the
//! distributions, the seed and the spread; family plots, histograms, report.html), the spread
//! table, the same seed giving the same variants, bad --dist, --samples and --param as one line
//! with exit 2, and Ctrl-C: what finished is written and said, exit 130.

#[path = "../../servolab/tests/common/chain.rs"]
mod chain;
mod common;
use common::{assert_bad_input, example, servolab, tmpdir, write};

use serde_json::Value;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// single-joint.toml with its duration set to `duration` (its model path made absolute), in
/// `dir`: a step at 0, the 10 N·m load at 0.5 s, at rest again by 0.8 s.
fn short_scenario(dir: &Path, duration: f64) -> String {
    let text = std::fs::read_to_string(example("single-joint.toml")).unwrap();
    let model = example("one-joint.toml");
    let text = text.replace("model = \"one-joint.toml\"", &format!("model = {model:?}")).replacen(
        "duration = 1.0 ",
        &format!("duration = {duration:?} "),
        1,
    );
    assert!(text.contains(&format!("duration = {duration:?} ")), "the example's layout changed");
    write(dir, "short.toml", &text)
}

fn mc_args<'a>(scenario: &'a str, samples: &'a str, seed: &'a str, out: &'a str) -> Vec<&'a str> {
    vec![
        "montecarlo",
        scenario,
        "--param",
        "disturbance.torque",
        "--dist",
        "normal:10,2",
        "--param",
        "controller.tune.zeta",
        "--dist",
        "uniform:0.6,0.8",
        "--samples",
        samples,
        "--seed",
        seed,
        "--out",
        out,
    ]
}

fn summary(dir: &Path) -> Value {
    serde_json::from_slice(&std::fs::read(dir.join("summary.json")).unwrap()).unwrap()
}

#[test]
fn montecarlo_writes_the_samples_the_spread_and_the_plots() {
    let dir = tmpdir("mc-outputs");
    let scenario = short_scenario(&dir, 0.8);
    let out_dir = dir.join("a");
    let out = servolab(&mc_args(&scenario, "12", "7", out_dir.to_str().unwrap()));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "exit {:?}: {}", out.status.code(), String::from_utf8_lossy(&out.stderr));
    let mut files = vec!["summary.json".to_string(), "report.html".to_string()];
    for stem in ["family_q", "family_error", "family_voltage", "hist_ess_abs", "hist_overshoot"] {
        files.extend(["svg", "png"].iter().map(|e| format!("{stem}_joint1.{e}")));
    }
    for f in &files {
        let p = out_dir.join(f);
        assert!(p.is_file() && std::fs::metadata(&p).unwrap().len() > 0, "{f} missing");
    }
    let v = summary(&out_dir);
    assert_eq!(v["study"], "monte-carlo");
    assert_eq!((v["samples"].as_u64(), v["seed"].as_u64(), v["variants"].as_u64()), (Some(12), Some(7), Some(12)));
    let runs = v["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 12, "one run per sample");
    let p0 = &v["params"][0];
    assert_eq!(p0["key"], "disturbance.torque");
    assert_eq!(p0["distribution"], serde_json::json!({"kind": "normal", "mean": 10.0, "sd": 2.0}));
    assert_eq!(p0["spec"], "normal:10,2");
    assert_eq!(v["params"][1]["distribution"]["kind"], "uniform");
    let drawn = p0["values"].as_array().unwrap();
    assert_eq!(drawn.len(), 12);
    for (i, r) in runs.iter().enumerate() {
        assert_eq!(r["variant"], i + 1);
        assert_eq!(r["params"]["disturbance.torque"], drawn[i]);
        let zeta = r["params"]["controller.tune.zeta"].as_f64().unwrap();
        assert!((0.6..0.8).contains(&zeta), "{zeta}");
        assert!(r["name"].as_str().unwrap().starts_with(&format!("#{}: disturbance.torque = ", i + 1)));
    }
    // the spread is the statistics of the runs' own values (an identity)
    let s = &v["spread"][0];
    assert_eq!((s["joint"].as_u64(), s["name"].as_str()), (Some(1), Some("joint1")));
    let counted: u64 = s["status"].as_object().unwrap().values().map(|n| n.as_u64().unwrap()).sum();
    assert_eq!(counted, 12);
    assert_eq!(s["status"]["settled"], 12, "{s}");
    assert_eq!(s["linear"], serde_json::json!({"stable": 12, "unstable": 0}), "PD: always stable");
    let ess: Vec<f64> = runs.iter().map(|r| r["joints"][0]["ess_simulated"].as_f64().unwrap().abs()).collect();
    let mean = ess.iter().sum::<f64>() / 12.0;
    let m = &s["metrics"]["ess_abs"];
    assert_eq!(m["count"], 12);
    assert!((m["mean"].as_f64().unwrap() - mean).abs() <= 1e-12 * mean, "{m}");
    let max = ess.iter().cloned().fold(0.0, f64::max);
    assert_eq!(m["max"].as_f64().unwrap(), max);
    for key in ["overshoot", "rise_time", "settling_time", "peak_voltage", "saturated_fraction", "max_disturbance"] {
        for stat in ["count", "mean", "sd", "min", "p5", "p50", "p95", "max"] {
            assert!(s["metrics"][key][stat].is_number(), "{key}.{stat}: {s}");
        }
    }
    // the peak command is the step's K_p N Δq at t = 0, which neither the load nor ζ changes
    // (K_p = ω² J / K): no spread, and no histogram of it
    let peak = &s["metrics"]["peak_voltage"];
    assert_eq!((peak["sd"].as_f64(), peak["min"].as_f64()), (Some(0.0), peak["max"].as_f64()), "{peak}");
    assert!(!out_dir.join("hist_peak_voltage_joint1.svg").exists());
    // the printed spread
    assert!(stdout.contains("12 samples (seed 7)"), "{stdout}");
    assert!(stdout.contains("disturbance.torque ~ N(10, 2\u{b2})"), "{stdout}");
    assert!(stdout.contains("joint 1 'joint1': 12 settled"), "{stdout}");
    assert!(stdout.contains("|e_ss| simulated [rad]"), "{stdout}");
    let html = std::fs::read_to_string(out_dir.join("report.html")).unwrap();
    assert!(html.contains("servolab montecarlo") && html.contains("Spread"));
    assert_eq!(html.matches("<figure").count(), 5, "3 families and 2 histograms");

    // the same seed gives the same variants and results; another seed others
    let again = servolab(&[&mc_args(&scenario, "12", "7", dir.join("b").to_str().unwrap())[..], &["--json"]].concat());
    assert!(again.status.success(), "{}", String::from_utf8_lossy(&again.stderr));
    let w: Value = serde_json::from_slice(&again.stdout).expect("--json prints summary.json");
    assert_eq!(w["params"], v["params"]);
    assert_eq!(w["spread"], v["spread"]);
    let other = servolab(&mc_args(&scenario, "12", "8", dir.join("c").to_str().unwrap()));
    assert!(other.status.success());
    let o = summary(&dir.join("c"));
    assert_ne!(o["params"][0]["values"], v["params"][0]["values"]);
}

#[test]
fn bad_dist_samples_and_params_are_one_line_exit_2() {
    let dir = tmpdir("mc-bad");
    let s = example("single-joint.toml");
    let o = dir.to_str().unwrap();
    let mc = |p: &str, d: &str, n: &str| {
        servolab(&["montecarlo", &s, "--param", p, "--dist", d, "--samples", n, "--out", o])
    };
    assert_bad_input(
        &mc("controller.kd", "gauss:1,2", "10"),
        &["--dist", "gauss:1,2", "normal:MEAN,SD or uniform:LO,HI"],
    );
    assert_bad_input(&mc("controller.kd", "normal:1", "10"), &["--dist", "normal:MEAN,SD"]);
    assert_bad_input(&mc("controller.kd", "normal:1,-1", "10"), &["--dist", "≥ 0"]);
    assert_bad_input(&mc("controller.kd", "uniform:2,1", "10"), &["--dist", "lo ≤ hi"]);
    assert_bad_input(&mc("controller.kd", "normal:1,x", "10"), &["--dist", "'x'"]);
    assert_bad_input(&mc("controller.kd", "normal:1,0.1", "0"), &["--samples", "found 0"]);
    assert_bad_input(&mc("controller.kd", "normal:1,0.1", "100001"), &["--samples", "100000"]);
    assert_bad_input(&mc("controller.kd", "normal:1,0.1", "ten"), &["--samples"]);
    assert_bad_input(&mc("controller.gain", "normal:1,0.1", "10"), &["--param controller.gain", "controller.ki"]);
    assert_bad_input(&mc("controller.tune.samples", "normal:100,1", "10"), &["controller.tune.samples", "integer"]);
    assert_bad_input(&mc("controller.kd[3]", "normal:1,0.1", "10"), &["controller.kd[3]"]);
    let two = servolab(&[
        "montecarlo",
        &s,
        "--param",
        "controller.kd",
        "--param",
        "payload.mass",
        "--dist",
        "normal:1,1",
        "--samples",
        "5",
        "--out",
        o,
    ]);
    assert_bad_input(&two, &["--param", "--dist"]);
    let no_samples = servolab(&["montecarlo", &s, "--param", "controller.kd", "--dist", "normal:1,1"]);
    assert_bad_input(&no_samples, &["--samples"]);
    let joint = servolab(&[
        "montecarlo",
        &s,
        "--param",
        "controller.tune.zeta",
        "--dist",
        "normal:0.7,0.05",
        "--samples",
        "5",
        "--joint",
        "2",
        "--out",
        o,
    ]);
    assert_bad_input(&joint, &["--joint", "1 … 1"]);
    assert!(!dir.join("summary.json").exists(), "nothing is written for bad input");
}

#[test]
fn ctrl_c_writes_the_samples_that_finished_and_exits_130() {
    // 200 samples of 2 s at dt = 1e-5, as sweep's test: timed alone first, so that Ctrl-C
    // comes when several have finished and far from all
    let dir = tmpdir("mc-interrupt");
    let scenario = write(
        &dir,
        "slow.toml",
        &std::fs::read_to_string(short_scenario(&dir, 2.0)).unwrap().replacen("dt = 1e-4 ", "dt = 1e-5 ", 1),
    );
    let args = |n: &str, out: &Path| {
        let mut a = mc_args(&scenario, n, "1", "");
        a.truncate(a.len() - 2);
        a.iter()
            .map(|s| s.to_string())
            .chain(["--out".to_string(), out.to_string_lossy().into_owned()])
            .collect::<Vec<_>>()
    };
    let t0 = Instant::now();
    let one = Command::new(env!("CARGO_BIN_EXE_servolab")).args(args("1", &dir.join("one"))).output().unwrap();
    assert!(one.status.success(), "{}", String::from_utf8_lossy(&one.stderr));
    let one_variant = t0.elapsed();
    let out_dir = dir.join("out");
    let mut child = Command::new(env!("CARGO_BIN_EXE_servolab"))
        .args(args("200", &out_dir))
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(dir.join("stdout")).unwrap())
        .stderr(std::fs::File::create(dir.join("stderr")).unwrap())
        .spawn()
        .unwrap();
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
            panic!("the study did not stop within 30 s of Ctrl-C");
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let err = std::fs::read_to_string(dir.join("stderr")).unwrap();
    let out = std::fs::read_to_string(dir.join("stdout")).unwrap();
    assert_eq!(status.code(), Some(130), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    let v = summary(&out_dir);
    assert_eq!(v["interrupted"], true);
    let finished = v["finished"].as_u64().unwrap();
    assert!(0 < finished && finished < 200, "finished {finished} of 200");
    // the spread is over the finished samples
    let counted: u64 = v["spread"][0]["status"].as_object().unwrap().values().map(|n| n.as_u64().unwrap()).sum();
    assert_eq!(counted, finished);
    assert!(err.contains(&format!("interrupted: wrote the {finished} of 200 variants that finished")), "{err}");
    assert!(out.contains(&format!("interrupted: {finished} of 200 variants finished")), "{out}");
    assert!(std::fs::read_to_string(out_dir.join("report.html")).unwrap().contains("INTERRUPTED"));
}

/// A Monte-Carlo study has the sweep's guards, in one place (`study::monte_carlo::check_samples`,
/// which Python's `servolab.monte_carlo` calls too), before any drawing or run: at most
/// 100 000 samples, and results within 2 GiB — 10⁵ samples of a 20-joint chain keep
/// 10⁵ × (2 KiB + 20 × 2 KiB) ≈ 4.01 GiB (`sweep_bytes`' constants). Exit 2, one line naming
/// `--samples`, at once, and no output directory.
#[test]
fn a_study_past_the_sample_cap_or_the_memory_bound_is_refused_before_it_runs() {
    let dir = tmpdir("mc-bounds");
    write(&dir, "chain.urdf", &chain::chain_urdf(20));
    let f = write(&dir, "chain.toml", &chain::chain_scenario("chain.urdf"));
    let out = dir.join("out");
    for (n, needles) in [
        ("1000000", &["--samples", "expected a sample count 1 … 100000, found 1000000"][..]),
        ("100000", &["--samples", "fit in 2 GiB", "found 100000 variants of 20 joints ≈ 4.01 GiB", "draw fewer"][..]),
    ] {
        let start = Instant::now();
        let o = servolab(&[
            "montecarlo",
            &f,
            "--param",
            "controller.kd",
            "--dist",
            "normal:1,0.1",
            "--samples",
            n,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_bad_input(&o, needles);
        assert!(start.elapsed() < Duration::from_secs(10), "{n} samples: refused only after {:?}", start.elapsed());
        assert!(!out.exists(), "{n} samples: the output directory was made");
    }
}
