//! Chart text as it should look: glyphs placed by the font's own metrics, and subscripts.
//!
//! plotters 0.3.7 rasterizes text with ab_glyph (`src/style/font/ab_glyph.rs`) but drops each
//! glyph's left side bearing (the outline is drawn at the pen position, not at the pen plus
//! the bearing) and truncates each glyph's vertical offset separately: narrow glyphs
//! (`i`, `.`, `1`) sit a pixel or two off their neighbours, so "time" reads "tim e" and a
//! decimal point drifts off the baseline. [`GlyphBackend`] wraps the bitmap backend and draws
//! text itself with ab_glyph: every glyph at its pen position plus bearing, all on one
//! baseline, kerned.
//!
//! A chart label may carry a subscript: `K_i`, `q_d`, `e_ss`, `J_eff`, `ω_n` — one letter, an
//! underscore and one to four letters or digits, at a word's start and not followed by
//! another underscore (so a joint named `shoulder_pan_joint` stays as it is). The PNG draws
//! it smaller and lowered; the SVG gets `<tspan baseline-shift="sub">` ([`svg_subscripts`]).

use std::sync::OnceLock;

use ab_glyph::{point, Font, FontRef, PxScale, ScaleFont};
use plotters::style::text_anchor::{HPos, VPos};
use plotters_backend::{BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind};

use super::font::DEJAVU_SANS;

/// Size of a subscript relative to its base text.
const SUB_SCALE: f32 = 0.7;
/// How far a subscript's baseline is lowered, in units of the base text's pixel size.
const SUB_DROP: f32 = 0.18;

/// One piece of a label: plain text or a subscript.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Run {
    /// The characters.
    pub text: String,
    /// Drawn as a subscript.
    pub sub: bool,
}

/// Splits `text` into plain and subscript runs (the rule in the module's doc).
pub(crate) fn runs(text: &str) -> Vec<Run> {
    let chars: Vec<char> = text.chars().collect();
    let mut out: Vec<Run> = Vec::new();
    let mut plain = String::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let starts_word = i == 0 || !(chars[i - 1].is_alphanumeric() || chars[i - 1] == '_');
        if starts_word && c.is_alphabetic() && chars.get(i + 1) == Some(&'_') {
            let sub_end = (i + 2..chars.len()).find(|&k| !chars[k].is_alphanumeric()).unwrap_or(chars.len());
            let len = sub_end - (i + 2);
            let next_ok = chars.get(sub_end).is_none_or(|&n| n != '_');
            if (1..=4).contains(&len) && next_ok {
                plain.push(c);
                out.push(Run { text: std::mem::take(&mut plain), sub: false });
                out.push(Run { text: chars[i + 2..sub_end].iter().collect(), sub: true });
                i = sub_end;
                continue;
            }
        }
        plain.push(c);
        i += 1;
    }
    if !plain.is_empty() || out.is_empty() {
        out.push(Run { text: plain, sub: false });
    }
    out
}

/// The embedded font, parsed once.
fn font() -> &'static FontRef<'static> {
    static FONT: OnceLock<FontRef<'static>> = OnceLock::new();
    FONT.get_or_init(|| FontRef::try_from_slice(DEJAVU_SANS).expect("the embedded DejaVu Sans parses"))
}

/// A glyph to draw: its id, scale and pen position (baseline at y = 0).
struct Placed {
    /// The glyph, scaled and positioned.
    glyph: ab_glyph::Glyph,
}

/// Lays `text` out at pixel size `size` (plotters' size: ascent − descent): the glyphs with
/// their pen positions relative to the start of the baseline, and the advance width [px].
fn layout(text: &str, size: f32) -> (Vec<Placed>, f32) {
    let f = font();
    let mut x = 0.0f32;
    let mut placed = Vec::new();
    for run in runs(text) {
        let (scale, drop) = if run.sub { (size * SUB_SCALE, size * SUB_DROP) } else { (size, 0.0) };
        let sf = f.as_scaled(PxScale::from(scale));
        let mut prev = None;
        for c in run.text.chars() {
            let id = f.glyph_id(c);
            if let Some(p) = prev {
                x += sf.kern(p, id);
            }
            placed.push(Placed { glyph: id.with_scale_and_position(PxScale::from(scale), point(x, drop)) });
            x += sf.h_advance(id);
            prev = Some(id);
        }
    }
    (placed, x)
}

