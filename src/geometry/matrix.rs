//! Motions as matrices: the 3×3 rotation matrix of a unit quaternion, the 4×4 homogeneous
//! matrix [[R, t], [0, 1]] of a unit dual quaternion, and back, all exact.
//!
//! Matrices are row-major arrays acting on column vectors: `m[i][j]` is row `i`, column `j`,
//! and a point `p` moves to `R p + t`, the same point as [`transform_point`](super::transform_point).

use super::vec3::normalized;
use super::{Vector3, check_all, names, require_unit};
use crate::algebra::{DualQuaternion, Quaternion};
use crate::error::{Error, Result};
use crate::scalar::{Ring, Signed, Sqrt, ToF64, rational};
use crate::trace::{Label, Names, NoTrace, Operation, Step, Trace, Value};
use std::cmp::Ordering;

/// A 4×4 matrix, row-major, acting on column vectors (`m[i][j]` is row `i`, column `j`).
pub type Matrix4<T> = [[T; 4]; 4];

/// A 3×3 matrix, row-major, acting on column vectors (`m[i][j]` is row `i`, column `j`).
pub type Matrix3<T> = [[T; 3]; 3];

/// The rotation matrix of `q`, homogeneous in q (for a unit q, the rotation v ↦ q v q̄):
/// `(w² + x² − y² − z², 2(xy − wz), 2(xz + wy))` and so on. No check.
fn rotation_of<T: Ring>(q: &Quaternion<T>) -> Matrix3<T> {
    let m = T::mul_ref;
    let (w, x, y, z) = (&q.w, &q.x, &q.y, &q.z);
    let (ww, xx, yy, zz) = (m(w, w), m(x, x), m(y, y), m(z, z));
    let (xy, xz, yz) = (m(x, y), m(x, z), m(y, z));
    let (wx, wy, wz) = (m(w, x), m(w, y), m(w, z));
    let mut entries = [
        ww.clone() + &xx - &yy - &zz,
        (xy.clone() - &wz).double(),
        (xz.clone() + &wy).double(),
        (xy + &wz).double(),
        ww.clone() - &xx + &yy - &zz,
        (yz.clone() - &wx).double(),
        (xz - &wy).double(),
        (yz + &wx).double(),
        ww - &xx - &yy + &zz,
    ];
    T::normalize_many(&mut entries);
    let [a, b, c, d, e, f, g, h, i] = entries;
    [[a, b, c], [d, e, f], [g, h, i]]
}

/// The translation t = 2 vec(d r̄) of `alpha = r + εd` (for a unit α the scalar part of d r̄
/// is r · d = 0).
fn translation_of<T: Ring>(alpha: &DualQuaternion<T>) -> Vector3<T> {
    normalized(
        (&alpha.dual * &alpha.real.conjugate())
            .vector()
            .map(|c| c.double()),
    )
}

/// The rotation matrix R and the translation t of a unit motion: it moves p to R p + t.
///
/// # Errors
/// As [`to_matrix`].
pub(crate) fn rotation_and_translation<T: Ring + ToF64>(
    alpha: &DualQuaternion<T>,
) -> Result<(Matrix3<T>, Vector3<T>)> {
    require_unit(alpha)?;
    super::interpolate::require_unit_approx(alpha)?;
    let (r, t) = (rotation_of(&alpha.real), translation_of(alpha));
    check_all(r.iter().flatten().chain(&t))?;
    Ok((r, t))
}

