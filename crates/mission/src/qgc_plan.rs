//! QGroundControl Plan files (`.plan`, JSON), written and read.
//!
//! Layout per the QGC Developer Guide "Plan File Format" as corrected by
//! QGC's own reader (`shared/data/mission-examples/README.md` §2): top-level
//! `fileType`/`version`/`groundStation`/`mission`/`geoFence`/`rallyPoints`
//! (all required by QGC's loader); `SimpleItem`s with exactly 7 params
//! (index 4 = latitude, 5 = longitude, 6 = altitude; `null` = NaN); geofence
//! version 2 with circle entries of version 1.
//!
//! Our missions: NAV_TAKEOFF (22) at the start, then NAV_WAYPOINT (16) for
//! every free node and the goal, all with `MAV_FRAME_GLOBAL` (0) and
//! `AltitudeMode` 2 (absolute, AMSL), then the mission end
//! ([`crate::MissionEnd`]): RETURN_TO_LAUNCH (20) as QGC and PX4 write it
//! (frame 2 `MAV_FRAME_MISSION`, seven zero params, no altitude keys: the
//! RTL items of the PX4 and MAVSDK example plans), or LAND (21) / LOITER_UNLIM
//! (17) at the goal in the same absolute frame as the waypoints (LAND at the
//! ground altitude there, yaw `null` = keep heading), or nothing for `none`
//! (PX4 and ArduCopter hold position when a mission ends). Threats become
//! exclusion circles.

use serde::Deserialize;

use crate::error::MissionError;
use crate::json::Json;
use crate::FlightPlan;

/// `MAV_CMD_NAV_WAYPOINT`.
pub const NAV_WAYPOINT: u16 = 16;
/// `MAV_CMD_NAV_TAKEOFF`.
pub const NAV_TAKEOFF: u16 = 22;
/// `MAV_FRAME_GLOBAL`: altitude above mean sea level.
pub const FRAME_GLOBAL: u8 = 0;
/// `MAV_FRAME_MISSION`: an item without a position (QGC's RTL).
pub const FRAME_MISSION: u8 = 2;
/// QGC `AltitudeMode` "Absolute".
pub const ALT_MODE_ABSOLUTE: u8 = 2;
/// `MAV_AUTOPILOT_GENERIC` (works for PX4 and ArduPilot plans alike).
pub const FIRMWARE_GENERIC: u8 = 0;
/// `MAV_TYPE_QUADROTOR`.
pub const VEHICLE_QUADROTOR: u8 = 2;

/// Writes the QGC `.plan` text of one drone's mission.
///
/// ```
/// # use mission::{FlightPlan, GeoPoint, Waypoint};
/// let w = |lat, lon, alt| Waypoint { position: GeoPoint::new(lat, lon), altitude_amsl_m: alt };
/// let plan = FlightPlan { name: "uav-1".into(), home: w(-10.5, 105.62, 200.0),
///     path: vec![w(-10.5, 105.62, 350.0), w(-10.49, 105.63, 360.0)], no_fly: vec![], speed_mps: 15.0,
///     end: mission::MissionEnd::Rtl, goal_ground_amsl_m: 210.0, return_height_m: 170.0 };
/// let text = mission::qgc_plan::to_qgc_plan(&plan).unwrap();
/// let back = mission::qgc_plan::parse_qgc_plan(&text, "mem").unwrap();
/// assert_eq!(back.mission.items.len(), 3); // take-off, goal, return to launch
/// ```
pub fn to_qgc_plan(plan: &FlightPlan) -> Result<String, MissionError> {
    Ok(write_plan_file(&plan_file_of(plan)?))
}

