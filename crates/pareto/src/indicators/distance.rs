//! Nearest-point kernels shared by IGD, IGD+, GD and GD+ (`algorithms.md`
//! §6.1–6.3).
//!
//! For every row `o` of an "outer" set the kernel returns the smallest squared
//! distance to a row `i` of an "inner" set, by a full scan: `O(|outer| ·
//! |inner| · M)` time, `O(|inner| · M)` extra memory (the inner set copied to a
//! flat buffer). The square root is taken once per outer row, after the
//! minimum: `sqrt` is monotone and correctly rounded, so `sqrt(min d²) = min
//! sqrt(d²)` exactly. The scans sort the inner set by its first coordinate:
//! the Euclidean one walks outwards from the nearest first coordinate,
//! stopping when the first-coordinate gap alone exceeds the best distance
//! found; the `d⁺` ones scan the side where that gap gives no bound and prune
//! the other side the same way. The minimum is the same value a full scan
//! finds (a minimum does not depend on the visiting order), only fewer rows
//! are visited.
//! Objective counts 1–6 are compiled with a constant dimension so the inner
//! loop unrolls.

use crate::error::{IndicatorError, PointSetRole};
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
/// (`+∞` when the inner set is empty), in outer order.
pub(crate) fn nearest_squared<O: AsRef<[f64]>>(
    outer: &[O],
    inner: &[f64],
    m: usize,
    metric: Metric,
) -> Vec<f64> {
    match m {
        1 => by_metric::<O, 1>(outer, inner, metric),
        2 => by_metric::<O, 2>(outer, inner, metric),
        3 => by_metric::<O, 3>(outer, inner, metric),
        4 => by_metric::<O, 4>(outer, inner, metric),
        5 => by_metric::<O, 5>(outer, inner, metric),
        6 => by_metric::<O, 6>(outer, inner, metric),
        _ => match metric {
            Metric::Euclidean => scan_dyn(outer, inner, m, |o, i| (i - o) * (i - o)),
            Metric::PlusInnerOverOuter => scan_dyn(outer, inner, m, |o, i| {
                let d = (i - o).max(0.0);
                d * d
            }),
            Metric::PlusOuterOverInner => scan_dyn(outer, inner, m, |o, i| {
                let d = (o - i).max(0.0);
                d * d
            }),
        },
    }
}

fn by_metric<O: AsRef<[f64]>, const M: usize>(
    outer: &[O],
    inner: &[f64],
    metric: Metric,
) -> Vec<f64> {
    match metric {
        Metric::Euclidean => euclidean_pruned::<O, M>(outer, inner),
        Metric::PlusInnerOverOuter => plus_pruned::<O, M>(outer, inner, true),
        Metric::PlusOuterOverInner => plus_pruned::<O, M>(outer, inner, false),
    }
}

/// `d⁺` nearest distance with one-sided pruning. `d⁺² ≥ max(g, 0)²` for the
/// first-coordinate gap `g` in the direction that counts (`i₀ − o₀` when the
/// inner point is the solution, `o₀ − i₀` when the outer one is), so with
/// the inner set sorted by its first coordinate every inner row on the
/// "better" side must be scanned, and the rows on the other side only until
/// the gap² reaches the best distance found.
fn plus_pruned<O: AsRef<[f64]>, const M: usize>(
    outer: &[O],
    inner: &[f64],
    inner_is_solution: bool,
) -> Vec<f64> {
    let mut rows: Vec<&[f64]> = inner.chunks_exact(M).collect();
    rows.sort_unstable_by(|a, b| a[0].total_cmp(&b[0]));
    let sorted: Vec<f64> = rows.iter().flat_map(|r| r.iter().copied()).collect();
    let firsts: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    let n = firsts.len();
    let term = |o: f64, i: f64| {
        let d = if inner_is_solution { i - o } else { o - i }.max(0.0);
        d * d
    };
    outer
        .iter()
        .map(|o| {
            let o: &[f64; M] = o
                .as_ref()
                .try_into()
                .expect("rows were validated to have M values");
            let mut best = f64::INFINITY;
            let visit = |j: usize, best: &mut f64| {
                let s = row_distance(o, &sorted[j * M..j * M + M], &term);
                if s < *best {
                    *best = s;
                }
            };
            if inner_is_solution {
                let split = firsts.partition_point(|&x| x <= o[0]);
                // rows with i₀ ≤ o₀ have lower bound 0; then rightwards
                for j in (0..split).rev() {
                    visit(j, &mut best);
                }
                for (j, &x) in firsts.iter().enumerate().skip(split) {
                    let g = x - o[0];
                    if g * g >= best {
                        break;
                    }
                    visit(j, &mut best);
                }
            } else {
                // rows with i₀ ≥ o₀ have lower bound 0; then leftwards
                let split = firsts.partition_point(|&x| x < o[0]);
                for j in split..n {
                    visit(j, &mut best);
                }
                for (j, &x) in firsts[..split].iter().enumerate().rev() {
                    let g = o[0] - x;
                    if g * g >= best {
                        break;
                    }
                    visit(j, &mut best);
                }
            }
            best
        })
        .collect()
}

