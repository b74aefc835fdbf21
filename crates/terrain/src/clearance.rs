//! Terrain clearance along a 3-D segment, naive and with a max-height pyramid (spec
//! `uav-model.md` §4 "clearance": sampled at most one DEM cell apart, deficits below the
//! required clearance summed; a block is skipped when the segment's lowest absolute altitude
//! over it minus the block maximum exceeds the clearance).
//!
//! **Samples.** A segment a→b whose horizontal length is L gets n = max(1, ⌈L / s⌉) intervals,
//! s = min(cell width, cell height), and n + 1 samples at t = i/n (both ends included). At each
//! sample, AGL = z(t) − h(t) with h bilinear ([`Dem::sample_bilinear`]) and
//! `deficit_sum_m = Σ max(0, required_m − AGL)`.
//!
//! **Pyramid.** [`MaxPyramid`] holds per-block maxima for blocks of 2, 4, 8, … cells (each
//! level the 2×2 maximum of the previous one), a NoData cell making its blocks +∞ so they are
//! never skipped. The fast method bisects the sample index range: for a run of samples it takes
//! the cells the bilinear footprints of the run can touch (the 2 × 2 neighbours of every
//! position between its end points, with 10⁻⁶ cell of slack for rounding), bounds the terrain
//! by the ≤ 3 × 3 blocks of the finest level whose side is at least half the rectangle's, and
//! skips the run when `min(z) − bound > required_m + 1e-6`; otherwise
//! it halves the run, down to a few samples evaluated exactly. The samples evaluated are the
//! naive method's samples (same formula), visited in the same order, so the deficit sum is
//! bit-identical and any NoData error is the same one. Skipped samples have AGL above the
//! requirement, so their deficit is exactly zero.
//!
//! **Minimum AGL.** The naive method reports the exact minimum. The fast method reports the
//! minimum over evaluated samples and the lower bounds of skipped runs: exact whenever it is
//! below `required_m` (such a sample is never skipped), otherwise a lower bound that is still
//! ≥ `required_m`; [`SegmentClearance::min_agl_exact`] says which.

use crate::dem::Dem;
use crate::error::DemError;
use crate::frames::LocalPoint;

/// A point in the model frame with **absolute** altitude (metres above the DEM datum).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Point3 {
    /// Metres east of the DEM's south-west corner.
    pub x_m: f64,
    /// Metres north of the DEM's south-west corner.
    pub y_m: f64,
    /// Absolute altitude in metres (not AGL).
    pub z_m: f64,
}

impl Point3 {
    /// A point at `(x_m, y_m, z_m)`.
    pub const fn new(x_m: f64, y_m: f64, z_m: f64) -> Self {
        Self { x_m, y_m, z_m }
    }
}

/// Clearance of one segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentClearance {
    /// Lowest height above ground along the segment (m); see the module docs for the fast
    /// method's lower-bound semantics.
    pub min_agl_m: f64,
    /// True when `min_agl_m` is the exact minimum over all samples.
    pub min_agl_exact: bool,
    /// `Σ max(0, required_m − AGL)` over the samples (m).
    pub deficit_sum_m: f64,
    /// Number of sample positions along the segment (n + 1).
    pub samples: usize,
    /// Number of samples whose terrain height was actually computed.
    pub evaluated: usize,
}

