//! UAV path-planning model (spec `uav-model.md`): what firepath optimizes when it plans a
//! drone's path over terrain.
//!
//! - [`config`]: [`PathConfig`] and its parts — what a scenario is converted into (§1–§7);
//! - [`encoding`]: the spherical-vector encoding, its bounds, decoding with repair (§2);
//!
//! Errors are [`ModelError`]s naming the field and the value.

pub mod config;
pub mod encoding;
mod error;

pub use config::{
    AltitudeBand, CostModel, ObjectiveWeights, PathConfig, PlanPoint, Threat, TimedPath,
    TimedPoint, UavParams, WindField, WindVector,
};
pub use encoding::{AzimuthCentre, ClampBox, SphericalEncoding};
pub use error::ModelError;
