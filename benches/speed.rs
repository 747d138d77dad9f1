//! Issue 17's benchmarks, in one binary so that their ratios come from one run:
//!
//!     cargo bench --bench speed
//!
//! - `speed/product/{Q3,Real}`: **one** exact dual-quaternion product of the paper's size,
//!   Example 1's α_t · α_r (translation by (−3, −2, −1) times the rotation by π/3 about
//!   (1/3, 2/3, 2/3)).
//! - `speed/chain-{10,100,1000}/compose/{Q3,Real}`: M = D[n−1] ⋯ D[0] in the library, from the
//!   motions already built; `load+build+compose+apply/Q3` from the JSON file to the moved point.
//! - `speed/chain-{10,100,1000}/exactdq-run`: the same chain through the CLI as a whole process:
//!   `exactdq run chain-N.dq --format json` on a script generated from the workload (one `let`
//!   per motion, the composite, the moved point), started, waited for and its output checked.
//!
//! Every result is checked against `tests/fixtures/workloads/*.expected.json` with `==` before
//! it is timed; the CLI's moved point by a `claim` that it equals the expected one.
//!
//! **Instruction counts.** `speed --instructions WHAT N` runs the workload `WHAT` `N` times and
//! exits, doing nothing else, for `valgrind --tool=callgrind`: the count for one run is
//! `(Ir(N) − Ir(0)) / N`, which does not depend on the machine's load. `WHAT` is one of
//! `product-q3`, `product-real`, `chain-{10,100,1000}-q3`, `chain-{10,100,1000}-real` (compose
//! only), `run-chain-{10,100,1000}-{q3,real}` (load+build+compose+apply from the file).
//! `benches/instructions.sh` runs them all.

#[path = "../tests/support/workload.rs"]
mod workload;

use criterion::{Criterion, criterion_group};
use exactdq::geometry::{Angle, rotation, translation};
use exactdq::scalar::Real;
use exactdq::{DualQuaternion, Q3, Rational, Ring, Sqrt, Trig, rational};
use std::hint::black_box;
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::Duration;

/// Example 1's two motions over `T`: (α_t, α_r).
fn example_motions<T: Trig + Sqrt>() -> (DualQuaternion<T>, DualQuaternion<T>) {
    let q = |n: i64, d: i64| T::from_rational(&rational(n, d));
    let a_r = rotation(
        [q(1, 3), q(2, 3), q(2, 3)],
        Angle::pi_fraction(1, 3).expect("π/3"),
    )
    .expect("in the field");
    let a_t = translation([q(-3, 1), q(-2, 1), q(-1, 1)]);
    (a_t, a_r)
}

/// `a + b√3` as a `Real`.
fn q3_as_real(x: &Q3) -> Real {
    Real::from_rational(&x.rational_part()) + Real::from_rational(&x.surd_part()) * Real::sqrt_of(3)
}

fn bench_product(c: &mut Criterion) {
    let expected = workload::load_expected("example").unwrap_or_else(|e| panic!("{e}"));
    let (t3, r3) = example_motions::<Q3>();
    let (tr, rr) = example_motions::<Real>();
    assert!(
        (&t3 * &r3).coefficients() == expected.composite,
        "Q3 product"
    );
    let want: Vec<Real> = expected.composite.iter().map(q3_as_real).collect();
    assert!((&tr * &rr).coefficients().to_vec() == want, "Real product");
    let mut g = c.benchmark_group("speed/product");
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    g.bench_function("Q3", |b| b.iter(|| black_box(&t3) * black_box(&r3)));
    g.bench_function("Real", |b| b.iter(|| black_box(&tr) * black_box(&rr)));
    g.finish();
}

/// A rational as the language writes it: `3`, `-1/3`.
fn text(r: &Rational) -> String {
    r.to_string()
}

/// The workload as an `exactdq run` script: one `let` per motion, the composite (later motions
/// on the left, as [`workload::compose_all`]), and the moved point.
fn script(w: &workload::Workload) -> String {
    let mut s = String::new();
    for (i, m) in w.motions.iter().enumerate() {
        s.push_str(&format!("let d{i} = {}\n", motion_text(m)));
    }
    s.push_str(&format!("print {}\n", product_and_point(w)));
    s
}

