//! The plain syntax's tokens, read one at a time from a span of the source: numbers,
//! identifiers, LaTeX-style names (`\hat{\alpha}_t`), operators and brackets. Byte offsets
//! are into the whole source; every error's span lies inside the span being read.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::Pow;

use crate::formula::Accent;
use crate::language::ast::Constant;
use crate::language::error::{ErrorKind, LangError};
use crate::language::limits::LanguageLimits;
use crate::language::names::Name;
use crate::language::span::Span;

mod names;

/// What a token is; its text is `span.text(source)`.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Tok {
    /// A number literal `12` or `0.25` (digits checked against the limit).
    Number,
    /// The degree unit `deg` or `°` written directly after a number literal (`30deg`,
    /// `22.5°`): the next token after that [`Tok::Number`], and only there.
    Degree,
    /// A plain identifier `x`, `alpha_r`, `ξ̃` (possibly a constant or a keyword).
    Ident,
    /// A LaTeX-style name `\alpha_r`, `\hat{\xi}_t`, `\vec{u}`.
    Latex(Box<Name>),
    /// `\pi`, `\varepsilon`, `\epsilon`.
    LatexConstant(Constant),
    /// An accent command without an argument (`\hat`), as `accent \hat = conj3` spells it.
    BareAccent(Accent),
    Plus,
    Minus,
    Star,
    /// `·`, `⋅`, `∙`: a product; in a book line the dot of the notation (dot product between
    /// two vectors).
    Dot,
    /// `×`: a product; in a book line the cross of the notation (cross product between two
    /// vectors).
    Cross,
    Slash,
    Caret,
    /// `†` after an operand: the dagger conjugate mark (`q†`).
    Dagger,
    LParen,
    RParen,
    LBracket,
    RBracket,
    Comma,
    Eq,
    /// The end of the span (an empty span there).
    End,
}

/// A token and where it is.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Token {
    pub tok: Tok,
    pub span: Span,
}

/// A reader of tokens from `source[pos..end]`.
pub(super) struct Lexer<'a> {
    src: &'a str,
    pos: usize,
    end: usize,
    limits: &'a LanguageLimits,
    /// The degree unit read with the number before it, to be the next token.
    unit: Option<Span>,
    /// Where the last degree unit ends (a second one there is an error).
    unit_end: Option<usize>,
    /// Whether this is a book line: a `.` or `,` ending it is punctuation.
    pub(super) book: bool,
    /// The decoration met inside an accent's braces (`\hat{\mathsf{a}}`), for the name.
    inner_decoration: Option<crate::language::names::Decoration>,
}

/// The constants' plain spellings.
pub(super) fn constant_of(ident: &str) -> Option<Constant> {
    Some(match ident {
        "i" => Constant::I,
        "j" => Constant::J,
        "k" => Constant::K,
        "e" | "eps" | "ε" => Constant::Eps,
        "pi" | "π" => Constant::Pi,
        "deg" => Constant::Degree,
        _ => return None,
    })
}

/// The exact value of a checked number literal (`0.25` → 1/4).
pub(super) fn number_value(text: &str) -> Option<BigRational> {
    // the everyday literal, a whole number of a few digits, without a string or a gcd
    if text.len() <= 18 && text.bytes().all(|b| b.is_ascii_digit()) {
        return text
            .parse::<u64>()
            .ok()
            .map(|n| BigRational::from_integer(n.into()));
    }
    let (int, frac) = text.split_once('.').unwrap_or((text, ""));
    let digits = format!("{int}{frac}");
    let numer = BigInt::parse_bytes(digits.as_bytes(), 10)?;
    let denom = Pow::pow(BigInt::from(10u8), frac.len());
    Some(BigRational::new(numer, denom))
}

const COMBINING_ACCENTS: std::ops::RangeInclusive<char> = '\u{0300}'..='\u{036F}';

fn ident_start(c: char) -> bool {
    c == '_' || c.is_alphabetic()
}

fn ident_continue(c: char) -> bool {
    c == '_' || c.is_alphanumeric() || COMBINING_ACCENTS.contains(&c)
}

