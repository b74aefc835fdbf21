//! Browser test of `report.html`: writes the report of a small synthetic scene, opens it in
//! headless Chromium (playwright-core, `tests/browser/check_report.mjs`) and checks that it
//! renders with no console errors, has the expected traces, a live WebGL context, working
//! front → path linkage and a non-blank 3-D screenshot; and (issue 17) that threat columns
//! rise above every path to the top of the view, no two kinds of trace share a colour, the
//! parallel coordinates and the detail panel work, the downloaded `.plan` parses as a
//! QGroundControl plan holding the clicked member's waypoints (and the `.waypoints` as QGC WPL
//! 110), and the page has no horizontal scroll at 800 px with the legend off the scene.
//!
//! With `FIREPATH_REPORT_SHOTS=DIR` the whole page is also saved at 800 and 1600 px
//! (`docs/make-screenshots.sh` uses that).
//!
//! Needs `/usr/bin/chromium` (or `CHROMIUM`) and `npm ci` in `tests/browser/` — both done by
//! `ci/install-browser.sh`. Under `CI` a missing piece fails the test; elsewhere it skips.

use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::process::Command;

mod common;

/// The one console warning plotly's gl3d bundle is known to print on every page (harmless).
const KNOWN_WARNING: &str = "willReadFrequently";

fn missing(what: &str) {
    if std::env::var_os("CI").is_some() {
        panic!("CI is set but {what} is missing: run ci/install-browser.sh");
    }
    eprintln!("skipping the browser test: {what} is missing (run ci/install-browser.sh)");
}

fn count_colours(png_path: &Path) -> (u32, u32, usize) {
    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(png_path).unwrap(),
    ));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    let ch = info.color_type.samples();
    let mut colours = HashSet::new();
    for px in buf[..info.buffer_size()].chunks(ch) {
        colours.insert([px[0], px[1], px[2]]);
    }
    (info.width, info.height, colours.len())
}

