//! [`HeightGrid`]: a DEM reduced to at most `max_side × max_side` cells for drawing.
//!
//! Each output cell is the mean of the valid DEM cells of its block (a box filter), so the grid
//! covers exactly the DEM's extent (spec `uav-model.md` §1: the model frame starts at the DEM's
//! south-west corner) and smooth terrain keeps its peak heights within a fraction of the relief.
//! A block of NoData only is `NaN` (drawn as a gap, written to JSON as `null`).

use serde::{Deserialize, Serialize};
use terrain::Dem;

/// A coarse, row-major height grid (row 0 north) covering `[0, width_m] × [0, height_m]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HeightGrid {
    /// Rows (north-south).
    pub rows: usize,
    /// Columns (east-west).
    pub cols: usize,
    /// East-west extent of the whole grid (m), equal to the DEM's.
    pub width_m: f64,
    /// North-south extent of the whole grid (m), equal to the DEM's.
    pub height_m: f64,
    /// Row-major heights (m), row 0 north; `NaN` where a block had no valid cell.
    pub heights_m: Vec<f64>,
}

impl HeightGrid {
    /// Downsamples `dem` so neither side exceeds `max_side` cells (at least 2).
    ///
    /// ```
    /// use terrain::Dem;
    /// let dem = Dem::new(4, 4, 10.0, 10.0, (0..16).map(|v| v as f32).collect(), None).unwrap();
    /// let g = viz::HeightGrid::from_dem(&dem, 2);
    /// assert_eq!((g.rows, g.cols, g.width_m, g.height_m), (2, 2, 40.0, 40.0));
    /// assert_eq!(g.heights_m[0], (0.0 + 1.0 + 4.0 + 5.0) / 4.0);
    /// ```
    pub fn from_dem(dem: &Dem, max_side: usize) -> Self {
        let max_side = max_side.max(2);
        let (r0, c0) = (dem.rows(), dem.cols());
        let rows = r0.min(max_side);
        let cols = c0.min(max_side);
        let src = dem.heights();
        let mut heights_m = Vec::with_capacity(rows * cols);
        for i in 0..rows {
            let (ra, rb) = (i * r0 / rows, ((i + 1) * r0 / rows).max(i * r0 / rows + 1));
            for j in 0..cols {
                let (ca, cb) = (j * c0 / cols, ((j + 1) * c0 / cols).max(j * c0 / cols + 1));
                let mut sum = 0.0;
                let mut n = 0usize;
                for r in ra..rb {
                    for &v in &src[r * c0 + ca..r * c0 + cb] {
                        if !dem.is_nodata_value(v) {
                            sum += f64::from(v);
                            n += 1;
                        }
                    }
                }
                heights_m.push(if n == 0 { f64::NAN } else { sum / n as f64 });
            }
        }
        let ext = dem.extent_m();
        Self {
            rows,
            cols,
            width_m: ext.width_m(),
            height_m: ext.height_m(),
            heights_m,
        }
    }

    /// East-west size of one cell (m).
    pub fn cell_width_m(&self) -> f64 {
        self.width_m / self.cols as f64
    }

    /// North-south size of one cell (m).
    pub fn cell_height_m(&self) -> f64 {
        self.height_m / self.rows as f64
    }

    /// Model-frame x of column `j`'s centre (m).
    pub fn x_of_col(&self, j: usize) -> f64 {
        (j as f64 + 0.5) * self.cell_width_m()
    }

    /// Model-frame y of row `i`'s centre (m); row 0 is the north edge.
    pub fn y_of_row(&self, i: usize) -> f64 {
        (self.rows as f64 - i as f64 - 0.5) * self.cell_height_m()
    }

    /// Height at (row, col); `NaN` on a gap.
    pub fn at(&self, row: usize, col: usize) -> f64 {
        self.heights_m[row * self.cols + col]
    }

    /// The lowest and highest valid heights, or `None` when every cell is a gap.
    pub fn range_m(&self) -> Option<(f64, f64)> {
        let mut it = self.heights_m.iter().copied().filter(|v| v.is_finite());
        let first = it.next()?;
        Some(it.fold((first, first), |(lo, hi), v| (lo.min(v), hi.max(v))))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bump_dem(rows: usize, cols: usize, cell: f64) -> Dem {
        let mut h = Vec::with_capacity(rows * cols);
        for r in 0..rows {
            for c in 0..cols {
                let x = (c as f64 + 0.5) / cols as f64 - 0.5;
                let y = (r as f64 + 0.5) / rows as f64 - 0.5;
                h.push((100.0 + 200.0 * (-(x * x + y * y) / 0.08).exp()) as f32);
            }
        }
        Dem::new(rows, cols, cell, cell, h, None).unwrap()
    }

    #[test]
    fn downsampling_keeps_extent_and_peak() {
        let dem = bump_dem(300, 450, 5.0);
        let g = HeightGrid::from_dem(&dem, 100);
        assert_eq!((g.rows, g.cols), (100, 100));
        assert_eq!(g.width_m, 450.0 * 5.0);
        assert_eq!(g.height_m, 300.0 * 5.0);
        let true_max = dem.heights().iter().fold(f32::MIN, |a, &b| a.max(b)) as f64;
        let true_min = dem.heights().iter().fold(f32::MAX, |a, &b| a.min(b)) as f64;
        let (lo, hi) = g.range_m().unwrap();
        // Box means never exceed the true range, and a smooth peak loses < 1 % of the relief.
        assert!(hi <= true_max + 1e-9 && lo >= true_min - 1e-9);
        assert!(
            true_max - hi < 0.01 * (true_max - true_min),
            "{true_max} vs {hi}"
        );
        // The coarse cell centres still span the map symmetrically.
        assert!((g.x_of_col(0) - (g.width_m - g.x_of_col(g.cols - 1))).abs() < 1e-9);
        assert!((g.y_of_row(0) - (g.height_m - g.y_of_row(g.rows - 1))).abs() < 1e-9);
    }

    #[test]
    fn small_dem_is_kept_and_nodata_blocks_are_gaps() {
        let dem = Dem::new(
            2,
            3,
            1.0,
            1.0,
            vec![1.0, -9999.0, 3.0, 4.0, 5.0, -9999.0],
            Some(-9999.0),
        )
        .unwrap();
        let g = HeightGrid::from_dem(&dem, 10);
        assert_eq!((g.rows, g.cols), (2, 3));
        assert!(g.at(0, 1).is_nan());
        assert_eq!(g.at(1, 1), 5.0);
        assert_eq!(g.range_m(), Some((1.0, 5.0)));
        let g2 = HeightGrid::from_dem(&dem, 1);
        assert_eq!((g2.rows, g2.cols), (2, 2));
    }
}
