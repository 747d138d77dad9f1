//! Property tests of the file splitter and the source reader on hostile input: random files
//! made of plain statements, math delimiters (`$`, `$$`, `\[ \]`, `\( \)`, environments),
//! prose, `notation` lines, reStructuredText and Markdown math, comments, CR, BOM, NUL and
//! control characters, and mutations of real files, never panic in [`segments`] or
//! [`parse_file`]; every segment is a slice of the file on character boundaries, in order, and
//! every error (the first one, and each unreadable statement's) is a typed [`LangError`] with
//! a span inside the file.

use proptest::prelude::*;

use super::*;
use crate::language::ast::ExprKind;

/// Pieces of files.
const PIECES: &[&str] = &[
    "let x = 1\n",
    "let q = rotation((1, 0, 0), pi/3)\n",
    "claim x = 1\n",
    "print x\n",
    "accent hat = conj3\n",
    "notation tuple = (x, y, z, w)\n",
    "notation dual = e\n",
    "notation words = letters\n",
    "notation bogus\n",
    "let\n",
    "x = 1\n",
    "= 2\n",
    ", (1)\n",
    "The motion is\n",
    "Prose with a $ sign and 50% off.\n",
    "$",
    "$$",
    "$x = 1$",
    "$$\\alpha = 1$$",
    "$$\\alpha = 1",
    "\\[",
    "\\]",
    "\\(",
    "\\)",
    "\\[ q = \\hat{q} \\]",
    "\\begin{equation}",
    "\\end{equation}",
    "\\begin{align*}",
    "\\end{align*}",
    "x &= 1 \\\\ y &= 2",
    "\\begin{document}",
    "\\begin{verbatim}$$\\end{verbatim}",
    "\\end{align}",
    "\\begin{equatio}",
    "% comment $$\n",
    "\\%",
    "\\$",
    ".. math::\n\n   x = 1\n\n",
    ":math:`x = 1`",
    "```math\nx = 1\n```\n",
    "`",
    "\n",
    "\n\n",
    "\r\n",
    "\r",
    " ",
    "\t",
    "\u{feff}",
    "\0",
    "\u{1b}[2J",
    "\u{85}",
    "\u{2028}",
    "日本語",
    "e\u{301}",
    "#",
    "\\",
    "{",
    "}",
];

fn piece() -> impl Strategy<Value = String> {
    prop_oneof![
        8 => prop::sample::select(PIECES).prop_map(str::to_string),
        1 => "\\PC{1,4}",
    ]
}

/// A file of pieces, or a real file mutated (a piece inserted, a range deleted or doubled).
fn file() -> impl Strategy<Value = String> {
    let made = prop::collection::vec(piece(), 0..30).prop_map(|p| p.concat());
    let real = prop::sample::select(vec![
        "let t = (1, 2, 3)\nThe translation is\n$$\\alpha_t = 1 + \\frac{\\varepsilon}{2} t$$\nand\n\\[ \\alpha = \\alpha_t \\cdot 1 \\]\n",
        "notation tuple = (w, x, y, z)\n\\begin{align*}\nq &= (1, 0, 0, 0) \\\\\n  &= 1\n\\end{align*}\n",
        "let q = rotation((0, 0, 1), pi/2)\nclaim q*conj3(q) = 1\nprint pow(q, 1/2)\n",
        ".. math::\n\n   x = 2\n\nText :math:`x = 2` here.\n",
        "q = 1 + 2\n= 3\n, (1)\n",
    ]);
    let mutated = (
        real,
        piece(),
        any::<prop::sample::Index>(),
        any::<prop::sample::Index>(),
        0..3u8,
    )
        .prop_map(|(text, ins, a, b, how)| {
            let bounds: Vec<usize> = (0..=text.len())
                .filter(|&i| text.is_char_boundary(i))
                .collect();
            let (mut i, mut j) = (*a.get(&bounds), *b.get(&bounds));
            if i > j {
                std::mem::swap(&mut i, &mut j);
            }
            match how {
                0 => format!("{}{ins}{}", &text[..i], &text[i..]),
                1 => format!("{}{}", &text[..i], &text[j..]),
                _ => format!("{}{}{}", &text[..j], &text[i..j], &text[j..]),
            }
        });
    prop_oneof![3 => made, 2 => mutated]
}

/// Whether `s` is a span of `src` on character boundaries.
fn within(src: &str, s: Span) -> bool {
    s.start <= s.end
        && s.end <= src.len()
        && src.is_char_boundary(s.start)
        && src.is_char_boundary(s.end)
}

fn error_inside(src: &str, e: &LangError) -> Result<(), TestCaseError> {
    prop_assert!(within(src, e.span), "{:?}: {:?}", src, e);
    let _ = e.render("fuzz", src);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 1024,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn no_file_panics_the_splitter_or_the_reader(src in file()) {
        match segments(&src) {
            Ok(segs) => {
                let mut last = 0;
                for s in &segs {
                    prop_assert!(within(&src, s.span), "{:?}: {:?}", src, s);
                    prop_assert!(s.span.start >= last, "{:?}: out of order {:?}", src, segs);
                    prop_assert!(s.line >= 1, "{:?}: {:?}", src, s);
                    last = s.span.end;
                }
            }
            Err(e) => error_inside(&src, &e)?,
        }
        for limits in [LanguageLimits::default(), LanguageLimits { max_depth: 3, max_statements: 4, ..LanguageLimits::default() }] {
            match parse_file(&src, &limits) {
                Ok(program) => {
                    for e in program.unreadable() {
                        error_inside(&src, e)?;
                    }
                    for s in &program.stmts {
                        prop_assert!(within(&src, s.span), "{:?}: {:?}", src, s);
                        if let StmtKind::Chain(parts) = &s.kind {
                            for p in parts {
                                prop_assert!(within(&src, p.span), "{:?}: {:?}", src, p);
                                if let ExprKind::Unreadable(e) = &p.kind {
                                    error_inside(&src, e)?;
                                }
                            }
                        }
                    }
                }
                Err(e) => error_inside(&src, &e)?,
            }
        }
    }
}
