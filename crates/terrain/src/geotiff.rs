//! GeoTIFF reader (spec `uav-model.md` §1 "Readers"): single-band rasters of any sample type the
//! `tiff` crate decodes (u8/i8/u16/i16/u32/i32/f32/f64, strips or tiles, uncompressed, LZW,
//! deflate, PackBits), converted to f32 heights.
//!
//! The GeoTIFF layer is parsed here: ModelPixelScale (33550), ModelTiepoint (33922),
//! ModelTransformation (34264), GeoKeyDirectory (34735) with GeoDoubleParams (34736) and
//! GeoAsciiParams (34737), and GDAL_NODATA (42113). Reference: OGC GeoTIFF 1.1 (19-008r4),
//! §7 (raster space, tiepoints) and Annex B (GeoKeys).
//!
//! Details that matter (see `shared/data/ChrismasTerrain.md`):
//! - a user-defined (32767) projected CRS is reported by its parts and its EPSG equivalent,
//!   never as if the file named the code;
//! - a PixelIsPoint tiepoint refers to the pixel centre; the stored corner is shifted by half a
//!   cell (GDAL does the same);
//! - GDAL_NODATA is ASCII; parsed as f64 and rounded to f32, the type of the samples;
//! - before decoding, the declared size is checked against [`ReadLimits`] and every strip/tile
//!   must lie inside the file.

use std::io::{BufReader, Read, Seek};
use std::path::Path;

use tiff::decoder::{Decoder, DecodingResult, Limits};
use tiff::tags::Tag;
use tiff::ColorType;

use crate::dem::Dem;
use crate::error::DemError;
use crate::georef::{equivalent_epsg, Crs, GeoReference, RasterType};
use crate::geotiff_chunks;
use crate::limits::ReadLimits;
use crate::model_frame;
use crate::open::open_regular_file;
use crate::projection::CrsTransform;
use crate::tm;

const TAG_PIXEL_SCALE: u16 = 33550;
const TAG_TIEPOINT: u16 = 33922;
const TAG_TRANSFORMATION: u16 = 34264;
const TAG_GEOKEYS: u16 = 34735;
const TAG_GEO_DOUBLES: u16 = 34736;
const TAG_GEO_ASCII: u16 = 34737;
const TAG_GDAL_NODATA: u16 = 42113;

/// GeoKey ids (GeoTIFF Annex B).
mod key {
    pub const MODEL_TYPE: u16 = 1024;
    pub const RASTER_TYPE: u16 = 1025;
    pub const CITATION: u16 = 1026;
    pub const GEOGRAPHIC_TYPE: u16 = 2048;
    pub const GEODETIC_DATUM: u16 = 2050;
    pub const PROJECTED_CS_TYPE: u16 = 3072;
    pub const PCS_CITATION: u16 = 3073;
    pub const PROJECTION: u16 = 3074;
    pub const PROJ_LINEAR_UNITS: u16 = 3076;
}

const USER_DEFINED: u16 = 32767;

/// Most bands accepted in one file.
const MAX_BANDS: u64 = 256;

/// Relative tolerance for "zero" rotation terms and consistent scales.
const AFFINE_TOL: f64 = 1e-9;

/// Reads a GeoTIFF file.
pub fn read_geotiff(path: &Path, limits: &ReadLimits) -> Result<Dem, DemError> {
    let file = open_regular_file(path)?;
    let len = file
        .metadata()
        .map_err(|source| DemError::Io {
            path: path.into(),
            source,
        })?
        .len();
    read_geotiff_from(BufReader::new(file), len, path, limits)
}

/// Reads band `band` (1-based) of a GeoTIFF file.
pub fn read_geotiff_band(path: &Path, limits: &ReadLimits, band: usize) -> Result<Dem, DemError> {
    let file = open_regular_file(path)?;
    let len = file
        .metadata()
        .map_err(|source| DemError::Io {
            path: path.into(),
            source,
        })?
        .len();
    read_geotiff_from_band(BufReader::new(file), len, path, limits, band)
}

/// Reads a GeoTIFF from any seekable source of `len` bytes; `path` only names it in errors.
pub fn read_geotiff_from<R: Read + Seek>(
    reader: R,
    len: u64,
    path: &Path,
    limits: &ReadLimits,
) -> Result<Dem, DemError> {
    read_geotiff_from_band(reader, len, path, limits, 1)
}

