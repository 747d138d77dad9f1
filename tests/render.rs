use exactdq::formula::{Layout, ToFormula, dual_quaternion_formula};
use exactdq::render::{ToLatex, ToPlain, latex, plain, text};
use exactdq::{Dual, DualQuaternion, Q3, Quaternion, Rational, rational};

// Golden strings for the LaTeX and plain-text renderings: the values of the paper's Example 1
// (typed in coefficient by coefficient, not computed) and the edge cases of the layout rules.
// Every expected LaTeX string is also parsed by KaTeX in strict mode ([`Katex`]).

/// The LaTeX expectations of one test: each is asserted equal to what was rendered, and when
/// the test ends (without failing) all of them go to KaTeX in strict mode, in one `node`
/// process, so that no golden string is a string KaTeX rejects.
#[derive(Default)]
struct Katex(Vec<String>);

impl Katex {
    /// Asserts `actual == expected` and keeps `expected` for KaTeX.
    #[track_caller]
    fn eq(&mut self, actual: impl AsRef<str>, expected: impl AsRef<str>) {
        assert_eq!(actual.as_ref(), expected.as_ref());
        self.0.push(expected.as_ref().to_owned());
    }
}

impl Drop for Katex {
    fn drop(&mut self) {
        if !std::thread::panicking() {
            crate::validators::check::katex_check(&self.0);
        }
    }
}

/// `a + b√3` from two fractions written as `(numerator, denominator)`.
fn s(a: (i64, i64), b: (i64, i64)) -> Q3 {
    Q3::new(rational(a.0, a.1), rational(b.0, b.1))
}

/// The rational `n/d` in ℚ(√3).
fn r(n: i64, d: i64) -> Q3 {
    s((n, d), (0, 1))
}

fn quat<T>([w, x, y, z]: [T; 4]) -> Quaternion<T> {
    Quaternion { w, x, y, z }
}

/// A dual quaternion from its real and dual quaternion coefficients `[1, i, j, k]`.
fn dq<T>(real: [T; 4], dual: [T; 4]) -> DualQuaternion<T> {
    DualQuaternion {
        real: quat(real),
        dual: quat(dual),
    }
}

fn zero4() -> [Q3; 4] {
    [r(0, 1), r(0, 1), r(0, 1), r(0, 1)]
}

/// α = α_t · α_r of Example 1.
fn alpha() -> DualQuaternion<Q3> {
    dq(
        [s((0, 1), (1, 2)), r(1, 6), r(1, 3), r(1, 3)],
        [
            r(3, 4),
            s((-1, 6), (-3, 4)),
            s((5, 12), (-1, 2)),
            s((-1, 3), (-1, 4)),
        ],
    )
}

/// α̃ of Example 1 (the combined conjugate r̄ − εd̄ of α).
fn alpha_tilde() -> DualQuaternion<Q3> {
    dq(
        [s((0, 1), (1, 2)), r(-1, 6), r(-1, 3), r(-1, 3)],
        [
            r(-3, 4),
            s((-1, 6), (-3, 4)),
            s((5, 12), (-1, 2)),
            s((-1, 3), (-1, 4)),
        ],
    )
}

/// ξ = 1 + 4εi + 2εj + 2εk, the point X = [4, 2, 2].
fn xi() -> DualQuaternion<Q3> {
    dq(
        [r(1, 1), r(0, 1), r(0, 1), r(0, 1)],
        [r(0, 1), r(4, 1), r(2, 1), r(2, 1)],
    )
}

/// ξ̃ = α ξ α̃, the moved point [−1/3, 1/3 + √3, 4/3 − √3].
fn xi_tilde() -> DualQuaternion<Q3> {
    dq(
        [r(1, 1), r(0, 1), r(0, 1), r(0, 1)],
        [r(0, 1), r(-1, 3), s((1, 3), (1, 1)), s((4, 3), (-1, 1))],
    )
}

/// α_t = 1 − 3/2 εi − εj − 1/2 εk, the translation by (−3, −2, −1).
fn alpha_t() -> DualQuaternion<Q3> {
    dq(
        [r(1, 1), r(0, 1), r(0, 1), r(0, 1)],
        [r(0, 1), r(-3, 2), r(-1, 1), r(-1, 2)],
    )
}

fn alpha_r() -> Quaternion<Q3> {
    quat([s((0, 1), (1, 2)), r(1, 6), r(1, 3), r(1, 3)])
}

fn alpha_r_bar() -> Quaternion<Q3> {
    quat([s((0, 1), (1, 2)), r(-1, 6), r(-1, 3), r(-1, 3)])
}