/// The 3×3 rotation matrix of the unit quaternion `q` (the rotation v ↦ q v q̄):
///
/// ```text
/// ⎡ w² + x² − y² − z²   2(xy − wz)          2(xz + wy)        ⎤
/// ⎢ 2(xy + wz)          w² − x² + y² − z²   2(yz − wx)        ⎥
/// ⎣ 2(xz − wy)          2(yz + wx)          w² − x² − y² + z² ⎦
/// ```
///
/// `q` and `−q` give the same matrix.
///
/// # Errors
/// [`Error::NotUnit`] when, for an exact scalar, `q q̄ ≠ 1` (normalise it first); `f64` is not
/// checked (a near-unit q gives |q|² times a rotation matrix). An invalid coefficient's error.
///
/// # Examples
/// ```
/// use exactdq::geometry::rotation_matrix;
/// use exactdq::{rational, Quaternion};
/// let z = |n| rational(n, 1);
/// // cos(φ/2) = 3/5, sin(φ/2) = 4/5 about z: cos φ = −7/25, sin φ = 24/25
/// let q = Quaternion::new(rational(3, 5), z(0), z(0), rational(4, 5));
/// let r = rotation_matrix(&q)?;
/// assert_eq!(r[0], [rational(-7, 25), rational(-24, 25), z(0)]);
/// assert_eq!(r[1], [rational(24, 25), rational(-7, 25), z(0)]);
/// assert_eq!(r[2], [z(0), z(0), z(1)]);
/// assert!(rotation_matrix(&q.scale(&z(2))).is_err()); // not a unit
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn rotation_matrix<T: Ring>(q: &Quaternion<T>) -> Result<Matrix3<T>> {
    check_all(q.coefficient_refs())?;
    if T::is_exact() && !q.is_unit() {
        let c = q.coefficient_refs().map(|c| c.describe());
        return Err(Error::NotUnit {
            value: format!(
                "the quaternion ({}), whose norm q q̄ = {} (not 1),",
                c.join(", "),
                q.norm_squared().describe()
            ),
        });
    }
    let r = rotation_of(q);
    check_all(r.iter().flatten())?;
    Ok(r)
}

/// The homogeneous 4×4 matrix `[[R, t], [0, 0, 0, 1]]` of the unit dual quaternion
/// `alpha = r + εd`: R is the rotation matrix of r ([`rotation_matrix`]) and t = 2 d r̄ the
/// translation, so the matrix takes the point p (as the column (p, 1)) to R p + t, the point
/// [`transform_point`](super::transform_point) gives. `alpha` and `−alpha` give the same matrix.
///
/// # Errors
/// [`Error::NotUnit`] when, for an exact scalar, `alpha` is not a unit: the message says which
/// condition failed, r r̄ = 1 or r d̄ + d r̄ = 0 (normalise it first,
/// [`normalize`](super::normalize)). `f64` is not checked: a near-unit motion gives a
/// near-rigid matrix ([`normalize_f64`](super::normalize_f64) first if it has drifted).
///
/// # Examples
/// ```
/// use exactdq::geometry::{rotation_cos_sin_half, to_matrix, translation};
/// use exactdq::rational;
/// let z = |n| rational(n, 1);
/// let turn = rotation_cos_sin_half([z(0), z(0), z(1)], rational(3, 5), rational(4, 5))?;
/// let m = &translation([z(1), z(2), z(3)]) * &turn; // turn, then shift by (1, 2, 3)
/// let h = to_matrix(&m)?;
/// assert_eq!(h[0], [rational(-7, 25), rational(-24, 25), z(0), z(1)]);
/// assert_eq!(h[1], [rational(24, 25), rational(-7, 25), z(0), z(2)]);
/// assert_eq!(h[2], [z(0), z(0), z(1), z(3)]);
/// assert_eq!(h[3], [z(0), z(0), z(0), z(1)]);
/// assert!(to_matrix(&m.scale(&z(2))).is_err());
/// # Ok::<(), exactdq::Error>(())
/// ```
#[inline]
pub fn to_matrix<T: Ring + ToF64>(alpha: &DualQuaternion<T>) -> Result<Matrix4<T>> {
    to_matrix_with(alpha, &names::TO_MATRIX, &mut NoTrace)
}

