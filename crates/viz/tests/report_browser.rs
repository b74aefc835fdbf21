//! Browser test of `report.html`: writes the report of a small synthetic scene, opens it in
//! headless Chromium (playwright-core, `tests/browser/check_report.mjs`) and checks that it
//! renders with no console errors, has the expected traces, a live WebGL context, working
//! front → path linkage and a non-blank 3-D screenshot.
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

    let out = Command::new("node")
        .arg(dir.join("check_report.mjs"))
        .arg(&html)
        .arg(&shot)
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
        assert!(has(uav, "scatter3d"), "{uav} path missing: {traces:?}");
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

    let (w, h, colours) = count_colours(&shot);
    assert!(w > 500 && h > 400, "screenshot {w}x{h}");
    // A blank or failed WebGL canvas has a handful of colours; the terrain alone gives thousands.
    assert!(
        colours > 500,
        "the 3-D screenshot looks blank: {colours} distinct colours"
    );
}
