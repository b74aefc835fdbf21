//! A plan request resolved against the scenario's defaults (ripgrep's `LowArgs → HiArgs`,
//! `crates/core/flags/hiargs.rs:114`): [`PlanRequest::resolve`] loads the scenario, fills every
//! setting the request leaves open from its `[optimizer]` section (spec `uav-model.md` §8),
//! checks the values (naming the `firepath plan` flag that sets each one) and that the
//! algorithm accepts them, so a bad value fails before anything runs.

use std::path::PathBuf;

use pareto::decision::DecisionRule;
use uav::scenario::{LoadOptions, OptimizerBudget, Scenario, ScenarioLimits};

use crate::fleet::algorithm_for;
use crate::PlanError;

/// What a front end asks for: a scenario and the settings it overrides (`None`: the
/// scenario's own).
#[derive(Debug, Clone)]
pub struct PlanRequest {
    /// A bundled scenario name or a scenario file.
    pub scenario: String,
    /// A DEM file replacing the scenario's terrain (`--dem`; else `FIREPATH_DEM` for
    /// scenarios whose terrain is a file, else the file the scenario names).
    pub dem: Option<PathBuf>,
    /// Optimizer name (`--algorithm`).
    pub algorithm: Option<String>,
    /// Run seed (`--seed`).
    pub seed: Option<u64>,
    /// Evaluation threads (`--threads`; `None`: all cores). Results do not depend on it.
    pub threads: Option<usize>,
    /// Population size (`--population`).
    pub population: Option<usize>,
    /// Main-loop iterations per UAV (`--iterations`; wins over `evaluations`).
    pub iterations: Option<usize>,
    /// Evaluations per UAV (`--evaluations`).
    pub evaluations: Option<usize>,
    /// How the path to fly is chosen from each Pareto set (`--select`).
    pub select: DecisionRule,
    /// Flight-plan files even for infeasible chosen paths (`--allow-infeasible`).
    pub allow_infeasible: bool,
    /// Limits of the scenario file and its terrain (population included).
    pub limits: ScenarioLimits,
    /// Most evaluation threads accepted.
    pub max_threads: usize,
    /// What to do with the DEM's NoData cells (`--nodata`; `None`: the scenario's rule).
    pub nodata: Option<terrain::NodataRule>,
    /// Which band of a multi-band DEM file (`--band`, 1-based; `None`: band 1).
    pub band: Option<usize>,
    /// Stops the runs at the next safe point when set (SIGINT/SIGTERM in the CLI).
    pub cancel: Option<moo::CancelToken>,
    /// Initial solutions from the map (`--seeding`; `None`: the scenario's `[optimizer]
    /// seeding`, default `graph`).
    pub seeding: Option<uav::SeedingMode>,
    /// How the mission files end (`--mission-end`; `None`: the scenario's `[mission] end`,
    /// default `rtl`).
    pub mission_end: Option<mission::MissionEnd>,
    /// Refine each chosen path (`--refine on|off`; `None`: the scenario's `[optimizer]
    /// refine`, default on).
    pub refine: Option<bool>,
}

impl PlanRequest {
    /// A request for `scenario` with every setting left to it, the weighted choice rule and
    /// the default limits.
    pub fn new(scenario: impl Into<String>) -> Self {
        Self {
            scenario: scenario.into(),
            dem: None,
            algorithm: None,
            seed: None,
            threads: None,
            population: None,
            iterations: None,
            evaluations: None,
            select: DecisionRule::Weighted,
            allow_infeasible: false,
            limits: ScenarioLimits::default(),
            max_threads: 1024,
            nodata: None,
            band: None,
            cancel: None,
            seeding: None,
            mission_end: None,
            refine: None,
        }
    }

    /// Loads the scenario (the DEM override from [`Self::dem`], else `FIREPATH_DEM`).
    pub fn load(&self) -> Result<Scenario, PlanError> {
        let mut options = LoadOptions::from_env();
        options.limits = self.limits;
        options.nodata = self.nodata;
        options.band = self.band;
        if let Some(d) = &self.dem {
            if let Some(problem) = outfile::regular_file_problem(d) {
                return Err(PlanError::DemMissing {
                    path: d.clone(),
                    problem,
                });
            }
            options = options.with_dem(d);
        }
        Ok(Scenario::resolve_with(&self.scenario, &options)?)
    }

