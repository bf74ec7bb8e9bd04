//! The sampled-data loop: controller at its rate, commands held (zero-order hold), the
//! plant integrated between samples, the trace recorded, faults detected where they occur.

use super::integrator::{new_integrator, Integrator, IntegratorError, IntegratorOptions, StepStats};
use super::plant::{PlantFault, RobotPlant};
use super::setup::Setup;
use super::trace::Trace;
use super::OdeSystem;
use crate::control::{self, ControlInput, Controller};
use crate::error::InputError;
use crate::joint;
use crate::model::Model;
use crate::Data;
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
    /// What failed (its name in JSON and text: `position`, `velocity`, …, or `interrupted`
    /// for a run stopped on request).
    pub quantity: FailureKind,
    /// What happened.
    pub cause: String,
}

/// What a run's failure was about: the quantity that left its bounds or had no number, or
/// a stop on request.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum FailureKind {
    /// A joint position: not a number, or far past its limits.
    Position,
    /// A joint velocity: not a number, or above [`SPEED_LIMIT`].
    Velocity,
    /// A joint acceleration: not a number (a singular mass matrix, an overflow).
    Acceleration,
    /// A motor current: not a number.
    Current,
    /// A joint torque: not a number (the actuator or the disturbance).
    Torque,
    /// The reference trajectory gave no number.
    Reference,
    /// The controller's command was not a number.
    Command,
    /// The adaptive step fell too small, or one period took too many steps.
    StepSize,
    /// Another integrator error.
    Integrator,
    /// Stopped on request ([`Simulator::run_cancellable`]): not a fault of the system.
    Interrupted,
}

impl FailureKind {
    /// Its name: `position`, `velocity`, `acceleration`, `current`, `torque`, `reference`,
    /// `command`, `step size`, `integrator` or `interrupted`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Position => "position",
            Self::Velocity => "velocity",
            Self::Acceleration => "acceleration",
            Self::Current => "current",
            Self::Torque => "torque",
            Self::Reference => "reference",
            Self::Command => "command",
            Self::StepSize => "step size",
            Self::Integrator => "integrator",
            Self::Interrupted => "interrupted",
        }
    }
}

crate::named::named_by_as_str!(FailureKind);

impl Failure {
    /// A run stopped on request at time `time` [s].
    pub fn interrupted(time: f64) -> Self {
        Self {
            time,
            joint: None,
            quantity: FailureKind::Interrupted,
            cause: "stopped on request (Ctrl-C) before its end".into(),
        }
    }

    /// Whether the run was stopped on request rather than by a fault.
    pub fn is_interruption(&self) -> bool {
        self.quantity == FailureKind::Interrupted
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
    /// Largest |d_k| (coupling + velocity + gravity, docs/theory.md §3, + the external load of
    /// `[disturbance]`) over the recorded samples, per joint [N·m].
    pub max_disturbance: Vec<f64>,
}

/// Largest joint speed before a run counts as diverged [rad/s or m/s].
pub const SPEED_LIMIT: f64 = 1.0e3;
/// How far past a bounded joint limit a run may go before it counts as diverged [rad or m].
pub const LIMIT_MARGIN: f64 = 1.0;

/// A setup ready to run.
pub struct Simulator<'m> {
    plant: RobotPlant<'m>,
    controller: Box<dyn Controller>,
    integrator: Box<dyn Integrator>,
    setup: &'m Setup,
    x: Vec<f64>,
    t: f64,
    prev_t: Option<f64>,
    q_ref: Vec<f64>,
    qd_ref: Vec<f64>,
    qdd_ref: Vec<f64>,
    dx: Vec<f64>,
    d_buf: Vec<f64>,
    /// Per joint, the positions past which a run counts as diverged: the limits widened by
    /// [`LIMIT_MARGIN`], ±`f64::MAX` where a limit is missing (so an infinite q is outside).
    bounds: Vec<(f64, f64)>,
}

impl<'m> Simulator<'m> {
    /// The setup's plant, controller ([`control::build`]) and integrator, at the initial
    /// state.
    ///
    /// Panics when the setup does not fit together ([`Setup::check`]) or its controller
    /// cannot be built — never for a setup the scenario reader made (it checks both); a
    /// setup built in code is better started with [`Simulator::try_new`].
    pub fn new(s: &'m Setup) -> Self {
        Self::try_new(s).unwrap_or_else(|e| panic!("setup '{}': {e}", s.name))
    }

