//! Observers: hooks called by the executor at the start, after every
//! main-loop iteration and at the end (argmin's observers). A progress bar,
//! a log writer or a convergence recorder is an observer.
//!
//! How often `on_iteration` runs is the [`ObserverMode`] it was registered
//! with ([`crate::Executor::observe_with`]; argmin's `ObserverMode` is the
//! model). An observer can end a run: after each `on_start`/`on_iteration`
//! call the executor asks [`Observer::should_stop`], and a `true` stops the run
//! before the next batch with [`crate::StopReason::Observer`]
//! (`architecture.md`, executor).

use std::time::Duration;

use crate::executor::RunResult;
use crate::solution::Solution;

/// A snapshot of a running optimization.
#[derive(Debug, Clone, Copy)]
pub struct Progress<'a> {
    /// Algorithm name.
    pub algorithm: &'a str,
    /// Problem name.
    pub problem: &'a str,
    /// Completed main-loop iterations.
    pub iteration: usize,
    /// T, fixed from the budget.
    pub max_iterations: usize,
    /// Evaluations so far.
    pub evaluations: usize,
    /// Wall time so far.
    pub elapsed: Duration,
    /// Fraction of the budget used, in [0, 1].
    pub fraction: f64,
    /// The current Pareto-set approximation.
    pub pareto_set: &'a [Solution],
}

/// When the executor calls [`Observer::on_iteration`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ObserverMode {
    /// After every completed main-loop iteration (the default).
    #[default]
    Always,
    /// Never (`on_start` and `on_finish` still run).
    Never,
    /// After iterations `k, 2k, 3k, …` (k ≥ 1).
    Every(usize),
    /// When the ideal point of the Pareto set improves in at least one
    /// objective over the one last shown to this observer (with one
    /// objective: a new best).
    NewBest,
}

/// Receives progress events. Every method has an empty default.
pub trait Observer {
    /// Called once after the initial population is evaluated.
    fn on_start(&mut self, _progress: &Progress<'_>) {}
    /// Called after completed main-loop iterations, as the observer's
    /// [`ObserverMode`] says.
    fn on_iteration(&mut self, _progress: &Progress<'_>) {}
    /// Called once with the final result.
    fn on_finish(&mut self, _result: &RunResult) {}
    /// Asked right after each `on_start` and `on_iteration` call: `true` ends
    /// the run before its next batch, with [`crate::StopReason::Observer`].
    fn should_stop(&self) -> bool {
        false
    }
}
