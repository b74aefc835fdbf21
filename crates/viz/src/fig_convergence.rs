//! Convergence curves: hypervolume (or best weighted cost, paper eq. 11) against iterations,
//! one line per run or algorithm, sharing one y-axis title.

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::canvas::{de, font, rgb, Drawable, Rasters};
use crate::error::VizError;
use crate::input::Convergence;
use crate::layout::{min_max, padded, tick};
use crate::palette::drone_color;

pub(crate) struct ConvergencePlot<'c>(pub &'c [Convergence]);

impl Drawable for ConvergencePlot<'_> {
    const NAME: &'static str = "convergence";

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        _: &mut Rasters,
    ) -> Result<(), VizError> {
        let curves = self.0;
        let name = Self::NAME;
        let (w_px, h_px) = root.dim_in_pixel();
        let s = f64::from(w_px.min(h_px * 4 / 3)) / 1600.0;
        let fs = |px: f64| (px * s).max(9.0);
        let (x0, x1) =
            min_max(curves.iter().flat_map(|c| c.x.iter().copied())).unwrap_or((0.0, 1.0));
        let (y0, y1) =
            min_max(curves.iter().flat_map(|c| c.y.iter().copied())).unwrap_or((0.0, 1.0));
        let (y0, y1) = padded(y0, y1, 0.05);
        let x1 = if x1 > x0 { x1 } else { x0 + 1.0 };
        // One y title when all curves agree, otherwise the distinct titles joined.
        let mut titles: Vec<&str> = curves.iter().map(|c| c.y_label.as_str()).collect();
        titles.dedup();
        let y_desc = titles.join(" / ");
        let mut chart = ChartBuilder::on(root)
            .caption("Convergence", font(fs(34.0)))
            .margin((fs(24.0)) as u32)
            .x_label_area_size((fs(70.0)) as u32)
            .y_label_area_size((fs(120.0)) as u32)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(de(name))?;
        chart
            .configure_mesh()
            .light_line_style(BLACK.mix(0.05))
            .bold_line_style(BLACK.mix(0.12))
            .x_desc("iteration")
            .y_desc(y_desc.as_str())
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .label_style(font(fs(24.0)))
            .axis_desc_style(font(fs(28.0)))
            .draw()
            .map_err(de(name))?;
        let lw = (4.0 * s).max(2.0) as u32;
        for (k, c) in curves.iter().enumerate() {
            let col = rgb(drone_color(k));
            chart
                .draw_series(LineSeries::new(
                    c.x.iter().copied().zip(c.y.iter().copied()),
                    col.stroke_width(lw),
                ))
                .map_err(de(name))?
                .label(c.label.clone())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], col.stroke_width(4))
                });
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK.mix(0.5))
            .label_font(font(fs(24.0)))
            .draw()
            .map_err(de(name))?;
        Ok(())
    }
}
