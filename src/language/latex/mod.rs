//! The LaTeX reader: the math that books print, read into book statements.
//!
//! A math segment (the inside of `$…$`, `$$…$$`, `\[…\]` or an equation environment, see
//! [`parse_file`](super::parse_file)) holds one or more **chains** `A = B [= C …]`, each a
//! [`StmtKind::Chain`], and **expressions** without `=`, each a [`StmtKind::Expr`].
//!
//! # What is read
//!
//! - **Numbers**: digits, with an optional decimal point, read exactly (`0.5` is 1/2). As in
//!   LaTeX, digits are separate tokens where an argument takes one: `\frac12` is 1/2,
//!   `x^23` is x²·3, `x_12` is x₁·2; elsewhere a run of digits is one number, spaces or
//!   not (`2 3` is 23, as LaTeX sets it).
//! - **Constants**: `\varepsilon`, `\epsilon`, `ε`, `e` (the dual unit ε); `\pi`, `π`; the
//!   letters `i`, `j`, `k` (quaternion units). A letter with a subscript is a name (`e_1`).
//! - **Names**: every Latin letter is its own symbol (`ij` is i·j, `ab` is a·b); Greek
//!   commands and characters (`\alpha`, `α`, `\Xi`, `\varphi`, `\phi`, …); each with an
//!   optional subscript of letters, digits, Greek letters, commas and upright words
//!   (`\alpha_r`, `\alpha_{t}`, `x_1`, `u_{12}`, `\Xi_{\alpha,1}`, `q_{\mathrm{r}}` is q
//!   with subscript r; `\mathbf{…}` and the other decorations there too). A multi-letter name is written
//!   `\mathrm{rot}` or `\operatorname{rotation}` (letters and digits); followed by `(` it is a
//!   call `\mathrm{rot}(u, \varphi)`. `\mathrm{x}` of one letter is that letter.
//! - **Accents** on names: `\bar`, `\overline` (bar); `\hat`, `\widehat` (hat); `\tilde`,
//!   `\widetilde` (tilde); braced or on one token (`\hat\alpha`); `\tilde{\alpha}_r` and
//!   `\tilde{\alpha_r}` are the same name; a decoration under the accent is dropped
//!   (`\hat{\mathbf{u}}` is u under a hat).
//! - **Decorations** dropped: `\vec{u}`, `\mathbf{u}`, `\boldsymbol{u}`, `\bm{u}`,
//!   `\mathit{u}` are `u` (a subscript after them attaches to the name: `\vec{u}_1`); their
//!   argument is read as a group, so `\mathbf{i}` is the unit i and `\mathit{rot}` is
//!   r·o·t (a word is `\mathrm{rot}`).
//! - **Operators**: `+`, `-`, `−`; `\cdot`, `\times`, `\ast`, `*`, `·`, `⋅`, `×` (a product);
//!   `/` (a division); **juxtaposition** (an implicit product: `3\sqrt{3}`,
//!   `\frac{1}{3}\varepsilon i`). A product is read left to right (`a/b c` is (a/b)·c); a
//!   minus sign binds looser than a product (`-ji` is −(j·i)) and may follow `\cdot`.
//! - **Fractions**: `\frac{a}{b}`, `\dfrac`, `\tfrac`, `\cfrac`, with braced or one-token
//!   arguments (`\frac12`, `\frac\pi3`): a division a/b.
//! - **Roots**: `\sqrt{x}`, `\sqrt3`: the call `sqrt(x)`. `\sqrt[n]{x}` is an error.
//! - **Powers**: `x^2`, `x^n`, `\alpha^{-1}`: an exponent is one token (digit, letter, Greek
//!   letter, constant) or braced. `x^{-1}` needs the braces; `x^2^3` is an error.
//! - **`\cos`, `\sin`** apply to the next atom, as books write them: a `\frac`, a `{…}` group,
//!   a `(…)` or `[…]` group, a name with its subscript, a number, a `\sqrt`, a constant,
//!   another function; with its exponent (`\sin x^2` is sin(x²)), except that after a
//!   bracketed argument the exponent is the call's (`\sin(x)^2` is (sin x)²). So
//!   `\sin \frac{\varphi}{2} u_1 i` is sin(φ/2)·u₁·i, `\cos\varphi` is cos φ, and
//!   `\sin^2 x` is (sin x)². A number followed by a name (a Latin or Greek letter with
//!   its subscript, not the units `i`, `j`, `k`, `e` or `\varepsilon`) is one argument, as
//!   textbooks mean it: `\cos 2\theta` is cos(2θ), `\sin 2x_1` is sin(2x₁), but `\cos 2` is
//!   cos 2 and `\sin 2 i` is (sin 2)·i. `\tan`, `\log`, `\exp` and the other functions are
//!   errors.
//! - **Degrees**: `90^\circ`, `90^{\circ}`, `90°`, `90\degree` (gensymb), `\ang{90}` and
//!   `\ang{12;30;15}` (siunitx: degrees; minutes; seconds, any field empty) are that many
//!   degrees: the base times the degree π/180 (`Constant::Degree`), as the plain syntax reads
//!   `90deg`, so `\cos 60^\circ = \frac12` holds and `22.5^\circ` is exactly π/8. The degree
//!   sign takes the atom before it, as a superscript would (`\frac12^\circ` is half a
//!   degree); a second degree sign or a `^` after it is an error, and so is `\circ` anywhere
//!   else.
//! - **Groups**: `( … )`, `[ … ]`, `{ … }`; sized with `\left( … \right)`, `\left[ …
//!   \right]`, `\bigl( … \bigr)`, `\Big(`, `\bigg(`, `\Bigg(` and their `l`/`r` forms (the
//!   size commands are dropped, but a group's span begins at them, so a claim's text shows
//!   `\big( 1 + 2 \big)`; `\left.` and `\right.` are dropped too). Commas inside `( )` or `[ ]`
//!   make a vector ([`ExprKind::Tuple`](super::ExprKind::Tuple)): `[4, 2, 2]`,
//!   `(\frac13, \frac23, \frac23)`; one item in brackets is just that item. A comma inside
//!   `{ }` is an error. An empty `{}` at the start of a term (`{}+ x`) is dropped.
//!
//! # Layout that is ignored
//!
//! Spaces; `\,` `\;` `\:` `\>` `\!` `\ ` `~` `\quad` `\qquad`; `\displaystyle`,
//! `\textstyle`; `&` (except between equations of an align row, see below); the markers `\begin{…}` and `\end{…}` of `aligned`, `align`, `align*`,
//! `equation`, `equation*`, `gather`, `gather*`, `gathered`, `split`, `multline`,
//! `multline*` (other environments are errors); `\label{…}`, `\tag{…}`, `\tag*{…}`,
//! `\nonumber`, `\notag`; `%` comments to the end of the line (`\%` is not a comment); `\\*`
//! and `\\[4pt]` are `\\`.
//!
//! # Chains
//!
//! - A chain's parts are split at the top-level `=` (not inside brackets or braces).
//! - `\\` ends a row. The next row **continues** the chain when the text before `\\` ends with
//!   `=` or a binary operator (`+`, `-`, `\cdot`, `\times`, `*`, `/`), or the next row starts
//!   (after its `&`) with `=`, `+` or `-`; otherwise it starts a new chain. The empty part
//!   of a row ending in `=` continued by a row starting with `&=` is collapsed:
//!   `\alpha &= \alpha_t \cdot \alpha_r = \\ &= …` is one chain of three parts.
//!   A `\\` inside brackets (a bracket spanning rows) continues the chain.
//! - In `align`, `align*` and `aligned`, the `&` of a row alternate: the 1st, 3rd, … are
//!   alignment points (ignored), the 2nd, 4th, … separate equations set side by side, so
//!   `c &= 1 & d &= 2 \\ c + d &= 3` is three chains. Elsewhere (`split`, plain math) every
//!   `&` is ignored. An `&` between equations inside brackets is an error.
//! - A top-level `,` or `;` separates chains: `i^2 = j^2 = k^2 = -1, ij = k = -ji` is two.
//! - `\text{…}`, `\mbox{…}`, `\textrm{…}`, `\textnormal{…}`, `\textit{…}` and `\intertext{…}`
//!   separate chains (`a = b \quad\text{and}\quad c = d` is two); their words are not read.
//! - A `.`, `,` or `;` ending the segment, a row or the text before `\text` is dropped (books
//!   end display math with a period); a `.` followed by more math is an error.
//! - An empty part (`a = = b`, `= b`, `a =` at the end) is an error.
//!
//! # Errors
//!
//! Relations other than `=` (`\ne`, `\neq`, `<`, `>`, `\le`, `\leq`, `\ge`, `\approx`,
//! `\in`, `\to`, …) say that only `=` claims can be checked. An unknown command is
//! suggested a known one only when it looks like a typo of it (the same first letter, and
//! one edit away for a name of up to five letters: `\alpah`, `\farc`); otherwise the error
//! lists the kinds of commands there are (`\ell` is not taken for `\end`); `\tan`, `\log`, `\exp`, … say which functions there are;
//! sets (`\mathbb{R}`, `\{ \}`), ellipses (`\dots`), other environments (`pmatrix`) and
//! characters outside the list above are errors too; unbalanced brackets and braces point at the opener;
//! nesting deeper than [`LanguageLimits::max_depth`] and numbers longer than
//! [`LanguageLimits::max_digits`] are [`ErrorKind::Limit`](super::ErrorKind::Limit) errors.

