//! The damped least-squares (Levenberg–Marquardt) solver behind [`solve_ik`].

use super::{IkOptions, IkSolution, IkTarget};
use crate::error::InputError;
use crate::kinematics::{forward_kinematics, frame_jacobian};
use crate::model::{JointKind, Model};
use crate::rng::SplitMix64;
use crate::spatial::{Mat3, Vec3};
use crate::Data;
use nalgebra::{DMatrix, Matrix6, Vector6};
use std::f64::consts::TAU;

/// Bias b of the damping λ = μ (E + b) (dimensionless, like E).
const DAMPING_BIAS: f64 = 1e-6;
/// Bounds of the trust factor μ; past `MU_MAX` every step is refused: a local minimum.
const MU_MIN: f64 = 1e-3;
const MU_MAX: f64 = 1e10;
/// Largest joint step per iteration [rad], or [ℓ] for prismatic joints.
const MAX_STEP: f64 = 1.0;
/// An attempt stalls after this many accepted steps that each lower E by less than
/// `STALL_RATIO` of itself.
const STALL_STEPS: usize = 5;
const STALL_RATIO: f64 = 1e-2;

/// Finds `q` within the joint limits such that frame `frame` reaches `target`, starting
/// from `q_seed` (len `model.nv()`, within the limits) and then from random restarts.
///
/// Returns the best `q` found; `reached` tells whether it meets both tolerances (never a
/// silent wrong answer). On return `data` holds [`forward_kinematics`] at the returned `q`
/// (`data.jacobian` is scratch). Allocates its buffers once per call, none per iteration.
///
/// Errors: `q_seed` of the wrong length, non-finite or outside a joint's limits; `frame`
/// out of range; a non-finite target or an orientation that is not a rotation; negative
/// or NaN tolerances; `data` built for another model.
pub fn solve_ik(
    model: &Model,
    data: &mut Data,
    frame: usize,
    target: &IkTarget,
    q_seed: &[f64],
    opts: &IkOptions,
) -> Result<IkSolution, InputError> {
    let target_rot = validate(model, data, frame, target, q_seed, opts)?;
    let n = model.nv();
    let mut s = Solver {
        model,
        frame,
        target_pos: target.position,
        target_rot,
        inv_len: 1.0 / length_scale(model, frame),
        opts,
        q: q_seed.to_vec(),
        q_trial: vec![0.0; n],
        dq: vec![0.0; n],
        free: vec![true; n],
        jac: DMatrix::zeros(6, n),
        iterations: 0,
    };
    let mut best_q = q_seed.to_vec();
    let mut best_cost = f64::INFINITY;
    let movable = (0..n).any(|i| supports(model, i, frame));
    let mut rng = SplitMix64::new(opts.seed);
    let starts = if movable { 1 + opts.restarts } else { 1 };
    for attempt in 0..starts {
        if attempt > 0 {
            for i in 0..n {
                s.q[i] = random_joint(model, i, s.inv_len, &mut rng);
            }
        }
        let (cost, converged) = s.run(data);
        if cost < best_cost {
            best_cost = cost;
            best_q.copy_from_slice(&s.q);
        }
        if converged {
            break;
        }
    }

    // independent check of the answer: a full forward pass at the returned q
    forward_kinematics(model, data, &best_q);
    let pose = data.frame_pose[frame];
    let position_error = (target.position - pose.trans).norm();
    let orientation_error = target_rot.map_or(0.0, |rt| log_so3(&(rt * pose.rot.transpose())).norm());
    let reached = position_error <= opts.position_tolerance && orientation_error <= opts.orientation_tolerance;
    Ok(IkSolution { q: best_q, reached, position_error, orientation_error, iterations: s.iterations })
}

/// One residual evaluation.
#[derive(Clone, Copy)]
struct Residual {
    /// Scaled error (Δp / ℓ; rotation vector), zeros in the last three for position only.
    e: Vector6<f64>,
    /// ½ |e|².
    cost: f64,
    /// Whether both unscaled errors are within tolerance.
    converged: bool,
}

struct Solver<'a> {
    model: &'a Model,
    frame: usize,
    target_pos: Vec3,
    target_rot: Option<Mat3>,
    /// 1 / ℓ [1/m], ℓ from [`length_scale`].
    inv_len: f64,
    opts: &'a IkOptions,
    q: Vec<f64>,
    q_trial: Vec<f64>,
    dq: Vec<f64>,
    free: Vec<bool>,
    /// Frame Jacobian (v; ω) at `q`, unscaled.
    jac: DMatrix<f64>,
    iterations: usize,
}

