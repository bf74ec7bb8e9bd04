//! Step-response metrics (docs/theory.md §6): rise time, settling time, overshoot, undershoot,
//! peak, with python-control's sampled rules or refined on the continuous response.

use super::grid::{ideal_tfinal_and_dt, linspace, n_points};
use super::response::{python_control_first_order, StepModel};
use super::tf::TransferFunction;

/// How the metrics are read off the response.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub enum StepRule {
    /// python-control 0.10.2's `step_info`: the response sampled on
    /// T = linspace(0, t_final, N), every time a grid time (first sample at or past a
    /// level, the sample after the last one outside the band, the sample of max |y|).
    /// The samples are the exact response, except for a first-order TF, whose samples replay
    /// python-control's own recurrence: on its default grid one sample of K/(τ s + 1) lies
    /// exactly on the 90 % level and python-control's rounding decides whether it counts
    /// (replaying it agrees about 9 times in 10; the exact response would be a coin toss).
    #[default]
    PythonControl,
    /// The same definitions on the continuous response over the same horizon: level
    /// crossings and the settling time by root refinement between samples, extrema at the
    /// zeros of ẏ (the horizon end for a monotone response, as in the sampled rule).
    /// On a grid with several samples per period of the fastest mode every time is within
    /// one grid step of [`StepRule::PythonControl`]'s; on a coarser grid (N clipped at 5000
    /// by a slow pole) this rule also sees excursions between samples.
    Exact,
}

impl StepRule {
    /// `"python-control"` or `"exact"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::PythonControl => "python-control",
            Self::Exact => "exact",
        }
    }
}

/// Options of [`step_info`]. Defaults: python-control's (2 % band, 10–90 % rise,
/// python-control's rule and grid).
#[derive(Clone, Debug, PartialEq)]
pub struct StepInfoOptions {
    /// Settling band as a fraction of |y_f| (default 0.02).
    pub settling_threshold: f64,
    /// Rise-time levels as fractions of y_f (default (0.1, 0.9)).
    pub rise_limits: (f64, f64),
    /// Sampled (python-control) or continuous metrics.
    pub rule: StepRule,
    /// Horizon [s]; `None`: python-control's default (see [`default_time_grid`]).
    pub t_final: Option<f64>,
    /// Number of grid points; `None`: python-control's rule
    /// clip(ceil(t_final/dt) + 1, 100, 5000) with its ideal dt.
    pub n_points: Option<usize>,
}

impl Default for StepInfoOptions {
    fn default() -> Self {
        StepInfoOptions {
            settling_threshold: 0.02,
            rise_limits: (0.1, 0.9),
            rule: StepRule::PythonControl,
            t_final: None,
            n_points: None,
        }
    }
}

/// Step-response characteristics of a stable SISO system (python-control's `step_info`
/// keys, docs/theory.md §6). Times in s, values in the output's unit.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct StepInfo {
    /// Time from the first reach of lo·y_f to the first reach of hi·y_f (default 10 % →
    /// 90 %) [s]; `None` if hi·y_f is not reached within the horizon.
    pub rise_time: Option<f64>,
    /// Time after which |y/y_f − 1| stays below the threshold, measured from t = 0 [s];
    /// `None`: never settles within the horizon.
    pub settling_time: Option<f64>,
    /// min(y over t ≥ the time y reached hi·y_f, y_f) (y_f alone if never reached).
    pub settling_min: f64,
    /// max(y over t ≥ the time y reached hi·y_f, y_f) (y_f alone if never reached).
    pub settling_max: f64,
    /// 100 (max sgn(y_f) y − |y_f|)/|y_f| [%], floored at 0.
    pub overshoot: f64,
    /// 100 · (−sgn(y_f) min(sgn(y_f) y))/|y_f| [%] when y goes to the side opposite y_f, else 0.
    pub undershoot: f64,
    /// max |y|.
    pub peak: f64,
    /// First time of max |y| [s] (the horizon end for a monotone response).
    pub peak_time: f64,
    /// y_f = G(0), the DC gain.
    pub steady_state: f64,
    /// The horizon used [s].
    pub t_final: f64,
    /// Grid points used.
    pub n_points: usize,
}

/// python-control 0.10.2's default (t_final [s], N) for a continuous step response:
/// T = linspace(0, t_final, N). See the module `grid` docs for the "relevant modes" rule;
/// a constant gain gives (5, 100).
pub fn default_time_grid(tf: &TransferFunction) -> (f64, usize) {
    let (t_final, dt) = ideal_tfinal_and_dt(tf);
    (t_final, n_points(t_final, dt))
}

