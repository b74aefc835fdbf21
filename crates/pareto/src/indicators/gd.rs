//! Generational distance, GD (Van Veldhuizen & Lamont 1998/2000;
//! `algorithms.md` §6.3).
//!
//! With `d(a, Z) = min_{z ∈ Z} ‖a − z‖₂`:
//! - [`gd`] is the plain mean `(1/|A|) Σ_a d(a, Z)` (pymoo `GD`; oracle field
//!   `gd_p1`);
//! - [`gd_p2`] is Van Veldhuizen's p = 2 form `sqrt(Σ_a d(a, Z)²) / |A|`
//!   (oracle field `gd_p2_vv`), not the `((1/|A|) Σ d²)^{1/2}` of Schütze et al.
//!
//! Both sum sequentially in the order of A. Time `O(|A| · |Z| · M)`, memory
//! `O(|Z| · M)`.

use crate::error::IndicatorError;
use crate::indicators::distance::{checked_nearest_squared, sum_sqrt, Metric, Over};

/// Nearest squared distances of the front rows to the reference set, after
/// validation; `EmptySet` for an empty front (the mean over A is undefined).
fn nearest_of_front<A: AsRef<[f64]>, Z: AsRef<[f64]>>(
    name: &'static str,
    front: &[A],
    reference: &[Z],
) -> Result<Vec<f64>, IndicatorError> {
    checked_nearest_squared(name, front, reference, Over::Front, Metric::Euclidean)
}

/// GD (plain mean of nearest distances), or `NaN` when [`try_gd`] fails.
///
/// An empty reference set gives `+∞`.
///
/// ```
/// let z = [[0.0, 1.0], [1.0, 0.0]];
/// assert_eq!(pareto::indicators::gd(&[[0.0, 2.0], [1.0, 0.0]], &z), 0.5);
/// ```
pub fn gd<A: AsRef<[f64]>, Z: AsRef<[f64]>>(front: &[A], reference: &[Z]) -> f64 {
    try_gd(front, reference).unwrap_or(f64::NAN)
}

/// Checked GD: errors on an empty front, mismatched objective counts and
/// non-finite values.
pub fn try_gd<A: AsRef<[f64]>, Z: AsRef<[f64]>>(
    front: &[A],
    reference: &[Z],
) -> Result<f64, IndicatorError> {
    let d2 = nearest_of_front("GD", front, reference)?;
    Ok(sum_sqrt(&d2) / front.len() as f64)
}

/// Van Veldhuizen's GD with p = 2, or `NaN` when [`try_gd_p2`] fails.
///
/// ```
/// let z = [[0.0, 1.0], [1.0, 0.0]];
/// // d = (1, 0): sqrt(1² + 0²) / 2
/// assert_eq!(pareto::indicators::gd_p2(&[[0.0, 2.0], [1.0, 0.0]], &z), 0.5);
/// ```
pub fn gd_p2<A: AsRef<[f64]>, Z: AsRef<[f64]>>(front: &[A], reference: &[Z]) -> f64 {
    try_gd_p2(front, reference).unwrap_or(f64::NAN)
}

/// Checked p = 2 GD: the same errors as [`try_gd`].
pub fn try_gd_p2<A: AsRef<[f64]>, Z: AsRef<[f64]>>(
    front: &[A],
    reference: &[Z],
) -> Result<f64, IndicatorError> {
    let d2 = nearest_of_front("GD_p2", front, reference)?;
    let sum: f64 = d2.iter().sum();
    Ok(sum.sqrt() / front.len() as f64)
}
