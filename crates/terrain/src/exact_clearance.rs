//! The **exact** lowest height above ground along a 3-D segment over a bilinear DEM surface
//! (spec `uav-model.md` §3a "clearance": walk the DEM cells the segment crosses; inside a cell
//! the bilinear surface along the segment is a quadratic in the segment parameter, so the lowest
//! clearance there is found in closed form — no sampling, hence no dependence on where a path's
//! nodes are).
//!
//! **Cells.** [`Dem::sample_bilinear`] interpolates between pixel centres: with fractional
//! positions `fc = x / cw − ½` (columns) and `fr = rows − y / ch − ½` (rows from the north), both
//! clamped into `[0, cols − 1]` / `[0, rows − 1]`, the surface over one interpolation cell
//! `(r0, c0)` is `h = v00 + u·A + v·B + u·v·C` with `u = fc − c0`, `v = fr − r0`. Along a segment
//! `p(t) = a + t (b − a)`, `t ∈ [0, 1]`, both `fc` and `fr` are linear in `t` (constant where
//! clamped), so the segment is cut at every `t` where `fc` or `fr` crosses an integer in its
//! range; on each piece `agl(t) = z(t) − h(t)` is a quadratic `a2 t² + a1 t + a0` with
//! `a2 = −u1 v1 C`. Its minimum over the piece is at an end or, when `a2 > 0`, at the vertex
//! `−a1 / (2 a2)`; every candidate is evaluated with the DEM's own bilinear formula at the
//! candidate point (so the value at a node equals the ground the evaluator samples there).
//!
//! **Pyramid.** [`segment_min_agl_pyramid`] bisects `[0, 1]`: a sub-range is skipped when its
//! lowest altitude minus the [`MaxPyramid`] bound of the cells it can touch exceeds
//! `required_m` (its true minimum is then above the requirement too, and the bound is kept as a
//! lower bound), else it is halved until it spans at most a few cells, which are walked
//! exactly. The result is exact whenever it is below `required_m` (such a cell is never
//! skipped) and otherwise a lower bound that is still above it: the clearance deficit
//! `max(0, required − min)` is the same either way.

use crate::clearance::{MaxPyramid, Point3};
use crate::dem::Dem;
use crate::error::DemError;
use crate::frames::LocalPoint;

/// Lowest height above ground along one segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MinAgl {
    /// Lowest `z − h` along the segment (m); see [`MinAgl::exact`].
    pub min_agl_m: f64,
    /// True when `min_agl_m` is the exact minimum; false only for the pyramid method when the
    /// whole segment was proven higher than the requirement (the value is then a lower bound
    /// that is still above it).
    pub exact: bool,
}

/// What the walk does at an interpolation cell with a NoData corner.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum VoidCells {
    /// The DEM's own NoData error, naming the cell (the default).
    #[default]
    Error,
    /// Left out: no clearance is measured there (for a model where voids are no-fly zones of
    /// their own, `uav-model.md` §3a "terrain void"). A segment wholly over voids has an
    /// infinite minimum.
    Skip,
}

/// Slack (m) for rounding in the pyramid's skip test.
const SKIP_MARGIN_M: f64 = 1e-6;
/// A sub-range spanning at most this many cells in each direction is walked exactly.
const LEAF_CELLS: f64 = 4.0;

/// The segment in fractional raster positions (see the module docs).
#[derive(Debug, Clone, Copy)]
struct Frac {
    fc0: f64,
    dfc: f64,
    fr0: f64,
    dfr: f64,
    col_max: f64,
    row_max: f64,
}

impl Frac {
    fn new(dem: &Dem, a: Point3, b: Point3) -> Self {
        let fc = |x: f64| x / dem.cell_width_m() - 0.5;
        let rows = dem.rows() as f64;
        let fr = |y: f64| rows - y / dem.cell_height_m() - 0.5;
        let (fc0, fr0) = (fc(a.x_m), fr(a.y_m));
        Self {
            fc0,
            dfc: fc(b.x_m) - fc0,
            fr0,
            dfr: fr(b.y_m) - fr0,
            col_max: (dem.cols() - 1) as f64,
            row_max: rows - 1.0,
        }
    }
}

