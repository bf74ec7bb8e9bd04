//! The report module: SVG/PNG charts and the self-contained HTML report.

use std::time::Instant;

use servolab::report::html::{self, Figure, Report, Section, Table};
use servolab::report::plot::{self, Chart, HLine, RangeChart, Series};
use servolab::sim::Trace;

/// A two-joint trace of a second-order step response (ω_n = 8 rad/s, ζ = 0.5) with a 24 V limit.
fn step_trace(n: usize) -> Trace {
    let mut t = Trace::new(vec!["shoulder".into(), "elbow".into()], n);
    let (wn, zeta) = (8.0_f64, 0.5_f64);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    for k in 0..n {
        let time = k as f64 * 1e-3;
        t.time.push(time);
        for j in 0..2 {
            let target = 0.5 * (j + 1) as f64;
            let e = (-zeta * wn * time).exp() * ((wd * time).cos() + zeta * wn / wd * (wd * time).sin());
            let q = target * (1.0 - e);
            t.q[j].push(q);
            t.qd[j].push(0.0);
            t.reference[j].push(target);
            t.error[j].push(target - q);
            t.command[j].push((30.0 * (target - q)).clamp(-24.0, 24.0));
            t.current[j].push(f64::NAN);
            t.torque[j].push(0.0);
        }
    }
    t.command_unit = vec!["V".into(), "V".into()];
    t.command_limit = vec![Some(24.0), None];
    t
}

