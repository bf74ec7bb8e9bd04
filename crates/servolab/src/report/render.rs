//! Rendering: a [`Chart`] or [`RangeChart`] drawn with plotters into SVG or PNG — the
//! palette, the legend, text fitted to its box, dashed polylines, the axes.

use super::decimate::{decimate, finite_range};
use super::font;
use super::plot::{Chart, HLine, Marker, RangeChart, VLine, MAX_SIDE, MIN_SIDE};
use super::text::{self, GlyphBackend};
use plotters::chart::MeshStyle;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, KeyPointWeight, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Series colours (Tableau 10), cycled.
pub(super) const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];
/// Colour of dashed reference series.
pub(super) const REFERENCE: RGBColor = RGBColor(40, 40, 40);
/// Colour of horizontal lines (limits).
pub(super) const LIMIT: RGBColor = RGBColor(200, 30, 30);

/// Checks an image size against [`MIN_SIDE`]..=[`MAX_SIDE`].
pub(super) fn check_size(w: u32, h: u32) -> Result<(), String> {
    if (MIN_SIDE..=MAX_SIDE).contains(&w) && (MIN_SIDE..=MAX_SIDE).contains(&h) {
        Ok(())
    } else {
        Err(format!("image size must be {MIN_SIDE}..={MAX_SIDE} px each way, got {w}\u{d7}{h}"))
    }
}

/// Runs `draw` on an SVG backend and returns the document.
pub(super) fn render_svg(
    w: u32,
    h: u32,
    draw: impl FnOnce(&DrawingArea<SVGBackend, Shift>) -> Result<(), String>,
) -> Result<String, String> {
    check_size(w, h)?;
    font::ensure_registered()?;
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (w, h)).into_drawing_area();
        draw(&root)?;
        root.present().map_err(|e| format!("SVG rendering failed: {e}"))?;
    }
    Ok(text::svg_subscripts(&out))
}

/// The backend PNGs are drawn on: the RGB bitmap, with text drawn by [`GlyphBackend`].
pub(super) type PngBackend<'a> = GlyphBackend<BitMapBackend<'a>>;

/// Runs `draw` on an RGB bitmap backend and encodes the pixels as PNG.
pub(super) fn render_png(
    w: u32,
    h: u32,
    draw: impl FnOnce(&DrawingArea<PngBackend, Shift>) -> Result<(), String>,
) -> Result<Vec<u8>, String> {
    check_size(w, h)?;
    font::ensure_registered()?;
    let mut pixels = vec![0u8; w as usize * h as usize * 3];
    {
        let inner = BitMapBackend::with_buffer(&mut pixels, (w, h));
        let root = GlyphBackend { inner }.into_drawing_area();
        draw(&root)?;
        root.present().map_err(|e| format!("PNG rendering failed: {e}"))?;
    }
    let mut png_bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut png_bytes, w, h);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(|e| format!("PNG encoding failed: {e}"))?;
    writer.write_image_data(&pixels).map_err(|e| format!("PNG encoding failed: {e}"))?;
    writer.finish().map_err(|e| format!("PNG encoding failed: {e}"))?;
    Ok(png_bytes)
}

/// Font and spacing sizes for one image, scaled from the 900 × 520 px design.
#[derive(Clone, Copy)]
pub(super) struct Metrics {
    /// Scale factor relative to the design size.
    s: f64,
}

impl Metrics {
    fn new(w: u32, h: u32) -> Self {
        Self { s: (f64::from(w) / 900.0).min(f64::from(h) / 520.0).clamp(0.5, 4.0) }
    }
    /// `px` design pixels at this scale, rounded, at least 1.
    fn px(self, px: f64) -> i32 {
        ((px * self.s).round() as i32).max(1)
    }
    /// The embedded font at `px` design pixels.
    fn font(self, px: f64) -> FontDesc<'static> {
        (font::FAMILY, px * self.s).into_font()
    }
    /// [`Self::font`] as a text style (black, anchored top-left).
    fn text(self, px: f64) -> TextStyle<'static> {
        TextStyle::from(self.font(px))
    }
}

/// How a legend entry's sample is drawn.
#[derive(Clone, Copy)]
pub(super) enum Swatch {
    Solid,
    Dashed,
    Dotted,
    Bar,
    Marker,
}

