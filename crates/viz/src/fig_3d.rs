//! 3-D view (paper Fig. 11): the terrain as a shaded, colour-mapped mesh, threat columns and
//! every UAV path, seen obliquely from the south-east.
//!
//! Threats are drawn truthfully (spec `uav-model.md` §3, F2: an infinitely tall column): from
//! below the lowest ground to the top of the view, which is above every path, with the safety
//! ring `R + D + S` dashed at the ground and at the top. Axis ticks sit at round values of
//! east, north and altitude.
//!
//! Plotters has no depth buffer, so the figure uses the painter's algorithm: every terrain quad,
//! cylinder face and short path piece becomes one primitive, sorted by its depth in the chart's
//! own projection (farthest first). Paths are cut into pieces about one mesh cell long so they
//! interleave correctly with the terrain in front of and behind them.

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::canvas::{de, font, rgb, title_band, Drawable, Rasters};
use crate::color::{shade, terrain_color, ValueRange};
use crate::error::VizError;
use crate::fig_top::colour_bar;
use crate::grid::HeightGrid;
use crate::input::Scene;
use crate::layout::{min_max, tick};
use crate::palette::{drone_color, SAFETY_RING, THREAT};

const NAME: &str = "3-D";

/// Mesh resolution (cells per side) of the terrain surface.
const MESH_SIDE: usize = 56;

type P3 = (f64, f64, f64);

enum Prim {
    Face {
        pts: Vec<P3>,
        fill: RGBAColor,
        edge: Option<ShapeStyle>,
    },
    Line {
        a: P3,
        b: P3,
        style: ShapeStyle,
    },
    Dot {
        at: P3,
        r: i32,
        style: ShapeStyle,
    },
}

impl Prim {
    fn anchor(&self) -> P3 {
        match self {
            Prim::Face { pts, .. } => {
                let n = pts.len() as f64;
                let s = pts
                    .iter()
                    .fold((0.0, 0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1, a.2 + p.2));
                (s.0 / n, s.1 / n, s.2 / n)
            }
            Prim::Line { a, b, .. } => ((a.0 + b.0) / 2.0, (a.1 + b.1) / 2.0, (a.2 + b.2) / 2.0),
            Prim::Dot { at, .. } => *at,
        }
    }
}

pub(crate) struct ThreeD<'s, 'a>(pub &'s Scene<'a>);

