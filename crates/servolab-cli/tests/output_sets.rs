//! Issue 19, "an output set that mixes files of two runs": `run`, `compare` and `playback`
//! wrote one locked set (`servolab::output::write_set`), but `sweep`, `montecarlo`, `demo`,
//! `couple` and `tune --plot` wrote file by file — a second sweep with fewer joints left the
//! first's family plots beside its own, a demo into a sweep's directory kept the sweep's
//! plots, two sweeps into one directory interleaved their files, and Ctrl-C during a sweep's
//! plotting left a directory no list described. Every writer now writes one
//! `servolab::output::OutputSet`.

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

/// A sweep of every moving joint then one of joint 1 only into the same directory: main left
/// the first sweep's joint-2 family plots beside the second's files, exit 0, no word. Now
/// the second removes them (and says so), keeps a file of the user's (and names it), and a
/// demo into that directory afterwards leaves none of the sweep's files.
#[test]
fn a_second_sweep_or_a_demo_into_a_sweeps_directory_leaves_nothing_of_the_first() {
    let d = tmpdir("sets-sweep");
    let out = d.join("out");
    let f = write(&d, "two.toml", TWO);
    let sweep = |extra: &[&str]| {
        let mut args = vec!["sweep", &f, "--param", "controller.kd", "--values", "5,10", "--out"];
        let o = s(&out);
        args.push(&o);
        args.extend_from_slice(extra);
        servolab_bounded(&args, None, HANG_LIMIT * 3)
    };
    let o = sweep(&[]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let first = names(&out);
    assert!(first.iter().any(|n| n.starts_with("family_q_") && n.contains("joint2")), "{first:?}");
    std::fs::write(out.join("notes.txt"), "mine").unwrap();

    let o = sweep(&["--joint", "1"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let second = names(&out);
    assert!(second.iter().all(|n| !n.contains("joint2")), "the first sweep's joint-2 plots: {second:?}");
    assert!(second.iter().any(|n| n.starts_with("family_q_") && n.contains("joint1")), "{second:?}");
    assert!(err.contains("removed") && err.contains("of the previous run"), "{err}");
    assert!(err.contains("also holds 1 file(s) this run did not write (notes.txt)"), "{err}");
    assert_eq!(std::fs::read_to_string(out.join("notes.txt")).unwrap(), "mine");
    // the list names exactly the set's files: everything there but the user's and the list
    let mut set: Vec<String> =
        second.iter().filter(|n| *n != "notes.txt" && *n != ".servolab-files").cloned().collect();
    set.sort();
    assert_eq!(listed(&out), set);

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
    let stderr = std::fs::File::create(d.join("stderr")).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_servolab"))
        .args(["sweep", &f, "--param", "controller.kd", "--values", "5,10", "--out", &s(&out)])
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(stderr)
        .spawn()
        .unwrap();
    let start = Instant::now();
    let said = "another run is writing its files there; waiting for it to finish";
    while !std::fs::read_to_string(d.join("stderr")).unwrap().contains(said) {
        assert!(child.try_wait().unwrap().is_none(), "it ended without waiting");
        assert!(start.elapsed() < Duration::from_secs(120), "it never said it waits");
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_millis(300));
    assert!(child.try_wait().unwrap().is_none(), "it did not wait for the lock");
    assert!(names(&out).is_empty(), "it wrote while another held the directory: {:?}", names(&out));
    drop(lock);
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > Duration::from_secs(120) {
            let _ = child.kill();
            panic!("did not finish after the lock was released");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let err = std::fs::read_to_string(d.join("stderr")).unwrap();
    assert!(status.success(), "{err}");
    assert_eq!(err.matches(said).count(), 1, "{err}");
    assert!(out.join("summary.json").exists() && out.join("report.html").exists());
}

/// A chain of `n` revolute joints (URDF), each link 0.5 kg.
fn chain(n: usize) -> String {
    let mut urdf = String::from("<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n<link name=\"l0\"/>\n");
    for k in 1..=n {
        urdf += &format!(
            "<joint name=\"j{k}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{k}\"/><origin xyz=\"0 0 0.1\"/>\
             <axis xyz=\"0 1 0\"/><limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"2\"/></joint>\n<link name=\"l{k}\">\
             <inertial><mass value=\"0.5\"/><inertia ixx=\"1e-3\" ixy=\"0\" ixz=\"0\" iyy=\"1e-3\" iyz=\"0\" izz=\"1e-3\"/>\
             </inertial></link>\n",
            k - 1
        );
    }
    urdf + "</robot>\n"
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
    write(&d, "chain.urdf", &chain(120));
    // a step of every joint: each one is a joint of interest
    let f = write(
        &d,
        "chain.toml",
        "model = \"chain.urdf\"\n[simulation]\nduration = 0.01\ndt = 1e-3\n[controller]\ntype = \"pd\"\nkp = 10.0\n\
         kd = 1.0\n[reference]\ntarget = 0.01\n",
    );
    let stderr = std::fs::File::create(d.join("stderr")).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_servolab"))
        .args(["sweep", &f, "--param", "controller.kp", "--values", "5,10", "--out", &s(&out)])
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(stderr)
        .spawn()
        .unwrap();
    // the plotting has begun once a few plots are in place (summary.json comes first)
    let start = Instant::now();
    let plots = |dir: &Path| {
        std::fs::read_dir(dir)
            .map_or(0, |r| r.flatten().filter(|e| e.file_name().to_string_lossy().ends_with(".png")).count())
    };
    while plots(&out) < 4 {
        assert!(
            child.try_wait().unwrap().is_none(),
            "it ended before plotting: {}",
            std::fs::read_to_string(d.join("stderr")).unwrap()
        );
        assert!(start.elapsed() < Duration::from_secs(300), "no plot within 300 s");
        std::thread::sleep(Duration::from_millis(20));
    }
    let sent = Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(sent.success());
    let signalled = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if signalled.elapsed() > Duration::from_secs(60) {
            let _ = child.kill();
            panic!("still plotting 60 s after SIGINT");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    // one chart (an SVG and a 900 × 500 PNG) takes well under a second; 30 s allow a loaded machine
    let stopped = signalled.elapsed();
    let err = std::fs::read_to_string(d.join("stderr")).unwrap();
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
