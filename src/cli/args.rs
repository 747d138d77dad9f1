//! Reading the command line into a [`Command`]: the grammar is clap's derive (`Cli` and the
//! types below); the help texts that depend on the program (its invocation, the language's
//! function list) are added at run time in [`command`].

use std::ffi::OsString;

use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::{ArgMatches, Args, CommandFactory as _, FromArgMatches as _, Parser, ValueEnum};
use clap_complete::Shell;

use super::{Command, Options, PaperOutput, Program, Subcommand, TransformArgs, help};
use exactdq::Limits;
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
        value_parser = positive::<usize>,
        help = format!("Allow number fields up to degree N (default {})", Limits::default().max_degree)
    )]
    max_degree: Option<usize>,
    /// Allow coefficients up to N bits
    #[arg(
        long,
        value_name = "N",
        value_parser = positive::<u64>,
        help = format!(
            "Allow coefficients up to N bits (default {})",
            Limits::default().max_coefficient_bits
        )
    )]
    max_bits: Option<u64>,
}

/// A positive whole number, for `--max-degree` and `--max-bits`.
fn positive<N: std::str::FromStr + PartialOrd + From<u8>>(v: &str) -> Result<N, String> {
    match v.parse::<N>() {
        Ok(n) if n >= N::from(1) => Ok(n),
        _ => Err("expected a positive whole number, e.g. 256".to_owned()),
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
