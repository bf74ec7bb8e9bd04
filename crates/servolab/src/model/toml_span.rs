//! Locating errors in TOML input files: 1-based lines, dotted key paths, and toml's own
//! errors turned into [`InputError`]s. Shared by the DH-table reader ([`super::dh`]), the
//! drives-file reader ([`super::drives`]) and the scenario reader ([`crate::scenario`]).
//!
//! Key paths are written as a user would look them up: `links[2].drive.gear_ratio` for the
//! keys of an array of tables the reader names (`[[links]]`, counted from 0 in file order),
//! `drives.elbow_joint.gear_ratio` for plain tables.

use crate::error::InputError;
use std::ops::Range;

/// A TOML text, to turn byte offsets and spans into lines.
pub(crate) struct Source<'a> {
    text: &'a str,
}

impl<'a> Source<'a> {
    /// The text errors will point into.
    pub(crate) fn new(text: &'a str) -> Self {
        Self { text }
    }

    /// 1-based line of byte `offset`.
    pub(crate) fn line_of(&self, offset: usize) -> usize {
        let offset = offset.min(self.text.len());
        self.text.as_bytes()[..offset].iter().filter(|&&b| b == b'\n').count() + 1
    }

    /// An error about `item` at the start of `span`.
    pub(crate) fn err_at(&self, item: &str, msg: impl Into<String>, span: Range<usize>) -> InputError {
        InputError::new(item, msg).at_line(self.line_of(span.start))
    }

    /// An error about `item`, at the line where `key` is assigned inside the table at
    /// `span` (the table's first line when the key is not written there).
    pub(crate) fn err_key(&self, item: &str, msg: impl Into<String>, span: Range<usize>, key: &str) -> InputError {
        let at = self.text.get(span.clone()).and_then(|t| find_key(t, key)).map_or(span.start, |o| span.start + o);
        InputError::new(item, msg).at_line(self.line_of(at))
    }
}

/// Byte offset of `key = …` in a TOML fragment (outside comments), if any.
pub(crate) fn find_key(fragment: &str, key: &str) -> Option<usize> {
    let mut line_start = 0;
    for line in fragment.split_inclusive('\n') {
        let code = line.split('#').next().unwrap_or("");
        for (pos, _) in code.match_indices(key) {
            let before = code[..pos].chars().next_back();
            let after = code[pos + key.len()..].trim_start();
            let starts_key = match before {
                None => true,
                Some(c) => c.is_whitespace() || c == '{' || c == ',',
            };
            if starts_key && after.starts_with('=') {
                return Some(line_start + pos);
            }
        }
        line_start += line.len();
    }
    None
}

/// Converts toml's error into an [`InputError`] naming the key path and the line.
/// `arrays`: the names of the arrays of tables (`[[links]]`) whose entries the key path
/// counts, as in [`key_path_at`].
pub(crate) fn toml_error(text: &str, e: &toml::de::Error, arrays: &[&str]) -> InputError {
    // one line: toml puts what it expected on a line of its own
    let msg = e.message().lines().map(str::trim).filter(|l| !l.is_empty()).collect::<Vec<_>>().join("; ");
    // a key missing from the top-level table: toml spans the root's keys from offset 0
    let top_level_missing =
        |s: &Range<usize>| msg.starts_with("missing field") && s.start == 0 && !text.trim_start().starts_with('[');
    match e.span() {
        // an empty span past the start (a truncated file: toml points at the end) still has a line
        Some(span) if (span.end > span.start || span.start > 0) && !top_level_missing(&span) => {
            let src = Source { text };
            InputError::new(shorten(key_path_at(text, span.start, arrays)), msg).at_line(src.line_of(span.start))
        }
        _ => InputError::new("", msg),
    }
}

/// A key path of hostile length (100,000 nested inline tables) cut to its first and last
/// segments, so the error stays readable.
fn shorten(path: String) -> String {
    const MAX: usize = 160;
    if path.chars().count() <= MAX {
        return path;
    }
    let head: String = path.chars().take(MAX / 2).collect();
    let tail: Vec<char> = path.chars().rev().take(MAX / 4).collect();
    format!("{head}…{}", tail.into_iter().rev().collect::<String>())
}

fn is_key_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_' || c == '-'
}

