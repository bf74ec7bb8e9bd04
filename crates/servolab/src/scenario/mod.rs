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
//! model = "builtin:puma560"        # required (or [plant]): builtin:NAME, or a .urdf / DH .toml path relative to this file
//! drives = "drives.toml"           # optional drives file (model::drives), relative to this file; or a [drives] table
//! gravity = [0.0, 0.0, -9.81]      # optional [m/s²] in the base frame; default: the model's own
//! inertia_check = "default"        # optional: "default" | "strict" | "warn" | "off" (model::inertia)
//!
//! [plant]                          # INSTEAD of model: a bare plant K / (J s² + B s), motor side (model::plant):
//! inertia = 1.0                    # J [kg·m²] > 0, required here     one joint "plant" about a vertical axis, a
//! damping = 1.0                    # B [N·m·s/rad] > 0, required here massless link and a DC motor with J_m = J,
//! gain = 1.0                       # K [N·m/V] > 0, required here     K_t = K, R_a = 1, K_b = B / K: J_eff = J,
//! voltage_limit = 40.0             # optional V_max [V] > 0           B_eff = B, K = K
//! gear_ratio = 1.0                 # optional N ≠ 0 (default 1)
//!
//! [drives]                         # INSTEAD of drives = "…": modifies the model's drives field by field
//! file = "drives.toml"             # optional drives file, applied first
//! gear_ratio = 100.0               # any drive field (model::drives: rotor_inertia, viscous_friction, coulomb_pos,
//!                                  # coulomb_neg, gear_ratio, torque_constant, back_emf, resistance, inductance,
//!                                  # voltage_limit, current_limit): a number (every joint) or one per joint
//! coulomb_scale = 0.0              # ≥ 0: a factor on every joint's T_c± (0: no Coulomb friction; 1: the model's)
//! [drives.joint2]                  # one joint's fields (its name, or its number 1 … n: [drives.2]); win over the above
//! gear_ratio = 50.0
//!
//! [simulation]
//! duration = 2.0                   # [s] > 0, required
//! dt = 1e-4                        # [s] > 0, ≤ duration: the step (fixed-step methods) or the largest step (adaptive)
//! integrator = "rk4"               # "semi-implicit-euler" | "rk4" | "dormand-prince45" (aliases euler, dopri5, dp45)
//! rtol = 1e-6                      # > 0, adaptive integrator only
//! atol = 1e-9                      # > 0, adaptive integrator only
//! control_rate = 1000.0            # [Hz] > 0, or "continuous" (the controller sampled at every integrator step, dt)
//! record_rate = 1000.0             # [Hz] > 0: how often the trace is sampled — at control samples only: every
//!                                  # round(control_rate / record_rate)-th sample (at least every one), so a rate
//!                                  # above the control rate records every sample and others are rounded
//!
//! [initial]
//! q = [0.0, 0.785, -3.14, 0.0, 0.785, 0.0]   # [rad or m] per joint, within the joint limits
//! qd = 0.0                         # [rad/s or m/s] per joint
//!
//! [controller]
//! type = "pid"                     # "p" | "pd" | "pid" (independent joint) |
//!                                  # "pd-gravity" | "feedforward" | "computed-torque" (model based) |
//!                                  # "lqr" (per-joint LQR, [controller.lqr])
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
//! ki_margin = 10.0                 # > 0: K_i = Routh–Hurwitz bound / ki_margin, number or per-joint list
//! samples = 1000                   # 1 … 1000000 workspace samples for J_eff
//! seed = 1                         # ≥ 0 seed of the workspace sampler
//!
//! [controller.model]               # model-based types only: the controller's own model of the robot
//! mass_scale = 1.2                 # > 0: every link's mass and inertia × this (the drives stay exact)
//! payload_mass = 0.0               # [kg] ≥ 0: the payload mass the controller believes it carries
//!
//! [controller.lqr]                 # type = "lqr" only: the weights of each joint's LQR on its
//!                                  # motor-side states (θ, θ̇); without them, from [controller.tune]'s ω
//! q = [1e4, 0.0]                   # Q = diag(q_pos [1/rad²] > 0, q_vel [s²/rad²] ≥ 0), every joint;
//!                                  # or per joint: q_pos = …, q_vel = … (number or per-joint list)
//! r = 1.0                          # R [1/V²] > 0, number or per-joint list (default 1)
//! # OR Bryson's rule: max_error = 0.01 ([rad] at the joint: q_pos = 1/(N e)²),
//! # max_velocity_error = … ([rad/s], optional: q_vel = 1/(N ė)²), max_voltage = … ([V]: r = 1/V²,
//! # default the drive's V_max)
//! coupled = false                  # true: the multivariable LQR on the coupled model (robot + drives
//!                                  # linearized at rest), the same weights moved to the joint side
//! at = [0.0, 0.8, -3.1, 0.0, 0.8, 0.0]   # [rad or m] its design pose (coupled only; default initial.q)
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
//! | `plant` | none (`model` instead); `plant.voltage_limit`: none; `plant.gear_ratio`: 1 |
//! | `drives.coulomb_scale` | 1 (the model's Coulomb friction) |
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
//! # Overrides and per-joint keys
//!
//! [`with_override`] (what `sweep --param` uses) sets one numeric key ([`NUMERIC_KEYS`]),
//! or one joint of a per-joint key: `KEY[N]` with N the joint's number 1 … n or its name
//! (`controller.kd[2]`, `controller.tune.omega[2]`, `controller.tune.ki_margin[2]`,
//! `initial.q[3]`, `reference.target[2]`, `drives.gear_ratio[2]`, `drives.resistance[joint2]`):
//! only that joint changes. Drive fields are keys too: `drives.FIELD` sets every joint's,
//! `drives.FIELD[N]` joint N's (in `[drives.NAME]`), `drives.coulomb_scale` the factor on
//! T_c±. Each variant is resolved afresh, so tuned gains are re-tuned for it (K_p depends on
//! J_eff, which depends on N).
//!
//! # Resolution
//!
//! [`parse_scenario`] does, in order: load the model (with the drives file and gravity; or
//! build the `[plant]`'s), apply the `[drives]` table (its `FIELD = …` keys, then its joint
//! tables, then `coulomb_scale`; field by field, a joint without a drive getting one made of
//! the fields given, which then needs a gear ratio), weld the payload to it, read the simulation settings and the initial state (within the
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
//! - **LQR** (`type = "lqr"`, [`crate::control::lqr`]). Per joint, the LQR of the same
//!   motor-side plant a tuned design uses (J_eff as `[controller.tune]` says, else the mean
//!   over the default sample), weighted by `[controller.lqr]`, or without it by
//!   [`crate::control::spec::default_lqr_weights`] from `[controller.tune]`'s ω (q_pos = K_p²
//!   of the PD design, q_vel = 0, r = 1: the PD's stiffness, the damping the Riccati
//!   equation's). Its gains are K_p = k_θ, K_d = k_θ̇ ([`crate::control::StateFeedback`]:
//!   u = k_θ N (q_d − q) + k_θ̇ N (q̇_d − q̇)); given gains, `derivative`, `derivative_filter`,
//!   `anti_windup` and `tracking_time` do not apply.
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

