//! The [`Dem`] type: a row-major grid of ground heights and its sampling in the model frame
//! (spec `uav-model.md` §1 "Sampling").
//!
//! Sampling rules:
//! - **bilinear** between pixel centres; outside the pixel-centre extent the position is clamped
//!   to the nearest edge (so the outer half cell repeats the edge values);
//! - **nearest**: the cell containing the point (clamped to the raster);
//! - a NoData cell with non-zero weight is an error naming the coordinates, never a silent 0.
//!
//! Non-finite stored heights (NaN, ±∞) are treated as NoData whatever the declared NoData value.

use std::sync::Arc;

use crate::error::DemError;
use crate::frames::{LocalPoint, RasterCell};
use crate::georef::GeoReference;
use crate::model_frame::ModelFrame;
use crate::projection::CrsTransform;

/// A digital elevation model: `rows × cols` heights in metres, row 0 the northern edge.
#[derive(Debug, Clone, PartialEq)]
pub struct Dem {
    rows: usize,
    cols: usize,
    cell_width_m: f64,
    cell_height_m: f64,
    heights: Vec<f32>,
    nodata: Option<f32>,
    georef: Option<GeoReference>,
    /// Row-major index of the first NoData cell, found once here: every path problem on the
    /// DEM asks for it, and on a 1 M-cell raster the scan was 3 % of a fleet plan.
    first_nodata: Option<usize>,
    /// The georeference's CRS as a projection (`None`: no CRS we can transform).
    crs_transform: Option<Arc<CrsTransform>>,
    /// How the model frame was chosen for that CRS.
    frame: Option<ModelFrame>,
    /// Bands in the source file (this DEM holds one of them).
    band_count: usize,
}

/// The rectangle covered by the DEM in the model frame (`min` is always the origin).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LocalExtent {
    /// South-west corner.
    pub min: LocalPoint,
    /// North-east corner.
    pub max: LocalPoint,
}

impl LocalExtent {
    /// East-west size in metres.
    pub fn width_m(&self) -> f64 {
        self.max.x_m - self.min.x_m
    }
    /// North-south size in metres.
    pub fn height_m(&self) -> f64 {
        self.max.y_m - self.min.y_m
    }
}

/// Summary statistics over the valid (non-NoData) cells.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DemStats {
    /// Lowest valid height (m); `NaN` when no cell is valid.
    pub min_m: f64,
    /// Highest valid height (m); `NaN` when no cell is valid.
    pub max_m: f64,
    /// Mean valid height (m), summed sequentially in f64; `NaN` when no cell is valid.
    pub mean_m: f64,
    /// Number of valid cells.
    pub valid_count: usize,
    /// Number of NoData (or non-finite) cells.
    pub nodata_count: usize,
}

impl Dem {
    /// Builds a DEM from row-major heights (row 0 north).
    ///
    /// Fails when `heights.len() != rows * cols`, a side is 0, or a cell size is not finite
    /// and positive.
    ///
    /// ```
    /// use terrain::{Dem, LocalPoint};
    /// // 2 × 2 cells of 10 m; north row 10, 20; south row 30, 40.
    /// let dem = Dem::new(2, 2, 10.0, 10.0, vec![10.0, 20.0, 30.0, 40.0], None).unwrap();
    /// // The middle of the DEM is the average of the four pixel centres.
    /// let h = dem.sample_bilinear(LocalPoint::new(10.0, 10.0)).unwrap();
    /// assert!((h - 25.0).abs() < 1e-12);
    /// ```
    pub fn new(
        rows: usize,
        cols: usize,
        cell_width_m: f64,
        cell_height_m: f64,
        heights: Vec<f32>,
        nodata: Option<f32>,
    ) -> Result<Self, DemError> {
        if rows == 0 || cols == 0 {
            return Err(DemError::invalid(
                "DEM size",
                format!("{cols} columns x {rows} rows"),
                "at least one row and one column",
            ));
        }
        let n = rows.checked_mul(cols).ok_or_else(|| {
            DemError::invalid(
                "DEM size",
                format!("{cols} x {rows}"),
                "rows*cols to fit in memory",
            )
        })?;
        if heights.len() != n {
            return Err(DemError::invalid(
                "height count",
                heights.len(),
                format!("rows*cols = {rows}*{cols} = {n}"),
            ));
        }
        check_cell("cell width (m)", cell_width_m)?;
        check_cell("cell height (m)", cell_height_m)?;
        // Huge cells on many columns overflow the extent, and every model-frame position
        // with it.
        let (w_m, h_m) = (cols as f64 * cell_width_m, rows as f64 * cell_height_m);
        if !(w_m.is_finite() && h_m.is_finite()) {
            return Err(DemError::invalid(
                "DEM extent (cols x cell width, rows x cell height), m",
                format!("{w_m} x {h_m}"),
                "finite sizes",
            ));
        }
        let first_nodata = heights
            .iter()
            .position(|&v| !v.is_finite() || nodata == Some(v));
        Ok(Self {
            rows,
            cols,
            cell_width_m,
            cell_height_m,
            heights,
            nodata,
            georef: None,
            first_nodata,
            crs_transform: None,
            frame: None,
            band_count: 1,
        })
    }

