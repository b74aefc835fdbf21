//! DTLZ2: `g = Σ (x_i − 1/2)²` over the distance variables and the
//! spherical shape `f_m = (1 + g) Π cos(πx_i/2) · sin(πx_{M−1−m}/2)`.
//! Front: the unit-sphere orthant `Σ f² = 1`, `f ≥ 0` (shared by DTLZ3
//! and DTLZ4).

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let (position, distance) = x.split_at(f.len() - 1);
    super::spherical(position, |p| p, super::sphere_g(distance), f);
}

/// The lattice projected radially onto the unit sphere.
pub(super) fn front(lattice: Vec<Vec<f64>>) -> Vec<Vec<f64>> {
    lattice
        .into_iter()
        .map(|w| {
            let norm = w.iter().map(|v| v * v).sum::<f64>().sqrt();
            w.into_iter().map(|v| v / norm).collect()
        })
        .collect()
}
