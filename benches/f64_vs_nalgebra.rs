//! `f64` dual quaternions: ours (`DualQuaternion<f64>`, `geometry::transform_point`) against
//! nalgebra's `UnitDualQuaternion<f64>` (`*`, `transform_point`), same inputs, same run.
//!
//!     cargo bench --bench f64_vs_nalgebra
//!
//! The inputs are `BATCH` fixed pseudo-random unit dual quaternions (rotation by an angle about
//! an axis, then a translation) and points, built once in nalgebra and copied coefficient by
//! coefficient into ours; one iteration runs the operation over the whole batch, so the times
//! are per `BATCH` operations (criterion also prints the per-element throughput).
//!
//! Before criterion's estimates, each operation is also compared **interleaved**
//! (`support/interleave.rs`): rounds that time a batch of nalgebra and a batch of ours back to
//! back under the same load, printing the median ratio ours / nalgebra and the ratio of the
//! fastest rounds. On a shared machine criterion's two separate measurements can differ by more
//! than the gap being measured; the interleaved ratios are the ones to quote.

#[path = "support/interleave.rs"]
mod interleave;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use exactdq::DualQuaternion;
use exactdq::geometry::transform_point;
use nalgebra::{Point3, Translation3, Unit, UnitDualQuaternion, UnitQuaternion, Vector3};
use std::hint::black_box;
use std::time::Duration;

const BATCH: usize = 256;

/// A small deterministic generator (a 64-bit LCG), giving numbers in [−1, 1).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

struct Inputs {
    theirs: Vec<UnitDualQuaternion<f64>>,
    ours: Vec<DualQuaternion<f64>>,
    points_theirs: Vec<Point3<f64>>,
    points_ours: Vec<[f64; 3]>,
}

fn ours_from(dq: &UnitDualQuaternion<f64>) -> DualQuaternion<f64> {
    let (r, d) = (&dq.as_ref().real, &dq.as_ref().dual);
    DualQuaternion::from_coefficients([r.w, r.i, r.j, r.k, d.w, d.i, d.j, d.k])
}

fn inputs() -> Inputs {
    let mut g = Lcg(0x5eed_d0a1_2024_0601);
    let mut theirs = Vec::with_capacity(BATCH);
    let mut points_theirs = Vec::with_capacity(BATCH);
    for _ in 0..BATCH {
        let axis = Unit::new_normalize(Vector3::new(g.next(), g.next(), g.next() + 0.1));
        let angle = g.next() * std::f64::consts::PI;
        let shift = Vector3::new(g.next(), g.next(), g.next()) * 10.0;
        theirs.push(UnitDualQuaternion::from_parts(
            Translation3::from(shift),
            UnitQuaternion::from_axis_angle(&axis, angle),
        ));
        points_theirs.push(Point3::new(g.next(), g.next(), g.next()) * 5.0);
    }
    let ours: Vec<_> = theirs.iter().map(ours_from).collect();
    let points_ours = points_theirs.iter().map(|p| [p.x, p.y, p.z]).collect();
    Inputs {
        theirs,
        ours,
        points_theirs,
        points_ours,
    }
}

/// Both libraries compute the same products and the same moved points (up to rounding).
fn check(inp: &Inputs) {
    for n in 0..BATCH {
        let m = (n + 1) % BATCH;
        let theirs = ours_from(&(inp.theirs[n] * inp.theirs[m]));
        let ours = &inp.ours[n] * &inp.ours[m];
        for (a, b) in ours.coefficients().iter().zip(theirs.coefficients()) {
            assert!((a - b).abs() < 1e-12, "product {n}: {a} vs {b}");
        }
        let p = inp.theirs[n].transform_point(&inp.points_theirs[n]);
        let q = transform_point(&inp.ours[n], inp.points_ours[n]).expect("f64 never refuses");
        for (a, b) in q.iter().zip([p.x, p.y, p.z]) {
            assert!((a - b).abs() < 1e-12, "point {n}: {a} vs {b}");
        }
    }
}

/// One batch of products, ours.
fn products_ours(a: &[DualQuaternion<f64>]) -> Vec<DualQuaternion<f64>> {
    (0..BATCH).map(|n| &a[n] * &a[(n + 1) % BATCH]).collect()
}

/// One batch of products, nalgebra's.
fn products_theirs(a: &[UnitDualQuaternion<f64>]) -> Vec<UnitDualQuaternion<f64>> {
    (0..BATCH).map(|n| a[n] * a[(n + 1) % BATCH]).collect()
}

/// One batch of moved points, ours.
fn points_ours(m: &[DualQuaternion<f64>], p: &[[f64; 3]]) -> Vec<[f64; 3]> {
    (0..BATCH)
        .map(|n| transform_point(&m[n], p[n]).expect("f64 never refuses"))
        .collect()
}

/// One batch of moved points, nalgebra's.
fn points_theirs(m: &[UnitDualQuaternion<f64>], p: &[Point3<f64>]) -> Vec<Point3<f64>> {
    (0..BATCH).map(|n| m[n].transform_point(&p[n])).collect()
}

fn bench(c: &mut Criterion) {
    let inp = inputs();
    check(&inp);

    interleave::interleaved(
        "f64/product",
        "exactdq/nalgebra",
        2000,
        || {
            black_box(products_theirs(black_box(&inp.theirs)));
        },
        || {
            black_box(products_ours(black_box(&inp.ours)));
        },
    );
    interleave::interleaved(
        "f64/transform_point",
        "exactdq/nalgebra",
        2000,
        || {
            black_box(points_theirs(
                black_box(&inp.theirs),
                black_box(&inp.points_theirs),
            ));
        },
        || {
            black_box(points_ours(
                black_box(&inp.ours),
                black_box(&inp.points_ours),
            ));
        },
    );

    let mut g = c.benchmark_group("f64/product");
    g.throughput(Throughput::Elements(BATCH as u64))
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    g.bench_function("exactdq", |b| {
        b.iter(|| products_ours(black_box(&inp.ours)))
    });
    g.bench_function("nalgebra", |b| {
        b.iter(|| products_theirs(black_box(&inp.theirs)))
    });
    g.finish();

    let mut g = c.benchmark_group("f64/transform_point");
    g.throughput(Throughput::Elements(BATCH as u64))
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    g.bench_function("exactdq", |b| {
        b.iter(|| points_ours(black_box(&inp.ours), black_box(&inp.points_ours)))
    });
    g.bench_function("nalgebra", |b| {
        b.iter(|| points_theirs(black_box(&inp.theirs), black_box(&inp.points_theirs)))
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().noise_threshold(0.05);
    targets = bench
}
criterion_main!(benches);
