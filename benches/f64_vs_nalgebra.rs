//! `f64` dual quaternions: ours (`DualQuaternion<f64>`, `geometry::transform_point`) against
//! nalgebra's `UnitDualQuaternion<f64>` (`*`, `transform_point`), same inputs, same run.
//!
//!     cargo bench --bench f64_vs_nalgebra
//!
//! The inputs are `BATCH` fixed pseudo-random unit dual quaternions (rotation by an angle about
//! an axis, then a translation) and points, built once in nalgebra and copied coefficient by
//! coefficient into ours; one iteration runs the operation over the whole batch, so the times
//! are per `BATCH` operations (criterion also prints the per-element throughput).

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

fn bench(c: &mut Criterion) {
    let inp = inputs();
    check(&inp);

    let mut g = c.benchmark_group("f64/product");
    g.throughput(Throughput::Elements(BATCH as u64))
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    g.bench_function("exactdq", |b| {
        b.iter(|| {
            let a = black_box(&inp.ours);
            let mut out = Vec::with_capacity(BATCH);
            for n in 0..BATCH {
                out.push(&a[n] * &a[(n + 1) % BATCH]);
            }
            out
        })
    });
    g.bench_function("nalgebra", |b| {
        b.iter(|| {
            let a = black_box(&inp.theirs);
            let mut out = Vec::with_capacity(BATCH);
            for n in 0..BATCH {
                out.push(a[n] * a[(n + 1) % BATCH]);
            }
            out
        })
    });
    g.finish();

    let mut g = c.benchmark_group("f64/transform_point");
    g.throughput(Throughput::Elements(BATCH as u64))
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    g.bench_function("exactdq", |b| {
        b.iter(|| {
            let (m, p) = (black_box(&inp.ours), black_box(&inp.points_ours));
            let mut out = Vec::with_capacity(BATCH);
            for n in 0..BATCH {
                out.push(transform_point(&m[n], p[n]).expect("f64 never refuses"));
            }
            out
        })
    });
    g.bench_function("nalgebra", |b| {
        b.iter(|| {
            let (m, p) = (black_box(&inp.theirs), black_box(&inp.points_theirs));
            let mut out = Vec::with_capacity(BATCH);
            for n in 0..BATCH {
                out.push(m[n].transform_point(&p[n]));
            }
            out
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().noise_threshold(0.05);
    targets = bench
}
criterion_main!(benches);
