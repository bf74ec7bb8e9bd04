//! The independent-joint model of the lecture (docs/theory.md §3): each joint a motor with a
//! constant inertia, a damping and a gain, and everything else a disturbance.
//!
//! ```text
//! J_eff θ̈_m + B_eff θ̇_m = K V − r d,     J_eff = J_m + r² d_kk(q),  r = 1 / N
//! d_k = Σ_{j≠k} d_kj q̈_j  +  Σ_{i,j} c_ijk q̇_i q̇_j  +  g_k(q)
//!       (coupling)          (velocity terms)          (gravity)
//! ```
//!
//! d_kk(q) changes with the configuration; a design needs one number, so
//! [`inertia_stats`] samples the workspace and reports its min / mean / max, and how much
//! of J_eff the rotor is: with a high reduction N the link's share r² d_kk shrinks as 1/N²,
//! which is why geared joints behave nearly independently. [`disturbance`] splits d_k into
//! its parts at a state, [`disturbance_along`] takes its size along a motion
//! ([`disturbance_along_trajectory`]: along a reference trajectory).
//!
//! Everything here is motor side (θ_m = N q), as the lecture designs, unless a name says
//! `joint side`.

use crate::actuator::{Actuator, DcMotor, LinearActuator};
use crate::dynamics;
use crate::error::InputError;
use crate::model::Model;
use crate::rng::SplitMix64;
use crate::trajectory::Trajectory;
use crate::Data;

/// Rotor inertia J_m and gear ratio N of joint `k` (J_m = 0, N = 1 without a drive).
pub fn rotor_and_gear(model: &Model, k: usize) -> (f64, f64) {
    model.joint(k).drive.as_ref().map_or((0.0, 1.0), |d| (d.rotor_inertia, d.gear_ratio))
}

/// J_eff = J_m + d_kk(q) / N² at configuration `q` [kg·m², motor side], and d_kk(q)
/// [kg·m², joint side]. Rigid-body d_kk (the rotor is J_m, counted once).
pub fn effective_inertia(model: &Model, data: &mut Data, k: usize, q: &[f64]) -> (f64, f64) {
    let d_kk = dynamics::crba(model, data, q)[(k, k)];
    let (jm, n) = rotor_and_gear(model, k);
    (jm + d_kk / (n * n), d_kk)
}

/// J_eff of one joint over a sampled workspace.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct InertiaStats {
    /// Joint index (0-based, model order).
    pub joint: usize,
    /// Joint name.
    pub name: String,
    /// J_m [kg·m², motor side].
    pub rotor_inertia: f64,
    /// N.
    pub gear_ratio: f64,
    /// Smallest, mean and largest d_kk(q) [kg·m², joint side].
    pub link_min: f64,
    /// Mean d_kk(q) [kg·m², joint side].
    pub link_mean: f64,
    /// Largest d_kk(q) [kg·m², joint side].
    pub link_max: f64,
    /// Smallest J_eff [kg·m², motor side].
    pub min: f64,
    /// Mean J_eff [kg·m², motor side].
    pub mean: f64,
    /// Largest J_eff [kg·m², motor side].
    pub max: f64,
    /// Configuration where J_eff is smallest.
    pub q_min: Vec<f64>,
    /// Configuration where J_eff is largest.
    pub q_max: Vec<f64>,
    /// Largest |g_k(q)| over the samples [N·m, joint side]: the constant disturbance a
    /// PD loop must hold at rest.
    pub gravity_max: f64,
    /// Number of configurations sampled.
    pub samples: usize,
}

impl InertiaStats {
    /// The rotor's share of the mean J_eff, J_m / J_eff_mean (0 … 1).
    pub fn rotor_share(&self) -> f64 {
        share(self.rotor_inertia, self.mean)
    }

    /// The rotor's share at the largest J_eff (its smallest share).
    pub fn rotor_share_min(&self) -> f64 {
        share(self.rotor_inertia, self.max)
    }

    /// The rotor's share at the smallest J_eff (its largest share).
    pub fn rotor_share_max(&self) -> f64 {
        share(self.rotor_inertia, self.min)
    }

    /// J_eff_max / J_eff_min: how much the joint's inertia changes over the workspace.
    pub fn variation(&self) -> f64 {
        self.max / self.min
    }
}

fn share(jm: f64, j: f64) -> f64 {
    if j > 0.0 {
        jm / j
    } else {
        0.0
    }
}

/// Most workspace samples the CLI and the scenarios ask [`inertia_stats`] for: 10⁶ take
/// about a second on a six-joint arm, and J_eff's range has settled long before.
pub const MAX_SAMPLES: usize = 1_000_000;

