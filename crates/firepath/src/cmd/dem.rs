//! `firepath dem info FILE [--json]`: describe a DEM (size, cell size, CRS with its EPSG
//! equivalence, extent in metres and lat/lon, height statistics, NoData), using the `terrain`
//! crate's readers (`uav-model.md` §1). Errors are one line naming the file; exit code 2.

use std::path::PathBuf;

use serde::Serialize;
use terrain::{Dem, LatLon, LocalPoint, RasterType};

use crate::limits::Limits;

/// Work with digital elevation models.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub command: DemCommand,
}

/// `firepath dem` subcommands.
#[derive(Debug, clap::Subcommand)]
pub enum DemCommand {
    /// Describe a DEM file (GeoTIFF, Esri ASCII grid, SRTM .hgt).
    Info(InfoArgs),
}

/// Arguments of `firepath dem info`.
#[derive(Debug, clap::Args)]
pub struct InfoArgs {
    /// The DEM file.
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Which band of a multi-band GeoTIFF (1-based).
    #[arg(long, default_value_t = 1, value_name = "N")]
    pub band: usize,
}

/// What `dem info` reports (also its JSON form).
#[derive(Debug, Serialize)]
struct Info {
    file: String,
    cols: usize,
    rows: usize,
    bands: usize,
    band: usize,
    cell_width_m: f64,
    cell_height_m: f64,
    width_m: f64,
    height_m: f64,
    crs: Option<String>,
    epsg: Option<u16>,
    crs_user_defined: bool,
    datum_note: Option<String>,
    raster_type: Option<&'static str>,
    /// The CRS as the PROJ string used to transform it (none: no lat/lon for this CRS).
    proj_definition: Option<String>,
    /// `native` (the CRS grid in metres) or `local-affine` (a local transverse Mercator
    /// approximated over the raster): the model frame for this CRS.
    model_frame: Option<terrain::model_frame::FrameKind>,
    /// One-line description of the model frame and the figures behind the choice.
    model_frame_note: Option<String>,
    /// Largest error of the affine model frame over the map (m; 0 for native).
    frame_affine_error_m: Option<f64>,
    /// Angle from true north to the raster's up direction at the centre, degrees clockwise.
    grid_north_deg: Option<f64>,
    map_extent: Option<MapExtent>,
    wgs84_extent: Option<GeoExtent>,
    min_m: Option<f64>,
    max_m: Option<f64>,
    mean_m: Option<f64>,
    valid_cells: usize,
    nodata_value: Option<f32>,
    nodata_cells: usize,
}

#[derive(Debug, Serialize)]
struct MapExtent {
    min_x: f64,
    max_x: f64,
    min_y: f64,
    max_y: f64,
}

#[derive(Debug, Serialize)]
struct GeoExtent {
    south_deg: f64,
    north_deg: f64,
    west_deg: f64,
    east_deg: f64,
}

/// Runs `firepath dem …`.
pub fn run(args: Args, limits: &Limits) -> anyhow::Result<()> {
    match args.command {
        DemCommand::Info(a) => info(a, limits),
    }
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

fn info(args: InfoArgs, limits: &Limits) -> anyhow::Result<()> {
    // The DemError message already names the file; keep it one line.
    let dem = Dem::open_band(&args.file, &limits.raster, args.band)
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    let ext = dem.extent_m();
    let corners = [
        ext.min,
        LocalPoint::new(ext.max.x_m, ext.min.y_m),
        ext.max,
        LocalPoint::new(ext.min.x_m, ext.max.y_m),
    ];
    let g = dem.georef();
    let map_extent = g.map(|_| {
        let pts: Vec<(f64, f64)> = corners.iter().filter_map(|&p| dem.to_map(p)).collect();
        MapExtent {
            min_x: pts.iter().map(|p| p.0).fold(f64::INFINITY, f64::min),
            max_x: pts.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max),
            min_y: pts.iter().map(|p| p.1).fold(f64::INFINITY, f64::min),
            max_y: pts.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max),
        }
    });
    let ll: Option<Vec<LatLon>> = corners.iter().map(|&p| dem.to_wgs84(p)).collect();
    let wgs84_extent = ll.map(|v| GeoExtent {
        south_deg: v.iter().map(|p| p.lat_deg).fold(f64::INFINITY, f64::min),
        north_deg: v
            .iter()
            .map(|p| p.lat_deg)
            .fold(f64::NEG_INFINITY, f64::max),
        west_deg: v.iter().map(|p| p.lon_deg).fold(f64::INFINITY, f64::min),
        east_deg: v
            .iter()
            .map(|p| p.lon_deg)
            .fold(f64::NEG_INFINITY, f64::max),
    });
    let s = dem.stats();
    let info = Info {
        file: args.file.display().to_string(),
        cols: dem.cols(),
        rows: dem.rows(),
        bands: dem.band_count(),
        band: args.band,
        cell_width_m: dem.cell_width_m(),
        cell_height_m: dem.cell_height_m(),
        width_m: ext.width_m(),
        height_m: ext.height_m(),
        crs: g.map(|g| g.crs.describe()),
        epsg: g.and_then(|g| g.crs.epsg()),
        crs_user_defined: matches!(
            g.map(|g| &g.crs),
            Some(terrain::Crs::UserDefinedProjected { .. })
        ),
        datum_note: match dem.crs_transform() {
            Some(t) if t.shifts_datum() => Some(
                "lat/lon shifted to WGS84 with the EPSG definition's Helmert (+towgs84) \
                 parameters; a few metres from PROJ's best transformation"
                    .to_string(),
            ),
            _ => g.and_then(|g| g.crs.datum_note()).map(str::to_string),
        },
        raster_type: g.map(|g| match g.raster_type {
            RasterType::PixelIsArea => "PixelIsArea",
            RasterType::PixelIsPoint => "PixelIsPoint",
        }),
        proj_definition: dem.crs_transform().map(|t| t.definition().to_string()),
        model_frame: dem.model_frame().map(|f| f.kind),
        model_frame_note: dem.model_frame().map(|f| f.describe()),
        frame_affine_error_m: dem.model_frame().map(|f| f.affine_error_m),
        grid_north_deg: dem.model_frame().map(|f| f.convergence_deg),
        map_extent,
        wgs84_extent,
        min_m: finite(s.min_m),
        max_m: finite(s.max_m),
        mean_m: finite(s.mean_m),
        valid_cells: s.valid_count,
        nodata_value: dem.nodata(),
        nodata_cells: s.nodata_count,
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&info)?);
    } else {
        print!("{}", text(&info));
    }
    Ok(())
}

