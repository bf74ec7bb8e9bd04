//! A run judged against its linear design: per joint, the gains, the steady-state error
//! the independent-joint model predicts (with the band static friction leaves) beside the
//! simulated one, the step metrics, the peak command and the time at its limit, the largest
//! disturbance d_k, and how the joint ended up ([`JointStatus`]). The one place that knows
//! what each controller kind predicts. And the linear checks of the loop each joint runs,
//! tuned or given ([`linear_checks`], [`design_warnings`]).
//!
//! Step metrics are measured against the commanded step (from its start value to its
//! target, [`commanded_step`]) over the window before a scheduled `[disturbance]` starts.
//! The status judges that window and, when a disturbance comes on later, the rest of the run
//! ([`judge`], band ±2 % of the step); a joint that is not [`JointStatus::Settled`] gets no
//! settling time and no simulated e_ss, a failed run no metrics at all.

use crate::analysis::sampled::{commanded_step, judge, CommandedStep, JointStatus};
use crate::control::tuning::{analyze, holding_warning, Design, DesignOptions, Gains, Plant, WarningKind};
use crate::control::{ControllerKind, Tuning};
use crate::dynamics;
use crate::joint::{self, JointPlant};
use crate::sim::setup::{ReferenceKind, Setup};
use crate::sim::RunOutput;
use crate::Data;
use nalgebra::DMatrix;

/// The settling band of the simulated step metrics: ±2 % of the commanded step.
pub const SETTLING_THRESHOLD: f64 = 0.02;
/// The rise-time levels of the simulated step metrics: 10 % and 90 % of the commanded step.
pub const RISE_LIMITS: (f64, f64) = (0.1, 0.9);
/// The band [rad or m] a joint is judged with when no joint of the run moves (otherwise a
/// joint that does not move is judged with 2 % of the run's largest step).
pub const REST_BAND: f64 = 1e-3;

/// Per-joint results of a run, with the linear design's predictions beside them.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct JointSummary {
    /// Joint name.
    pub joint: String,
    /// The controller type: `p`, `pd`, `pid`, `pd-gravity`, `feedforward`,
    /// `computed-torque` or `lqr` (K_p = k_θ, K_d = k_θ̇).
    pub controller: String,
    /// K_p: motor side in command units (V/rad, N·m/rad for a torque source); for computed
    /// torque the joint-side acceleration gain [1/s²] (and K_d [1/s]).
    pub kp: f64,
    /// K_d.
    pub kd: f64,
    /// K_i.
    pub ki: f64,
    /// Steady-state error predicted at rest at the target [rad, joint side], from the
    /// static balance τ = g(q_target) + d (docs/theory.md §4's e_ss = r D / (K K_p) with the
    /// load torque that is left uncompensated):
    /// - P/PD: r² (g_k + d_k) / (K K_p); PID: 0 (integral action);
    /// - PD + gravity and feedforward (both command ĝ(q_d) at rest, ĝ the controller's
    ///   model's gravity): r² (g_k − ĝ_k + d_k) / (K K_p) — 0 when the model is exact and
    ///   there is no disturbance;
    /// - computed torque (it commands M̂(q) K_p e + ĝ at rest): e = K_p⁻¹ M̂⁻¹ (g − ĝ + d),
    ///   M̂ the controller's mass matrix with the rotors at q_target, joint k's entry — also
    ///   0 when exact (NaN when M̂ is singular there). A linear prediction: M̂, g and ĝ are
    ///   taken at the target, not where the arm rests.
    ///
    /// r = 1/N, K = K_t/R_a for a DC motor (r = K = 1 for a torque source); g, d at the
    /// target and the run's end. NaN (null in JSON) when the linear loop the joint runs is
    /// unstable ([`linear_checks`]): there is no steady state to predict.
    pub ess_predicted: f64,
    /// How far static (Coulomb) friction can hold the loop from that prediction, either way
    /// [rad]: r² c_k / (K K_p) with c_k = |N| max(T_c+, |T_c−|) for P/PD, PD + gravity and
    /// feedforward (their friction compensation follows q̇_d, 0 at rest); Σ_j |(K_p⁻¹ M̂⁻¹)_kj| c_j
    /// for computed torque; 0 with integral action or no friction. The linear design does
    /// not see friction; a joint at rest may stop anywhere in this band.
    pub ess_friction_bound: f64,
    /// The simulated final error q_d − q [rad]; NaN (null) unless `status` is settled.
    pub ess_simulated: f64,
    /// Overshoot of the simulated step past the target [%] of the commanded step, over the
    /// window before a scheduled disturbance ([`commanded_step`]). This and the times below
    /// are `None` when the joint does not move, for a via path (which passes beyond its
    /// target on purpose), and for a failed run.
    pub overshoot: Option<f64>,
    /// 10–90 % rise time [s] (of the commanded step).
    pub rise_time: Option<f64>,
    /// 2 % settling time [s] of the step, inside its window: `None` unless the step came to
    /// rest before the window ends and `status` is settled.
    pub settling_time: Option<f64>,
    /// How the joint ended up: `failed` when the run stopped early; `oscillating` when the
    /// step's window or, after a later disturbance, the rest of the run holds a sustained
    /// oscillation ([`judge`]); else `settled` or `not-settled` by whether the run's end is at
    /// rest.
    pub status: JointStatus,
    /// Whether the linear loop the joint runs is stable (`None`: no linear check, e.g.
    /// computed torque or a plant it cannot be made for).
    pub linear_stable: Option<bool>,
    /// Largest |command| [V or N·m].
    pub peak_voltage: f64,
    /// Share of samples at the command limit (0 … 1).
    pub saturated_fraction: f64,
    /// Largest |d_k| along the run [N·m].
    pub max_disturbance: f64,
    /// Type `lqr`: the joint's LQR (its weights, K = [k_θ, k_θ̇] — the `kp`, `kd` above — and
    /// closed-loop poles); absent for the other types.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lqr: Option<LqrSummary>,
}

