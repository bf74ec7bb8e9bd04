//! A Monte-Carlo study's results as the front ends present them: the spread tables as text,
//! `summary.json` (a sweep's, with the distributions, the seed and the `spread`), the
//! histograms of the key metrics and the HTML report. The runs come from
//! [`study::monte_carlo`](crate::study::monte_carlo) through the sweep; the per-variant
//! parts (tables, family plots) are [`report::sweep`](super::sweep)'s.

use super::html::{Figure, Report, Section, Table};
use super::plot::{self, Chart, NamedChart, Series, VLine};
use super::sweep;
use crate::format::{file_safe, format_sig};
use crate::sim::Setup;
use crate::study::monte_carlo::{self as mc, Distribution, JointSpread, Stats};
use crate::study::sweep::{SweepCounts, Variant, VariantResult};
use serde_json::{json, Map, Value};

/// The metrics drawn as histograms, by [`mc::METRICS`] key.
pub const HISTOGRAM_METRICS: [&str; 3] = ["ess_abs", "overshoot", "peak_voltage"];

/// The drawn values of the study's parameters, from its results (one per variant, in order).
pub fn drawn(params: &[(String, Distribution)], results: &[VariantResult]) -> Vec<(String, Vec<f64>)> {
    let variants: Vec<Variant> = results.iter().map(|r| r.variant.clone()).collect();
    mc::drawn_values(params, &variants)
}

/// A distribution as JSON: `{"kind": "normal", "mean", "sd"}` or `{"kind": "uniform", "lo",
/// "hi"}`.
pub fn distribution_json(d: &Distribution) -> Value {
    match *d {
        Distribution::Normal { mean, sd } => json!({"kind": "normal", "mean": mean, "sd": sd}),
        Distribution::Uniform { lo, hi } => json!({"kind": "uniform", "lo": lo, "hi": hi}),
    }
}

/// Statistics as JSON (`count, mean, sd, min, p5, p50, p95, max`), `null` for none.
pub fn stats_json(s: Option<&Stats>) -> Value {
    s.map_or(Value::Null, |s| serde_json::to_value(s).unwrap_or(Value::Null))
}

/// One joint's spread as JSON: `joint` (1-based), `name`, `status` (`{settled, not-settled,
/// oscillating, failed, invalid}` counts), `linear` (`{stable, unstable}`: the variants whose
/// linear loop is, by the Routh–Hurwitz check) and `metrics` (`{KEY: stats or null}` per
/// [`mc::METRICS`] entry).
pub fn spread_json(s: &JointSpread, name: &str) -> Value {
    let mut status = Map::new();
    for (k, n) in &s.status {
        status.insert(k.to_string(), json!(n));
    }
    let mut metrics = Map::new();
    for (k, st) in &s.metrics {
        metrics.insert(k.to_string(), stats_json(st.as_ref()));
    }
    let (stable, unstable) = s.linear_stable;
    json!({
        "joint": s.joint + 1, "name": name, "status": status,
        "linear": {"stable": stable, "unstable": unstable}, "metrics": metrics,
    })
}

/// summary.json of a Monte-Carlo study of `base`: [`sweep::summary_json`] (its `params`
/// entries give every drawn value as `values`, in variant order) with, per parameter, its
/// `distribution`, `spec` and the `drawn` values' statistics; and `study: "monte-carlo"`,
/// `samples`, `seed` and `spread` (one [`spread_json`] per joint of interest). A large
/// study's file is written with [`summary_head`] and [`sweep::write_summary`] instead.
pub fn summary_json(
    base: &Setup,
    results: &[VariantResult],
    params: &[(String, Distribution)],
    seed: u64,
    joints: &[usize],
    plotted: &[usize],
) -> Value {
    let mut summary = summary_head(base, results, params, seed, joints);
    summary["runs"] = sweep::runs_json(results, plotted);
    summary
}

