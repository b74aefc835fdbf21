//! Pareto fronts as pairwise projections (paper Figs. 14 and 15).
//!
//! A front of `m` objectives is drawn as the `m(m−1)/2` scatter plots of every objective pair,
//! each with labelled axes (names carry their units), laid out in a grid whose spare cell holds
//! the legend. [`Front`] draws the drone in its palette colour, marks the chosen solution (a
//! black diamond, never threat red) and draws infeasible
//! solutions as grey crosses; [`Comparison`] overlays several algorithms with one colour and
//! marker shape each.

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::canvas::{de, font, rgb, title_band, Drawable, Rasters};
use crate::error::VizError;
use crate::input::{FrontComparison, ParetoFront};
use crate::layout::{min_max, padded, tick};
use crate::palette::{drone_color, series_color, INFEASIBLE, INK};

/// The objective pairs `(i, j)`, `i < j`, in reading order.
pub(crate) fn pairs(m: usize) -> Vec<(usize, usize)> {
    (0..m)
        .flat_map(|i| (i + 1..m).map(move |j| (i, j)))
        .collect()
}

/// Grid `(rows, cols)` with room for `n` panels plus one legend cell.
pub(crate) fn grid_shape(n: usize) -> (usize, usize) {
    let slots = n + 1;
    let cols = (slots as f64).sqrt().ceil().max(1.0) as usize;
    (slots.div_ceil(cols), cols)
}

/// A marker shape, drawn in pixel space around a data point.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Marker {
    Circle,
    Triangle,
    Square,
    Diamond,
    Cross,
}

const SHAPES: [Marker; 5] = [
    Marker::Circle,
    Marker::Triangle,
    Marker::Square,
    Marker::Diamond,
    Marker::Cross,
];

/// Draws one marker per point on a chart (plotters elements differ in type per shape).
macro_rules! draw_markers {
    ($chart:expr, $kind:expr, $points:expr, $r:expr, $style:expr, $name:expr) => {{
        let (r, style) = ($r, $style);
        let pts = $points;
        match $kind {
            Marker::Circle => $chart
                .draw_series(pts.map(|p| Circle::new(p, r, style)))
                .map(|_| ()),
            Marker::Triangle => $chart
                .draw_series(pts.map(|p| TriangleMarker::new(p, r + 2, style)))
                .map(|_| ()),
            Marker::Square => $chart
                .draw_series(
                    pts.map(|p| EmptyElement::at(p) + Rectangle::new([(-r, -r), (r, r)], style)),
                )
                .map(|_| ()),
            Marker::Diamond => {
                let d = r + r / 2;
                $chart
                    .draw_series(pts.map(|p| {
                        EmptyElement::at(p)
                            + Polygon::new(vec![(0, -d), (d, 0), (0, d), (-d, 0)], style)
                    }))
                    .map(|_| ())
            }
            Marker::Cross => $chart
                .draw_series(pts.map(|p| plotters::element::Cross::new(p, r, style)))
                .map(|_| ()),
        }
        .map_err(de($name))
    }};
}

/// One scatter layer of a panel.
struct Layer<'p> {
    label: String,
    points: Vec<&'p [f64]>,
    kind: Marker,
    color: RGBColor,
    alpha: f64,
    filled: bool,
    radius: f64,
}

