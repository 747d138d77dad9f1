//! Benchmarks of the general exact scalar [`Real`]:
//!
//!     cargo bench --bench real
//!
//! - `real/chain-{100,1000}`: the benchmark ℚ(√3) motion chains
//!   (`tests/fixtures/workloads/chain-*.json`) on `Real` and on the dedicated `Q3` **in the same
//!   run**, stage by stage (`build`, `compose`, `apply`, `build+compose+apply`, as in
//!   `benches/exact.rs`). The target is `Real` at most 1.5× `Q3`.
//! - `real/mixed-100`: rotations by π/2, π/3, π/4 about (1, 1, 0), (1, 1, 1), (1, 2, 2), taken in
//!   turn 100 times, composed and applied to the point (1, 2, 3). The values live in
//!   ℚ(√2, √3)(√(2 + √2)); the degree and the coefficient sizes reached are printed.
//!
//! Every `Real` result is checked against the `Q3` one (chains) or against an independent f64
//! run (mixed chain) before it is timed.

#[path = "../tests/support/workload.rs"]
mod workload;

use criterion::{Criterion, criterion_group, criterion_main};
use exactdq::geometry::{Angle, rotation, transform_point};
use exactdq::scalar::{Real, Term};
use exactdq::{DualQuaternion, Q3, Ring, ToF64, rational};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::One;
use std::hint::black_box;
use std::time::Duration;

/// `a + b√3` as a `Real`.
fn q3_as_real(x: &Q3) -> Real {
    Real::from_rational(&x.rational_part()) + Real::from_rational(&x.surd_part()) * Real::sqrt_of(3)
}

/// The size of a value: the largest bit length among the numerators and the common
/// denominator of its reduced terms.
fn real_bits(x: &Real) -> u64 {
    let terms: Vec<Term> = x.terms();
    let den = terms
        .iter()
        .fold(BigInt::one(), |d, t| d.lcm(t.coefficient.denom()));
    terms
        .iter()
        .map(|t| (t.coefficient.numer() * (&den / t.coefficient.denom())).bits())
        .max()
        .unwrap_or(0)
        .max(den.bits())
}

fn bench_chain(c: &mut Criterion, name: &str) {
    let w = workload::load(name).unwrap_or_else(|e| panic!("{e}"));
    let expected = workload::load_expected(name).unwrap_or_else(|e| panic!("{e}"));
    let dq3 = workload::build::<Q3>(&w).unwrap_or_else(|e| panic!("{e}"));
    let dqr = workload::build::<Real>(&w).unwrap_or_else(|e| panic!("{e}"));
    let p3 = workload::point::<Q3>(&w);
    let pr = workload::point::<Real>(&w);
    let m3 = workload::compose_all(&dq3);
    let mr = workload::compose_all(&dqr);
    let moved3 = transform_point(&m3, p3.clone()).expect("a unit motion");
    let movedr = transform_point(&mr, pr.clone()).expect("a unit motion");
    assert!(
        m3.coefficients() == expected.composite,
        "{name}: Q3 composite"
    );
    assert!(moved3 == expected.point, "{name}: Q3 point");
    let want: Vec<Real> = expected.composite.iter().map(q3_as_real).collect();
    assert!(mr.coefficients().to_vec() == want, "{name}: Real composite");
    let want: Vec<Real> = expected.point.iter().map(q3_as_real).collect();
    assert!(movedr.to_vec() == want, "{name}: Real point");
    eprintln!(
        "{name}: Real degree {}, bits composite {}, point {}",
        movedr.iter().map(Real::degree).max().unwrap_or(1),
        mr.coefficients().iter().map(real_bits).max().unwrap_or(0),
        movedr.iter().map(real_bits).max().unwrap_or(0),
    );

    let mut g = c.benchmark_group(format!("real/{name}"));
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    if name == "chain-1000" {
        g.sample_size(10).measurement_time(Duration::from_secs(4));
    }
    g.bench_function("compose/Q3", |b| {
        b.iter(|| workload::compose_all(black_box(&dq3)))
    });
    g.bench_function("compose/Real", |b| {
        b.iter(|| workload::compose_all(black_box(&dqr)))
    });
    g.bench_function("apply/Q3", |b| {
        b.iter(|| transform_point(black_box(&m3), black_box(p3.clone())))
    });
    g.bench_function("apply/Real", |b| {
        b.iter(|| transform_point(black_box(&mr), black_box(pr.clone())))
    });
    g.bench_function("build/Q3", |b| {
        b.iter(|| workload::build::<Q3>(black_box(&w)).expect("builds"))
    });
    g.bench_function("build/Real", |b| {
        b.iter(|| workload::build::<Real>(black_box(&w)).expect("builds"))
    });
    g.bench_function("build+compose+apply/Q3", |b| {
        b.iter(|| workload::run::<Q3>(black_box(&w)).expect("runs"))
    });
    g.bench_function("build+compose+apply/Real", |b| {
        b.iter(|| workload::run::<Real>(black_box(&w)).expect("runs"))
    });
    g.finish();
}