/// One legend line: a sample of the line style, then the label.
pub(super) struct LegendEntry {
    label: String,
    color: RGBColor,
    swatch: Swatch,
}

/// Draws the title (if any) and returns the area below it.
pub(super) fn titled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    m: Metrics,
) -> Result<DrawingArea<DB, Shift>, String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    if title.trim().is_empty() {
        return Ok(root.clone());
    }
    let (w, _) = root.dim_in_pixel();
    let title = fit_text(root, title, &m.text(20.0), f64::from(w) - 2.0 * f64::from(m.px(12.0)));
    root.margin(m.px(8.0), 0, 0, 0).titled(&title, m.font(20.0)).map_err(|e| e.to_string())
}

/// Splits `area` into the plot (left) and a legend panel (right) wide enough for `entries`.
pub(super) fn split_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[LegendEntry],
    m: Metrics,
) -> (DrawingArea<DB, Shift>, Option<DrawingArea<DB, Shift>>) {
    if entries.is_empty() {
        return (area.clone(), None);
    }
    let (w, _) = area.dim_in_pixel();
    let font = m.text(13.0);
    let widest = entries
        .iter()
        .map(|e| area.estimate_text_size(&e.label, &font).map(|(tw, _)| tw).unwrap_or(0))
        .max()
        .unwrap_or(0);
    let panel = (i64::from(widest) + i64::from(m.px(52.0))).min((f64::from(w) * 0.34) as i64).max(1);
    let split = (i64::from(w) - panel).max(1) as i32;
    let (plot, legend) = area.split_horizontally(split);
    (plot, Some(legend))
}

/// Draws `entries` top-down in `panel`, truncating labels that do not fit.
pub(super) fn draw_legend<DB: DrawingBackend>(
    panel: &DrawingArea<DB, Shift>,
    entries: &[LegendEntry],
    m: Metrics,
) -> Result<(), String> {
    let (w, h) = panel.dim_in_pixel();
    let font = m.text(13.0);
    let line_h = m.px(22.0);
    let (x0, sample, gap) = (m.px(6.0), m.px(28.0), m.px(8.0));
    let text_x = x0 + sample + gap;
    let max_text = f64::from(w) - f64::from(text_x) - f64::from(m.px(4.0));
    let rows = ((i64::from(h) - i64::from(m.px(24.0))) / i64::from(line_h)).max(1) as usize;
    let style = font.pos(Pos::new(HPos::Left, VPos::Center));
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    for (k, entry) in entries.iter().enumerate() {
        let y = m.px(24.0) + k as i32 * line_h;
        if k + 1 == rows && entries.len() > rows {
            let more = format!("\u{2026} {} more", entries.len() - k);
            panel.draw(&Text::new(more, (x0, y), style.clone())).map_err(e)?;
            break;
        }
        let stroke = entry.color.stroke_width(m.px(2.0) as u32);
        match entry.swatch {
            Swatch::Solid => panel.draw(&PathElement::new(vec![(x0, y), (x0 + sample, y)], stroke)).map_err(e)?,
            Swatch::Dashed | Swatch::Dotted => {
                let dash = if matches!(entry.swatch, Swatch::Dashed) { m.px(7.0) } else { m.px(3.0) };
                let mut x = x0;
                while x < x0 + sample {
                    let x1 = (x + dash).min(x0 + sample);
                    panel.draw(&PathElement::new(vec![(x, y), (x1, y)], stroke)).map_err(e)?;
                    x = x1 + m.px(4.0);
                }
            }
            Swatch::Bar => {
                let bar = entry.color.stroke_width(m.px(6.0) as u32);
                panel
                    .draw(&PathElement::new(
                        vec![(x0 + sample / 2, y - m.px(8.0)), (x0 + sample / 2, y + m.px(8.0))],
                        bar,
                    ))
                    .map_err(e)?
            }
            Swatch::Marker => {
                panel.draw(&Circle::new((x0 + sample / 2, y), m.px(5.0), entry.color.filled())).map_err(e)?
            }
        }
        let label = fit_text(panel, &entry.label, &font, max_text);
        panel.draw(&Text::new(label, (text_x, y), style.clone())).map_err(e)?;
    }
    Ok(())
}

