//! The HTML report: one self-contained file (inline CSS, figures inlined as SVG, no scripts,
//! no external URLs or fonts), so it opens offline and can be mailed as is.

use std::fmt::Write as _;

/// A table: a caption, a header row and body rows of preformatted cells.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// Caption above the table (numbered "Table N." in the report).
    pub caption: String,
    /// Column headers.
    pub headers: Vec<String>,
    /// Body rows; cells that parse as a number are right-aligned.
    pub rows: Vec<Vec<String>>,
}

/// A figure: an SVG document (e.g. from [`Chart::svg`](super::plot::Chart::svg)) and its caption.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Figure {
    /// Caption below the figure (numbered "Figure N." in the report).
    pub caption: String,
    /// A complete SVG document. It is inlined by [`inline_svg`]; it must not itself reference
    /// external resources (the charts of [`plot`](super::plot) never do).
    pub svg: String,
}

/// A section: a heading, then its paragraphs, tables and figures in that order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Section {
    /// Section heading (numbered, and listed in the table of contents).
    pub heading: String,
    /// Paragraphs of plain text (escaped; no markup).
    pub paragraphs: Vec<String>,
    /// Tables.
    pub tables: Vec<Table>,
    /// Figures.
    pub figures: Vec<Figure>,
}

/// A whole report.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Report {
    /// Document title (`<title>` and the top heading).
    pub title: String,
    /// Line under the title (e.g. robot, scenario, date); omitted if empty.
    pub subtitle: String,
    /// Sections, in order.
    pub sections: Vec<Section>,
}

