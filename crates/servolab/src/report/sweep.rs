//! A sweep's results as the front ends present them: the printed table per joint, the
//! family charts (every plotted run of one joint on one chart), `summary.json` and the HTML
//! report. The runs come from [`study::sweep`](crate::study::sweep); everything here
//! returns values and the caller writes the files.

use super::html::{Figure, Report, Section, Table};
use super::plot::{self, Chart, NamedChart};
use super::run::variant_run_json;
use crate::format::{file_safe, format_sig};
use crate::sim::{Failure, RunOutput, Setup, Trace};
use crate::study::sweep::{finished, SweepCounts, Variant, VariantResult, VariantSetup};
use crate::study::JointSummary;
use serde::ser::{Serialize, SerializeMap, SerializeSeq, Serializer};
use serde_json::{json, Map, Value};

/// Most runs drawn in one family plot (the plots' palette has 10 colours); a larger sweep
/// shows this many, evenly chosen ([`thin`](crate::study::sweep::thin)), the first and last
/// included.
pub const MAX_SERIES: usize = 10;

/// One-line status of a variant: `ok`, `diverged at t = … s (…)`, `invalid: …`.
pub fn status(r: &VariantResult) -> String {
    match &r.outcome {
        Ok((_, out, _)) => out.failure.as_ref().map_or_else(|| "ok".to_string(), diverged),
        Err(e) => format!("invalid: {e}"),
    }
}

fn diverged(f: &Failure) -> String {
    let joint = f.joint.map_or(String::new(), |j| format!("joint {}, ", j + 1));
    format!("diverged at t = {:.4} s ({joint}{}: {})", f.time, f.quantity, f.cause)
}

/// The params as a JSON object `{key: value}`.
fn params_json(v: &Variant) -> Value {
    let mut m = Map::new();
    for (k, x) in &v.params {
        m.insert(k.clone(), json!(x));
    }
    Value::Object(m)
}

/// summary.json's entry for variant `i` (0-based; `variant` is 1-based, the table's `#`):
/// the run's [`run_json`] object with `variant`, `params`, `error`, `warnings` and `plotted`,
/// or, for a variant that could not run, the same keys with `completed: false`, `error` and
/// no joints.
pub fn variant_json(i: usize, r: &VariantResult, plotted: bool) -> Value {
    let v = &r.variant;
    let mut obj = match &r.outcome {
        Ok((s, out, rows)) => {
            let mut o = variant_run_json(&v.label, s, out, rows);
            if let Value::Object(m) = &mut o {
                m.insert("error".into(), Value::Null);
                m.insert("warnings".into(), json!(s.warnings));
            }
            o
        }
        Err(e) => json!({
            "name": v.label, "completed": false, "failure": Value::Null, "error": e,
            "warnings": [], "joints": [],
        }),
    };
    if let Value::Object(m) = &mut obj {
        m.insert("variant".into(), json!(i + 1));
        m.insert("params".into(), params_json(v));
        m.insert("plotted".into(), json!(plotted));
    }
    obj
}

/// summary.json of a sweep of `base`: the parameters, the counts ([`SweepCounts`]), the
/// joints of interest (1-based), one [`variant_json`] per finished variant (`plotted`: the
/// indices drawn in the family plots, ascending) and, when the sweep was interrupted, the
/// `unfinished` variants. A large sweep's file is written with [`summary_head`] and
/// [`write_summary`] instead, never held whole.
pub fn summary_json(
    base: &Setup,
    results: &[VariantResult],
    params: &[(String, Vec<f64>)],
    joints: &[usize],
    plotted: &[usize],
) -> Value {
    let mut summary = summary_head(base, results, params, joints);
    summary["runs"] = runs_json(results, plotted);
    summary
}