    /// The settings this request gives on `scenario` (its defaults filled in), unchecked.
    pub fn settings_on(&self, scenario: &Scenario) -> PlanSettings {
        let o = &scenario.optimizer;
        let (iterations, evaluations) = match (self.iterations, self.evaluations, o.budget) {
            (Some(t), _, _) => (Some(t), None),
            (None, Some(e), _) => (None, Some(e)),
            (None, None, OptimizerBudget::Iterations(t)) => (Some(t), None),
            (None, None, OptimizerBudget::Evaluations(e)) => (None, Some(e)),
        };
        PlanSettings {
            scenario: self.scenario.clone(),
            dem: self.dem.clone(),
            nodata: self.nodata,
            band: self.band,
            seeding: self.seeding.map(|m| m.name().to_string()),
            mission_end: self.mission_end.map(|m| m.name().to_string()),
            refine: self.refine.map(on_off),
            algorithm: self
                .algorithm
                .clone()
                .unwrap_or_else(|| o.algorithm.clone()),
            seed: self.seed.unwrap_or(o.seed),
            threads: self.threads,
            population: self.population.unwrap_or(o.population),
            iterations,
            evaluations,
            select: self.select.name().to_string(),
            allow_infeasible: self.allow_infeasible,
        }
    }

    /// Loads the scenario and resolves and checks the settings.
    ///
    /// ```
    /// let mut request = planner::PlanRequest::new("default");
    /// request.evaluations = Some(0);
    /// let e = request.resolve().unwrap_err();
    /// assert_eq!(e.to_string(), "--evaluations 0: expected at least 1 evaluation");
    /// ```
    pub fn resolve(&self) -> Result<ResolvedPlan, PlanError> {
        let scenario = self.load()?;
        let settings = self.settings_on(&scenario);
        ResolvedPlan::new(scenario, settings, self)
    }
}

/// Validated settings of one plan (what run.json records to rerun it).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PlanSettings {
    /// Scenario name or file, as given.
    pub scenario: String,
    /// `--dem`, if given.
    pub dem: Option<PathBuf>,
    /// `--nodata`, if given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nodata: Option<terrain::NodataRule>,
    /// `--band`, if given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub band: Option<usize>,
    /// `--seeding`, if given (`none`, `line` or `graph`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seeding: Option<String>,
    /// `--mission-end`, if given (`rtl`, `land`, `loiter` or `none`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mission_end: Option<String>,
    /// `--refine`, if given (`on` or `off`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub refine: Option<String>,
    /// Optimizer name.
    pub algorithm: String,
    /// Run seed.
    pub seed: u64,
    /// `--threads` (None: all cores).
    pub threads: Option<usize>,
    /// Population size.
    pub population: usize,
    /// Iterations per UAV (exclusive with `evaluations`).
    pub iterations: Option<usize>,
    /// Evaluations per UAV.
    pub evaluations: Option<usize>,
    /// Choice rule name.
    pub select: String,
    /// `--allow-infeasible`: flight-plan files even for infeasible chosen paths.
    pub allow_infeasible: bool,
}

impl PlanSettings {
    /// The choice rule; an unknown name (settings read back from a file) is an error.
    pub fn rule(&self) -> Result<DecisionRule, PlanError> {
        self.select.parse().map_err(|_| PlanError::InvalidSetting {
            flag: "--select",
            value: self.select.clone(),
            expected: "weighted, topsis or knee".to_string(),
        })
    }

    /// The `firepath plan` command line that reruns these settings (output folder left to
    /// the default).
    pub fn command_line(&self) -> String {
        let mut s = format!("firepath plan {}", shell_word(&self.scenario));
        if let Some(d) = &self.dem {
            s += &format!(" --dem {}", shell_word(&d.display().to_string()));
        }
        if let Some(r) = self.nodata {
            s += &format!(" --nodata {r}");
        }
        if let Some(b) = self.band {
            s += &format!(" --band {b}");
        }
        if let Some(m) = &self.seeding {
            s += &format!(" --seeding {m}");
        }
        if let Some(r) = &self.refine {
            s += &format!(" --refine {r}");
        }
        s += &format!(" --algorithm {} --seed {}", self.algorithm, self.seed);
        if let Some(t) = self.threads {
            s += &format!(" --threads {t}");
        }
        s += &format!(" --population {}", self.population);
        if let Some(t) = self.iterations {
            s += &format!(" --iterations {t}");
        }
        if let Some(e) = self.evaluations {
            s += &format!(" --evaluations {e}");
        }
        s += &format!(" --select {}", self.select);
        if self.allow_infeasible {
            s += " --allow-infeasible";
        }
        if let Some(m) = &self.mission_end {
            s += &format!(" --mission-end {m}");
        }
        s
    }
}

