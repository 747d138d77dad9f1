//! Reading the command line into a [`Command`]: the grammar is clap's derive (`Cli` and the
//! types below); the help texts that depend on the program (its invocation, the language's
//! function list) are added at run time in [`command`].

use std::ffi::OsString;

use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::{ArgMatches, Args, CommandFactory as _, FromArgMatches as _, Parser, ValueEnum};
use clap_complete::Shell;

use super::{Command, Options, PaperOutput, Program, Subcommand, TransformArgs, help};
use exactdq::Limits;
use exactdq::budget;
use exactdq::language::Format;

/// What `exactdq` and `exactdq paper` print without a flag: LaTeX.
const PAPER_DEFAULT: PaperOutput = PaperOutput::Format(Format::Latex);

/// `exactdq`: the paper's flags at the top (for `exactdq --plain`) and the commands.
#[derive(Parser, Debug)]
#[command(
    name = "exactdq",
    version,
    about = "exactdq: exact dual quaternions — rigid motions in exact surds, step by step, \
             cross-checked in f64",
    subcommand_help_heading = "Commands",
    max_term_width = 100
)]
struct Cli {
    #[command(
        flatten,
        next_help_heading = "Paper options (with no command, or after `paper`)"
    )]
    notation: NotationFlags,
    #[command(subcommand)]
    command: Option<Sub>,
}

/// The paper's output (`verify`'s formats, or the standalone document): the last flag given
/// wins.
#[derive(Args, Debug, Clone, Copy)]
struct NotationFlags {
    /// The derivation as one LaTeX align* block, the verdicts as % lines (the default)
    #[arg(long, overrides_with_all = ["plain", "json", "tex"])]
    latex: bool,
    /// Plain Unicode text: the derivation, one line per step, then the verdicts
    #[arg(long, overrides_with_all = ["latex", "json", "tex"])]
    plain: bool,
    /// JSON: the values, verdicts and steps (exact in SymPy-readable syntax, and f64)
    #[arg(long, overrides_with_all = ["latex", "plain", "tex"])]
    json: bool,
    /// A standalone LaTeX document (article + amsmath) for pdflatex
    #[arg(long, overrides_with_all = ["latex", "plain", "json"])]
    tex: bool,
}

impl NotationFlags {
    /// The output a flag asks for, if one was given (overrides leave at most one set).
    fn notation(self) -> Option<PaperOutput> {
        [
            (self.latex, PaperOutput::Format(Format::Latex)),
            (self.plain, PaperOutput::Format(Format::Text)),
            (self.json, PaperOutput::Format(Format::Json)),
            (self.tex, PaperOutput::Document),
        ]
        .into_iter()
        .find_map(|(set, n)| set.then_some(n))
    }

    /// The long name of the flag that was given, if any.
    fn given(self) -> Option<&'static str> {
        [
            (self.latex, "--latex"),
            (self.plain, "--plain"),
            (self.json, "--json"),
            (self.tex, "--tex"),
        ]
        .into_iter()
        .find_map(|(set, n)| set.then_some(n))
    }
}

#[derive(clap::Subcommand, Debug)]
enum Sub {
    /// Check every claim of FILE (plain statements, LaTeX lines) exactly: ✓ or ✗ each
    Verify {
        /// The file to check; - reads standard input
        #[arg(value_name = "FILE")]
        file: String,
        #[command(flatten)]
        options: OptionArgs,
    },
    /// Evaluate FILE and print every `let` and `print`
    Run {
        /// The program to run; - reads standard input
        #[arg(value_name = "FILE")]
        file: String,
        #[command(flatten)]
        options: OptionArgs,
    },
    /// Evaluate one expression, e.g. "rotation((1, 1, 1), 2*pi/3)"
    Eval {
        /// One plain-syntax expression, quoted for the shell (a leading -: see below)
        #[arg(value_name = "EXPR", allow_hyphen_values = true)]
        expr: String,
        #[command(flatten)]
        options: OptionArgs,
    },
    /// The exact image of a point under rotations and translations, in the order given
    Transform {
        /// The point to move, e.g. 4,2,2 or 1/3,2/3,2/3
        #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
        point: String,
        /// A rotation by ANGLE (pi/3 or 60deg) about AXIS [through POINT]
        #[arg(long, value_name = "AXIS:ANGLE[@POINT]", allow_hyphen_values = true)]
        rotate: Vec<String>,
        /// A translation by the vector V, e.g. -3,-2,-1
        #[arg(long, value_name = "V", allow_hyphen_values = true)]
        translate: Vec<String>,
        #[command(flatten)]
        options: OptionArgs,
    },
    /// Verify the paper's Example 1 (embedded), step by step (the default command)
    Paper {
        #[command(flatten)]
        notation: NotationFlags,
    },
    /// Print a completion script for SHELL on standard output
    Completions {
        /// The shell to complete for
        #[arg(value_name = "SHELL")]
        shell: Shell,
    },
}