/// Number of intervals between samples on a→b (at most one cell apart).
fn intervals(dem: &Dem, a: Point3, b: Point3) -> usize {
    let step = dem.cell_width_m().min(dem.cell_height_m());
    let (dx, dy) = (b.x_m - a.x_m, b.y_m - a.y_m);
    // `hypot` is a slow libm call; the plain root differs from it by at most a few ulps, which
    // can only change ⌈len / step⌉ when len / step is that close to an integer. Then (and only
    // then) the correctly rounded `hypot` decides, so the count is always hypot's.
    let q = (dx * dx + dy * dy).sqrt() / step;
    // Distance to the nearest integer from the exact fraction (0 ≤ q < 2^52), without libm's
    // `round`; out of that range hypot decides, as it did when `q − round(q)` was 0 or NaN.
    let clear_of_integer = (0.0..4_503_599_627_370_496.0).contains(&q) && {
        let f = q - (q as usize) as f64;
        f.min(1.0 - f) > 1e-9 * q.max(1.0)
    };
    let q = if clear_of_integer {
        q
    } else {
        dx.hypot(dy) / step
    };
    // Cap keeps a wild segment (e.g. 1e12 m) from looping for ever; it is far beyond any DEM.
    // ⌈q⌉ by truncation for 0 ≤ q < 2^52 (exact there; libm's `ceil` is a call on baseline
    // x86-64), `ceil` otherwise.
    let c = if (0.0..4_503_599_627_370_496.0).contains(&q) {
        let t = q as usize;
        t + usize::from((t as f64) < q)
    } else {
        q.ceil() as usize
    };
    c.clamp(1, 1 << 30)
}

#[inline]
fn sample_at(a: Point3, b: Point3, i: usize, n: usize) -> Point3 {
    let t = i as f64 / n as f64;
    Point3::new(
        a.x_m + (b.x_m - a.x_m) * t,
        a.y_m + (b.y_m - a.y_m) * t,
        a.z_m + (b.z_m - a.z_m) * t,
    )
}

fn check_inputs(a: Point3, b: Point3, required_m: f64) -> Result<(), DemError> {
    let all_finite = [a.x_m, a.y_m, a.z_m, b.x_m, b.y_m, b.z_m, required_m]
        .iter()
        .all(|v| v.is_finite());
    if all_finite {
        return Ok(());
    }
    for (name, p) in [("start", a), ("end", b)] {
        if !(p.x_m.is_finite() && p.y_m.is_finite() && p.z_m.is_finite()) {
            return Err(DemError::invalid(
                format!("segment {name} point"),
                format!("({}, {}, {})", p.x_m, p.y_m, p.z_m),
                "finite model-frame coordinates and altitude",
            ));
        }
    }
    if !required_m.is_finite() {
        return Err(DemError::invalid(
            "required clearance (m)",
            required_m,
            "a finite number",
        ));
    }
    Ok(())
}

/// Exact evaluation of one sample: (AGL, deficit).
#[inline]
fn eval(dem: &Dem, p: Point3, required_m: f64) -> Result<(f64, f64), DemError> {
    let h = dem.sample_bilinear(LocalPoint::new(p.x_m, p.y_m))?;
    let agl = p.z_m - h;
    Ok((agl, (required_m - agl).max(0.0)))
}

/// [`Dem::sample_bilinear`], bit for bit (same value, same error), but faster on the common
/// path (finite point, no NoData neighbour): for hot loops such as a path evaluator's ground
/// heights.
///
/// ```
/// use terrain::{clearance::sample_bilinear_fast, Dem, LocalPoint};
/// let dem = Dem::new(2, 2, 1.0, 1.0, vec![0.0, 1.0, 2.0, 3.0], None).unwrap();
/// let p = LocalPoint::new(0.8, 1.1);
/// assert_eq!(sample_bilinear_fast(&dem, p).unwrap(), dem.sample_bilinear(p).unwrap());
/// ```
#[inline]
pub fn sample_bilinear_fast(dem: &Dem, p: LocalPoint) -> Result<f64, DemError> {
    match bilinear_clean(dem, p.x_m, p.y_m) {
        Some(h) => Ok(h),
        None => dem.sample_bilinear(p),
    }
}

