//! The plain syntax: statements (`let`, `claim`, `print`, `accent`, chains) and expressions,
//! read into the [syntax tree](crate::language::Expr).
//!
//! # Grammar
//!
//! One statement per line; `#` starts a comment that runs to the end of the line; spaces,
//! tabs and line breaks between tokens are ignored.
//!
//! ```text
//! statement  = "let" target "=" expr
//!            | "claim" expr "=" expr { "=" expr }       Claim: two or more parts
//!            | "print" expr
//!            | "accent" accent "=" kind                 the same as notation accent = kind
//!            | "notation" setting { "," setting }       see Notation: tuple = xyzw, …
//!            | expr { "=" expr }                        Chain (two or more parts), or Expr
//! target     = name                                     not a constant, not a keyword
//!            | "(" name "," name { "," name } ")"        destructuring; also with [ ]
//! accent     = "\bar" | "\overline" | "bar" | "\hat" | "\widehat" | "hat"
//!            | "\tilde" | "\widetilde" | "tilde"
//! kind       = "conj1" | "first" | "conj2" | "second" | "conj3" | "third"
//!
//! expr       = product { ( "+" | "-" ) product }        one flat Sum node
//! product    = unary { ( "*" | "/" ) unary }            one flat Product node
//! unary      = "-" unary | power                        -x^2 is -(x^2)
//! power      = primary [ "^" unary ]                    2^3^2 is 2^(3^2); 2^-1 is allowed
//! primary    = number [ unit ] | constant | name      30deg, 22.5° (no space before the unit)
//!            | callee "(" [ expr { "," expr } ] ")"     a call (any name; f() too)
//!            | "(" expr ")" | "[" expr "]"              grouping
//!            | "(" expr "," expr { "," expr } ")"       a tuple; also with [ ]
//! callee     = ident | latex-name                       the name as written; f (x) too
//!
//! number     = digit { digit } [ "." digit { digit } ]  exact: 0.25 is 1/4
//! unit       = "deg" | "°"                              degrees: 30deg is 30·π/180 = π/6
//! constant   = "i" | "j" | "k"                          the quaternion units
//!            | "e" | "eps" | "ε" | "\varepsilon" | "\epsilon"    the dual unit ε
//!                                                       (`e` is a name after `let e = …`)
//!            | "pi" | "π" | "\pi"
//!            | "deg"                                    the degree π/180: x*deg
//! name       = ident | latex-name
//! ident      = ( letter | "_" ) { letter | digit | "_" | combining-accent } { "'" }
//!              alpha_r is alpha with subscript r; α̂ (U+0302) is alpha under a hat;
//!              p' and p'' are names (the LaTeX p', p''), p_1' is p' with subscript 1
//! latex-name = ( greek | accent-cmd "{" inner "}" | decoration "{" inner "}" ) [ sub ]
//!              \alpha_r  \Xi_1  \alpha_{t}  \tilde{\xi}  \hat{\alpha}_t  \tilde{\alpha_r}
//! inner      = ( greek | letter { letter | digit } ) [ sub ]     (one subscript in all)
//!            | decoration "{" inner "}"                 only inside an accent: \hat{\vec{u}}
//! accent-cmd = "\bar" | "\overline" | "\hat" | "\widehat" | "\tilde" | "\widetilde"
//! decoration = "\vec" | "\mathbf" | "\boldsymbol" | "\bm"         marked decorated
//!            | "\mathrm" | "\mathsf" | "\mathit" | "\text"     dropped: \mathsf{a} is a
//! sub        = "_" ( letter | digit | greek | "\epsilon" ) | "_{" { subchar } "}"
//! subchar    = letter | digit | greek | "\epsilon" | "," | "^*" | "'" | "\mathrm{" … "}"
//!              also after a plain identifier: q_{r1}, q_\epsilon, R_{q^*} are the LaTeX
//!              reader's names (q_\epsilon, q_{\varepsilon} and q_ε are one name, q_epsilon)
//! greek      = "\alpha" | "\beta" | … | "\Omega"         (see Name)
//! letter     = any Unicode letter        digit = 0–9 (in a name, any Unicode digit too)
//! ```
//!
//! Operators: `+`, `-` (also `−`, U+2212), `*` (also `·`, `×`, `∙`, `⋅`), `/`, `^`. In
//! `let`, `claim` and `print` there is no implicit multiplication (`2 pi` and `2pi` are
//! errors: write `2*pi`); a book line (no keyword, in a file with no `$`) multiplies what
//! stands side by side as books do (`2(a + b)`, `(a + b)(c + d)`, `q r`, `e(x + y)`; a name
//! before a group is applied to it: a book's function, or a bound value times the group), and
//! a `.` or `,` ending it is punctuation. There is no unary `+`, no
//! scientific notation (`1e5`: write `1*10^5`), and a decimal needs a digit on both sides of
//! its point (`.5`: write `0.5`).
//!
//! **Degrees.** A degree unit, `deg` or `°`, written directly after a number literal makes
//! that number an angle in degrees: `30deg`, `30°`, `-30deg`, `22.5°` (decimals are exact:
//! π/8). It is a unit, not a multiplication, and it belongs to the literal alone: `1/2deg` is
//! 1/(2°), so half a degree is `0.5deg`. Any other expression in degrees is multiplied by the
//! constant `deg`, π/180: `x*deg`, `(a + b)*deg` (`30*deg` is `30deg`); `x deg`, `30 deg`,
//! `x°`, `30°°` and `deg30` are errors that say what to write. The LaTeX reader reads
//! `30^\circ`, `30°` and `\ang{30}` the same way.
//!
//! A constant's spelling with a subscript or more letters is a
//! name (`e_1`, `\pi_1`, `pi2`). In a book line (a line without a keyword, in a file with no
//! `$`), a name of several Latin letters that is not a function (`ij`) reads two ways, the
//! name and the product of its letters (i·j): unless `let ij = …` binds it, a claim that
//! depends on which is ambiguous. `let`, `claim`, `print`, `accent` and `notation` begin
//! statements and
//! cannot be bound; a line starting with a near miss followed by a name (`lett a = 1`) is an
//! error that suggests the keyword.
//!
//! Nesting (brackets, calls, powers, unary minus) is bounded by
//! [`LanguageLimits::max_depth`]; a number has at most [`LanguageLimits::max_digits`]
//! digits. Every error is a [`LangError`] whose span lies inside the text read (an empty
//! span at its end when the text ends too early).

