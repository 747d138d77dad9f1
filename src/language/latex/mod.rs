//! The LaTeX reader: the math that books, lecture notes and web pages print, read into book
//! statements, in the [`Notation`] in force.
//!
//! A math segment (the inside of `$…$`, `$$…$$`, `\[…\]`, `\(…\)`, `<math>…</math>` or an
//! equation environment, see [`parse_file`](super::parse_file)) holds one or more **chains**
//! `A = B [= C …]`, each a [`StmtKind::Chain`], **expressions** without `=`, each a
//! [`StmtKind::Expr`], and statements that are **not claims** ([`StmtKind::NotAClaim`]).
//! Math segments with only prose between them are read together (see *Chains*).
//!
//! # What is read
//!
//! - **Numbers**: digits, with an optional decimal point, read exactly (`0.5` is 1/2). As in
//!   LaTeX, digits are separate tokens where an argument takes one: `\frac12` is 1/2,
//!   `x_12` is x₁·2; elsewhere a run of digits is one number, spaces or not (`2 3` is 23).
//!   Several digits written together after `^` (`k^11`) read as the notation's `power`:
//!   `k^{11}` (`whole`), `k^1 1` (`tex`), or, undeclared, both readings
//!   ([`ExprKind::Ambiguous`]); `x^2 3` (a space) is x²·3.
//! - **Constants**: `\varepsilon`, `\epsilon`, `ε` (the dual unit ε), and the letters the
//!   notation's `dual` declares (`e`, `E`, `\eta`, `\mathcal{E}`); `e` without a subscript and
//!   undeclared reads two ways, the dual unit or a name `e` (a `let e` picks the name); `\pi`,
//!   `π`; the letters `i`, `j`, `k` (quaternion units, also under `\mathbf`, `{\bf i}`). A
//!   letter with a subscript is a name (`e_1`).
//! - **Names**: every Latin letter is its own symbol (`ij` is i·j); Greek commands and
//!   characters (`\alpha`, `α`, `\Xi`, `\varphi`, …); each with an optional subscript of
//!   letters, digits, Greek letters, `\epsilon`, commas and upright words (`\alpha_r`, `u_{12}`,
//!   `\Xi_{\alpha,1}`, `q_{\mathrm{r}}`, `q₁`); a braced subscript holding anything else is
//!   read as text up to its closing brace, spaces dropped (`R_{q^*}`, `T_{0 \to 1}`: a relation
//!   there is no relation); and primes (`p'`, `p''`, `p^\prime`,
//!   `p^{\prime}`, `p'_1`: the base `p'`). A subscript may follow a superscript
//!   (`x^2_1`) or a decorated or braced name (`{\bf q}_1`). A multi-letter name is written
//!   `\mathrm{rot}` or `\operatorname{rot}`; `\mathrm{d}` of one letter is that letter, as is
//!   `{\rm d}`.
//! - **Decorations**: `\vec`, `\overrightarrow`, `\overleftarrow`, `\mathbf`, `\boldsymbol`,
//!   `\bm`, `\pmb`, `\mathbfit`, `\mathsf`, `\mathfrak`, `\mathcal` (unless the notation's
//!   `dual` declares it) and `{\bf …}` mark a name *decorated*, several of them one flag
//!   (whether `\mathbf{A}` is `A` is the notation's); a unit under them stays the unit;
//!   `\mathit` is dropped. A mark inside is on the decorated name: `\mathbf{p^*}` is the
//!   conjugate of the decorated `p`, `\mathbf{q^*}_p` that of `q_p`.
//! - **Accents** on one name: `\bar`, `\overline`; `\hat`, `\widehat`; `\tilde`,
//!   `\widetilde` — an accented name (`\tilde{\alpha}_r`, `\hat{\mathbf{u}}`,
//!   `\hat{\mathsf{S}}`: the decorated name under the accent). Over anything
//!   else (`\overline{pq}`, `\bar{(a + b)}`) the conjugate mark
//!   ([`ExprKind::Conjugate`]).
//! - **Conjugates**: `q^*`, `q^{*}`, `q^\ast`, `q^{\ast}` (star), `q^\dagger`, `q^{\dagger}`
//!   (dagger) on any atom (`q_r^*`, `(pq)^*`), also `q^∗` and `q†` (the dagger right after an
//!   atom); `q^{-1}` is a power, `{q^*}^{-1}` the inverse
//!   of the conjugate, `q^{*-1}` an error.
//! - **Norms**: `\|q\|`, `||q||`, `‖q‖`, `\lVert q \rVert`, `\Vert q \Vert`, `\left\| q
//!   \right\|`, `|x|`, `\vert x \vert`, `\lvert x \rvert`, `\left| x \right|`
//!   ([`ExprKind::Norm`]); nested single bars need a space (`|a - |b| |`, since `||` is a norm
//!   bar); a matrix between single bars is its determinant.
//! - **Matrices**: `pmatrix`, `bmatrix`, `Bmatrix`, `matrix`, `smallmatrix`, and `array`
//!   (its column spec ignored) right after `(`, `[` or `\left(`, and `matrix` anywhere: rows
//!   split at `\\`, entries at `&`, a `,` or `;` ending an entry dropped
//!   ([`ExprKind::Matrix`]); `vmatrix` is a determinant ([`ExprKind::Det`]). Their `&` and `\\`
//!   separate nothing else. A **table of equations** is a `matrix`, `smallmatrix` or `array`
//!   outside brackets whose cells hold an `=` at their top level: each cell (split at `&`,
//!   rows at `\\`, a trailing `,` or `;` dropped) is its own statement
//!   (`\begin{matrix}ij=k,&ji=-k\end{matrix}` is two chains), except that an `&` after `=` or
//!   an operator, or before `=`, is only an alignment point (`a &=& b`).
//! - **Operators**: `+`, `-`, `−`, `–`; `\cdot`, `·`, `⋅`, `∙`, `\bullet` ([`MulOp::Dot`]);
//!   `\times`, `×` ([`MulOp::Cross`]); `*`, `\ast`, `\star`, `\otimes`, `\circ` (not after
//!   `^`) ([`MulOp::Mul`]); `/`; **juxtaposition** (`3\sqrt{3}`, `\frac{1}{3}\varepsilon i`).
//!   A product is read left to right (`a/b c` is (a/b)·c); a minus sign binds looser than a
//!   product (`-ji` is −(j·i)) and may follow an operator.
//! - **Inner products**: `\langle a, b \rangle`, `⟨a, b⟩`: `a · b` ([`MulOp::Dot`]).
//! - **Fractions**: `\frac{a}{b}`, `\dfrac`, `\tfrac`, `\cfrac`, braced or one-token
//!   arguments (`\frac12`, `\frac\pi3`).
//! - **Roots and powers**: `\sqrt{x}`, `\sqrt3`, `√2`, `√(x + 1)`, `√x` (`\sqrt[n]{x}` is an
//!   error); `x^2`, `x^n`, `\alpha^{-1}` (one token or braced), `x²`, `q⁻¹`; `x^2^3` is an
//!   error.
//! - **Functions**: `\cos`, `\sin`, `\tan`, `\cot`, `\sec`, `\csc`, `\arccos`, `\arcsin`,
//!   `\arctan` (calls `acos`, `asin`, `atan`) and `\exp` apply to the next atom: a `\frac`, a
//!   group, a name with its subscript, a number, a `\sqrt`, a constant, another function; with
//!   its exponent (`\sin x^2` is sin(x²)), except that after a bracketed argument the exponent
//!   is the call's (`\sin(x)^2` is (sin x)²), and `\sin^2 x` is (sin x)². A number followed by
//!   a name (not a unit) is one argument: `\cos 2\theta` is cos(2θ), `\sin 2 i` is (sin 2)·i.
//!   The same words without a backslash (`cos x`, `sin(x)`, `sqrt 2`, `cosx`; written
//!   together, not inside a longer word) read as the notation's `words`: the function
//!   (`functions`), the letters (`letters`), or, undeclared, both readings.
//! - **Application**: a name (a letter or Greek letter with its subscript and primes, or a
//!   `\mathrm`/`\operatorname` word that is not a builtin) directly followed by `(` or
//!   `\left(` is [`ExprKind::Apply`] of its comma-separated items (`f(x) = x^2`, `f(x, y)`): the
//!   evaluator calls a function the book defined and multiplies otherwise. Never for `i`, `j`,
//!   `k`, `e`, ε, numbers or a function's own argument (`\sin\theta (1 + x)` is a product). A
//!   builtin word is called: `\mathrm{rotation}(u, \varphi)`.
//! - **Degrees**: `90^\circ`, `90^{\circ}`, `90°`, `90\degree`, `\ang{90}`, `\ang{12;30;15}`:
//!   the base times the degree π/180; a second degree sign or a `^` after it is an error.
//! - **Groups and tuples**: `( … )`, `[ … ]`, `{ … }`; sized with `\left( … \right)`,
//!   `\bigl( … \bigr)`, `\Big(`, … (the size commands are dropped, but a group's span begins at
//!   them); `\left.` and `\right.` are dropped. Commas inside `( )` or `[ ]` make a tuple
//!   ([`ExprKind::Tuple`]): `[4, 2, 2]`, `(w, x, y, z)`, `[s, \vec v]`, `(q_r, q_d)` (the
//!   evaluator reads 3-vectors, quaternions and pairs). A comma inside `{ }` is an error; an
//!   empty `{}` at the start of a term is dropped.
//!
//! # Layout that is ignored
//!
//! Spaces; `\,` `\;` `\:` `\>` `\!` `\ ` `~`; `\displaystyle`, `\textstyle`, `\scriptstyle`;
//! `\color{…}` and `\textcolor{…}` (the colour; the colored text is read); grouping braces
//! around whole equations (`{\displaystyle a = b}`, `{\color{red} a = b}`: a `{ }` that is no
//! argument and holds an `=`, a relation, rows or text); `&` (except in matrices and between
//! equations of an align row); the markers of `aligned`, `alignedat{n}`, `align`, `align*`,
//! `alignat`, `flalign`, `equation`, `eqnarray` (its `a &=& b`), `gather`, `gathered`,
//! `split`, `multline`, `displaymath`, and of an `array` that is not in brackets (a table of
//! equations); `\label`, `\tag`, `\nonumber`, `\notag`, `\hline`, `\hspace{…}`; `%` comments;
//! `\\*` and `\\[4pt]` are `\\`. Other environments are unreadable.
//!
//! # Chains
//!
//! - A chain's parts are split at the top-level `=` (not inside brackets or braces); `:=`,
//!   `≔`, `\coloneqq`, `\triangleq`, `\stackrel{def}{=}` and `\overset{\text{def}}{=}` are `=`
//!   (a definition).
//! - `\\` ends a row. The next row **continues** the chain when the text before `\\` ends with
//!   `=` or a binary operator, or the next row starts (after its `&`) with `=`, `+` or `-`;
//!   otherwise it starts a new chain. `\alpha &= … = \\ &= …` is one chain (the empty part is
//!   collapsed). A `\\` inside brackets continues the chain.
//! - A **display continues the one before** (with only prose between them) when it starts
//!   with `=`, or when the one before ends with `=` or a binary operator: `$$ (1 + i)(1 - i)
//!   $$ which gives $$ = 2 $$` is one chain (an expression continued by `= …` becomes a chain).
//! - In `align`, `align*`, `aligned`, `alignat`, the 2nd, 4th, … `&` of a row separate
//!   equations set side by side (`c &= 1 & d &= 2`), except when the text before that `&` ends
//!   with `=` or an operator, or the text after it starts with `=`: then it is only an
//!   alignment point (`i^{2} & = j^{2} = & k^{2} = -1` is one chain of three parts).
//! - `\Rightarrow`, `\implies`, `\iff`, `\Leftrightarrow`, `\Longrightarrow`, `\therefore`,
//!   `\because`, `⇒`, `⇔`, `∴` separate two statements, each read on its own (`a = b
//!   \Rightarrow c = d` is two chains).
//! - A top-level `,` or `;`, `\text{…}`, `\mbox{…}`, `\textrm{…}`, `\textbf{…}`,
//!   `\intertext{…}`, and a `\quad` or `\qquad` between two complete chains (`a = b \quad c =
//!   d`, not before an operator) separate chains.
//! - A `.`, `,` or `;` ending the segment, a row or the text before `\text` is dropped.
//!
//! # Not a claim
//!
//! A statement (after the splitting above) holding a relation other than `=` (`\in`,
//! `\notin`, `\ne`, `\neq`, `≠`, `<`, `>`, `\le`, `\leq`, `\ge`, `\geq`, `≤`, `≥`,
//! `\approx`, `≈`, `\sim`, `\simeq`, `\cong`, `\equiv`, `\propto`, `\to`, `\rightarrow`,
//! `\mapsto`, `\subset`, `\subseteq`,
//! `\perp`, `\parallel`, `\mid`, `:` as in `f: A \to B`), a quantifier (`\forall`,
//! `\exists`), a set (`\mathbb{R}`, `\{…\}`, `ℝ`), an ellipsis (`\dots`, `\cdots`, `\ldots`,
//! `…`) or a `cases` environment is [`StmtKind::NotAClaim`], whose reason names it ("`\in` is
//! not an equality"): listed, never checked, never an error. A relation at the top level after
//! an `=` ends a chain that is checked: `A = B = C \approx D` is the chain `A = B = C` and,
//! after it on its line, the statement `C \approx D` that is not a claim (`|qp| = \sqrt{…} =
//! \sqrt{6} \approx 2.45` checks two claims). Rows of a display (`\\` in `$$ … $$`) that do not
//! continue are statements of their own.
//!
//! # Errors stay in place
//!
//! A token that cannot be read (an unknown command, a character outside the list, an
//! unsupported environment, a misplaced `.`) spoils only the part of the chain it is in: that
//! part is [`ExprKind::Unreadable`] with its error, and so is a part that does not parse or is
//! empty (`a = = b`); the chain's other parts and the segment's other statements are read.
//! A statement of one unreadable part is a [`StmtKind::Unreadable`]; so is a whole segment
//! whose brackets do not balance (the error points at the opener), and a statement past a
//! limit (nesting deeper than [`LanguageLimits::max_depth`], numbers longer than
//! [`LanguageLimits::max_digits`]: [`ErrorKind::Limit`]). An unknown command is suggested a
//! known one only when it looks like a typo of it (`\alpah` → `\alpha`); `\log`, `\sinh`, …
//! say which functions there are.

