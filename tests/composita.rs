//! Composita of real cyclotomic fields at their true degree: ℚ(cos 2π/7)·ℚ(cos 2π/9) has
//! degree 9 (not the 18 of ℚ(cos 2π/63)), the product of cos(π/7), cos(π/9), cos(π/11) lives
//! in a field of degree 45 (not 180); the degree is known before anything is built, so a
//! refusal names it at once; the same number reached through different fields is equal.

use exactdq::{Error, Limit, Limits, Real, ToF64};

use crate::verify::exactdq_with_input;

fn cos_pi(p: i64, q: i64) -> Real {
    Real::cos_pi(p, q).unwrap()
}

/// The limits with a degree bound of `n` (the default of this version may be lower or higher).
fn degree(n: usize) -> Limits {
    Limits {
        max_degree: n,
        ..Limits::current()
    }
}

fn close(x: &Real, want: f64) {
    let got = x.to_f64();
    assert!(
        (got - want).abs() < 1e-12 * want.abs().max(1.0),
        "{got} vs {want}"
    );
}

#[test]
fn products_of_cosines_of_coprime_conductors_have_the_product_degree() {
    Limits::with(degree(256), || {
        let (c7, c9, c11) = (cos_pi(1, 7), cos_pi(1, 9), cos_pi(1, 11));
        let p2 = &c7 * &c9;
        assert_eq!(p2.degree(), 9);
        assert_eq!(p2.field_description(), "ℚ(2cos(2π/7), 2cos(2π/9))");
        let p3 = &p2 * &c11;
        assert_eq!(p3.degree(), 45);
        assert_eq!(
            p3.field_description(),
            "ℚ(2cos(2π/7), 2cos(2π/9), 2cos(2π/11))"
        );
        use std::f64::consts::PI;
        close(&p2, (PI / 7.0).cos() * (PI / 9.0).cos());
        close(&p3, (PI / 7.0).cos() * (PI / 9.0).cos() * (PI / 11.0).cos());
        // the order of the products does not matter: the same field, the same value
        let other = &(&c11 * &c7) * &c9;
        assert_eq!(other.field_description(), p3.field_description());
        assert_eq!(other, p3);
        // the product generates ℚ(θ_7, θ_9): its minimal polynomial has degree 9
        assert_eq!(p2.minimal_polynomial().unwrap().degree(), Some(9));
    });
}

#[test]
fn a_sum_of_three_cosines_has_degree_90() {
    Limits::with(degree(256), || {
        let s = &(&cos_pi(2, 7) + &cos_pi(2, 11)) + &cos_pi(2, 13);
        assert_eq!(s.degree(), 90);
        use std::f64::consts::TAU;
        close(
            &s,
            (TAU / 7.0).cos() + (TAU / 11.0).cos() + (TAU / 13.0).cos(),
        );
        // and the parts come back out exactly
        assert_eq!(&(&s - &cos_pi(2, 13)) - &cos_pi(2, 11), cos_pi(2, 7));
    });
}

/// 2 cos a cos b = cos(a + b) + cos(a − b): the left side in ℚ(θ_7, θ_9), the right in
/// ℚ(θ_63), which contains it — they meet there, the primitive element's image read from its
/// parts.
#[test]
fn products_equal_sums_of_cosines_through_the_containing_cyclotomic_field() {
    Limits::with(degree(256), || {
        let left = &cos_pi(1, 7) * &cos_pi(1, 9);
        let right = (&cos_pi(16, 63) + &cos_pi(2, 63)) * Real::rational(1, 2);
        assert_eq!(right.field_description(), "ℚ(2cos(2π/63))");
        assert_eq!(left, right);
        assert_eq!((&left - &right).degree(), 18);
        // ℚ(θ_7, θ_9) meeting ℚ(θ_21) is ℚ(θ_63) again
        let t = &left * &cos_pi(2, 21);
        assert_eq!(t.field_description(), "ℚ(2cos(2π/63))");
        // cos a cos b cos c as a sum of four cosines of ℚ(θ_693), degree 180
        let (a, b, c) = (99, 77, 63); // π/7, π/9, π/11 in 693rds of π
        let sum = [(1, 1), (1, -1), (-1, 1), (-1, -1)]
            .iter()
            .map(|&(s, t)| cos_pi(a + s * b + t * c, 693))
            .fold(Real::from(0), |acc, x| acc + x);
        let product = &(&cos_pi(1, 7) * &cos_pi(1, 9)) * &cos_pi(1, 11);
        assert_eq!(product.degree(), 45);
        assert_eq!(sum.degree(), 180);
        assert_eq!(product, sum * Real::rational(1, 4));
    });
}

