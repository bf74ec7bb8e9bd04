//! Model-based joint controllers: PD with gravity compensation, feedforward of the
//! reference's inverse dynamics plus PD, and computed torque — the step past independent-joint
//! PID the lecture points to. Each is a [`Controller`] the simulator runs like the PID.
//!
//! With M(q) = D(q) + N² J_m (the rigid body plus the rotors), n(q, q̇) = C(q, q̇) q̇ + g(q),
//! F(q̇) = N² B_m q̇ + |N| T_c (the drives' friction), e = q_d − q:
//!
//! | law | joint torque wanted τ |
//! |---|---|
//! | [`ControllerKind::PdGravity`] | τ_PD + g(q) |
//! | [`ControllerKind::Feedforward`] | M(q_d) q̈_d + n(q_d, q̇_d) + F(q̇_d) + τ_PD |
//! | [`ControllerKind::ComputedTorque`] | M(q) (q̈_d + K_d ė + K_p e) + n(q, q̇) + F(q̇) |
//!
//! and the command is that torque through the drive's inverse ([`DriveInverse`]): for a DC
//! motor the voltage that makes it at the joint, V = R_a τ / (N K_t) + K_b N q̇ (the current
//! τ / (N K_t) through the armature plus the back-EMF; L_a neglected), for a torque source
//! the torque itself; clamped to the drive's limit. The PD parts are the lecture's motor-side
//! PD in command units: u_PD = K_p N e − K_d N q̇ for PD + gravity (derivative on the
//! measurement; the gravity term in volts is R_a g / (N K_t), static), and
//! u_PD = K_p N e + K_d N ė for feedforward (ė from the reference's own velocity, no
//! differencing). Computed torque's gains are joint-side accelerations: K_p = ω², K_d = 2ζω
//! give every joint the error dynamics ë + K_d ė + K_p e = 0 when the model is exact.
//!
//! Coulomb friction is compensated by the sign of the reference velocity q̇_d in both model
//! terms (a measured velocity near rest would chatter). The controller's model may differ
//! from the plant's — scaled masses, a payload it does not know — to see robustness; then
//! nothing cancels exactly and the PD (or the K_p, K_d of computed torque) holds the error.
//!
//! Cost per control step: PD + gravity one gravity pass (an RNEA without velocities), the
//! other two one RNEA each (RNEA at (q, q̇, a) is M a + n in one O(n) pass, so computed torque
//! needs no CRBA). Nothing allocates after [`ModelBased::new`].

use super::pid::{ControlInput, Controller};
use super::spec::ControllerKind;
use super::tuning::Gains;
use crate::actuator::{saturate, ActuatorSpec, DcMotor, Drive};
use crate::dynamics;
use crate::error::InputError;
use crate::model::Model;
use crate::Data;

/// A drive seen backwards: the command that makes a joint torque.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DriveInverse {
    /// A DC motor: V = R_a τ / (N K_t) + K_b N q̇, limited to V_max.
    Motor {
        /// N.
        gear_ratio: f64,
        /// K_t [N·m/A].
        torque_constant: f64,
        /// K_b [V·s/rad].
        back_emf: f64,
        /// R_a [Ω].
        resistance: f64,
        /// V_max [V].
        limit: Option<f64>,
    },
    /// An ideal torque source: u = τ, limited.
    Torque {
        /// |τ| ≤ this [N·m].
        limit: Option<f64>,
    },
}

impl DriveInverse {
    /// The inverse of a joint's actuator: [`DriveInverse::motor`], or the torque itself
    /// within the source's limit.
    pub fn of(a: &ActuatorSpec) -> Self {
        match a {
            ActuatorSpec::Motor(m) => Self::motor(m),
            ActuatorSpec::Torque(t) => Self::Torque { limit: t.limit },
        }
    }

    /// The inverse of `motor`.
    pub fn motor(m: &DcMotor) -> Self {
        Self::Motor {
            gear_ratio: m.gear_ratio,
            torque_constant: m.torque_constant,
            back_emf: m.back_emf,
            resistance: m.resistance,
            limit: m.voltage_limit,
        }
    }

    /// The command [V or N·m] that makes joint torque `tau` [N·m] at joint velocity `qd`,
    /// before the limit.
    #[inline]
    pub fn command(&self, tau: f64, qd: f64) -> f64 {
        match *self {
            Self::Motor { gear_ratio: n, torque_constant, back_emf, resistance, .. } => {
                resistance * tau / (n * torque_constant) + back_emf * n * qd
            }
            Self::Torque { .. } => tau,
        }
    }

