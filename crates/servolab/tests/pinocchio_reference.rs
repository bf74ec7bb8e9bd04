//! Agreement with Pinocchio 4.1.0 to 1e-9 (relative to max(1, |reference|)) on every
//! quantity of the reference files: the two example URDFs of `examples/urdf/` (references in
//! `tests/data/reference/`) and the seeded random robots of `tests/data/random/` (made by
//! `tools/reference/gen_random_urdf.py`).

use serde_json::Value;
use servolab::dynamics::{aba, coriolis, crba, gravity, rnea};
use servolab::model::urdf::{load_urdf, UrdfOptions};
use servolab::Data;
use std::path::{Path, PathBuf};

const TOL: f64 = 1e-9;

fn manifest() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn vec_of(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

fn mat_of(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().unwrap().iter().map(vec_of).collect()
}

fn close(what: &str, got: f64, want: f64, ctx: &str) -> f64 {
    let err = (got - want).abs() / want.abs().max(1.0);
    assert!(err <= TOL, "{ctx}: {what}: got {got}, Pinocchio {want} (rel err {err:e})");
    err
}

/// Compares one reference file; returns the largest relative error seen.
fn check(urdf: &Path, reference: &Path) -> f64 {
    let model = load_urdf(urdf, &UrdfOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    let text = std::fs::read_to_string(reference).unwrap();
    let mut lines = text.lines();
    let header: Value = serde_json::from_str(lines.next().unwrap()).unwrap();
    let names: Vec<String> =
        header["joints"].as_array().unwrap().iter().map(|s| s.as_str().unwrap().to_string()).collect();
    assert_eq!(names.len(), model.nv(), "{}: joint count", urdf.display());
    // perm[k]: our index of Pinocchio's joint k (and we expect the same order)
    let perm: Vec<usize> = names
        .iter()
        .map(|n| model.joint_index(n).unwrap_or_else(|| panic!("{}: no joint {n}", urdf.display())))
        .collect();
    assert!(
        perm.iter().enumerate().all(|(k, &i)| k == i),
        "{}: joint order {perm:?} differs from Pinocchio's",
        urdf.display()
    );
    let n = model.nv();
    let mut data = Data::new(&model);
    let mut worst = 0.0f64;
    for (li, line) in lines.enumerate() {
        let s: Value = serde_json::from_str(line).unwrap();
        let ctx = format!("{} state {li}", reference.display());
        let (q, qd, qdd, tau_in) = (vec_of(&s["q"]), vec_of(&s["qd"]), vec_of(&s["qdd"]), vec_of(&s["tau_in"]));
        let tau = rnea(&model, &mut data, &q, &qd, &qdd).to_vec();
        for (k, want) in vec_of(&s["tau"]).iter().enumerate() {
            worst = worst.max(close(&format!("tau[{k}]"), tau[k], *want, &ctx));
        }
        let m = crba(&model, &mut data, &q).clone();
        let c = coriolis(&model, &mut data, &q, &qd).clone();
        let mref = mat_of(&s["mass"]);
        let cref = mat_of(&s["coriolis"]);
        for r in 0..n {
            for col in 0..n {
                worst = worst.max(close(&format!("mass[{r}][{col}]"), m[(r, col)], mref[r][col], &ctx));
                worst = worst.max(close(&format!("coriolis[{r}][{col}]"), c[(r, col)], cref[r][col], &ctx));
            }
        }
        let g = gravity(&model, &mut data, &q).to_vec();
        for (k, want) in vec_of(&s["gravity"]).iter().enumerate() {
            worst = worst.max(close(&format!("gravity[{k}]"), g[k], *want, &ctx));
        }
        let a = aba(&model, &mut data, &q, &qd, &tau_in).to_vec();
        for (k, want) in vec_of(&s["qdd_out"]).iter().enumerate() {
            worst = worst.max(close(&format!("qdd_out[{k}]"), a[k], *want, &ctx));
        }
    }
    worst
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