impl Solver<'_> {
    /// Residual at `q` (`trial`: at `q_trial`); the frame Jacobian there lands in `data.jacobian`.
    fn residual(&self, data: &mut Data, trial: bool) -> Residual {
        let q = if trial { &self.q_trial } else { &self.q };
        frame_jacobian(self.model, data, q, self.frame);
        let pose = data.frame_pose[self.frame];
        let dp = self.target_pos - pose.trans;
        let mut e = Vector6::zeros();
        e.fixed_rows_mut::<3>(0).copy_from(&(dp * self.inv_len));
        let mut ori = 0.0;
        if let Some(rt) = &self.target_rot {
            let w = log_so3(&(rt * pose.rot.transpose()));
            ori = w.norm();
            e.fixed_rows_mut::<3>(3).copy_from(&w);
        }
        let converged = dp.norm() <= self.opts.position_tolerance && ori <= self.opts.orientation_tolerance;
        Residual { e, cost: 0.5 * e.norm_squared(), converged }
    }

    /// Column i of the scaled Jacobian J̃ (rows the residual uses).
    #[inline]
    fn column(&self, i: usize) -> Vector6<f64> {
        let c = self.jac.column(i);
        let mut v = Vector6::new(c[0], c[1], c[2], 0.0, 0.0, 0.0) * self.inv_len;
        if self.target_rot.is_some() {
            v[3] = c[3];
            v[4] = c[4];
            v[5] = c[5];
        }
        v
    }

    /// Levenberg–Marquardt from `self.q`; leaves the best point of the run in `self.q`.
    /// Returns its cost E and whether it is within tolerance.
    fn run(&mut self, data: &mut Data) -> (f64, bool) {
        let model = self.model;
        let n = model.nv();
        let mut cur = self.residual(data, false);
        std::mem::swap(&mut self.jac, &mut data.jacobian);
        let mut mu = 1.0;
        let mut stalled = 0;
        for _ in 0..self.opts.max_iterations {
            if cur.converged {
                break;
            }
            self.iterations += 1;
            let lambda = mu * (cur.cost + DAMPING_BIAS);
            // (J̃_F J̃_Fᵀ + λ I) y = e, δq_F = J̃_Fᵀ y; drop joints at a limit that push outward
            self.free.fill(true);
            for _pass in 0..=n {
                let mut a = Matrix6::identity() * lambda;
                for i in 0..n {
                    if self.free[i] {
                        let c = self.column(i);
                        a += c * c.transpose();
                    }
                }
                let y = match a.cholesky() {
                    Some(ch) => ch.solve(&cur.e),
                    None => Vector6::zeros(),
                };
                let mut changed = false;
                for i in 0..n {
                    self.dq[i] = 0.0;
                    if self.free[i] {
                        let d = self.column(i).dot(&y);
                        let lim = model.joints()[i].limits;
                        let blocked = (self.q[i] <= lim.lower && d < 0.0) || (self.q[i] >= lim.upper && d > 0.0);
                        if blocked && !wraps(model, i) {
                            self.free[i] = false;
                            changed = true;
                        } else {
                            self.dq[i] = d;
                        }
                    }
                }
                if !changed {
                    break;
                }
            }
            // cap the step, then clamp into the limits
            let mut biggest = 0.0f64;
            for i in 0..n {
                let unit = if model.joints()[i].kind == JointKind::Prismatic { self.inv_len } else { 1.0 };
                biggest = biggest.max(self.dq[i].abs() * unit);
            }
            let scale = if biggest > MAX_STEP { MAX_STEP / biggest } else { 1.0 };
            let mut moved = false;
            let mut predicted = cur.e;
            for i in 0..n {
                let lim = model.joints()[i].limits;
                let x = self.q[i] + scale * self.dq[i];
                let turn = if x < lim.lower { TAU } else { -TAU };
                // (new q, its motion): inside; the other way round (same pose); at the limit
                let (qt, step) = if (lim.lower..=lim.upper).contains(&x) {
                    (x, x - self.q[i])
                } else if wraps(model, i) && (lim.lower..=lim.upper).contains(&(x + turn)) {
                    (x + turn, x - self.q[i])
                } else {
                    let c = x.clamp(lim.lower, lim.upper);
                    (c, c - self.q[i])
                };
                self.q_trial[i] = qt;
                if step != 0.0 {
                    moved = true;
                    predicted -= self.column(i) * step;
                }
            }
            if !moved {
                break; // nothing can move: a limit-bound or degenerate minimum
            }
            let trial = self.residual(data, true);
            if trial.cost < cur.cost {
                let gain = cur.cost - trial.cost;
                let rho = gain / (cur.cost - 0.5 * predicted.norm_squared()).max(f64::MIN_POSITIVE);
                std::mem::swap(&mut self.q, &mut self.q_trial);
                std::mem::swap(&mut self.jac, &mut data.jacobian);
                stalled = if gain < STALL_RATIO * cur.cost { stalled + 1 } else { 0 };
                cur = trial;
                if rho > 0.75 {
                    mu = (mu / 3.0).max(MU_MIN);
                } else if rho < 0.25 {
                    mu *= 2.0;
                }
                if stalled >= STALL_STEPS {
                    break;
                }
            } else {
                mu *= 4.0;
                if mu > MU_MAX {
                    break;
                }
            }
        }
        (cur.cost, cur.converged)
    }
}

