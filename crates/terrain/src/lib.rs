//! Digital elevation models for firepath (spec `uav-model.md` §1, `architecture.md` "terrain").
//!
//! The crate knows nothing about UAVs. It offers:
//! - [`Dem`]: a grid of ground heights in metres, with bilinear / nearest sampling in the
//!   model frame ([`LocalPoint`]: metres, x east, y north, origin at the south-west corner);
//! - [`DemError`]: every failure, naming the file, what was wrong and what was expected.
//!
//! Frames are types: [`RasterCell`] (row 0 = north edge) and [`LocalPoint`] (model frame).

mod dem;
mod error;
mod frames;
pub mod georef;
pub mod tm;

pub use dem::{Dem, DemStats, LocalExtent};
pub use error::DemError;
pub use frames::{LatLon, LocalPoint, RasterCell};
pub use georef::{Crs, GeoReference, RasterType};
pub use tm::UtmZone;