/// The options every language command takes.
#[derive(Args, Debug, Clone, Copy)]
struct OptionArgs {
    /// Plain syntax that reads back in (the default), LaTeX, or JSON
    #[arg(
        long,
        value_enum,
        value_name = "text|latex|json",
        default_value_t = FormatArg::Text,
        hide_default_value = true,
        hide_possible_values = true
    )]
    format: FormatArg,
    /// Print the derivation first, step by step
    #[arg(long)]
    steps: bool,
    /// Re-run in f64; report the largest absolute error per value
    #[arg(long = "check-f64")]
    check_f64: bool,
    /// Allow number fields up to degree N
    #[arg(
        long,
        value_name = "N",
        value_parser = degree,
        help = format!(
            "Allow number fields up to degree N (default {}, at most {})",
            Limits::default().max_degree,
            Limits::CEILING_DEGREE
        )
    )]
    max_degree: Option<usize>,
    /// Allow coefficients up to N bits
    #[arg(
        long,
        value_name = "N",
        value_parser = bits,
        help = format!(
            "Allow coefficients up to N bits (default {}, at most 2^{})",
            Limits::default().max_coefficient_bits,
            Limits::CEILING_BITS.trailing_zeros()
        )
    )]
    max_bits: Option<u64>,
    /// Stop a run after this many seconds
    #[arg(
        long = "time-limit",
        value_name = "SECONDS",
        value_parser = seconds,
        help = format!(
            "Stop after SECONDS (default {}, at most {})",
            budget::DEFAULT_TIME.as_secs(),
            budget::MAX_TIME.as_secs()
        )
    )]
    time_limit: Option<std::time::Duration>,
    /// Stop a run whose memory grows past SIZE
    #[arg(
        long = "max-memory",
        value_name = "SIZE",
        value_parser = memory,
        help = "Stop past SIZE of memory, e.g. 2G (default 1G, at most 1T)"
    )]
    max_memory: Option<u64>,
}

/// A whole number from 1 to `max`, for `--max-degree` and `--max-bits`.
fn at_most<N>(v: &str, max: N, example: &str) -> Result<N, String>
where
    N: std::str::FromStr + PartialOrd + From<u8> + std::fmt::Display + Copy,
{
    let digits = v.trim();
    if !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()) {
        return match digits.parse::<N>() {
            Ok(n) if n >= N::from(1) && n <= max => Ok(n),
            Ok(n) if n < N::from(1) => {
                Err(format!("expected a positive whole number, e.g. {example}"))
            }
            _ => Err(format!(
                "{} is past the ceiling {max} (what one run can reach on this machine); \
                 use at most {max}",
                abbreviated(digits)
            )),
        };
    }
    Err(format!("expected a positive whole number, e.g. {example}"))
}

/// `--max-degree`: 1 to [`Limits::CEILING_DEGREE`].
fn degree(v: &str) -> Result<usize, String> {
    at_most(v, Limits::CEILING_DEGREE, "256")
}

/// `--max-bits`: 1 to [`Limits::CEILING_BITS`].
fn bits(v: &str) -> Result<u64, String> {
    at_most(v, Limits::CEILING_BITS, "4194304")
}

/// A number's digits, shortened in the middle past 24 of them.
fn abbreviated(digits: &str) -> String {
    if digits.len() <= 24 {
        return digits.to_owned();
    }
    format!(
        "{}…{} ({} digits)",
        &digits[..8],
        &digits[digits.len() - 8..],
        digits.len()
    )
}

