//! Acceptance on the robots people have: every URDF of example-robot-data 6.0.0 that
//! Pinocchio 4.1.0 builds with a fixed base (68 of its 69; `ur3.urdf` is an empty `<robot>`)
//! loads in servolab — by default, or with the `warn` inertia check where a tensor is
//! indefinite beyond round-off — and matches Pinocchio on rnea, crba, C, g and aba to 1e-9
//! (relative to max(1, |reference|)). Data: `tests/data/example-robot-data/`, made by
//! `tools/reference/gen_erd.py` (visual and collision elements stripped; continuous joints as
//! angles; mimic joints independent).

use serde_json::Value;
use servolab::dynamics::{aba, coriolis, crba, gravity, rnea};
use servolab::model::{load, InertiaCheck, LoadOptions};
use servolab::{Data, Model};
use std::path::{Path, PathBuf};

const TOL: f64 = 1e-9;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/example-robot-data")
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

fn worst(got: &[f64], want: &[f64], what: &str, ctx: &str) -> f64 {
    assert_eq!(got.len(), want.len(), "{ctx}: {what} length");
    let mut w = 0.0f64;
    for (k, (g, r)) in got.iter().zip(want).enumerate() {
        let e = (g - r).abs() / r.abs().max(1.0);
        assert!(e <= TOL, "{ctx}: {what}[{k}]: servolab {g}, Pinocchio {r} (relative error {e:e})");
        w = w.max(e);
    }
    w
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

/// Compares every state of `reference` (Pinocchio's joint order must be servolab's);
/// returns the largest relative error.
fn compare(model: &Model, reference: &Path) -> f64 {
    let text = std::fs::read_to_string(reference).unwrap();
    let mut lines = text.lines();
    let header: Value = serde_json::from_str(lines.next().unwrap()).unwrap();
    let names: Vec<&str> = header["joints"].as_array().unwrap().iter().map(|s| s.as_str().unwrap()).collect();
    let ours: Vec<&str> = model.joints().iter().map(|j| j.name.as_str()).collect();
    assert_eq!(ours, names, "{}: joint order", reference.display());
    let mut data = Data::new(model);
    let mut w = 0.0f64;
    for (i, line) in lines.enumerate() {
        let s: Value = serde_json::from_str(line).unwrap();
        let ctx = format!("{} state {i}", reference.display());
        let (q, qd, qdd) = (numbers(&s["q"]), numbers(&s["qd"]), numbers(&s["qdd"]));
        w = w.max(worst(rnea(model, &mut data, &q, &qd, &qdd), &numbers(&s["tau"]), "tau", &ctx));
        let flat = |m: &Value| m.as_array().unwrap().iter().flat_map(numbers).collect::<Vec<f64>>();
        // row-major: the transpose's column-major storage
        let mass = crba(model, &mut data, &q).transpose().as_slice().to_vec();
        w = w.max(worst(&mass, &flat(&s["mass"]), "mass", &ctx));
        let c = coriolis(model, &mut data, &q, &qd).transpose().as_slice().to_vec();
        w = w.max(worst(&c, &flat(&s["coriolis"]), "coriolis", &ctx));
        w = w.max(worst(gravity(model, &mut data, &q), &numbers(&s["gravity"]), "gravity", &ctx));
        // models with a DoF that moves no inertia have a singular D: no aba reference
        if let Some(want) = s.get("qdd_out") {
            // q̈ = D⁻¹(τ − h) is known only to about ε κ(D) — icub's D has κ ≈ 3e7, where
            // Pinocchio's own aba(rnea(q̈)) misses q̈ by 1.7e-9 — so the forward error may
            // reach 2 ε κ(D) there; the residual rnea(q, q̇, q̈) − τ must vanish regardless
            let kappa = match data.mass.nrows() {
                0 => 1.0,
                _ => {
                    let sv = data.mass.clone().singular_values();
                    sv.max() / sv.min()
                }
            };
            let tol = TOL.max(2.0 * f64::EPSILON * kappa);
            let tau_in = numbers(&s["tau_in"]);
            let qdd_out = aba(model, &mut data, &q, &qd, &tau_in).to_vec();
            for (k, (g, r)) in qdd_out.iter().zip(&numbers(want)).enumerate() {
                let e = (g - r).abs() / r.abs().max(1.0);
                assert!(
                    e <= tol,
                    "{ctx}: qdd_out[{k}]: servolab {g}, Pinocchio {r} (relative error {e:e}, κ(D) {kappa:.1e})"
                );
                if e <= TOL {
                    w = w.max(e);
                } else {
                    eprintln!("{ctx}: qdd_out[{k}] off by {e:.1e}, within 2 ε κ(D) = {tol:.1e}");
                }
            }
            let back = rnea(model, &mut data, &q, &qd, &qdd_out).to_vec();
            worst(&back, &tau_in, "rnea(aba(tau_in))", &ctx);
        }
    }
    w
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
