//! The mission-end items we write (`[mission] end`, issue #17) have the layout of the same
//! items in the real files of PX4, MAVSDK, QGroundControl and ArduPilot
//! (`shared/data/mission-examples/`): RETURN_TO_LAUNCH as PX4's and MAVSDK's `.plan` and
//! ArduPilot's `copter_mission.txt` write it, LAND with QGC's key set and a `null` yaw.

use mission::qgc_plan::{parse_qgc_plan, to_qgc_plan, PlanItem};
use mission::wpl::{parse_wpl, to_wpl};
use mission::{FlightPlan, GeoPoint, MissionEnd, Waypoint};
use serde_json::Value;

fn read(name: &str) -> Option<String> {
    let path = testkit::shared_file(&format!("data/mission-examples/{name}"))?;
    Some(std::fs::read_to_string(path).unwrap())
}

fn plan(end: MissionEnd) -> FlightPlan {
    let w = |lat, lon, alt| Waypoint {
        position: GeoPoint::new(lat, lon),
        altitude_amsl_m: alt,
    };
    FlightPlan {
        name: "uav1".into(),
        home: w(-10.5, 105.62, 210.25),
        path: vec![
            w(-10.5, 105.62, 360.25),
            w(-10.495, 105.625, 371.5),
            w(-10.49, 105.63, 355.0),
        ],
        no_fly: vec![],
        speed_mps: 15.0,
        end,
        goal_ground_amsl_m: 205.0,
        return_height_m: 180.0,
    }
}

/// The mission items of a `.plan` text as JSON objects.
fn items(text: &str) -> Vec<serde_json::Map<String, Value>> {
    let v: Value = serde_json::from_str(text).unwrap();
    v["mission"]["items"]
        .as_array()
        .unwrap()
        .iter()
        .map(|i| i.as_object().unwrap().clone())
        .collect()
}

fn without(mut o: serde_json::Map<String, Value>, keys: &[&str]) -> serde_json::Map<String, Value> {
    for k in keys {
        o.remove(*k);
    }
    o
}

#[test]
fn rtl_item_is_the_px4_and_mavsdk_one() {
    let ours = items(&to_qgc_plan(&plan(MissionEnd::Rtl)).unwrap());
    let last = ours.last().unwrap().clone();
    assert_eq!(last["command"], 20);
    assert_eq!(last["doJumpId"], ours.len());
    for name in [
        "px4-autopilot-multicopter_mission_geofence_avoid.plan",
        "mavsdk-qgroundcontrol_sample.plan",
    ] {
        let Some(text) = read(name) else { return };
        let theirs = items(&text)
            .into_iter()
            .find(|i| i["command"] == 20)
            .unwrap_or_else(|| panic!("{name}: no RTL item"));
        assert_eq!(
            without(last.clone(), &["doJumpId"]),
            without(theirs, &["doJumpId", "groupTag"]),
            "{name}"
        );
    }
}

#[test]
fn land_item_has_qgc_keys_and_null_yaw() {
    let text = to_qgc_plan(&plan(MissionEnd::Land)).unwrap();
    let ours = items(&text).pop().unwrap();
    assert_eq!(ours["command"], 21);
    assert_eq!(ours["frame"], 0);
    assert_eq!(ours["Altitude"], 205);
    assert_eq!(ours["params"][4], -10.49);
    assert_eq!(ours["params"][5], 105.63);
    assert_eq!(ours["params"][6], 205);
    let name = "qgroundcontrol-ArduPilotSITL-ArduCopter.plan";
    let Some(example) = read(name) else { return };
    let theirs = items(&example)
        .into_iter()
        .find(|i| i["command"] == 21)
        .unwrap();
    let keys = |o: &serde_json::Map<String, Value>| o.keys().cloned().collect::<Vec<_>>();
    assert_eq!(keys(&ours), keys(&theirs));
    assert_eq!(ours["params"][3], Value::Null);
    assert_eq!(theirs["params"][3], Value::Null);
    // And our reader (the same rules as QGC's) takes the whole file back.
    let back = parse_qgc_plan(&text, "ours").unwrap();
    let Some(PlanItem::SimpleItem(s)) = back.mission.items.last() else {
        panic!("simple item expected")
    };
    assert_eq!(s.command, 21);
}

#[test]
fn rtl_line_is_ardupilots() {
    let ours = parse_wpl(&to_wpl(&plan(MissionEnd::Rtl)).unwrap(), "ours").unwrap();
    let last = *ours.items.last().unwrap();
    assert_eq!(last.index as usize, ours.items.len() - 1);
    let Some(text) = read("ardupilot-copter_mission.txt") else {
        return;
    };
    let theirs = *parse_wpl(&text, "copter")
        .unwrap()
        .items
        .iter()
        .find(|i| i.command == 20)
        .unwrap();
    assert_eq!(
        (
            last.current,
            last.frame,
            last.command,
            last.params,
            last.lat_deg,
            last.lon_deg,
            last.altitude_m,
            last.autocontinue
        ),
        (
            theirs.current,
            theirs.frame,
            theirs.command,
            theirs.params,
            theirs.lat_deg,
            theirs.lon_deg,
            theirs.altitude_m,
            theirs.autocontinue
        )
    );
}

#[test]
fn none_adds_nothing() {
    let rtl = items(&to_qgc_plan(&plan(MissionEnd::Rtl)).unwrap()).len();
    let none = items(&to_qgc_plan(&plan(MissionEnd::None)).unwrap());
    assert_eq!(none.len() + 1, rtl);
    assert_eq!(none.last().unwrap()["command"], 16);
}
