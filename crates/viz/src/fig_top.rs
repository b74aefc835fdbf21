//! Top view (paper Fig. 12): hillshaded colour-mapped terrain with contours and a colour bar,
//! threat circles with their dashed safety ring `R + D + S` (spec `uav-model.md` §3, F2), one
//! wind arrow per region (§3, F5), and every path with its start and goal markers.
//!
//! Labels stay readable: threat names are dark text on a pale box (not red on red), and the
//! wind speeds are drawn after the paths, on a pale box, so no path hides them.

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::canvas::{de, draw_legend, font, rgb, title_band, Drawable, Rasters, Swatch};
use crate::color::{hillshade, shade, terrain_color, ValueRange};
use crate::contour::{contour_segments, nice_levels};
use crate::error::VizError;
use crate::grid::HeightGrid;
use crate::input::{Scene, WindGrid};
use crate::layout::{equal_aspect_padding, tick};
use crate::palette::{drone_color, SAFETY_RING, THREAT, WIND};

const NAME: &str = "top";

/// A wind arrow in the model frame: from `tail` to `head`, `(x_m, y_m)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindArrow {
    /// Arrow start (m).
    pub tail: (f64, f64),
    /// Arrow tip (m); the air moves from `tail` towards `head`.
    pub head: (f64, f64),
    /// Wind speed (m/s).
    pub speed_mps: f64,
}

/// One arrow per wind region, centred in the region, pointing where the air moves; the
/// strongest wind gets an arrow 70 % of the smaller region side long.
pub fn wind_arrows(wind: &WindGrid, width_m: f64, height_m: f64) -> Vec<WindArrow> {
    let (rw, rh) = (width_m / wind.cols as f64, height_m / wind.rows as f64);
    let max_speed = wind
        .vectors
        .iter()
        .map(|v| v.east_mps.hypot(v.north_mps))
        .fold(0.0, f64::max);
    let full = 0.7 * rw.min(rh);
    let mut out = Vec::with_capacity(wind.vectors.len());
    for r in 0..wind.rows {
        for c in 0..wind.cols {
            let v = wind.vectors[r * wind.cols + c];
            let speed = v.east_mps.hypot(v.north_mps);
            // Row 0 is the north edge, so its centre has the largest y.
            let centre = ((c as f64 + 0.5) * rw, height_m - (r as f64 + 0.5) * rh);
            let len = if max_speed > 0.0 {
                full * speed / max_speed
            } else {
                0.0
            };
            let (ux, uy) = if speed > 0.0 {
                (v.east_mps / speed, v.north_mps / speed)
            } else {
                (0.0, 0.0)
            };
            out.push(WindArrow {
                tail: (centre.0 - 0.5 * len * ux, centre.1 - 0.5 * len * uy),
                head: (centre.0 + 0.5 * len * ux, centre.1 + 0.5 * len * uy),
                speed_mps: speed,
            });
        }
    }
    out
}

/// The colour-mapped, hillshaded terrain as RGB pixels (one per grid cell, row 0 north).
pub(crate) fn shaded_relief(g: &HeightGrid, range: ValueRange) -> Vec<u8> {
    let hs = hillshade(g, 1.0);
    let mut out = Vec::with_capacity(g.rows * g.cols * 3);
    for (k, &h) in g.heights_m.iter().enumerate() {
        let c = if h.is_finite() {
            // Flat ground (hillshade sin 45° ≈ 0.71) keeps its colour; slopes darken or lighten.
            shade(terrain_color(range.normalize(h)), 0.45 + 0.78 * hs[k])
        } else {
            [255, 255, 255]
        };
        out.extend_from_slice(&c);
    }
    out
}

/// Polygon approximating a circle (model frame).
pub(crate) fn circle_points(cx: f64, cy: f64, r: f64, n: usize) -> Vec<(f64, f64)> {
    (0..=n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            (cx + r * a.cos(), cy + r * a.sin())
        })
        .collect()
}

pub(crate) struct Top<'s, 'a>(pub &'s Scene<'a>);

