//! Three-vector arithmetic shared by the matrices, lines and planes: dot and cross products,
//! sums, scaling and a 3×3 matrix times a vector. Exact for exact scalars.

use super::Vector3;
use crate::scalar::Ring;

/// `a · b`.
pub(crate) fn dot<T: Ring>(a: &Vector3<T>, b: &Vector3<T>) -> T {
    a[0].mul_ref(&b[0]) + a[1].mul_ref(&b[1]) + a[2].mul_ref(&b[2])
}

/// `a × b`.
pub(crate) fn cross<T: Ring>(a: &Vector3<T>, b: &Vector3<T>) -> Vector3<T> {
    [
        a[1].mul_ref(&b[2]) - a[2].mul_ref(&b[1]),
        a[2].mul_ref(&b[0]) - a[0].mul_ref(&b[2]),
        a[0].mul_ref(&b[1]) - a[1].mul_ref(&b[0]),
    ]
}

/// `a + b`.
pub(crate) fn add<T: Ring>(a: &Vector3<T>, b: &Vector3<T>) -> Vector3<T> {
    std::array::from_fn(|i| a[i].clone() + &b[i])
}

/// `a − b`.
pub(crate) fn sub<T: Ring>(a: &Vector3<T>, b: &Vector3<T>) -> Vector3<T> {
    std::array::from_fn(|i| a[i].clone() - &b[i])
}

/// `s a`.
pub(crate) fn scale<T: Ring>(s: &T, a: &Vector3<T>) -> Vector3<T> {
    a.each_ref().map(|x| s.mul_ref(x))
}

/// Whether every component is zero.
pub(crate) fn is_zero<T: Ring>(a: &Vector3<T>) -> bool {
    a.iter().all(T::is_zero)
}

/// `m v` for a row-major 3×3 matrix `m` acting on the column vector `v`.
pub(crate) fn mat_vec<T: Ring>(m: &[[T; 3]; 3], v: &Vector3<T>) -> Vector3<T> {
    m.each_ref().map(|row| dot(row, v))
}

/// The vector with its coefficients brought to one shared form ([`Ring::normalize_many`]).
pub(crate) fn normalized<T: Ring>(mut v: Vector3<T>) -> Vector3<T> {
    T::normalize_many(&mut v);
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_follow_the_right_hand_rule() {
        let (x, y, z) = ([1i64, 0, 0], [0i64, 1, 0], [0i64, 0, 1]);
        let f = |v: [i64; 3]| v.map(|c| c as f64);
        assert_eq!(cross(&f(x), &f(y)), f(z));
        assert_eq!(cross(&f(y), &f(z)), f(x));
        assert_eq!(dot(&f([1, 2, 3]), &f([4, -5, 6])), 12.0);
        assert_eq!(mat_vec(&[f(y), f(z), f(x)], &f([7, 8, 9])), f([8, 9, 7]));
        assert_eq!(sub(&add(&f(x), &f(y)), &f(y)), f(x));
        assert_eq!(scale(&2.0, &f(x)), f([2, 0, 0]));
        assert!(is_zero(&f([0, 0, 0])) && !is_zero(&f(z)));
    }
}
