//! Acceptance on the robots people have: every URDF of example-robot-data 6.0.0 that
//! Pinocchio 4.1.0 builds with a fixed base (68 of its 69; `ur3.urdf` is an empty `<robot>`)
//! loads in servolab — by default, or with the `warn` inertia check where a tensor is
//! indefinite beyond round-off — and matches Pinocchio on rnea, crba, C, g and aba to 1e-9
//! (relative to max(1, |reference|)). Data: `tests/data/example-robot-data/`, made by
//! `tools/reference/gen_erd.py` (visual and collision elements stripped; continuous joints as
//! angles; mimic joints independent).

mod common;
use common::pinocchio::compare;
use serde_json::Value;
use servolab::model::{load, InertiaCheck, LoadOptions};
use servolab::Model;
use std::path::{Path, PathBuf};

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/example-robot-data")
}

/// Loads `path` as a user would: the default inertia check, then `warn` where the default
/// refuses an indefinite tensor. Returns the model and the check that loaded it.
fn load_as_user(path: &Path) -> (Model, InertiaCheck) {
    let spec = path.to_str().unwrap();
    match load(spec, &LoadOptions::default()) {
        Ok(m) => (m, InertiaCheck::Default),
        Err(e) => {
            let msg = e.to_string();
            assert!(
                msg.contains("positive semi-definite") && msg.contains("--inertia-check warn"),
                "{spec}: refused by default for another reason: {msg}"
            );
            let opts = LoadOptions { inertia_check: InertiaCheck::Warn, ..Default::default() };
            let m = load(spec, &opts).unwrap_or_else(|e| panic!("{spec}: refused even with warn: {e}"));
            (m, InertiaCheck::Warn)
        }
    }
}

#[test]
fn every_model_pinocchio_builds_loads_and_matches() {
    let manifest: Value = serde_json::from_str(&std::fs::read_to_string(dir().join("manifest.json")).unwrap()).unwrap();
    let entries = manifest.as_array().unwrap();
    assert_eq!(entries.len(), 69, "example-robot-data 6.0.0 ships 69 URDFs");
    let (mut matched, mut with_warn, mut failed, mut overall) = (0, Vec::new(), Vec::new(), 0.0f64);
    for e in entries {
        let name = e["name"].as_str().unwrap();
        if e["pinocchio"] != "ok" {
            assert_eq!(name, "ur_description--ur3", "only the empty ur3.urdf fails in Pinocchio");
            continue;
        }
        let jsonl = e["jsonl"].as_str().unwrap_or_else(|| panic!("{name}: Pinocchio builds it but no reference"));
        // every model is tried; the failures are listed together
        let outcome = std::panic::catch_unwind(|| {
            let (model, check) = load_as_user(&dir().join(format!("{name}.urdf")));
            for w in model.warnings() {
                // one line each, naming the file, the line and the link
                let text = w.to_string();
                assert!(w.file.is_some() && w.line.is_some() && text.contains("link '"), "{name}: {text}");
                assert!(!text.contains('\n'), "{name}: {text}");
            }
            let err = compare(&model, &dir().join(jsonl));
            eprintln!("{name:55} nv {:3}  worst {err:.1e}  warnings {}", model.nv(), model.warnings().len());
            (err, check)
        });
        match outcome {
            Ok((err, check)) => {
                if check == InertiaCheck::Warn {
                    with_warn.push(name);
                }
                overall = overall.max(err);
                matched += 1;
            }
            Err(_) => failed.push(name),
        }
    }
    eprintln!("{matched} models match Pinocchio (worst {overall:.1e}); loaded with warn: {with_warn:?}");
    assert!(failed.is_empty(), "{} models fail: {failed:?}", failed.len());
    assert_eq!(matched, 68);
}

#[test]
fn strict_refuses_what_the_default_loads_with_a_warning() {
    // pr2: sensor_mount_link's published moments 1e-3, 1e-3, 1e-2 break the triangle inequality
    let pr2 = dir().join("pr2_description--pr2.urdf");
    let spec = pr2.to_str().unwrap();
    let model = load(spec, &LoadOptions::default()).unwrap();
    let w: Vec<String> = model.warnings().iter().map(ToString::to_string).collect();
    assert!(w.iter().any(|w| w.contains("link 'sensor_mount_link'") && w.contains("triangle")), "{w:?}");
    let strict = LoadOptions { inertia_check: InertiaCheck::Strict, ..Default::default() };
    let e = load(spec, &strict).unwrap_err().to_string();
    assert!(e.contains("triangle") && e.contains("pr2_description--pr2.urdf:"), "{e}");
    let off = LoadOptions { inertia_check: InertiaCheck::Off, ..Default::default() };
    assert!(load(spec, &off).unwrap().warnings().is_empty());
}
