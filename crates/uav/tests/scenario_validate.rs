//! Scenario files: every validation error names the file, the field and the value; unknown
//! fields are rejected; raster inputs are converted to the model frame (spec `uav-model.md` §1);
//! DEM files are found relative to the scenario file or through the overrides.

use std::path::Path;

use uav::scenario::{LoadOptions, Scenario, ScenarioError, ScenarioLimits};

/// A small valid scenario on a 40 × 50-cell synthetic map of 10 m cells
/// (pixel-centre extent x ∈ [5, 395] m, y ∈ [5, 495] m).
const BASE: &str = r#"
name = "small"
[terrain.synthetic]
seed = 3
rows = 50
cols = 40
cell_m = 10.0
[[threat]]
x = 200.0
y = 250.0
radius_m = 50.0
[[uav]]
id = "a"
start = { x = 20.0, y = 20.0, agl_m = 150.0 }
goal = { x = 380.0, y = 480.0, agl_m = 150.0 }
nodes = 6
"#;

fn opts() -> LoadOptions {
    LoadOptions::default()
}

fn load(text: &str) -> Result<Scenario, ScenarioError> {
    Scenario::from_toml_str_with(text, ".", &opts())
}

fn err(text: &str) -> String {
    match load(text) {
        Ok(_) => panic!("expected an error for:\n{text}"),
        Err(e) => e.to_string(),
    }
}

fn assert_has(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "message {msg:?} lacks {p:?}");
    }
}

#[test]
fn base_scenario_validates_with_defaults() {
    let s = load(BASE).unwrap();
    assert_eq!(s.name, "small");
    assert_eq!(s.uavs.len(), 1);
    assert_eq!(s.uavs[0].n_nodes, 6);
    assert_eq!(s.uavs[0].airspeed_mps, 15.0);
    assert_eq!((s.band.h_min_m, s.band.h_max_m), (100.0, 200.0));
    assert_eq!(s.separation_m, 30.0);
    assert_eq!(s.optimizer.algorithm, uav::scenario::DEFAULT_ALGORITHM);
    assert_eq!(
        s.optimizer.algorithm, "nsga3",
        "chosen by median HV, docs/results-uav.md"
    );
    assert_eq!(s.optimizer.population, 100);
    assert_eq!(s.optimizer.seed, 1);
    assert_eq!(s.vehicle.diameter_m, 1.0);
    assert!((s.vehicle.max_wind_deviation_rad - 30f64.to_radians()).abs() < 1e-15);
    assert_eq!(s.weights.b, [0.25, 0.25, 0.15, 0.15, 0.20]);
    assert_eq!((s.dem.rows(), s.dem.cols()), (50, 40));
    assert!(!s.is_geographic());
}

#[test]
fn start_or_goal_outside_the_map() {
    let m = err(&BASE.replace("goal = { x = 380.0", "goal = { x = 1000.0"));
    assert_has(
        &m,
        &[
            "<scenario text>",
            "uav[1].goal",
            "(x, y) = (1000, 480)",
            "x in [5, 395] m",
        ],
    );
    // A raster file states the range in columns and rows.
    let raster = BASE
        .replace(
            "name = \"small\"",
            "name = \"small\"\ncoordinates = \"raster\"",
        )
        .replace("radius_m = 50.0", "radius = 5")
        .replace(
            "start = { x = 20.0, y = 20.0",
            "start = { x = 0.5, y = 20.0",
        )
        .replace(
            "goal = { x = 380.0, y = 480.0",
            "goal = { x = 30.0, y = 2.0",
        );
    let m = err(&raster);
    assert_has(
        &m,
        &[
            "uav[1].start",
            "(x, y) = (0.5, 20)",
            "x (column) in [1, 40], y (row) in [1, 50]",
        ],
    );
}

