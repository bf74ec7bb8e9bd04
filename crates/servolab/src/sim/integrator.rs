//! Integrators of ẋ = f(t, x) for the simulator: semi-implicit (symplectic) Euler and classic RK4 with fixed
//! steps, and the adaptive Dormand–Prince 5(4) pair with error control, FSAL, dense output and event location.
//!
//! All of them implement [`Integrator`] and are made by [`new_integrator`], which allocates every buffer they
//! need; [`Integrator::advance`] then allocates nothing. Adding a method is one new file here plus one variant
//! of [`IntegratorKind`].
//!
//! ```
//! use servolab::sim::integrator::{new_integrator, IntegratorKind, IntegratorOptions};
//! use servolab::sim::OdeSystem;
//!
//! /// ẋ = −x, x(0) = 1: x(t) = e^(−t).
//! struct Decay;
//! impl OdeSystem for Decay {
//!     fn dim(&self) -> usize {
//!         1
//!     }
//!     fn rhs(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) {
//!         dx[0] = -x[0];
//!     }
//! }
//!
//! let opts = IntegratorOptions { dt: 0.1, ..IntegratorOptions::default() };
//! let mut integrator = new_integrator(IntegratorKind::DormandPrince45, 1, &opts);
//! let mut x = [1.0];
//! integrator.advance(&mut Decay, 0.0, &mut x, 1.0).unwrap();
//! assert!((x[0] - (-1.0f64).exp()).abs() < 1e-6);
//! assert_eq!(integrator.stats().rejected, 0);
//! ```

mod dopri5;
mod euler;
mod rk4;

pub use dopri5::DormandPrince45;
pub use euler::SemiImplicitEuler;
pub use rk4::Rk4;

use super::ode::OdeSystem;
use std::fmt;

/// The integration methods a scenario can name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum IntegratorKind {
    /// Semi-implicit (symplectic) Euler, order 1, one f evaluation per step: v ← v + h·a(t, p, v), then
    /// p ← p + h·v. Plain explicit Euler when the system has no position/velocity split.
    #[serde(alias = "euler", alias = "symplectic-euler")]
    SemiImplicitEuler,
    /// The classic fourth-order Runge–Kutta method, four f evaluations per step.
    Rk4,
    /// The adaptive Dormand–Prince 5(4) pair (DOPRI5 of Hairer, Nørsett & Wanner), with error control, FSAL,
    /// a 4th-order dense output and event location.
    #[serde(alias = "dopri5", alias = "dp45")]
    DormandPrince45,
}

impl IntegratorKind {
    /// Every method, in the order of the enum.
    pub const ALL: [IntegratorKind; 3] =
        [IntegratorKind::SemiImplicitEuler, IntegratorKind::Rk4, IntegratorKind::DormandPrince45];

    /// The name scenario files use: `semi-implicit-euler`, `rk4`, `dormand-prince45`.
    pub fn name(self) -> &'static str {
        match self {
            IntegratorKind::SemiImplicitEuler => "semi-implicit-euler",
            IntegratorKind::Rk4 => "rk4",
            IntegratorKind::DormandPrince45 => "dormand-prince45",
        }
    }

    /// The method named `s`: its [`IntegratorKind::name`] or one of the aliases `euler`,
    /// `symplectic-euler`, `dopri5`, `dp45`; ASCII case and `_` for `-` do not matter. `None` for anything else.
    pub fn parse(s: &str) -> Option<Self> {
        const NAMES: [(&str, IntegratorKind); 7] = [
            ("semi-implicit-euler", IntegratorKind::SemiImplicitEuler),
            ("euler", IntegratorKind::SemiImplicitEuler),
            ("symplectic-euler", IntegratorKind::SemiImplicitEuler),
            ("rk4", IntegratorKind::Rk4),
            ("dormand-prince45", IntegratorKind::DormandPrince45),
            ("dopri5", IntegratorKind::DormandPrince45),
            ("dp45", IntegratorKind::DormandPrince45),
        ];
        let s = s.trim();
        let same = |name: &str| {
            name.len() == s.len()
                && name.bytes().zip(s.bytes()).all(|(a, b)| {
                    let b = if b == b'_' { b'-' } else { b.to_ascii_lowercase() };
                    a == b
                })
        };
        NAMES.iter().find(|(name, _)| same(name)).map(|&(_, kind)| kind)
    }

    /// Whether the method chooses its own steps (and locates events).
    pub fn is_adaptive(self) -> bool {
        matches!(self, IntegratorKind::DormandPrince45)
    }
}

