//! Outputs are whole or absent (issue 7): every file is written to a temporary and renamed,
//! so a run killed (SIGKILL: no handler runs) at any moment leaves, under a final name, only
//! complete files — byte for byte those of a run that was not killed. On Linux the temporary
//! has no name until it is complete (O_TMPFILE), so a kill leaves no temporary behind either
//! (issue 19).
//!
//! `servolab run` on a scenario with a 31 MB trace.csv and `servolab dynamics --output` with a
//! 37 MB output are each killed at a series of moments — spread over the writing (over the
//! run for `dynamics`, which writes once at its end), and on seeing a given file appear — each
//! into a fresh directory.

mod common;
use common::{example, tmpdir};

use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// The trace's record rate and duration: 200,001 rows of 8 columns, about 31 MB.
const RECORD_RATE: f64 = 10_000.0;
const DURATION: f64 = 20.0;

/// The longest any one run may take before the test calls it a hang.
const LIMIT: Duration = Duration::from_secs(30);

fn spawn(args: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_servolab"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("runs")
}

/// Waits for `child` (killing it and failing past [`LIMIT`]); its exit code (None: killed).
fn wait(child: &mut Child) -> Option<i32> {
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            return status.code();
        }
        if start.elapsed() > LIMIT {
            let _ = child.kill();
            panic!("hang: a run took more than {LIMIT:?}");
        }
        std::thread::sleep(Duration::from_millis(1));
    }
}

/// The names in `dir` (none if it does not exist).
fn names(dir: &Path) -> Vec<String> {
    match std::fs::read_dir(dir) {
        Ok(entries) => entries.flatten().map(|e| e.file_name().to_string_lossy().into_owned()).collect(),
        Err(_) => Vec::new(),
    }
}

/// A temporary name of the atomic writer (`servolab::output::write_atomic`):
/// `.NAME.XXXXXXXXXXXXXXXX.tmp` (or the old `.NAME.tmpPID`).
fn is_temporary(name: &str) -> bool {
    name.starts_with('.') && name.contains(".tmp")
}

/// Every file of `dir` under a final name, read.
fn finals(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    names(dir)
        .into_iter()
        .filter(|n| !is_temporary(n))
        .map(|n| (n.clone(), std::fs::read(dir.join(&n)).unwrap()))
        .collect()
}

/// Asserts that `name`'s bytes are a whole file of its kind: JSON parses, a CSV ends with a
/// newline and its last row has the header's columns (and, beside a summary.json, the rows
/// the summary's duration implies), SVG ends with `</svg>`, PNG with its IEND chunk, HTML
/// with `</html>`, JSON lines end with a newline and each line parses.
fn assert_whole(name: &str, bytes: &[u8], summary: Option<&Value>) {
    if name == ".servolab-files" {
        // the set's list (servolab::output::write_set): one file a line
        let t = String::from_utf8(bytes.to_vec()).unwrap();
        assert!(t.is_empty() || t.ends_with('\n'), "{name} is cut short");
        return;
    }
    let text = || std::str::from_utf8(bytes).unwrap_or_else(|_| panic!("{name} is not UTF-8"));
    match name.rsplit('.').next() {
        Some("json") => {
            serde_json::from_slice::<Value>(bytes).unwrap_or_else(|e| panic!("{name} does not parse: {e}"));
        }
        Some("csv") => {
            let t = text();
            assert!(t.ends_with('\n'), "{name} does not end with a newline");
            let mut lines = t.lines();
            let columns = lines.next().unwrap().split(',').count();
            let rows: Vec<&str> = lines.collect();
            assert_eq!(rows.last().unwrap().split(',').count(), columns, "{name}'s last row is cut");
            if let Some(s) = summary {
                let duration = s["runs"][0]["duration"].as_f64().unwrap();
                assert_eq!(rows.len(), (duration * RECORD_RATE).round() as usize + 1, "{name}'s rows vs summary.json");
            }
        }
        Some("svg") => assert!(text().trim_end().ends_with("</svg>"), "{name} is cut short"),
        Some("html") => assert!(text().trim_end().ends_with("</html>"), "{name} is cut short"),
        Some("png") => {
            let iend = [0, 0, 0, 0, b'I', b'E', b'N', b'D', 0xAE, 0x42, 0x60, 0x82];
            assert!(bytes.ends_with(&iend), "{name} does not end with IEND")
        }
        Some("jsonl") => {
            let t = text();
            assert!(t.ends_with('\n'), "{name} does not end with a newline");
            for (i, line) in t.lines().enumerate() {
                serde_json::from_str::<Value>(line).unwrap_or_else(|e| panic!("{name} line {}: {e}", i + 1));
            }
        }
        _ => panic!("unexpected output {name}"),
    }
}

