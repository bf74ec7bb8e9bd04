//! The controller comparison from the library (`servolab::study::compare`, presented by
//! `servolab::report::compare`): the runs of a small comparison — PID and computed torque on
//! the Puma's 1 s quintic of examples/tracking.toml at speeds 1 and 2 — their structure, the
//! findings and tables, the files; two physics facts; cancelling; bad input.

use servolab::report::compare::{compare_json, files, metrics_table, sweep_table, table_text};
use servolab::scenario::ControllerKind::{self, ComputedTorque, Pid};
use servolab::scenario::{parse_scenario, parse_scenario_as};
use servolab::study::compare::{
    check_tuned, compare, compare_text, error_finding, parse_controllers, parse_speeds, run_count, saturation_findings,
    speed_finding, Comparison, NOT_RUN,
};
use std::path::Path;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// examples/tracking.toml without its 0.5 s settle: the 1 s move only.
const TRACKING: &str = r#"
name = "tracking"
model = "builtin:puma560"
[simulation]
duration = 1.0
dt = 1e-4
integrator = "rk4"
control_rate = 1000.0
[initial]
q = [0.0, 0.7853981633974483, -3.141592653589793, 0.0, 0.7853981633974483, 0.0]
[controller]
type = "pid"
[controller.tune]
omega = 40.0
zeta = 1.0
[reference]
type = "quintic"
duration = 1.0
target = [0.5, 0.4853981633974483, -2.641592653589793, 0.0, 0.7853981633974483, 0.0]
"#;

const KINDS: [ControllerKind; 2] = [Pid, ComputedTorque];

fn max_error(c: &Comparison, kind: ControllerKind, speed: f64) -> f64 {
    c.get(kind, speed).and_then(|r| r.outcome.as_ref().ok()).map(|t| t.metrics.max_error).expect("a run")
}

#[test]
fn pid_and_computed_torque_at_speeds_one_and_two() {
    let c = compare_text(TRACKING, Path::new("."), &KINDS, &[2.0, 1.0, 2.0]).expect("the comparison");
    // the structure: each speed (ascending, no repeat) under each controller, in order
    assert_eq!(c.kinds, KINDS);
    assert_eq!(c.speeds, [1.0, 2.0]);
    assert_eq!(c.runs.len(), run_count(2, &[1.0, 2.0]));
    let order: Vec<(ControllerKind, f64)> = c.runs.iter().map(|r| (r.kind, r.speed)).collect();
    assert_eq!(order, [(Pid, 1.0), (ComputedTorque, 1.0), (Pid, 2.0), (ComputedTorque, 2.0)]);
    assert_eq!(c.finished(), 4);
    assert!(c.runs.iter().all(|r| r.completed() && r.status() == "ok" && !r.interrupted));
    for speed in [1.0, 2.0] {
        for kind in KINDS {
            let r = c.get(kind, speed).expect("every controller at every speed");
            assert_eq!(r.scenario.controller.kind, kind);
            // the same path, `speed` times as fast
            assert!((r.move_time() - 1.0 / speed).abs() < 1e-12, "{}", r.move_time());
            // only the speed-1 runs keep their traces
            let samples = r.outcome.as_ref().unwrap().output.trace.len();
            assert_eq!(samples > 0, speed == 1.0, "{} at {speed}×: {samples} samples", kind.name());
        }
    }
    assert!(c.get(Pid, 4.0).is_none());
    assert_eq!(c.at_one().len(), 2);
    assert_eq!(c.sweep().len(), 4);
    assert_eq!(c.base().name, "tracking");

    // computed torque with the exact model cancels the coupling, Coriolis and gravity torques
    // that PID sees only as a disturbance: it tracks the same path far better
    let (pid, ct) = (max_error(&c, Pid, 1.0), max_error(&c, ComputedTorque, 1.0));
    assert!(ct < pid / 10.0, "computed torque {ct} rad, PID {pid} rad");
    // twice as fast, the disturbance (∝ q̈ and q̇², ×4) grows while PID's loop stays as it
    // was (the same ω): its error grows
    let pid2 = max_error(&c, Pid, 2.0);
    assert!(pid2 > 1.5 * pid, "PID at 2×: {pid2} rad, at 1×: {pid} rad");

    // the findings
    let e = error_finding(&c);
    assert!(e.starts_with("Largest joint error at speed 1: pid ") && e.contains("computed-torque"), "{e}");
    let sat = saturation_findings(&c);
    assert_eq!(sat.len(), 2, "{sat:?}");
    assert!(sat[0].starts_with("pid ") && sat[1].starts_with("computed-torque "), "{sat:?}");
    let s2 = speed_finding(&c, 2.0);
    assert!(s2.starts_with("at 2× speed ") && s2.contains("largest errors pid "), "{s2}");

    // the tables: one row per controller at speed 1, one per run of the sweep
    let m = metrics_table(&c);
    assert_eq!(m.rows.len(), 2);
    assert_eq!(m.rows[0][0], "pid");
    assert_eq!(m.rows[1][0], "computed-torque");
    assert!(m.rows.iter().all(|r| r.len() == m.headers.len() && r.last().unwrap() == "yes"));
    assert!(m.headers.contains(&"peak command [V]".to_string()), "{:?}", m.headers);
    assert_eq!(sweep_table(&c).rows.len(), 4);
    let text = table_text(&m);
    assert_eq!(text.lines().count(), 3, "{text}");
    assert!(text.lines().next().unwrap().contains("peak u [V]"), "{text}");

    // compare.json and the files
    let v = compare_json(&c);
    assert_eq!(v["runs"], 4);
    assert_eq!(v["finished"], 4);
    assert_eq!(v["interrupted"], false);
    assert_eq!(v["controllers"].as_array().unwrap().len(), 2);
    assert_eq!(v["controllers"][1]["controller"], "computed-torque");
    // each run that ran carries `servolab run`'s run object and its design warnings
    assert_eq!(v["controllers"][0]["run"]["name"], "pid");
    assert!(v["controllers"][0]["run"]["joints"].as_array().is_some_and(|j| !j.is_empty()));
    assert!(v["controllers"][0]["warnings"].is_array());
    assert_eq!(v["speeds"].as_array().unwrap().len(), 4);
    assert_eq!(v["speeds"][3]["speed"], 2.0);
    let out = files(&c).expect("the files");
    let names: Vec<&str> = out.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names.first(), Some(&"compare.json"));
    assert_eq!(names.last(), Some(&"report.html"));
    for n in ["trace_pid.csv", "trace_computed-torque.csv", "speed_max_error.svg", "speed_peak_voltage.png"] {
        assert!(names.contains(&n), "{n} missing in {names:?}");
    }
    // two overlays (error, command) per joint, each as SVG and PNG
    assert_eq!(names.iter().filter(|n| n.starts_with("error_") || n.starts_with("voltage_")).count(), 6 * 2 * 2);
    let html = String::from_utf8(out.last().unwrap().1.clone()).unwrap();
    assert!(html.contains("servolab compare — tracking") && html.contains("Speed sweep"));

    // d_k over time: a per-joint overlay of the controllers, and the trace's d_k is the
    // signal whose largest |·| is max_disturbance (the same samples: equal exactly)
    assert_eq!(names.iter().filter(|n| n.starts_with("disturbance_")).count(), 6 * 2);
    for r in c.at_one() {
        let o = &r.outcome.as_ref().unwrap().output;
        for k in 0..6 {
            let d = &o.trace.disturbance[k];
            assert_eq!(d.len(), o.trace.len());
            let m = d.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            assert_eq!(m, o.max_disturbance[k], "{} joint {}", r.kind.name(), k + 1);
        }
    }
    let chart = servolab::report::compare::disturbance_overlay(&c, 1);
    assert_eq!(chart.series.len(), 2);
    assert_eq!(chart.series[0].label, "pid");
    assert_eq!(chart.y_label, "disturbance d_k [N\u{b7}m]");
    std::fs::write(std::env::temp_dir().join("servolab-compare-dk.png"), chart.png(900, 520).unwrap()).unwrap();
}