fn bench_chains(c: &mut Criterion) {
    for name in ["chain-100", "chain-1000"] {
        bench_chain(c, name);
    }
}

/// The three rotations of the mixed chain: (angle as pπ/q, axis).
const MIXED: [((i64, i64), [i64; 3]); 3] = [
    ((1, 2), [1, 1, 0]),
    ((1, 3), [1, 1, 1]),
    ((1, 4), [1, 2, 2]),
];

/// The mixed chain over `T`: `n` rotations taken in turn from [`MIXED`], composed (later ones
/// on the left) and applied to (1, 2, 3).
fn mixed_chain<T: exactdq::Trig + exactdq::Sqrt>(n: usize) -> (DualQuaternion<T>, [T; 3]) {
    let rots: Vec<DualQuaternion<T>> = MIXED
        .iter()
        .map(|&((p, q), u)| {
            let a = Angle::pi_fraction(p, q).expect("a valid angle");
            rotation(u.map(|x| T::from_rational(&rational(x, 1))), a).expect("a rotation")
        })
        .collect();
    let mut m = DualQuaternion::identity();
    for i in 0..n {
        m = &rots[i % 3] * &m;
    }
    let p = [1, 2, 3].map(|x| T::from_rational(&rational(x, 1)));
    let moved = transform_point(&m, p).expect("a unit motion");
    (m, moved)
}

fn bench_mixed(c: &mut Criterion) {
    let (m, moved) = mixed_chain::<Real>(100);
    let (mf, movedf) = mixed_chain::<f64>(100);
    for (x, f) in m.coefficients().iter().zip(mf.coefficients()) {
        assert!(
            (x.to_f64() - f).abs() < 1e-9,
            "mixed chain: {} vs {f}",
            x.to_f64()
        );
    }
    for (x, f) in moved.iter().zip(movedf) {
        assert!(
            (x.to_f64() - f).abs() < 1e-9,
            "mixed chain point: {} vs {f}",
            x.to_f64()
        );
    }
    let degree = m
        .coefficients()
        .iter()
        .chain(moved.iter())
        .map(Real::degree)
        .max()
        .unwrap_or(1);
    eprintln!(
        "mixed-100: field {} (degree {degree}); bits composite {}, point {}; point ≈ ({}, {}, {})",
        moved[0].field_description(),
        m.coefficients().iter().map(real_bits).max().unwrap_or(0),
        moved.iter().map(real_bits).max().unwrap_or(0),
        moved[0].to_f64(),
        moved[1].to_f64(),
        moved[2].to_f64(),
    );
    let mut g = c.benchmark_group("real/mixed-100");
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    g.bench_function("build+compose+apply", |b| {
        b.iter(|| mixed_chain::<Real>(black_box(100)))
    });
    g.bench_function("build+compose+apply/f64", |b| {
        b.iter(|| mixed_chain::<f64>(black_box(100)))
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().noise_threshold(0.05);
    targets = bench_chains, bench_mixed
}
criterion_main!(benches);
