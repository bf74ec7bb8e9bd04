//! Issue 19's output sets and signals. "An output set that mixes files of two runs": a second
//! run or sweep with fewer joints left the first's plots beside its own (exit 0, no word), a
//! demo into a sweep's directory kept the sweep's plots, two sweeps into one directory
//! interleaved their files, and Ctrl-C during a sweep's plotting left a directory no list
//! described; every writer now writes one `servolab::output::OutputSet` (locked, listed in
//! `.servolab-files`). And signals that lost what had finished: SIGINT on `run` kept nothing,
//! SIGTERM on a sweep lost every finished variant.

#[path = "../../servolab/tests/common/chain.rs"]
mod chain;
mod common;
use common::{servolab_bounded, single, tmpdir, write, HANG_LIMIT};
use serde_json::Value;
use std::path::Path;
use std::process::{Child, Command, ExitStatus, Stdio};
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

/// The names `.servolab-files` lists (the last field of each line), sorted.
fn listed(dir: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(dir.join(".servolab-files")).expect("the set's list");
    let mut v: Vec<String> =
        text.lines().map(|l| l.splitn(6, ' ').nth(5).expect("HASH SIZE DEV INODE CTIME NAME").into()).collect();
    v.sort();
    v
}

/// A two-joint arm whose both joints move (both are joints of interest of a sweep).
const TWO: &str = "name = \"two\"\nmodel = \"builtin:planar2\"\n[simulation]\nduration = 0.05\ndt = 1e-3\n\
                   [controller]\ntype = \"pd\"\nkp = 100.0\nkd = 10.0\n[reference]\ntarget = [0.1, 0.2]\n";

