//! UAV path problems as campaign problems (issue #13 item 6, issue #14 item 5; spec
//! `uav-model.md` §6 fleets, §8 scenarios; `algorithms.md` §6 indicators).
//!
//! A campaign problem named `uav:SCENARIO/UAV` (or `uav:SCENARIO:UAV`) is the multi-objective
//! path problem of UAV `UAV` of `SCENARIO` (a bundled scenario name or a scenario file; the
//! last `:` — else the last `/` — separates the UAV id, so `uav:scenarios/hard/gap.toml/uav1`
//! works). The terrain is the scenario's, or
//! the campaign's DEM ([`UavOptions::dem`], like `firepath plan --dem`), else `FIREPATH_DEM`.
//!
//! For the UAV at priority k > 1 the earlier UAVs are planned **once**, when the campaign
//! resolves its problems: with the scenario's own algorithm (the `plan` default when the
//! scenario names none), run seed 1, the scenario's own budget and seeding, the weighted choice
//! rule — exactly `firepath plan SCENARIO --seed 1`, through [`planner`] — and their chosen
//! paths are frozen into
//! the separation constraint of UAV k, so every algorithm and run solves the same problem.
//!
//! Seeding ([`UavOptions::seeding`], `none|line|graph`, default: the scenario's
//! `[optimizer] seeding`) applies to the UAV being studied only; the frozen earlier UAVs keep
//! the scenario's own, so seeded and unseeded campaigns share one problem.
//!
//! Such problems have no analytic front: their runs record no IGD, and their hypervolume is
//! computed after the runs against the union of every run's feasible points
//! ([`crate::reference`]).

use std::path::PathBuf;

use moo::algorithms::registry::{self, Objectives};
use moo::Termination;
use serde::{Deserialize, Serialize};
use uav::scenario::{LoadOptions, Scenario};
use uav::{CostModel, PathProblem, SeedingMode, TimedPath};

use crate::error::LabError;

/// The prefix that makes a campaign problem a UAV problem.
pub const PREFIX: &str = "uav:";

/// The campaign settings that shape UAV problems (stored in `campaign.json`).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct UavOptions {
    /// DEM file replacing every UAV scenario's terrain (`--dem`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dem: Option<PathBuf>,
    /// Seeding of the studied UAV (`none`, `line` or `graph`; `None`: the scenario's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seeding: Option<String>,
}

impl UavOptions {
    /// True when nothing is set (the options are then left out of `campaign.json`).
    pub fn is_empty(&self) -> bool {
        self.dem.is_none() && self.seeding.is_none()
    }

    /// The seeding mode set, if any; an unknown name is an error naming `--seeding`.
    pub fn seeding_mode(&self) -> Result<Option<SeedingMode>, LabError> {
        self.seeding
            .as_deref()
            .map(|s| {
                SeedingMode::parse(s).ok_or_else(|| LabError::InvalidSetting {
                    field: "--seeding".into(),
                    value: s.into(),
                    expected: "none, line or graph".into(),
                })
            })
            .transpose()
    }
}

/// `uav:SCENARIO/UAV` split into its scenario and UAV id; `None` for other names.
///
/// ```
/// use lab::uav_problem::parse_name;
/// assert_eq!(parse_name("uav:default/uav2"), Some(("default", "uav2")));
/// assert_eq!(parse_name("uav:hard/gap.toml/uav1"), Some(("hard/gap.toml", "uav1")));
/// assert_eq!(parse_name("UF1"), None);
/// assert_eq!(parse_name("uav:default:uav1"), Some(("default", "uav1")));
/// assert_eq!(parse_name("uav:default"), None);
/// ```
pub fn parse_name(name: &str) -> Option<(&str, &str)> {
    let rest = name.trim().strip_prefix(PREFIX)?;
    let (scenario, uav) = rest.rsplit_once(':').or_else(|| rest.rsplit_once('/'))?;
    (!scenario.is_empty() && !uav.is_empty()).then_some((scenario, uav))
}

/// True when `name` asks for a UAV problem (starts with [`PREFIX`]).
pub fn is_uav_name(name: &str) -> bool {
    name.trim().starts_with(PREFIX)
}