const ALPHA_LATEX: &str = r"\frac{\sqrt{3}}{2} + \frac{3}{4}\varepsilon + \left(\frac{1}{6} + \left(-\frac{1}{6} - \frac{3\sqrt{3}}{4}\right)\varepsilon\right) i + \left(\frac{1}{3} + \left(\frac{5}{12} - \frac{\sqrt{3}}{2}\right)\varepsilon\right) j + \left(\frac{1}{3} + \left(-\frac{1}{3} - \frac{\sqrt{3}}{4}\right)\varepsilon\right) k";

// ---- LaTeX: the paper's Example 1 -----------------------------------------------------------

#[test]
fn alpha_renders_exactly_as_in_the_paper() {
    let mut k = Katex::default();
    k.eq(latex(&alpha()), ALPHA_LATEX);
    k.eq(alpha().latex().to_string(), ALPHA_LATEX);
    k.eq(format!("{}", alpha().latex()), ALPHA_LATEX);
}

#[test]
fn alpha_tilde_renders_exactly_as_in_the_paper() {
    let mut k = Katex::default();
    k.eq(latex(&alpha_tilde()), r"\frac{\sqrt{3}}{2} - \frac{3}{4}\varepsilon + \left(-\frac{1}{6} + \left(-\frac{1}{6} - \frac{3\sqrt{3}}{4}\right)\varepsilon\right) i + \left(-\frac{1}{3} + \left(\frac{5}{12} - \frac{\sqrt{3}}{2}\right)\varepsilon\right) j + \left(-\frac{1}{3} + \left(-\frac{1}{3} - \frac{\sqrt{3}}{4}\right)\varepsilon\right) k");
}

#[test]
fn xi_renders_as_in_the_paper() {
    let mut k = Katex::default();
    k.eq(
        latex(&xi()),
        r"1 + 4\varepsilon i + 2\varepsilon j + 2\varepsilon k",
    );
}

#[test]
fn xi_tilde_folds_the_single_negative_term() {
    let mut k = Katex::default();
    // The paper prints `1 + \left(-\frac{1}{3}\varepsilon\right) i + \left(\left(\frac{1}{3} +
    // \sqrt{3}\right)\varepsilon\right) j + …`; a single-term coefficient is not wrapped.
    k.eq(latex(&xi_tilde()), r"1 - \frac{1}{3}\varepsilon i + \left(\frac{1}{3} + \sqrt{3}\right)\varepsilon j + \left(\frac{4}{3} - \sqrt{3}\right)\varepsilon k");
}

#[test]
fn alpha_t_renders_as_in_the_paper() {
    let mut k = Katex::default();
    k.eq(
        latex(&alpha_t()),
        r"1 - \frac{3}{2}\varepsilon i - \varepsilon j - \frac{1}{2}\varepsilon k",
    );
}

#[test]
fn alpha_r_and_its_conjugate_render_as_in_the_paper() {
    let mut k = Katex::default();
    let expected = r"\frac{\sqrt{3}}{2} + \frac{1}{6} i + \frac{1}{3} j + \frac{1}{3} k";
    k.eq(latex(&alpha_r()), expected);
    // The same value as a dual quaternion with a zero dual part.
    let as_dq = DualQuaternion {
        real: alpha_r(),
        dual: quat(zero4()),
    };
    k.eq(latex(&as_dq), expected);
    k.eq(
        latex(&alpha_r_bar()),
        r"\frac{\sqrt{3}}{2} - \frac{1}{6} i - \frac{1}{3} j - \frac{1}{3} k",
    );
}

#[test]
fn computed_values_render_as_in_the_paper() {
    let mut k = Katex::default();
    // α = α_t · α_r and ξ̃ = α ξ α̃, computed by the algebra, render as typed in above.
    let alpha_r = DualQuaternion {
        real: alpha_r(),
        dual: quat(zero4()),
    };
    let alpha = &alpha_t() * &alpha_r;
    k.eq(latex(&alpha), ALPHA_LATEX);
    let alpha_tilde = alpha.conjugate_combined();
    k.eq(latex(&alpha_tilde), latex(&self::alpha_tilde()));
    k.eq(
        latex(&(&(&alpha * &xi()) * &alpha_tilde)),
        latex(&xi_tilde()),
    );
}

// ---- LaTeX: edge cases ----------------------------------------------------------------------

