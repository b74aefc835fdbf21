//! TOPSIS (Hwang & Yoon 1981; with MOPSO: Tsou 2008; `algorithms.md` §6.7).
//!
//! All objectives are costs. Each column is min-max normalised by the front's
//! own ideal and nadir (`F̂ ∈ [0, 1]`, zero range → 0) — chosen over vector
//! normalisation because objectives can be 0 or negative — then weighted:
//! `v_ik = b_k F̂_ik`. With `A⁺ = column minima` (best) and `A⁻ = column
//! maxima` (worst) of `v`, `S±_i = ‖v_i − A±‖₂` and the closeness
//! `C_i = S⁻_i / (S⁺_i + S⁻_i)`; the choice is `argmax C_i` (exact ties: smaller
//! raw first objective, then lower index). When every row coincides in the
//! weighted space (`S⁺ + S⁻ = 0`) all `C_i` are taken as 0 and the tie rule
//! decides. Known to suffer rank reversal when the set changes. Time
//! `O(n · M)`.

use crate::decision::normalize::normalize_front;
use crate::decision::{check_points, check_weights, pick_best};
use crate::error::DecisionError;

/// The closeness coefficients `C_i` (one per point, in order) of a valid,
/// non-empty set.
fn closeness<P: AsRef<[f64]>>(points: &[P], weights: &[f64]) -> Vec<f64> {
    let v: Vec<Vec<f64>> = normalize_front(points)
        .into_iter()
        .map(|f| f.iter().zip(weights).map(|(f, b)| b * f).collect())
        .collect();
    let (best, worst) = super::ideal_nadir(&v);
    v.iter()
        .map(|row| {
            let s_plus = row
                .iter()
                .zip(&best)
                .map(|(x, a)| (x - a) * (x - a))
                .sum::<f64>()
                .sqrt();
            let s_minus = row
                .iter()
                .zip(&worst)
                .map(|(x, a)| (x - a) * (x - a))
                .sum::<f64>()
                .sqrt();
            let total = s_plus + s_minus;
            if total > 0.0 {
                s_minus / total
            } else {
                0.0
            }
        })
        .collect()
}

/// Index of the point closest to the ideal and farthest from the anti-ideal
/// (largest `C_i`); `None` for an empty set or input [`try_topsis`] rejects.
///
/// ```
/// // normalised: (0, 1), (0.25, 0.25), (1, 0); with b = (0.5, 0.5)
/// // C = (0.5, 0.75, 0.5): the middle point wins
/// let f = [[0.0, 8.0], [2.0, 2.0], [8.0, 0.0]];
/// assert_eq!(pareto::decision::topsis(&f, &[0.5, 0.5]), Some(1));
/// ```
pub fn topsis<P: AsRef<[f64]>>(points: &[P], weights: &[f64]) -> Option<usize> {
    try_topsis(points, weights).ok().flatten()
}

/// Checked TOPSIS: the same errors as [`super::try_weighted_sum`].
pub fn try_topsis<P: AsRef<[f64]>>(
    points: &[P],
    weights: &[f64],
) -> Result<Option<usize>, DecisionError> {
    const RULE: &str = "TOPSIS";
    let Some(m) = check_points(RULE, points)? else {
        return Ok(None);
    };
    check_weights(RULE, weights, m)?;
    let c = closeness(points, weights);
    Ok(pick_best(&c, points, |a, b| a > b))
}

/// The TOPSIS closeness coefficients themselves, for reports that show them.
///
/// ```
/// let c = pareto::decision::topsis_closeness(&[[0.0, 8.0], [2.0, 2.0], [8.0, 0.0]], &[0.5, 0.5]);
/// assert_eq!(c.unwrap(), vec![0.5, 0.75, 0.5]);
/// ```
pub fn topsis_closeness<P: AsRef<[f64]>>(
    points: &[P],
    weights: &[f64],
) -> Result<Vec<f64>, DecisionError> {
    let Some(m) = check_points("TOPSIS", points)? else {
        return Ok(Vec::new());
    };
    check_weights("TOPSIS", weights, m)?;
    Ok(closeness(points, weights))
}
