//! Property tests of the LaTeX reader on hostile input: random and mutated streams of its
//! tokens (commands, braces, `\left`/`\right`, environments, `&`, `\\`, subscripts, accents,
//! Unicode and junk) never panic, and every error — an unreadable statement or part — is a
//! typed [`LangError`] whose span lies inside the segment read, on character boundaries, as
//! does every statement's and part's span. Each run is a few hundred cases, a few seconds.

use proptest::prelude::*;

use super::super::ast::{ExprKind, Stmt, StmtKind};
use super::super::error::LangError;
use super::super::limits::LanguageLimits;
use super::super::notation::Notation;
use super::super::span::Span;
use super::parse_math;
use super::tests::tex_notation;

/// Tokens of the books' LaTeX, near misses and junk.
const PIECES: &[&str] = &[
    "x",
    "q",
    "1",
    "23",
    "0.5",
    "=",
    "+",
    "-",
    "^",
    "_",
    "'",
    "&",
    r"\\",
    "{",
    "}",
    "(",
    ")",
    "[",
    "]",
    "|",
    ",",
    ";",
    "<",
    r"\in",
    r"\approx",
    " ",
    "\n",
    r"\left(",
    r"\right)",
    r"\left[",
    r"\right]",
    r"\left|",
    r"\right|",
    r"\left.",
    r"\bigl(",
    r"\bigr)",
    r"\frac",
    r"\frac{1}{2}",
    r"\dfrac",
    r"\sqrt",
    r"\sqrt[3]",
    r"\cos",
    r"\sin",
    r"\operatorname{sclerp}",
    r"\mathrm{d}",
    r"\mathbf{q}",
    r"\boldsymbol{\alpha}",
    r"\vec{u}",
    r"\hat{\alpha}",
    r"\tilde",
    r"\bar",
    r"\overline{q}",
    r"\alpha",
    r"\theta",
    r"\varphi",
    r"\pi",
    r"\varepsilon",
    r"\epsilon",
    r"\cdot",
    r"\times",
    r"\otimes",
    r"\circ",
    r"^\circ",
    r"\degree",
    r"\ang{30}",
    r"\text{ and }",
    r"\quad",
    r"\,",
    r"\!",
    r"\begin{pmatrix}",
    r"\end{pmatrix}",
    r"\begin{bmatrix}",
    r"\end{bmatrix}",
    r"\begin{aligned}",
    r"\end{aligned}",
    r"\begin{cases}",
    r"\end{cases}",
    r"\end",
    r"\begin",
    r"\label{eq:1}",
    r"\tag{2}",
    r"\nonumber",
    r"\notacommand",
    r"\",
    "%",
    "% a comment\n",
    "$",
    "#",
    "~",
    "°",
    "π",
    "α",
    "ε",
    "·",
    "×",
    "\u{2212}",
    "\u{301}",
    "\u{200b}",
    "\u{feff}",
    "\r",
    "\u{1b}[31m",
    "日本",
    "\0",
];

fn piece() -> impl Strategy<Value = String> {
    prop_oneof![
        8 => prop::sample::select(PIECES).prop_map(str::to_string),
        1 => "\\PC{1,3}",
        1 => "[0-9]{1,30}",
    ]
}

