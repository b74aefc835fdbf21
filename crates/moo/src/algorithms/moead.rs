//! MOEA/D with Tchebycheff decomposition and its dynamic-resource-allocation
//! version MOEA/D-DRA (Zhang, Liu & Li, "The performance of a new version of
//! MOEA/D on CEC09 unconstrained MOP test instances", CEC 2009 — the
//! competition's winner; MOEA/D-DE: Li & Zhang, IEEE TEVC 13(2), 2009),
//! as issue 13 item 1 asks.
//!
//! Settings are the report's, not jMetal's MOEA/D-DE defaults (T = 20,
//! nr = 2): neighbourhood `T = 0.1·N`, mating from the neighbourhood with
//! probability `δ = 0.9` (else from the whole population), at most
//! `nr = 0.01·N` replacements per child, DE/rand/1 `y = x_i + F(x_a − x_b)`
//! with `F = 0.5`, `CR = 1.0` (out-of-box coordinates reset uniformly between
//! the bound and `x_i`, MOEA/D-DE's repair), then polynomial mutation
//! `η = 20`, `p = 1/n`. Tchebycheff `g(f | λ, z) = max_k λ_k |f_k − z_k|`
//! with a zero weight read as 10⁻⁴ (as the report's code does).
//!
//! **DRA** (`moead-dra`): every generation works on N/5 subproblems — the M
//! extreme ones (weights nearest the axes) always, the rest by
//! 10-tournaments on the utility π_i (without repetition). Every 50
//! generations `Δ_i = (g_old − g_new)/g_old` (relative decrease of subproblem
//! i's value over the period; absolute when `g_old = 0`) gives
//! `π_i = 1` if `Δ_i > 0.001`, else `min(1, (0.95 + 0.05 Δ_i/0.001) π_i)`.
//! Plain `moead` (the ablation) works on all N subproblems per generation in
//! a random order.
//!
//! **One child at a time**, as in the original: every child is asked, evaluated
//! and inserted before the next is generated (batches of one; the executor
//! evaluates a one-point batch on the calling thread). A generation is one
//! iteration, so an iteration budget counts generations and an evaluation
//! budget stops at exactly its count, possibly inside a generation.
//!
//! **Constraints**: the replacement compares by constrained domination's
//! order — feasible beats infeasible, then the smaller violation, then the
//! smaller Tchebycheff value.
//!
//! The returned Pareto set is the population's constrained-non-dominated
//! members with identical objective vectors kept once. Weights:
//! [`weights`](crate::algorithms::weights) (the competition's files when the
//! caller names their folder, generated for any other N ≥ M).
//!
//! The child-generating step is a [`Reproduction`], so `js-moead`
//! ([`js_moead`](crate::algorithms::js_moead)) reuses this frame with its
//! operator pool.

use std::borrow::Cow;

use std::collections::HashSet;
use std::fmt::Debug;
use std::path::PathBuf;

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use crate::algorithm::{parameters_of, Algorithm, Context, Step};
use crate::algorithms::operators::boundary::uniform_in;
use crate::algorithms::operators::mutation::polynomial_mutation;
use crate::algorithms::weights::weight_vectors;
use crate::error::MooError;
use crate::problem::{Bounds, Problem};
use crate::rng::Purpose;
use crate::solution::Solution;

/// Zero weights are read as this (the report's code).
const ZERO_WEIGHT: f64 = 1e-4;

/// Parameters of the MOEA/D frame.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MoeadParams {
    /// Population size N = number of subproblems.
    pub population_size: usize,
    /// Neighbourhood size T (`None`: `neighbourhood_fraction`·N rounded, at
    /// least 2, at most N − 1).
    pub neighbourhood_size: Option<usize>,
    /// T as a fraction of N when `neighbourhood_size` is `None` (0.1).
    pub neighbourhood_fraction: f64,
    /// δ: probability of mating within the neighbourhood.
    pub neighbourhood_probability: f64,
    /// nr: most replacements per child (`None`: `replacement_fraction`·N
    /// rounded, at least 1).
    pub max_replacements: Option<usize>,
    /// nr as a fraction of N when `max_replacements` is `None` (0.01).
    pub replacement_fraction: f64,
    /// Dynamic resource allocation on (MOEA/D-DRA).
    pub dra: bool,
    /// Generations between utility updates (DRA).
    pub utility_period: usize,
    /// Tournament size of the DRA subproblem selection.
    pub tournament_size: usize,
    /// Folder of weight files `W{M}D_{N}.dat`; `None` or no such file: generated.
    pub weights_dir: Option<PathBuf>,
}

