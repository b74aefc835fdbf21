//! Exact 3-D hypervolume by the dimension sweep of Beume, Fonseca,
//! López-Ibáñez, Paquete, Vahrenhold, "On the complexity of computing the
//! hypervolume indicator", IEEE TEVC 13(5):1075–1082, 2009
//! (`algorithms.md` §6.5, M = 3).
//!
//! Points are visited in ascending `f3`. A balanced search tree
//! ([`TreeStairs`]: a `BTreeMap` keyed by `f1` under IEEE total order) holds
//! the 2-D staircase
//! of the `(f1, f2)` projections seen so far — `f1` ascending, `f2` strictly
//! descending — together with the area it dominates inside `[·, r1] × [·, r2]`.
//! Between two consecutive `f3` values the swept volume grows by
//! `area · Δf3`. Inserting a point costs one predecessor query (is it
//! weakly dominated in projection? then skip it), removes the staircase
//! points it dominates (each point is removed at most once) and adds the
//! area between the old staircase and the new point, segment by segment.
//! Area only ever grows and every added term is non-negative, so there is no
//! cancellation. Dominated points and duplicates need no pre-filtering.
//! Time `O(n log n)` (optimal), memory `O(n)`.

use std::cmp::Ordering;
use std::collections::BTreeMap;

/// `f64` under IEEE 754 total order, with `−0.0` folded into `+0.0` so that
/// numerically equal keys are equal keys. NaN never reaches the tree
/// (inputs are validated finite).
#[derive(Debug, Clone, Copy)]
struct Key(f64);

impl Key {
    fn new(x: f64) -> Self {
        Key(x + 0.0)
    }
}

impl PartialEq for Key {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Key {}
impl PartialOrd for Key {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Key {
    fn cmp(&self, other: &Self) -> Ordering {
        self.0.total_cmp(&other.0)
    }
}

/// The 2-D staircase of a dimension sweep: the non-dominated `(f1, f2)`
/// projections inserted so far and the area they dominate below `(r1, r2)`.
pub(crate) trait Staircase {
    /// An empty staircase bounded by `(r1, r2)`.
    fn bounded_by(r1: f64, r2: f64) -> Self;
    /// Empties the staircase, keeping its bound and its allocation.
    fn clear(&mut self);
    /// Inserts `(x, y)` (both below the bound) and returns the area it adds:
    /// 0 when a staircase point weakly dominates it.
    fn insert(&mut self, x: f64, y: f64) -> f64;
    /// Replaces the content by `points`, already a staircase (`f1`
    /// ascending, `f2` strictly descending), and returns its area.
    fn load_sorted(&mut self, points: &[[f64; 2]]) -> f64 {
        self.clear();
        points.iter().map(|&[x, y]| self.insert(x, y)).sum()
    }
}

/// Balanced-tree staircase: `O(log n)` per query, amortised `O(log n)` per
/// removal. Used for the 3-D sweep and for large 4-D contribution sweeps.
#[derive(Debug)]
pub(crate) struct TreeStairs {
    front: BTreeMap<Key, f64>,
    dominated: Vec<Key>,
    r: [f64; 2],
}

impl Staircase for TreeStairs {
    fn bounded_by(r1: f64, r2: f64) -> Self {
        Self {
            front: BTreeMap::new(),
            dominated: Vec::new(),
            r: [r1, r2],
        }
    }

    fn clear(&mut self) {
        self.front.clear();
    }

    fn insert(&mut self, x: f64, y: f64) -> f64 {
        let key = Key::new(x);
        // The staircase point with the largest f1 ≤ x has the smallest f2
        // among all with f1 ≤ x: it alone decides weak dominance.
        if let Some((_, &y_left)) = self.front.range(..=key).next_back() {
            if y_left <= y {
                return 0.0;
            }
        }
        let mut ceiling = self
            .front
            .range(..key)
            .next_back()
            .map_or(self.r[1], |(_, &yl)| yl);
        let mut from_x = x;
        let mut added = 0.0;
        let mut closed = false;
        self.dominated.clear();
        for (k, &qy) in self.front.range(key..) {
            added += (k.0 - from_x) * (ceiling - y);
            if qy < y {
                closed = true;
                break;
            }
            self.dominated.push(*k);
            from_x = k.0;
            ceiling = qy;
        }
        if !closed {
            added += (self.r[0] - from_x) * (ceiling - y);
        }
        for k in &self.dominated {
            self.front.remove(k);
        }
        self.front.insert(key, y);
        added
    }
}

/// Sorted-vector staircase: binary search plus a memmove of the tail, i.e.
/// `O(n)` per insertion in the worst case but several times faster than the
/// tree for the few hundred points of a 4-D contribution.
#[derive(Debug)]
pub(crate) struct VecStairs {
    /// `f1` ascending, `f2` strictly descending.
    points: Vec<[f64; 2]>,
    r: [f64; 2],
}

impl Staircase for VecStairs {
    fn bounded_by(r1: f64, r2: f64) -> Self {
        Self {
            points: Vec::new(),
            r: [r1, r2],
        }
    }