/// The typed `.plan` document of one drone's mission.
pub fn plan_file_of(plan: &FlightPlan) -> Result<PlanFile, MissionError> {
    plan.validate()?;
    let mut items: Vec<PlanItem> = plan
        .path
        .iter()
        .enumerate()
        .map(|(i, w)| {
            PlanItem::SimpleItem(SimpleItem {
                command: if i == 0 { NAV_TAKEOFF } else { NAV_WAYPOINT },
                frame: FRAME_GLOBAL,
                params: [
                    Some(0.0),
                    Some(0.0),
                    Some(0.0),
                    None,
                    Some(w.position.lat_deg),
                    Some(w.position.lon_deg),
                    Some(w.altitude_amsl_m),
                ],
                auto_continue: true,
                do_jump_id: Some(i as u32 + 1),
                altitude_mode: Some(ALT_MODE_ABSOLUTE),
                altitude: Some(w.altitude_amsl_m),
                amsl_alt_above_terrain: None,
            })
        })
        .collect();
    if let Some(end) = end_item(plan, items.len() as u32 + 1) {
        items.push(PlanItem::SimpleItem(end));
    }
    let circles = plan
        .no_fly
        .iter()
        .map(|c| FenceCircleEntry {
            circle: FenceCircle {
                center: [c.center.lat_deg, c.center.lon_deg],
                radius: c.radius_m,
            },
            inclusion: false,
            version: 1,
        })
        .collect();
    Ok(PlanFile {
        file_type: "Plan".into(),
        version: 1,
        ground_station: "QGroundControl".into(),
        mission: PlanMission {
            version: 2,
            firmware_type: FIRMWARE_GENERIC.into(),
            vehicle_type: Some(VEHICLE_QUADROTOR.into()),
            cruise_speed: Some(plan.speed_mps),
            hover_speed: Some(plan.speed_mps),
            global_plan_altitude_mode: Some(ALT_MODE_ABSOLUTE.into()),
            planned_home_position: [
                plan.home.position.lat_deg,
                plan.home.position.lon_deg,
                plan.home.altitude_amsl_m,
            ],
            items,
        },
        geo_fence: GeoFence {
            version: 2,
            circles,
            polygons: Vec::new(),
        },
        rally_points: RallyPoints {
            version: 2,
            points: Vec::new(),
        },
    })
}

/// The final item of `plan.end` with jump id `seq` ([`crate::mission_end::end_item`]),
/// `None` for `none`.
fn end_item(plan: &FlightPlan, seq: u32) -> Option<SimpleItem> {
    let end = crate::mission_end::end_item(plan)?;
    Some(match end.position {
        Some([lat, lon, alt]) => SimpleItem {
            command: end.command,
            frame: end.plan_frame,
            params: [
                Some(0.0),
                Some(0.0),
                Some(0.0),
                None,
                Some(lat),
                Some(lon),
                Some(alt),
            ],
            auto_continue: true,
            do_jump_id: Some(seq),
            altitude_mode: Some(ALT_MODE_ABSOLUTE),
            altitude: Some(alt),
            amsl_alt_above_terrain: None,
        },
        None => SimpleItem {
            command: end.command,
            frame: end.plan_frame,
            params: [Some(0.0); 7],
            auto_continue: true,
            do_jump_id: Some(seq),
            altitude_mode: None,
            altitude: None,
            amsl_alt_above_terrain: None,
        },
    })
}

fn opt_num(v: Option<f64>) -> Json {
    v.map_or(Json::Null, Json::num)
}

fn opt_int(v: Option<u32>) -> Option<Json> {
    v.map(|x| Json::Int(x.into()))
}

fn nums(v: &[f64]) -> Json {
    Json::Arr(v.iter().map(|&x| Json::num(x)).collect())
}

fn from_value(v: &serde_json::Value) -> Json {
    use serde_json::Value;
    match v {
        Value::Null => Json::Null,
        Value::Bool(b) => Json::Bool(*b),
        Value::Number(n) => n
            .as_i64()
            .map(Json::Int)
            .unwrap_or_else(|| Json::num(n.as_f64().unwrap_or(f64::NAN))),
        Value::String(s) => Json::str(s),
        Value::Array(a) => Json::Arr(a.iter().map(from_value).collect()),
        Value::Object(o) => Json::Obj(o.iter().map(|(k, v)| (k.clone(), from_value(v))).collect()),
    }
}

