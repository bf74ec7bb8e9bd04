//! Point-to-point moves: one time scaling s(t) shared by every joint.

use super::{check_finite, check_limits, check_positions, check_positive, hold, TrajectoryError};

/// The time scaling s(t) of a [`PointToPoint`] move, τ = t / T:
///
/// | profile | s(τ) | peak ṡ | peak s̈ |
/// |---|---|---|---|
/// | `Step` | 1 for t ≥ 0 (T = 0) | — | — |
/// | `Cubic` | 3τ² − 2τ³ | 3/(2T) | 6/T² |
/// | `Quintic` | 10τ³ − 15τ⁴ + 6τ⁵ | 15/(8T) | 10/(√3 T²) |
/// | `Lspb` | parabolic blends of time t_b, linear between | 1/(T − t_b) | 1/(t_b (T − t_b)) |
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Profile {
    /// A jump at t = 0.
    Step,
    /// Cubic polynomial, zero velocity at both ends.
    Cubic,
    /// Quintic polynomial, zero velocity and acceleration at both ends.
    Quintic,
    /// Trapezoidal velocity: constant acceleration for t_b, cruise, constant deceleration for t_b.
    Lspb,
}

impl Profile {
    /// `"step"`, `"cubic"`, `"quintic"` or `"lspb"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Step => "step",
            Self::Cubic => "cubic",
            Self::Quintic => "quintic",
            Self::Lspb => "lspb",
        }
    }

    /// The profile named `s` (the names of [`Profile::name`], and `"trapezoidal"` for LSPB).
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "step" => Some(Self::Step),
            "cubic" => Some(Self::Cubic),
            "quintic" => Some(Self::Quintic),
            "lspb" | "trapezoidal" => Some(Self::Lspb),
            _ => None,
        }
    }

    /// (c_v, c_a): peak ṡ = c_v / T and peak |s̈| = c_a / T² of the cubic and quintic.
    fn peak_coefficients(self) -> (f64, f64) {
        match self {
            Self::Cubic => (1.5, 6.0),
            Self::Quintic => (15.0 / 8.0, 10.0 / 3f64.sqrt()),
            // not used: the step has no peaks, the LSPB's depend on t_b
            Self::Step | Self::Lspb => (0.0, 0.0),
        }
    }
}

/// A rest-to-rest move from q0 to q1: q(t) = q0 + s(t) (q1 − q0), held at q0 before 0 and
/// at q1 after the duration.
#[derive(Clone, Debug, PartialEq)]
pub struct PointToPoint {
    profile: Profile,
    q0: Vec<f64>,
    q1: Vec<f64>,
    delta: Vec<f64>,
    duration: f64,
    /// LSPB blend time t_b [s] (0 < t_b ≤ T/2); 0 for the other profiles.
    blend: f64,
}

impl PointToPoint {
    /// The move with a given duration T [s] (> 0; ignored for `Step`, whose duration is 0).
    /// LSPB gets the blend time t_b = T/3 (the Robotics Toolbox's default: cruise velocity
    /// 1.5 Δ/T).
    ///
    /// Errors: no joints, lengths differ, a non-finite position, T not finite and > 0.
    pub fn new(profile: Profile, q0: &[f64], q1: &[f64], duration: f64) -> Result<Self, TrajectoryError> {
        let delta = displacement(q0, q1)?;
        if profile == Profile::Step {
            return Ok(Self { profile, q0: q0.to_vec(), q1: q1.to_vec(), delta, duration: 0.0, blend: 0.0 });
        }
        check_positive("duration", duration)?;
        let blend = if profile == Profile::Lspb { duration / 3.0 } else { 0.0 };
        Ok(Self { profile, q0: q0.to_vec(), q1: q1.to_vec(), delta, duration, blend })
    }

    /// LSPB with duration T and blend time t_b (0 < t_b ≤ T/2; t_b = T/2 is the triangular
    /// velocity profile).
    pub fn lspb(q0: &[f64], q1: &[f64], duration: f64, blend: f64) -> Result<Self, TrajectoryError> {
        let delta = displacement(q0, q1)?;
        check_positive("duration", duration)?;
        if !(blend.is_finite() && blend > 0.0 && blend <= 0.5 * duration) {
            return Err(TrajectoryError(format!(
                "blend: expected a number in (0, duration/2] = (0, {}] s, found {blend}",
                0.5 * duration
            )));
        }
        Ok(Self { profile: Profile::Lspb, q0: q0.to_vec(), q1: q1.to_vec(), delta, duration, blend })
    }

