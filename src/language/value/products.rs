//! Products by notation (`\cdot` and `\times` between two 3-vectors are what the
//! [`Notation`] says: the dot and cross products by default), matrices times vectors and
//! quaternions (a 4-column in the notation's tuple order), and determinants expanded along
//! their first row (`\begin{vmatrix} i & j & k \\ … \end{vmatrix}` is a × b).

use super::notated::{lift, notated, quotient};
use super::tuples::{coefficients_in, quaternion_in};
use super::{LangScalar, OpResult, Shared, Value, type_err};
use crate::algebra::Quaternion;
use crate::geometry::Matrix;
use crate::language::ast::MulOp;
use crate::language::notation::{Notation, TupleOrder, VectorProduct};

/// `a op b` as the notation `n` reads it: `\cdot` and `\times` per `n.cdot` / `n.times`
/// (see `value/notated.rs`); `*` and juxtaposition the product, a 3-vector beside a
/// quaternion, dual number or dual quaternion being the pure quaternion it holds (`q v q^*`),
/// a 4×4 matrix times a quaternion the matrix times its column in `n.tuple`'s order; `/` the
/// quotient (by a quaternion: see `notated::quotient`).
pub(crate) fn product<T: LangScalar>(
    a: &Value<T>,
    b: &Value<T>,
    op: MulOp,
    n: &Notation,
) -> OpResult<Value<T>> {
    match op {
        MulOp::Dot => notated(a, b, n.cdot, VectorProduct::Dot, r"\cdot"),
        MulOp::Cross => notated(a, b, n.times, VectorProduct::Cross, r"\times"),
        MulOp::Mul | MulOp::Implicit => match (a.shared(), b.shared()) {
            (Some(Shared::Matrix(m)), Some(Shared::Quaternion(q))) if m.cols() == 4 => {
                matrix_quaternion(m, q, n.tuple)
            }
            (Some(Shared::Vector(_)), Some(other)) | (Some(other), Some(Shared::Vector(_)))
                if matches!(
                    other,
                    Shared::Quaternion(_) | Shared::DualQuaternion(_) | Shared::Dual(_)
                ) =>
            {
                lift(a).mul(&lift(b))
            }
            _ => a.mul(b),
        },
        MulOp::Div => match b.shared() {
            Some(Shared::Quaternion(_) | Shared::DualQuaternion(_)) => quotient(a, b),
            _ => a.div(b),
        },
    }
}

/// [`product`] with the left operand by value: two dual quaternions multiply in the left
/// one's memory (a chain `d₉₉₉ * … * d₀` allocates nothing for its running product); any
/// other operands as [`product`] multiplies them.
pub(crate) fn product_owned<T: LangScalar>(
    a: Value<T>,
    b: &Value<T>,
    op: MulOp,
    n: &Notation,
) -> OpResult<Value<T>> {
    match (a, b) {
        (
            Value::Trace(Shared::DualQuaternion(x), _),
            Value::Trace(Shared::DualQuaternion(y), _),
        ) if matches!(op, MulOp::Mul | MulOp::Implicit) => Ok(Value::dual_quaternion(x * y)),
        (a, b) => product(&a, b, op, n),
    }
}

/// The matrix `m` (of 3 columns) times the column vector `v`: a vector for a 3×3 matrix, an
/// r×1 matrix otherwise.
pub(crate) fn matrix_vector<T: LangScalar>(m: &Matrix<T>, v: &[T; 3]) -> OpResult<Value<T>> {
    if m.cols() != 3 {
        return type_err(format!(
            "cannot multiply a {}×{} matrix by a vector (3 components)",
            m.rows(),
            m.cols()
        ));
    }
    let column = times_column(m, v);
    Ok(match <[T; 3]>::try_from(column) {
        Ok(out) => Value::vector(out),
        Err(column) => Value::matrix(Matrix::from_shape(column.len(), 1, column)),
    })
}

/// A matrix of 4 columns times the quaternion `q` as the column of its coefficients in
/// `order`: a quaternion (in the same order) for a 4×4 matrix, an r×1 matrix otherwise.
fn matrix_quaternion<T: LangScalar>(
    m: &Matrix<T>,
    q: &Quaternion<T>,
    order: TupleOrder,
) -> OpResult<Value<T>> {
    let column = times_column(m, &coefficients_in(q.clone(), order));
    Ok(match <[T; 4]>::try_from(column) {
        Ok(out) => Value::quaternion(quaternion_in(out, order)),
        Err(column) => Value::matrix(Matrix::from_shape(column.len(), 1, column)),
    })
}