/// [`to_matrix`], recording three steps (`names`: H from α): the rotation matrix `R` of the
/// real part, the translation `t = 2 d r̄`, and `H = [[R, t], [0, 1]]`.
///
/// # Errors
/// As [`to_matrix`].
///
/// # Examples
/// ```
/// use exactdq::geometry::{names, to_matrix, to_matrix_with, translation};
/// use exactdq::trace::Derivation;
/// use exactdq::rational;
/// let m = translation([rational(2, 1), rational(0, 1), rational(0, 1)]);
/// let mut d = Derivation::new();
/// assert_eq!(to_matrix_with(&m, &names::TO_MATRIX, &mut d)?, to_matrix(&m)?);
/// let ids: Vec<String> = d.steps().iter().map(|s| s.label.id()).collect();
/// assert_eq!(ids, ["R", "t", "H"]);
/// assert_eq!(d.latex_fragments()[1], r"t = \left(2, 0, 0\right)");
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn to_matrix_with<T: Ring + ToF64>(
    alpha: &DualQuaternion<T>,
    names: &Names<1>,
    trace: &mut impl Trace<T>,
) -> Result<Matrix4<T>> {
    let (mut r, mut t) = rotation_and_translation(alpha)?;
    // the entries in the smallest fields that hold them (cos θ, not cos(θ/2))
    for row in &mut r {
        T::move_to_smallest_fields(row);
    }
    T::move_to_smallest_fields(&mut t);
    let [input] = &names.inputs;
    let (l_r, l_t) = (Label::new(names::R), Label::new(names::VECTOR_T));
    trace.step(|| {
        Step::new(l_r.clone(), Operation::RotationMatrix, matrix_value(&r))
            .with_inputs([input.clone()])
    });
    trace.step(|| {
        Step::new(
            l_t.clone(),
            Operation::MotionTranslation,
            Value::Vector(t.clone()),
        )
        .with_inputs([input.clone()])
    });
    let [r0, r1, r2] = r;
    let [t0, t1, t2] = t;
    let row = |[a, b, c]: [T; 3], d: T| [a, b, c, d];
    let h = [
        row(r0, t0),
        row(r1, t1),
        row(r2, t2),
        [T::zero(), T::zero(), T::zero(), T::one()],
    ];
    trace.step(|| {
        Step::new(
            names.out.clone(),
            Operation::HomogeneousMatrix,
            matrix_value(&h),
        )
        .with_inputs([l_r.clone(), l_t.clone()])
    });
    Ok(h)
}

/// A matrix as a step's value, row by row.
fn matrix_value<T: Clone, const N: usize>(m: &[[T; N]; N]) -> Value<T> {
    Value::Matrix(crate::shape::Matrix::from(m.clone()))
}

/// `[[1, 0], [0, 1]]`: a matrix in messages.
fn matrix_text<T: Ring, const N: usize>(m: &[[T; N]; N]) -> String {
    let rows: Vec<String> = m
        .iter()
        .map(|row| {
            let entries: Vec<String> = row.iter().map(Ring::describe).collect();
            format!("[{}]", entries.join(", "))
        })
        .collect();
    format!("[{}]", rows.join(", "))
}

/// Whether `a = b`: exactly for an exact scalar, within 10⁻⁹ for `f64` (never for NaN).
fn agrees<T: Signed>(a: &T, b: &T) -> bool {
    if T::is_exact() {
        return a == b;
    }
    let tolerance = T::from_rational(&rational(1, 1_000_000_000));
    (tolerance - (a.clone() - b).abs_exact()).sign() == Ordering::Greater
}

/// `Ok` when the 3×3 block `b` is a rotation: its columns orthonormal, its determinant 1
/// (exactly for exact scalars; within 10⁻⁹ for `f64`). `matrix` writes out the whole matrix
/// for the message, `block` says what `b` is in it.
fn check_rotation<T: Signed>(
    b: &Matrix3<T>,
    block: &str,
    matrix: impl Fn() -> String,
) -> Result<()> {
    let not_rigid = |reason: String| Error::NotRigid {
        matrix: matrix(),
        reason,
    };
    for i in 0..3 {
        for j in i..3 {
            let dot = (0..3).fold(T::zero(), |acc, k| acc + b[k][i].mul_ref(&b[k][j]));
            let want = if i == j { T::one() } else { T::zero() };
            if !agrees(&dot, &want) {
                let what = if i == j {
                    format!(
                        "column {} has squared length {}, not 1",
                        i + 1,
                        dot.describe()
                    )
                } else {
                    format!(
                        "columns {} and {} have the dot product {}, not 0",
                        i + 1,
                        j + 1,
                        dot.describe()
                    )
                };
                return Err(not_rigid(format!(
                    "{block} is not orthogonal ({what}); the columns of a rotation matrix are \
                     orthonormal"
                )));
            }
        }
    }
    let m = |r: usize, c: usize| &b[r][c];
    let minor = |r1, r2, c1, c2| m(r1, c1).mul_ref(m(r2, c2)) - m(r1, c2).mul_ref(m(r2, c1));
    let det = m(0, 0).mul_ref(&minor(1, 2, 1, 2)) - m(0, 1).mul_ref(&minor(1, 2, 0, 2))
        + m(0, 2).mul_ref(&minor(1, 2, 0, 1));
    if !agrees(&det, &T::one()) {
        return Err(not_rigid(format!(
            "{block} has determinant {}, not 1: it is orthogonal but reverses orientation (a \
             reflection), which no rigid motion does; if its frame is left-handed, negate one \
             column to make it right-handed",
            det.describe()
        )));
    }
    Ok(())
}

