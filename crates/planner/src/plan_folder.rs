//! Reading a plan folder back (spec `uav-model.md` §6): the chosen paths of the UAVs planned
//! before a given one, from the `<uav>/chosen.json` files `firepath plan` (or
//! [`crate::PlanOutcome::artefacts`]) wrote, so a later UAV can be evaluated with its
//! `separation` constraint. Each chosen path is rebuilt from its `decision_vector` on the
//! scenario's own problem ([`uav::PathProblem::timed_path`]: departure at t = 0, at airspeed),
//! exactly the path the plan kept the later UAVs away from.

use std::path::{Path, PathBuf};

use serde::Deserialize;
use uav::scenario::report::problem_for;
use uav::scenario::Scenario;
use uav::TimedPath;

use crate::PlanError;

/// The fields of chosen.json this reads.
#[derive(Debug, Deserialize)]
struct ChosenFile {
    uav: String,
    cost_model: String,
    decision_vector: Vec<f64>,
}

/// The fields of run.json this checks.
#[derive(Debug, Deserialize)]
struct RunFile {
    scenario: RunScenario,
}

#[derive(Debug, Deserialize)]
struct RunScenario {
    name: String,
}

fn bad(path: PathBuf, problem: impl Into<String>) -> PlanError {
    PlanError::PlanFolder {
        path,
        problem: problem.into(),
    }
}

fn read_json<T: serde::de::DeserializeOwned>(path: PathBuf) -> Result<T, PlanError> {
    let text = std::fs::read_to_string(&path).map_err(|e| {
        bad(
            path.clone(),
            format!("cannot be read ({e}); expected a folder written by `firepath plan`"),
        )
    })?;
    serde_json::from_str(&text).map_err(|e| bad(path, format!("is not a plan manifest ({e})")))
}

/// The chosen paths of the UAVs before `uav_id` (priority order), read from the plan folder
/// `dir` of this scenario. Empty for the first UAV. Errors name the file and what was expected:
/// a folder of another scenario, a missing UAV, another cost model or a decision vector of the
/// wrong length.
pub fn earlier_paths(
    scenario: &Scenario,
    uav_id: &str,
    dir: &Path,
) -> Result<Vec<TimedPath>, PlanError> {
    scenario.uav(uav_id)?;
    let index = scenario
        .uavs
        .iter()
        .position(|u| u.id == uav_id)
        .unwrap_or(0);
    if index == 0 {
        return Ok(Vec::new());
    }
    let run_json = dir.join("run.json");
    let run: RunFile = read_json(run_json.clone())?;
    if run.scenario.name != scenario.name {
        return Err(bad(
            run_json,
            format!(
                "plans scenario \"{}\"; expected a plan of \"{}\"",
                run.scenario.name, scenario.name
            ),
        ));
    }
    let mut paths = Vec::with_capacity(index);
    for spec in &scenario.uavs[..index] {
        let path = dir.join(&spec.id).join("chosen.json");
        let chosen: ChosenFile = read_json(path.clone())?;
        if chosen.uav != spec.id {
            return Err(bad(
                path,
                format!(
                    "is the choice of UAV `{}`; expected `{}`",
                    chosen.uav, spec.id
                ),
            ));
        }
        if chosen.cost_model != scenario.cost_model.as_str() {
            return Err(bad(
                path,
                format!(
                    "was planned with the {} cost model; expected {}",
                    chosen.cost_model,
                    scenario.cost_model.as_str()
                ),
            ));
        }
        let problem = problem_for(scenario, spec)?;
        let n = 3 * spec.n_nodes;
        if chosen.decision_vector.len() != n {
            return Err(bad(
                path,
                format!(
                    "decision_vector has {} values; expected {n} (3 per free node of `{}`)",
                    chosen.decision_vector.len(),
                    spec.id
                ),
            ));
        }
        if let Some(v) = chosen.decision_vector.iter().find(|v| !v.is_finite()) {
            return Err(bad(
                path,
                format!("decision_vector holds {v}; expected finite values"),
            ));
        }
        paths.push(problem.timed_path(&spec.id, &chosen.decision_vector));
    }
    Ok(paths)
}
