//! Step metrics of a sampled response (python-control's `step_info` rules for data,
//! docs/theory.md §6), for simulated traces.

use super::step::sampled_info;

/// A sampled step response: output `y` at `time`, the step applied at `t0` from the value
/// `start`.
#[derive(Clone, Copy, Debug)]
pub struct SampledStep<'a> {
    /// Sample times [s].
    pub time: &'a [f64],
    /// Output samples.
    pub y: &'a [f64],
    /// Output before the step.
    pub start: f64,
    /// Time of the step [s].
    pub t0: f64,
}

/// Metrics of a sampled step (times measured from the step).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct StepMetrics {
    /// 10–90 % rise time [s] (None: the upper level was never reached).
    pub rise_time: Option<f64>,
    /// Settling time [s] (None: still outside the band at the last sample).
    pub settling_time: Option<f64>,
    /// Overshoot [%] relative to the final value (the last sample), floored at 0.
    pub overshoot: f64,
    /// Peak |y − start| and its time from the step.
    pub peak: f64,
    /// Time of the peak from the step [s].
    pub peak_time: f64,
    /// Final value (last sample, relative to start).
    pub final_value: f64,
}

/// python-control's rules on the samples at or after the step, the final value being the last
/// sample (its rule for data): rise from the first sample at `rise.0` of the final value to the
/// first at `rise.1`; settling at the sample after the last one outside ±`threshold` of the
/// final value — `None` ("never settles") when that is in the last tenth of the run, which
/// python-control's rule would report as settled at the end; overshoot from the largest sample. `None` if there is no sample after the step
/// or the response does not move.
pub fn step_metrics(s: &SampledStep, threshold: f64, rise: (f64, f64)) -> Option<StepMetrics> {
    let first = s.time.iter().position(|&t| t >= s.t0 - 1e-12)?;
    // times from the step, values from the start: python-control's rules on what is left
    let t: Vec<f64> = s.time[first..].iter().map(|t| t - s.t0).collect();
    let y: Vec<f64> = s.y[first..].iter().map(|v| v - s.start).collect();
    let yf = *y.last()?;
    if yf == 0.0 || !yf.is_finite() {
        return None;
    }
    let info = sampled_info(&t, &y, yf, threshold, rise.0, rise.1);
    // never outside the band: settled from the step; still outside in the last tenth of the
    // run: not settled (with the last sample as the final value, a sustained oscillation would
    // otherwise "settle" at the end)
    let horizon = t[t.len() - 1];
    let settling_time = match info.settling_time {
        Some(ts) if ts == t[0] => Some(0.0),
        Some(ts) if ts <= 0.9 * horizon => Some(ts),
        _ => None,
    };
    Some(StepMetrics {
        rise_time: info.rise_time,
        settling_time,
        overshoot: info.overshoot,
        peak: info.peak,
        peak_time: info.peak_time,
        final_value: yf,
    })
}

/// How a simulated joint ended up (`summary.json`'s `status`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum JointStatus {
    /// At rest: over the last tenth of each judged segment the position stays within the
    /// settling band of where it ends, and it does not oscillate.
    Settled,
    /// Still moving (or creeping) more than the band at the end of a segment.
    NotSettled,
    /// A sustained oscillation or limit cycle: see [`judge`].
    Oscillating,
    /// The run stopped early (diverged, the arm fell): nothing is measured.
    Failed,
}

impl JointStatus {
    /// `"settled"`, `"not-settled"`, `"oscillating"` or `"failed"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Settled => "settled",
            Self::NotSettled => "not-settled",
            Self::Oscillating => "oscillating",
            Self::Failed => "failed",
        }
    }

    /// The worse of two: failed > oscillating > not-settled > settled.
    pub fn worst(self, other: Self) -> Self {
        let rank = |s: Self| match s {
            Self::Settled => 0,
            Self::NotSettled => 1,
            Self::Oscillating => 2,
            Self::Failed => 3,
        };
        if rank(other) > rank(self) {
            other
        } else {
            self
        }
    }
}

