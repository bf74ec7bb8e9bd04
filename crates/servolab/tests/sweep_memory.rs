//! Issue 19, bug 5: "sweep memory ignores model size (each variant keeps a whole scenario;
//! 1000 variants of a 200-joint chain: 1.65 GB) — keep the overrides, not copies, and bound
//! by bytes". A variant's result now keeps its overrides ([`Variant::params`]) and what the
//! reports read of its scenario ([`VariantSetup`]), not the scenario (the whole model); the
//! scenario is rebuilt from the base text and the overrides when needed
//! ([`variant_scenario`]). The bytes a result keeps are counted exactly with the counting
//! allocator, on the calling thread, as a sweep's worker makes them ([`run_variant`]).

#[path = "common/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::usage;

use servolab::study::sweep::{
    grid, run_variant, sweep_bytes, variant_scenario, Variant, VariantSetup, VARIANT_BYTES_FIXED,
    VARIANT_BYTES_PER_JOINT,
};
use std::path::Path;

#[path = "common/chain.rs"]
mod chain;

/// A chain of `n` revolute joints written to `dir` ([`chain::chain_urdf`]) and its PD
/// scenario that moves no joint ([`chain::chain_scenario`]).
fn chain(dir: &Path, n: usize) -> String {
    std::fs::write(dir.join(format!("chain{n}.urdf")), chain::chain_urdf(n)).unwrap();
    chain::chain_scenario(&format!("chain{n}.urdf"))
}

/// The bytes one finished variant keeps (its result without a trace, as a sweep keeps the
/// variants it does not plot), over `count` variants of an `n`-joint chain.
fn kept_per_variant(dir: &Path, n: usize, count: usize) -> f64 {
    let text = chain(dir, n);
    let variants: Vec<Variant> = grid(&[("controller.kp".into(), (1..=count).map(|k| k as f64).collect())]);
    // once unwatched: what a first run initialises for good is not a result's
    run_variant(&text, dir, &variants[0], false).unwrap();
    let (kept, u) = usage(|| variants.iter().map(|v| run_variant(&text, dir, v, false)).collect::<Vec<_>>());
    assert!(kept.iter().all(Result::is_ok));
    u.retained as f64 / count as f64
}