/// [`read_geotiff_from`] for band `band` (1-based) of a multi-band file.
pub fn read_geotiff_from_band<R: Read + Seek>(
    reader: R,
    len: u64,
    path: &Path,
    limits: &ReadLimits,
    band: usize,
) -> Result<Dem, DemError> {
    let tiff_err = |e: tiff::TiffError| tiff_error(path, e);
    // The IFD itself is bounded by the decoder's ifd_value_size limit (1 MiB default).
    let mut dec = Decoder::new(reader).map_err(tiff_err)?;
    let (width, height) = dec.dimensions().map_err(tiff_err)?;
    let cells = limits.check(path, u64::from(height), u64::from(width))?;

    let spp: u64 = dec
        .find_tag_unsigned(Tag::SamplesPerPixel)
        .map_err(tiff_err)?
        .unwrap_or(1);
    refuse_unsupported_features(&mut dec, path, spp)?;
    let tag_u = |dec: &mut Decoder<R>, t: Tag| -> Result<Option<u64>, DemError> {
        dec.find_tag_unsigned::<u64>(t).map_err(tiff_err)
    };
    let compression = tag_u(&mut dec, Tag::Compression)?.unwrap_or(1);
    let predictor = tag_u(&mut dec, Tag::Predictor)?.unwrap_or(1);
    // SampleFormat has one value per band.
    let sample_format = match dec.find_tag(Tag::SampleFormat).map_err(tiff_err)? {
        None => 1,
        Some(v) => {
            let v = v.into_u64_vec().map_err(tiff_err)?;
            let first = v.first().copied().unwrap_or(1);
            if v.iter().any(|&f| f != first) {
                return Err(DemError::Unsupported {
                    path: path.into(),
                    what: format!("bands of different sample formats {v:?}"),
                    supported: "the same sample format in every band".into(),
                });
            }
            first
        }
    };
    if band == 0 || band as u64 > spp {
        return Err(DemError::invalid(
            format!("band of {}", path.display()),
            band,
            format!("1 to {spp} (the file has {spp} band(s))"),
        ));
    }
    if geotiff_chunks::needed(spp, compression, predictor, sample_format) {
        return read_with_chunks(
            dec,
            path,
            len,
            limits,
            band,
            spp,
            (width, height),
            (compression, predictor, sample_format),
        );
    }
    let color = dec.colortype().map_err(tiff_err)?;
    let bits = match color {
        ColorType::Gray(b) if spp == 1 => b,
        other => {
            return Err(DemError::Unsupported {
                path: path.into(),
                what: format!("pixel layout {other:?} with {spp} samples per pixel"),
                supported: "single-band (grayscale) rasters".into(),
            })
        }
    };
    if !matches!(bits, 8 | 16 | 32 | 64) {
        return Err(DemError::Unsupported {
            path: path.into(),
            what: format!("{bits} bits per sample"),
            supported: "8, 16, 32 or 64 bits per sample".into(),
        });
    }
    let bytes = cells.saturating_mul(usize::from(bits / 8));
    check_chunks_in_file(&mut dec, path, len, bytes as u64)?;

    // Our ReadLimits already bound the raster; the decoder's own limits (which also cap tag
    // arrays) only need to admit a raster of that size.
    let mut dl = Limits::default();
    dl.decoding_buffer_size = dl.decoding_buffer_size.max(bytes.saturating_add(1024));
    dl.intermediate_buffer_size = dl.intermediate_buffer_size.max(bytes.saturating_add(1024));
    let mut dec = dec.with_limits(dl);

    // GeoTIFF tags, read before the pixels so a bad header fails fast.
    let nodata = read_nodata(&mut dec, path)?;
    let geo = read_geo(&mut dec, path)?;

    let heights = to_f32(dec.read_image().map_err(tiff_err)?);
    finish(path, (width, height), heights, nodata, geo, 1)
}

/// Builds the DEM from decoded heights and the GeoTIFF tags.
fn finish(
    path: &Path,
    (width, height): (u32, u32),
    heights: Vec<f32>,
    nodata: Option<f32>,
    geo: Option<(GeoReference, Option<u16>)>,
    bands: usize,
) -> Result<Dem, DemError> {
    let cells = width as usize * height as usize;
    if heights.len() != cells {
        return Err(DemError::format(
            path,
            format!("decoded {} samples", heights.len()),
            format!("{width} x {height} = {cells} samples"),
        ));
    }
    let (cell_w, cell_h, georef) = match geo {
        Some((g, unit)) => {
            let (w, h) = cell_size_m(&g, height as usize, unit);
            (w, h, Some((g, unit)))
        }
        // No georeferencing: one cell is one metre until the caller says otherwise.
        None => (1.0, 1.0, None),
    };
    let dem = Dem::new(
        height as usize,
        width as usize,
        cell_w,
        cell_h,
        heights,
        nodata,
    )
    .map_err(|e| DemError::format(path, e.to_string(), "a consistent raster"))?
    .with_band_count(bands);
    match georef {
        Some((g, unit)) => attach_crs(dem, g, unit, path),
        None => Ok(dem),
    }
}

