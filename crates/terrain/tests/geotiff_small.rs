//! GeoTIFF reader on small rasters the tests write themselves: strips, tiles, int16, uint16,
//! float32, PixelIsPoint, NoData, EPSG / user-defined / geographic CRSs, LZW and deflate (via
//! the `tiff` crate's encoder), and corrupt or truncated files (errors, never panics).

use std::io::Cursor;
use std::path::Path;

use terrain::geotiff::read_geotiff_from;
use terrain::geotiff_write::{encode_geotiff, write_geotiff, Layout, SampleKind, WriteOptions};
use terrain::{Crs, Dem, DemError, GeoReference, LocalPoint, RasterCell, RasterType, ReadLimits};

fn sample_dem(rows: usize, cols: usize, integral: bool) -> Dem {
    let h: Vec<f32> = (0..rows * cols)
        .map(|i| {
            let (r, c) = ((i / cols) as f32, (i % cols) as f32);
            if integral {
                (100.0 + 3.0 * r - 2.0 * c) as i32 as f32
            } else {
                100.25 + 0.5 * r - 0.125 * c
            }
        })
        .collect();
    Dem::new(rows, cols, 10.0, 10.0, h, None).unwrap()
}

fn utm(dem: Dem, raster_type: RasterType) -> Dem {
    dem.with_georef(GeoReference {
        crs: Crs::ProjectedEpsg {
            code: 32633,
            citation: None,
        },
        top_left_x: 400_000.0,
        top_left_y: 5_000_000.0,
        pixel_scale_x: 10.0,
        pixel_scale_y: 10.0,
        raster_type,
    })
}

fn read_bytes(bytes: &[u8]) -> Result<Dem, DemError> {
    read_geotiff_from(
        Cursor::new(bytes),
        bytes.len() as u64,
        Path::new("<test>"),
        &ReadLimits::default(),
    )
}

#[test]
fn strips_and_tiles_round_trip_f32_i16_u16() {
    let layouts = [
        Layout::Strips { rows_per_strip: 1 },
        Layout::Strips { rows_per_strip: 4 },
        Layout::Tiles {
            width: 16,
            height: 16,
        },
        Layout::Tiles {
            width: 32,
            height: 16,
        },
    ];
    for kind in [SampleKind::F32, SampleKind::I16, SampleKind::U16] {
        for layout in layouts {
            let dem = utm(
                sample_dem(23, 37, kind != SampleKind::F32),
                RasterType::PixelIsArea,
            );
            let opts = WriteOptions {
                sample: kind,
                layout,
                nodata_text: None,
            };
            let back = read_bytes(&encode_geotiff(&dem, &opts).unwrap())
                .unwrap_or_else(|e| panic!("{kind:?} {layout:?}: {e}"));
            assert_eq!(back.heights(), dem.heights(), "{kind:?} {layout:?}");
            assert_eq!((back.rows(), back.cols()), (23, 37));
            assert_eq!((back.cell_width_m(), back.cell_height_m()), (10.0, 10.0));
            let g = back.georef().unwrap();
            assert_eq!(
                g.crs,
                Crs::ProjectedEpsg {
                    code: 32633,
                    citation: None
                }
            );
            assert!((g.top_left_x - 400_000.0).abs() < 1e-6);
            assert!((g.top_left_y - 5_000_000.0).abs() < 1e-6);
        }
    }
}

#[test]
fn pixel_is_point_tiepoint_is_shifted_half_a_cell() {
    let dem = utm(sample_dem(5, 6, false), RasterType::PixelIsPoint);
    let bytes = encode_geotiff(&dem, &WriteOptions::default()).unwrap();
    // The file stores the *centre* of pixel (0, 0): 400005, 4999995.
    let tie_at = bytes
        .windows(8)
        .position(|w| w == 400_005.0f64.to_le_bytes())
        .expect("tiepoint holds the pixel centre");
    assert_eq!(
        &bytes[tie_at + 8..tie_at + 16],
        &4_999_995.0f64.to_le_bytes()
    );
    let back = read_bytes(&bytes).unwrap();
    let g = back.georef().unwrap();
    assert_eq!(g.raster_type, RasterType::PixelIsPoint);
    assert!((g.top_left_x - 400_000.0).abs() < 1e-6, "{}", g.top_left_x);
    assert!((g.top_left_y - 5_000_000.0).abs() < 1e-6);
    // The centre of cell (0, 0) maps to the tiepoint.
    let (e, n) = back
        .to_map(back.cell_centre(RasterCell::new(0, 0)))
        .unwrap();
    assert!((e - 400_005.0).abs() < 1e-6 && (n - 4_999_995.0).abs() < 1e-6);
}

