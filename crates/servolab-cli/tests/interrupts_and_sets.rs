//! Issue 19's last weak spots: an output directory that mixed the files of two runs, and
//! signals that lost what had finished — SIGINT on `run` kept nothing, SIGTERM on a sweep lost
//! every finished variant.

mod common;
use common::{servolab_bounded, tmpdir, write, HANG_LIMIT};
use serde_json::Value;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn s(p: &Path) -> String {
    p.to_string_lossy().into_owned()
}

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> =
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

/// `examples/scenarios/single-joint.toml` with its model path made absolute, `(from, to)`
/// replaced once each.
fn single(subs: &[(&str, &str)]) -> String {
    let mut t = std::fs::read_to_string(common::example("single-joint.toml"))
        .unwrap()
        .replace("model = \"one-joint.toml\"", &format!("model = {:?}", common::example("one-joint.toml")));
    for (from, to) in subs {
        assert!(t.contains(from), "single-joint.toml has no {from:?}");
        t = t.replacen(from, to, 1);
    }
    t
}

/// A run of the two-joint arm then one of the one-joint arm into the same directory left the
/// first run's joint-2 plots beside the second's files, with exit 0 and no word. The set a run
/// writes is now listed in `.servolab-files` under a lock: the next run removes the previous
/// set's files it does not write, and says so; a file no run wrote is left alone, and named.
#[test]
fn a_second_run_into_the_same_directory_never_mixes_its_files_with_the_firsts() {
    let d = tmpdir("sets");
    let out = d.join("out");
    let two = write(
        &d,
        "two.toml",
        "name = \"two\"\nmodel = \"builtin:planar2\"\n[simulation]\nduration = 0.05\ndt = 1e-3\n[controller]\n\
         type = \"pd\"\nkp = 100.0\nkd = 10.0\n[reference]\ntarget = [0.1, 0.2]\n",
    );
    let one = write(&d, "one.toml", &single(&[("duration = 1.0", "duration = 0.05")]));
    let o = servolab_bounded(&["run", &two, "--out", &s(&out)], None, HANG_LIMIT);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let first = names(&out);
    assert!(first.iter().any(|n| n.contains("joint2")), "{first:?}");
    std::fs::write(out.join("notes.txt"), "mine").unwrap();

    let o = servolab_bounded(&["run", &one, "--out", &s(&out)], None, HANG_LIMIT);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let second = names(&out);
    assert!(second.iter().all(|n| !n.contains("joint2")), "the first run's joint-2 plots: {second:?}");
    assert!(second.iter().any(|n| n.contains("joint1")), "{second:?}");
    assert!(err.contains("note: ") && err.contains("removed") && err.contains("of the previous run"), "{err}");
    // the user's file stays, and is named
    assert_eq!(std::fs::read_to_string(out.join("notes.txt")).unwrap(), "mine");
    assert!(err.contains("also holds 1 file(s) this run did not write (notes.txt)"), "{err}");
    // the same run again: nothing to remove, nothing said about it
    let o = servolab_bounded(&["run", &one, "--out", &s(&out)], None, HANG_LIMIT);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("removed"), "{err}");
    assert_eq!(names(&out), second);
}

/// Spawns `servolab ARGS…` with its output to files in `dir`, sends `signal` after `wait`,
/// and returns the exit code (None: killed by the signal), stdout and stderr.
fn signalled(dir: &Path, args: &[String], wait: Duration, signal: &str) -> (Option<i32>, String, String) {
    let stdout = std::fs::File::create(dir.join("stdout")).unwrap();
    let stderr = std::fs::File::create(dir.join("stderr")).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_servolab"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(stdout)
        .stderr(stderr)
        .spawn()
        .unwrap();
    std::thread::sleep(wait);
    assert!(child.try_wait().unwrap().is_none(), "finished before the signal: make the run longer");
    let sent = Command::new("kill").args([signal, &child.id().to_string()]).status().unwrap();
    assert!(sent.success(), "kill {signal} failed");
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > Duration::from_secs(30) {
            let _ = child.kill();
            panic!("did not stop within 30 s of {signal}");
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let read = |n: &str| std::fs::read_to_string(dir.join(n)).unwrap();
    (status.code(), read("stdout"), read("stderr"))
}

/// SIGINT on `run` ended the process with nothing written; SIGTERM the same. Now either stops
/// the run at its next control sample and writes what ran — the trace up to then, a summary
/// saying `interrupted` — with exit 130, as a divergence keeps its trace.
#[test]
fn sigint_and_sigterm_on_run_keep_the_trace_so_far() {
    let d = tmpdir("run-signal");
    // 200 s at dt = 1e-4: far longer than the wait
    let f = write(&d, "long.toml", &single(&[("duration = 1.0", "duration = 200.0")]));
    for signal in ["-INT", "-TERM"] {
        let out = d.join(format!("out{signal}"));
        let args: Vec<String> = ["run", &f, "--out", &s(&out)].iter().map(|x| x.to_string()).collect();
        let (code, _, err) = signalled(&d, &args, Duration::from_millis(1500), signal);
        assert_eq!(code, Some(130), "{signal}: {err}");
        assert!(!err.contains("panicked"), "{err}");
        assert!(err.contains("interrupted at t = ") && err.contains("wrote the run up to then"), "{err}");
        let v: Value = serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
        let v = &v["runs"][0];
        assert_eq!((&v["interrupted"], &v["completed"]), (&Value::Bool(true), &Value::Bool(false)), "{v}");
        assert_eq!(v["failure"]["quantity"], "interrupted", "{v}");
        let t = v["failure"]["time"].as_f64().unwrap();
        assert!(0.0 < t && t < 200.0, "{t}");
        // the trace holds the samples up to then (1000 Hz), none after
        let trace = std::fs::read_to_string(out.join("trace.csv")).unwrap();
        let last: f64 = trace.lines().last().unwrap().split(',').next().unwrap().parse().unwrap();
        assert!(
            trace.lines().count() > 10 && last <= t + 1e-9,
            "{} lines, last t = {last}, stop {t}",
            trace.lines().count()
        );
        assert!(out.join("report.html").exists());
    }
}

/// SIGTERM on a sweep killed it and lost every finished variant; now it is Ctrl-C's: the
/// running variants stop, the finished ones are written, exit 130.
#[test]
fn sigterm_on_a_sweep_keeps_the_finished_variants() {
    let d = tmpdir("sweep-term");
    let out = d.join("out");
    let f = write(&d, "s.toml", &single(&[("duration = 1.0", "duration = 0.5")]));
    let args: Vec<String> = [
        "sweep",
        &f,
        "--param",
        "controller.tune.zeta",
        "--values",
        "0.5:1:400",
        "--param",
        "simulation.dt",
        "--values",
        "1e-5",
        "--out",
        &s(&out),
    ]
    .iter()
    .map(|x| x.to_string())
    .collect();
    let (code, _, err) = signalled(&d, &args, Duration::from_millis(2500), "-TERM");
    assert_eq!(code, Some(130), "{err}");
    let v: Value = serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(v["interrupted"], true, "{err}");
    let finished = v["finished"].as_u64().unwrap();
    assert!(0 < finished && finished < 400, "finished {finished} of 400");
    assert_eq!(v["runs"].as_array().unwrap().len() as u64, finished);
}
