//! Non-dominated sorting: Pareto ranks of a point set, with constraints.
//!
//! `algorithms.md` §5.1 (fast non-dominated sort), §3.4.6 (the paper's
//! vectorised dominance-matrix sort, Eqs. 30–31) and §5.3 (faster methods),
//! plus the "Sorting under constraints" convention of `architecture.md`:
//! feasible points (violation 0) are ranked by Pareto dominance; infeasible
//! points come after every feasible front, one front per distinct violation
//! value, in increasing order. Ranks are 0-based crate-wide.
//!
//! Every method sees the same input: the constraint wrapper in this module
//! validates the points, splits off the infeasible ones, gathers the feasible
//! objective vectors into one row-major table (with `-0.0` normalised to
//! `0.0`, so sort-based methods agree with `<`-based ones) and hands that
//! table to the method. All methods therefore return identical ranks; the
//! property tests check them against [`naive::reference_ranks`], which applies
//! constrained domination (`crate::dominance`) pair by pair instead.
//!
//! | method | time | chosen by [`SortMethod::Auto`] when |
//! |---|---|---|
//! | [`SortMethod::Sweep2d`] | `O(N log N)` | M = 2 (and M = 1) |
//! | [`SortMethod::DominanceMatrix`] | `Θ(MN²)`, parallel rows | M ≥ 3 and N < [`AUTO_MATRIX_MAX_N`] |
//! | [`SortMethod::EnsBs`] | `O(MN log N)` … `O(MN²)` | M ≥ 3 and N ≥ [`AUTO_MATRIX_MAX_N`] |
//! | [`SortMethod::Naive`] | `Θ(MN²)` time and memory | never (reference) |

mod dominance_matrix;
mod ens_bs;
pub mod naive;
mod sweep2d;

use crate::error::MooError;

/// Which algorithm computes the ranks of the feasible points.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum SortMethod {
    /// Pick the fastest method for the shape of the input (see the module
    /// table).
    #[default]
    Auto,
    /// The paper's vectorised sort (§3.4.6): bit-packed dominance matrix,
    /// rows computed in parallel, fronts peeled by dominance-degree counts.
    /// `Θ(MN²)` time and `N²` bits of memory (12.5 MB at N = 10⁴, 1.25 GB
    /// at N = 10⁵), so meant for the archive-sized sets of the paper.
    DominanceMatrix,
    /// The 2-D sweep (Jensen 2003; Kung): sort by `(f1, f2)`, binary search
    /// for the first front a point does not fall behind. Only defined for
    /// M = 2: with M = 1 it uses the 1-D special case (rank = number of
    /// distinct smaller values) and with M ≥ 3 it falls back to the method
    /// [`SortMethod::Auto`] picks for that M, so it always returns correct
    /// ranks.
    Sweep2d,
    /// Efficient non-dominated sort with binary search over fronts
    /// (ENS-BS; Zhang, Tian, Cheng, Jin, IEEE TEVC 19(2), 2015).
    EnsBs,
    /// Deb's fast non-dominated sort with explicit domination lists (§5.1);
    /// `Θ(N²)` memory. The reference the others are tested against.
    Naive,
}

/// Below this many feasible points (and M ≥ 3), [`SortMethod::Auto`] uses the
/// dominance matrix; from it on, ENS-BS. Measured with criterion on random
/// and 10-level-grid inputs, M = 3 and 5: the two are equal within noise at
/// N = 8 (≈ 0.5 µs), and ENS-BS is ≈ 2× faster at N = 32 and ≈ 7× at
/// N = 128, so the matrix is only used where both take well under a
/// microsecond.
pub const AUTO_MATRIX_MAX_N: usize = 16;

/// Feasible objective vectors gathered row-major: the common input of every
/// method.
#[derive(Debug, Clone)]
pub(crate) struct ObjectiveTable {
    values: Vec<f64>,
    n_obj: usize,
    len: usize,
}

impl ObjectiveTable {
    /// Number of points.
    pub(crate) fn len(&self) -> usize {
        self.len
    }

    /// Number of objectives.
    pub(crate) fn n_obj(&self) -> usize {
        self.n_obj
    }

    /// Objective vector of point `i`.
    pub(crate) fn row(&self, i: usize) -> &[f64] {
        &self.values[i * self.n_obj..(i + 1) * self.n_obj]
    }

    /// Lexicographic order of the points (`f1`, then `f2`, …, ties by
    /// index), as used by the sweep and ENS. Values are finite and `-0.0`
    /// is normalised, so `total_cmp` agrees with `<`.
    pub(crate) fn lexicographic_order(&self) -> Vec<usize> {
        let mut order: Vec<usize> = (0..self.len).collect();
        order.sort_by(|&a, &b| {
            let (ra, rb) = (self.row(a), self.row(b));
            for (x, y) in ra.iter().zip(rb) {
                match x.total_cmp(y) {
                    std::cmp::Ordering::Equal => continue,
                    other => return other,
                }
            }
            a.cmp(&b)
        });
        order
    }
}

