//! Plain input types that the `firepath plan` command fills from its results.
//!
//! They deliberately do not mention the `uav` crate: a path is a list of points in the model
//! frame of spec `uav-model.md` §1 (metres, x east, y north, origin at the DEM's south-west
//! corner) with **absolute** altitudes; threats are the vertical cylinders of §3 (F2); the wind
//! grid is §3 (F5)'s `rows × cols` regions, row 0 at the north.

use serde::{Deserialize, Serialize};
use terrain::Dem;

use crate::error::VizError;

/// A vertical no-fly cylinder (spec §3, F2).
///
/// The model treats a threat as an infinitely tall column, so every figure draws it from the
/// ground up to the top of the view (above every path), whatever `height_m` says; `height_m`
/// is kept for the map files (KML columns). `margin_m` is `D + S` (UAV diameter plus safety
/// distance): the ring at `radius_m + margin_m` is where the threat cost F2 begins.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ThreatCylinder {
    /// Centre, metres east of the south-west corner.
    pub center_x_m: f64,
    /// Centre, metres north of the south-west corner.
    pub center_y_m: f64,
    /// Radius (m).
    pub radius_m: f64,
    /// Nominal column top, absolute altitude (m); the figures draw columns higher (see above).
    pub height_m: f64,
    /// `D + S` (m): the safety ring is drawn at `radius_m + margin_m` (0 = not drawn).
    #[serde(default)]
    pub margin_m: f64,
}

/// The preferred altitude band above ground level (spec §3, F3: `[h_min, h_max]`) — a soft
/// objective, not a limit — and the hard minimum clearance (spec §4, clearance group).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AglBand {
    /// Lower edge of the preferred band, height above ground (m).
    pub min_m: f64,
    /// Upper edge of the preferred band, height above ground (m).
    pub max_m: f64,
    /// Hard minimum clearance above ground (m; 0 = not drawn).
    #[serde(default)]
    pub clearance_m: f64,
}

/// One UAV's path: start, free nodes and goal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PathLine {
    /// Legend label (e.g. `UAV 1`).
    pub label: String,
    /// `[x_m, y_m, altitude_m]`: model frame, absolute altitude (AGL + ground).
    pub points: Vec<[f64; 3]>,
    /// The altitude band drawn in the side view (added to the ground under the path).
    pub band_agl: AglBand,
}

/// A wind vector: the direction the air moves (spec §3, F5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WindVector {
    /// Eastward component (m/s).
    pub east_mps: f64,
    /// Northward component (m/s).
    pub north_mps: f64,
}

/// The regional wind field: `rows × cols` equal rectangles over the map extent.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WindGrid {
    /// Number of region rows (north-south).
    pub rows: usize,
    /// Number of region columns (east-west).
    pub cols: usize,
    /// Row-major vectors, row 0 at the **north** edge.
    pub vectors: Vec<WindVector>,
}

/// Everything the terrain figures draw.
#[derive(Debug, Clone)]
pub struct Scene<'a> {
    /// Figure title (may be empty).
    pub title: String,
    /// The terrain (full resolution; the figures downsample it themselves).
    pub terrain: &'a Dem,
    /// No-fly cylinders.
    pub threats: Vec<ThreatCylinder>,
    /// The paths to draw, one per UAV.
    pub paths: Vec<PathLine>,
    /// Regional wind, if the scenario has one.
    pub wind: Option<WindGrid>,
}

/// A Pareto front (paper Fig. 14): objective vectors of the final archive.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ParetoFront {
    /// Figure title (e.g. `UAV 1 — PVDE-MOJS`).
    pub title: String,
    /// One name per objective, with its unit (e.g. `F1 length (m)`).
    pub objective_names: Vec<String>,
    /// Objective vectors, each `objective_names.len()` long.
    pub points: Vec<Vec<f64>>,
    /// Per point: true when its constraint violation is zero.
    pub feasible: Vec<bool>,
    /// Index of the chosen solution (the path flown), if any.
    pub chosen: Option<usize>,
    /// The drone's fleet index: its colour is [`crate::palette::drone_color`] of it.
    #[serde(default)]
    pub color_index: usize,
}

