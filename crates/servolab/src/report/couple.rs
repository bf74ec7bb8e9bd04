//! The coupled-vs-independent study as the front ends show it: the linearization of a loop
//! ([`linearize_json`], [`linearize_text`]: `servolab linearize`), the workspace study and
//! the gear-ratio sweep ([`json`], [`text`], [`charts`], [`html`]: `servolab couple`).

use super::html;
use super::plot::{Chart, HLine, NamedChart, Series};
use crate::analysis::linearize::ClosedLoop;
use crate::analysis::Complex;
use crate::format::json_num;
use crate::study::couple::{CoupleStudy, PoseResult, Spread};
use nalgebra::DMatrix;
use serde_json::{json, Value};

/// Row-major nested lists.
fn matrix(m: &DMatrix<f64>) -> Value {
    Value::Array((0..m.nrows()).map(|r| Value::Array((0..m.ncols()).map(|c| json_num(m[(r, c)])).collect())).collect())
}

/// `[re, im]`.
fn complex(l: &Complex) -> Value {
    json!([json_num(l.re), json_num(l.im)])
}

fn complexes(v: &[Complex]) -> Value {
    Value::Array(v.iter().map(complex).collect())
}

/// `a ± bi` with 4 significant digits.
fn fmt_c(l: &Complex) -> String {
    let re = crate::format::format_sig(l.re, 4);
    if l.im == 0.0 {
        re
    } else {
        format!("{re} {} {}i", if l.im < 0.0 { "−" } else { "+" }, crate::format::format_sig(l.im.abs(), 4))
    }
}

/// `servolab linearize --json`: `states`, `inputs`, `A`, `B` (row-major), `B_disturbance`,
/// `B_rate` (the reference rate's), `eigenvalues` and `independent_poles` (every joint's
/// designed poles, joint after joint, `[re, im]`), `independent_poles_per_joint`,
/// `min_damping_ratio`, `least_damped`, `max_pole_shift` [1/s], `max_relative_pole_shift`,
/// `stable`, `pairs` (`joint` 1-based, `designed`, `coupled`), `at`, `x0`, `u0`, `tau0`,
/// `r0`, `controller`.
pub fn linearize_json(cl: &ClosedLoop, controller: &str, at: &[f64]) -> Value {
    let l = &cl.linear;
    let flat: Vec<Complex> = cl.independent_poles.iter().flatten().copied().collect();
    let pairs: Vec<Value> = cl
        .pairs
        .iter()
        .map(|(k, p, e)| json!({"joint": k + 1, "designed": complex(p), "coupled": complex(e)}))
        .collect();
    let nums = |v: &[f64]| Value::Array(v.iter().map(|&x| json_num(x)).collect());
    json!({
        "controller": controller,
        "at": nums(at),
        "states": l.states,
        "inputs": l.inputs,
        "A": matrix(&l.a),
        "B": matrix(&l.b),
        "B_disturbance": matrix(&l.b_d),
        "B_rate": matrix(&cl.b_rate),
        "eigenvalues": complexes(&cl.eigenvalues),
        "independent_poles": complexes(&flat),
        "independent_poles_per_joint": Value::Array(cl.independent_poles.iter().map(|p| complexes(p)).collect()),
        "min_damping_ratio": json_num(cl.min_damping_ratio),
        "least_damped": complex(&cl.least_damped),
        "max_pole_shift": json_num(cl.max_pole_shift),
        "max_relative_pole_shift": json_num(cl.max_relative_pole_shift),
        "stable": cl.stable,
        "pairs": pairs,
        "x0": nums(&l.x0),
        "u0": nums(&l.u0),
        "tau0": nums(&l.tau0),
        "r0": nums(&cl.r0),
    })
}

