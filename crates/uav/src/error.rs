//! The crate's error type for building a path problem (team rules, "Errors"): every message
//! names the field, the value found and what was expected.

/// Why a [`crate::PathConfig`] (with its terrain) cannot become a problem.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ModelError {
    /// A field holds a value outside its domain.
    #[error("{field} = {value}: expected {expected}")]
    InvalidField {
        /// The field, e.g. `"threats[2].radius_m"`.
        field: String,
        /// The offending value, printed.
        value: String,
        /// What the field must hold.
        expected: String,
    },
    /// Start and goal coincide, so the path and its bounds are undefined.
    #[error("start = goal = ({x}, {y}, {agl_m} m AGL): expected distinct start and goal points")]
    StartEqualsGoal {
        /// Horizontal x of both points (problem frame).
        x: f64,
        /// Horizontal y of both points (problem frame).
        y: f64,
        /// Height above ground, metres.
        agl_m: f64,
    },
    /// The DEM holds a NoData cell; the path may need its height anywhere on the map.
    #[error(
        "terrain: NoData at row {row}, column {col} (0-based, row 0 north; model frame x = {x_m} m, \
         y = {y_m} m): expected a DEM without voids (fill them before planning)"
    )]
    TerrainNoData {
        /// 0-based row from the north edge.
        row: usize,
        /// 0-based column from the west edge.
        col: usize,
        /// Model-frame x of the cell centre, metres.
        x_m: f64,
        /// Model-frame y of the cell centre, metres.
        y_m: f64,
    },
}

impl ModelError {
    /// Shorthand for [`ModelError::InvalidField`].
    pub(crate) fn field(
        field: impl Into<String>,
        value: impl std::fmt::Display,
        expected: impl Into<String>,
    ) -> Self {
        Self::InvalidField {
            field: field.into(),
            value: value.to_string(),
            expected: expected.into(),
        }
    }
}