#[test]
fn report_renders_in_headless_chromium() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("browser");
    let chromium = std::env::var_os("CHROMIUM")
        .map_or_else(|| PathBuf::from("/usr/bin/chromium"), PathBuf::from);
    if !chromium.exists() {
        return missing(&format!("Chromium ({})", chromium.display()));
    }
    if !dir.join("node_modules").join("playwright-core").is_dir() {
        return missing(&format!("{}/node_modules/playwright-core", dir.display()));
    }
    if Command::new("node").arg("--version").output().is_err() {
        return missing("node");
    }

    let dem = common::dem(60, 10.0);
    let sets = common::path_sets(&dem, 12);
    let scene = common::scene(&dem, &sets);
    let tmp = tempfile::tempdir().unwrap();
    let html = tmp.path().join("report.html");
    let shot = tmp.path().join("scene.png");
    viz::write_report(&html, &common::report(&scene, sets)).unwrap();

    let mut cmd = Command::new("node");
    cmd.arg(dir.join("check_report.mjs")).arg(&html).arg(&shot);
    if let Some(shots) = std::env::var_os("FIREPATH_REPORT_SHOTS") {
        cmd.arg(shots);
    }
    let out = cmd
        .env("CHROMIUM", &chromium)
        .output()
        .expect("running node");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "check_report.mjs failed: {}\n{stdout}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: serde_json::Value =
        serde_json::from_str(stdout.trim()).unwrap_or_else(|e| panic!("{e}: {stdout}"));
    eprintln!(
        "browser timings (ms): launch {} load {} ready {} total {}; in page {}",
        r["t_launch_ms"], r["t_load_ms"], r["t_ready_ms"], r["t_total_ms"], r["page_timings"]
    );

    assert_eq!(r["console_errors"], serde_json::json!([]), "console errors");
    assert_eq!(r["page_errors"], serde_json::json!([]), "page errors");
    assert_eq!(
        r["requests_outside"],
        serde_json::json!([]),
        "the page must not load anything"
    );
    for w in r["console_warnings"].as_array().unwrap() {
        let text = w["text"].as_str().unwrap();
        assert!(
            text.contains(KNOWN_WARNING),
            "unexpected console warning ({}): {text}",
            w["phase"]
        );
    }
    assert_eq!(r["status_text"], "", "the page reported an error");

    let traces: Vec<(String, String)> = r["traces"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| {
            (
                t["name"].as_str().unwrap().to_string(),
                t["type"].as_str().unwrap().to_string(),
            )
        })
        .collect();
    let has = |name: &str, ty: &str| traces.iter().any(|(n, t)| n == name && t == ty);
    assert!(has("terrain", "surface"), "{traces:?}");
    // One mesh for all five columns: per column 40 bottom + 40 top vertices + the top centre.
    let mesh = r["traces"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["type"] == "mesh3d" && t["name"] == "threats (5 no-fly columns)")
        .unwrap_or_else(|| panic!("threat mesh missing: {traces:?}"));
    assert_eq!(mesh["n"], 5 * 81);
    // The 2 × 2 wind grid: one cone per region.
    let wind = r["traces"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["type"] == "cone" && t["name"] == "wind (4 regions)")
        .unwrap_or_else(|| panic!("wind cones missing: {traces:?}"));
    assert_eq!(wind["n"], 4);
    for uav in ["UAV 1", "UAV 2"] {
        assert!(
            has(&format!("{uav} (chosen)"), "scatter3d"),
            "{uav} path missing: {traces:?}"
        );
        assert!(
            has(&format!("{uav} — Pareto set (12)"), "scatter3d"),
            "{traces:?}"
        );
        assert!(has(&format!("{uav} — selected"), "scatter3d"), "{traces:?}");
    }
    let fronts = r["fronts"].as_array().unwrap();
    assert_eq!(fronts.len(), 2);
    for f in fronts {
        let n: u64 = f
            .as_array()
            .unwrap()
            .iter()
            .filter(|t| t["name"] == "feasible" || t["name"] == "infeasible")
            .map(|t| t["n"].as_u64().unwrap())
            .sum();
        assert_eq!(n, 12, "every Pareto point is plotted: {f}");
    }
    assert_eq!(r["table_rows"], 2);

    assert_eq!(
        r["webgl_live"], true,
        "no live WebGL context: {}",
        r["webgl_kind"]
    );
    assert_eq!(r["webgl_unsupported_text"], false);
    assert_eq!(
        r["click"]["highlight_matches"], true,
        "clicking a front point did not show its path: {}",
        r["click"]
    );
    assert!(
        r["click"]["detail"]
            .as_str()
            .unwrap()
            .starts_with("UAV 1, solution 2"),
        "{}",
        r["click"]
    );

    check_issue_17(&r, &sets_for_check(&dem));

    let (w, h, colours) = count_colours(&shot);
    assert!(w > 500 && h > 400, "screenshot {w}x{h}");
    // A blank or failed WebGL canvas has a handful of colours; the terrain alone gives thousands.
    assert!(
        colours > 500,
        "the 3-D screenshot looks blank: {colours} distinct colours"
    );
}

fn sets_for_check(dem: &terrain::Dem) -> Vec<viz::PathSet> {
    common::path_sets(dem, 12)
}

/// The kind of a 3-D trace, by name: every drone is its own kind.
fn kind_of(name: &str) -> String {
    if name.starts_with("threat") {
        "threat".into()
    } else if name.starts_with("safety ring") {
        "safety ring".into()
    } else if name.starts_with("wind") {
        "wind".into()
    } else if let Some(uav) = name.split(" (").next().filter(|_| name.starts_with("UAV")) {
        uav.split(" — ").next().unwrap().to_string()
    } else {
        name.to_string()
    }
}