/// `servolab linearize`: the designed poles beside the coupled eigenvalues, per joint, then
/// the extra eigenvalues, the worst damping ratio and the shifts; A's size and where the
/// matrices are (`--json`).
pub fn linearize_text(cl: &ClosedLoop, title: &str) -> String {
    let mut s = format!(
        "{title}: closed loop linearized, {} states ({}), {} inputs\n\n",
        cl.linear.states.len(),
        summarize_states(&cl.linear.states),
        cl.linear.inputs.len()
    );
    s += &format!(
        "{:>2}  {:<22} {:<22} {:>10} {:>8} {:>8}\n",
        "#", "designed pole", "coupled eigenvalue", "shift", "ζ des", "ζ cpl"
    );
    let mut paired = vec![false; cl.eigenvalues.len()];
    for (k, p, e) in &cl.pairs {
        if let Some(i) = cl.eigenvalues.iter().enumerate().position(|(i, x)| !paired[i] && x == e) {
            paired[i] = true;
        }
        s += &format!(
            "{:>2}  {:<22} {:<22} {:>10} {:>8.4} {:>8.4}\n",
            k + 1,
            fmt_c(p),
            fmt_c(e),
            crate::format::format_sig((e - p).norm(), 3),
            crate::analysis::linearize::damping_ratio(*p),
            crate::analysis::linearize::damping_ratio(*e)
        );
    }
    for (i, e) in cl.eigenvalues.iter().enumerate().filter(|(i, _)| !paired[*i]) {
        let _ = i;
        s += &format!(
            "{:>2}  {:<22} {:<22} {:>10} {:>8} {:>8.4}\n",
            "-",
            "(none: not designed)",
            fmt_c(e),
            "-",
            "-",
            crate::analysis::linearize::damping_ratio(*e)
        );
    }
    s += &format!(
        "\nworst damping ratio {:.4} (at {}); largest pole shift {} 1/s ({:.2} % of the designed pole); {}\n",
        cl.min_damping_ratio,
        fmt_c(&cl.least_damped),
        crate::format::format_sig(cl.max_pole_shift, 4),
        100.0 * cl.max_relative_pole_shift,
        if cl.stable { "stable" } else { "UNSTABLE" }
    );
    s += "designed: the roots of each joint's J_eff s² + (B_eff + K K_d) s + K K_p (· s + K K_i for a PID); \
          coupled: the eigenvalues of A. --json prints A, B and the rest.\n";
    s
}

/// `q[…] ×6, qd[…] ×6, …`: the kinds of states and their counts.
fn summarize_states(states: &[String]) -> String {
    let mut kinds: Vec<(String, usize)> = Vec::new();
    for s in states {
        let kind = s.split('[').next().unwrap_or(s).to_string();
        match kinds.iter_mut().find(|(k, _)| *k == kind) {
            Some((_, c)) => *c += 1,
            None => kinds.push((kind, 1)),
        }
    }
    kinds.iter().map(|(k, c)| format!("{k} ×{c}")).collect::<Vec<_>>().join(", ")
}

fn spread(s: &Spread) -> Value {
    json!({"min": json_num(s.min), "median": json_num(s.median), "max": json_num(s.max)})
}

fn pose(p: &PoseResult) -> Value {
    json!({
        "q": p.q,
        "min_damping_ratio": json_num(p.min_damping_ratio),
        "least_damped": complex(&p.least_damped),
        "max_pole_shift": json_num(p.max_pole_shift),
        "max_relative_pole_shift": json_num(p.max_relative_pole_shift),
        "stable": p.stable,
    })
}