/// `text`, cut with an ellipsis so that it is at most `max_px` wide in `font`.
pub(super) fn fit_text<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    font: &TextStyle,
    max_px: f64,
) -> String {
    let width = |t: &str| area.estimate_text_size(t, font).map(|(w, _)| f64::from(w)).unwrap_or(0.0);
    if width(text) <= max_px {
        return text.to_string();
    }
    let chars: Vec<char> = text.chars().collect();
    // Binary search on the number of kept characters.
    let (mut lo, mut hi) = (0usize, chars.len());
    while lo < hi {
        let mid = (lo + hi).div_ceil(2);
        let candidate: String = chars[..mid].iter().chain(std::iter::once(&'\u{2026}')).collect();
        if width(&candidate) <= max_px {
            lo = mid;
        } else {
            hi = mid - 1;
        }
    }
    chars[..lo].iter().chain(std::iter::once(&'\u{2026}')).collect()
}

/// An axis range around `[lo, hi]`: padded by `frac` of the span, or by a fixed amount when
/// the span is zero (all values equal, or no values: then `[lo, hi] = [0, 0]`).
pub(super) fn padded(lo: f64, hi: f64, frac: f64) -> (f64, f64) {
    const BIG: f64 = f64::MAX / 8.0;
    let (lo, hi) = (lo.clamp(-BIG, BIG), hi.clamp(-BIG, BIG));
    let span = hi - lo;
    let scale = lo.abs().max(hi.abs());
    if span <= scale * 1e-12 || span <= f64::MIN_POSITIVE {
        let pad = if scale > 0.0 { scale * 0.1 } else { 1.0 };
        return (lo - pad, hi + pad);
    }
    (lo - span * frac, hi + span * frac)
}

/// A dashed line longer than this many image widths (on screen) is drawn solid instead: every
/// dash is one SVG element, and a dense, noisy dashed series would otherwise give megabytes.
pub(super) const DASH_BUDGET: f64 = 25.0;

/// On-screen length [px] of the polyline `seg` in `ctx`'s coordinates.
pub(super) fn drawn_length<DB: DrawingBackend>(
    ctx: &ChartContext<DB, Cartesian2d<ChartAxis, ChartAxis>>,
    seg: &[(f64, f64)],
) -> f64 {
    let px: Vec<(i32, i32)> = seg.iter().map(|p| ctx.backend_coord(p)).collect();
    px.windows(2).map(|w| f64::from(w[1].0 - w[0].0).hypot(f64::from(w[1].1 - w[0].1))).sum()
}

/// How polylines get their joins.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Joins {
    /// One polyline; the SVG renderer joins segments (with its miter limit).
    Renderer,
    /// One element per segment, plus round joins when thick: plotters' bitmap rasterizer has
    /// no inner miter limit, and a dense zig-zag (decimated noise) would grow spikes far past
    /// the data.
    Separate,
}

/// Draws the polyline `seg` with `style`, joined as `joins` says.
pub(super) fn draw_polyline<DB: DrawingBackend>(
    ctx: &mut ChartContext<DB, Cartesian2d<ChartAxis, ChartAxis>>,
    seg: &[(f64, f64)],
    style: ShapeStyle,
    joins: Joins,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    match joins {
        Joins::Renderer => {
            ctx.draw_series(LineSeries::new(seg.iter().copied(), style))?;
        }
        Joins::Separate => {
            ctx.draw_series(seg.windows(2).map(|w| PathElement::new(vec![w[0], w[1]], style)))?;
            if style.stroke_width >= 3 {
                let r = (style.stroke_width / 2) as i32;
                let dot = ShapeStyle { filled: true, stroke_width: 1, ..style };
                ctx.draw_series(seg[1..seg.len().saturating_sub(1)].iter().map(|&p| Circle::new(p, r, dot)))?;
            }
        }
    }
    Ok(())
}

