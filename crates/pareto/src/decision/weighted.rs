//! Weighted-sum choice (paper §2.4/§4.3; `algorithms.md` §6.7):
//! `argmin_i Σ_k b_k F̂_ik` on the front normalised by its own ideal and
//! nadir. Exact ties go to the smaller raw first objective, then to the lower
//! index. Time `O(n · M)`.

use crate::decision::normalize::normalize_front;
use crate::decision::{check_points, check_weights, pick_best};
use crate::error::DecisionError;

/// Index of the point with the smallest weighted normalised sum; `None` for
/// an empty set or input [`try_weighted_sum`] rejects.
///
/// ```
/// let f = [[0.0, 10.0], [4.0, 4.0], [10.0, 0.0]];
/// // normalised: (0, 1), (0.4, 0.4), (1, 0); sums with b = (0.5, 0.5): 0.5, 0.4, 0.5
/// assert_eq!(pareto::decision::weighted_sum(&f, &[0.5, 0.5]), Some(1));
/// // equal weights on a linear front: all tie, the smallest f1 wins
/// assert_eq!(pareto::decision::weighted_sum(&[[1.0, 0.0], [0.0, 1.0]], &[1.0, 1.0]), Some(1));
/// ```
pub fn weighted_sum<P: AsRef<[f64]>>(points: &[P], weights: &[f64]) -> Option<usize> {
    try_weighted_sum(points, weights).ok().flatten()
}

/// Checked weighted sum: errors on unequal or empty rows, non-finite values,
/// a weight count other than M, or a negative / non-finite weight.
pub fn try_weighted_sum<P: AsRef<[f64]>>(
    points: &[P],
    weights: &[f64],
) -> Result<Option<usize>, DecisionError> {
    const RULE: &str = "weighted sum";
    let Some(m) = check_points(RULE, points)? else {
        return Ok(None);
    };
    check_weights(RULE, weights, m)?;
    let scores: Vec<f64> = normalize_front(points)
        .iter()
        .map(|f| f.iter().zip(weights).map(|(f, b)| b * f).sum())
        .collect();
    Ok(pick_best(&scores, points, |a, b| a < b))
}
