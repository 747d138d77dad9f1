//! The LaTeX lexer: a math segment to tokens, with the layout (spacing, `&`, environment
//! markers, labels, comments, `\left`/`\right` and size commands) already dropped.

use super::super::ast::Constant;
use super::super::error::LangError;
use super::super::names::greek;
use super::super::span::Span;

mod unknown;
use unknown::unknown_command;

/// A token of a math segment.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Tok {
    /// One decimal digit (LaTeX reads `\frac12` digit by digit; the parser joins runs).
    Digit(u8),
    /// A Latin letter: each is its own symbol.
    Letter(char),
    /// A Greek letter (canonical name), from a command or a character.
    Greek(&'static str),
    /// `\varepsilon`, `\epsilon`, `ε`, `\pi`, `π`.
    Const(Constant),
    /// A command the parser handles (`frac`, `sqrt`, `cos`, `hat`, `mathrm`, …).
    Cmd(&'static str),
    LBrace,
    RBrace,
    LParen,
    RParen,
    LBrack,
    RBrack,
    Caret,
    Underscore,
    Plus,
    Minus,
    /// `\cdot`, `\times`, `*`, `·`, `⋅`, `×`.
    Mul,
    Slash,
    Eq,
    Comma,
    Semicolon,
    Period,
    /// `\\`: a row break.
    RowSep,
    /// `\text{…}`, `\mbox{…}`, `\intertext{…}`: words between chains.
    TextBreak,
    /// The 2nd, 4th, … `&` of a row of `align`, `align*` or `aligned`: it separates two
    /// equations set side by side.
    ColSep,
    /// `^\circ`, `^{\circ}`, `°`, `\degree`, `\textdegree`: the degree sign.
    Degree,
}

/// A token and where it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Token {
    pub(super) tok: Tok,
    pub(super) span: Span,
}

/// Commands that become a [`Tok::Cmd`], with the name the parser matches on.
const STRUCTURAL: &[&str] = &[
    "frac",
    "dfrac",
    "tfrac",
    "cfrac",
    "sqrt",
    "cos",
    "sin",
    "bar",
    "overline",
    "hat",
    "widehat",
    "tilde",
    "widetilde",
    "vec",
    "mathbf",
    "boldsymbol",
    "bm",
    "mathit",
    "mathrm",
    "operatorname",
    "ang",
];

/// Commands dropped without a trace (spacing, sizes, numbering).
const IGNORED: &[&str] = &[
    "quad",
    "qquad",
    "nonumber",
    "notag",
    "displaystyle",
    "textstyle",
];

/// `\left`, `\right` and the size commands: dropped, the delimiter after them kept.
const SIZES: &[&str] = &[
    "left", "right", "big", "Big", "bigg", "Bigg", "bigl", "bigr", "Bigl", "Bigr", "biggl",
    "biggr", "Biggl", "Biggr",
];

/// Commands that take one braced argument which is dropped with them.
const IGNORED_WITH_ARG: &[&str] = &["label", "tag"];

/// Commands whose braced argument is words: they separate chains.
const TEXT: &[&str] = &[
    "text",
    "mbox",
    "textrm",
    "textnormal",
    "textit",
    "intertext",
];

/// Environments whose `\begin{…}` / `\end{…}` markers are layout.
const ENVIRONMENTS: &[&str] = &[
    "aligned",
    "align",
    "align*",
    "equation",
    "equation*",
    "gather",
    "gather*",
    "split",
    "gathered",
    "multline",
    "multline*",
];

/// Environments whose rows hold several equations, `&` alternating between alignment points
/// and equation columns.
const ALIGNING: &[&str] = &["aligned", "align", "align*"];