fn check_points(a: Point3, b: Point3) -> Result<(), DemError> {
    for (name, p) in [("start", a), ("end", b)] {
        if !(p.x_m.is_finite() && p.y_m.is_finite() && p.z_m.is_finite()) {
            return Err(DemError::invalid(
                format!("segment {name} point"),
                format!("({}, {}, {})", p.x_m, p.y_m, p.z_m),
                "finite model-frame coordinates and altitude",
            ));
        }
    }
    Ok(())
}

#[inline]
fn point_at(a: Point3, b: Point3, t: f64) -> Point3 {
    Point3::new(
        a.x_m + (b.x_m - a.x_m) * t,
        a.y_m + (b.y_m - a.y_m) * t,
        a.z_m + (b.z_m - a.z_m) * t,
    )
}

/// The `t` in `(t0, t1)`, ascending, where `f0 + t·df` crosses an integer of `[0, max]`.
#[derive(Debug, Clone, Copy)]
struct Crossings {
    /// The next integer to cross and the last one (in the walking direction).
    next: f64,
    last: f64,
    /// +1 or −1 (0: no crossing).
    step: f64,
    f0: f64,
    inv_df: f64,
}

impl Crossings {
    fn new(f0: f64, df: f64, max: f64, t0: f64, t1: f64) -> Self {
        let none = Self {
            next: 1.0,
            last: 0.0,
            step: 0.0,
            f0,
            inv_df: 0.0,
        };
        if df == 0.0 {
            return none;
        }
        let (fa, fb) = (f0 + t0 * df, f0 + t1 * df);
        // The first integer strictly beyond `fa` in the walking direction; the clamp limits
        // 0 and `max` are crossings too (where clamping starts or ends).
        let (next, last, step) = if df > 0.0 {
            let n = if fa < 0.0 { 0.0 } else { fa.floor() + 1.0 };
            (n, fb.min(max).ceil(), 1.0)
        } else {
            let n = if fa > max { max } else { fa.ceil() - 1.0 };
            (n, fb.max(0.0).floor(), -1.0)
        };
        Self {
            next: next.clamp(0.0, max.max(0.0)),
            last,
            step,
            f0,
            inv_df: 1.0 / df,
        }
    }

    /// The next crossing after `t` and before `t1`, if any (consumed).
    #[inline]
    fn next_after(&mut self, t: f64, t1: f64) -> Option<f64> {
        while self.step != 0.0 && (self.last - self.next) * self.step >= 0.0 {
            let tc = (self.next - self.f0) * self.inv_df;
            self.next += self.step;
            if tc >= t1 {
                self.step = 0.0;
                return None;
            }
            if tc > t {
                return Some(tc);
            }
        }
        None
    }
}

