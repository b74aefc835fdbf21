//! `firepath bench`: a benchmark campaign (runs × problems × algorithms) at a
//! fixed budget, resumable and shardable — issue #4; budgets after
//! `algorithms.md` §0.1 and §6.1, indicators and the UF protocol after §6.
//!
//! ```text
//! firepath bench --problems UF1,UF2 --algorithms pvde-mojs,mojs,mopso,nsga2 \
//!     --runs 30 --budget paper --out DIR [--jobs N] [--shard i/n] [--seed S]
//! firepath bench --problems uav:default/uav1,uav:christmas-island/uav2 --algorithms A,B \
//!     --runs 10 --budget paper|scenario --out DIR [--seeding none|line|graph] [--dem PATH]
//! ```
//!
//! UAV problems (`uav:SCENARIO/UAV`, issue #13 item 6) are built once per campaign
//! (`lab::uav_problem`); their HV is normalised over every run's feasible points
//! (`lab::reference`, written to `DIR/reference/`).
//!
//! Thin over the `lab` crate: every finished run leaves
//! `DIR/data/<algorithm>/<problem>/{FUN,VAR}<run>.csv` and `RUN<run>.json`;
//! runs already finished are never recomputed, so rerunning the same
//! command resumes a killed campaign. After the runs, `DIR/summary.csv` and
//! `DIR/tables.md` are rebuilt from every finished run in `DIR` — so after
//! the shards of a job array finish, one more invocation without `--shard`
//! merges them (it finds nothing left to compute).

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use anyhow::{bail, Context};
use lab::campaign::{AlgorithmSetup, CampaignProgress, CampaignSpec};
use lab::{Budget, Campaign, RunRecord, Shard};

use crate::limits::Limits;

/// Run a benchmark campaign and write its summary and tables.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Problems, comma-separated (e.g. UF1,UF2,ZDT1; UAV path problems as
    /// `uav:SCENARIO/UAV`, SCENARIO a bundled name or a scenario file, e.g. uav:default/uav1).
    #[arg(long, value_name = "P1,P2,..", value_delimiter = ',', required = true)]
    pub problems: Vec<String>,
    /// Algorithms, comma-separated; the first is the baseline of the tests.
    #[arg(long, value_name = "A1,A2,..", value_delimiter = ',', required = true)]
    pub algorithms: Vec<String>,
    /// Independent runs per (algorithm, problem).
    #[arg(long, default_value_t = 30)]
    pub runs: usize,
    /// `paper` (exactly 5,100 evaluations: N = 100, T = 50), `cec2009`
    /// (exactly 300,000 evaluations, final set cut to 100/150 points), an
    /// evaluation count, or `scenario` (UAV problems only: each scenario's own
    /// `[optimizer]` population and budget).
    #[arg(
        long,
        value_name = "paper|cec2009|scenario|N",
        conflicts_with = "evaluations"
    )]
    pub budget: Option<String>,
    /// Evaluations per run (population 100, archive 100).
    #[arg(long, value_name = "N")]
    pub evaluations: Option<usize>,
    /// Output folder (created; an existing campaign there is resumed).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Runs computed at a time (default: the number of CPUs).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Compute only shard i of n (1-based), e.g. `--shard 3/8`.
    #[arg(long, value_name = "i/n")]
    pub shard: Option<String>,
    /// Base seed from which every run's seed is derived.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Folder of MOEA/D weight-vector files `W{M}D_{N}.dat` (e.g. the CEC 2009 competition's
    /// `../shared/data/moead-weights`), read at run time when one matches a run's M and N;
    /// otherwise the decomposition algorithms generate their weights.
    #[arg(long, value_name = "DIR")]
    pub weights_dir: Option<PathBuf>,
    /// Seeding of the UAV problems' runs (`none`, `line` or `graph`; default: each scenario's
    /// `[optimizer] seeding`). Earlier UAVs of a scenario are planned with the scenario's own.
    #[arg(long, value_name = "none|line|graph")]
    pub seeding: Option<String>,
    /// DEM file replacing every UAV scenario's terrain (as `plan --dem`).
    #[arg(long, value_name = "PATH")]
    pub dem: Option<PathBuf>,
}

fn budget(args: &Args) -> anyhow::Result<Budget> {
    match (&args.budget, args.evaluations) {
        (Some(text), None) => Budget::parse(text).with_context(|| {
            format!(
                "--budget {text}: expected paper, cec2009, scenario or a positive evaluation count"
            )
        }),
        (None, Some(0)) => bail!("--evaluations 0: expected a positive evaluation count"),
        (None, Some(n)) => Ok(Budget::Evaluations(n)),
        (None, None) => bail!("pass --budget paper|cec2009 or --evaluations N"),
        // clap's `conflicts_with` already refuses both.
        (Some(_), Some(_)) => bail!("pass only one of --budget and --evaluations"),
    }
}

fn format_duration(d: Duration) -> String {
    let s = d.as_secs();
    if s >= 3600 {
        format!("{}h{:02}m", s / 3600, (s % 3600) / 60)
    } else if s >= 60 {
        format!("{}m{:02}s", s / 60, s % 60)
    } else {
        format!("{s}s")
    }
}

/// Reports progress: an indicatif bar with ETA on a terminal, one plain
/// line per finished run otherwise (logs of batch jobs).
struct Progress {
    bar: Option<indicatif::ProgressBar>,
    start: Instant,
    last_line: Mutex<Option<Instant>>,
}

