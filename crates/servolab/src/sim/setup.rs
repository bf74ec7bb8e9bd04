//! What a simulation is, as plain data: [`Setup`] — the robot with its actuators, the
//! controller's spec, the reference, the disturbance and the integration settings. The
//! scenario reader (`servolab::scenario`) makes one from a TOML file; code makes one with
//! [`Setup::new`] and the constructors of its parts, and [`Simulator`](super::Simulator)
//! runs it. Nothing here reads a file.

use super::IntegratorKind;
use crate::actuator::ActuatorSpec;
use crate::control::ControllerSpec;
use crate::error::InputError;
use crate::model::Model;
use crate::trajectory::{PointToPoint, Profile, Sequence, Trajectory};
use std::path::PathBuf;

/// The default step [s] of [`SimulationSettings::new`] (and of a scenario's `simulation.dt`).
pub const DEFAULT_DT: f64 = 1e-4;
/// The default relative tolerance of an adaptive integrator.
pub const DEFAULT_RTOL: f64 = 1e-6;
/// The default absolute tolerance of an adaptive integrator.
pub const DEFAULT_ATOL: f64 = 1e-9;
/// The default controller rate [Hz] (and trace rate).
pub const DEFAULT_CONTROL_RATE: f64 = 1000.0;

/// Everything a simulation needs: the model with its drives and payload, each joint's
/// actuator, the controller, the reference, the disturbance and the integration settings.
/// Per-joint vectors have `model.nv()` entries, in joint order. A scenario file resolves to
/// one (`servolab::scenario`); code fills one in directly ([`Setup::new`]).
#[derive(Clone, Debug)]
pub struct Setup {
    /// Name (the file's `name`, else the file stem).
    pub name: String,
    /// The scenario file, when loaded from one.
    pub path: Option<PathBuf>,
    /// The robot, with the drives file and the payload applied.
    pub model: Model,
    /// Integration and sampling.
    pub simulation: SimulationSettings,
    /// q(0) [rad or m], within the joint limits.
    pub initial_q: Vec<f64>,
    /// q̇(0) [rad/s or m/s].
    pub initial_qd: Vec<f64>,
    /// Each joint's actuator.
    pub actuators: Vec<ActuatorSpec>,
    /// The joint controllers.
    pub controller: ControllerSpec,
    /// The joint-space reference.
    pub reference: ReferenceSettings,
    /// The load torque at the joints.
    pub disturbance: DisturbanceSettings,
    /// The payload welded to the model, if any (already in `model`).
    pub payload: Option<PayloadSettings>,
}

impl Setup {
    /// A setup of `model` driven by `actuators` under `controller`, following `reference`
    /// from its start at rest, with no disturbance and no payload, integrated as `simulation`
    /// says. Named "setup"; change any field after.
    pub fn new(
        model: Model,
        actuators: Vec<ActuatorSpec>,
        controller: ControllerSpec,
        reference: ReferenceSettings,
        simulation: SimulationSettings,
    ) -> Self {
        let n = model.nv();
        Self {
            name: "setup".into(),
            path: None,
            initial_q: reference.start.clone(),
            initial_qd: vec![0.0; n],
            model,
            simulation,
            actuators,
            controller,
            reference,
            disturbance: DisturbanceSettings::zero(n),
            payload: None,
        }
    }

