//! The demo: the lecture's study on the Puma 560, with no input files — what `servolab demo`
//! prints and writes.
//!
//! 1. the independent-joint model (J_eff, rotor share, B_eff, K per joint);
//! 2. the PD design of the shoulder at ζ = 1 and its predictions;
//! 3. PD regulation under gravity: e_ss predicted vs simulated;
//! 4. PID removing it;
//! 5. a large move: the voltage saturates, the linear prediction no longer holds;
//! 6. a slow vs a fast move: the disturbance d_k grows with speed and the error with it;
//! 7. the lecture's sweeps of K_d and K_i on the shoulder;
//! 8. tracking a fast move: PID vs PD + gravity, feedforward and computed torque
//!    (examples/tracking.toml), at its speed and 2× and 4× as fast.

use crate::error::{Error, InputError};
use crate::report::html::{Figure, Report, Section, Table};
use crate::report::plot;
use crate::report::run::{run_json, summary_text};
use crate::scenario::{parse_scenario, Scenario};
use crate::sim::{RunOutput, Simulator};
use crate::study::{summarize, JointSummary};
use serde_json::json;

/// Why the demo could not be made (none of these happens with the built-in data: each is a
/// bug or a broken build, reported rather than a panic).
#[derive(Debug, thiserror::Error)]
pub enum DemoError {
    /// One of its scenarios did not resolve.
    #[error("demo scenario {title}: {source}")]
    Scenario {
        /// The study's title.
        title: &'static str,
        /// Why.
        source: Error,
    },
    /// The model, a design or a comparison refused its input.
    #[error(transparent)]
    Input(#[from] InputError),
    /// The library refused the model or a file.
    #[error(transparent)]
    Library(#[from] Error),
    /// The tracking comparison.
    #[error("demo tracking comparison: {0}")]
    Compare(#[from] crate::study::compare::CompareError),
    /// A chart could not be drawn.
    #[error("plot: {0}")]
    Plot(String),
    /// summary.json could not be written as text.
    #[error("summary.json: {0}")]
    Json(#[from] serde_json::Error),
}

/// What the demo made: the text it prints and its files (name in the output folder, contents),
/// report.html among them.
#[derive(Clone, Debug)]
pub struct DemoOutput {
    /// The report on the terminal.
    pub text: String,
    /// report.html, summary.json (every run, sweep variant and tracking run), each run's
    /// `NAME_trace.csv`, the SVG and PNG plots.
    pub files: Vec<(String, Vec<u8>)>,
}

const START: &str = "[0.0, 0.7853981633974483, -3.141592653589793, 0.0, 0.7853981633974483, 0.0]";

/// A Puma 560 scenario: `controller` and `reference` tables, duration.
fn scenario(name: &str, duration: f64, controller: &str, reference: &str) -> String {
    format!(
        r#"name = "{name}"
model = "builtin:puma560"
[simulation]
duration = {duration}
dt = 1e-4
integrator = "rk4"
control_rate = 1000.0
[initial]
q = {START}
{controller}
{reference}
"#
    )
}

/// The tracking comparison's scenario (section 8), the example file itself.
const TRACKING: &str = include_str!("../../../../examples/tracking.toml");

/// The speed factors the demo's tracking comparison adds to speed 1.
const TRACKING_SPEEDS: [f64; 2] = [2.0, 4.0];

const PD: &str = "[controller]\ntype = \"pd\"\n[controller.tune]\nomega = 40.0\n";
const PID: &str = "[controller]\ntype = \"pid\"\n[controller.tune]\nomega = 40.0\n";
const SMALL_STEP: &str =
    "[reference]\ntarget = [0.04, 0.8353981633974483, -3.091592653589793, 0.05, 0.8353981633974483, 0.05]\n";

struct Study {
    title: &'static str,
    text: String,
    scenario: Scenario,
    out: RunOutput,
    rows: Vec<JointSummary>,
}

fn study(title: &'static str, text: String) -> Result<Study, DemoError> {
    let scenario =
        parse_scenario(&text, std::path::Path::new(".")).map_err(|source| DemoError::Scenario { title, source })?;
    let out = Simulator::new(&scenario).run();
    let rows = summarize(&scenario, &out);
    Ok(Study { title, text, scenario, out, rows })
}

/// A study's title without its leading "N. " (the report numbers its sections itself).
fn unnumbered(title: &str) -> &str {
    match title.split_once(". ") {
        Some((n, rest)) if n.chars().all(|c| c.is_ascii_alphanumeric()) && n.len() <= 3 => rest,
        _ => title,
    }
}

/// Joint 2, the shoulder: the one the lecture's figures follow.
fn j2_index() -> usize {
    1
}

/// The finding of section 3: what PID leaves under Coulomb friction — the joint at rest off
/// the target since some time, its integral winding up at K_i N e against the static band.
fn pid_lesson(pid: &Study, pd_error: f64, k: usize) -> String {
    let (trace, e) = (&pid.out.trace, pid.rows[k].ess_simulated);
    let moving = trace.qd[k].iter().rposition(|&v| v != 0.0);
    let rest_since = match moving {
        Some(i) if i + 1 < trace.time.len() => format!("at rest since t = {:.3} s", trace.time[i + 1]),
        Some(_) => "still moving at the end".to_string(),
        None => "never moved".to_string(),
    };
    let ki = pid.scenario.controller.gains[k].ki;
    let gear = pid.scenario.actuators[k].actuator().linear().gear_ratio;
    format!(
        "PID shrinks it, but static friction holds the joint short of the target: joint {} ends {e:.1e} rad off \
         (PD: {pd_error:.1e}), {rest_since}; held there, its integral winds up only K_i N e = {:.2} V/s, so pushing \
         through the friction band takes seconds (stick-slip). The linear prediction, 0, assumes no Coulomb friction.",
        k + 1,
        (ki * gear * e).abs()
    )
}

fn max_abs_error(out: &RunOutput, k: usize) -> f64 {
    out.trace.error[k].iter().fold(0.0f64, |m, e| m.max(e.abs()))
}

/// The finding of section 8: each controller's largest error at speed 1, how many times
/// PID's is computed torque's, and what the faster runs do.
fn tracking_lesson(c: &crate::study::compare::Comparison) -> String {
    use crate::scenario::ControllerKind;
    let max_error = |kind, speed| {
        c.get(kind, speed).and_then(|r| r.outcome.as_ref().ok()).map_or(f64::NAN, |t| t.metrics.max_error)
    };
    let (pid, pdg, ff, ct) = (
        max_error(ControllerKind::Pid, 1.0),
        max_error(ControllerKind::PdGravity, 1.0),
        max_error(ControllerKind::Feedforward, 1.0),
        max_error(ControllerKind::ComputedTorque, 1.0),
    );
    let faster: Vec<String> = TRACKING_SPEEDS.iter().map(|&v| crate::study::compare::speed_finding(c, v)).collect();
    format!(
        "Model-based control tracks the fast move: PID's largest error {pid:.2e} rad, PD + gravity {pdg:.2e}, \
         feedforward {ff:.2e}, computed torque {ct:.2e} — {:.0}× smaller than PID's; {}.",
        pid / ct,
        faster.join("; ")
    )
}

/// Runs the demo: the independent-joint model and the shoulder's design, five runs (PD and PID
/// regulation, a saturating move, a slow and a fast move), the K_d and K_i sweeps and the
/// tracking comparison, with what the numbers say.
///
/// Errors: see [`DemoError`].
pub fn demo() -> Result<DemoOutput, DemoError> {
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    let mut text = String::from(
        "servolab demo — the lecture's study on the Puma 560 (built-in model: the Robotics Toolbox's data,\n\
         DC-motor drives; see the README for the sources and the assumed electrical constants)\n\n",
    );
    // 1–2: the independent-joint model and the design
    let puma = crate::model::load("builtin:puma560", &Default::default())?;
    text += &crate::report::joints::text(&crate::joint::survey(&puma, 1000, 1));
    text +=
        "\n1. PD/PID design of joint 2 (the shoulder) at ζ = 1, ω = 40 rad/s — what the linear theory predicts:\n\n";
    let design = crate::study::tune::JointDesignRequest::for_joint(&puma, 1, 40.0)?;
    let design_text = crate::report::tune::text(&crate::study::tune::design_joint(&design)?);
    text += &design_text;

    let studies = vec![
        study("2. PD regulation under gravity (small steps)", scenario("demo-pd", 1.0, PD, SMALL_STEP))?,
        study("3. PID shrinks the error to where static friction holds the joints", scenario("demo-pid", 2.0, PID, SMALL_STEP))?,
        study(
            "4. A large move saturates the drives (PD, 1 rad on joint 2)",
            scenario(
                "demo-large",
                1.5,
                PD,
                "[reference]\ntarget = [0.0, 1.7853981633974483, -3.141592653589793, 0.0, 0.7853981633974483, 0.0]\n",
            ),
        )?,
        study(
            "5a. A slow move (PID, quintic, 2 s)",
            scenario(
                "demo-slow",
                2.5,
                PID,
                "[reference]\ntype = \"quintic\"\nduration = 2.0\ntarget = [0.8, 1.3853981633974483, -2.541592653589793, 0.0, 0.7853981633974483, 0.0]\n",
            ),
        )?,
        study(
            "5b. The same move, fast (PID, quintic, 0.4 s)",
            scenario(
                "demo-fast",
                0.9,
                PID,
                "[reference]\ntype = \"quintic\"\nduration = 0.4\ntarget = [0.8, 1.3853981633974483, -2.541592653589793, 0.0, 0.7853981633974483, 0.0]\n",
            ),
        )?,
    ];

    // J_eff over the workspace, per joint
    let model = crate::model::load("builtin:puma560", &Default::default())?;
    let stats = crate::joint::inertia_stats(&model, &mut crate::Data::new(&model), 1000, 1);
    let range = plot::RangeChart {
        title: "J_eff = J_m + d_kk/N² over 1000 sampled configurations".into(),
        y_label: "J_eff [kg·m², motor side]".into(),
        categories: stats.iter().map(|s| format!("joint {}", s.joint + 1)).collect(),
        min: stats.iter().map(|s| s.min).collect(),
        mean: stats.iter().map(|s| s.mean).collect(),
        max: stats.iter().map(|s| s.max).collect(),
        log_y: true,
    };
    let range_svg = range.svg().map_err(DemoError::Plot)?;
    put(&mut files, "j_eff.svg", range_svg.as_bytes());
    put(&mut files, "j_eff.png", &range.png(900, 500).map_err(DemoError::Plot)?);
    let mut sections = vec![Section {
        heading: "The independent-joint model and the design".into(),
        paragraphs: design_text.lines().map(str::to_string).collect(),
        tables: Vec::new(),
        figures: vec![Figure { caption: "J_eff per joint: min, mean, max over the workspace".into(), svg: range_svg }],
    }];
    let mut runs = Vec::new();
    for s in &studies {
        text += &format!("\n{}\n", s.title);
        text += &summary_text(&s.rows);
        if let Some(f) = &s.out.failure {
            text += &format!("  the run STOPPED EARLY {f}\n");
        }
        // the run's trace beside its summary, as `servolab run` writes it
        let trace_file = format!("{}_trace.csv", s.scenario.name);
        put(&mut files, trace_file.as_str(), &s.out.trace.to_csv());
        let mut run = run_json(&s.scenario.name, &s.scenario, &s.out, &s.rows);
        run["trace"] = json!(trace_file);
        runs.push(run);
        let mut figures = Vec::new();
        for (kind, chart) in [
            ("step", crate::report::run::response_chart_with(&s.scenario, &s.out, 1, s.rows.get(1))),
            ("voltage", plot::command(&s.out.trace, 1)),
        ] {
            let svg = chart.svg().map_err(DemoError::Plot)?;
            let png = chart.png(900, 500).map_err(DemoError::Plot)?;
            let stem = format!("{}_{kind}_joint2", s.scenario.name);
            put(&mut files, format!("{stem}.svg"), svg.as_bytes());
            put(&mut files, format!("{stem}.png"), &png);
            figures.push(Figure { caption: format!("{} — joint 2 {kind}", s.title), svg });
        }
        sections.push(Section {
            heading: unnumbered(s.title).to_string(),
            paragraphs: vec![format!("Scenario (TOML):\n{}", s.text)],
            tables: vec![Table {
                caption: "Per joint: prediction and simulation".into(),
                headers: [
                    "joint",
                    "e_ss predicted",
                    "± friction",
                    "e_ss simulated",
                    "overshoot %",
                    "rise s",
                    "peak V",
                    "saturated",
                    "max |d_k| N·m",
                ]
                .iter()
                .map(|h| h.to_string())
                .collect(),
                rows: s
                    .rows
                    .iter()
                    .map(|r| {
                        vec![
                            r.joint.clone(),
                            format!("{:.4e}", r.ess_predicted),
                            format!("{:.3e}", r.ess_friction_bound),
                            format!("{:.4e}", r.ess_simulated),
                            r.overshoot.map_or("-".into(), |v| format!("{v:.2}")),
                            r.rise_time.map_or("-".into(), |v| format!("{v:.4}")),
                            format!("{:.2}", r.peak_voltage),
                            format!("{:.1} %", 100.0 * r.saturated_fraction),
                            format!("{:.2}", r.max_disturbance),
                        ]
                    })
                    .collect(),
            }]
            .into_iter()
            .chain(crate::report::run::inertia_range_table(
                &s.scenario,
                &crate::study::summary::tuned_inertia(&s.scenario),
                j2_index(),
            ))
            .collect(),
            figures,
        });
    }
    // 6–7: the lecture's sweeps on the shoulder — growing K_d (through ζ at fixed ω), growing K_i
    let sweeps = [
        (
            "6. Growing K_d (ζ = 0.2 … 3 at ω = 40 rad/s, PD): the oscillation dies, then the response turns sluggish",
            scenario("demo-kd", 0.6, PD, SMALL_STEP),
            "controller.tune.zeta",
            vec![0.2, 0.4, 0.7, 1.0, 2.0, 3.0],
        ),
        (
            "7. Growing K_i (PID, K_i from bound/20 to 2× the Routh–Hurwitz bound): the error goes, then oscillation, then instability held by the 40 V limit",
            scenario("demo-ki", 2.0, PID, SMALL_STEP),
            "controller.tune.ki_margin[2]",
            vec![20.0, 5.0, 2.0, 1.25, 0.8, 0.5],
        ),
    ];
    let mut sweep_json = Vec::new();
    for (title, text_s, key, values) in sweeps {
        let variants = crate::study::sweep::grid(&[(key.to_string(), values)]);
        let results = crate::study::sweep::run_sweep(&text_s, std::path::Path::new("."), &variants, &|| {});
        let mut runs_plot = Vec::new();
        let mut rows = Vec::new();
        let mut variants_json = Vec::new();
        text += &format!(
            "\n{title}\n  {:<36} {:>10} {:>10} {:>11} {:>10} {:>11} {:>11}\n",
            key, "K_d", "K_i", "overshoot", "rise", "settling", "e_ss"
        );
        for r in &results {
            match &r.outcome {
                Ok((setup, out, summary)) => {
                    let j = &summary[j2_index()];
                    let cells = [
                        r.variant.label.clone(),
                        format!("{:.4e}", j.kd),
                        format!("{:.4e}", j.ki),
                        j.overshoot.map_or("-".into(), |v| format!("{v:.2} %")),
                        j.rise_time.map_or("-".into(), |v| format!("{v:.4} s")),
                        j.settling_time.map_or("never".into(), |v| format!("{v:.4} s")),
                        format!("{:.3e}", j.ess_simulated),
                    ];
                    text += &format!(
                        "  {:<36} {:>10} {:>10} {:>11} {:>10} {:>11} {:>11}\n",
                        cells[0], cells[1], cells[2], cells[3], cells[4], cells[5], cells[6]
                    );
                    rows.push(cells.to_vec());
                    let mut v = crate::report::run::variant_run_json(&r.variant.label, setup, out, summary);
                    v["label"] = json!(r.variant.label);
                    variants_json.push(v);
                    // short legends with the value: "ζ = 0.7 (K_d = 0.0601)", "K_i = 94.6 (bound/5)"
                    let sig = crate::format::format_sig;
                    let ki_max = setup.ki_max[j2_index()].unwrap_or(f64::NAN);
                    let label = if key.ends_with("zeta") {
                        format!("ζ = {} (K_d = {})", sig(r.variant.params[0].1, 3), sig(j.kd, 3))
                    } else if j.ki >= ki_max {
                        format!("K_i = {} ({} × bound: unstable)", sig(j.ki, 3), sig(j.ki / ki_max, 2))
                    } else {
                        format!("K_i = {} (bound/{})", sig(j.ki, 3), sig(ki_max / j.ki, 3))
                    };
                    runs_plot.push((label, out));
                }
                Err(e) => text += &format!("  {:<36} could not run: {e}\n", r.variant.label),
            }
        }
        sweep_json.push(json!({"title": unnumbered(title), "key": key, "variants": variants_json}));
        let family: Vec<(String, &crate::sim::Trace)> = runs_plot.iter().map(|(l, o)| (l.clone(), &o.trace)).collect();
        let chart = plot::family(title.split(':').next().unwrap_or(title), &family, j2_index(), "q");
        let svg = chart.svg().map_err(DemoError::Plot)?;
        let stem = if key.ends_with("zeta") { "sweep_kd_joint2" } else { "sweep_ki_joint2" };
        put(&mut files, format!("{stem}.svg"), svg.as_bytes());
        put(&mut files, format!("{stem}.png"), &chart.png(900, 500).map_err(DemoError::Plot)?);
        let mut figures = vec![Figure { caption: format!("{title} — joint 2"), svg }];
        // the K_i family: each variant's peak |u| against K_i, the Routh bound marked
        let bound = results.iter().find_map(|r| {
            let (s, _, _) = r.outcome.as_ref().ok()?;
            s.ki_max.get(j2_index()).copied().flatten()
        });
        if let (false, Some(b)) = (key.ends_with("zeta"), bound) {
            use crate::report::sweep::{ki_chart, ki_error_chart};
            for (stem, k, caption) in [
                ("sweep_ki_peak_voltage_joint2", ki_chart(&results, j2_index(), "joint 2", b), "peak |u|"),
                (
                    "sweep_ki_residual_error_joint2",
                    ki_error_chart(&results, j2_index(), "joint 2", b),
                    "largest |e| over the last quarter of the run",
                ),
            ] {
                let svg = k.svg().map_err(DemoError::Plot)?;
                put(&mut files, format!("{stem}.svg"), svg.as_bytes());
                put(&mut files, format!("{stem}.png"), &k.png(900, 500).map_err(DemoError::Plot)?);
                figures
                    .push(Figure { caption: format!("Joint 2's {caption} against K_i, the Routh bound marked"), svg });
            }
        }
        let what = if key.ends_with("zeta") {
            "all joints step; every joint is tuned the same way"
        } else {
            "all joints step; only joint 2's K_i changes, the others keep K_i = bound/10"
        };
        sections.push(Section {
            heading: unnumbered(title).to_string(),
            paragraphs: vec![format!("Joint 2's step response as {key} varies ({what}).")],
            tables: vec![Table {
                caption: "Joint 2, per variant".into(),
                headers: [key, "K_d", "K_i", "overshoot", "rise", "settling", "e_ss [rad]"]
                    .iter()
                    .map(|h| h.to_string())
                    .collect(),
                rows,
            }],
            figures,
        });
    }

    // 8: tracking a fast move, PID against the model-based laws
    let tracking_title = "8. Tracking a fast move: PID vs model-based control";
    let kinds = crate::study::compare::parse_controllers(crate::study::compare::DEFAULT_CONTROLLERS)?;
    let tracking = crate::study::compare::compare_text(TRACKING, std::path::Path::new("."), &kinds, &TRACKING_SPEEDS)?;
    let tracking_table = crate::report::compare::metrics_table(&tracking);
    text += &format!("\n{tracking_title} (examples/tracking.toml, at speed 1)\n");
    text += &crate::report::compare::table_text(&tracking_table);
    let tracking_chart = crate::report::compare::error_overlay(&tracking, j2_index());
    let svg = tracking_chart.svg().map_err(DemoError::Plot)?;
    put(&mut files, "tracking_error_joint2.svg", svg.as_bytes());
    put(&mut files, "tracking_error_joint2.png", &tracking_chart.png(900, 500).map_err(DemoError::Plot)?);
    let tracking_speeds: Vec<String> =
        TRACKING_SPEEDS.iter().map(|&v| crate::study::compare::speed_finding(&tracking, v)).collect();
    sections.push(Section {
        heading: unnumbered(tracking_title).to_string(),
        paragraphs: vec![
            "The Puma's first three joints on a 1 s quintic (examples/tracking.toml), under independent-joint PID \
             and the three model-based laws, every one tuned from the same ζ and ω; then the same path 2× and 4× \
             as fast (servolab compare runs the full sweep)."
                .into(),
            crate::study::compare::error_finding(&tracking),
            format!("{}.", tracking_speeds.join("; ")),
        ],
        tables: vec![tracking_table, crate::report::compare::sweep_table(&tracking)],
        figures: vec![Figure { caption: format!("{tracking_title} — joint 2 tracking error"), svg }],
    });

    // the lessons, in numbers
    let (pd, pid, large, slow, fast) = (&studies[0], &studies[1], &studies[2], &studies[3], &studies[4]);
    let j2 = 1;
    let lessons = vec![
        format!(
            "PD leaves a steady-state error: joint 2 predicted {:.3e} rad (gravity r²g/(K K_p)) ± {:.1e} (Coulomb friction), simulated {:.3e} rad.",
            pd.rows[j2].ess_predicted, pd.rows[j2].ess_friction_bound, pd.rows[j2].ess_simulated
        ),
        pid_lesson(pid, pd.rows[j2].ess_simulated, j2),
        format!(
            "A 1 rad move would need {:.0} V by the linear design; the drive gives at most 40 V, saturated {:.0} % of the run, and the rise takes {} instead of the predicted {:.3} s.",
            large.scenario.controller.designs[j2].as_ref().and_then(|d| d.pd.peak_voltage).unwrap_or(f64::NAN),
            100.0 * large.rows[j2].saturated_fraction,
            large.rows[j2].rise_time.map_or("—".to_string(), |v| format!("{v:.3} s")),
            large.scenario.controller.designs[j2]
                .as_ref()
                .and_then(|d| d.pd.step.as_ref().ok().and_then(|m| m.rise_time))
                .unwrap_or(f64::NAN)
        ),
        format!(
            "Speed makes d_k grow: the slow move's largest |d_2| is {:.1} N·m and its largest tracking error {:.2e} rad; the fast move's {:.1} N·m and {:.2e} rad — the independent-joint loop does not see the coupling and velocity terms, which is where model-based control (section 8) comes in.",
            slow.rows[j2].max_disturbance,
            max_abs_error(&slow.out, j2),
            fast.rows[j2].max_disturbance,
            max_abs_error(&fast.out, j2)
        ),
        tracking_lesson(&tracking),
    ];
    text += "\nWhat the numbers say\n";
    for l in &lessons {
        text += &format!("  - {l}\n");
    }
    sections.insert(
        0,
        Section {
            heading: "What the numbers say".into(),
            paragraphs: lessons,
            tables: Vec::new(),
            figures: Vec::new(),
        },
    );
    let report = Report {
        title: "servolab demo — independent-joint control of the Puma 560".into(),
        subtitle: "the lecture's study, predicted and simulated".into(),
        sections,
    };
    put(&mut files, "report.html", report.render().as_bytes());
    let tracking_runs: Vec<serde_json::Value> = tracking.runs.iter().map(crate::report::compare::run_object).collect();
    let summary = json!({"scenario": "demo", "runs": runs, "sweeps": sweep_json, "tracking": tracking_runs});
    put(&mut files, "summary.json", format!("{}\n", serde_json::to_string_pretty(&summary)?).as_bytes());
    Ok(DemoOutput { text, files })
}

/// Appends the file `name` with `bytes` to `files`.
fn put(files: &mut Vec<(String, Vec<u8>)>, name: impl Into<String>, bytes: &[u8]) {
    files.push((name.into(), bytes.to_vec()));
}
