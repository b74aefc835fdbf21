//! Jellyfish Search (JS), single objective — Chou & Truong, "A novel
//! metaheuristic optimizer inspired by behavior of jellyfish in ocean",
//! *Appl. Math. Comput.* 389:125535 (2021), as `algorithms.md` §1 specifies.
//!
//! Per iteration `t = 1..T`, with `μ = mean(X)` taken once at the start of
//! the iteration and `X*` the best individual:
//!
//! - time control (Eq. 17) `c = |(1 − t/T)(2r − 1)|`, a fresh `r` per
//!   individual ([`time_control`]);
//! - `c ≥ C0`: ocean current (Eqs. 9–11) `X'_i = X_i + r⃗ ⊙ (X* − β r μ)`;
//! - else if `r > 1 − c`: passive motion (Eq. 12) `X'_i = X_i + γ r (ub − lb)`
//!   (scalar `r`, as in the authors' code);
//! - else: active motion (Eqs. 13–16) towards `X_j` (`j ≠ i` uniform) if
//!   `X_j` is better, away from it otherwise, `X'_i = X_i + r⃗ ⊙ dir`;
//! - periodic boundary (Eq. 19, [`periodic_wrap`]) and greedy replacement
//!   `X_i ← X'_i` iff `X'_i` is strictly better.
//!
//! Initialisation is the logistic map (Eq. 18, [`logistic_init`]). The budget
//! is `N(T+1)` evaluations.
//!
//! # Deviation: synchronous iterations
//! The original loop is asynchronous inside an iteration: individual `i`
//! already sees the replacements and the `X*` updates made by `0..i`. With
//! ask/tell the whole iteration is one batch evaluated in parallel, so here
//! **all N candidates are built from the iteration-start state** (`X`, the
//! objectives used by the active-motion comparisons, `X*`, `μ`), and after
//! evaluation the greedy replacements and the `X*` updates are applied in
//! index order. `μ` was already frozen per iteration in the reference code;
//! the only change is that a within-iteration improvement of `X*` or of a
//! partner `X_j` is used from the next iteration on. This keeps one batch of
//! N evaluations per iteration (full parallelism) and makes the result
//! independent of the evaluation order.
//!
//! # Comparison and scalarization
//! JS is single objective. "Better" is the lexicographic order on
//! `(violation, f)`: a smaller total constraint violation wins, equal
//! violations compare by the scalar objective `f` (for feasible points this
//! is plain `f`, matching constrained domination with one objective). `f` is
//! chosen by [`Scalarization`]: by default the problem must have exactly one
//! objective (a multi-objective problem is rejected by `validate`); a caller
//! may instead ask for the first objective or a weighted sum with given
//! weights (the UAV planner's scalar cost). The "Pareto set" of a run is the
//! single best individual `X*`.
//!
//! Randomness: for iteration `t` and individual `i`, the time-control draw
//! comes from stream `(t, i, TimeControl)`, the branch and motion draws from
//! `(t, i, Move)`, the partner `j` from `(t, i, Selection)` and re-draws of
//! non-finite coordinates from `(t, i, Boundary)`; the logistic sequence from
//! `(0, POPULATION, Init)`.

use std::borrow::Cow;

use rand::Rng;

use crate::algorithm::{parameters_of, Algorithm, Context, Step};
use crate::algorithms::operators::boundary::periodic_wrap;
use crate::algorithms::operators::chaotic::logistic_init;
use crate::error::MooError;
use crate::problem::Problem;
use crate::rng::Purpose;
use crate::solution::Solution;

/// Time control (JS Eq. 17, MOJS Eq. 15, PVDE-MOJS's garbled Eq. 16):
/// `c(t) = |(1 − t/T)(2r − 1)|` for `r ∈ [0, 1)`; always in `[0, 1 − t/T]`.
/// `T = 0` is treated as 1 and `t > T` gives 0.
///
/// ```
/// use moo::algorithms::jellyfish::time_control;
/// assert_eq!(time_control(0, 10, 0.0), 1.0);
/// assert_eq!(time_control(5, 10, 1.0), 0.5);
/// assert_eq!(time_control(5, 10, 0.5), 0.0);
/// assert_eq!(time_control(10, 10, 0.9), 0.0);
/// ```
pub fn time_control(t: usize, t_max: usize, r: f64) -> f64 {
    let t_max = t_max.max(1) as f64;
    let envelope = (1.0 - t as f64 / t_max).max(0.0);
    (envelope * (2.0 * r - 1.0)).abs()
}

