//! How good is the independent-joint approximation? The coupled closed loop (robot, drives,
//! P/PD/PID on every joint, linearized exactly: [`crate::analysis::linearize`]) beside the
//! poles the design placed for each joint alone:
//!
//! - [`linearize_scenario`]: a scenario's loop at one pose (`servolab linearize`);
//! - [`couple`]: over the workspace, at seeded random poses within the joint limits, the
//!   spread (min / median / max) of the worst damping ratio and of the largest pole shift, and
//!   the poses where the coupled loop is least damped or unstable; and along a sweep of the
//!   gear ratio (every drive's |N| set to each value, the gains re-tuned for the same ζ, ω),
//!   the worst damping ratio and the eigenvalues against the design at one pose
//!   (`servolab couple`).
//!
//! ```
//! use servolab::study::couple::{couple, CoupleOptions};
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let model = servolab::model::load("builtin:puma560", &Default::default())?;
//! let mut opts = CoupleOptions::new(20.0); // PD, ζ = 1, ω = 20 rad/s
//! opts.samples = 20;
//! opts.gear_ratios = vec![1.0, 400.0];
//! let s = couple(&model, &opts)?;
//! // with a 400:1 reduction the rotor dominates and the loop is nearly the design's
//! assert!(s.gear[1].max_relative_pole_shift < s.gear[0].max_relative_pole_shift);
//! # Ok(())
//! # }
//! ```

use crate::actuator::ActuatorSpec;
use crate::analysis::linearize::{closed_loop, ClosedLoop, OperatingPoint};
use crate::analysis::Complex;
use crate::control::{ControllerKind, ControllerSpec, Tuning};
use crate::error::InputError;
use crate::model::Model;
use crate::rng::SplitMix64;
use crate::sim::Setup;

/// A scenario's closed loop linearized at rest at `at` (default: the scenario's initial pose
/// `[initial] q`), with its own actuators and controller.
///
/// Errors: `at` of the wrong length or not finite (item `at`), and [`closed_loop`]'s (a
/// model-based `controller.type`).
pub fn linearize_scenario(setup: &Setup, at: Option<&[f64]>) -> Result<ClosedLoop, InputError> {
    let n = setup.model.nv();
    let q = at.unwrap_or(&setup.initial_q);
    crate::dynamics::states::check_vector("at", q, n)?;
    closed_loop(&setup.model, &setup.actuators, &setup.controller, &OperatingPoint::at_rest(q))
}

/// What [`couple`] studies.
#[derive(Clone, Debug, PartialEq)]
pub struct CoupleOptions {
    /// P, PD (default) or PID on every joint.
    pub kind: ControllerKind,
    /// Design ω [rad/s] (> 0), every joint.
    pub omega: f64,
    /// Design ζ (> 0), every joint (default 1).
    pub zeta: f64,
    /// Random poses within the joint limits (1 … [`crate::joint::MAX_SAMPLES`]; default 200).
    pub samples: usize,
    /// Seed of the poses and of the design's workspace sample (default 1).
    pub seed: u64,
    /// Gear ratios |N| of the sweep (each > 0; default 1, 2, 5, 10, 20, 50, 100, 200, 400).
    pub gear_ratios: Vec<f64>,
    /// The pose of the sweep and of the nominal comparison (default: 0 on every joint,
    /// moved into its limits).
    pub at: Option<Vec<f64>>,
}

impl CoupleOptions {
    /// The default gear-ratio sweep, direct drive to 400:1.
    pub const DEFAULT_GEAR_RATIOS: [f64; 9] = [1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 400.0];

    /// PD at ω = `omega`, ζ = 1, 200 poses from seed 1, the default sweep.
    pub fn new(omega: f64) -> Self {
        Self {
            kind: ControllerKind::Pd,
            omega,
            zeta: 1.0,
            samples: 200,
            seed: 1,
            gear_ratios: Self::DEFAULT_GEAR_RATIOS.to_vec(),
            at: None,
        }
    }
}

