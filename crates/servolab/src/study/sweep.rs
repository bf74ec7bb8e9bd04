//! Parameter sweeps: one scenario text, a grid of numeric overrides (the cartesian product
//! of one list of values per key), every variant resolved and simulated in parallel.
//!
//! Each variant is the base text with its keys set by [`with_override`], parsed with
//! [`parse_scenario`] and run by its own [`Simulator`]: there is no state shared between
//! variants, so [`run_sweep`] runs them on the studies' thread pool ([`super::parallel`]: the
//! number of cores, or `RAYON_NUM_THREADS`; fewer, or none, when they cannot start) and
//! returns them in grid order, whatever the scheduling.
//!
//! A variant that cannot run (its text does not resolve: a negative `simulation.dt`, a gain
//! the design rejects, …) carries its error and does not stop the others; a variant that
//! diverges is a result like any other, its [`RunOutput`] holding the trace up to the
//! failure and the [`Failure`](crate::sim::Failure). [`run_sweep_cancellable`] stops on a flag
//! (Ctrl-C): the variants finished by then are complete, the rest are marked
//! [`VariantResult::interrupted`].
//!
//! For a front end: [`resolve_params`] turns `--param`/`--values` lists into the grid's
//! parameters, [`joints_of_interest`] picks the joints to report, [`SweepCounts`] counts
//! how the variants ended; [`report::sweep`](crate::report::sweep) presents the results.
//!
//! ```
//! use servolab::study::sweep::{grid, parse_values};
//!
//! let kd = parse_values("0.1,0.2").unwrap();
//! let ki = parse_values("1:100:3:log").unwrap(); // 1, 10, 100
//! let variants = grid(&[("controller.kd".into(), kd), ("controller.ki".into(), ki)]);
//! assert_eq!(variants.len(), 6);
//! assert_eq!(variants[1].label, "controller.kd = 0.1, controller.ki = 10");
//! ```

use super::summary::tuned_inertia;
use super::{design_warnings, linear_checks, summarize, JointSummary};
use crate::error::InputError;
pub use crate::format::format_sig;
use crate::scenario::{
    key_kind, parse_scenario, split_joint, with_override, with_override_for, OverrideJoints, Scenario,
};
use crate::sim::{IntegratorKind, ReferenceKind, RunOutput, Setup, Simulator, Trace};
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

/// Most variants a sweep may have (the product of the lists' lengths): every variant's
/// results are kept in memory.
pub const MAX_VARIANTS: usize = 100_000;

/// Most memory a sweep's results may take [bytes] (2 GiB), as [`sweep_bytes`] estimates it:
/// a larger sweep is refused before any variant runs ([`check_sweep_bytes`]).
pub const MAX_SWEEP_BYTES: f64 = 2147483648.0;

/// What a finished variant keeps per joint of its model [bytes]: its summary row, the
/// per-joint headers of its emptied trace and its [`VariantSetup`]'s per-joint fields (not
/// the scenario: see [`VariantResult`]). Counted exactly (the counting allocator,
/// `tests/sweep_memory.rs`): 1632 B per joint and variant on chains of 50 and 200 joints
/// (main kept the resolved scenario too: 8.3 KB per joint, 1000 variants of a 200-joint chain
/// 1.65 GB); 2 KiB leaves a quarter's margin.
pub const VARIANT_BYTES_PER_JOINT: f64 = 2048.0;

/// What a finished variant keeps besides its joints [bytes] (measured: 6.8 KB per variant in
/// all on the one-joint `single-joint.toml`, 500 and 2000 variants: 13.8 and 24.1 MB).
pub const VARIANT_BYTES_FIXED: f64 = 2048.0;

/// The memory a sweep of `variants` variants of `base` keeps [bytes], `kept_traces` of them
/// with their whole trace: variants × ([`VARIANT_BYTES_FIXED`] + n [`VARIANT_BYTES_PER_JOINT`])
/// + kept_traces × the trace's size ([`SimulationSettings::work`](crate::sim::SimulationSettings::work)).
pub fn sweep_bytes(base: &Setup, variants: usize, kept_traces: usize) -> f64 {
    let n = base.model.nv();
    let per_variant = VARIANT_BYTES_FIXED + n as f64 * VARIANT_BYTES_PER_JOINT;
    variants as f64 * per_variant + kept_traces as f64 * base.simulation.work(n).trace_bytes
}

