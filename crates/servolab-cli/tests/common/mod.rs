//! Helpers the CLI test files share: run the binary, temporary directories, example paths,
//! and the bad-input assertion (exit 2, one line, no panic).
#![allow(dead_code)] // each test file uses its own subset

#[path = "../../../servolab/tests/common/dh.rs"]
mod dh;

use serde_json::Value;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Runs `servolab ARGS…` and collects its output.
pub fn servolab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_servolab")).args(args).output().expect("runs")
}

/// How long a run of the binary may take in [`servolab_bounded`] before it counts as a hang.
pub const HANG_LIMIT: Duration = Duration::from_secs(20);

/// Runs `servolab ARGS…` with `stdin` on its standard input (`None`: an empty, closed
/// stdin), and fails with "hang" — after killing it — when it runs longer than `limit`.
/// Threads drain stdout and stderr, so a chatty run cannot block on a full pipe.
pub fn servolab_bounded(args: &[&str], stdin: Option<&[u8]>, limit: Duration) -> Output {
    servolab_bounded_env(args, &[], stdin, limit)
}

/// [`servolab_bounded`] with the variables `env` (name, value) set for the child.
pub fn servolab_bounded_env(args: &[&str], env: &[(&str, &str)], stdin: Option<&[u8]>, limit: Duration) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_servolab"))
        .args(args)
        .envs(env.iter().copied())
        .stdin(if stdin.is_some() { Stdio::piped() } else { Stdio::null() })
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("runs");
    let feed = child.stdin.take().zip(stdin.map(<[u8]>::to_vec));
    // a run that stops reading its stdin ends the write with an error, which is fine
    let writer = std::thread::spawn(move || feed.map(|(mut pipe, bytes)| pipe.write_all(&bytes)));
    let drain = |pipe: Option<Box<dyn Read + Send>>| {
        std::thread::spawn(move || {
            let mut buf = Vec::new();
            if let Some(mut p) = pipe {
                let _ = p.read_to_end(&mut buf);
            }
            buf
        })
    };
    let stdout = drain(child.stdout.take().map(|p| Box::new(p) as Box<dyn Read + Send>));
    let stderr = drain(child.stderr.take().map(|p| Box::new(p) as Box<dyn Read + Send>));
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("waits") {
            break status;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("hang: `servolab {}` ran longer than {limit:?} and was killed", args.join(" "));
        }
        std::thread::sleep(Duration::from_millis(2));
    };
    let _ = writer.join();
    Output { status, stdout: stdout.join().unwrap_or_default(), stderr: stderr.join().unwrap_or_default() }
}

/// A path relative to the repository's root, e.g. `repo("examples/urdf/ur5_robot.urdf")`.
pub fn repo(p: &str) -> String {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).join(p).to_string_lossy().into_owned()
}

/// A scenario under `examples/scenarios`.
pub fn example(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios").join(name).to_string_lossy().into_owned()
}

/// A fresh, empty temporary directory for this test process.
pub fn tmpdir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("servolab-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Writes `text` to `dir/name` and returns the path.
pub fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_string_lossy().into_owned()
}

/// The JSON on stdout of a successful run.
pub fn json_of(out: &Output) -> Value {
    assert!(out.status.success(), "exit {:?}: {}", out.status.code(), String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

/// Asserts exit code 2, one error line on stderr (notes and warnings aside) containing every
/// `needle`, and no panic.
pub fn assert_bad_input(out: &Output, needles: &[&str]) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "expected exit 2, got {:?}; stderr: {err}", out.status.code());
    assert!(!err.contains("panicked"), "panic: {err}");
    let lines: Vec<&str> = err.lines().filter(|l| !l.starts_with("note:") && !l.starts_with("warning:")).collect();
    assert_eq!(lines.len(), 1, "expected one error line, got: {err}");
    for n in needles {
        assert!(err.contains(n), "stderr {err:?} does not mention {n:?}");
    }
}

/// A DH model: one link on a torque source (no drive, no effort limit) turning about the
/// vertical, so gravity does nothing (for runs that must diverge or finish on their gains).
pub fn torque_joint() -> String {
    dh::vertical_arm("torque-joint", "", "")
}

/// `examples/scenarios/single-joint.toml` (1 s, dt 1e-4, RK4, continuous control, trace at
/// 1000 Hz, a PD loop tuned on the Puma's joint-2 drive) with its model path made absolute
/// and each `(from, to)` replaced once.
pub fn single(subs: &[(&str, &str)]) -> String {
    let mut t = std::fs::read_to_string(example("single-joint.toml"))
        .unwrap()
        .replace("model = \"one-joint.toml\"", &format!("model = {:?}", example("one-joint.toml")));
    for (from, to) in subs {
        assert!(t.contains(from), "single-joint.toml has no {from:?}");
        t = t.replacen(from, to, 1);
    }
    t
}

/// Linux's `struct rusage` (x86_64 and aarch64: two `timeval`s, then 14 `long`s, the first
/// `ru_maxrss` [kB]).
#[repr(C)]
struct Rusage {
    utime: [i64; 2],
    stime: [i64; 2],
    maxrss: i64,
    rest: [i64; 13],
}

extern "C" {
    fn getrusage(who: i32, usage: *mut Rusage) -> i32;
}

/// The largest peak RSS of the children waited for so far [kB] (`ru_maxrss` of
/// `getrusage(RUSAGE_CHILDREN)`): a test that reads it runs alone in its binary, its smaller
/// runs first.
pub fn children_peak_kb() -> i64 {
    let mut r = Rusage { utime: [0; 2], stime: [0; 2], maxrss: 0, rest: [0; 13] };
    // SAFETY: getrusage writes one struct rusage, which `Rusage` lays out
    assert_eq!(unsafe { getrusage(-1, &mut r) }, 0, "getrusage(RUSAGE_CHILDREN)");
    r.maxrss
}
