//! Figures and the interactive report of firepath's planning results.
//!
//! Static figures (SVG or PNG, drawn with plotters and an embedded DejaVu Sans, so they render
//! on a machine without system fonts) reproduce the paper's result figures
//! (`pvde-mojs-2025`, Figs. 11–15):
//! - [`figure_3d`]: terrain mesh, threat columns (drawn to the top of the view: the model's
//!   columns are infinitely tall) with their safety rings, and paths in 3-D (Fig. 11);
//! - [`figure_top`]: hillshaded terrain with contours and colour bar, threats and safety rings,
//!   wind arrows, paths with start/goal markers (Fig. 12);
//! - [`figure_side`]: altitude against distance along each path over the terrain profile, the
//!   preferred AGL band (soft) and the hard minimum-clearance line (Fig. 13);
//! - [`figure_front`]: pairwise projections of a Pareto front with the chosen point (Fig. 14);
//! - [`figure_convergence`]: hypervolume / best cost against iterations;
//! - [`figure_front_comparison`]: several algorithms' fronts overlaid (Fig. 15).
//!
//! [`report`] writes one self-contained, offline HTML page (vendored plotly.js) with the 3-D
//! scene, the Pareto fronts (2-D and parallel coordinates) linked to their paths, a detail
//! panel with a mission download for the clicked member, and a summary table.
//!
//! Every colour comes from [`palette`]: a drone has one colour everywhere, never threat red or
//! wind blue, checked under simulated colour-vision deficiencies.
//!
//! The inputs ([`Scene`], [`ParetoFront`], ...) are plain data so this crate does not depend on
//! the UAV model; frames and units follow spec `uav-model.md` §1 (metres, x east, y north,
//! absolute altitudes).
//!
//! # Use from a planner
//! 1. Build a [`Scene`] (`terrain: &Dem` at full resolution, [`ThreatCylinder`]s, one
//!    [`PathLine`] per UAV with `points: [x_m, y_m, altitude_m]` and its [`AglBand`], optional
//!    [`WindGrid`] with row 0 north), a [`ParetoFront`] per UAV, [`Convergence`] curves, and for
//!    comparisons a [`FrontComparison`].
//! 2. `render(&figure_top(&scene), Format::Png, PAPER_SIZE)` gives the bytes;
//!    [`write_figure`] writes them atomically.
//! 3. For the page, one [`PathSet`] per UAV (all archive paths and objective vectors, the
//!    chosen index) goes into a [`Report`]; [`write_report`] (or [`render_report`]) makes
//!    `report.html`. Inputs are validated: a NaN, a length mismatch or an index out of range is
//!    a [`VizError::Invalid`] naming the field.
//!
//! `cargo run -p viz --example sample_figures -- OUT_DIR` draws everything for a synthetic
//! scene.
//!
//! ```
//! use viz::{figure_front, render, Format, ParetoFront};
//! let front = ParetoFront {
//!     title: "UAV 1".into(),
//!     objective_names: vec!["F1 length (m)".into(), "F2 threat (m)".into()],
//!     points: vec![vec![1000.0, 3.0], vec![1100.0, 1.0]],
//!     feasible: vec![true, true],
//!     chosen: Some(1),
//!     color_index: 0, // the drone's fleet index: its palette colour
//! };
//! let svg = render(&figure_front(&front), Format::Svg, (800, 600)).unwrap();
//! assert!(String::from_utf8(svg).unwrap().contains("F1 length (m)"));
//! ```

mod canvas;
pub mod color;
pub mod contour;
mod error;
mod fig_3d;
mod fig_convergence;
mod fig_front;
mod fig_side;
mod fig_top;
mod grid;
mod input;
mod layout;
pub mod palette;
pub mod report;

use std::path::Path;

pub use canvas::Format;
pub use error::VizError;
pub use fig_side::{side_profile, SideProfile};
pub use fig_top::{wind_arrows, WindArrow};
pub use grid::HeightGrid;
pub use input::{
    AglBand, ConstraintStatus, Convergence, FrontComparison, MemberInfo, MissionEndItem,
    ParetoFront, PathLine, PathSet, Scene, ThreatCylinder, WindGrid, WindVector,
};
pub use report::{render_report, write_report, Report, ReportData};