/// All text content of an SVG, one line per `<text>` element, after checking that it parses
/// as XML with an `<svg>` root; a subscript (`<tspan baseline-shift="sub">`) reads as `_` and
/// its text, as the chart's label spelled it (`q_d`).
fn svg_text(svg: &str) -> String {
    let doc = roxmltree::Document::parse(svg).unwrap_or_else(|e| panic!("SVG is not well-formed XML: {e}"));
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    doc.descendants()
        .filter(|n| n.tag_name().name() == "text")
        .map(|t| {
            t.children()
                .map(|c| match (c.is_text(), c.attribute("baseline-shift")) {
                    (true, _) => c.text().unwrap_or("").to_string(),
                    (false, Some("sub")) => format!("_{}", c.text().unwrap_or("")),
                    (false, _) => c.text().unwrap_or("").to_string(),
                })
                .collect::<String>()
                .trim()
                .to_string()
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn assert_contains_all(text: &str, needles: &[&str]) {
    for n in needles {
        assert!(text.contains(n), "missing {n:?} in SVG text:\n{text}");
    }
}

/// (width, height) from a PNG's IHDR chunk, after checking the signature.
fn png_size(png: &[u8]) -> (u32, u32) {
    assert!(png.len() > 33, "PNG too short: {} bytes", png.len());
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&png[12..16], b"IHDR", "first chunk is IHDR");
    let w = u32::from_be_bytes([png[16], png[17], png[18], png[19]]);
    let h = u32::from_be_bytes([png[20], png[21], png[22], png[23]]);
    (w, h)
}

#[test]
fn svg_is_well_formed_and_has_title_axes_and_legend() {
    let trace = step_trace(2000);

    let c = plot::step_response(&trace, 0);
    let text = svg_text(&c.svg().unwrap());
    assert_contains_all(
        &text,
        &["Step response, joint 1 (shoulder)", "time t [s]", "position q [rad]", "q (simulated)", "q_d (reference)"],
    );

    let text = svg_text(&plot::error(&trace, 1).svg().unwrap());
    assert_contains_all(&text, &["Tracking error, joint 2 (elbow)", "error e = q_d \u{2212} q [rad]", "e (simulated)"]);

    let c = plot::command(&trace, 0);
    assert_eq!(c.hlines.len(), 2, "±24 V limit lines");
    let text = svg_text(&c.svg().unwrap());
    assert_contains_all(&text, &["voltage u [V]", "u (after saturation)", "+limit 24 V"]);
    assert!(plot::command(&trace, 1).hlines.is_empty(), "joint without a limit has no limit lines");

    let fast = step_trace(1500);
    let runs = vec![("K_P = 100".to_string(), &trace), ("K_P = 400 <fast> & \"stiff\"".to_string(), &fast)];
    let c = plot::family("Sweep of K_P", &runs, 0, "q");
    assert_eq!(c.series.len(), 3, "two runs plus the reference");
    assert!(c.series[2].dashed);
    let text = svg_text(&c.svg().unwrap());
    assert_contains_all(&text, &["Sweep of K_P", "K_P = 100", "K_P = 400 <fast> & \"stiff\"", "q_d (reference)"]);
    let c = plot::family("Sweep (command)", &runs, 0, "command");
    assert_eq!((c.series.len(), c.hlines.len()), (2, 2));

    let rc = RangeChart {
        title: "J_eff over the workspace".into(),
        y_label: "J_eff [kg\u{b7}m\u{b2}]".into(),
        categories: (1..=6).map(|k| format!("joint {k}")).collect(),
        min: vec![1.0, 2.0, 0.5, 0.01, 0.02, 0.005],
        mean: vec![2.0, 3.0, 0.7, 0.012, 0.025, 0.006],
        max: vec![4.0, 5.0, 1.0, 0.015, 0.03, 0.007],
        log_y: true,
    };
    let text = svg_text(&rc.svg().unwrap());
    assert_contains_all(&text, &["J_eff over the workspace", "J_eff [kg\u{b7}m\u{b2}]", "joint 1", "joint 6", "mean"]);
    let text = svg_text(&RangeChart { log_y: false, ..rc }.svg().unwrap());
    assert_contains_all(&text, &["joint 3", "min \u{2013} max"]);
}

#[test]
fn png_has_signature_and_requested_size() {
    let trace = step_trace(3000);
    for (w, h) in [(640, 400), (1200, 700), (333, 211)] {
        let png = plot::step_response(&trace, 0).png(w, h).unwrap();
        assert_eq!(png_size(&png), (w, h));
    }
    let rc = RangeChart {
        title: "ranges".into(),
        y_label: "v".into(),
        categories: vec!["a".into(), "b".into()],
        min: vec![1.0, 2.0],
        mean: vec![1.5, 2.5],
        max: vec![2.0, 3.0],
        log_y: false,
    };
    assert_eq!(png_size(&rc.png(500, 300).unwrap()), (500, 300));
    assert!(plot::step_response(&trace, 0).png(0, 300).is_err(), "zero width is an error, not a panic");
    assert!(plot::step_response(&trace, 0).png(100_000, 300).is_err());
    assert!(Chart::default().svg_sized(5, 5).is_err());
}

/// A 10⁶-sample series with a few isolated one-sample spikes of both signs.
fn spiky(n: usize) -> (Vec<f64>, Vec<f64>) {
    let x: Vec<f64> = (0..n).map(|k| k as f64 * 1e-5).collect();
    let mut y: Vec<f64> = (0..n).map(|k| (k as f64 * 1e-4).sin()).collect();
    y[123_457] = 50.0;
    y[777_777] = -42.0;
    y[999_998] = 49.0;
    y[3] = -41.0;
    (x, y)
}

#[test]
fn decimation_keeps_global_extremes_and_gaps() {
    let n = 1_000_000;
    let (x, y) = spiky(n);
    let segs = plot::decimate(&x, &y, 900);
    assert_eq!(segs.len(), 1);
    let pts = &segs[0];
    assert!(pts.len() <= 4 * 900, "decimated to {} points", pts.len());
    let max = pts.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    let min = pts.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    assert_eq!(max, 50.0);
    assert_eq!(min, -42.0);
    for (xs, ys) in [(x[123_457], 50.0), (x[777_777], -42.0), (x[999_998], 49.0), (x[3], -41.0)] {
        assert!(pts.contains(&(xs, ys)), "spike ({xs}, {ys}) lost");
    }
    assert!(pts.windows(2).all(|w| w[0].0 <= w[1].0), "order kept");

    // Non-finite samples split the series; short segments are kept as they are.
    let xs = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
    let ys = [1.0, f64::NAN, 2.0, 3.0, f64::INFINITY, 4.0, 5.0];
    let segs = plot::decimate(&xs, &ys, 100);
    assert_eq!(segs, vec![vec![(0.0, 1.0)], vec![(2.0, 2.0), (3.0, 3.0)], vec![(5.0, 4.0), (6.0, 5.0)]]);
    assert!(plot::decimate(&[], &[], 0).is_empty());
    assert!(plot::decimate(&[f64::NAN], &[1.0], 10).is_empty());
}

#[test]
fn degenerate_data_renders_without_panicking() {
    let series = |label: &str, x: Vec<f64>, y: Vec<f64>| Series { label: label.into(), x, y, dashed: false };
    let charts = vec![
        Chart::default(),
        Chart {
            title: "NaN only".into(),
            series: vec![series("nan", vec![0.0, 1.0], vec![f64::NAN; 2])],
            ..Default::default()
        },
        Chart { title: "one point".into(), series: vec![series("single", vec![0.5], vec![2.0])], ..Default::default() },
        Chart {
            title: "constant".into(),
            series: vec![series("c", vec![0.0, 1.0, 2.0], vec![3.0; 3])],
            ..Default::default()
        },
        Chart { title: "zero".into(), series: vec![series("z", vec![1.0; 3], vec![0.0; 3])], ..Default::default() },
        Chart {
            title: "infinities and huge values".into(),
            series: vec![series(
                "inf",
                vec![0.0, 1.0, 2.0, 3.0],
                vec![f64::INFINITY, 1e300, -1e300, f64::NEG_INFINITY],
            )],
            hlines: vec![HLine { y: f64::NAN, label: "bad line".into() }, HLine { y: 0.0, label: "".into() }],
            ..Default::default()
        },
        Chart {
            title: "mismatched lengths and an empty series".into(),
            series: vec![series("short", vec![0.0, 1.0, 2.0], vec![1.0]), series("empty", vec![], vec![])],
            ..Default::default()
        },
        Chart {
            title: "only a limit line".into(),
            hlines: vec![HLine { y: 12.0, label: "+limit".into() }],
            ..Default::default()
        },
        Chart {
            title: "a very long legend label".into(),
            series: vec![series(&"long label ".repeat(40), vec![0.0, 1.0], vec![0.0, 1.0])],
            ..Default::default()
        },
        Chart {
            title: "many series".into(),
            series: (0..60).map(|k| series(&format!("run {k}"), vec![0.0, 1.0], vec![0.0, k as f64])).collect(),
            ..Default::default()
        },
    ];
    for c in &charts {
        svg_text(&c.svg().unwrap_or_else(|e| panic!("{}: {e}", c.title)));
        png_size(&c.png(400, 260).unwrap_or_else(|e| panic!("{}: {e}", c.title)));
    }

    // Out-of-range joints, unknown signals, empty families and an empty trace.
    let trace = step_trace(10);
    let empty = Trace::default();
    for c in [
        plot::step_response(&trace, 7),
        plot::error(&empty, 0),
        plot::command(&empty, 3),
        plot::family("empty", &[], 0, "q"),
        plot::family("bad", &[("a".to_string(), &trace)], 0, "voltage??"),
        plot::family("bad joint", &[("a".to_string(), &trace)], 9, "command"),
    ] {
        svg_text(&c.svg().unwrap());
    }

    let ranges = vec![
        RangeChart::default(),
        RangeChart { log_y: true, ..Default::default() },
        RangeChart {
            title: "log with non-positive values".into(),
            categories: vec!["a".into(), "b".into(), "c".into()],
            min: vec![-1.0, 0.0, f64::NAN],
            mean: vec![0.0, 2.0],
            max: vec![5.0, 3.0, 4.0, 100.0],
            log_y: true,
            ..Default::default()
        },
        RangeChart {
            title: "all equal".into(),
            categories: vec!["a".into()],
            min: vec![2.0],
            mean: vec![2.0],
            max: vec![2.0],
            ..Default::default()
        },
    ];
    for rc in &ranges {
        svg_text(&rc.svg().unwrap());
        png_size(&rc.png(300, 200).unwrap());
    }
}

#[test]
fn html_is_self_contained_escaped_and_inlines_figures() {
    let trace = step_trace(1000);
    let svgs = [plot::step_response(&trace, 0).svg().unwrap(), plot::command(&trace, 0).svg().unwrap()];
    let report = Report {
        title: "Puma 560 <joint study>".into(),
        subtitle: "PD & PID, K_P \"sweep\"".into(),
        sections: vec![
            Section {
                heading: "Summary <1>".into(),
                paragraphs: vec!["e_ss < 1e-3 rad & overshoot <b>4 %</b>".into()],
                tables: vec![Table {
                    caption: "Metrics <table>".into(),
                    headers: vec!["joint".into(), "overshoot [%]".into()],
                    rows: vec![vec!["shoulder".into(), "4.3".into()], vec!["<script>alert(1)</script>".into()]],
                }],
                figures: vec![Figure { caption: "Step <q>".into(), svg: svgs[0].clone() }],
            },
            Section {
                heading: "Drive".into(),
                paragraphs: vec![],
                tables: vec![],
                figures: vec![Figure { caption: "Voltage".into(), svg: svgs[1].clone() }],
            },
        ],
    };
    let out = report.render();
    assert!(out.starts_with("<!DOCTYPE html>"));
    for bad in ["http://", "https://", "<script", "@import", "url(", "<link", "src="] {
        assert!(!out.to_ascii_lowercase().contains(bad), "report contains {bad:?}");
    }
    for escaped in [
        "Puma 560 &lt;joint study&gt;",
        "PD &amp; PID, K_P &quot;sweep&quot;",
        "Summary &lt;1&gt;",
        "e_ss &lt; 1e-3 rad &amp; overshoot &lt;b&gt;4 %&lt;/b&gt;",
        "Metrics &lt;table&gt;",
        "&lt;script&gt;alert(1)&lt;/script&gt;",
        "Step &lt;q&gt;",
    ] {
        assert!(out.contains(escaped), "missing escaped text {escaped:?}");
    }
    assert!(!out.contains("<b>4 %</b>"));
    for svg in &svgs {
        let inlined = html::inline_svg(svg);
        assert!(out.contains(&inlined), "figure SVG not inlined");
        // Everything after the root start tag is kept verbatim.
        let body = &svg[svg.find("<svg").unwrap()..];
        let body = &body[body.find('>').unwrap() + 1..];
        assert!(out.contains(body));
        assert!(inlined.starts_with("<svg") && !inlined.contains("xmlns"));
    }
    assert!(out.contains("href=\"#sec-1\"") && out.contains("id=\"sec-2\""), "table of contents links");
    assert!(out.contains("<td class=\"num\">4.3</td>"));

    // inline_svg drops a prolog and namespace declarations, keeps the other attributes.
    let s = "<?xml version=\"1.0\"?>\n<!-- c -->\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" \
             xmlns:xlink=\"http://www.w3.org/1999/xlink\" height=\"5\"><g/></svg>";
    assert_eq!(html::inline_svg(s), "<svg width=\"10\" height=\"5\"><g/></svg>");
    assert_eq!(html::escape("a<b>&'\""), "a&lt;b&gt;&amp;&#39;&quot;");
    assert!(Report::default().render().contains("</html>"));
}

/// Regression: plotters' bitmap rasterizer joins thick polylines with unlimited inner miters,
/// so decimated noise (a dense zig-zag) grew spikes across the whole image. Lines are now drawn
/// per segment in PNGs: the image border (outside title, axes and labels) must stay white.
#[test]
fn dense_noise_stays_inside_the_plot_in_png() {
    let n = 1_000_000;
    let mut state = 12345_u64;
    let x: Vec<f64> = (0..n).map(|k| k as f64).collect();
    let y: Vec<f64> = (0..n)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % 1000) as f64
        })
        .collect();
    for dashed in [false, true] {
        let chart = Chart {
            title: "noise".into(),
            x_label: "sample".into(),
            y_label: "value".into(),
            series: vec![Series { label: "noise".into(), x: x.clone(), y: y.clone(), dashed }],
            hlines: vec![],
            ..Chart::default()
        };
        let (w, h) = (900, 520);
        let png = chart.png(w, h).unwrap();
        let mut reader = png::Decoder::new(std::io::Cursor::new(png)).read_info().unwrap();
        let mut pixels = vec![0; reader.output_buffer_size().unwrap()];
        reader.next_frame(&mut pixels).unwrap();
        let at = |px: usize, py: usize| &pixels[(py * w as usize + px) * 3..][..3];
        for px in 0..w as usize {
            for py in (0..4).chain(h as usize - 4..h as usize) {
                assert_eq!(at(px, py), [255, 255, 255], "non-white border pixel ({px}, {py}), dashed = {dashed}");
            }
        }
        assert!(chart.svg().unwrap().len() < 200_000, "dense dashed line drawn solid in SVG");
    }
}

