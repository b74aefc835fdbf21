//! Wall time of graph seeding (Theta* + encoding) against a whole default plan, per UAV
//! (issue 14 goal "seeding costs under 10 % of a default plan").
//!
//! `cargo run --release -p planner --example seed_timing -- SCENARIO [DEM] [SEEDS]`

use std::time::Instant;

use planner::fleet::{algorithm_for, choose_by_rule, plan_fleet, FleetOptions};
use uav::scenario::{LoadOptions, Scenario};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().map(String::as_str).unwrap_or("default");
    let mut options = LoadOptions::default();
    if let Some(dem) = args.get(1).filter(|a| !a.is_empty()) {
        options = options.with_dem(std::path::PathBuf::from(dem));
    }
    let seeds: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(3);
    let s = Scenario::resolve_with(name, &options).expect("scenario");
    if std::env::var_os("SEED_DIAG").is_some() {
        for u in &s.uavs {
            let p = uav::scenario::report::problem_for(&s, u).unwrap();
            let t = Instant::now();
            let paths = uav::seeding::graph_paths(&p, uav::seeding::MAX_GRAPH_PATHS).unwrap();
            let tg = t.elapsed().as_secs_f64();
            let t = Instant::now();
            let (seeds, rep) = uav::seeding::seeds_for(&p, uav::SeedingMode::Graph);
            let ts = t.elapsed().as_secs_f64();
            eprintln!(
                "{}: graph {tg:.4} s, seeds_for {ts:.4} s, {} paths, {rep:?}",
                u.id,
                paths.len()
            );
            for x in &seeds {
                let e = p.evaluate_detailed(x);
                eprintln!(
                    "  violation {:.4} {:?} F {:?}",
                    e.violation,
                    e.breakdown
                        .groups
                        .iter()
                        .filter(|g| g.amount > 0.0)
                        .map(|g| (&g.name, g.amount))
                        .collect::<Vec<_>>(),
                    e.objectives
                );
            }
        }
        return;
    }
    println!("scenario,run_seed,uav,seeding_s,plan_s,share_pct,seeded,graph_paths,kept,feasible");
    for seed in 1..=seeds {
        let fleet = FleetOptions {
            seed,
            ..FleetOptions::from_scenario(&s)
        };
        let t = Instant::now();
        let plan = plan_fleet(
            &s,
            |_, _| algorithm_for(&s),
            choose_by_rule(pareto::decision::DecisionRule::Weighted),
            &fleet,
            &mut [],
        )
        .expect("plan");
        let total = t.elapsed().as_secs_f64();
        for u in &plan.uavs {
            let r = u.seeding.clone().unwrap_or_default();
            let run_s = u.run.elapsed.as_secs_f64();
            println!(
                "{name},{seed},{},{:.4},{:.3},{:.2},{},{},{},{}",
                u.uav_id,
                u.run.seeding_elapsed.as_secs_f64(),
                run_s,
                100.0 * u.run.seeding_elapsed.as_secs_f64() / run_s,
                u.run.seeded,
                r.graph_paths,
                r.kept,
                u.evaluation.is_feasible()
            );
        }
        eprintln!("fleet plan {total:.2} s");
    }
}
