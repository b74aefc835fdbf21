//! `firepath plan --compare A,B,C --runs R [SCENARIO]`: the paper's UAV comparison (Fig. 15 and
//! its HV / spacing claims, issue #7 item 3), kept simple and exact.
//!
//! Protocol: every algorithm plans the whole fleet R times with seeds `seed, seed+1, …`
//! (same population and budget for all). UAV k of a run is planned against the chosen paths
//! of UAVs 1..k−1 **of that same run**, as a real mission would be. For each UAV, the final
//! Pareto sets' **feasible** members of every run of every algorithm form one union; its
//! component-wise minimum and maximum normalise every front
//! (`pareto::indicators::Normalization`, the workspace's one rule: a zero range is taken as 1),
//! and each run's front gets
//! - HV: `pareto::indicators::hypervolume` with the reference point 1.1 in every objective
//!   (a run without a feasible member has HV 0);
//! - spacing: Schott's spacing (`pareto::indicators::spacing`) of the normalised front
//!   (undefined below two points; such runs are left out of its mean and counted).
//!
//! Reported per UAV and algorithm: mean ± sample standard deviation (divisor R − 1; 0 for one
//! run) over the runs, in `comparison.md` and `comparison.csv`; every run's values in
//! `comparison-runs.csv`; the first run's fronts overlaid in `figures/comparison-<uav>.svg`.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

use anyhow::bail;
use serde_json::json;

use pareto::indicators::Normalization;
use planner::{Artefact, NoObserver, PlanRequest, ResolvedPlan};

use super::output::OutputDir;
use super::Args;
use crate::limits::Limits;

/// Per UAV, per algorithm, per run: the feasible objective vectors of the final Pareto set.
type Fronts = Vec<Vec<Vec<Vec<Vec<f64>>>>>;

/// Mean and sample standard deviation (divisor n − 1; 0 for one value); `None` when empty.
pub fn mean_sd(values: &[f64]) -> Option<(f64, f64)> {
    if values.is_empty() {
        return None;
    }
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let sd = if values.len() > 1 {
        (values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1.0)).sqrt()
    } else {
        0.0
    };
    Some((mean, sd))
}

/// One row of the comparison table.
#[derive(Debug, Clone)]
struct Row {
    uav: String,
    algorithm: String,
    hv: Vec<f64>,
    spacing: Vec<Option<f64>>,
    sizes: Vec<usize>,
}

/// Runs the comparison.
pub fn run(
    args: &Args,
    request: &PlanRequest,
    algorithms: &[String],
    limits: &Limits,
) -> anyhow::Result<()> {
    if args.runs == 0 {
        bail!("--runs 0: expected at least 1 run per algorithm");
    }
    limits.check("--runs", args.runs, "runs")?;
    let mut algs: Vec<&str> = Vec::new();
    for a in algorithms {
        if !algs.contains(&a.as_str()) {
            algs.push(a);
        }
    }
    let base = request.load()?;
    super::super::print_warnings(&base);
    // Validate every algorithm's settings before anything runs.
    let mut scenarios = Vec::new();
    for a in &algs {
        let mut req = request.clone();
        req.algorithm = Some(a.to_string());
        let settings = req.settings_on(&base);
        scenarios.push(ResolvedPlan::new(base.clone(), settings, &req)?);
    }
    // Claimed before the work; dropped on any error, which removes whatever it staged.
    let out = OutputDir::create(args.out.clone(), &format!("{}-compare", base.name))?;
    let files = compare_files(args, &base, &scenarios)?;
    let path = out.write_all(&files)?;
    if let Some(md) = files.iter().find(|f| f.path.as_os_str() == "comparison.md") {
        print!("{}", String::from_utf8_lossy(&md.bytes));
    }
    println!("wrote {}", path.display());
    Ok(())
}