/// One convergence curve (hypervolume or best weighted cost against iterations).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Convergence {
    /// Legend label (e.g. `PVDE-MOJS, UAV 1`).
    pub label: String,
    /// Iteration numbers.
    pub x: Vec<f64>,
    /// Values at those iterations.
    pub y: Vec<f64>,
    /// Y-axis title with unit (e.g. `hypervolume (normalised)`).
    pub y_label: String,
}

/// Fronts of several algorithms on one problem (paper Fig. 15).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrontComparison {
    /// Figure title.
    pub title: String,
    /// One name per objective, with its unit.
    pub objective_names: Vec<String>,
    /// `(algorithm name, objective vectors)`.
    pub algorithms: Vec<(String, Vec<Vec<f64>>)>,
}

/// All Pareto-set paths of one UAV, for the interactive report (click a front point → path).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PathSet {
    /// The UAV's label (matches a [`PathLine::label`] of the scene when it has one).
    pub uav_label: String,
    /// One path per archive member, `[x_m, y_m, altitude_m]` as in [`PathLine::points`].
    pub paths: Vec<Vec<[f64; 3]>>,
    /// Objective vectors, one per path.
    pub objectives: Vec<Vec<f64>>,
    /// Per path: feasible (zero violation). Empty means all feasible.
    pub feasible: Vec<bool>,
    /// Index of the chosen path.
    pub chosen: usize,
    /// Per path: what the detail panel shows (length, clearance, separation, constraints and
    /// the mission to download). Empty when unknown.
    #[serde(default)]
    pub members: Vec<MemberInfo>,
    /// Cruise speed written into downloaded missions (m/s).
    #[serde(default)]
    pub speed_mps: f64,
}

/// One constraint group of a member (spec §4): its violation amount and a verdict.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConstraintStatus {
    /// Group name (`threat`, `clearance`, ...).
    pub name: String,
    /// Normalised violation amount (0 = satisfied).
    pub amount: f64,
    /// True when the group is violated or within a small margin of its limit (binds).
    pub binding: bool,
    /// Human-readable detail (e.g. `min clearance 11.2 m against 10 m`).
    pub note: String,
}

/// What the report shows for one Pareto-set member.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MemberInfo {
    /// 3-D length of the flown path (m).
    pub length_m: f64,
    /// Lowest height above ground along the path (m).
    pub min_clearance_m: f64,
    /// Closest approach to any earlier drone (m), if there is one.
    pub min_separation_m: Option<f64>,
    /// Every constraint group, in the problem's order.
    pub constraints: Vec<ConstraintStatus>,
    /// Home (take-off ground point) in WGS84: `[lat_deg, lon_deg, alt_amsl_m]`; `None` when the
    /// scenario is not geographic (no mission download then).
    pub home_wgs84: Option<[f64; 3]>,
    /// The flown nodes in WGS84, `[lat_deg, lon_deg, alt_amsl_m]` (empty when not geographic).
    pub waypoints_wgs84: Vec<[f64; 3]>,
    /// The mission's final item (the scenario's `[mission] end`), added after the waypoints of
    /// a downloaded `.plan` / `.waypoints`; `None`: no final item.
    #[serde(default)]
    pub mission_end: Option<MissionEndItem>,
}

/// A mission's final MAVLink item, as the mission files write it (`mission::mission_end`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MissionEndItem {
    /// MAVLink command (20 return to launch, 21 land, 17 loiter).
    pub command: u16,
    /// `MAV_FRAME` in a `.plan`.
    pub plan_frame: u8,
    /// `MAV_FRAME` in a `.waypoints` file.
    pub wpl_frame: u8,
    /// `[lat_deg, lon_deg, alt_amsl_m]`, `None` for return to launch.
    pub position_wgs84: Option<[f64; 3]>,
}

pub(crate) fn check_finite(field: &str, v: f64) -> Result<(), VizError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(VizError::invalid(field, v, "a finite number"))
    }
}

pub(crate) fn check_points(field: &str, points: &[[f64; 3]]) -> Result<(), VizError> {
    if points.len() < 2 {
        return Err(VizError::invalid(
            field,
            format!("{} points", points.len()),
            "at least 2 points (start and goal)",
        ));
    }
    for (i, p) in points.iter().enumerate() {
        for (k, v) in p.iter().enumerate() {
            check_finite(&format!("{field}[{i}][{k}]"), *v)?;
        }
    }
    Ok(())
}