/// `servolab couple --json`: `model`, `controller`, `omega`, `zeta`, `samples`, `seed`, `at`;
/// `nominal` (the loop at `at`: `eigenvalues`, `independent_poles`, `min_damping_ratio`,
/// `max_pole_shift`, `max_relative_pole_shift`, `stable`); `min_damping_ratio`,
/// `max_pole_shift`, `max_relative_pole_shift` (each `{min, median, max}` over the poses);
/// `unstable` (a count); `least_damped` (up to five poses); `gear_sweep` (per gear ratio:
/// `gear_ratio`, `min_damping_ratio`, `max_pole_shift`, `max_relative_pole_shift`, `stable`,
/// `eigenvalues`, `independent_poles`).
pub fn json(s: &CoupleStudy) -> Value {
    let o = &s.options;
    let n = &s.nominal;
    let flat: Vec<Complex> = n.independent_poles.iter().flatten().copied().collect();
    let gear: Vec<Value> = s
        .gear
        .iter()
        .map(|g| {
            json!({
                "gear_ratio": g.gear_ratio,
                "min_damping_ratio": json_num(g.pose.min_damping_ratio),
                "max_pole_shift": json_num(g.pose.max_pole_shift),
                "max_relative_pole_shift": json_num(g.max_relative_pole_shift),
                "stable": g.pose.stable,
                "eigenvalues": complexes(&g.eigenvalues),
                "independent_poles": complexes(&g.independent_poles),
            })
        })
        .collect();
    json!({
        "model": s.model,
        "controller": o.kind.name(),
        "omega": o.omega,
        "zeta": o.zeta,
        "samples": o.samples,
        "seed": o.seed,
        "at": s.at,
        "nominal": {
            "eigenvalues": complexes(&n.eigenvalues),
            "independent_poles": complexes(&flat),
            "min_damping_ratio": json_num(n.min_damping_ratio),
            "max_pole_shift": json_num(n.max_pole_shift),
            "max_relative_pole_shift": json_num(n.max_relative_pole_shift),
            "stable": n.stable,
        },
        "min_damping_ratio": spread(&s.damping),
        "max_pole_shift": spread(&s.shift),
        "max_relative_pole_shift": spread(&s.relative_shift),
        "unstable": s.unstable,
        "least_damped": Value::Array(s.least_damped.iter().map(|&i| pose(&s.poses[i])).collect()),
        "gear_sweep": gear,
    })
}

fn q_text(q: &[f64]) -> String {
    q.iter().map(|x| format!("{x:.3}")).collect::<Vec<_>>().join(", ")
}

/// `servolab couple`: the workspace spread, the least damped poses, the gear-ratio sweep.
pub fn text(s: &CoupleStudy) -> String {
    let o = &s.options;
    let mut t = format!(
        "{}: {} on every joint, designed for ζ = {}, ω = {} rad/s (J_eff at the workspace mean); coupled loop \
         linearized at {} random poses (seed {})\n\n",
        s.model,
        o.kind.name().to_uppercase(),
        o.zeta,
        o.omega,
        o.samples,
        o.seed
    );
    t += &format!("{:<34} {:>10} {:>10} {:>10}\n", "over the workspace", "min", "median", "max");
    for (name, sp) in [
        ("worst damping ratio", &s.damping),
        ("largest pole shift [1/s]", &s.shift),
        ("largest relative pole shift", &s.relative_shift),
    ] {
        t += &format!("{name:<34} {:>10.4} {:>10.4} {:>10.4}\n", sp.min, sp.median, sp.max);
    }
    t += &format!("unstable poses: {} of {}\n\nleast damped poses:\n", s.unstable, s.poses.len());
    for &i in &s.least_damped {
        let p = &s.poses[i];
        t += &format!(
            "  ζ = {:.4} at {} (shift {:.2} %{})  q = [{}]\n",
            p.min_damping_ratio,
            fmt_c(&p.least_damped),
            100.0 * p.max_relative_pole_shift,
            if p.stable { "" } else { ", UNSTABLE" },
            q_text(&p.q)
        );
    }
    t += &format!(
        "\ngear-ratio sweep at q = [{}], re-tuned for the same ζ, ω at each N:\n{:>8} {:>12} {:>14} {:>14} {:>8}\n",
        q_text(&s.at),
        "N",
        "worst ζ",
        "shift [1/s]",
        "shift [%]",
        "stable"
    );
    for g in &s.gear {
        t += &format!(
            "{:>8} {:>12.4} {:>14.4} {:>14.2} {:>8}\n",
            g.gear_ratio,
            g.pose.min_damping_ratio,
            g.pose.max_pole_shift,
            100.0 * g.max_relative_pole_shift,
            if g.pose.stable { "yes" } else { "NO" }
        );
    }
    t += "\nshift: the largest distance from a designed pole (each joint alone, J_eff at the workspace mean) to \
          its paired eigenvalue of the coupled loop, relative to the pole's size in %.\n";
    t
}

