//! The generation step of the genetic algorithms: a uniform initial population, and offspring
//! by binary tournaments, simulated binary crossover and polynomial mutation — shared by
//! NSGA-II (Deb, Pratap, Agarwal & Meyarivan, IEEE TEVC 6(2), 2002, §III) and NSGA-III (Deb &
//! Jain, IEEE TEVC 18(4), 2014, §IV-A: "the same recombination and mutation as NSGA-II");
//! `algorithms.md` §5. The algorithms differ only in the tournament, which the caller passes.
//!
//! Streams (fixed, so runs are reproducible whatever the thread count): individual i of the
//! initial population draws from `(0, i, Init)`; in generation `g`, the executor's iteration
//! plus one, parent pair `k` draws its two tournaments from `(g, k, Selection)` and its
//! crossover coin and SBX from `(g, k, Crossover)`, child `j` its mutation from
//! `(g, j, Mutation)`.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use super::boundary::uniform_in;
use super::mutation::polynomial_mutation;
use super::sbx::sbx;
use crate::algorithm::Context;
use crate::error::MooError;
use crate::problem::Bounds;
use crate::rng::{Purpose, RngStreams};
use crate::solution::Solution;

/// `n` points drawn uniformly in `bounds`, point `i` from stream `(0, i, Init)`.
pub fn uniform_population(streams: &RngStreams, bounds: &Bounds, n: usize) -> Vec<Vec<f64>> {
    (0..n)
        .map(|i| {
            let mut rng = streams.stream(0, i as u64, Purpose::Init);
            (0..bounds.len())
                .map(|d| uniform_in(bounds.lower()[d], bounds.upper()[d], &mut rng))
                .collect()
        })
        .collect()
}

/// SBX and polynomial-mutation settings of one generation step.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct GeneticVariation {
    /// Probability `p_c` that a parent pair is recombined.
    pub crossover_probability: f64,
    /// SBX distribution index `η_c`.
    pub crossover_eta: f64,
    /// SBX per-variable recombination probability.
    pub crossover_variable_probability: f64,
    /// Polynomial-mutation distribution index `η_m`.
    pub mutation_eta: f64,
    /// Per-variable mutation probability `p_m`; `None` = `1/D`.
    pub mutation_probability: Option<f64>,
}

impl GeneticVariation {
    /// Typed errors naming the parameter, for `algorithm`: the probabilities (`p_c`, the SBX
    /// per-variable one, `p_m` when set) in [0, 1], the distribution indices finite and ≥ 0.
    pub fn validate(&self, algorithm: &str) -> Result<(), MooError> {
        let invalid = |name: &str, value: f64, expected: &str| MooError::InvalidParameter {
            algorithm: algorithm.into(),
            name: name.into(),
            value: value.to_string(),
            expected: expected.into(),
        };
        for (name, p) in [
            ("crossover_probability", Some(self.crossover_probability)),
            (
                "crossover_variable_probability",
                Some(self.crossover_variable_probability),
            ),
            ("mutation_probability", self.mutation_probability),
        ] {
            if let Some(p) = p {
                if !(0.0..=1.0).contains(&p) {
                    return Err(invalid(name, p, "a probability in [0, 1]"));
                }
            }
        }
        for (name, eta) in [
            ("crossover_eta", self.crossover_eta),
            ("mutation_eta", self.mutation_eta),
        ] {
            if !(eta.is_finite() && eta >= 0.0) {
                return Err(invalid(name, eta, "a finite distribution index >= 0"));
            }
        }
        Ok(())
    }

    /// The whole `ask` of a generational algorithm: the uniform initial population of `n`
    /// before the first `tell`, then [`GeneticVariation::offspring`].
    pub fn ask(
        &self,
        ctx: &Context<'_>,
        population: &[Solution],
        n: usize,
        tournament: impl FnMut(&mut ChaCha8Rng) -> usize,
    ) -> Vec<Vec<f64>> {
        if !ctx.initialized {
            return uniform_population(&ctx.streams, ctx.problem.bounds(), n);
        }
        self.offspring(ctx, population, n, tournament)
    }

    /// `n` children of `population` for generation `ctx.iteration + 1`: ⌈n/2⌉ parent pairs,
    /// each parent the winner of `tournament` (an index into `population`), recombined by SBX
    /// with probability `p_c` (else copied), then every child mutated.
    pub fn offspring(
        &self,
        ctx: &Context<'_>,
        population: &[Solution],
        n: usize,
        mut tournament: impl FnMut(&mut ChaCha8Rng) -> usize,
    ) -> Vec<Vec<f64>> {
        let bounds = ctx.problem.bounds();
        let generation = ctx.iteration as u64 + 1;
        let p_m = self
            .mutation_probability
            .unwrap_or(1.0 / bounds.len().max(1) as f64);
        let mut offspring = Vec::with_capacity(n + 1);
        for k in 0..n.div_ceil(2) {
            let mut select = ctx.streams.stream(generation, k as u64, Purpose::Selection);
            let a = tournament(&mut select);
            let b = tournament(&mut select);
            let (pa, pb) = (&population[a].x, &population[b].x);
            let mut cross = ctx.streams.stream(generation, k as u64, Purpose::Crossover);
            let (c1, c2) = if cross.random::<f64>() < self.crossover_probability {
                sbx(
                    pa,
                    pb,
                    bounds,
                    self.crossover_eta,
                    self.crossover_variable_probability,
                    &mut cross,
                )
            } else {
                (pa.clone(), pb.clone())
            };
            offspring.push(c1);
            offspring.push(c2);
        }
        offspring.truncate(n);
        for (j, child) in offspring.iter_mut().enumerate() {
            let mut rng = ctx.streams.stream(generation, j as u64, Purpose::Mutation);
            polynomial_mutation(child, bounds, self.mutation_eta, p_m, &mut rng);
        }
        offspring
    }
}
