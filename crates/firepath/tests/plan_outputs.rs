//! End-to-end tests of `firepath plan` on the built binary (issue #7): the no-argument plan of
//! the bundled `default` scenario writes every expected file, and the files agree with the
//! libraries (objectives re-evaluated through `uav`, positions through the DEM's
//! georeference, missions parsed back with `mission`'s readers); results do not depend on the
//! thread count; a rerun from run.json's settings reproduces front.csv byte for byte.

use std::path::{Path, PathBuf};

use moo::Problem as _;
use serde_json::Value;
use terrain::LocalPoint;
use uav::scenario::{LoadOptions, Scenario};

mod common;

use common::{firepath_in, ok};

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn json(p: &Path) -> Value {
    serde_json::from_str(&read(p)).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// CSV header and rows, every row checked to have the header's width.
fn csv(p: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = read(p);
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let rows: Vec<Vec<String>> = lines
        .map(|l| l.split(',').map(String::from).collect::<Vec<_>>())
        .collect();
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), header.len(), "{} line {}", p.display(), i + 2);
    }
    (header, rows)
}

fn f(s: &str) -> f64 {
    s.parse().unwrap_or_else(|e| panic!("`{s}`: {e}"))
}

fn default_scenario() -> Scenario {
    Scenario::bundled_with("default", &LoadOptions::default()).unwrap()
}

