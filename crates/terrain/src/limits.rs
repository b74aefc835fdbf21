//! Resource limits checked by every reader **before** any large allocation, so a corrupt or
//! hostile header cannot make the program allocate gigabytes (team rules: never panic on bad
//! input).

use std::path::Path;

use crate::error::DemError;

/// Largest raster a reader accepts. The defaults allow 400 M cells (20 000 × 20 000; 1.6 GB of
/// f32 heights) and at most 100 000 cells per side.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReadLimits {
    /// Most rows or columns on one side.
    pub max_side: u64,
    /// Most cells in total.
    pub max_cells: u64,
}

impl Default for ReadLimits {
    fn default() -> Self {
        Self {
            max_side: 100_000,
            max_cells: 400_000_000,
        }
    }
}

impl ReadLimits {
    /// Errors when `rows × cols` is zero or exceeds the limits; returns the cell count.
    pub fn check(&self, path: &Path, rows: u64, cols: u64) -> Result<usize, DemError> {
        if rows == 0 || cols == 0 {
            return Err(DemError::format(
                path,
                format!("raster size {cols} columns x {rows} rows"),
                "at least one row and one column",
            ));
        }
        let cells = rows.checked_mul(cols);
        if rows > self.max_side
            || cols > self.max_side
            || cells.is_none_or(|c| c > self.max_cells)
            || usize::try_from(cells.unwrap_or(u64::MAX)).is_err()
        {
            return Err(DemError::TooLarge {
                path: path.to_path_buf(),
                rows,
                cols,
                max_side: self.max_side,
                max_cells: self.max_cells,
            });
        }
        Ok(cells.unwrap_or(0) as usize)
    }
}
