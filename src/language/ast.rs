//! The syntax tree both readers produce (the plain syntax and the LaTeX subset): expressions,
//! statements and the program, each node with its [`Span`] in the source.
//!
//! Sums and products are flat lists, so a long sum `1 + 1 + … + 1` is one node, not a tree as
//! deep as it is long: nesting depth comes only from brackets, calls, powers and unary minus,
//! and the readers bound it ([`LanguageLimits::max_depth`](super::LanguageLimits)).

use num_rational::BigRational;

use super::names::Name;
use super::span::Span;
use crate::formula::Accent;

/// A constant of the language.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Constant {
    /// The quaternion unit `i`.
    I,
    /// The quaternion unit `j`.
    J,
    /// The quaternion unit `k`.
    K,
    /// The dual unit ε (`e`, `eps`, `ε`, `\varepsilon`, `\epsilon`), ε² = 0.
    Eps,
    /// π (`pi`, `π`, `\pi`): only rational multiples of it are values (angles).
    Pi,
    /// The degree, the angle π/180 (`deg`). A number written with a degree sign is that many
    /// of it — `30deg` and `30°` in plain syntax, `30^\circ`, `30°` and `\ang{30}` in LaTeX —
    /// read as the product of the number and this constant, so `30°` is exactly π/6.
    ///
    /// ```
    /// use exactdq::language::{evaluate, parse_file, EvalOptions, LanguageLimits, Verdict};
    /// use exactdq::Real;
    /// let src = "claim 30deg = 30° = 30*deg = pi/6\nclaim sin(22.5°) = sin(pi/8)\n\
    ///            $$\\cos 60^\\circ = \\cos\\ang{60} = \\frac12$$\n";
    /// let program = parse_file(src, &LanguageLimits::default())?;
    /// let run = evaluate::<Real>(src, &program, &EvalOptions::default())?;
    /// assert_eq!(run.claims.len(), 6);
    /// assert!(run.claims.iter().all(|c| c.verdict == Verdict::Holds));
    /// # Ok::<(), exactdq::language::LangError>(())
    /// ```
    Degree,
}

/// How a factor joins a product.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MulOp {
    /// `a * b`, `a \cdot b`, `a \times b`.
    Mul,
    /// `a b` written side by side (LaTeX `3\sqrt{3}`, `\frac{1}{3}\varepsilon i`).
    Implicit,
    /// `a / b`.
    Div,
}

/// An expression node.
#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    /// An exact number: an integer, a fraction literal's parts are separate nodes, a decimal
    /// `0.5` is read exactly as 1/2.
    Number(BigRational),
    /// A constant.
    Constant(Constant),
    /// A name: bound by `let` or a definition, possibly accented (`\hat{\alpha}_t`).
    Name(Name),
    /// `-x`.
    Neg(Box<Expr>),
    /// `t₀ ± t₁ ± …`: the first term, then each further term with `true` for `-`.
    Sum(Box<Expr>, Vec<(bool, Expr)>),
    /// `f₀ op f₁ op …`: the first factor, then each further factor with its operator.
    Product(Box<Expr>, Vec<(MulOp, Expr)>),
    /// `base ^ exponent`.
    Pow(Box<Expr>, Box<Expr>),
    /// A function call `name(args…)`; LaTeX `\sqrt{x}`, `\cos x`, `\frac` is a division.
    Call {
        /// The function's name as written (`rotation`, `sqrt`, `cos`).
        name: String,
        /// Where the name is.
        name_span: Span,
        /// The arguments.
        args: Vec<Expr>,
    },
    /// A vector `(x, y, z)` or `[x, y, z]`.
    Tuple(Vec<Expr>),
}

/// An expression with its span.
#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    /// What it is.
    pub kind: ExprKind,
    /// Where it is.
    pub span: Span,
}

impl Expr {
    /// The expression `kind` at `span`.
    #[must_use]
    pub fn new(kind: ExprKind, span: Span) -> Self {
        Expr { kind, span }
    }
}

/// The kind of conjugate an accent stands for (DESIGN.md §1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ConjugateKind {
    /// First kind, the quaternion conjugate r̄ + εd̄ (`conj1`).
    First,
    /// Second kind, the dual-number conjugate r − εd (`conj2`).
    Second,
    /// Third kind, both: r̄ − εd̄ (`conj3`).
    Third,
}

/// A statement node.
#[derive(Clone, Debug, PartialEq)]
pub enum StmtKind {
    /// `let NAME = EXPR`, or `let (a, b, c) = EXPR` taking a vector apart.
    Let {
        /// The names bound (one, or one per component).
        names: Vec<Name>,
        /// The value.
        value: Expr,
    },
    /// `claim A = B [= C …]` (plain syntax): every name must be bound.
    Claim(Vec<Expr>),
    /// `print EXPR`.
    Print(Expr),
    /// `accent \hat = conj3`: what an accent over a bound name means from here on.
    Accent {
        /// The accent.
        accent: Accent,
        /// The conjugate it stands for.
        kind: ConjugateKind,
    },
    /// A book line `A = B [= C …]` (LaTeX, or plain without a keyword): when `A` is a name
    /// not yet bound, the first part after it that can be evaluated defines it; every other
    /// `=` is a claim; parts using names nobody bound are not checked.
    Chain(Vec<Expr>),
    /// A book expression without `=`: evaluated when it can be, never a claim.
    Expr(Expr),
    /// Book math that could not be read: reported in place (as a part not checked, an input
    /// error) so that the rest of the file is still read and checked.
    Unreadable(Box<super::error::LangError>),
}

/// A statement with its span and the 1-based line it starts on.
#[derive(Clone, Debug, PartialEq)]
pub struct Stmt {
    /// What it is.
    pub kind: StmtKind,
    /// Where it is.
    pub span: Span,
    /// The line it starts on.
    pub line: usize,
}

/// A parsed file or expression: its statements in order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Program {
    /// The statements.
    pub(crate) stmts: Vec<Stmt>,
}

impl Program {
    /// The errors of the book math that could not be read, in order: [`evaluate`] reports each
    /// in place (an input error) and checks the rest of the file.
    ///
    /// [`evaluate`]: super::evaluate
    pub fn unreadable(&self) -> impl Iterator<Item = &super::error::LangError> {
        self.stmts.iter().filter_map(|s| match &s.kind {
            StmtKind::Unreadable(e) => Some(&**e),
            _ => None,
        })
    }
}
