//! Optimizer quality on SPSO's own problem (spec `uav-model.md` §5, issue #5): the bundled
//! `spso` scenario with the parity cost model, 10 seeds per method at SPSO's budget of
//! ≈ 100,500 evaluations (500 particles × 200 iterations plus the initial swarm), reporting the
//! best **SPSO cost** `5·J1 + J2 + 10·J3 + J4` among feasible solutions (SPSO's own value from
//! [`uav::PathProblem::evaluate_detailed`], so a colliding path can never count).
//!
//! Methods:
//! - `js-500x200`, `js-100x1004`: single-objective Jellyfish Search on [`uav::ScalarPathProblem`]
//!   (the finite scalar cost compared as (violation, cost)); the best is the final Pareto set's
//!   (i.e. best-so-far) member;
//! - `pvde-mojs`, `pvde-mojs-plus` (N = 100, archive 100, leader weights (5, 1, 10, 1)): the
//!   4-objective parity problem (J1, J2_fin, J3, J4); the best is the cheapest feasible member
//!   of the final archive.
//!
//! Reference: SPSO's PSO reached 4686, 4702, 4741, 5162 on four seeds (median ≈ 4722).
//!
//! Run (release; the DEM via `--dem`):
//! `cargo run --release -p uav --example spso_quality -- --dem /work/shared/data/ChrismasTerrain.tif`
//! Options: `--seeds K` (default 10), `--methods a,b,…` (default all four), `--threads T`
//! (default 2; results do not depend on it).

use moo::algorithms::jellyfish::{JellyfishParams, JellyfishSearch};
use moo::algorithms::registry::{by_name, AlgorithmOptions};
use moo::{Algorithm, Executor, Problem, RunResult, Termination};
use std::time::Instant;
use uav::scenario::{LoadOptions, Scenario};
use uav::{PathProblem, ScalarPathProblem};

/// SPSO's budget: 500 particles, 200 iterations, plus the initial swarm.
const BUDGET: usize = 100_500;

struct Args {
    dem: Option<String>,
    seeds: u64,
    methods: Vec<String>,
    threads: usize,
}

fn parse_args() -> Result<Args, String> {
    let mut a = Args {
        dem: None,
        seeds: 10,
        methods: ["js-500x200", "js-100x1004", "pvde-mojs", "pvde-mojs-plus"]
            .iter()
            .map(|s| s.to_string())
            .collect(),
        threads: 2,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = || it.next().ok_or(format!("{flag} needs a value"));
        match flag.as_str() {
            "--dem" => a.dem = Some(value()?),
            "--seeds" => a.seeds = value()?.parse().map_err(|e| format!("--seeds: {e}"))?,
            "--threads" => a.threads = value()?.parse().map_err(|e| format!("--threads: {e}"))?,
            "--methods" => a.methods = value()?.split(',').map(|s| s.to_string()).collect(),
            other => return Err(format!("unknown argument `{other}`")),
        }
    }
    Ok(a)
}

fn run<A: Algorithm>(
    problem: &dyn Problem,
    algorithm: A,
    termination: Termination,
    seed: u64,
    threads: usize,
) -> Result<RunResult, String> {
    Executor::new(problem, algorithm)
        .seed(seed)
        .termination(termination)
        .threads(Some(threads))
        .run()
        .map_err(|e| e.to_string())
}

/// The cheapest SPSO cost among the feasible members of `set` (`None` when none is feasible).
fn best_feasible_cost(problem: &PathProblem, set: &[moo::Solution]) -> Option<f64> {
    set.iter()
        .filter(|s| s.is_feasible())
        .filter_map(|s| problem.evaluate_detailed(&s.x).spso)
        .map(|t| t.cost)
        .filter(|c| c.is_finite())
        .min_by(f64::total_cmp)
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}

fn main() -> Result<(), String> {
    let args = parse_args()?;
    let mut options = LoadOptions::from_env();
    if let Some(d) = &args.dem {
        options = options.with_dem(d);
    }
    let scenario = Scenario::bundled_with("spso", &options).map_err(|e| e.to_string())?;
    let uav = &scenario.uavs[0];
    let problem = uav::scenario::report::problem_for(&scenario, uav).map_err(|e| e.to_string())?;
    let scalar = ScalarPathProblem::new(problem.clone());
    println!(
        "spso scenario, parity cost, budget {BUDGET} evaluations, seeds 1..={}, {} threads",
        args.seeds, args.threads
    );
    println!("method,seed,evaluations,iterations,best_spso_cost,feasible_in_set,set_size,wall_s");
    let mut summary = Vec::new();
    for method in &args.methods {
        let mut costs = Vec::new();
        for seed in 1..=args.seeds {
            let t0 = Instant::now();
            let (result, inner_set_problem) = match method.as_str() {
                "js-500x200" | "js-100x1004" => {
                    let (n, iters) = if method == "js-500x200" {
                        (500, 200)
                    } else {
                        (100, 1004)
                    };
                    let js = JellyfishSearch::new(JellyfishParams {
                        population_size: n,
                        ..JellyfishParams::default()
                    })
                    .map_err(|e| e.to_string())?;
                    (
                        run(
                            &scalar,
                            js,
                            Termination::MaxIterations(iters),
                            seed,
                            args.threads,
                        )?,
                        scalar.inner(),
                    )
                }
                name => {
                    let algo = by_name(
                        name,
                        &AlgorithmOptions {
                            population: 100,
                            archive_capacity: Some(100),
                            leader_weights: Some(uav::spso_parity::WEIGHTS.to_vec()),
                            ..AlgorithmOptions::default()
                        },
                    )
                    .map_err(|e| e.to_string())?;
                    (
                        run(
                            &problem,
                            algo,
                            Termination::MaxEvaluations(BUDGET),
                            seed,
                            args.threads,
                        )?,
                        &problem,
                    )
                }
            };
            let wall = t0.elapsed().as_secs_f64();
            let best = best_feasible_cost(inner_set_problem, &result.pareto_set);
            let feasible = result.pareto_set.iter().filter(|s| s.is_feasible()).count();
            println!(
                "{method},{seed},{},{},{},{feasible},{},{wall:.2}",
                result.evaluations,
                result.iterations,
                best.map_or("none".to_string(), |c| format!("{c:.2}")),
                result.pareto_set.len()
            );
            // A seed without a feasible member counts as +∞ in the median (honest: a failure).
            costs.push(best.unwrap_or(f64::INFINITY));
        }
        let values: Vec<String> = costs.iter().map(|c| format!("{c:.1}")).collect();
        let m = median(&mut costs.clone());
        summary.push((method.clone(), m, values));
    }
    println!();
    println!("method | median | all seeds 1..={}", args.seeds);
    for (method, m, values) in summary {
        println!(
            "{method} | {m:.1} | {} | median ≤ 4686: {}",
            values.join(", "),
            m <= 4686.0
        );
    }
    Ok(())
}