#[test]
fn start_or_goal_inside_a_threat() {
    let m = err(&BASE.replace(
        "start = { x = 20.0, y = 20.0",
        "start = { x = 230.0, y = 260.0",
    ));
    assert_has(
        &m,
        &[
            "uav[1].start",
            "(x, y) = (230, 260)",
            "threat 1",
            "R + D = 51 m",
        ],
    );
    // Just outside R + D is fine.
    load(&BASE.replace(
        "start = { x = 20.0, y = 20.0",
        "start = { x = 251.5, y = 250.0",
    ))
    .unwrap();
}

#[test]
fn altitude_band_must_be_ordered() {
    let m = err(&format!(
        "{BASE}\n[altitude]\nh_min_m = 200.0\nh_max_m = 200.0\n"
    ));
    assert_has(
        &m,
        &[
            "altitude.h_min_m",
            "200 (h_max_m = 200)",
            "h_min_m < h_max_m",
        ],
    );
    let m = err(&format!("{BASE}\n[altitude]\nh_min_m = 250.0\n"));
    assert_has(&m, &["altitude.h_min_m", "250"]);
}

#[test]
fn negative_radius_and_other_negative_lengths() {
    let m = err(&BASE.replace("radius_m = 50.0", "radius_m = -5.0"));
    assert_has(&m, &["threat[1].radius_m", "-5", ">= 0"]);
    let m = err(&format!("{BASE}\n[vehicle]\nsafety_distance_m = -1.0\n"));
    assert_has(&m, &["vehicle.safety_distance_m", "-1"]);
    let m = err(&format!("{BASE}\n[vehicle]\nairspeed_mps = 0.0\n"));
    assert_has(&m, &["vehicle.airspeed_mps", "= 0", "> 0"]);
    let m = err(&BASE.replace("radius_m = 50.0", ""));
    assert_has(&m, &["threat[1].radius", "missing"]);
    let m = err(&BASE.replace("radius_m = 50.0", "radius_m = 50.0\nradius = 5.0"));
    assert_has(
        &m,
        &["threat[1].radius", "at most one of radius and radius_m"],
    );
}

#[test]
fn nan_and_infinity_are_refused() {
    let m = err(&BASE.replace("x = 200.0", "x = nan"));
    assert_has(&m, &["threat[1].x", "NaN", "finite"]);
    let m = err(&BASE.replace("agl_m = 150.0 }\ngoal", "agl_m = inf }\ngoal"));
    assert_has(&m, &["uav[1].start.agl_m", "inf", "finite"]);
    let m = err(&format!("{BASE}\n[weights]\nwind = -inf\n"));
    assert_has(&m, &["weights.wind", "-inf"]);
    let m = err(&format!("{BASE}\n[wind]\nregions_mps = [[[1.0, nan]]]\n"));
    assert_has(&m, &["wind.regions_mps[1][1]", "NaN"]);
}

#[test]
fn zero_nodes_and_start_equal_goal() {
    let m = err(&BASE.replace("nodes = 6", "nodes = 0"));
    assert_has(&m, &["uav[1].nodes", "= 0", "at least 1"]);
    let m = err(&BASE.replace(
        "goal = { x = 380.0, y = 480.0",
        "goal = { x = 20.0, y = 20.0",
    ));
    assert_has(&m, &["uav[1].goal", "(20, 20, 150) (same as the start)"]);
    // Same position at another height is a different point (a vertical take-off).
    load(&BASE.replace(
        "goal = { x = 380.0, y = 480.0, agl_m = 150.0",
        "goal = { x = 20.0, y = 20.0, agl_m = 180.0",
    ))
    .unwrap();
}