/// [`summary_json`] without its runs: every key, `runs` null in its place (which
/// [`write_summary`] fills as it writes).
pub fn summary_head(base: &Setup, results: &[VariantResult], params: &[(String, Vec<f64>)], joints: &[usize]) -> Value {
    let c = SweepCounts::of(results);
    let mut summary = json!({
        "scenario": base.name,
        "params": params.iter().map(|(k, v)| json!({"key": k, "values": v})).collect::<Vec<_>>(),
        "variants": c.variants,
        "interrupted": c.interrupted(),
        "finished": c.finished,
        "completed": c.completed,
        "diverged": c.diverged(),
        "invalid": c.invalid(),
        "joints": joints.iter().map(|j| j + 1).collect::<Vec<_>>(),
        "runs": Value::Null,
    });
    if c.interrupted() {
        summary["unfinished"] = results
            .iter()
            .enumerate()
            .filter(|(_, r)| !r.finished())
            .map(|(i, r)| json!({"variant": i + 1, "name": r.variant.label, "params": params_json(&r.variant)}))
            .collect();
    }
    summary
}

/// summary.json's `runs`: one [`variant_json`] per finished variant.
pub fn runs_json(results: &[VariantResult], plotted: &[usize]) -> Value {
    finished(results).map(|(i, r)| variant_json(i, r, plotted.binary_search(&i).is_ok())).collect()
}

/// Writes `head` ([`summary_head`], or a study's built on it as
/// [`monte_carlo::summary_head`](super::monte_carlo::summary_head)) to `w` as pretty JSON with
/// its `runs` filled, each finished variant's [`variant_json`] made, written and dropped in
/// turn: byte for byte `serde_json::to_writer_pretty` of the whole [`summary_json`], holding
/// one variant's object at a time (1000 variants of a 200-joint chain: a 0.17 GB text).
///
/// Errors: `w`'s.
pub fn write_summary(
    w: &mut dyn std::io::Write,
    head: &Value,
    results: &[VariantResult],
    plotted: &[usize],
) -> serde_json::Result<()> {
    serde_json::to_writer_pretty(w, &StreamedSummary { head, runs: Runs { results, plotted } })
}

/// A summary head whose `runs` is serialized from the results as it goes.
struct StreamedSummary<'a> {
    head: &'a Value,
    runs: Runs<'a>,
}

/// The `runs` of a summary, serialized one variant at a time.
struct Runs<'a> {
    results: &'a [VariantResult],
    plotted: &'a [usize],
}

impl Serialize for StreamedSummary<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let Value::Object(head) = self.head else { return self.head.serialize(s) };
        // the head's own key order (sorted, or insertion with `preserve_order`): `runs` is
        // where summary_json has it
        let mut map = s.serialize_map(Some(head.len()))?;
        for (k, v) in head {
            if k == "runs" {
                map.serialize_entry(k, &self.runs)?;
            } else {
                map.serialize_entry(k, v)?;
            }
        }
        map.end()
    }
}

impl Serialize for Runs<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(None)?;
        for (i, r) in finished(self.results) {
            seq.serialize_element(&variant_json(i, r, self.plotted.binary_search(&i).is_ok()))?;
        }
        seq.end()
    }
}

/// `v` for a table cell, or `-`.
fn cell(v: Option<f64>, unit: &str) -> String {
    match v {
        Some(v) if v.is_finite() => format!("{}{unit}", format_sig(v, 4)),
        _ => "-".into(),
    }
}

/// The cells of one joint's summary: the gains, overshoot, rise, settling, e_ss, peak
/// command (all `-` for a variant that did not run).
fn metrics(rows: Option<&JointSummary>) -> [String; 8] {
    match rows {
        Some(r) => [
            cell(Some(r.kp), ""),
            cell(Some(r.kd), ""),
            cell(Some(r.ki), ""),
            cell(r.overshoot, "%"),
            cell(r.rise_time, "s"),
            cell(r.settling_time, "s"),
            if r.ess_simulated.is_finite() { format!("{:.3e}", r.ess_simulated) } else { "-".into() },
            format!("{:.2}", r.peak_voltage),
        ],
        None => std::array::from_fn(|_| "-".to_string()),
    }
}

const METRIC_HEADERS: [&str; 8] = ["kp", "kd", "ki", "overshoot", "rise", "settling", "e_ss [rad]", "peak u"];