/// Decodes with [`geotiff_chunks`]: ZSTD, several bands, predictor 2 on floats.
#[allow(clippy::too_many_arguments)]
fn read_with_chunks<R: Read + Seek>(
    mut dec: Decoder<R>,
    path: &Path,
    len: u64,
    limits: &ReadLimits,
    band: usize,
    spp: u64,
    (width, height): (u32, u32),
    (compression, predictor, sample_format): (u64, u64, u64),
) -> Result<Dem, DemError> {
    let tiff_err = |e: tiff::TiffError| tiff_error(path, e);
    let cells = limits.check(path, u64::from(height), u64::from(width))?;
    if spp > MAX_BANDS {
        return Err(DemError::Unsupported {
            path: path.into(),
            what: format!("{spp} bands (SamplesPerPixel = {spp})"),
            supported: format!(
                "at most {MAX_BANDS} bands; extract the elevation band with `gdal_translate -b \
                 1 {} {}-band1.tif`",
                path.display(),
                path.with_extension("").display()
            ),
        });
    }
    let bits_v = dec.get_tag_u64_vec(Tag::BitsPerSample).map_err(tiff_err)?;
    let bits = bits_v.first().copied().unwrap_or(1);
    if bits_v.iter().any(|&b| b != bits) || !matches!(bits, 8 | 16 | 32 | 64) {
        return Err(DemError::Unsupported {
            path: path.into(),
            what: format!("bits per sample {bits_v:?}"),
            supported: "8, 16, 32 or 64 bits, the same for every band".into(),
        });
    }
    if !matches!((sample_format, bits), (1 | 2, _) | (3, 32) | (3, 64)) {
        return Err(DemError::Unsupported {
            path: path.into(),
            what: format!("SampleFormat {sample_format} with {bits} bits"),
            supported: "unsigned or signed integers, 32- or 64-bit floats".into(),
        });
    }
    let decoded = (cells as u64).saturating_mul(spp).saturating_mul(bits / 8);
    check_chunks_in_file(&mut dec, path, len, decoded / spp.max(1))?;
    let tag_u = |dec: &mut Decoder<R>, t: Tag| dec.find_tag_unsigned::<u64>(t).map_err(tiff_err);
    let planar = tag_u(&mut dec, Tag::PlanarConfiguration)?.unwrap_or(1);
    let tiled = dec.find_tag(Tag::TileOffsets).map_err(tiff_err)?.is_some();
    let (tile, offsets, counts) = if tiled {
        let tw = tag_u(&mut dec, Tag::TileWidth)?.unwrap_or(0) as usize;
        let th = tag_u(&mut dec, Tag::TileLength)?.unwrap_or(0) as usize;
        // Tiles are multiples of 16 pixels and never need to exceed the padded image.
        let (pw, ph) = (
            (width as usize).next_multiple_of(16),
            (height as usize).next_multiple_of(16),
        );
        if tw == 0 || th == 0 || tw > pw || th > ph {
            return Err(DemError::format(
                path,
                format!("tile size {tw} x {th}"),
                format!("tiles of at most {pw} x {ph} pixels (the image padded to 16)"),
            ));
        }
        (
            Some((tw, th)),
            dec.get_tag_u64_vec(Tag::TileOffsets).map_err(tiff_err)?,
            dec.get_tag_u64_vec(Tag::TileByteCounts).map_err(tiff_err)?,
        )
    } else {
        (
            None,
            dec.get_tag_u64_vec(Tag::StripOffsets).map_err(tiff_err)?,
            dec.get_tag_u64_vec(Tag::StripByteCounts)
                .map_err(tiff_err)?,
        )
    };
    let rows_per_strip = tag_u(&mut dec, Tag::RowsPerStrip)?
        .unwrap_or(u64::from(height))
        .clamp(1, u64::from(height).max(1)) as usize;
    // The byte order is the file's first two bytes (`II` or `MM`).
    let big_endian = {
        let io = |source| DemError::Io {
            path: path.into(),
            source,
        };
        dec.goto_offset_u64(0).map_err(io)?;
        dec.read_byte().map_err(io)? == b'M'
    };
    let layout = geotiff_chunks::Layout {
        width: width as usize,
        height: height as usize,
        samples_per_pixel: spp as usize,
        bits: bits as usize,
        sample_format: sample_format as u16,
        planar: planar as u16,
        compression: compression as u16,
        predictor: predictor as u16,
        big_endian,
        tile,
        rows_per_strip,
        offsets,
        counts,
    };
    let nodata = read_nodata(&mut dec, path)?;
    let geo = read_geo(&mut dec, path)?;
    let heights = layout.read_band(
        |off, buf| {
            dec.goto_offset_u64(off)?;
            for b in buf.iter_mut() {
                *b = dec.read_byte()?;
            }
            Ok(())
        },
        path,
        band - 1,
    )?;
    finish(path, (width, height), heights, nodata, geo, spp as usize)
}

