//! Inverse kinematics: joint positions that put a frame at a target position or pose.
//!
//! [`solve_ik`] minimises E(q) = ½ eᵀe, e = (Δp / ℓ; log(R_target R(q)ᵀ)) — the position
//! error in units of a length ℓ of the arm (a third of its reach) and the world-frame
//! rotation vector of the orientation error — by damped least squares (Levenberg–Marquardt):
//!
//! ```text
//! (J̃ J̃ᵀ + λ I) y = e,   δq = J̃ᵀ y,   λ = μ (E + b)
//! ```
//!
//! with J̃ the frame Jacobian scaled like e. The damping follows T. Sugihara, "Solvability-
//! unconcerned inverse kinematics by the Levenberg–Marquardt method", IEEE T-RO 27(5), 2011:
//! λ grows with the residual E, so steps stay short far from the target and near
//! singularities, plus a small bias b; the factor μ is the usual LM trust update (Nielsen's
//! gain ratio), so a step that would raise E is refused and retried with more damping.
//! Joint limits hold at every step: a joint at a limit whose step points outward leaves the
//! least-squares problem (a small active set), and every step is clamped into
//! [lower, upper] — except that a revolute joint whose range spans a full turn (the UR5's
//! ±2π) continues the other way round, q ∓ 2π, when that stays within its limits.
//! Unbounded joints are never clamped or wrapped.
//!
//! An attempt ends when it converges, when E stalls (5 accepted steps in a row that each
//! gain less than 1 %) or when every step is refused; then the solver restarts from seeded
//! random configurations within the limits and keeps the best (smallest E).
//! [`IkSolution::reached`] is true only when the returned `q` is within both tolerances;
//! otherwise the best residual is returned.
//!
//! [`explain_miss`] says why a target was missed: beyond a proven bound on the reach, reached
//! only with some joints outside their limits (named, with the value they would need), or
//! an orientation the arm cannot make there.

use crate::error::InputError;
use crate::kinematics::{forward_kinematics, frame_jacobian};
use crate::model::{JointKind, Model};
use crate::rng::SplitMix64;
use crate::spatial::{Mat3, Transform, Vec3};
use crate::Data;
use nalgebra::{DMatrix, Matrix6, Vector6};
use std::f64::consts::TAU;

/// What the frame should reach, in world (base) coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkTarget {
    /// Target position of the frame origin [m].
    pub position: Vec3,
    /// Target orientation of the frame (rotation frame → world); `None`: position only.
    pub orientation: Option<Mat3>,
}

impl IkTarget {
    /// A position-only target [m].
    pub fn position(position: Vec3) -> Self {
        Self { position, orientation: None }
    }

    /// A full pose target: the frame's pose in world.
    pub fn pose(pose: &Transform) -> Self {
        Self { position: pose.trans, orientation: Some(pose.rot) }
    }
}

/// Settings of [`solve_ik`].
#[derive(Clone, Debug, PartialEq)]
pub struct IkOptions {
    /// Levenberg–Marquardt iterations per start (the seed and each restart).
    pub max_iterations: usize,
    /// Position tolerance on |p_target − p(q)| [m].
    pub position_tolerance: f64,
    /// Orientation tolerance on the angle of R_target R(q)ᵀ [rad].
    pub orientation_tolerance: f64,
    /// Random restarts within the joint limits after the seed fails.
    pub restarts: usize,
    /// Seed of the restart generator (same seed, same answer).
    pub seed: u64,
}

impl Default for IkOptions {
    /// 100 iterations, 1e-10 m and rad, 50 restarts (on 5,000 random reachable Puma 560
    /// poses 20 restarts left 8 unreached, 50 none; an unreachable target then costs ~0.5 ms).
    fn default() -> Self {
        Self { max_iterations: 100, position_tolerance: 1e-10, orientation_tolerance: 1e-10, restarts: 50, seed: 0 }
    }
}

/// Result of [`solve_ik`]: the best configuration found and its residual.
#[derive(Clone, Debug, PartialEq)]
pub struct IkSolution {
    /// Joint positions (len `model.nv()`), within the joint limits [rad or m].
    pub q: Vec<f64>,
    /// Whether both errors are within the tolerances. Never true for a wrong answer.
    pub reached: bool,
    /// |p_target − p(q)| [m].
    pub position_error: f64,
    /// Angle of R_target R(q)ᵀ [rad]; 0 for a position-only target.
    pub orientation_error: f64,
    /// Iterations over all starts.
    pub iterations: usize,
}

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

