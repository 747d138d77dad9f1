//! A bottom inside a compositum ℚ(γ) of real cyclotomic fields, mapped value by value.
//!
//! The images of the powers θ^0 … θ^{d−1} of a source generator cost one product with 1/R′
//! each, of numbers as long as the index of ℤ\[γ\] (thousands of bits at degree 90); a value
//! x = Σ x_e θ^e needs only one: x is written in the tensor product of the components it
//! involves (θ = Σ w_j with w_j ∈ ℤ\[θ_j\], Horner's rule with products along one axis at a
//! time, small integers), its traces Tr(x·γ^l) are binomial convolutions of the components'
//! rows, and the rational univariate representation gives its coordinates in ℚ(γ).

use super::{Field, add_scaled};
use crate::error::{Error, Result};
use crate::scalar::cyclotomic::{RealCyclotomic, embed_theta};
use crate::scalar::real::Bottom;
use crate::scalar::real::elem::El;
use num_bigint::BigInt;
use num_traits::Zero;
use std::sync::Arc;

/// The map of a source bottom ℚ(θ) into the field of a signature it lies in (one with two or
/// more components).
pub(crate) struct BottomMap {
    field: Arc<Field>,
    /// The components θ involves (indices into the signature, ascending).
    comps: Vec<usize>,
    /// Their degrees d_j.
    dims: Vec<usize>,
    /// θ = Σ w_j: per axis (position in `comps`), w_j ∈ ℤ\[θ_j\] reduced mod Ψ_j.
    parts: Vec<(usize, Vec<BigInt>)>,
    /// The degree of θ.
    degree: usize,
}

impl std::fmt::Debug for BottomMap {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "BottomMap(degree {} into {:?})",
            self.degree, self.field.sig
        )
    }
}

impl BottomMap {
    /// The map of `src` into `field` (whose signature `src`'s refines).
    ///
    /// # Errors
    /// [`Error::Internal`] when `src` is not inside or 1/R′ cannot be found.
    pub(crate) fn new(field: Arc<Field>, src: &Bottom) -> Result<BottomMap> {
        let chain = field.chain.as_ref().ok_or_else(|| Error::Internal {
            what: "a value map into a cyclotomic bottom".into(),
        })?;
        chain.scale()?;
        let form = super::linear_form(&src.kind).ok_or_else(|| field.not_inside(src))?;
        let mut by_comp: Vec<Vec<BigInt>> = vec![Vec::new(); field.sig.len()];
        for (m, coef) in &form {
            let j = field
                .sig
                .iter()
                .position(|l| l % m == 0)
                .ok_or_else(|| field.not_inside(src))?;
            let cyc = RealCyclotomic::shared(field.sig[j]);
            let theta = embed_theta(*m, &cyc).ok_or_else(|| field.not_inside(src))?;
            add_scaled(&mut by_comp[j], &theta, coef);
        }
        let comps: Vec<usize> = (0..field.sig.len())
            .filter(|&j| by_comp[j].iter().any(|c| !c.is_zero()))
            .collect();
        let dims = comps.iter().map(|&j| chain.psis[j].len() - 1).collect();
        let parts = comps
            .iter()
            .enumerate()
            .map(|(axis, &j)| (axis, std::mem::take(&mut by_comp[j])))
            .collect();
        Ok(BottomMap {
            comps,
            dims,
            parts,
            degree: src.minpoly.len() - 1,
            field,
        })
    }

    /// The image of Σ x_e θ^e (integers, e < the source's degree) over the target's bottom
    /// basis.
    pub(crate) fn map(&self, x: &[BigInt]) -> El {
        let chain = match &self.field.chain {
            Some(c) => c,
            None => return El::zero(self.field.bottom.minpoly.len() - 1),
        };
        let size: usize = self.dims.iter().product();
        let mut t = vec![BigInt::zero(); size];
        // Horner's rule: t = t·θ + x_e, from the top coefficient down
        for (e, xe) in x.iter().enumerate().take(self.degree).rev() {
            if t.iter().any(|c| !c.is_zero()) {
                let mut next = vec![BigInt::zero(); size];
                for (axis, w) in &self.parts {
                    let psi = &chain.psis[self.comps[*axis]];
                    for (n, v) in next
                        .iter_mut()
                        .zip(mul_along(&t, &self.dims, *axis, w, psi))
                    {
                        *n += v;
                    }
                }
                t = next;
            }
            if e < x.len() {
                t[0] += xe;
            }
        }
        if t.iter().all(Zero::is_zero) {
            return El::zero(chain.n);
        }
        let traces = chain.traces(&self.comps, &t);
        match chain.scale() {
            Ok(scale) => chain.finish(&traces, scale),
            // prepared in `new`
            Err(_) => El::zero(chain.n),
        }
    }
}

/// `t·w` in the tensor product (dims `dims`, first axis fastest) for `w` in the component of
/// axis `axis`: a product modulo Ψ (monic) along every fibre of that axis.
fn mul_along(
    t: &[BigInt],
    dims: &[usize],
    axis: usize,
    w: &[BigInt],
    psi: &[BigInt],
) -> Vec<BigInt> {
    let d = dims[axis];
    let stride: usize = dims[..axis].iter().product();
    let outer: usize = dims[axis + 1..].iter().product();
    let mut out = vec![BigInt::zero(); t.len()];
    let mut fibre = vec![BigInt::zero(); d];
    for o in 0..outer {
        for i in 0..stride {
            let base = o * stride * d + i;
            let mut any = false;
            for (e, f) in fibre.iter_mut().enumerate() {
                *f = t[base + e * stride].clone();
                any |= !f.is_zero();
            }
            if !any {
                continue;
            }
            let mut p = crate::scalar::poly::zx_mul(&fibre, w);
            crate::scalar::real::arith::reduce_mod_monic(&mut p, psi);
            for (e, c) in p.into_iter().take(d).enumerate() {
                out[base + e * stride] = c;
            }
        }
    }
    out
}