/// Width [px] of `text` at pixel size `size`, subscripts included.
pub(crate) fn text_width(text: &str, size: f64) -> f64 {
    f64::from(layout(text, size as f32).1)
}

/// The height plotters gives a line of text of pixel size `size` (its layout box).
fn box_height(size: f64) -> i32 {
    (size / 1.24) as i32
}

/// A bitmap backend that draws text with [`layout`] (see the module's doc); everything else
/// goes to the wrapped backend unchanged.
pub(crate) struct GlyphBackend<B> {
    /// The backend drawn on.
    pub inner: B,
}

impl<B: DrawingBackend> DrawingBackend for GlyphBackend<B> {
    type ErrorType = B::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }
    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.ensure_prepared()
    }
    fn present(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.present()
    }
    fn draw_pixel(&mut self, p: BackendCoord, c: BackendColor) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_pixel(p, c)
    }
    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_line(from, to, style)
    }
    fn draw_rect<S: BackendStyle>(
        &mut self,
        a: BackendCoord,
        b: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_rect(a, b, style, fill)
    }
    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_path(path, style)
    }
    fn draw_circle<S: BackendStyle>(
        &mut self,
        c: BackendCoord,
        r: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_circle(c, r, style, fill)
    }
    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.fill_polygon(vert, style)
    }
    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.blit_bitmap(pos, size, src)
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        Ok((text_width(text, style.size()).ceil() as u32, box_height(style.size()).max(0) as u32))
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let size = style.size() as f32;
        let (placed, width) = layout(text, size);
        // The layout box is plotters' (width × size/1.24, top-left at the anchor's origin);
        // the baseline sits where the capitals are centred in it.
        let f = font();
        let sf = f.as_scaled(PxScale::from(size));
        let cap = f.outline_glyph(f.glyph_id('H').with_scale(PxScale::from(size))).map_or(sf.ascent() * 0.75, |o| {
            let b = o.px_bounds();
            b.max.y - b.min.y
        });
        let h = box_height(f64::from(size)) as f32;
        let baseline = h / 2.0 + cap / 2.0;
        let dx = match style.anchor().h_pos {
            HPos::Left => 0.0,
            HPos::Right => -width,
            HPos::Center => -width / 2.0,
        };
        let dy = match style.anchor().v_pos {
            VPos::Top => 0.0,
            VPos::Center => -h / 2.0,
            VPos::Bottom => -h,
        };
        let trans = style.transform();
        let (w, hh) = self.get_size();
        for p in placed {
            let Some(outline) = f.outline_glyph(p.glyph) else { continue };
            let b = outline.px_bounds();
            let mut pixels = Vec::new();
            outline.draw(|gx, gy, cov| pixels.push((gx, gy, cov)));
            for (gx, gy, cov) in pixels {
                if cov <= 0.0 {
                    continue;
                }
                let x = (b.min.x + gx as f32 + dx).round() as i32;
                let y = (b.min.y + gy as f32 + baseline + dy).round() as i32;
                let (x, y) = trans.transform(x, y);
                let (x, y) = (pos.0 + x, pos.1 + y);
                if x >= 0 && x < w as i32 && y >= 0 && y < hh as i32 {
                    let c = BackendColor { alpha: color.alpha * f64::from(cov.min(1.0)), rgb: color.rgb };
                    self.inner.draw_pixel((x, y), c)?;
                }
            }
        }
        Ok(())
    }
}