// `LangError` is 192 bytes; whether to box it is the language layer's decision (error.rs),
// and every reader returns it, so the lint is silenced here rather than worked around.

#[cfg(test)]
mod fuzz;

mod lexer;
mod notation;
mod parser;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_book;
#[cfg(test)]
mod tests_names;
pub(crate) mod words;

use crate::formula::Accent;

use super::ast::{Constant, Expr, Mark, Stmt, StmtKind};
use super::error::{LangError, suggest};
use super::limits::LanguageLimits;
use super::names::Name;
use super::notation::Setting;
use super::span::Span;

use lexer::{Tok, Token, constant_of};
use parser::{Parser, describe};

/// The statement keywords.
const KEYWORDS: [&str; 5] = ["let", "claim", "print", "accent", "notation"];

/// One plain expression in `source[span]` (spans are offsets into the whole `source`).
pub(crate) fn parse_expression(
    source: &str,
    span: Span,
    limits: &LanguageLimits,
) -> Result<Expr, LangError> {
    let mut p = Parser::new(source, span, limits);
    // `let a = 2`, `let*a`: a statement where one expression is read
    let first = p.peek()?.clone();
    let word = first.span.text(source);
    if first.tok == Tok::Ident && KEYWORDS.contains(&word) {
        return Err(LangError::syntax(
            first.span,
            format!("`{word}` starts a statement, and this is read as one expression"),
            "an expression",
        )
        .with_suggestion(
            "give only the expression here (sqrt(2)^2); statements belong in a file for `run`",
        ));
    }
    let e = p.expr()?;
    finish(&mut p, "an operator or the end of the expression")?;
    Ok(e)
}