/// [`summary_json`] without its runs (`runs` null in its place: [`sweep::write_summary`]
/// fills it as it writes).
pub fn summary_head(
    base: &Setup,
    results: &[VariantResult],
    params: &[(String, Distribution)],
    seed: u64,
    joints: &[usize],
) -> Value {
    let values = drawn(params, results);
    let mut summary = sweep::summary_head(base, results, &values, joints);
    if let Some(Value::Array(entries)) = summary.get_mut("params") {
        for (e, ((_, d), (_, v))) in entries.iter_mut().zip(params.iter().zip(&values)) {
            e["distribution"] = distribution_json(d);
            e["spec"] = json!(d.spec());
            e["drawn"] = stats_json(Stats::of(v).as_ref());
        }
    }
    summary["study"] = json!("monte-carlo");
    summary["samples"] = json!(results.len());
    summary["seed"] = json!(seed);
    summary["spread"] = joints
        .iter()
        .map(|&j| spread_json(&mc::spread(results, j), &base.model.joint(j).name))
        .collect::<Vec<_>>()
        .into();
    summary
}

/// The design warnings of the finished variants as lines to print, for a study whose variants
/// all differ: one line per joint and kind of warning (`joint 1 'shoulder': voltage`), the
/// first variant's text with the variants that have that kind (all, up to 10 listed, or a
/// count), instead of one line per variant for numbers that differ in each.
pub fn warning_lines(results: &[VariantResult]) -> Vec<String> {
    let ran = SweepCounts::of(results).ran;
    // (kind, first text, distinct texts, variants)
    let mut kinds: Vec<(String, String, usize, Vec<usize>)> = Vec::new();
    for (w, which) in crate::study::sweep::grouped_warnings(results) {
        let kind = w.splitn(3, ": ").take(2).collect::<Vec<_>>().join(": ");
        match kinds.iter_mut().find(|(k, ..)| *k == kind) {
            Some((_, _, texts, v)) => {
                *texts += 1;
                v.extend(which);
            }
            None => kinds.push((kind, w, 1, which)),
        }
    }
    kinds
        .into_iter()
        .map(|(_, first, texts, mut which)| {
            which.sort_unstable();
            which.dedup();
            let listed = if which.len() == ran && ran > 1 {
                format!("all {ran} variants")
            } else if which.len() <= 10 {
                crate::study::sweep::variants_text(&which, ran)
            } else {
                format!("{} of {ran} variants", which.len())
            };
            if texts == 1 {
                format!("{first} ({listed})")
            } else {
                format!("{first} (variant {}; with other numbers in {listed})", which[0] + 1)
            }
        })
        .collect()
}

/// `v` to 4 significant digits, or `-`.
fn num(v: f64) -> String {
    if v.is_finite() {
        format_sig(v, 4)
    } else {
        "-".into()
    }
}

/// The counts of a joint's spread, for a reader: `18 settled, 2 failed` (the zero counts
/// left out; `none finished` when all are), and `; linear loop unstable in 11 of 30` when
/// the design's Routh–Hurwitz check fails for some.
pub fn status_text(s: &JointSpread) -> String {
    let parts: Vec<String> = s.status.iter().filter(|(_, n)| *n > 0).map(|(k, n)| format!("{n} {k}")).collect();
    let mut text = if parts.is_empty() { "none finished".into() } else { parts.join(", ") };
    let (stable, unstable) = s.linear_stable;
    if unstable > 0 {
        text += &format!("; linear loop unstable (Routh) in {unstable} of {}", stable + unstable);
    }
    text
}

const STATS_HEADERS: [&str; 8] = ["n", "mean", "sd", "min", "p5", "p50", "p95", "max"];

/// The cells of one metric's statistics (all `-` but n = 0 for none).
fn stats_cells(s: Option<&Stats>) -> [String; 8] {
    match s {
        Some(s) => {
            [s.count.to_string(), num(s.mean), num(s.sd), num(s.min), num(s.p5), num(s.p50), num(s.p95), num(s.max)]
        }
        None => std::array::from_fn(|k| if k == 0 { "0".into() } else { "-".into() }),
    }
}