/// main kept 8.3 KB per joint and variant (its own estimate's measurement: 1000 variants of a
/// 200-joint chain, 1.65 GB); a result now keeps its summary rows and an empty trace's
/// per-joint headers. Measured exactly, on chains of 50 and 200 joints: the bytes per joint
/// are the same on both (the model's size no longer multiplies a copy of the model), under
/// [`VARIANT_BYTES_PER_JOINT`] (so [`sweep_bytes`], which refuses a sweep past 2 GiB, bounds
/// what is kept rather than underestimating it) and under a quarter of main's.
#[test]
fn a_variant_keeps_its_overrides_and_rows_not_a_copy_of_the_model() {
    let dir = std::env::temp_dir().join(format!("servolab-sweep-memory-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let small = kept_per_variant(&dir, 50, 20);
    let large = kept_per_variant(&dir, 200, 20);
    let (per_joint_small, per_joint_large) = (small / 50.0, large / 200.0);
    eprintln!(
        "kept per variant: 50 joints {small:.0} B ({per_joint_small:.0} B/joint), 200 joints {large:.0} B \
         ({per_joint_large:.0} B/joint); estimate {VARIANT_BYTES_FIXED} + n × {VARIANT_BYTES_PER_JOINT} B"
    );
    for (n, kept) in [(50.0, small), (200.0, large)] {
        assert!(kept <= VARIANT_BYTES_FIXED + n * VARIANT_BYTES_PER_JOINT, "{n} joints: {kept} B kept");
    }
    // linear in n, the same bytes per joint within 25 % (the fixed part spread over 50 joints)
    assert!((per_joint_large / per_joint_small - 1.0).abs() < 0.25, "{per_joint_small} vs {per_joint_large}");
    assert!(per_joint_large < 8300.0 / 4.0, "{per_joint_large} B per joint and variant (main: 8.3 KB)");
    // 1000 variants of the 200-joint chain, the CLI's ten plotted traces: ≈ 0.3 GB, not 2 GB
    let text = chain(&dir, 200);
    let base = servolab::scenario::parse_scenario(&text, &dir).unwrap();
    let estimate = sweep_bytes(&base, 1000, 10);
    assert!(estimate < 0.5e9, "{estimate}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// What a result keeps of its scenario is what the reports read of it, and the scenario comes
/// back whole from the text and the overrides.
#[test]
fn the_scenario_is_rebuilt_from_the_text_and_the_overrides() {
    let dir = std::env::temp_dir().join(format!("servolab-sweep-rebuild-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = chain(&dir, 3);
    let v = &grid(&[("controller.kp".into(), vec![7.0])])[0];
    let (kept, _, rows) = run_variant(&text, &dir, v, false).unwrap();
    let s = variant_scenario(&text, &dir, v).unwrap();
    assert_eq!(s.controller.gains.iter().map(|g| g.kp).collect::<Vec<_>>(), [7.0; 3]);
    assert_eq!(rows.iter().map(|r| r.kp).collect::<Vec<_>>(), [7.0; 3]);
    let again = VariantSetup::of(&s);
    assert_eq!(
        (kept.model.as_str(), kept.duration, kept.control_period),
        (s.model.name(), 0.002, s.simulation.control_period)
    );
    assert_eq!((kept.warnings, kept.ki_max), (again.warnings, again.ki_max));
    assert_eq!(kept.inertia_range, again.inertia_range);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The bytes [`write_summary`](servolab::report::sweep::write_summary) streams are exactly
/// `serde_json::to_string_pretty` of the whole [`summary_json`](servolab::report::sweep::summary_json)
/// (what main wrote, holding the tree and its text: 1000 variants of a 200-joint chain peaked
/// at 1.4 GB): for a sweep with plotted and unplotted, invalid and finished variants, one
/// interrupted part-way (some `unfinished`), one interrupted before any ran (`runs: []`), and
/// a Monte-Carlo study's summary built on the sweep's.
#[test]
fn the_streamed_summary_is_byte_for_byte_the_whole_one() {
    use servolab::report::{monte_carlo as mc_report, sweep as report};
    use servolab::study::monte_carlo as mc;
    use servolab::study::sweep::run_sweep_cancellable;
    use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
    let dir = std::env::temp_dir().join(format!("servolab-sweep-stream-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = chain(&dir, 3);
    let base = servolab::scenario::parse_scenario(&text, &dir).unwrap();
    let streamed = |head: &serde_json::Value, results: &[servolab::study::sweep::VariantResult], plotted: &[usize]| {
        let mut bytes = Vec::new();
        report::write_summary(&mut bytes, head, results, plotted).unwrap();
        String::from_utf8(bytes).unwrap()
    };
    // kd = -5 makes an unstable loop, dt = 0 an invalid scenario
    let params = vec![("controller.kd".to_string(), vec![1.0, -5.0, 2.0]), ("simulation.dt".into(), vec![1e-3, 0.0])];
    let variants = grid(&params);
    let plotted = [0, 3, 5];
    let keep = |i: usize| plotted.contains(&i);
    let never = AtomicBool::new(false);
    let all = run_sweep_cancellable(&text, &dir, &variants, &keep, &|| {}, &never);
    assert!(all.iter().any(|r| r.outcome.is_err()) && all.iter().any(|r| r.outcome.is_ok()));
    // stopped after two variants finished (on the workers: some finish, some do not start)
    let stop = AtomicBool::new(false);
    let done = AtomicUsize::new(0);
    let after_two = || {
        if done.fetch_add(1, Ordering::SeqCst) + 1 >= 2 {
            stop.store(true, Ordering::SeqCst)
        }
    };
    let part =
        run_sweep_cancellable(&text, &dir, &grid(&[("controller.kp".into(), vec![1.0; 40])]), &keep, &after_two, &stop);
    assert!(part.iter().any(|r| !r.finished()), "nothing was left unfinished");
    let cancelled = AtomicBool::new(true);
    let none = run_sweep_cancellable(&text, &dir, &variants, &keep, &|| {}, &cancelled);
    let kp = vec![("controller.kp".to_string(), vec![1.0; 40])];
    for (results, params) in [(&all, &params), (&part, &kp), (&none, &params)] {
        let whole =
            serde_json::to_string_pretty(&report::summary_json(&base, results, params, &[0, 2], &plotted)).unwrap();
        let head = report::summary_head(&base, results, params, &[0, 2]);
        assert_eq!(streamed(&head, results, &plotted), whole);
    }
    assert!(streamed(&report::summary_head(&base, &none, &params, &[0]), &none, &[]).contains("\"runs\": [],"));

    let dists = mc::resolve_params_in(&["controller.kd".into()], &["normal:1,0.5".into()], &text, &dir).unwrap();
    let drawn = mc::draw(&dists, 5, 7).unwrap();
    let results = run_sweep_cancellable(&text, &dir, &drawn, &keep, &|| {}, &never);
    let whole =
        serde_json::to_string_pretty(&mc_report::summary_json(&base, &results, &dists, 7, &[1], &plotted)).unwrap();
    let head = mc_report::summary_head(&base, &results, &dists, 7, &[1]);
    assert_eq!(streamed(&head, &results, &plotted), whole);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The HTML report is written in chunks, the tables of every run made row by row
/// ([`StreamedReport`](servolab::report::sweep::StreamedReport)): the bytes of `render()` of
/// the whole report, for a sweep (one table per joint of interest) and a Monte-Carlo study
/// (its spread tables first, then the tables of every sample).
#[test]
fn the_streamed_report_is_byte_for_byte_the_whole_one() {
    use servolab::report::{monte_carlo as mc_report, sweep as report};
    use servolab::study::monte_carlo as mc;
    use servolab::study::sweep::run_sweep;
    let dir = std::env::temp_dir().join(format!("servolab-report-stream-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = chain(&dir, 3);
    let base = servolab::scenario::parse_scenario(&text, &dir).unwrap();
    let params = vec![("controller.kd".to_string(), vec![1.0, -5.0, 2.0]), ("simulation.dt".into(), vec![1e-3, 0.0])];
    let results = run_sweep(&text, &dir, &grid(&params), &|| {});
    let joints = [0, 2];
    let whole = report::report(&base, &results, &params, &joints, Vec::new(), 0).render();
    let mut streamed = Vec::new();
    report::report_streamed(&base, &results, &params, &joints, Vec::new(), 0).write_to(&mut streamed).unwrap();
    assert_eq!(String::from_utf8(streamed).unwrap(), whole);
    assert!(whole.matches("<tr>").count() > 12, "the tables of every run are empty");

    let dists = mc::resolve_params_in(&["controller.kd".into()], &["normal:1,0.5".into()], &text, &dir).unwrap();
    let results = run_sweep(&text, &dir, &mc::draw(&dists, 5, 7).unwrap(), &|| {});
    let whole = mc_report::report(&base, &results, &dists, 7, &joints, Vec::new(), Vec::new(), 0).render();
    let mut streamed = Vec::new();
    mc_report::report_streamed(&base, &results, &dists, 7, &joints, Vec::new(), Vec::new(), 0)
        .write_to(&mut streamed)
        .unwrap();
    assert_eq!(String::from_utf8(streamed).unwrap(), whole);
    let _ = std::fs::remove_dir_all(&dir);
}
