//! Numbers as text, once: significant digits for tables and labels, a dash for a number
//! that is not there, JSON numbers that stay valid JSON (null for NaN and ±∞); and names
//! made safe for file names ([`file_safe`]).

use serde_json::Value;

/// `v` with `sig` significant digits, trailing zeros dropped: plain between 1e-3 and 1e6,
/// scientific (`1.5e-5`) outside.
pub fn format_sig(v: f64, sig: usize) -> String {
    if v == 0.0 || !v.is_finite() {
        return if v == 0.0 { "0".to_string() } else { v.to_string() };
    }
    let sig = sig.clamp(1, 17);
    let e = v.abs().log10().floor() as i32;
    if (-3..6).contains(&e) {
        let decimals = (sig as i32 - 1 - e).max(0) as usize;
        let s = format!("{v:.decimals$}");
        trim_zeros(&s).to_string()
    } else {
        let s = format!("{v:.prec$e}", prec = sig - 1);
        match s.split_once('e') {
            Some((m, x)) => format!("{}e{x}", trim_zeros(m)),
            None => s,
        }
    }
}

/// `v` with `decimals` decimals (`{:.N}`) when 1e-4 ≤ |v| < 1e6 or v = 0, the range where that
/// shows it; outside, [`format_sig`] with `decimals + 1` significant digits in scientific
/// notation (`1.4e-7`, `-7e6`), so that an extreme value is neither hundreds of digits nor
/// `0.0000`. NaN and ±∞ as Rust prints them.
pub fn format_fixed(v: f64, decimals: usize) -> String {
    if v == 0.0 || !v.is_finite() || (1e-4..1e6).contains(&v.abs()) {
        return format!("{v:.decimals$}");
    }
    let s = format!("{v:.prec$e}", prec = decimals.clamp(1, 16));
    match s.split_once('e') {
        Some((m, x)) => format!("{}e{x}", trim_zeros(m)),
        None => s,
    }
}

/// `text` with every number written out in more than 21 characters (Rust prints 1e300 as
/// 301 digits and 1e-300 as 302) rewritten in scientific notation (`1e300`, `1.5e-300`);
/// shorter numbers, words and everything else kept as they are. Error messages pass through
/// it ([`crate::InputError`]'s `Display`), so an extreme input is never echoed as hundreds of
/// digits.
pub fn compact_numbers(text: &str) -> std::borrow::Cow<'_, str> {
    const LONGEST: usize = 21;
    let b = text.as_bytes();
    let is_num = |c: u8| c.is_ascii_digit() || c == b'.';
    if !b.windows(LONGEST + 1).any(|w| w.iter().all(|&c| is_num(c))) {
        return std::borrow::Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'.')) {
            let mut j = i;
            while j < b.len() && is_num(b[j]) {
                j += 1;
            }
            let token = &text[i..j];
            match token.parse::<f64>() {
                Ok(v) if token.len() > LONGEST && token.matches('.').count() <= 1 => out += &format!("{v:e}"),
                _ => out += token,
            }
            i = j;
        } else {
            let c = text[i..].chars().next().expect("in bounds");
            out.push(c);
            i += c.len_utf8();
        }
    }
    std::borrow::Cow::Owned(out)
}

/// "1.500" → "1.5", "2.000" → "2" (numbers without a point are kept).
fn trim_zeros(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

/// [`format_sig`] with 4 significant digits, or `-` for NaN and ±∞.
pub fn sig_or_dash(v: f64) -> String {
    if v.is_finite() {
        format_sig(v, 4)
    } else {
        "-".into()
    }
}

/// `v` in scientific notation with 3 decimals (`1.234e-3`), or `-` for NaN and ±∞.
pub fn sci_or_dash(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.3e}")
    } else {
        "-".into()
    }
}

/// `v` with `decimals` decimals, or `-` for NaN and ±∞.
pub fn fixed_or_dash(v: f64, decimals: usize) -> String {
    if v.is_finite() {
        format!("{v:.decimals$}")
    } else {
        "-".into()
    }
}

/// `x` as a JSON number; null when it is NaN or ±∞ (JSON has no such numbers).
pub fn json_num(x: f64) -> Value {
    if x.is_finite() {
        Value::from(x)
    } else {
        Value::Null
    }
}

/// `x` as a JSON number; null when absent, NaN or ±∞.
pub fn json_opt(x: Option<f64>) -> Value {
    x.map_or(Value::Null, json_num)
}

