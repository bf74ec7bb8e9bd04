//! Multi-segment paths through via points with blends (the Robotics Toolbox's `mstraj`).

use super::{check_finite, check_limits, check_positions, check_positive, hold, TrajectoryError};

/// How the segment times of a [`ViaPath`] are set.
#[derive(Clone, Debug, PartialEq)]
pub enum ViaTiming {
    /// Per-joint speed limits [rad/s or m/s] (> 0): each segment takes the time of its
    /// slowest joint at its limit, T_j = max_i |Δ_ij| / v_i, and at least the acceleration time.
    MaxVelocity(Vec<f64>),
    /// The time of each segment [s] (one per via point, each ≥ the acceleration time).
    SegmentTimes(Vec<f64>),
}

/// A path from `q0` through via points P_1 … P_m, starting and ending at rest.
///
/// Knots: τ_0 = t_a/2, τ_j = τ_{j−1} + T_j (t_a the acceleration time, T_j segment j's time).
/// The piecewise-linear path L(t) is q0 before τ_0, moves from P_{j−1} to P_j at constant
/// velocity v_j = (P_j − P_{j−1}) / T_j on [τ_{j−1}, τ_j], and holds P_m after τ_m
/// (v_0 = v_{m+1} = 0). Around each knot, on [τ_j − t_a/2, τ_j + t_a/2], the velocity moves
/// from v_j to v_{j+1} along the smoothstep h(σ) = 3σ² − 2σ³, σ = (t − τ_j + t_a/2)/t_a:
///
/// ```text
/// q̇ = v_j + (v_{j+1} − v_j) h(σ),   q̈ = (v_{j+1} − v_j) 6σ(1 − σ) / t_a,
/// q  = L(τ_j − t_a/2) + v_j t_a σ + (v_{j+1} − v_j) t_a (σ³ − σ⁴/2)
/// ```
///
/// so q, q̇ and q̈ are continuous everywhere (q̈ = 0 at the blend ends), |q̇_i| never exceeds
/// max(|v_j,i|, |v_{j+1},i|), |q̈_i| peaks at 1.5 |v_{j+1},i − v_j,i| / t_a, and the path misses
/// the interior via point P_j by (v_{j+1} − v_j) · 3 t_a / 32 at τ_j. It starts moving at
/// t = 0, passes the segments' lines exactly outside the blends, and reaches P_m at rest at
/// the duration Σ T_j + t_a.
#[derive(Clone, Debug, PartialEq)]
pub struct ViaPath {
    q0: Vec<f64>,
    points: Vec<Vec<f64>>,
    /// Segment velocities v_1 … v_m, flattened (m × n).
    velocities: Vec<f64>,
    segment_times: Vec<f64>,
    /// τ_0 … τ_m.
    knots: Vec<f64>,
    acceleration_time: f64,
}

