//! DJI waylines: the `.kmz` that DJI Pilot 2 and FlightHub 2 import (issue #17, "DJI
//! waylines"), following DJI's Waypoint Markup Language reference (WPML 1.0.2, Cloud API
//! documentation: "template.kml", "waylines.wpml", "common elements").
//!
//! The `.kmz` is a ZIP holding exactly two files:
//!
//! - `wpmz/template.kml`: the *waypoint* template (`wpml:templateType` `waypoint`) that Pilot 2
//!   opens for editing;
//! - `wpmz/waylines.wpml`: the executable wayline the aircraft flies.
//!
//! Both use the KML 2.2 default namespace and `xmlns:wpml="http://www.dji.com/wpmz/1.0.2"`.
//!
//! Heights are **relative to the take-off point** (`heightMode` / `executeHeightMode`
//! `relativeToStartPoint`): each waypoint's height is its altitude minus the home point's
//! altitude, both from the same DEM, so the DEM's vertical datum cancels. Absolute heights
//! (WPML's `WGS84` mode is *ellipsoidal*) are never written: a DEM gives heights above a
//! geoid, and turning them into ellipsoidal heights needs a geoid model we do not have. With
//! relative heights WPML asks for `wpml:ellipsoidHeight` = `wpml:height` in the template.
//!
//! Every leg is flown straight, stopping at each waypoint
//! (`toPointAndStopWithDiscontinuityCurvature`): the path checked by the planner is a
//! polyline, and a curved DJI turn would leave it. The heading follows the wayline. The
//! speed is the plan's (`autoFlightSpeed`, WPML accepts 1–15 m/s); the end of the mission is
//! `wpml:finishAction` ([`crate::MissionEnd::dji_finish_action`]) and the return-home height
//! `wpml:globalRTHHeight` is [`crate::FlightPlan::return_height_m`]. On a lost RC link the
//! aircraft leaves the wayline and returns home (`executeLostAction` / `goBack`).
//!
//! The ZIP is written by the `zip` crate (deflate through `flate2`) with fixed entry times, so
//! the same plan gives the same bytes.

use std::fmt::Write as _;
use std::io::{Read as _, Write as _};

use crate::error::MissionError;
use crate::FlightPlan;

/// The WPML namespace written (`xmlns:wpml`).
pub const WPML_NAMESPACE: &str = "http://www.dji.com/wpmz/1.0.2";
/// The KML 2.2 namespace (default namespace of both files).
pub const KML_NAMESPACE: &str = "http://www.opengis.net/kml/2.2";
/// Path of the template inside the `.kmz`.
pub const TEMPLATE_PATH: &str = "wpmz/template.kml";
/// Path of the executable wayline inside the `.kmz`.
pub const WAYLINES_PATH: &str = "wpmz/waylines.wpml";
/// WPML's speed range (`autoFlightSpeed`, `globalTransitionalSpeed`), m/s.
pub const SPEED_RANGE_MPS: (f64, f64) = (1.0, 15.0);
/// WPML's take-off security height range (remote-controller missions), m.
const TAKEOFF_SECURITY_RANGE_M: (f64, f64) = (1.2, 1500.0);
/// WPML's return-home height range, m.
const RTH_RANGE_M: (f64, f64) = (2.0, 1500.0);
/// WPML's highest waypoint index (65535).
const MAX_WAYPOINTS: usize = 65_536;

/// The aircraft declared in `wpml:droneInfo` (DJI Cloud API product enumeration: type,
/// sub-type). DJI Pilot 2 refuses a wayline made for another aircraft.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DjiDrone {
    /// Matrice 30 (67, 0).
    M30,
    /// Matrice 30T, the thermal variant fire agencies use (67, 1).
    #[default]
    M30T,
    /// Matrice 300 RTK (60, 0).
    M300Rtk,
    /// Matrice 350 RTK (89, 0).
    M350Rtk,
    /// Mavic 3 Enterprise (77, 0).
    M3E,
    /// Mavic 3 Thermal (77, 1).
    M3T,
}

