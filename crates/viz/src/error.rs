//! [`VizError`]: every way rendering or writing a figure or report can fail.

use std::path::PathBuf;

/// Errors of the `viz` crate. Messages name the input field, the bad value and what was
/// expected, or the file that could not be written.
#[derive(Debug, thiserror::Error)]
pub enum VizError {
    /// An input value is out of its domain (NaN coordinate, length mismatch, bad index, ...).
    #[error("invalid {field}: got {value}, expected {expected}")]
    Invalid {
        /// Which input (e.g. `scene.paths[1].points[3]`).
        field: String,
        /// The offending value, formatted.
        value: String,
        /// What would have been accepted.
        expected: String,
    },
    /// The drawing library failed (a backend or font error).
    #[error("drawing the {figure} figure failed: {message}")]
    Draw {
        /// Which figure was being drawn.
        figure: &'static str,
        /// The library's message.
        message: String,
    },
    /// Encoding an image failed.
    #[error("encoding {what} failed: {message}")]
    Encode {
        /// What was being encoded (e.g. `PNG 1600x1200`).
        what: String,
        /// The encoder's message.
        message: String,
    },
    /// Serializing the report data failed.
    #[error("serializing the report data failed: {0}")]
    Json(#[from] serde_json::Error),
    /// Writing an output file failed.
    #[error("writing {path}: {source}")]
    Io {
        /// The destination file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
}

impl VizError {
    pub(crate) fn invalid(
        field: impl Into<String>,
        value: impl std::fmt::Display,
        expected: impl Into<String>,
    ) -> Self {
        Self::Invalid {
            field: field.into(),
            value: value.to_string(),
            expected: expected.into(),
        }
    }

    pub(crate) fn draw(figure: &'static str, e: impl std::fmt::Display) -> Self {
        Self::Draw {
            figure,
            message: e.to_string(),
        }
    }
}
