//! Reading the command line into a [`Command`].

use super::{Command, Options, Program, Subcommand, TransformArgs};
use crate::language::Format;
use crate::paper::Notation;

/// Reads the arguments (without the program name).
///
/// # Errors
/// A message naming the first argument that is not accepted, and how to get help.
///
/// # Examples
/// ```
/// use exactdq::cli::{Command, EXACTDQ, parse};
/// use exactdq::paper::Notation;
/// assert_eq!(parse(&EXACTDQ, ["--plain".to_owned()]), Ok(Command::Paper(Notation::Plain)));
/// assert!(parse(&EXACTDQ, ["--plain".to_owned(), "--bogus".to_owned()]).is_err());
/// assert!(matches!(parse(&EXACTDQ, ["verify".to_owned(), "f.tex".to_owned()]), Ok(Command::Language(..))));
/// ```
pub fn parse(program: &Program, args: impl IntoIterator<Item = String>) -> Result<Command, String> {
    let args: Vec<String> = args.into_iter().collect();
    let help = || format!("run `{} --help` for what is accepted", program.invocation);
    match args.first().map(String::as_str) {
        Some(sub @ ("verify" | "run" | "eval" | "transform")) => {
            parse_language(sub, &args[1..], program).map_err(|e| format!("{e}; {}", help()))
        }
        _ => parse_paper(&args, program),
    }
}

fn parse_paper(args: &[String], program: &Program) -> Result<Command, String> {
    let mut notation = Notation::Latex;
    for arg in args {
        match arg.as_str() {
            "paper" => {}
            "--latex" => notation = Notation::Latex,
            "--plain" => notation = Notation::Plain,
            "--json" => notation = Notation::Json,
            "--tex" => notation = Notation::Tex,
            "-h" | "--help" => return Ok(Command::Help),
            "-V" | "--version" => return Ok(Command::Version),
            other => {
                return Err(format!(
                    "unknown argument `{other}`; run `{} --help` for what is accepted",
                    program.invocation
                ));
            }
        }
    }
    Ok(Command::Paper(notation))
}

fn parse_format(v: &str) -> Result<Format, String> {
    match v {
        "text" | "plain" => Ok(Format::Text),
        "latex" | "tex" => Ok(Format::Latex),
        "json" => Ok(Format::Json),
        other => Err(format!(
            "unknown format `{other}` (expected text, latex or json)"
        )),
    }
}

/// A positive whole number for `option`.
fn parse_count<N: std::str::FromStr + PartialOrd + From<u8>>(
    v: &str,
    option: &str,
) -> Result<N, String> {
    match v.parse::<N>() {
        Ok(n) if n >= N::from(1) => Ok(n),
        _ => Err(format!(
            "`{option}` needs a positive whole number, not `{v}`"
        )),
    }
}

/// `--name=value` or `--name value`: the value, consuming the next argument when needed.
fn value_of<'a>(
    arg: &'a str,
    name: &str,
    rest: &mut impl Iterator<Item = &'a String>,
) -> Result<Option<&'a str>, String> {
    if arg == name {
        return rest
            .next()
            .map(|s| Some(s.as_str()))
            .ok_or_else(|| format!("`{name}` needs a value"));
    }
    Ok(arg.strip_prefix(name).and_then(|r| r.strip_prefix('=')))
}

