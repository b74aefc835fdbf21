//! `firepath evaluate`: objective values of given decision vectors.
//!
//! `firepath evaluate --problem UF3 [--n-var 30] --input X.csv [--output F.csv]`
//! reads one decision vector per line (`csv_matrix` format) and writes one
//! row of objectives per line, in the same order, to `--output` (atomically)
//! or to stdout. The problems are the `benchmarks` registry (UF1–UF10,
//! ZDT1–ZDT4, ZDT6, DTLZ1–DTLZ4[:M]; `algorithms.md` §6.6).
//!
//! Rows outside the problem's box are **rejected**, naming the line, the
//! column, the value and the bound: the UF, ZDT and DTLZ formulas are only
//! defined on their box (UF1's `√x1` is NaN for `x1 < 0`), so evaluating
//! them "as given" would produce meaningless or non-finite values. The
//! bounds are inclusive, as the CEC 2009 corner points require.
//!
//! `firepath evaluate --scenario FILE|NAME [--uav ID] [--dem PATH] --input X.csv
//! [--format json|csv] [--waypoints]` evaluates rows on one UAV of a scenario
//! (a bundled name or a TOML file; spec `uav-model.md` §2–§5, §8): each row is
//! a decision vector in the interleaved order `ρ1, ψ1, φ1, ρ2, …` — here
//! out-of-range values are legal, decoding repairs them (§2) — or, with
//! `--waypoints`, the free nodes `x1, y1, z1, x2, …` in the scenario's input
//! coordinates (z in metres AGL). The output (JSON by default) has, per row,
//! the objectives, the violation and its breakdown, the decoded nodes and, in
//! the parity cost model, SPSO's `cost`, `J1`–`J4` (`"inf"` where infinite).
//! `--dem` (or the environment variable `FIREPATH_DEM`) supplies the DEM file.
//!
//! A later UAV of a fleet keeps `separation_m` away from the chosen paths of the UAVs before it
//! (spec §6). `--plan DIR` reads those paths from a `firepath plan` output folder of the same
//! scenario (`<uav>/chosen.json`, [`planner::earlier_paths`]), so the `separation` constraint is
//! evaluated; without it, evaluating a UAV other than the first prints one `note:` line on
//! stderr saying that separation is not evaluated (stdout stays pure JSON/CSV).
//!
//! Both forms stream: one row is read, evaluated and written at a time, so memory does not
//! grow with the input (issue #15; it held every row and every report before).

use std::path::{Path, PathBuf};

use anyhow::{bail, Context as _};
use moo::{evaluate_checked, Evaluation, Problem};

use pareto::csv_matrix::{format_matrix, RowReader, Width};

use crate::limits::Limits;

/// Evaluate decision vectors on a problem.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Benchmark problem: UF1..UF10, ZDT1..ZDT4, ZDT6, DTLZ1..DTLZ4 (DTLZ
    /// takes an optional objective count, e.g. DTLZ2:5; default 3).
    #[arg(long, value_name = "NAME", conflicts_with = "scenario")]
    pub problem: Option<String>,
    /// Number of decision variables (default: the problem's usual one,
    /// 30 for UF).
    #[arg(long, value_name = "N")]
    pub n_var: Option<usize>,
    /// Decision vectors: one per line, comma-separated, no header; every
    /// value inside the problem's box (bounds included), else an error.
    /// With --scenario any finite value is legal (decoding repairs it).
    #[arg(long, value_name = "X.csv")]
    pub input: PathBuf,
    /// Where to write the objectives (default: stdout).
    #[arg(long, value_name = "F.csv")]
    pub output: Option<PathBuf>,
    /// A scenario instead of a problem: a bundled name (default, paper-run-1,
    /// paper-run-2, paper-run-3, christmas-island, spso) or a scenario file.
    #[arg(long, value_name = "FILE|NAME", conflicts_with = "n_var")]
    pub scenario: Option<String>,
    /// The UAV of the scenario to evaluate (default: the first).
    #[arg(long, value_name = "ID", requires = "scenario")]
    pub uav: Option<String>,
    /// DEM file replacing the scenario's terrain (default: the environment
    /// variable FIREPATH_DEM, else the file the scenario names).
    #[arg(long, value_name = "PATH", requires = "scenario")]
    pub dem: Option<PathBuf>,
    /// What to do with the DEM's NoData cells: `fill`, `no-fly` or `error` (default: the
    /// scenario's `[terrain] nodata`, else `fill`).
    #[arg(long, value_name = "RULE", requires = "scenario", value_parser = crate::cmd::plan::parse_nodata)]
    pub nodata: Option<terrain::NodataRule>,
    /// Which band of a multi-band DEM file (1-based; default 1).
    #[arg(long, value_name = "N", requires = "scenario")]
    pub band: Option<usize>,
    /// Rows are waypoint paths x1,y1,z1,x2,… of the free nodes (scenario
    /// input coordinates, z in metres above ground) instead of decision vectors.
    #[arg(long, requires = "scenario")]
    pub waypoints: bool,
    /// A `firepath plan` output folder of the same scenario: the earlier UAVs' chosen paths
    /// are read from it, so separation against them is evaluated.
    #[arg(long, value_name = "DIR", requires = "scenario")]
    pub plan: Option<PathBuf>,
    /// Output format (default: csv for --problem, json for --scenario).
    #[arg(long, value_enum)]
    pub format: Option<Format>,
}

