//! The files of one `firepath plan` run (issue #7 item 2) and the summary table.
//!
//! ```text
//! <out>/run.json                 manifest: version, settings (to rerun), resolved scenario,
//!                                algorithm parameters, seeds, threads, evaluations, timings
//! <out>/<uav>/front.csv          every Pareto-set member: objectives, scalar cost, violation
//! <out>/<uav>/paths.csv          every member's decoded path (start, free nodes, goal)
//! <out>/<uav>/chosen.json        the chosen member in detail (spso object in the parity model)
//! <out>/<uav>/<uav>.plan         QGroundControl plan (georeferenced terrain only)
//! <out>/<uav>/<uav>.waypoints    QGC WPL 110 (georeferenced terrain only)
//! <out>/<uav>/front.svg          Pareto-front projections (paper Fig. 14)
//! <out>/mission.kml, mission.geojson   the fleet (georeferenced terrain only)
//! <out>/figures/{3d,top,side,convergence}.svg   paper Figs. 11–13 and convergence
//! <out>/report.html              the interactive report
//! ```
//!
//! Positions: paths are written in the model frame (metres east/north of the DEM's south-west
//! corner, spec §1) whatever the cost model — the parity model's raster positions are converted
//! with `x_m = (col − 0.5)·cell`, `y_m = (rows − row + 0.5)·cell` — and, when the DEM is
//! georeferenced, with WGS84 latitude/longitude from `Dem::to_wgs84`. Altitudes above mean sea
//! level are the DEM height plus the height above ground (the DEM's vertical datum is taken as
//! mean sea level). Numbers are written with Rust's shortest round-trip formatting, so equal
//! results give byte-identical files.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Duration;

use anyhow::Context as _;
use serde_json::{json, Value};
use terrain::LocalPoint;
use uav::scenario::{RasterPos, Scenario, TerrainSource};
use uav::{CostModel, PathEvaluation};

use super::progress::{convergence_curve, Curve};
use super::{Figures, PlannedFleet, Settings};

/// A file to write: path relative to the output folder, and its bytes.
pub type OutFile = (PathBuf, Vec<u8>);

/// The output folder, claimed before the optimization (so an unwritable or busy place fails
/// first) through [`outfile::OutputClaim`]: of several runs started with the same `--out`
/// exactly one proceeds; files go into a hidden staging folder and appear together when
/// [`OutputDir::write_all`] commits them. Dropped without committing (an error, a
/// cancellation), it leaves nothing behind.
#[derive(Debug)]
pub struct OutputDir {
    claim: outfile::OutputClaim,
}

impl OutputDir {
    /// Claims `out` (default `firepath-out/<scenario>-<UTC timestamp>`). An existing folder
    /// must be empty.
    pub fn create(out: Option<PathBuf>, scenario_name: &str) -> anyhow::Result<Self> {
        let path = match out {
            Some(p) => p,
            None => default_dir(scenario_name),
        };
        Ok(Self {
            claim: outfile::OutputClaim::new(&path)?,
        })
    }

    /// Writes every file (creating sub-folders; each path must stay inside the folder), each
    /// atomically, then moves them into place. Returns the output folder.
    pub fn write_all(self, files: &[OutFile]) -> anyhow::Result<PathBuf> {
        for (rel, bytes) in files {
            self.claim
                .write(rel, bytes)
                .with_context(|| format!("{}: cannot write", rel.display()))?;
        }
        Ok(self.claim.commit()?)
    }
}

/// `firepath-out/<scenario>-<YYYYMMDDTHHMMSSZ>`, with `-2`, `-3`, … when taken.
fn default_dir(scenario_name: &str) -> PathBuf {
    let stem: String = scenario_name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    let base = PathBuf::from("firepath-out").join(format!("{stem}-{}", utc_timestamp()));
    let mut p = base.clone();
    let mut k = 2;
    while p.exists() {
        p = PathBuf::from(format!("{}-{k}", base.display()));
        k += 1;
    }
    p
}

/// The current UTC time as `YYYYMMDDTHHMMSSZ`.
pub fn utc_timestamp() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    format_utc(secs)
}

