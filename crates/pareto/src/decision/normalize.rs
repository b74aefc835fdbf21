//! Normalisation of a front by its own ideal and nadir points
//! (`algorithms.md` §6.7): `F̂_ik = (f_ik − z*_k) / (z^nad_k − z*_k)`, and
//! `F̂_ik = 0` where the range is zero (every value of such a column is its minimum; the rule
//! is [`crate::indicators::Normalization`]'s), so every value lies in `[0, 1]`.
//! Time and memory `O(n · M)`.

use crate::error::DecisionError;

/// The ideal point (column minima) and nadir point (column maxima) of a
/// non-empty set of equal-length rows; empty vectors for an empty set.
///
/// ```
/// let (ideal, nadir) = pareto::decision::ideal_nadir(&[[1.0, 5.0], [3.0, 2.0]]);
/// assert_eq!((ideal, nadir), (vec![1.0, 2.0], vec![3.0, 5.0]));
/// ```
pub fn ideal_nadir<P: AsRef<[f64]>>(points: &[P]) -> (Vec<f64>, Vec<f64>) {
    let Some(first) = points.first() else {
        return (Vec::new(), Vec::new());
    };
    let mut ideal = first.as_ref().to_vec();
    let mut nadir = ideal.clone();
    for p in &points[1..] {
        for (k, &v) in p.as_ref().iter().enumerate().take(ideal.len()) {
            ideal[k] = ideal[k].min(v);
            nadir[k] = nadir[k].max(v);
        }
    }
    (ideal, nadir)
}

/// Each objective rescaled to `[0, 1]` by the set's own ideal and nadir
/// (zero range → 0). Rows are expected to be finite and of equal length, as
/// [`try_normalize_front`] checks; objectives beyond the first row's length
/// are dropped.
///
/// ```
/// let f = pareto::decision::normalize_front(&[[1.0, 7.0], [3.0, 7.0], [2.0, 7.0]]);
/// assert_eq!(f, vec![vec![0.0, 0.0], vec![1.0, 0.0], vec![0.5, 0.0]]);
/// ```
pub fn normalize_front<P: AsRef<[f64]>>(points: &[P]) -> Vec<Vec<f64>> {
    // The workspace's one rule (`indicators::Normalization`): a zero range is taken as 1,
    // which gives 0 here since every value of a degenerate column equals its minimum.
    crate::indicators::Normalization::of(points).map_or_else(Vec::new, |n| n.apply_all(points))
}

/// [`normalize_front`] after checking that rows are non-empty, finite and of
/// equal length.
pub fn try_normalize_front<P: AsRef<[f64]>>(points: &[P]) -> Result<Vec<Vec<f64>>, DecisionError> {
    super::check_points("normalize", points)?;
    Ok(normalize_front(points))
}