impl MoeadParams {
    /// MOEA/D-DRA as in the CEC 2009 report (N = 100 here; 600 / 1000 at the CEC budget).
    pub fn dra() -> Self {
        Self {
            population_size: 100,
            neighbourhood_size: None,
            neighbourhood_fraction: 0.1,
            neighbourhood_probability: 0.9,
            max_replacements: None,
            replacement_fraction: 0.01,
            dra: true,
            utility_period: 50,
            tournament_size: 10,
            weights_dir: None,
        }
    }

    /// Plain MOEA/D with the same settings and no DRA (the ablation).
    pub fn plain() -> Self {
        Self {
            dra: false,
            ..Self::dra()
        }
    }

    /// The neighbourhood size T this parameter set resolves to.
    pub fn resolved_neighbourhood(&self) -> usize {
        let n = self.population_size;
        self.neighbourhood_size.unwrap_or_else(|| {
            ((self.neighbourhood_fraction * n as f64).round() as usize)
                .max(2)
                .min(n.saturating_sub(1))
        })
    }

    /// The replacement limit nr this parameter set resolves to.
    pub fn resolved_replacements(&self) -> usize {
        self.max_replacements.unwrap_or_else(|| {
            ((self.replacement_fraction * self.population_size as f64).round() as usize).max(1)
        })
    }

    fn check(&self, name: &str) -> Result<(), MooError> {
        let invalid = |param: &str, value: String, expected: &str| MooError::InvalidParameter {
            algorithm: name.into(),
            name: param.into(),
            value,
            expected: expected.into(),
        };
        let n = self.population_size;
        if n < 3 {
            return Err(MooError::PopulationTooSmall {
                algorithm: name.into(),
                needed: 3,
                got: n,
            });
        }
        let t = self.resolved_neighbourhood();
        if t >= n || t < 2 {
            return Err(invalid(
                "neighbourhood_size",
                t.to_string(),
                &format!("2 <= T < N = {n}"),
            ));
        }
        let delta = self.neighbourhood_probability;
        if !(0.0..=1.0).contains(&delta) {
            return Err(invalid(
                "delta",
                delta.to_string(),
                "a probability in [0, 1]",
            ));
        }
        if self.resolved_replacements() == 0 {
            return Err(invalid(
                "nr",
                "0".into(),
                "at least 1 replacement per child",
            ));
        }
        if self.dra && self.utility_period == 0 {
            return Err(invalid(
                "utility_period",
                "0".into(),
                "at least 1 generation",
            ));
        }
        if self.dra && self.tournament_size == 0 {
            return Err(invalid("tournament_size", "0".into(), "at least 1"));
        }
        Ok(())
    }
}

/// Tchebycheff value of `f` for weight `lambda` and ideal point `z`.
pub fn tchebycheff(f: &[f64], lambda: &[f64], z: &[f64]) -> f64 {
    f.iter()
        .zip(lambda)
        .zip(z)
        .map(|((fk, &l), zk)| {
            let l = if l == 0.0 { ZERO_WEIGHT } else { l };
            l * (fk - zk).abs()
        })
        .fold(0.0, f64::max)
}

/// What a [`Reproduction`] sees when it makes the child of one subproblem.
#[derive(Debug, Clone, Copy)]
pub struct Mating<'a> {
    /// The current population (subproblem j's solution at index j).
    pub population: &'a [Solution],
    /// The subproblem the child is made for.
    pub subproblem: usize,
    /// Its mating pool: the neighbourhood (itself included) or everyone.
    pub pool: &'a [usize],
    /// Every subproblem's weight vector.
    pub weights: &'a [Vec<f64>],
    /// The ideal point z.
    pub ideal: &'a [f64],
    /// The decision box.
    pub bounds: &'a Bounds,
    /// The generation (1-based).
    pub generation: usize,
}

