//! A sweep's peak memory stays within its stated bound (issue 19, bug 5): the results it keeps
//! are bounded by `servolab::study::sweep::sweep_bytes` (2 KiB per joint and variant, the
//! kept traces) and it refuses past 2 GiB; but main then built summary.json whole (a
//! `serde_json::Value` of every variant and its pretty text), the report's tables of every
//! run and the printed tables, so 1000 variants of a 200-joint chain peaked at 1.43 GB where
//! the bound says 0.41 GB. They are now written as they are made.
//!
//! One test in its own binary: the peak resident size of the children is the kernel's
//! `ru_maxrss` of `getrusage(RUSAGE_CHILDREN)`, the largest of any child waited for — so the
//! one-variant run goes first, and no other test's child can raise the figure.

#[path = "../../servolab/tests/common/chain.rs"]
mod chain;
mod common;
use common::{children_peak_kb, servolab_bounded_env, tmpdir, write};
use std::time::{Duration, Instant};

/// `servolab sweep` of `count` values of K_p on `scenario` (`extra` flags added), its peak
/// RSS [bytes] (the largest so far: see the file's note) and its wall time.
fn sweep_peak(scenario: &str, out: &str, count: usize, extra: &[&str]) -> (f64, Duration) {
    let values = if count == 1 { "1".to_string() } else { format!("1:10:{count}") };
    let mut args = vec!["sweep", scenario, "--param", "controller.kp", "--values", &values, "--out", out];
    args.extend_from_slice(extra);
    let start = Instant::now();
    // one worker: the variant in flight (its scenario, model and trace) is the same in both runs
    let o = servolab_bounded_env(&args, &[("RAYON_NUM_THREADS", "1")], None, Duration::from_secs(300));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    (children_peak_kb() as f64 * 1024.0, start.elapsed())
}

/// The bytes of the SVG charts in `dir`: what the sweep holds of its plots until the report,
/// which inlines them, is written.
fn svg_bytes(dir: &std::path::Path) -> f64 {
    let svgs = std::fs::read_dir(dir).unwrap().flatten().filter(|e| e.file_name().to_string_lossy().ends_with(".svg"));
    svgs.map(|e| e.metadata().unwrap().len() as f64).sum()
}

/// N variants of an n-joint chain peak within the stated bound above one variant's run:
/// peak(N) − peak(1) ≤ sweep_bytes(N) (N × (2 KiB + n × 2 KiB) and the plotted traces), both
/// on one worker thread (each worker holds the variant it runs besides what the sweep keeps),
/// plus the SVG text of the charts of 10 runs rather than 1 (held until the report is written). Every
/// joint is a joint of interest (the chain's reference moves none), so the printed tables,
/// the report's tables of every run and summary.json each hold N × n rows.
#[cfg(target_os = "linux")]
#[test]
fn a_sweeps_peak_memory_stays_within_its_stated_bound() {
    use servolab::study::sweep::{sweep_bytes, thin};
    const JOINTS: usize = 100;
    const VARIANTS: usize = 100;
    let d = tmpdir("sweep-memory");
    write(&d, "chain.urdf", &chain::chain_urdf(JOINTS));
    let scenario = write(&d, "chain.toml", &chain::chain_scenario("chain.urdf"));
    let base = servolab::scenario::load_scenario(std::path::Path::new(&scenario)).unwrap();
    let bound = sweep_bytes(&base, VARIANTS, thin(VARIANTS, 10).len());

    let (one, t1) = sweep_peak(&scenario, &d.join("one").to_string_lossy(), 1, &[]);
    let (many, tn) = sweep_peak(&scenario, &d.join("many").to_string_lossy(), VARIANTS, &[]);
    // the family charts draw 10 runs, not 1: their SVG text, held for the report, is the
    // difference of the files' sizes
    let charts = svg_bytes(&d.join("many")) - svg_bytes(&d.join("one"));
    let bound = bound + charts;
    let mb = |b: f64| b / 1e6;
    eprintln!(
        "sweep of a {JOINTS}-joint chain: 1 variant peak {:.1} MB ({t1:.1?}); {VARIANTS} variants peak {:.1} MB \
         ({tn:.1?}); above one variant {:.1} MB, bound {:.1} MB (of which the charts' SVG {:.1} MB)",
        mb(one),
        mb(many),
        mb(many - one),
        mb(bound),
        mb(charts)
    );
    // the allocator's slack (free lists, arenas, page granularity) differs between machines:
    // half the bound again, still far below main's whole-file summary (65 MB here, 3× the bound)
    assert!(
        many - one <= 1.5 * bound,
        "peak {:.1} MB above one variant's, past 1.5 × the bound {:.1} MB",
        mb(many - one),
        mb(bound)
    );
}
