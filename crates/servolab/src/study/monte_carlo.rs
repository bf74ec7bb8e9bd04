//! Monte-Carlo robustness studies: N variants of one scenario, each numeric key drawn from a
//! distribution, run like a sweep's variants, and the spread of what they gave.
//!
//! [`draw`] turns `(key, distribution)` pairs into ordinary [`sweep::Variant`]s, so they run
//! through [`sweep::run_sweep`] and its relatives unchanged and the report builders of a
//! sweep present them; [`spread`] reduces the finished variants to per-metric statistics
//! (mean, sd, min, max, p5, p50, p95) and counts by status.
//!
//! Reproducible: variant `i`'s value of parameter `p` comes from its own SplitMix64 stream,
//! seeded from `(seed, i, p)` alone ([`stream`]), and the normal draws use only `+ − × ÷`,
//! `sqrt` (all correctly rounded by IEEE 754) and a logarithm made of them ([`ln`]) — no
//! platform `libm` call. So the same seed gives the same variants bit for bit on every
//! platform, and any subset of the variants can be drawn alone ([`draw_one`]), by a
//! distributed engine for instance.
//!
//! A front end: [`check_params_in`] (or [`resolve_params_in`] from `--param`/`--dist`) checks
//! the keys against the scenario, [`draw`] makes the variants, [`sweep::run_sweep`] (or
//! `run_sweep_cancellable`) runs them, [`spread`] and
//! [`report::monte_carlo`](crate::report::monte_carlo) present them.
//!
//! ```
//! use servolab::study::monte_carlo::{draw, Distribution};
//!
//! let params = vec![
//!     ("controller.kd".to_string(), Distribution::parse("normal:0.2,0.02").unwrap()),
//!     ("payload.mass".to_string(), Distribution::uniform(0.0, 2.0).unwrap()),
//! ];
//! let variants = draw(&params, 100, 1).unwrap();
//! assert_eq!(variants.len(), 100);
//! assert!(variants.iter().all(|v| (0.0..2.0).contains(&v.params[1].1)));
//! assert_eq!(variants, draw(&params, 100, 1).unwrap()); // same seed, same variants
//! assert!(variants[0].label.starts_with("#1: controller.kd = "));
//! ```

use super::sweep::{self, Variant, VariantResult};
use super::JointSummary;
use crate::analysis::sampled::JointStatus;
use crate::error::InputError;
use crate::format::format_sig;
use crate::rng::SplitMix64;
use crate::scenario::{key_kind, NumericKind};
use std::path::Path;

/// Most samples a study may draw: every variant's results are kept in memory, as a sweep's.
pub const MAX_SAMPLES: usize = sweep::MAX_VARIANTS;

/// The distribution one key is drawn from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Distribution {
    /// Gaussian with mean `mean` and standard deviation `sd` (in the key's unit).
    Normal {
        /// Mean μ.
        mean: f64,
        /// Standard deviation σ ≥ 0 (0: always μ).
        sd: f64,
    },
    /// Uniform on [lo, hi) (lo = hi: always lo).
    Uniform {
        /// Lower end (included).
        lo: f64,
        /// Upper end.
        hi: f64,
    },
}

/// The forms [`Distribution::parse`] takes, for messages.
pub const SPEC_FORMS: &str = "normal:MEAN,SD or uniform:LO,HI";

impl Distribution {
    /// N(mean, sd²). Errors (item `mean` or `sd`): a number that is not finite, `sd < 0`.
    pub fn normal(mean: f64, sd: f64) -> Result<Self, InputError> {
        finite("mean", mean)?;
        finite("sd", sd)?;
        if sd < 0.0 {
            return Err(InputError::new("sd", format!("expected a standard deviation ≥ 0, found {sd}")));
        }
        Ok(Self::Normal { mean, sd })
    }

    /// U[lo, hi). Errors (item `lo` or `hi`): a number that is not finite, `lo > hi`.
    pub fn uniform(lo: f64, hi: f64) -> Result<Self, InputError> {
        finite("lo", lo)?;
        finite("hi", hi)?;
        if lo > hi {
            return Err(InputError::new("hi", format!("expected lo ≤ hi, found lo = {lo} > hi = {hi}")));
        }
        if !(hi - lo).is_finite() {
            return Err(InputError::new("hi", format!("expected a range hi − lo that is finite, found {lo} … {hi}")));
        }
        Ok(Self::Uniform { lo, hi })
    }

