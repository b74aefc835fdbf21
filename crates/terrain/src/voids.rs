//! NoData voids (spec `uav-model.md` §1 "Sampling": "NoData is never a silent 0: the scenario's
//! `[terrain] nodata` rule decides (`no-fly`: void cells are obstacles, see §3a; `fill`: small
//! voids interpolated at load; `error`: refuse, naming the DEM and the cell)"; issue 16 item 2).
//!
//! - [`NodataRule`] and [`Dem::apply_nodata_rule`]: voids are the 8-connected components of
//!   NoData cells. `fill` interpolates a void whose bounding box is at most
//!   [`MAX_FILL_CELLS`] cells across and which does not touch the raster edge, by inverse
//!   distance weighting (power 2, cell-centre distances) from all valid cells 8-adjacent to it —
//!   the idea of GDAL's `FillNodata` (`gdal_fillnodata.py`, which searches in four directions
//!   instead). Larger voids and voids touching the edge (a `gdalwarp` output's wedges: outside
//!   the data, not holes in it) stay void, i.e. no-fly.
//! - [`Dem::is_void_at`] and [`Dem::void_length_m`]: the queries the UAV model's void
//!   constraint needs; the second walks the cells a segment crosses exactly (Amanatides & Woo,
//!   "A fast voxel traversal algorithm for ray tracing", Eurographics 1987).

use serde::Serialize;

use crate::dem::Dem;
use crate::error::DemError;
use crate::frames::{LocalPoint, RasterCell};

/// Voids at most this many cells across (bounding box) are filled by the `fill` rule.
pub const MAX_FILL_CELLS: usize = 16;

/// What to do with NoData cells (`[terrain] nodata`, `--nodata`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum NodataRule {
    /// Void cells are unknown ground: paths must not cross them.
    NoFly,
    /// Interior voids at most [`MAX_FILL_CELLS`] across are interpolated from their rim; the
    /// others stay no-fly. The default: a LiDAR tile with a lake and a reprojected DEM with
    /// NoData edges both load, and only measured ground or small, enclosed gaps are flown over.
    #[default]
    Fill,
    /// Any void cell is an error.
    Error,
}

impl NodataRule {
    /// The rule's name as written in scenarios and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            NodataRule::NoFly => "no-fly",
            NodataRule::Fill => "fill",
            NodataRule::Error => "error",
        }
    }
}

impl std::str::FromStr for NodataRule {
    type Err = DemError;
    fn from_str(s: &str) -> Result<Self, DemError> {
        match s {
            "no-fly" => Ok(NodataRule::NoFly),
            "fill" => Ok(NodataRule::Fill),
            "error" => Ok(NodataRule::Error),
            _ => Err(DemError::invalid(
                "NoData rule",
                format!("{s:?}"),
                "\"no-fly\", \"fill\" or \"error\"",
            )),
        }
    }
}

impl std::fmt::Display for NodataRule {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// How many cells a [`NodataRule`] treated how.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct VoidReport {
    /// NoData cells before the rule.
    pub void_cells: usize,
    /// Separate voids (8-connected) before the rule.
    pub voids: usize,
    /// Cells filled by interpolation.
    pub filled_cells: usize,
    /// Voids filled.
    pub filled_voids: usize,
    /// Cells left void (no-fly).
    pub no_fly_cells: usize,
    /// Voids left (no-fly).
    pub no_fly_voids: usize,
}

impl VoidReport {
    /// One line for notes, e.g. `30 NoData cells in 1 void: 30 filled (1 void), 0 no-fly`.
    pub fn describe(&self) -> String {
        format!(
            "{} NoData cells in {} void(s): {} filled ({} void(s), at most {MAX_FILL_CELLS} \
             cells across, not at the edge), {} no-fly ({} void(s))",
            self.void_cells,
            self.voids,
            self.filled_cells,
            self.filled_voids,
            self.no_fly_cells,
            self.no_fly_voids
        )
    }
}

impl Dem {
    /// True when the cell at (row, col) is NoData (or non-finite); false outside the raster.
    pub fn is_void_cell(&self, cell: RasterCell) -> bool {
        cell.row < self.rows()
            && cell.col < self.cols()
            && self.is_nodata_value(self.heights()[cell.row * self.cols() + cell.col])
    }

