//! The self-contained interactive report (`report.html`): one page that works offline.
//!
//! It embeds the vendored plotly.js (gl3d bundle, MIT licence, `vendor/plotly-LICENSE`), the
//! page script (`report.js`) and the data as JSON in a `<script type="application/json">`
//! element. The page shows
//! - the 3-D scene: terrain surface (downsampled to at most [`REPORT_GRID_SIDE`]² cells),
//!   threat cylinders, one wind cone per wind region, each UAV's chosen path and, on demand,
//!   its whole Pareto set;
//! - one Pareto-front scatter per UAV with selectable objective axes: clicking a point shows
//!   that solution's path highlighted in the 3-D view and its objective values;
//! - the summary table given by the caller.

use std::fmt::Write as _;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::VizError;
use crate::grid::HeightGrid;
use crate::input::{PathLine, PathSet, Scene, ThreatCylinder, WindGrid};

/// The vendored plotly.js bundle (`plotly.js-gl3d-dist-min`, see `vendor/`).
pub static PLOTLY_JS: &str = include_str!("../vendor/plotly-gl3d.min.js");
/// The plotly.js version that is vendored.
pub const PLOTLY_VERSION: &str = "4.1.1";
static PAGE_JS: &str = include_str!("report.js");
static PAGE_CSS: &str = include_str!("report.css");

/// Largest terrain side (cells) sent to the page.
pub const REPORT_GRID_SIDE: usize = 200;

/// Everything the report shows.
#[derive(Debug, Clone)]
pub struct Report<'a> {
    /// The scene: terrain, threats, chosen paths, wind. Its title is the page title.
    pub scene: &'a Scene<'a>,
    /// Per UAV, all Pareto-set paths with their objective vectors.
    pub path_sets: Vec<PathSet>,
    /// Objective names with units (one per objective of the path sets).
    pub objective_names: Vec<String>,
    /// Column titles of the summary table.
    pub summary_header: Vec<String>,
    /// Summary rows (strings, shown as given, HTML-escaped).
    pub summary_rows: Vec<Vec<String>>,
    /// Free-text notes shown under the table (e.g. the command line, the seed).
    pub notes: Vec<String>,
}

/// The terrain as sent to the page: plotly `surface` layout (`z[i][j]` at `(x[j], y[i])`,
/// rows from south to north), heights rounded to 0.1 m, gaps as `null`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TerrainData {
    /// Column centres (m east).
    pub x_m: Vec<f64>,
    /// Row centres (m north), increasing.
    pub y_m: Vec<f64>,
    /// Heights (m), `z_m[i][j]` at `(x_m[j], y_m[i])`.
    pub z_m: Vec<Vec<Option<f64>>>,
    /// Whole extent east-west (m).
    pub width_m: f64,
    /// Whole extent north-south (m).
    pub height_m: f64,
}

/// The JSON embedded in the page (and read back by its script).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReportData {
    /// Page title.
    pub title: String,
    /// Downsampled terrain.
    pub terrain: TerrainData,
    /// No-fly cylinders.
    pub threats: Vec<ThreatCylinder>,
    /// Chosen paths, one per UAV.
    pub paths: Vec<PathLine>,
    /// All Pareto-set paths per UAV.
    pub path_sets: Vec<PathSet>,
    /// Objective names with units.
    pub objective_names: Vec<String>,
    /// Regional wind, if any.
    pub wind: Option<WindGrid>,
    /// plotly.js version used by the page.
    pub plotly_version: String,
    /// The terrain colour map as plotly's `[[position, "rgb(r,g,b)"], ...]`.
    pub terrain_colorscale: Vec<(f64, String)>,
    /// Series colours (RGB), path `i` uses entry `i % len`.
    pub palette: Vec<[u8; 3]>,
}

fn round_to(v: f64, step: f64) -> f64 {
    (v / step).round() * step
}

fn round_points(points: &[[f64; 3]]) -> Vec<[f64; 3]> {
    // Centimetres are far below anything a drone or a screen resolves.
    points
        .iter()
        .map(|p| p.map(|v| round_to(v, 0.01)))
        .collect()
}

