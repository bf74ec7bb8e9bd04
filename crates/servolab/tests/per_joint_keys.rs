//! Per-joint keys `KEY[N]` and the drive keys `drives.FIELD[N]`, `drives.coulomb_scale` in
//! scenario overrides and sweeps (issue 14, points 4 and 5): only the joint named changes;
//! a drives file or a `[drives]` table modifies the model's drives field by field; the
//! lecture's gear-reduction claim on the Puma's joint 2 (e_ss = r² g / (K K_p), joint side,
//! docs/theory.md §4) without Coulomb friction.

use servolab::dynamics::gravity;
use servolab::model::builtin;
use servolab::scenario::{parse_scenario, with_override, with_override_for, OverrideJoints, Scenario};
use servolab::study::sweep::{grid, resolve_params, run_sweep, variant_scenario};
use servolab::Data;
use std::path::{Path, PathBuf};

fn scenarios() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios")
}

fn read(name: &str) -> String {
    std::fs::read_to_string(scenarios().join(name)).unwrap()
}

fn parse(text: &str) -> Scenario {
    parse_scenario(text, &scenarios()).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

const PD_GIVEN: &str = r#"
model = "builtin:puma560"
[simulation]
duration = 0.1
[controller]
type = "pd"
kp = 5.0
kd = 0.1
[reference]
target = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
"#;

#[test]
fn one_joints_ki_margin_changes_that_joint_only() {
    // the "shoulder" K_i study: joint 2's K_i at the Routh bound / 2, the others as designed
    let text = read("puma-pid-step.toml");
    let base = parse(&text);
    let edited = with_override(&text, "controller.tune.ki_margin[2]", 2.0).unwrap();
    let s = parse(&edited);
    for k in 0..6 {
        let (b, e) = (base.controller.gains[k], s.controller.gains[k]);
        if k == 1 {
            // K_i = ki_max / ki_margin (docs/theory.md §5), ki_max the Routh–Hurwitz bound
            let d = s.controller.designs[1].as_ref().unwrap();
            let want = d.ki_max / 2.0;
            assert!((e.ki - want).abs() <= 1e-12 * want, "joint 2: K_i {} vs bound/2 {want}", e.ki);
            assert!((e.ki / b.ki - 5.0).abs() < 1e-9, "10/2: five times the base K_i");
        } else {
            assert_eq!(b, e, "joint {} keeps its gains", k + 1);
        }
    }
    // by name: the same text
    let by_name = with_override(&text, "controller.tune.ki_margin[joint2]", 2.0).unwrap();
    assert_eq!(by_name, edited);
}

#[test]
fn a_number_is_expanded_to_a_list_and_one_entry_set() {
    let t = with_override(PD_GIVEN, "controller.kd[2]", 0.7).unwrap();
    assert!(t.contains("kd = [0.1, 0.7, 0.1, 0.1, 0.1, 0.1]"), "{t}");
    let s = parse(&t);
    let kd: Vec<f64> = s.controller.gains.iter().map(|g| g.kd).collect();
    assert_eq!(kd, [0.1, 0.7, 0.1, 0.1, 0.1, 0.1]);
    // a list is edited in place; a second joint after the first
    let t = with_override(&t, "controller.kd[6]", 0.2).unwrap();
    assert!(t.contains("kd = [0.1, 0.7, 0.1, 0.1, 0.1, 0.2]"), "{t}");
    // reference.target and initial.q: initial.q not written takes the resolved pose
    let t = with_override(PD_GIVEN, "reference.target[3]", 0.05).unwrap();
    assert_eq!(parse(&t).reference.target, [0.0, 0.0, 0.05, 0.0, 0.0, 0.0]);
    let joints = OverrideJoints::of(&parse(PD_GIVEN));
    let t = with_override_for(PD_GIVEN, "initial.q[3]", -0.5, Some(&joints)).unwrap();
    let s = parse(&t);
    let mut want = parse(PD_GIVEN).initial_q;
    want[2] = -0.5;
    assert_eq!(s.initial_q, want);
    // tune.omega per joint
    let text = read("puma-pd-step.toml");
    let s = parse(&with_override(&text, "controller.tune.omega[2]", 20.0).unwrap());
    let base = parse(&text);
    assert_eq!(s.controller.gains[0], base.controller.gains[0]);
    // K_p = ω² J / K: a quarter at half the ω (docs/theory.md §4)
    assert!((s.controller.gains[1].kp / base.controller.gains[1].kp - 0.25).abs() < 1e-12);
}

#[test]
fn bad_joint_keys_name_the_key_and_what_was_expected() {
    let cases: &[(&str, &[&str])] = &[
        ("controller.kd[7]", &["controller.kd[7]", "1 … 6", "found 7"]),
        ("controller.kd[0]", &["controller.kd[0]", "1 … 6"]),
        ("controller.kd[elbow]", &["controller.kd[elbow]", "joint1", "'elbow'"]),
        ("simulation.dt[2]", &["simulation.dt[2]", "not a per-joint key"]),
        ("drives.coulomb_scale[2]", &["not a per-joint key"]),
        ("controller.kd[]", &["controller.kd[]", "KEY[N]"]),
        ("controller.kd[2", &["KEY[N]"]),
        ("controller.gain[2]", &["controller.gain[2]", "numeric key"]),
        // the file does not give kp: nothing to keep for the other joints
        ("controller.ki[2]", &["controller.ki[2]", "does not give controller.ki"]),
    ];
    for (key, says) in cases {
        let e = with_override(PD_GIVEN, key, 1.0).unwrap_err();
        let shown = e.to_string();
        for s in *says {
            assert!(shown.contains(s), "{key}: {shown} (expected {s:?})");
        }
    }
    // a list of the wrong length
    let e = with_override(&PD_GIVEN.replace("kd = 0.1", "kd = [0.1, 0.2]"), "controller.kd[2]", 1.0).unwrap_err();
    assert!(e.to_string().contains("list of 2"), "{e}");
    // the sweep's check: a --param with a joint out of range is refused before anything runs
    let e = resolve_params(&["drives.gear_ratio[9]".into()], &["1,2".into()], PD_GIVEN).unwrap_err();
    assert!(e.to_string().contains("--param drives.gear_ratio[9]") && e.to_string().contains("1 … 6"), "{e}");
}

#[test]
fn drive_keys_change_the_models_drives_field_by_field() {
    let puma = builtin::load("puma560").unwrap();
    let base = parse(PD_GIVEN);
    // one joint's gear ratio: its other fields kept, the other joints untouched
    let t = with_override(PD_GIVEN, "drives.gear_ratio[2]", 50.0).unwrap();
    let s = parse(&t);
    for k in 0..6 {
        let (was, now) = (puma.joint(k).drive.clone().unwrap(), s.model.joint(k).drive.clone().unwrap());
        if k == 1 {
            let mut want = was.clone();
            want.gear_ratio = 50.0;
            assert_eq!(now, want);
            // the armature N² J_m follows (docs/theory.md §2)
            assert_eq!(s.model.armature()[1], 50.0 * 50.0 * was.rotor_inertia);
        } else {
            assert_eq!(now, was, "joint {}", k + 1);
        }
    }
    // every joint's voltage limit
    let s = parse(&with_override(PD_GIVEN, "drives.voltage_limit", 24.0).unwrap());
    assert!(s.model.joints().iter().all(|j| j.drive.as_ref().unwrap().voltage_limit == Some(24.0)));
    // Coulomb friction off, and at half
    let t = with_override(PD_GIVEN, "drives.coulomb_scale", 0.0).unwrap();
    let s = parse(&t);
    for (k, j) in s.model.joints().iter().enumerate() {
        let d = j.drive.as_ref().unwrap();
        assert_eq!((d.coulomb_pos, d.coulomb_neg.abs()), (0.0, 0.0), "joint {}", k + 1);
        assert_eq!(d.viscous_friction, puma.joint(k).drive.as_ref().unwrap().viscous_friction);
    }
    let s = parse(&with_override(PD_GIVEN, "drives.coulomb_scale", 0.5).unwrap());
    let d2 = puma.joint(1).drive.clone().unwrap();
    assert_eq!(s.model.joint(1).drive.as_ref().unwrap().coulomb_pos, 0.5 * d2.coulomb_pos);
    assert_eq!(s.model.joint(1).drive.as_ref().unwrap().coulomb_neg, 0.5 * d2.coulomb_neg);
    // both: the [drives] table gets both keys
    let t = with_override(
        &with_override(PD_GIVEN, "drives.gear_ratio[joint2]", 20.0).unwrap(),
        "drives.coulomb_scale",
        0.0,
    )
    .unwrap();
    let s = parse(&t);
    assert_eq!(s.model.joint(1).drive.as_ref().unwrap().gear_ratio, 20.0);
    assert_eq!(s.model.joint(0).drive.as_ref().unwrap().coulomb_pos, 0.0);
    assert_eq!(base.model.joint(1).drive, puma.joint(1).drive);
    // every joint's ratio overrides a joint table that set it too
    let t = format!("{PD_GIVEN}[drives.joint3]\ngear_ratio = 10.0\n");
    let s = parse(&with_override(&t, "drives.gear_ratio", 30.0).unwrap());
    assert!(s.model.joints().iter().all(|j| j.drive.as_ref().unwrap().gear_ratio == 30.0));
}

#[test]
fn a_drives_table_in_a_scenario_is_checked() {
    let bad = |extra: &str, says: &[&str]| {
        let text = format!("{PD_GIVEN}{extra}");
        let e = parse_scenario(&text, &scenarios()).err().unwrap_or_else(|| panic!("accepted:\n{text}"));
        let shown = e.to_string();
        for s in says {
            assert!(shown.contains(s), "{extra:?}: {shown} (expected {s:?})");
        }
    };
    bad("[drives]\ngear_ratio = 0.0\n", &["drives.gear_ratio", "non-zero", "line 12"]);
    bad("[drives.joint2]\nratio = 3\n", &["ratio", "gear_ratio"]);
    bad("[drives.knee]\ngear_ratio = 3\n", &["drives.knee", "joint1", "'knee'"]);
    bad("[drives]\ncoulomb_scale = -1\n", &["drives.coulomb_scale", "≥ 0"]);
    bad("[drives]\nresistance = [1.0, 2.0]\n", &["drives.resistance", "expected 6 values"]);
    // a joint number works as a joint's table
    let s = parse(&format!("{PD_GIVEN}[drives.2]\ngear_ratio = 75.0\n"));
    assert_eq!(s.model.joint(1).drive.as_ref().unwrap().gear_ratio, 75.0);
    // a model with no drives: the fields make one; without K_t and R_a it is reported
    let planar =
        "model = \"builtin:planar2\"\n[simulation]\nduration = 0.1\n[controller]\ntype = \"pd\"\nkp = 1\nkd = 1\n\
                  [reference]\ntarget = 0.1\n";
    let e = parse_scenario(&format!("{planar}[drives.1]\nrotor_inertia = 1e-4\n"), Path::new(".")).unwrap_err();
    assert!(e.to_string().contains("gear_ratio"), "{e}");
    let e = parse_scenario(&format!("{planar}[drives]\ngear_ratio = 10\n"), Path::new(".")).unwrap_err();
    assert!(e.to_string().contains("drives") && e.to_string().contains("torque_constant"), "{e}");
    let s = parse_scenario(
        &format!("{planar}[drives]\ngear_ratio = 10\ntorque_constant = 0.1\nresistance = 1.0\n"),
        Path::new("."),
    )
    .unwrap();
    assert_eq!(s.model.joint(0).drive.as_ref().unwrap().gear_ratio, 10.0);
}

/// Joint 2's steady-state error under PD without Coulomb friction, as the simulator gives
/// it, and the independent-joint prediction r² g₂(q) / (K K_p) (joint side; docs/theory.md
/// §4: e_ss = r d / (K K_p) motor side, d = g₂ at rest, θ_m = N q).
fn joint2_ess(s: &Scenario, out: &servolab::sim::RunOutput) -> (f64, f64, f64) {
    assert!(out.failure.is_none(), "{:?}", out.failure);
    let last = out.trace.len() - 1;
    let q: Vec<f64> = out.trace.q.iter().map(|qk| qk[last]).collect();
    let e = s.reference.target[1] - q[1];
    let mut data = Data::new(&s.model);
    let g2 = gravity(&s.model, &mut data, &q)[1];
    let d = s.model.joint(1).drive.clone().unwrap();
    let k = d.torque_constant.unwrap() / d.resistance.unwrap();
    let kp = s.controller.gains[1].kp;
    let r = 1.0 / d.gear_ratio;
    (d.gear_ratio, e, r * r * g2 / (k * kp))
}

#[test]
fn gear_reduction_shrinks_joint_2s_error_as_the_lecture_says() {
    // the issue's sweep: drives.gear_ratio[2] = 20, 50, 100, 200 with Coulomb friction off,
    // each variant re-tuned (K_p = ω² J_eff / K, J_eff = J_m + d_kk / N²)
    let text = with_override(&read("puma-pd-step.toml"), "simulation.duration", 0.6).unwrap();
    let params = resolve_params(
        &["drives.gear_ratio[2]".into(), "drives.coulomb_scale".into()],
        &["20,50,100,200".into(), "0".into()],
        &text,
    )
    .unwrap();
    let variants = grid(&params);
    let results = run_sweep(&text, &scenarios(), &variants, &|| {});
    let mut last = f64::INFINITY;
    for r in &results {
        let (_, out, _) = r.outcome.as_ref().unwrap_or_else(|e| panic!("{}: {e}", r.variant.label));
        let s = &variant_scenario(&text, &scenarios(), &r.variant).unwrap();
        assert!(out.failure.is_none());
        let n = s.model.joint(1).drive.as_ref().unwrap().gear_ratio;
        assert!(s.model.joints().iter().all(|j| j.drive.as_ref().unwrap().coulomb_pos == 0.0));
        let (n2, e, want) = joint2_ess(s, out);
        assert_eq!(n, n2);
        eprintln!("N = {n}: e_ss {e:.6e} rad, r² g / (K K_p) = {want:.6e} rad");
        assert!((e - want).abs() <= 0.01 * want.abs(), "N = {n}: e_ss {e:e} vs r² g / (K K_p) = {want:e}");
        assert!(e.abs() < last, "N = {n}: |e_ss| {e:e} does not fall (previous {last:e})");
        last = e.abs();
    }
}
