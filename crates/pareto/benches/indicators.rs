//! Criterion benches of the indicators: exact hypervolume of 200 mutually
//! non-dominated points in 3, 4 and 5 objectives, and IGD / IGD+ of 100
//! points against a 10,000-point reference set.
//!
//! `cargo bench -p pareto --bench indicators`. The moocore comparison, with
//! ratios measured in the same run, is `benches/moocore_compare.py`.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use pareto::indicators::{hypervolume, igd, igd_plus};

#[path = "support/sets.rs"]
mod sets;

fn bench_hypervolume(c: &mut Criterion) {
    let mut group = c.benchmark_group("hypervolume_200_sphere_points");
    for (name, points, r) in sets::hv_sets() {
        group.bench_function(name, |b| {
            b.iter(|| hypervolume(black_box(&points), black_box(&r)))
        });
    }
    group.finish();
}

fn bench_igd(c: &mut Criterion) {
    let (front, reference) = sets::igd_sets();
    let mut group = c.benchmark_group("distance_100_vs_10000_m3");
    group.bench_function("igd", |b| {
        b.iter(|| igd(black_box(&front), black_box(&reference)))
    });
    group.bench_function("igd_plus", |b| {
        b.iter(|| igd_plus(black_box(&front), black_box(&reference)))
    });
    group.finish();
}

criterion_group!(benches, bench_hypervolume, bench_igd);
criterion_main!(benches);
