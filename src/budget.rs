//! The time and memory budget of one run, checked where the work is.
//!
//! A [`Budget`] bounds how long a computation may take, how much the process's resident memory
//! may grow while it runs, and lets another thread stop it ([`Cancel`]). [`Budget::run`] runs
//! a closure under it: a watchdog thread (one for the process, shared by every run) sleeps
//! until the deadline and reads the resident memory every few milliseconds, and when a bound
//! is passed it trips the run's flag. The loops that do
//! the work — field arithmetic, factoring, composita, comparisons, products, the renderer and
//! the printer — call [`check`] at their heads: one thread-local read and one relaxed atomic
//! load while the budget holds. Once the flag is tripped, `check` unwinds to the closest
//! [`guard`] (or [`Budget::run`]), which returns [`Error::BudgetExceeded`] naming what was
//! being computed. The unwinding is
//! [`std::panic::resume_unwind`]: no panic hook runs and nothing is printed, and a real panic
//! passes through unchanged. (This needs the default `panic = "unwind"`; built with
//! `panic = "abort"`, a tripped budget aborts the process.)
//!
//! Outside [`Budget::run`], [`check`] does nothing, so the library's values cost nothing when
//! no budget is set.
//!
//! # Examples
//! ```
//! use exactdq::budget::{self, Budget, Exceeded};
//! use exactdq::Error;
//! use std::time::Duration;
//!
//! let quick = Budget { time: Some(Duration::from_millis(50)), ..Budget::unlimited() };
//! let e = quick
//!     .run(|| loop {
//!         budget::check("waiting for nothing");
//!     })
//!     .unwrap_err();
//! let Error::BudgetExceeded { what, exceeded } = &e else { panic!("{e}") };
//! assert_eq!(what, "waiting for nothing");
//! assert_eq!(*exceeded, Exceeded::Time { max: Duration::from_millis(50) });
//! assert_eq!(Budget::default().run(|| 6 * 7)?, 42);
//! # Ok::<(), Error>(())
//! ```

use crate::error::Error;
use std::cell::RefCell;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU8, AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// How long a run may take and how much memory it may take (defaults: 10 s and 1 GiB).
///
/// `None` is no bound. Memory is the growth of the process's resident set (Linux's
/// `/proc/self/status`, read every few milliseconds) over its size when the run started; where
/// the resident set cannot be read, memory is not bounded. Allocations of other threads of the
/// same process count too.
///
/// # Examples
/// ```
/// use exactdq::budget::Budget;
/// use std::time::Duration;
/// let b = Budget::default();
/// assert_eq!(b.time, Some(Duration::from_secs(10)));
/// assert_eq!(b.memory, Some(1 << 30));
/// assert_eq!(Budget::unlimited().time, None);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Budget {
    /// The longest the run may take.
    pub time: Option<Duration>,
    /// The most bytes the process's resident memory may grow by during the run.
    pub memory: Option<u64>,
    /// A token another thread can trip to stop the run (Ctrl-C, a user's "stop").
    pub cancel: Option<Cancel>,
}

/// The default [`Budget::time`]: 10 s.
pub const DEFAULT_TIME: Duration = Duration::from_secs(10);
/// The default [`Budget::memory`]: 1 GiB.
pub const DEFAULT_MEMORY: u64 = 1 << 30;
/// The largest [`Budget::time`] the command line accepts: one day.
pub const MAX_TIME: Duration = Duration::from_secs(24 * 60 * 60);

impl Default for Budget {
    fn default() -> Self {
        Budget {
            time: Some(DEFAULT_TIME),
            memory: Some(DEFAULT_MEMORY),
            cancel: None,
        }
    }
}

