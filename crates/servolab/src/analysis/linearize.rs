//! Exact linearization of the robot with its drives, and of the closed loop with its
//! independent-joint controllers, about an operating point (docs/theory.md §10).
//!
//! The open loop ([`plant`]) is the simulator's own right-hand side
//! ([`RobotPlant`](crate::sim::plant::RobotPlant)) differentiated:
//!
//! ```text
//! x = [q; q̇; i],  u = the commands (V for a DC motor, N·m for a torque source),  d = the disturbance
//! q̈ = FD(q, q̇, τ(u, q̇, i) − d)           (ABA with N² J_m and N² B_m q̇ + |N| T_c±)
//! DC motor, L_a = 0:  τ = N K_t (V − K_b N q̇) / R_a
//! DC motor, L_a > 0:  τ = N K_t i,   L_a di/dt = V − R_a i − K_b N q̇
//! torque source:      τ = u
//! ```
//!
//! so, with ∂q̈/∂q, ∂q̈/∂q̇ and D⁻¹ = ∂q̈/∂τ from Carpentier & Mansard's analytical ABA
//! derivatives ([`dynamics::aba_derivatives_with_drives`]):
//!
//! ```text
//! ∂q̈/∂q = ∂FD/∂q,   ∂q̈/∂q̇ = ∂FD/∂q̇ + D⁻¹ diag(∂τ/∂q̇),   ∂q̈/∂i_k = D⁻¹ e_k N K_t,
//! ∂q̈/∂u_k = D⁻¹ e_k ∂τ_k/∂u_k,   ∂q̈/∂d = −D⁻¹
//! ```
//!
//! The operating point is a motion (q₀, q̇₀, q̈₀) and the torque τ₀ = ID(q₀, q̇₀, q̈₀) (with the
//! drives) that makes it; u₀ is the command that applies τ₀. The linearization is of the
//! smooth part of the model: the commands and currents inside their limits (a saturated
//! command has zero derivative), and Coulomb friction, which is constant away from q̇ = 0, has
//! zero derivative there; at q̇₀ = 0 it has none (a jump) and only the viscous part N² B_m
//! is kept.
//!
//! The closed loop ([`closed_loop`]) adds the independent-joint P/PD/PID of
//! [`crate::control::pid::JointPid`] in continuous time (its sampling left out), motor side:
//!
//! ```text
//! u_k = K_p N (r_k − q_k) + z_k + D_k,   ż_k = K_i N (r_k − q_k)          (PID with K_i ≠ 0)
//! D_k = −K_d N q̇_k  (on the measurement)  or  K_d N (ṙ_k − q̇_k)  (on the error)
//! T_f Ḋ_k = raw D_k − D_k                                           (a derivative filter T_f > 0)
//! ```
//!
//! with the reference r (and its rate ṙ) as the input. Beside its eigenvalues stand the poles
//! the design placed for each joint alone, the roots of J_eff s² + (B_eff + K K_d) s + K K_p
//! (times s, plus K K_i, for a PID): −ζω ± ω√(ζ² − 1) and the PID's third pole
//! ([`crate::control::tuning::characteristic`]).

use super::Complex;
use crate::actuator::ActuatorSpec;
use crate::control::tuning::{characteristic, Derivative, Gains, Plant};
use crate::control::{ControllerKind, ControllerSpec};
use crate::dynamics;
use crate::error::InputError;
use crate::joint::JointPlant;
use crate::model::Model;
use crate::Data;
use nalgebra::DMatrix;

/// Where a model is linearized: a pose, a velocity and an acceleration (the motion the
/// robot follows there).
#[derive(Clone, Debug, PartialEq)]
pub struct OperatingPoint {
    /// q₀ [rad or m] (len nv).
    pub q: Vec<f64>,
    /// q̇₀ [rad/s or m/s] (len nv).
    pub qd: Vec<f64>,
    /// q̈₀ [rad/s² or m/s²] (len nv): the reference's acceleration.
    pub qdd: Vec<f64>,
}

impl OperatingPoint {
    /// At rest at `q`: q̇₀ = q̈₀ = 0.
    pub fn at_rest(q: &[f64]) -> Self {
        Self { q: q.to_vec(), qd: vec![0.0; q.len()], qdd: vec![0.0; q.len()] }
    }