/// The printed spread of joint `s.joint` (named `name`): a `joint N 'NAME': …` line with the
/// counts by status, then one row per metric (n, mean, sd, min, p5, p50, p95, max).
pub fn spread_text(s: &JointSpread, name: &str) -> String {
    let mut out = format!("joint {} '{name}': {}\n", s.joint + 1, status_text(s));
    let w = mc::METRICS.iter().map(|m| m.label.chars().count()).max().unwrap_or(10);
    out += &format!("  {:<w$}", "metric");
    for h in STATS_HEADERS {
        out += &format!(" {h:>10}");
    }
    out += "\n";
    for m in &mc::METRICS {
        out += &format!("  {:<w$}", m.label);
        for c in stats_cells(s.stats(m.key)) {
            out += &format!(" {c:>10}");
        }
        out += "\n";
    }
    out
}

/// The drawn parameters, one line each: `controller.kd ~ N(40, 4²): drawn mean 40.02, sd
/// 3.98, 27.1 … 52.9`.
pub fn params_text(params: &[(String, Distribution)], results: &[VariantResult]) -> String {
    params
        .iter()
        .zip(drawn(params, results))
        .map(|((k, d), (_, v))| {
            let s = Stats::of(&v);
            let drawn = s.map_or("nothing drawn".to_string(), |s| {
                format!("drawn mean {}, sd {}, {} … {}", num(s.mean), num(s.sd), num(s.min), num(s.max))
            });
            format!("  {k} ~ {}: {drawn}\n", d.text())
        })
        .collect()
}

/// What the study varied, for titles: `controller.kd ~ N(40, 4²) × payload.mass ~ U[0, 2)`.
pub fn distributions_text(params: &[(String, Distribution)]) -> String {
    params.iter().map(|(k, d)| format!("{k} ~ {}", d.text())).collect::<Vec<_>>().join(" \u{d7} ")
}

/// Sturges' bin count for `n` values, ⌈log₂ n⌉ + 1 (Sturges, JASA 21, 1926), within 5 … 40.
pub fn bins(n: usize) -> usize {
    let k = (n.max(1) as f64).log2().ceil() as usize + 1;
    k.clamp(5, 40)
}

/// A histogram of `values` (finite ones) as a line chart: the outline of [`bins`] equal bins
/// from the smallest to the largest value, with dotted lines at the 5th, 50th and 95th
/// percentiles. `None` for fewer than two values or when they are all the same (nothing to
/// draw: the statistics say it).
pub fn histogram(title: &str, x_label: &str, values: &[f64]) -> Option<Chart> {
    let s = Stats::of(values)?;
    if s.count < 2 || s.min == s.max {
        return None;
    }
    let k = bins(s.count);
    let (lo, width) = (s.min, (s.max - s.min) / k as f64);
    let mut counts = vec![0usize; k];
    for &v in values.iter().filter(|v| v.is_finite()) {
        let b = (((v - lo) / width) as usize).min(k - 1);
        counts[b] += 1;
    }
    let (mut x, mut y) = (vec![lo], vec![0.0]);
    for (b, &c) in counts.iter().enumerate() {
        let (a, e) = (lo + b as f64 * width, lo + (b + 1) as f64 * width);
        x.extend([a, e]);
        y.extend([c as f64, c as f64]);
    }
    x.push(lo + k as f64 * width);
    y.push(0.0);
    let label = format!("{} variants, {k} bins", s.count);
    Some(Chart {
        title: title.to_string(),
        x_label: x_label.to_string(),
        y_label: "variants per bin".into(),
        series: vec![Series { label, x, y, dashed: false }],
        vlines: vec![
            VLine { x: s.p5, label: "p5".into() },
            VLine { x: s.p50, label: "median".into() },
            VLine { x: s.p95, label: "p95".into() },
        ],
        ..Chart::default()
    })
}