/// The report's style sheet: plain CSS, no `@import`, no `url(…)`, local fonts only.
const CSS: &str = "\
:root { --fg: #1d2433; --muted: #5b6473; --rule: #d9dee7; --head: #f3f5f9; --accent: #1f77b4; }
* { box-sizing: border-box; }
body { margin: 0; color: var(--fg); background: #fff;
  font: 16px/1.5 system-ui, -apple-system, \"Segoe UI\", \"DejaVu Sans\", sans-serif; }
header, nav, main, footer { max-width: 980px; margin: 0 auto; padding: 0 24px; }
header { padding-top: 32px; }
h1 { font-size: 1.9em; margin: 0 0 4px; }
.subtitle { color: var(--muted); margin: 0 0 16px; }
nav.toc { border-top: 1px solid var(--rule); border-bottom: 1px solid var(--rule); padding-top: 8px; padding-bottom: 8px; }
nav.toc h2 { font-size: 1em; margin: 4px 0; text-transform: uppercase; letter-spacing: .06em; color: var(--muted); }
nav.toc ol { margin: 4px 0 8px; padding-left: 1.4em; }
a { color: var(--accent); text-decoration: none; }
a:hover { text-decoration: underline; }
section { margin: 28px 0; }
h2 { font-size: 1.35em; margin: 0 0 10px; border-bottom: 2px solid var(--rule); padding-bottom: 4px; }
table { border-collapse: collapse; margin: 14px 0 20px; font-size: .92em; font-variant-numeric: tabular-nums; }
caption { caption-side: top; text-align: left; font-weight: 600; padding-bottom: 6px; }
th, td { border: 1px solid var(--rule); padding: 4px 10px; text-align: left; vertical-align: top; }
th { background: var(--head); }
td.num { text-align: right; white-space: nowrap; }
figure { margin: 16px 0 24px; }
figure svg { display: block; max-width: 100%; height: auto; border: 1px solid var(--rule); }
figcaption { color: var(--muted); font-size: .92em; margin-top: 6px; }
footer { color: var(--muted); font-size: .85em; padding-top: 12px; padding-bottom: 32px; border-top: 1px solid var(--rule); }
@media print { nav.toc { display: none; } section { break-inside: avoid-page; } }
";

/// Rows a report's table is given as it is written ([`Report::write_to`]): for table `no`
/// (1-based, the report's numbering) its rows, made one at a time, in place of the table's
/// own (left empty); `None` keeps the table as it is.
pub type RowSource<'a> = &'a dyn Fn(usize) -> Option<Box<dyn Iterator<Item = Vec<String>> + 'a>>;

/// How much rendered text [`Report::write_to`] gathers before it writes [bytes].
const CHUNK: usize = 1 << 16;

impl Report {
    /// Renders the report as one self-contained HTML5 document.
    ///
    /// All text is HTML-escaped; figures are inlined with [`inline_svg`]; the table of
    /// contents links to the sections by in-page anchors (`#sec-N`). The output holds no
    /// script, stylesheet link, `@import`, `url(…)` or other external reference.
    pub fn render(&self) -> String {
        let mut out = String::new();
        // one chunk: the whole document, handed over once at the end
        let mut sink = |text: &mut String| {
            std::mem::swap(&mut out, text);
            Ok(())
        };
        let buffer = String::with_capacity(16 * 1024 + self.sections.iter().map(section_size).sum::<usize>());
        self.render_each(&|_| None, &mut sink, buffer, usize::MAX).expect("a String takes any text");
        out
    }

    /// Writes [`render`](Self::render)'s document to `w` in chunks, the rows of a table
    /// `rows` gives made as they are written (a large study's tables of every run, never held
    /// whole): the same bytes as `render` of the report with those rows in its tables.
    ///
    /// Errors: `w`'s.
    pub fn write_to(&self, w: &mut dyn std::io::Write, rows: RowSource) -> std::io::Result<()> {
        let mut sink = |text: &mut String| {
            w.write_all(text.as_bytes())?;
            text.clear();
            Ok(())
        };
        self.render_each(rows, &mut sink, String::with_capacity(2 * CHUNK), CHUNK)
    }

    /// The document, gathered in `out` and handed to `sink` (which empties it) whenever
    /// `chunk` bytes have gathered, and at the end.
    fn render_each(
        &self,
        rows: RowSource,
        sink: &mut dyn FnMut(&mut String) -> std::io::Result<()>,
        mut out: String,
        chunk: usize,
    ) -> std::io::Result<()> {
        out.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
        out.push_str("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n");
        out.push_str("<meta name=\"generator\" content=\"servolab ");
        out.push_str(env!("CARGO_PKG_VERSION"));
        out.push_str("\">\n");
        let _ = writeln!(out, "<title>{}</title>", escape(&self.title));
        let _ = writeln!(out, "<style>\n{CSS}</style>\n</head>\n<body>");

        // Title block.
        let _ = writeln!(out, "<header>\n<h1>{}</h1>", escape(&self.title));
        if !self.subtitle.is_empty() {
            let _ = writeln!(out, "<p class=\"subtitle\">{}</p>", escape(&self.subtitle));
        }
        out.push_str("</header>\n");

        // Table of contents.
        if !self.sections.is_empty() {
            out.push_str("<nav class=\"toc\">\n<h2>Contents</h2>\n<ol>\n");
            for (k, s) in self.sections.iter().enumerate() {
                let _ = writeln!(out, "<li><a href=\"#sec-{}\">{}</a></li>", k + 1, escape(&s.heading));
            }
            out.push_str("</ol>\n</nav>\n");
        }

        // Sections; tables and figures are numbered across the whole report.
        out.push_str("<main>\n");
        let (mut table_no, mut figure_no) = (0, 0);
        for (k, s) in self.sections.iter().enumerate() {
            let _ = writeln!(out, "<section id=\"sec-{n}\">\n<h2>{n}. {}</h2>", escape(&s.heading), n = k + 1);
            for p in &s.paragraphs {
                let _ = writeln!(out, "<p>{}</p>", escape(p));
            }
            for t in &s.tables {
                table_no += 1;
                match rows(table_no) {
                    Some(given) => render_table(&mut out, t, table_no, given, sink, chunk)?,
                    None => render_table(&mut out, t, table_no, t.rows.iter(), sink, chunk)?,
                }
            }
            for f in &s.figures {
                figure_no += 1;
                let _ = writeln!(
                    out,
                    "<figure id=\"fig-{figure_no}\">\n{}\n<figcaption>Figure {figure_no}. {}</figcaption>\n</figure>",
                    inline_svg(&f.svg),
                    escape(&f.caption)
                );
                if out.len() >= chunk {
                    sink(&mut out)?;
                }
            }
            out.push_str("</section>\n");
        }
        out.push_str("</main>\n");
        let _ = writeln!(out, "<footer>Generated by servolab {}.</footer>", env!("CARGO_PKG_VERSION"));
        out.push_str("</body>\n</html>\n");
        sink(&mut out)
    }
}

/// Approximate rendered size of a section, to reserve the output buffer once.
fn section_size(s: &Section) -> usize {
    s.figures.iter().map(|f| f.svg.len() + f.caption.len() + 64).sum::<usize>()
        + s.paragraphs.iter().map(|p| p.len() + 8).sum::<usize>()
        + s.tables.iter().map(|t| t.rows.iter().flatten().map(|c| c.len() + 24).sum::<usize>()).sum::<usize>()
}

/// Appends `t` (its caption and headers) with `rows` as an HTML table numbered `no`, handing
/// the text to `sink` whenever `chunk` bytes have gathered.
fn render_table(
    out: &mut String,
    t: &Table,
    no: usize,
    rows: impl Iterator<Item = impl AsRef<[String]>>,
    sink: &mut dyn FnMut(&mut String) -> std::io::Result<()>,
    chunk: usize,
) -> std::io::Result<()> {
    out.push_str("<table>\n");
    let _ = writeln!(out, "<caption>Table {no}. {}</caption>", escape(&t.caption));
    if !t.headers.is_empty() {
        out.push_str("<thead><tr>");
        for h in &t.headers {
            let _ = write!(out, "<th scope=\"col\">{}</th>", escape(h));
        }
        out.push_str("</tr></thead>\n");
    }
    out.push_str("<tbody>\n");
    for row in rows {
        out.push_str("<tr>");
        for cell in row.as_ref() {
            let class = if is_numeric(cell) { " class=\"num\"" } else { "" };
            let _ = write!(out, "<td{class}>{}</td>", escape(cell));
        }
        out.push_str("</tr>\n");
        if out.len() >= chunk {
            sink(out)?;
        }
    }
    out.push_str("</tbody>\n</table>\n");
    Ok(())
}

/// Whether a cell reads as a number (optionally signed, with exponent; "NaN"/"inf" included).
fn is_numeric(cell: &str) -> bool {
    let c = cell.trim().replace('\u{2212}', "-");
    !c.is_empty() && c.parse::<f64>().is_ok()
}

/// Escapes `&`, `<`, `>`, `"` and `'` for HTML text and attribute values.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + text.len() / 8);
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// An SVG document as it is inlined in HTML: the XML prolog, doctype and leading comments
/// are dropped, and so are the `xmlns`/`xmlns:*` attributes of the root `<svg>` (the HTML
/// parser puts `<svg>` in the SVG namespace by itself), so that the report holds no URL.
/// Everything from the end of the root start tag on is kept verbatim.
pub fn inline_svg(svg: &str) -> String {
    let mut rest = svg.trim_start();
    // Prolog: <?xml …?>, <!DOCTYPE …>, <!-- … -->, in any order, before the root.
    loop {
        let skip = if rest.starts_with("<?") {
            rest.find("?>").map(|i| i + 2)
        } else if rest.starts_with("<!--") {
            rest.find("-->").map(|i| i + 3)
        } else if rest.starts_with("<!") {
            rest.find('>').map(|i| i + 1)
        } else {
            None
        };
        match skip {
            Some(n) => rest = rest[n..].trim_start(),
            None => break,
        }
    }
    let Some(tag_end) = start_tag_end(rest) else {
        return rest.to_string();
    };
    let (tag, body) = rest.split_at(tag_end);
    if !tag.starts_with("<svg") {
        return rest.to_string();
    }
    let mut out = String::with_capacity(rest.len());
    out.push_str(&strip_xmlns(tag));
    out.push_str(body);
    out
}

/// Byte index just past the `>` that closes the start tag at the beginning of `s` (quotes
/// respected), if any.
fn start_tag_end(s: &str) -> Option<usize> {
    let mut quote: Option<char> = None;
    for (i, c) in s.char_indices() {
        match (quote, c) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), _) => {}
            (None, '"' | '\'') => quote = Some(c),
            (None, '>') => return Some(i + 1),
            _ => {}
        }
    }
    None
}

