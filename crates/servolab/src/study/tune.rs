//! The design of one joint, as `servolab tune` makes it: the plant is a bare K / (J s² + B s)
//! or a model's joint on its independent-joint model ([`crate::joint`]), J_eff taken at the
//! min, mean or max over the sampled workspace or at one configuration, optionally with the
//! disturbance d_k along a quintic move; then the PD and PID design and its analysis
//! ([`design`]). [`design_joint`] is the one call a front end makes;
//! [`crate::report::tune`] presents its result (text, JSON, the Bode and root-locus CSVs).
//!
//! ```
//! use servolab::study::tune::{design_joint, JointDesignRequest};
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let model = servolab::model::load("builtin:puma560", &Default::default())?;
//! let d = design_joint(&JointDesignRequest::for_joint(&model, 1, 40.0)?)?; // joint 2, ω = 40 rad/s
//! let joint = d.joint.as_ref().unwrap();
//! assert_eq!(d.design.plant.inertia, joint.plant.j_eff); // J_eff at the sampled mean
//! assert!(d.design.pid.stable);
//! # Ok(())
//! # }
//! ```

use crate::analysis::StepRule;
use crate::control::tuning::{analyze, design, holding_warning, Design, DesignOptions, Gains, Plant};
use crate::error::{DesignField, InputError};
use crate::joint::{self, DisturbanceStats, InertiaStats, JointPlant};
use crate::model::Model;
use crate::trajectory::{PointToPoint, Profile, Trajectory};
use crate::Data;

/// What to design: the plant, the design's options and an optional voltage limit.
#[derive(Clone, Debug)]
pub struct JointDesignRequest<'a> {
    /// A bare plant or a model's joint.
    pub plant: PlantSource<'a>,
    /// ζ, ω, K_i, the step of the voltage check, the PID's derivative, the step-metric rules
    /// ([`JointDesignRequest::for_joint`] and [`JointDesignRequest::bare`]: exact).
    pub options: DesignOptions,
    /// V_max [V]: overrides the plant's (a model joint's drive's) limit.
    pub voltage_limit: Option<f64>,
    /// Given K_p and K_d (`ki` unused: the PID's K_i is `options.ki`) to analyse instead of
    /// designing from `options.zeta` and `options.omega` ([`analyze`]).
    pub gains: Option<Gains>,
}

impl<'a> JointDesignRequest<'a> {
    /// Joint `k` (0-based) of `model` at ω = `omega`, every other choice the default of
    /// [`JointSource::new`] and [`DesignOptions::new`] (`servolab tune MODEL --joint k+1
    /// --omega ω`).
    ///
    /// Errors: as [`JointSource::new`].
    pub fn for_joint(model: &'a Model, k: usize, omega: f64) -> Result<Self, InputError> {
        Ok(Self {
            plant: PlantSource::Joint(JointSource::new(model, k)?),
            options: exact(DesignOptions::new(omega)),
            voltage_limit: None,
            gains: None,
        })
    }

    /// The bare plant K / (J s² + B s) at ω = `omega`, the defaults of [`DesignOptions::new`].
    pub fn bare(inertia: f64, damping: f64, gain: f64, omega: f64) -> Self {
        Self {
            plant: PlantSource::Bare { inertia, damping, gain },
            options: exact(DesignOptions::new(omega)),
            voltage_limit: None,
            gains: None,
        }
    }

    /// The same, analysing the given K_p and K_d (and K_i when `ki` is `Some`) instead of
    /// designing from ζ and ω (`servolab tune … --kp KP --kd KD [--ki KI]`).
    pub fn with_gains(mut self, kp: f64, kd: f64, ki: Option<f64>) -> Self {
        self.gains = Some(Gains { kp, kd, ki: 0.0 });
        self.options.ki = ki;
        self
    }
}

/// `o` with exact step metrics ([`StepRule::Exact`]), the study's default.
fn exact(mut o: DesignOptions) -> DesignOptions {
    o.step_options.rule = StepRule::Exact;
    o
}

/// Where the plant comes from.
#[derive(Clone, Debug)]
pub enum PlantSource<'a> {
    /// K / (J s² + B s), N = 1, no voltage limit.
    Bare {
        /// J [kg·m²] (> 0).
        inertia: f64,
        /// B [N·m·s/rad] (≥ 0).
        damping: f64,
        /// K [N·m per unit of command] (> 0).
        gain: f64,
    },
    /// A joint of a model, motor side, its drive's DC motor.
    Joint(JointSource<'a>),
}

