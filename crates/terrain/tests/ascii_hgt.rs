//! Esri ASCII grid and SRTM `.hgt` readers on files the tests write.

use terrain::ascii_grid::write_ascii_grid;
use terrain::hgt::hgt_corner_from_name;
use terrain::{Crs, Dem, DemError, LocalPoint, RasterCell, RasterType};

#[test]
fn ascii_grid_round_trip_is_exact() {
    let dir = tempfile::tempdir().unwrap();
    let h: Vec<f32> = (0..35).map(|i| (i as f32).sqrt() * 13.7 - 2.5).collect();
    let mut h2 = h.clone();
    h2[7] = -9999.0;
    let dem = Dem::new(5, 7, 2.5, 2.5, h2, Some(-9999.0)).unwrap();
    let path = dir.path().join("g.asc");
    write_ascii_grid(&dem, &path).unwrap();
    let back = Dem::open(&path).unwrap();
    assert_eq!(back.heights(), dem.heights());
    assert_eq!((back.rows(), back.cols(), back.cell_width_m()), (5, 7, 2.5));
    assert_eq!(back.nodata(), Some(-9999.0));
    assert_eq!(back.height_at(RasterCell::new(1, 0)), None);
    assert_eq!(back.stats().nodata_count, 1);
    let g = back.georef().unwrap();
    assert_eq!(g.crs, Crs::Unknown);
    assert_eq!((g.top_left_x, g.top_left_y), (0.0, 12.5));
}

#[test]
fn ascii_grid_header_variants() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("v.txt");
    // Mixed-case keys, centre-registered origin, no NODATA line, values wrapped oddly.
    std::fs::write(
        &path,
        "NCOLS 3\nNRows 2\nXLLCENTER 1000\nyllCenter 2000\nCellSize 10\n1 2\n3 4 5\n6\n",
    )
    .unwrap();
    let dem = Dem::open(&path).unwrap();
    assert_eq!(dem.heights(), &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
    assert_eq!(dem.nodata(), None);
    let g = dem.georef().unwrap();
    assert_eq!((g.top_left_x, g.top_left_y), (995.0, 2015.0));
    // The south-west cell centre maps to (xllcenter, yllcenter).
    let (e, n) = dem.to_map(dem.cell_centre(RasterCell::new(1, 0))).unwrap();
    assert_eq!((e, n), (1000.0, 2000.0));
    // Row 0 is the north row: bilinear at the north-west centre gives 1.
    assert_eq!(
        dem.sample_bilinear(LocalPoint::new(5.0, 15.0)).unwrap(),
        1.0
    );
}

#[test]
fn ascii_grid_errors_name_the_problem() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&str, &str); 6] = [
        (
            "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3\n",
            "3 values",
        ),
        (
            "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3 4 5\n",
            "more than 4",
        ),
        (
            "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2\n3 x\n",
            "line 7: value \"x\"",
        ),
        (
            "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\n1 2 3 4\n",
            "cellsize missing",
        ),
        ("ncols -2\nnrows 2\n", "ncols = \"-2\""),
        (
            "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\nbanana 3\n1 2 3 4\n",
            "unknown header key \"banana\"",
        ),
    ];
    for (i, (text, want)) in cases.iter().enumerate() {
        let path = dir.path().join(format!("bad{i}.asc"));
        std::fs::write(&path, text).unwrap();
        let err = Dem::open(&path).unwrap_err();
        let msg = err.to_string();
        assert!(msg.contains(want), "case {i}: {msg}");
        assert!(msg.contains(&format!("bad{i}.asc")), "{msg}");
    }
    // A huge declared grid is refused before allocating.
    let path = dir.path().join("huge.asc");
    std::fs::write(
        &path,
        "ncols 90000\nnrows 90000\nxllcorner 0\nyllcorner 0\ncellsize 1\n1\n",
    )
    .unwrap();
    assert!(matches!(Dem::open(&path), Err(DemError::TooLarge { .. })));
}

fn hgt_bytes(side: usize, f: impl Fn(usize, usize) -> i16) -> Vec<u8> {
    let mut b = Vec::with_capacity(side * side * 2);
    for r in 0..side {
        for c in 0..side {
            b.extend(f(r, c).to_be_bytes());
        }
    }
    b
}

