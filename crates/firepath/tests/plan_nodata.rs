//! `firepath plan` on DEMs with NoData (issue 16 item 2): a LiDAR-like tile with an interior
//! void (a lake) plans out of the box (default rule `fill`), writes mission files and notes how
//! many cells were filled; `--nodata error` refuses in one line naming the DEM and where its
//! path and the rule came from; `--band N` picks the band of a multi-band DEM.

mod common;
use common::{assert_error, firepath_in, ok, p};

fn lake_scenario(dir: &std::path::Path) -> std::path::PathBuf {
    let dem = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../terrain/tests/data/gdal/utm33n_lake.tif")
        .canonicalize()
        .unwrap();
    let text = format!(
        r#"name = "lake"
cost_model = "firepath"
coordinates = "metres"

[terrain]
dem = "{}"

[altitude]
h_min_m = 50.0
h_max_m = 150.0
min_clearance_m = 10.0

[[uav]]
id = "uav1"
start = {{ x = 100.0, y = 100.0, agl_m = 80.0 }}
goal = {{ x = 1100.0, y = 800.0, agl_m = 80.0 }}
nodes = 6

[optimizer]
algorithm = "pvde-mojs"
population = 20
iterations = 5
seed = 1
"#,
        dem.display()
    );
    let path = dir.join("lake.toml");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn a_dem_with_a_lake_plans_by_default_and_says_what_was_filled() {
    let tmp = tempfile::tempdir().unwrap();
    let scenario = lake_scenario(tmp.path());
    let run = ok(firepath_in(
        tmp.path(),
        &["plan", p(&scenario), "--out", "out"],
    ));
    assert!(
        run.stdout
            .contains("terrain NoData (rule fill): 30 NoData cells in 1 void(s): 30 filled"),
        "{}",
        run.stdout
    );
    let out = tmp.path().join("out");
    assert!(out.join("mission.geojson").is_file());
    assert!(out.join("uav1").is_dir());
}

#[test]
fn nodata_error_names_the_dem_and_the_sources() {
    let tmp = tempfile::tempdir().unwrap();
    let scenario = lake_scenario(tmp.path());
    let run = firepath_in(
        tmp.path(),
        &["plan", p(&scenario), "--nodata", "error", "--out", "out"],
    );
    assert_error(
        &run,
        &[
            "utm33n_lake.tif (from [terrain] dem)",
            "NoData rule from --nodata",
            "30 NoData cells in 1 void(s), the first at row 10, col 12",
        ],
    );
    let run = firepath_in(tmp.path(), &["plan", p(&scenario), "--nodata", "nofly"]);
    // clap's usage error (exit 2) names the value and the accepted ones.
    assert_eq!(run.code, 2);
    assert!(
        run.stderr
            .contains("\"nofly\"; expected \"no-fly\", \"fill\" or \"error\""),
        "{}",
        run.stderr
    );
}

#[test]
fn plan_reads_the_band_asked_for() {
    let tmp = tempfile::tempdir().unwrap();
    let scenario = lake_scenario(tmp.path());
    let dem = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../terrain/tests/data/gdal/fmt_two_bands_pixel.tif");
    let ground = |band: &str, out: &str| {
        ok(firepath_in(
            tmp.path(),
            &[
                "plan",
                p(&scenario),
                "--dem",
                p(&dem),
                "--band",
                band,
                "--out",
                out,
            ],
        ));
        let text = std::fs::read_to_string(tmp.path().join(out).join("uav1/paths.csv")).unwrap();
        let row: Vec<&str> = text.lines().nth(1).unwrap().split(',').collect();
        row[5].parse::<f64>().unwrap()
    };
    // Band 2 is band 1 + 1000 m (in f32); the start's ground height says which band was read.
    let (g1, g2) = (ground("1", "b1"), ground("2", "b2"));
    assert!((g2 - g1 - 1000.0).abs() < 1e-3, "{g1} {g2}");
    let run = firepath_in(
        tmp.path(),
        &["plan", p(&scenario), "--dem", p(&dem), "--band", "3"],
    );
    assert_error(&run, &["fmt_two_bands_pixel.tif", "the file has 2 band(s)"]);
}

/// A `gdalwarp` output (UTM 33N reprojected to EPSG:3035, 186 NoData cells in wedges along its
/// edges) plans end to end under revision 2 (edge voids stay no-fly: the `void` group) and
/// writes mission files whose start and goal match PROJ's lat/lon for those raster positions
/// (`reference.json`, made by GDAL 3.6 / PROJ 9.1 with `make.sh`) within 1 mm.
#[test]
fn a_gdalwarp_dem_with_nodata_edges_plans_and_its_mission_matches_proj() {
    let data = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../terrain/tests/data/gdal");
    let dem = data.join("laea_warped_edges.tif").canonicalize().unwrap();
    let tmp = tempfile::tempdir().unwrap();
    // Start at the pixel corner (col 20, row 15) and goal at (col 7.25, row 22.75) of the
    // 42 x 33 grid of 30 m cells: model-frame x = 30·col, y = 30·(33 − row).
    let text = format!(
        r#"name = "warped"
[terrain]
dem = "{}"

[altitude]
h_min_m = 50.0
h_max_m = 150.0

[[uav]]
id = "uav1"
start = {{ x = 600.0, y = 540.0, agl_m = 80.0 }}
goal = {{ x = 217.5, y = 307.5, agl_m = 80.0 }}
nodes = 6

[optimizer]
population = 20
iterations = 5
"#,
        dem.display()
    );
    let scenario = tmp.path().join("warped.toml");
    std::fs::write(&scenario, text).unwrap();
    let run = ok(firepath_in(
        tmp.path(),
        &["plan", p(&scenario), "--out", "out", "--allow-infeasible"],
    ));
    assert!(
        run.stdout.contains("186 no-fly"),
        "the edge wedges stay no-fly: {}",
        run.stdout
    );
    let reference: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(data.join("reference.json")).unwrap())
            .unwrap();
    let proj = |col: f64, row: f64| {
        let pts = reference["files"]["laea_warped_edges.tif"]["points"]
            .as_array()
            .unwrap();
        let q = pts
            .iter()
            .find(|q| q["col"].as_f64() == Some(col) && q["row"].as_f64() == Some(row))
            .unwrap();
        (
            q["lat_deg"].as_f64().unwrap(),
            q["lon_deg"].as_f64().unwrap(),
        )
    };
    let plan: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(tmp.path().join("out/uav1/uav1.plan")).unwrap(),
    )
    .unwrap();
    let items = plan["mission"]["items"].as_array().unwrap();
    let at = |it: &serde_json::Value| {
        let p = it["params"].as_array().unwrap();
        (p[4].as_f64().unwrap(), p[5].as_f64().unwrap())
    };
    // 1 mm ≈ 9e-9° of latitude, 1.3e-8° of longitude at 47°N.
    for ((lat, lon), (want_lat, want_lon)) in [
        (at(&items[0]), proj(20.0, 15.0)),
        // The goal: the last waypoint (a return-to-launch item follows it).
        (
            at(items.iter().rev().find(|i| i["command"] == 16).unwrap()),
            proj(7.25, 22.75),
        ),
    ] {
        let north_m = (lat - want_lat).abs() * 111_200.0;
        let east_m = (lon - want_lon).abs() * 111_200.0 * want_lat.to_radians().cos();
        assert!(
            north_m < 1e-3 && east_m < 1e-3,
            "{lat} {lon} vs PROJ {want_lat} {want_lon}"
        );
    }
}
