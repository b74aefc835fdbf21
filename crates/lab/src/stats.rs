//! Descriptive statistics and the two-sided Wilcoxon rank-sum
//! (Mann–Whitney U) test used in the campaign tables.
//!
//! The test is the normal approximation with the tie correction and no
//! continuity correction — the same numbers as scipy's
//! `mannwhitneyu(x, y, alternative="two-sided", method="asymptotic",
//! use_continuity=False)`, which is what the issue asks the tables to match.

/// Mean, standard deviation (n − 1), median, min and max of a sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Summary {
    /// Sample size.
    pub n: usize,
    /// Arithmetic mean.
    pub mean: f64,
    /// Sample standard deviation (divisor n − 1; 0 for n = 1).
    pub sd: f64,
    /// Median (mean of the two middle values for even n).
    pub median: f64,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
    /// First quartile (linear interpolation between order statistics, numpy's default).
    pub q1: f64,
    /// Third quartile, likewise.
    pub q3: f64,
}

/// The `p`-quantile of sorted values, linear interpolation (numpy's default `linear`).
fn quantile_sorted(sorted: &[f64], p: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * p;
    let lo = h.floor() as usize;
    let hi = h.ceil() as usize;
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

/// Summary statistics; `None` for an empty sample.
///
/// ```
/// let s = lab::stats::summarize(&[1.0, 2.0, 3.0, 10.0]).unwrap();
/// assert_eq!(s.median, 2.5);
/// assert_eq!(s.mean, 4.0);
/// assert_eq!((s.q1, s.q3), (1.75, 4.75));
/// ```
pub fn summarize(values: &[f64]) -> Option<Summary> {
    if values.is_empty() {
        return None;
    }
    let n = values.len();
    let mean = values.iter().sum::<f64>() / n as f64;
    let sd = if n > 1 {
        (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
    } else {
        0.0
    };
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let median = if n % 2 == 1 {
        sorted[n / 2]
    } else {
        0.5 * (sorted[n / 2 - 1] + sorted[n / 2])
    };
    Some(Summary {
        n,
        mean,
        sd,
        median,
        min: sorted[0],
        max: sorted[n - 1],
        q1: quantile_sorted(&sorted, 0.25),
        q3: quantile_sorted(&sorted, 0.75),
    })
}

/// Result of a two-sided rank-sum test of `x` against `y`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RankSum {
    /// Mann–Whitney U of the first sample (`R_x − n_x(n_x + 1)/2`).
    pub u: f64,
    /// Standardised statistic (positive when `x` tends to be larger).
    pub z: f64,
    /// Two-sided p-value.
    pub p_value: f64,
}

/// Two-sided Wilcoxon rank-sum test, normal approximation with tie
/// correction, no continuity correction. `None` when a sample is empty.
///
/// ```
/// let r = lab::stats::rank_sum(&[1.0, 2.0, 3.0, 4.0, 5.0], &[6.0, 7.0, 8.0, 9.0, 10.0]).unwrap();
/// assert_eq!(r.u, 0.0);
/// assert!((r.p_value - 0.009023438818080326).abs() < 1e-12); // scipy
/// ```
pub fn rank_sum(x: &[f64], y: &[f64]) -> Option<RankSum> {
    let (n1, n2) = (x.len(), y.len());
    if n1 == 0 || n2 == 0 {
        return None;
    }
    let mut all: Vec<(f64, bool)> = x
        .iter()
        .map(|&v| (v, true))
        .chain(y.iter().map(|&v| (v, false)))
        .collect();
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    let n = all.len();
    let mut rank_x = 0.0;
    let mut tie_term = 0.0;
    let mut i = 0;
    while i < n {
        let mut j = i;
        while j + 1 < n && all[j + 1].0 == all[i].0 {
            j += 1;
        }
        let t = (j - i + 1) as f64;
        let avg_rank = (i + j) as f64 / 2.0 + 1.0;
        rank_x += avg_rank * all[i..=j].iter().filter(|e| e.1).count() as f64;
        tie_term += t * t * t - t;
        i = j + 1;
    }
    let (n1f, n2f, nf) = (n1 as f64, n2 as f64, n as f64);
    let u = rank_x - n1f * (n1f + 1.0) / 2.0;
    let mean_u = n1f * n2f / 2.0;
    let var_u = n1f * n2f / 12.0 * ((nf + 1.0) - tie_term / (nf * (nf - 1.0)));
    if var_u <= 0.0 {
        // every value tied: no evidence of a difference
        return Some(RankSum {
            u,
            z: 0.0,
            p_value: 1.0,
        });
    }
    let z = (u - mean_u) / var_u.sqrt();
    let p_value = erfc(z.abs() / std::f64::consts::SQRT_2).min(1.0);
    Some(RankSum { u, z, p_value })
}

/// Complementary error function, with relative error below 1e-15 over the
/// range the tests need (continued fraction for large x, series for small).
pub fn erfc(x: f64) -> f64 {
    if x < 0.0 {
        return 2.0 - erfc(-x);
    }
    if x < 2.0 {
        // erf by its Maclaurin series: converges fast for x < 2
        let mut sum = x;
        let mut term = x;
        let x2 = x * x;
        for k in 1..200 {
            let k = f64::from(k);
            term *= -x2 / k;
            let add = term / (2.0 * k + 1.0);
            sum += add;
            if add.abs() <= 1e-17 * sum.abs() {
                break;
            }
        }
        1.0 - sum * 2.0 / std::f64::consts::PI.sqrt()
    } else {
        // Lentz's continued fraction: erfc(x) = exp(−x²)/√π · 1/(x + 1/2/(x + 1/(x + 3/2/(x + …))))
        let tiny = 1e-300;
        let mut f = x;
        let mut c = x;
        let mut d = 0.0;
        for k in 1..500 {
            let a = k as f64 / 2.0;
            d = x + a * d;
            d = if d.abs() < tiny { tiny } else { d };
            c = x + a / c;
            c = if c.abs() < tiny { tiny } else { c };
            d = 1.0 / d;
            let delta = c * d;
            f *= delta;
            if (delta - 1.0).abs() < 1e-16 {
                break;
            }
        }
        (-x * x).exp() / (f * std::f64::consts::PI.sqrt())
    }
}

/// The +/−/≈ mark of a comparison at level `alpha`: `+` when `other` is
/// significantly better than the baseline (lower medians for a
/// lower-is-better indicator), `−` when significantly worse, `≈` otherwise.
pub fn mark(baseline: &[f64], other: &[f64], lower_is_better: bool, alpha: f64) -> char {
    let (Some(test), Some(b), Some(o)) = (
        rank_sum(other, baseline),
        summarize(baseline),
        summarize(other),
    ) else {
        return '≈';
    };
    if test.p_value >= alpha {
        return '≈';
    }
    // the direction is that of the rank statistic (ties in medians happen)
    let other_smaller = test.z < 0.0 || (test.z == 0.0 && o.median < b.median);
    if other_smaller == lower_is_better {
        '+'
    } else {
        '−'
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Values from scipy 1.17.1 `mannwhitneyu(..., method="asymptotic",
    /// use_continuity=False)` (two-sided).
    #[test]
    #[allow(clippy::approx_constant)] // scipy's sample data, not π
    fn rank_sum_matches_scipy() {
        let cases: [(&[f64], &[f64], f64, f64); 3] = [
            (
                &[0.1, 0.2, 0.2, 0.3, 0.5, 0.5, 0.7],
                &[0.2, 0.4, 0.5, 0.6, 0.6, 0.8, 0.9, 1.0],
                12.0,
                0.061943321118779794,
            ),
            (
                &[3.0, 3.0, 3.0, 1.0],
                &[3.0, 3.0, 2.0, 4.0, 5.0],
                6.0,
                0.28313087066234666,
            ),
            (
                &[
                    0.3, 0.315, 0.286, 0.255, 0.277, 0.25, 0.303, 0.367, 0.275, 0.269, 0.324,
                    0.318, 0.305, 0.253, 0.299, 0.335, 0.233, 0.277, 0.205, 0.236, 0.208, 0.288,
                    0.237, 0.314, 0.308, 0.291, 0.174, 0.273, 0.298, 0.306,
                ],
                &[
                    0.243, 0.296, 0.271, 0.28, 0.373, 0.28, 0.318, 0.364, 0.291, 0.314, 0.326,
                    0.323, 0.259, 0.324, 0.388, 0.243, 0.363, 0.326, 0.288, 0.42, 0.358, 0.26,
                    0.324, 0.349, 0.311, 0.354, 0.317, 0.353, 0.392, 0.286,
                ],
                235.5,
                0.00151480529244673,
            ),
        ];
        for (x, y, u, p) in cases {
            let r = rank_sum(x, y).unwrap();
            assert_eq!(r.u, u);
            assert!(
                (r.p_value - p).abs() <= 1e-12 * p.max(1e-3),
                "{} vs {p}",
                r.p_value
            );
        }
    }

    #[test]
    fn erfc_known_values() {
        assert!((erfc(0.0) - 1.0).abs() < 1e-16);
        assert!((erfc(1.0) - 0.157_299_207_050_285_13).abs() < 1e-15);
        assert!((erfc(3.0) - 2.209_049_699_858_544e-5).abs() < 1e-19);
        assert!((erfc(-1.0) - 1.842_700_792_949_715).abs() < 1e-15);
        assert!(erfc(30.0) >= 0.0);
    }

    #[test]
    fn marks_follow_direction() {
        let base: Vec<f64> = (0..20).map(|i| 1.0 + i as f64 * 0.01).collect();
        let better: Vec<f64> = base.iter().map(|v| v - 0.5).collect();
        assert_eq!(mark(&base, &better, true, 0.05), '+');
        assert_eq!(mark(&base, &better, false, 0.05), '−');
        assert_eq!(mark(&base, &base, true, 0.05), '≈');
        assert!(rank_sum(&[], &[1.0]).is_none());
        assert_eq!(rank_sum(&[1.0, 1.0], &[1.0]).unwrap().p_value, 1.0);
    }
}