/// Relations other than `=`.
const RELATIONS: &[&str] = &[
    "ne",
    "neq",
    "le",
    "leq",
    "ge",
    "geq",
    "lt",
    "gt",
    "approx",
    "equiv",
    "sim",
    "simeq",
    "cong",
    "propto",
    "leqslant",
    "geqslant",
    "in",
    "notin",
    "subset",
    "subseteq",
    "to",
    "mapsto",
    "implies",
    "iff",
    "Rightarrow",
    "Leftrightarrow",
    "ll",
    "gg",
];

/// The Greek commands (without backslash) that [`greek`] knows.
const GREEK_COMMANDS: &[&str] = &[
    "alpha", "beta", "gamma", "delta", "zeta", "eta", "theta", "iota", "kappa", "lambda", "mu",
    "nu", "xi", "rho", "sigma", "tau", "upsilon", "varphi", "phi", "chi", "psi", "omega", "Gamma",
    "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Upsilon", "Phi", "Psi", "Omega", "vartheta",
    "varrho", "varsigma", "varkappa",
];

/// The tokens of `source[span]`.
pub(super) fn lex(source: &str, span: Span) -> Result<Vec<Token>, LangError> {
    let mut lx = Lexer {
        src: source,
        pos: span.start,
        end: span.end.min(source.len()),
        out: Vec::new(),
        envs: Vec::new(),
    };
    if span.start > lx.end || !source.is_char_boundary(span.start) {
        return Err(LangError::syntax(
            span,
            "the math segment is not inside the text",
            "math",
        ));
    }
    lx.run()?;
    Ok(lx.out)
}

struct Lexer<'a> {
    src: &'a str,
    pos: usize,
    end: usize,
    out: Vec<Token>,
    /// The open environments, innermost last: whether it is aligning, and the `&` of its row
    /// so far.
    envs: Vec<(bool, usize)>,
}

