//! The sampled-data loop: controller at its rate, commands held (zero-order hold), the
//! plant integrated between samples, the trace recorded, faults detected where they occur.

use super::integrator::{new_integrator, Integrator, IntegratorError, IntegratorOptions, StepStats};
use super::metrics::{step_metrics, SampledStep};
use super::plant::{PlantFault, RobotPlant};
use super::trace::Trace;
use super::OdeSystem;
use crate::control::Law;
use crate::control::{ControlInput, Controller, IndependentPid, JointPid, ModelBased};
use crate::dynamics;
use crate::joint;
use crate::model::Model;
use crate::scenario::{ControllerKind, ReferenceKind, Scenario};
use crate::Data;
use nalgebra::DMatrix;
use std::sync::atomic::{AtomicBool, Ordering};

/// Why a run stopped early.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Failure {
    /// Simulated time when it was detected [s]: the sample whose reference or command had no
    /// number, or the time of the last good state before the integrator met one (the trace
    /// ends there).
    pub time: f64,
    /// The joint (0-based), when one is to blame.
    pub joint: Option<usize>,
    /// The quantity: `position`, `velocity`, `acceleration`, `current`, `torque`,
    /// `reference`, `command`, `step size`, `integrator`; or [`Failure::INTERRUPTED`] for a
    /// run stopped on request.
    pub quantity: String,
    /// What happened.
    pub cause: String,
}

impl Failure {
    /// The quantity of a run stopped on request ([`Simulator::run_cancellable`]) — not a
    /// fault of the system.
    pub const INTERRUPTED: &'static str = "interrupted";

    /// A run stopped on request at time `time` [s].
    pub fn interrupted(time: f64) -> Self {
        Self {
            time,
            joint: None,
            quantity: Self::INTERRUPTED.into(),
            cause: "stopped on request (Ctrl-C) before its end".into(),
        }
    }

    /// Whether the run was stopped on request rather than by a fault.
    pub fn is_interruption(&self) -> bool {
        self.quantity == Self::INTERRUPTED
    }
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "at t = {:.6} s", self.time)?;
        if let Some(j) = self.joint {
            write!(f, ", joint {}", j + 1)?;
        }
        write!(f, ", {}: {}", self.quantity, self.cause)
    }
}

/// What a run produced: the trace (complete, or up to the failure), the failure if any, and
/// the integrator's counts.
#[derive(Clone, Debug)]
pub struct RunOutput {
    /// The recorded signals.
    pub trace: Trace,
    /// `Some` when the run stopped early; the trace holds everything up to it.
    pub failure: Option<Failure>,
    /// Integrator steps, rejections, rhs evaluations, events.
    pub stats: StepStats,
    /// Largest |d_k| (coupling + velocity + gravity, docs/theory.md §3) over the recorded samples, per
    /// joint [N·m].
    pub max_disturbance: Vec<f64>,
}

/// Largest joint speed before a run counts as diverged [rad/s or m/s].
pub const SPEED_LIMIT: f64 = 1.0e3;
/// How far past a bounded joint limit a run may go before it counts as diverged [rad or m].
pub const LIMIT_MARGIN: f64 = 1.0;

/// A scenario ready to run.
pub struct Simulator<'m> {
    plant: RobotPlant<'m>,
    controller: Box<dyn Controller>,
    integrator: Box<dyn Integrator>,
    scenario: &'m Scenario,
    x: Vec<f64>,
    t: f64,
    prev_t: Option<f64>,
    q_ref: Vec<f64>,
    qd_ref: Vec<f64>,
    qdd_ref: Vec<f64>,
    dx: Vec<f64>,
    d_buf: Vec<f64>,
}