/// The one folder `firepath-out/default-<timestamp>` a no-argument run leaves in `cwd`.
fn only_default_dir(cwd: &Path) -> PathBuf {
    let dirs: Vec<PathBuf> = std::fs::read_dir(cwd.join("firepath-out"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    assert_eq!(dirs.len(), 1, "{dirs:?}");
    let name = dirs[0].file_name().unwrap().to_str().unwrap().to_string();
    let stamp = name.strip_prefix("default-").expect("default-<timestamp>");
    // 20261213T231500Z
    assert_eq!(stamp.len(), 16, "{stamp}");
    assert!(
        stamp.ends_with('Z') && stamp.as_bytes()[8] == b'T',
        "{stamp}"
    );
    assert!(stamp[..8]
        .chars()
        .chain(stamp[9..15].chars())
        .all(|c| c.is_ascii_digit()));
    dirs[0].clone()
}

#[test]
fn no_argument_plan_writes_every_file_consistent_with_the_libraries() {
    let tmp = tempfile::tempdir().unwrap();
    let run = ok(firepath_in(tmp.path(), &["plan"]));
    let out = only_default_dir(tmp.path());
    assert!(
        run.stdout.contains("uav1") && run.stdout.contains("uav2"),
        "{}",
        run.stdout
    );
    assert!(
        run.stdout.contains("F1_length_m"),
        "summary table: {}",
        run.stdout
    );

    let scenario = default_scenario();
    let manifest = json(&out.join("run.json"));
    assert_eq!(manifest["settings"]["scenario"], "default");
    assert_eq!(manifest["settings"]["population"], 100);
    assert_eq!(manifest["settings"]["iterations"], 50);
    assert_eq!(manifest["scenario"]["name"], "default");
    assert_eq!(manifest["geographic"], true);
    for f in manifest["files"].as_array().unwrap() {
        let p = out.join(f.as_str().unwrap());
        assert!(
            p.is_file(),
            "run.json lists {} but it is missing",
            p.display()
        );
    }
    for rel in [
        "mission.kml",
        "mission.geojson",
        "report.html",
        "convergence.csv",
        "figures/3d.svg",
        "figures/top.svg",
        "figures/side.svg",
        "figures/convergence.svg",
    ] {
        assert!(out.join(rel).is_file(), "{rel} missing");
    }
    let kml = read(&out.join("mission.kml"));
    assert!(kml.contains("<kml") && kml.contains("uav1") && kml.contains("uav2"));

    // The geographic area of the scenario, from the DEM's own georeference.
    let ext = scenario.dem.extent_m();
    let corners: Vec<terrain::LatLon> = [ext.min, ext.max]
        .iter()
        .map(|p| scenario.dem.to_wgs84(*p).unwrap())
        .collect();
    let (lat_lo, lat_hi) = (
        corners[0].lat_deg.min(corners[1].lat_deg),
        corners[0].lat_deg.max(corners[1].lat_deg),
    );
    let (lon_lo, lon_hi) = (
        corners[0].lon_deg.min(corners[1].lon_deg),
        corners[0].lon_deg.max(corners[1].lon_deg),
    );
    let inside = |lat: f64, lon: f64| {
        (lat_lo - 1e-9..=lat_hi + 1e-9).contains(&lat)
            && (lon_lo - 1e-9..=lon_hi + 1e-9).contains(&lon)
    };
    let geo = json(&out.join("mission.geojson"));
    let mut coords = 0;
    let mut stack = vec![&geo];
    while let Some(v) = stack.pop() {
        match v {
            Value::Object(m) => {
                if let Some(Value::Array(c)) = m.get("coordinates") {
                    let mut s: Vec<&Value> = c.iter().collect();
                    while let Some(x) = s.pop() {
                        let a = x.as_array().unwrap();
                        if a[0].is_number() {
                            let (lon, lat) = (a[0].as_f64().unwrap(), a[1].as_f64().unwrap());
                            // Threat circles may reach a little past the map edge.
                            assert!(
                                (lat_lo - 0.01..=lat_hi + 0.01).contains(&lat)
                                    && (lon_lo - 0.01..=lon_hi + 0.01).contains(&lon),
                                "({lat}, {lon}) outside the scenario's area"
                            );
                            coords += 1;
                        } else {
                            s.extend(a.iter());
                        }
                    }
                }
                stack.extend(m.values());
            }
            Value::Array(a) => stack.extend(a.iter()),
            _ => {}
        }
    }
    assert!(coords > 20, "{coords} coordinates in the GeoJSON");

    for (k, uav) in scenario.uavs.iter().enumerate() {
        let dir = out.join(&uav.id);
        let (header, rows) = csv(&dir.join("front.csv"));
        assert_eq!(
            header,
            [
                "member",
                "F1_length_m",
                "F2_threat_m",
                "F3_altitude_m",
                "F4_smoothness_rad",
                "F5_wind_deviation_rad",
                "scalar_cost",
                "violation",
                "feasible",
                "chosen"
            ]
        );
        assert!(!rows.is_empty());
        assert_eq!(
            rows.iter().filter(|r| r[9] == "1").count(),
            1,
            "one chosen member"
        );
        let (pheader, prow) = csv(&dir.join("paths.csv"));
        assert_eq!(
            pheader,
            [
                "member", "node", "x_m", "y_m", "agl_m", "ground_m", "z_amsl_m", "t_s", "lat_deg",
                "lon_deg"
            ]
        );
        // start + 12 free nodes + goal per member
        assert_eq!(prow.len(), rows.len() * (uav.n_nodes + 2));
        for r in &prow {
            assert!(inside(f(&r[8]), f(&r[9])), "paths.csv {r:?}");
            let ground = scenario
                .dem
                .sample_bilinear(LocalPoint::new(f(&r[2]), f(&r[3])))
                .unwrap();
            assert!((ground - f(&r[5])).abs() < 1e-6, "{r:?} vs DEM {ground}");
            assert!(
                (f(&r[6]) - (f(&r[5]) + f(&r[4]))).abs() < 1e-6,
                "AMSL = ground + AGL: {r:?}"
            );
        }

        let chosen = json(&dir.join("chosen.json"));
        let idx = chosen["chosen_index"].as_u64().unwrap() as usize;
        assert_eq!(rows[idx][9], "1");
        assert_eq!(chosen["uav"], uav.id.as_str());
        let x: Vec<f64> = chosen["decision_vector"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let nodes = chosen["nodes"].as_array().unwrap();
        // the flown nodes: start, free nodes and goal, coincident ones merged (spec §3a)
        assert!(
            (2..=uav.n_nodes + 2).contains(&nodes.len()),
            "{} nodes",
            nodes.len()
        );
        for n in nodes {
            assert!(inside(
                n["lat_deg"].as_f64().unwrap(),
                n["lon_deg"].as_f64().unwrap()
            ));
        }
        if k == 0 {
            // The first UAV has no earlier path: its problem is rebuilt here independently.
            let problem = uav::scenario::report::problem_for(&scenario, uav).unwrap();
            assert_eq!(x.len(), problem.n_var());
            let e = problem.evaluate_detailed(&x);
            assert_eq!(nodes.len(), e.flown.len());
            for (name, v) in e.objective_names.iter().zip(&e.objectives) {
                assert_eq!(chosen["objectives"][*name].as_f64().unwrap(), *v, "{name}");
            }
            // front.csv lists the member chosen; chosen.json the path flown, refined from it
            // (`--refine`, default on): the member's scalar cost is the "before".
            match chosen.get("refinement") {
                None => {
                    for (c, v) in e.objectives.iter().enumerate() {
                        assert_eq!(f(&rows[idx][c + 1]), *v);
                    }
                }
                Some(r) => {
                    assert_eq!(f(&rows[idx][6]), r["scalar_cost_before"].as_f64().unwrap());
                    assert_eq!(e.scalar_cost, r["scalar_cost_after"].as_f64().unwrap());
                    assert!(e.scalar_cost <= f(&rows[idx][6]) || e.violation < f(&rows[idx][7]));
                }
            }
            assert_eq!(chosen["violation"].as_f64().unwrap(), e.violation);
            assert_eq!(chosen["feasible"].as_bool().unwrap(), e.is_feasible());
            assert_eq!(
                chosen["min_clearance_m"].as_f64().unwrap(),
                e.min_clearance_m
            );
        }

        // An infeasible chosen path gets no flight plan (a ground station would fly it as
        // given); until seeding lands the default budget may end infeasible (issue #11).
        let chosen_feasible = json(&dir.join("chosen.json"))["feasible"]
            .as_bool()
            .unwrap();
        if !chosen_feasible {
            assert!(!dir.join(format!("{}.plan", uav.id)).exists());
            assert!(!dir.join(format!("{}.waypoints", uav.id)).exists());
            continue;
        }
        let plan_text = read(&dir.join(format!("{}.plan", uav.id)));
        let plan = mission::qgc_plan::parse_qgc_plan(&plan_text, "test.plan").unwrap();
        assert_eq!(plan.geo_fence.circles.len(), scenario.threats.len());
        // One mission item per flown node (chosen.json's nodes), plus the take-off items.
        let flown = json(&dir.join("chosen.json"))["nodes"]
            .as_array()
            .unwrap()
            .len();
        assert!((2..=uav.n_nodes + 2).contains(&flown));
        assert!(plan.mission.items.len() >= flown);
        let wpl_text = read(&dir.join(format!("{}.waypoints", uav.id)));
        let wpl = mission::wpl::parse_wpl(&wpl_text, "test.waypoints").unwrap();
        assert_eq!(wpl.version, 110);
        // The mission ends with a return to launch (the default `[mission] end`), which has
        // no position; every other item is on the map.
        let (rtl, items) = wpl.items.split_last().unwrap();
        assert_eq!((rtl.command, rtl.frame), (20, 3), "{rtl:?}");
        for item in items {
            assert!(inside(item.lat_deg, item.lon_deg), "{item:?}");
        }
        // The last waypoint is the goal at its AMSL altitude (ground + AGL).
        let last = items.last().unwrap();
        let goal_ground = scenario.dem.sample_bilinear(uav.goal.local).unwrap();
        assert!(
            (last.altitude_m - (goal_ground + uav.goal.agl_m)).abs() < 1e-3,
            "{last:?}"
        );
    }
}

fn small(threads: &str, out: &Path) -> Vec<String> {
    [
        "plan",
        "default",
        "--population",
        "16",
        "--iterations",
        "4",
        "--seed",
        "5",
        "--threads",
        threads,
        "--figures",
        "none",
        "--out",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain(std::iter::once(out.to_str().unwrap().to_string()))
    .collect()
}

fn args_ref(a: &[String]) -> Vec<&str> {
    a.iter().map(String::as_str).collect()
}

#[test]
fn one_and_two_threads_give_identical_files_and_run_json_reruns_exactly() {
    let tmp = tempfile::tempdir().unwrap();
    let (a, b, c) = (
        tmp.path().join("a"),
        tmp.path().join("b"),
        tmp.path().join("c"),
    );
    ok(firepath_in(tmp.path(), &args_ref(&small("1", &a))));
    ok(firepath_in(tmp.path(), &args_ref(&small("2", &b))));
    for uav in ["uav1", "uav2"] {
        for file in ["front.csv", "paths.csv"] {
            assert_eq!(
                read(&a.join(uav).join(file)),
                read(&b.join(uav).join(file)),
                "{uav}/{file} differs between 1 and 2 threads"
            );
        }
    }
    // Rerun from the manifest's settings alone.
    let s = &json(&a.join("run.json"))["settings"];
    let mut args: Vec<String> = vec!["plan".into(), s["scenario"].as_str().unwrap().into()];
    args.extend([
        "--algorithm".into(),
        s["algorithm"].as_str().unwrap().into(),
    ]);
    args.extend(["--seed".into(), s["seed"].to_string()]);
    args.extend(["--population".into(), s["population"].to_string()]);
    if let Some(t) = s["iterations"].as_u64() {
        args.extend(["--iterations".into(), t.to_string()]);
    }
    if let Some(e) = s["evaluations"].as_u64() {
        args.extend(["--evaluations".into(), e.to_string()]);
    }
    args.extend(["--select".into(), s["select"].as_str().unwrap().into()]);
    args.extend([
        "--figures".into(),
        "none".into(),
        "--out".into(),
        c.to_str().unwrap().into(),
    ]);
    ok(firepath_in(tmp.path(), &args_ref(&args)));
    for uav in ["uav1", "uav2"] {
        assert_eq!(
            std::fs::read(a.join(uav).join("front.csv")).unwrap(),
            std::fs::read(c.join(uav).join("front.csv")).unwrap(),
            "{uav}/front.csv: rerun from run.json differs"
        );
    }
    // The manifest's own command line says the same.
    let rerun = json(&a.join("run.json"))["rerun"]
        .as_str()
        .unwrap()
        .to_string();
    assert!(
        rerun.contains("--seed 5") && rerun.contains("--population 16"),
        "{rerun}"
    );
}

#[test]
fn js_optimizes_the_scalar_cost_and_reports_all_five_objectives() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("js");
    let run = ok(firepath_in(
        tmp.path(),
        &[
            "plan",
            "--algorithm",
            "js",
            "--population",
            "12",
            "--iterations",
            "4",
            "--figures",
            "svg",
            "--out",
            out.to_str().unwrap(),
        ],
    ));
    assert!(run.stdout.contains("js"), "{}", run.stdout);
    // Not a terminal: plain progress lines, one start and one end line per UAV.
    for uav in ["uav1", "uav2"] {
        assert!(
            run.stderr
                .contains(&format!("{uav}: jellyfish-search on default/{uav}/scalar")),
            "{}",
            run.stderr
        );
        assert!(
            run.stderr.contains(&format!("{uav}: done, 4 iterations")),
            "{}",
            run.stderr
        );
    }
    let (header, rows) = csv(&out.join("uav1/front.csv"));
    assert_eq!(header.len(), 10, "{header:?}");
    assert!(!rows.is_empty());
    let scenario = default_scenario();
    let problem = uav::scenario::report::problem_for(&scenario, &scenario.uavs[0]).unwrap();
    let chosen = json(&out.join("uav1/chosen.json"));
    let x: Vec<f64> = chosen["decision_vector"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let e = problem.evaluate_detailed(&x);
    assert_eq!(chosen["scalar_cost"].as_f64().unwrap(), e.scalar_cost);
    // The convergence data of js is the best scalar cost, never increasing for a feasible best.
    let conv = read(&out.join("convergence.csv"));
    assert!(conv.contains("best scalar cost"), "{conv}");
    assert!(out.join("figures/convergence.svg").is_file());
    assert!(out.join("report.html").is_file());
}
