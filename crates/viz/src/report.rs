//! The self-contained interactive report (`report.html`): one page that works offline.
//!
//! It embeds the vendored plotly.js (gl3d bundle, MIT licence, `vendor/plotly-LICENSE`), the
//! page script (`report.js`) and the data as JSON in a `<script type="application/json">`
//! element. The page shows
//! - the 3-D scene: terrain surface (downsampled to at most [`REPORT_GRID_SIDE`]² cells),
//!   threat columns drawn up to the top of the view (the model's columns are unbounded in
//!   height, spec `uav-model.md` §3, F2) with their safety rings `R + D + S`, one wind cone
//!   per wind region, each UAV's chosen path and, on demand, its whole Pareto set;
//! - per UAV, the Pareto front as a 2-D scatter whose default axes are the pair with the most
//!   mutually non-dominated members ([`default_pair`]: never length against a threat objective
//!   that is 0 for most members), and as parallel coordinates (every objective with its name
//!   and unit, feasible and infeasible members apart). Clicking a point or a line selects that
//!   member: its path is highlighted in the 3-D view and a detail panel gives its length,
//!   minimum clearance, minimum separation, feasibility, which constraints bind, and buttons
//!   that download it as a QGroundControl `.plan`, a Mission Planner `.waypoints` or a KML file,
//!   generated in the page from the embedded WGS84 nodes (geographic scenarios only);
//! - the summary table given by the caller.
//!
//! Colours come from [`crate::palette`]; the layout works from 800 px wide up (no horizontal
//! scrolling; the legend sits under the scene, not on it).

use std::fmt::Write as _;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::VizError;
use crate::grid::HeightGrid;
use crate::input::{PathLine, PathSet, Scene, ThreatCylinder, WindGrid};
use crate::palette::css;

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
    /// No-fly circles for downloaded missions' geofence: `[lat_deg, lon_deg, radius_m]`.
    pub geofence_wgs84: Vec<[f64; 3]>,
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
    /// Drone colours (RGB): drone `i` (paths and path sets) uses entry `i % len`.
    pub palette: Vec<[u8; 3]>,
    /// The colours of the other kinds of trace, as `rgb(r,g,b)`.
    pub colors: KindColors,
    /// Per path set, the default `[x, y]` objective indices of its 2-D front.
    pub default_pairs: Vec<[usize; 2]>,
    /// No-fly circles for downloaded missions: `[lat_deg, lon_deg, radius_m]`.
    pub geofence_wgs84: Vec<[f64; 3]>,
}

/// Colours of the scene's kinds of trace other than drones (from [`crate::palette`]).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct KindColors {
    /// Threat columns.
    pub threat: String,
    /// Safety rings.
    pub safety_ring: String,
    /// Wind cones.
    pub wind: String,
    /// Infeasible front members.
    pub infeasible: String,
    /// Chosen / selected markers and text.
    pub ink: String,
}

