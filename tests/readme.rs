//! The README's command examples are the real thing: every `$ exactdq …` line in its code
//! blocks is run (through the real binary) and must print exactly the lines that follow it, and
//! the JSON example is what `run --format json` prints for the file shown above it.

use crate::verify::exactdq_with_input;

pub(crate) fn readme() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("read README.md")
}

/// Splits a shell line into words, honouring double quotes.
fn words(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    for c in line.chars() {
        match c {
            '"' => quoted = !quoted,
            ' ' if !quoted => {
                if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
            }
            c => cur.push(c),
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// One `$ exactdq …` example of the README: the command line after `exactdq`, its words, and
/// the lines the README shows after it.
pub(crate) struct ShellExample {
    pub(crate) command: String,
    pub(crate) args: Vec<String>,
    pub(crate) expected: String,
}

/// Every `$ exactdq …` line in the README's code blocks, with the output shown under it (up to
/// the next `$ ` line or the end of the block).
pub(crate) fn shell_examples() -> Vec<ShellExample> {
    let text = readme();
    let mut out = Vec::new();
    for block in text.split("```").skip(1).step_by(2) {
        let lines: Vec<&str> = block.lines().skip(1).collect();
        let mut i = 0;
        while i < lines.len() {
            let Some(cmd) = lines[i].strip_prefix("$ exactdq ") else {
                i += 1;
                continue;
            };
            let expected: Vec<&str> = lines[i + 1..]
                .iter()
                .take_while(|l| !l.starts_with("$ "))
                .copied()
                .collect();
            out.push(ShellExample {
                command: cmd.to_owned(),
                args: words(cmd),
                expected: expected.join("\n").trim_end().to_owned(),
            });
            i += 1 + expected.len();
        }
    }
    out
}

#[test]
fn every_shell_example_prints_what_the_readme_shows() {
    let examples = shell_examples();
    for example in &examples {
        let args: Vec<&str> = example.args.iter().map(String::as_str).collect();
        let (_, stdout, stderr) = exactdq_with_input(&args, "");
        let got = format!("{stdout}{stderr}");
        assert_eq!(
            got.trim_end(),
            example.expected,
            "`exactdq {}`",
            example.command
        );
    }
    assert!(
        examples.len() >= 5,
        "only {} examples found",
        examples.len()
    );
}

#[test]
fn the_json_example_is_what_run_prints() {
    let text = readme();
    let after = text
        .split("machine contract. For the file\n\n```text\n")
        .nth(1)
        .expect("the JSON example");
    let program = after.split("```").next().unwrap();
    let json = after
        .split("```json\n")
        .nth(1)
        .unwrap()
        .split("```")
        .next()
        .unwrap();
    let (code, stdout, stderr) = exactdq_with_input(&["run", "-", "--format", "json"], program);
    assert_eq!((code, stderr.as_str()), (0, ""));
    assert_eq!(stdout, json);
}