/// The workload as one `exactdq run` statement: `print transform(D999 * … * D0, (x, y, z))` with
/// every motion written out in place (no `let`, so the JSON output has one entry).
fn expression_script(w: &workload::Workload) -> String {
    let factors: Vec<String> = w.motions.iter().rev().map(motion_text).collect();
    let p = &w.point;
    format!(
        "print transform({}, ({}, {}, {}))\n",
        factors.join(" * "),
        text(&p[0]),
        text(&p[1]),
        text(&p[2])
    )
}

/// One motion as the language writes it.
fn motion_text(m: &workload::Motion) -> String {
    let vec3 = |v: &[Rational; 3]| format!("({}, {}, {})", text(&v[0]), text(&v[1]), text(&v[2]));
    match m {
        workload::Motion::Rotation { angle, axis } => {
            format!("rotation({}, {}*pi/{})", vec3(axis), angle.0, angle.1)
        }
        workload::Motion::Translation(v) => format!("translation({})", vec3(v)),
    }
}

/// `transform(d999 * … * d0, (x, y, z))`: the composite (later motions on the left, as
/// [`workload::compose_all`]) applied to the workload's point.
fn product_and_point(w: &workload::Workload) -> String {
    let factors: Vec<String> = (0..w.motions.len())
        .rev()
        .map(|i| format!("d{i}"))
        .collect();
    let p = &w.point;
    format!(
        "transform({}, ({}, {}, {}))",
        factors.join(" * "),
        text(&p[0]),
        text(&p[1]),
        text(&p[2])
    )
}

/// `text` written to `<name><tag>.dq` under the bench's scratch folder.
fn script_file(w: &workload::Workload, tag: &str, text: &str) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("{}{tag}.dq", w.name));
    std::fs::write(&path, text).expect("write the chain script");
    path
}