/// Step-response metrics of `tf` (see [`StepInfo`], [`StepRule`]).
///
/// Err with the reason when the metrics are undefined: a non-finite or zero denominator,
/// an improper TF, a pole with Re ≥ 0 ("unstable: pole at …", checked on the poles as given,
/// without cancelling common factors), a zero or non-finite DC gain, or invalid options
/// (threshold not in (0, 1), limits not 0 ≤ lo < hi ≤ 1, t_final not finite > 0,
/// fewer than 2 points).
pub fn step_info(tf: &TransferFunction, opts: &StepInfoOptions) -> Result<StepInfo, String> {
    // (options, tf) => validated problem
    let thr = opts.settling_threshold;
    if !(thr > 0.0 && thr < 1.0) {
        return Err(format!("settling_threshold must be in (0, 1), got {thr}"));
    }
    let (lo, hi) = opts.rise_limits;
    if !((0.0..1.0).contains(&lo) && hi > lo && hi <= 1.0) {
        return Err(format!("rise_limits must satisfy 0 <= lo < hi <= 1, got ({lo}, {hi})"));
    }
    let model = StepModel::new(tf)?;
    if let Some(p) = tf.poles().into_iter().find(|p| p.re >= 0.0 || p.re.is_nan()) {
        return Err(format!("unstable: pole at {} {:+}j (Re >= 0); step metrics are undefined", p.re, p.im));
    }
    let yf = tf.dc_gain();
    if !yf.is_finite() || yf == 0.0 {
        return Err(format!("DC gain is {yf}; step metrics need a finite, non-zero final value"));
    }
    // (tf, options) => grid
    let (ideal_tf, ideal_dt) = ideal_tfinal_and_dt(tf);
    let t_final = match opts.t_final {
        Some(t) if t.is_finite() && t > 0.0 => t,
        Some(t) => return Err(format!("t_final must be finite and > 0, got {t}")),
        None => ideal_tf,
    };
    let n = match opts.n_points {
        Some(n) if n >= 2 => n,
        Some(n) => return Err(format!("n_points must be >= 2, got {n}")),
        None => n_points(t_final, ideal_dt),
    };
    let t = linspace(t_final, n);
    // grid => sampled (y, ẏ)
    let yd = model.eval_many(&t);
    // python-control's own rounding decides the tie of first-order lags at 90 %
    let y: Vec<f64> = python_control_first_order(tf, t_final, n).unwrap_or_else(|| yd.iter().map(|v| v.0).collect());
    let sampled = sampled_info(&t, &y, yf, thr, lo, hi);
    Ok(match opts.rule {
        StepRule::PythonControl => sampled,
        StepRule::Exact => exact_info(&model, &t, &yd, yf, thr, lo, hi, sampled),
    })
}

/// python-control's discrete rules on samples y at times t, y_f the final value.
pub(crate) fn sampled_info(t: &[f64], y: &[f64], yf: f64, thr: f64, lo: f64, hi: f64) -> StepInfo {
    let n = t.len();
    let sgn = yf.signum();
    let first_reach = |level: f64| (0..n).find(|&i| sgn * (y[i] - level * yf) >= 0.0);
    let (i_lo, i_hi) = (first_reach(lo), first_reach(hi));
    let rise_time = match (i_lo, i_hi) {
        (Some(a), Some(b)) => Some(t[b] - t[a]),
        _ => None,
    };
    let settled = match (0..n).rev().find(|&i| (y[i] / yf - 1.0).abs() >= thr) {
        Some(i) => i + 1,
        None => 0,
    };
    let settling_time = if settled < n { Some(t[settled]) } else { None };
    let tail = i_hi.map_or(&y[n..], |i| &y[i..]);
    let settling_min = tail.iter().copied().fold(yf, f64::min);
    let settling_max = tail.iter().copied().fold(yf, f64::max);
    let y_os = y.iter().map(|v| sgn * v).fold(f64::NEG_INFINITY, f64::max);
    let dy_os = y_os.abs() - yf.abs();
    let overshoot = if dy_os > 0.0 { (100.0 * dy_os / yf).abs() } else { 0.0 };
    let i_us = argmin_first(y.iter().map(|v| sgn * v));
    let y_us = y[i_us];
    let undershoot = if sgn * y_us < 0.0 { -100.0 * y_us / yf } else { 0.0 };
    let i_peak = argmax_first(y.iter().map(|v| v.abs()));
    StepInfo {
        rise_time,
        settling_time,
        settling_min,
        settling_max,
        overshoot,
        undershoot,
        peak: y[i_peak].abs(),
        peak_time: t[i_peak],
        steady_state: yf,
        t_final: t[n - 1],
        n_points: n,
    }
}

/// Index of the first maximum (numpy's argmax).
fn argmax_first(v: impl Iterator<Item = f64>) -> usize {
    let mut best = (0, f64::NEG_INFINITY);
    for (i, x) in v.enumerate() {
        if x > best.1 || (i == 0) {
            best = (i, x);
        }
    }
    best.0
}

