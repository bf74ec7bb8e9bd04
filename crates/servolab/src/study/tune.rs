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
use crate::control::lqr::{joint_lqr, JointLqr, JointWeights};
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
    /// The per-joint LQR's weights, to design it too ([`JointDesign::lqr`]).
    pub lqr: Option<JointWeights>,
    /// With `lqr` and no ω nor given gains: the PD/PID analysis is of the LQR's gains
    /// (K_p = k_θ, K_d = k_θ̇), the loop it closes.
    pub analyse_lqr: bool,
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
            lqr: None,
            analyse_lqr: false,
        })
    }

    /// The bare plant K / (J s² + B s) at ω = `omega`, the defaults of [`DesignOptions::new`].
    pub fn bare(inertia: f64, damping: f64, gain: f64, omega: f64) -> Self {
        Self {
            plant: PlantSource::Bare { inertia, damping, gain },
            options: exact(DesignOptions::new(omega)),
            voltage_limit: None,
            gains: None,
            lqr: None,
            analyse_lqr: false,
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
    /// The per-joint LQR on the same plant, when asked for ([`JointDesignRequest::lqr`]).
    pub lqr: Option<JointLqr>,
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
    let lqr = match req.lqr {
        Some(w) => {
            plant.validate()?;
            Some(joint_lqr(&plant, &w).map_err(|e| InputError::of(DesignField::Lqr, e.to_string()))?)
        }
        None => None,
    };
    let lqr_gains = lqr.as_ref().filter(|_| req.analyse_lqr).map(|l| Gains { kp: l.k[0], kd: l.k[1], ki: 0.0 });
    let mut design = match (&req.gains, lqr_gains) {
        (Some(g), _) => analyze(&plant, g, &req.options)?,
        (None, Some(g)) => analyze(&plant, &g, &req.options)?,
        (None, None) => design(&plant, &req.options)?,
    };
    if let Some(c) = &joint {
        design.warnings.extend(holding_warning(&plant, c.stats.gravity_max, "over the sampled workspace"));
    }
    Ok(JointDesign { design, rule: req.options.step_options.rule, joint, lqr })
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

/// Refuses a configuration outside the joint limits (a move's ends): d_k there describes a
/// robot that cannot be there.
fn within_limits(model: &Model, field: DesignField, q: &[f64]) -> Result<(), InputError> {
    for (k, (j, &x)) in model.joints().iter().zip(q).enumerate() {
        if x < j.limits.lower || x > j.limits.upper {
            return Err(InputError::of(
                field,
                format!(
                    "expected joint {} '{}' within its limits [{}, {}], found {}",
                    k + 1,
                    j.name,
                    crate::format::format_sig(j.limits.lower, 6),
                    crate::format::format_sig(j.limits.upper, 6),
                    crate::format::format_sig(x, 6)
                ),
            ));
        }
    }
    Ok(())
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
            within_limits(model, DesignField::MoveFrom, &from)?;
            within_limits(model, DesignField::MoveTo, &m.to)?;
            let path = PointToPoint::new(Profile::Quintic, &from, &m.to, m.duration)
                .map_err(|e| InputError::of(DesignField::MoveTime, e.to_string()))?;
            let stats =
                joint::disturbance_along_trajectory(model, &mut data, k, &Trajectory::PointToPoint(path), MOVE_STEPS);
            if !stats.is_finite() {
                return Err(InputError::of(
                    DesignField::MoveTime,
                    format!(
                        "expected a move time that gives d_k a number, found {} s: the quintic's accelerations \
                         (∝ Δq / T²) overflow",
                        crate::format::format_sig(m.duration, 6)
                    ),
                ));
            }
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

/// A design question as a front end states it (`servolab tune`'s flags, Python's
/// `servolab.tune(...)` keywords): every choice optional, with the defaults of `tune`.
/// [`TuneQuery::request`] checks it and builds the [`JointDesignRequest`].
#[derive(Clone, Debug, PartialEq)]
pub struct TuneQuery {
    /// A model's joint: its number 1 … n or its name (needs a model).
    pub joint: Option<String>,
    /// Bare plant K / (J s² + B s): J [kg·m²].
    pub inertia: Option<f64>,
    /// Bare plant: B [N·m·s/rad] (default 0).
    pub damping: Option<f64>,
    /// Bare plant: K [N·m/V].
    pub gain: Option<f64>,
    /// ω [rad/s] to design for (needed unless `kp` and `kd` are given).
    pub omega: Option<f64>,
    /// ζ to design for (default 1).
    pub zeta: Option<f64>,
    /// Given K_p (with `kd`) to analyse instead of designing.
    pub kp: Option<f64>,
    /// Given K_d (with `kp`).
    pub kd: Option<f64>,
    /// The PID's K_i (default: the Routh bound / `ki_margin`).
    pub ki: Option<f64>,
    /// Margin of the default K_i below the Routh bound (default 10).
    pub ki_margin: f64,
    /// Step of the voltage check [rad at the joint] (default 1).
    pub step: f64,
    /// V_max [V]: overrides the drive's.
    pub vmax: Option<f64>,
    /// `min`, `mean` (default), `max` or `q=Q1,Q2,…`.
    pub inertia_at: String,
    /// Workspace samples for J_eff's range (default 1000).
    pub samples: usize,
    /// Seed of the workspace sampling (default 1).
    pub seed: u64,
    /// The PID's derivative: `error` (default) or `measurement`.
    pub derivative: String,
    /// Step-metric rules: `exact` (default) or `python-control`.
    pub rule: String,
    /// Settling band, a fraction of the final value (default 0.02).
    pub settling_threshold: f64,
    /// Rise-time limits, fractions of the final value (default 0.1, 0.9).
    pub rise_limits: Vec<f64>,
    /// Evaluate d_k along a quintic move to this configuration.
    pub move_to: Option<Vec<f64>>,
    /// Start of that move.
    pub move_from: Option<Vec<f64>>,
    /// Duration of that move [s] (default 1).
    pub move_time: f64,
    /// The per-joint LQR's weights [q_pos, q_vel, r] (`--lqr QPOS,QVEL,R`): Q = diag(q_pos,
    /// q_vel) on the motor-side states (θ, θ̇), R = r. Without ω or given gains the PD/PID
    /// analysis is of the LQR's gains.
    pub lqr: Option<Vec<f64>>,
}

impl Default for TuneQuery {
    fn default() -> Self {
        Self {
            joint: None,
            inertia: None,
            damping: None,
            gain: None,
            omega: None,
            zeta: None,
            kp: None,
            kd: None,
            ki: None,
            ki_margin: 10.0,
            step: 1.0,
            vmax: None,
            inertia_at: "mean".into(),
            samples: 1000,
            seed: 1,
            derivative: "error".into(),
            rule: "exact".into(),
            settling_threshold: 0.02,
            rise_limits: vec![0.1, 0.9],
            move_to: None,
            move_from: None,
            move_time: 1.0,
            lqr: None,
        }
    }
}

impl TuneQuery {
    /// Checks the query and builds the request: with `model`, for its `joint`; without, for
    /// the bare plant. Every error is about one [`DesignField`] (`field` set), its message
    /// naming any other input through `name` (a front end's spelling: `--kd`, `kd`).
    pub fn request<'m>(
        &self,
        model: Option<&'m Model>,
        name: &dyn Fn(DesignField) -> String,
    ) -> Result<JointDesignRequest<'m>, InputError> {
        use crate::analysis::StepInfoOptions;
        use crate::control::tuning::Derivative;
        use DesignField as F;
        let err = |f: F, m: String| InputError::of(f, m);
        let finite = |f: F, x: f64| {
            if x.is_finite() {
                Ok(x)
            } else {
                Err(err(f, format!("expected a finite number, found {x}")))
            }
        };
        let given = match (self.kp, self.kd) {
            (Some(kp), Some(kd)) => {
                if self.omega.is_some() || self.zeta.is_some() {
                    return Err(err(
                        F::Kp,
                        format!(
                            "give either given gains ({} KP {} KD) or a design ({} W [{} Z]), not both",
                            name(F::Kp),
                            name(F::Kd),
                            name(F::Omega),
                            name(F::Zeta)
                        ),
                    ));
                }
                Some((finite(F::Kp, kp)?, finite(F::Kd, kd)?))
            }
            (Some(_), None) => {
                return Err(err(F::Kp, format!("needs {} too (the given PD gains K_p and K_d)", name(F::Kd))))
            }
            (None, Some(_)) => {
                return Err(err(F::Kd, format!("needs {} too (the given PD gains K_p and K_d)", name(F::Kp))))
            }
            (None, None) => None,
        };
        let lqr = self.lqr.as_deref().map(|v| lqr_weights(v, &name)).transpose()?;
        let analyse_lqr = lqr.is_some() && self.omega.is_none() && given.is_none();
        let omega = match (self.omega, given) {
            (Some(w), _) => w,
            // not used by the analysis of given gains (nor of the LQR's)
            (None, Some(_)) => 1.0,
            (None, None) if analyse_lqr => 1.0,
            (None, None) => {
                return Err(err(
                    F::Omega,
                    format!(
                        "expected the natural frequency ω [rad/s] to design for (or {} KP {} KD)",
                        name(F::Kp),
                        name(F::Kd)
                    ),
                ))
            }
        };
        let zeta = self.zeta.unwrap_or(1.0);
        for (f, x) in [(F::Omega, omega), (F::Zeta, zeta), (F::Step, self.step), (F::KiMargin, self.ki_margin)] {
            finite(f, x)?;
        }
        if !(1..=joint::MAX_SAMPLES).contains(&self.samples) {
            return Err(err(
                F::Samples,
                format!("expected a count from 1 to at most {}, found {}", joint::MAX_SAMPLES, self.samples),
            ));
        }
        let derivative = match self.derivative.as_str() {
            "error" => Derivative::Error,
            "measurement" => Derivative::Measurement,
            other => return Err(err(F::Derivative, format!("expected error or measurement, found '{other}'"))),
        };
        let rule = match self.rule.as_str() {
            "python-control" => StepRule::PythonControl,
            "exact" => StepRule::Exact,
            other => return Err(err(F::Rule, format!("expected python-control or exact, found '{other}'"))),
        };
        let rise = &self.rise_limits;
        if rise.len() != 2 || !(0.0 <= rise[0] && rise[0] < rise[1] && rise[1] <= 1.0) {
            let found: Vec<String> = rise.iter().map(|x| x.to_string()).collect();
            return Err(err(
                F::RiseLimits,
                format!("expected two fractions LOW,HIGH with 0 ≤ LOW < HIGH ≤ 1, found {}", found.join(",")),
            ));
        }
        if !(self.settling_threshold > 0.0 && self.settling_threshold < 1.0) {
            return Err(err(
                F::SettlingThreshold,
                format!("expected a fraction in (0, 1), found {}", self.settling_threshold),
            ));
        }
        let options = DesignOptions {
            zeta,
            omega,
            ki: self.ki,
            ki_margin: self.ki_margin,
            step: self.step,
            pid_derivative: derivative,
            step_options: StepInfoOptions {
                settling_threshold: self.settling_threshold,
                rise_limits: (rise[0], rise[1]),
                rule,
                ..StepInfoOptions::default()
            },
        };
        let plant = match (model, self.inertia, self.gain) {
            (Some(_), Some(_), _) | (Some(_), _, Some(_)) => {
                let field = if self.inertia.is_some() { F::Inertia } else { F::Gain };
                return Err(err(
                    field,
                    format!(
                        "give either a model and {} N (the plant from the model) or {}/{}/{} (a bare plant), not both",
                        name(F::Joint),
                        name(F::Inertia),
                        name(F::Damping),
                        name(F::Gain)
                    ),
                ));
            }
            (Some(model), None, None) => PlantSource::Joint(self.joint_source(model)?),
            (None, Some(_), Some(_)) if self.joint.is_some() => return Err(err(F::Joint, "needs a model".to_string())),
            (None, Some(inertia), Some(gain)) => {
                PlantSource::Bare { inertia, damping: self.damping.unwrap_or(0.0), gain }
            }
            (None, _, _) => {
                return Err(err(
                    if self.inertia.is_none() { F::Inertia } else { F::Gain },
                    format!(
                        "a bare plant needs {} J and {} K (and {} B, default 0); or give a model and {} N",
                        name(F::Inertia),
                        name(F::Gain),
                        name(F::Damping),
                        name(F::Joint)
                    ),
                ))
            }
        };
        let gains = given.map(|(kp, kd)| Gains { kp, kd, ki: 0.0 });
        Ok(JointDesignRequest { plant, options, voltage_limit: self.vmax, gains, lqr, analyse_lqr })
    }

    /// The model's joint the query names, its J_eff choice and its move.
    fn joint_source<'m>(&self, model: &'m Model) -> Result<JointSource<'m>, InputError> {
        use DesignField as F;
        let n = model.nv();
        let Some(spec) = &self.joint else {
            return Err(InputError::of(
                F::Joint,
                format!("expected the joint to design for, its number 1 … {n} or its name"),
            ));
        };
        let k = match spec.trim().parse::<i64>() {
            Ok(k) if k < 1 || k as usize > n => {
                return Err(InputError::of(
                    F::Joint,
                    format!("out of range: {} has joints 1 … {n}, found {k}", model.name()),
                ))
            }
            Ok(k) => k as usize - 1,
            Err(_) => model.joint_index(spec).ok_or_else(|| {
                let names: Vec<&str> = model.joints().iter().map(|j| j.name.as_str()).collect();
                InputError::of(
                    F::Joint,
                    format!("no joint '{spec}' in {}; its joints are {}", model.name(), names.join(", ")),
                )
            })?,
        };
        let joint = JointSource::new(model, k)?;
        let inertia_at = match self.inertia_at.as_str() {
            "mean" => DesignInertia::Mean,
            "min" => DesignInertia::Min,
            "max" => DesignInertia::Max,
            other => {
                let Some(list) = other.strip_prefix("q=") else {
                    return Err(InputError::of(
                        F::InertiaAt,
                        format!("expected min, mean, max or q=Q1,Q2,…, found '{other}'"),
                    ));
                };
                DesignInertia::At(crate::format::parse_list(list).map_err(|m| InputError::of(F::InertiaAt, m))?)
            }
        };
        let motion = self.move_to.as_ref().map(|to| MoveRequest {
            from: self.move_from.clone(),
            to: to.clone(),
            duration: self.move_time,
        });
        Ok(JointSource {
            inertia_at,
            inertia_at_label: Some(self.inertia_at.clone()),
            samples: self.samples,
            seed: self.seed,
            motion,
            ..joint
        })
    }
}

/// The weights `[q_pos, q_vel, r]` of `--lqr QPOS,QVEL,R` checked: three finite numbers,
/// q_pos > 0, q_vel ≥ 0, r > 0. The error is about [`DesignField::Lqr`].
pub fn lqr_weights(v: &[f64], name: &dyn Fn(DesignField) -> String) -> Result<JointWeights, InputError> {
    let found = v.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(",");
    let [q_pos, q_vel, r] = v[..] else {
        return Err(InputError::of(
            DesignField::Lqr,
            format!(
                "expected three weights QPOS,QVEL,R (Q = diag(QPOS, QVEL), R = R), found {} values '{found}'",
                v.len()
            ),
        ));
    };
    let w = JointWeights { q_pos, q_vel, r };
    w.validate()
        .map_err(|m| InputError::of(DesignField::Lqr, format!("{m} (in {} '{found}')", name(DesignField::Lqr))))?;
    Ok(w)
}