    /// Attaches a georeference (how raster positions map to a CRS).
    pub fn with_georef(mut self, georef: GeoReference) -> Self {
        self.georef = Some(georef);
        self
    }

    /// Records how many bands the source file has.
    pub fn with_band_count(mut self, bands: usize) -> Self {
        self.band_count = bands.max(1);
        self
    }

    /// Bands in the source file (1 for single-band sources).
    pub fn band_count(&self) -> usize {
        self.band_count
    }

    /// The same DEM (georeference, CRS, frame) with new row-major heights of the same size.
    pub fn with_heights(mut self, heights: Vec<f32>) -> Result<Self, DemError> {
        if heights.len() != self.heights.len() {
            return Err(DemError::invalid(
                "height count",
                heights.len(),
                format!("rows*cols = {}", self.heights.len()),
            ));
        }
        self.first_nodata = heights
            .iter()
            .position(|&v| !v.is_finite() || self.nodata == Some(v));
        self.heights = heights;
        Ok(self)
    }

    /// Attaches the CRS transform of the georeference and the model frame chosen for it
    /// ([`crate::model_frame::choose`]); the model-frame cell size becomes the frame's.
    pub fn with_crs_transform(mut self, t: CrsTransform, frame: ModelFrame) -> Self {
        self.cell_width_m = frame.cell_width_m;
        self.cell_height_m = frame.cell_height_m;
        self.crs_transform = Some(Arc::new(t));
        self.frame = Some(frame);
        self
    }

    /// The CRS transform, when the georeference's CRS is one we can transform.
    pub fn crs_transform(&self) -> Option<&CrsTransform> {
        self.crs_transform.as_deref()
    }

    /// The model frame chosen for the CRS (native grid or local affine), if georeferenced
    /// with a known CRS.
    pub fn model_frame(&self) -> Option<&ModelFrame> {
        self.frame.as_ref()
    }

    /// Overrides the cell size (both directions) used by the model frame. SPSO and the paper's
    /// scenarios treat one cell as 1 m; the georeference (if any) is unchanged, so
    /// [`Dem::to_wgs84`] still finds the right place on Earth through the raster position.
    pub fn with_cell_size_m(mut self, cell_m: f64) -> Result<Self, DemError> {
        check_cell("cell size override (m)", cell_m)?;
        let (w_m, h_m) = (self.cols as f64 * cell_m, self.rows as f64 * cell_m);
        if !(w_m.is_finite() && h_m.is_finite()) {
            return Err(DemError::invalid(
                "DEM extent with the cell size override (cols x cell, rows x cell), m",
                format!("{w_m} x {h_m}"),
                "finite sizes",
            ));
        }
        self.cell_width_m = cell_m;
        self.cell_height_m = cell_m;
        Ok(self)
    }

