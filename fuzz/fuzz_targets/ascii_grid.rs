//! Fuzzes `terrain::ascii_grid::read_ascii_grid_from` (Esri ASCII grid) on arbitrary bytes
//! with the default `ReadLimits`.
//!
//! Properties: a successful read has ncols × nrows heights within the limits, finite positive
//! cell sizes, a finite model-frame extent and a finite corner; every error message names the
//! path given.

#![no_main]

use std::io::Cursor;
use std::path::Path;

use libfuzzer_sys::fuzz_target;
use terrain::ascii_grid::read_ascii_grid_from;
use terrain::ReadLimits;

const PATH: &str = "fuzz-input.asc";

fuzz_target!(|data: &[u8]| {
    let limits = ReadLimits::default();
    match read_ascii_grid_from(Cursor::new(data), Path::new(PATH), &limits) {
        Ok(dem) => {
            assert_eq!(dem.heights().len(), dem.rows() * dem.cols());
            assert!(dem.rows() as u64 <= limits.max_side && dem.cols() as u64 <= limits.max_side);
            for c in [dem.cell_width_m(), dem.cell_height_m()] {
                assert!(c.is_finite() && c > 0.0, "cell size {c}");
            }
            let ext = dem.extent_m().max;
            assert!(ext.x_m.is_finite() && ext.y_m.is_finite(), "extent {ext:?}");
            let g = dem.georef().expect("ASCII grids always carry their corner");
            assert!(
                g.top_left_x.is_finite() && g.top_left_y.is_finite(),
                "corner ({}, {})",
                g.top_left_x,
                g.top_left_y
            );
        }
        Err(e) => {
            let msg = e.to_string();
            assert!(msg.contains(PATH), "error does not name the file: {msg}");
        }
    }
});
