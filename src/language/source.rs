//! A file: plain statements and math, in order.
//!
//! # How a file is split
//!
//! - Outside math, a line whose first word is `let`, `claim`, `print`, `accent` or
//!   `notation` is a plain statement (the plain syntax). Blank lines, and lines starting with
//!   `#` or `%`, are skipped.
//! - Math is delimited by `$…$`, `$$…$$`, `\[…\]`, `\(…\)`, the encyclopedia tags
//!   `<math>…</math>` and `<math display="block">…</math>` (any attributes), or an environment
//!   `\begin{equation}…\end{equation}` (also `equation*`, `align`, `align*`, `alignat`,
//!   `alignat*`, `flalign`, `flalign*`, `eqnarray`, `eqnarray*`, `gather`, `gather*`,
//!   `multline`, `multline*`, `displaymath`, `math`); it may span lines, and its inside is read
//!   by the LaTeX reader (see the `latex` module: chains, rows, what is read). `\$` is a
//!   dollar sign, not a delimiter; outside math a `%` starts a comment to the end of the line.
//!   Wikitext indentation (`:` or `::` before `<math>`) is prose.
//! - **reStructuredText** (Sphinx): a line `.. math::` (with option lines such as `:label: x`
//!   or `:nowrap:` right after it) starts a math block of the lines indented after it, up to
//!   the first non-blank line indented less than the block's first line; each paragraph of
//!   the block, and text after `::` on the directive's line, is a math segment. The inline
//!   role :math:`…` is math too.
//! - **Prose**: when the file holds any math delimiter, all other text outside the math is
//!   prose and is ignored, so a page of a paper can be pasted as it is.
//! - **Book lines**: when the file holds no delimiter at all, every other non-blank line is a
//!   book line: one containing a backslash is read as LaTeX math; so is any other when
//!   `notation words = letters` is in force at that line (letters are symbols, as in math:
//!   `i^2jk = -1`, `q∙r`); otherwise it is read by the plain reader (which reads a bare `A = B`
//!   as a chain), and an error there says to mark the math with `$…$` or declare the
//!   notation.
//! - Math segments with only prose between them are read together, so a display that starts
//!   with `=` (or follows one that ends with `=` or an operator) continues the chain before
//!   it; a plain statement between them ends that.
//! - Each math segment is read in the notation in force: the defaults, changed by every
//!   `notation` statement (a [`StmtKind::Notation`]) from its line on.
//! - A delimiter never closed is an error at the opener; so is a closer that closes nothing.
//!   The input size and the number of statements are bounded by [`LanguageLimits`].

use super::ast::{Program, Stmt, StmtKind};
use super::error::{ErrorKind, LangError};
use super::limits::LanguageLimits;
use super::notation::{Notation, Words};
use super::span::Span;
use super::{latex, plain};

/// Reads a whole file: its plain statements and the book statements of its math, in order.
///
/// # Examples
/// ```
/// use exactdq::language::{EvalOptions, LanguageLimits, evaluate, parse_file};
/// let src = "Let us consider the point $X = [4, 2, 2]$.\n\
///            $$\\alpha_r = \\cos \\frac{\\varphi}{2} + \\sin \\frac{\\varphi}{2} u_1 i.$$\n";
/// let program = parse_file(src, &LanguageLimits::default()).unwrap();
/// assert_eq!(program.unreadable().count(), 0);
/// let run = evaluate::<f64>(src, &program, &EvalOptions::default()).unwrap();
/// // X is bound; α_r's definition names φ and u₁, which nothing binds
/// assert_eq!(run.entries[0].name.as_ref().map(|n| n.plain()), Some("X".into()));
/// assert_eq!(run.claims[0].line, 2);
/// ```
///
/// # Errors
/// The first [`LangError`]: a delimiter not closed, a statement the plain reader or the
/// LaTeX reader rejects, or a limit passed.
pub fn parse_file(source: &str, limits: &LanguageLimits) -> Result<Program, LangError> {
    read_file(source, limits).map_err(|e| e.with_text(source))
}

/// [`parse_file`], its error without the text.
fn read_file(source: &str, limits: &LanguageLimits) -> Result<Program, LangError> {
    read_file_with(source, limits, plain::parse_statement, &Notation::default())
}

/// [`parse_file`] with `notation` in force from the first line
/// ([`Options::notation`](super::Options::notation)).
pub(crate) fn parse_file_in(
    source: &str,
    limits: &LanguageLimits,
    notation: &Notation,
) -> Result<Program, LangError> {
    read_file_with(source, limits, plain::parse_statement, notation)
        .map_err(|e| e.with_text(source))
}