    /// Number of rows (north-south).
    pub fn rows(&self) -> usize {
        self.rows
    }
    /// Number of columns (east-west).
    pub fn cols(&self) -> usize {
        self.cols
    }
    /// East-west size of one cell in metres (model frame).
    pub fn cell_width_m(&self) -> f64 {
        self.cell_width_m
    }
    /// North-south size of one cell in metres (model frame).
    pub fn cell_height_m(&self) -> f64 {
        self.cell_height_m
    }
    /// Row-major heights, row 0 north.
    pub fn heights(&self) -> &[f32] {
        &self.heights
    }
    /// The declared NoData value, if any.
    pub fn nodata(&self) -> Option<f32> {
        self.nodata
    }
    /// The georeference, if the source had one.
    pub fn georef(&self) -> Option<&GeoReference> {
        self.georef.as_ref()
    }

    /// The model-frame rectangle covered by the cells (not just their centres).
    pub fn extent_m(&self) -> LocalExtent {
        LocalExtent {
            min: LocalPoint::new(0.0, 0.0),
            max: LocalPoint::new(
                self.cols as f64 * self.cell_width_m,
                self.rows as f64 * self.cell_height_m,
            ),
        }
    }

    /// The model-frame centre of a cell (which need not be inside the raster).
    pub fn cell_centre(&self, cell: RasterCell) -> LocalPoint {
        LocalPoint::new(
            (cell.col as f64 + 0.5) * self.cell_width_m,
            (self.rows as f64 - cell.row as f64 - 0.5) * self.cell_height_m,
        )
    }

    /// The first NoData cell in row-major order (row 0 north), if any.
    pub fn first_nodata_cell(&self) -> Option<RasterCell> {
        self.first_nodata
            .map(|i| RasterCell::new(i / self.cols, i % self.cols))
    }

    /// True when the stored value is NoData (the declared value, or non-finite).
    pub fn is_nodata_value(&self, v: f32) -> bool {
        !v.is_finite() || self.nodata == Some(v)
    }

    /// The height of a cell; `None` outside the raster or on NoData.
    pub fn height_at(&self, cell: RasterCell) -> Option<f32> {
        if cell.row >= self.rows || cell.col >= self.cols {
            return None;
        }
        let v = self.heights[cell.row * self.cols + cell.col];
        (!self.is_nodata_value(v)).then_some(v)
    }

    /// Valid height at (row, col) or the NoData error for the requested point `p`.
    #[inline]
    fn valid(&self, row: usize, col: usize, p: LocalPoint) -> Result<f64, DemError> {
        let v = self.heights[row * self.cols + col];
        if self.is_nodata_value(v) {
            Err(DemError::NoData {
                x_m: p.x_m,
                y_m: p.y_m,
                row,
                col,
            })
        } else {
            Ok(f64::from(v))
        }
    }

    fn check_point(p: LocalPoint) -> Result<(), DemError> {
        if p.x_m.is_finite() && p.y_m.is_finite() {
            Ok(())
        } else {
            Err(DemError::invalid(
                "sample position",
                format!("x = {} m, y = {} m", p.x_m, p.y_m),
                "finite model-frame coordinates",
            ))
        }
    }

