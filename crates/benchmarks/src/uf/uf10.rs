//! UF10 (CES-487, problem 10), three objectives: with
//! `yj = xj − 2x2 sin(2πx1 + jπ/n)` and `h(t) = 4t² − cos(8πt) + 1`,
//! `f1 = cos(πx1/2) cos(πx2/2) + 2/|J1| Σ_{J1} h(yj)`,
//! `f2 = cos(πx1/2) sin(πx2/2) + 2/|J2| Σ_{J2} h(yj)`,
//! `f3 = sin(πx1/2) + 2/|J3| Σ_{J3} h(yj)`.
//! Pareto front: the unit-sphere octant, sampled as UF8's (`uf8::front`).

use std::f64::consts::PI;

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let n = x.len() as f64;
    let (x1, x2) = (x[0], x[1]);
    let mut sums = [0.0; 3];
    let mut counts = [0u32; 3];
    for j in 3..=x.len() {
        let y = x[j - 1] - 2.0 * x2 * (2.0 * PI * x1 + j as f64 * PI / n).sin();
        let h = 4.0 * y * y - (8.0 * PI * y).cos() + 1.0;
        let group = (j + 2) % 3;
        sums[group] += h;
        counts[group] += 1;
    }
    f[0] = (0.5 * PI * x1).cos() * (0.5 * PI * x2).cos() + 2.0 * sums[0] / f64::from(counts[0]);
    f[1] = (0.5 * PI * x1).cos() * (0.5 * PI * x2).sin() + 2.0 * sums[1] / f64::from(counts[1]);
    f[2] = (0.5 * PI * x1).sin() + 2.0 * sums[2] / f64::from(counts[2]);
}
