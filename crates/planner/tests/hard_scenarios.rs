//! Issue #14's hard bundled scenarios (`fire-line-gap`, `many-threats`, `valley-corridor`; spec `uav-model.md`
//! §8): the direct line crosses the fire, and the default seeded `plan` still flies a feasible
//! path; unseeded, the same budget may not (that is what makes them hard; measured in
//! `docs/results-uav.md`, not asserted here).

use uav::scenario::{LoadOptions, Scenario};
use uav::SeedingMode;

const HARD: [&str; 3] = ["fire-line-gap", "many-threats", "valley-corridor"];

#[test]
fn the_direct_line_of_every_hard_scenario_crosses_a_threat() {
    for name in HARD {
        let s = Scenario::resolve_with(name, &LoadOptions::default()).unwrap();
        for u in &s.uavs {
            let problem = uav::scenario::report::problem_for(&s, u).unwrap();
            let (seeds, _) = uav::seeding::seeds_for(&problem, SeedingMode::Line);
            assert_eq!(seeds.len(), 1, "{name} {}", u.id);
            let e = problem.evaluate_detailed(&seeds[0]);
            let threat = e.breakdown.get("threat").map_or(0.0, |g| g.amount);
            assert!(
                threat > 0.0,
                "{name} {}: the direct line must cross the fire",
                u.id
            );
        }
    }
}

#[test]
fn the_default_seeded_plan_finds_a_feasible_path_on_every_hard_scenario() {
    for name in HARD {
        for seed in [1, 2] {
            let mut request = planner::PlanRequest::new(name);
            request.seed = Some(seed);
            let resolved = request.resolve().unwrap();
            assert_eq!(resolved.scenario.optimizer.seeding, SeedingMode::Graph);
            let outcome = resolved.run(&mut planner::NoObserver).unwrap();
            for u in &outcome.uavs {
                assert!(
                    u.is_feasible(),
                    "{name} seed {seed} {}: chosen violation {}",
                    u.id,
                    u.chosen_evaluation().violation
                );
            }
        }
    }
}