    /// The distribution `kind` (`"normal"`: [`normal`](Self::normal)`(a, b)`; `"uniform"`:
    /// [`uniform`](Self::uniform)`(a, b)`), for a front end that gets the three apart (a
    /// Python tuple `("normal", mean, sd)`). Errors: an unknown kind (item `kind`), or those
    /// of the constructor.
    pub fn new(kind: &str, a: f64, b: f64) -> Result<Self, InputError> {
        match kind {
            "normal" => Self::normal(a, b),
            "uniform" => Self::uniform(a, b),
            _ => Err(InputError::new("kind", format!("expected 'normal' or 'uniform', found '{kind}'"))),
        }
    }

    /// Parses `normal:MEAN,SD` or `uniform:LO,HI` (`"normal:40,4"`, `"uniform:0,2.5"`; spaces
    /// around the numbers allowed). Errors (item `--dist`) say the expected form and what
    /// came, or which number is wrong.
    pub fn parse(spec: &str) -> Result<Self, InputError> {
        let err = |m: String| InputError::new("--dist", m);
        let Some((kind, rest)) = spec.trim().split_once(':') else {
            return Err(err(format!("expected {SPEC_FORMS}, found '{spec}'")));
        };
        let kind = kind.trim();
        let (a_name, b_name) = match kind {
            "normal" => ("MEAN", "SD"),
            "uniform" => ("LO", "HI"),
            _ => return Err(err(format!("expected {SPEC_FORMS}, found '{spec}' (unknown distribution '{kind}')"))),
        };
        let numbers: Vec<&str> = rest.split(',').map(str::trim).collect();
        if numbers.len() != 2 {
            return Err(err(format!(
                "expected {kind}:{a_name},{b_name} (two numbers), found '{spec}' ({} number{})",
                numbers.len(),
                if numbers.len() == 1 { "" } else { "s" }
            )));
        }
        let num = |s: &str, name: &str| match s.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(err(format!("expected a finite number for {name} in '{spec}', found '{s}'"))),
        };
        let (a, b) = (num(numbers[0], a_name)?, num(numbers[1], b_name)?);
        Self::new(kind, a, b).map_err(|e| err(format!("{} in '{spec}'", e.message)))
    }

    /// One draw from `rng`. Normal: Marsaglia's polar method (Marsaglia & Bray, SIAM Review 6,
    /// 1964; Knuth, TAOCP vol. 2, §3.4.1 C, Algorithm P) on [`SplitMix64::uniform`], one of
    /// the pair kept; uniform: lo + (hi − lo) U. Deterministic and platform-independent (see
    /// the module's doc).
    pub fn sample(&self, rng: &mut SplitMix64) -> f64 {
        match *self {
            Self::Normal { mean, sd } => mean + sd * standard_normal(rng),
            Self::Uniform { lo, hi } => lo + (hi - lo) * rng.uniform(),
        }
    }

    /// The distribution's mean: μ, or (lo + hi)/2.
    pub fn mean(&self) -> f64 {
        match *self {
            Self::Normal { mean, .. } => mean,
            Self::Uniform { lo, hi } => 0.5 * (lo + hi),
        }
    }

    /// The distribution's standard deviation: σ, or (hi − lo)/√12.
    pub fn sd(&self) -> f64 {
        match *self {
            Self::Normal { sd, .. } => sd,
            Self::Uniform { lo, hi } => (hi - lo) / 12f64.sqrt(),
        }
    }

    /// `normal` or `uniform`.
    pub fn kind(&self) -> &'static str {
        match self {
            Self::Normal { .. } => "normal",
            Self::Uniform { .. } => "uniform",
        }
    }

    /// The spec [`parse`](Self::parse) reads back: `normal:40,4`, `uniform:0,2.5`.
    pub fn spec(&self) -> String {
        match *self {
            Self::Normal { mean, sd } => format!("normal:{mean},{sd}"),
            Self::Uniform { lo, hi } => format!("uniform:{lo},{hi}"),
        }
    }

    /// For a reader: `N(40, 4²)`, `U[0, 2.5)`.
    pub fn text(&self) -> String {
        match *self {
            Self::Normal { mean, sd } => format!("N({}, {}\u{b2})", format_sig(mean, 6), format_sig(sd, 6)),
            Self::Uniform { lo, hi } => format!("U[{}, {})", format_sig(lo, 6), format_sig(hi, 6)),
        }
    }

    /// Values the key takes that stand for the distribution in a check of the scenario's
    /// layout: the mean, or both ends.
    fn support(&self) -> Vec<f64> {
        match *self {
            Self::Normal { mean, .. } => vec![mean],
            Self::Uniform { lo, hi } => vec![lo, hi],
        }
    }
}