/// `--time-limit`: seconds, whole or decimal (`2`, `0.5`), more than 0 and at most
/// [`budget::MAX_TIME`].
fn seconds(v: &str) -> Result<std::time::Duration, String> {
    let t = v.trim();
    let ok = !t.is_empty()
        && t.bytes().all(|b| b.is_ascii_digit() || b == b'.')
        && t.bytes().filter(|&b| b == b'.').count() <= 1
        && t.len() <= 20;
    let secs = if ok { t.parse::<f64>().ok() } else { None };
    match secs {
        Some(s) if s > 0.0 && s <= budget::MAX_TIME.as_secs_f64() => {
            let d = std::time::Duration::from_secs_f64(s);
            if d.is_zero() {
                Err("expected more than 0 seconds, e.g. 10 or 0.5".to_owned())
            } else {
                Ok(d)
            }
        }
        Some(s) if s > 0.0 => Err(format!(
            "{t} s is past the ceiling of {} s (one day)",
            budget::MAX_TIME.as_secs()
        )),
        _ => Err("expected a number of seconds more than 0, e.g. 10 or 0.5".to_owned()),
    }
}

/// The largest `--max-memory`: 1 TiB.
const MAX_MEMORY: u64 = 1 << 40;

/// `--max-memory`: bytes, or a number with a unit K, M, G, T (binary: 1K = 1024 bytes; `KiB`,
/// `MB`, … are read alike), from 1 MiB to 1 TiB.
fn memory(v: &str) -> Result<u64, String> {
    let t = v.trim();
    let split = t.find(|c: char| !c.is_ascii_digit()).unwrap_or(t.len());
    let (digits, unit) = t.split_at(split);
    let shift = match unit.trim().to_ascii_lowercase().as_str() {
        "" | "b" => Some(0),
        "k" | "kb" | "kib" => Some(10),
        "m" | "mb" | "mib" => Some(20),
        "g" | "gb" | "gib" => Some(30),
        "t" | "tb" | "tib" => Some(40),
        _ => None,
    };
    let example = "e.g. 512M or 2G";
    let (Some(shift), false) = (shift, digits.is_empty()) else {
        return Err(format!(
            "expected a size in bytes or with a unit K, M, G or T, {example}"
        ));
    };
    let n = digits
        .parse::<u64>()
        .ok()
        .and_then(|n| n.checked_mul(1 << shift));
    match n {
        Some(n) if (1 << 20..=MAX_MEMORY).contains(&n) => Ok(n),
        Some(n) if n < 1 << 20 => Err(format!("{t} is less than 1M; {example}")),
        _ => Err(format!("{t} is past the ceiling of 1T; {example}")),
    }
}

/// `--format`'s values (`plain` and `tex` are accepted for `text` and `latex`).
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
enum FormatArg {
    // no doc comments here: clap would list the values one per line instead of in one
    // bracket
    #[value(alias = "plain")]
    Text,
    #[value(alias = "tex")]
    Latex,
    Json,
}

impl From<OptionArgs> for Options {
    fn from(o: OptionArgs) -> Self {
        Options {
            format: match o.format {
                FormatArg::Text => Format::Text,
                FormatArg::Latex => Format::Latex,
                FormatArg::Json => Format::Json,
            },
            steps: o.steps,
            check_f64: o.check_f64,
            max_degree: o.max_degree,
            max_bits: o.max_bits,
            time_limit: o.time_limit,
            max_memory: o.max_memory,
        }
    }
}

/// The whole grammar of `program`, with its help texts: what `--help` prints, and what
/// `exactdq completions` describes.
///
/// (`tests::the_grammar_names_the_program` renders it for both programs.)
#[must_use]
pub fn command(program: &Program) -> clap::Command {
    let run = program.invocation;
    let mut cmd = Cli::command()
        .bin_name(run)
        .after_help(help::top_after_help(run));
    for (name, text) in help::examples(run) {
        cmd = cmd.mut_subcommand(name, |sub| sub.after_help(text));
    }
    cmd
}

