//! The executor: runs an ask/tell [`Algorithm`] on a [`Problem`], evaluating
//! every batch in parallel with rayon, counting evaluations, applying the
//! termination criterion and calling observers (argmin's `Executor`, pymoo's
//! `minimize`).
//!
//! Parallel evaluation collects results in index order, so the algorithm sees
//! exactly the same batch whatever the thread count: together with the
//! per-site random streams this makes a run bit-identical for 1 or N threads
//! (`architecture.md`, Conventions). Only a wall-time stop breaks that, and
//! the result says so (`reproducible = false`).
//!
//! The executor owns the run's lifecycle (issue 12 item 4): the initialised
//! flag and the iteration count live in the [`Context`] it hands to `ask` and
//! `tell`, and each `tell`'s [`Step`](crate::algorithm::Step) advances them,
//! so no algorithm keeps its own copy. Observers are called as their
//! [`ObserverMode`] says and may end the run ([`StopReason::Observer`]); a
//! [`crate::CancelToken`] ends it at the next batch ([`StopReason::Cancelled`]).

use std::borrow::Cow;
use std::time::{Duration, Instant};

use rayon::prelude::*;

use crate::algorithm::{Algorithm, Context};
use crate::error::MooError;
use crate::observer::{Observer, ObserverMode, Progress};
use crate::problem::{evaluate_checked, validate_problem, Evaluation, Problem};
use crate::rng::RngStreams;
use crate::solution::Solution;
use crate::termination::{Budget, StopReason, Termination};

/// One row of the per-iteration history.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct IterationRecord {
    /// Completed iteration (0 = after initialisation).
    pub iteration: usize,
    /// Evaluations so far.
    pub evaluations: usize,
    /// Size of the Pareto-set approximation.
    pub pareto_set_size: usize,
    /// Component-wise minimum of the Pareto set's objectives.
    pub ideal_point: Vec<f64>,
    /// Wall time so far, seconds.
    pub elapsed_s: f64,
}

/// What a run returns.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// Algorithm name.
    pub algorithm: String,
    /// Problem name.
    pub problem: String,
    /// Run seed.
    pub seed: u64,
    /// Threads used for evaluation.
    pub threads: usize,
    /// Final population.
    pub population: Vec<Solution>,
    /// Final Pareto-set approximation (the archive).
    pub pareto_set: Vec<Solution>,
    /// Evaluations performed (initial ones included).
    pub evaluations: usize,
    /// Completed main-loop iterations.
    pub iterations: usize,
    /// T, fixed from the budget before the run.
    pub max_iterations: usize,
    /// Per-iteration history, starting with the state after initialisation.
    pub history: Vec<IterationRecord>,
    /// Wall time of the whole run.
    pub elapsed: Duration,
    /// Which criterion ended the run.
    pub stopped_by: StopReason,
    /// False when a wall-time limit cut the run short.
    pub reproducible: bool,
    /// How many of the problem's [`Problem::seeds`] entered the initial population.
    pub seeded: usize,
    /// Wall time of the [`Problem::seeds`] call (part of [`RunResult::elapsed`]).
    pub seeding_elapsed: Duration,
}

/// An observer with its mode and, for [`ObserverMode::NewBest`], the ideal
/// point it was last shown.
struct Registered<'a> {
    observer: &'a mut dyn Observer,
    mode: ObserverMode,
    best: Vec<f64>,
}

impl Registered<'_> {
    /// Whether `on_iteration` is due after `iteration` with this ideal point
    /// (and, for `NewBest`, remembers it).
    fn due(&mut self, iteration: usize, ideal: &[f64]) -> bool {
        match self.mode {
            ObserverMode::Always => true,
            ObserverMode::Never => false,
            ObserverMode::Every(k) => k > 0 && iteration.is_multiple_of(k),
            ObserverMode::NewBest => {
                let improved = self.best.len() != ideal.len()
                    || ideal.iter().zip(&self.best).any(|(new, old)| new < old);
                if improved {
                    self.best = ideal.to_vec();
                }
                improved
            }
        }
    }
}