/// `secs` since the Unix epoch as `YYYYMMDDTHHMMSSZ` (proleptic Gregorian calendar; Howard
/// Hinnant's `civil_from_days`).
pub fn format_utc(secs: u64) -> String {
    let days = (secs / 86_400) as i64;
    let rem = secs % 86_400;
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}{m:02}{d:02}T{:02}{:02}{:02}Z",
        rem / 3600,
        rem / 60 % 60,
        rem % 60
    )
}

/// A node of a path in the model frame, with its WGS84 position when there is one.
#[derive(Debug, Clone, Copy)]
pub struct GeoNode {
    /// Model frame.
    pub local: LocalPoint,
    /// WGS84, when the terrain is georeferenced.
    pub geo: Option<terrain::LatLon>,
}

/// The model-frame point of a problem-frame position (parity: SPSO's raster frame).
pub fn local_of(scenario: &Scenario, cost_model: CostModel, x: f64, y: f64) -> LocalPoint {
    match cost_model {
        CostModel::Firepath | CostModel::Paper => LocalPoint::new(x, y),
        CostModel::SpsoParity => RasterPos { col: x, row: y }.to_local(&scenario.dem),
    }
}

fn nodes_of(scenario: &Scenario, e: &PathEvaluation) -> Vec<GeoNode> {
    e.flown
        .iter()
        .map(|p| {
            let local = local_of(scenario, e.cost_model, p.x, p.y);
            GeoNode {
                local,
                geo: scenario.dem.to_wgs84(local),
            }
        })
        .collect()
}

/// True when every export can place the scenario on the globe.
pub fn is_geographic(scenario: &Scenario) -> bool {
    scenario
        .dem
        .to_wgs84(LocalPoint::new(
            scenario.dem.extent_m().width_m() / 2.0,
            scenario.dem.extent_m().height_m() / 2.0,
        ))
        .is_some()
}

/// Total 3-D length of an evaluated path (frame units; metres in the firepath model).
pub fn path_length(e: &PathEvaluation) -> f64 {
    e.segments.iter().map(|s| s.length_m).sum()
}

/// Shortest round-trip decimal of `v` (`{}`), `inf`/`nan` spelt as such.
fn num(v: f64) -> String {
    format!("{v}")
}

fn json_num(v: f64) -> Value {
    serde_json::Number::from_f64(v).map_or_else(|| Value::String(num(v)), Value::Number)
}

/// `front.csv`: one row per Pareto-set member.
pub fn front_csv(names: &[&str], members: &[PathEvaluation], chosen: usize) -> String {
    let mut s = String::from("member");
    for n in names {
        s += ",";
        s += n;
    }
    s += ",scalar_cost,violation,feasible,chosen\n";
    for (i, e) in members.iter().enumerate() {
        let _ = write!(s, "{i}");
        for f in &e.objectives {
            let _ = write!(s, ",{}", num(*f));
        }
        let _ = writeln!(
            s,
            ",{},{},{},{}",
            num(e.scalar_cost),
            num(e.violation),
            u8::from(e.is_feasible()),
            u8::from(i == chosen)
        );
    }
    s
}

/// `paths.csv`: every member's flown path (start, free nodes, goal; coincident nodes merged,
/// spec §3a).
pub fn paths_csv(scenario: &Scenario, members: &[PathEvaluation], geographic: bool) -> String {
    let mut s = String::from("member,node,x_m,y_m,agl_m,ground_m,z_amsl_m,t_s");
    if geographic {
        s += ",lat_deg,lon_deg";
    }
    s += "\n";
    for (i, e) in members.iter().enumerate() {
        for (k, (p, g)) in e.flown.iter().zip(nodes_of(scenario, e)).enumerate() {
            let _ = write!(
                s,
                "{i},{k},{},{},{},{},{},{}",
                num(g.local.x_m),
                num(g.local.y_m),
                num(p.agl_m),
                num(p.ground_m),
                num(p.z_abs_m),
                num(p.t_s)
            );
            if geographic {
                let (lat, lon) = g
                    .geo
                    .map_or((f64::NAN, f64::NAN), |l| (l.lat_deg, l.lon_deg));
                let _ = write!(s, ",{},{}", num(lat), num(lon));
            }
            s += "\n";
        }
    }
    s
}

