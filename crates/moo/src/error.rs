//! Errors of the optimization engine.
//!
//! Every message names the offending value and what was expected, so that a
//! user who mistyped a bound or a population size can fix it without reading
//! the source.

use thiserror::Error;

/// Everything that can go wrong when configuring or running an optimization.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MooError {
    /// A problem declared zero decision variables.
    #[error("problem `{problem}` has zero decision variables; expected at least 1")]
    ZeroVariables { problem: String },
    /// A problem declared zero objectives.
    #[error("problem `{problem}` has zero objectives; expected at least 1")]
    ZeroObjectives { problem: String },
    /// Lower and upper bound vectors have different lengths.
    #[error("bounds: {lower} lower bounds but {upper} upper bounds; expected the same count")]
    BoundsLengthMismatch { lower: usize, upper: usize },
    /// A bound is NaN or infinite.
    #[error("bounds: variable {index} has a non-finite bound [{lower}, {upper}]; expected finite numbers")]
    NonFiniteBound {
        index: usize,
        lower: f64,
        upper: f64,
    },
    /// A lower bound exceeds its upper bound.
    #[error("bounds: variable {index} has lower bound {lower} > upper bound {upper}; expected lower <= upper")]
    InvertedBound {
        index: usize,
        lower: f64,
        upper: f64,
    },
    /// An algorithm parameter is out of its valid range.
    #[error("{algorithm}: parameter `{name}` = {value} is invalid; expected {expected}")]
    InvalidParameter {
        algorithm: String,
        name: String,
        value: String,
        expected: String,
    },
    /// The population is too small for the algorithm's operators.
    #[error("{algorithm}: population size {got} is too small; expected at least {needed}")]
    PopulationTooSmall {
        algorithm: String,
        needed: usize,
        got: usize,
    },
    /// A decision vector of the wrong length was given to a problem.
    #[error("problem `{problem}`: decision vector has {got} values; expected {expected}")]
    WrongVariableCount {
        problem: String,
        expected: usize,
        got: usize,
    },
    /// The problem wrote a NaN or infinite objective.
    #[error("problem `{problem}` produced a non-finite objective {index} = {value}; objectives must be finite (report infeasibility as violation)")]
    NonFiniteObjective {
        problem: String,
        index: usize,
        value: f64,
    },
    /// The problem wrote a negative or non-finite constraint amount.
    #[error("problem `{problem}` produced constraint amount `{group}` = {value}; expected a finite number >= 0")]
    InvalidConstraintAmount {
        problem: String,
        group: String,
        value: f64,
    },
    /// No catalogue algorithm has this name.
    #[error("unknown algorithm `{name}`{}; expected one of {known}", .suggestion.as_ref().map(|s| format!(" (did you mean `{s}`?)")).unwrap_or_default())]
    UnknownAlgorithm {
        name: String,
        suggestion: Option<String>,
        known: String,
    },
    /// The termination criterion cannot fix the iteration count before the run.
    #[error("termination: {0}")]
    InvalidTermination(String),
}
