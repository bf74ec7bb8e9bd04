//! A run judged against its linear design: per joint, the gains, the steady-state error
//! the independent-joint model predicts (with the band static friction leaves) beside the
//! simulated one, the step metrics, the peak command and the time at its limit, the largest
//! disturbance d_k. The one place that knows what each controller kind predicts. And the
//! tuned designs' warnings ([`design_warnings`]).

use crate::analysis::sampled::{step_metrics, SampledStep};
use crate::control::ControllerKind;
use crate::dynamics;
use crate::sim::setup::{ReferenceKind, Setup};
use crate::sim::RunOutput;
use crate::Data;
use nalgebra::DMatrix;

/// Per-joint results of a run, with the linear design's predictions beside them.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct JointSummary {
    /// Joint name.
    pub joint: String,
    /// The controller type: `p`, `pd`, `pid`, `pd-gravity`, `feedforward` or
    /// `computed-torque`.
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
    /// target and the run's end.
    pub ess_predicted: f64,
    /// How far static (Coulomb) friction can hold the loop from that prediction, either way
    /// [rad]: r² c_k / (K K_p) with c_k = |N| max(T_c+, |T_c−|) for P/PD, PD + gravity and
    /// feedforward (their friction compensation follows q̇_d, 0 at rest); Σ_j |(K_p⁻¹ M̂⁻¹)_kj| c_j
    /// for computed torque; 0 with integral action or no friction. The linear design does
    /// not see friction; a joint at rest may stop anywhere in this band.
    pub ess_friction_bound: f64,
    /// The simulated final error q_d − q [rad].
    pub ess_simulated: f64,
    /// Overshoot of the simulated step [%] (python-control's data rules), measured from the
    /// start of the motion towards the target. This and the times below are `None` when the
    /// joint does not move, and for a via path (which passes beyond its target on purpose).
    pub overshoot: Option<f64>,
    /// 10–90 % rise time [s].
    pub rise_time: Option<f64>,
    /// 2 % settling time [s] (None: never settled within the run).
    pub settling_time: Option<f64>,
    /// Largest |command| [V or N·m].
    pub peak_voltage: f64,
    /// Share of samples at the command limit (0 … 1).
    pub saturated_fraction: f64,
    /// Largest |d_k| along the run [N·m].
    pub max_disturbance: f64,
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
    (0..n)
        .map(|k| {
            let g = c.gains[k];
            let lin = s.actuators[k].actuator().linear();
            let r = 1.0 / lin.gear_ratio;
            let (ess_predicted, ess_friction_bound) = match (&ct, c.kind) {
                (Some((e, band)), _) => (e[k], band[k]),
                (None, ControllerKind::ComputedTorque) => (f64::NAN, f64::NAN),
                _ if g.ki != 0.0 => (0.0, 0.0),
                _ => (r * r * load[k] / (lin.gain * g.kp), r * r * coulomb[k] / (lin.gain * g.kp)),
            };
            let ess_simulated = tr.error[k].last().copied().unwrap_or(f64::NAN);
            let start = s.reference.start[k];
            let target = s.reference.target[k];
            let m = if (target - start).abs() > 0.0 && s.reference.kind != ReferenceKind::Via {
                step_metrics(&SampledStep { time: &tr.time, y: &tr.q[k], start, t0: step_at }, 0.02, (0.1, 0.9))
            } else {
                None
            };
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
                settling_time: m.as_ref().and_then(|m| m.settling_time),
                peak_voltage: peak,
                saturated_fraction: saturated,
                max_disturbance: out.max_disturbance.get(k).copied().unwrap_or(0.0),
            }
        })
        .collect()
}

/// The tuned designs' warnings (saturation, stability, K_d < 0), one line each:
/// `joint N 'NAME': LIMIT: MESSAGE`.
pub fn design_warnings(s: &Setup) -> Vec<String> {
    let mut out = Vec::new();
    for (k, d) in s.controller.designs.iter().enumerate() {
        if let Some(d) = d {
            for w in &d.warnings {
                out.push(format!("joint {} '{}': {}: {}", k + 1, s.model.joint(k).name, w.limit, w.message));
            }
        }
    }
    out
}
