//! Inverted generational distance, IGD (CEC 2009: Zhang, Zhou, Zhao,
//! Suganthan, Liu, Tiwari, Tech. Rep. CES-487; `algorithms.md` §6.1).
//!
//! `IGD(A, Z) = (1/|Z|) Σ_{z ∈ Z} min_{a ∈ A} ‖z − a‖₂`, summed sequentially in
//! the order of Z (moocore `igd`). Time `O(|Z| · |A| · M)` worst case (the
//! nearest-point scan of [`super::distance`], pruned on the first coordinate),
//! memory `O(|A| · M)`.

use crate::error::{IndicatorError, PointSetRole};
use crate::indicators::distance::{nearest_squared, sum_sqrt, Metric};
use crate::points::{check_set, flatten};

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
    let mut dim = None;
    check_set(NAME, PointSetRole::Front, front, &mut dim)?;
    check_set(NAME, PointSetRole::ReferenceSet, reference, &mut dim)?;
    if reference.is_empty() {
        return Err(IndicatorError::EmptySet {
            indicator: NAME,
            role: PointSetRole::ReferenceSet,
        });
    }
    if front.is_empty() {
        return Ok(f64::INFINITY);
    }
    let m = dim.unwrap_or_default();
    let d2 = nearest_squared(reference, &flatten(front, m), m, Metric::Euclidean);
    Ok(sum_sqrt(&d2) / reference.len() as f64)
}
