//! A k-d tree for exact nearest-point queries under the distances of IGD, IGD+, GD, GD+
//! (`algorithms.md` §6.1–6.3) and spacing (§6.4), so those indicators stay near
//! `O(n log n)` on large inputs whatever their shape (issue #15: "every command whose cost
//! grows faster than linearly has an algorithm that keeps it near `n log n`").
//!
//! Build: the points are split recursively at the median of the coordinate with the widest
//! spread (Friedman, Bentley & Finkel 1977), down to leaves of at most [`LEAF`] points;
//! every node keeps its bounding box. A set of identical points is one leaf (no split can
//! separate them). `O(n log n · m)` time, `O(n · m)` memory.
//!
//! Query: depth first, nearer child first, a subtree skipped when its box's lower bound is
//! not below the best distance found. The lower bound of a box is computed with the same
//! floating-point operations, in the same order, as the point distance, on coordinates that
//! are never nearer than any point in the box; rounding is monotone (`fl(a − b)`, squaring
//! and `fl(a + b)` of non-negative terms never decrease when an operand grows), so a box's
//! computed bound never exceeds the computed distance of any point inside it. A skipped
//! subtree therefore holds no point strictly nearer than the best, and the minimum returned
//! is the value a full scan returns, bit for bit (the tests compare with one).

/// Largest number of points in a leaf.
const LEAF: usize = 8;

/// The distance a query minimises, with a lower bound over a box.
pub(crate) trait BoxMetric {
    /// One coordinate's term of the distance from query `o` to point `i` (non-negative).
    fn term(o: f64, i: f64) -> f64;
    /// A lower bound of [`BoxMetric::term`] over `i ∈ [lo, hi]`.
    fn box_term(o: f64, lo: f64, hi: f64) -> f64;
}

/// `‖o − i‖²`.
pub(crate) struct SquaredEuclidean;
/// `Σ_k max(i_k − o_k, 0)²`: IGD+'s `d⁺` with the tree holding the solutions.
pub(crate) struct PlusInnerOverOuter;
/// `Σ_k max(o_k − i_k, 0)²`: GD+'s `d⁺` with the tree holding the reference set.
pub(crate) struct PlusOuterOverInner;
/// `Σ_k |o_k − i_k|` (spacing).
pub(crate) struct Manhattan;

/// `o`'s distance to the nearest end of `[lo, hi]`, 0 inside (computed as `lo − o` or
/// `o − hi`, the same subtraction a point at that end gives).
fn gap(o: f64, lo: f64, hi: f64) -> f64 {
    if o < lo {
        lo - o
    } else if o > hi {
        o - hi
    } else {
        0.0
    }
}

impl BoxMetric for SquaredEuclidean {
    #[inline(always)]
    fn term(o: f64, i: f64) -> f64 {
        (i - o) * (i - o)
    }
    #[inline(always)]
    fn box_term(o: f64, lo: f64, hi: f64) -> f64 {
        let g = gap(o, lo, hi);
        g * g
    }
}

impl BoxMetric for PlusInnerOverOuter {
    #[inline(always)]
    fn term(o: f64, i: f64) -> f64 {
        let d = (i - o).max(0.0);
        d * d
    }
    #[inline(always)]
    fn box_term(o: f64, lo: f64, _hi: f64) -> f64 {
        Self::term(o, lo)
    }
}

impl BoxMetric for PlusOuterOverInner {
    #[inline(always)]
    fn term(o: f64, i: f64) -> f64 {
        let d = (o - i).max(0.0);
        d * d
    }
    #[inline(always)]
    fn box_term(o: f64, _lo: f64, hi: f64) -> f64 {
        Self::term(o, hi)
    }
}

impl BoxMetric for Manhattan {
    #[inline(always)]
    fn term(o: f64, i: f64) -> f64 {
        (o - i).abs()
    }
    #[inline(always)]
    fn box_term(o: f64, lo: f64, hi: f64) -> f64 {
        gap(o, lo, hi)
    }
}

/// One node: the points `start..end` of [`KdTree::points`], its box, and its children
/// (`None` for a leaf).
#[derive(Debug)]
struct Node {
    start: usize,
    end: usize,
    children: Option<(usize, usize)>,
    /// A leaf whose points are all identical: one distance stands for all.
    identical: bool,
}

/// A k-d tree over `n` points of `m` coordinates.
#[derive(Debug)]
pub(crate) struct KdTree {
    m: usize,
    /// The points, row-major, in tree order.
    points: Vec<f64>,
    /// `original[slot]`: the index, in the input, of the point stored at `slot`.
    original: Vec<usize>,
    nodes: Vec<Node>,
    /// Per node: `m` lower corner values, then `m` upper corner values.
    boxes: Vec<f64>,
}