impl Drawable for ThreeD<'_, '_> {
    const NAME: &'static str = NAME;

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        _: &mut Rasters,
    ) -> Result<(), VizError> {
        let scene = self.0;
        let (w_px, h_px) = root.dim_in_pixel();
        let s = f64::from(w_px.min(h_px * 4 / 3)) / 1600.0;
        let fs = |px: f64| (px * s).max(9.0);
        // Mesh nodes at the coarse cell centres; the outer half cell is not drawn.
        let g = HeightGrid::from_dem(scene.terrain, MESH_SIDE + 1);
        let (tlo, thi) = g.range_m().ok_or_else(|| {
            VizError::invalid(
                "scene.terrain",
                "only NoData cells",
                "at least one valid height",
            )
        })?;
        let range = ValueRange::new(tlo, thi);
        let (wm, hm) = (g.width_m, g.height_m);
        let top = min_max(
            scene
                .paths
                .iter()
                .flat_map(|p| p.points.iter().map(|q| q[2]))
                .chain([thi]),
        )
        .map_or(thi, |r| r.1);
        let z0 = tlo - 0.02 * (top - tlo).max(1.0);
        // Threat columns rise to the top of the view, clearly above the highest path.
        let z1 = top + 0.08 * (top - tlo).max(1.0);

        let body = title_band(root, &scene.title, NAME, fs(34.0))?;
        let bar_w = (f64::from(w_px) * 0.12) as u32;
        let (main, bar) = body.split_horizontally(w_px - bar_w);
        let (mw, mh) = main.dim_in_pixel();
        let mut chart = ChartBuilder::on(&main)
            .margin((fs(10.0)) as u32)
            .build_cartesian_3d(0.0..wm, z0..z1, -hm..0.0)
            .map_err(de(NAME))?;
        // Horizontal metres keep their proportions; the vertical axis is exaggerated to 40 % of
        // the longer side so relief and flight altitudes read clearly.
        let side = f64::from(mw.min(mh * 5 / 4)) * 0.62;
        let (sx, sz) = if wm >= hm {
            (side, side * hm / wm)
        } else {
            (side * wm / hm, side)
        };
        let sy = side * 0.4;
        let exaggeration = (sy / (z1 - z0)) / (sx / wm);
        chart.set_3d_pixel_range((sx as i32, sy as i32, sz as i32));
        chart.with_projection(|mut pb| {
            pb.yaw = 0.62;
            pb.pitch = 0.52;
            pb.scale = 0.95;
            pb.into_matrix()
        });
        // Plotters' 3-D frame is left-handed (x right, y up, z towards the viewer), so north runs
        // along -z: the third coordinate is minus metres north, whose round tick positions are
        // round northings. The south-east corner carries both the last x label and north 0:
        // print only the x one.
        let north_label = |v: &f64| {
            if v.abs() < 1e-9 * hm {
                String::new()
            } else {
                tick(&-v)
            }
        };
        chart
            .configure_axes()
            .light_grid_style(BLACK.mix(0.04))
            .bold_grid_style(BLACK.mix(0.12))
            .axis_panel_style(RGBColor(245, 245, 245).mix(0.9))
            .max_light_lines(2)
            .x_labels(6)
            .y_labels(5)
            .z_labels(6)
            .label_style(font(fs(20.0)))
            .x_formatter(&tick)
            .y_formatter(&tick)
            .z_formatter(&north_label)
            .draw()
            .map_err(de(NAME))?;

        let mut prims: Vec<Prim> = Vec::new();
        // Terrain quads, coloured by height and lit from the north-west (Lambert).
        let light = {
            let (az, alt) = (315f64.to_radians(), 45f64.to_radians());
            [az.sin() * alt.cos(), az.cos() * alt.cos(), alt.sin()]
        };
        let edge = RGBColor(60, 45, 30).mix(0.18).stroke_width(1);
        for r in 0..g.rows - 1 {
            for c in 0..g.cols - 1 {
                let corners = [(r, c), (r, c + 1), (r + 1, c + 1), (r + 1, c)];
                let pts: Vec<P3> = corners
                    .iter()
                    .map(|&(i, j)| (g.x_of_col(j), g.at(i, j), -g.y_of_row(i)))
                    .collect();
                if pts.iter().any(|p| !p.1.is_finite()) {
                    continue;
                }
                let mean = pts.iter().map(|p| p.1).sum::<f64>() / 4.0;
                // Surface normal from the two diagonals, in metres (x east, y north, z up).
                let d1 = (
                    pts[2].0 - pts[0].0,
                    pts[2].2 - pts[0].2,
                    pts[2].1 - pts[0].1,
                );
                let d2 = (
                    pts[3].0 - pts[1].0,
                    pts[3].2 - pts[1].2,
                    pts[3].1 - pts[1].1,
                );
                let n = (
                    d1.1 * d2.2 - d1.2 * d2.1,
                    d1.2 * d2.0 - d1.0 * d2.2,
                    d1.0 * d2.1 - d1.1 * d2.0,
                );
                let len = (n.0 * n.0 + n.1 * n.1 + n.2 * n.2).sqrt().max(1e-12);
                let sign = if n.2 < 0.0 { -1.0 } else { 1.0 };
                let lit = sign * (n.0 * light[0] + n.1 * light[1] + n.2 * light[2]) / len;
                let col = shade(
                    terrain_color(range.normalize(mean)),
                    0.5 + 0.72 * lit.clamp(0.0, 1.0),
                );
                prims.push(Prim::Face {
                    pts,
                    fill: rgb(col).to_rgba(),
                    edge: Some(edge),
                });
            }
        }
        // Threat columns from below the lowest ground to the top of the view.
        let red = rgb(THREAT);
        let ring_col = rgb(SAFETY_RING);
        let ring_at = |t: &crate::input::ThreatCylinder, r: f64, n: usize| -> Vec<(f64, f64)> {
            (0..=n)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / n as f64;
                    (t.center_x_m + r * a.cos(), -(t.center_y_m + r * a.sin()))
                })
                .collect()
        };
        for t in &scene.threats {
            let n = 32;
            let ring = ring_at(t, t.radius_m, n);
            if t.margin_m > 0.0 {
                // Dashed safety ring at the ground and at the top: every other piece.
                let outer = ring_at(t, t.radius_m + t.margin_m, 2 * n);
                for z in [z0, z1] {
                    for k in (0..2 * n).step_by(2) {
                        let (a, b) = (outer[k], outer[k + 1]);
                        prims.push(Prim::Line {
                            a: (a.0, z, a.1),
                            b: (b.0, z, b.1),
                            style: ring_col.stroke_width(2),
                        });
                    }
                }
            }
            let (zb, zt) = (z0, z1);
            for k in 0..n {
                let (a, b) = (ring[k], ring[k + 1]);
                prims.push(Prim::Face {
                    pts: vec![
                        (a.0, zb, a.1),
                        (b.0, zb, b.1),
                        (b.0, zt, b.1),
                        (a.0, zt, a.1),
                    ],
                    fill: red.mix(0.30),
                    edge: None,
                });
                prims.push(Prim::Line {
                    a: (a.0, zt, a.1),
                    b: (b.0, zt, b.1),
                    style: red.stroke_width(2),
                });
            }
            prims.push(Prim::Face {
                pts: ring.iter().map(|&(x, y)| (x, zt, y)).collect(),
                fill: red.mix(0.45),
                edge: None,
            });
        }
        // Paths, cut into pieces about one mesh cell long.
        let piece = (wm / g.cols as f64).min(hm / g.rows as f64);
        let lw = (4.0 * s).max(2.0) as u32;
        for (i, p) in scene.paths.iter().enumerate() {
            let col = rgb(drone_color(i));
            for w in p.points.windows(2) {
                let (a, b) = (w[0], w[1]);
                let len = (b[0] - a[0]).hypot(b[1] - a[1]);
                let k = (len / piece).ceil().max(1.0) as usize;
                for q in 0..k {
                    let (t0, t1) = (q as f64 / k as f64, (q + 1) as f64 / k as f64);
                    let at = |t: f64| {
                        (
                            a[0] + t * (b[0] - a[0]),
                            a[2] + t * (b[2] - a[2]),
                            -(a[1] + t * (b[1] - a[1])),
                        )
                    };
                    prims.push(Prim::Line {
                        a: at(t0),
                        b: at(t1),
                        style: col.stroke_width(lw),
                    });
                }
            }
            let mr = (7.0 * s).max(3.0) as i32;
            for (k, q) in p.points.iter().enumerate() {
                let end = k == 0 || k + 1 == p.points.len();
                prims.push(Prim::Dot {
                    at: (q[0], q[2], -q[1]),
                    r: if end { mr + 2 } else { mr / 2 + 1 },
                    style: if k + 1 == p.points.len() {
                        WHITE.filled()
                    } else {
                        col.filled()
                    },
                });
                if end {
                    prims.push(Prim::Dot {
                        at: (q[0], q[2], -q[1]),
                        r: mr + 2,
                        style: col.stroke_width(3),
                    });
                }
            }
        }
        // Farthest first.
        let coord = chart.as_coord_spec().clone();
        let mut keyed: Vec<(i32, usize)> = prims
            .iter()
            .enumerate()
            .map(|(k, p)| {
                let a = p.anchor();
                (coord.projected_depth(&a.0, &a.1, &a.2), k)
            })
            .collect();
        keyed.sort_by_key(|&(d, k)| (std::cmp::Reverse(d), k));
        for (_, k) in keyed {
            match &prims[k] {
                Prim::Face { pts, fill, edge } => {
                    chart
                        .draw_series(std::iter::once(Polygon::new(pts.clone(), fill.filled())))
                        .map_err(de(NAME))?;
                    if let Some(e) = edge {
                        let mut ring = pts.clone();
                        ring.push(pts[0]);
                        chart
                            .draw_series(std::iter::once(PathElement::new(ring, *e)))
                            .map_err(de(NAME))?;
                    }
                }
                Prim::Line { a, b, style } => {
                    chart
                        .draw_series(std::iter::once(PathElement::new(vec![*a, *b], *style)))
                        .map_err(de(NAME))?;
                }
                Prim::Dot { at, r, style } => {
                    chart
                        .draw_series(std::iter::once(Circle::new(*at, *r, *style)))
                        .map_err(de(NAME))?;
                }
            }
        }

        // Axis titles, placed beside the middle of the axes plotters drew.
        let px = |p: P3| coord.translate(&p);
        let desc = font(fs(24.0));
        let centre = plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Center,
            plotters::style::text_anchor::VPos::Center,
        );
        let off = fs(60.0) as i32;
        let place = |p: P3, away: P3, text: &str| -> Result<(), VizError> {
            let (a, b) = (px(p), px(away));
            let (dx, dy) = (f64::from(a.0 - b.0), f64::from(a.1 - b.1));
            let l = dx.hypot(dy).max(1.0);
            let at = (
                a.0 + (dx / l * f64::from(off)) as i32,
                a.1 + (dy / l * f64::from(off)) as i32,
            );
            main.draw(&Text::new(text.to_string(), at, desc.clone().pos(centre)))
                .map_err(de(NAME))
        };
        place((wm / 2.0, z0, 0.0), (wm / 2.0, z0, -hm), "x east (m)")?;
        place((wm, z0, -hm / 2.0), (0.0, z0, -hm / 2.0), "y north (m)")?;
        let a = px((0.0, (z0 + z1) / 2.0, 0.0));
        main.draw(&Text::new(
            "altitude (m)",
            (a.0 - (fs(70.0)) as i32, a.1),
            desc.clone().pos(centre).transform(FontTransform::Rotate270),
        ))
        .map_err(de(NAME))?;

        // Legend (pixel space, upper left).
        let lf = font(fs(22.0));
        let (lx, mut ly) = ((fs(30.0)) as i32, (fs(30.0)) as i32);
        let step = (fs(22.0) * 1.6) as i32;
        for (i, p) in scene.paths.iter().enumerate() {
            let col = rgb(drone_color(i));
            main.draw(&PathElement::new(
                vec![(lx, ly), (lx + 30, ly)],
                col.stroke_width(4),
            ))
            .map_err(de(NAME))?;
            main.draw(&Text::new(
                p.label.clone(),
                (lx + 40, ly - (fs(11.0)) as i32),
                lf.clone(),
            ))
            .map_err(de(NAME))?;
            ly += step;
        }
        if !scene.threats.is_empty() {
            main.draw(&Rectangle::new(
                [(lx, ly - 8), (lx + 30, ly + 8)],
                red.mix(0.45).filled(),
            ))
            .map_err(de(NAME))?;
            main.draw(&Text::new(
                "threat: no-fly column (unbounded in height)",
                (lx + 40, ly - (fs(11.0)) as i32),
                lf.clone(),
            ))
            .map_err(de(NAME))?;
            ly += step;
            if scene.threats.iter().any(|t| t.margin_m > 0.0) {
                for k in 0..3 {
                    main.draw(&PathElement::new(
                        vec![(lx + 12 * k, ly), (lx + 12 * k + 7, ly)],
                        ring_col.stroke_width(3),
                    ))
                    .map_err(de(NAME))?;
                }
                main.draw(&Text::new(
                    "safety ring R + D + S",
                    (lx + 40, ly - (fs(11.0)) as i32),
                    lf.clone(),
                ))
                .map_err(de(NAME))?;
                ly += step;
            }
        }
        main.draw(&Text::new(
            "filled: start, open: goal",
            (lx, ly - (fs(11.0)) as i32),
            lf.clone(),
        ))
        .map_err(de(NAME))?;
        ly += step;
        main.draw(&Text::new(
            format!("vertical exaggeration ×{exaggeration:.1}"),
            (lx, ly - (fs(11.0)) as i32),
            lf,
        ))
        .map_err(de(NAME))?;

        colour_bar(
            &bar,
            range,
            "ground height (m)",
            s,
            (f64::from(mh) * 0.18) as u32,
            (f64::from(mh) * 0.25) as u32,
        )?;
        Ok(())
    }
}