/// The printed table for joint `j` (0-based, named `name`): a `joint N 'NAME':` line, the
/// header, one row per finished variant with its parameters, metrics and [`status`].
pub fn table_text(results: &[VariantResult], params: &[(String, Vec<f64>)], j: usize, name: &str) -> String {
    let widths: Vec<usize> = params.iter().map(|(k, _)| k.chars().count().max(10)).collect();
    let mut s = format!("joint {} '{name}':\n{:>5}", j + 1, "#");
    for ((k, _), w) in params.iter().zip(&widths) {
        s += &format!(" {k:>w$}");
    }
    for h in METRIC_HEADERS {
        s += &format!(" {h:>10}");
    }
    s += "  status\n";
    for (i, r) in finished(results) {
        s += &format!("{:>5}", i + 1);
        for ((_, x), w) in r.variant.params.iter().zip(&widths) {
            s += &format!(" {:>w$}", format_sig(*x, 6));
        }
        let row = r.outcome.as_ref().ok().and_then(|(_, _, rows)| rows.get(j));
        for m in metrics(row) {
            s += &format!(" {m:>10}");
        }
        s += &format!("  {}\n", joint_status(r, j));
    }
    s
}

/// The status cell of variant `r`'s joint `j`: the joint's [`JointStatus`](crate::study::JointStatus)
/// (`settled`, `not-settled`, `oscillating`) when the run completed, else the variant's
/// [`status`] (`diverged at …`, `invalid: …`).
pub fn joint_status(r: &VariantResult, j: usize) -> String {
    match &r.outcome {
        Ok((_, out, rows)) if out.failure.is_none() => {
            rows.get(j).map_or_else(|| status(r), |row| row.status.as_str().to_string())
        }
        _ => status(r),
    }
}

/// What the plots and the report say about thinning.
fn shown_note(shown: usize, total: usize) -> String {
    if shown < total {
        format!(" ({shown} of {total} runs shown, evenly chosen)")
    } else {
        String::new()
    }
}

/// The swept keys, for titles: `controller.ki`, `controller.kd × controller.ki`.
pub fn keys_text(params: &[(String, Vec<f64>)]) -> String {
    params.iter().map(|(k, _)| k.as_str()).collect::<Vec<_>>().join(" × ")
}

/// How many of the `plotted` variants the family plots draw: those that finished and ran.
pub fn shown(results: &[VariantResult], plotted: &[usize]) -> usize {
    plotted.iter().filter(|&&i| results[i].finished() && results[i].outcome.is_ok()).count()
}

/// One gain of a joint's summary.
type GainOf = fn(&JointSummary) -> f64;

