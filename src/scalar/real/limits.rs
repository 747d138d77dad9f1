//! The bounds that keep exact computations from growing without end.

use std::cell::Cell;
use std::sync::atomic::{AtomicU64, Ordering};

/// Bounds on the size of exact [`Real`](super::Real) values.
///
/// A field whose degree over ℚ would pass `max_degree`, or a value with a numerator or
/// denominator longer than `max_coefficient_bits`, is refused with
/// [`Error::LimitExceeded`](crate::Error::LimitExceeded), naming the value that needed it —
/// also when the value is made (`Real::from` of a longer integer or rational is the invalid
/// value carrying that error).
///
/// The process-wide setting is read with [`Limits::current`] and changed with [`Limits::set`];
/// [`Limits::with`] overrides it for one computation on the current thread.
///
/// A setting past the hard ceilings [`Limits::CEILING_DEGREE`] and
/// [`Limits::CEILING_BITS`] — what a field or a number can reach on one machine within a
/// [`Budget`](crate::Budget)'s memory — counts as the ceiling: `max_degree: usize::MAX` is
/// degree 16384.
///
/// # Examples
/// ```
/// use exactdq::scalar::{Limits, Real};
/// assert_eq!(Limits::current().max_degree, 256);
/// let tight = Limits { max_degree: 2, ..Limits::current() };
/// let e = Limits::with(tight, || (Real::sqrt_of(2) + Real::sqrt_of(3)).check());
/// assert!(e.unwrap_err().to_string().contains("Limits::max_degree = 2"));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// The largest degree over ℚ of a field (default 256).
    pub max_degree: usize,
    /// The largest bit length of a numerator or denominator (default 2²⁰).
    pub max_coefficient_bits: u64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_degree: DEFAULT_MAX_DEGREE,
            max_coefficient_bits: DEFAULT_MAX_COEFFICIENT_BITS,
        }
    }
}

/// The default [`Limits::max_degree`]: a rotation by any whole number of degrees about an
/// integer axis (a field of degree up to 192) is computed, in milliseconds.
const DEFAULT_MAX_DEGREE: usize = 256;
/// The default [`Limits::max_coefficient_bits`].
const DEFAULT_MAX_COEFFICIENT_BITS: u64 = 1 << 20;

static GLOBAL_DEGREE: AtomicU64 = AtomicU64::new(DEFAULT_MAX_DEGREE as u64);
static GLOBAL_BITS: AtomicU64 = AtomicU64::new(DEFAULT_MAX_COEFFICIENT_BITS);

/// The smallest coefficient bound ever in force anywhere: sizes up to it pass without looking
/// the current limits up (the arithmetic's fast path).
static SMALLEST_BITS: AtomicU64 = AtomicU64::new(DEFAULT_MAX_COEFFICIENT_BITS);

thread_local! {
    static OVERRIDE: Cell<Option<Limits>> = const { Cell::new(None) };
}

impl Limits {
    /// The hard ceiling of [`Limits::max_degree`]: 16384. A field of that degree holds a
    /// value in 16384 coefficients, and the linear algebra over it needs tables of its square;
    /// larger settings count as this one (and the command line refuses them).
    pub const CEILING_DEGREE: usize = 1 << 14;
    /// The hard ceiling of [`Limits::max_coefficient_bits`]: 2²⁸ bits (32 MiB for one
    /// numerator); larger settings count as this one.
    pub const CEILING_BITS: u64 = 1 << 28;

    /// The limits in force on this thread (each at most its ceiling).
    pub fn current() -> Limits {
        let l = OVERRIDE.with(|o| o.get()).unwrap_or_else(|| Limits {
            max_degree: usize::try_from(GLOBAL_DEGREE.load(Ordering::Relaxed))
                .unwrap_or(usize::MAX),
            max_coefficient_bits: GLOBAL_BITS.load(Ordering::Relaxed),
        });
        Limits {
            max_degree: l.max_degree.min(Limits::CEILING_DEGREE),
            max_coefficient_bits: l.max_coefficient_bits.min(Limits::CEILING_BITS),
        }
    }

    /// Sets the process-wide limits (threads inside [`Limits::with`] keep their override).
    pub fn set(limits: Limits) {
        SMALLEST_BITS.fetch_min(limits.max_coefficient_bits, Ordering::Relaxed);
        GLOBAL_DEGREE.store(limits.max_degree as u64, Ordering::Relaxed);
        GLOBAL_BITS.store(limits.max_coefficient_bits, Ordering::Relaxed);
    }

    /// Runs `f` with `limits` in force on the current thread, then restores the previous ones.
    pub fn with<R>(limits: Limits, f: impl FnOnce() -> R) -> R {
        SMALLEST_BITS.fetch_min(limits.max_coefficient_bits, Ordering::Relaxed);
        struct Restore(Option<Limits>);
        impl Drop for Restore {
            fn drop(&mut self) {
                OVERRIDE.with(|o| o.set(self.0));
            }
        }
        let _restore = Restore(OVERRIDE.with(|o| o.replace(Some(limits))));
        f()
    }
}

/// Whether a coefficient of `bits` bits is within the current limit (cheap when it is far
/// below every limit ever set).
pub(crate) fn bits_allowed(bits: u64) -> bool {
    bits <= SMALLEST_BITS.load(Ordering::Relaxed) || bits <= Limits::current().max_coefficient_bits
}
