//! Fleets (spec `uav-model.md` §6): two UAVs of the bundled `default` scenario planned in
//! priority order with a tiny random-search budget. Checks the time semantics independently of
//! the model (all depart at t = 0, fly at airspeed, hover at the goal) by sampling the two
//! timed paths densely, and that the second UAV's separation constraint saw the first UAV's
//! chosen path.

use moo::algorithms::random_search::RandomSearch;
use moo::observer::{Observer, Progress};
use moo::Termination;
use pareto::decision::DecisionRule;
use planner::fleet::{choose_by_rule, plan_fleet, uav_seed, FleetOptions, FleetPlan};
use uav::scenario::{LoadOptions, Scenario};
use uav::TimedPoint;

fn default_scenario() -> Scenario {
    Scenario::bundled_with("default", &LoadOptions::default()).unwrap()
}

fn plan(s: &Scenario, seed: u64, threads: Option<usize>) -> FleetPlan {
    let options = FleetOptions {
        seed,
        threads,
        termination: Termination::MaxEvaluations(60),
        scalar: false,
        cancel: None,
        refine: None,
    };
    plan_fleet(
        s,
        |_, _| Ok(RandomSearch::new(20)),
        choose_by_rule(DecisionRule::Weighted),
        &options,
        &mut [],
    )
    .unwrap()
}