/// The rotation vector ω of `r` (`r = exp([ω])`, |ω| ≤ π), accurate near 0 and near π.
pub(crate) fn log_so3(r: &Mat3) -> Vec3 {
    let v = 0.5 * Vec3::new(r[(2, 1)] - r[(1, 2)], r[(0, 2)] - r[(2, 0)], r[(1, 0)] - r[(0, 1)]);
    let s = v.norm(); // sin θ
    let c = 0.5 * (r.trace() - 1.0); // cos θ
    let theta = s.atan2(c);
    if c > -0.9 {
        // θ < ~154°: ω = θ / sin θ · v
        let f = if theta < 1e-4 { 1.0 + theta * theta / 6.0 } else { theta / s };
        return v * f;
    }
    // near π: k kᵀ = ((R + Rᵀ)/2 − cos θ I) / (1 − cos θ); take the best-conditioned column
    let b = (0.5 * (r + r.transpose()) - Mat3::identity() * c) / (1.0 - c);
    let k = (0..3).max_by(|&x, &y| b[(x, x)].total_cmp(&b[(y, y)])).unwrap_or(0);
    let mut axis: Vec3 = b.column(k).into();
    axis /= b[(k, k)].max(0.0).sqrt().max(f64::MIN_POSITIVE);
    let axis = axis.normalize();
    let sign = if axis.dot(&v) < 0.0 { -1.0 } else { 1.0 };
    axis * (sign * theta)
}

/// Whether joint `i` is revolute with a range of a full turn or more: at a limit it can
/// continue the other way round (q ± 2π, the same pose) instead of stopping.
fn wraps(model: &Model, i: usize) -> bool {
    let j = &model.joints()[i];
    j.kind == JointKind::Revolute && j.limits.upper - j.limits.lower >= TAU
}

/// Whether joint `i` moves frame `frame`.
fn supports(model: &Model, i: usize, frame: usize) -> bool {
    model.frames()[frame].body.is_some_and(|b| model.subtree(i).contains(&b))
}

/// The length scale ℓ of the position error [m]: a third of the chain's reach (the sum of
/// its link offsets and bounded prismatic travels), about a typical distance to the target.
/// (ℓ = reach / 3 did better than reach / 10, reach / 2 and reach on random arms.)
pub(super) fn length_scale(model: &Model, frame: usize) -> f64 {
    let f = &model.frames()[frame];
    let mut len = f.placement.trans.norm();
    let mut j = f.body;
    while let Some(i) = j {
        len += model.placements[i].trans.norm();
        let lim = model.joints()[i].limits;
        if model.joints()[i].kind == JointKind::Prismatic && lim.is_bounded() {
            len += lim.lower.abs().max(lim.upper.abs());
        }
        j = model.parent(i);
    }
    if len > 1e-9 {
        len / 3.0
    } else {
        1.0
    }
}

