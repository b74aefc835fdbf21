//! UF5 (CES-487, problem 5), N = 10, ε = 0.1:
//! `yj = xj − sin(6πx1 + jπ/n)`, `h(t) = 2t² − cos(4πt) + 1`,
//! `f1 = x1 + (1/(2N) + ε)|sin(2Nπx1)| + 2/|J1| Σ h(yj)`,
//! `f2 = 1 − x1 + (1/(2N) + ε)|sin(2Nπx1)| + 2/|J2| Σ h(yj)`.
//! The Pareto front is the 2N + 1 isolated points `(i/2N, 1 − i/2N)`.

use std::f64::consts::PI;

const N: f64 = 10.0;
const EPSILON: f64 = 0.1;

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let n = x.len() as f64;
    let x1 = x[0];
    let (mut sum1, mut sum2) = (0.0, 0.0);
    let (mut count1, mut count2) = (0u32, 0u32);
    for j in 2..=x.len() {
        let y = x[j - 1] - (6.0 * PI * x1 + j as f64 * PI / n).sin();
        let h = 2.0 * y * y - (4.0 * PI * y).cos() + 1.0;
        if j % 2 == 0 {
            sum2 += h;
            count2 += 1;
        } else {
            sum1 += h;
            count1 += 1;
        }
    }
    let ripple = (0.5 / N + EPSILON) * (2.0 * N * PI * x1).sin().abs();
    f[0] = x1 + ripple + 2.0 * sum1 / f64::from(count1);
    f[1] = 1.0 - x1 + ripple + 2.0 * sum2 / f64::from(count2);
}

/// The 21 points `(i/20, 1 − i/20)`, `i = 0..=20`, whatever the request.
pub(super) fn front() -> Vec<Vec<f64>> {
    let points = 2 * N as usize;
    (0..=points)
        .map(|i| {
            let f1 = i as f64 / points as f64;
            vec![f1, 1.0 - f1]
        })
        .collect()
}
