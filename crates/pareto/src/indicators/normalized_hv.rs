//! Normalised hypervolume: the one normalisation rule of the workspace (`algorithms.md` §6 and
//! §6.7; the protocol of the paper's HV comparison).
//!
//! A front is rescaled by an ideal point `z*` (component-wise minimum) and a nadir point
//! `z^nad` (component-wise maximum) of a **reference set** — the final front itself (the
//! convergence curve), the union of every run's front (`plan --compare`) or the true front
//! (`bench` / lab campaigns):
//!
//! `F̂_k = (f_k − z*_k) / (z^nad_k − z*_k)`, and where the range is zero, `F̂_k = f_k − z*_k`
//! (the range is taken as 1).
//!
//! The zero-range rule keeps a point that is worse than the reference set in a degenerate
//! objective worse after scaling (mapping it to 0 would hide that); for points of the reference
//! set itself it gives 0, as [`crate::decision::normalize_front`] needs. The hypervolume is then
//! [`crate::indicators::hypervolume`] with the reference point [`REFERENCE_POINT`] = 1.1 in
//! every objective; an empty set (or an empty reference set) has hypervolume 0.

use crate::indicators::hypervolume;

/// The reference point coordinate of a normalised hypervolume, in every objective.
pub const REFERENCE_POINT: f64 = 1.1;

/// Ideal and nadir points of a reference set, and the rescaling they define (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Normalization {
    /// Component-wise minimum of the reference set.
    pub ideal: Vec<f64>,
    /// Component-wise maximum of the reference set.
    pub nadir: Vec<f64>,
}

impl Normalization {
    /// The normalisation by `reference`'s ideal and nadir points; `None` for an empty set.
    ///
    /// ```
    /// use pareto::indicators::Normalization;
    /// let n = Normalization::of(&[[0.0, 3.0], [2.0, 3.0]]).unwrap();
    /// assert_eq!(n.apply(&[1.0, 3.0]), vec![0.5, 0.0]);
    /// // zero range in the second objective: the range is taken as 1
    /// assert_eq!(n.apply(&[1.0, 4.5]), vec![0.5, 1.5]);
    /// ```
    pub fn of<P: AsRef<[f64]>>(reference: &[P]) -> Option<Self> {
        if reference.is_empty() {
            return None;
        }
        let (ideal, nadir) = crate::decision::ideal_nadir(reference);
        Some(Self { ideal, nadir })
    }

    /// Objective `k` of a value rescaled (module docs; a zero range is taken as 1).
    pub fn scale(&self, k: usize, v: f64) -> f64 {
        let range = self.nadir[k] - self.ideal[k];
        if range > 0.0 {
            (v - self.ideal[k]) / range
        } else {
            v - self.ideal[k]
        }
    }

    /// One point rescaled; objectives beyond the reference set's count are dropped.
    pub fn apply(&self, p: &[f64]) -> Vec<f64> {
        p.iter()
            .take(self.ideal.len())
            .enumerate()
            .map(|(k, &v)| self.scale(k, v))
            .collect()
    }

    /// Every point rescaled.
    pub fn apply_all<P: AsRef<[f64]>>(&self, points: &[P]) -> Vec<Vec<f64>> {
        points.iter().map(|p| self.apply(p.as_ref())).collect()
    }

    /// Hypervolume of the rescaled `points` with the reference point 1.1 in every objective
    /// (0 for no point; `NaN` for invalid input, as [`hypervolume()`] documents).
    pub fn hypervolume<P: AsRef<[f64]>>(&self, points: &[P]) -> f64 {
        if points.is_empty() {
            return 0.0;
        }
        let scaled = self.apply_all(points);
        hypervolume(&scaled, &vec![REFERENCE_POINT; self.ideal.len()])
    }
}

/// Hypervolume of `set` normalised by the ideal and nadir points of `reference` (module docs):
/// 0 when either is empty.
///
/// ```
/// // Reference front (0, 1), (1, 0): each point covers 1.1 × 0.1 of the box; the union is
/// // 1.1² − 1 = 0.21.
/// let front = [[0.0, 1.0], [1.0, 0.0]];
/// let hv = pareto::indicators::normalized_hypervolume(&front, &front);
/// assert!((hv - 0.21).abs() < 1e-12);
/// ```
pub fn normalized_hypervolume<P: AsRef<[f64]>, Q: AsRef<[f64]>>(set: &[P], reference: &[Q]) -> f64 {
    Normalization::of(reference).map_or(0.0, |n| n.hypervolume(set))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_range_takes_the_range_as_one_and_keeps_worse_points_worse() {
        // Reference set degenerate in objective 2 (always 5).
        let reference = [[0.0, 5.0], [1.0, 5.0]];
        let n = Normalization::of(&reference).unwrap();
        assert_eq!(n.apply(&[0.5, 5.0]), vec![0.5, 0.0]);
        assert_eq!(n.apply(&[0.5, 5.2]), vec![0.5, 0.20000000000000018]);
        // (0, 0) and (1, 0) scaled: dominated region of the box [0,1.1]² minus nothing above
        // (0, 0): 1.1 · 1.1.
        let on = normalized_hypervolume(&reference, &reference);
        assert!((on - 1.21).abs() < 1e-12, "{on}");
        // A point 0.2 worse in the degenerate objective covers less.
        let worse = normalized_hypervolume(&[[0.0, 5.2]], &reference);
        assert!((worse - 1.1 * 0.9).abs() < 1e-12, "{worse}");
    }

    #[test]
    fn empty_sets_have_zero_hypervolume() {
        let empty: [[f64; 2]; 0] = [];
        assert_eq!(normalized_hypervolume(&empty, &[[0.0, 1.0]]), 0.0);
        assert_eq!(normalized_hypervolume(&[[0.0, 1.0]], &empty), 0.0);
        assert!(Normalization::of(&empty).is_none());
    }

    #[test]
    fn points_beyond_the_reference_point_add_nothing() {
        let reference = [[0.0, 1.0], [1.0, 0.0]];
        assert_eq!(normalized_hypervolume(&[[2.0, 2.0]], &reference), 0.0);
    }
}
