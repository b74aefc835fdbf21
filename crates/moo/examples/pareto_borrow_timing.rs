//! What borrowing the Pareto set saves (issue 12 item 4). Before, the executor
//! took a copy of the archive from `Algorithm::pareto_set` after every
//! iteration. Now it borrows it (a `Cow`). This example times, in one run, on
//! ZDT1 (30 variables) with N = 100, archive 100:
//!
//! - `borrowed`: a plain run on the current engine;
//! - `cloned`: the same run with an observer that copies the Pareto set at
//!   every iteration, i.e. the copy the old executor made (an emulated
//!   baseline; the runs are bit-identical, only the copy differs);
//! - `eval`: evaluating the same number of points alone.
//!
//! ```text
//! cargo run --release -p moo --example pareto_borrow_timing [repetitions] [evaluations]
//! ```
//!
//! It prints the median of `repetitions` runs (default 11) of each, with the
//! ratios. Every run uses one evaluation thread, which isolates the engine's
//! own cost; the two runs of a seed alternate in order.

use std::time::{Duration, Instant};

use moo::algorithms::registry::{by_name, AlgorithmOptions};
use moo::observer::Progress;
use moo::{Evaluation, Executor, Observer, Problem, Solution, Termination};

/// Copies the Pareto set at every iteration, as the old executor did.
struct Copier(usize);

impl Observer for Copier {
    fn on_iteration(&mut self, p: &Progress<'_>) {
        let copy: Vec<Solution> = p.pareto_set.to_vec();
        self.0 += copy.len();
    }
}

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v[v.len() / 2]
}

fn main() {
    let args: Vec<usize> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("arguments: [repetitions] [evaluations]"))
        .collect();
    let reps = args.first().copied().unwrap_or(11).max(1);
    let budget = args.get(1).copied().unwrap_or(30_100);
    let problem = benchmarks::lookup("ZDT1", None).unwrap();
    let options = AlgorithmOptions::default();
    let mut borrowed = Vec::new();
    let mut cloned = Vec::new();
    let mut eval = Vec::new();
    for seed in 0..reps as u64 {
        let run = |copier: Option<&mut Copier>| {
            let mut ex = Executor::new(&problem, by_name("pvde-mojs", &options).unwrap())
                .seed(seed)
                .threads(Some(1))
                .termination(Termination::MaxEvaluations(budget));
            if let Some(c) = copier {
                ex = ex.observe(c);
            }
            let start = Instant::now();
            let r = ex.run().unwrap();
            (start.elapsed(), r)
        };
        // alternate which goes first, so neither gets the warm caches every time
        let mut copier = Copier(0);
        let ((t_borrowed, a), (t_cloned, b)) = if seed % 2 == 0 {
            let first = run(None);
            (first, run(Some(&mut copier)))
        } else {
            let first = run(Some(&mut copier));
            (run(None), first)
        };
        assert_eq!(
            a.pareto_set, b.pareto_set,
            "an observer never changes a run"
        );
        assert!(copier.0 > 0);
        borrowed.push(t_borrowed);
        cloned.push(t_cloned);
        let start = Instant::now();
        let mut out = Evaluation::for_problem(&problem);
        let mut sink = 0.0;
        for i in 0..budget {
            let x: Vec<f64> = (0..problem.n_var())
                .map(|d| ((i * 31 + d * 17) % 1000) as f64 / 1000.0)
                .collect();
            problem.evaluate(&x, &mut out);
            sink += out.objectives[0];
        }
        assert!(sink.is_finite());
        eval.push(start.elapsed());
    }
    let (b, c, e) = (median(borrowed), median(cloned), median(eval));
    println!("pvde-mojs on ZDT1, {budget} evaluations, {reps} repetitions, 1 thread (medians)");
    println!(
        "borrowed (current)       {:>10.2} ms",
        b.as_secs_f64() * 1e3
    );
    println!(
        "cloned (old copy)        {:>10.2} ms",
        c.as_secs_f64() * 1e3
    );
    println!(
        "evaluations alone        {:>10.2} ms",
        e.as_secs_f64() * 1e3
    );
    println!(
        "cloned / borrowed        {:>10.3}",
        c.as_secs_f64() / b.as_secs_f64()
    );
    println!(
        "borrowed / evaluations   {:>10.3}",
        b.as_secs_f64() / e.as_secs_f64()
    );
}
