//! The hostile-input suite: the bombs of issue 15, each run through the real binary as an
//! attacker would send it, each asserting the answer it must give (exit 2 with a message, or
//! the right value) within the run's time budget, with a bounded peak resident memory and
//! never a crash (a signal, a panic's exit 101, an abort's 134).
//!
//! The peak memory of the child is its `VmHWM` (the high-water mark of its resident set),
//! read from `/proc/<pid>/status` every few milliseconds while it runs; a child past the wall
//! or memory bound is killed, so a bomb cannot take the machine down with the test. The bounds
//! are generous (wall < 3 × the time budget + 5 s, peak < the memory budget + 300 MiB) so that a
//! loaded 2-core machine does not flake, and much tighter than the bombs' unbounded runs (19 s
//! to 5 min, 3–32 GB).
//!
//! The budget is set with `--time-limit 2 --max-memory 512MiB` when the binary takes those
//! flags (so the suite stays fast); otherwise the bombs run at the default budget (10 s, 1 GiB).
//!
//! Each test's doc says which part of issue 15 makes it pass ("needs: …"): a bomb whose part is
//! not merged yet is expected to fail on a branch without it.

use std::io::{Read, Write};
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// What a bomb must answer.
#[derive(Clone, Copy, Debug)]
enum Expect {
    /// Exactly this exit status.
    Exit(i32),
    /// One of these exit statuses (a value, or a limit error: both are answers).
    OneOf(&'static [i32]),
    /// Exit 0 and standard output containing this.
    Value(&'static str),
    /// Exit 0 and standard output this line, exactly.
    Exactly(&'static str),
}

/// How a run ended and what it cost.
#[derive(Debug)]
struct Outcome {
    /// The exit status, `None` when killed by a signal (also by this suite, at a bound).
    code: Option<i32>,
    wall: Duration,
    /// The peak resident memory seen, in KiB.
    peak_kib: u64,
    stdout: String,
    stderr: String,
    /// Why this suite killed the child, if it did.
    killed: Option<String>,
}

/// The budget the bombs run under, and the flags that set it (empty: the binary's defaults).
struct Budget {
    flags: Vec<String>,
    time: Duration,
    memory_mib: u64,
}

fn budget() -> &'static Budget {
    static B: OnceLock<Budget> = OnceLock::new();
    B.get_or_init(|| {
        for memory in ["512MiB", "512M", "512MB", "536870912"] {
            let flags = vec![
                "--time-limit".to_string(),
                "2".to_string(),
                "--max-memory".to_string(),
                memory.to_string(),
            ];
            let ok = Command::new(env!("CARGO_BIN_EXE_exactdq"))
                .arg("eval")
                .args(&flags)
                .arg("1")
                .output()
                .is_ok_and(|o| o.status.success());
            if ok {
                return Budget {
                    flags,
                    time: Duration::from_secs(2),
                    memory_mib: 512,
                };
            }
        }
        Budget {
            flags: Vec::new(),
            time: Duration::from_secs(10),
            memory_mib: 1024,
        }
    })
}

fn wall_bound() -> Duration {
    budget().time * 3 + Duration::from_secs(5)
}

fn memory_bound_kib() -> u64 {
    (budget().memory_mib + 300) * 1024
}

/// The worst wall time and peak memory any run of the suite saw, and how many runs.
static RUNS: AtomicUsize = AtomicUsize::new(0);
static WORST_MS: AtomicUsize = AtomicUsize::new(0);
static WORST_KIB: AtomicUsize = AtomicUsize::new(0);

use crate::support::vm_hwm as high_water_kib;

/// A fresh directory for one bomb's files.
fn scratch() -> PathBuf {
    static N: AtomicUsize = AtomicUsize::new(0);
    let dir = std::env::temp_dir().join(format!(
        "exactdq-hostile-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::Relaxed)
    ));
    std::fs::create_dir_all(&dir).expect("create a scratch directory");
    dir
}

/// Runs the binary with `command`, the budget's flags, then `args`, feeding `stdin`, polling its
/// peak memory and killing it at the bounds.
fn run(command: &str, args: &[&str], stdin: Option<&str>) -> Outcome {
    let mut child = Command::new(env!("CARGO_BIN_EXE_exactdq"))
        .arg(command)
        .args(&budget().flags)
        .args(args)
        .stdin(if stdin.is_some() {
            Stdio::piped()
        } else {
            Stdio::null()
        })
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run the exactdq binary");
    let start = Instant::now();
    let pid = child.id();
    let feeder = stdin.map(|text| {
        let mut pipe = child.stdin.take().expect("a stdin pipe");
        let text = text.to_string();
        std::thread::spawn(move || {
            let _ = pipe.write_all(text.as_bytes());
        })
    });
    let reader = |pipe: Option<Box<dyn Read + Send>>| {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            if let Some(mut p) = pipe {
                let _ = p.read_to_end(&mut bytes);
            }
            String::from_utf8_lossy(&bytes).into_owned()
        })
    };
    let out = reader(
        child
            .stdout
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
    );
    let err = reader(
        child
            .stderr
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
    );
    let (mut peak, mut killed) = (0u64, None);
    let status = loop {
        if let Some(kib) = high_water_kib(pid) {
            peak = peak.max(kib);
        }
        match child.try_wait() {
            Ok(Some(status)) => break status,
            Ok(None) => {}
            Err(e) => panic!("waiting for the child: {e}"),
        }
        let why = if start.elapsed() > wall_bound() {
            Some(format!("still running after {:?}", wall_bound()))
        } else if peak > memory_bound_kib() {
            Some(format!(
                "peak memory {peak} KiB past {} KiB",
                memory_bound_kib()
            ))
        } else {
            None
        };
        if let Some(why) = why {
            let _ = child.kill();
            killed = Some(why);
            break child.wait().expect("reap the killed child");
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let wall = start.elapsed();
    if let Some(f) = feeder {
        let _ = f.join();
    }
    let outcome = Outcome {
        code: status.code(),
        wall,
        peak_kib: peak,
        stdout: out.join().unwrap_or_default(),
        stderr: err.join().unwrap_or_default(),
        killed,
    };
    RUNS.fetch_add(1, Ordering::Relaxed);
    WORST_MS.fetch_max(
        usize::try_from(wall.as_millis()).unwrap_or(usize::MAX),
        Ordering::Relaxed,
    );
    WORST_KIB.fetch_max(
        usize::try_from(peak).unwrap_or(usize::MAX),
        Ordering::Relaxed,
    );
    outcome
}

/// Runs the bomb and checks its answer, time and memory; returns the outcome for more checks.
fn bomb(name: &str, command: &str, args: &[&str], stdin: Option<&str>, expect: Expect) -> Outcome {
    let o = run(command, args, stdin);
    let shown = |s: &str| s.chars().take(600).collect::<String>();
    let context = format!(
        "{name}: exit {:?} after {:?}, peak {} KiB{}\nstdout: {}\nstderr: {}",
        o.code,
        o.wall,
        o.peak_kib,
        o.killed
            .as_ref()
            .map(|k| format!(", killed: {k}"))
            .unwrap_or_default(),
        shown(&o.stdout),
        shown(&o.stderr)
    );
    println!(
        "{name}: exit {:?}, {:.2} s, {} MiB",
        o.code,
        o.wall.as_secs_f64(),
        o.peak_kib / 1024
    );
    assert!(o.killed.is_none(), "{context}");
    assert!(o.wall <= wall_bound(), "{context}");
    assert!(o.peak_kib <= memory_bound_kib(), "{context}");
    let code = o
        .code
        .unwrap_or_else(|| panic!("killed by a signal: {context}"));
    assert!(
        !o.stderr.contains("panicked") && !o.stderr.contains("RUST_BACKTRACE"),
        "a panic: {context}"
    );
    match expect {
        Expect::Exit(want) => assert_eq!(code, want, "{context}"),
        Expect::OneOf(want) => assert!(want.contains(&code), "{context}"),
        Expect::Value(want) => {
            assert_eq!(code, 0, "{context}");
            assert!(o.stdout.contains(want), "wanted {want:?}: {context}");
        }
        Expect::Exactly(want) => {
            assert_eq!(code, 0, "{context}");
            assert_eq!(o.stdout.trim_end(), want, "{context}");
        }
    }
    if code == 2 {
        // `eval` and `run` say why on standard error; `verify`'s report may say it in place
        assert!(
            !o.stderr.trim().is_empty() || !o.stdout.trim().is_empty(),
            "exit 2 without a message: {context}"
        );
    }
    o
}

/// Writes `contents` to a file called `name` in a fresh directory.
fn file(name: &str, contents: &str) -> PathBuf {
    let path = scratch().join(name);
    std::fs::write(&path, contents).expect("write the bomb's file");
    path
}

fn path_str(p: &std::path::Path) -> &str {
    p.to_str().expect("a UTF-8 path")
}

/// `1/2/2/…/2` with `n` divisions.
fn divisions(n: usize) -> String {
    let mut s = String::with_capacity(2 * n + 1);
    s.push('1');
    for _ in 0..n {
        s.push_str("/2");
    }
    s
}

/// needs: stack (no recursion on input size in steps, rendering, dropping). A flat chain of
/// 30,000 divisions with `--steps`, in every format and through `eval`, `run` and `verify`:
/// overflowed the stack (exit 134) before.
#[test]
fn thirty_thousand_divisions_with_steps() {
    let chain = divisions(30_000);
    for format in ["text", "latex", "json"] {
        bomb(
            &format!("30,000 divisions, eval --steps --format {format}"),
            "eval",
            &["--steps", "--format", format, &chain],
            None,
            Expect::OneOf(&[0, 2]),
        );
    }
    let program = format!("let x = {chain}\nclaim x*2^10 = {}\n", divisions(29_990));
    let path = file("divisions.dq", &program);
    for command in ["run", "verify"] {
        bomb(
            &format!("30,000 divisions, {command} --steps"),
            command,
            &["--steps", path_str(&path)],
            None,
            Expect::OneOf(&[0, 2]),
        );
    }
}

/// needs: stack and the lead's checks in the renderer. 20,000 factors with `--steps` (30 s of
/// quadratic rendering before).
#[test]
fn twenty_thousand_factors_with_steps() {
    let product = vec!["3"; 20_000].join("*");
    for format in ["text", "latex"] {
        bomb(
            &format!("20,000 factors, eval --steps --format {format}"),
            "eval",
            &["--steps", "--format", format, &product],
            None,
            Expect::OneOf(&[0, 2]),
        );
    }
}

/// needs: lead (range checks of limit arguments, hard ceilings). Limits past the machine:
/// "capacity overflow" and a 32 GB allocation before.
#[test]
fn limits_past_the_machine_are_refused() {
    bomb(
        "--max-degree i64::MAX, cos(pi/9223372036854775783)",
        "eval",
        &[
            "--max-degree",
            "9223372036854775807",
            "cos(pi/9223372036854775783)",
        ],
        None,
        Expect::Exit(2),
    );
    bomb(
        "--max-degree u64::MAX, cos(pi/1000000007)",
        "eval",
        &["--max-degree", "18446744073709551615", "cos(pi/1000000007)"],
        None,
        Expect::Exit(2),
    );
    bomb(
        "--max-bits u64::MAX, 7^(10^6)",
        "eval",
        &["--max-bits", "18446744073709551615", "(7^1000)^1000"],
        None,
        Expect::OneOf(&[0, 2]),
    );
}

/// needs: lead (refuse fields before building them). `claim cos(pi/127) = cos(pi/113)`: 19 s
/// and 4.9 GB before the degree error; the claim is false, so a quick ✗ (exit 1) is the right
/// answer too.
#[test]
fn a_claim_between_two_large_fields_is_refused_quickly() {
    let path = file("fields.dq", "claim cos(pi/127) = cos(pi/113)\n");
    bomb(
        "claim cos(pi/127) = cos(pi/113)",
        "verify",
        &[path_str(&path)],
        None,
        Expect::OneOf(&[1, 2]),
    );
}

/// needs: lead (budget checks in the field arithmetic and comparisons). A claim of 300 bytes:
/// 50 s and 8.7 GB before; a false claim may also be found false (exit 1) within the budget.
#[test]
fn a_claim_between_towers_answers_within_the_budget() {
    let path = file(
        "towers.dq",
        "claim cos(pi/9)*sqrt(2+cos(pi/14)) = cos(pi/11)*sqrt(3+cos(pi/13))\n",
    );
    bomb(
        "claim cos(pi/9)*sqrt(2+cos(pi/14)) = cos(pi/11)*sqrt(3+cos(pi/13))",
        "verify",
        &[path_str(&path)],
        None,
        Expect::OneOf(&[1, 2]),
    );
}

/// needs: lead (budget checks in the field arithmetic). 56 s and exit 0 before.
#[test]
fn a_square_root_in_a_tower_answers_within_the_budget() {
    let path = file(
        "tower-root.dq",
        "let x = cos(pi/9)*sqrt(10^40 + 7*cos(pi/14)^2)\n",
    );
    bomb(
        "let x = cos(pi/9)*sqrt(10^40 + 7*cos(pi/14)^2)",
        "run",
        &[path_str(&path)],
        None,
        Expect::OneOf(&[0, 2]),
    );
}

/// needs: lead (budget checks in the products). One dual-quaternion product, and one matrix
/// product, in a degree-128 field: minutes before.
#[test]
fn products_in_a_degree_128_field_answer_within_the_budget() {
    let program = "let a = rotation((1,0,0), 2*pi/257)\nlet b = rotation((0,1,0), 2*pi/257)\n\
                   print a*b\nprint matrix(a)*matrix(b)\n";
    let path = file("degree128.dq", program);
    bomb(
        "degree-128 dual quaternion and matrix products",
        "run",
        &[path_str(&path)],
        None,
        Expect::OneOf(&[0, 2]),
    );
}

/// needs: lead and stack (budget checks in the printer). Twelve prints of a value the size of
/// (1+√2)^800000: 48 s before.
#[test]
fn twelve_prints_of_a_huge_value_answer_within_the_budget() {
    let mut program = String::from("let a = (1+sqrt(2))^1000\nlet b = a^800\n");
    for _ in 0..12 {
        program.push_str("print b\n");
    }
    let path = file("prints.dq", &program);
    bomb(
        "twelve prints of (1+sqrt(2))^800000",
        "run",
        &[path_str(&path)],
        None,
        Expect::OneOf(&[0, 2]),
    );
}

/// needs: share (values shared, not copied). A 4 KB file that builds one big value and binds it
/// to 300 names (3.2 GB in 2.9 s before, with a 5 MB value). Here the value is (1+√2)^100000
/// times a dual quaternion (8 coefficients of 130 KB): copied per name, `verify` peaks at
/// 160 MB; shared, it must stay under 100 MiB. With `--steps` (every binding a step) the
/// budget's bounds hold.
#[test]
fn one_big_value_bound_to_300_names_stays_small() {
    let mut program = String::from(
        "let a = (1+sqrt(2))^1000\nlet b = a^100\nlet q = b*(1 + i + j + k + eps*(1 + i + j + k))\n",
    );
    for n in 0..300 {
        program.push_str(&format!("let c{n} = q\n"));
    }
    program.push_str("claim c299 = q\n");
    assert!(program.len() < 4096 + 1024, "{} bytes", program.len());
    let path = file("names.dq", &program);
    let o = bomb(
        "one big value bound to 300 names, verify",
        "verify",
        &[path_str(&path)],
        None,
        Expect::OneOf(&[0, 2]),
    );
    assert!(
        o.peak_kib < 100 * 1024,
        "300 names of one value peak at {} KiB: copied, not shared",
        o.peak_kib
    );
    bomb(
        "one big value bound to 300 names, verify --steps",
        "verify",
        &["--steps", path_str(&path)],
        None,
        Expect::OneOf(&[0, 2]),
    );
}

/// needs: stack (depth). The deepest bracket nesting the readers accept evaluates, one more
/// level is a limit error with a caret, in both readers and every format.
#[test]
fn the_deepest_accepted_nesting_runs_and_one_more_is_refused() {
    let nest = |depth: usize| format!("{}1{}", "(".repeat(depth), ")".repeat(depth));
    for format in ["text", "latex", "json"] {
        bomb(
            &format!("nesting 150, eval --steps --format {format}"),
            "eval",
            &["--steps", "--format", format, &nest(150)],
            None,
            Expect::Exit(0),
        );
    }
    // (through standard input: one argument of 200 KB is past the kernel's limit)
    bomb(
        "nesting 100,000",
        "run",
        &["-"],
        Some(&format!("print {}\n", nest(100_000))),
        Expect::Exit(2),
    );
    let latex = format!(
        "$$x = {}1{}$$\n",
        r"\left(".repeat(10_000),
        r"\right)".repeat(10_000)
    );
    let path = file("deep.tex", &latex);
    bomb(
        "LaTeX nesting 10,000",
        "verify",
        &[path_str(&path)],
        None,
        Expect::OneOf(&[1, 2]),
    );
}

/// needs: stack and lead. The longest input accepted (1 MiB of `1+1+…`), with `--steps`, and
/// one byte more, which is a limit error.
#[test]
fn the_longest_accepted_input_answers_within_the_budget() {
    let mut sum = "1+".repeat((1 << 19) - 1);
    sum.push('1');
    assert!(sum.len() < 1 << 20);
    let path = file("long.dq", &format!("print {sum}\n"));
    bomb(
        "1 MiB sum, run --steps",
        "run",
        &["--steps", path_str(&path)],
        None,
        Expect::OneOf(&[0, 2]),
    );
    let past = file("past.dq", &"1".repeat((1 << 20) + 1));
    bomb(
        "1 MiB + 1 byte",
        "run",
        &[path_str(&past)],
        None,
        Expect::Exit(2),
    );
}

/// needs: suite (this branch). The values `pow` gets wrong and the angle it refuses.
#[test]
fn pow_and_wide_angles_give_the_right_values() {
    bomb(
        "pow(q, 1/2)^2 - q at a real part < 0",
        "eval",
        &["pow(rotation((1,0,0), 3*pi/2), 1/2)^2 - rotation((1,0,0), 3*pi/2)"],
        None,
        Expect::Exactly("0"),
    );
    let o = bomb(
        "pow(-1, 1/2)",
        "eval",
        &["pow(-1, 1/2)"],
        None,
        Expect::Exit(2),
    );
    assert!(o.stderr.contains("not real"), "{}", o.stderr);
    bomb(
        "pow(q, huge exponent)",
        "eval",
        &["pow(rotation((1,0,0), pi/3), 10^30/7)"],
        None,
        Expect::OneOf(&[0, 2]),
    );
    bomb(
        "pow(q, 1/(2^62))",
        "eval",
        &["pow(rotation((1,0,0), pi/3), 1/(2^62))"],
        None,
        Expect::Exit(2),
    );
    bomb(
        "sin(10^20*pi/3)",
        "eval",
        &["sin(10^20*pi/3) - sin(4*pi/3)"],
        None,
        Expect::Exactly("0"),
    );
    bomb(
        "rotation((1,0,0), 10^20*pi/3)",
        "eval",
        &["rotation((1,0,0), 10^20*pi/3) - rotation((1,0,0), 4*pi/3)"],
        None,
        Expect::Exactly("0"),
    );
    bomb(
        "cos(pi/2^70)",
        "eval",
        &["cos(pi/2^70)"],
        None,
        Expect::Exit(2),
    );
}

/// needs: output (control characters made visible). A carriage return, an ANSI escape and a
/// LaTeX command in the file name, and an ANSI escape in a book line: nothing reaches the
/// output raw.
#[test]
fn control_characters_in_names_and_lines_are_not_echoed_raw() {
    let dir = scratch();
    let name = "a\r\\input{secrets.tex}\u{1b}[2J.tex";
    let path = dir.join(name);
    std::fs::write(&path, "$$x = 1 \u{1b}[31m + $$\n$$y = 2$$\n").expect("write");
    for format in ["text", "latex", "json"] {
        let o = bomb(
            &format!("CR and ANSI in a file name, verify --format {format}"),
            "verify",
            &["--format", format, path_str(&path)],
            None,
            Expect::OneOf(&[0, 1, 2]),
        );
        for (what, text) in [("stdout", &o.stdout), ("stderr", &o.stderr)] {
            assert!(
                !text.contains('\r') && !text.contains('\u{1b}'),
                "{format} {what} echoes a control character raw: {text:?}"
            );
        }
    }
}

/// needs: output (a BOM is not a syntax error).
#[test]
fn a_byte_order_mark_starts_a_file() {
    let path = file("bom.dq", "\u{feff}let x = 2\nprint x^10\n");
    bomb(
        "BOM",
        "run",
        &[path_str(&path)],
        None,
        Expect::Value("1024"),
    );
    bomb(
        "BOM on stdin",
        "run",
        &["-"],
        Some("\u{feff}print 3*7\n"),
        Expect::Value("21"),
    );
}

/// needs: output (`--rotate` with a degree unit). `1,0,0:60*deg` is 60°, or a caret in what the
/// user wrote, never in a program the user did not write.
#[test]
fn a_rotate_flag_with_a_degree_unit_is_read_as_written() {
    let o = bomb(
        "--rotate 1,0,0:60*deg",
        "transform",
        &["--point", "0,1,0", "--rotate", "1,0,0:60*deg"],
        None,
        Expect::OneOf(&[0, 2]),
    );
    assert!(!o.stderr.contains("(60*)"), "{}", o.stderr);
}

/// needs: output (abbreviated numbers in limit messages). A 301-digit exponent is refused
/// with its number abbreviated, not printed whole.
#[test]
fn a_limit_message_abbreviates_a_huge_number() {
    let o = bomb(
        "a 301-digit exponent",
        "eval",
        &["2^(10^300)"],
        None,
        Expect::Exit(2),
    );
    let longest = o
        .stderr
        .split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0);
    assert!(longest <= 40, "a {longest}-digit number in: {}", o.stderr);
}

/// Junk of every kind on standard input: invalid UTF-8, NULs, lone surrogates' bytes, a huge
/// number literal, an unclosed `$$`.
#[test]
fn junk_on_standard_input_is_an_input_error() {
    let huge = format!("print {}\n", "9".repeat(100_000));
    let cases: [(&str, String); 5] = [
        ("NUL bytes", "print 1\0\0\n".to_string()),
        ("an unclosed $$", "$$x = ".repeat(1000)),
        ("a 100,000-digit literal", huge),
        ("a lone backslash", "\\".to_string()),
        ("10,000 empty statements", "let x = \n".repeat(10_000)),
    ];
    for (name, text) in &cases {
        bomb(name, "run", &["-"], Some(text), Expect::OneOf(&[1, 2]));
    }
    // invalid UTF-8 in a file
    let path = scratch().join("latin1.dq");
    std::fs::write(&path, b"print 1 \xff\xfe\n").expect("write");
    bomb(
        "invalid UTF-8",
        "run",
        &[path_str(&path)],
        None,
        Expect::Exit(2),
    );
}

/// The suite's size and what it cost: printed (with `--nocapture`) after the other tests of
/// this file have run in the same process, when they ran first; a summary, never a failure.
#[test]
fn zz_the_suite_reports_its_size_and_worst_costs() {
    println!(
        "hostile suite so far: {} runs, worst {} ms, worst peak {} MiB (budget {:?}, {} MiB)",
        RUNS.load(Ordering::Relaxed),
        WORST_MS.load(Ordering::Relaxed),
        WORST_KIB.load(Ordering::Relaxed) / 1024,
        budget().time,
        budget().memory_mib
    );
}
