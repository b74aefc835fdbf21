//! Nearest-point kernels shared by IGD, IGD+, GD and GD+ (`algorithms.md`
//! §6.1–6.3).
//!
//! For every row `o` of an "outer" set the kernel returns the smallest squared
//! distance to a row `i` of an "inner" set: a k-d tree over the inner set
//! ([`crate::kd_tree`], median splits, box lower bounds), one exact query per outer row —
//! `O((|outer| + |inner|) log |inner|)` on fronts and reference sets of a few objectives,
//! whatever their shape (the sorted-first-coordinate scan it replaced was `O(|outer| ·
//! |inner|)` when many points share a first coordinate). The square root is taken once per
//! outer row, after the minimum: `sqrt` is monotone and correctly rounded, so `sqrt(min d²)
//! = min sqrt(d²)` exactly. The minimum is the value a full scan finds, bit for bit (the
//! tree's bounds never exceed a computed distance; see its module).

use crate::error::{IndicatorError, PointSetRole};
use crate::kd_tree::{BoxMetric, KdTree, PlusInnerOverOuter, PlusOuterOverInner, SquaredEuclidean};
use crate::points::{check_set, flatten};

/// Over which set an indicator averages the nearest distances.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Over {
    /// Each reference point's distance to the front (IGD, IGD+): an empty reference set is an
    /// error, an empty front is infinitely far (`+∞` for every point).
    Reference,
    /// Each front point's distance to the reference set (GD, GD+): an empty front is an error
    /// (the mean is undefined), an empty reference set is infinitely far.
    Front,
}

/// Validates `front` and `reference` for the indicator `name` (same objective count, finite
/// values, the averaged set non-empty) and returns the squared nearest distance of each point
/// of the set `over` to the other set, in that set's order.
pub(crate) fn checked_nearest_squared<A: AsRef<[f64]>, Z: AsRef<[f64]>>(
    name: &'static str,
    front: &[A],
    reference: &[Z],
    over: Over,
    metric: Metric,
) -> Result<Vec<f64>, IndicatorError> {
    let mut dim = None;
    check_set(name, PointSetRole::Front, front, &mut dim)?;
    check_set(name, PointSetRole::ReferenceSet, reference, &mut dim)?;
    let (empty, role) = match over {
        Over::Reference => (reference.is_empty(), PointSetRole::ReferenceSet),
        Over::Front => (front.is_empty(), PointSetRole::Front),
    };
    if empty {
        return Err(IndicatorError::EmptySet {
            indicator: name,
            role,
        });
    }
    let m = dim.unwrap_or_default();
    Ok(match over {
        Over::Reference => nearest_squared(reference, &flatten(front, m), m, metric),
        Over::Front => nearest_squared(front, &flatten(reference, m), m, metric),
    })
}

/// Which distance the kernel minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Metric {
    /// `‖o − i‖²`.
    Euclidean,
    /// `Σ_k max(i_k − o_k, 0)²`: the IGD+ `d⁺(z = o, a = i)` (outer = reference).
    PlusInnerOverOuter,
    /// `Σ_k max(o_k − i_k, 0)²`: the GD+ `d⁺(z = i, a = o)` (outer = front).
    PlusOuterOverInner,
}

/// Smallest squared distance from each outer row to the inner set
/// (`+∞` when the inner set is empty), in outer order: one k-d tree over the inner set
/// ([`crate::kd_tree`]), one exact query per outer row.
pub(crate) fn nearest_squared<O: AsRef<[f64]>>(
    outer: &[O],
    inner: &[f64],
    m: usize,
    metric: Metric,
) -> Vec<f64> {
    let tree = KdTree::new(inner, m);
    match metric {
        Metric::Euclidean => query_all::<O, SquaredEuclidean>(&tree, outer),
        Metric::PlusInnerOverOuter => query_all::<O, PlusInnerOverOuter>(&tree, outer),
        Metric::PlusOuterOverInner => query_all::<O, PlusOuterOverInner>(&tree, outer),
    }
}

/// Outer sets at least this large are queried in spatial order.
const SPATIAL_ORDER_MIN: usize = 4096;

/// One query per outer row, results in outer order. Large outer sets are visited in the
/// order of a k-d tree over them, so that consecutive queries descend the same paths of
/// `tree` (IGD on 10⁶ random-order points: 27 s → 12 s, one measurement each on a loaded
/// 2-core machine, `examples/large_front_timing.rs`); every answer is exact, so the
/// order of the queries does not change a bit of the result.
fn query_all<O: AsRef<[f64]>, D: BoxMetric>(tree: &KdTree, outer: &[O]) -> Vec<f64> {
    if outer.len() < SPATIAL_ORDER_MIN {
        return outer
            .iter()
            .map(|o| tree.nearest::<D>(o.as_ref(), None).0)
            .collect();
    }
    let m = outer[0].as_ref().len();
    let flat: Vec<f64> = outer
        .iter()
        .flat_map(|o| o.as_ref().iter().copied())
        .collect();
    let mut nearest = vec![f64::INFINITY; outer.len()];
    for &i in KdTree::new(&flat, m).order() {
        nearest[i] = tree.nearest::<D>(&flat[i * m..i * m + m], None).0;
    }
    nearest
}

