//! The controller comparison from the library: independent-joint PID against PD + gravity,
//! feedforward and computed torque on one fast move of the Puma 560, every controller tuned
//! from the same ζ and ω, at the path's own speed and twice as fast. The setups are built in
//! Rust (no scenario file); the study and its findings are the ones `servolab compare` prints.
//!
//! ```text
//! cargo run --release -p servolab --example compare_controllers
//! ```

use servolab::actuator::ActuatorSpec;
use servolab::control::{ControllerKind, ControllerSpec, Tuning};
use servolab::model::builtin;
use servolab::report::compare::{metrics_table, table_text};
use servolab::sim::{ReferenceSettings, Setup, SimulationSettings};
use servolab::study::compare::{compare, error_finding, speed_finding};
use servolab::trajectory::Profile;
use servolab::Error;
use std::f64::consts::{FRAC_PI_4, PI};
use std::sync::atomic::AtomicBool;

/// The Puma on a 1 s quintic of its first three joints, under `kind` tuned at ω = 40 rad/s.
fn setup(kind: ControllerKind) -> Result<Setup, Error> {
    let model = builtin::load("puma560")?;
    let n = model.nv();
    let actuators = ActuatorSpec::of_model(&model).map_err(|e| servolab::InputError::new("drives", e.to_string()))?;
    let start = [0.0, FRAC_PI_4, -PI, 0.0, FRAC_PI_4, 0.0];
    let target = [0.6, FRAC_PI_4 + 0.5, 0.5 - PI, 0.0, FRAC_PI_4, 0.0];
    let reference = ReferenceSettings::point_to_point(Profile::Quintic, &start, &target, 1.0)?;
    let steps: Vec<f64> = (0..n).map(|k| reference.step(k)).collect();
    let controller = ControllerSpec::tuned(kind, &model, &actuators, &Tuning::new(n, 40.0, 1.0), &steps)
        .map_err(|e| servolab::InputError::new("controller.tune", e.to_string()))?;
    let mut s = Setup::new(model, actuators, controller, reference, SimulationSettings::new(1.5));
    s.name = format!("fast move, {}", kind.name());
    Ok(s)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let kinds =
        [ControllerKind::Pid, ControllerKind::PdGravity, ControllerKind::Feedforward, ControllerKind::ComputedTorque];
    let c = compare(&setup, &kinds, &[1.0, 2.0], None, &AtomicBool::new(false))?;
    print!("{}", table_text(&metrics_table(&c)));
    println!("{}", error_finding(&c));
    println!("{}", speed_finding(&c, 2.0));
    Ok(())
}
