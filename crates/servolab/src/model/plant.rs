//! [`plant_model`]: a one-joint model whose independent-joint model is exactly a given plant
//! K / (J s² + B s) — the lecture's bare plant (its Simulink example, J = B = K = 1) as a
//! robot that `run` and `sweep` can simulate.
//!
//! The model is one revolute joint `plant` about the vertical z axis (gravity (0, 0, −9.81)
//! m/s² along it, so no gravity torque) carrying a massless link, driven by a DC motor:
//!
//! | drive field | value | why |
//! |---|---|---|
//! | rotor inertia J_m | J | J_eff = J_m + d_kk / N² = J, since the link has d_kk = 0 |
//! | gear ratio N | `gear_ratio` (default 1) | J_eff, B_eff and K do not depend on it |
//! | resistance R_a | 1 Ω | |
//! | torque constant K_t | K | K = K_t / R_a |
//! | back-EMF K_b | B / K | B_eff = B_m + K_t K_b / R_a = K (B / K) |
//! | viscous friction B_m | 0 | |
//! | voltage limit V_max | `voltage_limit` (default none) | |
//!
//! So J_eff = J exactly and K = K exactly; B_eff = K (B / K) equals B to within one rounding
//! (exactly when B / K is exact, as for J = B = K = 1). The motor is the lecture's model with
//! L_a = 0, so the simulated loop is the linear plant itself, motor side (θ_m = N q). B must
//! be > 0 (a DC motor's back-EMF constant is > 0).

use super::{JointSpec, Model, ModelBuilder};
use crate::actuator::Drive;
use crate::error::InputError;
use crate::spatial::{Transform, Vec3};

/// A bare plant K / (J s² + B s), motor side, and its drive's gear ratio and voltage limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantSpec {
    /// J [kg·m²] > 0.
    pub inertia: f64,
    /// B [N·m·s/rad] > 0.
    pub damping: f64,
    /// K [N·m/V] > 0.
    pub gain: f64,
    /// V_max [V] > 0, or none.
    pub voltage_limit: Option<f64>,
    /// N, finite and non-zero (1: the joint is the motor shaft).
    pub gear_ratio: f64,
}

/// The name of the plant model's one joint.
pub const PLANT_JOINT: &str = "plant";

/// The one-joint model of `p` (see the module docs). Errors name the field (`inertia`,
/// `damping`, `gain`, `voltage_limit`, `gear_ratio`) and what was expected.
pub fn plant_model(p: &PlantSpec) -> Result<Model, InputError> {
    let positive = |name: &str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(InputError::new(name, format!("expected a finite number > 0, found {v}")))
        }
    };
    positive("inertia", p.inertia)?;
    positive("damping", p.damping)?;
    positive("gain", p.gain)?;
    if let Some(v) = p.voltage_limit {
        positive("voltage_limit", v)?;
    }
    if !(p.gear_ratio.is_finite() && p.gear_ratio != 0.0) {
        return Err(InputError::new(
            "gear_ratio",
            format!("expected a finite non-zero number, found {}", p.gear_ratio),
        ));
    }
    let drive = Drive {
        rotor_inertia: p.inertia,
        viscous_friction: 0.0,
        coulomb_pos: 0.0,
        coulomb_neg: 0.0,
        gear_ratio: p.gear_ratio,
        torque_constant: Some(p.gain),
        back_emf: Some(p.damping / p.gain),
        resistance: Some(1.0),
        inductance: None,
        voltage_limit: p.voltage_limit,
        current_limit: None,
    };
    // the drive's ranges, named by the plant's keys (K_t = K, K_b = B / K, J_m = J)
    drive.validate().map_err(|(field, m)| match field {
        "torque_constant" => InputError::new("gain", format!("{m} (K_t = K at R_a = 1 Ω)")),
        "back_emf" => InputError::new("damping", format!("{m} (K_b = B / K at R_a = 1 Ω)")),
        "rotor_inertia" => InputError::new("inertia", format!("{m} (J_m = J)")),
        _ => InputError::new(field, m),
    })?;
    let mut b = ModelBuilder::new("plant");
    let mut joint = JointSpec::revolute(PLANT_JOINT, None, Transform::identity(), Vec3::from([0.0, 0.0, 1.0]));
    joint.continuous = true;
    joint.drive = Some(drive);
    joint.child_link = "rotor".to_string();
    joint.parent_link = "base".to_string();
    b.add_joint(joint)?;
    b.build()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actuator::{Actuator, DcMotor};

    #[test]
    fn the_joint_model_is_the_plant() {
        let p = PlantSpec { inertia: 1.0, damping: 1.0, gain: 1.0, voltage_limit: None, gear_ratio: 1.0 };
        let m = plant_model(&p).unwrap();
        assert_eq!(m.nv(), 1);
        let motor = DcMotor::from_drive(m.joint(0).drive.as_ref().unwrap()).unwrap();
        let l = motor.linear();
        assert_eq!((l.inertia, l.damping, l.gain), (1.0, 1.0, 1.0));
        for bad in [0.0, -1.0, f64::NAN] {
            assert_eq!(plant_model(&PlantSpec { damping: bad, ..p }).unwrap_err().item, "damping");
        }
    }
}
