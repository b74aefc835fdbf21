//! Running a campaign: the runs, their seeds, sharding, resumption and the
//! files each run leaves behind (jMetal's lab layout,
//! `DIR/data/<algorithm>/<problem>/FUN<run>.csv`).
//!
//! Problems are benchmarks (`UF1`, `ZDT1`…, with analytic fronts: IGD, IGD+ and HV are
//! recorded with each run) or UAV path problems (`uav:SCENARIO/UAV`, [`crate::uav_problem`];
//! issue #13 item 6). A UAV run also leaves `CV<run>.csv` (each final member's total
//! violation); its HV and spacing are computed when the report is built, against the union of
//! every run's feasible points ([`crate::reference`]), so [`RunRecord::hv`] is `None` on disk.
//! A problem's folder name is [`dir_name`] of its name (`uav:default/uav1` →
//! `uav_default+uav1`).

use std::fs;
use std::path::{Path, PathBuf};
use std::time::Instant;

use moo::crowding::truncate_by_crowding;
use moo::{Algorithm, Executor, Problem, Solution};
use pareto::indicators::{igd, igd_plus, normalized_hypervolume, spacing};
use serde::{Deserialize, Serialize};

use crate::budget::Budget;
use crate::error::LabError;
use crate::reference::{feasible_rows, Reference};
use crate::uav_problem::{self, UavOptions, UavProblem};

/// What an algorithm factory is told about the run it builds for.
#[derive(Debug, Clone, PartialEq)]
pub struct AlgorithmSetup {
    /// Population size N.
    pub population: usize,
    /// Archive capacity for archive-based algorithms.
    pub archive_capacity: usize,
    /// Number of objectives of the problem.
    pub n_obj: usize,
    /// Weights of the PVDE-MOJS family's weighted-sum leader (`Some` on UAV problems: the
    /// scenario's weights `b`, as `firepath plan` uses them; `None`: 1/M each).
    pub leader_weights: Option<Vec<f64>>,
}

/// A campaign problem, built once when the campaign is set up.
#[derive(Debug)]
pub enum CampaignProblem {
    /// A benchmark with an analytic front (`benchmarks::lookup`).
    Benchmark(benchmarks::Benchmark),
    /// A UAV path problem (`uav:SCENARIO/UAV`).
    Uav(Box<UavProblem>),
}

impl CampaignProblem {
    /// Builds the problem `name` (a `uav:` name is a UAV problem, any other a benchmark).
    pub fn resolve(
        name: &str,
        uav: &UavOptions,
        limits: &benchmarks::ProblemLimits,
    ) -> Result<Self, LabError> {
        if uav_problem::is_uav_name(name) {
            Ok(CampaignProblem::Uav(Box::new(uav_problem::build(
                name, uav,
            )?)))
        } else {
            Ok(CampaignProblem::Benchmark(benchmarks::lookup_with(
                name, None, limits,
            )?))
        }
    }

    /// The problem the optimizer sees.
    pub fn problem(&self) -> &dyn Problem {
        match self {
            CampaignProblem::Benchmark(b) => b,
            CampaignProblem::Uav(u) => &u.problem,
        }
    }

    /// True for UAV problems.
    pub fn is_uav(&self) -> bool {
        matches!(self, CampaignProblem::Uav(_))
    }

    /// The algorithm setup and termination of `algorithm`'s runs on this problem under
    /// `budget` (under [`Budget::Scenario`] a UAV problem's own population and budget).
    fn setup(
        &self,
        budget: &Budget,
        algorithm: &str,
    ) -> Result<(AlgorithmSetup, moo::Termination), LabError> {
        let n_obj = self.problem().n_obj();
        let mut setup = AlgorithmSetup {
            population: budget.population_for(algorithm, n_obj),
            archive_capacity: budget.archive_capacity(n_obj),
            n_obj,
            leader_weights: None,
        };
        let termination = match (self, budget.termination()) {
            (CampaignProblem::Uav(u), t) => {
                setup.leader_weights = Some(u.leader_weights.clone());
                match t {
                    Some(t) => t,
                    None => {
                        setup.population = u.population;
                        u.termination.clone()
                    }
                }
            }
            (CampaignProblem::Benchmark(_), Some(t)) => t,
            (CampaignProblem::Benchmark(b), None) => {
                return Err(LabError::InvalidSetting {
                    field: "--budget".into(),
                    value: "scenario".into(),
                    expected: format!(
                        "paper, cec2009 or an evaluation count for the benchmark {} (`scenario` \
                         applies to uav:SCENARIO/UAV problems only)",
                        b.name()
                    ),
                })
            }
        };
        Ok((setup, termination))
    }
}

