//! The price of tracing: the untraced path (every plain geometry function is its `*_with` twin
//! with the no-op sink `NoTrace`) against a private copy of the same functions as they were
//! before the trace layer existed (the `baseline_*` functions below, copied from the `main`
//! branch), and the traced path (a `Derivation` sink) for scale.
//!
//!     cargo bench --bench trace
//!
//! Workloads, each checked for equal results before it is timed:
//! - `q3/example-1`: the paper's Example 1 end to end on ℚ(√3): rotation, translation,
//!   composition, the sandwich α ξ α̃, the point read back;
//! - `q3/chain-100`: the benchmark chain of 100 motions (`tests/fixtures/workloads/`) built,
//!   composed and applied to its point (`transform_point`);
//! - `f64/sandwich` and `f64/transform_point`: one point moved by one motion in `f64`, where a
//!   per-call overhead would show most.
//!
//! BENCHMARKS.md has the numbers and the comparison with a build of the `main` branch.

#[path = "support/interleave.rs"]
mod interleave;
#[path = "../tests/support/workload.rs"]
mod workload;

use criterion::{Criterion, criterion_group, criterion_main};
use exactdq::geometry::{
    Angle, first_then, normalize_axis, point, point_coords, rotation, transform, transform_point,
    translation,
};
use exactdq::{DualQuaternion, Error, Field, Q3, Quaternion, Ring, Sqrt, Trig, rational};
use interleave::interleaved;
use std::hint::black_box;
use std::time::Duration;

// ------------------------------------------------------------------ baseline: the code before

fn baseline_normalized<T: Ring>(dq: DualQuaternion<T>) -> DualQuaternion<T> {
    let mut c = dq.into_coefficients();
    T::normalize_many(&mut c);
    DualQuaternion::from_coefficients(c)
}

fn baseline_translation<T: Field>(v: [T; 3]) -> DualQuaternion<T> {
    let [x, y, z] = v;
    baseline_normalized(DualQuaternion::new(
        Quaternion::one(),
        Quaternion::new(T::zero(), x.half(), y.half(), z.half()),
    ))
}

fn baseline_rotation<T: Trig + Sqrt>(u: [T; 3], angle: Angle) -> Result<DualQuaternion<T>, Error> {
    let half = angle.half()?;
    let (c, s) = T::try_cos_sin_pi(half.numer(), half.denom())?;
    let [x, y, z] = normalize_axis(u)?;
    let real = Quaternion::new(c, s.mul_ref(&x), s.mul_ref(&y), s * &z);
    Ok(baseline_normalized(DualQuaternion::from_real(real)))
}

fn baseline_compose<T: Ring>(
    first: &DualQuaternion<T>,
    then: &DualQuaternion<T>,
) -> DualQuaternion<T> {
    then * first
}

fn baseline_point<T: Ring>(p: [T; 3]) -> DualQuaternion<T> {
    let [x, y, z] = p;
    DualQuaternion::new(Quaternion::one(), Quaternion::pure(x, y, z))
}

fn baseline_transform<T: Ring>(
    alpha: &DualQuaternion<T>,
    xi: &DualQuaternion<T>,
) -> DualQuaternion<T> {
    &(alpha * xi) * &alpha.conjugate_combined()
}

fn baseline_point_coords<T: Clone>(xi: &DualQuaternion<T>) -> [T; 3] {
    xi.dual.vector()
}

