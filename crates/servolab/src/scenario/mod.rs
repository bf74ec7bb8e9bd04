//! The scenario file: one TOML file that says what to simulate — the robot, its drives and
//! payload, the controller (gains given or tuned), the reference, the disturbance and the
//! integrator — parsed, validated and resolved into a ready-to-simulate [`Scenario`].
//!
//! Strict, like the DH and drives readers: an unknown key anywhere is an error naming the
//! key and its line and listing the keys allowed there; so is a value of the wrong type or
//! out of range, and every per-joint list is checked against the model's joint count (the
//! error names the key, the expected n and the length found). Errors are
//! [`InputError`]s with the 1-based line and the dotted key path (`controller.tune.omega`);
//! [`load_scenario`] adds the file. Nothing in here panics on any input.
//!
//! # Schema
//!
//! ```toml
//! name = "puma-pd-step"            # optional; default: the file stem
//! model = "builtin:puma560"        # required: builtin:NAME, or a .urdf / DH .toml path relative to this file
//! drives = "drives.toml"           # optional drives file (model::drives), relative to this file
//! gravity = [0.0, 0.0, -9.81]      # optional [m/s²] in the base frame; default: the model's own
//! inertia_check = "default"        # optional: "default" | "strict" | "warn" | "off" (model::inertia)
//!
//! [simulation]
//! duration = 2.0                   # [s] > 0, required
//! dt = 1e-4                        # [s] > 0, ≤ duration: the step (fixed-step methods) or the largest step (adaptive)
//! integrator = "rk4"               # "semi-implicit-euler" | "rk4" | "dormand-prince45" (aliases euler, dopri5, dp45)
//! rtol = 1e-6                      # > 0, adaptive integrator only
//! atol = 1e-9                      # > 0, adaptive integrator only
//! control_rate = 1000.0            # [Hz] > 0, or "continuous" (the controller sampled at every integrator step, dt)
//! record_rate = 1000.0             # [Hz] > 0: how often the trace is sampled
//!
//! [initial]
//! q = [0.0, 0.785, -3.14, 0.0, 0.785, 0.0]   # [rad or m] per joint, within the joint limits
//! qd = 0.0                         # [rad/s or m/s] per joint
//!
//! [controller]
//! type = "pid"                     # "p" | "pd" | "pid" (independent joint) |
//!                                  # "pd-gravity" | "feedforward" | "computed-torque" (model based)
//! derivative = "measurement"       # "measurement" (−K_d θ̇) | "error" (K_d ė, the lecture's PID); p/pd/pid only
//! derivative_filter = 0.0          # [s] ≥ 0: time constant of a first-order filter on the derivative (0: none); p/pd/pid only
//! anti_windup = "clamp"            # "none" | "clamp" | "back-calculation" (type = "pid" only)
//! tracking_time = 0.1              # [s] > 0: back-calculation's T_t (anti_windup = "back-calculation" only)
//! kp = 5.9                         # gains GIVEN, motor side: a number (every joint) or a list per joint;
//! kd = [0.1, 0.1, 0.1, 0.01, 0.01, 0.01]   # V/rad, V·s/rad, V/(rad·s) for DC motors,
//! ki = 2.0                         # N·m/rad, N·m·s/rad, N·m/(rad·s) for torque sources;
//!                                  # "computed-torque": joint-side accelerations K_p [1/s²], K_d [1/s] ≥ 0;
//!                                  # no ki for the model-based types (no integral action)
//!
//! [controller.tune]                # OR gains TUNED (exactly one of: kp/kd/ki given, or this table)
//! omega = 40.0                     # [rad/s] > 0, number or per-joint list, required here
//! zeta = 1.0                       # > 0, number or per-joint list
//! inertia_at = "mean"              # "min" | "mean" | "max": which J_eff over the sampled workspace
//! ki_margin = 10.0                 # > 0: K_i = Routh–Hurwitz bound / ki_margin
//! samples = 1000                   # 1 … 1000000 workspace samples for J_eff
//! seed = 1                         # ≥ 0 seed of the workspace sampler
//!
//! [controller.model]               # model-based types only: the controller's own model of the robot
//! mass_scale = 1.2                 # > 0: every link's mass and inertia × this (the drives stay exact)
//! payload_mass = 0.0               # [kg] ≥ 0: the payload mass the controller believes it carries
//!
//! [reference]
//! type = "step"                    # "step" | "cubic" | "quintic" | "lspb" (alias "trapezoidal") | "via"
//! target = [0.05, 0.8, -3.1, 0.0, 0.8, 0.0]  # [rad or m] per joint (number or list), within the joint limits;
//!                                  # not for "via" (the last of points is its target)
//! at = 0.0                         # [s] ≥ 0: when the step happens ("step" only)
//! duration = 1.0                   # [s] > 0: the move time ("cubic", "quintic", "lspb"), OR max_velocity
//! max_velocity = 1.0               # [rad/s or m/s] > 0, number or per joint: "cubic", "quintic", "lspb": the
//!                                  # shortest move within the limits; "via": each segment's time from its
//!                                  # slowest joint. Exactly one of duration / max_velocity (via: / segment_times)
//! max_acceleration = 4.0           # [rad/s² or m/s²] > 0, number or per joint, with max_velocity only:
//!                                  # required for "lspb", optional for "cubic" and "quintic"
//! blend = 0.3                      # [s] "lspb" with duration only: the blend time, 0 < blend ≤ duration/2
//! points = [[0.3, 0.9, -3.0, 0.0, 0.8, 0.0], [0.5, 1.0, -2.8, 0.0, 0.8, 0.0]]
//!                                  # "via" only, required: the via points after initial.q, one value per joint
//!                                  # each (number or list), within the joint limits
//! segment_times = [1.0, 0.8]       # [s] "via" only, one per point, each ≥ acceleration_time: instead of max_velocity
//! acceleration_time = 0.2          # [s] > 0, "via" only: the blend time around each via point
//!
//! [reference.cartesian]            # INSTEAD of target (not for "via"): a tool pose in the base frame, solved by IK from initial.q
//! position = [0.4, 0.1, 0.3]       # [m], required here
//! rpy = [0.0, 3.14159, 0.0]        # optional [rad], URDF convention R = Rz(yaw) Ry(pitch) Rx(roll); none: position only
//! frame = "link6"                  # the frame that should reach it
//!
//! [disturbance]                    # a load torque d at the joints: D q̈ + C q̇ + g + d = τ
//! torque = 0.0                     # [N·m or N] constant part, number or per-joint list
//! start = 0.0                      # [s] ≥ 0: when it starts (0 before)
//! sine_amplitude = 0.0             # [N·m or N] added sinusoid a sin(2π f (t − start)), number or list
//! sine_frequency = 1.0             # [Hz] > 0, required when an amplitude is non-zero
//!
//! [payload]                        # a rigid body welded to a frame (model::payload::add_payload)
//! mass = 2.0                       # [kg] ≥ 0, required here
//! com = [0.0, 0.0, 0.05]           # [m] centre of mass in the frame
//! inertia = [1e-3, 1e-3, 1e-3]     # [kg·m²] about the com, in the frame: [Ixx, Iyy, Izz] or
//!                                  # [Ixx, Iyy, Izz, Ixy, Iyz, Ixz]
//! frame = "link6"                  # the frame it is welded to
//! ```
//!
//! Integers are accepted wherever a number is expected (`samples` and `seed` must be
//! integers). `inf` and `nan` are rejected. Tables may also be written inline
//! (`simulation = { duration = 1.0 }`) or with dotted keys (`simulation.duration = 1.0`).
//!
//! # DEFAULTS
//!
//! Every default, in one place (the code's copy is [`DEFAULTS`]):
//!
//! | key | default |
//! |---|---|
//! | `name` | the file stem ([`parse_scenario`] without a file: `"scenario"`) |
//! | `drives` | none: the model's own drives |
//! | `gravity` | the model's own ((0, 0, −9.81) m/s² unless its file says otherwise) |
//! | `simulation.duration` | required |
//! | `simulation.dt` | 1e-4 s (the duration, when that is shorter) |
//! | `simulation.integrator` | `"rk4"` |
//! | `simulation.rtol` | 1e-6 |
//! | `simulation.atol` | 1e-9 |
//! | `simulation.control_rate` | 1000 Hz |
//! | `simulation.record_rate` | the control rate (1000 Hz when `"continuous"`) |
//! | `initial.q` | zeros, each moved into its joint's limits (the nearest limit when 0 is outside) |
//! | `initial.qd` | zeros |
//! | `controller.type` | `"pid"` |
//! | `controller.derivative` | `"measurement"` |
//! | `controller.derivative_filter` | 0 s (no filter) |
//! | `controller.anti_windup` | `"clamp"` (no effect without integral action) |
//! | `controller.tracking_time` | √(T_i T_d) when K_d > 0, else T_i (Åström & Hägglund), T_i = K_p/K_i, T_d = K_d/K_p, the smallest over the joints with K_i > 0 |
//! | `controller.kp`, `kd`, `ki` | none (give them, or `[controller.tune]`) |
//! | `controller.tune.omega` | required |
//! | `controller.tune.zeta` | 1 (critically damped) |
//! | `controller.tune.inertia_at` | `"mean"` |
//! | `controller.tune.ki_margin` | 10 |
//! | `controller.tune.samples` | 1000 |
//! | `controller.tune.seed` | 1 |
//! | `controller.model.mass_scale` | 1 (exact masses) |
//! | `controller.model.payload_mass` | the `[payload]` mass (exact); 0 without a `[payload]` |
//! | `reference.type` | `"step"` |
//! | `reference.target` | required (or `[reference.cartesian]`), except for `"via"` |
//! | `reference.at` | 0 s |
//! | `reference.duration` | none: `"cubic"`, `"quintic"` and `"lspb"` need it or `max_velocity` |
//! | `reference.max_velocity` | none: `"via"` needs it or `segment_times` |
//! | `reference.max_acceleration` | none: velocity limits only (`"cubic"`, `"quintic"`); `"lspb"` needs it with `max_velocity` |
//! | `reference.blend` | duration/3 (`"lspb"` with `duration`) |
//! | `reference.points` | required for `"via"` |
//! | `reference.segment_times` | none (`max_velocity` instead) |
//! | `reference.acceleration_time` | 0.2 s |
//! | `reference.cartesian.rpy` | none: a position-only target |
//! | `reference.cartesian.frame` | the model's default tool frame ([`Model::default_tool_frame`]) |
//! | `disturbance.torque` | 0 |
//! | `disturbance.start` | 0 s |
//! | `disturbance.sine_amplitude` | 0 |
//! | `disturbance.sine_frequency` | none (required when an amplitude is non-zero; 0 in [`DisturbanceSettings`] otherwise) |
//! | `payload.mass` | required in `[payload]` |
//! | `payload.com` | [0, 0, 0] |
//! | `payload.inertia` | 0 (a point mass) |
//! | `payload.frame` | the model's default tool frame |
//!
//! # Resolution
//!
//! [`parse_scenario`] does, in order: load the model (with the drives file and gravity),
//! weld the payload to it, read the simulation settings and the initial state (within the
//! limits), give every joint its actuator, resolve the reference (solving the IK for a
//! Cartesian target, from `initial.q`, with the default [`IkOptions`]), then the controller
//! (tuned with [`crate::control::tuning::design`] on the joint's plant) and the disturbance.
//!
//! - **Actuators.** A joint whose drive has K_t and R_a is driven by that [`DcMotor`]
//!   (command in volts); a drive that lacks them is an error naming the joint; a joint with
//!   no drive gets an ideal [`TorqueSource`] (command in N·m), limited by the joint's effort
//!   limit when that is finite. Its tuning plant is J = d_kk, B = 0, K = 1, N = 1.
//! - **Tuning.** Per joint: J_eff's min / mean / max over `samples` configurations
//!   ([`joint::inertia_stats`], with the payload), the plant
//!   [`Plant::from_joint`]`(`[`JointPlant::new`]`(model, k, actuator, d_kk))`, and
//!   [`design`] with ζ, ω, `ki_margin`, the derivative placement of `controller.derivative`
//!   and the design's `step` = the joint's reference step ([`ReferenceSettings::step`]:
//!   target − initial q; for `"via"`, P_jk − initial q_k of the via point farthest from the
//!   initial q, so the design sees the largest excursion; 1 rad when the joint does not
//!   move). `"pid"` takes the design's PID gains, `"pd"` its PD gains, `"p"` its K_p alone.
//! - **Gains given.** `kp` is required (finite, > 0); `kd` for every type but `"p"` (finite;
//!   ≥ 0 for `"computed-torque"`); `ki` for `"pid"` (finite, ≥ 0). A gain the type does not
//!   use is an error.
//! - **Model-based types** ([`crate::control::model_based`]: the laws and their units). Tuned,
//!   `"pd-gravity"` and `"feedforward"` take the design's PD gains (motor side, K_i = 0) and
//!   `"computed-torque"` takes K_p = ω², K_d = 2ζω per joint (joint side, the error dynamics
//!   ë + 2ζω ė + ω² e = 0), keeping the design of the same ζ, ω for reporting. `derivative`,
//!   `derivative_filter`, `anti_windup` and `tracking_time` do not apply to them (an error
//!   naming the key, its line and the types it applies to), nor `[controller.model]` to
//!   P/PD/PID. The controller's own model ([`ControllerSettings::model`]) is the robot
//!   before its payload, every body's mass and inertia × `mass_scale`
//!   ([`scale_masses`]; rotors, friction and motor constants stay exact), plus the payload
//!   it believes in: with a `[payload]`, `payload_mass` on the same frame and centre of mass,
//!   its inertia × payload_mass / mass; without one, a point mass of `payload_mass` at the
//!   origin of the default tool frame. The drives' inverses come from the actuators
//!   ([`DriveInverse::of`]). The controller is built once
//!   ([`ModelBased::new`] at `initial.q`) and its error reported on `controller.type` —
//!   e.g. a joint whose mass-matrix entry is 0 (no link mass nor rotor inertia beyond it)
//!   under feedforward or computed torque.
//! - **Controller type replaced.** [`parse_scenario_as`] / [`load_scenario_as`] resolve the
//!   file with `controller.type` set to another type, as a comparison runs one scenario
//!   under several controllers: the `[controller]` keys that do not apply to that type are
//!   dropped after the TOML is read (ignored, not errors); the rest is checked as usual.
//!   Given gains do not change units: motor-side gains cannot become computed torque's
//!   joint-side ones or back (an error on `controller.kp`: tune them to compare).
//! - **References.** [`ReferenceSettings::trajectory`] is the motion, a
//!   [`crate::trajectory::Trajectory`] from `initial.q`. `"step"`: a [`Sequence`] whose one
//!   [`Profile::Step`] piece jumps to the target at `at`. `"cubic"`, `"quintic"`, `"lspb"`: a
//!   rest-to-rest [`PointToPoint`] move to the target starting at t = 0, of the given
//!   `duration` ([`PointToPoint::new`]; LSPB with [`PointToPoint::lspb`] and the blend), or
//!   the shortest one within `max_velocity` (and `max_acceleration`)
//!   ([`PointToPoint::with_limits`]). `"via"`: a [`ViaPath`] through `points` with blends of
//!   `acceleration_time`, its segments timed by `max_velocity` ([`ViaTiming::MaxVelocity`])
//!   or `segment_times`, ending at rest at the last point (the target). A key that does not
//!   apply to the type is an error naming the key and the types it applies to; an error of
//!   the trajectory's constructor is reported on the key it names, at its line.
//!
//! ```
//! use servolab::scenario::{parse_scenario, ControllerKind, ReferenceKind};
//!
//! # fn main() -> Result<(), servolab::Error> {
//! let text = r#"
//! model = "builtin:puma560"
//! [simulation]
//! duration = 1.0
//! [controller.tune]
//! omega = 40.0
//! [reference]
//! target = [0.02, 0.02, 0.02, 0.0, 0.0, 0.0]
//! "#;
//! let s = parse_scenario(text, std::path::Path::new("."))?;
//! assert_eq!(s.controller.kind, ControllerKind::Pid);
//! assert_eq!(s.reference.kind, ReferenceKind::Step { at: 0.0 });
//! assert_eq!(s.simulation.control_period, Some(1e-3));
//! let d = s.controller.designs[1].as_ref().unwrap(); // joint 2's design, for its 0.02 rad step
//! assert_eq!(s.controller.gains[1], d.pid.gains);
//! # Ok(())
//! # }
//! ```