/// Default share of the population N that problem seeds may take (10 %).
pub const DEFAULT_SEED_FRACTION: f64 = 0.1;

/// How many seeds enter a population of `n`: at most `⌊fraction · n⌋`, at most `offered`.
pub fn seed_count(fraction: f64, n: usize, offered: usize) -> usize {
    ((fraction * n as f64).floor() as usize).min(offered).min(n)
}

/// Runs an algorithm on a problem.
///
/// ```
/// use moo::algorithms::random_search::RandomSearch;
/// use moo::executor::Executor;
/// use moo::termination::Termination;
/// use moo::testing::Schaffer2;
///
/// let problem = Schaffer2::new(2);
/// let result = Executor::new(&problem, RandomSearch::new(20))
///     .seed(7)
///     .termination(Termination::MaxEvaluations(200))
///     .run()
///     .unwrap();
/// assert_eq!(result.evaluations, 200);
/// assert!(!result.pareto_set.is_empty());
/// ```
pub struct Executor<'a, A: Algorithm> {
    problem: &'a dyn Problem,
    algorithm: A,
    seed: u64,
    termination: Termination,
    threads: Option<usize>,
    observers: Vec<Registered<'a>>,
    cancel: Option<crate::CancelToken>,
    seed_fraction: f64,
}

impl<A: Algorithm> std::fmt::Debug for Executor<'_, A> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Executor")
            .field("problem", &self.problem.name())
            .field("algorithm", &self.algorithm.name())
            .field("seed", &self.seed)
            .field("termination", &self.termination)
            .field("threads", &self.threads)
            .finish()
    }
}

impl<'a, A: Algorithm> Executor<'a, A> {
    /// An executor with seed 0, 100 iterations and the global thread pool.
    pub fn new(problem: &'a dyn Problem, algorithm: A) -> Self {
        Self {
            problem,
            algorithm,
            seed: 0,
            termination: Termination::MaxIterations(100),
            threads: None,
            observers: Vec::new(),
            cancel: None,
            seed_fraction: DEFAULT_SEED_FRACTION,
        }
    }

    /// Sets the run seed.
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Sets the termination criterion.
    pub fn termination(mut self, termination: Termination) -> Self {
        self.termination = termination;
        self
    }

    /// Evaluates on a dedicated pool of `threads` threads (`None`: rayon's
    /// global pool). Zero threads is rejected by [`Executor::run`].
    pub fn threads(mut self, threads: Option<usize>) -> Self {
        self.threads = threads;
        self
    }

    /// Stops the run at the next safe point (before a batch of evaluations) once `token` is
    /// cancelled; the result then says [`StopReason::Cancelled`] and is not reproducible.
    pub fn cancel_on(mut self, token: crate::CancelToken) -> Self {
        self.cancel = Some(token);
        self
    }

    /// The largest share of the population N that the problem's [`Problem::seeds`] may take
    /// (default [`DEFAULT_SEED_FRACTION`]; 0 turns seeding off). Seeds overwrite the **last**
    /// `k = ⌊fraction · N⌋` (at most as many as offered) decision vectors of the algorithm's first
    /// initial batch, clamped into the bounds, before that batch is evaluated; the rest of the
    /// batch is the algorithm's own initialisation, drawn exactly as without seeds. A fraction
    /// outside `[0, 1]` is rejected by [`Executor::run`].
    pub fn seed_fraction(mut self, fraction: f64) -> Self {
        self.seed_fraction = fraction;
        self
    }

    /// Adds an observer called after every completed iteration
    /// ([`ObserverMode::Always`]).
    pub fn observe(self, observer: &'a mut dyn Observer) -> Self {
        self.observe_with(observer, ObserverMode::Always)
    }

    /// Adds an observer called as `mode` says (argmin's `ObserverMode`): its
    /// `on_start` and `on_finish` are always called, `on_iteration` after every
    /// completed iteration, never, every k-th iteration, or when the ideal
    /// point improves. `Every(0)` is rejected by [`Executor::run`].
    pub fn observe_with(mut self, observer: &'a mut dyn Observer, mode: ObserverMode) -> Self {
        self.observers.push(Registered {
            observer,
            mode,
            best: Vec::new(),
        });
        self
    }

