//! The mission adapters (spec `uav-model.md` §8): a UAV's chosen path as a
//! [`mission::FlightPlan`] in WGS84 (geographic scenarios only). Altitudes above mean sea
//! level are the DEM height plus the height above ground (the DEM's vertical datum is taken as
//! mean sea level); threats become no-fly circles whose top is [`threat_top_m`].

use uav::scenario::{Scenario, ScenarioThreat};
use uav::PathEvaluation;

use crate::georef::{nodes_of, GeoNode};

/// The mission of one UAV in WGS84; `None` when a point has no WGS84 position.
pub fn flight_plan(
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
pub fn threat_top_m(scenario: &Scenario, t: &ScenarioThreat) -> f64 {
    let dem = &scenario.dem;
    let ground = dem
        .sample_bilinear(t.centre)
        .unwrap_or_else(|_| dem.stats().max_m);
    ground + t.height_m.unwrap_or(scenario.band.h_max_m)
}