/// `chosen.json` of one UAV.
fn chosen_json(
    scenario: &Scenario,
    fleet: &PlannedFleet,
    k: usize,
    settings: &Settings,
    geographic: bool,
) -> Value {
    let plan = &fleet.plan.uavs[k];
    let e = &fleet.uavs[k].members[plan.chosen_index];
    let parity = e.cost_model == CostModel::SpsoParity;
    let nodes: Vec<Value> = e
        .points
        .iter()
        .zip(nodes_of(scenario, e))
        .map(|(p, g)| {
            let mut o = json!({
                "x_m": g.local.x_m,
                "y_m": g.local.y_m,
                "agl_m": p.agl_m,
                "ground_m": p.ground_m,
                "z_amsl_m": p.z_abs_m,
                "t_s": p.t_s,
            });
            if parity {
                o["col"] = json_num(p.x);
                o["row"] = json_num(p.y);
            }
            if let (true, Some(l)) = (geographic, g.geo) {
                o["lat_deg"] = json_num(l.lat_deg);
                o["lon_deg"] = json_num(l.lon_deg);
                o["alt_amsl_m"] = json_num(p.z_abs_m);
            }
            o
        })
        .collect();
    let objectives: serde_json::Map<String, Value> = e
        .objective_names
        .iter()
        .zip(&e.objectives)
        .map(|(n, v)| (n.to_string(), json_num(*v)))
        .collect();
    let mut o = json!({
        "uav": plan.uav_id,
        "algorithm": settings.algorithm,
        "seed": plan.seed,
        "select": settings.select,
        "cost_model": e.cost_model.as_str(),
        "cost_model_revision": e.cost_model.revision(),
        "pareto_set_size": plan.run.pareto_set.len(),
        "chosen_index": plan.chosen_index,
        "feasible": e.is_feasible(),
        "decision_vector": plan.chosen.x,
        "objectives": objectives,
        "scalar_cost": json_num(e.scalar_cost),
        "violation": json_num(e.violation),
        "constraints": e.breakdown.groups.iter().map(|g| json!({
            "group": g.name, "raw": json_num(g.raw), "amount": json_num(g.amount),
        })).collect::<Vec<_>>(),
        "length_m": json_num(path_length(e)),
        "last_segment_length_m": json_num(e.last_segment_length),
        "min_clearance_m": json_num(e.min_clearance_m),
        "separations": e.separations.iter().map(|s| json!({
            "uav": s.uav_id, "min_distance_m": json_num(s.min_distance), "at_t_s": json_num(s.at_t_s),
        })).collect::<Vec<_>>(),
        "frame": "model frame: metres east (x_m) and north (y_m) of the DEM's south-west corner; \
                  z_amsl_m = ground_m + agl_m",
        "nodes": nodes,
    });
    if !e.is_feasible() {
        o["warning"] =
            json!("no feasible member in the Pareto set: this is the least-violating one");
    }
    if let Some(t) = e.spso {
        let inf = |v: f64| {
            if v.is_finite() {
                json_num(v)
            } else {
                json!("inf")
            }
        };
        o["spso"] = json!({
            "cost": inf(t.cost), "J1": json_num(t.j1), "J2": inf(t.j2),
            "J3": json_num(t.j3), "J4": json_num(t.j4),
        });
    }
    o
}

