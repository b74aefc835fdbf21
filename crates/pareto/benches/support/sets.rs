//! Seeded point sets shared by the criterion bench and the moocore
//! comparison example `indicator_timing` (`#[path]`-included by both).
//!
//! Randomness comes only from `moo::rng::RngStreams` (team rule): one stream
//! per set, `Purpose::Auxiliary`, `who` = a set number.

use moo::rng::{Purpose, RngStreams};
use rand::Rng;

/// Seed of every benchmark set.
pub const SEED: u64 = 2025;

/// `n` points on the positive orthant of the unit sphere in `m` objectives
/// (|N(0, 1)| components, normalised): mutually non-dominated, since a point
/// weakly dominating another would have the smaller norm.
pub fn sphere_points(n: usize, m: usize, who: u64) -> Vec<Vec<f64>> {
    let mut rng = RngStreams::new(SEED).stream(0, who, Purpose::Auxiliary);
    (0..n)
        .map(|_| {
            let g: Vec<f64> = (0..m)
                .map(|_| {
                    // Box–Muller; 1 − U keeps the logarithm finite
                    let u: f64 = 1.0 - rng.random::<f64>();
                    let v: f64 = rng.random::<f64>();
                    ((-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()).abs()
                })
                .collect();
            let norm = g.iter().map(|x| x * x).sum::<f64>().sqrt();
            g.iter().map(|x| x / norm).collect()
        })
        .collect()
}

/// The hypervolume sets: 200 sphere points in 3, 4 and 5 objectives, with
/// reference point 1.1 in every objective.
pub fn hv_sets() -> Vec<(String, Vec<Vec<f64>>, Vec<f64>)> {
    [3usize, 4, 5]
        .iter()
        .map(|&m| {
            (
                format!("hv_m{m}"),
                sphere_points(200, m, m as u64),
                vec![1.1; m],
            )
        })
        .collect()
}

/// The IGD sets: a 10,000-point reference set on the 3-objective sphere and
/// a 100-point front on the sphere of radius 1.05.
pub fn igd_sets() -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let reference = sphere_points(10_000, 3, 100);
    let front = sphere_points(100, 3, 101)
        .into_iter()
        .map(|p| p.iter().map(|x| 1.05 * x).collect())
        .collect();
    (front, reference)
}
