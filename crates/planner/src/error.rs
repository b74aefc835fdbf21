//! Why a plan could not be resolved, run or written (`architecture.md`: `thiserror` in
//! libraries, every message naming the field, the value and what was expected).

use std::path::PathBuf;

/// Why a plan failed. Settings are named by the `firepath plan` flag that sets them (the
/// request's fields carry the same names).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PlanError {
    /// The scenario could not be loaded or validated.
    #[error(transparent)]
    Scenario(#[from] uav::scenario::ScenarioError),
    /// The DEM file replacing the scenario's terrain is missing or not a regular file.
    #[error(
        "--dem {} {problem}; expected a GeoTIFF, Esri ASCII grid or SRTM .hgt DEM file",
        path.display()
    )]
    DemMissing {
        /// The path given.
        path: PathBuf,
        /// What the path is instead (`does not exist`, `is a folder`, …).
        problem: String,
    },
    /// A setting is out of its domain.
    #[error("{flag} {value}: expected {expected}")]
    InvalidSetting {
        /// The flag / request field (e.g. `--population`).
        flag: &'static str,
        /// The value given.
        value: String,
        /// What would have been accepted.
        expected: String,
    },
    /// A setting exceeds a resource limit.
    #[error("{flag} {value}: exceeds the limit `{limit_name}` = {limit}; raise it with `--limit {limit_name}=N`")]
    LimitExceeded {
        /// The flag / request field.
        flag: &'static str,
        /// The value given.
        value: usize,
        /// The limit's name (`firepath limits`).
        limit_name: &'static str,
        /// The limit.
        limit: usize,
    },
    /// The algorithm refused the population size (or is unknown).
    #[error("--population {population} is not accepted by {algorithm}: {source}")]
    Algorithm {
        /// The population size.
        population: usize,
        /// The algorithm's name.
        algorithm: String,
        /// The engine's reason (boxed: it is large).
        #[source]
        source: Box<moo::MooError>,
    },
    /// The fleet could not be planned (boxed: the fleet's error is large).
    #[error(transparent)]
    Fleet(Box<crate::fleet::FleetError>),
    /// A chosen path point has no WGS84 position although the scenario is geographic.
    #[error("{uav}: a path point has no WGS84 position")]
    NoWgs84 {
        /// The UAV.
        uav: String,
    },
    /// A mission file could not be written.
    #[error(transparent)]
    Mission(#[from] mission::MissionError),
    /// A figure or the report could not be drawn.
    #[error("figure {name}: {source}")]
    Figure {
        /// The file (relative to the output folder).
        name: String,
        /// The drawing error.
        #[source]
        source: viz::VizError,
    },
    /// A manifest could not be serialised.
    #[error("{name}: cannot serialise: {source}")]
    Json {
        /// The file.
        name: String,
        /// The serialiser's error.
        #[source]
        source: serde_json::Error,
    },
    /// A plan folder read back is not what was expected.
    #[error("{}: {problem}", path.display())]
    PlanFolder {
        /// The file.
        path: PathBuf,
        /// What is wrong and what was expected.
        problem: String,
    },
    /// A file or folder could not be written.
    #[error("{}: {what}: {source}", path.display())]
    Io {
        /// The path.
        path: PathBuf,
        /// What was attempted.
        what: &'static str,
        /// The system's error.
        #[source]
        source: std::io::Error,
    },
}

impl From<crate::fleet::FleetError> for PlanError {
    fn from(e: crate::fleet::FleetError) -> Self {
        PlanError::Fleet(Box::new(e))
    }
}