impl<'a> Lexer<'a> {
    /// A lexer over `source[span]` (a span out of range or off a character boundary is
    /// narrowed to the nearest boundaries inside the source).
    pub(super) fn new(src: &'a str, span: Span, limits: &'a LanguageLimits) -> Self {
        let floor = |mut at: usize| {
            at = at.min(src.len());
            while at > 0 && !src.is_char_boundary(at) {
                at -= 1;
            }
            at
        };
        let end = floor(span.end);
        let pos = floor(span.start).min(end);
        Lexer {
            src,
            pos,
            end,
            limits,
            unit: None,
            unit_end: None,
            inner_decoration: None,
            book: false,
        }
    }

    fn char_at(&self, at: usize) -> Option<char> {
        self.src.get(at..self.end)?.chars().next()
    }

    fn peek(&self) -> Option<char> {
        self.char_at(self.pos)
    }

    /// The character after the one at `self.pos`.
    fn peek2(&self) -> Option<char> {
        let c = self.peek()?;
        self.char_at(self.pos + c.len_utf8())
    }

    fn bump(&mut self) -> Option<char> {
        let c = self.peek()?;
        self.pos += c.len_utf8();
        Some(c)
    }

    fn eat_while(&mut self, f: impl Fn(char) -> bool) {
        while self.peek().is_some_and(&f) {
            self.bump();
        }
    }

    /// The span of the character at `at` (empty at the end).
    fn char_span(&self, at: usize) -> Span {
        Span::new(at, at + self.char_at(at).map_or(0, char::len_utf8))
    }

    fn skip_blanks(&mut self) {
        loop {
            match self.peek() {
                Some(c) if c.is_whitespace() => {
                    self.bump();
                }
                Some('#') => self.eat_while(|c| c != '\n'),
                _ => return,
            }
        }
    }

    /// Whether only blanks (and a comment) follow the character just read.
    fn rest_is_blank(&self) -> bool {
        let rest = self.src.get(self.pos..self.end).unwrap_or("");
        rest.split('#').next().unwrap_or("").trim().is_empty()
    }

    fn skip_spaces(&mut self) {
        self.eat_while(|c| c == ' ' || c == '\t');
    }

    /// The next token; [`Tok::End`] (again and again) at the end.
    pub(super) fn next_token(&mut self) -> Result<Token, LangError> {
        if let Some(span) = self.unit.take() {
            return Ok(Token {
                tok: Tok::Degree,
                span,
            });
        }
        self.skip_blanks();
        let start = self.pos;
        let Some(c) = self.bump() else {
            return Ok(Token {
                tok: Tok::End,
                span: Span::new(self.end, self.end),
            });
        };
        let tok = match c {
            '0'..='9' => return self.number(start),
            // a book line's closing full stop or comma (`ii = -1.`, `ij = k,`)
            '.' | ',' if self.book && self.rest_is_blank() => {
                return Ok(Token {
                    tok: Tok::End,
                    span: Span::new(self.end, self.end),
                });
            }
            '.' if self.peek().is_some_and(|d| d.is_ascii_digit()) => {
                self.eat_while(|d| d.is_ascii_digit());
                let span = Span::new(start, self.pos);
                let text = span.text(self.src);
                return Err(LangError::syntax(
                    span,
                    format!("the number `{text}` starts with a decimal point"),
                    "a digit before the `.`",
                )
                .with_suggestion(format!("write 0{text}")));
            }
            '+' => Tok::Plus,
            '-' | '\u{2212}' => Tok::Minus,
            '*' if self.peek() == Some('*') => {
                return Err(self.doubled(start, "^", "use ^ for powers: x^2"));
            }
            '*' => Tok::Star,
            '·' | '∙' | '⋅' => Tok::Dot,
            '×' => Tok::Cross,
            '/' | '÷' => Tok::Slash,
            '^' => Tok::Caret,
            '†' => Tok::Dagger,
            '(' => Tok::LParen,
            ')' => Tok::RParen,
            '[' => Tok::LBracket,
            ']' => Tok::RBracket,
            ',' => Tok::Comma,
            '=' if self.peek() == Some('=') => {
                let help = "use a single = (claim a = b checks an equation)";
                return Err(self.doubled(start, "=", help));
            }
            '=' => Tok::Eq,
            '\\' => return self.latex(start),
            '°' => return Err(self.stray_degree_sign(start)),
            c if ident_start(c) => {
                self.eat_while(ident_continue);
                // primes end a name: p', p''
                self.eat_while(|c| c == '\'');
                let ident = Span::new(start, self.pos).text(self.src);
                // `q_{r1}`, `q_\epsilon`: the name with its subscript in LaTeX spelling
                if ident.ends_with('_') && matches!(self.peek(), Some('{' | '\\')) {
                    return self.latex_subscripted(start);
                }
                Tok::Ident
            }
            c => return Err(self.unexpected_char(start, c)),
        };
        Ok(Token {
            tok,
            span: Span::new(start, self.pos),
        })
    }