/// The coupled loop at one pose, in numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct PoseResult {
    /// The pose [rad or m].
    pub q: Vec<f64>,
    /// The smallest damping ratio of the coupled eigenvalues (< 0: unstable).
    pub min_damping_ratio: f64,
    /// Its eigenvalue [1/s].
    pub least_damped: Complex,
    /// The largest |λ_coupled − λ_designed| [1/s].
    pub max_pole_shift: f64,
    /// The same relative to |λ_designed|.
    pub max_relative_pole_shift: f64,
    /// Every eigenvalue in the left half-plane.
    pub stable: bool,
}

impl PoseResult {
    fn of(q: &[f64], cl: &ClosedLoop) -> Self {
        Self {
            q: q.to_vec(),
            min_damping_ratio: cl.min_damping_ratio,
            least_damped: cl.least_damped,
            max_pole_shift: cl.max_pole_shift,
            max_relative_pole_shift: cl.max_relative_pole_shift,
            stable: cl.stable,
        }
    }
}

/// Smallest, median and largest of a sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread {
    /// Smallest.
    pub min: f64,
    /// Median (the mean of the two middle values for an even count).
    pub median: f64,
    /// Largest.
    pub max: f64,
}

impl Spread {
    /// Of `v` (NaN for an empty one).
    pub fn of(v: &[f64]) -> Self {
        let mut s = v.to_vec();
        s.sort_by(f64::total_cmp);
        let n = s.len();
        if n == 0 {
            return Self { min: f64::NAN, median: f64::NAN, max: f64::NAN };
        }
        let median = if n % 2 == 1 { s[n / 2] } else { 0.5 * (s[n / 2 - 1] + s[n / 2]) };
        Self { min: s[0], median, max: s[n - 1] }
    }
}

/// One gear ratio of the sweep: the loop at the sweep's pose, re-tuned.
#[derive(Clone, Debug, PartialEq)]
pub struct GearPoint {
    /// |N| of every drive.
    pub gear_ratio: f64,
    /// The coupled loop at the pose.
    pub pose: PoseResult,
    /// Its eigenvalues [1/s].
    pub eigenvalues: Vec<Complex>,
    /// Every joint's designed poles, joint after joint [1/s].
    pub independent_poles: Vec<Complex>,
    /// The largest relative pole shift (as `pose.max_relative_pole_shift`).
    pub max_relative_pole_shift: f64,
}

/// What [`couple`] found.
#[derive(Clone, Debug, PartialEq)]
pub struct CoupleStudy {
    /// The model's name.
    pub model: String,
    /// The options it ran with (the sweep's pose filled in).
    pub options: CoupleOptions,
    /// The pose of the nominal comparison and of the sweep.
    pub at: Vec<f64>,
    /// The loop at `at` with the model's own drives: eigenvalues, designed poles, shifts.
    pub nominal: ClosedLoop,
    /// Every sampled pose, in the order drawn.
    pub poses: Vec<PoseResult>,
    /// The spread of the worst damping ratio over the poses.
    pub damping: Spread,
    /// The spread of the largest pole shift [1/s].
    pub shift: Spread,
    /// The spread of the largest relative pole shift.
    pub relative_shift: Spread,
    /// Indices into `poses` of the least damped (up to five, least first).
    pub least_damped: Vec<usize>,
    /// How many poses are unstable.
    pub unstable: usize,
    /// The gear-ratio sweep, in the order of `options.gear_ratios`.
    pub gear: Vec<GearPoint>,
}

/// Tuned gains of `opts.kind` for `model` (J_eff at the workspace mean, seed `opts.seed`).
fn tuned(model: &Model, actuators: &[ActuatorSpec], opts: &CoupleOptions) -> Result<ControllerSpec, InputError> {
    let n = model.nv();
    let mut t = Tuning::new(n, opts.omega, opts.zeta);
    t.seed = opts.seed;
    ControllerSpec::tuned(opts.kind, model, actuators, &t, &vec![1.0; n])
        .map_err(|e| InputError::new(format!("joint {} '{}'", e.joint + 1, e.name), e.to_string()))
}

fn actuators(model: &Model) -> Result<Vec<ActuatorSpec>, InputError> {
    ActuatorSpec::of_model(model)
        .map_err(|e| InputError::new(format!("joint {} '{}'", e.joint + 1, e.name), e.to_string()))
}

