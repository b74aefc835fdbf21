//! `plan --compare` as a lab campaign (issue #12 item 3; issue #13 item 6): every UAV of one
//! scenario is a campaign problem (`uav:SCENARIO/UAV`, [`crate::uav_problem`]), so a
//! comparison of algorithms on a scenario gets the campaign's resume, shards, union-normalised
//! HV ([`crate::reference`]) and Wilcoxon tables ([`crate::report`]).
//!
//! Protocol difference from the old per-fleet comparison: UAV k > 1 is planned against the
//! earlier UAVs' paths of **one** reference plan (`firepath plan SCENARIO --seed 1`), frozen
//! for every algorithm and run, so every algorithm solves the same problem (issue #13 item 6).

use std::path::Path;

use moo::algorithms::registry::{by_name, lookup, AlgorithmOptions};
use moo::{Algorithm, MooError};
use uav::scenario::{LoadOptions, Scenario};

use crate::campaign::{AlgorithmSetup, CampaignOutcome, CampaignSpec};
use crate::error::LabError;
use crate::uav_problem::{UavOptions, PREFIX};
use crate::{Budget, Campaign, RunRecord, Shard};

/// Builds an algorithm of the engine's catalogue for a campaign run: the budget's population
/// unless the algorithm sizes its own for `evaluations` (MOEA/D-DRA at 300,000), the setup's
/// archive and leader weights, MOEA/D weight files from `weights_dir`. An unknown name is
/// answered with the catalogue's names and, for a typo, the closest one.
pub fn catalogue_algorithm(
    name: &str,
    setup: &AlgorithmSetup,
    evaluations: Option<usize>,
    weights_dir: Option<&Path>,
) -> Result<Box<dyn Algorithm>, String> {
    let population = lookup(name)
        .ok()
        .zip(evaluations)
        .and_then(|(d, e)| (d.budget_population)(e, setup.n_obj))
        .unwrap_or(setup.population);
    let options = AlgorithmOptions {
        population,
        archive_capacity: Some(setup.archive_capacity),
        leader_weights: setup.leader_weights.clone(),
        weights_dir: weights_dir.map(Path::to_path_buf),
        ..AlgorithmOptions::default()
    };
    by_name(name, &options).map_err(|e| match e {
        MooError::UnknownAlgorithm {
            suggestion, known, ..
        } => match suggestion {
            Some(s) => format!("{known} (did you mean `{s}`?)"),
            None => known,
        },
        other => other.to_string(),
    })
}

/// What [`compare_on_scenario`] compares.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// A bundled scenario name or a scenario file.
    pub scenario: String,
    /// Algorithms; the first is the baseline of the Wilcoxon marks.
    pub algorithms: Vec<String>,
    /// Runs per algorithm and UAV.
    pub runs: usize,
    /// Budget of every run ([`Budget::Scenario`]: what `plan` spends).
    pub budget: Budget,
    /// Base seed of the campaign.
    pub base_seed: u64,
    /// DEM override and seeding.
    pub uav: UavOptions,
}

impl Comparison {
    /// The campaign it is: every UAV of the scenario a problem ([`scenario_problems`]).
    pub fn spec(&self) -> Result<CampaignSpec, LabError> {
        Ok(CampaignSpec {
            problems: scenario_problems(&self.scenario, &self.uav)?,
            algorithms: self.algorithms.clone(),
            runs: self.runs,
            budget: self.budget,
            base_seed: self.base_seed,
            uav: self.uav.clone(),
        })
    }
}

/// The campaign problems of every UAV of `scenario`, in priority order.
pub fn scenario_problems(scenario: &str, uav: &UavOptions) -> Result<Vec<String>, LabError> {
    let mut load = LoadOptions::from_env();
    if let Some(dem) = &uav.dem {
        load = load.with_dem(dem);
    }
    let s = Scenario::resolve_with(scenario, &load).map_err(|e| LabError::Problem {
        name: scenario.to_string(),
        message: e.to_string(),
    })?;
    Ok(s.uavs
        .iter()
        .map(|u| format!("{PREFIX}{scenario}/{}", u.id))
        .collect())
}

/// Runs (or resumes) the comparison as a campaign in `out` (`jobs` runs at a time) and writes
/// its `summary.csv`, `tables.md` and `reference/`; returns the campaign's outcome and every
/// record with its HV.
pub fn compare_on_scenario(
    comparison: &Comparison,
    out: &Path,
    jobs: usize,
    cancel: Option<moo::CancelToken>,
    on_run: &(dyn Fn(&crate::campaign::CampaignProgress<'_>) + Sync),
) -> Result<(CampaignOutcome, Vec<RunRecord>), LabError> {
    let spec = comparison.spec()?;
    let evaluations = comparison.budget.evaluations();
    let factory = move |name: &str, setup: &AlgorithmSetup| {
        catalogue_algorithm(name, setup, evaluations, None)
    };
    let mut campaign = Campaign::new(spec, out, jobs, Shard::ALL, &factory)?;
    if let Some(token) = cancel {
        campaign = campaign.with_cancel(token);
    }
    let outcome = campaign.run(on_run)?;
    let records = campaign.records_with_references()?;
    crate::report::write_report(out, &campaign.spec_with_external()?, &records)?;
    Ok((outcome, records))
}