    /// Whether the parts fit together: every per-joint vector has `model.nv()` entries, the
    /// initial state is finite and within [`MAX_INITIAL_Q`] and [`MAX_INITIAL_QD`], the settings
    /// are finite and in range (a control period no longer than the run), each motor's
    /// constants within [`DRIVE_RANGES`](crate::actuator::DRIVE_RANGES), the times and rates
    /// sensible ([`Setup::check_timing`]), the electrical time constants integrable
    /// ([`Setup::check_electrical`]) and the work within its limits. The scenario reader checks far
    /// more (and names the file's keys); this is what a setup built in code must pass before
    /// it runs ([`Simulator::try_new`](super::Simulator::try_new)).
    ///
    /// Errors: the first field that does not fit, named by its scenario key.
    pub fn check(&self) -> Result<(), InputError> {
        let n = self.model.nv();
        let lengths = [
            ("initial.q", self.initial_q.len()),
            ("initial.qd", self.initial_qd.len()),
            ("actuators", self.actuators.len()),
            ("controller.gains", self.controller.gains.len()),
            ("reference.start", self.reference.start.len()),
            ("reference.target", self.reference.target.len()),
            ("reference.trajectory", self.reference.trajectory.dof()),
            ("disturbance.torque", self.disturbance.torque.len()),
            ("disturbance.sine_amplitude", self.disturbance.sine_amplitude.len()),
        ];
        for (key, len) in lengths {
            if len != n {
                return Err(InputError::new(key, format!("expected {n} entries (one per joint), found {len}")));
            }
        }
        for (key, v, max, unit) in [
            ("initial.q", &self.initial_q, MAX_INITIAL_Q, "rad or m"),
            ("initial.qd", &self.initial_qd, MAX_INITIAL_QD, "rad/s or m/s"),
        ] {
            if let Some(k) = v.iter().position(|x| !x.is_finite()) {
                return Err(InputError::new(
                    key,
                    format!("expected finite numbers, found {} for joint {}", v[k], k + 1),
                ));
            }
            // a state no robot reaches is bad input, not a divergence of the run
            if let Some(k) = v.iter().position(|x| x.abs() > max) {
                return Err(InputError::new(
                    key,
                    format!("expected |value| ≤ {max:e} {unit}, found {:e} for joint {}", v[k], k + 1),
                ));
            }
        }
        self.simulation.check()?;
        self.check_timing()?;
        for (k, a) in self.actuators.iter().enumerate() {
            let ActuatorSpec::Motor(m) = a else { continue };
            m.to_drive().validate().map_err(|(field, m)| InputError::new(format!("drives.{field}[{}]", k + 1), m))?;
        }
        self.check_electrical()?;
        self.simulation.check_work(n)
    }

    /// Whether the times and rates of the reference, the disturbance and the controller's
    /// filter make sense for this run: a step's `at` finite, ≥ 0 and before the run ends (a
    /// later step never happens); the disturbance's start finite and its sine frequency finite,
    /// ≥ 0 and at most the Nyquist frequency 1 / (2 dt) of the integrator's step (a faster sine
    /// is sampled as noise); the derivative filter's time constant finite, ≥ 0 and at most the
    /// duration (a longer one filters the whole run away).
    ///
    /// Errors: the first that does not, named by its scenario key.
    pub fn check_timing(&self) -> Result<(), InputError> {
        let duration = self.simulation.duration;
        if let ReferenceKind::Step { at } = self.reference.kind {
            if !(at.is_finite() && at >= 0.0 && at < duration) {
                return Err(InputError::new(
                    "reference.at",
                    format!(
                        "expected a step time 0 ≤ at < duration = {} s (a later step never happens), found {} s",
                        crate::format::format_sig(duration, 6),
                        crate::format::format_sig(at, 6)
                    ),
                ));
            }
        }
        let d = &self.disturbance;
        if !d.start.is_finite() {
            return Err(InputError::new("disturbance.start", format!("expected a finite time [s], found {}", d.start)));
        }
        let nyquist = 0.5 / self.simulation.dt;
        if !(d.sine_frequency.is_finite() && d.sine_frequency >= 0.0 && d.sine_frequency <= nyquist) {
            return Err(InputError::new(
                "disturbance.sine_frequency",
                format!(
                    "expected a frequency 0 ≤ f ≤ 1 / (2 dt) = {} Hz (the Nyquist frequency of the step dt = {} s), \
                     found {} Hz",
                    crate::format::format_sig(nyquist, 6),
                    crate::format::format_sig(self.simulation.dt, 6),
                    crate::format::format_sig(d.sine_frequency, 6)
                ),
            ));
        }
        let tf = self.controller.derivative_filter;
        if !(tf.is_finite() && tf >= 0.0 && tf <= duration) {
            return Err(InputError::new(
                "controller.derivative_filter",
                format!(
                    "expected a time constant 0 ≤ T_f ≤ duration = {} s (0: no filter; a longer one filters the \
                     whole run away), found {} s",
                    crate::format::format_sig(duration, 6),
                    crate::format::format_sig(tf, 6)
                ),
            ));
        }
        Ok(())
    }

