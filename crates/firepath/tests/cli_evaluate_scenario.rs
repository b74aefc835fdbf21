//! End-to-end tests of `firepath evaluate --scenario` on the built binary: the bundled `spso`
//! scenario reproduces SPSO's oracle costs (`shared/oracles/spso/spso.json`, through `--dem`
//! and through `FIREPATH_DEM`), the `default` scenario runs with no file (decision vectors and
//! `--waypoints`, JSON and CSV), and every error case gives one clear line and exit code 2.

use serde_json::Value;

mod common;
use common::{assert_error, firepath_with_env, p, write_rows};

fn num(v: &Value) -> f64 {
    match v {
        Value::String(s) if s == "inf" => f64::INFINITY,
        v => v.as_f64().unwrap_or_else(|| panic!("not a number: {v}")),
    }
}

fn close(a: f64, b: f64) -> bool {
    if a.is_infinite() || b.is_infinite() {
        return a == b;
    }
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1.0)
}

/// The first `k` oracle cases plus every special one, as interleaved rows.
fn oracle_rows(doc: &Value, k: usize) -> (Vec<Value>, Vec<Vec<f64>>) {
    let cases: Vec<Value> = doc["cases"]
        .as_array()
        .unwrap()
        .iter()
        .enumerate()
        .filter(|(i, c)| *i < k || c["group"] == "special")
        .map(|(_, c)| c.clone())
        .collect();
    let rows = cases
        .iter()
        .map(|c| {
            let (r, psi, phi) = (&c["r"], &c["psi"], &c["phi"]);
            (0..r.as_array().unwrap().len())
                .flat_map(|j| [num(&r[j]), num(&psi[j]), num(&phi[j])])
                .collect()
        })
        .collect();
    (cases, rows)
}

fn check_spso_output(stdout: &str, cases: &[Value]) {
    let out: Value = serde_json::from_str(stdout).unwrap();
    let out = out.as_array().unwrap();
    assert_eq!(out.len(), cases.len());
    let mut infinite = 0;
    for (row, case) in out.iter().zip(cases) {
        let id = case["id"].as_str().unwrap();
        assert_eq!(row["cost_model"], "spso-parity");
        let spso = &row["spso"];
        let cost = num(&case["cost"]);
        infinite += usize::from(cost.is_infinite());
        assert!(
            close(num(&spso["cost"]), cost),
            "{id}: {} vs {cost}",
            spso["cost"]
        );
        for j in ["J1", "J2", "J3", "J4"] {
            assert!(close(num(&spso[j]), num(&case[j])), "{id}: {j}");
        }
        assert_eq!(row["feasible"], Value::Bool(cost.is_finite()), "{id}");
        // Objectives are finite: (J1, J2_fin, J3, J4); a collision shows in the violation.
        let objectives = row["objectives"].as_array().unwrap();
        assert_eq!(objectives.len(), 4);
        assert!(objectives.iter().all(|v| v.as_f64().unwrap().is_finite()));
        assert_eq!(num(&row["violation"]) > 0.0, cost.is_infinite(), "{id}");
        let nodes = row["nodes"].as_array().unwrap();
        let xs = case["x"].as_array().unwrap();
        assert_eq!(nodes.len(), xs.len() + 2);
        assert!(close(num(&nodes[1]["x"]), num(&xs[0])), "{id}");
    }
    assert!(
        infinite > 0 && infinite < cases.len(),
        "both kinds compared"
    );
}

#[test]
fn spso_scenario_reproduces_the_oracle_costs() {
    let dem = testkit::require_shared!("data/ChrismasTerrain.tif");
    let oracle = testkit::require_shared!("oracles/spso/spso.json");
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(oracle).unwrap()).unwrap();
    let (cases, rows) = oracle_rows(&doc, 12);
    let dir = tempfile::tempdir().unwrap();
    let input = write_rows(dir.path(), "x.csv", &rows);
    let run = firepath_with_env(
        dir.path(),
        &[
            "evaluate",
            "--scenario",
            "spso",
            "--dem",
            p(&dem),
            "--input",
            p(&input),
        ],
        &[],
    );
    assert_eq!(run.code, 0, "{}", run.stderr);
    check_spso_output(&run.stdout, &cases);
    // FIREPATH_DEM supplies the same DEM.
    let run = firepath_with_env(
        dir.path(),
        &["evaluate", "--scenario", "spso", "--input", p(&input)],
        &[("FIREPATH_DEM", p(&dem))],
    );
    assert_eq!(run.code, 0, "{}", run.stderr);
    check_spso_output(&run.stdout, &cases);
    // CSV: one header and one line per row, SPSO's cost as a column.
    let run = firepath_with_env(
        dir.path(),
        &[
            "evaluate",
            "--scenario",
            "spso",
            "--dem",
            p(&dem),
            "--input",
            p(&input),
            "--format",
            "csv",
        ],
        &[],
    );
    assert_eq!(run.code, 0, "{}", run.stderr);
    let lines: Vec<&str> = run.stdout.lines().collect();
    assert_eq!(lines.len(), cases.len() + 1);
    let header: Vec<&str> = lines[0].split(',').collect();
    let col = header.iter().position(|h| *h == "spso_cost").unwrap();
    for (line, case) in lines[1..].iter().zip(&cases) {
        let cell = line.split(',').nth(col).unwrap();
        let v = if cell == "inf" {
            f64::INFINITY
        } else {
            cell.parse().unwrap()
        };
        assert!(close(v, num(&case["cost"])), "{line}");
    }
}

