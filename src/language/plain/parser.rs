//! The plain syntax's expression parser: precedence climbing over flat sums and products,
//! recursion only into brackets, calls, powers and unary minus, each level counted against
//! [`LanguageLimits::max_depth`].

use std::collections::VecDeque;

use crate::language::ast::{Constant, Expr, ExprKind, MulOp};
use crate::language::builtins;
use crate::language::error::LangError;
use crate::language::limits::LanguageLimits;
use crate::language::names::Name;
use crate::language::span::Span;

use super::lexer::{Lexer, Tok, Token, constant_of, number_value};

/// A parser over a span of the source, with a short lookahead.
pub(super) struct Parser<'a> {
    pub(super) src: &'a str,
    lexer: Lexer<'a>,
    /// Tokens read ahead; a lexer error is the last entry, and stays there.
    ahead: VecDeque<Result<Token, LangError>>,
    depth: usize,
    limits: &'a LanguageLimits,
    /// Where the last token taken ends (the start of the span before any).
    pub(super) last_end: usize,
    /// Whether this is a book line (no keyword, in a file without `$`): an operand written
    /// after another with no operator is their product, as books write it (`2(a + b)`,
    /// `(a + b)(c + d)`, `q r`, `e(x + y)`).
    pub(super) book: bool,
}

/// How a token is named in a message.
pub(super) fn describe(tok: &Token, src: &str) -> String {
    match tok.tok {
        Tok::End => "the end of the line".to_string(),
        Tok::Number => format!("the number `{}`", tok.span.text(src)),
        _ => format!("`{}`", tok.span.text(src)),
    }
}

/// Whether `tok` can begin an operand (so that it cannot follow one).
fn starts_operand(tok: &Tok) -> bool {
    matches!(
        tok,
        Tok::Number
            | Tok::Ident
            | Tok::Latex(_)
            | Tok::LatexConstant(_)
            | Tok::BareAccent(_)
            | Tok::LParen
            | Tok::LBracket
    )
}

impl<'a> Parser<'a> {
    /// A parser over `source[span]`.
    pub(super) fn new(src: &'a str, span: Span, limits: &'a LanguageLimits) -> Self {
        Parser {
            src,
            lexer: Lexer::new(src, span, limits),
            ahead: VecDeque::new(),
            depth: 0,
            limits,
            last_end: span.start.min(src.len()),
            book: false,
        }
    }

    /// The token `n` places ahead (0 = the next one).
    pub(super) fn peek_at(&mut self, n: usize) -> Result<&Token, LangError> {
        while self.ahead.len() <= n && !matches!(self.ahead.back(), Some(Err(_))) {
            let t = self.lexer.next_token();
            self.ahead.push_back(t);
        }
        match self.ahead.get(n).or(self.ahead.back()) {
            Some(Ok(t)) => Ok(t),
            Some(Err(e)) => Err(e.clone()),
            None => Err(LangError::syntax(
                Span::new(self.last_end, self.last_end),
                "nothing to read",
                "an expression",
            )),
        }
    }

    /// The next token.
    pub(super) fn peek(&mut self) -> Result<&Token, LangError> {
        self.peek_at(0)
    }

    /// Takes the next token.
    pub(super) fn bump(&mut self) -> Result<Token, LangError> {
        self.peek()?;
        match self.ahead.pop_front() {
            Some(Ok(t)) => {
                if t.tok != Tok::End {
                    self.last_end = t.span.end;
                }
                Ok(t)
            }
            Some(Err(e)) => {
                self.ahead.push_front(Err(e.clone()));
                Err(e)
            }
            None => Err(LangError::syntax(
                Span::new(self.last_end, self.last_end),
                "nothing to read",
                "an expression",
            )),
        }
    }

    /// Reads the rest as a book line (see [`Parser::book`]).
    pub(super) fn set_book(&mut self) {
        self.book = true;
        self.lexer.book = true;
    }

    fn enter(&mut self, span: Span) -> Result<(), LangError> {
        self.depth += 1;
        self.limits.check_depth(self.depth, span)
    }

    fn leave(&mut self) {
        self.depth = self.depth.saturating_sub(1);
    }

