//! Esri ASCII grid reader and writer (spec `uav-model.md` §1 "Readers"). Format: a header of
//! `key value` lines — `ncols`, `nrows`, `xllcorner|xllcenter`, `yllcorner|yllcenter`,
//! `cellsize` (or GDAL's `dx`/`dy`), optional `NODATA_value`; keys are case-insensitive — then
//! `nrows` rows of `ncols` numbers, north row first.
//!
//! The format carries no CRS: a sibling `.prj` (WKT, see [`crate::wkt`]) gives it when present;
//! without one the georeference is kept with [`Crs::Unknown`] and `cellsize` is taken to be
//! metres.

use std::io::{BufRead, BufReader};
use std::path::Path;

use crate::dem::Dem;
use crate::error::DemError;
use crate::georef::{Crs, GeoReference, RasterType};
use crate::limits::ReadLimits;
use crate::open::open_regular_file;
use crate::write::atomic_write;

/// The header keys of the format (lower case; the file's case does not matter).
const HEADER_KEYS: [&str; 10] = [
    "ncols",
    "nrows",
    "xllcorner",
    "xllcenter",
    "yllcorner",
    "yllcenter",
    "cellsize",
    "dx",
    "dy",
    "nodata_value",
];

/// The header quantities a key sets: `cellsize` sets both `dx` and `dy`, the corner and centre
/// forms set the same origin. Two keys setting one quantity conflict.
fn header_slots(key: &str) -> &'static [&'static str] {
    match key {
        "ncols" => &["ncols"],
        "nrows" => &["nrows"],
        "xllcorner" | "xllcenter" => &["x"],
        "yllcorner" | "yllcenter" => &["y"],
        "cellsize" => &["dx", "dy"],
        "dx" => &["dx"],
        "dy" => &["dy"],
        "nodata_value" => &["nodata"],
        _ => &[],
    }
}

/// Reads an Esri ASCII grid.
pub fn read_ascii_grid(path: &Path, limits: &ReadLimits) -> Result<Dem, DemError> {
    let file = open_regular_file(path)?;
    read_ascii_grid_from(BufReader::new(file), path, limits)
}

#[derive(Default)]
struct Header {
    ncols: Option<u64>,
    nrows: Option<u64>,
    x: Option<(f64, bool)>, // (value, is_centre)
    y: Option<(f64, bool)>,
    cellsize: Option<f64>,
    dx: Option<f64>,
    dy: Option<f64>,
    nodata: Option<f64>,
}