/// The folder name of a problem: its name with `:` → `_`, `/` and `\\` → `+` and any other
/// character outside `[A-Za-z0-9._+-]` → `_` (benchmark names are unchanged).
///
/// ```
/// assert_eq!(lab::campaign::dir_name("UF1"), "UF1");
/// assert_eq!(lab::campaign::dir_name("uav:default/uav1"), "uav_default+uav1");
/// ```
pub fn dir_name(problem: &str) -> String {
    problem
        .chars()
        .map(|c| match c {
            '/' | '\\' => '+',
            c if c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '+' | '-') => c,
            _ => '_',
        })
        .collect()
}

/// Builds an algorithm by name; errors are a message naming what is wrong.
pub type AlgorithmFactory<'a> =
    dyn Fn(&str, &AlgorithmSetup) -> Result<Box<dyn Algorithm>, String> + Sync + 'a;

/// The settings that define a campaign (stored as `campaign.json`; a
/// resumed campaign must have the same).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CampaignSpec {
    /// Problem names (`benchmarks::lookup`).
    pub problems: Vec<String>,
    /// Algorithm names; the first is the baseline of the statistical tests.
    pub algorithms: Vec<String>,
    /// Independent runs per (algorithm, problem).
    pub runs: usize,
    /// Budget of every run.
    pub budget: Budget,
    /// Seed from which every run's seed is derived.
    pub base_seed: u64,
    /// Settings of the UAV problems (DEM, seeding); left out of `campaign.json` when unset.
    #[serde(default, skip_serializing_if = "UavOptions::is_empty")]
    pub uav: UavOptions,
}

impl CampaignSpec {
    /// What differs between `self` (stored) and `requested`, on one line:
    /// `runs: stored 30, requested 5; problems: stored ["UF1"], requested ["UF2"]` (each
    /// setting as it appears in `campaign.json`).
    pub fn differences(&self, requested: &CampaignSpec) -> String {
        let (Ok(serde_json::Value::Object(a)), Ok(serde_json::Value::Object(b))) =
            (serde_json::to_value(self), serde_json::to_value(requested))
        else {
            return "the settings differ".into();
        };
        let parts: Vec<String> = a
            .iter()
            .filter(|(k, v)| b.get(*k) != Some(*v))
            .map(|(k, v)| {
                let other = b.get(k).map_or_else(|| "nothing".into(), |w| w.to_string());
                format!("{k}: stored {v}, requested {other}")
            })
            .collect();
        if parts.is_empty() {
            "the settings differ".into()
        } else {
            parts.join("; ")
        }
    }
}

/// One run of a campaign.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct RunKey {
    /// Problem name as given.
    pub problem: String,
    /// Algorithm name as given.
    pub algorithm: String,
    /// Run index, 0-based (`FUN0.csv`).
    pub run: usize,
}

/// What a finished run records (`RUN<run>.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    /// Algorithm name.
    pub algorithm: String,
    /// Problem name.
    pub problem: String,
    /// Run index.
    pub run: usize,
    /// The run's seed.
    pub seed: u64,
    /// Evaluations spent.
    pub evaluations: usize,
    /// Wall time of the optimization, seconds (not reproducible).
    pub seconds: f64,
    /// Size of the final set.
    pub points: usize,
    /// IGD of the final set against the problem's reference front (raw objectives; `None`
    /// for UAV problems, which have no analytic front).
    #[serde(default)]
    pub igd: Option<f64>,
    /// IGD+ likewise.
    #[serde(default)]
    pub igd_plus: Option<f64>,
    /// Hypervolume of the final set normalised by the true front's
    /// ideal/nadir, reference point 1.1 in every objective. For UAV problems `None` on disk
    /// and filled in by [`Campaign::records_with_references`] (feasible points, normalised by
    /// the union of every run's feasible points).
    #[serde(default)]
    pub hv: Option<f64>,
    /// Members of the final set that violate no constraint (UAV problems).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub feasible_points: Option<usize>,
    /// Schott's spacing (`None` for fewer than two points).
    pub spacing: Option<f64>,
}

