//! The figure adapters (paper Figs. 11–14 and the convergence figure; `viz` takes plain
//! data): the scene of a plan, the figures in SVG or PNG and the interactive report.
//!
//! The scene carries what the truthful pictures of issue 17 need: each threat's safety margin
//! `D + S` (spec `uav-model.md` §3, F2), the hard minimum clearance next to the soft band, and
//! per Pareto-set member its length, clearance, separation, constraint verdicts and (on a
//! geographic scenario) its WGS84 mission, which the report turns into a `.plan` download.

use std::path::PathBuf;

use uav::scenario::Scenario;
use uav::{CostModel, PathEvaluation};

use super::mission::{flight_plan, threat_top_m};
use super::Artefact;
use crate::georef::{path_length, points_3d};
use crate::{PlanError, PlanOutcome};

/// Model-frame metres per problem unit: 1, or the cell size in the parity model (whose D, S,
/// clearance and separations are in cells).
fn metres_per_unit(scenario: &Scenario) -> f64 {
    match scenario.cost_model {
        CostModel::SpsoParity => scenario.dem.cell_width_m(),
        CostModel::Firepath | CostModel::Paper => 1.0,
    }
}

/// An objective's display name with its unit in brackets: `F2_threat_m` → `F2 threat (m)`,
/// `F5_wind_deviation_rad` → `F5 wind deviation (rad)`; a name without a known unit suffix
/// only loses its underscores (`J1_length` → `J1 length`).
fn display_name(name: &str) -> String {
    const UNITS: [&str; 6] = ["m", "rad", "deg", "s", "ms", "mps"];
    match name.rsplit_once('_') {
        Some((head, unit)) if UNITS.contains(&unit) => {
            let unit = if unit == "mps" { "m/s" } else { unit };
            format!("{} ({unit})", head.replace('_', " "))
        }
        _ => name.replace('_', " "),
    }
}

/// Members whose margin to a limit is below this fraction of the limit "bind" in the report.
const NEAR_LIMIT: f64 = 0.2;

/// The report's detail of one member: length, clearance, separation, constraint verdicts and
/// its mission in WGS84 (geographic scenarios only).
fn member_info(
    scenario: &Scenario,
    id: &str,
    e: &PathEvaluation,
    airspeed_mps: f64,
) -> viz::MemberInfo {
    let unit = metres_per_unit(scenario);
    let clearance_limit = scenario.vehicle.min_clearance_m;
    let separation_limit = scenario.separation_m;
    let min_sep = e
        .separations
        .iter()
        .map(|s| s.min_distance * unit)
        .fold(None, |acc: Option<f64>, d| {
            Some(acc.map_or(d, |a| a.min(d)))
        });
    let constraints = e
        .breakdown
        .groups
        .iter()
        .map(|g| {
            let violated = g.amount > 0.0;
            let (binding, note) = match g.name.as_str() {
                "clearance" => (
                    violated || e.min_clearance_m < (1.0 + NEAR_LIMIT) * clearance_limit,
                    format!(
                        "min clearance {:.1} m against {:.0} m",
                        e.min_clearance_m, clearance_limit
                    ),
                ),
                "separation" => match min_sep {
                    Some(d) => (
                        violated || d < (1.0 + NEAR_LIMIT) * separation_limit,
                        format!("closest approach {d:.1} m against {separation_limit:.0} m"),
                    ),
                    None => (violated, String::new()),
                },
                "threat" if violated => (
                    true,
                    format!("inside a no-fly column by {:.1} m in all", g.raw * unit),
                ),
                "turn" | "climb" | "wind" if violated => (
                    true,
                    format!("over its limit by {:.1}° in all", g.raw.to_degrees()),
                ),
                _ => (violated, String::new()),
            };
            viz::ConstraintStatus {
                name: g.name.clone(),
                amount: g.amount,
                binding,
                note,
            }
        })
        .collect();
    let plan = if scenario.is_geographic() {
        flight_plan(scenario, id, e, airspeed_mps)
    } else {
        None
    };
    let geo = |w: &::mission::Waypoint| [w.position.lat_deg, w.position.lon_deg, w.altitude_amsl_m];
    viz::MemberInfo {
        length_m: path_length(e) * unit,
        min_clearance_m: e.min_clearance_m,
        min_separation_m: min_sep,
        constraints,
        home_wgs84: plan.as_ref().map(|p| geo(&p.home)),
        mission_end: plan
            .as_ref()
            .and_then(::mission::mission_end::end_item)
            .map(|end| viz::MissionEndItem {
                command: end.command,
                plan_frame: end.plan_frame,
                wpl_frame: end.wpl_frame,
                position_wgs84: end.position,
            }),
        waypoints_wgs84: plan.map_or_else(Vec::new, |p| p.path.iter().map(geo).collect()),
    }
}