#[test]
fn default_scenario_runs_with_no_file() {
    let dir = tempfile::tempdir().unwrap();
    // n = 12 for both UAVs: 36 values per row; zeros keep every node at the start, and a
    // row far out of range is repaired by decoding.
    let mut wild = vec![0.0; 36];
    for j in 0..12 {
        wild[3 * j] = 1e4;
        wild[3 * j + 1] = 3.0;
        wild[3 * j + 2] = -7.0;
    }
    let input = write_rows(dir.path(), "x.csv", &[vec![0.0; 36], wild]);
    let run = firepath_with_env(
        dir.path(),
        &["evaluate", "--scenario", "default", "--input", p(&input)],
        &[],
    );
    assert_eq!(run.code, 0, "{}", run.stderr);
    let out: Value = serde_json::from_str(&run.stdout).unwrap();
    let out = out.as_array().unwrap();
    assert_eq!(out.len(), 2);
    for row in out {
        assert_eq!(row["uav"], "uav1");
        assert_eq!(row["cost_model"], "firepath");
        assert_eq!(row["objectives"].as_array().unwrap().len(), 5);
        assert!(row.get("spso").is_none());
        let groups: Vec<&str> = row["constraints"]
            .as_array()
            .unwrap()
            .iter()
            .map(|g| g["group"].as_str().unwrap())
            .collect();
        assert_eq!(groups, ["threat", "clearance", "turn", "climb", "wind"]);
        let nodes = row["nodes"].as_array().unwrap();
        assert_eq!(nodes.len(), 14);
        // Georeferenced synthetic terrain: every node has lat/lon in Victoria.
        for n in nodes {
            assert!((-37.5..-37.47).contains(&num(&n["lat_deg"])), "{n}");
            assert!((145.25..145.28).contains(&num(&n["lon_deg"])), "{n}");
        }
        // Repaired nodes stay on the map (pixel-centre extent) and in the band.
        for n in &nodes[1..13] {
            assert!((2.5..=997.5).contains(&num(&n["x"])) && (2.5..=997.5).contains(&num(&n["y"])));
            assert!((100.0..=200.0).contains(&num(&n["agl_m"])));
        }
    }
    // All-zero steps: every free node is the start (142.5, 760) at its 150 m AGL.
    let first = &out[0]["nodes"].as_array().unwrap()[5];
    assert_eq!(
        (num(&first["x"]), num(&first["y"]), num(&first["agl_m"])),
        (142.5, 760.0, 150.0)
    );

    // --waypoints, --uav: a straight line from uav2's start to its goal at 160 m AGL.
    let (s, g) = ((380.0, 855.0), (855.0, 427.5));
    let row: Vec<f64> = (1..=12)
        .flat_map(|j| {
            let u = j as f64 / 13.0;
            [s.0 + u * (g.0 - s.0), s.1 + u * (g.1 - s.1), 160.0]
        })
        .collect();
    let wp = write_rows(dir.path(), "w.csv", std::slice::from_ref(&row));
    let run = firepath_with_env(
        dir.path(),
        &[
            "evaluate",
            "--scenario",
            "default",
            "--uav",
            "uav2",
            "--waypoints",
            "--input",
            p(&wp),
        ],
        &[],
    );
    assert_eq!(run.code, 0, "{}", run.stderr);
    let out: Value = serde_json::from_str(&run.stdout).unwrap();
    let r = &out[0];
    assert_eq!(r["uav"], "uav2");
    let nodes = r["nodes"].as_array().unwrap();
    for j in 0..12 {
        let n = &nodes[j + 1];
        assert!((num(&n["x"]) - row[3 * j]).abs() < 1e-9, "{n}");
        assert!((num(&n["y"]) - row[3 * j + 1]).abs() < 1e-9, "{n}");
        assert!((num(&n["agl_m"]) - 160.0).abs() < 1e-9, "{n}");
    }
    // A straight line turns nowhere.
    let turn = r["constraints"]
        .as_array()
        .unwrap()
        .iter()
        .find(|g| g["group"] == "turn")
        .unwrap();
    assert_eq!(num(&turn["raw"]), 0.0);
    // --output writes the same JSON to a file.
    let out_file = dir.path().join("out.json");
    let run = firepath_with_env(
        dir.path(),
        &[
            "evaluate",
            "--scenario",
            "default",
            "--uav",
            "uav2",
            "--waypoints",
            "--input",
            p(&wp),
            "--output",
            p(&out_file),
        ],
        &[],
    );
    assert_eq!(run.code, 0, "{}", run.stderr);
    let written: Value =
        serde_json::from_str(&std::fs::read_to_string(&out_file).unwrap()).unwrap();
    assert_eq!(written, out);
}

