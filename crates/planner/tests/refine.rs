//! Refinement of the chosen path (issue 14 item 4; `planner::fleet` module docs): on the
//! bundled `default` scenario, with small budgets and several run seeds, the refined path is
//! never worse than the chosen member in `(violation, scalar cost)` lexicographically, stays
//! inside the bounds, spends at most its share of the run's evaluations, is the path flown (and
//! the one later UAVs keep away from), leaves the run itself untouched, and gives the same bits
//! on 1 and 2 threads. The `PlanRequest` / scenario switches and their errors are checked too.

use moo::Problem;
use pareto::decision::DecisionRule;
use planner::fleet::{
    algorithm_for, choose_by_rule, plan_fleet, FleetOptions, FleetPlan, RefineOptions,
};
use planner::{NoObserver, PlanRequest};
use uav::scenario::{LoadOptions, Scenario};

fn default_scenario() -> Scenario {
    Scenario::bundled_with("default", &LoadOptions::default()).unwrap()
}

fn plan(
    s: &Scenario,
    seed: u64,
    threads: usize,
    evaluations: usize,
    refine: Option<RefineOptions>,
) -> FleetPlan {
    let mut s = s.clone();
    s.optimizer.population = 20;
    let options = FleetOptions {
        seed,
        threads: Some(threads),
        termination: moo::Termination::MaxEvaluations(evaluations),
        refine,
        ..FleetOptions::from_scenario(&s)
    };
    plan_fleet(
        &s,
        |_, _| algorithm_for(&s),
        choose_by_rule(DecisionRule::Weighted),
        &options,
        &mut [],
    )
    .unwrap()
}

fn lex_le(a: (f64, f64), b: (f64, f64)) -> bool {
    a.0 < b.0 || (a.0 == b.0 && a.1 <= b.1)
}

fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

#[test]
fn the_scenario_default_is_on_with_five_percent() {
    let s = default_scenario();
    assert!(s.optimizer.refine);
    assert_eq!(s.optimizer.refine_share, 0.05);
    let o = FleetOptions::from_scenario(&s);
    assert_eq!(o.refine, Some(RefineOptions::with_share(0.05)));
}

#[test]
fn refinement_never_worsens_stays_in_bounds_and_keeps_to_its_budget() {
    let s = default_scenario();
    let mut improved = 0;
    for seed in [1, 2, 3] {
        // 20 % so that the search gets a few hundred trials at this small budget.
        let p = plan(&s, seed, 2, 1000, Some(RefineOptions::with_share(0.2)));
        for u in &p.uavs {
            let r = u.refinement.as_ref().expect("refinement is on");
            // Before: the chosen member as the run scored it.
            assert_eq!(r.before.0, u.chosen.violation, "{}", u.uav_id);
            assert!(lex_le(r.after, r.before), "{}: {:?}", u.uav_id, r);
            improved += usize::from(r.improved());
            // Budget: ⌊0.2 × the run's evaluations⌋, and no more were spent.
            assert_eq!(r.budget, (0.2 * u.run.evaluations as f64).floor() as usize);
            assert!(r.evaluations >= 2 && r.evaluations <= r.budget, "{r:?}");
            // Inside the bounds.
            let b = u.problem.bounds();
            for (d, v) in r.x.iter().enumerate() {
                assert!(
                    *v >= b.lower()[d] && *v <= b.upper()[d],
                    "{} x[{d}] = {v}",
                    u.uav_id
                );
            }
            // The flown path is the refined one, scored as `after`.
            assert_eq!(bits(u.flown_x()), bits(&r.x));
            assert_eq!(u.evaluation.violation, r.after.0);
            assert_eq!(u.evaluation.scalar_cost, r.after.1);
            let flown = u.problem.timed_path(&u.uav_id, &r.x);
            assert_eq!(flown.points.len(), u.path.points.len());
            for (a, b) in flown.points.iter().zip(&u.path.points) {
                assert_eq!((a.x, a.y, a.z_abs_m, a.t_s), (b.x, b.y, b.z_abs_m, b.t_s));
            }
        }
    }
    // A pattern search from a 1000-evaluation run's member finds something better at least once.
    assert!(improved > 0, "no refinement improved any chosen path");
}

#[test]
fn later_uavs_keep_away_from_the_refined_path_and_the_first_run_is_untouched() {
    let s = default_scenario();
    let on = plan(&s, 5, 2, 600, Some(RefineOptions::with_share(0.2)));
    let off = plan(&s, 5, 2, 600, None);
    assert!(off.uavs.iter().all(|u| u.refinement.is_none()));
    // Refinement runs after the run: UAV 1's run and choice are the same bits.
    let set = |p: &FleetPlan| -> Vec<u64> {
        p.uavs[0]
            .run
            .pareto_set
            .iter()
            .flat_map(|m| bits(&m.x))
            .collect()
    };
    assert_eq!(set(&on), set(&off));
    assert_eq!(on.uavs[0].chosen_index, off.uavs[0].chosen_index);
    // Off: the member is flown as it is.
    assert_eq!(bits(off.uavs[0].flown_x()), bits(&off.uavs[0].chosen.x));
    // UAV 2's problem holds UAV 1's flown (refined) path as its earlier path.
    let r = on.uavs[0].refinement.as_ref().unwrap();
    let earlier = &on.uavs[1].problem.config().earlier_paths;
    assert_eq!(earlier.len(), 1);
    let refined_path = on.uavs[0].problem.timed_path("uav1", &r.x);
    assert_eq!(earlier[0].points.len(), refined_path.points.len());
    for (a, b) in earlier[0].points.iter().zip(&refined_path.points) {
        assert_eq!((a.x, a.y, a.t_s), (b.x, b.y, b.t_s));
    }
}

