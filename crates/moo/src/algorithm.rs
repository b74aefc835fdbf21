//! The ask/tell interface every optimizer implements (argmin's solver trait,
//! pymoo's "the algorithm never evaluates, an evaluator does and counts").
//!
//! An algorithm proposes a batch of decision vectors (`ask`), the
//! [`Executor`](crate::executor::Executor) evaluates them in parallel and hands
//! them back in the same order (`tell`). Because the algorithm never sees a
//! thread, and every random draw comes from its own
//! [`RngStreams`](crate::rng::RngStreams) stream, a run is bit-identical for
//! any thread count.

use std::borrow::Cow;

use crate::error::MooError;
use crate::problem::Problem;
use crate::rng::RngStreams;
use crate::solution::Solution;

/// What an algorithm may read while it runs: the problem, the run's random
/// streams, the iteration count T fixed from the budget before the run, and
/// the lifecycle the executor keeps for it (whether the initial population is
/// complete, how many main-loop iterations are done).
#[derive(Clone, Copy)]
pub struct Context<'a> {
    /// The problem being optimized.
    pub problem: &'a dyn Problem,
    /// Random streams keyed by the run seed.
    pub streams: RngStreams,
    /// T: the number of main-loop iterations the schedules are built for.
    pub max_iterations: usize,
    /// Completed main-loop iterations (0 while initialising); the iteration an
    /// `ask` builds, or a `tell` receives, is `iteration + 1`.
    pub iteration: usize,
    /// False while the executor is still asking for initial batches.
    pub initialized: bool,
}

impl<'a> Context<'a> {
    /// The context of a run that has not started: iteration 0, not initialised.
    pub fn new(problem: &'a dyn Problem, streams: RngStreams, max_iterations: usize) -> Self {
        Self {
            problem,
            streams,
            max_iterations,
            iteration: 0,
            initialized: false,
        }
    }

    /// Advances the lifecycle by what a `tell` reported: a [`Step::Complete`]
    /// during initialisation marks the population initialised, afterwards it
    /// counts one more main-loop iteration. Returns true when the lifecycle
    /// moved. (The executor does this; it is public for drivers that step an
    /// algorithm by hand, e.g. tests.)
    pub fn advance(&mut self, step: Step) -> bool {
        match (step, self.initialized) {
            (Step::Partial, _) => false,
            (Step::Complete, false) => {
                self.initialized = true;
                true
            }
            (Step::Complete, true) => {
                self.iteration += 1;
                true
            }
        }
    }
}

impl std::fmt::Debug for Context<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Context")
            .field("problem", &self.problem.name())
            .field("streams", &self.streams)
            .field("max_iterations", &self.max_iterations)
            .field("iteration", &self.iteration)
            .field("initialized", &self.initialized)
            .finish()
    }
}

/// What a `tell` completed, as the executor counts it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Step {
    /// Part of the current phase: another initial batch is needed
    /// (PVDE-MOJS's constraint-driven replacements), or the batch was one
    /// child of a main-loop iteration (MOEA/D's steady-state generations).
    Partial,
    /// The phase's unit is complete: during initialisation, the first
    /// population is ready; afterwards, one main-loop iteration is done.
    Complete,
}

/// An ask/tell optimizer.
///
/// Life cycle, driven by the executor, which owns it: `validate`, then
/// repeatedly `ask` → (parallel evaluation) → `tell`. The executor keeps the
/// initialised flag and the iteration count in the [`Context`]: while
/// `ctx.initialized` is false the algorithm asks for initial batches, and each
/// `tell` says with its [`Step`] whether the initial population (or, later, a
/// main-loop iteration) is complete. The algorithm keeps no copy of either.
///
/// Seeds ([`Problem::seeds`], issue 14): the executor overwrites the **last** `k ≤ ⌊fraction·N⌋`
/// vectors of the first initial batch before evaluating it, so `tell` must take positions from
/// the evaluated solutions, never from what it asked. Per algorithm: PVDE-MOJS, MOJS and JS —
/// the seeds replace the last chaotic (logistic-map) members and the map's sequence is
/// drawn in full, so the other members are unchanged; PVDE-MOJS's constraint-driven elimination
/// judges seeds like any member; NSGA-II, NSGA-III, MOPSO (velocity 0, pbest = the seed),
/// random search — the last uniform members; MOEA/D, MOEA/D-DRA, JS-MOEA/D — the seeds become the incumbents of
/// the last subproblems (the population index is the subproblem index) and update the ideal
/// point. Later batches are never touched.
pub trait Algorithm: Send {
    /// Short identifier, e.g. `"pvde-mojs"`.
    fn name(&self) -> &str;

