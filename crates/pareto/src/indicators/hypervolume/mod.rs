//! Exact hypervolume `HV(A; r) = λ(∪_{a ∈ A, a ≺≺ r} [a, r])`
//! (`algorithms.md` §6.5; oracle README "Definitions").
//!
//! Only points that **strictly** dominate r (`a_k < r_k` for every k)
//! contribute; any other point adds nothing and is not an error. Dominated
//! points and duplicates do not change HV. Dispatch on the number of
//! objectives M, for n qualifying points:
//!
//! | M | algorithm | time |
//! |---|---|---|
//! | 1 | `r − min a` | `O(n)` |
//! | 2 | staircase sweep (`hv2d`) | `O(n log n)` |
//! | 3 | Beume et al. 2009 dimension sweep with a balanced tree (`hv3d`) | `O(n log n)` |
//! | 4 | dimension sweep over `f4` with incremental 3-D contributions (HV4D sweep, Guerreiro & Fonseca 2018) (`hv4d`) | `O(n² log n)` |
//! | 5 | dimension sweep over `f5` with 4-D contributions by the 4-D sweep (FPL scheme, Fonseca, Paquete, López-Ibáñez 2006) (`hv5d`) | `O(n³ log n)` |
//! | ≥ 6 | non-dominated filter, then WFG (While, Bradstreet, Barone 2012) down to the 5-D sweep ([`wfg`]) | exponential in M in the worst case |
//!
//! Every algorithm is exact up to floating-point rounding of sums of
//! products; no sampling.

mod hv2d;
mod hv3d;
mod hv4d;
mod hv5d;
pub mod wfg;

pub use wfg::hypervolume_wfg;

use crate::error::{IndicatorError, PointSetRole};
use crate::points::check_set;

const NAME: &str = "HV";

/// Validates the inputs and returns the rows that strictly dominate `r`
/// (row-major) together with the number of objectives.
pub(crate) fn qualifying_points<A: AsRef<[f64]>>(
    front: &[A],
    r: &[f64],
) -> Result<(Vec<f64>, usize), IndicatorError> {
    if r.is_empty() {
        return Err(IndicatorError::NoObjectives { indicator: NAME });
    }
    check_set(NAME, PointSetRole::ReferencePoint, &[r], &mut None)?;
    check_set(NAME, PointSetRole::Front, front, &mut Some(r.len()))?;
    let mut flat = Vec::with_capacity(front.len() * r.len());
    for p in front {
        let p = p.as_ref();
        if p.iter().zip(r).all(|(a, b)| a < b) {
            flat.extend_from_slice(p);
        }
    }
    Ok((flat, r.len()))
}

/// 1-D hypervolume: the length `r − min a` (0 for no point).
pub(crate) fn hv1d(points: &[f64], r: &[f64]) -> f64 {
    points
        .iter()
        .copied()
        .reduce(f64::min)
        .map_or(0.0, |best| r[0] - best)
}

/// The work estimate of an exact hypervolume of `n` qualifying points in `m` objectives: the
/// worst-case operation count of the algorithm of the table above, without its constant
/// (`n log₂ n` for M ≤ 3, `n²` for M = 4, `n³` for M = 5, `n^(M−2)` for M ≥ 6: each WFG
/// level above the 5-D sweep multiplies by n). Callers that take fronts from users bound it
/// (`firepath metrics`: the limit `hv_work`) so that an input cannot ask for days of work;
/// `examples/large_front_timing.rs hv` measures seconds per unit.
///
/// ```
/// use pareto::indicators::hypervolume_work;
/// assert_eq!(hypervolume_work(1000, 4), 1e6);
/// assert_eq!(hypervolume_work(100, 7), 1e10);
/// ```
pub fn hypervolume_work(n: usize, m: usize) -> f64 {
    let n = n as f64;
    match m {
        0..=3 => n * n.max(2.0).log2(),
        _ => n.powi(m.min(5) as i32 - 2) * n.powi(m.saturating_sub(5) as i32),
    }
}

/// Hypervolume of `front` with respect to `reference_point`, or `NaN` when
/// [`try_hypervolume`] fails. An empty front, or one with no point strictly
/// dominating the reference point, has HV 0.
///
/// ```
/// use pareto::indicators::hypervolume;
/// let a = [[1.0, 3.0], [2.0, 2.0], [3.0, 1.0], [5.0, 0.0]];
/// // (5, 0) lies beyond r in objective 0 and adds nothing
/// assert_eq!(hypervolume(&a, &[4.0, 4.0]), 6.0);
/// ```
pub fn hypervolume<A: AsRef<[f64]>>(front: &[A], reference_point: &[f64]) -> f64 {
    try_hypervolume(front, reference_point).unwrap_or(f64::NAN)
}

/// Checked hypervolume: errors when the reference point is empty or
/// non-finite, when a row's objective count differs from the reference
/// point's, or when a row holds a non-finite value.
pub fn try_hypervolume<A: AsRef<[f64]>>(
    front: &[A],
    reference_point: &[f64],
) -> Result<f64, IndicatorError> {
    let (flat, m) = qualifying_points(front, reference_point)?;
    let r = reference_point;
    Ok(match m {
        1 => hv1d(&flat, r),
        2 => hv2d::hv2d(&flat, r),
        3 => hv3d::hv3d(&flat, r),
        4 => hv4d::hv4d(&flat, r),
        5 => hv5d::hv5d(&flat, r),
        _ => wfg::wfg(&wfg::nondominated(&flat, m), m, r, wfg::Base::Sweep),
    })
}
