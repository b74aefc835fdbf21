//! The bundled scenarios (spec `uav-model.md` §8): every one parses and validates; the DEM-based
//! ones are pointed at `../shared/data/ChrismasTerrain.tif` through `testkit` (skip outside CI
//! when absent); the paper-run and `spso` conversions, evaluated with SPSO's parity cost on the
//! oracle vectors, reproduce the oracle files (which proves the scenario → model conversion:
//! raster coordinates, radii, band, n).

use std::path::PathBuf;

use serde_json::Value;
use uav::scenario::report::{evaluate_rows, RowKind, SpsoNumber};
use uav::scenario::{bundled, LoadOptions, Scenario, ScenarioFile};
use uav::CostModel;

fn dem_options(dem: PathBuf) -> LoadOptions {
    LoadOptions::default().with_dem(dem)
}

#[test]
fn every_bundled_scenario_parses() {
    for name in bundled::NAMES {
        let (n, text) = bundled::get(name).unwrap();
        assert_eq!(n, name);
        let file: ScenarioFile = toml::from_str(text).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(file.name.as_deref(), Some(name));
        let synthetic = [
            "default",
            "fire-line-gap",
            "many-threats",
            "valley-corridor",
        ]
        .contains(&name);
        assert_eq!(bundled::needs_dem_file(name), !synthetic, "{name}");
    }
}

#[test]
fn default_runs_with_no_file_and_is_on_earth() {
    let s = Scenario::bundled_with("default", &LoadOptions::default()).unwrap();
    assert_eq!(s.cost_model, CostModel::Firepath);
    assert_eq!(s.uavs.len(), 2);
    assert_eq!(s.threats.len(), 7, "the fire front of revision 2");
    assert_eq!((s.wind.rows, s.wind.cols), (2, 2));
    let e = s.dem.extent_m();
    assert_eq!((e.width_m(), e.height_m()), (1000.0, 1000.0));
    let stats = s.dem.stats();
    assert!(stats.max_m - stats.min_m > 100.0, "hilly: {stats:?}");
    // Kinglake National Park, Victoria: the south-west corner is the configured origin.
    assert!(s.is_geographic());
    let sw = s.dem.to_wgs84(terrain::LocalPoint::new(0.0, 0.0)).unwrap();
    assert!(
        (sw.lat_deg + 37.49).abs() < 1e-9 && (sw.lon_deg - 145.26).abs() < 1e-9,
        "{sw:?}"
    );
    let ne = s
        .dem
        .to_wgs84(terrain::LocalPoint::new(1000.0, 1000.0))
        .unwrap();
    // 1 km north ≈ 0.009°, 1 km east at 37.5°S ≈ 0.0113°.
    assert!((ne.lat_deg - sw.lat_deg - 0.009).abs() < 3e-4, "{ne:?}");
    assert!((ne.lon_deg - sw.lon_deg - 0.0113).abs() < 3e-4, "{ne:?}");
    // Both UAVs build a problem (the model accepts the converted configuration).
    for u in &s.uavs {
        uav::scenario::report::problem_for(&s, u).unwrap();
    }
    // Resolving by name gives the same scenario.
    let r = Scenario::resolve_with("default", &LoadOptions::default()).unwrap();
    assert_eq!(r.uavs, s.uavs);
}

#[test]
fn dem_scenarios_say_how_to_supply_the_dem() {
    // The test runs in crates/uav, which holds no ChrismasTerrain.tif.
    for name in [
        "paper-run-1",
        "paper-run-2",
        "paper-run-3",
        "christmas-island",
        "spso",
    ] {
        let m = Scenario::bundled_with(name, &LoadOptions::default())
            .unwrap_err()
            .to_string();
        assert!(m.contains(&format!("bundled scenario \"{name}\"")), "{m}");
        assert!(m.contains("--dem PATH/TO/ChrismasTerrain.tif"), "{m}");
        assert!(
            m.contains("FIREPATH_DEM=PATH/TO/ChrismasTerrain.tif"),
            "{m}"
        );
    }
}