/// The controller of a scenario: its independent-joint P/PD/PID ([`pid_of`]) or its
/// model-based law ([`ModelBased`]) with the controller's own model
/// ([`ControllerSettings::model`](crate::scenario::ControllerSettings::model)), the drives'
/// inverses ([`ActuatorSpec::inverse`](crate::scenario::ActuatorSpec::inverse)) and the
/// gains, at the initial q.
///
/// Panics when a model-based controller's settings were changed after parsing into ones
/// [`ModelBased::new`] rejects (the scenario parser builds the controller once to check
/// them).
pub fn controller_of(s: &Scenario) -> Box<dyn Controller> {
    let c = &s.controller;
    match (c.kind.law(), &c.model) {
        (Some(law), Some(model)) => {
            let drives = s.actuators.iter().map(|a| a.inverse()).collect();
            match ModelBased::new(law, model.clone(), drives, c.gains.clone(), &s.initial_q) {
                Ok(m) => Box::new(m),
                Err(e) => {
                    panic!("scenario '{}': {}: {} (checked when parsed; changed since?)", s.name, e.item, e.message)
                }
            }
        }
        (Some(law), None) => {
            panic!("scenario '{}': controller '{}' without its model (ControllerSettings::model)", s.name, law.name())
        }
        (None, _) => Box::new(pid_of(s)),
    }
}

/// The independent-joint P/PD/PID of a scenario (for a model-based type, the same PD
/// structure with its gains: K_i = 0, the default derivative and anti-windup).
pub fn pid_of(s: &Scenario) -> IndependentPid {
    let c = &s.controller;
    let name = c.kind.name();
    let joints = s
        .actuators
        .iter()
        .zip(&c.gains)
        .map(|(a, g)| {
            let lin = a.actuator().linear();
            let mut pid = JointPid::new(*g, lin.gear_ratio, c.derivative, lin.command_limit);
            pid.filter = c.derivative_filter;
            pid.anti_windup = c.anti_windup;
            pid
        })
        .collect();
    IndependentPid::new(name, joints)
}

impl<'m> Simulator<'m> {
    /// The scenario's plant, controller and integrator, at the initial state.
    pub fn new(s: &'m Scenario) -> Self {
        Self::with_controller(s, controller_of(s))
    }

    /// The same with another controller.
    pub fn with_controller(s: &'m Scenario, controller: Box<dyn Controller>) -> Self {
        let n = s.model.nv();
        let mut plant = RobotPlant::new(&s.model, s.actuators.clone(), s.disturbance.clone());
        let sim = &s.simulation;
        let opts = IntegratorOptions { dt: sim.dt, rtol: sim.rtol, atol: sim.atol, ..IntegratorOptions::default() };
        let integrator = new_integrator(sim.integrator, plant.dim(), &opts);
        let mut x = vec![0.0; plant.dim()];
        plant.initial_state(&s.initial_q, &s.initial_qd, &mut x);
        let dim = plant.dim();
        Self {
            plant,
            controller,
            integrator,
            scenario: s,
            x,
            t: 0.0,
            prev_t: None,
            q_ref: vec![0.0; n],
            qd_ref: vec![0.0; n],
            qdd_ref: vec![0.0; n],
            dx: vec![0.0; dim],
            d_buf: vec![0.0; n],
        }
    }

    /// Back to the scenario's initial state at t = 0: the controller and the integrator
    /// forget their history. Allocation-free.
    pub fn reset(&mut self) {
        let s = self.scenario;
        self.plant.initial_state(&s.initial_q, &s.initial_qd, &mut self.x);
        self.t = 0.0;
        self.prev_t = None;
        self.controller.reset();
        self.integrator.reset();
    }

    /// The model simulated.
    pub fn model(&self) -> &Model {
        self.plant.model()
    }

    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Current state [q; q̇; i].
    pub fn state(&self) -> &[f64] {
        &self.x
    }

    /// The reference trajectory at time `t` into the reference buffers (allocation-free).
    fn sample_reference(&mut self, t: f64) {
        let s: &'m Scenario = self.scenario;
        s.reference.trajectory.sample(t, &mut self.q_ref, &mut self.qd_ref, &mut self.qdd_ref);
    }