/// Why [`solve_ik`] did not reach a target: the diagnosis of [`explain_miss`]. Its
/// `Display` is one line, e.g. "the target is 0.412 m beyond the reach of frame 'link6': …".
#[derive(Clone, Debug, PartialEq)]
pub struct IkMiss {
    /// Name of the frame placed.
    pub frame: String,
    /// |p_target − p(q)| of the solution explained [m].
    pub position_error: f64,
    /// Angle of R_target R(q)ᵀ of the solution explained [rad]; 0 for a position target.
    pub orientation_error: f64,
    /// Whether the target has an orientation (a pose), not just a position.
    pub pose: bool,
    /// What blocks the target.
    pub kind: IkMissKind,
}

/// What blocks a target, in the order [`explain_miss`] tries them.
#[derive(Clone, Debug, PartialEq)]
pub enum IkMissKind {
    /// The target position lies outside a ball that holds every position the frame can
    /// take: `distance` [m] beyond its radius `reach` [m] around `center` [m, world], a point
    /// fixed to the base on the axis of the chain's first joint `joint` (`None`: the frame
    /// is fixed to the base). `distance` is a lower bound on the distance from the target
    /// to the workspace (the solution's position error is an upper bound).
    OutOfReach { distance: f64, reach: f64, center: Vec3, joint: Option<String> },
    /// With the joint limits removed the target is reached, and at that solution these
    /// joints are outside their limits (the one with the least total excess, of a few).
    BlockedByLimits { joints: Vec<LimitBlock> },
    /// The position alone is reached within the limits, the orientation is not (one the
    /// wrist cannot make there).
    Orientation,
    /// A wider search reached the target within the limits after all: the solve explained
    /// was unlucky. `q`: the configuration found (len `model.nv()`) [rad or m].
    Found { q: Vec<f64> },
    /// None of the above: no configuration within the limits was found that reaches it;
    /// the residual is the best found.
    NotFound,
}

/// A joint whose limit blocks a target (see [`IkMissKind::BlockedByLimits`]).
#[derive(Clone, Debug, PartialEq)]
pub struct LimitBlock {
    /// Joint index.
    pub joint: usize,
    /// Joint name.
    pub name: String,
    /// Revolute or prismatic (the unit of the values: rad or m).
    pub kind: JointKind,
    /// The position the joint would need [rad or m]; for a revolute joint the
    /// representative q + 2πk nearest its range.
    pub needed: f64,
    /// The limit it is beyond (lower when `needed` is below it) [rad or m].
    pub limit: f64,
}

impl std::fmt::Display for IkMiss {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let residual = if self.pose {
            format!("{} m and {} rad", number(self.position_error), number(self.orientation_error))
        } else {
            format!("{} m", number(self.position_error))
        };
        match &self.kind {
            IkMissKind::OutOfReach { distance, reach, center, joint } => {
                let d = distance + reach;
                let c = format!("({:.3}, {:.3}, {:.3})", center.x, center.y, center.z);
                match joint {
                    Some(j) => write!(
                        f,
                        "the target is {} m beyond the reach of frame '{}': it lies {} m from the point {c} on the \
                         axis of joint '{j}', and the frame stays within {} m of that point (the best configuration \
                         found misses by {})",
                        number(*distance),
                        self.frame,
                        number(d),
                        number(*reach),
                        residual
                    ),
                    None => write!(
                        f,
                        "frame '{}' is fixed to the base at {c}, {} m from the target",
                        self.frame,
                        number(*distance)
                    ),
                }
            }
            IkMissKind::BlockedByLimits { joints } => {
                write!(f, "reachable only outside the joint limits: ")?;
                for (k, b) in joints.iter().enumerate() {
                    let unit = if b.kind == JointKind::Prismatic { "m" } else { "rad" };
                    let side = if b.needed > b.limit { "upper" } else { "lower" };
                    if k > 0 {
                        write!(f, "; ")?;
                    }
                    write!(
                        f,
                        "joint '{}' would need {:.3} {unit}, beyond its {side} limit {:.3} {unit}",
                        b.name, b.needed, b.limit
                    )?;
                }
                Ok(())
            }
            IkMissKind::Orientation => write!(
                f,
                "frame '{}' reaches the position within the joint limits, but not with this orientation: the best \
                 configuration found misses by {residual}",
                self.frame
            ),
            IkMissKind::Found { q } => {
                let q: Vec<String> = q.iter().map(|x| format!("{x:.6}")).collect();
                write!(
                    f,
                    "the solve missed a reachable target: a wider search reached it within the joint limits at q = [{}]",
                    q.join(", ")
                )
            }
            IkMissKind::NotFound => write!(
                f,
                "no configuration within the joint limits was found that reaches it: the best misses by {residual}"
            ),
        }
    }
}

