//! # lab — experiment campaigns, after jMetal's lab
//!
//! A campaign is runs × problems × algorithms at a fixed budget. Every
//! finished run leaves `data/<algorithm>/<problem>/FUN<run>.csv` (objectives
//! of the final non-dominated set), `VAR<run>.csv` (its decision vectors) and
//! `RUN<run>.json` (seed, evaluations, seconds, indicators), each written
//! atomically, `RUN` last: a run whose `RUN` file exists is finished and is
//! never recomputed, so a killed campaign loses at most the runs in flight.
//! `--shard i/n` runs a deterministic 1/n of the runs, so a Slurm job array
//! or GNU parallel can spread a campaign over machines; the summary
//! (`summary.csv`, long format) and `tables.md` (mean ± sd, median and a
//! two-sided Wilcoxon rank-sum test of every algorithm against the first)
//! are rebuilt from every `RUN` file present.
//!
//! Problems are benchmarks or UAV path problems (`uav:SCENARIO/UAV`,
//! [`uav_problem`]), whose HV is taken against the union of all runs'
//! feasible fronts ([`reference`]).

pub mod budget;
pub mod campaign;
pub mod compare;
pub mod error;
pub mod reference;
pub mod report;
pub mod stats;
pub mod uav_problem;

pub use budget::Budget;
pub use campaign::{Campaign, CampaignLimits, RunKey, RunRecord, Shard};
pub use error::LabError;