/// Whether a sweep of `variants` variants of `base` (`kept_traces` of them with their trace)
/// fits in [`MAX_SWEEP_BYTES`] ([`sweep_bytes`]); main held every variant's results whatever
/// the model's size (1000 variants of a 200-joint chain: 1.65 GB).
///
/// Errors: the estimate and the bound, naming `--values`.
pub fn check_sweep_bytes(base: &Setup, variants: usize, kept_traces: usize) -> Result<(), InputError> {
    let bytes = sweep_bytes(base, variants, kept_traces);
    if bytes <= MAX_SWEEP_BYTES {
        return Ok(());
    }
    let per = bytes / variants.max(1) as f64;
    Err(InputError::new(
        "--values",
        format!(
            "expected a sweep whose results fit in 2 GiB, found {variants} variants of {} joints ≈ {} GiB ({} MB \
             per variant kept in memory); sweep fewer values",
            base.model.nv(),
            format_sig(bytes / MAX_SWEEP_BYTES * 2.0, 3),
            format_sig(per / 1e6, 3)
        ),
    ))
}

/// Most points a `START:STOP:N` range may have.
pub const MAX_POINTS: usize = 100_000;

/// One point of the grid: the keys set and their values, and a label that names them
/// (`"controller.ki = 47.3"`, several joined by `", "`).
#[derive(Clone, Debug, PartialEq)]
pub struct Variant {
    /// (dotted key, value) in the order the parameters were given.
    pub params: Vec<(String, f64)>,
    /// `key = value` for each parameter, joined by `", "` (`"base"` with no parameter); the
    /// values with as few significant digits as keep the values of each key apart.
    pub label: String,
}

/// What a sweep keeps of a variant's resolved scenario: the few fields and lines its reports
/// read, taken from the scenario once the variant has run — not the scenario itself, which
/// holds the whole model (main kept it: 1000 variants of a 200-joint chain took 1.65 GB).
/// The variant's overrides are [`Variant::params`]; its whole scenario, when a caller needs
/// it, is rebuilt from the base text and them ([`variant_scenario`]).
#[derive(Clone, Debug)]
pub struct VariantSetup {
    /// The model's name.
    pub model: String,
    /// `simulation.duration` [s].
    pub duration: f64,
    /// The integrator.
    pub integrator: IntegratorKind,
    /// The control period [s]; `None`: sampled every step
    /// ([`SimulationSettings::control_period`](crate::sim::SimulationSettings::control_period)).
    pub control_period: Option<f64>,
    /// The reference's kind.
    pub reference: ReferenceKind,
    /// The design warnings of the scenario ([`design_warnings`]).
    pub warnings: Vec<String>,
    /// Per joint, the Routh–Hurwitz bound K_i,max of its loop ([`linear_checks`]: the
    /// design's, or the given gains' on J_eff's mean), when finite and positive.
    pub ki_max: Vec<Option<f64>>,
    /// Per joint, `inertia_range` of its summary ([`tuned_inertia`] with the joint's design,
    /// as [`report::tune::inertia_range_json_over`](crate::report::tune::inertia_range_json_over)
    /// writes it): `null` for a joint whose gains were given or whose J_eff does not vary.
    pub inertia_range: Vec<serde_json::Value>,
}

impl VariantSetup {
    /// What the reports read of `s`.
    pub fn of(s: &Setup) -> Self {
        let ranges = tuned_inertia(s);
        let inertia_range = (0..s.model.nv())
            .map(|k| match (ranges.get(k), s.controller.designs.get(k)) {
                (Some(Some(st)), Some(Some(d))) => crate::report::tune::inertia_range_json_over(st, d),
                _ => serde_json::Value::Null,
            })
            .collect();
        VariantSetup {
            model: s.model.name().to_string(),
            duration: s.simulation.duration,
            integrator: s.simulation.integrator,
            control_period: s.simulation.control_period,
            reference: s.reference.kind,
            warnings: design_warnings(s),
            ki_max: linear_checks(s)
                .into_iter()
                .map(|d| d.map(|d| d.ki_max).filter(|b| b.is_finite() && *b > 0.0))
                .collect(),
            inertia_range,
        }
    }
}

/// What one variant gave.
#[derive(Clone, Debug)]
pub struct VariantResult {
    /// The variant.
    pub variant: Variant,
    /// What the reports need of the resolved scenario ([`VariantSetup`]), its run (complete,
    /// or up to a failure: `failure` set) and the per-joint summary; or, when the variant
    /// could not run, why (one line).
    pub outcome: Result<(VariantSetup, RunOutput, Vec<JointSummary>), String>,
    /// The sweep was cancelled before this variant finished ([`run_sweep_cancellable`]): it
    /// never started (`outcome` is [`NOT_RUN`]) or its run stopped early (its failure
    /// [`is_interruption`](super::Failure::is_interruption)). Its outcome says nothing about
    /// the variant.
    pub interrupted: bool,
}

/// The outcome of a variant the sweep skipped because it was cancelled first.
pub const NOT_RUN: &str = "not run: the sweep was interrupted first";

