//! Comparison with a Pinocchio reference file (`tools/reference/gen_*.py`): line 1 a header
//! with the joint names in Pinocchio's order, then one state a line with the inputs `q, qd,
//! qdd, tau_in` and Pinocchio's `tau, mass, coriolis, gravity, qdd_out` (`qdd_out` absent
//! where the mass matrix is singular).

use serde_json::Value;
use servolab::dynamics::{aba, coriolis, crba, gravity, rnea};
use servolab::{Data, Model};
use std::path::Path;

/// Agreement asked of every quantity, relative to max(1, |reference|).
pub const TOL: f64 = 1e-9;

pub fn numbers(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

pub fn worst(got: &[f64], want: &[f64], what: &str, ctx: &str) -> f64 {
    assert_eq!(got.len(), want.len(), "{ctx}: {what} length");
    let mut w = 0.0f64;
    for (k, (g, r)) in got.iter().zip(want).enumerate() {
        let e = (g - r).abs() / r.abs().max(1.0);
        assert!(e <= TOL, "{ctx}: {what}[{k}]: servolab {g}, Pinocchio {r} (relative error {e:e})");
        w = w.max(e);
    }
    w
}

/// Compares every state of `reference` (Pinocchio's joint order must be servolab's);
/// returns the largest relative error.
pub fn compare(model: &Model, reference: &Path) -> f64 {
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