/// A number for a message: three decimals, or two significant digits below 1e-3.
fn number(x: f64) -> String {
    if x.abs() >= 1e-3 || x == 0.0 {
        format!("{x:.3}")
    } else {
        format!("{x:.1e}")
    }
}

/// Relaxed solves (without limits) from which [`explain_miss`] takes the least blocked.
const RELAXED_SOLVES: usize = 4;

/// Explains why `sol`, a result of [`solve_ik`] with the same arguments that did not reach
/// `target`, missed: in this order,
///
/// 1. [`IkMissKind::OutOfReach`] — the target is farther from a point on the first joint's
///    axis than any chain of the links can stretch ([`reach_ball`]: a proof, not a search);
/// 2. [`IkMissKind::BlockedByLimits`] — a solve with the limits removed (from `sol.q`, then
///    from random configurations) reaches it; at the solution needing the least excess, the
///    joints outside their limits (revolute joints at the q + 2πk nearest their range);
///    unless that solution brought into the limits reaches it after all:
///    [`IkMissKind::Found`];
/// 3. [`IkMissKind::Orientation`] — for a pose, the position alone is reached within the
///    limits;
/// 4. [`IkMissKind::NotFound`].
///
/// `opts`: the options of the solve; its tolerances decide "reached", and the searches
/// take at least the default iterations and restarts. Allocates; several
/// solves, each as costly as an unreachable one. On return `data` holds
/// [`forward_kinematics`] at `sol.q`.
///
/// Errors: those of [`solve_ik`] (with `sol.q` as the seed), and a `sol` that is within
/// tolerance (nothing to explain).
pub fn explain_miss(
    model: &Model,
    data: &mut Data,
    frame: usize,
    target: &IkTarget,
    sol: &IkSolution,
    opts: &IkOptions,
) -> Result<IkMiss, InputError> {
    let seed_name = |e: InputError| InputError { item: e.item.replacen("q_seed", "sol.q", 1), ..e };
    let target_rot = validate(model, data, frame, target, &sol.q, opts).map_err(seed_name)?;
    forward_kinematics(model, data, &sol.q);
    let pose = data.frame_pose[frame];
    let position_error = (target.position - pose.trans).norm();
    let orientation_error = target_rot.map_or(0.0, |rt| log_so3(&(rt * pose.rot.transpose())).norm());
    if position_error <= opts.position_tolerance && orientation_error <= opts.orientation_tolerance {
        return Err(InputError::new(
            "sol",
            format!(
                "reaches the target ({position_error:.3e} m, {orientation_error:.3e} rad within the tolerances): \
                 nothing to explain"
            ),
        ));
    }
    let miss = |kind| IkMiss {
        frame: model.frames()[frame].name.clone(),
        position_error,
        orientation_error,
        pose: target.orientation.is_some(),
        kind,
    };

    // 1. (model, q) => a ball holding the workspace; the target outside it is out of reach
    let ball = reach_ball(model, data, frame, &sol.q);
    let beyond = (target.position - ball.center).norm() - ball.radius;
    if beyond > opts.position_tolerance + 1e-12 * ball.radius {
        let joint = ball.joint.map(|j| model.joints()[j].name.clone());
        let kind = IkMissKind::OutOfReach { distance: beyond, reach: ball.radius, center: ball.center, joint };
        forward_kinematics(model, data, &sol.q);
        return Ok(miss(kind));
    }

    // the searches below: the tolerances of `opts`, at least the default effort
    let d = IkOptions::default();
    let wide = IkOptions {
        max_iterations: opts.max_iterations.max(d.max_iterations),
        restarts: opts.restarts.max(d.restarts),
        ..opts.clone()
    };

    // 2. the same target without limits => the solution that exceeds them least
    let mut relaxed = model.clone();
    for j in &mut relaxed.joints {
        j.limits.lower = f64::NEG_INFINITY;
        j.limits.upper = f64::INFINITY;
    }
    let mut rng = SplitMix64::new(opts.seed ^ 0x9e37_79b9_7f4a_7c15);
    let inv_len = 1.0 / length_scale(model, frame);
    let mut best: Option<(f64, Vec<LimitBlock>, Vec<f64>)> = None;
    for k in 0..RELAXED_SOLVES {
        let seed: Vec<f64> = if k == 0 {
            sol.q.clone()
        } else {
            (0..model.nv()).map(|i| random_joint(model, i, inv_len, &mut rng)).collect()
        };
        let o = IkOptions { seed: rng.next_u64(), ..wide.clone() };
        let r = solve_ik(&relaxed, data, frame, target, &seed, &o)?;
        if !r.reached {
            continue;
        }
        let blocks: Vec<LimitBlock> = (0..model.nv()).filter_map(|i| limit_block(model, i, r.q[i])).collect();
        let excess: f64 = blocks.iter().map(|b| (b.needed - b.limit).abs()).sum();
        if !matches!(&best, Some((e, _, _)) if *e <= excess) {
            best = Some((excess, blocks, r.q));
        }
    }
    if let Some((_, blocks, q)) = best {
        // brought into the limits (the turn that fits, else clamped), it may reach after all
        let inside: Vec<f64> = (0..model.nv()).map(|i| into_limits(model, i, q[i])).collect();
        let r = solve_ik(model, data, frame, target, &inside, &IkOptions { restarts: 0, ..wide.clone() })?;
        if r.reached || blocks.is_empty() {
            let kind = if r.reached { IkMissKind::Found { q: r.q } } else { IkMissKind::NotFound };
            forward_kinematics(model, data, &sol.q);
            return Ok(miss(kind));
        }
        forward_kinematics(model, data, &sol.q);
        return Ok(miss(IkMissKind::BlockedByLimits { joints: blocks }));
    }

    // 3. a pose whose position alone is reached within the limits
    let mut kind = IkMissKind::NotFound;
    if target.orientation.is_some() {
        let r = solve_ik(model, data, frame, &IkTarget::position(target.position), &sol.q, &wide)?;
        if r.reached {
            kind = IkMissKind::Orientation;
        }
    }
    forward_kinematics(model, data, &sol.q);
    Ok(miss(kind))
}

