//! The examples of the crate-internal polynomial functions, as unit tests (the module is not
//! public, so they cannot be doctests).

#[test]
fn compositum() {
    use crate::scalar::poly::{Poly, compositum, real_root_intervals};
    let f = Poly::from_ints(&[-2, 0, 1]); // √2
    let g = Poly::from_ints(&[-3, 0, 1]); // √3
    let (rf, rg) = (
        real_root_intervals(&f)[1].clone(),
        real_root_intervals(&g)[1].clone(),
    );
    let c = compositum(&f, &rf, &g, &rg).unwrap();
    assert_eq!(c.poly, Poly::from_ints(&[1, 0, -10, 0, 1])); // γ = √2 + √3
    // α = (γ³ − 9γ)/2 = √2.
    assert_eq!(
        (&c.alpha * &c.alpha).rem(&c.poly).unwrap(),
        Poly::from_ints(&[2])
    );
}

#[test]
fn factor() {
    use crate::scalar::poly::{Poly, factor};
    // x⁴ + 4 = (x² − 2x + 2)(x² + 2x + 2)
    let f = factor(&Poly::from_ints(&[4, 0, 0, 0, 1])).unwrap();
    assert_eq!(
        f,
        vec![
            (Poly::from_ints(&[2, -2, 1]), 1),
            (Poly::from_ints(&[2, 2, 1]), 1)
        ]
    );
    // 2(x³ − 2)(x² − 3)²
    let g = Poly::from_ints(&[-2, 0, 0, 1]) * Poly::from_ints(&[-3, 0, 1]).pow(2);
    let g = g.scale(&num_rational::BigRational::from_integer(2.into()));
    let f = factor(&g).unwrap();
    assert_eq!(
        f,
        vec![
            (Poly::from_ints(&[-3, 0, 1]), 2),
            (Poly::from_ints(&[-2, 0, 0, 1]), 1)
        ]
    );
}

#[test]
fn is_irreducible() {
    use crate::scalar::poly::{Poly, is_irreducible};
    assert!(is_irreducible(&Poly::from_ints(&[1, 0, -10, 0, 1])).unwrap()); // x⁴ − 10x² + 1
    assert!(!is_irreducible(&Poly::from_ints(&[4, 0, 0, 0, 1])).unwrap()); // x⁴ + 4
}

#[test]
fn sign_at() {
    use crate::scalar::poly::{Poly, sign_at};
    use num_rational::BigRational;
    use std::cmp::Ordering;
    let p = Poly::from_ints(&[-2, 0, 1]); // x² − 2
    assert_eq!(
        sign_at(&p, &BigRational::new(7.into(), 5.into())),
        Ordering::Less
    );
    assert_eq!(
        sign_at(&p, &BigRational::new(3.into(), 2.into())),
        Ordering::Greater
    );
}

#[test]
fn real_root_intervals() {
    use crate::scalar::poly::{Poly, real_root_intervals};
    use num_rational::BigRational;
    let p = Poly::from_ints(&[2, 0, -3, 0, 1]); // (x² − 1)(x² − 2)
    let roots = real_root_intervals(&p);
    assert_eq!(roots.len(), 4);
    let one = BigRational::from_integer(1.into());
    assert!(roots.iter().any(|r| r.is_exact() && r.lo == one));
    assert!(&roots[3].lo * &roots[3].lo < BigRational::from_integer(2.into()));
}

#[test]
fn count_real_roots() {
    use crate::scalar::poly::{Poly, count_real_roots};
    assert_eq!(count_real_roots(&Poly::from_ints(&[-2, 0, 0, 1])), 1); // x³ − 2
    assert_eq!(count_real_roots(&Poly::from_ints(&[1, 0, 1])), 0); // x² + 1
}

#[test]
fn refine() {
    use crate::scalar::poly::{Poly, real_root_intervals, refine};
    use num_rational::BigRational;
    let p = Poly::from_ints(&[-2, 0, 1]); // x² − 2
    let r = &real_root_intervals(&p)[1];
    let w = BigRational::new(1.into(), 1000000.into());
    let s = refine(&p, r, &w);
    assert!(s.width() <= w);
    assert!(&s.lo * &s.lo < BigRational::from_integer(2.into()));
    assert!(&s.hi * &s.hi > BigRational::from_integer(2.into()));
}

#[test]
fn sqrt_mod() {
    use crate::scalar::poly::{Poly, sqrt_mod};
    // In ℚ(θ), θ² = 2: √(3 + 2θ) = ±(1 + θ), and θ itself is not a square.
    let f = Poly::from_ints(&[-2, 0, 1]);
    let y = sqrt_mod(&f, &Poly::from_ints(&[3, 2])).unwrap().unwrap();
    assert!(y == Poly::from_ints(&[1, 1]) || y == Poly::from_ints(&[-1, -1]));
    assert_eq!(sqrt_mod(&f, &Poly::x()).unwrap(), None);
    // 2 is a square in ℚ(√2) but 3 is not.
    assert!(sqrt_mod(&f, &Poly::from_ints(&[2])).unwrap().is_some());
    assert_eq!(sqrt_mod(&f, &Poly::from_ints(&[3])).unwrap(), None);
}
