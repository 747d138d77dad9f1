//! The language's limits through its library API: oversized input of every kind stops with a
//! limit error quickly, the evaluator does not overflow a small stack on the deepest input the
//! readers accept, and a time limit stops a long evaluation.

use std::time::Instant;

use crate::language::error;
use exactdq::Real;
use exactdq::language::{
    ErrorKind, EvalOptions, LangError, LanguageLimit, LanguageLimits, evaluate, parse_file,
};
use exactdq::{Error, Limit};

/// `src`'s error, which must be a limit error, within two seconds.
fn limit_error(src: &str) -> LangError {
    let start = Instant::now();
    let e = error(src);
    let took = start.elapsed();
    assert_eq!(e.kind, ErrorKind::Limit, "{e}");
    let bound = crate::cli_language::time_bound();
    assert!(took < bound, "{took:?} for {}", &src[..src.len().min(60)]);
    e
}

/// The limit error of book math in `src`: reported in place (verify goes on around it), as the
/// statement the math became, within two seconds.
fn book_limit_error(src: &str) -> LangError {
    let start = Instant::now();
    let p = parse_file(src, &LanguageLimits::default()).unwrap_or_else(|e| panic!("{e}"));
    assert!(start.elapsed() < crate::cli_language::time_bound());
    let e = p
        .unreadable()
        .next()
        .cloned()
        .unwrap_or_else(|| panic!("no unreadable math in {}", &src[..src.len().min(60)]));
    assert_eq!(e.kind, ErrorKind::Limit, "{e}");
    e
}

#[test]
fn oversized_inputs_stop_with_a_limit_error() {
    let big = format!("print {}\n", "1 + ".repeat(300_000));
    assert!(limit_error(&big).message.contains("max_input_bytes"));
    let digits = format!("print {}\n", "7".repeat(100_000));
    assert!(limit_error(&digits).message.contains("max_digits"));
    for nest in [
        format!("print {}1{}\n", "-(".repeat(10_000), ")".repeat(10_000)),
        format!("print {}1{}\n", "sqrt(".repeat(10_000), ")".repeat(10_000)),
        format!("print {}1\n", "2^".repeat(10_000)),
        format!("print {}1\n", "-".repeat(10_000)),
        format!(
            "$$ {}1{} $$\n",
            r"\frac{".repeat(5_000),
            "}{2}".repeat(5_000)
        ),
        format!("$$ {}1{} $$\n", r"\sqrt{".repeat(5_000), "}".repeat(5_000)),
        format!(
            "$$ {}1{} $$\n",
            r"\left(".repeat(5_000),
            r"\right)".repeat(5_000)
        ),
    ] {
        let e = if nest.starts_with("$$") {
            book_limit_error(&nest)
        } else {
            limit_error(&nest)
        };
        assert!(e.message.contains("max_depth"), "{}", &nest[..40]);
    }
    assert!(
        limit_error("print 2^100000\n")
            .message
            .contains("max_exponent")
    );
    assert!(
        limit_error("print 2^-100000\n")
            .message
            .contains("max_exponent")
    );
    assert!(
        limit_error("print (10^1000)^1000\n")
            .message
            .contains("max_coefficient_bits")
    );
    // 23° about (8, 3, 2), of length √77: ℚ(2cos(2π/720), √7, √11), degree 384
    let e = limit_error("print rotation((8, 3, 2), 23*pi/180)\n");
    assert!(e.message.contains("degree 384"), "{e}");
    // cos and sin of 2π/263 in ℚ(ζ_1052)⁺, degree 262
    assert!(
        limit_error("print cos(2*pi/263)\n")
            .message
            .contains("max_degree")
    );
    let squares: String = std::iter::once("let a = 3\n".to_string())
        .chain((0..40).map(|_| "let a = a*a\n".to_string()))
        .collect();
    assert!(
        limit_error(&squares)
            .message
            .contains("max_coefficient_bits")
    );
    let statements = "print 1\n".repeat(10_001);
    assert_eq!(limit_error(&statements).kind, ErrorKind::Limit);
}