/// One joint's LQR in a run's summary.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct LqrSummary {
    /// q_θ [1/rad², motor side].
    pub q_pos: f64,
    /// q_θ̇ [s²/rad², motor side].
    pub q_vel: f64,
    /// r [1/V²].
    pub r: f64,
    /// [k_θ, k_θ̇] (V/rad, V·s/rad, motor side).
    pub k: [f64; 2],
    /// eig(A − B K) as [re, im].
    pub poles: Vec<[f64; 2]>,
}

impl LqrSummary {
    /// The summary of `l`.
    pub fn of(l: &crate::control::JointLqr) -> Self {
        Self {
            q_pos: l.weights.q_pos,
            q_vel: l.weights.q_vel,
            r: l.weights.r,
            k: l.k,
            poles: l.poles.iter().map(|p| [p.re, p.im]).collect(),
        }
    }
}

/// The summary rows of a run.
pub fn summarize(s: &Setup, out: &RunOutput) -> Vec<JointSummary> {
    let n = s.model.nv();
    let mut data = Data::new(&s.model);
    let g_target = dynamics::gravity(&s.model, &mut data, &s.reference.target).to_vec();
    let tr = &out.trace;
    let t_end = tr.time.last().copied().unwrap_or(0.0);
    // the response to the final target, from when the motion starts
    let step_at = s.reference.motion_start();
    // the static load left uncompensated at the target: g − ĝ + d
    let c = &s.controller;
    let compensated = match (c.kind.is_model_based(), &c.model) {
        (true, Some(m)) => dynamics::gravity(m, &mut Data::new(m), &s.reference.target).to_vec(),
        _ => vec![0.0; n],
    };
    let load: Vec<f64> = (0..n).map(|k| g_target[k] - compensated[k] + s.disturbance.at(t_end, k)).collect();
    let coulomb: Vec<f64> = (0..n)
        .map(|k| {
            s.model.joint(k).drive.as_ref().map_or(0.0, |d| d.gear_ratio.abs() * d.coulomb_pos.max(-d.coulomb_neg))
        })
        .collect();
    // computed torque: e = K_p⁻¹ M̂⁻¹ (g − ĝ + d), and the friction band through the same map
    let ct = match (c.kind, &c.model) {
        (ControllerKind::ComputedTorque, Some(m)) => {
            let mass = dynamics::crba_with_drives(m, &mut Data::new(m), &s.reference.target).clone();
            mass.try_inverse().map(|inv| {
                let map = DMatrix::from_fn(n, n, |k, j| inv[(k, j)] / c.gains[k].kp);
                let e: Vec<f64> = (0..n).map(|k| (0..n).map(|j| map[(k, j)] * load[j]).sum()).collect();
                let band: Vec<f64> = (0..n).map(|k| (0..n).map(|j| map[(k, j)].abs() * coulomb[j]).sum()).collect();
                (e, band)
            })
        }
        _ => None,
    };
    let checks = linear_checks(s);
    let failed = out.failure.is_some();
    let deltas: Vec<f64> = (0..n).map(|k| s.reference.target[k] - s.reference.start[k]).collect();
    let largest = deltas.iter().fold(0.0f64, |m, d| m.max(d.abs()));
    // the step's window ends where a scheduled disturbance comes on
    let d_start = s.disturbance.start;
    let disturbed_later = !s.disturbance.is_zero() && d_start > step_at && d_start < t_end;
    let window_end = if disturbed_later { d_start } else { f64::INFINITY };
    (0..n)
        .map(|k| {
            let g = c.gains[k];
            let lin = s.actuators[k].actuator().linear();
            let r = 1.0 / lin.gear_ratio;
            let integral = c.kind == ControllerKind::Pid && g.ki != 0.0;
            let linear_stable = checks[k].as_ref().map(|d| if integral { d.pid.stable } else { d.pd.stable });
            let (mut ess_predicted, ess_friction_bound) = match (&ct, c.kind) {
                (Some((e, band)), _) => (e[k], band[k]),
                (None, ControllerKind::ComputedTorque) => (f64::NAN, f64::NAN),
                _ if g.ki != 0.0 => (0.0, 0.0),
                _ => (r * r * load[k] / (lin.gain * g.kp), r * r * coulomb[k] / (lin.gain * g.kp)),
            };
            if linear_stable == Some(false) {
                ess_predicted = f64::NAN;
            }
            let start = s.reference.start[k];
            let target = s.reference.target[k];
            let band = if deltas[k] != 0.0 {
                SETTLING_THRESHOLD * deltas[k].abs()
            } else if largest > 0.0 {
                SETTLING_THRESHOLD * largest
            } else {
                REST_BAND
            };
            let (time, q) = (&tr.time[..], &tr.q[k][..]);
            let m = if !failed && deltas[k] != 0.0 && s.reference.kind != ReferenceKind::Via {
                commanded_step(
                    &CommandedStep { time, y: q, start, target, t0: step_at, t1: window_end },
                    SETTLING_THRESHOLD,
                    RISE_LIMITS,
                )
            } else {
                None
            };
            let status = if failed {
                JointStatus::Failed
            } else {
                // the step's window (from the motion's start) and, after a later disturbance,
                // the rest of the run: an oscillation in either counts; at rest or not is the
                // run's end, where e_ss is read
                let from = time.iter().position(|&t| t >= step_at - 1e-12).unwrap_or(time.len());
                let split = time.iter().position(|&t| t >= window_end).unwrap_or(time.len()).max(from);
                let first = m.as_ref().map_or_else(|| judge(&time[from..split], &q[from..split], band), |m| m.status);
                if split < time.len() {
                    match (first, judge(&time[split..], &q[split..], band)) {
                        (JointStatus::Oscillating, _) => JointStatus::Oscillating,
                        (_, end) => end,
                    }
                } else {
                    first
                }
            };
            let settled = status == JointStatus::Settled;
            // the step's own settling, inside its window
            let step_settled = m.as_ref().is_some_and(|m| m.status == JointStatus::Settled);
            let ess_simulated = if settled { tr.error[k].last().copied().unwrap_or(f64::NAN) } else { f64::NAN };
            let cmd = &tr.command[k];
            let peak = cmd.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let saturated = match lin.command_limit {
                Some(l) if !cmd.is_empty() => {
                    cmd.iter().filter(|v| v.abs() >= l * (1.0 - 1e-9)).count() as f64 / cmd.len() as f64
                }
                _ => 0.0,
            };
            JointSummary {
                joint: s.model.joint(k).name.clone(),
                controller: s.controller.kind.name().into(),
                kp: g.kp,
                kd: g.kd,
                ki: g.ki,
                ess_predicted,
                ess_friction_bound,
                ess_simulated,
                overshoot: m.as_ref().map(|m| m.overshoot),
                rise_time: m.as_ref().and_then(|m| m.rise_time),
                settling_time: m.as_ref().and_then(|m| m.settling_time).filter(|_| settled && step_settled),
                status,
                linear_stable,
                peak_voltage: peak,
                saturated_fraction: saturated,
                max_disturbance: out.max_disturbance.get(k).copied().unwrap_or(0.0),
                lqr: c.lqr.get(k).map(LqrSummary::of),
            }
        })
        .collect()
}

