//! Digital elevation models for firepath (spec `uav-model.md` §1, `architecture.md` "terrain").
//!
//! The crate knows nothing about UAVs. It offers:
//! - [`Dem`]: a grid of ground heights in metres, with bilinear / nearest sampling in the
//!   model frame ([`LocalPoint`]: metres, x east, y north, origin at the south-west corner);
//! - readers, one per file: [`geotiff`], [`ascii_grid`], [`hgt`], behind [`Dem::open`], all
//!   bounded by [`ReadLimits`];
//! - georeferencing ([`GeoReference`], [`Dem::to_wgs84`]) with our own transverse Mercator
//!   ([`tm`]);
//! - seeded synthetic terrain ([`synthetic`]);
//! - terrain clearance along 3-D segments, naive and with a max-height pyramid ([`clearance`]),
//!   and the exact lowest clearance of a segment over the bilinear surface ([`exact_clearance`]);
//! - [`DemError`]: every failure, naming the file, what was wrong and what was expected.
//!
//! Frames are types: [`RasterCell`] (row 0 = north edge) and [`LocalPoint`] (model frame).

pub mod ascii_grid;
pub mod clearance;
mod dem;
mod error;
pub mod exact_clearance;
mod frames;
#[cfg(feature = "gdal")]
pub mod gdal_reader;
pub mod georef;
pub mod geotiff;
mod geotiff_chunks;
pub mod geotiff_write;
pub mod hgt;
mod limits;
pub mod model_frame;
mod open;
mod prj;
pub mod projection;
pub mod synthetic;
pub mod tm;
pub mod voids;
pub mod wkt;
mod write;

pub use dem::{Dem, DemStats, LocalExtent};
pub use error::DemError;
pub use frames::{LatLon, LocalPoint, RasterCell};
pub use georef::{Crs, GeoReference, RasterType};
pub use limits::ReadLimits;
pub use tm::UtmZone;
pub use voids::{NodataRule, VoidReport};
