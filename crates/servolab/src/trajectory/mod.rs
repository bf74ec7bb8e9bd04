//! Joint-space reference motions: q, q̇, q̈ at any time t, allocation-free.
//!
//! - [`PointToPoint`]: rest-to-rest from q0 to q1 along the straight joint-space line
//!   q(t) = q0 + s(t) (q1 − q0), one time scaling s(t) ∈ [0, 1] shared by every joint, so all
//!   joints start and finish together. The scaling is a [`Profile`]: a step, a cubic, a
//!   quintic, or a trapezoidal velocity (LSPB: linear segment with parabolic blends). The
//!   duration is given, or the shortest one that keeps every joint within its velocity and
//!   acceleration limits ([`PointToPoint::with_limits`]).
//! - [`ViaPath`]: a multi-segment path through via points with blends, like the Robotics
//!   Toolbox's `mstraj`: constant joint velocity along each segment, the segment time given or
//!   set by the slowest joint at its speed limit, and a C² blend of `acceleration_time` centred
//!   on each via point (so the path passes near, not through, the interior via points).
//! - [`Sequence`]: pieces one after another with holds between them (a program with dwells).
//! - [`Trajectory`]: any of these, as the simulator's reference.
//!
//! Every trajectory holds its start before t = 0 and its end after its duration (zero
//! velocity and acceleration there).

mod ptp;
mod sequence;
mod via;

pub use ptp::{PointToPoint, Profile};
pub use sequence::Sequence;
pub use via::{ViaPath, ViaTiming};

/// A trajectory that cannot be built: the message names the parameter (`duration`,
/// `max_velocity[2]`, `points[1]`, …) and what was expected. Callers add the file and key.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct TrajectoryError(pub String);

/// Any reference motion.
#[derive(Clone, Debug, PartialEq)]
pub enum Trajectory {
    /// A rest-to-rest point-to-point move.
    PointToPoint(PointToPoint),
    /// A blended path through via points.
    Via(ViaPath),
    /// Pieces in sequence, with holds between them.
    Sequence(Sequence),
    /// Another trajectory run faster or slower ([`Trajectory::at_speed`]).
    Scaled(Box<Scaled>),
}

/// `inner` run `speed` times as fast: q(t) = q_inner(speed · t), q̇ = speed · q̇_inner,
/// q̈ = speed² · q̈_inner — the same path, its duration divided by `speed`.
#[derive(Clone, Debug, PartialEq)]
pub struct Scaled {
    /// The trajectory at speed 1.
    pub inner: Trajectory,
    /// The time factor (finite, > 0).
    pub speed: f64,
}

impl Trajectory {
    /// Number of joints.
    pub fn dof(&self) -> usize {
        match self {
            Self::PointToPoint(m) => m.dof(),
            Self::Via(m) => m.dof(),
            Self::Sequence(m) => m.dof(),
            Self::Scaled(m) => m.inner.dof(),
        }
    }

    /// The time [s] after which the trajectory holds its end (≥ 0).
    pub fn duration(&self) -> f64 {
        match self {
            Self::PointToPoint(m) => m.duration(),
            Self::Via(m) => m.duration(),
            Self::Sequence(m) => m.duration(),
            Self::Scaled(m) => m.inner.duration() / m.speed,
        }
    }

    /// q(0): where it starts.
    pub fn start(&self) -> &[f64] {
        match self {
            Self::PointToPoint(m) => m.start(),
            Self::Via(m) => m.start(),
            Self::Sequence(m) => m.start(),
            Self::Scaled(m) => m.inner.start(),
        }
    }

    /// q(duration): where it ends.
    pub fn end(&self) -> &[f64] {
        match self {
            Self::PointToPoint(m) => m.end(),
            Self::Via(m) => m.end(),
            Self::Sequence(m) => m.end(),
            Self::Scaled(m) => m.inner.end(),
        }
    }

    /// q, q̇, q̈ at time `t` into the three slices (each `dof()` long; allocation-free).
    #[inline]
    pub fn sample(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) {
        match self {
            Self::PointToPoint(m) => m.sample(t, q, qd, qdd),
            Self::Via(m) => m.sample(t, q, qd, qdd),
            Self::Sequence(m) => m.sample(t, q, qd, qdd),
            Self::Scaled(m) => {
                m.inner.sample(m.speed * t, q, qd, qdd);
                let s2 = m.speed * m.speed;
                for (v, a) in qd.iter_mut().zip(qdd.iter_mut()) {
                    *v *= m.speed;
                    *a *= s2;
                }
            }
        }
    }

