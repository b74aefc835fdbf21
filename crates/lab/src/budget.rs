//! Campaign budgets (issue #4, issue #13 item 5; `algorithms.md` §0.1, §6.1).
//!
//! Every budget is an evaluation count, spent exactly whatever an algorithm
//! does per iteration (the executor cuts the last batch; each algorithm
//! derives its own T from the count and its per-iteration cost):
//! - `paper`: exactly 5,100 evaluations — the 2025 paper's N = 100 and 50
//!   iterations; archive 100.
//! - `cec2009`: exactly 300,000 evaluations, the final set cut to 100 points
//!   (2 objectives) or 150 (3 objectives) by crowding, as the competition
//!   required; archives may hold that many.
//! - `evaluations N`: exactly N evaluations, archive 100, no cut.
//! - `scenario`: UAV problems only (`uav:SCENARIO/UAV`, [`crate::uav_problem`]): each
//!   scenario's own `[optimizer]` population and budget (its evaluations, or its iterations),
//!   archive 100, no cut — what `firepath plan` spends on that UAV.
//!
//! Population: 100 for every algorithm and budget unless
//! [`POPULATIONS`] names the algorithm — decomposition algorithms take the
//! competition's own sizes at the CEC budget (MOEA/D-DRA: 600 for two
//! objectives, 1000 for three; Zhang, Liu & Li, CEC 2009).

use moo::Termination;
use serde::{Deserialize, Serialize};

/// How long each run lasts and how its final set is sized.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Budget {
    /// 5,100 evaluations (N = 100 and 50 iterations in the paper).
    Paper,
    /// 300,000 evaluations, final set ≤ 100 (M = 2) / 150 (M = 3).
    Cec2009,
    /// A given number of evaluations.
    Evaluations(usize),
    /// Each UAV problem's own scenario settings (population and budget of its
    /// `[optimizer]` section); refused for benchmark problems.
    Scenario,
}

/// Which budget a [`POPULATIONS`] row applies to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BudgetKind {
    /// [`Budget::Paper`].
    Paper,
    /// [`Budget::Cec2009`].
    Cec2009,
    /// [`Budget::Evaluations`] of any count.
    Evaluations,
    /// [`Budget::Scenario`].
    Scenario,
}

/// Populations that differ from [`Budget::DEFAULT_POPULATION`]:
/// `(algorithm, budget, objectives, N)`; names compare case-insensitively.
/// The MOEA/D rows take effect once those algorithms are registered.
pub const POPULATIONS: &[(&str, BudgetKind, usize, usize)] = &[
    ("moead-dra", BudgetKind::Cec2009, 2, 600),
    ("moead-dra", BudgetKind::Cec2009, 3, 1000),
    ("moead", BudgetKind::Cec2009, 2, 600),
    ("moead", BudgetKind::Cec2009, 3, 1000),
];

impl Budget {
    /// Population of every algorithm without a [`POPULATIONS`] row.
    pub const DEFAULT_POPULATION: usize = 100;

    fn kind(&self) -> BudgetKind {
        match self {
            Budget::Paper => BudgetKind::Paper,
            Budget::Cec2009 => BudgetKind::Cec2009,
            Budget::Evaluations(_) => BudgetKind::Evaluations,
            Budget::Scenario => BudgetKind::Scenario,
        }
    }

    /// Parses `paper`, `cec2009`, `scenario` or a positive evaluation count.
    pub fn parse(text: &str) -> Option<Budget> {
        match text {
            "paper" => Some(Budget::Paper),
            "scenario" => Some(Budget::Scenario),
            "cec2009" => Some(Budget::Cec2009),
            other => other
                .parse::<usize>()
                .ok()
                .filter(|&n| n > 0)
                .map(Budget::Evaluations),
        }
    }

    /// The default population size ([`Budget::DEFAULT_POPULATION`]).
    pub fn population(&self) -> usize {
        Self::DEFAULT_POPULATION
    }

    /// The population `algorithm` takes under this budget on an `n_obj`
    /// objective problem ([`POPULATIONS`], else the default).
    ///
    /// ```
    /// use lab::Budget;
    /// assert_eq!(Budget::Cec2009.population_for("MOEAD-DRA", 3), 1000);
    /// assert_eq!(Budget::Paper.population_for("moead-dra", 3), 100);
    /// assert_eq!(Budget::Cec2009.population_for("nsga2", 2), 100);
    /// ```
    pub fn population_for(&self, algorithm: &str, n_obj: usize) -> usize {
        let name = algorithm.trim();
        POPULATIONS
            .iter()
            .find(|(a, kind, m, _)| {
                a.eq_ignore_ascii_case(name) && *kind == self.kind() && *m == n_obj
            })
            .map_or(Self::DEFAULT_POPULATION, |row| row.3)
    }

    /// The evaluation count of the budget (`None` for [`Budget::Scenario`]: each
    /// scenario's own).
    pub fn evaluations(&self) -> Option<usize> {
        match self {
            Budget::Paper => Some(5_100),
            Budget::Cec2009 => Some(300_000),
            Budget::Evaluations(n) => Some(*n),
            Budget::Scenario => None,
        }
    }

    /// The termination criterion: always exactly [`Budget::evaluations`] (`None` for
    /// [`Budget::Scenario`]: each scenario's own).
    pub fn termination(&self) -> Option<Termination> {
        self.evaluations().map(Termination::MaxEvaluations)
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
            Budget::Paper => "paper (5,100 evaluations; N = 100, T = 50)".into(),
            Budget::Cec2009 => "cec2009 (300,000 evaluations)".into(),
            Budget::Evaluations(n) => format!("{n} evaluations"),
            Budget::Scenario => "each scenario's own population and budget".into(),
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
        assert_eq!(Budget::parse("scenario"), Some(Budget::Scenario));
        assert_eq!(Budget::Scenario.termination(), None);
        assert_eq!(Budget::Cec2009.final_set_size(2), Some(100));
        assert_eq!(Budget::Cec2009.final_set_size(3), Some(150));
        assert_eq!(Budget::Paper.final_set_size(3), None);
        assert_eq!(
            Budget::Cec2009
                .termination()
                .unwrap()
                .max_iterations(100, 100),
            Some(2999)
        );
        assert_eq!(
            Budget::Paper.termination(),
            Some(Termination::MaxEvaluations(5_100))
        );
        assert_eq!(
            Budget::Paper
                .termination()
                .unwrap()
                .max_iterations(100, 100),
            Some(50)
        );
        // a DRA-like algorithm (N = 100, 20 children per generation)
        assert_eq!(
            Budget::Paper.termination().unwrap().max_iterations(100, 20),
            Some(250)
        );
        assert_eq!(Budget::Cec2009.population_for("moead", 2), 600);
        assert_eq!(Budget::Cec2009.population_for("moead", 5), 100);
        assert_eq!(Budget::Evaluations(9).population_for("moead-dra", 2), 100);
    }
}
