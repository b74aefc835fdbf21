//! Validation and flat storage of point sets, shared by every indicator.
//!
//! Indicators accept any `&[P]` with `P: AsRef<[f64]>`; the kernels work on a
//! contiguous row-major buffer (`n × m` values) because the nearest-point
//! scans and the hypervolume sweeps are memory-bound on pointer-chasing
//! `Vec<Vec<f64>>` layouts.

use crate::error::{IndicatorError, PointSetRole};

/// Checks that every row of `set` has `*dim` finite coordinates, fixing
/// `*dim` from the first row when it is still unknown.
pub(crate) fn check_set<P: AsRef<[f64]>>(
    indicator: &'static str,
    role: PointSetRole,
    set: &[P],
    dim: &mut Option<usize>,
) -> Result<(), IndicatorError> {
    for (index, p) in set.iter().enumerate() {
        let p = p.as_ref();
        let expected = *dim.get_or_insert(p.len());
        if p.len() != expected {
            return Err(IndicatorError::DimensionMismatch {
                indicator,
                role,
                index,
                expected,
                found: p.len(),
            });
        }
        if expected == 0 {
            return Err(IndicatorError::NoObjectives { indicator });
        }
        if let Some((objective, &value)) = p.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(IndicatorError::NonFinite {
                indicator,
                role,
                index,
                objective,
                value,
            });
        }
    }
    Ok(())
}

/// The rows of `set` copied into one row-major buffer.
pub(crate) fn flatten<P: AsRef<[f64]>>(set: &[P], dim: usize) -> Vec<f64> {
    let mut flat = Vec::with_capacity(set.len() * dim);
    for p in set {
        flat.extend_from_slice(p.as_ref());
    }
    flat
}

/// A point set viewed as borrowed rows, so that one `&[&[f64]]` can be
/// handed to code that wants a concrete slice type.
///
/// ```
/// let owned = vec![vec![1.0, 2.0], vec![3.0, 4.0]];
/// let rows = pareto::rows(&owned);
/// assert_eq!(rows[1], &[3.0, 4.0][..]);
/// ```
pub fn rows<P: AsRef<[f64]>>(set: &[P]) -> Vec<&[f64]> {
    set.iter().map(|p| p.as_ref()).collect()
}