impl VariantResult {
    /// Whether the variant ran to its end without a failure.
    pub fn completed(&self) -> bool {
        matches!(&self.outcome, Ok((_, out, _)) if out.failure.is_none())
    }

    /// Whether the variant's outcome is final: it completed, diverged or could not run, and
    /// was not cut short by a cancelled sweep.
    pub fn finished(&self) -> bool {
        !self.interrupted
    }
}

/// Parses a list of values: comma-separated items, each a number (`-0.5`, `1e-3`) or a range
/// `START:STOP:N` (N evenly spaced points from START to STOP, both included) or
/// `START:STOP:N:log` (N points in geometric progression; START and STOP non-zero and of
/// one sign). `"1,2,4,8"`, `"0:10:11"`, `"1:1000:4:log"`, `"-1,0:1:3"`.
///
/// Errors (item `--values`) say which item is wrong and how: not a number, not finite, N not
/// an integer ≥ 1 (≥ 2 when START ≠ STOP) or above [`MAX_POINTS`], a bad log range, an empty
/// list or item.
pub fn parse_values(spec: &str) -> Result<Vec<f64>, InputError> {
    let err = |m: String| InputError::new("--values", m);
    if spec.trim().is_empty() {
        return Err(err("expected a comma list of numbers or a range START:STOP:N[:log], found nothing".into()));
    }
    let mut out = Vec::new();
    for item in spec.split(',') {
        let item = item.trim();
        if item.is_empty() {
            return Err(err(format!("expected a number or START:STOP:N[:log] between the commas of '{spec}'")));
        }
        let parts: Vec<&str> = item.split(':').map(str::trim).collect();
        match parts.len() {
            1 => out.push(number(item, item).map_err(err)?),
            3 | 4 => {
                let log = match parts.get(3) {
                    None => false,
                    Some(&"log") => true,
                    Some(other) => {
                        return Err(err(format!("expected 'log' as the 4th field of range '{item}', found '{other}'")))
                    }
                };
                let (a, b) = (number(parts[0], item).map_err(err)?, number(parts[1], item).map_err(err)?);
                let n = parts[2].parse::<usize>().ok().filter(|&n| n >= 1).ok_or_else(|| {
                    err(format!("expected a point count N ≥ 1 in range '{item}', found '{}'", parts[2]))
                })?;
                if n > MAX_POINTS {
                    return Err(err(format!("range '{item}' asks for {n} points; at most {MAX_POINTS}")));
                }
                if n == 1 && a != b {
                    return Err(err(format!(
                        "range '{item}' has one point but START ≠ STOP; give N ≥ 2, or the number alone"
                    )));
                }
                if log && (a == 0.0 || b == 0.0 || a.signum() != b.signum()) {
                    return Err(err(format!(
                        "a log range needs START and STOP non-zero and of one sign, found '{item}'"
                    )));
                }
                out.extend(range(a, b, n, log));
            }
            _ => return Err(err(format!("expected a number or START:STOP:N[:log], found '{item}'"))),
        }
    }
    Ok(out)
}

/// `s` as a finite number, for item `item`.
fn number(s: &str, item: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(v) => Err(format!("expected a finite number in '{item}', found {v}")),
        Err(_) => Err(format!("expected a number in '{item}', found '{s}'")),
    }
}

/// `n` points from `a` to `b`, both exact, evenly spaced (or geometric).
fn range(a: f64, b: f64, n: usize, log: bool) -> impl Iterator<Item = f64> {
    (0..n).map(move |i| {
        if i + 1 == n {
            return b;
        }
        let f = if n == 1 { 0.0 } else { i as f64 / (n - 1) as f64 };
        if log {
            a.signum() * (a.abs().ln() + f * (b.abs().ln() - a.abs().ln())).exp()
        } else {
            a + f * (b - a)
        }
    })
}

/// Checks the sweep's parameters against the scenario text before anything runs: each key
/// one of the numeric keys ([`crate::scenario::NUMERIC_KEYS`]; the error lists them) or a
/// per-joint one with its joint, `KEY[N]` (N a joint number 1 … n or a joint name of the
/// scenario's model), given once, with at least one value, and every value one the key can
/// be set to (finite; an integer ≥ 0 for the integer keys); at most [`MAX_VARIANTS`]
/// variants. Whether the values make a valid scenario is each variant's own outcome.
/// Relative paths of the scenario are taken from the current directory (see
/// [`check_params_in`]).
pub fn check_params(text: &str, params: &[(String, Vec<f64>)]) -> Result<(), InputError> {
    check_params_in(text, Path::new("."), params)
}