/// `svg` with the subscripts of every `<text>` element's content as
/// `<tspan baseline-shift="sub" font-size="70%">…</tspan>` (the rule in the module's doc).
pub(crate) fn svg_subscripts(svg: &str) -> String {
    let mut out = String::with_capacity(svg.len());
    let mut rest = svg;
    while let Some(start) = rest.find("<text") {
        let Some(open_end) = rest[start..].find('>').map(|k| start + k + 1) else { break };
        let Some(close) = rest[open_end..].find("</text>").map(|k| open_end + k) else { break };
        out.push_str(&rest[..open_end]);
        for r in runs(&rest[open_end..close]) {
            if r.sub {
                out.push_str("<tspan baseline-shift=\"sub\" font-size=\"70%\">");
                out.push_str(&r.text);
                out.push_str("</tspan>");
            } else {
                out.push_str(&r.text);
            }
        }
        rest = &rest[close..];
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shown(text: &str) -> Vec<(String, bool)> {
        runs(text).into_iter().map(|r| (r.text, r.sub)).collect()
    }

    #[test]
    fn subscripts_are_single_letter_symbols_only() {
        assert_eq!(shown("K_i = 94.6"), vec![("K".into(), false), ("i".into(), true), (" = 94.6".into(), false)]);
        assert_eq!(shown("e_ss"), vec![("e".into(), false), ("ss".into(), true)]);
        assert_eq!(shown("(q_d)"), vec![("(q".into(), false), ("d".into(), true), (")".into(), false)]);
        assert_eq!(shown("shoulder_pan_joint"), vec![("shoulder_pan_joint".into(), false)]);
        assert_eq!(shown("a_b_c"), vec![("a_b_c".into(), false)]);
        assert_eq!(shown("x_toolong"), vec![("x_toolong".into(), false)]);
        assert_eq!(shown(""), vec![(String::new(), false)]);
    }

    #[test]
    fn svg_gets_tspans() {
        let s = svg_subscripts("<svg><text x=\"1\">K_p &amp; K_d</text><text>time t</text></svg>");
        assert_eq!(
            s,
            "<svg><text x=\"1\">K<tspan baseline-shift=\"sub\" font-size=\"70%\">p</tspan> &amp; \
             K<tspan baseline-shift=\"sub\" font-size=\"70%\">d</tspan></text><text>time t</text></svg>"
        );
    }
}

#[cfg(test)]
mod raster_tests {
    use super::*;
    use plotters::prelude::*;

    /// Column spans of ink of `text` drawn at `size` px: per glyph blob (x0, x1, y_top, y_bottom).
    fn blobs(text: &str, size: f64, fixed: bool) -> Vec<(usize, usize, usize, usize)> {
        super::super::font::ensure_registered().unwrap();
        let (w, h) = (400u32, 120u32);
        let mut px = vec![255u8; (w * h * 3) as usize];
        {
            let style = TextStyle::from((super::super::font::FAMILY, size).into_font());
            if fixed {
                let root = GlyphBackend { inner: BitMapBackend::with_buffer(&mut px, (w, h)) }.into_drawing_area();
                root.draw(&Text::new(text.to_string(), (10, 10), style)).unwrap();
                root.present().unwrap();
            } else {
                let root = BitMapBackend::with_buffer(&mut px, (w, h)).into_drawing_area();
                root.draw(&Text::new(text.to_string(), (10, 10), style)).unwrap();
                root.present().unwrap();
            }
        }
        let ink = |x: usize, y: usize| px[(y * w as usize + x) * 3] < 128;
        let cols: Vec<Option<(usize, usize)>> = (0..w as usize)
            .map(|x| {
                let ys: Vec<usize> = (0..h as usize).filter(|&y| ink(x, y)).collect();
                ys.first().map(|&a| (a, *ys.last().unwrap()))
            })
            .collect();
        let mut out = Vec::new();
        let mut x = 0;
        while x < cols.len() {
            if let Some((mut t, mut b)) = cols[x] {
                let x0 = x;
                while x < cols.len() && cols[x].is_some() {
                    let (a, c) = cols[x].unwrap();
                    t = t.min(a);
                    b = b.max(c);
                    x += 1;
                }
                out.push((x0, x - 1, t, b));
            } else {
                x += 1;
            }
        }
        out
    }

    /// plotters' own rasterizer put the period of "1.25" one pixel above the digits' baseline
    /// at the PNG's 12 px labels (11.52 px at 900 × 500): it read as "1·25".
    #[test]
    fn decimal_point_sits_on_the_baseline() {
        for size in [11.52, 12.0, 13.44, 14.0, 19.2, 60.0] {
            let b = blobs("1.25", size, true);
            assert_eq!(b.len(), 4, "{size}: {b:?}");
            // '1', '.', '2' and '5' rest on one baseline (DejaVu's digits and period all sit on it;
            // '5' and '2' may reach one antialiased row below it).
            let bottom = b[0].3;
            assert_eq!(b[1].3, bottom, "{size}: {b:?}");
            assert!(b[2].3.abs_diff(bottom) <= 1 && b[3].3.abs_diff(bottom) <= 1, "{size}: {b:?}");
            // The ink stays below the anchor (plotters' own drew it above the text box).
            assert!(b.iter().all(|g| g.2 >= 10), "{size}: {b:?}");
        }
    }
}