/// A flag that stops a [`Budget::run`] from another thread: cloned into the budget, tripped
/// with [`Cancel::cancel`]; the run ends with [`Exceeded::Cancelled`] within milliseconds.
///
/// # Examples
/// ```
/// use exactdq::budget::{self, Budget, Cancel, Exceeded};
/// use exactdq::Error;
/// let stop = Cancel::new();
/// let b = Budget { cancel: Some(stop.clone()), ..Budget::unlimited() };
/// let e = b
///     .run(|| {
///         stop.cancel();
///         loop {
///             budget::check("spinning");
///         }
///     })
///     .unwrap_err();
/// assert!(matches!(e, Error::BudgetExceeded { exceeded: Exceeded::Cancelled, .. }));
/// ```
#[derive(Clone, Debug, Default)]
pub struct Cancel(Arc<AtomicBool>);

impl Cancel {
    /// A token not yet tripped.
    #[must_use]
    pub fn new() -> Cancel {
        Cancel::default()
    }

    /// Trips the token: every run holding it stops at its next [`check`].
    pub fn cancel(&self) {
        self.0.store(true, Ordering::Relaxed);
    }

    /// Whether [`Cancel::cancel`] was called.
    #[must_use]
    pub fn is_cancelled(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}

/// Two tokens are equal when they are the same flag.
impl PartialEq for Cancel {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

impl Eq for Cancel {}

/// Which bound of a [`Budget`] a run passed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Exceeded {
    /// [`Budget::time`]: the run took longer than `max`.
    Time {
        /// The setting in force.
        max: Duration,
    },
    /// [`Budget::memory`]: the resident memory grew by `used` bytes, past `max`.
    Memory {
        /// The growth seen (or, refused before allocating, the growth it would have made).
        used: u64,
        /// The setting in force.
        max: u64,
    },
    /// [`Budget::cancel`] was tripped.
    Cancelled,
}

/// What a finished [`Budget::run_measured`] used.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Usage {
    /// The run's wall-clock time.
    pub elapsed: Duration,
    /// The largest growth of the resident memory seen by the watchdog (`None` where it cannot
    /// be read, or when the run set no memory bound and was not measured).
    pub peak_memory: Option<u64>,
}

const RUNNING: u8 = 0;
const TIME: u8 = 1;
const MEMORY: u8 = 2;
const CANCELLED: u8 = 3;

/// How often the watchdog reads the resident memory and the cancel token.
const POLL: Duration = Duration::from_millis(4);

/// One run's state, shared by the running thread and its watchdog.
#[derive(Debug)]
struct Shared {
    /// `RUNNING`, or why the run must stop.
    tripped: AtomicU8,
    /// The largest memory growth seen; at a trip for memory, the growth that tripped it.
    peak: AtomicU64,
    time: Option<Duration>,
    memory: Option<u64>,
    /// The resident memory when the run started (bytes), when it can be read.
    baseline: Option<u64>,
    /// The enclosing run's state: a nested run stops when the outer one does.
    parent: Option<Arc<Shared>>,
    /// The token that cancels the run.
    cancel: Option<Cancel>,
    /// When the time bound is passed.
    deadline: Option<Instant>,
    /// Set when the run has ended: the watchdog forgets it.
    finished: AtomicBool,
}

impl Shared {
    fn exceeded(&self) -> Option<Exceeded> {
        match self.tripped.load(Ordering::Relaxed) {
            RUNNING => None,
            TIME => Some(Exceeded::Time {
                max: self.time.unwrap_or_default(),
            }),
            MEMORY => Some(Exceeded::Memory {
                used: self.peak.load(Ordering::Relaxed),
                max: self.memory.unwrap_or_default(),
            }),
            _ => Some(Exceeded::Cancelled),
        }
    }

    fn trip(&self, why: u8) {
        let _ = self
            .tripped
            .compare_exchange(RUNNING, why, Ordering::Relaxed, Ordering::Relaxed);
    }
}

thread_local! {
    static SCOPE: RefCell<Option<Arc<Shared>>> = const { RefCell::new(None) };
}

/// The payload [`check`] unwinds with.
struct Unwind {
    what: &'static str,
    exceeded: Exceeded,
}

