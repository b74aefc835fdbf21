//! GDAL cross-check (issue 16 item 5): every DEM of the corpus made by `tests/data/gdal/make.sh`
//! (GDAL 3.6 / PROJ 9.1) is read as GDAL reads it — size, geotransform, CRS, min/max, NoData
//! count, sampled heights — and the latitude/longitude of raster positions, in the CRS's own
//! datum, agree with PROJ within 1 mm (`reference.json`, written by the same script).

use std::path::PathBuf;

use serde_json::Value;
use terrain::model_frame::FrameKind;
use terrain::{Dem, LocalPoint, RasterCell};

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/gdal")
}

fn reference() -> Value {
    let text = std::fs::read_to_string(dir().join("reference.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// Model-frame point of a fractional raster position (column, row from the top-left corner).
fn model_point(dem: &Dem, col: f64, row: f64) -> LocalPoint {
    LocalPoint::new(
        col * dem.cell_width_m(),
        (dem.rows() as f64 - row) * dem.cell_height_m(),
    )
}

/// Ground distance in metres between two nearby lat/lon positions (spherical, ample for mm).
fn metres_apart(lat1: f64, lon1: f64, lat2: f64, lon2: f64) -> f64 {
    let r = 6_371_000.0;
    let dy = (lat2 - lat1).to_radians() * r;
    let dx = (lon2 - lon1).to_radians() * r * lat1.to_radians().cos();
    dx.hypot(dy)
}

#[test]
fn every_corpus_file_reads_as_gdal_reads_it() {
    let r = reference();
    let files = r["files"].as_object().unwrap();
    assert!(files.len() >= 20, "{} files", files.len());
    for (name, want) in files {
        let path = dir().join(name);
        let dem = Dem::open(&path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(dem.cols() as u64, want["cols"].as_u64().unwrap(), "{name}");
        assert_eq!(dem.rows() as u64, want["rows"].as_u64().unwrap(), "{name}");
        let g = dem.georef().unwrap_or_else(|| panic!("{name}: no georef"));
        let gt: Vec<f64> = want["geotransform"]
            .as_array()
            .unwrap()
            .iter()
            .map(f)
            .collect();
        let tol = 1e-9 * gt[0].abs().max(gt[3].abs()).max(1.0);
        assert!(
            (g.top_left_x - gt[0]).abs() <= tol,
            "{name}: x {}",
            g.top_left_x
        );
        assert!(
            (g.top_left_y - gt[3]).abs() <= tol,
            "{name}: y {}",
            g.top_left_y
        );
        assert!((g.pixel_scale_x - gt[1]).abs() <= 1e-12 * gt[1], "{name}");
        assert!((g.pixel_scale_y + gt[5]).abs() <= 1e-12 * gt[1], "{name}");
        assert_eq!(
            g.crs.epsg().map(u64::from),
            want["epsg"].as_u64(),
            "{name}: {}",
            g.crs.describe()
        );
        let s = dem.stats();
        assert_eq!(
            s.nodata_count as u64,
            want["nodata_count"].as_u64().unwrap(),
            "{name}"
        );
        assert_eq!(s.min_m, f(&want["min"]), "{name}");
        assert_eq!(s.max_m, f(&want["max"]), "{name}");
        for smp in want["samples"].as_array().unwrap() {
            let cell = RasterCell::new(
                smp["row"].as_u64().unwrap() as usize,
                smp["col"].as_u64().unwrap() as usize,
            );
            let got = dem.height_at(cell).map(f64::from);
            assert_eq!(got, smp["value"].as_f64(), "{name} {cell:?}");
        }
        assert_eq!(
            dem.band_count() as u64,
            want["bands"].as_u64().unwrap(),
            "{name}"
        );
        if let Some(b2) = want.get("band2_samples") {
            let dem2 = Dem::open_band(&path, &terrain::ReadLimits::default(), 2).unwrap();
            for smp in b2.as_array().unwrap() {
                let cell = RasterCell::new(
                    smp["row"].as_u64().unwrap() as usize,
                    smp["col"].as_u64().unwrap() as usize,
                );
                assert_eq!(
                    dem2.height_at(cell).map(f64::from),
                    smp["value"].as_f64(),
                    "{name} band 2 {cell:?}"
                );
            }
            let e = Dem::open_band(&path, &terrain::ReadLimits::default(), 3).unwrap_err();
            assert!(e.to_string().contains("the file has 2 band(s)"), "{e}");
        }
        let mut worst = 0.0f64;
        for p in want["points"].as_array().unwrap() {
            let q = model_point(&dem, f(&p["col"]), f(&p["row"]));
            let (mx, my) = dem.to_map(q).unwrap();
            let map_tol = 1e-6 * g.pixel_scale_x;
            assert!((mx - f(&p["map_x"])).abs() <= map_tol.max(1e-9), "{name}");
            assert!((my - f(&p["map_y"])).abs() <= map_tol.max(1e-9), "{name}");
            let ll = dem
                .to_geodetic(q)
                .unwrap_or_else(|| panic!("{name}: no lat/lon"));
            let d = metres_apart(ll.lat_deg, ll.lon_deg, f(&p["lat_deg"]), f(&p["lon_deg"]));
            worst = worst.max(d);
            assert!(d < 1e-3, "{name} at {p}: {ll:?} is {d} m from PROJ");
            // Where the datum is WGS84 (or a zero shift), the exported lat/lon are the same.
            if want["geographic_datum"] == "WGS_1984" {
                let w = dem.to_wgs84(q).unwrap();
                let d = metres_apart(w.lat_deg, w.lon_deg, f(&p["lat_deg"]), f(&p["lon_deg"]));
                assert!(d < 1e-3, "{name} WGS84 at {p}: {w:?} is {d} m from PROJ");
            }
        }
        eprintln!(
            "{name}: largest lat/lon difference from PROJ {worst:.2e} m; frame {}",
            dem.model_frame().map_or("none".into(), |f| f.describe())
        );
    }
}

#[test]
fn frames_follow_the_crs_units() {
    let frame = |name: &str| {
        let dem = Dem::open(dir().join(name)).unwrap();
        (dem.model_frame().unwrap().clone(), dem)
    };
    // UTM near its central meridian, national grids and Lambert: native metres.
    for name in [
        "utm33n_austria.tif",
        "utm18s_peru.tif",
        "nztm_alps.tif",
        "bng_scotland.tif",
    ] {
        let (f, dem) = frame(name);
        assert_eq!(f.kind, FrameKind::Native, "{name}: {f:?}");
        assert_eq!(
            dem.cell_width_m(),
            dem.georef().unwrap().pixel_scale_x,
            "{name}"
        );
    }
    // Web Mercator at 37.5°S: a map metre is about cos(37.5°) = 0.793 ground metres; the
    // model frame has the true size (the map's units overstate lengths by 26 %).
    let (f, dem) = frame("webmerc_victoria.tif");
    assert_eq!(f.kind, FrameKind::LocalAffine);
    let k = dem.cell_width_m() / 10.0;
    assert!((k - 0.7946).abs() < 2e-3, "{f:?}");
    assert!(f.affine_error_m < 0.01 * dem.cell_width_m());
    // The same grid as an Esri ASCII grid with GDAL's Esri-dialect .prj: the same frame.
    let (fa, asc) = frame("webmerc_victoria.asc");
    assert_eq!(fa.kind, FrameKind::LocalAffine);
    assert!(
        (asc.cell_width_m() - dem.cell_width_m()).abs() < 1e-9,
        "{fa:?}"
    );
    // Statistics Canada Lambert (standard parallels 49° and 77°N) at 51.2°N: k = 0.992, so
    // not native; grid north is 21.7° west of true north there.
    let (f, dem) = frame("statcan_lcc_rockies.tif");
    assert_eq!(f.kind, FrameKind::LocalAffine, "{f:?}");
    assert!((dem.cell_width_m() / 20.0 - 1.00801).abs() < 1e-4, "{f:?}");
    assert!((f.convergence_deg + 21.74).abs() < 0.01, "{f:?}");
    // Polar stereographic (true scale at 71°S) at 77.5°S: scale off by > 0.1 %, grid north
    // far from true north.
    let (f, _) = frame("antarctic_ps.tif");
    assert_eq!(f.kind, FrameKind::LocalAffine, "{f:?}");
    assert!(f.convergence_deg.abs() > 100.0, "{f:?}");
    // Geographic degrees: 1 arcsecond is about 30.9 m north-south and 21.5 m east-west at 46°N.
    let (f, dem) = frame("geographic_alps.tif");
    assert_eq!(f.kind, FrameKind::LocalAffine);
    assert!((dem.cell_height_m() - 30.88).abs() < 0.05, "{f:?}");
    assert!((dem.cell_width_m() - 21.47).abs() < 0.05, "{f:?}");
}

#[test]
fn christmas_terrain_lat_lon_agree_with_proj_both_ways() {
    let Some(path) = testkit::shared_file("data/ChrismasTerrain.tif") else {
        return;
    };
    let dem = Dem::open(&path).unwrap();
    assert_eq!(dem.model_frame().unwrap().kind, FrameKind::Native);
    assert_eq!((dem.cell_width_m(), dem.cell_height_m()), (5.0, 5.0));
    let r = reference();
    for p in r["christmas"]["points"].as_array().unwrap() {
        let q = model_point(&dem, f(&p["col"]), f(&p["row"]));
        let (lat, lon) = (f(&p["lat_deg"]), f(&p["lon_deg"]));
        // Exports: our own Krüger-series UTM inverse (GDA94 given as WGS84, unchanged).
        let w = dem.to_wgs84(q).unwrap();
        let d = metres_apart(w.lat_deg, w.lon_deg, lat, lon);
        assert!(d < 1e-3, "exported lat/lon {w:?} is {d} m from PROJ at {p}");
        // The projection library gives the same within 1 mm.
        let g = dem.to_geodetic(q).unwrap();
        let d = metres_apart(g.lat_deg, g.lon_deg, lat, lon);
        assert!(d < 1e-3, "proj4rs lat/lon {g:?} is {d} m from PROJ at {p}");
    }
}

#[test]
fn a_lake_is_filled_and_warped_edges_stay_no_fly_by_default() {
    use terrain::NodataRule;
    let lake = Dem::open(dir().join("utm33n_lake.tif")).unwrap();
    let (filled, rep) = lake.apply_nodata_rule(NodataRule::default()).unwrap();
    assert_eq!(
        (rep.void_cells, rep.filled_cells, rep.no_fly_cells),
        (30, 30, 0)
    );
    assert_eq!(filled.stats().nodata_count, 0);
    // The filled heights lie within the rim's range.
    let s = filled.stats();
    assert!(s.min_m >= 100.0 && s.max_m <= 260.0, "{s:?}");

    let warped = Dem::open(dir().join("laea_warped_edges.tif")).unwrap();
    let n = warped.stats().nodata_count;
    let (kept, rep) = warped.apply_nodata_rule(NodataRule::default()).unwrap();
    assert_eq!(rep.void_cells, n);
    assert_eq!(rep.filled_cells, 0, "{rep:?}");
    assert_eq!(rep.no_fly_cells, n);
    // A segment along the top row crosses the NoData wedge there.
    let top = kept.extent_m().max.y_m - 0.5 * kept.cell_height_m();
    let l = kept.void_length_m(
        LocalPoint::new(0.0, top),
        LocalPoint::new(kept.extent_m().max.x_m, top),
    );
    assert!(l > 0.0, "{rep:?}");
    let e = Dem::open(dir().join("laea_warped_edges.tif"))
        .unwrap()
        .apply_nodata_rule(NodataRule::Error)
        .unwrap_err();
    assert!(e.to_string().contains(&format!("{n} NoData cells")), "{e}");
}

// With the `gdal` feature these files open through GDAL instead (tests/gdal_feature.rs).
#[cfg(not(feature = "gdal"))]
#[test]
fn refused_encodings_name_the_feature_and_the_conversion() {
    let r = reference();
    let refused = r["refused"].as_object().unwrap();
    assert!(refused.len() >= 2);
    for (name, feature) in refused {
        let e = Dem::open(dir().join(name)).unwrap_err().to_string();
        assert!(e.contains(name.as_str()), "{e}");
        assert!(e.contains(feature.as_str().unwrap()), "{name}: {e}");
        assert!(e.contains("gdal_translate"), "{name}: {e}");
        assert_eq!(e.lines().count(), 1, "{e}");
    }
}
