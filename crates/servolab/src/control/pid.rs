//! The [`Controller`] trait and the independent-joint PID (P, PD, PID on every joint).

use super::tuning::{Derivative, Gains};

/// What a controller sees at a sample: time, measured joint state and the reference.
#[derive(Clone, Copy, Debug)]
pub struct ControlInput<'a> {
    /// Sample time [s].
    pub t: f64,
    /// Measured joint positions q.
    pub q: &'a [f64],
    /// Measured joint velocities q̇.
    pub qd: &'a [f64],
    /// Reference q_d.
    pub q_ref: &'a [f64],
    /// Reference velocity q̇_d.
    pub qd_ref: &'a [f64],
    /// Reference acceleration q̈_d.
    pub qdd_ref: &'a [f64],
}

/// A digital joint controller: called once per sample, its commands held until the next
/// (zero-order hold). A new controller is one new type implementing this; the simulator does
/// not change.
pub trait Controller: Send {
    /// A short name (`"pid"`, `"pd"`, …).
    fn name(&self) -> &str;
    /// Commands `u` (one per joint: V for a DC motor, N·m for a torque source) for the
    /// sample `input`; `dt` is the time since the previous sample (0 at the first). Must
    /// not allocate.
    fn update(&mut self, input: &ControlInput, dt: f64, u: &mut [f64]);
    /// Back to the initial state (integrators and filters emptied).
    fn reset(&mut self);
}

/// Anti-windup of the integral term when the command saturates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AntiWindup {
    /// Integrate always.
    None,
    /// Conditional integration: stop integrating while the command is saturated and the
    /// error would drive it further into the limit.
    Clamp,
    /// Back-calculation (Åström & Hägglund): the integral is pulled back by
    /// (u_sat − u) / T_t, with tracking time T_t [s].
    BackCalculation {
        /// T_t [s] > 0.
        tracking_time: f64,
    },
}

/// One joint's PID on the motor side: e_m = N (q_d − q), θ̇_m = N q̇,
///
/// ```text
/// u = K_p e_m + I + D,   İ = K_i e_m (with anti-windup),
/// D = −K_d θ̇_m                              (derivative on the measurement)
/// D = K_d (N Δq_d / T_s − θ̇_m)               (derivative on the error)
/// ```
///
/// The integral is forward Euler on the sampled error, the standard discretisation of a
/// digital PI (Åström & Wittenmark, Computer-Controlled Systems, §8.3): at sample k,
/// I_k = I_{k−1} + K_i (t_k − t_{k−1}) e_{m,k−1} (I_0 = 0), so every sample's error counts
/// over the period after it, the first sample's included; the anti-windup acts on the same
/// step with the previous sample's command.
///
/// With the derivative on the error, the reference's part is the backward difference of the
/// sampled reference, as a digital controller computes it: a step gives a one-sample kick of
/// K_d N Δq_d / T_s (the analysis's zeros); the measured part uses the velocity. An optional
/// first-order filter with time constant T_f acts on D (backward Euler). The command is
/// limited to ±`limit` (the drive's V_max), which the anti-windup uses.
#[derive(Clone, Debug, PartialEq)]
pub struct JointPid {
    /// K_p, K_d, K_i (motor side).
    pub gains: Gains,
    /// N = θ_m / q.
    pub gear_ratio: f64,
    /// Derivative placement.
    pub derivative: Derivative,
    /// Derivative filter time constant T_f [s] (0: none).
    pub filter: f64,
    /// Anti-windup.
    pub anti_windup: AntiWindup,
    /// |u| ≤ limit, if any.
    pub limit: Option<f64>,
    integral: f64,
    d_state: f64,
    prev_ref: Option<f64>,
    /// The previous sample's error e_m, command u and saturated command, for its integral step.
    pending: Option<(f64, f64, f64)>,
}

impl JointPid {
    /// A PID with zero initial state.
    pub fn new(gains: Gains, gear_ratio: f64, derivative: Derivative, limit: Option<f64>) -> Self {
        Self {
            gains,
            gear_ratio,
            derivative,
            filter: 0.0,
            anti_windup: AntiWindup::Clamp,
            limit,
            integral: 0.0,
            d_state: 0.0,
            prev_ref: None,
            pending: None,
        }
    }

    /// The integral term I [command units].
    pub fn integral(&self) -> f64 {
        self.integral
    }

    /// The command for one sample (see the type's docs).
    #[inline]
    pub fn update(&mut self, q: f64, qd: f64, q_ref: f64, dt: f64) -> f64 {
        let n = self.gear_ratio;
        let g = self.gains;
        let e = n * (q_ref - q);
        let motor_speed = n * qd;
        let raw_d = match self.derivative {
            Derivative::Measurement => -g.kd * motor_speed,
            Derivative::Error => {
                let ref_rate = match self.prev_ref {
                    Some(prev) if dt > 0.0 => n * (q_ref - prev) / dt,
                    _ => 0.0,
                };
                g.kd * (ref_rate - motor_speed)
            }
        };
        self.prev_ref = Some(q_ref);
        let d = if self.filter > 0.0 && dt > 0.0 {
            self.d_state += dt / (self.filter + dt) * (raw_d - self.d_state);
            self.d_state
        } else {
            self.d_state = raw_d;
            raw_d
        };
        // forward Euler: the previous sample's error over the interval since then
        if let Some((e_prev, u_prev, u_sat_prev)) = self.pending.filter(|_| g.ki != 0.0 && dt > 0.0) {
            let di = g.ki * e_prev * dt;
            match self.anti_windup {
                AntiWindup::None => self.integral += di,
                AntiWindup::Clamp => {
                    // integrate unless saturated and the error pushes further into the limit
                    if u_prev == u_sat_prev || di.signum() != u_prev.signum() {
                        self.integral += di;
                    }
                }
                AntiWindup::BackCalculation { tracking_time } => {
                    self.integral += di + (u_sat_prev - u_prev) * dt / tracking_time;
                }
            }
        }
        let u = g.kp * e + self.integral + d;
        let u_sat = crate::actuator::saturate(u, self.limit);
        self.pending = Some((e, u, u_sat));
        u_sat
    }

