//! Observers: hooks called by the executor at the start, after every
//! main-loop iteration and at the end (argmin's observers). A progress bar,
//! a log writer or a convergence recorder is an observer.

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

/// Receives progress events. Every method has an empty default.
pub trait Observer {
    /// Called once after the initial population is evaluated.
    fn on_start(&mut self, _progress: &Progress<'_>) {}
    /// Called after each completed main-loop iteration.
    fn on_iteration(&mut self, _progress: &Progress<'_>) {}
    /// Called once with the final result.
    fn on_finish(&mut self, _result: &RunResult) {}
}
