//! The ask/tell interface every optimizer implements (argmin's solver trait,
//! pymoo's "the algorithm never evaluates, an evaluator does and counts").
//!
//! An algorithm proposes a batch of decision vectors (`ask`), the
//! [`Executor`](crate::executor::Executor) evaluates them in parallel and hands
//! them back in the same order (`tell`). Because the algorithm never sees a
//! thread, and every random draw comes from its own
//! [`RngStreams`](crate::rng::RngStreams) stream, a run is bit-identical for
//! any thread count.

use crate::error::MooError;
use crate::problem::Problem;
use crate::rng::RngStreams;
use crate::solution::Solution;

/// What an algorithm may read while it runs: the problem, the run's random
/// streams and the iteration count T fixed from the budget before the run.
#[derive(Clone, Copy)]
pub struct Context<'a> {
    /// The problem being optimized.
    pub problem: &'a dyn Problem,
    /// Random streams keyed by the run seed.
    pub streams: RngStreams,
    /// T: the number of main-loop iterations the schedules are built for.
    pub max_iterations: usize,
}

impl std::fmt::Debug for Context<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Context")
            .field("problem", &self.problem.name())
            .field("streams", &self.streams)
            .field("max_iterations", &self.max_iterations)
            .finish()
    }
}

/// An ask/tell optimizer.
///
/// Life cycle, driven by the executor: `validate`, then repeatedly `ask` →
/// (parallel evaluation) → `tell`. The algorithm counts its own completed
/// main-loop iterations ([`Algorithm::iteration`]); batches told before
/// [`Algorithm::is_initialized`] turns true belong to the initialisation
/// (e.g. PVDE-MOJS's constraint-driven replacements).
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

    /// The next batch of decision vectors to evaluate. An empty batch means
    /// the algorithm has nothing more to do.
    fn ask(&mut self, ctx: &Context<'_>) -> Vec<Vec<f64>>;

    /// The evaluated batch, in the order it was asked. Under an evaluation
    /// budget the batch that would overshoot is cut (budgets are exact), so
    /// the last `tell` of a run — initial batches included — may hold only a
    /// prefix of what `ask` returned; algorithms accept that.
    fn tell(&mut self, ctx: &Context<'_>, evaluated: Vec<Solution>);

    /// True once the initial population has been evaluated and accepted;
    /// until then the executor keeps asking for initial batches.
    fn is_initialized(&self) -> bool;

    /// Completed main-loop iterations (0 while initialising). A main-loop
    /// `tell` advances it by one, or by none when the batch was only part of
    /// an iteration (MOEA/D's one-child batches); the executor records history
    /// and calls observers when it advances.
    fn iteration(&self) -> usize;

    /// The current population (swarm, elite population).
    fn population(&self) -> &[Solution];

    /// The current approximation of the Pareto set: the archive, or the
    /// population's non-dominated members for archive-less algorithms.
    fn pareto_set(&self) -> Vec<Solution>;

    /// Parameters as `(name, value)` pairs for manifests and logs.
    fn parameters(&self) -> Vec<(String, String)> {
        Vec::new()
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
    fn tell(&mut self, ctx: &Context<'_>, evaluated: Vec<Solution>) {
        (**self).tell(ctx, evaluated)
    }
    fn is_initialized(&self) -> bool {
        (**self).is_initialized()
    }
    fn iteration(&self) -> usize {
        (**self).iteration()
    }
    fn population(&self) -> &[Solution] {
        (**self).population()
    }
    fn pareto_set(&self) -> Vec<Solution> {
        (**self).pareto_set()
    }
    fn parameters(&self) -> Vec<(String, String)> {
        (**self).parameters()
    }
}