/// Stops the current run when its budget is spent: call it at the head of every loop whose
/// length or cost the input decides. `what` says what the loop computes, in words that follow
/// "while" (`"factoring a polynomial over ℚ"`); it becomes [`Error::BudgetExceeded`]'s `what`.
///
/// Outside [`Budget::run`] it does nothing. Inside, once a bound is passed it unwinds to the
/// closest [`guard`] or [`Budget::run`] (see the [module](self) documentation).
#[inline]
pub fn check(what: &'static str) {
    let tripped = SCOPE.with(|s| {
        s.borrow()
            .as_ref()
            .is_some_and(|sh| sh.tripped.load(Ordering::Relaxed) != RUNNING)
    });
    if tripped {
        stop(what);
    }
}

/// Refuses, before allocating, `bytes` more bytes that would pass the memory budget: like
/// [`check`], it unwinds with [`Exceeded::Memory`] when the growth so far plus `bytes` is past
/// [`Budget::memory`]. Call it before building a table whose size the input decides.
#[inline]
pub fn reserve(bytes: u64, what: &'static str) {
    check(what);
    let over = SCOPE.with(|s| {
        let s = s.borrow();
        let sh = s.as_ref()?;
        let max = sh.memory?;
        let used = sh.peak.load(Ordering::Relaxed).saturating_add(bytes);
        (used > max).then_some(Exceeded::Memory { used, max })
    });
    if let Some(exceeded) = over {
        std::panic::resume_unwind(Box::new(Unwind { what, exceeded }));
    }
}

/// Whether the current run's budget is spent (without stopping): for a loop that would rather
/// return what it has than unwind.
#[must_use]
pub fn spent() -> bool {
    SCOPE.with(|s| {
        s.borrow()
            .as_ref()
            .is_some_and(|sh| sh.tripped.load(Ordering::Relaxed) != RUNNING)
    })
}

/// Whether a budget is in force on this thread.
#[must_use]
pub fn active() -> bool {
    SCOPE.with(|s| s.borrow().is_some())
}

#[cold]
#[inline(never)]
fn stop(what: &'static str) -> ! {
    let exceeded = SCOPE
        .with(|s| s.borrow().as_ref().and_then(|sh| sh.exceeded()))
        .unwrap_or(Exceeded::Cancelled);
    std::panic::resume_unwind(Box::new(Unwind { what, exceeded }))
}

/// Runs `f`, turning a spent budget inside it into [`Error::BudgetExceeded`]: the boundary
/// where a caller that returns `Result` takes the stop back (the evaluator, around each
/// statement). Any other panic passes through. The budget stays spent, so the caller should
/// give up its computation.
///
/// # Errors
/// [`Error::BudgetExceeded`] when [`check`] stopped `f`.
pub fn guard<R>(f: impl FnOnce() -> R) -> Result<R, Error> {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
        Ok(r) => Ok(r),
        Err(payload) => match payload.downcast::<Unwind>() {
            Ok(u) => Err(Error::BudgetExceeded {
                what: u.what.to_string(),
                exceeded: u.exceeded,
            }),
            Err(other) => std::panic::resume_unwind(other),
        },
    }
}

impl Budget {
    /// No bound at all (no watchdog either).
    #[must_use]
    pub fn unlimited() -> Budget {
        Budget {
            time: None,
            memory: None,
            cancel: None,
        }
    }

    /// Runs `f` within this budget on the current thread (inside an enclosing run, within
    /// both).
    ///
    /// # Errors
    /// [`Error::BudgetExceeded`] when a bound was passed (or the run was cancelled) while `f`
    /// ran: what was being computed and which bound.
    pub fn run<R>(&self, f: impl FnOnce() -> R) -> Result<R, Error> {
        self.run_measured(f).0
    }

