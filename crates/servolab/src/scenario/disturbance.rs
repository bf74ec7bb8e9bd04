//! `[disturbance]`: a constant and sinusoidal load torque at each joint from a start time.

use super::check::{non_negative, per_joint, positive, Ctx};
use super::defaults::DEFAULTS;
use super::{raw, DisturbanceSettings};
use crate::error::InputError;

pub(super) fn disturbance(
    cx: &Ctx,
    raw: Option<&raw::RawDisturbance>,
    n: usize,
) -> Result<DisturbanceSettings, InputError> {
    let Some(d) = raw else { return Ok(DisturbanceSettings::zero(n)) };
    let torque = match &d.torque {
        Some(v) => per_joint(cx, "disturbance.torque", v, n)?,
        None => vec![DEFAULTS.disturbance; n],
    };
    let start = match &d.start {
        Some(v) => non_negative(cx, "disturbance.start", " [s]", v)?,
        None => DEFAULTS.disturbance_start,
    };
    let sine_amplitude = match &d.sine_amplitude {
        Some(v) => per_joint(cx, "disturbance.sine_amplitude", v, n)?,
        None => vec![DEFAULTS.disturbance; n],
    };
    let sine_frequency = match &d.sine_frequency {
        Some(v) => positive(cx, "disturbance.sine_frequency", " [Hz]", v)?,
        None if sine_amplitude.iter().any(|&a| a != 0.0) => {
            let v = d.sine_amplitude.as_ref().map_or(1, |v| cx.src.line_of(v.span().start));
            return Err(InputError::new(
                "disturbance.sine_frequency",
                "expected sine_frequency = … [Hz] > 0 with a non-zero sine_amplitude, found none",
            )
            .at_line(v));
        }
        None => 0.0,
    };
    Ok(DisturbanceSettings { torque, start, sine_amplitude, sine_frequency })
}