/// The dashes of the polyline `seg`: pieces `dash` px long every `dash + gap` px along its
/// on-screen path, each a straight 2-point line (a dash crossing a vertex is split there, so
/// no joins are needed). Interpolates in data space, which is exact on linear axes.
pub(super) fn dash_pieces<DB: DrawingBackend>(
    ctx: &ChartContext<DB, Cartesian2d<ChartAxis, ChartAxis>>,
    seg: &[(f64, f64)],
    dash: f64,
    gap: f64,
) -> Vec<Vec<(f64, f64)>> {
    let period = dash + gap;
    let lerp = |a: (f64, f64), b: (f64, f64), t: f64| (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t);
    let mut pieces = Vec::new();
    let mut phase = 0.0; // position within the current period [px]
    for w in seg.windows(2) {
        let (pa, pb) = (ctx.backend_coord(&w[0]), ctx.backend_coord(&w[1]));
        let len = f64::from(pb.0 - pa.0).hypot(f64::from(pb.1 - pa.1));
        if len <= 0.0 || period <= 0.0 {
            continue;
        }
        let mut t = 0.0;
        while t < len {
            let on = phase < dash;
            let step = if on { dash - phase } else { period - phase };
            if step < 1e-9 {
                // Rounding left a sliver of the current phase: move on to the next one.
                phase = if on { dash } else { 0.0 };
                continue;
            }
            let t1 = (t + step).min(len);
            if on {
                pieces.push(vec![lerp(w[0], w[1], t / len), lerp(w[0], w[1], t1 / len)]);
            }
            phase = (phase + t1 - t) % period;
            t = t1;
        }
    }
    pieces
}

/// A chart builder on `area` with the margins and label areas every chart shares.
fn chart_builder<'a, 'b, DB: DrawingBackend>(area: &'a DrawingArea<DB, Shift>, m: Metrics) -> ChartBuilder<'a, 'b, DB> {
    let mut b = ChartBuilder::on(area);
    b.margin(m.px(12.0)).x_label_area_size(m.px(48.0)).y_label_area_size(m.px(78.0));
    b
}

/// The axes' look every chart shares: tick labels at 12 px, axis descriptions at 14 px, light
/// and bold grid lines, at most four light lines between two bold ones.
fn house_mesh<'m, 'a, 'b, X: Ranged, Y: Ranged, DB: DrawingBackend>(
    mesh: &'m mut MeshStyle<'a, 'b, X, Y, DB>,
    m: Metrics,
) -> &'m mut MeshStyle<'a, 'b, X, Y, DB> {
    mesh.label_style(m.font(12.0))
        .axis_desc_style(m.font(14.0))
        .light_line_style(RGBColor(238, 238, 238))
        .bold_line_style(RGBColor(215, 215, 215))
        .max_light_lines(4)
}

