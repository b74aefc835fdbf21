//! Campaigns over UAV path problems (issue #13 item 6): problems built once, HV against the
//! union of every run's feasible points, resume, shards, references written next to the
//! campaign, clear errors for bad names and budgets.

use lab::campaign::{dir_name, AlgorithmSetup, CampaignSpec};
use lab::uav_problem::UavOptions;
use lab::{Budget, Campaign, LabError, Shard};
use moo::algorithms::registry::{by_name, AlgorithmOptions};
use moo::Algorithm;

fn factory(name: &str, setup: &AlgorithmSetup) -> Result<Box<dyn Algorithm>, String> {
    let options = AlgorithmOptions {
        population: setup.population,
        archive_capacity: Some(setup.archive_capacity),
        leader_weights: setup.leader_weights.clone(),
        ..AlgorithmOptions::default()
    };
    by_name(name, &options).map_err(|e| e.to_string())
}

fn spec(problems: &[&str], seeding: &str) -> CampaignSpec {
    CampaignSpec {
        problems: problems.iter().map(|p| p.to_string()).collect(),
        algorithms: vec!["nsga2".into(), "mopso".into()],
        runs: 2,
        budget: Budget::Evaluations(200),
        base_seed: 7,
        uav: UavOptions {
            dem: None,
            seeding: Some(seeding.into()),
        },
    }
}

#[test]
fn uav_campaign_normalises_hv_over_all_runs_and_resumes() {
    let dir = tempfile::tempdir().unwrap();
    let problems = ["uav:default/uav1", "uav:default:uav2"];
    let campaign = Campaign::new(
        spec(&problems, "graph"),
        dir.path(),
        2,
        Shard::ALL,
        &factory,
    )
    .unwrap();
    let outcome = campaign.run(&|_| {}).unwrap();
    assert_eq!(outcome.computed, 8);
    let records = campaign.records_with_references().unwrap();
    assert_eq!(records.len(), 8);
    for r in &records {
        assert_eq!(r.evaluations, 200);
        assert_eq!(r.igd, None, "UAV problems have no analytic front");
        let hv = r.hv.expect("HV filled in against the union reference");
        assert!((0.0..=1.1f64.powi(5)).contains(&hv), "{hv}");
        let feasible = r.feasible_points.unwrap();
        assert!(feasible <= r.points);
        assert_eq!(
            hv == 0.0,
            feasible == 0,
            "HV 0 exactly when no point is feasible"
        );
        let cell = dir
            .path()
            .join("data")
            .join(&r.algorithm)
            .join(dir_name(&r.problem));
        assert!(cell.join(format!("CV{}.csv", r.run)).is_file());
    }
    // graph seeds are feasible on `default`: some run keeps a feasible point
    assert!(records.iter().any(|r| r.hv.unwrap() > 0.0));
    for p in problems {
        let json = dir
            .path()
            .join("reference")
            .join(format!("{}.json", dir_name(p)));
        let text = std::fs::read_to_string(&json).unwrap();
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(v["runs"], 4);
        assert_eq!(v["ideal"].as_array().map(Vec::len), Some(5));
    }
    // resume: nothing recomputed, same records
    let again = Campaign::new(
        spec(&problems, "graph"),
        dir.path(),
        1,
        Shard::ALL,
        &factory,
    )
    .unwrap();
    let outcome = again.run(&|_| {}).unwrap();
    assert_eq!((outcome.computed, outcome.skipped), (0, 8));
    assert_eq!(again.records_with_references().unwrap(), records);
    // an external front (a peer run elsewhere) joins the reference and the tables
    let p = "uav:default/uav1";
    let from = dir.path().join("data/nsga2").join(dir_name(p));
    let to = dir.path().join("data/peer").join(dir_name(p));
    std::fs::create_dir_all(&to).unwrap();
    for f in ["FUN0.csv", "CV0.csv"] {
        std::fs::copy(from.join(f), to.join(f)).unwrap();
    }
    let run = std::fs::read_to_string(from.join("RUN0.json"))
        .unwrap()
        .replace("\"nsga2\"", "\"peer\"");
    std::fs::write(to.join("RUN0.json"), run).unwrap();
    assert_eq!(again.external_algorithms().unwrap(), ["peer"]);
    let with_peer = again.records_with_references().unwrap();
    assert_eq!(with_peer.len(), 9);
    let peer = with_peer.iter().find(|r| r.algorithm == "peer").unwrap();
    let twin = with_peer
        .iter()
        .find(|r| r.algorithm == "nsga2" && r.problem == p && r.run == 0)
        .unwrap();
    assert_eq!(
        peer.hv, twin.hv,
        "the same front scores the same against one reference"
    );
    let spec_all = again.spec_with_external().unwrap();
    assert_eq!(spec_all.algorithms, ["nsga2", "mopso", "peer"]);
    lab::report::write_report(dir.path(), &spec_all, &with_peer).unwrap();
    let tables = std::fs::read_to_string(dir.path().join("tables.md")).unwrap();
    assert!(tables.contains("## HV: median [Q1, Q3]"), "{tables}");
    assert!(tables.contains("| uav:default/uav1 |"), "{tables}");
    assert!(tables.contains(" peer |"), "{tables}");
}

