//! Exact 4-D hypervolume by a dimension sweep over the fourth objective with
//! incremental 3-D contributions (the sweep structure of HV4D, Guerreiro &
//! Fonseca, "Computing and updating hypervolume contributions in up to four
//! dimensions", IEEE TEVC 22(3), 2018; `algorithms.md` §6.5, M = 4).
//!
//! Points are visited in ascending `f4` (ties: smaller `f1 + f2 + f3` first,
//! so a dominating point precedes those it dominates). Between two `f4` values
//! the volume grows by `HV3(S) · Δf4`, where `S` holds the non-dominated
//! `(f1, f2, f3)` projections seen so far, kept sorted by `f3`. Inserting a
//! point p adds its exclusive 3-D contribution to `HV3(S)`: the limit points
//! `max(p, q)`, `q ∈ S`, arrive already sorted by `f3` (the map is monotone),
//! so one 2-D staircase sweep over them ([`super::hv3d::Staircase`]) measures
//! the part of p's box they cover, slab by slab; the sweep stops as soon as a
//! limit point covers p's whole `(f1, f2)` box. Then the points of `S` that p
//! weakly dominates are dropped. Weakly dominated inputs and duplicates
//! contribute 0 and need no pre-filtering.
//!
//! Time `O(n · s · log s)` with the tree staircase, for `s = max |S| ≤ n`
//! (`O(n² log n)`); for `s` up to [`VEC_STAIRS_MAX`] a sorted-vector
//! staircase is used instead (`O(n · s²)` worst case, much smaller
//! constants). Memory `O(n)`. Guerreiro & Fonseca reach `O(n²)` with linked
//! lists and precomputed neighbours; this simpler version keeps the same
//! sweep.

use super::hv3d::{Staircase, TreeStairs, VecStairs};

/// Largest `|S|` for which the sorted-vector staircase is used.
pub(crate) const VEC_STAIRS_MAX: usize = 512;

/// HV of `points` (row-major, 4 values a row), every row strictly
/// dominating `r`.
pub(crate) fn hv4d(points: &[f64], r: &[f64]) -> f64 {
    sweep(&sweep_order(points), r, VEC_STAIRS_MAX)
}

/// The rows in sweep order: `f4` ascending, ties by `f1 + f2 + f3`
/// ascending, so that among points with equal `f4` a weakly dominating point
/// comes before the points it dominates, which are then rejected by one
/// scan. Sorted on precomputed integer keys (the limit sets of WFG are full
/// of `f4` ties, and comparing floats with a computed tie-break dominated
/// the sort).
fn sweep_order(points: &[f64]) -> Vec<[f64; 4]> {
    let mut keyed: Vec<(u128, [f64; 4])> = points
        .chunks_exact(4)
        .map(|p| {
            let key =
                (u128::from(order_bits(p[3])) << 64) | u128::from(order_bits(p[0] + p[1] + p[2]));
            (key, [p[0], p[1], p[2], p[3]])
        })
        .collect();
    keyed.sort_unstable_by_key(|&(key, _)| key);
    keyed.into_iter().map(|(_, row)| row).collect()
}

/// A `u64` whose unsigned order is the numeric order of finite `x`
/// (`−0.0` and `+0.0` map to the same key).
pub(crate) fn order_bits(x: f64) -> u64 {
    let bits = (x + 0.0).to_bits();
    if bits >> 63 == 1 {
        !bits
    } else {
        bits | (1 << 63)
    }
}

/// The sweep over rows sorted by `f4`, with the vector staircase used while
/// `|S| ≤ vec_max`.
pub(crate) fn sweep(rows: &[[f64; 4]], r: &[f64], vec_max: usize) -> f64 {
    let Some(first) = rows.first() else {
        return 0.0;
    };
    let mut last_f4 = first[3];
    // S twice: sorted by f3 (the sweep order of a contribution) and by f1
    // (to build the starting staircase without searching).
    let mut front: Vec<[f64; 3]> = Vec::new();
    let mut front_by_f1: Vec<[f64; 3]> = Vec::new();
    let mut base: Vec<[f64; 2]> = Vec::new();
    let mut hv3 = 0.0;
    let mut volume = 0.0;
    let mut vec_stairs = VecStairs::bounded_by(r[0], r[1]);
    let mut tree_stairs = TreeStairs::bounded_by(r[0], r[1]);
    for p in rows {
        volume += hv3 * (p[3] - last_f4);
        last_f4 = p[3];
        let p3 = [p[0], p[1], p[2]];
        let sets = Front {
            by_f3: &front,
            by_f1: &front_by_f1,
        };
        let added = if front.len() <= vec_max {
            contribution(sets, p3, r, &mut vec_stairs, &mut base)
        } else {
            contribution(sets, p3, r, &mut tree_stairs, &mut base)
        };
        let Some(added) = added else {
            continue;
        };
        hv3 += added;
        // Only points at or above p in f3 can be dominated by it; they are a
        // suffix of `front`, and usually none is, so look before retaining.
        let dominated = |q: &[f64; 3]| p3[0] <= q[0] && p3[1] <= q[1] && p3[2] <= q[2];
        let from = front.partition_point(|q| q[2] < p3[2]);
        if front[from..].iter().any(dominated) {
            front.retain(|q| !dominated(q));
            front_by_f1.retain(|q| !dominated(q));
        }
        let at = front.partition_point(|q| q[2] <= p3[2]);
        front.insert(at, p3);
        let at = front_by_f1.partition_point(|q| q[0] <= p3[0]);
        front_by_f1.insert(at, p3);
    }
    volume + hv3 * (r[3] - last_f4)
}

