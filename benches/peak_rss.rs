//! Peak resident memory (and wall time) of whole `exactdq` processes: the paper's example, the
//! README's commands, and a program that binds one large value to many names.
//!
//! ```text
//! cargo bench --bench peak_rss
//! ```
//!
//! Each workload runs the release binary once per sample (3 samples; the table shows the
//! median time and the largest peak); a run still going after 60 s is stopped and shown with
//! exit `-1`. `EXACTDQ_BIN=/path/to/exactdq` measures another build of the binary (an older
//! commit, for a before/after table). The peak is the child's `VmHWM` (its resident set's
//! high-water mark), read from `/proc/<pid>/status` every millisecond while it runs: the last
//! reading before the process exits, so growth in its final millisecond is not seen (the
//! largest allocations of these workloads are held until the report is printed). Where
//! `/proc` cannot be read (not Linux), the peak is shown as `-`.
//!
//! The `copies` workloads are `let a = (1+sqrt(2))^1000`, `let b = a^K`,
//! `let q = b*rotation((1,2,3),pi/3)*translation((1,2,3))` and then `let cI = q` for `I` below
//! `N`: one value (degree 8; with `K = 700` coefficients of 268,000 digits, about 2 MB) bound to
//! `N` names — the issue's reproducer. `verify` evaluates it and prints no values, so its peak is
//! the values held; `run` prints every value (`K = 70`, since printing one such value takes a
//! minute with `K = 700`), so its peak also holds the report's text, which is `N` times the
//! value's. Shared values keep `verify`'s `N = 300` peak within a few megabytes of `N = 1`'s; a
//! copy per name (and per entry) added `2N` times the value.

use std::io::Read;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The copies program: one large value, bound to `n` names (`k`: the exponent of `b`).
fn copies(k: u32, n: usize) -> String {
    let mut s = format!(
        "let a = (1+sqrt(2))^1000\nlet b = a^{k}\n\
         let q = b*rotation((1,2,3),pi/3)*translation((1,2,3))\n"
    );
    for i in 0..n {
        s.push_str(&format!("let c{i} = q\n"));
    }
    s
}

/// The high-water mark of the process `pid`'s resident set, in KiB, from `/proc`.
fn vm_hwm(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Runs `args` once: wall time, peak RSS in KiB (when `/proc` has it), exit status, bytes of
/// standard output.
fn measure(exe: &str, args: &[String]) -> (Duration, Option<u64>, i32, usize) {
    const PATIENCE: Duration = Duration::from_secs(60);
    let start = Instant::now();
    let mut child = Command::new(exe)
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("start exactdq");
    let pid = child.id();
    // drain standard output on a thread of its own, so a large report cannot block the child
    let mut stdout = child.stdout.take().expect("a pipe");
    let reader = std::thread::spawn(move || {
        let mut sink = Vec::new();
        let _ = stdout.read_to_end(&mut sink);
        sink.len()
    });
    let mut peak = None;
    let status = loop {
        if let Some(kb) = vm_hwm(pid) {
            peak = Some(peak.map_or(kb, |p: u64| p.max(kb)));
        }
        if let Some(status) = child.try_wait().expect("wait for exactdq") {
            break status;
        }
        if start.elapsed() > PATIENCE {
            // the child this bench started, by its handle
            let _ = child.kill();
            break child.wait().expect("wait for exactdq");
        }
        std::thread::sleep(Duration::from_millis(1));
    };
    let elapsed = start.elapsed();
    let bytes = reader.join().unwrap_or(0);
    (elapsed, peak, status.code().unwrap_or(-1), bytes)
}

fn main() {
    // `cargo bench` passes `--bench`; `cargo test --benches` passes nothing and runs a debug
    // binary: then one sample of the quick workloads, to see that the bench works
    let quick = !std::env::args().any(|a| a == "--bench");
    let exe = std::env::var("EXACTDQ_BIN").unwrap_or_else(|_| env!("CARGO_BIN_EXE_exactdq").into());
    let exe = exe.as_str();
    let root = env!("CARGO_MANIFEST_DIR");
    let example = format!("{root}/examples/paper-example-1.tex");
    let dir = std::env::temp_dir().join(format!("exactdq-peak-rss-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    let file = |name: &str, text: String| {
        let path = dir.join(name);
        std::fs::write(&path, text).expect("write a workload");
        path.to_string_lossy().into_owned()
    };
    let copies_1 = file("copies-1.txt", copies(700, 1));
    let copies_300 = file("copies-300.txt", copies(700, 300));
    let small_1 = file("copies-small-1.txt", copies(70, 1));
    let small_300 = file("copies-small-300.txt", copies(70, 300));
    let s = |v: &[&str]| v.iter().map(|x| (*x).to_owned()).collect::<Vec<_>>();
    let workloads: Vec<(&str, Vec<String>)> = vec![
        ("verify-example-1", s(&["verify", &example])),
        (
            "verify-example-1-steps",
            s(&["verify", &example, "--steps"]),
        ),
        (
            "verify-example-1-json-steps-f64",
            s(&[
                "verify",
                &example,
                "--steps",
                "--check-f64",
                "--format",
                "json",
            ]),
        ),
        (
            "readme-transform",
            s(&[
                "transform",
                "--point",
                "4,2,2",
                "--rotate",
                "1/3,2/3,2/3:pi/3",
                "--translate",
                "-3,-2,-1",
            ]),
        ),
        (
            "readme-eval-rotation",
            s(&["eval", "rotation((1, 1, 1), 2*pi/3)"]),
        ),
        (
            "readme-eval-cos",
            s(&["eval", "cos(pi/7)*cos(pi/9)*cos(pi/11)"]),
        ),
        ("verify copies K=700 N=1", s(&["verify", &copies_1])),
        ("verify copies K=700 N=300", s(&["verify", &copies_300])),
        (
            "verify copies K=70 N=300 --steps",
            s(&["verify", &small_300, "--steps"]),
        ),
        ("run copies K=70 N=1", s(&["run", &small_1])),
        ("run copies K=70 N=300", s(&["run", &small_300])),
    ];
    let samples = if quick { 1 } else { 3 };
    println!(
        "{:<36} {:>10} {:>14} {:>6} {:>12}",
        "workload", "time", "peak RSS", "exit", "stdout"
    );
    for (name, args) in &workloads {
        if quick && (name.contains("K=") || name.contains("steps")) {
            continue;
        }
        let mut times = Vec::new();
        let mut peak: Option<u64> = None;
        let mut code = 0;
        let mut bytes = 0;
        for _ in 0..samples {
            let (t, p, c, b) = measure(exe, args);
            times.push(t);
            peak = match (peak, p) {
                (Some(a), Some(b)) => Some(a.max(b)),
                (a, b) => a.or(b),
            };
            code = c;
            bytes = b;
        }
        times.sort();
        let median = times[times.len() / 2];
        let peak = peak.map_or_else(
            || "-".to_owned(),
            |kb| format!("{:.1} MiB", kb as f64 / 1024.0),
        );
        println!(
            "{name:<36} {:>8.3} s {peak:>14} {code:>6} {bytes:>12}",
            median.as_secs_f64()
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
