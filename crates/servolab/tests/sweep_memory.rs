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

/// A chain of `n` revolute joints (URDF), each link 0.5 kg, and a PD scenario of it that
/// moves no joint (the test of `servolab-cli/tests/weak_spots.rs`' memory bound).
fn chain(dir: &Path, n: usize) -> String {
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
    urdf += "</robot>\n";
    std::fs::write(dir.join(format!("chain{n}.urdf")), urdf).unwrap();
    format!(
        "model = \"chain{n}.urdf\"\n[simulation]\nduration = 0.002\ndt = 1e-3\n[controller]\ntype = \"pd\"\nkp = 10.0\n\
         kd = 1.0\n[reference]\ntarget = 0.0\n"
    )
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
