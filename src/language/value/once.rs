//! What a report computes from a value — its text, its `f64` coefficients — computed once per
//! shared value: `let c1 = q` … `let c300 = q` make 300 entries that hold one value
//! ([`Entry::value`](crate::language::Entry::value)), rendered once and its text written 300
//! times.

use std::collections::HashMap;
use std::sync::Arc;

use super::Value;

/// The angles a value is printed in ([`Entry::angles`](crate::language::Entry::angles)).
type Angles = Vec<(i64, i64)>;

/// Results keyed by the shared value they were computed from and the angles it is printed in.
///
/// A key is the value's address; the values keyed are kept alive here, so no address is reused
/// while the results are.
pub(crate) struct PerValue<T, R> {
    done: HashMap<(*const Value<T>, Angles), R>,
    keep: Vec<Arc<Value<T>>>,
}

impl<T, R> PerValue<T, R> {
    /// Nothing computed yet.
    pub(crate) fn new() -> Self {
        PerValue {
            done: HashMap::new(),
            keep: Vec::new(),
        }
    }

    /// `make(v)`, computed the first time `v` (the same shared value, in the same angles) is
    /// asked for.
    pub(crate) fn get(
        &mut self,
        v: &Arc<Value<T>>,
        angles: &[(i64, i64)],
        make: impl FnOnce(&Value<T>) -> R,
    ) -> &R {
        let keep = &mut self.keep;
        self.done
            .entry((Arc::as_ptr(v), angles.to_vec()))
            .or_insert_with(|| {
                keep.push(Arc::clone(v));
                make(v)
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rational;

    #[test]
    fn a_shared_value_is_computed_once() {
        let v = Arc::new(Value::<f64>::rational(rational(1, 2)));
        let w = Arc::new(Value::<f64>::rational(rational(1, 2)));
        let mut texts = PerValue::new();
        let mut calls = 0;
        for value in [&v, &v, &Arc::clone(&v)] {
            let t = texts.get(value, &[], |_| {
                calls += 1;
                "1/2".to_owned()
            });
            assert_eq!(t, "1/2");
        }
        assert_eq!(calls, 1);
        // an equal value that is not the same is computed again, and so is one in other angles
        texts.get(&w, &[], |_| {
            calls += 1;
            String::new()
        });
        texts.get(&v, &[(1, 3)], |_| {
            calls += 1;
            String::new()
        });
        assert_eq!(calls, 3);
        // the values keyed are kept alive: two here, one in the map per key
        assert_eq!(Arc::strong_count(&v), 3);
    }
}