/// What one query visited (for the work tests).
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Visits {
    /// Point distances computed.
    pub points: usize,
}

impl KdTree {
    /// Builds the tree over `flat` (`n × m` values, row-major, `m ≥ 1`).
    pub(crate) fn new(flat: &[f64], m: usize) -> Self {
        assert!(m >= 1, "a k-d tree needs at least one coordinate");
        let n = flat.len() / m;
        let mut order: Vec<usize> = (0..n).collect();
        let mut tree = Self {
            m,
            points: Vec::new(),
            original: Vec::new(),
            nodes: Vec::with_capacity(2 * n / LEAF + 1),
            boxes: Vec::with_capacity((2 * n / LEAF + 1) * 2 * m),
        };
        if n > 0 {
            tree.build(flat, &mut order, 0, n);
        }
        tree.points = order
            .iter()
            .flat_map(|&i| flat[i * m..i * m + m].iter().copied())
            .collect();
        tree.original = order;
        tree
    }

    /// The input indices of the points in tree order: neighbours in space are near each
    /// other in this order, so queries made in it reuse the cache (same answers in any order).
    pub(crate) fn order(&self) -> &[usize] {
        &self.original
    }

    /// Adds the node over `order[start..end]` and returns its index.
    fn build(&mut self, flat: &[f64], order: &mut [usize], start: usize, end: usize) -> usize {
        let m = self.m;
        let node = self.nodes.len();
        let mut lo = vec![f64::INFINITY; m];
        let mut hi = vec![f64::NEG_INFINITY; m];
        for &i in &order[start..end] {
            for k in 0..m {
                let v = flat[i * m + k];
                lo[k] = lo[k].min(v);
                hi[k] = hi[k].max(v);
            }
        }
        let (split_dim, spread) =
            (0..m)
                .map(|k| (k, hi[k] - lo[k]))
                .fold(
                    (0, f64::NEG_INFINITY),
                    |best, c| {
                        if c.1 > best.1 {
                            c
                        } else {
                            best
                        }
                    },
                );
        self.boxes.extend_from_slice(&lo);
        self.boxes.extend_from_slice(&hi);
        self.nodes.push(Node {
            start,
            end,
            children: None,
            identical: spread <= 0.0,
        });
        // A leaf: few points, or all identical (a zero spread cannot be split).
        if end - start <= LEAF || spread <= 0.0 {
            return node;
        }
        let mid = start + (end - start) / 2;
        order[start..end].select_nth_unstable_by(mid - start, |&a, &b| {
            flat[a * m + split_dim].total_cmp(&flat[b * m + split_dim])
        });
        let left = self.build(flat, order, start, mid);
        let right = self.build(flat, order, mid, end);
        self.nodes[node].children = Some((left, right));
        node
    }

    /// The point-distance and box-bound sums, in coordinate order.
    #[inline(always)]
    fn distance<D: BoxMetric>(o: &[f64], i: &[f64]) -> f64 {
        let mut s = 0.0;
        for (&ok, &ik) in o.iter().zip(i) {
            s += D::term(ok, ik);
        }
        s
    }

    #[inline(always)]
    fn bound<D: BoxMetric>(&self, node: usize, o: &[f64]) -> f64 {
        let m = self.m;
        let b = &self.boxes[node * 2 * m..node * 2 * m + 2 * m];
        let mut s = 0.0;
        for k in 0..m {
            s += D::box_term(o[k], b[k], b[m + k]);
        }
        s
    }

    /// The smallest distance `D` from `o` to a point of the tree (`+∞` for an empty tree),
    /// leaving out the input point `exclude` (spacing's "other than itself"), with what the
    /// query visited.
    pub(crate) fn nearest<D: BoxMetric>(&self, o: &[f64], exclude: Option<usize>) -> (f64, Visits) {
        let mut best = f64::INFINITY;
        let mut visits = Visits::default();
        if !self.nodes.is_empty() {
            self.search::<D>(0, o, exclude, &mut best, &mut visits);
        }
        (best, visits)
    }