    /// Checks the lengths against `n` joints and that every entry is finite; the error names
    /// the vector (`q`, `qd`, `qdd`) and the entry.
    pub fn check(&self, n: usize) -> Result<(), InputError> {
        for (name, v) in [("q", &self.q), ("qd", &self.qd), ("qdd", &self.qdd)] {
            dynamics::states::check_vector(name, v, n)?;
        }
        Ok(())
    }
}

/// A linear model ẋ = A x + B u + B_d d about an operating point (deviations from it).
#[derive(Clone, Debug, PartialEq)]
pub struct Linearization {
    /// The state names, in order: `q[joint]`, `qd[joint]` (every joint), `i[joint]` (motors
    /// with L_a > 0), then the controller's `z[joint]` (PID integrals) and `D[joint]`
    /// (derivative filters) in a closed loop.
    pub states: Vec<String>,
    /// The input names: `u[joint]` (open loop: the commands) or `r[joint]` (closed loop:
    /// the reference positions).
    pub inputs: Vec<String>,
    /// A = ∂ẋ/∂x (states × states).
    pub a: DMatrix<f64>,
    /// B = ∂ẋ/∂u (states × inputs).
    pub b: DMatrix<f64>,
    /// B_d = ∂ẋ/∂d (states × nv): d the disturbance torque at each joint [N·m or N],
    /// subtracted from the actuator's (as the simulator's `[disturbance]`).
    pub b_d: DMatrix<f64>,
    /// The state at the operating point: q₀, q̇₀, the currents i₀ and the controller states
    /// (the integrals hold u₀; the filters the derivative term).
    pub x0: Vec<f64>,
    /// The command at the operating point, u₀ [V or N·m] per joint: what applies τ₀.
    pub u0: Vec<f64>,
    /// The joint torque at the operating point, τ₀ = ID(q₀, q̇₀, q̈₀) with the drives [N·m or N].
    pub tau0: Vec<f64>,
}

/// ∂τ_k/∂u_k, ∂τ_k/∂q̇_k of joint k's actuator without a current state (L_a = 0 or a torque
/// source); for a motor with a current state, ∂τ/∂i = N K_t and the current's own row.
fn actuator_slopes(a: &ActuatorSpec) -> (f64, f64) {
    match a {
        ActuatorSpec::Motor(m) if m.inductance > 0.0 => (0.0, 0.0),
        ActuatorSpec::Motor(m) => {
            let n = m.gear_ratio;
            (n * m.torque_constant / m.resistance, -n * n * m.torque_constant * m.back_emf / m.resistance)
        }
        ActuatorSpec::Torque(_) => (1.0, 0.0),
    }
}

