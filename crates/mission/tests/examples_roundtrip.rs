//! The real mission files of QGroundControl, Mission Planner, PX4 and
//! ArduPilot (`shared/data/mission-examples/`) are read with our own types,
//! written back with our writers and read again unchanged.

use mission::qgc_plan::{parse_qgc_plan, write_plan_file, PlanItem};
use mission::wpl::{parse_wpl, write_wpl};

fn read(name: &str) -> Option<String> {
    let path = testkit::shared_file(&format!("data/mission-examples/{name}"))?;
    Some(std::fs::read_to_string(path).unwrap())
}

#[test]
fn qgc_plans_round_trip() {
    let cases = [
        (
            "px4-autopilot-multicopter_mission_geofence_avoid.plan",
            5,
            1,
            2,
        ),
        ("qgroundcontrol-ArduPilotSITL-ArduCopter.plan", 0, 0, 0),
        ("mavsdk-qgroundcontrol_sample.plan", 6, 0, 0),
    ];
    for (name, n_items, n_circles, n_polygons) in cases {
        let Some(text) = read(name) else { return };
        let plan = parse_qgc_plan(&text, name).unwrap_or_else(|e| panic!("{e}"));
        if n_items > 0 {
            assert_eq!(plan.mission.items.len(), n_items, "{name}");
        }
        if name.starts_with("px4") {
            assert_eq!(plan.geo_fence.circles.len(), n_circles);
            assert_eq!(plan.geo_fence.polygons.len(), n_polygons);
            let c = &plan.geo_fence.circles[0];
            assert!(!c.inclusion);
            assert_eq!(c.circle.radius, 111.05361447891983);
            assert_eq!(c.circle.center, [47.395306422855064, 8.54286777893347]);
            assert!(plan.geo_fence.polygons[1].inclusion);
            let PlanItem::SimpleItem(first) = &plan.mission.items[0] else {
                panic!("simple item expected")
            };
            assert_eq!(first.command, 22);
            assert_eq!(first.frame, 3);
            assert_eq!(first.params[3], None);
            assert_eq!(first.params[4], Some(47.3977508));
        }
        let written = write_plan_file(&plan);
        let again = parse_qgc_plan(&written, "rewritten").unwrap();
        assert_eq!(plan, again, "{name}");
    }
}

#[test]
fn ardupilot_plan_has_every_altitude_mode() {
    let name = "qgroundcontrol-ArduPilotSITL-ArduCopter.plan";
    let Some(text) = read(name) else { return };
    let plan = parse_qgc_plan(&text, name).unwrap();
    assert_eq!(plan.mission.firmware_type, 3);
    assert_eq!(plan.mission.global_plan_altitude_mode, Some(0));
    let modes: Vec<(u8, u8)> = plan
        .mission
        .items
        .iter()
        .filter_map(|i| match i {
            PlanItem::SimpleItem(s) => s.altitude_mode.map(|m| (m, s.frame)),
            PlanItem::ComplexItem(_) => None,
        })
        .collect();
    for (mode, frame) in [(1, 3), (2, 0), (3, 0), (4, 10)] {
        assert!(
            modes.contains(&(mode, frame)),
            "mode {mode} frame {frame}: {modes:?}"
        );
    }
    assert_eq!(plan.mission.planned_home_position[2], 584.0);
}

#[test]
fn wpl_files_round_trip() {
    let cases = [
        ("qgroundcontrol-MissionPlanner.waypoints", 6),
        ("ardupilot-copter_mission.txt", 13),
        ("ardupilot-terrain_wp.txt", 4),
        ("mavsdk-mission_planner_sample.txt", 0),
    ];
    for (name, n) in cases {
        let Some(text) = read(name) else { return };
        let file = parse_wpl(&text, name).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(file.version, 110);
        if n > 0 {
            assert_eq!(file.items.len(), n, "{name}");
        }
        let again = parse_wpl(&write_wpl(&file), "rewritten").unwrap();
        assert_eq!(file.items.len(), again.items.len());
        for (a, b) in file.items.iter().zip(&again.items) {
            assert_eq!(
                (a.index, a.frame, a.command, a.current, a.autocontinue),
                (b.index, b.frame, b.command, b.current, b.autocontinue)
            );
            // our writer keeps 8 decimals of degrees and 6 of metres
            assert!((a.lat_deg - b.lat_deg).abs() <= 5e-9);
            assert!((a.lon_deg - b.lon_deg).abs() <= 5e-9);
            assert!((a.altitude_m - b.altitude_m).abs() <= 5e-7);
        }
    }
}

#[test]
fn wpl_details_match_the_format_notes() {
    let Some(text) = read("ardupilot-copter_mission.txt") else {
        return;
    };
    let f = parse_wpl(&text, "copter").unwrap();
    // DO_JUMP on line 10 targets line 8, repeated once
    let jump = f.items.iter().find(|i| i.command == 177).unwrap();
    assert_eq!(jump.index, 10);
    assert_eq!(jump.params[0], 8.0);
    assert_eq!(jump.params[1], 1.0);
    let Some(text) = read("ardupilot-terrain_wp.txt") else {
        return;
    };
    let f = parse_wpl(&text, "terrain").unwrap();
    assert!(f.items[1..]
        .iter()
        .all(|i| i.frame == 10 && i.altitude_m == 100.0));
    assert_eq!(f.items[0].lat_deg, -35.3633515);
    let Some(text) = read("mavsdk-mission_planner_sample.txt") else {
        return;
    };
    let f = parse_wpl(&text, "mavsdk").unwrap();
    assert_eq!(f.items[0].command, 22);
    assert_eq!(f.items[0].frame, 5);
}