    /// The static part: the command that makes `tau` at rest (no back-EMF).
    #[inline]
    pub fn static_command(&self, tau: f64) -> f64 {
        self.command(tau, 0.0)
    }

    /// The command per unit of motor-side PD output: V per V for a motor (the PD is already
    /// in volts), 1 for a torque source.
    #[inline]
    fn gear_ratio(&self) -> f64 {
        match *self {
            Self::Motor { gear_ratio, .. } => gear_ratio,
            Self::Torque { .. } => 1.0,
        }
    }

    /// The command limit.
    #[inline]
    pub fn limit(&self) -> Option<f64> {
        match *self {
            Self::Motor { limit, .. } | Self::Torque { limit } => limit,
        }
    }
}

/// A model-based controller (one of [`ControllerKind::MODEL_BASED`]) over every joint.
#[derive(Clone, Debug)]
pub struct ModelBased {
    law: ControllerKind,
    /// The controller's model of the robot (its drives give the rotor and friction terms).
    model: Model,
    data: Data,
    drives: Vec<DriveInverse>,
    /// Per joint: PD + gravity and feedforward, motor side in command units (K_p [V/rad],
    /// K_d [V·s/rad]); computed torque, joint side (K_p [1/s²], K_d [1/s]). K_i unused (0).
    gains: Vec<Gains>,
    /// Scratch: accelerations, velocities.
    a: Vec<f64>,
    v: Vec<f64>,
}

impl ModelBased {
    /// `law` (a model-based [`ControllerKind`]) with the controller's own `model` (same joints as the plant's, possibly wrong
    /// masses or payload), each joint's drive inverse, and per-joint gains (see the field
    /// docs for their units).
    ///
    /// Errors: `law` not model based; counts that differ from `model.nv()`; non-finite gains, K_p ≤ 0, K_d < 0 for
    /// computed torque (the motor-side PD's K_d may be < 0, as the lecture's design gives it when
    /// the back-EMF damping exceeds 2ζωJ), or a
    /// K_i ≠ 0 (none of these laws integrates); for feedforward and computed torque a joint
    /// whose mass matrix entry M_kk is not positive at `q0` (the model lacks the inertia that
    /// joint moves: the law needs M(q)).
    pub fn new(
        law: ControllerKind,
        model: Model,
        drives: Vec<DriveInverse>,
        gains: Vec<Gains>,
        q0: &[f64],
    ) -> Result<Self, InputError> {
        if !law.is_model_based() {
            return Err(InputError::new(
                "controller",
                format!(
                    "'{}' is not a model-based law (expected pd-gravity, feedforward or computed-torque)",
                    law.name()
                ),
            ));
        }
        let n = model.nv();
        for (what, len) in [("drives", drives.len()), ("gains", gains.len()), ("q0", q0.len())] {
            if len != n {
                return Err(InputError::new(what, format!("expected {n} entries (one per joint), found {len}")));
            }
        }
        for (k, g) in gains.iter().enumerate() {
            let joint = &model.joints()[k].name;
            let item = || format!("{} gains of joint {} '{joint}'", law.name(), k + 1);
            if !(g.kp.is_finite() && g.kp > 0.0) {
                return Err(InputError::new(item(), format!("expected K_p finite and > 0, found {}", g.kp)));
            }
            // motor side, K_d < 0 is the PD design's (B_eff + K K_d is the damping); joint side, not
            if !(g.kd.is_finite() && (g.kd >= 0.0 || law != ControllerKind::ComputedTorque)) {
                return Err(InputError::new(item(), format!("expected K_d finite and ≥ 0, found {}", g.kd)));
            }
            if g.ki != 0.0 {
                return Err(InputError::new(item(), format!("{} has no integral action: K_i must be 0", law.name())));
            }
        }
        let mut data = Data::new(&model);
        if law != ControllerKind::PdGravity {
            let m = dynamics::crba_with_drives(&model, &mut data, q0);
            if let Some(k) = (0..n).find(|&k| !(m[(k, k)] > 0.0 && m[(k, k)].is_finite())) {
                return Err(InputError::new(
                    format!("controller '{}'", law.name()),
                    format!(
                        "needs the inertia moved by joint {} '{}' (M(q)_kk = {} at the initial q): the model has no \
                         mass or rotor inertia beyond that joint; give its links inertias or the drive a rotor_inertia",
                        k + 1,
                        model.joints()[k].name,
                        m[(k, k)]
                    ),
                ));
            }
        }
        Ok(Self { law, model, data, drives, gains, a: vec![0.0; n], v: vec![0.0; n] })
    }

    /// The law.
    pub fn law(&self) -> ControllerKind {
        self.law
    }

