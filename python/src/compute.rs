//! Running exactdq from Python: off the GIL, on a worker thread, under the budget, and
//! stopped by Ctrl-C.
//!
//! Python runs its signal handlers only on the main thread, and only when that thread holds
//! the GIL. So the work runs on a worker thread while the calling thread waits with the GIL
//! released, waking every few milliseconds to ask Python whether a signal came
//! ([`Python::check_signals`]). When one did (a `KeyboardInterrupt`), it cancels the work
//! through the budget's [`Cancel`] token — the very check the CLI's time and memory limits
//! use — and raises the interrupt at once; the worker stops within milliseconds (the checks
//! sit in every loop of the arithmetic) and is free again.
//!
//! The workers are kept between calls (starting a thread costs more than a small product):
//! a call takes an idle one, or starts one when none is idle.

use std::sync::mpsc::{self, Sender};
use std::sync::{Arc, Condvar, Mutex, PoisonError};
use std::time::Duration;

use exactdq::budget::Cancel;
use exactdq::language::{LangError, Options, Span};
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;

use crate::errors;

/// How often the waiting thread asks Python for signals.
const POLL: Duration = Duration::from_millis(20);

/// The most idle workers kept.
const MAX_IDLE: usize = 4;

/// The stack of a worker: the evaluator's walks recurse as deep as the input nests (bounded
/// by the language's `max_depth`), so a worker gets a main thread's room.
const STACK: usize = 64 << 20;

/// A job for a worker.
type Job = Box<dyn FnOnce() + Send>;

/// The idle workers, each waiting on its channel.
static IDLE: Mutex<Vec<Sender<Job>>> = Mutex::new(Vec::new());

/// Runs `job` on an idle worker, or on a new one.
fn submit(mut job: Job) -> Result<(), String> {
    loop {
        let idle = IDLE.lock().unwrap_or_else(PoisonError::into_inner).pop();
        let Some(worker) = idle else { break };
        match worker.send(job) {
            Ok(()) => return Ok(()),
            // that worker is gone: try the next
            Err(mpsc::SendError(j)) => job = j,
        }
    }
    let (tx, rx) = mpsc::channel::<Job>();
    let own = tx.clone();
    std::thread::Builder::new()
        .name("exactdq".into())
        .stack_size(STACK)
        .spawn(move || {
            for job in rx.iter() {
                job();
                let mut idle = IDLE.lock().unwrap_or_else(PoisonError::into_inner);
                if idle.len() >= MAX_IDLE {
                    return;
                }
                idle.push(own.clone());
            }
        })
        .map_err(|e| e.to_string())?;
    // the channel holds the job until the new worker takes it
    tx.send(job).map_err(|_| "the worker stopped".to_string())
}

/// Where a worker puts its result, and the signal that it did.
struct Slot<R> {
    result: Mutex<Option<std::thread::Result<R>>>,
    done: Condvar,
}

/// Runs `work` with `options` (its budget given a fresh cancel token), off the GIL on a worker
/// thread, and returns its result; a `LangError` becomes the matching Python exception, and
/// Ctrl-C stops the work and raises `KeyboardInterrupt`.
pub(crate) fn compute<R: Send + 'static>(
    py: Python<'_>,
    options: &Options,
    work: impl FnOnce(&Options) -> Result<R, LangError> + Send + 'static,
) -> PyResult<R> {
    let cancel = Cancel::new();
    let mut options = options.clone();
    options.budget.cancel = Some(cancel.clone());
    let slot = Arc::new(Slot {
        result: Mutex::new(None),
        done: Condvar::new(),
    });
    let filled = Arc::clone(&slot);
    let job: Job = Box::new(move || {
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| work(&options)));
        *filled.result.lock().unwrap_or_else(PoisonError::into_inner) = Some(r);
        filled.done.notify_all();
    });
    submit(job).map_err(|why| {
        PyRuntimeError::new_err(format!("exactdq could not start its worker thread: {why}"))
    })?;
    loop {
        let taken = py.detach(|| {
            let guard = slot.result.lock().unwrap_or_else(PoisonError::into_inner);
            let (mut guard, _) = slot
                .done
                .wait_timeout_while(guard, POLL, |r| r.is_none())
                .unwrap_or_else(PoisonError::into_inner);
            guard.take()
        });
        match taken {
            Some(Ok(Ok(r))) => return Ok(r),
            Some(Ok(Err(e))) => return Err(errors::lang_error(py, &e)),
            Some(Err(panic)) => {
                return Err(PyRuntimeError::new_err(format!(
                    "exactdq stopped on an internal error (please report it): {}",
                    panic_text(&panic)
                )));
            }
            None => {
                if let Err(e) = py.check_signals() {
                    // the worker stops at its next check and goes back to the idle ones
                    cancel.cancel();
                    return Err(e);
                }
            }
        }
    }
}

/// Runs `f` as [`compute`] does, within the default budget: for writing values and reports,
/// which can take long for large ones.
pub(crate) fn written<R: Send + 'static>(
    py: Python<'_>,
    f: impl FnOnce() -> R + Send + 'static,
) -> PyResult<R> {
    compute(py, &Options::default(), move |o| {
        o.budget
            .run(f)
            .map_err(|e| LangError::from_math(Span::new(0, 0), e))
    })
}

/// The message of a panic's payload.
fn panic_text(payload: &Box<dyn std::any::Any + Send>) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "a panic without a message".to_string()
    }
}