/// `m · c` for a column `c` of `m.cols()` entries.
fn times_column<T: LangScalar>(m: &Matrix<T>, c: &[T]) -> Vec<T> {
    m.row_slices()
        .map(|row| {
            let terms: Vec<(&T, &T, bool)> =
                row.iter().zip(c).map(|(x, y)| (x, y, false)).collect();
            T::sum_of_products(&terms)
        })
        .collect()
}

/// The most rows of a determinant (expanded by cofactors: n! products).
pub(crate) const MAX_DETERMINANT: usize = 6;

/// The determinant of the `n`×`n` matrix of `entries` (row by row, any algebra values or
/// vectors), expanded along the first row, each entry multiplied on the left of its minor: for
/// numbers the determinant, for a first row `i, j, k` above two rows of numbers the pure
/// quaternion a × b.
pub(crate) fn determinant<T: LangScalar>(n: usize, entries: &[Value<T>]) -> OpResult<Value<T>> {
    if n == 0 || entries.len() != n * n {
        return type_err("a determinant is square, with at least one row");
    }
    if n > MAX_DETERMINANT {
        return type_err(format!(
            "a determinant of {n} rows: exactdq expands determinants of at most \
             {MAX_DETERMINANT} rows"
        ));
    }
    let rows: Vec<usize> = (0..n).collect();
    let cols: Vec<usize> = (0..n).collect();
    cofactors(n, entries, &rows, &cols)
}

