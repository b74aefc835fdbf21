//! SMS-EMOA (Beume, Naujoks & Emmerich, "SMS-EMOA: Multiobjective selection based on dominated
//! hypervolume", EJOR 181(3), 2007) in its generational (μ + μ) form — as pymoo runs it — with
//! hypervolume contributions **estimated by Monte Carlo sampling** where exact ones are too
//! dear (M ≥ 3; the sampling of HypE, Bader & Zitzler, Evol. Comput. 19(1), 2011, §4).
//! `algorithms.md` §0 (constrained domination) and §6 (the hypervolume the lab reports).
//!
//! Per generation:
//! 1. **Mating:** binary tournaments by non-domination rank (constrained: feasible fronts first,
//!    then by violation; an exact tie is a fair coin); NSGA-II's SBX and polynomial mutation
//!    ([`GeneticVariation`]).
//! 2. **Survival** from R = P ∪ Q (the same rank as in NSGA-II, [`crate::sorting::rank`]): whole
//!    fronts while they fit; the last front is cut one member at a time, each time removing
//!    the member of least hypervolume contribution (ties: the later index). An infeasible last
//!    front (one violation value) is cut by crowding distance instead.
//! 3. **Contributions** in objective space normalised by the ideal of R's feasible members and
//!    the nadir of the last front (a zero range counts as 1), reference point 1.1 in every
//!    objective — the lab's measure. M = 2: exact (sort by f₁, the rectangle each point alone
//!    covers). M ≥ 3: `samples` points drawn uniformly in the box [0, 1.1]^M from stream
//!    `(g, 0, Replacement)`; a point's contribution is the number of samples it alone dominates
//!    (weakly), updated incrementally as members are removed.
//!
//! [`Algorithm::pareto_set`] is the population's feasible non-dominated members, each objective
//! vector once. Randomness: variation as NSGA-II (`operators::genetic`), the samples as above;
//! nothing depends on evaluation order or thread count.
//!
//! ```
//! use moo::algorithms::sms_emoa::{SmsEmoa, SmsEmoaParams};
//! use moo::testing::Schaffer2;
//! use moo::{Executor, Termination};
//! let params = SmsEmoaParams { population_size: 20, ..SmsEmoaParams::default() };
//! let r = Executor::new(&Schaffer2::new(2), SmsEmoa::new(params))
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
use crate::algorithms::moead::distinct_nondominated;
use crate::algorithms::operators::genetic::GeneticVariation;
use crate::crowding::crowding_distance;
use crate::error::MooError;
use crate::problem::Problem;
use crate::rng::Purpose;
use crate::solution::Solution;
use crate::sorting::rank;

const NAME: &str = "sms-emoa";

/// The reference point in normalised objective space.
const REFERENCE: f64 = 1.1;

/// Parameters of [`SmsEmoa`].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SmsEmoaParams {
    /// Population size μ (≥ 2); each generation makes μ children.
    pub population_size: usize,
    /// Monte Carlo samples per generation for M ≥ 3 (≥ 100).
    pub samples: usize,
    /// SBX and polynomial mutation.
    #[serde(flatten)]
    pub variation: GeneticVariation,
}