#[test]
fn nodata_int16_and_f32() {
    let mut dem = sample_dem(4, 4, true);
    let mut h = dem.heights().to_vec();
    h[5] = -32768.0;
    dem = Dem::new(4, 4, 10.0, 10.0, h, Some(-32768.0)).unwrap();
    let dem = utm(dem, RasterType::PixelIsArea);
    let opts = WriteOptions {
        sample: SampleKind::I16,
        ..WriteOptions::default()
    };
    let back = read_bytes(&encode_geotiff(&dem, &opts).unwrap()).unwrap();
    assert_eq!(back.nodata(), Some(-32768.0));
    assert_eq!(back.height_at(RasterCell::new(1, 1)), None);
    assert_eq!(back.stats().nodata_count, 1);
    let p = back.cell_centre(RasterCell::new(1, 1));
    assert!(matches!(
        back.sample_bilinear(p),
        Err(DemError::NoData { row: 1, col: 1, .. })
    ));

    // f32 with GDAL's text for -3.4028230607370965e38 (rounds to f32, not f32::MIN).
    let nd = "-3.40282299999999995e+38".parse::<f64>().unwrap() as f32;
    let mut h = vec![1.5f32; 9];
    h[0] = nd;
    let dem = utm(
        Dem::new(3, 3, 10.0, 10.0, h, None).unwrap(),
        RasterType::PixelIsArea,
    );
    let opts = WriteOptions {
        nodata_text: Some("-3.40282299999999995e+38".into()),
        ..WriteOptions::default()
    };
    let back = read_bytes(&encode_geotiff(&dem, &opts).unwrap()).unwrap();
    assert_eq!(back.nodata(), Some(nd));
    assert_eq!(back.stats().nodata_count, 1);
    assert_eq!(back.stats().min_m, 1.5);
}

#[test]
fn user_defined_and_geographic_crs() {
    let dem = sample_dem(3, 3, false).with_georef(GeoReference {
        crs: Crs::UserDefinedProjected {
            projection_code: Some(16033),
            datum_code: Some(6326),
            linear_unit_code: Some(9001),
            equivalent_epsg: None,
            citation: Some("WGS 84 / UTM zone 33N".into()),
        },
        top_left_x: 500_000.0,
        top_left_y: 30.0,
        pixel_scale_x: 10.0,
        pixel_scale_y: 10.0,
        raster_type: RasterType::PixelIsArea,
    });
    let back = read_bytes(&encode_geotiff(&dem, &WriteOptions::default()).unwrap()).unwrap();
    let crs = &back.georef().unwrap().crs;
    assert_eq!(crs.epsg(), Some(32633));
    assert_eq!(
        crs.describe(),
        "user-defined, equivalent to EPSG:32633 (WGS 84 / UTM zone 33N)"
    );
    // Bottom-left corner is on the equator at the central meridian of zone 33 (15°E).
    let ll = back.to_wgs84(LocalPoint::new(0.0, 0.0)).unwrap();
    assert!(
        ll.lat_deg.abs() < 1e-9 && (ll.lon_deg - 15.0).abs() < 1e-9,
        "{ll:?}"
    );

    // Linear unit in feet: cell size converted, no EPSG equivalence (UTM codes are metres).
    let feet = sample_dem(3, 3, false).with_georef(GeoReference {
        crs: Crs::UserDefinedProjected {
            projection_code: Some(16033),
            datum_code: Some(6326),
            linear_unit_code: Some(9002),
            equivalent_epsg: None,
            citation: None,
        },
        top_left_x: 0.0,
        top_left_y: 30.0,
        pixel_scale_x: 10.0,
        pixel_scale_y: 10.0,
        raster_type: RasterType::PixelIsArea,
    });
    let back = read_bytes(&encode_geotiff(&feet, &WriteOptions::default()).unwrap()).unwrap();
    assert!((back.cell_width_m() - 3.048).abs() < 1e-12);
    assert_eq!(back.georef().unwrap().crs.epsg(), None);
    assert_eq!(back.to_wgs84(LocalPoint::new(0.0, 0.0)), None);

    let geo = Dem::new(2, 4, 1.0, 1.0, vec![0.0; 8], None)
        .unwrap()
        .with_georef(GeoReference {
            crs: Crs::Geographic { code: Some(4326) },
            top_left_x: 105.0,
            top_left_y: -10.0,
            pixel_scale_x: 0.001,
            pixel_scale_y: 0.001,
            raster_type: RasterType::PixelIsArea,
        });
    let back = read_bytes(&encode_geotiff(&geo, &WriteOptions::default()).unwrap()).unwrap();
    assert_eq!(
        back.georef().unwrap().crs,
        Crs::Geographic { code: Some(4326) }
    );
    // 0.001° of longitude at 10°S ≈ 109.6 m; of latitude ≈ 110.6 m.
    assert!(
        (back.cell_width_m() - 109.64).abs() < 0.05,
        "{}",
        back.cell_width_m()
    );
    assert!(
        (back.cell_height_m() - 110.59).abs() < 0.05,
        "{}",
        back.cell_height_m()
    );
    let ne = back.to_wgs84(back.extent_m().max).unwrap();
    assert!((ne.lat_deg - -10.0).abs() < 1e-12 && (ne.lon_deg - 105.004).abs() < 1e-12);
}

