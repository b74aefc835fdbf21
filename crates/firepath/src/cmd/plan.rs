//! `firepath plan`: plan a fleet's flight paths and write everything a pilot or a reviewer needs
//! (issue #7; spec `uav-model.md` §6–§8, `architecture.md` data flow).
//!
//! ```text
//! firepath plan [SCENARIO] [--algorithm NAME (any catalogue name; --help lists them)] [--seed N]
//!               [--threads N] [--population N] [--iterations N | --evaluations N]
//!               [--select weighted|topsis|knee] [--dem PATH] [--nodata fill|no-fly|error] [--band N] [--out DIR] [--figures svg|png|none]
//! firepath plan --compare pvde-mojs,mojs,mopso --runs 10 [SCENARIO] ...
//! ```
//!
//! SCENARIO is a bundled name or a scenario file (default: the bundled `default`, synthetic
//! terrain, no file needed). Command-line settings override the scenario's `[optimizer]`.
//! The fleet is planned in priority order ([`uav::fleet::plan_fleet`]); the single-objective
//! `js` optimizes the scenario's scalar cost ([`uav::ScalarPathProblem`], spec §7 / §5).
//!
//! Everything is computed in memory first; the output folder (default
//! `firepath-out/<scenario>-<UTC timestamp>`) is claimed up front (`outfile::OutputClaim`) so
//! an unwritable or busy place fails before the optimization; the files are staged in a hidden
//! sibling and moved into place at the end, so an error never leaves a half-written result.
//!
//! - [`progress`]: progress bars / log lines and the convergence recorder (observers);
//! - [`output`]: the files of one plan (run.json, per-UAV CSV/JSON, mission files, figures);
//! - [`compare`]: `--compare`, the HV / spacing table of several algorithms over several runs.

mod compare;
mod output;
mod progress;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::{bail, Context as _};
use pareto::decision::DecisionRule;
use uav::fleet::{algorithm_for, choose_by_rule, plan_fleet, FleetOptions, FleetPlan};
use uav::scenario::{LoadOptions, OptimizerBudget, Scenario};
use uav::{PathEvaluation, PathProblem};

use crate::limits::Limits;

/// Parses `--algorithm` / `--compare` names against the engine's algorithm catalogue
/// (case-insensitive) and returns the canonical name; an unknown name gets the catalogue's
/// names and a "did you mean".
fn parse_algorithm(text: &str) -> Result<String, String> {
    moo::algorithms::registry::lookup(text)
        .map(|d| d.name.to_string())
        .map_err(|e| e.to_string())
}

/// `--algorithm`'s long help: the whole catalogue.
fn algorithm_help() -> String {
    format!(
        "Optimizer (default: the scenario's). One of the catalogue (name, objectives, summary, \
         [parameters = defaults]):\n\n{}",
        moo::algorithms::registry::help_table()
    )
}

/// How the path to fly is chosen from each Pareto set (spec §7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Select {
    /// Weighted sum of the range-normalised objectives with the scenario's weights b.
    Weighted,
    /// TOPSIS with the same weights.
    Topsis,
    /// Knee point.
    Knee,
}

impl Select {
    fn rule(self) -> DecisionRule {
        match self {
            Select::Weighted => DecisionRule::Weighted,
            Select::Topsis => DecisionRule::Topsis,
            Select::Knee => DecisionRule::Knee,
        }
    }
}

/// Which static figures to write.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Figures {
    /// SVG figures (and report.html).
    Svg,
    /// PNG figures (and report.html).
    Png,
    /// No figures and no report.
    None,
}