mod overrides;
mod raw;

pub use overrides::{with_override, NumericKind, NUMERIC_KEYS};

use self::raw::{NumOrStr, PerJoint, RawScenario};
use crate::control::model_based::{DriveInverse, ModelBased};
use crate::control::spec::{tune, Tuning};
use crate::control::tuning::{Derivative, Design, Gains};
use crate::error::{Error, InputError};
use crate::ik::{explain_miss, solve_ik, IkOptions, IkTarget};
use crate::joint;
use crate::model::drives::{load_drives, DrivesFile};
use crate::model::payload::{add_payload, scale_masses};
use crate::model::toml_span::{cut_to_unknown_key, plain, toml_error, Source};
use crate::model::{self, InertiaCheck, JointKind, LoadOptions, Model};
use crate::sim::setup::{kind_at, DEFAULT_ATOL, DEFAULT_CONTROL_RATE, DEFAULT_DT, DEFAULT_RTOL};
use crate::spatial::{rot_rpy, Mat3, Vec3};
use crate::trajectory::{PointToPoint, Profile, Sequence, Trajectory, TrajectoryError, ViaPath, ViaTiming};
use crate::Data;
use std::path::{Path, PathBuf};
use toml::Spanned;

// What a scenario resolves to: the simulator's plain setup and its parts.
pub use crate::actuator::ActuatorSpec;
pub use crate::control::spec::{ControllerKind, ControllerSpec, InertiaAt, ModelError};
pub use crate::control::AntiWindup;
pub use crate::sim::setup::{
    DisturbanceSettings, IkReport, PayloadSettings, ReferenceKind, ReferenceSettings, SimulationSettings,
};
pub use crate::sim::IntegratorKind;

/// A scenario, resolved: the [`Setup`](crate::sim::Setup) a scenario file describes.
pub type Scenario = crate::sim::Setup;

/// The controller settings of a scenario (the [`ControllerSpec`] of its `[controller]`).
pub type ControllerSettings = ControllerSpec;

// ---------------------------------------------------------------------------------------
// Defaults

/// Every default of the schema (the `DEFAULTS` table of the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Defaults {
    /// Name when the text comes from no file.
    pub name: &'static str,
    /// `simulation.dt` [s].
    pub dt: f64,
    /// `simulation.integrator`.
    pub integrator: IntegratorKind,
    /// `simulation.rtol`.
    pub rtol: f64,
    /// `simulation.atol`.
    pub atol: f64,
    /// `simulation.control_rate` [Hz]; also `record_rate` with a continuous controller.
    pub control_rate: f64,
    /// `controller.type`.
    pub controller: ControllerKind,
    /// `controller.derivative`.
    pub derivative: Derivative,
    /// `controller.derivative_filter` [s].
    pub derivative_filter: f64,
    /// `controller.anti_windup`.
    pub anti_windup: AntiWindup,
    /// `controller.tune.zeta`.
    pub zeta: f64,
    /// `controller.tune.inertia_at`.
    pub inertia_at: InertiaAt,
    /// `controller.tune.ki_margin`.
    pub ki_margin: f64,
    /// `controller.tune.samples`.
    pub samples: usize,
    /// `controller.tune.seed`.
    pub seed: u64,
    /// `controller.model.mass_scale` (exact masses).
    pub mass_scale: f64,
    /// `reference.type` and `reference.at`.
    pub reference: ReferenceKind,
    /// `reference.blend` as a fraction of `reference.duration` (LSPB).
    pub blend_fraction: f64,
    /// `reference.acceleration_time` [s] (via paths).
    pub acceleration_time: f64,
    /// `disturbance.torque` and `disturbance.sine_amplitude` (every joint).
    pub disturbance: f64,
    /// `disturbance.start` [s].
    pub disturbance_start: f64,
    /// `payload.com` [m].
    pub payload_com: [f64; 3],
}

/// Most integrator steps one run may take (duration / dt; the fewest an adaptive integrator
/// takes): 10⁴ times the examples' longest runs. A longer run is refused before it starts.
pub const MAX_STEPS: f64 = 1e9;

