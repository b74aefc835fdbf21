//! Helpers shared by the convergence tests.

use moo::{Algorithm, Executor, Problem, Termination};

/// IGD of `algorithm`'s final Pareto set on `problem` after `budget` evaluations, against 1000
/// points of the analytic front.
pub fn igd_of<A: Algorithm>(problem: &dyn Problem, algorithm: A, seed: u64, budget: usize) -> f64 {
    let r = Executor::new(problem, algorithm)
        .seed(seed)
        .termination(Termination::MaxEvaluations(budget))
        .run()
        .unwrap();
    assert!(r.evaluations <= budget);
    let reference = problem.reference_front(1000).unwrap();
    let front: Vec<&[f64]> = r
        .pareto_set
        .iter()
        .map(|s| s.objectives.as_slice())
        .collect();
    pareto::indicators::igd(&front, &reference)
}