/// The histograms of joint `j` (0-based, named `name`): one per [`HISTOGRAM_METRICS`] entry
/// with at least two values (`hist_KEY_NAME`).
pub fn histograms(results: &[VariantResult], j: usize, name: &str) -> Vec<NamedChart> {
    let joint = plot::joint_label(j, name);
    HISTOGRAM_METRICS
        .iter()
        .filter_map(|key| mc::metric(key))
        .filter_map(|m| {
            let values = mc::metric_values(results, j, m.of);
            let title = format!("{} over the completed variants, {joint}", m.label);
            histogram(&title, m.label, &values).map(|chart| NamedChart {
                stem: format!("hist_{}_{}", m.key, file_safe(name)),
                caption: format!("{name} — histogram of {} over the completed variants", m.label),
                what: format!("histogram {} {name}", m.key),
                chart,
            })
        })
        .collect()
}

/// The family charts of joint `j` (0-based, named `name`) over the `plotted` variants
/// ([`sweep::family_charts`] with the drawn values as the parameters; its charts against K_i
/// left out), each run labelled
/// `#N: key = value, …` (the keys' last parts, the values to 4 digits; `, diverged at … s`):
/// short enough for the legend, and the number finds the run in the tables.
pub fn family_charts(
    results: &[VariantResult],
    plotted: &[usize],
    params: &[(String, Distribution)],
    j: usize,
    name: &str,
) -> Vec<NamedChart> {
    let values = drawn(params, results);
    // the runs the family draws, in its order (sweep::family_charts' filter)
    let labels: Vec<String> = plotted
        .iter()
        .filter(|&&i| results[i].finished())
        .filter_map(|&i| match &results[i].outcome {
            Ok((_, out, rows)) if rows.get(j).is_some() => {
                let v = &results[i].variant;
                let parts: Vec<String> =
                    v.params.iter().map(|(k, x)| format!("{} = {}", short_key(k), format_sig(*x, 4))).collect();
                let failed = out
                    .failure
                    .as_ref()
                    .map_or(String::new(), |f| format!(", diverged at {} s", format_sig(f.time, 3)));
                Some(format!("#{}: {}{failed}", i + 1, parts.join(", ")))
            }
            _ => None,
        })
        .collect();
    // the per-run families only: a K_i family's charts against K_i join the runs that share
    // the other keys' values, which drawn values never do
    let mut charts: Vec<NamedChart> = sweep::family_charts(results, plotted, &values, j, name)
        .into_iter()
        .filter(|c| c.stem.starts_with("family_"))
        .collect();
    for c in &mut charts {
        for (series, label) in c.chart.series.iter_mut().zip(&labels) {
            series.label = label.clone();
        }
    }
    charts
}

/// A key's last part, for legends: `payload.mass` → `mass`, `drives.gear_ratio[2]` →
/// `gear_ratio[2]`.
fn short_key(key: &str) -> &str {
    let base_end = key.find('[').unwrap_or(key.len());
    let start = key[..base_end].rfind('.').map_or(0, |k| k + 1);
    &key[start..]
}

/// The report of a Monte-Carlo study of `base`: a "Spread" section (the distributions and
/// what was drawn, per joint of interest its spread table and its `histograms` figures),
/// then the sweep's sections ([`sweep::report_of`]: every run's metrics, failures and
/// warnings, the `families` figures of the plotted runs; `shown` is
/// [`sweep::shown`]'s count).
#[allow(clippy::too_many_arguments)]
pub fn report(
    base: &Setup,
    results: &[VariantResult],
    params: &[(String, Distribution)],
    seed: u64,
    joints: &[usize],
    histograms: Vec<(usize, Vec<Figure>)>,
    families: Vec<(usize, Vec<Figure>)>,
    shown: usize,
) -> Report {
    report_streamed(base, results, params, seed, joints, histograms, families, shown).into_report()
}

