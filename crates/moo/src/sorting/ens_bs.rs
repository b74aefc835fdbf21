//! Efficient non-dominated sort with binary search over fronts (ENS-BS;
//! Zhang, Tian, Cheng, Jin, "An efficient approach to nondominated sorting
//! for evolutionary multiobjective optimization", IEEE TEVC 19(2):201–213,
//! 2015; `algorithms.md` §5.3).
//!
//! Points are visited in lexicographic order, so a point can only be
//! dominated by points visited before it, and each point's front is final
//! when it is placed. If `p` is dominated by a member of front `k + 1`, that
//! member is dominated by one of front `k`, so "front `k` dominates `p`" holds
//! for a prefix of the fronts: binary search finds the first front that does
//! not, which is `p`'s front (a new one if every front dominates it).
//!
//! Because a visited `q` precedes `p` lexicographically and differs from it,
//! `q ≺ p` reduces to `q_k ≤ p_k` for the objectives 2..M: `q_1 ≤ p_1`
//! already holds and, if `q_1 = p_1`, some later objective differs. Exact
//! duplicates are adjacent in the order and share the earlier copy's front
//! (and are not stored, so no stored member ever equals `p`). Front members
//! store only those trailing objectives, contiguously, for cache locality.
//!
//! For M = 3 a front is kept as a 2-D staircase of its members' `(f2, f3)`
//! (sorted by `f2`, `f3` strictly decreasing; Kung, Luccio, Preparata 1975),
//! so "does front `k` dominate `p`" is one binary search instead of a scan
//! of the front: `O(N log N · log F)` for F fronts. For M ≥ 4 the members are
//! scanned, newest first.
//!
//! Time: `O(MN log N)` best case, `O(MN²)` when nearly everything is in one
//! front (M ≥ 4); memory `O(MN)`.

use super::ObjectiveTable;

/// What ENS needs from a front: "does a member dominate `p`" and "add `p`",
/// both on the trailing objectives `p_2..p_M`.
trait Front {
    fn dominates(&self, tail: &[f64]) -> bool;
    fn add(&mut self, tail: &[f64]);
}

/// The members' trailing objectives, `width` values each (M ≥ 4, or M = 1
/// with `width` 0).
#[derive(Debug)]
struct MemberList {
    width: usize,
    values: Vec<f64>,
}

impl Front for MemberList {
    fn dominates(&self, tail: &[f64]) -> bool {
        if self.width == 0 {
            // One objective: every earlier distinct value is smaller.
            return true;
        }
        self.values
            .chunks_exact(self.width)
            .rev()
            .any(|q| q.iter().zip(tail).all(|(a, b)| a <= b))
    }

    fn add(&mut self, tail: &[f64]) {
        self.values.extend_from_slice(tail);
    }
}

/// The 2-D non-dominated `(f2, f3)` points of a front's members: `f2`
/// ascending, `f3` strictly decreasing. Every member is weakly dominated in
/// `(f2, f3)` by some step, so a member weakly dominates `p` there iff a step
/// does.
#[derive(Debug, Default)]
struct Staircase {
    steps: Vec<(f64, f64)>,
}

impl Front for Staircase {
    fn dominates(&self, tail: &[f64]) -> bool {
        let (a, b) = (tail[0], tail[1]);
        // The last step with f2 ≤ a has the smallest f3 among those steps.
        let k = self.steps.partition_point(|&(x, _)| x <= a);
        k > 0 && self.steps[k - 1].1 <= b
    }

    /// Only called for a point the front does not dominate, so the step
    /// before the insertion point has `f3 > b`.
    fn add(&mut self, tail: &[f64]) {
        let (a, b) = (tail[0], tail[1]);
        let start = self.steps.partition_point(|&(x, _)| x < a);
        // Steps with f2 ≥ a and f3 ≥ b are now redundant; f3 decreases, so
        // they are a run starting at `start`.
        let end = start + self.steps[start..].partition_point(|&(_, y)| y >= b);
        self.steps.splice(start..end, [(a, b)]);
    }
}

/// Pareto ranks of the table (any number of objectives).
pub(super) fn rank(table: &ObjectiveTable) -> Vec<usize> {
    match table.n_obj() {
        0 => vec![0; table.len()],
        3 => rank_with_fronts(table, Staircase::default),
        m => rank_with_fronts(table, || MemberList {
            width: m - 1,
            values: Vec::new(),
        }),
    }
}

fn rank_with_fronts<F: Front>(table: &ObjectiveTable, new_front: impl Fn() -> F) -> Vec<usize> {
    let mut ranks = vec![0; table.len()];
    let mut fronts: Vec<F> = Vec::new();
    let mut previous: Option<usize> = None;
    for &i in &table.lexicographic_order() {
        let p = table.row(i);
        if let Some(q) = previous {
            if table.row(q) == p {
                ranks[i] = ranks[q];
                previous = Some(i);
                continue;
            }
        }
        previous = Some(i);
        let tail = &p[1..];
        let (mut lo, mut hi) = (0, fronts.len());
        while lo < hi {
            let mid = lo + (hi - lo) / 2;
            if fronts[mid].dominates(tail) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        if lo == fronts.len() {
            fronts.push(new_front());
        }
        fronts[lo].add(tail);
        ranks[i] = lo;
    }
    ranks
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn staircase_keeps_only_non_dominated_steps() {
        let mut s = Staircase::default();
        for (a, b) in [(5.0, 5.0), (3.0, 7.0), (7.0, 2.0)] {
            assert!(!s.dominates(&[a, b]));
            s.add(&[a, b]);
        }
        assert_eq!(s.steps, vec![(3.0, 7.0), (5.0, 5.0), (7.0, 2.0)]);
        assert!(s.dominates(&[5.0, 5.0]) && s.dominates(&[6.0, 6.0]) && s.dominates(&[9.0, 2.0]));
        assert!(!s.dominates(&[4.0, 6.0]) && !s.dominates(&[2.0, 100.0]));
        // (4, 4) makes (5, 5) redundant; (3, 7) and (7, 2) stay.
        s.add(&[4.0, 4.0]);
        assert_eq!(s.steps, vec![(3.0, 7.0), (4.0, 4.0), (7.0, 2.0)]);
        // Equal f2 with a smaller f3 replaces the step.
        s.add(&[3.0, 6.0]);
        assert_eq!(s.steps, vec![(3.0, 6.0), (4.0, 4.0), (7.0, 2.0)]);
    }

    #[test]
    fn three_objective_example() {
        let rows = [
            [1.0, 2.0, 3.0],
            [1.0, 2.0, 3.0],
            [1.0, 2.0, 4.0],
            [0.0, 5.0, 5.0],
            [2.0, 1.0, 1.0],
            [2.0, 2.0, 4.0],
        ];
        let t = ObjectiveTable {
            values: rows.iter().flatten().copied().collect(),
            n_obj: 3,
            len: rows.len(),
        };
        assert_eq!(rank(&t), vec![0, 0, 1, 0, 0, 2]);
    }

    #[test]
    fn one_objective() {
        let t = ObjectiveTable {
            values: vec![2.0, 0.5, 2.0, 7.0],
            n_obj: 1,
            len: 4,
        };
        assert_eq!(rank(&t), vec![1, 0, 1, 2]);
    }
}
