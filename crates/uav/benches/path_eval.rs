//! Evaluation speed of one path (spec `uav-model.md` §3–§5, §3a): the firepath model revision 2
//! (12 nodes, 5 threats, bilinear DEM, 2 × 2 wind grid, exact clearance) with and without the
//! max-height pyramid against the paper model (revision 1, clearance sampled along segments) on
//! the same vectors; the exact cell walk against sampling on one long segment; and the SPSO parity cost vs a
//! straightforward allocating port of `MyCost.m` written here as the baseline. A last group
//! times a fleet budget: 2 UAVs × N = 100 × 50 iterations = 10,000 evaluations, the second UAV
//! with the separation constraint against the first.
//!
//! Every group runs twice: with criterion's wall clock, and with this thread's **CPU time**
//! (`CLOCK_THREAD_CPUTIME_ID` via the `cpu-time` crate, ids ending in `_cpu`), which stays
//! meaningful when the 2-core machine is shared and the wall clock includes time spent waiting
//! for a core.
//!
//! Run: `cargo bench -p uav --bench path_eval -- --measurement-time 3 --warm-up-time 1`

use criterion::measurement::{Measurement, ValueFormatter, WallTime};
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use moo::rng::{Purpose, RngStreams};
use moo::{Evaluation, Problem};
use rand::Rng;
use std::sync::Arc;
use std::time::Duration;
use terrain::clearance::{segment_clearance_naive, Point3};
use terrain::exact_clearance::segment_min_agl_exact;
use terrain::Dem;
use uav::{
    ClearanceMethod, CostModel, PathConfig, PathProblem, PlanPoint, Threat, WindField, WindVector,
};

/// Synthetic hilly terrain of the SPSO DEM's shape (879 rows × 1045 columns).
fn terrain(cell_m: f64) -> Arc<Dem> {
    let (rows, cols) = (879usize, 1045usize);
    let mut h = Vec::with_capacity(rows * cols);
    for r in 0..rows {
        for c in 0..cols {
            let (x, y) = (c as f64, r as f64);
            let v = 180.0
                + 70.0 * (x / 97.0).sin() * (y / 121.0).cos()
                + 25.0 * (x / 31.0 + y / 43.0).sin()
                + 4.0 * (x / 3.7).sin() * (y / 4.1).sin();
            h.push(v as f32);
        }
    }
    Arc::new(Dem::new(rows, cols, cell_m, cell_m, h, None).unwrap())
}

/// The paper's Table 1 threats and run 1 UAV 1 (Table 3), in raster cells.
const THREATS_RASTER: [(f64, f64, f64); 5] = [
    (350.0, 500.0, 60.0),
    (600.0, 200.0, 70.0),
    (500.0, 350.0, 80.0),
    (350.0, 200.0, 70.0),
    (700.0, 550.0, 70.0),
];

fn firepath_config(dem: &Dem, start: (f64, f64), goal: (f64, f64)) -> PathConfig {
    let cell = dem.cell_width_m();
    let threats = THREATS_RASTER
        .iter()
        .map(|&(c, r, rad)| {
            let p = PlanPoint::from_raster(c, r, 0.0, dem);
            Threat {
                x: p.x,
                y: p.y,
                radius_m: rad * cell,
                height_m: None,
            }
        })
        .collect();
    let w = |e: f64, n: f64| WindVector {
        east_mps: e,
        north_mps: n,
    };
    PathConfig {
        name: "bench".into(),
        n_nodes: 12,
        threats,
        wind: WindField {
            rows: 2,
            cols: 2,
            vectors: vec![w(3.0, -1.0), w(4.0, 0.5), w(2.0, 2.0), w(-1.0, 3.0)],
        },
        ..PathConfig::new(
            PlanPoint::from_raster(start.0, start.1, 150.0, dem),
            PlanPoint::from_raster(goal.0, goal.1, 150.0, dem),
        )
    }
}

fn spso_config() -> PathConfig {
    let t = |x: f64, y: f64, r: f64| Threat {
        x,
        y,
        radius_m: r,
        height_m: None,
    };
    PathConfig {
        name: "spso".into(),
        cost_model: CostModel::SpsoParity,
        n_nodes: 10,
        threats: vec![
            t(400.0, 500.0, 80.0),
            t(600.0, 200.0, 70.0),
            t(500.0, 350.0, 80.0),
            t(350.0, 200.0, 70.0),
            t(700.0, 550.0, 70.0),
            t(650.0, 750.0, 80.0),
        ],
        ..PathConfig::new(
            PlanPoint::new(200.0, 100.0, 150.0),
            PlanPoint::new(800.0, 800.0, 150.0),
        )
    }
}

/// `count` decision vectors uniform in the problem's bounds.
fn vectors<P: Problem>(p: &P, count: usize, seed: u64) -> Vec<Vec<f64>> {
    let streams = RngStreams::new(seed);
    let b = p.bounds();
    (0..count)
        .map(|i| {
            let mut rng = streams.stream(0, i as u64, Purpose::Init);
            (0..p.n_var())
                .map(|d| b.lower()[d] + rng.random::<f64>() * b.width(d))
                .collect()
        })
        .collect()
}