fn baseline_transform_point<T: Ring>(
    alpha: &DualQuaternion<T>,
    p: [T; 3],
) -> Result<[T; 3], Error> {
    if T::is_exact() && !alpha.is_unit() {
        return Err(Error::NotUnit {
            value: format!(
                "the motion ({})",
                alpha.coefficient_refs().map(|c| c.describe()).join(", ")
            ),
        });
    }
    let m = T::mul_ref;
    let (r, d) = (&alpha.real, &alpha.dual);
    let (w, u) = (&r.w, [&r.x, &r.y, &r.z]);
    let dv = [&d.x, &d.y, &d.z];
    let cross = |a: [&T; 3], b: [&T; 3]| -> [T; 3] {
        [
            m(a[1], b[2]) - m(a[2], b[1]),
            m(a[2], b[0]) - m(a[0], b[2]),
            m(a[0], b[1]) - m(a[1], b[0]),
        ]
    };
    let s = m(w, w) - m(u[0], u[0]) - m(u[1], u[1]) - m(u[2], u[2]);
    let up = (m(u[0], &p[0]) + m(u[1], &p[1]) + m(u[2], &p[2])).double();
    let w2 = w.double();
    let up_cross = cross(u, [&p[0], &p[1], &p[2]]);
    let du_cross = cross(dv, u);
    let mut out: [T; 3] = std::array::from_fn(|i| {
        let t = m(w, dv[i]) - m(&d.w, u[i]) - &du_cross[i];
        m(&s, &p[i]) + m(&up, u[i]) + m(&w2, &up_cross[i]) + t.double()
    });
    T::normalize_many(&mut out);
    Ok(out)
}

// ------------------------------------------------------------------ the workloads, both ways

/// Example 1 with the library's (untraced) functions.
fn example_untraced<T: Trig + Sqrt>(axis: &[T; 3], shift: &[T; 3], p: &[T; 3]) -> [T; 3] {
    let a_r = rotation(axis.clone(), Angle::pi_fraction(1, 3).expect("π/3")).expect("in field");
    let a_t = translation(shift.clone());
    let alpha = first_then(&a_r, &a_t);
    point_coords(&transform(&alpha, &point(p.clone())))
}

/// Example 1 with the baseline copies.
fn example_baseline<T: Trig + Sqrt>(axis: &[T; 3], shift: &[T; 3], p: &[T; 3]) -> [T; 3] {
    let a_r =
        baseline_rotation(axis.clone(), Angle::pi_fraction(1, 3).expect("π/3")).expect("in field");
    let a_t = baseline_translation(shift.clone());
    let alpha = baseline_compose(&a_r, &a_t);
    baseline_point_coords(&baseline_transform(&alpha, &baseline_point(p.clone())))
}

/// One motion of a workload, with the library's functions or the baseline copies.
fn motion<T: Trig + Sqrt>(m: &workload::Motion, baseline: bool) -> DualQuaternion<T> {
    let lift = |v: &[exactdq::Rational; 3]| v.clone().map(|c| T::from_rational(&c));
    match m {
        workload::Motion::Rotation { angle, axis } => {
            let a = Angle::pi_fraction(angle.0, angle.1).expect("angle");
            if baseline {
                baseline_rotation(lift(axis), a).expect("rotation")
            } else {
                rotation(lift(axis), a).expect("rotation")
            }
        }
        workload::Motion::Translation(v) => {
            if baseline {
                baseline_translation(lift(v))
            } else {
                translation(lift(v))
            }
        }
    }
}

/// Builds, composes and applies a chain.
fn chain<T: Trig + Sqrt>(w: &workload::Workload, baseline: bool) -> [T; 3] {
    let mut m = DualQuaternion::identity();
    for step in &w.motions {
        let d = motion::<T>(step, baseline);
        m = if baseline {
            baseline_compose(&m, &d)
        } else {
            first_then(&m, &d)
        };
    }
    let p = workload::point::<T>(w);
    if baseline {
        baseline_transform_point(&m, p).expect("unit")
    } else {
        transform_point(&m, p).expect("unit")
    }
}

fn group<'a>(
    c: &'a mut Criterion,
    name: &str,
) -> criterion::BenchmarkGroup<'a, criterion::measurement::WallTime> {
    let mut g = c.benchmark_group(name);
    g.warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(4))
        .sample_size(60);
    g
}