crate::named::named_by_as_str!(JointStatus);

/// The share of a segment, at its end, that the oscillation test looks at.
pub const OSCILLATION_TAIL: f64 = 0.4;
/// The oscillation test's "not decaying": the second half of the tail keeps at least this
/// share of the first half's amplitude.
pub const OSCILLATION_KEEP: f64 = 0.8;
/// The share of a segment, at its end, that must be at rest for [`JointStatus::Settled`].
pub const REST_TAIL: f64 = 0.1;

/// Judges the samples `y` at `time` (one segment of a run) against a settling band of
/// ±`band` around where they end:
///
/// - [`JointStatus::Oscillating`] when, over the segment's last [`OSCILLATION_TAIL`] (40 %),
///   y swings about its mean at least twice each way (four crossings of ±¼ of its swing, so
///   noise does not count), the swing of the tail's second half exceeds the band, and it
///   keeps at least [`OSCILLATION_KEEP`] (80 %) of the first half's: a limit cycle or a
///   growing or barely decaying oscillation;
/// - [`JointStatus::Settled`] when over the last [`REST_TAIL`] (10 %) y stays within ±`band`
///   of its last sample (at rest; a joint held by static friction slightly off target is
///   at rest);
/// - [`JointStatus::NotSettled`] otherwise (or fewer than 4 samples).
pub fn judge(time: &[f64], y: &[f64], band: f64) -> JointStatus {
    let n = time.len().min(y.len());
    if n < 4 || !y[..n].iter().all(|v| v.is_finite()) {
        return JointStatus::NotSettled;
    }
    let (t0, t1) = (time[0], time[n - 1]);
    let from = |share: f64| time[..n].iter().position(|&t| t >= t1 - share * (t1 - t0)).unwrap_or(n - 1);
    let tail = &y[from(OSCILLATION_TAIL)..n];
    if tail.len() >= 8 {
        let mean = tail.iter().sum::<f64>() / tail.len() as f64;
        let half = tail.len() / 2;
        let swing = |s: &[f64]| s.iter().fold(0.0f64, |m, v| m.max((v - mean).abs()));
        let (a, b) = (swing(&tail[..half]), swing(&tail[half..]));
        let h = 0.25 * a.max(b);
        let mut crossings = 0;
        let mut side = 0i8;
        for v in tail {
            let now = if v - mean > h {
                1
            } else if v - mean < -h {
                -1
            } else {
                0
            };
            if now != 0 && now != side {
                if side != 0 {
                    crossings += 1;
                }
                side = now;
            }
        }
        if crossings >= 4 && b > band && b >= OSCILLATION_KEEP * a {
            return JointStatus::Oscillating;
        }
    }
    let last = y[n - 1];
    if y[from(REST_TAIL)..n].iter().all(|v| (v - last).abs() <= band) {
        JointStatus::Settled
    } else {
        JointStatus::NotSettled
    }
}

/// A commanded step seen in a sampled response: y at `time`, the command from `start` to
/// `target` at `t0`, measured over the window `t0 ≤ t < t1` (`t1` the start of a scheduled
/// disturbance, or past the last sample).
#[derive(Clone, Copy, Debug)]
pub struct CommandedStep<'a> {
    /// Sample times [s].
    pub time: &'a [f64],
    /// Output samples.
    pub y: &'a [f64],
    /// The command before the step.
    pub start: f64,
    /// The command after it (≠ `start`).
    pub target: f64,
    /// Time of the step [s].
    pub t0: f64,
    /// End of the window [s] (exclusive).
    pub t1: f64,
}

/// The step's metrics measured against the commanded step Δ = target − start.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CommandedMetrics {
    /// The window judged by [`judge`] with the band ±threshold·|Δ|.
    pub status: JointStatus,
    /// Overshoot past the target [%] of |Δ|, floored at 0.
    pub overshoot: f64,
    /// Time from the first crossing of start + lo·Δ to the first of start + hi·Δ [s]
    /// (crossings interpolated between samples; `None`: hi·Δ never reached).
    pub rise_time: Option<f64>,
    /// Time from the step after which y stays within ±threshold·|Δ| of where the window
    /// ends [s]: `None` unless the window is [`JointStatus::Settled`].
    pub settling_time: Option<f64>,
    /// Largest |y − start| in the window and its time from the step [s].
    pub peak: f64,
    /// Time of the peak from the step [s].
    pub peak_time: f64,
}