/// `v` with `decimals` decimals, trailing zeros (and a bare point) removed: `566710.0000000009`
/// at 3 decimals is `566710`, `5.25` stays `5.25`.
fn trimmed(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".to_string()
    } else {
        s
    }
}

/// Decimals that resolve a thousandth of `cell` (a map coordinate's sensible precision:
/// millimetres for 5 m cells, 1e-7° for 3″ cells), 0–10.
fn decimals_for(cell: f64) -> usize {
    if !(cell.is_finite() && cell > 0.0) {
        return 3;
    }
    (-(cell / 1000.0).log10()).ceil().clamp(0.0, 10.0) as usize
}

fn hemi(v: f64, pos: char, neg: char) -> String {
    format!("{:.5}°{}", v.abs(), if v < 0.0 { neg } else { pos })
}

fn text(i: &Info) -> String {
    let mut out = String::new();
    let mut line = |k: &str, v: String| out.push_str(&format!("{k:<12} {v}\n"));
    line("file:", i.file.clone());
    line(
        "size:",
        format!(
            "{} columns x {} rows ({} cells)",
            i.cols,
            i.rows,
            i.cols * i.rows
        ),
    );
    if i.bands > 1 {
        line("bands:", format!("{} (reading band {})", i.bands, i.band));
    }
    line(
        "cell size:",
        format!(
            "{} m x {} m",
            trimmed(i.cell_width_m, 6),
            trimmed(i.cell_height_m, 6)
        ),
    );
    line(
        "CRS:",
        i.crs
            .clone()
            .unwrap_or_else(|| "none (not georeferenced)".into()),
    );
    if let Some(n) = &i.datum_note {
        line("datum:", n.clone());
    }
    if let Some(r) = i.raster_type {
        line("raster type:", r.to_string());
    }
    match (&i.model_frame_note, &i.crs) {
        (Some(n), _) => line("model frame:", n.clone()),
        (None, Some(_)) => line(
            "model frame:",
            "the CRS grid, its units taken as metres (CRS not in our EPSG definitions: no \
             lat/lon)"
                .into(),
        ),
        (None, None) => {}
    }
    line(
        "extent:",
        format!(
            "{} m x {} m (model frame)",
            trimmed(i.width_m, 3),
            trimmed(i.height_m, 3)
        ),
    );
    if let Some(m) = &i.map_extent {
        line("map extent:", {
            // The map units' cell: the extent over the raster size.
            let cell = ((m.max_x - m.min_x) / i.cols.max(1) as f64)
                .min((m.max_y - m.min_y) / i.rows.max(1) as f64);
            let d = decimals_for(cell);
            format!(
                "x {} .. {}, y {} .. {}",
                trimmed(m.min_x, d),
                trimmed(m.max_x, d),
                trimmed(m.min_y, d),
                trimmed(m.max_y, d)
            )
        });
    }
    if let Some(g) = &i.wgs84_extent {
        line(
            "lat/lon:",
            format!(
                "{} .. {}, {} .. {} (WGS84)",
                hemi(g.south_deg, 'N', 'S'),
                hemi(g.north_deg, 'N', 'S'),
                hemi(g.west_deg, 'E', 'W'),
                hemi(g.east_deg, 'E', 'W')
            ),
        );
    }
    match (i.min_m, i.max_m, i.mean_m) {
        (Some(lo), Some(hi), Some(mean)) => line(
            "heights:",
            format!("min {lo:.2} m, max {hi:.2} m, mean {mean:.2} m"),
        ),
        _ => line("heights:", "no valid cell".into()),
    }
    line(
        "NoData:",
        match i.nodata_value {
            Some(v) => format!("value {v:e}, {} cells", i.nodata_cells),
            None => format!("no value declared, {} non-finite cells", i.nodata_cells),
        },
    );
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coordinates_print_at_the_cells_precision() {
        assert_eq!(trimmed(566_710.000_000_000_9, decimals_for(5.0)), "566710");
        assert_eq!(trimmed(8_838_245.25, decimals_for(5.0)), "8838245.25");
        assert_eq!(decimals_for(5.0), 3);
        // 3-arc-second cells in degrees: 1e-7 degree.
        assert_eq!(decimals_for(1.0 / 1200.0), 7);
        assert_eq!(trimmed(105.000_000_04, 7), "105");
        assert_eq!(trimmed(-0.000_000_01, 3), "0");
        assert_eq!(decimals_for(f64::NAN), 3);
        assert_eq!(trimmed(5.0, 6), "5");
    }
}
