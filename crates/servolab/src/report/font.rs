//! The embedded font: DejaVu Sans 2.37 (Bitstream Vera + Arev license, see
//! `assets/DejaVuSans-LICENSE.txt`), registered once with plotters so that no system font is
//! needed to measure or rasterize text.

use std::sync::OnceLock;

use plotters::style::FontStyle;

/// DejaVu Sans, as shipped by Debian's fonts-dejavu-core, unmodified.
pub(crate) static DEJAVU_SANS: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

/// The family name charts use. It is registered under this exact string, and the SVG backend
/// writes it as the `font-family` attribute, so an SVG viewer uses DejaVu Sans where installed
/// and its own sans-serif otherwise.
pub(crate) const FAMILY: &str = "DejaVu Sans, sans-serif";

/// Registers [`FAMILY`] with plotters' font table (once per process).
pub(crate) fn ensure_registered() -> Result<(), String> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            plotters::style::register_font(FAMILY, FontStyle::Normal, DEJAVU_SANS)
                .map_err(|_| "the embedded font DejaVuSans.ttf could not be parsed".to_string())
        })
        .clone()
}
