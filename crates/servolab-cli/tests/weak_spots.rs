//! Issue 19's weak spots, each a bad input every path refuses up front (exit 2, one line
//! naming the key and what was expected) or a stated warning, where main ran on and failed
//! later, diverged, or said nothing: physically meaningless drive values, a control rate
//! slower than the run, a record rate moved onto the control grid, absurd step times, sine
//! frequencies and filter constants, initial states of 1e300.

#[path = "../../servolab/tests/common/chain.rs"]
mod chain;
mod common;
use common::{assert_bad_input, servolab_bounded, single, tmpdir, write, HANG_LIMIT};
use std::path::Path;

fn s(p: &Path) -> String {
    p.to_string_lossy().into_owned()
}

/// `examples/scenarios/one-joint.toml` with `(from, to)` replaced once.
fn one_joint(from: &str, to: &str) -> String {
    let t = std::fs::read_to_string(common::example("one-joint.toml")).unwrap();
    assert!(t.contains(from), "one-joint.toml has no {from:?}");
    t.replacen(from, to, 1)
}

fn run_bad(dir: &Path, name: &str, text: &str, needles: &[&str]) {
    let f = write(dir, name, text);
    let out = dir.join(format!("{name}.out"));
    let o = servolab_bounded(&["run", &f, "--out", &s(&out)], None, HANG_LIMIT);
    assert_bad_input(&o, needles);
    assert!(!out.exists(), "{name}: wrote {}", out.display());
}