#[test]
fn unknown_algorithm_and_budget() {
    let m = err(&format!("{BASE}\n[optimizer]\nalgorithm = \"simplex\"\n"));
    assert_has(
        &m,
        &[
            "optimizer.algorithm",
            "\"simplex\"",
            &moo::algorithms::registry::names().join(", "),
        ],
    );
    let m = err(&format!("{BASE}\n[optimizer]\nalgorithm = \"nsga-2\"\n"));
    assert_has(&m, &["optimizer.algorithm", "did you mean \"nsga2\"?"]);
    // Names are case-insensitive and stored canonically.
    let s = load(&format!("{BASE}\n[optimizer]\nalgorithm = \"NSGA2\"\n")).unwrap();
    assert_eq!(s.optimizer.algorithm, "nsga2");
    let m = err(&format!(
        "{BASE}\n[optimizer]\niterations = 5\nevaluations = 500\n"
    ));
    assert_has(
        &m,
        &[
            "optimizer.evaluations",
            "at most one of iterations and evaluations",
        ],
    );
    let m = err(&format!("{BASE}\n[optimizer]\npopulation = 0\n"));
    assert_has(&m, &["optimizer.population", "0"]);
    for name in moo::algorithms::registry::names() {
        let s = load(&format!(
            "{BASE}\n[optimizer]\nalgorithm = \"{name}\"\nevaluations = 700\n"
        ))
        .unwrap();
        assert_eq!(s.optimizer.algorithm, name);
        assert_eq!(
            s.optimizer.budget,
            uav::scenario::OptimizerBudget::Evaluations(700)
        );
    }
}

#[test]
fn duplicate_uav_ids() {
    let second = "\n[[uav]]\nid = \"a\"\nstart = { x = 30.0, y = 20.0, agl_m = 150.0 }\ngoal = { x = 300.0, y = 400.0, agl_m = 150.0 }\n";
    let m = err(&format!("{BASE}{second}"));
    assert_has(&m, &["uav[2].id", "\"a\"", "uav[1] has it"]);
    let s = load(&format!("{BASE}{}", second.replace("\"a\"", "\"b\""))).unwrap();
    assert_eq!(
        s.uavs.iter().map(|u| u.id.as_str()).collect::<Vec<_>>(),
        ["a", "b"]
    );
    assert_eq!(s.uav("b").unwrap().n_nodes, 12);
    let m = s.uav("zz").unwrap_err().to_string();
    assert_has(&m, &["zz", "a, b"]);
    let m = err(&BASE[..BASE.find("[[uav]]").unwrap()]);
    assert_has(&m, &["field `uav`", "at least one [[uav]]"]);
}

#[test]
fn missing_dem_file_says_how_to_supply_it() {
    let text = BASE.replace(
        "[terrain.synthetic]\nseed = 3\nrows = 50\ncols = 40\ncell_m = 10.0",
        "[terrain]\ndem = \"no-such-dir/ChrismasTerrain.tif\"",
    );
    let dir = tempfile::tempdir().unwrap();
    let m = Scenario::from_toml_str_with(&text, dir.path(), &opts())
        .unwrap_err()
        .to_string();
    assert_has(
        &m,
        &[
            "terrain file `no-such-dir/ChrismasTerrain.tif` not found",
            "--dem PATH/TO/ChrismasTerrain.tif",
            "FIREPATH_DEM=PATH/TO/ChrismasTerrain.tif",
        ],
    );
    assert!(
        m.contains(&dir.path().join("no-such-dir").display().to_string()),
        "{m}"
    );
    // An environment DEM that does not exist is named as such.
    let o = LoadOptions {
        env_dem: Some("/nonexistent/x.tif".into()),
        ..opts()
    };
    let m = Scenario::from_toml_str_with(&text, dir.path(), &o)
        .unwrap_err()
        .to_string();
    assert_has(&m, &["/nonexistent/x.tif (from FIREPATH_DEM)"]);
}