/// `--shard i/n`: the runs whose position in the campaign's fixed order is
/// ≡ i − 1 (mod n).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// 1-based shard index.
    pub index: usize,
    /// Number of shards.
    pub count: usize,
}

impl Shard {
    /// The whole campaign.
    pub const ALL: Shard = Shard { index: 1, count: 1 };

    /// Parses `i/n` with 1 ≤ i ≤ n.
    pub fn parse(text: &str) -> Result<Shard, LabError> {
        let bad = || LabError::InvalidSetting {
            field: "--shard".into(),
            value: text.into(),
            expected: "i/n with 1 <= i <= n, e.g. 3/8".into(),
        };
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let index: usize = i.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        if count == 0 || index == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }

    fn contains(&self, position: usize) -> bool {
        position % self.count == self.index - 1
    }
}

/// FNV-1a, a fixed hash so run seeds never depend on the Rust version.
fn fnv1a(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The seed of run `run` on `problem`: shared by all algorithms (common
/// random numbers make the pairwise comparison fairer), different across
/// runs and problems.
pub fn run_seed(base_seed: u64, problem: &str, run: usize) -> u64 {
    moo::rng::splitmix64(base_seed ^ moo::rng::splitmix64(fnv1a(problem) ^ run as u64))
}

/// A campaign ready to run in an output folder.
pub struct Campaign<'a> {
    spec: CampaignSpec,
    out_dir: PathBuf,
    jobs: usize,
    shard: Shard,
    factory: &'a AlgorithmFactory<'a>,
    cancel: Option<moo::CancelToken>,
    /// The problems, in the order of `spec.problems`.
    problems: Vec<CampaignProblem>,
}

/// Size limits of a campaign, checked before its run list is built (a
/// campaign of 10⁹ runs would otherwise allocate the list and hang).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CampaignLimits {
    /// Most runs per (algorithm, problem) (10 000); the CLI's limit `runs`.
    pub max_runs: usize,
    /// Limits of the problems named by the campaign.
    pub problems: benchmarks::ProblemLimits,
}

impl Default for CampaignLimits {
    fn default() -> Self {
        Self {
            max_runs: 10_000,
            problems: benchmarks::ProblemLimits::default(),
        }
    }
}

impl std::fmt::Debug for Campaign<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Campaign")
            .field("spec", &self.spec)
            .field("out_dir", &self.out_dir)
            .field("jobs", &self.jobs)
            .field("shard", &self.shard)
            .finish()
    }
}

/// Progress of a campaign, reported after each finished run.
#[derive(Debug, Clone, Copy)]
pub struct CampaignProgress<'r> {
    /// Runs finished in this invocation so far.
    pub done: usize,
    /// Runs this invocation has to do (excluding those already on disk).
    pub pending: usize,
    /// Runs of this shard already finished before this invocation.
    pub skipped: usize,
    /// The run that just finished.
    pub record: &'r RunRecord,
}

/// What one invocation did.
#[derive(Debug, Clone, PartialEq)]
pub struct CampaignOutcome {
    /// Runs computed now.
    pub computed: usize,
    /// Runs of this shard found finished on disk.
    pub skipped: usize,
}

impl<'a> Campaign<'a> {
    /// Validates the settings (problems exist, at least one algorithm and
    /// run, `jobs ≥ 1`) and binds the output folder.
    pub fn new(
        spec: CampaignSpec,
        out_dir: impl Into<PathBuf>,
        jobs: usize,
        shard: Shard,
        factory: &'a AlgorithmFactory<'a>,
    ) -> Result<Self, LabError> {
        Self::with_limits(
            spec,
            out_dir,
            jobs,
            shard,
            factory,
            CampaignLimits::default(),
        )
    }

