//! Fuzzing the evaluator with mutated real programs: the paper's Example 1 file, its book
//! lines and small plain programs (motions, powers, wide angles, claims), each mutated (a
//! token of the language inserted, a range deleted or doubled, a number replaced by a large
//! one), then read and evaluated exactly and in `f64`, traced and not, under a 2 s budget.
//! Nothing may panic, and every error is a typed `LangError` whose span lies inside the input
//! on character boundaries (or the budget's error, naming what it stopped).

use exactdq::Real;
use exactdq::budget::Budget;
use exactdq::language::{EvalOptions, LanguageLimits, evaluate, parse_file};
use proptest::prelude::*;
use proptest::test_runner::Config;
use std::time::Duration;

/// Real inputs to mutate.
const SEEDS: &[&str] = &[
    include_str!("../examples/paper-example-1.tex"),
    include_str!("fixtures/paper-example-1-lines.tex"),
    "let q = rotation((1, 0, 0), 3*pi/2)\nlet r = pow(q, 1/2)\nclaim r*r = q\nprint pow(-1, 1/3)\n",
    "let a = sin(10^20*pi/3)\nlet m = matrix(rotation((1, 2, 2), 2*pi/5))\nprint m*m\n",
    "let s = screw((0, 0, 1), pi/2, 2, (1, 0, 0))\nprint sclerp(1, s, 1/3)\nprint screw_params(s)\n",
    "let (x, y, z) = cross((1, 2, 3), (3, 2, 1))\nclaim dot((x, y, z), (1, 2, 3)) = 0\nprint norm(1 + i)\n",
    "let l = line((1, 0, 0), (0, 1, 0))\nprint transform_line(rotation((0, 0, 1), pi/2), l)\nprint plane((0, 0, 1), 2)\n",
];

/// What a mutation inserts.
const TOKENS: &[&str] = &[
    "(",
    ")",
    ",",
    "=",
    "+",
    "-",
    "*",
    "/",
    "^",
    "pi",
    "eps",
    "i",
    "j",
    "k",
    "1/2",
    "-1",
    "10^20",
    "2^70",
    "0",
    "$$",
    "\\frac{1}{2}",
    "\\cdot",
    "\\left(",
    "\\right)",
    "\n",
    "let ",
    "claim ",
    "print ",
    "pow(",
    "rotation(",
    "sqrt(",
    "cos(",
    "inv(",
    "q",
    "x",
    "\u{feff}",
    "\r",
    "\u{1b}",
    "é",
    "∞",
    "1e308",
    "99999999999999999999",
];

fn mutated() -> impl Strategy<Value = String> {
    (
        prop::sample::select(SEEDS),
        prop::collection::vec(
            (
                prop::sample::select(TOKENS),
                any::<prop::sample::Index>(),
                any::<prop::sample::Index>(),
                0..3u8,
            ),
            1..4,
        ),
    )
        .prop_map(|(seed, edits)| {
            let mut text = seed.to_string();
            for (token, a, b, how) in edits {
                let bounds: Vec<usize> = (0..=text.len())
                    .filter(|&i| text.is_char_boundary(i))
                    .collect();
                let (mut i, mut j) = (*a.get(&bounds), *b.get(&bounds));
                if i > j {
                    std::mem::swap(&mut i, &mut j);
                }
                // keep the edit local: at most 40 bytes deleted or doubled
                if j - i > 40 {
                    j = i + 40;
                    while !text.is_char_boundary(j) {
                        j += 1;
                    }
                }
                text = match how {
                    0 => format!("{}{token}{}", &text[..i], &text[i..]),
                    1 => format!("{}{}", &text[..i], &text[j..]),
                    _ => format!("{}{}{}", &text[..j], &text[i..j], &text[j..]),
                };
            }
            text
        })
}

use crate::fuzz_language::span_inside;

fn check(src: &str) -> Result<(), TestCaseError> {
    let limits = LanguageLimits::default();
    let program = match parse_file(src, &limits) {
        Ok(p) => p,
        Err(e) => return span_inside(src, &e),
    };
    for trace in [false, true] {
        // a budget that runs out is an answer too: a typed error with its span
        let opts = EvalOptions {
            trace,
            limits: limits.clone(),
            budget: Budget {
                time: Some(Duration::from_secs(2)),
                ..Budget::unlimited()
            },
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

proptest! {
    #![proptest_config(Config { cases: 256, failure_persistence: None, ..Config::default() })]

    #[test]
    fn mutated_real_programs_never_panic(src in mutated()) {
        check(&src)?;
    }
}