/// `servolab ARGS…` spawned with its stdout and stderr to the files `stdout` and `stderr` in
/// `dir`.
fn spawn_logged(dir: &Path, args: &[&str]) -> Child {
    let stdout = std::fs::File::create(dir.join("stdout")).unwrap();
    let stderr = std::fs::File::create(dir.join("stderr")).unwrap();
    Command::new(env!("CARGO_BIN_EXE_servolab"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(stdout)
        .stderr(stderr)
        .spawn()
        .unwrap()
}

/// The file `name` a [`spawn_logged`] child writes in `dir`.
fn log(dir: &Path, name: &str) -> String {
    std::fs::read_to_string(dir.join(name)).unwrap()
}

/// Waits for `child` to end; kills it and fails with "`what` within `limit`" past `limit`.
fn wait_within(child: &mut Child, limit: Duration, what: &str) -> ExitStatus {
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            return status;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("did not {what} within {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(10));
    }
}

/// Spawns `servolab ARGS…` ([`spawn_logged`]), sends `signal` after `wait`, and returns the
/// exit code (None: killed by the signal), stdout and stderr.
fn signalled(dir: &Path, args: &[&str], wait: Duration, signal: &str) -> (Option<i32>, String, String) {
    let mut child = spawn_logged(dir, args);
    std::thread::sleep(wait);
    assert!(child.try_wait().unwrap().is_none(), "finished before the signal: make the run longer");
    let sent = Command::new("kill").args([signal, &child.id().to_string()]).status().unwrap();
    assert!(sent.success(), "kill {signal} failed");
    let status = wait_within(&mut child, Duration::from_secs(30), &format!("stop after {signal}"));
    (status.code(), log(dir, "stdout"), log(dir, "stderr"))
}

/// Runs `first`, plants a file of the user's (`notes.txt`) in `out`, runs `second` (whose set
/// has joint 1's files and not joint 2's) and checks what the second left: none of the
/// first's joint-2 files, its own joint-1 files, the removal said, the user's file kept and
/// named, and the list naming exactly the set's files. Returns the names in `out`.
fn second_set_replaces_the_first(out: &Path, first: &[&str], second: &[&str], limit: Duration) -> Vec<String> {
    let o = servolab_bounded(first, None, limit);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let there = names(out);
    assert!(there.iter().any(|n| n.contains("joint2")), "{there:?}");
    std::fs::write(out.join("notes.txt"), "mine").unwrap();

    let o = servolab_bounded(second, None, limit);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let there = names(out);
    assert!(there.iter().all(|n| !n.contains("joint2")), "the first set's joint-2 files: {there:?}");
    assert!(there.iter().any(|n| n.contains("joint1")), "{there:?}");
    assert!(err.contains("note: ") && err.contains("removed") && err.contains("of the previous run"), "{err}");
    // the user's file stays, and is named
    assert_eq!(std::fs::read_to_string(out.join("notes.txt")).unwrap(), "mine");
    assert!(err.contains("also holds 1 file(s) this run did not write (notes.txt)"), "{err}");
    // the list names exactly the set's files: everything there but the user's and the list
    let set: Vec<String> = there.iter().filter(|n| *n != "notes.txt" && *n != ".servolab-files").cloned().collect();
    assert_eq!(listed(out), set);
    // the same again: nothing to remove, nothing said about it
    let o = servolab_bounded(second, None, limit);
    assert!(o.status.success());
    assert!(!String::from_utf8_lossy(&o.stderr).contains("removed"), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(names(out), there);
    there
}

/// A run of the two-joint arm then one of the one-joint arm into the same directory left the
/// first run's joint-2 plots beside the second's files, with exit 0 and no word. The next run
/// now removes the previous set's files it does not write, and says so; a file no run wrote is
/// left alone, and named.
#[test]
fn a_second_run_into_the_same_directory_never_mixes_its_files_with_the_firsts() {
    let d = tmpdir("sets");
    let out = s(&d.join("out"));
    let two = write(&d, "two.toml", TWO);
    let one = write(&d, "one.toml", &single(&[("duration = 1.0", "duration = 0.05")]));
    second_set_replaces_the_first(
        d.join("out").as_path(),
        &["run", &two, "--out", &out],
        &["run", &one, "--out", &out],
        HANG_LIMIT,
    );
}

/// A sweep of every moving joint then one of joint 1 only into the same directory: main left
/// the first sweep's joint-2 family plots beside the second's files, exit 0, no word. Now
/// the second removes them (and says so), keeps a file of the user's (and names it), and a
/// demo into that directory afterwards leaves none of the sweep's files.
#[test]
fn a_second_sweep_or_a_demo_into_a_sweeps_directory_leaves_nothing_of_the_first() {
    let d = tmpdir("sets-sweep");
    let out = d.join("out");
    let f = write(&d, "two.toml", TWO);
    let o = s(&out);
    let sweep = ["sweep", &f, "--param", "controller.kd", "--values", "5,10", "--out", &o];
    let joint1: Vec<&str> = sweep.iter().copied().chain(["--joint", "1"]).collect();
    let second = second_set_replaces_the_first(&out, &sweep, &joint1, HANG_LIMIT * 3);
    assert!(second.iter().any(|n| n.starts_with("family_q_") && n.contains("joint1")), "{second:?}");

    // the demo writes other files: none of the sweep's stays
    let o = servolab_bounded(&["demo", "--out", &s(&out)], None, HANG_LIMIT * 6);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let third = names(&out);
    assert!(third.iter().all(|n| !n.starts_with("family_")), "the sweep's plots beside the demo's: {third:?}");
    assert!(third.contains(&"report.html".to_string()) && third.contains(&"notes.txt".to_string()), "{third:?}");
    let summary: Value = serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    assert!(summary.get("params").is_none(), "summary.json is still the sweep's");
    assert!(err.contains("removed"), "{err}");
    // the demo again: the same set, nothing removed
    let o = servolab_bounded(&["demo", "--out", &s(&out)], None, HANG_LIMIT * 6);
    assert!(o.status.success());
    assert!(!String::from_utf8_lossy(&o.stderr).contains("removed"));
    assert_eq!(names(&out), third);
}

/// Two writers into one directory: while another holds the directory's lock (here the test,
/// as a run writing its set does), a sweep says so in one line and waits; it writes nothing
/// until the lock is released, then finishes normally.
#[test]
fn a_sweep_waits_for_another_run_writing_into_its_directory() {
    let d = tmpdir("sets-wait");
    let out = d.join("out");
    std::fs::create_dir_all(&out).unwrap();
    let f = write(&d, "two.toml", TWO);
    let lock = std::fs::File::open(&out).unwrap();
    lock.lock().unwrap();
    let mut child = spawn_logged(&d, &["sweep", &f, "--param", "controller.kd", "--values", "5,10", "--out", &s(&out)]);
    let start = Instant::now();
    let said = "another run is writing its files there; waiting for it to finish";
    while !log(&d, "stderr").contains(said) {
        assert!(child.try_wait().unwrap().is_none(), "it ended without waiting");
        assert!(start.elapsed() < Duration::from_secs(120), "it never said it waits");
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_millis(300));
    assert!(child.try_wait().unwrap().is_none(), "it did not wait for the lock");
    assert!(names(&out).is_empty(), "it wrote while another held the directory: {:?}", names(&out));
    drop(lock);
    let status = wait_within(&mut child, Duration::from_secs(120), "finish after the lock was released");
    let err = log(&d, "stderr");
    assert!(status.success(), "{err}");
    assert_eq!(err.matches(said).count(), 1, "{err}");
    assert!(out.join("summary.json").exists() && out.join("report.html").exists());
}

/// SIGINT while a sweep draws its plots (here 3 family charts, SVG and PNG, for each of 120
/// joints: minutes of plotting after a few seconds of runs): it stops at the next plot, writes
/// the report with the plots made by then and ends with exit 130 — and what it leaves is one
/// consistent set: the list names exactly the files there, none half-written (no temporary
/// left), summary.json whole with every variant.
#[test]
fn sigint_during_a_sweeps_plotting_stops_promptly_with_a_consistent_set() {
    let d = tmpdir("sets-plot-signal");
    let out = d.join("out");
    write(&d, "chain.urdf", &chain::chain_urdf(120));
    // a step of every joint: each one is a joint of interest
    let f = write(
        &d,
        "chain.toml",
        "model = \"chain.urdf\"\n[simulation]\nduration = 0.01\ndt = 1e-3\n[controller]\ntype = \"pd\"\nkp = 10.0\n\
         kd = 1.0\n[reference]\ntarget = 0.01\n",
    );
    let mut child = spawn_logged(&d, &["sweep", &f, "--param", "controller.kp", "--values", "5,10", "--out", &s(&out)]);
    // the plotting has begun once a few plots are in place (summary.json comes first)
    let start = Instant::now();
    let plots = |dir: &Path| {
        std::fs::read_dir(dir)
            .map_or(0, |r| r.flatten().filter(|e| e.file_name().to_string_lossy().ends_with(".png")).count())
    };
    while plots(&out) < 4 {
        assert!(child.try_wait().unwrap().is_none(), "it ended before plotting: {}", log(&d, "stderr"));
        assert!(start.elapsed() < Duration::from_secs(300), "no plot within 300 s");
        std::thread::sleep(Duration::from_millis(20));
    }
    let sent = Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(sent.success());
    let signalled = Instant::now();
    let status = wait_within(&mut child, Duration::from_secs(60), "stop plotting after SIGINT");
    // one chart (an SVG and a 900 × 500 PNG) takes well under a second; 30 s allow a loaded machine
    let stopped = signalled.elapsed();
    let err = log(&d, "stderr");
    assert_eq!(status.code(), Some(130), "{err}");
    assert!(err.contains("interrupted while plotting: all 2 variants finished"), "{err}");
    assert!(stopped < Duration::from_secs(30), "took {stopped:?} to stop");
    let there = names(&out);
    assert!(there.iter().all(|n| !n.ends_with(".tmp")), "a temporary left: {there:?}");
    let mut set: Vec<String> = there.iter().filter(|n| *n != ".servolab-files").cloned().collect();
    set.sort();
    assert_eq!(listed(&out), set, "the list and the directory differ");
    assert!(set.contains(&"report.html".to_string()) && set.contains(&"summary.json".to_string()));
    // it stopped early: far fewer than the 120 × 3 charts
    let pngs = set.iter().filter(|n| n.ends_with(".png")).count();
    assert!(pngs < 360, "{pngs} plots: it did not stop");
    // every chart whole: an SVG for each PNG
    for p in set.iter().filter(|n| n.ends_with(".png")) {
        assert!(set.contains(&p.replace(".png", ".svg")), "{p} without its SVG");
    }
    let v: Value = serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!((v["finished"].as_u64(), v["runs"].as_array().map(Vec::len)), (Some(2), Some(2)));
    assert!(std::fs::read_to_string(out.join("report.html")).unwrap().trim_end().ends_with("</html>"));
}

/// SIGINT on `run` ended the process with nothing written; SIGTERM the same. Now either stops
/// the run at its next control sample and writes what ran — the trace up to then, a summary
/// saying `interrupted` — with exit 130, as a divergence keeps its trace.
#[test]
fn sigint_and_sigterm_on_run_keep_the_trace_so_far() {
    let d = tmpdir("run-signal");
    // 200 s at dt = 1e-5 (20 million RK4 steps, the trace still at 1000 Hz): far longer than
    // the wait. At dt = 1e-4 the optimised test build simulated it in under the 1.5 s wait,
    // and the signal came while the finished run was being written.
    let f = write(&d, "long.toml", &single(&[("duration = 1.0", "duration = 200.0"), ("dt = 1e-4", "dt = 1e-5")]));
    for signal in ["-INT", "-TERM"] {
        let out = d.join(format!("out{signal}"));
        let (code, _, err) = signalled(&d, &["run", &f, "--out", &s(&out)], Duration::from_millis(1500), signal);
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
    let o = s(&out);
    let args = [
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
        &o,
    ];
    let (code, _, err) = signalled(&d, &args, Duration::from_millis(2500), "-TERM");
    assert_eq!(code, Some(130), "{err}");
    let v: Value = serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(v["interrupted"], true, "{err}");
    let finished = v["finished"].as_u64().unwrap();
    assert!(0 < finished && finished < 400, "finished {finished} of 400");
    assert_eq!(v["runs"].as_array().unwrap().len() as u64, finished);
}