    /// [`Budget::run`], and what the run used (its time and the peak growth of the resident
    /// memory, which is measured when [`Budget::memory`] is set).
    pub fn run_measured<R>(&self, f: impl FnOnce() -> R) -> (Result<R, Error>, Usage) {
        let start = Instant::now();
        let parent = SCOPE.with(|s| s.borrow().clone());
        if self.time.is_none() && self.memory.is_none() && self.cancel.is_none() {
            // Nothing to watch: run under the enclosing scope, if any.
            let r = guard(f);
            let usage = Usage {
                elapsed: start.elapsed(),
                peak_memory: None,
            };
            return (r, usage);
        }
        let shared = Arc::new(Shared {
            tripped: AtomicU8::new(RUNNING),
            peak: AtomicU64::new(0),
            time: self.time,
            memory: self.memory,
            baseline: if self.memory.is_some() {
                recent_resident_bytes()
            } else {
                None
            },
            parent,
            cancel: self.cancel.clone(),
            deadline: self.time.and_then(|t| start.checked_add(t)),
            finished: AtomicBool::new(false),
        });
        if let Some(c) = &self.cancel
            && c.is_cancelled()
        {
            shared.trip(CANCELLED);
        }
        watchdog::watch(&shared);
        let previous = SCOPE.with(|s| s.replace(Some(shared.clone())));
        /// Puts the enclosing scope back and lets the watchdog forget the run, also when `f`
        /// unwinds.
        struct Restore(Option<Option<Arc<Shared>>>, Arc<Shared>);
        impl Drop for Restore {
            fn drop(&mut self) {
                self.1.finished.store(true, Ordering::Relaxed);
                if let Some(p) = self.0.take() {
                    SCOPE.with(|s| *s.borrow_mut() = p);
                }
            }
        }
        let restore = Restore(Some(previous), shared.clone());
        let r = guard(f);
        drop(restore);
        let peak = shared.peak.load(Ordering::Relaxed);
        let usage = Usage {
            elapsed: start.elapsed(),
            peak_memory: shared.baseline.map(|_| peak),
        };
        (r, usage)
    }
}

/// The watchdog: one thread for the whole process, started with the first bounded run, that
/// watches every run in force (on every thread, nested ones too) and trips each at its
/// deadline, when the memory grows past its bound, when its token is cancelled or its
/// enclosing run stops. Between runs it sleeps, so that a run costs no thread of its own: a
/// run registers itself and the watchdog wakes to take it into account.
mod watchdog {
    use super::{Arc, Duration, Exceeded, Instant, Ordering, POLL, RUNNING, Shared};
    use super::{CANCELLED, MEMORY, TIME};
    use std::sync::atomic::AtomicU64;
    use std::sync::{Condvar, Mutex, OnceLock, PoisonError};

    /// The runs in force, and the signal that one was added.
    struct Dog {
        runs: Mutex<Vec<Arc<Shared>>>,
        wake: Condvar,
        /// How many runs were ever added (changed under the lock): a run added while the
        /// watchdog was checking is seen before it sleeps again.
        added: AtomicU64,
        /// When the watchdog will wake next, in microseconds since [`super::epoch`]
        /// (`u64::MAX`: only when a run is added; 0: it is awake): a run that needs it no
        /// sooner does not wake it.
        next_wake: AtomicU64,
    }

