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
    /// initial state and the settings are finite and in range. The scenario reader checks far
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
        for (key, v) in [("initial.q", &self.initial_q), ("initial.qd", &self.initial_qd)] {
            if let Some(k) = v.iter().position(|x| !x.is_finite()) {
                return Err(InputError::new(
                    key,
                    format!("expected finite numbers, found {} for joint {}", v[k], k + 1),
                ));
            }
        }
        self.simulation.check()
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
    /// Errors: `factor` not finite and > 0 (the error names `speed`).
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
        Ok(out)
    }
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
        }
        if self.dt > self.duration {
            return Err(InputError::new(
                "simulation.dt",
                format!("expected dt ≤ duration ({}), found {}", self.duration, self.dt),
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