impl ViaPath {
    /// The path from `q0` through `points` (at least one; each `q0.len()` long, finite),
    /// with blend time `acceleration_time` t_a (finite, > 0).
    ///
    /// Errors name the parameter: `points[j][i]`, `max_velocity[i]`, `segment_times[j]`
    /// (wrong count, not finite, or shorter than t_a), `acceleration_time`.
    pub fn new(
        q0: &[f64],
        points: &[Vec<f64>],
        timing: &ViaTiming,
        acceleration_time: f64,
    ) -> Result<Self, TrajectoryError> {
        if q0.is_empty() {
            return Err(TrajectoryError("q0: expected at least one joint position, found none".into()));
        }
        check_finite("q0", q0)?;
        let n = q0.len();
        if points.is_empty() {
            return Err(TrajectoryError("points: expected at least one via point, found none".into()));
        }
        for (j, p) in points.iter().enumerate() {
            check_positions(&format!("points[{j}]"), p, n)?;
        }
        check_positive("acceleration_time", acceleration_time)?;
        let ta = acceleration_time;
        let m = points.len();
        let from = |j: usize| if j == 0 { q0 } else { points[j - 1].as_slice() };
        let segment_times = match timing {
            ViaTiming::MaxVelocity(v) => {
                check_limits("max_velocity", v, n)?;
                let mut times = Vec::with_capacity(m);
                for (j, p) in points.iter().enumerate() {
                    // the slowest joint at its limit, T_j = max_i |Δ_ij| / v_i, and ≥ t_a
                    let tj = from(j).iter().zip(p).zip(v).map(|((a, b), v)| (b - a).abs() / v).fold(ta, f64::max);
                    if !tj.is_finite() {
                        return Err(TrajectoryError(format!(
                            "max_velocity: segment {j} (to points[{j}]) would take {tj} s (expected a finite time)"
                        )));
                    }
                    times.push(tj);
                }
                times
            }
            ViaTiming::SegmentTimes(times) => {
                if times.len() != m {
                    return Err(TrajectoryError(format!(
                        "segment_times: expected {m} values (one per via point), found {}",
                        times.len()
                    )));
                }
                check_finite("segment_times", times)?;
                if let Some(j) = times.iter().position(|&tj| tj < ta) {
                    return Err(TrajectoryError(format!(
                        "segment_times[{j}] = {} s is shorter than acceleration_time {ta} s",
                        times[j]
                    )));
                }
                times.clone()
            }
        };
        let mut velocities = Vec::with_capacity(m * n);
        for (j, (p, &tj)) in points.iter().zip(&segment_times).enumerate() {
            for (i, (a, b)) in from(j).iter().zip(p).enumerate() {
                let v = (b - a) / tj;
                if !v.is_finite() {
                    return Err(TrajectoryError(format!(
                        "points[{j}][{i}]: the segment from {a} to {b} in {tj} s has a non-finite velocity {v}"
                    )));
                }
                velocities.push(v);
            }
        }
        let mut knots = Vec::with_capacity(m + 1);
        knots.push(0.5 * ta);
        for (j, &tj) in segment_times.iter().enumerate() {
            knots.push(knots[j] + tj);
        }
        let path =
            Self { q0: q0.to_vec(), points: points.to_vec(), velocities, segment_times, knots, acceleration_time };
        if !path.duration().is_finite() {
            return Err(TrajectoryError(format!(
                "segment_times: the path would take {} s (expected a finite duration)",
                path.duration()
            )));
        }
        Ok(path)
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.q0.len()
    }

    /// Σ T_j + t_a [s].
    pub fn duration(&self) -> f64 {
        self.knots[self.knots.len() - 1] + 0.5 * self.acceleration_time
    }

    /// q0.
    pub fn start(&self) -> &[f64] {
        &self.q0
    }

    /// P_m.
    pub fn end(&self) -> &[f64] {
        self.point(self.points.len())
    }

    /// The via points P_1 … P_m.
    pub fn points(&self) -> &[Vec<f64>] {
        &self.points
    }

    /// T_1 … T_m [s].
    pub fn segment_times(&self) -> &[f64] {
        &self.segment_times
    }

    /// τ_1 … τ_m: when the path passes (nearest to) each via point [s]; the last is
    /// duration − t_a/2, the end of the last segment's line (P_m is reached at rest at the
    /// duration).
    pub fn knot_times(&self) -> &[f64] {
        &self.knots[1..]
    }

    /// t_a [s].
    pub fn acceleration_time(&self) -> f64 {
        self.acceleration_time
    }

    /// q, q̇, q̈ at time `t` (allocation-free; a binary search for the segment).
    #[inline]
    pub fn sample(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) {
        if t >= self.duration() {
            return hold(self.end(), q, qd, qdd);
        }
        if t <= 0.0 {
            return hold(&self.q0, q, qd, qdd);
        }
        let m = self.points.len();
        let (ta, half) = (self.acceleration_time, 0.5 * self.acceleration_time);
        // the last knot τ_j whose blend [τ_j − t_a/2, τ_j + t_a/2] has begun (τ_0 − t_a/2 = 0 < t)
        let j = self.knots.partition_point(|&k| k - half <= t).saturating_sub(1);
        if t < self.knots[j] + half {
            // blend j: q̇ from v_j to v_{j+1} along h(σ)
            let start = self.knots[j] - half;
            let x = (t - start) / ta;
            let (h, dh) = (x * x * (3.0 - 2.0 * x), 6.0 * x * (1.0 - x) / ta);
            let p = x * x * x * (1.0 - 0.5 * x);
            for (i, ((q, qd), qdd)) in q.iter_mut().zip(qd.iter_mut()).zip(qdd.iter_mut()).enumerate() {
                let (v0, v1) = (self.velocity(j, i), self.velocity(j + 1, i));
                let dv = v1 - v0;
                (*q, *qd, *qdd) = (self.line(j, i, start) + v0 * ta * x + dv * ta * p, v0 + dv * h, dv * dh);
            }
        } else {
            // segment j + 1, on its line (j < m here unless t is NaN)
            let k = (j + 1).min(m);
            for (i, ((q, qd), qdd)) in q.iter_mut().zip(qd.iter_mut()).zip(qdd.iter_mut()).enumerate() {
                (*q, *qd, *qdd) = (self.line(k, i, t), self.velocity(k, i), 0.0);
            }
        }
    }

