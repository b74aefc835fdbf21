//! Termination criteria with progress in [0, 1] (pymoo's termination).
//!
//! The iteration count T that every schedule needs (`c(t)`, `F_t`, the
//! opposition probability, MOPSO's mutation probability) is fixed **before**
//! the run from the budget (`algorithms.md` §0.1): an iteration budget gives T
//! directly; an evaluation budget E gives `T = ⌈(E − N)/n_it⌉` (`n_it`: the
//! evaluations of one iteration, N for most algorithms). A wall-time limit
//! only cuts a run short and marks it non-reproducible; it never changes T.
//!
//! **Evaluation budgets are exact** (issue 13, item 4): a run under
//! `MaxEvaluations(E)` performs exactly E evaluations. The executor hands the
//! algorithm only the first [`Termination::remaining_evaluations`] points of
//! a batch that would overshoot, so the last iteration is cut short — the
//! same way for every algorithm, including the initial constraint-driven
//! replacements of PVDE-MOJS, which count against E. T is rounded up so that
//! a budget that is not `N + k·n_it` still gets its partial last iteration
//! (for `E = N + k·n_it`, the usual budgets 5,100 and 300,000 with N = 100,
//! the ceiling and the floor of `algorithms.md` §0.1 agree).

use std::time::Duration;

use crate::error::MooError;

/// When a run stops.
#[derive(Debug, Clone, PartialEq)]
pub enum Termination {
    /// After this many main-loop iterations.
    MaxIterations(usize),
    /// After exactly this many evaluations (initial evaluations included;
    /// the last batch is cut to what is left).
    MaxEvaluations(usize),
    /// After this much wall time (cuts the run short; not reproducible).
    WallTime(Duration),
    /// Stops as soon as any criterion is met.
    Any(Vec<Termination>),
    /// Stops once every criterion is met.
    All(Vec<Termination>),
}

/// Why a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// The iteration budget T was reached.
    MaxIterations,
    /// The evaluation budget was spent.
    MaxEvaluations,
    /// The wall-time limit was reached (result not reproducible).
    WallTime,
    /// The run's [`crate::CancelToken`] was cancelled (result not reproducible).
    Cancelled,
    /// An observer asked to stop ([`crate::observer::Observer::should_stop`]);
    /// reproducible as long as the observer decides from the run's state, not
    /// from the wall time.
    Observer,
}

impl StopReason {
    /// False for the reasons that depend on timing (wall time, cancellation).
    pub fn is_reproducible(self) -> bool {
        !matches!(self, StopReason::WallTime | StopReason::Cancelled)
    }
}

/// How far a run is, as the executor sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Budget {
    /// Completed main-loop iterations.
    pub iteration: usize,
    /// Evaluations so far.
    pub evaluations: usize,
    /// Wall time so far.
    pub elapsed: Duration,
}

impl Termination {
    /// The iteration count T implied by the budget, for an algorithm that
    /// spends `initial` evaluations on its first population and `per_iteration`
    /// per iteration. `None` when no criterion bounds the iterations (a pure
    /// wall-time limit), which the executor refuses.
    pub fn max_iterations(&self, initial: usize, per_iteration: usize) -> Option<usize> {
        match self {
            Termination::MaxIterations(t) => Some(*t),
            Termination::MaxEvaluations(e) => {
                let per = per_iteration.max(1);
                Some(e.saturating_sub(initial).div_ceil(per))
            }
            Termination::WallTime(_) => None,
            Termination::Any(list) => list
                .iter()
                .filter_map(|c| c.max_iterations(initial, per_iteration))
                .min(),
            Termination::All(list) => {
                let ts: Vec<Option<usize>> = list
                    .iter()
                    .map(|c| c.max_iterations(initial, per_iteration))
                    .collect();
                if ts.iter().any(Option::is_none) {
                    None
                } else {
                    ts.into_iter().flatten().max()
                }
            }
        }
    }

    /// Checks the criterion is usable: budgets are positive and T can be fixed.
    pub fn validate(&self, initial: usize, per_iteration: usize) -> Result<usize, MooError> {
        self.check_positive()?;
        match self.max_iterations(initial, per_iteration) {
            Some(t) => Ok(t),
            None => Err(MooError::InvalidTermination(
                "a wall-time limit alone cannot fix the iteration count T; add an iteration or evaluation budget".into(),
            )),
        }
    }

    fn check_positive(&self) -> Result<(), MooError> {
        match self {
            Termination::MaxIterations(0) => Err(MooError::InvalidTermination(
                "max iterations must be at least 1".into(),
            )),
            Termination::MaxEvaluations(0) => Err(MooError::InvalidTermination(
                "max evaluations must be at least 1".into(),
            )),
            Termination::WallTime(d) if d.is_zero() => Err(MooError::InvalidTermination(
                "wall-time limit must be positive".into(),
            )),
            Termination::Any(list) | Termination::All(list) => {
                if list.is_empty() {
                    return Err(MooError::InvalidTermination(
                        "an any/all combination needs at least one criterion".into(),
                    ));
                }
                list.iter().try_for_each(Termination::check_positive)
            }
            _ => Ok(()),
        }
    }

