//! Writes seed inputs for the fuzz targets into `CORPUS_ROOT/<target>/`, for what the
//! project's own test folders do not hold as files: small valid GeoTIFFs of every layout,
//! sample type, CRS and compression the reader supports, ASCII grids (corner and centre
//! forms), and `.hgt` and CSV inputs in the hgt and csv_matrix targets' layouts. All are
//! generated here (no third-party data). Usage: `fuzz-seeds CORPUS_ROOT` (run.sh calls it).

use std::io::Cursor;
use std::path::{Path, PathBuf};

use terrain::geotiff_write::{encode_geotiff, Layout, SampleKind, WriteOptions};
use terrain::{Crs, Dem, GeoReference, RasterType};

fn dem(rows: usize, cols: usize) -> Dem {
    let h = (0..rows * cols)
        .map(|i| (i % 37) as f32 * 3.0 - 20.0)
        .collect();
    Dem::new(rows, cols, 10.0, 10.0, h, Some(-9999.0)).expect("seed DEM")
}

fn write(dir: &Path, name: &str, bytes: &[u8]) {
    std::fs::create_dir_all(dir).expect("create corpus folder");
    std::fs::write(dir.join(name), bytes).expect("write seed");
}

fn geotiffs(dir: &Path) {
    let crss = [
        Crs::ProjectedEpsg {
            code: 32633,
            citation: None,
        },
        Crs::Geographic { code: Some(4326) },
        Crs::UserDefinedProjected {
            projection_code: Some(16033),
            datum_code: Some(6326),
            linear_unit_code: Some(9001),
            equivalent_epsg: None,
            citation: Some("UTM 33N".into()),
        },
    ];
    let mut n = 0;
    for (ci, crs) in crss.iter().enumerate() {
        let scale = if ci == 1 { 0.001 } else { 10.0 };
        for raster_type in [RasterType::PixelIsArea, RasterType::PixelIsPoint] {
            let d = dem(5, 7).with_georef(GeoReference {
                crs: crs.clone(),
                top_left_x: if ci == 1 { 105.0 } else { 400_000.0 },
                top_left_y: if ci == 1 { -10.0 } else { 5_000_000.0 },
                pixel_scale_x: scale,
                pixel_scale_y: scale,
                raster_type,
            });
            for sample in [SampleKind::F32, SampleKind::I16, SampleKind::U16] {
                for layout in [
                    Layout::Strips { rows_per_strip: 2 },
                    Layout::Tiles {
                        width: 16,
                        height: 16,
                    },
                ] {
                    let mut d = d.clone();
                    if sample == SampleKind::U16 {
                        d = Dem::new(5, 7, 10.0, 10.0, vec![7.0; 35], None)
                            .expect("seed DEM")
                            .with_georef(d.georef().expect("georef").clone());
                    }
                    let opts = WriteOptions {
                        sample,
                        layout,
                        nodata_text: None,
                    };
                    let bytes = encode_geotiff(&d, &opts).expect("encode seed");
                    write(dir, &format!("gen-{n:02}.tif"), &bytes);
                    n += 1;
                }
            }
        }
    }
    // Compressed and 8/32/64-bit files, from the tiff encoder.
    use tiff::encoder::{colortype, compression, TiffEncoder};
    use tiff::tags::Tag;
    let (w, h) = (9u32, 6u32);
    let m: [f64; 16] = [
        2.0, 0.0, 0.0, 1000.0, 0.0, -2.0, 0.0, 2000.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    ];
    let f: Vec<f32> = (0..w * h).map(|i| i as f32 * 0.5).collect();
    let f64s: Vec<f64> = (0..w * h).map(|i| f64::from(i) * 0.25).collect();
    let i16s: Vec<i16> = (0..w * h).map(|i| i as i16 - 20).collect();
    let u8s: Vec<u8> = (0..w * h).map(|i| i as u8).collect();
    let u32s: Vec<u32> = (0..w * h).collect();
    for which in 0..8 {
        let mut buf = Cursor::new(Vec::new());
        {
            let mut enc = TiffEncoder::new(&mut buf).expect("encoder");
            macro_rules! go {
                ($ct:ty, $comp:expr, $data:expr) => {{
                    let mut img = enc
                        .new_image_with_compression::<$ct, _>(w, h, $comp)
                        .expect("image");
                    img.rows_per_strip(4).expect("rows per strip");
                    img.encoder()
                        .write_tag(Tag::ModelTransformationTag, &m[..])
                        .expect("tag");
                    img.encoder().write_tag(Tag::GdalNodata, "-5").expect("tag");
                    img.write_data($data).expect("data");
                }};
            }
            match which {
                0 => go!(colortype::Gray32Float, compression::Lzw, &f),
                1 => go!(colortype::Gray32Float, compression::Deflate::default(), &f),
                2 => go!(colortype::GrayI16, compression::Packbits, &i16s),
                3 => go!(colortype::Gray64Float, compression::Uncompressed, &f64s),
                4 => go!(colortype::Gray8, compression::Lzw, &u8s),
                5 => go!(colortype::Gray32, compression::Deflate::default(), &u32s),
                6 => go!(colortype::GrayI16, compression::Uncompressed, &i16s),
                _ => go!(colortype::Gray8, compression::Packbits, &u8s),
            }
        }
        write(dir, &format!("enc-{which}.tif"), &buf.into_inner());
    }
}

fn main() {
    let root = PathBuf::from(
        std::env::args_os()
            .nth(1)
            .expect("usage: fuzz-seeds CORPUS_ROOT"),
    );
    geotiffs(&root.join("geotiff"));
    let asc = root.join("ascii_grid");
    write(
        &asc,
        "gen-corner.asc",
        b"ncols 4\nnrows 3\nxllcorner 100.5\nyllcorner -20\ncellsize 2.5\nNODATA_value -9999\n\
          1 2 3 4\n5 6 -9999 8\n9.5 1e2 -3 0\n",
    );
    write(
        &asc,
        "gen-centre.asc",
        b"NCOLS 2\r\nNROWS 2\r\nXLLCENTER 0\r\nYLLCENTER 0\r\nDX 1\r\nDY 2\r\n1 2\r\n3 4\r\n",
    );
    // hgt target layout: mode byte, lat, lon, then the body (tiled to a full 1201² tile).
    let hgt = root.join("hgt");
    write(
        &hgt,
        "gen-tiled.bin",
        &[1, 10, 70, 0x01, 0x2c, 0x80, 0x00, 0xff, 0xfe],
    );
    write(&hgt, "gen-raw.bin", &[0, 200, 200, 0x00, 0x10, 0x00, 0x20]);
    // csv_matrix target layout: width byte (7 = any width), then the text.
    let csv = root.join("csv_matrix");
    write(&csv, "gen-any.csv", b"\x071,2,3\n\n4.5, -6e-3 ,7E2\r\n");
    write(
        &csv,
        "gen-two.csv",
        b"\x02\xef\xbb\xbf0.1,-0.0\n1e300,5e-324\n",
    );
    write(&csv, "gen-bad.csv", b"\x031,,3\n1,2\nnan,inf,x\n");
}
