//! Issue 14, item 2: a seeded fleet plan flies a feasible path for every UAV of the bundled
//! `default` scenario (whose fire front blocks every direct line), and `seeding = "none"`
//! reproduces the unseeded run bit for bit. (Moved from `crates/uav/tests/seeding.rs` with the
//! fleet, issue #12 item 1.)

use moo::Problem;
use planner::fleet::{algorithm_for, choose_by_rule, plan_fleet, FleetOptions};
use uav::scenario::report::problem_for;
use uav::scenario::{LoadOptions, Scenario};
use uav::SeedingMode;

fn plan(s: &Scenario, seed: u64, evaluations: usize) -> planner::fleet::FleetPlan {
    let options = FleetOptions {
        seed,
        threads: Some(2),
        termination: moo::Termination::MaxEvaluations(evaluations),
        ..FleetOptions::from_scenario(s)
    };
    plan_fleet(
        s,
        |_, _| algorithm_for(s),
        choose_by_rule(pareto::decision::DecisionRule::Weighted),
        &options,
        &mut [],
    )
    .unwrap()
}

#[test]
fn a_seeded_plan_flies_a_feasible_path_for_every_uav() {
    let s = Scenario::bundled_with("default", &LoadOptions::default()).unwrap();
    for seed in [1, 2, 3] {
        let p = plan(&s, seed, 1500);
        for u in &p.uavs {
            assert!(u.run.seeded >= 2, "{}: {}", u.uav_id, u.run.seeded);
            assert!(
                u.evaluation.is_feasible(),
                "seed {seed} {}: {:?}",
                u.uav_id,
                u.evaluation.breakdown
            );
        }
    }
}

#[test]
fn seeding_none_reproduces_the_unseeded_run_bit_for_bit() {
    let mut s = Scenario::bundled_with("default", &LoadOptions::default()).unwrap();
    s.optimizer.seeding = SeedingMode::None;
    let a = plan(&s, 4, 600);
    // The unseeded reference: the first UAV's problem as it was before seeding existed (no
    // `with_seeding`), run by the executor directly with the fleet's seed for that UAV.
    let u = &s.uavs[0];
    let p = problem_for(&s, u).unwrap();
    assert!(p.seeds().is_empty());
    let reference = moo::Executor::new(&p, algorithm_for(&s).unwrap())
        .seed(planner::fleet::uav_seed(4, 0))
        .termination(moo::Termination::MaxEvaluations(600))
        .threads(Some(1))
        .run()
        .unwrap();
    let bits = |r: &moo::RunResult| -> Vec<u64> {
        r.pareto_set
            .iter()
            .flat_map(|m| m.x.iter().chain(&m.objectives).map(|v| v.to_bits()))
            .collect()
    };
    assert_eq!(a.uavs[0].run.seeded, 0);
    assert_eq!(bits(&a.uavs[0].run), bits(&reference));
    // And graph seeding does change the run.
    s.optimizer.seeding = SeedingMode::Graph;
    let b = plan(&s, 4, 600);
    assert_ne!(bits(&b.uavs[0].run), bits(&reference));
}