/// The linear loop each joint runs, analysed on its independent-joint plant
/// ([`analyze`]): for P, PD, PID, and the PD loop of PD + gravity and feedforward (gravity
/// compensated, the loop at rest is the PD's). The plant is the tuned design's (J_eff as
/// tuned) or, for given gains, J_eff at the mean over [`Tuning::DEFAULT_SAMPLES`] workspace
/// samples (seed [`Tuning::DEFAULT_SEED`]), as `servolab tune` takes it; the voltage check's
/// step is the joint's reference step (1 rad where it does not move). A tuned design whose
/// gains are the running ones is kept as it is. `None` for computed torque and for a joint
/// whose plant cannot be analysed (no J_eff > 0).
pub fn linear_checks(s: &Setup) -> Vec<Option<Design>> {
    let c = &s.controller;
    let n = s.model.nv();
    if c.kind == ControllerKind::ComputedTorque {
        return vec![None; n];
    }
    let mut means: Option<Vec<f64>> = None;
    (0..n)
        .map(|k| {
            let g = c.gains[k];
            let ki = if c.kind == ControllerKind::Pid { g.ki } else { 0.0 };
            if let Some(d) = &c.designs[k] {
                let designed = if ki != 0.0 { d.pid.gains } else { d.pd.gains };
                if designed == (Gains { ki, ..g }) {
                    return Some(d.clone());
                }
            }
            let plant = match &c.designs[k] {
                Some(d) => d.plant.clone(),
                None => {
                    let d_kk = means.get_or_insert_with(|| {
                        let mut data = Data::new(&s.model);
                        joint::inertia_stats(&s.model, &mut data, Tuning::DEFAULT_SAMPLES, Tuning::DEFAULT_SEED)
                            .iter()
                            .map(|st| st.link_mean)
                            .collect()
                    })[k];
                    Plant::from_joint(&JointPlant::new(&s.model, k, s.actuators[k].actuator(), d_kk))
                }
            };
            let step = s.reference.target[k] - s.reference.start[k];
            let mut opts = DesignOptions::new(1.0);
            opts.ki = Some(ki);
            opts.step = if step != 0.0 { step } else { 1.0 };
            opts.pid_derivative = c.derivative;
            analyze(&plant, &g, &opts).ok()
        })
        .collect()
}

