//! Model frame ⇄ WGS84 for the outputs (spec `uav-model.md` §1, §8). Paths are written in the
//! model frame (metres east/north of the DEM's south-west corner) whatever the cost model —
//! the parity model's raster positions are converted with `x_m = (col − 0.5)·cell`,
//! `y_m = (rows − row + 0.5)·cell` — and, when the scenario is geographic
//! ([`uav::scenario::Scenario::is_geographic`]), with WGS84 latitude/longitude from
//! `Dem::to_wgs84`.

use terrain::LocalPoint;
use uav::scenario::{RasterPos, Scenario};
use uav::{CostModel, PathEvaluation};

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

/// The flown nodes of an evaluated path in the model frame and WGS84.
pub fn nodes_of(scenario: &Scenario, e: &PathEvaluation) -> Vec<GeoNode> {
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

/// The flown nodes as `[x_m, y_m, z_amsl_m]` (figures).
pub fn points_3d(scenario: &Scenario, e: &PathEvaluation) -> Vec<[f64; 3]> {
    e.flown
        .iter()
        .map(|p| {
            let l = local_of(scenario, e.cost_model, p.x, p.y);
            [l.x_m, l.y_m, p.z_abs_m]
        })
        .collect()
}

/// Total 3-D length of an evaluated path (frame units; metres in the firepath model).
pub fn path_length(e: &PathEvaluation) -> f64 {
    e.segments.iter().map(|s| s.length_m).sum()
}
