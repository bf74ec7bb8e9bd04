//! Multivariable LQR on the coupled model at a pose (docs/theory.md §11): the robot with its
//! drives linearized at rest at q₀ ([`crate::analysis::linearize::plant`]: ẋ = A x + B u,
//! x = (q, q̇) − (q₀, 0), u the commands minus u₀, the command that holds q₀), weighted by the
//! joints' own LQR weights, and solved by [`care`]. The law, with the reference (q_d, q̇_d):
//!
//! ```text
//! u = u₀ + K [q_d − q; q̇_d − q̇],    |u_k| ≤ V_max,k
//! ```
//!
//! Every joint's command sees every joint's error: K is n × 2n, its off-diagonal blocks the
//! coupling the independent-joint design leaves out. The weights are the per-joint ones moved
//! to the joint side (θ = N q): Q = diag(N_k² q_pos,k; N_k² q_vel,k), R = diag(r_k), so that
//! with the coupling removed K is the per-joint design's.

use super::lqr::{care, Care, JointWeights};
use super::pid::{ControlInput, Controller};
use crate::actuator::ActuatorSpec;
use crate::analysis::linearize::{plant, OperatingPoint};
use crate::analysis::Complex;
use crate::error::InputError;
use crate::model::Model;
use nalgebra::DMatrix;

/// The coupled LQR's design at a pose.
#[derive(Clone, Debug, PartialEq)]
pub struct CoupledLqr {
    /// The design pose q₀ [rad or m] (len nv).
    pub at: Vec<f64>,
    /// A of the open loop at q₀ (2n × 2n, states q, q̇).
    pub a: DMatrix<f64>,
    /// B (2n × n, inputs the commands).
    pub b: DMatrix<f64>,
    /// K (n × 2n): u = u₀ + K (x_d − x) [V/rad, V·s/rad joint side].
    pub k: DMatrix<f64>,
    /// u₀: the command holding q₀ at rest [V or N·m] (len nv).
    pub u0: Vec<f64>,
    /// eig(A − B K), sorted by real then imaginary part.
    pub poles: Vec<Complex>,
    /// The weights, per joint (motor side, as [`JointWeights`]).
    pub weights: Vec<JointWeights>,
}

/// The coupled LQR of `model` with `actuators` at rest at `at`, weighted by `weights` (one per
/// joint, motor side; see the module docs).
///
/// Errors: a count or pose of the wrong length, a motor with L_a > 0 (its current would be a
/// state the controller does not measure), or a Riccati equation [`care`] refuses (item
/// `controller.lqr`).
pub fn coupled_lqr(
    model: &Model,
    actuators: &[ActuatorSpec],
    at: &[f64],
    weights: &[JointWeights],
) -> Result<CoupledLqr, InputError> {
    let n = model.nv();
    if weights.len() != n {
        return Err(InputError::new(
            "controller.lqr",
            format!("expected {n} weights (one per joint), found {}", weights.len()),
        ));
    }
    if let Some(k) = actuators.iter().position(|a| matches!(a, ActuatorSpec::Motor(m) if m.inductance > 0.0)) {
        return Err(InputError::new(
            "controller.lqr.coupled",
            format!(
                "joint {} '{}' has an armature inductance L_a > 0: its current is a state the controller does not \
                 measure; the coupled LQR needs L_a = 0 (or use the per-joint LQR)",
                k + 1,
                model.joint(k).name
            ),
        ));
    }
    let lin = plant(model, actuators, &OperatingPoint::at_rest(at))?;
    let gear = |k: usize| actuators[k].actuator().linear().gear_ratio;
    let q = DMatrix::from_fn(2 * n, 2 * n, |i, j| {
        if i != j {
            0.0
        } else if i < n {
            gear(i).powi(2) * weights[i].q_pos
        } else {
            gear(i - n).powi(2) * weights[i - n].q_vel
        }
    });
    let r = DMatrix::from_fn(n, n, |i, j| if i == j { weights[i].r } else { 0.0 });
    let Care { k, poles, .. } = care(&lin.a, &lin.b, &q, &r)
        .map_err(|e| InputError::new("controller.lqr", format!("the coupled model at {at:?}: {e}")))?;
    Ok(CoupledLqr { at: at.to_vec(), a: lin.a, b: lin.b, k, u0: lin.u0, poles, weights: weights.to_vec() })
}

/// The coupled LQR's law (module docs), allocation-free per sample.
#[derive(Clone, Debug)]
pub struct CoupledStateFeedback {
    /// K (n × 2n).
    pub k: DMatrix<f64>,
    /// u₀ (len n).
    pub u0: Vec<f64>,
    /// |u_k| ≤ limit_k, if any.
    pub limits: Vec<Option<f64>>,
    error: Vec<f64>,
}

impl CoupledStateFeedback {
    /// The law of `design` with the drives' command limits `limits`.
    pub fn new(design: &CoupledLqr, limits: Vec<Option<f64>>) -> Self {
        let n = design.u0.len();
        Self { k: design.k.clone(), u0: design.u0.clone(), limits, error: vec![0.0; 2 * n] }
    }
}

impl Controller for CoupledStateFeedback {
    fn name(&self) -> &str {
        "lqr"
    }

    fn update(&mut self, input: &ControlInput, _dt: f64, u: &mut [f64]) {
        let n = self.u0.len();
        for j in 0..n {
            self.error[j] = input.q_ref[j] - input.q[j];
            self.error[n + j] = input.qd_ref[j] - input.qd[j];
        }
        for (i, ui) in u.iter_mut().enumerate().take(n) {
            let mut s = self.u0[i];
            for (j, e) in self.error.iter().enumerate() {
                s += self.k[(i, j)] * e;
            }
            *ui = crate::actuator::saturate(s, self.limits[i]);
        }
    }

    fn reset(&mut self) {}
}
