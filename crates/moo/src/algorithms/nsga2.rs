//! NSGA-II (Deb, Pratap, Agarwal, Meyarivan, "A fast and elitist
//! multiobjective genetic algorithm: NSGA-II", IEEE TEVC 6(2):182–197, 2002),
//! with constrained domination (Deb 2000; the paper's §V) — `algorithms.md`
//! §5 and §0.
//!
//! Per generation:
//! 1. **Mating selection:** binary tournaments by the crowded comparison
//!    (lower rank wins; equal rank → larger crowding distance; an exact tie
//!    is a fair coin). Each tournament draws its two distinct contestants
//!    uniformly and independently of the other tournaments (Deb's reference
//!    code pairs members from two shuffles of the population instead, which
//!    would make pair k's parents depend on the draws of every other pair;
//!    the expected selection pressure is the same).
//! 2. **Variation:** each pair of parents is recombined by bounded SBX
//!    ([`sbx`], `η_c = 20` as in Deb 2002, per-variable probability 0.5)
//!    with probability `p_c = 0.9`, otherwise copied; every child then gets
//!    bounded polynomial mutation ([`polynomial_mutation`], `η_m = 20`,
//!    per-variable probability `1/D`). An odd N is handled by producing
//!    ⌈N/2⌉ pairs and dropping the very last child, so each generation costs
//!    exactly N evaluations.
//! 3. **Survival:** `R = P ∪ Q`, ranked by [`crate::sorting::rank`] with the
//!    violations (feasible fronts by dominance, infeasible ones after them,
//!    one front per violation value); whole fronts are added while they fit,
//!    and the last front is filled by descending crowding distance computed
//!    once on that whole front ([`crowding_distance`]; ties by index). The
//!    ranks and distances computed there are the ones the next tournaments
//!    use (as in Deb's code and pymoo).
//!
//! [`Algorithm::pareto_set`] is the final population's rank-0 members — the
//! statistic the lab reports for NSGA-II (no external archive).
//!
//! Randomness: offspring pair k of generation g draws its tournaments from
//! `stream(g, k, Selection)` and its crossover from `stream(g, k, Crossover)`;
//! child j is mutated from `stream(g, j, Mutation)`; initial individual i
//! from `stream(0, i, Init)`. Nothing depends on evaluation order or threads.
//!
//! ```
//! use moo::algorithms::nsga2::{Nsga2, Nsga2Params};
//! use moo::testing::Schaffer2;
//! use moo::{Executor, Termination};
//! let params = Nsga2Params { population_size: 20, ..Nsga2Params::default() };
//! let r = Executor::new(&Schaffer2::new(2), Nsga2::new(params))
//!     .seed(1)
//!     .termination(Termination::MaxIterations(20))
//!     .run()
//!     .unwrap();
//! assert_eq!(r.population.len(), 20);
//! assert!(!r.pareto_set.is_empty());
//! ```

use std::borrow::Cow;

use rand::Rng;

use crate::algorithm::{parameters_of, Algorithm, Context, Step};
use crate::algorithms::operators::genetic::GeneticVariation;
use crate::crowding::crowding_distance;
use crate::error::MooError;
use crate::problem::Problem;
use crate::solution::Solution;
use crate::sorting::{fronts, rank};

const NAME: &str = "nsga2";

/// NSGA-II parameters.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Nsga2Params {
    /// Population size N (≥ 2; odd sizes are allowed).
    pub population_size: usize,
    /// Probability `p_c` that a parent pair is recombined (in [0, 1]).
    pub crossover_probability: f64,
    /// SBX distribution index `η_c` (finite, ≥ 0; 20 in Deb 2002, 15 in pymoo).
    pub crossover_eta: f64,
    /// SBX per-variable recombination probability (in [0, 1]; 0.5).
    pub crossover_variable_probability: f64,
    /// Polynomial-mutation distribution index `η_m` (finite, ≥ 0; 20).
    pub mutation_eta: f64,
    /// Per-variable mutation probability `p_m` in [0, 1]; `None` = `1/D`.
    pub mutation_probability: Option<f64>,
}

impl Default for Nsga2Params {
    /// Deb et al. 2002: N = 100, `p_c = 0.9`, `η_c = 20`, `p_m = 1/D`,
    /// `η_m = 20`.
    fn default() -> Self {
        Self {
            population_size: 100,
            crossover_probability: 0.9,
            crossover_eta: 20.0,
            crossover_variable_probability: 0.5,
            mutation_eta: 20.0,
            mutation_probability: None,
        }
    }
}

impl Nsga2Params {
    /// The SBX and polynomial-mutation settings of the generation step.
    pub fn variation(&self) -> GeneticVariation {
        GeneticVariation {
            crossover_probability: self.crossover_probability,
            crossover_eta: self.crossover_eta,
            crossover_variable_probability: self.crossover_variable_probability,
            mutation_eta: self.mutation_eta,
            mutation_probability: self.mutation_probability,
        }
    }

    /// Checks every parameter; the error names the parameter and the range.
    pub fn validate(&self) -> Result<(), MooError> {
        if self.population_size < 2 {
            return Err(MooError::PopulationTooSmall {
                algorithm: NAME.into(),
                needed: 2,
                got: self.population_size,
            });
        }
        self.variation().validate(NAME)
    }
}

/// The members of rank 0 (NSGA-II's and NSGA-III's Pareto set), in population order.
pub(crate) fn first_front(population: &[Solution], ranks: &[usize]) -> Vec<Solution> {
    population
        .iter()
        .zip(ranks)
        .filter(|(_, &r)| r == 0)
        .map(|(s, _)| s.clone())
        .collect()
}

