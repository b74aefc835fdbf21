//! # mission — flight plans as files that ground-control software loads
//!
//! Writers (and, for the two MAVLink formats, readers) of:
//! - QGroundControl `.plan` (JSON; [`qgc_plan`]): waypoints plus the no-fly
//!   zones as exclusion geofence circles;
//! - MAVLink `QGC WPL 110` `.waypoints` ([`wpl`]): Mission Planner, MAVProxy
//!   and QGC read it; it cannot carry a geofence;
//! - KML ([`kml`]): paths and threats as extruded circles for Google Earth;
//! - GeoJSON (RFC 7946, [`geojson`]): lon/lat/alt for GIS tools;
//! - DJI WPML waylines `.kmz` ([`dji_kmz`]): DJI Pilot 2 / FlightHub 2, heights relative to
//!   the take-off point.
//!
//! Every format ends the mission the same way ([`MissionEnd`]: return to launch, land,
//! loiter or nothing).
//!
//! The crate knows nothing of terrain or optimizers: it takes a
//! [`FlightPlan`] in WGS84 with altitudes above mean sea level (AMSL) and
//! writes it. Altitudes are written with `MAV_FRAME_GLOBAL` (0) in `.plan` and
//! `.waypoints`, and `altitudeMode` absolute in KML. Format details follow
//! the real files and notes in `shared/data/mission-examples/README.md`
//! (QGC's `PlanMasterController`/`MissionItem` readers and writers).

pub mod dji_kmz;
pub mod error;
pub mod geo;
pub mod geojson;
mod json;
pub mod kml;
pub mod mission_end;
pub mod qgc_plan;
pub mod wpl;

pub use dji_kmz::DjiDrone;
pub use error::MissionError;
pub use geo::GeoPoint;
pub use mission_end::MissionEnd;

/// A 3-D waypoint: WGS84 position and altitude above mean sea level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Waypoint {
    /// Latitude/longitude, degrees.
    pub position: GeoPoint,
    /// Altitude above mean sea level, metres.
    pub altitude_amsl_m: f64,
}

/// A vertical no-fly cylinder (a threat zone).
#[derive(Debug, Clone, PartialEq)]
pub struct NoFlyCircle {
    /// Display name, e.g. "threat 1".
    pub name: String,
    /// Centre, degrees.
    pub center: GeoPoint,
    /// Radius, metres.
    pub radius_m: f64,
    /// Altitude of the drawn top of the cylinder (AMSL, metres); the zone
    /// itself is unbounded in height.
    pub top_amsl_m: f64,
}

/// One drone's mission: where it is launched and the path it flies.
#[derive(Debug, Clone, PartialEq)]
pub struct FlightPlan {
    /// Vehicle or mission name, e.g. "uav-1".
    pub name: String,
    /// Planned home / launch point on the ground (AMSL altitude of the
    /// ground there).
    pub home: Waypoint,
    /// The path: the first point is the take-off point (home position at
    /// its flight altitude), the last is the goal. At least two points.
    /// Altitudes share one datum with `home` (both from the same DEM), so
    /// differences to `home` are heights above the take-off point.
    pub path: Vec<Waypoint>,
    /// No-fly zones written as exclusion fences (`.plan`) and drawn (KML,
    /// GeoJSON).
    pub no_fly: Vec<NoFlyCircle>,
    /// Planned horizontal speed, m/s (QGC `hoverSpeed`/`cruiseSpeed`).
    pub speed_mps: f64,
    /// What the drone does after the goal.
    pub end: MissionEnd,
    /// Ground altitude under the goal (AMSL, metres, same datum as the path): where
    /// [`MissionEnd::Land`] lands.
    pub goal_ground_amsl_m: f64,
    /// Height above the take-off point at which the drone flies home for
    /// [`MissionEnd::Rtl`] (DJI `wpml:globalRTHHeight`; MAVLink autopilots take it from
    /// their own parameter, `RTL_ALT` / `RTL_RETURN_ALT`). The caller makes it clear the
    /// terrain under the straight line from the goal home.
    pub return_height_m: f64,
}

impl FlightPlan {
    /// Checks that every coordinate is a real WGS84 position, altitudes and
    /// radii are finite, and the path has at least two points.
    pub fn validate(&self) -> Result<(), MissionError> {
        let check_point = |what: String, w: &Waypoint| -> Result<(), MissionError> {
            w.position.validate(&what)?;
            if !w.altitude_amsl_m.is_finite() {
                return Err(MissionError::InvalidValue {
                    field: format!("{what}.altitude_amsl_m"),
                    value: w.altitude_amsl_m.to_string(),
                    expected: "a finite altitude in metres".into(),
                });
            }
            Ok(())
        };
        check_point(format!("{}.home", self.name), &self.home)?;
        if self.path.len() < 2 {
            return Err(MissionError::InvalidValue {
                field: format!("{}.path", self.name),
                value: format!("{} points", self.path.len()),
                expected: "at least a start and a goal".into(),
            });
        }
        for (i, w) in self.path.iter().enumerate() {
            check_point(format!("{}.path[{i}]", self.name), w)?;
        }
        for (i, c) in self.no_fly.iter().enumerate() {
            c.center
                .validate(&format!("{}.no_fly[{i}].center", self.name))?;
            if !(c.radius_m.is_finite() && c.radius_m > 0.0 && c.top_amsl_m.is_finite()) {
                return Err(MissionError::InvalidValue {
                    field: format!("{}.no_fly[{i}]", self.name),
                    value: format!("radius {} m, top {} m", c.radius_m, c.top_amsl_m),
                    expected: "a positive finite radius and a finite top altitude".into(),
                });
            }
        }
        if !(self.return_height_m.is_finite() && self.return_height_m >= 0.0) {
            return Err(MissionError::InvalidValue {
                field: format!("{}.return_height_m", self.name),
                value: self.return_height_m.to_string(),
                expected: "a finite height above the take-off point, at least 0 m".into(),
            });
        }
        if !self.goal_ground_amsl_m.is_finite() {
            return Err(MissionError::InvalidValue {
                field: format!("{}.goal_ground_amsl_m", self.name),
                value: self.goal_ground_amsl_m.to_string(),
                expected: "a finite altitude in metres".into(),
            });
        }
        if !(self.speed_mps.is_finite() && self.speed_mps > 0.0) {
            return Err(MissionError::InvalidValue {
                field: format!("{}.speed_mps", self.name),
                value: self.speed_mps.to_string(),
                expected: "a positive speed".into(),
            });
        }
        Ok(())
    }
}

#[cfg(test)]
pub(crate) mod fixture {
    use super::*;

    /// A small two-node mission near Christmas Island used by unit tests.
    pub fn plan() -> FlightPlan {
        let p = |lat, lon, alt| Waypoint {
            position: GeoPoint::new(lat, lon),
            altitude_amsl_m: alt,
        };
        FlightPlan {
            name: "uav-1".into(),
            home: p(-10.5, 105.62, 210.25),
            path: vec![
                p(-10.5, 105.62, 360.25),
                p(-10.495, 105.625, 371.5),
                p(-10.49, 105.63, 355.0),
            ],
            no_fly: vec![NoFlyCircle {
                name: "threat 1".into(),
                center: GeoPoint::new(-10.4975, 105.6215),
                radius_m: 300.0,
                top_amsl_m: 450.0,
            }],
            speed_mps: 15.0,
            end: MissionEnd::Rtl,
            goal_ground_amsl_m: 205.0,
            return_height_m: 180.0,
        }
    }
}