#[test]
fn zero_one_and_pure_epsilon() {
    let mut k = Katex::default();
    let one = dq([r(1, 1), r(0, 1), r(0, 1), r(0, 1)], zero4());
    let eps = dq(zero4(), [r(1, 1), r(0, 1), r(0, 1), r(0, 1)]);
    let minus_eps = dq(zero4(), [r(-1, 1), r(0, 1), r(0, 1), r(0, 1)]);
    k.eq(latex(&dq(zero4(), zero4())), "0");
    k.eq(latex(&quat(zero4())), "0");
    k.eq(latex(&one), "1");
    k.eq(latex(&eps), r"\varepsilon");
    k.eq(latex(&minus_eps), r"-\varepsilon");
    k.eq(
        latex(&Dual {
            real: r(0, 1),
            dual: r(1, 1),
        }),
        r"\varepsilon",
    );
    k.eq(latex(&r(0, 1)), "0");
    k.eq(latex(&rational(0, 1)), "0");
}

#[test]
fn unit_coefficients_are_omitted() {
    let mut k = Katex::default();
    let units = dq(
        [r(0, 1), r(1, 1), r(-1, 1), r(0, 1)],
        [r(0, 1), r(0, 1), r(0, 1), r(1, 1)],
    );
    k.eq(latex(&units), r"i - j + \varepsilon k");
    assert_eq!(plain(&units), "i - j + eps*k");
}

#[test]
fn negative_leading_terms() {
    let mut k = Katex::default();
    let minus_alpha_r = quat([s((0, 1), (-1, 2)), r(-1, 6), r(-1, 3), r(-1, 3)]);
    k.eq(
        latex(&minus_alpha_r),
        r"-\frac{\sqrt{3}}{2} - \frac{1}{6} i - \frac{1}{3} j - \frac{1}{3} k",
    );
    // Leading dual scalar part with both parts negative.
    let lead = dq(
        [r(-1, 2), r(0, 1), r(0, 1), r(1, 1)],
        [s((0, 1), (-1, 1)), r(0, 1), r(0, 1), r(0, 1)],
    );
    k.eq(latex(&lead), r"-\frac{1}{2} - \sqrt{3}\varepsilon + k");
    // No scalar part: the first unit term leads, with its sign.
    let first_i = dq(zero4(), [r(0, 1), r(-2, 1), r(0, 1), r(0, 1)]);
    k.eq(latex(&first_i), r"-2\varepsilon i");
    let first_sum = dq(
        [r(0, 1), r(-1, 6), r(0, 1), r(0, 1)],
        [r(0, 1), s((-1, 6), (-3, 4)), r(0, 1), r(0, 1)],
    );
    k.eq(
        latex(&first_sum),
        r"\left(-\frac{1}{6} + \left(-\frac{1}{6} - \frac{3\sqrt{3}}{4}\right)\varepsilon\right) i",
    );
    k.eq(latex(&s((0, 1), (-3, 4))), r"-\frac{3\sqrt{3}}{4}");
    k.eq(latex(&s((-4, 3), (1, 1))), r"-\frac{4}{3} + \sqrt{3}");
}

#[test]
fn surd_only_and_mixed_coefficients() {
    let mut k = Katex::default();
    let q = quat([
        s((0, 1), (1, 1)),
        s((0, 1), (2, 1)),
        s((0, 1), (-3, 2)),
        s((2, 1), (1, 1)),
    ]);
    k.eq(
        latex(&q),
        r"\sqrt{3} + 2\sqrt{3} i - \frac{3\sqrt{3}}{2} j + \left(2 + \sqrt{3}\right) k",
    );
}

#[test]
fn dual_numbers() {
    let mut k = Katex::default();
    let a = Dual {
        real: r(1, 6),
        dual: s((-1, 6), (-3, 4)),
    };
    k.eq(
        latex(&a),
        r"\frac{1}{6} + \left(-\frac{1}{6} - \frac{3\sqrt{3}}{4}\right)\varepsilon",
    );
    let b = Dual {
        real: rational(-2, 1),
        dual: rational(-1, 3),
    };
    k.eq(latex(&b), r"-2 - \frac{1}{3}\varepsilon");
    assert_eq!(b.to_string(), "-2 - 1/3*eps");
}