impl Mating<'_> {
    /// `k` distinct partners from the pool, all different from the
    /// subproblem; from the whole population when the pool is too small.
    pub fn partners(&self, k: usize, rng: &mut ChaCha8Rng) -> Vec<usize> {
        let i = self.subproblem;
        let n = self.population.len();
        let from_pool = self.pool.iter().filter(|&&j| j != i).count() >= k;
        let mut out = Vec::with_capacity(k);
        while out.len() < k.min(n - 1) {
            let j = if from_pool {
                self.pool[rng.random_range(0..self.pool.len())]
            } else {
                rng.random_range(0..n)
            };
            if j != i && !out.contains(&j) {
                out.push(j);
            }
        }
        out
    }

    /// Subproblem i's Tchebycheff value of solution `j`.
    pub fn scalar(&self, j: usize) -> f64 {
        tchebycheff(
            &self.population[j].objectives,
            &self.weights[self.subproblem],
            self.ideal,
        )
    }
}

/// How a decomposition frame makes one child (the variation step).
pub trait Reproduction: Send + Debug {
    /// Parameters for manifests.
    fn parameters(&self) -> serde_json::Value {
        serde_json::Value::Object(serde_json::Map::new())
    }

    /// A child for `mate.subproblem`, inside the box.
    fn offspring(&mut self, mate: &Mating<'_>, rng: &mut ChaCha8Rng) -> Vec<f64>;

    /// The last child's improvement: Σ over the solutions it replaced of their
    /// relative decrease `(g_old − g_new)/g_old` (0 when it replaced none).
    fn feedback(&mut self, _improvement: f64) {}
}

/// MOEA/D-DRA's variation: DE/rand/1 with MOEA/D-DE's repair, then
/// polynomial mutation.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct DeVariation {
    /// Scale factor F.
    pub f: f64,
    /// Crossover rate CR.
    pub cr: f64,
    /// Polynomial-mutation distribution index η.
    pub eta_m: f64,
    /// Per-variable mutation probability (`None`: 1/n).
    pub mutation_probability: Option<f64>,
}

impl Default for DeVariation {
    /// F = 0.5, CR = 1.0, η = 20, p = 1/n.
    fn default() -> Self {
        Self {
            f: 0.5,
            cr: 1.0,
            eta_m: 20.0,
            mutation_probability: None,
        }
    }
}

impl DeVariation {
    fn check(&self, name: &str) -> Result<(), MooError> {
        let invalid = |param: &str, value: f64, expected: &str| MooError::InvalidParameter {
            algorithm: name.into(),
            name: param.into(),
            value: value.to_string(),
            expected: expected.into(),
        };
        if !(self.f.is_finite() && self.f > 0.0) {
            return Err(invalid("F", self.f, "a finite number > 0"));
        }
        if !(0.0..=1.0).contains(&self.cr) {
            return Err(invalid("CR", self.cr, "a probability in [0, 1]"));
        }
        if !(self.eta_m.is_finite() && self.eta_m >= 0.0) {
            return Err(invalid("eta_m", self.eta_m, "a finite number >= 0"));
        }
        if let Some(p) = self.mutation_probability {
            if !(0.0..=1.0).contains(&p) {
                return Err(invalid(
                    "mutation_probability",
                    p,
                    "a probability in [0, 1]",
                ));
            }
        }
        Ok(())
    }
}

/// Resets coordinates outside the box uniformly between the bound and the
/// parent's value (MOEA/D-DE's repair).
pub fn repair_towards_parent(y: &mut [f64], parent: &[f64], bounds: &Bounds, rng: &mut ChaCha8Rng) {
    for (d, v) in y.iter_mut().enumerate() {
        let (lo, hi) = (bounds.lower()[d], bounds.upper()[d]);
        let p = parent[d].clamp(lo, hi);
        if !v.is_finite() {
            *v = uniform_in(lo, hi, rng);
        } else if *v < lo {
            *v = lo + rng.random::<f64>() * (p - lo);
        } else if *v > hi {
            *v = hi - rng.random::<f64>() * (hi - p);
        }
    }
}

