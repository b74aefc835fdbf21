//! ZDT1: `f1 = x1`, `g = 1 + 9 Σ_{i≥2} xi/(n − 1)`, `f2 = g (1 − √(f1/g))`.
//! Front `f2 = 1 − √f1`, `f1 ∈ [0, 1]` (shared by ZDT4).

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let f1 = x[0];
    let g = super::linear_g(x);
    f[0] = f1;
    f[1] = g * (1.0 - (f1 / g).sqrt());
}

/// `f2 = 1 − √f1` (ZDT1 and ZDT4).
pub(super) fn front(n: usize) -> Vec<Vec<f64>> {
    super::curve_front(n, 0.0, |f1| 1.0 - f1.sqrt())
}
