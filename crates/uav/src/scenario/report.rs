//! Evaluation reports of `firepath evaluate --scenario` (spec `uav-model.md` §2–§5): for each
//! input row of one UAV — a decision vector (interleaved `ρ, ψ, φ`, out-of-bounds values legal,
//! repaired by decoding) or a waypoint path (`x, y, z` of the free nodes in the scenario's input
//! coordinates, z in metres AGL) — the objectives, the violation and its per-group breakdown,
//! the decoded nodes, and in the parity model SPSO's own `cost`, `J1`–`J4` (`"inf"` where SPSO
//! is infinite).

use serde::Serialize;

use super::error::ScenarioError;
use super::{Coordinates, RasterPos, Scenario, UavSpec};
use crate::config::{CostModel, PlanPoint};
use crate::problem::{PathEvaluation, PathProblem};

/// What one input row holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RowKind {
    /// A decision vector `ρ1, ψ1, φ1, ρ2, …` (3n values).
    DecisionVector,
    /// Free nodes `x1, y1, z1, x2, …` (3n values) in the scenario's input coordinates,
    /// z = metres above ground.
    Waypoints,
}

/// A number that SPSO may report as infinite: serialized as the number, or the string `"inf"`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
pub enum SpsoNumber {
    /// A finite value.
    Finite(f64),
    /// `"inf"`.
    Infinite(&'static str),
}

impl From<f64> for SpsoNumber {
    fn from(v: f64) -> Self {
        if v.is_finite() {
            SpsoNumber::Finite(v)
        } else {
            SpsoNumber::Infinite("inf")
        }
    }
}

/// SPSO's own values of one path (parity model only).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpsoReport {
    /// `5·J1 + J2 + 10·J3 + J4`, or `"inf"` on a collision.
    pub cost: SpsoNumber,
    /// Path length.
    #[serde(rename = "J1")]
    pub j1: f64,
    /// Threat cost, `"inf"` on a collision.
    #[serde(rename = "J2")]
    pub j2: SpsoNumber,
    /// Altitude cost.
    #[serde(rename = "J3")]
    pub j3: f64,
    /// Smoothness cost (degrees).
    #[serde(rename = "J4")]
    pub j4: f64,
}

/// One constraint group of the breakdown.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GroupReport {
    /// Group name (`threat`, `clearance`, `turn`, `climb`, `wind`, `separation`).
    pub group: String,
    /// Raw amount (metres or radians; frame units in the parity model).
    pub raw: f64,
    /// Dimensionless amount summed into the violation (raw in the parity model).
    pub amount: f64,
}

/// One point of the decoded path.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NodeReport {
    /// East (metres, model frame) or column (parity raster frame).
    pub x: f64,
    /// North (metres, model frame) or row (parity raster frame).
    pub y: f64,
    /// Height above ground, metres.
    pub agl_m: f64,
    /// Ground height under the point, metres.
    pub ground_m: f64,
    /// Absolute altitude, metres.
    pub z_abs_m: f64,
    /// Arrival time at airspeed from the start, seconds.
    pub t_s: f64,
    /// WGS84 latitude, when the terrain is georeferenced.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lat_deg: Option<f64>,
    /// WGS84 longitude, when the terrain is georeferenced.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lon_deg: Option<f64>,
}

/// The report of one input row.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RowReport {
    /// 1-based index of the input row.
    pub row: usize,
    /// The UAV evaluated.
    pub uav: String,
    /// `firepath`, `paper` or `spso-parity`.
    pub cost_model: &'static str,
    /// The cost model's revision (2 for `firepath`, spec §3a).
    pub cost_model_revision: u32,
    /// Frame of `nodes`: `"model"` (metres, x east, y north) or `"raster"` (SPSO's 1-based
    /// column/row).
    pub frame: &'static str,
    /// Objective names, with units.
    pub objective_names: Vec<&'static str>,
    /// Objective values in that order.
    pub objectives: Vec<f64>,
    /// Scalar cost (spec §7; parity: `5·J1 + J2_fin + 10·J3 + J4`).
    pub scalar_cost: f64,
    /// Total violation L (0 = feasible).
    pub violation: f64,
    /// True when L = 0.
    pub feasible: bool,
    /// Per-group breakdown of the violation.
    pub constraints: Vec<GroupReport>,
    /// Length of the free last segment (node n → goal), frame units.
    pub last_segment_length: f64,
    /// Lowest height above ground along the path, metres.
    pub min_clearance_m: f64,
    /// Start, the n free nodes, the goal: every decoded node (n + 2).
    pub nodes: Vec<NodeReport>,
    /// The flown path (spec §3a): `nodes` with consecutive nodes closer than 1 mm merged.
    pub flown_nodes: Vec<NodeReport>,
    /// SPSO's own values (parity only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub spso: Option<SpsoReport>,
}

