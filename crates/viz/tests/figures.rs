//! Static figures: the SVG parses and holds the expected axis titles, legend entries and one
//! line per path; the PNG decodes at the requested size and is not blank; bad input is an error
//! naming its field.

use viz::*;

mod common;

const SIZE: (u32, u32) = (480, 360);

fn texts(doc: &roxmltree::Document<'_>) -> Vec<String> {
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.text().unwrap_or("").trim().to_string())
        .collect()
}

fn svg(fig: &Figure<'_, '_>) -> String {
    String::from_utf8(render(fig, Format::Svg, SIZE).unwrap()).unwrap()
}

fn assert_texts(svg: &str, want: &[&str]) {
    let doc = roxmltree::Document::parse(svg).expect("SVG is well-formed XML");
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    let t = texts(&doc);
    for w in want {
        assert!(t.iter().any(|s| s == w), "no <text> '{w}' in {t:?}");
    }
}

/// Polylines drawn in `stroke` with exactly `n_points` vertices.
fn polylines_with(svg: &str, stroke: &str, n_points: usize) -> usize {
    let doc = roxmltree::Document::parse(svg).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some(stroke))
        .filter(|n| {
            n.attribute("points")
                .unwrap_or("")
                .split_whitespace()
                .count()
                == n_points
        })
        .count()
}

fn hex(c: [u8; 3]) -> String {
    format!("#{:02X}{:02X}{:02X}", c[0], c[1], c[2])
}

fn png_info(bytes: &[u8]) -> (u32, u32, usize) {
    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    let mut colours = std::collections::HashSet::new();
    for px in buf[..info.buffer_size()].chunks(info.color_type.samples()) {
        colours.insert(px.to_vec());
    }
    (info.width, info.height, colours.len())
}

#[test]
fn top_view_svg_has_axes_legend_relief_and_one_line_per_path() {
    let dem = common::dem(50, 20.0);
    let sets = common::path_sets(&dem, 6);
    let scene = common::scene(&dem, &sets);
    let s = svg(&figure_top(&scene));
    assert_texts(
        &s,
        &[
            "x east (m)",
            "y north (m)",
            "ground height (m)",
            "UAV 1",
            "UAV 2",
            "threat (no-fly zone)",
            "safety ring R + D + S",
            "wind (per region)",
            "start",
            "goal",
            "T1",
            "T5",
        ],
    );
    // The relief is one embedded PNG, not thousands of rectangles.
    let doc = roxmltree::Document::parse(&s).unwrap();
    let images: Vec<_> = doc
        .descendants()
        .filter(|n| n.has_tag_name("image"))
        .collect();
    assert_eq!(images.len(), 1);
    assert!(images[0]
        .attribute("href")
        .unwrap()
        .starts_with("data:image/png;base64,"));
    assert!(!s.contains("#010200"), "raster placeholder left in the SVG");
    for (i, p) in scene.paths.iter().enumerate() {
        assert_eq!(
            polylines_with(&s, &hex(palette::drone_color(i)), p.points.len()),
            1,
            "path {i}"
        );
    }
    // Four wind regions → four arrow labels.
    assert_eq!(
        texts(&doc).iter().filter(|t| t.ends_with(" m/s")).count(),
        4
    );
    // Readable labels: wind speeds come after (over) every path line, threat names are not
    // red on the red circles.
    let order: Vec<roxmltree::Node<'_, '_>> = doc.descendants().collect();
    let last_path = order
        .iter()
        .rposition(|n| {
            n.has_tag_name("polyline")
                && n.attribute("stroke") == Some(hex(palette::drone_color(1)).as_str())
                && n.attribute("points").map(|p| p.split_whitespace().count())
                    == Some(scene.paths[1].points.len())
        })
        .unwrap();
    let first_wind = order
        .iter()
        .position(|n| {
            n.has_tag_name("text") && n.text().is_some_and(|t| t.trim().ends_with(" m/s"))
        })
        .unwrap();
    assert!(first_wind > last_path, "wind labels drawn under the paths");
    let t1 = order
        .iter()
        .find(|n| n.has_tag_name("text") && n.text().map(str::trim) == Some("T1"))
        .unwrap();
    let fill = t1.attribute("fill").unwrap_or("#000000");
    assert_ne!(fill, hex(palette::THREAT), "threat label red on red");
}

#[test]
fn three_d_and_side_svgs_have_their_axes_and_legends() {
    // 1025 m square: an extent that is not a round number.
    let dem = common::dem(41, 25.0);
    let sets = common::path_sets(&dem, 4);
    let scene = common::scene(&dem, &sets);
    let s3 = svg(&figure_3d(&scene));
    assert_texts(
        &s3,
        &[
            "x east (m)",
            "y north (m)",
            "altitude (m)",
            "ground height (m)",
            "UAV 1",
            "UAV 2",
            "threat: no-fly column (unbounded in height)",
            "safety ring R + D + S",
        ],
    );
    // Round tick values: the terrain is 1025 m square, yet its east and north ticks are round
    // (the north axis once printed 1025 − v: 825, 625, ...).
    let doc = roxmltree::Document::parse(&s3).unwrap();
    let numbers: Vec<f64> = texts(&doc)
        .iter()
        .filter_map(|t| t.parse::<f64>().ok())
        .collect();
    assert!(numbers.len() >= 12, "{numbers:?}");
    for v in &numbers {
        assert!(
            (v / 10.0 - (v / 10.0).round()).abs() < 1e-9,
            "tick {v} not a round number: {numbers:?}"
        );
    }
    let side = svg(&figure_side(&scene));
    assert_texts(
        &side,
        &[
            "altitude (m)",
            "horizontal distance along the path (m)",
            "preferred band (soft) 100–200 m AGL",
            "hard limit: minimum clearance 10 m AGL",
            "terrain under the path",
            "UAV 1 altitude",
            "UAV 2 altitude",
        ],
    );
    for (i, p) in scene.paths.iter().enumerate() {
        assert_eq!(
            polylines_with(&side, &hex(palette::drone_color(i)), p.points.len()),
            1,
            "side path {i}"
        );
    }
}

