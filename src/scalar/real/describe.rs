//! Short plain-text forms of values and fields for error messages and `Debug` (rendering proper
//! is the render layer's job).
//!
//! Messages stay readable whatever the size of the value: an integer beyond 256 bits is shown
//! by its first and last digits and its length (`123456789012…890625 (270928 digits)`), a value
//! with many terms by its first terms and their count, and a field with a long description by
//! its first generators, the number of generators and its degree.

use super::{Bottom, BottomKind, QuadGen, QuadKind};
use num_bigint::{BigInt, BigUint};
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// Integers up to this many bits are written out in full.
const FULL_BITS: u64 = 256;
/// Values with more terms than this show only the first [`SHOWN_TERMS`].
const MAX_TERMS: usize = 6;
/// How many terms of a long value are shown.
const SHOWN_TERMS: usize = 4;
/// Field descriptions longer than this (in characters) are abbreviated.
const MAX_FIELD_CHARS: usize = 160;

/// `n` in decimal, or for more than 256 bits its first 12 and last 6 digits and its length:
/// `123456789012…890625 (270928 digits)`. Exact, and near-linear in the size of `n`.
pub(crate) fn integer_text(n: &BigInt) -> String {
    if n.bits() <= FULL_BITS {
        return n.to_string();
    }
    let mag = n.magnitude();
    let ten = BigUint::from(10u32);
    // digits = ⌊log₁₀ n⌋ + 1: start below it (f64 estimate minus one) and count up
    let estimate = ((mag.bits() - 1) as f64 * std::f64::consts::LOG10_2) as u32;
    let mut digits = estimate.saturating_sub(1).max(1);
    let mut power = ten.pow(digits);
    while *mag >= power {
        power *= 10u32;
        digits += 1;
    }
    // the quotient by 10^(digits − 12) has 12 digits, so this division is short
    let head = mag / ten.pow(digits - 12);
    let tail = mag % 1_000_000u32;
    let sign = if n.is_negative() { "-" } else { "" };
    format!("{sign}{head}…{tail:06} ({digits} digits)")
}

/// A rational as [`integer_text`] writes integers: `p`, or `p/q`.
pub(crate) fn rational_text(q: &BigRational) -> String {
    if q.is_integer() {
        integer_text(q.numer())
    } else {
        format!("{}/{}", integer_text(q.numer()), integer_text(q.denom()))
    }
}

/// The name of the bottom generator: `2cos(2π/7)` or `θ`.
pub(crate) fn bottom_name(b: &Bottom) -> String {
    match &b.kind {
        BottomKind::Cyclotomic(m) => format!("2cos(2π/{m})"),
        BottomKind::Root { .. } => "θ".into(),
    }
}