    /// [`Campaign::new`] under explicit size limits.
    pub fn with_limits(
        spec: CampaignSpec,
        out_dir: impl Into<PathBuf>,
        jobs: usize,
        shard: Shard,
        factory: &'a AlgorithmFactory<'a>,
        limits: CampaignLimits,
    ) -> Result<Self, LabError> {
        let invalid = |field: &str, value: String, expected: &str| LabError::InvalidSetting {
            field: field.into(),
            value,
            expected: expected.into(),
        };
        if spec.problems.is_empty() {
            return Err(invalid(
                "--problems",
                "(none)".into(),
                "at least one problem",
            ));
        }
        if spec.algorithms.is_empty() {
            return Err(invalid(
                "--algorithms",
                "(none)".into(),
                "at least one algorithm",
            ));
        }
        // Two equal names would be two runs writing the same files at once.
        for (field, names) in [
            ("--problems", &spec.problems),
            ("--algorithms", &spec.algorithms),
        ] {
            for (i, a) in names.iter().enumerate() {
                if let Some(b) = names[..i]
                    .iter()
                    .find(|b| b.trim().eq_ignore_ascii_case(a.trim()))
                {
                    return Err(invalid(
                        field,
                        format!("{b} and {a}"),
                        "each name once (names are case-insensitive)",
                    ));
                }
            }
        }
        if spec.runs == 0 {
            return Err(invalid("--runs", "0".into(), "at least 1 run"));
        }
        if spec.runs > limits.max_runs {
            return Err(invalid(
                "--runs",
                spec.runs.to_string(),
                &format!(
                    "at most {} runs (raise the limit `runs` to accept more; firepath: \
                     `--limit runs=N`)",
                    limits.max_runs
                ),
            ));
        }
        if jobs == 0 {
            return Err(invalid("--jobs", "0".into(), "at least 1 job"));
        }
        spec.uav.seeding_mode()?;
        let mut problems = Vec::new();
        for p in &spec.problems {
            let problem = CampaignProblem::resolve(p, &spec.uav, &limits.problems)?;
            for a in &spec.algorithms {
                let (setup, _) = problem.setup(&spec.budget, a)?;
                factory(a, &setup).map_err(|known| LabError::UnknownAlgorithm {
                    name: a.clone(),
                    known,
                })?;
            }
            problems.push(problem);
        }
        Ok(Self {
            problems,
            spec,
            out_dir: out_dir.into(),
            jobs,
            shard,
            factory,
            cancel: None,
        })
    }

    /// Stops the campaign at the next safe point once `token` is cancelled: no new run starts,
    /// runs in progress stop between iterations and write nothing (their files are not
    /// started, so no temporary is left), and [`Campaign::run`] returns
    /// [`LabError::Cancelled`]. Finished runs stay; a rerun resumes after them.
    pub fn with_cancel(mut self, token: moo::CancelToken) -> Self {
        self.cancel = Some(token);
        self
    }

    /// The campaign's settings.
    pub fn spec(&self) -> &CampaignSpec {
        &self.spec
    }

    /// The output folder.
    pub fn out_dir(&self) -> &Path {
        &self.out_dir
    }

    /// Every run in the campaign's fixed order (problem, algorithm, run).
    pub fn keys(&self) -> Vec<RunKey> {
        let mut keys = Vec::new();
        for problem in &self.spec.problems {
            for algorithm in &self.spec.algorithms {
                for run in 0..self.spec.runs {
                    keys.push(RunKey {
                        problem: problem.clone(),
                        algorithm: algorithm.clone(),
                        run,
                    });
                }
            }
        }
        keys
    }

    /// The runs of this invocation's shard.
    pub fn shard_keys(&self) -> Vec<RunKey> {
        self.keys()
            .into_iter()
            .enumerate()
            .filter(|(i, _)| self.shard.contains(*i))
            .map(|(_, k)| k)
            .collect()
    }

    /// The folder of one (algorithm, problem) cell.
    pub fn cell_dir(&self, algorithm: &str, problem: &str) -> PathBuf {
        self.out_dir
            .join("data")
            .join(algorithm)
            .join(dir_name(problem))
    }

    /// The record file that marks a run as finished.
    pub fn record_path(&self, key: &RunKey) -> PathBuf {
        self.cell_dir(&key.algorithm, &key.problem)
            .join(format!("RUN{}.json", key.run))
    }