/// The NSGA-II optimizer (see the module documentation).
#[derive(Debug, Clone)]
pub struct Nsga2 {
    params: Nsga2Params,
    population: Vec<Solution>,
    ranks: Vec<usize>,
    crowding: Vec<f64>,
}

impl Nsga2 {
    /// An NSGA-II with the given parameters (checked by
    /// [`Algorithm::validate`] before the run).
    pub fn new(params: Nsga2Params) -> Self {
        Self {
            params,
            population: Vec::new(),
            ranks: Vec::new(),
            crowding: Vec::new(),
        }
    }

    /// The parameters.
    pub fn params(&self) -> &Nsga2Params {
        &self.params
    }

    /// Rank (0-based) of each population member.
    pub fn ranks(&self) -> &[usize] {
        &self.ranks
    }

    /// Crowding distance of each population member within its front.
    pub fn crowding(&self) -> &[f64] {
        &self.crowding
    }

    /// Binary tournament by the crowded comparison.
    fn tournament<R: Rng + ?Sized>(&self, rng: &mut R) -> usize {
        let n = self.population.len();
        let a = rng.random_range(0..n);
        let mut b = rng.random_range(0..n - 1);
        if b >= a {
            b += 1;
        }
        let better = |x: usize, y: usize| {
            self.ranks[x] < self.ranks[y]
                || (self.ranks[x] == self.ranks[y] && self.crowding[x] > self.crowding[y])
        };
        // The coin is drawn in every tournament so the stream layout does
        // not depend on the outcome.
        let coin = rng.random::<f64>() < 0.5;
        if better(a, b) {
            a
        } else if better(b, a) {
            b
        } else if coin {
            a
        } else {
            b
        }
    }
}

/// Indices of the `keep` survivors of `points` by NSGA-II survival (fronts,
/// then one-shot crowding on the last front), with the rank and the crowding
/// distance of each survivor, in survival order.
///
/// ```
/// use moo::algorithms::nsga2::survival;
/// let pts = [[0.0, 3.0], [1.0, 1.0], [3.0, 0.0], [2.0, 2.0], [3.0, 3.0], [4.0, 4.0]];
/// let s = survival(&pts, None, 4);
/// assert_eq!(s.iter().map(|t| t.0).collect::<Vec<_>>(), vec![0, 1, 2, 3]);
/// assert_eq!(s[3].1, 1); // (2,2) is the second front
/// ```
pub fn survival<P: AsRef<[f64]> + Sync>(
    points: &[P],
    violations: Option<&[f64]>,
    keep: usize,
) -> Vec<(usize, usize, f64)> {
    let ranks = rank(points, violations);
    let mut selected = Vec::with_capacity(keep);
    for (r, front) in fronts(&ranks).into_iter().enumerate() {
        if selected.len() >= keep {
            break;
        }
        let members: Vec<&[f64]> = front.iter().map(|&i| points[i].as_ref()).collect();
        let distance = crowding_distance(&members);
        let room = keep - selected.len();
        if front.len() <= room {
            selected.extend(front.iter().zip(&distance).map(|(&i, &d)| (i, r, d)));
        } else {
            let mut order: Vec<usize> = (0..front.len()).collect();
            // Descending distance, ties by index (the sort is stable).
            order.sort_by(|&a, &b| distance[b].total_cmp(&distance[a]));
            selected.extend(order[..room].iter().map(|&k| (front[k], r, distance[k])));
        }
    }
    selected
}

fn violations_of(solutions: &[Solution], constrained: bool) -> Option<Vec<f64>> {
    constrained.then(|| solutions.iter().map(|s| s.violation).collect())
}

impl Algorithm for Nsga2 {
    fn name(&self) -> &str {
        NAME
    }

    fn population_size(&self) -> usize {
        self.params.population_size
    }

    fn validate(&self, _problem: &dyn Problem) -> Result<(), MooError> {
        self.params.validate()
    }

    fn ask(&mut self, ctx: &Context<'_>) -> Vec<Vec<f64>> {
        let n = self.params.population_size;
        self.params
            .variation()
            .ask(ctx, &self.population, n, |rng| self.tournament(rng))
    }

    fn tell(&mut self, ctx: &Context<'_>, evaluated: Vec<Solution>) -> Step {
        let constrained = ctx.problem.n_constraints() > 0;
        let mut combined = std::mem::take(&mut self.population);
        combined.extend(evaluated);
        let violations = violations_of(&combined, constrained);
        let survivors = survival(
            &combined,
            violations.as_deref(),
            self.params.population_size,
        );
        let mut slots: Vec<Option<Solution>> = combined.into_iter().map(Some).collect();
        self.population = Vec::with_capacity(survivors.len());
        self.ranks = Vec::with_capacity(survivors.len());
        self.crowding = Vec::with_capacity(survivors.len());
        for (i, r, d) in survivors {
            self.population
                .push(slots[i].take().expect("survival picks each index once"));
            self.ranks.push(r);
            self.crowding.push(d);
        }
        Step::Complete
    }

    fn population(&self) -> &[Solution] {
        &self.population
    }

    fn pareto_set(&self) -> Cow<'_, [Solution]> {
        Cow::Owned(first_front(&self.population, &self.ranks))
    }

    fn parameters(&self) -> serde_json::Value {
        parameters_of(&self.params)
    }
}
