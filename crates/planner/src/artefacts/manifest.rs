//! `run.json` (spec `uav-model.md` §8, `architecture.md` "reproducibility"): version, settings
//! (to rerun), the resolved scenario with every default filled in, the algorithm's parameters,
//! seeds, threads, evaluations, timings and the files written. Serde structs; the file is
//! written through `serde_json::Value`, so its keys are sorted (the layout run.json always had).

use serde::Serialize;
use uav::scenario::{Scenario, TerrainSource};

use crate::{PlanError, PlanOutcome, PlanSettings};

/// A number as JSON: finite values as numbers, `inf`/`NaN` as the strings `"inf"`/`"NaN"`
/// (JSON has no such numbers).
pub(crate) fn json_f64<S: serde::Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
    if v.is_finite() {
        s.serialize_f64(*v)
    } else {
        s.serialize_str(&format!("{v}"))
    }
}

/// The whole of `run.json`.
#[derive(Debug, Clone, Serialize)]
pub struct Manifest<'a> {
    /// The version of the planner that wrote it.
    pub firepath_version: &'static str,
    /// Always `plan`.
    pub command: &'static str,
    /// When it was written, `YYYYMMDDTHHMMSSZ`.
    pub created_utc: String,
    /// The settings.
    pub settings: &'a PlanSettings,
    /// The command line that reruns it.
    pub rerun: String,
    /// The resolved scenario.
    pub scenario: ScenarioManifest<'a>,
    /// The optimizer and its parameters.
    pub algorithm: AlgorithmManifest,
    /// The run seed.
    pub seed: u64,
    /// Evaluation threads the first UAV's run used.
    pub threads: Option<usize>,
    /// True when the exports carry WGS84 positions.
    pub geographic: bool,
    /// Per UAV, in priority order.
    pub uavs: Vec<UavManifest<'a>>,
    /// Every pair's closest approach.
    pub pairs: Vec<PairManifest<'a>>,
    /// Wall times, seconds.
    pub timings_s: TimingsManifest,
    /// Every file of the plan, run.json included.
    pub files: Vec<String>,
}

/// The optimizer of a plan.
#[derive(Debug, Clone, Serialize)]
pub struct AlgorithmManifest {
    /// Its name.
    pub name: String,
    /// Its parameters, as the engine reports them (its parameter struct, serialized).
    pub parameters: serde_json::Value,
}

/// One UAV's run.
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs)]
pub struct UavManifest<'a> {
    pub id: &'a str,
    pub seed: u64,
    pub problem: &'a str,
    pub evaluations: usize,
    pub iterations: usize,
    pub max_iterations: usize,
    pub stopped_by: moo::StopReason,
    pub reproducible: bool,
    pub threads: usize,
    pub optimization_s: f64,
    pub pareto_set_size: usize,
    pub chosen_index: usize,
    pub feasible: bool,
    /// Absent when refinement is off.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub refinement: Option<RefineManifest>,
}

/// What refinement did for one UAV (issue 14 item 4): `(violation, scalar cost)` of the chosen
/// member and of the refined path, the evaluations spent (beyond the run's) and the budget.
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs)]
pub struct RefineManifest {
    #[serde(serialize_with = "json_f64")]
    pub violation_before: f64,
    #[serde(serialize_with = "json_f64")]
    pub violation_after: f64,
    #[serde(serialize_with = "json_f64")]
    pub scalar_cost_before: f64,
    #[serde(serialize_with = "json_f64")]
    pub scalar_cost_after: f64,
    pub evaluations: usize,
    pub budget_evaluations: usize,
    pub share: f64,
}

impl RefineManifest {
    /// The manifest of a report made with `share`.
    pub fn of(r: &crate::fleet::RefineReport, share: f64) -> Self {
        Self {
            violation_before: r.before.0,
            violation_after: r.after.0,
            scalar_cost_before: r.before.1,
            scalar_cost_after: r.after.1,
            evaluations: r.evaluations,
            budget_evaluations: r.budget,
            share,
        }
    }
}

/// One pair's closest approach.
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs)]
pub struct PairManifest<'a> {
    pub first: &'a str,
    pub second: &'a str,
    #[serde(serialize_with = "json_f64")]
    pub min_distance_m: f64,
    #[serde(serialize_with = "json_f64")]
    pub at_t_s: f64,
    pub required_m: f64,
    pub satisfied: bool,
}

/// Wall times, seconds.
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs)]
pub struct TimingsManifest {
    pub load_scenario: f64,
    pub plan_fleet: f64,
    pub optimization_per_uav: Vec<f64>,
    pub optimization_total: f64,
    /// Refinement wall time per UAV (absent when refinement is off).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub refine_per_uav: Vec<f64>,
}

