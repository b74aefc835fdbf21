//! `firepath plan --compare A,B,C --runs R [SCENARIO]`: the paper's UAV comparison (Fig. 15 and
//! its HV / spacing claims, issue #7 item 3) as a **lab campaign** (issue #12 item 3;
//! `lab::compare`): every UAV of the scenario is the campaign problem `uav:SCENARIO/UAV`, so a
//! comparison resumes when rerun with the same `--out`, and gets the campaign's union-normalised
//! hypervolume, spacing and Wilcoxon tables (`tables.md`, `summary.csv`, `reference/`), and
//! `--shard i/n` splits its runs over several processes or machines as `bench --shard` does.
//!
//! Protocol (issue #13 item 6): UAV k > 1 is planned against the earlier UAVs' chosen paths of
//! **one** reference plan (`firepath plan SCENARIO --seed 1`), frozen for every algorithm and
//! run, so all algorithms solve the same problem. Run seeds derive from `--seed` (default 1)
//! as in `bench` (`lab::campaign::run_seed`). Budget: the scenario's `[optimizer]` population
//! and budget, or `--evaluations N` (population 100). For each UAV the feasible final points of
//! every run of every algorithm form one union whose component-wise minimum and maximum
//! normalise every front (`pareto::indicators::Normalization`, the workspace's one rule); HV
//! with reference point 1.1, Schott's spacing of the normalised front.
//!
//! Besides the campaign's files: `figures/comparison-<uav>.{svg,png}`, the first run's feasible
//! fronts of every algorithm overlaid.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context as _};

use lab::compare::Comparison;
use lab::uav_problem::UavOptions;
use lab::{Budget, Campaign, RunRecord, Shard};
use planner::PlanRequest;

use super::Args;
use crate::limits::Limits;

/// Runs the comparison.
pub fn run(
    args: &Args,
    request: &PlanRequest,
    algorithms: &[String],
    limits: &Limits,
) -> anyhow::Result<()> {
    limits.check("--runs", args.runs, "runs")?;
    let mut algs: Vec<String> = Vec::new();
    for a in algorithms {
        if !algs.contains(a) {
            algs.push(a.clone());
        }
    }
    let budget = match args.evaluations {
        None => Budget::Scenario,
        Some(n) => super::super::bench::evaluation_budget(n)?,
    };
    if let Some(threads) = args.threads {
        limits.check("--threads", threads, "threads")?;
    }
    let jobs = match args.threads {
        Some(0) => bail!("--threads 0: expected at least 1"),
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let base = request.load()?;
    super::super::print_warnings(&base);
    let comparison = Comparison {
        scenario: request.scenario.clone(),
        algorithms: algs,
        runs: args.runs,
        budget,
        base_seed: args.seed.unwrap_or(1),
        uav: UavOptions {
            dem: args.dem.clone(),
            seeding: args.seeding.map(|s| s.name().to_string()),
        },
    };
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| super::output::default_dir(&format!("{}-compare", base.name)));
    let spec = comparison.spec()?;
    let shard = match &args.shard {
        Some(text) => Shard::parse(text)?,
        None => Shard::ALL,
    };
    let format = match args.figures {
        super::Figures::Svg => Some(viz::Format::Svg),
        super::Figures::Png => Some(viz::Format::Png),
        super::Figures::None => None,
    };
    super::super::bench::run_campaign(
        spec,
        &out,
        jobs,
        shard,
        None,
        limits,
        |campaign, records| match format {
            Some(format) => write_figures(campaign, records, &base.name, &out, format),
            None => Ok(()),
        },
    )?;
    let tables = out.join("tables.md");
    let text = std::fs::read_to_string(&tables)
        .with_context(|| format!("{}: cannot read", tables.display()))?;
    print!("{text}");
    println!("wrote {}", out.display());
    Ok(())
}

/// `figures/comparison-<uav>.<ext>`: per UAV problem, the feasible front of every algorithm's
/// first run (run 0), written atomically.
fn write_figures(
    campaign: &Campaign<'_>,
    records: &[RunRecord],
    scenario_name: &str,
    out: &Path,
    format: viz::Format,
) -> anyhow::Result<()> {
    for problem in &campaign.spec().problems {
        let Some(lab::campaign::CampaignProblem::Uav(u)) = campaign.problem(problem) else {
            continue;
        };
        let objective_names: Vec<String> = u
            .problem
            .objective_names()
            .iter()
            .map(|n| n.to_string())
            .collect();
        if objective_names.len() < 2 {
            continue;
        }
        let mut fronts = Vec::new();
        for algorithm in &campaign.spec().algorithms {
            if let Some(r) = records
                .iter()
                .find(|r| r.problem == *problem && r.algorithm == *algorithm && r.run == 0)
            {
                fronts.push((algorithm.clone(), campaign.feasible_front(r)?));
            }
        }
        let uav = lab::uav_problem::parse_name(problem).map_or(problem.as_str(), |(_, id)| id);
        let cmp = viz::FrontComparison {
            title: format!("{scenario_name} {uav}: first run's feasible fronts"),
            objective_names,
            algorithms: fronts,
        };
        let bytes = viz::render(&viz::figure_front_comparison(&cmp), format, viz::PAPER_SIZE)?;
        let path: PathBuf = out
            .join("figures")
            .join(format!("comparison-{uav}.{}", format.extension()));
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)
                .with_context(|| format!("{}: cannot create", dir.display()))?;
        }
        outfile::write_atomic(&path, bytes)
            .with_context(|| format!("{}: cannot write", path.display()))?;
    }
    Ok(())
}