#[test]
fn dem_scenarios_validate_on_the_shared_dem() {
    let dem = testkit::require_shared!("data/ChrismasTerrain.tif");
    for name in ["paper-run-1", "paper-run-2", "paper-run-3"] {
        let s = Scenario::bundled_with(name, &dem_options(dem.clone())).unwrap();
        assert_eq!(s.dem.cell_width_m(), 1.0, "{name}");
        assert!(!s.is_geographic(), "{name}: no lat/lon with 1 m cells");
        assert_eq!(s.uavs.len(), 2);
        assert!(s.uavs.iter().all(|u| u.n_nodes == 12));
        // The paper-faithful runs: no seeds from the map, the chosen member flown unrefined.
        assert_eq!(s.optimizer.seeding, uav::SeedingMode::None, "{name}");
        assert!(!s.optimizer.refine, "{name}");
        for u in &s.uavs {
            uav::scenario::report::problem_for(&s, u).unwrap();
        }
    }
    let s = Scenario::bundled_with("paper-run-2", &dem_options(dem.clone())).unwrap();
    let u2 = s.uav("uav2").unwrap();
    assert_eq!(
        (u2.start.raster.col, u2.start.raster.row, u2.start.agl_m),
        (477.0, 117.0, 159.0)
    );
    // 1 m cells: x_m = col - 0.5, y_m = 879 - row + 0.5.
    assert_eq!((u2.start.local.x_m, u2.start.local.y_m), (476.5, 762.5));

    let c = Scenario::bundled_with("christmas-island", &dem_options(dem.clone())).unwrap();
    assert_eq!(c.dem.cell_width_m(), 5.0);
    assert!(c.is_geographic());
    // The same layout as paper-run-1 ×5: identical raster positions.
    let p = Scenario::bundled_with("paper-run-1", &dem_options(dem.clone())).unwrap();
    for (a, b) in c.uavs.iter().zip(&p.uavs) {
        assert!((a.start.raster.col - b.start.raster.col).abs() < 1e-9);
        assert!((a.goal.raster.row - b.goal.raster.row).abs() < 1e-9);
    }
    // Its threats are revision 2's fire front (tests/scenario_obstacles.rs), not the paper's.
    assert_eq!(c.cost_model, CostModel::Firepath);
    assert_eq!(c.threats.len(), 7);
    assert_eq!(p.cost_model, CostModel::Paper);
    assert_eq!(p.threats.len(), 5);
    // …on Christmas Island (about 10.47–10.51°S, 105.61–105.66°E).
    for u in &c.uavs {
        for q in [u.start.local, u.goal.local] {
            let g = c.dem.to_wgs84(q).unwrap();
            assert!((-10.52..-10.46).contains(&g.lat_deg), "{g:?}");
            assert!((105.60..105.66).contains(&g.lon_deg), "{g:?}");
        }
    }
    let s = Scenario::bundled_with("spso", &dem_options(dem)).unwrap();
    assert_eq!(s.cost_model, CostModel::SpsoParity);
    assert_eq!(s.uavs[0].n_nodes, 10);
    assert_eq!(s.threats.len(), 6);
}

fn num(v: &Value) -> f64 {
    match v {
        Value::String(s) if s == "inf" => f64::INFINITY,
        v => v.as_f64().unwrap(),
    }
}

fn spso_num(v: &SpsoNumber) -> f64 {
    match v {
        SpsoNumber::Finite(x) => *x,
        SpsoNumber::Infinite(_) => f64::INFINITY,
    }
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    if a.is_infinite() || b.is_infinite() {
        return a == b;
    }
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1.0)
}

