//! The crate's error type. Every message names the file (or `<memory>`), what was wrong and
//! what was expected (team rules, "Errors").

use std::path::PathBuf;

/// Everything that can go wrong reading, building or sampling a DEM.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum DemError {
    /// The file could not be opened or read.
    #[error("{path}: cannot read: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        #[source]
        source: std::io::Error,
    },
    /// The file could not be written (the message of `outfile` names the path).
    #[error("{source}")]
    Write {
        /// The file.
        path: PathBuf,
        /// The OS error, with the path.
        #[source]
        source: std::io::Error,
    },
    /// The content is malformed: `what` was found where `expected` was required.
    #[error("{path}: {what}; expected {expected}")]
    Format {
        /// The file (or `<memory>` for in-memory rasters).
        path: PathBuf,
        /// What was wrong (field and bad value).
        what: String,
        /// What was expected instead.
        expected: String,
    },
    /// The raster declares more cells than the configured [`crate::ReadLimits`] allow.
    #[error(
        "{path}: raster declares {cols} columns x {rows} rows; expected at most {max_side} per \
         side and {max_cells} cells in total (raise the limits `raster_side` and `raster_cells` \
         to accept it; firepath: `--limit raster_cells=N`)"
    )]
    TooLarge {
        /// The file.
        path: PathBuf,
        /// Declared rows.
        rows: u64,
        /// Declared columns.
        cols: u64,
        /// Largest accepted side.
        max_side: u64,
        /// Largest accepted cell count.
        max_cells: u64,
    },
    /// The file ends before the data it declares.
    #[error(
        "{path}: truncated: {what} needs bytes up to offset {needed} but the file has {len} bytes"
    )]
    Truncated {
        /// The file.
        path: PathBuf,
        /// Which part of the file is missing.
        what: String,
        /// The end offset that was needed.
        needed: u64,
        /// The actual file length.
        len: u64,
    },
    /// A sample needed a NoData cell (never silently replaced by 0).
    #[error(
        "terrain height needed at x = {x_m} m, y = {y_m} m (model frame) but DEM cell \
         (row {row}, col {col}) is NoData; expected a valid height there"
    )]
    NoData {
        /// Model-frame x of the requested point.
        x_m: f64,
        /// Model-frame y of the requested point.
        y_m: f64,
        /// 0-based row of the NoData cell.
        row: usize,
        /// 0-based column of the NoData cell.
        col: usize,
    },
    /// The DEM has NoData voids and the NoData rule is `error`.
    #[error(
        "DEM has {cells} NoData cells in {voids} void(s), the first at row {row}, col {col} \
         (0-based, row 0 north); expected none with the NoData rule \"error\" (use \
         `nodata = \"fill\"` or `\"no-fly\"` in [terrain], or --nodata)"
    )]
    Voids {
        /// NoData cells.
        cells: usize,
        /// 8-connected voids.
        voids: usize,
        /// Row of the first void cell.
        row: usize,
        /// Column of the first void cell.
        col: usize,
    },
    /// A parameter or coordinate is outside its valid range.
    #[error("invalid {what}: {value}; expected {expected}")]
    Invalid {
        /// The parameter.
        what: String,
        /// Its bad value.
        value: String,
        /// What is accepted.
        expected: String,
    },
    /// A valid file using a feature this crate does not read.
    #[error("{path}: unsupported {what}; supported: {supported}")]
    Unsupported {
        /// The file.
        path: PathBuf,
        /// The feature found.
        what: String,
        /// What is supported.
        supported: String,
    },
}

impl DemError {
    pub(crate) fn format(
        path: impl Into<PathBuf>,
        what: impl Into<String>,
        expected: impl Into<String>,
    ) -> Self {
        Self::Format {
            path: path.into(),
            what: what.into(),
            expected: expected.into(),
        }
    }

    pub(crate) fn invalid(
        what: impl Into<String>,
        value: impl ToString,
        expected: impl Into<String>,
    ) -> Self {
        Self::Invalid {
            what: what.into(),
            value: value.to_string(),
            expected: expected.into(),
        }
    }
}