#[test]
fn oversized_inputs_are_refused_before_allocation() {
    let m = err(&BASE.replace("nodes = 6", "nodes = 1000000000"));
    assert_has(
        &m,
        &[
            "uav[1].nodes",
            "1000000000",
            "limit of 1000",
            "`nodes_per_uav`",
        ],
    );
    let m = err(&BASE.replace("rows = 50\ncols = 40", "rows = 100000\ncols = 100000"));
    assert_has(
        &m,
        &["terrain.synthetic", "10000000000", "`synthetic_cells`"],
    );
    let many: String = (0..101)
        .map(|i| format!("\n[[uav]]\nid = \"u{i}\"\nstart = {{ x = 20.0, y = 20.0, agl_m = 150.0 }}\ngoal = {{ x = 380.0, y = 480.0, agl_m = 150.0 }}\n"))
        .collect();
    let text = format!("{}{many}", &BASE[..BASE.find("[[uav]]").unwrap()]);
    let m = err(&text);
    assert_has(&m, &["101", "limit of 100", "--limit uavs=N"]);
    // The limits are overridable.
    let o = LoadOptions {
        limits: ScenarioLimits {
            max_uavs: 200,
            ..ScenarioLimits::default()
        },
        ..opts()
    };
    assert_eq!(
        Scenario::from_toml_str_with(&text, ".", &o)
            .unwrap()
            .uavs
            .len(),
        101
    );
    let o = LoadOptions {
        limits: ScenarioLimits {
            max_nodes_per_uav: 5,
            ..ScenarioLimits::default()
        },
        ..opts()
    };
    let m = Scenario::from_toml_str_with(BASE, ".", &o)
        .unwrap_err()
        .to_string();
    assert_has(&m, &["uav[1].nodes", "= 6", "limit of 5"]);
    let m = err(&BASE.replace("[[uav]]", "[optimizer]\npopulation = 1000000000\n\n[[uav]]"));
    assert_has(
        &m,
        &[
            "optimizer.population",
            "1000000000",
            "limit of 100000",
            "`population`",
        ],
    );
}

#[test]
fn unknown_fields_are_rejected_everywhere() {
    let cases = [
        ("colour = \"red\"\n", "colour"),
        ("[vehicle]\nwingspan_m = 2.0\n", "wingspan_m"),
        ("[altitude]\nhmin = 1.0\n", "hmin"),
        ("[optimizer]\ngenerations = 5\n", "generations"),
        ("[weights]\nlenght = 0.2\n", "lenght"),
        ("[wind]\nregions = []\n", "regions"),
    ];
    for (extra, field) in cases {
        // Top-level keys must precede the tables.
        let text = if extra.starts_with('[') {
            format!("{BASE}\n{extra}")
        } else {
            format!("{extra}{BASE}")
        };
        let m = err(&text);
        assert_has(&m, &["unknown field", field]);
    }
    let m = err(&BASE.replace("nodes = 6", "nodes = 6\nspeed = 3.0"));
    assert_has(&m, &["unknown field", "speed"]);
    let m = err(&BASE.replace("cell_m = 10.0", "cell_m = 10.0\nbumps = 3"));
    assert_has(&m, &["unknown field", "bumps"]);
    let m = err(&BASE.replace("radius_m = 50.0", "radius_m = 50.0\nr = 1"));
    assert_has(&m, &["unknown field", "r"]);
    let m = err(&BASE.replace("agl_m = 150.0 }\ngoal", "agl_m = 150.0, z = 3 }\ngoal"));
    assert_has(&m, &["unknown field", "z"]);
    let m = err(&BASE.replace(
        "cell_m = 10.0",
        "cell_m = 10.0\norigin = { lat_deg = 1.0, lon_deg = 2.0, lat = 3.0 }",
    ));
    assert_has(&m, &["terrain.synthetic.origin", "unknown field `lat`"]);
    let m = err(&format!("cost_model = \"spso\"\n{BASE}"));
    assert_has(&m, &["cost_model", "spso-parity"]);
}