/// Joint i's limit that `q` is beyond, if any; a revolute joint is judged at its
/// representative q + 2πk nearest its range.
fn limit_block(model: &Model, i: usize, q: f64) -> Option<LimitBlock> {
    let j = &model.joints()[i];
    let (lo, hi) = (j.limits.lower, j.limits.upper);
    let (needed, limit) = if j.kind == JointKind::Revolute {
        if !j.limits.is_bounded() || hi - lo >= TAU {
            return None;
        }
        let above = q + ((lo - q) / TAU).ceil() * TAU; // the first turn at or above lo
        if above <= hi {
            return None;
        }
        let below = above - TAU;
        if above - hi <= lo - below {
            (above, hi)
        } else {
            (below, lo)
        }
    } else if q > hi {
        (q, hi)
    } else if q < lo {
        (q, lo)
    } else {
        return None;
    };
    Some(LimitBlock { joint: i, name: j.name.clone(), kind: j.kind, needed, limit })
}

/// `q` brought into joint i's limits: the turn q + 2πk within them (revolute), else clamped.
fn into_limits(model: &Model, i: usize, q: f64) -> f64 {
    let j = &model.joints()[i];
    let (lo, hi) = (j.limits.lower, j.limits.upper);
    if j.kind == JointKind::Revolute && lo.is_finite() && q < lo {
        let up = q + ((lo - q) / TAU).ceil() * TAU;
        if up <= hi {
            return up;
        }
    } else if j.kind == JointKind::Revolute && hi.is_finite() && q > hi {
        let down = q - ((q - hi) / TAU).ceil() * TAU;
        if down >= lo {
            return down;
        }
    }
    q.clamp(lo, hi)
}

/// A ball that holds every position of a frame: |p(q) − center| ≤ radius for every q
/// within the limits.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ReachBall {
    /// Centre [m, world]: a point fixed to the base, on the axis of `joint` when revolute.
    pub center: Vec3,
    /// Radius [m]; infinite when a prismatic joint of the chain is unbounded.
    pub radius: f64,
    /// The chain's first joint (`None`: the frame is fixed to the base).
    pub joint: Option<usize>,
}

