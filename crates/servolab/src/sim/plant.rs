//! The robot with its drives as an ODE system (docs/theory.md §1–2 and §8).
//!
//! State x = [q; q̇; i], with i the armature currents of the DC motors whose inductance
//! L_a > 0 (the others are quasi-static, i = (V − K_b θ̇_m) / R_a, the lecture's reduced
//! form). The commands u are held between samples (set by the simulator). Per joint:
//!
//! ```text
//! DC motor:       τ = N K_t sat_I(i),   L_a di/dt = sat_V(u) − R_a i − K_b N q̇
//! torque source:  τ = sat(u)
//! robot:          (D(q) + N² J_m) q̈ + C q̇ + g + N² B_m q̇ + |N| T_c± + d(t) = τ
//! ```
//!
//! so the rotor inertia and the friction are counted once (the dynamics' `*_with_drives`).
//!
//! Coulomb friction switches at q̇ = 0. Its direction is a discrete *mode* per joint, held
//! during a step and updated between steps ([`OdeSystem::on_step`]): a joint whose velocity
//! reverses either keeps moving the other way or, when the torque on it cannot overcome
//! T_c, sticks — its velocity is set to 0 and the friction holds it (up to |N| T_c±) until
//! the torque breaks it away. An event-locating integrator stops exactly where a velocity
//! crosses zero or a stuck joint breaks away, so friction neither stalls it nor blurs it.

use super::setup::DisturbanceSettings;
use crate::actuator::ActuatorSpec;
use crate::actuator::{saturate, Actuator};
use crate::dynamics;
use crate::model::Model;
use crate::sim::OdeSystem;
use crate::Data;

/// Friction direction of one joint between steps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrictionMode {
    /// Moving forward: T_c+ opposes.
    Forward,
    /// Moving backward: T_c− opposes.
    Backward,
    /// At rest, held by static friction.
    Stuck,
}

/// Why the plant's derivative f(t, x) was not finite at a finite state: what
/// [`RobotPlant::take_fault`] reports, for the simulator's [`Failure`](super::Failure).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlantFault {
    /// The net torque on `joint` (actuator − disturbance) is NaN or ∞.
    Torque {
        /// The joint (0-based).
        joint: usize,
    },
    /// D(q) (with the rotors' N² J_m) is singular: the articulated inertia of `joint` about
    /// its axis — the inertia of the links it moves, as the ABA sees it — is zero, so q̈ is
    /// 0/0 or x/0 there (and the NaN spreads to the joints towards the base).
    Singular {
        /// The joint (0-based) whose articulated inertia is zero, the last in model order
        /// (on a chain, the one farthest from the base: the NaN starts there).
        joint: usize,
    },
    /// q̈ of `joint` overflowed with finite torques and a regular D(q).
    Acceleration {
        /// The joint (0-based).
        joint: usize,
    },
    /// di/dt of `joint`'s motor is not finite.
    Current {
        /// The joint (0-based).
        joint: usize,
    },
}

/// The robot, its actuators and the disturbance, as an [`OdeSystem`].
pub struct RobotPlant<'m> {
    model: &'m Model,
    data: Data,
    actuators: Vec<ActuatorSpec>,
    disturbance: DisturbanceSettings,
    /// Commands held until the next sample.
    pub u: Vec<f64>,
    /// Index into x of each joint's current state (motors with L_a > 0).
    current_index: Vec<Option<usize>>,
    coulomb: Vec<(f64, f64)>,
    modes: Vec<FrictionMode>,
    stuck_inertia: Vec<f64>,
    tau: Vec<f64>,
    accel: Vec<f64>,
    modes_changed: bool,
    /// The last non-finite derivative seen by [`OdeSystem::rhs`], until taken.
    fault: Option<PlantFault>,
    n: usize,
    dim: usize,
}

impl<'m> RobotPlant<'m> {
    /// The plant of `model` with one actuator per joint.
    pub fn new(model: &'m Model, actuators: Vec<ActuatorSpec>, disturbance: DisturbanceSettings) -> Self {
        let n = model.nv();
        assert_eq!(actuators.len(), n, "one actuator per joint");
        let mut dim = 2 * n;
        let current_index = actuators
            .iter()
            .map(|a| match a {
                ActuatorSpec::Motor(m) if m.inductance > 0.0 => {
                    dim += 1;
                    Some(dim - 1)
                }
                _ => None,
            })
            .collect();
        // joint-side Coulomb friction |N| T_c± of each drive
        let coulomb = model
            .joints()
            .iter()
            .map(|j| {
                j.drive
                    .as_ref()
                    .map_or((0.0, 0.0), |d| (d.gear_ratio.abs() * d.coulomb_pos, d.gear_ratio.abs() * d.coulomb_neg))
            })
            .collect();
        Self {
            model,
            data: Data::new(model),
            actuators,
            disturbance,
            u: vec![0.0; n],
            current_index,
            coulomb,
            modes: vec![FrictionMode::Forward; n],
            stuck_inertia: vec![0.0; n],
            tau: vec![0.0; n],
            accel: vec![0.0; n],
            modes_changed: true,
            fault: None,
            n,
            dim,
        }
    }

