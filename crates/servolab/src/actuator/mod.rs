//! Actuators: DC motors with gearboxes (docs/theory.md §2), behind the [`Actuator`] trait.
//!
//! [`Drive`] is a joint's motor and gear data as files hold it (the DH table's
//! `[links.drive]`, a drives file for URDFs): the electrical constants are optional there.
//! The rigid-body algorithms use only the parts the mechanics need (rotor inertia,
//! friction, gear ratio) and only when asked (`with_drives`).
//!
//! Control design and simulation see an actuator through [`Actuator`]: its linear
//! motor-side model J θ̈_m + B θ̇_m = K u − r τ ([`LinearActuator`]), its command limit and
//! the torque it puts on the joint. Two implementations: [`DcMotor`] (a [`Drive`] with all
//! its electrical constants; command in volts) and [`TorqueSource`] (an ideal torque
//! source at the joint; command in N·m). A new kind of actuator (a linearised hydraulic
//! servo, say) is one more implementation; the design code does not change.

mod motor;

pub(crate) use motor::saturate;
pub use motor::{Actuator, DcMotor, LinearActuator, TorqueSource};

use serde::{Deserialize, Serialize};

/// A DC motor with a gearbox driving one joint. Motor-side quantities; `q = θ_m / N`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Drive {
    /// Rotor inertia J_m [kg·m²] (motor side).
    #[serde(default)]
    pub rotor_inertia: f64,
    /// Viscous friction B_m [N·m·s/rad] (motor side).
    #[serde(default)]
    pub viscous_friction: f64,
    /// Coulomb friction for positive motor velocity T_c+ [N·m] (motor side, ≥ 0).
    #[serde(default)]
    pub coulomb_pos: f64,
    /// Coulomb friction for negative motor velocity T_c− [N·m] (motor side, ≤ 0, signed as
    /// the Robotics Toolbox holds it).
    #[serde(default)]
    pub coulomb_neg: f64,
    /// Gear ratio N = θ_m / q (signed: negative when the motor turns the other way).
    pub gear_ratio: f64,
    /// Torque constant K_t [N·m/A].
    #[serde(default)]
    pub torque_constant: Option<f64>,
    /// Back-EMF constant K_b [V·s/rad].
    #[serde(default)]
    pub back_emf: Option<f64>,
    /// Armature resistance R_a [Ω].
    #[serde(default)]
    pub resistance: Option<f64>,
    /// Armature inductance L_a [H] (0: neglected).
    #[serde(default)]
    pub inductance: Option<f64>,
    /// Voltage limit V_max [V] (|V| ≤ V_max).
    #[serde(default)]
    pub voltage_limit: Option<f64>,
    /// Current limit I_max [A] (|i_a| ≤ I_max).
    #[serde(default)]
    pub current_limit: Option<f64>,
}

impl Drive {
    /// A drive with only a gear ratio; everything else zero or absent.
    pub fn with_gear(gear_ratio: f64) -> Self {
        Self {
            rotor_inertia: 0.0,
            viscous_friction: 0.0,
            coulomb_pos: 0.0,
            coulomb_neg: 0.0,
            gear_ratio,
            torque_constant: None,
            back_emf: None,
            resistance: None,
            inductance: None,
            voltage_limit: None,
            current_limit: None,
        }
    }

    /// Reflected rotor inertia at the joint, N² J_m [kg·m²].
    #[inline]
    pub fn reflected_inertia(&self) -> f64 {
        self.gear_ratio * self.gear_ratio * self.rotor_inertia
    }

    /// Joint-side friction torque for joint velocity `qd` [rad/s]:
    /// N² B_m q̇ + |N| T_c± (T_c+ for q̇ > 0, T_c− for q̇ < 0, none at rest) [N·m].
    #[inline]
    pub fn friction_torque(&self, qd: f64) -> f64 {
        let n = self.gear_ratio;
        let coulomb = if qd > 0.0 {
            self.coulomb_pos
        } else if qd < 0.0 {
            self.coulomb_neg
        } else {
            0.0
        };
        n * n * self.viscous_friction * qd + n.abs() * coulomb
    }