/// Overshoot, rise and settling of a commanded step over its window, against the command
/// (from `start` to `target`), not against the last sample: a load switched on later, a
/// limit cycle or a fall does not move the "final value". The settling band is
/// ±`threshold`·|Δ|, the rise levels `rise` fractions of Δ. `None` when Δ = 0 or no sample
/// lies in the window.
pub fn commanded_step(s: &CommandedStep, threshold: f64, rise: (f64, f64)) -> Option<CommandedMetrics> {
    let delta = s.target - s.start;
    if delta == 0.0 || !delta.is_finite() {
        return None;
    }
    let first = s.time.iter().position(|&t| t >= s.t0 - 1e-12)?;
    let end = s.time.iter().position(|&t| t >= s.t1).unwrap_or(s.time.len()).min(s.y.len());
    if end <= first + 1 {
        return None;
    }
    let (t, y) = (&s.time[first..end], &s.y[first..end]);
    let sgn = delta.signum();
    let band = threshold * delta.abs();
    // progress along the step: 0 at the start, 1 at the target
    let p: Vec<f64> = y.iter().map(|v| (v - s.start) / delta).collect();
    let cross = |level: f64| {
        (0..p.len()).find(|&i| p[i] >= level).map(|i| {
            if i == 0 || p[i] == p[i - 1] {
                t[i]
            } else {
                t[i - 1] + (level - p[i - 1]) / (p[i] - p[i - 1]) * (t[i] - t[i - 1])
            }
        })
    };
    let rise_time = match (cross(rise.0), cross(rise.1)) {
        (Some(a), Some(b)) => Some(b - a),
        _ => None,
    };
    let beyond = y.iter().map(|v| sgn * (v - s.target)).fold(0.0f64, f64::max);
    let i_peak = (0..y.len()).fold(0, |b, i| if (y[i] - s.start).abs() > (y[b] - s.start).abs() { i } else { b });
    let status = judge(t, y, band);
    let settling_time = match status {
        JointStatus::Settled => {
            let rest = y[y.len() - 1];
            Some(match (0..y.len()).rev().find(|&i| (y[i] - rest).abs() > band) {
                Some(i) => t[(i + 1).min(y.len() - 1)] - s.t0,
                None => 0.0,
            })
        }
        _ => None,
    };
    Some(CommandedMetrics {
        status,
        overshoot: 100.0 * beyond / delta.abs(),
        rise_time,
        settling_time,
        peak: (y[i_peak] - s.start).abs(),
        peak_time: t[i_peak] - s.t0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sine_oscillates_a_decaying_one_settles() {
        let t: Vec<f64> = (0..2001).map(|i| i as f64 * 1e-3).collect();
        // a limit cycle: 5 Hz, amplitude 0.01 about 1
        let cycle: Vec<f64> = t.iter().map(|t| 1.0 + 0.01 * (31.4 * t).sin()).collect();
        assert_eq!(judge(&t, &cycle, 1e-3), JointStatus::Oscillating);
        // inside the band it is at rest
        assert_eq!(judge(&t, &cycle, 0.05), JointStatus::Settled);
        // e^{−5t}: the second half of the tail keeps e^{−2} of the first: decaying
        let decay: Vec<f64> = t.iter().map(|t| 1.0 + 0.01 * (-5.0 * t).exp() * (31.4 * t).sin()).collect();
        assert_ne!(judge(&t, &decay, 1e-4), JointStatus::Oscillating);
        // a constant offset is at rest
        assert_eq!(judge(&t, &vec![0.3; t.len()], 1e-6), JointStatus::Settled);
        // a ramp is not
        assert_eq!(judge(&t, &t, 1e-3), JointStatus::NotSettled);
    }
}
