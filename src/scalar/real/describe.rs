//! Short plain-text forms of values and fields for error messages and `Debug` (rendering proper
//! is the render layer's job).

use super::{Bottom, BottomKind, QuadGen, QuadKind};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// The name of the bottom generator: `2cos(2π/7)` or `θ`.
pub(crate) fn bottom_name(b: &Bottom) -> String {
    match &b.kind {
        BottomKind::Cyclotomic(m) => format!("2cos(2π/{m})"),
        BottomKind::Root { .. } => "θ".into(),
    }
}

/// `x^3 - 2x + 1` from integer coefficients, lowest degree first.
pub(crate) fn poly_text(coeffs: &[BigInt], var: &str) -> String {
    let terms: Vec<(BigRational, String)> = coeffs
        .iter()
        .enumerate()
        .rev()
        .map(|(e, c)| {
            let m = match e {
                0 => String::new(),
                1 => var.to_string(),
                _ => format!("{var}^{e}"),
            };
            (BigRational::from_integer(c.clone()), m)
        })
        .collect();
    join_terms(terms, "")
}

/// The element `Σ num[j]·basis[j] / den` of the tower with this bottom and these generators.
pub(crate) fn element_text(
    num: &[BigInt],
    bottom: Option<&Bottom>,
    gens: &[QuadGen],
    den: Option<&BigInt>,
) -> String {
    let d = bottom.map_or(1, |b| b.minpoly.len() - 1);
    let one = BigInt::one();
    let den = den.unwrap_or(&one);
    let mut terms = Vec::new();
    for (j, c) in num.iter().enumerate() {
        if c.is_zero() {
            continue;
        }
        let (e, mask) = (j % d, j / d);
        terms.push((
            BigRational::new(c.clone(), den.clone()),
            monomial(e, mask, bottom, gens),
        ));
    }
    join_terms(terms, "·")
}

/// θ^e·∏ g_i^{b_i} as text; prime roots are merged (√2·√3 → √6).
fn monomial(e: usize, mask: usize, bottom: Option<&Bottom>, gens: &[QuadGen]) -> String {
    let mut parts = Vec::new();
    if e > 0 {
        let name = bottom.map_or_else(|| "θ".to_string(), bottom_name);
        parts.push(if e == 1 { name } else { format!("{name}^{e}") });
    }
    let mut primes = BigInt::one();
    for (i, g) in gens.iter().enumerate() {
        if mask >> i & 1 == 0 {
            continue;
        }
        match g.kind {
            QuadKind::Prime(p) => primes *= p,
            QuadKind::Nested => {
                let below = element_text(&g.radicand, bottom, &gens[..i], None);
                parts.push(format!("√({below})"));
            }
        }
    }
    if !primes.is_one() {
        parts.insert(usize::from(e > 0), format!("√{primes}"));
    }
    parts.join("·")
}

/// `a + b·m - c·n`, with coefficient 1 omitted.
fn join_terms(terms: Vec<(BigRational, String)>, times: &str) -> String {
    let mut out = String::new();
    for (c, m) in terms {
        if c.is_zero() {
            continue;
        }
        let neg = c.is_negative();
        let a = c.abs();
        let body = if m.is_empty() {
            a.to_string()
        } else if a.is_one() {
            m
        } else if a.is_integer() && !m.starts_with(|c: char| c.is_ascii_digit()) {
            // 2√5, 3θ; but 3·2cos(2π/7) and 1/4·√6
            format!("{a}{m}")
        } else {
            format!("{a}{times}{m}")
        };
        if out.is_empty() {
            if neg {
                out.push('-');
            }
        } else {
            out.push_str(if neg { " - " } else { " + " });
        }
        out.push_str(&body);
    }
    if out.is_empty() { "0".into() } else { out }
}