    /// The watchdog, started on first use; `None` when its thread could not be started (the
    /// runs are then not watched: only a token cancelled before the start stops them).
    fn dog() -> Option<&'static Dog> {
        static DOG: OnceLock<Option<&'static Dog>> = OnceLock::new();
        *DOG.get_or_init(|| {
            let dog: &'static Dog = Box::leak(Box::new(Dog {
                runs: Mutex::new(Vec::new()),
                wake: Condvar::new(),
                added: AtomicU64::new(0),
                next_wake: AtomicU64::new(u64::MAX),
            }));
            std::thread::Builder::new()
                .name("exactdq-budget".into())
                .spawn(move || patrol(dog))
                .ok()
                .map(|_| dog)
        })
    }

    /// Has the watchdog watch `run` until it is finished.
    pub(super) fn watch(run: &Arc<Shared>) {
        let Some(dog) = dog() else { return };
        let mut runs = dog.runs.lock().unwrap_or_else(PoisonError::into_inner);
        runs.retain(|r| !r.finished.load(Ordering::Relaxed));
        runs.push(Arc::clone(run));
        dog.added.fetch_add(1, Ordering::Relaxed);
        // when the run first needs looking at: its deadline, or its first poll
        let polls = run.memory.is_some() || run.cancel.is_some() || run.parent.is_some();
        let due = [
            run.deadline.map(super::micros),
            polls.then(|| super::micros(Instant::now() + POLL)),
        ]
        .into_iter()
        .flatten()
        .min()
        .unwrap_or(u64::MAX);
        let wakes_in_time = due >= dog.next_wake.load(Ordering::Relaxed);
        drop(runs);
        if !wakes_in_time {
            dog.wake.notify_one();
        }
    }

    /// The watchdog's loop: checks every run, then sleeps until the next deadline or poll, or
    /// until a run is added.
    fn patrol(dog: &Dog) {
        let mut runs = dog.runs.lock().unwrap_or_else(PoisonError::into_inner);
        loop {
            runs.retain(|r| !r.finished.load(Ordering::Relaxed));
            // a run already tripped only waits for its end: nothing to watch
            if !runs.iter().any(|r| running(r)) {
                dog.next_wake.store(u64::MAX, Ordering::Relaxed);
                runs = dog.wake.wait(runs).unwrap_or_else(PoisonError::into_inner);
                dog.next_wake.store(0, Ordering::Relaxed);
                continue;
            }
            let watched: Vec<Arc<Shared>> = runs.clone();
            let seen = dog.added.load(Ordering::Relaxed);
            drop(runs);
            let wait = check_all(&watched);
            drop(watched);
            runs = dog.runs.lock().unwrap_or_else(PoisonError::into_inner);
            if dog.added.load(Ordering::Relaxed) != seen {
                continue;
            }
            dog.next_wake
                .store(super::micros(Instant::now() + wait), Ordering::Relaxed);
            runs = dog
                .wake
                .wait_timeout(runs, wait)
                .unwrap_or_else(PoisonError::into_inner)
                .0;
            dog.next_wake.store(0, Ordering::Relaxed);
        }
    }

    /// Whether `r` is still running and unstopped.
    fn running(r: &Shared) -> bool {
        r.tripped.load(Ordering::Relaxed) == RUNNING && !r.finished.load(Ordering::Relaxed)
    }

    /// Checks each run (its deadline, memory, token and enclosing run) and returns how long
    /// the watchdog may sleep.
    fn check_all(runs: &[Arc<Shared>]) -> Duration {
        let now = Instant::now();
        // the resident memory is read once for all the runs that bound it
        let rss = if runs
            .iter()
            .any(|r| running(r) && r.memory.is_some() && r.baseline.is_some())
        {
            super::recent_resident_bytes()
        } else {
            None
        };
        let mut wait = Duration::from_secs(3600);
        for run in runs {
            if !running(run) {
                continue;
            }
            if run.deadline.is_some_and(|d| now >= d) {
                run.trip(TIME);
            }
            if let (Some(base), Some(max), Some(rss)) = (run.baseline, run.memory, rss) {
                let used = rss.saturating_sub(base);
                let peak = run.peak.fetch_max(used, Ordering::Relaxed).max(used);
                if peak > max {
                    run.trip(MEMORY);
                }
            }
            if run.cancel.as_ref().is_some_and(super::Cancel::is_cancelled) {
                run.trip(CANCELLED);
            }
            if let Some(p) = &run.parent
                && let Some(why) = p.exceeded()
            {
                run.trip(match why {
                    Exceeded::Time { .. } => TIME,
                    Exceeded::Memory { .. } => MEMORY,
                    Exceeded::Cancelled => CANCELLED,
                });
            }
            if run.tripped.load(Ordering::Relaxed) != RUNNING {
                continue;
            }
            let polls = run.memory.is_some() || run.cancel.is_some() || run.parent.is_some();
            let next = match run.deadline {
                Some(d) if polls => d.saturating_duration_since(now).min(POLL),
                Some(d) => d.saturating_duration_since(now),
                None => POLL,
            };
            wait = wait.min(next.max(Duration::from_micros(100)));
        }
        wait
    }
}

