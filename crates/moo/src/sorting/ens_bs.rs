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
//! Time: `O(MN log N)` best case, `O(MN²)` when nearly everything is in one
//! front; memory `O(MN)`.

use super::ObjectiveTable;

/// Pareto ranks of the table (any number of objectives ≥ 1).
pub(super) fn rank(table: &ObjectiveTable) -> Vec<usize> {
    let n = table.len();
    let mut ranks = vec![0; n];
    if table.n_obj() == 0 {
        return ranks;
    }
    let tail = table.n_obj() - 1;
    let order = table.lexicographic_order();
    // Trailing objectives of each front's members, `tail` values per member.
    let mut fronts: Vec<Vec<f64>> = Vec::new();
    let mut previous: Option<usize> = None;
    for &i in &order {
        let p = table.row(i);
        if let Some(q) = previous {
            if table.row(q) == p {
                ranks[i] = ranks[q];
                previous = Some(i);
                continue;
            }
        }
        previous = Some(i);
        let p_tail = &p[1..];
        let front_dominates = |front: &[f64]| {
            if tail == 0 {
                // One objective: every earlier distinct value is smaller.
                return true;
            }
            front
                .chunks_exact(tail)
                .rev()
                .any(|q| q.iter().zip(p_tail).all(|(a, b)| a <= b))
        };
        let (mut lo, mut hi) = (0, fronts.len());
        while lo < hi {
            let mid = lo + (hi - lo) / 2;
            if front_dominates(&fronts[mid]) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        if lo == fronts.len() {
            fronts.push(Vec::new());
        }
        fronts[lo].extend_from_slice(p_tail);
        ranks[i] = lo;
    }
    ranks
}

#[cfg(test)]
mod tests {
    use super::*;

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
