use super::*;
use crate::scalar::rational;

fn cos(p: i64, q: i64) -> Real {
    Real::cos_pi(p, q).unwrap()
}

fn sin(p: i64, q: i64) -> Real {
    Real::sin_pi(p, q).unwrap()
}

/// The value the terms stand for, rebuilt with the library's own cos and sin.
fn rebuild(terms: &[AngleTerm], angles: &[(i64, i64)]) -> Real {
    let mut sum = Real::from(0);
    for t in terms {
        let mut x = Real::from(t.coefficient.clone());
        if t.surd != 1 {
            x *= Real::sqrt_of(t.surd as i64);
        }
        for pw in &t.powers {
            let (p, q) = angles[pw.angle];
            for _ in 0..pw.cos {
                x *= cos(p, q);
            }
            for _ in 0..pw.sin {
                x *= sin(p, q);
            }
        }
        sum += x;
    }
    sum
}

#[test]
fn a_double_angle_is_the_angle_itself() {
    // cos(π/9) and sin(π/9) computed from π/18 (the half angle of a rotation by 20°)
    let (c, s) = (cos(1, 18), sin(1, 18));
    let x = Real::from(2) * &c * &c - Real::from(1);
    let y = Real::from(2) * &c * &s;
    let angles = [(1, 9)];
    let tx = x.in_angles(&angles).unwrap();
    let ty = y.in_angles(&angles).unwrap();
    assert_eq!(tx.len(), 1);
    assert_eq!(
        tx[0].powers,
        vec![AnglePower {
            angle: 0,
            cos: 1,
            sin: 0
        }]
    );
    assert_eq!(ty.len(), 1);
    assert_eq!(
        ty[0].powers,
        vec![AnglePower {
            angle: 0,
            cos: 0,
            sin: 1
        }]
    );
    assert_eq!(ty[0].coefficient, rational(1, 1));
}

#[test]
fn an_affine_combination_is_found_with_its_coefficients() {
    // 2 − 18/5·cos(23π/180) − 7/10·sin(23π/180)
    let angles = [(23, 180)];
    let x = Real::from(2)
        - Real::from(rational(18, 5)) * cos(23, 180)
        - Real::from(rational(7, 10)) * sin(23, 180);
    let t = x.in_angles(&angles).unwrap();
    assert_eq!(t.len(), 3);
    assert_eq!(t[0].coefficient, rational(2, 1));
    assert_eq!(t[1].coefficient, rational(-18, 5));
    assert_eq!(t[2].coefficient, rational(-7, 10));
    assert_eq!(rebuild(&t, &angles), x);
}

#[test]
fn surds_and_products_of_two_angles() {
    let angles = [(23, 180), (37, 180)];
    let x = Real::sqrt_of(14) * cos(23, 180) * sin(37, 180) + Real::from(rational(1, 3));
    let t = x.in_angles(&angles).unwrap();
    assert_eq!(rebuild(&t, &angles), x);
    assert!(t.iter().all(|t| t.degree() <= 2), "{t:?}");
}

#[test]
fn radicals_and_rationals_keep_their_form() {
    assert!(Real::sqrt_of(2).in_angles(&[(1, 9)]).is_none());
    assert!(Real::from(3).in_angles(&[(1, 9)]).is_none());
    // a constructible angle is no generator
    assert!(cos(1, 7).in_angles(&[(1, 3)]).is_none());
}

#[test]
fn a_value_outside_the_angles_has_no_form() {
    // cos(π/7) is no polynomial in cos(π/9), sin(π/9): they do not lie in one field
    assert!(cos(1, 7).in_angles(&[(1, 9)]).is_none());
}

#[test]
fn the_form_is_the_same_whatever_route_made_the_value() {
    let angles = [(1, 9)];
    let a = cos(1, 9) * cos(1, 9);
    let c = cos(1, 18);
    let b = (Real::from(2) * &c * &c - Real::from(1)).pow_like_square();
    assert_eq!(a, b);
    assert_eq!(a.in_angles(&angles), b.in_angles(&angles));
}

trait Square {
    fn pow_like_square(self) -> Self;
}

impl Square for Real {
    fn pow_like_square(self) -> Self {
        &self * &self
    }
}

#[test]
fn a_half_angle_and_a_root_of_the_axis() {
    // the field ℚ(2cos(2π/720), √7) (degree 192) was made under a raised limit; writing its
    // values does not need it raised again
    let limits = crate::scalar::Limits {
        max_degree: 256,
        ..Default::default()
    };
    let x = crate::scalar::Limits::with(limits, || {
        Real::sqrt_of(14) * sin(23, 360) + Real::sqrt_of(7) * sin(23, 180)
    });
    assert_eq!(x.degree(), 192);
    let angles = [(23, 180), (23, 360)];
    let t = x.in_angles(&angles).unwrap();
    assert_eq!(t.len(), 2, "{t:?}");
    assert_eq!(
        crate::scalar::Limits::with(limits, || rebuild(&t, &angles)),
        x
    );
}
