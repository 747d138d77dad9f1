//! The examples of the crate-internal number helpers (correctly rounded ratios and multiples of
//! π, cosines in surds), as unit tests (they are not public, so they cannot be doctests).

#[test]
fn ratio_to_f64() {
    use crate::scalar::ratio_to_f64;
    use num_bigint::BigInt;
    assert_eq!(ratio_to_f64(&BigInt::from(1), &BigInt::from(3)), 1.0 / 3.0);
    // 2^-1074 is the smallest subnormal; a third of it rounds to zero.
    assert_eq!(
        ratio_to_f64(&BigInt::from(1), &(BigInt::from(3) << 1074u32)),
        0.0
    );
}

#[test]
#[allow(clippy::approx_constant)] // the literal is the point: π/3 correctly rounded
fn pi_fraction_to_f64() {
    use crate::scalar::pi_fraction_to_f64;
    assert_eq!(pi_fraction_to_f64(1, 1), std::f64::consts::PI);
    assert_eq!(pi_fraction_to_f64(1, 3), 1.0471975511965979); // not 1.0471975511965976
    assert_eq!(pi_fraction_to_f64(0, 7), 0.0);
}

#[test]
fn cos_pi_surd() -> crate::Result<()> {
    use crate::rational;
    use crate::scalar::trig::{SurdForm, cos_pi_surd};
    // cos(π/6) = √3/2
    assert_eq!(
        cos_pi_surd(1, 6)?,
        SurdForm::Value {
            rational: rational(0, 1),
            coefficient: rational(1, 2),
            radicand: 3
        }
    );
    assert_eq!(cos_pi_surd(1, 8)?, SurdForm::Needs("√(2 + √2)".to_string()));
    Ok(())
}