/// The exact minimum of `agl` over `[t0, t1]` (see the module docs). Each piece between two
/// consecutive crossings lies in one interpolation cell; its surface is evaluated from the
/// cell's four heights in local coordinates (no new sampler call per piece).
fn walk_exact(
    dem: &Dem,
    a: Point3,
    b: Point3,
    f: &Frac,
    (t0, start_is_cut): (f64, bool),
    (t1, end_is_cut): (f64, bool),
    voids: VoidCells,
) -> Result<f64, DemError> {
    let (cols, rows) = (dem.cols(), dem.rows());
    let h = dem.heights();
    let dz = b.z_m - a.z_m;
    let mut cc = Crossings::new(f.fc0, f.dfc, f.col_max, t0, t1);
    let mut rc = Crossings::new(f.fr0, f.dfr, f.row_max, t0, t1);
    let (mut next_c, mut next_r) = (cc.next_after(t0, t1), rc.next_after(t0, t1));
    let mut best = f64::INFINITY;
    let mut tl = t0;
    // Linear form of a clamped fractional position over a piece, in the segment's own
    // parameter t (not relative to the piece, so every piece of the same cell gives the same
    // values whatever the sub-range it was cut from): cell, value at t = 0, slope.
    let lin = |f0: f64, df: f64, max: f64, n: usize, tm: f64| -> (usize, f64, f64) {
        let fm = f0 + tm * df;
        if fm <= 0.0 {
            (0, 0.0, 0.0)
        } else if fm >= max {
            let c0 = n.saturating_sub(2);
            (c0, max - c0 as f64, 0.0)
        } else {
            let c0 = (fm as usize).min(n.saturating_sub(2));
            (c0, f0 - c0 as f64, df)
        }
    };
    let mut first = true;
    loop {
        let th = match (next_c, next_r) {
            (Some(c), Some(r)) if c <= r => {
                next_c = cc.next_after(c, t1);
                if r == c {
                    next_r = rc.next_after(c, t1);
                }
                c
            }
            (_, Some(r)) => {
                next_r = rc.next_after(r, t1);
                r
            }
            (Some(c), None) => {
                next_c = cc.next_after(c, t1);
                c
            }
            (None, None) => t1,
        };
        if th > tl || (th == t1 && tl == t0) {
            let tm = 0.5 * (tl + th);
            let (c0, u0, u1) = lin(f.fc0, f.dfc, f.col_max, cols, tm);
            let (r0, v0, v1) = lin(f.fr0, f.dfr, f.row_max, rows, tm);
            let c1 = (c0 + 1).min(cols - 1);
            let r1 = (r0 + 1).min(rows - 1);
            let cell = [
                h[r0 * cols + c0],
                h[r0 * cols + c1],
                h[r1 * cols + c0],
                h[r1 * cols + c1],
            ];
            if cell.iter().any(|&v| dem.is_nodata_value(v)) {
                if voids == VoidCells::Skip {
                    first = false;
                    if th >= t1 {
                        break;
                    }
                    tl = th;
                    continue;
                }
                // The DEM's own sampler names the void cell.
                let p = point_at(a, b, tm);
                dem.sample_bilinear(LocalPoint::new(p.x_m, p.y_m))?;
            }
            let [v00, v01, v10, v11] = cell.map(f64::from);
            let (av, bv, cv) = (v01 - v00, v10 - v00, v00 - v01 - v10 + v11);
            let agl = |t: f64| {
                let (u, v) = (u0 + u1 * t, v0 + v1 * t);
                a.z_m + dz * t - (v00 + u * av + v * bv + u * v * cv)
            };
            // Candidates: the piece's ends where they are real ends of the segment's pieces
            // (not the pyramid's bisection points), and the vertex, counted in [tl, th).
            if first && start_is_cut {
                best = best.min(agl(tl));
            }
            if th < t1 || end_is_cut {
                best = best.min(agl(th));
            }
            let a2 = -u1 * v1 * cv;
            if a2 > 0.0 {
                let a1 = dz - (u1 * av + v1 * bv + cv * (u0 * v1 + u1 * v0));
                let tv = -a1 / (2.0 * a2);
                if tv >= tl && tv < th {
                    best = best.min(agl(tv));
                }
            }
            first = false;
        }
        if th >= t1 {
            break;
        }
        tl = th;
    }
    Ok(best)
}

/// The exact lowest `z − h` along a→b (walks every cell; the reference for reports).
///
/// ```
/// use terrain::{clearance::Point3, exact_clearance::segment_min_agl_exact, Dem};
/// // A ridge: heights 0, 10, 0 over three 1 m columns; a level segment at z = 15 across it.
/// let dem = Dem::new(1, 3, 1.0, 1.0, vec![0.0, 10.0, 0.0], None).unwrap();
/// let m = segment_min_agl_exact(&dem, Point3::new(0.5, 0.5, 15.0), Point3::new(2.5, 0.5, 15.0));
/// assert_eq!(m.unwrap().min_agl_m, 5.0); // exactly over the ridge's pixel centre
/// ```
pub fn segment_min_agl_exact(dem: &Dem, a: Point3, b: Point3) -> Result<MinAgl, DemError> {
    segment_min_agl_exact_with(dem, a, b, VoidCells::Error)
}

