//! The robot with its drives as an ODE system (docs/theory.md §1–2 and §8).
//!
//! State x = [q; q̇; i], with i the armature currents of the DC motors whose inductance
//! L_a > 0 (the others are quasi-static, i = (V − K_b θ̇_m) / R_a, the lecture's reduced
//! form). The commands u are held between samples (set by the simulator). Per joint:
//!
//! ```text
//! DC motor:       τ = N K_t i,   L_a di/dt = V − R_a i − K_b N q̇,   V = sat_V(u)
//! torque source:  τ = sat(u)
//! robot:          (D(q) + N² J_m) q̈ + C q̇ + g + N² B_m q̇ + f_c + d(t) = τ
//! ```
//!
//! so the rotor inertia and the friction are counted once (the dynamics' `*_with_drives`).
//!
//! # Coulomb friction that sticks
//!
//! f_c is a discrete *mode* per joint ([`FrictionMode`]), held during an integration step:
//! moving forward, f_c = |N| T_c+; backward, |N| T_c−; stuck, q̇ = q̈ = 0 and f_c = λ, the
//! torque that holds the joint. T_c± is chosen by the sign of the *joint* velocity q̇ (the
//! Robotics Toolbox's convention), also when N < 0 and the motor turns the other way.
//!
//! With a set S of joints stuck, the robot moves with them locked
//! ([`dynamics::aba_locked_with_drives`], one O(n) pass) and the locks take up
//! λ_S = [(D⁻¹)_SS]⁻¹ a_S (a: the accelerations with S's friction removed; D with N² J_m).
//! The joints at rest hold while every λ_k lies in [|N| T_c−, |N| T_c+]. Which of them slip,
//! and which way, is the box-constrained problem
//!
//! ```text
//! minimise ½ λᵀ (D⁻¹)_RR λ − a_Rᵀ λ   subject to  |N| T_c− ≤ λ ≤ |N| T_c+
//! ```
//!
//! over the set R of joints at rest: its optimality conditions are the friction law (λ_k
//! inside the box and q̈_k = 0; at T_c+ and q̈_k ≥ 0; at T_c− and q̈_k ≤ 0), so a joint only
//! ever slips in the direction its acceleration under kinetic friction agrees with, and
//! friction never does positive work. [`RobotPlant`] solves it by a primal active-set
//! method whose every subproblem is one locked-joint ABA (no mass matrix, no inverse).
//!
//! The modes are decided when a joint comes to rest (its velocity crosses zero), when a
//! stuck joint's λ reaches its limit (breakaway), after every integration step, and after
//! every change of the commands ([`RobotPlant::on_command`]: a new command frees a stuck
//! joint at the sample, not one step later). An event-locating integrator (Dormand–Prince)
//! stops exactly at the crossings and breakaways inside a step; the fixed-step methods find
//! them at the end of the step.
//!
//! # Current limit
//!
//! With L_a > 0 and I_max set, the amplifier is current limited: when i reaches ±I_max it
//! holds it there (di/dt = 0) and applies only V = R_a i + K_b N q̇ (below sat_V(u)), until
//! the commanded voltage would drive the current back inside. That is a second discrete
//! mode per motor ([`CurrentMode`]), located like the friction's: the current never exceeds
//! I_max, and ∫V i = ∫R_a i² + ∫K_t i θ̇_m + Δ(½ L_a i²).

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
    /// Moving forward (q̇ > 0): |N| T_c+ opposes.
    Forward,
    /// Moving backward (q̇ < 0): |N| T_c− opposes.
    Backward,
    /// At rest, held by static friction.
    Stuck,
}

/// State of a current-limited amplifier (a motor with L_a > 0 and I_max).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CurrentMode {
    /// |i| < I_max: the voltage sat_V(u) is applied.
    Free,
    /// i held at +I_max.
    High,
    /// i held at −I_max.
    Low,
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

