//! `firepath metrics`: quality indicators of an objective-space front.
//!
//! `firepath metrics --front F.csv (--reference R.csv | --problem UF3) [--hv-reference 1.1,1.1]`
//! prints one JSON object:
//! `{"igd":…,"igd_plus":…,"gd":…,"gd_p2":…,"spacing":…,"hypervolume":…}`.
//!
//! Indicators (`algorithms.md` §6.1–6.5, computed by the `pareto` crate on
//! the raw objectives, the front taken exactly as given): IGD and IGD+ over
//! the reference set, `gd` the plain mean of nearest distances (oracle
//! `gd_p1`), `gd_p2` Van Veldhuizen's p = 2 form, `spacing` Schott's (divisor
//! |A| − 1; `null` below 2 points), `hypervolume` only when `--hv-reference`
//! is given (points not strictly dominating it add nothing).
//!
//! With `--problem`, the reference set is the benchmark's analytic front at
//! its natural size (for UF exactly the rows of `shared/data/pf/UF*.csv`).

use std::path::PathBuf;

use anyhow::bail;
use pareto::indicators::{
    hypervolume_work, try_gd, try_gd_p2, try_hypervolume, try_igd, try_igd_plus, try_spacing,
    IndicatorError,
};
use serde::Serialize;

use pareto::csv_matrix::{read_matrix_with, values, Width};

use crate::limits::Limits;

/// Compute quality indicators of a front.
#[derive(Debug, clap::Args)]
#[command(group(clap::ArgGroup::new("reference_set").required(true).args(["reference", "problem"])))]
pub struct Args {
    /// The front A to measure: one objective vector per line.
    #[arg(long, value_name = "F.csv")]
    pub front: PathBuf,
    /// The reference set Z (P*): one objective vector per line.
    #[arg(long, value_name = "R.csv")]
    pub reference: Option<PathBuf>,
    /// Use this benchmark's analytic front as Z (e.g. UF3, ZDT1, DTLZ2:5).
    #[arg(long, value_name = "NAME")]
    pub problem: Option<String>,
    /// Hypervolume reference point, one value per objective (e.g. 1.1,1.1).
    #[arg(
        long,
        value_name = "R1,R2,..",
        value_delimiter = ',',
        allow_negative_numbers = true
    )]
    pub hv_reference: Option<Vec<f64>>,
}

/// The printed indicator values.
#[derive(Debug, Serialize)]
struct Report {
    igd: f64,
    igd_plus: f64,
    gd: f64,
    gd_p2: f64,
    spacing: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    hypervolume: Option<f64>,
}

/// The reference set and a description of where it came from.
fn reference_set(args: &Args, limits: &Limits) -> anyhow::Result<(Vec<Vec<f64>>, String)> {
    match (&args.reference, &args.problem) {
        (Some(path), None) => {
            let z = read_matrix_with(path, None, &limits.csv)?;
            Ok((z.rows, format!("the reference set {}", path.display())))
        }
        (None, Some(name)) => {
            let problem = benchmarks::lookup_with(name, None, &limits.problems)?;
            let front = problem.natural_reference_front();
            let about = format!("the objectives of {}", moo::Problem::name(&problem));
            Ok((front, about))
        }
        // clap's argument group already enforces exactly one.
        _ => bail!("metrics: pass exactly one of --reference R.csv or --problem NAME"),
    }
}

/// Runs the subcommand.
pub fn run(args: Args, limits: &Limits) -> anyhow::Result<()> {
    let (z, about) = reference_set(&args, limits)?;
    let n_obj = z.first().map_or(0, Vec::len);
    let width = Width {
        columns: n_obj,
        why: format!("{n_obj} objectives, as in {about}"),
    };
    let front = read_matrix_with(&args.front, Some(&width), &limits.csv)?;
    let a = &front.rows;

    let hypervolume = match &args.hv_reference {
        None => None,
        Some(r) => {
            if r.len() != n_obj {
                bail!(
                    "--hv-reference has {}; expected {n_obj} (one per objective of {})",
                    values(r.len()),
                    front.path.display()
                );
            }
            if let Some((k, v)) = r.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                bail!(
                    "--hv-reference value {} is {v}; expected a finite number",
                    k + 1
                );
            }
            let qualifying = a
                .iter()
                .filter(|p| p.iter().zip(r).all(|(x, y)| x < y))
                .count();
            let work = hypervolume_work(qualifying, n_obj);
            if work > limits.hv_work as f64 {
                bail!(
                    "{}: the hypervolume of {qualifying} points in {n_obj} objectives needs about \
                     {work:.1e} steps, above the limit `hv_work` = {}; raise it with \
                     `--limit hv_work=N` or pass fewer points",
                    front.path.display(),
                    limits.hv_work
                );
            }
            let hv = try_hypervolume(a, r)?;
            if !hv.is_finite() {
                bail!(
                    "--hv-reference {}: the hypervolume of {} overflows to {hv}; expected a \
                     reference point close enough to the front for a finite volume",
                    r.iter()
                        .map(|v| format!("{v:?}"))
                        .collect::<Vec<_>>()
                        .join(","),
                    front.path.display()
                );
            }
            Some(hv)
        }
    };
    let spacing = match try_spacing(a) {
        Ok(s) => Some(s),
        Err(IndicatorError::TooFewPoints { .. }) => None,
        Err(e) => return Err(e.into()),
    };
    let report = Report {
        igd: try_igd(a, &z)?,
        igd_plus: try_igd_plus(a, &z)?,
        gd: try_gd(a, &z)?,
        gd_p2: try_gd_p2(a, &z)?,
        spacing,
        hypervolume,
    };
    // Squared differences overflow beyond about 1e154; JSON would show the result as null.
    let values = [
        ("igd", Some(report.igd)),
        ("igd_plus", Some(report.igd_plus)),
        ("gd", Some(report.gd)),
        ("gd_p2", Some(report.gd_p2)),
        ("spacing", report.spacing),
    ];
    if let Some((name, v)) = values
        .iter()
        .find_map(|(n, v)| v.filter(|x| !x.is_finite()).map(|x| (n, x)))
    {
        bail!(
            "{name} of {} against {about} overflows to {v}; expected coordinates small enough \
             for squared distances (|value| below about 1e150)",
            front.path.display()
        );
    }
    println!("{}", serde_json::to_string(&report)?);
    Ok(())
}