#[cfg(test)]
mod fuzz;
mod lexer;
mod parser;
#[cfg(test)]
mod reader_tests;
mod split;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_notation;

#[cfg(doc)]
use super::ast::MulOp;
use super::ast::{Expr, ExprKind, Stmt, StmtKind};
use super::error::{ErrorKind, LangError};
use super::limits::LanguageLimits;
use super::notation::Notation;
use super::span::Span;
use lexer::{Rows, Tok, Token};
use split::Part;

/// The book statements in the math segment `source[span]` (delimiters removed; spans are
/// offsets into the whole `source`), whose first byte is on `line`, read in `notation`.
#[cfg(test)]
pub(crate) fn parse_math(
    source: &str,
    span: Span,
    line: usize,
    limits: &LanguageLimits,
    notation: &Notation,
) -> Vec<Stmt> {
    read_math(source, &[(span, line)], limits, notation)
}

/// The book statements of the math segments `segs` (each a span and the line it starts on),
/// read together: a display that starts with `=`, or that follows one ending in `=` or an
/// operator, continues the chain before it. What cannot be read is reported in its place: a
/// part of a chain as [`ExprKind::Unreadable`], a segment whose brackets do not balance (or
/// that passes a limit) as one [`StmtKind::Unreadable`].
pub(crate) fn read_math(
    source: &str,
    segs: &[(Span, usize)],
    limits: &LanguageLimits,
    notation: &Notation,
) -> Vec<Stmt> {
    let mut out = Vec::new();
    let mut errors = Vec::new();
    let mut run = Run::default();
    for &(span, line) in segs {
        let lexed = lexer::lex(source, span, &mut errors)
            .and_then(|t| split::check_brackets(source, &t, limits).map(|()| t));
        match lexed {
            Err(e) => {
                run.flush(source, limits, notation, &mut errors, &mut out);
                out.push(Stmt {
                    kind: StmtKind::Unreadable(Box::new(e)),
                    span,
                    line,
                });
            }
            Ok(toks) => {
                let toks = split::strip_groups(toks);
                match run.start {
                    None => run.start = Some((span.start, line)),
                    Some(_) => run.toks.push(Token {
                        tok: Tok::SegSep,
                        span: Span::new(span.start, span.start),
                    }),
                }
                run.end = span.end;
                run.toks.extend(toks);
            }
        }
    }
    run.flush(source, limits, notation, &mut errors, &mut out);
    out
}

