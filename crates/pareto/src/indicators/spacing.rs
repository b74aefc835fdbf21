//! Spacing (Schott 1995, MSc thesis, MIT; `algorithms.md` §6.4).
//!
//! `d_i = min_{j ≠ i} Σ_k |a_ik − a_jk|` (Manhattan; a duplicate gives
//! `d_i = 0`), `d̄ = mean(d_i)`, and
//! - [`spacing`]: `sqrt(Σ_i (d_i − d̄)² / (|A| − 1))` (Schott; PlatEMO);
//! - [`spacing_n`]: the same with divisor `|A|` (pymoo `SpacingIndicator`).
//!
//! Both are undefined (`None`) for fewer than 2 points. Memory `O(|A| · M)`.
//!
//! The nearest neighbours are found by one k-d tree over the front ([`crate::kd_tree`]):
//! `O(|A| log |A|)` for fronts of a few objectives whatever their shape, also when many points
//! share a first objective (the sorted scan before it was `O(|A|²)` there; an all-pairs scan
//! before that took days for 11 M points). The minimum is the one a full scan finds, bit for
//! bit: the same distances are compared, only fewer of them, and a box's bound never exceeds
//! the computed distance of a point inside it (`|x − y| = |y − x|` exactly).

use crate::error::{IndicatorError, PointSetRole};
use crate::kd_tree::{KdTree, Manhattan};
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
    let tree = KdTree::new(&flat, m);
    // queried in tree order (neighbours in space one after another: the cache is reused);
    // every answer is exact, so the order changes no bit
    let mut nearest = vec![f64::INFINITY; flat.len() / m];
    for &i in tree.order() {
        nearest[i] = tree
            .nearest::<Manhattan>(&flat[i * m..i * m + m], Some(i))
            .0;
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

#[cfg(test)]
mod pruning_tests {
    use super::nearest_manhattan;

    /// The all-pairs scan the pruned one replaced.
    fn naive(front: &[Vec<f64>]) -> Vec<f64> {
        let n = front.len();
        let mut nearest = vec![f64::INFINITY; n];
        for i in 0..n {
            for j in i + 1..n {
                let d: f64 = front[i]
                    .iter()
                    .zip(&front[j])
                    .map(|(x, y)| (x - y).abs())
                    .sum();
                nearest[i] = nearest[i].min(d);
                nearest[j] = nearest[j].min(d);
            }
        }
        nearest
    }

    #[test]
    fn pruned_nearest_distances_equal_the_full_scan_bit_for_bit() {
        // splitmix64: a fixed, dependency-free sequence.
        let mut state = 15u64;
        let mut next = move || {
            state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^ (z >> 31)
        };
        for trial in 0..300 {
            let n = 2 + (next() % 120) as usize;
            let m = 1 + (next() % 4) as usize;
            // Coarse grids give ties and duplicates; wide ranges give rounding.
            let (grid, scale) = [(0.0, 1.0), (0.25, 1.0), (0.0, 1e6), (1e-3, 1e-6)][trial % 4];
            let front: Vec<Vec<f64>> = (0..n)
                .map(|_| {
                    (0..m)
                        .map(|_| {
                            let v =
                                ((next() >> 11) as f64 / (1u64 << 53) as f64 * 6.0 - 3.0) * scale;
                            if grid > 0.0 {
                                (v / grid).round() * grid
                            } else {
                                v
                            }
                        })
                        .collect()
                })
                .collect();
            let fast = nearest_manhattan("Spacing", &front).unwrap();
            let slow = naive(&front);
            let same = fast
                .iter()
                .zip(&slow)
                .all(|(a, b)| a.to_bits() == b.to_bits());
            assert!(same, "trial {trial}: {fast:?} vs {slow:?}");
        }
    }
}