#[test]
fn other_dual_quaternion_layouts() {
    let mut k = Katex::default();
    k.eq(
        latex(&dual_quaternion_formula(&alpha_t(), Layout::Terms)),
        r"1 - \frac{3}{2}\varepsilon i - \varepsilon j - \frac{1}{2}\varepsilon k",
    );
    k.eq(latex(&dual_quaternion_formula(&alpha(), Layout::Terms)), r"\frac{\sqrt{3}}{2} + \frac{1}{6} i + \frac{1}{3} j + \frac{1}{3} k + \frac{3}{4}\varepsilon + \left(-\frac{1}{6} - \frac{3\sqrt{3}}{4}\right)\varepsilon i + \left(\frac{5}{12} - \frac{\sqrt{3}}{2}\right)\varepsilon j + \left(-\frac{1}{3} - \frac{\sqrt{3}}{4}\right)\varepsilon k");
    k.eq(
        latex(&dual_quaternion_formula(&alpha_t(), Layout::Parts)),
        r"1 + \varepsilon\left(-\frac{3}{2} i - j - \frac{1}{2} k\right)",
    );
    assert_eq!(
        plain(&dual_quaternion_formula(&alpha_t(), Layout::Parts)),
        "1 + eps*(-3/2*i - j - 1/2*k)"
    );
    k.eq(
        latex(&dual_quaternion_formula(&alpha(), Layout::Paper)),
        ALPHA_LATEX,
    );
}

// ---- f64 ------------------------------------------------------------------------------------

#[test]
fn f64_values_as_shortest_decimals() {
    let mut k = Katex::default();
    let alpha_f64 = dq(
        [
            0.8660254037844386,
            0.16666666666666666,
            0.3333333333333333,
            0.3333333333333333,
        ],
        [
            0.75,
            -1.4657047723433247,
            -0.4493587371177719,
            -0.7663460352255527,
        ],
    );
    k.eq(latex(&alpha_f64), r"0.8660254037844386 + 0.75\varepsilon + \left(0.16666666666666666 - 1.4657047723433247\varepsilon\right) i + \left(0.3333333333333333 - 0.4493587371177719\varepsilon\right) j + \left(0.3333333333333333 - 0.7663460352255527\varepsilon\right) k");
    assert_eq!(
        plain(&alpha_f64),
        "0.8660254037844386 + 0.75*eps + (0.16666666666666666 - 1.4657047723433247*eps)*i + (0.3333333333333333 - 0.4493587371177719*eps)*j + (0.3333333333333333 - 0.7663460352255527*eps)*k"
    );
    let xi_f64 = dq([1.0, 0.0, -0.0, 0.0], [0.0, 4.0, 2.0, 2.0]);
    k.eq(
        latex(&xi_f64),
        r"1 + 4\varepsilon i + 2\varepsilon j + 2\varepsilon k",
    );
    assert_eq!(xi_f64.to_string(), "1 + 4*eps*i + 2*eps*j + 2*eps*k");
    let q = quat([-0.5, 1.0, -1.0, 1e-7]);
    k.eq(latex(&q), r"-0.5 + i - j + 1 \times 10^{-7} k");
    assert_eq!(q.to_string(), "-0.5 + i - j + 1e-7*k");
    assert_eq!(text(&q), "−0.5 + i − j + 1e-7 k");
    // the bounds of the plain decimals: 0.00001 and 9999999999999998 (integral) stay as they are
    k.eq(latex(&0.00001_f64), "0.00001");
    k.eq(latex(&9_999_999_999_999_998.0_f64), "9999999999999998");
    k.eq(latex(&1e16_f64), r"1 \times 10^{16}");
}

#[test]
fn extreme_f64_values_have_an_exponent_and_keep_every_digit() {
    let mut k = Katex::default();
    // not a 300-digit decimal: the shortest digits that round-trip, with an exponent
    for (x, latex_form, text_form) in [
        (1e-300, r"1 \times 10^{-300}", "1e-300"),
        (1.2e-300, r"1.2 \times 10^{-300}", "1.2e-300"),
        (-1.2e300, r"-1.2 \times 10^{300}", "−1.2e300"),
        (
            f64::MAX,
            r"1.7976931348623157 \times 10^{308}",
            "1.7976931348623157e308",
        ),
        (
            f64::MIN_POSITIVE,
            r"2.2250738585072014 \times 10^{-308}",
            "2.2250738585072014e-308",
        ),
        (5e-324, r"5 \times 10^{-324}", "5e-324"),
        (
            9.999999999999999e-6,
            r"9.999999999999999 \times 10^{-6}",
            "9.999999999999999e-6",
        ),
        (0.1 + 0.2, "0.30000000000000004", "0.30000000000000004"),
    ] {
        k.eq(latex(&x), latex_form);
        assert_eq!(text(&x), text_form);
        // the plain syntax reads back to the same f64
        let plain_form = plain(&x);
        let back: f64 = plain_form
            .parse()
            .expect("a plain f64 parses as a Rust f64");
        assert_eq!(back, x, "{plain_form}");
    }
    // as a coefficient, and as the base of a power (parenthesised: no double superscript)
    let dq_small = dq([0.5, 1e-300, 0.0, 0.0], [0.0, 0.0, 0.0, -3e20]);
    k.eq(
        latex(&dq_small),
        r"0.5 + 1 \times 10^{-300} i - 3 \times 10^{20}\varepsilon k",
    );
    assert_eq!(plain(&dq_small), "0.5 + 1e-300*i - 3e20*eps*k");
    let power =
        exactdq::formula::Formula::pow(1e-300_f64.to_formula(), exactdq::formula::Formula::int(2));
    k.eq(latex(&power), r"\left(1 \times 10^{-300}\right)^2");
    k.eq(latex(&0.0_f64), "0");
    k.eq(latex(&-2.25_f64), "-2.25");
    assert_eq!((-2.25_f64).plain().to_string(), "-2.25");
}