impl Lexer<'_> {
    fn peek(&self) -> Option<char> {
        self.src.get(self.pos..self.end)?.chars().next()
    }

    fn push(&mut self, tok: Tok, start: usize) {
        self.out.push(Token {
            tok,
            span: Span::new(start, self.pos),
        });
    }

    fn run(&mut self) -> Result<(), LangError> {
        while let Some(c) = self.peek() {
            let start = self.pos;
            self.pos += c.len_utf8();
            let tok = match c {
                c if c.is_whitespace() || c == '~' => continue,
                '&' => match self.envs.last_mut() {
                    Some((true, amps)) => {
                        *amps += 1;
                        if *amps % 2 == 1 {
                            continue;
                        }
                        Tok::ColSep
                    }
                    _ => continue,
                },
                '%' => {
                    self.skip_comment();
                    continue;
                }
                '\\' => match self.command(start)? {
                    Some(tok) => tok,
                    None => continue,
                },
                '0'..='9' => Tok::Digit(c as u8 - b'0'),
                'a'..='z' | 'A'..='Z' => Tok::Letter(c),
                '{' => Tok::LBrace,
                '}' => Tok::RBrace,
                '(' => Tok::LParen,
                ')' => Tok::RParen,
                '[' => Tok::LBrack,
                ']' => Tok::RBrack,
                '^' if self.degree_sign() => Tok::Degree,
                '^' => Tok::Caret,
                '°' => Tok::Degree,
                '_' => Tok::Underscore,
                '+' => Tok::Plus,
                '-' | '−' => Tok::Minus,
                '*' | '·' | '⋅' | '×' => Tok::Mul,
                '/' => Tok::Slash,
                '=' => Tok::Eq,
                ',' => Tok::Comma,
                ';' => Tok::Semicolon,
                '.' => Tok::Period,
                'ε' | 'ϵ' => Tok::Const(Constant::Eps),
                'π' => Tok::Const(Constant::Pi),
                '<' | '>' | '≠' | '≤' | '≥' | '≈' | '≡' => {
                    return Err(relation(Span::new(start, self.pos)));
                }
                c => match greek(c.encode_utf8(&mut [0; 4])) {
                    Some(g) => Tok::Greek(g),
                    None => {
                        return Err(LangError::syntax(
                            Span::new(start, self.pos),
                            format!("unexpected character `{c}` in math"),
                            "a number, a letter, a LaTeX command or an operator",
                        ));
                    }
                },
            };
            self.push(tok, start);
        }
        Ok(())
    }

    fn skip_comment(&mut self) {
        let rest = self.src.get(self.pos..self.end).unwrap_or("");
        self.pos = rest.find('\n').map_or(self.end, |i| self.pos + i);
    }

    /// After a backslash at `start`: the token of the command, or `None` for layout.
    fn command(&mut self, start: usize) -> Result<Option<Tok>, LangError> {
        let Some(c) = self.peek() else {
            return Err(LangError::syntax(
                Span::new(start, self.pos),
                "a lone backslash ends the math",
                "a command after `\\`",
            ));
        };
        if !c.is_ascii_alphabetic() {
            self.pos += c.len_utf8();
            let here = Span::new(start, self.pos);
            return match c {
                ',' | ';' | ':' | '!' | ' ' | '\t' | '\n' | '\r' | '>' => Ok(None),
                '\\' => {
                    self.skip_row_options();
                    if let Some((_, amps)) = self.envs.last_mut() {
                        *amps = 0;
                    }
                    Ok(Some(Tok::RowSep))
                }
                '{' | '}' => Err(LangError::syntax(
                    here,
                    "set braces `\\{ \\}` are not part of an expression",
                    "an expression",
                )
                .with_suggestion("group with `( )` or `{ }`")),
                _ => Err(LangError::syntax(
                    here,
                    format!("`\\{c}` is not supported in math"),
                    "an expression",
                )),
            };
        }
        let name_start = self.pos;
        while self.peek().is_some_and(|c| c.is_ascii_alphabetic()) {
            self.pos += 1;
        }
        let name = self.src.get(name_start..self.pos).unwrap_or("");
        let here = Span::new(start, self.pos);
        if let Some(s) = STRUCTURAL.iter().find(|s| **s == name) {
            return Ok(Some(Tok::Cmd(s)));
        }
        if SIZES.contains(&name) {
            return Ok(self.sized_delimiter());
        }
        if IGNORED.contains(&name) {
            return Ok(None);
        }
        if IGNORED_WITH_ARG.contains(&name) {
            self.skip_spaces();
            if self.peek() == Some('*') {
                self.pos += 1; // `\tag*{…}`
            }
            self.braced_argument(here)?;
            return Ok(None);
        }
        if TEXT.contains(&name) {
            self.braced_argument(here)?;
            return Ok(Some(Tok::TextBreak));
        }
        match name {
            "varepsilon" | "epsilon" => return Ok(Some(Tok::Const(Constant::Eps))),
            "pi" => return Ok(Some(Tok::Const(Constant::Pi))),
            "cdot" | "times" | "ast" => return Ok(Some(Tok::Mul)),
            "degree" | "textdegree" => return Ok(Some(Tok::Degree)),
            "begin" | "end" => {
                let (arg, arg_span) = self.braced_argument(here)?;
                let env = arg.trim();
                if ENVIRONMENTS.contains(&env) {
                    let aligning = ALIGNING.contains(&env);
                    if name == "begin" {
                        self.envs.push((aligning, 0));
                    } else {
                        self.envs.pop();
                    }
                    return Ok(None);
                }
                return Err(LangError::syntax(
                    here.to(arg_span),
                    format!("the environment `{}` is not supported in math", arg.trim()),
                    "aligned, align, align*, equation, equation*, gather or split",
                ));
            }
            _ => {}
        }
        let cmd = format!("\\{name}");
        if let Some(g) = greek(&cmd) {
            return Ok(Some(Tok::Greek(g)));
        }
        Err(unknown_command(name, here))
    }

    /// After a size command (`\big`, `\left`, …): the delimiter it sizes, as one token with
    /// it (so that spans begin at the command), or nothing for `.` and other delimiters.
    fn sized_delimiter(&mut self) -> Option<Tok> {
        let before = self.pos;
        self.skip_spaces();
        let tok = match self.peek() {
            Some('(') => Tok::LParen,
            Some(')') => Tok::RParen,
            Some('[') => Tok::LBrack,
            Some(']') => Tok::RBrack,
            Some('.') => {
                self.pos += 1; // `\left.` / `\right.`: an invisible delimiter
                return None;
            }
            _ => {
                self.pos = before;
                return None;
            }
        };
        self.pos += 1;
        Some(tok)
    }

    /// After a `^`: whether `\circ` or `{\circ}` follows (then consumed: the degree sign).
    fn degree_sign(&mut self) -> bool {
        let rest = self.src.get(self.pos..self.end).unwrap_or("");
        let after_circ = |s: &str| {
            s.trim_start()
                .strip_prefix("\\circ")
                .filter(|r| !r.starts_with(|c: char| c.is_ascii_alphabetic()))
                .map(str::len)
        };
        let left = after_circ(rest).or_else(|| {
            let inner = rest.trim_start().strip_prefix('{')?;
            let r = inner.len() - after_circ(inner)?;
            let tail = inner.get(r..)?.trim_start().strip_prefix('}')?;
            Some(tail.len())
        });
        match left {
            Some(left) => {
                self.pos = self.end - left;
                true
            }
            None => false,
        }
    }

    fn skip_spaces(&mut self) {
        while self.peek().is_some_and(char::is_whitespace) {
            self.pos += self.peek().map_or(1, char::len_utf8);
        }
    }

    /// After `\\`: an optional `*` and an optional `[2pt]` spacing.
    fn skip_row_options(&mut self) {
        if self.peek() == Some('*') {
            self.pos += 1;
        }
        let rest = self.src.get(self.pos..self.end).unwrap_or("");
        if let Some(inner) = rest.strip_prefix('[')
            && let Some(close) = inner.bytes().take(16).position(|b| b == b']')
            && is_dimension(inner.get(..close).unwrap_or(""))
        {
            self.pos += close + 2;
        }
    }

    /// A `{…}` argument after the command at `cmd` (balanced, escapes skipped): its text and
    /// span (with the braces).
    fn braced_argument(&mut self, cmd: Span) -> Result<(&str, Span), LangError> {
        self.skip_spaces();
        if self.peek() != Some('{') {
            return Err(LangError::syntax(
                Span::new(self.pos, self.pos),
                format!("`{}` needs a braced argument", cmd.text(self.src)),
                "`{`",
            ));
        }
        let open = self.pos;
        let bytes = self.src.as_bytes();
        let mut depth = 0usize;
        let mut at = open;
        while at < self.end {
            match bytes.get(at) {
                Some(b'\\') => at += 1,
                Some(b'{') => depth += 1,
                Some(b'}') => {
                    depth -= 1;
                    if depth == 0 {
                        self.pos = at + 1;
                        let text = self.src.get(open + 1..at).unwrap_or("");
                        return Ok((text, Span::new(open, self.pos)));
                    }
                }
                _ => {}
            }
            at += 1;
        }
        Err(LangError::syntax(
            Span::new(open, open + 1),
            "this `{` is never closed",
            "`}`",
        ))
    }
}

fn is_dimension(s: &str) -> bool {
    let s = s.trim();
    let num_end = s
        .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-'))
        .unwrap_or(s.len());
    let unit = s.get(num_end..).unwrap_or("").trim();
    num_end > 0
        && [
            "pt", "em", "ex", "mm", "cm", "in", "bp", "mu", "pc", "dd", "sp",
        ]
        .contains(&unit)
}

/// The error for a relation other than `=`.
pub(super) fn relation(span: Span) -> LangError {
    LangError::syntax(span, "only = claims can be checked", "`=`")
        .with_suggestion("write the claim as an equation, or keep it out of the math")
}