/// The `tiff` crate's own encoder with LZW and deflate strips, georeferenced with a
/// ModelTransformation matrix.
#[test]
fn compressed_files_from_the_tiff_encoder() {
    use tiff::encoder::{colortype, compression, TiffEncoder};
    use tiff::tags::Tag;
    let (w, h) = (40u32, 30u32);
    let data: Vec<f32> = (0..w * h).map(|i| (i % 97) as f32 * 0.75 - 3.0).collect();
    let data_i16: Vec<i16> = (0..w * h).map(|i| (i % 1000) as i16 - 500).collect();
    for which in 0..4 {
        let mut buf = Cursor::new(Vec::new());
        {
            let mut enc = TiffEncoder::new(&mut buf).unwrap();
            macro_rules! go {
                ($ct:ty, $comp:expr, $data:expr) => {{
                    let mut img = enc
                        .new_image_with_compression::<$ct, _>(w, h, $comp)
                        .unwrap();
                    img.rows_per_strip(7).unwrap();
                    let m: [f64; 16] = [
                        2.0, 0.0, 0.0, 1000.0, 0.0, -2.0, 0.0, 2000.0, 0.0, 0.0, 0.0, 0.0, 0.0,
                        0.0, 0.0, 1.0,
                    ];
                    img.encoder()
                        .write_tag(Tag::ModelTransformationTag, &m[..])
                        .unwrap();
                    img.encoder().write_tag(Tag::GdalNodata, "-500").unwrap();
                    img.write_data($data).unwrap();
                }};
            }
            match which {
                0 => go!(colortype::Gray32Float, compression::Lzw, &data),
                1 => go!(
                    colortype::Gray32Float,
                    compression::Deflate::default(),
                    &data
                ),
                2 => go!(colortype::GrayI16, compression::Lzw, &data_i16),
                _ => go!(
                    colortype::GrayI16,
                    compression::Deflate::default(),
                    &data_i16
                ),
            }
        }
        let bytes = buf.into_inner();
        let dem = read_bytes(&bytes).unwrap_or_else(|e| panic!("case {which}: {e}"));
        let want: Vec<f32> = if which < 2 {
            data.clone()
        } else {
            data_i16.iter().map(|&v| f32::from(v)).collect()
        };
        assert_eq!(dem.heights(), &want[..], "case {which}");
        assert_eq!((dem.cell_width_m(), dem.cell_height_m()), (2.0, 2.0));
        let g = dem.georef().unwrap();
        assert_eq!((g.top_left_x, g.top_left_y), (1000.0, 2000.0));
        assert_eq!(dem.nodata(), Some(-500.0));
        assert_eq!(dem.stats().nodata_count, if which < 2 { 0 } else { 2 });
    }
}

fn christmas_bytes() -> Option<Vec<u8>> {
    let p = testkit::shared_file("data/ChrismasTerrain.tif")?;
    Some(std::fs::read(p).unwrap())
}

