//! The command line's help, typo suggestions, completions and hyphenated expressions, through
//! the real binary: what a user who types `--help` or a typo sees.

use crate::verify::exactdq_with_input;

fn exactdq(args: &[&str]) -> (i32, String, String) {
    exactdq_with_input(args, "")
}

/// `exactdq SUB --help`, which must succeed quietly.
fn help_of(sub: &str) -> String {
    let (code, stdout, stderr) = exactdq(&[sub, "--help"]);
    assert_eq!((code, stderr.as_str()), (0, ""), "{sub} --help");
    stdout
}

/// The line after `line` in `text`.
fn line_after<'a>(text: &'a str, line: &str) -> &'a str {
    let mut lines = text.lines();
    lines
        .by_ref()
        .find(|l| l.trim() == line)
        .unwrap_or_else(|| panic!("no line {line:?} in {text}"));
    lines.next().unwrap_or_default().trim()
}

const OPTIONS: [&str; 5] = [
    "--format <text|latex|json>",
    "--steps",
    "--check-f64",
    "--max-degree <N>",
    "--max-bits <N>",
];

#[test]
fn each_language_command_has_its_own_help() {
    for (sub, usage, own) in [
        ("verify", "Usage: exactdq verify [OPTIONS] <FILE>", &[][..]),
        ("run", "Usage: exactdq run [OPTIONS] <FILE>", &[][..]),
        ("eval", "Usage: exactdq eval [OPTIONS] <EXPR>", &[][..]),
        (
            "transform",
            "Usage: exactdq transform [OPTIONS] --point <X,Y,Z>",
            &[
                "--point <X,Y,Z>",
                "--rotate <AXIS:ANGLE[@POINT]>",
                "--translate <V>",
            ][..],
        ),
    ] {
        let help = help_of(sub);
        assert!(help.contains(usage), "{help}");
        for option in OPTIONS.iter().chain(own) {
            assert!(
                help.contains(&format!("      {option}  ")),
                "{sub}: {option}: {help}"
            );
        }
        assert!(help.contains("\nExample"), "{sub}: {help}");
        // `help SUB` and `SUB -h` print the same
        let (code, same, _) = exactdq(&["help", sub]);
        assert_eq!((code, &same), (0, &help), "help {sub}");
        assert_eq!(exactdq(&[sub, "-h"]).1, help, "{sub} -h");
        // the other commands' options are not there
        if sub != "transform" {
            assert!(!help.contains("--point"), "{sub}: {help}");
        }
        assert!(!help.contains("--plain"), "{sub}: {help}");
    }
}

#[test]
fn the_examples_in_the_help_are_what_the_commands_print() {
    let eval = help_of("eval");
    let cmd = "$ exactdq eval \"rotation((1, 1, 1), 2*pi/3)\"";
    let (code, out, _) = exactdq(&["eval", "rotation((1, 1, 1), 2*pi/3)"]);
    assert_eq!((code, out.trim_end()), (0, line_after(&eval, cmd)));

    let transform = help_of("transform");
    let cmd = "$ exactdq transform --point 4,2,2 --rotate 1/3,2/3,2/3:pi/3 --translate -3,-2,-1";
    let args: Vec<&str> = cmd.split(' ').skip(2).collect();
    let (code, out, _) = exactdq(&args);
    assert_eq!((code, out.trim_end()), (0, line_after(&transform, cmd)));

    let run = help_of("run");
    let cmd = "$ echo 'let alpha = rotation((0, 0, 1), pi/2)' | exactdq run -";
    let program = cmd
        .strip_prefix("$ echo '")
        .and_then(|c| c.strip_suffix("' | exactdq run -"))
        .unwrap_or_default();
    let (code, out, _) = exactdq_with_input(&["run", "-"], &format!("{program}\n"));
    assert_eq!((code, out.trim_end()), (0, line_after(&run, cmd)));

    let verify = help_of("verify");
    let cmd = "exactdq verify examples/paper-example-1.tex --steps";
    assert!(verify.contains(&format!("\n  {cmd}\n")), "{verify}");
    let args: Vec<&str> = cmd.split(' ').skip(1).collect();
    let (code, out, err) = exactdq(&args);
    assert_eq!((code, err.as_str()), (0, ""), "{out}");
    assert!(out.contains("\n✓ examples/paper-example-1.tex:"), "{out}");
}

#[test]
fn the_top_help_lists_commands_paper_exit_status_and_functions() {
    let (code, help, stderr) = exactdq(&["help"]);
    assert_eq!((code, stderr.as_str()), (0, ""));
    assert_eq!(exactdq(&["--help"]).1, help);
    for sub in [
        "verify",
        "run",
        "eval",
        "transform",
        "paper",
        "completions",
        "help",
    ] {
        assert!(help.contains(&format!("\n  {sub} ")), "{sub}: {help}");
    }
    for flag in ["--latex", "--plain", "--json", "--tex"] {
        assert!(help.contains(&format!("\n      {flag} ")), "{flag}: {help}");
    }
    assert!(
        help.contains(
            "With no command, exactdq runs `paper`: `exactdq --plain` is `exactdq paper --plain`."
        ),
        "{help}"
    );
    assert!(help.contains("\nExit status: 0 success"), "{help}");
    let functions = help
        .split("Functions of the language: ")
        .nth(1)
        .unwrap_or_else(|| panic!("{help}"));
    let listed: Vec<&str> = functions
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter(|w| !w.is_empty())
        .collect();
    assert_eq!(listed, exactdq::language::function_names());
}

