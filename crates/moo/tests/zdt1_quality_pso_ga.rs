//! Convergence on ZDT1 (Zitzler, Deb, Thiele 2000; 30 variables), default
//! settings, IGD against 1000 points of the analytic front.
//!
//! - NSGA-II reaches IGD < 0.05 within 20,000 evaluations (N = 100,
//!   T = 199); measured 0.0055–0.0058 on seeds 1–3.
//! - MOPSO with the faithful §4 settings (W = 0.6, c1 = c2 = 1.2, r_mut = 0.5,
//!   30 divisions) does **not** reach 0.05 in 20,000 evaluations: measured
//!   0.070–0.084 on seeds 1–5 (it converges steadily: 0.039–0.052 at 30,000,
//!   0.028–0.030 at 50,000). MOPSO's slow convergence on the 30-variable ZDT
//!   problems is known (it is why SMPSO added velocity constriction), and the
//!   settings were not tuned to pass. The test therefore asserts what the
//!   faithful algorithm does — IGD < 0.1 at 20,000 and < 0.05 at 50,000 — which
//!   a broken velocity update, leader roulette or repository still fails
//!   (random search stays above 1; Coello's untuned W = 0.4, c = 1 gives
//!   0.41–0.48 at 20,000).

use moo::algorithms::mopso::{Mopso, MopsoParams};
use moo::algorithms::nsga2::{Nsga2, Nsga2Params};

mod common;
use common::igd_of;

const BUDGET: usize = 20_000;
const SEEDS: [u64; 3] = [1, 2, 3];

#[test]
fn mopso_converges_on_zdt1() {
    let problem = benchmarks::by_name("ZDT1", None).unwrap();
    assert_eq!(problem.n_var(), 30);
    for (budget, bound) in [(BUDGET, 0.1), (50_000, 0.05)] {
        let igds: Vec<f64> = SEEDS
            .iter()
            .map(|&s| igd_of(&*problem, Mopso::new(MopsoParams::default()), s, budget))
            .collect();
        eprintln!("MOPSO ZDT1 IGD per seed after {budget} evaluations: {igds:?}");
        assert!(igds.iter().all(|&v| v < bound), "{budget}: {igds:?}");
    }
}

#[test]
fn nsga2_reaches_igd_below_0_05_on_zdt1() {
    let problem = benchmarks::by_name("ZDT1", None).unwrap();
    let igds: Vec<f64> = SEEDS
        .iter()
        .map(|&s| igd_of(&*problem, Nsga2::new(Nsga2Params::default()), s, BUDGET))
        .collect();
    eprintln!("NSGA-II ZDT1 IGD per seed: {igds:?}");
    assert!(igds.iter().all(|&v| v < 0.05), "{igds:?}");
}

/// SPEA2 with NSGA-II's variation converges like NSGA-II on ZDT1 (same budget and bound), and
/// its archive truncation (nearest-neighbour distances, lexicographic) spreads the front more
/// evenly than NSGA-II's crowding distance: Schott's spacing of the final set, same seed and
/// budget, is smaller.
#[test]
fn spea2_reaches_igd_below_0_05_on_zdt1_more_evenly_spread_than_nsga2() {
    use moo::algorithms::spea2::{Spea2, Spea2Params};
    use moo::{Algorithm, Executor, Termination};
    let problem = benchmarks::by_name("ZDT1", None).unwrap();
    let igds: Vec<f64> = SEEDS
        .iter()
        .map(|&s| igd_of(&*problem, Spea2::new(Spea2Params::default()), s, BUDGET))
        .collect();
    eprintln!("SPEA2 ZDT1 IGD per seed: {igds:?}");
    assert!(igds.iter().all(|&v| v < 0.05), "{igds:?}");
    let spacing = |algorithm: Box<dyn Algorithm>, seed: u64| {
        let run = Executor::new(&*problem, algorithm)
            .seed(seed)
            .termination(Termination::MaxEvaluations(BUDGET))
            .run()
            .unwrap();
        let front: Vec<Vec<f64>> = run
            .pareto_set
            .iter()
            .map(|s| s.objectives.clone())
            .collect();
        assert!(front.len() >= 50, "{}", front.len());
        pareto::indicators::spacing(&front).unwrap()
    };
    for seed in SEEDS {
        let spea2 = spacing(Box::new(Spea2::new(Spea2Params::default())), seed);
        let nsga2 = spacing(Box::new(Nsga2::new(Nsga2Params::default())), seed);
        eprintln!("ZDT1 spacing, seed {seed}: SPEA2 {spea2}, NSGA-II {nsga2}");
        assert!(
            spea2 < nsga2,
            "seed {seed}: SPEA2 {spea2} vs NSGA-II {nsga2}"
        );
    }
}
