//! ZDT6: `f1 = 1 − exp(−4x1) sin⁶(6πx1)`,
//! `g = 1 + 9 (Σ_{i≥2} xi/(n − 1))^{1/4}`, `f2 = g (1 − (f1/g)²)`.
//! Front `f2 = 1 − f1²` for `f1 ∈ [f1_min, 1]`.

use std::f64::consts::PI;

/// The smallest value of ZDT6's `f1` over `x1 ∈ [0, 1]`.
///
/// `e^{−4x} sin⁶(6πx)` peaks where its derivative
/// `e^{−4x} sin⁵(6πx)(36π cos(6πx) − 4 sin(6πx))` vanishes, first at
/// `tan(6πx) = 9π`; later humps are damped by `e^{−4x}`, so
/// `f1_min = 1 − e^{−4x*} sin⁶(6πx*)` with `x* = atan(9π)/(6π)` ≈ 0.2807753.
pub fn zdt6_f1_min() -> f64 {
    f1((9.0 * PI).atan() / (6.0 * PI))
}

fn f1(x1: f64) -> f64 {
    1.0 - (-4.0 * x1).exp() * (6.0 * PI * x1).sin().powi(6)
}

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let first = f1(x[0]);
    let tail: f64 = x[1..].iter().sum();
    let g = 1.0 + 9.0 * (tail / (x.len() - 1) as f64).powf(0.25);
    f[0] = first;
    f[1] = g * (1.0 - (first / g) * (first / g));
}

/// `n` points of `f2 = 1 − f1²`, `f1` evenly spaced over `[f1_min, 1]`.
pub(super) fn front(n: usize) -> Vec<Vec<f64>> {
    super::curve_front(n, zdt6_f1_min(), |v| 1.0 - v * v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f1_min_is_the_minimum_over_a_fine_grid() {
        let grid_min = (0..=100_000)
            .map(|i| f1(i as f64 / 100_000.0))
            .fold(f64::INFINITY, f64::min);
        let analytic = zdt6_f1_min();
        assert!(analytic <= grid_min + 1e-15);
        assert!(grid_min - analytic < 1e-8, "{grid_min} vs {analytic}");
        // pymoo's ZDT6 front starts at 0.2807753191, a rounded value
        // (the true minimum is 0.28077531882).
        assert!((analytic - 0.280_775_319_1).abs() < 1e-9);
    }
}