fn compare_files(
    args: &Args,
    base: &uav::scenario::Scenario,
    scenarios: &[ResolvedPlan],
) -> anyhow::Result<Vec<Artefact>> {
    let ids: Vec<String> = base.uavs.iter().map(|u| u.id.clone()).collect();
    let mut fronts: Fronts = vec![vec![Vec::new(); scenarios.len()]; ids.len()];
    let mut objective_names: Vec<String> = Vec::new();
    let mut run_log = Vec::new();
    for (a, resolved) in scenarios.iter().enumerate() {
        let settings = &resolved.settings;
        for r in 0..args.runs {
            let mut plan = resolved.clone();
            let seed = settings.seed.wrapping_add(r as u64);
            plan.scenario.optimizer.seed = seed;
            let started = Instant::now();
            let fleet = plan.run(&mut NoObserver)?;
            eprintln!(
                "{} run {}/{} (seed {seed}): {:.2} s",
                settings.algorithm,
                r + 1,
                args.runs,
                started.elapsed().as_secs_f64()
            );
            run_log.push(json!({"algorithm": settings.algorithm, "run": r + 1, "seed": seed,
                "optimization_s": fleet.uavs.iter().map(|u| u.run.elapsed.as_secs_f64()).collect::<Vec<_>>()}));
            for (k, u) in fleet.uavs.iter().enumerate() {
                if objective_names.is_empty() {
                    objective_names = u
                        .problem
                        .objective_names()
                        .iter()
                        .map(|n| n.to_string())
                        .collect();
                }
                let feasible: Vec<Vec<f64>> = u
                    .members
                    .iter()
                    .filter(|e| e.is_feasible())
                    .map(|e| e.objectives.clone())
                    .collect();
                fronts[k][a].push(feasible);
            }
        }
    }
    let mut rows = Vec::new();
    for (k, id) in ids.iter().enumerate() {
        let union: Vec<&Vec<f64>> = fronts[k].iter().flatten().flatten().collect();
        let norm = Normalization::of(&union);
        for (a, resolved) in scenarios.iter().enumerate() {
            let runs = &fronts[k][a];
            rows.push(Row {
                uav: id.clone(),
                algorithm: resolved.settings.algorithm.clone(),
                hv: runs
                    .iter()
                    .map(|f| norm.as_ref().map_or(0.0, |n| n.hypervolume(f)))
                    .collect(),
                spacing: runs
                    .iter()
                    .map(|f| {
                        let scaled = norm.as_ref().map_or_else(Vec::new, |n| n.apply_all(f));
                        pareto::indicators::spacing(&scaled).filter(|v| v.is_finite())
                    })
                    .collect(),
                sizes: runs.iter().map(Vec::len).collect(),
            });
        }
    }
    let mut files: Vec<Artefact> = vec![
        Artefact::new("comparison.md", markdown(args, base, scenarios, &rows)),
        Artefact::new("comparison.csv", summary_csv(&rows)),
        Artefact::new("comparison-runs.csv", runs_csv(&rows, scenarios, args.runs)),
    ];
    let format = match args.figures {
        super::Figures::Svg => Some(viz::Format::Svg),
        super::Figures::Png => Some(viz::Format::Png),
        super::Figures::None => None,
    };
    if let (Some(format), true) = (format, objective_names.len() >= 2) {
        for (k, id) in ids.iter().enumerate() {
            let cmp = viz::FrontComparison {
                title: format!("{} {id}: first run's feasible fronts", base.name),
                objective_names: objective_names.clone(),
                algorithms: scenarios
                    .iter()
                    .enumerate()
                    .map(|(a, p)| (p.settings.algorithm.clone(), fronts[k][a][0].clone()))
                    .collect(),
            };
            let bytes = viz::render(&viz::figure_front_comparison(&cmp), format, viz::PAPER_SIZE)?;
            files.push(Artefact::new(
                PathBuf::from(format!("figures/comparison-{id}.{}", format.extension())),
                bytes,
            ));
        }
    }
    let manifest = json!({
        "firepath_version": env!("CARGO_PKG_VERSION"),
        "command": "plan --compare",
        "created_utc": planner::artefacts::utc_timestamp(),
        "scenario": base.name,
        "algorithms": scenarios.iter().map(|p| p.settings.clone()).collect::<Vec<_>>(),
        "runs": args.runs,
        "seeds": (0..args.runs).map(|r| scenarios[0].settings.seed.wrapping_add(r as u64)).collect::<Vec<_>>(),
        "indicators": "HV of range-normalised feasible fronts (union of all fronts per UAV), reference point 1.1; Schott spacing of the normalised fronts",
        "run_log": run_log,
    });
    files.push(Artefact::new(
        "run.json",
        serde_json::to_vec_pretty(&manifest)?,
    ));
    Ok(files)
}