/// The reader of one plain statement line (the plain syntax's; tests give their own).
type PlainReader = fn(&str, Span, usize, &LanguageLimits) -> Result<Stmt, LangError>;

/// [`read_file`] with `plain` reading the plain statements, starting in `notation`: math segments with nothing but
/// prose between them are read together (a display may continue the chain of the one
/// before), each in the [`Notation`] that the `notation` statements before it set.
fn read_file_with(
    source: &str,
    limits: &LanguageLimits,
    plain: PlainReader,
    notation: &Notation,
) -> Result<Program, LangError> {
    limits.check_input(source)?;
    let mut stmts = Vec::new();
    let mut notation = notation.clone();
    let mut math: Vec<(Span, usize)> = Vec::new();
    for seg in segments(source)? {
        match seg.kind {
            SegmentKind::Plain => {
                // errors are this math's: reported in place, the rest still read
                stmts.extend(latex::read_math(source, &math, limits, &notation));
                math.clear();
                check_statements(&stmts, limits)?;
                let stmt = plain(source, seg.span, seg.line, limits)?;
                if let StmtKind::Notation(settings) = &stmt.kind {
                    for s in settings {
                        notation.apply(s);
                    }
                }
                stmts.push(stmt);
            }
            SegmentKind::Math => math.push((seg.span, seg.line)),
            SegmentKind::Book if notation.words == Some(Words::Letters) => {
                math.push((seg.span, seg.line));
            }
            SegmentKind::Book => {
                stmts.extend(latex::read_math(source, &math, limits, &notation));
                math.clear();
                check_statements(&stmts, limits)?;
                // a book line that cannot be read is reported in place, as math is
                match plain(source, seg.span, seg.line, limits) {
                    Ok(stmt) => stmts.push(stmt),
                    Err(e) if e.kind == ErrorKind::Limit => return Err(e),
                    Err(e) => stmts.push(Stmt {
                        kind: StmtKind::Unreadable(Box::new(book_line_help(e))),
                        span: seg.span,
                        line: seg.line,
                    }),
                }
            }
        }
        check_statements(&stmts, limits)?;
    }
    stmts.extend(latex::read_math(source, &math, limits, &notation));
    check_statements(&stmts, limits)?;
    Ok(Program { stmts })
}

/// The error of a book line the plain reader rejects: it may be math that is not marked.
fn book_line_help(e: LangError) -> LangError {
    if e.kind == ErrorKind::Limit {
        return e;
    }
    let before = e.suggestion.clone();
    let help = "if this line is math, mark it with `$…$`, or declare `notation words = letters` \
                before it (letters are symbols, as in math: `ij = k`)";
    e.with_suggestion(match before {
        Some(b) => format!("{b}; {help}"),
        None => help.to_string(),
    })
}

/// A limit error when `stmts` are more than [`LanguageLimits::max_statements`].
fn check_statements(stmts: &[Stmt], limits: &LanguageLimits) -> Result<(), LangError> {
    let Some(past) = stmts.get(limits.max_statements) else {
        return Ok(());
    };
    Err(LangError::new(
        ErrorKind::Limit,
        past.span,
        format!(
            "the file has more than LanguageLimits::max_statements = {} statements",
            limits.max_statements
        ),
    )
    .with_limit(super::LanguageLimit::Statements {
        needed: stmts.len(),
        max: limits.max_statements,
    })
    .with_suggestion("split the file"))
}

/// What a [`Segment`] holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum SegmentKind {
    /// A plain statement line.
    Plain,
    /// LaTeX math (delimiters removed).
    Math,
    /// A line of a file without math delimiters that is neither a plain statement nor holds
    /// a backslash: math when `notation words = letters` is in force, else plain.
    Book,
}

/// A piece of a file for one of the readers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Segment {
    /// Which reader reads it.
    pub(crate) kind: SegmentKind,
    /// The text (for math, the inside of the delimiters).
    pub(crate) span: Span,
    /// The line its text starts on.
    pub(crate) line: usize,
}

const KEYWORDS: &[&str] = &["let", "claim", "print", "accent", "notation"];

const MATH_ENVIRONMENTS: &[&str] = &[
    "equation",
    "equation*",
    "align",
    "align*",
    "alignat",
    "alignat*",
    "flalign",
    "flalign*",
    "eqnarray",
    "eqnarray*",
    "gather",
    "gather*",
    "multline",
    "multline*",
    "displaymath",
    "math",
];

