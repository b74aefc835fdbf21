//! Which metric frame the model uses for a georeferenced DEM (spec `uav-model.md` §1: "Where the
//! CRS's units are not ground metres (degrees, Web Mercator, a CRS whose scale factor over the
//! map departs from 1 by more than 0.1 %), the model frame is a local metric frame (a local
//! transverse Mercator) and model-frame points are mapped into the DEM's CRS for sampling (an
//! affine approximation of that mapping is allowed where its error over the map stays below
//! 1 % of a cell)").
//!
//! The DEM is never resampled. The choice:
//! - [`FrameKind::Native`]: a projected CRS whose ground metres per map metre stay within
//!   0.1 % of 1 at 9 × 9 points over the map: the model frame is the CRS's own grid (cell size
//!   = pixel size × metres per unit). Unchanged from before this module existed.
//! - [`FrameKind::LocalAffine`]: otherwise. The true local frame is a transverse Mercator
//!   (k = 1) centred on the map, on the CRS's ellipsoid; the model frame is its best
//!   raster-aligned affine approximation: cell size = ground size of a cell at the map centre,
//!   `y` = the raster's up direction (grid north, which differs from true north by the
//!   reported convergence). The largest distance between a raster position placed by the
//!   affine frame and by the true local transverse Mercator is measured at 9 × 9 points (after
//!   the best rotation and offset); above 1 % of a cell the DEM is refused with a `gdalwarp`
//!   command that reprojects it to its UTM zone.

use serde::Serialize;

use crate::frames::LatLon;
use crate::georef::GeoReference;
use crate::projection::CrsTransform;

/// Largest accepted departure of ground metres per map metre from 1 in a native frame.
pub const NATIVE_SCALE_TOLERANCE: f64 = 1e-3;
/// Largest accepted affine-approximation error, as a fraction of the smaller cell side.
pub const AFFINE_TOLERANCE_CELLS: f64 = 0.01;

/// How the model frame relates to the DEM's CRS.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FrameKind {
    /// The CRS grid itself, in metres.
    Native,
    /// A local transverse Mercator centred on the map, approximated by an affine map of the
    /// raster (error below 1 % of a cell).
    LocalAffine,
}

/// The model frame chosen for a DEM, with the figures that justified it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelFrame {
    /// Which frame.
    pub kind: FrameKind,
    /// Model-frame cell width (m).
    pub cell_width_m: f64,
    /// Model-frame cell height (m).
    pub cell_height_m: f64,
    /// Smallest and largest ground metres per map unit (x and y, over the map) times the
    /// unit's nominal metres: 1 ± 0.001 for a native frame.
    pub scale_min: f64,
    /// See `scale_min`.
    pub scale_max: f64,
    /// Centre of the map (own datum) — the local transverse Mercator's origin.
    pub centre: LatLon,
    /// Angle from true north to the raster's up direction at the centre, degrees (clockwise
    /// positive).
    pub convergence_deg: f64,
    /// Largest error of the affine approximation over the map, metres (0 for native).
    pub affine_error_m: f64,
}

impl ModelFrame {
    /// One line for reports, e.g. `native CRS grid (scale 0.99960-0.99961)`.
    pub fn describe(&self) -> String {
        match self.kind {
            FrameKind::Native => format!(
                "native CRS grid (ground/map scale {:.5}-{:.5})",
                self.scale_min, self.scale_max
            ),
            FrameKind::LocalAffine => {
                let scale = if self.scale_min.is_finite() {
                    format!(
                        "; ground/map scale {:.5}-{:.5}",
                        self.scale_min, self.scale_max
                    )
                } else {
                    "; the CRS is in degrees".to_string()
                };
                format!(
                    "local transverse Mercator at {:.6}°, {:.6}°, affine over the raster \
                     (error {:.4} m{scale}; grid north {:+.4}° from true north)",
                    self.centre.lat_deg,
                    self.centre.lon_deg,
                    self.affine_error_m,
                    self.convergence_deg
                )
            }
        }
    }
}

