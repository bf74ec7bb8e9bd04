//! `[simulation]`: duration, step, integrator and tolerances, controller and record rates —
//! and the limits on the work they ask for.

use super::check::{positive, Ctx};
use super::defaults::DEFAULTS;
use super::raw::NumOrStr;
use super::{raw, IntegratorKind, SimulationSettings};
use crate::error::InputError;
use toml::Spanned;

/// `[simulation]` for a model of `n` joints.
pub(super) fn simulation(
    cx: &Ctx,
    raw: Option<&raw::RawSimulation>,
    n: usize,
) -> Result<SimulationSettings, InputError> {
    let Some(s) = raw else {
        return Err(InputError::new(
            "simulation.duration",
            "expected a [simulation] table with duration = … [s] > 0, found none",
        )
        .at_line(1));
    };
    let Some(duration) = &s.duration else {
        return Err(cx.at_table(
            "simulation.duration",
            "expected duration = … [s] > 0 in [simulation], found none",
            "simulation",
        ));
    };
    let duration_span = duration.span();
    let duration = positive(cx, "simulation.duration", " [s]", duration)?;
    let dt = match &s.dt {
        Some(v) => {
            let dt = positive(cx, "simulation.dt", " [s]", v)?;
            if dt > duration {
                return Err(cx.at("simulation.dt", format!("expected dt ≤ duration = {duration} s, found {dt} s"), v));
            }
            dt
        }
        None => DEFAULTS.dt.min(duration),
    };
    let integrator = match &s.integrator {
        Some(v) => IntegratorKind::parse(v.get_ref()).ok_or_else(|| {
            cx.at(
                "simulation.integrator",
                format!(
                    "expected one of \"semi-implicit-euler\", \"rk4\", \"dormand-prince45\" (aliases \"euler\", \
                     \"dopri5\", \"dp45\"), found \"{}\"",
                    v.get_ref()
                ),
                v,
            )
        })?,
        None => DEFAULTS.integrator,
    };
    let tol = |key: &str, v: &Option<Spanned<f64>>, default: f64| -> Result<f64, InputError> {
        match v {
            None => Ok(default),
            Some(v) if !integrator.is_adaptive() => Err(cx.at(
                &format!("simulation.{key}"),
                format!(
                    "{key} applies to the adaptive integrator (\"dormand-prince45\") only, found integrator \"{}\"",
                    integrator.name()
                ),
                v,
            )),
            Some(v) => positive(cx, &format!("simulation.{key}"), "", v),
        }
    };
    let rtol = tol("rtol", &s.rtol, DEFAULTS.rtol)?;
    let atol = tol("atol", &s.atol, DEFAULTS.atol)?;
    let control_period = match &s.control_rate {
        None => Some(1.0 / DEFAULTS.control_rate),
        Some(v) => match v.get_ref() {
            NumOrStr::Str(s) if s == "continuous" => None,
            NumOrStr::Num(hz) if hz.is_finite() && *hz > 0.0 => Some(1.0 / hz),
            other => {
                let found = match other {
                    NumOrStr::Num(x) => format!("{x}"),
                    NumOrStr::Str(s) => format!("\"{s}\""),
                };
                return Err(cx.at(
                    "simulation.control_rate",
                    format!("expected a rate [Hz] > 0 or \"continuous\", found {found}"),
                    v,
                ));
            }
        },
    };
    let record_period = match &s.record_rate {
        Some(v) => 1.0 / positive(cx, "simulation.record_rate", " [Hz]", v)?,
        None => control_period.unwrap_or(1.0 / DEFAULTS.control_rate),
    };
    // a run that could never finish, or whose trace would not fit in memory, is refused here,
    // by the check every run passes, at the line of the key it names
    let settings = SimulationSettings { duration, dt, integrator, rtol, atol, control_period, record_period };
    settings.check().and_then(|()| settings.check_work(n)).map_err(|e| {
        let span = |v: &Option<Spanned<f64>>| v.as_ref().map_or(duration_span.clone(), |v| v.span());
        let at = match e.item.as_str() {
            "simulation.control_rate" => s.control_rate.as_ref().map_or(duration_span.clone(), |v| v.span()),
            "simulation.dt" if s.dt.is_none() => {
                return cx.src.err_at(
                    "simulation.control_rate",
                    e.message.clone(),
                    s.control_rate.as_ref().map_or(duration_span.clone(), |v| v.span()),
                )
            }
            "simulation.dt" => span(&s.dt),
            "simulation.record_rate" => span(&s.record_rate),
            _ => duration_span.clone(),
        };
        cx.src.err_at(&e.item, e.message, at)
    })?;
    Ok(settings)
}