pub(crate) fn check_vectors(
    field: &str,
    points: &[Vec<f64>],
    n_obj: usize,
) -> Result<(), VizError> {
    for (i, p) in points.iter().enumerate() {
        if p.len() != n_obj {
            return Err(VizError::invalid(
                format!("{field}[{i}]"),
                format!("{} values", p.len()),
                format!("{n_obj} values, one per objective name"),
            ));
        }
        for (k, v) in p.iter().enumerate() {
            check_finite(&format!("{field}[{i}][{k}]"), *v)?;
        }
    }
    Ok(())
}

impl Scene<'_> {
    /// Checks every coordinate is finite and the wind grid has `rows × cols` vectors.
    pub fn validate(&self) -> Result<(), VizError> {
        for (i, t) in self.threats.iter().enumerate() {
            check_finite(&format!("scene.threats[{i}].center_x_m"), t.center_x_m)?;
            check_finite(&format!("scene.threats[{i}].center_y_m"), t.center_y_m)?;
            check_finite(&format!("scene.threats[{i}].height_m"), t.height_m)?;
            if !(t.margin_m.is_finite() && t.margin_m >= 0.0) {
                return Err(VizError::invalid(
                    format!("scene.threats[{i}].margin_m"),
                    t.margin_m,
                    "a finite margin >= 0",
                ));
            }
            if !(t.radius_m.is_finite() && t.radius_m > 0.0) {
                return Err(VizError::invalid(
                    format!("scene.threats[{i}].radius_m"),
                    t.radius_m,
                    "a finite radius > 0",
                ));
            }
        }
        for (i, p) in self.paths.iter().enumerate() {
            check_points(&format!("scene.paths[{i}].points"), &p.points)?;
            let b = p.band_agl;
            if !(b.min_m.is_finite()
                && b.max_m.is_finite()
                && b.min_m <= b.max_m
                && b.clearance_m.is_finite()
                && b.clearance_m >= 0.0)
            {
                return Err(VizError::invalid(
                    format!("scene.paths[{i}].band_agl"),
                    format!("[{}, {}]", b.min_m, b.max_m),
                    "finite min_m <= max_m and a finite clearance_m >= 0",
                ));
            }
        }
        if let Some(w) = &self.wind {
            w.validate()?;
        }
        Ok(())
    }
}

impl WindGrid {
    /// Checks the grid shape and that every component is finite.
    pub fn validate(&self) -> Result<(), VizError> {
        if self.rows == 0 || self.cols == 0 || self.vectors.len() != self.rows * self.cols {
            return Err(VizError::invalid(
                "scene.wind.vectors",
                format!(
                    "{} vectors for {} x {} regions",
                    self.vectors.len(),
                    self.rows,
                    self.cols
                ),
                "rows*cols vectors with rows, cols >= 1",
            ));
        }
        for (i, v) in self.vectors.iter().enumerate() {
            check_finite(&format!("scene.wind.vectors[{i}].east_mps"), v.east_mps)?;
            check_finite(&format!("scene.wind.vectors[{i}].north_mps"), v.north_mps)?;
        }
        Ok(())
    }
}

impl ParetoFront {
    /// Checks the objective count (≥ 2), vector lengths, the feasibility flags and `chosen`.
    pub fn validate(&self) -> Result<(), VizError> {
        let m = self.objective_names.len();
        if m < 2 {
            return Err(VizError::invalid(
                "front.objective_names",
                format!("{m} names"),
                "at least 2 objectives",
            ));
        }
        check_vectors("front.points", &self.points, m)?;
        if self.feasible.len() != self.points.len() {
            return Err(VizError::invalid(
                "front.feasible",
                format!("{} flags", self.feasible.len()),
                format!("{} flags, one per point", self.points.len()),
            ));
        }
        if let Some(c) = self.chosen {
            if c >= self.points.len() {
                return Err(VizError::invalid(
                    "front.chosen",
                    c,
                    format!("an index below {}", self.points.len()),
                ));
            }
        }
        Ok(())
    }
}