fn run(cmd: &mut Command) -> String {
    let out = cmd
        .stderr(Stdio::inherit())
        .output()
        .expect("run the process");
    assert!(out.status.success(), "{cmd:?} failed");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn bench_chain(c: &mut Criterion, name: &str) {
    let w = workload::load(name).unwrap_or_else(|e| panic!("{e}"));
    let expected = workload::load_expected(name).unwrap_or_else(|e| panic!("{e}"));
    let dq3 = workload::build::<Q3>(&w).unwrap_or_else(|e| panic!("{e}"));
    let dqr = workload::build::<Real>(&w).unwrap_or_else(|e| panic!("{e}"));
    let m3 = workload::compose_all(&dq3);
    let mr = workload::compose_all(&dqr);
    assert!(m3.coefficients() == expected.composite, "{name}: Q3");
    let want: Vec<Real> = expected.composite.iter().map(q3_as_real).collect();
    assert!(mr.coefficients().to_vec() == want, "{name}: Real");
    let (_, p3) = workload::run::<Q3>(&w).expect("runs");
    assert!(p3 == expected.point, "{name}: Q3 point");

    // the CLI: the same script with a claim that its point is the expected one
    let exactdq = env!("CARGO_BIN_EXE_exactdq");
    let file = script_file(&w, "", &script(&w));
    let expr_file = script_file(&w, "-expression", &expression_script(&w));
    let want = expected
        .point
        .iter()
        .map(|x| format!("({}) + ({})*sqrt(3)", x.rational_part(), x.surd_part()))
        .collect::<Vec<_>>()
        .join(", ");
    let claim = format!("claim {} = ({want})\n", product_and_point(&w));
    let check = script_file(&w, "-check", &(script(&w) + &claim));
    let out = run(Command::new(exactdq).arg("run").arg(&check));
    assert!(
        out.contains("1 claim: 1 holds"),
        "{name}: the CLI's claim:\n{out}"
    );
    // the expression prints the same point as the script with `let`s
    let last = |o: String| o.lines().last().unwrap_or("").to_string();
    assert_eq!(
        last(run(Command::new(exactdq).arg("run").arg(&expr_file))),
        last(run(Command::new(exactdq).arg("run").arg(&file))),
        "{name}: expression and script"
    );
    let expr_json = [
        "run",
        expr_file.to_str().expect("a UTF-8 path"),
        "--format",
        "json",
    ];
    let json = [
        "run",
        file.to_str().expect("a UTF-8 path"),
        "--format",
        "json",
    ];
    assert!(run(Command::new(exactdq).args(json)).contains("\"values\""));

    let mut g = c.benchmark_group(format!("speed/{name}"));
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    if name == "chain-1000" {
        g.sample_size(20).measurement_time(Duration::from_secs(4));
    }
    g.bench_function("compose/Q3", |b| {
        b.iter(|| workload::compose_all(black_box(&dq3)))
    });
    g.bench_function("compose/Real", |b| {
        b.iter(|| workload::compose_all(black_box(&dqr)))
    });
    g.bench_function("load+build+compose+apply/Q3", |b| {
        b.iter(|| {
            let w = workload::load(black_box(name)).expect("loads");
            workload::run::<Q3>(&w).expect("runs")
        })
    });
    g.bench_function("load+build+compose+apply/Real", |b| {
        b.iter(|| {
            let w = workload::load(black_box(name)).expect("loads");
            workload::run::<Real>(&w).expect("runs")
        })
    });
    g.bench_function("exactdq-run", |b| {
        b.iter(|| run(Command::new(exactdq).args(json)))
    });
    g.bench_function("exactdq-run-expression", |b| {
        b.iter(|| run(Command::new(exactdq).args(expr_json)))
    });
    g.finish();
}

fn bench_chains(c: &mut Criterion) {
    for name in ["chain-10", "chain-100", "chain-1000"] {
        bench_chain(c, name);
    }
}

/// `--instructions WHAT N`: runs `WHAT` `N` times, for callgrind (see the module's docs).
fn instructions(what: &str, n: usize) {
    if let Some(rest) = what.strip_prefix("product-") {
        match rest {
            "q3" => {
                let (t, r) = example_motions::<Q3>();
                for _ in 0..n {
                    black_box(black_box(&t) * black_box(&r));
                }
            }
            "real" => {
                let (t, r) = example_motions::<Real>();
                for _ in 0..n {
                    black_box(black_box(&t) * black_box(&r));
                }
            }
            _ => panic!("unknown product {what}"),
        }
        return;
    }
    if let Some(rest) = what.strip_prefix("run-") {
        // load+build+compose+apply from the file
        let (name, scalar) = rest
            .rsplit_once('-')
            .expect("run-chain-N-q3 or run-chain-N-real");
        for _ in 0..n {
            let w = workload::load(name).unwrap_or_else(|e| panic!("{e}"));
            match scalar {
                "q3" => drop(black_box(workload::run::<Q3>(&w))),
                "real" => drop(black_box(workload::run::<Real>(&w))),
                _ => panic!("unknown scalar in {what}"),
            }
        }
        return;
    }
    let (name, scalar) = what.rsplit_once('-').expect("chain-N-q3 or chain-N-real");
    let w = workload::load(name).unwrap_or_else(|e| panic!("{e}"));
    match scalar {
        "q3" => {
            let dqs = workload::build::<Q3>(&w).unwrap_or_else(|e| panic!("{e}"));
            for _ in 0..n {
                black_box(workload::compose_all(black_box(&dqs)));
            }
        }
        "real" => {
            let dqs = workload::build::<Real>(&w).unwrap_or_else(|e| panic!("{e}"));
            for _ in 0..n {
                black_box(workload::compose_all(black_box(&dqs)));
            }
        }
        _ => panic!("unknown scalar in {what}"),
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().noise_threshold(0.05);
    targets = bench_product, bench_chains
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--instructions") {
        let what = args.get(i + 1).expect("--instructions WHAT N");
        let n = args
            .get(i + 2)
            .and_then(|n| n.parse().ok())
            .expect("--instructions WHAT N");
        instructions(what, n);
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