/// Most integrator steps in one control period (the integrator's `max_steps`): a smaller dt
/// would make the run fail at its first sample.
pub const MAX_STEPS_PER_PERIOD: f64 = 1e6;

/// Most memory the recorded trace may take [bytes] (1 GiB): duration × record_rate samples
/// of 1 + 7 n numbers each.
pub const MAX_TRACE_BYTES: f64 = 1073741824.0;

/// The defaults of the schema.
pub const DEFAULTS: Defaults = Defaults {
    name: "scenario",
    dt: DEFAULT_DT,
    integrator: IntegratorKind::Rk4,
    rtol: DEFAULT_RTOL,
    atol: DEFAULT_ATOL,
    control_rate: DEFAULT_CONTROL_RATE,
    controller: ControllerKind::Pid,
    derivative: Derivative::Measurement,
    derivative_filter: 0.0,
    anti_windup: AntiWindup::Clamp,
    zeta: 1.0,
    inertia_at: InertiaAt::Mean,
    ki_margin: Tuning::DEFAULT_KI_MARGIN,
    samples: Tuning::DEFAULT_SAMPLES,
    seed: Tuning::DEFAULT_SEED,
    mass_scale: 1.0,
    reference: ReferenceKind::Step { at: 0.0 },
    blend_fraction: 1.0 / 3.0,
    acceleration_time: 0.2,
    disturbance: 0.0,
    disturbance_start: 0.0,
    payload_com: [0.0; 3],
};

impl Default for Defaults {
    fn default() -> Self {
        DEFAULTS
    }
}

// ---------------------------------------------------------------------------------------
// Entry points

/// Parses and resolves a scenario from TOML text; relative paths (`model`, `drives`) are
/// taken relative to `base_dir`. The name defaults to `"scenario"` (no file is known).
///
/// Errors: [`Error::Input`] with the key path and the 1-based line (no file: the caller
/// knows it, see [`load_scenario`]) — except errors inside the model or drives file, which
/// name that file and its line; [`Error::Io`] when the model or drives file exists but
/// cannot be read.
pub fn parse_scenario(text: &str, base_dir: &Path) -> Result<Scenario, Error> {
    resolve(text, base_dir, None, None)
}

/// Reads the scenario file at `path` (see [`parse_scenario`]); relative paths in it are
/// taken relative to the file's directory and the name defaults to the file stem. Every
/// error about the scenario names the file.
pub fn load_scenario(path: &Path) -> Result<Scenario, Error> {
    load(path, None)
}

/// [`parse_scenario`] with `controller.type` replaced by `kind` — the same scenario under
/// another controller, as a comparison runs it (see the module docs' *Controller type
/// replaced*). The `[controller]` keys that do not apply to `kind` are ignored here, not
/// errors: `derivative`, `derivative_filter`, `anti_windup`, `tracking_time` and `ki` for a
/// model-based type, `[controller.model]` for P, PD and PID, `kd` for P, `ki`,
/// `anti_windup` and `tracking_time` for PD. Everything else is checked as usual, and gains
/// given for a motor-side type (every type but computed torque) cannot be taken by
/// computed torque, nor the other way round: that is an error naming `controller.kp`
/// (tune them, `[controller.tune]`, to compare).
pub fn parse_scenario_as(text: &str, base_dir: &Path, kind: ControllerKind) -> Result<Scenario, Error> {
    resolve(text, base_dir, None, Some(kind))
}

/// [`load_scenario`] with `controller.type` replaced by `kind` (see [`parse_scenario_as`]).
pub fn load_scenario_as(path: &Path, kind: ControllerKind) -> Result<Scenario, Error> {
    load(path, Some(kind))
}

fn load(path: &Path, kind: Option<ControllerKind>) -> Result<Scenario, Error> {
    let text = crate::error::read_text(path)?;
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let dir = if dir.as_os_str().is_empty() { PathBuf::from(".") } else { dir };
    resolve(&text, &dir, Some(path), kind).map_err(|e| match e {
        Error::Input(e) => Error::Input(e.in_file(path)),
        other => other,
    })
}

// ---------------------------------------------------------------------------------------
// Resolution

/// Where the text is, for errors.
struct Ctx<'a> {
    text: &'a str,
    src: Source<'a>,
}

impl Ctx<'_> {
    /// An error about `key` at the line of `span`.
    fn at<T>(&self, key: &str, msg: impl Into<String>, v: &Spanned<T>) -> InputError {
        self.src.err_at(key, msg, v.span())
    }

    /// An error about `key`, at the line where the table (or key) `path` is written (line 1
    /// when it is not).
    fn at_table(&self, key: &str, msg: impl Into<String>, path: &str) -> InputError {
        InputError::new(key, msg).at_line(table_line(self.text, path))
    }
}

fn resolve(
    text: &str,
    base_dir: &Path,
    file: Option<&Path>,
    as_kind: Option<ControllerKind>,
) -> Result<Scenario, Error> {
    let mut raw: RawScenario = toml::from_str(text).map_err(|e| plain(unknown_key_path(toml_error(text, &e, &[]))))?;
    let cx = Ctx { text, src: Source::new(text) };

    // name
    let name = match &raw.name {
        Some(n) if n.get_ref().trim().is_empty() => return Err(cx.at("name", "expected a non-empty name", n).into()),
        Some(n) => n.get_ref().clone(),
        None => file.and_then(|p| p.file_stem()).map_or(DEFAULTS.name.to_string(), |s| s.to_string_lossy().into()),
    };

    // the model, its drives file and gravity
    let Some(model_spec) = &raw.model else {
        return Err(InputError::new(
            "model",
            "expected a model: model = \"builtin:NAME\" or a .urdf / DH .toml path relative to the scenario file, \
             found none",
        )
        .at_line(1)
        .into());
    };
    let gravity = match &raw.gravity {
        Some(g) => Some(Vec3::from(vec3(&cx, "gravity", g)?)),
        None => None,
    };
    let spec = model_spec.get_ref();
    let spec = if spec.starts_with("builtin:") {
        spec.clone()
    } else {
        existing_file(&cx, "model", "model file", model_spec, base_dir)?.to_string_lossy().into_owned()
    };
    let drives = match &raw.drives {
        Some(d) => Some(existing_file(&cx, "drives", "drives file", d, base_dir)?),
        None => None,
    };
    // read here too, to tell which joints' drives it gives (model::load reports its errors)
    let drives_file = drives.as_deref().map(|p| load_drives(p).unwrap_or_default());
    let inertia_check = match &raw.inertia_check {
        Some(c) => InertiaCheck::parse(c.get_ref()).ok_or_else(|| {
            let names: Vec<&str> = InertiaCheck::ALL.iter().map(|(n, _)| *n).collect();
            cx.at("inertia_check", format!("expected one of {}, found '{}'", names.join(", "), c.get_ref()), c)
        })?,
        None => InertiaCheck::Default,
    };
    let mut model =
        model::load(&spec, &LoadOptions { gravity, drives: drives.clone(), inertia_check }).map_err(|e| match e {
            // errors inside the model's own file name that file; the rest are about the key
            Error::Input(e) if e.file.is_none() => {
                let what = if e.item.is_empty() { e.message } else { format!("{}: {}", e.item, e.message) };
                Error::Input(cx.at("model", what, model_spec))
            }
            other => other,
        })?;
    let n = model.nv();
    if n == 0 {
        return Err(cx
            .at("model", format!("model '{}' has no movable joint to control", model.name()), model_spec)
            .into());
    }

    // payload (before anything reads the inertias); the robot without it for the
    // controller's own model
    let bare = model.clone();
    let (payload, welded) = match &raw.payload {
        Some(p) => {
            let (settings, welded) = payload(&cx, &mut model, p)?;
            (Some(settings), Some(welded))
        }
        None => (None, None),
    };

    let simulation = simulation(&cx, raw.simulation.as_ref(), n)?;

    // initial state
    let (q0, qd0) = match &raw.initial {
        Some(i) => (i.q.as_ref(), i.qd.as_ref()),
        None => (None, None),
    };
    let initial_q = match q0 {
        Some(q) => {
            let q = per_joint(&cx, "initial.q", q, n)?;
            within_limits(&cx, "initial.q", &model, &q, raw.initial.as_ref().and_then(|i| i.q.as_ref()))?;
            q
        }
        None => model.joints().iter().map(|j| 0.0f64.clamp(j.limits.lower, j.limits.upper)).collect(),
    };
    let initial_qd = match qd0 {
        Some(qd) => per_joint(&cx, "initial.qd", qd, n)?,
        None => vec![0.0; n],
    };

    let drives_key = raw.drives.as_ref().zip(drives_file.as_ref());
    let actuators = actuators(&cx, &model, model_spec, drives_key)?;
    let reference = reference(&cx, &model, raw.reference.as_ref(), &initial_q)?;
    // the controller type replaced: the keys that do not apply to it dropped
    let forced = match (as_kind, raw.controller.as_mut()) {
        (Some(kind), Some(c)) => Some(replace_type(&cx, c, kind)?),
        _ => None,
    };
    let robot =
        Robot { model: &model, bare: &bare, payload: welded.as_ref(), actuators: &actuators, initial_q: &initial_q };
    let controller = controller(&cx, &robot, raw.controller.as_ref(), forced, &reference)?;
    let disturbance = disturbance(&cx, raw.disturbance.as_ref(), n)?;

    Ok(Scenario {
        name,
        path: file.map(Path::to_path_buf),
        model,
        simulation,
        initial_q,
        initial_qd,
        actuators,
        controller,
        reference,
        disturbance,
        payload,
    })
}

/// An unknown key (`[controler.tune]` is reported as `controler`, see [`cut_to_unknown_key`]),
/// in the schema's words: "unknown key `controler`; expected one of …".
fn unknown_key_path(e: InputError) -> InputError {
    let mut e = cut_to_unknown_key(e);
    let unknown = e.message.strip_prefix("unknown field `").and_then(|r| r.split('`').next()).map(str::to_string);
    if let Some(key) = unknown {
        e.message = format!("unknown key `{key}`; {}", e.message.split_once(", ").map_or("", |(_, rest)| rest));
        if e.message.ends_with("; ") {
            e.message.truncate(e.message.len() - 2);
        }
    }
    e
}

