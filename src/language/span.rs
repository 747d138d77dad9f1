//! Where things are in the source: byte spans, their lines and columns, and the caret
//! snippet an error prints under the offending text.

use std::fmt::Write as _;

/// A half-open range of byte offsets `start..end` into the source text.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Span {
    /// The first byte.
    pub start: usize,
    /// One past the last byte.
    pub end: usize,
}

impl Span {
    /// The span `start..end`.
    #[must_use]
    pub const fn new(start: usize, end: usize) -> Self {
        Span { start, end }
    }

    /// The smallest span covering both `self` and `other`.
    #[must_use]
    pub fn to(self, other: Span) -> Span {
        Span::new(self.start.min(other.start), self.end.max(other.end))
    }

    /// The 1-based line and column (in characters) where the span starts in `source`.
    ///
    /// ```
    /// use exactdq::language::Span;
    /// assert_eq!(Span::new(6, 7).line_col("let a\nb = 2"), (2, 1));
    /// ```
    #[must_use]
    pub fn line_col(self, source: &str) -> (usize, usize) {
        line_col(source, self.start)
    }

    /// The text of the span in `source` (empty when the span is not inside it).
    #[must_use]
    pub fn text(self, source: &str) -> &str {
        source.get(self.start..self.end).unwrap_or("")
    }
}

/// The 1-based line and column (in characters) of the byte offset `at` in `source`.
#[must_use]
pub(crate) fn line_col(source: &str, at: usize) -> (usize, usize) {
    let at = floor_char_boundary(source, at.min(source.len()));
    let before = &source[..at];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let col = source[line_start..at].chars().count() + 1;
    (line, col)
}

fn floor_char_boundary(s: &str, mut at: usize) -> usize {
    while at > 0 && !s.is_char_boundary(at) {
        at -= 1;
    }
    at
}

/// The line of `source` holding the byte `at`, as (1-based number, text, byte offset of its
/// start).
#[must_use]
pub(crate) fn line_of(source: &str, at: usize) -> (usize, &str, usize) {
    let at = floor_char_boundary(source, at.min(source.len()));
    let start = source[..at].rfind('\n').map_or(0, |i| i + 1);
    let end = source[at..].find('\n').map_or(source.len(), |i| at + i);
    let number = source[..start].matches('\n').count() + 1;
    (number, source[start..end].trim_end_matches('\r'), start)
}

/// The source line of `span` with carets under it, rustc-style:
///
/// ```text
///   --> paper.tex:3:9
///    |
///  3 | let a = rotatoin((1, 2, 2), pi/3)
///    |         ^^^^^^^^
/// ```
///
/// A span that runs past its first line is underlined to the end of that line. Long lines are
/// cut around the span so the caret stays on screen.
#[must_use]
pub(crate) fn snippet(file: &str, source: &str, span: Span) -> String {
    snippet_at(&format!("{file}:"), source, span)
}

/// [`snippet`] for a text with no document name: the location is `--> 3:9`.
pub(crate) fn snippet_unnamed(source: &str, span: Span) -> String {
    snippet_at("", source, span)
}

/// The columns `c` takes in a terminal: two for an East Asian wide or fullwidth character
/// (`数`), none for a combining mark or a zero-width character (`◌́`, U+200B), one otherwise.
fn columns(c: char) -> usize {
    unicode_width::UnicodeWidthChar::width(c).unwrap_or(0)
}

/// One character of a snippet's source line as the snippet prints it: a character that
/// [acts](crate::escape::acts) made visible (`\r` as `␍`, ESC as `\u{1b}`), any other as
/// itself; and the blank the caret line puts under it — a tab under a tab, so that the carets
/// line up however wide the terminal's tabs, else as many spaces as it takes columns.
fn push_shown(line: &mut String, lead: &mut String, c: char) -> usize {
    if crate::escape::acts(c) {
        let before = line.len();
        crate::escape::push_visible(line, c);
        let width = line[before..].chars().count(); // ASCII, or `␍`: one column each
        lead.extend(std::iter::repeat_n(' ', width));
        width
    } else if c == '\t' {
        line.push('\t');
        lead.push('\t');
        1
    } else {
        line.push(c);
        let width = columns(c);
        lead.extend(std::iter::repeat_n(' ', width));
        width
    }
}