    /// The shortest move of this profile that keeps every joint i within |q̇_i| ≤
    /// `max_velocity[i]` and |q̈_i| ≤ `max_acceleration[i]` (all joints finishing together).
    /// Cubic and quintic accept `max_acceleration = None` (velocity-bound only); LSPB needs
    /// both (then with D_v = max_i |Δ_i|/v_i, D_a = max_i |Δ_i|/a_i: t_b = √D_a, T = 2√D_a
    /// when √D_a ≥ D_v (triangular), else t_b = D_a/D_v, T = D_v + t_b). A move of zero
    /// length has duration 0. `Step` is an error (a jump has no limits).
    pub fn with_limits(
        profile: Profile,
        q0: &[f64],
        q1: &[f64],
        max_velocity: &[f64],
        max_acceleration: Option<&[f64]>,
    ) -> Result<Self, TrajectoryError> {
        let delta = displacement(q0, q1)?;
        let n = delta.len();
        check_limits("max_velocity", max_velocity, n)?;
        if let Some(a) = max_acceleration {
            check_limits("max_acceleration", a, n)?;
        }
        let (duration, blend) = match (profile, max_acceleration) {
            (Profile::Step, _) => {
                return Err(TrajectoryError(
                    "profile: a step has no shortest duration within limits (a jump has no velocity or \
                     acceleration limit); use cubic, quintic or lspb"
                        .into(),
                ))
            }
            (Profile::Lspb, None) => {
                return Err(TrajectoryError(
                    "max_acceleration: expected acceleration limits (one per joint) for an lspb move, found none"
                        .into(),
                ))
            }
            (Profile::Lspb, Some(a)) => {
                // D_v = max |Δ_i| / v_i (cruise time), D_a = max |Δ_i| / a_i (t_b (T − t_b))
                let d_v = delta.iter().zip(max_velocity).map(|(d, v)| d.abs() / v).fold(0.0, f64::max);
                let d_a = delta.iter().zip(a).map(|(d, a)| d.abs() / a).fold(0.0, f64::max);
                let sqrt_d_a = d_a.sqrt();
                if sqrt_d_a >= d_v {
                    (2.0 * sqrt_d_a, sqrt_d_a) // triangular: the velocity limit is not reached
                } else {
                    let blend = d_a / d_v;
                    (d_v + blend, blend)
                }
            }
            (Profile::Cubic | Profile::Quintic, a) => {
                let (c_v, c_a) = profile.peak_coefficients();
                let mut duration = 0.0f64;
                for (i, d) in delta.iter().map(|d| d.abs()).enumerate() {
                    duration = duration.max(c_v * d / max_velocity[i]);
                    if let Some(a) = a {
                        duration = duration.max((c_a * d / a[i]).sqrt());
                    }
                }
                (duration, 0.0)
            }
        };
        if !duration.is_finite() {
            return Err(TrajectoryError(format!(
                "max_velocity, max_acceleration: the limits give a move of {duration} s (expected a finite duration)"
            )));
        }
        Ok(Self { profile, q0: q0.to_vec(), q1: q1.to_vec(), delta, duration, blend })
    }

    /// The profile.
    pub fn profile(&self) -> Profile {
        self.profile
    }

    /// Duration T [s].
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// LSPB blend time t_b [s]; 0 for the other profiles.
    pub fn blend(&self) -> f64 {
        self.blend
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.q0.len()
    }

    /// q0.
    pub fn start(&self) -> &[f64] {
        &self.q0
    }

    /// q1.
    pub fn end(&self) -> &[f64] {
        &self.q1
    }

    /// Δ = q1 − q0.
    pub fn displacement(&self) -> &[f64] {
        &self.delta
    }

    /// Peak |q̇_i| of joint i over the move, in closed form (0 for a step, a zero-length move,
    /// or `i ≥ dof()`).
    pub fn peak_velocity(&self, i: usize) -> f64 {
        let d = self.delta.get(i).map_or(0.0, |d| d.abs());
        if d == 0.0 {
            return 0.0;
        }
        let tt = self.duration;
        match self.profile {
            Profile::Step => 0.0,
            Profile::Cubic | Profile::Quintic => self.profile.peak_coefficients().0 * d / tt,
            Profile::Lspb => d / (tt - self.blend),
        }
    }

    /// Peak |q̈_i| of joint i over the move, in closed form (0 for a step, a zero-length move,
    /// or `i ≥ dof()`). The cubic's peak is at the ends, as the limit t → 0⁺ (and T⁻): its q̈
    /// jumps there from the hold's 0.
    pub fn peak_acceleration(&self, i: usize) -> f64 {
        let d = self.delta.get(i).map_or(0.0, |d| d.abs());
        if d == 0.0 {
            return 0.0;
        }
        let tt = self.duration;
        match self.profile {
            Profile::Step => 0.0,
            Profile::Cubic | Profile::Quintic => self.profile.peak_coefficients().1 * d / (tt * tt),
            Profile::Lspb => d / (self.blend * (tt - self.blend)),
        }
    }

