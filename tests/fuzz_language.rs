//! Fuzzing the whole language: random streams of plain and LaTeX tokens, builtin names,
//! numbers, brackets, `=`, keywords, newlines and `$` go through `parse_file` and then
//! `evaluate` exactly (`Real`) and in `f64`, traced and not. Nothing may panic (proptest turns
//! a panic into a failure with the shrunk input), and every error's span lies inside the
//! input, on character boundaries.

use exactdq::Real;
use exactdq::language::{EvalOptions, LangError, LanguageLimits, evaluate, parse_file};
use proptest::prelude::*;
use proptest::test_runner::Config;

/// Tokens of both syntaxes, near misses and junk (the builtin names are [`FUNCTIONS`]). Numbers stay small so that a random input's
/// fields stay small (the limits are tested on their own in `language.rs`).
const TOKENS: &[&str] = &[
    "0",
    "1",
    "2",
    "3",
    "12",
    "0.5",
    "1.25",
    "-",
    "+",
    "*",
    "/",
    "^",
    "(",
    ")",
    "[",
    "]",
    ",",
    "=",
    " ",
    " ",
    " ",
    "\n",
    "\n",
    "#",
    "$",
    "$$",
    "let",
    "claim",
    "print",
    "accent",
    "a",
    "b",
    "x",
    "alpha_r",
    "alpha",
    "i",
    "j",
    "k",
    "e",
    "eps",
    "ε",
    "pi",
    "π",
    "rotatoin",
    "(1, 0, 0)",
    "(1, 2, 2)",
    "pi/3",
    "2*pi/5",
    "60",
    "180",
    r"\frac",
    "{",
    "}",
    r"\sqrt",
    r"\left(",
    r"\right)",
    r"\cdot",
    r"\varepsilon",
    r"\epsilon",
    r"\varphi",
    r"\pi",
    r"\cos",
    r"\sin",
    r"\alpha",
    r"\alpha_r",
    r"\alpha_{t}",
    r"\xi",
    r"\Xi_1",
    r"\bar",
    r"\hat",
    r"\tilde",
    r"\bar{\alpha}_r",
    r"\tilde{\alpha}",
    "&",
    r"&=",
    r"\\",
    r"\begin{aligned}",
    r"\end{aligned}",
    r"\[",
    r"\]",
    ".",
    "_",
    "_{",
    "\\",
    "\u{2212}",
    "·",
    "é",
    "\u{0}",
    "conj3 = ",
    "accent \\hat = conj2\n",
];

fn stream() -> impl Strategy<Value = String> {
    let token = prop_oneof![
        3 => prop::sample::select(TOKENS),
        1 => prop::sample::select(FUNCTIONS),
    ];
    prop::collection::vec(token, 0..40).prop_map(|t| t.concat())
}

/// Leaves of a well-formed expression.
const LEAVES: &[&str] = &[
    "0",
    "1",
    "2",
    "3",
    "1/2",
    "0.5",
    "i",
    "j",
    "k",
    "e",
    "pi",
    "pi/3",
    "2*pi/5",
    "a",
    "b",
    "(1, 0, 0)",
    "(1, 2, 2)",
    "(0, 0, 1)",
    "point((1, 2, 3))",
    "rotation((1, 1, 1), 2*pi/3)",
];

/// The builtins, for calls of one, two or three arguments.
const FUNCTIONS: &[&str] = &[
    "sqrt",
    "cos",
    "sin",
    "point",
    "coords",
    "rotation",
    "translation",
    "transform",
    "conj1",
    "conj2",
    "conj3",
    "norm",
    "inv",
    "real",
    "dual",
    "matrix",
    "dot",
    "cross",
];

/// A plain expression that reads (its values may still be of the wrong kinds: those are
/// evaluation errors, which is the point).
fn expression() -> impl Strategy<Value = String> {
    prop::sample::select(LEAVES)
        .prop_map(str::to_string)
        .prop_recursive(4, 24, 3, |inner| {
            prop_oneof![
                (
                    inner.clone(),
                    prop::sample::select(&["+", "-", "*", "/", " "][..]),
                    inner.clone()
                )
                    .prop_map(|(a, op, b)| format!("{a} {op} {b}")),
                (inner.clone(), 0..4i32).prop_map(|(a, n)| format!("({a})^{}", n - 1)),
                inner.clone().prop_map(|a| format!("-({a})")),
                (
                    prop::sample::select(FUNCTIONS),
                    prop::collection::vec(inner, 1..4)
                )
                    .prop_map(|(f, args)| format!("{f}({})", args.join(", "))),
            ]
        })
}

