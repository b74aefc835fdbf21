//! Exact 2-D hypervolume by a staircase sweep (`algorithms.md` §6.5, M = 2).
//!
//! Sort by `f1` ascending (ties by `f2` ascending), then sweep: a point whose
//! `f2` is below the lowest `f2` seen so far adds the rectangle
//! `(r1 − f1) · (f2_best − f2)`; any other point is weakly dominated and adds
//! nothing. Dominated points and duplicates therefore need no filtering.
//! Every term is non-negative, so the sum has no cancellation.
//! Time `O(n log n)`, memory `O(n)`.

/// HV of `points` (row-major, 2 values a row), every row strictly
/// dominating `r`.
pub(crate) fn hv2d(points: &[f64], r: &[f64]) -> f64 {
    let mut rows: Vec<[f64; 2]> = points.chunks_exact(2).map(|p| [p[0], p[1]]).collect();
    rows.sort_unstable_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let mut best_f2 = r[1];
    let mut area = 0.0;
    for [f1, f2] in rows {
        if f2 < best_f2 {
            area += (r[0] - f1) * (best_f2 - f2);
            best_f2 = f2;
        }
    }
    area
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn staircase_by_hand() {
        // (1,3), (2,2), (3,1) against r = (4,4): 3 + 2 + 1 = 6
        let p = [2.0, 2.0, 1.0, 3.0, 3.0, 1.0];
        assert_eq!(hv2d(&p, &[4.0, 4.0]), 6.0);
        // a dominated point and a duplicate change nothing
        let p = [2.0, 2.0, 1.0, 3.0, 3.0, 1.0, 2.5, 2.5, 2.0, 2.0];
        assert_eq!(hv2d(&p, &[4.0, 4.0]), 6.0);
        // ties in f1: only the lower f2 counts
        let p = [1.0, 3.0, 1.0, 2.0];
        assert_eq!(hv2d(&p, &[4.0, 4.0]), 6.0);
    }
}