    /// (s, ṡ, s̈) at 0 < t < T.
    #[inline]
    fn scaling(&self, t: f64) -> (f64, f64, f64) {
        let tt = self.duration;
        match self.profile {
            // only reached for a NaN t: T = 0
            Profile::Step => (f64::NAN, f64::NAN, f64::NAN),
            Profile::Cubic => {
                let x = t / tt;
                (x * x * (3.0 - 2.0 * x), 6.0 * x * (1.0 - x) / tt, 6.0 * (1.0 - 2.0 * x) / (tt * tt))
            }
            Profile::Quintic => {
                let x = t / tt;
                let (x2, y) = (x * x, 1.0 - x);
                (
                    x2 * x * (10.0 - 15.0 * x + 6.0 * x2),
                    30.0 * x2 * y * y / tt,
                    60.0 * x * y * (1.0 - 2.0 * x) / (tt * tt),
                )
            }
            Profile::Lspb => {
                let tb = self.blend;
                let v = 1.0 / (tt - tb); // cruise ṡ
                let a = 1.0 / (tb * (tt - tb)); // blend s̈ = v / t_b
                                                // ½ a t² from its bounded ratios when a overflows (a move too short to
                                                // represent 1 / (t_b (T − t_b))): s stays in [0, 1] whatever the timing
                let half_a_sq = |t: f64| {
                    let s = 0.5 * a * t * t;
                    if s.is_finite() {
                        s
                    } else {
                        0.5 * (t / tb) * (t / (tt - tb))
                    }
                };
                if t < tb {
                    (half_a_sq(t), a * t, a)
                } else if t <= tt - tb {
                    // ½ a t_b² = v t_b / 2; v (t − t_b/2) as a ratio when v overflows
                    let s = v * (t - 0.5 * tb);
                    (if s.is_finite() { s } else { (t - 0.5 * tb) / (tt - tb) }, v, 0.0)
                } else {
                    let r = tt - t;
                    (1.0 - half_a_sq(r), a * r, -a)
                }
            }
        }
    }

    /// q, q̇, q̈ at time `t` (allocation-free).
    #[inline]
    pub fn sample(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) {
        if t >= self.duration {
            return hold(&self.q1, q, qd, qdd); // also the step at t ≥ 0
        }
        if t <= 0.0 {
            return hold(&self.q0, q, qd, qdd);
        }
        let (s, sd, sdd) = self.scaling(t);
        for ((((q, qd), qdd), &q0), &d) in
            q.iter_mut().zip(qd.iter_mut()).zip(qdd.iter_mut()).zip(&self.q0).zip(&self.delta)
        {
            (*q, *qd, *qdd) = (q0 + d * s, d * sd, d * sdd);
        }
    }
}

