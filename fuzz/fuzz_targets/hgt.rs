//! Fuzzes the SRTM `.hgt` reader `terrain::hgt::read_hgt_from` (bytes + south-west corner).
//!
//! Input layout: byte 0 chooses raw mode (the remaining bytes are the tile, so almost every
//! length is wrong and must be refused) or, when its low 3 bits are 001, tiled mode (the
//! remaining bytes are repeated to a full 1201² tile, so the success path is fuzzed too);
//! bytes 1 and 2 give the corner's latitude and longitude (whole degrees, including invalid
//! ones).
//!
//! Properties: a successful read is 1201² or 3601² heights, each equal to the big-endian i16
//! at its offset (−32768 = NoData; checked for the first repetitions of the body and every
//! 997th sample after), with finite positive cell sizes and a valid corner; every error names
//! the path given.

#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;
use terrain::hgt::{read_hgt_from, HGT_3ARCSEC_BYTES, HGT_VOID};
use terrain::{LatLon, ReadLimits};

const PATH: &str = "N00E000-fuzz.hgt";

fuzz_target!(|data: &[u8]| {
    if data.len() < 3 {
        return;
    }
    // A full tile costs ~50 ms under the sanitizer: one input in eight takes that path.
    let tiled = data[0] & 7 == 1;
    let lat = f64::from(data[1] as i8);
    let lon = f64::from(data[2] as i8) * 1.5;
    let body = &data[3..];
    let bytes: Vec<u8> = if tiled && !body.is_empty() {
        let n = HGT_3ARCSEC_BYTES as usize;
        let mut v = Vec::with_capacity(n + body.len());
        while v.len() < n {
            v.extend_from_slice(body);
        }
        v.truncate(n);
        v
    } else {
        body.to_vec()
    };
    let limits = ReadLimits::default();
    match read_hgt_from(&bytes, LatLon::new(lat, lon), Path::new(PATH), &limits) {
        Ok(dem) => {
            assert!(matches!(dem.rows(), 1201 | 3601) && dem.rows() == dem.cols());
            assert_eq!(dem.heights().len() * 2, bytes.len());
            assert_eq!(dem.nodata(), Some(f32::from(HGT_VOID)));
            // Every sample of the first repetitions of the body, then a sparse stride.
            let h = dem.heights();
            let dense = (body.len() * 2).min(h.len());
            for i in (0..dense).chain((dense..h.len()).step_by(997)) {
                let v = i16::from_be_bytes([bytes[2 * i], bytes[2 * i + 1]]);
                assert_eq!(h[i].to_bits(), f32::from(v).to_bits(), "sample {i}");
            }
            for c in [dem.cell_width_m(), dem.cell_height_m()] {
                assert!(c.is_finite() && c > 0.0, "cell size {c}");
            }
            assert!((-90.0..90.0).contains(&lat) && (-180.0..180.0).contains(&lon));
        }
        Err(e) => {
            let msg = e.to_string();
            assert!(msg.contains(PATH), "error does not name the file: {msg}");
        }
    }
});
