//! Values are shared, not copied, when they are bound: a program that builds one large value and
//! binds it to 300 names takes about the memory of the value, not 300 copies of it (issue 15,
//! item 4). Measured through the binary: the child's peak resident set (`VmHWM` in
//! `/proc/<pid>/status`, read while it runs) with 1 and with 300 names.

use std::io::Read;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// One value of a few hundred kilobytes (degree 8, coefficients of about 23,000 digits), bound
/// to `n` names.
fn copies(n: usize) -> String {
    let mut s = String::from(
        "let a = (1+sqrt(2))^1000\nlet b = a^60\n\
         let q = b*rotation((1,2,3),pi/3)*translation((1,2,3))\n",
    );
    for i in 0..n {
        s.push_str(&format!("let c{i} = q\n"));
    }
    s
}

use crate::support::vm_hwm;

/// Runs `exactdq ARGS FILE` on `program`: its exit status, standard output, wall time and peak
/// resident set in KiB (`None` where `/proc` cannot be read).
fn measure(args: &[&str], program: &str, tag: &str) -> (i32, String, Duration, Option<u64>) {
    let path = std::env::temp_dir().join(format!(
        "exactdq-shared-values-{}-{tag}.txt",
        std::process::id()
    ));
    std::fs::write(&path, program).expect("write the program");
    let start = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_exactdq"))
        .args(args)
        .arg(&path)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start exactdq");
    let pid = child.id();
    let mut stdout = child.stdout.take().expect("a pipe");
    let reader = std::thread::spawn(move || {
        let mut text = String::new();
        let _ = stdout.read_to_string(&mut text);
        text
    });
    let mut peak: Option<u64> = None;
    let status = loop {
        if let Some(kb) = vm_hwm(pid) {
            peak = Some(peak.map_or(kb, |p| p.max(kb)));
        }
        if let Some(status) = child.try_wait().expect("wait for exactdq") {
            break status;
        }
        std::thread::sleep(Duration::from_millis(1));
    };
    let elapsed = start.elapsed();
    let text = reader.join().unwrap_or_default();
    let _ = std::fs::remove_file(&path);
    (status.code().unwrap_or(-1), text, elapsed, peak)
}

#[test]
fn three_hundred_names_for_one_value_take_the_memory_of_one() {
    let (c1, _, _, one) = measure(&["verify"], &copies(1), "1");
    let (c300, out, time, many) = measure(&["verify"], &copies(300), "300");
    assert_eq!((c1, c300), (0, 0), "{out}");
    let (Some(one), Some(many)) = (one, many) else {
        eprintln!("no /proc/<pid>/status here: peak memory not measured");
        return;
    };
    // a copy per name (and one more per entry) was 300 × 2 × ~0.3 MB ≈ 180 MB more
    let grown = many.saturating_sub(one);
    assert!(
        grown < 24 * 1024,
        "300 names for one value grew the peak by {grown} KiB (1 name: {one} KiB, 300: {many} \
         KiB) in {time:?}"
    );
}

#[test]
fn a_value_bound_to_many_names_is_printed_once_and_written_for_each() {
    // small enough that the 300 lines are quick to write in a debug build
    let program = format!(
        "let q = rotation((1,2,3),pi/3)*translation((1,2,3))*(1+sqrt(2))^50\n{}",
        (0..300)
            .map(|i| format!("let c{i} = q\n"))
            .collect::<String>()
    );
    let (code, out, _, _) = measure(&["run"], &program, "run");
    assert_eq!(code, 0, "{out}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 301);
    let q = lines[0].strip_prefix("q = ").expect("q's line");
    for (i, line) in lines[1..].iter().enumerate() {
        assert_eq!(
            line.strip_prefix(&format!("c{i} = ")),
            Some(q),
            "line {}",
            i + 2
        );
    }
}