/// Chooses the model frame of a `rows × cols` raster with georeference `g` in the CRS of `t`.
/// `native_cell_m` is the native frame's cell size (pixel size × unit factor) for projected
/// CRSs. `Err` explains why no frame is accurate enough.
pub fn choose(
    g: &GeoReference,
    t: &CrsTransform,
    rows: usize,
    cols: usize,
    native_cell_m: Option<(f64, f64)>,
) -> Result<ModelFrame, String> {
    const N: usize = 9;
    let unit = if t.is_geographic() { 1.0 } else { t.to_meter() };
    let centre_map = g.raster_to_map(0.5 * cols as f64, 0.5 * rows as f64);
    let centre = t
        .map_to_geodetic(centre_map.0, centre_map.1)
        .ok_or_else(|| format!("map centre {centre_map:?} is outside the CRS's domain"))?;
    // Scale at 9 × 9 points, measured over one pixel.
    let (mut smin, mut smax) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut grid = Vec::with_capacity(N * N);
    for i in 0..N {
        for j in 0..N {
            let c = cols as f64 * i as f64 / (N - 1) as f64;
            let r = rows as f64 * j as f64 / (N - 1) as f64;
            let (x, y) = g.raster_to_map(c, r);
            let ll = t
                .map_to_geodetic(x, y)
                .ok_or_else(|| format!("raster position ({c}, {r}) is outside the CRS's domain"))?;
            grid.push((c, r, ll));
            if !t.is_geographic() {
                let h = g.pixel_scale_x.min(g.pixel_scale_y);
                let (sx, sy) = t
                    .ground_per_map_unit(x, y, h)
                    .ok_or_else(|| format!("no scale factor at map ({x}, {y})"))?;
                for s in [sx / unit, sy / unit] {
                    smin = smin.min(s);
                    smax = smax.max(s);
                }
            }
        }
    }
    if let (false, Some((w, h))) = (t.is_geographic(), native_cell_m) {
        if (smin - 1.0).abs() <= NATIVE_SCALE_TOLERANCE
            && (smax - 1.0).abs() <= NATIVE_SCALE_TOLERANCE
        {
            return Ok(ModelFrame {
                kind: FrameKind::Native,
                cell_width_m: w,
                cell_height_m: h,
                scale_min: smin,
                scale_max: smax,
                centre,
                convergence_deg: convergence_deg(g, t, centre_map)?,
                affine_error_m: 0.0,
            });
        }
    }
    // Local transverse Mercator at the centre (k = 1) on the CRS's ellipsoid.
    let (a, f) = t.ellipsoid();
    let ltm = CrsTransform::from_proj_string(&format!(
        "+proj=tmerc +lat_0={} +lon_0={} +k=1 +x_0=0 +y_0=0 +a={a} +rf={} +units=m +no_defs",
        centre.lat_deg,
        centre.lon_deg,
        if f == 0.0 { 0.0 } else { 1.0 / f }
    ))
    .or_else(|_| {
        CrsTransform::from_proj_string(&format!(
            "+proj=tmerc +lat_0={} +lon_0={} +k=1 +x_0=0 +y_0=0 +R={a} +units=m +no_defs",
            centre.lat_deg, centre.lon_deg
        ))
    })?;
    let mut pts = Vec::with_capacity(grid.len());
    for &(c, r, ll) in &grid {
        let (x, y) = ltm
            .geodetic_to_map(ll)
            .ok_or_else(|| format!("no local transverse Mercator position for {ll:?}"))?;
        pts.push((c, r, x, y));
    }
    // Least-squares affine (x, y) = A·(c, r) + b; cell sizes are the column norms of A.
    let fit = affine_fit(&pts);
    let (ax, ay) = (fit[0], fit[3]); // d(x, y)/dc
    let (bx, by) = (fit[1], fit[4]); // d(x, y)/dr
    let cell_w = ax.hypot(ay);
    let cell_h = bx.hypot(by);
    // Raster "up" is −r: its bearing from true north (+y of the local TM), clockwise.
    let convergence = (-bx).atan2(-by).to_degrees();
    // The model frame: rotation θ (of the column direction) and diagonal scale.
    let theta = ay.atan2(ax);
    let (ct, st) = (theta.cos(), theta.sin());
    let model = |c: f64, r: f64| {
        let (u, v) = (c * cell_w, -r * cell_h);
        (ct * u - st * v, st * u + ct * v)
    };
    // Best offset = mean difference; error = largest residual.
    let n = pts.len() as f64;
    let (mut ox, mut oy) = (0.0, 0.0);
    for &(c, r, x, y) in &pts {
        let (mx, my) = model(c, r);
        ox += (x - mx) / n;
        oy += (y - my) / n;
    }
    let err = pts
        .iter()
        .map(|&(c, r, x, y)| {
            let (mx, my) = model(c, r);
            (mx + ox - x).hypot(my + oy - y)
        })
        .fold(0.0f64, f64::max);
    let (smin, smax) = if t.is_geographic() {
        (f64::NAN, f64::NAN)
    } else {
        (smin, smax)
    };
    let frame = ModelFrame {
        kind: FrameKind::LocalAffine,
        cell_width_m: cell_w,
        cell_height_m: cell_h,
        scale_min: smin,
        scale_max: smax,
        centre,
        convergence_deg: convergence,
        affine_error_m: err,
    };
    let tol = AFFINE_TOLERANCE_CELLS * cell_w.min(cell_h);
    if err.is_nan() || err > tol {
        let zone = ((centre.lon_deg + 180.0) / 6.0).floor().clamp(0.0, 59.0) as u32 + 1;
        let epsg = if centre.lat_deg < 0.0 { 32700 } else { 32600 } + zone;
        return Err(format!(
            "its CRS is not in ground metres and a raster-aligned metric frame would misplace \
             points by up to {err:.3} m ({:.1} % of a {:.3} m cell; at most {:.0} % allowed) — \
             reproject it, e.g. `gdalwarp -t_srs EPSG:{epsg} -r bilinear IN.tif OUT.tif`",
            100.0 * err / cell_w.min(cell_h),
            cell_w.min(cell_h),
            100.0 * AFFINE_TOLERANCE_CELLS
        ));
    }
    Ok(frame)
}

