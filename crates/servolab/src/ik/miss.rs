//! Why a target was missed: [`explain_miss`] and its diagnosis [`IkMiss`].

use super::solver::{length_scale, random_joint, validate};
use super::{log_so3, reach_ball, solve_ik, IkOptions, IkSolution, IkTarget};
use crate::error::InputError;
use crate::kinematics::forward_kinematics;
use crate::model::{JointKind, Model};
use crate::rng::SplitMix64;
use crate::spatial::Vec3;
use crate::Data;
use std::f64::consts::TAU;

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