/// Mean and sd, when defined.
type MeanSd = Option<(f64, f64)>;

fn stats(row: &Row) -> (MeanSd, MeanSd, usize) {
    let spacing: Vec<f64> = row.spacing.iter().flatten().copied().collect();
    (mean_sd(&row.hv), mean_sd(&spacing), spacing.len())
}

fn markdown(
    args: &Args,
    base: &uav::scenario::Scenario,
    scenarios: &[ResolvedPlan],
    rows: &[Row],
) -> String {
    let s0 = &scenarios[0].settings;
    let mut s = format!(
        "# Algorithm comparison on scenario \"{}\"\n\n{} runs per algorithm (seeds {}..{}), \
         N = {}, {} per UAV, choice rule {}.\n\
         HV: hypervolume of the range-normalised feasible front (normalised over the union of \
         all fronts of all algorithms for that UAV), reference point 1.1 (higher is better). \
         Spacing: Schott's spacing of the normalised front (lower is more even; undefined \
         below 2 points). Mean ± sample sd over runs.\n\n",
        base.name,
        args.runs,
        s0.seed,
        s0.seed.wrapping_add(args.runs as u64 - 1),
        s0.population,
        match (s0.iterations, s0.evaluations) {
            (_, Some(e)) => format!("{e} evaluations"),
            (Some(t), None) => format!("{t} iterations"),
            (None, None) => "the scenario's budget".into(),
        },
        s0.select,
    );
    s += "| UAV | algorithm | HV | spacing | runs with a feasible front | mean front size |\n";
    s += "|---|---|---|---|---|---|\n";
    for r in rows {
        let (hv, sp, sp_n) = stats(r);
        let pm =
            |v: Option<(f64, f64)>| v.map_or("n/a".into(), |(m, d)| format!("{m:.4} ± {d:.4}"));
        let feasible = r.sizes.iter().filter(|&&n| n > 0).count();
        let mean_size = r.sizes.iter().sum::<usize>() as f64 / r.sizes.len().max(1) as f64;
        let _ = writeln!(
            s,
            "| {} | {} | {} | {}{} | {}/{} | {:.1} |",
            r.uav,
            r.algorithm,
            pm(hv),
            pm(sp),
            if sp_n < r.spacing.len() {
                format!(" ({sp_n} runs)")
            } else {
                String::new()
            },
            feasible,
            r.sizes.len(),
            mean_size
        );
    }
    s
}

fn summary_csv(rows: &[Row]) -> String {
    let mut s = String::from(
        "uav,algorithm,runs,hv_mean,hv_sd,spacing_mean,spacing_sd,spacing_runs,feasible_runs\n",
    );
    for r in rows {
        let (hv, sp, sp_n) = stats(r);
        let f = |v: MeanSd| v.map_or(",".to_string(), |(m, d)| format!("{m},{d}"));
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{}",
            r.uav,
            r.algorithm,
            r.hv.len(),
            f(hv),
            f(sp),
            sp_n,
            r.sizes.iter().filter(|&&n| n > 0).count()
        );
    }
    s
}

fn runs_csv(rows: &[Row], scenarios: &[ResolvedPlan], runs: usize) -> String {
    let mut s = String::from("uav,algorithm,run,seed,hv,spacing,feasible_front_size\n");
    for r in rows {
        let seed0 = scenarios
            .iter()
            .find(|p| p.settings.algorithm == r.algorithm)
            .map_or(0, |p| p.settings.seed);
        for i in 0..runs.min(r.hv.len()) {
            let _ = writeln!(
                s,
                "{},{},{},{},{},{},{}",
                r.uav,
                r.algorithm,
                i + 1,
                seed0.wrapping_add(i as u64),
                r.hv[i],
                r.spacing[i].map_or(String::new(), |v| v.to_string()),
                r.sizes[i]
            );
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_and_sample_sd() {
        let (m, sd) = mean_sd(&[1.0, 2.0, 3.0, 4.0]).unwrap();
        assert_eq!(m, 2.5);
        assert!((sd - (5.0f64 / 3.0).sqrt()).abs() < 1e-15);
        assert_eq!(mean_sd(&[7.0]), Some((7.0, 0.0)));
        assert_eq!(mean_sd(&[]), None);
    }
}
