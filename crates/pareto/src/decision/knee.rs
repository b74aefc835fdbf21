//! Knee-point choice (`algorithms.md` §6.7; Zhang, Tian, Jin, KnEA, IEEE TEVC
//! 19(6), 2015; extremes as in NSGA-III, Deb & Jain 2014), on the front
//! normalised by its own ideal and nadir (`F̂ ∈ [0, 1]`).
//!
//! - M = 2: the extremes are the point with the smallest `F̂1` (ties: smaller
//!   `F̂2`) and the one with the smallest `F̂2` (ties: smaller `F̂1`); the knee
//!   is the point farthest from the line through them on the side of the
//!   ideal point (signed distance, positive towards the ideal).
//! - M > 2: for each axis m the extreme is
//!   `argmin_i max_k F̂_ik / w⁽ᵐ⁾_k` with `w⁽ᵐ⁾` = 1 on axis m and 10⁻⁶
//!   elsewhere (achievement scalarising function); the hyperplane
//!   `a · F̂ = 1` through the M extremes is solved by Gaussian elimination
//!   with partial pivoting, and the knee maximises the signed distance
//!   `(1 − a · F̂_i) / ‖a‖` (positive on the ideal side).
//! - Fallback when the line or hyperplane is undefined (coinciding extremes,
//!   a singular system, M = 1): the point nearest the ideal point in
//!   normalised space.
//!
//! Exact ties go to the smaller raw first objective, then the lower index.
//! Time `O(n · M + M³)`.

use crate::decision::normalize::normalize_front;
use crate::decision::{check_points, pick_best};
use crate::error::DecisionError;

/// Weight of the off-axis objectives in the extreme-point ASF.
const ASF_EPSILON: f64 = 1e-6;
/// Pivots at or below this magnitude (in normalised units, where the matrix
/// entries lie in `[0, 1]`) make the hyperplane singular.
const SINGULAR_PIVOT: f64 = 1e-10;

/// Index of the knee point; `None` for an empty set or input [`try_knee_point`]
/// rejects.
///
/// ```
/// // a convex front with an obvious knee at (1, 1)
/// let f = [[0.0, 10.0], [0.5, 4.0], [1.0, 1.0], [4.0, 0.5], [10.0, 0.0]];
/// assert_eq!(pareto::decision::knee_point(&f), Some(2));
/// ```
pub fn knee_point<P: AsRef<[f64]>>(points: &[P]) -> Option<usize> {
    try_knee_point(points).ok().flatten()
}

/// Checked knee point: errors on unequal or empty rows and non-finite values.
pub fn try_knee_point<P: AsRef<[f64]>>(points: &[P]) -> Result<Option<usize>, DecisionError> {
    let Some(m) = check_points("knee", points)? else {
        return Ok(None);
    };
    let f = normalize_front(points);
    let distances = match m {
        1 => None,
        2 => line_distances(&f),
        _ => hyperplane_distances(&f, m),
    };
    Ok(match distances {
        Some(d) => pick_best(&d, points, |a, b| a > b),
        None => {
            let to_ideal: Vec<f64> = f
                .iter()
                .map(|row| row.iter().map(|v| v * v).sum())
                .collect();
            pick_best(&to_ideal, points, |a, b| a < b)
        }
    })
}

/// Signed distances to the line through the two extremes (M = 2), or `None`
/// when the extremes coincide or the ideal point lies on the line.
fn line_distances(f: &[Vec<f64>]) -> Option<Vec<f64>> {
    let lex = |i: usize, j: usize| (f[i][0], f[i][1]) < (f[j][0], f[j][1]);
    let lex_rev = |i: usize, j: usize| (f[i][1], f[i][0]) < (f[j][1], f[j][0]);
    let mut e1 = 0;
    let mut e2 = 0;
    for i in 1..f.len() {
        if lex(i, e1) {
            e1 = i;
        }
        if lex_rev(i, e2) {
            e2 = i;
        }
    }
    let (a, b) = (&f[e1], &f[e2]);
    let d = [b[0] - a[0], b[1] - a[1]];
    let length = d[0].hypot(d[1]);
    // Cross product of the direction with (x − a): its sign says the side.
    let side = |x: &[f64]| d[0] * (x[1] - a[1]) - d[1] * (x[0] - a[0]);
    let ideal_side = side(&[0.0, 0.0]);
    if length == 0.0 || ideal_side == 0.0 {
        return None;
    }
    let sign = ideal_side.signum();
    Some(f.iter().map(|x| sign * side(x) / length).collect())
}

/// Signed distances to the hyperplane through the ASF extremes (M > 2), or
/// `None` when the hyperplane is singular.
fn hyperplane_distances(f: &[Vec<f64>], m: usize) -> Option<Vec<f64>> {
    let extremes: Vec<usize> = (0..m)
        .map(|axis| {
            let asf = |row: &[f64]| {
                row.iter()
                    .enumerate()
                    .map(|(k, v)| v / if k == axis { 1.0 } else { ASF_EPSILON })
                    .fold(f64::NEG_INFINITY, f64::max)
            };
            let mut best = 0;
            let mut best_value = asf(&f[0]);
            for (i, row) in f.iter().enumerate().skip(1) {
                let value = asf(row);
                if value < best_value {
                    best = i;
                    best_value = value;
                }
            }
            best
        })
        .collect();
    let matrix: Vec<Vec<f64>> = extremes.iter().map(|&i| f[i].clone()).collect();
    let normal = solve(matrix, vec![1.0; m])?;
    let norm = normal.iter().map(|a| a * a).sum::<f64>().sqrt();
    if !(norm.is_finite() && norm > 0.0) {
        return None;
    }
    Some(
        f.iter()
            .map(|x| (1.0 - x.iter().zip(&normal).map(|(x, a)| x * a).sum::<f64>()) / norm)
            .collect(),
    )
}

/// Solves `A x = b` by Gaussian elimination with partial pivoting; `None`
/// when a pivot is at most [`SINGULAR_PIVOT`] in magnitude.
fn solve(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    for col in 0..n {
        let pivot_row = (col..n).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[pivot_row][col].abs() <= SINGULAR_PIVOT {
            return None;
        }
        a.swap(col, pivot_row);
        b.swap(col, pivot_row);
        let (upper, lower) = a.split_at_mut(col + 1);
        let pivot = &upper[col];
        for (offset, row) in lower.iter_mut().enumerate() {
            let factor = row[col] / pivot[col];
            for (x, p) in row[col..].iter_mut().zip(&pivot[col..]) {
                *x -= factor * p;
            }
            b[col + 1 + offset] -= factor * b[col];
        }
    }
    let mut x = vec![0.0; n];
    for row in (0..n).rev() {
        let tail: f64 = (row + 1..n).map(|k| a[row][k] * x[k]).sum();
        x[row] = (b[row] - tail) / a[row][row];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solve_small_systems() {
        let x = solve(vec![vec![2.0, 1.0], vec![1.0, 3.0]], vec![3.0, 5.0]).unwrap();
        assert!((x[0] - 0.8).abs() < 1e-15 && (x[1] - 1.4).abs() < 1e-15);
        assert_eq!(
            solve(vec![vec![1.0, 1.0], vec![1.0, 1.0]], vec![1.0, 1.0]),
            None
        );
    }
}
