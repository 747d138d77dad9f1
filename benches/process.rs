//! Whole-process time of `exactdq transform` on the paper's example (start, parse, exact
//! arithmetic in ℚ(√3), print, exit), against the same job as a SymPy script, in one run.
//!
//! ```text
//! cargo bench --bench process
//! PEER_PYTHON=/path/to/python cargo bench --bench process   # the Python that has SymPy
//! ```
//!
//! `exactdq verify examples/paper-example-1.tex` (the main job without `--steps`) is timed the
//! same way. The peer is `benches/peers/paper_transform.py` (SymPy `Quaternion` with exact `sqrt`
//! expressions, the usual way); `python -c pass` is timed too, as the floor any Python tool
//! pays. A peer whose Python lacks SymPy is skipped with a message.

use std::process::{Command, Stdio};
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};

const ARGS: [&str; 7] = [
    "transform",
    "--point",
    "4,2,2",
    "--rotate",
    "1/3,2/3,2/3:pi/3",
    "--translate",
    "-3,-2,-1",
];

const IMAGE: &str = "(-1/3, 1/3 + sqrt(3), 4/3 - sqrt(3))\n";

fn run(cmd: &mut Command) -> String {
    let out = cmd
        .stderr(Stdio::inherit())
        .output()
        .expect("run the process");
    assert!(out.status.success(), "{cmd:?} failed");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn bench(c: &mut Criterion) {
    let exactdq = env!("CARGO_BIN_EXE_exactdq");
    assert_eq!(run(Command::new(exactdq).args(ARGS)), IMAGE);
    let mut g = c.benchmark_group("process");
    g.sample_size(50).measurement_time(Duration::from_secs(5));
    g.bench_function("exactdq-transform", |b| {
        b.iter(|| run(Command::new(exactdq).args(ARGS)));
    });
    // the main job: read the paper's Example 1, evaluate and check its 18 claims
    let example = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/paper-example-1.tex");
    g.bench_function("exactdq-verify-example-1", |b| {
        b.iter(|| run(Command::new(exactdq).args(["verify", example])));
    });
    // the interpreter itself, not a launcher script in front of it (pyenv's shims cost ~100 ms)
    let launcher = std::env::var("PEER_PYTHON").unwrap_or_else(|_| "python3".into());
    let python = Command::new(&launcher)
        .args(["-c", "import sys; print(sys.executable)"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .filter(|p| !p.is_empty())
        .unwrap_or(launcher);
    let script = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/benches/peers/paper_transform.py"
    );
    let has_sympy = Command::new(&python)
        .args(["-c", "import sympy"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    g.bench_function("python-bare", |b| {
        b.iter(|| run(Command::new(&python).args(["-c", "pass"])));
    });
    if has_sympy {
        assert_eq!(run(Command::new(&python).arg(script)), IMAGE);
        g.bench_function("sympy-transform", |b| {
            b.iter(|| run(Command::new(&python).arg(script)));
        });
    } else {
        eprintln!(
            "process/sympy-transform skipped: `{python} -c 'import sympy'` failed (set PEER_PYTHON)"
        );
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