impl DjiDrone {
    /// Every aircraft's name, as a scenario writes it.
    pub const NAMES: [&'static str; 6] = ["m30", "m30t", "m300-rtk", "m350-rtk", "m3e", "m3t"];

    /// The aircraft named `name` (case-insensitive), if any.
    pub fn parse(name: &str) -> Option<Self> {
        let all = [
            Self::M30,
            Self::M30T,
            Self::M300Rtk,
            Self::M350Rtk,
            Self::M3E,
            Self::M3T,
        ];
        let lower = name.trim().to_ascii_lowercase();
        all.into_iter().find(|d| d.name() == lower)
    }

    /// The name as a scenario writes it.
    pub fn name(self) -> &'static str {
        match self {
            Self::M30 => "m30",
            Self::M30T => "m30t",
            Self::M300Rtk => "m300-rtk",
            Self::M350Rtk => "m350-rtk",
            Self::M3E => "m3e",
            Self::M3T => "m3t",
        }
    }

    /// `(wpml:droneEnumValue, wpml:droneSubEnumValue)`.
    pub fn enum_values(self) -> (u32, u32) {
        match self {
            Self::M30 => (67, 0),
            Self::M30T => (67, 1),
            Self::M300Rtk => (60, 0),
            Self::M350Rtk => (89, 0),
            Self::M3E => (77, 0),
            Self::M3T => (77, 1),
        }
    }
}

/// The two XML documents of a `.kmz` (what [`to_dji_kmz`] zips and [`read_dji_kmz`] returns).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DjiWayline {
    /// `wpmz/template.kml`.
    pub template_kml: String,
    /// `wpmz/waylines.wpml`.
    pub waylines_wpml: String,
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Checks what WPML limits beyond [`FlightPlan::validate`]: speed in 1–15 m/s, at most
/// 65 536 waypoints.
fn check(plan: &FlightPlan) -> Result<(), MissionError> {
    plan.validate()?;
    let (lo, hi) = SPEED_RANGE_MPS;
    if !(lo..=hi).contains(&plan.speed_mps) {
        return Err(MissionError::InvalidValue {
            field: format!("{}.speed_mps", plan.name),
            value: format!("{} m/s", plan.speed_mps),
            expected: format!("a DJI wayline speed within {lo}–{hi} m/s (WPML autoFlightSpeed)"),
        });
    }
    if plan.path.len() > MAX_WAYPOINTS {
        return Err(MissionError::InvalidValue {
            field: format!("{}.path", plan.name),
            value: format!("{} points", plan.path.len()),
            expected: format!("at most {MAX_WAYPOINTS} waypoints (WPML wpml:index)"),
        });
    }
    Ok(())
}

/// Height of path point `i` above the take-off point, metres.
fn relative_height_m(plan: &FlightPlan, i: usize) -> f64 {
    plan.path[i].altitude_amsl_m - plan.home.altitude_amsl_m
}

/// `wpml:missionConfig`, shared by both files.
fn mission_config(plan: &FlightPlan, drone: DjiDrone, out: &mut String) {
    let (t, sub) = drone.enum_values();
    let takeoff =
        relative_height_m(plan, 0).clamp(TAKEOFF_SECURITY_RANGE_M.0, TAKEOFF_SECURITY_RANGE_M.1);
    let rth = plan.return_height_m.clamp(RTH_RANGE_M.0, RTH_RANGE_M.1);
    let _ = write!(
        out,
        "  <wpml:missionConfig>\n\
         \x20   <wpml:flyToWaylineMode>safely</wpml:flyToWaylineMode>\n\
         \x20   <wpml:finishAction>{}</wpml:finishAction>\n\
         \x20   <wpml:exitOnRCLost>executeLostAction</wpml:exitOnRCLost>\n\
         \x20   <wpml:executeRCLostAction>goBack</wpml:executeRCLostAction>\n\
         \x20   <wpml:takeOffSecurityHeight>{takeoff:.3}</wpml:takeOffSecurityHeight>\n\
         \x20   <wpml:globalTransitionalSpeed>{speed}</wpml:globalTransitionalSpeed>\n\
         \x20   <wpml:globalRTHHeight>{rth:.3}</wpml:globalRTHHeight>\n\
         \x20   <wpml:droneInfo>\n\
         \x20     <wpml:droneEnumValue>{t}</wpml:droneEnumValue>\n\
         \x20     <wpml:droneSubEnumValue>{sub}</wpml:droneSubEnumValue>\n\
         \x20   </wpml:droneInfo>\n\
         \x20 </wpml:missionConfig>\n",
        plan.end.dji_finish_action(),
        speed = plan.speed_mps,
    );
}