/// The objective pair `[x, y]` to show first for a front: the pair whose 2-D projection keeps
/// the most members mutually non-dominated (a real trade-off), counted over the feasible
/// members when there are any; ties go to the pair whose objectives take more distinct
/// values, then to the lower indices. With fewer than two objectives, `[0, 0]`.
///
/// So a threat objective that is 0 for most members (their 2-D front with length collapses to
/// one or two points) is not the default axis.
pub fn default_pair(objectives: &[Vec<f64>], feasible: &[bool]) -> [usize; 2] {
    let m = objectives.first().map_or(0, Vec::len);
    if m < 2 {
        return [0, 0];
    }
    let use_all = !feasible.iter().any(|&f| f) || feasible.len() != objectives.len();
    let pts: Vec<&Vec<f64>> = objectives
        .iter()
        .enumerate()
        .filter(|(k, _)| use_all || feasible[*k])
        .map(|(_, o)| o)
        .collect();
    let distinct = |i: usize| -> usize {
        let mut v: Vec<f64> = pts.iter().map(|o| o[i]).collect();
        v.sort_by(f64::total_cmp);
        let span = v.last().copied().unwrap_or(0.0) - v.first().copied().unwrap_or(0.0);
        let tol = 1e-9 * span.abs().max(1e-300);
        1 + v.windows(2).filter(|w| w[1] - w[0] > tol).count()
    };
    let counts: Vec<usize> = (0..m).map(distinct).collect();
    let mut best = ([0, 1], 0usize, 0usize);
    for i in 0..m {
        for j in i + 1..m {
            // Distinct 2-D points not dominated by another (minimisation).
            let mut xy: Vec<(f64, f64)> = pts.iter().map(|o| (o[i], o[j])).collect();
            xy.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
            xy.dedup();
            let mut nd = 0;
            let mut best_y = f64::INFINITY;
            for &(_, y) in &xy {
                // Sorted by x then y: a point is non-dominated iff its y beats every earlier y.
                if y < best_y {
                    nd += 1;
                    best_y = y;
                }
            }
            let spread = counts[i] + counts[j];
            if nd > best.1 || (nd == best.1 && spread > best.2) {
                best = ([i, j], nd, spread);
            }
        }
    }
    best.0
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
        for (i, c) in r.geofence_wgs84.iter().enumerate() {
            let ok = c.iter().all(|v| v.is_finite())
                && (-90.0..=90.0).contains(&c[0])
                && (-180.0..=180.0).contains(&c[1])
                && c[2] > 0.0;
            if !ok {
                return Err(VizError::invalid(
                    format!("geofence_wgs84[{i}]"),
                    format!("{c:?}"),
                    "[latitude in [-90, 90], longitude in [-180, 180], radius_m > 0]",
                ));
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
            palette: crate::palette::DRONES.to_vec(),
            colors: KindColors {
                threat: css(crate::palette::THREAT),
                safety_ring: css(crate::palette::SAFETY_RING),
                wind: css(crate::palette::WIND),
                infeasible: css(crate::palette::INFEASIBLE),
                ink: css(crate::palette::INK),
            },
            default_pairs: r
                .path_sets
                .iter()
                .map(|ps| default_pair(&ps.objectives, &ps.feasible))
                .collect(),
            geofence_wgs84: r.geofence_wgs84.clone(),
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
         click a point or line of a Pareto front to inspect that alternative.</p></header>\n\
         <main>\n<section id=\"view\"><div id=\"scene3d\" class=\"plot\"></div></section>\n\
         <section id=\"fronts\"><h2>Pareto fronts</h2>\
         <p class=\"hint\">Every objective is minimised. Click a point or a line to inspect \
         that alternative and download it as a mission.</p>\
         <div id=\"selection\" class=\"detail\">Click a point of a front.</div>\
         <div id=\"front-list\"></div></section>\n\
         <section id=\"table\"><h2>Summary</h2><div class=\"table-wrap\">{table}</div>\
         <ul class=\"notes\">{notes}</ul></section>\n\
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_pair_skips_a_threat_objective_that_is_mostly_zero() {
        // Objectives: length, threat (0 for all but one member), altitude, smoothness. Length
        // and altitude trade off along the whole set; length vs threat collapses to 2 points.
        let n = 12;
        let objectives: Vec<Vec<f64>> = (0..n)
            .map(|k| {
                let t = k as f64 / (n - 1) as f64;
                vec![
                    1000.0 + 400.0 * t,
                    if k == 0 { 5.0 } else { 0.0 },
                    300.0 - 150.0 * t,
                    2.0,
                ]
            })
            .collect();
        let pair = default_pair(&objectives, &vec![true; n]);
        assert_eq!(pair, [0, 2], "length vs altitude, not length vs threat");
        // Infeasible members do not count while feasible ones exist: make only 3 feasible and
        // let smoothness trade off against threat among them.
        let mut o = objectives.clone();
        let feasible: Vec<bool> = (0..n).map(|k| k < 3).collect();
        for (k, v) in o.iter_mut().enumerate().take(3) {
            v[0] = 1000.0; // same length
            v[2] = 300.0; // same altitude
            v[1] = k as f64;
            v[3] = 5.0 - k as f64;
        }
        assert_eq!(default_pair(&o, &feasible), [1, 3]);
        // One objective: nothing to pair.
        assert_eq!(default_pair(&[vec![1.0], vec![2.0]], &[]), [0, 0]);
        assert_eq!(default_pair(&[], &[]), [0, 0]);
    }
}
