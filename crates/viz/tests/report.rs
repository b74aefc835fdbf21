//! The HTML report without a browser: the page embeds plotly and the data, the data JSON
//! round-trips, the terrain is downsampled with its extent kept, text is escaped.

use viz::report::{escape_html, render_report, ReportData, PLOTLY_JS, REPORT_GRID_SIDE};

mod common;

fn data_json(page: &str) -> &str {
    let start = page
        .find("<script id=\"firepath-data\" type=\"application/json\">")
        .unwrap();
    let body = &page[start..];
    let open = body.find('>').unwrap() + 1;
    let close = body.find("</script>").unwrap();
    &body[open..close]
}

#[test]
fn page_embeds_plotly_data_and_table() {
    let dem = common::dem(250, 4.0);
    let sets = common::path_sets(&dem, 5);
    let scene = common::scene(&dem, &sets);
    let report = common::report(&scene, sets.clone());
    let page = render_report(&report).unwrap();
    assert!(page.starts_with("<!DOCTYPE html>"));
    assert!(page.contains(PLOTLY_JS), "plotly is embedded whole");
    assert!(page.contains("plotly.js (gl3d - minified) v4.1.1"));
    // Offline: no external script or stylesheet.
    assert!(
        !page.contains("<script src") && !page.contains("<link "),
        "the page loads nothing"
    );
    // The caller's strings are escaped.
    assert!(page.contains("<td>yes &lt;b&gt;</td>") && !page.contains("yes <b>"));

    let data: ReportData = serde_json::from_str(data_json(&page)).unwrap();
    assert_eq!(data, ReportData::from_report(&report).unwrap());
    // The 250 × 250 DEM is reduced to the page's limit, extent and height range kept.
    let t = &data.terrain;
    assert_eq!(
        (t.z_m.len(), t.z_m[0].len()),
        (REPORT_GRID_SIDE, REPORT_GRID_SIDE)
    );
    assert_eq!((t.width_m, t.height_m), (1000.0, 1000.0));
    assert!(
        t.y_m.windows(2).all(|w| w[1] > w[0]),
        "rows run south to north for plotly"
    );
    assert!((t.x_m[0] - 2.5).abs() < 1e-9 && (t.y_m[REPORT_GRID_SIDE - 1] - 997.5).abs() < 1e-9);
    let true_max = dem.heights().iter().fold(f32::MIN, |a, &b| a.max(b)) as f64;
    let page_max = t
        .z_m
        .iter()
        .flatten()
        .flatten()
        .fold(f64::MIN, |a, &b| a.max(b));
    assert!(
        page_max <= true_max + 0.05 && true_max - page_max < 5.0,
        "{true_max} vs {page_max}"
    );
    assert_eq!(data.path_sets.len(), 2);
    assert_eq!(data.path_sets[0].paths.len(), 5);
    assert_eq!(
        data.paths[1].points.len(),
        sets[1].paths[sets[1].chosen].len()
    );
    assert!((data.paths[0].points[3][2] - sets[0].paths[sets[0].chosen][3][2]).abs() <= 0.005);
}

#[test]
fn data_json_round_trips_and_cannot_close_its_script() {
    let dem = common::dem(30, 10.0);
    let sets = common::path_sets(&dem, 3);
    let mut scene = common::scene(&dem, &sets);
    scene.title = "evil </script><script>alert(1)</script>".into();
    let report = common::report(&scene, sets);
    let data = ReportData::from_report(&report).unwrap();
    let json = data.to_script_json().unwrap();
    assert!(!json.contains("</"));
    let back: ReportData = serde_json::from_str(&json).unwrap();
    assert_eq!(back, data);
    let page = render_report(&report).unwrap();
    assert_eq!(
        page.matches("</script>").count(),
        3,
        "only the page's own three scripts close"
    );
    assert!(page.contains("<title>evil &lt;/script&gt;"));
}

#[test]
fn vendored_plotly_is_safe_to_inline() {
    assert!(
        !PLOTLY_JS.contains("</script"),
        "would end the inline <script> early"
    );
    assert!(!PLOTLY_JS.contains("<!--"));
    assert!(PLOTLY_JS.len() > 1_000_000, "the real bundle, not a stub");
    assert_eq!(escape_html("a<b>&\"'"), "a&lt;b&gt;&amp;&quot;&#39;");
}

#[test]
fn report_rejects_mismatched_inputs() {
    let dem = common::dem(20, 10.0);
    let sets = common::path_sets(&dem, 3);
    let scene = common::scene(&dem, &sets);
    let mut report = common::report(&scene, sets.clone());
    report.summary_rows[0].pop();
    let e = render_report(&report).unwrap_err().to_string();
    assert!(e.contains("summary_rows[0]"), "{e}");
    let mut report = common::report(&scene, sets);
    report.path_sets[1].chosen = 7;
    let e = render_report(&report).unwrap_err().to_string();
    assert!(
        e.contains("path_sets[1] (UAV 2).chosen") && e.contains('7'),
        "{e}"
    );
    report.path_sets[1].chosen = 0;
    report.objective_names.pop();
    let e = render_report(&report).unwrap_err().to_string();
    assert!(e.contains("one per objective name"), "{e}");
}

#[test]
fn report_rejects_bad_member_details_geofence_and_margins() {
    let dem = common::dem(20, 10.0);
    let sets = common::path_sets(&dem, 3);
    let scene = common::scene(&dem, &sets);
    let mut report = common::report(&scene, sets.clone());
    report.path_sets[0].members.pop();
    let e = render_report(&report).unwrap_err().to_string();
    assert!(
        e.contains("path_sets[0] (UAV 1).members") && e.contains("2 entries"),
        "{e}"
    );
    let mut report = common::report(&scene, sets.clone());
    report.path_sets[1].members[2].waypoints_wgs84[1][0] = 91.0;
    let e = render_report(&report).unwrap_err().to_string();
    assert!(
        e.contains("members[2].wgs84[2]") && e.contains("latitude"),
        "{e}"
    );
    let mut report = common::report(&scene, sets.clone());
    report.path_sets[0].members[0].length_m = f64::NAN;
    let e = render_report(&report).unwrap_err().to_string();
    assert!(e.contains("members[0].length_m"), "{e}");
    let mut report = common::report(&scene, sets.clone());
    report.geofence_wgs84[3][2] = 0.0;
    let e = render_report(&report).unwrap_err().to_string();
    assert!(e.contains("geofence_wgs84[3]"), "{e}");
    let mut bad = scene.clone();
    bad.threats[1].margin_m = -1.0;
    let report = common::report(&bad, sets.clone());
    let e = render_report(&report).unwrap_err().to_string();
    assert!(e.contains("scene.threats[1].margin_m"), "{e}");
    let mut bad = scene.clone();
    bad.paths[0].band_agl.clearance_m = f64::INFINITY;
    let report = common::report(&bad, sets);
    let e = render_report(&report).unwrap_err().to_string();
    assert!(e.contains("scene.paths[0].band_agl"), "{e}");
}
