//! The bundled `default` and `christmas-island` scenarios are non-trivial under revision 2
//! (spec `uav-model.md` §3a "Non-trivial bundled scenarios", §8): every UAV's straight
//! start → goal line — which is also what the all-ρ = 0 decision vector flies — crosses a
//! threat, while a feasible path exists that the encoding can express (inside the ±45° azimuth
//! cone and the step-length bound, n = 12): constructed here as a decision vector. The
//! obstacle is real: a lower bound on any collision-free path's horizontal length (it must
//! cross the fire front's line beyond one of its covered ends) is at least 10 % above the
//! direct line.

use moo::Problem;
use std::path::PathBuf;
use uav::scenario::report::problem_for;
use uav::scenario::{LoadOptions, Scenario};
use uav::{CostModel, PathProblem, PlanPoint};

type Xy = (f64, f64);

fn dist(a: Xy, b: Xy) -> f64 {
    ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt()
}

/// Free nodes at 150 m AGL, evenly spaced by arc length along start → vias → goal.
fn resample(start: Xy, vias: &[Xy], goal: Xy, n: usize, agl_m: f64) -> Vec<PlanPoint> {
    let pts: Vec<Xy> = std::iter::once(start)
        .chain(vias.iter().copied())
        .chain(std::iter::once(goal))
        .collect();
    let lens: Vec<f64> = pts.windows(2).map(|w| dist(w[0], w[1])).collect();
    let total: f64 = lens.iter().sum();
    (1..=n)
        .map(|i| {
            let mut s = total * i as f64 / (n + 1) as f64;
            let mut k = 0;
            while s > lens[k] {
                s -= lens[k];
                k += 1;
            }
            let f = s / lens[k];
            let (a, b) = (pts[k], pts[k + 1]);
            PlanPoint::new(a.0 + (b.0 - a.0) * f, a.1 + (b.1 - a.1) * f, agl_m)
        })
        .collect()
}

/// Lower bound on the horizontal length of any path from `s` to `g` that avoids collision with
/// a chain of equal, overlapping discs whose centres lie on one line: the chain covers that
/// line from `R + D` before its first centre to `R + D` after its last, so a path crosses the
/// line outside that interval; `|s − p| + |p − g|` over such `p` is smallest at an interval
/// end (the direct crossing lies inside it, checked).
fn chain_detour_lower_bound(s: Xy, g: Xy, centres: &[Xy], reach: f64, radius: f64) -> f64 {
    let (c0, c1) = (centres[0], centres[centres.len() - 1]);
    let len = dist(c0, c1);
    let u = ((c1.0 - c0.0) / len, (c1.1 - c0.1) / len);
    for (w, c) in centres.windows(2).zip(centres) {
        // Collinear, overlapping (gap-free along the line).
        let off = (c.0 - c0.0) * u.1 - (c.1 - c0.1) * u.0;
        assert!(off.abs() < 0.5, "threat centres not on one line");
        assert!(dist(w[0], w[1]) < 2.0 * radius, "gap in the fire front");
    }
    let e0 = (c0.0 - u.0 * reach, c0.1 - u.1 * reach);
    let e1 = (c1.0 + u.0 * reach, c1.1 + u.1 * reach);
    // The direct line crosses the line between the ends (else the bound is meaningless).
    let side = |p: Xy| (p.0 - c0.0) * u.1 - (p.1 - c0.1) * u.0;
    assert!(
        side(s) * side(g) < 0.0,
        "start and goal on the same side of the front"
    );
    let t = side(s) / (side(s) - side(g));
    let cross = (s.0 + (g.0 - s.0) * t, s.1 + (g.1 - s.1) * t);
    let along = (cross.0 - c0.0) * u.0 + (cross.1 - c0.1) * u.1;
    assert!(
        along > -reach && along < len + reach,
        "direct line misses the front"
    );
    (dist(s, e0) + dist(e0, g)).min(dist(s, e1) + dist(e1, g))
}