/// [`report`], streamed ([`sweep::StreamedReport`]: the tables of every sample made row by
/// row as it is written).
#[allow(clippy::too_many_arguments)]
pub fn report_streamed<'a>(
    base: &Setup,
    results: &'a [VariantResult],
    params: &[(String, Distribution)],
    seed: u64,
    joints: &[usize],
    histograms: Vec<(usize, Vec<Figure>)>,
    families: Vec<(usize, Vec<Figure>)>,
    shown: usize,
) -> sweep::StreamedReport<'a> {
    let values = drawn(params, results);
    let varied = format!("{} (seed {seed})", distributions_text(params));
    let mut r = sweep::report_of_streamed(base, results, &values, &varied, joints, families, shown);
    r.insert_first(spread_section(base, results, params, seed, joints, histograms, &values));
    let c = SweepCounts::of(results);
    if let Some(s) = r.report.sections.get_mut(1) {
        s.heading = "Every sample".into();
    }
    r.report.title = format!("servolab montecarlo — {}", base.name);
    r.report.subtitle =
        format!("{} samples of {}, model {}", c.variants, distributions_text(params), base.model.name());
    r
}

/// The report's first section: the spread of the drawn values and of each joint's metrics,
/// with the histograms.
fn spread_section(
    base: &Setup,
    results: &[VariantResult],
    params: &[(String, Distribution)],
    seed: u64,
    joints: &[usize],
    histograms: Vec<(usize, Vec<Figure>)>,
    values: &[(String, Vec<f64>)],
) -> Section {
    let c = SweepCounts::of(results);
    let mut paragraphs = Vec::new();
    if c.interrupted() {
        paragraphs.push(format!(
            "INTERRUPTED (Ctrl-C): {} of the {} samples finished; the statistics are over those.",
            c.finished, c.variants
        ));
    }
    paragraphs.push(format!(
        "{} samples of scenario {} drawn with seed {seed}: {}. Each variant's values come from its own \
         generator, seeded from the seed and the variant's number, so the same seed gives the same \
         variants.",
        c.variants,
        base.name,
        distributions_text(params)
    ));
    paragraphs.push(
        "The statistics of each metric are over the completed runs that have it (n); sd with n − 1; \
         percentiles interpolate linearly between order statistics (numpy's default)."
            .into(),
    );
    let mut tables = vec![Table {
        caption: "The drawn values".into(),
        headers: ["key", "distribution"].iter().chain(&STATS_HEADERS).map(|h| h.to_string()).collect(),
        rows: params
            .iter()
            .zip(values)
            .map(|((k, d), (_, v))| {
                let mut row = vec![k.clone(), d.text()];
                row.extend(stats_cells(Stats::of(v).as_ref()));
                row
            })
            .collect(),
    }];
    let mut figures = Vec::new();
    let mut hist = histograms;
    for &j in joints {
        let s = mc::spread(results, j);
        let name = &base.model.joint(j).name;
        tables.push(Table {
            caption: format!("Joint {} — {name}: {}", j + 1, status_text(&s)),
            headers: std::iter::once("metric").chain(STATS_HEADERS).map(|h| h.to_string()).collect(),
            rows: mc::METRICS
                .iter()
                .map(|m| {
                    let mut row = vec![m.label.to_string()];
                    row.extend(stats_cells(s.stats(m.key)));
                    row
                })
                .collect(),
        });
        if let Some(k) = hist.iter().position(|(jj, _)| *jj == j) {
            figures.extend(hist.swap_remove(k).1);
        }
    }
    Section { heading: "Spread".into(), paragraphs, tables, figures }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn histogram_counts_every_value_once() {
        let v: Vec<f64> = (0..100).map(|k| k as f64).collect();
        let c = histogram("t", "x", &v).unwrap();
        // Sturges: ⌈log₂ 100⌉ + 1 = 8 bins; the outline's plateaus hold the counts
        assert_eq!(bins(100), 8);
        let s = &c.series[0];
        let total: f64 = s.y.iter().skip(1).step_by(2).sum();
        assert_eq!(total, 100.0);
        assert_eq!((s.x[0], *s.x.last().unwrap()), (0.0, 99.0));
        assert!(histogram("t", "x", &[1.0]).is_none());
        assert!(histogram("t", "x", &[2.0, 2.0, 2.0]).is_none());
    }
}
