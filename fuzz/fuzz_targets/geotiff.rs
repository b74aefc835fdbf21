//! Fuzzes `terrain::geotiff::read_geotiff_from` on arbitrary bytes (a `Cursor`, default
//! `ReadLimits`).
//!
//! Properties beyond "no panic, no hang, no huge allocation": a successful read has
//! rows × cols heights, a size the tiff decoder reports for the same bytes and the limits
//! accept, finite positive cell sizes and a finite model-frame extent; every error message
//! names the path given.

#![no_main]

use std::io::Cursor;
use std::path::Path;

use libfuzzer_sys::fuzz_target;
use terrain::geotiff::read_geotiff_from;
use terrain::ReadLimits;

const PATH: &str = "fuzz-input.tif";

fuzz_target!(|data: &[u8]| {
    let limits = ReadLimits::default();
    match read_geotiff_from(
        Cursor::new(data),
        data.len() as u64,
        Path::new(PATH),
        &limits,
    ) {
        Ok(dem) => {
            assert_eq!(dem.heights().len(), dem.rows() * dem.cols());
            assert!(dem.rows() as u64 <= limits.max_side && dem.cols() as u64 <= limits.max_side);
            let (w, h) = tiff::decoder::Decoder::new(Cursor::new(data))
                .and_then(|mut d| d.dimensions())
                .expect("the reader accepted bytes the tiff decoder cannot size");
            assert_eq!((dem.cols(), dem.rows()), (w as usize, h as usize));
            for c in [dem.cell_width_m(), dem.cell_height_m()] {
                assert!(c.is_finite() && c > 0.0, "cell size {c}");
            }
            let ext = dem.extent_m().max;
            assert!(ext.x_m.is_finite() && ext.y_m.is_finite(), "extent {ext:?}");
        }
        Err(e) => {
            let msg = e.to_string();
            assert!(msg.contains(PATH), "error does not name the file: {msg}");
        }
    }
});