impl Progress {
    fn new(pending: usize) -> Self {
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = indicatif::ProgressBar::new(pending as u64);
            let style = indicatif::ProgressStyle::with_template(
                "{elapsed_precise} [{wide_bar}] {pos}/{len} runs, ETA {eta} {msg}",
            )
            .expect("static template is valid")
            .progress_chars("=> ");
            bar.set_style(style);
            bar
        });
        Self {
            bar,
            start: Instant::now(),
            last_line: Mutex::new(None),
        }
    }

    fn update(&self, p: &CampaignProgress<'_>) {
        let r = p.record;
        let what = match (r.igd, r.feasible_points) {
            (Some(igd), _) => format!(
                "{} {} run {}: IGD {igd:.4} ({:.1} s)",
                r.algorithm, r.problem, r.run, r.seconds
            ),
            (None, feasible) => format!(
                "{} {} run {}: {} of {} points feasible ({:.1} s)",
                r.algorithm,
                r.problem,
                r.run,
                feasible.unwrap_or(0),
                r.points,
                r.seconds
            ),
        };
        if let Some(bar) = &self.bar {
            bar.set_position(p.done as u64);
            bar.set_message(what);
            return;
        }
        let elapsed = self.start.elapsed();
        let eta = elapsed.mul_f64((p.pending - p.done) as f64 / p.done as f64);
        // one line per run, but at most one a second on fast campaigns
        let mut last = self.last_line.lock().unwrap_or_else(|e| e.into_inner());
        if p.done == p.pending || last.is_none_or(|t| t.elapsed() >= Duration::from_secs(1)) {
            eprintln!(
                "[{}/{}] {what}; elapsed {}, ETA {}",
                p.done,
                p.pending,
                format_duration(elapsed),
                format_duration(eta)
            );
            *last = Some(Instant::now());
        }
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

/// `Budget::Evaluations(n)`, refused below the population the lab gives every algorithm
/// under such a budget (the initial population alone needs that many evaluations).
pub(crate) fn evaluation_budget(n: usize) -> anyhow::Result<Budget> {
    let budget = Budget::Evaluations(n);
    if n < budget.population() {
        bail!(
            "--evaluations {n}: expected at least the population size {} (the initial \
             population alone needs that many)",
            budget.population()
        );
    }
    Ok(budget)
}

/// Runs the subcommand.
pub fn run(args: Args, limits: &Limits) -> anyhow::Result<()> {
    let budget = match budget(&args)? {
        Budget::Evaluations(n) => evaluation_budget(n)?,
        other => other,
    };
    limits.check("--runs", args.runs, "runs")?;
    if let Some(jobs) = args.jobs {
        limits.check("--jobs", jobs, "threads")?;
    }
    let shard = match &args.shard {
        Some(text) => Shard::parse(text)?,
        None => Shard::ALL,
    };
    let jobs = match args.jobs {
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let trimmed = |v: &[String]| -> Vec<String> {
        v.iter()
            .map(|s| s.trim().to_string())
            .filter(|s| !s.is_empty())
            .collect()
    };
    let spec = CampaignSpec {
        problems: trimmed(&args.problems),
        algorithms: trimmed(&args.algorithms),
        runs: args.runs,
        budget,
        base_seed: args.seed,
        uav: lab::uav_problem::UavOptions {
            dem: args.dem.clone(),
            seeding: args.seeding.clone(),
        },
    };
    run_campaign(
        spec,
        &args.out,
        jobs,
        shard,
        args.weights_dir.clone(),
        limits,
        |_, _| Ok(()),
    )?;
    Ok(())
}

/// Sets up, runs (or resumes) and reports a campaign in `out` — `bench` and `plan --compare`
/// alike: algorithms from the engine's catalogue, progress on stderr, Ctrl-C stops it at the
/// next safe point, then `summary.csv` and `tables.md` are rebuilt from every finished run
/// and `after` sees the campaign and its records (HV filled in). Returns the records.
pub(crate) fn run_campaign(
    spec: CampaignSpec,
    out: &Path,
    jobs: usize,
    shard: Shard,
    weights_dir: Option<PathBuf>,
    limits: &Limits,
    after: impl FnOnce(&Campaign<'_>, &[RunRecord]) -> anyhow::Result<()>,
) -> anyhow::Result<Vec<RunRecord>> {
    let evaluations = spec.budget.evaluations();
    let factory = move |name: &str, setup: &AlgorithmSetup| {
        lab::compare::catalogue_algorithm(name, setup, evaluations, weights_dir.as_deref())
    };
    let campaign = Campaign::with_limits(spec, out, jobs, shard, &factory, limits.campaign())?
        .with_cancel(crate::signals::cancel_token());
    let pending = campaign.pending_keys()?.len();
    let shard_total = campaign.shard_keys().len();
    eprintln!(
        "campaign {}: {} of {} runs to compute (shard {}/{}, {} already finished), {} at a time",
        out.display(),
        pending,
        campaign.keys().len(),
        shard.index,
        shard.count,
        shard_total - pending,
        jobs
    );
    let progress = Progress::new(pending);
    let outcome = campaign.run(&|p| progress.update(p));
    progress.finish();
    let outcome = outcome?;
    let records = campaign.records_with_references()?;
    lab::report::write_report(out, &campaign.spec_with_external()?, &records)?;
    let own = records
        .iter()
        .filter(|r| campaign.spec().algorithms.contains(&r.algorithm))
        .count();
    let external = if records.len() > own {
        format!(" (and {} runs of external fronts)", records.len() - own)
    } else {
        String::new()
    };
    eprintln!(
        "computed {} runs, {} were already finished; {own} of {} runs present{external}; wrote {} \
         and {}",
        outcome.computed,
        outcome.skipped,
        campaign.keys().len(),
        out.join("summary.csv").display(),
        out.join("tables.md").display()
    );
    after(&campaign, &records)?;
    Ok(records)
}