/// The open-loop linearization of `model` driven by `actuators` (one per joint, as the
/// simulator's [`crate::sim::Setup::actuators`]) about `op`: states q, q̇ and the currents of
/// the motors with L_a > 0; inputs the commands u (module docs for the equations).
///
/// Errors: a number of actuators other than `model.nv()`, or an operating point of the wrong
/// length or with a non-finite entry (the error names it).
pub fn plant(model: &Model, actuators: &[ActuatorSpec], op: &OperatingPoint) -> Result<Linearization, InputError> {
    let n = model.nv();
    if actuators.len() != n {
        return Err(InputError::new("actuators", format!("expected {n} (one per joint), found {}", actuators.len())));
    }
    op.check(n)?;
    let mut data = Data::new(model);
    let tau0 = dynamics::rnea_with_drives(model, &mut data, &op.q, &op.qd, &op.qdd).to_vec();
    let names: Vec<&str> = model.joints().iter().map(|j| j.name.as_str()).collect();
    let mut states: Vec<String> = names.iter().map(|s| format!("q[{s}]")).collect();
    states.extend(names.iter().map(|s| format!("qd[{s}]")));
    let mut current_index = vec![None; n];
    for (k, a) in actuators.iter().enumerate() {
        if matches!(a, ActuatorSpec::Motor(m) if m.inductance > 0.0) {
            current_index[k] = Some(states.len());
            states.push(format!("i[{}]", names[k]));
        }
    }
    let dim = states.len();
    let d = dynamics::aba_derivatives_with_drives(model, &mut data, &op.q, &op.qd, &tau0);
    let (dq, dqd, dinv) = (d.dqdd_dq.clone(), d.dqdd_dqd.clone(), d.dqdd_dtau.clone());
    let mut a = DMatrix::zeros(dim, dim);
    let mut b = DMatrix::zeros(dim, n);
    let mut b_d = DMatrix::zeros(dim, n);
    let mut x0 = op.q.clone();
    x0.extend_from_slice(&op.qd);
    x0.resize(dim, 0.0);
    let mut u0 = vec![0.0; n];
    for r in 0..n {
        a[(r, n + r)] = 1.0;
        for c in 0..n {
            a[(n + r, c)] = dq[(r, c)];
            a[(n + r, n + c)] = dqd[(r, c)];
            b_d[(n + r, c)] = -dinv[(r, c)];
        }
    }
    for (k, act) in actuators.iter().enumerate() {
        let (du, dqd_k) = actuator_slopes(act);
        for r in 0..n {
            a[(n + r, n + k)] += dinv[(r, k)] * dqd_k;
            b[(n + r, k)] = dinv[(r, k)] * du;
        }
        u0[k] = match act {
            ActuatorSpec::Motor(m) => {
                let nk = m.gear_ratio;
                let i0 = tau0[k] / (nk * m.torque_constant);
                if let Some(ix) = current_index[k] {
                    // τ = N K_t i;  L_a di/dt = V − R_a i − K_b N q̇
                    x0[ix] = i0;
                    for r in 0..n {
                        a[(n + r, ix)] = dinv[(r, k)] * nk * m.torque_constant;
                    }
                    a[(ix, ix)] = -m.resistance / m.inductance;
                    a[(ix, n + k)] = -m.back_emf * nk / m.inductance;
                    b[(ix, k)] = 1.0 / m.inductance;
                }
                m.resistance * i0 + m.back_emf * nk * op.qd[k]
            }
            ActuatorSpec::Torque(_) => tau0[k],
        };
    }
    let inputs = names.iter().map(|s| format!("u[{s}]")).collect();
    Ok(Linearization { states, inputs, a, b, b_d, x0, u0, tau0 })
}

/// The closed loop's linearization with its eigenvalues beside the independent-joint design.
#[derive(Clone, Debug, PartialEq)]
pub struct ClosedLoop {
    /// ẋ = A x + B r + B_d d: states the plant's and the controller's, inputs the reference
    /// positions r (`r[joint]`).
    pub linear: Linearization,
    /// ∂ẋ/∂ṙ (states × nv): the reference rate's feedthrough of a derivative on the error
    /// (zero with the derivative on the measurement).
    pub b_rate: DMatrix<f64>,
    /// The reference at the operating point [rad or m] (its rate is q̇₀): q₀ for a joint with
    /// an integral (which holds u₀, `linear.x0`), q₀ + (u₀ − D₀) / (K_p N) for a P/PD, the lag
    /// at which it applies u₀. With it the command at `linear.x0` is u₀.
    pub r0: Vec<f64>,
    /// The eigenvalues of A [1/s], sorted by real part then imaginary part.
    pub eigenvalues: Vec<Complex>,
    /// Per joint, the poles its design places for it alone [1/s]: the roots of the
    /// characteristic polynomial on its independent-joint plant.
    pub independent_poles: Vec<Vec<Complex>>,
    /// Per joint, the independent-joint plant the poles are of (the design's J_eff when the
    /// gains were tuned, J_m + d_kk(q₀)/N² at the operating point when they were given).
    pub plants: Vec<Plant>,
    /// The smallest damping ratio −Re λ / |λ| over the eigenvalues (< 0: unstable).
    pub min_damping_ratio: f64,
    /// The eigenvalue with the smallest damping ratio.
    pub least_damped: Complex,
    /// Every designed pole paired with a distinct coupled eigenvalue, the pairing whose
    /// largest distance is smallest (a bottleneck assignment): (joint, designed pole, coupled
    /// eigenvalue), joint order. Eigenvalues the design has no pole for
    /// (armature currents, derivative filters) stay unpaired.
    pub pairs: Vec<(usize, Complex, Complex)>,
    /// The largest |λ_coupled − λ_designed| over the pairs [1/s].
    pub max_pole_shift: f64,
    /// The largest |λ_coupled − λ_designed| / |λ_designed| over the pairs.
    pub max_relative_pole_shift: f64,
    /// Whether every eigenvalue has a negative real part.
    pub stable: bool,
}

