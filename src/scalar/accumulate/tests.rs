use super::*;
use num_traits::Zero;

fn big(s: &str) -> BigInt {
    s.parse().unwrap()
}

#[test]
fn weighted_remainders_are_the_big_integer_remainders() {
    let numbers = [
        BigInt::from(0),
        BigInt::from(462),
        big("123456789012345678901234567890123"),
        (BigInt::from(1) << 1400u32) - BigInt::from(12345),
        (BigInt::from(u64::MAX) << 6400u32) + BigInt::from(u64::MAX),
    ];
    for m in [
        1u64,
        2,
        3,
        6,
        15,
        17,
        641,
        6_700_417,
        462,
        223_092_870,
        4_132_280_413,
        (1 << 32) + 15,
        u64::MAX,
    ] {
        for n in &numbers {
            let limbs: Vec<u64> = n.magnitude().iter_u64_digits().collect();
            let mut weights = vec![0; limbs.len()];
            powers_of_the_base(m, &mut weights);
            let want = n % BigInt::from(m);
            assert_eq!(
                BigInt::from(weighted_rem(&limbs, &weights, m)),
                want,
                "{n} mod {m}"
            );
        }
    }
}

fn values() -> Vec<BigInt> {
    vec![
        big("123456789012345678901234567890123"),
        big("-98765432109876543210"),
        big("18446744073709551615"),
        big("-1"),
        big("0"),
        big("340282366920938463463374607431768211457"),
        (BigInt::from(1) << 700u32) - BigInt::from(12345),
        BigInt::from(1) - (BigInt::from(3) << 400u32),
    ]
}

#[test]
fn signed_sums_of_products_are_exact() {
    let xs = values();
    let mut halves = Vec::new();
    for (i, a) in xs.iter().enumerate() {
        for (j, b) in xs.iter().enumerate() {
            let c = &xs[(i + j) % xs.len()];
            for subtract in [false, true] {
                let want = a * b + if subtract { -(b * c) } else { b * c } - a * a;
                let bits = a.bits().max(b.bits()).max(c.bits());
                let mut buffer = vec![7; width_for(bits, bits, 3, 0)];
                let mut acc = Accumulator::over(&mut buffer);
                acc.add_product(a, b, false);
                acc.add_product(b, c, subtract);
                acc.add_product(a, a, true);
                assert_eq!(acc.take_bigint(&mut halves), want, "{a} {b} {c}");
            }
        }
    }
}

#[test]
fn scaled_sums_and_zero() {
    let a = big("-340282366920938463463374607431768211457");
    let b = big("98765432109876543210");
    let (mut s, mut t) = (vec![0; 5], vec![0; 5]);
    let (mut acc, mut d) = (Accumulator::over(&mut s), Accumulator::over(&mut t));
    acc.add_product(&a, &b, true);
    d.add_product(&b, &b, false);
    acc.add_scaled(&d, 3);
    let mut halves = Vec::new();
    assert_eq!(acc.take_bigint(&mut halves), -(&a * &b) + 3 * (&b * &b));
    let mut u = vec![0; 3];
    let mut z = Accumulator::over(&mut u);
    z.add_product(&a, &BigInt::from(1), false);
    z.add_product(&a, &BigInt::from(1), true);
    assert!(z.take_bigint(&mut halves).is_zero());
}

#[test]
fn quadratic_sums_match_the_operators() {
    let xs = values();
    let n = xs.len();
    for d in [0, 2, 3, 1_000_003] {
        let term = |i: usize| {
            (
                [&xs[i], &xs[(i + 1) % n]],
                [&xs[(i + 3) % n], &xs[(i + 5) % n]],
                i % 3 == 1,
            )
        };
        let (mut a, mut b) = (BigInt::zero(), BigInt::zero());
        for i in 0..n {
            let ([x0, x1], [y0, y1], neg) = term(i);
            let (pa, pb) = (x0 * y0 + x1 * y1 * d, x0 * y1 + x1 * y0);
            if neg {
                a -= pa;
                b -= pb;
            } else {
                a += pa;
                b += pb;
            }
        }
        assert_eq!(quadratic_sum(n, term, d), (a, b), "d = {d}");
    }
}

/// The reference: the product's sixteen numerators over `da·db` with the operators.
fn reference(a: &[[BigInt; 2]; 8], b: &[[BigInt; 2]; 8], d: u64) -> Vec<BigInt> {
    let mut out = Vec::new();
    for c in 0..8 {
        let parts: &[(usize, usize)] = if c < 4 { &[(0, 0)] } else { &[(0, 4), (4, 0)] };
        let (mut p, mut q) = (BigInt::zero(), BigInt::zero());
        for &(pa, pb) in parts {
            for &(i, j, neg) in &HAMILTON[c % 4] {
                let ([x0, x1], [y0, y1]) = (&a[pa + i], &b[pb + j]);
                let (s, t) = (x0 * y0 + x1 * y1 * d, x0 * y1 + x1 * y0);
                if neg {
                    p -= s;
                    q -= t;
                } else {
                    p += s;
                    q += t;
                }
            }
        }
        out.extend([p, q]);
    }
    out
}

