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

use std::path::PathBuf;

use anyhow::{bail, Context as _};
use moo::{evaluate_checked, Evaluation, Problem};

use crate::csv_matrix::{format_matrix, read_matrix, write_matrix, Matrix, Width};

/// Evaluate decision vectors on a problem.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Benchmark problem: UF1..UF10, ZDT1..ZDT4, ZDT6, DTLZ1..DTLZ4 (DTLZ
    /// takes an optional objective count, e.g. DTLZ2:5; default 3).
    #[arg(long, value_name = "NAME")]
    pub problem: Option<String>,
    /// Number of decision variables (default: the problem's usual one,
    /// 30 for UF).
    #[arg(long, value_name = "N")]
    pub n_var: Option<usize>,
    /// Decision vectors: one per line, comma-separated, no header; every
    /// value inside the problem's box (bounds included), else an error.
    #[arg(long, value_name = "X.csv")]
    pub input: PathBuf,
    /// Where to write the objectives (default: stdout).
    #[arg(long, value_name = "F.csv")]
    pub output: Option<PathBuf>,
}

/// The problem the arguments name. Exactly one source must be given; today
/// the only source is `--problem` (a scenario source would be a second arm).
fn build_problem(args: &Args) -> anyhow::Result<Box<dyn Problem + Send + Sync>> {
    match &args.problem {
        Some(name) => Ok(benchmarks::by_name(name, args.n_var)?),
        None => bail!(
            "evaluate: no problem given; pass --problem NAME (one of {})",
            benchmarks::names().join(", ")
        ),
    }
}

/// Rejects any coordinate outside the box, naming line, column and bound.
fn check_bounds(problem: &dyn Problem, input: &Matrix) -> anyhow::Result<()> {
    let bounds = problem.bounds();
    for (row, &line) in input.rows.iter().zip(&input.lines) {
        for (d, &value) in row.iter().enumerate() {
            let (lo, hi) = (bounds.lower()[d], bounds.upper()[d]);
            if value < lo || value > hi {
                bail!(
                    "{}: line {line}, column {}: {value} is outside the bounds [{lo}, {hi}] of \
                     variable x{} of {}",
                    input.path.display(),
                    d + 1,
                    d + 1,
                    problem.name()
                );
            }
        }
    }
    Ok(())
}

/// Runs the subcommand.
pub fn run(args: Args) -> anyhow::Result<()> {
    let problem = build_problem(&args)?;
    let width = Width {
        columns: problem.n_var(),
        why: format!(
            "the {} decision variables of {}",
            problem.n_var(),
            problem.name()
        ),
    };
    let input = read_matrix(&args.input, Some(&width))?;
    check_bounds(problem.as_ref(), &input)?;

    let mut out = Evaluation::for_problem(problem.as_ref());
    let mut objectives = Vec::with_capacity(input.rows.len());
    for (x, line) in input.rows.iter().zip(&input.lines) {
        evaluate_checked(problem.as_ref(), x, &mut out)
            .with_context(|| format!("{}: line {line}", input.path.display()))?;
        objectives.push(out.objectives.clone());
    }

    match &args.output {
        Some(path) => write_matrix(path, &objectives)?,
        None => {
            use std::io::Write as _;
            let mut stdout = std::io::stdout().lock();
            stdout
                .write_all(format_matrix(&objectives).as_bytes())
                .and_then(|()| stdout.flush())
                .context("cannot write to stdout")?;
        }
    }
    Ok(())
}
