//! A small uncompressed GeoTIFF writer (classic little-endian TIFF 6.0 + GeoTIFF 1.1 tags),
//! written by hand so tests can build rasters the [`crate::geotiff`] reader (through the
//! independent `tiff` crate decoder) must read back: strips or tiles, f32 / i16 / u16 samples,
//! PixelIsArea or PixelIsPoint, projected EPSG, user-defined or geographic CRSs, GDAL_NODATA.
//! Also usable to export synthetic terrain for GIS tools.

use std::path::Path;

use crate::dem::Dem;
use crate::error::DemError;
use crate::georef::{Crs, RasterType};
use crate::write::atomic_write;

/// Sample type of the written raster.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SampleKind {
    /// IEEE float32 (SampleFormat 3).
    F32,
    /// Signed 16-bit (SampleFormat 2); heights must be integers in range.
    I16,
    /// Unsigned 16-bit (SampleFormat 1); heights must be integers in range.
    U16,
}

/// How the pixels are chunked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// Horizontal strips of `rows_per_strip` rows (the last one may be shorter).
    Strips {
        /// Rows per strip (≥ 1).
        rows_per_strip: u32,
    },
    /// Tiles of `width × height` pixels; edge tiles are padded, as TIFF requires. TIFF asks
    /// for multiples of 16.
    Tiles {
        /// Tile width in pixels.
        width: u32,
        /// Tile height in pixels.
        height: u32,
    },
}

/// Options of [`encode_geotiff`].
#[derive(Debug, Clone, PartialEq)]
pub struct WriteOptions {
    /// Sample type.
    pub sample: SampleKind,
    /// Strips or tiles.
    pub layout: Layout,
    /// GDAL_NODATA text to write (e.g. `"-32768"`); `None` writes the DEM's NoData value if any.
    pub nodata_text: Option<String>,
}

impl Default for WriteOptions {
    fn default() -> Self {
        Self {
            sample: SampleKind::F32,
            layout: Layout::Strips { rows_per_strip: 1 },
            nodata_text: None,
        }
    }
}

const SHORT: u16 = 3;
const LONG: u16 = 4;
const DOUBLE: u16 = 12;
const ASCII: u16 = 2;

struct Entry {
    tag: u16,
    kind: u16,
    count: u32,
    bytes: Vec<u8>,
}

fn shorts(tag: u16, v: &[u16]) -> Entry {
    Entry {
        tag,
        kind: SHORT,
        count: v.len() as u32,
        bytes: v.iter().flat_map(|x| x.to_le_bytes()).collect(),
    }
}
fn longs(tag: u16, v: &[u32]) -> Entry {
    Entry {
        tag,
        kind: LONG,
        count: v.len() as u32,
        bytes: v.iter().flat_map(|x| x.to_le_bytes()).collect(),
    }
}
fn doubles(tag: u16, v: &[f64]) -> Entry {
    Entry {
        tag,
        kind: DOUBLE,
        count: v.len() as u32,
        bytes: v.iter().flat_map(|x| x.to_le_bytes()).collect(),
    }
}
fn ascii(tag: u16, s: &str) -> Entry {
    let mut bytes = s.as_bytes().to_vec();
    bytes.push(0);
    Entry {
        tag,
        kind: ASCII,
        count: bytes.len() as u32,
        bytes,
    }
}

fn sample_bytes(dem: &Dem, kind: SampleKind, idx: usize) -> Result<Vec<u8>, DemError> {
    let v = dem.heights()[idx];
    let int = |lo: f32, hi: f32| -> Result<f32, DemError> {
        if v.fract() == 0.0 && (lo..=hi).contains(&v) {
            Ok(v)
        } else {
            Err(DemError::invalid(
                format!("height at sample {idx} for a {kind:?} GeoTIFF"),
                v,
                format!("an integer in [{lo}, {hi}]"),
            ))
        }
    };
    Ok(match kind {
        SampleKind::F32 => v.to_le_bytes().to_vec(),
        SampleKind::I16 => (int(-32768.0, 32767.0)? as i16).to_le_bytes().to_vec(),
        SampleKind::U16 => (int(0.0, 65535.0)? as u16).to_le_bytes().to_vec(),
    })
}