    fn search<D: BoxMetric>(
        &self,
        node: usize,
        o: &[f64],
        exclude: Option<usize>,
        best: &mut f64,
        visits: &mut Visits,
    ) {
        let m = self.m;
        match self.nodes[node].children {
            None => {
                let Node {
                    start,
                    end,
                    identical,
                    ..
                } = self.nodes[node];
                for slot in start..end {
                    if Some(self.original[slot]) == exclude {
                        continue;
                    }
                    visits.points += 1;
                    let d = Self::distance::<D>(o, &self.points[slot * m..slot * m + m]);
                    if d < *best {
                        *best = d;
                    }
                    // Identical points are equally far; nothing is nearer than 0.
                    if identical || *best == 0.0 {
                        break;
                    }
                }
            }
            Some((left, right)) => {
                let bl = self.bound::<D>(left, o);
                let br = self.bound::<D>(right, o);
                let (first, b_first, second, b_second) = if bl <= br {
                    (left, bl, right, br)
                } else {
                    (right, br, left, bl)
                };
                if b_first < *best {
                    self.search::<D>(first, o, exclude, best, visits);
                }
                if b_second < *best {
                    self.search::<D>(second, o, exclude, best, visits);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// splitmix64: a fixed, dependency-free sequence in [0, 1).
    fn sequence(seed: u64) -> impl FnMut() -> f64 {
        let mut state = seed;
        move || {
            state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^= z >> 31;
            (z >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    fn full_scan<D: BoxMetric>(flat: &[f64], m: usize, o: &[f64], exclude: Option<usize>) -> f64 {
        flat.chunks_exact(m)
            .enumerate()
            .filter(|(i, _)| Some(*i) != exclude)
            .map(|(_, p)| KdTree::distance::<D>(o, p))
            .fold(f64::INFINITY, f64::min)
    }

    fn check_all<D: BoxMetric>(seed: u64) {
        let mut next = sequence(seed);
        for trial in 0..200 {
            let n = (next() * 300.0) as usize;
            let m = 1 + (next() * 7.0) as usize;
            let (grid, scale) = [(0.0, 1.0), (0.25, 1.0), (0.0, 1e6), (1e-3, 1e-6)][trial % 4];
            let mut value = || {
                let v = (next() * 6.0 - 3.0) * scale;
                if grid > 0.0 {
                    (v / grid).round() * grid
                } else {
                    v
                }
            };
            let flat: Vec<f64> = (0..n * m).map(|_| value()).collect();
            let tree = KdTree::new(&flat, m);
            for q in 0..20 {
                let o: Vec<f64> = (0..m).map(|_| value()).collect();
                let (fast, _) = tree.nearest::<D>(&o, None);
                let slow = full_scan::<D>(&flat, m, &o, None);
                assert_eq!(fast.to_bits(), slow.to_bits(), "trial {trial} query {q}");
            }
            for (i, o) in flat.chunks_exact(m).enumerate().take(20) {
                let (fast, _) = tree.nearest::<D>(o, Some(i));
                let slow = full_scan::<D>(&flat, m, o, Some(i));
                assert_eq!(fast.to_bits(), slow.to_bits(), "trial {trial} self {i}");
            }
        }
    }

    #[test]
    fn every_metric_equals_the_full_scan_bit_for_bit() {
        check_all::<SquaredEuclidean>(1);
        check_all::<PlusInnerOverOuter>(2);
        check_all::<PlusOuterOverInner>(3);
        check_all::<Manhattan>(4);
    }

    #[test]
    fn an_empty_tree_is_infinitely_far() {
        let tree = KdTree::new(&[], 2);
        assert_eq!(
            tree.nearest::<SquaredEuclidean>(&[0.0, 0.0], None).0,
            f64::INFINITY
        );
        let tree = KdTree::new(&[1.0, 2.0], 2);
        assert_eq!(
            tree.nearest::<Manhattan>(&[1.0, 2.0], Some(0)).0,
            f64::INFINITY
        );
    }

    /// Shapes on which a scan sorted by the first coordinate visits every point (all points
    /// sharing their first coordinate, identical points): the tree visits a bounded number.
    #[test]
    fn degenerate_sets_are_searched_in_logarithmic_work() {
        let n = 20_000;
        let column: Vec<f64> = (0..n).flat_map(|i| [0.0, i as f64]).collect();
        let same: Vec<f64> = (0..n).flat_map(|_| [3.0, 4.0]).collect();
        for flat in [&column, &same] {
            let tree = KdTree::new(flat, 2);
            let mut worst = 0;
            for (i, o) in flat.chunks_exact(2).enumerate().step_by(97) {
                let (_, v) = tree.nearest::<Manhattan>(o, Some(i));
                worst = worst.max(v.points);
                let (_, v) = tree.nearest::<SquaredEuclidean>(&[o[0] + 0.5, o[1]], None);
                worst = worst.max(v.points);
            }
            assert!(worst <= 8 * LEAF, "a query visited {worst} of {n} points");
        }
    }
}
