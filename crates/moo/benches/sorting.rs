//! Non-dominated sorting speed (`algorithms.md` §5.3) and archive update
//! cost (§3.4.5).
//!
//! Sorting: N ∈ {100, 1000, 10000} × M ∈ {2, 3, 5}, on uniform random points
//! and on duplicate-heavy points (each objective on a 10-level integer grid),
//! for every method (the naive O(N²)-memory sort only up to N = 1000; the
//! sweep only for M = 2). The requirement checked here: at N = 10000, M = 3,
//! `Auto` is at least 10× faster than the dominance matrix.
//!
//! Archive: one `insert_all` of 100 candidates into a full archive of 100
//! (so |A ∪ Y| = 200 is cut back to 100), iterative against one-shot.
//!
//! Run: `cargo bench -p moo --bench sorting -- --warm-up-time 0.5 --measurement-time 2`

use criterion::{criterion_group, criterion_main, BatchSize, BenchmarkId, Criterion, SamplingMode};
use moo::archive::{Archive, Truncation};
use moo::rng::{Purpose, RngStreams};
use moo::sorting::{rank_with, SortMethod};
use moo::{Evaluation, Solution};
use rand::Rng;
use std::hint::black_box;

/// `n` points with `m` objectives, uniform in [0, 1) or on a 10-level grid.
fn points(n: usize, m: usize, grid: bool, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = RngStreams::new(seed).stream(0, (n * 10 + m) as u64, Purpose::Auxiliary);
    (0..n)
        .map(|_| {
            (0..m)
                .map(|_| {
                    if grid {
                        f64::from(rng.random_range(0..10u32))
                    } else {
                        rng.random::<f64>()
                    }
                })
                .collect()
        })
        .collect()
}

fn bench_sorting(c: &mut Criterion) {
    for (dist, grid) in [("random", false), ("grid", true)] {
        for m in [2, 3, 5] {
            for n in [100, 1000, 10_000] {
                let pts = points(n, m, grid, 7);
                let mut group = c.benchmark_group(format!("sort/{dist}/M{m}"));
                if n >= 10_000 {
                    group.sample_size(10).sampling_mode(SamplingMode::Flat);
                }
                let mut methods = vec![
                    SortMethod::Auto,
                    SortMethod::DominanceMatrix,
                    SortMethod::EnsBs,
                ];
                if m == 2 {
                    methods.push(SortMethod::Sweep2d);
                }
                if n <= 1000 {
                    methods.push(SortMethod::Naive);
                }
                for method in methods {
                    group.bench_with_input(
                        BenchmarkId::new(format!("{method:?}"), n),
                        &pts,
                        |b, pts| b.iter(|| rank_with(method, black_box(pts), None)),
                    );
                }
                group.finish();
            }
        }
    }
}

fn solution(f: Vec<f64>) -> Solution {
    Solution::new(
        Vec::new(),
        Evaluation {
            objectives: f,
            constraints: Vec::new(),
        },
    )
}

/// `n` mutually non-dominated points on the unit simplex (M = 2 or 3).
fn simplex_front(n: usize, m: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = RngStreams::new(seed).stream(1, n as u64, Purpose::Auxiliary);
    (0..n)
        .map(|_| {
            let mut w: Vec<f64> = (0..m)
                .map(|_| -rng.random::<f64>().max(1e-12).ln())
                .collect();
            let s: f64 = w.iter().sum();
            w.iter_mut().for_each(|v| *v /= s);
            w
        })
        .collect()
}

fn bench_archive(c: &mut Criterion) {
    let mut group = c.benchmark_group("archive/insert_100_into_full_100");
    for m in [2, 3] {
        let old = simplex_front(100, m, 1);
        let new = simplex_front(100, m, 2);
        for mode in [Truncation::Iterative, Truncation::OneShot] {
            let mut full = Archive::new(100, mode).unwrap();
            full.insert_all(old.iter().cloned().map(solution));
            let candidates: Vec<Solution> = new.iter().cloned().map(solution).collect();
            group.bench_function(
                BenchmarkId::new(format!("{mode:?}"), format!("M{m}")),
                |b| {
                    b.iter_batched(
                        || (full.clone(), candidates.clone()),
                        |(mut a, ys)| {
                            a.insert_all(ys);
                            a
                        },
                        BatchSize::SmallInput,
                    )
                },
            );
        }
    }
    group.finish();
}

criterion_group!(benches, bench_sorting, bench_archive);
criterion_main!(benches);