    /// Runs to termination and returns the result.
    pub fn run(self) -> Result<RunResult, MooError> {
        if self
            .observers
            .iter()
            .any(|o| o.mode == ObserverMode::Every(0))
        {
            return Err(MooError::InvalidParameter {
                algorithm: "executor".into(),
                name: "observer mode".into(),
                value: "Every(0)".into(),
                expected: "Every(k) with k >= 1 (Never to silence an observer)".into(),
            });
        }
        if !(0.0..=1.0).contains(&self.seed_fraction) {
            return Err(MooError::InvalidParameter {
                algorithm: "executor".into(),
                name: "seed_fraction".into(),
                value: self.seed_fraction.to_string(),
                expected: "a share of the population in [0, 1]".into(),
            });
        }
        let pool = match self.threads {
            Some(0) => {
                return Err(MooError::InvalidParameter {
                    algorithm: "executor".into(),
                    name: "threads".into(),
                    value: "0".into(),
                    expected: "at least 1 thread".into(),
                })
            }
            Some(n) => Some(
                rayon::ThreadPoolBuilder::new()
                    .num_threads(n)
                    .build()
                    .map_err(|e| MooError::InvalidParameter {
                        algorithm: "executor".into(),
                        name: "threads".into(),
                        value: n.to_string(),
                        expected: format!("a thread pool that can be built ({e})"),
                    })?,
            ),
            None => None,
        };
        self.run_in_pool(pool.as_ref())
    }

