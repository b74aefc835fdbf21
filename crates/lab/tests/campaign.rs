//! Campaign behaviour: files per run, resumption, sharding, summaries.

use lab::campaign::{AlgorithmSetup, CampaignSpec};
use lab::{Budget, Campaign, Shard};
use moo::algorithms::random_search::RandomSearch;
use moo::Algorithm;

fn factory(name: &str, setup: &AlgorithmSetup) -> Result<Box<dyn Algorithm>, String> {
    match name {
        "random-a" | "random-b" => Ok(Box::new(RandomSearch::new(setup.population / 10))),
        _ => Err("random-a, random-b".into()),
    }
}

fn spec() -> CampaignSpec {
    CampaignSpec {
        problems: vec!["ZDT1".into(), "UF8".into()],
        algorithms: vec!["random-a".into(), "random-b".into()],
        runs: 3,
        budget: Budget::Evaluations(200),
        base_seed: 42,
        uav: Default::default(),
    }
}

fn without_seconds(csv: &str) -> Vec<String> {
    csv.lines()
        .filter(|l| !l.contains(",seconds,"))
        .map(String::from)
        .collect()
}

#[test]
fn runs_write_files_and_resume_without_recomputing() {
    let dir = tempfile::tempdir().unwrap();
    let c = Campaign::new(spec(), dir.path(), 2, Shard::ALL, &factory).unwrap();
    assert_eq!(c.keys().len(), 12);
    let out = c.run(&|_| {}).unwrap();
    assert_eq!((out.computed, out.skipped), (12, 0));
    for a in ["random-a", "random-b"] {
        for p in ["ZDT1", "UF8"] {
            for r in 0..3 {
                let d = dir.path().join("data").join(a).join(p);
                let fun = std::fs::read_to_string(d.join(format!("FUN{r}.csv"))).unwrap();
                let var = std::fs::read_to_string(d.join(format!("VAR{r}.csv"))).unwrap();
                assert_eq!(fun.lines().count(), var.lines().count());
                let cols = if p == "UF8" { 3 } else { 2 };
                assert!(fun.lines().all(|l| l.split(',').count() == cols));
                assert!(d.join(format!("RUN{r}.json")).exists());
            }
        }
    }
    let records = c.records().unwrap();
    assert_eq!(records.len(), 12);
    // same problem and run → same seed for every algorithm; different runs differ
    assert_eq!(records[0].seed, records[3].seed);
    assert_ne!(records[0].seed, records[1].seed);
    assert!(records
        .iter()
        .all(|r| r.evaluations == 200 && r.igd.unwrap() > 0.0 && r.hv.unwrap() >= 0.0));
    let again = c.run(&|_| panic!("nothing should be recomputed")).unwrap();
    assert_eq!((again.computed, again.skipped), (0, 12));
    // a deleted record is recomputed, bit for bit the same
    let key = &c.keys()[5];
    let before = c.read_record(key).unwrap().unwrap();
    std::fs::remove_file(c.record_path(key)).unwrap();
    let third = c.run(&|_| {}).unwrap();
    assert_eq!(third.computed, 1);
    let after = c.read_record(key).unwrap().unwrap();
    assert_eq!(
        (before.igd, before.hv, before.seed),
        (after.igd, after.hv, after.seed)
    );
}

#[test]
fn shards_partition_the_campaign_and_merge_to_the_same_summary() {
    let whole = tempfile::tempdir().unwrap();
    let c = Campaign::new(spec(), whole.path(), 1, Shard::ALL, &factory).unwrap();
    c.run(&|_| {}).unwrap();
    let full = lab::report::summary_csv(&c.records().unwrap());

    let parts = tempfile::tempdir().unwrap();
    let mut seen = 0;
    for i in 1..=3 {
        let shard = Shard::parse(&format!("{i}/3")).unwrap();
        let s = Campaign::new(spec(), parts.path(), 1, shard, &factory).unwrap();
        seen += s.shard_keys().len();
        assert_eq!(s.run(&|_| {}).unwrap().computed, 4);
    }
    assert_eq!(seen, 12);
    let merged = Campaign::new(spec(), parts.path(), 1, Shard::ALL, &factory).unwrap();
    assert_eq!(merged.run(&|_| {}).unwrap().computed, 0);
    let summary = lab::report::summary_csv(&merged.records().unwrap());
    assert_eq!(without_seconds(&full), without_seconds(&summary));
    lab::report::write_report(parts.path(), merged.spec(), &merged.records().unwrap()).unwrap();
    let md = std::fs::read_to_string(parts.path().join("tables.md")).unwrap();
    assert!(md.contains("## IGD (lower is better)"));
    assert!(md.contains("| ZDT1 |"));
}