/// The resolved scenario for run.json (every default filled in).
fn scenario_json(scenario: &Scenario) -> Value {
    let dem = &scenario.dem;
    let v = &scenario.vehicle;
    json!({
        "name": scenario.name,
        "label": scenario.label,
        "origin": format!("{:?}", scenario.origin),
        "cost_model": scenario.cost_model.as_str(),
        "cost_model_revision": scenario.cost_model.revision(),
        "terrain": {
            "source": match &scenario.terrain_source {
                TerrainSource::File(p) => json!({"file": p.display().to_string()}),
                TerrainSource::Synthetic(s) => json!({"synthetic": s}),
            },
            "rows": dem.rows(), "cols": dem.cols(),
            "cell_width_m": dem.cell_width_m(), "cell_height_m": dem.cell_height_m(),
            "georeference": dem.georef().map(|g| g.crs.describe()),
            "model_frame": dem.model_frame().map(|f| json!({
                "kind": f.kind, "note": f.describe(), "affine_error_m": f.affine_error_m,
                "grid_north_deg": f.convergence_deg,
            })),
            "nodata": json!({"rule": scenario.nodata.0, "voids": scenario.nodata.1}),
        },
        "altitude_band_agl_m": [scenario.band.h_min_m, scenario.band.h_max_m],
        "vehicle": {
            "diameter_m": v.diameter_m, "safety_distance_m": v.safety_distance_m,
            "airspeed_mps": v.airspeed_mps, "min_clearance_m": v.min_clearance_m,
            "max_turn_rad": v.max_turn_rad, "max_climb_rad": v.max_climb_rad,
            "max_wind_deviation_rad": v.max_wind_deviation_rad,
        },
        "separation_m": scenario.separation_m,
        "threats": scenario.threats.iter().map(|t| json!({
            "name": t.name, "x_m": t.centre.x_m, "y_m": t.centre.y_m, "radius_m": t.radius_m,
            "col": t.centre_raster.col, "row": t.centre_raster.row, "radius_cells": t.radius_cells,
            "height_m": t.height_m,
        })).collect::<Vec<_>>(),
        "wind": {
            "rows": scenario.wind.rows, "cols": scenario.wind.cols,
            "vectors_mps": scenario.wind.vectors.iter().map(|w| [w.east_mps, w.north_mps]).collect::<Vec<_>>(),
        },
        "uavs": scenario.uavs.iter().map(|u| json!({
            "id": u.id, "nodes": u.n_nodes, "airspeed_mps": u.airspeed_mps,
            "start": {"x_m": u.start.local.x_m, "y_m": u.start.local.y_m, "agl_m": u.start.agl_m,
                      "col": u.start.raster.col, "row": u.start.raster.row},
            "goal": {"x_m": u.goal.local.x_m, "y_m": u.goal.local.y_m, "agl_m": u.goal.agl_m,
                     "col": u.goal.raster.col, "row": u.goal.raster.row},
        })).collect::<Vec<_>>(),
        "weights": {"b": scenario.weights.b, "turn_a1": scenario.weights.turn_a1,
                    "climb_a2": scenario.weights.climb_a2},
        "optimizer": {
            "algorithm": scenario.optimizer.algorithm,
            "population": scenario.optimizer.population,
            "budget": format!("{:?}", scenario.optimizer.budget),
            "seed": scenario.optimizer.seed,
        },
        "file": scenario.file,
    })
}

fn run_json(
    scenario: &Scenario,
    settings: &Settings,
    fleet: &PlannedFleet,
    geographic: bool,
    load_time: Duration,
    files: &[String],
) -> anyhow::Result<Value> {
    let algorithm = uav::fleet::algorithm_for(scenario)?;
    let parameters: serde_json::Map<String, Value> = algorithm
        .parameters()
        .into_iter()
        .map(|(k, v)| (k, Value::String(v)))
        .collect();
    let uavs: Vec<Value> = fleet
        .plan
        .uavs
        .iter()
        .map(|p| {
            let r = &p.run;
            json!({
                "id": p.uav_id,
                "seed": p.seed,
                "problem": r.problem,
                "evaluations": r.evaluations,
                "iterations": r.iterations,
                "max_iterations": r.max_iterations,
                "stopped_by": r.stopped_by,
                "reproducible": r.reproducible,
                "threads": r.threads,
                "optimization_s": r.elapsed.as_secs_f64(),
                "pareto_set_size": r.pareto_set.len(),
                "chosen_index": p.chosen_index,
                "feasible": p.is_feasible(),
            })
        })
        .collect();
    let pairs: Vec<Value> = fleet
        .plan
        .pairs
        .iter()
        .map(|p| {
            json!({
                "first": p.first, "second": p.second, "min_distance_m": json_num(p.min_distance),
                "at_t_s": json_num(p.at_t_s), "required_m": p.required,
                "satisfied": p.is_satisfied(),
            })
        })
        .collect();
    Ok(json!({
        "firepath_version": env!("CARGO_PKG_VERSION"),
        "command": "plan",
        "created_utc": utc_timestamp(),
        "settings": settings,
        "rerun": settings.command_line(),
        "scenario": scenario_json(scenario),
        "algorithm": {"name": algorithm.name(), "parameters": parameters},
        "seed": settings.seed,
        "threads": fleet.plan.uavs.first().map(|p| p.run.threads),
        "geographic": geographic,
        "uavs": uavs,
        "pairs": pairs,
        "timings_s": {
            "load_scenario": load_time.as_secs_f64(),
            "plan_fleet": fleet.plan_time.as_secs_f64(),
            "optimization_per_uav": fleet.plan.uavs.iter().map(|p| p.run.elapsed.as_secs_f64()).collect::<Vec<_>>(),
            "optimization_total": fleet.plan.uavs.iter().map(|p| p.run.elapsed.as_secs_f64()).sum::<f64>(),
        },
        "files": files,
    }))
}