    fn run_in_pool(mut self, pool: Option<&rayon::ThreadPool>) -> Result<RunResult, MooError> {
        let problem = self.problem;
        let threads = pool.map_or_else(rayon::current_num_threads, |p| p.current_num_threads());
        // A one-point batch (steady-state algorithms such as MOEA/D) is evaluated on this
        // thread: handing it to a pool costs more than the evaluation, and the result is the same.
        let evaluate = |batch: Vec<Vec<f64>>| match pool {
            _ if batch.len() == 1 => evaluate_batch_here(problem, batch),
            Some(p) => p.install(|| evaluate_batch(problem, batch)),
            None => evaluate_batch(problem, batch),
        };
        validate_problem(problem)?;
        self.algorithm.validate(problem)?;
        let n = self.algorithm.population_size();
        let per_iteration = self.algorithm.evaluations_per_iteration();
        let max_iterations = self.termination.validate(n, per_iteration)?;
        // The lifecycle (initialised flag, iteration count) lives here, in the context the
        // algorithm reads; `tell`'s `Step` advances it.
        let mut ctx = Context::new(problem, RngStreams::new(self.seed), max_iterations);
        let start = Instant::now();
        let mut seeds = if self.seed_fraction > 0.0 {
            checked_seeds(problem)?
        } else {
            Vec::new()
        };
        let seeding_elapsed = start.elapsed();
        seeds.truncate(seed_count(self.seed_fraction, n, seeds.len()));
        let mut seeded = 0usize;
        let mut evaluations = 0usize;
        let mut history = Vec::new();
        // Initialisation: one or more batches (PVDE-MOJS replaces eliminated
        // individuals) until the algorithm says its first population is ready.
        // Those evaluations count against the budget like any other: a batch
        // is cut to what the budget has left (algorithms treat a short batch
        // as the end of their budget).
        let cancelled =
            |c: &Option<crate::CancelToken>| c.as_ref().is_some_and(|t| t.is_cancelled());
        while !ctx.initialized {
            if cancelled(&self.cancel) {
                return Ok(self.cancelled_before_start(threads, max_iterations, start));
            }
            if self.termination.remaining_evaluations(evaluations) == Some(0) {
                // The budget ran out exactly at the end of an initial batch while the
                // algorithm wanted more (PVDE-MOJS's replacements): an empty batch is the short
                // batch that tells it so, and it finishes with what it has.
                self.algorithm.tell(&ctx, Vec::new());
                ctx.initialized = true;
                break;
            }
            let mut batch = self.algorithm.ask(&ctx);
            if !seeds.is_empty() {
                // The first initial batch only: the seeds replace its last members.
                let k = seeds.len().min(batch.len());
                let from = batch.len() - k;
                for (slot, seed) in batch[from..].iter_mut().zip(seeds.drain(..)) {
                    *slot = seed;
                }
                seeds.clear();
                // Under a budget smaller than the batch, only the seeds in the kept prefix count.
                let kept = self
                    .termination
                    .remaining_evaluations(evaluations)
                    .map_or(batch.len(), |left| left.min(batch.len()));
                seeded = kept.saturating_sub(from);
            }
            if let Some(left) = self.termination.remaining_evaluations(evaluations) {
                batch.truncate(left);
            }
            if batch.is_empty() {
                return Err(MooError::InvalidParameter {
                    algorithm: self.algorithm.name().to_string(),
                    name: "initialisation".into(),
                    value: "empty batch".into(),
                    expected: "an initial population to evaluate".into(),
                });
            }
            let evaluated = evaluate(batch)?;
            evaluations += evaluated.len();
            let step = self.algorithm.tell(&ctx, evaluated);
            ctx.advance(step);
        }
        let mut stopped_by = None;
        {
            // The Pareto set is borrowed from the algorithm where it keeps one (an archive);
            // one view per iteration serves the history and the observers.
            let pareto = distinct_objectives_of(self.algorithm.pareto_set());
            let ideal = ideal_point(&pareto, problem.n_obj());
            history.push(record(0, evaluations, start.elapsed(), &pareto, &ideal));
            let progress = Progress {
                algorithm: self.algorithm.name(),
                problem: problem.name(),
                iteration: 0,
                max_iterations,
                evaluations,
                elapsed: start.elapsed(),
                fraction: 0.0,
                pareto_set: &pareto,
            };
            for o in self.observers.iter_mut() {
                o.best = ideal.clone();
                o.observer.on_start(&progress);
                if o.observer.should_stop() {
                    stopped_by = Some(StopReason::Observer);
                }
            }
        }
        let stopped_by = loop {
            if let Some(reason) = stopped_by {
                break reason;
            }
            let iteration = ctx.iteration;
            let budget = Budget {
                iteration,
                evaluations,
                elapsed: start.elapsed(),
            };
            if cancelled(&self.cancel) {
                break StopReason::Cancelled;
            }
            if let Some(reason) = self.termination.should_stop(&budget, max_iterations) {
                break reason;
            }
            let mut batch = self.algorithm.ask(&ctx);
            if batch.is_empty() {
                break StopReason::MaxIterations;
            }
            // Exact budgets: the iteration that would overshoot evaluates
            // (and is told) only the first points it asked for.
            if let Some(left) = self.termination.remaining_evaluations(evaluations) {
                batch.truncate(left);
            }
            let evaluated = evaluate(batch)?;
            evaluations += evaluated.len();
            let step = self.algorithm.tell(&ctx, evaluated);
            if !ctx.advance(step) {
                // A batch inside an iteration (one child of a MOEA/D generation): history and
                // observers see completed iterations only.
                continue;
            }
            let after = ctx.iteration;
            let pareto = distinct_objectives_of(self.algorithm.pareto_set());
            let ideal = ideal_point(&pareto, problem.n_obj());
            let elapsed = start.elapsed();
            history.push(record(after, evaluations, elapsed, &pareto, &ideal));
            if self.observers.is_empty() {
                continue;
            }
            let budget = Budget {
                iteration: after,
                evaluations,
                elapsed,
            };
            let progress = Progress {
                algorithm: self.algorithm.name(),
                problem: problem.name(),
                iteration: after,
                max_iterations,
                evaluations,
                elapsed,
                fraction: self.termination.progress(&budget, max_iterations),
                pareto_set: &pareto,
            };
            for o in self.observers.iter_mut() {
                if o.due(after, &ideal) {
                    o.observer.on_iteration(&progress);
                    if o.observer.should_stop() {
                        stopped_by = Some(StopReason::Observer);
                    }
                }
            }
        };
        // A budget that ends inside an iteration (one child of a MOEA/D generation, a cut
        // batch) still gets its last history row, so the history ends at the evaluations spent.
        if history
            .last()
            .is_some_and(|h: &IterationRecord| h.evaluations != evaluations)
        {
            let pareto = distinct_objectives_of(self.algorithm.pareto_set());
            let ideal = ideal_point(&pareto, problem.n_obj());
            history.push(record(
                ctx.iteration,
                evaluations,
                start.elapsed(),
                &pareto,
                &ideal,
            ));
        }
        let result = RunResult {
            algorithm: self.algorithm.name().to_string(),
            problem: problem.name().to_string(),
            seed: self.seed,
            threads,
            population: self.algorithm.population().to_vec(),
            pareto_set: distinct_objectives_of(self.algorithm.pareto_set()).into_owned(),
            evaluations,
            iterations: ctx.iteration,
            max_iterations,
            history,
            elapsed: start.elapsed(),
            stopped_by,
            reproducible: stopped_by.is_reproducible(),
            seeded,
            seeding_elapsed,
        };
        for o in self.observers.iter_mut() {
            o.observer.on_finish(&result);
        }
        Ok(result)
    }