/// Ranks (0-based) of `points` under constrained domination, choosing the
/// method automatically.
///
/// `violations[i]` is the total constraint violation of point i (0 =
/// feasible); `None` means every point is feasible.
///
/// ```
/// use moo::sorting::rank;
/// let pts = [[1.0, 4.0], [2.0, 2.0], [3.0, 3.0], [4.0, 1.0], [1.0, 4.0]];
/// assert_eq!(rank(&pts, None), vec![0, 0, 1, 0, 0]);
/// // infeasible points follow all feasible fronts, one front per violation
/// let v = [0.0, 0.5, 0.0, 0.2, 0.5];
/// assert_eq!(rank(&pts, Some(&v)), vec![0, 2, 0, 1, 2]);
/// ```
///
/// # Panics
/// On inputs that break the sorting contract (objective vectors of different
/// lengths, non-finite objectives, a violation that is negative or not
/// finite, or a `violations` slice of the wrong length); the message names
/// the offending value. Use [`try_rank_with`] to get the error instead.
pub fn rank<P: AsRef<[f64]> + Sync>(points: &[P], violations: Option<&[f64]>) -> Vec<usize> {
    rank_with(SortMethod::Auto, points, violations)
}

/// Ranks (0-based) with an explicit method; every method gives the same
/// ranks.
///
/// # Panics
/// As [`rank`].
pub fn rank_with<P: AsRef<[f64]> + Sync>(
    method: SortMethod,
    points: &[P],
    violations: Option<&[f64]>,
) -> Vec<usize> {
    match try_rank_with(method, points, violations) {
        Ok(ranks) => ranks,
        Err(e) => panic!("{e}"),
    }
}

/// Ranks (0-based) with an explicit method, returning
/// [`MooError::InvalidParameter`] on inputs that break the contract instead of
/// panicking.
///
/// ```
/// use moo::sorting::{try_rank_with, SortMethod};
/// let err = try_rank_with(SortMethod::Auto, &[[0.0, f64::NAN]], None).unwrap_err();
/// assert!(err.to_string().contains("points[0][1]"));
/// ```
pub fn try_rank_with<P: AsRef<[f64]> + Sync>(
    method: SortMethod,
    points: &[P],
    violations: Option<&[f64]>,
) -> Result<Vec<usize>, MooError> {
    validate(points, violations)?;
    let n = points.len();
    let n_obj = points.first().map_or(0, |p| p.as_ref().len());
    let feasible = |i: usize| violations.is_none_or(|v| v[i] <= 0.0);

    let feasible_idx: Vec<usize> = (0..n).filter(|&i| feasible(i)).collect();
    let mut values = Vec::with_capacity(feasible_idx.len() * n_obj);
    for &i in &feasible_idx {
        // `+ 0.0` turns -0.0 into 0.0 and leaves every other value alone.
        values.extend(points[i].as_ref().iter().map(|&v| v + 0.0));
    }
    let table = ObjectiveTable {
        values,
        n_obj,
        len: feasible_idx.len(),
    };
    let feasible_ranks = rank_table(method, &table);

    let mut ranks = vec![0; n];
    let mut n_feasible_fronts = 0;
    for (&i, &r) in feasible_idx.iter().zip(&feasible_ranks) {
        ranks[i] = r;
        n_feasible_fronts = n_feasible_fronts.max(r + 1);
    }
    if let Some(v) = violations {
        let mut infeasible: Vec<usize> = (0..n).filter(|&i| !feasible(i)).collect();
        infeasible.sort_by(|&a, &b| v[a].total_cmp(&v[b]).then(a.cmp(&b)));
        let mut front = n_feasible_fronts;
        for (k, &i) in infeasible.iter().enumerate() {
            if k > 0 && v[i] != v[infeasible[k - 1]] {
                front += 1;
            }
            ranks[i] = front;
        }
    }
    Ok(ranks)
}

/// Dispatches the feasible table to one method.
fn rank_table(method: SortMethod, table: &ObjectiveTable) -> Vec<usize> {
    match method {
        SortMethod::Auto => rank_table(auto_method(table.n_obj(), table.len()), table),
        SortMethod::DominanceMatrix => dominance_matrix::rank(table),
        SortMethod::Sweep2d => match table.n_obj() {
            0..=2 => sweep2d::rank(table),
            m => rank_table(auto_method(m, table.len()), table),
        },
        SortMethod::EnsBs => ens_bs::rank(table),
        SortMethod::Naive => naive::rank(table),
    }
}

/// The method [`SortMethod::Auto`] uses for `n` feasible points with `n_obj`
/// objectives (never returns `Auto`).
pub fn auto_method(n_obj: usize, n: usize) -> SortMethod {
    if n_obj <= 2 {
        SortMethod::Sweep2d
    } else if n < AUTO_MATRIX_MAX_N {
        SortMethod::DominanceMatrix
    } else {
        SortMethod::EnsBs
    }
}