#[test]
fn truncated_copies_of_the_shared_file_are_errors() {
    let Some(full) = christmas_bytes() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    // Inside the header, inside the pixel block (strips past the end), one byte short.
    for len in [0usize, 3, 7, 8, 100, 7626, 7627, 500_000, full.len() - 1] {
        let path = dir.path().join(format!("cut{len}.tif"));
        std::fs::write(&path, &full[..len]).unwrap();
        let err = Dem::open(&path).expect_err("truncated file must fail");
        let msg = err.to_string();
        assert!(msg.contains(&format!("cut{len}.tif")), "{msg}");
        if len >= 7626 {
            assert!(matches!(err, DemError::Truncated { .. }), "{len}: {msg}");
        }
    }
}

#[test]
fn oversized_declarations_are_refused_before_allocation() {
    let dem = utm(sample_dem(4, 5, false), RasterType::PixelIsArea);
    let one_strip = WriteOptions {
        layout: Layout::Strips { rows_per_strip: 4 },
        ..WriteOptions::default()
    };
    let mut bytes = encode_geotiff(&dem, &one_strip).unwrap();
    // Patch ImageWidth/ImageLength (LONG values in the IFD) to 200000 x 300000, in one strip.
    let ifd = u32::from_le_bytes(bytes[4..8].try_into().unwrap()) as usize;
    let n = u16::from_le_bytes(bytes[ifd..ifd + 2].try_into().unwrap()) as usize;
    for i in 0..n {
        let e = ifd + 2 + 12 * i;
        let tag = u16::from_le_bytes(bytes[e..e + 2].try_into().unwrap());
        let v = match tag {
            256 => 200_000u32,
            257 | 278 => 300_000,
            _ => continue,
        };
        bytes[e + 8..e + 12].copy_from_slice(&v.to_le_bytes());
    }
    match read_bytes(&bytes) {
        Err(DemError::TooLarge {
            rows: 300_000,
            cols: 200_000,
            ..
        }) => {}
        other => panic!("expected TooLarge, got {other:?}"),
    }
    // Custom limits apply too.
    let small = ReadLimits {
        max_side: 100,
        max_cells: 10,
    };
    let ok = encode_geotiff(&dem, &WriteOptions::default()).unwrap();
    let err = read_geotiff_from(
        Cursor::new(&ok),
        ok.len() as u64,
        Path::new("x.tif"),
        &small,
    )
    .unwrap_err();
    assert!(
        err.to_string()
            .contains("at most 100 per side and 10 cells"),
        "{err}"
    );
}

#[test]
fn strip_offset_past_end_of_file_is_truncation() {
    let dem = utm(sample_dem(4, 5, false), RasterType::PixelIsArea);
    let mut bytes = encode_geotiff(
        &dem,
        &WriteOptions {
            sample: SampleKind::F32,
            layout: Layout::Strips { rows_per_strip: 4 },
            nodata_text: None,
        },
    )
    .unwrap();
    // One strip: its offset is the inline value of tag 273.
    let ifd = u32::from_le_bytes(bytes[4..8].try_into().unwrap()) as usize;
    let n = u16::from_le_bytes(bytes[ifd..ifd + 2].try_into().unwrap()) as usize;
    for i in 0..n {
        let e = ifd + 2 + 12 * i;
        if u16::from_le_bytes(bytes[e..e + 2].try_into().unwrap()) == 273 {
            bytes[e + 8..e + 12].copy_from_slice(&1_000_000u32.to_le_bytes());
        }
    }
    match read_bytes(&bytes) {
        Err(DemError::Truncated { needed, .. }) => assert_eq!(needed, 1_000_000 + 80),
        other => panic!("expected Truncated, got {other:?}"),
    }
}

