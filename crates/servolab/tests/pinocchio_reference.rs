//! Agreement with Pinocchio 4.1.0 to 1e-9 (relative to max(1, |reference|)) on every
//! quantity of the reference files: the two example URDFs of `examples/urdf/` (references in
//! `tests/data/reference/`) and the seeded random robots of `tests/data/random/` (made by
//! `tools/reference/gen_random_urdf.py`).

mod common;
use common::pinocchio::compare;
use servolab::model::urdf::{load_urdf, UrdfOptions};
use std::path::{Path, PathBuf};

fn manifest() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Loads `urdf` and compares it with `reference`; returns the largest relative error.
fn check(urdf: &Path, reference: &Path) -> f64 {
    let model = load_urdf(urdf, &UrdfOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    compare(&model, reference)
}

#[test]
fn example_references_ur5_and_panda() {
    let urdf_dir = manifest().join("../../examples/urdf");
    let reference_dir = manifest().join("tests/data/reference");
    for (urdf, reference) in [("ur5_robot.urdf", "ur5_robot.pinocchio.jsonl"), ("panda.urdf", "panda.pinocchio.jsonl")]
    {
        let worst = check(&urdf_dir.join(urdf), &reference_dir.join(reference));
        eprintln!("{urdf}: worst relative error {worst:e}");
    }
}

#[test]
fn random_robots_match_pinocchio() {
    let dir = manifest().join("tests/data/random");
    let mut count = 0;
    let mut entries: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    entries.sort();
    for path in entries {
        if path.extension().and_then(|e| e.to_str()) != Some("urdf") {
            continue;
        }
        let stem = path.file_stem().unwrap().to_str().unwrap();
        let reference = dir.join(format!("{stem}.pinocchio.jsonl"));
        let worst = check(&path, &reference);
        eprintln!("{stem}: worst relative error {worst:e}");
        count += 1;
    }
    assert!(count >= 10, "expected the random reference robots, found {count}");
}