/// [`segment_min_agl_exact`] with a choice of what NoData cells do ([`VoidCells`]).
pub fn segment_min_agl_exact_with(
    dem: &Dem,
    a: Point3,
    b: Point3,
    voids: VoidCells,
) -> Result<MinAgl, DemError> {
    check_points(a, b)?;
    let f = Frac::new(dem, a, b);
    Ok(MinAgl {
        min_agl_m: walk_exact(dem, a, b, &f, (0.0, true), (1.0, true), voids)?,
        exact: true,
    })
}

/// [`segment_min_agl_exact`] with the max-height pyramid skipping every part of the segment
/// proven higher than `required_m` above the ground (see the module docs).
pub fn segment_min_agl_pyramid(
    pyramid: &MaxPyramid,
    dem: &Dem,
    a: Point3,
    b: Point3,
    required_m: f64,
) -> Result<MinAgl, DemError> {
    segment_min_agl_pyramid_with(pyramid, dem, a, b, required_m, VoidCells::Error)
}

/// [`segment_min_agl_pyramid`] with a choice of what NoData cells do ([`VoidCells`]).
pub fn segment_min_agl_pyramid_with(
    pyramid: &MaxPyramid,
    dem: &Dem,
    a: Point3,
    b: Point3,
    required_m: f64,
    voids: VoidCells,
) -> Result<MinAgl, DemError> {
    check_points(a, b)?;
    if !required_m.is_finite() {
        return Err(DemError::invalid(
            "required clearance (m)",
            required_m,
            "a finite number",
        ));
    }
    pyramid.check_dem(dem)?;
    let f = Frac::new(dem, a, b);
    let mut st = PyramidWalk {
        dem,
        pyramid,
        a,
        b,
        f,
        required_m,
        voids,
        min_exact: f64::INFINITY,
        min_bound: f64::INFINITY,
    };
    st.run(0.0, 1.0, 0)?;
    Ok(MinAgl {
        min_agl_m: st.min_exact.min(st.min_bound),
        exact: st.min_exact <= st.min_bound,
    })
}

struct PyramidWalk<'a> {
    dem: &'a Dem,
    pyramid: &'a MaxPyramid,
    a: Point3,
    b: Point3,
    f: Frac,
    required_m: f64,
    voids: VoidCells,
    min_exact: f64,
    min_bound: f64,
}