/// The damping ratio of a pole λ: −Re λ / |λ| (1 for a stable real pole, 0 on the
/// imaginary axis and at 0, negative in the right half-plane).
pub fn damping_ratio(l: Complex) -> f64 {
    let m = l.norm();
    if m == 0.0 {
        0.0
    } else {
        -l.re / m
    }
}

pub use super::eig::eigenvalues;

/// The independent-joint plant of joint `k` a closed-loop comparison uses: the design's
/// when there is one, else the plant with J_eff at `q`.
fn joint_plant(
    model: &Model,
    data: &mut Data,
    spec: &ControllerSpec,
    act: &ActuatorSpec,
    k: usize,
    q: &[f64],
) -> Plant {
    match spec.designs.get(k).and_then(|d| d.as_ref()) {
        Some(d) => d.plant.clone(),
        None => {
            let d_kk = dynamics::crba(model, data, q)[(k, k)];
            Plant::from_joint(&JointPlant::new(model, k, act.actuator(), d_kk))
        }
    }
}

/// The closed loop of `model`, its `actuators` and the independent-joint controller `spec`
/// (P, PD or PID: K_p, K_d, K_i per joint, its derivative placement and filter) about `op`,
/// linearized (module docs); the reference r is the input. Its eigenvalues, each joint's
/// designed poles, the worst damping ratio and the largest pole shift.
///
/// Errors: a model-based `controller.type` (pd-gravity, feedforward, computed-torque: not
/// linearized here), gains for a different number of joints, and [`plant`]'s.
pub fn closed_loop(
    model: &Model,
    actuators: &[ActuatorSpec],
    spec: &ControllerSpec,
    op: &OperatingPoint,
) -> Result<ClosedLoop, InputError> {
    if spec.kind.is_model_based() {
        return Err(InputError::new(
            "controller.type",
            format!(
                "expected an independent-joint controller (p, pd or pid) to linearize, found '{}'",
                spec.kind.name()
            ),
        ));
    }
    if spec.lqr_coupled.is_some() {
        return Err(InputError::new(
            "controller.lqr.coupled",
            "the coupled LQR's closed loop is its own design's A − B K (control::CoupledLqr::poles); \
             linearize takes independent-joint laws (p, pd, pid, per-joint lqr)",
        ));
    }
    let n = model.nv();
    if spec.gains.len() != n {
        return Err(InputError::new(
            "controller.gains",
            format!("expected {n} entries (one per joint), found {}", spec.gains.len()),
        ));
    }
    let open = plant(model, actuators, op)?;
    let names: Vec<&str> = model.joints().iter().map(|j| j.name.as_str()).collect();
    let np = open.states.len();
    let gains: Vec<Gains> = spec.gains.clone();
    let gear: Vec<f64> = actuators.iter().map(|a| a.actuator().linear().gear_ratio).collect();
    // the per-joint LQR, u = k_θ N (r − q) + k_θ̇ N (ṙ − q̇), is the PD with its derivative on the error
    let on_error = spec.derivative == Derivative::Error || spec.kind == ControllerKind::Lqr;
    // the derivative term at the operating point (ṙ₀ = q̇₀: none on the error)
    let d0: Vec<f64> = (0..n).map(|k| if on_error { 0.0 } else { -gains[k].kd * gear[k] * op.qd[k] }).collect();
    let mut states = open.states.clone();
    let mut x0 = open.x0.clone();
    let mut r0 = op.q.clone();
    // controller states: the integrals (holding u₀), then the derivative filters
    let integral: Vec<Option<usize>> = (0..n)
        .map(|k| {
            (spec.kind == ControllerKind::Pid && gains[k].ki != 0.0).then(|| {
                states.push(format!("z[{}]", names[k]));
                x0.push(open.u0[k] - d0[k]);
                states.len() - 1
            })
        })
        .collect();
    for k in 0..n {
        let kp_n = gains[k].kp * gear[k];
        if integral[k].is_none() && kp_n != 0.0 {
            // a P/PD applies u₀ with a lag of the reference
            r0[k] += (open.u0[k] - d0[k]) / kp_n;
        }
    }
    let filtered = spec.derivative_filter > 0.0;
    let filter: Vec<Option<usize>> = (0..n)
        .map(|k| {
            (filtered && gains[k].kd != 0.0).then(|| {
                states.push(format!("D[{}]", names[k]));
                x0.push(d0[k]);
                states.len() - 1
            })
        })
        .collect();
    let dim = states.len();
    // u = G x + H r + H_rate ṙ (rows: joints)
    let mut g = DMatrix::zeros(n, dim);
    let mut h = DMatrix::zeros(n, n);
    let mut h_rate = DMatrix::zeros(n, n);
    for k in 0..n {
        let (gk, nk) = (gains[k], gear[k]);
        g[(k, k)] = -gk.kp * nk;
        h[(k, k)] = gk.kp * nk;
        if let Some(z) = integral[k] {
            g[(k, z)] = 1.0;
        }
        match filter[k] {
            Some(f) => g[(k, f)] = 1.0,
            None => {
                g[(k, n + k)] = -gk.kd * nk;
                if on_error {
                    h_rate[(k, k)] = gk.kd * nk;
                }
            }
        }
    }
    let mut a = DMatrix::zeros(dim, dim);
    let mut b = DMatrix::zeros(dim, n);
    let mut b_rate = DMatrix::zeros(dim, n);
    let mut b_d = DMatrix::zeros(dim, n);
    a.view_mut((0, 0), (np, np)).copy_from(&open.a);
    let bp = &open.b;
    a.view_mut((0, 0), (np, dim)).gemm(1.0, bp, &g, 1.0);
    b.view_mut((0, 0), (np, n)).copy_from(&(bp * &h));
    b_rate.view_mut((0, 0), (np, n)).copy_from(&(bp * &h_rate));
    b_d.view_mut((0, 0), (np, n)).copy_from(&open.b_d);
    let tf = spec.derivative_filter;
    for k in 0..n {
        let (gk, nk) = (gains[k], gear[k]);
        if let Some(z) = integral[k] {
            // ż = K_i N (r − q)
            a[(z, k)] = -gk.ki * nk;
            b[(z, k)] = gk.ki * nk;
        }
        if let Some(f) = filter[k] {
            // T_f Ḋ = −K_d N q̇ (+ K_d N ṙ) − D
            a[(f, f)] = -1.0 / tf;
            a[(f, n + k)] = -gk.kd * nk / tf;
            if on_error {
                b_rate[(f, k)] = gk.kd * nk / tf;
            }
        }
    }
    let inputs = names.iter().map(|s| format!("r[{s}]")).collect();
    let linear = Linearization { states, inputs, a, b, b_d, x0, u0: open.u0, tau0: open.tau0 };
    let eigenvalues = eigenvalues(&linear.a);
    let mut data = Data::new(model);
    let plants: Vec<Plant> = (0..n).map(|k| joint_plant(model, &mut data, spec, &actuators[k], k, &op.q)).collect();
    let independent_poles: Vec<Vec<Complex>> = (0..n)
        .map(|k| {
            let mut gk = gains[k];
            if spec.kind != ControllerKind::Pid {
                gk.ki = 0.0;
            }
            characteristic(&plants[k], &gk).roots()
        })
        .collect();
    Ok(compare_poles(linear, b_rate, r0, eigenvalues, independent_poles, plants))
}