    /// The result of a run cancelled during initialisation: nothing evaluated is kept.
    fn cancelled_before_start(
        &self,
        threads: usize,
        max_iterations: usize,
        start: Instant,
    ) -> RunResult {
        RunResult {
            algorithm: self.algorithm.name().to_string(),
            problem: self.problem.name().to_string(),
            seed: self.seed,
            threads,
            population: Vec::new(),
            pareto_set: Vec::new(),
            evaluations: 0,
            iterations: 0,
            max_iterations,
            history: Vec::new(),
            elapsed: start.elapsed(),
            stopped_by: StopReason::Cancelled,
            reproducible: false,
            seeded: 0,
            seeding_elapsed: Duration::ZERO,
        }
    }
}

/// `set` without members whose objective vector equals an earlier
/// member's (`-0.0` and `0.0` are equal); the first copy stays and the order
/// is kept. Algorithms without an archive (NSGA-II, NSGA-III) keep identical
/// copies in their population; a Pareto set handed to a user must not count
/// them twice (issue 13, item 4). `O(n log n)`.
///
/// ```
/// use moo::executor::distinct_objectives;
/// use moo::{Evaluation, Solution};
/// let sol = |x: f64, f: [f64; 2]| {
///     Solution::new(vec![x], Evaluation { objectives: f.to_vec(), constraints: vec![] })
/// };
/// let set = vec![sol(1.0, [0.0, 1.0]), sol(2.0, [1.0, 0.0]), sol(3.0, [-0.0, 1.0])];
/// let kept: Vec<f64> = distinct_objectives(set).iter().map(|s| s.x[0]).collect();
/// assert_eq!(kept, vec![1.0, 2.0]);
/// ```
pub fn distinct_objectives(set: Vec<Solution>) -> Vec<Solution> {
    match duplicates(&set) {
        None => set,
        Some(keep) => set
            .into_iter()
            .zip(keep)
            .filter_map(|(s, k)| k.then_some(s))
            .collect(),
    }
}