impl Reproduction for DeVariation {
    fn parameters(&self) -> serde_json::Value {
        parameters_of(self)
    }

    fn offspring(&mut self, mate: &Mating<'_>, rng: &mut ChaCha8Rng) -> Vec<f64> {
        let x = &mate.population[mate.subproblem].x;
        let p = mate.partners(2, rng);
        let (a, b) = (&mate.population[p[0]].x, &mate.population[p[1]].x);
        let n = x.len();
        let j_rand = rng.random_range(0..n);
        let mut y: Vec<f64> = (0..n)
            .map(|d| {
                if d == j_rand || rng.random::<f64>() < self.cr {
                    x[d] + self.f * (a[d] - b[d])
                } else {
                    x[d]
                }
            })
            .collect();
        repair_towards_parent(&mut y, x, mate.bounds, rng);
        let pm = self.mutation_probability.unwrap_or(1.0 / n as f64);
        polynomial_mutation(&mut y, mate.bounds, self.eta_m, pm, rng);
        y
    }
}

/// The MOEA/D frame (see the module notes).
#[derive(Debug)]
pub struct Moead {
    name: String,
    params: MoeadParams,
    reproduction: Box<dyn Reproduction>,
    weights: Vec<Vec<f64>>,
    neighbours: Vec<Vec<usize>>,
    everyone: Vec<usize>,
    extremes: Vec<usize>,
    population: Vec<Solution>,
    ideal: Vec<f64>,
    utility: Vec<f64>,
    saved: Vec<Vec<f64>>,
    queue: Vec<usize>,
    cursor: usize,
    pending: Option<(usize, bool)>,
}

impl Moead {
    /// `moead-dra` (`params.dra`) or `moead`, with [`DeVariation::default`].
    pub fn new(params: MoeadParams) -> Result<Self, MooError> {
        let name = if params.dra { "moead-dra" } else { "moead" };
        Self::with_reproduction(name, params, Box::new(DeVariation::default()))
    }

    /// The frame with another variation step and name (`js-moead`).
    pub fn with_reproduction(
        name: &str,
        params: MoeadParams,
        reproduction: Box<dyn Reproduction>,
    ) -> Result<Self, MooError> {
        params.check(name)?;
        Ok(Self {
            name: name.to_string(),
            params,
            reproduction,
            weights: Vec::new(),
            neighbours: Vec::new(),
            everyone: Vec::new(),
            extremes: Vec::new(),
            population: Vec::new(),
            ideal: Vec::new(),
            utility: Vec::new(),
            saved: Vec::new(),
            queue: Vec::new(),
            cursor: 0,
            pending: None,
        })
    }

    /// Checks the DE step's parameters as well (used by [`Moead::new`]'s callers
    /// that change them).
    pub fn with_de(params: MoeadParams, de: DeVariation) -> Result<Self, MooError> {
        let name = if params.dra { "moead-dra" } else { "moead" };
        de.check(name)?;
        Self::with_reproduction(name, params, Box::new(de))
    }

    /// The weight vectors (empty before the run starts).
    pub fn weights(&self) -> &[Vec<f64>] {
        &self.weights
    }

    fn setup(&mut self, m: usize) -> Result<(), MooError> {
        let n = self.params.population_size;
        self.weights = weight_vectors(m, n, self.params.weights_dir.as_deref(), &self.name)?;
        let t = self.params.resolved_neighbourhood();
        self.neighbours = (0..n)
            .map(|i| {
                let mut by_distance: Vec<(f64, usize)> = (0..n)
                    .map(|j| {
                        let d: f64 = self.weights[i]
                            .iter()
                            .zip(&self.weights[j])
                            .map(|(a, b)| (a - b) * (a - b))
                            .sum();
                        (d, j)
                    })
                    .collect();
                by_distance.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
                by_distance.into_iter().take(t).map(|(_, j)| j).collect()
            })
            .collect();
        self.everyone = (0..n).collect();
        let mut extremes: Vec<usize> = (0..m)
            .map(|k| {
                (0..n)
                    .max_by(|&a, &b| {
                        self.weights[a][k]
                            .total_cmp(&self.weights[b][k])
                            .then(b.cmp(&a))
                    })
                    .unwrap_or(0)
            })
            .collect();
        extremes.dedup();
        self.extremes = extremes;
        self.utility = vec![1.0; n];
        Ok(())
    }

