//! Georeferencing: how raster positions map to a coordinate reference system, and from there to
//! WGS84 latitude/longitude (spec `uav-model.md` §1 "Georeferenced DEMs keep their CRS";
//! `architecture.md` terrain "local ENU metres ⇄ WGS84").
//!
//! A [`GeoReference`] always stores the **corner** of the top-left pixel (a PixelIsPoint file's
//! tiepoint is shifted by half a cell when read), so one affine map serves both raster types.
//!
//! Datum note: GDA94 (EPSG:6283) and WGS84 (EPSG:6326) use ellipsoids that differ by < 0.1 mm
//! in shape; the datums themselves differ by about 1–2 m (plate motion since 1994). Coordinates
//! in GDA94 are returned as if they were WGS84, so lat/lon carry that 1–2 m uncertainty — far
//! below a 5 m DEM cell.

use serde::Serialize;

use crate::frames::LatLon;
use crate::tm::{self, UtmZone};

/// How a GeoTIFF declares the meaning of a pixel (RasterTypeGeoKey 1025).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum RasterType {
    /// A pixel covers an area; the tiepoint is the corner of pixel (0, 0). GeoTIFF default.
    PixelIsArea,
    /// A pixel is a point sample; the tiepoint is the centre of pixel (0, 0).
    PixelIsPoint,
}

/// A coordinate reference system, as far as this crate needs to know it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum Crs {
    /// A projected CRS named by its EPSG code in the file (ProjectedCSTypeGeoKey).
    ProjectedEpsg {
        /// The EPSG code.
        code: u16,
        /// The file's citation text, if any.
        citation: Option<String>,
    },
    /// A user-defined (32767) projected CRS given by its parts.
    UserDefinedProjected {
        /// ProjectionGeoKey (e.g. 16148 = UTM zone 48 South).
        projection_code: Option<u16>,
        /// Geodetic datum code (GeogGeodeticDatumGeoKey, e.g. 6283 = GDA94).
        datum_code: Option<u16>,
        /// Linear unit code (ProjLinearUnitsGeoKey, 9001 = metre).
        linear_unit_code: Option<u16>,
        /// The EPSG projected CRS these parts amount to, when we recognise them.
        equivalent_epsg: Option<u16>,
        /// The file's citation text, if any.
        citation: Option<String>,
    },
    /// Geographic coordinates in degrees (e.g. SRTM `.hgt`, EPSG:4326 GeoTIFFs).
    Geographic {
        /// The EPSG geographic CRS code (4326 WGS84, 4283 GDA94 …), if known.
        code: Option<u16>,
    },
    /// A local tangent plane (east/north metres) anchored at a geographic origin; the map
    /// coordinates are metres east/north of `origin`. See [`GeoReference::local_origin`].
    LocalTangent {
        /// Geographic position of map coordinate (0, 0).
        origin: LatLon,
    },
    /// A CRS read from WKT text without an EPSG code (e.g. an Esri `.prj`), with the PROJ
    /// string built from its parameters.
    Wkt {
        /// The CRS's name in the WKT.
        name: String,
        /// The PROJ string it amounts to.
        proj: String,
    },
    /// The source declares no CRS (e.g. an ASCII grid without `.prj`); coordinates are kept as
    /// given but cannot be turned into lat/lon.
    Unknown,
}

impl Crs {
    /// A human-readable name, e.g. `"user-defined, equivalent to EPSG:28348 (GDA94 / MGA zone
    /// 48)"`.
    pub fn describe(&self) -> String {
        match self {
            Crs::ProjectedEpsg { code, citation } => match citation {
                Some(c) => format!("EPSG:{code} ({c})"),
                None => format!("EPSG:{code}"),
            },
            Crs::UserDefinedProjected {
                equivalent_epsg,
                citation,
                projection_code,
                datum_code,
                ..
            } => {
                let parts = match equivalent_epsg {
                    Some(code) => format!("user-defined, equivalent to EPSG:{code}"),
                    None => format!(
                        "user-defined (projection {}, datum {})",
                        projection_code.map_or("?".into(), |c| c.to_string()),
                        datum_code.map_or("?".into(), |c| c.to_string())
                    ),
                };
                match citation {
                    Some(c) => format!("{parts} ({c})"),
                    None => parts,
                }
            }
            Crs::Geographic { code: Some(code) } => format!("geographic EPSG:{code}"),
            Crs::Geographic { code: None } => "geographic (unknown datum)".to_string(),
            Crs::LocalTangent { origin } => format!(
                "local tangent plane at {:.6}°, {:.6}° (WGS84)",
                origin.lat_deg, origin.lon_deg
            ),
            Crs::Wkt { name, .. } => format!("{name} (from WKT, no EPSG code)"),
            Crs::Unknown => "unknown".to_string(),
        }
    }

    /// The EPSG code of the CRS, stated or equivalent.
    pub fn epsg(&self) -> Option<u16> {
        match self {
            Crs::ProjectedEpsg { code, .. } => Some(*code),
            Crs::UserDefinedProjected {
                equivalent_epsg, ..
            } => *equivalent_epsg,
            Crs::Geographic { code } => *code,
            _ => None,
        }
    }

    /// The UTM zone of a projected CRS on a WGS84-compatible (GRS80) ellipsoid, if it is one.
    pub fn utm_zone(&self) -> Option<UtmZone> {
        match self {
            Crs::ProjectedEpsg { code, .. } => utm_of_epsg(*code),
            Crs::UserDefinedProjected {
                equivalent_epsg: Some(code),
                linear_unit_code,
                ..
            } if linear_unit_code.is_none_or(|u| u == 9001) => utm_of_epsg(*code),
            _ => None,
        }
    }