/// Encodes `dem` (heights, georeference, NoData) as GeoTIFF bytes.
pub fn encode_geotiff(dem: &Dem, opts: &WriteOptions) -> Result<Vec<u8>, DemError> {
    let (w, h) = (dem.cols(), dem.rows());
    let bps: usize = if opts.sample == SampleKind::F32 { 4 } else { 2 };
    let zero = vec![0u8; bps];
    // Chunks: (pixel rectangle) → bytes.
    let mut chunks: Vec<Vec<u8>> = Vec::new();
    match opts.layout {
        Layout::Strips { rows_per_strip } => {
            let rps = rows_per_strip.max(1) as usize;
            for r0 in (0..h).step_by(rps) {
                let mut c = Vec::with_capacity(rps * w * bps);
                for r in r0..(r0 + rps).min(h) {
                    for col in 0..w {
                        c.extend(sample_bytes(dem, opts.sample, r * w + col)?);
                    }
                }
                chunks.push(c);
            }
        }
        Layout::Tiles {
            width: tw,
            height: th,
        } => {
            let (tw, th) = (tw.max(1) as usize, th.max(1) as usize);
            for tr in (0..h).step_by(th) {
                for tc in (0..w).step_by(tw) {
                    let mut c = Vec::with_capacity(tw * th * bps);
                    for r in tr..tr + th {
                        for col in tc..tc + tw {
                            if r < h && col < w {
                                c.extend(sample_bytes(dem, opts.sample, r * w + col)?);
                            } else {
                                c.extend(&zero);
                            }
                        }
                    }
                    chunks.push(c);
                }
            }
        }
    }
    let mut out: Vec<u8> = b"II\x2a\0\0\0\0\0".to_vec();
    let mut offsets = Vec::new();
    for c in &chunks {
        offsets.push(out.len() as u32);
        out.extend(c);
        if out.len() % 2 == 1 {
            out.push(0);
        }
    }
    let counts: Vec<u32> = chunks.iter().map(|c| c.len() as u32).collect();

    let mut e = vec![
        longs(256, &[w as u32]),
        longs(257, &[h as u32]),
        shorts(258, &[bps as u16 * 8]),
        shorts(259, &[1]),
        shorts(262, &[1]),
        shorts(277, &[1]),
        shorts(284, &[1]),
        shorts(
            339,
            &[match opts.sample {
                SampleKind::F32 => 3,
                SampleKind::I16 => 2,
                SampleKind::U16 => 1,
            }],
        ),
    ];
    match opts.layout {
        Layout::Strips { rows_per_strip } => {
            e.push(longs(273, &offsets));
            e.push(longs(278, &[rows_per_strip.max(1)]));
            e.push(longs(279, &counts));
        }
        Layout::Tiles { width, height } => {
            e.push(shorts(322, &[width.max(1) as u16]));
            e.push(shorts(323, &[height.max(1) as u16]));
            e.push(longs(324, &offsets));
            e.push(longs(325, &counts));
        }
    }
    if let Some(g) = dem.georef() {
        let (mut x, mut y) = (g.top_left_x, g.top_left_y);
        if g.raster_type == RasterType::PixelIsPoint {
            x += 0.5 * g.pixel_scale_x;
            y -= 0.5 * g.pixel_scale_y;
        }
        e.push(doubles(33550, &[g.pixel_scale_x, g.pixel_scale_y, 0.0]));
        e.push(doubles(33922, &[0.0, 0.0, 0.0, x, y, 0.0]));
        let raster = if g.raster_type == RasterType::PixelIsPoint {
            2
        } else {
            1
        };
        let mut keys: Vec<[u16; 4]> = vec![[1025, 0, 1, raster]];
        let mut text = String::new();
        match &g.crs {
            Crs::ProjectedEpsg { code, .. } => {
                keys.push([1024, 0, 1, 1]);
                keys.push([3072, 0, 1, *code]);
            }
            Crs::UserDefinedProjected {
                projection_code,
                datum_code,
                linear_unit_code,
                citation,
                ..
            } => {
                keys.push([1024, 0, 1, 1]);
                if let Some(d) = datum_code {
                    keys.push([2048, 0, 1, 32767]);
                    keys.push([2050, 0, 1, *d]);
                }
                keys.push([3072, 0, 1, 32767]);
                if let Some(c) = citation {
                    let c = format!("{c}|");
                    keys.push([3073, 34737, c.len() as u16, text.len() as u16]);
                    text.push_str(&c);
                }
                if let Some(p) = projection_code {
                    keys.push([3074, 0, 1, *p]);
                }
                if let Some(u) = linear_unit_code {
                    keys.push([3076, 0, 1, *u]);
                }
            }
            Crs::Geographic { code } => {
                keys.push([1024, 0, 1, 2]);
                keys.push([2048, 0, 1, code.unwrap_or(32767)]);
            }
            // A WKT-only CRS has no GeoKeys form here; it is written without a CRS (only
            // the citation names it).
            Crs::Wkt { name, .. } => {
                let c = format!("{name}|");
                keys.push([1026, 34737, c.len() as u16, text.len() as u16]);
                text.push_str(&c);
            }
            Crs::LocalTangent { .. } | Crs::Unknown => {}
        }
        keys.sort_by_key(|k| k[0]);
        let mut dir = vec![1u16, 1, 0, keys.len() as u16];
        dir.extend(keys.iter().flatten());
        e.push(shorts(34735, &dir));
        if !text.is_empty() {
            e.push(ascii(34737, &text));
        }
    }
    let nodata = opts
        .nodata_text
        .clone()
        .or_else(|| dem.nodata().map(|v| format!("{v:?}")));
    if let Some(nd) = nodata {
        e.push(ascii(42113, &nd));
    }
    e.sort_by_key(|x| x.tag);

    // Out-of-line values, then the IFD.
    let mut value_field = Vec::with_capacity(e.len());
    for entry in &e {
        if entry.bytes.len() <= 4 {
            let mut v = entry.bytes.clone();
            v.resize(4, 0);
            value_field.push(v);
        } else {
            let off = out.len() as u32;
            out.extend(&entry.bytes);
            if out.len() % 2 == 1 {
                out.push(0);
            }
            value_field.push(off.to_le_bytes().to_vec());
        }
    }
    let ifd = out.len() as u32;
    out[4..8].copy_from_slice(&ifd.to_le_bytes());
    out.extend((e.len() as u16).to_le_bytes());
    for (entry, v) in e.iter().zip(&value_field) {
        out.extend(entry.tag.to_le_bytes());
        out.extend(entry.kind.to_le_bytes());
        out.extend(entry.count.to_le_bytes());
        out.extend(v);
    }
    out.extend(0u32.to_le_bytes());
    if out.len() > u32::MAX as usize {
        return Err(DemError::invalid(
            "GeoTIFF size",
            out.len(),
            "under 4 GiB (classic TIFF)",
        ));
    }
    Ok(out)
}

/// Writes `dem` as a GeoTIFF file, atomically (temporary file in the same folder, then rename).
pub fn write_geotiff(dem: &Dem, path: &Path, opts: &WriteOptions) -> Result<(), DemError> {
    let bytes = encode_geotiff(dem, opts)?;
    atomic_write(path, |f| f.write_all(&bytes))
}