/// The environments whose markers stay in their segment, so that the LaTeX reader knows
/// their `&` columns (the 2nd, 4th, … separate equations).
const ALIGNING: &[&str] = &[
    "align", "align*", "alignat", "alignat*", "flalign", "flalign*",
];

/// The plain statements and math segments of `source`, in order (see the module docs).
///
/// # Errors
/// A delimiter that is never closed (at the opener), or a closer that closes nothing.
pub(crate) fn segments(source: &str) -> Result<Vec<Segment>, LangError> {
    let (segs, delimited) = delimited_segments(source)?;
    if delimited {
        return Ok(segs);
    }
    let mut out: Vec<Segment> = Vec::new();
    for (span, line) in lines(source) {
        let text = span.text(source);
        let kind = match classify(text) {
            Line::Skip => continue,
            Line::Plain => SegmentKind::Plain,
            Line::Other if text.contains('\\') => SegmentKind::Math,
            Line::Other => SegmentKind::Book,
        };
        // a book line's equation numbers (`a · b = b · a, (1) a × b = −b × a, (2)`, `x = y    (3)`)
        // are not math: they end the statement before them
        let pieces = match kind {
            SegmentKind::Book => numbered_pieces(text),
            _ => vec![(0, text.len())],
        };
        for (n, (a, b)) in pieces.into_iter().enumerate() {
            let span = Span::new(span.start + a, span.start + b);
            let text = span.text(source);
            // a book line that starts with `=`, or follows one that ends with `=`, continues its
            // chain (a derivation broken over lines)
            if n == 0
                && let Some(prev) = out.last_mut()
                && prev.kind == kind
                && kind != SegmentKind::Plain
                && (text.trim_start().starts_with('=')
                    || prev.span.text(source).trim_end().ends_with('='))
            {
                prev.span = prev.span.to(span);
                continue;
            }
            out.push(Segment { kind, span, line });
        }
    }
    Ok(out)
}

/// The pieces of a book line between its equation numbers — `, (1)` or `. (1)`, or `(12)` after two or
/// more spaces at the end — as byte ranges (`f(1)` and `x = 3 (1)` have none: a single space
/// before a group is a product in a book line).
fn numbered_pieces(line: &str) -> Vec<(usize, usize)> {
    let bytes = line.as_bytes();
    let mut out = Vec::new();
    let mut start = 0;
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'(' {
            let digits = bytes[i + 1..]
                .iter()
                .take_while(|b| b.is_ascii_digit())
                .count();
            let close = i + 1 + digits;
            if digits > 0 && bytes.get(close) == Some(&b')') {
                let before = &line[start..i];
                let trimmed = before.trim_end();
                let at_end = line[close + 1..].trim().is_empty();
                let wide = before.len() - trimmed.len() >= 2 && at_end;
                let cut = trimmed
                    .strip_suffix(',')
                    .or_else(|| trimmed.strip_suffix('.'))
                    .filter(|c| !c.trim().is_empty());
                if let Some(cut) = cut {
                    out.push((start, start + cut.trim_end().len()));
                    start = close + 1;
                } else if wide && !trimmed.is_empty() {
                    out.push((start, start + trimmed.len()));
                    start = close + 1;
                }
                i = close + 1;
                continue;
            }
        }
        i += 1;
    }
    if !line[start..].trim().is_empty() {
        out.push((start, line.len()));
    }
    out.retain(|(a, b)| !line[*a..*b].trim().is_empty());
    if out.is_empty() {
        out.push((0, line.len()));
    }
    out
}

enum Line {
    Skip,
    Plain,
    Other,
}

fn classify(trimmed: &str) -> Line {
    if trimmed.is_empty() || trimmed.starts_with('#') || trimmed.starts_with('%') {
        return Line::Skip;
    }
    let word_end = trimmed
        .find(|c: char| !c.is_ascii_alphabetic())
        .unwrap_or(trimmed.len());
    let (word, rest) = trimmed.split_at(word_end);
    let ends = rest.is_empty() || rest.starts_with(char::is_whitespace) || rest.starts_with('(');
    if ends && KEYWORDS.contains(&word) {
        Line::Plain
    } else {
        Line::Other
    }
}

/// The byte-order mark, U+FEFF: skipped at the start of a file, an error anywhere else.
const BOM: char = '\u{FEFF}';