impl PlanOutcome {
    /// The 3-D scene of the plan: terrain, threat columns, chosen paths, wind.
    pub fn scene(&self) -> viz::Scene<'_> {
        let scenario = &self.scenario;
        let unit = metres_per_unit(scenario);
        let band = viz::AglBand {
            min_m: scenario.band.h_min_m,
            max_m: scenario.band.h_max_m,
            clearance_m: scenario.vehicle.min_clearance_m,
        };
        let margin_m =
            (scenario.vehicle.diameter_m + scenario.vehicle.safety_distance_m).max(0.0) * unit;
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
                    margin_m,
                })
                .collect(),
            paths: self
                .uavs
                .iter()
                .map(|u| viz::PathLine {
                    label: u.id.clone(),
                    points: points_3d(scenario, u.chosen_evaluation()),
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

    /// The figures and the report.
    pub(crate) fn figure_artefacts(&self, format: viz::Format) -> Result<Vec<Artefact>, PlanError> {
        let scenario = &self.scenario;
        let ext = format.extension();
        let size = viz::PAPER_SIZE;
        let scene = self.scene();
        let mut files = Vec::new();
        let mut fig = |rel: String, f: &viz::Figure<'_, '_>| -> Result<(), PlanError> {
            let bytes = viz::render(f, format, size).map_err(|source| PlanError::Figure {
                name: rel.clone(),
                source,
            })?;
            files.push(Artefact::new(rel, bytes));
            Ok(())
        };
        fig(format!("figures/3d.{ext}"), &viz::figure_3d(&scene))?;
        fig(format!("figures/top.{ext}"), &viz::figure_top(&scene))?;
        fig(format!("figures/side.{ext}"), &viz::figure_side(&scene))?;
        let mut path_sets = Vec::new();
        let mut names = Vec::new();
        for (k, (u, spec)) in self.uavs.iter().zip(&scenario.uavs).enumerate() {
            names = u
                .problem
                .objective_names()
                .iter()
                .map(|n| display_name(n))
                .collect();
            let front = viz::ParetoFront {
                title: format!(
                    "{} — {} — {} model",
                    u.id,
                    scenario.optimizer.algorithm,
                    scenario.cost_model.label()
                ),
                objective_names: names.clone(),
                points: u.members.iter().map(|e| e.objectives.clone()).collect(),
                feasible: u.members.iter().map(PathEvaluation::is_feasible).collect(),
                chosen: Some(u.chosen),
                color_index: k,
            };
            fig(format!("{}/front.{ext}", u.id), &viz::figure_front(&front))?;
            path_sets.push(viz::PathSet {
                uav_label: u.id.clone(),
                paths: u.members.iter().map(|e| points_3d(scenario, e)).collect(),
                objectives: front.points.clone(),
                feasible: front.feasible.clone(),
                chosen: u.chosen,
                members: u
                    .members
                    .iter()
                    .map(|e| member_info(scenario, &u.id, e, spec.airspeed_mps))
                    .collect(),
                speed_mps: spec.airspeed_mps,
            });
        }
        let conv: Vec<viz::Convergence> = self
            .uavs
            .iter()
            .map(|u| viz::Convergence {
                label: u.id.clone(),
                x: u.convergence.iterations.iter().map(|&i| i as f64).collect(),
                y: u.convergence.values.clone(),
                y_label: u.convergence.what.to_string(),
            })
            .collect();
        fig(
            format!("figures/convergence.{ext}"),
            &viz::figure_convergence(&conv),
        )?;
        let summary = self.summary_table();
        let report = viz::Report {
            scene: &scene,
            path_sets,
            objective_names: names,
            // Spaces let the page wrap the header at 800 px (`F1_length_m` → `F1 length (m)`).
            summary_header: summary.header.iter().map(|h| display_name(h)).collect(),
            summary_rows: summary.rows,
            notes: self.notes(),
            geofence_wgs84: scenario
                .threats
                .iter()
                .filter_map(|t| {
                    let l = scenario.dem.to_wgs84(t.centre)?;
                    Some([l.lat_deg, l.lon_deg, t.radius_m])
                })
                .collect(),
        };
        let html = viz::render_report(&report).map_err(|source| PlanError::Figure {
            name: "report.html".into(),
            source,
        })?;
        files.push(Artefact {
            path: PathBuf::from("report.html"),
            bytes: html.into_bytes(),
        });
        Ok(files)
    }
}

#[cfg(test)]
mod tests {
    use super::display_name;

    #[test]
    fn display_names_put_the_unit_in_brackets() {
        assert_eq!(display_name("F2_threat_m"), "F2 threat (m)");
        assert_eq!(
            display_name("F5_wind_deviation_rad"),
            "F5 wind deviation (rad)"
        );
        assert_eq!(display_name("J4_smoothness_deg"), "J4 smoothness (deg)");
        assert_eq!(display_name("J2_threat_fin"), "J2 threat fin");
        assert_eq!(display_name("J1_length"), "J1 length");
        assert_eq!(display_name("speed_mps"), "speed (m/s)");
        assert_eq!(display_name("opt_ms"), "opt (ms)");
        assert_eq!(display_name("UAV"), "UAV");
    }
}