/// The last reading of the resident memory ([`sampled_resident_bytes`]) and when it was
/// taken, in microseconds since [`epoch`] (0: never).
static SAMPLE: (AtomicU64, AtomicU64) = (AtomicU64::new(0), AtomicU64::new(0));

/// The instant readings are timed from.
fn epoch() -> Instant {
    static EPOCH: std::sync::OnceLock<Instant> = std::sync::OnceLock::new();
    *EPOCH.get_or_init(Instant::now)
}

/// `t` in microseconds since [`epoch`].
fn micros(t: Instant) -> u64 {
    u64::try_from(t.saturating_duration_since(epoch()).as_micros()).unwrap_or(u64::MAX)
}

/// [`resident_bytes`], recorded as the latest sample.
fn sampled_resident_bytes() -> Option<u64> {
    let rss = resident_bytes()?;
    let at = u64::try_from(epoch().elapsed().as_micros())
        .unwrap_or(u64::MAX)
        .max(1);
    SAMPLE.0.store(rss, Ordering::Relaxed);
    SAMPLE.1.store(at, Ordering::Relaxed);
    Some(rss)
}

/// The resident memory as a run's baseline: the watchdog's latest sample when it is younger
/// than one poll (while bounded runs follow one another, the watchdog reads it every
/// [`POLL`]), else a fresh reading — reading `/proc` is most of what starting a run costs.
fn recent_resident_bytes() -> Option<u64> {
    let at = SAMPLE.1.load(Ordering::Relaxed);
    let now = micros(Instant::now());
    let fresh = u64::try_from(POLL.as_micros()).unwrap_or(u64::MAX);
    if at != 0 && now.saturating_sub(at) < fresh {
        return Some(SAMPLE.0.load(Ordering::Relaxed));
    }
    sampled_resident_bytes()
}

/// The process's resident memory in bytes (`VmRSS` of `/proc/self/status`), where it can be
/// read.
#[must_use]
pub fn resident_bytes() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    status_kib(&status, "VmRSS:").map(|k| k.saturating_mul(1024))
}

/// The value in kB of the `key` line of a `/proc/…/status` text.
fn status_kib(status: &str, key: &str) -> Option<u64> {
    let line = status.lines().find(|l| l.starts_with(key))?;
    line[key.len()..].split_whitespace().next()?.parse().ok()
}

/// A duration as a message writes it: `10 s`, `0.25 s`.
pub(crate) fn seconds(d: Duration) -> String {
    if d.subsec_nanos() == 0 {
        return format!("{} s", d.as_secs());
    }
    let digits = format!("{:.6}", d.as_secs_f64());
    let digits = digits.trim_end_matches('0').trim_end_matches('.');
    if digits == "0" {
        format!("{} ns", d.as_nanos())
    } else {
        format!("{digits} s")
    }
}