impl fmt::Display for IntegratorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Work counters of an integrator, accumulated over [`Integrator::advance`] calls until
/// [`Integrator::reset_stats`].
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct StepStats {
    /// Accepted (sub)steps, including steps cut short at an event.
    pub steps: usize,
    /// Rejected step attempts (adaptive method only).
    pub rejected: usize,
    /// Evaluations of f ([`OdeSystem::rhs`]).
    pub rhs_evals: usize,
    /// Located events (calls of [`OdeSystem::on_step`] with `Some(i)`).
    pub events: usize,
    /// Length of the last accepted step [s] (0 before the first).
    pub h_last: f64,
}

/// Why [`Integrator::advance`] stopped. On every error, x holds the last accepted (finite) state, at the time
/// the error names (the time it was called with, for argument errors).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum IntegratorError {
    /// The step from `t` produced a state (or, at `t` itself, a state or derivative) whose entry `index` is NaN
    /// or infinite: the system diverged or its f is undefined there.
    #[error("the state became non-finite (entry {index}) in the step from t = {t} s: the system diverged")]
    NonFinite {
        /// Start of the failed step [s].
        t: f64,
        /// Index of the first non-finite entry of the state (or of f).
        index: usize,
    },
    /// The adaptive method needed a step below the minimum step (`IntegratorOptions::h_min`) to meet its
    /// tolerances: a singularity (finite-time blow-up) or a system too stiff for an explicit method.
    #[error("step size {h:e} s at t = {t} s is below the minimum step (singular or too stiff system)")]
    StepTooSmall {
        /// Time of the last accepted state [s].
        t: f64,
        /// The step the error control asked for [s].
        h: f64,
    },
    /// One `advance` call would need more steps (accepted and rejected) than `IntegratorOptions::max_steps`.
    #[error("more steps than allowed (max_steps) to advance from t = {t} s")]
    TooManySteps {
        /// Time of the last accepted state [s].
        t: f64,
    },
    /// The state, the system and the integrator disagree on the state's length.
    #[error("wrong state length: expected {expected}, got {found}")]
    DimensionMismatch {
        /// Length the integrator was made for (`dim` of [`new_integrator`]).
        expected: usize,
        /// Length of x, or the system's [`OdeSystem::dim`].
        found: usize,
    },
    /// An argument or option is out of range: `span` negative or not finite, `dt` not positive and finite,
    /// tolerances negative or both zero, `positions` more than half the state.
    #[error("invalid {name}: got {value}")]
    InvalidArgument {
        /// The argument or option (`span`, `dt`, `rtol`, `atol`, `h_min`, `positions`).
        name: &'static str,
        /// The value that was given.
        value: f64,
    },
}

/// Settings shared by all methods.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IntegratorOptions {
    /// Fixed-step methods: the largest substep [s] (each `advance` takes ceil(span / dt) equal substeps).
    /// Adaptive method: the maximum step [s]. Must be positive and finite. Default 1e-3.
    pub dt: f64,
    /// Relative tolerance of the adaptive method (per entry, against max(|x₀|, |x₁|)). Default 1e-6.
    pub rtol: f64,
    /// Absolute tolerance of the adaptive method [units of x]. Default 1e-9.
    pub atol: f64,
    /// Minimum step of the adaptive method, relative to max(1, |t|): it fails with
    /// [`IntegratorError::StepTooSmall`] rather than take a step below `h_min · max(1, |t|)`. Default 1e-12.
    pub h_min: f64,
    /// Most steps (accepted and rejected) one `advance` call may take. Default 1 000 000.
    pub max_steps: usize,
}

impl Default for IntegratorOptions {
    fn default() -> Self {
        Self { dt: 1e-3, rtol: 1e-6, atol: 1e-9, h_min: 1e-12, max_steps: 1_000_000 }
    }
}

/// A method that advances the state of an [`OdeSystem`] in time.
pub trait Integrator: Send {
    /// Which method this is.
    fn kind(&self) -> IntegratorKind;