/// [`snippet`] with `place` (`paper.tex:`, or nothing) before the line and column.
///
/// The file name and the line are shown with what [acts](crate::escape::acts) made visible,
/// and the carets are placed by display columns ([`columns`]), not by characters.
fn snippet_at(place: &str, source: &str, span: Span) -> String {
    let (number, text, line_start) = line_of(source, span.start);
    let (_, col) = line_col(source, span.start);
    let start_in_line =
        floor_char_boundary(text, span.start.saturating_sub(line_start).min(text.len()));
    let end_in_line = span
        .end
        .saturating_sub(line_start)
        .clamp(start_in_line, text.len());
    let end_in_line = floor_char_boundary(text, end_in_line);
    // cut long lines: keep at most 60 characters before the span and 60 after
    let chars: Vec<(usize, char)> = text.char_indices().collect();
    let first = chars
        .iter()
        .position(|&(i, _)| i >= start_in_line)
        .unwrap_or(chars.len());
    let last = chars
        .iter()
        .position(|&(i, _)| i >= end_in_line)
        .unwrap_or(chars.len());
    let from = first.saturating_sub(60);
    let to = (last + 60).min(chars.len());
    let prefix = if from > 0 { "…" } else { "" };
    let suffix = if to < chars.len() { "…" } else { "" };
    let mut shown = String::new();
    let mut lead = String::from(if from > 0 { " " } else { "" });
    for &(_, c) in &chars[from..first] {
        push_shown(&mut shown, &mut lead, c);
    }
    let mut under = String::new(); // the blanks under the span: only their width counts
    let mut width = 0;
    for &(_, c) in &chars[first..last] {
        width += push_shown(&mut shown, &mut under, c);
    }
    for &(_, c) in &chars[last..to] {
        push_shown(&mut shown, &mut String::new(), c);
    }
    // a very long span (a 2000-digit number) is underlined for 80 columns, then `…`
    let width = width.max(1);
    let (width, more) = if width > 80 { (80, "…") } else { (width, "") };
    let place = crate::escape::visible(place);
    let gutter = number.to_string().len();
    let mut out = String::new();
    let _ = writeln!(out, "{:gutter$}--> {place}{number}:{col}", "");
    let _ = writeln!(out, "{:gutter$} |", "");
    let _ = writeln!(out, "{number} | {prefix}{shown}{suffix}");
    let _ = write!(out, "{:gutter$} | {lead}{}{more}", "", "^".repeat(width));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_and_columns_count_characters() {
        let src = "let a = 1\nlet φ = rotatoin(x)\n";
        let at = src.find("rotatoin").unwrap();
        assert_eq!(line_col(src, at), (2, 9));
        assert_eq!(line_of(src, at).1, "let φ = rotatoin(x)");
    }

    #[test]
    fn the_snippet_underlines_the_span() {
        let src = "let a = 1\nlet b = rotatoin(x)\n";
        let at = src.find("rotatoin").unwrap();
        let s = snippet("f.dq", src, Span::new(at, at + 8));
        assert_eq!(
            s,
            " --> f.dq:2:9\n  |\n2 | let b = rotatoin(x)\n  |         ^^^^^^^^"
        );
    }

    #[test]
    fn carets_line_up_after_tabs() {
        let src = "let a\t=\tfoo(1)";
        let at = src.find("foo").unwrap();
        let s = snippet("f", src, Span::new(at, at + 3));
        assert!(s.ends_with("\n  |      \t \t^^^"), "{s:?}");
    }

    #[test]
    fn carets_count_columns_after_wide_and_combining_characters() {
        // 数学 takes four columns, é (e and a combining acute) one
        let src = "let 数学 = 2 +* 3";
        let at = src.find('*').unwrap();
        let s = snippet("f", src, Span::new(at, at + 1));
        let under = |blanks: usize, carets: usize| {
            format!("\n  | {}{}", " ".repeat(blanks), "^".repeat(carets))
        };
        assert!(s.ends_with(&under(14, 1)), "{s}");
        let src = "let e\u{301} = 2 +* 3";
        let at = src.find('*').unwrap();
        let s = snippet("f", src, Span::new(at, at + 1));
        assert!(s.ends_with(&under(11, 1)), "{s}");
        // a wide character under the span gets two carets
        let src = "let a = 数";
        let s = snippet("f", src, Span::new(8, src.len()));
        assert!(s.ends_with(&under(8, 2)), "{s}");
    }

    #[test]
    fn control_characters_in_the_line_and_the_name_are_shown() {
        let src = "let a = \u{1b}[31m\r + b";
        let at = src.find('b').unwrap();
        let s = snippet("x\ry\u{1b}", src, Span::new(at, at + 1));
        assert_eq!(
            s,
            format!(
                " --> x␍y\\u{{1b}}:1:18\n  |\n1 | let a = \\u{{1b}}[31m␍ + b\n  | {}^",
                " ".repeat(22)
            )
        );
    }

    #[test]
    fn an_empty_span_at_the_end_gets_one_caret() {
        let src = "let a = (1, 2";
        let s = snippet("f", src, Span::new(src.len(), src.len()));
        assert!(s.ends_with("             ^"), "{s}");
    }
}