#[test]
fn front_comparison_and_convergence_svgs_name_objectives_and_series() {
    let dem = common::dem(20, 50.0);
    let sets = common::path_sets(&dem, 15);
    let front = common::front(&sets[0]);
    let n_infeasible = front.feasible.iter().filter(|f| !**f).count();
    let chosen_infeasible = !front.feasible[front.chosen.unwrap()] as usize;
    let s = svg(&figure_front(&front));
    let mut want: Vec<String> = common::objective_names();
    want.push("chosen path (1 point)".into());
    want.push(format!(
        "infeasible ({} points)",
        n_infeasible - chosen_infeasible
    ));
    assert_texts(&s, &want.iter().map(String::as_str).collect::<Vec<_>>());
    let cmp = common::comparison(&sets);
    assert_texts(
        &svg(&figure_front_comparison(&cmp)),
        &[
            "PVDE-MOJS (15 points)",
            "MOJS (15 points)",
            "MOPSO (15 points)",
            "F5 wind (rad)",
        ],
    );
    let curves = common::curves();
    assert_texts(
        &svg(&figure_convergence(&curves)),
        &[
            "iteration",
            "hypervolume (normalised)",
            "PVDE-MOJS",
            "MOJS",
            "MOPSO",
        ],
    );
}

#[test]
fn every_figure_renders_a_non_blank_png_of_the_requested_size() {
    let dem = common::dem(40, 25.0);
    let sets = common::path_sets(&dem, 8);
    let scene = common::scene(&dem, &sets);
    let front = common::front(&sets[0]);
    let curves = common::curves();
    let cmp = common::comparison(&sets);
    for (name, fig) in ["3-D", "top", "side", "front", "convergence", "comparison"]
        .into_iter()
        .zip([
            figure_3d(&scene),
            figure_top(&scene),
            figure_side(&scene),
            figure_front(&front),
            figure_convergence(&curves),
            figure_front_comparison(&cmp),
        ])
    {
        let bytes = render(&fig, Format::Png, SIZE).unwrap();
        let (w, h, colours) = png_info(&bytes);
        assert_eq!((w, h), SIZE, "{name}");
        // Text anti-aliasing alone gives dozens of greys; a blank image has one colour.
        assert!(colours > 60, "{name}: only {colours} colours");
    }
}

#[test]
fn write_figure_is_atomic_and_reports_the_path() {
    let dir = tempfile::tempdir().unwrap();
    let curves = common::curves();
    let path = dir.path().join("conv.svg");
    write_figure(&path, &figure_convergence(&curves), Format::Svg, SIZE).unwrap();
    assert!(std::fs::read_to_string(&path).unwrap().starts_with("<svg"));
    let leftovers = std::fs::read_dir(dir.path()).unwrap().count();
    assert_eq!(leftovers, 1, "no temporary file is left behind");
    let bad = dir.path().join("missing-folder").join("x.svg");
    let err = write_figure(&bad, &figure_convergence(&curves), Format::Svg, SIZE).unwrap_err();
    assert!(err.to_string().contains("missing-folder"), "{err}");
}

#[test]
fn bad_input_is_an_error_naming_the_field() {
    let dem = common::dem(20, 50.0);
    let sets = common::path_sets(&dem, 4);
    let mut scene = common::scene(&dem, &sets);
    scene.paths[1].points[3][2] = f64::NAN;
    let e = render(&figure_top(&scene), Format::Svg, SIZE)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("scene.paths[1].points[3][2]") && e.contains("NaN"),
        "{e}"
    );

    let mut scene = common::scene(&dem, &sets);
    scene.wind.as_mut().unwrap().vectors.pop();
    let e = render(&figure_3d(&scene), Format::Png, SIZE)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("scene.wind.vectors") && e.contains("3 vectors for 2 x 2"),
        "{e}"
    );

    let mut front = common::front(&sets[0]);
    front.chosen = Some(99);
    let e = render(&figure_front(&front), Format::Svg, SIZE)
        .unwrap_err()
        .to_string();
    assert!(e.contains("front.chosen") && e.contains("99"), "{e}");
    let mut front = common::front(&sets[0]);
    front.points[2].pop();
    let e = render(&figure_front(&front), Format::Svg, SIZE)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("front.points[2]") && e.contains("4 values"),
        "{e}"
    );

    let mut curves = common::curves();
    curves[1].y.pop();
    let e = render(&figure_convergence(&curves), Format::Svg, SIZE)
        .unwrap_err()
        .to_string();
    assert!(e.contains("convergence[1] (MOJS)"), "{e}");

    let e = render(
        &figure_convergence(&common::curves()),
        Format::Png,
        (10, 10),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("figure size") && e.contains("10x10"), "{e}");
}