/// The mission of one UAV in WGS84 (georeferenced scenarios only).
fn flight_plan(
    scenario: &Scenario,
    id: &str,
    e: &PathEvaluation,
    airspeed_mps: f64,
) -> Option<mission::FlightPlan> {
    let nodes = nodes_of(scenario, e);
    let wp = |g: &GeoNode, alt: f64| {
        g.geo.map(|l| mission::Waypoint {
            position: mission::GeoPoint::new(l.lat_deg, l.lon_deg),
            altitude_amsl_m: alt,
        })
    };
    let home = wp(&nodes[0], e.flown[0].ground_m)?;
    let path = nodes
        .iter()
        .zip(&e.flown)
        .map(|(g, p)| wp(g, p.z_abs_m))
        .collect::<Option<Vec<_>>>()?;
    let no_fly = scenario
        .threats
        .iter()
        .map(|t| {
            let l = scenario.dem.to_wgs84(t.centre)?;
            Some(mission::NoFlyCircle {
                name: t.name.clone(),
                center: mission::GeoPoint::new(l.lat_deg, l.lon_deg),
                radius_m: t.radius_m,
                top_amsl_m: threat_top_m(scenario, t),
            })
        })
        .collect::<Option<Vec<_>>>()?;
    Some(mission::FlightPlan {
        name: id.to_string(),
        home,
        path,
        no_fly,
        speed_mps: airspeed_mps,
    })
}

/// Drawn top of a threat column: ground under its centre + its `height_m` (default: the top
/// of the altitude band).
fn threat_top_m(scenario: &Scenario, t: &uav::scenario::ScenarioThreat) -> f64 {
    let dem = &scenario.dem;
    let ground = dem
        .sample_bilinear(t.centre)
        .unwrap_or_else(|_| dem.stats().max_m);
    ground + t.height_m.unwrap_or(scenario.band.h_max_m)
}

fn scene<'a>(scenario: &'a Scenario, fleet: &PlannedFleet) -> viz::Scene<'a> {
    let band = viz::AglBand {
        min_m: scenario.band.h_min_m,
        max_m: scenario.band.h_max_m,
    };
    let calm = scenario
        .wind
        .vectors
        .iter()
        .all(|w| w.east_mps == 0.0 && w.north_mps == 0.0);
    viz::Scene {
        title: format!(
            "{} — {} — {} model",
            scenario.name,
            scenario.optimizer.algorithm,
            scenario.cost_model.label()
        ),
        terrain: &scenario.dem,
        threats: scenario
            .threats
            .iter()
            .map(|t| viz::ThreatCylinder {
                center_x_m: t.centre.x_m,
                center_y_m: t.centre.y_m,
                radius_m: t.radius_m,
                height_m: threat_top_m(scenario, t),
            })
            .collect(),
        paths: fleet
            .plan
            .uavs
            .iter()
            .zip(&fleet.uavs)
            .map(|(p, u)| viz::PathLine {
                label: p.uav_id.clone(),
                points: points_3d(scenario, &u.members[p.chosen_index]),
                band_agl: band,
            })
            .collect(),
        wind: (!calm).then(|| viz::WindGrid {
            rows: scenario.wind.rows,
            cols: scenario.wind.cols,
            vectors: scenario
                .wind
                .vectors
                .iter()
                .map(|w| viz::WindVector {
                    east_mps: w.east_mps,
                    north_mps: w.north_mps,
                })
                .collect(),
        }),
    }
}