/// Output formats of `evaluate`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Comma-separated values.
    Csv,
    /// A JSON array, one element per input row.
    Json,
}

/// The problem the arguments name. Exactly one source must be given; today
/// the only source is `--problem` (a scenario source would be a second arm).
fn build_problem(args: &Args, limits: &Limits) -> anyhow::Result<Box<dyn Problem + Send + Sync>> {
    match &args.problem {
        Some(name) => Ok(benchmarks::by_name_with(
            name,
            args.n_var,
            &limits.problems,
        )?),
        None => bail!(
            "evaluate: no problem given; pass --problem NAME (one of {}) or --scenario FILE|NAME",
            benchmarks::names().join(", ")
        ),
    }
}

/// Rejects any coordinate outside the box, naming line, column and bound.
/// Refuses a row outside the problem's box, naming the line, column and bound.
fn check_bounds(
    problem: &dyn Problem,
    path: &Path,
    line: usize,
    row: &[f64],
) -> anyhow::Result<()> {
    let bounds = problem.bounds();
    for (d, &value) in row.iter().enumerate() {
        let (lo, hi) = (bounds.lower()[d], bounds.upper()[d]);
        if value < lo || value > hi {
            bail!(
                "{}: line {line}, column {}: {value} is outside the bounds [{lo}, {hi}] of \
                 variable x{} of {}",
                path.display(),
                d + 1,
                d + 1,
                problem.name()
            );
        }
    }
    Ok(())
}

/// Runs the subcommand.
pub fn run(args: Args, limits: &Limits) -> anyhow::Result<()> {
    if let Some(name) = &args.scenario {
        return run_scenario(&args, name, limits);
    }
    let problem = build_problem(&args, limits)?;
    let width = Width {
        columns: problem.n_var(),
        why: format!(
            "the {} decision variables of {}",
            problem.n_var(),
            problem.name()
        ),
    };
    // Streamed: one row in memory at a time, whatever the input size. With --output the file
    // appears only when every row succeeded (outfile). For stdout, a regular input file is
    // first checked and evaluated in full without output, so an error leaves stdout empty; a
    // pipe cannot be read twice, so rows before a failing line may already be printed.
    let json = args.format == Some(Format::Json);
    let open = || RowReader::open(&args.input, Some(&width), &limits.csv);
    write_streamed(args.output.as_deref(), &args.input, |w| {
        stream(open()?, problem.as_ref(), json, w)
    })
}

/// Evaluates every row of `rows` and writes the objectives (CSV rows, or the JSON array of
/// `{"line", "objectives"}` objects) to `w` as it goes.
fn stream(
    rows: RowReader,
    problem: &dyn Problem,
    json: bool,
    w: &mut dyn std::io::Write,
) -> anyhow::Result<()> {
    let write_err = |e: std::io::Error| anyhow::anyhow!("cannot write the objectives: {e}");
    let mut out = Evaluation::for_problem(problem);
    let path = rows.path().to_path_buf();
    let mut first = true;
    if json {
        w.write_all(b"[").map_err(write_err)?;
    }
    for item in rows {
        let (line, x) = item?;
        check_bounds(problem, &path, line, &x)?;
        evaluate_checked(problem, &x, &mut out)
            .with_context(|| format!("{}: line {line}", path.display()))?;
        if json {
            let row = serde_json::json!({ "line": line, "objectives": out.objectives });
            let text = serde_json::to_string_pretty(&row)?;
            w.write_all(if first { b"\n  " } else { b",\n  " })
                .and_then(|()| w.write_all(text.replace('\n', "\n  ").as_bytes()))
                .map_err(write_err)?;
        } else {
            w.write_all(format_matrix(&[&out.objectives]).as_bytes())
                .map_err(write_err)?;
        }
        first = false;
    }
    if json {
        w.write_all(b"\n]\n").map_err(write_err)?;
    }
    Ok(())
}