/// The family charts of joint `j` (0-based, named `name`): the position (`family_q_NAME`),
/// the tracking error (`family_error_NAME`) and the command (`family_voltage_NAME`) of every
/// `plotted` variant that finished and ran, one series each (the position chart adds the
/// reference once); none when no such variant. A series is labelled with its variant, the
/// gains a swept key changed without naming them (`controller.tune.*`), and its divergence.
pub fn family_charts(
    results: &[VariantResult],
    plotted: &[usize],
    params: &[(String, Vec<f64>)],
    j: usize,
    name: &str,
) -> Vec<NamedChart> {
    let ran: Vec<(&VariantResult, &VariantSetup, &RunOutput, &JointSummary)> = plotted
        .iter()
        .filter(|&&i| results[i].finished())
        .filter_map(|&i| match &results[i].outcome {
            Ok((s, out, rows)) => rows.get(j).map(|row| (&results[i], s, out, row)),
            Err(_) => None,
        })
        .collect();
    let Some(&(_, first_setup, _, first_row)) = ran.first() else { return Vec::new() };
    // gains that a swept key changes without naming them (controller.tune.*), in the legend
    let gains: [(&str, &str, GainOf); 3] = [("kp", "K_p", |r| r.kp), ("kd", "K_d", |r| r.kd), ("ki", "K_i", |r| r.ki)];
    let varying: Vec<(&str, GainOf)> = gains
        .iter()
        .filter(|(key, _, g)| {
            !params.iter().any(|(k, _)| k == &format!("controller.{key}"))
                && ran.iter().any(|(_, _, _, row)| g(row) != g(first_row))
        })
        .map(|&(_, name, g)| (name, g))
        .collect();
    // The Routh bound of a K_i family (K_p, K_d the same in every run): its value, when
    // every plotted run's design has the same one.
    let ki_family = params.iter().any(|(k, _)| is_ki_key(k) && key_applies_to(k, j, name));
    let bound = |s: &VariantSetup| routh_bound(s, j);
    let ki_max = bound(first_setup).filter(|b| {
        ki_family
            && b.is_finite()
            && ran.iter().all(|(_, s, _, _)| bound(s).is_some_and(|x| (x - b).abs() <= 1e-9 * b.abs()))
    });
    let runs: Vec<(String, &Trace)> = ran
        .iter()
        .map(|(r, _, out, row)| {
            // "K_i = 94.6 (bound/5)" says a K_i margin: the margin's own key is left out.
            let mut parts: Vec<String> = r
                .variant
                .params
                .iter()
                .filter(|(k, _)| !(ki_max.is_some() && k.starts_with("controller.tune.ki_margin")))
                .map(|(k, x)| short_param(k, *x))
                .collect();
            if ki_max.is_some() && !parts.iter().any(|p| p.starts_with("K_i")) {
                parts.insert(0, format!("K_i = {}", format_sig(row.ki, 3)));
            }
            parts.extend(
                varying
                    .iter()
                    .filter(|(name, _)| !(ki_max.is_some() && *name == "K_i"))
                    .map(|(name, g)| format!("{name} = {}", format_sig(g(row), 3))),
            );
            let mut label = parts.join(", ");
            if let Some(b) = ki_max {
                let ratio = row.ki / b;
                // at the bound the PID's closed loop has a pole pair on the imaginary axis
                label += &if ratio <= 0.0 {
                    String::new()
                } else if (ratio - 1.0).abs() <= 1e-9 {
                    " (= bound: marginal)".to_string()
                } else if ratio > 1.0 {
                    format!(" ({} \u{d7} bound: unstable)", format_sig(ratio, 2))
                } else {
                    format!(" (bound/{})", format_sig(1.0 / ratio, 3))
                };
            }
            if let Some(f) = &out.failure {
                label += &format!(", diverged at {} s", format_sig(f.time, 3));
            }
            (label, &out.trace)
        })
        .collect();
    let note = shown_note(runs.len(), finished(results).count());
    let keys = short_keys(params);
    let joint = plot::joint_label(j, name);
    let bound_note = ki_max.map_or(String::new(), |b| format!("; Routh bound K_i,max = {}", format_sig(b, 3)));
    let response = plot::response_title(first_setup.reference);
    let mut charts: Vec<NamedChart> =
        [("q", "q", response), ("error", "error", "Tracking error"), ("voltage", "command", "Actuator command")]
            .into_iter()
            .map(|(file, signal, what)| NamedChart {
                stem: format!("family_{file}_{}", file_safe(name)),
                caption: format!("{name} — {what} for each {}{note}{bound_note}", keys_text(params)),
                what: format!("family {file} {name}"),
                chart: plot::family(&format!("{what}, {joint}, as {keys} varies{note}{bound_note}"), &runs, j, signal),
            })
            .collect();
    if let Some(b) = ki_max {
        charts.push(NamedChart {
            stem: format!("ki_peak_voltage_{}", file_safe(name)),
            caption: format!("{name} — peak |u| of every variant against K_i, the Routh bound marked"),
            what: format!("K_i peak voltage {name}"),
            chart: ki_chart(results, j, &joint, b),
        });
        charts.push(NamedChart {
            stem: format!("ki_residual_error_{}", file_safe(name)),
            caption: format!(
                "{name} — largest |e| over the last quarter of each run against K_i, the Routh bound marked"
            ),
            what: format!("K_i residual error {name}"),
            chart: ki_error_chart(results, j, &joint, b),
        });
    }
    charts
}