#[test]
fn a_cancelled_comparison_marks_every_run_not_run_and_reports_progress() {
    let cancel = AtomicBool::new(true);
    let calls = AtomicUsize::new(0);
    let progress = || {
        calls.fetch_add(1, Ordering::Relaxed);
    };
    let resolve = |kind| parse_scenario_as(TRACKING, Path::new("."), kind);
    let c = compare(&resolve, &KINDS, &[2.0], Some(&progress), &cancel).expect("the comparison");
    assert_eq!(c.runs.len(), 4);
    assert_eq!(c.finished(), 0);
    assert_eq!(calls.load(Ordering::Relaxed), 0, "no run started, none finished");
    for r in &c.runs {
        assert!(r.interrupted && !r.completed());
        assert_eq!(r.outcome.as_ref().err().map(String::as_str), Some(NOT_RUN));
        assert_eq!(r.status(), "interrupted before it started");
    }
    assert_eq!(compare_json(&c)["interrupted"], true);
    assert!(error_finding(&c).contains("pid not run (interrupted)"));
}

#[test]
fn bad_lists_and_given_gains_are_input_errors() {
    assert_eq!(parse_controllers("pid, computed-torque").unwrap(), KINDS);
    let e = parse_controllers("pid,foo").unwrap_err().to_string();
    assert!(e.starts_with("--controllers: unknown controller 'foo'; expected one of "), "{e}");
    assert_eq!(parse_controllers("pid,pid").unwrap_err().to_string(), "--controllers: 'pid' is given twice");
    assert!(parse_controllers("pid,,pd").is_err());
    assert_eq!(parse_speeds("1:4:4").unwrap(), [1.0, 2.0, 3.0, 4.0]);
    let e = parse_speeds("1,-2").unwrap_err().to_string();
    assert!(e.starts_with("--speeds '1,-2': expected speed factors > 0"), "{e}");
    assert!(parse_speeds("0.1:5:51").is_err(), "at most 50 factors");
    let e = compare_text(TRACKING, Path::new("."), &[], &[1.0]).err().expect("no controller").to_string();
    assert_eq!(e, "--controllers: expected at least one controller type");

    // given gains fit one controller only
    let given = TRACKING.replace("[controller.tune]\nomega = 40.0\nzeta = 1.0\n", "kp = 100.0\nkd = 5.0\nki = 0.0\n");
    let s = parse_scenario(&given, Path::new(".")).expect("the scenario with given gains");
    let e = check_tuned(&s, "given.toml").unwrap_err().to_string();
    assert!(e.starts_with("given.toml: expected the gains tuned"), "{e}");
    let e = compare_text(&given, Path::new("."), &KINDS, &[1.0]).err().expect("given gains").to_string();
    assert!(e.starts_with("tracking (as 'pid'): expected the gains tuned"), "{e}");
    // a scenario that does not resolve names the controller
    let bad = TRACKING.replace("omega = 40.0", "omega = -1.0");
    let e = compare_text(&bad, Path::new("."), &KINDS, &[1.0]).err().expect("a bad design");
    assert_eq!(e.to_string(), "controller 'pid'");
    assert!(std::error::Error::source(&e).is_some());
}