/// Writes a typed `.plan` document with QGC's own layout (sorted keys,
/// 4-space indent, whole numbers without a decimal point).
pub fn write_plan_file(plan: &PlanFile) -> String {
    let items: Vec<Json> = plan
        .mission
        .items
        .iter()
        .map(|item| match item {
            PlanItem::ComplexItem(v) => from_value(v),
            PlanItem::SimpleItem(it) => {
                let mut o = std::collections::BTreeMap::new();
                // QGC writes the three altitude keys together or not at all.
                if it.altitude_mode.is_some() || it.altitude.is_some() {
                    o.insert(
                        "AMSLAltAboveTerrain".into(),
                        opt_num(it.amsl_alt_above_terrain),
                    );
                    o.insert("Altitude".into(), opt_num(it.altitude));
                    o.insert(
                        "AltitudeMode".into(),
                        it.altitude_mode.map_or(Json::Null, |m| Json::Int(m.into())),
                    );
                }
                o.insert("autoContinue".into(), Json::Bool(it.auto_continue));
                o.insert("command".into(), Json::Int(it.command.into()));
                if let Some(j) = opt_int(it.do_jump_id) {
                    o.insert("doJumpId".into(), j);
                }
                o.insert("frame".into(), Json::Int(it.frame.into()));
                o.insert(
                    "params".into(),
                    Json::Arr(it.params.iter().map(|p| opt_num(*p)).collect()),
                );
                o.insert("type".into(), Json::str("SimpleItem"));
                Json::Obj(o)
            }
        })
        .collect();
    let circles = plan
        .geo_fence
        .circles
        .iter()
        .map(|c| {
            Json::obj([
                (
                    "circle",
                    Json::obj([
                        ("center", nums(&c.circle.center)),
                        ("radius", Json::num(c.circle.radius)),
                    ]),
                ),
                ("inclusion", Json::Bool(c.inclusion)),
                ("version", Json::Int(c.version.into())),
            ])
        })
        .collect();
    let polygons = plan
        .geo_fence
        .polygons
        .iter()
        .map(|p| {
            Json::obj([
                ("inclusion", Json::Bool(p.inclusion)),
                (
                    "polygon",
                    Json::Arr(p.polygon.iter().map(|v| nums(v)).collect()),
                ),
                ("version", Json::Int(p.version.into())),
            ])
        })
        .collect();
    let m = &plan.mission;
    let mut mission = std::collections::BTreeMap::new();
    if let Some(v) = m.cruise_speed {
        mission.insert("cruiseSpeed".to_string(), Json::num(v));
    }
    mission.insert("firmwareType".into(), Json::Int(m.firmware_type.into()));
    if let Some(j) = opt_int(m.global_plan_altitude_mode) {
        mission.insert("globalPlanAltitudeMode".into(), j);
    }
    if let Some(v) = m.hover_speed {
        mission.insert("hoverSpeed".into(), Json::num(v));
    }
    mission.insert("items".into(), Json::Arr(items));
    mission.insert("plannedHomePosition".into(), nums(&m.planned_home_position));
    if let Some(j) = opt_int(m.vehicle_type) {
        mission.insert("vehicleType".into(), j);
    }
    mission.insert("version".into(), Json::Int(m.version.into()));
    let doc = Json::obj([
        ("fileType", Json::str(&plan.file_type)),
        (
            "geoFence",
            Json::obj([
                ("circles", Json::Arr(circles)),
                ("polygons", Json::Arr(polygons)),
                ("version", Json::Int(plan.geo_fence.version.into())),
            ]),
        ),
        ("groundStation", Json::str(&plan.ground_station)),
        ("mission", Json::Obj(mission)),
        (
            "rallyPoints",
            Json::obj([
                (
                    "points",
                    Json::Arr(plan.rally_points.points.iter().map(|p| nums(p)).collect()),
                ),
                ("version", Json::Int(plan.rally_points.version.into())),
            ]),
        ),
        ("version", Json::Int(plan.version.into())),
    ]);
    doc.to_pretty()
}