/// [`check_params`] with the scenario's relative paths taken from `base_dir` (its joints
/// are resolved when a key names one).
pub fn check_params_in(text: &str, base_dir: &Path, params: &[(String, Vec<f64>)]) -> Result<(), InputError> {
    for (i, (key, values)) in params.iter().enumerate() {
        // the error names the key and lists the numeric ones
        key_kind(key)?;
        if params[..i].iter().any(|(k, _)| k == key) {
            return Err(InputError::new(key.as_str(), "given twice as --param; give it once, with all its values"));
        }
        if values.is_empty() {
            return Err(InputError::new(key.as_str(), "expected at least one value, found none"));
        }
    }
    match grid_size(params) {
        Some(n) if n <= MAX_VARIANTS => {}
        n => {
            let n = n.map_or("more than 2^64".to_string(), |n| n.to_string());
            return Err(InputError::new("--values", format!("the grid has {n} variants; at most {MAX_VARIANTS}")));
        }
    }
    let joints = joints_for(text, base_dir, params)?;
    for (key, values) in params {
        // the file's layout takes the key; each value is one the key takes (on an empty
        // text, which is cheap)
        with_override_for(text, key, values[0], joints.as_ref())?;
        let (base, _) = split_joint(key)?;
        for &v in values {
            with_override("", base, v).map_err(|e| InputError::new(key.as_str(), e.message))?;
        }
    }
    Ok(())
}

/// The scenario's joints when a parameter names one (`KEY[N]`), else `None`.
fn joints_for(
    text: &str,
    base_dir: &Path,
    params: &[(String, Vec<f64>)],
) -> Result<Option<OverrideJoints>, InputError> {
    match params.iter().find(|(k, _)| k.contains('[')) {
        Some((key, _)) => OverrideJoints::resolve(text, base_dir, key).map(Some),
        None => Ok(None),
    }
}

/// The number of variants of the grid (the product of the lists' lengths), `None` on
/// overflow.
pub fn grid_size(params: &[(String, Vec<f64>)]) -> Option<usize> {
    params.iter().try_fold(1usize, |acc, (_, v)| acc.checked_mul(v.len()))
}