/// Δ = q1 − q0 after checking both: at least one joint, the same length, finite, and a
/// representable difference.
fn displacement(q0: &[f64], q1: &[f64]) -> Result<Vec<f64>, TrajectoryError> {
    if q0.is_empty() {
        return Err(TrajectoryError("q0: expected at least one joint position, found none".into()));
    }
    check_finite("q0", q0)?;
    check_positions("q1", q1, q0.len())?;
    let delta: Vec<f64> = q1.iter().zip(q0).map(|(b, a)| b - a).collect();
    match delta.iter().position(|d| !d.is_finite()) {
        Some(i) => Err(TrajectoryError(format!(
            "q1[{i}]: the move from {} to {} is too long to represent (q1 − q0 = {})",
            q0[i], q1[i], delta[i]
        ))),
        None => Ok(delta),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(m: &PointToPoint, t: f64) -> ([f64; 2], [f64; 2], [f64; 2]) {
        let (mut q, mut qd, mut qdd) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        m.sample(t, &mut q, &mut qd, &mut qdd);
        (q, qd, qdd)
    }

    #[test]
    fn names_round_trip() {
        for p in [Profile::Step, Profile::Cubic, Profile::Quintic, Profile::Lspb] {
            assert_eq!(Profile::parse(p.name()), Some(p));
        }
        assert_eq!(Profile::parse("trapezoidal"), Some(Profile::Lspb));
        assert_eq!(Profile::parse("Quintic"), None);
    }

    #[test]
    fn quintic_ends_and_midpoint() {
        let m = PointToPoint::new(Profile::Quintic, &[0.5, -1.0], &[1.5, 2.0], 2.0).unwrap();
        assert_eq!(at(&m, 0.0), ([0.5, -1.0], [0.0; 2], [0.0; 2]));
        assert_eq!(at(&m, 2.0), ([1.5, 2.0], [0.0; 2], [0.0; 2]));
        // peak velocity 15 Δ / (8 T) at the midpoint, where q̈ = 0
        let (q, qd, qdd) = at(&m, 1.0);
        assert_eq!(q, [1.0, 0.5]);
        assert!((qd[1] - 15.0 * 3.0 / 16.0).abs() < 1e-15 && qdd[1].abs() < 1e-15);
        assert_eq!(m.peak_velocity(1), 15.0 * 3.0 / 16.0);
    }

    #[test]
    fn step_jumps_at_zero() {
        let m = PointToPoint::new(Profile::Step, &[0.0, 1.0], &[2.0, 3.0], f64::NAN).unwrap();
        assert_eq!(m.duration(), 0.0);
        assert_eq!(at(&m, -1e-300).0, [0.0, 1.0]);
        assert_eq!(at(&m, 0.0), ([2.0, 3.0], [0.0; 2], [0.0; 2]));
        assert_eq!(m.peak_velocity(0), 0.0);
    }

    #[test]
    fn lspb_default_blend_cruises_at_one_and_a_half_mean_speed() {
        let m = PointToPoint::new(Profile::Lspb, &[0.0, 0.0], &[3.0, -6.0], 3.0).unwrap();
        assert_eq!(m.blend(), 1.0);
        let (q, qd, qdd) = at(&m, 1.5);
        assert_eq!((q, qd, qdd), ([1.5, -3.0], [1.5, -3.0], [0.0; 2]));
    }

    #[test]
    fn zero_length_move_with_limits_is_a_hold() {
        for p in [Profile::Cubic, Profile::Quintic, Profile::Lspb] {
            let m = PointToPoint::with_limits(p, &[0.3, 0.4], &[0.3, 0.4], &[1.0; 2], Some(&[1.0; 2])).unwrap();
            assert_eq!(m.duration(), 0.0);
            for t in [-1.0, 0.0, 1.0] {
                assert_eq!(at(&m, t), ([0.3, 0.4], [0.0; 2], [0.0; 2]));
            }
            assert_eq!((m.peak_velocity(0), m.peak_acceleration(1)), (0.0, 0.0));
        }
    }

    #[test]
    fn errors_name_the_parameter() {
        let e = |r: Result<PointToPoint, TrajectoryError>| r.unwrap_err().0;
        assert_eq!(
            e(PointToPoint::new(Profile::Cubic, &[0.0], &[1.0], -1.0)),
            "duration: expected a finite number > 0, found -1"
        );
        assert_eq!(
            e(PointToPoint::new(Profile::Cubic, &[0.0], &[1.0, 2.0], 1.0)),
            "q1: expected 1 joint positions, found 2"
        );
        assert_eq!(
            e(PointToPoint::new(Profile::Quintic, &[0.0, f64::NAN], &[1.0, 2.0], 1.0)),
            "q0[1]: expected a finite number, found NaN"
        );
        assert!(e(PointToPoint::new(Profile::Cubic, &[], &[], 1.0)).starts_with("q0: "));
        assert!(e(PointToPoint::new(Profile::Cubic, &[-1e308], &[1e308], 1.0)).starts_with("q1[0]: "));
        assert!(e(PointToPoint::lspb(&[0.0], &[1.0], 1.0, 0.6)).starts_with("blend: "));
        assert!(e(PointToPoint::lspb(&[0.0], &[1.0], 1.0, 0.0)).starts_with("blend: "));
        assert_eq!(
            e(PointToPoint::with_limits(Profile::Cubic, &[0.0; 3], &[1.0; 3], &[1.0, 1.0, -1.0], None)),
            "max_velocity[2]: expected a finite number > 0, found -1"
        );
        assert!(e(PointToPoint::with_limits(Profile::Cubic, &[0.0], &[1.0], &[1.0], Some(&[])))
            .starts_with("max_acceleration: "));
        assert!(
            e(PointToPoint::with_limits(Profile::Lspb, &[0.0], &[1.0], &[1.0], None)).starts_with("max_acceleration: ")
        );
        assert!(e(PointToPoint::with_limits(Profile::Step, &[0.0], &[1.0], &[1.0], None)).starts_with("profile: "));
        assert!(
            e(PointToPoint::with_limits(Profile::Cubic, &[0.0], &[1.0], &[1e-320], None)).starts_with("max_velocity")
        );
    }
}