#[test]
fn raster_coordinates_convert_to_the_model_frame() {
    // 50 rows x 40 cols of 10 m: column c, row r (1-based, row 1 north) has its centre at
    // x = (c - 0.5)·10, y = (50 - r + 0.5)·10.
    let text = r#"
coordinates = "raster"
[terrain.synthetic]
rows = 50
cols = 40
cell_m = 10.0
[[threat]]
x = 20
y = 25
radius = 3
[vehicle]
separation = 2.5
[[uav]]
id = "a"
start = { x = 1, y = 50, agl_m = 120.0 }
goal = { x = 40, y = 1, agl_m = 130.0 }
"#;
    let s = load(text).unwrap();
    let u = &s.uavs[0];
    assert_eq!((u.start.local.x_m, u.start.local.y_m), (5.0, 5.0));
    assert_eq!((u.goal.local.x_m, u.goal.local.y_m), (395.0, 495.0));
    assert_eq!((u.start.raster.col, u.start.raster.row), (1.0, 50.0));
    assert_eq!((u.start.agl_m, u.goal.agl_m), (120.0, 130.0));
    let t = &s.threats[0];
    assert_eq!((t.centre.x_m, t.centre.y_m), (195.0, 255.0));
    assert_eq!((t.radius_m, t.radius_cells), (30.0, 3.0));
    assert_eq!((s.separation_m, s.separation_cells), (25.0, 2.5));
    // The same scenario in metres gives the same model frame, and raster positions back.
    let metres = text
        .replace("coordinates = \"raster\"", "")
        .replace(
            "x = 20\ny = 25\nradius = 3",
            "x = 195.0\ny = 255.0\nradius_m = 30.0",
        )
        .replace("separation = 2.5", "separation_m = 25.0")
        .replace("{ x = 1, y = 50,", "{ x = 5.0, y = 5.0,")
        .replace("{ x = 40, y = 1,", "{ x = 395.0, y = 495.0,");
    let m = load(&metres).unwrap();
    assert_eq!(m.uavs[0].start.local, u.start.local);
    assert_eq!(m.uavs[0].goal.raster, u.goal.raster);
    assert_eq!(m.threats[0].centre_raster, t.centre_raster);
    assert_eq!(m.threats[0].radius_cells, 3.0);
    // The model configuration takes the frame of the cost model.
    let firepath = s.path_config(u, Vec::new());
    assert_eq!((firepath.start.x, firepath.start.y), (5.0, 5.0));
    assert_eq!(firepath.threats[0].radius_m, 30.0);
    assert_eq!(firepath.separation_m, 25.0);
    let parity = s
        .clone()
        .with_cost_model(uav::CostModel::SpsoParity)
        .path_config(u, Vec::new());
    assert_eq!((parity.start.x, parity.start.y), (1.0, 50.0));
    assert_eq!(
        (
            parity.threats[0].x,
            parity.threats[0].y,
            parity.threats[0].radius_m
        ),
        (20.0, 25.0, 3.0)
    );
    assert_eq!(parity.separation_m, 2.5);
    assert_eq!(parity.n_nodes, 12);
}