fn refs(v: &[[BigInt; 2]; 8]) -> [Pair<'_>; 8] {
    std::array::from_fn(|c| [&v[c][0], &v[c][1]])
}

#[test]
fn dual_quaternion_products_are_the_formula_reduced() {
    let xs = values();
    let pick = |k: usize| -> [[BigInt; 2]; 8] {
        std::array::from_fn(|c| [xs[(c + k) % 8].clone(), xs[(3 * c + k + 1) % 8].clone()])
    };
    let small = |k: i64| -> [[BigInt; 2]; 8] {
        std::array::from_fn(|c| {
            [
                BigInt::from(6 * (c as i64 - k)),
                BigInt::from(12 - 2 * c as i64),
            ]
        })
    };
    let dens = [
        BigInt::from(1),
        BigInt::from(6),
        BigInt::from(2 * 3 * 7 * 97),
        (BigInt::from(2 * 3 * 5) << 200u32) * 89,
    ];
    // one-limb numerators as large as a limb holds, with both signs (summed by `dot_sums`
    // on either side; with d = 7, d·|x₁| overflows a word and the sums are accumulated)
    let words = |k: usize| -> [[BigInt; 2]; 8] {
        let w = [
            BigInt::from(u64::MAX),
            -BigInt::from(u64::MAX),
            BigInt::from(1u64 << 63),
            BigInt::from(-3),
            BigInt::zero(),
        ];
        std::array::from_fn(|c| [w[(c + k) % 5].clone(), w[(2 * c + k + 1) % 5].clone()])
    };
    for d in [0, 3, 7] {
        for (a, b) in [
            (pick(0), pick(3)),
            (small(2), small(5)),
            (pick(1), small(1)),
            (small(3), pick(2)),
            (words(0), pick(4)),
            (pick(5), words(2)),
            (words(1), words(3)),
        ] {
            for da in &dens {
                for db in &dens {
                    let (nums, den) = dual_quaternion_product(&refs(&a), da, &refs(&b), db, d);
                    let want = reference(&a, &b, d);
                    let full = da * db;
                    for (k, w) in want.iter().enumerate() {
                        // the same value: nums[k]/den = want[k]/(da·db)
                        assert_eq!(&nums[k / 2][k % 2] * &full, w * &den, "d = {d}, k = {k}");
                    }
                    if let Ok(small_den) = u64::try_from(&den) {
                        // lowest terms while the denominator fits in a word
                        let g = nums.iter().flatten().fold(BigInt::from(small_den), |g, n| {
                            num_integer::Integer::gcd(&g, n)
                        });
                        assert_eq!(g, BigInt::from(1), "d = {d}: {den}");
                    }
                }
            }
        }
    }
}

#[test]
fn gcds_with_numerators_in_limbs_are_the_big_integer_gcds() {
    let two = |k: u32| BigInt::from(1) << k;
    let sets: Vec<Vec<BigInt>> = vec![
        vec![
            BigInt::from(12),
            BigInt::from(18),
            BigInt::from(0),
            BigInt::from(30),
        ],
        vec![two(130) * 9, two(70) * 27, two(200) * 3],
        vec![two(64), two(65) * 5, BigInt::from(0)],
        vec![
            big("340282366920938463463374607431768211457") * 6,
            BigInt::from(4),
        ],
        vec![BigInt::from(0)],
    ];
    for nums in &sets {
        let width = nums
            .iter()
            .map(|n| n.bits().div_ceil(64) as usize)
            .max()
            .unwrap_or(1)
            .max(1);
        let mut limbs = vec![0u64; 24 * width];
        let mut lens = [0usize; 16];
        for (k, n) in nums.iter().enumerate() {
            let at = start(k, width);
            let digits: Vec<u64> = n.magnitude().iter_u64_digits().collect();
            limbs[at..at + digits.len()].copy_from_slice(&digits);
            lens[k] = digits.len();
        }
        for g in [
            1u64,
            2,
            6,
            12,
            64,
            96,
            2 * 3 * 5 * 7 * 11 * 13,
            1 << 63,
            u64::MAX,
        ] {
            let want = nums
                .iter()
                .fold(BigInt::from(g), |acc, n| num_integer::Integer::gcd(&acc, n));
            assert_eq!(
                BigInt::from(gcd_with(g, &limbs, &lens, width)),
                want,
                "gcd({g}, {nums:?})"
            );
        }
    }
}