/// Reads the arguments (without the program name).
///
/// Help and version are reported as clap reports them, as an `Err` whose
/// [`kind`](clap::Error::kind) is [`DisplayHelp`](ErrorKind::DisplayHelp) or
/// [`DisplayVersion`](ErrorKind::DisplayVersion) and whose [`exit_code`](clap::Error::exit_code)
/// is 0; [`run`](super::run) prints them on standard output.
///
/// # Errors
/// A usage error (exit code 2): clap's message names the argument that is not accepted (with
/// the nearest one when it looks mistyped), shows the usage and says how to get help.
///
/// (`tests::parse_reads_a_command_or_says_why_not` shows each case.)
pub fn parse<I, T>(program: &Program, args: I) -> Result<Command, clap::Error>
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let mut cmd = command(program);
    let argv: Vec<OsString> = std::iter::once(OsString::from(program.name))
        .chain(args.into_iter().map(Into::into))
        .collect();
    let matches = match cmd.try_get_matches_from_mut(&argv) {
        Ok(m) => m,
        Err(e) if e.use_stderr() => return Err(mistyped_option(program, &argv).unwrap_or(e)),
        Err(e) => return Err(e),
    };
    let cli = Cli::from_arg_matches(&matches).map_err(|e| e.format(&mut cmd))?;
    let top = cli.notation;
    let Some(sub) = cli.command else {
        return Ok(Command::Paper(top.notation().unwrap_or(PAPER_DEFAULT)));
    };
    if let (Some(flag), Some(name)) = (top.given(), matches.subcommand_name()) {
        if name != "paper" {
            return Err(cmd.error(
                ErrorKind::ArgumentConflict,
                format!(
                    "`{flag}` is a flag of the paper and cannot be used with `{name}`; \
                     `{name}` takes --format text|latex|json"
                ),
            ));
        }
    }
    Ok(match sub {
        Sub::Paper { notation } => {
            // `exactdq --plain paper --json`: the last flag wins, as it does within either
            let n = notation.notation().or(top.notation());
            Command::Paper(n.unwrap_or(PAPER_DEFAULT))
        }
        Sub::Verify { file, options } => {
            Command::Language(Subcommand::Verify(file), options.into())
        }
        Sub::Run { file, options } => Command::Language(Subcommand::Run(file), options.into()),
        Sub::Eval { expr, options } => {
            if expr.starts_with("--") {
                // it must come after `--`: read without hyphen values, the arguments either
                // parse the same or fail with clap's message
                strict(program).try_get_matches_from(&argv)?;
            }
            Command::Language(Subcommand::Eval(expr), options.into())
        }
        Sub::Transform { point, options, .. } => {
            let sub = matches.subcommand_matches("transform");
            let motions = sub.map(motions_in_order).unwrap_or_default();
            let t = TransformArgs {
                point: Some(point),
                motions,
            };
            Command::Language(Subcommand::Transform(t), options.into())
        }
        Sub::Completions { shell } => Command::Completions(shell),
    })
}

/// `transform`'s `--rotate` (`true`) and `--translate` (`false`) values in the order given:
/// derive keeps each option's values apart, the indices put them back in order.
fn motions_in_order(m: &ArgMatches) -> Vec<(bool, String)> {
    let mut motions: Vec<(usize, bool, String)> = Vec::new();
    for (id, rotate) in [("rotate", true), ("translate", false)] {
        let values = m.get_many::<String>(id).into_iter().flatten();
        let indices = m.indices_of(id).into_iter().flatten();
        motions.extend(indices.zip(values).map(|(i, v)| (i, rotate, v.clone())));
    }
    motions.sort_by_key(|(i, ..)| *i);
    motions.into_iter().map(|(_, r, v)| (r, v)).collect()
}

/// The grammar with an EXPR of `eval` that does not start with a hyphen: how the arguments
/// read when a value that starts with one is taken for an option.
fn strict(program: &Program) -> clap::Command {
    command(program).mut_subcommand("eval", |eval| {
        eval.mut_arg("expr", |a| a.allow_hyphen_values(false))
    })
}

/// When the arguments fail to parse: clap's message for an unknown long option among them, as
/// [`strict`] reads them. `eval --stpes 1` takes `--stpes` for the EXPR (it may start with a
/// hyphen) and then fails on `1`; the message to show is the one naming `--stpes`, with the
/// nearest option, `--steps`.
fn mistyped_option(program: &Program, argv: &[OsString]) -> Option<clap::Error> {
    let e = strict(program).try_get_matches_from(argv).err()?;
    let long = matches!(
        e.get(ContextKind::InvalidArg),
        Some(ContextValue::String(arg)) if arg.starts_with("--")
    );
    (e.kind() == ErrorKind::UnknownArgument && long).then_some(e)
}

#[cfg(test)]
mod tests;
