//! The planner library end to end (issue #12 item 1): requests resolve with the scenario's
//! defaults and refuse bad values naming the flag; a run reports every UAV's progress to the
//! observer in priority order; the same seed gives the same files whatever the thread count;
//! artefacts are written atomically; a plan folder reads back into the earlier UAVs' paths.

use std::path::Path;

use moo::observer::Progress;
use moo::RunResult;
use planner::{Figures, NoObserver, PlanError, PlanObserver, PlanRequest};

fn small(scenario: &str) -> PlanRequest {
    let mut r = PlanRequest::new(scenario);
    r.population = Some(10);
    r.evaluations = Some(30);
    r.seed = Some(9);
    r
}

#[test]
fn resolve_fills_the_scenarios_defaults_and_the_rerun_line() {
    let r = PlanRequest::new("default").resolve().unwrap();
    let o = &r.scenario.optimizer;
    assert_eq!(r.settings.algorithm, o.algorithm);
    assert_eq!(r.settings.population, o.population);
    assert_eq!(r.settings.seed, o.seed);
    assert!(r
        .settings
        .command_line()
        .starts_with("firepath plan default --algorithm "));
    let s = small("default").resolve().unwrap();
    assert_eq!(s.scenario.optimizer.population, 10);
    assert_eq!(s.settings.evaluations, Some(30));
    assert_eq!(s.settings.iterations, None);
}

#[test]
fn bad_settings_are_typed_errors_naming_the_flag() {
    let mut r = small("default");
    r.population = Some(0);
    let e = r.resolve().unwrap_err();
    assert!(matches!(
        e,
        PlanError::InvalidSetting {
            flag: "--population",
            ..
        }
    ));
    assert_eq!(
        e.to_string(),
        "--population 0: expected at least 1 individual"
    );

    let mut r = small("default");
    r.evaluations = Some(5);
    assert_eq!(
        r.resolve().unwrap_err().to_string(),
        "--evaluations 5: expected at least the population size 10 (the initial population \
         alone needs that many)"
    );

    let mut r = small("default");
    r.threads = Some(5000);
    let e = r.resolve().unwrap_err();
    assert!(
        matches!(
            e,
            PlanError::LimitExceeded {
                limit_name: "threads",
                ..
            }
        ),
        "{e}"
    );

    let mut r = small("default");
    r.dem = Some("/nonexistent/dem.tif".into());
    let e = r.resolve().unwrap_err();
    assert!(
        e.to_string()
            .starts_with("--dem /nonexistent/dem.tif does not exist"),
        "{e}"
    );

    let mut resolved = small("default").resolve().unwrap();
    resolved.settings.select = "bogus".into();
    let e = resolved.run(&mut NoObserver).unwrap_err();
    assert_eq!(
        e.to_string(),
        "--select bogus: expected weighted, topsis or knee"
    );

    let e = small("no-such-scenario").resolve().unwrap_err();
    assert!(matches!(e, PlanError::Scenario(_)), "{e}");
}

#[derive(Default)]
struct Log(Vec<String>, Vec<usize>);

impl PlanObserver for Log {
    fn on_uav_start(&mut self, index: usize, uav: &str, _p: &Progress<'_>) {
        self.0.push(format!("start {index} {uav}"));
    }
    fn on_uav_iteration(&mut self, index: usize, _uav: &str, _p: &Progress<'_>) {
        if self.1.len() <= index {
            self.1.resize(index + 1, 0);
        }
        self.1[index] += 1;
    }
    fn on_uav_finish(&mut self, index: usize, uav: &str, _r: &RunResult) {
        self.0.push(format!("finish {index} {uav}"));
    }
}

#[test]
fn the_observer_sees_every_uav_in_priority_order() {
    let mut log = Log::default();
    let outcome = small("default").resolve().unwrap().run(&mut log).unwrap();
    assert_eq!(
        log.0,
        [
            "start 0 uav1",
            "finish 0 uav1",
            "start 1 uav2",
            "finish 1 uav2"
        ]
    );
    assert_eq!(outcome.uavs.len(), 2);
    let iterations: Vec<usize> = outcome.uavs.iter().map(|u| u.run.iterations).collect();
    let mut seen = log.1.clone();
    seen.resize(2, 0);
    assert_eq!(seen, iterations, "every iteration of every UAV reported");
    for u in &outcome.uavs {
        assert_eq!(u.members.len(), u.run.pareto_set.len());
        assert_eq!(u.chosen_solution.x, u.run.pareto_set[u.chosen].x);
        assert_eq!(
            u.convergence.iterations.len(),
            u.run.iterations + 1,
            "one point per iteration and one after initialisation"
        );
    }
    // uav2 was planned against uav1's chosen path: its problem holds it.
    assert_eq!(
        outcome.uavs[1].chosen_evaluation().separations[0].uav_id,
        "uav1"
    );
}

fn untimed_files(threads: usize) -> Vec<(String, Vec<u8>)> {
    let mut r = small("default");
    r.threads = Some(threads);
    let outcome = r.resolve().unwrap().run(&mut NoObserver).unwrap();
    outcome
        .artefacts(Figures::Svg)
        .unwrap()
        .into_iter()
        .filter(|a| a.path != Path::new("run.json") && a.path != Path::new("report.html"))
        .map(|a| (a.path.display().to_string(), a.bytes))
        .collect()
}

#[test]
fn same_seed_same_files_whatever_the_thread_count() {
    let one = untimed_files(1);
    let two = untimed_files(2);
    assert!(one.len() > 8, "{} files", one.len());
    assert!(one == two, "the files depend on the thread count");
}

#[test]
fn summary_and_written_files_match_the_outcome() {
    let outcome = small("default")
        .resolve()
        .unwrap()
        .run(&mut NoObserver)
        .unwrap();
    let text = outcome.summary(std::time::Duration::ZERO);
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].starts_with("scenario \"default\""), "{text}");
    assert!(lines[1].starts_with(" UAV  Pareto"), "{text}");
    assert!(lines[2].trim_start().starts_with("uav1"));
    let files = outcome.artefacts(Figures::None).unwrap();
    let d = tempfile::tempdir().unwrap();
    planner::write_artefacts(d.path(), &files).unwrap();
    for f in &files {
        assert_eq!(std::fs::read(d.path().join(&f.path)).unwrap(), f.bytes);
    }
    let manifest: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.path().join("run.json")).unwrap()).unwrap();
    assert_eq!(manifest["uavs"][1]["chosen_index"], outcome.uavs[1].chosen);
    assert_eq!(manifest["files"].as_array().unwrap().len(), files.len());

    // The folder reads back into uav1's chosen path, exactly.
    let earlier = planner::earlier_paths(&outcome.scenario, "uav2", d.path()).unwrap();
    assert_eq!(earlier.len(), 1);
    assert_eq!(earlier[0], outcome.uavs[0].path);
    assert!(planner::earlier_paths(&outcome.scenario, "uav1", d.path())
        .unwrap()
        .is_empty());
    let e = planner::earlier_paths(&outcome.scenario, "uav9", d.path()).unwrap_err();
    assert!(e.to_string().contains("uav9"), "{e}");
}
