//! Side view (paper Fig. 13): each path's absolute altitude against the horizontal distance
//! flown, over the terrain profile under it, the preferred band `[h_min, h_max]` above ground
//! (spec `uav-model.md` §3, F3 — a soft objective, labelled "preferred band (soft)") and the
//! hard minimum clearance (spec §4, clearance group) as a dashed line, one panel per UAV.
//!
//! The terrain under a path is sampled at most one DEM cell apart along every segment (as the
//! clearance check of spec §4 does), so a ridge between two nodes shows up.

use plotters::coord::Shift;
use plotters::prelude::*;
use terrain::{Dem, LocalPoint};

use crate::canvas::{de, font, rgb, title_band, Drawable, Rasters};
use crate::error::VizError;
use crate::input::{PathLine, Scene};
use crate::layout::{min_max, padded, tick};
use crate::palette::{drone_color, BAND, HARD_LIMIT};

const NAME: &str = "side";

/// A path's profile: nodes and the densely sampled ground under it.
#[derive(Debug, Clone, PartialEq)]
pub struct SideProfile {
    /// Horizontal distance from the start to each node (m).
    pub node_distance_m: Vec<f64>,
    /// Absolute altitude of each node (m).
    pub node_altitude_m: Vec<f64>,
    /// `(distance_m, ground_m)` at most one DEM cell apart, nodes included.
    pub ground: Vec<(f64, f64)>,
}

/// Computes the profile of `path` over `dem` (bilinear ground heights).
///
/// Fails with the DEM's error when the ground under the path is NoData.
pub fn side_profile(dem: &Dem, path: &PathLine) -> Result<SideProfile, VizError> {
    let step = dem.cell_width_m().min(dem.cell_height_m());
    let mut node_distance_m = Vec::with_capacity(path.points.len());
    let mut ground = Vec::new();
    let mut d = 0.0;
    let sample = |x: f64, y: f64| {
        dem.sample_bilinear(LocalPoint::new(x, y)).map_err(|e| {
            VizError::invalid(
                format!("ground under path '{}'", path.label),
                format!("({x:.1}, {y:.1}) m: {e}"),
                "valid terrain under every path",
            )
        })
    };
    for (k, p) in path.points.iter().enumerate() {
        if k > 0 {
            let q = path.points[k - 1];
            let len = (p[0] - q[0]).hypot(p[1] - q[1]);
            let n = (len / step).ceil().max(1.0) as usize;
            for i in 1..=n {
                let t = i as f64 / n as f64;
                let (x, y) = (q[0] + t * (p[0] - q[0]), q[1] + t * (p[1] - q[1]));
                ground.push((d + t * len, sample(x, y)?));
            }
            d += len;
        } else {
            ground.push((0.0, sample(p[0], p[1])?));
        }
        node_distance_m.push(d);
    }
    Ok(SideProfile {
        node_distance_m,
        node_altitude_m: path.points.iter().map(|p| p[2]).collect(),
        ground,
    })
}

/// Pieces `[2k·dash, (2k + 1)·dash]` of a polyline `(x, y)` with increasing `x`, cut by linear
/// interpolation (a dashed line whose dashes do not depend on the sample spacing).
pub(crate) fn dashes(poly: &[(f64, f64)], dash: f64) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    if poly.len() < 2 || dash.is_nan() || dash <= 0.0 {
        return out;
    }
    let at = |x: f64| -> (f64, f64) {
        let k = poly.partition_point(|p| p.0 < x).clamp(1, poly.len() - 1);
        let (a, b) = (poly[k - 1], poly[k]);
        let t = if b.0 > a.0 {
            (x - a.0) / (b.0 - a.0)
        } else {
            0.0
        };
        (x, a.1 + t.clamp(0.0, 1.0) * (b.1 - a.1))
    };
    let (x0, x1) = (poly[0].0, poly[poly.len() - 1].0);
    let mut start = x0;
    while start < x1 {
        let end = (start + dash).min(x1);
        let mut piece = vec![at(start)];
        piece.extend(poly.iter().copied().filter(|p| p.0 > start && p.0 < end));
        piece.push(at(end));
        out.push(piece);
        start += 2.0 * dash;
    }
    out
}