impl Drawable for Top<'_, '_> {
    const NAME: &'static str = NAME;

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        rasters: &mut Rasters,
    ) -> Result<(), VizError> {
        let scene = self.0;
        let (w_px, h_px) = root.dim_in_pixel();
        let s = f64::from(w_px.min(h_px * 4 / 3)) / 1600.0; // font scale: 1 at 1600 px wide
        let fs = |px: f64| (px * s).max(9.0);
        let grid = HeightGrid::from_dem(scene.terrain, 400);
        let (lo, hi) = grid.range_m().ok_or_else(|| {
            VizError::invalid(
                "scene.terrain",
                "only NoData cells",
                "at least one valid height",
            )
        })?;
        let range = ValueRange::new(lo, hi);
        let (wm, hm) = (grid.width_m, grid.height_m);

        let body = title_band(root, &scene.title, NAME, fs(34.0))?;
        // Right column: colour bar above, legend below (outside the map, so it hides nothing).
        let side_w = (f64::from(w_px) * 0.22) as u32;
        let (main, side) = body.split_horizontally(w_px - side_w);
        let (_, side_h) = side.dim_in_pixel();
        let (bar, legend_area) = side.split_vertically((f64::from(side_h) * 0.55) as u32);

        // Equal metres per pixel on both axes.
        let (label_x, label_y) = ((fs(60.0)) as u32, (fs(95.0)) as u32);
        let margin = (fs(20.0)) as u32;
        let (mw, mh) = main.dim_in_pixel();
        let avail_w = f64::from(mw) - f64::from(label_y + 2 * margin);
        let avail_h = f64::from(mh) - f64::from(label_x + 2 * margin);
        let (pad_x, pad_y) = equal_aspect_padding(avail_w, avail_h, wm, hm);
        let mut chart = ChartBuilder::on(&main)
            .margin_top(margin + (pad_y / 2.0) as u32)
            .margin_bottom(margin + (pad_y / 2.0) as u32)
            .margin_left(margin + (pad_x / 2.0) as u32)
            .margin_right(margin + (pad_x / 2.0) as u32)
            .x_label_area_size(label_x)
            .y_label_area_size(label_y)
            .build_cartesian_2d(0.0..wm, 0.0..hm)
            .map_err(de(NAME))?;

        let (xr, yr) = chart.plotting_area().get_pixel_range();
        rasters.put(
            root,
            NAME,
            ((xr.start, yr.start), (xr.end, yr.end)),
            (grid.cols as u32, grid.rows as u32),
            shaded_relief(&grid, range),
        )?;

        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("x east (m)")
            .y_desc("y north (m)")
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .label_style(font(fs(24.0)))
            .axis_desc_style(font(fs(28.0)))
            .draw()
            .map_err(de(NAME))?;

        // Contours: thin, darker than the terrain, one every nice step.
        let contour_grid = HeightGrid::from_dem(scene.terrain, 200);
        let contour_style = RGBColor(70, 50, 30).mix(0.45).stroke_width(1);
        for level in nice_levels(lo, hi, 12) {
            let segs = contour_segments(&contour_grid, level);
            chart
                .draw_series(
                    segs.into_iter()
                        .map(|sg| PathElement::new(vec![sg[0], sg[1]], contour_style)),
                )
                .map_err(de(NAME))?;
        }

        // Labels on a pale box, drawn last so nothing covers them.
        let m_per_px = wm / f64::from((xr.end - xr.start).max(1));
        let mut labels: Vec<(String, (f64, f64), RGBColor)> = Vec::new();
        let label_font = font(fs(21.0));
        // Threats.
        let threat_red = rgb(THREAT);
        let ring_col = rgb(SAFETY_RING);
        for (i, t) in scene.threats.iter().enumerate() {
            if t.margin_m > 0.0 {
                let outer = circle_points(t.center_x_m, t.center_y_m, t.radius_m + t.margin_m, 96);
                chart
                    .draw_series(
                        outer
                            .windows(2)
                            .step_by(2)
                            .map(|w| PathElement::new(vec![w[0], w[1]], ring_col.stroke_width(2))),
                    )
                    .map_err(de(NAME))?;
            }
            let pts = circle_points(t.center_x_m, t.center_y_m, t.radius_m, 96);
            chart
                .draw_series(std::iter::once(Polygon::new(
                    pts.clone(),
                    threat_red.mix(0.28),
                )))
                .map_err(de(NAME))?;
            chart
                .draw_series(std::iter::once(PathElement::new(
                    pts,
                    threat_red.stroke_width(2),
                )))
                .map_err(de(NAME))?;
            labels.push((format!("T{}", i + 1), (t.center_x_m, t.center_y_m), BLACK));
        }

        // Wind arrows, one per region.
        if let Some(wind) = &scene.wind {
            let arrows = wind_arrows(wind, wm, hm);
            let blue = rgb(WIND);
            let stroke = blue.stroke_width((3.0 * s).max(1.0) as u32);
            let head_len = 0.035 * wm.min(hm);
            for a in &arrows {
                let (dx, dy) = (a.head.0 - a.tail.0, a.head.1 - a.tail.1);
                let len = dx.hypot(dy);
                let label_pos = (
                    a.tail.0.min(a.head.0) + 0.5 * dx.abs(),
                    a.tail.1.min(a.head.1) - 0.05 * hm,
                );
                if len > 0.0 {
                    let (ux, uy) = (dx / len, dy / len);
                    let hl = head_len.min(0.5 * len);
                    let base = (a.head.0 - hl * ux, a.head.1 - hl * uy);
                    let wing = (-uy * 0.5 * hl, ux * 0.5 * hl);
                    chart
                        .draw_series(std::iter::once(PathElement::new(
                            vec![a.tail, base],
                            stroke,
                        )))
                        .map_err(de(NAME))?;
                    chart
                        .draw_series(std::iter::once(Polygon::new(
                            vec![
                                a.head,
                                (base.0 + wing.0, base.1 + wing.1),
                                (base.0 - wing.0, base.1 - wing.1),
                            ],
                            blue.filled(),
                        )))
                        .map_err(de(NAME))?;
                }
                labels.push((format!("{:.1} m/s", a.speed_mps), label_pos, blue));
            }
        }

        // Paths with node, start and goal markers.
        let lw = (4.0 * s).max(2.0) as u32;
        let mr = (7.0 * s).max(3.0) as i32;
        for (i, p) in scene.paths.iter().enumerate() {
            let col = rgb(drone_color(i));
            let xy: Vec<(f64, f64)> = p.points.iter().map(|q| (q[0], q[1])).collect();
            chart
                .draw_series(std::iter::once(PathElement::new(
                    xy.clone(),
                    WHITE.stroke_width(lw + 3),
                )))
                .map_err(de(NAME))?;
            chart
                .draw_series(std::iter::once(PathElement::new(
                    xy.clone(),
                    col.stroke_width(lw),
                )))
                .map_err(de(NAME))?;
            chart
                .draw_series(
                    xy[1..xy.len() - 1]
                        .iter()
                        .map(|&q| Circle::new(q, (mr / 2).max(2), col.filled())),
                )
                .map_err(de(NAME))?;
        }
        // Start and goal markers after every path line, so the legend lists the UAVs first.
        for (i, p) in scene.paths.iter().enumerate() {
            let col = rgb(drone_color(i));
            let xy: Vec<(f64, f64)> = p.points.iter().map(|q| (q[0], q[1])).collect();
            let start = xy[0];
            let goal = xy[xy.len() - 1];
            chart
                .draw_series([
                    Circle::new(start, mr + 2, WHITE.filled()),
                    Circle::new(start, mr, col.filled()),
                ])
                .map_err(de(NAME))?;
            chart
                .draw_series([
                    TriangleMarker::new(goal, mr * 2 + 3, WHITE.filled()),
                    TriangleMarker::new(goal, mr * 2, col.filled()),
                ])
                .map_err(de(NAME))?;
        }

        let centre = plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Center,
            plotters::style::text_anchor::VPos::Center,
        );
        for (text, at, colour) in &labels {
            let (tw, th) = main
                .estimate_text_size(text, &label_font)
                .map_err(de(NAME))?;
            let (hw, hh) = (
                (f64::from(tw) / 2.0 + 5.0) * m_per_px,
                (f64::from(th) / 2.0 + 3.0) * m_per_px,
            );
            chart
                .draw_series([
                    Rectangle::new(
                        [(at.0 - hw, at.1 - hh), (at.0 + hw, at.1 + hh)],
                        WHITE.mix(0.82).filled(),
                    ),
                    Rectangle::new(
                        [(at.0 - hw, at.1 - hh), (at.0 + hw, at.1 + hh)],
                        colour.mix(0.8).stroke_width(1),
                    ),
                ])
                .map_err(de(NAME))?;
            chart
                .draw_series(std::iter::once(Text::new(
                    text.clone(),
                    *at,
                    label_font.clone().color(colour).pos(centre),
                )))
                .map_err(de(NAME))?;
        }

        let mut entries = Vec::new();
        for (i, p) in scene.paths.iter().enumerate() {
            entries.push((Swatch::Line(rgb(drone_color(i)), 4), p.label.clone()));
        }
        entries.push((Swatch::Disc(BLACK), "start".to_string()));
        entries.push((Swatch::Triangle(BLACK), "goal".to_string()));
        if !scene.threats.is_empty() {
            entries.push((
                Swatch::Box(threat_red.mix(0.5)),
                "threat (no-fly zone)".to_string(),
            ));
            if scene.threats.iter().any(|t| t.margin_m > 0.0) {
                entries.push((
                    Swatch::Line(ring_col, 2),
                    "safety ring R + D + S".to_string(),
                ));
            }
        }
        if scene.wind.is_some() {
            entries.push((Swatch::Line(rgb(WIND), 3), "wind (per region)".to_string()));
        }
        entries.push((
            Swatch::Line(RGBColor(70, 50, 30), 1),
            "terrain contours".to_string(),
        ));
        draw_legend(
            &legend_area,
            NAME,
            ((fs(10.0)) as i32, (fs(10.0)) as i32),
            &entries,
            fs(21.0),
        )?;

        colour_bar(
            &bar,
            range,
            "ground height (m)",
            s,
            margin + (pad_y / 2.0) as u32,
            label_x,
        )?;
        Ok(())
    }
}