    /// Progress in [0, 1]; `any` takes the maximum of its parts, `all` the
    /// minimum. `t_max` is the fixed iteration count T.
    pub fn progress(&self, budget: &Budget, t_max: usize) -> f64 {
        let frac = match self {
            Termination::MaxIterations(t) => ratio(budget.iteration, *t.min(&t_max).max(&1)),
            Termination::MaxEvaluations(e) => ratio(budget.evaluations, (*e).max(1)),
            Termination::WallTime(d) => budget.elapsed.as_secs_f64() / d.as_secs_f64(),
            Termination::Any(list) => list
                .iter()
                .map(|c| c.progress(budget, t_max))
                .fold(0.0, f64::max),
            Termination::All(list) => list
                .iter()
                .map(|c| c.progress(budget, t_max))
                .fold(1.0, f64::min),
        };
        frac.clamp(0.0, 1.0)
    }

    /// How many more evaluations the budget allows after `evaluations`
    /// (`None`: no evaluation cap). `any` takes the smallest cap of its
    /// parts; `all` caps only when every part does (the largest), since it
    /// runs until every criterion is met.
    ///
    /// ```
    /// use moo::Termination;
    /// assert_eq!(Termination::MaxEvaluations(5150).remaining_evaluations(5100), Some(50));
    /// assert_eq!(Termination::MaxIterations(5).remaining_evaluations(5100), None);
    /// ```
    pub fn remaining_evaluations(&self, evaluations: usize) -> Option<usize> {
        match self {
            Termination::MaxIterations(_) | Termination::WallTime(_) => None,
            Termination::MaxEvaluations(e) => Some(e.saturating_sub(evaluations)),
            Termination::Any(list) => list
                .iter()
                .filter_map(|c| c.remaining_evaluations(evaluations))
                .min(),
            Termination::All(list) => {
                let caps: Vec<Option<usize>> = list
                    .iter()
                    .map(|c| c.remaining_evaluations(evaluations))
                    .collect();
                if caps.iter().any(Option::is_none) {
                    None
                } else {
                    caps.into_iter().flatten().max()
                }
            }
        }
    }

    /// Whether the run must stop before starting the next batch; `t_max` is
    /// the fixed T. An evaluation budget stops once it is spent (a batch
    /// that would overshoot is cut by the executor instead, see
    /// [`Termination::remaining_evaluations`]).
    pub fn should_stop(&self, budget: &Budget, t_max: usize) -> Option<StopReason> {
        match self {
            Termination::MaxIterations(_) => {
                (budget.iteration >= t_max).then_some(StopReason::MaxIterations)
            }
            Termination::MaxEvaluations(e) => (budget.evaluations >= *e
                || budget.iteration >= t_max)
                .then_some(StopReason::MaxEvaluations),
            Termination::WallTime(d) => (budget.elapsed >= *d).then_some(StopReason::WallTime),
            Termination::Any(list) => list.iter().find_map(|c| c.should_stop(budget, t_max)),
            Termination::All(list) => {
                let reasons: Vec<Option<StopReason>> =
                    list.iter().map(|c| c.should_stop(budget, t_max)).collect();
                if reasons.iter().all(Option::is_some) {
                    reasons.into_iter().flatten().next()
                } else {
                    None
                }
            }
        }
    }
}

fn ratio(a: usize, b: usize) -> f64 {
    a as f64 / b as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn t_from_evaluation_budget() {
        // algorithms.md §0.1: T = ⌊(E − N)/N⌋
        let t = Termination::MaxEvaluations(300_000);
        assert_eq!(t.max_iterations(100, 100), Some(2999));
        assert_eq!(
            Termination::MaxEvaluations(5100).max_iterations(100, 100),
            Some(50)
        );
        // a budget that is not N + k·N gets a partial last iteration
        assert_eq!(
            Termination::MaxEvaluations(150).max_iterations(100, 100),
            Some(1)
        );
        assert_eq!(
            Termination::MaxEvaluations(5_150).max_iterations(100, 100),
            Some(51)
        );
        assert_eq!(
            Termination::MaxEvaluations(60).max_iterations(100, 100),
            Some(0)
        );
        let any = Termination::Any(vec![
            Termination::MaxEvaluations(500),
            Termination::MaxEvaluations(300),
        ]);
        assert_eq!(any.remaining_evaluations(100), Some(200));
        let all = Termination::All(vec![
            Termination::MaxEvaluations(500),
            Termination::MaxIterations(3),
        ]);
        assert_eq!(all.remaining_evaluations(100), None);
        assert_eq!(
            Termination::MaxEvaluations(50).remaining_evaluations(80),
            Some(0)
        );
    }

    #[test]
    fn combinators() {
        let any = Termination::Any(vec![
            Termination::MaxIterations(10),
            Termination::MaxEvaluations(5100),
        ]);
        assert_eq!(any.max_iterations(100, 100), Some(10));
        let all = Termination::All(vec![
            Termination::MaxIterations(10),
            Termination::MaxEvaluations(5100),
        ]);
        assert_eq!(all.max_iterations(100, 100), Some(50));
        let b = Budget {
            iteration: 10,
            evaluations: 1100,
            elapsed: Duration::ZERO,
        };
        assert_eq!(any.should_stop(&b, 10), Some(StopReason::MaxIterations));
        assert_eq!(all.should_stop(&b, 50), None);
        assert!((any.progress(&b, 10) - 1.0).abs() < 1e-12);
        assert!((all.progress(&b, 50) - 1100.0 / 5100.0).abs() < 1e-12);
    }

    #[test]
    fn wall_time_alone_is_refused() {
        let w = Termination::WallTime(Duration::from_secs(1));
        assert!(w.validate(100, 100).is_err());
        assert!(Termination::MaxIterations(0).validate(100, 100).is_err());
        assert!(Termination::Any(vec![]).validate(100, 100).is_err());
        let ok = Termination::Any(vec![w, Termination::MaxIterations(3)]);
        assert_eq!(ok.validate(100, 100), Ok(3));
    }
}