    /// The subproblems of generation `g`, in processing order.
    fn schedule(&self, ctx: &Context<'_>, g: usize) -> Vec<usize> {
        let n = self.params.population_size;
        let mut rng = ctx.streams.population(g as u64, Purpose::Selection);
        if !self.params.dra {
            let mut order: Vec<usize> = (0..n).collect();
            for k in (1..n).rev() {
                order.swap(k, rng.random_range(0..=k));
            }
            return order;
        }
        let mut selected = self.extremes.clone();
        let mut candidates: Vec<usize> = (0..n).filter(|i| !selected.contains(i)).collect();
        let wanted = (n / 5).max(selected.len());
        while selected.len() < wanted && !candidates.is_empty() {
            let mut best = rng.random_range(0..candidates.len());
            for _ in 1..self.params.tournament_size {
                let c = rng.random_range(0..candidates.len());
                if self.utility[candidates[c]] > self.utility[candidates[best]] {
                    best = c;
                }
            }
            selected.push(candidates.swap_remove(best));
        }
        selected
    }

    fn update_utility(&mut self) {
        for i in 0..self.population.len() {
            let new = tchebycheff(
                &self.population[i].objectives,
                &self.weights[i],
                &self.ideal,
            );
            let old = tchebycheff(&self.saved[i], &self.weights[i], &self.ideal);
            let delta = if old > 0.0 {
                (old - new) / old
            } else {
                old - new
            };
            self.utility[i] = if delta > 0.001 {
                1.0
            } else {
                ((0.95 + 0.05 * delta / 0.001) * self.utility[i]).min(1.0)
            };
            self.saved[i].clone_from(&self.population[i].objectives);
        }
    }

    /// Inserts the child of subproblem `i` into up to nr members of its pool.
    fn replace(
        &mut self,
        ctx: &Context<'_>,
        g: usize,
        i: usize,
        whole: bool,
        child: Solution,
    ) -> f64 {
        let mut rng = ctx.streams.stream(g as u64, i as u64, Purpose::Replacement);
        let mut order = if whole {
            self.everyone.clone()
        } else {
            self.neighbours[i].clone()
        };
        for k in (1..order.len()).rev() {
            order.swap(k, rng.random_range(0..=k));
        }
        let nr = self.params.resolved_replacements();
        let mut replaced = 0;
        let mut improvement = 0.0;
        for j in order {
            if replaced >= nr {
                break;
            }
            let current = &self.population[j];
            let g_child = tchebycheff(&child.objectives, &self.weights[j], &self.ideal);
            let g_current = tchebycheff(&current.objectives, &self.weights[j], &self.ideal);
            let better = if child.violation != current.violation {
                child.violation < current.violation
            } else {
                g_child < g_current
            };
            if better {
                if child.violation == 0.0 && g_current > 0.0 {
                    improvement += (g_current - g_child) / g_current;
                }
                self.population[j] = child.clone();
                replaced += 1;
            }
        }
        improvement
    }
}

impl Algorithm for Moead {
    fn name(&self) -> &str {
        &self.name
    }

    fn population_size(&self) -> usize {
        self.params.population_size
    }

    /// One child per batch (children are inserted one at a time).
    fn evaluations_per_iteration(&self) -> usize {
        1
    }

    fn validate(&self, problem: &dyn Problem) -> Result<(), MooError> {
        let m = problem.n_obj();
        weight_vectors(
            m,
            self.params.population_size,
            self.params.weights_dir.as_deref(),
            &self.name,
        )
        .map(|_| ())
    }

