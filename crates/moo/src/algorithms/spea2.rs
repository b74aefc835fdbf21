//! SPEA2, the Strength Pareto Evolutionary Algorithm 2 (Zitzler, Laumanns & Thiele, "SPEA2:
//! Improving the Strength Pareto Evolutionary Algorithm", TIK-Report 103, ETH Zürich, 2001),
//! with constrained domination (Deb 2000, as every firepath optimizer; `algorithms.md` §0) — a
//! classic baseline beside NSGA-II (§5).
//!
//! Per generation, with the archive A (N̄ = N members) and the N offspring Q just evaluated:
//! 1. **Fitness** of every member i of R = A ∪ Q (report §3.1): strength S(i) = how many members
//!    i dominates, raw fitness R(i) = Σ S(j) over the members j that dominate i (0 for the
//!    non-dominated), density D(i) = 1 / (σᵢᵏ + 2) with σᵢᵏ the distance to its k-th nearest
//!    neighbour, k = ⌊√|R|⌋; F(i) = R(i) + D(i). Domination is constrained domination, so a
//!    feasible member dominates every infeasible one.
//! 2. **Environmental selection** (§3.2): the members with F < 1 (the non-dominated) form the
//!    next archive; fewer than N̄ are filled up with the best dominated ones by F (ties by
//!    index); more than N̄ are truncated one at a time, removing the member whose sorted
//!    distances to the others are lexicographically smallest (the nearest neighbour first,
//!    ties broken by the second nearest, …; remaining ties by index).
//! 3. **Mating** (§3, step 5): binary tournaments with replacement on the archive by F (smaller
//!    wins; an exact tie is a fair coin), then the NSGA-II variation: SBX (`η_c = 20`,
//!    `p_c = 0.9`, per-variable 0.5) and polynomial mutation (`η_m = 20`, `p_m = 1/D`)
//!    ([`GeneticVariation`]).
//!
//! Distances are Euclidean in objective space **normalised** by the range of R per objective (a
//! zero range counts as 1), so objectives of different units (the UAV problem's metres and
//! degrees) weigh alike; the report uses raw objectives, pymoo normalises too.
//!
//! [`Algorithm::pareto_set`] is the archive's non-dominated members. Randomness: as NSGA-II
//! (`operators::genetic`), nothing depends on evaluation order or thread count.
//!
//! ```
//! use moo::algorithms::spea2::{Spea2, Spea2Params};
//! use moo::testing::Schaffer2;
//! use moo::{Executor, Termination};
//! let params = Spea2Params { population_size: 20, ..Spea2Params::default() };
//! let r = Executor::new(&Schaffer2::new(2), Spea2::new(params))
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
use crate::dominance::constrained_dominates;
use crate::error::MooError;
use crate::problem::Problem;
use crate::solution::Solution;

const NAME: &str = "spea2";

/// Parameters of [`Spea2`] (the report's archive size N̄ = N; NSGA-II's variation).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Spea2Params {
    /// Population size N, also the archive size N̄ (≥ 2).
    pub population_size: usize,
    /// SBX and polynomial mutation.
    #[serde(flatten)]
    pub variation: GeneticVariation,
}

impl Default for Spea2Params {
    /// N = N̄ = 100; SBX `p_c = 0.9`, `η_c = 20`; polynomial mutation `η_m = 20`, `p_m = 1/D`.
    fn default() -> Self {
        Self {
            population_size: 100,
            variation: GeneticVariation {
                crossover_probability: 0.9,
                crossover_eta: 20.0,
                crossover_variable_probability: 0.5,
                mutation_eta: 20.0,
                mutation_probability: None,
            },
        }
    }
}

impl Spea2Params {
    /// Typed errors naming the parameter.
    pub fn validate(&self) -> Result<(), MooError> {
        let bad = |name: &str, value: String, expected: &str| {
            Err(MooError::InvalidParameter {
                algorithm: NAME.into(),
                name: name.into(),
                value,
                expected: expected.into(),
            })
        };
        if self.population_size < 2 {
            return bad(
                "population_size",
                self.population_size.to_string(),
                "at least 2",
            );
        }
        self.variation.validate(NAME)
    }
}

/// SPEA2 (module docs).
#[derive(Debug, Clone)]
pub struct Spea2 {
    params: Spea2Params,
    archive: Vec<Solution>,
    /// F of each archive member (from the last fitness assignment).
    fitness: Vec<f64>,
}

impl Spea2 {
    /// A new run with `params`.
    pub fn new(params: Spea2Params) -> Self {
        Self {
            params,
            archive: Vec::new(),
            fitness: Vec::new(),
        }
    }