/// [`Dem::sample_bilinear`]'s arithmetic, operation for operation (so bit-identical), on the
/// common path: `None` (the caller then asks the DEM's sampler, which gives the same value or
/// error) for a non-finite point or when one of the four neighbours is NoData. The clamped,
/// non-negative fractional positions are truncated instead of `floor`ed: the same integer,
/// without a libm call on baseline x86-64. `tests::clean_bilinear_matches_dem` compares it
/// with the DEM's own sampler.
#[inline]
pub(crate) fn bilinear_clean(dem: &Dem, x_m: f64, y_m: f64) -> Option<f64> {
    if !(x_m.is_finite() && y_m.is_finite()) {
        return None;
    }
    let (rows, cols) = (dem.rows(), dem.cols());
    let fc = (x_m / dem.cell_width_m() - 0.5).clamp(0.0, (cols - 1) as f64);
    let fr = (rows as f64 - y_m / dem.cell_height_m() - 0.5).clamp(0.0, (rows - 1) as f64);
    let c0 = (fc as usize).min(cols.saturating_sub(2));
    let r0 = (fr as usize).min(rows.saturating_sub(2));
    let tc = fc - c0 as f64;
    let tr = fr - r0 as f64;
    let c1 = (c0 + 1).min(cols - 1);
    let r1 = (r0 + 1).min(rows - 1);
    let h = dem.heights();
    let (top_row, bottom_row) = (&h[r0 * cols..], &h[r1 * cols..]);
    let v = [top_row[c0], top_row[c1], bottom_row[c0], bottom_row[c1]];
    if v.iter().any(|&h| dem.is_nodata_value(h)) {
        return None;
    }
    let [v00, v01, v10, v11] = v.map(f64::from);
    let top = (1.0 - tc) * v00 + tc * v01;
    let bottom = (1.0 - tc) * v10 + tc * v11;
    Some((1.0 - tr) * top + tr * bottom)
}

/// Bilinear ground heights for hot loops over a DEM **without NoData** (e.g. a path's
/// arc-length samples): [`Dem::sample_bilinear`]'s formula with the cell sizes' reciprocals
/// precomputed and no NoData test, so a call is a few multiplications and four loads. Values
/// equal the DEM's sampler up to the rounding of `x · (1/cw)` against `x / cw` (a few ulps).
///
/// ```
/// use terrain::{clearance::FastBilinear, Dem, LocalPoint};
/// let dem = Dem::new(2, 2, 1.0, 1.0, vec![0.0, 1.0, 2.0, 3.0], None).unwrap();
/// let s = FastBilinear::new(&dem).unwrap();
/// let want = dem.sample_bilinear(LocalPoint::new(0.8, 1.1)).unwrap();
/// assert!((s.height(0.8, 1.1) - want).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy)]
pub struct FastBilinear<'a> {
    h: &'a [f32],
    cols: usize,
    inv_cw: f64,
    inv_ch: f64,
    rows_f: f64,
    col_max: f64,
    row_max: f64,
    c_last: usize,
    r_last: usize,
}

impl<'a> FastBilinear<'a> {
    /// The sampler of `dem`, or `None` when the DEM has a NoData cell (use its own sampler).
    pub fn new(dem: &'a Dem) -> Option<Self> {
        if dem.first_nodata_cell().is_some() {
            return None;
        }
        let (rows, cols) = (dem.rows(), dem.cols());
        Some(Self {
            h: dem.heights(),
            cols,
            inv_cw: 1.0 / dem.cell_width_m(),
            inv_ch: 1.0 / dem.cell_height_m(),
            rows_f: rows as f64,
            col_max: (cols - 1) as f64,
            row_max: (rows - 1) as f64,
            c_last: cols.saturating_sub(2),
            r_last: rows.saturating_sub(2),
        })
    }