    /// Empties the integrator and the filter.
    pub fn reset(&mut self) {
        self.integral = 0.0;
        self.d_state = 0.0;
        self.prev_ref = None;
        self.pending = None;
    }
}

/// Independent-joint control: one [`JointPid`] per joint (P: K_d = K_i = 0; PD: K_i = 0).
#[derive(Clone, Debug)]
pub struct IndependentPid {
    name: String,
    /// The joints' controllers, model order.
    pub joints: Vec<JointPid>,
}

impl IndependentPid {
    /// Named `name` (`"pid"`, `"pd"`, `"p"`).
    pub fn new(name: &str, joints: Vec<JointPid>) -> Self {
        Self { name: name.to_string(), joints }
    }
}

impl Controller for IndependentPid {
    fn name(&self) -> &str {
        &self.name
    }

    fn update(&mut self, input: &ControlInput, dt: f64, u: &mut [f64]) {
        // one length check per slice, not one per joint and slice
        let n = self.joints.len();
        let (q, qd, q_ref) = (&input.q[..n], &input.qd[..n], &input.q_ref[..n]);
        for ((((pid, u), &q), &qd), &q_ref) in self.joints.iter_mut().zip(&mut u[..n]).zip(q).zip(qd).zip(q_ref) {
            *u = pid.update(q, qd, q_ref, dt);
        }
    }

    fn reset(&mut self) {
        self.joints.iter_mut().for_each(JointPid::reset);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pd_on_measurement_is_kp_e_minus_kd_velocity_on_the_motor_side() {
        let g = Gains { kp: 2.0, kd: 0.5, ki: 0.0 };
        let mut c = JointPid::new(g, 10.0, Derivative::Measurement, None);
        // e_m = 10 (1 − 0.2) = 8, θ̇_m = 10 · 0.3 = 3: u = 16 − 1.5
        assert!((c.update(0.2, 0.3, 1.0, 1e-3) - 14.5).abs() < 1e-12);
    }

    #[test]
    fn derivative_on_error_kicks_on_a_step() {
        let g = Gains { kp: 1.0, kd: 0.1, ki: 0.0 };
        let mut c = JointPid::new(g, 1.0, Derivative::Error, None);
        assert_eq!(c.update(0.0, 0.0, 0.0, 0.0), 0.0);
        // the reference jumps by 1 in one 1 ms sample: K_d · 1 / 1e-3 = 100 on top of K_p e = 1
        assert!((c.update(0.0, 0.0, 1.0, 1e-3) - 101.0).abs() < 1e-9);
        assert!((c.update(0.0, 0.0, 1.0, 1e-3) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_integral_is_forward_euler_counting_the_first_sample() {
        let g = Gains { kp: 0.0, kd: 0.0, ki: 4.0 };
        let mut c = JointPid::new(g, 2.0, Derivative::Measurement, None);
        c.anti_windup = AntiWindup::None;
        // e_m = N (q_d − q): 2·(1 − 0) = 2 at t = 0, 2·(1 − 0.5) = 1 at t = 0.1
        assert_eq!(c.update(0.0, 0.0, 1.0, 0.0), 0.0);
        // I_1 = K_i T e_0 = 4 · 0.1 · 2
        assert!((c.update(0.5, 0.0, 1.0, 0.1) - 0.8).abs() < 1e-15);
        // I_2 = I_1 + K_i T e_1 = 0.8 + 4 · 0.25 · 1
        assert!((c.update(0.5, 0.0, 1.0, 0.25) - 1.8).abs() < 1e-15);
    }

    #[test]
    fn clamping_stops_the_integral_while_saturated() {
        let g = Gains { kp: 1.0, kd: 0.0, ki: 10.0 };
        let mut free = JointPid::new(g, 1.0, Derivative::Measurement, Some(0.5));
        free.anti_windup = AntiWindup::None;
        let mut clamped = JointPid::new(g, 1.0, Derivative::Measurement, Some(0.5));
        for _ in 0..100 {
            assert_eq!(free.update(0.0, 0.0, 1.0, 1e-2), 0.5);
            clamped.update(0.0, 0.0, 1.0, 1e-2);
        }
        // forward Euler: after 100 samples, 99 periods of K_i e T = 10 · 1 · 0.01
        assert!((free.integral() - 9.9).abs() < 1e-9);
        assert_eq!(clamped.integral(), 0.0);
        let mut back = JointPid::new(g, 1.0, Derivative::Measurement, Some(0.5));
        back.anti_windup = AntiWindup::BackCalculation { tracking_time: 0.1 };
        for _ in 0..1000 {
            back.update(0.0, 0.0, 1.0, 1e-2);
        }
        // steady state of İ = K_i e + (u_sat − u)/T_t with u = K_p e + I: 0 = 10 + (0.5 − 1 − I)/0.1, I = 0.5
        assert!((back.integral() - 0.5).abs() < 1e-6, "{}", back.integral());
    }
}