/// 0 on every joint, moved into its limits.
fn home(model: &Model) -> Vec<f64> {
    model.joints().iter().map(|j| 0.0f64.clamp(j.limits.lower, j.limits.upper)).collect()
}

fn check(model: &Model, opts: &CoupleOptions) -> Result<(), InputError> {
    if !opts.kind.is_independent() {
        return Err(InputError::new(
            "controller",
            format!("expected p, pd or pid (the independent-joint loops), found '{}'", opts.kind.name()),
        ));
    }
    for (name, v) in [("omega", opts.omega), ("zeta", opts.zeta)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(InputError::new(name, format!("expected a finite number > 0, found {v}")));
        }
    }
    if !(1..=crate::joint::MAX_SAMPLES).contains(&opts.samples) {
        return Err(InputError::new(
            "samples",
            format!("expected a count from 1 to {}, found {}", crate::joint::MAX_SAMPLES, opts.samples),
        ));
    }
    if let Some(n) = opts.gear_ratios.iter().find(|n| !(n.is_finite() && **n > 0.0)) {
        return Err(InputError::new("gear_ratios", format!("expected finite numbers > 0, found {n}")));
    }
    if let Some(q) = &opts.at {
        crate::dynamics::states::check_vector("at", q, model.nv())?;
    }
    Ok(())
}

/// The workspace study and the gear-ratio sweep of the module docs on `model` (its drives
/// as DC motors, or torque sources where a joint has none).
///
/// Errors: options out of range (the item names the option: `omega`, `zeta`, `samples`,
/// `gear_ratios`, `at`, `controller`), a drive without the constants a DC motor needs, a
/// joint no design can be made for.
pub fn couple(model: &Model, opts: &CoupleOptions) -> Result<CoupleStudy, InputError> {
    check(model, opts)?;
    let acts = actuators(model)?;
    let spec = tuned(model, &acts, opts)?;
    let at = opts.at.clone().unwrap_or_else(|| home(model));
    let nominal = closed_loop(model, &acts, &spec, &OperatingPoint::at_rest(&at))?;
    let mut rng = SplitMix64::new(opts.seed ^ 0xC0_0B1E);
    let mut poses = Vec::with_capacity(opts.samples);
    for _ in 0..opts.samples {
        let q = rng.configuration(model);
        let cl = closed_loop(model, &acts, &spec, &OperatingPoint::at_rest(&q))?;
        poses.push(PoseResult::of(&q, &cl));
    }
    let col = |f: fn(&PoseResult) -> f64| poses.iter().map(f).collect::<Vec<f64>>();
    let damping = Spread::of(&col(|p| p.min_damping_ratio));
    let shift = Spread::of(&col(|p| p.max_pole_shift));
    let relative_shift = Spread::of(&col(|p| p.max_relative_pole_shift));
    let mut order: Vec<usize> = (0..poses.len()).collect();
    order.sort_by(|&a, &b| poses[a].min_damping_ratio.total_cmp(&poses[b].min_damping_ratio));
    order.truncate(5);
    let unstable = poses.iter().filter(|p| !p.stable).count();
    let mut gear = Vec::with_capacity(opts.gear_ratios.len());
    for &n in &opts.gear_ratios {
        let mut m = model.clone();
        for k in 0..m.nv() {
            if let Some(mut d) = m.joint(k).drive.clone() {
                d.gear_ratio = n * d.gear_ratio.signum();
                m.set_drive(k, Some(d));
            }
        }
        let acts = actuators(&m)?;
        let spec = tuned(&m, &acts, opts)?;
        let cl = closed_loop(&m, &acts, &spec, &OperatingPoint::at_rest(&at))?;
        gear.push(GearPoint {
            gear_ratio: n,
            pose: PoseResult::of(&at, &cl),
            independent_poles: cl.independent_poles.iter().flatten().copied().collect(),
            max_relative_pole_shift: cl.max_relative_pole_shift,
            eigenvalues: cl.eigenvalues,
        });
    }
    Ok(CoupleStudy {
        model: model.name().to_string(),
        options: CoupleOptions { at: Some(at.clone()), ..opts.clone() },
        at,
        nominal,
        poses,
        damping,
        shift,
        relative_shift,
        least_damped: order,
        unstable,
        gear,
    })
}
