//! Running the commands: reading the input into a [`Document`], calling the library's
//! [`verify`], [`run`] or [`eval`], and printing the [`Report`] in the chosen format (or the
//! error, with where it is and how to raise a limit) with the exit status of its outcome.

use std::io::Read as _;
use std::process::ExitCode;

use super::{Options, PaperOutput, Subcommand, TransformArgs};
use exactdq::language::{
    self, Document, EXPRESSION, Format, LangError, Outcome as Verdicts, Report, eval, run, verify,
    visible,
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
        std::fs::read(file)
            .map_err(|e| format!("exactdq: cannot read `{}`: {e}\n", visible(file)))?
    };
    String::from_utf8(bytes).map_err(|e| {
        format!(
            "exactdq: `{}` is not UTF-8 text (invalid byte at offset {})\n",
            visible(file),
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
    let mut transform = None;
    let document = match sub {
        Subcommand::Verify(f) | Subcommand::Run(f) => match read(f) {
            Ok(source) => Document::new(f.as_str(), source),
            Err(e) => return input_error(e),
        },
        Subcommand::Eval(expr) => Document::new(EXPRESSION, expr.as_str()),
        Subcommand::Transform(t) => match transform_mapped(t, &library, options) {
            Ok(program) => {
                transform = Some(program);
                Document::new("<transform>", transform.as_ref().map_or("", |p| &p.source))
            }
            Err(e) => return input_error(e),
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
            let shown = match &transform {
                Some(program) => program.render(&e),
                None => e.render(&document.name, &document.source),
            };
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

/// One command-line argument of `exactdq transform` as the user typed it (`--rotate
/// 1,0,0:60deg`), and where its pieces (a component, an angle) stand in the program made from
/// it: an error in the program is shown in the argument, with the caret under what was typed.
struct Argument {
    /// The argument as typed, with its flag: `--rotate 1,0,0:60deg`.
    text: String,
    /// The line of the program made from it (1: the point; n + 1: the n-th motion).
    line: usize,
    /// Each piece: (start and end in the program, start in `text`).
    pieces: Vec<(usize, usize, usize)>,
    /// Where the value (after the flag) starts in `text`.
    value_start: usize,
}

impl Argument {
    fn new(flag: &str, value: &str, line: usize) -> Argument {
        Argument {
            text: format!("{flag} {value}"),
            line,
            pieces: Vec::new(),
            value_start: flag.len() + 1,
        }
    }

    /// Appends `piece` (which starts at `at` in the value) to the program `out`, recording it.
    fn push(&mut self, out: &mut String, piece: &str, at: usize) {
        self.pieces
            .push((out.len(), out.len() + piece.len(), self.value_start + at));
        out.push_str(piece);
    }

    /// `span` of the program in this argument: the same text when it lies in one piece, the
    /// place after a piece when it starts right after it, else the whole value.
    fn span_of(&self, span: language::Span) -> language::Span {
        match self
            .pieces
            .iter()
            .find(|&&(start, end, _)| start <= span.start && span.end <= end)
        {
            Some(&(start, _, at)) => {
                language::Span::new(at + span.start - start, at + span.end - start)
            }
            // what the program adds right after a piece (`)` after `3*`): just after it
            None => match self.pieces.iter().find(|&&(_, end, _)| span.start == end) {
                Some(&(start, end, at)) => language::Span::new(at + end - start, at + end - start),
                None => language::Span::new(self.value_start, self.text.len()),
            },
        }
    }
}

/// The program `exactdq transform` evaluates, and where its arguments are in it.
pub(super) struct TransformProgram {
    /// The program.
    pub source: String,
    /// The arguments it was made from.
    arguments: Vec<Argument>,
}

impl TransformProgram {
    /// The error `e` of the program, shown in the argument its line was made from (the caret
    /// under what the user typed); an error of a line the user did not write is shown in the
    /// program.
    fn render(&self, e: &LangError) -> String {
        let (line, _) = e.span.line_col(&self.source);
        match self.arguments.iter().find(|a| a.line == line) {
            Some(a) => {
                let mut e = e.clone();
                e.span = a.span_of(e.span);
                e.render("<command line>", &a.text)
            }
            None => e.render("<transform>", &self.source),
        }
    }
}

/// `text` without the blanks around it, and where it starts in `text`.
fn trimmed(text: &str) -> (&str, usize) {
    let t = text.trim_start();
    (t.trim_end(), text.len() - t.len())
}

/// Splits `text` at commas outside parentheses: each part with its start in `text`.
fn split_top(text: &str) -> Vec<(&str, usize)> {
    let mut parts = Vec::new();
    let (mut depth, mut start) = (0i32, 0);
    for (i, c) in text.char_indices() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            ',' if depth == 0 => {
                parts.push((&text[start..i], start));
                start = i + 1;
            }
            _ => {}
        }
    }
    parts.push((&text[start..], start));
    parts
}

/// `X,Y,Z` (starting at `at` in the argument) as the plain vector `(X, Y, Z)`, appended to
/// `out`.
fn vector(
    what: &str,
    text: &str,
    at: usize,
    arg: &mut Argument,
    out: &mut String,
) -> Result<(), String> {
    let parts = split_top(text);
    if parts.len() != 3 || parts.iter().any(|(p, _)| p.trim().is_empty()) {
        return Err(format!(
            "{what} `{text}` must be three comma-separated numbers, e.g. 4,2,2 or 1/3,2/3,2/3"
        ));
    }
    for (p, _) in &parts {
        if p.contains('\n') || p.contains('#') {
            return Err(format!(
                "{what} `{text}`: a component cannot hold a newline or #"
            ));
        }
    }
    out.push('(');
    for (n, (p, start)) in parts.into_iter().enumerate() {
        if n > 0 {
            out.push_str(", ");
        }
        let (p, lead) = trimmed(p);
        arg.push(out, p, at + start + lead);
    }
    out.push(')');
    Ok(())
}

/// An angle: a plain expression, read as the language reads it — in radians with `pi`
/// (`pi/3`), or in degrees (`60deg`, `60°`, `22.5deg`, `x*deg`) — and one expression on its
/// own, returned with where it starts in `text`: it is read alone first (`options`; the
/// command line's `cli` for the advice on limits), so that an error in it is shown in the
/// argument (`--rotate 1,0,0:60*` puts the caret after the `*`) and it cannot reach the rest
/// of the program (`60deg), X, (1`).
fn angle<'a>(
    text: &'a str,
    at: usize,
    arg: &Argument,
    options: &language::Options,
    cli: Options,
) -> Result<(&'a str, usize), String> {
    let (t, lead) = trimmed(text);
    if t.is_empty() || t.contains('\n') || t.contains('#') {
        return Err(format!(
            "exactdq: the angle `{}` must be an expression such as pi/3 or 60deg\n",
            visible(text)
        ));
    }
    match eval(t, options) {
        Ok(_) => Ok((t, lead)),
        Err(mut e) => {
            let shift = arg.value_start + at + lead;
            e.span = language::Span::new(e.span.start + shift, e.span.end + shift);
            Err(format!(
                "{}\n",
                with_cli_advice(e, cli).render("<command line>", &arg.text)
            ))
        }
    }
}

/// The program `exactdq transform` evaluates: the point, each motion in the order given, their
/// composition (later motions multiply on the left) and the image.
///
/// # Errors
/// A message when an argument does not have the expected shape.
///
/// (`tests::transform_writes_one_let_per_motion` shows one.)
#[cfg(test)]
pub fn transform_program(t: &TransformArgs) -> Result<String, String> {
    transform_mapped(t, &language::Options::default(), Options::default())
        .map(|p| p.source)
        .map_err(|e| e.trim_start_matches("exactdq: ").trim_end().to_owned())
}

/// [`transform_program`] with where its arguments are in it, each angle read alone with
/// `options` first. The error is the whole message to print.
fn transform_mapped(
    t: &TransformArgs,
    options: &language::Options,
    cli: Options,
) -> Result<TransformProgram, String> {
    let shape = |e: String| format!("exactdq: {}\n", visible(&e));
    let point = t
        .point
        .as_deref()
        .ok_or_else(|| shape("`transform` needs `--point X,Y,Z`".into()))?;
    let mut arguments = Vec::new();
    let mut out = String::from("let X = ");
    let mut arg = Argument::new("--point", point, 1);
    vector("--point", point, 0, &mut arg, &mut out).map_err(shape)?;
    out.push('\n');
    arguments.push(arg);
    for (n, (rotate, spec)) in t.motions.iter().enumerate() {
        let n = n + 1;
        if *rotate {
            let mut arg = Argument::new("--rotate", spec, n + 1);
            let (axis, rest) = spec.split_once(':').ok_or_else(|| {
                shape(format!(
                    "--rotate `{spec}` must be AXIS:ANGLE or AXIS:ANGLE@POINT, e.g. 1,0,0:pi/2"
                ))
            })?;
            let angle_at = axis.len() + 1;
            let (ang, through) = match rest.split_once('@') {
                Some((a, p)) => (a, Some(p)),
                None => (rest, None),
            };
            let (ang, lead) = angle(ang, angle_at, &arg, options, cli)?;
            let ang_at = angle_at + lead;
            out.push_str(&format!("let alpha_{n} = rotation("));
            vector("the axis of --rotate", axis, 0, &mut arg, &mut out).map_err(shape)?;
            out.push_str(", ");
            arg.push(&mut out, ang, ang_at);
            if let Some(p) = through {
                out.push_str(", ");
                let p_at = angle_at + rest.len() - p.len();
                vector("the point after @ of --rotate", p, p_at, &mut arg, &mut out)
                    .map_err(shape)?;
            }
            out.push_str(")\n");
            arguments.push(arg);
        } else {
            let mut arg = Argument::new("--translate", spec, n + 1);
            out.push_str(&format!("let alpha_{n} = translation("));
            vector("--translate", spec, 0, &mut arg, &mut out).map_err(shape)?;
            out.push_str(")\n");
            arguments.push(arg);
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
    Ok(TransformProgram {
        source: out,
        arguments,
    })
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