/// Angle from true north to the raster's up direction at map point `m`, degrees clockwise.
fn convergence_deg(g: &GeoReference, t: &CrsTransform, m: (f64, f64)) -> Result<f64, String> {
    let h = g.pixel_scale_y;
    let p = t.map_to_geodetic(m.0, m.1 - h);
    let q = t.map_to_geodetic(m.0, m.1 + h);
    let (Some(p), Some(q)) = (p, q) else {
        return Err(format!("no convergence at map {m:?}"));
    };
    let (a, f) = t.ellipsoid();
    let lat = 0.5 * (p.lat_deg + q.lat_deg);
    let (mm, nn) = crate::projection::radii_of_curvature(a, f, lat.to_radians());
    let de = (q.lon_deg - p.lon_deg).to_radians() * nn * lat.to_radians().cos();
    let dn = (q.lat_deg - p.lat_deg).to_radians() * mm;
    Ok(de.atan2(dn).to_degrees())
}

/// Least-squares fit of x = a0·c + a1·r + a2 and y = a3·c + a4·r + a5 over `(c, r, x, y)`.
fn affine_fit(pts: &[(f64, f64, f64, f64)]) -> [f64; 6] {
    // Centre the inputs for conditioning, then solve the 2 × 2 normal equations.
    let n = pts.len() as f64;
    let (mc, mr, mx, my) = pts.iter().fold((0.0, 0.0, 0.0, 0.0), |a, p| {
        (a.0 + p.0 / n, a.1 + p.1 / n, a.2 + p.2 / n, a.3 + p.3 / n)
    });
    let (mut scc, mut scr, mut srr) = (0.0, 0.0, 0.0);
    let (mut sxc, mut sxr, mut syc, mut syr) = (0.0, 0.0, 0.0, 0.0);
    for &(c, r, x, y) in pts {
        let (c, r, x, y) = (c - mc, r - mr, x - mx, y - my);
        scc += c * c;
        scr += c * r;
        srr += r * r;
        sxc += x * c;
        sxr += x * r;
        syc += y * c;
        syr += y * r;
    }
    let det = scc * srr - scr * scr;
    let a0 = (sxc * srr - sxr * scr) / det;
    let a1 = (sxr * scc - sxc * scr) / det;
    let a3 = (syc * srr - syr * scr) / det;
    let a4 = (syr * scc - syc * scr) / det;
    [
        a0,
        a1,
        mx - a0 * mc - a1 * mr,
        a3,
        a4,
        my - a3 * mc - a4 * mr,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::georef::{Crs, RasterType};

    fn georef(code: u16, tl: (f64, f64), px: f64) -> GeoReference {
        GeoReference {
            crs: Crs::ProjectedEpsg {
                code,
                citation: None,
            },
            top_left_x: tl.0,
            top_left_y: tl.1,
            pixel_scale_x: px,
            pixel_scale_y: px,
            raster_type: RasterType::PixelIsArea,
        }
    }

    #[test]
    fn utm_near_the_central_meridian_is_native() {
        let t = CrsTransform::from_epsg(28348).unwrap();
        let g = georef(28348, (566_710.0, 8_842_640.0), 5.0);
        let f = choose(&g, &t, 879, 1045, Some((5.0, 5.0))).unwrap();
        assert_eq!(f.kind, FrameKind::Native);
        assert_eq!((f.cell_width_m, f.cell_height_m), (5.0, 5.0));
        assert!(f.scale_min > 0.9990 && f.scale_max < 1.001, "{f:?}");
    }

    #[test]
    fn web_mercator_gets_a_local_frame_with_true_cell_size() {
        let t = CrsTransform::from_epsg(3857).unwrap();
        // 40 × 30 cells of 10 map metres at about 37.5°S, 145°E.
        let phi = (-37.5f64).to_radians();
        let y = 6_378_137.0 * (std::f64::consts::FRAC_PI_4 + phi / 2.0).tan().ln();
        let x = 6_378_137.0 * 145f64.to_radians();
        let g = georef(3857, (x, y), 10.0);
        let f = choose(&g, &t, 30, 40, Some((10.0, 10.0))).unwrap();
        assert_eq!(f.kind, FrameKind::LocalAffine);
        // A Web Mercator metre is about cos φ ground metres (+26 % at 37.5°S).
        assert!((f.cell_width_m / 10.0 - phi.cos()).abs() < 3e-3, "{f:?}");
        assert!((f.cell_width_m - f.cell_height_m).abs() < 1e-3, "{f:?}");
        assert!(f.affine_error_m < 0.01 * f.cell_width_m, "{f:?}");
        assert!(f.convergence_deg.abs() < 1e-6, "{f:?}");
        // The same at 5000 × 5000 cells is refused, with a gdalwarp suggestion.
        let e = choose(&g, &t, 5000, 5000, Some((10.0, 10.0))).unwrap_err();
        assert!(e.contains("gdalwarp -t_srs EPSG:327"), "{e}");
    }

    #[test]
    fn affine_fit_recovers_an_exact_affine_map() {
        let pts: Vec<_> = (0..9)
            .flat_map(|i| (0..9).map(move |j| (i as f64, j as f64)))
            .map(|(c, r)| (c, r, 2.0 * c - 0.5 * r + 3.0, 0.25 * c + 1.5 * r - 7.0))
            .collect();
        let a = affine_fit(&pts);
        let want = [2.0, -0.5, 3.0, 0.25, 1.5, -7.0];
        for k in 0..6 {
            assert!((a[k] - want[k]).abs() < 1e-12, "{a:?}");
        }
    }
}
