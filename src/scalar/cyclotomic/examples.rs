//! The examples of the crate-internal cyclotomic arithmetic, as unit tests (the module is not
//! public, so they cannot be doctests).

#[test]
fn dickson() {
    use crate::scalar::cyclotomic::{dickson, int_poly};
    assert_eq!(dickson(3), int_poly(&[0, -3, 0, 1])); // 2cos 3t = (2cos t)³ − 3·2cos t
}

#[test]
fn psi() {
    use crate::scalar::cyclotomic::{int_poly, psi};
    // 2cos(2π/7) is a root of x³ + x² − 2x − 1 (so c = cos(2π/7) of 8c³ + 4c² − 4c − 1)
    assert_eq!(psi(7), int_poly(&[-1, -2, 1, 1]));
    assert_eq!(psi(5), int_poly(&[-1, 1, 1]));
}

#[test]
fn real_cyclotomic_try_shared() -> crate::Result<()> {
    use crate::scalar::cyclotomic::RealCyclotomic;
    assert_eq!(RealCyclotomic::try_shared(7)?.degree(), 3);
    assert!(RealCyclotomic::try_shared(65537).is_err()); // degree 32768
    Ok(())
}

#[test]
fn real_cyclotomic_two_cos() {
    use crate::scalar::cyclotomic::{RealCyclotomic, int_poly};
    let f = RealCyclotomic::new(7);
    // 2cos(4π/7) = θ² − 2, 2cos(6π/7) = −θ² − θ + 1 (mod θ³ + θ² − 2θ − 1)
    assert_eq!(f.two_cos(2), int_poly(&[-2, 0, 1]));
    assert_eq!(f.two_cos(3), int_poly(&[1, -1, -1]));
}

#[test]
fn real_cyclotomic_sqrt_int() {
    use crate::scalar::cyclotomic::{RealCyclotomic, int_poly};
    let f = RealCyclotomic::new(5);
    let r = f.sqrt_int(5).unwrap();
    assert_eq!(r, int_poly(&[1, 2])); // √5 = 1 + 2θ_5 = 1 + 4cos(2π/5)
    assert_eq!(f.mul(&r, &r), int_poly(&[5]));
    assert_eq!(f.sqrt_int(2), None); // the conductor of ℚ(√2) is 8
}

#[test]
fn real_cyclotomic_quadratic_subfields() {
    use crate::scalar::cyclotomic::RealCyclotomic;
    let f = RealCyclotomic::new(24); // ℚ(cos(π/12)) = ℚ(√2, √3)
    let ms: Vec<u64> = f.quadratic_subfields().iter().map(|(m, _)| *m).collect();
    assert_eq!(ms, [2, 3, 6]);
}

#[test]
fn conductor() {
    use crate::scalar::cyclotomic::conductor;
    assert_eq!(conductor(5), Some(5)); // √5 ∈ ℚ(ζ_5)
    assert_eq!(conductor(3), Some(12)); // √3 = 2cos(π/6)
    assert_eq!(conductor(2), Some(8)); // √2 = 2cos(π/4)
    assert_eq!(conductor(12), None); // not square-free
}

#[test]
fn is_constructible() {
    use crate::scalar::cyclotomic::is_constructible;
    assert!(is_constructible(17) && is_constructible(15) && is_constructible(48));
    assert!(!is_constructible(7) && !is_constructible(9));
}