/// The tokens of math segments read together.
#[derive(Default)]
struct Run {
    toks: Vec<Token>,
    /// Where the first segment starts, and its line.
    start: Option<(usize, usize)>,
    /// Where the last segment ends.
    end: usize,
}

impl Run {
    /// The statements of the run so far, pushed to `out`; the run is empty after.
    fn flush(
        &mut self,
        source: &str,
        limits: &LanguageLimits,
        notation: &Notation,
        errors: &mut Vec<LangError>,
        out: &mut Vec<Stmt>,
    ) {
        let Some((start, line)) = self.start.take() else {
            return;
        };
        let toks = std::mem::take(&mut self.toks);
        for unit in split::statements(&toks, errors) {
            let line_of = |span: Span| {
                let before = source.get(start..span.start).unwrap_or("");
                line + before.matches('\n').count()
            };
            let mut push = |toks: &[Token], kind: StmtKind| {
                if let (Some(a), Some(b)) = (toks.first(), toks.last()) {
                    let span = a.span.to(b.span);
                    out.push(Stmt {
                        kind,
                        span,
                        line: line_of(span),
                    });
                }
            };
            let whole = not_a_claim(source, &unit);
            if let Some((head, rel)) = split::chain_then_relation(&unit)
                && let Some(reason) = whole.as_ref().filter(|_| only_relations(&unit))
            {
                let kind = chain(source, head, self.end, limits, notation, errors);
                push(head, kind);
                push(rel, StmtKind::NotAClaim(reason.clone()));
                continue;
            }
            let kind = match whole {
                Some(reason) => StmtKind::NotAClaim(reason),
                None => chain(source, &unit, self.end, limits, notation, errors),
            };
            push(&unit, kind);
        }
    }
}