    /// The controller's model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The gains (units in the field docs).
    pub fn gains(&self) -> &[Gains] {
        &self.gains
    }
}

/// Joint-side Coulomb friction of `drive` by the sign of `v`: |N| T_c±, 0 at rest.
#[inline]
fn coulomb(drive: Option<&Drive>, v: f64) -> f64 {
    match drive {
        Some(d) if v > 0.0 => d.gear_ratio.abs() * d.coulomb_pos,
        Some(d) if v < 0.0 => d.gear_ratio.abs() * d.coulomb_neg,
        _ => 0.0,
    }
}

/// Joint-side viscous friction N² B_m v.
#[inline]
fn viscous(drive: Option<&Drive>, v: f64) -> f64 {
    drive.map_or(0.0, |d| d.gear_ratio * d.gear_ratio * d.viscous_friction * v)
}

impl Controller for ModelBased {
    fn name(&self) -> &str {
        self.law.name()
    }

    fn update(&mut self, input: &ControlInput, _dt: f64, u: &mut [f64]) {
        let n = self.model.nv();
        let (q, qd, qr, qdr, qddr) = (input.q, input.qd, input.q_ref, input.qd_ref, input.qdd_ref);
        match self.law {
            ControllerKind::PdGravity => {
                let g = dynamics::gravity(&self.model, &mut self.data, q);
                for k in 0..n {
                    let (gain, drive) = (self.gains[k], &self.drives[k]);
                    let r = drive.gear_ratio();
                    let pd = gain.kp * r * (qr[k] - q[k]) - gain.kd * r * qd[k];
                    u[k] = saturate(pd + drive.static_command(g[k]), drive.limit());
                }
            }
            ControllerKind::Feedforward => {
                let tau = dynamics::rnea(&self.model, &mut self.data, qr, qdr, qddr);
                for k in 0..n {
                    let (gain, drive) = (self.gains[k], &self.drives[k]);
                    let d = self.model.joints()[k].drive.as_ref();
                    let tau_ff = tau[k] + self.model.armature()[k] * qddr[k] + viscous(d, qdr[k]) + coulomb(d, qdr[k]);
                    let r = drive.gear_ratio();
                    let pd = gain.kp * r * (qr[k] - q[k]) + gain.kd * r * (qdr[k] - qd[k]);
                    u[k] = saturate(drive.command(tau_ff, qdr[k]) + pd, drive.limit());
                }
            }
            ControllerKind::ComputedTorque => {
                for k in 0..n {
                    let g = self.gains[k];
                    self.a[k] = qddr[k] + g.kd * (qdr[k] - qd[k]) + g.kp * (qr[k] - q[k]);
                    self.v[k] = qd[k];
                }
                let tau = dynamics::rnea(&self.model, &mut self.data, q, &self.v, &self.a);
                for k in 0..n {
                    let drive = &self.drives[k];
                    let d = self.model.joints()[k].drive.as_ref();
                    let t = tau[k] + self.model.armature()[k] * self.a[k] + viscous(d, qd[k]) + coulomb(d, qdr[k]);
                    u[k] = saturate(drive.command(t, qd[k]), drive.limit());
                }
            }
            // ModelBased::new refuses the independent-joint kinds
            ControllerKind::P | ControllerKind::Pd | ControllerKind::Pid | ControllerKind::Lqr => {
                unreachable!("not a model-based law")
            }
        }
    }

    fn reset(&mut self) {}
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_back() {
        for l in ControllerKind::ALL {
            assert_eq!(ControllerKind::parse(l.name()), Some(l));
        }
        assert_eq!(ControllerKind::parse("pid-gravity"), None);
    }

    #[test]
    fn the_drive_inverse_makes_the_torque_it_was_asked_for() {
        let m = DcMotor {
            rotor_inertia: 1e-4,
            viscous_friction: 1e-3,
            gear_ratio: -50.0,
            torque_constant: 0.2,
            back_emf: 0.25,
            resistance: 2.0,
            inductance: 0.0,
            voltage_limit: Some(1e3),
            current_limit: None,
        };
        let inv = DriveInverse::motor(&m);
        for (tau, qd) in [(3.0, 0.0), (-7.5, 1.2), (0.4, -2.0)] {
            let u = inv.command(tau, qd);
            // the motor's own forward model at that voltage gives the torque back
            let back = crate::actuator::Actuator::joint_torque(&m, u, qd);
            assert!((back - tau).abs() < 1e-12, "τ {tau} q̇ {qd}: {back}");
        }
        assert_eq!(DriveInverse::Torque { limit: None }.command(2.5, 9.0), 2.5);
    }
}
