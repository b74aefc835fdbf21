//! `firepath plan`: plan a fleet's flight paths and write everything a pilot or a reviewer needs
//! (issue #7; spec `uav-model.md` §6–§8, `architecture.md` data flow).
//!
//! ```text
//! firepath plan [SCENARIO] [--algorithm pvde-mojs|mojs|mojs-tuned|mopso|nsga2|js] [--seed N]
//!               [--threads N] [--population N] [--iterations N | --evaluations N]
//!               [--select weighted|topsis|knee] [--seeding graph|line|none] [--refine on|off]
//!               [--dem PATH] [--out DIR] [--figures svg|png|none]
//! firepath plan --compare pvde-mojs,mojs,mopso --runs 10 [SCENARIO] ...
//! ```
//!
//! SCENARIO is a bundled name or a scenario file (default: the bundled `default`, synthetic
//! terrain, no file needed). Command-line settings override the scenario's `[optimizer]`.
//! The work is the `planner` library's: the flags become a [`planner::PlanRequest`], which
//! resolves against the scenario, runs (the fleet in priority order; the single-objective `js`
//! optimizes the scenario's scalar cost, spec §7 / §5) and produces every file in memory
//! ([`planner::PlanOutcome::artefacts`]). This command parses flags, shows progress and prints
//! the summary.
//!
//! The output folder (default `firepath-out/<scenario>-<UTC timestamp>`) is claimed up front
//! (`outfile::OutputClaim`) so an unwritable or busy place fails before the optimization; the
//! files are staged in a hidden sibling and moved into place at the end, so an error never leaves
//! a half-written result.
//!
//! - [`progress`]: progress bars / log lines (a [`planner::PlanObserver`]);
//! - [`output`]: the output folder;
//! - [`compare`]: `--compare`, a lab campaign of several algorithms over every UAV (HV, spacing,
//!   Wilcoxon tables; resumable).

mod compare;
mod output;
mod progress;

use std::path::PathBuf;
use std::time::Instant;

use pareto::decision::DecisionRule;
use planner::{PlanRequest, ResolvedPlan};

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
    /// The choice rule.
    pub fn rule(self) -> DecisionRule {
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

impl Figures {
    fn planner(self) -> planner::Figures {
        match self {
            Figures::Svg => planner::Figures::Svg,
            Figures::Png => planner::Figures::Png,
            Figures::None => planner::Figures::None,
        }
    }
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
    /// Initial solutions from the map: `graph` (Theta* paths around the threats and the
    /// straight line), `line` (the straight line) or `none` (unseeded: the paper-faithful run).
    /// Default: the scenario's `[optimizer] seeding`, else `graph`.
    #[arg(long, value_name = "MODE", value_parser = parse_seeding)]
    pub seeding: Option<uav::SeedingMode>,
    /// Refine each chosen path on (violation, scalar cost) by node-by-node moves, then a
    /// compass search in the decision space, inside the bounds, with at most 5 % (the scenario's `[optimizer] refine_share`) of the
    /// run's evaluations on top of them: `on` or `off` (default: the scenario's `[optimizer]
    /// refine`, else `on`). Before/after are in run.json, chosen.json and the summary.
    #[arg(long, value_name = "on|off", value_parser = parse_on_off)]
    pub refine: Option<bool>,
    /// Output folder (default: firepath-out/<scenario>-<UTC timestamp>). Must not exist or be
    /// empty.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Also write flight-plan files (QGC .plan, .waypoints) for a UAV whose chosen path is
    /// infeasible (crosses a threat, too close to the ground or another UAV, too sharp a turn).
    /// Without it those files are withheld: a ground-control station would fly them as given.
    #[arg(long)]
    pub allow_infeasible: bool,
    /// How the mission files (.plan, .waypoints, .kmz) end after the goal: `rtl` (return to
    /// launch), `land` (at the goal), `loiter` (over the goal) or `none` (default: the
    /// scenario's `[mission] end`, else `rtl`).
    #[arg(long, value_name = "END", value_parser = parse_mission_end)]
    pub mission_end: Option<mission::MissionEnd>,
    /// Static figures' format (`none` also skips report.html).
    #[arg(long, value_enum, default_value = "svg")]
    pub figures: Figures,
    /// Comparison mode: these algorithms (comma-separated; the first is the baseline of the
    /// Wilcoxon marks), each run --runs times on every UAV, as a resumable lab campaign in
    /// --out (rerun the same command to resume). UAV k > 1 flies against the earlier UAVs of
    /// one plan with seed 1, frozen for every run. Budget: the scenario's, or --evaluations N
    /// (population 100); --threads runs that many runs at a time; --seed is the campaign's
    /// base seed (default 1). Flags that shape one plan (--algorithm, --population,
    /// --iterations, --select, --refine, --mission-end, --allow-infeasible, --nodata, --band)
    /// are refused with it.
    #[arg(
        long,
        value_parser = parse_algorithm,
        value_delimiter = ',',
        value_name = "ALGORITHMS",
        conflicts_with_all = [
            "algorithm", "population", "iterations", "select", "refine", "mission_end",
            "allow_infeasible", "nodata", "band"
        ]
    )]
    pub compare: Option<Vec<String>>,
    /// Runs per algorithm and UAV in comparison mode.
    #[arg(long, requires = "compare", default_value_t = 10)]
    pub runs: usize,
    /// Comparison mode: compute only shard i of n (1-based, e.g. `--shard 2/4`) of the
    /// campaign's runs, as `bench --shard`; once every shard has run, one more call without it
    /// merges them (it finds nothing left to compute) and prints the tables.
    #[arg(long, requires = "compare", value_name = "i/n")]
    pub shard: Option<String>,
}

