//! Random search: every iteration samples N points uniformly in the box and
//! keeps the constrained-non-dominated set of everything seen. A baseline
//! (pymoo ships one too) and the executor's simplest real client.

use std::borrow::Cow;

use rand::Rng;

use crate::algorithm::{Algorithm, Context, Step};
use crate::dominance::{compare, Dominance};
use crate::error::MooError;
use crate::problem::Problem;
use crate::rng::Purpose;
use crate::solution::Solution;

/// Uniform random sampling with an unbounded non-dominated set.
#[derive(Debug, Clone)]
pub struct RandomSearch {
    population_size: usize,
    population: Vec<Solution>,
    nondominated: Vec<Solution>,
}

impl RandomSearch {
    /// Samples `population_size` points per iteration.
    pub fn new(population_size: usize) -> Self {
        Self {
            population_size,
            population: Vec::new(),
            nondominated: Vec::new(),
        }
    }

    fn merge(&mut self, candidates: &[Solution]) {
        for c in candidates {
            let mut keep = true;
            self.nondominated.retain(|a| match compare(a, c) {
                Dominance::Dominates | Dominance::Equal => {
                    keep = false;
                    true
                }
                Dominance::Dominated => false,
                Dominance::NonDominated => true,
            });
            if keep {
                self.nondominated.push(c.clone());
            }
        }
    }
}

impl Algorithm for RandomSearch {
    fn name(&self) -> &str {
        "random-search"
    }

    fn population_size(&self) -> usize {
        self.population_size
    }

    fn validate(&self, _problem: &dyn Problem) -> Result<(), MooError> {
        if self.population_size == 0 {
            return Err(MooError::PopulationTooSmall {
                algorithm: self.name().into(),
                needed: 1,
                got: 0,
            });
        }
        Ok(())
    }

    fn ask(&mut self, ctx: &Context<'_>) -> Vec<Vec<f64>> {
        let bounds = ctx.problem.bounds();
        let iteration = if ctx.initialized {
            ctx.iteration as u64 + 1
        } else {
            0
        };
        (0..self.population_size)
            .map(|i| {
                let mut rng = ctx.streams.stream(iteration, i as u64, Purpose::Init);
                bounds
                    .lower()
                    .iter()
                    .zip(bounds.upper())
                    .map(|(&lo, &hi)| lo + rng.random::<f64>() * (hi - lo))
                    .collect()
            })
            .collect()
    }

    fn tell(&mut self, _ctx: &Context<'_>, evaluated: Vec<Solution>) -> Step {
        self.merge(&evaluated);
        self.population = evaluated;
        Step::Complete
    }

    fn population(&self) -> &[Solution] {
        &self.population
    }

    fn pareto_set(&self) -> Cow<'_, [Solution]> {
        Cow::Borrowed(&self.nondominated)
    }

    fn parameters(&self) -> serde_json::Value {
        serde_json::json!({ "population_size": self.population_size })
    }
}