/// A byte count as a message writes it, in binary units: `1 GiB`, `512 MiB`, `1.5 GiB`, `900 B`.
pub(crate) fn bytes(n: u64) -> String {
    const UNITS: [(&str, u32); 4] = [("TiB", 40), ("GiB", 30), ("MiB", 20), ("KiB", 10)];
    for (unit, shift) in UNITS {
        if n >= 1 << shift {
            let v = n as f64 / (1u64 << shift) as f64;
            let r = (v * 10.0).round() / 10.0;
            return if r.fract() == 0.0 {
                format!("{} {unit}", r as u64)
            } else {
                format!("{r} {unit}")
            };
        }
    }
    format!("{n} B")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spin() -> ! {
        loop {
            check("spinning");
        }
    }

    #[test]
    fn no_budget_is_free_and_check_does_nothing() {
        assert!(!active());
        for _ in 0..1000 {
            check("nothing");
        }
        assert!(!spent());
    }

    #[test]
    fn the_time_budget_stops_a_loop_within_milliseconds() {
        let b = Budget {
            time: Some(Duration::from_millis(30)),
            ..Budget::unlimited()
        };
        let (r, usage) = b.run_measured(|| spin());
        let Err(Error::BudgetExceeded { what, exceeded }) = r else {
            panic!("the loop was not stopped")
        };
        assert_eq!(what, "spinning");
        assert_eq!(
            exceeded,
            Exceeded::Time {
                max: Duration::from_millis(30)
            }
        );
        assert!(usage.elapsed >= Duration::from_millis(30));
        assert!(usage.elapsed < Duration::from_secs(5), "{usage:?}");
        assert!(!active(), "the scope is left");
    }

    #[test]
    fn the_memory_budget_stops_a_growing_loop() {
        if resident_bytes().is_none() {
            return; // no /proc: memory is not measured here
        }
        let b = Budget {
            memory: Some(64 << 20),
            ..Budget::unlimited()
        };
        let mut kept: Vec<Vec<u8>> = Vec::new();
        let r = b.run(|| {
            loop {
                check("growing");
                kept.push(vec![1u8; 1 << 20]);
            }
        });
        let Err(Error::BudgetExceeded {
            exceeded: Exceeded::Memory { used, max },
            ..
        }) = r
        else {
            panic!("{r:?}")
        };
        assert_eq!(max, 64 << 20);
        assert!(used > max);
        // A few polls' worth of megabytes at most past the bound.
        assert!(kept.len() < 2000, "{} MiB kept", kept.len());
    }

    #[test]
    fn reserve_refuses_before_allocating() {
        let b = Budget {
            memory: Some(1 << 20),
            ..Budget::unlimited()
        };
        let r = b.run(|| reserve(1 << 40, "building a huge table"));
        assert!(matches!(
            r,
            Err(Error::BudgetExceeded { ref what, exceeded: Exceeded::Memory { max: 1048576, .. } })
                if what == "building a huge table"
        ));
    }

    #[test]
    fn a_nested_run_stops_with_the_outer_one_and_restores_it() {
        let outer = Budget {
            time: Some(Duration::from_millis(30)),
            ..Budget::unlimited()
        };
        let r = outer.run(|| {
            let inner = Budget {
                memory: Some(1 << 40),
                ..Budget::unlimited()
            };
            let e = inner.run(|| spin());
            assert!(active(), "the outer scope is back");
            e
        });
        assert!(matches!(
            r,
            Ok(Err(Error::BudgetExceeded {
                exceeded: Exceeded::Time { .. },
                ..
            }))
        ));
    }

    #[test]
    fn other_panics_pass_through() {
        let r = std::panic::catch_unwind(|| Budget::default().run(|| panic!("a real bug")));
        assert!(r.is_err());
        assert!(!active());
    }

    #[test]
    fn a_cancelled_token_stops_the_run_before_it_starts() {
        let c = Cancel::new();
        c.cancel();
        let b = Budget {
            cancel: Some(c),
            ..Budget::unlimited()
        };
        assert!(matches!(
            b.run(|| spin()),
            Err(Error::BudgetExceeded {
                exceeded: Exceeded::Cancelled,
                ..
            })
        ));
    }

    #[test]
    fn messages_write_seconds_and_binary_units() {
        assert_eq!(seconds(Duration::from_secs(10)), "10 s");
        assert_eq!(seconds(Duration::from_millis(250)), "0.25 s");
        assert_eq!(seconds(Duration::from_micros(1)), "0.000001 s");
        assert_eq!(seconds(Duration::from_nanos(20)), "20 ns");
        assert_eq!(bytes(1 << 30), "1 GiB");
        assert_eq!(bytes(3 << 29), "1.5 GiB");
        assert_eq!(bytes(512 << 20), "512 MiB");
        assert_eq!(bytes(900), "900 B");
    }

    #[test]
    fn status_lines_are_read_in_kib() {
        let s = "Name:\tx\nVmHWM:\t  2048 kB\nVmRSS:\t  1024 kB\n";
        assert_eq!(status_kib(s, "VmRSS:"), Some(1024));
        assert_eq!(status_kib(s, "VmHWM:"), Some(2048));
        assert_eq!(status_kib(s, "VmSwap:"), None);
    }
}