fn finite(item: &str, v: f64) -> Result<(), InputError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(InputError::new(item, format!("expected a finite number, found {v}")))
    }
}

/// A standard normal draw by the polar method: (u, v) uniform in the unit disc (rejection
/// from the square, acceptance π/4), z = u √(−2 ln s / s), s = u² + v².
fn standard_normal(rng: &mut SplitMix64) -> f64 {
    loop {
        let u = 2.0 * rng.uniform() - 1.0;
        let v = 2.0 * rng.uniform() - 1.0;
        let s = u * u + v * v;
        if s > 0.0 && s < 1.0 {
            return u * (-2.0 * ln(s) / s).sqrt();
        }
    }
}

/// ln x for a normal (not subnormal) finite x > 0, from `+ − × ÷` alone, so the same on
/// every platform: x = m 2^e with m in [√½, √2), ln m = 2 atanh t = 2 Σ t^(2k+1)/(2k+1),
/// t = (m − 1)/(m + 1), |t| ≤ 0.172 (the series to t²⁷, whose next term is below 1e-21),
/// plus e ln 2. Within a few ulp of the correctly rounded value.
pub fn ln(x: f64) -> f64 {
    debug_assert!(x.is_normal() && x > 0.0, "ln of {x}");
    let bits = x.to_bits();
    let mut e = ((bits >> 52) & 0x7ff) as i64 - 1023;
    let mut m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000); // [1, 2)
    if m > std::f64::consts::SQRT_2 {
        m *= 0.5;
        e += 1;
    }
    let t = (m - 1.0) / (m + 1.0);
    let t2 = t * t;
    // Horner from the smallest term: t (1 + t²/3 + t⁴/5 + … + t²⁶/27)
    let mut sum = 0.0;
    for k in (1..=13).rev() {
        sum = (sum + 1.0 / (2 * k + 1) as f64) * t2;
    }
    2.0 * t * (1.0 + sum) + e as f64 * std::f64::consts::LN_2
}

/// The generator of variant `i`'s parameter `p` for `seed`: SplitMix64 seeded by hashing
/// `seed`, then `i`, then `p` in turn (each a SplitMix64 output of the previous hash XOR the
/// index). Depends on these three numbers only.
pub fn stream(seed: u64, i: usize, p: usize) -> SplitMix64 {
    let a = SplitMix64::new(seed).next_u64();
    let b = SplitMix64::new(a ^ i as u64).next_u64();
    let c = SplitMix64::new(b ^ p as u64).next_u64();
    SplitMix64::new(c)
}

/// Variant `i` (0-based) of the study: parameter `p`'s value drawn from `stream(seed, i, p)`;
/// labelled `#i+1: key = value, …` (values to 4 significant digits). Not checked: see
/// [`draw`].
pub fn draw_one(params: &[(String, Distribution)], i: usize, seed: u64) -> Variant {
    let values: Vec<(String, f64)> =
        params.iter().enumerate().map(|(p, (k, d))| (k.clone(), d.sample(&mut stream(seed, i, p)))).collect();
    let label = format!(
        "#{}: {}",
        i + 1,
        values.iter().map(|(k, v)| format!("{k} = {}", format_sig(*v, 4))).collect::<Vec<_>>().join(", ")
    );
    Variant { params: values, label }
}

/// `n` variants (in order 0 … n−1, variant `i` being [`draw_one`]`(params, i, seed)`), after
/// checking the request: `n` in 1 … [`MAX_SAMPLES`] (item `--samples`); at least one
/// parameter (item `--param`); each key a numeric scenario key taking real values (`KEY`,
/// `KEY[N]`, `drives.FIELD[N]`; the integer keys cannot be drawn) given once (item: the key,
/// with the sweep's messages); every drawn value finite. Whether a key fits the scenario's
/// layout and joints is [`check_params_in`]'s to say; whether a drawn value makes a valid
/// scenario is each variant's own outcome.
pub fn draw(params: &[(String, Distribution)], n: usize, seed: u64) -> Result<Vec<Variant>, InputError> {
    check_request(params, n)?;
    let variants: Vec<Variant> = (0..n).map(|i| draw_one(params, i, seed)).collect();
    for v in &variants {
        if let Some((k, x)) = v.params.iter().find(|(_, x)| !x.is_finite()) {
            return Err(InputError::new(
                k.as_str(),
                format!("drew {x} in variant {}: the distribution is too wide to draw from", &v.label),
            ));
        }
    }
    Ok(variants)
}

