//! Running the commands: reading the input into a [`Document`], calling the library's
//! [`verify`], [`run`] or [`eval`], and printing the [`Report`] in the chosen format (or the
//! error, with where it is and how to raise a limit) with the exit status of its outcome.

use std::io::Read as _;
use std::process::ExitCode;

use super::{Options, PaperOutput, Subcommand, TransformArgs};
use exactdq::language::{
    self, Document, EXPRESSION, Format, LangError, Outcome as Verdicts, Report, eval, run, verify,
};
use exactdq::{Budget, Limits};

/// What a command printed and its exit status.
pub(super) struct Outcome {
    pub stdout: String,
    pub stderr: String,
    pub status: u8,
}

impl Outcome {
    /// Prints the outputs and returns the exit status.
    pub(super) fn print(self) -> ExitCode {
        print!("{}", self.stdout);
        if !self.stderr.is_empty() {
            eprint!("{}", self.stderr);
        }
        ExitCode::from(self.status)
    }
}

fn input_error(stderr: String) -> Outcome {
    Outcome {
        stdout: String::new(),
        stderr,
        status: 2,
    }
}

fn read(file: &str) -> Result<String, String> {
    let bytes = if file == "-" {
        let mut buf = Vec::new();
        std::io::stdin()
            .read_to_end(&mut buf)
            .map_err(|e| format!("exactdq: cannot read standard input: {e}\n"))?;
        buf
    } else {
        std::fs::read(file).map_err(|e| format!("exactdq: cannot read `{file}`: {e}\n"))?
    };
    String::from_utf8(bytes).map_err(|e| {
        format!(
            "exactdq: `{file}` is not UTF-8 text (invalid byte at offset {})\n",
            e.utf8_error().valid_up_to()
        )
    })
}

/// The run's budget: `--time-limit` and `--max-memory`, or the defaults (10 s, 1 GiB). The
/// whole command runs under it — reading, evaluating and writing the output — so no input
/// hangs the tool or takes gigabytes.
fn budget(options: Options) -> Budget {
    Budget {
        time: Some(options.time_limit.unwrap_or(exactdq::budget::DEFAULT_TIME)),
        memory: Some(
            options
                .max_memory
                .unwrap_or(exactdq::budget::DEFAULT_MEMORY),
        ),
        cancel: None,
    }
}

/// Runs `command` under the run's budget; past it, the error with how to raise the limit.
fn within_budget(options: Options, command: impl FnOnce() -> Outcome) -> Outcome {
    match budget(options).run(command) {
        Ok(outcome) => outcome,
        Err(e) => {
            let advice = match e {
                exactdq::Error::BudgetExceeded {
                    exceeded: exactdq::budget::Exceeded::Memory { .. },
                    ..
                } => memory_advice(options),
                _ => time_advice(options),
            };
            input_error(format!(
                "exactdq: {e}
  = help: {advice}
"
            ))
        }
    }
}

fn time_advice(options: Options) -> String {
    let now = options.time_limit.unwrap_or(exactdq::budget::DEFAULT_TIME);
    format!(
        "give it more time from the command line with --time-limit SECONDS (now {} s)",
        now.as_secs_f64()
    )
}

fn memory_advice(options: Options) -> String {
    let now = options
        .max_memory
        .unwrap_or(exactdq::budget::DEFAULT_MEMORY);
    format!(
        "give it more memory from the command line with --max-memory SIZE, e.g. 2G (now {} MiB)",
        now >> 20
    )
}

/// The library's options for the command line's: the field limits raised by `--max-degree`
/// and `--max-bits` (for this call only); the budget is the enclosing run's.
fn library_options(options: Options) -> language::Options {
    let mut limits = Limits::current();
    if let Some(d) = options.max_degree {
        limits.max_degree = d;
    }
    if let Some(b) = options.max_bits {
        limits.max_coefficient_bits = b;
    }
    language::Options {
        trace: options.steps,
        check_f64: options.check_f64,
        limits,
        budget: Budget::unlimited(),
        ..language::Options::default()
    }
}

/// A field-limit error, with how to raise the limit from the command line (the setting it
/// names is the one the call ran with, carried by the error's typed limit).
fn with_cli_advice(e: LangError, options: Options) -> LangError {
    use exactdq::{Limit, language::LanguageLimit};
    match e.which_limit() {
        Some(LanguageLimit::Time { .. }) => return e.with_suggestion(time_advice(options)),
        Some(LanguageLimit::Memory { .. }) => return e.with_suggestion(memory_advice(options)),
        _ => {}
    }
    if e.suggestion.is_some() {
        return e;
    }
    let advice = match e.which_limit() {
        Some(LanguageLimit::Field(Limit::Degree { max, .. })) => {
            format!("raise the limit from the command line with --max-degree N (now {max})")
        }
        Some(LanguageLimit::Field(Limit::CoefficientBits { max, .. })) => {
            format!("raise the limit from the command line with --max-bits N (now {max})")
        }
        _ => return e,
    };
    e.with_suggestion(advice)
}