/// `tag` (a start tag `<svg …>`) without its `xmlns` and `xmlns:*` attributes.
fn strip_xmlns(tag: &str) -> String {
    let mut out = String::with_capacity(tag.len());
    let mut rest = tag;
    while let Some(pos) = find_attr(rest, "xmlns") {
        out.push_str(rest[..pos].trim_end());
        let after = &rest[pos..];
        // Attribute: name, '=', quoted value.
        let Some(eq) = after.find('=') else {
            out.push_str(after);
            return out;
        };
        let value = after[eq + 1..].trim_start();
        let offset = after.len() - value.len();
        let Some(q) = value.chars().next().filter(|c| *c == '"' || *c == '\'') else {
            out.push_str(after);
            return out;
        };
        let Some(close) = value[1..].find(q) else {
            out.push_str(after);
            return out;
        };
        rest = &after[offset + 1 + close + 1..];
    }
    out.push_str(rest);
    out
}

/// Position of an attribute whose name is `name` or starts with `name:`, outside quotes.
fn find_attr(tag: &str, name: &str) -> Option<usize> {
    let mut quote: Option<char> = None;
    for (i, c) in tag.char_indices() {
        match (quote, c) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), _) => {}
            (None, '"' | '\'') => quote = Some(c),
            (None, c) if c.is_whitespace() => {
                let after = &tag[i + c.len_utf8()..];
                if let Some(tail) = after.strip_prefix(name) {
                    let next = tail.as_bytes().first().copied();
                    if matches!(next, Some(b'=' | b':' | b' ' | b'\t' | b'\n' | b'\r')) {
                        return Some(i + c.len_utf8());
                    }
                }
            }
            _ => {}
        }
    }
    None
}