/// Draws a [`Chart`] on `root`.
pub(super) fn draw_chart<DB: DrawingBackend>(
    chart: &Chart,
    root: &DrawingArea<DB, Shift>,
    joins: Joins,
) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let (w, h) = root.dim_in_pixel();
    let m = Metrics::new(w, h);
    let columns = w as usize;

    // (series) => (drawable segments, legend entries, data ranges); on a log axis everything
    // is drawn in log10 of the value (a value ≤ 0 leaves a gap), so lines stay straight.
    let (tx, ty) = (AxisMap(chart.log_x), AxisMap(chart.log_y));
    let segments: Vec<Vec<Vec<(f64, f64)>>> = chart
        .series
        .iter()
        .map(|s| match (chart.log_x, chart.log_y) {
            (false, false) => decimate(&s.x, &s.y, columns),
            _ => decimate(&tx.all(&s.x), &ty.all(&s.y), columns),
        })
        .collect();
    let mut colors = Vec::with_capacity(chart.series.len());
    let mut next = 0;
    let mut reference_drawn = false;
    for s in &chart.series {
        // The first dashed series after a solid one is the reference (dark grey); later
        // dashed ones (predictions, predicted levels) take the next palette colour.
        if s.dashed && next > 0 && !reference_drawn {
            colors.push(REFERENCE);
            reference_drawn = true;
        } else {
            colors.push(PALETTE[next % PALETTE.len()]);
            next += 1;
        }
    }
    let mut entries: Vec<LegendEntry> = chart
        .series
        .iter()
        .zip(&colors)
        .filter(|(s, _)| !s.label.is_empty())
        .map(|(s, &color)| LegendEntry {
            label: s.label.clone(),
            color,
            swatch: if s.dashed { Swatch::Dashed } else { Swatch::Solid },
        })
        .collect();
    let hlines: Vec<HLine> = chart
        .hlines
        .iter()
        .map(|l| HLine { y: ty.at(l.y), label: l.label.clone() })
        .filter(|l| l.y.is_finite())
        .collect();
    entries.extend(hlines.iter().filter(|l| !l.label.is_empty()).map(|l| LegendEntry {
        label: l.label.clone(),
        color: LIMIT,
        swatch: Swatch::Dotted,
    }));
    let vlines: Vec<VLine> = chart
        .vlines
        .iter()
        .map(|l| VLine { x: tx.at(l.x), label: l.label.clone() })
        .filter(|l| l.x.is_finite())
        .collect();
    let markers: Vec<Marker> = chart
        .markers
        .iter()
        .map(|p| Marker { x: tx.at(p.x), y: ty.at(p.y), label: p.label.clone() })
        .filter(|p| p.x.is_finite() && p.y.is_finite())
        .collect();
    let points = || segments.iter().flatten().flatten().copied().chain(markers.iter().map(|p| (p.x, p.y)));
    let (x_lo, x_hi) = finite_range(points().map(|p| p.0).chain(vlines.iter().map(|l| l.x)));
    let (y_lo, y_hi) = finite_range(points().map(|p| p.1).chain(hlines.iter().map(|l| l.y)));
    let pad_x = if markers.is_empty() && !chart.pad_x { 0.0 } else { 0.05 };
    let (x_lo, x_hi) = if points().next().is_some() { padded(x_lo, x_hi, pad_x) } else { (0.0, 1.0) };
    let (y_lo, y_hi) = padded(y_lo, y_hi, 0.05);

    // (area) => (title, plot area, legend panel)
    let body = titled(root, &chart.title, m)?;
    let (plot_area, legend) = split_legend(&body, &entries, m);
    let (x_axis, y_axis) = (ChartAxis::new(x_lo, x_hi, chart.log_x), ChartAxis::new(y_lo, y_hi, chart.log_y));
    let mut ctx = chart_builder(&plot_area, m).build_cartesian_2d(x_axis.clone(), y_axis.clone()).map_err(e)?;
    house_mesh(&mut ctx.configure_mesh(), m)
        .x_label_formatter(&|v: &f64| x_axis.label(*v))
        .y_label_formatter(&|v: &f64| y_axis.label(*v))
        .x_desc(chart.x_label.as_str())
        .y_desc(chart.y_label.as_str())
        .draw()
        .map_err(e)?;

    // (vertical lines) => dotted grey, behind the series, labelled at the top
    let width = m.px(2.0) as u32;
    // labels of close lines are stacked: each goes one line lower than one it would overlap
    let mut vplaced: Vec<(i32, i32, i32)> = Vec::new(); // (x0, x1, row)
    for l in &vlines {
        let pieces = dash_pieces(&ctx, &[(l.x, y_lo), (l.x, y_hi)], f64::from(m.px(2.0)), f64::from(m.px(4.0)));
        let style = RGBColor(150, 150, 150).stroke_width(m.px(1.0) as u32);
        ctx.draw_series(pieces.into_iter().map(|p| PathElement::new(p, style))).map_err(e)?;
        if !l.label.is_empty() {
            let style = TextStyle::from(m.font(11.0)).color(&RGBColor(90, 90, 90));
            let (x, y) = ctx.backend_coord(&(l.x, y_hi));
            let tw = root.estimate_text_size(&l.label, &style).map_or(0, |(w, _)| w as i32);
            let (x0, x1) = (x + m.px(2.0), x + m.px(2.0) + tw + m.px(3.0));
            let row = (0..).find(|r| !vplaced.iter().any(|&(a, b, q)| q == *r && a < x1 && x0 < b)).unwrap_or(0);
            vplaced.push((x0, x1, row));
            root.draw(&Text::new(l.label.clone(), (x0, y + row * m.px(13.0)), style)).map_err(e)?;
        }
    }

    // (segments) => (lines; isolated samples as dots)
    let (dash, gap) = (f64::from(m.px(8.0)), f64::from(m.px(5.0)));
    for ((s, segs), &color) in chart.series.iter().zip(&segments).zip(&colors) {
        for seg in segs {
            if seg.len() == 1 {
                ctx.draw_series(std::iter::once(Circle::new(seg[0], m.px(3.0), color.filled()))).map_err(e)?;
            } else if s.dashed && drawn_length(&ctx, seg) <= DASH_BUDGET * f64::from(w) {
                let pieces = dash_pieces(&ctx, seg, dash, gap);
                let style = color.stroke_width(width);
                ctx.draw_series(pieces.into_iter().map(|p| PathElement::new(p, style))).map_err(e)?;
            } else {
                // A dashed line too long for dashes (each is an SVG element) is drawn solid, lighter.
                let style = if s.dashed { color.mix(0.55).stroke_width(width) } else { color.stroke_width(width) };
                draw_polyline(&mut ctx, seg, style, joins).map_err(e)?;
            }
        }
    }
    for l in &hlines {
        let pieces = dash_pieces(&ctx, &[(x_lo, l.y), (x_hi, l.y)], f64::from(m.px(3.0)), f64::from(m.px(4.0)));
        let style = LIMIT.stroke_width(width);
        ctx.draw_series(pieces.into_iter().map(|p| PathElement::new(p, style))).map_err(e)?;
    }
    for p in &markers {
        let dot = Circle::new((p.x, p.y), m.px(4.0), BLACK.filled());
        ctx.draw_series(std::iter::once(dot)).map_err(e)?;
    }
    // Marker labels: points within a few pixels of each other share one label ("a, b"); a
    // label that would overlap one already placed moves right, left, below or above its
    // point, else a line further down.
    let label_font = m.font(12.0);
    let text_style = TextStyle::from(label_font.clone()).color(&BLACK).pos(Pos::new(HPos::Left, VPos::Center));
    let mut groups: Vec<((i32, i32), Vec<String>)> = Vec::new();
    for p in markers.iter().filter(|p| !p.label.is_empty()) {
        let at = ctx.backend_coord(&(p.x, p.y));
        let near = m.px(4.0);
        match groups.iter_mut().find(|(c, _)| (c.0 - at.0).abs() <= near && (c.1 - at.1).abs() <= near) {
            Some((_, names)) if !names.contains(&p.label) => names.push(p.label.clone()),
            Some(_) => {}
            None => groups.push((at, vec![p.label.clone()])),
        }
    }
    let mut placed: Vec<(i32, i32, i32, i32)> = Vec::new();
    let overlaps = |a: (i32, i32, i32, i32), b: &(i32, i32, i32, i32)| a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3;
    for ((x, y), names) in groups {
        let label = names.join(", ");
        let (tw, _) = root.estimate_text_size(&label, &text_style).unwrap_or((0, 0));
        let (tw, th, gap) = (tw as i32, m.px(14.0), m.px(7.0));
        let candidates = [
            (x + gap, y),
            (x - gap - tw, y),
            (x - tw / 2, y + th),
            (x - tw / 2, y - th),
            (x + gap, y + th),
            (x + gap, y - th),
            (x + gap, y + 2 * th),
            (x + gap, y - 2 * th),
        ];
        let boxed = |(cx, cy): (i32, i32)| (cx, cy - th / 2, cx + tw, cy + th / 2);
        let spot = candidates
            .iter()
            .copied()
            .find(|&c| {
                let b = boxed(c);
                b.0 >= 0 && b.2 <= w as i32 && !placed.iter().any(|q| overlaps(b, q))
            })
            .unwrap_or(candidates[0]);
        placed.push(boxed(spot));
        root.draw(&Text::new(label, spot, text_style.clone())).map_err(e)?;
    }
    if let Some(panel) = legend {
        draw_legend(&panel, &entries, m)?;
    }
    Ok(())
}