/// The unit quaternion of the rotation matrix `r`, which must be a rotation (exactly
/// orthogonal with determinant 1; for `f64` within 10⁻⁹).
///
/// Of the two quaternions ±q of the rotation this is the one whose first non-zero coefficient
/// in the order (w, x, y, z) is positive: w > 0, or for a half turn (w = 0) the first non-zero
/// axis component positive — the same sign as [`canonical_sign`](super::canonical_sign). The
/// square root is taken of the largest of 1 + tr R, 1 + 2R₁₁ − tr R, 1 + 2R₂₂ − tr R,
/// 1 + 2R₃₃ − tr R (which is 4w², 4x², 4y² or 4z² and at least 1, so the divisions are safe
/// and, in `f64`, well conditioned); the comparison is exact ([`Signed`]). For [`Real`](crate::Real)
/// the root is found in the matrix's field or adjoined.
///
/// # Errors
/// [`Error::NotRigid`] when `r` is not a rotation, naming the check that failed (a column not
/// of length 1, two columns not orthogonal, determinant −1); the scalar's square-root error
/// when the root is not in the field (for example [`Rational`](crate::Rational) and a rotation
/// by π/2 about z, whose rotor needs √2).
///
/// # Examples
/// ```
/// use exactdq::geometry::rotor_from_matrix;
/// use exactdq::{rational, Quaternion};
/// let z = |n| rational(n, 1);
/// let r = [
///     [rational(-7, 25), rational(-24, 25), z(0)],
///     [rational(24, 25), rational(-7, 25), z(0)],
///     [z(0), z(0), z(1)],
/// ];
/// assert_eq!(rotor_from_matrix(&r)?, Quaternion::new(rational(3, 5), z(0), z(0), rational(4, 5)));
/// let mirror = [[z(-1), z(0), z(0)], [z(0), z(1), z(0)], [z(0), z(0), z(1)]];
/// assert!(rotor_from_matrix(&mirror).unwrap_err().to_string().contains("determinant -1"));
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn rotor_from_matrix<T: Sqrt + Signed>(r: &Matrix3<T>) -> Result<Quaternion<T>> {
    check_all(r.iter().flatten())?;
    check_rotation(r, "it", || matrix_text(r))?;
    rotor_of_rotation(r)
}