/// J_eff of every joint over `samples` configurations drawn uniformly within the joint
/// limits (unbounded revolute joints: [−π, π]) from `seed`; the same seed gives the same
/// numbers. The mean is over the samples; min and max are the sampled extremes (the true
/// extremes lie at or beyond them).
pub fn inertia_stats(model: &Model, data: &mut Data, samples: usize, seed: u64) -> Vec<InertiaStats> {
    inertia_stats_with(model, data, samples, seed, true)
}

/// [`inertia_stats`], keeping each joint's `q_min` and `q_max` only when `configurations`
/// (else they are empty): without them the stats take O(n) memory, with them O(n²) — 400 MB
/// for a 5000-joint chain. d_kk comes from [`dynamics::crba_diagonal`], O(n) per sample.
pub fn inertia_stats_with(
    model: &Model,
    data: &mut Data,
    samples: usize,
    seed: u64,
    configurations: bool,
) -> Vec<InertiaStats> {
    let n = model.nv();
    let mut diagonal = vec![0.0; n];
    let samples = samples.max(1);
    let mut rng = SplitMix64::new(seed);
    let mut stats: Vec<InertiaStats> = (0..n)
        .map(|k| {
            let (jm, gear) = rotor_and_gear(model, k);
            InertiaStats {
                joint: k,
                name: model.joint(k).name.clone(),
                rotor_inertia: jm,
                gear_ratio: gear,
                link_min: f64::INFINITY,
                link_mean: 0.0,
                link_max: f64::NEG_INFINITY,
                min: f64::INFINITY,
                mean: 0.0,
                max: f64::NEG_INFINITY,
                q_min: Vec::new(),
                q_max: Vec::new(),
                gravity_max: 0.0,
                samples,
            }
        })
        .collect();
    for _ in 0..samples {
        let q = rng.configuration(model);
        dynamics::crba_diagonal(model, data, &q, &mut diagonal);
        dynamics::gravity(model, data, &q);
        for (k, s) in stats.iter_mut().enumerate() {
            let d_kk = diagonal[k];
            let j = s.rotor_inertia + d_kk / (s.gear_ratio * s.gear_ratio);
            s.link_mean += d_kk;
            s.mean += j;
            s.link_min = s.link_min.min(d_kk);
            s.link_max = s.link_max.max(d_kk);
            if j < s.min {
                s.min = j;
                if configurations {
                    s.q_min.clone_from(&q);
                }
            }
            if j > s.max {
                s.max = j;
                if configurations {
                    s.q_max.clone_from(&q);
                }
            }
            s.gravity_max = s.gravity_max.max(data.gravity[k].abs());
        }
    }
    for s in &mut stats {
        // a mean lies within the extremes; the clamp only removes summation rounding
        s.mean = (s.mean / samples as f64).clamp(s.min, s.max);
        s.link_mean = (s.link_mean / samples as f64).clamp(s.link_min, s.link_max);
    }
    stats
}

/// The disturbance d_k at one state, in its parts [N·m, joint side].
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct Disturbance {
    /// Σ_{j≠k} d_kj q̈_j: the other joints' accelerations.
    pub coupling: f64,
    /// (C(q, q̇) q̇)_k: centrifugal and Coriolis torques.
    pub velocity: f64,
    /// g_k(q).
    pub gravity: f64,
    /// The sum of the three.
    pub total: f64,
}

/// d_k and its parts at (q, q̇, q̈) (rigid-body terms; allocation-free).
pub fn disturbance(model: &Model, data: &mut Data, k: usize, q: &[f64], qd: &[f64], qdd: &[f64]) -> Disturbance {
    dynamics::crba(model, data, q);
    let mut coupling = 0.0;
    for j in 0..model.nv() {
        if j != k {
            coupling += data.mass[(k, j)] * qdd[j];
        }
    }
    let gravity = dynamics::gravity(model, data, q)[k];
    let velocity = dynamics::nonlinear_effects(model, data, q, qd)[k] - gravity;
    Disturbance { coupling, velocity, gravity, total: coupling + velocity + gravity }
}

/// d_k of every joint at (q, q̇, q̈) into `out` (len nv) [N·m]: one CRBA and one RNEA for all
/// joints, where [`disturbance`] splits one joint's into its parts. Allocation-free.
pub fn disturbance_totals(model: &Model, data: &mut Data, q: &[f64], qd: &[f64], qdd: &[f64], out: &mut [f64]) {
    out.copy_from_slice(dynamics::nonlinear_effects(model, data, q, qd));
    dynamics::crba(model, data, q);
    for (k, dk) in out.iter_mut().enumerate() {
        for j in 0..model.nv() {
            if j != k {
                *dk += data.mass[(k, j)] * qdd[j];
            }
        }
    }
}