    /// Bilinear height at a model-frame point, clamped to the pixel-centre extent.
    ///
    /// Exact (up to rounding) on planar terrain. A NoData cell with non-zero weight is an error.
    pub fn sample_bilinear(&self, p: LocalPoint) -> Result<f64, DemError> {
        Self::check_point(p)?;
        // Fractional pixel-centre coordinates: column from the west, row from the north.
        let fc = (p.x_m / self.cell_width_m - 0.5).clamp(0.0, (self.cols - 1) as f64);
        let fr = (self.rows as f64 - p.y_m / self.cell_height_m - 0.5)
            .clamp(0.0, (self.rows - 1) as f64);
        let c0 = (fc.floor() as usize).min(self.cols.saturating_sub(2));
        let r0 = (fr.floor() as usize).min(self.rows.saturating_sub(2));
        let tc = fc - c0 as f64;
        let tr = fr - r0 as f64;
        let c1 = (c0 + 1).min(self.cols - 1);
        let r1 = (r0 + 1).min(self.rows - 1);
        let at = |r: usize, c: usize| self.heights[r * self.cols + c];
        let mut v = [at(r0, c0), at(r0, c1), at(r1, c0), at(r1, c1)];
        if v.iter().any(|&h| self.is_nodata_value(h)) {
            // A NoData neighbour is an error only when it has weight (the point is not exactly
            // on the row/column of valid centres next to it).
            let cells = [(r0, c0), (r0, c1), (r1, c0), (r1, c1)];
            let weighted = [
                tr < 1.0 && tc < 1.0,
                tr < 1.0 && tc > 0.0,
                tr > 0.0 && tc < 1.0,
                tr > 0.0 && tc > 0.0,
            ];
            for k in 0..4 {
                if self.is_nodata_value(v[k]) {
                    if weighted[k] {
                        let (row, col) = cells[k];
                        return Err(DemError::NoData {
                            x_m: p.x_m,
                            y_m: p.y_m,
                            row,
                            col,
                        });
                    }
                    v[k] = 0.0;
                }
            }
        }
        // (1 − t)·a + t·b is exact at t = 0 and t = 1, so pixel centres return stored values.
        let [v00, v01, v10, v11] = v.map(f64::from);
        let top = (1.0 - tc) * v00 + tc * v01;
        let bottom = (1.0 - tc) * v10 + tc * v11;
        Ok((1.0 - tr) * top + tr * bottom)
    }

    /// The cell containing a model-frame point, clamped to the raster.
    pub fn cell_containing(&self, p: LocalPoint) -> RasterCell {
        let col = (p.x_m / self.cell_width_m)
            .floor()
            .clamp(0.0, (self.cols - 1) as f64) as usize;
        let row_from_south = (p.y_m / self.cell_height_m)
            .floor()
            .clamp(0.0, (self.rows - 1) as f64) as usize;
        RasterCell::new(self.rows - 1 - row_from_south, col)
    }

    /// Height of the cell containing the point (clamped to the raster). Away from cell
    /// boundaries this is SPSO's `H(round(y), round(x))` on raster coordinates; for exact
    /// parity (ties, no clamping) use [`RasterCell::from_spso_round`] with [`Dem::height_at`].
    pub fn sample_nearest(&self, p: LocalPoint) -> Result<f64, DemError> {
        Self::check_point(p)?;
        let cell = self.cell_containing(p);
        self.valid(cell.row, cell.col, p)
    }

    /// Places the DEM on Earth with a local tangent plane whose south-west corner is at
    /// `sw_corner` (for synthetic terrain; see [`GeoReference::local_origin`]).
    pub fn with_local_origin(self, sw_corner: crate::LatLon) -> Self {
        let g = GeoReference::local_origin(sw_corner, &self);
        self.with_georef(g)
    }

    /// Map coordinates (in the georeference's CRS units) of a model-frame point; `None` without
    /// a georeference. Goes through the raster position, so it stays right after
    /// [`Dem::with_cell_size_m`].
    pub fn to_map(&self, p: LocalPoint) -> Option<(f64, f64)> {
        let g = self.georef.as_ref()?;
        let col_f = p.x_m / self.cell_width_m;
        let row_f = self.rows as f64 - p.y_m / self.cell_height_m;
        Some(g.raster_to_map(col_f, row_f))
    }

    /// WGS84 latitude/longitude of a model-frame point; `None` without a georeference or when
    /// the CRS is not one this crate can invert (UTM/MGA on GRS80, geographic, local tangent).
    /// GDA94 coordinates are returned as WGS84 (1–2 m apart; see `georef`).
    pub fn to_wgs84(&self, p: LocalPoint) -> Option<crate::LatLon> {
        let (x, y) = self.to_map(p)?;
        let g = self.georef.as_ref()?;
        // UTM/MGA on GRS80 keeps our own Krüger-series inverse (matches PROJ to < 1 mm, and
        // keeps earlier outputs bit for bit); other CRSs go through the projection library.
        match (&self.crs_transform, g.crs.utm_zone()) {
            (Some(t), None) => t.map_to_wgs84(x, y),
            _ => g.map_to_wgs84(x, y),
        }
    }