/// Whether a study of `n` samples of `base`, `kept_traces` of them with their whole trace, may
/// run: `n` in 1 … [`MAX_SAMPLES`] and its results within a sweep's 2 GiB
/// ([`sweep::check_sweep_bytes`]). Every front end that runs a study (`servolab montecarlo`,
/// Python's `servolab.monte_carlo`) calls it before drawing, so none runs what another refuses.
///
/// Errors (item `--samples`): the count or the estimate and the bound.
pub fn check_samples(base: &crate::sim::Setup, n: usize, kept_traces: usize) -> Result<(), InputError> {
    if n == 0 || n > MAX_SAMPLES {
        return Err(InputError::new("--samples", format!("expected a sample count 1 … {MAX_SAMPLES}, found {n}")));
    }
    sweep::check_sweep_bytes(base, n, kept_traces)
        .map_err(|e| InputError::new("--samples", e.message.replace("sweep fewer values", "draw fewer")))
}

/// The checks of [`draw`] that need no drawing.
fn check_request(params: &[(String, Distribution)], n: usize) -> Result<(), InputError> {
    if n == 0 || n > MAX_SAMPLES {
        return Err(InputError::new("--samples", format!("expected a sample count 1 … {MAX_SAMPLES}, found {n}")));
    }
    if params.is_empty() {
        return Err(InputError::new(
            "--param",
            format!("expected at least one key to draw (--param KEY --dist {SPEC_FORMS}), found none"),
        ));
    }
    for (i, (key, _)) in params.iter().enumerate() {
        if key_kind(key)? == NumericKind::Integer {
            return Err(InputError::new(
                key.as_str(),
                "takes an integer, which cannot be drawn from a distribution; sweep it over a list instead",
            ));
        }
        if params[..i].iter().any(|(k, _)| k == key) {
            return Err(InputError::new(key.as_str(), "given twice as --param; give it once, with one --dist"));
        }
    }
    Ok(())
}

/// Checks the parameters against the scenario `text` (relative paths taken from `base_dir`)
/// before anything runs, as a sweep's are ([`sweep::check_params_in`], with the mean or the
/// ends of each distribution as the values): every key one the file's layout can set, a
/// `KEY[N]` naming a joint of the scenario's model. Errors name the key.
pub fn check_params_in(text: &str, base_dir: &Path, params: &[(String, Distribution)]) -> Result<(), InputError> {
    check_request(params, 1)?;
    let support: Vec<(String, Vec<f64>)> = params.iter().map(|(k, d)| (k.clone(), d.support())).collect();
    sweep::check_params_in(text, base_dir, &support)
}

/// The study's (key, distribution) pairs from `keys` and `specs` as the command line gives
/// them (`--param KEY --dist SPEC`, one spec per key, parsed by [`Distribution::parse`]),
/// checked against the scenario by [`check_params_in`]. The error's text names the flag: a
/// count mismatch, `--dist 'SPEC' of --param KEY: …` or `--param KEY: …`.
pub fn resolve_params_in(
    keys: &[String],
    specs: &[String],
    text: &str,
    base_dir: &Path,
) -> Result<Vec<(String, Distribution)>, InputError> {
    if keys.len() != specs.len() {
        return Err(InputError::new(
            "",
            format!("expected one --dist after each --param, found {} --param and {} --dist", keys.len(), specs.len()),
        ));
    }
    let mut params = Vec::new();
    for (key, spec) in keys.iter().zip(specs) {
        let d = Distribution::parse(spec)
            .map_err(|e| InputError::new(format!("--dist '{spec}' of --param {key}"), e.message))?;
        params.push((key.clone(), d));
    }
    check_params_in(text, base_dir, &params).map_err(|e| {
        let item = if e.item.starts_with("--") { e.item } else { format!("--param {}", e.item) };
        InputError::new(item, e.message)
    })?;
    Ok(params)
}

/// The drawn values of every parameter, as a sweep's parameter lists (key, one value per
/// variant in order): what [`report::sweep`](crate::report::sweep) takes.
pub fn drawn_values(params: &[(String, Distribution)], variants: &[Variant]) -> Vec<(String, Vec<f64>)> {
    params.iter().enumerate().map(|(p, (k, _))| (k.clone(), variants.iter().map(|v| v.params[p].1).collect())).collect()
}

