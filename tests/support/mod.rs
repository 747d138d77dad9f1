//! Proptest strategies shared by the property tests: small exact scalars (ℚ, ℚ(√2), ℚ(√3)),
//! quaternions, dual numbers and dual quaternions over them, and rigid motions described as
//! data ([`Motion`]) that build the *same* unit dual quaternion exactly (`T = Q3`) and in `f64`
//! through one generic code path.
//!
//! Every rotation is built exactly, without approximating:
//! - a half-angle with rational cosine and sine, from the rational parametrisation of the unit
//!   circle, t ↦ ((1 − t²)/(1 + t²), 2t/(1 + t²));
//! - a rotation by kπ/3, whose half-angle cosine and sine lie in ℚ(√3);
//! - axes that are rational unit vectors, from the inverse stereographic projection
//!   (a, b) ↦ (2a, 2b, 1 − a² − b²)/(1 + a² + b²), or integer vectors whose length is an
//!   integer or an integer multiple of √3 (normalised exactly by the library).

use exactdq::geometry::{
    Angle, Vector3, first_then, rotation, rotation_about, rotation_cos_sin_half, translation,
};
use exactdq::{
    Dual, DualQuaternion, Field, Q3, Quadratic, Quaternion, Rational, Sqrt, Trig, rational,
};
use proptest::prelude::*;
use proptest::test_runner::Config;

/// The number of cases per property: enough to find a broken law, small enough that the whole
/// suite runs in seconds in a debug build.
pub const CASES: u32 = 64;

/// The proptest configuration every property uses.
pub fn config() -> Config {
    Config::with_cases(CASES)
}

// ---------------------------------------------------------------- scalars

/// A rational `n/d` with `|n| ≤ 50` and `1 ≤ d ≤ 20`.
pub fn small_rational() -> impl Strategy<Value = Rational> {
    (-50i64..=50, 1i64..=20).prop_map(|(n, d)| rational(n, d))
}

/// A non-zero rational `n/d` with `1 ≤ |n| ≤ 50` and `1 ≤ d ≤ 20`.
pub fn nonzero_rational() -> impl Strategy<Value = Rational> {
    (1i64..=50, 1i64..=20, any::<bool>())
        .prop_map(|(n, d, negative)| rational(if negative { -n } else { n }, d))
}

/// A small rational, with zero, one and minus one given extra weight.
pub fn rational_scalar() -> impl Strategy<Value = Rational> {
    prop_oneof![
        8 => small_rational(),
        1 => Just(rational(0, 1)),
        1 => Just(rational(1, 1)),
        1 => Just(rational(-1, 1)),
    ]
}

/// `a + b√D` with `a`, `b` small rationals.
fn plain_quadratic<const D: i64>() -> impl Strategy<Value = Quadratic<D>> {
    (small_rational(), small_rational()).prop_map(|(a, b)| Quadratic::new(a, b))
}

/// `x^n` by repeated multiplication (the lazy, unreduced representation the library produces).
fn power<const D: i64>(x: &Quadratic<D>, n: u32) -> Quadratic<D> {
    (0..n).fold(Quadratic::from(1), |acc, _| acc * x)
}

/// `±(m/k)·(u − v√D)^n` for the unit `u + v√D` (`u² − D v² = ±1`): a tiny number whose
/// coefficients are large and nearly cancel, the hard case for exact signs and for the
/// correctly rounded conversion to `f64`.
fn near_zero_quadratic<const D: i64>(unit: (i64, i64)) -> impl Strategy<Value = Quadratic<D>> {
    (1u32..=40, 1i64..=20, 1i64..=20, any::<bool>()).prop_map(move |(n, m, k, negative)| {
        let small = Quadratic::<D>::new(rational(unit.0, 1), rational(-unit.1, 1));
        let x = power(&small, n) * Quadratic::from(rational(m, k));
        if negative { -x } else { x }
    })
}

/// An element of ℚ(√3): mostly `a + b√3` with small rational `a`, `b`, sometimes a rational,
/// zero, or a tiny number with large cancelling coefficients ([`near_zero_q3`]).
pub fn q3() -> impl Strategy<Value = Q3> {
    prop_oneof![
        8 => plain_quadratic::<3>(),
        1 => small_rational().prop_map(Q3::from),
        1 => Just(Q3::from(0)),
        1 => near_zero_q3(),
    ]
}

/// `±(m/k)(2 − √3)^n`, `1 ≤ n ≤ 40`: as small as about 10⁻²³, with coefficients near 2⁷⁶.
pub fn near_zero_q3() -> impl Strategy<Value = Q3> {
    near_zero_quadratic::<3>((2, 1))
}

/// Primes above 100: factors that the library's cheap small-prime cancellation cannot remove.
const LARGE_PRIMES: [i64; 12] = [101, 103, 107, 109, 113, 127, 131, 137, 139, 149, 151, 157];

