//! Errors of the mission writers and readers.

use thiserror::Error;

/// A bad value in a flight plan, or a malformed mission file.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MissionError {
    /// A value of a flight plan is out of range.
    #[error("{field} = {value}: expected {expected}")]
    InvalidValue {
        /// Which field (`uav-1.path[3].altitude_amsl_m`).
        field: String,
        /// The offending value.
        value: String,
        /// What was expected.
        expected: String,
    },
    /// A mission file could not be parsed.
    #[error("{source_name}: line {line}: {message}")]
    Parse {
        /// File name or description of the input.
        source_name: String,
        /// 1-based line (0 when unknown).
        line: usize,
        /// What was wrong and what was expected.
        message: String,
    },
}