/// Every line as (span trimmed of whitespace, 1-based number); the first without a
/// byte-order mark ([`BOM`]) before it.
fn lines(source: &str) -> impl Iterator<Item = (Span, usize)> + '_ {
    let mut start = 0;
    source.split('\n').enumerate().map(move |(n, raw)| {
        // a byte-order mark opening the file (editors on Windows write one) is not text
        let bom = if n == 0 && raw.starts_with(BOM) {
            BOM.len_utf8()
        } else {
            0
        };
        let lead = raw.len() - raw[bom..].trim_start().len();
        let span = Span::new(start + lead, start + raw.trim_end().len().max(lead));
        start += raw.len() + 1;
        (span, n + 1)
    })
}

/// How an open piece of math ends.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Closer {
    Dollar,
    DoubleDollar,
    Bracket,
    Paren,
    /// `</math>`, closing `<math>` or `<math display="block">` (encyclopedia source).
    Tag,
    Env(&'static str),
}

impl Closer {
    fn spelling(self) -> String {
        match self {
            Closer::Dollar => "`$`".into(),
            Closer::DoubleDollar => "`$$`".into(),
            Closer::Bracket => "`\\]`".into(),
            Closer::Paren => "`\\)`".into(),
            Closer::Tag => "`</math>`".into(),
            Closer::Env(e) => format!("`\\end{{{e}}}`"),
        }
    }
}

struct Open {
    closer: Closer,
    opener: Span,
    content: usize,
    line: usize,
}

/// The segments of a file read with delimiters, and whether it has any.
fn delimited_segments(source: &str) -> Result<(Vec<Segment>, bool), LangError> {
    let mut segs = Vec::new();
    let mut any = false;
    let mut open: Option<Open> = None;
    let all: Vec<(Span, usize)> = lines(source).collect();
    let mut n = 0;
    while let Some(&(span, line)) = all.get(n) {
        n += 1;
        let text = span.text(source);
        if open.is_none() && rst::directive(text).is_some() {
            let (block, next) = rst::block(source, &all, n - 1);
            segs.extend(block);
            any = true;
            n = next;
            continue;
        }
        if open.is_none() {
            match classify(text) {
                Line::Skip => continue,
                Line::Plain => {
                    segs.push(Segment {
                        kind: SegmentKind::Plain,
                        span,
                        line,
                    });
                    continue;
                }
                Line::Other => {}
            }
        }
        let bytes = text.as_bytes();
        let mut i = 0;
        while let Some(&b) = bytes.get(i) {
            let at = span.start + i;
            let next = bytes.get(i + 1).copied();
            match (b, &open) {
                (b'%', _) => break,
                (b'\\', _) if matches!(next, Some(b'$' | b'\\' | b'%')) => i += 2,
                (b'\\', None) if matches!(next, Some(b'[' | b'(')) => {
                    let closer = if next == Some(b'[') {
                        Closer::Bracket
                    } else {
                        Closer::Paren
                    };
                    open = Some(Open {
                        closer,
                        opener: Span::new(at, at + 2),
                        content: at + 2,
                        line,
                    });
                    any = true;
                    i += 2;
                }
                (b'\\', Some(o))
                    if (next == Some(b']') && o.closer == Closer::Bracket)
                        || (next == Some(b')') && o.closer == Closer::Paren) =>
                {
                    segs.push(close(o, at));
                    open = None;
                    i += 2;
                }
                (b'\\', None) if matches!(next, Some(b']' | b')')) => {
                    return Err(closes_nothing(Span::new(at, at + 2)));
                }
                (b'\\', _) => {
                    let (env, len) = environment(&text[i..]);
                    match (env, &open) {
                        (Some((true, e)), None) => {
                            open = Some(Open {
                                closer: Closer::Env(e),
                                opener: Span::new(at, at + len),
                                content: at + len,
                                line,
                            });
                            any = true;
                        }
                        (Some((false, e)), Some(o)) if o.closer == Closer::Env(e) => {
                            // an aligning environment keeps its markers, so the LaTeX reader
                            // knows its `&` columns (the 2nd, 4th, … separate equations)
                            if ALIGNING.contains(&e) {
                                segs.push(Segment {
                                    kind: SegmentKind::Math,
                                    span: Span::new(o.opener.start, at + len),
                                    line: o.line,
                                });
                            } else {
                                segs.push(close(o, at));
                            }
                            open = None;
                        }
                        (Some((false, _)), None) => {
                            return Err(closes_nothing(Span::new(at, at + len)));
                        }
                        _ => {}
                    }
                    i += len.max(1);
                }
                (b':', None) if rst::role(&text[i..]).is_some() => {
                    let (start, end, len) = rst::role(&text[i..]).unwrap_or((1, 1, 1));
                    segs.push(Segment {
                        kind: SegmentKind::Math,
                        span: Span::new(at + start, at + end),
                        line,
                    });
                    any = true;
                    i += len;
                }
                (b'<', None) if math_tag(&text[i..]).is_some() => {
                    let len = math_tag(&text[i..]).unwrap_or(1);
                    open = Some(Open {
                        closer: Closer::Tag,
                        opener: Span::new(at, at + len),
                        content: at + len,
                        line,
                    });
                    any = true;
                    i += len;
                }
                (b'<', Some(o)) if o.closer == Closer::Tag && text[i..].starts_with("</math>") => {
                    segs.push(close(o, at));
                    open = None;
                    i += "</math>".len();
                }
                (b'<', None) if text[i..].starts_with("</math>") => {
                    return Err(closes_nothing(Span::new(at, at + "</math>".len())));
                }
                (b'$', None) => {
                    let double = next == Some(b'$');
                    let len = 1 + usize::from(double);
                    open = Some(Open {
                        closer: if double {
                            Closer::DoubleDollar
                        } else {
                            Closer::Dollar
                        },
                        opener: Span::new(at, at + len),
                        content: at + len,
                        line,
                    });
                    any = true;
                    i += len;
                }
                (b'$', Some(o)) if o.closer == Closer::Dollar => {
                    segs.push(close(o, at));
                    open = None;
                    i += 1;
                }
                (b'$', Some(o)) if o.closer == Closer::DoubleDollar => {
                    if next != Some(b'$') {
                        return Err(LangError::syntax(
                            Span::new(at, at + 1),
                            "a single `$` inside `$$…$$`",
                            "`$$` to end the display math",
                        ));
                    }
                    segs.push(close(o, at));
                    open = None;
                    i += 2;
                }
                _ => i += 1,
            }
        }
    }
    if let Some(o) = open {
        return Err(LangError::syntax(
            o.opener,
            format!("this {} is never closed", o.opener.text(source)),
            o.closer.spelling(),
        ));
    }
    Ok((segs, any))
}