/// Longest name [bytes] [`file_safe`] keeps as it is.
pub const FILE_NAME_KEEP: usize = 64;

/// `name` as a part of a file name, unique per name: letters and digits (any script: `"coude"`,
/// `"ellenbogen"`, `"肘"` stay), `-` and `_` kept. A name that had any other character
/// replaced by `_` (`"joint 1"` → `"joint_1-…"`), or was longer than [`FILE_NAME_KEEP`]
/// bytes (cut to 48), or was empty, gets `-` and 12 hex digits of a hash of the whole
/// name appended, so `"a.b"` and `"a/b"` name two files and a 300-character name fits the
/// file system's 255 bytes. Names that are already safe and short are kept exactly.
pub fn file_safe(name: &str) -> String {
    let safe: String =
        name.chars().map(|c| if c.is_alphanumeric() || c == '-' || c == '_' { c } else { '_' }).collect();
    if safe == name && !name.is_empty() && name.len() <= FILE_NAME_KEEP {
        return safe;
    }
    let mut cut = safe.len().min(48);
    while !safe.is_char_boundary(cut) {
        cut -= 1;
    }
    format!("{}-{:012x}", &safe[..cut], fnv1a(name.as_bytes()) >> 16)
}

/// The 64-bit FNV-1a hash of `bytes` (stable across runs and platforms).
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3))
}

/// Parses a comma- or space-separated list of finite numbers (`"0.1, -2,3e-3"`); the error
/// names the item that is not one.
pub fn parse_list(s: &str) -> Result<Vec<f64>, String> {
    s.split(|c: char| c == ',' || c.is_whitespace())
        .filter(|t| !t.is_empty())
        .map(|t| match t.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(format!("expected a number, found '{t}'")),
        })
        .collect()
}

#[cfg(test)]
mod tests {

    #[test]
    fn long_numbers_become_scientific() {
        let msg = format!("expected dt ≤ duration = {} s, found {} s", 1e-300, 1e300);
        assert!(msg.len() > 600);
        assert_eq!(compact_numbers(&msg), "expected dt ≤ duration = 1e-300 s, found 1e300 s");
        let kept = "found 18446744073709551615 batches, 0.001 s, 1e5, joint2, v1.2.3, 123456789012345678901";
        assert_eq!(compact_numbers(kept), kept);
        assert_eq!(compact_numbers(&format!("-{}", 2.5e200)), "-2.5e200");
    }

    use super::*;

    #[test]
    fn file_names_are_unique_short_and_keep_letters() {
        assert_eq!(file_safe("shoulder_pan-1"), "shoulder_pan-1");
        assert_eq!(file_safe("coude"), "coude");
        assert_eq!(file_safe("Ellbogen_ä"), "Ellbogen_ä");
        assert_eq!(file_safe("肘"), "肘");
        let (dot, slash) = (file_safe("a.b"), file_safe("a/b"));
        assert!(dot.starts_with("a_b-") && slash.starts_with("a_b-") && dot != slash, "{dot} {slash}");
        assert_ne!(file_safe("a_b"), dot);
        assert_eq!(dot.len(), "a_b-".len() + 12);
        assert!(file_safe("").starts_with('-'));
        let long = "é".repeat(150); // 300 bytes
        let (a, b) = (file_safe(&long), file_safe(&format!("{long}x")));
        assert!(a.len() <= 48 + 13 && a != b, "{a}");
        assert!(a.starts_with(&"é".repeat(24)));
        assert_eq!(file_safe(&"j".repeat(64)), "j".repeat(64));
        assert_ne!(file_safe(&"j".repeat(65)), "j".repeat(65));
    }

    #[test]
    fn significant_digits_plain_and_scientific() {
        assert_eq!(format_sig(1.5, 4), "1.5");
        assert_eq!(format_sig(1234.5678, 4), "1235");
        assert_eq!(format_sig(1.5e-5, 3), "1.5e-5");
        assert_eq!(format_sig(0.0, 3), "0");
        assert_eq!(sig_or_dash(f64::NAN), "-");
        assert_eq!(sci_or_dash(1234.0), "1.234e3");
        assert_eq!(fixed_or_dash(f64::INFINITY, 2), "-");
        assert_eq!(json_num(f64::NAN), Value::Null);
        assert_eq!(json_opt(Some(2.0)), Value::from(2.0));
        assert_eq!(json_opt(None), Value::Null);
        assert!(file_safe("joint 1/é").starts_with("joint_1_é-"));
    }
}
