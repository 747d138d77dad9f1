//! The fused products of values of degree ≤ 2 (ℚ or ℚ(√p)): a sum of products, and a whole dual-quaternion product, summed in place without a value per term.

use super::*;

/// `Σ ±(x · y)` summed in place ([`accumulate::quadratic_sum`]) when every term lies in one
/// field of degree ≤ 2 (ℚ or ℚ(√p)), every left operand carries one denominator and every right
/// operand another — the coefficients of two normalized quaternions. `None` otherwise, and when
/// an intermediate value of the product-by-product route could pass the coefficient-size limit
/// (then that route, with its checks, gives the answer).
pub(in crate::scalar::real) fn sum_of_products_quadratic(
    terms: &[(&Real, &Real, bool)],
) -> Option<Real> {
    let (x0, y0, _) = terms.first()?;
    let (Repr::Value { tower, den: dx, .. }, Repr::Value { den: dy, .. }) = (&x0.repr, &y0.repr)
    else {
        return None;
    };
    let d = quadratic_radicand(tower)?;
    let (mut bx, mut by) = (0, 0);
    for (x, y, _) in terms {
        match (&x.repr, &y.repr) {
            (
                Repr::Value {
                    tower: tx,
                    num: nx,
                    den: ex,
                },
                Repr::Value {
                    tower: ty,
                    num: ny,
                    den: ey,
                },
            ) if Arc::ptr_eq(tx, tower)
                && Arc::ptr_eq(ty, tower)
                && same(ex, dx)
                && same(ey, dy) =>
            {
                bx = nx.iter().map(BigInt::bits).fold(bx, u64::max);
                by = ny.iter().map(BigInt::bits).fold(by, u64::max);
            }
            _ => return None,
        }
    }
    let bound = bx + by + 2 * u64::from(usize::BITS - terms.len().leading_zeros()) + 64;
    if !super::super::limits::bits_allowed(bound)
        || !super::super::limits::bits_allowed(dx.bits() + dy.bits())
    {
        return None;
    }
    let zero = BigInt::ZERO;
    let (a, b) = accumulate::quadratic_sum(
        terms.len(),
        |i| {
            let (x, y, neg) = terms[i];
            (numerator_pair(x, &zero), numerator_pair(y, &zero), neg)
        },
        d,
    );
    let num = if d == 0 {
        Coeffs::one(a)
    } else {
        Coeffs::two(a, b)
    };
    Some(checked(tower.clone(), num, mul_den(dx, dy), "a product"))
}

/// The field `(tower, d)` of degree ≤ 2 (ℚ: `d = 0`; ℚ(√p): `d = p`) that every value lies in,
/// if they share one and one denominator, and the largest numerator's bits; `None` otherwise.
fn shared_quadratic<'a>(values: &[&'a Real]) -> Option<(&'a Arc<Tower>, u64, &'a BigInt, u64)> {
    let Repr::Value { tower, den, .. } = &values.first()?.repr else {
        return None;
    };
    let d = quadratic_radicand(tower)?;
    let mut bits = 0;
    for v in values {
        match &v.repr {
            Repr::Value {
                tower: t,
                num,
                den: e,
            } if Arc::ptr_eq(t, tower) && same(e, den) => {
                bits = num.iter().map(BigInt::bits).fold(bits, u64::max);
            }
            _ => return None,
        }
    }
    Some((tower, d, den, bits))
}

/// `a == b`, compared as machine words when both are one (no comparison of digit slices).
#[inline]
fn same(a: &BigInt, b: &BigInt) -> bool {
    match (u64::try_from(a), u64::try_from(b)) {
        (Ok(x), Ok(y)) => x == y,
        _ => a == b,
    }
}

/// The product of two dual quaternions in one field of degree ≤ 2, each with one shared
/// denominator, summed and reduced in machine words
/// ([`accumulate::dual_quaternion_product`]); `None` for any other operands, and when an
/// intermediate value of the product-by-product route could pass the coefficient-size limit.
pub(in crate::scalar::real) fn dual_quaternion_product_quadratic(
    a: [&Real; 8],
    b: [&Real; 8],
) -> Option<[Real; 8]> {
    let (tower, d, da, db) = quadratic_operands(&a, &b)?;
    let zero = BigInt::ZERO;
    let (nums, den) = accumulate::dual_quaternion_product(
        &a.map(|x| numerator_pair(x, &zero)),
        da,
        &b.map(|y| numerator_pair(y, &zero)),
        db,
        d,
    );
    // moved out one by one (`map` on an array of non-`Copy` values compiles to a drain)
    let mut nums = nums.into_iter();
    Some(std::array::from_fn(|_| {
        let [p, q] = nums.next().unwrap_or_default();
        let num = if d == 0 {
            Coeffs::one(p)
        } else {
            Coeffs::two(p, q)
        };
        Real::raw(tower.clone(), num, den.clone())
    }))
}