/// A K_i family's metric chart: the peak |command| (summary `peak_voltage`) of joint `j` in
/// every finished variant whose loop has the Routh bound `bound`, against its K_i, one
/// line per combination of the other swept keys; a vertical line at K_i,max and the drive's
/// limit as a horizontal one. K_i on a logarithmic axis when it spans a decade or more.
pub fn ki_chart(results: &[VariantResult], j: usize, joint: &str, bound: f64) -> Chart {
    let (series, markers, unit, limit) = ki_series(results, j, bound, |row, _| row.peak_voltage);
    let b = format_sig(bound, 3);
    Chart {
        title: format!("Peak command against K_i, {joint}; Routh bound K_i,max = {b}"),
        y_label: format!("peak |u| [{unit}]"),
        hlines: limit
            .map(|l| plot::HLine { y: l.abs(), label: format!("limit {} {unit}", l.abs()) })
            .into_iter()
            .collect(),
        ..ki_frame(series, markers, bound)
    }
}

/// The same for the oscillation a K_i leaves: the largest |e| of joint `j` over the last
/// quarter of each run (a variant whose trace was not kept is left out), on a logarithmic
/// axis — small where the loop settles, the size of the limit cycle past the bound.
pub fn ki_error_chart(results: &[VariantResult], j: usize, joint: &str, bound: f64) -> Chart {
    let late = |_: &JointSummary, t: &Trace| -> f64 {
        let (Some(&t0), Some(&t1)) = (t.time.first(), t.time.last()) else { return f64::NAN };
        let from = t0 + 0.75 * (t1 - t0);
        let e = t.error.get(j).map_or(&[][..], Vec::as_slice);
        t.time.iter().zip(e).filter(|(t, _)| **t >= from).map(|(_, e)| e.abs()).fold(f64::NAN, f64::max)
    };
    let (series, markers, _, _) = ki_series(results, j, bound, late);
    let b = format_sig(bound, 3);
    Chart {
        title: format!("Residual error against K_i, {joint}; Routh bound K_i,max = {b}"),
        y_label: "largest |e| over the last quarter of the run [rad]".into(),
        log_y: true,
        ..ki_frame(series, markers, bound)
    }
}

/// The axes of a K_i metric chart: K_i (logarithmic when it spans a decade), the bound's line.
fn ki_frame(series: Vec<plot::Series>, markers: Vec<plot::Marker>, bound: f64) -> Chart {
    let ki: Vec<f64> = series.iter().flat_map(|s| s.x.iter().copied()).chain([bound]).collect();
    let (lo, hi) = ki.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
    Chart {
        x_label: "integral gain K_i".into(),
        series,
        vlines: vec![plot::VLine { x: bound, label: format!("Routh bound K_i,max = {}", format_sig(bound, 3)) }],
        markers,
        log_x: lo > 0.0 && hi >= 10.0 * lo,
        ..Chart::default()
    }
}

/// Series (sorted by K_i, one per combination of the other swept keys), markers, the command
/// unit and limit of `metric(row, trace)` of joint `j` over the finished variants whose
/// loop has the Routh bound `bound`; non-finite metrics are left out.
fn ki_series(
    results: &[VariantResult],
    j: usize,
    bound: f64,
    metric: impl Fn(&JointSummary, &Trace) -> f64,
) -> (Vec<plot::Series>, Vec<plot::Marker>, String, Option<f64>) {
    let same_bound = |s: &VariantSetup| routh_bound(s, j).is_some_and(|b| (b - bound).abs() <= 1e-9 * bound);
    // (other keys' legend, [(K_i, metric)])
    let mut lines: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    let mut unit = String::from("V");
    let mut limit = None;
    for (_, r) in finished(results) {
        let Ok((s, out, rows)) = &r.outcome else { continue };
        let Some(row) = rows.get(j).filter(|_| same_bound(s)) else { continue };
        if let Some(u) = out.trace.command_unit.get(j).filter(|u| !u.is_empty()) {
            unit = u.clone();
        }
        limit = limit.or(out.trace.command_limit.get(j).copied().flatten().filter(|l| l.is_finite()));
        let y = metric(row, &out.trace);
        if !y.is_finite() {
            continue;
        }
        let others: Vec<String> =
            r.variant.params.iter().filter(|(k, _)| !is_ki_key(k)).map(|(k, x)| short_param(k, *x)).collect();
        let label = others.join(", ");
        match lines.iter_mut().find(|(l, _)| *l == label) {
            Some((_, pts)) => pts.push((row.ki, y)),
            None => lines.push((label, vec![(row.ki, y)])),
        }
    }
    let mut markers = Vec::new();
    let series = lines
        .into_iter()
        .map(|(label, mut pts)| {
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            markers.extend(pts.iter().map(|&(x, y)| plot::Marker { x, y, label: String::new() }));
            plot::Series {
                label: if label.is_empty() { "each variant".into() } else { label },
                x: pts.iter().map(|p| p.0).collect(),
                y: pts.iter().map(|p| p.1).collect(),
                dashed: false,
            }
        })
        .collect();
    (series, markers, unit, limit)
}