    /// The bilinear height at model-frame `(x_m, y_m)` (clamped to the pixel-centre extent
    /// like [`Dem::sample_bilinear`]); a non-finite point gives a non-finite height.
    #[inline]
    pub fn height(&self, x_m: f64, y_m: f64) -> f64 {
        let fc = (x_m * self.inv_cw - 0.5).clamp(0.0, self.col_max);
        let fr = (self.rows_f - y_m * self.inv_ch - 0.5).clamp(0.0, self.row_max);
        if !(fc.is_finite() && fr.is_finite()) {
            return f64::NAN;
        }
        let c0 = (fc as usize).min(self.c_last);
        let r0 = (fr as usize).min(self.r_last);
        let (tc, tr) = (fc - c0 as f64, fr - r0 as f64);
        let cols = self.cols;
        let c1 = (c0 + 1).min(cols - 1);
        let r1 = r0 + usize::from(self.row_max > 0.0);
        let top = &self.h[r0 * cols..];
        let bottom = &self.h[r1 * cols..];
        let (v00, v01) = (f64::from(top[c0]), f64::from(top[c1]));
        let (v10, v11) = (f64::from(bottom[c0]), f64::from(bottom[c1]));
        let t = (1.0 - tc) * v00 + tc * v01;
        let b = (1.0 - tc) * v10 + tc * v11;
        (1.0 - tr) * t + tr * b
    }
}

/// Clearance of a→b by sampling every position (the reference the fast method must match).
pub fn segment_clearance_naive(
    dem: &Dem,
    a: Point3,
    b: Point3,
    required_m: f64,
) -> Result<SegmentClearance, DemError> {
    check_inputs(a, b, required_m)?;
    let n = intervals(dem, a, b);
    let mut min_agl = f64::INFINITY;
    let mut deficit = 0.0;
    for i in 0..=n {
        let (agl, d) = eval(dem, sample_at(a, b, i, n), required_m)?;
        min_agl = min_agl.min(agl);
        deficit += d;
    }
    Ok(SegmentClearance {
        min_agl_m: min_agl,
        min_agl_exact: true,
        deficit_sum_m: deficit,
        samples: n + 1,
        evaluated: n + 1,
    })
}

/// Smallest block side of the pyramid (cells).
const BASE_BLOCK: usize = 2;
/// Runs of at most this many samples are evaluated exactly instead of being split again.
const LEAF_SAMPLES: usize = 4;
/// Safety margin (m) for rounding in the bilinear bound and in z(t).
const SKIP_MARGIN_M: f64 = 1e-6;

/// Per-block maximum heights of a DEM at several block sizes (2, 4, 8, … cells).
#[derive(Debug, Clone)]
pub struct MaxPyramid {
    rows: usize,
    cols: usize,
    /// `levels[k]`: block side `2·2^k`, row-major `(block rows, block cols, maxima)`.
    levels: Vec<(usize, usize, Vec<f32>)>,
}

impl MaxPyramid {
    /// Builds the pyramid of `dem` (O(cells) time, about cells/3 floats of memory).
    pub fn new(dem: &Dem) -> Self {
        let (rows, cols) = (dem.rows(), dem.cols());
        let h = dem.heights();
        let br = rows.div_ceil(BASE_BLOCK);
        let bc = cols.div_ceil(BASE_BLOCK);
        let mut base = vec![f32::NEG_INFINITY; br * bc];
        for r in 0..rows {
            let row = &h[r * cols..(r + 1) * cols];
            let out = &mut base[(r / BASE_BLOCK) * bc..(r / BASE_BLOCK + 1) * bc];
            for (c, &v) in row.iter().enumerate() {
                let v = if dem.is_nodata_value(v) {
                    f32::INFINITY
                } else {
                    v
                };
                let m = &mut out[c / BASE_BLOCK];
                if v > *m {
                    *m = v;
                }
            }
        }
        let mut levels = vec![(br, bc, base)];
        loop {
            let next = {
                let (pr, pc, prev) = &levels[levels.len() - 1];
                let (pr, pc) = (*pr, *pc);
                if pr == 1 && pc == 1 {
                    break;
                }
                let (nr, nc) = (pr.div_ceil(2), pc.div_ceil(2));
                let mut next = vec![f32::NEG_INFINITY; nr * nc];
                for r in 0..pr {
                    for c in 0..pc {
                        let v = prev[r * pc + c];
                        let m = &mut next[(r / 2) * nc + c / 2];
                        if v > *m {
                            *m = v;
                        }
                    }
                }
                (nr, nc, next)
            };
            levels.push(next);
        }
        Self { rows, cols, levels }
    }