/// The canonical rotor of the rotation matrix `b` (checked before): Shepperd's branches.
fn rotor_of_rotation<T: Sqrt + Signed>(b: &Matrix3<T>) -> Result<Quaternion<T>> {
    let e = |r: usize, c: usize| &b[r][c];
    let trace = e(0, 0).clone() + e(1, 1) + e(2, 2);
    // the largest of tr, R₁₁, R₂₂, R₃₃ picks the largest of 4w², 4x², 4y², 4z²
    let candidates = [&trace, e(0, 0), e(1, 1), e(2, 2)];
    let branch = (1..4).fold(0, |best, i| {
        if candidates[i].cmp_exact(candidates[best]) == Ordering::Greater {
            i
        } else {
            best
        }
    });
    let one = T::one();
    let square = match branch {
        0 => one + &trace,
        i => one + &e(i - 1, i - 1).double() - &trace,
    };
    // s = 2|q_branch| ≥ 1; the other components are sums and differences over 2s
    let s = square.try_sqrt()?;
    let two_s = s.double();
    let over = |x: T| x.try_div(&two_s);
    let big = s.half();
    let (d21, d02, d10) = (
        e(2, 1).clone() - e(1, 2),
        e(0, 2).clone() - e(2, 0),
        e(1, 0).clone() - e(0, 1),
    );
    let (s01, s02, s12) = (
        e(0, 1).clone() + e(1, 0),
        e(0, 2).clone() + e(2, 0),
        e(1, 2).clone() + e(2, 1),
    );
    let [w, x, y, z] = match branch {
        0 => [big, over(d21)?, over(d02)?, over(d10)?],
        1 => [over(d21)?, big, over(s01)?, over(s02)?],
        2 => [over(d02)?, over(s01)?, big, over(s12)?],
        _ => [over(d10)?, over(s02)?, over(s12)?, big],
    };
    let mut c = [w, x, y, z];
    T::normalize_many(&mut c);
    let q = Quaternion::from_coefficients(c);
    let first = q.coefficient_refs().into_iter().find(|c| !c.is_zero());
    let q = match first.map(Signed::sign) {
        Some(Ordering::Less) => -&q,
        _ => q,
    };
    check_all(q.coefficient_refs())?;
    Ok(q)
}

