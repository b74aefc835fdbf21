//! An evaluated individual: decision vector, objectives, constraint amounts.

use crate::problem::Evaluation;

/// One evaluated point of the search space.
///
/// `violation` is the sum of `constraints` (0 means feasible); it is stored
/// because sorting and domination read it constantly.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// Decision vector.
    pub x: Vec<f64>,
    /// Objective values (minimized, finite).
    pub objectives: Vec<f64>,
    /// One non-negative amount per constraint group.
    pub constraints: Vec<f64>,
    /// Total violation, `Σ constraints`.
    pub violation: f64,
}

impl Solution {
    /// Builds a solution from a decision vector and its evaluation.
    pub fn new(x: Vec<f64>, evaluation: Evaluation) -> Self {
        let violation = evaluation.violation();
        Self {
            x,
            objectives: evaluation.objectives,
            constraints: evaluation.constraints,
            violation,
        }
    }

    /// True when no constraint group is violated.
    pub fn is_feasible(&self) -> bool {
        self.violation == 0.0
    }

    /// Number of constraint groups with a positive amount (`k_i`).
    pub fn violated_groups(&self) -> usize {
        self.constraints.iter().filter(|&&c| c > 0.0).count()
    }
}

impl AsRef<[f64]> for Solution {
    /// A solution viewed as its objective vector, so sorting, crowding and
    /// indicators accept `&[Solution]` directly.
    fn as_ref(&self) -> &[f64] {
        &self.objectives
    }
}