/// The projection of a CRS stated by EPSG code (or recognised as one), if our EPSG
/// definitions know it. Geographic CRSs without a known code are read as WGS84 degrees.
pub(crate) fn crs_transform_of(crs: &Crs) -> Option<CrsTransform> {
    match crs {
        Crs::ProjectedEpsg { code, .. } => CrsTransform::from_epsg(*code).ok(),
        Crs::UserDefinedProjected {
            equivalent_epsg: Some(code),
            ..
        } => CrsTransform::from_epsg(*code).ok(),
        Crs::Wkt { proj, .. } => CrsTransform::from_proj_string(proj).ok(),
        Crs::Geographic { code } => code
            .and_then(|c| CrsTransform::from_epsg(c).ok())
            .or_else(|| CrsTransform::from_epsg(4326).ok()),
        _ => None,
    }
}

/// Attaches the georeference, and — when the CRS is one we can transform — the CRS transform
/// and the model frame ([`crate::model_frame::choose`]). A CRS whose metric frame would be
/// too inaccurate is refused, naming the file.
pub(crate) fn attach_crs(
    dem: Dem,
    g: GeoReference,
    linear_unit: Option<u16>,
    path: &Path,
) -> Result<Dem, DemError> {
    let t = crs_transform_of(&g.crs);
    attach_transform(dem, g, t, linear_unit, path)
}

/// [`attach_crs`] with the transform given.
pub(crate) fn attach_transform(
    dem: Dem,
    g: GeoReference,
    t: Option<CrsTransform>,
    linear_unit: Option<u16>,
    path: &Path,
) -> Result<Dem, DemError> {
    let Some(t) = t else {
        return Ok(dem.with_georef(g));
    };
    let native = (!t.is_geographic()).then(|| {
        let f = linear_unit.map_or(t.to_meter(), unit_factor);
        (g.pixel_scale_x * f, g.pixel_scale_y * f)
    });
    let frame = model_frame::choose(&g, &t, dem.rows(), dem.cols(), native).map_err(|why| {
        DemError::Unsupported {
            path: path.into(),
            what: format!("CRS {}: {why}", g.crs.describe()),
            supported: "CRSs in ground metres, or maps small enough for a local metric frame"
                .into(),
        }
    })?;
    Ok(dem.with_georef(g).with_crs_transform(t, frame))
}

/// TIFF compression codes (TIFF 6.0 §3 and the registered extensions GDAL writes) that the
/// decoder cannot read, by name.
fn compression_name(code: u64) -> Option<&'static str> {
    Some(match code {
        2 => "CCITT Group 3 compression",
        3 => "CCITT T.4 compression",
        4 => "CCITT T.6 compression",
        6 | 7 => "JPEG compression",
        34676 | 34677 => "SGI LogLuv compression",
        34712 => "JPEG 2000 compression",
        34887 => "LERC compression",
        34925 => "LZMA compression",
        50001 => "WebP compression",
        50002 => "JPEG XL compression",
        _ => return None,
    })
}

/// Refuses, in words and with the `gdal_translate` command that converts the file, a
/// compression neither the `tiff` crate nor [`crate::geotiff_chunks`] decodes.
fn refuse_unsupported_features<R: Read + Seek>(
    dec: &mut Decoder<R>,
    path: &Path,
    spp: u64,
) -> Result<(), DemError> {
    let tag = |dec: &mut Decoder<R>, t: Tag| {
        dec.find_tag_unsigned::<u64>(t)
            .map_err(|e| tiff_error(path, e))
    };
    let _ = spp;
    let p = path.display();
    let out = path.with_extension("").display().to_string();
    let compression = tag(dec, Tag::Compression)?.unwrap_or(1);
    if let Some(name) = compression_name(compression) {
        return Err(DemError::Unsupported {
            path: path.into(),
            what: format!("{name} (Compression = {compression})"),
            supported: format!(
                "uncompressed, LZW, DEFLATE or PackBits; convert it with `gdal_translate -co \
                 COMPRESS=DEFLATE -co PREDICTOR=1 {p} {out}-deflate.tif`"
            ),
        });
    }
    Ok(())
}