    /// An error unless the pyramid was built for a DEM of `dem`'s size.
    pub(crate) fn check_dem(&self, dem: &Dem) -> Result<(), DemError> {
        if (dem.rows(), dem.cols()) == (self.rows, self.cols) {
            return Ok(());
        }
        Err(DemError::invalid(
            "max-height pyramid",
            format!("built for {} x {} cells", self.cols, self.rows),
            format!(
                "a pyramid of this DEM ({} x {} cells)",
                dem.cols(),
                dem.rows()
            ),
        ))
    }

    /// Number of levels (block sides 4, 8, …, up to one block covering the DEM).
    pub fn levels(&self) -> usize {
        self.levels.len()
    }

    /// An upper bound of the heights in cell rows `r0..=r1`, columns `c0..=c1` (clamped to the
    /// raster): the maximum of at most 3 × 3 blocks of the finest level whose side is at least
    /// half the rectangle's longer side. `+∞` when a NoData cell may be inside.
    pub fn max_in(&self, r0: usize, r1: usize, c0: usize, c1: usize) -> f32 {
        let (r1, c1) = (r1.min(self.rows - 1), c1.min(self.cols - 1));
        let (r0, c0) = (r0.min(r1), c0.min(c1));
        let need = (r1 - r0 + 1).max(c1 - c0 + 1).div_ceil(2);
        // The smallest k with BASE_BLOCK·2^k ≥ need (capped at the top level), from the bit
        // length of need − 1 instead of a search; block indices by shifts, not divisions.
        let k = if need <= BASE_BLOCK {
            0
        } else {
            (usize::BITS - (need - 1).leading_zeros()) as usize - 1
        }
        .min(self.levels.len() - 1);
        let shift = k + BASE_BLOCK.trailing_zeros() as usize;
        let (_, bc, v) = &self.levels[k];
        let mut m = f32::NEG_INFINITY;
        for br in r0 >> shift..=r1 >> shift {
            let row = &v[br * bc..];
            for &b in &row[c0 >> shift..=c1 >> shift] {
                m = m.max(b);
            }
        }
        m
    }

    /// Clearance of a→b, equal to [`segment_clearance_naive`] in `deficit_sum_m` and `samples`
    /// (bit for bit) and in `min_agl_m` whenever that is below `required_m`.
    pub fn segment_clearance(
        &self,
        dem: &Dem,
        a: Point3,
        b: Point3,
        required_m: f64,
    ) -> Result<SegmentClearance, DemError> {
        self.check_dem(dem)?;
        check_inputs(a, b, required_m)?;
        let n = intervals(dem, a, b);
        let mut st = Walk {
            dem,
            pyr: self,
            a,
            b,
            n,
            required_m,
            min_sampled: f64::INFINITY,
            min_bound: f64::INFINITY,
            deficit: 0.0,
            evaluated: 0,
        };
        st.run(0, n)?;
        let exact = st.min_sampled <= st.min_bound;
        Ok(SegmentClearance {
            min_agl_m: st.min_sampled.min(st.min_bound),
            min_agl_exact: exact,
            deficit_sum_m: st.deficit,
            samples: n + 1,
            evaluated: st.evaluated,
        })
    }
}

struct Walk<'a> {
    dem: &'a Dem,
    pyr: &'a MaxPyramid,
    a: Point3,
    b: Point3,
    n: usize,
    required_m: f64,
    min_sampled: f64,
    min_bound: f64,
    deficit: f64,
    evaluated: usize,
}