/// [`distinct_objectives`] of a borrowed or owned set: a borrowed set without
/// repeated objective vectors stays borrowed (no copy).
pub fn distinct_objectives_of(set: Cow<'_, [Solution]>) -> Cow<'_, [Solution]> {
    match duplicates(&set) {
        None => set,
        Some(keep) => Cow::Owned(
            set.iter()
                .zip(keep)
                .filter(|(_, k)| *k)
                .map(|(s, _)| s.clone())
                .collect(),
        ),
    }
}

/// Which members [`distinct_objectives`] keeps, or `None` when it keeps all.
fn duplicates(set: &[Solution]) -> Option<Vec<bool>> {
    if set.len() < 2 {
        return None;
    }
    let key = |s: &Solution| -> Vec<f64> { s.objectives.iter().map(|v| v + 0.0).collect() };
    let keys: Vec<Vec<f64>> = set.iter().map(key).collect();
    let mut order: Vec<usize> = (0..set.len()).collect();
    // lexicographic by objectives, ties by index: the first copy leads its run
    order.sort_by(|&a, &b| {
        keys[a]
            .iter()
            .zip(&keys[b])
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
            .then(a.cmp(&b))
    });
    let mut keep = vec![true; set.len()];
    for w in order.windows(2) {
        if keys[w[0]] == keys[w[1]] {
            keep[w[1]] = false;
        }
    }
    if keep.iter().all(|&k| k) {
        None
    } else {
        Some(keep)
    }
}

/// One history row.
fn record(
    iteration: usize,
    evaluations: usize,
    elapsed: Duration,
    pareto: &[Solution],
    ideal: &[f64],
) -> IterationRecord {
    IterationRecord {
        iteration,
        evaluations,
        pareto_set_size: pareto.len(),
        ideal_point: ideal.to_vec(),
        elapsed_s: elapsed.as_secs_f64(),
    }
}

/// Component-wise minimum of the objectives (empty set → empty vector).
pub fn ideal_point(set: &[Solution], n_obj: usize) -> Vec<f64> {
    if set.is_empty() {
        return Vec::new();
    }
    let mut ideal = vec![f64::INFINITY; n_obj];
    for s in set {
        for (m, v) in ideal.iter_mut().zip(&s.objectives) {
            *m = m.min(*v);
        }
    }
    ideal
}

/// The problem's seeds, checked (one value per variable, finite) and clamped into its bounds.
fn checked_seeds(problem: &dyn Problem) -> Result<Vec<Vec<f64>>, MooError> {
    let bounds = problem.bounds();
    let mut seeds = problem.seeds();
    for (i, x) in seeds.iter_mut().enumerate() {
        if x.len() != bounds.len() {
            return Err(MooError::InvalidParameter {
                algorithm: "executor".into(),
                name: format!("{}.seeds[{i}]", problem.name()),
                value: format!("{} values", x.len()),
                expected: format!("one value per variable ({})", bounds.len()),
            });
        }
        for (d, v) in x.iter_mut().enumerate() {
            if !v.is_finite() {
                return Err(MooError::InvalidParameter {
                    algorithm: "executor".into(),
                    name: format!("{}.seeds[{i}][{d}]", problem.name()),
                    value: v.to_string(),
                    expected: "a finite value".into(),
                });
            }
            *v = v.max(bounds.lower()[d]).min(bounds.upper()[d]);
        }
    }
    Ok(seeds)
}

/// Evaluates a batch sequentially on the calling thread (same results as
/// [`evaluate_batch`]).
fn evaluate_batch_here(
    problem: &dyn Problem,
    batch: Vec<Vec<f64>>,
) -> Result<Vec<Solution>, MooError> {
    batch
        .into_iter()
        .map(|x| {
            let mut out = Evaluation::for_problem(problem);
            evaluate_checked(problem, &x, &mut out)?;
            Ok(Solution::new(x, out))
        })
        .collect()
}

/// Evaluates a batch in parallel on the current rayon pool; results are in
/// the order of `batch`. The first (lowest-index) contract violation is
/// reported.
pub fn evaluate_batch(
    problem: &dyn Problem,
    batch: Vec<Vec<f64>>,
) -> Result<Vec<Solution>, MooError> {
    let min_len = (batch.len() / (rayon::current_num_threads() * 4)).max(1);
    let results: Vec<Result<Solution, MooError>> = batch
        .into_par_iter()
        .with_min_len(min_len)
        .map(|x| {
            let mut out = Evaluation::for_problem(problem);
            evaluate_checked(problem, &x, &mut out)?;
            Ok(Solution::new(x, out))
        })
        .collect();
    results.into_iter().collect()
}
