//! The end of a run (issue #17): mission files that end with the configured item, DJI
//! waylines whose every waypoint is the chosen path of `chosen.json` (heights relative to the
//! take-off point), bad `[mission]` values refused before the run, the unconverged-run
//! warning with the command for more budget, and an end-of-run text that fits 80 columns.

use std::path::Path;

use planner::{Artefact, Figures, NoObserver, PlanOutcome, PlanRequest};
use serde_json::Value;

const KML: &str = mission::dji_kmz::KML_NAMESPACE;
const WPML: &str = mission::dji_kmz::WPML_NAMESPACE;

fn small(end: Option<mission::MissionEnd>) -> PlanOutcome {
    let mut r = PlanRequest::new("default");
    r.population = Some(10);
    r.iterations = Some(4);
    r.seed = Some(3);
    r.mission_end = end;
    r.resolve().unwrap().run(&mut NoObserver).unwrap()
}

fn file<'a>(files: &'a [Artefact], path: &str) -> &'a [u8] {
    &files
        .iter()
        .find(|f| f.path == Path::new(path))
        .unwrap_or_else(|| panic!("no {path}"))
        .bytes
}

fn wpml<'a>(node: roxmltree::Node<'a, 'a>, name: &str) -> &'a str {
    node.children()
        .find(|c| c.has_tag_name((WPML, name)))
        .and_then(|c| c.text())
        .unwrap_or_else(|| panic!("no wpml:{name}"))
        .trim()
}

#[test]
fn dji_waylines_are_the_chosen_path_relative_to_take_off() {
    let outcome = small(None);
    let files = outcome.artefacts(Figures::None).unwrap();
    for uav in ["uav1", "uav2"] {
        let chosen: Value =
            serde_json::from_slice(file(&files, &format!("{uav}/chosen.json"))).unwrap();
        let nodes = chosen["nodes"].as_array().unwrap();
        let home_ground = nodes[0]["ground_m"].as_f64().unwrap();
        let kmz = file(&files, &format!("{uav}/{uav}.kmz"));
        let docs = mission::dji_kmz::read_dji_kmz(kmz, uav).unwrap();
        let doc = roxmltree::Document::parse(&docs.waylines_wpml).unwrap();
        assert_eq!(
            doc.root_element().lookup_namespace_uri(Some("wpml")),
            Some(WPML)
        );
        let config = doc
            .descendants()
            .find(|n| n.has_tag_name((WPML, "missionConfig")))
            .unwrap();
        assert_eq!(wpml(config, "finishAction"), "goHome");
        let rth: f64 = wpml(config, "globalRTHHeight").parse().unwrap();
        let folder = doc
            .descendants()
            .find(|n| n.has_tag_name((KML, "Folder")))
            .unwrap();
        assert_eq!(wpml(folder, "executeHeightMode"), "relativeToStartPoint");
        let marks: Vec<_> = folder
            .children()
            .filter(|n| n.has_tag_name((KML, "Placemark")))
            .collect();
        assert_eq!(marks.len(), nodes.len(), "{uav}");
        let mut top = 0.0f64;
        for (i, (m, n)) in marks.iter().zip(nodes).enumerate() {
            assert_eq!(wpml(*m, "index"), i.to_string());
            let coords = m
                .descendants()
                .find(|c| c.has_tag_name((KML, "coordinates")))
                .and_then(|c| c.text())
                .unwrap();
            let (lon, lat) = coords.trim().split_once(',').unwrap();
            let lon: f64 = lon.parse().unwrap();
            let lat: f64 = lat.parse().unwrap();
            assert!(
                (lon - n["lon_deg"].as_f64().unwrap()).abs() <= 5e-9,
                "{uav} {i}"
            );
            assert!(
                (lat - n["lat_deg"].as_f64().unwrap()).abs() <= 5e-9,
                "{uav} {i}"
            );
            let h: f64 = wpml(*m, "executeHeight").parse().unwrap();
            let rel = n["alt_amsl_m"].as_f64().unwrap() - home_ground;
            assert!((h - rel).abs() <= 5e-4, "{uav} {i}: {h} vs {rel}");
            top = top.max(rel);
        }
        // The return height clears the path's highest point.
        assert!(
            rth + 5e-4 >= top,
            "{uav}: RTH {rth} below the path's top {top}"
        );
    }
}

#[test]
fn mission_end_land_lands_on_the_ground_under_the_goal() {
    let outcome = small(Some(mission::MissionEnd::Land));
    assert!(outcome
        .settings
        .command_line()
        .ends_with("--mission-end land"));
    let files = outcome.artefacts(Figures::None).unwrap();
    let chosen: Value = serde_json::from_slice(file(&files, "uav1/chosen.json")).unwrap();
    let goal = chosen["nodes"].as_array().unwrap().last().unwrap().clone();
    let plan: Value = serde_json::from_slice(file(&files, "uav1/uav1.plan")).unwrap();
    let last = plan["mission"]["items"].as_array().unwrap().last().unwrap();
    assert_eq!(last["command"], 21);
    assert!(
        (last["params"][6].as_f64().unwrap() - goal["ground_m"].as_f64().unwrap()).abs() < 1e-9
    );
    let wpl = String::from_utf8(file(&files, "uav1/uav1.waypoints").to_vec()).unwrap();
    assert_eq!(wpl.lines().last().unwrap().split('\t').nth(3), Some("21"));
    let docs = mission::dji_kmz::read_dji_kmz(file(&files, "uav1/uav1.kmz"), "uav1").unwrap();
    assert!(docs
        .waylines_wpml
        .contains("<wpml:finishAction>autoLand</wpml:finishAction>"));
}