#[test]
fn a_power_that_is_not_an_integer_is_refused() {
    let e = error("let x = 2\nprint x^(1/2)\n");
    assert_eq!(
        (e.kind, e.span.text("let x = 2\nprint x^(1/2)\n")),
        (ErrorKind::Type, "(1/2)")
    );
    assert!(e.suggestion.unwrap().contains("sqrt"));
}

/// The deepest input each reader accepts is evaluated (or refused with an error) on a 2 MiB
/// thread, exactly and in `f64`, tracing and not: the evaluator does not overflow the stack.
#[test]
fn the_evaluator_survives_the_deepest_accepted_input_on_a_small_stack() {
    let limits = LanguageLimits::default();
    let mut accepted = Vec::new();
    let shapes: [(&str, &str, &str); 8] = [
        ("-(", "1", ")"),
        ("sqrt(", "4", ")"),
        ("(", "1", ")"),
        ("(1 + ", "1", ")"),
        ("2*(", "i", ")"),
        ("inv(", "2", ")"),
        ("conj3(", "1 + e*i", ")"),
        ("(-", "1", ")^1"),
    ];
    for (open, inner, close) in shapes {
        // the deepest nesting parse_file accepts
        let mut best = None;
        for n in (1..=limits.max_depth + 2).rev() {
            let src = format!("let a = {}{inner}{}\n", open.repeat(n), close.repeat(n));
            if parse_file(&src, &limits).is_ok() {
                best = Some(src);
                break;
            }
        }
        accepted.push(best.unwrap_or_else(|| panic!("no depth of {open} parses")));
    }
    for latex in [r"\frac{1}{", r"\sqrt{", r"\left(", r"-\left("] {
        let close = if latex.contains("left") {
            r"\right)"
        } else {
            "}"
        };
        let close = if latex == r"\frac{1}{" { "}" } else { close };
        for n in (1..=limits.max_depth + 2).rev() {
            let src = format!("$$ x = {}2{} $$\n", latex.repeat(n), close.repeat(n));
            if parse_file(&src, &limits).is_ok() {
                accepted.push(src);
                break;
            }
        }
    }
    let handle = std::thread::Builder::new()
        .stack_size(2 << 20)
        .spawn(move || {
            for src in &accepted {
                let program = parse_file(src, &LanguageLimits::default()).unwrap();
                for trace in [false, true] {
                    let opts = EvalOptions {
                        trace,
                        limits: LanguageLimits::default(),
                        budget: exactdq::Budget::unlimited(),
                        ..EvalOptions::default()
                    };
                    let _ = evaluate::<Real>(src, &program, &opts);
                    let _ = evaluate::<f64>(src, &program, &opts);
                }
            }
            accepted.len()
        })
        .unwrap();
    assert_eq!(
        handle
            .join()
            .expect("the evaluator overflowed a 2 MiB stack"),
        12
    );
}

#[test]
fn a_time_limit_stops_a_long_evaluation() {
    let src = "let a = cos(2*pi/7)\nlet a = inv(a + 1/3)\n".repeat(200);
    let program = parse_file(&src, &LanguageLimits::default()).unwrap();
    let opts = EvalOptions {
        budget: exactdq::Budget {
            time: Some(std::time::Duration::from_micros(1)),
            ..exactdq::Budget::unlimited()
        },
        ..EvalOptions::default()
    };
    let start = Instant::now();
    let e = evaluate::<Real>(&src, &program, &opts).unwrap_err();
    assert!(start.elapsed() < crate::cli_language::time_bound());
    assert_eq!(e.kind, ErrorKind::Limit, "{e}");
    assert!(
        e.message
            .starts_with("the run took longer than its time budget of 0.000001 s while "),
        "{e}"
    );
    assert_eq!(
        e.which_limit(),
        Some(LanguageLimit::Time {
            max: std::time::Duration::from_micros(1)
        })
    );
    // without one, the same program runs to its end
    let short = "let a = cos(2*pi/7)\nlet a = inv(a + 1/3)\n";
    let program = parse_file(short, &LanguageLimits::default()).unwrap();
    assert!(evaluate::<Real>(short, &program, &EvalOptions::default()).is_ok());
}