/// Index of the first minimum (numpy's argmin).
fn argmin_first(v: impl Iterator<Item = f64>) -> usize {
    argmax_first(v.map(|x| -x))
}

/// The root of f in [a, b] with f(a), f(b) of opposite signs (or one zero): Illinois
/// regula falsi, to a few ulps of t.
fn refine_root(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64, mut fa: f64, mut fb: f64) -> f64 {
    if fa == 0.0 {
        return a;
    }
    if fb == 0.0 {
        return b;
    }
    let mut side = 0;
    for _ in 0..200 {
        if (b - a).abs() <= 4.0 * f64::EPSILON * a.abs().max(b.abs()) {
            break;
        }
        let mut c = (a * fb - b * fa) / (fb - fa);
        if !(c > a.min(b) && c < a.max(b)) {
            c = 0.5 * (a + b);
        }
        let fc = f(c);
        if fc == 0.0 {
            return c;
        }
        if (fc > 0.0) == (fb > 0.0) {
            b = c;
            fb = fc;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            fa = fc;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
    }
    if fa.abs() < fb.abs() {
        a
    } else {
        b
    }
}

/// Continuous-time refinement of the sampled metrics on the same horizon.
#[allow(clippy::too_many_arguments)]
fn exact_info(
    model: &StepModel,
    t: &[f64],
    yd: &[(f64, f64)],
    yf: f64,
    thr: f64,
    lo: f64,
    hi: f64,
    sampled: StepInfo,
) -> StepInfo {
    let n = t.len();
    let sgn = yf.signum();
    let y = |tt: f64| model.eval(tt).0;
    let dy = |tt: f64| model.eval(tt).1;
    // (samples, ẏ) => all points worth looking at: samples + interior extrema, time-ordered
    let mut pts: Vec<(f64, f64)> = Vec::with_capacity(n + 16);
    for i in 0..n {
        pts.push((t[i], yd[i].0));
        if i + 1 < n {
            let (d0, d1) = (yd[i].1, yd[i + 1].1);
            if d0 != 0.0 && d1 != 0.0 && (d0 > 0.0) != (d1 > 0.0) {
                let te = refine_root(dy, t[i], t[i + 1], d0, d1);
                if te > t[i] && te < t[i + 1] {
                    pts.push((te, y(te)));
                }
            }
        }
    }
    // first crossing of a level: the sample before the first at/past it, then refine
    let crossing = |level: f64| -> Option<f64> {
        let g = |v: f64| sgn * (v - level * yf);
        let i = (0..pts.len()).find(|&i| g(pts[i].1) >= 0.0)?;
        if i == 0 {
            return Some(pts[0].0);
        }
        let (ta, tb) = (pts[i - 1].0, pts[i].0);
        Some(refine_root(|tt| g(y(tt)), ta, tb, g(pts[i - 1].1), g(pts[i].1)))
    };
    let (t_lo, t_hi) = (crossing(lo), crossing(hi));
    let rise_time = match (t_lo, t_hi) {
        (Some(a), Some(b)) => Some(b - a),
        _ => None,
    };
    // settling: after the last point outside the band, the crossing back into it
    let e = |v: f64| (v / yf - 1.0).abs() - thr;
    let settling_time = match (0..pts.len()).rev().find(|&i| e(pts[i].1) >= 0.0) {
        None => Some(0.0),
        Some(i) if i + 1 == pts.len() => None,
        Some(i) => {
            let (ta, tb) = (pts[i].0, pts[i + 1].0);
            Some(refine_root(|tt| e(y(tt)), ta, tb, e(pts[i].1), e(pts[i + 1].1)))
        }
    };
    // extreme values over the continuous response
    let (settling_min, settling_max) = match t_hi {
        Some(th) => {
            let tail = pts.iter().filter(|p| p.0 >= th).map(|p| p.1).chain(std::iter::once(y(th)));
            tail.fold((yf, yf), |(mn, mx), v| (mn.min(v), mx.max(v)))
        }
        None => (yf, yf),
    };
    let y_os = pts.iter().map(|p| sgn * p.1).fold(f64::NEG_INFINITY, f64::max);
    let dy_os = y_os.abs() - yf.abs();
    let overshoot = if dy_os > 0.0 { (100.0 * dy_os / yf).abs() } else { 0.0 };
    let i_us = argmin_first(pts.iter().map(|p| sgn * p.1));
    let y_us = pts[i_us].1;
    let undershoot = if sgn * y_us < 0.0 { -100.0 * y_us / yf } else { 0.0 };
    let i_peak = argmax_first(pts.iter().map(|p| p.1.abs()));
    StepInfo {
        rise_time,
        settling_time,
        settling_min,
        settling_max,
        overshoot,
        undershoot,
        peak: pts[i_peak].1.abs(),
        peak_time: pts[i_peak].0,
        ..sampled
    }
}