/// Draws a [`RangeChart`] on `root`.
pub(super) fn draw_range_chart<DB: DrawingBackend>(
    rc: &RangeChart,
    root: &DrawingArea<DB, Shift>,
) -> Result<(), String> {
    let (w, h) = root.dim_in_pixel();
    let m = Metrics::new(w, h);
    let entries = [
        LegendEntry { label: "min \u{2013} max".to_string(), color: PALETTE[0], swatch: Swatch::Bar },
        LegendEntry { label: "mean".to_string(), color: PALETTE[1], swatch: Swatch::Marker },
    ];
    let body = titled(root, &rc.title, m)?;
    let (plot_area, legend) = split_legend(&body, &entries, m);
    let shown = |v: f64| v.is_finite() && (!rc.log_y || v > 0.0);
    let values: Vec<f64> = rc.min.iter().chain(&rc.mean).chain(&rc.max).copied().filter(|&v| shown(v)).collect();
    if rc.log_y {
        let (lo, hi) = if values.is_empty() {
            (1.0, 10.0)
        } else {
            // Pad in decades: 5 % of the span, at least 0.15 decade each side.
            let (lo, hi) = finite_range(values.iter().map(|v| v.log10()));
            let pad = ((hi - lo) * 0.05).max(0.15);
            (10f64.powf(lo - pad), 10f64.powf(hi + pad))
        };
        draw_ranges(rc, &plot_area, LogAxis { lo, hi }, m, &shown)?;
    } else {
        let (lo, hi) = finite_range(values.into_iter());
        let (lo, hi) = padded(lo, hi, 0.08);
        draw_ranges(rc, &plot_area, RangedCoordf64::from(lo..hi), m, &shown)?;
    }
    if let Some(panel) = legend {
        draw_legend(&panel, &entries, m)?;
    }
    Ok(())
}