fn points_3d(scenario: &Scenario, e: &PathEvaluation) -> Vec<[f64; 3]> {
    e.flown
        .iter()
        .map(|p| {
            let l = local_of(scenario, e.cost_model, p.x, p.y);
            [l.x_m, l.y_m, p.z_abs_m]
        })
        .collect()
}

/// The figures and the report.
fn figure_files(
    scenario: &Scenario,
    fleet: &PlannedFleet,
    format: viz::Format,
    curves: &[(String, Curve)],
    summary: &(Vec<String>, Vec<Vec<String>>),
    notes: Vec<String>,
) -> anyhow::Result<Vec<OutFile>> {
    let ext = format.extension();
    let size = viz::PAPER_SIZE;
    let scene = scene(scenario, fleet);
    let mut files = Vec::new();
    let mut fig = |rel: String, f: &viz::Figure<'_, '_>| -> anyhow::Result<()> {
        let bytes = viz::render(f, format, size).with_context(|| format!("figure {rel}"))?;
        files.push((PathBuf::from(rel), bytes));
        Ok(())
    };
    fig(format!("figures/3d.{ext}"), &viz::figure_3d(&scene))?;
    fig(format!("figures/top.{ext}"), &viz::figure_top(&scene))?;
    fig(format!("figures/side.{ext}"), &viz::figure_side(&scene))?;
    let mut path_sets = Vec::new();
    let mut names = Vec::new();
    for (p, u) in fleet.plan.uavs.iter().zip(&fleet.uavs) {
        names = super::objective_labels(&u.problem);
        let front = viz::ParetoFront {
            title: format!(
                "{} — {} — {} model",
                p.uav_id,
                scenario.optimizer.algorithm,
                scenario.cost_model.label()
            ),
            objective_names: names.clone(),
            points: u.members.iter().map(|e| e.objectives.clone()).collect(),
            feasible: u.members.iter().map(PathEvaluation::is_feasible).collect(),
            chosen: Some(p.chosen_index),
        };
        fig(
            format!("{}/front.{ext}", p.uav_id),
            &viz::figure_front(&front),
        )?;
        path_sets.push(viz::PathSet {
            uav_label: p.uav_id.clone(),
            paths: u.members.iter().map(|e| points_3d(scenario, e)).collect(),
            objectives: front.points.clone(),
            feasible: front.feasible.clone(),
            chosen: p.chosen_index,
        });
    }
    let conv: Vec<viz::Convergence> = curves
        .iter()
        .map(|(id, c)| viz::Convergence {
            label: id.clone(),
            x: c.iterations.iter().map(|&i| i as f64).collect(),
            y: c.values.clone(),
            y_label: c.what.to_string(),
        })
        .collect();
    fig(
        format!("figures/convergence.{ext}"),
        &viz::figure_convergence(&conv),
    )?;
    let report = viz::Report {
        scene: &scene,
        path_sets,
        objective_names: names,
        summary_header: summary.0.clone(),
        summary_rows: summary.1.clone(),
        notes,
    };
    let html = viz::render_report(&report).context("report.html")?;
    files.push((PathBuf::from("report.html"), html.into_bytes()));
    Ok(files)
}

/// The summary table: header and one row per UAV.
fn summary_table(fleet: &PlannedFleet) -> (Vec<String>, Vec<Vec<String>>) {
    let Some(first) = fleet.uavs.first() else {
        return (Vec::new(), Vec::new());
    };
    let mut header = vec!["UAV".to_string(), "Pareto".to_string()];
    header.extend(
        first
            .problem
            .objective_names()
            .iter()
            .map(|s| s.to_string()),
    );
    header.extend(["feasible", "length", "min_clear_m", "min_sep", "opt_ms"].map(String::from));
    let rows = fleet
        .plan
        .uavs
        .iter()
        .zip(&fleet.uavs)
        .map(|(p, u)| {
            let e = &u.members[p.chosen_index];
            let mut row = vec![p.uav_id.clone(), p.run.pareto_set.len().to_string()];
            row.extend(e.objectives.iter().map(|f| format!("{f:.2}")));
            let sep = fleet
                .plan
                .pairs
                .iter()
                .filter(|q| q.first == p.uav_id || q.second == p.uav_id)
                .map(|q| q.min_distance)
                .fold(f64::INFINITY, f64::min);
            row.push(if e.is_feasible() { "yes" } else { "NO" }.to_string());
            row.push(format!("{:.1}", path_length(e)));
            row.push(format!("{:.1}", e.min_clearance_m));
            row.push(if sep.is_finite() {
                format!("{sep:.1}")
            } else {
                "-".to_string()
            });
            row.push(format!("{:.1}", p.run.elapsed.as_secs_f64() * 1e3));
            row
        })
        .collect();
    (header, rows)
}