/// Checks a killed run's directory against the complete run's files: everything under a
/// final name is whole and identical to the reference; returns (final files, temporaries).
fn check(dir: &Path, reference: &BTreeMap<String, Vec<u8>>, what: &str) -> (usize, usize) {
    let files = finals(dir);
    let summary = files.get("summary.json").map(|b| serde_json::from_slice::<Value>(b).unwrap());
    for (name, bytes) in &files {
        assert_whole(name, bytes, summary.as_ref());
        let want = reference.get(name).unwrap_or_else(|| panic!("{what}: unexpected file {name}"));
        if name == ".servolab-files" {
            // the same names; each line's device, inode and change time are those of its run
            let listed = |b: &[u8]| -> Vec<String> {
                String::from_utf8_lossy(b).lines().filter_map(|l| l.splitn(6, ' ').nth(5)).map(String::from).collect()
            };
            assert_eq!(listed(bytes), listed(want), "{what}: {name} lists other files");
            continue;
        }
        assert!(
            bytes == want,
            "{what}: {name} differs from the complete run's ({} vs {} bytes)",
            bytes.len(),
            want.len()
        );
    }
    let temps = names(dir).iter().filter(|n| is_temporary(n)).count();
    (files.len(), temps)
}

/// Runs `args(dir)` to the end into `dir`; returns its files, the time the output directory
/// (or file) first appeared, and the run's length.
fn reference_run(
    args: &dyn Fn(&Path) -> Vec<String>,
    dir: &Path,
    appears: &Path,
) -> (BTreeMap<String, Vec<u8>>, f64, f64) {
    let a = args(dir);
    let start = Instant::now();
    let mut child = spawn(&a.iter().map(String::as_str).collect::<Vec<_>>());
    let mut first = None;
    loop {
        if first.is_none() && appears.exists() {
            first = Some(start.elapsed().as_secs_f64());
        }
        if let Some(status) = child.try_wait().unwrap() {
            assert_eq!(status.code(), Some(0), "the complete run fails");
            break;
        }
        assert!(start.elapsed() < LIMIT, "hang");
        std::thread::sleep(Duration::from_micros(200));
    }
    let total = start.elapsed().as_secs_f64();
    (finals(dir), first.unwrap_or(0.0), total)
}