/// Baseline: a straightforward, allocating port of SPSO's decode + `MyCost.m` (the way the
/// MATLAB reads), returning the finite scalar cost 5·J1 + J2_fin + 10·J3 + J4.
fn naive_parity(cfg: &PathConfig, dem: &Dem, x: &[f64]) -> f64 {
    let n = cfg.n_nodes;
    let (cols, rows) = (dem.cols() as f64, dem.rows() as f64);
    let mut xs = vec![cfg.start.x];
    let mut ys = vec![cfg.start.y];
    let mut zs = vec![cfg.start.agl_m];
    for j in 0..n {
        let (r, psi, phi) = (x[3 * j], x[3 * j + 1], x[3 * j + 2]);
        let px = (xs[j] + r * psi.cos() * phi.sin()).max(1.0).min(cols);
        let py = (ys[j] + r * psi.cos() * phi.cos()).max(1.0).min(rows);
        let pz = (zs[j] + r * psi.sin())
            .max(cfg.band.h_min_m)
            .min(cfg.band.h_max_m);
        xs.push(px);
        ys.push(py);
        zs.push(pz);
    }
    xs.push(cfg.goal.x);
    ys.push(cfg.goal.y);
    zs.push(cfg.goal.agl_m);
    let h = |x: f64, y: f64| {
        dem.heights()[(y.round() as usize - 1) * dem.cols() + x.round() as usize - 1]
    };
    let za: Vec<f64> = (0..xs.len())
        .map(|i| f64::from(zs[i] as f32 + h(xs[i], ys[i])))
        .collect();
    let big_n = xs.len();
    let mut j1 = 0.0;
    for i in 0..big_n - 1 {
        let d = [xs[i + 1] - xs[i], ys[i + 1] - ys[i], za[i + 1] - za[i]];
        j1 += d.iter().map(|v| v * v).sum::<f64>().sqrt();
    }
    let mut j2 = 0.0;
    for t in &cfg.threats {
        for i in 0..big_n - 1 {
            let d =
                uav::threat::point_segment_distance(t.x, t.y, xs[i], ys[i], xs[i + 1], ys[i + 1]);
            if d > t.radius_m + 11.0 {
            } else if d < t.radius_m + 1.0 {
                j2 += 10.0;
            } else {
                j2 += t.radius_m + 11.0 - d;
            }
        }
    }
    let mid = cfg.band.mid_m();
    let j3: f64 = zs[1..=n].iter().map(|z| (z - mid).abs()).sum();
    let mut j4 = 0.0;
    let deg = 180.0 / std::f64::consts::PI;
    for i in 0..n {
        let mut s1 = vec![0.0; 2];
        for j in (0..=i).rev() {
            s1 = vec![xs[j + 1] - xs[j], ys[j + 1] - ys[j]];
            if s1.iter().any(|v| *v != 0.0) {
                break;
            }
        }
        let mut s2 = vec![0.0; 2];
        for j in i..big_n - 2 {
            s2 = vec![xs[j + 2] - xs[j + 1], ys[j + 2] - ys[j + 1]];
            if s2.iter().any(|v| *v != 0.0) {
                break;
            }
        }
        let c1 = deg * (za[i + 1] - za[i]).atan2(s1[0].hypot(s1[1]));
        let c2 = deg * (za[i + 2] - za[i + 1]).atan2(s2[0].hypot(s2[1]));
        let turn = deg
            * (s1[0] * s2[1] - s1[1] * s2[0])
                .abs()
                .atan2(s1[0] * s2[0] + s1[1] * s2[1]);
        if turn > 45.0 {
            j4 += turn;
        }
        if (c2 - c1).abs() > 45.0 {
            j4 += (c2 - c1).abs();
        }
    }
    5.0 * j1 + j2 + 10.0 * j3 + j4
}

/// This thread's CPU time as a criterion measurement (reported like wall time, in seconds).
struct ThreadCpuTime;

static WALL: WallTime = WallTime;

impl Measurement for ThreadCpuTime {
    type Intermediate = cpu_time::ThreadTime;
    type Value = Duration;
    fn start(&self) -> Self::Intermediate {
        cpu_time::ThreadTime::now()
    }
    fn end(&self, i: Self::Intermediate) -> Duration {
        i.elapsed()
    }
    fn add(&self, v1: &Duration, v2: &Duration) -> Duration {
        *v1 + *v2
    }
    fn zero(&self) -> Duration {
        Duration::ZERO
    }
    fn to_f64(&self, value: &Duration) -> f64 {
        value.as_nanos() as f64
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        WALL.formatter()
    }
}

fn bench_wall(c: &mut Criterion) {
    bench_paths(c, "");
}

fn bench_cpu(c: &mut Criterion<ThreadCpuTime>) {
    bench_paths(c, "_cpu");
}

