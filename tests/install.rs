//! The README's install and dependency instructions are the real thing:
//! - its `cargo install` line, run into a temporary root, gives an `exactdq` that runs from
//!   `PATH` and prints what every `$ exactdq …` example of the README shows;
//! - its `[dependencies]` snippet, in a new crate, builds, and the README's "ten lines of Rust"
//!   run in that crate.
//!
//! Both build the crate again (in release, and as a dependency), in folders under `target/`.

use crate::readme::{readme, shell_examples, shown_with_cuts};
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A folder of this test's own under `target/`, emptied of nothing: builds are kept between
/// runs, so a second run is incremental.
fn scratch(name: &str) -> PathBuf {
    let dir = root().join("target").join("readme-install").join(name);
    std::fs::create_dir_all(&dir).expect("create a folder under target/");
    dir
}

fn cargo() -> Command {
    Command::new(option_env!("CARGO").unwrap_or("cargo"))
}

/// The lines of the README's code blocks of language `lang`.
fn blocks(lang: &str) -> Vec<String> {
    let text = readme();
    text.split("```")
        .skip(1)
        .step_by(2)
        .filter_map(|b| b.strip_prefix(lang).and_then(|b| b.strip_prefix('\n')))
        .map(str::to_owned)
        .collect()
}

/// Runs `command` and fails with its output when it does not succeed.
fn succeed(command: &mut Command, what: &str) {
    let out = command.output().unwrap_or_else(|e| panic!("{what}: {e}"));
    assert!(
        out.status.success(),
        "{what} failed ({}):\n{}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn cargo_install_gives_a_command_that_runs_every_readme_example() {
    // the README's own line, as a user types it
    let line = blocks("sh")
        .iter()
        .flat_map(|b| b.lines().map(str::to_owned).collect::<Vec<_>>())
        .find(|l| l.starts_with("cargo install"))
        .expect("the README shows `cargo install`");
    let words: Vec<&str> = line
        .split('#')
        .next()
        .unwrap_or("")
        .split_whitespace()
        .collect();
    assert_eq!(words, ["cargo", "install", "--path", "."], "{line}");
    let install_root = scratch("root");
    succeed(
        cargo()
            .args(&words[1..])
            .current_dir(root())
            .arg("--root")
            .arg(&install_root)
            .arg("--target-dir")
            .arg(scratch("build"))
            .args(["--force", "--quiet", "--locked"]),
        "cargo install --path .",
    );
    let bin = install_root.join("bin");
    assert!(
        bin.join("exactdq").is_file(),
        "installed into {}",
        bin.display()
    );

    // on PATH, by its name
    let path = std::env::join_paths(std::iter::once(bin.clone()).chain(std::env::split_paths(
        &std::env::var_os("PATH").unwrap_or_default(),
    )))
    .expect("a PATH");
    let out = Command::new("sh")
        .args(["-c", "exactdq --version"])
        .env("PATH", &path)
        .output()
        .expect("run sh");
    assert_eq!(
        String::from_utf8_lossy(&out.stdout).trim(),
        format!("exactdq {}", env!("CARGO_PKG_VERSION"))
    );

    // every `$ exactdq …` example, through the installed binary
    let examples = shell_examples();
    assert!(examples.len() >= 5);
    for example in &examples {
        let out = Command::new(bin.join("exactdq"))
            .args(&example.args)
            .current_dir(root())
            .stdin(std::process::Stdio::null())
            .output()
            .expect("run the installed exactdq");
        let got = format!(
            "{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        if let Err(why) = shown_with_cuts(&example.expected, &got) {
            panic!(
                "installed `exactdq {}`: {why}\n--- the README shows\n{}\n--- it prints\n{}",
                example.command,
                example.expected,
                got.trim_end()
            );
        }
    }
}

/// The README's "ten lines of Rust", as the body of a `main` (rustdoc's `# ` lines included,
/// as rustdoc compiles them).
fn ten_lines() -> String {
    let text = readme();
    let section = text
        .split("## In ten lines of Rust")
        .nth(1)
        .expect("the section");
    let code = section
        .split("```rust\n")
        .nth(1)
        .and_then(|b| b.split("```").next())
        .expect("its code");
    code.lines()
        .map(|l| match l.strip_prefix("# ") {
            Some(hidden) => hidden,
            None if l == "#" => "",
            None => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn a_crate_with_the_readme_dependency_runs_the_readme_code() {
    let snippet = blocks("toml")
        .into_iter()
        .find(|b| b.starts_with("[dependencies]"))
        .expect("the README's [dependencies] snippet");
    assert!(
        snippet.contains(r#"features = ["nalgebra"]"#),
        "the snippet names the feature: {snippet}"
    );
    let crate_dir = scratch("dependent");
    let here = root().display().to_string().replace('\\', "/");
    let manifest = format!(
        "[package]\nname = \"readme-dependent\"\nversion = \"0.0.0\"\nedition = \"2024\"\npublish = false\n\n[workspace]\n\n{}",
        snippet.replace("\"/path/to/exactdq\"", &format!("\"{here}\""))
    );
    assert!(
        manifest.contains(&here),
        "the path was rewritten: {manifest}"
    );
    std::fs::write(crate_dir.join("Cargo.toml"), manifest).expect("write Cargo.toml");
    // the same versions as this crate's own build
    std::fs::copy(root().join("Cargo.lock"), crate_dir.join("Cargo.lock")).expect("copy the lock");
    std::fs::create_dir_all(crate_dir.join("src")).expect("src/");
    let main = format!(
        "fn main() -> Result<(), exactdq::Error> {{\n{}\n}}\n",
        ten_lines()
    );
    std::fs::write(crate_dir.join("src/main.rs"), main).expect("write main.rs");
    succeed(
        cargo()
            .arg("run")
            .arg("--quiet")
            .arg("--manifest-path")
            .arg(crate_dir.join("Cargo.toml"))
            .arg("--target-dir")
            .arg(scratch("dependent-build"))
            .current_dir(&crate_dir),
        "cargo run of a crate with the README's dependency",
    );
}

#[test]
fn the_readme_code_is_found_whole() {
    let code = ten_lines();
    assert!(code.contains("fn move_the_point"), "{code}");
    assert!(
        code.trim_end().ends_with("Ok::<(), exactdq::Error>(())"),
        "{code}"
    );
    assert!(Path::new(&root().join("Cargo.lock")).is_file());
}