impl FrontComparison {
    /// Checks the objective count (≥ 2) and every vector's length.
    pub fn validate(&self) -> Result<(), VizError> {
        let m = self.objective_names.len();
        if m < 2 {
            return Err(VizError::invalid(
                "comparison.objective_names",
                format!("{m} names"),
                "at least 2 objectives",
            ));
        }
        if self.algorithms.is_empty() {
            return Err(VizError::invalid(
                "comparison.algorithms",
                "none",
                "at least one algorithm",
            ));
        }
        for (name, pts) in &self.algorithms {
            check_vectors(&format!("comparison.algorithms[{name}]"), pts, m)?;
        }
        Ok(())
    }
}

impl Convergence {
    /// Checks `x` and `y` have the same, non-zero length and finite values.
    pub fn validate(&self, i: usize) -> Result<(), VizError> {
        if self.x.len() != self.y.len() || self.x.is_empty() {
            return Err(VizError::invalid(
                format!("convergence[{i}] ({})", self.label),
                format!("{} x values, {} y values", self.x.len(), self.y.len()),
                "the same non-zero number of x and y values",
            ));
        }
        for (k, (x, y)) in self.x.iter().zip(&self.y).enumerate() {
            check_finite(&format!("convergence[{i}].x[{k}]"), *x)?;
            check_finite(&format!("convergence[{i}].y[{k}]"), *y)?;
        }
        Ok(())
    }
}

impl PathSet {
    /// Checks paths and objectives pair up, `chosen` is in range, every value finite.
    pub fn validate(&self, i: usize) -> Result<(), VizError> {
        let field = format!("path_sets[{i}] ({})", self.uav_label);
        if self.paths.is_empty() || self.paths.len() != self.objectives.len() {
            return Err(VizError::invalid(
                &field,
                format!(
                    "{} paths, {} objective vectors",
                    self.paths.len(),
                    self.objectives.len()
                ),
                "the same non-zero number of paths and objective vectors",
            ));
        }
        if !self.feasible.is_empty() && self.feasible.len() != self.paths.len() {
            return Err(VizError::invalid(
                format!("{field}.feasible"),
                format!("{} flags", self.feasible.len()),
                format!("none or {} flags", self.paths.len()),
            ));
        }
        if self.chosen >= self.paths.len() {
            return Err(VizError::invalid(
                format!("{field}.chosen"),
                self.chosen,
                format!("an index below {}", self.paths.len()),
            ));
        }
        if !self.members.is_empty() && self.members.len() != self.paths.len() {
            return Err(VizError::invalid(
                format!("{field}.members"),
                format!("{} entries", self.members.len()),
                format!("none or {} entries", self.paths.len()),
            ));
        }
        for (k, m) in self.members.iter().enumerate() {
            let f = format!("{field}.members[{k}]");
            check_finite(&format!("{f}.length_m"), m.length_m)?;
            check_finite(&format!("{f}.min_clearance_m"), m.min_clearance_m)?;
            if let Some(s) = m.min_separation_m {
                check_finite(&format!("{f}.min_separation_m"), s)?;
            }
            let end = m
                .mission_end
                .as_ref()
                .and_then(|e| e.position_wgs84.as_ref());
            for (i, w) in m
                .home_wgs84
                .iter()
                .chain(&m.waypoints_wgs84)
                .chain(end)
                .enumerate()
            {
                let ok = w.iter().all(|v| v.is_finite())
                    && (-90.0..=90.0).contains(&w[0])
                    && (-180.0..=180.0).contains(&w[1]);
                if !ok {
                    return Err(VizError::invalid(
                        format!("{f}.wgs84[{i}]"),
                        format!("{w:?}"),
                        "finite latitude in [-90, 90], longitude in [-180, 180], altitude",
                    ));
                }
            }
        }
        check_finite(&format!("{field}.speed_mps"), self.speed_mps)?;
        let m = self.objectives[0].len();
        check_vectors(&format!("{field}.objectives"), &self.objectives, m)?;
        for (k, p) in self.paths.iter().enumerate() {
            check_points(&format!("{field}.paths[{k}]"), p)?;
        }
        Ok(())
    }
}