    /// Latitude/longitude of a model-frame point in the DEM's **own** geodetic datum (GDA94
    /// for EPSG:28348, OSGB36 for EPSG:27700), as PROJ's inverse projection gives it; `None`
    /// without a CRS transform.
    pub fn to_geodetic(&self, p: LocalPoint) -> Option<crate::LatLon> {
        let (x, y) = self.to_map(p)?;
        self.crs_transform.as_ref()?.map_to_geodetic(x, y)
    }

    /// Minimum, maximum, mean and NoData count over the whole raster.
    pub fn stats(&self) -> DemStats {
        let mut min = f64::INFINITY;
        let mut max = f64::NEG_INFINITY;
        let mut sum = 0.0f64;
        let mut valid = 0usize;
        for &v in &self.heights {
            if self.is_nodata_value(v) {
                continue;
            }
            let v = f64::from(v);
            min = min.min(v);
            max = max.max(v);
            sum += v;
            valid += 1;
        }
        let nodata_count = self.heights.len() - valid;
        if valid == 0 {
            return DemStats {
                min_m: f64::NAN,
                max_m: f64::NAN,
                mean_m: f64::NAN,
                valid_count: 0,
                nodata_count,
            };
        }
        DemStats {
            min_m: min,
            max_m: max,
            mean_m: sum / valid as f64,
            valid_count: valid,
            nodata_count,
        }
    }
}