#[test]
fn a_limit_error_says_which_limit_its_setting_and_what_was_needed() {
    let which = |src: &str| limit_error(src).which_limit();
    let big = format!("print {}\n", "1 + ".repeat(300_000));
    assert_eq!(
        which(&big),
        Some(LanguageLimit::InputBytes {
            needed: big.len(),
            max: 1 << 20
        })
    );
    let digits = format!("print {}\n", "7".repeat(2001));
    assert_eq!(
        which(&digits),
        Some(LanguageLimit::Digits {
            needed: 2001,
            max: 2000
        })
    );
    let book = format!("$$ {} $$\n", "7".repeat(2001));
    assert_eq!(
        book_limit_error(&book).which_limit(),
        Some(LanguageLimit::Digits {
            needed: 2001,
            max: 2000
        })
    );
    let deep = format!("print {}1{}\n", "-(".repeat(300), ")".repeat(300));
    assert!(
        matches!(which(&deep), Some(LanguageLimit::Depth { needed, max: 200 }) if needed > 200),
        "{:?}",
        which(&deep)
    );
    for (src, needed) in [
        ("print 2^100000\n", Some(100_000)),
        ("print 2^-1001\n", Some(1001)),
        ("print 2^(10^30)\n", None),
        // the most negative 64-bit exponent, whose absolute value is not an i64
        ("print 2^(-9223372036854775808)\n", Some(1 << 63)),
        ("print pow(rotation((0, 0, 1), pi/2), 2000)\n", Some(2000)),
    ] {
        assert_eq!(
            which(src),
            Some(LanguageLimit::Exponent { needed, max: 1000 }),
            "{src}"
        );
    }
    let statements = "print 1\n".repeat(10_001);
    assert_eq!(
        which(&statements),
        Some(LanguageLimit::Statements {
            needed: 10_001,
            max: 10_000
        })
    );
    // a value past a field limit: the library's typed limit, through the error's context
    assert_eq!(
        which("print rotation((8, 3, 2), 23*pi/180)\n"),
        Some(LanguageLimit::Field(Limit::Degree {
            needed: Some(384),
            max: 256
        }))
    );
    assert!(
        matches!(
            which("print (10^1000)^1000\n"),
            Some(LanguageLimit::Field(Limit::CoefficientBits { needed: Some(n), max: 1_048_576 }))
                if n > 1_048_576
        ),
        "{:?}",
        which("print (10^1000)^1000\n")
    );
    // an error that passed no limit has none
    assert_eq!(error("print 1/0\n").which_limit(), None);
}

#[test]
fn a_field_limit_error_keeps_the_library_error_as_its_source() {
    let e = limit_error("print rotation((8, 3, 2), 23*pi/180)\n");
    // the language error → the library error with its context → the limit error itself
    let source = std::error::Error::source(&e).expect("a source");
    let library = source.downcast_ref::<Error>().expect("an exactdq::Error");
    assert_eq!(e.message, library.to_string());
    assert!(matches!(library, Error::Context { .. }), "{library:?}");
    let inner = std::error::Error::source(library).expect("the context's error");
    assert_eq!(
        inner.downcast_ref::<Error>(),
        Some(library.root()),
        "{inner}"
    );
    assert!(std::error::Error::source(inner).is_none());
    // a limit of the language's own has no library error behind it
    let e = limit_error("print 2^100000\n");
    assert!(std::error::Error::source(&e).is_none());
}

#[test]
fn the_library_never_sets_the_process_wide_limits() {
    // limits are scoped to a computation (`Limits::with`); only the command line may set them
    fn calls(dir: &std::path::Path, found: &mut Vec<String>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                if !path.ends_with("cli") && !path.ends_with("bin") {
                    calls(&path, found);
                }
            } else if path.extension().is_some_and(|e| e == "rs") && !path.ends_with("main.rs") {
                let text = std::fs::read_to_string(&path).unwrap_or_default();
                if text.contains("Limits::set(") {
                    found.push(path.display().to_string());
                }
            }
        }
    }
    let mut found = Vec::new();
    calls(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut found,
    );
    assert!(found.is_empty(), "Limits::set in {found:?}");
}
