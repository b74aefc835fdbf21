//! Issue 14, item 1: problem seeds (`Problem::seeds`) enter the initial population of every
//! algorithm of the catalogue — at most `⌊fraction · N⌋` of them, clamped into the bounds,
//! evaluated and counted in an exact budget, bit-identical for 1 and 4 threads.

use std::sync::Mutex;

use moo::algorithms::registry::{by_name, lookup, names, AlgorithmOptions};
use moo::{Bounds, Evaluation, Executor, Problem, Termination};

const N: usize = 20;

/// Schaffer-like sphere pair on `[-5, 5]³` (or their sum for single-objective algorithms) that
/// offers `seeds` and logs every evaluated vector in evaluation order of batches.
struct Seeded {
    n_obj: usize,
    bounds: Bounds,
    seeds: Vec<Vec<f64>>,
    log: Mutex<Vec<Vec<f64>>>,
}

impl Seeded {
    fn new(n_obj: usize, seeds: Vec<Vec<f64>>) -> Self {
        Self {
            n_obj,
            bounds: Bounds::uniform(3, -5.0, 5.0).unwrap(),
            seeds,
            log: Mutex::new(Vec::new()),
        }
    }
    fn logged(&self) -> Vec<Vec<f64>> {
        self.log.lock().unwrap().clone()
    }
}

impl Problem for Seeded {
    fn name(&self) -> &str {
        "seeded"
    }
    fn n_obj(&self) -> usize {
        self.n_obj
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
        self.log.lock().unwrap().push(x.to_vec());
        let f1: f64 = x.iter().map(|v| v * v).sum();
        let f2: f64 = x.iter().map(|v| (v - 2.0) * (v - 2.0)).sum();
        if self.n_obj == 1 {
            out.objectives[0] = f1 + f2;
        } else {
            out.objectives[0] = f1;
            out.objectives[1] = f2;
        }
    }
    fn seeds(&self) -> Vec<Vec<f64>> {
        self.seeds.clone()
    }
}

fn offered() -> Vec<Vec<f64>> {
    vec![
        vec![1.0, 1.0, 1.0],
        vec![9.0, -9.0, 0.5],  // outside the box: enters clamped as (5, -5, 0.5)
        vec![0.25, 0.5, 0.75], // beyond ⌊0.1 · 20⌋ = 2: never enters
    ]
}

fn n_obj_of(name: &str) -> usize {
    if lookup(name).unwrap().is_single_objective() {
        1
    } else {
        2
    }
}

fn options() -> AlgorithmOptions {
    AlgorithmOptions {
        population: N,
        ..AlgorithmOptions::default()
    }
}

#[test]
fn seeds_enter_the_initial_population_of_every_algorithm() {
    for name in names() {
        let problem = Seeded::new(n_obj_of(name), offered());
        let algorithm = by_name(name, &options()).unwrap();
        let budget = 7 * N + 3;
        let result = Executor::new(&problem, algorithm)
            .seed(5)
            .termination(Termination::MaxEvaluations(budget))
            .threads(Some(2))
            .run()
            .unwrap();
        assert_eq!(result.evaluations, budget, "{name}: exact budget");
        assert_eq!(result.seeded, 2, "{name}: ⌊0.1 · N⌋ seeds");
        let log = problem.logged();
        assert_eq!(log.len(), budget, "{name}: every evaluation counted");
        // The first batch is evaluated (in any order) before anything else is asked.
        let first = &log[..N];
        assert!(
            first.contains(&vec![1.0, 1.0, 1.0]),
            "{name}: seed 0 in the first batch"
        );
        assert!(
            first.contains(&vec![5.0, -5.0, 0.5]),
            "{name}: seed 1 clamped into the bounds"
        );
        assert!(
            !first.contains(&vec![0.25, 0.5, 0.75]),
            "{name}: a seed beyond the fraction must not enter"
        );
        assert!(log.iter().all(|x| problem.bounds().contains(x)));
    }
}