    /// The controller's sample at the current time: reference, commands (held in the plant).
    /// A reference or a command that is not a number stops the run here, at this sample.
    fn control(&mut self) -> Result<(), Failure> {
        let n = self.plant.model().nv();
        self.sample_reference(self.t);
        // (t) => q_ref, q̇_ref, q̈_ref: every one a number, or the trajectory is broken here
        for (what, v) in [("q_ref", &self.q_ref), ("q̇_ref", &self.qd_ref), ("q̈_ref", &self.qdd_ref)] {
            if let Some(k) = v.iter().position(|a| !a.is_finite()) {
                return Err(Failure {
                    time: self.t,
                    joint: Some(k),
                    quantity: "reference".into(),
                    cause: format!(
                        "not finite ({what} = {}) — the reference trajectory gives no number here (a move too long or \
                         too fast to represent)",
                        v[k]
                    ),
                });
            }
        }
        // (t, q, q̇, reference) => u, held until the next sample
        let dt = self.prev_t.map_or(0.0, |p| self.t - p);
        let input = ControlInput {
            t: self.t,
            q: &self.x[..n],
            qd: &self.x[n..2 * n],
            q_ref: &self.q_ref,
            qd_ref: &self.qd_ref,
            qdd_ref: &self.qdd_ref,
        };
        self.controller.update(&input, dt, &mut self.plant.u);
        self.prev_t = Some(self.t);
        if let Some(k) = self.plant.u.iter().position(|a| !a.is_finite()) {
            return Err(Failure {
                time: self.t,
                joint: Some(k),
                quantity: "command".into(),
                cause: format!(
                    "not finite (u = {}) — the controller '{}' returned no number",
                    self.plant.u[k],
                    self.controller.name()
                ),
            });
        }
        Ok(())
    }

    /// One control period: sample the controller, hold its commands over `span` seconds of
    /// plant time. On a failure, [`Simulator::time`] and [`Simulator::state`] are those of the
    /// last good state. Allocation-free.
    pub fn step(&mut self, span: f64) -> Result<(), Failure> {
        self.control()?;
        self.integrate(span)
    }

    /// Integrates the plant over `span` with the held commands; on an integrator error, the
    /// time goes back to that of the last accepted state (where the integrator left x).
    fn integrate(&mut self, span: f64) -> Result<(), Failure> {
        let t0 = self.t;
        self.plant.take_fault();
        let result = self.integrator.advance(&mut self.plant, t0, &mut self.x, span);
        match result {
            Ok(()) => {
                self.t = t0 + span;
                self.check()
            }
            Err(e) => {
                let f = self.integrator_failure(e, t0);
                self.t = f.time;
                Err(f)
            }
        }
    }

    /// The failure for an integrator error in the step from `t0`: for a non-finite number,
    /// the plant's own account of it when it has one (a singular D(q), a torque, an
    /// overflowed q̈ or di/dt, naming the joint), else the state entry that blew up.
    fn integrator_failure(&mut self, e: IntegratorError, t0: f64) -> Failure {
        let n = self.plant.model().nv();
        match e {
            IntegratorError::NonFinite { t, index } => {
                let (joint, quantity, cause) = match self.plant.take_fault() {
                    Some(PlantFault::Singular { joint }) => (
                        Some(joint),
                        "acceleration",
                        "not finite — the mass matrix is singular (the links this joint moves have no mass or \
                         inertia)"
                            .to_string(),
                    ),
                    Some(PlantFault::Torque { joint }) => (
                        Some(joint),
                        "torque",
                        "not finite — the actuator or the disturbance gave no number".to_string(),
                    ),
                    Some(PlantFault::Acceleration { joint }) => (
                        Some(joint),
                        "acceleration",
                        "not finite — q̈ overflowed (the system is blowing up)".to_string(),
                    ),
                    Some(PlantFault::Current { joint }) => {
                        (Some(joint), "current", "not finite — di/dt overflowed".to_string())
                    }
                    None if index < n => {
                        (Some(index), "position", "not a finite number (NaN or ∞) within the step".to_string())
                    }
                    None if index < 2 * n => {
                        (Some(index - n), "velocity", "not a finite number (NaN or ∞) within the step".to_string())
                    }
                    None => (None, "current", "not a finite number (NaN or ∞) within the step".to_string()),
                };
                Failure { time: t, joint, quantity: quantity.into(), cause }
            }
            IntegratorError::StepTooSmall { t, h } => Failure {
                time: t,
                joint: None,
                quantity: "step size".into(),
                cause: format!("the adaptive step fell to {h:.3e} s (the system is stiff or blowing up)"),
            },
            IntegratorError::TooManySteps { t } => Failure {
                time: t,
                joint: None,
                quantity: "step size".into(),
                cause: "too many integrator steps in one control period".into(),
            },
            e => Failure { time: t0, joint: None, quantity: "integrator".into(), cause: e.to_string() },
        }
    }