/// A file of statements that mostly read: `let`, `claim`, `print` and book lines of
/// well-formed expressions, with now and then a random token spliced in.
fn statements() -> impl Strategy<Value = String> {
    let stmt = (
        prop::sample::select(&["let a = ", "let b = ", "claim ", "print ", "$$ c = ", "$$ "][..]),
        expression(),
        prop::option::of(expression()),
        prop::option::weighted(
            0.15,
            (any::<prop::sample::Index>(), prop::sample::select(TOKENS)),
        ),
    )
        .prop_map(|(head, body, rhs, splice)| {
            let mut text = match rhs {
                Some(r) if head.starts_with("claim") || head.starts_with("$$") => {
                    format!("{body} = {r}")
                }
                _ => body,
            };
            if let Some((at, token)) = splice {
                let mut cut = at.index(text.len() + 1);
                while !text.is_char_boundary(cut) {
                    cut -= 1;
                }
                text.insert_str(cut, token);
            }
            let close = if head.starts_with("$$") { " $$" } else { "" };
            format!("{head}{text}{close}\n")
        });
    prop::collection::vec(stmt, 1..6).prop_map(|s| s.concat())
}

/// Whether `e`'s span lies inside `src`, on character boundaries, and `e` renders.
pub(crate) fn span_inside(src: &str, e: &LangError) -> Result<(), TestCaseError> {
    prop_assert!(
        e.span.start <= e.span.end && e.span.end <= src.len(),
        "span {:?} outside {} bytes: {e}",
        e.span,
        src.len()
    );
    prop_assert!(
        src.is_char_boundary(e.span.start) && src.is_char_boundary(e.span.end),
        "span {:?} not on character boundaries: {e}",
        e.span
    );
    // rendering never panics either
    let _ = e.render("fuzz", src);
    Ok(())
}

/// Parses and evaluates `src` every way; every error must be well placed.
fn check(src: &str) -> Result<(), TestCaseError> {
    let limits = LanguageLimits::default();
    let program = match parse_file(src, &limits) {
        Ok(p) => p,
        Err(e) => return span_inside(src, &e),
    };
    for trace in [false, true] {
        let opts = EvalOptions {
            trace,
            limits: limits.clone(),
            budget: exactdq::Budget::unlimited(),
            ..EvalOptions::default()
        };
        if let Err(e) = evaluate::<Real>(src, &program, &opts) {
            span_inside(src, &e)?;
        }
        if let Err(e) = evaluate::<f64>(src, &program, &opts) {
            span_inside(src, &e)?;
        }
    }
    Ok(())
}

fn config(cases: u32) -> Config {
    Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    }
}

proptest! {
    #![proptest_config(config(2048))]

    #[test]
    fn random_token_streams_never_panic(src in stream()) {
        check(&src)?;
    }

    #[test]
    fn random_statements_never_panic(src in statements()) {
        check(&src)?;
    }
}

proptest! {
    #![proptest_config(config(1024))]

    /// Arbitrary text, not only tokens: the reader sees every kind of character.
    #[test]
    fn arbitrary_text_never_panics(src in "\\PC{0,80}") {
        check(&src)?;
    }
}

/// The generators reach the evaluator: of 512 random statement files, how many parse and how
/// many evaluate without an error (so the properties above test the evaluator, not only the
/// reader's first error).
#[test]
fn the_statement_generator_reaches_the_evaluator() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    let strategy = statements();
    let (mut parsed, mut evaluated) = (0, 0);
    for _ in 0..512 {
        let src = strategy.new_tree(&mut runner).expect("a value").current();
        check(&src).unwrap_or_else(|e| panic!("{src:?}: {e}"));
        let Ok(program) = parse_file(&src, &LanguageLimits::default()) else {
            continue;
        };
        parsed += 1;
        if evaluate::<Real>(&src, &program, &EvalOptions::default()).is_ok() {
            evaluated += 1;
        }
    }
    println!("of 512 random files {parsed} parse and {evaluated} evaluate");
    assert!(
        parsed >= 50 && evaluated >= 20,
        "{parsed} parse, {evaluated} evaluate"
    );
}