/// How JS turns a problem's objectives into the scalar it minimizes.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Scalarization {
    /// The problem must have exactly one objective (the default).
    #[default]
    Single,
    /// Minimize objective 0 and ignore the others.
    FirstObjective,
    /// Minimize `Σ w_k f_k`; one finite, non-negative weight per objective,
    /// not all zero.
    WeightedSum(Vec<f64>),
}

impl Scalarization {
    /// The scalar cost of an objective vector.
    pub fn apply(&self, objectives: &[f64]) -> f64 {
        match self {
            Scalarization::Single | Scalarization::FirstObjective => objectives[0],
            Scalarization::WeightedSum(w) => w.iter().zip(objectives).map(|(w, f)| w * f).sum(),
        }
    }

    fn check(&self, problem: &dyn Problem) -> Result<(), MooError> {
        let invalid = |value: String, expected: String| MooError::InvalidParameter {
            algorithm: "jellyfish-search".into(),
            name: "scalarization".into(),
            value,
            expected,
        };
        match self {
            Scalarization::Single if problem.n_obj() != 1 => Err(invalid(
                format!("single objective, but problem `{}` has {}", problem.name(), problem.n_obj()),
                "a problem with exactly one objective, or Scalarization::FirstObjective / WeightedSum"
                    .into(),
            )),
            Scalarization::WeightedSum(w) if w.len() != problem.n_obj() => Err(invalid(
                format!("{} weights", w.len()),
                format!("one weight per objective of `{}` ({})", problem.name(), problem.n_obj()),
            )),
            _ => Ok(()),
        }
    }
}

/// The constants the three jellyfish algorithms share — JS (§1), MOJS (§2)
/// and PVDE-MOJS (§3) of `algorithms.md` — with one range check. Each
/// algorithm's parameter struct holds one (`jellyfish`, flattened when
/// serialized, so manifests list `beta`, `c0`, `eta` beside the others).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct JellyfishConstants {
    /// Distribution coefficient β of the ocean current (JS Eq. 9), > 0.
    pub beta: f64,
    /// Time-control threshold C0 (ocean current when `c ≥ C0`), in [0, 1].
    pub c0: f64,
    /// Logistic-map coefficient η of the chaotic initialisation (JS Eq. 18),
    /// in (0, 4].
    pub eta: f64,
}

impl Default for JellyfishConstants {
    /// Chou & Truong's β = 3, C0 = 0.5, η = 4.
    fn default() -> Self {
        Self {
            beta: 3.0,
            c0: 0.5,
            eta: 4.0,
        }
    }
}

impl JellyfishConstants {
    /// Checks the three ranges; errors name `algorithm` and the parameter.
    ///
    /// ```
    /// use moo::algorithms::jellyfish::JellyfishConstants;
    /// assert!(JellyfishConstants::default().validate("js").is_ok());
    /// let bad = JellyfishConstants { c0: 1.5, ..Default::default() };
    /// assert!(bad.validate("js").unwrap_err().to_string().contains("c0"));
    /// ```
    pub fn validate(&self, algorithm: &str) -> Result<(), MooError> {
        if !(self.beta.is_finite() && self.beta > 0.0) {
            return Err(invalid(algorithm, "beta", self.beta, "a finite number > 0"));
        }
        if !(0.0..=1.0).contains(&self.c0) {
            return Err(invalid(algorithm, "c0", self.c0, "a threshold in [0, 1]"));
        }
        if !(self.eta > 0.0 && self.eta <= 4.0) {
            return Err(invalid(
                algorithm,
                "eta",
                self.eta,
                "a logistic coefficient in (0, 4]",
            ));
        }
        Ok(())
    }

    /// The chaotic initial population of JS and MOJS (JS Eq. 18): `n` points of the logistic
    /// map with coefficient η, from stream `(0, POPULATION, Init)`.
    pub fn chaotic_population(&self, n: usize, ctx: &Context<'_>) -> Vec<Vec<f64>> {
        let rng = ctx.streams.population(0, Purpose::Init);
        logistic_init(n, ctx.problem.bounds(), self.eta, rng).0
    }
}

/// Parameters of [`JellyfishSearch`] (`algorithms.md` §1 table).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct JellyfishParams {
    /// Population size N (≥ 2; the authors' demo uses 50).
    pub population_size: usize,
    /// β, C0 and η.
    #[serde(flatten)]
    pub jellyfish: JellyfishConstants,
    /// Motion coefficient γ of passive motion (Eq. 12), ≥ 0.
    pub gamma: f64,
    /// How the objectives become one scalar.
    pub scalarization: Scalarization,
}

