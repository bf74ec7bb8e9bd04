//! The [`Actuator`] trait and its two implementations, [`DcMotor`] and [`TorqueSource`].

use super::Drive;

/// An actuator's linear model on its own (motor) side, the form the lecture designs with
/// (docs/theory.md §2–3):
///
/// ```text
/// J θ̈_m + B θ̇_m = K u − r τ,      q = r θ_m,  r = 1 / N
/// ```
///
/// with u the command (volts for a DC motor, N·m for a torque source) and τ the load torque
/// at the joint. Coulomb friction is not in it (it is not linear); the simulator adds it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearActuator {
    /// J: rotor inertia, motor side [kg·m²] (0 for an ideal torque source).
    pub inertia: f64,
    /// B: effective damping, motor side, B_m + K_t K_b / R_a for a DC motor [N·m·s/rad].
    pub damping: f64,
    /// K: command gain [N·m per unit of command], K_t / R_a for a DC motor [N·m/V].
    pub gain: f64,
    /// N = θ_m / q, signed.
    pub gear_ratio: f64,
    /// |u| ≤ this, if limited [V or N·m].
    pub command_limit: Option<f64>,
    /// Unit of the command: "V" or "N·m".
    pub command_unit: &'static str,
}

/// Something that drives a joint. The design code ([`crate::control::tuning`]) and the
/// simulator see actuators only through this trait.
pub trait Actuator {
    /// A short name of the kind: `"dc-motor"`, `"torque-source"`.
    fn kind(&self) -> &'static str;
    /// The linear motor-side model.
    fn linear(&self) -> LinearActuator;
    /// Torque on the joint [N·m] for command `u` at joint velocity `qd` [rad/s], with the
    /// command saturated at its limit and the current quasi-static (L_a = 0) and limited.
    /// Rotor inertia and friction are not in it: the dynamics' `*_with_drives` count them
    /// (once).
    fn joint_torque(&self, u: f64, qd: f64) -> f64;
}

/// A permanent-magnet DC motor with a gearbox (docs/theory.md §2), every constant known.
#[derive(Clone, Debug, PartialEq)]
pub struct DcMotor {
    /// J_m [kg·m²], motor side.
    pub rotor_inertia: f64,
    /// B_m [N·m·s/rad], motor side.
    pub viscous_friction: f64,
    /// N = θ_m / q, signed.
    pub gear_ratio: f64,
    /// K_t [N·m/A].
    pub torque_constant: f64,
    /// K_b [V·s/rad].
    pub back_emf: f64,
    /// R_a [Ω].
    pub resistance: f64,
    /// L_a [H] (0: neglected).
    pub inductance: f64,
    /// V_max [V].
    pub voltage_limit: Option<f64>,
    /// I_max [A].
    pub current_limit: Option<f64>,
}

impl DcMotor {
    /// The motor of `drive`, or the names of the constants it lacks (`torque_constant`,
    /// `resistance`). A missing `back_emf` is taken equal to `torque_constant` (in SI units
    /// K_b = K_t for a permanent-magnet DC motor); a missing inductance is 0.
    pub fn from_drive(drive: &Drive) -> Result<Self, Vec<&'static str>> {
        let mut missing = Vec::new();
        if drive.torque_constant.is_none() {
            missing.push("torque_constant");
        }
        if drive.resistance.is_none() {
            missing.push("resistance");
        }
        match (drive.torque_constant, drive.resistance) {
            (Some(kt), Some(ra)) => Ok(Self {
                rotor_inertia: drive.rotor_inertia,
                viscous_friction: drive.viscous_friction,
                gear_ratio: drive.gear_ratio,
                torque_constant: kt,
                back_emf: drive.back_emf.unwrap_or(kt),
                resistance: ra,
                inductance: drive.inductance.unwrap_or(0.0),
                voltage_limit: drive.voltage_limit,
                current_limit: drive.current_limit,
            }),
            _ => Err(missing),
        }
    }

    /// The drive this motor is (no Coulomb friction: the motor does not hold it), for
    /// [`Drive::validate`].
    pub fn to_drive(&self) -> Drive {
        Drive {
            rotor_inertia: self.rotor_inertia,
            viscous_friction: self.viscous_friction,
            coulomb_pos: 0.0,
            coulomb_neg: 0.0,
            gear_ratio: self.gear_ratio,
            torque_constant: Some(self.torque_constant),
            back_emf: Some(self.back_emf),
            resistance: Some(self.resistance),
            inductance: Some(self.inductance),
            voltage_limit: self.voltage_limit,
            current_limit: self.current_limit,
        }
    }

    /// B_eff = B_m + K_t K_b / R_a [N·m·s/rad], motor side.
    pub fn effective_damping(&self) -> f64 {
        self.viscous_friction + self.torque_constant * self.back_emf / self.resistance
    }

    /// K = K_t / R_a [N·m/V].
    pub fn voltage_gain(&self) -> f64 {
        self.torque_constant / self.resistance
    }

    /// The applied voltage and the quasi-static armature current (L_a neglected) for the
    /// command `u` at joint velocity `qd`: V = u saturated at V_max, i = (V − K_b N q̇) / R_a;
    /// when that i passes I_max, the current-limited amplifier holds i = ±I_max and applies
    /// only the voltage that drives it, V = R_a i + K_b N q̇ (so V i = R_a i² + K_b N q̇ i
    /// still holds: the energy balance closes).
    #[inline]
    pub fn voltage_and_current(&self, u: f64, qd: f64) -> (f64, f64) {
        let v = saturate(u, self.voltage_limit);
        let emf = self.back_emf * self.gear_ratio * qd;
        let free = (v - emf) / self.resistance;
        let i = saturate(free, self.current_limit);
        if i == free {
            (v, i)
        } else {
            (self.resistance * i + emf, i)
        }
    }
}

