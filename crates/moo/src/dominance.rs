//! Pareto dominance and constrained domination (Deb 2000).
//!
//! `algorithms.md` §0: `a ≺ b` iff `a_k ≤ b_k ∀k` and `a_k < b_k` for some k;
//! identical vectors are `Equal`, not dominating. Constrained domination:
//! feasible beats infeasible, the smaller violation beats the larger, and two
//! feasible points compare by Pareto dominance.

use crate::solution::Solution;

/// Outcome of comparing `a` with `b`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dominance {
    /// `a ≺ b`.
    Dominates,
    /// `b ≺ a`.
    Dominated,
    /// Identical objective vectors (and equal violation, when constrained).
    Equal,
    /// Neither dominates and they differ.
    NonDominated,
}

/// Pareto comparison of two objective vectors of the same length.
///
/// ```
/// use moo::dominance::{pareto_dominance, Dominance};
/// assert_eq!(pareto_dominance(&[1.0, 2.0], &[1.0, 3.0]), Dominance::Dominates);
/// assert_eq!(pareto_dominance(&[1.0, 2.0], &[2.0, 1.0]), Dominance::NonDominated);
/// assert_eq!(pareto_dominance(&[1.0, 2.0], &[1.0, 2.0]), Dominance::Equal);
/// ```
pub fn pareto_dominance(a: &[f64], b: &[f64]) -> Dominance {
    debug_assert_eq!(a.len(), b.len());
    let mut a_better = false;
    let mut b_better = false;
    for (x, y) in a.iter().zip(b) {
        if x < y {
            a_better = true;
        } else if y < x {
            b_better = true;
        }
        if a_better && b_better {
            return Dominance::NonDominated;
        }
    }
    match (a_better, b_better) {
        (true, false) => Dominance::Dominates,
        (false, true) => Dominance::Dominated,
        _ => Dominance::Equal,
    }
}

/// True when `a ≺ b`.
pub fn dominates(a: &[f64], b: &[f64]) -> bool {
    pareto_dominance(a, b) == Dominance::Dominates
}

/// Constrained domination of `(objectives, violation)` pairs.
///
/// Two infeasible points with the same violation are `Equal` when their
/// objectives are equal and `NonDominated` otherwise: neither beats the
/// other, which gives "one front per distinct violation" when sorting.
///
/// ```
/// use moo::dominance::{constrained_dominance, Dominance};
/// // feasible beats infeasible whatever the objectives
/// assert_eq!(constrained_dominance(&[9.0], 0.0, &[1.0], 0.5), Dominance::Dominates);
/// // smaller violation wins between infeasible points
/// assert_eq!(constrained_dominance(&[1.0], 2.0, &[9.0], 1.0), Dominance::Dominated);
/// ```
pub fn constrained_dominance(fa: &[f64], la: f64, fb: &[f64], lb: f64) -> Dominance {
    let a_feasible = la <= 0.0;
    let b_feasible = lb <= 0.0;
    match (a_feasible, b_feasible) {
        (true, true) => pareto_dominance(fa, fb),
        (true, false) => Dominance::Dominates,
        (false, true) => Dominance::Dominated,
        (false, false) => {
            if la < lb {
                Dominance::Dominates
            } else if lb < la {
                Dominance::Dominated
            } else if fa == fb {
                Dominance::Equal
            } else {
                Dominance::NonDominated
            }
        }
    }
}

/// Constrained domination of two solutions.
pub fn compare(a: &Solution, b: &Solution) -> Dominance {
    constrained_dominance(&a.objectives, a.violation, &b.objectives, b.violation)
}

/// True when `a ≺_c b`.
pub fn constrained_dominates(a: &Solution, b: &Solution) -> bool {
    compare(a, b) == Dominance::Dominates
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pareto_cases() {
        assert_eq!(
            pareto_dominance(&[0.0, 0.0], &[0.0, 1.0]),
            Dominance::Dominates
        );
        assert_eq!(
            pareto_dominance(&[0.0, 1.0], &[0.0, 0.0]),
            Dominance::Dominated
        );
        assert_eq!(
            pareto_dominance(&[0.0, 1.0], &[1.0, 0.0]),
            Dominance::NonDominated
        );
        assert_eq!(pareto_dominance(&[0.5, 0.5], &[0.5, 0.5]), Dominance::Equal);
    }

    #[test]
    fn constrained_cases() {
        assert_eq!(
            constrained_dominance(&[0.0], 0.0, &[0.0], 0.0),
            Dominance::Equal
        );
        assert_eq!(
            constrained_dominance(&[0.0], 1.0, &[1.0], 1.0),
            Dominance::NonDominated
        );
        assert_eq!(
            constrained_dominance(&[5.0], 1.0, &[5.0], 1.0),
            Dominance::Equal
        );
        assert_eq!(
            constrained_dominance(&[5.0], 0.0, &[0.0], 1e-300),
            Dominance::Dominates
        );
    }
}
