//! Deb's fast non-dominated sort, written from the definition (`algorithms.md`
//! §5.1; Deb, Pratap, Agarwal, Meyarivan, IEEE TEVC 6(2), 2002).
//!
//! For every pair it records whom `i` dominates (`S_i`) and how many dominate
//! `j` (`n_j`); front 0 is `{j : n_j = 0}` and each later front is peeled by
//! decrementing `n_j` along the lists of the previous one. `Θ(MN²)` time and
//! `Θ(N²)` memory: this is the reference implementation, not a fast one.

use super::ObjectiveTable;
use crate::dominance::{constrained_dominance, pareto_dominance, Dominance};

/// Fast non-dominated sort of `n` items under an arbitrary dominance
/// relation `compare(a, b)` (which must be a strict partial order).
fn fast_nondominated_sort(n: usize, compare: impl Fn(usize, usize) -> Dominance) -> Vec<usize> {
    let mut dominated_sets: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut domination_counts = vec![0usize; n];
    for a in 0..n {
        for b in a + 1..n {
            match compare(a, b) {
                Dominance::Dominates => {
                    dominated_sets[a].push(b);
                    domination_counts[b] += 1;
                }
                Dominance::Dominated => {
                    dominated_sets[b].push(a);
                    domination_counts[a] += 1;
                }
                Dominance::Equal | Dominance::NonDominated => {}
            }
        }
    }
    let mut ranks = vec![0; n];
    let mut front: Vec<usize> = (0..n).filter(|&j| domination_counts[j] == 0).collect();
    let mut r = 0;
    while !front.is_empty() {
        let mut next = Vec::new();
        for &i in &front {
            ranks[i] = r;
            for &j in &dominated_sets[i] {
                domination_counts[j] -= 1;
                if domination_counts[j] == 0 {
                    next.push(j);
                }
            }
        }
        front = next;
        r += 1;
    }
    ranks
}

/// Pareto ranks of the (feasible) table.
pub(super) fn rank(table: &ObjectiveTable) -> Vec<usize> {
    fast_nondominated_sort(table.len(), |a, b| {
        pareto_dominance(table.row(a), table.row(b))
    })
}

/// Reference ranks straight from the definition: fast non-dominated sort
/// under constrained domination ([`crate::dominance::constrained_dominance`])
/// over all points at once, without the feasible/infeasible split the fast
/// path uses. Tests use it to check every [`super::SortMethod`]; with
/// constrained domination, feasible points precede all infeasible ones and
/// infeasible points form one front per distinct violation, which is the
/// `architecture.md` convention.
///
/// `Θ(MN²)` time and `Θ(N²)` memory; inputs are not validated (objective
/// vectors must have equal lengths and `violations` one entry per point).
///
/// ```
/// use moo::sorting::naive::reference_ranks;
/// let pts = [[0.0, 1.0], [1.0, 0.0], [1.0, 1.0]];
/// assert_eq!(reference_ranks(&pts, None), vec![0, 0, 1]);
/// assert_eq!(reference_ranks(&pts, Some(&[0.3, 0.1, 0.0])), vec![2, 1, 0]);
/// ```
pub fn reference_ranks<P: AsRef<[f64]>>(points: &[P], violations: Option<&[f64]>) -> Vec<usize> {
    let violation = |i: usize| violations.map_or(0.0, |v| v[i]);
    fast_nondominated_sort(points.len(), |a, b| {
        constrained_dominance(
            points[a].as_ref(),
            violation(a),
            points[b].as_ref(),
            violation(b),
        )
    })
}