/// The request the flags make (`--compare` sets the algorithm per comparison arm).
fn request_of(args: &Args, scenario_name: &str, limits: &Limits) -> PlanRequest {
    PlanRequest {
        scenario: scenario_name.to_string(),
        dem: args.dem.clone(),
        nodata: args.nodata,
        band: args.band,
        cancel: Some(crate::signals::cancel_token()),
        seeding: args.seeding,
        mission_end: args.mission_end,
        refine: args.refine,
        algorithm: args.algorithm.clone(),
        seed: args.seed,
        threads: args.threads,
        population: args.population,
        iterations: args.iterations,
        evaluations: args.evaluations,
        select: args.select.rule(),
        allow_infeasible: args.allow_infeasible,
        limits: limits.scenario,
        max_threads: limits.max_threads,
    }
}

/// Runs the subcommand.
pub fn run(args: Args, limits: &Limits) -> anyhow::Result<()> {
    let scenario_name = args
        .scenario
        .clone()
        .unwrap_or_else(|| "default".to_string());
    let request = request_of(&args, &scenario_name, limits);
    if let Some(algorithms) = &args.compare {
        return compare::run(&args, &request, algorithms, limits);
    }
    let t0 = Instant::now();
    let resolved: ResolvedPlan = request.resolve()?;
    super::print_warnings(&resolved.scenario);
    let load_time = t0.elapsed();
    // Claimed before the work; dropped on any error, which removes whatever it staged.
    let out = output::OutputDir::create(args.out.clone(), &resolved.scenario.name)?;
    let mut bars = progress::FleetProgress::new(
        resolved
            .scenario
            .uavs
            .iter()
            .map(|u| u.id.clone())
            .collect(),
    );
    let mut outcome = resolved.run(&mut bars)?;
    outcome.timings.load_scenario = load_time;
    let t1 = Instant::now();
    let files = outcome.artefacts(args.figures.planner())?;
    let build_time = t1.elapsed();
    let path = out.write_all(&files)?;
    print!(
        "{}",
        outcome.end_of_run(&files, build_time, &path, terminal_width())
    );
    Ok(())
}

/// The width the end-of-run text is fitted to: stdout's terminal width (at most 120
/// columns), `None` when stdout is not a terminal (lines then stay whole, for `grep`).
fn terminal_width() -> Option<usize> {
    let term = console::Term::stdout();
    if !term.is_term() {
        return None;
    }
    let cols = term.size_checked().map_or(80, |(_, c)| usize::from(c));
    Some(cols.clamp(40, 120))
}

/// `--nodata RULE` (clap value parser): the terrain crate's rule names.
pub(crate) fn parse_nodata(s: &str) -> Result<terrain::NodataRule, String> {
    s.parse().map_err(|e: terrain::DemError| e.to_string())
}

/// `--mission-end END` (clap value parser; case-insensitive).
fn parse_mission_end(s: &str) -> Result<mission::MissionEnd, String> {
    s.to_ascii_lowercase()
        .parse()
        .map_err(|_| format!("\"{s}\"; expected one of rtl, land, loiter, none"))
}

/// `--refine on|off` (clap value parser).
fn parse_on_off(s: &str) -> Result<bool, String> {
    match s {
        "on" => Ok(true),
        "off" => Ok(false),
        _ => Err(format!("\"{s}\"; expected \"on\" or \"off\"")),
    }
}

/// `--seeding MODE` (clap value parser).
fn parse_seeding(s: &str) -> Result<uav::SeedingMode, String> {
    uav::SeedingMode::parse(s).ok_or_else(|| {
        format!(
            "\"{s}\"; expected one of {}",
            uav::SeedingMode::NAMES
                .map(|n| format!("\"{n}\""))
                .join(", ")
        )
    })
}