/// The settings of a notation text (what [`Notation::read`](super::Notation::read) reads):
/// one line or more, each the settings of a `notation` statement (`\cdot = dot, \hat =
/// conj2`), a whole `notation …` or `accent …` statement, empty, or a `#` comment.
pub(crate) fn notation_settings(
    source: &str,
    limits: &LanguageLimits,
) -> Result<Vec<Setting>, LangError> {
    limits.check_input(source)?;
    let mut settings = Vec::new();
    let mut start = 0;
    for (n, text) in source.split('\n').enumerate() {
        let span = Span::new(start, start + text.len());
        start = span.end + 1;
        let trimmed = text.trim();
        if trimmed.is_empty() || trimmed.starts_with('#') {
            continue;
        }
        let word = trimmed.split(|c: char| !c.is_alphanumeric()).next();
        let kind = if matches!(word, Some("notation" | "accent")) {
            let stmt = parse_statement(source, span, n + 1, limits)?;
            stmt.kind
        } else if matches!(word, Some(w) if KEYWORDS.contains(&w)) {
            let at = text.len() - text.trim_start().len();
            let w = word.unwrap_or_default();
            return Err(LangError::syntax(
                Span::new(span.start + at, span.start + at + w.len()),
                format!("a notation has settings, not a `{w}` statement"),
                "KEY = VALUE",
            )
            .with_suggestion("write settings such as \\cdot = dot, \\hat = conj2"));
        } else {
            notation::notation_statement(source, span)?
        };
        if let StmtKind::Notation(s) = kind {
            settings.extend(s);
        }
    }
    Ok(settings)
}

/// One plain statement line in `source[span]` starting on `line`.
pub(crate) fn parse_statement(
    source: &str,
    span: Span,
    line: usize,
    limits: &LanguageLimits,
) -> Result<Stmt, LangError> {
    let mut p = Parser::new(source, span, limits);
    let first = p.peek()?.clone();
    let start = first.span.start;
    let word = first.span.text(source);
    let kind = match (&first.tok, word) {
        (Tok::End, _) => {
            return Err(LangError::syntax(
                first.span,
                "an empty statement",
                "a statement",
            ));
        }
        (Tok::Ident, "let") => {
            p.bump()?;
            let_statement(&mut p)?
        }
        (Tok::Ident, "claim") => {
            p.bump()?;
            let parts = chain(&mut p)?;
            if parts.len() < 2 {
                let at = Span::new(p.last_end, p.last_end);
                return Err(
                    LangError::syntax(at, "a claim needs an equation: `claim A = B`", "=")
                        .with_suggestion("to show a value, write `print` instead"),
                );
            }
            StmtKind::Claim(parts)
        }
        (Tok::Ident, "print") => {
            p.bump()?;
            StmtKind::Print(p.expr()?)
        }
        (Tok::Ident, "accent") => {
            p.bump()?;
            accent_statement(&mut p)?
        }
        (Tok::Ident, "notation") => {
            let rest = Span::new(first.span.end, span.end.max(first.span.end));
            let kind = notation::notation_statement(source, rest)?;
            let end = source.get(..span.end).unwrap_or(source).trim_end().len();
            return Ok(Stmt {
                kind,
                span: Span::new(start, end.max(first.span.end)),
                line,
            });
        }
        (Tok::Ident, _) => {
            misspelled_keyword(&mut p, &first)?;
            chain_or_expr(book_parts(&mut p)?)
        }
        _ => chain_or_expr(book_parts(&mut p)?),
    };
    let context = match kind {
        StmtKind::Print(_) => "an operator or the end of the line (print shows one value)",
        StmtKind::Let { .. } => "an operator or the end of the line (let binds one value)",
        _ => "an operator or the end of the line",
    };
    finish(&mut p, context)?;
    Ok(Stmt {
        kind,
        span: Span::new(start, p.last_end),
        line,
    })
}

/// A line `lett a = 1`: an identifier followed by a name, the first close to a keyword.
fn misspelled_keyword(p: &mut Parser<'_>, first: &Token) -> Result<(), LangError> {
    let followed_by_name = matches!(
        p.peek_at(1).map(|t| &t.tok),
        Ok(Tok::Ident | Tok::Latex(_) | Tok::LatexConstant(_) | Tok::BareAccent(_))
    );
    let word = first.span.text(p.src);
    match suggest(word, KEYWORDS) {
        Some(k) if followed_by_name => Err(LangError::syntax(
            first.span,
            format!("`{word}` is not a keyword"),
            "a keyword (let, claim, print, accent, notation) or an expression",
        )
        .with_suggestion(format!("did you mean `{k}`?"))),
        _ => Ok(()),
    }
}

fn chain_or_expr(mut parts: Vec<Expr>) -> StmtKind {
    match (parts.pop(), parts.is_empty()) {
        (Some(only), true) => StmtKind::Expr(only),
        (Some(last), false) => {
            parts.push(last);
            StmtKind::Chain(parts)
        }
        (None, _) => StmtKind::Chain(parts),
    }
}

/// A book line's parts: a name of several Latin letters in them reads two ways (`ij`).
fn book_parts(p: &mut Parser<'_>) -> Result<Vec<Expr>, LangError> {
    p.set_book();
    let mut parts = chain(p)?;
    for part in &mut parts {
        words::letters_or_name(part, p.src);
    }
    Ok(parts)
}