#[test]
fn corrupted_bytes_never_panic() {
    // Deterministic byte-level corruption of a small tiled file: every single-byte change in
    // the IFD region and a sweep over the data must give Ok or Err, never a panic.
    let dem = utm(sample_dem(20, 20, true), RasterType::PixelIsPoint);
    let opts = WriteOptions {
        sample: SampleKind::I16,
        layout: Layout::Tiles {
            width: 16,
            height: 16,
        },
        nodata_text: Some("-1".into()),
    };
    let good = encode_geotiff(&dem, &opts).unwrap();
    let ifd = u32::from_le_bytes(good[4..8].try_into().unwrap()) as usize;
    let mut count = 0;
    for pos in (0..good.len()).filter(|&p| p < 8 || p >= ifd || p % 61 == 0) {
        for v in [0x00u8, 0xff, 0x7f, 0x80, 0x01] {
            let mut b = good.clone();
            if b[pos] == v {
                continue;
            }
            b[pos] = v;
            let _ = read_bytes(&b);
            count += 1;
        }
    }
    assert!(count > 500);
}

#[test]
fn writer_is_atomic_and_open_dispatches() {
    let dir = tempfile::tempdir().unwrap();
    let dem = utm(sample_dem(6, 7, false), RasterType::PixelIsArea);
    let path = dir.path().join("a.tif");
    write_geotiff(&dem, &path, &WriteOptions::default()).unwrap();
    let back = Dem::open(&path).unwrap();
    assert_eq!(back.heights(), dem.heights());
    // No temporary file is left behind.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    // Not a DEM at all.
    let junk = dir.path().join("junk.bin");
    std::fs::write(&junk, b"hello world").unwrap();
    assert!(matches!(
        Dem::open(&junk),
        Err(DemError::Unsupported { .. })
    ));
    let fake = dir.path().join("fake.tif");
    std::fs::write(&fake, b"not a tiff").unwrap();
    assert!(Dem::open(&fake)
        .unwrap_err()
        .to_string()
        .contains("TIFF signature"));
    assert!(matches!(
        Dem::open(dir.path().join("missing.tif")),
        Err(DemError::Io { .. })
    ));
    // Integer writers refuse non-integral heights rather than rounding silently.
    let opts = WriteOptions {
        sample: SampleKind::I16,
        ..WriteOptions::default()
    };
    assert!(encode_geotiff(&dem, &opts).is_err());
}

mod fuzz {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]
        /// Several random byte changes anywhere in a small strip file: Ok or Err, no panic.
        #[test]
        fn random_corruption_is_handled(edits in proptest::collection::vec((0usize..10_000, any::<u8>()), 1..6), cut in 0usize..2000) {
            let dem = utm(sample_dem(9, 11, false), RasterType::PixelIsArea);
            let mut b = encode_geotiff(&dem, &WriteOptions { nodata_text: Some("-9999".into()), ..WriteOptions::default() }).unwrap();
            for (pos, v) in edits {
                let n = b.len();
                b[pos % n] = v;
            }
            let keep = b.len().saturating_sub(cut % 64);
            let _ = read_bytes(&b[..keep]);
        }
    }
}

/// Every IFD entry of a strip file and of a tiled file, with its count or value replaced by
/// extreme numbers (0, 1, 0xffff, 0xffffffff …): an error or a valid DEM, never a panic.
#[test]
fn extreme_ifd_values_never_panic() {
    let dem = utm(sample_dem(20, 20, false), RasterType::PixelIsPoint);
    for layout in [
        Layout::Strips { rows_per_strip: 3 },
        Layout::Tiles {
            width: 16,
            height: 16,
        },
    ] {
        let opts = WriteOptions {
            layout,
            nodata_text: Some("-1".into()),
            ..WriteOptions::default()
        };
        let good = encode_geotiff(&dem, &opts).unwrap();
        let ifd = u32::from_le_bytes(good[4..8].try_into().unwrap()) as usize;
        let n = u16::from_le_bytes(good[ifd..ifd + 2].try_into().unwrap()) as usize;
        for i in 0..n {
            let e = ifd + 2 + 12 * i;
            for field in [4usize, 8] {
                for v in [0u32, 1, 2, 0xffff, 0x1_0000, 0x7fff_ffff, 0xffff_ffff] {
                    let mut b = good.clone();
                    b[e + field..e + field + 4].copy_from_slice(&v.to_le_bytes());
                    let _ = read_bytes(&b);
                }
            }
            // The type field too.
            for t in [0u16, 1, 2, 5, 12, 13, 16, 99] {
                let mut b = good.clone();
                b[e + 2..e + 4].copy_from_slice(&t.to_le_bytes());
                let _ = read_bytes(&b);
            }
        }
    }
}
