//! Errors of the lab.

use std::path::PathBuf;

use thiserror::Error;

/// What can go wrong in a campaign.
#[derive(Debug, Error)]
pub enum LabError {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A campaign setting is invalid.
    #[error("{field} = {value}: expected {expected}")]
    InvalidSetting {
        /// Which setting (`--shard`, `--runs`…).
        field: String,
        /// The value given.
        value: String,
        /// What was expected.
        expected: String,
    },
    /// The campaign was cancelled ([`crate::Campaign::with_cancel`]); finished runs are kept.
    #[error(
        "cancelled: {finished} of {pending} pending runs finished and were kept; rerun the same \
         command to resume"
    )]
    Cancelled {
        /// Runs finished in this invocation.
        finished: usize,
        /// Runs that were pending when it started.
        pending: usize,
    },
    /// The output folder holds a campaign with other settings.
    #[error("{path} holds a campaign with different settings ({detail}); use another --out folder or the same settings to resume")]
    ManifestMismatch {
        /// The manifest file.
        path: PathBuf,
        /// What differs.
        detail: String,
    },
    /// A finished run's record is unreadable.
    #[error("{path}: corrupt run record: {detail}")]
    CorruptRecord {
        /// The record file.
        path: PathBuf,
        /// What is wrong.
        detail: String,
    },
    /// A UAV problem (`uav:SCENARIO/UAV`) could not be built.
    #[error("problem {name}: {message}")]
    Problem {
        /// The problem name as given.
        name: String,
        /// What is wrong.
        message: String,
    },
    /// A problem name is unknown or invalid.
    #[error(transparent)]
    Benchmark(#[from] benchmarks::BenchmarkError),
    /// The optimizer rejected its configuration.
    #[error("{algorithm} on {problem}: {source}")]
    Optimizer {
        /// Algorithm name.
        algorithm: String,
        /// Problem name.
        problem: String,
        /// The engine's error.
        source: Box<moo::MooError>,
    },
    /// The algorithm factory does not know a name.
    #[error("unknown algorithm {name:?}; known: {known}")]
    UnknownAlgorithm {
        /// The name given.
        name: String,
        /// The known names.
        known: String,
    },
}

impl LabError {
    pub(crate) fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        LabError::Io {
            path: path.into(),
            source,
        }
    }
}