impl Default for SmsEmoaParams {
    /// μ = 100, 20,000 samples, SBX `p_c = 0.9`, `η_c = 20`, polynomial `η_m = 20`, `p_m = 1/D`.
    fn default() -> Self {
        Self {
            population_size: 100,
            samples: 20_000,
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

impl SmsEmoaParams {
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
        if self.samples < 100 {
            return bad("samples", self.samples.to_string(), "at least 100");
        }
        self.variation.validate(NAME)
    }
}

/// SMS-EMOA (module docs).
#[derive(Debug, Clone)]
pub struct SmsEmoa {
    params: SmsEmoaParams,
    population: Vec<Solution>,
    /// Non-domination rank of each member (from the last survival).
    ranks: Vec<usize>,
}

impl SmsEmoa {
    /// A new run with `params`.
    pub fn new(params: SmsEmoaParams) -> Self {
        Self {
            params,
            population: Vec::new(),
            ranks: Vec::new(),
        }
    }

    fn tournament<R: Rng + ?Sized>(&self, rng: &mut R) -> usize {
        let n = self.population.len();
        let a = rng.random_range(0..n);
        let b = rng.random_range(0..n);
        let coin = rng.random::<f64>() < 0.5;
        match self.ranks[a].cmp(&self.ranks[b]) {
            std::cmp::Ordering::Less => a,
            std::cmp::Ordering::Greater => b,
            std::cmp::Ordering::Equal => {
                if coin {
                    a
                } else {
                    b
                }
            }
        }
    }
}

/// The normalised objective vectors of `front` (module docs, step 3): ideal `ideal`, nadir the
/// front's component-wise maximum, a zero (or non-finite) range counting as 1.
fn normalise(front: &[&[f64]], ideal: &[f64]) -> Vec<Vec<f64>> {
    let m = ideal.len();
    let scale: Vec<f64> = (0..m)
        .map(|d| {
            let hi = front.iter().map(|p| p[d]).fold(f64::NEG_INFINITY, f64::max);
            let r = hi - ideal[d];
            if r > 0.0 && r.is_finite() {
                r
            } else {
                1.0
            }
        })
        .collect();
    front
        .iter()
        .map(|p| (0..m).map(|d| (p[d] - ideal[d]) / scale[d]).collect())
        .collect()
}

/// Exact two-objective contributions with reference [`REFERENCE`]: sorted by f₁ (then f₂), each
/// point alone covers `(f₁ of the next − f₁) × (f₂ of the previous − f₂)`.
fn contributions_2d(points: &[Vec<f64>], alive: &[bool]) -> Vec<f64> {
    let mut order: Vec<usize> = (0..points.len()).filter(|&i| alive[i]).collect();
    order.sort_by(|&a, &b| {
        points[a][0]
            .total_cmp(&points[b][0])
            .then(points[a][1].total_cmp(&points[b][1]))
            .then(a.cmp(&b))
    });
    let mut out = vec![f64::INFINITY; points.len()];
    for (k, &i) in order.iter().enumerate() {
        let next_f1 = order.get(k + 1).map_or(REFERENCE, |&j| points[j][0]);
        let prev_f2 = if k == 0 {
            REFERENCE
        } else {
            points[order[k - 1]][1]
        };
        out[i] = (next_f1 - points[i][0]).max(0.0) * (prev_f2 - points[i][1]).max(0.0);
    }
    out
}

/// Removes `remove` members of the mutually non-dominated `points` (normalised) one at a time,
/// each time the one of least hypervolume contribution (ties: the later index); returns the
/// survivors' indices in ascending order. `samples` uniform points of [0, 1.1]^M from `rng`
/// estimate the contributions when M ≥ 3.
fn reduce_by_contribution<R: Rng + ?Sized>(
    points: &[Vec<f64>],
    remove: usize,
    samples: usize,
    rng: &mut R,
) -> Vec<usize> {
    let n = points.len();
    let m = points.first().map_or(0, Vec::len);
    let mut alive = vec![true; n];
    let least = |score: &[f64], alive: &[bool]| -> usize {
        let mut best = usize::MAX;
        for i in (0..n).rev() {
            if alive[i] && (best == usize::MAX || score[i] < score[best]) {
                best = i;
            }
        }
        best
    };
    if m == 2 {
        for _ in 0..remove {
            let c = contributions_2d(points, &alive);
            let i = least(&c, &alive);
            alive[i] = false;
        }
    } else {
        // For each sample, the members that weakly dominate it.
        let mut dominators: Vec<Vec<u32>> = Vec::with_capacity(samples);
        let mut alone = vec![0.0f64; n];
        let mut sample = vec![0.0; m];
        for _ in 0..samples {
            for v in sample.iter_mut() {
                *v = rng.random::<f64>() * REFERENCE;
            }
            let d: Vec<u32> = (0..n)
                .filter(|&i| points[i].iter().zip(&sample).all(|(p, s)| p <= s))
                .map(|i| i as u32)
                .collect();
            if d.len() == 1 {
                alone[d[0] as usize] += 1.0;
            }
            if !d.is_empty() {
                dominators.push(d);
            }
        }
        // Which samples each member dominates, to update only those on its removal.
        let mut covers: Vec<Vec<u32>> = vec![Vec::new(); n];
        for (s, d) in dominators.iter().enumerate() {
            for &i in d {
                covers[i as usize].push(s as u32);
            }
        }
        for _ in 0..remove {
            let i = least(&alone, &alive);
            alive[i] = false;
            for &s in &covers[i] {
                let d = &mut dominators[s as usize];
                d.retain(|&j| j as usize != i);
                if d.len() == 1 {
                    alone[d[0] as usize] += 1.0;
                }
            }
        }
    }
    (0..n).filter(|&i| alive[i]).collect()
}

impl Algorithm for SmsEmoa {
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
            .ask(ctx, &self.population, n, |rng| self.tournament(rng))
    }

    fn tell(&mut self, ctx: &Context<'_>, evaluated: Vec<Solution>) -> Step {
        let mu = self.params.population_size;
        let mut union = std::mem::take(&mut self.population);
        union.extend(evaluated);
        let constrained = ctx.problem.n_constraints() > 0;
        let violations: Option<Vec<f64>> =
            constrained.then(|| union.iter().map(|s| s.violation).collect());
        let ranks = rank(&union, violations.as_deref());
        let mut order: Vec<usize> = (0..union.len()).collect();
        order.sort_by_key(|&i| (ranks[i], i));
        let mut kept: Vec<usize> = Vec::with_capacity(mu);
        let mut start = 0;
        while start < order.len() && kept.len() < mu {
            let r = ranks[order[start]];
            let end = order[start..]
                .iter()
                .position(|&i| ranks[i] != r)
                .map_or(order.len(), |p| start + p);
            let front = &order[start..end];
            if kept.len() + front.len() <= mu {
                kept.extend_from_slice(front);
            } else {
                let slots = mu - kept.len();
                let objectives: Vec<&[f64]> = front
                    .iter()
                    .map(|&i| union[i].objectives.as_slice())
                    .collect();
                let survivors = if union[front[0]].violation > 0.0 {
                    let d = crowding_distance(&objectives);
                    let mut by: Vec<usize> = (0..front.len()).collect();
                    by.sort_by(|&a, &b| d[b].total_cmp(&d[a]).then(a.cmp(&b)));
                    by.truncate(slots);
                    by.sort_unstable();
                    by
                } else {
                    let m = objectives[0].len();
                    let mut ideal = vec![f64::INFINITY; m];
                    for s in union.iter().filter(|s| s.violation == 0.0) {
                        for (z, v) in ideal.iter_mut().zip(&s.objectives) {
                            *z = z.min(*v);
                        }
                    }
                    let points = normalise(&objectives, &ideal);
                    let generation = if ctx.initialized {
                        ctx.iteration as u64 + 1
                    } else {
                        0
                    };
                    let mut rng = ctx.streams.stream(generation, 0, Purpose::Replacement);
                    reduce_by_contribution(
                        &points,
                        front.len() - slots,
                        self.params.samples,
                        &mut rng,
                    )
                };
                kept.extend(survivors.into_iter().map(|k| front[k]));
            }
            start = end;
        }
        let mut slots: Vec<Option<Solution>> = union.into_iter().map(Some).collect();
        self.ranks = kept.iter().map(|&i| ranks[i]).collect();
        self.population = kept
            .iter()
            .map(|&i| slots[i].take().expect("survival keeps each index once"))
            .collect();
        Step::Complete
    }

    fn population(&self) -> &[Solution] {
        &self.population
    }

    fn pareto_set(&self) -> Cow<'_, [Solution]> {
        Cow::Owned(distinct_nondominated(&self.population))
    }