#[inline(always)]
fn row_distance<const M: usize, F: Fn(f64, f64) -> f64>(o: &[f64; M], i: &[f64], term: &F) -> f64 {
    let mut s = 0.0;
    for k in 0..M {
        s += term(o[k], i[k]);
    }
    s
}

/// The full scan the pruned kernels are tested against.
#[cfg(test)]
fn scan<O: AsRef<[f64]>, const M: usize, F: Fn(f64, f64) -> f64>(
    outer: &[O],
    inner: &[f64],
    term: F,
) -> Vec<f64> {
    outer
        .iter()
        .map(|o| {
            let o: &[f64; M] = o
                .as_ref()
                .try_into()
                .expect("rows were validated to have M values");
            let mut best = f64::INFINITY;
            for i in inner.chunks_exact(M) {
                let s = row_distance(o, i, &term);
                if s < best {
                    best = s;
                }
            }
            best
        })
        .collect()
}

/// Euclidean nearest distance with the sorted-first-coordinate pruning
/// described in the module header.
fn euclidean_pruned<O: AsRef<[f64]>, const M: usize>(outer: &[O], inner: &[f64]) -> Vec<f64> {
    let mut rows: Vec<&[f64]> = inner.chunks_exact(M).collect();
    rows.sort_unstable_by(|a, b| a[0].total_cmp(&b[0]));
    let sorted: Vec<f64> = rows.iter().flat_map(|r| r.iter().copied()).collect();
    let firsts: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    let n = firsts.len();
    let term = |o: f64, i: f64| (i - o) * (i - o);
    outer
        .iter()
        .map(|o| {
            let o: &[f64; M] = o
                .as_ref()
                .try_into()
                .expect("rows were validated to have M values");
            let mut best = f64::INFINITY;
            let start = firsts.partition_point(|&x| x < o[0]);
            // Walk right from `start` and left from `start - 1`; each side
            // stops once its first-coordinate gap² alone is not below `best`.
            let mut hi = start;
            let mut lo = start;
            let mut hi_open = hi < n;
            let mut lo_open = lo > 0;
            while hi_open || lo_open {
                if hi_open {
                    let g = firsts[hi] - o[0];
                    if g * g >= best {
                        hi_open = false;
                    } else {
                        let s = row_distance(o, &sorted[hi * M..hi * M + M], &term);
                        if s < best {
                            best = s;
                        }
                        hi += 1;
                        hi_open = hi < n;
                    }
                }
                if lo_open {
                    let g = o[0] - firsts[lo - 1];
                    if g * g >= best {
                        lo_open = false;
                    } else {
                        let s = row_distance(o, &sorted[(lo - 1) * M..lo * M], &term);
                        if s < best {
                            best = s;
                        }
                        lo -= 1;
                        lo_open = lo > 0;
                    }
                }
            }
            best
        })
        .collect()
}

fn scan_dyn<O: AsRef<[f64]>, F: Fn(f64, f64) -> f64>(
    outer: &[O],
    inner: &[f64],
    m: usize,
    term: F,
) -> Vec<f64> {
    outer
        .iter()
        .map(|o| {
            let o = o.as_ref();
            let mut best = f64::INFINITY;
            for i in inner.chunks_exact(m) {
                let mut s = 0.0;
                for k in 0..m {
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