fn check_issue_17(r: &serde_json::Value, sets: &[viz::PathSet]) {
    // Threat columns reach the top of the view, above every path point.
    let (threat_top, path_top, zaxis_top) = (
        r["threat_top"].as_f64().unwrap(),
        r["path_top"].as_f64().unwrap(),
        r["zaxis_top"].as_f64().unwrap(),
    );
    assert!(
        threat_top > path_top && (threat_top - zaxis_top).abs() < 1e-6,
        "threat top {threat_top}, highest path point {path_top}, view top {zaxis_top}"
    );
    // No two kinds of trace share a colour.
    let mut by_colour: std::collections::BTreeMap<String, std::collections::BTreeSet<String>> =
        Default::default();
    for t in r["traces"].as_array().unwrap() {
        if let Some(c) = t["colour"].as_str() {
            by_colour
                .entry(c.to_string())
                .or_default()
                .insert(kind_of(t["name"].as_str().unwrap()));
        }
    }
    for (c, kinds) in &by_colour {
        assert_eq!(kinds.len(), 1, "{c} is used by {kinds:?}");
    }
    assert!(by_colour.len() >= 5, "{by_colour:?}");
    // Hover labels name the objectives of the axes shown.
    let hover = r["front_hover"].as_str().unwrap();
    for axis in r["default_axes"][0].as_array().unwrap() {
        assert!(
            hover.contains(axis.as_str().unwrap()),
            "{hover} lacks {axis}"
        );
    }
    // Parallel coordinates: one line per member, infeasible marked, axis names with units.
    let pcs = r["parcoords"].as_array().unwrap();
    assert_eq!(pcs.len(), 2, "{pcs:?}");
    for pc in pcs {
        assert_eq!(pc["lines"], 12, "{pc}");
        assert_eq!(pc["infeasible"], 2, "{pc}"); // members 3 and 10
        assert_eq!(pc["chosen"], 1, "{pc}");
        let names: Vec<&str> = pc["names"]
            .as_array()
            .unwrap()
            .iter()
            .map(|n| n.as_str().unwrap())
            .collect();
        for (got, want) in names.iter().zip(common::objective_names()) {
            let (name, unit) = want.split_once(" (").unwrap();
            assert!(
                got.contains(name) && got.contains(unit.trim_end_matches(')')),
                "{got} vs {want}"
            );
        }
    }
    // Clicking a line selects that member: path highlighted, detail panel filled.
    let pc = &r["pc_click"];
    assert_eq!(pc["highlight_matches"], true, "{pc}");
    assert_eq!(pc["selected_class"], true, "{pc}");
    let detail = pc["detail"].as_str().unwrap();
    assert!(
        detail.starts_with("UAV 1, solution 5 — feasible"),
        "{detail}"
    );
    let fields: Vec<&str> = pc["fields"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap())
        .collect();
    for f in [
        "length",
        "min clearance",
        "min separation",
        "F1 length (m)",
        "F5 wind (rad)",
    ] {
        assert!(fields.contains(&f), "{f} missing from {fields:?}");
    }
    assert_eq!(pc["constraints"].as_array().unwrap().len(), 2, "{pc}");
    assert_eq!(pc["plan_enabled"], true);
    // The downloaded plan is a QGroundControl plan with member 5's waypoints.
    let want = &sets[0].paths[5];
    let dl = &r["download_plan"];
    assert_eq!(dl["name"], "UAV_1-solution-5.plan");
    let plan: serde_json::Value = serde_json::from_str(dl["text"].as_str().unwrap()).unwrap();
    assert_eq!(plan["fileType"], "Plan");
    assert_eq!(plan["version"], 1);
    assert_eq!(plan["mission"]["version"], 2);
    assert_eq!(plan["mission"]["cruiseSpeed"], 12.0);
    assert_eq!(plan["geoFence"]["circles"].as_array().unwrap().len(), 5);
    let items = plan["mission"]["items"].as_array().unwrap();
    // every node, then the mission's end: return to launch (command 20, no position)
    assert_eq!(items.len(), want.len() + 1);
    let end = &items[want.len()];
    assert_eq!(end["command"], 20, "{end}");
    assert_eq!(end["frame"], 2, "{end}");
    assert_eq!(end["doJumpId"], want.len() as u64 + 1, "{end}");
    for (k, (it, q)) in items.iter().zip(want).enumerate() {
        let w = common::wgs84(q[0], q[1], q[2]);
        assert_eq!(it["type"], "SimpleItem");
        assert_eq!(it["command"], if k == 0 { 22 } else { 16 });
        let p = it["params"].as_array().unwrap();
        for (i, v) in w.iter().enumerate() {
            let got = p[4 + i].as_f64().unwrap();
            assert!(
                (got - v).abs() < 1e-9,
                "item {k} param {}: {got} vs {v}",
                4 + i
            );
        }
        assert_eq!(it["Altitude"].as_f64(), p[6].as_f64());
    }
    let home = plan["mission"]["plannedHomePosition"].as_array().unwrap();
    assert!(
        (home[0].as_f64().unwrap() - common::wgs84(want[0][0], want[0][1], 0.0)[0]).abs() < 1e-9
    );
    // The .waypoints file: QGC WPL 110, home then every node.
    let wpl = r["download_waypoints"]["text"].as_str().unwrap();
    let lines: Vec<&str> = wpl.split("\r\n").filter(|l| !l.is_empty()).collect();
    assert_eq!(lines[0], "QGC WPL 110");
    assert_eq!(lines.len(), 2 + want.len() + 1);
    let end: Vec<&str> = lines[lines.len() - 1].split('\t').collect();
    assert_eq!(
        (end[0], end[2], end[3]),
        (&*(want.len() + 1).to_string(), "3", "20"),
        "{end:?}"
    );
    for (line, q) in lines[2..].iter().zip(want) {
        let f: Vec<&str> = line.split('\t').collect();
        assert_eq!(f.len(), 12, "{line}");
        let w = common::wgs84(q[0], q[1], q[2]);
        assert!((f[8].parse::<f64>().unwrap() - w[0]).abs() < 1e-8, "{line}");
        assert!((f[9].parse::<f64>().unwrap() - w[1]).abs() < 1e-8, "{line}");
        assert!(
            (f[10].parse::<f64>().unwrap() - w[2]).abs() < 1e-6,
            "{line}"
        );
    }
    // The .kml file: one absolute-altitude line through every node (lon,lat,alt).
    let kml = r["download_kml"]["text"].as_str().unwrap();
    let doc = roxmltree::Document::parse(kml).expect("the KML is XML");
    assert_eq!(doc.root_element().tag_name().name(), "kml");
    let coords = doc
        .descendants()
        .find(|n| n.has_tag_name("coordinates"))
        .and_then(|n| n.text())
        .unwrap();
    let triples: Vec<Vec<f64>> = coords
        .split_whitespace()
        .map(|t| t.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(triples.len(), want.len());
    for (t, q) in triples.iter().zip(want) {
        let w = common::wgs84(q[0], q[1], q[2]);
        assert!(
            (t[0] - w[1]).abs() < 1e-8 && (t[1] - w[0]).abs() < 1e-8 && (t[2] - w[2]).abs() < 0.01
        );
    }
    // An infeasible member is not offered as a mission.
    assert_eq!(
        r["infeasible_buttons"]["plan_disabled"], true,
        "{}",
        r["infeasible_buttons"]
    );
    // 800 px and 1600 px: no horizontal scroll, the legend is not over the scene.
    for key in ["layout_800", "layout_1600"] {
        let l = &r[key];
        let (inner, scroll) = (
            l["inner_width"].as_f64().unwrap(),
            l["scroll_width"].as_f64().unwrap(),
        );
        assert!(
            scroll <= inner,
            "{key}: page {scroll} px wide in a {inner} px window: {l}"
        );
        let (legend, scene) = (&l["legend"], &l["scene"]);
        if !legend.is_null() && !scene.is_null() {
            let overlap_y = legend["top"].as_f64().unwrap()
                < scene["bottom"].as_f64().unwrap() - 1.0
                && legend["bottom"].as_f64().unwrap() > scene["top"].as_f64().unwrap() + 1.0;
            let overlap_x = legend["left"].as_f64().unwrap()
                < scene["right"].as_f64().unwrap() - 1.0
                && legend["right"].as_f64().unwrap() > scene["left"].as_f64().unwrap() + 1.0;
            assert!(
                !(overlap_x && overlap_y),
                "{key}: legend over the scene: {l}"
            );
        }
    }
}