/// The Routh–Hurwitz bound K_i,max = (B + K K_d) K_p / J of joint `j`'s loop in `s`, tuned
/// or given ([`VariantSetup::ki_max`], from [`linear_checks`](crate::study::linear_checks):
/// the design's, or the given gains' on J_eff's mean).
fn routh_bound(s: &VariantSetup, j: usize) -> Option<f64> {
    s.ki_max.get(j).copied().flatten()
}

/// Whether a swept key sets K_i (directly or through its margin below the Routh bound).
fn is_ki_key(key: &str) -> bool {
    let base = key.split('[').next().unwrap_or(key);
    base == "controller.ki" || base == "controller.tune.ki_margin"
}

/// Whether `key` applies to joint `j` (0-based) named `name`: a key without `[N]`, or one
/// whose N is the joint's number (1-based) or its name.
fn key_applies_to(key: &str, j: usize, name: &str) -> bool {
    match key.split_once('[') {
        None => true,
        Some((_, rest)) => {
            let n = rest.trim_end_matches(']').trim();
            n == name || n.parse::<usize>().is_ok_and(|n| n == j + 1)
        }
    }
}

/// A swept key as a legend or title says it: the symbol for the controller's keys (`K_i`,
/// `ζ`, `ω`), else the key's last part (`drives.gear_ratio[2]` → `gear_ratio[2]`).
fn short_key(key: &str) -> String {
    let (base, index) = match key.find('[') {
        Some(k) => (&key[..k], &key[k..]),
        None => (key, ""),
    };
    let sym = match base {
        "controller.kp" => "K_p",
        "controller.kd" => "K_d",
        "controller.ki" => "K_i",
        "controller.tune.zeta" => "\u{3b6}",
        "controller.tune.omega" => "\u{3c9}",
        _ => base.rsplit('.').next().unwrap_or(base),
    };
    format!("{sym}{index}")
}

/// One swept value for a legend: `K_i = 94.6`, `ζ = 0.7`, `ω = 30 rad/s`, `ki_margin = 5`.
fn short_param(key: &str, x: f64) -> String {
    let unit = if key.starts_with("controller.tune.omega") { " rad/s" } else { "" };
    format!("{} = {}{unit}", short_key(key), format_sig(x, 4))
}

/// The swept keys, short, for titles: `K_i`, `K_d × ki_margin`.
fn short_keys(params: &[(String, Vec<f64>)]) -> String {
    params.iter().map(|(k, _)| short_key(k)).collect::<Vec<_>>().join(" \u{d7} ")
}

/// The report of a sweep of `base`: what was swept, every run's metrics per joint of
/// interest, the failures and design warnings, and per joint its family `figures` (as
/// [`family_charts`] gives them); `shown` is [`shown`]'s count.
pub fn report(
    base: &Setup,
    results: &[VariantResult],
    params: &[(String, Vec<f64>)],
    joints: &[usize],
    figures: Vec<(usize, Vec<Figure>)>,
    shown: usize,
) -> Report {
    report_of(base, results, params, &varied_text(params), joints, figures, shown)
}

/// What a grid varies: `controller.kd over 5 values from 0.1 to 0.5`, joined by ` × `.
fn varied_text(params: &[(String, Vec<f64>)]) -> String {
    params
        .iter()
        .map(|(k, v)| {
            format!("{k} over {} values from {} to {}", v.len(), format_sig(v[0], 4), format_sig(v[v.len() - 1], 4))
        })
        .collect::<Vec<_>>()
        .join(" × ")
}