/// The warnings of the loop each joint runs, tuned or given ([`linear_checks`]), one line
/// each, `joint N 'NAME': LIMIT: MESSAGE`: only the controller in use's (a PD run says no PID
/// warning), the voltage of a step only for joints whose reference moves, and for every
/// joint with a command limit the holding-torque check r·|g|max/K against it (|g|max the
/// larger of |g_k| at the reference's start and target). First, the settings' own
/// ([`SimulationSettings::warnings`](crate::sim::SimulationSettings::warnings): a record rate
/// moved onto the control grid).
pub fn design_warnings(s: &Setup) -> Vec<String> {
    let mut out = s.simulation.warnings();
    let c = &s.controller;
    let mut data = Data::new(&s.model);
    let g_start = dynamics::gravity(&s.model, &mut data, &s.reference.start).to_vec();
    let g_target = dynamics::gravity(&s.model, &mut data, &s.reference.target).to_vec();
    for (k, d) in linear_checks(s).into_iter().enumerate() {
        let name = &s.model.joint(k).name;
        let moves = s.reference.target[k] != s.reference.start[k];
        let integral = c.kind == ControllerKind::Pid && c.gains[k].ki != 0.0;
        if let Some(d) = &d {
            for w in &d.warnings {
                if w.scope.concerns(integral) && (moves || w.limit != WarningKind::Voltage) {
                    out.push(format!("joint {} '{name}': {}: {}", k + 1, w.limit, w.message));
                }
            }
        }
        let plant = Plant::from_joint(&JointPlant::new(&s.model, k, s.actuators[k].actuator(), 0.0));
        let g = g_start[k].abs().max(g_target[k].abs());
        if let Some(w) = holding_warning(&plant, g, "at the reference's start and target") {
            out.push(format!("joint {} '{name}': {}: {}", k + 1, w.limit, w.message));
        }
    }
    out
}

/// Per joint, J_eff's range over the workspace sample its gains were tuned on (the
/// `[controller.tune]` samples and seed, [`joint::inertia_stats`], the same numbers the
/// design took J_eff from) — for a tuned P/PD/PID joint whose J_eff varies; `None` for given
/// gains, a model-based controller, or a J_eff that does not vary (a bare `[plant]`).
pub fn tuned_inertia(s: &Setup) -> Vec<Option<joint::InertiaStats>> {
    let n = s.model.nv();
    let c = &s.controller;
    let linear = matches!(c.kind, ControllerKind::P | ControllerKind::Pd | ControllerKind::Pid);
    let Some(t) = c.tuning.as_ref().filter(|_| linear && c.designs.iter().any(Option::is_some)) else {
        return vec![None; n];
    };
    let mut data = Data::new(&s.model);
    joint::inertia_stats(&s.model, &mut data, t.samples, t.seed)
        .into_iter()
        .enumerate()
        .map(|(k, st)| {
            let varies = st.max - st.min > 1e-12 * st.max.abs();
            (varies && c.designs.get(k).is_some_and(Option::is_some)).then_some(st)
        })
        .collect()
}
