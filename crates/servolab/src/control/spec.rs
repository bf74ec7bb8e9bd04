//! What a controller is, as data: its kind, gains (given or tuned from ζ and ω), derivative,
//! anti-windup and, for a model-based law, the model it computes with. [`super::build`] makes
//! the running [`Controller`](super::Controller) from it; the scenario reader
//! ([`crate::scenario`]) fills it from `[controller]`, and code fills it directly
//! ([`ControllerSpec::given`], [`ControllerSpec::tuned`]).

use super::lqr::{joint_lqr, JointLqr, JointWeights};
use super::pid::AntiWindup;
use super::tuning::{analyze, design, Derivative, Design, DesignOptions, Gains, Plant};
use crate::actuator::ActuatorSpec;
use crate::error::InputError;
use crate::joint::{self, JointPlant};
use crate::model::Model;
use crate::Data;

/// The controller type (`controller.type`): the independent-joint P, PD, PID, or one of the
/// model-based laws of [`crate::control::model_based`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControllerKind {
    /// Proportional only (K_d = K_i = 0).
    P,
    /// Proportional–derivative (K_i = 0).
    Pd,
    /// Proportional–integral–derivative.
    Pid,
    /// PD with gravity compensation: τ = K_p e − K_d q̇ + g(q).
    PdGravity,
    /// Feedforward of the reference's inverse dynamics plus PD: τ = τ_ff(q_d, q̇_d, q̈_d) + K_p e + K_d ė.
    Feedforward,
    /// Computed torque: τ = M(q)(q̈_d + K_d ė + K_p e) + n(q, q̇) + F(q̇).
    ComputedTorque,
    /// The per-joint LQR on the motor-side plant: u = k_θ (θ_d − θ) + k_θ̇ (θ̇_d − θ̇), K from
    /// the Riccati equation ([`crate::control::lqr`]).
    Lqr,
}

impl ControllerKind {
    /// Every type, in the order the schema lists them.
    pub const ALL: [ControllerKind; 7] =
        [Self::P, Self::Pd, Self::Pid, Self::PdGravity, Self::Feedforward, Self::ComputedTorque, Self::Lqr];

    /// The model-based laws of [`crate::control::model_based`].
    pub const MODEL_BASED: [ControllerKind; 3] = [Self::PdGravity, Self::Feedforward, Self::ComputedTorque];

    /// `"p"`, `"pd"`, `"pid"`, `"pd-gravity"`, `"feedforward"`, `"computed-torque"` or `"lqr"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::P => "p",
            Self::Pd => "pd",
            Self::Pid => "pid",
            Self::PdGravity => "pd-gravity",
            Self::Feedforward => "feedforward",
            Self::ComputedTorque => "computed-torque",
            Self::Lqr => "lqr",
        }
    }

    /// The type named `s` (its [`ControllerKind::name`]).
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == s)
    }

    /// Whether this is a model-based type (one of [`ControllerKind::MODEL_BASED`]).
    pub fn is_model_based(self) -> bool {
        Self::MODEL_BASED.contains(&self)
    }

    /// Whether this is an independent-joint law: P, PD, PID or the per-joint LQR.
    pub fn is_independent(self) -> bool {
        !self.is_model_based()
    }
}

/// Which J_eff of the sampled workspace a tuned design uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InertiaAt {
    /// The smallest sampled J_eff.
    Min,
    /// The mean J_eff.
    Mean,
    /// The largest sampled J_eff.
    Max,
}