/// The [`ReachBall`] of frame `frame`. Each revolute joint's axis carries an anchor point
/// c_i, fixed both in its parent body and in its own; consecutive anchors and the frame
/// origin p_f lie on one rigid body, so the triangle inequality bounds
///
/// ```text
/// |p_f(q) − c_1| ≤ Σ_i |c_{i+1} − c_i| + |p_f − c_n| + Σ prismatic travel
/// ```
///
/// for every choice of the c_i on their axes (a prismatic joint's anchor is its body's
/// origin at `q`, plus its largest travel from there). The sum is convex in the positions
/// of the anchors along the axes; iteratively reweighted least squares (Weiszfeld's
/// method) makes it small — on the Puma 560 it takes c_1 to the shoulder and the radius
/// near the arm's stretched length, where the sum of the link offsets (c_i at the joint
/// origins, where it starts) would be 1.9 × that. Any choice is a valid bound. Leaves
/// `data` at [`forward_kinematics`] of `q`.
pub(crate) fn reach_ball(model: &Model, data: &mut Data, frame: usize, q: &[f64]) -> ReachBall {
    forward_kinematics(model, data, q);
    let f = &model.frames()[frame];
    let p_f = data.frame_pose[frame].trans;
    let mut chain = Vec::new();
    let mut j = f.body;
    while let Some(i) = j {
        chain.push(i);
        j = model.parent(i);
    }
    chain.reverse();
    let Some(&first) = chain.first() else {
        return ReachBall { center: p_f, radius: 0.0, joint: None };
    };
    // anchors a_k = o_k + t_k u_k (t_k free for revolute joints), then p_f; travel aside
    let mut origin: Vec<Vec3> = Vec::with_capacity(chain.len() + 1);
    let mut dir: Vec<Option<Vec3>> = Vec::with_capacity(chain.len() + 1);
    let mut travel = 0.0;
    for &i in &chain {
        let pose = data.body_pose[i];
        origin.push(pose.trans);
        let joint = &model.joints()[i];
        if joint.kind == JointKind::Revolute {
            dir.push(Some(pose.rot.column(2).into()));
        } else {
            dir.push(None);
            travel += (joint.limits.upper - q[i]).max(q[i] - joint.limits.lower);
        }
    }
    origin.push(p_f);
    dir.push(None);
    let var: Vec<Option<usize>> = dir
        .iter()
        .scan(0, |n, d| {
            Some(d.map(|_| {
                *n += 1;
                *n - 1
            }))
        })
        .collect();
    let nvar = var.iter().flatten().count();
    let point = |k: usize, t: &[f64]| match (dir[k], var[k]) {
        (Some(u), Some(v)) => origin[k] + u * t[v],
        _ => origin[k],
    };
    let sum = |t: &[f64]| (0..chain.len()).map(|k| (point(k + 1, t) - point(k, t)).norm()).sum::<f64>();

    let mut t = vec![0.0; nvar];
    let mut best = (sum(&t), t.clone());
    let mut last = best.0;
    let floor = 1e-12 * best.0.max(1e-6);
    for _ in 0..200 {
        if nvar == 0 || !best.0.is_finite() {
            break;
        }
        // minimise Σ_k w_k |r_k(t)|², w_k = 1 / |r_k| at the current t
        let mut h = DMatrix::<f64>::zeros(nvar, nvar);
        let mut g = nalgebra::DVector::<f64>::zeros(nvar);
        for k in 0..chain.len() {
            let r = point(k + 1, &t) - point(k, &t);
            let w = 1.0 / r.norm().max(floor);
            // r = c + Σ_v G_v t_v, c = o_{k+1} − o_k, G = u_{k+1} for k + 1, −u_k for k
            let c = origin[k + 1] - origin[k];
            let cols: [(Option<usize>, Vec3); 2] =
                [(var[k + 1], dir[k + 1].unwrap_or_else(Vec3::zeros)), (var[k], -dir[k].unwrap_or_else(Vec3::zeros))];
            for &(va, ga) in &cols {
                let Some(a) = va else { continue };
                g[a] -= w * ga.dot(&c);
                for &(vb, gb) in &cols {
                    if let Some(b) = vb {
                        h[(a, b)] += w * ga.dot(&gb);
                    }
                }
            }
        }
        let ridge = 1e-12 * h.trace() / nvar as f64 + f64::MIN_POSITIVE;
        for a in 0..nvar {
            h[(a, a)] += ridge;
        }
        let Some(ch) = h.cholesky() else { break };
        let next = ch.solve(&g);
        t.copy_from_slice(next.as_slice());
        let s = sum(&t);
        let change = (last - s).abs();
        last = s;
        if s < best.0 {
            best = (s, t.clone());
        }
        if change <= 1e-15 * s {
            break;
        }
    }
    let (radius, t) = best;
    ReachBall { center: point(0, &t), radius: radius + travel, joint: Some(first) }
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
fn length_scale(model: &Model, frame: usize) -> f64 {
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
fn random_joint(model: &Model, i: usize, inv_len: f64, rng: &mut SplitMix64) -> f64 {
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
fn validate(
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