    /// Advances x (len `dim` of [`new_integrator`], equal to `sys.dim()`) from time `t` to `t + span` [s].
    ///
    /// Fixed-step methods take ceil(span / dt) equal substeps of span / ceil(span / dt), so that they land
    /// exactly on `t + span` (a span within 1e-9 relative of a whole number of `dt` takes that number). The
    /// adaptive method chooses its own steps, starting from the step its controller proposed after its last
    /// accepted step (capped by `dt`), controls the local error with the mixed norm of Hairer & Wanner, reuses
    /// the last stage (FSAL) unless [`OdeSystem::rhs_changed_on_step`] says otherwise, locates sign changes of
    /// the event functions on its dense output, and stops exactly at `t + span`.
    ///
    /// After every accepted (sub)step it calls `sys.on_step(t, x, None)`, or, for a step the adaptive method
    /// cut short at an event, `sys.on_step(t_event, x, Some(i))` once for every event function `i` that changed
    /// sign. A span of 0 does nothing. Statistics accumulate into [`Integrator::stats`].
    ///
    /// Allocation-free.
    fn advance(&mut self, sys: &mut dyn OdeSystem, t: f64, x: &mut [f64], span: f64) -> Result<(), IntegratorError>;

    /// The work counters accumulated since creation or the last [`Integrator::reset_stats`].
    fn stats(&self) -> StepStats;

    /// Clears the work counters.
    fn reset_stats(&mut self);

    /// Forgets the step-size history (the adaptive method's last step and error), as for a new simulation, and
    /// clears the counters.
    fn reset(&mut self) {
        self.reset_stats();
    }
}

/// Makes an integrator of `kind` for states of length `dim`, with all of its scratch allocated. Options are
/// checked when [`Integrator::advance`] is called (it returns [`IntegratorError::InvalidArgument`]).
pub fn new_integrator(kind: IntegratorKind, dim: usize, opts: &IntegratorOptions) -> Box<dyn Integrator> {
    match kind {
        IntegratorKind::SemiImplicitEuler => Box::new(SemiImplicitEuler::new(dim, opts)),
        IntegratorKind::Rk4 => Box::new(Rk4::new(dim, opts)),
        IntegratorKind::DormandPrince45 => Box::new(DormandPrince45::new(dim, opts)),
    }
}

/// Index of the first NaN or infinite entry of `v`.
fn first_non_finite(v: &[f64]) -> Option<usize> {
    super::first_non_finite(v)
}

/// Checks what every method needs: the lengths, a finite non-negative span, a positive finite dt, and a
/// finite initial state.
fn check_call(dim: usize, sys: &dyn OdeSystem, t: f64, x: &[f64], span: f64, dt: f64) -> Result<(), IntegratorError> {
    if x.len() != dim {
        return Err(IntegratorError::DimensionMismatch { expected: dim, found: x.len() });
    }
    if sys.dim() != dim {
        return Err(IntegratorError::DimensionMismatch { expected: dim, found: sys.dim() });
    }
    if !(span.is_finite() && span >= 0.0) {
        return Err(IntegratorError::InvalidArgument { name: "span", value: span });
    }
    if !(dt.is_finite() && dt > 0.0) {
        return Err(IntegratorError::InvalidArgument { name: "dt", value: dt });
    }
    if !t.is_finite() {
        return Err(IntegratorError::InvalidArgument { name: "t", value: t });
    }
    if let Some(index) = first_non_finite(x) {
        return Err(IntegratorError::NonFinite { t, index });
    }
    Ok(())
}

/// Number of equal substeps of at most `dt` that cover `span`: ceil(span / dt), except that a ratio within
/// 1e-9 relative of a whole number counts as that number (span = 3 · 0.001 is 3 substeps, not 4).
fn substeps(span: f64, dt: f64) -> f64 {
    let r = span / dt;
    if !(0.0..=4.0e15).contains(&r) {
        return substeps_libm(r);
    }
    // r.round() and r.ceil() without a call into libm (no SSE4.1 rounding in the default
    // target): truncation is one instruction; r + 0.5 truncated differs from r.round() only
    // where r is within an ulp of a half, and there neither is within 1e-9 of r
    let whole = (r + 0.5) as u64 as f64;
    if (r - whole).abs() <= 1e-9 * whole.max(1.0) {
        return whole.max(1.0);
    }
    let t = r as u64 as f64;
    (if t < r { t + 1.0 } else { t }).max(1.0)
}