    fn clear(&mut self) {
        self.points.clear();
    }

    fn load_sorted(&mut self, points: &[[f64; 2]]) -> f64 {
        self.points.clear();
        self.points.extend_from_slice(points);
        let next_x = points.iter().skip(1).map(|q| q[0]).chain([self.r[0]]);
        points
            .iter()
            .zip(next_x)
            .map(|(q, x_next)| (x_next - q[0]) * (self.r[1] - q[1]))
            .sum()
    }

    fn insert(&mut self, x: f64, y: f64) -> f64 {
        let pts = &mut self.points;
        let start = pts.partition_point(|q| q[0] < x);
        // weak dominance is decided by the point with the largest f1 ≤ x:
        // pts[start] when its f1 equals x, else pts[start − 1]
        let left = match pts.get(start) {
            Some(q) if q[0] == x => Some(q),
            _ => start.checked_sub(1).map(|i| &pts[i]),
        };
        if left.is_some_and(|q| q[1] <= y) {
            return 0.0;
        }
        let mut ceiling = if start > 0 {
            pts[start - 1][1]
        } else {
            self.r[1]
        };
        let mut from_x = x;
        let mut added = 0.0;
        let mut end = start;
        while let Some(q) = pts.get(end) {
            added += (q[0] - from_x) * (ceiling - y);
            if q[1] < y {
                break;
            }
            from_x = q[0];
            ceiling = q[1];
            end += 1;
        }
        if end == pts.len() {
            added += (self.r[0] - from_x) * (ceiling - y);
        }
        if end > start {
            pts[start] = [x, y];
            pts.drain(start + 1..end);
        } else {
            pts.insert(start, [x, y]);
        }
        added
    }
}

/// HV of `points` (row-major, 3 values a row), every row strictly
/// dominating `r`.
pub(crate) fn hv3d(points: &[f64], r: &[f64]) -> f64 {
    let mut rows: Vec<[f64; 3]> = points.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect();
    rows.sort_unstable_by(|a, b| a[2].total_cmp(&b[2]));
    let mut stairs = TreeStairs::bounded_by(r[0], r[1]);
    let mut area = 0.0;
    let mut volume = 0.0;
    let mut last_f3 = match rows.first() {
        Some(p) => p[2],
        None => return 0.0,
    };
    for [x, y, z] in rows {
        volume += area * (z - last_f3);
        last_f3 = z;
        area += stairs.insert(x, y);
    }
    volume + area * (r[2] - last_f3)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_boxes_by_hand() {
        // three axis points of the unit cube corner against r = (1,1,1)
        let p = [0.0, 0.5, 0.5, 0.5, 0.0, 0.5, 0.5, 0.5, 0.0];
        // union of three boxes of volume 0.25 each, pairwise overlaps 0.125,
        // triple overlap 0.125: 0.75 − 0.375 + 0.125 = 0.5
        assert_eq!(hv3d(&p, &[1.0, 1.0, 1.0]), 0.5);
    }

    #[test]
    fn tree_and_vector_staircases_agree() {
        let mut tree = TreeStairs::bounded_by(1.0, 1.0);
        let mut vec = VecStairs::bounded_by(1.0, 1.0);
        for i in 0..200u32 {
            // a deterministic scatter on a 1/16 grid: many ties and repeats
            let x = f64::from((i * 7) % 16) / 16.0;
            let y = f64::from((i * 11 + 3) % 16) / 16.0;
            assert_eq!(tree.insert(x, y), vec.insert(x, y), "point {i}");
        }
        assert_eq!(vec.insert(0.0, 0.0), tree.insert(0.0, 0.0));
        assert_eq!(vec.points, vec![[0.0, 0.0]]);
        let stairs = [[0.25, 0.75], [0.5, 0.5], [0.75, 0.25]];
        // 0.25·0.25 + 0.25·0.5 + 0.25·0.75
        assert_eq!(vec.load_sorted(&stairs), 0.375);
        assert_eq!(tree.load_sorted(&stairs), 0.375);
        assert_eq!(vec.insert(0.5, 0.5), 0.0);
    }

    #[test]
    fn dominated_duplicate_and_signed_zero() {
        let base = [0.2, 0.6, 0.3, 0.6, 0.2, 0.4];
        let hv = hv3d(&base, &[1.0, 1.0, 1.0]);
        let mut more = base.to_vec();
        more.extend_from_slice(&[0.2, 0.6, 0.3, 0.7, 0.7, 0.7, 0.6, 0.2, 0.4]);
        assert_eq!(hv3d(&more, &[1.0, 1.0, 1.0]), hv);
        // −0.0 and +0.0 are the same f1
        let a = hv3d(&[0.0, 0.5, 0.5, -0.0, 0.4, 0.6], &[1.0, 1.0, 1.0]);
        let b = hv3d(&[0.0, 0.5, 0.5, 0.0, 0.4, 0.6], &[1.0, 1.0, 1.0]);
        assert_eq!(a, b);
    }
}
