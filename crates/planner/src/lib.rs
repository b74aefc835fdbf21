//! `planner`: the front door of firepath — plan a scenario's fleet and get every result and
//! output file back (issue #12; spec `uav-model.md` §6–§8, `architecture.md` data flow). The
//! CLI (`firepath plan`), a Python binding or a server are thin layers over it.
//!
//! ```text
//! PlanRequest ──resolve()──▶ ResolvedPlan { scenario, settings }
//!             ──run(&mut dyn PlanObserver)──▶ PlanOutcome { uavs, pairs, timings }
//!             ──artefacts(figures)──▶ Vec<Artefact> ──write_artefacts(dir)
//! ```
//!
//! - [`request`]: settings resolution against the scenario's `[optimizer]` defaults;
//! - [`outcome`]: the run (UAVs in priority order with [`crate::fleet::plan_fleet`]; every
//!   Pareto-set member evaluated in detail on the fleet's own problem), the summary;
//! - [`observe`]: per-UAV progress; [`convergence`]: the archive recorder and its curve;
//! - [`artefacts`]: run.json / chosen.json (serde structs), the CSV tables, mission and
//!   figure adapters, atomic writing; [`georef`]: model frame ⇄ WGS84;
//! - [`plan_folder`]: earlier UAVs' chosen paths read back from a plan folder;
//! - [`summary`]: the end of a run for a terminal (80-column tables, warnings, next steps).
//!
//! - [`fleet`]: the fleet orchestration (UAVs in priority order, each against the earlier
//!   UAVs' chosen paths; the algorithm from the engine's catalogue; the decision-rule wiring),
//!   moved up from `uav` (issue #12 item 1), which keeps the model only.
//!
//! ```
//! let mut request = planner::PlanRequest::new("default");
//! request.population = Some(10);
//! request.evaluations = Some(20);
//! let outcome = request.resolve().unwrap().run(&mut planner::NoObserver).unwrap();
//! let files = outcome.artefacts(planner::Figures::None).unwrap();
//! assert!(files.iter().any(|f| f.path.ends_with("uav1/chosen.json")));
//! assert_eq!(files.last().unwrap().path, std::path::Path::new("run.json"));
//! ```

pub mod artefacts;
pub mod convergence;
mod error;
pub mod fleet;
pub mod georef;
pub mod observe;
pub mod outcome;
pub mod plan_folder;
pub mod request;
pub mod summary;

pub use artefacts::{write_artefacts, Artefact, Figures};
pub use convergence::{convergence_curve, Curve, Recorder, Snapshot};
pub use error::PlanError;
pub use observe::{NoObserver, PlanObserver};
pub use outcome::{PlanOutcome, SummaryTable, Timings, UavOutcome};
pub use plan_folder::earlier_paths;
pub use request::{PlanRequest, PlanSettings, ResolvedPlan};