impl Default for JellyfishParams {
    fn default() -> Self {
        Self {
            population_size: 50,
            jellyfish: JellyfishConstants::default(),
            gamma: 0.1,
            scalarization: Scalarization::Single,
        }
    }
}

pub(crate) fn invalid(algorithm: &str, name: &str, value: f64, expected: &str) -> MooError {
    MooError::InvalidParameter {
        algorithm: algorithm.into(),
        name: name.into(),
        value: value.to_string(),
        expected: expected.into(),
    }
}

impl JellyfishParams {
    /// Checks every parameter's range.
    pub fn validate(&self) -> Result<(), MooError> {
        const NAME: &str = "jellyfish-search";
        if self.population_size < 2 {
            return Err(MooError::PopulationTooSmall {
                algorithm: NAME.into(),
                needed: 2,
                got: self.population_size,
            });
        }
        self.jellyfish.validate(NAME)?;
        if !(self.gamma.is_finite() && self.gamma >= 0.0) {
            return Err(invalid(NAME, "gamma", self.gamma, "a finite number >= 0"));
        }
        if let Scalarization::WeightedSum(w) = &self.scalarization {
            if let Some(&bad) = w.iter().find(|v| !(v.is_finite() && **v >= 0.0)) {
                return Err(invalid(
                    NAME,
                    "scalarization weight",
                    bad,
                    "finite weights >= 0",
                ));
            }
            if w.iter().all(|&v| v == 0.0) {
                return Err(MooError::InvalidParameter {
                    algorithm: NAME.into(),
                    name: "scalarization".into(),
                    value: format!("{w:?}"),
                    expected: "at least one positive weight".into(),
                });
            }
        }
        Ok(())
    }
}

/// A scored individual: `(violation, f)` is its key in the lexicographic order.
#[derive(Debug, Clone, PartialEq)]
struct Scored {
    solution: Solution,
    cost: f64,
}

/// Strictly better in the lexicographic `(violation, cost)` order.
fn better(violation_a: f64, cost_a: f64, violation_b: f64, cost_b: f64) -> bool {
    violation_a < violation_b || (violation_a == violation_b && cost_a < cost_b)
}

/// Single-objective Jellyfish Search on the ask/tell executor.
///
/// ```
/// use moo::algorithms::jellyfish::{JellyfishParams, JellyfishSearch};
/// use moo::{Bounds, Evaluation, Executor, Problem, Termination};
/// struct Sphere(Bounds);
/// impl Problem for Sphere {
///     fn name(&self) -> &str { "sphere" }
///     fn n_obj(&self) -> usize { 1 }
///     fn bounds(&self) -> &Bounds { &self.0 }
///     fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
///         out.objectives[0] = x.iter().map(|v| v * v).sum();
///     }
/// }
/// let p = Sphere(Bounds::uniform(3, -5.0, 5.0).unwrap());
/// let js = JellyfishSearch::new(JellyfishParams::default()).unwrap();
/// let r = Executor::new(&p, js).termination(Termination::MaxIterations(100)).run().unwrap();
/// assert_eq!(r.pareto_set.len(), 1);
/// assert!(r.pareto_set[0].objectives[0] < 1e-3);
/// ```
#[derive(Debug, Clone)]
pub struct JellyfishSearch {
    params: JellyfishParams,
    population: Vec<Solution>,
    costs: Vec<f64>,
    best: Option<Scored>,
}

