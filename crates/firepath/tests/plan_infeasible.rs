//! A chosen path that breaks a constraint must not become a flight plan by default: a ground
//! control station flies a `.plan` as given. `plan` still writes every analysis file and the
//! review maps (KML/GeoJSON), says which UAVs got no flight plan, and `--allow-infeasible`
//! writes them anyway.

mod common;

use common::{firepath_in, ok};

/// The bundled default scenario with turn and climb limits no short run can meet.
fn tight_scenario(dir: &std::path::Path) -> String {
    let text = uav::scenario::bundled::get("default").unwrap().1;
    assert!(text.contains("max_turn_deg = 45.0") && text.contains("max_climb_deg = 45.0"));
    let tight = text
        .replace("max_turn_deg = 45.0", "max_turn_deg = 1.0")
        .replace("max_climb_deg = 45.0", "max_climb_deg = 1.0");
    std::fs::write(dir.join("tight.toml"), tight).unwrap();
    "tight.toml".to_string()
}

#[test]
fn infeasible_paths_get_no_flight_plan_unless_allowed() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let file = tight_scenario(d);
    let args = [
        "plan",
        &file,
        "--population",
        "10",
        "--iterations",
        "2",
        "--figures",
        "none",
    ];
    let mut withheld = args.to_vec();
    withheld.extend(["--out", "withheld"]);
    let run = ok(firepath_in(d, &withheld));
    let out = d.join("withheld");
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    let uavs = manifest["uavs"].as_array().unwrap();
    assert!(!uavs.is_empty());
    for u in uavs {
        let id = u["id"].as_str().unwrap();
        assert_eq!(
            u["feasible"], false,
            "the test needs infeasible paths: {id}"
        );
        assert!(!out.join(id).join(format!("{id}.plan")).exists(), "{id}");
        assert!(
            !out.join(id).join(format!("{id}.waypoints")).exists(),
            "{id}"
        );
        assert!(out.join(id).join("chosen.json").exists(), "{id}");
        assert!(
            run.stdout
                .contains(&format!("note: {id}: no feasible path in the Pareto set"))
                && run.stdout.contains("pass --allow-infeasible to write them"),
            "{}",
            run.stdout
        );
    }
    // The review maps still show every path.
    let kml = std::fs::read_to_string(out.join("mission.kml")).unwrap();
    for u in uavs {
        assert!(kml.contains(u["id"].as_str().unwrap()));
    }

    let mut allowed = args.to_vec();
    allowed.extend(["--out", "allowed", "--allow-infeasible"]);
    let run = ok(firepath_in(d, &allowed));
    let out = d.join("allowed");
    for u in uavs {
        let id = u["id"].as_str().unwrap();
        let plan = std::fs::read_to_string(out.join(id).join(format!("{id}.plan"))).unwrap();
        assert!(plan.contains("\"fileType\": \"Plan\""), "{plan}");
        assert!(out.join(id).join(format!("{id}.waypoints")).exists());
    }
    assert!(
        run.stdout.contains("written anyway (--allow-infeasible)"),
        "{}",
        run.stdout
    );
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert!(manifest["rerun"]
        .as_str()
        .unwrap()
        .ends_with("--allow-infeasible"));
}