/// A parsed `.plan` file (the parts QGC's loader requires; unknown keys such
/// as PX4's `UUID` or `MISSION_ITEM_ID` are ignored, as QGC does).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct PlanFile {
    /// Must be `"Plan"`.
    pub file_type: String,
    /// Must be 1.
    pub version: u32,
    /// Creating application.
    pub ground_station: String,
    /// The mission.
    pub mission: PlanMission,
    /// The geofence.
    pub geo_fence: GeoFence,
    /// Rally points.
    pub rally_points: RallyPoints,
}

/// The `mission` object.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct PlanMission {
    /// Mission object version (2).
    pub version: u32,
    /// `MAV_AUTOPILOT`.
    pub firmware_type: u32,
    /// `MAV_TYPE`.
    #[serde(default)]
    pub vehicle_type: Option<u32>,
    /// Default cruise speed, m/s.
    #[serde(default)]
    pub cruise_speed: Option<f64>,
    /// Default hover speed, m/s.
    #[serde(default)]
    pub hover_speed: Option<f64>,
    /// Plan-wide altitude mode.
    #[serde(default)]
    pub global_plan_altitude_mode: Option<u32>,
    /// `[lat, lon, alt AMSL]`.
    pub planned_home_position: [f64; 3],
    /// Mission items.
    pub items: Vec<PlanItem>,
}

/// One entry of `mission.items`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(tag = "type")]
pub enum PlanItem {
    /// One MAVLink mission item.
    SimpleItem(SimpleItem),
    /// A survey, corridor scan… kept as raw JSON.
    ComplexItem(serde_json::Value),
}

/// A `SimpleItem`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct SimpleItem {
    /// `MAV_CMD`.
    pub command: u16,
    /// `MAV_FRAME`.
    pub frame: u8,
    /// param1..param7; `None` = `null` = NaN.
    pub params: [Option<f64>; 7],
    /// Continue automatically.
    pub auto_continue: bool,
    /// DO_JUMP target id.
    #[serde(default)]
    pub do_jump_id: Option<u32>,
    /// QGC altitude mode.
    #[serde(default, rename = "AltitudeMode")]
    pub altitude_mode: Option<u8>,
    /// Altitude as entered.
    #[serde(default, rename = "Altitude")]
    pub altitude: Option<f64>,
    /// QGC's computed AMSL altitude for terrain mode.
    #[serde(default, rename = "AMSLAltAboveTerrain")]
    pub amsl_alt_above_terrain: Option<f64>,
}

/// The `geoFence` object.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct GeoFence {
    /// Must be 2.
    pub version: u32,
    /// Circle fences.
    pub circles: Vec<FenceCircleEntry>,
    /// Polygon fences.
    pub polygons: Vec<FencePolygonEntry>,
}

/// One circle fence entry.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct FenceCircleEntry {
    /// Centre and radius.
    pub circle: FenceCircle,
    /// `true` = stay inside, `false` = stay outside.
    pub inclusion: bool,
    /// Entry version (1).
    pub version: u32,
}

/// Circle geometry.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct FenceCircle {
    /// `[lat, lon]`.
    pub center: [f64; 2],
    /// Radius, metres.
    pub radius: f64,
}

/// One polygon fence entry.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct FencePolygonEntry {
    /// `true` = stay inside.
    pub inclusion: bool,
    /// Vertices `[lat, lon]`, not closed.
    pub polygon: Vec<[f64; 2]>,
    /// Entry version (1).
    pub version: u32,
}

/// The `rallyPoints` object.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct RallyPoints {
    /// Must be 2.
    pub version: u32,
    /// `[lat, lon, alt]` points.
    pub points: Vec<[f64; 3]>,
}