/// A product of three primes from [`LARGE_PRIMES`] (below 4·10⁶).
fn large_integer() -> impl Strategy<Value = i64> {
    [
        prop::sample::select(&LARGE_PRIMES[..]),
        prop::sample::select(&LARGE_PRIMES[..]),
        prop::sample::select(&LARGE_PRIMES[..]),
    ]
    .prop_map(|[p, q, r]| p * q * r)
}

/// `(a + b√3)·(P/Q)` with `P`, `Q` products of primes above 100: products of a few dual
/// quaternions over these have denominators beyond 128 bits, where the library keeps values
/// only partly reduced, so equal values may be stored differently.
pub fn q3_large() -> impl Strategy<Value = Q3> {
    (plain_quadratic::<3>(), large_integer(), large_integer())
        .prop_map(|(x, p, q)| x * Q3::from(rational(p, q)))
}

/// An element of ℚ(√2), built like [`q3`].
pub fn q2() -> impl Strategy<Value = Quadratic<2>> {
    prop_oneof![
        8 => plain_quadratic::<2>(),
        1 => small_rational().prop_map(Quadratic::from),
        1 => Just(Quadratic::from(0)),
        1 => near_zero_q2(),
    ]
}

/// `±(m/k)(1 − √2)^n`, `1 ≤ n ≤ 40`.
pub fn near_zero_q2() -> impl Strategy<Value = Quadratic<2>> {
    near_zero_quadratic::<2>((1, 1))
}

// ---------------------------------------------------------------- algebra

/// A quaternion whose four coefficients come from `s()`.
pub fn quaternion_of<S: Strategy>(s: fn() -> S) -> impl Strategy<Value = Quaternion<S::Value>> {
    (s(), s(), s(), s()).prop_map(|(w, x, y, z)| Quaternion::new(w, x, y, z))
}

/// A dual number whose two parts come from `s()`.
pub fn dual_of<S: Strategy>(s: fn() -> S) -> impl Strategy<Value = Dual<S::Value>> {
    (s(), s()).prop_map(|(a, b)| Dual::new(a, b))
}

/// A dual quaternion whose eight coefficients come from `s()`.
pub fn dual_quaternion_of<S: Strategy>(
    s: fn() -> S,
) -> impl Strategy<Value = DualQuaternion<S::Value>> {
    (quaternion_of(s), quaternion_of(s)).prop_map(|(r, d)| DualQuaternion::new(r, d))
}

/// A quaternion over ℚ(√3).
pub fn quaternion_q3() -> impl Strategy<Value = Quaternion<Q3>> {
    quaternion_of(q3)
}

/// A quaternion over ℚ(√2).
pub fn quaternion_q2() -> impl Strategy<Value = Quaternion<Quadratic<2>>> {
    quaternion_of(q2)
}

/// A dual number over ℚ(√3).
pub fn dual_q3() -> impl Strategy<Value = Dual<Q3>> {
    dual_of(q3)
}

/// A dual quaternion over ℚ(√3) (in general not a unit).
pub fn dual_quaternion_q3() -> impl Strategy<Value = DualQuaternion<Q3>> {
    dual_quaternion_of(q3)
}

/// A dual quaternion over ℚ(√3) with large denominators ([`q3_large`]).
pub fn dual_quaternion_q3_large() -> impl Strategy<Value = DualQuaternion<Q3>> {
    dual_quaternion_of(q3_large)
}

/// A point of ℚ(√3)³.
pub fn point_q3() -> impl Strategy<Value = Vector3<Q3>> {
    [q3(), q3(), q3()]
}

/// A point of ℚ³.
pub fn point_rational() -> impl Strategy<Value = Vector3<Rational>> {
    [small_rational(), small_rational(), small_rational()]
}

// ---------------------------------------------------------------- rigid motions

/// A rotation axis, described exactly.
#[derive(Clone, Debug)]
pub enum Axis {
    /// The rational unit vector (2a, 2b, 1 − a² − b²)/(1 + a² + b²), computed in the target
    /// scalar type.
    Stereographic(Rational, Rational),
    /// A non-zero integer vector whose length is an integer or an integer times √3, handed to
    /// the library un-normalised (it normalises exactly in ℚ(√3)).
    Integer([i64; 3]),
}

impl Axis {
    /// The axis as a vector of `T` (a unit vector for [`Axis::Stereographic`], possibly not for
    /// [`Axis::Integer`]).
    pub fn vector<T: Field>(&self) -> exactdq::Result<Vector3<T>> {
        match self {
            Axis::Stereographic(a, b) => {
                let (a, b) = (T::from_rational(a), T::from_rational(b));
                let (a2, b2) = (a.clone() * &a, b.clone() * &b);
                let den = T::one() + &a2 + &b2;
                Ok([
                    a.double().try_div(&den)?,
                    b.double().try_div(&den)?,
                    (T::one() - &a2 - &b2).try_div(&den)?,
                ])
            }
            Axis::Integer(v) => Ok(v.map(T::from_i64)),
        }
    }
}