/// Plan the flight paths of a scenario's fleet.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Scenario: a bundled name (default, paper-run-1, paper-run-2, paper-run-3,
    /// christmas-island, spso) or a scenario file. Default: the bundled "default".
    #[arg(value_name = "SCENARIO")]
    pub scenario: Option<String>,
    /// Optimizer (default: the scenario's); `--help` lists the catalogue.
    #[arg(long, value_parser = parse_algorithm, long_help = algorithm_help())]
    pub algorithm: Option<String>,
    /// Run seed (default: the scenario's). UAV k runs with a seed derived from it.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Evaluation threads (default: all cores). Results do not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Population size N (default: the scenario's).
    #[arg(long)]
    pub population: Option<usize>,
    /// Main-loop iterations T per UAV (default: the scenario's budget).
    #[arg(long, conflicts_with = "evaluations")]
    pub iterations: Option<usize>,
    /// Evaluations E per UAV, initial population included.
    #[arg(long)]
    pub evaluations: Option<usize>,
    /// How the path to fly is chosen from each Pareto set.
    #[arg(long, value_enum, default_value = "weighted")]
    pub select: Select,
    /// DEM file replacing the scenario's terrain (default: FIREPATH_DEM for scenarios whose
    /// terrain is a file, else the file the scenario names).
    #[arg(long, value_name = "PATH")]
    pub dem: Option<PathBuf>,
    /// What to do with the DEM's NoData cells: `fill` (interior voids at most 16 cells
    /// across interpolated, the rest no-fly), `no-fly` or `error` (default: the scenario's
    /// `[terrain] nodata`, else `fill`).
    #[arg(long, value_name = "RULE", value_parser = parse_nodata)]
    pub nodata: Option<terrain::NodataRule>,
    /// Which band of a multi-band DEM file (1-based; default 1).
    #[arg(long, value_name = "N")]
    pub band: Option<usize>,
    /// Output folder (default: firepath-out/<scenario>-<UTC timestamp>). Must not exist or be
    /// empty.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Also write flight-plan files (QGC .plan, .waypoints) for a UAV whose chosen path is
    /// infeasible (crosses a threat, too close to the ground or another UAV, too sharp a turn).
    /// Without it those files are withheld: a ground-control station would fly them as given.
    #[arg(long)]
    pub allow_infeasible: bool,
    /// Static figures' format (`none` also skips report.html).
    #[arg(long, value_enum, default_value = "svg")]
    pub figures: Figures,
    /// Comparison mode: these algorithms (comma-separated), each run --runs times.
    #[arg(long, value_parser = parse_algorithm, value_delimiter = ',', value_name = "ALGORITHMS")]
    pub compare: Option<Vec<String>>,
    /// Runs per algorithm in comparison mode (seeds seed, seed+1, …).
    #[arg(long, requires = "compare", default_value_t = 10)]
    pub runs: usize,
}

/// Validated settings of one plan (what run.json records to rerun it).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Settings {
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

impl Settings {
    /// The command line that reruns these settings (output folder left to the default).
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
        s
    }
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

/// One UAV's results beyond [`uav::fleet::UavPlan`]: its problem (with the earlier UAVs'
/// chosen paths) and the detailed evaluation of every Pareto-set member.
#[derive(Debug)]
pub struct UavResult {
    /// The UAV's multi-objective problem.
    pub problem: PathProblem,
    /// Detailed evaluation of each member of the final Pareto set, in archive order.
    pub members: Vec<PathEvaluation>,
}

/// A planned fleet with everything the outputs need.
#[derive(Debug)]
pub struct PlannedFleet {
    /// The fleet plan (runs, choices, pair separations).
    pub plan: FleetPlan,
    /// Per UAV, in priority order.
    pub uavs: Vec<UavResult>,
    /// Per UAV, the recorded archive snapshots.
    pub snapshots: Vec<Vec<progress::Snapshot>>,
    /// Wall time of `plan_fleet` (problem building included).
    pub plan_time: Duration,
}

/// Loads the scenario of `args` (DEM override from `--dem`, else `FIREPATH_DEM`).
fn load_scenario(
    name: &str,
    dem: Option<&Path>,
    (nodata, band): (Option<terrain::NodataRule>, Option<usize>),
    limits: &Limits,
) -> anyhow::Result<Scenario> {
    let mut options = LoadOptions::from_env();
    options.limits = limits.scenario;
    options.nodata = nodata;
    options.band = band;
    if let Some(d) = dem {
        if let Some(problem) = outfile::regular_file_problem(d) {
            bail!(
                "--dem {} {problem}; expected a GeoTIFF, Esri ASCII grid or SRTM .hgt DEM file",
                d.display()
            );
        }
        options = options.with_dem(d);
    }
    let scenario = Scenario::resolve_with(name, &options)?;
    super::print_warnings(&scenario);
    Ok(scenario)
}

/// Applies the settings to the scenario's optimizer section and checks the algorithm accepts
/// them (population size), so a bad value fails before anything runs.
fn apply_settings(scenario: &mut Scenario, s: &Settings, limits: &Limits) -> anyhow::Result<()> {
    // Zero and oversized values of the flags are refused here, naming the flag; the scenario
    // file's own values were checked (naming its fields) when it was loaded.
    match (s.iterations, s.evaluations) {
        (Some(0), _) => bail!("--iterations 0: expected at least 1 iteration"),
        (_, Some(0)) => bail!("--evaluations 0: expected at least 1 evaluation"),
        _ => {}
    }
    if s.population == 0 {
        bail!("--population 0: expected at least 1 individual");
    }
    limits.check("--population", s.population, "population")?;
    if let Some(t) = s.threads {
        limits.check("--threads", t, "threads")?;
    }
    let o = &mut scenario.optimizer;
    o.algorithm = s.algorithm.clone();
    o.population = s.population;
    o.seed = s.seed;
    o.budget = match (s.iterations, s.evaluations) {
        (_, Some(e)) => OptimizerBudget::Evaluations(e),
        (Some(t), None) => OptimizerBudget::Iterations(t),
        (None, None) => o.budget,
    };
    if let Some(0) = s.threads {
        bail!("--threads 0: expected at least 1 evaluation thread");
    }
    if let OptimizerBudget::Evaluations(e) = scenario.optimizer.budget {
        if e < s.population {
            bail!(
                "--evaluations {e}: expected at least the population size {} (the initial \
                 population alone needs that many)",
                s.population
            );
        }
    }
    algorithm_for(scenario).map_err(|e| {
        anyhow::anyhow!(
            "--population {} is not accepted by {}: {e}",
            s.population,
            s.algorithm
        )
    })?;
    Ok(())
}