    /// One expression (see the grammar in the module docs), read without recursion: the
    /// open brackets, calls, powers and minus signs are a stack of [`Level`]s, so deep input
    /// cannot overflow the call stack, and sums and products are flat.
    pub(super) fn expr(&mut self) -> Result<Expr, LangError> {
        let mut levels = vec![Level::new(Open::Top)];
        'operand: loop {
            // an operand is expected: a sign, an opening bracket, or a primary
            let tok = self.peek()?.clone();
            let mut operand = match tok.tok {
                Tok::Minus => {
                    self.bump()?;
                    self.enter(tok.span)?;
                    top(&mut levels, tok.span)?
                        .chain
                        .push(Pending::Neg(tok.span));
                    continue 'operand;
                }
                Tok::Plus => {
                    return Err(LangError::syntax(
                        tok.span,
                        "a `+` with nothing before it",
                        "an expression",
                    )
                    .with_suggestion("remove the `+`: numbers are positive without it"));
                }
                Tok::LParen | Tok::LBracket => {
                    self.bump()?;
                    self.enter(tok.span)?;
                    if matches!(self.peek()?.tok, Tok::RParen | Tok::RBracket) {
                        let close = self.peek()?.span;
                        return Err(LangError::syntax(
                            tok.span.to(close),
                            "empty brackets",
                            "an expression",
                        ));
                    }
                    levels.push(Level::new(Open::Group(tok)));
                    continue 'operand;
                }
                _ => match self.primary(tok)? {
                    Primary::Expr(e) => e,
                    Primary::Call(name, open) => {
                        self.enter(name.span.to(open.span))?;
                        if self.peek()?.tok != Tok::RParen {
                            levels.push(Level::new(Open::Call(name, open)));
                            continue 'operand;
                        }
                        let close = self.bump()?.span;
                        self.leave();
                        call(self.src, name, Vec::new(), close)
                    }
                },
            };
            // after an operand: `^`, the chain of signs and powers folds, then an operator,
            // a comma or a closing bracket
            loop {
                let level = top(&mut levels, operand.span)?;
                // `q†`: the dagger conjugate of the operand
                while self.peek()?.tok == Tok::Dagger {
                    let dagger = self.bump()?;
                    let span = operand.span.to(dagger.span);
                    operand = Expr::new(
                        ExprKind::Conjugate(crate::language::ast::Mark::Dagger, Box::new(operand)),
                        span,
                    );
                }
                if self.peek()?.tok == Tok::Caret {
                    let caret = self.bump()?;
                    self.enter(caret.span)?;
                    level.chain.push(Pending::Pow(operand));
                    continue 'operand;
                }
                while let Some(p) = level.chain.pop() {
                    self.leave();
                    operand = match p {
                        Pending::Neg(minus) => {
                            let span = minus.to(operand.span);
                            Expr::new(ExprKind::Neg(Box::new(operand)), span)
                        }
                        Pending::Pow(base) => {
                            let span = base.span.to(operand.span);
                            Expr::new(ExprKind::Pow(Box::new(base), Box::new(operand)), span)
                        }
                    };
                }
                if !self.book {
                    self.no_juxtaposition(&operand)?;
                }
                level.factors.push((level.op, operand));
                let book = self.book;
                match self.peek()?.tok {
                    // a book line: juxtaposition is the product
                    ref next if book && starts_operand(next) => {
                        level.op = MulOp::Implicit;
                        continue 'operand;
                    }
                    Tok::Star | Tok::Dot | Tok::Cross | Tok::Slash => {
                        let star = self.bump()?;
                        level.op = match star.tok {
                            // a book line's `·` and `×` mean what the book's `\cdot` and
                            // `\times` mean (the dot and cross products between two vectors)
                            Tok::Dot if book => MulOp::Dot,
                            Tok::Cross if book => MulOp::Cross,
                            Tok::Slash => MulOp::Div,
                            _ => MulOp::Mul,
                        };
                        continue 'operand;
                    }
                    Tok::Plus | Tok::Minus => {
                        let sign = self.bump()?;
                        level.end_term();
                        level.minus = sign.tok == Tok::Minus;
                        continue 'operand;
                    }
                    _ => {}
                }
                level.end_term();
                let Some(value) = flat(std::mem::take(&mut level.terms), ExprKind::Sum) else {
                    return Err(internal(Span::new(self.last_end, self.last_end)));
                };
                let open = match &level.open {
                    Open::Top => return Ok(value),
                    Open::Group(open) | Open::Call(_, open) => open.clone(),
                };
                if self.peek()?.tok == Tok::Comma {
                    let comma = self.bump()?;
                    if matches!(self.peek()?.tok, Tok::RParen | Tok::RBracket) {
                        return Err(trailing_comma(self.src, comma.span, &open));
                    }
                    level.items.push(value);
                    continue 'operand;
                }
                let close = self.close(&open)?;
                self.leave();
                let Some(done) = levels.pop() else {
                    return Err(internal(close));
                };
                let mut items = done.items;
                items.push(value);
                operand = match done.open {
                    Open::Call(name, _) if self.book => apply(self.src, name, items, close),
                    Open::Call(name, _) => call(self.src, name, items, close),
                    _ => group(items, open.span.to(close)),
                };
            }
        }
    }

    /// The error when an operand follows `prev` with no operator: `2 pi`, `2pi`, `(a)(b)`.
    fn no_juxtaposition(&mut self, prev: &Expr) -> Result<(), LangError> {
        let src = self.src;
        let next = self.peek()?;
        if !starts_operand(&next.tok) {
            return Ok(());
        }
        let a = prev.span.text(src);
        let shown = if a.chars().count() > 30 {
            "the expression before it".to_string()
        } else {
            format!("`{a}`")
        };
        let b = match next.tok {
            Tok::LParen => "(…)",
            Tok::LBracket => "[…]",
            _ => next.span.text(src),
        };
        let number = matches!(prev.kind, ExprKind::Number(_));
        let adjacent = next.span.start == prev.span.end;
        // `1_000`: the number `1`, then the name `_000`
        let separated = b
            .strip_prefix('_')
            .filter(|rest| rest.starts_with(|c: char| c.is_ascii_digit()))
            .filter(|rest| rest.chars().all(|c| c.is_ascii_digit() || c == '_'));
        let keyword = [a, b].into_iter().find(|w| super::KEYWORDS.contains(w));
        let help = if let (true, true, Some(rest)) = (number, adjacent, separated) {
            let digits: String = format!("{a}{rest}").chars().filter(|&c| c != '_').collect();
            return Err(LangError::syntax(
                prev.span.to(next.span),
                format!("`{a}{b}` is not a number: the plain syntax has no digit separators"),
                "a number",
            )
            .with_suggestion(format!("write {digits}")));
        } else if let Some(word) = keyword {
            format!("`{word}` is a keyword: it starts a statement, at the start of its line")
        } else if number && b == "deg" {
            format!("write {a}{b} with no space: a degree unit stands directly after its number")
        } else if number && next.tok == Tok::Ident && b.starts_with("deg") {
            format!("write {a}deg for {a} degrees")
        } else if a.chars().count() + b.chars().count() <= 40 {
            format!("write {a}*{b}")
        } else {
            "put * between them".to_string()
        };
        Err(LangError::syntax(
            next.span,
            format!(
                "{} follows {shown} with no operator: the plain syntax has no implicit \
                 multiplication",
                describe(next, src)
            ),
            "an operator",
        )
        .with_suggestion(help))
    }

    /// A number, constant or name (`tok`, taken), or the start of a call.
    fn primary(&mut self, tok: Token) -> Result<Primary, LangError> {
        let src = self.src;
        let text = tok.span.text(src);
        let expr = |kind| Ok(Primary::Expr(Expr::new(kind, tok.span)));
        match tok.tok {
            Tok::Number => {
                self.bump()?;
                let Some(value) = number_value(text) else {
                    return Err(LangError::syntax(
                        tok.span,
                        "an unreadable number",
                        "a number",
                    ));
                };
                let number = Expr::new(ExprKind::Number(value), tok.span);
                if self.peek()?.tok != Tok::Degree {
                    return Ok(Primary::Expr(number));
                }
                // `30deg`, `30°`: the number times the degree, read as one operand
                let unit = self.bump()?.span;
                let degree = Expr::new(ExprKind::Constant(Constant::Degree), unit);
                Ok(Primary::Expr(Expr::new(
                    ExprKind::Product(Box::new(number), vec![(MulOp::Implicit, degree)]),
                    tok.span.to(unit),
                )))
            }
            // `print let`, `1 + claim`: a keyword is no name (in a plain statement; a book
            // line's words are the book's)
            Tok::Ident if !self.book && super::KEYWORDS.contains(&text) => Err(LangError::syntax(
                tok.span,
                format!("`{text}` is a keyword, not a value"),
                "an expression",
            )
            .with_suggestion(format!(
                "`{text}` starts a statement, at the start of its line"
            ))),
            Tok::Ident | Tok::Latex(_) | Tok::LatexConstant(_) => {
                self.bump()?;
                let constant = match &tok.tok {
                    Tok::Ident => constant_of(text),
                    Tok::LatexConstant(c) => Some(*c),
                    _ => None,
                };
                let called = self.peek()?.tok == Tok::LParen;
                match (constant, called) {
                    // a book line's `e(x + y)` is a product
                    (Some(c), true) if self.book => expr(ExprKind::Constant(c)),
                    (Some(_), true) => Err(self.constant_call(&tok)),
                    (Some(c), false) => expr(ExprKind::Constant(c)),
                    (None, true) => Ok(Primary::Call(tok, self.bump()?)),
                    (None, false) => match &tok.tok {
                        Tok::Latex(name) => expr(ExprKind::Name((**name).clone())),
                        _ => expr(ExprKind::Name(Name::from_plain(text))),
                    },
                }
            }
            Tok::BareAccent(_) => Err(LangError::syntax(
                tok.span,
                format!("`{text}` needs the name it stands over, in braces"),
                "a name",
            )
            .with_suggestion(format!("write {text}{{x}}"))),
            Tok::End => Err(LangError::syntax(
                tok.span,
                "the expression ends too early",
                "an expression",
            )),
            Tok::Eq => Err(LangError::syntax(
                tok.span,
                "expected an expression, found `=`",
                "an expression",
            )
            .with_suggestion("`=` needs an expression on both sides")),
            _ => Err(LangError::syntax(
                tok.span,
                format!("expected an expression, found {}", describe(&tok, src)),
                "an expression",
            )),
        }
    }

    fn constant_call(&mut self, tok: &Token) -> LangError {
        let text = tok.span.text(self.src);
        let err = LangError::syntax(
            tok.span,
            format!("the constant `{text}` is not a function"),
            "an operator",
        );
        match self.peek() {
            Ok(open) => {
                let span = tok.span.to(open.span);
                LangError { span, ..err }.with_suggestion(format!(
                    "there is no implicit multiplication: write {text}*(…)"
                ))
            }
            Err(e) => e,
        }
    }

    /// Takes the bracket closing `open`, or explains what is wrong; its span.
    pub(super) fn close(&mut self, open: &Token) -> Result<Span, LangError> {
        let want = closer(&open.tok);
        let src = self.src;
        let next = self.peek()?.clone();
        let open_text = open.span.text(src);
        match next.tok {
            Tok::RParen | Tok::RBracket if next.span.text(src) == want => {
                self.bump()?;
                Ok(next.span)
            }
            Tok::RParen | Tok::RBracket => Err(LangError::syntax(
                next.span,
                format!("`{}` does not close the `{open_text}`", next.span.text(src)),
                want,
            )
            .with_suggestion(format!("close `{open_text}` with `{want}`"))),
            Tok::End => {
                Err(
                    LangError::syntax(open.span, format!("this `{open_text}` is not closed"), want)
                        .with_suggestion(format!("add `{want}` where it ends")),
                )
            }
            _ => Err(LangError::syntax(
                next.span,
                format!("expected `,` or `{want}`, found {}", describe(&next, src)),
                format!("`,` or `{want}`"),
            )),
        }
    }
}