#[test]
fn shards_of_a_uav_campaign_give_the_same_bits_as_one_run() {
    let one = tempfile::tempdir().unwrap();
    let split = tempfile::tempdir().unwrap();
    let problems = ["uav:default/uav1"];
    let whole =
        Campaign::new(spec(&problems, "none"), one.path(), 1, Shard::ALL, &factory).unwrap();
    whole.run(&|_| {}).unwrap();
    for i in 1..=2 {
        let shard = Shard { index: i, count: 2 };
        Campaign::new(spec(&problems, "none"), split.path(), 1, shard, &factory)
            .unwrap()
            .run(&|_| {})
            .unwrap();
    }
    let merged = Campaign::new(
        spec(&problems, "none"),
        split.path(),
        1,
        Shard::ALL,
        &factory,
    )
    .unwrap();
    let strip = |mut rs: Vec<lab::RunRecord>| {
        for r in &mut rs {
            r.seconds = 0.0;
        }
        rs
    };
    assert_eq!(
        strip(whole.records_with_references().unwrap()),
        strip(merged.records_with_references().unwrap())
    );
}

#[test]
fn bad_uav_names_and_budgets_are_errors_naming_them() {
    let dir = tempfile::tempdir().unwrap();
    let e = Campaign::new(
        spec(&["uav:default"], "none"),
        dir.path(),
        1,
        Shard::ALL,
        &factory,
    )
    .unwrap_err();
    assert!(e.to_string().contains("uav:SCENARIO/UAV"), "{e}");
    let e = Campaign::new(
        spec(&["uav:default/uav9"], "none"),
        dir.path(),
        1,
        Shard::ALL,
        &factory,
    )
    .unwrap_err();
    assert!(matches!(e, LabError::Problem { .. }), "{e}");
    assert!(e.to_string().contains("uav9"), "{e}");
    let e = Campaign::new(
        spec(&["uav:no-such/uav1"], "none"),
        dir.path(),
        1,
        Shard::ALL,
        &factory,
    )
    .unwrap_err();
    assert!(e.to_string().contains("no-such"), "{e}");
    let e = Campaign::new(
        spec(&["uav:default/uav1"], "sideways"),
        dir.path(),
        1,
        Shard::ALL,
        &factory,
    )
    .unwrap_err();
    assert!(e.to_string().contains("--seeding"), "{e}");
    let mut s = spec(&["UF1"], "none");
    s.budget = Budget::Scenario;
    let e = Campaign::new(s, dir.path(), 1, Shard::ALL, &factory).unwrap_err();
    assert!(e.to_string().contains("--budget = scenario"), "{e}");
}

#[test]
fn scenario_budget_takes_the_scenarios_population_and_budget() {
    let dir = tempfile::tempdir().unwrap();
    let mut s = spec(&["uav:default/uav1"], "none");
    s.budget = Budget::Scenario;
    s.runs = 1;
    s.algorithms = vec!["nsga2".into()];
    let campaign = Campaign::new(s, dir.path(), 1, Shard::ALL, &factory).unwrap();
    campaign.run(&|_| {}).unwrap();
    let r = &campaign.records().unwrap()[0];
    // default.toml: population 100 for 50 iterations (the campaign's own 200 evaluations do
    // not apply): NSGA-II evaluates N per iteration after its initial N.
    assert_eq!(r.evaluations, 100 + 50 * 100);
}

#[test]
fn compare_on_scenario_is_a_campaign_over_every_uav() {
    let dir = tempfile::tempdir().unwrap();
    let comparison = lab::compare::Comparison {
        scenario: "default".into(),
        algorithms: vec!["mopso".into(), "nsga2".into()],
        runs: 2,
        budget: Budget::Evaluations(150),
        base_seed: 3,
        uav: UavOptions {
            dem: None,
            seeding: Some("graph".into()),
        },
    };
    let (outcome, records) =
        lab::compare::compare_on_scenario(&comparison, dir.path(), 2, None, &|_| {}).unwrap();
    assert_eq!(outcome.computed, 2 * 2 * 2);
    assert_eq!(records.len(), 8);
    assert!(records
        .iter()
        .all(|r| r.hv.is_some() && r.evaluations == 150));
    let problems: std::collections::BTreeSet<&str> =
        records.iter().map(|r| r.problem.as_str()).collect();
    assert_eq!(
        problems.into_iter().collect::<Vec<_>>(),
        ["uav:default/uav1", "uav:default/uav2"]
    );
    let tables = std::fs::read_to_string(dir.path().join("tables.md")).unwrap();
    assert!(tables.contains("baseline"), "{tables}");
    // resumable like any campaign
    let (again, _) =
        lab::compare::compare_on_scenario(&comparison, dir.path(), 1, None, &|_| {}).unwrap();
    assert_eq!((again.computed, again.skipped), (0, 8));
    let e = lab::compare::compare_on_scenario(
        &lab::compare::Comparison {
            algorithms: vec!["nsga9".into()],
            ..comparison
        },
        tempfile::tempdir().unwrap().path(),
        1,
        None,
        &|_| {},
    )
    .unwrap_err();
    assert!(e.to_string().contains("nsga9"), "{e}");
}
