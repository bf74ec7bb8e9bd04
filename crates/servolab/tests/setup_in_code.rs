//! A `Setup` built in code is the same simulation as the scenario file that says the same:
//! the same gains, reference and settings, and a run that agrees sample for sample.

use servolab::actuator::ActuatorSpec;
use servolab::control::{ControllerKind, ControllerSpec, Tuning};
use servolab::model::builtin;
use servolab::scenario::parse_scenario;
use servolab::sim::{ReferenceSettings, Setup, SimulationSettings, Simulator};
use servolab::study::summarize;
use servolab::trajectory::Profile;
use std::path::Path;

use std::f64::consts::{FRAC_PI_4, PI};

/// The lecture's start pose, and a move of 0.3 rad of the shoulder and the elbow.
const START: [f64; 6] = [0.0, FRAC_PI_4, -PI, 0.0, FRAC_PI_4, 0.0];
const TARGET: [f64; 6] = [0.0, FRAC_PI_4 + 0.3, 0.3 - PI, 0.0, FRAC_PI_4, 0.0];

fn in_code(kind: ControllerKind) -> Setup {
    let model = builtin::load("puma560").unwrap();
    let n = model.nv();
    let actuators = ActuatorSpec::of_model(&model).unwrap();
    let reference = ReferenceSettings::point_to_point(Profile::Quintic, &START, &TARGET, 0.5).unwrap();
    let steps: Vec<f64> = (0..n).map(|k| reference.step(k)).collect();
    let controller = ControllerSpec::tuned(kind, &model, &actuators, &Tuning::new(n, 40.0, 1.0), &steps).unwrap();
    Setup::new(model, actuators, controller, reference, SimulationSettings::new(0.6))
}

fn from_text(kind: ControllerKind) -> Setup {
    let text = format!(
        "model = \"builtin:puma560\"\n[simulation]\nduration = 0.6\n[initial]\nq = {START:?}\n\
         [controller]\ntype = \"{}\"\n[controller.tune]\nomega = 40.0\n\
         [reference]\ntype = \"quintic\"\nduration = 0.5\ntarget = {TARGET:?}\n",
        kind.name()
    );
    parse_scenario(&text, Path::new(".")).unwrap()
}

#[test]
fn the_code_built_setup_is_the_scenario_files() {
    for kind in [ControllerKind::Pid, ControllerKind::Pd, ControllerKind::ComputedTorque] {
        let (a, b) = (in_code(kind), from_text(kind));
        assert_eq!(a.controller.gains, b.controller.gains, "{}", kind.name());
        assert_eq!(a.reference, b.reference);
        assert_eq!(a.simulation, b.simulation);
        assert_eq!(a.actuators, b.actuators);
        assert_eq!((&a.initial_q, &a.initial_qd), (&b.initial_q, &b.initial_qd));
        let (ra, rb) = (Simulator::new(&a).run(), Simulator::new(&b).run());
        assert!(ra.failure.is_none(), "{:?}", ra.failure);
        assert_eq!(ra.trace.q, rb.trace.q, "the same run, bit for bit");
        assert_eq!(ra.trace.command, rb.trace.command);
        // compared as printed: a joint that is not at rest has e_ss simulated NaN, and NaN ≠ NaN
        assert_eq!(format!("{:?}", summarize(&a, &ra)), format!("{:?}", summarize(&b, &rb)));
    }
}

#[test]
fn a_setup_that_does_not_fit_is_an_error_not_a_panic() {
    let mut s = in_code(ControllerKind::Pid);
    s.initial_q.pop();
    let e = Simulator::try_new(&s).err().expect("5 initial positions for 6 joints");
    assert_eq!(e.item, "initial.q");
    assert!(e.message.contains("expected 6"), "{e}");

    let mut s = in_code(ControllerKind::Pid);
    s.simulation.dt = -1.0;
    assert_eq!(Simulator::try_new(&s).err().unwrap().item, "simulation.dt");

    // a model-based law without its model
    let mut s = in_code(ControllerKind::ComputedTorque);
    s.controller.model = None;
    let e = Simulator::try_new(&s).err().unwrap();
    assert!(e.message.contains("computed-torque") && e.message.contains("own model"), "{e}");
}