impl JellyfishSearch {
    /// A JS optimizer; rejects invalid parameters.
    pub fn new(params: JellyfishParams) -> Result<Self, MooError> {
        params.validate()?;
        Ok(Self {
            params,
            population: Vec::new(),
            costs: Vec::new(),
            best: None,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &JellyfishParams {
        &self.params
    }

    /// The best individual `X*` found so far (`None` before initialisation).
    pub fn best(&self) -> Option<&Solution> {
        self.best.as_ref().map(|b| &b.solution)
    }

    fn scored(&self, i: usize) -> (f64, f64) {
        (self.population[i].violation, self.costs[i])
    }

    fn build_candidate(&self, ctx: &Context<'_>, t: usize, mean: &[f64], i: usize) -> Vec<f64> {
        let bounds = ctx.problem.bounds();
        let who = i as u64;
        let t64 = t as u64;
        let p = &self.params;
        let x = &self.population[i].x;
        let best = &self.best.as_ref().expect("initialised").solution.x;
        let r_tc: f64 = ctx.streams.stream(t64, who, Purpose::TimeControl).random();
        let c = time_control(t, ctx.max_iterations, r_tc);
        let mut rng = ctx.streams.stream(t64, who, Purpose::Move);
        let mut y: Vec<f64> = if c >= p.jellyfish.c0 {
            let r: f64 = rng.random();
            x.iter()
                .zip(best)
                .zip(mean)
                .map(|((&xd, &bd), &md)| {
                    xd + rng.random::<f64>() * (bd - p.jellyfish.beta * r * md)
                })
                .collect()
        } else if rng.random::<f64>() > 1.0 - c {
            let r: f64 = rng.random();
            x.iter()
                .zip(bounds.lower().iter().zip(bounds.upper()))
                .map(|(&xd, (&lo, &hi))| xd + p.gamma * r * (hi - lo))
                .collect()
        } else {
            let n = self.population.len();
            let k = ctx
                .streams
                .stream(t64, who, Purpose::Selection)
                .random_range(0..n - 1);
            let j = if k >= i { k + 1 } else { k };
            let (vj, fj) = self.scored(j);
            let (vi, fi) = self.scored(i);
            let towards = better(vj, fj, vi, fi);
            let xj = &self.population[j].x;
            x.iter()
                .zip(xj)
                .map(|(&xd, &jd)| {
                    let dir = if towards { jd - xd } else { xd - jd };
                    xd + rng.random::<f64>() * dir
                })
                .collect()
        };
        periodic_wrap(
            &mut y,
            bounds,
            &mut ctx.streams.stream(t64, who, Purpose::Boundary),
        );
        y
    }
}

/// Component-wise mean of the decision vectors, summed in index order.
pub(crate) fn mean_position(population: &[Solution], dim: usize) -> Vec<f64> {
    let mut mean = vec![0.0; dim];
    for s in population {
        for (m, v) in mean.iter_mut().zip(&s.x) {
            *m += v;
        }
    }
    let n = population.len().max(1) as f64;
    for m in &mut mean {
        *m /= n;
    }
    mean
}

impl Algorithm for JellyfishSearch {
    fn name(&self) -> &str {
        "jellyfish-search"
    }

    fn population_size(&self) -> usize {
        self.params.population_size
    }

    fn validate(&self, problem: &dyn Problem) -> Result<(), MooError> {
        self.params.validate()?;
        self.params.scalarization.check(problem)
    }

    fn ask(&mut self, ctx: &Context<'_>) -> Vec<Vec<f64>> {
        let bounds = ctx.problem.bounds();
        if !ctx.initialized {
            return self
                .params
                .jellyfish
                .chaotic_population(self.params.population_size, ctx);
        }
        let t = ctx.iteration + 1;
        let mean = mean_position(&self.population, bounds.len());
        (0..self.population.len())
            .map(|i| self.build_candidate(ctx, t, &mean, i))
            .collect()
    }

    fn tell(&mut self, ctx: &Context<'_>, evaluated: Vec<Solution>) -> Step {
        let scalar = &self.params.scalarization;
        if !ctx.initialized {
            self.costs = evaluated
                .iter()
                .map(|s| scalar.apply(&s.objectives))
                .collect();
            self.population = evaluated;
            let mut best = 0;
            for i in 1..self.population.len() {
                let (vi, fi) = self.scored(i);
                let (vb, fb) = self.scored(best);
                if better(vi, fi, vb, fb) {
                    best = i;
                }
            }
            self.best = Some(Scored {
                solution: self.population[best].clone(),
                cost: self.costs[best],
            });
            return Step::Complete;
        }
        for (i, solution) in evaluated.into_iter().enumerate() {
            let cost = scalar.apply(&solution.objectives);
            let best = self.best.as_mut().expect("initialised");
            if better(solution.violation, cost, best.solution.violation, best.cost) {
                best.solution = solution.clone();
                best.cost = cost;
            }
            if better(
                solution.violation,
                cost,
                self.population[i].violation,
                self.costs[i],
            ) {
                self.population[i] = solution;
                self.costs[i] = cost;
            }
        }
        Step::Complete
    }

    fn population(&self) -> &[Solution] {
        &self.population
    }

    fn pareto_set(&self) -> Cow<'_, [Solution]> {
        Cow::Borrowed(
            self.best
                .as_ref()
                .map_or(&[], |b| std::slice::from_ref(&b.solution)),
        )
    }

    fn parameters(&self) -> serde_json::Value {
        parameters_of(&self.params)
    }
}
