//! The README's command examples are the real thing: every `$ exactdq …` line in its code
//! blocks is run (through the real binary) and must print exactly the lines that follow it —
//! except where a line `…` alone marks lines the README cuts ([`shown_with_cuts`]) — and the
//! JSON example is what `run --format json` prints for the file shown above it.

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
        if let Err(why) = shown_with_cuts(&example.expected, &got) {
            panic!(
                "`exactdq {}`: {why}\n--- the README shows\n{}\n--- it prints\n{}",
                example.command,
                example.expected,
                got.trim_end()
            );
        }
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

/// Checks a README output block against the real output: the block's lines are the real lines,
/// in order and consecutive, except where a line `…` stands alone — it stands for one or more
/// lines the README cut (at the start, between two shown lines, or at the end). A block with no
/// `…` is the whole output.
pub(crate) fn shown_with_cuts(shown: &str, real: &str) -> Result<(), String> {
    let real: Vec<&str> = real.trim_end().lines().collect();
    let shown: Vec<&str> = shown.trim_end().lines().collect();
    // segments of consecutive shown lines, and whether a cut comes before each
    let mut segments: Vec<(bool, Vec<&str>)> = vec![(false, Vec::new())];
    for line in &shown {
        if *line == "…" {
            segments.push((true, Vec::new()));
        } else if let Some(last) = segments.last_mut() {
            last.1.push(line);
        }
    }
    let cut_at_end = segments.last().is_some_and(|(_, s)| s.is_empty()) && segments.len() > 1;
    let mut at = 0;
    for (cut_before, lines) in &segments {
        if lines.is_empty() {
            continue;
        }
        let found = (at..=real.len().saturating_sub(lines.len()))
            .find(|&i| real[i..i + lines.len()] == lines[..])
            .ok_or_else(|| {
                format!(
                    "the README shows lines the output does not have here (from line {}):\n{}",
                    at + 1,
                    lines.join("\n")
                )
            })?;
        if found > at && !cut_before {
            return Err(format!(
                "the README leaves out {} line(s) before `{}` without marking the cut with …",
                found - at,
                lines[0]
            ));
        }
        if found == at && *cut_before && at > 0 {
            return Err(format!(
                "a … marks a cut before `{}` where nothing is cut",
                lines[0]
            ));
        }
        at = found + lines.len();
    }
    if at < real.len() && !cut_at_end {
        return Err(format!(
            "the README leaves out the last {} line(s) without a … (from `{}`)",
            real.len() - at,
            real[at]
        ));
    }
    Ok(())
}

#[test]
fn output_cuts_must_be_marked() {
    let real = "a\nb\nc\nd";
    assert_eq!(shown_with_cuts("a\nb\nc\nd", real), Ok(()));
    assert_eq!(shown_with_cuts("a\n…\nd", real), Ok(()));
    assert_eq!(shown_with_cuts("…\nc\nd", real), Ok(()));
    assert_eq!(shown_with_cuts("a\nb\n…", real), Ok(()));
    assert!(
        shown_with_cuts("a\nd", real).is_err(),
        "a silent cut in the middle"
    );
    assert!(
        shown_with_cuts("c\nd", real).is_err(),
        "a silent cut at the start"
    );
    assert!(
        shown_with_cuts("a\nb", real).is_err(),
        "a silent cut at the end"
    );
    assert!(
        shown_with_cuts("a\nx\nd", real).is_err(),
        "a line that is not there"
    );
    assert!(shown_with_cuts("b\na", real).is_err(), "out of order");
}