/// The cartesian product of the parameters' values, the first parameter varying slowest
/// (nested loops, the last innermost): `[(a, [1, 2]), (b, [3, 4])]` gives a=1 b=3, a=1 b=4,
/// a=2 b=3, a=2 b=4. No parameter: one variant, the base scenario (label `"base"`); a
/// parameter without values: none.
pub fn grid(params: &[(String, Vec<f64>)]) -> Vec<Variant> {
    let Some(total) = grid_size(params) else {
        return Vec::new();
    };
    let texts: Vec<Vec<String>> = params.iter().map(|(_, v)| value_labels(v)).collect();
    (0..total)
        .map(|mut i| {
            let mut picks = vec![0; params.len()];
            for (p, (_, values)) in params.iter().enumerate().rev() {
                picks[p] = i % values.len();
                i /= values.len();
            }
            let params_of: Vec<(String, f64)> =
                params.iter().zip(&picks).map(|((k, v), &j)| (k.clone(), v[j])).collect();
            let label = if params.is_empty() {
                "base".to_string()
            } else {
                params
                    .iter()
                    .zip(&picks)
                    .enumerate()
                    .map(|(p, ((k, _), &j))| format!("{k} = {}", texts[p][j]))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            Variant { params: params_of, label }
        })
        .collect()
}

/// The values written with the fewest significant digits (3 … 17) that keep distinct values
/// distinct.
fn value_labels(values: &[f64]) -> Vec<String> {
    let distinct = |xs: &[String]| {
        let mut v: Vec<&String> = xs.iter().collect();
        v.sort();
        v.dedup();
        v.len()
    };
    let mut bits: Vec<u64> = values.iter().map(|v| if *v == 0.0 { 0 } else { v.to_bits() }).collect();
    bits.sort_unstable();
    bits.dedup();
    let want = bits.len();
    let mut labels = Vec::new();
    for sig in 3..=17 {
        labels = values.iter().map(|&v| format_sig(v, sig)).collect();
        if distinct(&labels) == want {
            break;
        }
    }
    labels
}

/// The scenario text of `variant`: `text` with each of its keys set (`KEY[N]` keys resolve
/// `text`, paths from the current directory, to name the joints: see
/// [`variant_text_for`]).
pub fn variant_text(text: &str, variant: &Variant) -> Result<String, InputError> {
    variant_text_for(text, variant, None)
}

/// [`variant_text`] with the scenario's joints given (for `KEY[N]` keys; `None`: resolved
/// from `text` when needed).
pub fn variant_text_for(text: &str, variant: &Variant, joints: Option<&OverrideJoints>) -> Result<String, InputError> {
    let mut t = text.to_string();
    for (key, value) in &variant.params {
        t = with_override_for(&t, key, *value, joints)?;
    }
    Ok(t)
}

/// Line `line` (1-based) of `after` in `before`, when `after` is `before` with one place
/// edited (lines replaced or inserted, as [`with_override_for`] does): lines before and after
/// the edit map to theirs, a line of the edit itself to `None`.
fn line_before_edit(before: &str, after: &str, line: usize) -> Option<usize> {
    let (a, b): (Vec<&str>, Vec<&str>) = (before.lines().collect(), after.lines().collect());
    let prefix = a.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let room = a.len().min(b.len()) - prefix;
    let suffix = a.iter().rev().zip(b.iter().rev()).take(room).take_while(|(x, y)| x == y).count();
    if line <= prefix {
        Some(line)
    } else if line > b.len() - suffix {
        (line + a.len()).checked_sub(b.len())
    } else {
        None
    }
}

/// `e`, an error of the edited text of `variant`, with its lines those of the original
/// `text` (the line it names, and each "line N" its message cites): an error on a line the
/// sweep wrote names no line but says the sweep set it. Sweep errors pointed into the
/// edited text, lines off by each key the sweep added.
fn in_original(mut e: InputError, text: &str, variant: &Variant, joints: Option<&OverrideJoints>) -> InputError {
    // the texts after each override, the original first
    let mut texts = vec![text.to_string()];
    for (key, value) in &variant.params {
        match with_override_for(texts.last().expect("one"), key, *value, joints) {
            Ok(t) => texts.push(t),
            Err(_) => return e,
        }
    }
    let back = |line: usize| -> Option<usize> {
        texts.windows(2).rev().try_fold(line, |l, w| line_before_edit(&w[0], &w[1], l))
    };
    if let Some(l) = e.line {
        e.line = back(l);
        if e.line.is_none() {
            e.message.push_str(" (a value the sweep set)");
        }
    }
    // "line N" inside the message
    let mut out = String::new();
    let mut rest = e.message.as_str();
    while let Some(i) = rest.find("line ") {
        out.push_str(&rest[..i + 5]);
        rest = &rest[i + 5..];
        let digits = rest.bytes().take_while(u8::is_ascii_digit).count();
        if let Some(mapped) = rest[..digits].parse::<usize>().ok().and_then(back) {
            out.push_str(&mapped.to_string());
            rest = &rest[digits..];
        }
    }
    out.push_str(rest);
    e.message = out;
    e
}

/// The resolved scenario of `variant`: the base `text` (relative paths from `base_dir`) with
/// the variant's overrides set, parsed as the sweep parsed it — the scenario a
/// [`VariantResult`] no longer keeps. Errors: as the variant's own outcome (one line).
pub fn variant_scenario(text: &str, base_dir: &Path, variant: &Variant) -> Result<Scenario, String> {
    let params: Vec<(String, Vec<f64>)> = variant.params.iter().map(|(k, v)| (k.clone(), vec![*v])).collect();
    let joints = joints_for(text, base_dir, &params).map_err(|e| e.to_string())?;
    resolve_variant(text, base_dir, variant, joints.as_ref())
}

/// [`variant_scenario`] with the joints a `KEY[N]` names resolved.
fn resolve_variant(
    text: &str,
    base_dir: &Path,
    variant: &Variant,
    joints: Option<&OverrideJoints>,
) -> Result<Scenario, String> {
    let edited = variant_text_for(text, variant, joints).map_err(|e| e.to_string())?;
    parse_scenario(&edited, base_dir).map_err(|e| match e {
        crate::Error::Input(e) => in_original(e, text, variant, joints).to_string(),
        e => e.to_string(),
    })
}

/// Resolves and runs one variant (see [`run_sweep`]); `keep_trace` false empties the trace
/// once the summary is made.
pub fn run_variant(
    text: &str,
    base_dir: &Path,
    variant: &Variant,
    keep_trace: bool,
) -> Result<(VariantSetup, RunOutput, Vec<JointSummary>), String> {
    let params: Vec<(String, Vec<f64>)> = variant.params.iter().map(|(k, v)| (k.clone(), vec![*v])).collect();
    let joints = joints_for(text, base_dir, &params).map_err(|e| e.to_string())?;
    run_variant_cancellable(text, base_dir, variant, keep_trace, joints.as_ref(), &AtomicBool::new(false))
}

/// [`run_variant`], its run stopped at the first control sample after `cancel` is set.
fn run_variant_cancellable(
    text: &str,
    base_dir: &Path,
    variant: &Variant,
    keep_trace: bool,
    joints: Option<&OverrideJoints>,
    cancel: &AtomicBool,
) -> Result<(VariantSetup, RunOutput, Vec<JointSummary>), String> {
    let scenario = resolve_variant(text, base_dir, variant, joints)?;
    // a numeric corner the validation let through must not take the other variants down
    let run = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let mut out = Simulator::new(&scenario).run_cancellable(cancel);
        let rows = summarize(&scenario, &out);
        if !keep_trace {
            let mut empty = Trace::new(out.trace.joint_names.clone(), 0);
            empty.command_unit = std::mem::take(&mut out.trace.command_unit);
            empty.command_limit = std::mem::take(&mut out.trace.command_limit);
            out.trace = empty;
        }
        // what the reports read of the scenario; the scenario itself (the whole model) is
        // dropped here
        (VariantSetup::of(&scenario), out, rows)
    }));
    match run {
        Ok((setup, out, rows)) => Ok((setup, out, rows)),
        Err(p) => {
            let what = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown cause".to_string());
            Err(format!("internal error in the simulation (please report): {what}"))
        }
    }
}

