//! Inverted generational distance, IGD (CEC 2009: Zhang, Zhou, Zhao,
//! Suganthan, Liu, Tiwari, Tech. Rep. CES-487; `algorithms.md` §6.1).
//!
//! `IGD(A, Z) = (1/|Z|) Σ_{z ∈ Z} min_{a ∈ A} ‖z − a‖₂`, summed sequentially in
//! the order of Z (moocore `igd`). Time `O(|Z| · |A| · M)` worst case (the
//! nearest-point scan of [`super::distance`], pruned on the first coordinate),
//! memory `O(|A| · M)`.

use crate::error::IndicatorError;
use crate::indicators::distance::{checked_nearest_squared, sum_sqrt, Metric, Over};

const NAME: &str = "IGD";

/// IGD of `front` against `reference`, or `NaN` when [`try_igd`] fails.
///
/// An empty front is infinitely far from every reference point: `+∞`.
///
/// ```
/// let z = [[0.0, 1.0], [1.0, 0.0]];
/// let a = [[0.0, 0.0]];
/// assert_eq!(pareto::indicators::igd(&a, &z), 1.0);
/// assert_eq!(pareto::indicators::igd(&z, &z), 0.0);
/// ```
pub fn igd<A: AsRef<[f64]>, Z: AsRef<[f64]>>(front: &[A], reference: &[Z]) -> f64 {
    try_igd(front, reference).unwrap_or(f64::NAN)
}

/// Checked IGD: errors on an empty reference set, on rows whose objective
/// count differs from the first row, and on non-finite values.
pub fn try_igd<A: AsRef<[f64]>, Z: AsRef<[f64]>>(
    front: &[A],
    reference: &[Z],
) -> Result<f64, IndicatorError> {
    let d2 = checked_nearest_squared(NAME, front, reference, Over::Reference, Metric::Euclidean)?;
    Ok(sum_sqrt(&d2) / reference.len() as f64)
}