    /// Whether each motor's electrical time constant τ_e = L_a / R_a can be integrated at
    /// this dt: an explicit fixed step diverges past dt = 2 τ_e (Euler's stability bound on
    /// di/dt = −i/τ_e; RK4's is 2.8 τ_e), and the adaptive integrator keeps its steps near
    /// τ_e, [`MIN_ADAPTIVE_TIME_CONSTANT`] × dt at the least (below, a run of 0.3 s took 1.9e8
    /// steps). L_a = 0 (the quasi-static motor, i = (V − K_b θ̇_m)/R_a) is always accepted.
    ///
    /// Errors: the first joint whose τ_e is too short, named `drives.inductance[k]`.
    pub fn check_electrical(&self) -> Result<(), InputError> {
        let dt = self.simulation.dt;
        let adaptive = self.simulation.integrator.is_adaptive();
        for (k, a) in self.actuators.iter().enumerate() {
            let ActuatorSpec::Motor(m) = a else { continue };
            if m.inductance <= 0.0 {
                continue;
            }
            let tau = m.inductance / m.resistance;
            let (limit, why) = if adaptive {
                (
                    MIN_ADAPTIVE_TIME_CONSTANT * dt,
                    format!(
                        "the adaptive integrator would take about {} steps (duration / τ_e)",
                        crate::format::format_sig(self.simulation.duration / tau, 2)
                    ),
                )
            } else {
                (dt / 2.0, format!("{} diverges for dt > 2 τ_e", self.simulation.integrator.name()))
            };
            if tau.is_nan() || tau < limit {
                let joint =
                    self.model.joints().get(k).map_or(String::new(), |j| format!(" (joint {} '{}')", k + 1, j.name));
                return Err(InputError::new(
                    format!("drives.inductance[{}]", k + 1),
                    format!(
                        "expected an electrical time constant L_a/R_a ≥ {} s at dt = {} s{joint}, found {:e} H / {} Ω = \
                         {:.3e} s: {why}; set inductance = 0 (the quasi-static motor, exact to O(L_a/R_a)) or lower dt",
                        crate::format::format_sig(limit, 3),
                        crate::format::format_sig(dt, 6),
                        m.inductance,
                        crate::format::format_sig(m.resistance, 6),
                        tau
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The same scenario with its reference path run `factor` times as fast
    /// ([`Trajectory::at_speed`]: q_d(t) = q_d,1(factor · t), q̇_d × factor, q̈_d × factor²),
    /// for a speed sweep. The motion ends at m / factor instead of m, m = when the reference
    /// stops moving (the trajectory's duration, which counts a step's `at`; at most the run's
    /// duration), and the hold after it is kept: `simulation.duration` = m / factor +
    /// (duration − m), at least one step dt (and dt is cut to it if longer). A step's `at`
    /// becomes at / factor.
    /// The name gains " ×factor" (`"tracking ×2"`); the controller, its gains and designs and
    /// everything else stay as they are.
    ///
    /// Errors: `factor` not finite and > 0, or a run past the work limits
    /// ([`SimulationSettings::check_work`]) — the error names `speed`.
    pub fn at_speed(&self, factor: f64) -> Result<Setup, InputError> {
        if !(factor.is_finite() && factor > 0.0) {
            return Err(InputError::new("speed", format!("expected a finite factor > 0, found {factor}")));
        }
        let trajectory = self.reference.trajectory.at_speed(factor).map_err(|e| InputError::new("speed", e.0))?;
        let sim = &self.simulation;
        let motion_end = self.reference.trajectory.duration().min(sim.duration);
        // at least one step, however large the factor
        let duration = (motion_end / factor + (sim.duration - motion_end)).max(sim.dt.min(sim.duration));
        let mut out = self.clone();
        out.name = format!("{} ×{factor}", self.name);
        out.simulation.duration = duration;
        out.simulation.dt = sim.dt.min(duration);
        out.reference.trajectory = trajectory;
        if let ReferenceKind::Step { at } = self.reference.kind {
            out.reference.kind = ReferenceKind::Step { at: at / factor };
        }
        // a slow factor makes a long run: the work limits apply to it as to any run
        out.simulation.check_work(self.model.nv()).map_err(|e| InputError::new("speed", e.message))?;
        Ok(out)
    }
}

/// The largest |q(0)| a setup accepts [rad or m]: 10⁶ rad is 160 000 turns of a continuous
/// joint (its double then still resolves 1e-10 rad); beyond, an initial state is a typo.
pub const MAX_INITIAL_Q: f64 = 1e6;

/// The largest |q̇(0)| a setup accepts [rad/s or m/s]: 10⁴ rad/s is about 95 000 rpm at the
/// joint, past any machine's; beyond, the run would only report a divergence.
pub const MAX_INITIAL_QD: f64 = 1e4;

/// The shortest electrical time constant L_a/R_a the adaptive integrator is given, as a
/// fraction of its largest step dt ([`Setup::check_electrical`]): a shorter one makes it take
/// more than a thousand steps per dt, an effective hang.
pub const MIN_ADAPTIVE_TIME_CONSTANT: f64 = 1e-3;

/// Most integrator steps one run may take (the fewest an adaptive integrator takes): 10⁴
/// times the examples' longest runs. A longer run is refused before it starts.
pub const MAX_STEPS: f64 = 1e9;

/// Most integrator steps in one control period (the integrator's `max_steps`): a smaller dt
/// would make the run fail at its first sample.
pub const MAX_STEPS_PER_PERIOD: f64 = 1e6;

/// Most memory the recorded trace may take [bytes] (1 GiB): its samples of 1 + 8 n numbers.
pub const MAX_TRACE_BYTES: f64 = 1073741824.0;

/// The work a run asks for, counted as [`Simulator::run`](super::Simulator::run) does it
/// ([`SimulationSettings::work`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Work {
    /// Control periods: ⌈duration / period⌉, the period 1 / control_rate (dt when
    /// continuous).
    pub periods: f64,
    /// Integrator steps in one period: ⌈period / dt⌉ (at least 1; an adaptive integrator's
    /// fewest).
    pub steps_per_period: f64,
    /// Integrator steps of the run: periods × steps_per_period.
    pub steps: f64,
    /// Trace samples: one every round(record_period / period) periods (at least every
    /// period), plus the first and the last.
    pub samples: f64,
    /// The trace's size [bytes]: samples × (1 + 8 n) numbers of 8 bytes.
    pub trace_bytes: f64,
}

/// Integration and sampling settings.
#[derive(Clone, Debug, PartialEq)]
pub struct SimulationSettings {
    /// Simulated time [s] (> 0).
    pub duration: f64,
    /// Step [s] of a fixed-step integrator, or the largest step of an adaptive one (> 0).
    pub dt: f64,
    /// The integrator.
    pub integrator: IntegratorKind,
    /// Relative tolerance of an adaptive integrator (> 0; unused by fixed-step ones).
    pub rtol: f64,
    /// Absolute tolerance of an adaptive integrator (> 0; unused by fixed-step ones).
    pub atol: f64,
    /// Controller sample period [s]; `None`: "continuous" — sampled every `dt` (the fixed
    /// step, or an adaptive integrator's largest) and held over it, not at every derivative call.
    pub control_period: Option<f64>,
    /// Trace sample period [s] (> 0).
    pub record_period: f64,
}

impl SimulationSettings {
    /// `duration` seconds with RK4 at [`DEFAULT_DT`], the controller and the trace at
    /// [`DEFAULT_CONTROL_RATE`] (the adaptive tolerances at their defaults, unused by RK4).
    pub fn new(duration: f64) -> Self {
        Self {
            duration,
            dt: DEFAULT_DT,
            integrator: IntegratorKind::Rk4,
            rtol: DEFAULT_RTOL,
            atol: DEFAULT_ATOL,
            control_period: Some(1.0 / DEFAULT_CONTROL_RATE),
            record_period: 1.0 / DEFAULT_CONTROL_RATE,
        }
    }

    /// Whether the settings can run: positive finite duration, dt ≤ duration, tolerances and
    /// periods positive.
    ///
    /// Errors: the first that cannot, named by its scenario key.
    pub fn check(&self) -> Result<(), InputError> {
        let positive = |key: &str, x: f64| {
            if x.is_finite() && x > 0.0 {
                Ok(())
            } else {
                Err(InputError::new(key, format!("expected a finite number > 0, found {x}")))
            }
        };
        positive("simulation.duration", self.duration)?;
        positive("simulation.dt", self.dt)?;
        positive("simulation.rtol", self.rtol)?;
        positive("simulation.atol", self.atol)?;
        positive("simulation.record_rate", 1.0 / self.record_period)?;
        if let Some(p) = self.control_period {
            positive("simulation.control_rate", 1.0 / p)?;
            if p > self.duration {
                return Err(InputError::new(
                    "simulation.control_rate",
                    format!(
                        "expected a control rate ≥ 1 / duration = {} Hz (at least one control period in the run), \
                         found {} Hz",
                        crate::format::format_sig(1.0 / self.duration, 6),
                        crate::format::format_sig(1.0 / p, 6)
                    ),
                ));
            }
        }
        if self.dt > self.duration {
            return Err(InputError::new(
                "simulation.dt",
                format!("expected dt ≤ duration ({}), found {}", self.duration, self.dt),
            ));
        }
        Ok(())
    }

    /// What the trace will record that the settings do not say: the trace samples on the
    /// control grid, every round(record_period / period) control periods (at least one), so a
    /// record rate above the control rate, or one whose period is not a whole number of control
    /// periods, is recorded at another rate. One line each, naming `simulation.record_rate`.
    pub fn warnings(&self) -> Vec<String> {
        let period = self.control_period.unwrap_or(self.dt);
        let grid = if self.control_period.is_some() {
            "control period(s)"
        } else {
            "step(s) dt (control_rate = \"continuous\")"
        };
        let ratio = self.record_period / period;
        let every = ratio.round().max(1.0);
        if (ratio - every).abs() <= 1e-9 * every {
            return Vec::new();
        }
        let rate = |p: f64| crate::format::format_sig(1.0 / p, 6);
        vec![format!(
            "simulation.record_rate: {} Hz is recorded as {} Hz, every {} {grid} of {} s (the trace samples on \
             the control grid)",
            rate(self.record_period),
            rate(every * period),
            every,
            crate::format::format_sig(period, 6),
        )]
    }

    /// The work these settings ask of a run of `n` joints: control periods, integrator steps
    /// and the trace's size, counted as the run loop does it (a control rate above 1/dt takes
    /// a step per period, so the steps are duration × control_rate, not duration / dt; a
    /// record rate above the control rate records every period).
    pub fn work(&self, n: usize) -> Work {
        let period = self.control_period.unwrap_or(self.dt);
        let periods = (self.duration / period).ceil().max(1.0);
        let steps_per_period = (period.min(self.duration) / self.dt).ceil().max(1.0);
        let every = (self.record_period / period).round().max(1.0);
        let samples = (periods / every).ceil() + 2.0;
        let values = 1.0 + 8.0 * n as f64; // time, then per joint the trace's eight signals
        Work {
            periods,
            steps_per_period,
            steps: periods * steps_per_period,
            samples,
            trace_bytes: samples * values * 8.0,
        }
    }

    /// Whether a run of `n` joints stays within the work limits: at most [`MAX_STEPS`]
    /// integrator steps, [`MAX_STEPS_PER_PERIOD`] in one control period, and a trace of at
    /// most [`MAX_TRACE_BYTES`]. Every run goes through it ([`Setup::check`]), so a scenario,
    /// a program played back, a slowed compare run, a sweep variant, the lab and Python get it.
    ///
    /// Errors: the first limit passed, named by the key that asks for the most
    /// (`simulation.control_rate`, `simulation.dt`, `simulation.record_rate` or
    /// `simulation.duration`).
    pub fn check_work(&self, n: usize) -> Result<(), InputError> {
        let w = self.work(n);
        if w.steps_per_period > MAX_STEPS_PER_PERIOD {
            return Err(InputError::new(
                "simulation.dt",
                format!(
                    "expected at most {MAX_STEPS_PER_PERIOD:e} integrator steps per control period (1 / control_rate \
                     ÷ dt), found {:.3e}; raise dt or the control rate",
                    w.steps_per_period
                ),
            ));
        }
        if w.trace_bytes > MAX_TRACE_BYTES {
            let key = if self.record_period < self.control_period.unwrap_or(self.dt).max(1.0 / DEFAULT_CONTROL_RATE) {
                "simulation.record_rate"
            } else {
                "simulation.duration"
            };
            return Err(InputError::new(
                key,
                format!(
                    "expected a trace of at most 1 GiB, found {:.3e} samples of {} numbers = {:.3e} GiB; shorten \
                     the duration ({} s) or lower the record rate",
                    w.samples,
                    1 + 8 * n,
                    w.trace_bytes / MAX_TRACE_BYTES,
                    crate::format::format_sig(self.duration, 6)
                ),
            ));
        }
        if w.steps > MAX_STEPS {
            let control_bound = self.control_period.is_some_and(|p| p < self.dt);
            let (key, what) = if control_bound {
                (
                    "simulation.control_rate",
                    "duration × control_rate: one step per control period, the rate above 1 / dt",
                )
            } else {
                ("simulation.duration", "duration ÷ dt")
            };
            return Err(InputError::new(
                key,
                format!(
                    "expected at most {MAX_STEPS:e} integrator steps, found {:.3e} ({what}, duration {} s); shorten \
                     the duration or {}",
                    w.steps,
                    crate::format::format_sig(self.duration, 6),
                    if control_bound { "lower the control rate" } else { "raise dt" }
                ),
            ));
        }
        Ok(())
    }
}

/// The type of the reference (`reference.type`); the motion itself is
/// [`ReferenceSettings::trajectory`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ReferenceKind {
    /// q_d jumps from `start` to `target` at `at` [s].
    Step {
        /// Time of the step [s] (≥ 0).
        at: f64,
    },
    /// Rest-to-rest cubic from `start` to `target`, starting at t = 0.
    Cubic,
    /// Rest-to-rest quintic from `start` to `target`, starting at t = 0.
    Quintic,
    /// Trapezoidal velocity (linear segment with parabolic blends) from `start` to `target`,
    /// starting at t = 0.
    Lspb,
    /// A blended path from `start` through via points, the last of which is `target`,
    /// starting at t = 0.
    Via,
    /// A taught program played back ([`crate::program`]): its schedule's trajectory from the
    /// first point to the last. Not a `reference.type` of the scenario file.
    Program,
}

impl ReferenceKind {
    /// `"step"`, `"cubic"`, `"quintic"`, `"lspb"`, `"via"` or `"program"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Step { .. } => "step",
            Self::Cubic => "cubic",
            Self::Quintic => "quintic",
            Self::Lspb => "lspb",
            Self::Via => "via",
            Self::Program => "program",
        }
    }
}

/// The joint-space reference.
#[derive(Clone, Debug, PartialEq)]
pub struct ReferenceSettings {
    /// Step, cubic, quintic, LSPB, via path (or a played-back program).
    pub kind: ReferenceKind,
    /// Where it starts (= the initial q) [rad or m], len `model.nv()`.
    pub start: Vec<f64>,
    /// Where it ends [rad or m], within the joint limits, len `model.nv()`.
    pub target: Vec<f64>,
    /// The motion q_d(t), q̇_d(t), q̈_d(t) from `start` to `target`, which the simulator samples:
    /// for a step at `at`, a [`Sequence`] whose one [`Profile::Step`] piece starts at `at`.
    pub trajectory: Trajectory,
    /// The IK solve, when the target was Cartesian.
    pub ik: Option<IkReport>,
}

impl ReferenceSettings {
    /// A rest-to-rest move with `profile` from `start` to `target` in `duration` seconds,
    /// starting at t = 0 (LSPB with blends of a third of the duration).
    ///
    /// Errors: the lengths differ, or the duration or the points are not finite
    /// (the error names `reference`).
    pub fn point_to_point(profile: Profile, start: &[f64], target: &[f64], duration: f64) -> Result<Self, InputError> {
        let kind = match profile {
            Profile::Step => ReferenceKind::Step { at: 0.0 },
            Profile::Cubic => ReferenceKind::Cubic,
            Profile::Quintic => ReferenceKind::Quintic,
            Profile::Lspb => ReferenceKind::Lspb,
        };
        let err = |e: crate::trajectory::TrajectoryError| InputError::new("reference", e.0);
        let trajectory = match profile {
            // a step: the jump (duration 0) as the one piece of a sequence starting at t = 0
            Profile::Step => PointToPoint::new(Profile::Step, start, target, 0.0)
                .and_then(|m| Sequence::new(0.0, m.into()))
                .map(Trajectory::from),
            Profile::Lspb => PointToPoint::lspb(start, target, duration, duration / 3.0).map(Trajectory::from),
            _ => PointToPoint::new(profile, start, target, duration).map(Trajectory::from),
        }
        .map_err(err)?;
        Ok(Self { kind, start: start.to_vec(), target: target.to_vec(), trajectory, ik: None })
    }

    /// Joint k's reference step [rad or m], the `step` of its tuned design: target − start; for
    /// a via path, P_jk − start_k of the via point farthest from the start (the largest
    /// magnitude, with its sign). 0 when the joint does not move.
    pub fn step(&self, k: usize) -> f64 {
        let s = self.start[k];
        match &self.trajectory {
            Trajectory::Via(v) => {
                v.points().iter().map(|p| p[k] - s).fold(0.0, |a, d| if d.abs() > a.abs() { d } else { a })
            }
            _ => self.target[k] - s,
        }
    }

    /// When the motion starts [s]: `at` for a step, 0 for the others.
    pub fn motion_start(&self) -> f64 {
        kind_at(self.kind)
    }
}

/// How a Cartesian target was solved.
#[derive(Clone, Debug, PartialEq)]
pub struct IkReport {
    /// The frame that reaches the target.
    pub frame: String,
    /// |Δp| at the solution [m].
    pub position_error: f64,
    /// Orientation error angle at the solution [rad] (0 for a position-only target).
    pub orientation_error: f64,
    /// IK iterations over all starts.
    pub iterations: usize,
}

/// A load torque d at each joint, entering as D q̈ + C q̇ + g + d = τ:
/// d_k(t) = 0 before `start`, then torque_k + a_k sin(2π f (t − start)).
#[derive(Clone, Debug, PartialEq)]
pub struct DisturbanceSettings {
    /// Constant part per joint [N·m or N].
    pub torque: Vec<f64>,
    /// When it starts [s].
    pub start: f64,
    /// Sinusoid amplitude per joint [N·m or N].
    pub sine_amplitude: Vec<f64>,
    /// Sinusoid frequency [Hz] (0 when no amplitude is non-zero and none was given).
    pub sine_frequency: f64,
}

impl DisturbanceSettings {
    /// None at all, for `n` joints.
    pub fn zero(n: usize) -> Self {
        Self { torque: vec![0.0; n], start: 0.0, sine_amplitude: vec![0.0; n], sine_frequency: 0.0 }
    }

    /// d_k(t) [N·m or N] (allocation-free).
    #[inline]
    pub fn at(&self, t: f64, joint: usize) -> f64 {
        if t < self.start {
            return 0.0;
        }
        let a = self.sine_amplitude[joint];
        let sine =
            if a != 0.0 { a * (std::f64::consts::TAU * self.sine_frequency * (t - self.start)).sin() } else { 0.0 };
        self.torque[joint] + sine
    }

    /// Whether d is zero at all times.
    pub fn is_zero(&self) -> bool {
        self.torque.iter().chain(&self.sine_amplitude).all(|&x| x == 0.0)
    }
}

/// The payload the scenario welded to its model.
#[derive(Clone, Debug, PartialEq)]
pub struct PayloadSettings {
    /// The frame it is welded to.
    pub frame: String,
    /// Mass [kg].
    pub mass: f64,
    /// Centre of mass in the frame [m].
    pub com: [f64; 3],
}

/// The step time of a step reference (0 for the others).
pub(crate) fn kind_at(kind: ReferenceKind) -> f64 {
    match kind {
        ReferenceKind::Step { at } => at,
        _ => 0.0,
    }
}
