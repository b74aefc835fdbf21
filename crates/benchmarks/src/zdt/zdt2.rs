//! ZDT2: `f1 = x1`, `g` as ZDT1, `f2 = g (1 − (f1/g)²)`.
//! Front `f2 = 1 − f1²`, `f1 ∈ [0, 1]`.

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let f1 = x[0];
    let g = super::linear_g(x);
    f[0] = f1;
    f[1] = g * (1.0 - (f1 / g) * (f1 / g));
}

/// `f2 = 1 − f1²`.
pub(super) fn front(n: usize) -> Vec<Vec<f64>> {
    super::curve_front(n, 0.0, |f1| 1.0 - f1 * f1)
}