mod check;
mod controller;
mod defaults;
mod disturbance;
mod overrides;
mod payload;
mod raw;
mod reference;
mod simulation;

pub use defaults::{Defaults, DEFAULTS, MAX_STEPS, MAX_STEPS_PER_PERIOD, MAX_TRACE_BYTES};
pub use overrides::{
    key_kind, split_joint, with_override, with_override_for, NumericKind, OverrideJoints, NUMERIC_KEYS,
};

use self::check::{existing_file, non_negative, per_joint, unknown_key_path, vec3, within_limits, Ctx};
use self::controller::{controller, replace_type, Robot};
use self::disturbance::disturbance;
use self::payload::payload;
use self::raw::{RawDrives, RawScenario};
use self::reference::reference;
use self::simulation::simulation;
use crate::actuator::Drive;
use crate::error::{Error, InputError};
use crate::model::drives::load_drives;
use crate::model::toml_span::{key_segment, plain, toml_error, Source};
use crate::model::{self, InertiaCheck, LoadOptions, Model};
use crate::spatial::Vec3;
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

    // the model (or a bare plant), its drives file, the [drives] table and gravity
    let gravity = match &raw.gravity {
        Some(g) => Some(Vec3::from(vec3(&cx, "gravity", g)?)),
        None => None,
    };
    let (drives_path, drives_table) = match &raw.drives {
        Some(RawDrives::File(p)) => (Some(("drives", spanned_at(text, "drives", p))), None),
        Some(RawDrives::Table(t)) => (t.file.clone().map(|f| ("drives.file", f)), Some(t)),
        None => (None, None),
    };
    // the model's file is checked first (before the drives file)
    let model_path = match &raw.model {
        Some(m) if !m.get_ref().starts_with("builtin:") && raw.plant.is_none() => {
            Some(existing_file(&cx, "model", "model file", m, base_dir)?.to_string_lossy().into_owned())
        }
        _ => None,
    };
    let drives = match &drives_path {
        Some((key, d)) => Some(existing_file(&cx, key, "drives file", d, base_dir)?),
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
    let (mut model, model_key) = match (&raw.model, &raw.plant) {
        (Some(m), Some(_)) => {
            return Err(cx
                .at(
                    "model",
                    "expected either model = … or a [plant] table, found both (model and [plant]); give one",
                    m,
                )
                .into())
        }
        (None, Some(p)) => {
            let key = spanned_at(text, "plant", "[plant]");
            let mut m = bare_plant(&cx, p)?;
            if let Some(g) = gravity {
                m.set_gravity(g);
            }
            if let Some(path) = &drives {
                let file = load_drives(path)?;
                model::drives::apply_drives(&mut m, &file).map_err(|e| Error::Input(e.in_file(path)))?;
            }
            (m, key)
        }
        (Some(model_spec), None) => {
            let spec = model_path.unwrap_or_else(|| model_spec.get_ref().clone());
            let opts = LoadOptions { gravity, drives: drives.clone(), inertia_check };
            let m = model::load(&spec, &opts).map_err(|e| match e {
                // errors inside the model's own file name that file; the rest are about the key
                Error::Input(e) if e.file.is_none() => {
                    let what = if e.item.is_empty() { e.message } else { format!("{}: {}", e.item, e.message) };
                    Error::Input(cx.at("model", what, model_spec))
                }
                other => other,
            })?;
            (m, model_spec.clone())
        }
        (None, None) => {
            return Err(InputError::new(
                "model",
                "expected a model: model = \"builtin:NAME\" or a .urdf / DH .toml path relative to the scenario \
                 file, or a [plant] table (inertia, damping, gain), found none",
            )
            .at_line(1)
            .into());
        }
    };
    let model_spec = &model_key;
    let touched = match drives_table {
        Some(t) => drive_table(&cx, &mut model, t)?,
        None => vec![false; model.nv()],
    };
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

    // a joint's drive came from the drives file or the [drives] table when they name it
    let from_drives: Vec<bool> = (0..n)
        .map(|k| touched[k] || drives_file.as_ref().is_some_and(|f| f.get(&model.joint(k).name).is_some()))
        .collect();
    let drives_key = drives_path.as_ref().map(|(_, v)| v.clone()).unwrap_or_else(|| spanned_at(text, "drives", ""));
    let actuators = actuators(&cx, &model, model_spec, &drives_key, &from_drives)?;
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

    let scenario = Scenario {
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
    };
    // the check every run passes (Simulator::try_new), here so that a scenario that loads runs
    scenario.check().map_err(|e| {
        // at the line of the key it names, when the file writes that key
        let key = e.item.split('[').next().unwrap_or("").to_string();
        let line = check::table_line(text, &key);
        let written = text.lines().nth(line - 1).is_some_and(|l| l.contains(key.rsplit('.').next().unwrap_or("")));
        if e.line.is_none() && written && !key.is_empty() {
            e.at_line(line)
        } else {
            e
        }
    })?;
    Ok(scenario)
}