/// R_a = 1e-300 loaded and then failed at run time with "torque not finite"; J_m = 1e10,
/// N = 1e4… any value a finite double holds was a drive. Now each field has a range
/// (`servolab::actuator::DRIVE_RANGES`, decades beyond real machines), applied by
/// `Drive::validate`, which every reader and every model built in code passes: a DH
/// table's drive, a drives file, a scenario's `[drives]` table, a sweep of `drives.*`.
#[test]
fn meaningless_drive_values_are_refused_naming_the_key_and_range() {
    let d = tmpdir("weak-drives");
    let cases = [
        ("resistance = 2.1", "resistance = 1e-300", "resistance", "1e-300"),
        ("torque_constant = 0.228", "torque_constant = 1e12", "torque_constant", "1e12"),
        ("back_emf = 0.228", "back_emf = 1e-9", "back_emf", "1e-9"),
        ("gear_ratio = 107.815", "gear_ratio = 1e9", "gear_ratio", "1e9"),
        ("gear_ratio = 107.815", "gear_ratio = -1e-5", "gear_ratio", "-1e-5"),
        ("rotor_inertia = 200e-6", "rotor_inertia = 1e10", "rotor_inertia", "1e10"),
        ("voltage_limit = 40.0", "voltage_limit = 1e300", "voltage_limit", "1e300"),
    ];
    for (k, (from, to, key, found)) in cases.iter().enumerate() {
        // the DH table's drive, loaded by `model`
        let model = write(&d, &format!("m{k}.toml"), &one_joint(from, to));
        let o = servolab_bounded(&["model", &model], None, HANG_LIMIT);
        assert_bad_input(&o, &[&format!("drive.{key}"), "the range of a physical drive", found]);
        // the same value as a scenario's [drives] table, run
        let text = single(&[]) + &format!("\n[drives]\n{to}\n");
        run_bad(&d, &format!("s{k}.toml"), &text, &[&format!("drives.{key}"), "range"]);
    }
    // a sweep's variant with a drive field in the meaningless range does not run (main ran it
    // into "torque not finite"): its error names the key, the other variant runs
    let f = write(&d, "ok.toml", &single(&[]));
    let out = d.join("sweep-out");
    let o = servolab_bounded(
        &["sweep", &f, "--param", "drives.resistance[1]", "--values", "2.1,1e-300", "--out", &s(&out), "--json"],
        None,
        HANG_LIMIT,
    );
    let j = common::json_of(&o);
    assert_eq!((j["completed"].as_u64(), j["invalid"].as_u64()), (Some(1), Some(1)), "{j}");
    let e = j["runs"][1]["error"].as_str().unwrap_or_default();
    assert!(e.contains("drives.joint1.resistance") && e.contains("[1e-6, 1e6] Ω") && e.contains("1e-300"), "{e}");
    assert!(j["runs"][1]["failure"].is_null(), "{j}");
    // the ranges' edges are drives: 1e-6 Ω and 1e5 are accepted
    let edge = write(&d, "edge.toml", &one_joint("resistance = 2.1", "resistance = 1e-6"));
    let o = servolab_bounded(&["model", &edge], None, HANG_LIMIT);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// A control rate of 0.5 Hz in a 1 s run held the first command for the whole run; a step at
/// t = 1e300 never came; a 1e300 Hz sine and a derivative filter of 1e300 s ran. Each is now
/// refused at its key (and the line, where the file writes it).
#[test]
fn absurd_rates_times_and_filters_are_refused() {
    let d = tmpdir("weak-timing");
    let cr = "control_rate = \"continuous\"";
    run_bad(
        &d,
        "slow-control.toml",
        &single(&[(cr, "control_rate = 0.5")]),
        &["simulation.control_rate", "1 / duration", "0.5 Hz", ":16"],
    );
    run_bad(
        &d,
        "late-step.toml",
        &single(&[("at = 0.0 ", "at = 1e300 ")]),
        &["reference.at", "at < duration", "1e300"],
    );
    run_bad(&d, "step-at-end.toml", &single(&[("at = 0.0 ", "at = 1.0 ")]), &["reference.at", ":32"]);
    let sine = "# sine_amplitude = 0.0 ";
    run_bad(
        &d,
        "fast-sine.toml",
        &single(&[(sine, "sine_amplitude = 1.0\nsine_frequency = 1e300\n#")]),
        &["disturbance.sine_frequency", "Nyquist", "5000 Hz"],
    );
    let pid = "derivative = \"measurement\"";
    for (name, tf, found) in [("filter-long.toml", "1e300", "1e300"), ("filter-2s.toml", "2.0", "2 s")] {
        let text = single(&[(pid, &format!("{pid}\nderivative_filter = {tf}"))]);
        run_bad(&d, name, &text, &["controller.derivative_filter", "≤ duration", found]);
    }
    // a filter of 1 ms in a 1 s run is fine
    let f = write(&d, "ok-filter.toml", &single(&[(pid, &format!("{pid}\nderivative_filter = 1e-3"))]));
    let o = servolab_bounded(&["run", &f, "--out", &s(&d.join("ok-out"))], None, HANG_LIMIT);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// record_rate = 300 Hz with the controller at 1000 Hz recorded at 333.3 Hz (every 3 control
/// periods) without a word; 5000 Hz recorded at 1000 Hz. Now a warning says the rate it
/// records at; a rate on the grid says nothing.
#[test]
fn a_record_rate_moved_onto_the_control_grid_is_said() {
    let d = tmpdir("weak-record");
    let cr = "control_rate = \"continuous\"";
    let rr = "record_rate = 1000.0";
    for (name, control, record, says) in [
        ("off-grid.toml", "1000", "300", "300 Hz is recorded as 333.333 Hz, every 3 control period"),
        ("above.toml", "1000", "5000", "5000 Hz is recorded as 1000 Hz, every 1 control period"),
        ("on-grid.toml", "1000", "250", ""),
    ] {
        let text = single(&[(cr, &format!("control_rate = {control}")), (rr, &format!("record_rate = {record}"))])
            .replace("duration = 1.0", "duration = 0.05");
        let f = write(&d, name, &text);
        let o = servolab_bounded(&["run", &f, "--out", &s(&d.join(format!("{name}.out")))], None, HANG_LIMIT);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(o.status.success(), "{name}: {err}");
        let warned: Vec<&str> = err.lines().filter(|l| l.contains("simulation.record_rate")).collect();
        if says.is_empty() {
            assert!(warned.is_empty(), "{name}: {err}");
        } else {
            assert_eq!(warned.len(), 1, "{name}: {err}");
            assert!(warned[0].starts_with("warning: ") && warned[0].contains(says), "{name}: {err}");
        }
    }
}

/// q̇(0) = 1e300 ran and was reported as a divergence (exit 1) — bad input, reported as a
/// failed run. Now |q(0)| ≤ 1e6 and |q̇(0)| ≤ 1e4 (`servolab::sim::MAX_INITIAL_Q`,
/// `MAX_INITIAL_QD`) are checked by `Setup::check`, which every run passes.
#[test]
fn initial_states_of_1e300_are_bad_input() {
    let d = tmpdir("weak-initial");
    let init = "# [initial] left out: q = 0 (inside the limits), q̇ = 0.";
    run_bad(&d, "qd.toml", &single(&[(init, "[initial]\nqd = 1e300")]), &["initial.qd", "1e4", "1e300", ":20"]);
    // a continuous joint has no limits to check q against: a torque-source joint turning forever
    let model = write(&d, "spin.toml", &common::torque_joint());
    let text = format!(
        "model = {model:?}\n[simulation]\nduration = 0.1\n[initial]\nq = 1e300\n[controller]\ntype = \"pd\"\n\
         kp = 10.0\nkd = 1.0\n[reference]\ntarget = 0.0\n"
    );
    let f = write(&d, "q.toml", &text);
    let o = servolab_bounded(&["run", &f, "--out", &s(&d.join("q.out"))], None, HANG_LIMIT);
    assert_bad_input(&o, &["initial.q", "1e300"]);
}

/// A script of `n` records on the planar arm, each after a jog of joint 1 (back and forth):
/// `teach`'s wall time [s] and the program's points.
fn teach_script(dir: &Path, n: usize) -> (f64, usize) {
    let script: String = (0..n).map(|i| if i % 2 == 0 { "j1 +\nrecord\n" } else { "j1 -\nrecord\n" }).collect();
    let out = dir.join(format!("p{n}.toml"));
    let _ = std::fs::remove_file(&out);
    let start = std::time::Instant::now();
    let o = servolab_bounded(
        &["teach", "builtin:planar2", "--out", &s(&out)],
        Some(script.as_bytes()),
        std::time::Duration::from_secs(120),
    );
    let t = start.elapsed().as_secs_f64();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&out).unwrap();
    (t, text.matches("[[points]]").count())
}

/// 800 records took 25 s (optimized build): every record wrote the whole program as text,
/// read it back (its names compared pairwise: O(n²) per record) and saved it to disk. Now a
/// record checks its own point and the program's timing, names are looked up in a map, and a
/// script's buffered lines are saved once before the session waits: twice the points may take
/// at most 3× the time (O(n²) would be 4×, main's was 6×), the best of three runs each,
/// alternated.
#[test]
fn teach_scales_with_the_points() {
    let d = tmpdir("weak-teach");
    // 800 points on main took 25 s; here they are a small part of a process's start-up, so
    // the ratio is taken at 2000 and 4000 points, where the recording dominates
    let (t, n) = teach_script(&d, 800);
    assert_eq!(n, 800);
    assert!(t < 10.0, "800 points took {t:.2} s");
    let (mut small, mut large) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..3 {
        let (t, n) = teach_script(&d, 2000);
        assert_eq!(n, 2000);
        small = small.min(t);
        let (t, n) = teach_script(&d, 4000);
        assert_eq!(n, 4000);
        large = large.min(t);
    }
    eprintln!("teach: 800 points {t:.2} s; 2000 points {small:.2} s, 4000 points {large:.2} s ({:.2}×)", large / small);
    assert!(large < 3.0 * small, "2000 points {small:.2} s, 4000 points {large:.2} s");
}

/// A sweep kept every variant's resolved scenario whatever the model's size (1000 variants of
/// a 200-joint chain: 1.65 GB), and a 10⁵-variant grid of one ran for hours. Now a sweep is
/// bounded by bytes (`servolab::study::sweep::MAX_SWEEP_BYTES`, 2 GiB, estimated from the
/// model's joints and the traces kept) and refused before any variant runs.
#[test]
fn a_sweep_past_its_memory_bound_is_refused_before_it_runs() {
    let d = tmpdir("weak-sweep-bytes");
    write(&d, "chain.urdf", &chain::chain_urdf(200));
    let f = write(&d, "chain.toml", &chain::chain_scenario("chain.urdf"));
    let out = d.join("out");
    let o = servolab_bounded(
        &["sweep", &f, "--param", "controller.kp", "--values", "1:10:100000", "--out", &s(&out)],
        None,
        HANG_LIMIT,
    );
    // 10⁵ × (2 KiB + 200 × 2 KiB) ≈ 38.3 GiB (sweep_bytes' constants)
    assert_bad_input(&o, &["--values", "2 GiB", "100000 variants of 200 joints", "38.3 GiB"]);
    assert!(!out.exists());
}

/// Extreme numbers in text: a plant at ω = 10⁷ rad/s printed "rise 0.0000 s" and poles as
/// "-7000000.00000-7141428.42854j"; values outside 1e-4 … 1e6 are now in scientific notation
/// (`servolab::format::format_fixed`), the others as before.
#[test]
fn extreme_numbers_in_text_are_scientific() {
    let o = servolab_bounded(
        &["tune", "--inertia", "1e-7", "--damping", "1e-9", "--gain", "1e9", "--omega", "1e7", "--zeta", "0.7"],
        None,
        HANG_LIMIT,
    );
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(!out.contains("0.0000 s"), "{out}");
    // rise time of ζ = 0.7 at ω = 1e7: 2.1e-7 s (the exact rule); the poles −ζω ± jω√(1−ζ²)
    assert!(out.contains("rise 2.") && out.contains("e-7 s"), "{out}");
    assert!(out.contains("poles: -7e6-7.14143e6j (ω_n 1e7, ζ 0.7000)"), "{out}");
    assert!(out.lines().all(|l| l.len() < 400), "{out}");
    // ordinary values keep their fixed decimals
    let o = servolab_bounded(
        &["tune", "--inertia", "1", "--damping", "1", "--gain", "1", "--omega", "10", "--zeta", "0.7"],
        None,
        HANG_LIMIT,
    );
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("poles: -7.00000-7.14143j (ω_n 10.0000, ζ 0.7000)"), "{out}");
}
