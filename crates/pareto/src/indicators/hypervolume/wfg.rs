//! Exact hypervolume in any dimension by WFG (While, Bradstreet, Barone, "A
//! fast way of calculating exact hypervolumes", IEEE TEVC 16(1):86–95, 2012;
//! `algorithms.md` §6.5, M ≥ 4).
//!
//! With the points sorted by the last objective in *descending* order, the
//! hypervolume telescopes into exclusive contributions against the points
//! that follow: `HV(S) = Σ_k [inclhv(p_k) − HV(limit_k)]`, where
//! `limit_k = { max(p_k, p_j) : j > k }` (component-wise). Every member of
//! `limit_k` has the same last coordinate as `p_k`, so the term factors into
//! `(r_M − p_kM) · [inclhv'(p_k) − HV'(nd(limit_k'))]` in M − 1 dimensions
//! (primes: last objective dropped, `nd`: weakly dominated points removed).
//! The recursion bottoms out in an exact sweep: the 5-D `hv5d` sweep
//! (production path, M ≥ 6) or the 2-D `hv2d` sweep ([`hypervolume_wfg`], a
//! second, independent route used to test the sweeps). Worst case
//! exponential in M (exact HV is #P-hard in M, Bringmann & Friedrich 2010):
//! each level makes n calls of the level below on limit sets of up to n
//! points. Memory `O(n · M)` per recursion level.

use super::hv2d::hv2d;
use super::hv3d::hv3d;
use super::hv4d::hv4d;
use super::hv5d::hv5d;
use crate::error::IndicatorError;

/// Which exact sweep ends the WFG recursion.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Base {
    /// Stop at 5 objectives with the `hv5d` sweep (4, 3 and 2 with the
    /// other sweeps when the input has fewer objectives).
    Sweep,
    /// Stop at 2 objectives with the staircase sweep: pure WFG.
    TwoD,
}

/// Removes weakly dominated rows (duplicates included) from a row-major set
/// of `m`-vectors, keeping one copy of each non-dominated vector.
///
/// After a lexicographic sort a row can only be weakly dominated by a row
/// before it, so each row is compared with the rows kept so far:
/// `O(n log n + n · k · m)` for `k` kept rows.
pub(crate) fn nondominated(points: &[f64], m: usize) -> Vec<f64> {
    let mut rows: Vec<&[f64]> = points.chunks_exact(m).collect();
    rows.sort_unstable_by(|a, b| {
        a.iter()
            .zip(b.iter())
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let mut kept: Vec<f64> = Vec::with_capacity(points.len());
    for p in rows {
        let covered = kept
            .chunks_exact(m)
            .any(|q| q.iter().zip(p).all(|(a, b)| a <= b));
        if !covered {
            kept.extend_from_slice(p);
        }
    }
    kept
}

/// HV of a row-major set whose rows all strictly dominate `r`. Rows may be
/// dominated or repeated only when `m` is at most the base dimension.
pub(crate) fn wfg(points: &[f64], m: usize, r: &[f64], base: Base) -> f64 {
    let n = points.len() / m;
    if n == 0 {
        return 0.0;
    }
    if n == 1 {
        return points.iter().zip(r).map(|(p, r)| r - p).product();
    }
    match (m, base) {
        (2, _) => return hv2d(points, r),
        (3, Base::Sweep) => return hv3d(points, r),
        (4, Base::Sweep) => return hv4d(points, r),
        (5, Base::Sweep) => return hv5d(points, r),
        _ => {}
    }
    let last = m - 1;
    let mut order: Vec<&[f64]> = points.chunks_exact(m).collect();
    order.sort_unstable_by(|a, b| b[last].total_cmp(&a[last]));
    let sub_r = &r[..last];
    // The sweeps take the raw limit set: they skip a dominated point in
    // O(log n) (2-D, 3-D) or one linear scan (4-D, 5-D), which measured
    // ~20 % faster than filtering first. WFG levels need a non-dominated set.
    let filter_below = !matches!((last, base), (2, _) | (3..=5, Base::Sweep));
    let mut limit: Vec<f64> = Vec::with_capacity(n * last);
    let mut volume = 0.0;
    for (k, p) in order.iter().enumerate() {
        let depth = r[last] - p[last];
        let inclusive: f64 = p[..last].iter().zip(sub_r).map(|(p, r)| r - p).product();
        limit.clear();
        for q in &order[k + 1..] {
            limit.extend(p[..last].iter().zip(&q[..last]).map(|(a, b)| a.max(*b)));
        }
        let covered = if limit.is_empty() {
            0.0
        } else if filter_below {
            wfg(&nondominated(&limit, last), last, sub_r, base)
        } else {
            wfg(&limit, last, sub_r, base)
        };
        volume += depth * (inclusive - covered);
    }
    volume
}

/// Hypervolume by WFG recursing all the way down to the 2-D sweep, for any
/// number of objectives: an implementation independent of the 3-D sweep,
/// kept public so tests (and sceptical users) can cross-check
/// [`super::hypervolume`]. Same validation and conventions as
/// [`super::try_hypervolume`]; usually slower.
///
/// ```
/// let a = [[0.0, 0.5, 0.5], [0.5, 0.0, 0.5], [0.5, 0.5, 0.0]];
/// let hv = pareto::indicators::hypervolume::hypervolume_wfg(&a, &[1.0, 1.0, 1.0]);
/// assert_eq!(hv, Ok(0.5));
/// ```
pub fn hypervolume_wfg<A: AsRef<[f64]>>(
    front: &[A],
    reference_point: &[f64],
) -> Result<f64, IndicatorError> {
    let (flat, m) = super::qualifying_points(front, reference_point)?;
    Ok(match m {
        1 => super::hv1d(&flat, reference_point),
        _ => wfg(&nondominated(&flat, m), m, reference_point, Base::TwoD),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nondominated_drops_dominated_and_duplicates() {
        let p = [1.0, 2.0, 2.0, 1.0, 1.0, 2.0, 2.0, 2.0, 0.5, 3.0];
        let nd = nondominated(&p, 2);
        assert_eq!(nd, vec![0.5, 3.0, 1.0, 2.0, 2.0, 1.0]);
    }

    #[test]
    fn four_d_single_and_pair() {
        let r = [1.0; 4];
        assert_eq!(wfg(&[0.5; 4], 4, &r, Base::Sweep), 0.0625);
        // two boxes of 0.0625 overlapping in [0.5,1]^3 × [0.75,1]... by hand:
        // p = (0.5,0.5,0.5,0.5), q = (0,0.75,0.75,0.75)
        // |p| = 0.0625, |q| = 1·0.25³ = 0.015625, |p∩q| = 0.5·0.25³ = 0.0078125
        let pq = [0.5, 0.5, 0.5, 0.5, 0.0, 0.75, 0.75, 0.75];
        let expected = 0.0625 + 0.015625 - 0.0078125;
        assert_eq!(wfg(&pq, 4, &r, Base::Sweep), expected);
        assert_eq!(wfg(&pq, 4, &r, Base::TwoD), expected);
    }
}