#[test]
fn terrain_source_rules() {
    let both = BASE.replace(
        "[terrain.synthetic]",
        "[terrain]\ndem = \"x.tif\"\n[terrain.synthetic]",
    );
    assert_has(&err(&both), &["field `terrain`", "exactly one of"]);
    let neither = BASE.replace(
        "[terrain.synthetic]\nseed = 3\nrows = 50\ncols = 40\ncell_m = 10.0",
        "[terrain]\ncell_size_m = 2.0",
    );
    assert_has(&err(&neither), &["neither dem nor"]);
    let m = err(&BASE.replace(
        "cell_m = 10.0",
        "cell_m = 10.0\norigin = { lat_deg = 95.0, lon_deg = 0.0 }",
    ));
    assert_has(&m, &["terrain.synthetic.origin.lat_deg", "95"]);
    let geo = load(&BASE.replace(
        "cell_m = 10.0",
        "cell_m = 10.0\norigin = { lat_deg = -37.49, lon_deg = 145.26 }",
    ))
    .unwrap();
    assert!(geo.is_geographic());
    let sw = geo
        .dem
        .to_wgs84(terrain::LocalPoint::new(0.0, 0.0))
        .unwrap();
    assert!(
        (sw.lat_deg + 37.49).abs() < 1e-9 && (sw.lon_deg - 145.26).abs() < 1e-9,
        "{sw:?}"
    );
    let m = err(&format!(
        "{BASE}\n[wind]\nregions_mps = [[[1.0, 0.0], [2.0, 0.0]], [[1.0, 0.0]]]\n"
    ));
    assert_has(&m, &["wind.regions_mps[2]", "1 regions", "2 regions"]);
    let s = load(&format!(
        "{BASE}\n[wind]\nregions_mps = [[[1.0, 0.5], [2.0, 0.0]], [[-1.0, 3.0], [0.0, 0.0]]]\n"
    ))
    .unwrap();
    assert_eq!((s.wind.rows, s.wind.cols), (2, 2));
    assert_eq!(s.wind.get(1, 0).unwrap().north_mps, 3.0);
}

fn write_asc(path: &Path, rows: usize, cols: usize, cell: f64) {
    let mut s = format!("ncols {cols}\nnrows {rows}\nxllcorner 0\nyllcorner 0\ncellsize {cell}\nNODATA_value -9999\n");
    for r in 0..rows {
        let line: Vec<String> = (0..cols).map(|c| format!("{}", 50 + r + c)).collect();
        s.push_str(&line.join(" "));
        s.push('\n');
    }
    std::fs::write(path, s).unwrap();
}

#[test]
fn dem_files_resolve_relative_to_the_scenario_and_through_overrides() {
    let dir = tempfile::tempdir().unwrap();
    let sub = dir.path().join("maps");
    std::fs::create_dir(&sub).unwrap();
    write_asc(&sub.join("hills.asc"), 50, 40, 10.0);
    write_asc(&dir.path().join("other.asc"), 60, 60, 10.0);
    let text = BASE.replace(
        "[terrain.synthetic]\nseed = 3\nrows = 50\ncols = 40\ncell_m = 10.0",
        "[terrain]\ndem = \"maps/hills.asc\"",
    );
    let file = dir.path().join("mission.toml");
    std::fs::write(&file, &text).unwrap();
    let s = Scenario::load_with(&file, &opts()).unwrap();
    assert_eq!(s.name, "small");
    assert_eq!((s.dem.rows(), s.dem.cols()), (50, 40));
    assert_eq!(
        s.terrain_source,
        uav::scenario::TerrainSource::File(sub.join("hills.asc"))
    );
    // --dem wins over the file's DEM and over FIREPATH_DEM.
    let o = LoadOptions {
        env_dem: Some(sub.join("hills.asc")),
        ..opts().with_dem(dir.path().join("other.asc"))
    };
    assert_eq!(Scenario::load_with(&file, &o).unwrap().dem.rows(), 60);
    // FIREPATH_DEM replaces a DEM file…
    let o = LoadOptions {
        env_dem: Some(dir.path().join("other.asc")),
        ..opts()
    };
    assert_eq!(Scenario::load_with(&file, &o).unwrap().dem.rows(), 60);
    // …but not a synthetic terrain; --dem replaces both.
    assert_eq!(
        Scenario::from_toml_str_with(BASE, ".", &o)
            .unwrap()
            .dem
            .rows(),
        50
    );
    let o = opts().with_dem(dir.path().join("other.asc"));
    assert_eq!(
        Scenario::from_toml_str_with(BASE, ".", &o)
            .unwrap()
            .dem
            .rows(),
        60
    );
    // cell_size_m overrides the file's cell size.
    let scaled = text.replace(
        "dem = \"maps/hills.asc\"",
        "dem = \"maps/hills.asc\"\ncell_size_m = 20.0",
    );
    let s = Scenario::from_toml_str_with(&scaled, dir.path(), &opts()).unwrap();
    assert_eq!(s.dem.cell_width_m(), 20.0);
    // A file without a name takes its stem.
    let unnamed = dir.path().join("ridge-run.toml");
    std::fs::write(&unnamed, text.replace("name = \"small\"", "")).unwrap();
    assert_eq!(
        Scenario::load_with(&unnamed, &opts()).unwrap().name,
        "ridge-run"
    );
    // resolve: a path, else a bundled name, else a clear error.
    assert_eq!(
        Scenario::resolve_with(file.to_str().unwrap(), &opts())
            .unwrap()
            .name,
        "small"
    );
    let m = Scenario::resolve_with("no-such-scenario", &opts())
        .unwrap_err()
        .to_string();
    assert_has(
        &m,
        &[
            "unknown scenario `no-such-scenario`",
            "default, paper-run-1",
        ],
    );
    let m = Scenario::load_with(dir.path().join("absent.toml"), &opts())
        .unwrap_err()
        .to_string();
    assert_has(&m, &["absent.toml", "does not exist"]);
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]
    /// Raster → model frame → raster is the identity (up to rounding) for any cell size.
    #[test]
    fn raster_and_model_frames_round_trip(
        col in 1.0f64..500.0, row in 1.0f64..400.0, cw in 0.5f64..30.0, ch in 0.5f64..30.0,
    ) {
        let dem = terrain::Dem::new(400, 500, cw, ch, vec![0.0; 400 * 500], None).unwrap();
        let r = uav::scenario::RasterPos { col, row };
        let p = r.to_local(&dem);
        proptest::prop_assert!((p.x_m - (col - 0.5) * cw).abs() < 1e-9);
        proptest::prop_assert!((p.y_m - (400.0 - row + 0.5) * ch).abs() < 1e-9);
        let back = uav::scenario::RasterPos::from_local(p, &dem);
        proptest::prop_assert!((back.col - col).abs() < 1e-9 && (back.row - row).abs() < 1e-9);
    }
}