/// Where a joint at rest stands in the active-set solve of the friction problem.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Bound {
    /// λ free inside the box: the joint is locked.
    Inside,
    /// λ at |N| T_c+: slipping forward.
    High,
    /// λ at |N| T_c−: slipping backward.
    Low,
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
    /// Joint-side Coulomb friction (|N| T_c+ ≥ 0, |N| T_c− ≤ 0) of each drive.
    coulomb: Vec<(f64, f64)>,
    modes: Vec<FrictionMode>,
    current_modes: Vec<CurrentMode>,
    /// The Coulomb torque each joint had at the last [`OdeSystem::rhs`] (λ when stuck).
    friction: Vec<f64>,
    tau: Vec<f64>,
    /// The net torques without Coulomb friction (scratch of the friction solve).
    tau_free: Vec<f64>,
    /// Scratch of the friction solve: joints locked, at rest, their bound and λ.
    locked: Vec<bool>,
    at_rest: Vec<bool>,
    bound: Vec<Bound>,
    lambda: Vec<f64>,
    any_stuck: bool,
    modes_changed: bool,
    /// No joint has Coulomb friction and no motor a current limit: the modes never change
    /// the dynamics, so deciding them is setting the direction of each joint's motion.
    plain: bool,
    /// The disturbance is zero at all times.
    quiet: bool,
    /// Every actuator is an ideal torque source (no motor, no current state).
    torque_sources: bool,
    /// With `torque_sources`, each source's limit on |τ| (∞ for none); empty otherwise.
    source_limits: Vec<f64>,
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
        let current_index: Vec<Option<usize>> = actuators
            .iter()
            .map(|a| match a {
                ActuatorSpec::Motor(m) if m.inductance > 0.0 => {
                    dim += 1;
                    Some(dim - 1)
                }
                _ => None,
            })
            .collect();
        let coulomb = model
            .joints()
            .iter()
            .map(|j| {
                j.drive
                    .as_ref()
                    .map_or((0.0, 0.0), |d| (d.gear_ratio.abs() * d.coulomb_pos, d.gear_ratio.abs() * d.coulomb_neg))
            })
            .collect::<Vec<(f64, f64)>>();
        let plain = coulomb.iter().all(|&c| c == (0.0, 0.0))
            && actuators.iter().zip(&current_index).all(|(a, ix)| match (a, ix) {
                (ActuatorSpec::Motor(m), Some(_)) => m.current_limit.is_none(),
                _ => true,
            });
        let quiet = disturbance.is_zero();
        let torque_sources = actuators.iter().all(|a| matches!(a, ActuatorSpec::Torque(_)));
        let source_limits = actuators
            .iter()
            .filter_map(|a| match a {
                ActuatorSpec::Torque(source) if torque_sources => Some(source.limit.unwrap_or(f64::INFINITY)),
                _ => None,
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
            current_modes: vec![CurrentMode::Free; n],
            friction: vec![0.0; n],
            tau: vec![0.0; n],
            tau_free: vec![0.0; n],
            locked: vec![false; n],
            at_rest: vec![false; n],
            bound: vec![Bound::Inside; n],
            lambda: vec![0.0; n],
            any_stuck: false,
            modes_changed: true,
            plain,
            quiet,
            torque_sources,
            source_limits,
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

    /// The current-limit modes, model order ([`CurrentMode::Free`] for the joints without a
    /// current state or limit).
    pub fn current_modes(&self) -> &[CurrentMode] {
        &self.current_modes
    }

    /// The Coulomb friction torque on each joint at the last evaluation of f (the kinetic
    /// |N| T_c± of a moving joint, the holding torque λ of a stuck one; subtracted from τ,
    /// so its power on the robot is −f_c q̇) [N·m or N].
    pub fn friction_torques(&self) -> &[f64] {
        &self.friction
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
        self.current_modes.fill(CurrentMode::Free);
        self.any_stuck = false;
        self.on_step(0.0, x, None);
    }

    /// The commands `u` changed at time `t`: the modes are decided again at the state `x`
    /// (a stuck joint a new command frees breaks away now, a held current is released).
    /// Returns whether a mode changed. Allocation-free.
    pub fn on_command(&mut self, t: f64, x: &mut [f64]) -> bool {
        self.on_step(t, x, None);
        self.modes_changed
    }

    /// Command after saturation (the applied voltage of a motor), armature current (NaN for
    /// a torque source) and joint torque of joint `k` at state `x`.
    #[inline]
    pub fn actuator_output(&self, k: usize, x: &[f64]) -> (f64, f64, f64) {
        let qd = x[self.n + k];
        match &self.actuators[k] {
            ActuatorSpec::Motor(m) => {
                let (v, i) = match self.current_index[k] {
                    Some(ix) => {
                        let i = saturate(x[ix], m.current_limit);
                        let v = match self.current_modes[k] {
                            CurrentMode::Free => saturate(self.u[k], m.voltage_limit),
                            // the amplifier applies what holds the current
                            CurrentMode::High | CurrentMode::Low => m.resistance * i + m.back_emf * m.gear_ratio * qd,
                        };
                        (v, i)
                    }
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

    /// Whether joint k has Coulomb friction at all.
    fn has_friction(&self, k: usize) -> bool {
        self.coulomb[k] != (0.0, 0.0)
    }

    /// Kinetic Coulomb friction of joint k in a moving mode (0 when stuck: λ instead).
    fn kinetic(&self, k: usize, mode: FrictionMode) -> f64 {
        match mode {
            FrictionMode::Forward => self.coulomb[k].0,
            FrictionMode::Backward => self.coulomb[k].1,
            FrictionMode::Stuck => 0.0,
        }
    }

    /// Net joint torques (actuators − disturbance) into `self.tau` with no Coulomb friction
    /// at all (the dynamics subtract N² B_m q̇ + |N| T_c(sign q̇); this adds the Coulomb part
    /// back, for the modes to set), and di/dt of the motors with a current state into `dx`.
    fn net_torques(&mut self, t: f64, x: &[f64], dx: Option<&mut [f64]>) {
        let n = self.n;
        let mut dx = dx;
        for k in 0..n {
            let (_, _, tau) = self.actuator_output(k, x);
            let qd = x[n + k];
            let coulomb_by_sign = if self.plain {
                0.0
            } else if qd > 0.0 {
                self.coulomb[k].0
            } else if qd < 0.0 {
                self.coulomb[k].1
            } else {
                0.0
            };
            let d = if self.quiet { 0.0 } else { self.disturbance.at(t, k) };
            self.tau[k] = tau - d + coulomb_by_sign;
            if let Some(dx) = dx.as_deref_mut() {
                if let Some(ix) = self.current_index[k] {
                    dx[ix] = match self.current_modes[k] {
                        CurrentMode::Free => self.free_current_rate(k, x),
                        CurrentMode::High | CurrentMode::Low => 0.0,
                    };
                }
            }
        }
    }

    /// di/dt of joint k's motor (a current state) with the commanded voltage applied:
    /// (sat_V(u) − R_a i − K_b N q̇) / L_a.
    fn free_current_rate(&self, k: usize, x: &[f64]) -> f64 {
        match (&self.actuators[k], self.current_index[k]) {
            (ActuatorSpec::Motor(m), Some(ix)) => {
                let v = saturate(self.u[k], m.voltage_limit);
                (v - m.resistance * x[ix] - m.back_emf * m.gear_ratio * x[self.n + k]) / m.inductance
            }
            _ => 0.0,
        }
    }

    /// Accelerations at x (after [`RobotPlant::net_torques`]) into `self.data.qdd` with the
    /// moving joints' kinetic friction and the stuck joints locked; the friction torques,
    /// λ of the stuck joints included, into `self.friction`.
    fn accelerations(&mut self, x: &[f64]) {
        let n = self.n;
        if !self.plain {
            // (plain: no Coulomb friction, `friction` stays 0)
            for k in 0..n {
                let f = self.kinetic(k, self.modes[k]);
                self.friction[k] = f;
                self.tau[k] -= f;
            }
        }
        let (q, qd) = (&x[..n], &x[n..2 * n]);
        if self.any_stuck {
            for k in 0..n {
                self.locked[k] = self.modes[k] == FrictionMode::Stuck;
            }
            dynamics::aba_locked_with_drives(self.model, &mut self.data, q, qd, &self.tau, &self.locked);
            for k in 0..n {
                if self.locked[k] {
                    self.friction[k] = self.data.lock_torque[k];
                }
            }
        } else {
            dynamics::aba_with_drives(self.model, &mut self.data, q, qd, &self.tau);
        }
    }

    /// Decides the modes of the joints at rest (`self.at_rest`) at state x, the others
    /// moving in their modes: the box-constrained friction problem of the module docs by a
    /// primal active-set method (Nocedal & Wright, Numerical Optimization, 2nd ed., §16.5)
    /// from λ = 0, every subproblem solved exactly by one locked-joint ABA: lock the joints
    /// whose λ is free, apply the bound to the others; the locks give the unconstrained λ,
    /// the ABA the accelerations whose signs are the bounds' multipliers. The strictly
    /// convex problem ((D⁻¹)_RR is positive definite) has one solution, reached in a finite
    /// number of steps; the first subproblem — every joint at rest locked — is usually it.
    fn solve_at_rest(&mut self, t: f64, x: &[f64]) {
        let n = self.n;
        for k in 0..n {
            self.bound[k] = Bound::Inside;
            self.lambda[k] = 0.0;
        }
        self.net_torques(t, x, None);
        self.tau_free.copy_from_slice(&self.tau);
        let max_iter = 4 * n + 20;
        for _ in 0..max_iter {
            // subproblem: the joints at rest inside the box locked, those at a bound slipping
            for k in 0..n {
                self.locked[k] = self.at_rest[k] && self.bound[k] == Bound::Inside;
            }
            for k in 0..n {
                let f = if self.at_rest[k] {
                    match self.bound[k] {
                        Bound::Inside => 0.0,
                        Bound::High => self.coulomb[k].0,
                        Bound::Low => self.coulomb[k].1,
                    }
                } else {
                    self.kinetic(k, self.modes[k])
                };
                self.tau[k] = self.tau_free[k] - f;
            }
            let (q, qd) = (&x[..n], &x[n..2 * n]);
            dynamics::aba_locked_with_drives(self.model, &mut self.data, q, qd, &self.tau, &self.locked);
            // step from λ towards the subproblem's λ, stopped at the first bound it meets
            let mut alpha = 1.0;
            let mut blocking = None;
            for k in (0..n).filter(|&k| self.locked[k]) {
                let (target, now) = (self.data.lock_torque[k], self.lambda[k]);
                let (lo, hi) = (self.coulomb[k].1, self.coulomb[k].0);
                let step = target - now;
                let a = if target > hi {
                    (hi - now) / step
                } else if target < lo {
                    (lo - now) / step
                } else {
                    continue;
                };
                if a < alpha {
                    alpha = a.max(0.0);
                    blocking = Some((k, if target > hi { Bound::High } else { Bound::Low }));
                }
            }
            for k in (0..n).filter(|&k| self.locked[k]) {
                self.lambda[k] += alpha * (self.data.lock_torque[k] - self.lambda[k]);
            }
            if let Some((k, b)) = blocking {
                self.bound[k] = b;
                self.lambda[k] = if b == Bound::High { self.coulomb[k].0 } else { self.coulomb[k].1 };
                continue;
            }
            // a full step: the slipping joints must accelerate the way their friction opposes
            let qdd = &self.data.qdd;
            let wrong = (0..n)
                .filter(|&k| self.at_rest[k])
                .filter_map(|k| match self.bound[k] {
                    Bound::High if qdd[k] < 0.0 => Some((k, -qdd[k])),
                    Bound::Low if qdd[k] > 0.0 => Some((k, qdd[k])),
                    _ => None,
                })
                .max_by(|a, b| a.1.total_cmp(&b.1));
            match wrong {
                Some((k, _)) => self.bound[k] = Bound::Inside,
                None => break,
            }
        }
    }

    /// The friction modes of the joints at rest and the current modes, decided at (t, x):
    /// a moving joint whose velocity reached or crossed zero comes to rest (q̇ set to 0),
    /// then [`RobotPlant::solve_at_rest`] tells which of the joints at rest hold and which
    /// slip which way; a current reaching ±I_max is held there, a held one is released when
    /// the commanded voltage would drive it back inside. Sets `modes_changed`.
    #[inline]
    fn decide_modes(&mut self, t: f64, x: &mut [f64]) {
        let n = self.n;
        if self.plain {
            // no friction, no current limit: no joint comes to rest, no mode changes anything
            for (mode, &qd) in self.modes.iter_mut().zip(&x[n..2 * n]) {
                *mode = if qd < 0.0 { FrictionMode::Backward } else { FrictionMode::Forward };
            }
            self.any_stuck = false;
            self.modes_changed = false;
            return;
        }
        self.decide_modes_with_friction(t, x);
    }

    /// [`RobotPlant::decide_modes`] for a plant with Coulomb friction or a current limit
    /// (kept out of line, so that the plain plant's call stays small).
    #[inline(never)]
    fn decide_modes_with_friction(&mut self, t: f64, x: &mut [f64]) {
        let n = self.n;
        let mut changed = self.decide_current_modes(x);
        let mut any_rest = false;
        for k in 0..n {
            let qd = x[n + k];
            self.at_rest[k] = false;
            if !self.has_friction(k) {
                // the mode changes nothing in the dynamics
                self.modes[k] = if qd < 0.0 { FrictionMode::Backward } else { FrictionMode::Forward };
                continue;
            }
            let rest = match self.modes[k] {
                FrictionMode::Forward => qd <= 0.0,
                FrictionMode::Backward => qd >= 0.0,
                FrictionMode::Stuck => true,
            };
            if rest {
                self.at_rest[k] = true;
                any_rest = true;
                x[n + k] = 0.0;
            }
        }
        if any_rest {
            self.solve_at_rest(t, x);
            for k in (0..n).filter(|&k| self.at_rest[k]) {
                let mode = match self.bound[k] {
                    Bound::Inside => FrictionMode::Stuck,
                    Bound::High => FrictionMode::Forward,
                    Bound::Low => FrictionMode::Backward,
                };
                changed |= mode != self.modes[k];
                self.modes[k] = mode;
            }
        }
        self.any_stuck = self.modes.contains(&FrictionMode::Stuck);
        self.modes_changed = changed;
    }

    /// The current-limit half of [`RobotPlant::decide_modes`]; whether a mode changed or a
    /// current was clamped.
    fn decide_current_modes(&mut self, x: &mut [f64]) -> bool {
        let mut changed = false;
        for k in 0..self.n {
            let (Some(ix), ActuatorSpec::Motor(m)) = (self.current_index[k], &self.actuators[k]) else {
                continue;
            };
            let Some(limit) = m.current_limit else {
                continue;
            };
            let old = self.current_modes[k];
            if x[ix] >= limit || x[ix] <= -limit {
                changed |= x[ix].abs() != limit;
                x[ix] = x[ix].clamp(-limit, limit);
            }
            let rate = self.free_current_rate(k, x);
            self.current_modes[k] = match old {
                CurrentMode::Free if x[ix] == limit && rate > 0.0 => CurrentMode::High,
                CurrentMode::Free if x[ix] == -limit && rate < 0.0 => CurrentMode::Low,
                CurrentMode::High if rate < 0.0 => CurrentMode::Free,
                CurrentMode::Low if rate > 0.0 => CurrentMode::Free,
                mode => mode,
            };
            changed |= self.current_modes[k] != old;
        }
        changed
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
        if self.plain && self.quiet && self.torque_sources {
            // ideal torque sources, no Coulomb friction (no joint ever stuck), no
            // disturbance, no current state: τ_k is the source's torque, u_k limited to
            // ±limit as `f64::clamp` does it (u_k itself without a limit, a NaN kept), + 0:
            // [`RobotPlant::net_torques`]'s τ − 0 + 0, the same bits; then the ABA as
            // [`RobotPlant::accelerations`] calls it
            for ((tau, &u), &l) in self.tau.iter_mut().zip(&self.u).zip(&self.source_limits) {
                let limited = if u < -l {
                    -l
                } else if u > l {
                    l
                } else {
                    u
                };
                *tau = limited + 0.0;
            }
            dynamics::aba_with_drives(self.model, &mut self.data, &x[..n], &x[n..2 * n], &self.tau);
        } else {
            self.net_torques(t, x, Some(dx));
            self.accelerations(x);
        }
        dx[..n].copy_from_slice(&x[n..2 * n]);
        dx[n..2 * n].copy_from_slice(self.data.qdd.as_slice());
        if self.any_stuck {
            for k in 0..n {
                if self.modes[k] == FrictionMode::Stuck {
                    dx[n + k] = 0.0;
                    dx[k] = 0.0;
                }
            }
        }
        // (x finite, dx not) => the fault, for the simulator to name
        if !all_finite(&dx[n..]) && all_finite(x) {
            if let Some(f) = self.classify(dx) {
                self.fault = Some(f);
            }
        }
    }

    /// Per joint with Coulomb friction (`0..n`): its velocity while moving (a zero crossing
    /// ends the mode), while stuck the margin of its holding torque to the nearer limit (0 at
    /// breakaway); per joint with a current limit (`n..2n`): I_max − |i| while free, the
    /// commanded di/dt (signed towards the limit) while held. A constant otherwise.
    fn event_values(&mut self, t: f64, x: &[f64], g: &mut [f64]) {
        let n = self.n;
        if self.any_stuck {
            self.net_torques(t, x, None);
            self.accelerations(x);
        }
        for k in 0..n {
            g[k] = if !self.has_friction(k) {
                1.0
            } else {
                match self.modes[k] {
                    FrictionMode::Forward | FrictionMode::Backward => x[n + k],
                    FrictionMode::Stuck => {
                        let l = self.friction[k];
                        (self.coulomb[k].0 - l).min(l - self.coulomb[k].1)
                    }
                }
            };
            g[n + k] = match (self.current_index[k], &self.actuators[k]) {
                (Some(ix), ActuatorSpec::Motor(m)) if m.current_limit.is_some() => match self.current_modes[k] {
                    CurrentMode::Free => m.current_limit.unwrap_or(f64::INFINITY) - x[ix].abs(),
                    CurrentMode::High => self.free_current_rate(k, x),
                    CurrentMode::Low => -self.free_current_rate(k, x),
                },
                _ => 1.0,
            };
        }
    }

    fn events(&self) -> usize {
        2 * self.n
    }

    fn rhs_changed_on_step(&self) -> bool {
        self.modes_changed
    }

    fn on_step(&mut self, t: f64, x: &mut [f64], _which: Option<usize>) {
        self.decide_modes(t, x);
    }
}

/// Whether every entry of `v` is finite.
fn all_finite(v: &[f64]) -> bool {
    super::first_non_finite(v).is_none()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{load, LoadOptions};

    /// The fast path of a plant without friction, current limits or disturbance (`plain`,
    /// `quiet`: no mode bookkeeping, no Coulomb or disturbance terms) gives the general path's
    /// numbers bit for bit: the UR5 on ideal torque sources under a PD law, 2000 semi-implicit
    /// Euler steps of 1 ms with the commands and the modes decided as the simulator does.
    #[test]
    fn the_plain_path_is_the_general_path_bit_for_bit() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/urdf/ur5_robot.urdf");
        let model = load(path, &LoadOptions::default()).unwrap();
        let n = model.nv();
        let actuators = ActuatorSpec::of_model(&model).unwrap();
        let mut fast = RobotPlant::new(&model, actuators.clone(), DisturbanceSettings::zero(n));
        let mut general = RobotPlant::new(&model, actuators, DisturbanceSettings::zero(n));
        assert!(fast.plain && fast.quiet, "the UR5 without drives is a plain plant");
        (general.plain, general.quiet) = (false, false);
        let q0: Vec<f64> = (0..n).map(|k| 0.2 * k as f64 - 0.4).collect();
        let qd0: Vec<f64> = (0..n).map(|k| 0.3 - 0.1 * k as f64).collect();
        let dim = fast.dim();
        let (mut x1, mut x2) = (vec![0.0; dim], vec![0.0; dim]);
        fast.initial_state(&q0, &qd0, &mut x1);
        general.initial_state(&q0, &qd0, &mut x2);
        let (mut dx1, mut dx2) = (vec![0.0; dim], vec![0.0; dim]);
        let h = 1e-3;
        for step in 0..2000 {
            let t = step as f64 * h;
            for (p, x) in [(&mut fast, &mut x1), (&mut general, &mut x2)] {
                for k in 0..n {
                    let target = if (step / 500) % 2 == 0 { 0.3 } else { -0.3 };
                    p.u[k] = 400.0 * (target - x[k]) - 40.0 * x[n + k];
                }
                p.on_command(t, x);
            }
            fast.rhs(t, &x1, &mut dx1);
            general.rhs(t, &x2, &mut dx2);
            for (p, x, dx) in [(&mut fast, &mut x1, &dx1), (&mut general, &mut x2, &dx2)] {
                for k in n..dim {
                    x[k] += h * dx[k];
                }
                for k in 0..n {
                    x[k] += h * x[n + k];
                }
                p.on_step(t + h, x, None);
            }
            let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&x1), bits(&x2), "state after step {step}");
            assert_eq!(bits(&dx1), bits(&dx2), "derivative at step {step}");
            assert_eq!(fast.modes(), general.modes(), "modes after step {step}");
            assert_eq!(fast.friction_torques(), general.friction_torques());
            assert_eq!(fast.rhs_changed_on_step(), general.rhs_changed_on_step());
        }
        assert!(x1.iter().all(|v| v.is_finite()));
    }
}