/// Runs every variant of `text` (a scenario; relative paths taken from `base_dir`) in
/// parallel and returns the results in the order of `variants`. `progress` is called once
/// as each variant finishes, from the worker threads.
///
/// A variant whose text does not resolve carries the error (one line, with the key and line
/// of the edited text, which are those of the original); one that diverges carries its
/// partial run with `failure` set. Neither stops the others.
pub fn run_sweep(
    text: &str,
    base_dir: &Path,
    variants: &[Variant],
    progress: &(dyn Fn() + Sync),
) -> Vec<VariantResult> {
    run_sweep_keeping(text, base_dir, variants, &|_| true, progress)
}

/// [`run_sweep`], keeping the trace only of the variants `keep(index)` says (the others get
/// an empty trace with the joint names; their summary, failure and stats are complete), for
/// sweeps too large to hold every trace.
pub fn run_sweep_keeping(
    text: &str,
    base_dir: &Path,
    variants: &[Variant],
    keep: &(dyn Fn(usize) -> bool + Sync),
    progress: &(dyn Fn() + Sync),
) -> Vec<VariantResult> {
    run_sweep_cancellable(text, base_dir, variants, keep, progress, &AtomicBool::new(false))
}

/// [`run_sweep_keeping`] that can be cancelled (Ctrl-C): once `cancel` is true, the variants
/// not started yet are skipped (outcome `Err(`[`NOT_RUN`]`)`) and the running ones stop at
/// their next control sample (a partial run whose failure is
/// [`Failure::interrupted`](super::Failure::interrupted)); both are marked
/// [`VariantResult::interrupted`]. The variants that finished before are complete results.
/// Still one result per variant, in grid order; `progress` is not called for skipped ones.
pub fn run_sweep_cancellable(
    text: &str,
    base_dir: &Path,
    variants: &[Variant],
    keep: &(dyn Fn(usize) -> bool + Sync),
    progress: &(dyn Fn() + Sync),
    cancel: &AtomicBool,
) -> Vec<VariantResult> {
    run_sweep_each(text, base_dir, variants, keep, &|_, _| progress(), cancel)
}

/// [`run_sweep_cancellable`] that hands each variant's result to `each(index, result)` as
/// soon as it finishes (from the worker threads, in finishing order), for a front end that
/// shows variants as they come (the lab's streamed sweep); `each` may take what it has shown
/// out of the result (its trace) before it is kept. Skipped variants are not handed.
pub fn run_sweep_each(
    text: &str,
    base_dir: &Path,
    variants: &[Variant],
    keep: &(dyn Fn(usize) -> bool + Sync),
    each: &(dyn Fn(usize, &mut VariantResult) + Sync),
    cancel: &AtomicBool,
) -> Vec<VariantResult> {
    // the joints a KEY[N] names, resolved once for every variant
    let params: Vec<(String, Vec<f64>)> =
        variants.first().map(|v| v.params.iter().map(|(k, x)| (k.clone(), vec![*x])).collect()).unwrap_or_default();
    let joints = match joints_for(text, base_dir, &params) {
        Ok(j) => j,
        Err(e) => {
            let e = e.to_string();
            return variants
                .iter()
                .map(|v| VariantResult { variant: v.clone(), outcome: Err(e.clone()), interrupted: false })
                .collect();
        }
    };
    super::parallel::par_map(variants, |i, v| {
        if cancel.load(Ordering::Relaxed) {
            return VariantResult { variant: v.clone(), outcome: Err(NOT_RUN.to_string()), interrupted: true };
        }
        let outcome = run_variant_cancellable(text, base_dir, v, keep(i), joints.as_ref(), cancel);
        let interrupted =
            matches!(&outcome, Ok((_, out, _)) if out.failure.as_ref().is_some_and(|f| f.is_interruption()));
        let mut r = VariantResult { variant: v.clone(), outcome, interrupted };
        each(i, &mut r);
        r
    })
}