#[test]
fn the_dem_file_is_read_under_the_scenario_raster_limits() {
    let dir = tempfile::tempdir().unwrap();
    let mut grid = String::from(
        "ncols 40\nnrows 50\nxllcorner 0\nyllcorner 0\ncellsize 10\nNODATA_value -9999\n",
    );
    for _ in 0..50 {
        grid.push_str(&"100 ".repeat(40));
        grid.push('\n');
    }
    std::fs::write(dir.path().join("small.asc"), grid).unwrap();
    let start = BASE.find("[terrain").unwrap();
    let end = BASE.find("[[threat]]").unwrap();
    let text = format!(
        "{}[terrain]\ndem = \"small.asc\"\n{}",
        &BASE[..start],
        &BASE[end..]
    );
    assert!(Scenario::from_toml_str_with(&text, dir.path(), &opts()).is_ok());
    let tight = LoadOptions {
        limits: ScenarioLimits {
            raster: terrain::ReadLimits {
                max_side: 100_000,
                max_cells: 1000,
            },
            ..ScenarioLimits::default()
        },
        ..opts()
    };
    let m = Scenario::from_toml_str_with(&text, dir.path(), &tight)
        .unwrap_err()
        .to_string();
    assert_has(
        &m,
        &[
            "small.asc",
            "40 columns x 50 rows",
            "1000 cells",
            "`raster_cells`",
        ],
    );
}