    /// Divergence: a speed above [`SPEED_LIMIT`], a joint more than [`LIMIT_MARGIN`] past a
    /// bounded limit.
    fn check(&self) -> Result<(), Failure> {
        let model = self.plant.model();
        let n = model.nv();
        for k in 0..n {
            let (q, qd) = (self.x[k], self.x[n + k]);
            if !(q.is_finite() && qd.is_finite()) {
                let quantity = if q.is_finite() { "velocity" } else { "position" };
                return Err(Failure {
                    time: self.t,
                    joint: Some(k),
                    quantity: quantity.into(),
                    cause: "not finite".into(),
                });
            }
            if qd.abs() > SPEED_LIMIT {
                return Err(Failure {
                    time: self.t,
                    joint: Some(k),
                    quantity: "velocity".into(),
                    cause: format!("|q̇| = {:.4e} exceeds {SPEED_LIMIT} (diverging)", qd.abs()),
                });
            }
            let l = &model.joint(k).limits;
            if q < l.lower - LIMIT_MARGIN || q > l.upper + LIMIT_MARGIN {
                return Err(Failure {
                    time: self.t,
                    joint: Some(k),
                    quantity: "position".into(),
                    cause: format!(
                        "q = {q:.4} is more than {LIMIT_MARGIN} past the joint limits [{:.4}, {:.4}]",
                        l.lower, l.upper
                    ),
                });
            }
        }
        Ok(())
    }

    /// Appends the current sample to `trace` and the disturbance magnitudes to `max_d`.
    fn record(&mut self, trace: &mut Trace, data: &mut Data, max_d: &mut [f64]) {
        let model: &'m Model = &self.scenario.model;
        let n = model.nv();
        self.sample_reference(self.t);
        trace.time.push(self.t);
        for k in 0..n {
            let (v, i, tau) = self.plant.actuator_output(k, &self.x);
            trace.q[k].push(self.x[k]);
            trace.qd[k].push(self.x[n + k]);
            trace.reference[k].push(self.q_ref[k]);
            trace.error[k].push(self.q_ref[k] - self.x[k]);
            trace.command[k].push(v);
            trace.current[k].push(i);
            trace.torque[k].push(tau);
        }
        // d_k = Σ_{j≠k} d_kj q̈_j + (C q̇ + g)_k with the plant's q̈ at this state
        self.plant.rhs(self.t, &self.x, &mut self.dx);
        let (q, qd, qdd) = (&self.x[..n], &self.x[n..2 * n], &self.dx[n..2 * n]);
        joint::disturbance_totals(model, data, q, qd, qdd, &mut self.d_buf);
        for (m, d) in max_d.iter_mut().zip(&self.d_buf) {
            *m = m.max(d.abs());
        }
    }

    /// Runs the scenario to its end (or to a failure), recording at the record rate.
    pub fn run(&mut self) -> RunOutput {
        self.run_cancellable(&AtomicBool::new(false))
    }