pub(crate) struct Side<'s, 'a>(pub &'s Scene<'a>);

impl Drawable for Side<'_, '_> {
    const NAME: &'static str = NAME;

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        _rasters: &mut Rasters,
    ) -> Result<(), VizError> {
        let scene = self.0;
        if scene.paths.is_empty() {
            return Err(VizError::invalid(
                "scene.paths",
                "none",
                "at least one path for the side view",
            ));
        }
        let (w_px, h_px) = root.dim_in_pixel();
        let s = f64::from(w_px.min(h_px * 4 / 3)) / 1600.0;
        let fs = |px: f64| (px * s).max(9.0);
        let body = title_band(root, &scene.title, NAME, fs(34.0))?;
        let panels = body.split_evenly((scene.paths.len(), 1));
        let profiles = scene
            .paths
            .iter()
            .map(|p| side_profile(scene.terrain, p))
            .collect::<Result<Vec<_>, _>>()?;
        let x_max = profiles
            .iter()
            .filter_map(|p| p.node_distance_m.last().copied())
            .fold(1.0, f64::max);
        let ground_fill = RGBColor(150, 120, 85);
        let band_col = rgb(BAND);
        let hard_col = rgb(HARD_LIMIT);
        for (i, ((panel, path), prof)) in panels.iter().zip(&scene.paths).zip(&profiles).enumerate()
        {
            let last = i + 1 == scene.paths.len();
            let band = path.band_agl;
            let ys = prof
                .ground
                .iter()
                .flat_map(|&(_, g)| [g, g + band.max_m])
                .chain(prof.node_altitude_m.iter().copied());
            let (lo, hi) = min_max(ys).unwrap_or((0.0, 1.0));
            let ground_min = min_max(prof.ground.iter().map(|g| g.1)).map_or(lo, |r| r.0);
            // Headroom above the highest line for the legend, so it covers no path.
            let (y0, y1) = padded(
                lo.min(ground_min - 0.15 * (hi - lo)),
                hi + 0.5 * (hi - lo),
                0.04,
            );
            let mut chart = ChartBuilder::on(panel)
                .caption(&path.label, font(fs(28.0)))
                .margin((fs(14.0)) as u32)
                .x_label_area_size((fs(if last { 60.0 } else { 36.0 })) as u32)
                .y_label_area_size((fs(100.0)) as u32)
                .build_cartesian_2d(0.0..x_max * 1.01, y0..y1)
                .map_err(de(NAME))?;
            let mut mesh = chart.configure_mesh();
            mesh.light_line_style(BLACK.mix(0.06))
                .bold_line_style(BLACK.mix(0.15))
                .x_label_formatter(&tick)
                .y_label_formatter(&tick)
                .y_desc("altitude (m)")
                .label_style(font(fs(22.0)))
                .axis_desc_style(font(fs(24.0)));
            if last {
                mesh.x_desc("horizontal distance along the path (m)");
            }
            mesh.draw().map_err(de(NAME))?;

            // The preferred band: ground + [min, max] AGL.
            let mut poly: Vec<(f64, f64)> = prof
                .ground
                .iter()
                .map(|&(d, g)| (d, g + band.max_m))
                .collect();
            poly.extend(prof.ground.iter().rev().map(|&(d, g)| (d, g + band.min_m)));
            chart
                .draw_series(std::iter::once(Polygon::new(poly, band_col.mix(0.22))))
                .map_err(de(NAME))?
                .label(format!(
                    "preferred band (soft) {:.0}–{:.0} m AGL",
                    band.min_m, band.max_m
                ))
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - 7), (x + 20, y + 7)], band_col.mix(0.35).filled())
                });
            chart
                .draw_series(AreaSeries::new(
                    prof.ground.iter().copied(),
                    y0,
                    ground_fill.mix(0.85),
                ))
                .map_err(de(NAME))?
                .label("terrain under the path")
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - 7), (x + 20, y + 7)], ground_fill.filled())
                });
            chart
                .draw_series(LineSeries::new(
                    prof.ground.iter().copied(),
                    RGBColor(90, 65, 40).stroke_width(2),
                ))
                .map_err(de(NAME))?;
            if band.clearance_m > 0.0 {
                // Dashed: pieces of about 1/80 of the panel width.
                let hard: Vec<(f64, f64)> = prof
                    .ground
                    .iter()
                    .map(|&(d, g)| (d, g + band.clearance_m))
                    .collect();
                let pieces = dashes(&hard, x_max / 80.0);
                let style = hard_col.stroke_width((3.0 * s).max(2.0) as u32);
                chart
                    .draw_series(
                        pieces
                            .into_iter()
                            .filter(|p| p.len() > 1)
                            .map(move |p| PathElement::new(p, style)),
                    )
                    .map_err(de(NAME))?
                    .label(format!(
                        "hard limit: minimum clearance {:.0} m AGL",
                        band.clearance_m
                    ))
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 8, y)], hard_col.stroke_width(3))
                    });
            }
            let col = rgb(drone_color(i));
            let lw = (4.0 * s).max(2.0) as u32;
            let pts: Vec<(f64, f64)> = prof
                .node_distance_m
                .iter()
                .copied()
                .zip(prof.node_altitude_m.iter().copied())
                .collect();
            chart
                .draw_series(std::iter::once(PathElement::new(
                    pts.clone(),
                    col.stroke_width(lw),
                )))
                .map_err(de(NAME))?
                .label(format!("{} altitude", path.label))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(4))
                });
            let mr = (6.0 * s).max(3.0) as i32;
            chart
                .draw_series(pts.iter().map(|&p| Circle::new(p, mr, col.filled())))
                .map_err(de(NAME))?;
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK.mix(0.5))
                .label_font(font(fs(20.0)))
                .draw()
                .map_err(de(NAME))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::AglBand;

    #[test]
    fn profile_distances_and_dense_ground() {
        // Ground rises 1 m per metre east: h = x (pixel centres at 0.5, 1.5, ...).
        let cols = 100;
        let h: Vec<f32> = (0..10 * cols).map(|k| (k % cols) as f32 + 0.5).collect();
        let dem = Dem::new(10, cols, 1.0, 1.0, h, None).unwrap();
        let path = PathLine {
            label: "UAV".into(),
            points: vec![[10.5, 5.0, 50.0], [40.5, 5.0, 60.0], [40.5, 9.0, 60.0]],
            band_agl: AglBand {
                min_m: 5.0,
                max_m: 20.0,
                clearance_m: 2.0,
            },
        };
        let p = side_profile(&dem, &path).unwrap();
        assert_eq!(p.node_distance_m, vec![0.0, 30.0, 34.0]);
        assert_eq!(p.node_altitude_m, vec![50.0, 60.0, 60.0]);
        assert_eq!(p.ground.len(), 1 + 30 + 4);
        for &(d, g) in &p.ground[..31] {
            assert!((g - (10.5 + d)).abs() < 1e-9, "d = {d}: ground {g}");
        }
        assert!(p.ground.windows(2).all(|w| w[1].0 > w[0].0));
    }

    #[test]
    fn dashes_follow_the_line_and_alternate() {
        let line = [(0.0, 0.0), (10.0, 10.0)];
        let d = dashes(&line, 1.0);
        assert_eq!(d.len(), 5);
        assert_eq!(d[0], vec![(0.0, 0.0), (1.0, 1.0)]);
        assert_eq!(d[4], vec![(8.0, 8.0), (9.0, 9.0)]);
        // A vertex inside a dash is kept, so the dash bends with the ground.
        let bent = [(0.0, 0.0), (0.5, 3.0), (4.0, 3.0)];
        assert_eq!(
            dashes(&bent, 1.0)[0],
            vec![(0.0, 0.0), (0.5, 3.0), (1.0, 3.0)]
        );
        assert!(dashes(&line[..1], 1.0).is_empty());
    }
}
