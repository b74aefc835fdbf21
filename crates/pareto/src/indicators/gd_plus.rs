//! GD+ (Ishibuchi et al., EMO 2015; `algorithms.md` §6.2, roles of IGD+
//! swapped).
//!
//! `GD⁺(A, Z) = (1/|A|) Σ_{a ∈ A} min_{z ∈ Z} d⁺(z, a)` with
//! `d⁺(z, a) = sqrt(Σ_k max(a_k − z_k, 0)²)` (pymoo `GDPlus`). Time
//! `O(|A| · |Z| · M)`, memory `O(|Z| · M)`.

use crate::error::IndicatorError;
use crate::indicators::distance::{checked_nearest_squared, sum_sqrt, Metric, Over};

const NAME: &str = "GD+";

/// GD+ of `front` against `reference`, or `NaN` when [`try_gd_plus`] fails.
///
/// An empty reference set gives `+∞`.
///
/// ```
/// let z = [[0.0, 1.0], [1.0, 0.0]];
/// // (0, 2) is worse than (0, 1) by 1 in objective 1; (0.5, 0.5) is worse
/// // than either reference point by 0.5 in one objective only.
/// let gd = pareto::indicators::gd_plus(&[[0.0, 2.0], [0.5, 0.5]], &z);
/// assert_eq!(gd, (1.0 + 0.5) / 2.0);
/// ```
pub fn gd_plus<A: AsRef<[f64]>, Z: AsRef<[f64]>>(front: &[A], reference: &[Z]) -> f64 {
    try_gd_plus(front, reference).unwrap_or(f64::NAN)
}

/// Checked GD+: errors on an empty front, mismatched objective counts and
/// non-finite values.
pub fn try_gd_plus<A: AsRef<[f64]>, Z: AsRef<[f64]>>(
    front: &[A],
    reference: &[Z],
) -> Result<f64, IndicatorError> {
    let d2 = checked_nearest_squared(
        NAME,
        front,
        reference,
        Over::Front,
        Metric::PlusOuterOverInner,
    )?;
    Ok(sum_sqrt(&d2) / front.len() as f64)
}