// ---- plain text -----------------------------------------------------------------------------

#[test]
fn plain_text_of_example_1() {
    let alpha_plain = "sqrt(3)/2 + 3/4*eps + (1/6 + (-1/6 - 3*sqrt(3)/4)*eps)*i + (1/3 + (5/12 - sqrt(3)/2)*eps)*j + (1/3 + (-1/3 - sqrt(3)/4)*eps)*k";
    assert_eq!(plain(&alpha()), alpha_plain);
    assert_eq!(alpha().to_string(), alpha_plain);
    assert_eq!(alpha().plain().to_string(), alpha_plain);
    assert_eq!(
        alpha_tilde().to_string(),
        "sqrt(3)/2 - 3/4*eps + (-1/6 + (-1/6 - 3*sqrt(3)/4)*eps)*i + (-1/3 + (5/12 - sqrt(3)/2)*eps)*j + (-1/3 + (-1/3 - sqrt(3)/4)*eps)*k"
    );
    assert_eq!(xi().to_string(), "1 + 4*eps*i + 2*eps*j + 2*eps*k");
    assert_eq!(
        xi_tilde().to_string(),
        "1 - 1/3*eps*i + (1/3 + sqrt(3))*eps*j + (4/3 - sqrt(3))*eps*k"
    );
    assert_eq!(alpha_t().to_string(), "1 - 3/2*eps*i - eps*j - 1/2*eps*k");
    assert_eq!(alpha_r().to_string(), "sqrt(3)/2 + 1/6*i + 1/3*j + 1/3*k");
    assert_eq!(
        alpha_r_bar().to_string(),
        "sqrt(3)/2 - 1/6*i - 1/3*j - 1/3*k"
    );
}

#[test]
fn plain_text_of_scalars() {
    assert_eq!(s((1, 3), (1, 1)).to_string(), "1/3 + sqrt(3)");
    assert_eq!(s((4, 3), (-1, 1)).to_string(), "4/3 - sqrt(3)");
    assert_eq!(s((0, 1), (-3, 4)).to_string(), "-3*sqrt(3)/4");
    assert_eq!(s((0, 1), (1, 2)).to_string(), "sqrt(3)/2");
    assert_eq!(s((0, 1), (0, 1)).to_string(), "0");
    assert_eq!(s((-7, 2), (0, 1)).to_string(), "-7/2");
    // Rational's own Display and the plain renderer agree.
    let q: Rational = rational(-3, 4);
    assert_eq!(plain(&q), q.to_string());
    assert_eq!(plain(&rational(5, 1)), "5");
}

#[test]
fn plain_text_of_zero_one_and_epsilon() {
    assert_eq!(dq(zero4(), zero4()).to_string(), "0");
    assert_eq!(
        dq([r(1, 1), r(0, 1), r(0, 1), r(0, 1)], zero4()).to_string(),
        "1"
    );
    assert_eq!(
        dq(zero4(), [r(1, 1), r(0, 1), r(0, 1), r(0, 1)]).to_string(),
        "eps"
    );
    assert_eq!(
        Dual {
            real: r(0, 1),
            dual: r(-1, 1)
        }
        .to_string(),
        "-eps"
    );
}

#[test]
fn accents_over_long_names_span_them() {
    use exactdq::formula::{Accent, Formula, Symbol};
    let mut k = Katex::default();
    let over = |a: Accent, name: &str| latex(&Formula::accent(a, Formula::sym(Symbol::user(name))));
    k.eq(over(Accent::Hat, "u"), r"\hat{u}");
    k.eq(
        over(Accent::Hat, "shoulder"),
        r"\widehat{\mathrm{shoulder}}",
    );
    k.eq(over(Accent::Tilde, "ab"), r"\widetilde{\mathrm{ab}}");
    k.eq(over(Accent::Bar, "world"), r"\overline{\mathrm{world}}");
    k.eq(
        over(Accent::Tilde, r"}\end{document}"),
        r"\widetilde{\mathrm{\}\backslash{}end\{document\}}}",
    );
}
