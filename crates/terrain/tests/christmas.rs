//! Oracle test: the shared SPSO DEM `data/ChrismasTerrain.tif`, against the facts recorded in
//! `shared/data/ChrismasTerrain.md` (size, exact f32 samples, NoData, georeferencing).

use terrain::{Crs, Dem, LocalPoint, RasterCell, RasterType};

fn open() -> Option<Dem> {
    let path = testkit::shared_file("data/ChrismasTerrain.tif")?;
    Some(Dem::open(&path).unwrap_or_else(|e| panic!("{e}")))
}

#[test]
fn size_cell_and_exact_samples() {
    let Some(dem) = open() else { return };
    assert_eq!((dem.cols(), dem.rows()), (1045, 879));
    assert_eq!((dem.cell_width_m(), dem.cell_height_m()), (5.0, 5.0));
    // 1-based (row, col) as SPSO indexes them; the exact decimals of the stored f32 values
    // (ChrismasTerrain.md), which f64 holds exactly, so `==` checks the f32 bit for bit.
    let table: [(usize, usize, f64); 8] = [
        (1, 1, 117.203_048_706_054_69),
        (100, 200, 216.926_116_943_359_38),
        (800, 800, 166.527_450_561_523_44),
        (200, 150, 239.107_894_897_460_94),
        (550, 900, 202.602_645_874_023_44),
        (879, 1045, 219.574_996_948_242_2),
        (500, 350, 204.137_100_219_726_56),
        (274, 118, 231.608_779_907_226_56),
    ];
    for (r, c, want) in table {
        let cell = RasterCell::from_one_based(r, c).unwrap();
        let got = dem.height_at(cell).unwrap();
        assert_eq!(f64::from(got), want, "H({r},{c})");
        // The pixel centre samples to the same value, bilinear or nearest.
        let p = dem.cell_centre(cell);
        assert_eq!(dem.sample_bilinear(p).unwrap(), want);
        assert_eq!(dem.sample_nearest(p).unwrap(), want);
    }
}

#[test]
fn spso_round_lookup_gives_the_table_values() {
    let Some(dem) = open() else { return };
    // SPSO's start and goal (x = column, y = row), also a hair off the centre.
    let cases = [
        (200.0, 100.0, 216.926_116_943_359_38),
        (800.4, 799.6, 166.527_450_561_523_44),
    ];
    for (x, y, want) in cases {
        let cell = RasterCell::from_spso_round(x, y).unwrap();
        assert_eq!(dem.height_at(cell).map(f64::from), Some(want));
    }
    assert_eq!(
        dem.height_at(RasterCell::from_spso_round(1046.0, 1.0).unwrap()),
        None
    );
}

#[test]
fn nodata_and_statistics() {
    let Some(dem) = open() else { return };
    let want = "-3.40282299999999995e+38".parse::<f64>().unwrap() as f32;
    assert_eq!(dem.nodata(), Some(want));
    assert_eq!(f64::from(want), -3.402_823_060_737_096_5e38);
    assert_ne!(dem.nodata(), Some(f32::MIN));
    let s = dem.stats();
    assert_eq!(s.nodata_count, 0);
    assert_eq!(s.valid_count, 918_555);
    assert!((s.min_m - 48.92).abs() < 0.01, "min {}", s.min_m);
    assert!((s.max_m - 296.04).abs() < 0.01, "max {}", s.max_m);
    assert!((s.mean_m - 198.57).abs() < 0.01, "mean {}", s.mean_m);
}

#[test]
fn georeference_is_user_defined_mga48() {
    let Some(dem) = open() else { return };
    let g = dem.georef().expect("georeferenced");
    assert_eq!(g.raster_type, RasterType::PixelIsArea);
    assert!((g.top_left_x - 566_710.0).abs() < 1e-6, "{}", g.top_left_x);
    assert!(
        (g.top_left_y - 8_842_640.0).abs() < 1e-6,
        "{}",
        g.top_left_y
    );
    assert_eq!((g.pixel_scale_x, g.pixel_scale_y), (5.0, 5.0));
    match &g.crs {
        Crs::UserDefinedProjected {
            projection_code,
            datum_code,
            linear_unit_code,
            equivalent_epsg,
            ..
        } => {
            assert_eq!(*projection_code, Some(16148));
            assert_eq!(*datum_code, Some(6283));
            assert_eq!(*linear_unit_code, Some(9001));
            assert_eq!(*equivalent_epsg, Some(28348));
        }
        other => panic!("expected a user-defined CRS, got {other:?}"),
    }
    let text = g.crs.describe();
    assert!(
        text.starts_with("user-defined, equivalent to EPSG:28348"),
        "{text}"
    );
    assert!(g.crs.datum_note().unwrap().contains("1-2 m"));
    // Extent E 566710–571935, N 8838245–8842640.
    let (e0, n0) = dem.to_map(LocalPoint::new(0.0, 0.0)).unwrap();
    let ext = dem.extent_m();
    let (e1, n1) = dem.to_map(ext.max).unwrap();
    assert!((e0 - 566_710.0).abs() < 1e-6 && (n0 - 8_838_245.0).abs() < 1e-6);
    assert!((e1 - 571_935.0).abs() < 1e-6 && (n1 - 8_842_640.0).abs() < 1e-6);
    assert_eq!((ext.width_m(), ext.height_m()), (5225.0, 4395.0));
}

#[test]
fn corners_fall_on_christmas_island() {
    let Some(dem) = open() else { return };
    let ext = dem.extent_m();
    let sw = dem.to_wgs84(ext.min).unwrap();
    let ne = dem.to_wgs84(ext.max).unwrap();
    // "about 10.469°S–10.509°S and 105.610°E–105.657°E" (ChrismasTerrain.md)
    assert!((sw.lat_deg - -10.509).abs() < 6e-4, "{sw:?}");
    assert!((ne.lat_deg - -10.469).abs() < 6e-4, "{ne:?}");
    assert!((sw.lon_deg - 105.610).abs() < 6e-4, "{sw:?}");
    assert!((ne.lon_deg - 105.657).abs() < 6e-4, "{ne:?}");
    // Round trip through our forward UTM to well under a millimetre.
    let zone = dem.georef().unwrap().crs.utm_zone().unwrap();
    for p in [ext.min, ext.max, LocalPoint::new(1234.5, 2345.6)] {
        let ll = dem.to_wgs84(p).unwrap();
        let (e, n) = terrain::tm::utm_forward(zone, ll);
        let (e0, n0) = dem.to_map(p).unwrap();
        assert!((e - e0).hypot(n - n0) < 1e-3);
    }
}