/// The size of d_k along a motion: the largest |·| of each part and of the total, its RMS,
/// and when the total peaked.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct DisturbanceStats {
    /// Largest |part| over the motion (each part on its own).
    pub max_abs: Disturbance,
    /// RMS of the total.
    pub rms: f64,
    /// Time of the largest |total| [s].
    pub time_of_max: f64,
    /// Number of states.
    pub samples: usize,
}

impl DisturbanceStats {
    /// Whether every figure is a number (a motion too fast for f64 gives ±∞ or NaN).
    pub fn is_finite(&self) -> bool {
        let m = &self.max_abs;
        [m.coupling, m.velocity, m.gravity, m.total, self.rms].iter().all(|x| x.is_finite())
    }
}

/// [`DisturbanceStats`] of joint `k` over `states`, an iterator of (t, q, q̇, q̈). A state
/// whose d_k has no number makes the stats NaN ([`DisturbanceStats::is_finite`] false).
pub fn disturbance_along<'a, I>(model: &Model, data: &mut Data, k: usize, states: I) -> DisturbanceStats
where
    I: IntoIterator<Item = (f64, &'a [f64], &'a [f64], &'a [f64])>,
{
    let mut out = DisturbanceStats::default();
    let mut sum_sq = 0.0;
    for (t, q, qd, qdd) in states {
        let d = disturbance(model, data, k, q, qd, qdd);
        let m = &mut out.max_abs;
        // a NaN is kept, never swallowed (f64::max drops it): the stats then say "no number"
        let max = |a: f64, b: f64| if a.is_nan() || b.is_nan() { f64::NAN } else { a.max(b) };
        m.coupling = max(m.coupling, d.coupling.abs());
        m.velocity = max(m.velocity, d.velocity.abs());
        m.gravity = max(m.gravity, d.gravity.abs());
        if d.total.abs() > m.total || d.total.is_nan() || m.total.is_nan() || out.samples == 0 {
            m.total = d.total.abs();
            out.time_of_max = t;
        }
        sum_sq += d.total * d.total;
        out.samples += 1;
    }
    if out.samples > 0 {
        out.rms = (sum_sq / out.samples as f64).sqrt();
    }
    out
}

/// [`DisturbanceStats`] of joint `k` along `motion`: d_k at `steps` + 1 equally spaced times
/// t = i T / steps, i = 0 … steps, from its start to its duration T (both ends included;
/// `steps` at least 1).
pub fn disturbance_along_trajectory(
    model: &Model,
    data: &mut Data,
    k: usize,
    motion: &Trajectory,
    steps: usize,
) -> DisturbanceStats {
    let n = model.nv();
    let steps = steps.max(1);
    type State = (f64, Vec<f64>, Vec<f64>, Vec<f64>);
    let states: Vec<State> = (0..=steps)
        .map(|i| {
            let t = motion.duration() * i as f64 / steps as f64;
            let (mut q, mut qd, mut qdd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
            motion.sample(t, &mut q, &mut qd, &mut qdd);
            (t, q, qd, qdd)
        })
        .collect();
    disturbance_along(
        model,
        data,
        k,
        states.iter().map(|(t, q, qd, qdd)| (*t, q.as_slice(), qd.as_slice(), qdd.as_slice())),
    )
}

/// The independent-joint plant of joint `k` for design: J_eff (given), B_eff and K from
/// its drive's DC motor.
#[derive(Clone, Debug, PartialEq)]
pub struct JointPlant {
    /// Joint index (0-based).
    pub joint: usize,
    /// Joint name.
    pub name: String,
    /// The actuator's linear model (J_m, B_eff, K, N, V_max).
    pub actuator: LinearActuator,
    /// d_kk used [kg·m², joint side].
    pub link_inertia: f64,
    /// J_eff = J_m + d_kk / N² [kg·m², motor side].
    pub j_eff: f64,
}

impl JointPlant {
    /// The plant of joint `k` with actuator `act` and link inertia `d_kk` (joint side).
    pub fn new(model: &Model, k: usize, act: &dyn Actuator, d_kk: f64) -> Self {
        let a = act.linear();
        let j_eff = a.inertia + d_kk / (a.gear_ratio * a.gear_ratio);
        Self { joint: k, name: model.joint(k).name.clone(), actuator: a, link_inertia: d_kk, j_eff }
    }

    /// J_m / J_eff.
    pub fn rotor_share(&self) -> f64 {
        share(self.actuator.inertia, self.j_eff)
    }
}

/// The DC motor of joint `k`'s drive; the error says what is missing (no drive, or which
/// electrical constants) and names the joint.
pub fn dc_motor(model: &Model, k: usize) -> Result<DcMotor, InputError> {
    let joint = model.joint(k);
    let drive = joint.drive.as_ref().ok_or_else(|| {
        InputError::new(
            format!("joint {} '{}'", k + 1, joint.name),
            "has no drive; the joint model needs a DC motor (J_m, B_m, K_t, K_b, R_a, N): add a [links.drive] \
             table to the DH file or give a drives file (--drives)",
        )
    })?;
    DcMotor::from_drive(drive).map_err(|missing| {
        InputError::new(
            format!("joint {} '{}' drive", k + 1, joint.name),
            format!("lacks {}; the joint model needs K_t and R_a (K_b defaults to K_t)", missing.join(" and ")),
        )
    })
}

/// The independent-joint model of every joint of a model: J_eff over the sampled workspace
/// ([`inertia_stats`]) and the DC motor of each joint's drive (what `servolab joints` lists).
#[derive(Clone, Debug, PartialEq)]
pub struct Survey {
    /// The model's name.
    pub model: String,
    /// Workspace samples asked for.
    pub samples: usize,
    /// Seed of the sampling.
    pub seed: u64,
    /// Per joint, model order.
    pub stats: Vec<InertiaStats>,
    /// Per joint: its drive's DC motor, `None` where [`dc_motor`] has none.
    pub motors: Vec<Option<DcMotor>>,
}

/// The [`Survey`] of `model` over `samples` configurations drawn from `seed`.
pub fn survey(model: &Model, samples: usize, seed: u64) -> Survey {
    survey_with(model, samples, seed, true)
}

/// Most joints whose survey `servolab joints --json` prints with the configurations of each
/// joint's extremes (`q_min`, `q_max`; `--configurations` asks for them on any model): each is
/// n numbers, so n joints print 2 n² of them — 50 million for a 5000-joint chain.
pub const SURVEY_CONFIGURATIONS_MAX_JOINTS: usize = 64;

/// [`survey`], keeping the configurations of each joint's extremes (`q_min`, `q_max`) only
/// when `configurations` ([`inertia_stats_with`]): linear memory in the number of joints
/// without them.
pub fn survey_with(model: &Model, samples: usize, seed: u64, configurations: bool) -> Survey {
    // d_kk and g_k need no n × n matrix
    let mut data = Data::without_matrices(model);
    Survey {
        model: model.name().to_string(),
        samples,
        seed,
        stats: inertia_stats_with(model, &mut data, samples, seed, configurations),
        motors: (0..model.nv()).map(|k| dc_motor(model, k).ok()).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model;

    fn puma() -> Model {
        model::builtin::load("puma560").unwrap()
    }

    #[test]
    fn disturbance_parts_add_up_to_rnea_minus_the_diagonal_term() {
        // identity: τ = D q̈ + C q̇ + g, so τ_k − d_kk q̈_k = d_k
        let m = puma();
        let mut data = Data::new(&m);
        let q = [0.3, -0.5, 0.9, 0.2, -0.4, 1.1];
        let qd = [0.5, -1.0, 0.7, 1.5, -0.3, 0.8];
        let qdd = [1.0, 2.0, -1.5, 0.4, 3.0, -2.0];
        for k in 0..6 {
            let d = disturbance(&m, &mut data, k, &q, &qd, &qdd);
            let d_kk = dynamics::crba(&m, &mut data, &q)[(k, k)];
            let tau = dynamics::rnea(&m, &mut data, &q, &qd, &qdd)[k];
            assert!((d.total - (tau - d_kk * qdd[k])).abs() < 1e-12);
            assert!((d.coupling + d.velocity + d.gravity - d.total).abs() < 1e-15);
        }
        let mut all = [0.0; 6];
        disturbance_totals(&m, &mut data, &q, &qd, &qdd, &mut all);
        for k in 0..6 {
            let d = disturbance(&m, &mut data, k, &q, &qd, &qdd);
            assert!((all[k] - d.total).abs() < 1e-12 * d.total.abs().max(1.0));
        }
    }

    #[test]
    fn stats_bracket_every_sample_and_are_reproducible() {
        let m = puma();
        let mut data = Data::new(&m);
        let a = inertia_stats(&m, &mut data, 200, 7);
        let b = inertia_stats(&m, &mut data, 200, 7);
        assert_eq!(a, b);
        for s in &a {
            assert!(s.min <= s.mean && s.mean <= s.max);
            let (jmin, _) = effective_inertia(&m, &mut data, s.joint, &s.q_min);
            let (jmax, _) = effective_inertia(&m, &mut data, s.joint, &s.q_max);
            assert!((jmin - s.min).abs() < 1e-15 && (jmax - s.max).abs() < 1e-15);
            assert!(s.rotor_share_min() <= s.rotor_share() && s.rotor_share() <= s.rotor_share_max());
        }
    }
}