/// An input made of pieces, or a real book line mutated: a piece inserted, a byte range
/// deleted, a range duplicated.
fn input() -> impl Strategy<Value = String> {
    let made = prop::collection::vec(piece(), 0..40).prop_map(|p| p.concat());
    let book = prop::sample::select(vec![
        r"\alpha = \alpha_t \cdot \alpha_r = \left(1 + \frac{\varepsilon}{2} t\right) \left(\cos\frac{\varphi}{2} + \sin\frac{\varphi}{2} u\right)",
        r"\hat{q} = q_r + \varepsilon q_d, \quad q_d = \frac{1}{2} t q_r",
        r"R = \begin{pmatrix} 1 & 0 & 0 \\ 0 & \cos\theta & -\sin\theta \\ 0 & \sin\theta & \cos\theta \end{pmatrix}",
        r"\left| q \right|^2 = q \bar{q} = 1",
        r"x^{23} + \sqrt[3]{8} = \dfrac{\pi}{3} \approx 1.047",
        r"\theta = 30^\circ, \; \mathbf{u} = (1, 0, 0)^T",
    ]);
    let mutated = (
        book,
        piece(),
        any::<prop::sample::Index>(),
        any::<prop::sample::Index>(),
        0..3u8,
    )
        .prop_map(|(line, ins, a, b, how)| {
            let bounds: Vec<usize> = (0..=line.len())
                .filter(|&i| line.is_char_boundary(i))
                .collect();
            let (mut i, mut j) = (*a.get(&bounds), *b.get(&bounds));
            if i > j {
                std::mem::swap(&mut i, &mut j);
            }
            match how {
                0 => format!("{}{ins}{}", &line[..i], &line[i..]),
                1 => format!("{}{}", &line[..i], &line[j..]),
                _ => format!("{}{}{}", &line[..j], &line[i..j], &line[j..]),
            }
        });
    prop_oneof![3 => made, 2 => mutated]
}

/// Whether `s` lies inside `within` and on character boundaries of `src`.
fn inside(src: &str, s: Span, within: Span) -> bool {
    within.start <= s.start
        && s.start <= s.end
        && s.end <= within.end
        && src.is_char_boundary(s.start)
        && src.is_char_boundary(s.end)
}

/// Every statement's, part's and error's span inside `within`; every error renders.
fn check(src: &str, stmts: &[Stmt], within: Span) -> Result<(), TestCaseError> {
    let error = |e: &LangError| -> Result<(), TestCaseError> {
        prop_assert!(
            inside(src, e.span, within),
            "{:?}: {:?} outside {:?}",
            src,
            e,
            within
        );
        let _ = e.render("fuzz.tex", src);
        Ok(())
    };
    for s in stmts {
        prop_assert!(inside(src, s.span, within), "{:?}: statement {:?}", src, s);
        let parts = match &s.kind {
            StmtKind::Unreadable(e) => {
                error(e)?;
                continue;
            }
            StmtKind::Chain(parts) | StmtKind::Claim(parts) => parts.iter().collect(),
            StmtKind::Let { value, .. } => vec![value],
            StmtKind::Print(e) | StmtKind::Expr(e) => vec![e],
            StmtKind::Notation(_) | StmtKind::NotAClaim(_) => Vec::new(),
        };
        for p in parts {
            prop_assert!(inside(src, p.span, within), "{:?}: part {:?}", src, p);
            if let ExprKind::Unreadable(e) = &p.kind {
                error(e)?;
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 640,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    /// The whole text as one segment, and a segment inside text around it, in the notation a
    /// file starts in and in the TeX one; small limits, so that depth and digit limits are hit.
    #[test]
    fn no_latex_input_panics_and_every_span_stays_inside(
        body in input(),
        pre in "[a-z$ ]{0,3}",
        post in "[a-z$ ]{0,3}",
        line in 1usize..1000,
        small in any::<bool>(),
    ) {
        let limits = if small {
            LanguageLimits { max_depth: 4, max_digits: 5, ..LanguageLimits::default() }
        } else {
            LanguageLimits::default()
        };
        let src = format!("{pre}{body}{post}");
        let span = Span::new(pre.len(), pre.len() + body.len());
        for notation in [Notation::default(), tex_notation()] {
            let stmts = parse_math(&src, span, line, &limits, &notation);
            check(&src, &stmts, span)?;
            for s in &stmts {
                prop_assert!(s.line >= line, "{:?}: line {} before {}", src, s.line, line);
            }
        }
    }

    /// Segments read together (a chain continued over displays), each a slice of the text.
    #[test]
    fn segments_read_together_keep_their_spans(parts in prop::collection::vec(input(), 1..4)) {
        let mut src = String::new();
        let mut segs = Vec::new();
        for (k, p) in parts.iter().enumerate() {
            src.push_str("$$");
            let start = src.len();
            src.push_str(p);
            segs.push((Span::new(start, src.len()), k + 1));
            src.push_str("$$\n");
        }
        let stmts = super::read_math(&src, &segs, &LanguageLimits::default(), &tex_notation());
        check(&src, &stmts, Span::new(0, src.len()))?;
    }
}