fn tiff_error(path: &Path, e: tiff::TiffError) -> DemError {
    match e {
        tiff::TiffError::IoError(ref io) if io.kind() == std::io::ErrorKind::UnexpectedEof => {
            DemError::format(
                path,
                format!("file ends early ({e})"),
                "a complete TIFF file",
            )
        }
        tiff::TiffError::UnsupportedError(u) => DemError::Unsupported {
            path: path.into(),
            what: u.to_string(),
            supported: "what the tiff crate decodes (uncompressed, LZW, deflate, PackBits)".into(),
        },
        tiff::TiffError::LimitsExceeded => DemError::format(
            path,
            "a TIFF field or buffer exceeds the decoder limits",
            "a well-formed TIFF of the declared size",
        ),
        e => DemError::format(path, format!("invalid TIFF: {e}"), "a valid TIFF file"),
    }
}

/// Largest ratio of decoded to stored bytes accepted for a compressed strip or tile. Deflate
/// cannot exceed 1032:1 and TIFF's LZW (codes of at most 12 bits, table reset every 4094
/// codes) about 1400:1; PackBits 64:1.
const MAX_COMPRESSION_RATIO: u64 = 4096;

/// Every strip or tile must lie inside the file (a truncated file fails here, clearly), and
/// together they must be able to hold the `decoded_bytes` of the raster: the decoder allocates
/// the whole raster before reading a strip, so a 150-byte file declaring 20000 x 20000
/// doubles asked for 3.2 GB.
fn check_chunks_in_file<R: Read + Seek>(
    dec: &mut Decoder<R>,
    path: &Path,
    len: u64,
    decoded_bytes: u64,
) -> Result<(), DemError> {
    let tiled = dec
        .find_tag(Tag::TileOffsets)
        .map_err(|e| tiff_error(path, e))?
        .is_some();
    let (off_tag, count_tag, what) = if tiled {
        (Tag::TileOffsets, Tag::TileByteCounts, "tile")
    } else {
        (Tag::StripOffsets, Tag::StripByteCounts, "strip")
    };
    let offsets = dec
        .get_tag_u64_vec(off_tag)
        .map_err(|e| tiff_error(path, e))?;
    let counts = dec
        .get_tag_u64_vec(count_tag)
        .map_err(|e| tiff_error(path, e))?;
    if offsets.len() != counts.len() {
        return Err(DemError::format(
            path,
            format!(
                "{} {what} offsets but {} byte counts",
                offsets.len(),
                counts.len()
            ),
            "one byte count per offset",
        ));
    }
    let mut stored = 0u64;
    for (i, (&o, &c)) in offsets.iter().zip(&counts).enumerate() {
        let end = o.saturating_add(c);
        if end > len {
            return Err(DemError::Truncated {
                path: path.into(),
                what: format!("{what} {i} (offset {o}, {c} bytes)"),
                needed: end,
                len,
            });
        }
        stored = stored.saturating_add(c);
    }
    let compression = dec
        .find_tag_unsigned::<u64>(Tag::Compression)
        .map_err(|e| tiff_error(path, e))?
        .unwrap_or(1);
    let (ratio, kind) = if compression == 1 {
        (1, "uncompressed")
    } else {
        (MAX_COMPRESSION_RATIO, "compressed")
    };
    if stored.saturating_mul(ratio) < decoded_bytes {
        return Err(DemError::format(
            path,
            format!(
                "{} {what}s hold {stored} bytes ({kind}, compression {compression}) but the \
                 declared raster needs {decoded_bytes} bytes",
                offsets.len()
            ),
            format!(
                "{what} byte counts that can hold the raster (uncompressed: at least its size; \
                 compressed: at least 1/{MAX_COMPRESSION_RATIO} of it)"
            ),
        ));
    }
    Ok(())
}

fn read_nodata<R: Read + Seek>(dec: &mut Decoder<R>, path: &Path) -> Result<Option<f32>, DemError> {
    let Some(v) = dec
        .find_tag(Tag::from_u16_exhaustive(TAG_GDAL_NODATA))
        .map_err(|e| tiff_error(path, e))?
    else {
        return Ok(None);
    };
    let s = v.into_string().map_err(|e| tiff_error(path, e))?;
    let t = s.trim_matches(|c: char| c == '\0' || c.is_whitespace());
    let value: f64 = match t.to_ascii_lowercase().as_str() {
        "nan" => f64::NAN,
        _ => t.parse().map_err(|_| {
            DemError::format(
                path,
                format!("GDAL_NODATA (tag 42113) is {s:?}"),
                "a number",
            )
        })?,
    };
    // NaN NoData needs no value: non-finite samples are NoData anyway.
    Ok((!value.is_nan()).then_some(value as f32))
}