#[test]
fn million_point_chart_is_fast_and_small() {
    let (x, y) = spiky(1_000_000);
    let chart = Chart {
        title: "10^6 samples".into(),
        x_label: "time t [s]".into(),
        y_label: "y".into(),
        series: vec![
            Series { label: "spiky".into(), x: x.clone(), y: y.clone(), dashed: false },
            Series { label: "reference".into(), x, y: y.iter().map(|v| 0.5 * v).collect(), dashed: true },
        ],
        hlines: vec![HLine { y: 45.0, label: "limit".into() }],
        ..Chart::default()
    };
    let start = Instant::now();
    let svg = chart.svg().unwrap();
    let svg_time = start.elapsed();
    let start = Instant::now();
    let png = chart.png(1200, 700).unwrap();
    let png_time = start.elapsed();
    println!("1e6-point chart: SVG {} bytes in {svg_time:?}, PNG {} bytes in {png_time:?}", svg.len(), png.len());
    assert!(svg.len() < 1_000_000, "SVG is {} bytes", svg.len());
    assert_eq!(png_size(&png), (1200, 700));
    svg_text(&svg);
    // Generous bounds: well under a second in release, this also holds in a debug build.
    assert!(svg_time.as_secs_f64() < 5.0 && png_time.as_secs_f64() < 5.0);
}

/// Markers and vertical lines: drawn, labelled, and they widen the axes to include them.
#[test]
fn markers_and_vertical_lines_are_drawn_with_their_labels() {
    use servolab::report::plot::{Marker, VLine};
    let chart = Chart {
        title: "marked".into(),
        x_label: "x".into(),
        y_label: "y".into(),
        series: vec![Series { label: "line".into(), x: vec![0.0, 1.0], y: vec![0.0, 1.0], dashed: false }],
        vlines: vec![VLine { x: 2.0, label: "due-here".into() }, VLine { x: f64::NAN, label: "skipped".into() }],
        markers: vec![Marker { x: 3.0, y: -1.0, label: "pick-point".into() }],
        ..Chart::default()
    };
    let svg = chart.svg().unwrap();
    assert!(svg.contains("due-here") && svg.contains("pick-point") && !svg.contains("skipped"));
    // the x axis reaches the marker at 3 (tick labels up to 3 at least)
    assert!(svg.lines().any(|l| l.trim() == "3" || l.trim() == "3.0"), "axis does not reach x = 3");
    assert!(chart.png(400, 300).is_ok());
}