/// The number of threads [`run_sweep`] runs on ([`super::parallel::threads`]).
pub fn threads() -> usize {
    super::parallel::threads()
}

/// At most `max` indices out of `0..n`, evenly spread, the first and the last included
/// (all of them when `n ≤ max`).
pub fn thin(n: usize, max: usize) -> Vec<usize> {
    if n <= max {
        return (0..n).collect();
    }
    match max {
        0 => Vec::new(),
        1 => vec![0],
        _ => {
            let mut out: Vec<usize> =
                (0..max).map(|k| ((k as f64) * (n - 1) as f64 / (max - 1) as f64).round() as usize).collect();
            out.dedup();
            out
        }
    }
}

/// The finished variants of `results` (all of them unless the sweep was interrupted), with
/// their index in the grid.
pub fn finished(results: &[VariantResult]) -> impl Iterator<Item = (usize, &VariantResult)> {
    results.iter().enumerate().filter(|(_, r)| r.finished())
}

/// The design warnings of the finished variants that ran ([`design_warnings`]), each
/// distinct line once with the variants (0-based, in order) that have it, in the order first
/// met: a warning every variant shares is said once, not once per variant.
pub fn grouped_warnings(results: &[VariantResult]) -> Vec<(String, Vec<usize>)> {
    let mut out: Vec<(String, Vec<usize>)> = Vec::new();
    for (i, r) in finished(results) {
        if let Ok((s, _, _)) = &r.outcome {
            for w in &s.warnings {
                match out.iter_mut().find(|(x, _)| x == w) {
                    Some((_, v)) => v.push(i),
                    None => out.push((w.clone(), vec![i])),
                }
            }
        }
    }
    out
}

/// Which variants a grouped warning concerns, for a reader: `all 7 variants` or
/// `variants 5, 6, 7` (1-based, as the tables number them) out of `ran`.
pub fn variants_text(which: &[usize], ran: usize) -> String {
    if which.len() == ran && ran > 1 {
        format!("all {ran} variants")
    } else {
        let list: Vec<String> = which.iter().map(|i| (i + 1).to_string()).collect();
        format!("variant{} {}", if which.len() == 1 { "" } else { "s" }, list.join(", "))
    }
}

/// How the variants of a sweep ended, counted over the grid.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SweepCounts {
    /// Variants in the grid.
    pub variants: usize,
    /// Those that finished ([`VariantResult::finished`]: all unless interrupted).
    pub finished: usize,
    /// Finished ones that ran (completed or diverged).
    pub ran: usize,
    /// Finished ones that ran to their end ([`VariantResult::completed`]).
    pub completed: usize,
    /// Finished ones that ran with design warnings ([`design_warnings`]).
    pub warned: usize,
}

impl SweepCounts {
    /// The counts of `results`.
    pub fn of(results: &[VariantResult]) -> Self {
        let mut c = SweepCounts { variants: results.len(), ..Self::default() };
        for (_, r) in finished(results) {
            c.finished += 1;
            if let Ok((s, _, _)) = &r.outcome {
                c.ran += 1;
                c.warned += usize::from(!s.warnings.is_empty());
            }
            c.completed += usize::from(r.completed());
        }
        c
    }

    /// Finished variants that diverged.
    pub fn diverged(&self) -> usize {
        self.ran - self.completed
    }

    /// Finished variants that could not run.
    pub fn invalid(&self) -> usize {
        self.finished - self.ran
    }

    /// Whether the sweep was interrupted before every variant finished.
    pub fn interrupted(&self) -> bool {
        self.finished < self.variants
    }
}

/// The joints of interest of a sweep of `s`, 0-based: `joint` (1-based, as `--joint N`
/// gives it), or every joint whose reference moves (to its target, or through a via point;
/// every joint when none does). Error (item `--joint`): a number outside 1 … n.
pub fn joints_of_interest(s: &Setup, joint: Option<usize>) -> Result<Vec<usize>, InputError> {
    let n = s.model.nv();
    if let Some(j) = joint {
        if j == 0 || j > n {
            return Err(InputError::new(
                "--joint",
                format!("expected a joint number 1 … {n} (model {} has {n} joints), found {j}", s.model.name()),
            ));
        }
        return Ok(vec![j - 1]);
    }
    let moving: Vec<usize> = (0..n).filter(|&k| s.reference.step(k) != 0.0).collect();
    Ok(if moving.is_empty() { (0..n).collect() } else { moving })
}