/// The degree is known from the conductors before any resultant or factoring: past the limit
/// the refusal names the degree the compositum needs (45), not the lcm's (180).
#[test]
fn a_refusal_names_the_true_degree() {
    let p2 = Limits::with(degree(256), || &cos_pi(1, 7) * &cos_pi(1, 9));
    let c11 = cos_pi(1, 11);
    let e = Limits::with(degree(44), || (&p2 * &c11).check()).unwrap_err();
    let Error::LimitExceeded {
        limit,
        field,
        value,
        ..
    } = e.root()
    else {
        panic!("{e}");
    };
    assert_eq!(
        *limit,
        Limit::Degree {
            needed: Some(45),
            max: 44
        }
    );
    assert_eq!(field, "ℚ(2cos(2π/7), 2cos(2π/9), 2cos(2π/11))");
    assert!(value.contains("ℚ(2cos(2π/7), 2cos(2π/9))"), "{value}");
    assert!(e.to_string().contains("needs degree 45"), "{e}");
    // and at 45 it is built
    let ok = Limits::with(degree(45), || &p2 * &c11);
    assert_eq!(ok.degree(), 45);
}

/// Square roots of rationals over a compositum: √2 is not in ℚ(θ_7, θ_9) (odd degree), so the
/// field doubles; the square root of the product itself is a new generator.
#[test]
fn square_roots_over_a_compositum() {
    Limits::with(degree(256), || {
        let p2 = &cos_pi(1, 7) * &cos_pi(1, 9);
        let x = &Real::sqrt_of(2) * &p2;
        assert_eq!(x.degree(), 18);
        assert_eq!(&x * &x, Real::from(2) * &p2 * &p2);
        let y = p2.sqrt().unwrap();
        assert_eq!(y.degree(), 18);
        assert_eq!(&y * &y, p2);
        use std::f64::consts::PI;
        close(&y, ((PI / 7.0).cos() * (PI / 9.0).cos()).sqrt());
        // √13 lies in ℚ(θ_13) ⊂ ℚ(θ_7, θ_13): no new generator
        let z = &(&cos_pi(2, 7) * &cos_pi(2, 13)) * &Real::sqrt_of(13);
        assert_eq!(z.degree(), 18);
        // and √7 does not lie in ℚ(θ_7, θ_13) (its conductor is 28)
        let w = &(&cos_pi(2, 7) * &cos_pi(2, 13)) * &Real::sqrt_of(7);
        assert_eq!(w.degree(), 36);
    });
}

fn exactdq(args: &[&str]) -> (i32, String, String) {
    exactdq_with_input(args, "")
}

/// Through the binary: the product is printed, and the printed text reads back to the same
/// number; below the degree it needs, the refusal says which.
#[test]
fn the_cli_evaluates_the_product_at_its_true_degree() {
    let expr = "cos(pi/7)*cos(pi/9)*cos(pi/11)";
    let (code, out, err) = exactdq(&["eval", expr, "--max-degree", "256"]);
    assert_eq!((code, err.as_str()), (0, ""), "{out}");
    let back = format!("({}) - ({expr})", out.trim_end());
    let (code, out, err) = exactdq(&["eval", &back, "--max-degree", "256"]);
    assert_eq!((code, out.trim_end(), err.as_str()), (0, "0", ""));
    let (code, out, err) = exactdq(&["eval", expr, "--max-degree", "44"]);
    assert_ne!(code, 0, "{out}");
    assert!(
        err.contains("in ℚ(2cos(2π/7), 2cos(2π/9), 2cos(2π/11)) needs degree 45"),
        "{err}"
    );
}