/// A vertical colour bar for the terrain colour map, with its own labelled axis.
pub(crate) fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    range: ValueRange,
    label: &str,
    s: f64,
    top: u32,
    bottom_label: u32,
) -> Result<(), VizError> {
    let fs = |px: f64| (px * s).max(9.0);
    let (bw, _) = area.dim_in_pixel();
    let (left, bar_px, labels_px) = (
        (10.0 * s) as u32,
        (45.0 * s).max(8.0) as u32,
        (110.0 * s).max(40.0) as u32,
    );
    let mut chart = ChartBuilder::on(area)
        .margin_top(top + (20.0 * s) as u32)
        .margin_bottom(bottom_label + (20.0 * s) as u32)
        .margin_left(left)
        .margin_right(bw.saturating_sub(left + bar_px + labels_px).max(2))
        .y_label_area_size(0)
        .right_y_label_area_size(labels_px)
        .build_cartesian_2d(0.0..1.0, range.lo..range.hi)
        .map_err(de(NAME))?;
    let n = 128;
    let step = (range.hi - range.lo) / n as f64;
    chart
        .draw_series((0..n).map(|k| {
            let v0 = range.lo + step * k as f64;
            let c = rgb(terrain_color((k as f64 + 0.5) / n as f64));
            Rectangle::new([(0.0, v0), (1.0, v0 + step)], c.filled())
        }))
        .map_err(de(NAME))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(label)
        // A leading space keeps the tick mark from reading as a minus sign.
        .y_label_formatter(&|v: &f64| format!(" {}", tick(v)))
        .label_style(font(fs(22.0)))
        .axis_desc_style(font(fs(26.0)))
        .draw()
        .map_err(de(NAME))?;
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(0.0, range.lo), (1.0, range.hi)],
            BLACK.mix(0.6).stroke_width(1),
        )))
        .map_err(de(NAME))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::WindVector;

    #[test]
    fn east_wind_points_plus_x_and_rows_start_north() {
        let wind = WindGrid {
            rows: 2,
            cols: 2,
            vectors: vec![
                WindVector {
                    east_mps: 4.0,
                    north_mps: 0.0,
                },
                WindVector {
                    east_mps: 0.0,
                    north_mps: 2.0,
                },
                WindVector {
                    east_mps: -1.0,
                    north_mps: 0.0,
                },
                WindVector {
                    east_mps: 0.0,
                    north_mps: 0.0,
                },
            ],
        };
        let a = wind_arrows(&wind, 1000.0, 800.0);
        // Region (0, 0) is the north-west quarter: centre (250, 600); east wind → +x.
        assert!(a[0].head.0 > a[0].tail.0 && (a[0].head.1 - a[0].tail.1).abs() < 1e-12);
        assert!(((a[0].head.0 + a[0].tail.0) / 2.0 - 250.0).abs() < 1e-9);
        assert!(((a[0].head.1 + a[0].tail.1) / 2.0 - 600.0).abs() < 1e-9);
        // Strongest wind: 70 % of the smaller region side (400 m).
        assert!((a[0].head.0 - a[0].tail.0 - 280.0).abs() < 1e-9);
        // North wind (air moving north) → +y, half the length of the 4 m/s arrow.
        assert!(a[1].head.1 > a[1].tail.1 && (a[1].head.1 - a[1].tail.1 - 140.0).abs() < 1e-9);
        // Region (1, 0) is south-west and its wind blows west.
        assert!(
            a[2].head.0 < a[2].tail.0 && ((a[2].head.1 + a[2].tail.1) / 2.0 - 200.0).abs() < 1e-9
        );
        assert_eq!(a[3].head, a[3].tail);
        assert_eq!(a[1].speed_mps, 2.0);
    }
}
