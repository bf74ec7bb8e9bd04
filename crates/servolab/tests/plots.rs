//! Plots a student puts in a report (issue 14): titles that name the joint once and say the
//! reference, the linear design drawn over the simulated step, the predicted e_ss, short
//! sweep legends with the value and the Routh bound, subscripts in the SVG.

use servolab::report::{plot, run, sweep};
use servolab::scenario::{load_scenario, parse_scenario};
use servolab::sim::Simulator;
use servolab::study::summarize;
use servolab::study::sweep::{grid, run_sweep};
use std::path::PathBuf;

fn scenarios() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios")
}

/// single-joint.toml (PD, ζ = 0.7, derivative on the measurement: Θ/Θ_d = K K_p / Ω(s) has
/// no zero): the linear design drawn over the step peaks at the closed form
/// exp(−πζ/√(1 − ζ²)) = 4.60 % overshoot, and the e_ss line sits at the summary's prediction.
#[test]
fn run_step_chart_draws_the_linear_design_and_the_predicted_ess() {
    let s = load_scenario(&scenarios().join("single-joint.toml")).unwrap();
    let out = Simulator::new(&s).run();
    let rows = summarize(&s, &out);
    let charts = run::charts_with(&s, &out, &rows);
    let step = &charts.iter().find(|(_, c)| c.stem == "step_joint1").unwrap().1.chart;
    assert_eq!(step.title, "Step response, joint 1", "the joint is named once");
    let design = step.series.iter().find(|x| x.label == "linear design").expect("the design's step response");
    let target = s.reference.target[0];
    let peak = design.y.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let zeta: f64 = 0.7;
    let expected = (-std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt()).exp();
    assert!(((peak / target - 1.0) - expected).abs() < 1e-3, "peak {peak}, overshoot expected {expected}");
    assert!((design.y.last().unwrap() / target - 1.0).abs() < 1e-6, "Θ/Θ_d has DC gain 1");
    let ess = step.series.iter().find(|x| x.label.starts_with("q_d \u{2212} e_ss")).expect("the rest line");
    assert!((ess.y[0] - (target - rows[0].ess_predicted)).abs() < 1e-15);

    let error = &charts.iter().find(|(_, c)| c.stem == "error_joint1").unwrap().1.chart;
    let line = error.series.iter().find(|x| x.label.starts_with("e_ss")).expect("the e_ss line");
    assert_eq!(line.y, vec![rows[0].ess_predicted; 2]);
    // e_ss = r D / (K K_p) at the joint side r² D/(K K_p): the summary's figure, printed.
    assert!(line.label.contains(&servolab::format::format_sig(rows[0].ess_predicted, 3)));

    let svg = step.svg().unwrap();
    assert!(svg.contains("q<tspan baseline-shift=\"sub\" font-size=\"70%\">d</tspan>"), "q_d as a subscript");
}

/// A quintic move is not titled "Step response".
#[test]
fn response_chart_is_titled_by_its_reference() {
    let text = std::fs::read_to_string(scenarios().join("single-joint.toml"))
        .unwrap()
        .replace("type = \"step\"\nat = 0.0", "type = \"quintic\"\nduration = 0.3")
        .replace("duration = 1.0 ", "duration = 0.4 ");
    let s = parse_scenario(&text, &scenarios()).unwrap();
    let out = Simulator::new(&s).run();
    let c = run::response_chart(&s, &out, 0);
    assert_eq!(c.title, "Response to a quintic move, joint 1");
}

#[test]
fn joint_label_names_a_joint_once() {
    assert_eq!(plot::joint_label(1, "joint2"), "joint 2");
    assert_eq!(plot::joint_label(0, "shoulder_pan_joint"), "joint 1 (shoulder_pan_joint)");
}