    /// The model.
    pub fn model(&self) -> &'m Model {
        self.model
    }

    /// The actuators, model order.
    pub fn actuators(&self) -> &[ActuatorSpec] {
        &self.actuators
    }

    /// The friction modes, model order.
    pub fn modes(&self) -> &[FrictionMode] {
        &self.modes
    }

    /// Initial state [q; q̇; i = 0] into `x` (len [`OdeSystem::dim`]), and the friction
    /// modes for it.
    pub fn initial_state(&mut self, q: &[f64], qd: &[f64], x: &mut [f64]) {
        let n = self.n;
        x[..n].copy_from_slice(q);
        x[n..2 * n].copy_from_slice(qd);
        x[2 * n..].fill(0.0);
        for k in 0..n {
            self.modes[k] = if qd[k] < 0.0 { FrictionMode::Backward } else { FrictionMode::Forward };
        }
        self.on_step(0.0, x, None);
    }

    /// Command after saturation, armature current (NaN for a torque source) and joint torque
    /// of joint `k` at state `x`.
    pub fn actuator_output(&self, k: usize, x: &[f64]) -> (f64, f64, f64) {
        let qd = x[self.n + k];
        match &self.actuators[k] {
            ActuatorSpec::Motor(m) => {
                let (v, i) = match self.current_index[k] {
                    Some(ix) => (saturate(self.u[k], m.voltage_limit), saturate(x[ix], m.current_limit)),
                    None => m.voltage_and_current(self.u[k], qd),
                };
                (v, i, m.gear_ratio * m.torque_constant * i)
            }
            ActuatorSpec::Torque(t) => {
                let tau = t.joint_torque(self.u[k], qd);
                (tau, f64::NAN, tau)
            }
        }
    }

    /// The last fault [`OdeSystem::rhs`] met (a non-finite q̈ or di/dt at a finite state),
    /// cleared. The simulator takes it before each step, and again when the step failed on a
    /// non-finite number, to say which joint and why. Allocation-free.
    pub fn take_fault(&mut self) -> Option<PlantFault> {
        self.fault.take()
    }

    /// What made `dx` (just computed by `rhs` at a finite `x`) non-finite, if it is:
    /// a non-finite torque, else the outermost joint whose articulated inertia is zero
    /// (the ABA's D⁻¹ not finite), else the first joint whose q̈ or di/dt overflowed.
    fn classify(&self, dx: &[f64]) -> Option<PlantFault> {
        let n = self.n;
        if !all_finite(&dx[n..]) {
            if let Some(joint) = self.tau.iter().position(|t| !t.is_finite()) {
                return Some(PlantFault::Torque { joint });
            }
            if let Some(joint) = (0..n).rev().find(|&k| !self.data.dinv[k].is_finite()) {
                return Some(PlantFault::Singular { joint });
            }
            if let Some(joint) = (0..n).find(|&k| !dx[n + k].is_finite()) {
                return Some(PlantFault::Acceleration { joint });
            }
            let joint = (0..n).find(|&k| self.current_index[k].is_some_and(|ix| !dx[ix].is_finite()))?;
            return Some(PlantFault::Current { joint });
        }
        None
    }

    /// Joint-side Coulomb friction of joint k in mode `mode` (0 when stuck: handled apart).
    fn coulomb_torque(&self, k: usize, mode: FrictionMode) -> f64 {
        match mode {
            FrictionMode::Forward => self.coulomb[k].0,
            FrictionMode::Backward => self.coulomb[k].1,
            FrictionMode::Stuck => 0.0,
        }
    }

    /// Net joint torques (actuators − disturbance) into `self.tau`, with the Coulomb part
    /// replaced by the modes' (the dynamics add friction by the sign of q̇; this undoes it).
    fn net_torques(&mut self, t: f64, x: &[f64], dx: Option<&mut [f64]>) {
        let n = self.n;
        let mut dx = dx;
        for k in 0..n {
            let (v, _, tau) = self.actuator_output(k, x);
            let qd = x[n + k];
            let coulomb_by_sign = if qd > 0.0 {
                self.coulomb[k].0
            } else if qd < 0.0 {
                self.coulomb[k].1
            } else {
                0.0
            };
            // the dynamics subtract the drive friction N² B_m q̇ + |N| T_c(sign q̇): keep its viscous
            // part, swap its Coulomb part for the mode's
            self.tau[k] = tau - self.disturbance.at(t, k) + coulomb_by_sign - self.coulomb_torque(k, self.modes[k]);
            if let (Some(ix), ActuatorSpec::Motor(m), Some(dx)) =
                (self.current_index[k], &self.actuators[k], dx.as_deref_mut())
            {
                dx[ix] = (v - m.resistance * x[ix] - m.back_emf * m.gear_ratio * qd) / m.inductance;
            }
        }
    }

    /// Accelerations at state x with the current modes (stuck joints held by static friction up
    /// to their limit) into `self.accel`.
    fn accelerations(&mut self, x: &[f64]) {
        let n = self.n;
        let (q, qd) = (&x[..n], &x[n..2 * n]);
        let any_stuck = self.modes.contains(&FrictionMode::Stuck);
        let qdd = dynamics::aba_with_drives(self.model, &mut self.data, q, qd, &self.tau);
        self.accel.copy_from_slice(qdd);
        if any_stuck {
            // the static friction that cancels a stuck joint's own acceleration (its diagonal
            // inertia at the moment it stuck), limited by T_c; then again with it applied
            for k in 0..n {
                if self.modes[k] == FrictionMode::Stuck {
                    let need = self.stuck_inertia[k] * self.accel[k];
                    let held = need.clamp(self.coulomb[k].1, self.coulomb[k].0);
                    self.tau[k] -= held;
                }
            }
            let qdd = dynamics::aba_with_drives(self.model, &mut self.data, q, qd, &self.tau);
            self.accel.copy_from_slice(qdd);
        }
    }

    /// The push on a stuck joint k beyond what friction can hold (> 0 breaks it away), from
    /// its free acceleration `a` (friction off).
    fn breakaway(&self, k: usize, a: f64) -> f64 {
        let need = self.stuck_inertia[k] * a;
        if need > 0.0 {
            need - self.coulomb[k].0
        } else {
            -need + self.coulomb[k].1
        }
    }

    /// Free accelerations (stuck joints not held) at x into `self.accel`.
    fn free_accelerations(&mut self, t: f64, x: &[f64]) {
        self.net_torques(t, x, None);
        let n = self.n;
        let qdd = dynamics::aba_with_drives(self.model, &mut self.data, &x[..n], &x[n..2 * n], &self.tau);
        self.accel.copy_from_slice(qdd);
    }
}

