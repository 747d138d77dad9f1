//! Exact benchmarks on ℚ(√3): the paper's Example 1 end to end, and the benchmark motion chains
//! (`tests/fixtures/workloads/chain-{10,100,1000}.json`) composed and applied.
//!
//!     cargo bench --bench exact
//!
//! For each chain:
//! - `compose`: M = D[n−1] ⋯ D[0] from the motions already built as dual quaternions;
//! - `apply`: the point moved by M ξ M̃ (`transform_point`, which also checks that M is a unit);
//! - `build+compose+apply`: from the parsed workload (rationals) to the moved point;
//! - `load+build+compose+apply`: from the file on disk (read, parse, build, compose, move the
//!   point), like the Python peers' `total`.
//!
//! Every result is checked against `*.expected.json` (exact `==`) before it is timed.

#[path = "../tests/support/workload.rs"]
mod workload;

use criterion::{Criterion, criterion_group, criterion_main};
use exactdq::geometry::{Angle, first_then, rotation, transform_point, translation};
use exactdq::{DualQuaternion, Q3, rational};
use std::hint::black_box;
use std::time::Duration;

/// The paper's Example 1: rotate by π/3 about (1/3, 2/3, 2/3), then translate by (−3, −2, −1);
/// the point (4, 2, 2) goes to (−1/3, 1/3 + √3, 4/3 − √3).
fn example_1(axis: &[Q3; 3], shift: &[Q3; 3], p: &[Q3; 3]) -> (DualQuaternion<Q3>, [Q3; 3]) {
    let a_r = rotation(axis.clone(), Angle::pi_fraction(1, 3).expect("π/3")).expect("in ℚ(√3)");
    let a_t = translation(shift.clone());
    let alpha = first_then(&a_r, &a_t);
    let moved = transform_point(&alpha, p.clone()).expect("a unit motion");
    (alpha, moved)
}

fn bench_example(c: &mut Criterion) {
    let q = |n: i64, d: i64| Q3::from(rational(n, d));
    let axis = [q(1, 3), q(2, 3), q(2, 3)];
    let shift = [q(-3, 1), q(-2, 1), q(-1, 1)];
    let p = [q(4, 1), q(2, 1), q(2, 1)];
    let (alpha, moved) = example_1(&axis, &shift, &p);
    let expected = workload::load_expected("example").unwrap_or_else(|e| panic!("{e}"));
    assert!(alpha.coefficients() == expected.composite && moved == expected.point);

    let mut g = c.benchmark_group("exact/example-1");
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    g.bench_function("end-to-end", |b| {
        b.iter(|| example_1(black_box(&axis), black_box(&shift), black_box(&p)))
    });
    g.finish();
}

fn bench_chain(c: &mut Criterion, name: &str) {
    let w = workload::load(name).unwrap_or_else(|e| panic!("{e}"));
    let expected = workload::load_expected(name).unwrap_or_else(|e| panic!("{e}"));
    let dqs = workload::build::<Q3>(&w).unwrap_or_else(|e| panic!("{e}"));
    let point = workload::point::<Q3>(&w);
    let m = workload::compose_all(&dqs);
    let moved = transform_point(&m, point.clone()).expect("a unit motion");
    assert!(m.coefficients() == expected.composite, "{name}: composite");
    assert!(moved == expected.point, "{name}: point");
    let bits = |v: &[Q3]| v.iter().map(Q3::bits).max().unwrap_or(0);
    eprintln!(
        "{name}: bits reached (largest of numerators and common denominator): composite {}, point {}",
        bits(&m.coefficients()),
        bits(&moved)
    );

    let mut g = c.benchmark_group(format!("exact/{name}"));
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    if name == "chain-1000" {
        g.sample_size(10).measurement_time(Duration::from_secs(4));
    }
    g.bench_function("compose", |b| {
        b.iter(|| workload::compose_all(black_box(&dqs)))
    });
    g.bench_function("apply", |b| {
        b.iter(|| transform_point(black_box(&m), black_box(point.clone())))
    });
    g.bench_function("build+compose+apply", |b| {
        b.iter(|| workload::run::<Q3>(black_box(&w)).expect("runs"))
    });
    g.bench_function("load+build+compose+apply", |b| {
        b.iter(|| {
            let w = workload::load(black_box(name)).expect("loads");
            workload::run::<Q3>(&w).expect("runs")
        })
    });
    g.finish();
}

fn bench_chains(c: &mut Criterion) {
    for name in ["chain-10", "chain-100", "chain-1000"] {
        bench_chain(c, name);
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().noise_threshold(0.05);
    targets = bench_example, bench_chains
}
criterion_main!(benches);