fn to_f32(r: DecodingResult) -> Vec<f32> {
    // 8/16-bit integers are exact in f32; 32/64-bit values beyond 2^24 round (heights never get
    // there), f64 rounds to the nearest f32.
    match r {
        DecodingResult::U8(v) => v.into_iter().map(f32::from).collect(),
        DecodingResult::I8(v) => v.into_iter().map(f32::from).collect(),
        DecodingResult::U16(v) => v.into_iter().map(f32::from).collect(),
        DecodingResult::I16(v) => v.into_iter().map(f32::from).collect(),
        DecodingResult::U32(v) => v.into_iter().map(|x| x as f32).collect(),
        DecodingResult::I32(v) => v.into_iter().map(|x| x as f32).collect(),
        DecodingResult::U64(v) => v.into_iter().map(|x| x as f32).collect(),
        DecodingResult::I64(v) => v.into_iter().map(|x| x as f32).collect(),
        DecodingResult::F32(v) => v,
        DecodingResult::F64(v) => v.into_iter().map(|x| x as f32).collect(),
    }
}

/// The parsed GeoKeyDirectory.
#[derive(Debug, Default)]
struct GeoKeys {
    shorts: Vec<(u16, u16)>,
    strings: Vec<(u16, String)>,
}

impl GeoKeys {
    fn short(&self, id: u16) -> Option<u16> {
        self.shorts.iter().find(|(k, _)| *k == id).map(|(_, v)| *v)
    }
    fn string(&self, id: u16) -> Option<String> {
        self.strings
            .iter()
            .find(|(k, _)| *k == id)
            .map(|(_, v)| v.clone())
    }
}

fn parse_geokeys(dir: &[u16], ascii: Option<&str>, path: &Path) -> Result<GeoKeys, DemError> {
    let bad = |what: String| {
        DemError::format(
            path,
            what,
            "a GeoKeyDirectory (tag 34735) of 4 + 4·N shorts",
        )
    };
    if dir.len() < 4 {
        return Err(bad(format!("GeoKeyDirectory has {} values", dir.len())));
    }
    let n = usize::from(dir[3]);
    if dir.len() < 4 + 4 * n {
        return Err(bad(format!(
            "GeoKeyDirectory declares {n} keys but has {} values",
            dir.len()
        )));
    }
    let mut keys = GeoKeys::default();
    let mut seen = std::collections::BTreeSet::new();
    for k in dir[4..4 + 4 * n].chunks_exact(4) {
        let (id, loc, count, value) = (k[0], k[1], usize::from(k[2]), k[3]);
        // The directory lists keys sorted by id (GeoTIFF 1.0 §2.4), so a key given twice has
        // no defined meaning and readers differ on which copy wins: refuse it (issue #15).
        if !seen.insert(id) {
            return Err(DemError::format(
                path,
                format!("GeoKey {id} appears more than once in the GeoKeyDirectory (tag 34735)"),
                "each GeoKey at most once",
            ));
        }
        match loc {
            0 => keys.shorts.push((id, value)),
            TAG_GEO_ASCII => {
                let Some(a) = ascii else {
                    return Err(DemError::format(
                        path,
                        format!("GeoKey {id} points into GeoAsciiParams, which is missing"),
                        "tag 34737 present",
                    ));
                };
                let start = usize::from(value);
                let s = a.get(start..start.saturating_add(count)).ok_or_else(|| {
                    DemError::format(
                        path,
                        format!(
                            "GeoKey {id} text at {start}+{count} outside GeoAsciiParams ({} chars)",
                            a.len()
                        ),
                        "offsets inside tag 34737",
                    )
                })?;
                keys.strings
                    .push((id, s.trim_end_matches(['|', '\0']).to_string()));
            }
            // Doubles (34736) are only needed for user-defined projection parameters, which we
            // do not interpret beyond ProjectionGeoKey.
            _ => {}
        }
    }
    Ok(keys)
}

fn f64_tag<R: Read + Seek>(
    dec: &mut Decoder<R>,
    tag: u16,
    path: &Path,
) -> Result<Option<Vec<f64>>, DemError> {
    match dec
        .find_tag(Tag::from_u16_exhaustive(tag))
        .map_err(|e| tiff_error(path, e))?
    {
        None => Ok(None),
        Some(v) => v
            .into_f64_vec()
            .map(Some)
            .map_err(|e| DemError::format(path, format!("tag {tag}: {e}"), "an array of doubles")),
    }
}

