//! Segment clearance: naive sampling vs the max-height pyramid (`uav-model.md` §4), on the
//! SPSO DEM `shared/data/ChrismasTerrain.tif` (1045 × 879, 5 m) — or on synthetic terrain of the
//! same size when the shared file is missing.
//!
//! Workload: 64 paths of 13 segments from SPSO's start (col 200, row 100) to its goal
//! (800, 800), waypoints jittered sideways by up to ±600 m, each waypoint 100 m above the
//! ground (and a second workload at 25 m, where some segments cut into the 10 m clearance),
//! required clearance 10 m. Throughput is reported per segment.
//!
//! Run: `cargo bench -p terrain --bench clearance`

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use terrain::clearance::{segment_clearance_naive, MaxPyramid, Point3};
use terrain::synthetic::{generate, SyntheticParams};
use terrain::{Dem, LocalPoint, RasterCell};

fn dem() -> (Dem, &'static str) {
    match testkit::shared_file("data/ChrismasTerrain.tif") {
        Some(p) => (Dem::open(p).expect("shared DEM"), "christmas"),
        None => {
            let p = SyntheticParams {
                rows: 879,
                cols: 1045,
                ..SyntheticParams::default()
            };
            (generate(&p).expect("synthetic"), "synthetic")
        }
    }
}

fn paths(dem: &Dem, agl_m: f64) -> Vec<(Point3, Point3)> {
    let mut rng = ChaCha8Rng::seed_from_u64(2025);
    let start = dem.cell_centre(RasterCell::from_one_based(100, 200).unwrap());
    let goal = dem.cell_centre(RasterCell::from_one_based(800, 800).unwrap());
    let (dx, dy) = (goal.x_m - start.x_m, goal.y_m - start.y_m);
    let len = dx.hypot(dy);
    let (nx, ny) = (-dy / len, dx / len);
    let ext = dem.extent_m();
    let mut segs = Vec::new();
    for _ in 0..64 {
        let mut pts = Vec::new();
        for k in 0..=13 {
            let t = f64::from(k) / 13.0;
            let off = if k == 0 || k == 13 {
                0.0
            } else {
                rng.random_range(-600.0..600.0)
            };
            let p = LocalPoint::new(
                (start.x_m + dx * t + nx * off).clamp(0.0, ext.max.x_m),
                (start.y_m + dy * t + ny * off).clamp(0.0, ext.max.y_m),
            );
            let z = dem.sample_bilinear(p).unwrap() + agl_m;
            pts.push(Point3::new(p.x_m, p.y_m, z));
        }
        segs.extend(pts.windows(2).map(|w| (w[0], w[1])));
    }
    segs
}

fn bench(c: &mut Criterion) {
    let (dem, name) = dem();
    let pyr = MaxPyramid::new(&dem);
    // 100 m AGL waypoints: typical paths. 25 m: paths hugging the terrain, with deficits.
    for agl_m in [100.0, 25.0] {
        let segs = paths(&dem, agl_m);
        // Same answers (a check, not a timing): deficit sums equal bit for bit.
        let (mut with_deficit, mut samples, mut evaluated) = (0, 0, 0);
        for &(a, b) in &segs {
            let n = segment_clearance_naive(&dem, a, b, 10.0).unwrap();
            let f = pyr.segment_clearance(&dem, a, b, 10.0).unwrap();
            assert_eq!(n.deficit_sum_m.to_bits(), f.deficit_sum_m.to_bits());
            with_deficit += usize::from(n.deficit_sum_m > 0.0);
            samples += n.samples;
            evaluated += f.evaluated;
        }
        eprintln!(
            "{name}, waypoints {agl_m} m AGL: {} segments, {} with a clearance deficit, {:.1} \
             samples per segment, pyramid evaluates {:.1} of them, {} levels",
            segs.len(),
            with_deficit,
            samples as f64 / segs.len() as f64,
            evaluated as f64 / segs.len() as f64,
            pyr.levels()
        );
        let mut g = c.benchmark_group(format!("clearance_{name}_agl{agl_m}"));
        g.throughput(Throughput::Elements(segs.len() as u64));
        g.bench_function("naive", |bch| {
            bch.iter(|| {
                let mut s = 0.0;
                for &(a, b) in &segs {
                    s += segment_clearance_naive(&dem, a, b, 10.0)
                        .unwrap()
                        .deficit_sum_m;
                }
                black_box(s)
            })
        });
        g.bench_function("pyramid", |bch| {
            bch.iter(|| {
                let mut s = 0.0;
                for &(a, b) in &segs {
                    s += pyr
                        .segment_clearance(&dem, a, b, 10.0)
                        .unwrap()
                        .deficit_sum_m;
                }
                black_box(s)
            })
        });
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