/// One UAV's problem, ready for a campaign.
#[derive(Debug, Clone)]
pub struct UavProblem {
    /// The path problem (earlier UAVs' chosen paths frozen in its separation constraint).
    pub problem: PathProblem,
    /// The scenario's `[optimizer] population`.
    pub population: usize,
    /// The scenario's budget for one UAV.
    pub termination: Termination,
    /// PVDE-MOJS's leader weights on this scenario (as `plan` uses them).
    pub leader_weights: Vec<f64>,
    /// The seeding mode of the studied UAV.
    pub seeding: SeedingMode,
}

/// Builds the problem `name` (`uav:SCENARIO/UAV`) under `options` (module docs).
pub fn build(name: &str, options: &UavOptions) -> Result<UavProblem, LabError> {
    let bad = |message: String| LabError::Problem {
        name: name.to_string(),
        message,
    };
    let (scenario_name, uav_id) = parse_name(name).ok_or_else(|| {
        bad(
            "expected uav:SCENARIO/UAV (a bundled scenario or a file, then a UAV id), e.g. \
             uav:default/uav1"
                .into(),
        )
    })?;
    let seeding = options.seeding_mode()?;
    let mut load = LoadOptions::from_env();
    if let Some(dem) = &options.dem {
        if let Some(problem) = outfile::regular_file_problem(dem) {
            return Err(LabError::InvalidSetting {
                field: "--dem".into(),
                value: dem.display().to_string(),
                expected: format!("a readable DEM file ({problem})"),
            });
        }
        load = load.with_dem(dem);
    }
    let scenario = Scenario::resolve_with(scenario_name, &load).map_err(|e| bad(e.to_string()))?;
    let index = scenario
        .uavs
        .iter()
        .position(|u| u.id == uav_id)
        .ok_or_else(|| {
            bad(scenario
                .uav(uav_id)
                .err()
                .map_or_else(String::new, |e| e.to_string()))
        })?;
    let single = registry::lookup(&scenario.optimizer.algorithm)
        .is_ok_and(|d| d.objectives == Objectives::Single);
    if single && index > 0 {
        return Err(bad(format!(
            "the scenario's algorithm `{}` is single-objective; earlier UAVs are planned with it",
            scenario.optimizer.algorithm
        )));
    }
    let earlier = frozen_earlier_paths(&scenario, scenario_name, options, index)?;
    let uav = &scenario.uavs[index];
    let mode = seeding.unwrap_or(scenario.optimizer.seeding);
    let problem = uav::scenario::report::problem_against(&scenario, uav, earlier)
        .map_err(|e| bad(e.to_string()))?
        .with_seeding(mode);
    Ok(UavProblem {
        problem,
        population: scenario.optimizer.population,
        termination: scenario.optimizer.budget.termination(),
        leader_weights: leader_weights(&scenario),
        seeding: mode,
    })
}

/// PVDE-MOJS's weighted-sum leader weights on `scenario`, as `firepath plan` sets them: the
/// scenario's weights `b` (SPSO's parity weights under that cost model).
pub fn leader_weights(scenario: &Scenario) -> Vec<f64> {
    match scenario.cost_model {
        CostModel::Firepath | CostModel::Paper => scenario.weights.b.to_vec(),
        CostModel::SpsoParity => uav::spso_parity::WEIGHTS.to_vec(),
    }
}

/// The chosen paths of the UAVs before `index`, planned once as `firepath plan SCENARIO
/// --seed 1` plans them (module docs), through the [`planner`] front door.
fn frozen_earlier_paths(
    scenario: &Scenario,
    name: &str,
    options: &UavOptions,
    index: usize,
) -> Result<Vec<TimedPath>, LabError> {
    if index == 0 {
        return Ok(Vec::new());
    }
    let mut request = planner::PlanRequest::new(name);
    request.dem = options.dem.clone();
    request.seed = Some(1);
    let mut earlier = scenario.clone();
    earlier.uavs.truncate(index);
    let settings = request.settings_on(&earlier);
    let plan = planner::ResolvedPlan::new(earlier, settings, &request)
        .and_then(|p| p.run(&mut planner::NoObserver))
        .map_err(|e| LabError::Problem {
            name: scenario.name.clone(),
            message: format!("planning the earlier UAVs: {e}"),
        })?;
    Ok(plan.uavs.into_iter().map(|u| u.path).collect())
}