#[test]
fn a_mistyped_command_gets_the_nearest_one() {
    let (code, stdout, stderr) = exactdq(&["verfy", "x"]);
    assert_eq!((code, stdout.as_str()), (2, ""));
    assert_eq!(
        stderr,
        "error: unrecognized subcommand 'verfy'\n\n  help: did you mean `verify`?\n\n\
         Usage: exactdq [OPTIONS] [COMMAND]\n\nFor more information, try 'exactdq --help'.\n"
    );
    let (code, _, stderr) = exactdq(&["tranform", "--point", "1,2,3"]);
    assert_eq!(code, 2);
    assert!(
        stderr.contains("help: did you mean `transform`?"),
        "{stderr}"
    );
}

#[test]
fn a_mistyped_option_gets_the_nearest_one() {
    for (args, usage) in [
        (
            &["verify", "x", "--stpes"][..],
            "exactdq verify --steps <FILE>",
        ),
        (
            &["eval", "--stpes", "1 + 1"][..],
            "exactdq eval --steps <EXPR>",
        ),
    ] {
        let (code, stdout, stderr) = exactdq(args);
        assert_eq!((code, stdout.as_str()), (2, ""), "{args:?}");
        let sub = args[0];
        assert_eq!(
            stderr,
            format!(
                "error: unexpected argument '--stpes' found\n\n  help: did you mean \
                 `--steps`?\n\nUsage: {usage}\n\nFor more information, try 'exactdq {sub} --help'.\n"
            )
        );
    }
    let (code, _, stderr) = exactdq(&["run", "f", "--check-f46"]);
    assert_eq!(code, 2);
    assert!(
        stderr.contains("help: did you mean `--check-f64`?"),
        "{stderr}"
    );
}

#[test]
fn an_expression_may_start_with_a_hyphen() {
    for (args, out) in [
        (&["eval", "--", "-1"][..], "-1\n"),
        (&["eval", "-1"][..], "-1\n"),
        (&["eval", "-1 + sqrt(2)"][..], "-1 + sqrt(2)\n"),
        (
            &["eval", "-1/2", "--format", "latex"][..],
            "\\begin{align*}\n&-\\frac{1}{2}\n\\end{align*}\n",
        ),
        (&["eval", "--", "--1"][..], "1\n"),
    ] {
        let (code, stdout, stderr) = exactdq(args);
        assert_eq!(
            (code, stdout.as_str(), stderr.as_str()),
            (0, out, ""),
            "{args:?}"
        );
    }
    // one that starts with -- needs -- before it, and clap says so
    let (code, stdout, stderr) = exactdq(&["eval", "--1"]);
    assert_eq!((code, stdout.as_str()), (2, ""));
    assert!(
        stderr.starts_with(
            "error: unexpected argument '--1' found\n\n  tip: to pass '--1' as a value, use '-- --1'\n"
        ),
        "{stderr}"
    );
}

#[test]
fn completions_for_every_shell() {
    let (code, script, stderr) = exactdq(&["completions", "bash"]);
    assert_eq!((code, stderr.as_str()), (0, ""));
    assert!(script.starts_with("_exactdq() {"), "{script}");
    for word in [
        "verify",
        "run",
        "eval",
        "transform",
        "paper",
        "completions",
        "--max-degree",
        "--rotate",
    ] {
        assert!(script.contains(word), "{word}");
    }
    assert!(script.contains("complete -F _exactdq"), "{script}");
    for (shell, start) in [
        ("zsh", "#compdef exactdq"),
        ("fish", "# Print an optspec"),
        ("elvish", "\nuse builtin;"),
        (
            "powershell",
            "\nusing namespace System.Management.Automation",
        ),
    ] {
        let (code, script, _) = exactdq(&["completions", shell]);
        assert_eq!(code, 0, "{shell}");
        assert!(script.starts_with(start), "{shell}: {script}");
        assert!(script.contains("transform"), "{shell}");
    }
    let (code, stdout, stderr) = exactdq(&["completions", "tcsh"]);
    assert_eq!((code, stdout.as_str()), (2, ""));
    assert!(
        stderr.contains("invalid value 'tcsh' for '<SHELL>'")
            && stderr.contains("[possible values: bash, elvish, fish, powershell, zsh]"),
        "{stderr}"
    );
}

#[test]
fn bash_completes_commands_and_options_with_the_script() {
    // the script is loaded into a real bash and its function asked, as bash asks it on TAB:
    // `_exactdq COMMAND CURRENT PREVIOUS` with COMP_WORDS and COMP_CWORD set
    let script = format!(
        "source <('{bin}' completions bash)
         complete -p exactdq
         COMP_WORDS=(exactdq ver); COMP_CWORD=1; _exactdq exactdq ver exactdq
         echo \"commands: ${{COMPREPLY[*]}}\"
         COMP_WORDS=(exactdq transform --ro); COMP_CWORD=2; _exactdq exactdq --ro transform
         echo \"options: ${{COMPREPLY[*]}}\"
         COMP_WORDS=(exactdq eval 1 --format ''); COMP_CWORD=4; _exactdq exactdq '' --format
         echo \"formats: ${{COMPREPLY[*]}}\"",
        bin = env!("CARGO_BIN_EXE_exactdq")
    );
    let out = std::process::Command::new("bash")
        .args(["-c", &script])
        .output()
        .expect("run bash");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        stdout,
        "complete -o bashdefault -o default -o nosort -F _exactdq exactdq\n\
         commands: verify\noptions: --rotate\nformats: text latex json\n"
    );
}