/// Position at time t: linear between points, hovering at the last point afterwards.
fn at(path: &[TimedPoint], t: f64) -> [f64; 3] {
    let last = path[path.len() - 1];
    if t >= last.t_s {
        return [last.x, last.y, last.z_abs_m];
    }
    for w in path.windows(2) {
        if t <= w[1].t_s {
            let u = if w[1].t_s > w[0].t_s {
                (t - w[0].t_s) / (w[1].t_s - w[0].t_s)
            } else {
                1.0
            };
            return [
                w[0].x + u * (w[1].x - w[0].x),
                w[0].y + u * (w[1].y - w[0].y),
                w[0].z_abs_m + u * (w[1].z_abs_m - w[0].z_abs_m),
            ];
        }
    }
    [last.x, last.y, last.z_abs_m]
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

#[test]
fn two_uavs_are_planned_in_order_with_exact_pair_separation() {
    let s = default_scenario();
    let p = plan(&s, 11, None);
    assert_eq!(p.uavs.len(), 2);
    assert_eq!(
        (p.uavs[0].uav_id.as_str(), p.uavs[1].uav_id.as_str()),
        ("uav1", "uav2")
    );
    assert_eq!(p.uavs[0].seed, uav_seed(11, 0));
    assert_eq!(p.uavs[1].seed, uav_seed(11, 1));
    for u in &p.uavs {
        assert_eq!(u.run.evaluations, 60);
        assert!(u.chosen_index < u.run.pareto_set.len());
        assert_eq!(u.chosen, u.run.pareto_set[u.chosen_index]);
    }
    // Only the second UAV has a separation group, and it was computed against the first
    // UAV's chosen path: its closest approach is the pair's.
    assert!(p.uavs[0].evaluation.breakdown.get("separation").is_none());
    assert!(p.uavs[0].evaluation.separations.is_empty());
    let sep = p.uavs[1]
        .evaluation
        .breakdown
        .get("separation")
        .expect("group");
    let pair = p.pair("uav2", "uav1").unwrap();
    assert_eq!(pair.required, 30.0);
    let seen = &p.uavs[1].evaluation.separations;
    assert_eq!(seen.len(), 1);
    assert_eq!(seen[0].uav_id, "uav1");
    assert!((seen[0].min_distance - pair.min_distance).abs() < 1e-9);
    assert!(
        (sep.raw - (30.0 - pair.min_distance).max(0.0)).abs() < 1e-9,
        "{sep:?} {pair:?}"
    );
    assert_eq!(pair.is_satisfied(), pair.min_distance >= 30.0);

    // Time semantics, checked independently: departure at t = 0 from the start, arrival at the
    // goal after length / airspeed, then hovering.
    let (a, b) = (&p.uavs[0].path.points, &p.uavs[1].path.points);
    for (path, spec) in [(a, &s.uavs[0]), (b, &s.uavs[1])] {
        assert_eq!(path[0].t_s, 0.0);
        assert_eq!(
            (path[0].x, path[0].y),
            (spec.start.local.x_m, spec.start.local.y_m)
        );
        let end = path[path.len() - 1];
        assert_eq!((end.x, end.y), (spec.goal.local.x_m, spec.goal.local.y_m));
        let mut t = 0.0;
        for w in path.windows(2) {
            let d = dist(
                [w[0].x, w[0].y, w[0].z_abs_m],
                [w[1].x, w[1].y, w[1].z_abs_m],
            );
            t += d / spec.airspeed_mps;
            assert!((w[1].t_s - t).abs() < 1e-9 * t.max(1.0));
        }
    }
    let horizon = a.last().unwrap().t_s.max(b.last().unwrap().t_s);
    assert!(
        a.last().unwrap().t_s != b.last().unwrap().t_s,
        "one UAV hovers while the other flies"
    );
    let steps = 200_000;
    let mut sampled = f64::INFINITY;
    for k in 0..=steps {
        let t = horizon * 1.05 * k as f64 / steps as f64;
        sampled = sampled.min(dist(at(a, t), at(b, t)));
    }
    // Sampling can only miss the exact minimum by the relative motion within one step
    // (both at 15 m/s: at most 30 m/s · dt).
    let dt = horizon * 1.05 / steps as f64;
    assert!(
        sampled >= pair.min_distance - 1e-9,
        "{sampled} < {}",
        pair.min_distance
    );
    assert!(
        sampled - pair.min_distance <= 30.0 * dt + 1e-9,
        "{sampled} vs {}",
        pair.min_distance
    );
}

#[test]
fn fleet_plans_are_reproducible_and_thread_independent() {
    let s = default_scenario();
    let one = plan(&s, 5, Some(1));
    let two = plan(&s, 5, Some(2));
    for (a, b) in one.uavs.iter().zip(&two.uavs) {
        assert_eq!(a.chosen.x, b.chosen.x);
        assert_eq!(a.run.pareto_set, b.run.pareto_set);
    }
    assert_eq!(one.pairs, two.pairs);
    let other = plan(&s, 6, Some(1));
    // With graph seeding (the default) the deterministic seed paths can dominate a short random
    // search for both run seeds (same front); the populations drawn still differ.
    assert_ne!(one.uavs[0].run.population, other.uavs[0].run.population);
}

#[test]
fn a_too_close_start_makes_the_second_uav_violate_separation() {
    // UAV 2 starts 10 m east of UAV 1 at the same time: at t = 0 they are closer than 30 m
    // whatever paths are chosen, so UAV 2's separation deficit is at least 30 − d(0).
    let text = default_scenario_text().replace(
        "start = { x = 380.0, y = 855.0, agl_m = 150.0 }",
        "start = { x = 152.5, y = 760.0, agl_m = 150.0 }",
    );
    let s = Scenario::from_toml_str_with(&text, ".", &LoadOptions::default()).unwrap();
    let p = plan(&s, 3, None);
    let (a, b) = (&p.uavs[0].path.points, &p.uavs[1].path.points);
    let d0 = dist(
        [a[0].x, a[0].y, a[0].z_abs_m],
        [b[0].x, b[0].y, b[0].z_abs_m],
    );
    assert!(d0 < 30.0, "{d0}");
    let pair = &p.pairs[0];
    assert!(pair.min_distance <= d0 + 1e-12);
    assert!(!pair.is_satisfied());
    let sep = p.uavs[1].evaluation.breakdown.get("separation").unwrap();
    assert!(sep.raw >= 30.0 - d0 - 1e-9, "{sep:?}");
    assert!(sep.amount > 0.0);
    assert!(!p.uavs[1].is_feasible());
}

fn default_scenario_text() -> String {
    uav::scenario::bundled::get("default")
        .unwrap()
        .1
        .to_string()
}

#[derive(Default)]
struct Count {
    starts: usize,
    finishes: Vec<String>,
}

impl Observer for Count {
    fn on_start(&mut self, _: &Progress<'_>) {
        self.starts += 1;
    }
    fn on_finish(&mut self, r: &moo::RunResult) {
        self.finishes.push(r.problem.clone());
    }
}

#[test]
fn observers_see_every_uav_run_and_scalar_mode_works() {
    let s = default_scenario();
    let mut count = Count::default();
    let options = FleetOptions {
        seed: 1,
        threads: Some(1),
        termination: Termination::MaxEvaluations(40),
        scalar: true,
        cancel: None,
        refine: None,
    };
    let p = plan_fleet(
        &s,
        |_, _| Ok(RandomSearch::new(20)),
        choose_by_rule(DecisionRule::Weighted),
        &options,
        &mut [&mut count],
    )
    .unwrap();
    assert_eq!(count.starts, 2);
    assert_eq!(
        count.finishes,
        ["default/uav1/scalar", "default/uav2/scalar"]
    );
    for u in &p.uavs {
        // One objective (the scalar cost); the chosen one is the cheapest feasible member, or
        // the least violating when none is feasible.
        assert!(u.run.pareto_set.iter().all(|m| m.objectives.len() == 1));
        let c = &u.chosen;
        for m in &u.run.pareto_set {
            if c.is_feasible() {
                assert!(!m.is_feasible() || m.objectives[0] >= c.objectives[0]);
            } else {
                assert!(m.violation >= c.violation);
            }
        }
        assert_eq!(u.evaluation.objectives.len(), 5);
    }
}

#[test]
fn every_scenario_algorithm_plans_the_default_fleet() {
    let mut s = default_scenario();
    s.optimizer.population = 10;
    for (name, engine_name) in [
        ("pvde-mojs", "pvde-mojs"),
        ("mojs", "mojs"),
        ("mojs-tuned", "mojs-tuned"),
        ("mopso", "mopso"),
        ("nsga2", "nsga2"),
        ("js", "jellyfish-search"),
    ] {
        s.optimizer.algorithm = name.to_string();
        let options = FleetOptions {
            termination: Termination::MaxIterations(2),
            threads: Some(1),
            ..FleetOptions::from_scenario(&s)
        };
        assert_eq!(options.scalar, name == "js");
        let p = plan_fleet(
            &s,
            |_, _| planner::fleet::algorithm_for(&s),
            choose_by_rule(DecisionRule::Weighted),
            &options,
            &mut [],
        )
        .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(p.uavs.len(), 2, "{name}");
        for u in &p.uavs {
            assert_eq!(u.run.algorithm, engine_name);
            assert_eq!(u.run.iterations, 2, "{name}");
            // The flown path (revision 2 merges coincident nodes): at most n + 2 points.
            assert_eq!(u.path.points.len(), u.evaluation.flown.len(), "{name}");
            assert!((2..=14).contains(&u.path.points.len()), "{name}");
        }
        let pair = &p.pairs[0];
        let seen = &p.uavs[1].evaluation.separations[0];
        assert!(
            (pair.min_distance - seen.min_distance).abs() < 1e-9,
            "{name}"
        );
        assert!(pair.min_distance.is_finite() && pair.min_distance >= 0.0);
    }
}
