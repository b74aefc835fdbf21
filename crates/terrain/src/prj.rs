//! The `.prj` sidecar of an Esri ASCII grid (spec `uav-model.md` §1 "Georeferenced DEMs keep
//! their CRS"; issue 16 item 3 "`.asc` + `.prj`"): WKT read by [`crate::wkt`], then the same
//! CRS transform and model-frame choice as a GeoTIFF's.

use std::path::{Path, PathBuf};

use crate::dem::Dem;
use crate::error::DemError;
use crate::georef::GeoReference;
use crate::geotiff::attach_transform;
use crate::projection::CrsTransform;

/// Largest `.prj` read (WKT of the most verbose CRSs is a few KB).
const MAX_PRJ_BYTES: u64 = 64 * 1024;

/// The sidecar path: same stem, extension `prj` (or `PRJ`), if such a file exists.
fn sidecar(path: &Path) -> Option<PathBuf> {
    ["prj", "PRJ"]
        .iter()
        .map(|e| path.with_extension(e))
        .find(|p| p.is_file())
}

/// Attaches `g` to `dem` with the CRS of `path`'s `.prj` when there is one (an unreadable or
/// unsupported `.prj` is an error naming it: a silently ignored CRS would misplace the map).
pub(crate) fn attach_sidecar_prj(
    dem: Dem,
    mut g: GeoReference,
    path: &Path,
) -> Result<Dem, DemError> {
    let Some(prj) = sidecar(path) else {
        return Ok(dem.with_georef(g));
    };
    let len = std::fs::metadata(&prj)
        .map_err(|source| DemError::Io {
            path: prj.clone(),
            source,
        })?
        .len();
    if len > MAX_PRJ_BYTES {
        return Err(DemError::format(
            &prj,
            format!("{len} bytes"),
            format!("a WKT CRS of at most {MAX_PRJ_BYTES} bytes"),
        ));
    }
    let text = std::fs::read_to_string(&prj).map_err(|source| DemError::Io {
        path: prj.clone(),
        source,
    })?;
    let (crs, proj) = crate::wkt::crs_from_wkt(&text).map_err(|why| DemError::Unsupported {
        path: prj.clone(),
        what: format!("CRS text ({why})"),
        supported: "WKT1 projected or geographic CRSs (GDAL or Esri .prj); or remove the .prj \
                    to read the grid without a CRS"
            .into(),
    })?;
    let t = CrsTransform::from_proj_string(&proj).map_err(|why| DemError::Unsupported {
        path: prj.clone(),
        what: format!("CRS {} ({why})", crs.describe()),
        supported: "CRSs the proj4rs library implements".into(),
    })?;
    g.crs = crs;
    attach_transform(dem, g, Some(t), None, path)
}