    /// Checks the values are physically possible; `Err` names the field and the problem.
    pub fn validate(&self) -> Result<(), (&'static str, String)> {
        let finite = |name: &'static str, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err((name, format!("expected a finite number, found {v}")))
            }
        };
        finite("rotor_inertia", self.rotor_inertia)?;
        finite("viscous_friction", self.viscous_friction)?;
        finite("coulomb_pos", self.coulomb_pos)?;
        finite("coulomb_neg", self.coulomb_neg)?;
        finite("gear_ratio", self.gear_ratio)?;
        if self.rotor_inertia < 0.0 {
            return Err(("rotor_inertia", format!("expected ≥ 0, found {}", self.rotor_inertia)));
        }
        if self.viscous_friction < 0.0 {
            return Err(("viscous_friction", format!("expected ≥ 0, found {}", self.viscous_friction)));
        }
        if self.coulomb_pos < 0.0 {
            return Err(("coulomb_pos", format!("expected ≥ 0, found {}", self.coulomb_pos)));
        }
        if self.coulomb_neg > 0.0 {
            return Err((
                "coulomb_neg",
                format!("expected ≤ 0 (signed, as the Robotics Toolbox holds T_c−), found {}", self.coulomb_neg),
            ));
        }
        if self.gear_ratio == 0.0 {
            return Err(("gear_ratio", "expected a non-zero gear ratio, found 0".into()));
        }
        // the joint sees N² J_m, N² B_m and |N| T_c: each must stay a finite number
        let n = self.gear_ratio;
        let reflected = [n * n, n * n * self.rotor_inertia, n * n * self.viscous_friction, n * self.coulomb_pos];
        if !reflected.iter().all(|x| x.is_finite()) || !(n * self.coulomb_neg).is_finite() {
            return Err((
                "gear_ratio",
                format!(
                    "expected a gear ratio whose reflected terms N², N² J_m, N² B_m and |N| T_c are finite, \
                     found N = {n:e}"
                ),
            ));
        }
        let positive = |name: &'static str, v: Option<f64>| match v {
            Some(x) if !(x.is_finite() && x > 0.0) => Err((name, format!("expected a finite number > 0, found {x}"))),
            _ => Ok(()),
        };
        positive("torque_constant", self.torque_constant)?;
        positive("back_emf", self.back_emf)?;
        positive("resistance", self.resistance)?;
        positive("voltage_limit", self.voltage_limit)?;
        positive("current_limit", self.current_limit)?;
        if let Some(x) = self.inductance.filter(|x| !(x.is_finite() && *x >= 0.0)) {
            return Err(("inductance", format!("expected a finite number ≥ 0, found {x}")));
        }
        self.check_ranges()
    }

    /// Whether each field's magnitude lies in its [`DRIVE_RANGES`] range (0 is accepted where
    /// the field allows 0: J_m, B_m, T_c±, L_a). Signs and finiteness are [`Drive::validate`]'s.
    fn check_ranges(&self) -> Result<(), (&'static str, String)> {
        for r in &DRIVE_RANGES {
            let Some(v) = crate::model::drives::drive_field(self, r.field) else { continue };
            let m = v.abs();
            if (m == 0.0 && r.zero_ok) || (r.min..=r.max).contains(&m) {
                continue;
            }
            let what = if r.signed { "|value|" } else { "a value" };
            return Err((
                r.field,
                format!(
                    "expected {what} in [{:e}, {:e}]{}{} (the range of a physical drive), found {v:e}",
                    r.min,
                    r.max,
                    if r.unit.is_empty() { String::new() } else { format!(" {}", r.unit) },
                    if r.zero_ok { ", or 0" } else { "" }
                ),
            ));
        }
        Ok(())
    }
}

/// The range one drive field's magnitude may take ([`DRIVE_RANGES`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriveRange {
    /// The field, as [`crate::model::DRIVE_FIELDS`] names it.
    pub field: &'static str,
    /// Smallest magnitude accepted (other than 0 when `zero_ok`).
    pub min: f64,
    /// Largest magnitude accepted.
    pub max: f64,
    /// Whether 0 is accepted.
    pub zero_ok: bool,
    /// Whether the field is signed (its magnitude is checked).
    pub signed: bool,
    /// The unit, for the message.
    pub unit: &'static str,
}

