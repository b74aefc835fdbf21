//! Issue 13, item 4, for every algorithm of the registry: an evaluation
//! budget is spent exactly, also when it is not `N + k·N` and when it ends
//! inside the initialisation (PVDE-MOJS's constraint-driven replacements),
//! and no Pareto set handed back holds two members with the same objective
//! vector, on a problem whose objectives are step functions (many ties).

use moo::algorithms::registry::{by_name, names, AlgorithmOptions};
use moo::testing::BinhKorn;
use moo::{Bounds, Evaluation, Executor, Problem, StopReason, Termination};

/// `f1 = ⌊5 x₀⌋/5`, `f2 = 1 − f1 + ⌊3 x₁⌋/3` (two objectives) or
/// `f1 + ⌊3 x₁⌋/3` (one): every objective vector is shared by a whole box of
/// decision vectors, and the Pareto front has only six points.
struct Steps {
    n_obj: usize,
    bounds: Bounds,
}

impl Steps {
    fn new(n_obj: usize) -> Self {
        Self {
            n_obj,
            bounds: Bounds::uniform(3, 0.0, 1.0).unwrap(),
        }
    }
}

impl Problem for Steps {
    fn name(&self) -> &str {
        "steps"
    }
    fn n_obj(&self) -> usize {
        self.n_obj
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
        let f1 = (5.0 * x[0]).floor().min(4.0) / 5.0;
        let g = (3.0 * x[1]).floor().min(2.0) / 3.0;
        if self.n_obj == 1 {
            out.objectives[0] = f1 + g;
        } else {
            out.objectives[0] = f1;
            out.objectives[1] = 1.0 - f1 + g;
        }
    }
}

/// Binh–Korn with one objective (the sum), for the single-objective `js`.
struct BinhKornSum(BinhKorn);

impl Problem for BinhKornSum {
    fn name(&self) -> &str {
        "binh-korn-sum"
    }
    fn n_obj(&self) -> usize {
        1
    }
    fn bounds(&self) -> &Bounds {
        self.0.bounds()
    }
    fn constraint_names(&self) -> &[String] {
        self.0.constraint_names()
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
        let mut inner = Evaluation::for_problem(&self.0);
        self.0.evaluate(x, &mut inner);
        out.objectives[0] = inner.objectives.iter().sum();
        out.constraints.copy_from_slice(&inner.constraints);
    }
}

fn options(n: usize) -> AlgorithmOptions {
    AlgorithmOptions {
        population: n,
        archive_capacity: Some(n),
        ..AlgorithmOptions::default()
    }
}

#[test]
fn every_registry_algorithm_spends_exactly_its_evaluation_budget() {
    let (two, one) = (BinhKorn::new(), BinhKornSum(BinhKorn::new()));
    for name in names() {
        let problem: &dyn Problem = if name == "js" { &one } else { &two };
        // 20 individuals: budgets inside the initialisation, one past it,
        // and neither N + k·N nor a multiple of N.
        for budget in [7, 21, 37, 433, 1_010] {
            let algorithm = by_name(name, &options(20)).unwrap();
            let r = Executor::new(problem, algorithm)
                .seed(3)
                .termination(Termination::MaxEvaluations(budget))
                .run()
                .unwrap_or_else(|e| panic!("{name} {budget}: {e}"));
            assert_eq!(r.evaluations, budget, "{name}, budget {budget}");
            assert_eq!(r.stopped_by, StopReason::MaxEvaluations, "{name}");
            assert_eq!(r.history.last().unwrap().evaluations, budget, "{name}");
            assert!(!r.pareto_set.is_empty(), "{name}, budget {budget}");
        }
    }
}

#[test]
fn pvde_mojs_initial_replacements_count_against_the_budget() {
    // Binh–Korn's box is mostly infeasible near x = (5, 3): PVDE-MOJS
    // replaces eliminated initial individuals; the runs still stop at the
    // budget, and the iteration count shows the replacements were paid for.
    let problem = BinhKorn::new();
    let run = |budget| {
        Executor::new(&problem, by_name("pvde-mojs", &options(100)).unwrap())
            .seed(1)
            .termination(Termination::MaxEvaluations(budget))
            .run()
            .unwrap()
    };
    let r = run(5_100);
    assert_eq!(r.evaluations, 5_100);
    let replaced: usize = r.history[0].evaluations - 100;
    assert!(replaced > 0, "this seed must trigger replacements");
    assert_eq!(r.max_iterations, 50);
    // 5,100 − 100 − replaced evaluations of 100 each: the last is partial
    assert_eq!(r.iterations, (5_000 - replaced).div_ceil(100));
}

#[test]
fn no_registry_pareto_set_holds_two_equal_objective_vectors() {
    let (two, one) = (Steps::new(2), Steps::new(1));
    for name in names() {
        let problem: &dyn Problem = if name == "js" { &one } else { &two };
        for seed in [1, 2] {
            let algorithm = by_name(name, &options(30)).unwrap();
            let r = Executor::new(problem, algorithm)
                .seed(seed)
                .termination(Termination::MaxEvaluations(1_530))
                .run()
                .unwrap();
            let mut keys: Vec<Vec<u64>> = r
                .pareto_set
                .iter()
                .map(|s| s.objectives.iter().map(|v| (v + 0.0).to_bits()).collect())
                .collect();
            let n = keys.len();
            keys.sort();
            keys.dedup();
            assert_eq!(keys.len(), n, "{name}: duplicate objective vectors");
            assert!(n >= 1, "{name}");
            if name != "js" && name != "random-search" {
                // the whole front (six points) is easy to find
                assert!(n >= 4, "{name}: {n} points");
            }
            assert_eq!(r.history.last().unwrap().pareto_set_size, n, "{name}");
        }
    }
}

#[test]
fn nsga2_population_holds_duplicates_that_the_result_drops() {
    // The duplicates are real: NSGA-II's population keeps identical copies
    // on this problem, so the test above checks the executor's filter.
    let problem = Steps::new(2);
    let r = Executor::new(&problem, by_name("nsga2", &options(30)).unwrap())
        .seed(1)
        .termination(Termination::MaxEvaluations(1_530))
        .run()
        .unwrap();
    let mut keys: Vec<Vec<u64>> = r
        .population
        .iter()
        .map(|s| s.objectives.iter().map(|v| v.to_bits()).collect())
        .collect();
    keys.sort();
    keys.dedup();
    assert!(keys.len() < r.population.len());
    assert!(r.pareto_set.len() <= 6);
}