/// Checks the sorting contract; the error names the offending entry.
fn validate<P: AsRef<[f64]>>(points: &[P], violations: Option<&[f64]>) -> Result<(), MooError> {
    let invalid = |name: String, value: String, expected: String| MooError::InvalidParameter {
        algorithm: "non-dominated sorting".to_string(),
        name,
        value,
        expected,
    };
    let n_obj = points.first().map_or(0, |p| p.as_ref().len());
    for (i, p) in points.iter().enumerate() {
        let p = p.as_ref();
        if p.len() != n_obj {
            return Err(invalid(
                format!("points[{i}]"),
                format!("{} objectives", p.len()),
                format!("{n_obj} objectives like points[0]"),
            ));
        }
        if let Some((k, v)) = p.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(invalid(
                format!("points[{i}][{k}]"),
                v.to_string(),
                "a finite objective value".to_string(),
            ));
        }
    }
    if let Some(v) = violations {
        if v.len() != points.len() {
            return Err(invalid(
                "violations".to_string(),
                format!("{} values", v.len()),
                format!("one per point ({})", points.len()),
            ));
        }
        if let Some((i, x)) = v
            .iter()
            .enumerate()
            .find(|(_, x)| !(x.is_finite() && **x >= 0.0))
        {
            return Err(invalid(
                format!("violations[{i}]"),
                x.to_string(),
                "a finite violation >= 0".to_string(),
            ));
        }
    }
    Ok(())
}

/// Indices of each front, front 0 first, ascending index inside a front.
///
/// ```
/// use moo::sorting::fronts;
/// assert_eq!(fronts(&[1, 0, 1, 2, 0]), vec![vec![1, 4], vec![0, 2], vec![3]]);
/// assert!(fronts(&[]).is_empty());
/// ```
pub fn fronts(ranks: &[usize]) -> Vec<Vec<usize>> {
    let n_fronts = ranks.iter().max().map_or(0, |&r| r + 1);
    let mut out = vec![Vec::new(); n_fronts];
    for (i, &r) in ranks.iter().enumerate() {
        out[r].push(i);
    }
    // Ranks from this module are dense; a hand-made rank vector with gaps
    // must not produce empty fronts.
    out.retain(|f| !f.is_empty());
    out
}

/// Indices (ascending) of the rank-0 points under constrained domination.
///
/// ```
/// use moo::sorting::nondominated;
/// let pts = vec![vec![1.0, 2.0], vec![2.0, 3.0], vec![2.0, 1.0]];
/// assert_eq!(nondominated(&pts, None), vec![0, 2]);
/// ```
///
/// # Panics
/// As [`rank`].
pub fn nondominated<P: AsRef<[f64]> + Sync>(
    points: &[P],
    violations: Option<&[f64]>,
) -> Vec<usize> {
    rank(points, violations)
        .iter()
        .enumerate()
        .filter(|(_, &r)| r == 0)
        .map(|(i, _)| i)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contract_violations_are_errors_naming_the_entry() {
        let ragged: Vec<Vec<f64>> = vec![vec![0.0, 1.0], vec![0.0]];
        let e = try_rank_with(SortMethod::Auto, &ragged, None).unwrap_err();
        assert!(e.to_string().contains("points[1]"), "{e}");
        let e = try_rank_with(SortMethod::Auto, &[[0.0], [1.0]], Some(&[0.0])).unwrap_err();
        assert!(e.to_string().contains("one per point (2)"), "{e}");
        let e = try_rank_with(SortMethod::Naive, &[[0.0], [1.0]], Some(&[0.0, -1.0])).unwrap_err();
        assert!(e.to_string().contains("violations[1]"), "{e}");
        let e = try_rank_with(SortMethod::EnsBs, &[[f64::INFINITY]], None).unwrap_err();
        assert!(e.to_string().contains("points[0][0]"), "{e}");
    }

    #[test]
    fn negative_zero_equals_zero_in_every_method() {
        // (-0, 1) and (0, 1) are the same point: neither dominates.
        let pts = [[-0.0, 1.0, 0.0], [0.0, 1.0, -0.0], [0.0, 2.0, 0.0]];
        for m in [
            SortMethod::DominanceMatrix,
            SortMethod::EnsBs,
            SortMethod::Naive,
            SortMethod::Sweep2d,
        ] {
            assert_eq!(rank_with(m, &pts, None), vec![0, 0, 1], "{m:?}");
            let two: Vec<[f64; 2]> = pts.iter().map(|p| [p[0], p[1]]).collect();
            assert_eq!(rank_with(m, &two, None), vec![0, 0, 1], "{m:?}");
        }
    }

    #[test]
    fn auto_never_returns_auto() {
        for m in 0..6 {
            for n in [0, 1, 15, 16, 10_000] {
                assert_ne!(auto_method(m, n), SortMethod::Auto);
            }
        }
    }
}
