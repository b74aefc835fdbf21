//! Issue 14, item 2: terrain-aware seeds on the bundled scenarios whose fire front blocks every
//! UAV's direct line (`default`, `christmas-island`): the graph seed of every UAV is feasible and
//! inside the bounds, the seeded fleet plans are tested in
//! `crates/planner/tests/seeding_plan.rs`.

use std::path::PathBuf;

use moo::Problem;
use uav::scenario::report::problem_for;
use uav::scenario::{LoadOptions, Scenario};
use uav::seeding::{graph_paths, seeds_for};
use uav::SeedingMode;

fn check_graph_seeds(s: &Scenario) {
    assert_eq!(
        s.optimizer.seeding,
        SeedingMode::Graph,
        "graph is the default"
    );
    for u in &s.uavs {
        let p = problem_for(s, u).unwrap();
        let paths = graph_paths(&p, 4).unwrap();
        assert!(paths.len() >= 2, "{}: diverse alternatives", u.id);
        let (seeds, report) = seeds_for(&p, SeedingMode::Graph);
        assert!(report.warning.is_none(), "{:?}", report.warning);
        assert_eq!(report.kept, seeds.len());
        assert!(seeds.len() >= 2, "{}: {report:?}", u.id);
        let best = &seeds[0];
        assert!(p.bounds().contains(best), "{}: inside the bounds", u.id);
        let e = p.evaluate_detailed(best);
        assert_eq!(e.violation, 0.0, "{}: {:?}", u.id, e.breakdown);
        // Every kept graph seed avoids the threats (the last seed is the straight line).
        for x in &seeds[..seeds.len() - 1] {
            assert!(p.bounds().contains(x));
            let e = p.evaluate_detailed(x);
            assert_eq!(e.breakdown.get("threat").unwrap().amount, 0.0);
        }
    }
}

#[test]
fn default_graph_seeds_are_feasible_and_inside_the_bounds() {
    let s = Scenario::bundled_with("default", &LoadOptions::default()).unwrap();
    check_graph_seeds(&s);
}

#[test]
fn christmas_island_graph_seeds_are_feasible_and_inside_the_bounds() {
    let dem: PathBuf = testkit::require_shared!("data/ChrismasTerrain.tif");
    let s =
        Scenario::bundled_with("christmas-island", &LoadOptions::default().with_dem(dem)).unwrap();
    check_graph_seeds(&s);
}

#[test]
fn an_unknown_seeding_mode_is_a_typed_error() {
    let (_, text) = uav::scenario::bundled::get("default").unwrap();
    let text = text.replace("[optimizer]", "[optimizer]\nseeding = \"astar\"");
    assert!(text.contains("astar"));
    let err = Scenario::from_toml_str(&text, ".").unwrap_err().to_string();
    assert!(
        err.contains("optimizer.seeding") && err.contains("none, line, graph"),
        "{err}"
    );
}

#[test]
fn refinement_never_worsens_stays_inside_the_bounds_and_counts_its_budget() {
    let s = Scenario::bundled_with("default", &LoadOptions::default()).unwrap();
    let p = problem_for(&s, &s.uavs[0]).unwrap();
    let (seeds, _) = seeds_for(&p, SeedingMode::Graph);
    for x0 in [&seeds[0], seeds.last().unwrap()] {
        let r = uav::refine::refine(&p, x0, 300, 0.05);
        assert!(r.evaluations <= 300 && r.evaluations > 1);
        assert!(p.bounds().contains(&r.x));
        assert!(r.after.0 < r.before.0 || (r.after.0 == r.before.0 && r.after.1 <= r.before.1));
        // The key reported is the key of the vector returned.
        let e = p.evaluate_detailed(&r.x);
        assert!((e.violation - r.after.0).abs() < 1e-9);
        // Deterministic.
        assert_eq!(r, uav::refine::refine(&p, x0, 300, 0.05));
    }
    // The graph seed is feasible; refinement lowers its scalar cost.
    let r = uav::refine::refine(&p, &seeds[0], 300, 0.05);
    assert_eq!(r.after.0, 0.0);
    assert!(r.after.1 < r.before.1, "{r:?}");
    // A budget of one evaluation only scores the start.
    let one = uav::refine::refine(&p, &seeds[0], 1, 0.05);
    assert_eq!((one.evaluations, one.x.clone()), (1, seeds[0].clone()));
}

fn flat_problem(threats: Vec<uav::Threat>, start: (f64, f64)) -> uav::PathProblem {
    let dem =
        std::sync::Arc::new(terrain::Dem::new(40, 40, 25.0, 25.0, vec![50.0; 1600], None).unwrap());
    let cfg = uav::PathConfig {
        threats,
        ..uav::PathConfig::new(
            uav::PlanPoint::new(start.0, start.1, 150.0),
            uav::PlanPoint::new(500.0, 900.0, 150.0),
        )
    };
    uav::PathProblem::new(cfg, dem)
        .unwrap()
        .with_seeding(SeedingMode::Graph)
}

fn disc(x: f64, y: f64, r: f64) -> uav::Threat {
    uav::Threat {
        x,
        y,
        radius_m: r,
        height_m: None,
    }
}

#[test]
fn no_corridor_falls_back_to_an_unseeded_run_with_a_warning() {
    // A wall of overlapping discs across the whole 1 km map.
    let wall = (0..12)
        .map(|i| disc(90.0 * i as f64, 500.0, 60.0))
        .collect();
    let p = flat_problem(wall, (500.0, 100.0));
    let (seeds, report) = seeds_for(&p, SeedingMode::Graph);
    assert!(seeds.is_empty());
    let w = report.warning.expect("a warning");
    assert!(w.contains("no path") && w.contains("unseeded"), "{w}");
    let r = moo::Executor::new(&p, moo::algorithms::random_search::RandomSearch::new(20))
        .termination(moo::Termination::MaxEvaluations(60))
        .run()
        .unwrap();
    assert_eq!((r.seeded, r.evaluations), (0, 60));
    assert!(p.seed_report().unwrap().warning.is_some());
}

#[test]
fn a_start_inside_a_safety_ring_is_joined_from_the_nearest_free_cell() {
    // The start is 65 m from a 60 m threat beside it: outside R + D (61 m), inside R + D + S
    // (71 m) and the search's inflation; a second threat blocks the direct line. (A threat
    // straight ahead of such a start needs a hairpin that the resampled nodes cut: that seed is
    // dropped and the run starts unseeded, with the warning.)
    let threats = vec![disc(565.0, 100.0, 60.0), disc(500.0, 500.0, 100.0)];
    let p = flat_problem(threats, (500.0, 100.0));
    let (seeds, report) = seeds_for(&p, SeedingMode::Graph);
    assert!(report.warning.is_none(), "{report:?}");
    assert!(!seeds.is_empty());
    let e = p.evaluate_detailed(&seeds[0]);
    assert_eq!(
        e.breakdown.get("threat").unwrap().amount,
        0.0,
        "{:?}",
        e.breakdown
    );
    assert!(p.bounds().contains(&seeds[0]));
}