/// Small crosses (`x`) or diamonds at each point, as a series of segments separated by gaps.
fn glyphs(label: &str, points: &[Complex], size: (f64, f64), diamond: bool, dashed: bool) -> Series {
    let (mut x, mut y) = (Vec::new(), Vec::new());
    let (dx, dy) = size;
    for p in points {
        if diamond {
            for (a, b) in [(0.0, dy), (dx, 0.0), (0.0, -dy), (-dx, 0.0), (0.0, dy)] {
                x.push(p.re + a);
                y.push(p.im + b);
            }
        } else {
            // the crosses a little larger, to show through the diamonds they sit under
            let (dx, dy) = (1.5 * dx, 1.5 * dy);
            x.extend([p.re - dx, p.re + dx, f64::NAN, p.re - dx, p.re + dx]);
            y.extend([p.im - dy, p.im + dy, f64::NAN, p.im + dy, p.im - dy]);
        }
        x.push(f64::NAN);
        y.push(f64::NAN);
    }
    Series { label: label.into(), x, y, dashed }
}

/// The glyph size: 1.2 % of the span of the points on each axis.
fn glyph_size(points: &[Complex]) -> (f64, f64) {
    let span = |f: fn(&Complex) -> f64| {
        let (lo, hi) = points
            .iter()
            .map(f)
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
        if hi > lo {
            hi - lo
        } else {
            1.0
        }
    };
    (0.012 * span(|c| c.re), 0.012 * span(|c| c.im).max(0.3 * span(|c| c.re)))
}

/// The complex plane of one loop: designed poles (crosses) and coupled eigenvalues (diamonds).
pub fn pole_chart(title: &str, designed: &[Complex], coupled: &[Complex]) -> Chart {
    let all: Vec<Complex> = designed.iter().chain(coupled).copied().collect();
    let size = glyph_size(&all);
    Chart {
        title: title.into(),
        x_label: "real part Re λ [1/s]".into(),
        y_label: "imaginary part Im λ [1/s]".into(),
        series: vec![
            glyphs("designed (each joint alone)", designed, size, false, false),
            glyphs("coupled (linearized robot)", coupled, size, true, false),
        ],
        hlines: vec![HLine { y: 0.0, label: String::new() }],
        pad_x: true,
        ..Chart::default()
    }
}