#[test]
fn refinement_gives_the_same_bits_on_one_and_two_threads() {
    let s = default_scenario();
    let a = plan(&s, 7, 1, 600, Some(RefineOptions::with_share(0.1)));
    let b = plan(&s, 7, 2, 600, Some(RefineOptions::with_share(0.1)));
    for (u, v) in a.uavs.iter().zip(&b.uavs) {
        let (r, q) = (
            u.refinement.as_ref().unwrap(),
            v.refinement.as_ref().unwrap(),
        );
        assert_eq!(bits(&r.x), bits(&q.x));
        assert_eq!(r.evaluations, q.evaluations);
        assert_eq!(r.after.1.to_bits(), q.after.1.to_bits());
    }
}

#[test]
fn a_budget_below_two_evaluations_flies_the_member_as_it_is() {
    let s = default_scenario();
    // 1 % of 60 evaluations: 0.
    let p = plan(&s, 1, 1, 60, Some(RefineOptions::with_share(0.01)));
    for u in &p.uavs {
        let r = u.refinement.as_ref().unwrap();
        assert_eq!((r.budget, r.evaluations), (0, 0));
        assert_eq!(r.before, r.after);
        assert_eq!(bits(&r.x), bits(&u.chosen.x));
    }
}

#[test]
fn the_request_switch_the_rerun_line_and_the_outputs() {
    let mut request = PlanRequest::new("default");
    request.population = Some(10);
    request.evaluations = Some(200);
    request.seed = Some(3);
    let on = request.resolve().unwrap();
    assert!(on.scenario.optimizer.refine);
    assert!(!on.settings.command_line().contains("--refine"));
    let outcome = on.run(&mut NoObserver).unwrap();
    let lines = outcome.refinement_lines();
    assert_eq!(lines.len(), 2);
    assert!(
        lines[0].starts_with("refine uav1: violation "),
        "{}",
        lines[0]
    );
    assert!(outcome
        .summary(std::time::Duration::ZERO)
        .contains(&lines[1]));
    let files = outcome.artefacts(planner::Figures::None).unwrap();
    // what the terminal shows at the end of a run has them too (whole lines when unwrapped)
    let end = outcome.end_of_run(
        &files,
        std::time::Duration::ZERO,
        std::path::Path::new("out"),
        None,
    );
    for l in &lines {
        assert!(end.lines().any(|e| e == l), "{l:?} missing from:\n{end}");
    }
    let json = |name: &str| -> serde_json::Value {
        let f = files
            .iter()
            .find(|f| f.path == std::path::Path::new(name))
            .unwrap();
        serde_json::from_slice(&f.bytes).unwrap()
    };
    let run = json("run.json");
    let r = &run["uavs"][0]["refinement"];
    assert_eq!(r["budget_evaluations"], 10, "{r}");
    assert!(r["evaluations"].as_u64().unwrap() <= 10);
    assert_eq!(r["share"], 0.05);
    let chosen = json("uav1/chosen.json");
    assert_eq!(chosen["refinement"], *r);
    assert_eq!(
        chosen["scalar_cost"].as_f64().unwrap(),
        r["scalar_cost_after"].as_f64().unwrap()
    );
    let x: Vec<f64> = serde_json::from_value(chosen["decision_vector"].clone()).unwrap();
    assert_eq!(bits(&x), bits(outcome.uavs[0].flown_x()));

    request.refine = Some(false);
    let off = request.resolve().unwrap();
    assert!(!off.scenario.optimizer.refine);
    assert!(off.settings.command_line().contains(" --refine off"));
    let outcome = off.run(&mut NoObserver).unwrap();
    assert!(outcome.refinement_lines().is_empty());
    let files = outcome.artefacts(planner::Figures::None).unwrap();
    for f in &files {
        let text = String::from_utf8_lossy(&f.bytes);
        if f.path.extension().is_some_and(|e| e == "json") {
            assert!(!text.contains("refinement"), "{}", f.path.display());
            assert!(!text.contains("refine_per_uav"), "{}", f.path.display());
        }
    }
}

#[test]
fn the_scenario_options_are_read_and_checked() {
    let (_, text) = uav::scenario::bundled::get("default").unwrap();
    let with = |extra: &str| text.replace("[optimizer]\n", &format!("[optimizer]\n{extra}\n"));
    let load = |t: &str| Scenario::from_toml_str(t, ".");
    let s = load(&with("refine = false\nrefine_share = 0.2")).unwrap();
    assert!(!s.optimizer.refine);
    assert_eq!(s.optimizer.refine_share, 0.2);
    assert_eq!(FleetOptions::from_scenario(&s).refine, None);
    for bad in ["0.0", "-0.1", "0.75", "nan"] {
        let e = load(&with(&format!("refine_share = {bad}")))
            .unwrap_err()
            .to_string();
        assert!(e.contains("optimizer.refine_share"), "{bad}: {e}");
        assert!(e.contains("(0, 0.5]"), "{bad}: {e}");
    }
}
