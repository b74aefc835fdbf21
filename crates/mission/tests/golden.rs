//! Golden tests: the exact text of every format for a small mission. The
//! golden files were generated once and checked by hand against the format
//! notes (`shared/data/mission-examples/README.md`), RFC 7946 and KML 2.2;
//! run with `UPDATE_GOLDEN=1` to rewrite them after an intended change.

use std::path::PathBuf;

use mission::{FlightPlan, GeoPoint, NoFlyCircle, Waypoint};

fn plans() -> Vec<FlightPlan> {
    let w = |lat, lon, alt| Waypoint {
        position: GeoPoint::new(lat, lon),
        altitude_amsl_m: alt,
    };
    let threats = vec![NoFlyCircle {
        name: "threat 1".into(),
        center: GeoPoint::new(-10.4975, 105.6215),
        radius_m: 300.0,
        top_amsl_m: 450.0,
    }];
    vec![
        FlightPlan {
            name: "uav-1".into(),
            home: w(-10.5, 105.62, 210.25),
            path: vec![
                w(-10.5, 105.62, 360.25),
                w(-10.495, 105.625, 371.5),
                w(-10.49, 105.63, 355.0),
            ],
            no_fly: threats.clone(),
            speed_mps: 15.0,
            end: mission::MissionEnd::Rtl,
            goal_ground_amsl_m: 205.0,
            return_height_m: 180.0,
        },
        FlightPlan {
            name: "uav-2".into(),
            home: w(-10.501, 105.64, 190.0),
            path: vec![w(-10.501, 105.64, 340.0), w(-10.489, 105.618, 345.125)],
            no_fly: threats,
            speed_mps: 12.5,
            end: mission::MissionEnd::Land,
            goal_ground_amsl_m: 195.5,
            return_height_m: 160.0,
        },
    ]
}

fn check(name: &str, actual: &str) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(name);
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::write(&path, actual).unwrap();
    }
    let expected = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (run with UPDATE_GOLDEN=1)", path.display()));
    assert_eq!(actual, expected, "{name} differs from its golden file");
}

#[test]
fn qgc_plan_golden() {
    check(
        "uav-1.plan",
        &mission::qgc_plan::to_qgc_plan(&plans()[0]).unwrap(),
    );
}

#[test]
fn wpl_golden() {
    check(
        "uav-1.waypoints",
        &mission::wpl::to_wpl(&plans()[0]).unwrap(),
    );
}

#[test]
fn kml_golden() {
    check(
        "fleet.kml",
        &mission::kml::to_kml("demo mission", &plans()).unwrap(),
    );
}

#[test]
fn geojson_golden() {
    check(
        "fleet.geojson",
        &mission::geojson::to_geojson(&plans()).unwrap(),
    );
}

#[test]
fn dji_waylines_golden() {
    let plan = &plans()[0];
    check(
        "uav-1.waylines.wpml",
        &mission::dji_kmz::waylines_wpml(plan, mission::DjiDrone::M30T).unwrap(),
    );
    check(
        "uav-1.template.kml",
        &mission::dji_kmz::template_kml(plan, mission::DjiDrone::M30T).unwrap(),
    );
}