/// Summary statistics of a sample.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Stats {
    /// Sample size.
    pub count: usize,
    /// Sample mean.
    pub mean: f64,
    /// Sample standard deviation, with Bessel's n − 1 (0 for one value).
    pub sd: f64,
    /// Smallest value.
    pub min: f64,
    /// 5th percentile.
    pub p5: f64,
    /// Median.
    pub p50: f64,
    /// 95th percentile.
    pub p95: f64,
    /// Largest value.
    pub max: f64,
}

impl Stats {
    /// The statistics of the finite ones of `values` (`None` when there are none).
    /// Percentiles interpolate linearly between order statistics ([`percentile`]).
    pub fn of(values: &[f64]) -> Option<Self> {
        let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
        if v.is_empty() {
            return None;
        }
        v.sort_by(f64::total_cmp);
        let n = v.len();
        // equal values: exactly that value and no spread (no round-off of the sums)
        let (lo, hi) = (v[0], v[n - 1]);
        let mean = if lo == hi { lo } else { (v.iter().sum::<f64>() / n as f64).clamp(lo, hi) };
        let sd = if n > 1 && lo != hi {
            (v.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1) as f64).sqrt()
        } else {
            0.0
        };
        Some(Self {
            count: n,
            mean,
            sd,
            min: v[0],
            p5: percentile(&v, 5.0),
            p50: percentile(&v, 50.0),
            p95: percentile(&v, 95.0),
            max: v[n - 1],
        })
    }
}

