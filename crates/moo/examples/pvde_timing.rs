//! Wall time of single runs of the jellyfish family at the paper's budget
//! (N = 100, T = 50 → 5,100 evaluations) on 30-variable, 2-objective
//! problems (ZDT1, UF1), against two baselines measured in the same run:
//! evaluating 5,100 points alone, and random search with the same budget.
//!
//! ```text
//! cargo run --release -p moo --example pvde_timing [repetitions] [threads]
//! ```
//!
//! Prints the median of `repetitions` runs (default 21) per algorithm and
//! its ratio to both baselines. `threads` (default 1) sets the evaluation
//! pool; 1 isolates the algorithm's own cost from rayon's scheduling.

use std::time::{Duration, Instant};

use moo::algorithms::mojs::{Mojs, MojsParams};
use moo::algorithms::pvde_mojs::{DeMode, Leader, PvdeMojs, PvdeMojsParams};
use moo::algorithms::random_search::RandomSearch;
use moo::{Algorithm, Evaluation, Executor, Problem, Termination};

const BUDGET: usize = 5_100;

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v[v.len() / 2]
}

fn time_run<A: Algorithm>(
    problem: &dyn Problem,
    make: &dyn Fn() -> A,
    reps: usize,
    threads: usize,
) -> Duration {
    let runs = (0..reps)
        .map(|seed| {
            let alg = make();
            let start = Instant::now();
            let r = Executor::new(problem, alg)
                .seed(seed as u64)
                .threads(Some(threads))
                .termination(Termination::MaxEvaluations(BUDGET))
                .run()
                .expect("valid configuration");
            let elapsed = start.elapsed();
            assert_eq!(r.evaluations, BUDGET);
            std::hint::black_box(r.pareto_set.len());
            elapsed
        })
        .collect();
    median(runs)
}

fn time_evaluations(problem: &dyn Problem, reps: usize) -> Duration {
    let n = problem.n_var();
    let points: Vec<Vec<f64>> = (0..BUDGET)
        .map(|k| {
            (0..n)
                .map(|d| ((k * 31 + d * 17) % 101) as f64 / 100.0)
                .collect()
        })
        .collect();
    let runs = (0..reps)
        .map(|_| {
            let start = Instant::now();
            let mut out = Evaluation::for_problem(problem);
            let mut acc = 0.0;
            for x in &points {
                problem.evaluate(x, &mut out);
                acc += out.objectives[0];
            }
            std::hint::black_box(acc);
            start.elapsed()
        })
        .collect();
    median(runs)
}

fn main() {
    let mut args = std::env::args().skip(1);
    let reps: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(21);
    let threads: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(1);
    println!("median of {reps} runs, {BUDGET} evaluations each, {threads} evaluation thread(s)");
    for name in ["ZDT1", "UF1"] {
        let problem = benchmarks::by_name(name, None).expect("built-in benchmark");
        assert_eq!((problem.n_var(), problem.n_obj()), (30, 2));
        let eval = time_evaluations(&*problem, reps);
        let random = time_run(&*problem, &|| RandomSearch::new(100), reps, threads);
        println!(
            "{name}: evaluations alone {:>9.3} ms | random search {:>9.3} ms",
            eval.as_secs_f64() * 1e3,
            random.as_secs_f64() * 1e3
        );
        let report = |label: &str, d: Duration| {
            println!(
                "  {label:<28} {:>9.3} ms   {:>6.1}× evaluations   {:>5.2}× random search",
                d.as_secs_f64() * 1e3,
                d.as_secs_f64() / eval.as_secs_f64(),
                d.as_secs_f64() / random.as_secs_f64()
            );
        };
        let pvde = |de_mode, leader| {
            move || {
                PvdeMojs::new(PvdeMojsParams {
                    de_mode,
                    leader,
                    ..Default::default()
                })
                .expect("valid parameters")
            }
        };
        report(
            "pvde-mojs (defaults)",
            time_run(
                &*problem,
                &pvde(DeMode::ReplaceActive, Leader::WeightedSum),
                reps,
                threads,
            ),
        );
        report(
            "pvde-mojs leader=Grid",
            time_run(
                &*problem,
                &pvde(DeMode::ReplaceActive, Leader::Grid),
                reps,
                threads,
            ),
        );
        report(
            "mojs",
            time_run(
                &*problem,
                &|| Mojs::new(MojsParams::untuned()).unwrap(),
                reps,
                threads,
            ),
        );
        report(
            "mojs tuned",
            time_run(
                &*problem,
                &|| Mojs::new(MojsParams::tuned()).unwrap(),
                reps,
                threads,
            ),
        );
    }
}
