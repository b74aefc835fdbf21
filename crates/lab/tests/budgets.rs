//! Issue 13, item 5: campaign budgets are evaluation counts. `paper` is
//! exactly 5,100 evaluations and `cec2009` exactly 300,000 for every
//! algorithm of the registry, and each algorithm may take its own
//! population for a budget (`lab::budget::POPULATIONS`).

use std::sync::Mutex;

use lab::campaign::{AlgorithmSetup, CampaignSpec};
use lab::{Budget, Campaign, Shard};
use moo::algorithms::random_search::RandomSearch;
use moo::algorithms::registry::{by_name, lookup, names, AlgorithmOptions};
use moo::Algorithm;

fn registry(name: &str, setup: &AlgorithmSetup) -> Result<Box<dyn Algorithm>, String> {
    let options = AlgorithmOptions {
        population: setup.population,
        archive_capacity: Some(setup.archive_capacity),
        ..AlgorithmOptions::default()
    };
    by_name(name, &options).map_err(|e| e.to_string())
}

fn multi_objective_names() -> Vec<String> {
    // Single-objective algorithms (`js`) do not run multi-objective benchmarks.
    names()
        .into_iter()
        .filter(|n| lookup(n).is_ok_and(|d| !d.is_single_objective()))
        .map(|n| n.to_string())
        .collect()
}

fn evaluations_of(c: &Campaign<'_>) -> Vec<(String, String, usize)> {
    c.records()
        .unwrap()
        .into_iter()
        .map(|r| (r.algorithm, r.problem, r.evaluations))
        .collect()
}

#[test]
fn paper_budget_is_exactly_5100_evaluations_for_every_algorithm() {
    let dir = tempfile::tempdir().unwrap();
    let spec = CampaignSpec {
        problems: vec!["UF1".into(), "UF8".into()],
        algorithms: multi_objective_names(),
        runs: 1,
        budget: Budget::Paper,
        base_seed: 1,
        uav: Default::default(),
    };
    let c = Campaign::new(spec, dir.path(), 2, Shard::ALL, &registry).unwrap();
    c.run(&|_| {}).unwrap();
    let records = evaluations_of(&c);
    assert_eq!(records.len(), 2 * multi_objective_names().len());
    for (a, p, e) in records {
        assert_eq!(e, 5_100, "{a} on {p}");
    }
}

#[test]
fn cec2009_budget_is_exactly_300000_evaluations() {
    let dir = tempfile::tempdir().unwrap();
    let spec = CampaignSpec {
        problems: vec!["UF2".into()],
        algorithms: vec!["nsga3".into(), "random-search".into(), "pvde-mojs".into()],
        runs: 1,
        budget: Budget::Cec2009,
        base_seed: 1,
        uav: Default::default(),
    };
    let c = Campaign::new(spec, dir.path(), 2, Shard::ALL, &registry).unwrap();
    c.run(&|_| {}).unwrap();
    for (a, p, e) in evaluations_of(&c) {
        assert_eq!(e, 300_000, "{a} on {p}");
    }
}

#[test]
fn each_algorithm_gets_the_population_of_its_budget() {
    let seen: Mutex<Vec<(String, usize, usize)>> = Mutex::new(Vec::new());
    let factory = |name: &str, setup: &AlgorithmSetup| -> Result<Box<dyn Algorithm>, String> {
        seen.lock()
            .unwrap()
            .push((name.to_string(), setup.n_obj, setup.population));
        Ok(Box::new(RandomSearch::new(setup.population)) as Box<dyn Algorithm>)
    };
    for (budget, dra2, dra3) in [(Budget::Cec2009, 600, 1000), (Budget::Paper, 100, 100)] {
        seen.lock().unwrap().clear();
        let spec = CampaignSpec {
            problems: vec!["UF1".into(), "UF8".into()],
            algorithms: vec!["moead-dra".into(), "nsga2".into()],
            runs: 1,
            budget,
            base_seed: 1,
            uav: Default::default(),
        };
        let dir = tempfile::tempdir().unwrap();
        Campaign::new(spec, dir.path(), 1, Shard::ALL, &factory).unwrap();
        let got = seen.lock().unwrap().clone();
        assert_eq!(
            got,
            vec![
                ("moead-dra".to_string(), 2, dra2),
                ("nsga2".to_string(), 2, 100),
                ("moead-dra".to_string(), 3, dra3),
                ("nsga2".to_string(), 3, 100),
            ],
            "{budget:?}"
        );
    }
}