/// The determinant of the minor of the rows `rows` and columns `cols`.
fn cofactors<T: LangScalar>(
    n: usize,
    entries: &[Value<T>],
    rows: &[usize],
    cols: &[usize],
) -> OpResult<Value<T>> {
    let (Some(&top), Some(&only)) = (rows.first(), cols.first()) else {
        return type_err("an empty minor");
    };
    if rows.len() == 1 {
        return Ok(entries[top * n + only].clone());
    }
    let mut acc: Option<Value<T>> = None;
    for (idx, &c) in cols.iter().enumerate() {
        let rest: Vec<usize> = cols.iter().copied().filter(|&x| x != c).collect();
        let minor = cofactors(n, entries, &rows[1..], &rest)?;
        let term = entries[top * n + c].mul(&minor)?;
        term.check()?;
        acc = Some(match acc {
            None if idx % 2 == 0 => term,
            None => term.neg(),
            Some(a) if idx % 2 == 0 => a.add(&term)?,
            Some(a) => a.sub(&term)?,
        });
    }
    acc.map_or_else(|| type_err("an empty determinant"), Ok)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Real;

    fn n(x: i64) -> Value<Real> {
        Value::rational(crate::rational(x, 1))
    }

    fn v(c: [i64; 3]) -> Value<Real> {
        Value::vector(c.map(|x| Real::rational(x, 1)))
    }

    fn q(c: [i64; 4]) -> Value<Real> {
        Value::quaternion(Quaternion::from_coefficients(
            c.map(|x| Real::rational(x, 1)),
        ))
    }

    #[test]
    fn cdot_and_times_between_vectors_follow_the_notation() {
        let d = Notation::default();
        let (a, b) = (v([1, 2, 3]), v([4, 5, 6]));
        assert_eq!(
            product(&a, &b, MulOp::Dot, &d).unwrap().as_scalar(),
            n(32).as_scalar()
        );
        assert_eq!(product(&a, &b, MulOp::Cross, &d).unwrap(), v([-3, 6, -3]));
        let p = Notation {
            cdot: Some(VectorProduct::Product),
            times: Some(VectorProduct::Dot),
            ..Notation::default()
        };
        // (i + 2j + 3k)(4i + 5j + 6k) = -32 + (-3, 6, -3)
        assert_eq!(
            product(&a, &b, MulOp::Dot, &p).unwrap(),
            q([-32, -3, 6, -3])
        );
        assert_eq!(
            product(&a, &b, MulOp::Cross, &p).unwrap().as_scalar(),
            n(32).as_scalar()
        );
        // the plain product stays an error between vectors
        assert!(product(&a, &b, MulOp::Mul, &d).is_err());
    }

    /// The readings' notation lines of an ambiguous result.
    fn lines(r: OpResult<Value<Real>>) -> Vec<String> {
        let e = r.unwrap_err().at(crate::language::Span::new(0, 0));
        assert_eq!(e.kind, crate::language::ErrorKind::Ambiguous, "{e}");
        e.readings().iter().map(|r| r.notation.clone()).collect()
    }

    #[test]
    fn between_anything_else_both_are_the_product() {
        let d = Notation::default();
        let (i, j) = (q([0, 1, 0, 0]), q([0, 0, 1, 0]));
        // two pure quaternions: the cross product of the vectors and the product agree here
        assert_eq!(product(&i, &j, MulOp::Cross, &d).unwrap(), q([0, 0, 0, 1]));
        // … and differ here: i · j is 0 as a dot product, k as the product
        assert_eq!(
            lines(product(&i, &j, MulOp::Dot, &d)),
            [r"notation \cdot = dot", r"notation \cdot = product"]
        );
        let (p, r) = (q([1, 1, 0, 0]), q([0, 0, 1, 0]));
        assert_eq!(product(&p, &r, MulOp::Dot, &d).unwrap(), q([0, 0, 1, 1]));
        let declared = Notation {
            cdot: Some(VectorProduct::Product),
            ..Notation::default()
        };
        assert_eq!(
            product(&i, &j, MulOp::Dot, &declared).unwrap(),
            q([0, 0, 0, 1])
        );
        assert_eq!(
            product(&n(2), &v([1, 2, 3]), MulOp::Cross, &d).unwrap(),
            v([2, 4, 6])
        );
        assert_eq!(product(&n(2), &n(3), MulOp::Dot, &d).unwrap(), n(6));
    }

    #[test]
    fn a_vector_and_a_quaternion_are_ambiguous_unless_declared() {
        let d = Notation::default();
        let (x, q1) = (v([1, 0, 0]), q([1, 0, 1, 0]));
        let l = lines(product(&x, &q1, MulOp::Dot, &d));
        assert_eq!(l[0], r"notation \cdot = product");
        let p = Notation {
            cdot: Some(VectorProduct::Product),
            ..Notation::default()
        };
        // i (1 + j) = i + k
        assert_eq!(product(&x, &q1, MulOp::Dot, &p).unwrap(), q([0, 1, 0, 1]));
        // beside a pure quaternion the vector is the pure quaternion it holds
        let cross = Notation {
            cdot: Some(VectorProduct::Cross),
            ..Notation::default()
        };
        assert_eq!(
            product(&x, &q([0, 0, 1, 0]), MulOp::Dot, &cross).unwrap(),
            q([0, 0, 0, 1])
        );
        // `*` and juxtaposition: the vector is the pure quaternion, no ambiguity
        for op in [MulOp::Mul, MulOp::Implicit] {
            assert_eq!(product(&q1, &x, op, &d).unwrap(), q([0, 1, 0, -1]));
        }
    }

    #[test]
    fn matrices_times_vectors_and_quaternions() {
        let m = Matrix::new(
            3,
            3,
            [0, -1, 0, 1, 0, 0, 0, 0, 1]
                .map(|x| Real::rational(x, 1))
                .to_vec(),
        )
        .unwrap();
        let [x, y, z] = [1, 2, 3].map(|x| Real::rational(x, 1));
        assert_eq!(matrix_vector(&m, &[x, y, z]).unwrap(), v([-2, 1, 3]));
        let swap = Matrix::new(
            4,
            4,
            [0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
                .map(|x| Real::rational(x, 1))
                .to_vec(),
        )
        .unwrap();
        let mq = product(
            &Value::matrix(swap),
            &q([1, 2, 3, 4]),
            MulOp::Implicit,
            &Notation::default(),
        );
        assert_eq!(mq.unwrap(), q([2, 1, 3, 4]));
    }

    #[test]
    fn determinants_by_cofactors() {
        let nums: Vec<_> = [2, 0, 1, 1, 3, 2, 1, 1, 1].into_iter().map(n).collect();
        // 2(3 - 2) - 0 + 1(1 - 3) = 0
        assert_eq!(determinant(3, &nums).unwrap(), n(0));
        assert_eq!(determinant(2, &[n(1), n(2), n(3), n(4)]).unwrap(), n(-2));
        let units = vec![
            q([0, 1, 0, 0]),
            q([0, 0, 1, 0]),
            q([0, 0, 0, 1]),
            n(1),
            n(2),
            n(3),
            n(4),
            n(5),
            n(6),
        ];
        let det = determinant(3, &units).unwrap();
        assert_eq!(det.differences(&q([0, -3, 6, -3])).unwrap(), vec![]);
        assert!(determinant(2, &[n(1), n(2), n(3)]).is_err());
    }
}