impl Actuator for DcMotor {
    fn kind(&self) -> &'static str {
        "dc-motor"
    }

    fn linear(&self) -> LinearActuator {
        LinearActuator {
            inertia: self.rotor_inertia,
            damping: self.effective_damping(),
            gain: self.voltage_gain(),
            gear_ratio: self.gear_ratio,
            command_limit: self.voltage_limit,
            command_unit: "V",
        }
    }

    fn joint_torque(&self, u: f64, qd: f64) -> f64 {
        self.gear_ratio * self.torque_constant * self.voltage_and_current(u, qd).1
    }
}

/// An ideal torque source at the joint (N = 1, no rotor): the command is the joint torque.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TorqueSource {
    /// |τ| ≤ this [N·m], if limited.
    pub limit: Option<f64>,
}

impl Actuator for TorqueSource {
    fn kind(&self) -> &'static str {
        "torque-source"
    }

    fn linear(&self) -> LinearActuator {
        LinearActuator {
            inertia: 0.0,
            damping: 0.0,
            gain: 1.0,
            gear_ratio: 1.0,
            command_limit: self.limit,
            command_unit: "N·m",
        }
    }

    fn joint_torque(&self, u: f64, _qd: f64) -> f64 {
        saturate(u, self.limit)
    }
}

/// `x` limited to ±`limit` (unchanged without a limit).
#[inline]
pub(crate) fn saturate(x: f64, limit: Option<f64>) -> f64 {
    match limit {
        Some(l) => x.clamp(-l, l),
        None => x,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn motor() -> DcMotor {
        let mut d = Drive::with_gear(-50.0);
        d.rotor_inertia = 2e-4;
        d.viscous_friction = 1e-3;
        d.torque_constant = Some(0.2);
        d.resistance = Some(2.0);
        d.voltage_limit = Some(24.0);
        DcMotor::from_drive(&d).unwrap()
    }

    #[test]
    fn linear_model_is_the_lecture_reduction() {
        // docs/theory.md §2 with L_a = 0: B_eff = B_m + K_t K_b / R_a, K = K_t / R_a, K_b = K_t here
        let m = motor();
        let l = m.linear();
        assert_eq!(l.damping, 1e-3 + 0.2 * 0.2 / 2.0);
        assert_eq!(l.gain, 0.1);
        assert_eq!(l.gear_ratio, -50.0);
        assert_eq!(l.command_limit, Some(24.0));
    }

    #[test]
    fn joint_torque_is_n_kt_i_with_back_emf_and_saturation() {
        let m = motor();
        // at rest: i = V / R_a, τ = N K_t i
        assert!((m.joint_torque(10.0, 0.0) - (-50.0 * 0.2 * 5.0)).abs() < 1e-12);
        // saturated at 24 V
        assert_eq!(m.joint_torque(100.0, 0.0), m.joint_torque(24.0, 0.0));
        // back-EMF: θ̇_m = N q̇; V = K_b θ̇_m gives zero current
        let qd = 1.0;
        let v = m.back_emf * m.gear_ratio * qd;
        assert!(m.joint_torque(v, qd).abs() < 1e-12);
    }

    #[test]
    fn missing_constants_are_named() {
        let d = Drive::with_gear(10.0);
        assert_eq!(DcMotor::from_drive(&d).unwrap_err(), vec!["torque_constant", "resistance"]);
    }

    #[test]
    fn torque_source_passes_the_command_through_its_limit() {
        let t = TorqueSource { limit: Some(5.0) };
        assert_eq!(t.joint_torque(3.0, 10.0), 3.0);
        assert_eq!(t.joint_torque(-9.0, 0.0), -5.0);
        assert_eq!(t.linear().gain, 1.0);
    }
}
