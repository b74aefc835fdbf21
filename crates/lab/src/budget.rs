//! Campaign budgets (issue #4; `algorithms.md` §0.1, §6.1).
//!
//! - `paper`: N = 100 and 50 iterations (≈ 5,100 evaluations), the 2025
//!   paper's setting; archive 100.
//! - `cec2009`: 300,000 evaluations (T from the budget), the final set cut to
//!   100 points (2 objectives) or 150 (3 objectives) by crowding, as the
//!   competition required; archives may hold that many.
//! - `evaluations N`: N evaluations, population 100, archive 100, no cut.

use moo::Termination;
use serde::{Deserialize, Serialize};

/// How long each run lasts and how its final set is sized.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Budget {
    /// N = 100, 50 iterations.
    Paper,
    /// 300,000 evaluations, final set ≤ 100 (M = 2) / 150 (M = 3).
    Cec2009,
    /// A given number of evaluations.
    Evaluations(usize),
}

impl Budget {
    /// Parses `paper`, `cec2009` or a positive evaluation count.
    pub fn parse(text: &str) -> Option<Budget> {
        match text {
            "paper" => Some(Budget::Paper),
            "cec2009" => Some(Budget::Cec2009),
            other => other
                .parse::<usize>()
                .ok()
                .filter(|&n| n > 0)
                .map(Budget::Evaluations),
        }
    }

    /// Population size of every algorithm.
    pub fn population(&self) -> usize {
        100
    }

    /// The termination criterion.
    pub fn termination(&self) -> Termination {
        match self {
            Budget::Paper => Termination::MaxIterations(50),
            Budget::Cec2009 => Termination::MaxEvaluations(300_000),
            Budget::Evaluations(n) => Termination::MaxEvaluations(*n),
        }
    }

    /// Size of the final set for `n_obj` objectives (`None`: no cut).
    pub fn final_set_size(&self, n_obj: usize) -> Option<usize> {
        match self {
            Budget::Cec2009 => Some(if n_obj >= 3 { 150 } else { 100 }),
            _ => None,
        }
    }

    /// Archive capacity given to archive-based algorithms.
    pub fn archive_capacity(&self, n_obj: usize) -> usize {
        self.final_set_size(n_obj).unwrap_or(100)
    }

    /// A short label for manifests and tables.
    pub fn label(&self) -> String {
        match self {
            Budget::Paper => "paper (N = 100, T = 50)".into(),
            Budget::Cec2009 => "cec2009 (300,000 evaluations)".into(),
            Budget::Evaluations(n) => format!("{n} evaluations"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_and_sizes() {
        assert_eq!(Budget::parse("paper"), Some(Budget::Paper));
        assert_eq!(Budget::parse("20000"), Some(Budget::Evaluations(20000)));
        assert_eq!(Budget::parse("0"), None);
        assert_eq!(Budget::parse("lots"), None);
        assert_eq!(Budget::Cec2009.final_set_size(2), Some(100));
        assert_eq!(Budget::Cec2009.final_set_size(3), Some(150));
        assert_eq!(Budget::Paper.final_set_size(3), None);
        assert_eq!(
            Budget::Cec2009.termination().max_iterations(100, 100),
            Some(2999)
        );
    }
}