    /// Population (swarm) size N.
    fn population_size(&self) -> usize;

    /// Evaluations one main-loop iteration costs (N unless the algorithm
    /// evaluates several candidates per individual).
    fn evaluations_per_iteration(&self) -> usize {
        self.population_size()
    }

    /// Rejects a problem or parameter set the algorithm cannot run (e.g. a
    /// population too small for its operators, a single-objective algorithm
    /// on a multi-objective problem).
    fn validate(&self, problem: &dyn Problem) -> Result<(), MooError>;

    /// The next batch of decision vectors to evaluate: an initial batch while
    /// `ctx.initialized` is false, else (part of) iteration `ctx.iteration + 1`.
    /// An empty batch means the algorithm has nothing more to do.
    fn ask(&mut self, ctx: &Context<'_>) -> Vec<Vec<f64>>;

    /// The evaluated batch, in the order it was asked, and whether it
    /// completed the initialisation or the iteration. Under an evaluation
    /// budget the batch that would overshoot is cut (budgets are exact), so
    /// the last `tell` of a run — initial batches included — may hold only a
    /// prefix of what `ask` returned; algorithms accept that. The executor
    /// records history and calls observers after each [`Step::Complete`].
    fn tell(&mut self, ctx: &Context<'_>, evaluated: Vec<Solution>) -> Step;

    /// The current population (swarm, elite population).
    fn population(&self) -> &[Solution];

    /// The current approximation of the Pareto set: the archive (borrowed),
    /// or the population's non-dominated members for archive-less algorithms.
    fn pareto_set(&self) -> Cow<'_, [Solution]>;

    /// Parameters for manifests and logs: the algorithm's parameter struct
    /// (which derives `Serialize`) as a JSON object; empty by default.
    fn parameters(&self) -> serde_json::Value {
        serde_json::Value::Object(serde_json::Map::new())
    }
}

/// A boxed algorithm is an algorithm, so registries can hand out
/// `Box<dyn Algorithm>` chosen by name at run time.
impl<A: Algorithm + ?Sized> Algorithm for Box<A> {
    fn name(&self) -> &str {
        (**self).name()
    }
    fn population_size(&self) -> usize {
        (**self).population_size()
    }
    fn evaluations_per_iteration(&self) -> usize {
        (**self).evaluations_per_iteration()
    }
    fn validate(&self, problem: &dyn Problem) -> Result<(), MooError> {
        (**self).validate(problem)
    }
    fn ask(&mut self, ctx: &Context<'_>) -> Vec<Vec<f64>> {
        (**self).ask(ctx)
    }
    fn tell(&mut self, ctx: &Context<'_>, evaluated: Vec<Solution>) -> Step {
        (**self).tell(ctx, evaluated)
    }
    fn population(&self) -> &[Solution] {
        (**self).population()
    }
    fn pareto_set(&self) -> Cow<'_, [Solution]> {
        (**self).pareto_set()
    }
    fn parameters(&self) -> serde_json::Value {
        (**self).parameters()
    }
}

/// The parameters of an algorithm as a JSON object: what
/// [`Algorithm::parameters`] implementations return for their `Serialize`
/// parameter struct.
pub fn parameters_of<T: serde::Serialize>(params: &T) -> serde_json::Value {
    serde_json::to_value(params).unwrap_or_else(|e| serde_json::Value::String(e.to_string()))
}
