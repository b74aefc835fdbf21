//! NSGA-III (Deb & Jain 2014) end to end: convergence on DTLZ2 (M = 3) and
//! ZDT1 against random search at the same budget, the constrained version
//! on Binh–Korn, exact budgets, and bit-identical runs for 1 and 4 threads.

use moo::algorithms::nsga2::{Nsga2, Nsga2Params};
use moo::algorithms::nsga3::{associate, reference_directions, Divisions, Nsga3, Nsga3Params};
use moo::algorithms::random_search::RandomSearch;
use moo::testing::BinhKorn;
use moo::{Executor, RunResult, Termination};

mod common;
use common::igd_of;

const SEEDS: [u64; 3] = [1, 2, 3];

fn nsga3(n: usize) -> Nsga3 {
    Nsga3::new(Nsga3Params {
        population_size: n,
        ..Nsga3Params::default()
    })
}

#[test]
fn nsga3_converges_on_dtlz2_with_three_objectives() {
    // DTLZ2, M = 3, n = 12; N = 92 (91 directions, p = 12); 250 generations.
    let problem = benchmarks::by_name("DTLZ2", None).unwrap();
    assert_eq!(problem.n_obj(), 3);
    let budget = 92 * 251;
    let igds: Vec<f64> = SEEDS
        .iter()
        .map(|&s| igd_of(&*problem, nsga3(92), s, budget))
        .collect();
    let random: Vec<f64> = SEEDS
        .iter()
        .map(|&s| igd_of(&*problem, RandomSearch::new(92), s, budget))
        .collect();
    eprintln!("DTLZ2 IGD after {budget}: nsga3 {igds:?}, random search {random:?}");
    assert!(igds.iter().all(|&v| v < 0.06), "{igds:?}");
    assert!(random.iter().all(|&v| v > 0.1), "{random:?}");
    // Niching: the true front's ideal is 0 and its nadir 1, so the raw
    // objectives are already normalised; nearly every one of the 91
    // directions must hold a member. Measured: 91 of 91 on seeds 1–3, while
    // NSGA-II's crowding (same budget, same N) leaves 52–58 occupied, so a
    // selection that is not niching fails this.
    let directions = reference_directions(Divisions::Auto, 3, 92);
    assert_eq!(directions.len(), 91);
    for &seed in &SEEDS {
        let r = Executor::new(&*problem, nsga3(92))
            .seed(seed)
            .termination(Termination::MaxEvaluations(budget))
            .run()
            .unwrap();
        let mut occupied: Vec<usize> = associate(&r.population, &directions)
            .into_iter()
            .map(|(j, _)| j)
            .collect();
        occupied.sort_unstable();
        occupied.dedup();
        let nsga2 = Executor::new(
            &*problem,
            Nsga2::new(Nsga2Params {
                population_size: 92,
                ..Nsga2Params::default()
            }),
        )
        .seed(seed)
        .termination(Termination::MaxEvaluations(budget))
        .run()
        .unwrap();
        let mut occupied2: Vec<usize> = associate(&nsga2.population, &directions)
            .into_iter()
            .map(|(j, _)| j)
            .collect();
        occupied2.sort_unstable();
        occupied2.dedup();
        eprintln!(
            "seed {seed}: directions occupied nsga3 {}, nsga2 {}",
            occupied.len(),
            occupied2.len()
        );
        assert!(occupied.len() >= 88, "{}", occupied.len());
    }
}

#[test]
fn nsga3_converges_on_zdt1() {
    let problem = benchmarks::by_name("ZDT1", None).unwrap();
    let igds: Vec<f64> = SEEDS
        .iter()
        .map(|&s| igd_of(&*problem, nsga3(100), s, 20_000))
        .collect();
    let random: Vec<f64> = SEEDS
        .iter()
        .map(|&s| igd_of(&*problem, RandomSearch::new(100), s, 20_000))
        .collect();
    eprintln!("ZDT1 IGD after 20000: nsga3 {igds:?}, random search {random:?}");
    assert!(igds.iter().all(|&v| v < 0.05), "{igds:?}");
    assert!(random.iter().all(|&v| v > 0.5), "{random:?}");
}