/// The non-dominated projections `S`, in two orders.
#[derive(Debug, Clone, Copy)]
struct Front<'a> {
    by_f3: &'a [[f64; 3]],
    by_f1: &'a [[f64; 3]],
}

/// Exclusive 3-D contribution of `p` to `S`, or `None` when a point of `S`
/// weakly dominates `p`. `base` is scratch space.
fn contribution<S: Staircase>(
    front: Front<'_>,
    p: [f64; 3],
    r: &[f64],
    stairs: &mut S,
    base: &mut Vec<[f64; 2]>,
) -> Option<f64> {
    // The points of S at or below p in f3 all enter at f3 = p3. Visited in
    // f1 order their limit points have non-decreasing f1, so their staircase
    // is a running minimum of f2: linear, no search.
    base.clear();
    for q in front.by_f1.iter().filter(|q| q[2] <= p[2]) {
        let x = p[0].max(q[0]);
        let y = p[1].max(q[1]);
        match base.last_mut() {
            Some(last) if y >= last[1] => {}
            Some(last) if x == last[0] => last[1] = y,
            _ => base.push([x, y]),
        }
    }
    if base.first() == Some(&[p[0], p[1]]) {
        return None;
    }
    let box_area = (r[0] - p[0]) * (r[1] - p[1]);
    let mut covered = stairs.load_sorted(base);
    let mut uncovered_volume = 0.0;
    let mut last_f3 = p[2];
    let above = front.by_f3.partition_point(|q| q[2] <= p[2]);
    for q in &front.by_f3[above..] {
        let x = p[0].max(q[0]);
        let y = p[1].max(q[1]);
        let z = q[2];
        if z > last_f3 {
            uncovered_volume += (box_area - covered).max(0.0) * (z - last_f3);
            last_f3 = z;
        }
        covered += stairs.insert(x, y);
        if x == p[0] && y == p[1] {
            // q covers p's whole (f1, f2) box from z upwards
            return Some(uncovered_volume);
        }
    }
    Some(uncovered_volume + (box_area - covered).max(0.0) * (r[2] - last_f3))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn by_hand() {
        let r = [1.0; 4];
        assert_eq!(hv4d(&[0.5; 4], &r), 0.0625);
        // |p| = 0.0625, |q| = 0.015625, |p ∩ q| = 0.0078125
        let pq = [0.5, 0.5, 0.5, 0.5, 0.0, 0.75, 0.75, 0.75];
        assert_eq!(hv4d(&pq, &r), 0.0625 + 0.015625 - 0.0078125);
        // dominated points and duplicates add nothing
        let more = [
            0.5, 0.5, 0.5, 0.5, 0.0, 0.75, 0.75, 0.75, 0.5, 0.5, 0.5, 0.5, 0.6, 0.6, 0.5, 0.9,
        ];
        assert_eq!(hv4d(&more, &r), 0.0625 + 0.015625 - 0.0078125);
        assert_eq!(hv4d(&[], &r), 0.0);
    }

    #[test]
    fn order_bits_is_monotone() {
        let xs = [-1e300, -2.5, -1e-300, -0.0, 0.0, 1e-300, 0.5, 2.5, 1e300];
        for w in xs.windows(2) {
            assert!(order_bits(w[0]) <= order_bits(w[1]), "{w:?}");
            assert_eq!(order_bits(w[0]) == order_bits(w[1]), w[0] == w[1], "{w:?}");
        }
    }

    #[test]
    fn tree_and_vector_staircases_give_the_same_volume() {
        // a deterministic scatter with ties (coordinates on a 1/32 grid)
        let points: Vec<f64> = (0..300u32)
            .flat_map(|i| {
                let t = f64::from(i);
                [1.3, 2.9, 4.1, 5.3].map(|w: f64| ((t * w).sin().abs() * 32.0).floor() / 32.0)
            })
            .collect();
        let r = [1.0; 4];
        let rows = sweep_order(&points);
        let vec_only = sweep(&rows, &r, usize::MAX);
        let tree_only = sweep(&rows, &r, 0);
        assert_eq!(hv4d(&points, &r), vec_only);
        assert!(vec_only > 0.0);
        assert!(
            (vec_only - tree_only).abs() <= 1e-14 * vec_only,
            "{vec_only} {tree_only}"
        );
        let wfg = super::super::wfg::wfg(
            &super::super::wfg::nondominated(&points, 4),
            4,
            &r,
            super::super::wfg::Base::TwoD,
        );
        assert!(
            (vec_only - wfg).abs() <= 1e-12 * vec_only,
            "{vec_only} {wfg}"
        );
    }
}