impl Walk<'_> {
    /// Raster cell (row from north, col) index range, clamped, of a model-frame x or y.
    /// Cells (rows from north, cols) that the bilinear samples of a run from `p` to `q` can
    /// touch: the 2 × 2 neighbours of every position between them, with 10⁻⁶ cell of slack for
    /// rounding in the sample positions; clamped like [`Dem::sample_bilinear`].
    fn cell_range(&self, p: Point3, q: Point3) -> (usize, usize, usize, usize) {
        const SLACK: f64 = 1e-6;
        let dem = self.dem;
        let (rows, cols) = (dem.rows() as f64, dem.cols() as f64);
        let fc = |x: f64| x / dem.cell_width_m() - 0.5;
        let fr = |y: f64| rows - y / dem.cell_height_m() - 0.5;
        // clamp(⌊v⌋) and clamp(⌊v⌋ + 1) into [0, max], without libm's `floor`: below 0 both
        // clamp to 0 (⌊v⌋ + 1 ≤ 0 for v < 0), and for v ≥ 0 truncation is the floor.
        let lo = |v: f64, max: f64| if v < 0.0 { 0 } else { v.min(max) as usize };
        let hi = |v: f64, max: f64| {
            if v < 0.0 {
                0
            } else {
                (v.min(max) as usize + 1).min(max as usize)
            }
        };
        let c_lo = lo(fc(p.x_m.min(q.x_m)) - SLACK, cols - 1.0);
        let c_hi = hi(fc(p.x_m.max(q.x_m)) + SLACK, cols - 1.0);
        let r_lo = lo(fr(p.y_m.max(q.y_m)) - SLACK, rows - 1.0);
        let r_hi = hi(fr(p.y_m.min(q.y_m)) + SLACK, rows - 1.0);
        (r_lo, r_hi, c_lo, c_hi)
    }

    fn run(&mut self, i0: usize, i1: usize) -> Result<(), DemError> {
        let p = sample_at(self.a, self.b, i0, self.n);
        let q = sample_at(self.a, self.b, i1, self.n);
        let (r0, r1, c0, c1) = self.cell_range(p, q);
        let bound = f64::from(self.pyr.max_in(r0, r1, c0, c1));
        let lowest = p.z_m.min(q.z_m) - bound;
        if lowest > self.required_m + SKIP_MARGIN_M {
            self.min_bound = self.min_bound.min(lowest);
            return Ok(());
        }
        if i1 - i0 < LEAF_SAMPLES {
            for i in i0..=i1 {
                let p = sample_at(self.a, self.b, i, self.n);
                let (agl, d) = match bilinear_clean(self.dem, p.x_m, p.y_m) {
                    Some(h) => {
                        let agl = p.z_m - h;
                        (agl, (self.required_m - agl).max(0.0))
                    }
                    None => eval(self.dem, p, self.required_m)?,
                };
                self.min_sampled = self.min_sampled.min(agl);
                self.deficit += d;
                self.evaluated += 1;
            }
            return Ok(());
        }
        let mid = i0 + (i1 - i0) / 2;
        self.run(i0, mid)?;
        self.run(mid + 1, i1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synthetic::{generate, SyntheticParams};

    #[test]
    fn flat_terrain_known_values() {
        let dem = Dem::new(10, 10, 2.0, 2.0, vec![5.0; 100], None).unwrap();
        // 20 m long at z 12 → AGL 7, 10 intervals, 11 samples, deficit 3 each.
        let a = Point3::new(0.0, 1.0, 12.0);
        let b = Point3::new(20.0, 1.0, 12.0);
        let c = segment_clearance_naive(&dem, a, b, 10.0).unwrap();
        assert_eq!((c.samples, c.min_agl_m, c.deficit_sum_m), (11, 7.0, 33.0));
        let pyr = MaxPyramid::new(&dem);
        assert_eq!(
            pyr.segment_clearance(&dem, a, b, 10.0)
                .unwrap()
                .deficit_sum_m,
            33.0
        );
        // High above: everything skipped, bound reported as a lower bound ≥ required.
        let hi = pyr
            .segment_clearance(
                &dem,
                Point3 { z_m: 100.0, ..a },
                Point3 { z_m: 100.0, ..b },
                10.0,
            )
            .unwrap();
        assert_eq!((hi.deficit_sum_m, hi.evaluated, hi.samples), (0.0, 0, 11));
        assert_eq!(hi.min_agl_m, 95.0);
        assert!(!hi.min_agl_exact || hi.min_agl_m == 95.0);
    }

    #[test]
    fn pyramid_levels_and_bounds() {
        let dem = generate(&SyntheticParams {
            rows: 37,
            cols: 70,
            ..SyntheticParams::default()
        })
        .unwrap();
        let pyr = MaxPyramid::new(&dem);
        // 2, 4, …, 128 → 70 columns need blocks up to 128 (one block wide).
        assert_eq!(pyr.levels(), 7);
        for (r0, r1, c0, c1) in [
            (0, 0, 0, 0),
            (3, 9, 10, 40),
            (0, 36, 0, 69),
            (20, 36, 60, 69),
        ] {
            let truth = (r0..=r1)
                .flat_map(|r| (c0..=c1).map(move |c| (r, c)))
                .map(|(r, c)| dem.heights()[r * 70 + c])
                .fold(f32::NEG_INFINITY, f32::max);
            let b = pyr.max_in(r0, r1, c0, c1);
            assert!(b >= truth, "{b} < {truth}");
        }
        assert_eq!(
            pyr.max_in(0, 36, 0, 69),
            dem.heights().iter().copied().fold(f32::MIN, f32::max)
        );
    }

    #[test]
    fn clean_bilinear_matches_dem() {
        let dem = generate(&SyntheticParams {
            rows: 37,
            cols: 70,
            ..SyntheticParams::default()
        })
        .unwrap();
        let e = dem.extent_m();
        let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(5);
        for k in 0..20_000 {
            use rand::Rng;
            // Inside, on the edges, and beyond them (clamped like the DEM's sampler).
            let (x, y) = match k % 4 {
                0 => (
                    e.max.x_m * rng.random::<f64>(),
                    e.max.y_m * rng.random::<f64>(),
                ),
                1 => (f64::from(k % 71) * dem.cell_width_m(), e.max.y_m / 2.0),
                2 => (e.max.x_m * 1.1, -3.0 * rng.random::<f64>()),
                _ => (
                    (f64::from(k % 140) + 0.5) * dem.cell_width_m() / 2.0,
                    (f64::from(k % 74) + 0.5) * dem.cell_height_m() / 2.0,
                ),
            };
            let want = dem.sample_bilinear(LocalPoint::new(x, y)).unwrap();
            let got = bilinear_clean(&dem, x, y).unwrap();
            assert_eq!(got.to_bits(), want.to_bits(), "({x}, {y})");
        }
        // One-row and one-column rasters use the same clamped neighbours.
        for (r, c) in [(1, 5), (5, 1), (1, 1)] {
            let h: Vec<f32> = (0..r * c).map(|v| v as f32 * 1.5).collect();
            let d = Dem::new(r, c, 2.0, 3.0, h, None).unwrap();
            for (x, y) in [(0.3, 0.2), (4.9, 7.7), (9.0, 14.0)] {
                let want = d.sample_bilinear(LocalPoint::new(x, y)).unwrap();
                assert_eq!(bilinear_clean(&d, x, y).unwrap().to_bits(), want.to_bits());
            }
        }
    }

    #[test]
    fn fast_bilinear_matches_the_dem_sampler() {
        let dem = generate(&SyntheticParams {
            rows: 37,
            cols: 70,
            ..SyntheticParams::default()
        })
        .unwrap();
        let s = FastBilinear::new(&dem).unwrap();
        let e = dem.extent_m();
        for k in 0..5_000 {
            let (x, y) = (
                e.max.x_m * 1.2 * ((k * 37 % 1000) as f64 / 1000.0) - 10.0,
                e.max.y_m * 1.2 * ((k * 91 % 997) as f64 / 997.0) - 10.0,
            );
            let want = dem.sample_bilinear(LocalPoint::new(x, y)).unwrap();
            assert!(
                (s.height(x, y) - want).abs() <= 1e-9 * want.abs().max(1.0),
                "({x}, {y})"
            );
        }
        for (r, c) in [(1, 5), (5, 1), (1, 1)] {
            let h: Vec<f32> = (0..r * c).map(|v| v as f32 * 1.5).collect();
            let d = Dem::new(r, c, 2.0, 3.0, h, None).unwrap();
            let s = FastBilinear::new(&d).unwrap();
            for (x, y) in [(0.3, 0.2), (4.9, 7.7), (9.0, 14.0)] {
                let want = d.sample_bilinear(LocalPoint::new(x, y)).unwrap();
                assert!((s.height(x, y) - want).abs() < 1e-12);
            }
        }
        let mut h = vec![0.0f32; 4];
        h[1] = -9999.0;
        let void = Dem::new(2, 2, 1.0, 1.0, h, Some(-9999.0)).unwrap();
        assert!(FastBilinear::new(&void).is_none());
    }

    #[test]
    fn sample_counts_follow_hypot() {
        // Lengths that are whole multiples of the step, where a root differing from hypot by
        // an ulp could change the ceiling: the count must be hypot's.
        let dem = Dem::new(50, 50, 0.1, 0.1, vec![0.0; 2500], None).unwrap();
        for (dx, dy) in [
            (0.3, 0.4),
            (0.6, 0.8),
            (3.0, 4.0),
            (0.7, 0.0),
            (0.1, 0.1),
            (0.0, 0.0),
            (1e-300, 0.0),
            (0.45, 0.0),
            (2.0, 1.9999999999999998),
        ] {
            let a = Point3::new(0.05, 0.05, 20.0);
            let b = Point3::new(0.05 + dx, 0.05 + dy, 20.0);
            let want = ((b.x_m - a.x_m).hypot(b.y_m - a.y_m) / 0.1).ceil() as usize;
            assert_eq!(intervals(&dem, a, b), want.max(1), "({dx}, {dy})");
        }
    }

    #[test]
    fn nodata_errors_match() {
        let mut h = vec![0.0f32; 400];
        h[10 * 20 + 10] = -1.0;
        let dem = Dem::new(20, 20, 1.0, 1.0, h, Some(-1.0)).unwrap();
        let pyr = MaxPyramid::new(&dem);
        let (a, b) = (Point3::new(0.5, 9.5, 500.0), Point3::new(19.5, 9.5, 500.0));
        let e1 = segment_clearance_naive(&dem, a, b, 10.0)
            .unwrap_err()
            .to_string();
        let e2 = pyr
            .segment_clearance(&dem, a, b, 10.0)
            .unwrap_err()
            .to_string();
        assert_eq!(e1, e2);
        assert!(e1.contains("row 10, col 10"), "{e1}");
        // Next to the void the fast sampler defers to the DEM's (error or zero-weight value).
        assert_eq!(bilinear_clean(&dem, 10.5, 9.5), None);
        assert!(bilinear_clean(&dem, 3.5, 3.5).is_some());
        let other = Dem::new(3, 3, 1.0, 1.0, vec![0.0; 9], None).unwrap();
        assert!(pyr.segment_clearance(&other, a, b, 1.0).is_err());
        assert!(segment_clearance_naive(&dem, Point3::new(f64::NAN, 0.0, 0.0), b, 1.0).is_err());
    }
}