    fn ask(&mut self, ctx: &Context<'_>) -> Vec<Vec<f64>> {
        let bounds = ctx.problem.bounds();
        if !ctx.initialized {
            if self.weights.is_empty() && self.setup(ctx.problem.n_obj()).is_err() {
                // `validate` accepted these weights; a file changed since gets generated ones.
                self.params.weights_dir = None;
                if self.setup(ctx.problem.n_obj()).is_err() {
                    return Vec::new();
                }
            }
            return (0..self.params.population_size)
                .map(|i| {
                    let mut rng = ctx.streams.stream(0, i as u64, Purpose::Init);
                    (0..bounds.len())
                        .map(|d| uniform_in(bounds.lower()[d], bounds.upper()[d], &mut rng))
                        .collect()
                })
                .collect();
        }
        let g = ctx.iteration + 1;
        if self.cursor == 0 {
            self.queue = self.schedule(ctx, g);
        }
        let i = self.queue[self.cursor];
        let whole = ctx
            .streams
            .stream(g as u64, i as u64, Purpose::Selection)
            .random::<f64>()
            >= self.params.neighbourhood_probability;
        let mut rng = ctx.streams.stream(g as u64, i as u64, Purpose::Crossover);
        let mate = Mating {
            population: &self.population,
            subproblem: i,
            pool: if whole {
                &self.everyone
            } else {
                &self.neighbours[i]
            },
            weights: &self.weights,
            ideal: &self.ideal,
            bounds,
            generation: g,
        };
        let child = self.reproduction.offspring(&mate, &mut rng);
        self.pending = Some((i, whole));
        vec![child]
    }

    fn tell(&mut self, ctx: &Context<'_>, evaluated: Vec<Solution>) -> Step {
        if !ctx.initialized {
            let m = ctx.problem.n_obj();
            self.ideal = vec![f64::INFINITY; m];
            for s in &evaluated {
                for (z, f) in self.ideal.iter_mut().zip(&s.objectives) {
                    *z = z.min(*f);
                }
            }
            self.saved = evaluated.iter().map(|s| s.objectives.clone()).collect();
            self.population = evaluated;
            return Step::Complete;
        }
        let Some((i, whole)) = self.pending.take() else {
            return Step::Partial;
        };
        let g = ctx.iteration + 1;
        for child in evaluated {
            for (z, f) in self.ideal.iter_mut().zip(&child.objectives) {
                *z = z.min(*f);
            }
            let improvement = self.replace(ctx, g, i, whole, child);
            self.reproduction.feedback(improvement);
        }
        self.cursor += 1;
        if self.cursor == self.queue.len() {
            self.cursor = 0;
            if self.params.dra && (ctx.iteration + 1).is_multiple_of(self.params.utility_period) {
                self.update_utility();
            }
            return Step::Complete;
        }
        Step::Partial
    }

    fn population(&self) -> &[Solution] {
        &self.population
    }

    fn pareto_set(&self) -> Cow<'_, [Solution]> {
        Cow::Owned(distinct_nondominated(&self.population))
    }

    fn parameters(&self) -> serde_json::Value {
        /// The frame's parameters, the neighbourhood size T and replacement
        /// cap nr they resolve to for this N, and the variation step's.
        #[derive(serde::Serialize)]
        struct Report<'a> {
            #[serde(flatten)]
            frame: &'a MoeadParams,
            #[serde(rename = "T")]
            t: usize,
            nr: usize,
            variation: serde_json::Value,
        }
        parameters_of(&Report {
            frame: &self.params,
            t: self.params.resolved_neighbourhood(),
            nr: self.params.resolved_replacements(),
            variation: self.reproduction.parameters(),
        })
    }
}

/// The constrained-non-dominated members of `population`, each objective
/// vector once (first occurrence kept, population order).
pub fn distinct_nondominated(population: &[Solution]) -> Vec<Solution> {
    if population.is_empty() {
        return Vec::new();
    }
    let violations: Vec<f64> = population.iter().map(|s| s.violation).collect();
    let front = crate::sorting::nondominated(population, Some(&violations));
    let mut seen = HashSet::with_capacity(front.len());
    front
        .into_iter()
        .filter(|&i| {
            let key: Vec<u64> = population[i]
                .objectives
                .iter()
                .map(|v| v.to_bits())
                .collect();
            seen.insert(key)
        })
        .map(|i| population[i].clone())
        .collect()
}
