//! UF1 (CES-487, problem 1):
//! `f1 = x1 + 2/|J1| Σ_{J1} (xj − sin(6πx1 + jπ/n))²`,
//! `f2 = 1 − √x1 + 2/|J2| Σ_{J2} (xj − sin(6πx1 + jπ/n))²`.
//! Pareto front `f2 = 1 − √f1`, shared by UF1–UF3.

use std::f64::consts::PI;

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let n = x.len() as f64;
    let (mut sum1, mut sum2) = (0.0, 0.0);
    let (mut count1, mut count2) = (0u32, 0u32);
    for j in 2..=x.len() {
        let y = x[j - 1] - (6.0 * PI * x[0] + j as f64 * PI / n).sin();
        if j % 2 == 0 {
            sum2 += y * y;
            count2 += 1;
        } else {
            sum1 += y * y;
            count1 += 1;
        }
    }
    f[0] = x[0] + 2.0 * sum1 / f64::from(count1);
    f[1] = 1.0 - x[0].sqrt() + 2.0 * sum2 / f64::from(count2);
}

/// `f2 = 1 − √f1` (UF1, UF2 and UF3).
pub(super) fn front(n: usize) -> Vec<Vec<f64>> {
    super::curve_front(n, |f1| 1.0 - f1.sqrt())
}
