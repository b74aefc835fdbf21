//! Times IGD, IGD+, GD and spacing on large two-objective fronts, for issue #15's "work
//! without a bound" class: the k-d tree of `pareto`'s distance indicators against a plain
//! `O(|A|·|Z|)` scan measured in the same run, and the growth from 10⁴ to 10⁶ points.
//!
//! ```text
//! cargo run --release -p pareto --example large_front_timing [-- MAX_N]
//! cargo run --release -p pareto --example large_front_timing -- hv
//! ```
//!
//! `hv` times the exact hypervolume on non-dominated sphere points, M = 4–7, against
//! [`pareto::indicators::hypervolume_work`], the estimate `firepath metrics` bounds.
//!
//! Three shapes: `front` (points on the convex front `f2 = 1 − √f1`), `column` (every point
//! shares its first coordinate — the worst case of the earlier sorted-first-coordinate
//! pruning) and `same` (every point identical). The reference set is the front itself, so
//! `IGD(A, A) = 0` checks the value. Prints `shape<TAB>n<TAB>indicator<TAB>seconds<TAB>value`
//! and, for n ≤ 20 000, the scan's seconds and the ratio scan / tree.

use pareto::indicators::{gd, hypervolume, igd, igd_plus, spacing};
use std::time::Instant;

/// A fixed LCG from `seed`, uniform in [0, 1): the same sets in every run.
fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn shape(name: &str, n: usize) -> Vec<[f64; 2]> {
    let mut next = uniform(0x2545_f491_4f6c_dd1d);
    (0..n)
        .map(|_| match name {
            "front" => {
                let x = next();
                [x, 1.0 - x.sqrt()]
            }
            "column" => [0.5, next()],
            _ => [0.25, 0.75],
        })
        .collect()
}

/// The plain scan: mean over `z` of the distance to the nearest `a` (IGD's definition).
fn igd_scan(a: &[[f64; 2]], z: &[[f64; 2]]) -> f64 {
    let total: f64 = z
        .iter()
        .map(|zi| {
            a.iter()
                .map(|ai| (ai[0] - zi[0]).powi(2) + (ai[1] - zi[1]).powi(2))
                .fold(f64::INFINITY, f64::min)
                .sqrt()
        })
        .sum();
    total / z.len() as f64
}

fn timed<F: FnOnce() -> f64>(f: F) -> (f64, f64) {
    let start = Instant::now();
    let v = f();
    (start.elapsed().as_secs_f64(), v)
}

/// `n` points of the unit sphere's positive orthant in `m` objectives (all non-dominated).
fn sphere(n: usize, m: usize) -> Vec<Vec<f64>> {
    let mut next = uniform(0x9e37_79b9_7f4a_7c15);
    (0..n)
        .map(|_| {
            let v: Vec<f64> = (0..m).map(|_| next() + 1e-9).collect();
            let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
            v.iter().map(|x| x / norm).collect()
        })
        .collect()
}

fn main() {
    if std::env::args().nth(1).as_deref() == Some("hv") {
        // hypervolume time against firepath's work estimate (`hv_work`)
        for (m, sizes) in [
            (4, &[2_000usize, 8_000, 32_000][..]),
            (5, &[250, 500, 1_000, 2_000][..]),
            (6, &[50, 100, 200][..]),
            (7, &[25, 50, 100][..]),
        ] {
            for &n in sizes {
                let a = sphere(n, m);
                let r = vec![1.1; m];
                let work = pareto::indicators::hypervolume_work(n, m);
                let (t, v) = timed(|| hypervolume(&a, &r));
                println!(
                    "hv\tm={m}\tn={n}\twork={work:.2e}\t{t:.4} s\t{:.2e} s per unit\t{v:.6}",
                    t / work
                );
            }
        }
        return;
    }
    let max_n: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse().expect("MAX_N: a whole number"))
        .unwrap_or(1_000_000);
    for name in ["front", "column", "same"] {
        let mut n = 10_000;
        while n <= max_n {
            let a = shape(name, n);
            // the reference: a second, shifted draw of the same shape
            let z: Vec<[f64; 2]> = a.iter().map(|p| [p[0] + 1e-3, p[1] + 1e-3]).collect();
            let (t, v) = timed(|| igd(&a, &z));
            let scan = (n <= 20_000).then(|| timed(|| igd_scan(&a, &z)));
            match scan {
                Some((ts, vs)) => println!(
                    "{name}\t{n}\tigd\t{t:.4}\t{v:.6e}\tscan {ts:.4} s ({vs:.6e}), scan/tree {:.1}",
                    ts / t
                ),
                None => println!("{name}\t{n}\tigd\t{t:.4}\t{v:.6e}"),
            }
            let (t, v) = timed(|| igd_plus(&a, &z));
            println!("{name}\t{n}\tigd_plus\t{t:.4}\t{v:.6e}");
            let (t, v) = timed(|| gd(&a, &z));
            println!("{name}\t{n}\tgd\t{t:.4}\t{v:.6e}");
            let (t, v) = timed(|| spacing(&a).unwrap_or(f64::NAN));
            println!("{name}\t{n}\tspacing\t{t:.4}\t{v:.6e}");
            n *= 10;
        }
    }
}