fn check(scenario: &Scenario, routes: &[(&str, Vec<Xy>)]) {
    assert_eq!(scenario.cost_model, CostModel::Firepath);
    let centres: Vec<Xy> = scenario
        .threats
        .iter()
        .map(|t| (t.centre.x_m, t.centre.y_m))
        .collect();
    let radius = scenario.threats[0].radius_m;
    assert!(scenario.threats.iter().all(|t| t.radius_m == radius));
    for (id, vias) in routes {
        let u = scenario.uav(id).unwrap();
        assert_eq!(u.n_nodes, 12);
        let p: PathProblem = problem_for(scenario, u).unwrap();
        let (s, g) = (
            (u.start.local.x_m, u.start.local.y_m),
            (u.goal.local.x_m, u.goal.local.y_m),
        );
        // The all-ρ = 0 vector: every node on the start, the flown path is the direct line.
        let mut x = p.bounds().lower().to_vec();
        for j in 0..u.n_nodes {
            x[3 * j + 1] = 0.0; // level steps
            x[3 * j + 2] = p.encoding().phi0_rad();
        }
        let direct = p.evaluate_detailed(&x);
        assert_eq!(direct.flown.len(), 2, "{id}: collapses to one segment");
        let threat = direct.breakdown.get("threat").unwrap();
        assert!(threat.amount > 0.0, "{id}: direct line must cross a threat");
        assert!(!direct.is_feasible());
        // A real obstacle: any collision-free path is ≥ 10 % longer.
        let reach = radius + scenario.vehicle.diameter_m;
        let bound = chain_detour_lower_bound(s, g, &centres, reach, radius);
        assert!(
            bound >= 1.1 * dist(s, g),
            "{id}: detour bound {bound} vs {}",
            dist(s, g)
        );
        // A feasible decision vector inside the bounds.
        let nodes = resample(s, vias, g, u.n_nodes, 150.0);
        let xv = p.encode(&nodes).unwrap();
        let b = p.bounds();
        for (i, v) in xv.iter().enumerate() {
            assert!(
                *v >= b.lower()[i] && *v <= b.upper()[i],
                "{id}: variable {i} = {v} outside [{}, {}]",
                b.lower()[i],
                b.upper()[i]
            );
        }
        let e = p.evaluate_detailed(&xv);
        assert!(e.is_feasible(), "{id}: {:?}", e.breakdown);
        assert!(e.objectives[0] >= 1.1 * direct.objectives[0]);
    }
}

#[test]
fn default_direct_lines_are_blocked_and_a_detour_is_expressible() {
    let s = Scenario::bundled_with("default", &LoadOptions::default()).unwrap();
    check(
        &s,
        &[
            ("uav1", vec![(170.0, 450.0), (220.0, 260.0), (310.0, 190.0)]),
            ("uav2", vec![(560.0, 850.0), (720.0, 800.0), (800.0, 700.0)]),
        ],
    );
}

#[test]
fn christmas_island_direct_lines_are_blocked_and_a_detour_is_expressible() {
    let dem: PathBuf = testkit::require_shared!("data/ChrismasTerrain.tif");
    let s =
        Scenario::bundled_with("christmas-island", &LoadOptions::default().with_dem(dem)).unwrap();
    // The default's routes mapped like its layout: x·5.263 − 2.5, y·5.263 − 602.5.
    let k = 5.0 / 0.95;
    let m = |v: &[Xy]| -> Vec<Xy> {
        v.iter()
            .map(|&(x, y)| (k * x - 2.5, k * y - 602.5))
            .collect()
    };
    check(
        &s,
        &[
            ("uav1", m(&[(170.0, 450.0), (220.0, 260.0), (310.0, 190.0)])),
            ("uav2", m(&[(560.0, 850.0), (720.0, 800.0), (800.0, 700.0)])),
        ],
    );
}
