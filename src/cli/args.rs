//! Reading the command line into a [`Command`]: the grammar is clap's derive (`Cli` and the
//! types below); the help texts that depend on the program (its invocation, the language's
//! function list) are added at run time in [`command`].

use std::ffi::OsString;

use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::{ArgMatches, Args, CommandFactory as _, FromArgMatches as _, Parser, ValueEnum};
use clap_complete::Shell;

use super::{Command, Options, Program, Subcommand, TransformArgs, help};
use crate::Limits;
use crate::language::Format;
use crate::paper::Notation;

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

/// The paper's notation: the last flag given wins.
#[derive(Args, Debug, Clone, Copy)]
struct NotationFlags {
    /// The derivation as one LaTeX align* block (the default)
    #[arg(long, overrides_with_all = ["plain", "json", "tex"])]
    latex: bool,
    /// Plain Unicode text, one line per step
    #[arg(long, overrides_with_all = ["latex", "json", "tex"])]
    plain: bool,
    /// JSON, one object per step (exact values in SymPy-readable syntax, and f64)
    #[arg(long, overrides_with_all = ["latex", "plain", "tex"])]
    json: bool,
    /// A standalone LaTeX document (article + amsmath) for pdflatex
    #[arg(long, overrides_with_all = ["latex", "plain", "json"])]
    tex: bool,
}