mod lexer;
mod parser;
#[cfg(test)]
mod reader_tests;
#[cfg(test)]
mod tests;

use super::ast::{Stmt, StmtKind};
use super::error::LangError;
use super::limits::LanguageLimits;
use super::span::Span;
use lexer::{Tok, Token};

/// The book statements in the math segment `source[span]` (delimiters removed; spans are
/// offsets into the whole `source`), whose first byte is on `line`.
pub(crate) fn parse_math(
    source: &str,
    span: Span,
    line: usize,
    limits: &LanguageLimits,
) -> Result<Vec<Stmt>, LangError> {
    let toks = lexer::lex(source, span)?;
    check_brackets(source, &toks, limits)?;
    let mut stmts = Vec::new();
    for unit in split_statements(&toks)? {
        let parts = split_parts(&unit, span.end)?;
        let mut exprs = Vec::with_capacity(parts.len());
        for (toks, end) in parts {
            exprs.push(parser::parse_part(source, toks, end, limits)?);
        }
        let (Some(first), Some(last)) = (unit.first(), unit.last()) else {
            continue;
        };
        let stmt_span = first.span.to(last.span);
        let kind = if exprs.len() == 1 {
            StmtKind::Expr(exprs.remove(0))
        } else {
            StmtKind::Chain(exprs)
        };
        let before = source.get(span.start..stmt_span.start).unwrap_or("");
        stmts.push(Stmt {
            kind,
            span: stmt_span,
            line: line + before.matches('\n').count(),
        });
    }
    Ok(stmts)
}