/// The joint controllers, one per joint, all of one kind.
#[derive(Clone, Debug)]
pub struct ControllerSpec {
    /// P, PD, PID, or a model-based law.
    pub kind: ControllerKind,
    /// Where the derivative acts (P/PD/PID; the model-based laws fix theirs, see
    /// [`crate::control::model_based`]: the default is kept here).
    pub derivative: Derivative,
    /// Time constant [s] of the first-order derivative filter (0: none; always 0 for the
    /// model-based types).
    pub derivative_filter: f64,
    /// Anti-windup of the integral (the default, without effect, for the types without one).
    pub anti_windup: AntiWindup,
    /// Per joint. P, PD, PID, PD + gravity, feedforward: motor side (V/rad, V·s/rad,
    /// V/(rad·s); N·m/… for torque sources); P: K_d = K_i = 0, PD and the model-based types:
    /// K_i = 0. Computed torque: joint-side accelerations K_p [1/s²], K_d [1/s] (tuned:
    /// ω², 2ζω), K_i = 0.
    pub gains: Vec<Gains>,
    /// Per joint: the design the gains come from when tuned (its `step` is the joint's
    /// reference step), `None` when the gains were given. For computed torque, whose gains
    /// are ω² and 2ζω, the motor-side design of the same ζ, ω is kept for reporting (`None`
    /// for a joint whose plant it cannot be made for).
    pub designs: Vec<Option<Design>>,
    /// How the gains were tuned (the workspace sample J_eff's range was taken over), `None`
    /// when they were given.
    pub tuning: Option<Tuning>,
    /// The model-based controller's own model of the robot (with its drives): the scenario's
    /// model before its payload, every body's mass and inertia × `model_error.mass_scale`,
    /// plus the payload the controller believes it carries. `None` for P, PD and PID.
    pub model: Option<Model>,
    /// How `model` differs from the simulated robot (`[controller.model]`). For P, PD and
    /// PID, which use no model: mass scale 1 and the scenario's payload mass.
    pub model_error: ModelError,
    /// Per joint, the LQR design (weights, K, poles) for type `lqr` (its `gains` are
    /// K_p = k_θ, K_d = k_θ̇, K_i = 0); empty for the other types.
    pub lqr: Vec<JointLqr>,
    /// Type `lqr` with `[controller.lqr] coupled = true`: the multivariable LQR on the coupled
    /// model at a pose, which then runs instead of the per-joint laws (`gains` hold the
    /// diagonal of its K, motor side: K_p = K_kk / N_k, K_d = K_k,n+k / N_k).
    pub lqr_coupled: Option<super::coupled_lqr::CoupledLqr>,
}

/// The error a model-based controller's model is built with (`[controller.model]`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelError {
    /// Every link's mass and inertia in the controller's model are this × the true ones
    /// (finite, > 0; 1: exact). The drives (rotor inertia, friction, motor constants) stay
    /// exact.
    pub mass_scale: f64,
    /// The payload mass [kg] the controller believes the robot carries (≥ 0; the scenario's
    /// `[payload]` mass, or 0 without one, is exact).
    pub payload_mass: f64,
}

impl ControllerSpec {
    /// Where the derivative acts unless told: on the measurement (−K_d θ̇, no kick on a step).
    pub const DEFAULT_DERIVATIVE: Derivative = Derivative::Measurement;
    /// The derivative filter's time constant unless told [s]: none.
    pub const DEFAULT_DERIVATIVE_FILTER: f64 = 0.0;
    /// The anti-windup unless told: clamping the integral while the command saturates.
    pub const DEFAULT_ANTI_WINDUP: AntiWindup = AntiWindup::Clamp;

    /// A controller of `kind` with `gains` given (one per joint; units in the field docs),
    /// the default derivative (on the measurement), no filter, clamping anti-windup, no
    /// designs and no model. A model-based kind needs its model too ([`ControllerSpec::with_model`]).
    pub fn given(kind: ControllerKind, gains: Vec<Gains>) -> Self {
        let n = gains.len();
        Self {
            kind,
            derivative: Self::DEFAULT_DERIVATIVE,
            derivative_filter: Self::DEFAULT_DERIVATIVE_FILTER,
            anti_windup: Self::DEFAULT_ANTI_WINDUP,
            gains,
            designs: vec![None; n],
            tuning: None,
            model: None,
            model_error: ModelError::EXACT,
            lqr: Vec::new(),
            lqr_coupled: None,
        }
    }

    /// A controller of `kind` with gains tuned from ζ and ω on `model`'s independent-joint
    /// plants ([`tune`]); `steps` is each joint's reference step (its design's voltage check).
    /// A model-based kind gets `model` itself, exact, as its model.
    ///
    /// Errors: as [`tune`].
    pub fn tuned(
        kind: ControllerKind,
        model: &Model,
        actuators: &[ActuatorSpec],
        tuning: &Tuning,
        steps: &[f64],
    ) -> Result<Self, TuneError> {
        if kind == ControllerKind::Lqr {
            let (gains, designs, lqr) = tune_lqr(model, actuators, tuning, None, steps)?;
            return Ok(Self { designs, tuning: Some(tuning.clone()), lqr, ..Self::given(kind, gains) });
        }
        let (gains, designs) = tune(kind, model, actuators, tuning, Self::DEFAULT_DERIVATIVE, steps)?;
        let spec = Self { designs, tuning: Some(tuning.clone()), ..Self::given(kind, gains) };
        Ok(if kind.is_model_based() { spec.with_model(model.clone(), ModelError::EXACT) } else { spec })
    }