    /// The error for a doubled operator (`**`, `==`) starting at `start`; takes the second.
    fn doubled(&mut self, start: usize, expected: &str, help: &str) -> LangError {
        self.bump();
        let span = Span::new(start, self.pos);
        let text = span.text(self.src);
        LangError::syntax(span, format!("`{text}` is not an operator"), expected)
            .with_suggestion(help)
    }

    /// The length of a degree unit (`°`, or `deg` not followed by more of a name) at `at`.
    fn unit_at(&self, at: usize) -> Option<usize> {
        let rest = self.src.get(at..self.end)?;
        if rest.starts_with('°') {
            return Some('°'.len_utf8());
        }
        let after = rest.strip_prefix("deg")?;
        (!after.starts_with(ident_continue)).then_some(3)
    }

    /// The error for a `°` at `start` that does not stand directly after a number.
    fn stray_degree_sign(&self, start: usize) -> LangError {
        let span = Span::new(start, start + '°'.len_utf8());
        // what stands before it on its line, without the spaces between
        let before = self.src.get(..start).unwrap_or("");
        let trimmed = before.trim_end_matches([' ', '\t']);
        if self.unit_end == Some(trimmed.len()) {
            return LangError::syntax(span, "a second degree sign", "an operator")
                .with_suggestion("write the degree unit once: 30° or 30deg");
        }
        let err = LangError::syntax(
            span,
            "a degree sign `°` stands directly after a number, as in 30°",
            "an expression or an operator",
        );
        let number_start = trimmed
            .rfind(|c: char| !(c.is_ascii_digit() || c == '.'))
            .map_or(0, |i| {
                i + trimmed
                    .get(i..)
                    .and_then(|t| t.chars().next())
                    .map_or(1, char::len_utf8)
            });
        let number = trimmed.get(number_start..).unwrap_or("");
        let after_name = trimmed
            .get(..number_start)
            .is_some_and(|t| t.ends_with(ident_continue));
        if trimmed.len() < before.len()
            && number.starts_with(|c: char| c.is_ascii_digit())
            && !after_name
        {
            return err.with_suggestion(format!("write {number}° without the space"));
        }
        err.with_suggestion(
            "for an angle in degrees that is not a number, multiply by the degree `deg`: \
             x*deg, (a + b)*deg",
        )
    }

    fn unexpected_char(&self, start: usize, c: char) -> LangError {
        let span = Span::new(start, start + c.len_utf8());
        let err = LangError::syntax(
            span,
            format!("unexpected character `{}`", c.escape_debug()),
            "an expression or an operator",
        );
        match c {
            '{' | '}' => err.with_suggestion("braces belong in LaTeX; in plain syntax use ( and )"),
            ';' => err.with_suggestion("write one statement per line"),
            '²' => err.with_suggestion("write ^2 for a square"),
            '³' => err.with_suggestion("write ^3 for a cube"),
            '$' => err.with_suggestion("LaTeX math belongs in book lines, not in plain statements"),
            '\u{FEFF}' => err.with_suggestion(
                "this is a byte-order mark (U+FEFF, invisible), allowed only at the very start of \
                 a file: delete it",
            ),
            _ => err,
        }
    }

