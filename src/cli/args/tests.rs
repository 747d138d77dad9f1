//! The grammar's tests: what each command line parses to, and the usage errors.

use super::*;
use crate::cli::{EXACTDQ, PAPER_EXAMPLE};

const LATEX: PaperOutput = PaperOutput::Format(Format::Latex);
const PLAIN: PaperOutput = PaperOutput::Format(Format::Text);
const JSON: PaperOutput = PaperOutput::Format(Format::Json);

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
fn the_grammar_names_the_program() {
    let mut cmd = command(&EXACTDQ);
    let help = cmd.render_help().to_string();
    assert!(
        help.contains("Usage: exactdq [OPTIONS] [COMMAND]"),
        "{help}"
    );
    assert!(help.contains("  verify "), "{help}");
    let mut paper = command(&PAPER_EXAMPLE);
    assert!(
        paper
            .render_usage()
            .to_string()
            .contains("cargo run --release --example paper --")
    );
}

#[test]
fn parse_reads_a_command_or_says_why_not() {
    assert_eq!(parse(&EXACTDQ, ["--plain"]).unwrap(), Command::Paper(PLAIN));
    let Command::Language(Subcommand::Eval(expr), options) =
        parse(&EXACTDQ, ["eval", "-1", "--steps"]).unwrap()
    else {
        panic!("eval is a language command")
    };
    assert_eq!((expr.as_str(), options.steps), ("-1", true));

    let typo = parse(&EXACTDQ, ["verfy", "f.tex"]).unwrap_err();
    assert_eq!(typo.exit_code(), 2);
    assert!(
        typo.to_string()
            .contains("similar subcommand exists: 'verify'"),
        "{typo}"
    );

    let help = parse(&EXACTDQ, ["verify", "--help"]).unwrap_err();
    assert_eq!((help.kind(), help.exit_code()), (ErrorKind::DisplayHelp, 0));
}

#[test]
fn the_grammar_is_consistent() {
    command(&EXACTDQ).debug_assert();
    command(&PAPER_EXAMPLE).debug_assert();
}

#[test]
fn parses_the_paper_arguments() {
    let paper = |a: &[&str]| args(a).map_err(|e| e.to_string());
    assert_eq!(paper(&[]), Ok(Command::Paper(LATEX)));
    assert_eq!(paper(&["paper"]), Ok(Command::Paper(LATEX)));
    assert_eq!(paper(&["paper", "--plain"]), Ok(Command::Paper(PLAIN)));
    assert_eq!(paper(&["--plain", "--latex"]), Ok(Command::Paper(LATEX)));
    assert_eq!(paper(&["--latex", "--plain"]), Ok(Command::Paper(PLAIN)));
    assert_eq!(paper(&["--json"]), Ok(Command::Paper(JSON)));
    assert_eq!(
        paper(&["paper", "--tex"]),
        Ok(Command::Paper(PaperOutput::Document))
    );
    assert_eq!(paper(&["--plain", "paper"]), Ok(Command::Paper(PLAIN)));
    assert_eq!(
        paper(&["--plain", "paper", "--json"]),
        Ok(Command::Paper(JSON))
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
        e.contains("invalid value '0' for '--max-degree <N>': expected a positive whole number"),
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