/// The full scan the tree is tested against.
#[cfg(test)]
fn scan<O: AsRef<[f64]>, const M: usize, F: Fn(f64, f64) -> f64>(
    outer: &[O],
    inner: &[f64],
    term: F,
) -> Vec<f64> {
    outer
        .iter()
        .map(|o| {
            let o = o.as_ref();
            let mut best = f64::INFINITY;
            for i in inner.chunks_exact(M) {
                let mut s = 0.0;
                for k in 0..M {
                    s += term(o[k], i[k]);
                }
                if s < best {
                    best = s;
                }
            }
            best
        })
        .collect()
}

/// `Σ_rows sqrt(d²)` in row order (sequential, as moocore sums).
pub(crate) fn sum_sqrt(squared: &[f64]) -> f64 {
    squared.iter().map(|d2| d2.sqrt()).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pruned_scan_equals_full_scan() {
        // A deterministic scatter with ties in the first coordinate.
        let inner: Vec<f64> = (0..60)
            .flat_map(|i| {
                let t = i as f64;
                [
                    ((t * 7.3) % 5.0).floor() * 0.25,
                    (t * 3.1).sin(),
                    (t * 1.7).cos(),
                ]
            })
            .collect();
        let outer: Vec<Vec<f64>> = (0..40)
            .map(|j| {
                let t = j as f64;
                vec![(t * 0.37).sin() * 1.5, (t * 0.91).cos(), (t * 0.13).sin()]
            })
            .collect();
        let pruned = nearest_squared(&outer, &inner, 3, Metric::Euclidean);
        let full = scan::<_, 3, _>(&outer, &inner, |o, i| (i - o) * (i - o));
        assert_eq!(pruned, full);
        let pruned = nearest_squared(&outer, &inner, 3, Metric::PlusInnerOverOuter);
        let full = scan::<_, 3, _>(&outer, &inner, |o, i| (i - o).max(0.0).powi(2));
        assert_eq!(pruned, full);
        let pruned = nearest_squared(&outer, &inner, 3, Metric::PlusOuterOverInner);
        let full = scan::<_, 3, _>(&outer, &inner, |o, i| (o - i).max(0.0).powi(2));
        assert_eq!(pruned, full);
    }

    #[test]
    fn large_outer_sets_queried_in_spatial_order_equal_the_full_scan() {
        // above SPATIAL_ORDER_MIN: the queries run in the order of a tree over them
        let n = SPATIAL_ORDER_MIN + 904;
        let inner: Vec<f64> = (0..300)
            .flat_map(|i| {
                let t = i as f64;
                [(t * 0.731).sin(), (t * 0.377).cos()]
            })
            .collect();
        let outer: Vec<[f64; 2]> = (0..n)
            .map(|j| {
                let t = j as f64;
                [(t * 1.913).sin() * 1.2, (t * 0.0071).cos()]
            })
            .collect();
        assert_eq!(
            nearest_squared(&outer, &inner, 2, Metric::Euclidean),
            scan::<_, 2, _>(&outer, &inner, |o, i| (i - o) * (i - o))
        );
        assert_eq!(
            nearest_squared(&outer, &inner, 2, Metric::PlusOuterOverInner),
            scan::<_, 2, _>(&outer, &inner, |o, i| (o - i).max(0.0).powi(2))
        );
    }

    #[test]
    fn empty_inner_gives_infinity() {
        let outer = vec![vec![0.0, 0.0]];
        for metric in [
            Metric::Euclidean,
            Metric::PlusInnerOverOuter,
            Metric::PlusOuterOverInner,
        ] {
            assert_eq!(nearest_squared(&outer, &[], 2, metric), vec![f64::INFINITY]);
        }
    }

    #[test]
    fn plus_metrics_only_count_worse_coordinates() {
        let outer = vec![vec![1.0, 1.0]];
        // inner point (2, 0): worse than outer by 1 in objective 0 only.
        let inner = [2.0, 0.0];
        assert_eq!(
            nearest_squared(&outer, &inner, 2, Metric::PlusInnerOverOuter),
            vec![1.0]
        );
        assert_eq!(
            nearest_squared(&outer, &inner, 2, Metric::PlusOuterOverInner),
            vec![1.0]
        );
        let inner = [0.0, 0.0];
        assert_eq!(
            nearest_squared(&outer, &inner, 2, Metric::PlusInnerOverOuter),
            vec![0.0]
        );
        assert_eq!(
            nearest_squared(&outer, &inner, 2, Metric::PlusOuterOverInner),
            vec![2.0]
        );
        // dimension 7 takes the dynamic path
        let outer = vec![vec![0.0; 7]];
        let inner = [1.0; 7];
        assert_eq!(
            nearest_squared(&outer, &inner, 7, Metric::Euclidean),
            vec![7.0]
        );
        assert_eq!(
            nearest_squared(&outer, &inner, 7, Metric::PlusOuterOverInner),
            vec![0.0]
        );
    }
}