    /// Digits, optionally `.` and more digits; no exponent.
    fn number(&mut self, start: usize) -> Result<Token, LangError> {
        self.eat_while(|d| d.is_ascii_digit());
        let full_stop = self.book && {
            let rest = self.src.get(self.pos..self.end).unwrap_or("");
            rest.strip_prefix('.')
                .is_some_and(|r| r.split('#').next().unwrap_or("").trim().is_empty())
        };
        if self.peek() == Some('.') && !full_stop {
            if self.peek2().is_some_and(|d| d.is_ascii_digit()) {
                self.bump();
                self.eat_while(|d| d.is_ascii_digit());
            } else {
                let int = Span::new(start, self.pos).text(self.src).to_string();
                self.bump();
                return Err(LangError::syntax(
                    Span::new(start, self.pos),
                    format!("the number `{int}.` has no digits after the decimal point"),
                    "a digit after the `.`",
                )
                .with_suggestion(format!("write {int} or {int}.0")));
            }
        }
        let span = Span::new(start, self.pos);
        let text = span.text(self.src);
        if self.peek() == Some('.') && text.contains('.') {
            return Err(LangError::syntax(
                Span::new(start, self.pos + 1),
                format!("the number `{text}` has a second decimal point"),
                "an operator",
            ));
        }
        if matches!(self.peek(), Some('e' | 'E')) {
            let mark = self.pos;
            self.bump();
            if matches!(self.peek(), Some('+' | '-')) {
                self.bump();
            }
            if self.peek().is_some_and(|d| d.is_ascii_digit()) {
                let exp_start = mark + 1;
                self.eat_while(|d| d.is_ascii_digit());
                let exp = Span::new(exp_start, self.pos).text(self.src);
                let exp = exp.trim_start_matches('+');
                return Err(LangError::syntax(
                    Span::new(start, self.pos),
                    "there is no scientific notation in the plain syntax",
                    "an exact number",
                )
                .with_suggestion(format!("write {text}*10^{exp}")));
            }
            self.pos = mark;
        }
        let digits = text.bytes().filter(u8::is_ascii_digit).count();
        if digits > self.limits.max_digits {
            return Err(LangError::new(
                ErrorKind::Limit,
                span,
                format!(
                    "the number has {digits} digits, past the limit \
                     LanguageLimits::max_digits = {}",
                    self.limits.max_digits
                ),
            )
            .with_limit(crate::language::LanguageLimit::Digits {
                needed: digits,
                max: self.limits.max_digits,
            })
            .with_suggestion("write it as a product or power of smaller numbers"));
        }
        if let Some(len) = self.unit_at(self.pos) {
            let unit = Span::new(self.pos, self.pos + len);
            self.pos = unit.end;
            if let Some(again) = self.unit_at(self.pos) {
                return Err(LangError::syntax(
                    Span::new(unit.start, self.pos + again),
                    format!(
                        "`{}` has two degree units",
                        Span::new(start, self.pos + again).text(self.src)
                    ),
                    "one degree unit",
                )
                .with_suggestion(format!("write {text}{}", unit.text(self.src))));
            }
            self.unit = Some(unit);
            self.unit_end = Some(unit.end);
        }
        Ok(Token {
            tok: Tok::Number,
            span,
        })
    }
}

#[cfg(test)]
mod number_tests {
    use super::number_value;
    use crate::Rational;
    use num_bigint::BigInt;

    #[test]
    fn whole_numbers_and_decimals_are_exact() {
        let r = |n: i64, d: i64| Some(Rational::new(BigInt::from(n), BigInt::from(d)));
        assert_eq!(number_value("0"), r(0, 1));
        assert_eq!(number_value("007"), r(7, 1));
        assert_eq!(
            number_value("999999999999999999"),
            r(999_999_999_999_999_999, 1)
        );
        assert_eq!(number_value("2.50"), r(5, 2));
        assert_eq!(number_value(".5"), r(1, 2));
        // past a machine word the digits are read as a big integer
        let big = "18446744073709551616000";
        assert_eq!(
            number_value(big),
            Some(Rational::from_integer(big.parse::<BigInt>().unwrap()))
        );
        assert_eq!(number_value(""), None);
    }
}
