//! Towers: interning in the global registry, construction, and their names.

use super::{Bottom, BottomKind, Limits, QuadGen, QuadKind, Tower};
use crate::error::{Error, Result};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::One;
use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

/// What identifies a tower: its bottom and its generator list.
#[derive(Clone, PartialEq, Eq, Hash)]
struct TowerKey {
    bottom: Option<BottomKey>,
    gens: Vec<(QuadKind, Vec<BigInt>)>,
}

/// What identifies a bottom: the kind's data and the minimal polynomial of θ.
#[derive(Clone, PartialEq, Eq, Hash)]
enum BottomKey {
    Cyclotomic(u64),
    Root(Vec<BigInt>, usize),
}

fn registry() -> &'static Mutex<HashMap<TowerKey, Arc<Tower>>> {
    static REGISTRY: OnceLock<Mutex<HashMap<TowerKey, Arc<Tower>>>> = OnceLock::new();
    REGISTRY.get_or_init(|| Mutex::new(HashMap::new()))
}

static NEXT_ID: AtomicU64 = AtomicU64::new(1);

impl Tower {
    /// ℚ itself, the tower of the rationals (degree 1).
    pub(crate) fn rationals() -> Arc<Tower> {
        static Q: OnceLock<Arc<Tower>> = OnceLock::new();
        Q.get_or_init(|| {
            Arc::new(Tower {
                bottom: None,
                gens: Vec::new(),
                bottom_degree: 1,
                degree: 1,
                id: 0,
            })
        })
        .clone()
    }

    /// The tower ℚ(θ) with the given bottom.
    ///
    /// `minpoly` is the monic integral minimal polynomial of θ (lowest degree first, irreducible
    /// over ℚ — the caller's responsibility) and `interval` isolates θ among its real roots.
    ///
    /// # Errors
    /// [`Error::InvalidPolynomial`] when `minpoly` is not monic of degree ≥ 1;
    /// [`Error::LimitExceeded`] when its degree passes [`Limits::max_degree`].
    pub(crate) fn with_bottom(
        kind: BottomKind,
        minpoly: Vec<BigInt>,
        interval: (BigRational, BigRational),
    ) -> Result<Arc<Tower>> {
        if minpoly.len() < 2 || !minpoly.last().is_some_and(One::is_one) {
            return Err(Error::InvalidPolynomial {
                poly: super::describe::poly_text(&minpoly, "x"),
                reason: "the minimal polynomial of a field generator must be monic of degree ≥ 1"
                    .into(),
            });
        }
        if minpoly.len() == 2 {
            return Ok(Tower::rationals());
        }
        let bottom = Bottom {
            kind,
            minpoly,
            interval,
        };
        Tower::intern(Some(bottom), Vec::new(), "a field generator")
    }

    /// `r` with the value named in a degree-limit error written by `what`, which is called only
    /// then: the towers' constructors are given `""` for the value, so that the (long) text of
    /// a value is written only when it is shown.
    pub(crate) fn named<T>(r: Result<T>, what: impl FnOnce() -> String) -> Result<T> {
        r.map_err(|e| match e {
            Error::LimitExceeded {
                value,
                field,
                limit,
                needed,
            } if value.is_empty() => Error::LimitExceeded {
                value: what(),
                field,
                limit,
                needed,
            },
            other => other,
        })
    }

    /// The interned tower with this bottom and these generators.
    ///
    /// `what` names the value that needs the field, for the limit error.
    pub(crate) fn intern(
        bottom: Option<Bottom>,
        mut gens: Vec<QuadGen>,
        what: &str,
    ) -> Result<Arc<Tower>> {
        let d = bottom.as_ref().map_or(1, |b| b.minpoly.len() - 1);
        // every radicand over the full basis of the field below it (the registry's key must not
        // depend on how the radicand was written)
        for (i, g) in gens.iter_mut().enumerate() {
            let len = u32::try_from(i)
                .ok()
                .and_then(|i| 1usize.checked_shl(i))
                .and_then(|p| p.checked_mul(d));
            if let Some(len) = len {
                if g.radicand.len() < len {
                    g.radicand.resize(len, num_bigint::BigInt::default());
                }
            }
        }
        let limit = Limits::current().max_degree;
        let degree = u32::try_from(gens.len())
            .ok()
            .and_then(|k| 1usize.checked_shl(k))
            .and_then(|p| p.checked_mul(d))
            .filter(|&n| n <= limit);
        let Some(degree) = degree else {
            let text = super::describe::field_text(bottom.as_ref(), &gens);
            let needed = u32::try_from(gens.len())
                .ok()
                .and_then(|k| 1usize.checked_shl(k))
                .and_then(|p| p.checked_mul(d));
            return Err(Error::LimitExceeded {
                value: what.to_string(),
                field: text,
                limit: crate::error::Limit::Degree { needed, max: limit },
                needed: match needed {
                    Some(n) => format!("degree {n}"),
                    None => format!("degree {d}·2^{}", gens.len()),
                },
            });
        };
        if bottom.is_none() && gens.is_empty() {
            return Ok(Tower::rationals());
        }
        let key = TowerKey {
            bottom: bottom.as_ref().map(|b| match &b.kind {
                BottomKind::Cyclotomic(m) => BottomKey::Cyclotomic(*m),
                BottomKind::Root { index, .. } => BottomKey::Root(b.minpoly.clone(), *index),
            }),
            gens: gens.iter().map(|g| (g.kind, g.radicand.clone())).collect(),
        };
        let mut map = registry()
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some(t) = map.get(&key) {
            return Ok(t.clone());
        }
        let tower = Arc::new(Tower {
            bottom,
            gens,
            bottom_degree: d,
            degree,
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
        });
        map.insert(key, tower.clone());
        Ok(tower)
    }

    /// The tower with the generator `√r` added on top (`r` integral over this tower's basis).
    pub(crate) fn adjoin(
        &self,
        kind: QuadKind,
        radicand: Vec<BigInt>,
        what: &str,
    ) -> Result<Arc<Tower>> {
        let mut gens = self.gens.clone();
        gens.push(QuadGen { kind, radicand });
        Tower::intern(self.bottom.clone(), gens, what)
    }

    /// The tower made of the bottom and the first `k` generators.
    pub(crate) fn truncated(&self, k: usize, what: &str) -> Result<Arc<Tower>> {
        Tower::intern(self.bottom.clone(), self.gens[..k].to_vec(), what)
    }

    /// Whether this is ℚ.
    pub(crate) fn is_rationals(&self) -> bool {
        self.degree == 1
    }

    /// The field as text: `ℚ`, `ℚ(√2, √3)`, `ℚ(√2)(√(2 + √2))`, `ℚ(2cos(2π/7))`; a long one
    /// abbreviated to its first generators, `… (k generators, degree n)`.
    pub fn field_description(&self) -> String {
        super::describe::field_text(self.bottom.as_ref(), &self.gens)
    }
}