fn header(out: &mut String) {
    let _ = write!(
        out,
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <kml xmlns=\"{KML_NAMESPACE}\" xmlns:wpml=\"{WPML_NAMESPACE}\">\n<Document>\n"
    );
}

fn point(out: &mut String, plan: &FlightPlan, i: usize) {
    let p = plan.path[i].position;
    let _ = write!(
        out,
        "    <Placemark>\n\
         \x20     <Point>\n\
         \x20       <coordinates>{:.8},{:.8}</coordinates>\n\
         \x20     </Point>\n\
         \x20     <wpml:index>{i}</wpml:index>\n",
        p.lon_deg, p.lat_deg
    );
}

/// The waypoint template, `wpmz/template.kml`.
pub fn template_kml(plan: &FlightPlan, drone: DjiDrone) -> Result<String, MissionError> {
    check(plan)?;
    let mut out = String::new();
    header(&mut out);
    let _ = writeln!(out, "  <wpml:author>firepath</wpml:author>");
    mission_config(plan, drone, &mut out);
    let _ = write!(
        out,
        "  <Folder>\n\
         \x20   <wpml:templateType>waypoint</wpml:templateType>\n\
         \x20   <wpml:templateId>0</wpml:templateId>\n\
         \x20   <wpml:waylineCoordinateSysParam>\n\
         \x20     <wpml:coordinateMode>WGS84</wpml:coordinateMode>\n\
         \x20     <wpml:heightMode>relativeToStartPoint</wpml:heightMode>\n\
         \x20   </wpml:waylineCoordinateSysParam>\n\
         \x20   <wpml:autoFlightSpeed>{}</wpml:autoFlightSpeed>\n\
         \x20   <wpml:globalHeight>{:.3}</wpml:globalHeight>\n\
         \x20   <wpml:caliFlightEnable>0</wpml:caliFlightEnable>\n\
         \x20   <wpml:gimbalPitchMode>manual</wpml:gimbalPitchMode>\n\
         \x20   <wpml:globalWaypointHeadingParam>\n\
         \x20     <wpml:waypointHeadingMode>followWayline</wpml:waypointHeadingMode>\n\
         \x20   </wpml:globalWaypointHeadingParam>\n\
         \x20   <wpml:globalWaypointTurnMode>toPointAndStopWithDiscontinuityCurvature</wpml:globalWaypointTurnMode>\n\
         \x20   <wpml:globalUseStraightLine>1</wpml:globalUseStraightLine>\n",
        plan.speed_mps,
        relative_height_m(plan, 0),
    );
    for i in 0..plan.path.len() {
        point(&mut out, plan, i);
        let h = relative_height_m(plan, i);
        let _ = write!(
            out,
            "      <wpml:ellipsoidHeight>{h:.3}</wpml:ellipsoidHeight>\n\
             \x20     <wpml:height>{h:.3}</wpml:height>\n\
             \x20     <wpml:useGlobalHeight>0</wpml:useGlobalHeight>\n\
             \x20     <wpml:useGlobalSpeed>1</wpml:useGlobalSpeed>\n\
             \x20     <wpml:useGlobalHeadingParam>1</wpml:useGlobalHeadingParam>\n\
             \x20     <wpml:useGlobalTurnParam>1</wpml:useGlobalTurnParam>\n\
             \x20     <wpml:useStraightLine>1</wpml:useStraightLine>\n\
             \x20   </Placemark>\n"
        );
    }
    out.push_str("  </Folder>\n</Document>\n</kml>\n");
    Ok(out)
}

