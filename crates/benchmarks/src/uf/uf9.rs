//! UF9 (CES-487, problem 9), three objectives, ε = 0.1: with
//! `yj = xj − 2x2 sin(2πx1 + jπ/n)` and
//! `c = max{0, (1 + ε)(1 − 4(2x1 − 1)²)}`,
//! `f1 = 0.5(c + 2x1) x2 + 2/|J1| Σ_{J1} yj²`,
//! `f2 = 0.5(c − 2x1 + 2) x2 + 2/|J2| Σ_{J2} yj²`,
//! `f3 = 1 − x2 + 2/|J3| Σ_{J3} yj²`.
//! Pareto front: the plane `f1 + f2 + f3 = 1`, `f ≥ 0`, with
//! `f1 ≤ (1 − f3)/4` or `f1 ≥ 3(1 − f3)/4`.

use std::f64::consts::PI;

use crate::sampling::{isqrt, linspace};

const EPSILON: f64 = 0.1;

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let n = x.len() as f64;
    let (x1, x2) = (x[0], x[1]);
    let mut sums = [0.0; 3];
    let mut counts = [0u32; 3];
    for j in 3..=x.len() {
        let y = x[j - 1] - 2.0 * x2 * (2.0 * PI * x1 + j as f64 * PI / n).sin();
        let group = (j + 2) % 3;
        sums[group] += y * y;
        counts[group] += 1;
    }
    let c = ((1.0 + EPSILON) * (1.0 - 4.0 * (2.0 * x1 - 1.0) * (2.0 * x1 - 1.0))).max(0.0);
    f[0] = 0.5 * (c + 2.0 * x1) * x2 + 2.0 * sums[0] / f64::from(counts[0]);
    f[1] = 0.5 * (c - 2.0 * x1 + 2.0) * x2 + 2.0 * sums[1] / f64::from(counts[1]);
    f[2] = 1.0 - x2 + 2.0 * sums[2] / f64::from(counts[2]);
}

/// With `s = ⌊√n⌋`: x1 in `linspace(0, 1/4, ⌊s/2⌋)` then
/// `linspace(3/4, 1, s − ⌊s/2⌋)` (outer loop), x2 in `linspace(0, 1, s)`
/// (inner loop), mapped to `(x1·x2, (1 − x1)·x2, 1 − x2)`.
pub(super) fn front(n: usize) -> Vec<Vec<f64>> {
    let side = isqrt(n);
    let half = side / 2;
    let outer: Vec<f64> = linspace(0.0, 0.25, half)
        .into_iter()
        .chain(linspace(0.75, 1.0, side - half))
        .collect();
    let inner = linspace(0.0, 1.0, side);
    let mut out = Vec::with_capacity(side * side);
    for &x1 in &outer {
        for &x2 in &inner {
            out.push(vec![x1 * x2, (1.0 - x1) * x2, 1.0 - x2]);
        }
    }
    out
}