/// The non-zero integer vectors in [−3, 3]³ whose squared length is n² or 3n²: their length
/// (n or n√3) lies in ℚ(√3), so the library normalises them exactly.
fn integer_axes() -> Vec<[i64; 3]> {
    let is_square = |n: i64| (0..=n).any(|k| k * k == n);
    let mut axes = Vec::new();
    for x in -3i64..=3 {
        for y in -3i64..=3 {
            for z in -3i64..=3 {
                let n = x * x + y * y + z * z;
                if n != 0 && (is_square(n) || (n % 3 == 0 && is_square(n / 3))) {
                    axes.push([x, y, z]);
                }
            }
        }
    }
    axes
}

/// A rotation axis: a rational unit vector or an integer vector with length in ℚ(√3).
pub fn axis() -> impl Strategy<Value = Axis> {
    prop_oneof![
        (small_rational(), small_rational()).prop_map(|(a, b)| Axis::Stereographic(a, b)),
        prop::sample::select(integer_axes()).prop_map(Axis::Integer),
    ]
}

/// One rotation, described exactly.
#[derive(Clone, Debug)]
pub enum RotationSpec {
    /// Half-angle cosine (1 − t²)/(1 + t²) and sine 2t/(1 + t²), about `axis` through the origin
    /// ([`rotation_cos_sin_half`]).
    HalfAngleTangent {
        /// The rational parameter t = tan(φ/4).
        t: Rational,
        /// The axis.
        axis: Axis,
    },
    /// The rotation by kπ/3 about `axis` through the origin ([`rotation`]).
    PiThirds {
        /// The multiple k of π/3.
        k: i64,
        /// The axis.
        axis: Axis,
    },
    /// The rotation by kπ/3 about the line through `through` parallel to `axis`
    /// ([`rotation_about`]).
    PiThirdsAbout {
        /// The multiple k of π/3.
        k: i64,
        /// The axis direction.
        axis: Axis,
        /// A point on the axis.
        through: Vector3<Rational>,
    },
}

impl RotationSpec {
    /// The rotation as a unit dual quaternion over `T`.
    pub fn build<T: Trig + Sqrt>(&self) -> exactdq::Result<DualQuaternion<T>> {
        match self {
            RotationSpec::HalfAngleTangent { t, axis } => {
                let t = T::from_rational(t);
                let t2 = t.clone() * &t;
                let den = T::one() + &t2;
                let c = (T::one() - &t2).try_div(&den)?;
                let s = t.double().try_div(&den)?;
                rotation_cos_sin_half(axis.vector()?, c, s)
            }
            RotationSpec::PiThirds { k, axis } => {
                rotation(axis.vector()?, Angle::pi_fraction(*k, 3)?)
            }
            RotationSpec::PiThirdsAbout { k, axis, through } => rotation_about(
                axis.vector()?,
                Angle::pi_fraction(*k, 3)?,
                through.each_ref().map(T::from_rational),
            ),
        }
    }
}

/// A rotation with rational half-angle cosine and sine, or by kπ/3 (−6 ≤ k ≤ 6), about an axis
/// through the origin or through a rational point.
pub fn rotation_spec() -> impl Strategy<Value = RotationSpec> {
    prop_oneof![
        (small_rational(), axis()).prop_map(|(t, axis)| RotationSpec::HalfAngleTangent { t, axis }),
        (-6i64..=6, axis()).prop_map(|(k, axis)| RotationSpec::PiThirds { k, axis }),
        (-6i64..=6, axis(), point_rational())
            .prop_map(|(k, axis, through)| { RotationSpec::PiThirdsAbout { k, axis, through } }),
    ]
}

/// A rigid motion, described exactly: the rotations in order (first `rotations[0]`), then the
/// translation.
#[derive(Clone, Debug)]
pub struct Motion {
    /// The rotations, applied first to last.
    pub rotations: Vec<RotationSpec>,
    /// The translation, applied last.
    pub translation: Vector3<Rational>,
}

impl Motion {
    /// The motion as a unit dual quaternion over `T`: `α_t · α_rₙ ⋯ α_r₁`. The same code builds
    /// the exact motion (`T = Q3`) and its `f64` twin (`T = f64`).
    pub fn build<T: Trig + Sqrt>(&self) -> exactdq::Result<DualQuaternion<T>> {
        let mut alpha = DualQuaternion::identity();
        for r in &self.rotations {
            alpha = first_then(&alpha, &r.build()?);
        }
        let t = translation(self.translation.each_ref().map(T::from_rational));
        Ok(first_then(&alpha, &t))
    }
}

/// A rigid motion: zero to three rotations followed by a rational translation.
pub fn motion() -> impl Strategy<Value = Motion> {
    (
        prop::collection::vec(rotation_spec(), 0..=3),
        point_rational(),
    )
        .prop_map(|(rotations, translation)| Motion {
            rotations,
            translation,
        })
}

/// The high-water mark of process `pid`'s resident set (`VmHWM` of `/proc/<pid>/status`), in
/// KiB, when it can be read: the peak memory of a child the tests run.
pub fn vm_hwm(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}