/// The executable wayline, `wpmz/waylines.wpml`.
pub fn waylines_wpml(plan: &FlightPlan, drone: DjiDrone) -> Result<String, MissionError> {
    check(plan)?;
    // 3-D length of the legs, and the time to fly them at the plan's speed.
    let distance_m: f64 = plan
        .path
        .windows(2)
        .map(|w| {
            let d = w[0].position.distance_m(&w[1].position);
            d.hypot(w[1].altitude_amsl_m - w[0].altitude_amsl_m)
        })
        .sum();
    let mut out = String::new();
    header(&mut out);
    let _ = writeln!(
        out,
        "  <!-- firepath mission {}: heights relative to the take-off point -->",
        escape(&plan.name).replace("--", "- -")
    );
    mission_config(plan, drone, &mut out);
    let _ = write!(
        out,
        "  <Folder>\n\
         \x20   <wpml:templateId>0</wpml:templateId>\n\
         \x20   <wpml:executeHeightMode>relativeToStartPoint</wpml:executeHeightMode>\n\
         \x20   <wpml:waylineId>0</wpml:waylineId>\n\
         \x20   <wpml:distance>{distance_m:.3}</wpml:distance>\n\
         \x20   <wpml:duration>{:.3}</wpml:duration>\n\
         \x20   <wpml:autoFlightSpeed>{}</wpml:autoFlightSpeed>\n",
        distance_m / plan.speed_mps,
        plan.speed_mps,
    );
    for i in 0..plan.path.len() {
        point(&mut out, plan, i);
        let _ = write!(
            out,
            "      <wpml:executeHeight>{:.3}</wpml:executeHeight>\n\
             \x20     <wpml:waypointSpeed>{}</wpml:waypointSpeed>\n\
             \x20     <wpml:waypointHeadingParam>\n\
             \x20       <wpml:waypointHeadingMode>followWayline</wpml:waypointHeadingMode>\n\
             \x20     </wpml:waypointHeadingParam>\n\
             \x20     <wpml:waypointTurnParam>\n\
             \x20       <wpml:waypointTurnMode>toPointAndStopWithDiscontinuityCurvature</wpml:waypointTurnMode>\n\
             \x20       <wpml:waypointTurnDampingDist>0</wpml:waypointTurnDampingDist>\n\
             \x20     </wpml:waypointTurnParam>\n\
             \x20     <wpml:useStraightLine>1</wpml:useStraightLine>\n\
             \x20   </Placemark>\n",
            relative_height_m(plan, i),
            plan.speed_mps,
        );
    }
    out.push_str("  </Folder>\n</Document>\n</kml>\n");
    Ok(out)
}

fn zip_error(what: &str, e: impl std::fmt::Display) -> MissionError {
    MissionError::Parse {
        source_name: "kmz".into(),
        line: 0,
        message: format!("{what}: {e}"),
    }
}

/// The whole `.kmz` (ZIP bytes) of one drone's mission: `wpmz/template.kml` and
/// `wpmz/waylines.wpml`, deflated, with fixed entry times.
///
/// ```
/// # use mission::{FlightPlan, GeoPoint, Waypoint};
/// let w = |lat, lon, alt| Waypoint { position: GeoPoint::new(lat, lon), altitude_amsl_m: alt };
/// let plan = FlightPlan { name: "uav1".into(), home: w(-10.5, 105.62, 200.0),
///     path: vec![w(-10.5, 105.62, 350.0), w(-10.49, 105.63, 360.0)], no_fly: vec![],
///     speed_mps: 12.0, end: mission::MissionEnd::Rtl, goal_ground_amsl_m: 210.0,
///     return_height_m: 170.0 };
/// let kmz = mission::dji_kmz::to_dji_kmz(&plan, mission::DjiDrone::M30T).unwrap();
/// let back = mission::dji_kmz::read_dji_kmz(&kmz, "uav1.kmz").unwrap();
/// assert!(back.waylines_wpml.contains("<wpml:executeHeight>160.000</wpml:executeHeight>"));
/// ```
pub fn to_dji_kmz(plan: &FlightPlan, drone: DjiDrone) -> Result<Vec<u8>, MissionError> {
    let docs = DjiWayline {
        template_kml: template_kml(plan, drone)?,
        waylines_wpml: waylines_wpml(plan, drone)?,
    };
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    // The zip crate without its `time` feature stamps every entry 1980-01-01 00:00: the same
    // plan gives the same bytes.
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    for (path, text) in [
        (TEMPLATE_PATH, &docs.template_kml),
        (WAYLINES_PATH, &docs.waylines_wpml),
    ] {
        zip.start_file(path, options)
            .map_err(|e| zip_error(path, e))?;
        zip.write_all(text.as_bytes())
            .map_err(|e| zip_error(path, e))?;
    }
    let cursor = zip.finish().map_err(|e| zip_error("finishing", e))?;
    Ok(cursor.into_inner())
}