    fn parameters(&self) -> serde_json::Value {
        parameters_of(&self.params)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn two_objective_contributions_are_the_exclusive_rectangles() {
        let pts = vec![vec![0.0, 1.0], vec![0.5, 0.5], vec![1.0, 0.0]];
        let c = contributions_2d(&pts, &[true, true, true]);
        // (0.5 − 0) × (1.1 − 1.0), (1.0 − 0.5) × (1.0 − 0.5), (1.1 − 1.0) × (0.5 − 0)
        assert!((c[0] - 0.05).abs() < 1e-12 && (c[1] - 0.25).abs() < 1e-12);
        assert!((c[2] - 0.05).abs() < 1e-12);
    }

    #[test]
    fn the_least_contributor_goes_first_in_two_and_three_objectives() {
        // 2-D: of the two close points, (0.40, 0.60) alone covers 0.02 × 0.40 = 0.008 and
        // (0.42, 0.58) alone covers 0.58 × 0.02 = 0.0116: the first goes.
        let pts = vec![
            vec![0.0, 1.0],
            vec![0.40, 0.60],
            vec![0.42, 0.58],
            vec![1.0, 0.0],
        ];
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        assert_eq!(
            reduce_by_contribution(&pts, 1, 1000, &mut rng),
            vec![0, 2, 3]
        );
        // 3-D: a point nearly on top of another (both deep inside) is removed, not an extreme.
        let pts = vec![
            vec![0.0, 1.0, 1.0],
            vec![1.0, 0.0, 1.0],
            vec![1.0, 1.0, 0.0],
            vec![0.50, 0.50, 0.50],
            vec![0.51, 0.50, 0.49],
        ];
        let kept = reduce_by_contribution(&pts, 1, 20_000, &mut rng);
        assert_eq!(kept.len(), 4);
        assert!(
            kept.contains(&0) && kept.contains(&1) && kept.contains(&2),
            "{kept:?}"
        );
    }

    #[test]
    fn invalid_parameters_are_named() {
        let p = SmsEmoaParams {
            samples: 10,
            ..SmsEmoaParams::default()
        };
        assert!(p.validate().unwrap_err().to_string().contains("samples"));
        let p = SmsEmoaParams {
            population_size: 1,
            ..SmsEmoaParams::default()
        };
        assert!(p
            .validate()
            .unwrap_err()
            .to_string()
            .contains("population_size"));
    }
}
