//! Refinement's node moves (`uav::refine`, issue 14 item 4): on a flat map with no threats, a
//! zig-zag path is straightened by the node phase to a lower scalar cost than the decision-space
//! compass search reaches at the same budget, and made feasible and straight by the default; every strategy stays inside the bounds (also where the azimuth cone
//! is narrow and many node moves re-encode outside it), never worsens the key, spends at most its
//! budget and is deterministic.

use moo::Problem;
use uav::refine::{refine, refine_with, Strategy};
use uav::scenario::report::problem_for;
use uav::scenario::{LoadOptions, Scenario};
use uav::{PathConfig, PathProblem, PlanPoint};

fn flat(n_nodes: usize) -> PathProblem {
    let dem =
        std::sync::Arc::new(terrain::Dem::new(40, 40, 25.0, 25.0, vec![50.0; 1600], None).unwrap());
    let cfg = PathConfig {
        n_nodes,
        ..PathConfig::new(
            PlanPoint::new(500.0, 100.0, 150.0),
            PlanPoint::new(500.0, 900.0, 150.0),
        )
    };
    PathProblem::new(cfg, dem).unwrap()
}

/// Nodes evenly spaced from start to goal, alternately `±offset_m` east of the line.
fn zigzag(p: &PathProblem, offset_m: f64) -> Vec<f64> {
    let n = p.encoding().n_nodes();
    let nodes: Vec<PlanPoint> = (1..=n)
        .map(|j| {
            let t = j as f64 / (n + 1) as f64;
            let side = if j % 2 == 0 { 1.0 } else { -1.0 };
            PlanPoint::new(500.0 + side * offset_m, 100.0 + 800.0 * t, 150.0)
        })
        .collect();
    let x = p.encode(&nodes).unwrap();
    assert!(p.bounds().contains(&x), "the zig-zag must start inside");
    x
}

fn length_m(p: &PathProblem, x: &[f64]) -> f64 {
    p.evaluate_detailed(x).objectives[0]
}

fn lex_le(a: (f64, f64), b: (f64, f64)) -> bool {
    a.0 < b.0 || (a.0 == b.0 && a.1 <= b.1)
}

#[test]
fn node_moves_straighten_a_zigzag_to_a_lower_cost_than_the_compass_search() {
    let p = flat(10);
    let x0 = zigzag(&p, 30.0);
    let l0 = length_m(&p, &x0);
    assert!(l0 > 880.0, "zig-zag length {l0}");
    let before = p.evaluate_detailed(&x0);
    assert!(before.violation > 0.0, "the zig-zag turns beyond the limit");
    // The node phase alone (the whole budget) against the compass search alone.
    let node_phase = Strategy::Nodes {
        node_share: 1.0,
        compass_step_factor: 0.1,
    };
    let nodes = refine_with(&p, &x0, 600, 0.05, node_phase);
    let compass = refine_with(&p, &x0, 600, 0.05, Strategy::Compass);
    assert_eq!((nodes.after.0, compass.after.0), (0.0, 0.0));
    assert!(nodes.after.1 < compass.after.1, "{nodes:?} vs {compass:?}");
    // Both reach about the straight line's 800 m (flat, no threats); the other objectives
    // (smoothness, wind) are where the compass search stops short (0.285 against 0.268).
    let (ln, lc) = (length_m(&p, &nodes.x), length_m(&p, &compass.x));
    assert!(
        ln < 815.0 && lc < 815.0,
        "node moves {ln} m, compass {lc} m (from {l0} m)"
    );
    // The default (up to half the budget each) makes the path feasible and straight too. Its
    // cost here, 0.301, is above the compass search's: from this artificial start (infeasible,
    // far from any optimum) the compass search's whole-path moves pay; on the chosen members of
    // real runs the default does better (docs/results-uav.md, "Refinement, node moves").
    let default = refine(&p, &x0, 600, 0.05);
    assert_eq!(default.after.0, 0.0);
    let ld = length_m(&p, &default.x);
    assert!(ld < 815.0, "default {ld} m");
}

#[test]
fn every_strategy_stays_inside_the_bounds_never_worsens_and_counts_its_budget() {
    let s = Scenario::bundled_with("default", &LoadOptions::default()).unwrap();
    let problems = [problem_for(&s, &s.uavs[0]).unwrap(), flat(10), flat(3)];
    let strategies = [
        Strategy::DEFAULT,
        Strategy::Compass,
        Strategy::Nodes {
            node_share: 0.5,
            compass_step_factor: 1.0,
        },
        Strategy::Nodes {
            node_share: 0.0,
            compass_step_factor: 1.0,
        },
    ];
    for p in &problems {
        let lo = p.bounds().lower().to_vec();
        let hi = p.bounds().upper().to_vec();
        // Starts: the box's corners (cone edges, ρ = ρ_max) and its centre.
        let starts = [
            lo.clone(),
            hi.clone(),
            lo.iter().zip(&hi).map(|(a, b)| 0.5 * (a + b)).collect(),
        ];
        for x0 in &starts {
            for strategy in strategies {
                for budget in [1, 2, 7, 150] {
                    let r = refine_with(p, x0, budget, 0.05, strategy);
                    assert!(p.bounds().contains(&r.x), "{strategy:?} {budget}");
                    assert!(r.evaluations >= 1 && r.evaluations <= budget, "{r:?}");
                    assert!(lex_le(r.after, r.before), "{strategy:?}: {r:?}");
                    let e = p.evaluate_detailed(&r.x);
                    assert_eq!(e.violation, r.after.0);
                    assert!((e.scalar_cost - r.after.1).abs() <= 1e-12 * r.after.1.abs().max(1.0));
                    assert_eq!(r, refine_with(p, x0, budget, 0.05, strategy));
                }
            }
        }
    }
}

#[test]
fn a_budget_of_one_only_scores_the_start_and_out_of_box_starts_are_clamped() {
    let p = flat(6);
    let x0 = zigzag(&p, 30.0);
    let one = refine(&p, &x0, 1, 0.05);
    assert_eq!((one.evaluations, &one.x), (1, &x0));
    assert_eq!(one.before, one.after);
    // ρ far above ρ_max and angles outside the box: the start is clamped, then refined.
    let wild: Vec<f64> = x0.iter().map(|v| v * 10.0).collect();
    let r = refine(&p, &wild, 100, 0.05);
    assert!(p.bounds().contains(&r.x));
}