/// Reads a `.kmz` back: the two WPML documents. Fails (naming `source_name` and the entry)
/// when the ZIP is damaged, an entry is missing or not UTF-8, or there are other entries.
pub fn read_dji_kmz(bytes: &[u8], source_name: &str) -> Result<DjiWayline, MissionError> {
    let err = |message: String| MissionError::Parse {
        source_name: source_name.to_string(),
        line: 0,
        message,
    };
    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(bytes))
        .map_err(|e| err(format!("not a ZIP (.kmz) file: {e}")))?;
    let mut names: Vec<String> = archive.file_names().map(str::to_string).collect();
    names.sort();
    if names != [TEMPLATE_PATH, WAYLINES_PATH] {
        return Err(err(format!(
            "entries {names:?}; expected exactly {TEMPLATE_PATH} and {WAYLINES_PATH}"
        )));
    }
    let mut text = |name: &str| -> Result<String, MissionError> {
        let mut f = archive
            .by_name(name)
            .map_err(|e| err(format!("{name}: {e}")))?;
        let mut s = String::new();
        f.read_to_string(&mut s)
            .map_err(|e| err(format!("{name}: {e}")))?;
        Ok(s)
    };
    Ok(DjiWayline {
        template_kml: text(TEMPLATE_PATH)?,
        waylines_wpml: text(WAYLINES_PATH)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::MissionEnd;

    const WPML: &str = WPML_NAMESPACE;

    fn wpml_text<'a>(node: roxmltree::Node<'a, 'a>, name: &str) -> &'a str {
        node.children()
            .find(|c| c.has_tag_name((WPML, name)))
            .and_then(|c| c.text())
            .unwrap_or_else(|| panic!("no wpml:{name} in {:?}", node.tag_name()))
    }

    fn num(node: roxmltree::Node<'_, '_>, name: &str) -> f64 {
        wpml_text(node, name).trim().parse().unwrap()
    }

    #[test]
    fn kmz_holds_both_documents_with_relative_heights() {
        let plan = crate::fixture::plan();
        let kmz = to_dji_kmz(&plan, DjiDrone::M30T).unwrap();
        assert_eq!(&kmz[..4], b"PK\x03\x04", "a ZIP local file header");
        let back = read_dji_kmz(&kmz, "uav-1.kmz").unwrap();
        for text in [&back.template_kml, &back.waylines_wpml] {
            let doc = roxmltree::Document::parse(text).unwrap();
            let root = doc.root_element();
            assert!(root.has_tag_name((KML_NAMESPACE, "kml")));
            assert_eq!(root.lookup_namespace_uri(Some("wpml")), Some(WPML));
            let document = root.first_element_child().unwrap();
            assert!(document.has_tag_name((KML_NAMESPACE, "Document")));
            let config = document
                .children()
                .find(|c| c.has_tag_name((WPML, "missionConfig")))
                .unwrap();
            assert_eq!(wpml_text(config, "finishAction"), "goHome");
            assert_eq!(num(config, "takeOffSecurityHeight"), 150.0);
            assert_eq!(num(config, "globalRTHHeight"), 180.0);
            let drone = config
                .children()
                .find(|c| c.has_tag_name((WPML, "droneInfo")))
                .unwrap();
            assert_eq!(
                (
                    num(drone, "droneEnumValue"),
                    num(drone, "droneSubEnumValue")
                ),
                (67.0, 1.0)
            );
            let folder = document
                .children()
                .find(|c| c.has_tag_name((KML_NAMESPACE, "Folder")))
                .unwrap();
            let marks: Vec<_> = folder
                .children()
                .filter(|c| c.has_tag_name((KML_NAMESPACE, "Placemark")))
                .collect();
            assert_eq!(marks.len(), plan.path.len());
            for (i, (m, w)) in marks.iter().zip(&plan.path).enumerate() {
                assert_eq!(num(*m, "index"), i as f64);
                let coords = m
                    .descendants()
                    .find(|c| c.has_tag_name((KML_NAMESPACE, "coordinates")))
                    .and_then(|c| c.text())
                    .unwrap();
                let (lon, lat) = coords.trim().split_once(',').unwrap();
                assert_eq!(lon.parse::<f64>().unwrap(), w.position.lon_deg);
                assert_eq!(lat.parse::<f64>().unwrap(), w.position.lat_deg);
                let key = if text.contains("templateType") {
                    "height"
                } else {
                    "executeHeight"
                };
                let rel = w.altitude_amsl_m - plan.home.altitude_amsl_m;
                assert!((num(*m, key) - rel).abs() < 5e-4, "{key} {i}");
            }
        }
        let wl = roxmltree::Document::parse(&back.waylines_wpml).unwrap();
        let folder = wl
            .descendants()
            .find(|c| c.has_tag_name((KML_NAMESPACE, "Folder")))
            .unwrap();
        assert_eq!(
            wpml_text(folder, "executeHeightMode"),
            "relativeToStartPoint"
        );
        assert_eq!(num(folder, "autoFlightSpeed"), 15.0);
        assert!(num(folder, "distance") > 1500.0);
        let tl = roxmltree::Document::parse(&back.template_kml).unwrap();
        let sys = tl
            .descendants()
            .find(|c| c.has_tag_name((WPML, "waylineCoordinateSysParam")))
            .unwrap();
        assert_eq!(wpml_text(sys, "heightMode"), "relativeToStartPoint");
        assert_eq!(wpml_text(sys, "coordinateMode"), "WGS84");
    }

    #[test]
    fn same_plan_same_bytes_and_finish_actions() {
        let mut plan = crate::fixture::plan();
        let a = to_dji_kmz(&plan, DjiDrone::M350Rtk).unwrap();
        assert_eq!(a, to_dji_kmz(&plan, DjiDrone::M350Rtk).unwrap());
        for (end, action) in [
            (MissionEnd::Land, "autoLand"),
            (MissionEnd::Loiter, "noAction"),
            (MissionEnd::None, "noAction"),
        ] {
            plan.end = end;
            let w = waylines_wpml(&plan, DjiDrone::M350Rtk).unwrap();
            assert!(
                w.contains(&format!("<wpml:finishAction>{action}</wpml:finishAction>")),
                "{end:?}"
            );
            assert!(w.contains("<wpml:droneEnumValue>89</wpml:droneEnumValue>"));
        }
    }

    #[test]
    fn bad_speed_and_damaged_zip_are_errors() {
        let mut plan = crate::fixture::plan();
        plan.speed_mps = 20.0;
        let e = to_dji_kmz(&plan, DjiDrone::M30).unwrap_err().to_string();
        assert!(
            e.contains("uav-1.speed_mps") && e.contains("1–15 m/s"),
            "{e}"
        );
        let e = read_dji_kmz(b"not a zip", "x.kmz").unwrap_err().to_string();
        assert!(e.starts_with("x.kmz: ") && e.contains("not a ZIP"), "{e}");
        assert_eq!(DjiDrone::parse("M300-RTK"), Some(DjiDrone::M300Rtk));
        assert_eq!(DjiDrone::parse("mavic"), None);
        for n in DjiDrone::NAMES {
            assert_eq!(DjiDrone::parse(n).unwrap().name(), n);
        }
    }
}