/// Reads an Esri ASCII grid from a buffered source; `path` only names it in errors.
pub fn read_ascii_grid_from<R: BufRead>(
    mut reader: R,
    path: &Path,
    limits: &ReadLimits,
) -> Result<Dem, DemError> {
    let io = |source| DemError::Io {
        path: path.into(),
        source,
    };
    let mut h = Header::default();
    let mut line = String::new();
    let mut line_no = 0usize;
    let mut seen: Vec<(String, usize)> = Vec::new();
    // Header lines until the first line that starts with a number.
    let first_data_line = loop {
        line.clear();
        if reader.read_line(&mut line).map_err(io)? == 0 {
            break None;
        }
        line_no += 1;
        let t = line.trim();
        if t.is_empty() {
            continue;
        }
        let mut it = t.split_whitespace();
        let k = it.next().unwrap_or_default();
        if k.starts_with(|c: char| c.is_ascii_digit() || c == '-' || c == '+' || c == '.') {
            break Some(t.to_string());
        }
        // The key first: a text file that is not a grid at all says so ("unknown header key
        // \"hello,\"") rather than complaining about the number of words on its first line.
        let key = k.to_ascii_lowercase();
        let unknown = || {
            DemError::format(
                path,
                format!("line {line_no}: unknown header key {k:?}"),
                "ncols, nrows, xllcorner/xllcenter, yllcorner/yllcenter, cellsize (or dx, dy), NODATA_value",
            )
        };
        if !HEADER_KEYS.contains(&key.as_str()) {
            return Err(unknown());
        }
        let v = it.next().ok_or_else(|| {
            DemError::format(
                path,
                format!("line {line_no}: header key {k:?} has no value"),
                "`key value`",
            )
        })?;
        // `ncols 2 junk` is not silently `ncols 2`.
        if let Some(extra) = it.next() {
            return Err(DemError::format(
                path,
                format!("line {line_no}: header key {k:?} has more than one value ({extra:?})"),
                "`key value`",
            ));
        }
        let num = |what: &str| -> Result<f64, DemError> {
            v.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    DemError::format(
                        path,
                        format!("line {line_no}: {what} = {v:?}"),
                        "a finite number",
                    )
                })
        };
        let count = |what: &str| -> Result<u64, DemError> {
            v.parse::<u64>().map_err(|_| {
                DemError::format(
                    path,
                    format!("line {line_no}: {what} = {v:?}"),
                    "a positive integer",
                )
            })
        };
        // A key given twice, or two keys for one quantity (`xllcorner` and `xllcenter`,
        // `cellsize` and `dx`), is refused: the later one silently won (a 4 km shift).
        if let Some((earlier, earlier_line)) = seen
            .iter()
            .find(|(e, _)| {
                let e = e.to_ascii_lowercase();
                header_slots(&e)
                    .iter()
                    .any(|s| header_slots(&key).contains(s))
            })
            .cloned()
        {
            return Err(DemError::format(
                path,
                format!(
                    "line {line_no}: header key {k:?} conflicts with {earlier:?} on line \
                     {earlier_line}"
                ),
                "each header quantity once (one of xllcorner/xllcenter, one of \
                 yllcorner/yllcenter, cellsize or dx + dy)",
            ));
        }
        seen.push((k.to_string(), line_no));
        match key.as_str() {
            "ncols" => h.ncols = Some(count("ncols")?),
            "nrows" => h.nrows = Some(count("nrows")?),
            "xllcorner" => h.x = Some((num("xllcorner")?, false)),
            "xllcenter" => h.x = Some((num("xllcenter")?, true)),
            "yllcorner" => h.y = Some((num("yllcorner")?, false)),
            "yllcenter" => h.y = Some((num("yllcenter")?, true)),
            "cellsize" => h.cellsize = Some(num("cellsize")?),
            "dx" => h.dx = Some(num("dx")?),
            "dy" => h.dy = Some(num("dy")?),
            "nodata_value" => h.nodata = Some(num("NODATA_value")?),
            _ => return Err(unknown()),
        }
    };
    let missing = |k: &str| {
        DemError::format(
            path,
            format!("header key {k} missing"),
            format!("a `{k}` line"),
        )
    };
    let ncols = h.ncols.ok_or_else(|| missing("ncols"))?;
    let nrows = h.nrows.ok_or_else(|| missing("nrows"))?;
    let (xll, x_centre) = h.x.ok_or_else(|| missing("xllcorner"))?;
    let (yll, y_centre) = h.y.ok_or_else(|| missing("yllcorner"))?;
    let (dx, dy) = match (h.cellsize, h.dx, h.dy) {
        (Some(c), _, _) => (c, c),
        (None, Some(dx), Some(dy)) => (dx, dy),
        _ => return Err(missing("cellsize")),
    };
    if dx <= 0.0 || dy <= 0.0 {
        return Err(DemError::format(
            path,
            format!("cell size ({dx}, {dy})"),
            "positive cell sizes",
        ));
    }
    let cells = limits.check(path, nrows, ncols)?;
    let x0 = if x_centre { xll - 0.5 * dx } else { xll };
    let y0 = if y_centre { yll - 0.5 * dy } else { yll };
    let (x1, y1) = (x0 + ncols as f64 * dx, y0 + nrows as f64 * dy);
    if !(x0.is_finite() && y0.is_finite() && x1.is_finite() && y1.is_finite()) {
        return Err(DemError::format(
            path,
            format!("grid from ({x0}, {y0}) to ({x1}, {y1}) (corner + ncols/nrows x cell size)"),
            "finite corner coordinates",
        ));
    }
    let nodata = h.nodata.map(|v| v as f32);

    // The header alone does not prove the values are there: reserve at most 1 Mi values up
    // front (a 40-byte header declaring 20000 x 20000 reserved 1.6 GB); the vector then grows
    // with the values actually read.
    let mut heights = Vec::with_capacity(cells.min(1 << 20));
    let mut push_line = |t: &str, line_no: usize| -> Result<(), DemError> {
        for tok in t.split_whitespace() {
            let v: f32 = tok.parse().map_err(|_| {
                DemError::format(path, format!("line {line_no}: value {tok:?}"), "a number")
            })?;
            if heights.len() == cells {
                return Err(DemError::format(
                    path,
                    format!("line {line_no}: more than {cells} values"),
                    format!("exactly ncols x nrows = {ncols} x {nrows} values"),
                ));
            }
            heights.push(v);
        }
        Ok(())
    };
    if let Some(t) = first_data_line {
        push_line(&t, line_no)?;
        loop {
            line.clear();
            if reader.read_line(&mut line).map_err(io)? == 0 {
                break;
            }
            line_no += 1;
            push_line(&line, line_no)?;
        }
    }
    if heights.len() != cells {
        return Err(DemError::format(
            path,
            format!("truncated: {} values after the header", heights.len()),
            format!("ncols x nrows = {ncols} x {nrows} = {cells} values"),
        ));
    }
    let georef = GeoReference {
        crs: Crs::Unknown,
        top_left_x: x0,
        top_left_y: y1,
        pixel_scale_x: dx,
        pixel_scale_y: dy,
        raster_type: RasterType::PixelIsArea,
    };
    let dem = Dem::new(nrows as usize, ncols as usize, dx, dy, heights, nodata)
        .map_err(|e| DemError::format(path, e.to_string(), "a consistent grid"))?;
    crate::prj::attach_sidecar_prj(dem, georef, path)
}