/// A file named by `key`, relative to `base_dir`, that must exist.
fn existing_file(cx: &Ctx, key: &str, what: &str, v: &Spanned<String>, base_dir: &Path) -> Result<PathBuf, Error> {
    let given = v.get_ref();
    if given.trim().is_empty() {
        return Err(cx.at(key, format!("expected a {what} path, found an empty string"), v).into());
    }
    let path = base_dir.join(given);
    if !path.is_file() {
        let why = if path.exists() { "is not a file" } else { "does not exist" };
        return Err(cx
            .at(
                key,
                format!("{what} '{}' {why} (paths are relative to the scenario file's directory)", path.display()),
                v,
            )
            .into());
    }
    Ok(path)
}

// --- numbers -----------------------------------------------------------------------------

fn finite(cx: &Ctx, key: &str, v: &Spanned<f64>) -> Result<f64, InputError> {
    let x = *v.get_ref();
    if x.is_finite() {
        Ok(x)
    } else {
        Err(cx.at(key, format!("expected a finite number, found {x}"), v))
    }
}

fn positive(cx: &Ctx, key: &str, unit: &str, v: &Spanned<f64>) -> Result<f64, InputError> {
    let x = *v.get_ref();
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(cx.at(key, format!("expected a finite number > 0{unit}, found {x}"), v))
    }
}

fn non_negative(cx: &Ctx, key: &str, unit: &str, v: &Spanned<f64>) -> Result<f64, InputError> {
    let x = *v.get_ref();
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(cx.at(key, format!("expected a finite number ≥ 0{unit}, found {x}"), v))
    }
}

/// A per-joint value as `n` finite numbers.
fn per_joint(cx: &Ctx, key: &str, v: &Spanned<PerJoint>, n: usize) -> Result<Vec<f64>, InputError> {
    let out = match v.get_ref() {
        PerJoint::All(x) => vec![*x; n],
        PerJoint::Each(xs) if xs.len() == n => xs.clone(),
        PerJoint::Each(xs) => {
            return Err(cx.at(
                key,
                format!(
                    "expected {n} values (one per joint of the model) or a single number, found a list of {}",
                    xs.len()
                ),
                v,
            ))
        }
    };
    if let Some((k, x)) = out.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        return Err(cx.at(key, format!("expected finite numbers, found {x} for joint {}", k + 1), v));
    }
    Ok(out)
}

fn vec3(cx: &Ctx, key: &str, v: &Spanned<Vec<f64>>) -> Result<[f64; 3], InputError> {
    match v.get_ref()[..] {
        [x, y, z] if x.is_finite() && y.is_finite() && z.is_finite() => Ok([x, y, z]),
        [_, _, _] => Err(cx.at(key, format!("expected three finite numbers, found {:?}", v.get_ref()), v)),
        _ => Err(cx.at(key, format!("expected 3 numbers [x, y, z], found a list of {}", v.get_ref().len()), v)),
    }
}

/// A string naming one of `options` (name → value).
fn choice<T: Copy>(cx: &Ctx, key: &str, v: &Spanned<String>, options: &[(&str, T)]) -> Result<T, InputError> {
    let s = v.get_ref();
    options.iter().find(|(name, _)| name == s).map(|(_, t)| *t).ok_or_else(|| {
        let names: Vec<String> = options.iter().map(|(n, _)| format!("\"{n}\"")).collect();
        cx.at(key, format!("expected one of {}, found \"{s}\"", names.join(", ")), v)
    })
}

fn integer(cx: &Ctx, key: &str, min: i64, v: &Spanned<i64>) -> Result<i64, InputError> {
    let x = *v.get_ref();
    if x >= min {
        Ok(x)
    } else {
        Err(cx.at(key, format!("expected an integer ≥ {min}, found {x}"), v))
    }
}

fn unit(kind: JointKind) -> &'static str {
    match kind {
        JointKind::Revolute => "rad",
        JointKind::Prismatic => "m",
    }
}

/// Every q_k within joint k's limits; the error names the joint, the value and the limits.
fn within_limits<T>(cx: &Ctx, key: &str, model: &Model, q: &[f64], v: Option<&Spanned<T>>) -> Result<(), InputError> {
    for (k, (j, &x)) in model.joints().iter().zip(q).enumerate() {
        let l = &j.limits;
        if x < l.lower || x > l.upper {
            let u = unit(j.kind);
            let msg = format!(
                "joint {} '{}': expected a value within its limits [{}, {}] {u}, found {x} {u}",
                k + 1,
                j.name,
                l.lower,
                l.upper
            );
            let e = InputError::new(key, msg);
            return Err(match v {
                Some(v) => e.at_line(cx.src.line_of(v.span().start)),
                None => e.at_line(table_line(cx.text, key)),
            });
        }
    }
    Ok(())
}

// --- sections ------------------------------------------------------------------------------

/// `[simulation]` for a model of `n` joints.
fn simulation(cx: &Ctx, raw: Option<&raw::RawSimulation>, n: usize) -> Result<SimulationSettings, InputError> {
    let Some(s) = raw else {
        return Err(InputError::new(
            "simulation.duration",
            "expected a [simulation] table with duration = … [s] > 0, found none",
        )
        .at_line(1));
    };
    let Some(duration) = &s.duration else {
        return Err(cx.at_table(
            "simulation.duration",
            "expected duration = … [s] > 0 in [simulation], found none",
            "simulation",
        ));
    };
    let duration_span = duration.span();
    let duration = positive(cx, "simulation.duration", " [s]", duration)?;
    let dt = match &s.dt {
        Some(v) => {
            let dt = positive(cx, "simulation.dt", " [s]", v)?;
            if dt > duration {
                return Err(cx.at("simulation.dt", format!("expected dt ≤ duration = {duration} s, found {dt} s"), v));
            }
            dt
        }
        None => DEFAULTS.dt.min(duration),
    };
    let integrator = match &s.integrator {
        Some(v) => IntegratorKind::parse(v.get_ref()).ok_or_else(|| {
            cx.at(
                "simulation.integrator",
                format!(
                    "expected one of \"semi-implicit-euler\", \"rk4\", \"dormand-prince45\" (aliases \"euler\", \
                     \"dopri5\", \"dp45\"), found \"{}\"",
                    v.get_ref()
                ),
                v,
            )
        })?,
        None => DEFAULTS.integrator,
    };
    let tol = |key: &str, v: &Option<Spanned<f64>>, default: f64| -> Result<f64, InputError> {
        match v {
            None => Ok(default),
            Some(v) if !integrator.is_adaptive() => Err(cx.at(
                &format!("simulation.{key}"),
                format!(
                    "{key} applies to the adaptive integrator (\"dormand-prince45\") only, found integrator \"{}\"",
                    integrator.name()
                ),
                v,
            )),
            Some(v) => positive(cx, &format!("simulation.{key}"), "", v),
        }
    };
    let rtol = tol("rtol", &s.rtol, DEFAULTS.rtol)?;
    let atol = tol("atol", &s.atol, DEFAULTS.atol)?;
    let control_period = match &s.control_rate {
        None => Some(1.0 / DEFAULTS.control_rate),
        Some(v) => match v.get_ref() {
            NumOrStr::Str(s) if s == "continuous" => None,
            NumOrStr::Num(hz) if hz.is_finite() && *hz > 0.0 => Some(1.0 / hz),
            other => {
                let found = match other {
                    NumOrStr::Num(x) => format!("{x}"),
                    NumOrStr::Str(s) => format!("\"{s}\""),
                };
                return Err(cx.at(
                    "simulation.control_rate",
                    format!("expected a rate [Hz] > 0 or \"continuous\", found {found}"),
                    v,
                ));
            }
        },
    };
    let record_period = match &s.record_rate {
        Some(v) => 1.0 / positive(cx, "simulation.record_rate", " [Hz]", v)?,
        None => control_period.unwrap_or(1.0 / DEFAULTS.control_rate),
    };
    // a run that could never finish, or whose trace would not fit in memory, is refused here
    let span = |v: &Option<Spanned<f64>>| v.as_ref().map_or(duration_span.clone(), |v| v.span());
    let per_period = control_period.map_or(1.0, |p| p / dt);
    if per_period > MAX_STEPS_PER_PERIOD {
        let (key, at) = match (&s.dt, &s.control_rate) {
            (None, Some(rate)) => ("simulation.control_rate", rate.span()),
            _ => ("simulation.dt", span(&s.dt)),
        };
        let msg = format!(
            "expected at most {MAX_STEPS_PER_PERIOD:e} integrator steps per control period (1 / control_rate ÷ dt), \
             found {per_period:.3e}; raise dt or the control rate"
        );
        return Err(cx.src.err_at(key, msg, at));
    }
    let values = 1 + 7 * n;
    let samples = (duration / record_period).ceil() + 2.0;
    let bytes = samples * values as f64 * 8.0;
    if bytes > MAX_TRACE_BYTES {
        let (key, at) = match &s.record_rate {
            Some(rate) if record_period < 1.0 / DEFAULTS.control_rate => ("simulation.record_rate", rate.span()),
            _ => ("simulation.duration", duration_span.clone()),
        };
        let msg = format!(
            "expected a trace of at most 1 GiB, found {samples:.3e} samples (duration × record_rate) of {values} \
             numbers = {:.3e} GiB; shorten the duration or lower the record rate",
            bytes / MAX_TRACE_BYTES
        );
        return Err(cx.src.err_at(key, msg, at));
    }
    let steps = duration / dt;
    if steps > MAX_STEPS {
        let msg = format!(
            "expected at most {MAX_STEPS:e} integrator steps (duration ÷ dt), found {steps:.3e}; shorten the \
             duration or raise dt"
        );
        return Err(cx.src.err_at("simulation.duration", msg, duration_span));
    }
    Ok(SimulationSettings { duration, dt, integrator, rtol, atol, control_period, record_period })
}

/// The payload as welded: what a controller's believed payload is scaled from.
struct Welded {
    /// Index of the frame it is welded to.
    frame: usize,
    /// Mass [kg].
    mass: f64,
    /// Centre of mass in the frame [m].
    com: Vec3,
    /// Inertia about the centre of mass, in the frame [kg·m²].
    inertia: Mat3,
}

