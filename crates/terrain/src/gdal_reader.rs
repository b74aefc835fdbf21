//! Optional reader through GDAL (cargo feature `gdal`; issue 16 item 4): any raster GDAL opens
//! (VRT, JPEG 2000, netCDF, ERDAS, LZMA/LERC GeoTIFFs, …), read as stored (no resampling: the
//! band's pixels at full resolution), its geotransform, NoData and CRS. The CRS is taken by EPSG
//! code when GDAL identifies one, else as GDAL's PROJ.4 export, and then goes through the same
//! [`crate::projection::CrsTransform`] and model-frame choice as the pure-Rust readers.
//! References: GDAL raster data model (<https://gdal.org/user/raster_data_model.html>).

use std::path::Path;

use crate::dem::Dem;
use crate::error::DemError;
use crate::georef::{Crs, GeoReference, RasterType};
use crate::limits::ReadLimits;
use crate::projection::CrsTransform;

/// Reads band `band` (1-based) of any raster GDAL can open.
pub fn read_with_gdal(path: &Path, limits: &ReadLimits, band: usize) -> Result<Dem, DemError> {
    let gerr = |what: &str, e: gdal::errors::GdalError| DemError::Unsupported {
        path: path.into(),
        what: format!("{what} ({e})"),
        supported: "rasters GDAL opens".into(),
    };
    let ds = gdal::Dataset::open(path).map_err(|e| gerr("raster", e))?;
    let (w, h) = ds.raster_size();
    limits.check(path, h as u64, w as u64)?;
    let bands = ds.raster_count();
    if band == 0 || band > bands {
        return Err(DemError::invalid(
            format!("band of {}", path.display()),
            band,
            format!("1 to {bands} (the file has {bands} band(s))"),
        ));
    }
    let rb = ds.rasterband(band).map_err(|e| gerr("band", e))?;
    let nodata = rb.no_data_value().map(|v| v as f32);
    let buf = rb
        .read_as::<f32>((0, 0), (w, h), (w, h), None)
        .map_err(|e| gerr("pixels", e))?;
    let (_, heights) = buf.into_shape_and_vec();
    let dem = Dem::new(h, w, 1.0, 1.0, heights, nodata)
        .map_err(|e| DemError::format(path, e.to_string(), "a consistent raster"))?
        .with_band_count(bands);
    let Ok(gt) = ds.geo_transform() else {
        return Ok(dem);
    };
    if gt[2] != 0.0 || gt[4] != 0.0 || !(gt[1] > 0.0 && gt[5] < 0.0) {
        return Err(DemError::Unsupported {
            path: path.into(),
            what: format!("geotransform {gt:?} (rotated or not north-up)"),
            supported: format!(
                "north-up rasters; warp it with `gdalwarp {} {}-northup.tif`",
                path.display(),
                path.with_extension("").display()
            ),
        });
    }
    let g = |crs| GeoReference {
        crs,
        top_left_x: gt[0],
        top_left_y: gt[3],
        pixel_scale_x: gt[1],
        pixel_scale_y: -gt[5],
        raster_type: RasterType::PixelIsArea,
    };
    let Ok(mut srs) = ds.spatial_ref() else {
        // No CRS: pixel size taken as metres.
        let dem = Dem::new(h, w, gt[1], -gt[5], dem.heights().to_vec(), nodata)
            .map_err(|e| DemError::format(path, e.to_string(), "a consistent raster"))?
            .with_band_count(bands);
        return Ok(dem.with_georef(g(Crs::Unknown)));
    };
    let _ = srs.auto_identify_epsg();
    let code = match (srs.auth_name().as_deref(), srs.auth_code()) {
        (Some("EPSG"), Ok(c)) => u16::try_from(c).ok(),
        _ => None,
    };
    let from_code = code.and_then(|c| CrsTransform::from_epsg(c).ok().map(|t| (c, t)));
    let (crs, t) = match from_code {
        Some((c, t)) if srs.is_geographic() => (Crs::Geographic { code: Some(c) }, t),
        Some((c, t)) => (
            Crs::ProjectedEpsg {
                code: c,
                citation: srs.name(),
            },
            t,
        ),
        None => {
            let proj = srs.to_proj4().map_err(|e| gerr("CRS", e))?;
            let t = CrsTransform::from_proj_string(&proj).map_err(|why| DemError::Unsupported {
                path: path.into(),
                what: format!("CRS {proj:?} ({why})"),
                supported: "CRSs the proj4rs library implements".into(),
            })?;
            let crs = if srs.is_geographic() {
                Crs::Geographic { code: None }
            } else {
                Crs::Wkt {
                    name: srs.name().unwrap_or_else(|| "unnamed".into()),
                    proj: proj.clone(),
                }
            };
            (crs, t)
        }
    };
    // Native cell size for projected CRSs: pixel size times the unit (PROJ string's to_meter).
    let dem = Dem::new(
        h,
        w,
        gt[1] * t.to_meter(),
        -gt[5] * t.to_meter(),
        dem.heights().to_vec(),
        nodata,
    )
    .map_err(|e| DemError::format(path, e.to_string(), "a consistent raster"))?
    .with_band_count(bands);
    crate::geotiff::attach_transform(dem, g(crs), Some(t), None, path)
}