/// A K_i family over ki_margin: each legend says K_i and its share of the Routh bound
/// K_i,max = B_eff K K_d … (the design's `ki_max`), and the title gives the bound.
#[test]
fn ki_family_legends_give_k_i_and_the_routh_bound() {
    let text = std::fs::read_to_string(scenarios().join("single-joint.toml"))
        .unwrap()
        .replace("type = \"pd\"", "type = \"pid\"")
        .replace("duration = 1.0 ", "duration = 0.2 ");
    let variants = grid(&[("controller.tune.ki_margin".into(), vec![5.0, 0.5])]);
    let results = run_sweep(&text, &scenarios(), &variants, &|| {});
    let (s, _, rows) = results[0].outcome.as_ref().unwrap();
    let bound = s.ki_max[0].unwrap();
    assert!((rows[0].ki - bound / 5.0).abs() < 1e-9 * bound);
    let params = vec![("controller.tune.ki_margin".to_string(), vec![5.0, 0.5])];
    let charts = sweep::family_charts(&results, &[0, 1], &params, 0, "joint1");
    let q = &charts[0].chart;
    let fmt = |x: f64| servolab::format::format_sig(x, 3);
    assert_eq!(q.series[0].label, format!("K_i = {} (bound/5)", fmt(bound / 5.0)));
    assert_eq!(q.series[1].label, format!("K_i = {} (2 \u{d7} bound: unstable)", fmt(bound * 2.0)));
    assert!(q.title.contains(&format!("Routh bound K_i,max = {}", fmt(bound))), "{}", q.title);
    assert!(q.title.starts_with("Step response, joint 1, as ki_margin varies"), "{}", q.title);

    // the metric a student plots against K_i, with the bound as a vertical line
    let k = &charts.iter().find(|c| c.stem == "ki_peak_voltage_joint1").expect("a peak |u| vs K_i chart").chart;
    assert_eq!(k.vlines.len(), 1);
    assert_eq!(k.vlines[0].x, bound);
    assert_eq!(k.vlines[0].label, format!("Routh bound K_i,max = {}", fmt(bound)));
    assert_eq!(k.series.len(), 1);
    // K_i = bound/5 and 2 × bound, ascending; each with its run's peak |u|; a tenfold span: log K_i
    assert_eq!(k.series[0].x, vec![rows[0].ki, results[1].outcome.as_ref().unwrap().2[0].ki]);
    assert!((k.series[0].x[1] - 2.0 * bound).abs() < 1e-9 * bound);
    assert_eq!(k.series[0].y, vec![rows[0].peak_voltage, results[1].outcome.as_ref().unwrap().2[0].peak_voltage]);
    assert!(k.log_x, "K_i from bound/5 to 2 × bound spans a decade");
    std::fs::write(std::env::temp_dir().join("servolab-ki-peak.png"), k.png(900, 520).unwrap()).unwrap();
    // and the residual oscillation: largest |e| over each run's last quarter, by hand
    let r = &charts.iter().find(|c| c.stem == "ki_residual_error_joint1").expect("a residual |e| chart").chart;
    assert!(r.log_y && r.vlines[0].x == bound);
    let late = |i: usize| {
        let t = &results[i].outcome.as_ref().unwrap().1.trace;
        let from = t.time[0] + 0.75 * (t.time.last().unwrap() - t.time[0]);
        (0..t.len()).filter(|&k| t.time[k] >= from).map(|k| t.error[0][k].abs()).fold(f64::NAN, f64::max)
    };
    assert_eq!(r.series[0].y, vec![late(0), late(1)]);
}

/// single-joint.toml: one vertical joint (no gravity, no coupling, C q̇ = 0 for one joint), so
/// d_k is the `[disturbance]` load alone: max |d| = 10 N·m (it read 0 before).
#[test]
fn max_disturbance_includes_the_external_load() {
    let s = load_scenario(&scenarios().join("single-joint.toml")).unwrap();
    let out = Simulator::new(&s).run();
    assert!((out.max_disturbance[0] - 10.0).abs() < 1e-9, "{:?}", out.max_disturbance);
    assert!((summarize(&s, &out)[0].max_disturbance - 10.0).abs() < 1e-9);
    // and over time: d = 0 before the load comes on at 0.5 s, 10 N·m from then on
    let d = &out.trace.disturbance[0];
    assert_eq!(d.len(), out.trace.len());
    for (t, d) in out.trace.time.iter().zip(d) {
        let want = if *t >= 0.5 { 10.0 } else { 0.0 };
        assert!((d - want).abs() < 1e-9, "d({t}) = {d}");
    }
}