fn parse_language(sub: &str, args: &[String], _program: &Program) -> Result<Command, String> {
    let mut options = Options::default();
    let mut positional: Vec<String> = Vec::new();
    let mut transform = TransformArgs::default();
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        let a = arg.as_str();
        if a == "-h" || a == "--help" {
            return Ok(Command::Help);
        }
        if a == "--" {
            // the end of the options: `exactdq eval -- --1`
            positional.extend(it.by_ref().cloned());
            break;
        }
        if a == "--steps" {
            options.steps = true;
            continue;
        }
        if a == "--check-f64" {
            options.check_f64 = true;
            continue;
        }
        if let Some(v) = value_of(a, "--max-degree", &mut it)? {
            options.max_degree = Some(parse_count(v, "--max-degree")?);
            continue;
        }
        if let Some(v) = value_of(a, "--max-bits", &mut it)? {
            options.max_bits = Some(parse_count(v, "--max-bits")?);
            continue;
        }
        if let Some(v) = value_of(a, "--format", &mut it)? {
            options.format = parse_format(v)?;
            continue;
        }
        if sub == "transform" {
            if let Some(v) = value_of(a, "--point", &mut it)? {
                if transform.point.replace(v.to_string()).is_some() {
                    return Err("`--point` is given twice; give one point".into());
                }
                continue;
            }
            if let Some(v) = value_of(a, "--rotate", &mut it)? {
                transform.motions.push((true, v.to_string()));
                continue;
            }
            if let Some(v) = value_of(a, "--translate", &mut it)? {
                transform.motions.push((false, v.to_string()));
                continue;
            }
        }
        if a.starts_with("--") {
            return Err(format!("unknown option `{a}` for `{sub}`"));
        }
        positional.push(arg.clone());
    }
    let one = |what: &str| -> Result<String, String> {
        match positional.as_slice() {
            [x] => Ok(x.clone()),
            [] => Err(format!("`{sub}` needs {what}")),
            [_, extra, ..] => Err(format!(
                "unexpected argument `{extra}` (`{sub}` takes one argument: {what})"
            )),
        }
    };
    let subcommand = match sub {
        "verify" => Subcommand::Verify(one("a FILE (or - for standard input)")?),
        "run" => Subcommand::Run(one("a FILE (or - for standard input)")?),
        "eval" => Subcommand::Eval(one("an EXPRESSION")?),
        _ => {
            if let Some(extra) = positional.first() {
                return Err(format!("unexpected argument `{extra}` for `transform`"));
            }
            if transform.point.is_none() {
                return Err("`transform` needs `--point X,Y,Z`".into());
            }
            Subcommand::Transform(transform)
        }
    };
    Ok(Command::Language(subcommand, options))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::{EXACTDQ, PAPER_EXAMPLE, usage};

    fn args(a: &[&str]) -> Result<Command, String> {
        parse(&EXACTDQ, a.iter().map(|s| s.to_string()))
    }

    #[test]
    fn parses_the_paper_arguments() {
        assert_eq!(args(&[]), Ok(Command::Paper(Notation::Latex)));
        assert_eq!(
            args(&["paper", "--plain"]),
            Ok(Command::Paper(Notation::Plain))
        );
        assert_eq!(
            args(&["--plain", "--latex"]),
            Ok(Command::Paper(Notation::Latex))
        );
        assert_eq!(args(&["--json"]), Ok(Command::Paper(Notation::Json)));
        assert_eq!(args(&["paper", "--tex"]), Ok(Command::Paper(Notation::Tex)));
        assert_eq!(args(&["--help"]), Ok(Command::Help));
        assert_eq!(args(&["--plain", "-h"]), Ok(Command::Help));
        assert_eq!(args(&["-V"]), Ok(Command::Version));
        let e = args(&["--frobnicate"]).unwrap_err();
        assert!(e.contains("`--frobnicate`"), "{e}");
        let e = args(&["--plain", "--bogus"]).unwrap_err();
        assert!(
            e.contains("`--bogus`") && e.contains("exactdq --help"),
            "{e}"
        );
        let e = parse(&PAPER_EXAMPLE, ["x".to_owned()]).unwrap_err();
        assert!(
            e.contains("run `cargo run --release --example paper -- --help`"),
            "{e}"
        );
        assert!(usage(&PAPER_EXAMPLE).contains("--example paper -- [paper] [--latex"));
    }

    #[test]
    fn parses_the_language_commands() {
        let Ok(Command::Language(Subcommand::Verify(f), o)) =
            args(&["verify", "a.tex", "--steps", "--format=json"])
        else {
            panic!()
        };
        assert_eq!(
            (f.as_str(), o.steps, o.format, o.check_f64),
            ("a.tex", true, Format::Json, false)
        );
        let Ok(Command::Language(Subcommand::Transform(t), _)) = args(&[
            "transform",
            "--point",
            "4,2,2",
            "--rotate",
            "1/3,2/3,2/3:pi/3",
            "--translate",
            "-3,-2,-1",
        ]) else {
            panic!()
        };
        assert_eq!(t.point.as_deref(), Some("4,2,2"));
        assert_eq!(
            t.motions,
            [
                (true, "1/3,2/3,2/3:pi/3".to_string()),
                (false, "-3,-2,-1".to_string())
            ]
        );
        assert!(args(&["verify"]).unwrap_err().contains("needs a FILE"));
        assert!(
            args(&["verify", "a", "b"])
                .unwrap_err()
                .contains("unexpected argument `b`")
        );
        assert!(
            args(&["eval", "1", "--format", "yaml"])
                .unwrap_err()
                .contains("unknown format `yaml`")
        );
        assert!(
            args(&["run", "f", "--frob"])
                .unwrap_err()
                .contains("unknown option `--frob`")
        );
        assert!(
            args(&["transform", "--rotate", "1,0,0:pi"])
                .unwrap_err()
                .contains("--point")
        );
        assert!(
            args(&["transform", "--point"])
                .unwrap_err()
                .contains("needs a value")
        );
    }
}