/// The sweep's (key, values) pairs from `keys` and `specs` as the command line gives them
/// (`--param KEY --values LIST`, one list per key, parsed by [`parse_values`]), checked
/// against the scenario `text` by [`check_params`]. The error's text names the flag: a
/// count mismatch, `--values 'LIST' of --param KEY: …`, `--param KEY: …` or `--values: …`.
pub fn resolve_params(keys: &[String], specs: &[String], text: &str) -> Result<Vec<(String, Vec<f64>)>, InputError> {
    resolve_params_in(keys, specs, text, Path::new("."))
}

/// [`resolve_params`] with the scenario's relative paths taken from `base_dir` (for the
/// `KEY[N]` keys, which resolve the scenario to name its joints).
pub fn resolve_params_in(
    keys: &[String],
    specs: &[String],
    text: &str,
    base_dir: &Path,
) -> Result<Vec<(String, Vec<f64>)>, InputError> {
    if keys.len() != specs.len() {
        return Err(InputError::new(
            "",
            format!(
                "expected one --values after each --param, found {} --param and {} --values",
                keys.len(),
                specs.len()
            ),
        ));
    }
    let mut params = Vec::new();
    for (key, spec) in keys.iter().zip(specs) {
        let values = parse_values(spec)
            .map_err(|e| InputError::new(format!("--values '{spec}' of --param {key}"), e.message))?;
        params.push((key.clone(), values));
    }
    check_params_in(text, base_dir, &params).map_err(|e| {
        let item = if e.item.starts_with("--") { e.item } else { format!("--param {}", e.item) };
        InputError::new(item, e.message)
    })?;
    Ok(params)
}

#[cfg(test)]
mod tests {
    #[test]
    fn lines_of_an_edited_text_map_back() {
        let before = "a\nb\nc\nd\n";
        let after = "a\nb\nX\nc\nd\n"; // a line inserted after b
        let m: Vec<Option<usize>> = (1..=5).map(|l| super::line_before_edit(before, after, l)).collect();
        assert_eq!(m, [Some(1), Some(2), None, Some(3), Some(4)]);
        let replaced = "a\nB\nc\nd\n";
        let m: Vec<Option<usize>> = (1..=4).map(|l| super::line_before_edit(before, replaced, l)).collect();
        assert_eq!(m, [Some(1), None, Some(3), Some(4)]);
    }

    use super::*;

    #[test]
    fn values_lists_and_ranges() {
        assert_eq!(parse_values("1,2,4,8").unwrap(), vec![1.0, 2.0, 4.0, 8.0]);
        assert_eq!(parse_values("-1, 0.5").unwrap(), vec![-1.0, 0.5]);
        assert_eq!(parse_values("0:1:5").unwrap(), vec![0.0, 0.25, 0.5, 0.75, 1.0]);
        assert_eq!(parse_values("-2:2:3").unwrap(), vec![-2.0, 0.0, 2.0]);
        let g = parse_values("1:1000:4:log").unwrap();
        assert_eq!(g.len(), 4);
        for (a, b) in g.iter().zip([1.0, 10.0, 100.0, 1000.0]) {
            assert!((a - b).abs() < 1e-9 * b, "{a} vs {b}");
        }
        assert_eq!(parse_values("-1:-100:3:log").unwrap()[2], -100.0);
        assert_eq!(parse_values("3:3:1").unwrap(), vec![3.0]);
        assert_eq!(parse_values("0,1:2:2").unwrap(), vec![0.0, 1.0, 2.0]);
        for bad in ["", "1,,2", "a", "1:2", "1:2:0", "1:2:x", "0:1:3:log", "-1:1:3:log", "1:2:3:lin", "inf", "1:2:1"] {
            let e = parse_values(bad).unwrap_err();
            assert_eq!(e.item, "--values", "{bad}: {e}");
        }
    }

    #[test]
    fn labels_use_few_digits_but_stay_distinct() {
        assert_eq!(format_sig(47.3000000001, 4), "47.3");
        assert_eq!(format_sig(1e-5, 3), "1e-5");
        assert_eq!(format_sig(1.5e-5, 3), "1.5e-5");
        assert_eq!(format_sig(2.0, 3), "2");
        assert_eq!(format_sig(-0.125, 3), "-0.125");
        let l = value_labels(&[1.0, 1.0001, 1.0002]);
        assert_eq!(l, ["1", "1.0001", "1.0002"]);
    }

    #[test]
    fn thinning_keeps_the_ends() {
        assert_eq!(thin(5, 12), vec![0, 1, 2, 3, 4]);
        let t = thin(200, 12);
        assert_eq!(t.len(), 12);
        assert_eq!((t[0], t[11]), (0, 199));
        assert!(t.windows(2).all(|w| w[0] < w[1]));
    }
}
