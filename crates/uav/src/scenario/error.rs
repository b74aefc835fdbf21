//! [`ScenarioError`]: everything that can go wrong loading, validating or using a scenario file.
//! Every message names the file (or the bundled scenario), the field, the bad value and what was
//! expected (team rules, "Errors"; `architecture.md`, Conventions).

use std::path::PathBuf;

/// A scenario could not be read, parsed, validated or turned into a model.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ScenarioError {
    /// The scenario file could not be read.
    #[error("{path}: cannot read scenario file: {error}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error (in the message, so not repeated as a source).
        error: std::io::Error,
    },
    /// A path (the scenario's own, or the DEM it needs) exists but is not a readable regular
    /// file: a folder, a FIFO, a device, unreadable — said exactly, with where the path came
    /// from (the scenario argument, `--dem`, `FIREPATH_DEM`, the scenario's `[terrain] dem`).
    #[error("{prefix}{path} (from {from}) {problem}; expected {expected}")]
    BadPath {
        /// `"FILE: "` when the path came from inside a scenario, else empty.
        prefix: String,
        /// The path.
        path: PathBuf,
        /// Where it came from.
        from: String,
        /// What it is instead (`is a folder`, `is a FIFO`, `does not exist`, …).
        problem: String,
        /// What was expected.
        expected: &'static str,
    },
    /// The file is not valid TOML for the scenario schema (syntax, unknown or missing field,
    /// wrong type). `message` comes from the TOML parser and names the line and the field.
    #[error("{file}: {message}")]
    Parse {
        /// The file or bundled scenario.
        file: String,
        /// The parser's message (line, column, field).
        message: String,
    },
    /// A field holds a value outside its valid range.
    #[error("{file}: field `{field}` = {value}: expected {expected}")]
    Invalid {
        /// The file or bundled scenario.
        file: String,
        /// Dotted path of the field, e.g. `uav[1].goal.x`.
        field: String,
        /// The bad value as written (or as converted, when the message says so).
        value: String,
        /// What was expected instead.
        expected: String,
    },
    /// A documented size limit was exceeded; refused before any large allocation.
    #[error(
        "{file}: field `{field}` = {value} exceeds the limit of {limit}; raise the limit \
         `{limit_name}` to accept it (firepath: `--limit {limit_name}=N`)"
    )]
    Limit {
        /// The file or bundled scenario.
        file: String,
        /// The offending field.
        field: String,
        /// Its value.
        value: String,
        /// The limit.
        limit: String,
        /// The limit's name as the CLI's `--limit NAME=N` spells it (see
        /// [`crate::scenario::ScenarioLimits`]).
        limit_name: &'static str,
    },
    /// The DEM file the scenario needs was not found.
    #[error(
        "{file}: terrain file `{dem}` not found (looked for {tried}); supply it with \
         `--dem PATH/TO/{file_name}` or the environment variable FIREPATH_DEM=PATH/TO/{file_name}, \
         or place it at that path"
    )]
    DemMissing {
        /// The file or bundled scenario.
        file: String,
        /// The DEM as named in the scenario.
        dem: String,
        /// The file name alone (for the hint).
        file_name: String,
        /// The path that was tried.
        tried: String,
    },
    /// The DEM exists but could not be read or built.
    #[error("{file}: terrain: {error}")]
    Dem {
        /// The file or bundled scenario.
        file: String,
        /// The terrain crate's error (names the DEM file and the problem; in the message, so
        /// not repeated as a source).
        error: terrain::DemError,
    },
    /// No bundled scenario has this name and no such file exists.
    #[error(
        "unknown scenario `{name}`: not a bundled scenario ({available}) and no file at that \
         path{hint}"
    )]
    UnknownScenario {
        /// What was asked for.
        name: String,
        /// The bundled names, comma separated.
        available: String,
        /// ` (did you mean `default`?)` when a bundled name is close (edit distance, case
        /// ignored), else empty.
        hint: String,
    },
    /// The scenario has no UAV with this id.
    #[error("{file}: no UAV with id `{id}`; expected one of {available}")]
    UnknownUav {
        /// The file or bundled scenario.
        file: String,
        /// The requested id.
        id: String,
        /// The ids in the file, comma separated.
        available: String,
    },
    /// Input rows (decision vectors or waypoints) are malformed.
    #[error("{source_name} line {line}: {what}; expected {expected}")]
    Input {
        /// Where the rows came from (file name or `<stdin>`).
        source_name: String,
        /// 1-based line number.
        line: usize,
        /// What was wrong.
        what: String,
        /// What was expected.
        expected: String,
    },
    /// The path model refused the configuration built from the scenario.
    #[error("{file}: UAV `{uav}`: {message}")]
    Model {
        /// The file or bundled scenario.
        file: String,
        /// The UAV whose model failed.
        uav: String,
        /// The model's message.
        message: String,
    },
}

impl ScenarioError {
    /// A field's value is out of its domain: `file`, `field` = `value`, expected `expected`.
    pub fn invalid(
        file: &str,
        field: impl Into<String>,
        value: impl std::fmt::Display,
        expected: impl Into<String>,
    ) -> Self {
        Self::Invalid {
            file: file.to_string(),
            field: field.into(),
            value: value.to_string(),
            expected: expected.into(),
        }
    }
}