    fn tournament<R: Rng + ?Sized>(&self, rng: &mut R) -> usize {
        let n = self.archive.len();
        let a = rng.random_range(0..n);
        let b = rng.random_range(0..n);
        // The coin is drawn in every tournament so the stream layout does not depend on the
        // outcome.
        let coin = rng.random::<f64>() < 0.5;
        let (fa, fb) = (self.fitness[a], self.fitness[b]);
        if fa < fb || (fa == fb && coin) {
            a
        } else {
            b
        }
    }
}

/// Euclidean distances between every pair of `set`'s objective vectors, each objective divided
/// by its range over `set` (a zero range counts as 1).
fn normalised_distances(set: &[Solution]) -> Vec<Vec<f64>> {
    let m = set.first().map_or(0, |s| s.objectives.len());
    let range: Vec<f64> = (0..m)
        .map(|d| {
            let (lo, hi) = set
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
                    (lo.min(s.objectives[d]), hi.max(s.objectives[d]))
                });
            let r = hi - lo;
            if r > 0.0 && r.is_finite() {
                r
            } else {
                1.0
            }
        })
        .collect();
    let n = set.len();
    let mut dist = vec![vec![0.0; n]; n];
    for i in 0..n {
        for j in i + 1..n {
            let d = (0..m)
                .map(|k| {
                    let t = (set[i].objectives[k] - set[j].objectives[k]) / range[k];
                    t * t
                })
                .sum::<f64>()
                .sqrt();
            dist[i][j] = d;
            dist[j][i] = d;
        }
    }
    dist
}

/// SPEA2's fitness F = R + D of every member of `set` (report §3.1) given its distances.
fn fitness(set: &[Solution], dist: &[Vec<f64>]) -> Vec<f64> {
    let n = set.len();
    let mut dominates = vec![Vec::new(); n];
    let mut strength = vec![0usize; n];
    for i in 0..n {
        for j in 0..n {
            if i != j && constrained_dominates(&set[i], &set[j]) {
                dominates[i].push(j);
                strength[i] += 1;
            }
        }
    }
    let mut raw = vec![0usize; n];
    for i in 0..n {
        for &j in &dominates[i] {
            raw[j] += strength[i];
        }
    }
    let k = ((n as f64).sqrt() as usize).clamp(1, n.saturating_sub(1).max(1));
    (0..n)
        .map(|i| {
            let mut d: Vec<f64> = (0..n).filter(|&j| j != i).map(|j| dist[i][j]).collect();
            let sigma = if d.is_empty() {
                0.0
            } else {
                let kth = (k - 1).min(d.len() - 1);
                d.select_nth_unstable_by(kth, f64::total_cmp);
                d[kth]
            };
            raw[i] as f64 + 1.0 / (sigma + 2.0)
        })
        .collect()
}

/// The indices of `set` kept by SPEA2's environmental selection (report §3.2) for an archive
/// of `capacity`, in ascending order.
fn environmental_selection(f: &[f64], dist: &[Vec<f64>], capacity: usize) -> Vec<usize> {
    let n = f.len();
    let mut kept: Vec<usize> = (0..n).filter(|&i| f[i] < 1.0).collect();
    if kept.len() < capacity {
        let mut dominated: Vec<usize> = (0..n).filter(|&i| f[i] >= 1.0).collect();
        dominated.sort_by(|&a, &b| f[a].total_cmp(&f[b]).then(a.cmp(&b)));
        kept.extend(dominated.into_iter().take(capacity - kept.len()));
        kept.sort_unstable();
        return kept;
    }
    // Truncation: each kept member's distances to the other kept members, ascending.
    let mut neighbours: Vec<Vec<(f64, usize)>> = kept
        .iter()
        .map(|&i| {
            let mut row: Vec<(f64, usize)> = kept
                .iter()
                .filter(|&&j| j != i)
                .map(|&j| (dist[i][j], j))
                .collect();
            row.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            row
        })
        .collect();
    while kept.len() > capacity {
        let mut worst = 0;
        for c in 1..kept.len() {
            let (a, b) = (&neighbours[c], &neighbours[worst]);
            let smaller = a
                .iter()
                .zip(b.iter())
                .map(|(x, y)| x.0.total_cmp(&y.0))
                .find(|o| o.is_ne())
                .is_some_and(|o| o.is_lt());
            if smaller {
                worst = c;
            }
        }
        let removed = kept.remove(worst);
        neighbours.remove(worst);
        for row in &mut neighbours {
            if let Some(p) = row.iter().position(|&(_, j)| j == removed) {
                row.remove(p);
            }
        }
    }
    kept
}

