//! Issue 19's guards as a caller of the library meets them (the Python bindings, the lab, a
//! Rust program): a `Setup` built in code passes the same physical ranges and timing checks as
//! a scenario file, and the O(n) diagonal the survey uses is the CRBA's.

mod common;
use servolab::actuator::{ActuatorSpec, Drive, DRIVE_RANGES};
use servolab::control::{ControllerKind, ControllerSpec, Tuning};
use servolab::dynamics::{crba, crba_diagonal};
use servolab::model::builtin;
use servolab::sim::{ReferenceKind, ReferenceSettings, Setup, SimulationSettings, Simulator};
use servolab::trajectory::Profile;
use servolab::Data;

fn puma_setup() -> Setup {
    let model = builtin::load("puma560").unwrap();
    let n = model.nv();
    let actuators = ActuatorSpec::of_model(&model).unwrap();
    let start = [0.0, 0.785, -3.0, 0.0, 0.785, 0.0];
    let target = [0.0, 1.0, -2.8, 0.0, 0.785, 0.0];
    let reference = ReferenceSettings::point_to_point(Profile::Quintic, &start, &target, 0.5).unwrap();
    let steps: Vec<f64> = (0..n).map(|k| reference.step(k)).collect();
    let controller =
        ControllerSpec::tuned(ControllerKind::Pd, &model, &actuators, &Tuning::new(n, 40.0, 1.0), &steps).unwrap();
    Setup::new(model, actuators, controller, reference, SimulationSettings::new(0.6))
}

/// A motor built in code with R_a = 1e-300 ran into "torque not finite"; now `Setup::check`
/// (which `Simulator::try_new` calls) names `drives.resistance[2]` and the range.
#[test]
fn a_setup_built_in_code_gets_the_drive_ranges_and_timing_checks() {
    let ok = puma_setup();
    assert!(ok.check().is_ok(), "{:?}", ok.check());
    let mut s = puma_setup();
    let ActuatorSpec::Motor(m) = &mut s.actuators[1] else { panic!("the Puma's joint 2 has a motor") };
    m.resistance = 1e-300;
    let e = Simulator::try_new(&s).err().expect("refused");
    assert_eq!(e.item, "drives.resistance[2]", "{e}");
    assert!(e.message.contains("[1e-6, 1e6] Ω") && e.message.contains("1e-300"), "{e}");

    let mut s = puma_setup();
    s.initial_qd[0] = 1e300;
    assert_eq!(s.check().unwrap_err().item, "initial.qd");
    let mut s = puma_setup();
    s.simulation.control_period = Some(1.0); // 1 Hz in a 0.6 s run
    assert_eq!(s.check().unwrap_err().item, "simulation.control_rate");
    let mut s = puma_setup();
    s.reference.kind = ReferenceKind::Step { at: 0.6 };
    assert_eq!(s.check().unwrap_err().item, "reference.at");
    let mut s = puma_setup();
    s.disturbance.sine_frequency = 5001.0; // Nyquist of dt = 1e-4: 5000 Hz
    assert_eq!(s.check().unwrap_err().item, "disturbance.sine_frequency");
    let mut s = puma_setup();
    s.controller.derivative_filter = f64::NAN;
    assert_eq!(s.check().unwrap_err().item, "controller.derivative_filter");
}

/// Every range's edges are accepted and the values just past them refused, field by field.
#[test]
fn the_ranges_edges_are_drives_and_past_them_not() {
    let mut base = Drive::with_gear(100.0);
    base.torque_constant = Some(0.1);
    base.resistance = Some(1.0);
    for r in DRIVE_RANGES {
        for (v, ok) in [(r.min, true), (r.max, true), (r.max * 1.01, false), (r.min * 0.99, false)] {
            let mut d = base.clone();
            let v = if r.field == "coulomb_neg" { -v } else { v };
            assert!(servolab::model::drives::set_drive_field(&mut d, r.field, v));
            assert_eq!(d.validate().is_ok(), ok, "{} = {v}: {:?}", r.field, d.validate());
            if !ok {
                assert_eq!(d.validate().unwrap_err().0, r.field);
            }
        }
    }
}

/// The survey's diagonal is the CRBA's, bit for bit, on random chains and trees (the same
/// composite inertias, accumulated in the same order).
#[test]
fn crba_diagonal_is_the_crbas_diagonal() {
    for seed in 0..20 {
        let m = common::random_model(seed, 1 + (seed as usize % 9), seed % 2 == 0);
        let mut data = Data::new(&m);
        let mut lean = Data::without_matrices(&m);
        let mut rng = servolab::rng::SplitMix64::new(seed);
        let q = rng.configuration(&m);
        let full = crba(&m, &mut data, &q).clone();
        let mut diag = vec![0.0; m.nv()];
        crba_diagonal(&m, &mut lean, &q, &mut diag);
        for k in 0..m.nv() {
            assert_eq!(diag[k].to_bits(), full[(k, k)].to_bits(), "seed {seed}, joint {k}");
        }
    }
}
