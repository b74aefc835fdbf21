//! Cooperative cancellation of a run (issue #15, class 6; `architecture.md`, executor).
//!
//! A [`CancelToken`] is a shared flag. Whoever wants a run to stop (a signal handler, a UI)
//! calls [`CancelToken::cancel`]; the [`crate::Executor`] checks the flag at its safe points —
//! before each batch of evaluations, i.e. between iterations, never inside `tell` — and ends
//! the run with [`crate::StopReason::Cancelled`]. A cancelled result is not reproducible (where
//! it stopped depends on timing), so callers normally discard it.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// A shared cancel flag; clones share it.
///
/// ```
/// let token = moo::CancelToken::new();
/// let seen_by_worker = token.clone();
/// assert!(!seen_by_worker.is_cancelled());
/// token.cancel();
/// assert!(seen_by_worker.is_cancelled());
/// ```
#[derive(Debug, Clone, Default)]
pub struct CancelToken {
    flag: Arc<AtomicBool>,
}

impl CancelToken {
    /// A token not yet cancelled.
    pub fn new() -> Self {
        Self::default()
    }

    /// A token over an existing flag (e.g. one a signal handler sets).
    pub fn from_flag(flag: Arc<AtomicBool>) -> Self {
        Self { flag }
    }

    /// The shared flag itself (to hand to a signal handler).
    pub fn flag(&self) -> &Arc<AtomicBool> {
        &self.flag
    }

    /// Asks every holder to stop at its next safe point.
    pub fn cancel(&self) {
        self.flag.store(true, Ordering::SeqCst);
    }

    /// True once [`CancelToken::cancel`] was called (or the flag was set).
    pub fn is_cancelled(&self) -> bool {
        self.flag.load(Ordering::SeqCst)
    }
}

/// Two tokens are equal when they share one flag.
impl PartialEq for CancelToken {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.flag, &other.flag)
    }
}
