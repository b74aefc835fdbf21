//! Coordinate frames as types (spec `uav-model.md` §1 "Model frame").
//!
//! - [`RasterCell`]: 0-based (row, col) of a DEM cell, row 0 at the **north** edge (how GeoTIFF,
//!   ASCII grids and SPSO's `H(row, col)` store rasters).
//! - [`LocalPoint`]: the firepath model frame, metres, x east, y north, origin at the DEM's
//!   south-west corner. The centre of cell (row, col) is at
//!   x = (col + 0.5)·cell_w, y = (rows − row − 0.5)·cell_h.
//! - [`LatLon`]: geographic WGS84 (or GDA94, see `georef`) degrees.

use serde::{Deserialize, Serialize};

/// A 0-based raster cell; row 0 is the northern edge, col 0 the western edge.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct RasterCell {
    /// Row index from the north edge (0-based).
    pub row: usize,
    /// Column index from the west edge (0-based).
    pub col: usize,
}

impl RasterCell {
    /// A cell at `(row, col)`.
    pub const fn new(row: usize, col: usize) -> Self {
        Self { row, col }
    }

    /// The cell SPSO means by its 1-based `H(row, col)`; `None` for a zero index.
    pub fn from_one_based(row: usize, col: usize) -> Option<Self> {
        Some(Self {
            row: row.checked_sub(1)?,
            col: col.checked_sub(1)?,
        })
    }

    /// The cell SPSO reads at a raster position given as 1-based `x_col` (column) and `y_row`
    /// (row, 1 = north edge): its `H(round(y), round(x))`, with MATLAB's `round` (half away
    /// from zero, as [`f64::round`]). `None` when a rounded index is below 1 or not finite;
    /// whether it is inside a given DEM is for [`crate::Dem::height_at`] to say.
    ///
    /// Unlike [`crate::Dem::sample_nearest`] in the model frame, ties on the row go the way
    /// SPSO's do (`round(2.5) = 3`, the cell further south).
    ///
    /// ```
    /// use terrain::RasterCell;
    /// assert_eq!(RasterCell::from_spso_round(200.0, 100.0), Some(RasterCell::new(99, 199)));
    /// assert_eq!(RasterCell::from_spso_round(1.5, 2.5), Some(RasterCell::new(2, 1)));
    /// assert_eq!(RasterCell::from_spso_round(0.4, 3.0), None);
    /// ```
    pub fn from_spso_round(x_col: f64, y_row: f64) -> Option<Self> {
        let (c, r) = (x_col.round(), y_row.round());
        if !(c >= 1.0 && r >= 1.0 && c < usize::MAX as f64 && r < usize::MAX as f64) {
            return None;
        }
        Some(Self {
            row: r as usize - 1,
            col: c as usize - 1,
        })
    }
}

/// A point in the model frame: metres east (`x_m`) and north (`y_m`) of the DEM's
/// south-west corner.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LocalPoint {
    /// Metres east of the south-west corner.
    pub x_m: f64,
    /// Metres north of the south-west corner.
    pub y_m: f64,
}

impl LocalPoint {
    /// A point at `(x_m, y_m)`.
    pub const fn new(x_m: f64, y_m: f64) -> Self {
        Self { x_m, y_m }
    }
}

/// Geographic coordinates in decimal degrees (north and east positive).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LatLon {
    /// Latitude, degrees north (negative south).
    pub lat_deg: f64,
    /// Longitude, degrees east (negative west).
    pub lon_deg: f64,
}

impl LatLon {
    /// A position at `(lat_deg, lon_deg)`.
    pub const fn new(lat_deg: f64, lon_deg: f64) -> Self {
        Self { lat_deg, lon_deg }
    }
}