fn payload(cx: &Ctx, model: &mut Model, p: &raw::RawPayload) -> Result<(PayloadSettings, Welded), InputError> {
    let Some(mass_v) = &p.mass else {
        return Err(cx.at_table("payload.mass", "expected mass = … [kg] ≥ 0 in [payload], found none", "payload"));
    };
    let mass = finite(cx, "payload.mass", mass_v)?;
    let com = match &p.com {
        Some(c) => vec3(cx, "payload.com", c)?,
        None => DEFAULTS.payload_com,
    };
    let inertia = match &p.inertia {
        None => Mat3::zeros(),
        Some(v) => match v.get_ref()[..] {
            _ if v.get_ref().iter().any(|x| !x.is_finite()) => {
                return Err(cx.at("payload.inertia", "expected finite numbers", v));
            }
            [ixx, iyy, izz] => Mat3::from_diagonal(&Vec3::new(ixx, iyy, izz)),
            [ixx, iyy, izz, ixy, iyz, ixz] => Mat3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz),
            _ => {
                return Err(cx.at(
                    "payload.inertia",
                    format!(
                        "expected 3 numbers [Ixx, Iyy, Izz] or 6 [Ixx, Iyy, Izz, Ixy, Iyz, Ixz], found a list of {}",
                        v.get_ref().len()
                    ),
                    v,
                ))
            }
        },
    };
    let frame = frame_index(cx, model, "payload.frame", p.frame.as_ref(), "payload")?;
    add_payload(model, frame, mass, Vec3::from(com), inertia).map_err(|e| {
        let line = match e.item.as_str() {
            "payload.mass" => Some(mass_v.span()),
            "payload.com" => p.com.as_ref().map(|v| v.span()),
            "payload.inertia" => p.inertia.as_ref().map(|v| v.span()),
            _ => p.frame.as_ref().map(|v| v.span()),
        };
        match line {
            Some(s) => e.at_line(cx.src.line_of(s.start)),
            None => e.at_line(table_line(cx.text, "payload")),
        }
    })?;
    let welded = Welded { frame, mass, com: Vec3::from(com), inertia };
    Ok((PayloadSettings { frame: model.frames()[frame].name.clone(), mass, com }, welded))
}

/// The frame named by `v`, or the model's default tool frame.
fn frame_index(
    cx: &Ctx,
    model: &Model,
    key: &str,
    v: Option<&Spanned<String>>,
    table: &str,
) -> Result<usize, InputError> {
    let Some(v) = v else {
        if model.frames().is_empty() {
            return Err(cx.at_table(key, "expected a frame name; the model has no frames", table));
        }
        return Ok(model.default_tool_frame());
    };
    model.frame_index(v.get_ref()).ok_or_else(|| {
        let names: Vec<&str> = model.frames().iter().map(|f| f.name.as_str()).collect();
        cx.at(
            key,
            format!("expected a frame of model '{}' ({}), found '{}'", model.name(), names.join(", "), v.get_ref()),
            v,
        )
    })
}

fn actuators(
    cx: &Ctx,
    model: &Model,
    model_key: &Spanned<String>,
    drives_key: Option<(&Spanned<String>, &DrivesFile)>,
) -> Result<Vec<ActuatorSpec>, InputError> {
    ActuatorSpec::of_model(model).map_err(|e| {
        // the drive came from the drives file when that names the joint
        let (key, v) = match drives_key {
            Some((dk, file)) if file.get(&e.name).is_some() => ("drives", dk),
            _ => ("model", model_key),
        };
        cx.at(key, e.to_string(), v)
    })
}

/// The `[reference]` keys that apply to some types only: the key, the types it applies to
/// (as written in the error) and what it is for.
const TYPE_KEYS: &[(&str, &[ReferenceKind], &str)] = &[
    ("at", &[ReferenceKind::Step { at: 0.0 }], "the time of the step; the other types start moving at t = 0"),
    (
        "duration",
        &[ReferenceKind::Cubic, ReferenceKind::Quintic, ReferenceKind::Lspb],
        "the move time; a step's time is `at`, a via path is timed by max_velocity or segment_times",
    ),
    (
        "max_velocity",
        &[ReferenceKind::Cubic, ReferenceKind::Quintic, ReferenceKind::Lspb, ReferenceKind::Via],
        "the joint speed limits that set the move time; a step is a jump",
    ),
    (
        "max_acceleration",
        &[ReferenceKind::Cubic, ReferenceKind::Quintic, ReferenceKind::Lspb],
        "with max_velocity, the acceleration limits of the shortest move; a via path's blends take \
         acceleration_time",
    ),
    ("blend", &[ReferenceKind::Lspb], "the blend time of a trapezoidal move of a given duration"),
    ("points", &[ReferenceKind::Via], "the via points of a path; the other types go straight to target"),
    ("segment_times", &[ReferenceKind::Via], "the time of each segment of a via path"),
    ("acceleration_time", &[ReferenceKind::Via], "the blend time around each via point"),
];

/// `"a"`, `"a" or "b"`, `"a", "b" or "c"`.
fn type_list(kinds: &[ReferenceKind]) -> String {
    or_list(kinds.iter().map(|k| k.name()))
}

/// The names quoted: `"a"`, `"a" or "b"`, `"a", "b" or "c"`.
fn or_list<'a>(names: impl Iterator<Item = &'a str>) -> String {
    let names: Vec<String> = names.map(|n| format!("\"{n}\"")).collect();
    match names.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
        _ => names.concat(),
    }
}

/// How a point-to-point move is timed.
enum MoveTiming {
    /// The duration T [s] and, for LSPB, the blend time [s].
    Duration(f64, Option<f64>),
    /// Per-joint limits: velocity, and acceleration when given.
    Limits(Vec<f64>, Option<Vec<f64>>),
}

fn reference(
    cx: &Ctx,
    model: &Model,
    raw: Option<&raw::RawReference>,
    start: &[f64],
) -> Result<ReferenceSettings, InputError> {
    let n = model.nv();
    let Some(r) = raw else {
        return Err(InputError::new(
            "reference",
            "expected a [reference] table with target = [...] (one per joint) or a [reference.cartesian] table, \
             found none",
        )
        .at_line(1));
    };
    let kind = match &r.kind {
        Some(v) => choice(
            cx,
            "reference.type",
            v,
            &[
                ("step", ReferenceKind::Step { at: 0.0 }),
                ("cubic", ReferenceKind::Cubic),
                ("quintic", ReferenceKind::Quintic),
                ("lspb", ReferenceKind::Lspb),
                ("trapezoidal", ReferenceKind::Lspb),
                ("via", ReferenceKind::Via),
            ],
        )?,
        None => DEFAULTS.reference,
    };
    let type_of = |k: ReferenceKind| std::mem::discriminant(&k);

    // keys of another type: the first one written is the error (spans in TYPE_KEYS's order)
    let spans = [
        r.at.as_ref().map(Spanned::span),
        r.duration.as_ref().map(Spanned::span),
        r.max_velocity.as_ref().map(Spanned::span),
        r.max_acceleration.as_ref().map(Spanned::span),
        r.blend.as_ref().map(Spanned::span),
        r.points.as_ref().map(Spanned::span),
        r.segment_times.as_ref().map(Spanned::span),
        r.acceleration_time.as_ref().map(Spanned::span),
    ];
    let misplaced = TYPE_KEYS
        .iter()
        .zip(spans)
        .filter_map(|(entry, span)| span.map(|span| (entry, span)))
        .filter(|((_, kinds, _), _)| !kinds.iter().any(|k| type_of(*k) == type_of(kind)))
        .min_by_key(|(_, span)| span.start);
    if let Some(((key, kinds, what), span)) = misplaced {
        return Err(cx.src.err_at(
            &format!("reference.{key}"),
            format!("{key} applies to type = {} only ({what}), found type \"{}\"", type_list(kinds), kind.name()),
            span,
        ));
    }

    let profile = match kind {
        ReferenceKind::Step { .. } => Profile::Step,
        ReferenceKind::Cubic => Profile::Cubic,
        ReferenceKind::Quintic => Profile::Quintic,
        ReferenceKind::Lspb => Profile::Lspb,
        // (no file names a program)
        ReferenceKind::Via | ReferenceKind::Program => return via(cx, model, r, start),
    };

    // the move's timing (before the target: an IK solve takes longer than these checks)
    let timing = match profile {
        Profile::Step => None,
        _ => Some(move_timing(cx, r, kind, n)?),
    };
    let kind = match kind {
        ReferenceKind::Step { .. } => ReferenceKind::Step {
            at: match &r.at {
                Some(v) => non_negative(cx, "reference.at", " [s]", v)?,
                None => kind_at(DEFAULTS.reference),
            },
        },
        other => other,
    };

    let (target, ik) = match (&r.target, &r.cartesian) {
        (Some(t), Some(_)) => {
            return Err(cx.at(
                "reference.target",
                format!(
                "expected either target = [...] or a [reference.cartesian] table, found both (the table at line {})",
                table_line(cx.text, "reference.cartesian")
            ),
                t,
            ))
        }
        (None, None) => {
            return Err(cx.at_table(
                "reference.target",
                "expected target = [...] (one per joint) or a [reference.cartesian] table, found neither",
                "reference",
            ))
        }
        (Some(t), None) => {
            let q = per_joint(cx, "reference.target", t, n)?;
            within_limits(cx, "reference.target", model, &q, Some(t))?;
            (q, None)
        }
        (None, Some(c)) => {
            let (q, report) = cartesian(cx, model, c, start)?;
            (q, Some(report))
        }
    };

    let built = match timing {
        // a step: the jump (duration 0) as the one piece of a sequence starting at `at`
        None => PointToPoint::new(Profile::Step, start, &target, 0.0)
            .and_then(|m| Sequence::new(kind_at(kind), m.into()))
            .map(Trajectory::from),
        Some(MoveTiming::Duration(t, Some(blend))) => {
            PointToPoint::lspb(start, &target, t, blend).map(Trajectory::from)
        }
        Some(MoveTiming::Duration(t, None)) => PointToPoint::new(profile, start, &target, t).map(Trajectory::from),
        Some(MoveTiming::Limits(v, a)) => {
            PointToPoint::with_limits(profile, start, &target, &v, a.as_deref()).map(Trajectory::from)
        }
    };
    let trajectory = built.map_err(|e| trajectory_error(cx, r, e))?;
    Ok(ReferenceSettings { kind, start: start.to_vec(), target, trajectory, ik })
}