/// The resolved scenario (every default filled in).
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs)]
pub struct ScenarioManifest<'a> {
    pub name: &'a str,
    pub label: &'a str,
    pub origin: String,
    pub cost_model: &'static str,
    pub cost_model_revision: u32,
    pub terrain: TerrainManifest<'a>,
    pub altitude_band_agl_m: [f64; 2],
    pub vehicle: VehicleManifest,
    pub separation_m: f64,
    pub threats: Vec<ThreatManifest<'a>>,
    pub wind: WindManifest,
    pub uavs: Vec<UavSpecManifest<'a>>,
    pub weights: WeightsManifest,
    pub optimizer: OptimizerManifest<'a>,
    pub file: &'a uav::scenario::schema::ScenarioFile,
}

/// Where the terrain came from.
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum TerrainSourceManifest<'a> {
    File(String),
    Synthetic(&'a terrain::synthetic::SyntheticParams),
}

/// The terrain grid.
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs)]
pub struct TerrainManifest<'a> {
    pub source: TerrainSourceManifest<'a>,
    pub rows: usize,
    pub cols: usize,
    pub cell_width_m: f64,
    pub cell_height_m: f64,
    pub georeference: Option<String>,
    /// How model-frame metres map to the DEM's CRS (kind, note, affine error, grid north).
    pub model_frame: Option<serde_json::Value>,
    /// The NoData rule and what it did.
    pub nodata: serde_json::Value,
}

/// The vehicle limits.
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs)]
pub struct VehicleManifest {
    pub diameter_m: f64,
    pub safety_distance_m: f64,
    pub airspeed_mps: f64,
    pub min_clearance_m: f64,
    pub max_turn_rad: f64,
    pub max_climb_rad: f64,
    pub max_wind_deviation_rad: f64,
}

/// One threat in both frames.
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs)]
pub struct ThreatManifest<'a> {
    pub name: &'a str,
    pub x_m: f64,
    pub y_m: f64,
    pub radius_m: f64,
    pub col: f64,
    pub row: f64,
    pub radius_cells: f64,
    pub height_m: Option<f64>,
}

/// The wind grid.
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs)]
pub struct WindManifest {
    pub rows: usize,
    pub cols: usize,
    pub vectors_mps: Vec<[f64; 2]>,
}

/// A start or goal in both frames.
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs)]
pub struct PointManifest {
    pub x_m: f64,
    pub y_m: f64,
    pub agl_m: f64,
    pub col: f64,
    pub row: f64,
}

/// One UAV of the scenario.
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs)]
pub struct UavSpecManifest<'a> {
    pub id: &'a str,
    pub nodes: usize,
    pub airspeed_mps: f64,
    pub start: PointManifest,
    pub goal: PointManifest,
}

/// The objective weights.
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs)]
pub struct WeightsManifest {
    pub b: [f64; 5],
    pub turn_a1: f64,
    pub climb_a2: f64,
}

/// The optimizer section as planned.
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs)]
pub struct OptimizerManifest<'a> {
    pub algorithm: &'a str,
    pub population: usize,
    pub budget: String,
    pub seed: u64,
}