/// Whether what makes `unit` no claim is only relations (no quantifier, set or cases).
fn only_relations(unit: &[Token]) -> bool {
    !unit
        .iter()
        .any(|t| matches!(t.tok, Tok::NotClaim | Tok::LSet | Tok::Begin(Rows::Cases)))
}

/// Why the statement `unit` is not a claim: a relation other than `=`, a quantifier, a set,
/// an ellipsis or a definition by cases in it.
fn not_a_claim(source: &str, unit: &[Token]) -> Option<String> {
    // a subscript is text (`T_{0 \to 1}`): what is in it is no relation
    let mut in_sub: Vec<usize> = Vec::new();
    let mut depth = 0usize;
    let t = unit.iter().enumerate().find(|(i, t)| {
        let after_underscore =
            i.checked_sub(1).and_then(|j| unit.get(j)).map(|t| t.tok) == Some(Tok::Underscore);
        match t.tok {
            Tok::LBrace => {
                depth += 1;
                if after_underscore {
                    in_sub.push(depth);
                }
            }
            Tok::RBrace => {
                if in_sub.last() == Some(&depth) {
                    in_sub.pop();
                }
                depth = depth.saturating_sub(1);
            }
            _ => {}
        }
        in_sub.is_empty()
            && matches!(
                t.tok,
                Tok::Rel | Tok::NotClaim | Tok::LSet | Tok::Begin(Rows::Cases)
            )
    })?;
    let t = t.1;
    Some(match t.tok {
        Tok::LSet => "a set `\\{…\\}` is not an equality".to_string(),
        Tok::Begin(_) => "a definition by cases is not an equality".to_string(),
        _ => format!("`{}` is not an equality", t.span.text(source)),
    })
}