    /// A note on the datum relative to WGS84, for reports.
    pub fn datum_note(&self) -> Option<&'static str> {
        let code = self.epsg()?;
        match code {
            28348..=28358 | 4283 => {
                Some("GDA94: treated as WGS84; the datums differ by about 1-2 m")
            }
            7846..=7859 | 7844 => Some("GDA2020: treated as WGS84; within about 0.1-0.5 m"),
            25828..=25838 | 4258 => Some("ETRS89: treated as WGS84; within about 1 m"),
            26901..=26923 | 4269 => {
                Some("NAD83: treated as WGS84; the datums differ by about 1-2 m")
            }
            _ => None,
        }
    }
}

/// The EPSG projected CRS equivalent to a user-defined (ProjectionGeoKey, datum) pair, for the
/// UTM-based families on GRS80/WGS84 ellipsoids. ProjectionGeoKey 160zz = UTM zone zz North,
/// 161zz = zone zz South.
pub fn equivalent_epsg(projection_code: u16, datum_code: u16) -> Option<u16> {
    let (zone, south) = match projection_code {
        16001..=16060 => (projection_code - 16000, false),
        16101..=16160 => (projection_code - 16100, true),
        _ => return None,
    };
    match (datum_code, south) {
        (6326, false) => Some(32600 + zone),
        (6326, true) => Some(32700 + zone),
        // GDA94 / MGA zones 48-58 (MGA is UTM South on GDA94).
        (6283, true) if (48..=58).contains(&zone) => Some(28300 + zone),
        // GDA2020 / MGA zones 46-59.
        (1168, true) if (46..=59).contains(&zone) => Some(7800 + zone),
        (6269, false) if (1..=23).contains(&zone) => Some(26900 + zone),
        (6258, false) if (28..=38).contains(&zone) => Some(25800 + zone),
        _ => None,
    }
}

/// The UTM zone of an EPSG projected CRS code on a GRS80/WGS84 ellipsoid.
pub fn utm_of_epsg(code: u16) -> Option<UtmZone> {
    let (zone, south) = match code {
        32601..=32660 => (code - 32600, false),
        32701..=32760 => (code - 32700, true),
        28348..=28358 => (code - 28300, true),
        7846..=7859 => (code - 7800, true),
        26901..=26923 => (code - 26900, false),
        25828..=25838 => (code - 25800, false),
        _ => return None,
    };
    Some(UtmZone {
        zone: zone as u8,
        south,
    })
}

/// Where the raster sits in its CRS: an axis-aligned affine map from raster to map coordinates.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GeoReference {
    /// The coordinate reference system of the map coordinates.
    pub crs: Crs,
    /// Map x (easting, or longitude for geographic CRSs) of the top-left pixel's **corner**.
    pub top_left_x: f64,
    /// Map y (northing, or latitude) of the top-left pixel's corner.
    pub top_left_y: f64,
    /// Map units per pixel eastward (> 0).
    pub pixel_scale_x: f64,
    /// Map units per pixel southward (> 0; map y decreases down the rows).
    pub pixel_scale_y: f64,
    /// What the file declared (the corner above is already adjusted for it).
    pub raster_type: RasterType,
}

impl GeoReference {
    /// A local tangent-plane georeference for synthetic terrain: `dem`'s south-west corner is
    /// at `sw_corner` and map coordinates are metres east/north of it (see also
    /// [`crate::Dem::with_local_origin`]).
    ///
    /// Lat/lon use an equirectangular approximation with the WGS84 meridional and normal radii
    /// of curvature at the origin. The neglected terms grow like d²·tan(φ)/(2R): about 0.1 m at
    /// 1 km and 45° latitude, under 1 m within 3 km below 60° — far below a DEM cell.
    pub fn local_origin(sw_corner: LatLon, dem: &crate::Dem) -> Self {
        Self {
            crs: Crs::LocalTangent { origin: sw_corner },
            top_left_x: 0.0,
            top_left_y: dem.rows() as f64 * dem.cell_height_m(),
            pixel_scale_x: dem.cell_width_m(),
            pixel_scale_y: dem.cell_height_m(),
            raster_type: RasterType::PixelIsArea,
        }
    }

    /// Map coordinates of a fractional raster position (`col_f` from the west edge, `row_f` from
    /// the north edge, both in pixels, 0 = the edge).
    pub fn raster_to_map(&self, col_f: f64, row_f: f64) -> (f64, f64) {
        (
            self.top_left_x + col_f * self.pixel_scale_x,
            self.top_left_y - row_f * self.pixel_scale_y,
        )
    }

    /// WGS84 lat/lon of map coordinates, when the CRS is UTM, geographic or local tangent.
    pub fn map_to_wgs84(&self, x: f64, y: f64) -> Option<LatLon> {
        match &self.crs {
            Crs::Geographic { .. } => Some(LatLon::new(y, x)),
            Crs::LocalTangent { origin } => Some(local_tangent_to_wgs84(*origin, x, y)),
            crs => {
                let zone = crs.utm_zone()?;
                Some(tm::utm_inverse(zone, x, y))
            }
        }
    }
}

/// Equirectangular local tangent plane: metres east/north of `origin` to lat/lon (WGS84 radii).
pub fn local_tangent_to_wgs84(origin: LatLon, east_m: f64, north_m: f64) -> LatLon {
    let (m, n) = tm::radii_of_curvature(origin.lat_deg.to_radians());
    let lat = origin.lat_deg + (north_m / m).to_degrees();
    let lon = origin.lon_deg + (east_m / (n * origin.lat_deg.to_radians().cos())).to_degrees();
    LatLon::new(lat, lon)
}