    /// [`Simulator::run`], stopping early — with the failure [`Failure::interrupted`], the
    /// trace up to then kept — at the first control sample after `cancel` becomes true.
    pub fn run_cancellable(&mut self, cancel: &AtomicBool) -> RunOutput {
        let s = self.scenario;
        let sim = &s.simulation;
        let n = s.model.nv();
        let period = sim.control_period.unwrap_or(sim.dt);
        let steps = (sim.duration / period - 1e-9).ceil().max(1.0) as usize;
        let every = ((sim.record_period / period).round() as usize).max(1);
        let mut trace = Trace::new(s.model.joints().iter().map(|j| j.name.clone()).collect(), steps / every + 2);
        for (k, a) in s.actuators.iter().enumerate() {
            let lin = a.actuator().linear();
            trace.command_unit[k] = lin.command_unit.to_string();
            trace.command_limit[k] = lin.command_limit;
        }
        let mut data = Data::new(&s.model);
        let mut max_d = vec![0.0; n];
        let mut failure = None;
        // whether the failure came from a sample (its reference or command had no number)
        let mut at_sample = false;
        for i in 0..steps {
            let span = (sim.duration - self.t).min(period);
            if span <= 0.0 {
                break;
            }
            if cancel.load(Ordering::Relaxed) {
                failure = Some(Failure::interrupted(self.t));
                break;
            }
            // the sample: the controller's command, recorded with the state it saw
            if let Err(f) = self.control() {
                (failure, at_sample) = (Some(f), true);
                break;
            }
            if i % every == 0 {
                self.record(&mut trace, &mut data, &mut max_d);
            }
            if let Err(f) = self.integrate(span) {
                failure = Some(f);
                break;
            }
        }
        // the last state, unless recorded already or not a number: at the end (or where the
        // run was interrupted) a sample like the others; where the plant failed, with the
        // command it held
        let fresh = !trace.time.last().is_some_and(|&t| t >= self.t);
        if fresh && !at_sample && self.x.iter().all(|v| v.is_finite()) {
            let sampled = match &failure {
                None => match self.control() {
                    Ok(()) => true,
                    Err(f) => {
                        failure = Some(f); // the reference or command at the end has no number
                        false
                    }
                },
                Some(f) if f.is_interruption() => self.control().is_ok(),
                Some(_) => true,
            };
            if sampled {
                self.record(&mut trace, &mut data, &mut max_d);
            }
        }
        RunOutput { trace, failure, stats: self.integrator.stats(), max_disturbance: max_d }
    }
}

/// Per-joint results of a run, with the linear design's predictions beside them.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct JointSummary {
    /// Joint name.
    pub joint: String,
    /// The controller type: `p`, `pd`, `pid`, `pd-gravity`, `feedforward` or
    /// `computed-torque`.
    pub controller: String,
    /// K_p: motor side in command units (V/rad, N·m/rad for a torque source); for computed
    /// torque the joint-side acceleration gain [1/s²] (and K_d [1/s]).
    pub kp: f64,
    /// K_d.
    pub kd: f64,
    /// K_i.
    pub ki: f64,
    /// Steady-state error predicted at rest at the target [rad, joint side], from the
    /// static balance τ = g(q_target) + d (docs/theory.md §4's e_ss = r D / (K K_p) with the
    /// load torque that is left uncompensated):
    /// - P/PD: r² (g_k + d_k) / (K K_p); PID: 0 (integral action);
    /// - PD + gravity and feedforward (both command ĝ(q_d) at rest, ĝ the controller's
    ///   model's gravity): r² (g_k − ĝ_k + d_k) / (K K_p) — 0 when the model is exact and
    ///   there is no disturbance;
    /// - computed torque (it commands M̂(q) K_p e + ĝ at rest): e = K_p⁻¹ M̂⁻¹ (g − ĝ + d),
    ///   M̂ the controller's mass matrix with the rotors at q_target, joint k's entry — also
    ///   0 when exact (NaN when M̂ is singular there). A linear prediction: M̂, g and ĝ are
    ///   taken at the target, not where the arm rests.
    ///
    /// r = 1/N, K = K_t/R_a for a DC motor (r = K = 1 for a torque source); g, d at the
    /// target and the run's end.
    pub ess_predicted: f64,
    /// How far static (Coulomb) friction can hold the loop from that prediction, either way
    /// [rad]: r² c_k / (K K_p) with c_k = |N| max(T_c+, |T_c−|) for P/PD, PD + gravity and
    /// feedforward (their friction compensation follows q̇_d, 0 at rest); Σ_j |(K_p⁻¹ M̂⁻¹)_kj| c_j
    /// for computed torque; 0 with integral action or no friction. The linear design does
    /// not see friction; a joint at rest may stop anywhere in this band.
    pub ess_friction_bound: f64,
    /// The simulated final error q_d − q [rad].
    pub ess_simulated: f64,
    /// Overshoot of the simulated step [%] (python-control's data rules), measured from the
    /// start of the motion towards the target. This and the times below are `None` when the
    /// joint does not move, and for a via path (which passes beyond its target on purpose).
    pub overshoot: Option<f64>,
    /// 10–90 % rise time [s].
    pub rise_time: Option<f64>,
    /// 2 % settling time [s] (None: never settled within the run).
    pub settling_time: Option<f64>,
    /// Largest |command| [V or N·m].
    pub peak_voltage: f64,
    /// Share of samples at the command limit (0 … 1).
    pub saturated_fraction: f64,
    /// Largest |d_k| along the run [N·m].
    pub max_disturbance: f64,
}