    /// P_j, with P_0 = q0 (j ≤ m).
    fn point(&self, j: usize) -> &[f64] {
        if j == 0 {
            &self.q0
        } else {
            &self.points[j - 1]
        }
    }

    /// v_j,i: segment j's velocity of joint i, with v_0 = v_{m+1} = 0.
    #[inline]
    fn velocity(&self, j: usize, i: usize) -> f64 {
        if j == 0 || j > self.points.len() {
            0.0
        } else {
            self.velocities[(j - 1) * self.q0.len() + i]
        }
    }

    /// L_i(t) on segment j: P_{j−1} + v_j (t − τ_{j−1}); q0 for j = 0 (the hold before τ_0).
    #[inline]
    fn line(&self, j: usize, i: usize, t: f64) -> f64 {
        if j == 0 {
            self.q0[i]
        } else {
            self.point(j - 1)[i] + self.velocity(j, i) * (t - self.knots[j - 1])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_segment_is_a_blended_rest_to_rest_move() {
        // 2 rad at 1 rad/s with t_a = 0.5 s: T_1 = 2 s, duration 2.5 s
        let p = ViaPath::new(&[0.0], &[vec![2.0]], &ViaTiming::MaxVelocity(vec![1.0]), 0.5).unwrap();
        assert_eq!((p.segment_times(), p.duration(), p.knot_times()), (&[2.0][..], 2.5, &[2.25][..]));
        let (mut q, mut qd, mut qdd) = ([0.0], [0.0], [0.0]);
        p.sample(1.25, &mut q, &mut qd, &mut qdd); // on the line P_0 + v_1 (t − τ_0)
        assert_eq!((q, qd, qdd), ([1.0], [1.0], [0.0]));
        p.sample(0.25, &mut q, &mut qd, &mut qdd); // mid-blend: passes q0 + v_1·3t_a/32
        assert!((q[0] - 3.0 * 0.5 / 32.0).abs() < 1e-15 && (qd[0] - 0.5).abs() < 1e-15);
        assert!((qdd[0] - 1.5 / 0.5).abs() < 1e-15);
        p.sample(2.5, &mut q, &mut qd, &mut qdd);
        assert_eq!((q, qd, qdd), ([2.0], [0.0], [0.0]));
    }

    #[test]
    fn errors_name_the_parameter() {
        let e = |r: Result<ViaPath, TrajectoryError>| r.unwrap_err().0;
        let v = ViaTiming::MaxVelocity(vec![1.0; 2]);
        assert_eq!(
            e(ViaPath::new(&[0.0; 2], &[vec![1.0; 2], vec![0.0]], &v, 0.1)),
            "points[1]: expected 2 joint positions, found 1"
        );
        assert_eq!(
            e(ViaPath::new(&[0.0; 2], &[vec![1.0, f64::INFINITY]], &v, 0.1)),
            "points[0][1]: expected a finite number, found inf"
        );
        assert!(e(ViaPath::new(&[0.0; 2], &[], &v, 0.1)).starts_with("points: "));
        assert!(e(ViaPath::new(&[0.0; 2], &[vec![1.0; 2]], &v, 0.0)).starts_with("acceleration_time: "));
        assert!(e(ViaPath::new(&[0.0; 2], &[vec![1.0; 2]], &ViaTiming::MaxVelocity(vec![1.0]), 0.1))
            .starts_with("max_velocity: "));
        let ts = |t: Vec<f64>| ViaTiming::SegmentTimes(t);
        assert_eq!(
            e(ViaPath::new(&[0.0; 2], &[vec![1.0; 2]], &ts(vec![0.1]), 0.2)),
            "segment_times[0] = 0.1 s is shorter than acceleration_time 0.2 s"
        );
        assert!(e(ViaPath::new(&[0.0; 2], &[vec![1.0; 2]], &ts(vec![]), 0.2)).starts_with("segment_times: "));
        assert!(e(ViaPath::new(&[0.0; 2], &[vec![1.0; 2]], &ts(vec![f64::NAN]), 0.2)).starts_with("segment_times[0]: "));
    }
}
