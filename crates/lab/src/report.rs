//! The campaign summary: `summary.csv` (long format, one row per run and
//! indicator) and `tables.md` (per indicator: mean ± sd and median per
//! problem × algorithm, and a two-sided Wilcoxon rank-sum test of each
//! algorithm against the first at α = 0.05, marked `+` better, `−` worse,
//! `≈` no significant difference).

use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::Path;

use crate::campaign::{CampaignSpec, RunRecord};
use crate::error::LabError;
use crate::stats::{mark, summarize};

/// Significance level of the tables.
pub const ALPHA: f64 = 0.05;

/// The indicators of the summary: name, lower-is-better, value of a record.
type Column = (&'static str, bool, fn(&RunRecord) -> Option<f64>);

const INDICATORS: [Column; 6] = [
    ("IGD", true, |r| r.igd),
    ("IGD+", true, |r| r.igd_plus),
    ("HV", false, |r| r.hv),
    ("spacing", true, |r| r.spacing),
    ("evaluations", true, |r| Some(r.evaluations as f64)),
    ("seconds", true, |r| Some(r.seconds)),
];

/// The long-format CSV: `algorithm,problem,run,seed,indicator,value`.
pub fn summary_csv(records: &[RunRecord]) -> String {
    let mut out = String::from("algorithm,problem,run,seed,indicator,value\n");
    for r in records {
        for (name, _, get) in INDICATORS {
            if let Some(v) = get(r) {
                let _ = writeln!(
                    out,
                    "{},{},{},{},{},{:?}",
                    r.algorithm, r.problem, r.run, r.seed, name, v
                );
            }
        }
    }
    out
}

fn fmt(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.abs() >= 1e-3 && v.abs() < 1e4 {
        format!("{v:.4}")
    } else {
        format!("{v:.3e}")
    }
}

/// The Markdown tables.
pub fn tables_md(spec: &CampaignSpec, records: &[RunRecord]) -> String {
    let mut by_cell: Cells<'_> = BTreeMap::new();
    for r in records {
        by_cell
            .entry((r.problem.as_str(), r.algorithm.as_str()))
            .or_default()
            .push(r);
    }
    let mut out = String::new();
    let _ = writeln!(
        out,
        "# Campaign results\n\nBudget: {}; {} runs per cell; base seed {}. Cells: mean ± sd, then the median. \
         Marks: two-sided Wilcoxon rank-sum test of each algorithm against **{}** (α = {ALPHA}, normal \
         approximation with tie correction, no continuity correction): `+` significantly better, \
         `−` significantly worse, `≈` no significant difference.\n",
        spec.budget.label(),
        spec.runs,
        spec.base_seed,
        spec.algorithms[0]
    );
    for (name, lower, get) in INDICATORS.iter().take(4) {
        // IGD and IGD+ of a campaign of UAV problems only (no analytic front) are left out.
        if !records.iter().any(|r| get(r).is_some()) {
            continue;
        }
        let _ = writeln!(
            out,
            "## {name} ({} is better)\n",
            if *lower { "lower" } else { "higher" }
        );
        push_table_header(&mut out, &spec.algorithms);
        let mut tally: Vec<[usize; 3]> = vec![[0; 3]; spec.algorithms.len()];
        for p in &spec.problems {
            let _ = write!(out, "| {p} |");
            let values = |a: &str| -> Vec<f64> {
                by_cell
                    .get(&(p.as_str(), a))
                    .map(|rs| rs.iter().filter_map(|r| get(r)).collect())
                    .unwrap_or_default()
            };
            let baseline = values(&spec.algorithms[0]);
            for (j, a) in spec.algorithms.iter().enumerate() {
                let v = values(a);
                match summarize(&v) {
                    None => out.push_str(" – |"),
                    Some(s) => {
                        let m = if j == 0 {
                            String::new()
                        } else {
                            let c = mark(&baseline, &v, *lower, ALPHA);
                            tally[j][match c {
                                '+' => 0,
                                '−' => 1,
                                _ => 2,
                            }] += 1;
                            format!(" {c}")
                        };
                        let _ = write!(
                            out,
                            " {} ± {} (med {}){m} |",
                            fmt(s.mean),
                            fmt(s.sd),
                            fmt(s.median)
                        );
                    }
                }
            }
            out.push('\n');
        }
        out.push_str("| +/−/≈ |");
        for (j, t) in tally.iter().enumerate() {
            if j == 0 {
                out.push_str(" baseline |");
            } else {
                let _ = write!(out, " {}/{}/{} |", t[0], t[1], t[2]);
            }
        }
        out.push_str("\n\n");
    }
    if spec
        .problems
        .iter()
        .any(|p| crate::uav_problem::is_uav_name(p))
    {
        out.push_str(&median_iqr_table(spec, &by_cell, "HV", |r| r.hv));
        out.push_str(&feasible_runs_table(spec, &by_cell));
    }
    out
}

/// UAV campaigns: per problem × algorithm, how many runs ended with at least one feasible
/// point (a run without one has HV 0), and the mean number of feasible final points.
fn feasible_runs_table(spec: &CampaignSpec, by_cell: &Cells<'_>) -> String {
    let mut out =
        String::from("## Runs with a feasible final point (mean feasible points per run)\n\n");
    push_table_header(&mut out, &spec.algorithms);
    for p in &spec.problems {
        let _ = write!(out, "| {p} |");
        for a in &spec.algorithms {
            let counts: Vec<usize> = by_cell
                .get(&(p.as_str(), a.as_str()))
                .map(|rs| rs.iter().filter_map(|r| r.feasible_points).collect())
                .unwrap_or_default();
            if counts.is_empty() {
                out.push_str(" – |");
                continue;
            }
            let feasible = counts.iter().filter(|&&n| n > 0).count();
            let mean = counts.iter().sum::<usize>() as f64 / counts.len() as f64;
            let _ = write!(out, " {feasible}/{} ({mean:.1}) |", counts.len());
        }
        out.push('\n');
    }
    out.push('\n');
    out
}

/// Records per (problem, algorithm).
type Cells<'r> = BTreeMap<(&'r str, &'r str), Vec<&'r RunRecord>>;

/// One table of `median [Q1, Q3]` per problem × algorithm, with each algorithm's median as a
/// ratio of the problem's best median (UAV campaigns: HV against the union reference).
fn median_iqr_table(
    spec: &CampaignSpec,
    by_cell: &Cells<'_>,
    name: &str,
    get: fn(&RunRecord) -> Option<f64>,
) -> String {
    let mut out = format!("## {name}: median [Q1, Q3] (ratio to the best median of the row)\n\n");
    push_table_header(&mut out, &spec.algorithms);
    for p in &spec.problems {
        let stats: Vec<_> = spec
            .algorithms
            .iter()
            .map(|a| {
                let v: Vec<f64> = by_cell
                    .get(&(p.as_str(), a.as_str()))
                    .map(|rs| rs.iter().filter_map(|r| get(r)).collect())
                    .unwrap_or_default();
                summarize(&v)
            })
            .collect();
        let best = stats
            .iter()
            .flatten()
            .map(|s| s.median)
            .fold(f64::NEG_INFINITY, f64::max);
        let _ = write!(out, "| {p} |");
        for s in &stats {
            match s {
                None => out.push_str(" – |"),
                Some(s) => {
                    let ratio = if best > 0.0 {
                        format!(" ({:.2}×)", s.median / best)
                    } else {
                        String::new()
                    };
                    let _ = write!(
                        out,
                        " {} [{}, {}]{ratio} |",
                        fmt(s.median),
                        fmt(s.q1),
                        fmt(s.q3)
                    );
                }
            }
        }
        out.push('\n');
    }
    out.push('\n');
    out
}

/// Writes `summary.csv` and `tables.md` into `dir` (atomically).
pub fn write_report(
    dir: &Path,
    spec: &CampaignSpec,
    records: &[RunRecord],
) -> Result<(), LabError> {
    let csv = dir.join("summary.csv");
    outfile::write_atomic(&csv, summary_csv(records)).map_err(|e| LabError::io(&csv, e))?;
    let md = dir.join("tables.md");
    outfile::write_atomic(&md, tables_md(spec, records)).map_err(|e| LabError::io(&md, e))
}

/// The header and rule of a Markdown table with one row per problem and one column per
/// algorithm.
fn push_table_header(out: &mut String, algorithms: &[String]) {
    out.push_str("| problem |");
    for a in algorithms {
        let _ = write!(out, " {a} |");
    }
    out.push_str("\n|---|");
    for _ in algorithms {
        out.push_str("---|");
    }
    out.push('\n');
}