/// What a primary turned out to be.
enum Primary {
    Expr(Expr),
    /// A name and the `(` after it.
    Call(Token, Token),
}

/// What an open [`Level`] is inside of.
enum Open {
    /// The expression itself.
    Top,
    /// `(` or `[` (grouping or a tuple).
    Group(Token),
    /// A call: the name and its `(`.
    Call(Token, Token),
}

/// A minus sign or a power base waiting for its operand.
enum Pending {
    Neg(Span),
    /// The base of a `^`.
    Pow(Expr),
}

/// One level of brackets being read: the parts finished (before commas), the terms of the
/// sum and the factors of the product being built, and the signs and powers waiting for the
/// operand being read.
struct Level {
    open: Open,
    items: Vec<Expr>,
    terms: Vec<(bool, Expr)>,
    minus: bool,
    factors: Vec<(MulOp, Expr)>,
    op: MulOp,
    chain: Vec<Pending>,
}

impl Level {
    fn new(open: Open) -> Self {
        Level {
            open,
            items: Vec::new(),
            terms: Vec::new(),
            minus: false,
            factors: Vec::new(),
            op: MulOp::Mul,
            chain: Vec::new(),
        }
    }

    /// The product built so far becomes a term of the sum.
    fn end_term(&mut self) {
        if let Some(product) = flat(std::mem::take(&mut self.factors), ExprKind::Product) {
            self.terms.push((self.minus, product));
        }
        self.op = MulOp::Mul;
        self.minus = false;
    }
}