/// Builds the path problem of one UAV of the scenario (no earlier paths).
pub fn problem_for(scenario: &Scenario, uav: &UavSpec) -> Result<PathProblem, ScenarioError> {
    problem_against(scenario, uav, Vec::new())
}

/// Builds the path problem of one UAV of the scenario, kept `separation_m` away from the
/// given chosen paths of earlier UAVs (spec §6).
pub fn problem_against(
    scenario: &Scenario,
    uav: &UavSpec,
    earlier: Vec<crate::TimedPath>,
) -> Result<PathProblem, ScenarioError> {
    PathProblem::new(scenario.path_config(uav, earlier), scenario.dem.clone()).map_err(|e| {
        ScenarioError::Model {
            file: scenario.label.clone(),
            uav: uav.id.clone(),
            message: e.to_string(),
        }
    })
}

/// Evaluates input rows for one UAV. Waypoint rows are converted from the scenario's input
/// coordinates to the problem frame and encoded; a waypoint outside the map or the altitude
/// band is an error naming the row. Errors count rows from 1 (see [`evaluate_rows_at`] to name
/// the input's own line numbers).
pub fn evaluate_rows(
    scenario: &Scenario,
    uav: &UavSpec,
    rows: &[Vec<f64>],
    kind: RowKind,
    source_name: &str,
) -> Result<Vec<RowReport>, ScenarioError> {
    let lines: Vec<usize> = (1..=rows.len()).collect();
    evaluate_rows_at(scenario, uav, rows, &lines, kind, source_name)
}

/// [`evaluate_rows`] where `lines[i]` is the input line of `rows[i]` (for error messages).
pub fn evaluate_rows_at(
    scenario: &Scenario,
    uav: &UavSpec,
    rows: &[Vec<f64>],
    lines: &[usize],
    kind: RowKind,
    source_name: &str,
) -> Result<Vec<RowReport>, ScenarioError> {
    evaluate_rows_against(scenario, uav, Vec::new(), rows, lines, kind, source_name)
}

/// [`evaluate_rows_at`] with the chosen paths of earlier UAVs, so the `separation` constraint
/// is evaluated (spec §6); with no earlier paths it is not.
pub fn evaluate_rows_against(
    scenario: &Scenario,
    uav: &UavSpec,
    earlier: Vec<crate::TimedPath>,
    rows: &[Vec<f64>],
    lines: &[usize],
    kind: RowKind,
    source_name: &str,
) -> Result<Vec<RowReport>, ScenarioError> {
    let evaluator = RowEvaluator::new(scenario, uav, earlier, kind, source_name)?;
    rows.iter()
        .enumerate()
        .map(|(i, row)| evaluator.report(i + 1, lines.get(i).copied().unwrap_or(i + 1), row))
        .collect()
}

/// Evaluates one input row at a time for one UAV (the problem is built once), so a caller can
/// stream rows of any number through it with one row in memory (issue #15).
pub struct RowEvaluator<'a> {
    scenario: &'a Scenario,
    uav: &'a UavSpec,
    problem: PathProblem,
    kind: RowKind,
    source_name: String,
}

impl std::fmt::Debug for RowEvaluator<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RowEvaluator")
            .field("uav", &self.uav.id)
            .field("kind", &self.kind)
            .field("source_name", &self.source_name)
            .finish_non_exhaustive()
    }
}

impl<'a> RowEvaluator<'a> {
    /// The evaluator of `uav`'s rows of `kind`, kept away from the `earlier` chosen paths
    /// (spec §6); `source_name` names the input in errors.
    pub fn new(
        scenario: &'a Scenario,
        uav: &'a UavSpec,
        earlier: Vec<crate::TimedPath>,
        kind: RowKind,
        source_name: &str,
    ) -> Result<Self, ScenarioError> {
        Ok(Self {
            problem: problem_against(scenario, uav, earlier)?,
            scenario,
            uav,
            kind,
            source_name: source_name.to_string(),
        })
    }

