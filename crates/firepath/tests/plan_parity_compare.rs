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
fn comparison_mode_is_a_resumable_campaign_over_every_uav() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("cmp");
    let args = [
        "plan",
        "--compare",
        "pvde-mojs,mopso",
        "--runs",
        "2",
        "--evaluations",
        "150",
        "--threads",
        "2",
        "--out",
        out.to_str().unwrap(),
    ];
    let run = ok(firepath_in(tmp.path(), &args));
    // stdout is the campaign's tables.md, then the folder.
    let tables = std::fs::read_to_string(out.join("tables.md")).unwrap();
    assert!(run.stdout.starts_with(&tables), "{}", run.stdout);
    assert!(run.stdout.contains("wrote "), "{}", run.stdout);
    assert!(tables.contains("## HV (higher is better)"), "{tables}");
    assert!(tables.contains("| uav:default/uav1 |"), "{tables}");
    assert!(tables.contains("| uav:default/uav2 |"), "{tables}");
    assert!(
        tables.contains("## Runs with a feasible final point"),
        "{tables}"
    );
    // UAV problems have no analytic front: no IGD section.
    assert!(!tables.contains("## IGD"), "{tables}");
    // summary.csv: one HV row per run (2 algorithms × 2 UAVs × 2 runs), each in [0, 1.1^5]
    // (up to the rounding of the product).
    let csv = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    let hv: Vec<f64> = csv
        .lines()
        .filter(|l| l.split(',').nth(4) == Some("HV"))
        .map(|l| l.rsplit(',').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(hv.len(), 8, "{csv}");
    assert!(
        hv.iter()
            .all(|v| (0.0..=1.1f64.powi(5) + 1e-12).contains(v)),
        "{hv:?}"
    );
    // Every run spent exactly the requested evaluations.
    assert_eq!(
        csv.lines()
            .filter(|l| l.split(',').nth(4) == Some("evaluations"))
            .filter(|l| l.ends_with(",150.0"))
            .count(),
        8,
        "{csv}"
    );
    assert!(out.join("reference/uav_default+uav1.json").is_file());
    assert!(out.join("figures/comparison-uav1.svg").is_file());
    assert!(out.join("figures/comparison-uav2.svg").is_file());
    // The same command again resumes: nothing left to compute, the same tables.
    let again = ok(firepath_in(tmp.path(), &args));
    assert!(
        again.stderr.contains("0 of 8 runs to compute"),
        "{}",
        again.stderr
    );
    assert_eq!(
        std::fs::read_to_string(out.join("tables.md")).unwrap(),
        tables
    );
    // Shards: two halves computed separately, then merged, give the same tables.
    let sharded = tmp.path().join("sharded");
    for shard in ["1/2", "2/2"] {
        let mut a: Vec<&str> = args.to_vec();
        let last = a.len() - 1;
        a[last] = sharded.to_str().unwrap();
        a.extend(["--shard", shard]);
        let r = ok(firepath_in(tmp.path(), &a));
        assert!(r.stderr.contains("4 of 8 runs to compute"), "{}", r.stderr);
    }
    let mut a: Vec<&str> = args.to_vec();
    let last = a.len() - 1;
    a[last] = sharded.to_str().unwrap();
    let merged = ok(firepath_in(tmp.path(), &a));
    assert!(
        merged.stderr.contains("0 of 8 runs to compute"),
        "{}",
        merged.stderr
    );
    let hv_section = |t: &str| t.split("## HV (higher").nth(1).unwrap().to_string();
    assert_eq!(
        hv_section(&std::fs::read_to_string(sharded.join("tables.md")).unwrap()),
        hv_section(&tables)
    );
    // Flags that shape a single plan are refused with --compare.
    let refused = firepath_in(
        tmp.path(),
        &["plan", "--compare", "nsga2,mopso", "--population", "12"],
    );
    assert_eq!(refused.code, 2, "{}", refused.stderr);
    assert!(
        refused.stderr.contains("'--population <POPULATION>'"),
        "{}",
        refused.stderr
    );
}
