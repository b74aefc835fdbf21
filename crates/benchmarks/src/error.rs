//! Errors of the benchmark constructors and the name registry.
//!
//! Every message names the problem, the offending value and what was expected.

use thiserror::Error;

/// Everything that can go wrong when building a benchmark problem.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum BenchmarkError {
    /// The decision-vector length is below the problem's minimum.
    #[error("problem {problem}: n_var = {n_var} is too small; expected n_var >= {min}")]
    TooFewVariables {
        /// Problem name, e.g. `"UF8"`.
        problem: String,
        /// The requested number of variables.
        n_var: usize,
        /// The smallest valid number of variables.
        min: usize,
    },
    /// The objective count is below the problem's minimum.
    #[error("problem {problem}: n_obj = {n_obj} is too small; expected n_obj >= {min}")]
    TooFewObjectives {
        /// Problem name, e.g. `"DTLZ2"`.
        problem: String,
        /// The requested number of objectives.
        n_obj: usize,
        /// The smallest valid number of objectives.
        min: usize,
    },
    /// The name is not one of the registered benchmarks.
    #[error("unknown benchmark problem `{name}`; known problems: {known}")]
    UnknownProblem {
        /// The name as given.
        name: String,
        /// The known names, comma-separated.
        known: String,
    },
    /// A size exceeds a [`crate::ProblemLimits`] limit; refused before any allocation.
    #[error(
        "benchmark problem `{name}`: {what} = {value} exceeds the limit of {limit}; raise the \
         limit `{limit_name}` to accept it (firepath: `--limit {limit_name}=N`)"
    )]
    TooLarge {
        /// The name as given.
        name: String,
        /// `n_var` or `n_obj`.
        what: &'static str,
        /// The requested size.
        value: usize,
        /// The limit.
        limit: usize,
        /// The limit's name as the CLI's `--limit NAME=N` spells it.
        limit_name: &'static str,
    },
    /// A `NAME:M` objective-count suffix could not be used.
    #[error("benchmark problem `{name}`: bad objective count `{value}`; expected {expected}")]
    BadObjectiveCount {
        /// The name as given.
        name: String,
        /// The suffix after `:`.
        value: String,
        /// What would have been accepted.
        expected: String,
    },
}
