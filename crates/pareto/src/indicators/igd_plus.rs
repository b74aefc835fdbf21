//! IGD+ (Ishibuchi, Masuda, Tanigaki, Nojima, EMO 2015, LNCS 9019:110–125;
//! `algorithms.md` §6.2).
//!
//! `d⁺(z, a) = sqrt(Σ_k max(a_k − z_k, 0)²)` and
//! `IGD⁺(A, Z) = (1/|Z|) Σ_{z ∈ Z} min_{a ∈ A} d⁺(z, a)` (moocore `igd_plus`).
//! Weakly Pareto-compliant, unlike IGD. Time `O(|Z| · |A| · M)`, memory
//! `O(|A| · M)`.

use crate::error::IndicatorError;
use crate::indicators::distance::{checked_nearest_squared, sum_sqrt, Metric, Over};

const NAME: &str = "IGD+";

/// IGD+ of `front` against `reference`, or `NaN` when [`try_igd_plus`] fails.
///
/// An empty front gives `+∞`.
///
/// ```
/// let z = [[0.0, 1.0], [1.0, 0.0]];
/// // the ideal point is better than every reference point: d⁺ = 0
/// assert_eq!(pareto::indicators::igd_plus(&[[0.0, 0.0]], &z), 0.0);
/// ```
pub fn igd_plus<A: AsRef<[f64]>, Z: AsRef<[f64]>>(front: &[A], reference: &[Z]) -> f64 {
    try_igd_plus(front, reference).unwrap_or(f64::NAN)
}

/// Checked IGD+: errors on an empty reference set, mismatched objective
/// counts and non-finite values.
pub fn try_igd_plus<A: AsRef<[f64]>, Z: AsRef<[f64]>>(
    front: &[A],
    reference: &[Z],
) -> Result<f64, IndicatorError> {
    let d2 = checked_nearest_squared(
        NAME,
        front,
        reference,
        Over::Reference,
        Metric::PlusInnerOverOuter,
    )?;
    Ok(sum_sqrt(&d2) / reference.len() as f64)
}