    /// The report of the `row`-th row (counted from 1), read from input line `line`.
    pub fn report(
        &self,
        row: usize,
        line: usize,
        values: &[f64],
    ) -> Result<RowReport, ScenarioError> {
        let (scenario, uav, problem) = (self.scenario, self.uav, &self.problem);
        let bad_waypoints = |e: crate::ModelError| ScenarioError::Input {
            source_name: self.source_name.clone(),
            line,
            what: format!("waypoint path: {e}"),
            expected: "free nodes inside the map and the altitude band".to_string(),
        };
        let x = match self.kind {
            RowKind::DecisionVector => values.to_vec(),
            // The metric models evaluate the polyline as given (spec §3a: invariance is a
            // property of the flown polyline); parity keeps SPSO's encode → decode round trip.
            RowKind::Waypoints if scenario.cost_model != CostModel::SpsoParity => {
                let nodes = waypoints_to_problem_frame(scenario, values);
                let band = problem.config().band;
                if let Some((j, p)) = nodes
                    .iter()
                    .enumerate()
                    .find(|(_, p)| !(band.h_min_m..=band.h_max_m).contains(&p.agl_m))
                {
                    return Err(bad_waypoints(crate::ModelError::field(
                        format!("node[{}].agl_m", j + 1),
                        p.agl_m,
                        format!(
                            "inside the altitude band [{}, {}] m AGL",
                            band.h_min_m, band.h_max_m
                        ),
                    )));
                }
                let e = problem.evaluate_polyline(&nodes).map_err(bad_waypoints)?;
                return Ok(row_report(scenario, uav, row, &e));
            }
            RowKind::Waypoints => {
                let nodes = waypoints_to_problem_frame(scenario, values);
                problem.encode(&nodes).map_err(bad_waypoints)?
            }
        };
        if x.len() != problem_n_var(problem) {
            return Err(ScenarioError::Input {
                source_name: self.source_name.clone(),
                line,
                what: format!("{} values", x.len()),
                expected: format!("{} values (3 per free node)", problem_n_var(problem)),
            });
        }
        let e = problem.evaluate_detailed(&x);
        Ok(row_report(scenario, uav, row, &e))
    }
}

fn problem_n_var(p: &PathProblem) -> usize {
    moo::Problem::n_var(p)
}

/// Waypoints `x, y, z_agl` in the scenario's input coordinates → problem-frame points.
fn waypoints_to_problem_frame(scenario: &Scenario, row: &[f64]) -> Vec<PlanPoint> {
    let parity = scenario.cost_model == CostModel::SpsoParity;
    row.chunks_exact(3)
        .map(|w| {
            let (x, y, agl) = (w[0], w[1], w[2]);
            match (scenario.coordinates, parity) {
                (Coordinates::Raster, true) | (Coordinates::Metres, false) => {
                    PlanPoint::new(x, y, agl)
                }
                (Coordinates::Raster, false) => {
                    let p = RasterPos { col: x, row: y }.to_local(&scenario.dem);
                    PlanPoint::new(p.x_m, p.y_m, agl)
                }
                (Coordinates::Metres, true) => {
                    let r = RasterPos::from_local(terrain::LocalPoint::new(x, y), &scenario.dem);
                    PlanPoint::new(r.col, r.row, agl)
                }
            }
        })
        .collect()
}

fn row_report(scenario: &Scenario, uav: &UavSpec, row: usize, e: &PathEvaluation) -> RowReport {
    let parity = e.cost_model == CostModel::SpsoParity;
    let node_report = |p: &crate::problem::PathNode| {
        let local = if parity {
            RasterPos { col: p.x, row: p.y }.to_local(&scenario.dem)
        } else {
            terrain::LocalPoint::new(p.x, p.y)
        };
        let geo = scenario.dem.to_wgs84(local);
        NodeReport {
            x: p.x,
            y: p.y,
            agl_m: p.agl_m,
            ground_m: p.ground_m,
            z_abs_m: p.z_abs_m,
            t_s: p.t_s,
            lat_deg: geo.map(|g| g.lat_deg),
            lon_deg: geo.map(|g| g.lon_deg),
        }
    };
    let nodes = e.points.iter().map(node_report).collect();
    let flown_nodes = e.flown.iter().map(node_report).collect();
    RowReport {
        row,
        uav: uav.id.clone(),
        cost_model: e.cost_model.as_str(),
        cost_model_revision: e.cost_model.revision(),
        frame: if parity { "raster" } else { "model" },
        objective_names: e.objective_names.clone(),
        objectives: e.objectives.clone(),
        scalar_cost: e.scalar_cost,
        violation: e.violation,
        feasible: e.is_feasible(),
        constraints: e
            .breakdown
            .groups
            .iter()
            .map(|g| GroupReport {
                group: g.name.clone(),
                raw: g.raw,
                amount: g.amount,
            })
            .collect(),
        last_segment_length: e.last_segment_length,
        min_clearance_m: e.min_clearance_m,
        nodes,
        flown_nodes,
        spso: e.spso.map(|t| SpsoReport {
            cost: t.cost.into(),
            j1: t.j1,
            j2: t.j2.into(),
            j3: t.j3,
            j4: t.j4,
        }),
    }
}

