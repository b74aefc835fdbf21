//! UF3 (CES-487, problem 3), box `[0, 1]^n`:
//! `yj = xj − x1^{0.5(1 + 3(j − 2)/(n − 2))}`,
//! `f1 = x1 + 2/|J1| (4 Σ_{J1} yj² − 2 Π_{J1} cos(20 yj π/√j) + 2)`,
//! `f2 = 1 − √x1 + 2/|J2| (4 Σ_{J2} yj² − 2 Π_{J2} cos(20 yj π/√j) + 2)`.
//! Front `f2 = 1 − √f1` (see `uf1::front`).

use std::f64::consts::PI;

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let n = x.len() as f64;
    let x1 = x[0];
    let (mut sum1, mut sum2) = (0.0, 0.0);
    let (mut prod1, mut prod2) = (1.0, 1.0);
    let (mut count1, mut count2) = (0u32, 0u32);
    for j in 2..=x.len() {
        let jf = j as f64;
        let y = x[j - 1] - x1.powf(0.5 * (1.0 + 3.0 * (jf - 2.0) / (n - 2.0)));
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
    f[0] = x1 + 2.0 * (4.0 * sum1 - 2.0 * prod1 + 2.0) / f64::from(count1);
    f[1] = 1.0 - x1.sqrt() + 2.0 * (4.0 * sum2 - 2.0 * prod2 + 2.0) / f64::from(count2);
}