/// The summary rows of a run.
pub fn summarize(s: &Scenario, out: &RunOutput) -> Vec<JointSummary> {
    let n = s.model.nv();
    let mut data = Data::new(&s.model);
    let g_target = dynamics::gravity(&s.model, &mut data, &s.reference.target).to_vec();
    let tr = &out.trace;
    let t_end = tr.time.last().copied().unwrap_or(0.0);
    // the response to the final target, from when the motion starts
    let step_at = s.reference.motion_start();
    // the static load left uncompensated at the target: g − ĝ + d
    let c = &s.controller;
    let compensated = match (c.kind.law(), &c.model) {
        (Some(_), Some(m)) => dynamics::gravity(m, &mut Data::new(m), &s.reference.target).to_vec(),
        _ => vec![0.0; n],
    };
    let load: Vec<f64> = (0..n).map(|k| g_target[k] - compensated[k] + s.disturbance.at(t_end, k)).collect();
    let coulomb: Vec<f64> = (0..n)
        .map(|k| {
            s.model.joint(k).drive.as_ref().map_or(0.0, |d| d.gear_ratio.abs() * d.coulomb_pos.max(-d.coulomb_neg))
        })
        .collect();
    // computed torque: e = K_p⁻¹ M̂⁻¹ (g − ĝ + d), and the friction band through the same map
    let ct = match (c.kind.law(), &c.model) {
        (Some(Law::ComputedTorque), Some(m)) => {
            let mass = dynamics::crba_with_drives(m, &mut Data::new(m), &s.reference.target).clone();
            mass.try_inverse().map(|inv| {
                let map = DMatrix::from_fn(n, n, |k, j| inv[(k, j)] / c.gains[k].kp);
                let e: Vec<f64> = (0..n).map(|k| (0..n).map(|j| map[(k, j)] * load[j]).sum()).collect();
                let band: Vec<f64> = (0..n).map(|k| (0..n).map(|j| map[(k, j)].abs() * coulomb[j]).sum()).collect();
                (e, band)
            })
        }
        _ => None,
    };
    (0..n)
        .map(|k| {
            let g = c.gains[k];
            let lin = s.actuators[k].actuator().linear();
            let r = 1.0 / lin.gear_ratio;
            let (ess_predicted, ess_friction_bound) = match (&ct, c.kind) {
                (Some((e, band)), _) => (e[k], band[k]),
                (None, ControllerKind::ComputedTorque) => (f64::NAN, f64::NAN),
                _ if g.ki != 0.0 => (0.0, 0.0),
                _ => (r * r * load[k] / (lin.gain * g.kp), r * r * coulomb[k] / (lin.gain * g.kp)),
            };
            let ess_simulated = tr.error[k].last().copied().unwrap_or(f64::NAN);
            let start = s.reference.start[k];
            let target = s.reference.target[k];
            let m = if (target - start).abs() > 0.0 && s.reference.kind != ReferenceKind::Via {
                step_metrics(&SampledStep { time: &tr.time, y: &tr.q[k], start, t0: step_at }, 0.02, (0.1, 0.9))
            } else {
                None
            };
            let cmd = &tr.command[k];
            let peak = cmd.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let saturated = match lin.command_limit {
                Some(l) if !cmd.is_empty() => {
                    cmd.iter().filter(|v| v.abs() >= l * (1.0 - 1e-9)).count() as f64 / cmd.len() as f64
                }
                _ => 0.0,
            };
            JointSummary {
                joint: s.model.joint(k).name.clone(),
                controller: s.controller.kind.name().into(),
                kp: g.kp,
                kd: g.kd,
                ki: g.ki,
                ess_predicted,
                ess_friction_bound,
                ess_simulated,
                overshoot: m.as_ref().map(|m| m.overshoot),
                rise_time: m.as_ref().and_then(|m| m.rise_time),
                settling_time: m.as_ref().and_then(|m| m.settling_time),
                peak_voltage: peak,
                saturated_fraction: saturated,
                max_disturbance: out.max_disturbance.get(k).copied().unwrap_or(0.0),
            }
        })
        .collect()
}