/// A per-joint limit (`reference.max_velocity`, `reference.max_acceleration`): `n` values > 0.
fn per_joint_limit(cx: &Ctx, key: &str, unit: &str, v: &Spanned<PerJoint>, n: usize) -> Result<Vec<f64>, InputError> {
    let xs = per_joint(cx, key, v, n)?;
    match xs.iter().enumerate().find(|(_, x)| **x <= 0.0) {
        Some((k, x)) => Err(cx.at(key, format!("expected values > 0 {unit}, found {x} for joint {}", k + 1), v)),
        None => Ok(xs),
    }
}

/// The timing of a cubic, quintic or LSPB move: duration (and blend), or the limits.
fn move_timing(cx: &Ctx, r: &raw::RawReference, kind: ReferenceKind, n: usize) -> Result<MoveTiming, InputError> {
    let name = kind.name();
    match (&r.duration, &r.max_velocity) {
        (Some(d), Some(v)) => Err(cx.at(
            "reference.duration",
            format!(
                "expected either duration (the move time) or max_velocity (the shortest move within the limits), \
                 found both (max_velocity at line {})",
                cx.src.line_of(v.span().start)
            ),
            d,
        )),
        (None, None) => Err(cx.at_table(
            "reference.duration",
            format!(
                "expected duration = … [s] > 0 or max_velocity = … [rad/s or m/s] > 0 for type = \"{name}\", \
                 found neither"
            ),
            "reference",
        )),
        (Some(d), None) => {
            if let Some(a) = &r.max_acceleration {
                return Err(cx.at(
                    "reference.max_acceleration",
                    "max_acceleration applies with max_velocity only (the shortest move within the limits); \
                     with duration the move time is given",
                    a,
                ));
            }
            let t = positive(cx, "reference.duration", " [s]", d)?;
            let blend = match &r.blend {
                Some(b) => {
                    let x = *b.get_ref();
                    if !(x.is_finite() && x > 0.0 && x <= t / 2.0) {
                        return Err(cx.at(
                            "reference.blend",
                            format!("expected 0 < blend ≤ duration/2 = {} s, found {x} s", t / 2.0),
                            b,
                        ));
                    }
                    Some(x)
                }
                None if kind == ReferenceKind::Lspb => Some(t * DEFAULTS.blend_fraction),
                None => None,
            };
            Ok(MoveTiming::Duration(t, blend))
        }
        (None, Some(v)) => {
            if let Some(b) = &r.blend {
                return Err(cx.at(
                    "reference.blend",
                    "blend applies with duration only; with max_velocity and max_acceleration the limits set the \
                     blend time",
                    b,
                ));
            }
            let vmax = per_joint_limit(cx, "reference.max_velocity", "[rad/s or m/s]", v, n)?;
            let amax = match &r.max_acceleration {
                Some(a) => Some(per_joint_limit(cx, "reference.max_acceleration", "[rad/s² or m/s²]", a, n)?),
                None if kind == ReferenceKind::Lspb => {
                    return Err(cx.at(
                        "reference.max_acceleration",
                        "expected max_acceleration = … [rad/s² or m/s²] > 0 with max_velocity for type = \"lspb\" \
                         (a trapezoid needs both limits), found none",
                        v,
                    ))
                }
                None => None,
            };
            Ok(MoveTiming::Limits(vmax, amax))
        }
    }
}

/// A via path: `points` from `start`, timed by `max_velocity` or `segment_times`.
fn via(cx: &Ctx, model: &Model, r: &raw::RawReference, start: &[f64]) -> Result<ReferenceSettings, InputError> {
    let n = model.nv();
    if let Some(t) = &r.target {
        return Err(cx.at(
            "reference.target",
            "target does not apply to type = \"via\": the last of points is the target",
            t,
        ));
    }
    if r.cartesian.is_some() {
        let table = "reference.cartesian";
        return Err(cx.at_table(
            table,
            "[reference.cartesian] does not apply to type = \"via\": the via points are joint angles \
             (points = [[...], ...], one value per joint)",
            table,
        ));
    }
    let Some(points_v) = &r.points else {
        return Err(cx.at_table(
            "reference.points",
            "expected points = [[...], ...] for type = \"via\" (the via points after initial.q, one value per \
             joint each), found none",
            "reference",
        ));
    };
    if points_v.get_ref().is_empty() {
        return Err(cx.at("reference.points", "expected at least one via point, found an empty list", points_v));
    }
    let mut points = Vec::with_capacity(points_v.get_ref().len());
    for (j, p) in points_v.get_ref().iter().enumerate() {
        let key = format!("reference.points[{j}]");
        let q = per_joint(cx, &key, p, n)?;
        within_limits(cx, &key, model, &q, Some(p))?;
        points.push(q);
    }
    let acceleration_time = match &r.acceleration_time {
        Some(v) => positive(cx, "reference.acceleration_time", " [s]", v)?,
        None => DEFAULTS.acceleration_time,
    };
    let timing = match (&r.max_velocity, &r.segment_times) {
        (Some(v), Some(t)) => {
            return Err(cx.at(
                "reference.max_velocity",
                format!(
                    "expected either max_velocity (segment times from the slowest joint) or segment_times, found \
                     both (segment_times at line {})",
                    cx.src.line_of(t.span().start)
                ),
                v,
            ))
        }
        (None, None) => {
            return Err(cx.at_table(
                "reference.max_velocity",
                "expected max_velocity = … [rad/s or m/s] > 0 or segment_times = [...] [s] for type = \"via\", \
                 found neither",
                "reference",
            ))
        }
        (Some(v), None) => {
            ViaTiming::MaxVelocity(per_joint_limit(cx, "reference.max_velocity", "[rad/s or m/s]", v, n)?)
        }
        (None, Some(t)) => {
            let times = t.get_ref();
            if times.len() != points.len() {
                return Err(cx.at(
                    "reference.segment_times",
                    format!("expected {} values (one per via point), found a list of {}", points.len(), times.len()),
                    t,
                ));
            }
            if let Some((j, x)) = times.iter().enumerate().find(|(_, x)| !(x.is_finite() && **x >= acceleration_time)) {
                return Err(cx.at(
                    "reference.segment_times",
                    format!(
                        "expected times ≥ acceleration_time = {acceleration_time} s (finite), found {x} s for \
                         segment {} (to points[{j}])",
                        j + 1
                    ),
                    t,
                ));
            }
            ViaTiming::SegmentTimes(times.clone())
        }
    };
    let path = ViaPath::new(start, &points, &timing, acceleration_time).map_err(|e| trajectory_error(cx, r, e))?;
    let target = points.last().cloned().unwrap_or_else(|| start.to_vec());
    Ok(ReferenceSettings { kind: ReferenceKind::Via, start: start.to_vec(), target, trajectory: path.into(), ik: None })
}

/// A trajectory constructor's error, about the `[reference]` key its message names
/// (`max_velocity[2]: …` → `reference.max_velocity`, `points[1]…` → `reference.points[1]`), at
/// that key's line (the table's when the key is not written).
fn trajectory_error(cx: &Ctx, r: &raw::RawReference, e: TrajectoryError) -> InputError {
    let msg = e.0;
    let name: String = msg.chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect();
    let index: Option<usize> =
        msg[name.len()..].strip_prefix('[').and_then(|rest| rest.split(']').next()).and_then(|i| i.parse().ok());
    let (key, span) = match name.as_str() {
        "duration" => (name, r.duration.as_ref().map(Spanned::span)),
        "blend" => (name, r.blend.as_ref().map(Spanned::span)),
        "max_velocity" => (name, r.max_velocity.as_ref().map(Spanned::span)),
        "max_acceleration" => (name, r.max_acceleration.as_ref().map(Spanned::span)),
        "segment_times" => (name, r.segment_times.as_ref().map(Spanned::span)),
        "acceleration_time" => (name, r.acceleration_time.as_ref().map(Spanned::span)),
        "q1" => ("target".to_string(), r.target.as_ref().map(Spanned::span)),
        "points" => match (index, &r.points) {
            (Some(j), Some(p)) if j < p.get_ref().len() => (format!("points[{j}]"), Some(p.get_ref()[j].span())),
            (_, p) => (name, p.as_ref().map(Spanned::span)),
        },
        // q0 is initial.q, checked before: anything else is about the table
        _ => return cx.at_table("reference", msg, "reference"),
    };
    let key = format!("reference.{key}");
    match span {
        Some(s) => cx.src.err_at(&key, msg, s),
        None => cx.at_table(&key, msg, "reference"),
    }
}

fn cartesian(
    cx: &Ctx,
    model: &Model,
    c: &raw::RawCartesian,
    start: &[f64],
) -> Result<(Vec<f64>, IkReport), InputError> {
    let table = "reference.cartesian";
    let Some(pos) = &c.position else {
        return Err(cx.at_table(
            "reference.cartesian.position",
            "expected position = [x, y, z] [m] in [reference.cartesian], found none",
            table,
        ));
    };
    let position = Vec3::from(vec3(cx, "reference.cartesian.position", pos)?);
    let orientation = match &c.rpy {
        Some(v) => {
            let [r, p, y] = vec3(cx, "reference.cartesian.rpy", v)?;
            Some(rot_rpy(r, p, y))
        }
        None => None,
    };
    let frame = frame_index(cx, model, "reference.cartesian.frame", c.frame.as_ref(), table)?;
    let mut data = Data::new(model);
    let target = IkTarget { position, orientation };
    let sol = solve_ik(model, &mut data, frame, &target, start, &IkOptions::default())
        .map_err(|e| cx.at_table(table, format!("{}: {}", e.item, e.message), table))?;
    let frame_name = model.frames()[frame].name.clone();
    if !sol.reached {
        let why = explain_miss(model, &mut data, frame, &target, &sol, &IkOptions::default())
            .map_or_else(|e| format!("{}: {}", e.item, e.message), |m| m.to_string());
        return Err(cx.at_table(table, format!("the target cannot be reached: {why}"), table));
    }
    let report = IkReport {
        frame: frame_name,
        position_error: sol.position_error,
        orientation_error: sol.orientation_error,
        iterations: sol.iterations,
    };
    Ok((sol.q, report))
}

