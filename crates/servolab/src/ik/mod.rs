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

use crate::spatial::{Mat3, Transform, Vec3};

mod miss;
mod reach;
mod solver;

pub use miss::{explain_miss, IkMiss, IkMissKind, LimitBlock};
pub(crate) use reach::reach_ball;
pub(crate) use solver::log_so3;
pub use solver::solve_ik;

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

/// An IK question as a front end states it: a target of 3 numbers (X, Y, Z [m]) or 6
/// (X, Y, Z, ROLL, PITCH, YAW [rad], URDF's R = Rz(yaw)·Ry(pitch)·Rx(roll)), the frame by
/// name (default: the last link or tool of the chain) and a start configuration (default:
/// 0, moved into the limits).
#[derive(Clone, Copy, Debug, Default)]
pub struct IkQuery<'a> {
    /// 3 or 6 numbers.
    pub target: &'a [f64],
    /// The frame to place, by name.
    pub frame: Option<&'a str>,
    /// The start configuration, one value per joint.
    pub seed: Option<&'a [f64]>,
}

/// The answer to an [`IkQuery`]: the frame it placed, the solution, and when the target
/// was missed, why (one line, [`explain_miss`]).
#[derive(Clone, Debug)]
pub struct IkAnswer {
    /// Index of the frame placed.
    pub frame: usize,
    /// The best configuration found.
    pub solution: IkSolution,
    /// Why the target was missed; `None` when reached.
    pub diagnosis: Option<String>,
}

/// Solves `query` on `model` with the default [`IkOptions`]. Errors name the query's part
/// (item `target`, `frame` or `seed`) and what was expected; a front end says the item its
/// own way (`--target`, `target=`).
pub fn solve_query(model: &crate::Model, query: &IkQuery<'_>) -> Result<IkAnswer, crate::InputError> {
    use crate::InputError;
    let t = query.target;
    if let Some(x) = t.iter().find(|x| !x.is_finite()) {
        return Err(InputError::new("target", format!("expected finite numbers, found {x}")));
    }
    let target = match t.len() {
        3 => IkTarget::position(Vec3::new(t[0], t[1], t[2])),
        6 => IkTarget {
            position: Vec3::new(t[0], t[1], t[2]),
            orientation: Some(crate::spatial::rot_rpy(t[3], t[4], t[5])),
        },
        n => {
            return Err(InputError::new("target", format!("expected X,Y,Z or X,Y,Z,ROLL,PITCH,YAW, found {n} numbers")))
        }
    };
    let frame = match query.frame {
        Some(name) => model.frame_named(name)?,
        None => model.default_tool_frame(),
    };
    let seed = match query.seed {
        Some(s) => s.to_vec(),
        None => model.joints().iter().map(|j| 0.0f64.clamp(j.limits.lower, j.limits.upper)).collect(),
    };
    let mut data = crate::Data::new(model);
    let opts = IkOptions::default();
    let seed_name = |e: InputError| {
        if e.item.starts_with("q_seed") {
            InputError { item: e.item.replacen("q_seed", "seed", 1), ..e }
        } else {
            e
        }
    };
    let solution = solve_ik(model, &mut data, frame, &target, &seed, &opts).map_err(seed_name)?;
    let diagnosis = if solution.reached {
        None
    } else {
        Some(explain_miss(model, &mut data, frame, &target, &solution, &opts).map_err(seed_name)?.to_string())
    };
    Ok(IkAnswer { frame, solution, diagnosis })
}
