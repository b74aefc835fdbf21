//! UF8 (CES-487, problem 8), three objectives, `x1, x2 ∈ [0, 1]`,
//! `xj ∈ [−2, 2]`: with `yj = xj − 2x2 sin(2πx1 + jπ/n)`,
//! `f1 = cos(πx1/2) cos(πx2/2) + 2/|J1| Σ_{J1} yj²`,
//! `f2 = cos(πx1/2) sin(πx2/2) + 2/|J2| Σ_{J2} yj²`,
//! `f3 = sin(πx1/2) + 2/|J3| Σ_{J3} yj²`.
//! Pareto front: the unit-sphere octant `f1² + f2² + f3² = 1`, `f ≥ 0`
//! (shared by UF10).

use std::f64::consts::PI;

use crate::sampling::{isqrt, linspace};

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let n = x.len() as f64;
    let (x1, x2) = (x[0], x[1]);
    let mut sums = [0.0; 3];
    let mut counts = [0u32; 3];
    for j in 3..=x.len() {
        let y = x[j - 1] - 2.0 * x2 * (2.0 * PI * x1 + j as f64 * PI / n).sin();
        // j ≡ 1 (mod 3) → J1, j ≡ 2 → J2, j ≡ 0 → J3.
        let group = (j + 2) % 3;
        sums[group] += y * y;
        counts[group] += 1;
    }
    f[0] = (0.5 * PI * x1).cos() * (0.5 * PI * x2).cos() + 2.0 * sums[0] / f64::from(counts[0]);
    f[1] = (0.5 * PI * x1).cos() * (0.5 * PI * x2).sin() + 2.0 * sums[1] / f64::from(counts[1]);
    f[2] = (0.5 * PI * x1).sin() + 2.0 * sums[2] / f64::from(counts[2]);
}

/// The `s × s` grid (`s = ⌊√n⌋`) of `x1, x2 ∈ linspace(0, 1, s)`, x1 the
/// outer loop, mapped to `(cos a cos b, cos a sin b, sin a)` with
/// `a = πx1/2`, `b = πx2/2` (UF8 and UF10).
pub(super) fn front(n: usize) -> Vec<Vec<f64>> {
    let grid = linspace(0.0, 1.0, isqrt(n));
    let mut out = Vec::with_capacity(grid.len() * grid.len());
    for &t1 in &grid {
        let (cos_a, sin_a) = super::quarter_cos_sin(t1);
        for &t2 in &grid {
            let (cos_b, sin_b) = super::quarter_cos_sin(t2);
            out.push(vec![cos_a * cos_b, cos_a * sin_b, sin_a]);
        }
    }
    out
}