fn notes(
    scenario: &Scenario,
    settings: &Settings,
    fleet: &PlannedFleet,
    geographic: bool,
) -> Vec<String> {
    let mut n = vec![format!("rerun: {}", settings.command_line())];
    let (rule, voids) = &scenario.nodata;
    if voids.void_cells > 0 {
        n.push(format!(
            "terrain NoData (rule {rule}): {}",
            voids.describe()
        ));
    }
    if !geographic {
        n.push(format!(
            "scenario \"{}\" has no geographic reference (e.g. cell_size_m = 1 or \
             geographic = false): local-metre CSV/JSON only, no mission files",
            scenario.name
        ));
    }
    for p in &fleet.plan.uavs {
        if !p.is_feasible() {
            let files = if !geographic {
                ""
            } else if settings.allow_infeasible {
                "; its flight-plan files were written anyway (--allow-infeasible)"
            } else {
                "; no flight-plan files (.plan, .waypoints) were written for it (pass \
                 --allow-infeasible to write them)"
            };
            n.push(format!(
                "{}: no feasible path in the Pareto set; the least-violating one is reported \
                 (violation {}){files}",
                p.uav_id, p.evaluation.violation
            ));
        }
    }
    for q in &fleet.plan.pairs {
        if !q.is_satisfied() {
            n.push(format!(
                "{} / {}: closest approach {:.1} below the required {:.1}",
                q.first, q.second, q.min_distance, q.required
            ));
        }
    }
    n
}

/// Every file of a plan, in memory.
pub fn plan_files(
    scenario: &Scenario,
    settings: &Settings,
    fleet: &PlannedFleet,
    figures: Figures,
    load_time: Duration,
) -> anyhow::Result<Vec<OutFile>> {
    let geographic = is_geographic(scenario);
    let mut files: Vec<OutFile> = Vec::new();
    let mut plans = Vec::new();
    for (k, (p, u)) in fleet.plan.uavs.iter().zip(&fleet.uavs).enumerate() {
        let dir = PathBuf::from(&p.uav_id);
        let names = u.problem.objective_names();
        files.push((
            dir.join("front.csv"),
            front_csv(names, &u.members, p.chosen_index).into_bytes(),
        ));
        files.push((
            dir.join("paths.csv"),
            paths_csv(scenario, &u.members, geographic).into_bytes(),
        ));
        let chosen = chosen_json(scenario, fleet, k, settings, geographic);
        files.push((dir.join("chosen.json"), serde_json::to_vec_pretty(&chosen)?));
        if geographic {
            let airspeed = scenario.uavs[k].airspeed_mps;
            let fp = flight_plan(scenario, &p.uav_id, &u.members[p.chosen_index], airspeed)
                .with_context(|| format!("{}: a path point has no WGS84 position", p.uav_id))?;
            let name = |ext: &str| dir.join(format!("{}.{ext}", p.uav_id));
            // KML/GeoJSON show every path (for review); only flyable ones become flight plans.
            if p.is_feasible() || settings.allow_infeasible {
                files.push((
                    name("plan"),
                    mission::qgc_plan::to_qgc_plan(&fp)?.into_bytes(),
                ));
                files.push((name("waypoints"), mission::wpl::to_wpl(&fp)?.into_bytes()));
            }
            plans.push(fp);
        }
    }
    if geographic {
        files.push((
            PathBuf::from("mission.kml"),
            mission::kml::to_kml(&scenario.name, &plans)?.into_bytes(),
        ));
        files.push((
            PathBuf::from("mission.geojson"),
            mission::geojson::to_geojson(&plans)?.into_bytes(),
        ));
    }
    let curves: Vec<(String, Curve)> = fleet
        .plan
        .uavs
        .iter()
        .zip(&fleet.snapshots)
        .map(|(p, s)| (p.uav_id.clone(), convergence_curve(s)))
        .collect();
    files.push((
        PathBuf::from("convergence.csv"),
        convergence_csv(&curves).into_bytes(),
    ));
    let summary = summary_table(fleet);
    let format = match figures {
        Figures::Svg => Some(viz::Format::Svg),
        Figures::Png => Some(viz::Format::Png),
        Figures::None => None,
    };
    if let Some(format) = format {
        files.extend(figure_files(
            scenario,
            fleet,
            format,
            &curves,
            &summary,
            notes(scenario, settings, fleet, geographic),
        )?);
    }
    let mut names: Vec<String> = files.iter().map(|(p, _)| p.display().to_string()).collect();
    names.push("run.json".to_string());
    let manifest = run_json(scenario, settings, fleet, geographic, load_time, &names)?;
    files.push((
        PathBuf::from("run.json"),
        serde_json::to_vec_pretty(&manifest)?,
    ));
    Ok(files)
}