/// A model's joint to design for.
#[derive(Clone, Debug)]
pub struct JointSource<'a> {
    /// The model (with drives).
    pub model: &'a Model,
    /// The joint, 0-based in model order.
    pub joint: usize,
    /// Which J_eff to design for.
    pub inertia_at: DesignInertia,
    /// How the front end spelled `inertia_at` (`q=0.1,0.2,…` as typed), echoed by the
    /// report; `None`: [`DesignInertia::label`].
    pub inertia_at_label: Option<String>,
    /// Workspace samples for J_eff's range (1 … [`joint::MAX_SAMPLES`]).
    pub samples: usize,
    /// Seed of the workspace sampling.
    pub seed: u64,
    /// Evaluate d_k along this move.
    pub motion: Option<MoveRequest>,
}

impl<'a> JointSource<'a> {
    /// Joint `k` of `model`, J_eff at the mean over 1000 samples (seed 1), no move.
    ///
    /// Errors: `k` is not a joint of `model` ([`DesignField::Joint`]), or its drive is not a
    /// DC motor ([`joint::dc_motor`]'s error, no field).
    pub fn new(model: &'a Model, k: usize) -> Result<Self, InputError> {
        check_joint(model, k)?;
        joint::dc_motor(model, k)?;
        Ok(Self {
            model,
            joint: k,
            inertia_at: DesignInertia::Mean,
            inertia_at_label: None,
            samples: 1000,
            seed: 1,
            motion: None,
        })
    }
}

/// Which J_eff = J_m + d_kk(q) / N² a joint's design uses.
#[derive(Clone, Debug, PartialEq)]
pub enum DesignInertia {
    /// The smallest sampled (at the sample where it is smallest).
    Min,
    /// The mean over the samples.
    Mean,
    /// The largest sampled (at the sample where it is largest).
    Max,
    /// At one configuration q (one value per joint).
    At(Vec<f64>),
}

impl DesignInertia {
    /// `min`, `mean`, `max` or `q=Q1,Q2,…`.
    pub fn label(&self) -> String {
        match self {
            Self::Min => "min".into(),
            Self::Mean => "mean".into(),
            Self::Max => "max".into(),
            Self::At(q) => format!("q={}", q.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(",")),
        }
    }
}

/// A quintic rest-to-rest move to evaluate the disturbance d_k along.
#[derive(Clone, Debug, PartialEq)]
pub struct MoveRequest {
    /// The start; `None`: the configuration J_eff is taken at, or all zeros moved into the
    /// joint limits (J_eff at the mean).
    pub from: Option<Vec<f64>>,
    /// The end.
    pub to: Vec<f64>,
    /// Its duration T [s] (> 0).
    pub duration: f64,
}

/// Steps d_k is evaluated at along a move (one more state: both ends).
pub const MOVE_STEPS: usize = 400;

/// A joint's design with its context.
#[derive(Clone, Debug)]
pub struct JointDesign {
    /// The PD and PID design and its analysis.
    pub design: Design,
    /// The rules the step metrics were read with.
    pub rule: StepRule,
    /// The model joint designed for (`None` for a bare plant).
    pub joint: Option<JointContext>,
}

/// What a model joint's design rests on.
#[derive(Clone, Debug)]
pub struct JointContext {
    /// The model's name.
    pub model: String,
    /// The joint's independent-joint plant (J_eff, B_eff, K, N).
    pub plant: JointPlant,
    /// Which J_eff: `min`, `mean`, `max` or `q=…` (as the request spelled it).
    pub inertia_at: String,
    /// J_eff over the sampled workspace.
    pub stats: InertiaStats,
    /// The configuration J_eff was taken at (`None` for the mean).
    pub q: Option<Vec<f64>>,
    /// d_k along the requested move.
    pub motion: Option<MoveDisturbance>,
}

/// The disturbance d_k along a quintic move.
#[derive(Clone, Debug, PartialEq)]
pub struct MoveDisturbance {
    /// The start.
    pub from: Vec<f64>,
    /// The end.
    pub to: Vec<f64>,
    /// The duration [s].
    pub duration: f64,
    /// d_k's size along it ([`MOVE_STEPS`] + 1 states).
    pub stats: DisturbanceStats,
}