/// Draws the bars and markers of `rc` with y coordinate `y` (linear or logarithmic).
pub(super) fn draw_ranges<DB, Y>(
    rc: &RangeChart,
    area: &DrawingArea<DB, Shift>,
    y: Y,
    m: Metrics,
    shown: &dyn Fn(f64) -> bool,
) -> Result<(), String>
where
    DB: DrawingBackend,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let n = rc.categories.len();
    let (y_lo, y_hi) = (y.range().start, y.range().end);
    let mut ctx = chart_builder(area, m).build_cartesian_2d(CategoryAxis { n: n.max(1) }, y).map_err(e)?;
    let categories = &rc.categories;
    let x_fmt = |v: &f64| {
        let i = v.round();
        if (v - i).abs() < 1e-9 && i >= 0.0 {
            categories.get(i as usize).cloned().unwrap_or_default()
        } else {
            String::new()
        }
    };
    house_mesh(&mut ctx.configure_mesh(), m)
        .disable_x_mesh()
        .x_labels(n.max(1))
        .x_label_formatter(&x_fmt)
        .y_labels(8)
        .y_label_formatter(&|v: &f64| tick_label(*v))
        .y_desc(rc.y_label.as_str())
        .draw()
        .map_err(e)?;
    let clamp = |v: f64| v.clamp(y_lo, y_hi);
    let get = |v: &[f64], i: usize| v.get(i).copied().filter(|&x| shown(x));
    for i in 0..n {
        let x = i as f64;
        let (lo, hi) = (get(&rc.min, i), get(&rc.max, i));
        // A bar needs at least one end; a missing end (or one a log axis cannot show) is the
        // axis bound.
        if lo.is_some() || hi.is_some() {
            let (a, b) = (clamp(lo.unwrap_or(y_lo)), clamp(hi.unwrap_or(y_hi)));
            let bar = PALETTE[0].mix(0.85).stroke_width(m.px(8.0) as u32);
            ctx.draw_series(std::iter::once(PathElement::new(vec![(x, a), (x, b)], bar))).map_err(e)?;
            let cap = PALETTE[0].stroke_width(m.px(2.0) as u32);
            let half = m.px(10.0);
            for v in [lo, hi].into_iter().flatten() {
                let elem = EmptyElement::at((x, clamp(v))) + PathElement::new(vec![(-half, 0), (half, 0)], cap);
                ctx.draw_series(std::iter::once(elem)).map_err(e)?;
            }
        }
        if let Some(mean) = get(&rc.mean, i) {
            let marker = Circle::new((x, clamp(mean)), m.px(5.0), PALETTE[1].filled());
            ctx.draw_series(std::iter::once(marker)).map_err(e)?;
        }
    }
    Ok(())
}

/// A categorical x axis: `n` slots centred on 0, 1, …, n − 1 (range −0.5 … n − 0.5), with key
/// points (labels) only at the slot centres.
#[derive(Clone)]
pub(super) struct CategoryAxis {
    /// Number of slots, at least 1.
    n: usize,
}

impl Ranged for CategoryAxis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let frac = (value + 0.5) / self.n as f64;
        (f64::from(limit.0) + frac * f64::from(limit.1 - limit.0)).round() as i32
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        // Light mesh lines between categories would mean nothing.
        if matches!(hint.weight(), KeyPointWeight::Any) {
            return Vec::new();
        }
        let step = self.n.div_ceil(hint.max_num_points().max(1)).max(1);
        (0..self.n).step_by(step).map(|i| i as f64).collect()
    }

    fn range(&self) -> std::ops::Range<f64> {
        -0.5..self.n as f64 - 0.5
    }
}