impl NotationFlags {
    /// The notation a flag asks for, if one was given (overrides leave at most one set).
    fn notation(self) -> Option<Notation> {
        [
            (self.latex, Notation::Latex),
            (self.plain, Notation::Plain),
            (self.json, Notation::Json),
            (self.tex, Notation::Tex),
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
    /// The paper's Example 1, step by step, exactly (the default command)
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
/// # Examples
/// ```
/// use exactdq::cli::{EXACTDQ, PAPER_EXAMPLE, command};
/// let mut cmd = command(&EXACTDQ);
/// let help = cmd.render_help().to_string();
/// assert!(help.contains("Usage: exactdq [OPTIONS] [COMMAND]"), "{help}");
/// assert!(help.contains("  verify "), "{help}");
/// let mut paper = command(&PAPER_EXAMPLE);
/// assert!(paper.render_usage().to_string().contains("cargo run --release --example paper --"));
/// ```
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
/// # Examples
/// ```
/// use exactdq::cli::{Command, EXACTDQ, Subcommand, parse};
/// use exactdq::paper::Notation;
/// assert_eq!(parse(&EXACTDQ, ["--plain"]).unwrap(), Command::Paper(Notation::Plain));
/// let Command::Language(Subcommand::Eval(expr), options) =
///     parse(&EXACTDQ, ["eval", "-1", "--steps"]).unwrap()
/// else {
///     panic!("eval is a language command")
/// };
/// assert_eq!((expr.as_str(), options.steps), ("-1", true));
///
/// let typo = parse(&EXACTDQ, ["verfy", "f.tex"]).unwrap_err();
/// assert_eq!(typo.exit_code(), 2);
/// assert!(typo.to_string().contains("similar subcommand exists: 'verify'"), "{typo}");
///
/// let help = parse(&EXACTDQ, ["verify", "--help"]).unwrap_err();
/// assert_eq!((help.kind(), help.exit_code()), (clap::error::ErrorKind::DisplayHelp, 0));
/// ```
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
        return Ok(Command::Paper(top.notation().unwrap_or(Notation::Latex)));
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
            Command::Paper(n.unwrap_or(Notation::Latex))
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
mod tests {
    use super::*;
    use crate::cli::{EXACTDQ, PAPER_EXAMPLE};

    fn args(a: &[&str]) -> Result<Command, clap::Error> {
        parse(&EXACTDQ, a)
    }

    /// The message of a usage error (exit code 2), without styles.
    fn error(a: &[&str]) -> String {
        match args(a) {
            Ok(c) => panic!("{a:?} parsed as {c:?}"),
            Err(e) => {
                assert_eq!(e.exit_code(), 2, "{a:?}: {e}");
                e.render().to_string()
            }
        }
    }

    fn language(a: &[&str]) -> (Subcommand, Options) {
        match args(a) {
            Ok(Command::Language(sub, options)) => (sub, options),
            other => panic!("{a:?}: {other:?}"),
        }
    }

    #[test]
    fn the_grammar_is_consistent() {
        command(&EXACTDQ).debug_assert();
        command(&PAPER_EXAMPLE).debug_assert();
    }

    #[test]
    fn parses_the_paper_arguments() {
        let paper = |a: &[&str]| args(a).map_err(|e| e.to_string());
        assert_eq!(paper(&[]), Ok(Command::Paper(Notation::Latex)));
        assert_eq!(paper(&["paper"]), Ok(Command::Paper(Notation::Latex)));
        assert_eq!(
            paper(&["paper", "--plain"]),
            Ok(Command::Paper(Notation::Plain))
        );
        assert_eq!(
            paper(&["--plain", "--latex"]),
            Ok(Command::Paper(Notation::Latex))
        );
        assert_eq!(
            paper(&["--latex", "--plain"]),
            Ok(Command::Paper(Notation::Plain))
        );
        assert_eq!(paper(&["--json"]), Ok(Command::Paper(Notation::Json)));
        assert_eq!(
            paper(&["paper", "--tex"]),
            Ok(Command::Paper(Notation::Tex))
        );
        assert_eq!(
            paper(&["--plain", "paper"]),
            Ok(Command::Paper(Notation::Plain))
        );
        assert_eq!(
            paper(&["--plain", "paper", "--json"]),
            Ok(Command::Paper(Notation::Json))
        );
        for (a, kind) in [
            (&["--help"][..], ErrorKind::DisplayHelp),
            (&["--plain", "-h"][..], ErrorKind::DisplayHelp),
            (&["help"][..], ErrorKind::DisplayHelp),
            (&["help", "verify"][..], ErrorKind::DisplayHelp),
            (&["-V"][..], ErrorKind::DisplayVersion),
            (&["--version"][..], ErrorKind::DisplayVersion),
        ] {
            let e = args(a).unwrap_err();
            assert_eq!((e.kind(), e.exit_code()), (kind, 0), "{a:?}");
        }
        let e = error(&["--frobnicate"]);
        assert!(e.contains("unexpected argument '--frobnicate'"), "{e}");
        let e = error(&["--plain", "--bogus"]);
        assert!(e.contains("'--bogus'") && e.contains("try '--help'"), "{e}");
        let e = error(&["paper", "x"]);
        assert!(
            e.contains("unexpected argument 'x'") && e.contains("Usage: exactdq paper"),
            "{e}"
        );
        // the paper's flags belong to the paper
        let e = error(&["--plain", "verify", "a.tex"]);
        assert!(
            e.contains("`--plain` is a flag of the paper and cannot be used with `verify`"),
            "{e}"
        );
        let e = parse(&PAPER_EXAMPLE, ["x"])
            .unwrap_err()
            .render()
            .to_string();
        assert!(
            e.contains("Usage: cargo run --release --example paper -- [OPTIONS] [COMMAND]"),
            "{e}"
        );
    }

    #[test]
    fn a_mistyped_command_or_option_gets_the_nearest() {
        let e = error(&["verfy", "a.tex"]);
        assert!(
            e.contains("unrecognized subcommand 'verfy'")
                && e.contains("a similar subcommand exists: 'verify'"),
            "{e}"
        );
        let e = error(&["transfrom", "--point", "1,2,3"]);
        assert!(
            e.contains("a similar subcommand exists: 'transform'"),
            "{e}"
        );
        let e = error(&["run", "f", "--stpes"]);
        assert!(
            e.contains("'--stpes'") && e.contains("a similar argument exists: '--steps'"),
            "{e}"
        );
        // before its EXPR, which may start with a hyphen, too
        let e = error(&["eval", "--stpes", "1"]);
        assert!(
            e.contains("'--stpes'") && e.contains("a similar argument exists: '--steps'"),
            "{e}"
        );
        let e = error(&["eval", "1", "--format", "yaml"]);
        assert!(
            e.contains("invalid value 'yaml' for '--format <text|latex|json>'"),
            "{e}"
        );
        assert!(e.contains("[possible values: text, latex, json]"), "{e}");
    }

    #[test]
    fn parses_the_language_commands() {
        let (sub, o) = language(&["verify", "a.tex", "--steps", "--format=json"]);
        assert_eq!(sub, Subcommand::Verify("a.tex".into()));
        assert_eq!(
            (o.steps, o.format, o.check_f64),
            (true, Format::Json, false)
        );
        let (sub, o) = language(&[
            "run",
            "-",
            "--check-f64",
            "--format",
            "tex",
            "--max-bits=64",
        ]);
        assert_eq!(sub, Subcommand::Run("-".into()));
        assert_eq!(
            (o.check_f64, o.format, o.max_bits, o.max_degree),
            (true, Format::Latex, Some(64), None)
        );
        let (_, o) = language(&["eval", "1", "--format", "plain", "--max-degree", "256"]);
        assert_eq!((o.format, o.max_degree), (Format::Text, Some(256)));
        let e = error(&["verify"]);
        assert!(
            e.contains("required arguments were not provided") && e.contains("<FILE>"),
            "{e}"
        );
        let e = error(&["verify", "a", "b"]);
        assert!(e.contains("unexpected argument 'b'"), "{e}");
        let e = error(&["eval", "1", "--max-degree", "0"]);
        assert!(
            e.contains(
                "invalid value '0' for '--max-degree <N>': expected a positive whole number"
            ),
            "{e}"
        );
        let e = error(&["eval", "1", "--max-bits", "many"]);
        assert!(
            e.contains("invalid value 'many' for '--max-bits <N>'"),
            "{e}"
        );
    }

    #[test]
    fn an_expression_may_start_with_a_hyphen() {
        for (a, expr) in [
            (&["eval", "-1"][..], "-1"),
            (&["eval", "-1 + sqrt(2)"][..], "-1 + sqrt(2)"),
            (&["eval", "-x", "--steps"][..], "-x"),
            (&["eval", "--steps", "-1/2"][..], "-1/2"),
            (&["eval", "--", "-1"][..], "-1"),
            (&["eval", "--", "--1"][..], "--1"),
            (&["eval", "--steps", "--", "--1"][..], "--1"),
        ] {
            assert_eq!(language(a).0, Subcommand::Eval(expr.into()), "{a:?}");
        }
        // `--1` looks like an option: clap says how to pass it
        let e = error(&["eval", "--1"]);
        assert!(e.contains("to pass '--1' as a value, use '-- --1'"), "{e}");
        // `-h` stays the help
        let e = args(&["eval", "-h"]).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::DisplayHelp);
    }

    #[test]
    fn transform_keeps_the_motions_in_order() {
        let (sub, _) = language(&[
            "transform",
            "--translate",
            "1,0,0",
            "--rotate",
            "1/3,2/3,2/3:pi/3",
            "--point",
            "4,2,2",
            "--translate=-3,-2,-1",
            "--rotate",
            "0,0,1:90deg@1,0,0",
            "--steps",
            "--translate",
            "0,0,1",
        ]);
        let Subcommand::Transform(t) = sub else {
            panic!("{sub:?}")
        };
        assert_eq!(t.point.as_deref(), Some("4,2,2"));
        assert_eq!(
            t.motions,
            [
                (false, "1,0,0".to_string()),
                (true, "1/3,2/3,2/3:pi/3".to_string()),
                (false, "-3,-2,-1".to_string()),
                (true, "0,0,1:90deg@1,0,0".to_string()),
                (false, "0,0,1".to_string()),
            ]
        );
        let (sub, _) = language(&["transform", "--point", "-1,-2,-3"]);
        assert_eq!(
            sub,
            Subcommand::Transform(TransformArgs {
                point: Some("-1,-2,-3".into()),
                motions: vec![]
            })
        );
        let e = error(&["transform", "--rotate", "1,0,0:pi"]);
        assert!(
            e.contains("required arguments were not provided") && e.contains("--point"),
            "{e}"
        );
        let e = error(&["transform", "--point"]);
        assert!(
            e.contains("a value is required for '--point <X,Y,Z>'"),
            "{e}"
        );
        let e = error(&["transform", "--point", "1,2,3", "--point", "1,2,3"]);
        assert!(
            e.contains("'--point <X,Y,Z>' cannot be used multiple times"),
            "{e}"
        );
        let e = error(&["transform", "--point", "1,2,3", "--spin", "1"]);
        assert!(e.contains("unexpected argument '--spin'"), "{e}");
    }

    #[test]
    fn each_command_has_its_help_with_an_example() {
        let mut cmd = command(&EXACTDQ);
        let top = cmd.render_help().to_string();
        for sub in [
            "verify",
            "run",
            "eval",
            "transform",
            "paper",
            "completions",
            "help",
        ] {
            assert!(top.contains(&format!("\n  {sub} ")), "{sub}: {top}");
        }
        for needle in [
            "--latex",
            "--plain",
            "--json",
            "--tex",
            "Exit status: 0",
            "sclerp",
        ] {
            assert!(top.contains(needle), "{needle}: {top}");
        }
        let options = [
            "--format <text|latex|json>",
            "--steps",
            "--check-f64",
            "--max-degree <N>",
            "--max-bits <N>",
        ];
        for (sub, extra, example) in [
            (
                "verify",
                &["<FILE>"][..],
                "exactdq verify examples/paper-example-1.tex --steps",
            ),
            ("run", &["<FILE>"][..], "| exactdq run -"),
            (
                "eval",
                &["<EXPR>"][..],
                "$ exactdq eval \"rotation((1, 1, 1), 2*pi/3)\"",
            ),
            (
                "transform",
                &[
                    "--point <X,Y,Z>",
                    "--rotate <AXIS:ANGLE[@POINT]>",
                    "--translate <V>",
                ][..],
                "$ exactdq transform --point 4,2,2 --rotate",
            ),
        ] {
            let help = cmd
                .find_subcommand_mut(sub)
                .map(|c| c.render_help().to_string())
                .unwrap_or_default();
            for needle in options.iter().chain(extra).chain([&example]) {
                assert!(help.contains(needle), "{sub} --help lacks {needle}: {help}");
            }
        }
    }

    #[test]
    fn every_help_line_fits_in_100_columns() {
        let mut cmd = command(&EXACTDQ);
        let mut texts = vec![cmd.render_help().to_string()];
        let names: Vec<String> = cmd
            .get_subcommands()
            .map(|s| s.get_name().to_owned())
            .collect();
        for name in names {
            if let Some(sub) = cmd.find_subcommand_mut(&name) {
                texts.push(sub.render_help().to_string());
            }
        }
        for text in texts {
            for line in text.lines() {
                assert!(line.chars().count() <= 100, "{line}");
            }
        }
    }
}