/// `expr { "=" expr }`, refusing an `=` with an empty side.
fn chain(p: &mut Parser<'_>) -> Result<Vec<Expr>, LangError> {
    let mut parts = Vec::new();
    loop {
        let next = p.peek()?;
        if next.tok == Tok::Eq {
            let msg = if parts.is_empty() {
                "`=` with nothing before it"
            } else {
                "two `=` with nothing between them"
            };
            return Err(LangError::syntax(next.span, msg, "an expression")
                .with_suggestion("`=` needs an expression on both sides"));
        }
        parts.push(p.expr()?);
        if p.peek()?.tok != Tok::Eq {
            return Ok(parts);
        }
        let eq = p.bump()?;
        if p.peek()?.tok == Tok::End {
            return Err(
                LangError::syntax(eq.span, "`=` with nothing after it", "an expression")
                    .with_suggestion("`=` needs an expression on both sides"),
            );
        }
    }
}

/// After `let`: a target, `=` and the value.
fn let_statement(p: &mut Parser<'_>) -> Result<StmtKind, LangError> {
    let next = p.peek()?.clone();
    let names = match next.tok {
        Tok::LParen | Tok::LBracket => destructuring(p)?,
        _ => vec![binding_name(p)?],
    };
    let eq = p.peek()?.clone();
    if eq.tok != Tok::Eq {
        let err = LangError::syntax(
            eq.span,
            format!(
                "expected `=` after the name, found {}",
                describe(&eq, p.src)
            ),
            "=",
        );
        return Err(if eq.tok == Tok::LParen {
            err.with_suggestion(
                "the plain syntax has no function definitions: bind a value, let f = …",
            )
        } else {
            err.with_suggestion("write let NAME = EXPR")
        });
    }
    p.bump()?;
    if p.peek()?.tok == Tok::End {
        return Err(
            LangError::syntax(eq.span, "`=` with nothing after it", "an expression")
                .with_suggestion("write the value to bind after the `=`"),
        );
    }
    let value = p.expr()?;
    Ok(StmtKind::Let { names, value })
}

/// `( name, name, … )` or the same in `[ ]`: two or more distinct names.
fn destructuring(p: &mut Parser<'_>) -> Result<Vec<Name>, LangError> {
    let open = p.bump()?;
    let mut names: Vec<(Name, Span)> = Vec::new();
    loop {
        let at = p.peek()?.span;
        let name = binding_name(p)?;
        if let Some((_, first)) = names.iter().find(|(n, _)| *n == name) {
            return Err(LangError::syntax(
                at,
                format!("`{}` is bound twice here", first.text(p.src)),
                "a different name",
            ));
        }
        names.push((name, at));
        if p.peek()?.tok != Tok::Comma {
            break;
        }
        p.bump()?;
    }
    let close = p.close(&open)?;
    if names.len() < 2 {
        let only = names.first().map_or("x", |(_, s)| s.text(p.src));
        return Err(LangError::syntax(
            open.span.to(close),
            "taking a vector apart needs two or more names",
            "`,` and another name",
        )
        .with_suggestion(format!("to bind one value write let {only} = …")));
    }
    Ok(names.into_iter().map(|(n, _)| n).collect())
}

/// A name to bind: not a constant, not a keyword.
fn binding_name(p: &mut Parser<'_>) -> Result<Name, LangError> {
    let tok = p.peek()?.clone();
    let text = tok.span.text(p.src);
    let constant = match &tok.tok {
        // `let e = …` binds the name `e`: from then on `e` is that name (`eps`, `ε` and
        // `\varepsilon` stay the dual unit)
        Tok::Ident if text == "e" => None,
        Tok::Ident => constant_of(text),
        Tok::LatexConstant(c) => Some(*c),
        _ => None,
    };
    if let Some(c) = constant {
        let what = match c {
            Constant::I | Constant::J | Constant::K => format!("the quaternion unit {text}"),
            Constant::Eps => "the dual unit ε (a bound `e` is a name)".to_string(),
            Constant::Pi => "the constant π".to_string(),
            Constant::Degree => "the degree, the angle π/180".to_string(),
        };
        return Err(LangError::syntax(
            tok.span,
            format!("`{text}` is {what}, not a name to bind"),
            "a name",
        )
        .with_suggestion(format!(
            "pick another name, e.g. {}1",
            text.trim_start_matches('\\')
        )));
    }
    let name = match tok.tok {
        Tok::Ident if KEYWORDS.contains(&text) => {
            return Err(LangError::syntax(
                tok.span,
                format!("`{text}` is a keyword, not a name to bind"),
                "a name",
            )
            .with_suggestion("pick another name"));
        }
        Tok::Ident => Name::from_plain(text),
        Tok::Latex(name) => *name,
        _ => {
            return Err(LangError::syntax(
                tok.span,
                format!("expected a name, found {}", describe(&tok, p.src)),
                "a name",
            ));
        }
    };
    p.bump()?;
    Ok(name)
}