fn opener_of(closer: Tok) -> Option<Tok> {
    match closer {
        Tok::RParen => Some(Tok::LParen),
        Tok::RBrack => Some(Tok::LBrack),
        Tok::RBrace => Some(Tok::LBrace),
        _ => None,
    }
}

fn closer_of(opener: Tok) -> &'static str {
    match opener {
        Tok::LParen => "`)`",
        Tok::LBrack => "`]`",
        _ => "`}`",
    }
}

/// Brackets and braces balance, and nest no deeper than the limit.
fn check_brackets(source: &str, toks: &[Token], limits: &LanguageLimits) -> Result<(), LangError> {
    let mut open: Vec<Token> = Vec::new();
    for t in toks {
        match t.tok {
            Tok::LParen | Tok::LBrack | Tok::LBrace => {
                open.push(*t);
                limits.check_depth(open.len(), t.span)?;
            }
            closer => {
                let Some(want) = opener_of(closer) else {
                    continue;
                };
                match open.pop() {
                    Some(o) if o.tok == want => {}
                    Some(o) => {
                        return Err(LangError::syntax(
                            o.span,
                            format!(
                                "this `{}` is closed by `{}`",
                                o.span.text(source),
                                t.span.text(source)
                            ),
                            closer_of(o.tok),
                        ));
                    }
                    None => {
                        return Err(LangError::syntax(
                            t.span,
                            format!("`{}` closes nothing", t.span.text(source)),
                            "an opening bracket before it",
                        ));
                    }
                }
            }
        }
    }
    match open.last() {
        None => Ok(()),
        Some(o) => Err(LangError::syntax(
            o.span,
            format!("this `{}` is never closed", o.span.text(source)),
            closer_of(o.tok),
        )),
    }
}

fn is_binary(t: Tok) -> bool {
    matches!(t, Tok::Eq | Tok::Plus | Tok::Minus | Tok::Mul | Tok::Slash)
}