/// The charts of `couple`: the coupled eigenvalues against the designed ones at the pose
/// with the model's own drives, and at the sweep's smallest and largest gear ratio; the worst
/// damping ratio and the relative pole shift against the gear ratio (log N).
pub fn charts(s: &CoupleStudy) -> Vec<NamedChart> {
    let n = &s.nominal;
    let designed: Vec<Complex> = n.independent_poles.iter().flatten().copied().collect();
    let mut out = vec![NamedChart {
        stem: "poles".into(),
        caption: "Coupled eigenvalues (diamonds) against each joint's designed poles (crosses), at the study's \
                  pose with the model's own drives."
            .into(),
        what: "poles".into(),
        chart: pole_chart(&format!("{}: coupled vs designed poles", s.model), &designed, &n.eigenvalues),
    }];
    for (stem, g) in [("poles_gear_min", s.gear.first()), ("poles_gear_max", s.gear.last())] {
        if let Some(g) = g {
            out.push(NamedChart {
                stem: stem.into(),
                caption: format!("The same at gear ratio N = {} on every drive (re-tuned).", g.gear_ratio),
                what: stem.replace('_', " "),
                chart: pole_chart(
                    &format!("{}: coupled vs designed poles, N = {}", s.model, g.gear_ratio),
                    &g.independent_poles,
                    &g.eigenvalues,
                ),
            });
        }
    }
    let x: Vec<f64> = s.gear.iter().map(|g| g.gear_ratio).collect();
    out.push(NamedChart {
        stem: "damping_vs_gear".into(),
        caption: "The coupled loop's worst damping ratio against the gear ratio, beside the designed ζ.".into(),
        what: "damping vs gear ratio".into(),
        chart: Chart {
            title: format!("{}: worst damping ratio vs gear ratio", s.model),
            x_label: "gear ratio N".into(),
            y_label: "worst damping ratio ζ".into(),
            series: vec![Series {
                label: "coupled loop".into(),
                x: x.clone(),
                y: s.gear.iter().map(|g| g.pose.min_damping_ratio).collect(),
                dashed: false,
            }],
            hlines: vec![HLine { y: s.options.zeta, label: format!("designed ζ = {}", s.options.zeta) }],
            log_x: true,
            ..Chart::default()
        },
    });
    out.push(NamedChart {
        stem: "shift_vs_gear".into(),
        caption: "The largest pole shift, relative to the designed pole, against the gear ratio.".into(),
        what: "shift vs gear ratio".into(),
        chart: Chart {
            title: format!("{}: largest relative pole shift vs gear ratio", s.model),
            x_label: "gear ratio N".into(),
            y_label: "|λ_coupled − λ_designed| / |λ_designed|".into(),
            series: vec![Series {
                label: "largest over the poles".into(),
                x,
                y: s.gear.iter().map(|g| g.max_relative_pole_shift).collect(),
                dashed: false,
            }],
            log_x: true,
            log_y: true,
            ..Chart::default()
        },
    });
    out
}

/// The report: the text's numbers as tables, and the charts.
pub fn html(s: &CoupleStudy) -> Result<String, String> {
    let charts = charts(s);
    let mut figures = Vec::new();
    for c in &charts {
        figures.push(html::Figure { caption: c.caption.clone(), svg: c.chart.svg()? });
    }
    let row = |name: &str, sp: &Spread| {
        vec![name.to_string(), format!("{:.4}", sp.min), format!("{:.4}", sp.median), format!("{:.4}", sp.max)]
    };
    let workspace = html::Table {
        caption: format!("Over {} random poses (seed {}).", s.options.samples, s.options.seed),
        headers: vec!["".into(), "min".into(), "median".into(), "max".into()],
        rows: vec![
            row("worst damping ratio", &s.damping),
            row("largest pole shift [1/s]", &s.shift),
            row("largest relative pole shift", &s.relative_shift),
        ],
    };
    let gear = html::Table {
        caption: format!("Gear-ratio sweep at q = [{}].", q_text(&s.at)),
        headers: vec!["N".into(), "worst ζ".into(), "shift [1/s]".into(), "shift [%]".into(), "stable".into()],
        rows: s
            .gear
            .iter()
            .map(|g| {
                vec![
                    format!("{}", g.gear_ratio),
                    format!("{:.4}", g.pose.min_damping_ratio),
                    format!("{:.4}", g.pose.max_pole_shift),
                    format!("{:.2}", 100.0 * g.max_relative_pole_shift),
                    if g.pose.stable { "yes".into() } else { "no".into() },
                ]
            })
            .collect(),
    };
    let report = html::Report {
        title: format!("{}: coupled vs independent joints", s.model),
        subtitle: format!(
            "{} designed for ζ = {}, ω = {} rad/s",
            s.options.kind.name().to_uppercase(),
            s.options.zeta,
            s.options.omega
        ),
        sections: vec![html::Section {
            heading: "Coupled loop against the independent-joint design".into(),
            paragraphs: vec![text(s)],
            tables: vec![workspace, gear],
            figures,
        }],
    };
    Ok(report.render())
}
