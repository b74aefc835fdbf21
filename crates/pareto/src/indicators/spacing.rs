//! Spacing (Schott 1995, MSc thesis, MIT; `algorithms.md` §6.4).
//!
//! `d_i = min_{j ≠ i} Σ_k |a_ik − a_jk|` (Manhattan; a duplicate gives
//! `d_i = 0`), `d̄ = mean(d_i)`, and
//! - [`spacing`]: `sqrt(Σ_i (d_i − d̄)² / (|A| − 1))` (Schott; PlatEMO);
//! - [`spacing_n`]: the same with divisor `|A|` (pymoo `SpacingIndicator`).
//!
//! Both are undefined (`None`) for fewer than 2 points. Time `O(|A|² · M)`,
//! memory `O(|A| · M)`.

use crate::error::{IndicatorError, PointSetRole};
use crate::points::{check_set, flatten};

/// Nearest-neighbour Manhattan distances `d_i`, after validation.
fn nearest_manhattan<A: AsRef<[f64]>>(
    name: &'static str,
    front: &[A],
) -> Result<Vec<f64>, IndicatorError> {
    let mut dim = None;
    check_set(name, PointSetRole::Front, front, &mut dim)?;
    if front.len() < 2 {
        return Err(IndicatorError::TooFewPoints {
            indicator: name,
            needed: 2,
            found: front.len(),
        });
    }
    let m = dim.unwrap_or_default();
    let flat = flatten(front, m);
    let n = front.len();
    let mut nearest = vec![f64::INFINITY; n];
    // Each pair is measured once and offered to both ends.
    for i in 0..n {
        let a = &flat[i * m..i * m + m];
        for j in i + 1..n {
            let b = &flat[j * m..j * m + m];
            let d: f64 = a.iter().zip(b).map(|(x, y)| (x - y).abs()).sum();
            if d < nearest[i] {
                nearest[i] = d;
            }
            if d < nearest[j] {
                nearest[j] = d;
            }
        }
    }
    Ok(nearest)
}

fn spread(d: &[f64], divisor: f64) -> f64 {
    let mean = d.iter().sum::<f64>() / d.len() as f64;
    let ss: f64 = d.iter().map(|x| (x - mean) * (x - mean)).sum();
    (ss / divisor).sqrt()
}

fn checked_to_option(r: Result<f64, IndicatorError>) -> Option<f64> {
    match r {
        Ok(v) => Some(v),
        Err(IndicatorError::TooFewPoints { .. }) => None,
        Err(_) => Some(f64::NAN),
    }
}

/// Schott's spacing (divisor `|A| − 1`): `None` for fewer than 2 points,
/// `Some(NaN)` for input [`try_spacing`] rejects otherwise.
///
/// ```
/// // equally spaced points: every d_i is the same, spacing is 0
/// let a = [[0.0, 1.0], [0.5, 0.5], [1.0, 0.0]];
/// assert_eq!(pareto::indicators::spacing(&a), Some(0.0));
/// assert_eq!(pareto::indicators::spacing(&a[..1]), None);
/// ```
pub fn spacing<A: AsRef<[f64]>>(front: &[A]) -> Option<f64> {
    checked_to_option(try_spacing(front))
}

/// Checked Schott spacing: errors with `TooFewPoints` below 2 points, and on
/// mismatched objective counts or non-finite values.
pub fn try_spacing<A: AsRef<[f64]>>(front: &[A]) -> Result<f64, IndicatorError> {
    let d = nearest_manhattan("Spacing", front)?;
    Ok(spread(&d, (d.len() - 1) as f64))
}

/// Spacing with divisor `|A|` (pymoo): `None` for fewer than 2 points,
/// `Some(NaN)` for input [`try_spacing_n`] rejects otherwise.
///
/// ```
/// // d = (1, 1, 3): mean 5/3, Σ(d − d̄)² = 8/3
/// let a = [[0.0], [1.0], [4.0]];
/// let s = pareto::indicators::spacing_n(&a).unwrap();
/// assert!((s - (8.0_f64 / 9.0).sqrt()).abs() < 1e-15);
/// ```
pub fn spacing_n<A: AsRef<[f64]>>(front: &[A]) -> Option<f64> {
    checked_to_option(try_spacing_n(front))
}

/// Checked spacing with divisor `|A|`: the same errors as [`try_spacing`].
pub fn try_spacing_n<A: AsRef<[f64]>>(front: &[A]) -> Result<f64, IndicatorError> {
    let d = nearest_manhattan("Spacing_n", front)?;
    Ok(spread(&d, d.len() as f64))
}