    /// True when the model-frame point lies over a void cell. Points outside the raster are
    /// not over a void (the map bounds are checked elsewhere).
    pub fn is_void_at(&self, p: LocalPoint) -> bool {
        if !(p.x_m.is_finite() && p.y_m.is_finite()) {
            return false;
        }
        let ext = self.extent_m();
        if p.x_m < 0.0 || p.y_m < 0.0 || p.x_m > ext.max.x_m || p.y_m > ext.max.y_m {
            return false;
        }
        self.is_void_cell(self.cell_containing(p))
    }

    /// Horizontal length (m) of the segment `a`–`b` over void cells, walking every cell it
    /// crosses (exact up to rounding; the parts outside the raster count as not void).
    pub fn void_length_m(&self, a: LocalPoint, b: LocalPoint) -> f64 {
        if self.first_nodata_cell().is_none() {
            return 0.0;
        }
        let (w, h) = (self.cell_width_m(), self.cell_height_m());
        let (rows, cols) = (self.rows() as i64, self.cols() as i64);
        // Clip to the raster rectangle (Liang–Barsky) so the walk is bounded.
        let (dx, dy) = (b.x_m - a.x_m, b.y_m - a.y_m);
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        let ext = self.extent_m();
        for (p, q) in [
            (-dx, a.x_m),
            (dx, ext.max.x_m - a.x_m),
            (-dy, a.y_m),
            (dy, ext.max.y_m - a.y_m),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return 0.0;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
        let len = dx.hypot(dy);
        if t0.is_nan() || t1.is_nan() || t0 >= t1 || !len.is_finite() || len == 0.0 {
            return 0.0;
        }
        // Cell of the entry point (column from the west, row from the south).
        let (sx, sy) = (a.x_m + t0 * dx, a.y_m + t0 * dy);
        let mut c = ((sx / w).floor() as i64).clamp(0, cols - 1);
        let mut r = ((sy / h).floor() as i64).clamp(0, rows - 1);
        let step_c: i64 = if dx > 0.0 { 1 } else { -1 };
        let step_r: i64 = if dy > 0.0 { 1 } else { -1 };
        // Parameter t of the next vertical / horizontal cell boundary.
        let next = |i: i64, step: i64, size: f64, o: f64, d: f64| -> f64 {
            if d == 0.0 {
                f64::INFINITY
            } else {
                let edge = if step > 0 { (i + 1) as f64 } else { i as f64 } * size;
                (edge - o) / d
            }
        };
        let mut t_c = next(c, step_c, w, a.x_m, dx);
        let mut t_r = next(r, step_r, h, a.y_m, dy);
        let dt_c = if dx == 0.0 {
            f64::INFINITY
        } else {
            w / dx.abs()
        };
        let dt_r = if dy == 0.0 {
            f64::INFINITY
        } else {
            h / dy.abs()
        };
        let mut t = t0;
        let mut void = 0.0;
        loop {
            let t_exit = t_c.min(t_r).min(t1);
            let cell = RasterCell::new((rows - 1 - r) as usize, c as usize);
            if t_exit > t && self.is_void_cell(cell) {
                void += (t_exit - t) * len;
            }
            if t_exit >= t1 {
                break;
            }
            t = t_exit;
            if t_c <= t_r {
                c += step_c;
                t_c += dt_c;
            } else {
                r += step_r;
                t_r += dt_r;
            }
            if c < 0 || c >= cols || r < 0 || r >= rows {
                break;
            }
        }
        void
    }

    /// Applies a NoData rule: `error` fails on any void, `fill` interpolates small interior
    /// voids, `no-fly` keeps all voids. Returns the DEM and what was done.
    pub fn apply_nodata_rule(self, rule: NodataRule) -> Result<(Dem, VoidReport), DemError> {
        let Some(first) = self.first_nodata_cell() else {
            return Ok((self, VoidReport::default()));
        };
        let voids = self.void_components();
        let void_cells: usize = voids.iter().map(|v| v.cells.len()).sum();
        let mut report = VoidReport {
            void_cells,
            voids: voids.len(),
            no_fly_cells: void_cells,
            no_fly_voids: voids.len(),
            ..VoidReport::default()
        };
        match rule {
            NodataRule::Error => Err(DemError::Voids {
                cells: void_cells,
                voids: voids.len(),
                row: first.row,
                col: first.col,
            }),
            NodataRule::NoFly => Ok((self, report)),
            NodataRule::Fill => {
                let cols = self.cols();
                let mut heights = self.heights().to_vec();
                for v in &voids {
                    if !v.fillable(self.rows(), cols) {
                        continue;
                    }
                    let rim = self.rim(v);
                    if rim.is_empty() {
                        continue;
                    }
                    for &(r, c) in &v.cells {
                        let (mut sw, mut swh) = (0.0f64, 0.0f64);
                        for &(rr, rc, hv) in &rim {
                            let d2 =
                                (rr as f64 - r as f64).powi(2) + (rc as f64 - c as f64).powi(2);
                            let wgt = 1.0 / d2;
                            sw += wgt;
                            swh += wgt * hv;
                        }
                        heights[r * cols + c] = (swh / sw) as f32;
                    }
                    report.filled_cells += v.cells.len();
                    report.filled_voids += 1;
                }
                report.no_fly_cells -= report.filled_cells;
                report.no_fly_voids -= report.filled_voids;
                Ok((self.with_heights(heights)?, report))
            }
        }
    }

    /// The 8-connected components of void cells, in row-major order of their first cell.
    fn void_components(&self) -> Vec<Void> {
        let (rows, cols) = (self.rows(), self.cols());
        let mut seen = vec![false; rows * cols];
        let mut out = Vec::new();
        for start in 0..rows * cols {
            if seen[start] || !self.is_nodata_value(self.heights()[start]) {
                continue;
            }
            seen[start] = true;
            let mut stack = vec![start];
            let mut v = Void {
                cells: Vec::new(),
                r0: usize::MAX,
                r1: 0,
                c0: usize::MAX,
                c1: 0,
            };
            while let Some(i) = stack.pop() {
                let (r, c) = (i / cols, i % cols);
                v.cells.push((r, c));
                v.r0 = v.r0.min(r);
                v.r1 = v.r1.max(r);
                v.c0 = v.c0.min(c);
                v.c1 = v.c1.max(c);
                for (nr, nc) in neighbours(r, c, rows, cols) {
                    let j = nr * cols + nc;
                    if !seen[j] && self.is_nodata_value(self.heights()[j]) {
                        seen[j] = true;
                        stack.push(j);
                    }
                }
            }
            v.cells.sort_unstable();
            out.push(v);
        }
        out
    }

    /// Valid cells 8-adjacent to a void, with their heights, in row-major order.
    fn rim(&self, v: &Void) -> Vec<(usize, usize, f64)> {
        let (rows, cols) = (self.rows(), self.cols());
        let mut rim = Vec::new();
        for r in v.r0.saturating_sub(1)..=(v.r1 + 1).min(rows - 1) {
            for c in v.c0.saturating_sub(1)..=(v.c1 + 1).min(cols - 1) {
                let h = self.heights()[r * cols + c];
                if self.is_nodata_value(h) {
                    continue;
                }
                if neighbours(r, c, rows, cols)
                    .any(|(nr, nc)| v.cells.binary_search(&(nr, nc)).is_ok())
                {
                    rim.push((r, c, f64::from(h)));
                }
            }
        }
        rim
    }
}

/// One void: its cells (sorted) and bounding box.
struct Void {
    cells: Vec<(usize, usize)>,
    r0: usize,
    r1: usize,
    c0: usize,
    c1: usize,
}

impl Void {
    fn fillable(&self, rows: usize, cols: usize) -> bool {
        let across = (self.r1 - self.r0 + 1).max(self.c1 - self.c0 + 1);
        let at_edge = self.r0 == 0 || self.c0 == 0 || self.r1 == rows - 1 || self.c1 == cols - 1;
        across <= MAX_FILL_CELLS && !at_edge
    }
}

fn neighbours(
    r: usize,
    c: usize,
    rows: usize,
    cols: usize,
) -> impl Iterator<Item = (usize, usize)> {
    (-1i64..=1)
        .flat_map(|dr| (-1i64..=1).map(move |dc| (dr, dc)))
        .filter(|&d| d != (0, 0))
        .filter_map(move |(dr, dc)| {
            let (nr, nc) = (r as i64 + dr, c as i64 + dc);
            (nr >= 0 && nc >= 0 && nr < rows as i64 && nc < cols as i64)
                .then_some((nr as usize, nc as usize))
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    const ND: f32 = -9999.0;

    /// 40 × 30 plane h = 100 + column with a 3 × 4 interior hole, a 2-cell edge wedge and an
    /// 18-cell-wide interior band.
    fn holey() -> Dem {
        let (rows, cols) = (40, 30);
        let mut h: Vec<f32> = (0..rows * cols)
            .map(|i| 100.0 + (i % cols) as f32)
            .collect();
        for r in 5..8 {
            for c in 10..14 {
                h[r * cols + c] = ND;
            }
        }
        h[0] = ND;
        h[cols] = ND;
        for c in 5..23 {
            h[30 * cols + c] = ND;
        }
        Dem::new(rows, cols, 2.0, 2.0, h, Some(ND)).unwrap()
    }

    #[test]
    fn fill_fills_small_interior_voids_only() {
        let (dem, rep) = holey().apply_nodata_rule(NodataRule::Fill).unwrap();
        assert_eq!(rep.voids, 3);
        assert_eq!(rep.void_cells, 12 + 2 + 18);
        assert_eq!((rep.filled_voids, rep.filled_cells), (1, 12));
        assert_eq!((rep.no_fly_voids, rep.no_fly_cells), (2, 20));
        // Inverse-distance weights of a plane's rim: symmetric rim, exact plane in the middle
        // columns, and always between the rim's lowest and highest values.
        for r in 5..8 {
            for c in 10..14 {
                let v = dem.height_at(RasterCell::new(r, c)).unwrap();
                assert!((109.0..=114.0).contains(&v), "{v}");
            }
        }
        assert!(dem.height_at(RasterCell::new(0, 0)).is_none());
        assert!(dem.height_at(RasterCell::new(30, 10)).is_none());
        assert!(rep.describe().contains("12 filled"), "{}", rep.describe());
        // No-fly keeps everything; error refuses, naming the first void cell.
        let (kept, rep) = holey().apply_nodata_rule(NodataRule::NoFly).unwrap();
        assert_eq!(kept, holey());
        assert_eq!(rep.no_fly_cells, 32);
        let e = holey().apply_nodata_rule(NodataRule::Error).unwrap_err();
        assert!(e.to_string().contains("row 0, col 0"), "{e}");
        assert!("no_fly".parse::<NodataRule>().is_err());
        assert_eq!("no-fly".parse::<NodataRule>().unwrap(), NodataRule::NoFly);
    }

    #[test]
    fn void_queries() {
        let dem = holey();
        // Cell (5, 10) spans x 20..22 and y (40 - 6)·2 = 68..70.
        assert!(dem.is_void_at(LocalPoint::new(21.0, 69.0)));
        assert!(!dem.is_void_at(LocalPoint::new(19.0, 69.0)));
        assert!(!dem.is_void_at(LocalPoint::new(-1.0, 69.0)));
        // A horizontal segment through the hole's row: 4 cells of 2 m.
        let l = dem.void_length_m(LocalPoint::new(0.0, 65.0), LocalPoint::new(60.0, 65.0));
        assert!((l - 8.0).abs() < 1e-9, "{l}");
        // Reversed, and one that stops inside the hole.
        let l = dem.void_length_m(LocalPoint::new(60.0, 65.0), LocalPoint::new(0.0, 65.0));
        assert!((l - 8.0).abs() < 1e-9, "{l}");
        let l = dem.void_length_m(LocalPoint::new(0.0, 65.0), LocalPoint::new(21.0, 65.0));
        assert!((l - 1.0).abs() < 1e-9, "{l}");
        // Far outside the raster.
        assert_eq!(
            dem.void_length_m(LocalPoint::new(-50.0, -5.0), LocalPoint::new(-1.0, 500.0)),
            0.0
        );
    }

    #[test]
    fn void_length_matches_dense_sampling() {
        use rand::{Rng, SeedableRng};
        let dem = holey();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(16);
        for _ in 0..300 {
            let a = LocalPoint::new(rng.random_range(-10.0..70.0), rng.random_range(-10.0..90.0));
            let b = LocalPoint::new(rng.random_range(-10.0..70.0), rng.random_range(-10.0..90.0));
            let exact = dem.void_length_m(a, b);
            let n = 20_000;
            let len = (b.x_m - a.x_m).hypot(b.y_m - a.y_m);
            let hits = (0..n)
                .filter(|&i| {
                    let t = (i as f64 + 0.5) / n as f64;
                    dem.is_void_at(LocalPoint::new(
                        a.x_m + t * (b.x_m - a.x_m),
                        a.y_m + t * (b.y_m - a.y_m),
                    ))
                })
                .count();
            let approx = hits as f64 / n as f64 * len;
            // Each of the ≤ 2·(60 + 80)/2 boundary crossings misplaces at most one sample.
            assert!(
                (exact - approx).abs() <= 150.0 * len / n as f64 + 1e-9,
                "{a:?}-{b:?}: exact {exact}, sampled {approx}"
            );
        }
    }
}