/// The reports as a JSON array (one object per input row), pretty-printed: the same text as
/// [`json_array_start`], each [`json_element`] and [`json_array_end`] written in turn.
pub fn to_json(reports: &[RowReport]) -> String {
    if reports.is_empty() {
        return "[]".to_string();
    }
    let mut s = json_array_start().to_string();
    for (i, r) in reports.iter().enumerate() {
        s.push_str(&json_element(r, i == 0));
    }
    s.push_str(json_array_end());
    s
}

/// The opening of a streamed JSON array of reports (a stream with no element is `[]`).
pub fn json_array_start() -> &'static str {
    "["
}

/// One report as an element of the pretty-printed array (`first`: no separating comma).
pub fn json_element(report: &RowReport, first: bool) -> String {
    // Serializing these plain structs of finite numbers and strings cannot fail.
    let text = serde_json::to_string_pretty(report).unwrap_or_else(|e| format!("\"{e}\""));
    format!(
        "{}{}",
        if first { "\n  " } else { ",\n  " },
        text.replace('\n', "\n  ")
    )
}

/// The closing of a streamed JSON array with at least one element.
pub fn json_array_end() -> &'static str {
    "\n]"
}

/// The reports as CSV: one line per row with the objectives, scalar cost, violation, every
/// group's amount and, in the parity model, SPSO's cost and J1–J4 (`inf` where infinite).
/// Nodes are left out (use JSON for them). The same text as [`csv_header`] of the first
/// report followed by every [`csv_line`].
pub fn to_csv(reports: &[RowReport]) -> String {
    let Some(first) = reports.first() else {
        return String::new();
    };
    let mut s = csv_header(first);
    for r in reports {
        s.push_str(&csv_line(r));
    }
    s
}

/// The CSV header line (with its newline) of reports shaped like `first`.
pub fn csv_header(first: &RowReport) -> String {
    let mut header: Vec<String> = vec!["row".into(), "uav".into()];
    header.extend(first.objective_names.iter().map(|n| n.to_string()));
    header.extend(["scalar_cost".into(), "violation".into(), "feasible".into()]);
    header.extend(
        first
            .constraints
            .iter()
            .map(|g| format!("{}_amount", g.group)),
    );
    if first.spso.is_some() {
        header.extend(["spso_cost", "J1", "J2", "J3", "J4"].map(String::from));
    }
    let mut s = header.join(",");
    s.push('\n');
    s
}

/// One report as a CSV line (with its newline), in the columns of [`csv_header`].
pub fn csv_line(r: &RowReport) -> String {
    let num = |v: &SpsoNumber| match v {
        SpsoNumber::Finite(x) => format!("{x}"),
        SpsoNumber::Infinite(t) => (*t).to_string(),
    };
    let mut f: Vec<String> = vec![r.row.to_string(), r.uav.clone()];
    f.extend(r.objectives.iter().map(|v| format!("{v}")));
    f.extend([
        format!("{}", r.scalar_cost),
        format!("{}", r.violation),
        r.feasible.to_string(),
    ]);
    f.extend(r.constraints.iter().map(|g| format!("{}", g.amount)));
    if let Some(t) = &r.spso {
        f.extend([
            num(&t.cost),
            format!("{}", t.j1),
            num(&t.j2),
            format!("{}", t.j3),
            format!("{}", t.j4),
        ]);
    }
    let mut s = f.join(",");
    s.push('\n');
    s
}