/// [`report`] with what was varied said by `varied` (`controller.kd over 5 values from 0.1
/// to 0.5`), for a study whose variants are not a grid (a Monte-Carlo study's draws).
pub fn report_of(
    base: &Setup,
    results: &[VariantResult],
    params: &[(String, Vec<f64>)],
    varied: &str,
    joints: &[usize],
    figures: Vec<(usize, Vec<Figure>)>,
    shown: usize,
) -> Report {
    report_of_streamed(base, results, params, varied, joints, figures, shown).into_report()
}

/// A study's report whose tables of every run (one per joint of interest, a row per finished
/// variant: 200 joints of 1000 variants are 3.4 million cells) are made row by row as it is
/// written ([`write_to`](Self::write_to)), never held whole.
pub struct StreamedReport<'a> {
    /// The report, those tables' rows left empty.
    pub report: Report,
    results: &'a [VariantResult],
    joints: Vec<usize>,
    /// The number of the tables before the first of every run's.
    tables_before: usize,
}

impl StreamedReport<'_> {
    /// Writes the report's HTML to `w` ([`Report::write_to`]): the bytes of
    /// [`report`]`(…).render()`.
    ///
    /// Errors: `w`'s.
    pub fn write_to(&self, w: &mut dyn std::io::Write) -> std::io::Result<()> {
        let rows = |no: usize| -> Option<Box<dyn Iterator<Item = Vec<String>> + '_>> {
            let k = no.checked_sub(self.tables_before + 1)?;
            let &j = self.joints.get(k)?;
            Some(Box::new(run_rows(self.results, j)))
        };
        self.report.write_to(w, &rows)
    }

    /// The whole report, the rows of every run in their tables.
    pub fn into_report(mut self) -> Report {
        for (k, t) in self.report.sections.iter_mut().flat_map(|s| s.tables.iter_mut()).enumerate() {
            if let Some(&j) = k.checked_sub(self.tables_before).and_then(|k| self.joints.get(k)) {
                t.rows = run_rows(self.results, j).collect();
            }
        }
        self.report
    }

    /// Puts `section` first (a study's own summary before the sweep's), keeping the rows in
    /// their tables.
    pub fn insert_first(&mut self, section: Section) {
        self.tables_before += section.tables.len();
        self.report.sections.insert(0, section);
    }
}

/// [`report`], streamed ([`StreamedReport`]).
pub fn report_streamed<'a>(
    base: &Setup,
    results: &'a [VariantResult],
    params: &[(String, Vec<f64>)],
    joints: &[usize],
    figures: Vec<(usize, Vec<Figure>)>,
    shown: usize,
) -> StreamedReport<'a> {
    report_of_streamed(base, results, params, &varied_text(params), joints, figures, shown)
}

/// [`report_of`], streamed ([`StreamedReport`]).
pub fn report_of_streamed<'a>(
    base: &Setup,
    results: &'a [VariantResult],
    params: &[(String, Vec<f64>)],
    varied: &str,
    joints: &[usize],
    figures: Vec<(usize, Vec<Figure>)>,
    shown: usize,
) -> StreamedReport<'a> {
    let report = report_parts(base, results, params, varied, joints, figures, shown);
    StreamedReport { report, results, joints: joints.to_vec(), tables_before: 0 }
}

/// The rows of joint `j`'s table of every run: per finished variant its number, parameters,
/// [`metrics`] (units dropped) and [`joint_status`].
fn run_rows(results: &[VariantResult], j: usize) -> impl Iterator<Item = Vec<String>> + '_ {
    finished(results).map(move |(i, r)| {
        let mut row = vec![(i + 1).to_string()];
        row.extend(r.variant.params.iter().map(|(_, x)| format_sig(*x, 6)));
        let js = r.outcome.as_ref().ok().and_then(|(_, _, rows)| rows.get(j));
        row.extend(metrics(js).into_iter().map(|c| c.trim_end_matches(['%', 's']).to_string()));
        row.push(joint_status(r, j));
        row
    })
}

