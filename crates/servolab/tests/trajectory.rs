//! Trajectories: boundary conditions met exactly, limits never exceeded (sampled finely),
//! q and q̇ continuous across via points, and agreement with the closed forms of
//! `trajectory/ptp.rs` and `trajectory/via.rs` (the formulas in their docs; the LSPB and
//! `mstraj` blends as in Corke, *Robotics, Vision and Control*, 3rd ed., §3.3), and with the
//! Robotics Toolbox for Python 1.5.0's `quintic` and `trapezoidal` (`tests/data/trajectory_rtb.json`,
//! written by `tools/reference/gen_trajectory.py`).

use proptest::prelude::*;
use servolab::trajectory::*;

#[path = "common/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::allocations;

/// Uniform samples over [0, T] for the sampled maxima (20,000 intervals).
const SAMPLES: usize = 20_000;

#[derive(Clone, Debug, PartialEq)]
struct State {
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
}

fn at(tr: &Trajectory, t: f64) -> State {
    let n = tr.dof();
    let mut s = State { q: vec![f64::NAN; n], qd: vec![f64::NAN; n], qdd: vec![f64::NAN; n] };
    tr.sample(t, &mut s.q, &mut s.qd, &mut s.qdd);
    s
}

fn rest(q: &[f64]) -> State {
    State { q: q.to_vec(), qd: vec![0.0; q.len()], qdd: vec![0.0; q.len()] }
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

fn qd(s: &State) -> &[f64] {
    &s.qd
}

fn qdd(s: &State) -> &[f64] {
    &s.qdd
}

/// Per joint, the max over [0, T] of |pick(state)_i|: the uniform samples, the one-sided
/// samples 1e-12·T inside each end (the cubic's q̈ jumps there from the hold's 0), and the
/// best of those refined by a golden-section search between its neighbours (a grid alone
/// bounds an irrational-time peak, such as the quintic's q̈ at τ = (3 − √3)/6, only to ~1e-8
/// relative).
fn sampled_peaks(tr: &Trajectory, pick: fn(&State) -> &[f64]) -> Vec<f64> {
    let (n, tt) = (tr.dof(), tr.duration());
    let h = tt / SAMPLES as f64;
    let mut s = rest(&vec![0.0; n]);
    let mut f = |t: f64, i: usize| {
        tr.sample(t, &mut s.q, &mut s.qd, &mut s.qdd);
        pick(&s)[i].abs()
    };
    let mut peaks = Vec::with_capacity(n);
    for i in 0..n {
        let (mut best, mut best_t) = (f64::NEG_INFINITY, 0.0);
        for t in (0..=SAMPLES).map(|k| k as f64 * h).chain([1e-12 * tt, tt * (1.0 - 1e-12)]) {
            let v = f(t, i);
            if v > best {
                (best, best_t) = (v, t);
            }
        }
        let (mut a, mut b) = ((best_t - h).max(1e-12 * tt), (best_t + h).min(tt * (1.0 - 1e-12)));
        let g = 0.5 * (5f64.sqrt() - 1.0);
        for _ in 0..100 {
            let (c, d) = (b - g * (b - a), a + g * (b - a));
            if f(c, i) >= f(d, i) {
                b = d;
            } else {
                a = c;
            }
        }
        peaks.push(best.max(f(0.5 * (a + b), i)));
    }
    peaks
}

const Q0: [f64; 3] = [0.5, -1.0, 0.0];
const Q1: [f64; 3] = [1.5, 2.0, -0.25];

/// The moves of the fixed tests: every profile with a given duration, LSPB with its default,
/// a short and a triangular blend, and the limit-timed ones.
fn ptp_moves() -> Vec<(&'static str, PointToPoint)> {
    let (v, a) = ([1.0, 2.0, 0.5], [4.0, 3.0, 1.0]);
    vec![
        ("cubic", PointToPoint::new(Profile::Cubic, &Q0, &Q1, 2.0).unwrap()),
        ("quintic", PointToPoint::new(Profile::Quintic, &Q0, &Q1, 2.0).unwrap()),
        ("lspb T/3", PointToPoint::new(Profile::Lspb, &Q0, &Q1, 2.0).unwrap()),
        ("lspb 0.3 s", PointToPoint::lspb(&Q0, &Q1, 2.0, 0.3).unwrap()),
        ("lspb triangular", PointToPoint::lspb(&Q0, &Q1, 2.0, 1.0).unwrap()),
        ("cubic v", PointToPoint::with_limits(Profile::Cubic, &Q0, &Q1, &v, None).unwrap()),
        ("cubic v a", PointToPoint::with_limits(Profile::Cubic, &Q0, &Q1, &v, Some(&a)).unwrap()),
        ("quintic v", PointToPoint::with_limits(Profile::Quintic, &Q0, &Q1, &v, None).unwrap()),
        ("quintic v a", PointToPoint::with_limits(Profile::Quintic, &Q0, &Q1, &v, Some(&a)).unwrap()),
        ("lspb v a", PointToPoint::with_limits(Profile::Lspb, &Q0, &Q1, &v, Some(&a)).unwrap()),
        ("lspb v a triangular", PointToPoint::with_limits(Profile::Lspb, &Q0, &Q1, &[9.0; 3], Some(&a)).unwrap()),
    ]
}

/// s, ṡ, s̈ of the doc table of `Profile` (evaluated independently: power form, not Horner).
fn closed_form(m: &PointToPoint, t: f64) -> (f64, f64, f64) {
    let (tt, tb) = (m.duration(), m.blend());
    let x = t / tt;
    match m.profile() {
        Profile::Step => (1.0, 0.0, 0.0),
        Profile::Cubic => {
            (3.0 * x.powi(2) - 2.0 * x.powi(3), (6.0 * x - 6.0 * x.powi(2)) / tt, (6.0 - 12.0 * x) / tt.powi(2))
        }
        Profile::Quintic => (
            10.0 * x.powi(3) - 15.0 * x.powi(4) + 6.0 * x.powi(5),
            (30.0 * x.powi(2) - 60.0 * x.powi(3) + 30.0 * x.powi(4)) / tt,
            (60.0 * x - 180.0 * x.powi(2) + 120.0 * x.powi(3)) / tt.powi(2),
        ),
        Profile::Lspb => {
            let a = 1.0 / (tb * (tt - tb));
            if t < tb {
                (0.5 * a * t * t, a * t, a)
            } else if t <= tt - tb {
                (0.5 * a * tb * tb + (t - tb) / (tt - tb), 1.0 / (tt - tb), 0.0)
            } else {
                (1.0 - 0.5 * a * (tt - t).powi(2), a * (tt - t), -a)
            }
        }
    }
}

#[test]
fn ptp_ends_are_exact_for_every_profile() {
    for (name, m) in ptp_moves() {
        let tt = m.duration();
        let tr = Trajectory::from(m.clone());
        assert_eq!((tr.dof(), tr.duration(), tr.start(), tr.end()), (3, tt, &Q0[..], &Q1[..]), "{name}");
        for t in [-1.0, -1e-300, 0.0] {
            assert_eq!(at(&tr, t), rest(&Q0), "{name} at t = {t}");
        }
        for t in [tt, tt + 1e-300, tt + 1.0, f64::INFINITY] {
            assert_eq!(at(&tr, t), rest(&Q1), "{name} at t = {t}");
        }
        // the one-sided limits at 1e-9·T inside the ends: q and q̇ continue the hold; q̈ does
        // too except for the cubic (±6Δ/T²) and the LSPB (±Δ/(t_b (T − t_b)))
        for (t, q_end, sign) in [(1e-9 * tt, &Q0, 1.0), (tt * (1.0 - 1e-9), &Q1, -1.0)] {
            let s = at(&tr, t);
            for i in 0..3 {
                let (d, peak_a) = (Q1[i] - Q0[i], m.peak_acceleration(i));
                assert!((s.q[i] - q_end[i]).abs() <= 1e-12, "{name}: q[{i}]({t}) = {}", s.q[i]);
                assert!(s.qd[i].abs() <= 1e-7 * m.peak_velocity(i), "{name}: q̇[{i}]({t}) = {}", s.qd[i]);
                let jump = match m.profile() {
                    Profile::Cubic | Profile::Lspb => sign * d.signum() * peak_a,
                    _ => 0.0,
                };
                assert!((s.qdd[i] - jump).abs() <= 1e-7 * peak_a, "{name}: q̈[{i}]({t}) = {}", s.qdd[i]);
            }
        }
    }
    // the step: q0 before 0, q1 from 0 on
    let tr = Trajectory::from(PointToPoint::new(Profile::Step, &Q0, &Q1, 1.0).unwrap());
    assert_eq!((tr.duration(), at(&tr, -1e-300), at(&tr, 0.0), at(&tr, 5.0)), (0.0, rest(&Q0), rest(&Q1), rest(&Q1)));
}

#[test]
fn ptp_matches_the_closed_forms() {
    let mut worst = 0.0f64;
    for (name, m) in ptp_moves() {
        let (tr, tt) = (Trajectory::from(m.clone()), m.duration());
        for k in 1..SAMPLES {
            let t = tt * k as f64 / SAMPLES as f64;
            let (s, sd, sdd) = closed_form(&m, t);
            let got = at(&tr, t);
            for i in 0..3 {
                let d = Q1[i] - Q0[i];
                // relative to Δ, in units of T: the power form's 60τ − 180τ² + 120τ³ cancels
                let err = [
                    (got.q[i] - (Q0[i] + d * s)).abs() / d.abs(),
                    (got.qd[i] - d * sd).abs() * tt / d.abs(),
                    (got.qdd[i] - d * sdd).abs() * tt * tt / d.abs(),
                ];
                let e = err.iter().fold(0.0f64, |a, b| a.max(*b));
                assert!(e <= 1e-13, "{name}: t = {t}, joint {i}: errors {err:?}");
                worst = worst.max(e);
            }
        }
    }
    eprintln!("ptp vs closed forms: max |error|/|Δ| of q, q̇·T, q̈·T² = {worst:.2e}");
}

#[test]
fn ptp_derivatives_match_central_differences() {
    let h = 1e-5;
    for (name, m) in ptp_moves() {
        let (tr, tt, tb) = (Trajectory::from(m.clone()), m.duration(), m.blend());
        for k in 1..200 {
            let t = tt * k as f64 / 200.0;
            if m.profile() == Profile::Lspb && ((t - tb).abs() < 2.0 * h || (t - (tt - tb)).abs() < 2.0 * h) {
                continue; // q̈ switches there
            }
            let (a, b, s) = (at(&tr, t - h), at(&tr, t + h), at(&tr, t));
            for i in 0..3 {
                let (pv, pa) = (m.peak_velocity(i), m.peak_acceleration(i));
                let dq = (b.q[i] - a.q[i]) / (2.0 * h);
                let dqd = (b.qd[i] - a.qd[i]) / (2.0 * h);
                assert!((dq - s.qd[i]).abs() <= 1e-8 * pv, "{name}: t = {t}: Δq/Δt = {dq}, q̇ = {}", s.qd[i]);
                assert!((dqd - s.qdd[i]).abs() <= 1e-7 * pa, "{name}: t = {t}: Δq̇/Δt = {dqd}, q̈ = {}", s.qdd[i]);
            }
        }
    }
}

#[test]
fn ptp_peaks_equal_the_sampled_maxima() {
    let mut worst = 0.0f64;
    for (name, m) in ptp_moves() {
        let tr = Trajectory::from(m.clone());
        let (vs, as_) = (sampled_peaks(&tr, qd), sampled_peaks(&tr, qdd));
        for i in 0..3 {
            let (v, a) = (vs[i], as_[i]);
            let (pv, pa) = (m.peak_velocity(i), m.peak_acceleration(i));
            assert!((v - pv).abs() <= 1e-9 * pv, "{name}: joint {i}: sampled |q̇| max {v}, closed form {pv}");
            assert!((a - pa).abs() <= 1e-9 * pa, "{name}: joint {i}: sampled |q̈| max {a}, closed form {pa}");
            worst = worst.max(((v - pv) / pv).abs()).max(((a - pa) / pa).abs());
        }
    }
    eprintln!("ptp: max relative difference, sampled peak vs peak_velocity/peak_acceleration = {worst:.2e}");
}

#[test]
fn lspb_cruise_blend_and_triangle_closed_forms() {
    // t_b = 0.5 s of T = 2 s, Δ = [1, 3, −0.25]: cruise Δ/(T − t_b), blend ±Δ/(t_b (T − t_b))
    let m = PointToPoint::lspb(&Q0, &Q1, 2.0, 0.5).unwrap();
    let tr = Trajectory::from(m.clone());
    for i in 0..3 {
        let d = Q1[i] - Q0[i];
        let (v, a) = (d / 1.5, d / 0.75);
        assert!((m.peak_velocity(i) - v.abs()).abs() <= 1e-15 && (m.peak_acceleration(i) - a.abs()).abs() <= 1e-15);
        for t in [0.5, 0.7, 1.0, 1.5] {
            assert!((at(&tr, t).qd[i] - v).abs() <= 1e-15, "cruise at t = {t}");
            assert_eq!(at(&tr, t).qdd[i], 0.0);
        }
        for t in [0.1, 0.49] {
            assert!((at(&tr, t).qdd[i] - a).abs() <= 1e-15 && (at(&tr, 2.0 - t).qdd[i] + a).abs() <= 1e-15);
            assert!((at(&tr, t).q[i] - (Q0[i] + 0.5 * a * t * t)).abs() <= 1e-15);
            assert!((at(&tr, 2.0 - t).q[i] - (Q1[i] - 0.5 * a * t * t)).abs() <= 1e-15);
        }
        assert!((at(&tr, 1.0).q[i] - 0.5 * (Q0[i] + Q1[i])).abs() <= 1e-15, "the midpoint at T/2");
    }
    // the default t_b = T/3 cruises at 1.5 Δ/T (the Robotics Toolbox's default)
    let m = PointToPoint::new(Profile::Lspb, &Q0, &Q1, 2.0).unwrap();
    assert_eq!(m.blend(), 2.0 / 3.0);
    for i in 0..3 {
        assert!((at(&m.clone().into(), 1.0).qd[i] - 1.5 * (Q1[i] - Q0[i]) / 2.0).abs() <= 1e-15);
    }
    // triangular, t_b = T/2: peak q̇ 2Δ/T at T/2, q̈ ±4Δ/T²
    let m = PointToPoint::lspb(&Q0, &Q1, 2.0, 1.0).unwrap();
    for i in 0..3 {
        let d = Q1[i] - Q0[i];
        assert!((m.peak_velocity(i) - d.abs()).abs() <= 1e-15 && (m.peak_acceleration(i) - d.abs()).abs() <= 1e-15);
        assert!((at(&m.clone().into(), 1.0).qd[i] - d).abs() <= 1e-15);
        assert!((at(&m.clone().into(), 1.0).q[i] - 0.5 * (Q0[i] + Q1[i])).abs() <= 1e-15);
    }
}

#[test]
fn with_limits_durations_in_numbers() {
    // Δ = [1, 3, −0.25]; v = [1, 2, 0.5], a = [4, 3, 1]
    let (v, a) = ([1.0, 2.0, 0.5], [4.0, 3.0, 1.0]);
    let ptp = |p, a: Option<&[f64]>| PointToPoint::with_limits(p, &Q0, &Q1, &v, a).unwrap();
    // cubic: max(1.5·3/2, √(6·3/3)) = max(2.25, 2.449…); velocity-only 2.25
    assert_eq!(ptp(Profile::Cubic, None).duration(), 2.25);
    assert_eq!(ptp(Profile::Cubic, Some(&a)).duration(), 6f64.sqrt());
    // quintic: max(15/8·3/2, √(10/√3·3/3)) = max(2.8125, 2.403)
    assert_eq!(ptp(Profile::Quintic, None).duration(), 2.8125);
    assert_eq!(ptp(Profile::Quintic, Some(&a)).duration(), 2.8125);
    // LSPB: D_v = 1.5, D_a = 1, √D_a < D_v: t_b = 2/3, T = 1.5 + 2/3
    let m = ptp(Profile::Lspb, Some(&a));
    assert_eq!((m.blend(), m.duration()), (1.0 / 1.5, 1.5 + 1.0 / 1.5));
    assert!((m.peak_velocity(1) - 2.0).abs() <= 1e-15 && (m.peak_acceleration(1) - 3.0).abs() <= 1e-15);
    // LSPB triangular: v = 9 leaves D_v = 1/3 < √D_a = 1: t_b = 1, T = 2
    let m = PointToPoint::with_limits(Profile::Lspb, &Q0, &Q1, &[9.0; 3], Some(&a)).unwrap();
    assert_eq!((m.blend(), m.duration()), (1.0, 2.0));
    assert_eq!(m.peak_acceleration(1), 3.0);
}

/// (profile, with acceleration limits) of the limit-timed moves.
const LIMITED: [(Profile, bool); 5] = [
    (Profile::Cubic, false),
    (Profile::Cubic, true),
    (Profile::Quintic, false),
    (Profile::Quintic, true),
    (Profile::Lspb, true),
];

fn random_move() -> impl Strategy<Value = (usize, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>)> {
    (0..LIMITED.len(), 1usize..=6).prop_flat_map(|(k, n)| {
        let v = || prop::collection::vec(-3.0..3.0f64, n);
        (Just(k), v(), v(), prop::collection::vec(0.1..5.0f64, n), prop::collection::vec(0.1..20.0f64, n))
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Random moves and limits: the sampled |q̇_i|, |q̈_i| stay within the limits (to 1e-12
    /// relative), the binding joint reaches its limit (to 1e-9: time-optimal), every joint's
    /// progress (q_i − q0_i)/Δ_i is the same s(t), and the duration is the doc's formula.
    #[test]
    fn with_limits_moves_stay_within_and_touch_their_limits(
        (k, q0, q1, v, a) in random_move()
    ) {
        let (profile, accel) = LIMITED[k];
        let n = q0.len();
        let m = PointToPoint::with_limits(profile, &q0, &q1, &v, accel.then_some(&a[..])).unwrap();
        let tt = m.duration();
        let d: Vec<f64> = (0..n).map(|i| q1[i] - q0[i]).collect();
        // the duration formula of the docs
        let want = match profile {
            Profile::Lspb => {
                let dv = (0..n).map(|i| d[i].abs() / v[i]).fold(0.0, f64::max);
                let da = (0..n).map(|i| d[i].abs() / a[i]).fold(0.0, f64::max);
                if da.sqrt() >= dv { 2.0 * da.sqrt() } else { dv + da / dv }
            }
            _ => {
                let (cv, ca) = if profile == Profile::Cubic { (1.5, 6.0) } else { (15.0 / 8.0, 10.0 / 3f64.sqrt()) };
                (0..n)
                    .map(|i| {
                        let tv = cv * d[i].abs() / v[i];
                        if accel { tv.max((ca * d[i].abs() / a[i]).sqrt()) } else { tv }
                    })
                    .fold(0.0, f64::max)
            }
        };
        prop_assert!((tt - want).abs() <= 1e-14 * want, "T = {tt}, formula {want}");
        let tr = Trajectory::from(m.clone());
        let mut binding = 0.0f64;
        let (svs, sas) = (sampled_peaks(&tr, qd), sampled_peaks(&tr, qdd));
        for i in 0..n {
            let sv = svs[i];
            prop_assert!(sv <= v[i] * (1.0 + 1e-12), "joint {i}: |q̇| {sv} > {}", v[i]);
            prop_assert!(m.peak_velocity(i) <= v[i] * (1.0 + 1e-12));
            prop_assert!((sv - m.peak_velocity(i)).abs() <= 1e-9 * m.peak_velocity(i));
            binding = binding.max(sv / v[i]);
            if accel {
                let sa = sas[i];
                prop_assert!(sa <= a[i] * (1.0 + 1e-12), "joint {i}: |q̈| {sa} > {}", a[i]);
                prop_assert!(m.peak_acceleration(i) <= a[i] * (1.0 + 1e-12));
                prop_assert!((sa - m.peak_acceleration(i)).abs() <= 1e-9 * m.peak_acceleration(i));
                binding = binding.max(sa / a[i]);
            }
        }
        prop_assert!(binding >= 1.0 - 1e-9, "no joint reaches its limit: max ratio {binding}");
        // every joint on the same s(t): all start and finish together
        let far = (0..n).max_by(|&i, &j| d[i].abs().total_cmp(&d[j].abs())).unwrap();
        for j in 1..20 {
            let s = at(&tr, tt * j as f64 / 20.0);
            let progress = (s.q[far] - q0[far]) / d[far];
            prop_assert!(progress > 0.0 && progress < 1.0);
            for i in (0..n).filter(|&i| d[i].abs() > 1e-3) {
                prop_assert!(((s.q[i] - q0[i]) / d[i] - progress).abs() <= 1e-11);
            }
        }
        prop_assert_eq!(at(&tr, tt), rest(&q1));
        prop_assert_eq!(at(&tr, 0.0), rest(&q0));
    }
}

// ---- via paths ----

/// A 3-joint path through 4 via points, one segment set by t_a (a short hop) and one a pure
/// reversal.
fn via_points() -> (Vec<f64>, Vec<Vec<f64>>) {
    (vec![0.0, 0.5, -0.5], vec![vec![1.0, 0.5, 0.0], vec![1.01, 0.52, 0.0], vec![-0.5, 1.5, 0.3], vec![0.25, 1.0, 0.3]])
}

const VMAX: [f64; 3] = [1.0, 0.5, 2.0];
const TA: f64 = 0.2;

/// P_j (P_0 = q0) and v_j (v_0 = v_{m+1} = 0) from the path's own points and segment times.
fn point(p: &ViaPath, j: usize) -> &[f64] {
    if j == 0 {
        p.start()
    } else {
        &p.points()[j - 1]
    }
}

fn velocity(p: &ViaPath, j: usize) -> Vec<f64> {
    if j == 0 || j > p.points().len() {
        return vec![0.0; p.dof()];
    }
    let (a, b, tj) = (point(p, j - 1), point(p, j), p.segment_times()[j - 1]);
    a.iter().zip(b).map(|(a, b)| (b - a) / tj).collect()
}

/// τ_0 … τ_m.
fn knots(p: &ViaPath) -> Vec<f64> {
    std::iter::once(0.5 * p.acceleration_time()).chain(p.knot_times().iter().copied()).collect()
}

#[test]
fn via_max_velocity_timing_sets_segment_times_and_bounds_speed() {
    let (q0, pts) = via_points();
    let p = ViaPath::new(&q0, &pts, &ViaTiming::MaxVelocity(VMAX.to_vec()), TA).unwrap();
    let m = pts.len();
    for (j, b) in pts.iter().enumerate() {
        let a = point(&p, j);
        let want = (0..3).map(|i| (b[i] - a[i]).abs() / VMAX[i]).fold(0.0, f64::max).max(TA);
        assert_eq!(p.segment_times()[j], want, "T_{}", j + 1);
    }
    assert_eq!(p.segment_times()[1], TA, "the short hop takes t_a");
    // knots τ_j = τ_{j−1} + T_j from τ_0 = t_a/2, duration Σ T_j + t_a
    let tau = knots(&p);
    for j in 1..=m {
        assert!((tau[j] - tau[j - 1] - p.segment_times()[j - 1]).abs() <= 1e-15);
    }
    let total: f64 = p.segment_times().iter().sum::<f64>() + TA;
    assert!((p.duration() - total).abs() <= 1e-15 && (tau[m] - (p.duration() - 0.5 * TA)).abs() <= 1e-15);
    // |q̇_i| ≤ v_i everywhere, reached on the segments each joint binds
    let tr = Trajectory::from(p.clone());
    let (vs, as_) = (sampled_peaks(&tr, qd), sampled_peaks(&tr, qdd));
    for i in 0..3 {
        let peak = vs[i];
        assert!(peak <= VMAX[i] * (1.0 + 1e-12), "joint {i}: |q̇| {peak} > {}", VMAX[i]);
        let reaches = (1..=m).any(|j| (velocity(&p, j)[i].abs() - VMAX[i]).abs() <= 1e-12);
        assert_eq!(reaches, (peak - VMAX[i]).abs() <= 1e-12, "joint {i}");
        // |q̈_i| peaks at 1.5 |v_{j+1} − v_j| / t_a
        let pa = (0..=m).map(|j| 1.5 * (velocity(&p, j + 1)[i] - velocity(&p, j)[i]).abs() / TA).fold(0.0, f64::max);
        let sa = as_[i];
        assert!((sa - pa).abs() <= 1e-9 * pa, "joint {i}: sampled |q̈| max {sa}, closed form {pa}");
    }
}

#[test]
fn via_segment_times_are_honoured_and_it_ends_at_rest() {
    let (q0, pts) = via_points();
    let times = vec![1.5, 0.2, 3.0, 1.0];
    let p = ViaPath::new(&q0, &pts, &ViaTiming::SegmentTimes(times.clone()), TA).unwrap();
    assert_eq!(p.segment_times(), &times[..]);
    assert_eq!(p.knot_times(), &[0.1 + 1.5, 0.1 + 1.5 + 0.2, 0.1 + 1.5 + 0.2 + 3.0, 0.1 + 1.5 + 0.2 + 3.0 + 1.0][..]);
    assert!((p.duration() - 5.9).abs() <= 1e-15);
    let tr = Trajectory::from(p.clone());
    assert_eq!((tr.start(), tr.end()), (&q0[..], &pts[3][..]));
    assert_eq!(at(&tr, p.duration()), rest(&pts[3]));
    assert_eq!(at(&tr, p.duration() + 1.0), rest(&pts[3]));
    assert_eq!(at(&tr, 0.0), rest(&q0));
    assert_eq!(at(&tr, -1.0), rest(&q0));
    // the one-sided limits at the ends continue the holds (the blends end with q̈ = 0)
    let (s0, s1) = (at(&tr, 1e-9), at(&tr, p.duration() - 1e-9));
    assert!(max_abs_diff(&s0.q, &q0) <= 1e-15 && max_abs_diff(&s1.q, &pts[3]) <= 1e-15);
    assert!(s0.qd.iter().chain(&s1.qd).all(|v| v.abs() <= 1e-13), "{s0:?} {s1:?}");
    assert!(s0.qdd.iter().chain(&s1.qdd).all(|v| v.abs() <= 1e-6), "{s0:?} {s1:?}");
}

#[test]
fn via_passes_the_segment_lines_outside_the_blends() {
    let (q0, pts) = via_points();
    let p = ViaPath::new(&q0, &pts, &ViaTiming::MaxVelocity(VMAX.to_vec()), TA).unwrap();
    let (tr, tau, half, m) = (Trajectory::from(p.clone()), knots(&p), 0.5 * TA, pts.len());
    let mut checked = 0;
    let mut worst = 0.0f64;
    for k in 0..=SAMPLES {
        let t = p.duration() * k as f64 / SAMPLES as f64;
        // segment j's line on [τ_{j−1} + t_a/2, τ_j − t_a/2]
        let Some(j) = (1..=m).find(|&j| t >= tau[j - 1] + half && t <= tau[j] - half) else { continue };
        let (s, a, v) = (at(&tr, t), point(&p, j - 1), velocity(&p, j));
        for i in 0..3 {
            let line = a[i] + v[i] * (t - tau[j - 1]);
            worst = worst.max((s.q[i] - line).abs());
            assert!((s.q[i] - line).abs() <= 1e-14, "t = {t}: q[{i}] = {}, line {line}", s.q[i]);
            assert!((s.qd[i] - v[i]).abs() <= 1e-14 && s.qdd[i].abs() <= 1e-13, "t = {t}: {s:?}");
        }
        checked += 1;
    }
    assert!(checked > SAMPLES / 2, "{checked} samples on the lines");
    eprintln!("via: max |q − segment line| outside the blends = {worst:.2e}");
}

#[test]
fn via_misses_interior_points_by_three_thirty_seconds_of_the_velocity_change() {
    let (q0, pts) = via_points();
    for timing in [ViaTiming::MaxVelocity(VMAX.to_vec()), ViaTiming::SegmentTimes(vec![1.5, 0.2, 3.0, 1.0])] {
        let p = ViaPath::new(&q0, &pts, &timing, TA).unwrap();
        let (tr, tau) = (Trajectory::from(p.clone()), knots(&p));
        let mut worst = 0.0f64;
        // every knot: the interior via points, and τ_0, τ_m where v_0 = v_{m+1} = 0
        for (j, &tj) in tau.iter().enumerate() {
            let (s, pj) = (at(&tr, tj), point(&p, j));
            let (v0, v1) = (velocity(&p, j), velocity(&p, j + 1));
            for i in 0..3 {
                let miss = (v1[i] - v0[i]) * 3.0 * TA / 32.0;
                worst = worst.max((s.q[i] - pj[i] - miss).abs());
                assert!(
                    (s.q[i] - pj[i] - miss).abs() <= 1e-14,
                    "τ_{j}: q[{i}] − P = {}, expected {miss}",
                    s.q[i] - pj[i]
                );
                assert!((s.qd[i] - 0.5 * (v0[i] + v1[i])).abs() <= 1e-14, "τ_{j}: q̇ is the mean velocity");
            }
        }
        eprintln!("via: max |q(τ_j) − P_j − Δv·3t_a/32| = {worst:.2e}");
    }
}

#[test]
fn via_is_c2_across_blend_boundaries() {
    let (q0, pts) = via_points();
    let p = ViaPath::new(&q0, &pts, &ViaTiming::MaxVelocity(VMAX.to_vec()), TA).unwrap();
    let (tr, tau, half) = (Trajectory::from(p.clone()), knots(&p), 0.5 * TA);
    // left and right limits at ±1e-9 around every blend start and end: jumps of at most
    // 2e-9 times the next derivative's bound (|q̇| ≤ 2, |q̈| ≤ 1.5·4/t_a, |q⃛| ≤ 6·4/t_a²)
    let e = 1e-9;
    for &b in tau.iter().flat_map(|t| [t - half, t + half]).collect::<Vec<_>>().iter() {
        if b <= 0.0 || b >= p.duration() {
            continue; // the start and end holds: checked in via_segment_times_are_honoured…
        }
        let (l, r) = (at(&tr, b - e), at(&tr, b + e));
        assert!(max_abs_diff(&l.q, &r.q) <= 2.0 * e * 2.0, "q jumps at t = {b}: {l:?} {r:?}");
        assert!(max_abs_diff(&l.qd, &r.qd) <= 2.0 * e * 1.5 * 4.0 / TA, "q̇ jumps at t = {b}");
        assert!(max_abs_diff(&l.qdd, &r.qdd) <= 2.0 * e * 6.0 * 4.0 / (TA * TA), "q̈ jumps at t = {b}");
    }
    // central differences inside the blends and along the lines, away from the switches
    let h = 1e-6;
    for k in 1..2000 {
        let t = p.duration() * k as f64 / 2000.0;
        if tau.iter().any(|&c| (t - c + half).abs() < 2.0 * h || (t - c - half).abs() < 2.0 * h) {
            continue;
        }
        let (a, b, s) = (at(&tr, t - h), at(&tr, t + h), at(&tr, t));
        for i in 0..3 {
            assert!(((b.q[i] - a.q[i]) / (2.0 * h) - s.qd[i]).abs() <= 1e-7, "t = {t}: q̇[{i}]");
            assert!(((b.qd[i] - a.qd[i]) / (2.0 * h) - s.qdd[i]).abs() <= 1e-6, "t = {t}: q̈[{i}]");
        }
    }
}

fn random_path() -> impl Strategy<Value = (Vec<f64>, Vec<Vec<f64>>, Vec<f64>, f64)> {
    (1usize..=4, 1usize..=5).prop_flat_map(|(n, m)| {
        let q = move || prop::collection::vec(-2.0..2.0f64, n);
        (q(), prop::collection::vec(q(), m), prop::collection::vec(0.2..3.0f64, n), 0.02..0.5f64)
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Random paths timed by MaxVelocity: |q̇_i| ≤ v_i everywhere (sampled), q, q̇ continuous
    /// at the blend boundaries, P_m reached at rest at Σ T_j + t_a.
    #[test]
    fn via_random_paths_stay_within_speed_and_are_continuous((q0, pts, v, ta) in random_path()) {
        let p = ViaPath::new(&q0, &pts, &ViaTiming::MaxVelocity(v.clone()), ta).unwrap();
        let tr = Trajectory::from(p.clone());
        let dur = p.duration();
        prop_assert!((dur - (p.segment_times().iter().sum::<f64>() + ta)).abs() <= 1e-13);
        for k in 0..=2000 {
            let s = at(&tr, dur * k as f64 / 2000.0);
            for (i, (qd, vi)) in s.qd.iter().zip(&v).enumerate() {
                prop_assert!(qd.abs() <= vi * (1.0 + 1e-12), "|q̇[{i}]| = {} > {vi}", qd.abs());
            }
        }
        for &c in &knots(&p) {
            for b in [c - 0.5 * ta, c + 0.5 * ta] {
                let (l, r) = (at(&tr, b - 1e-9), at(&tr, b + 1e-9));
                let vmax = v.iter().fold(0.0f64, |a, b| a.max(*b));
                prop_assert!(max_abs_diff(&l.q, &r.q) <= 2e-9 * vmax + 1e-14);
                prop_assert!(max_abs_diff(&l.qd, &r.qd) <= 2e-9 * 3.0 * vmax / ta + 1e-13);
            }
        }
        prop_assert_eq!(at(&tr, dur), rest(&pts[pts.len() - 1]));
        prop_assert!(max_abs_diff(&at(&tr, dur - 1e-9).q, &pts[pts.len() - 1]) <= 1e-12);
    }
}

// ---- sequences ----

#[test]
fn sequence_dwells_hold_and_boundaries_are_exact() {
    let (q0, pts) = via_points();
    let a = PointToPoint::new(Profile::Quintic, &[0.0, 0.0, 0.0], &q0, 1.0).unwrap();
    let b = ViaPath::new(&q0, &pts, &ViaTiming::MaxVelocity(VMAX.to_vec()), TA).unwrap();
    let c = PointToPoint::with_limits(Profile::Lspb, &pts[3], &[0.0; 3], &VMAX, Some(&[2.0; 3])).unwrap();
    let mut s = Sequence::new(0.25, a.clone().into()).unwrap();
    s.push(0.5, b.clone().into()).unwrap();
    s.push(0.0, c.clone().into()).unwrap();
    let starts = [0.25, 1.75, 1.75 + b.duration()];
    assert_eq!(s.starts(), &starts[..]);
    assert!((s.duration() - (starts[2] + c.duration())).abs() <= 1e-15);
    let tr = Trajectory::from(s.clone());
    assert_eq!((tr.start(), tr.end(), tr.dof()), (&[0.0; 3][..], &[0.0; 3][..], 3));
    // before the first start, in the dwell, after the end: holds
    for t in [-1.0, 0.0, 0.25] {
        assert_eq!(at(&tr, t), rest(&[0.0; 3]), "t = {t}");
    }
    for t in [1.25, 1.5, 1.75 - 1e-12] {
        assert_eq!(at(&tr, t), rest(&q0), "dwell at t = {t}");
    }
    for t in [s.duration(), s.duration() + 1.0] {
        assert_eq!(at(&tr, t), rest(&[0.0; 3]), "t = {t}");
    }
    // a piece boundary without dwell: exactly the via path's end, at rest
    assert_eq!(at(&tr, starts[2]), rest(&pts[3]));
    // inside each piece: the piece at its own time
    for (k, piece) in [Trajectory::from(a), b.into(), c.into()].iter().enumerate() {
        for x in [0.1, 0.5, 0.9] {
            let local = x * piece.duration();
            assert_eq!(at(&tr, starts[k] + local).q, at(piece, (starts[k] + local) - starts[k]).q);
        }
    }
}

#[test]
fn sequence_rejects_a_discontinuous_piece() {
    let a = PointToPoint::new(Profile::Cubic, &[0.0, 0.0], &[1.0, 2.0], 1.0).unwrap();
    let mut s = Sequence::new(0.0, a.into()).unwrap();
    let off = PointToPoint::new(Profile::Cubic, &[1.0, 2.0 + 1e-9], &[0.0, 0.0], 1.0).unwrap();
    assert_eq!(
        s.push(0.1, off.into()).unwrap_err().0,
        "pieces[1]: starts at q[1] = 2.000000001, expected the previous end 2 (|Δq| ≤ 1e-12: the reference would jump)"
    );
    let close = PointToPoint::new(Profile::Cubic, &[1.0, 2.0 + 4e-16], &[0.0, 0.0], 1.0).unwrap();
    s.push(0.1, close.into()).unwrap();
    let three = PointToPoint::new(Profile::Cubic, &[0.0; 3], &[1.0; 3], 1.0).unwrap();
    assert_eq!(s.push(0.0, three.into()).unwrap_err().0, "pieces[2]: expected 2 joints (as pieces[0]), found 3");
    assert_eq!(s.pieces().len(), 2);
}

// ---- allocation and robustness ----

#[test]
fn sample_allocates_nothing() {
    let (q0, pts) = via_points();
    let via = ViaPath::new(&q0, &pts, &ViaTiming::MaxVelocity(VMAX.to_vec()), TA).unwrap();
    let mut seq = Sequence::new(0.1, PointToPoint::new(Profile::Cubic, &[0.0; 3], &q0, 1.0).unwrap().into()).unwrap();
    seq.push(0.2, via.clone().into()).unwrap();
    let mut all: Vec<Trajectory> = ptp_moves().into_iter().map(|(_, m)| m.into()).collect();
    all.push(PointToPoint::new(Profile::Step, &Q0, &Q1, 0.0).unwrap().into());
    all.push(via.into());
    all.push(seq.clone().into());
    all.push(Sequence::new(0.0, seq.into()).unwrap().into());
    let (mut q, mut qd, mut qdd) = ([0.0; 3], [0.0; 3], [0.0; 3]);
    let count = allocations(|| {
        for tr in &all {
            for k in -10..=1010 {
                tr.sample(tr.duration() * k as f64 / 1000.0, &mut q, &mut qd, &mut qdd);
            }
            tr.sample(f64::NAN, &mut q, &mut qd, &mut qdd);
        }
    });
    assert_eq!(count, 0, "sample allocated {count} times");
}

fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![prop::num::f64::ANY, -3.0..3.0f64, Just(0.0), Just(f64::NAN), Just(f64::INFINITY)]
}

proptest! {
    /// Any input, NaN, infinities, empty or mismatched vectors: the constructors return an
    /// error or a trajectory, and sampling it at any t does not panic.
    #[test]
    fn constructors_never_panic(
        q0 in prop::collection::vec(any_f64(), 0..4),
        q1 in prop::collection::vec(any_f64(), 0..4),
        lim in prop::collection::vec(any_f64(), 0..4),
        points in prop::collection::vec(prop::collection::vec(any_f64(), 0..4), 0..3),
        times in prop::collection::vec(any_f64(), 0..3),
        x in any_f64(),
        y in any_f64(),
        t in any_f64(),
    ) {
        let mut built: Vec<Trajectory> = Vec::new();
        for p in [Profile::Step, Profile::Cubic, Profile::Quintic, Profile::Lspb] {
            built.extend(PointToPoint::new(p, &q0, &q1, x).ok().map(Trajectory::from));
            built.extend(PointToPoint::with_limits(p, &q0, &q1, &lim, None).ok().map(Trajectory::from));
            built.extend(PointToPoint::with_limits(p, &q0, &q1, &lim, Some(&times)).ok().map(Trajectory::from));
        }
        built.extend(PointToPoint::lspb(&q0, &q1, x, y).ok().map(Trajectory::from));
        for timing in [ViaTiming::MaxVelocity(lim.clone()), ViaTiming::SegmentTimes(times.clone())] {
            built.extend(ViaPath::new(&q0, &points, &timing, x).ok().map(Trajectory::from));
        }
        for tr in built.clone() {
            if let Ok(mut s) = Sequence::new(y, tr) {
                for other in &built {
                    let _ = s.push(x, other.clone());
                }
                built.push(s.into());
            }
        }
        for tr in &built {
            let n = tr.dof();
            let (mut q, mut qd, mut qdd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
            for t in [t, 0.0, tr.duration(), 0.5 * tr.duration()] {
                tr.sample(t, &mut q, &mut qd, &mut qdd);
            }
            // a point-to-point move stays between its (finite) ends
            if let Trajectory::PointToPoint(m) = tr {
                prop_assert!(q.iter().all(|x| x.is_finite()), "{m:?}: q = {q:?}");
            }
        }
    }
}

// ---- the Robotics Toolbox for Python ----

fn floats(v: &serde_json::Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

fn rows(v: &serde_json::Value) -> Vec<Vec<f64>> {
    v.as_array().unwrap().iter().map(floats).collect()
}

/// `quintic(q0, qf, t)` and `trapezoidal(q0, qf, t)` (default V: t_b = T/3) of the Robotics
/// Toolbox for Python 1.5.0, per joint, against `Profile::Quintic` and `Profile::Lspb` with
/// the same T: q, q̇, q̈ to 1e-9 (relative to |Δ|, in units of T), except the trapezoid's q̈ at
/// t = 0 and T, where the toolbox gives the blend's ±a and servolab the hold's 0.
#[test]
fn ptp_agrees_with_the_robotics_toolbox() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/trajectory_rtb.json");
    let doc: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    assert!(doc["source"].as_str().unwrap().starts_with("roboticstoolbox-python 1.5.0"));
    let mut worst = [0.0f64; 2];
    let moves = doc["moves"].as_array().unwrap();
    assert_eq!(moves.len(), 4);
    for mv in moves {
        let (q0, q1, tt, times) = (floats(&mv["q0"]), floats(&mv["qf"]), mv["T"].as_f64().unwrap(), floats(&mv["t"]));
        for (k, (key, profile)) in
            [("quintic", Profile::Quintic), ("trapezoidal", Profile::Lspb)].into_iter().enumerate()
        {
            let m = PointToPoint::new(profile, &q0, &q1, tt).unwrap();
            let r = &mv[key];
            let (rq, rqd, rqdd) = (rows(&r["q"]), rows(&r["qd"]), rows(&r["qdd"]));
            if profile == Profile::Lspb {
                for (i, tb) in r["tb"].as_array().unwrap().iter().enumerate() {
                    if let Some(tb) = tb.as_f64() {
                        assert!(
                            (tb - m.blend()).abs() <= 1e-12 * tt,
                            "joint {i}: toolbox t_b {tb}, ours {}",
                            m.blend()
                        );
                    }
                }
            }
            let tr = Trajectory::from(m);
            for (j, &t) in times.iter().enumerate() {
                let s = at(&tr, t);
                let inside = j > 0 && j + 1 < times.len();
                for i in 0..q0.len() {
                    let scale = (q1[i] - q0[i]).abs().max(1e-300);
                    let mut e = ((s.q[i] - rq[j][i]).abs() / scale).max((s.qd[i] - rqd[j][i]).abs() * tt / scale);
                    if inside || profile == Profile::Quintic {
                        e = e.max((s.qdd[i] - rqdd[j][i]).abs() * tt * tt / scale);
                    }
                    if q1[i] == q0[i] {
                        // a joint at rest: exactly still in both
                        assert_eq!((s.q[i], s.qd[i], s.qdd[i]), (q0[i], 0.0, 0.0));
                        assert!(rq[j][i] == q0[i] && rqd[j][i] == 0.0 && rqdd[j][i] == 0.0);
                        continue;
                    }
                    assert!(e <= 1e-9, "{} {key}: t = {t}, joint {i}: error {e:.3e}", mv["name"]);
                    worst[k] = worst[k].max(e);
                }
            }
        }
    }
    eprintln!("vs RTB 1.5.0: max error/|Δ| of q, q̇·T, q̈·T²: quintic {:.2e}, trapezoidal {:.2e}", worst[0], worst[1]);
}