/// [`dual_quaternion_product_quadratic`] written into `owned`'s integers (see
/// [`Ring::dual_quaternion_product_into`]); `false`, and `owned` as it was, when that product
/// is `None`.
pub(in crate::scalar::real) fn dual_quaternion_product_quadratic_into(
    other: [&Real; 8],
    owned: [&mut Real; 8],
    owned_on_left: bool,
) -> bool {
    // the owned values' coefficients are written in place: two of them inline
    let inline = |v: &Real| {
        matches!(
            &v.repr,
            Repr::Value {
                num: Coeffs::Inline { .. },
                ..
            }
        )
    };
    if !owned.iter().all(|v| inline(v)) {
        return false;
    }
    let (tower, d, product) = {
        let mine: [&Real; 8] = owned.each_ref().map(|x| &**x);
        let (a, b) = if owned_on_left {
            (mine, other)
        } else {
            (other, mine)
        };
        let Some((tower, d, da, db)) = quadratic_operands(&a, &b) else {
            return false;
        };
        let zero = BigInt::ZERO;
        let product = accumulate::dual_quaternion_sums(
            &a.map(|x| numerator_pair(x, &zero)),
            da,
            &b.map(|y| numerator_pair(y, &zero)),
            db,
            d,
        );
        (tower.clone(), d, product)
    };
    // every value was checked to be inline above, so all eight are written
    product.write(owned.into_iter().filter_map(|v| match &mut v.repr {
        Repr::Value {
            tower: t,
            num: Coeffs::Inline { len, data },
            den,
        } => {
            if !Arc::ptr_eq(t, &tower) {
                *t = tower.clone();
            }
            // ℚ keeps one coefficient, ℚ(√p) two (as the product by reference makes them)
            *len = if d == 0 { 1 } else { 2 };
            let [x0, x1] = data;
            Some((x0, x1, den))
        }
        _ => None,
    }));
    true
}

/// The field `(tower, d)` of two dual quaternions in one field of degree ≤ 2 (or ℚ with
/// ℚ(√p)), each with one shared denominator, and those denominators; `None` for any other
/// operands, and when an intermediate value of the product-by-product route could pass the
/// coefficient-size limit.
fn quadratic_operands<'a>(
    a: &[&'a Real; 8],
    b: &[&'a Real; 8],
) -> Option<(&'a Arc<Tower>, u64, &'a BigInt, &'a BigInt)> {
    let (tower_a, d_a, da, ba) = shared_quadratic(a)?;
    let (tower_b, d_b, db, bb) = shared_quadratic(b)?;
    // one field, or ℚ with ℚ(√p) (a translation times a rotation): ℚ's values are x + 0·√p
    let (tower, d) = match (d_a, d_b) {
        _ if Arc::ptr_eq(tower_a, tower_b) => (tower_a, d_a),
        (0, _) => (tower_b, d_b),
        (_, 0) => (tower_a, d_a),
        _ => return None,
    };
    // every numerator of the product is a sum of 16 products of at most ba + bb + 64 bits (the
    // radicand has at most 64), so below ba + bb + 70 bits, and the denominator divides da·db:
    // when both bounds are allowed, so is every result, which then needs no check of its own
    if !super::super::limits::bits_allowed(ba + bb + 70)
        || !super::super::limits::bits_allowed(da.bits() + db.bits())
    {
        return None;
    }
    Some((tower, d, da, db))
}

/// The numerators of a value of degree ≤ 2 as a pair (`zero` for the missing one).
fn numerator_pair<'a>(v: &'a Real, zero: &'a BigInt) -> [&'a BigInt; 2] {
    match &v.repr {
        Repr::Value { num, .. } => match &num[..] {
            [a, b] => [a, b],
            [a] => [a, zero],
            _ => [zero, zero],
        },
        Repr::Invalid(_) => [zero, zero],
    }
}

/// The `d` of a field of degree ≤ 2: `0` for ℚ, `p` for ℚ(√p); `None` for any other field.
fn quadratic_radicand(tower: &Tower) -> Option<u64> {
    match (tower.bottom(), tower.generators()) {
        (None, []) => Some(0),
        (None, [g]) => match g.kind {
            QuadKind::Prime(p) => Some(p),
            QuadKind::Nested => None,
        },
        _ => None,
    }
}