/// The dotted key path (`links[1].drive.gear_ratio`) of the key or value at byte
/// `offset`, read from the table headers above it and the inline tables on its line.
/// The entries of an array of tables named in `arrays` are counted from 0
/// (`[[links]]` → `links[k]`, and a following `[links.drive]` → `links[k].drive`); any
/// other header is the path as written.
pub(crate) fn key_path_at(text: &str, offset: usize, arrays: &[&str]) -> String {
    let offset = offset.min(text.len());
    let line_start = text[..offset].rfind('\n').map_or(0, |p| p + 1);
    // table headers up to and including this line
    let mut table = String::new();
    // the index of the current entry of each array in `arrays`
    let mut entry: Vec<Option<usize>> = vec![None; arrays.len()];
    let line_end = text[offset..].find('\n').map_or(text.len(), |p| offset + p);
    for line in text[..line_end].lines() {
        let t = line.trim_start();
        let header = |open: &str, close: &str| {
            t.strip_prefix(open).and_then(|r| r.split(close).next()).map(|s| s.trim().to_string())
        };
        if let Some(h) = header("[[", "]]") {
            if let Some(a) = arrays.iter().position(|&a| a == h) {
                let k = entry[a].map_or(0, |k| k + 1);
                entry[a] = Some(k);
                table = format!("{h}[{k}]");
            } else {
                table = h;
            }
        } else if let Some(h) = header("[", "]") {
            let within = arrays.iter().zip(&entry).find_map(|(a, k)| {
                let rest = h.strip_prefix(a)?.strip_prefix('.')?;
                k.map(|k| format!("{a}[{k}].{rest}"))
            });
            table = within.unwrap_or(h);
        }
    }
    let line = &text[line_start..line_end];
    if line.trim_start().starts_with('[') {
        return table; // the error is about the table itself
    }
    // keys on this line up to the offset: `k = { k2 = …` nests
    let prefix = &text[line_start..offset];
    let mut stack: Vec<String> = Vec::new();
    let mut current: Option<String> = None;
    let mut word = String::new();
    let mut in_string = None::<char>;
    let mut brackets = 0usize;
    for c in prefix.chars() {
        if let Some(q) = in_string {
            if c == q {
                in_string = None;
            }
            continue;
        }
        if is_key_char(c) || c == '.' {
            word.push(c);
            continue;
        }
        match c {
            '"' | '\'' => in_string = Some(c),
            '=' if !word.is_empty() => current = Some(word.clone()),
            '{' => stack.extend(current.take()),
            '}' => {
                stack.pop();
                current = None;
            }
            '[' => brackets += 1,
            ']' => brackets = brackets.saturating_sub(1),
            ',' if brackets == 0 => current = None,
            _ => {}
        }
        if !c.is_whitespace() {
            word.clear();
        }
    }
    // the text at the offset: a key (unknown field) or a value
    let rest = &text[offset..line_end];
    let here: String = rest.chars().take_while(|&c| is_key_char(c) || c == '.').collect();
    let key = if !here.is_empty() && rest[here.len()..].trim_start().starts_with('=') { Some(here) } else { current };
    let mut parts: Vec<String> = Vec::new();
    if !table.is_empty() {
        parts.push(table);
    }
    parts.extend(stack);
    parts.extend(key);
    parts.join(".")
}

/// toml's and serde's wording in the words of a schema, on one line (the scenario and
/// program readers).
pub(crate) fn plain(mut e: InputError) -> InputError {
    for (from, to) in [
        ("expected f64", "expected a number"),
        ("expected i64", "expected an integer"),
        ("expected a sequence", "expected a list"),
        ("expected a borrowed string", "expected a string"),
    ] {
        e.message = e.message.replace(from, to);
    }
    e.message = e.message.trim().replace('\n', ": ");
    e
}

/// `name` as one segment of a dotted key path: bare when TOML allows a bare key, quoted
/// otherwise (`drives."arm/joint.1"`).
pub(crate) fn key_segment(name: &str) -> String {
    if !name.is_empty() && name.chars().all(is_key_char) {
        name.to_string()
    } else {
        format!("{name:?}")
    }
}

/// toml reports an unknown table `[motors.elbow_joint]` at its header, naming the whole path;
/// the key that is wrong is `motors`: cut the path after the last segment that is the unknown key.
pub(crate) fn cut_to_unknown_key(mut e: InputError) -> InputError {
    let unknown = e.message.strip_prefix("unknown field `").and_then(|r| r.split('`').next());
    if let Some(key) = unknown {
        let segments: Vec<&str> = e.item.split('.').collect();
        if let Some(k) = segments.iter().rposition(|s| *s == key) {
            e.item = segments[..=k].join(".");
        }
    }
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_tables_and_arrays_of_tables() {
        let t = "[default]\nrotor_inertia = 1\n[drives.elbow]\ngear_ratio = \"x\"\nfoo = 1\n";
        let at = |s: &str| key_path_at(t, t.find(s).unwrap(), &[]);
        assert_eq!(at("1\n"), "default.rotor_inertia");
        assert_eq!(at("\"x\""), "drives.elbow.gear_ratio");
        assert_eq!(at("foo"), "drives.elbow.foo");
        assert_eq!(at("[drives.elbow]"), "drives.elbow");
        // only the named arrays are counted
        let t = "[[a]]\n[[a]]\n[a.x]\nk = 1\n[[b]]\nk = 2\n";
        assert_eq!(key_path_at(t, t.find("1\n").unwrap(), &["a"]), "a[1].x.k");
        assert_eq!(key_path_at(t, t.find("2\n").unwrap(), &["a"]), "b.k");
        assert_eq!(key_path_at(t, t.find("1\n").unwrap(), &[]), "a.x.k");
    }

    #[test]
    fn hostile_key_paths_are_shortened() {
        let t = format!("{}b = 1\n", "a.".repeat(5000));
        let e = toml::from_str::<toml::Table>(&t).unwrap_err();
        let e = toml_error(&t, &e, &[]);
        assert!(e.item.starts_with("a.a.a") && e.item.contains('…') && e.item.chars().count() < 250, "{}", e.item);
    }

    #[test]
    fn key_segments() {
        assert_eq!(key_segment("elbow_joint"), "elbow_joint");
        assert_eq!(key_segment("base_link-base_fixed_joint"), "base_link-base_fixed_joint");
        assert_eq!(key_segment("arm/j.1"), "\"arm/j.1\"");
        assert_eq!(key_segment(""), "\"\"");
    }
}