    /// [`Simulator::new`], with the reason as an error when the setup cannot run.
    ///
    /// Errors: [`Setup::check`]'s, and [`control::build`]'s for the controller.
    pub fn try_new(s: &'m Setup) -> Result<Self, InputError> {
        s.check()?;
        let controller = control::build(&s.controller, &s.actuators, &s.initial_q)?;
        Ok(Self::with_controller(s, controller))
    }

    /// The setup with another controller (the setup's own controller spec unused).
    pub fn with_controller(s: &'m Setup, controller: Box<dyn Controller>) -> Self {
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
            setup: s,
            x,
            t: 0.0,
            prev_t: None,
            q_ref: vec![0.0; n],
            qd_ref: vec![0.0; n],
            qdd_ref: vec![0.0; n],
            dx: vec![0.0; dim],
            d_buf: vec![0.0; n],
            bounds: s
                .model
                .joints()
                .iter()
                .map(|j| {
                    let (lo, hi) = (j.limits.lower - LIMIT_MARGIN, j.limits.upper + LIMIT_MARGIN);
                    (lo.max(-f64::MAX), hi.min(f64::MAX))
                })
                .collect(),
        }
    }

    /// Back to the setup's initial state at t = 0: the controller and the integrator
    /// forget their history. Allocation-free.
    pub fn reset(&mut self) {
        let s = self.setup;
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
        let s: &'m Setup = self.setup;
        s.reference.trajectory.sample(t, &mut self.q_ref, &mut self.qd_ref, &mut self.qdd_ref);
    }

    /// The controller's sample at the current time: reference, commands (held in the plant),
    /// the plant's modes decided for them. A reference or a command that is not a number
    /// stops the run here, at this sample.
    fn control(&mut self) -> Result<(), Failure> {
        let n = self.plant.model().nv();
        self.sample_reference(self.t);
        // (t) => q_ref, q̇_ref, q̈_ref: every one a number, or the trajectory is broken here
        for (what, v) in [("q_ref", &self.q_ref), ("q̇_ref", &self.qd_ref), ("q̈_ref", &self.qdd_ref)] {
            if let Some(k) = super::first_non_finite(v) {
                return Err(reference_failure(self.t, what, k, v[k]));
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
        if let Some(k) = super::first_non_finite(&self.plant.u) {
            return Err(command_failure(self.t, k, self.plant.u[k], self.controller.name()));
        }
        // (t, x, new u) => the friction and current modes again: a new command may free a
        // stuck joint or release a held current here, at the sample
        self.plant.on_command(self.t, &mut self.x);
        Ok(())
    }

    /// One control period: sample the controller, hold its commands over `span` seconds of
    /// plant time. On a failure, [`Simulator::time`] and [`Simulator::state`] are those of the
    /// last good state. Allocation-free.
    pub fn step(&mut self, span: f64) -> Result<(), Failure> {
        self.step_recording(span, None).map_err(StepFailure::into_inner)
    }

    /// [`Simulator::step`], the sample recorded into `rec` (when given) with the state the
    /// controller saw and the command it chose, before the plant moves on.
    fn step_recording(&mut self, span: f64, rec: Option<&mut Recorder>) -> Result<(), StepFailure> {
        // (t) => q_ref, q̇_ref, q̈_ref; (t, q, q̇, ref) => u, held over the period
        self.control().map_err(StepFailure::Sample)?;
        // (t, x, ref, u) => one trace sample, max |d_k|
        if let Some(r) = rec {
            self.record(r);
        }
        // (x(t), u held) => x(t + span), checked for divergence
        self.integrate(span).map_err(StepFailure::Plant)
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
                        FailureKind::Acceleration,
                        "not finite — the mass matrix is singular (the links this joint moves have no mass or \
                         inertia)"
                            .to_string(),
                    ),
                    Some(PlantFault::Torque { joint }) => (
                        Some(joint),
                        FailureKind::Torque,
                        "not finite — the actuator or the disturbance gave no number".to_string(),
                    ),
                    Some(PlantFault::Acceleration { joint }) => (
                        Some(joint),
                        FailureKind::Acceleration,
                        "not finite — q̈ overflowed (the system is blowing up)".to_string(),
                    ),
                    Some(PlantFault::Current { joint }) => {
                        (Some(joint), FailureKind::Current, "not finite — di/dt overflowed".to_string())
                    }
                    None if index < n => (
                        Some(index),
                        FailureKind::Position,
                        "not a finite number (NaN or ∞) within the step".to_string(),
                    ),
                    None if index < 2 * n => (
                        Some(index - n),
                        FailureKind::Velocity,
                        "not a finite number (NaN or ∞) within the step".to_string(),
                    ),
                    None => (None, FailureKind::Current, "not a finite number (NaN or ∞) within the step".to_string()),
                };
                Failure { time: t, joint, quantity, cause }
            }
            IntegratorError::StepTooSmall { t, h } => Failure {
                time: t,
                joint: None,
                quantity: FailureKind::StepSize,
                cause: format!("the adaptive step fell to {h:.3e} s (the system is stiff or blowing up)"),
            },
            IntegratorError::TooManySteps { t } => Failure {
                time: t,
                joint: None,
                quantity: FailureKind::StepSize,
                cause: "too many integrator steps in one control period".into(),
            },
            e => Failure { time: t0, joint: None, quantity: FailureKind::Integrator, cause: e.to_string() },
        }
    }

    /// Divergence: a speed above [`SPEED_LIMIT`], a joint more than [`LIMIT_MARGIN`] past a
    /// bounded limit.
    fn check(&self) -> Result<(), Failure> {
        let model = self.plant.model();
        let n = model.nv();
        // one pass without a branch per joint for the common case, every joint within its
        // bounds at a finite speed below the limit (a NaN fails each comparison); only then
        // the joint and the cause are searched for
        let (q, qd) = (&self.x[..n], &self.x[n..2 * n]);
        let mut outside = false;
        for ((&q, &qd), &(lo, hi)) in q.iter().zip(qd).zip(&self.bounds) {
            outside |= !((q >= lo) & (q <= hi) & (qd.abs() <= SPEED_LIMIT));
        }
        if !outside {
            return Ok(());
        }
        self.divergence()
    }

    /// [`Simulator::check`]'s search: the first joint not finite, too fast or too far past
    /// its limits, and why (out of line: the step's own code stays small).
    #[cold]
    #[inline(never)]
    fn divergence(&self) -> Result<(), Failure> {
        let model = self.plant.model();
        let n = model.nv();
        for k in 0..n {
            let (q, qd) = (self.x[k], self.x[n + k]);
            if !(q.is_finite() && qd.is_finite()) {
                let quantity = if q.is_finite() { FailureKind::Velocity } else { FailureKind::Position };
                return Err(Failure { time: self.t, joint: Some(k), quantity, cause: "not finite".into() });
            }
            if qd.abs() > SPEED_LIMIT {
                return Err(Failure {
                    time: self.t,
                    joint: Some(k),
                    quantity: FailureKind::Velocity,
                    cause: format!("|q̇| = {:.4e} exceeds {SPEED_LIMIT} (diverging)", qd.abs()),
                });
            }
            let l = &model.joint(k).limits;
            if q < l.lower - LIMIT_MARGIN || q > l.upper + LIMIT_MARGIN {
                return Err(Failure {
                    time: self.t,
                    joint: Some(k),
                    quantity: FailureKind::Position,
                    cause: format!(
                        "q = {q:.4} is more than {LIMIT_MARGIN} past the joint limits [{:.4}, {:.4}]",
                        l.lower, l.upper
                    ),
                });
            }
        }
        Ok(())
    }

    /// Appends the current sample to the recorder's trace (d_k with it), the disturbance
    /// magnitudes to its maxima.
    fn record(&mut self, rec: &mut Recorder) {
        let Recorder { trace, data, max_d } = rec;
        let model: &'m Model = &self.setup.model;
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
        // + the external load of `[disturbance]`, on the same side as (C q̇ + g)_k
        for (k, (m, d)) in max_d.iter_mut().zip(&self.d_buf).enumerate() {
            let d = d + self.setup.disturbance.at(self.t, k);
            trace.disturbance[k].push(d);
            *m = m.max(d.abs());
        }
    }

    /// Runs the setup to its end (or to a failure), recording at the record rate.
    pub fn run(&mut self) -> RunOutput {
        self.run_cancellable(&AtomicBool::new(false))
    }

    /// [`Simulator::run`], stopping early — with the failure [`Failure::interrupted`], the
    /// trace up to then kept — at the first control sample after `cancel` becomes true.
    pub fn run_cancellable(&mut self, cancel: &AtomicBool) -> RunOutput {
        let s = self.setup;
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
        let mut rec = Recorder { trace, data: Data::new(&s.model), max_d: vec![0.0; n] };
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
            // the sample, recorded every `every` periods with the state the controller saw
            match self.step_recording(span, (i % every == 0).then_some(&mut rec)) {
                Ok(()) => {}
                Err(StepFailure::Sample(f)) => {
                    (failure, at_sample) = (Some(f), true);
                    break;
                }
                Err(StepFailure::Plant(f)) => {
                    failure = Some(f);
                    break;
                }
            }
        }
        // the last state, unless recorded already or not a number: at the end (or where the
        // run was interrupted) a sample like the others; where the plant failed, with the
        // command it held
        let fresh = !rec.trace.time.last().is_some_and(|&t| t >= self.t);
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
                self.record(&mut rec);
            }
        }
        RunOutput { trace: rec.trace, failure, stats: self.integrator.stats(), max_disturbance: rec.max_d }
    }
}

