//! A simulation built in Rust, with no scenario file: the Puma 560 with its drives, PID tuned
//! from ζ and ω on the independent-joint model, a quintic move of the shoulder and elbow, run
//! on the nonlinear robot and judged against the linear design.
//!
//! ```text
//! cargo run --release -p servolab --example setup_in_code
//! ```

use servolab::actuator::ActuatorSpec;
use servolab::control::{ControllerKind, ControllerSpec, Tuning};
use servolab::model::builtin;
use servolab::sim::{ReferenceSettings, Setup, SimulationSettings, Simulator};
use servolab::study::summarize;
use servolab::trajectory::Profile;
use std::f64::consts::{FRAC_PI_4, PI};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // the robot: the built-in Puma 560, its DC motors and gearboxes included
    let model = builtin::load("puma560")?;
    let n = model.nv();
    let actuators = ActuatorSpec::of_model(&model)?;

    // the reference: 1 s quintic from the lecture's start pose, shoulder and elbow 0.3 rad
    let start = [0.0, FRAC_PI_4, -PI, 0.0, FRAC_PI_4, 0.0];
    let mut target = start;
    target[1] += 0.3;
    target[2] += 0.3;
    let reference = ReferenceSettings::point_to_point(Profile::Quintic, &start, &target, 1.0)?;

    // the controller: PID from ω = 40 rad/s, ζ = 1 at the mean J_eff, K_i a tenth of the Routh bound
    let steps: Vec<f64> = (0..n).map(|k| reference.step(k)).collect();
    let tuning = Tuning::new(n, 40.0, 1.0);
    let controller = ControllerSpec::tuned(ControllerKind::Pid, &model, &actuators, &tuning, &steps)?;

    // 1.5 s with RK4 at 0.1 ms and the controller at 1 kHz
    let setup = Setup::new(model, actuators, controller, reference, SimulationSettings::new(1.5));
    let out = Simulator::try_new(&setup)?.run();
    if let Some(f) = &out.failure {
        return Err(format!("the run failed {f}").into());
    }

    println!("{:<8} {:>10} {:>10} {:>10} {:>14} {:>10}", "joint", "kp", "kd", "ki", "e_ss sim [rad]", "peak [V]");
    for row in summarize(&setup, &out) {
        println!(
            "{:<8} {:>10.3} {:>10.4} {:>10.3} {:>14.3e} {:>10.3}",
            row.joint, row.kp, row.kd, row.ki, row.ess_simulated, row.peak_voltage
        );
    }
    Ok(())
}
