//! Two-objective sweep (`algorithms.md` §5.3; Jensen, IEEE TEVC 7(5), 2003,
//! 2-D case; Kung, Luccio, Preparata 1975): `O(N log N)`.
//!
//! Points are visited in lexicographic `(f1, f2)` order, so every point seen
//! before `p` has `f1 ≤ p.f1`. For each front we keep the `f2` of its last
//! member, which is the front's minimal `f2`; these minima never decrease
//! with the front index. A visited point `q` of front `k` with `q.f2 ≤ p.f2`
//! dominates `p` unless `q = p` exactly (equal `f1` with smaller `f2` is
//! dominated too), and a front holds at most one `f2` value per `f1`, so `p`
//! is dominated by front `k` iff `last_f2[k] ≤ p.f2` — except for an exact
//! duplicate, which is the point visited just before `p` and shares its
//! front. `p` therefore joins the first front with `last_f2 > p.f2`, found
//! by binary search.
//!
//! One objective is the degenerate case: the rank is the number of distinct
//! smaller values. Zero objectives make all points equal (rank 0).

use super::ObjectiveTable;

/// Pareto ranks of a table with at most two objectives.
pub(super) fn rank(table: &ObjectiveTable) -> Vec<usize> {
    debug_assert!(table.n_obj() <= 2);
    let n = table.len();
    let mut ranks = vec![0; n];
    if table.n_obj() == 0 {
        return ranks;
    }
    let order = table.lexicographic_order();
    let mut last_f2: Vec<f64> = Vec::new();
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
        let r = if table.n_obj() == 1 {
            // Sorted order: a new distinct value is dominated by all smaller
            // ones, so it opens the next front.
            last_f2.len()
        } else {
            last_f2.partition_point(|&f2| f2 <= p[1])
        };
        let key = p[table.n_obj() - 1];
        if r == last_f2.len() {
            last_f2.push(key);
        } else {
            last_f2[r] = key;
        }
        ranks[i] = r;
        previous = Some(i);
    }
    ranks
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(rows: &[[f64; 2]]) -> ObjectiveTable {
        ObjectiveTable {
            values: rows.iter().flatten().copied().collect(),
            n_obj: 2,
            len: rows.len(),
        }
    }

    #[test]
    fn ties_in_f1_are_dominated_and_duplicates_share_a_front() {
        // (1,2) ≺ (1,3) ≺ (1,4); (0,5) and (0,5) are duplicates; (2,2) is
        // dominated by (1,2) only.
        let t = table(&[
            [1.0, 3.0],
            [1.0, 2.0],
            [0.0, 5.0],
            [1.0, 4.0],
            [0.0, 5.0],
            [2.0, 2.0],
        ]);
        assert_eq!(rank(&t), vec![1, 0, 0, 2, 0, 1]);
    }

    #[test]
    fn ties_in_f2_are_dominated() {
        // (0,1) ≺ (1,1) ≺ (2,1); (3,0) is non-dominated.
        let t = table(&[[2.0, 1.0], [1.0, 1.0], [0.0, 1.0], [3.0, 0.0]]);
        assert_eq!(rank(&t), vec![2, 1, 0, 0]);
    }

    #[test]
    fn one_objective_counts_distinct_smaller_values() {
        let t = ObjectiveTable {
            values: vec![3.0, 1.0, 3.0, 2.0, 1.0],
            n_obj: 1,
            len: 5,
        };
        assert_eq!(rank(&t), vec![2, 0, 2, 1, 0]);
    }
}