/// Parses a `.plan` file and applies QGC's checks (file type, versions, 7
/// params per item). `source_name` names the input in errors.
pub fn parse_qgc_plan(text: &str, source_name: &str) -> Result<PlanFile, MissionError> {
    let plan: PlanFile = serde_json::from_str(text).map_err(|e| MissionError::Parse {
        source_name: source_name.to_string(),
        line: e.line(),
        message: format!("not a QGroundControl plan: {e}"),
    })?;
    let fail = |message: String| MissionError::Parse {
        source_name: source_name.to_string(),
        line: 0,
        message,
    };
    if plan.file_type != "Plan" {
        return Err(fail(format!(
            "fileType is {:?}; expected \"Plan\"",
            plan.file_type
        )));
    }
    if plan.version != 1 {
        return Err(fail(format!("version is {}; expected 1", plan.version)));
    }
    if plan.geo_fence.version != 2 {
        return Err(fail(format!(
            "geoFence.version is {}; expected 2",
            plan.geo_fence.version
        )));
    }
    Ok(plan)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn written_plan_parses_back() {
        let plan = crate::fixture::plan();
        let text = to_qgc_plan(&plan).unwrap();
        let back = parse_qgc_plan(&text, "fixture").unwrap();
        assert_eq!(back.mission.items.len(), 4);
        let PlanItem::SimpleItem(first) = &back.mission.items[0] else {
            panic!("expected a simple item")
        };
        assert_eq!(first.command, NAV_TAKEOFF);
        assert_eq!(first.frame, FRAME_GLOBAL);
        assert_eq!(first.params[6], Some(360.25));
        assert_eq!(back.geo_fence.circles.len(), 1);
        assert!(!back.geo_fence.circles[0].inclusion);
        assert_eq!(back.mission.planned_home_position, [-10.5, 105.62, 210.25]);
        let PlanItem::SimpleItem(rtl) = &back.mission.items[3] else {
            panic!("expected a simple item")
        };
        assert_eq!((rtl.command, rtl.frame), (20, FRAME_MISSION));
        assert_eq!(rtl.do_jump_id, Some(4));
    }

    #[test]
    fn every_mission_end_writes_its_item() {
        let last = |end| {
            let mut plan = crate::fixture::plan();
            plan.end = end;
            let back = parse_qgc_plan(&to_qgc_plan(&plan).unwrap(), "fixture").unwrap();
            let n = back.mission.items.len();
            match back.mission.items.into_iter().last() {
                Some(PlanItem::SimpleItem(s)) => (n, s),
                other => panic!("{other:?}"),
            }
        };
        let (n, land) = last(crate::MissionEnd::Land);
        assert_eq!(n, 4);
        assert_eq!((land.command, land.frame), (21, FRAME_GLOBAL));
        assert_eq!(
            land.params,
            [
                Some(0.0),
                Some(0.0),
                Some(0.0),
                None,
                Some(-10.49),
                Some(105.63),
                Some(205.0)
            ]
        );
        assert_eq!(land.altitude, Some(205.0));
        let (_, loiter) = last(crate::MissionEnd::Loiter);
        assert_eq!((loiter.command, loiter.params[6]), (17, Some(355.0)));
        let (n, goal) = last(crate::MissionEnd::None);
        assert_eq!((n, goal.command), (3, NAV_WAYPOINT));
    }

    #[test]
    fn bad_plans_are_rejected_with_reason() {
        let err = parse_qgc_plan("{\"fileType\": \"Plan\"}", "x.plan").unwrap_err();
        assert!(err.to_string().starts_with("x.plan"));
        let mut plan = crate::fixture::plan();
        plan.path[1].altitude_amsl_m = f64::NAN;
        let err = to_qgc_plan(&plan).unwrap_err();
        assert!(err.to_string().contains("path[1].altitude_amsl_m"), "{err}");
    }
}
