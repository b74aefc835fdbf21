//! End-to-end tests of `firepath dem info` on the built binary: the shared SPSO DEM (text and
//! JSON) and corrupt / missing files (one error line naming the file, exit code 2).

mod common;
use common::command;

#[test]
fn info_on_the_shared_dem_text_and_json() {
    let path = testkit::require_shared!("data/ChrismasTerrain.tif");
    let out = command().args(["dem", "info"]).arg(&path).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("1045 columns x 879 rows"), "{text}");
    assert!(text.contains("5 m x 5 m"), "{text}");
    assert!(
        text.contains("user-defined, equivalent to EPSG:28348"),
        "{text}"
    );
    assert!(text.contains("PixelIsArea"), "{text}");
    assert!(text.contains("min 48.92 m, max 296.04 m"), "{text}");
    assert!(text.contains("0 cells"), "{text}");
    // Map coordinates at the cells' precision (not 566710.0000000009).
    assert!(
        text.contains("map extent:  x 566710 .. 571935, y 8838245 .. 8842640"),
        "{text}"
    );

    let out = command()
        .args(["dem", "info", "--json"])
        .arg(&path)
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["cols"], 1045);
    assert_eq!(v["rows"], 879);
    assert_eq!(v["cell_width_m"], 5.0);
    assert_eq!(v["epsg"], 28348);
    assert_eq!(v["crs_user_defined"], true);
    assert_eq!(v["nodata_cells"], 0);
    assert!((v["map_extent"]["min_x"].as_f64().unwrap() - 566_710.0).abs() < 1e-6);
    assert!((v["map_extent"]["max_y"].as_f64().unwrap() - 8_842_640.0).abs() < 1e-6);
    let south = v["wgs84_extent"]["south_deg"].as_f64().unwrap();
    let east = v["wgs84_extent"]["east_deg"].as_f64().unwrap();
    assert!(
        (south - -10.509).abs() < 1e-3 && (east - 105.657).abs() < 1e-3,
        "{v}"
    );
    assert!((v["min_m"].as_f64().unwrap() - 48.92).abs() < 0.01);
    assert!((v["max_m"].as_f64().unwrap() - 296.04).abs() < 0.01);
}

#[test]
fn corrupt_and_missing_files_fail_with_one_line_and_code_2() {
    let dir = tempfile::tempdir().unwrap();
    let cut = dir.path().join("cut.tif");
    // A TIFF header followed by garbage, then (if available) a truncated copy of the real DEM.
    std::fs::write(&cut, b"II*\0\x08\0\0\0\xff\xff\xff\xff").unwrap();
    let mut files = vec![cut, dir.path().join("missing.tif")];
    if let Some(p) = testkit::shared_file("data/ChrismasTerrain.tif") {
        let bytes = std::fs::read(p).unwrap();
        let t = dir.path().join("truncated.tif");
        std::fs::write(&t, &bytes[..bytes.len() / 2]).unwrap();
        files.push(t);
    }
    for f in files {
        let out = command().args(["dem", "info"]).arg(&f).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{}", f.display());
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.starts_with("error: "), "{err}");
        assert!(err.contains(&f.display().to_string()), "{err}");
        assert!(out.stdout.is_empty());
    }
}

#[test]
fn info_says_which_model_frame_a_web_mercator_dem_gets() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../terrain/tests/data/gdal/webmerc_victoria.tif");
    let out = command()
        .args(["dem", "info", "--json"])
        .arg(&path)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["epsg"], 3857);
    assert_eq!(v["model_frame"], "local-affine");
    // 10 Web Mercator metres at 37.5°S are 7.93 ground metres.
    let w = v["cell_width_m"].as_f64().unwrap();
    assert!((w - 7.9335).abs() < 1e-3, "{v}");
    assert!(
        v["frame_affine_error_m"].as_f64().unwrap() < 0.01 * w,
        "{v}"
    );
    let south = v["wgs84_extent"]["south_deg"].as_f64().unwrap();
    assert!((south + 37.501).abs() < 1e-3, "{v}");
    let out = command().args(["dem", "info"]).arg(&path).output().unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("model frame: local transverse Mercator"),
        "{text}"
    );
}

#[test]
fn info_reads_the_band_asked_for_and_counts_bands() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../terrain/tests/data/gdal/fmt_two_bands_band_zstd.tif");
    let json = |band: &str| {
        let out = command()
            .args(["dem", "info", "--json", "--band", band])
            .arg(&path)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice::<serde_json::Value>(&out.stdout).unwrap()
    };
    let (b1, b2) = (json("1"), json("2"));
    assert_eq!(
        (b1["bands"].clone(), b2["band"].clone()),
        (2.into(), 2.into())
    );
    let (lo1, lo2) = (b1["min_m"].as_f64().unwrap(), b2["min_m"].as_f64().unwrap());
    assert_eq!(lo2 - lo1, 1000.0);
    let out = command()
        .args(["dem", "info", "--band", "3"])
        .arg(&path)
        .output()
        .unwrap();
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("the file has 2 band(s)"), "{err}");
}