/// The failure of a sample whose reference `what` (`q_ref`, …) has no number at joint k
/// (out of line, as [`command_failure`]: the step's own code stays small).
#[cold]
#[inline(never)]
fn reference_failure(time: f64, what: &str, k: usize, value: f64) -> Failure {
    Failure {
        time,
        joint: Some(k),
        quantity: FailureKind::Reference,
        cause: format!(
            "not finite ({what} = {value}) — the reference trajectory gives no number here (a move too long or too \
             fast to represent)"
        ),
    }
}

/// The failure of a sample whose command (`value`, of the controller `name`) has no number at
/// joint k.
#[cold]
#[inline(never)]
fn command_failure(time: f64, k: usize, value: f64, name: &str) -> Failure {
    Failure {
        time,
        joint: Some(k),
        quantity: FailureKind::Command,
        cause: format!("not finite (u = {value}) — the controller '{name}' returned no number"),
    }
}

/// What the run loop records into: the trace, the workspace for d_k, the running max |d_k|.
struct Recorder {
    trace: Trace,
    data: Data,
    max_d: Vec<f64>,
}

/// Where a control period failed: at its sample (the reference or the command had no
/// number; nothing was integrated) or in the plant.
enum StepFailure {
    Sample(Failure),
    Plant(Failure),
}