/// The chain (or expression) of the statement `unit`: each part parsed on its own, a part
/// that cannot be read kept as [`ExprKind::Unreadable`].
fn chain(
    source: &str,
    unit: &[Token],
    end: usize,
    limits: &LanguageLimits,
    notation: &Notation,
    errors: &[LangError],
) -> StmtKind {
    let parts = split::parts(unit, end);
    let mut exprs = Vec::with_capacity(parts.len());
    for part in parts {
        let (parsed, span) = match part {
            Part::Empty(e) => {
                let span = e.span;
                (Err(e), span)
            }
            Part::Toks(toks, end) => {
                let span = match (toks.first(), toks.last()) {
                    (Some(a), Some(b)) => a.span.to(b.span),
                    _ => Span::new(end, end),
                };
                let bad = toks.iter().find_map(|t| match t.tok {
                    Tok::Bad(i) => Some(errors.get(i as usize).cloned().unwrap_or_else(|| {
                        LangError::syntax(t.span, "this cannot be read", "math")
                    })),
                    _ => None,
                });
                match bad {
                    Some(e) => (Err(e), span),
                    None => (
                        parser::parse_part(source, toks, end, limits, notation),
                        span,
                    ),
                }
            }
        };
        match parsed {
            Ok(e) => exprs.push(e),
            Err(e) if e.kind == ErrorKind::Limit => return StmtKind::Unreadable(Box::new(e)),
            Err(e) => exprs.push(Expr::new(ExprKind::Unreadable(Box::new(e)), span)),
        }
    }
    match exprs.len() {
        1 => match exprs.pop() {
            Some(Expr {
                kind: ExprKind::Unreadable(e),
                ..
            }) => StmtKind::Unreadable(e),
            Some(e) => StmtKind::Expr(e),
            None => StmtKind::Chain(Vec::new()),
        },
        _ => StmtKind::Chain(exprs),
    }
}