/// Designs PD and PID gains for the requested plant (or takes the given ones) and analyses
/// both loops; for a model joint, also checks that its drive can hold gravity
/// ([`holding_warning`], |g|max over the sampled workspace).
///
/// Errors: a value out of range ([`InputError::field`] says which: the plant's, an option's,
/// [`DesignField::Joint`], [`DesignField::Samples`], [`DesignField::InertiaAt`], the move's),
/// or a joint without a DC motor (no field).
pub fn design_joint(req: &JointDesignRequest<'_>) -> Result<JointDesign, InputError> {
    let (mut plant, joint) = match &req.plant {
        PlantSource::Bare { inertia, damping, gain } => (Plant::new(*inertia, *damping, *gain)?, None),
        PlantSource::Joint(src) => {
            let c = joint_context(src)?;
            (Plant::from_joint(&c.plant), Some(c))
        }
    };
    if let Some(v) = req.voltage_limit {
        plant.voltage_limit = Some(v);
    }
    let mut design = match &req.gains {
        Some(g) => analyze(&plant, g, &req.options)?,
        None => design(&plant, &req.options)?,
    };
    if let Some(c) = &joint {
        design.warnings.extend(holding_warning(&plant, c.stats.gravity_max, "over the sampled workspace"));
    }
    Ok(JointDesign { design, rule: req.options.step_options.rule, joint })
}

/// `values` as one value per joint of an `n`-joint model, or the error about `field`.
fn configuration(field: DesignField, values: &[f64], n: usize) -> Result<(), InputError> {
    if values.len() != n {
        return Err(InputError::of(field, format!("expected {n} joint values, found {}", values.len())));
    }
    match values.iter().find(|x| !x.is_finite()) {
        Some(x) => Err(InputError::of(field, format!("expected finite joint values, found {x}"))),
        None => Ok(()),
    }
}

fn check_joint(model: &Model, k: usize) -> Result<(), InputError> {
    let n = model.nv();
    if k < n {
        Ok(())
    } else {
        Err(InputError::of(DesignField::Joint, format!("expected a joint index below {n}, found {k}")))
    }
}

fn joint_context(src: &JointSource<'_>) -> Result<JointContext, InputError> {
    let (model, k, n) = (src.model, src.joint, src.model.nv());
    check_joint(model, k)?;
    if !(1..=joint::MAX_SAMPLES).contains(&src.samples) {
        return Err(InputError::of(
            DesignField::Samples,
            format!("expected a count from 1 to at most {}, found {}", joint::MAX_SAMPLES, src.samples),
        ));
    }
    let motor = joint::dc_motor(model, k)?;
    let mut data = Data::new(model);
    let stats = joint::inertia_stats(model, &mut data, src.samples, src.seed).swap_remove(k);
    let (d_kk, q) = match &src.inertia_at {
        DesignInertia::Mean => (stats.link_mean, None),
        DesignInertia::Min => (stats.link_min, Some(stats.q_min.clone())),
        DesignInertia::Max => (stats.link_max, Some(stats.q_max.clone())),
        DesignInertia::At(q) => {
            configuration(DesignField::InertiaAt, q, n)?;
            (joint::effective_inertia(model, &mut data, k, q).1, Some(q.clone()))
        }
    };
    let plant = JointPlant::new(model, k, &motor, d_kk);
    let motion = match &src.motion {
        None => None,
        Some(m) => {
            let from = m.from.clone().unwrap_or_else(|| {
                q.clone().unwrap_or_else(|| {
                    model.joints().iter().map(|j| 0.0f64.clamp(j.limits.lower, j.limits.upper)).collect()
                })
            });
            configuration(DesignField::MoveFrom, &from, n)?;
            configuration(DesignField::MoveTo, &m.to, n)?;
            let path = PointToPoint::new(Profile::Quintic, &from, &m.to, m.duration)
                .map_err(|e| InputError::of(DesignField::MoveTime, e.to_string()))?;
            let stats =
                joint::disturbance_along_trajectory(model, &mut data, k, &Trajectory::PointToPoint(path), MOVE_STEPS);
            Some(MoveDisturbance { from, to: m.to.clone(), duration: m.duration, stats })
        }
    };
    Ok(JointContext {
        model: model.name().to_string(),
        plant,
        inertia_at: src.inertia_at_label.clone().unwrap_or_else(|| src.inertia_at.label()),
        stats,
        q,
        motion,
    })
}
