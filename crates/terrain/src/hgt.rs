//! SRTM `.hgt` reader (spec `uav-model.md` §1 "Readers"): a square grid of big-endian i16
//! heights in metres, 1201² (3 arc-second) or 3601² (1 arc-second), north row first, −32768 =
//! void. The file name gives the south-west corner: `N10E105.hgt` covers 10–11°N, 105–106°E.
//! Samples are points on the whole-degree lines (PixelIsPoint), so the edge rows/columns are
//! shared with neighbouring tiles.
//!
//! The model frame is a flat grid: cells get the ground size of one sample spacing at the
//! tile's central latitude (east-west shrinks with cos φ; over a 1° tile at 45° the true
//! east-west spacing varies by ±1.8 % from that value).

use std::io::Read;
use std::path::Path;

use crate::dem::Dem;
use crate::error::DemError;
use crate::frames::LatLon;
use crate::georef::{Crs, GeoReference, RasterType};
use crate::geotiff::geographic_cell_m;
use crate::limits::ReadLimits;
use crate::open::open_regular_file;

/// The void value of SRTM files.
pub const HGT_VOID: i16 = -32768;

/// South-west corner of a tile from a name like `N10E105.hgt` or `s08w079.SRTMGL1.hgt`.
pub fn hgt_corner_from_name(path: &Path) -> Result<LatLon, DemError> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().to_ascii_uppercase())
        .unwrap_or_default();
    let bad = || {
        DemError::format(
            path,
            format!("file name {name:?}"),
            "an SRTM tile name like N10E105.hgt (N|S + 2 digits, E|W + 3 digits)",
        )
    };
    let b = name.as_bytes();
    if b.len() < 7
        || !b[1..3].iter().all(u8::is_ascii_digit)
        || !b[4..7].iter().all(u8::is_ascii_digit)
    {
        return Err(bad());
    }
    let lat: f64 = name[1..3].parse().map_err(|_| bad())?;
    let lon: f64 = name[4..7].parse().map_err(|_| bad())?;
    let lat = match b[0] {
        b'N' => lat,
        b'S' => -lat,
        _ => return Err(bad()),
    };
    let lon = match b[3] {
        b'E' => lon,
        b'W' => -lon,
        _ => return Err(bad()),
    };
    if !(-90.0..90.0).contains(&lat) || !(-180.0..180.0).contains(&lon) {
        return Err(bad());
    }
    Ok(LatLon::new(lat, lon))
}

/// Bytes of a 3 arc-second tile (1201² big-endian i16).
pub const HGT_3ARCSEC_BYTES: u64 = 1201 * 1201 * 2;
/// Bytes of a 1 arc-second tile (3601² big-endian i16).
pub const HGT_1ARCSEC_BYTES: u64 = 3601 * 3601 * 2;

/// Reads an SRTM `.hgt` tile; the corner comes from the file name ([`hgt_corner_from_name`]).
///
/// Only regular files are read, and never more than the largest tile size: the size is checked
/// from the metadata first, and a file that grows while it is read is refused.
pub fn read_hgt(path: &Path, limits: &ReadLimits) -> Result<Dem, DemError> {
    let sw = hgt_corner_from_name(path)?;
    let io = |source| DemError::Io {
        path: path.into(),
        source,
    };
    let file = open_regular_file(path)?;
    let len = file.metadata().map_err(io)?.len();
    side_of(len, path)?;
    let mut bytes = Vec::with_capacity(len as usize);
    // One byte more than declared: a file that grew since the metadata was read is refused
    // below instead of being read without bound.
    file.take(len + 1).read_to_end(&mut bytes).map_err(io)?;
    read_hgt_from(&bytes, sw, path, limits)
}

/// Tile side (1201 or 3601) from a byte length.
fn side_of(len: u64, path: &Path) -> Result<u64, DemError> {
    match len {
        HGT_3ARCSEC_BYTES => Ok(1201),
        HGT_1ARCSEC_BYTES => Ok(3601),
        _ => Err(DemError::format(
            path,
            format!("file has {len} bytes"),
            "1201x1201x2 = 2884802 (3\") or 3601x3601x2 = 25934402 (1\") bytes",
        )),
    }
}

/// Reads an SRTM tile from its bytes: the side (1201 or 3601) is inferred from the length,
/// `sw` is the tile's south-west corner (whole degrees, as [`hgt_corner_from_name`] gives);
/// `path` only names the tile in errors.
///
/// ```
/// use std::path::Path;
/// use terrain::{hgt::read_hgt_from, LatLon, ReadLimits};
/// let bytes = vec![0u8; 1201 * 1201 * 2];
/// let dem = read_hgt_from(&bytes, LatLon::new(10.0, 105.0), Path::new("N10E105.hgt"),
///     &ReadLimits::default()).unwrap();
/// assert_eq!((dem.rows(), dem.cols()), (1201, 1201));
/// let err = read_hgt_from(&bytes[..100], LatLon::new(10.0, 105.0), Path::new("x.hgt"),
///     &ReadLimits::default()).unwrap_err();
/// assert!(err.to_string().contains("x.hgt"));
/// ```
pub fn read_hgt_from(
    bytes: &[u8],
    sw: LatLon,
    path: &Path,
    limits: &ReadLimits,
) -> Result<Dem, DemError> {
    if !(sw.lat_deg.is_finite()
        && sw.lon_deg.is_finite()
        && (-90.0..90.0).contains(&sw.lat_deg)
        && (-180.0..180.0).contains(&sw.lon_deg))
    {
        return Err(DemError::format(
            path,
            format!("tile corner ({}, {})", sw.lat_deg, sw.lon_deg),
            "latitude in [-90, 90) and longitude in [-180, 180) degrees",
        ));
    }
    let side = side_of(bytes.len() as u64, path)?;
    let cells = limits.check(path, side, side)?;
    debug_assert_eq!(bytes.len(), cells * 2);
    let heights: Vec<f32> = bytes
        .chunks_exact(2)
        .map(|b| f32::from(i16::from_be_bytes([b[0], b[1]])))
        .collect();
    let step_deg = 1.0 / (side - 1) as f64;
    let georef = GeoReference {
        crs: Crs::Geographic { code: Some(4326) },
        top_left_x: sw.lon_deg - 0.5 * step_deg,
        top_left_y: sw.lat_deg + 1.0 + 0.5 * step_deg,
        pixel_scale_x: step_deg,
        pixel_scale_y: step_deg,
        raster_type: RasterType::PixelIsPoint,
    };
    let (w, h) = geographic_cell_m(sw.lat_deg + 0.5, step_deg, step_deg);
    let side = side as usize;
    let dem = Dem::new(side, side, w, h, heights, Some(f32::from(HGT_VOID)))?;
    Ok(dem.with_georef(georef))
}