impl Algorithm for Spea2 {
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
            .variation
            .ask(ctx, &self.archive, n, |rng| self.tournament(rng))
    }

    fn tell(&mut self, _ctx: &Context<'_>, evaluated: Vec<Solution>) -> Step {
        let mut union = std::mem::take(&mut self.archive);
        union.extend(evaluated);
        let dist = normalised_distances(&union);
        let f = fitness(&union, &dist);
        let kept = environmental_selection(&f, &dist, self.params.population_size);
        let mut slots: Vec<Option<Solution>> = union.into_iter().map(Some).collect();
        self.fitness = kept.iter().map(|&i| f[i]).collect();
        self.archive = kept
            .iter()
            .map(|&i| slots[i].take().expect("selection keeps each index once"))
            .collect();
        Step::Complete
    }

    fn population(&self) -> &[Solution] {
        &self.archive
    }

    fn pareto_set(&self) -> Cow<'_, [Solution]> {
        Cow::Owned(
            self.archive
                .iter()
                .filter(|s| !self.archive.iter().any(|o| constrained_dominates(o, s)))
                .cloned()
                .collect(),
        )
    }

    fn parameters(&self) -> serde_json::Value {
        parameters_of(&self.params)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sol(objectives: &[f64], violation: f64) -> Solution {
        Solution {
            x: vec![0.0],
            objectives: objectives.to_vec(),
            constraints: Vec::new(),
            violation,
        }
    }

    #[test]
    fn fitness_is_raw_strength_plus_density() {
        // a dominates b and c; b dominates c; d is non-dominated.
        let set = [
            sol(&[0.0, 0.0], 0.0),
            sol(&[1.0, 1.0], 0.0),
            sol(&[2.0, 2.0], 0.0),
            sol(&[-1.0, 3.0], 0.0),
        ];
        let dist = normalised_distances(&set);
        let f = fitness(&set, &dist);
        // strengths: a 2, b 1, c 0, d 0 (d dominates nothing: c = (2, 2) vs (-1, 3)).
        // raw: a 0, b S(a) = 2, c S(a) + S(b) = 3, d 0.
        assert!(f[0] < 1.0 && f[3] < 1.0);
        assert_eq!(f[1].floor(), 2.0);
        assert_eq!(f[2].floor(), 3.0);
        // D = 1 / (σ + 2) lies in (0, 0.5].
        assert!(f.iter().all(|v| v.fract() > 0.0 && v.fract() <= 0.5));
    }

    #[test]
    fn feasible_members_dominate_infeasible_ones() {
        let set = [sol(&[5.0, 5.0], 0.0), sol(&[0.0, 0.0], 0.3)];
        let f = fitness(&set, &normalised_distances(&set));
        assert!(f[0] < 1.0 && f[1] >= 1.0);
    }

    #[test]
    fn truncation_removes_the_most_crowded_member() {
        // Five non-dominated points on a line; the two at 0.50 and 0.51 are the closest pair,
        // and of them 0.51 has the nearer second neighbour (0.6).
        let xs = [0.0, 0.5, 0.51, 0.6, 1.0];
        let set: Vec<Solution> = xs.iter().map(|&x| sol(&[x, 1.0 - x], 0.0)).collect();
        let dist = normalised_distances(&set);
        let f = fitness(&set, &dist);
        assert_eq!(environmental_selection(&f, &dist, 4), vec![0, 1, 3, 4]);
        assert_eq!(environmental_selection(&f, &dist, 5), vec![0, 1, 2, 3, 4]);
    }

    #[test]
    fn a_small_archive_is_filled_with_the_best_dominated() {
        let set = [
            sol(&[0.0, 0.0], 0.0),
            sol(&[3.0, 3.0], 0.0),
            sol(&[1.0, 1.0], 0.0),
        ];
        let dist = normalised_distances(&set);
        let f = fitness(&set, &dist);
        assert_eq!(environmental_selection(&f, &dist, 2), vec![0, 2]);
    }

    #[test]
    fn invalid_parameters_are_named() {
        let p = Spea2Params {
            population_size: 1,
            ..Spea2Params::default()
        };
        assert!(p
            .validate()
            .unwrap_err()
            .to_string()
            .contains("population_size"));
        let mut p = Spea2Params::default();
        p.variation.crossover_probability = 1.5;
        assert!(p
            .validate()
            .unwrap_err()
            .to_string()
            .contains("crossover_probability"));
    }
}