    /// The same with the model a model-based law computes with, and how it differs from the
    /// simulated robot.
    pub fn with_model(mut self, model: Model, error: ModelError) -> Self {
        self.model = Some(model);
        self.model_error = error;
        self
    }
}

impl ModelError {
    /// An exact model: mass scale 1, no payload.
    pub const EXACT: ModelError = ModelError { mass_scale: 1.0, payload_mass: 0.0 };
}

/// How gains are tuned (`[controller.tune]`): per joint ω and ζ, which J_eff of the sampled
/// workspace, the K_i margin below the Routh–Hurwitz bound, and the workspace sample.
#[derive(Clone, Debug, PartialEq)]
pub struct Tuning {
    /// Closed-loop natural frequency ω per joint [rad/s] (> 0).
    pub omega: Vec<f64>,
    /// Damping ratio ζ per joint (> 0).
    pub zeta: Vec<f64>,
    /// Which J_eff the design uses.
    pub inertia_at: InertiaAt,
    /// K_i = Routh–Hurwitz bound / ki_margin per joint (> 0).
    pub ki_margin: Vec<f64>,
    /// Workspace samples for J_eff (1 … [`joint::MAX_SAMPLES`]).
    pub samples: usize,
    /// Seed of the workspace sampler.
    pub seed: u64,
}

impl Tuning {
    /// The default K_i margin: K_i a tenth of the Routh–Hurwitz bound.
    pub const DEFAULT_KI_MARGIN: f64 = 10.0;
    /// The default workspace sample size.
    pub const DEFAULT_SAMPLES: usize = 1000;
    /// The default seed of the workspace sampler.
    pub const DEFAULT_SEED: u64 = 1;

    /// ω and ζ for every one of `n` joints, the defaults for the rest: J_eff at the mean over
    /// [`Tuning::DEFAULT_SAMPLES`] workspace samples (seed [`Tuning::DEFAULT_SEED`]), K_i the
    /// Routh–Hurwitz bound / [`Tuning::DEFAULT_KI_MARGIN`].
    pub fn new(n: usize, omega: f64, zeta: f64) -> Self {
        Self {
            omega: vec![omega; n],
            zeta: vec![zeta; n],
            inertia_at: InertiaAt::Mean,
            ki_margin: vec![Self::DEFAULT_KI_MARGIN; n],
            samples: Self::DEFAULT_SAMPLES,
            seed: Self::DEFAULT_SEED,
        }
    }
}

/// A joint whose plant no PD/PID can be designed for.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("joint {} '{name}': cannot design for its plant (J = {:.4e}, B = {:.4e}, K = {:.4e}): {}: {}", .joint + 1, .plant.inertia, .plant.damping, .plant.gain, .cause.item, .cause.message)]
pub struct TuneError {
    /// The joint (0-based).
    pub joint: usize,
    /// Its name.
    pub name: String,
    /// Its independent-joint plant.
    pub plant: Box<Plant>,
    /// Why the design failed.
    pub cause: Box<InputError>,
}

/// Gains per joint tuned from `tuning` on `model`'s independent-joint plants (docs/theory.md
/// §4–5): J_eff at `tuning.inertia_at` over the sampled workspace, B_eff and K of each
/// actuator, the PID's derivative at `derivative`, each design's voltage check at `steps[k]`
/// (1 where a joint does not move). P takes the PD design's K_p, PD and the PD part of PD +
/// gravity and feedforward its K_p and K_d, PID the PID design; computed torque the
/// joint-side K_p = ω², K_d = 2ζω of ë + 2ζω ė + ω² e = 0, the motor-side design kept for
/// reporting (`None` where it cannot be made).
///
/// Errors: a joint whose plant cannot be designed for (not for computed torque).
pub fn tune(
    kind: ControllerKind,
    model: &Model,
    actuators: &[ActuatorSpec],
    tuning: &Tuning,
    derivative: Derivative,
    steps: &[f64],
) -> Result<(Vec<Gains>, Vec<Option<Design>>), TuneError> {
    let n = model.nv();
    let mut data = Data::new(model);
    let stats = joint::inertia_stats(model, &mut data, tuning.samples, tuning.seed);
    let mut gains = Vec::with_capacity(n);
    let mut designs = Vec::with_capacity(n);
    for k in 0..n {
        let s = &stats[k];
        let d_kk = match tuning.inertia_at {
            InertiaAt::Min => s.link_min,
            InertiaAt::Mean => s.link_mean,
            InertiaAt::Max => s.link_max,
        };
        let plant = Plant::from_joint(&JointPlant::new(model, k, actuators[k].actuator(), d_kk));
        let (omega, zeta) = (tuning.omega[k], tuning.zeta[k]);
        let mut opts = DesignOptions::new(omega);
        opts.zeta = zeta;
        opts.ki_margin = tuning.ki_margin[k];
        opts.step = if steps[k] != 0.0 { steps[k] } else { 1.0 };
        opts.pid_derivative = derivative;
        let designed = design(&plant, &opts);
        if kind == ControllerKind::ComputedTorque {
            // the error dynamics ë + 2ζω ė + ω² e = 0; the design is kept for reporting only
            gains.push(Gains { kp: omega * omega, kd: 2.0 * zeta * omega, ki: 0.0 });
            designs.push(designed.ok());
            continue;
        }
        let d = designed.map_err(|cause| TuneError {
            joint: k,
            name: model.joint(k).name.clone(),
            plant: Box::new(plant),
            cause: Box::new(cause),
        })?;
        gains.push(match kind {
            ControllerKind::P => Gains { kp: d.pd.gains.kp, kd: 0.0, ki: 0.0 },
            ControllerKind::Pid => d.pid.gains,
            // PD, and the PD part of PD + gravity and feedforward
            _ => d.pd.gains,
        });
        designs.push(Some(d));
    }
    Ok((gains, designs))
}