impl PyramidWalk<'_> {
    fn run(&mut self, t0: f64, t1: f64, depth: u32) -> Result<(), DemError> {
        let f = self.f;
        let (fc_a, fc_b) = (f.fc0 + t0 * f.dfc, f.fc0 + t1 * f.dfc);
        let (fr_a, fr_b) = (f.fr0 + t0 * f.dfr, f.fr0 + t1 * f.dfr);
        // Cells the bilinear footprint can touch: ⌊v⌋ and ⌊v⌋ + 1 of every position, clamped.
        const SLACK: f64 = 1e-6;
        let lo = |v: f64, max: f64| {
            let v = v - SLACK;
            if v <= 0.0 {
                0
            } else {
                v.min(max) as usize
            }
        };
        let hi = |v: f64, max: f64| {
            let v = v + SLACK;
            if v <= 0.0 {
                0
            } else {
                ((v.min(max) as usize) + 1).min(max as usize)
            }
        };
        let (c0, c1) = (lo(fc_a.min(fc_b), f.col_max), hi(fc_a.max(fc_b), f.col_max));
        let (r0, r1) = (lo(fr_a.min(fr_b), f.row_max), hi(fr_a.max(fr_b), f.row_max));
        let bound = f64::from(self.pyramid.max_in(r0, r1, c0, c1));
        let (za, zb) = (
            self.a.z_m + (self.b.z_m - self.a.z_m) * t0,
            self.a.z_m + (self.b.z_m - self.a.z_m) * t1,
        );
        let lowest = za.min(zb) - bound;
        if lowest > self.required_m + SKIP_MARGIN_M {
            self.min_bound = self.min_bound.min(lowest);
            return Ok(());
        }
        let span = (fc_b - fc_a).abs().max((fr_b - fr_a).abs());
        if span <= LEAF_CELLS || depth >= 60 {
            let m = walk_exact(
                self.dem,
                self.a,
                self.b,
                &self.f,
                (t0, t0 == 0.0),
                (t1, t1 == 1.0),
                self.voids,
            )?;
            self.min_exact = self.min_exact.min(m);
            return Ok(());
        }
        let mid = 0.5 * (t0 + t1);
        self.run(t0, mid, depth + 1)?;
        self.run(mid, t1, depth + 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::clearance::{bilinear_clean, segment_clearance_naive};
    use crate::synthetic::{generate, SyntheticParams};
    use rand::{Rng, SeedableRng};

    /// `z − h` at `t` with the DEM's own bilinear formula (its error for NoData).
    #[inline]
    fn agl_at(dem: &Dem, a: Point3, b: Point3, t: f64) -> Result<f64, DemError> {
        let p = point_at(a, b, t);
        let h = match bilinear_clean(dem, p.x_m, p.y_m) {
            Some(h) => h,
            None => dem.sample_bilinear(LocalPoint::new(p.x_m, p.y_m))?,
        };
        Ok(p.z_m - h)
    }

    fn dense_min(dem: &Dem, a: Point3, b: Point3, n: usize) -> f64 {
        (0..=n)
            .map(|i| agl_at(dem, a, b, i as f64 / n as f64).unwrap())
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn saddle_interior_minimum_is_found() {
        // One interpolation cell with heights 0 (corners NW, SE) and 10 (NE, SW): along the
        // diagonal NW→SE the surface is 20·s·(1 − s), 5 m at the middle; a level segment at
        // 20 m has its lowest clearance 15 m at the centre, which neither end shows (20 m).
        let dem = Dem::new(2, 2, 10.0, 10.0, vec![0.0, 10.0, 10.0, 0.0], None).unwrap();
        let a = Point3::new(5.0, 15.0, 20.0);
        let b = Point3::new(15.0, 5.0, 20.0);
        let m = segment_min_agl_exact(&dem, a, b).unwrap();
        assert!((m.min_agl_m - 15.0).abs() < 1e-12, "{m:?}");
        // The anti-diagonal: 10 − 20·s·(1 − s), ends at 10 m, the centre at 5 m → lowest
        // clearance 10 m at the ends.
        let a = Point3::new(5.0, 5.0, 20.0);
        let b = Point3::new(15.0, 15.0, 20.0);
        let m = segment_min_agl_exact(&dem, a, b).unwrap();
        assert!((m.min_agl_m - 10.0).abs() < 1e-12, "{m:?}");
        let dense = dense_min(&dem, a, b, 10_000);
        assert!(m.min_agl_m <= dense + 1e-12);
    }

    #[test]
    fn matches_dense_sampling_and_never_misses() {
        let dem = generate(&SyntheticParams {
            rows: 60,
            cols: 80,
            ..SyntheticParams::default()
        })
        .unwrap();
        let pyr = MaxPyramid::new(&dem);
        let e = dem.extent_m();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        for _ in 0..300 {
            let mut p = || {
                Point3::new(
                    e.max.x_m * rng.random::<f64>(),
                    e.max.y_m * rng.random::<f64>(),
                    150.0 + 200.0 * rng.random::<f64>(),
                )
            };
            let (a, b) = (p(), p());
            let exact = segment_min_agl_exact(&dem, a, b).unwrap().min_agl_m;
            let dense = dense_min(&dem, a, b, 4000);
            // Exact is never above any sample, and dense sampling comes close to it.
            assert!(exact <= dense + 1e-9, "{exact} > {dense}");
            assert!(dense - exact < 0.05, "{exact} vs {dense}");
            let naive = segment_clearance_naive(&dem, a, b, 0.0).unwrap().min_agl_m;
            assert!(exact <= naive + 1e-9);
            for req in [exact - 1.0, exact + 1.0, exact + 50.0] {
                let fast = segment_min_agl_pyramid(&pyr, &dem, a, b, req).unwrap();
                if fast.min_agl_m < req {
                    assert!(fast.exact);
                    assert!((fast.min_agl_m - exact).abs() < 1e-9);
                } else {
                    assert!(exact >= req - 1e-9, "pyramid skipped a deficit");
                    assert!(fast.min_agl_m <= exact + 1e-9);
                }
            }
        }
    }

    #[test]
    fn splitting_a_segment_changes_nothing() {
        let dem = generate(&SyntheticParams {
            rows: 40,
            cols: 40,
            ..SyntheticParams::default()
        })
        .unwrap();
        let e = dem.extent_m();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for _ in 0..200 {
            let mut p = || {
                Point3::new(
                    e.max.x_m * rng.random::<f64>(),
                    e.max.y_m * rng.random::<f64>(),
                    100.0 + 300.0 * rng.random::<f64>(),
                )
            };
            let (a, b) = (p(), p());
            let t = rng.random::<f64>();
            let m = point_at(a, b, t);
            let whole = segment_min_agl_exact(&dem, a, b).unwrap().min_agl_m;
            let parts = segment_min_agl_exact(&dem, a, m)
                .unwrap()
                .min_agl_m
                .min(segment_min_agl_exact(&dem, m, b).unwrap().min_agl_m);
            assert!((whole - parts).abs() <= 1e-9 * whole.abs().max(1.0));
        }
    }

    #[test]
    fn void_cells_error_or_are_skipped() {
        // 1 x 4 cells of 10 m: heights 0, void, 0, 0; a level segment at 20 m across all.
        let dem = Dem::new(
            1,
            4,
            10.0,
            10.0,
            vec![0.0, -9999.0, 0.0, 0.0],
            Some(-9999.0),
        )
        .unwrap();
        let (a, b) = (Point3::new(5.0, 5.0, 20.0), Point3::new(35.0, 5.0, 20.0));
        assert!(segment_min_agl_exact(&dem, a, b).is_err());
        let m = segment_min_agl_exact_with(&dem, a, b, VoidCells::Skip).unwrap();
        assert_eq!(m.min_agl_m, 20.0);
        let pyr = MaxPyramid::new(&dem);
        let p = segment_min_agl_pyramid_with(&pyr, &dem, a, b, 10.0, VoidCells::Skip).unwrap();
        assert_eq!(p.min_agl_m, 20.0);
        // Wholly over the void's cells: no measured ground.
        let (c, d) = (Point3::new(12.0, 5.0, 20.0), Point3::new(14.0, 5.0, 20.0));
        let w = segment_min_agl_exact_with(&dem, c, d, VoidCells::Skip).unwrap();
        assert_eq!(w.min_agl_m, f64::INFINITY);
    }

    #[test]
    fn off_map_and_degenerate_inputs() {
        let dem = Dem::new(3, 4, 2.0, 2.0, (0..12).map(|v| v as f32).collect(), None).unwrap();
        // Beyond the pixel-centre extent the surface is clamped (constant outwards).
        let m = segment_min_agl_exact(
            &dem,
            Point3::new(-5.0, 3.0, 30.0),
            Point3::new(20.0, 3.0, 30.0),
        )
        .unwrap();
        assert!(
            m.min_agl_m
                <= dense_min(
                    &dem,
                    Point3::new(-5.0, 3.0, 30.0),
                    Point3::new(20.0, 3.0, 30.0),
                    5000
                ) + 1e-12
        );
        let z = Point3::new(3.0, 3.0, 20.0);
        assert!(segment_min_agl_exact(&dem, z, z).unwrap().exact);
        assert!(segment_min_agl_exact(&dem, Point3::new(f64::NAN, 0.0, 0.0), z).is_err());
        let one = Dem::new(1, 1, 1.0, 1.0, vec![7.0], None).unwrap();
        let r = segment_min_agl_exact(
            &one,
            Point3::new(0.0, 0.0, 10.0),
            Point3::new(1.0, 1.0, 10.0),
        );
        assert_eq!(r.unwrap().min_agl_m, 3.0);
    }
}