/// A log axis over less than two decades is labelled at 1, 2, 5 × 10^k, not at two decades only.
#[test]
fn log_axis_has_intermediate_ticks() {
    let rc = plot::RangeChart {
        title: "J_eff".into(),
        y_label: "J_eff [kg·m²]".into(),
        categories: vec!["joint 1".into(), "joint 2".into()],
        min: vec![3e-4, 1e-3],
        mean: vec![5e-4, 2e-3],
        max: vec![8e-4, 4e-3],
        log_y: true,
    };
    let svg = rc.svg().unwrap();
    std::fs::write(std::env::temp_dir().join("servolab-log-axis.png"), rc.png(900, 500).unwrap()).unwrap();
    let texts: Vec<String> = svg
        .split("<text")
        .skip(1)
        .filter_map(|t| Some(t[t.find('>')? + 1..t.find("</text>")?].trim().to_string()))
        .collect();
    // padded range 2.25e-4 … 5.3e-3: the decade 1e-3 and 2e-3, 5e-3, 5e-4 between
    for label in ["0.001", "0.002", "0.005", "5e-4"] {
        assert!(texts.iter().any(|t| t == label), "no tick {label}: {texts:?}");
    }
}

/// The SVG's text elements, trimmed.
fn svg_texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| Some(t[t.find('>')? + 1..t.find("</text>")?].trim().to_string()))
        .collect()
}

/// The Bode diagram of a design at ω = 35 rad/s spans ω/100 … 100 ω = 0.35 … 3500 rad/s
/// (`bode_table`): on a logarithmic ω axis the decades 1, 10, 100, 1000 rad/s are the tick
/// labels, the series hold ω itself (not log10 ω), and the design's ω is marked at 35.
#[test]
fn bode_plots_have_a_logarithmic_frequency_axis_in_rad_per_s() {
    use servolab::control::tuning::{design, DesignOptions, Plant};
    let d = design(&Plant::new(1.0, 1.0, 1.0).unwrap(), &DesignOptions::new(35.0)).unwrap();
    let charts = servolab::report::tune::plots(&d);
    for stem in ["bode_gain", "bode_phase"] {
        let c = &charts.iter().find(|c| c.stem == stem).unwrap().chart;
        assert!(c.log_x && !c.log_y, "{stem}: a log ω axis");
        assert_eq!(c.x_label, "frequency \u{3c9} [rad/s]");
        let x = &c.series[0].x;
        assert!((x[0] - 0.35).abs() < 1e-12 && (x.last().unwrap() - 3500.0).abs() < 1e-9, "{stem}: ω in rad/s");
        assert_eq!(c.vlines[0].x, 35.0);
        let texts = svg_texts(&c.svg().unwrap());
        for label in ["1", "10", "100", "1000"] {
            assert!(texts.iter().any(|t| t == label), "{stem}: no tick {label}: {texts:?}");
        }
        assert!(!texts.iter().any(|t| t == "2.5" || t == "-0.5"), "{stem}: log10 ticks left: {texts:?}");
        let png = c.png(900, 520).unwrap();
        std::fs::write(std::env::temp_dir().join(format!("servolab-{stem}.png")), png).unwrap();
    }
}

/// A logarithmic y axis draws a value at log10 of it: the samples 1e-4 … 1e-1 (three decades)
/// get the decade ticks, labelled by value; a value ≤ 0 is a gap, not a panic.
#[test]
fn chart_log_y_axis_labels_decades() {
    let c = plot::Chart {
        title: "log y".into(),
        x_label: "x".into(),
        y_label: "e [rad]".into(),
        series: vec![plot::Series {
            label: "e".into(),
            x: vec![1.0, 2.0, 3.0, 4.0, 5.0],
            y: vec![1e-4, 1e-3, 0.0, 1e-2, 1e-1],
            dashed: false,
        }],
        log_y: true,
        ..plot::Chart::default()
    };
    let texts = svg_texts(&c.svg().unwrap());
    for label in ["1e-4", "0.001", "0.01", "0.1"] {
        assert!(texts.iter().any(|t| t == label), "no tick {label}: {texts:?}");
    }
}