/// Writes `dem` as an Esri ASCII grid (atomically: temp file then rename). The corner comes
/// from the georeference (0, 0 without one); values are written with the shortest decimal
/// that reads back as the same f32, so a round trip is exact.
pub fn write_ascii_grid(dem: &Dem, path: &Path) -> Result<(), DemError> {
    let (x0, y_top) = dem
        .georef()
        .map_or((0.0, dem.rows() as f64 * dem.cell_height_m()), |g| {
            (g.top_left_x, g.top_left_y)
        });
    let (sx, sy) = dem
        .georef()
        .map_or((dem.cell_width_m(), dem.cell_height_m()), |g| {
            (g.pixel_scale_x, g.pixel_scale_y)
        });
    atomic_write(path, |w| {
        writeln!(w, "ncols {}", dem.cols())?;
        writeln!(w, "nrows {}", dem.rows())?;
        writeln!(w, "xllcorner {x0:?}")?;
        writeln!(w, "yllcorner {:?}", y_top - dem.rows() as f64 * sy)?;
        if sx == sy {
            writeln!(w, "cellsize {sx:?}")?;
        } else {
            writeln!(w, "dx {sx:?}")?;
            writeln!(w, "dy {sy:?}")?;
        }
        if let Some(nd) = dem.nodata() {
            writeln!(w, "NODATA_value {nd:?}")?;
        }
        for row in dem.heights().chunks(dem.cols()) {
            let mut first = true;
            for v in row {
                if !first {
                    w.write_all(b" ")?;
                }
                first = false;
                write!(w, "{v:?}")?;
            }
            w.write_all(b"\n")?;
        }
        w.flush()
    })
}
