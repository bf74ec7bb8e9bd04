//! The running controller from its spec: the independent-joint P/PD/PID, or a model-based
//! law with its own model and the drives seen backwards, or the per-joint LQR's state feedback. The one place that maps a
//! [`ControllerKind`] to a [`Controller`]: a new controller is a new kind, its spec and an
//! arm here; the simulator does not change.

use super::coupled_lqr::CoupledStateFeedback;
use super::model_based::{DriveInverse, ModelBased};
use super::pid::{Controller, IndependentPid, JointPid};
use super::spec::{ControllerKind, ControllerSpec};
use super::state_feedback::{JointStateFeedback, StateFeedback};
use crate::actuator::ActuatorSpec;
use crate::error::InputError;

/// The controller `spec` describes, driving `actuators` (one per joint), starting at `q0`.
///
/// Errors: a count that differs from the number of joints; a model-based kind without its
/// model, or with gains or a model [`ModelBased::new`] rejects (it names the joint).
pub fn build(spec: &ControllerSpec, actuators: &[ActuatorSpec], q0: &[f64]) -> Result<Box<dyn Controller>, InputError> {
    let n = actuators.len();
    if spec.gains.len() != n {
        return Err(InputError::new(
            "controller.gains",
            format!("expected {n} entries (one per joint), found {}", spec.gains.len()),
        ));
    }
    if let (ControllerKind::Lqr, Some(c)) = (spec.kind, &spec.lqr_coupled) {
        let limits = actuators.iter().map(|a| a.actuator().linear().command_limit).collect();
        return Ok(Box::new(CoupledStateFeedback::new(c, limits)));
    }
    if spec.kind == ControllerKind::Lqr {
        return Ok(Box::new(state_feedback(spec, actuators)));
    }
    if spec.kind.is_independent() {
        return Ok(Box::new(independent_pid(spec, actuators)));
    }
    let Some(model) = &spec.model else {
        return Err(InputError::new(
            "controller.model",
            format!(
                "controller '{}' needs its own model of the robot (ControllerSpec::model), found none",
                spec.kind.name()
            ),
        ));
    };
    let drives = actuators.iter().map(DriveInverse::of).collect();
    Ok(Box::new(ModelBased::new(spec.kind, model.clone(), drives, spec.gains.clone(), q0)?))
}

/// The independent-joint P/PD/PID of `spec` on `actuators` (for a model-based kind, the same
/// PD structure with its gains: K_i = 0, the default derivative and anti-windup).
pub fn independent_pid(spec: &ControllerSpec, actuators: &[ActuatorSpec]) -> IndependentPid {
    let joints = actuators
        .iter()
        .zip(&spec.gains)
        .map(|(a, g)| {
            let lin = a.actuator().linear();
            let mut pid = JointPid::new(*g, lin.gear_ratio, spec.derivative, lin.command_limit);
            pid.filter = spec.derivative_filter;
            pid.anti_windup = spec.anti_windup;
            pid
        })
        .collect();
    IndependentPid::new(spec.kind.name(), joints)
}

/// The per-joint LQR of `spec` on `actuators`: u = k_θ N (q_d − q) + k_θ̇ N (q̇_d − q̇) with
/// [k_θ, k_θ̇] = [K_p, K_d] of `spec.gains`, saturated at each drive's limit.
pub fn state_feedback(spec: &ControllerSpec, actuators: &[ActuatorSpec]) -> StateFeedback {
    let joints = actuators
        .iter()
        .zip(&spec.gains)
        .map(|(a, g)| {
            let lin = a.actuator().linear();
            JointStateFeedback { k: [g.kp, g.kd], gear_ratio: lin.gear_ratio, limit: lin.command_limit }
        })
        .collect();
    StateFeedback::new(spec.kind.name(), joints)
}