/// The innermost level (there always is one while reading).
fn top(levels: &mut [Level], at: Span) -> Result<&mut Level, LangError> {
    levels.last_mut().ok_or_else(|| internal(at))
}

fn internal(at: Span) -> LangError {
    LangError::syntax(
        at,
        "the plain reader lost its place (a bug)",
        "an expression",
    )
}

/// One part, or a flat node of two or more (the first part's operator is ignored).
fn flat<Op>(
    parts: Vec<(Op, Expr)>,
    node: fn(Box<Expr>, Vec<(Op, Expr)>) -> ExprKind,
) -> Option<Expr> {
    let mut parts = parts.into_iter();
    let (_, first) = parts.next()?;
    let rest: Vec<(Op, Expr)> = parts.collect();
    Some(match rest.last() {
        None => first,
        Some((_, last)) => {
            let span = first.span.to(last.span);
            Expr::new(node(Box::new(first), rest), span)
        }
    })
}

fn call(src: &str, name: Token, args: Vec<Expr>, close: Span) -> Expr {
    let kind = ExprKind::Call {
        name: name.span.text(src).to_string(),
        name_span: name.span,
        args,
    };
    Expr::new(kind, name.span.to(close))
}

/// A book line's `f(x, …)`: a builtin's call, or a name applied to the group (a book's
/// function, or a bound value times the group: `q(a + b)`), as the LaTeX reader reads it.
fn apply(src: &str, name: Token, args: Vec<Expr>, close: Span) -> Expr {
    let text = name.span.text(src);
    let applied = match &name.tok {
        Tok::Latex(n) => Some((**n).clone()),
        Tok::Ident if builtins::find(text).is_none() => Some(Name::from_plain(text)),
        _ => None,
    };
    match applied {
        Some(n) => Expr::new(
            ExprKind::Apply {
                name: Box::new(n),
                name_span: name.span,
                args,
            },
            name.span.to(close),
        ),
        None => call(src, name, args, close),
    }
}

/// `( x )` is `x` (its span taking the brackets in); `(x, y, …)` a tuple.
fn group(mut items: Vec<Expr>, span: Span) -> Expr {
    match (items.pop(), items.is_empty()) {
        (Some(only), true) => Expr { span, ..only },
        (Some(last), false) => {
            items.push(last);
            Expr::new(ExprKind::Tuple(items), span)
        }
        (None, _) => Expr::new(ExprKind::Tuple(items), span),
    }
}

fn trailing_comma(src: &str, comma: Span, open: &Token) -> LangError {
    let (o, c) = (open.span.text(src), closer(&open.tok));
    LangError::syntax(comma, "a trailing comma", "an expression").with_suggestion(format!(
        "remove the `,`: {o}x{c} is just x, a vector has two or more parts: {o}x, y{c}"
    ))
}

/// The bracket that closes `open`.
fn closer(open: &Tok) -> &'static str {
    if *open == Tok::LBracket { "]" } else { ")" }
}