/// `--refine`'s value for a switch.
fn on_off(on: bool) -> String {
    if on { "on" } else { "off" }.to_string()
}

fn shell_word(s: &str) -> String {
    if !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_./:=+".contains(c))
    {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', "'\\''"))
    }
}

/// A loaded scenario whose `[optimizer]` section holds the checked settings.
#[derive(Debug, Clone)]
pub struct ResolvedPlan {
    /// The scenario, its optimizer section overridden by the settings.
    pub scenario: Scenario,
    /// The settings.
    pub settings: PlanSettings,
    /// Stops the runs at the next safe point when set.
    pub cancel: Option<moo::CancelToken>,
}

impl ResolvedPlan {
    /// Applies `settings` to `scenario`'s optimizer section and checks them: zero and
    /// oversized values (naming the flag; the scenario file's own values were checked, naming
    /// its fields, when it was loaded), an evaluation budget below the population, and that
    /// the algorithm accepts the population size.
    pub fn new(
        mut scenario: Scenario,
        settings: PlanSettings,
        request: &PlanRequest,
    ) -> Result<Self, PlanError> {
        let s = &settings;
        let invalid = |flag, value: usize, expected: &str| PlanError::InvalidSetting {
            flag,
            value: value.to_string(),
            expected: expected.to_string(),
        };
        match (s.iterations, s.evaluations) {
            (Some(0), _) => return Err(invalid("--iterations", 0, "at least 1 iteration")),
            (_, Some(0)) => return Err(invalid("--evaluations", 0, "at least 1 evaluation")),
            _ => {}
        }
        if s.population == 0 {
            return Err(invalid("--population", 0, "at least 1 individual"));
        }
        let limit = |flag, value: usize, limit_name, limit: usize| {
            if value > limit {
                Err(PlanError::LimitExceeded {
                    flag,
                    value,
                    limit_name,
                    limit,
                })
            } else {
                Ok(())
            }
        };
        limit(
            "--population",
            s.population,
            "population",
            request.limits.max_population,
        )?;
        if let Some(t) = s.threads {
            limit("--threads", t, "threads", request.max_threads)?;
        }
        if let Some(end) = request.mission_end {
            scenario.file.mission.end = Some(end.name().to_string());
        }
        // The mission files' options are checked now, not after the optimization.
        crate::artefacts::mission::mission_options(&scenario)?;
        let o = &mut scenario.optimizer;
        if let Some(r) = request.refine {
            o.refine = r;
        }
        if let Some(m) = request.seeding {
            o.seeding = m;
        }
        o.algorithm = s.algorithm.clone();
        o.population = s.population;
        o.seed = s.seed;
        o.budget = match (s.iterations, s.evaluations) {
            (_, Some(e)) => OptimizerBudget::Evaluations(e),
            (Some(t), None) => OptimizerBudget::Iterations(t),
            (None, None) => o.budget,
        };
        if let Some(0) = s.threads {
            return Err(invalid("--threads", 0, "at least 1 evaluation thread"));
        }
        if let OptimizerBudget::Evaluations(e) = scenario.optimizer.budget {
            if e < s.population {
                return Err(invalid(
                    "--evaluations",
                    e,
                    &format!(
                        "at least the population size {} (the initial population alone needs \
                         that many)",
                        s.population
                    ),
                ));
            }
        }
        algorithm_for(&scenario).map_err(|source| PlanError::Algorithm {
            population: s.population,
            algorithm: s.algorithm.clone(),
            source: Box::new(source),
        })?;
        Ok(Self {
            scenario,
            settings,
            cancel: request.cancel.clone(),
        })
    }
}