/// After `accent`: the accent, `=` and the kind of conjugate.
fn accent_statement(p: &mut Parser<'_>) -> Result<StmtKind, LangError> {
    let tok = p.peek()?.clone();
    let text = tok.span.text(p.src);
    let expected = "an accent: \\bar, \\hat or \\tilde";
    let accent = match (&tok.tok, text) {
        (Tok::BareAccent(a), _) => *a,
        (Tok::Ident, "bar") => Accent::Bar,
        (Tok::Ident, "hat") => Accent::Hat,
        (Tok::Ident, "tilde") => Accent::Tilde,
        (Tok::Ident, _) => {
            let err = LangError::syntax(tok.span, format!("`{text}` is not an accent"), expected);
            return Err(match suggest(text, ["bar", "hat", "tilde"]) {
                Some(s) => err.with_suggestion(format!("did you mean `{s}`?")),
                None => err,
            });
        }
        (Tok::Latex(_), _) => {
            return Err(LangError::syntax(
                tok.span,
                "an accent statement names the accent alone",
                expected,
            )
            .with_suggestion("write accent \\hat = conj3"));
        }
        _ => {
            return Err(LangError::syntax(
                tok.span,
                format!("expected an accent, found {}", describe(&tok, p.src)),
                expected,
            )
            .with_suggestion("write accent \\hat = conj3"));
        }
    };
    p.bump()?;
    let eq = p.peek()?.clone();
    if eq.tok != Tok::Eq {
        return Err(LangError::syntax(
            eq.span,
            format!(
                "expected `=` after the accent, found {}",
                describe(&eq, p.src)
            ),
            "=",
        )
        .with_suggestion("write accent \\hat = conj3"));
    }
    p.bump()?;
    let tok = p.peek()?.clone();
    let text = tok.span.text(p.src);
    let kinds = ["conj1", "conj2", "conj3", "first", "second", "third"];
    let kind = match (&tok.tok, notation::conjugate_kind(text)) {
        (Tok::Ident, Some(kind)) => kind,
        _ => {
            let err = LangError::syntax(
                tok.span,
                format!(
                    "expected the kind of conjugate, found {}",
                    describe(&tok, p.src)
                ),
                "conj1, conj2 or conj3 (first, second, third)",
            );
            let close = suggest(text, kinds).filter(|_| tok.tok == Tok::Ident);
            return Err(match close {
                Some(s) if !text.starts_with("conj") => {
                    err.with_suggestion(format!("did you mean `{s}`?"))
                }
                _ => err.with_suggestion(
                    "write conj1 (the quaternion conjugate), conj2 (the dual-number \
                     conjugate) or conj3 (both)",
                ),
            });
        }
    };
    p.bump()?;
    let mark = match accent {
        Accent::Bar => Mark::Bar,
        Accent::Hat => Mark::Hat,
        Accent::Tilde => Mark::Tilde,
    };
    Ok(StmtKind::Notation(vec![Setting::Conjugate(mark, kind)]))
}

/// The end of the text, or an error naming what is left over.
fn finish(p: &mut Parser<'_>, expected: &str) -> Result<(), LangError> {
    let tok = p.peek()?.clone();
    let text = tok.span.text(p.src);
    let err = |msg: String| LangError::syntax(tok.span, msg, expected);
    Err(match tok.tok {
        Tok::End => return Ok(()),
        Tok::RParen | Tok::RBracket => err(format!("`{text}` closes nothing")),
        Tok::Comma => err("a `,` outside brackets".to_string())
            .with_suggestion("write a vector in brackets: (x, y, z)"),
        Tok::Eq => err("unexpected `=`".to_string())
            .with_suggestion("to check an equation write claim A = B"),
        _ => err(format!("unexpected {}", describe(&tok, p.src))),
    })
}