/// Pairs the designed poles with the coupled eigenvalues and takes the damping and shifts.
fn compare_poles(
    linear: Linearization,
    b_rate: DMatrix<f64>,
    r0: Vec<f64>,
    eigenvalues: Vec<Complex>,
    independent_poles: Vec<Vec<Complex>>,
    plants: Vec<Plant>,
) -> ClosedLoop {
    let (mut min_zeta, mut least) = (f64::INFINITY, Complex::new(f64::NAN, f64::NAN));
    for &l in &eigenvalues {
        let z = damping_ratio(l);
        if z < min_zeta || z.is_nan() {
            min_zeta = z;
            least = l;
        }
    }
    // pairing: the matching of every designed pole to a distinct eigenvalue whose largest
    // distance is smallest (a bottleneck assignment), so that joints with the same design
    // cannot trade poles to look worse
    let designed: Vec<(usize, Complex)> =
        independent_poles.iter().enumerate().flat_map(|(k, p)| p.iter().map(move |&l| (k, l))).collect();
    let matched = bottleneck_matching(&designed.iter().map(|d| d.1).collect::<Vec<_>>(), &eigenvalues);
    let mut pairs: Vec<(usize, Complex, Complex)> = matched
        .iter()
        .enumerate()
        .filter_map(|(i, j)| j.map(|j| (designed[i].0, designed[i].1, eigenvalues[j])))
        .collect();
    pairs.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.re.total_cmp(&b.1.re)).then(a.1.im.total_cmp(&b.1.im)));
    let max_pole_shift = pairs.iter().map(|(_, p, e)| (e - p).norm()).fold(0.0, f64::max);
    let max_relative_pole_shift = pairs
        .iter()
        .map(|(_, p, e)| if p.norm() > 0.0 { (e - p).norm() / p.norm() } else { (e - p).norm() })
        .fold(0.0, f64::max);
    let stable = eigenvalues.iter().all(|l| l.re < 0.0);
    ClosedLoop {
        linear,
        b_rate,
        r0,
        eigenvalues,
        independent_poles,
        plants,
        min_damping_ratio: min_zeta,
        least_damped: least,
        pairs,
        max_pole_shift,
        max_relative_pole_shift,
        stable,
    }
}