fn check_cell(what: &str, v: f64) -> Result<(), DemError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(DemError::invalid(
            what,
            v,
            "a finite positive number of metres",
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ramp(rows: usize, cols: usize, cell: f64) -> Dem {
        // h = 3 + 0.5·x + 0.25·y evaluated at pixel centres: planar terrain.
        let mut h = Vec::new();
        for r in 0..rows {
            for c in 0..cols {
                let x = (c as f64 + 0.5) * cell;
                let y = (rows as f64 - r as f64 - 0.5) * cell;
                h.push((3.0 + 0.5 * x + 0.25 * y) as f32);
            }
        }
        Dem::new(rows, cols, cell, cell, h, None).unwrap()
    }

    #[test]
    fn bilinear_is_exact_on_a_plane() {
        let dem = ramp(7, 9, 2.0);
        for i in 0..50 {
            for j in 0..40 {
                // Only inside the pixel-centre extent [1, 17] × [1, 13].
                let x = 1.0 + 16.0 * i as f64 / 49.0;
                let y = 1.0 + 12.0 * j as f64 / 39.0;
                let h = dem.sample_bilinear(LocalPoint::new(x, y)).unwrap();
                let want = 3.0 + 0.5 * x + 0.25 * y;
                assert!((h - want).abs() < 1e-9, "({x},{y}): {h} vs {want}");
            }
        }
    }

    #[test]
    fn bilinear_clamps_outside_centres() {
        let dem = ramp(3, 4, 1.0);
        // West of the first centre column: same as on it.
        let a = dem.sample_bilinear(LocalPoint::new(-5.0, 1.5)).unwrap();
        let b = dem.sample_bilinear(LocalPoint::new(0.5, 1.5)).unwrap();
        assert_eq!(a, b);
        let c = dem.sample_bilinear(LocalPoint::new(100.0, 100.0)).unwrap();
        assert_eq!(c, f64::from(dem.height_at(RasterCell::new(0, 3)).unwrap()));
    }

    #[test]
    fn centre_convention_and_nearest() {
        let dem = ramp(3, 4, 5.0);
        let cell = RasterCell::new(0, 2);
        let p = dem.cell_centre(cell);
        assert_eq!(p, LocalPoint::new(12.5, 12.5));
        assert_eq!(dem.cell_containing(p), cell);
        assert_eq!(
            dem.sample_nearest(p).unwrap(),
            f64::from(dem.height_at(cell).unwrap())
        );
        assert_eq!(
            dem.sample_bilinear(p).unwrap(),
            f64::from(dem.height_at(cell).unwrap())
        );
        assert_eq!(dem.height_at(RasterCell::new(3, 0)), None);
    }

    #[test]
    fn nodata_is_an_error_naming_the_point() {
        let mut h = vec![1.0f32; 9];
        h[4] = -9999.0;
        let dem = Dem::new(3, 3, 1.0, 1.0, h, Some(-9999.0)).unwrap();
        assert_eq!(dem.height_at(RasterCell::new(1, 1)), None);
        let err = dem.sample_bilinear(LocalPoint::new(1.2, 1.7)).unwrap_err();
        match &err {
            DemError::NoData { row, col, x_m, .. } => {
                assert_eq!((*row, *col), (1, 1));
                assert_eq!(*x_m, 1.2);
            }
            e => panic!("unexpected {e}"),
        }
        assert!(err.to_string().contains("x = 1.2 m"));
        // At an exact neighbouring centre the NoData cell has zero weight.
        assert_eq!(dem.sample_bilinear(LocalPoint::new(0.5, 0.5)).unwrap(), 1.0);
        let s = dem.stats();
        assert_eq!((s.nodata_count, s.valid_count), (1, 8));
        assert_eq!((s.min_m, s.max_m, s.mean_m), (1.0, 1.0, 1.0));
        assert_eq!(dem.first_nodata_cell(), Some(RasterCell::new(1, 1)));
    }

    #[test]
    fn the_first_nodata_cell_counts_declared_and_non_finite_values() {
        let h = vec![1.0, 2.0, -9999.0, f32::NAN, 5.0, 6.0];
        let declared = Dem::new(2, 3, 1.0, 1.0, h.clone(), Some(-9999.0)).unwrap();
        assert_eq!(declared.first_nodata_cell(), Some(RasterCell::new(0, 2)));
        // Without a declared value only the NaN (row 1, column 0) is NoData.
        let undeclared = Dem::new(2, 3, 1.0, 1.0, h, None).unwrap();
        assert_eq!(undeclared.first_nodata_cell(), Some(RasterCell::new(1, 0)));
        let full = Dem::new(1, 2, 1.0, 1.0, vec![1.0, 2.0], Some(0.0)).unwrap();
        assert_eq!(full.first_nodata_cell(), None);
    }

    #[test]
    fn single_row_and_column_rasters_sample() {
        let dem = Dem::new(1, 3, 1.0, 1.0, vec![0.0, 1.0, 2.0], None).unwrap();
        let h = dem.sample_bilinear(LocalPoint::new(1.5, 7.0)).unwrap();
        assert_eq!(h, 1.0);
        let dem = Dem::new(1, 1, 1.0, 1.0, vec![4.0], None).unwrap();
        assert_eq!(dem.sample_bilinear(LocalPoint::new(0.3, 0.9)).unwrap(), 4.0);
    }

    #[test]
    fn bad_construction_and_points_are_errors() {
        assert!(Dem::new(0, 3, 1.0, 1.0, vec![], None).is_err());
        assert!(Dem::new(2, 2, 1.0, 1.0, vec![0.0; 3], None).is_err());
        assert!(Dem::new(1, 1, 0.0, 1.0, vec![0.0], None).is_err());
        // Finite cells, infinite extent (2 x 1e308 m).
        let e = Dem::new(1, 2, 1e308, 1.0, vec![0.0; 2], None).unwrap_err();
        assert!(
            e.to_string().contains("DEM extent") && e.to_string().contains("inf x 1"),
            "{e}"
        );
        let two = Dem::new(2, 1, 1.0, 1.0, vec![0.0; 2], None).unwrap();
        assert!(two.with_cell_size_m(1e308).is_err());
        let dem = Dem::new(1, 1, 1.0, 1.0, vec![4.0], None).unwrap();
        assert!(dem.sample_bilinear(LocalPoint::new(f64::NAN, 0.0)).is_err());
        assert!(dem.clone().with_cell_size_m(-1.0).is_err());
        let d = dem.with_cell_size_m(2.0).unwrap();
        assert_eq!(d.extent_m().max, LocalPoint::new(2.0, 2.0));
    }
}