/// Loads `scenario`, switches it to the parity model, evaluates every oracle case for `uav_id`
/// and compares cost, J1–J4 and the decoded nodes.
fn check_oracle(scenario: &str, uav_id: &str, oracle: &str) {
    let dem = testkit::require_shared!("data/ChrismasTerrain.tif");
    let path = testkit::require_shared!(&format!("oracles/spso/{oracle}"));
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let s = Scenario::bundled_with(scenario, &dem_options(dem))
        .unwrap()
        .with_cost_model(CostModel::SpsoParity);
    let u = s.uav(uav_id).unwrap();
    // The conversion matches the oracle's model.
    let sc = &doc["scenario"];
    let start: Vec<f64> = sc["start"].as_array().unwrap().iter().map(num).collect();
    let goal: Vec<f64> = sc["goal"].as_array().unwrap().iter().map(num).collect();
    assert_eq!(
        vec![u.start.raster.col, u.start.raster.row, u.start.agl_m],
        start
    );
    assert_eq!(
        vec![u.goal.raster.col, u.goal.raster.row, u.goal.agl_m],
        goal
    );
    assert_eq!(u.n_nodes as f64, num(&sc["n"]));
    let threats = sc["threats"].as_array().unwrap();
    assert_eq!(threats.len(), s.threats.len());
    for (t, o) in s.threats.iter().zip(threats) {
        let o: Vec<f64> = o.as_array().unwrap().iter().map(num).collect();
        assert_eq!(
            [t.centre_raster.col, t.centre_raster.row, t.radius_cells],
            [o[0], o[1], o[3]]
        );
    }
    assert_eq!(
        (s.band.h_min_m, s.band.h_max_m),
        (num(&sc["zmin"]), num(&sc["zmax"]))
    );

    let cases = doc["cases"].as_array().unwrap();
    let rows: Vec<Vec<f64>> = cases
        .iter()
        .map(|c| {
            let r = c["r"].as_array().unwrap();
            let psi = c["psi"].as_array().unwrap();
            let phi = c["phi"].as_array().unwrap();
            (0..r.len())
                .flat_map(|j| [num(&r[j]), num(&psi[j]), num(&phi[j])])
                .collect()
        })
        .collect();
    let reports = evaluate_rows(&s, u, &rows, RowKind::DecisionVector, oracle).unwrap();
    // the streamed JSON pieces give serde's pretty-printed array, byte for byte
    assert_eq!(
        uav::scenario::report::to_json(&reports),
        serde_json::to_string_pretty(&reports).unwrap()
    );
    assert_eq!(uav::scenario::report::to_json(&[]), "[]");
    let mut infinite = 0;
    for (c, rep) in cases.iter().zip(&reports) {
        let id = c["id"].as_str().unwrap();
        let t = rep.spso.as_ref().expect("parity report");
        let cost = num(&c["cost"]);
        infinite += usize::from(cost.is_infinite());
        assert!(
            close(spso_num(&t.cost), cost, 1e-12),
            "{id}: cost {:?} vs {cost}",
            t.cost
        );
        assert!(close(t.j1, num(&c["J1"]), 1e-12), "{id}: J1");
        assert!(close(spso_num(&t.j2), num(&c["J2"]), 1e-12), "{id}: J2");
        assert!(close(t.j3, num(&c["J3"]), 1e-12), "{id}: J3");
        assert!(
            close(t.j4, num(&c["J4"]), 1e-12),
            "{id}: J4 {} vs {}",
            t.j4,
            num(&c["J4"])
        );
        assert_eq!(rep.feasible, cost.is_finite(), "{id}");
        let (xs, ys, zs) = (
            c["x"].as_array().unwrap(),
            c["y"].as_array().unwrap(),
            c["z_rel"].as_array().unwrap(),
        );
        // nodes = start, n free nodes, goal.
        assert_eq!(rep.nodes.len(), xs.len() + 2);
        for j in 0..xs.len() {
            let n = &rep.nodes[j + 1];
            assert!(
                close(n.x, num(&xs[j]), 1e-13) && close(n.y, num(&ys[j]), 1e-13),
                "{id} node {j}"
            );
            assert!(close(n.agl_m, num(&zs[j]), 1e-13), "{id} node {j} z");
        }
    }
    // The files mix feasible and colliding cases; both kinds were compared.
    assert!(infinite > 0 && infinite < cases.len());
}

#[test]
fn paper_run_1_uav1_reproduces_the_oracle() {
    check_oracle("paper-run-1", "uav1", "paper-run1-uav1.json");
}

#[test]
fn paper_run_1_uav2_reproduces_the_oracle() {
    check_oracle("paper-run-1", "uav2", "paper-run1-uav2.json");
}

#[test]
fn paper_run_3_uav1_reproduces_the_oracle() {
    check_oracle("paper-run-3", "uav1", "paper-run3-uav1.json");
}

#[test]
fn spso_scenario_reproduces_the_oracle() {
    check_oracle("spso", "uav1", "spso.json");
}