fn actuators(
    cx: &Ctx,
    model: &Model,
    model_key: &Spanned<String>,
    drives_key: &Spanned<String>,
    from_drives: &[bool],
) -> Result<Vec<ActuatorSpec>, InputError> {
    ActuatorSpec::of_model(model).map_err(|e| {
        let (key, v) = if from_drives[e.joint] { ("drives", drives_key) } else { ("model", model_key) };
        cx.at(key, e.to_string(), v)
    })
}

/// `value` placed at the line where `key` (a top-level key or table) is written, for errors
/// about a value that has no span of its own.
fn spanned_at(text: &str, key: &str, value: &str) -> Spanned<String> {
    let line = check::table_line(text, key);
    let start: usize = text.split_inclusive('\n').take(line - 1).map(str::len).sum();
    Spanned::new(start..start, value.to_string())
}

/// The one-joint model of a `[plant]` table ([`model::plant::plant_model`]).
fn bare_plant(cx: &Ctx, p: &raw::RawPlant) -> Result<Model, InputError> {
    let need = |key: &str, v: &Option<Spanned<f64>>| match v {
        Some(v) => Ok(*v.get_ref()),
        None => Err(cx.at_table(
            &format!("plant.{key}"),
            format!("expected {key} = … (> 0) in [plant] (the plant K / (J s² + B s)), found none"),
            "plant",
        )),
    };
    let spec = model::plant::PlantSpec {
        inertia: need("inertia", &p.inertia)?,
        damping: need("damping", &p.damping)?,
        gain: need("gain", &p.gain)?,
        voltage_limit: p.voltage_limit.as_ref().map(|v| *v.get_ref()),
        gear_ratio: p.gear_ratio.as_ref().map_or(1.0, |v| *v.get_ref()),
    };
    model::plant::plant_model(&spec).map_err(|e| {
        let key = format!("plant.{}", e.item);
        let field = match e.item.as_str() {
            "inertia" => p.inertia.as_ref(),
            "damping" => p.damping.as_ref(),
            "gain" => p.gain.as_ref(),
            "voltage_limit" => p.voltage_limit.as_ref(),
            "gear_ratio" => p.gear_ratio.as_ref(),
            _ => None,
        };
        match field {
            Some(v) => cx.at(&key, e.message, v),
            None => cx.at_table(&key, e.message, "plant"),
        }
    })
}

