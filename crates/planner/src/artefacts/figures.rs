//! The figure adapters (paper Figs. 11–14 and the convergence figure; `viz` takes plain
//! data): the scene of a plan, the figures in SVG or PNG and the interactive report.

use std::path::PathBuf;

use uav::PathEvaluation;

use super::mission::threat_top_m;
use super::Artefact;
use crate::georef::points_3d;
use crate::{PlanError, PlanOutcome};

impl PlanOutcome {
    /// The 3-D scene of the plan: terrain, threat columns, chosen paths, wind.
    pub fn scene(&self) -> viz::Scene<'_> {
        let scenario = &self.scenario;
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
        for u in &self.uavs {
            names = u
                .problem
                .objective_names()
                .iter()
                .map(|n| n.to_string())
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
            };
            fig(format!("{}/front.{ext}", u.id), &viz::figure_front(&front))?;
            path_sets.push(viz::PathSet {
                uav_label: u.id.clone(),
                paths: u.members.iter().map(|e| points_3d(scenario, e)).collect(),
                objectives: front.points.clone(),
                feasible: front.feasible.clone(),
                chosen: u.chosen,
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
            summary_header: summary.header,
            summary_rows: summary.rows,
            notes: self.notes(),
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