/// The unit dual quaternion of the homogeneous matrix `m = [[R, t], [0, 0, 0, 1]]` of a rigid
/// motion: r the rotor of R ([`rotor_from_matrix`]) and d = ½ t r.
///
/// The checks are exact for exact scalars: the last row is exactly (0, 0, 0, 1), the columns of
/// R are orthonormal and det R = 1 (for `f64`, within 10⁻⁹). Of the two dual quaternions ±α of
/// the motion it returns the one whose first non-zero coefficient is positive (the real part's
/// w > 0, or for a half turn its first non-zero axis component), so
/// `from_matrix(&to_matrix(&a)?)? == canonical_sign(&a)` ([`canonical_sign`](super::canonical_sign)):
/// `a` itself when it already has that sign, `−a` otherwise.
///
/// # Errors
/// [`Error::NotRigid`] naming the check that failed; the scalar's square-root error when the
/// rotor needs a root the field lacks.
///
/// # Examples
/// ```
/// use exactdq::geometry::{from_matrix, rotation_cos_sin_half, to_matrix, translation};
/// use exactdq::rational;
/// let z = |n| rational(n, 1);
/// let turn = rotation_cos_sin_half([z(0), z(0), z(1)], rational(3, 5), rational(4, 5))?;
/// let m = &translation([z(1), z(2), z(3)]) * &turn;
/// assert_eq!(from_matrix(&to_matrix(&m)?)?, m);
/// assert_eq!(from_matrix(&to_matrix(&-&m)?)?, m); // −m is the same motion
/// let mut shear = to_matrix(&m)?;
/// shear[0][1] = z(0);
/// assert!(from_matrix(&shear).unwrap_err().to_string().contains("not orthogonal"));
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn from_matrix<T: Sqrt + Signed>(m: &Matrix4<T>) -> Result<DualQuaternion<T>> {
    check_all(m.iter().flatten())?;
    let text = || matrix_text(m);
    let [r0, r1, r2, last] = m;
    let want = [T::zero(), T::zero(), T::zero(), T::one()];
    if !last.iter().zip(&want).all(|(a, b)| agrees(a, b)) {
        let entries: Vec<String> = last.iter().map(Ring::describe).collect();
        return Err(Error::NotRigid {
            matrix: text(),
            reason: format!(
                "its last row is ({}), not (0, 0, 0, 1); the homogeneous matrix of a motion \
                 ends in the row (0, 0, 0, 1)",
                entries.join(", ")
            ),
        });
    }
    let block = [r0, r1, r2].map(|row| [row[0].clone(), row[1].clone(), row[2].clone()]);
    check_rotation(&block, "its 3×3 block", text)?;
    let r = rotor_of_rotation(&block)?;
    let half_t = Quaternion::pure(r0[3].half(), r1[3].half(), r2[3].half());
    let d = &half_t * &r;
    let alpha = DualQuaternion::new(r, d).normalized();
    check_all(alpha.coefficient_refs())?;
    Ok(alpha)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{rotation, transform_point, translation};
    use crate::scalar::{Q3, Real};

    fn q3(n: i64, d: i64) -> Q3 {
        Q3::from(rational(n, d))
    }

    #[test]
    fn the_matrix_moves_points_as_the_motion_does() {
        let axis = [q3(2, 7), q3(-3, 7), q3(6, 7)];
        let r = rotation(axis, crate::geometry::Angle::pi_fraction(2, 3).unwrap()).unwrap();
        let m = &translation([q3(1, 2), q3(-5, 1), q3(3, 1)]) * &r;
        let h = to_matrix(&m).unwrap();
        let p = [q3(4, 1), q3(-2, 3), q3(7, 5)];
        let moved: Vector3<Q3> = std::array::from_fn(|i| {
            (0..3).fold(h[i][3].clone(), |acc, k| acc + h[i][k].clone() * &p[k])
        });
        assert_eq!(moved, transform_point(&m, p).unwrap());
        assert_eq!(from_matrix(&h).unwrap(), m); // w = cos(π/3) > 0: already canonical
    }

    #[test]
    fn every_branch_gives_the_rotor_back() {
        // rotations whose largest component is w, x, y and z in turn, all components distinct
        // (a swapped pair of formulas shows), each with both signs; and a half turn (w = 0)
        let h = |n| Real::rational(n, 11);
        let cases = [
            [10, 1, -2, 4],
            [2, 10, -1, 4],
            [4, -2, 10, 1],
            [1, 4, -2, 10],
            [0, 2, -6, 9],
        ];
        for c in cases {
            let q = Quaternion::from_coefficients(c.map(h));
            for sign in [1, -1] {
                let q = q.scale(&Real::from(sign));
                let r = rotation_matrix(&q).unwrap();
                let back = rotor_from_matrix(&r).unwrap();
                let want = if sign == 1 { q.clone() } else { -&q };
                assert_eq!(back, want, "{c:?} {sign}");
            }
        }
    }

    #[test]
    fn bad_matrices_say_which_check_failed() {
        let z = |n| q3(n, 1);
        let id = || -> Matrix4<Q3> {
            std::array::from_fn(|i| std::array::from_fn(|j| z(i64::from(i == j))))
        };
        let mut m = id();
        m[3][0] = z(1);
        let e = from_matrix(&m).unwrap_err().to_string();
        assert!(e.contains("its last row is (1, 0, 0, 1)"), "{e}");
        let mut m = id();
        m[1][1] = z(2);
        let e = from_matrix(&m).unwrap_err().to_string();
        assert!(e.contains("column 2 has squared length 4, not 1"), "{e}");
        let mut m = id();
        m[2][2] = z(-1);
        let e = from_matrix(&m).unwrap_err().to_string();
        assert!(e.contains("determinant -1"), "{e}");
        assert!(matches!(from_matrix(&m), Err(Error::NotRigid { .. })));
        assert_eq!(from_matrix(&id()).unwrap(), DualQuaternion::identity());
        // f64: a rounding error below 10⁻⁹ is accepted, NaN never
        let mut f: Matrix4<f64> =
            std::array::from_fn(|i| std::array::from_fn(|j| f64::from(u8::from(i == j))));
        f[0][0] += 1e-12;
        assert!(from_matrix(&f).is_ok());
        f[0][1] = f64::NAN;
        assert!(from_matrix(&f).is_err());
    }

    #[test]
    fn a_non_unit_motion_says_which_condition_failed() {
        let m = translation([q3(1, 1), q3(0, 1), q3(0, 1)]);
        let e = to_matrix(&m.scale(&q3(2, 1))).unwrap_err().to_string();
        assert!(e.contains("r r̄ = 4 (not 1)"), "{e}");
        let skew = DualQuaternion::new(m.real.clone(), Quaternion::one());
        let e = to_matrix(&skew).unwrap_err().to_string();
        assert!(e.contains("r d̄ + d r̄ = 2, not 0"), "{e}");
        assert!(e.ends_with("normalise it first"), "{e}");
    }
}