#[test]
fn scenario_errors_are_one_clear_line_with_exit_code_2() {
    let dir = tempfile::tempdir().unwrap();
    let ok = write_rows(dir.path(), "ok.csv", &[vec![0.0; 36]]);
    let d = dir.path();

    let run = firepath_with_env(
        d,
        &["evaluate", "--scenario", "everest", "--input", p(&ok)],
        &[],
    );
    assert_error(
        &run,
        &["unknown scenario `everest`", "default, paper-run-1"],
    );

    // The DEM is neither given nor in the working folder.
    let run = firepath_with_env(
        d,
        &["evaluate", "--scenario", "paper-run-1", "--input", p(&ok)],
        &[],
    );
    assert_error(
        &run,
        &[
            "ChrismasTerrain.tif",
            "--dem PATH/TO/ChrismasTerrain.tif",
            "FIREPATH_DEM",
        ],
    );
    let run = firepath_with_env(
        d,
        &[
            "evaluate",
            "--scenario",
            "spso",
            "--dem",
            "/nonexistent/dem.tif",
            "--input",
            p(&ok),
        ],
        &[],
    );
    assert_error(&run, &["/nonexistent/dem.tif", "--dem"]);

    let bad = d.join("bad.csv");
    std::fs::write(
        &bad,
        format!("{}\n0,x{}\n", vec!["0"; 36].join(","), ",0".repeat(34)),
    )
    .unwrap();
    let run = firepath_with_env(
        d,
        &["evaluate", "--scenario", "default", "--input", p(&bad)],
        &[],
    );
    assert_error(&run, &["bad.csv", "line 2"]);

    let short = write_rows(d, "short.csv", &[vec![0.0; 35]]);
    let run = firepath_with_env(
        d,
        &["evaluate", "--scenario", "default", "--input", p(&short)],
        &[],
    );
    assert_error(
        &run,
        &["short.csv", "line 1", "36", "free nodes of UAV uav1"],
    );

    let run = firepath_with_env(
        d,
        &[
            "evaluate",
            "--scenario",
            "default",
            "--uav",
            "uav9",
            "--input",
            p(&ok),
        ],
        &[],
    );
    assert_error(&run, &["no UAV with id `uav9`", "uav1, uav2"]);

    // A waypoint off the map.
    let mut off = vec![0.0; 36];
    for j in 0..12 {
        off[3 * j] = 500.0;
        off[3 * j + 1] = 500.0;
        off[3 * j + 2] = 150.0;
    }
    off[0] = 5000.0;
    let off = write_rows(d, "off.csv", &[off]);
    let run = firepath_with_env(
        d,
        &[
            "evaluate",
            "--scenario",
            "default",
            "--waypoints",
            "--input",
            p(&off),
        ],
        &[],
    );
    assert_error(&run, &["off.csv line 1", "waypoint path", "5000"]);

    // A broken scenario file names its field.
    let file = d.join("broken.toml");
    let text = uav::scenario::bundled::get("default")
        .unwrap()
        .1
        .replace("h_max_m = 200.0", "h_max_m = 90.0");
    std::fs::write(&file, text).unwrap();
    let run = firepath_with_env(
        d,
        &["evaluate", "--scenario", p(&file), "--input", p(&ok)],
        &[],
    );
    assert_error(&run, &["broken.toml", "altitude.h_min_m", "h_max_m = 90"]);

    // Exactly one of --problem and --scenario.
    let run = firepath_with_env(
        d,
        &[
            "evaluate",
            "--problem",
            "UF1",
            "--scenario",
            "default",
            "--input",
            p(&ok),
        ],
        &[],
    );
    assert_eq!(run.code, 2, "{}", run.stderr);
    assert!(
        run.stderr.contains("--scenario") && run.stderr.contains("--problem"),
        "{}",
        run.stderr
    );
    let run = firepath_with_env(d, &["evaluate", "--input", p(&ok)], &[]);
    assert_error(&run, &["no problem given", "--problem", "--scenario"]);
}

#[test]
fn problems_default_to_csv_and_accept_json() {
    let dir = tempfile::tempdir().unwrap();
    // ZDT1 with 30 variables at x = 0: f1 = 0, g = 1, f2 = 1.
    let input = write_rows(dir.path(), "z.csv", &[vec![0.0; 30]]);
    let csv = firepath_with_env(
        dir.path(),
        &["evaluate", "--problem", "ZDT1", "--input", p(&input)],
        &[],
    );
    assert_eq!(csv.code, 0, "{}", csv.stderr);
    let cells: Vec<f64> = csv
        .stdout
        .trim()
        .split(',')
        .map(|c| c.parse().unwrap())
        .collect();
    assert_eq!(cells, [0.0, 1.0]);
    let json = firepath_with_env(
        dir.path(),
        &[
            "evaluate",
            "--problem",
            "ZDT1",
            "--input",
            p(&input),
            "--format",
            "json",
        ],
        &[],
    );
    assert_eq!(json.code, 0, "{}", json.stderr);
    let v: Value = serde_json::from_str(&json.stdout).unwrap();
    assert_eq!(
        v,
        serde_json::json!([{ "line": 1, "objectives": [0.0, 1.0] }])
    );
}