fn draw_pairs<DB: DrawingBackend>(
    name: &'static str,
    root: &DrawingArea<DB, Shift>,
    title: &str,
    objective_names: &[String],
    layers: &[Layer<'_>],
) -> Result<(), VizError> {
    let (w_px, h_px) = root.dim_in_pixel();
    let s = f64::from(w_px.min(h_px * 4 / 3)) / 1600.0;
    let fs = |px: f64| (px * s).max(9.0);
    let body = title_band(root, title, name, fs(34.0))?;
    let m = objective_names.len();
    let pr = pairs(m);
    let (rows, cols) = grid_shape(pr.len());
    let cells = body.split_evenly((rows, cols));
    let small = pr.len() > 3;
    let label_fs = fs(if small { 19.0 } else { 24.0 });
    let desc_fs = fs(if small { 21.0 } else { 27.0 });
    let ranges: Vec<(f64, f64)> = (0..m)
        .map(|k| {
            let all = layers
                .iter()
                .flat_map(|l| l.points.iter().map(move |p| p[k]));
            let (lo, hi) = min_max(all).unwrap_or((0.0, 1.0));
            padded(lo, hi, 0.06)
        })
        .collect();
    for (cell, &(i, j)) in cells.iter().zip(&pr) {
        let mut chart = ChartBuilder::on(cell)
            .margin((fs(16.0)) as u32)
            .x_label_area_size((label_fs * 2.6) as u32)
            .y_label_area_size((label_fs * 4.2) as u32)
            .build_cartesian_2d(ranges[i].0..ranges[i].1, ranges[j].0..ranges[j].1)
            .map_err(de(name))?;
        chart
            .configure_mesh()
            .light_line_style(BLACK.mix(0.05))
            .bold_line_style(BLACK.mix(0.12))
            .x_labels(5)
            .y_labels(5)
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .x_desc(objective_names[i].as_str())
            .y_desc(objective_names[j].as_str())
            .label_style(font(label_fs))
            .axis_desc_style(font(desc_fs))
            .draw()
            .map_err(de(name))?;
        for l in layers {
            let style = if l.filled {
                l.color.mix(l.alpha).filled()
            } else {
                l.color.mix(l.alpha).stroke_width((2.0 * s).max(1.0) as u32)
            };
            let r = (l.radius * s).max(2.0) as i32;
            draw_markers!(
                chart,
                l.kind,
                l.points.iter().map(|p| (p[i], p[j])),
                r,
                style,
                name
            )?;
        }
    }
    // Legend in the first spare cell, drawn on a unit chart so markers match the panels.
    if let Some(cell) = cells.get(pr.len()) {
        let n = layers.len().max(1) as f64;
        let mut chart = ChartBuilder::on(cell)
            .margin((fs(16.0)) as u32)
            .build_cartesian_2d(0.0..1.0, 0.0..1.0)
            .map_err(de(name))?;
        for (k, l) in layers.iter().enumerate() {
            let y = 0.5 + (n / 2.0 - k as f64 - 0.5) * 0.16;
            let style = if l.filled {
                l.color.mix(l.alpha.max(0.8)).filled()
            } else {
                l.color.stroke_width((2.0 * s).max(1.0) as u32)
            };
            let r = (l.radius * s * 1.3).max(3.0) as i32;
            draw_markers!(chart, l.kind, std::iter::once((0.12, y)), r, style, name)?;
            chart
                .draw_series(std::iter::once(Text::new(
                    format!(
                        "{} ({} point{})",
                        l.label,
                        l.points.len(),
                        if l.points.len() == 1 { "" } else { "s" }
                    ),
                    (0.22, y),
                    font(fs(26.0)).pos(plotters::style::text_anchor::Pos::new(
                        plotters::style::text_anchor::HPos::Left,
                        plotters::style::text_anchor::VPos::Center,
                    )),
                )))
                .map_err(de(name))?;
        }
    }
    Ok(())
}

pub(crate) struct Front<'f>(pub &'f ParetoFront);

impl Drawable for Front<'_> {
    const NAME: &'static str = "Pareto front";

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        _: &mut Rasters,
    ) -> Result<(), VizError> {
        let f = self.0;
        let pick = |feasible: bool| -> Vec<&[f64]> {
            f.points
                .iter()
                .zip(&f.feasible)
                .enumerate()
                .filter(|(k, (_, &ok))| ok == feasible && Some(*k) != f.chosen)
                .map(|(_, (p, _))| p.as_slice())
                .collect()
        };
        let mut layers = vec![
            Layer {
                label: "feasible".into(),
                points: pick(true),
                kind: Marker::Circle,
                color: rgb(drone_color(f.color_index)),
                alpha: 0.65,
                filled: true,
                radius: 6.0,
            },
            Layer {
                label: "infeasible".into(),
                points: pick(false),
                kind: Marker::Cross,
                color: rgb(INFEASIBLE),
                alpha: 0.8,
                filled: false,
                radius: 6.0,
            },
        ];
        if let Some(c) = f.chosen {
            layers.push(Layer {
                label: "chosen path".into(),
                points: vec![f.points[c].as_slice()],
                kind: Marker::Diamond,
                color: rgb(INK),
                alpha: 1.0,
                filled: true,
                radius: 10.0,
            });
        }
        layers.retain(|l| !l.points.is_empty() || l.label == "feasible");
        draw_pairs(Self::NAME, root, &f.title, &f.objective_names, &layers)
    }
}

pub(crate) struct Comparison<'f>(pub &'f FrontComparison);

impl Drawable for Comparison<'_> {
    const NAME: &'static str = "front comparison";

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        _: &mut Rasters,
    ) -> Result<(), VizError> {
        let c = self.0;
        let layers: Vec<Layer<'_>> = c
            .algorithms
            .iter()
            .enumerate()
            .map(|(k, (name, pts))| {
                let kind = SHAPES[k % SHAPES.len()];
                Layer {
                    label: name.clone(),
                    points: pts.iter().map(|p| p.as_slice()).collect(),
                    kind,
                    color: rgb(series_color(k)),
                    alpha: 0.7,
                    filled: !matches!(kind, Marker::Cross),
                    radius: 5.5,
                }
            })
            .collect();
        draw_pairs(Self::NAME, root, &c.title, &c.objective_names, &layers)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pair_grid_leaves_a_legend_cell() {
        assert_eq!(pairs(5).len(), 10);
        assert_eq!(pairs(2), vec![(0, 1)]);
        for m in 2..8 {
            let n = pairs(m).len();
            let (r, c) = grid_shape(n);
            assert!(r * c > n, "m = {m}");
        }
        assert_eq!(grid_shape(10), (3, 4));
    }
}