#[test]
fn constrained_nsga3_ends_feasible_and_spread() {
    let problem = BinhKorn::new();
    let r = Executor::new(&problem, nsga3(40))
        .seed(5)
        .termination(Termination::MaxEvaluations(4_000))
        .run()
        .unwrap();
    assert_eq!(r.evaluations, 4_000);
    assert!(r.pareto_set.len() >= 20, "{}", r.pareto_set.len());
    assert!(r.pareto_set.iter().all(|s| s.is_feasible()));
    let f1: Vec<f64> = r.pareto_set.iter().map(|s| s.objectives[0]).collect();
    let (lo, hi) = f1
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    // the Binh–Korn front runs from f1 = 0 to f1 ≈ 136
    assert!(lo < 5.0 && hi > 100.0, "f1 range [{lo}, {hi}]");
}

fn bits(r: &RunResult) -> Vec<u64> {
    r.population
        .iter()
        .flat_map(|s| s.x.iter().chain(&s.objectives))
        .map(|v| v.to_bits())
        .collect()
}

#[test]
fn one_and_four_threads_give_identical_bits() {
    let problem = benchmarks::by_name("DTLZ2", None).unwrap();
    let run = |threads, seed| {
        Executor::new(&*problem, nsga3(50))
            .seed(seed)
            .threads(Some(threads))
            .termination(Termination::MaxEvaluations(2_525))
            .run()
            .unwrap()
    };
    let a = run(1, 11);
    let b = run(4, 11);
    assert_eq!(a.evaluations, 2_525);
    assert_eq!(bits(&a), bits(&b));
    assert_ne!(bits(&a), bits(&run(1, 12)));
    let c = Executor::new(&BinhKorn::new(), nsga3(30))
        .seed(3)
        .threads(Some(1))
        .termination(Termination::MaxIterations(20))
        .run()
        .unwrap();
    let d = Executor::new(&BinhKorn::new(), nsga3(30))
        .seed(3)
        .threads(Some(4))
        .termination(Termination::MaxIterations(20))
        .run()
        .unwrap();
    assert_eq!(bits(&c), bits(&d));
}

#[test]
fn population_smaller_than_the_objective_count_is_a_typed_error() {
    let problem = benchmarks::by_name("DTLZ2:5", None).unwrap();
    let e = Executor::new(&*problem, nsga3(4))
        .termination(Termination::MaxIterations(2))
        .run()
        .unwrap_err();
    assert_eq!(
        e,
        moo::MooError::PopulationTooSmall {
            algorithm: "nsga3".into(),
            needed: 5,
            got: 4
        }
    );
}

#[test]
fn two_layer_directions_spread_nsga3_over_five_objectives() {
    // The UAV problem's M = 5 with N = 100: 70 boundary + 15 inner
    // directions. DTLZ2:5's front is the unit sphere's positive orthant,
    // already normalised, so convergence is ‖f‖ → 1 and spread is the
    // number of directions with a member. Measured (seed 2): largest ‖f‖
    // 1.036, 85 of 85 directions occupied.
    let problem = benchmarks::by_name("DTLZ2:5", None).unwrap();
    let directions = reference_directions(Divisions::Auto, 5, 100);
    assert_eq!(directions.len(), 85);
    let r = Executor::new(&*problem, nsga3(100))
        .seed(2)
        .termination(Termination::MaxEvaluations(30_000))
        .run()
        .unwrap();
    assert_eq!(r.evaluations, 30_000);
    let norms: Vec<f64> = r
        .population
        .iter()
        .map(|s| s.objectives.iter().map(|v| v * v).sum::<f64>().sqrt())
        .collect();
    let worst = norms.iter().copied().fold(0.0, f64::max);
    let mut occupied: Vec<usize> = associate(&r.population, &directions)
        .into_iter()
        .map(|(j, _)| j)
        .collect();
    occupied.sort_unstable();
    occupied.dedup();
    eprintln!(
        "DTLZ2:5 after 30000: largest ‖f‖ {worst}, {} of 85 directions occupied",
        occupied.len()
    );
    assert!(worst < 1.1, "{worst}");
    assert!(occupied.len() >= 80, "{}", occupied.len());
}