/// The magnitudes a drive's fields may take: three or more decades beyond the drives of real
/// machines on each side (micro-motors have R_a ≈ 100 Ω and K_t ≈ 1e-3 N·m/A, the largest
/// servo motors R_a ≈ 0.01 Ω and K_t ≈ 10 N·m/A; gearboxes run from 1 to about 1e4), so that
/// a value outside is a typo or a unit slip, never a machine. Inside these ranges every
/// derived term (N² J_m, K_t K_b / R_a, K_t V_max / R_a) stays a finite double; a value such
/// as R_a = 1e-300 made a run fail later with "torque not finite". [`Drive::validate`]
/// applies them, so a drives file, a DH table's drive, a scenario's `drives.*` keys, a sweep
/// of them, a plant and a model built in code all get them.
pub const DRIVE_RANGES: [DriveRange; 11] = [
    DriveRange { field: "rotor_inertia", min: 1e-12, max: 1e3, zero_ok: true, signed: false, unit: "kg·m²" },
    DriveRange { field: "viscous_friction", min: 1e-12, max: 1e4, zero_ok: true, signed: false, unit: "N·m·s/rad" },
    DriveRange { field: "coulomb_pos", min: 1e-12, max: 1e4, zero_ok: true, signed: false, unit: "N·m" },
    DriveRange { field: "coulomb_neg", min: 1e-12, max: 1e4, zero_ok: true, signed: true, unit: "N·m" },
    DriveRange { field: "gear_ratio", min: 1e-3, max: 1e5, zero_ok: false, signed: true, unit: "" },
    DriveRange { field: "torque_constant", min: 1e-6, max: 1e3, zero_ok: false, signed: false, unit: "N·m/A" },
    DriveRange { field: "back_emf", min: 1e-6, max: 1e3, zero_ok: false, signed: false, unit: "V·s/rad" },
    DriveRange { field: "resistance", min: 1e-6, max: 1e6, zero_ok: false, signed: false, unit: "Ω" },
    DriveRange { field: "inductance", min: 1e-12, max: 1e3, zero_ok: true, signed: false, unit: "H" },
    DriveRange { field: "voltage_limit", min: 1e-3, max: 1e6, zero_ok: false, signed: false, unit: "V" },
    DriveRange { field: "current_limit", min: 1e-6, max: 1e6, zero_ok: false, signed: false, unit: "A" },
];

/// The actuator of one joint, as a simulation drives it.
#[derive(Clone, Debug, PartialEq)]
pub enum ActuatorSpec {
    /// The joint's drive as a DC motor (command in volts).
    Motor(DcMotor),
    /// An ideal torque source (command in N·m), for a joint without a drive.
    Torque(TorqueSource),
}

impl ActuatorSpec {
    /// The actuator behind the [`Actuator`] trait.
    pub fn actuator(&self) -> &dyn Actuator {
        match self {
            Self::Motor(m) => m,
            Self::Torque(t) => t,
        }
    }

    /// Every joint's actuator on `model`: a DC motor where the joint has a drive, an ideal
    /// torque source limited to the joint's effort limit (none when infinite) where it has
    /// none.
    ///
    /// Errors: a joint whose drive lacks the electrical constants a DC motor needs.
    pub fn of_model(model: &crate::Model) -> Result<Vec<ActuatorSpec>, MissingConstants> {
        model
            .joints()
            .iter()
            .enumerate()
            .map(|(k, j)| match &j.drive {
                None => {
                    let effort = j.limits.effort;
                    Ok(Self::Torque(TorqueSource { limit: effort.is_finite().then_some(effort) }))
                }
                Some(d) => DcMotor::from_drive(d).map(Self::Motor).map_err(|missing| MissingConstants {
                    joint: k,
                    name: j.name.clone(),
                    missing,
                }),
            })
            .collect()
    }
}

/// A joint whose drive cannot be simulated as a DC motor: the constants it lacks.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "joint {} '{name}': drive lacks {}; a scenario drives a joint with a DC motor (it needs K_t and R_a; K_b \
     defaults to K_t) or, when the joint has no drive at all, with an ideal torque source: add torque_constant and \
     resistance to the drive, or remove the drive",
    .joint + 1,
    .missing.join(" and ")
)]
pub struct MissingConstants {
    /// The joint (0-based).
    pub joint: usize,
    /// Its name.
    pub name: String,
    /// The drive keys missing (`torque_constant`, `resistance`).
    pub missing: Vec<&'static str>,
}