#[test]
fn bad_settings_are_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    for bad in ["0/3", "4/3", "x", "1/0"] {
        assert!(Shard::parse(bad).is_err(), "{bad}");
    }
    let mut s = spec();
    s.algorithms.push("nope".into());
    let e = Campaign::new(s, dir.path(), 1, Shard::ALL, &factory).unwrap_err();
    assert!(e.to_string().contains("unknown algorithm \"nope\""), "{e}");
    let mut s = spec();
    s.problems.push("UF99".into());
    assert!(Campaign::new(s, dir.path(), 1, Shard::ALL, &factory).is_err());
    // a folder holding another campaign is refused
    let c = Campaign::new(spec(), dir.path(), 1, Shard::ALL, &factory).unwrap();
    c.run(&|_| {}).unwrap();
    let mut other = spec();
    other.runs = 4;
    let c2 = Campaign::new(other, dir.path(), 1, Shard::ALL, &factory).unwrap();
    let e = c2.run(&|_| {}).unwrap_err();
    assert!(e.to_string().contains("different settings"), "{e}");
    // A readable one-line difference, not a Debug dump of both settings.
    let m = e.to_string();
    let stored = spec().runs;
    assert!(
        m.contains(&format!("(runs: stored {stored}, requested 4)")),
        "{m}"
    );
    assert!(!m.contains("CampaignSpec") && !m.contains('\n'), "{m}");
}

fn failing_factory(name: &str, setup: &AlgorithmSetup) -> Result<Box<dyn Algorithm>, String> {
    use moo::algorithms::jellyfish::{JellyfishParams, JellyfishSearch};
    match name {
        // single-objective JS refuses the 2- and 3-objective problems at run time
        "fails" => Ok(Box::new(
            JellyfishSearch::new(JellyfishParams {
                population_size: setup.population / 10,
                ..JellyfishParams::default()
            })
            .map_err(|e| e.to_string())?,
        )),
        other => factory(other, setup),
    }
}

#[test]
fn runs_go_in_campaign_order_and_stop_at_the_first_failure() {
    let dir = tempfile::tempdir().unwrap();
    let c = Campaign::new(spec(), dir.path(), 1, Shard::ALL, &factory).unwrap();
    let seen = std::sync::Mutex::new(Vec::new());
    c.run(&|p| seen.lock().unwrap().push(p.record.clone()))
        .unwrap();
    let order: Vec<(String, String, usize)> = seen
        .into_inner()
        .unwrap()
        .into_iter()
        .map(|r| (r.problem, r.algorithm, r.run))
        .collect();
    let keys: Vec<(String, String, usize)> = c
        .keys()
        .into_iter()
        .map(|k| (k.problem, k.algorithm, k.run))
        .collect();
    assert_eq!(order, keys);

    let dir = tempfile::tempdir().unwrap();
    let mut s = spec();
    s.algorithms = vec!["random-a".into(), "fails".into()];
    let c = Campaign::new(s, dir.path(), 1, Shard::ALL, &failing_factory).unwrap();
    let e = c.run(&|_| {}).unwrap_err();
    assert!(e.to_string().contains("fails on ZDT1"), "{e}");
    // the three runs before the failure are on disk, nothing after it was started
    let done: Vec<bool> = c
        .keys()
        .iter()
        .map(|k| c.read_record(k).unwrap().is_some())
        .collect();
    assert_eq!(
        done,
        [true, true, true, false, false, false, false, false, false, false, false, false]
    );
}

#[test]
fn oversized_campaigns_are_refused_before_the_run_list_is_built() {
    let dir = tempfile::tempdir().unwrap();
    let huge = CampaignSpec {
        runs: 1_000_000_000,
        ..spec()
    };
    let e = Campaign::new(huge.clone(), dir.path(), 2, Shard::ALL, &factory)
        .unwrap_err()
        .to_string();
    assert!(e.contains("--runs") && e.contains("1000000000"), "{e}");
    assert!(
        e.contains("at most 10000 runs") && e.contains("`runs`"),
        "{e}"
    );
    let many_objectives = CampaignSpec {
        problems: vec!["DTLZ2:1000000000".into()],
        ..spec()
    };
    let e = Campaign::new(many_objectives, dir.path(), 2, Shard::ALL, &factory)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("n_obj = 1000000000 exceeds the limit of 100"),
        "{e}"
    );
    // Raised limits accept a campaign the defaults refuse (the run list is built lazily
    // enough that 20,000 keys are cheap).
    let raised = lab::CampaignLimits {
        max_runs: 20_000,
        ..lab::CampaignLimits::default()
    };
    let wide = CampaignSpec {
        runs: 20_000,
        ..spec()
    };
    assert!(Campaign::new(wide.clone(), dir.path(), 2, Shard::ALL, &factory).is_err());
    let c = Campaign::with_limits(wide, dir.path(), 2, Shard::ALL, &factory, raised).unwrap();
    assert_eq!(c.keys().len(), 80_000);
}

#[test]
fn a_name_given_twice_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let twice = CampaignSpec {
        problems: vec!["ZDT1".into(), "UF8".into(), "zdt1".into()],
        ..spec()
    };
    let e = Campaign::new(twice, dir.path(), 2, Shard::ALL, &factory)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("--problems") && e.contains("ZDT1 and zdt1"),
        "{e}"
    );
    assert!(e.contains("each name once"), "{e}");
    let twice = CampaignSpec {
        algorithms: vec!["random-a".into(), "random-a".into()],
        ..spec()
    };
    let e = Campaign::new(twice, dir.path(), 2, Shard::ALL, &factory)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("--algorithms") && e.contains("random-a and random-a"),
        "{e}"
    );
}
