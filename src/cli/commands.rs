//! Running the language commands: reading the input, evaluating exactly (and in `f64` when
//! asked), and printing in the chosen format.

use std::io::Read as _;

use super::{Options, Subcommand, TransformArgs};
use crate::Real;
use crate::language::{
    EvalOptions, Evaluation, F64Check, Format, LangError, LanguageLimits, Program, Stmt, StmtKind,
    claims_text, evaluate, parse_expression, parse_file, steps_text, to_json, value_latex,
    value_plain, values_latex, values_text,
};

/// What a command printed and its exit status.
pub(super) struct Outcome {
    pub stdout: String,
    pub stderr: String,
    pub status: u8,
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

/// How long one evaluation may take ([`EvalOptions::time_limit`]): no input hangs the tool.
const TIME_LIMIT: std::time::Duration = std::time::Duration::from_secs(10);

/// Evaluates exactly (tracing when asked) and, with `--check-f64`, again in `f64`.
fn evaluate_all(
    source: &str,
    program: &Program,
    options: Options,
) -> Result<(Evaluation<Real>, Option<F64Check>), LangError> {
    let eval_options = EvalOptions {
        trace: options.steps,
        limits: LanguageLimits::default(),
        time_limit: Some(TIME_LIMIT),
    };
    let exact = evaluate::<Real>(source, program, &eval_options)?;
    let check = options.check_f64.then(|| {
        let f64_options = EvalOptions {
            time_limit: Some(TIME_LIMIT),
            ..EvalOptions::default()
        };
        let float = evaluate::<f64>(source, program, &f64_options);
        F64Check::compare(&exact, float.as_ref().map_err(ToString::to_string))
    });
    Ok((exact, check))
}

/// A field-limit error, with how to raise the limit from the command line.
fn with_cli_advice(e: LangError) -> LangError {
    if e.suggestion.is_some() {
        return e;
    }
    use crate::{Limit, language::LanguageLimit};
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

/// Runs a language command.
pub(super) fn execute(sub: &Subcommand, options: Options) -> Outcome {
    let limits = LanguageLimits::default();
    let mut field = crate::Limits::current();
    if let Some(d) = options.max_degree {
        field.max_degree = d;
    }
    if let Some(b) = options.max_bits {
        field.max_coefficient_bits = b;
    }
    crate::Limits::set(field);
    let (file, source, program) = match sub {
        Subcommand::Verify(f) | Subcommand::Run(f) => {
            let source = match read(f) {
                Ok(s) => s,
                Err(e) => return input_error(e),
            };
            let program = match parse_file(&source, &limits) {
                Ok(p) => p,
                Err(e) => return input_error(format!("{}\n", e.render(f, &source))),
            };
            (f.clone(), source, program)
        }
        Subcommand::Eval(expr) => {
            let e = match parse_expression(expr, &limits) {
                Ok(e) => e,
                Err(err) => return input_error(format!("{}\n", err.render("<expression>", expr))),
            };
            let stmt = Stmt {
                span: e.span,
                kind: StmtKind::Print(e),
                line: 1,
            };
            (
                "<expression>".to_string(),
                expr.clone(),
                Program { stmts: vec![stmt] },
            )
        }
        Subcommand::Transform(t) => {
            let source = match transform_program(t) {
                Ok(s) => s,
                Err(e) => return input_error(format!("exactdq: {e}\n")),
            };
            let program = match parse_file(&source, &limits) {
                Ok(p) => p,
                Err(e) => {
                    let note = motion_note(t, &source, &e);
                    return input_error(format!("{}{note}\n", e.render("<transform>", &source)));
                }
            };
            ("<transform>".to_string(), source, program)
        }
    };
    let (run, check) = match evaluate_all(&source, &program, options) {
        Ok(r) => r,
        Err(e) => {
            let e = with_cli_advice(e);
            let mut shown = e.render(&file, &source);
            if let Subcommand::Transform(t) = sub {
                shown.push_str(&motion_note(t, &source, &e));
            }
            return input_error(format!("{shown}\n"));
        }
    };
    let status = if run.input_errors() > 0 {
        2
    } else if run.all_hold() {
        0
    } else {
        1
    };
    let steps = if options.steps {
        steps_text(&run, options.format)
    } else {
        String::new()
    };
    let stdout = match (options.format, sub) {
        (Format::Json, _) => to_json(&source, &run, options.steps, check.as_ref()),
        (Format::Latex, Subcommand::Verify(_)) => {
            let claims: String = claims_text(&file, &source, &run)
                .lines()
                .map(|l| format!("% {l}\n"))
                .collect();
            format!("{steps}{claims}")
        }
        (Format::Text, Subcommand::Verify(_)) => {
            let mut out = with_blank(steps);
            out.push_str(&claims_text(&file, &source, &run));
            if let Some(c) = &check {
                out.push_str(&check_line(c));
            }
            out
        }
        (format, Subcommand::Transform(_)) => {
            let image = run.entries.last().map(|e| match format {
                Format::Latex => format!("{}\n", value_latex(&e.value)),
                _ => format!("{}\n", value_plain(&e.value)),
            });
            let mut out = with_blank(steps);
            out.push_str(&image.unwrap_or_default());
            if let Some(c) = &check {
                out.push_str(&check_line(c));
            }
            out
        }
        (Format::Latex, _) => {
            // the derivation (when one was recorded), then the values, then the cross-check
            let mut out = with_blank(steps);
            out.push_str(&values_latex(&run));
            if let Some(c) = &check {
                out.push_str(&format!("% {}", check_line(c)));
            }
            out
        }
        (Format::Text, _) => {
            let mut out = with_blank(steps);
            out.push_str(&values_text(&run, check.as_ref()));
            if !run.claims.is_empty() {
                out.push_str(&claims_text(&file, &source, &run));
            }
            out
        }
    };
    Outcome {
        stdout,
        stderr: String::new(),
        status,
    }
}

/// For an error in the program `transform` made: which argument the line came from (line
/// 1 is the point, line n + 1 the n-th motion).
fn motion_note(t: &TransformArgs, source: &str, e: &LangError) -> String {
    let (line, _) = crate::language::line_col(source, e.span.start);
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

fn with_blank(steps: String) -> String {
    if steps.is_empty() {
        steps
    } else {
        format!("{}\n\n", steps.trim_end())
    }
}

fn check_line(c: &F64Check) -> String {
    match &c.failure {
        Some(f) => format!("f64 check: {f}\n"),
        None => format!(
            "f64 check: largest absolute error {:.3e} over {} values\n",
            c.max(),
            c.errors.len()
        ),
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
/// # Examples
/// ```
/// use exactdq::cli::{transform_program, TransformArgs};
/// let t = TransformArgs {
///     point: Some("4,2,2".into()),
///     motions: vec![(true, "1/3,2/3,2/3:pi/3".into()), (false, "-3,-2,-1".into())],
/// };
/// assert_eq!(
///     transform_program(&t).unwrap(),
///     "let X = (4, 2, 2)\nlet alpha_1 = rotation((1/3, 2/3, 2/3), pi/3)\n\
///      let alpha_2 = translation((-3, -2, -1))\nlet alpha = alpha_2 * alpha_1\n\
///      let \\tilde{X} = transform(alpha, X)\n"
/// );
/// ```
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
