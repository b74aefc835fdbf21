//! UF2 (CES-487, problem 2): as UF1 with
//! `yj = xj − [0.3x1² cos(24πx1 + 4jπ/n) + 0.6x1]·cos(6πx1 + jπ/n)` for
//! `j ∈ J1` and `·sin(6πx1 + jπ/n)` for `j ∈ J2`;
//! `f1 = x1 + 2/|J1| Σ yj²`, `f2 = 1 − √x1 + 2/|J2| Σ yj²`.
//! Front `f2 = 1 − √f1` (see `uf1::front`).

use std::f64::consts::PI;

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let n = x.len() as f64;
    let x1 = x[0];
    let (mut sum1, mut sum2) = (0.0, 0.0);
    let (mut count1, mut count2) = (0u32, 0u32);
    for j in 2..=x.len() {
        let jf = j as f64;
        // 0.3x1(x1·cos(..) + 2) is the report's 0.3x1²cos(..) + 0.6x1.
        let amplitude = 0.3 * x1 * (x1 * (24.0 * PI * x1 + 4.0 * jf * PI / n).cos() + 2.0);
        let phase = 6.0 * PI * x1 + jf * PI / n;
        if j % 2 == 0 {
            let y = x[j - 1] - amplitude * phase.sin();
            sum2 += y * y;
            count2 += 1;
        } else {
            let y = x[j - 1] - amplitude * phase.cos();
            sum1 += y * y;
            count1 += 1;
        }
    }
    f[0] = x1 + 2.0 * sum1 / f64::from(count1);
    f[1] = 1.0 - x1.sqrt() + 2.0 * sum2 / f64::from(count2);
}