/// The exit status of a report: 0 when it passed, 1 when a claim fails, 2 on an input error.
fn status(report: &Report) -> u8 {
    match report.outcome() {
        Verdicts::Passed => 0,
        Verdicts::Failed => 1,
        Verdicts::InputError => 2,
    }
}

/// Runs a language command, within the run's budget.
pub(super) fn execute(sub: &Subcommand, options: Options) -> Outcome {
    within_budget(options, || execute_within(sub, options))
}

fn execute_within(sub: &Subcommand, options: Options) -> Outcome {
    let library = library_options(options);
    let document = match sub {
        Subcommand::Verify(f) | Subcommand::Run(f) => match read(f) {
            Ok(source) => Document::new(f.as_str(), source),
            Err(e) => return input_error(e),
        },
        Subcommand::Eval(expr) => Document::new(EXPRESSION, expr.as_str()),
        Subcommand::Transform(t) => match transform_program(t) {
            Ok(source) => Document::new("<transform>", source),
            Err(e) => return input_error(format!("exactdq: {e}\n")),
        },
    };
    let report = match sub {
        Subcommand::Verify(_) => verify(&document, &library),
        Subcommand::Run(_) | Subcommand::Transform(_) => run(&document, &library),
        Subcommand::Eval(expr) => eval(expr, &library),
    };
    let report = match report {
        Ok(r) => r,
        Err(e) => {
            let e = with_cli_advice(e, options);
            let mut shown = e.render(&document.name, &document.source);
            if let Subcommand::Transform(t) = sub {
                shown.push_str(&motion_note(t, &document.source, &e));
            }
            return input_error(format!("{shown}\n"));
        }
    };
    let stdout = match (sub, options.format) {
        // the image of the point (the JSON has every value)
        (Subcommand::Transform(_), Format::Text | Format::Latex) => {
            report.last_value(options.format)
        }
        (_, format) => report.write(format),
    };
    Outcome {
        stdout,
        stderr: String::new(),
        status: status(&report),
    }
}

/// The paper's Example 1 as `exactdq verify examples/paper-example-1.tex` reads it, embedded.
const EXAMPLE_1: &str = include_str!("../../examples/paper-example-1.tex");

/// The name its verdicts cite: the file's, so that the output is the one
/// `exactdq verify examples/paper-example-1.tex --steps --check-f64` prints in the repository.
const EXAMPLE_1_NAME: &str = "examples/paper-example-1.tex";

/// `exactdq paper`: `verify` of the embedded Example 1 file with `--steps` and `--check-f64`,
/// in one of `verify`'s formats or as a standalone document.
pub(super) fn paper(output: PaperOutput) -> Outcome {
    let options = Options {
        steps: true,
        check_f64: true,
        ..Options::default()
    };
    within_budget(options, || paper_within(output, options))
}

fn paper_within(output: PaperOutput, options: Options) -> Outcome {
    let document = Document::new(EXAMPLE_1_NAME, EXAMPLE_1);
    let report = match verify(&document, &library_options(options)) {
        Ok(r) => r,
        Err(e) => return input_error(format!("{}\n", e.render(&document.name, &document.source))),
    };
    let stdout = match output {
        PaperOutput::Format(format) => report.write(format),
        PaperOutput::Document => report.to_document(exactdq::paper::TITLE),
    };
    Outcome {
        stdout,
        stderr: String::new(),
        status: status(&report),
    }
}

/// For an error in the program `transform` made: which argument the line came from (line
/// 1 is the point, line n + 1 the n-th motion).
fn motion_note(t: &TransformArgs, source: &str, e: &LangError) -> String {
    let (line, _) = e.span.line_col(source);
    match line.checked_sub(2).and_then(|n| t.motions.get(n)) {
        Some((rotate, spec)) => format!(
            "\n  = note: from `--{} {spec}`",
            if *rotate { "rotate" } else { "translate" }
        ),
        None if line == 1 => format!(
            "\n  = note: from `--point {}`",
            t.point.as_deref().unwrap_or_default()
        ),
        None => String::new(),
    }
}