/// A random joint position within joint i's limits; unbounded sides span 2π (revolute,
/// [−π, π] when both are open) or 2ℓ (prismatic).
pub(super) fn random_joint(model: &Model, i: usize, inv_len: f64, rng: &mut SplitMix64) -> f64 {
    let j = &model.joints()[i];
    let span = if j.kind == JointKind::Revolute { std::f64::consts::PI } else { 1.0 / inv_len };
    let (lo, hi) = match (j.limits.lower.is_finite(), j.limits.upper.is_finite()) {
        (true, true) => (j.limits.lower, j.limits.upper),
        (true, false) => (j.limits.lower, j.limits.lower + 2.0 * span),
        (false, true) => (j.limits.upper - 2.0 * span, j.limits.upper),
        (false, false) => (-span, span),
    };
    rng.range(lo, hi).clamp(lo, hi)
}

/// Checks the inputs; returns the target rotation, projected onto SO(3).
pub(super) fn validate(
    model: &Model,
    data: &Data,
    frame: usize,
    target: &IkTarget,
    q_seed: &[f64],
    opts: &IkOptions,
) -> Result<Option<Mat3>, InputError> {
    let n = model.nv();
    if data.jacobian.ncols() != n || data.frame_pose.len() != model.frames().len() {
        return Err(InputError::new(
            "data",
            format!(
                "built for another model: expected {n} joints and {} frames, found {} and {}",
                model.frames().len(),
                data.jacobian.ncols(),
                data.frame_pose.len()
            ),
        ));
    }
    if frame >= model.frames().len() {
        return Err(InputError::new(
            "frame",
            format!("index {frame} out of range: the model has {} frame(s)", model.frames().len()),
        ));
    }
    if q_seed.len() != n {
        return Err(InputError::new("q_seed", format!("wrong length: expected {n}, got {}", q_seed.len())));
    }
    for (i, (&q, j)) in q_seed.iter().zip(model.joints()).enumerate() {
        let item = || format!("q_seed[{i}] (joint '{}')", j.name);
        if !q.is_finite() {
            return Err(InputError::new(item(), format!("expected a finite number, found {q}")));
        }
        if q < j.limits.lower || q > j.limits.upper {
            return Err(InputError::new(
                item(),
                format!("{q} is outside the joint limits [{}, {}]", j.limits.lower, j.limits.upper),
            ));
        }
    }
    let p = target.position;
    if !p.iter().all(|v| v.is_finite()) {
        return Err(InputError::new(
            "target.position",
            format!("expected finite numbers, found {} {} {}", p.x, p.y, p.z),
        ));
    }
    for (name, tol) in
        [("position_tolerance", opts.position_tolerance), ("orientation_tolerance", opts.orientation_tolerance)]
    {
        if tol.is_nan() || tol < 0.0 {
            return Err(InputError::new(format!("options.{name}"), format!("expected a number ≥ 0, found {tol}")));
        }
    }
    let Some(r) = target.orientation else {
        return Ok(None);
    };
    if !r.iter().all(|v| v.is_finite()) {
        return Err(InputError::new("target.orientation", "expected finite numbers"));
    }
    let ortho = (r.transpose() * r - Mat3::identity()).abs().max();
    let det = r.determinant();
    if ortho > 1e-6 || det <= 0.0 {
        return Err(InputError::new(
            "target.orientation",
            format!(
                "expected a rotation matrix (RᵀR = I, det R = 1), found max|RᵀR − I| = {ortho:.3e}, det R = {det:.6}"
            ),
        ));
    }
    // nearest rotation (polar factor), so that round-off in the target cannot block 1e-10 rad
    let svd = r.svd(true, true);
    match (svd.u, svd.v_t) {
        (Some(u), Some(v_t)) => Ok(Some(u * v_t)),
        _ => Ok(Some(r)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::{rot_axis_angle, rot_rpy};

    #[test]
    fn log_so3_inverts_rodrigues() {
        let axis = Vec3::new(0.3, -0.5, 0.8).normalize();
        for theta in [0.0, 1e-12, 1e-7, 1e-3, 0.5, 2.0, 2.8, 3.1, std::f64::consts::PI - 1e-9, std::f64::consts::PI] {
            let w = log_so3(&rot_axis_angle(&axis, theta));
            let err = if theta >= std::f64::consts::PI - 1e-9 {
                // ±axis·π are the same rotation
                (w.norm() - theta).abs() + (w.normalize().dot(&axis).abs() - 1.0).abs()
            } else {
                (w - axis * theta).norm()
            };
            assert!(err < 1e-9, "θ = {theta}: {w}");
        }
        let r = rot_rpy(0.4, -1.1, 2.3);
        let w = log_so3(&r);
        assert!((rot_axis_angle(&w.normalize(), w.norm()) - r).norm() < 1e-13);
    }
}