impl OdeSystem for RobotPlant<'_> {
    fn dim(&self) -> usize {
        self.dim
    }

    fn positions(&self) -> usize {
        self.n
    }

    fn rhs(&mut self, t: f64, x: &[f64], dx: &mut [f64]) {
        let n = self.n;
        self.net_torques(t, x, Some(dx));
        self.accelerations(x);
        dx[..n].copy_from_slice(&x[n..2 * n]);
        dx[n..2 * n].copy_from_slice(&self.accel);
        for k in 0..n {
            if self.modes[k] == FrictionMode::Stuck {
                dx[n + k] = 0.0;
                dx[k] = 0.0;
            }
        }
        // (x finite, dx not) => the fault, for the simulator to name
        if all_finite(x) {
            if let Some(f) = self.classify(dx) {
                self.fault = Some(f);
            }
        }
    }

    fn events(&self) -> usize {
        self.n
    }

    /// Per joint with Coulomb friction: its velocity while moving (a zero crossing ends the
    /// mode), its breakaway margin while stuck; a constant otherwise.
    fn event_values(&mut self, t: f64, x: &[f64], g: &mut [f64]) {
        let n = self.n;
        let any_stuck = self.modes.contains(&FrictionMode::Stuck);
        if any_stuck {
            self.free_accelerations(t, x);
        }
        for k in 0..n {
            g[k] = if self.coulomb[k] == (0.0, 0.0) {
                1.0
            } else {
                match self.modes[k] {
                    FrictionMode::Forward | FrictionMode::Backward => x[n + k],
                    FrictionMode::Stuck => self.breakaway(k, self.accel[k]),
                }
            };
        }
    }

    fn rhs_changed_on_step(&self) -> bool {
        self.modes_changed
    }

    fn on_step(&mut self, t: f64, x: &mut [f64], _which: Option<usize>) {
        let n = self.n;
        let mut changed = false;
        // the free accelerations depend on the modes and on x: computed once, again only after
        // a change of either
        let mut fresh = false;
        for k in 0..n {
            let qd = x[n + k];
            let old = self.modes[k];
            if self.coulomb[k] == (0.0, 0.0) {
                self.modes[k] = if qd < 0.0 { FrictionMode::Backward } else { FrictionMode::Forward };
                continue; // no friction: the mode changes nothing in the dynamics
            }
            let reversed = match old {
                FrictionMode::Forward => qd <= 0.0,
                FrictionMode::Backward => qd >= 0.0,
                FrictionMode::Stuck => true,
            };
            if !reversed {
                continue;
            }
            // would it move without static friction? (the other joints in their modes)
            self.modes[k] = FrictionMode::Stuck;
            if old != FrictionMode::Stuck {
                dynamics::crba_with_drives(self.model, &mut self.data, &x[..n]);
                self.stuck_inertia[k] = self.data.mass[(k, k)];
                fresh = false;
            }
            if !fresh {
                self.free_accelerations(t, x);
                fresh = true;
            }
            let a = self.accel[k];
            if self.breakaway(k, a) > 0.0 {
                self.modes[k] = if a > 0.0 { FrictionMode::Forward } else { FrictionMode::Backward };
                fresh = false;
            } else if x[n + k] != 0.0 {
                x[n + k] = 0.0;
                fresh = false;
            }
            changed |= self.modes[k] != old;
        }
        self.modes_changed = changed;
    }
}

/// Whether every entry of `v` is finite.
fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|a| a.is_finite())
}
