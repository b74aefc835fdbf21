//! `<uav>/chosen.json`: the chosen member of one UAV's Pareto set in detail (spec
//! `uav-model.md` §7–§8) — objectives, constraint groups, length, clearance, separations and
//! its nodes in the model frame (WGS84 too when the scenario is geographic; raster `col`/`row`
//! and SPSO's own terms in the parity model). Serde structs written through
//! `serde_json::Value` (sorted keys).

use std::collections::BTreeMap;

use serde::Serialize;
use uav::CostModel;

use super::manifest::json_f64;
use crate::georef::{nodes_of, path_length};
use crate::{PlanOutcome, UavOutcome};

/// A number that is `"inf"` when not finite (SPSO's infinite terms).
fn inf_or_f64<S: serde::Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
    if v.is_finite() {
        s.serialize_f64(*v)
    } else {
        s.serialize_str("inf")
    }
}

/// A number as JSON: finite values as numbers, `inf`/`NaN` as strings.
#[derive(Debug, Clone, Copy, Serialize)]
#[serde(transparent)]
pub struct Num(#[serde(serialize_with = "json_f64")] pub f64);

/// The whole of `chosen.json`.
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs)]
pub struct Chosen<'a> {
    pub uav: &'a str,
    pub algorithm: &'a str,
    pub seed: u64,
    pub select: &'a str,
    pub cost_model: &'static str,
    pub cost_model_revision: u32,
    pub pareto_set_size: usize,
    pub chosen_index: usize,
    pub feasible: bool,
    pub decision_vector: &'a [f64],
    pub objectives: BTreeMap<&'static str, Num>,
    pub scalar_cost: Num,
    pub violation: Num,
    pub constraints: Vec<ConstraintManifest<'a>>,
    pub length_m: Num,
    pub last_segment_length_m: Num,
    pub min_clearance_m: Num,
    pub separations: Vec<SeparationManifest<'a>>,
    pub frame: &'static str,
    pub nodes: Vec<NodeManifest>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub warning: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub spso: Option<SpsoManifest>,
    /// Absent when refinement is off; `decision_vector` and everything above are the
    /// refined path's.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub refinement: Option<super::manifest::RefineManifest>,
}

/// One constraint group.
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs)]
pub struct ConstraintManifest<'a> {
    pub group: &'a str,
    pub raw: Num,
    pub amount: Num,
}

/// The closest approach to one earlier UAV.
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs)]
pub struct SeparationManifest<'a> {
    pub uav: &'a str,
    pub min_distance_m: Num,
    pub at_t_s: Num,
}

/// One node.
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs)]
pub struct NodeManifest {
    pub x_m: f64,
    pub y_m: f64,
    pub agl_m: f64,
    pub ground_m: f64,
    pub z_amsl_m: f64,
    pub t_s: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub col: Option<Num>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub row: Option<Num>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lat_deg: Option<Num>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lon_deg: Option<Num>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub alt_amsl_m: Option<Num>,
}

/// SPSO's own terms (parity model).
#[derive(Debug, Clone, Serialize)]
#[allow(missing_docs, non_snake_case)]
pub struct SpsoManifest {
    #[serde(serialize_with = "inf_or_f64")]
    pub cost: f64,
    pub J1: Num,
    #[serde(serialize_with = "inf_or_f64")]
    pub J2: f64,
    pub J3: Num,
    pub J4: Num,
}

impl PlanOutcome {
    /// `chosen.json` of one UAV.
    pub fn chosen_manifest<'a>(&'a self, u: &'a UavOutcome) -> Chosen<'a> {
        let scenario = &self.scenario;
        let geographic = self.is_geographic();
        let e = u.chosen_evaluation();
        let parity = e.cost_model == CostModel::SpsoParity;
        // The flown nodes (coincident ones merged, spec §3a), each with its own position.
        let nodes = e
            .flown
            .iter()
            .zip(nodes_of(scenario, e))
            .map(|(p, g)| {
                let geo = if geographic { g.geo } else { None };
                NodeManifest {
                    x_m: g.local.x_m,
                    y_m: g.local.y_m,
                    agl_m: p.agl_m,
                    ground_m: p.ground_m,
                    z_amsl_m: p.z_abs_m,
                    t_s: p.t_s,
                    col: parity.then_some(Num(p.x)),
                    row: parity.then_some(Num(p.y)),
                    lat_deg: geo.map(|l| Num(l.lat_deg)),
                    lon_deg: geo.map(|l| Num(l.lon_deg)),
                    alt_amsl_m: geo.map(|_| Num(p.z_abs_m)),
                }
            })
            .collect();
        Chosen {
            uav: &u.id,
            algorithm: &self.settings.algorithm,
            seed: u.seed,
            select: &self.settings.select,
            cost_model: e.cost_model.as_str(),
            cost_model_revision: e.cost_model.revision(),
            pareto_set_size: u.run.pareto_set.len(),
            chosen_index: u.chosen,
            feasible: e.is_feasible(),
            decision_vector: u.flown_x(),
            objectives: e
                .objective_names
                .iter()
                .zip(&e.objectives)
                .map(|(n, v)| (*n, Num(*v)))
                .collect(),
            scalar_cost: Num(e.scalar_cost),
            violation: Num(e.violation),
            constraints: e
                .breakdown
                .groups
                .iter()
                .map(|g| ConstraintManifest {
                    group: &g.name,
                    raw: Num(g.raw),
                    amount: Num(g.amount),
                })
                .collect(),
            length_m: Num(path_length(e)),
            last_segment_length_m: Num(e.last_segment_length),
            min_clearance_m: Num(e.min_clearance_m),
            separations: e
                .separations
                .iter()
                .map(|s| SeparationManifest {
                    uav: &s.uav_id,
                    min_distance_m: Num(s.min_distance),
                    at_t_s: Num(s.at_t_s),
                })
                .collect(),
            frame: "model frame: metres east (x_m) and north (y_m) of the DEM's south-west \
                    corner; z_amsl_m = ground_m + agl_m",
            nodes,
            warning: (!e.is_feasible())
                .then_some("no feasible member in the Pareto set: this is the least-violating one"),
            spso: e.spso.map(|t| SpsoManifest {
                cost: t.cost,
                J1: Num(t.j1),
                J2: t.j2,
                J3: Num(t.j3),
                J4: Num(t.j4),
            }),
            refinement: u
                .refinement
                .as_ref()
                .map(|r| super::manifest::RefineManifest::of(r, scenario.optimizer.refine_share)),
        }
    }
}