/// For each of `from`, the index of a distinct element of `to` (`None` when `to` runs out),
/// chosen so that the largest |to − from| over the pairs is as small as possible: the smallest
/// distance threshold at which a bipartite matching covers every `from` (Kuhn's augmenting
/// paths), found by bisection over the sorted distances; ties resolved towards the nearer
/// partner by trying the candidates nearest first.
fn bottleneck_matching(from: &[Complex], to: &[Complex]) -> Vec<Option<usize>> {
    let (n, m) = (from.len(), to.len());
    let dist = |i: usize, j: usize| {
        let d = (to[j] - from[i]).norm();
        if d.is_nan() {
            f64::INFINITY
        } else {
            d
        }
    };
    // each row's candidates, nearest first
    let order: Vec<Vec<usize>> = (0..n)
        .map(|i| {
            let mut c: Vec<usize> = (0..m).collect();
            c.sort_by(|&a, &b| dist(i, a).total_cmp(&dist(i, b)));
            c
        })
        .collect();
    let matching = |limit: f64| -> (usize, Vec<Option<usize>>) {
        let mut owner: Vec<Option<usize>> = vec![None; m];
        let mut count = 0;
        for i in 0..n {
            let mut seen = vec![false; m];
            if augment(i, limit, &order, &dist, &mut owner, &mut seen) {
                count += 1;
            }
        }
        let mut of = vec![None; n];
        for (j, o) in owner.iter().enumerate() {
            if let Some(i) = o {
                of[*i] = Some(j);
            }
        }
        (count, of)
    };
    let full = n.min(m);
    let mut cands: Vec<f64> = (0..n).flat_map(|i| (0..m).map(move |j| (i, j))).map(|(i, j)| dist(i, j)).collect();
    cands.sort_by(f64::total_cmp);
    cands.dedup();
    let (mut lo, mut hi) = (0, cands.len());
    while lo < hi {
        let mid = (lo + hi) / 2;
        if matching(cands[mid]).0 >= full {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    matching(cands.get(lo).copied().unwrap_or(f64::INFINITY)).1
}

/// Kuhn's augmenting path from row `i` through the candidates within `limit`.
fn augment(
    i: usize,
    limit: f64,
    order: &[Vec<usize>],
    dist: &dyn Fn(usize, usize) -> f64,
    owner: &mut [Option<usize>],
    seen: &mut [bool],
) -> bool {
    for &j in &order[i] {
        if dist(i, j) > limit {
            break;
        }
        if seen[j] {
            continue;
        }
        seen[j] = true;
        if owner[j].is_none() || augment(owner[j].unwrap(), limit, order, dist, owner, seen) {
            owner[j] = Some(i);
            return true;
        }
    }
    false
}
