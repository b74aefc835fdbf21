//! Whole-run speed of MOPSO and NSGA-II (`algorithms.md` §4, §5): N = 100,
//! 50 iterations on ZDT1 with 30 variables (5,100 evaluations), one thread,
//! against random search with the same budget as the baseline (its cost is
//! the evaluations plus a non-dominated merge, so the ratio shows what the
//! algorithms' own machinery costs on top). Goal: a few milliseconds per run.
//!
//! Run: `cargo bench -p moo --bench pso_ga -- --warm-up-time 1 --measurement-time 3`

use criterion::{criterion_group, criterion_main, Criterion};
use moo::algorithms::mopso::{Mopso, MopsoParams};
use moo::algorithms::nsga2::{Nsga2, Nsga2Params};
use moo::algorithms::random_search::RandomSearch;
use moo::{Algorithm, Executor, Problem, Termination};
use std::hint::black_box;

fn run<A: Algorithm>(problem: &dyn Problem, algorithm: A) -> usize {
    Executor::new(problem, algorithm)
        .seed(1)
        .threads(Some(1))
        .termination(Termination::MaxIterations(50))
        .run()
        .unwrap()
        .pareto_set
        .len()
}

fn whole_runs(c: &mut Criterion) {
    let problem = benchmarks::by_name("ZDT1", None).unwrap();
    let problem: &dyn Problem = &*problem;
    let mut group = c.benchmark_group("zdt1_n100_t50");
    group.bench_function("random_search", |b| {
        b.iter(|| black_box(run(problem, RandomSearch::new(100))))
    });
    group.bench_function("mopso", |b| {
        b.iter(|| black_box(run(problem, Mopso::new(MopsoParams::default()))))
    });
    group.bench_function("nsga2", |b| {
        b.iter(|| black_box(run(problem, Nsga2::new(Nsga2Params::default()))))
    });
    group.finish();
}

criterion_group!(benches, whole_runs);
criterion_main!(benches);