/// A K_i sweep of joint 2 only (`controller.tune.ki_margin[2]`, puma-ki-sweep.toml): joint 2's
/// family names its Routh bound and gets the K_i chart; joint 1, whose K_i does not change,
/// gets neither (its legends do not claim a K_i share of a bound).
#[test]
fn a_joint_2_ki_sweep_marks_the_bound_on_joint_2_only() {
    let text = std::fs::read_to_string(scenarios().join("puma-ki-sweep.toml"))
        .unwrap()
        .replace("duration = 2.0 ", "duration = 0.02 ");
    let params = vec![("controller.tune.ki_margin[2]".to_string(), vec![2.0, 0.5])];
    let results = run_sweep(&text, &scenarios(), &grid(&params), &|| {});
    let (s, _, rows) = results[1].outcome.as_ref().unwrap();
    let bound = s.ki_max[1].unwrap();
    let j2 = sweep::family_charts(&results, &[0, 1], &params, 1, "joint2");
    let fmt = |x: f64| servolab::format::format_sig(x, 3);
    assert!(j2[0].chart.title.contains(&format!("Routh bound K_i,max = {}", fmt(bound))));
    assert_eq!(j2[0].chart.series[1].label, format!("K_i = {} (2 \u{d7} bound: unstable)", fmt(rows[1].ki)));
    let k = &j2.iter().find(|c| c.stem == "ki_peak_voltage_joint2").expect("joint 2's K_i chart").chart;
    assert_eq!(k.vlines[0].x, bound);
    assert!(!k.log_x, "bound/2 … 2 × bound spans less than a decade");
    let j1 = sweep::family_charts(&results, &[0, 1], &params, 0, "joint1");
    assert!(!j1.iter().any(|c| c.stem.starts_with("ki_") || c.chart.title.contains("Routh")), "joint 1's K_i is fixed");
    assert!(!j1[0].chart.series[0].label.contains("bound"), "{}", j1[0].chart.series[0].label);
}

/// The lecture's K_i figure on the bare plant with given gains (plant-ki-sweep.toml: J = B =
/// K = 1, K_p = 100, K_d = 19, `--param controller.ki`): no design, yet the Routh bound
/// (B + K K_d) K_p / J = 20 · 100 = 2000 is marked — in the title, in the legends (K_i = 2000
/// puts a pole pair on the imaginary axis: marginal; 3000 is 1.5 × the bound: unstable) and
/// as the K_i chart's vertical line; K_i = 0 gets no share of it.
#[test]
fn a_given_gain_ki_sweep_marks_the_routh_bound_too() {
    let text = std::fs::read_to_string(scenarios().join("plant-ki-sweep.toml"))
        .unwrap()
        .replace("duration = 6.0 ", "duration = 0.3 ");
    let params = vec![("controller.ki".to_string(), vec![0.0, 100.0, 2000.0, 3000.0])];
    let results = run_sweep(&text, &scenarios(), &grid(&params), &|| {});
    let charts = sweep::family_charts(&results, &[0, 1, 2, 3], &params, 0, "plant");
    let q = &charts[0].chart;
    assert!(q.title.contains("Routh bound K_i,max = 2000"), "{}", q.title);
    let labels: Vec<&str> = q.series.iter().map(|s| s.label.as_str()).collect();
    assert_eq!(
        &labels[..4],
        [
            "K_i = 0",
            "K_i = 100 (bound/20)",
            "K_i = 2000 (= bound: marginal)",
            "K_i = 3000 (1.5 \u{d7} bound: unstable)"
        ]
    );
    let k = &charts.iter().find(|c| c.stem == "ki_peak_voltage_plant").expect("the K_i chart").chart;
    assert_eq!(k.vlines[0].x, 2000.0);
    assert_eq!(k.series[0].x, vec![0.0, 100.0, 2000.0, 3000.0]);
    assert!(!k.log_x, "K_i = 0 cannot sit on a log axis");
}

/// A complex plane's outermost poles are glyphs that would sit on the frame if the x axis ended
/// at them: the pole chart leaves 5 % of its span free at both ends. Poles from −100 to −12
/// (span 88): unpadded, the axis would end near −10.9 with no tick at −10; padded it reaches
/// about −6.4, so −10 is labelled.
#[test]
fn pole_chart_leaves_room_around_the_outermost_poles() {
    use servolab::analysis::Complex;
    let designed = [Complex::new(-50.0, 5.0), Complex::new(-50.0, -5.0)];
    let coupled = [Complex::new(-100.0, 0.0), Complex::new(-12.0, 0.0)];
    let c = servolab::report::couple::pole_chart("poles", &designed, &coupled);
    assert!(c.pad_x);
    let texts = svg_texts(&c.svg().unwrap());
    assert!(texts.iter().any(|t| t.parse::<f64>() == Ok(-10.0)), "no tick at -10: {texts:?}");
    std::fs::write(std::env::temp_dir().join("servolab-pole-chart.png"), c.png(900, 500).unwrap()).unwrap();
}