/// The per-joint LQR weights unless told, from a tuning's ω: Q = diag(K_p², 0), R = 1 with
/// K_p = ω² J / K the PD design's, so that k_θ = √(q_θ / r) = K_p — the PD's stiffness, the
/// damping left to the Riccati equation (ζ = 1/√2 when B = 0, docs/theory.md §11).
pub fn default_lqr_weights(plant: &Plant, omega: f64) -> JointWeights {
    let kp = omega * omega * plant.inertia / plant.gain;
    JointWeights { q_pos: kp * kp, q_vel: 0.0, r: 1.0 }
}

/// What [`tune_lqr`] gives: per joint the gains, the loop's analysis and the LQR design.
pub type TunedLqr = (Vec<Gains>, Vec<Option<Design>>, Vec<JointLqr>);

/// Per-joint LQR gains on `model`'s independent-joint plants (J_eff at `tuning.inertia_at`
/// over its workspace sample, as [`tune`] takes it): the weights `weights[k]`, or
/// [`default_lqr_weights`] from `tuning.omega[k]` when `None`. Returns the gains
/// (K_p = k_θ, K_d = k_θ̇, K_i = 0), each loop's analysis as a PD on the measurement with
/// those gains ([`analyze`]; its voltage check at `steps[k]`, 1 where a joint does not move)
/// and the LQR designs.
///
/// Errors: a joint whose weights or plant the Riccati equation refuses, or whose loop cannot
/// be analysed.
pub fn tune_lqr(
    model: &Model,
    actuators: &[ActuatorSpec],
    tuning: &Tuning,
    weights: Option<&[JointWeights]>,
    steps: &[f64],
) -> Result<TunedLqr, TuneError> {
    let n = model.nv();
    let mut data = Data::new(model);
    let stats = joint::inertia_stats(model, &mut data, tuning.samples, tuning.seed);
    let (mut gains, mut designs, mut lqrs) = (Vec::with_capacity(n), Vec::with_capacity(n), Vec::with_capacity(n));
    for k in 0..n {
        let s = &stats[k];
        let d_kk = match tuning.inertia_at {
            InertiaAt::Min => s.link_min,
            InertiaAt::Mean => s.link_mean,
            InertiaAt::Max => s.link_max,
        };
        let plant = Plant::from_joint(&JointPlant::new(model, k, actuators[k].actuator(), d_kk));
        let fail = |cause: InputError| TuneError {
            joint: k,
            name: model.joint(k).name.clone(),
            plant: Box::new(plant.clone()),
            cause: Box::new(cause),
        };
        plant.validate().map_err(fail)?;
        let w = match weights {
            Some(w) => w[k],
            None => default_lqr_weights(&plant, tuning.omega[k]),
        };
        let l = joint_lqr(&plant, &w).map_err(|e| fail(InputError::new("controller.lqr", e.to_string())))?;
        let g = Gains { kp: l.k[0], kd: l.k[1], ki: 0.0 };
        let mut opts = DesignOptions::new(1.0);
        opts.ki = Some(0.0);
        opts.step = if steps[k] != 0.0 { steps[k] } else { 1.0 };
        let d = analyze(&plant, &g, &opts).map_err(fail)?;
        gains.push(g);
        designs.push(Some(d));
        lqrs.push(l);
    }
    Ok((gains, designs, lqrs))
}
