//! Refinement strategies compared on the same chosen members (issue #14's SPSO goal;
//! `docs/results-uav.md`, "Refinement, node moves"). A benchmark, not a timed test.
//!
//! For each run seed the scenario's first UAV is planned once **without** refinement
//! (`planner::fleet::plan_fleet`, weighted choice); then every `--strategy` refines that same
//! chosen member with the budget `plan` would give it (`--share` of the run's evaluations,
//! default 5 %) through `uav::refine::refine_with`. Printed per strategy: the median, best and
//! worst refined scalar cost (SPSO's cost on the parity model when feasible) over each seed
//! group, and the number of feasible results.
//!
//! ```text
//! cargo run --release -p planner --example refine_lab -- --scenario spso --dem DEM \
//!     --algorithm js --evaluations 100500 --seeds 1-10,11-20 \
//!     --strategy compass:0.05 --strategy nodes:1.0:0.1:0.05
//! ```
//! A strategy is `compass:STEP` or `nodes:NODE_SHARE:COMPASS_STEP_FACTOR:STEP`.

use pareto::decision::DecisionRule;
use planner::fleet::{algorithm_for, choose_by_rule, plan_fleet, FleetOptions, RefineOptions};
use uav::refine::{refine_with, Strategy};
use uav::scenario::{LoadOptions, OptimizerBudget, Scenario};

fn parse_range(s: &str) -> Result<Vec<u64>, String> {
    let (a, b) = s.split_once('-').unwrap_or((s, s));
    let a: u64 = a.parse().map_err(|e| format!("--seeds {s}: {e}"))?;
    let b: u64 = b.parse().map_err(|e| format!("--seeds {s}: {e}"))?;
    Ok((a..=b).collect())
}

fn parse_strategy(s: &str) -> Result<(Strategy, f64), String> {
    let parts: Vec<&str> = s.split(':').collect();
    let num = |i: usize| -> Result<f64, String> {
        parts
            .get(i)
            .ok_or_else(|| format!("--strategy {s}: missing field {i}"))?
            .parse::<f64>()
            .map_err(|e| format!("--strategy {s}: {e}"))
    };
    match parts[0] {
        "compass" => Ok((Strategy::Compass, num(1)?)),
        "nodes" => Ok((
            Strategy::Nodes {
                node_share: num(1)?,
                compass_step_factor: num(2)?,
            },
            num(3)?,
        )),
        other => Err(format!("--strategy {other}: expected compass or nodes")),
    }
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn main() -> Result<(), String> {
    let mut scenario = "spso".to_string();
    let mut dem = None;
    let mut algorithm = None;
    let mut evaluations = None;
    let mut groups: Vec<Vec<u64>> = Vec::new();
    let mut strategies = Vec::new();
    let mut share = 0.05;
    let mut threads = 2;
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let v = it
            .next()
            .ok_or_else(|| format!("{flag}: expected a value"))?;
        match flag.as_str() {
            "--scenario" => scenario = v,
            "--dem" => dem = Some(v),
            "--algorithm" => algorithm = Some(v),
            "--evaluations" => evaluations = Some(v.parse::<usize>().map_err(|e| e.to_string())?),
            "--seeds" => {
                for g in v.split(',') {
                    groups.push(parse_range(g)?);
                }
            }
            "--strategy" => strategies.push((v.clone(), parse_strategy(&v)?)),
            "--share" => share = v.parse().map_err(|e| format!("--share: {e}"))?,
            "--threads" => threads = v.parse().map_err(|e| format!("--threads: {e}"))?,
            _ => return Err(format!("unknown argument {flag}")),
        }
    }
    if groups.is_empty() {
        groups.push((1..=10).collect());
    }
    let mut options = LoadOptions::default();
    if let Some(d) = &dem {
        options = options.with_dem(std::path::PathBuf::from(d));
    }
    let mut s = Scenario::resolve_with(&scenario, &options).map_err(|e| e.to_string())?;
    if let Some(a) = algorithm {
        s.optimizer.algorithm = a;
    }
    if let Some(e) = evaluations {
        s.optimizer.budget = OptimizerBudget::Evaluations(e);
    }
    s.uavs.truncate(1);
    // Every group's chosen members, planned once without refinement.
    let mut runs = Vec::new();
    for g in &groups {
        let mut v = Vec::new();
        for &seed in g {
            let o = FleetOptions {
                seed,
                threads: Some(threads),
                refine: None,
                ..FleetOptions::from_scenario(&s)
            };
            let mut plan = plan_fleet(
                &s,
                |_, _| algorithm_for(&s),
                choose_by_rule(DecisionRule::Weighted),
                &o,
                &mut [],
            )
            .map_err(|e| e.to_string())?;
            let u = plan.uavs.remove(0);
            let budget = RefineOptions::with_share(share).budget(u.run.evaluations);
            let e = u.problem.evaluate_detailed(&u.chosen.x);
            eprintln!(
                "seed {seed}: chosen violation {} cost {:.4}, refinement budget {budget}",
                e.violation, e.scalar_cost
            );
            v.push((u.problem, u.chosen.x, budget));
        }
        runs.push(v);
    }
    println!("| strategy | seeds | median | best | worst | feasible | mean evaluations |");
    println!("|---|---|---|---|---|---|---|");
    for (name, (strategy, step)) in &strategies {
        for (g, v) in groups.iter().zip(&runs) {
            let mut costs = Vec::new();
            let (mut feasible, mut evals) = (0, 0usize);
            let t = std::time::Instant::now();
            for (problem, x, budget) in v {
                let r = refine_with(problem, x, *budget, *step, *strategy);
                assert!(moo::Problem::bounds(problem).contains(&r.x));
                evals += r.evaluations;
                if r.after.0 == 0.0 {
                    feasible += 1;
                }
                costs.push(r.after.1);
            }
            let lo = costs.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = costs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            println!(
                "| {name} | {}-{} | {:.4} | {lo:.4} | {hi:.4} | {feasible}/{} | {} ({:.2} s) |",
                g[0],
                g[g.len() - 1],
                median(&mut costs),
                v.len(),
                evals / v.len().max(1),
                t.elapsed().as_secs_f64()
            );
        }
    }
    Ok(())
}