/// Resolves the command line into settings, given the loaded scenario's defaults.
fn settings_of(args: &Args, scenario_name: &str, scenario: &Scenario) -> Settings {
    let o = &scenario.optimizer;
    let (iterations, evaluations) = match (args.iterations, args.evaluations, o.budget) {
        (Some(t), _, _) => (Some(t), None),
        (None, Some(e), _) => (None, Some(e)),
        (None, None, OptimizerBudget::Iterations(t)) => (Some(t), None),
        (None, None, OptimizerBudget::Evaluations(e)) => (None, Some(e)),
    };
    Settings {
        scenario: scenario_name.to_string(),
        dem: args.dem.clone(),
        nodata: args.nodata,
        band: args.band,
        algorithm: args
            .algorithm
            .clone()
            .unwrap_or_else(|| o.algorithm.clone()),
        seed: args.seed.unwrap_or(o.seed),
        threads: args.threads,
        population: args.population.unwrap_or(o.population),
        iterations,
        evaluations,
        select: args.select.rule().name().to_string(),
        allow_infeasible: args.allow_infeasible,
    }
}

/// Plans the fleet of `scenario` (whose optimizer section holds the settings) and evaluates
/// every Pareto-set member in detail.
fn plan_scenario(
    scenario: &Scenario,
    threads: Option<usize>,
    rule: DecisionRule,
    progress: &mut progress::FleetProgress,
) -> anyhow::Result<PlannedFleet> {
    let options = FleetOptions {
        threads,
        cancel: Some(crate::signals::cancel_token()),
        ..FleetOptions::from_scenario(scenario)
    };
    let mut recorder = progress::Recorder::default();
    let started = Instant::now();
    let plan = plan_fleet(
        scenario,
        |_, _| algorithm_for(scenario),
        choose_by_rule(rule),
        &options,
        &mut [progress, &mut recorder],
    )?;
    let plan_time = started.elapsed();
    let mut uavs = Vec::with_capacity(plan.uavs.len());
    for (k, (spec, planned)) in scenario.uavs.iter().zip(&plan.uavs).enumerate() {
        let earlier = plan.uavs[..k].iter().map(|p| p.path.clone()).collect();
        let problem = PathProblem::new(scenario.path_config(spec, earlier), scenario.dem.clone())
            .with_context(|| format!("UAV `{}`", spec.id))?;
        let members = planned
            .run
            .pareto_set
            .iter()
            .map(|s| problem.evaluate_detailed(&s.x))
            .collect();
        uavs.push(UavResult { problem, members });
    }
    Ok(PlannedFleet {
        plan,
        uavs,
        snapshots: recorder.runs,
        plan_time,
    })
}

/// Runs the subcommand.
pub fn run(args: Args, limits: &Limits) -> anyhow::Result<()> {
    let scenario_name = args
        .scenario
        .clone()
        .unwrap_or_else(|| "default".to_string());
    if let Some(algorithms) = &args.compare {
        return compare::run(&args, &scenario_name, algorithms, limits);
    }
    let t0 = Instant::now();
    let mut scenario = load_scenario(
        &scenario_name,
        args.dem.as_deref(),
        (args.nodata, args.band),
        limits,
    )?;
    let settings = settings_of(&args, &scenario_name, &scenario);
    apply_settings(&mut scenario, &settings, limits)?;
    let load_time = t0.elapsed();
    // Claimed before the work; dropped on any error, which removes whatever it staged.
    let out = output::OutputDir::create(args.out.clone(), &scenario.name)?;
    let ids = scenario.uavs.iter().map(|u| u.id.clone()).collect();
    let mut bar = progress::FleetProgress::new(ids, "");
    let fleet = plan_scenario(&scenario, settings.threads, args.select.rule(), &mut bar)?;
    let t1 = Instant::now();
    let files = output::plan_files(&scenario, &settings, &fleet, args.figures, load_time)?;
    let build_time = t1.elapsed();
    let path = out.write_all(&files)?;
    output::print_summary(&scenario, &settings, &fleet, &path, build_time);
    Ok(())
}

/// The shared objective names of a problem, as the figures label them.
fn objective_labels(problem: &PathProblem) -> Vec<String> {
    problem
        .objective_names()
        .iter()
        .map(|n| n.to_string())
        .collect()
}

/// `--nodata RULE` (clap value parser): the terrain crate's rule names.
pub(crate) fn parse_nodata(s: &str) -> Result<terrain::NodataRule, String> {
    s.parse().map_err(|e: terrain::DemError| e.to_string())
}