/// The recommended size of a figure for a paper page at A4 width (px).
pub const PAPER_SIZE: (u32, u32) = (1600, 1200);

/// A figure ready to render; build one with [`figure_3d`], [`figure_top`], ...
#[derive(Debug, Clone, Copy)]
pub enum Figure<'f, 'a> {
    /// Paper Fig. 11.
    ThreeD(&'f Scene<'a>),
    /// Paper Fig. 12.
    Top(&'f Scene<'a>),
    /// Paper Fig. 13.
    Side(&'f Scene<'a>),
    /// Paper Fig. 14.
    Front(&'f ParetoFront),
    /// Convergence curves.
    Convergence(&'f [Convergence]),
    /// Paper Fig. 15.
    FrontComparison(&'f FrontComparison),
}

/// 3-D view of terrain, threats and paths (paper Fig. 11).
pub fn figure_3d<'f, 'a>(scene: &'f Scene<'a>) -> Figure<'f, 'a> {
    Figure::ThreeD(scene)
}
/// Top view (paper Fig. 12).
pub fn figure_top<'f, 'a>(scene: &'f Scene<'a>) -> Figure<'f, 'a> {
    Figure::Top(scene)
}
/// Side profiles (paper Fig. 13).
pub fn figure_side<'f, 'a>(scene: &'f Scene<'a>) -> Figure<'f, 'a> {
    Figure::Side(scene)
}
/// Pareto front projections (paper Fig. 14).
pub fn figure_front(front: &ParetoFront) -> Figure<'_, 'static> {
    Figure::Front(front)
}
/// Convergence curves.
pub fn figure_convergence(curves: &[Convergence]) -> Figure<'_, 'static> {
    Figure::Convergence(curves)
}
/// Fronts of several algorithms (paper Fig. 15).
pub fn figure_front_comparison(cmp: &FrontComparison) -> Figure<'_, 'static> {
    Figure::FrontComparison(cmp)
}

/// Renders `figure` as SVG text or PNG bytes of `size` pixels (e.g. [`PAPER_SIZE`]).
///
/// Inputs are validated first; a bad value is a [`VizError::Invalid`] naming its field.
pub fn render(
    figure: &Figure<'_, '_>,
    format: Format,
    size: (u32, u32),
) -> Result<Vec<u8>, VizError> {
    match *figure {
        Figure::ThreeD(s) => {
            s.validate()?;
            canvas::render(&fig_3d::ThreeD(s), format, size)
        }
        Figure::Top(s) => {
            s.validate()?;
            canvas::render(&fig_top::Top(s), format, size)
        }
        Figure::Side(s) => {
            s.validate()?;
            canvas::render(&fig_side::Side(s), format, size)
        }
        Figure::Front(f) => {
            f.validate()?;
            canvas::render(&fig_front::Front(f), format, size)
        }
        Figure::Convergence(c) => {
            for (i, curve) in c.iter().enumerate() {
                curve.validate(i)?;
            }
            if c.is_empty() {
                return Err(VizError::invalid(
                    "convergence",
                    "no curves",
                    "at least one curve",
                ));
            }
            canvas::render(&fig_convergence::ConvergencePlot(c), format, size)
        }
        Figure::FrontComparison(c) => {
            c.validate()?;
            canvas::render(&fig_front::Comparison(c), format, size)
        }
    }
}

/// Renders `figure` and writes it atomically to `path` (through `outfile::write_atomic`).
pub fn write_figure(
    path: impl AsRef<Path>,
    figure: &Figure<'_, '_>,
    format: Format,
    size: (u32, u32),
) -> Result<(), VizError> {
    let bytes = render(figure, format, size)?;
    let path = path.as_ref();
    outfile::write_atomic(path, bytes).map_err(|source| VizError::Io {
        path: path.to_path_buf(),
        source,
    })
}