fn read_geo<R: Read + Seek>(
    dec: &mut Decoder<R>,
    path: &Path,
) -> Result<Option<(GeoReference, Option<u16>)>, DemError> {
    let scale = f64_tag(dec, TAG_PIXEL_SCALE, path)?;
    let tie = f64_tag(dec, TAG_TIEPOINT, path)?;
    let trans = f64_tag(dec, TAG_TRANSFORMATION, path)?;
    // Touch the doubles tag so a malformed one is reported, even though we only need shorts.
    let _ = f64_tag(dec, TAG_GEO_DOUBLES, path)?;
    let ascii = match dec
        .find_tag(Tag::from_u16_exhaustive(TAG_GEO_ASCII))
        .map_err(|e| tiff_error(path, e))?
    {
        Some(v) => Some(v.into_string().map_err(|e| tiff_error(path, e))?),
        None => None,
    };
    let keys = match dec
        .find_tag(Tag::from_u16_exhaustive(TAG_GEOKEYS))
        .map_err(|e| tiff_error(path, e))?
    {
        Some(v) => {
            let dir = v.into_u16_vec().map_err(|e| {
                DemError::format(path, format!("GeoKeyDirectory: {e}"), "an array of shorts")
            })?;
            parse_geokeys(&dir, ascii.as_deref(), path)?
        }
        None => GeoKeys::default(),
    };
    if scale.is_none() && tie.is_none() && trans.is_none() {
        return Ok(None);
    }
    let raster_type = match keys.short(key::RASTER_TYPE) {
        None | Some(1) => RasterType::PixelIsArea,
        Some(2) => RasterType::PixelIsPoint,
        Some(v) => {
            return Err(DemError::format(
                path,
                format!("GTRasterTypeGeoKey = {v}"),
                "1 (PixelIsArea) or 2 (PixelIsPoint)",
            ))
        }
    };
    let (mut tl_x, mut tl_y, sx, sy) = affine(scale, tie, trans, path)?;
    if raster_type == RasterType::PixelIsPoint {
        tl_x -= 0.5 * sx;
        tl_y += 0.5 * sy;
    }
    let georef = GeoReference {
        crs: crs_of(&keys, path)?,
        top_left_x: tl_x,
        top_left_y: tl_y,
        pixel_scale_x: sx,
        pixel_scale_y: sy,
        raster_type,
    };
    Ok(Some((georef, keys.short(key::PROJ_LINEAR_UNITS))))
}

/// (top-left x, top-left y, scale x, scale y) of the raster→model map, as declared (before
/// any PixelIsPoint shift).
fn affine(
    scale: Option<Vec<f64>>,
    tie: Option<Vec<f64>>,
    trans: Option<Vec<f64>>,
    path: &Path,
) -> Result<(f64, f64, f64, f64), DemError> {
    let (tl_x, tl_y, sx, sy) = if let Some(m) = trans {
        if m.len() != 16 {
            return Err(DemError::format(
                path,
                format!("ModelTransformation (tag 34264) has {} values", m.len()),
                "16 values (a 4x4 matrix)",
            ));
        }
        let (a, b, d, e, f, h) = (m[0], m[1], m[3], m[4], m[5], m[7]);
        let size = a.abs().max(f.abs());
        if b.abs() > AFFINE_TOL * size || e.abs() > AFFINE_TOL * size {
            return Err(DemError::Unsupported {
                path: path.into(),
                what: format!("rotated or sheared ModelTransformation (b = {b}, e = {e})"),
                supported: "north-up rasters (no rotation terms)".into(),
            });
        }
        (d, h, a, -f)
    } else {
        let (Some(s), Some(t)) = (scale, tie) else {
            return Err(DemError::format(
                path,
                "ModelPixelScale or ModelTiepoint missing",
                "both tags 33550 and 33922, or ModelTransformation (34264)",
            ));
        };
        if s.len() < 2 || t.len() < 6 {
            return Err(DemError::format(
                path,
                format!(
                    "ModelPixelScale has {} values, ModelTiepoint {}",
                    s.len(),
                    t.len()
                ),
                "at least 2 scale values and 6 tiepoint values",
            ));
        }
        if t.len() > 6 {
            return Err(DemError::Unsupported {
                path: path.into(),
                what: format!("{} tiepoints", t.len() / 6),
                supported: "one tiepoint with ModelPixelScale".into(),
            });
        }
        let (i, j) = (t[0], t[1]);
        (t[3] - i * s[0], t[4] + j * s[1], s[0], s[1])
    };
    if !(sx.is_finite() && sx > 0.0 && sy.is_finite() && sy > 0.0) {
        return Err(DemError::Unsupported {
            path: path.into(),
            what: format!("pixel scale ({sx}, {sy})"),
            supported: "north-up rasters with positive finite pixel sizes".into(),
        });
    }
    if !(tl_x.is_finite() && tl_y.is_finite()) {
        return Err(DemError::format(
            path,
            format!("raster origin ({tl_x}, {tl_y})"),
            "finite model coordinates",
        ));
    }
    Ok((tl_x, tl_y, sx, sy))
}