/// `convergence.csv`: `uav,iteration,value,what`.
fn convergence_csv(curves: &[(String, Curve)]) -> String {
    let mut s = String::from("uav,iteration,value,what\n");
    for (id, c) in curves {
        for (i, v) in c.iterations.iter().zip(&c.values) {
            // `what` holds a comma ("normalised, r = 1.1"): quoted (RFC 4180) so every row
            // has the header's four fields.
            let _ = writeln!(s, "{id},{i},{},\"{}\"", num(*v), c.what);
        }
    }
    s
}

/// Prints the per-UAV table and where the files are.
pub fn print_summary(
    scenario: &Scenario,
    settings: &Settings,
    fleet: &PlannedFleet,
    out: &Path,
    build_time: Duration,
) {
    let geographic = is_geographic(scenario);
    println!(
        "scenario \"{}\" ({} model), {}, N = {}, {}, seed {}, {} thread(s)",
        scenario.name,
        scenario.cost_model.label(),
        settings.algorithm,
        settings.population,
        match (settings.iterations, settings.evaluations) {
            (_, Some(e)) => format!("{e} evaluations per UAV"),
            (Some(t), None) => format!("{t} iterations per UAV"),
            (None, None) => "scenario budget".to_string(),
        },
        settings.seed,
        fleet.plan.uavs.first().map_or(0, |p| p.run.threads),
    );
    let (header, rows) = summary_table(fleet);
    let widths: Vec<usize> = (0..header.len())
        .map(|c| {
            rows.iter()
                .map(|r| r[c].len())
                .chain(std::iter::once(header[c].len()))
                .max()
                .unwrap_or(0)
        })
        .collect();
    let line = |cells: &[String]| {
        cells
            .iter()
            .zip(&widths)
            .map(|(c, w)| format!("{c:>w$}"))
            .collect::<Vec<_>>()
            .join("  ")
    };
    println!("{}", line(&header));
    for r in &rows {
        println!("{}", line(r));
    }
    let total: f64 = fleet
        .plan
        .uavs
        .iter()
        .map(|p| p.run.elapsed.as_secs_f64())
        .sum();
    println!(
        "optimization {:.1} ms in total (opt_ms per UAV; problem building {:.1} ms, outputs \
         {:.1} ms)",
        total * 1e3,
        (fleet.plan_time.as_secs_f64() - total) * 1e3,
        build_time.as_secs_f64() * 1e3
    );
    for n in notes(scenario, settings, fleet, geographic).iter().skip(1) {
        println!("note: {n}");
    }
    println!("wrote {}", out.display());
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn utc_format_matches_known_dates() {
        assert_eq!(format_utc(0), "19700101T000000Z");
        // 2026-12-13 23:15:00 UTC
        assert_eq!(format_utc(1_797_203_700), "20261213T231500Z");
        // 2000-02-29 12:34:56 UTC (leap day)
        assert_eq!(format_utc(951_827_696), "20000229T123456Z");
    }
}
