//! `firepath plan` on SPSO's own scenario (parity cost model, real DEM through `--dem`) and
//! the comparison mode (issue #7 items 1 and 3).

use std::path::Path;

use serde_json::Value;

mod common;

use common::{firepath_in, ok};

fn json(p: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn check_spso(chosen: &Value) {
    let spso = &chosen["spso"];
    assert!(spso.is_object(), "chosen.json has no spso object: {chosen}");
    let j1 = spso["J1"].as_f64().unwrap();
    let j3 = spso["J3"].as_f64().unwrap();
    let j4 = spso["J4"].as_f64().unwrap();
    match (spso["cost"].as_f64(), spso["J2"].as_f64()) {
        (Some(cost), Some(j2)) => {
            // SPSO's weighted cost 5·J1 + J2 + 10·J3 + J4 (spec §5).
            let expect = 5.0 * j1 + j2 + 10.0 * j3 + j4;
            assert!(
                (cost - expect).abs() <= 1e-9 * expect.abs(),
                "{cost} vs {expect}"
            );
            assert_eq!(chosen["feasible"], true);
        }
        _ => {
            assert_eq!(spso["cost"], "inf");
            assert_eq!(spso["J2"], "inf");
            assert_eq!(chosen["feasible"], false);
        }
    }
    // The parity objectives are (J1, J2_fin, J3, J4): J1, J3 and J4 are SPSO's own.
    assert_eq!(chosen["objectives"]["J1_length"].as_f64().unwrap(), j1);
    assert_eq!(chosen["objectives"]["J3_altitude_m"].as_f64().unwrap(), j3);
    assert_eq!(
        chosen["objectives"]["J4_smoothness_deg"].as_f64().unwrap(),
        j4
    );
}

#[test]
fn spso_scenario_reports_spsos_cost_and_writes_no_mission_files() {
    let dem = testkit::require_shared!("data/ChrismasTerrain.tif");
    let tmp = tempfile::tempdir().unwrap();
    for algorithm in ["pvde-mojs", "js"] {
        let out = tmp.path().join(algorithm);
        let run = ok(firepath_in(
            tmp.path(),
            &[
                "plan",
                "spso",
                "--dem",
                dem.to_str().unwrap(),
                "--algorithm",
                algorithm,
                "--population",
                "12",
                "--iterations",
                "3",
                "--figures",
                "none",
                "--out",
                out.to_str().unwrap(),
            ],
        ));
        assert!(run.stdout.contains("J1_length"), "{}", run.stdout);
        assert!(
            run.stdout.contains("no geographic reference"),
            "{}",
            run.stdout
        );
        check_spso(&json(&out.join("uav1/chosen.json")));
        for absent in [
            "uav1/uav1.plan",
            "uav1/uav1.waypoints",
            "mission.kml",
            "mission.geojson",
        ] {
            assert!(
                !out.join(absent).exists(),
                "{absent} written for a non-georeferenced scenario"
            );
        }
        let front = std::fs::read_to_string(out.join("uav1/front.csv")).unwrap();
        assert!(front.starts_with(
            "member,J1_length,J2_threat_fin,J3_altitude_m,J4_smoothness_deg,scalar_cost,violation"
        ));
        let manifest = json(&out.join("run.json"));
        assert_eq!(manifest["geographic"], false);
        assert_eq!(manifest["scenario"]["cost_model"], "spso-parity");
        // Nodes are given in metres and in SPSO's raster frame: x_m = col − 0.5 (1 m cells).
        let chosen = json(&out.join("uav1/chosen.json"));
        let n0 = &chosen["nodes"][0];
        assert_eq!(n0["col"].as_f64().unwrap(), 200.0);
        assert_eq!(n0["x_m"].as_f64().unwrap(), 199.5);
    }
}

#[test]
fn comparison_mode_writes_its_table() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("cmp");
    let run = ok(firepath_in(
        tmp.path(),
        &[
            "plan",
            "--compare",
            "pvde-mojs,mopso",
            "--runs",
            "2",
            "--population",
            "12",
            "--iterations",
            "3",
            "--out",
            out.to_str().unwrap(),
        ],
    ));
    assert!(
        run.stdout.contains("| uav1 | pvde-mojs |"),
        "{}",
        run.stdout
    );
    let md = std::fs::read_to_string(out.join("comparison.md")).unwrap();
    assert!(md.contains("reference point 1.1"), "{md}");
    let csv = std::fs::read_to_string(out.join("comparison.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "uav,algorithm,runs,hv_mean,hv_sd,spacing_mean,spacing_sd,spacing_runs,feasible_runs"
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 4, "2 UAVs × 2 algorithms: {csv}");
    let runs = std::fs::read_to_string(out.join("comparison-runs.csv")).unwrap();
    let per_run: Vec<Vec<&str>> = runs
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(per_run.len(), 8, "{runs}");
    for r in &rows {
        assert_eq!(r[2], "2");
        let hv: f64 = r[3].parse().unwrap();
        // Normalised to [0, 1]^5 with reference 1.1: HV ≤ 1.1^5.
        assert!((0.0..=1.1f64.powi(5)).contains(&hv), "{r:?}");
        // The mean is the mean of that algorithm's per-run values.
        let mine: Vec<f64> = per_run
            .iter()
            .filter(|p| p[0] == r[0] && p[1] == r[1])
            .map(|p| p[4].parse().unwrap())
            .collect();
        assert_eq!(mine.len(), 2);
        assert!(
            (hv - (mine[0] + mine[1]) / 2.0).abs() < 1e-12,
            "{r:?} vs {mine:?}"
        );
    }
    // Seeds are seed, seed + 1.
    assert!(
        per_run.iter().any(|p| p[3] == "1") && per_run.iter().any(|p| p[3] == "2"),
        "{runs}"
    );
    assert!(out.join("figures/comparison-uav1.svg").is_file());
    assert!(out.join("run.json").is_file());
}
