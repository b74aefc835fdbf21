//! With the `gdal` cargo feature (`cargo nextest run -p terrain --features gdal`, needs
//! libgdal-dev): what the pure-Rust readers refuse — LZMA and LERC GeoTIFFs, a VRT — opens
//! through GDAL and gives the same heights, georeference and lat/lon as the plain GeoTIFF.
#![cfg(feature = "gdal")]

use std::path::PathBuf;

use terrain::{Dem, LocalPoint};

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/gdal")
}

#[test]
fn refused_encodings_and_a_vrt_read_through_gdal_as_the_plain_file() {
    let plain = Dem::open(dir().join("utm33n_austria.tif")).unwrap();
    for name in ["fmt_lzma.tif", "fmt_lerc.tif", "utm33n_austria.vrt"] {
        let dem = Dem::open(dir().join(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(dem.heights(), plain.heights(), "{name}");
        assert_eq!((dem.cols(), dem.rows()), (plain.cols(), plain.rows()));
        assert_eq!(dem.cell_width_m(), plain.cell_width_m(), "{name}");
        assert_eq!(dem.georef().unwrap().crs.epsg(), Some(32633), "{name}");
        let g = dem.georef().unwrap();
        let pg = plain.georef().unwrap();
        assert!((g.top_left_x - pg.top_left_x).abs() < 1e-6, "{name}");
        assert!((g.top_left_y - pg.top_left_y).abs() < 1e-6, "{name}");
        let p = LocalPoint::new(123.0, 456.0);
        assert_eq!(dem.to_wgs84(p), plain.to_wgs84(p), "{name}");
    }
}
