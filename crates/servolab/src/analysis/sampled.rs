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