fn bench_paths<M: Measurement>(c: &mut Criterion<M>, suffix: &str) {
    let dem5 = terrain(5.0);
    let fire = PathProblem::new(
        firepath_config(&dem5, (150.0, 200.0), (800.0, 800.0)),
        Arc::clone(&dem5),
    )
    .unwrap();
    let fire_naive = fire.clone().with_clearance_method(ClearanceMethod::Naive);
    // Revision 1 (the paper model) on the same problem: the baseline of the 1.5× goal.
    let paper = PathProblem::new(
        PathConfig {
            cost_model: CostModel::Paper,
            ..firepath_config(&dem5, (150.0, 200.0), (800.0, 800.0))
        },
        Arc::clone(&dem5),
    )
    .unwrap();
    let paper_naive = paper.clone().with_clearance_method(ClearanceMethod::Naive);
    let xs = vectors(&fire, 256, 7);
    // Same amounts from both clearance methods (the pyramid only skips certain-clear blocks).
    for (p, q) in [(&fire, &fire_naive), (&paper, &paper_naive)] {
        for x in &xs {
            let (mut a, mut b) = (Evaluation::for_problem(p), Evaluation::for_problem(p));
            p.evaluate(x, &mut a);
            q.evaluate(x, &mut b);
            assert_eq!(a, b, "pyramid and naive clearance disagree");
        }
    }
    let mut g = c.benchmark_group(format!("firepath_eval{suffix}"));
    let mut out = Evaluation::for_problem(&fire);
    let mut i = 0usize;
    for (name, p) in [
        ("revision2_pyramid", &fire),
        ("revision2_exact_no_pyramid", &fire_naive),
        ("paper_revision1_pyramid", &paper),
        ("paper_revision1_naive_clearance_baseline", &paper_naive),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                i = (i + 1) % xs.len();
                p.evaluate(black_box(&xs[i]), &mut out);
                black_box(out.objectives[0])
            })
        });
    }
    g.finish();

    // One long segment (about 4.5 km over the 5 m DEM): the exact cell walk against sampling
    // one cell apart (both without the pyramid).
    let e = dem5.extent_m();
    let (a, b) = (
        Point3::new(10.0, 10.0, 320.0),
        Point3::new(e.max.x_m - 10.0, e.max.y_m - 10.0, 330.0),
    );
    let mut g = c.benchmark_group(format!("long_segment_clearance{suffix}"));
    g.bench_function("exact_cell_walk", |bch| {
        bch.iter(|| segment_min_agl_exact(&dem5, black_box(a), black_box(b)).unwrap())
    });
    g.bench_function("sampled_one_cell_apart", |bch| {
        bch.iter(|| segment_clearance_naive(&dem5, black_box(a), black_box(b), 10.0).unwrap())
    });
    g.finish();

    let dem1 = terrain(1.0);
    let spso_cfg = spso_config();
    let parity = PathProblem::new(spso_cfg.clone(), Arc::clone(&dem1)).unwrap();
    let scalar = uav::ScalarPathProblem::new(parity.clone());
    let ps = vectors(&parity, 256, 11);
    for x in &ps {
        let mut e = Evaluation::for_problem(&scalar);
        scalar.evaluate(x, &mut e);
        let want = naive_parity(&spso_cfg, &dem1, x);
        assert!(
            (e.objectives[0] - want).abs() <= 1e-9 * want.abs(),
            "parity {} vs naive {want}",
            e.objectives[0]
        );
    }
    let mut g = c.benchmark_group(format!("spso_parity_eval{suffix}"));
    let mut out = Evaluation::for_problem(&scalar);
    g.bench_function("optimized", |b| {
        b.iter(|| {
            i = (i + 1) % ps.len();
            scalar.evaluate(black_box(&ps[i]), &mut out);
            black_box(out.objectives[0])
        })
    });
    g.bench_function("naive_allocating_baseline", |b| {
        b.iter(|| {
            i = (i + 1) % ps.len();
            black_box(naive_parity(&spso_cfg, &dem1, black_box(&ps[i])))
        })
    });
    g.finish();

    // Fleet budget: UAV 1 alone, UAV 2 against UAV 1's path; 5,000 evaluations each.
    let uav1 = fire.clone();
    let mut cfg2 = firepath_config(&dem5, (400.0, 100.0), (900.0, 550.0));
    cfg2.earlier_paths = vec![uav1.timed_path("uav1", &xs[0])];
    let uav2 = PathProblem::new(cfg2, Arc::clone(&dem5)).unwrap();
    let xs2 = vectors(&uav2, 256, 13);
    let mut g = c.benchmark_group(format!("fleet_budget_2x100x50{suffix}"));
    g.sample_size(10);
    let mut o1 = Evaluation::for_problem(&uav1);
    let mut o2 = Evaluation::for_problem(&uav2);
    g.bench_function("pyramid_10000_evals", |b| {
        b.iter(|| {
            for k in 0..5000 {
                uav1.evaluate(&xs[k % xs.len()], &mut o1);
            }
            for k in 0..5000 {
                uav2.evaluate(&xs2[k % xs2.len()], &mut o2);
            }
            black_box((o1.objectives[0], o2.constraints[5]))
        })
    });
    g.finish();
}

criterion_group!(wall, bench_wall);
criterion_group! {
    name = cpu;
    config = Criterion::default().with_measurement(ThreadCpuTime);
    targets = bench_cpu
}
criterion_main!(wall, cpu);