/// Splits `text` at commas outside parentheses.
fn split_top(text: &str) -> Vec<&str> {
    let mut parts = Vec::new();
    let (mut depth, mut start) = (0i32, 0);
    for (i, c) in text.char_indices() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(&text[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    parts.push(&text[start..]);
    parts
}

/// `X,Y,Z` as the plain vector `(X, Y, Z)`.
fn vector(what: &str, text: &str) -> Result<String, String> {
    let parts = split_top(text);
    if parts.len() != 3 || parts.iter().any(|p| p.trim().is_empty()) {
        return Err(format!(
            "{what} `{text}` must be three comma-separated numbers, e.g. 4,2,2 or 1/3,2/3,2/3"
        ));
    }
    for p in &parts {
        if p.contains('\n') || p.contains('#') {
            return Err(format!(
                "{what} `{text}`: a component cannot hold a newline or #"
            ));
        }
    }
    Ok(format!(
        "({})",
        parts
            .iter()
            .map(|p| p.trim())
            .collect::<Vec<_>>()
            .join(", ")
    ))
}

/// An angle: a plain expression, read as the language reads it — in radians with `pi`
/// (`pi/3`), or in degrees (`60deg`, `60°`, `22.5deg`, `x*deg`).
fn angle(text: &str) -> Result<String, String> {
    let t = text.trim();
    if t.is_empty() || t.contains('\n') || t.contains('#') {
        return Err(format!(
            "the angle `{text}` must be an expression such as pi/3 or 60deg"
        ));
    }
    Ok(t.to_string())
}

/// The program `exactdq transform` evaluates: the point, each motion in the order given, their
/// composition (later motions multiply on the left) and the image.
///
/// # Errors
/// A message when an argument does not have the expected shape.
///
/// (`tests::transform_writes_one_let_per_motion` shows one.)
pub fn transform_program(t: &TransformArgs) -> Result<String, String> {
    let point = t
        .point
        .as_deref()
        .ok_or("`transform` needs `--point X,Y,Z`")?;
    let mut out = format!("let X = {}\n", vector("--point", point)?);
    for (n, (rotate, spec)) in t.motions.iter().enumerate() {
        let n = n + 1;
        if *rotate {
            let (axis, rest) = spec.split_once(':').ok_or_else(|| {
                format!("--rotate `{spec}` must be AXIS:ANGLE or AXIS:ANGLE@POINT, e.g. 1,0,0:pi/2")
            })?;
            let (ang, through) = match rest.split_once('@') {
                Some((a, p)) => (a, Some(p)),
                None => (rest, None),
            };
            let axis = vector("the axis of --rotate", axis)?;
            let ang = angle(ang)?;
            match through {
                Some(p) => {
                    let p = vector("the point after @ of --rotate", p)?;
                    out.push_str(&format!("let alpha_{n} = rotation({axis}, {ang}, {p})\n"));
                }
                None => out.push_str(&format!("let alpha_{n} = rotation({axis}, {ang})\n")),
            }
        } else {
            let v = vector("--translate", spec)?;
            out.push_str(&format!("let alpha_{n} = translation({v})\n"));
        }
    }
    let composed = match t.motions.len() {
        0 => "1".to_string(),
        n => (1..=n)
            .rev()
            .map(|k| format!("alpha_{k}"))
            .collect::<Vec<_>>()
            .join(" * "),
    };
    out.push_str(&format!("let alpha = {composed}\n"));
    out.push_str("let \\tilde{X} = transform(alpha, X)\n");
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transform_writes_one_let_per_motion() {
        let t = TransformArgs {
            point: Some("4,2,2".into()),
            motions: vec![
                (true, "1/3,2/3,2/3:pi/3".into()),
                (false, "-3,-2,-1".into()),
            ],
        };
        assert_eq!(
            transform_program(&t).unwrap(),
            "let X = (4, 2, 2)\nlet alpha_1 = rotation((1/3, 2/3, 2/3), pi/3)\n\
             let alpha_2 = translation((-3, -2, -1))\nlet alpha = alpha_2 * alpha_1\n\
             let \\tilde{X} = transform(alpha, X)\n"
        );
    }

    #[test]
    fn the_paper_is_the_embedded_file_verified() {
        let out = paper(PaperOutput::Format(Format::Text));
        assert_eq!((out.status, out.stderr.as_str()), (0, ""));
        assert!(
            out.stdout
                .contains("18 claims: 17 hold, 0 fail, 1 not checked\nf64 check: "),
            "{}",
            out.stdout
        );
    }
}