#[test]
fn bad_mission_values_fail_before_the_run_naming_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let (_, text) = uav::scenario::bundled::get("default").unwrap();
    for (extra, field, value) in [
        ("[mission]\nend = \"hover\"\n", "mission.end", "\"hover\""),
        (
            "[mission]\ndji_drone = \"phantom\"\n",
            "mission.dji_drone",
            "\"phantom\"",
        ),
    ] {
        let path = dir.path().join("s.toml");
        std::fs::write(&path, format!("{text}\n{extra}")).unwrap();
        let e = PlanRequest::new(path.to_str().unwrap())
            .resolve()
            .unwrap_err()
            .to_string();
        assert!(e.contains(field) && e.contains(value), "{e}");
    }
    let path = dir.path().join("ok.toml");
    std::fs::write(
        &path,
        format!("{text}\n[mission]\nend = \"loiter\"\ndji_drone = \"m350-rtk\"\n"),
    )
    .unwrap();
    let mut r = PlanRequest::new(path.to_str().unwrap());
    r.population = Some(10);
    r.iterations = Some(2);
    let files = r
        .resolve()
        .unwrap()
        .run(&mut NoObserver)
        .unwrap()
        .artefacts(Figures::None)
        .unwrap();
    let plan: Value = serde_json::from_slice(file(&files, "uav2/uav2.plan")).unwrap();
    assert_eq!(
        plan["mission"]["items"].as_array().unwrap().last().unwrap()["command"],
        17
    );
    let docs = mission::dji_kmz::read_dji_kmz(file(&files, "uav2/uav2.kmz"), "uav2").unwrap();
    assert!(docs
        .template_kml
        .contains("<wpml:droneEnumValue>89</wpml:droneEnumValue>"));
}

#[test]
fn unconverged_runs_get_a_warning_with_more_budget() {
    let mut outcome = small(None);
    let files = outcome.artefacts(Figures::None).unwrap();
    // A flat curve over the last 20 %: no warning.
    for u in &mut outcome.uavs {
        u.convergence.iterations = (0..=10).collect();
        u.convergence.values = vec![0.1, 0.5, 0.8, 0.9, 0.95, 0.97, 0.98, 0.99, 1.0, 1.0, 1.0];
    }
    assert!(outcome.convergence_warnings().is_none());
    // uav2 still rising by 10 % of its final value: a warning naming it and 4× the budget.
    outcome.uavs[1].convergence.values =
        vec![0.1, 0.5, 0.8, 0.9, 0.95, 0.97, 0.98, 0.99, 0.9, 0.95, 1.0];
    let (lines, command) = outcome.convergence_warnings().unwrap();
    assert_eq!(lines.len(), 1);
    assert!(
        lines[0].starts_with("uav2 looks unconverged") && lines[0].contains("10.0 %"),
        "{}",
        lines[0]
    );
    assert!(command.contains("--iterations 16"), "{command}");
    let text = outcome.end_of_run(
        &files,
        std::time::Duration::ZERO,
        Path::new("out/x"),
        Some(80),
    );
    assert!(text.contains("warning: uav2 looks unconverged"), "{text}");
    assert!(text.contains("--iterations 16"), "{text}");
}

#[test]
fn end_of_run_fits_80_columns_and_points_to_the_files() {
    let outcome = small(None);
    let files = outcome.artefacts(Figures::Svg).unwrap();
    let out = Path::new("firepath-out/default-20261223T213000Z");
    for width in [80, 120] {
        let text = outcome.end_of_run(&files, std::time::Duration::ZERO, out, Some(width));
        for l in text.lines() {
            assert!(l.chars().count() <= width, "{width}: {l:?}");
        }
        assert!(
            text.contains("open firepath-out/default-20261223T213000Z/report.html"),
            "{text}"
        );
        assert!(
            text.contains(
                "fly: uav1/uav1.plan (QGroundControl) · uav1/uav1.waypoints (Mission Planner)"
            ),
            "{text}"
        );
        assert!(text.contains("uav2/uav2.kmz (DJI Pilot 2)"), "{text}");
        assert!(
            text.contains("length m") && text.contains("F1_length_m"),
            "{text}"
        );
    }
    // Without a terminal nothing is wrapped: each note is one line.
    let plain = outcome.end_of_run(&files, std::time::Duration::ZERO, out, None);
    for n in outcome.notes().iter().skip(1) {
        assert!(plain.lines().any(|l| l == format!("note: {n}")), "{plain}");
    }
}