/// The datum code (6xxx) of a geographic CRS code (4xxx), for the GRS80/WGS84 family.
fn datum_of_geographic(code: u16) -> Option<u16> {
    match code {
        4326 => Some(6326),
        4283 => Some(6283),
        4269 => Some(6269),
        4258 => Some(6258),
        7844 => Some(1168),
        _ => None,
    }
}

fn crs_of(keys: &GeoKeys, path: &Path) -> Result<Crs, DemError> {
    let citation = keys
        .string(key::PCS_CITATION)
        .or_else(|| keys.string(key::CITATION));
    match keys.short(key::MODEL_TYPE) {
        Some(1) | None if keys.short(key::PROJECTED_CS_TYPE).is_some() => {}
        Some(1) => {}
        Some(2) => {
            let code = keys
                .short(key::GEOGRAPHIC_TYPE)
                .filter(|&c| c != USER_DEFINED);
            return Ok(Crs::Geographic { code });
        }
        None => return Ok(Crs::Unknown),
        Some(v) => {
            return Err(DemError::Unsupported {
                path: path.into(),
                what: format!("GTModelTypeGeoKey = {v}"),
                supported: "1 (projected) or 2 (geographic)".into(),
            })
        }
    }
    match keys.short(key::PROJECTED_CS_TYPE) {
        Some(code) if code != USER_DEFINED => Ok(Crs::ProjectedEpsg { code, citation }),
        _ => {
            let projection_code = keys.short(key::PROJECTION);
            let datum_code = keys.short(key::GEODETIC_DATUM).or_else(|| {
                keys.short(key::GEOGRAPHIC_TYPE)
                    .and_then(datum_of_geographic)
            });
            let linear_unit_code = keys.short(key::PROJ_LINEAR_UNITS);
            let equivalent = match (projection_code, datum_code) {
                (Some(p), Some(d)) if linear_unit_code.is_none_or(|u| u == 9001) => {
                    equivalent_epsg(p, d)
                }
                _ => None,
            };
            Ok(Crs::UserDefinedProjected {
                projection_code,
                datum_code,
                linear_unit_code,
                equivalent_epsg: equivalent,
                citation,
            })
        }
    }
}

/// Model-frame cell size in metres: the pixel scale for projected CRSs, converted from
/// ProjLinearUnitsGeoKey feet (9002) or US survey feet (9003) when declared, metres otherwise
/// (also when no GeoKeys are present); for geographic rasters the local size of a cell at the raster's central latitude
/// (an approximation: the model frame is a flat grid).
fn cell_size_m(g: &GeoReference, rows: usize, linear_unit: Option<u16>) -> (f64, f64) {
    match &g.crs {
        Crs::Geographic { .. } => {
            let lat = g.top_left_y - 0.5 * rows as f64 * g.pixel_scale_y;
            geographic_cell_m(lat, g.pixel_scale_x, g.pixel_scale_y)
        }
        _ => {
            let f = linear_unit.map_or(1.0, unit_factor);
            (g.pixel_scale_x * f, g.pixel_scale_y * f)
        }
    }
}

fn unit_factor(code: u16) -> f64 {
    match code {
        9002 => 0.3048,
        9003 => 1200.0 / 3937.0,
        _ => 1.0,
    }
}

/// East-west and north-south size (m) of a cell `dlon_deg × dlat_deg` at latitude `lat_deg`.
pub(crate) fn geographic_cell_m(lat_deg: f64, dlon_deg: f64, dlat_deg: f64) -> (f64, f64) {
    let (m, n) = tm::radii_of_curvature(lat_deg.to_radians());
    (
        dlon_deg.to_radians() * n * lat_deg.to_radians().cos(),
        dlat_deg.to_radians() * m,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_geokey_given_twice_is_refused_naming_the_key() {
        // version 1.1.0, 2 keys: GTRasterTypeGeoKey (1025) twice with different values
        let dir = [1, 1, 0, 2, 1025, 0, 1, 1, 1025, 0, 1, 2];
        let e = parse_geokeys(&dir, None, Path::new("d.tif"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("d.tif"), "{e}");
        assert!(e.contains("GeoKey 1025 appears more than once"), "{e}");
        // the same keys once each are read
        let dir = [1, 1, 0, 2, 1024, 0, 1, 1, 1025, 0, 1, 2];
        let keys = parse_geokeys(&dir, None, Path::new("d.tif")).unwrap();
        assert_eq!((keys.short(1024), keys.short(1025)), (Some(1), Some(2)));
    }
}