impl StepFailure {
    fn into_inner(self) -> Failure {
        match self {
            Self::Sample(f) | Self::Plant(f) => f,
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::model::InertiaCheck;
    use crate::rng::SplitMix64;
    use crate::sim::IntegratorKind;
    use crate::study::bench::SimBench;

    /// The divergence check's one pass finds what its search finds, on joints with limits
    /// (the UR5) and without (a planar DH arm), at random states and at the edges: NaN and
    /// ±∞ in q and q̇, q̇ at and past the speed limit, q at and past the widened limits.
    #[test]
    fn the_one_pass_check_is_the_search() {
        let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples");
        let mut unbounded_seen = false;
        for model in [format!("{root}/urdf/ur5_robot.urdf"), format!("{root}/planar2.toml")] {
            let bench = SimBench::new(&model, IntegratorKind::SemiImplicitEuler, InertiaCheck::Warn).unwrap();
            let mut sim = bench.simulator();
            let n = sim.model().nv();
            let unbounded = sim.model().joints().iter().any(|j| !j.limits.lower.is_finite());
            assert_eq!(unbounded, sim.bounds.iter().any(|&(lo, _)| lo == -f64::MAX), "{model}");
            let mut rng = SplitMix64::new(3);
            let mut edges = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY, super::SPEED_LIMIT, -super::SPEED_LIMIT];
            edges.extend([super::SPEED_LIMIT.next_up(), f64::MAX, -f64::MAX, 0.0, -0.0]);
            for &(lo, hi) in &sim.bounds {
                edges.extend([lo, hi, lo.next_down(), hi.next_up()]);
            }
            for case in 0..20_000 {
                for v in sim.x.iter_mut().take(2 * n) {
                    *v = if rng.range(0.0, 1.0) < 0.1 {
                        edges[(rng.range(0.0, edges.len() as f64) as usize).min(edges.len() - 1)]
                    } else {
                        rng.range(-8.0, 8.0)
                    };
                }
                assert_eq!(sim.check(), sim.divergence(), "{model}, case {case}: x = {:?}", &sim.x[..2 * n]);
            }
            unbounded_seen |= unbounded;
        }
        assert!(unbounded_seen, "a model with a joint without limits");
    }
}