/// [`report_of`], the tables of every run (the first `joints.len()` tables) left empty (their
/// rows: [`run_rows`]).
fn report_parts(
    base: &Setup,
    results: &[VariantResult],
    params: &[(String, Vec<f64>)],
    varied: &str,
    joints: &[usize],
    figures: Vec<(usize, Vec<Figure>)>,
    shown: usize,
) -> Report {
    let c = SweepCounts::of(results);
    let (total, n) = (c.variants, c.finished);
    let mut paragraphs = Vec::new();
    if n < total {
        paragraphs.push(format!(
            "INTERRUPTED (Ctrl-C): {n} of the {total} variants finished; the others were not run or were stopped \
             part-way, and are left out of everything below."
        ));
    }
    paragraphs.push(format!(
        "{n} variants of scenario {} (model {}), {}: {} completed, {} diverged, {} could not run.",
        base.name,
        base.model.name(),
        varied,
        c.completed,
        c.diverged(),
        c.invalid()
    ));
    let sim = &base.simulation;
    paragraphs.push(format!(
        "Each run: {} s with {} (dt {} s), control {}.",
        sim.duration,
        sim.integrator.name(),
        sim.dt,
        sim.control_period.map_or("at every integrator step".to_string(), |p| format!("at {:.1} Hz", 1.0 / p))
    ));
    if shown < n {
        paragraphs.push(format!("The plots show {shown} of the {n} runs, evenly chosen in variant order."));
    }
    let mut headers: Vec<String> = vec!["#".into()];
    headers.extend(params.iter().map(|(k, _)| k.clone()));
    headers.extend(
        ["K_p", "K_d", "K_i", "overshoot [%]", "rise [s]", "settling [s]", "e_ss [rad]", "peak command", "status"]
            .iter()
            .map(|h| h.to_string()),
    );
    let tables = joints
        .iter()
        .map(|&j| Table {
            caption: format!("Joint {} — {}: every run", j + 1, base.model.joint(j).name),
            headers: headers.clone(),
            rows: Vec::new(), // run_rows(results, j), as the report is written
        })
        .collect();
    let mut sections = vec![Section { heading: "Sweep".into(), paragraphs, tables, figures: Vec::new() }];
    let failed: Vec<(usize, &VariantResult)> = finished(results).filter(|(_, r)| !r.completed()).collect();
    let warned = crate::study::sweep::grouped_warnings(results);
    let ran = c.ran;
    if !failed.is_empty() || !warned.is_empty() {
        let mut tables = Vec::new();
        if !failed.is_empty() {
            tables.push(Table {
                caption: "Variants that diverged or could not run".into(),
                headers: vec!["#".into(), "variant".into(), "what happened".into()],
                rows: failed
                    .iter()
                    .map(|(i, r)| vec![(i + 1).to_string(), r.variant.label.clone(), status(r)])
                    .collect(),
            });
        }
        if !warned.is_empty() {
            tables.push(Table {
                caption: "Design warnings of the loops the variants run, each once".into(),
                headers: vec!["warning".into(), "variants".into()],
                rows: warned
                    .iter()
                    .map(|(w, which)| vec![w.clone(), crate::study::sweep::variants_text(which, ran)])
                    .collect(),
            });
        }
        let paragraphs = if failed.is_empty() {
            Vec::new()
        } else {
            vec![format!(
                "{} of {n} variants did not complete. A diverged run is a result (its trace up to the failure is \
                 plotted when chosen); an invalid one never ran.",
                failed.len()
            )]
        };
        sections.push(Section { heading: "Failures and warnings".into(), paragraphs, tables, figures: Vec::new() });
    }
    for (j, figs) in figures {
        sections.push(Section {
            heading: format!("Joint {} — {}", j + 1, base.model.joint(j).name),
            paragraphs: Vec::new(),
            tables: Vec::new(),
            figures: figs,
        });
    }
    Report {
        title: format!("servolab sweep — {}", base.name),
        subtitle: format!("{} over {total} variants, model {}", keys_text(params), base.model.name()),
        sections,
    }
}