    /// The same path `speed` times as fast (duration / speed); `speed` finite and > 0.
    /// Scaling a scaled trajectory multiplies the factors.
    pub fn at_speed(&self, speed: f64) -> Result<Trajectory, TrajectoryError> {
        if !(speed.is_finite() && speed > 0.0) {
            return Err(TrajectoryError(format!("speed: expected a finite number > 0, found {speed}")));
        }
        Ok(match self {
            Self::Scaled(m) => Self::Scaled(Box::new(Scaled { inner: m.inner.clone(), speed: m.speed * speed })),
            other => Self::Scaled(Box::new(Scaled { inner: other.clone(), speed })),
        })
    }
}

impl From<PointToPoint> for Trajectory {
    fn from(m: PointToPoint) -> Self {
        Self::PointToPoint(m)
    }
}

impl From<ViaPath> for Trajectory {
    fn from(m: ViaPath) -> Self {
        Self::Via(m)
    }
}

impl From<Sequence> for Trajectory {
    fn from(m: Sequence) -> Self {
        Self::Sequence(m)
    }
}

/// Checks a joint-position vector: finite entries; `what` names it in the error.
pub(crate) fn check_finite(what: &str, q: &[f64]) -> Result<(), TrajectoryError> {
    match q.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(TrajectoryError(format!("{what}[{i}]: expected a finite number, found {}", q[i]))),
        None => Ok(()),
    }
}

/// Checks per-joint limits: `n` entries, each finite and > 0.
pub(crate) fn check_limits(what: &str, v: &[f64], n: usize) -> Result<(), TrajectoryError> {
    if v.len() != n {
        return Err(TrajectoryError(format!("{what}: expected {n} values (one per joint), found {}", v.len())));
    }
    match v.iter().position(|x| !(x.is_finite() && *x > 0.0)) {
        Some(i) => Err(TrajectoryError(format!("{what}[{i}]: expected a finite number > 0, found {}", v[i]))),
        None => Ok(()),
    }
}

/// Checks a scalar parameter: finite and > 0; `what` names it in the error.
pub(crate) fn check_positive(what: &str, x: f64) -> Result<(), TrajectoryError> {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(TrajectoryError(format!("{what}: expected a finite number > 0, found {x}")))
    }
}

/// Checks a joint-position vector's length (`n` entries) and entries (finite).
pub(crate) fn check_positions(what: &str, q: &[f64], n: usize) -> Result<(), TrajectoryError> {
    if q.len() != n {
        return Err(TrajectoryError(format!("{what}: expected {n} joint positions, found {}", q.len())));
    }
    check_finite(what, q)
}

/// Writes the hold at `at` (zero velocity and acceleration) into the three slices.
#[inline]
pub(crate) fn hold(at: &[f64], q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) {
    for (((q, qd), qdd), &a) in q.iter_mut().zip(qd.iter_mut()).zip(qdd.iter_mut()).zip(at) {
        (*q, *qd, *qdd) = (a, 0.0, 0.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// q at speed s and time t is q at speed 1 and time s·t; q̇ scales by s, q̈ by s².
    #[test]
    fn at_speed_runs_the_same_path_faster() {
        let slow: Trajectory = PointToPoint::new(Profile::Quintic, &[0.0, 1.0], &[2.0, -1.0], 2.0).unwrap().into();
        let fast = slow.at_speed(4.0).unwrap();
        assert_eq!(fast.duration(), 0.5);
        let twice = fast.at_speed(0.5).unwrap(); // factors multiply: speed 2
        assert_eq!(twice.duration(), 1.0);
        let (mut a, mut b) = (([0.0; 2], [0.0; 2], [0.0; 2]), ([0.0; 2], [0.0; 2], [0.0; 2]));
        for t in [0.0, 0.1, 0.27, 0.5, 0.9] {
            slow.sample(4.0 * t, &mut a.0, &mut a.1, &mut a.2);
            fast.sample(t, &mut b.0, &mut b.1, &mut b.2);
            for i in 0..2 {
                assert_eq!(b.0[i], a.0[i]);
                assert!((b.1[i] - 4.0 * a.1[i]).abs() < 1e-12 && (b.2[i] - 16.0 * a.2[i]).abs() < 1e-10);
            }
        }
        assert_eq!((fast.start(), fast.end(), fast.dof()), (slow.start(), slow.end(), 2));
        assert!(slow.at_speed(0.0).is_err() && slow.at_speed(f64::INFINITY).is_err());
    }
}
