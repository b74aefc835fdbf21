//! ZDT4: `f1 = x1`, `g = 1 + 10(n − 1) + Σ_{i≥2} (xi² − 10 cos(4πxi))`,
//! `f2 = g (1 − √(f1/g))`, `xi ∈ [−5, 5]`. Front as ZDT1 (`zdt1::front`).

use std::f64::consts::PI;

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let f1 = x[0];
    let rastrigin: f64 = x[1..]
        .iter()
        .map(|&v| v * v - 10.0 * (4.0 * PI * v).cos())
        .sum();
    let g = 1.0 + 10.0 * (x.len() - 1) as f64 + rastrigin;
    f[0] = f1;
    f[1] = g * (1.0 - (f1 / g).sqrt());
}