fn bench_example(c: &mut Criterion) {
    let q = |n: i64, d: i64| Q3::from(rational(n, d));
    let axis = [q(1, 3), q(2, 3), q(2, 3)];
    let shift = [q(-3, 1), q(-2, 1), q(-1, 1)];
    let p = [q(4, 1), q(2, 1), q(2, 1)];
    let expected = [
        q(-1, 3),
        Q3::new(rational(1, 3), rational(1, 1)),
        Q3::new(rational(4, 3), rational(-1, 1)),
    ];
    assert_eq!(example_untraced(&axis, &shift, &p), expected);
    assert_eq!(example_baseline(&axis, &shift, &p), expected);
    interleaved(
        "q3/example-1",
        "untraced/baseline",
        200,
        || {
            black_box(example_baseline(
                black_box(&axis),
                black_box(&shift),
                black_box(&p),
            ));
        },
        || {
            black_box(example_untraced(
                black_box(&axis),
                black_box(&shift),
                black_box(&p),
            ));
        },
    );
    let mut g = group(c, "trace/q3/example-1");
    g.bench_function("baseline", |b| {
        b.iter(|| example_baseline(black_box(&axis), black_box(&shift), black_box(&p)))
    });
    g.bench_function("untraced", |b| {
        b.iter(|| example_untraced(black_box(&axis), black_box(&shift), black_box(&p)))
    });
    // BEGIN-TRACED
    g.bench_function("traced", |b| {
        b.iter(|| exactdq::paper::example_1_derivation::<Q3>().expect("derivation"))
    });
    // END-TRACED
    g.finish();
}

fn bench_chain(c: &mut Criterion) {
    let w = workload::load("chain-100").unwrap_or_else(|e| panic!("{e}"));
    let expected = workload::load_expected("chain-100").unwrap_or_else(|e| panic!("{e}"));
    assert!(chain::<Q3>(&w, false) == expected.point);
    assert!(chain::<Q3>(&w, true) == expected.point);
    interleaved(
        "q3/chain-100",
        "untraced/baseline",
        4,
        || {
            black_box(chain::<Q3>(black_box(&w), true));
        },
        || {
            black_box(chain::<Q3>(black_box(&w), false));
        },
    );
    let mut g = group(c, "trace/q3/chain-100");
    g.bench_function("baseline", |b| b.iter(|| chain::<Q3>(black_box(&w), true)));
    g.bench_function("untraced", |b| b.iter(|| chain::<Q3>(black_box(&w), false)));
    g.finish();
}

fn bench_f64(c: &mut Criterion) {
    let axis = [1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0];
    let alpha = first_then(
        &rotation(axis, Angle::pi_fraction(1, 3).expect("π/3")).expect("f64"),
        &translation([-3.0, -2.0, -1.0]),
    );
    let p = [4.0, 2.0, 2.0];
    let xi = point(p);
    assert_eq!(transform(&alpha, &xi), baseline_transform(&alpha, &xi));
    assert_eq!(
        transform_point(&alpha, p).expect("f64"),
        baseline_transform_point(&alpha, p).expect("f64")
    );
    interleaved(
        "f64/sandwich",
        "untraced/baseline",
        20_000,
        || {
            black_box(baseline_point_coords(&baseline_transform(
                black_box(&alpha),
                &baseline_point(black_box(p)),
            )));
        },
        || {
            black_box(point_coords(&transform(
                black_box(&alpha),
                &point(black_box(p)),
            )));
        },
    );
    interleaved(
        "f64/transform_point",
        "untraced/baseline",
        50_000,
        || {
            black_box(baseline_transform_point(black_box(&alpha), black_box(p)).ok());
        },
        || {
            black_box(transform_point(black_box(&alpha), black_box(p)).ok());
        },
    );
    let mut g = group(c, "trace/f64/sandwich");
    g.bench_function("baseline", |b| {
        b.iter(|| {
            baseline_point_coords(&baseline_transform(
                black_box(&alpha),
                &baseline_point(black_box(p)),
            ))
        })
    });
    g.bench_function("untraced", |b| {
        b.iter(|| point_coords(&transform(black_box(&alpha), &point(black_box(p)))))
    });
    g.finish();
    let mut g = group(c, "trace/f64/transform_point");
    g.bench_function("baseline", |b| {
        b.iter(|| baseline_transform_point(black_box(&alpha), black_box(p)))
    });
    g.bench_function("untraced", |b| {
        b.iter(|| transform_point(black_box(&alpha), black_box(p)))
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().noise_threshold(0.02);
    targets = bench_example, bench_chain, bench_f64
}
criterion_main!(benches);
