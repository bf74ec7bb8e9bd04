//! `builtin:puma560` against the Robotics Toolbox for Python 1.5.0's own numbers
//! (`tests/data/puma560.rtb.jsonl`, made by `tools/reference/gen_rtb_puma.py`), rigid and
//! with drives. The toolbox's drive terms (ne.c `newton_euler`, Link.friction):
//! τ = τ_rigid + G² J_m q̈ + G² B q̇ + |G| T_c±, the same as docs/theory.md §2.

use serde_json::Value;
use servolab::dynamics::*;
use servolab::model::builtin;
use servolab::nalgebra;
use servolab::Data;

fn vec_of(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

fn assert_close(what: &str, got: &[f64], want: &[f64]) {
    for (k, (g, w)) in got.iter().zip(want).enumerate() {
        let err = (g - w).abs() / w.abs().max(1.0);
        assert!(err < 1e-9, "{what}[{k}]: servolab {g}, toolbox {w} (rel err {err:e})");
    }
}

fn rows(m: &nalgebra::DMatrix<f64>) -> Vec<f64> {
    (0..m.nrows()).flat_map(|r| (0..m.ncols()).map(move |c| (r, c))).map(|(r, c)| m[(r, c)]).collect()
}

fn flat(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().flat_map(vec_of).collect()
}

#[test]
fn puma560_matches_the_robotics_toolbox() {
    let model = builtin::load("puma560").unwrap();
    let mut data = Data::new(&model);
    let text = include_str!("data/puma560.rtb.jsonl");
    let mut states = 0;
    for line in text.lines().skip(1) {
        let s: Value = serde_json::from_str(line).unwrap();
        let (q, qd, qdd, tau_in) = (vec_of(&s["q"]), vec_of(&s["qd"]), vec_of(&s["qdd"]), vec_of(&s["tau_in"]));
        let ctx = |what: &str| format!("{} {what}", s["pose"]);
        // rigid body: J_m = 0, no friction
        assert_close(&ctx("tau_rigid"), rnea(&model, &mut data, &q, &qd, &qdd), &vec_of(&s["tau_rigid"]));
        assert_close(&ctx("mass_rigid"), &rows(crba(&model, &mut data, &q)), &flat(&s["mass_rigid"]));
        assert_close(&ctx("gravity_rigid"), gravity(&model, &mut data, &q), &vec_of(&s["gravity_rigid"]));
        assert_close(&ctx("coriolis_rigid"), &rows(coriolis(&model, &mut data, &q, &qd)), &flat(&s["coriolis_rigid"]));
        assert_close(&ctx("qdd_rigid"), aba(&model, &mut data, &q, &qd, &tau_in), &vec_of(&s["qdd_rigid"]));
        // with the shipped motor data: rotor inertia and friction, counted once
        assert_close(&ctx("tau_drives"), rnea_with_drives(&model, &mut data, &q, &qd, &qdd), &vec_of(&s["tau_drives"]));
        assert_close(&ctx("mass_drives"), &rows(crba_with_drives(&model, &mut data, &q)), &flat(&s["mass_drives"]));
        assert_close(
            &ctx("coriolis_drives"),
            &rows(coriolis(&model, &mut data, &q, &qd)),
            &flat(&s["coriolis_drives"]),
        );
        assert_close(
            &ctx("qdd_drives"),
            aba_with_drives(&model, &mut data, &q, &qd, &tau_in),
            &vec_of(&s["qdd_drives"]),
        );
        states += 1;
    }
    assert_eq!(states, 20);
}