/// `evaluate --scenario`: rows on one UAV of a scenario, reported by
/// `uav::scenario::report`.
fn run_scenario(args: &Args, name: &str, limits: &Limits) -> anyhow::Result<()> {
    use uav::scenario::report::{RowEvaluator, RowKind};
    use uav::scenario::{LoadOptions, Scenario};

    let mut options = LoadOptions::from_env();
    options.dem_override = args.dem.clone();
    options.nodata = args.nodata;
    options.band = args.band;
    options.limits = limits.scenario;
    let scenario = Scenario::resolve_with(name, &options)?;
    super::print_warnings(&scenario);
    let uav = match &args.uav {
        Some(id) => scenario.uav(id)?,
        None => &scenario.uavs[0],
    };
    let n = uav.n_nodes;
    let why = if args.waypoints {
        format!("x, y, z of the {n} free nodes of UAV {}", uav.id)
    } else {
        format!("rho, psi, phi of the {n} free nodes of UAV {}", uav.id)
    };
    let width = Width {
        columns: 3 * n,
        why,
    };
    let kind = if args.waypoints {
        RowKind::Waypoints
    } else {
        RowKind::DecisionVector
    };
    let source = args.input.display().to_string();
    let earlier = match &args.plan {
        Some(dir) => planner::earlier_paths(&scenario, &uav.id, dir)?,
        None => {
            let before: Vec<&str> = scenario
                .uavs
                .iter()
                .take_while(|u| u.id != uav.id)
                .map(|u| u.id.as_str())
                .collect();
            if !before.is_empty() {
                eprintln!(
                    "note: separation against the earlier UAVs ({}) is not evaluated; pass \
                     --plan DIR (a `firepath plan` output folder of this scenario) to evaluate it",
                    before.join(", ")
                );
            }
            Vec::new()
        }
    };
    let evaluator = RowEvaluator::new(&scenario, uav, earlier, kind, &source)?;
    let json = args.format.unwrap_or(Format::Json) == Format::Json;
    // Streamed as the problem rows are (see `run`): one row in memory at a time.
    let open = || RowReader::open(&args.input, Some(&width), &limits.csv);
    write_streamed(args.output.as_deref(), &args.input, |w| {
        stream_reports(open()?, &evaluator, json, w)
    })
}

/// Runs `write` into `output` atomically (the file appears only when every row succeeded), or
/// to stdout: for a regular input file a first pass into a sink checks every row, so that an
/// error leaves stdout empty (a pipe cannot be read twice).
fn write_streamed(
    output: Option<&std::path::Path>,
    input: &std::path::Path,
    mut write: impl FnMut(&mut dyn std::io::Write) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    match output {
        Some(path) => {
            let mut failure = None;
            let written = outfile::write_atomic_with(path, |w| {
                write(w).map_err(|e| {
                    failure = Some(e);
                    std::io::Error::other("evaluation failed")
                })
            });
            if let Some(e) = failure {
                return Err(e);
            }
            written.with_context(|| format!("{}: cannot write", path.display()))
        }
        None => {
            use std::io::Write as _;
            if std::fs::metadata(input).is_ok_and(|m| m.is_file()) {
                write(&mut std::io::sink())?;
            }
            let mut stdout = std::io::BufWriter::new(std::io::stdout().lock());
            write(&mut stdout)?;
            stdout.flush().context("cannot write to stdout")
        }
    }
}

/// Evaluates every row of `rows` on the scenario's UAV and writes the reports (the JSON array
/// of `uav::scenario::report::to_json`, or its CSV) to `w` as it goes.
fn stream_reports(
    rows: RowReader,
    evaluator: &uav::scenario::report::RowEvaluator<'_>,
    json: bool,
    w: &mut dyn std::io::Write,
) -> anyhow::Result<()> {
    use uav::scenario::report::{
        csv_header, csv_line, json_array_end, json_array_start, json_element,
    };
    let write_err = |e: std::io::Error| anyhow::anyhow!("cannot write the reports: {e}");
    let mut count = 0;
    for item in rows {
        let (line, x) = item?;
        count += 1;
        let report = evaluator.report(count, line, &x)?;
        let text = match (json, count == 1) {
            (true, first) => {
                let start = if first { json_array_start() } else { "" };
                format!("{start}{}", json_element(&report, first))
            }
            (false, true) => csv_header(&report) + &csv_line(&report),
            (false, false) => csv_line(&report),
        };
        w.write_all(text.as_bytes()).map_err(write_err)?;
    }
    if json {
        // an empty stream is `[]`, as `to_json` of no report
        let end = if count == 0 { "[]" } else { json_array_end() };
        w.write_all(end.as_bytes())
            .and_then(|()| w.write_all(b"\n"))
            .map_err(write_err)?;
    }
    Ok(())
}