/// Drops a `.`, `,` or `;` ending `cur`.
fn drop_trailing(cur: &mut Vec<Token>) {
    while matches!(
        cur.last().map(|t| t.tok),
        Some(Tok::Period | Tok::Comma | Tok::Semicolon)
    ) {
        cur.pop();
    }
}

/// The tokens of each statement: the segment split at rows, top-level `,` `;` and text.
fn split_statements(toks: &[Token]) -> Result<Vec<Vec<Token>>, LangError> {
    let mut out = Vec::new();
    let mut cur: Vec<Token> = Vec::new();
    let mut depth = 0usize;
    let mut i = 0;
    while let Some(t) = toks.get(i).copied() {
        let next = toks.get(i + 1).map(|t| t.tok);
        i += 1;
        match t.tok {
            Tok::LParen | Tok::LBrack | Tok::LBrace => depth += 1,
            Tok::RParen | Tok::RBrack | Tok::RBrace => depth = depth.saturating_sub(1),
            Tok::RowSep if depth > 0 => continue,
            Tok::RowSep => {
                drop_trailing(&mut cur);
                let ends_open = cur.last().is_some_and(|t| is_binary(t.tok));
                let next_continues = matches!(next, Some(Tok::Eq | Tok::Plus | Tok::Minus));
                if ends_open || next_continues {
                    if cur.last().map(|t| t.tok) == Some(Tok::Eq) && next == Some(Tok::Eq) {
                        i += 1; // `= \\ &=`: one `=`
                    }
                } else if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
                continue;
            }
            Tok::TextBreak if depth > 0 => {
                return Err(
                    LangError::syntax(t.span, "text inside brackets or braces", "math")
                        .with_suggestion("put the words outside the brackets"),
                );
            }
            Tok::ColSep if depth > 0 => {
                return Err(LangError::syntax(
                    t.span,
                    "an `&` between two equations inside brackets or braces",
                    "the closing bracket before the next equation",
                )
                .with_suggestion("an align row is `a &= b & c &= d`: close brackets before `&`"));
            }
            Tok::TextBreak | Tok::ColSep | Tok::Comma | Tok::Semicolon if depth == 0 => {
                drop_trailing(&mut cur);
                if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
                continue;
            }
            Tok::Period if depth == 0 && !matches!(next, Some(Tok::Digit(_))) => {
                if matches!(
                    next,
                    None | Some(Tok::RowSep | Tok::TextBreak | Tok::ColSep)
                ) {
                    continue;
                }
                return Err(LangError::syntax(
                    t.span,
                    "a `.` in the middle of the math",
                    "an operator, or the end of the math",
                )
                .with_suggestion("end the math at the period, or separate chains with `,`"));
            }
            _ => {}
        }
        cur.push(t);
    }
    drop_trailing(&mut cur);
    if !cur.is_empty() {
        out.push(cur);
    }
    Ok(out)
}

/// A statement's parts, split at top-level `=`, each with where "expected more" points.
fn split_parts(toks: &[Token], segment_end: usize) -> Result<Vec<(&[Token], usize)>, LangError> {
    let mut parts = Vec::new();
    let mut depth = 0usize;
    let mut start = 0;
    for (i, t) in toks.iter().enumerate() {
        match t.tok {
            Tok::LParen | Tok::LBrack | Tok::LBrace => depth += 1,
            Tok::RParen | Tok::RBrack | Tok::RBrace => depth = depth.saturating_sub(1),
            Tok::Eq if depth == 0 => {
                let part = toks.get(start..i).unwrap_or(&[]);
                if part.is_empty() {
                    return Err(empty_part(t.span, start == 0));
                }
                parts.push((part, t.span.start));
                start = i + 1;
            }
            _ => {}
        }
    }
    let last = toks.get(start..).unwrap_or(&[]);
    if last.is_empty() {
        let eq = toks
            .last()
            .map_or(Span::new(segment_end, segment_end), |t| t.span);
        return Err(LangError::syntax(
            eq,
            "nothing after `=`",
            "an expression after `=`",
        ));
    }
    parts.push((last, last.last().map_or(segment_end, |t| t.span.end)));
    Ok(parts)
}

fn empty_part(eq: Span, at_start: bool) -> LangError {
    if at_start {
        LangError::syntax(eq, "nothing before `=`", "an expression before `=`")
    } else {
        LangError::syntax(eq, "nothing between two `=`", "an expression")
    }
}
