//! Running a campaign: the runs, their seeds, sharding, resumption and the
//! files each run leaves behind (jMetal's lab layout,
//! `DIR/data/<algorithm>/<problem>/FUN<run>.csv`).

use std::fs;
use std::path::{Path, PathBuf};
use std::time::Instant;

use moo::crowding::truncate_by_crowding;
use moo::{Algorithm, Executor, Problem, Solution};
use pareto::indicators::{igd, igd_plus, normalized_hypervolume, spacing};
use serde::{Deserialize, Serialize};

use crate::budget::Budget;
use crate::error::LabError;

/// What an algorithm factory is told about the run it builds for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AlgorithmSetup {
    /// Population size N.
    pub population: usize,
    /// Archive capacity for archive-based algorithms.
    pub archive_capacity: usize,
    /// Number of objectives of the problem.
    pub n_obj: usize,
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
    /// IGD of the final set against the problem's reference front (raw objectives).
    pub igd: f64,
    /// IGD+ likewise.
    pub igd_plus: f64,
    /// Hypervolume of the final set normalised by the true front's
    /// ideal/nadir, reference point 1.1 in every objective.
    pub hv: f64,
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
    limits: CampaignLimits,
    cancel: Option<moo::CancelToken>,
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
        for p in &spec.problems {
            let problem = benchmarks::lookup_with(p, None, &limits.problems)?;
            for a in &spec.algorithms {
                let setup = AlgorithmSetup {
                    population: spec.budget.population_for(a, problem.n_obj()),
                    archive_capacity: spec.budget.archive_capacity(problem.n_obj()),
                    n_obj: problem.n_obj(),
                };
                factory(a, &setup).map_err(|known| LabError::UnknownAlgorithm {
                    name: a.clone(),
                    known,
                })?;
            }
        }
        Ok(Self {
            spec,
            out_dir: out_dir.into(),
            jobs,
            shard,
            factory,
            limits,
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
        self.out_dir.join("data").join(algorithm).join(problem)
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
        let problem = benchmarks::lookup_with(&key.problem, None, &self.limits.problems)?;
        let n_obj = problem.n_obj();
        let setup = AlgorithmSetup {
            population: self.spec.budget.population_for(&key.algorithm, n_obj),
            archive_capacity: self.spec.budget.archive_capacity(n_obj),
            n_obj,
        };
        let algorithm =
            (self.factory)(&key.algorithm, &setup).map_err(|known| LabError::UnknownAlgorithm {
                name: key.algorithm.clone(),
                known,
            })?;
        let seed = run_seed(self.spec.base_seed, &key.problem, key.run);
        let start = Instant::now();
        let mut executor = Executor::new(&problem, algorithm)
            .seed(seed)
            .threads(Some(1))
            .termination(self.spec.budget.termination());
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
        let reference = problem.natural_reference_front();
        let record = RunRecord {
            algorithm: key.algorithm.clone(),
            problem: key.problem.clone(),
            run: key.run,
            seed,
            evaluations: result.evaluations,
            seconds,
            points: final_set.len(),
            igd: igd(&final_set, &reference),
            igd_plus: igd_plus(&final_set, &reference),
            hv: normalized_hypervolume(&final_set, &reference),
            spacing: spacing(&final_set),
        };
        let dir = self.cell_dir(&key.algorithm, &key.problem);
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