/// At a `<`: the length of a `<math>` or `<math display="block">` opening tag, if it is one.
fn math_tag(text: &str) -> Option<usize> {
    let rest = text.strip_prefix("<math")?;
    if rest.starts_with('>') {
        return Some("<math>".len());
    }
    if !rest.starts_with(char::is_whitespace) {
        return None;
    }
    // attributes are short: look no further, so that no line costs quadratic time
    let close = rest.bytes().take(200).position(|b| b == b'>')?;
    Some("<math".len() + close + 1)
}

fn close(o: &Open, at: usize) -> Segment {
    Segment {
        kind: SegmentKind::Math,
        span: Span::new(o.content, at),
        line: o.line,
    }
}

fn closes_nothing(span: Span) -> LangError {
    LangError::syntax(
        span,
        "this closes math that was never opened",
        "an opener before it",
    )
}

/// At a backslash: `\begin{env}` / `\end{env}` of a math environment as (is begin, env) and
/// the length of the command; otherwise the length of the command name.
fn environment(text: &str) -> (Option<(bool, &'static str)>, usize) {
    let name_len = text
        .get(1..)
        .unwrap_or("")
        .find(|c: char| !c.is_ascii_alphabetic())
        .map_or(text.len(), |n| n + 1);
    let name = text.get(1..name_len).unwrap_or("");
    let begin = match name {
        "begin" => true,
        "end" => false,
        _ => return (None, name_len.max(1)),
    };
    let rest = text.get(name_len..).unwrap_or("");
    let spaces = rest.len() - rest.trim_start().len();
    let Some(arg) = rest.trim_start().strip_prefix('{') else {
        return (None, name_len);
    };
    // environment names are short: look no further, so that no line costs quadratic time
    let Some(close) = arg.bytes().take(32).position(|b| b == b'}') else {
        return (None, name_len);
    };
    match MATH_ENVIRONMENTS
        .iter()
        .find(|e| **e == arg.get(..close).unwrap_or("").trim())
    {
        Some(e) => (Some((begin, e)), name_len + spaces + close + 2),
        None => (None, name_len),
    }
}

#[cfg(test)]
mod fuzz;
mod rst;
#[cfg(test)]
mod tests;