impl<'a> ScenarioManifest<'a> {
    /// The manifest of `scenario`.
    pub fn of(scenario: &'a Scenario) -> Self {
        let dem = &scenario.dem;
        let v = &scenario.vehicle;
        let point = |p: &uav::scenario::ScenarioPoint| PointManifest {
            x_m: p.local.x_m,
            y_m: p.local.y_m,
            agl_m: p.agl_m,
            col: p.raster.col,
            row: p.raster.row,
        };
        Self {
            name: &scenario.name,
            label: &scenario.label,
            origin: format!("{:?}", scenario.origin),
            cost_model: scenario.cost_model.as_str(),
            cost_model_revision: scenario.cost_model.revision(),
            terrain: TerrainManifest {
                source: match &scenario.terrain_source {
                    TerrainSource::File(p) => TerrainSourceManifest::File(p.display().to_string()),
                    TerrainSource::Synthetic(s) => TerrainSourceManifest::Synthetic(s),
                },
                rows: dem.rows(),
                cols: dem.cols(),
                cell_width_m: dem.cell_width_m(),
                cell_height_m: dem.cell_height_m(),
                georeference: dem.georef().map(|g| g.crs.describe()),
                model_frame: dem.model_frame().map(|f| {
                    serde_json::json!({
                        "kind": f.kind, "note": f.describe(), "affine_error_m": f.affine_error_m,
                        "grid_north_deg": f.convergence_deg,
                    })
                }),
                nodata: serde_json::json!({"rule": scenario.nodata.0, "voids": scenario.nodata.1}),
            },
            altitude_band_agl_m: [scenario.band.h_min_m, scenario.band.h_max_m],
            vehicle: VehicleManifest {
                diameter_m: v.diameter_m,
                safety_distance_m: v.safety_distance_m,
                airspeed_mps: v.airspeed_mps,
                min_clearance_m: v.min_clearance_m,
                max_turn_rad: v.max_turn_rad,
                max_climb_rad: v.max_climb_rad,
                max_wind_deviation_rad: v.max_wind_deviation_rad,
            },
            separation_m: scenario.separation_m,
            threats: scenario
                .threats
                .iter()
                .map(|t| ThreatManifest {
                    name: &t.name,
                    x_m: t.centre.x_m,
                    y_m: t.centre.y_m,
                    radius_m: t.radius_m,
                    col: t.centre_raster.col,
                    row: t.centre_raster.row,
                    radius_cells: t.radius_cells,
                    height_m: t.height_m,
                })
                .collect(),
            wind: WindManifest {
                rows: scenario.wind.rows,
                cols: scenario.wind.cols,
                vectors_mps: scenario
                    .wind
                    .vectors
                    .iter()
                    .map(|w| [w.east_mps, w.north_mps])
                    .collect(),
            },
            uavs: scenario
                .uavs
                .iter()
                .map(|u| UavSpecManifest {
                    id: &u.id,
                    nodes: u.n_nodes,
                    airspeed_mps: u.airspeed_mps,
                    start: point(&u.start),
                    goal: point(&u.goal),
                })
                .collect(),
            weights: WeightsManifest {
                b: scenario.weights.b,
                turn_a1: scenario.weights.turn_a1,
                climb_a2: scenario.weights.climb_a2,
            },
            optimizer: OptimizerManifest {
                algorithm: &scenario.optimizer.algorithm,
                population: scenario.optimizer.population,
                budget: format!("{:?}", scenario.optimizer.budget),
                seed: scenario.optimizer.seed,
            },
            file: &scenario.file,
        }
    }
}

impl PlanOutcome {
    /// `run.json` as a value; `files` lists every file of the plan (run.json included).
    pub fn manifest(&self, files: Vec<String>) -> Result<Manifest<'_>, PlanError> {
        let algorithm =
            crate::fleet::algorithm_for(&self.scenario).map_err(|source| PlanError::Algorithm {
                population: self.settings.population,
                algorithm: self.settings.algorithm.clone(),
                source: Box::new(source),
            })?;
        let per_uav: Vec<f64> = self
            .uavs
            .iter()
            .map(|u| u.run.elapsed.as_secs_f64())
            .collect();
        Ok(Manifest {
            firepath_version: env!("CARGO_PKG_VERSION"),
            command: "plan",
            created_utc: super::utc_timestamp(),
            settings: &self.settings,
            rerun: self.settings.command_line(),
            scenario: ScenarioManifest::of(&self.scenario),
            algorithm: AlgorithmManifest {
                name: algorithm.name().to_string(),
                parameters: algorithm.parameters(),
            },
            seed: self.settings.seed,
            threads: self.uavs.first().map(|u| u.run.threads),
            geographic: self.is_geographic(),
            uavs: self
                .uavs
                .iter()
                .map(|u| {
                    let r = &u.run;
                    UavManifest {
                        id: &u.id,
                        seed: u.seed,
                        problem: &r.problem,
                        evaluations: r.evaluations,
                        iterations: r.iterations,
                        max_iterations: r.max_iterations,
                        stopped_by: r.stopped_by,
                        reproducible: r.reproducible,
                        threads: r.threads,
                        optimization_s: r.elapsed.as_secs_f64(),
                        pareto_set_size: r.pareto_set.len(),
                        chosen_index: u.chosen,
                        feasible: u.is_feasible(),
                        refinement: u
                            .refinement
                            .as_ref()
                            .map(|r| RefineManifest::of(r, self.scenario.optimizer.refine_share)),
                    }
                })
                .collect(),
            pairs: self
                .pairs
                .iter()
                .map(|p| PairManifest {
                    first: &p.first,
                    second: &p.second,
                    min_distance_m: p.min_distance,
                    at_t_s: p.at_t_s,
                    required_m: p.required,
                    satisfied: p.is_satisfied(),
                })
                .collect(),
            timings_s: TimingsManifest {
                load_scenario: self.timings.load_scenario.as_secs_f64(),
                plan_fleet: self.timings.plan_fleet.as_secs_f64(),
                optimization_total: per_uav.iter().sum(),
                optimization_per_uav: per_uav,
                refine_per_uav: self
                    .uavs
                    .iter()
                    .filter_map(|u| u.refinement.as_ref().map(|r| r.elapsed.as_secs_f64()))
                    .collect(),
            },
            files,
        })
    }
}
