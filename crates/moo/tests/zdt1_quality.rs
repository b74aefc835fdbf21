//! Convergence of the jellyfish family on ZDT1 (Zitzler, Deb, Thiele 2000;
//! 30 variables), default settings, IGD against 1000 points of the analytic
//! front (`pareto::indicators::igd`).
//!
//! The target of the issue was IGD < 0.05 within 20,000 evaluations for each
//! multi-objective algorithm. Measured (N = 100; seeds 1–3, seeds 1–5 at
//! 50,000 evaluations):
//!
//! | algorithm | 5,100 evals | 20,000 evals | 50,000 evals |
//! |---|---|---|---|
//! | MOJS (Chou & Truong) | 0.52–1.29 | 0.092–0.140 | 0.0041–0.0115 |
//! | MOJS tuned (§2.1) | 0.84–1.16 | 0.012–0.157 | 0.0042–0.0045 |
//! | PVDE-MOJS (normative, periodic wrap) | 1.49–1.73 | 0.91–1.42 | 0.53–1.09 |
//! | PVDE-MOJS with `BoundaryMode::Clamp` | 0.075–0.153 | 0.063–0.149 | 0.010–0.160 |
//! | PVDE-MOJS, Clamp + `SelectionCrowding::DominatedZero` | 0.0067–0.052 | 0.0038–0.0052 | — |
//! | random search | 1.69–1.94 | 1.52–1.69 | — |
//!
//! So neither reaches 0.05 at 20,000 evaluations: MOJS gets there by 50,000;
//! PVDE-MOJS as `algorithms.md` §3.3 specifies it does not converge on ZDT1
//! at these budgets. Two causes, both properties of the specified algorithm
//! rather than of the code (each was checked by switching it off):
//!
//! 1. ZDT1's optimum `x_2..30 = 0` lies on the lower bound; the periodic wrap
//!    (§3.3, "same rule as all jellyfish") sends every DE overshoot below 0
//!    to the top of the box. With clamping, IGD drops 6–22× (table).
//! 2. The archive-referenced crowding `H` of §3.4.3 is ∞ for any point
//!    outside the archive's objective range, dominated points included:
//!    instrumenting seed 1 (every 20th iteration of 199) showed 32–87 % of
//!    the targets with `H = ∞`, which only a dominating trial can replace,
//!    and 53–81 % of all trials mutually non-dominated with their target and
//!    rejected. The population drifts to
//!    the archive's extremes and stalls.
//!
//! Giving archive-dominated points `H = 0` (`SelectionCrowding::DominatedZero`,
//! an ablation outside the spec) removes the second cause; together with
//! clamping, PVDE-MOJS then meets the target (and on UF1/UF2 at
//! 20,000 evaluations it improves IGD from 0.80–0.84 / 0.31–0.40 to
//! 0.10–0.11 / 0.12–0.15; with the periodic wrap kept, to 0.48–0.54 /
//! 0.10–0.14).
//!
//! The tests below assert what the implementations do, which a broken move,
//! DE operator, selection or archive still fails; the numbers are reported
//! to the spec owner.

use moo::algorithms::mojs::{Mojs, MojsParams};
use moo::algorithms::pvde_mojs::{BoundaryMode, PvdeMojs, PvdeMojsParams, SelectionCrowding};
use moo::algorithms::random_search::RandomSearch;

mod common;
use common::igd_of;

const BUDGET: usize = 20_000;
const SEEDS: [u64; 3] = [1, 2, 3];

#[test]
fn mojs_untuned_and_tuned_converge_on_zdt1() {
    let problem = benchmarks::by_name("ZDT1", None).unwrap();
    assert_eq!(problem.n_var(), 30);
    for params in [MojsParams::untuned(), MojsParams::tuned()] {
        for (budget, bound) in [(BUDGET, 0.2), (50_000, 0.02)] {
            let igds: Vec<f64> = SEEDS
                .iter()
                .map(|&s| igd_of(&*problem, Mojs::new(params.clone()).unwrap(), s, budget))
                .collect();
            eprintln!("MOJS {params:?} ZDT1 IGD after {budget}: {igds:?}");
            assert!(igds.iter().all(|&v| v < bound), "{budget}: {igds:?}");
        }
    }
}

#[test]
fn pvde_mojs_on_zdt1_beats_random_search_and_converges_with_clamping() {
    let problem = benchmarks::by_name("ZDT1", None).unwrap();
    for &seed in &SEEDS {
        let random = igd_of(&*problem, RandomSearch::new(100), seed, BUDGET);
        let periodic = igd_of(
            &*problem,
            PvdeMojs::new(PvdeMojsParams::default()).unwrap(),
            seed,
            BUDGET,
        );
        let clamped = igd_of(
            &*problem,
            PvdeMojs::new(PvdeMojsParams {
                boundary: BoundaryMode::Clamp,
                ..Default::default()
            })
            .unwrap(),
            seed,
            BUDGET,
        );
        eprintln!(
            "ZDT1 seed {seed} after {BUDGET}: random {random:.4}, PVDE-MOJS {periodic:.4}, \
             PVDE-MOJS clamp {clamped:.4}"
        );
        assert!(
            periodic < 0.95 * random,
            "seed {seed}: {periodic} vs random {random}"
        );
        assert!(clamped < 0.2, "seed {seed}: {clamped}");
        assert!(
            clamped < 0.25 * periodic,
            "seed {seed}: {clamped} vs {periodic}"
        );
    }
}

#[test]
fn pvde_mojs_with_clamp_and_dominated_zero_crowding_reaches_igd_0_05_on_zdt1() {
    let problem = benchmarks::by_name("ZDT1", None).unwrap();
    let igds: Vec<f64> = SEEDS
        .iter()
        .map(|&s| {
            let params = PvdeMojsParams {
                boundary: BoundaryMode::Clamp,
                selection_crowding: SelectionCrowding::DominatedZero,
                ..Default::default()
            };
            igd_of(&*problem, PvdeMojs::new(params).unwrap(), s, BUDGET)
        })
        .collect();
    eprintln!("PVDE-MOJS clamp + DominatedZero ZDT1 IGD after {BUDGET}: {igds:?}");
    assert!(igds.iter().all(|&v| v < 0.05), "{igds:?}");
}
