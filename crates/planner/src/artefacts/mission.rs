//! The mission adapters (spec `uav-model.md` §8): a UAV's chosen path as a
//! [`mission::FlightPlan`] in WGS84 (geographic scenarios only). Altitudes above mean sea
//! level are the DEM height plus the height above ground (the DEM's vertical datum is taken as
//! mean sea level); threats become no-fly circles whose top is [`threat_top_m`].
//!
//! How the mission ends is the scenario's `[mission] end` (or `--mission-end`, default `rtl`;
//! issue #17): LAND lands on the ground under the goal; a return to launch flies straight from
//! the goal home at [`ReturnLeg::height_m`] above the take-off point, high enough for the
//! terrain under that line plus the band's lower edge, and never lower than the path flew
//! ([`return_leg`]; the threats that straight line crosses are reported, not avoided).

use uav::scenario::{Scenario, ScenarioThreat};
use uav::PathEvaluation;

use crate::georef::{nodes_of, GeoNode};
use crate::PlanError;

/// The scenario's mission-file options (`[mission] end`, `[mission] dji_drone`), checked:
/// an unknown name is an error naming the scenario and the field.
pub fn mission_options(
    scenario: &Scenario,
) -> Result<(::mission::MissionEnd, ::mission::DjiDrone), PlanError> {
    let m = &scenario.file.mission;
    let bad = |field: &str, value: &str, names: &[&str]| {
        PlanError::Scenario(uav::scenario::ScenarioError::invalid(
            &scenario.label,
            field,
            format!("\"{}\"", value.chars().take(80).collect::<String>()),
            format!("one of {}", names.join(", ")),
        ))
    };
    let end = match m.end.as_deref() {
        None => ::mission::MissionEnd::default(),
        Some(v) => ::mission::MissionEnd::parse(&v.to_ascii_lowercase())
            .ok_or_else(|| bad("mission.end", v, &::mission::MissionEnd::NAMES))?,
    };
    let drone = match m.dji_drone.as_deref() {
        None => ::mission::DjiDrone::default(),
        Some(v) => ::mission::DjiDrone::parse(v)
            .ok_or_else(|| bad("mission.dji_drone", v, &::mission::DjiDrone::NAMES))?,
    };
    Ok((end, drone))
}

/// True when `plan`'s speed is one DJI waylines accept (WPML: 1–15 m/s), so its `.kmz` can
/// be written.
pub fn dji_kmz_possible(plan: &::mission::FlightPlan) -> bool {
    let (lo, hi) = ::mission::dji_kmz::SPEED_RANGE_MPS;
    (lo..=hi).contains(&plan.speed_mps)
}

/// The straight flight from the goal back to the take-off point (a return to launch).
#[derive(Debug, Clone, PartialEq)]
pub struct ReturnLeg {
    /// Height above the take-off point to fly it at, metres: the highest ground under the
    /// line plus the band's lower edge `h_min_m`, and at least the path's highest point.
    pub height_m: f64,
    /// Threats whose column the straight line crosses (names).
    pub crosses: Vec<String>,
}

/// The return leg of a UAV's chosen path (`e`), sampled every half cell along the straight
/// line from the goal to the start.
pub fn return_leg(scenario: &Scenario, e: &PathEvaluation) -> ReturnLeg {
    let nodes = nodes_of(scenario, e);
    let (Some(first), Some(last)) = (nodes.first(), nodes.last()) else {
        return ReturnLeg {
            height_m: 0.0,
            crosses: Vec::new(),
        };
    };
    let home_ground = e.flown[0].ground_m;
    let (a, b) = (last.local, first.local);
    let (dx, dy) = (a.x_m - b.x_m, a.y_m - b.y_m);
    let length = dx.hypot(dy);
    let step = (scenario
        .dem
        .cell_width_m()
        .min(scenario.dem.cell_height_m())
        / 2.0)
        .max(0.5);
    let n = ((length / step).ceil() as usize).clamp(1, 100_000);
    let mut highest = f64::NEG_INFINITY;
    for k in 0..=n {
        let t = k as f64 / n as f64;
        let p = terrain::LocalPoint::new(b.x_m + t * dx, b.y_m + t * dy);
        if let Ok(g) = scenario.dem.sample_bilinear(p) {
            highest = highest.max(g);
        }
    }
    let path_top = e
        .flown
        .iter()
        .map(|p| p.z_abs_m - home_ground)
        .fold(0.0, f64::max);
    let terrain_top = if highest.is_finite() {
        highest - home_ground + scenario.band.h_min_m
    } else {
        0.0
    };
    let crosses = scenario
        .threats
        .iter()
        .filter(|t| {
            // Distance from the centre to the segment b→a.
            let (px, py) = (t.centre.x_m - b.x_m, t.centre.y_m - b.y_m);
            let u = if length > 0.0 {
                ((px * dx + py * dy) / (length * length)).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (px - u * dx).hypot(py - u * dy) < t.radius_m
        })
        .map(|t| t.name.clone())
        .collect();
    ReturnLeg {
        height_m: path_top.max(terrain_top),
        crosses,
    }
}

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
    let (end, _) = mission_options(scenario).unwrap_or_default();
    Some(mission::FlightPlan {
        name: id.to_string(),
        home,
        path,
        no_fly,
        speed_mps: airspeed_mps,
        end,
        goal_ground_amsl_m: e.flown.last().map_or(0.0, |p| p.ground_m),
        return_height_m: return_leg(scenario, e).height_m,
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
