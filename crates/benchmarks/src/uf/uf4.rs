//! UF4 (CES-487, problem 4), `xj ∈ [−2, 2]`:
//! `yj = xj − sin(6πx1 + jπ/n)`, `h(t) = |t| / (1 + e^{2|t|})`,
//! `f1 = x1 + 2/|J1| Σ h(yj)`, `f2 = 1 − x1² + 2/|J2| Σ h(yj)`.
//! Pareto front `f2 = 1 − f1²`.

use std::f64::consts::PI;

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let n = x.len() as f64;
    let x1 = x[0];
    let (mut sum1, mut sum2) = (0.0, 0.0);
    let (mut count1, mut count2) = (0u32, 0u32);
    for j in 2..=x.len() {
        let y = x[j - 1] - (6.0 * PI * x1 + j as f64 * PI / n).sin();
        let h = y.abs() / (1.0 + (2.0 * y.abs()).exp());
        if j % 2 == 0 {
            sum2 += h;
            count2 += 1;
        } else {
            sum1 += h;
            count1 += 1;
        }
    }
    f[0] = x1 + 2.0 * sum1 / f64::from(count1);
    f[1] = 1.0 - x1 * x1 + 2.0 * sum2 / f64::from(count2);
}

/// `f2 = 1 − f1²`.
pub(super) fn front(n: usize) -> Vec<Vec<f64>> {
    super::curve_front(n, |f1| 1.0 - f1 * f1)
}