#[test]
fn seeded_runs_are_bit_identical_for_1_and_4_threads() {
    for name in names() {
        let run = |threads| {
            let problem = Seeded::new(n_obj_of(name), offered());
            Executor::new(&problem, by_name(name, &options()).unwrap())
                .seed(11)
                .termination(Termination::MaxEvaluations(5 * N))
                .threads(Some(threads))
                .run()
                .unwrap()
        };
        let (a, b) = (run(1), run(4));
        let bits = |r: &moo::RunResult| -> Vec<u64> {
            r.pareto_set
                .iter()
                .flat_map(|s| s.x.iter().chain(&s.objectives).map(|v| v.to_bits()))
                .collect()
        };
        assert_eq!(bits(&a), bits(&b), "{name}");
        assert_eq!(a.seeded, b.seeded);
    }
}

#[test]
fn fraction_bounds_the_seed_count_and_zero_turns_seeding_off() {
    let many: Vec<Vec<f64>> = (0..N).map(|i| vec![i as f64 / 10.0; 3]).collect();
    for (fraction, expected) in [(0.0, 0), (0.1, 2), (0.25, 5), (1.0, N)] {
        let problem = Seeded::new(2, many.clone());
        let result = Executor::new(&problem, by_name("nsga2", &options()).unwrap())
            .seed(3)
            .seed_fraction(fraction)
            .termination(Termination::MaxEvaluations(2 * N))
            .run()
            .unwrap();
        assert_eq!(result.seeded, expected, "fraction {fraction}");
        let log = problem.logged();
        let entered = many.iter().filter(|s| log[..N].contains(s)).count();
        assert_eq!(entered, expected, "fraction {fraction}");
    }
    // Seeding off reproduces the problem without seeds bit for bit.
    let plain = Seeded::new(2, Vec::new());
    let off = Seeded::new(2, many.clone());
    let run = |p: &Seeded, f: f64| {
        Executor::new(p, by_name("pvde-mojs", &options()).unwrap())
            .seed(9)
            .seed_fraction(f)
            .termination(Termination::MaxEvaluations(4 * N))
            .run()
            .unwrap()
    };
    let (a, b) = (run(&plain, 0.1), run(&off, 0.0));
    // Batches are evaluated in parallel, so the log's order within a batch depends on the
    // scheduling: compare the evaluated points as sorted lists.
    let sorted = |mut v: Vec<Vec<f64>>| {
        v.sort_by(|x, y| {
            x.iter()
                .zip(y)
                .map(|(p, q)| p.total_cmp(q))
                .find(|o| o.is_ne())
                .unwrap_or(std::cmp::Ordering::Equal)
        });
        v
    };
    assert_eq!(sorted(plain.logged()), sorted(off.logged()));
    assert_eq!(a.pareto_set.len(), b.pareto_set.len());
}

#[test]
fn a_budget_smaller_than_the_batch_counts_only_kept_seeds() {
    let problem = Seeded::new(2, offered());
    let result = Executor::new(&problem, by_name("nsga2", &options()).unwrap())
        .termination(Termination::MaxEvaluations(N - 1))
        .run()
        .unwrap();
    // Seeds sit in the last two slots; the budget keeps N − 1 points, so one seed is cut.
    assert_eq!(result.evaluations, N - 1);
    assert_eq!(result.seeded, 1);
}

#[test]
fn bad_seeds_and_fractions_are_typed_errors() {
    let wrong_len = Seeded::new(2, vec![vec![1.0, 2.0]]);
    let err = Executor::new(&wrong_len, by_name("nsga2", &options()).unwrap())
        .run()
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("seeds[0]") && err.contains("2 values"),
        "{err}"
    );
    let nan = Seeded::new(2, vec![vec![1.0, f64::NAN, 0.0]]);
    let err = Executor::new(&nan, by_name("nsga2", &options()).unwrap())
        .run()
        .unwrap_err()
        .to_string();
    assert!(err.contains("seeds[0][1]"), "{err}");
    let p = Seeded::new(2, offered());
    let err = Executor::new(&p, by_name("nsga2", &options()).unwrap())
        .seed_fraction(1.5)
        .run()
        .unwrap_err()
        .to_string();
    assert!(err.contains("seed_fraction"), "{err}");
}
