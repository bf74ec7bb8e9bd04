//! State feedback per joint: the per-joint LQR's law u = K (x_d − x) on the motor-side
//! states x = (θ, θ̇) = (N q, N q̇), K = [k_θ, k_θ̇] from [`super::lqr::joint_lqr`].

use super::pid::{ControlInput, Controller};

/// One joint's state feedback on the motor side:
///
/// ```text
/// u = k_θ N (q_d − q) + k_θ̇ N (q̇_d − q̇),   |u| ≤ limit
/// ```
///
/// The reference's velocity q̇_d is the trajectory's own (no differencing, so no kick); at rest
/// the law is the PD on the measurement with K_p = k_θ, K_d = k_θ̇, the loop the LQR designed.
/// Digital: the simulator calls it once per control sample and holds u (zero-order hold).
#[derive(Clone, Debug, PartialEq)]
pub struct JointStateFeedback {
    /// [k_θ, k_θ̇] (V/rad, V·s/rad motor side; N·m/… for a torque source).
    pub k: [f64; 2],
    /// N = θ_m / q.
    pub gear_ratio: f64,
    /// |u| ≤ limit (the drive's V_max), if any.
    pub limit: Option<f64>,
}

impl JointStateFeedback {
    /// The command for one sample (see the type's docs).
    #[inline]
    pub fn update(&self, q: f64, qd: f64, q_ref: f64, qd_ref: f64) -> f64 {
        let n = self.gear_ratio;
        let u = self.k[0] * n * (q_ref - q) + self.k[1] * n * (qd_ref - qd);
        crate::actuator::saturate(u, self.limit)
    }
}

/// Independent-joint state feedback: one [`JointStateFeedback`] per joint (`"lqr"`).
#[derive(Clone, Debug)]
pub struct StateFeedback {
    name: String,
    /// The joints' laws, model order.
    pub joints: Vec<JointStateFeedback>,
}

impl StateFeedback {
    /// Named `name` (`"lqr"`).
    pub fn new(name: &str, joints: Vec<JointStateFeedback>) -> Self {
        Self { name: name.to_string(), joints }
    }
}

impl Controller for StateFeedback {
    fn name(&self) -> &str {
        &self.name
    }

    fn update(&mut self, input: &ControlInput, _dt: f64, u: &mut [f64]) {
        for (k, j) in self.joints.iter().enumerate() {
            u[k] = j.update(input.q[k], input.qd[k], input.q_ref[k], input.qd_ref[k]);
        }
    }

    fn reset(&mut self) {}
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_law_is_k_times_the_motor_side_state_error_saturated() {
        let j = JointStateFeedback { k: [3.0, 0.5], gear_ratio: 10.0, limit: Some(20.0) };
        // e_θ = 10 (1 − 0.8) = 2, e_θ̇ = 10 (0.1 − 0.3) = −2: u = 6 − 1
        assert!((j.update(0.8, 0.3, 1.0, 0.1) - 5.0).abs() < 1e-12);
        assert_eq!(j.update(0.0, 0.0, 1.0, 0.0), 20.0);
    }
}