/// The `p`-th percentile (0 … 100) of `sorted` (ascending, non-empty): linear interpolation
/// between the order statistics at rank h = (n − 1) p/100 (Hyndman & Fan's definition 7,
/// numpy's and R's default).
pub fn percentile(sorted: &[f64], p: f64) -> f64 {
    let n = sorted.len();
    let h = (n - 1) as f64 * (p / 100.0).clamp(0.0, 1.0);
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(n - 1);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

/// A metric of a joint's run, as the spread reports it.
#[derive(Clone, Copy, Debug)]
pub struct Metric {
    /// JSON key (`ess_abs`, `overshoot`, …).
    pub key: &'static str,
    /// For a reader: `|e_ss| [rad]`.
    pub label: &'static str,
    /// The value of one joint's summary, `None` when the run has none.
    pub of: fn(&JointSummary) -> Option<f64>,
}

fn some_finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// The metrics [`spread`] reports, in order.
pub const METRICS: [Metric; 8] = [
    Metric { key: "ess_abs", label: "|e_ss| simulated [rad]", of: |r| some_finite(r.ess_simulated.abs()) },
    Metric { key: "ess_predicted_abs", label: "|e_ss| predicted [rad]", of: |r| some_finite(r.ess_predicted.abs()) },
    Metric { key: "overshoot", label: "overshoot [%]", of: |r| r.overshoot },
    Metric { key: "rise_time", label: "rise time [s]", of: |r| r.rise_time },
    Metric { key: "settling_time", label: "settling time [s]", of: |r| r.settling_time },
    Metric { key: "peak_voltage", label: "peak |u| [V or N·m]", of: |r| some_finite(r.peak_voltage) },
    Metric { key: "saturated_fraction", label: "saturated fraction", of: |r| some_finite(r.saturated_fraction) },
    Metric { key: "max_disturbance", label: "max |d| [N·m]", of: |r| some_finite(r.max_disturbance) },
];

/// How one joint fared over a study's finished variants.
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpread {
    /// The joint, 0-based.
    pub joint: usize,
    /// Per [`METRICS`] entry (same order): its key and the statistics over the completed
    /// variants that have a value (`None`: none has).
    pub metrics: Vec<(&'static str, Option<Stats>)>,
    /// Finished variants by the joint's outcome, in this order: `settled`, `not-settled`,
    /// `oscillating` (completed runs, the joint's [`JointStatus`]), `failed` (the run
    /// diverged), `invalid` (the variant could not run).
    pub status: Vec<(&'static str, usize)>,
    /// Finished variants that ran whose linear loop for the joint is stable, and unstable
    /// ([`JointSummary::linear_stable`]: the Routh–Hurwitz check of the design; variants
    /// without a linear check are in neither).
    pub linear_stable: (usize, usize),
}

impl JointSpread {
    /// The statistics of metric `key`.
    pub fn stats(&self, key: &str) -> Option<&Stats> {
        self.metrics.iter().find(|(k, _)| *k == key).and_then(|(_, s)| s.as_ref())
    }

    /// The count of status `key`.
    pub fn count(&self, key: &str) -> usize {
        self.status.iter().find(|(k, _)| *k == key).map_or(0, |(_, n)| *n)
    }
}

/// The values of metric `of` for joint `j` (0-based) over the finished, completed variants
/// of `results` that have one, in variant order.
pub fn metric_values(results: &[VariantResult], j: usize, of: fn(&JointSummary) -> Option<f64>) -> Vec<f64> {
    completed_rows(results, j).filter_map(of).collect()
}

/// Joint `j`'s summary rows of the finished, completed variants.
fn completed_rows(results: &[VariantResult], j: usize) -> impl Iterator<Item = &JointSummary> {
    sweep::finished(results).filter_map(move |(_, r)| match &r.outcome {
        Ok((_, out, rows)) if out.failure.is_none() => rows.get(j),
        _ => None,
    })
}

/// The metric of [`METRICS`] with JSON key `key`.
pub fn metric(key: &str) -> Option<&'static Metric> {
    METRICS.iter().find(|m| m.key == key)
}

/// The spread of joint `j` (0-based) over the finished variants of `results`: each
/// [`METRICS`] entry's [`Stats`] over the completed runs, and the counts by status.
pub fn spread(results: &[VariantResult], j: usize) -> JointSpread {
    let mut status = vec![
        (JointStatus::Settled.as_str(), 0),
        (JointStatus::NotSettled.as_str(), 0),
        (JointStatus::Oscillating.as_str(), 0),
        (JointStatus::Failed.as_str(), 0),
        ("invalid", 0),
    ];
    let mut linear_stable = (0, 0);
    for (_, r) in sweep::finished(results) {
        if let Ok((_, _, rows)) = &r.outcome {
            match rows.get(j).and_then(|row| row.linear_stable) {
                Some(true) => linear_stable.0 += 1,
                Some(false) => linear_stable.1 += 1,
                None => {}
            }
        }
        let key = match &r.outcome {
            Ok((_, out, summary)) if out.failure.is_none() => match summary.get(j) {
                Some(row) => row.status.as_str(),
                None => continue,
            },
            Ok(_) => JointStatus::Failed.as_str(),
            Err(_) => "invalid",
        };
        if let Some(c) = status.iter_mut().find(|(k, _)| *k == key) {
            c.1 += 1;
        }
    }
    let metrics = METRICS.iter().map(|m| (m.key, Stats::of(&metric_values(results, j, m.of)))).collect();
    JointSpread { joint: j, metrics, status, linear_stable }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ln_matches_the_platform_to_a_few_ulp() {
        let mut rng = SplitMix64::new(7);
        for _ in 0..100_000 {
            // s of the polar method: (0, 1), down to 2⁻⁶⁰ and below
            let x = rng.uniform().powi(1 + (rng.next_u64() % 4) as i32);
            if x == 0.0 {
                continue;
            }
            let (a, b) = (ln(x), x.ln());
            assert!((a - b).abs() <= 4.0 * f64::EPSILON * b.abs().max(1.0), "ln({x}) = {a}, std {b}");
        }
        for x in [1.0, 2.0, 0.5, std::f64::consts::SQRT_2, 1e-300, 1e300, f64::MIN_POSITIVE] {
            assert!((ln(x) - x.ln()).abs() <= 4.0 * f64::EPSILON * x.ln().abs().max(1.0), "{x}");
        }
        assert_eq!(ln(1.0), 0.0);
    }

    #[test]
    fn percentiles_interpolate_like_numpy() {
        // numpy.percentile([1, 2, 3, 4], [5, 50, 95]) = [1.15, 2.5, 3.85]
        let v = [1.0, 2.0, 3.0, 4.0];
        for (p, want) in [(5.0, 1.15), (50.0, 2.5), (95.0, 3.85), (0.0, 1.0), (100.0, 4.0)] {
            assert!((percentile(&v, p) - want).abs() < 1e-12, "p{p}");
        }
        let s = Stats::of(&[2.0, f64::NAN, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]).unwrap();
        // the classic example: mean 5, population sd 2, so sample sd 2·√(8/7)
        assert_eq!((s.count, s.mean, s.min, s.max, s.p50), (8, 5.0, 2.0, 9.0, 4.5));
        assert!((s.sd - 2.0 * (8.0f64 / 7.0).sqrt()).abs() < 1e-12);
    }
}
