//! The report builders (`servolab::report::{run, sweep}`): the run's JSON object has every
//! key the CLI promises, the summary text one row per joint, and a sweep's report one family
//! chart per signal and joint of interest with a series per variant.

use servolab::report::run::{charts, report, run_json, summary_json, summary_text};
use servolab::report::sweep::{self as sweep_report, family_charts};
use servolab::scenario::parse_scenario;
use servolab::sim::Simulator;
use servolab::study::summarize;
use servolab::study::sweep::{grid, joints_of_interest, resolve_params, run_sweep, SweepCounts};
use std::path::Path;

/// A short PD step of the planar two-link arm (torque sources), joint 1 moving.
const TEXT: &str = r#"
name = "planar-step"
model = "builtin:planar2"
[simulation]
duration = 0.05
[controller]
type = "pd"
[controller.tune]
omega = 20.0
[reference]
target = [0.2, 0.0]
"#;

#[test]
fn run_json_has_the_keys_the_cli_promises_and_the_text_a_row_per_joint() {
    let s = parse_scenario(TEXT, Path::new(".")).unwrap();
    let out = Simulator::new(&s).run();
    let rows = summarize(&s, &out);
    let v = run_json(&s.name, &s, &out, &rows);
    for key in ["name", "model", "duration", "integrator", "control_period", "completed", "failure", "stats", "joints"]
    {
        assert!(v.get(key).is_some(), "run_json lacks {key}: {v}");
    }
    assert_eq!(v["name"], "planar-step");
    assert!(v["failure"].is_null() && v["completed"] == true);
    let joints = v["joints"].as_array().unwrap();
    assert_eq!(joints.len(), 2);
    for j in joints {
        for key in [
            "joint",
            "controller",
            "kp",
            "kd",
            "ki",
            "ess_predicted",
            "ess_simulated",
            "overshoot",
            "rise_time",
            "settling_time",
            "ess_friction_bound",
            "peak_voltage",
            "saturated_fraction",
            "max_disturbance",
        ] {
            assert!(j.get(key).is_some(), "joint lacks {key}: {j}");
        }
        assert_eq!(j["controller"], "pd");
        assert!(j["kp"].as_f64().unwrap() > 0.0);
    }
    assert_eq!(joints[0]["joint"], s.model.joint(0).name.as_str());
    // joint 1 moves: its step metrics are numbers; joint 2 does not: null
    assert!(joints[0]["overshoot"].is_number() && joints[1]["overshoot"].is_null());
    assert_eq!(summary_json(&s, &out, &rows)["runs"][0], v);

    let text = summary_text(&rows);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 1 + rows.len(), "{text}");
    assert!(lines[0].starts_with("joint"));
    for (line, r) in lines[1..].iter().zip(&rows) {
        assert!(line.starts_with(&r.joint), "{line}");
    }

    // three charts per joint, grouped under the joint's section
    let c = charts(&s, &out);
    assert_eq!(c.len(), 6);
    let stems: Vec<&str> = c.iter().filter(|(j, _)| *j == 0).map(|(_, c)| c.stem.as_str()).collect();
    let name = servolab::format::file_safe(&s.model.joint(0).name);
    assert_eq!(stems, [format!("step_{name}"), format!("error_{name}"), format!("voltage_{name}")]);
    let figures = c
        .iter()
        .map(|(j, c)| (*j, servolab::report::html::Figure { caption: c.caption.clone(), svg: String::new() }))
        .collect();
    let r = report(&s, &out, &rows, figures);
    assert_eq!(r.sections.len(), 1 + 2);
    assert!(r.sections[1..].iter().all(|sec| sec.figures.len() == 3));
}

#[test]
fn a_three_variant_sweep_has_a_family_chart_per_signal_and_joint_of_interest_with_three_series() {
    let params = resolve_params(&["controller.tune.omega".into()], &["20,30,40".into()], TEXT).unwrap();
    let variants = grid(&params);
    assert_eq!(variants.len(), 3);
    let results = run_sweep(TEXT, Path::new("."), &variants, &|| {});
    let counts = SweepCounts::of(&results);
    assert_eq!(
        (counts.variants, counts.finished, counts.completed, counts.diverged(), counts.invalid()),
        (3, 3, 3, 0, 0)
    );
    let base = parse_scenario(TEXT, Path::new(".")).unwrap();
    let joints = joints_of_interest(&base, None).unwrap();
    assert_eq!(joints, [0], "only joint 1 moves");
    assert_eq!(joints_of_interest(&base, Some(2)).unwrap(), [1]);
    assert_eq!(joints_of_interest(&base, Some(3)).unwrap_err().item, "--joint");
    let plotted = vec![0, 1, 2];

    let mut figures = Vec::new();
    for &j in &joints {
        let charts = family_charts(&results, &plotted, &params, j, &base.model.joint(j).name);
        assert_eq!(charts.len(), 3, "q, error and command");
        for c in &charts {
            let runs = c.chart.series.iter().filter(|s| !s.dashed).count();
            assert_eq!(runs, 3, "{}: one series per variant", c.stem);
            assert!(
                c.chart.series.iter().all(|s| s.dashed || s.label.starts_with("\u{3c9} = ")),
                "short legends: ω = …"
            );
        }
        // the position chart adds the reference once
        assert_eq!(charts[0].chart.series.len(), 4);
        assert!(charts[0].stem.starts_with("family_q_"));
        let figs = charts
            .iter()
            .map(|c| servolab::report::html::Figure { caption: c.caption.clone(), svg: c.chart.svg().unwrap() })
            .collect();
        figures.push((j, figs));
    }
    let shown = sweep_report::shown(&results, &plotted);
    assert_eq!(shown, 3);
    let r = sweep_report::report(&base, &results, &params, &joints, figures, shown);
    let family_sections: Vec<_> = r.sections.iter().filter(|s| s.heading.starts_with("Joint ")).collect();
    assert_eq!(family_sections.len(), joints.len(), "one section per joint of interest");
    assert!(family_sections.iter().all(|s| s.figures.len() == 3));
    assert_eq!(r.sections[0].tables.len(), joints.len());
    assert_eq!(r.sections[0].tables[0].rows.len(), 3);
    assert!(r.render().contains("<svg"));

    let summary = sweep_report::summary_json(&base, &results, &params, &joints, &plotted);
    assert_eq!(summary["variants"], 3);
    assert_eq!(summary["joints"], serde_json::json!([1]));
    assert_eq!(summary["runs"].as_array().unwrap().len(), 3);
    assert_eq!(summary["runs"][2]["params"]["controller.tune.omega"], 40.0);
    assert!(summary.get("unfinished").is_none());
    let table = sweep_report::table_text(&results, &params, 0, &base.model.joint(0).name);
    assert_eq!(table.lines().count(), 2 + 3, "{table}");
}