/// The bottom as the generators of a field's name: `2cos(2π/7)`, the components of a
/// compositum of real cyclotomic fields (`2cos(2π/7), 2cos(2π/9)`), or `θ`.
fn bottom_generators(b: &Bottom) -> String {
    match super::abelian::signature(&b.kind) {
        Some(sig) if sig.len() > 1 => super::abelian::components_text(&sig),
        _ => bottom_name(b),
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
        // no gcd for an integral value (a gcd of huge numbers is slow)
        let q = if den.is_one() {
            BigRational::from_integer(c.clone())
        } else {
            BigRational::new(c.clone(), den.clone())
        };
        terms.push((q, monomial(e, mask, bottom, gens)));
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

/// `a + b·m - c·n`, with coefficient 1 omitted; past [`MAX_TERMS`] terms, the first
/// [`SHOWN_TERMS`] and `+ … (n terms)`.
fn join_terms(terms: Vec<(BigRational, String)>, times: &str) -> String {
    let mut out = String::new();
    let count = terms.iter().filter(|(c, _)| !c.is_zero()).count();
    let shown = if count > MAX_TERMS {
        SHOWN_TERMS
    } else {
        count
    };
    for (c, m) in terms.into_iter().filter(|(c, _)| !c.is_zero()).take(shown) {
        if c.is_zero() {
            continue;
        }
        let neg = c.is_negative();
        let a = c.abs();
        let a_text = rational_text(&a);
        let body = if m.is_empty() {
            a_text
        } else if a.is_one() {
            m
        } else if a.is_integer()
            && !m.starts_with(|c: char| c.is_ascii_digit())
            && a.numer().bits() <= FULL_BITS
        {
            // 2√5, 3θ; but 3·2cos(2π/7) and 1/4·√6
            format!("{a_text}{m}")
        } else {
            format!("{a_text}{times}{m}")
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
    if count > shown {
        out.push_str(&format!(" + … ({count} terms)"));
    }
    if out.is_empty() { "0".into() } else { out }
}

/// The name of the field with this bottom and these generators: `ℚ(√2, √3)`,
/// `ℚ(√2)(√(2 + √2))`; past [`MAX_FIELD_CHARS`] characters, the first generators and
/// `… (k generators, degree n)`.
pub(crate) fn field_text(bottom: Option<&Bottom>, gens: &[QuadGen]) -> String {
    let mut parts: Vec<String> = Vec::new();
    let mut group: Vec<String> = Vec::new();
    if let Some(b) = bottom {
        group.push(bottom_generators(b));
    }
    for (i, g) in gens.iter().enumerate() {
        match g.kind {
            QuadKind::Prime(p) => group.push(format!("√{p}")),
            QuadKind::Nested => {
                if !group.is_empty() {
                    parts.push(format!("({})", group.join(", ")));
                    group.clear();
                }
                let below = element_text(&g.radicand, bottom, &gens[..i], None);
                parts.push(format!("(√({below}))"));
            }
        }
    }
    if !group.is_empty() {
        parts.push(format!("({})", group.join(", ")));
    }
    let full = format!("ℚ{}", parts.concat());
    if full.chars().count() <= MAX_FIELD_CHARS {
        return full;
    }
    let mut out = String::from("ℚ");
    for p in &parts {
        if out.chars().count() + p.chars().count() > MAX_FIELD_CHARS / 2 && out.len() > 3 {
            break;
        }
        out.push_str(p);
    }
    let d = bottom.map_or(1, |b| b.minpoly.len() - 1);
    let degree = u32::try_from(gens.len())
        .ok()
        .and_then(|k| 1usize.checked_shl(k))
        .and_then(|p| p.checked_mul(d))
        .map_or_else(|| format!("{d}·2^{}", gens.len()), |n| n.to_string());
    let bottom_count = bottom.map_or(0, |b| {
        super::abelian::signature(&b.kind).map_or(1, |sig| sig.len().max(1))
    });
    let count = gens.len() + bottom_count;
    out.push_str(&format!("… ({count} generators, degree {degree})"));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn huge_integers_show_their_ends_and_length() {
        let n = BigInt::from(3) << 1000u32;
        let full = n.to_string();
        let text = integer_text(&n);
        assert_eq!(
            text,
            format!(
                "{}…{} ({} digits)",
                &full[..12],
                &full[full.len() - 6..],
                full.len()
            )
        );
        assert_eq!(integer_text(&-n.clone()), format!("-{text}"));
        // up to 256 bits, in full
        let m = (BigInt::one() << 255u32) + 1;
        assert_eq!(integer_text(&m), m.to_string());
        // a power of ten (the digit count at its boundary) and trailing zeros in the tail
        let ten = BigInt::from(10).pow(100) * BigInt::from(10).pow(100);
        assert_eq!(integer_text(&ten), "100000000000…000000 (201 digits)");
    }

    #[test]
    fn long_values_show_their_first_terms() {
        let terms: Vec<(BigRational, String)> = (1..=9)
            .map(|i| (BigRational::from_integer(BigInt::from(i)), format!("x{i}")))
            .collect();
        assert_eq!(join_terms(terms, "·"), "x1 + 2x2 + 3x3 + 4x4 + … (9 terms)");
        let few: Vec<(BigRational, String)> = (1..=3)
            .map(|i| (BigRational::from_integer(BigInt::from(-i)), format!("y{i}")))
            .collect();
        assert_eq!(join_terms(few, "·"), "-y1 - 2y2 - 3y3");
    }
}