/// What the controller is made for: the robot as simulated, the same robot before its
/// payload (the start of a model-based controller's own model), the payload as welded, the
/// actuators and the initial state.
struct Robot<'a> {
    model: &'a Model,
    bare: &'a Model,
    payload: Option<&'a Welded>,
    actuators: &'a [ActuatorSpec],
    initial_q: &'a [f64],
}

/// The `controller.type` names and their kinds.
const CONTROLLER_TYPES: [(&str, ControllerKind); 6] = [
    ("p", ControllerKind::P),
    ("pd", ControllerKind::Pd),
    ("pid", ControllerKind::Pid),
    ("pd-gravity", ControllerKind::PdGravity),
    ("feedforward", ControllerKind::Feedforward),
    ("computed-torque", ControllerKind::ComputedTorque),
];

/// The `[controller]` keys of the independent-joint types only: the key, the types it
/// applies to and what it is for.
const PID_KEYS: &[(&str, &[ControllerKind], &str)] = &[
    (
        "derivative",
        &[ControllerKind::P, ControllerKind::Pd, ControllerKind::Pid],
        "where the PID's derivative acts; the model-based laws fix theirs: −K_d q̇ for pd-gravity, K_d ė for \
         feedforward and computed-torque",
    ),
    (
        "derivative_filter",
        &[ControllerKind::P, ControllerKind::Pd, ControllerKind::Pid],
        "a filter on the PID's derivative; the model-based laws use q̇ and the reference's q̇_d as they are",
    ),
    ("anti_windup", &[ControllerKind::Pid], "no integral to wind up"),
    ("tracking_time", &[ControllerKind::Pid], "back-calculation's anti-windup time; no integral to wind up"),
];

/// The model-based types, for errors.
const MODEL_BASED: &[ControllerKind] =
    &[ControllerKind::PdGravity, ControllerKind::Feedforward, ControllerKind::ComputedTorque];

/// `"a"`, `"a" or "b"`, `"a", "b" or "c"` of controller types.
fn controller_list(kinds: &[ControllerKind]) -> String {
    or_list(kinds.iter().map(|k| k.name()))
}

fn controller_kind(cx: &Ctx, v: &Spanned<String>) -> Result<ControllerKind, InputError> {
    choice(cx, "controller.type", v, &CONTROLLER_TYPES)
}

/// `controller.type` replaced by `kind` ([`parse_scenario_as`]): the keys that do not apply
/// to `kind` are dropped from `c`. Gains given for a motor-side type cannot be taken by
/// computed torque (joint-side accelerations), nor the other way round.
fn replace_type(cx: &Ctx, c: &mut raw::RawController, kind: ControllerKind) -> Result<ControllerKind, InputError> {
    let written = match &c.kind {
        Some(v) => controller_kind(cx, v)?,
        None => DEFAULTS.controller,
    };
    let ct = ControllerKind::ComputedTorque;
    if let (Some(kp), None) = (&c.kp, &c.tune) {
        if (written == ct) != (kind == ct) {
            let (from, to) = if written == ct {
                (
                    "joint-side accelerations K_p [1/s²], K_d [1/s]",
                    "motor-side gains (V/rad, V·s/rad; N·m/rad for torque sources)",
                )
            } else {
                (
                    "motor-side (V/rad, V·s/rad; N·m/rad for torque sources)",
                    "joint-side accelerations K_p = ω² [1/s²], K_d = 2ζω [1/s]",
                )
            };
            return Err(cx.at(
                "controller.kp",
                format!(
                    "the gains are given for type = \"{}\", {from}; type = \"{}\" takes {to}: tune the gains \
                     ([controller.tune] with omega = …) to run this scenario under both",
                    written.name(),
                    kind.name()
                ),
                kp,
            ));
        }
    }
    match kind {
        ControllerKind::P | ControllerKind::Pd | ControllerKind::Pid => {
            c.model = None;
            if kind == ControllerKind::P {
                c.kd = None;
            }
            if kind != ControllerKind::Pid {
                (c.ki, c.anti_windup, c.tracking_time) = (None, None, None);
            }
        }
        _ => (c.derivative, c.derivative_filter, c.anti_windup, c.tracking_time, c.ki) = (None, None, None, None, None),
    }
    Ok(kind)
}

fn controller(
    cx: &Ctx,
    robot: &Robot,
    raw: Option<&raw::RawController>,
    forced: Option<ControllerKind>,
    reference: &ReferenceSettings,
) -> Result<ControllerSettings, InputError> {
    let model = robot.model;
    let n = model.nv();
    let neither = || {
        cx.at_table(
            "controller",
            "expected gains (kp = …, kd = …, ki = …) or a [controller.tune] table (omega = …), found neither",
            "controller",
        )
    };
    let Some(c) = raw else { return Err(neither()) };
    let kind = match (forced, &c.kind) {
        (Some(k), _) => k,
        (None, Some(v)) => controller_kind(cx, v)?,
        (None, None) => DEFAULTS.controller,
    };

    // keys of the other family: the first one written is the error
    if kind.is_model_based() {
        let spans = [
            c.derivative.as_ref().map(Spanned::span),
            c.derivative_filter.as_ref().map(Spanned::span),
            c.anti_windup.as_ref().map(Spanned::span),
            c.tracking_time.as_ref().map(Spanned::span),
        ];
        let misplaced = PID_KEYS
            .iter()
            .zip(spans)
            .filter_map(|(entry, span)| span.map(|s| (entry, s)))
            .min_by_key(|(_, s)| s.start);
        if let Some(((key, kinds, what), span)) = misplaced {
            return Err(cx.src.err_at(
                &format!("controller.{key}"),
                format!(
                    "{key} applies to type = {} only ({what}), found type \"{}\"",
                    controller_list(kinds),
                    kind.name()
                ),
                span,
            ));
        }
    } else if c.model.is_some() {
        let table = "controller.model";
        return Err(cx.at_table(
            table,
            format!(
                "[controller.model] applies to type = {} only (the model a model-based law computes with; P, PD \
                 and PID use none), found type \"{}\"",
                controller_list(MODEL_BASED),
                kind.name()
            ),
            table,
        ));
    }

    let derivative = match &c.derivative {
        Some(v) => choice(
            cx,
            "controller.derivative",
            v,
            &[("measurement", Derivative::Measurement), ("error", Derivative::Error)],
        )?,
        None => DEFAULTS.derivative,
    };
    let derivative_filter = match &c.derivative_filter {
        Some(v) => non_negative(cx, "controller.derivative_filter", " [s]", v)?,
        None => DEFAULTS.derivative_filter,
    };

    // gains: given or tuned, exactly one
    let given = [("kp", &c.kp), ("kd", &c.kd), ("ki", &c.ki)];
    let first_given = given.iter().find_map(|(k, v)| v.as_ref().map(|v| (*k, v)));
    let (gains, designs) = match (first_given, &c.tune) {
        (Some((k, v)), Some(_)) => {
            return Err(cx.at(
                &format!("controller.{k}"),
                format!(
                "expected either gains (kp, kd, ki) or a [controller.tune] table, found both (the table at line {})",
                table_line(cx.text, "controller.tune")
            ),
                v,
            ))
        }
        (None, None) => return Err(neither()),
        (Some(_), None) => (given_gains(cx, c, kind, n)?, vec![None; n]),
        (None, Some(t)) => tuned_gains(cx, model, t, kind, derivative, robot.actuators, reference)?,
    };

    // anti-windup
    let tracking = c.tracking_time.as_ref();
    let anti_windup = match &c.anti_windup {
        None => DEFAULTS.anti_windup,
        Some(v) => {
            let which = choice(cx, "controller.anti_windup", v, &[("none", 0), ("clamp", 1), ("back-calculation", 2)])?;
            if kind != ControllerKind::Pid {
                return Err(cx.at(
                    "controller.anti_windup",
                    format!(
                        "anti_windup applies to type = \"pid\" only (no integral to wind up), found type \"{}\"",
                        kind.name()
                    ),
                    v,
                ));
            }
            match which {
                0 => AntiWindup::None,
                1 => AntiWindup::Clamp,
                _ => {
                    let tracking_time = match tracking {
                        Some(t) => positive(cx, "controller.tracking_time", " [s]", t)?,
                        None => default_tracking_time(&gains).ok_or_else(|| {
                            cx.at(
                                "controller.tracking_time",
                                "expected tracking_time = … [s] > 0: no joint has K_i > 0 and K_p > 0 to take \
                                 the default √(T_i T_d) from",
                                v,
                            )
                        })?,
                    };
                    AntiWindup::BackCalculation { tracking_time }
                }
            }
        }
    };
    if let (Some(t), false) = (tracking, matches!(anti_windup, AntiWindup::BackCalculation { .. })) {
        return Err(cx.at(
            "controller.tracking_time",
            "tracking_time applies to anti_windup = \"back-calculation\" only",
            t,
        ));
    }

    // a model-based law: its own model, and the controller built once to check it
    let (controller_model, model_error) = match kind.is_model_based() {
        false => (None, ModelError { mass_scale: 1.0, payload_mass: robot.payload.map_or(0.0, |p| p.mass) }),
        true => {
            let (m, error) = controller_model(cx, robot, c.model.as_ref())?;
            let drives = robot.actuators.iter().map(DriveInverse::of).collect();
            ModelBased::new(kind, m.clone(), drives, gains.clone(), robot.initial_q).map_err(|e| {
                let msg = format!("{}: {}", e.item, e.message);
                match &c.kind {
                    Some(v) => cx.at("controller.type", msg, v),
                    None => cx.at_table("controller.type", msg, "controller"),
                }
            })?;
            (Some(m), error)
        }
    };
    Ok(ControllerSpec {
        kind,
        derivative,
        derivative_filter,
        anti_windup,
        gains,
        designs,
        model: controller_model,
        model_error,
    })
}

