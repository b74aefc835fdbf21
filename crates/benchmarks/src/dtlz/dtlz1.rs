//! DTLZ1: `f_m = ½ (1 + g) Π_{i < M−1−m} x_i · (1 − x_{M−1−m})` (no last
//! factor for m = 0), `g` the multimodal Rastrigin-like distance function.
//! Front: the simplex `Σ f = 1/2`, `f ≥ 0`.

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let n_obj = f.len();
    let (position, distance) = x.split_at(n_obj - 1);
    let g = super::rastrigin_g(distance);
    for (m, fm) in f.iter_mut().enumerate() {
        let n_prod = n_obj - 1 - m;
        let mut value = 0.5 * (1.0 + g);
        for &p in &position[..n_prod] {
            value *= p;
        }
        if m > 0 {
            value *= 1.0 - position[n_prod];
        }
        *fm = value;
    }
}

/// The lattice scaled onto `Σ f = 1/2`.
pub(super) fn front(lattice: Vec<Vec<f64>>) -> Vec<Vec<f64>> {
    lattice
        .into_iter()
        .map(|w| w.into_iter().map(|v| 0.5 * v).collect())
        .collect()
}