/// [`substeps`] for a ratio r = span / dt past 4·10¹⁵ (or NaN), with libm's rounding.
fn substeps_libm(r: f64) -> f64 {
    let whole = r.round();
    if (r - whole).abs() <= 1e-9 * whole.max(1.0) {
        whole.max(1.0)
    } else {
        r.ceil().max(1.0)
    }
}

/// The substeps of the last span a fixed-step method covered, its count n and length h: the
/// simulator advances by the same control period at every sample, so [`substeps`] (a
/// division and two conversions to an integer and back, with their checks) runs once.
#[derive(Clone, Copy, Debug)]
struct Substeps {
    span: f64,
    n: usize,
    h: f64,
}

impl Default for Substeps {
    fn default() -> Self {
        // a NaN span equals no span
        Self { span: f64::NAN, n: 0, h: 0.0 }
    }
}

impl Substeps {
    /// (n, h) for `span` > 0 with the method's options (whose `dt` and `max_steps` do not
    /// change); [`IntegratorError::TooManySteps`] (at `t0`) past `max_steps`.
    #[inline]
    fn of(&mut self, span: f64, opts: &IntegratorOptions, t0: f64) -> Result<(usize, f64), IntegratorError> {
        if span != self.span {
            let n = substeps(span, opts.dt);
            if n > opts.max_steps as f64 {
                return Err(IntegratorError::TooManySteps { t: t0 });
            }
            let n = n as usize;
            *self = Self { span, n, h: span / n as f64 };
        }
        Ok((self.n, self.h))
    }
}

/// The loop of the fixed-step methods: `step(sys, t, h, x, x_new)` writes the state after one substep of
/// length h from (t, x) into `x_new` and returns the sum of its entries times 0 (0 exactly when every entry
/// is finite, as [`first_non_finite`] tests it: the check in the same pass); the loop checks it, copies the
/// state into x and calls `on_step`.
#[allow(clippy::too_many_arguments)]
fn advance_fixed(
    opts: &IntegratorOptions,
    last: &mut Substeps,
    stats: &mut StepStats,
    evals_per_step: usize,
    sys: &mut dyn OdeSystem,
    t0: f64,
    x: &mut [f64],
    span: f64,
    x_new: &mut [f64],
    mut step: impl FnMut(&mut dyn OdeSystem, f64, f64, &[f64], &mut [f64]) -> f64,
) -> Result<(), IntegratorError> {
    if span == 0.0 {
        return Ok(());
    }
    let (n, h) = last.of(span, opts, t0)?;
    let t_end = t0 + span;
    let mut t = t0;
    for k in 1..=n {
        let zero = step(sys, t, h, x, x_new);
        stats.rhs_evals += evals_per_step;
        if zero != 0.0 {
            let index = first_non_finite(x_new).unwrap_or(0);
            return Err(IntegratorError::NonFinite { t, index });
        }
        x.copy_from_slice(x_new);
        t = if k == n { t_end } else { t0 + k as f64 * h };
        stats.steps += 1;
        stats.h_last = h;
        sys.on_step(t, x, None);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The substep count without libm's rounding is the one with it: at whole ratios and
    /// within 1e-9 of them, at halves and an ulp either side, at random ratios, past 4·10¹⁵.
    #[test]
    fn substeps_without_libm_are_the_libm_ones() {
        let mut rs = vec![0.0, 1e-300, 0.3, 0.5, 1.0, 4.0e15, 5.0e15, 1e300];
        for k in 0..2000u32 {
            let w = f64::from(k);
            for r in [w, w + 0.5, w + 1e-9 * w.max(1.0), w - 1e-9 * w.max(1.0), w + 2e-9 * w.max(1.0), w - 3e-9 * w] {
                rs.extend([r, r.next_up(), r.next_down()]);
            }
        }
        let mut rng = crate::rng::SplitMix64::new(5);
        rs.extend((0..20_000).map(|_| 10f64.powf(rng.range(-6.0, 15.0))));
        for r in rs.into_iter().filter(|r| *r >= 0.0) {
            // span / dt with dt = 1 is r itself
            assert_eq!(substeps(r, 1.0).to_bits(), substeps_libm(r).to_bits(), "r = {r:e}");
        }
    }
}