#[test]
fn hgt_round_trip_with_voids() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("S11E105.hgt");
    let value = |r: usize, c: usize| {
        if (r, c) == (600, 601) {
            -32768
        } else {
            (r as i16) - (c as i16) / 2
        }
    };
    std::fs::write(&path, hgt_bytes(1201, value)).unwrap();
    let dem = Dem::open(&path).unwrap();
    assert_eq!((dem.rows(), dem.cols()), (1201, 1201));
    for (r, c) in [(0, 0), (1200, 1200), (17, 900), (600, 600)] {
        assert_eq!(
            dem.height_at(RasterCell::new(r, c)),
            Some(f32::from(value(r, c)))
        );
    }
    assert_eq!(dem.height_at(RasterCell::new(600, 601)), None);
    assert_eq!(dem.stats().nodata_count, 1);
    let g = dem.georef().unwrap();
    assert_eq!(g.raster_type, RasterType::PixelIsPoint);
    assert_eq!(g.crs, Crs::Geographic { code: Some(4326) });
    // The north-west sample sits on 10°S, 105°E; the south-east one on 11°S, 106°E.
    let nw = dem
        .to_wgs84(dem.cell_centre(RasterCell::new(0, 0)))
        .unwrap();
    let se = dem
        .to_wgs84(dem.cell_centre(RasterCell::new(1200, 1200)))
        .unwrap();
    assert!(
        (nw.lat_deg - -10.0).abs() < 1e-9 && (nw.lon_deg - 105.0).abs() < 1e-9,
        "{nw:?}"
    );
    assert!(
        (se.lat_deg - -11.0).abs() < 1e-9 && (se.lon_deg - 106.0).abs() < 1e-9,
        "{se:?}"
    );
    // 3" spacing: about 92.6 m north-south; east-west 91.0 m at 10.5°S.
    assert!(
        (dem.cell_height_m() - 92.1).abs() < 0.5,
        "{}",
        dem.cell_height_m()
    );
    assert!(
        (dem.cell_width_m() - 91.1).abs() < 0.5,
        "{}",
        dem.cell_width_m()
    );
}

#[test]
fn hgt_bad_size_and_names() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("N10E105.hgt");
    let mut b = hgt_bytes(1201, |_, _| 5);
    b.pop();
    std::fs::write(&path, &b).unwrap();
    let msg = Dem::open(&path).unwrap_err().to_string();
    assert!(
        msg.contains("2884801 bytes") && msg.contains("N10E105.hgt"),
        "{msg}"
    );
    assert_eq!(
        hgt_corner_from_name(std::path::Path::new("n10w005.SRTMGL1.hgt")).unwrap(),
        terrain::LatLon::new(10.0, -5.0)
    );
    for bad in ["X10E105.hgt", "N1E105.hgt", "tile.hgt", "N10Q105.hgt"] {
        assert!(
            hgt_corner_from_name(std::path::Path::new(bad)).is_err(),
            "{bad}"
        );
    }
}

mod fuzz {
    use proptest::prelude::*;
    use terrain::ascii_grid::read_ascii_grid_from;
    use terrain::ReadLimits;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]
        /// Arbitrary text after a plausible header, or arbitrary bytes: Ok or Err, no panic.
        #[test]
        fn arbitrary_input_is_handled(body in "[ -~\n]{0,200}", raw in proptest::collection::vec(any::<u8>(), 0..200)) {
            let text = format!("ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n{body}");
            let p = std::path::Path::new("<fuzz>");
            let _ = read_ascii_grid_from(text.as_bytes(), p, &ReadLimits::default());
            let _ = read_ascii_grid_from(&raw[..], p, &ReadLimits::default());
        }
    }
}

/// A header that sets one quantity twice is refused, naming both lines (issue #15): with
/// `xllcorner` and `xllcenter` the later one won silently (a 4 km shift in the reported case).
#[test]
fn conflicting_or_repeated_ascii_header_keys_are_refused() {
    use terrain::ascii_grid::read_ascii_grid_from;
    use terrain::ReadLimits;
    let p = std::path::Path::new("conflict.asc");
    let grid = |header: &str| format!("{header}1 2\n3 4\n");
    let base = "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n";
    assert!(read_ascii_grid_from(grid(base).as_bytes(), p, &ReadLimits::default()).is_ok());
    let cases = [
        (
            "xllcenter 4000\n",
            "\"xllcenter\" conflicts with \"xllcorner\" on line 3",
        ),
        (
            "YLLCENTER 1\n",
            "\"YLLCENTER\" conflicts with \"yllcorner\" on line 4",
        ),
        ("dx 2\n", "\"dx\" conflicts with \"cellsize\" on line 5"),
        ("ncols 3\n", "\"ncols\" conflicts with \"ncols\" on line 1"),
    ];
    for (extra, want) in cases {
        let text = grid(&format!("{base}{extra}"));
        let e = read_ascii_grid_from(text.as_bytes(), p, &ReadLimits::default())
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("conflict.asc") && e.contains("line 6") && e.contains(want),
            "{e}"
        );
    }
    // dx with dy is the documented alternative to cellsize, not a conflict.
    let dxdy = grid("ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ndx 1\ndy 2\n");
    assert!(read_ascii_grid_from(dxdy.as_bytes(), p, &ReadLimits::default()).is_ok());
}