/// A model-based controller's model (`[controller.model]`): the robot before its payload,
/// every body's mass and inertia × `mass_scale` ([`scale_masses`]), plus the payload it
/// believes it carries — `payload_mass` on the scenario's payload frame and centre of mass,
/// its inertia × payload_mass / mass (a point mass when the scenario's payload has no mass),
/// or, without a `[payload]`, a point mass at the origin of the default tool frame.
fn controller_model(
    cx: &Ctx,
    robot: &Robot,
    raw: Option<&raw::RawControllerModel>,
) -> Result<(Model, ModelError), InputError> {
    let table = "controller.model";
    let scale_v = raw.and_then(|m| m.mass_scale.as_ref());
    let mass_scale = match scale_v {
        Some(v) => positive(cx, "controller.model.mass_scale", "", v)?,
        None => DEFAULTS.mass_scale,
    };
    let payload_v = raw.and_then(|m| m.payload_mass.as_ref());
    let payload_mass = match payload_v {
        Some(v) => non_negative(cx, "controller.model.payload_mass", " [kg]", v)?,
        None => robot.payload.map_or(0.0, |p| p.mass),
    };
    let mut m = robot.bare.clone();
    scale_masses(&mut m, mass_scale).map_err(|e| match scale_v {
        Some(v) => cx.at("controller.model.mass_scale", e.message, v),
        None => cx.at_table("controller.model.mass_scale", e.message, table),
    })?;
    let believed = match robot.payload {
        Some(p) => {
            let ratio = if p.mass > 0.0 { payload_mass / p.mass } else { 0.0 };
            Some((p.frame, p.com, p.inertia * ratio))
        }
        None if payload_mass > 0.0 => Some((m.default_tool_frame(), Vec3::zeros(), Mat3::zeros())),
        None => None,
    };
    if let Some((frame, com, inertia)) = believed {
        add_payload(&mut m, frame, payload_mass, com, inertia).map_err(|e| {
            let msg = format!("the believed payload: {}: {}", e.item, e.message);
            match payload_v {
                Some(v) => cx.at("controller.model.payload_mass", msg, v),
                None => cx.at_table("controller.model.payload_mass", msg, table),
            }
        })?;
    }
    Ok((m, ModelError { mass_scale, payload_mass }))
}

/// Åström & Hägglund's T_t = √(T_i T_d) (T_i when there is no derivative), smallest over
/// the joints with integral action.
fn default_tracking_time(gains: &[Gains]) -> Option<f64> {
    gains
        .iter()
        .filter(|g| g.ki > 0.0 && g.kp > 0.0)
        .map(|g| {
            let ti = g.kp / g.ki;
            let td = g.kd / g.kp;
            if td > 0.0 {
                (ti * td).sqrt()
            } else {
                ti
            }
        })
        .filter(|t| t.is_finite() && *t > 0.0)
        .reduce(f64::min)
}

fn given_gains(cx: &Ctx, c: &raw::RawController, kind: ControllerKind, n: usize) -> Result<Vec<Gains>, InputError> {
    let Some(kp_v) = &c.kp else {
        return Err(cx.at_table("controller.kp", "expected kp = … (gains given without K_p)", "controller"));
    };
    let kp = per_joint(cx, "controller.kp", kp_v, n)?;
    if let Some((k, x)) = kp.iter().enumerate().find(|(_, x)| **x <= 0.0) {
        return Err(cx.at(
            "controller.kp",
            format!("expected K_p > 0 for every joint, found {x} for joint {}", k + 1),
            kp_v,
        ));
    }
    let opt = |key: &str, v: &Option<Spanned<PerJoint>>, used: bool| -> Result<Vec<f64>, InputError> {
        let full = format!("controller.{key}");
        match (v, used) {
            (Some(v), false) => Err(cx.at(
                &full,
                match kind.is_model_based() {
                    true => format!(
                        "type = \"{}\" has no {key} (no integral action: a model-based law holds the error with \
                         kp and kd); use type = \"pid\", or remove {key}",
                        kind.name()
                    ),
                    false => {
                        format!("type = \"{}\" has no {key}; use a type that has it, or remove {key}", kind.name())
                    }
                },
                v,
            )),
            (Some(v), true) => per_joint(cx, &full, v, n),
            (None, false) => Ok(vec![0.0; n]),
            (None, true) => Err(cx.at_table(
                &full,
                format!("expected {key} = … for type = \"{}\", found none", kind.name()),
                "controller",
            )),
        }
    };
    let kd = opt("kd", &c.kd, kind != ControllerKind::P)?;
    let ki = opt("ki", &c.ki, kind == ControllerKind::Pid)?;
    let ct = kind == ControllerKind::ComputedTorque;
    if let (true, Some(v), Some((k, x))) = (ct, &c.kd, kd.iter().enumerate().find(|(_, x)| **x < 0.0)) {
        return Err(cx.at(
            "controller.kd",
            format!("expected K_d ≥ 0 for every joint (type = \"{}\"), found {x} for joint {}", kind.name(), k + 1),
            v,
        ));
    }
    if let (Some(v), Some((k, x))) = (&c.ki, ki.iter().enumerate().find(|(_, x)| **x < 0.0)) {
        return Err(cx.at(
            "controller.ki",
            format!("expected K_i ≥ 0 for every joint, found {x} for joint {}", k + 1),
            v,
        ));
    }
    Ok((0..n).map(|k| Gains { kp: kp[k], kd: kd[k], ki: ki[k] }).collect())
}

type Tuned = (Vec<Gains>, Vec<Option<Design>>);

fn tuned_gains(
    cx: &Ctx,
    model: &Model,
    t: &raw::RawTune,
    kind: ControllerKind,
    derivative: Derivative,
    actuators: &[ActuatorSpec],
    reference: &ReferenceSettings,
) -> Result<Tuned, InputError> {
    let n = model.nv();
    let table = "controller.tune";
    let Some(omega_v) = &t.omega else {
        return Err(cx.at_table(
            "controller.tune.omega",
            "expected omega = … [rad/s] > 0 (a number or one per joint) in [controller.tune], found none",
            table,
        ));
    };
    let all_positive = |key: &str, v: &Spanned<PerJoint>| -> Result<Vec<f64>, InputError> {
        let xs = per_joint(cx, key, v, n)?;
        match xs.iter().enumerate().find(|(_, x)| **x <= 0.0) {
            Some((k, x)) => Err(cx.at(key, format!("expected values > 0, found {x} for joint {}", k + 1), v)),
            None => Ok(xs),
        }
    };
    let omega = all_positive("controller.tune.omega", omega_v)?;
    let zeta = match &t.zeta {
        Some(v) => all_positive("controller.tune.zeta", v)?,
        None => vec![DEFAULTS.zeta; n],
    };
    let inertia_at = match &t.inertia_at {
        Some(v) => choice(
            cx,
            "controller.tune.inertia_at",
            v,
            &[("min", InertiaAt::Min), ("mean", InertiaAt::Mean), ("max", InertiaAt::Max)],
        )?,
        None => DEFAULTS.inertia_at,
    };
    let ki_margin = match &t.ki_margin {
        Some(v) => positive(cx, "controller.tune.ki_margin", "", v)?,
        None => DEFAULTS.ki_margin,
    };
    let samples = match &t.samples {
        Some(v) => {
            let n = integer(cx, "controller.tune.samples", 1, v)?;
            if n > joint::MAX_SAMPLES as i64 {
                let msg = format!("expected an integer from 1 to at most {}, found {n}", joint::MAX_SAMPLES);
                return Err(cx.at("controller.tune.samples", msg, v));
            }
            n as usize
        }
        None => DEFAULTS.samples,
    };
    let seed = match &t.seed {
        Some(v) => integer(cx, "controller.tune.seed", 0, v)? as u64,
        None => DEFAULTS.seed,
    };

    let tuning = Tuning { omega, zeta, inertia_at, ki_margin, samples, seed };
    let steps: Vec<f64> = (0..n).map(|k| reference.step(k)).collect();
    tune(kind, model, actuators, &tuning, derivative, &steps).map_err(|e| cx.at_table(table, e.to_string(), table))
}

fn disturbance(cx: &Ctx, raw: Option<&raw::RawDisturbance>, n: usize) -> Result<DisturbanceSettings, InputError> {
    let Some(d) = raw else { return Ok(DisturbanceSettings::zero(n)) };
    let torque = match &d.torque {
        Some(v) => per_joint(cx, "disturbance.torque", v, n)?,
        None => vec![DEFAULTS.disturbance; n],
    };
    let start = match &d.start {
        Some(v) => non_negative(cx, "disturbance.start", " [s]", v)?,
        None => DEFAULTS.disturbance_start,
    };
    let sine_amplitude = match &d.sine_amplitude {
        Some(v) => per_joint(cx, "disturbance.sine_amplitude", v, n)?,
        None => vec![DEFAULTS.disturbance; n],
    };
    let sine_frequency = match &d.sine_frequency {
        Some(v) => positive(cx, "disturbance.sine_frequency", " [Hz]", v)?,
        None if sine_amplitude.iter().any(|&a| a != 0.0) => {
            let v = d.sine_amplitude.as_ref().map_or(1, |v| cx.src.line_of(v.span().start));
            return Err(InputError::new(
                "disturbance.sine_frequency",
                "expected sine_frequency = … [Hz] > 0 with a non-zero sine_amplitude, found none",
            )
            .at_line(v));
        }
        None => 0.0,
    };
    Ok(DisturbanceSettings { torque, start, sine_amplitude, sine_frequency })
}

// --- locating tables -------------------------------------------------------------------------

/// 1-based line where the table `path` (`controller.tune`) is written: its header, or the
/// first key that defines it (dotted or inline); 1 when the text has neither.
fn table_line(text: &str, path: &str) -> usize {
    let mut table = String::new();
    for (i, line) in text.lines().enumerate() {
        let code = line.split('#').next().unwrap_or("").trim();
        if let Some(h) = code.strip_prefix('[') {
            let h = h.trim_start_matches('[');
            let name: String =
                h.split(']').next().unwrap_or("").split('.').map(str::trim).collect::<Vec<_>>().join(".");
            if name == path || name.starts_with(&format!("{path}.")) {
                return i + 1;
            }
            table = name;
            continue;
        }
        let Some((key, _)) = code.split_once('=') else { continue };
        let key: String = key.split('.').map(str::trim).collect::<Vec<_>>().join(".");
        let full = if table.is_empty() { key } else { format!("{table}.{key}") };
        if full == path || full.starts_with(&format!("{path}.")) {
            return i + 1;
        }
    }
    1
}