    /// Reads a finished run's record (`Ok(None)` when not finished).
    pub fn read_record(&self, key: &RunKey) -> Result<Option<RunRecord>, LabError> {
        let path = self.record_path(key);
        match fs::read_to_string(&path) {
            Ok(text) => {
                serde_json::from_str(&text)
                    .map(Some)
                    .map_err(|e| LabError::CorruptRecord {
                        path,
                        detail: e.to_string(),
                    })
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            Err(e) => Err(LabError::io(path, e)),
        }
    }

    fn prepare_output(&self) -> Result<(), LabError> {
        fs::create_dir_all(&self.out_dir).map_err(|e| LabError::io(&self.out_dir, e))?;
        let manifest = self.out_dir.join("campaign.json");
        match fs::read_to_string(&manifest) {
            Ok(text) => {
                let existing: CampaignSpec =
                    serde_json::from_str(&text).map_err(|e| LabError::CorruptRecord {
                        path: manifest.clone(),
                        detail: e.to_string(),
                    })?;
                if existing != self.spec {
                    return Err(LabError::ManifestMismatch {
                        path: manifest,
                        detail: existing.differences(&self.spec),
                    });
                }
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                let text = serde_json::to_string_pretty(&self.spec).expect("spec serializes");
                outfile::write_atomic(&manifest, text + "\n")
                    .map_err(|e| LabError::io(&manifest, e))?;
            }
            Err(e) => return Err(LabError::io(&manifest, e)),
        }
        for a in &self.spec.algorithms {
            for p in &self.spec.problems {
                let dir = self.cell_dir(a, p);
                fs::create_dir_all(&dir).map_err(|e| LabError::io(&dir, e))?;
                remove_old_temporaries(&dir, STALE_TEMPORARY_AGE)
                    .map_err(|e| LabError::io(&dir, e))?;
            }
        }
        Ok(())
    }

    /// The runs of this shard not yet finished on disk, in campaign order.
    pub fn pending_keys(&self) -> Result<Vec<RunKey>, LabError> {
        let mut pending = Vec::new();
        for key in self.shard_keys() {
            if self.read_record(&key)?.is_none() {
                pending.push(key);
            }
        }
        Ok(pending)
    }

    /// Runs every unfinished run of this shard, `jobs` at a time, calling
    /// `on_run` after each. Finished runs on disk are skipped.
    ///
    /// Workers take the pending runs strictly in campaign order (problem,
    /// algorithm, run) from a shared counter, so a campaign stopped early
    /// has whole problems finished rather than scattered runs; each run's
    /// result depends only on its seed, never on which worker ran it.
    /// After the first error no new run is started.
    pub fn run(
        &self,
        on_run: &(dyn Fn(&CampaignProgress<'_>) + Sync),
    ) -> Result<CampaignOutcome, LabError> {
        use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
        self.prepare_output()?;
        let pending = self.pending_keys()?;
        let skipped = self.shard_keys().len() - pending.len();
        let total = pending.len();
        let next = AtomicUsize::new(0);
        let done = AtomicUsize::new(0);
        let failed = AtomicBool::new(false);
        let errors: std::sync::Mutex<Vec<(usize, LabError)>> = std::sync::Mutex::new(Vec::new());
        let cancelled = || {
            self.cancel
                .as_ref()
                .is_some_and(moo::CancelToken::is_cancelled)
        };
        let worker = || loop {
            if failed.load(Ordering::SeqCst) || cancelled() {
                return;
            }
            let i = next.fetch_add(1, Ordering::SeqCst);
            let Some(key) = pending.get(i) else {
                return;
            };
            match self.run_one(key) {
                // Reported once, with the counts, after the workers stop.
                Err(LabError::Cancelled { .. }) => return,
                Ok(record) => {
                    let n = done.fetch_add(1, Ordering::SeqCst) + 1;
                    on_run(&CampaignProgress {
                        done: n,
                        pending: total,
                        skipped,
                        record: &record,
                    });
                }
                Err(e) => {
                    failed.store(true, Ordering::SeqCst);
                    errors
                        .lock()
                        .unwrap_or_else(|p| p.into_inner())
                        .push((i, e));
                }
            }
        };
        let workers = self.jobs.min(total.max(1));
        std::thread::scope(|scope| {
            for _ in 1..workers {
                scope.spawn(worker);
            }
            worker();
        });
        let mut errors = errors.into_inner().unwrap_or_else(|p| p.into_inner());
        // report the earliest failing run in campaign order
        errors.sort_by_key(|(i, _)| *i);
        if let Some((_, e)) = errors.into_iter().next() {
            return Err(e);
        }
        if cancelled() {
            return Err(LabError::Cancelled {
                finished: done.load(Ordering::SeqCst),
                pending: total,
            });
        }
        Ok(CampaignOutcome {
            computed: total,
            skipped,
        })
    }

    /// Runs one (algorithm, problem, run) and writes its files; the record
    /// is written last, so its presence means the run is complete.
    pub fn run_one(&self, key: &RunKey) -> Result<RunRecord, LabError> {
        let index = self
            .spec
            .problems
            .iter()
            .position(|p| *p == key.problem)
            .ok_or_else(|| LabError::InvalidSetting {
                field: "problem".into(),
                value: key.problem.clone(),
                expected: "a problem of the campaign".into(),
            })?;
        let campaign_problem = &self.problems[index];
        let problem = campaign_problem.problem();
        let n_obj = problem.n_obj();
        let (setup, termination) = campaign_problem.setup(&self.spec.budget, &key.algorithm)?;
        let algorithm =
            (self.factory)(&key.algorithm, &setup).map_err(|known| LabError::UnknownAlgorithm {
                name: key.algorithm.clone(),
                known,
            })?;
        let seed = run_seed(self.spec.base_seed, &key.problem, key.run);
        let start = Instant::now();
        let mut executor = Executor::new(problem, algorithm)
            .seed(seed)
            .threads(Some(1))
            .termination(termination);
        if let Some(token) = &self.cancel {
            executor = executor.cancel_on(token.clone());
        }
        let result = executor.run().map_err(|source| LabError::Optimizer {
            algorithm: key.algorithm.clone(),
            problem: key.problem.clone(),
            source: Box::new(source),
        })?;
        if result.stopped_by == moo::StopReason::Cancelled {
            return Err(LabError::Cancelled {
                finished: 0,
                pending: 1,
            });
        }
        let seconds = start.elapsed().as_secs_f64();
        let final_set = final_set(result.pareto_set, self.spec.budget.final_set_size(n_obj));
        let mut record = RunRecord {
            algorithm: key.algorithm.clone(),
            problem: key.problem.clone(),
            run: key.run,
            seed,
            evaluations: result.evaluations,
            seconds,
            points: final_set.len(),
            igd: None,
            igd_plus: None,
            hv: None,
            spacing: None,
            feasible_points: None,
        };
        let dir = self.cell_dir(&key.algorithm, &key.problem);
        match campaign_problem {
            CampaignProblem::Benchmark(b) => {
                let reference = b.natural_reference_front();
                record.igd = Some(igd(&final_set, &reference));
                record.igd_plus = Some(igd_plus(&final_set, &reference));
                record.hv = Some(normalized_hypervolume(&final_set, &reference));
                record.spacing = spacing(&final_set);
            }
            CampaignProblem::Uav(_) => {
                record.feasible_points = Some(final_set.iter().filter(|s| s.is_feasible()).count());
                write_matrix(
                    &dir.join(format!("CV{}.csv", key.run)),
                    final_set.iter().map(|s| std::slice::from_ref(&s.violation)),
                )?;
            }
        }
        write_matrix(
            &dir.join(format!("FUN{}.csv", key.run)),
            final_set.iter().map(|s| s.objectives.as_slice()),
        )?;
        write_matrix(
            &dir.join(format!("VAR{}.csv", key.run)),
            final_set.iter().map(|s| s.x.as_slice()),
        )?;
        let path = self.record_path(key);
        let text = serde_json::to_string_pretty(&record).expect("record serializes");
        outfile::write_atomic(&path, text + "\n").map_err(|e| LabError::io(&path, e))?;
        Ok(record)
    }

    /// [`Campaign::records`] with the HV and spacing of every UAV problem's runs filled in
    /// against that problem's reference ([`crate::reference`]: the union of the feasible final
    /// points of every finished run of the campaign), which is written to
    /// `DIR/reference/<problem>.{json,csv}`. Benchmark records are returned as they are.
    ///
    /// External fronts (peers run outside firepath, e.g. `scripts/pymoo_uav_peers.py`) count
    /// too: a folder `DIR/data/<name>/<problem>/` of an algorithm the campaign does not name,
    /// holding `FUN<run>.csv`, `CV<run>.csv` and `RUN<run>.json` in the same format, joins the
    /// reference and the records ([`Campaign::external_algorithms`]).
    pub fn records_with_references(&self) -> Result<Vec<RunRecord>, LabError> {
        let mut records = self.records()?;
        for algorithm in self.external_algorithms()? {
            for problem in &self.spec.problems {
                for run in 0..self.spec.runs {
                    let key = RunKey {
                        problem: problem.clone(),
                        algorithm: algorithm.clone(),
                        run,
                    };
                    if let Some(r) = self.read_record(&key)? {
                        records.push(r);
                    }
                }
            }
        }
        for (name, problem) in self.spec.problems.iter().zip(&self.problems) {
            if !problem.is_uav() {
                continue;
            }
            let mut fronts = Vec::new();
            let mut which = Vec::new();
            for (i, r) in records.iter().enumerate() {
                if r.problem != *name {
                    continue;
                }
                fronts.push(self.feasible_front(r)?);
                which.push(i);
            }
            let reference = Reference::of(name, &fronts);
            for (front, &i) in fronts.iter().zip(&which) {
                records[i].hv = Some(reference.hv(front));
                records[i].spacing = reference.spacing(front);
            }
            reference.write(&self.out_dir.join("reference"), &dir_name(name))?;
        }
        Ok(records)
    }

    /// The feasible members' objective vectors of a finished UAV run (its `FUN<run>.csv` rows
    /// whose `CV<run>.csv` violation is 0), as its hypervolume counts them.
    pub fn feasible_front(&self, record: &RunRecord) -> Result<Vec<Vec<f64>>, LabError> {
        let dir = self.cell_dir(&record.algorithm, &record.problem);
        let objectives = read_matrix(&dir.join(format!("FUN{}.csv", record.run)))?;
        let violations: Vec<f64> = read_matrix(&dir.join(format!("CV{}.csv", record.run)))?
            .into_iter()
            .filter_map(|row| row.first().copied())
            .collect();
        if violations.len() != objectives.len() {
            return Err(LabError::CorruptRecord {
                path: dir.join(format!("CV{}.csv", record.run)),
                detail: format!(
                    "{} violations for {} rows of FUN{}.csv",
                    violations.len(),
                    objectives.len(),
                    record.run
                ),
            });
        }
        Ok(feasible_rows(objectives, Some(&violations)))
    }

    /// The problem `name` of the campaign, as built when it was set up.
    pub fn problem(&self, name: &str) -> Option<&CampaignProblem> {
        self.spec
            .problems
            .iter()
            .position(|p| p == name)
            .map(|i| &self.problems[i])
    }

    /// Algorithms with a folder under `DIR/data/` that the campaign does not name (external
    /// fronts, see [`Campaign::records_with_references`]), sorted by name.
    pub fn external_algorithms(&self) -> Result<Vec<String>, LabError> {
        let data = self.out_dir.join("data");
        let entries = match fs::read_dir(&data) {
            Ok(e) => e,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
            Err(e) => return Err(LabError::io(&data, e)),
        };
        let mut names = Vec::new();
        for entry in entries {
            let entry = entry.map_err(|e| LabError::io(&data, e))?;
            let name = entry.file_name().to_string_lossy().into_owned();
            if entry.path().is_dir() && !self.spec.algorithms.contains(&name) {
                names.push(name);
            }
        }
        names.sort();
        Ok(names)
    }

    /// The campaign's settings with the [`Campaign::external_algorithms`] appended to its
    /// algorithms (what the report's tables show).
    pub fn spec_with_external(&self) -> Result<CampaignSpec, LabError> {
        let mut spec = self.spec.clone();
        spec.algorithms.extend(self.external_algorithms()?);
        Ok(spec)
    }

    /// Every finished record of the whole campaign (all shards), in the
    /// campaign's order; missing runs are skipped.
    pub fn records(&self) -> Result<Vec<RunRecord>, LabError> {
        let mut out = Vec::new();
        for key in self.keys() {
            if let Some(r) = self.read_record(&key)? {
                out.push(r);
            }
        }
        Ok(out)
    }
}

/// Age after which a writer's temporary file (`outfile`'s hidden
/// `.NAME.PID.N.tmp`) is certainly abandoned: a run's files take
/// milliseconds to write.
const STALE_TEMPORARY_AGE: std::time::Duration = std::time::Duration::from_secs(3600);

/// Removes temporaries left in `dir` by writers killed mid-write, but only
/// those older than `age`: shards of one campaign may run at the same time
/// in the same folder (a job array, GNU parallel), and a shard starting up
/// must not delete the temporary another shard is writing right now — that
/// writer's rename would fail. A file that vanishes meanwhile is fine.
fn remove_old_temporaries(dir: &Path, age: std::time::Duration) -> std::io::Result<usize> {
    let mut removed = 0;
    for entry in fs::read_dir(dir)? {
        let entry = entry?;
        let name = entry.file_name().to_string_lossy().into_owned();
        if !(name.starts_with('.') && name.ends_with(".tmp")) {
            continue;
        }
        let old = match entry.metadata() {
            Ok(m) => m.is_file() && m.modified()?.elapsed().is_ok_and(|d| d >= age),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => false,
            Err(e) => return Err(e),
        };
        if old {
            match fs::remove_file(entry.path()) {
                Ok(()) => removed += 1,
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                Err(e) => return Err(e),
            }
        }
    }
    Ok(removed)
}

/// The final non-dominated set, cut to `size` by iterative crowding
/// truncation when it is larger (the CEC2009 rule).
fn final_set(mut set: Vec<Solution>, size: Option<usize>) -> Vec<Solution> {
    if let Some(k) = size {
        if set.len() > k {
            let keep = truncate_by_crowding(&set, k, moo::crowding::Truncation::Iterative);
            let mut flags = vec![false; set.len()];
            for i in keep {
                flags[i] = true;
            }
            let mut i = 0;
            set.retain(|_| {
                let k = flags[i];
                i += 1;
                k
            });
        }
    }
    set
}

/// Reads a CSV matrix written by [`write_matrix`] (a bad number is a corrupt record naming
/// the file and line).
pub(crate) fn read_matrix(path: &Path) -> Result<Vec<Vec<f64>>, LabError> {
    let text = fs::read_to_string(path).map_err(|e| LabError::io(path, e))?;
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(n, line)| {
            line.split(',')
                .map(|v| {
                    v.trim()
                        .parse::<f64>()
                        .map_err(|_| LabError::CorruptRecord {
                            path: path.to_path_buf(),
                            detail: format!("line {}: {v:?} is not a number", n + 1),
                        })
                })
                .collect()
        })
        .collect()
}

/// Writes rows as CSV with the shortest round-trip decimals.
pub(crate) fn write_matrix<'r>(
    path: &Path,
    rows: impl Iterator<Item = &'r [f64]>,
) -> Result<(), LabError> {
    let mut text = String::new();
    for row in rows {
        let line: Vec<String> = row.iter().map(|v| format!("{v:?}")).collect();
        text.push_str(&line.join(","));
        text.push('\n');
    }
    outfile::write_atomic(path, text).map_err(|e| LabError::io(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_old_temporaries_are_removed() {
        let dir = tempfile::tempdir().unwrap();
        let fresh = dir.path().join(".FUN0.csv.123.0.tmp");
        let old = dir.path().join(".VAR0.csv.123.1.tmp");
        let kept = dir.path().join("FUN1.csv");
        for p in [&fresh, &old, &kept] {
            fs::write(p, "1,2\n").unwrap();
        }
        let two_hours_ago = std::time::SystemTime::now() - std::time::Duration::from_secs(7200);
        for p in [&old, &kept] {
            fs::File::options()
                .write(true)
                .open(p)
                .unwrap()
                .set_modified(two_hours_ago)
                .unwrap();
        }
        assert_eq!(
            remove_old_temporaries(dir.path(), STALE_TEMPORARY_AGE).unwrap(),
            1
        );
        assert!(fresh.exists(), "a temporary being written is kept");
        assert!(!old.exists(), "an abandoned temporary is removed");
        assert!(kept.exists(), "finished files are never touched");
    }
}