impl ReportData {
    /// Collects the page data from a report (validating it first).
    pub fn from_report(r: &Report<'_>) -> Result<Self, VizError> {
        r.scene.validate()?;
        for (i, ps) in r.path_sets.iter().enumerate() {
            ps.validate(i)?;
            if let Some(o) = ps.objectives.first() {
                if o.len() != r.objective_names.len() {
                    return Err(VizError::invalid(
                        format!("path_sets[{i}].objectives"),
                        format!("{} values", o.len()),
                        format!("{} values, one per objective name", r.objective_names.len()),
                    ));
                }
            }
        }
        for (i, row) in r.summary_rows.iter().enumerate() {
            if row.len() != r.summary_header.len() {
                return Err(VizError::invalid(
                    format!("summary_rows[{i}]"),
                    format!("{} cells", row.len()),
                    format!("{} cells, one per header column", r.summary_header.len()),
                ));
            }
        }
        let g = HeightGrid::from_dem(r.scene.terrain, REPORT_GRID_SIDE);
        let z_m = (0..g.rows)
            .rev()
            .map(|i| {
                (0..g.cols)
                    .map(|j| {
                        let h = g.at(i, j);
                        h.is_finite().then(|| round_to(h, 0.1))
                    })
                    .collect()
            })
            .collect();
        let terrain = TerrainData {
            x_m: (0..g.cols).map(|j| round_to(g.x_of_col(j), 0.01)).collect(),
            y_m: (0..g.rows)
                .rev()
                .map(|i| round_to(g.y_of_row(i), 0.01))
                .collect(),
            z_m,
            width_m: g.width_m,
            height_m: g.height_m,
        };
        Ok(Self {
            title: r.scene.title.clone(),
            terrain,
            threats: r.scene.threats.clone(),
            paths: r
                .scene
                .paths
                .iter()
                .map(|p| PathLine {
                    points: round_points(&p.points),
                    ..p.clone()
                })
                .collect(),
            path_sets: r
                .path_sets
                .iter()
                .map(|ps| PathSet {
                    paths: ps.paths.iter().map(|p| round_points(p)).collect(),
                    ..ps.clone()
                })
                .collect(),
            objective_names: r.objective_names.clone(),
            wind: r.scene.wind.clone(),
            plotly_version: PLOTLY_VERSION.into(),
            terrain_colorscale: crate::color::terrain_stops()
                .iter()
                .map(|&(t, c)| (t, format!("rgb({},{},{})", c[0], c[1], c[2])))
                .collect(),
            palette: crate::color::PALETTE.to_vec(),
        })
    }

    /// The data as JSON that is safe inside a `<script>` element (`</` is written `<\/`).
    pub fn to_script_json(&self) -> Result<String, VizError> {
        Ok(serde_json::to_string(self)?.replace("</", "<\\/"))
    }
}

/// Escapes text for HTML element content and attribute values.
pub fn escape_html(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

/// Builds the whole page.
pub fn render_report(r: &Report<'_>) -> Result<String, VizError> {
    let data = ReportData::from_report(r)?;
    let title = if data.title.is_empty() {
        "firepath report".to_string()
    } else {
        data.title.clone()
    };
    let mut table = String::new();
    if !r.summary_header.is_empty() {
        table.push_str("<table id=\"summary\"><thead><tr>");
        for h in &r.summary_header {
            let _ = write!(table, "<th>{}</th>", escape_html(h));
        }
        table.push_str("</tr></thead><tbody>");
        for row in &r.summary_rows {
            table.push_str("<tr>");
            for c in row {
                let _ = write!(table, "<td>{}</td>", escape_html(c));
            }
            table.push_str("</tr>");
        }
        table.push_str("</tbody></table>");
    }
    let notes: String = r
        .notes
        .iter()
        .map(|n| format!("<li>{}</li>", escape_html(n)))
        .collect();
    let json = data.to_script_json()?;
    let mut page = String::with_capacity(PLOTLY_JS.len() + json.len() + 16_384);
    let _ = write!(
        page,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{t}</title>\n<style>{css}</style>\n</head>\n<body>\n\
         <header><h1>{t}</h1><p class=\"sub\">Interactive report: drag to rotate, scroll to zoom; \
         click a point of a Pareto front to show its path.</p></header>\n\
         <main>\n<section id=\"view\"><div id=\"scene3d\" class=\"plot\"></div></section>\n\
         <section id=\"fronts\"><h2>Pareto fronts</h2><div id=\"front-list\"></div>\
         <div id=\"selection\" class=\"detail\">Click a point of a front.</div></section>\n\
         <section id=\"table\"><h2>Summary</h2>{table}<ul class=\"notes\">{notes}</ul></section>\n\
         <p id=\"status\" class=\"status\"></p>\n</main>\n\
         <footer>Made by firepath. Plotting: plotly.js {pv} (MIT licence), embedded.</footer>\n\
         <script id=\"firepath-data\" type=\"application/json\">{json}</script>\n\
         <script>{plotly}</script>\n<script>{js}</script>\n</body>\n</html>\n",
        t = escape_html(&title),
        css = PAGE_CSS,
        pv = PLOTLY_VERSION,
        plotly = PLOTLY_JS,
        js = PAGE_JS,
    );
    Ok(page)
}

/// Writes the report atomically to `path` (through `outfile::write_atomic`).
pub fn write_report(path: impl AsRef<Path>, r: &Report<'_>) -> Result<(), VizError> {
    let page = render_report(r)?;
    let path = path.as_ref();
    outfile::write_atomic(path, page).map_err(|source| VizError::Io {
        path: path.to_path_buf(),
        source,
    })
}