#[test]
fn huge_numbers_are_refused_naming_the_field_in_exponent_form() {
    for (from, to, expected) in [
        (
            "agl_m = 150.0 }\ngoal",
            "agl_m = 1e308 }\ngoal",
            "field `uav[1].start.agl_m` = 1e308: expected a number within ±1e9",
        ),
        (
            "radius_m = 50.0",
            "radius_m = 2e9",
            "field `threat[1].radius_m` = 2000000000: expected a number within ±1e9",
        ),
        (
            "cell_m = 10.0",
            "cell_m = 1e300",
            "field `terrain.synthetic.cell_m` = 1e300: expected a number within ±1e9",
        ),
        (
            "nodes = 6",
            "nodes = 6\nairspeed_mps = -1e200",
            "field `uav[1].airspeed_mps` = -1e200: expected a finite number > 0",
        ),
    ] {
        assert!(BASE.contains(from), "{from}");
        let m = err(&BASE.replacen(from, to, 1));
        assert!(m.contains(expected), "{m}\nlacks {expected}");
    }
}

/// UAV ids become file names: one rule (`outfile::check_name`), checked at load, naming the
/// field; ids equal ignoring case collide (issue #15, class 1).
#[test]
fn uav_ids_that_cannot_be_file_names_are_refused_at_load() {
    let with_id = |id: &str| BASE.replace("id = \"a\"", &format!("id = {id}"));
    let long = format!("\"{}\"", "x".repeat(65));
    let cases: [(&str, &str); 8] = [
        ("\"../../etc\"", "starts with `.`"),
        ("\"..\"", "starts with `.`"),
        ("\"/abs\"", "character 1 is /"),
        ("\"a/b\"", "character 2 is /"),
        ("\"a\\u0000\"", "character 2 is \\u{0}"),
        ("\"flügel\"", "character 3 is \\u{fc}"),
        ("\"two words\"", "character 4 is  "),
        (&long, "65 characters"),
    ];
    for (id, why) in cases {
        let m = err(&with_id(id));
        assert_has(
            &m,
            &["<scenario text>", "uav[1].id", why, "usable as a file name"],
        );
    }
    let m = err(&with_id("\"\""));
    assert_has(&m, &["uav[1].id", "it is empty"]);
    let second = "\n[[uav]]\nid = \"A\"\nstart = { x = 30.0, y = 20.0, agl_m = 150.0 }\ngoal = { x = 300.0, y = 400.0, agl_m = 150.0 }\n";
    let m = err(&format!("{BASE}{second}"));
    assert_has(&m, &["uav[2].id", "\"A\"", "uav[1]'s \"a\"", "letter case"]);
    assert!(load(&with_id("\"Uav-7.b_c\"")).is_ok());
}

/// Implausible but legal settings load, with one warning each naming the field (issue #15,
/// class 7); an ordinary scenario has none.
#[test]
fn implausible_settings_load_with_one_warning_each() {
    assert!(load(BASE).unwrap().warnings.is_empty());
    let high = format!("{BASE}[altitude]\nh_min_m = 9000.0\nh_max_m = 12000.0\n");
    let w = load(&high).unwrap().warnings;
    assert_eq!(w.len(), 1, "{w:?}");
    assert_has(
        &w[0],
        &["<scenario text>", "altitude.h_max_m", "12000", "10 km"],
    );
    let windy = format!("{BASE}[wind]\nregions_mps = [[[3.0, 0.0], [12.0, -16.0]]]\n");
    let w = load(&windy).unwrap().warnings;
    assert_eq!(w.len(), 1, "{w:?}");
    assert_has(
        &w[0],
        &[
            "wind.regions_mps[1][2]",
            "= 20 m/s",
            "uav[1] (`a`)",
            "airspeed 15 m/s",
        ],
    );
    let twin = "\n[[uav]]\nid = \"b\"\nstart = { x = 20.0, y = 20.0, agl_m = 150.0 }\ngoal = { x = 380.0, y = 480.0, agl_m = 150.0 }\n";
    let w = load(&format!("{BASE}{twin}")).unwrap().warnings;
    assert_eq!(w.len(), 1, "{w:?}");
    assert_has(
        &w[0],
        &["uav[2] (`b`)", "same start and goal as uav[1] (`a`)"],
    );
}