/// How a run is cut: a delay after it starts, a delay after the watched directory appears
/// (its writing starts), or as soon as a name starting with a prefix appears in it.
enum Cut {
    After(Duration),
    WritingFor(Duration),
    OnSeeing(&'static str),
}

/// Kills a run of `args(dir)` as `cut` says, then checks `dir`. Returns (whether it was
/// killed before it ended, final files, temporaries).
fn kill_and_check(
    args: &dyn Fn(&Path) -> Vec<String>,
    dir: &Path,
    watch: &Path,
    cut: &Cut,
    reference: &BTreeMap<String, Vec<u8>>,
) -> (bool, usize, usize) {
    let a = args(dir);
    let start = Instant::now();
    let mut child = spawn(&a.iter().map(String::as_str).collect::<Vec<_>>());
    let mut writing: Option<Instant> = None;
    loop {
        let now = match cut {
            Cut::After(d) => start.elapsed() >= *d,
            Cut::WritingFor(d) => {
                if writing.is_none() && watch.exists() {
                    writing = Some(Instant::now());
                }
                writing.is_some_and(|w| w.elapsed() >= *d)
            }
            Cut::OnSeeing(prefix) => names(watch).iter().any(|n| n.starts_with(prefix)),
        };
        if now || child.try_wait().unwrap().is_some() {
            break;
        }
        assert!(start.elapsed() < LIMIT, "hang");
        if !matches!(cut, Cut::OnSeeing(_)) {
            std::thread::sleep(Duration::from_micros(100));
        }
    }
    let _ = child.kill(); // SIGKILL; an error if it has ended already
    let killed = wait(&mut child).is_none();
    let what = match cut {
        Cut::After(d) => format!("killed {d:?} after the start"),
        Cut::WritingFor(d) => format!("killed {d:?} into the writing"),
        Cut::OnSeeing(p) => format!("killed on seeing {p}"),
    };
    let (files, temps) = check(dir, reference, &what);
    eprintln!("{what}: {}, {files} whole files, {temps} temporaries", if killed { "killed" } else { "had ended" });
    (killed, files, temps)
}

/// `n` delays spread from `from` to `to` seconds.
fn spread(from: f64, to: f64, n: usize) -> impl Iterator<Item = Duration> {
    (0..n).map(move |i| Duration::from_secs_f64(from + (to - from) * i as f64 / (n - 1) as f64))
}

#[test]
fn a_run_killed_at_any_moment_leaves_only_whole_files() {
    let root = tmpdir("kill-run");
    std::fs::copy(example("one-joint.toml"), root.join("one-joint.toml")).unwrap();
    let scenario = root.join("big.toml");
    std::fs::write(
        &scenario,
        format!(
            "model = \"one-joint.toml\"\n[simulation]\nduration = {DURATION:?}\ndt = 1e-4\nintegrator = \"rk4\"\n\
             control_rate = \"continuous\"\nrecord_rate = {RECORD_RATE:?}\n[controller]\ntype = \"pd\"\n\
             derivative = \"measurement\"\n[controller.tune]\nomega = 30.0\nzeta = 0.7\n[reference]\ntarget = 0.05\n"
        ),
    )
    .unwrap();
    let s = scenario.to_string_lossy().into_owned();
    let args = |dir: &Path| vec!["run".to_string(), s.clone(), "--out".into(), dir.to_string_lossy().into_owned()];

    // the complete run: its files, and when the output directory appears (the writing starts)
    let full = root.join("full");
    let (reference, writing, total) = reference_run(&args, &full, &full);
    assert!(reference.len() >= 9, "{:?}", reference.keys());
    assert!(reference["trace.csv"].len() > 25_000_000, "trace.csv is {} bytes", reference["trace.csv"].len());
    check(&full, &reference, "the complete run");
    eprintln!("complete run: {total:.3} s, writing from {writing:.3} s");

    // moments across the writing phase (timed from when the directory appears); then on
    // seeing each file
    let cuts: Vec<Cut> = spread(0.0, total - writing, 12)
        .map(Cut::WritingFor)
        .chain(
            [
                ".trace.csv.tmp",
                "trace.csv",
                "summary.json",
                "step_joint1.svg",
                "error_joint1.png",
                "voltage_joint1.svg",
            ]
            .into_iter()
            .map(Cut::OnSeeing),
        )
        .collect();
    let (mut killed, mut partial, mut with_temps) = (0, 0, Vec::new());
    for (i, cut) in cuts.iter().enumerate() {
        let dir = root.join(format!("kill{i:02}"));
        let (k, files, temps) = kill_and_check(&args, &dir, &dir, cut, &reference);
        killed += usize::from(k);
        partial += usize::from(k && files < reference.len());
        if temps > 0 {
            with_temps.push(dir.clone());
        } else if i > 0 {
            let _ = std::fs::remove_dir_all(&dir);
        }
    }
    // the test must have cut runs in the middle of their writing, not only before or after
    assert!(killed >= 10 && partial >= 5, "{killed} runs killed, {partial} with some outputs missing");
    // the temporaries are unnamed until they are complete (O_TMPFILE): only a kill between
    // naming one and its rename (microseconds) can leave one, hidden, which no run removes
    // (issue 19: the writer never removes a file it did not create)
    #[cfg(target_os = "linux")]
    assert!(with_temps.len() <= 2, "{} of {} kills left temporaries: {with_temps:?}", with_temps.len(), cuts.len());

    // the next run into a killed run's directory writes everything whole
    let dir = &root.join("kill00");
    let mut child = spawn(&args(dir).iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(wait(&mut child), Some(0));
    assert_eq!(check(dir, &reference, "the run after a kill").0, reference.len());
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn dynamics_output_killed_at_any_moment_is_whole_or_absent() {
    let root = tmpdir("kill-dynamics");
    // 20,000 Puma 560 states: about 37 MB of τ, D, C, g, q̈ out
    let mut input = String::new();
    for i in 0..20_000 {
        let v = |k: usize| ((i * 7 + k * 13) as f64 * 0.37).sin();
        let q: Vec<String> = (0..6).map(|k| format!("{:.6}", v(k))).collect();
        let qd: Vec<String> = (0..6).map(|k| format!("{:.6}", v(k + 6))).collect();
        let qdd: Vec<String> = (0..6).map(|k| format!("{:.6}", v(k + 12))).collect();
        input += &format!("{{\"q\":[{}],\"qd\":[{}],\"qdd\":[{}]}}\n", q.join(","), qd.join(","), qdd.join(","));
    }
    let states = root.join("states.jsonl");
    std::fs::write(&states, input).unwrap();
    let st = states.to_string_lossy().into_owned();
    let args = |dir: &Path| {
        let _ = std::fs::create_dir_all(dir);
        ["dynamics", "builtin:puma560", "--input", &st, "--output", &dir.join("out.jsonl").to_string_lossy()]
            .map(String::from)
            .to_vec()
    };
    let full: PathBuf = root.join("full");
    let (reference, written, total) = reference_run(&args, &full, &full.join("out.jsonl"));
    assert!(reference["out.jsonl"].len() > 25_000_000, "{} bytes", reference["out.jsonl"].len());
    check(&full, &reference, "the complete run");
    assert_eq!(reference["out.jsonl"].iter().filter(|&&b| b == b'\n').count(), 20_000);
    eprintln!("complete run: {total:.3} s, output in place at {written:.3} s");

    // most kills well before the output was in place in the reference run, a few after: a
    // loaded machine runs a later process faster or slower than the reference by a factor,
    // so "before" keeps a margin of 10 % of the writing time at least
    let cuts: Vec<Cut> =
        spread(0.1 * written, 0.9 * written, 6).chain(spread(written, 1.05 * total, 3)).map(Cut::After).collect();
    let (mut absent, mut whole) = (0, 0);
    for (i, cut) in cuts.iter().enumerate() {
        let dir = root.join(format!("kill{i:02}"));
        let (_, files, _) = kill_and_check(&args, &dir, &dir, cut, &reference);
        if files == 0 {
            absent += 1;
        } else {
            whole += 1;
        }
    }
    eprintln!("dynamics: {absent} kills left no output, {whole} a whole one");
    assert!(absent >= 2, "the kills must land before the output is in place ({absent} did)");
    let _ = std::fs::remove_dir_all(&root);
}