/// Applies the scenario's `[drives]` table to `model`'s drives (after its drives file), in
/// this order: `FIELD = …` (every joint, or a list of one per joint), then each
/// `[drives.JOINT]` table (a joint's name, or its number 1 … n), then `coulomb_scale` on
/// every joint's T_c±. Field by field: what is not given is kept; a joint without a drive
/// gets one made of the fields given (it needs a gear ratio). Returns which joints it
/// touched. Errors name the key (`drives.gear_ratio`, `drives.joint2.gear_ratio`,
/// `drives.coulomb_scale`) and its line.
fn drive_table(cx: &Ctx, model: &mut Model, t: &raw::RawDrivesTable) -> Result<Vec<bool>, InputError> {
    use crate::model::drives::{set_drive_field, DRIVE_FIELDS};
    let n = model.nv();
    let mut drives: Vec<Option<Drive>> = model.joints().iter().map(|j| j.drive.clone()).collect();
    let had: Vec<bool> = drives.iter().map(Option::is_some).collect();
    // per joint: field → (key, span) where it was last set, for the errors
    let mut origin: Vec<Vec<(&str, String, std::ops::Range<usize>)>> = vec![Vec::new(); n];
    let mut touched = vec![false; n];
    let mut set = |k: usize, field: &'static str, x: f64, key: String, span: std::ops::Range<usize>| {
        let d = drives[k].get_or_insert_with(|| Drive::with_gear(1.0));
        set_drive_field(d, field, x);
        origin[k].retain(|(f, _, _)| *f != field);
        origin[k].push((field, key, span));
        touched[k] = true;
    };
    for (field, v) in &t.fields {
        let key = format!("drives.{field}");
        let xs = per_joint(cx, &key, v, n)?;
        for (k, x) in xs.into_iter().enumerate() {
            set(k, field, x, key.clone(), v.span());
        }
    }
    for (name, patch) in &t.joints {
        let given = name.get_ref();
        let k = match model.joint_index(given) {
            Some(k) => k,
            None => match given.parse::<usize>() {
                Ok(k) if (1..=n).contains(&k) => k - 1,
                _ => {
                    let joints: Vec<&str> = model.joints().iter().map(|j| j.name.as_str()).collect();
                    let msg = format!(
                        "expected a drive field ({}), file, coulomb_scale, or a joint of model '{}' (a name: {}; \
                         or a number 1 … {n}), found '{given}'",
                        DRIVE_FIELDS.join(", "),
                        model.name(),
                        joints.join(", ")
                    );
                    return Err(cx.at(&format!("drives.{}", key_segment(given)), msg, name));
                }
            },
        };
        for field in DRIVE_FIELDS {
            if let Some(v) = patch.field(field) {
                let key = format!("drives.{}.{field}", key_segment(given));
                set(k, field, *v.get_ref(), key, v.span());
            }
        }
    }
    if let Some(c) = &t.coulomb_scale {
        let scale = non_negative(cx, "drives.coulomb_scale", " (0: no Coulomb friction, 1: the model's)", c)?;
        for d in drives.iter_mut().flatten() {
            d.coulomb_pos *= scale;
            d.coulomb_neg *= scale;
        }
    }
    for k in 0..n {
        let Some(d) = &drives[k] else { continue };
        if !touched[k] && t.coulomb_scale.is_none() {
            continue;
        }
        let name = model.joint(k).name.clone();
        if !had[k] && !origin[k].iter().any(|(f, _, _)| *f == "gear_ratio") {
            let (key, span) = origin[k].first().map(|(_, k, s)| (k.clone(), s.clone())).unwrap_or_default();
            return Err(cx.src.err_at(
                &key,
                format!(
                    "joint {} '{name}' has no drive in model '{}': expected a gear_ratio (drives.gear_ratio or \
                     [drives.{name}]) for the drive these fields make, found none",
                    k + 1,
                    model.name()
                ),
                span,
            ));
        }
        d.validate().map_err(|(field, m)| match origin[k].iter().find(|(f, _, _)| *f == field) {
            Some((_, key, span)) => cx.src.err_at(key, format!("{m} (joint {} '{name}')", k + 1), span.clone()),
            None => cx.at_table(
                &format!("drives.{field}"),
                format!("{m} (joint {} '{name}': the model's drive with the [drives] fields)", k + 1),
                "drives",
            ),
        })?;
    }
    let mut out = touched;
    for (k, d) in drives.into_iter().enumerate() {
        if out[k] || (t.coulomb_scale.is_some() && d.is_some()) {
            out[k] = true;
            model.set_drive(k, d);
        }
    }
    Ok(out)
}
