//! UAV path-planning model (spec `uav-model.md`): what firepath optimizes when it plans a
//! drone's path over terrain.
//!
//! - [`config`]: [`PathConfig`] and its parts — what a scenario is converted into (§1–§7);
//! - [`encoding`]: the spherical-vector encoding, its bounds, decoding with repair (§2);
//! - [`threat`], [`wind`]: threat cylinders (§3 F2) and wind regions (§3 F5);
//! - [`flown_path`]: F1–F5 and the constraint amounts of the firepath model revision 2, of the
//!   flown path (§3a);
//! - [`objectives`]: F1–F5 and raw constraint amounts of the paper model (§3–§4, revision 1);
//! - [`constraints`]: the named constraint groups and their breakdown (§4);
//! - [`separation`]: exact closest approach of timed polylines (§6);
//! - [`refine`]: bounded node moves then compass search on `(violation, scalar cost)` from a
//!   chosen path (issue 14);
//! - [`seeding`]: straight-line and Theta* graph-search seeds that avoid the threats (issue 14);
//! - [`spso_parity`]: SPSO's `MyCost.m` reproduced bit for bit (§5);
//! - [`problem`]: [`PathProblem`] (multi-objective) and [`ScalarPathProblem`] (scalar cost, §7)
//!   implementing [`moo::Problem`], and [`PathEvaluation`] for reports.
//!
//! Errors are [`ModelError`]s naming the field and the value.
//!
//! # Using it (scenario loader, the planner's fleets, CLI)
//! 1. Build a [`PathConfig`] (start from [`PathConfig::new`]; horizontal coordinates are in the
//!    frame of [`PathConfig::cost_model`] — model-frame metres for [`CostModel::Firepath`],
//!    SPSO's 1-based raster cells for [`CostModel::SpsoParity`]; see [`config`]).
//! 2. `PathProblem::new(config, Arc<terrain::Dem>)?` validates it; use it as a
//!    [`moo::Problem`] (5 objectives F1–F5, or 4 for parity: J1, J2_fin, J3, J4), or wrap it in
//!    [`ScalarPathProblem`] for single-objective search on the scalar cost.
//! 3. [`PathProblem::evaluate_detailed`] gives a [`PathEvaluation`] for reports (nodes with
//!    absolute altitudes, per-segment data, per-group raw and normalized amounts, SPSO's terms
//!    and `"inf"` display for parity, closest approach to each earlier UAV).
//! 4. [`PathProblem::timed_path`] gives the chosen path as a [`TimedPath`] to put in the next
//!    UAV's [`PathConfig::earlier_paths`] (spec §6).

pub mod config;
pub mod constraints;
pub mod encoding;
mod error;
pub mod flown_path;
pub mod objectives;
pub mod problem;
pub mod reachability;
pub mod refine;
pub mod scenario;
pub mod seeding;
pub mod separation;
pub mod spso_parity;
pub mod threat;
pub mod wind;

pub use config::{
    AltitudeBand, CostModel, ObjectiveWeights, PathConfig, PlanPoint, Threat, TimedPath,
    TimedPoint, UavParams, WindField, WindVector,
};
pub use constraints::{ConstraintBreakdown, GroupAmount};
pub use encoding::{AzimuthCentre, ClampBox, SphericalEncoding};
pub use error::ModelError;
pub use objectives::{ClearanceMethod, SegmentData};
pub use problem::{
    PathEvaluation, PathNode, PathProblem, ScalarPathProblem, SeparationReport,
    FIREPATH_OBJECTIVES, PARITY_OBJECTIVES,
};
pub use seeding::{SeedReport, SeedingMode};
pub use spso_parity::SpsoTerms;
