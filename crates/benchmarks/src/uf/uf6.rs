//! UF6 (CES-487, problem 6), N = 2, ε = 0.1:
//! `yj = xj − sin(6πx1 + jπ/n)`,
//! `f1 = x1 + max{0, 2(1/(2N) + ε) sin(2Nπx1)} + 2/|J1| (4 Σ yj² − 2 Π cos(20 yj π/√j) + 2)`,
//! `f2 = 1 − x1 + max{0, …} + 2/|J2| (4 Σ yj² − 2 Π cos(20 yj π/√j) + 2)`.
//! Pareto front `f2 = 1 − f1` for `f1 ∈ {0} ∪ [1/4, 1/2] ∪ [3/4, 1]`.

use std::f64::consts::PI;

use crate::sampling::linspace;

const N: f64 = 2.0;
const EPSILON: f64 = 0.1;

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let n = x.len() as f64;
    let x1 = x[0];
    let (mut sum1, mut sum2) = (0.0, 0.0);
    let (mut prod1, mut prod2) = (1.0, 1.0);
    let (mut count1, mut count2) = (0u32, 0u32);
    for j in 2..=x.len() {
        let jf = j as f64;
        let y = x[j - 1] - (6.0 * PI * x1 + jf * PI / n).sin();
        let p = (20.0 * y * PI / jf.sqrt()).cos();
        if j % 2 == 0 {
            sum2 += y * y;
            prod2 *= p;
            count2 += 1;
        } else {
            sum1 += y * y;
            prod1 *= p;
            count1 += 1;
        }
    }
    let bump = (2.0 * (0.5 / N + EPSILON) * (2.0 * N * PI * x1).sin()).max(0.0);
    f[0] = x1 + bump + 2.0 * (4.0 * sum1 - 2.0 * prod1 + 2.0) / f64::from(count1);
    f[1] = 1.0 - x1 + bump + 2.0 * (4.0 * sum2 - 2.0 * prod2 + 2.0) / f64::from(count2);
}

/// `⌊n/3⌋` copies of the isolated point (0, 1), then `⌊n/3⌋` points on
/// `[1/4, 1/2]` and the rest on `[3/4, 1]` (333 / 333 / 334 for n = 1000,
/// the layout of the CEC 2009 sample).
pub(super) fn front(n: usize) -> Vec<Vec<f64>> {
    let third = n / 3;
    let isolated = std::iter::repeat_n(0.0, third);
    let first = linspace(0.25, 0.5, third);
    let second = linspace(0.75, 1.0, n - 2 * third);
    isolated
        .chain(first)
        .chain(second)
        .map(|f1| vec![f1, 1.0 - f1])
        .collect()
}