/// A logarithmic axis from `lo` to `hi` (both > 0) whose labels are the decades, with 2× and
/// 5× between them when the range spans fewer than three decades (and every 1…9 × 10^k when
/// it spans less than one); light grid lines at every 1…9 × 10^k.
#[derive(Clone)]
pub(super) struct LogAxis {
    /// Lower end (> 0).
    lo: f64,
    /// Upper end (> lo).
    hi: f64,
}

impl LogAxis {
    /// The values m × 10^k (m in `mantissas`) inside the range, ascending.
    fn ticks(&self, mantissas: &[f64]) -> Vec<f64> {
        let (k0, k1) = (self.lo.log10().floor() as i32, self.hi.log10().ceil() as i32);
        let mut v = Vec::new();
        for k in k0..=k1 {
            for &m in mantissas {
                let x = m * 10f64.powi(k);
                if x >= self.lo * (1.0 - 1e-12) && x <= self.hi * (1.0 + 1e-12) {
                    v.push(x);
                }
            }
        }
        v
    }
}

impl Ranged for LogAxis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let (a, b) = (self.lo.log10(), self.hi.log10());
        let frac = if b > a { (value.max(f64::MIN_POSITIVE).log10() - a) / (b - a) } else { 0.5 };
        (f64::from(limit.0) + frac * f64::from(limit.1 - limit.0)).round() as i32
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        let all = self.ticks(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
        if matches!(hint.weight(), KeyPointWeight::Any) {
            return all;
        }
        let max = hint.max_num_points().max(2);
        for mantissas in [&[1.0][..], &[1.0, 2.0, 5.0][..], &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0][..]] {
            let t = self.ticks(mantissas);
            if t.len() >= 3 || t.len() >= max {
                let step = t.len().div_ceil(max);
                return t.into_iter().step_by(step).collect();
            }
        }
        all
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.lo..self.hi
    }
}

/// How a chart maps a value to its drawing coordinate: itself on a linear axis, log10 of it
/// on a logarithmic one (NaN for a value ≤ 0, which leaves a gap).
#[derive(Clone, Copy)]
pub(super) struct AxisMap(bool);

impl AxisMap {
    /// The drawing coordinate of `v`.
    fn at(self, v: f64) -> f64 {
        match self.0 {
            false => v,
            true if v > 0.0 => v.log10(),
            true => f64::NAN,
        }
    }
    /// [`Self::at`] of every value.
    fn all(self, v: &[f64]) -> Vec<f64> {
        v.iter().map(|&x| self.at(x)).collect()
    }
}

/// An axis of a [`Chart`], in drawing coordinates: linear in the value, or linear in log10 of
/// the value (see [`AxisMap`]) with its key points at the values 1, 2, 5 × 10^k of a
/// [`LogAxis`] and labelled by the value itself (1, 10, 100, not 0, 1, 2).
#[derive(Clone)]
pub(super) struct ChartAxis {
    /// The drawing range (log10 of the values on a logarithmic axis).
    lin: RangedCoordf64,
    /// Logarithmic.
    log: bool,
}

impl ChartAxis {
    /// The axis over drawing coordinates `lo … hi`.
    fn new(lo: f64, hi: f64, log: bool) -> Self {
        Self { lin: (lo..hi).into(), log }
    }
    /// The tick label at drawing coordinate `v`.
    fn label(&self, v: f64) -> String {
        if self.log {
            tick_label(10f64.powf(v))
        } else {
            self.lin.format_ext(&v)
        }
    }
}

impl Ranged for ChartAxis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.lin.map(value, limit)
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if !self.log {
            return self.lin.key_points(hint);
        }
        let r = self.lin.range();
        let values = LogAxis { lo: 10f64.powf(r.start), hi: 10f64.powf(r.end) };
        values.key_points(hint).into_iter().map(f64::log10).collect()
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.lin.range()
    }
}

/// A short tick label: 4 significant digits, scientific notation outside 1e-3 … 1e4.
pub(super) fn tick_label(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-3..1e4).contains(&a) {
        let s = format!("{v:.2e}");
        // 1.00e-4 → 1e-4
        return s.replace(".00e", "e").replace("0e", "e");
    }
    let digits = (3 - a.log10().floor() as i32).max(0) as usize;
    let s = format!("{v:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}
