//! Wall time of one whole run at a campaign budget, repeated in-process —
//! the Rust side of `benches/compare_pygmo/run.sh` (issue #4, speed goal:
//! a PVDE-MOJS run at the paper's budget on UF1 in at most half of
//! pygmo's NSGA-II time).
//!
//! ```text
//! cargo run --release -p lab --example paper_run_time -- [PROBLEM] [ALGORITHM] [REPETITIONS] [BUDGET]
//! # defaults: UF1 pvde-mojs 50 paper
//! ```
//!
//! What is timed, per repetition: building the algorithm from the registry
//! and `Executor::run` on one thread — initial population, every iteration
//! and the archive, exactly as a campaign run does (`lab::Campaign::run_one`)
//! — excluding process start-up, the problem lookup and the indicators.
//! Each repetition uses a different seed (the lab's run seeds). Prints the
//! median, minimum and maximum wall time in milliseconds and the
//! evaluations of one run.

use std::time::Instant;

use lab::campaign::run_seed;
use lab::Budget;
use moo::algorithms::registry::{by_name, AlgorithmOptions};
use moo::{Executor, Problem};

fn main() {
    if let Err(e) = real_main() {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}

fn real_main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let problem_name = args.first().map_or("UF1", String::as_str);
    let algorithm = args.get(1).map_or("pvde-mojs", String::as_str);
    let repetitions: usize = match args.get(2) {
        None => 50,
        Some(t) => t
            .parse()
            .ok()
            .filter(|&n| n > 0)
            .ok_or_else(|| format!("REPETITIONS = {t}: expected a positive integer"))?,
    };
    let budget = match args.get(3) {
        None => Budget::Paper,
        Some(t) => Budget::parse(t).ok_or_else(|| {
            format!("BUDGET = {t}: expected paper, cec2009 or an evaluation count")
        })?,
    };
    let termination = budget
        .termination()
        .ok_or_else(|| "BUDGET = scenario: applies to UAV problems only".to_string())?;
    let problem = benchmarks::lookup(problem_name, None).map_err(|e| e.to_string())?;
    let options = AlgorithmOptions {
        population: budget.population(),
        archive_capacity: Some(budget.archive_capacity(problem.n_obj())),
        ..AlgorithmOptions::default()
    };
    let mut times_ms = Vec::with_capacity(repetitions);
    let mut evaluations = 0;
    for rep in 0..repetitions {
        let seed = run_seed(1, problem_name, rep);
        let start = Instant::now();
        let algo = by_name(algorithm, &options).map_err(|e| e.to_string())?;
        let result = Executor::new(&problem, algo)
            .seed(seed)
            .threads(Some(1))
            .termination(termination.clone())
            .run()
            .map_err(|e| e.to_string())?;
        times_ms.push(start.elapsed().as_secs_f64() * 1e3);
        evaluations = result.evaluations;
        std::hint::black_box(&result.pareto_set);
    }
    times_ms.sort_by(f64::total_cmp);
    let n = times_ms.len();
    let median = if n % 2 == 1 {
        times_ms[n / 2]
    } else {
        0.5 * (times_ms[n / 2 - 1] + times_ms[n / 2])
    };
    println!(
        "{algorithm} on {problem_name}, budget {}: {evaluations} evaluations; {n} runs: \
         median {median:.3} ms, min {:.3} ms, max {:.3} ms",
        budget.label(),
        times_ms[0],
        times_ms[n - 1]
    );
    println!("median_ms={median:.6}");
    Ok(())
}
