//! Revision 2 of the firepath model (spec `uav-model.md` §3a): every objective, constraint
//! amount, the violation and the scalar cost are functions of the flown polyline only.
//!
//! - a property test over random polylines inside the map and the band (the waypoint-path
//!   interface, [`PathProblem::evaluate_polyline`]): inserting a node on a segment's own 3-D
//!   line at least 1 m from its ends, or duplicating a node, changes nothing beyond 1e-9
//!   relative (1e-9 absolute near 0); under the paper model the same operations change the
//!   values (the reason for revision 2);
//! - value tests against independent computations (F1, F2, F3, F4, F5 and the amounts of
//!   hand-built polylines over flat and planar ground), which a node-based implementation that
//!   only dropped collinear nodes would fail.

use moo::Problem;
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};
use std::sync::Arc;
use terrain::{Dem, LocalPoint};
use uav::wind::heading_deviation_rad;
use uav::{
    AltitudeBand, CostModel, PathConfig, PathEvaluation, PathProblem, PlanPoint, Threat, TimedPath,
    TimedPoint, WindField, WindVector,
};

/// Rough deterministic terrain (sums of sines), 10 m cells.
fn rough(rows: usize, cols: usize) -> Arc<Dem> {
    let mut h = Vec::with_capacity(rows * cols);
    for r in 0..rows {
        for c in 0..cols {
            let (x, y) = (c as f64, r as f64);
            let v = 120.0
                + 60.0 * (x / 9.0).sin() * (y / 13.0).cos()
                + 15.0 * (x / 2.3 + y / 3.1).sin();
            h.push(v as f32);
        }
    }
    Arc::new(Dem::new(rows, cols, 10.0, 10.0, h, None).unwrap())
}

/// A tilted plane `h = h0 + gx·x + gy·y` at pixel centres (bilinear is exact on it).
fn plane(n: usize, cell_m: f64, h0: f64, gx: f64, gy: f64) -> Arc<Dem> {
    let mut h = Vec::with_capacity(n * n);
    for r in 0..n {
        for c in 0..n {
            let x = (c as f64 + 0.5) * cell_m;
            let y = (n as f64 - r as f64 - 0.5) * cell_m;
            h.push((h0 + gx * x + gy * y) as f32);
        }
    }
    Arc::new(Dem::new(n, n, cell_m, cell_m, h, None).unwrap())
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

/// Every number the invariance covers: objectives, scalar cost, violation, raw and
/// dimensionless amounts per group.
fn values(e: &PathEvaluation) -> Vec<(String, f64)> {
    let mut v: Vec<(String, f64)> = e
        .objective_names
        .iter()
        .zip(&e.objectives)
        .map(|(n, f)| (n.to_string(), *f))
        .collect();
    v.push(("scalar_cost".into(), e.scalar_cost));
    v.push(("violation".into(), e.violation));
    for g in &e.breakdown.groups {
        v.push((format!("{}.raw", g.name), g.raw));
        v.push((format!("{}.amount", g.name), g.amount));
    }
    v
}

fn differences(a: &PathEvaluation, b: &PathEvaluation) -> Vec<String> {
    values(a)
        .into_iter()
        .zip(values(b))
        .filter(|((_, x), (_, y))| !close(*x, *y))
        .map(|((n, x), (_, y))| format!("{n}: {x} vs {y}"))
        .collect()
}

/// A problem over rough terrain with threats, a 3 × 3 wind grid and an earlier UAV (so all
/// six groups exist), between fixed ends.
fn problem(model: CostModel) -> PathProblem {
    let dem = rough(90, 80); // 800 m × 900 m
    let v = |e: f64, n: f64| WindVector {
        east_mps: e,
        north_mps: n,
    };
    let start = PlanPoint::new(60.0, 80.0, 150.0);
    let goal = PlanPoint::new(720.0, 830.0, 140.0);
    let earlier = TimedPath {
        uav_id: "earlier".into(),
        points: vec![
            TimedPoint {
                x: 700.0,
                y: 100.0,
                z_abs_m: 300.0,
                t_s: 0.0,
            },
            TimedPoint {
                x: 100.0,
                y: 800.0,
                z_abs_m: 320.0,
                t_s: 70.0,
            },
        ],
    };
    let cfg = PathConfig {
        cost_model: model,
        n_nodes: 6,
        band: AltitudeBand {
            h_min_m: 100.0,
            h_max_m: 200.0,
        },
        threats: [
            (300.0, 400.0, 60.0),
            (520.0, 500.0, 80.0),
            (200.0, 700.0, 40.0),
        ]
        .iter()
        .map(|&(x, y, r)| Threat {
            x,
            y,
            radius_m: r,
            height_m: None,
        })
        .collect(),
        wind: WindField {
            rows: 3,
            cols: 3,
            vectors: vec![
                v(3.0, 1.0),
                v(-2.0, 4.0),
                v(5.0, -1.0),
                v(0.0, 6.0),
                v(9.0, 2.0),
                v(-4.0, -4.0),
                v(1.0, 1.0),
                v(12.0, 0.0),
                v(-3.0, 7.0),
            ],
        },
        separation_m: 30.0,
        earlier_paths: vec![earlier],
        ..PathConfig::new(start, goal)
    };
    PathProblem::new(cfg, dem).unwrap()
}

/// The polyline with a node inserted on segment `seg` (between the full point list's points
/// `seg` and `seg + 1`) at fraction `f` of its 3-D line, in absolute altitude.
fn with_inserted(p: &PathProblem, nodes: &[PlanPoint], seg: usize, f: f64) -> Vec<PlanPoint> {
    let dem = p.dem();
    let c = p.config();
    let all: Vec<PlanPoint> = std::iter::once(c.start)
        .chain(nodes.iter().copied())
        .chain(std::iter::once(c.goal))
        .collect();
    let z = |q: &PlanPoint| q.agl_m + dem.sample_bilinear(LocalPoint::new(q.x, q.y)).unwrap();
    let (a, b) = (all[seg], all[seg + 1]);
    let (za, zb) = (z(&a), z(&b));
    let (x, y) = (a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f);
    let zm = za + (zb - za) * f;
    let agl = zm - dem.sample_bilinear(LocalPoint::new(x, y)).unwrap();
    let mut out = nodes.to_vec();
    out.insert(seg, PlanPoint::new(x, y, agl));
    out
}

fn segment_length_3d(p: &PathProblem, nodes: &[PlanPoint], seg: usize) -> f64 {
    let e = p.evaluate_polyline(nodes).unwrap();
    let (a, b) = (&e.points[seg], &e.points[seg + 1]);
    ((b.x - a.x).powi(2) + (b.y - a.y).powi(2) + (b.z_abs_m - a.z_abs_m).powi(2)).sqrt()
}

/// Random free nodes inside the map (pixel-centre extent 5..795 × 5..895) and the band, some
/// directly above their predecessor (vertical segments).
fn polyline() -> impl Strategy<Value = Vec<PlanPoint>> {
    prop::collection::vec(
        (5.0..795.0f64, 5.0..895.0f64, 100.0..200.0f64, 0u8..8),
        1..14,
    )
    .prop_map(|raw| {
        let mut out: Vec<PlanPoint> = Vec::with_capacity(raw.len());
        for (x, y, agl, kind) in raw {
            match (kind, out.last()) {
                (0, Some(prev)) => out.push(PlanPoint::new(prev.x, prev.y, agl)),
                _ => out.push(PlanPoint::new(x, y, agl)),
            }
        }
        out
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10_000))]

    /// Spec §3a "Rule": inserting a node on a segment's own line (≥ 1 m from its ends) or
    /// duplicating a node changes no value beyond 1e-9 relative.
    #[test]
    fn flown_path_values_do_not_depend_on_node_spacing(
        nodes in polyline(),
        pick in 0.0..1.0f64,
        f in 0.0..1.0f64,
        duplicate in any::<bool>(),
    ) {
        let p = problem(CostModel::Firepath);
        let base = p.evaluate_polyline(&nodes).unwrap();
        let changed = if duplicate {
            let i = ((pick * nodes.len() as f64) as usize).min(nodes.len() - 1);
            let mut v = nodes.clone();
            v.insert(i, nodes[i]);
            v
        } else {
            let seg = ((pick * (nodes.len() + 1) as f64) as usize).min(nodes.len());
            let len = segment_length_3d(&p, &nodes, seg);
            prop_assume!(len > 2.0);
            // At least 1 m from either end.
            let f = (1.0 + f * (len - 2.0)) / len;
            with_inserted(&p, &nodes, seg, f)
        };
        let after = p.evaluate_polyline(&changed).unwrap();
        let diff = differences(&base, &after);
        prop_assert!(diff.is_empty(), "{:?}", diff);
        // The flown path is the same polyline (the duplicate is merged away).
        if duplicate {
            prop_assert_eq!(base.flown.len(), after.flown.len());
        }
    }
}

/// Under the paper model the same two operations change the values: node-summed F3 and F5,
/// F4 over free nodes (the defect revision 2 fixes; spec §3a "Why").
#[test]
fn paper_model_depends_on_node_spacing() {
    let p = problem(CostModel::Paper);
    let nodes = vec![
        PlanPoint::new(200.0, 300.0, 150.0),
        PlanPoint::new(450.0, 650.0, 170.0),
    ];
    let base = p.evaluate_polyline(&nodes).unwrap();
    let mut dup = nodes.clone();
    dup.insert(1, nodes[1]);
    let d1 = differences(&base, &p.evaluate_polyline(&dup).unwrap());
    assert!(d1.iter().any(|d| d.starts_with("F3_altitude_m")), "{d1:?}");
    let len = segment_length_3d(&p, &nodes, 1);
    let ins = with_inserted(&p, &nodes, 1, 0.5);
    assert!(len > 2.0);
    let d2 = differences(&base, &p.evaluate_polyline(&ins).unwrap());
    assert!(d2.iter().any(|d| d.starts_with("F5_wind")), "{d2:?}");
    // Revision 2 on the same cases: nothing changes.
    let q = problem(CostModel::Firepath);
    let b2 = q.evaluate_polyline(&nodes).unwrap();
    assert!(differences(&b2, &q.evaluate_polyline(&dup).unwrap()).is_empty());
    assert!(differences(&b2, &q.evaluate_polyline(&ins).unwrap()).is_empty());
}

/// A one-node configuration between `start` and `goal` with the given threats `(x, y, R)`
/// (calm air).
fn simple(start: PlanPoint, goal: PlanPoint, threats: &[(f64, f64, f64)]) -> PathConfig {
    PathConfig {
        n_nodes: 1,
        threats: threats
            .iter()
            .map(|&(x, y, r)| Threat {
                x,
                y,
                radius_m: r,
                height_m: None,
            })
            .collect(),
        ..PathConfig::new(start, goal)
    }
}

/// F1, F2 (once per threat, from the whole path) and F4 of an L-shaped level path over flat
/// ground, computed by hand.
#[test]
fn length_threat_and_turn_of_a_hand_built_path() {
    let dem = Arc::new(Dem::new(60, 60, 10.0, 10.0, vec![50.0; 3600], None).unwrap());
    // (100, 100) → (500, 100) → (500, 500), level at 150 m AGL; a collinear node at (300, 100).
    let start = PlanPoint::new(100.0, 100.0, 150.0);
    let goal = PlanPoint::new(500.0, 500.0, 150.0);
    // Threat A: centre (300, 150), R = 45: d_min = 50 → cost R + D + S − d = 56 − 50 = 6.
    // Threat B: centre (480, 120), R = 10: 20 m from both legs → counted once: 21 − 20 = 1
    // (the paper model counts it per segment: twice).
    let cfg = simple(start, goal, &[(300.0, 150.0, 45.0), (480.0, 120.0, 10.0)]);
    let p = PathProblem::new(cfg.clone(), dem.clone()).unwrap();
    let nodes = [
        PlanPoint::new(300.0, 100.0, 150.0),
        PlanPoint::new(500.0, 100.0, 150.0),
    ];
    let e = p.evaluate_polyline(&nodes).unwrap();
    assert!(close(e.objectives[0], 800.0), "{:?}", e.objectives);
    assert!(close(e.objectives[1], 7.0), "{:?}", e.objectives);
    // One 90° turn; level flight: F4 = π/2, the turn group 45° over the 45° limit: amount 1.
    assert!(close(e.objectives[3], FRAC_PI_2), "{:?}", e.objectives);
    let turn = e.breakdown.get("turn").unwrap();
    assert!(close(turn.amount, 1.0), "{turn:?}");
    // F3: every sample at 150 m AGL → 0; calm air → F5 = 0; clearance exact 150 m.
    assert!(close(e.objectives[2], 0.0) && e.objectives[4] == 0.0);
    assert!(close(e.min_clearance_m, 150.0));
    assert_eq!(e.violation, 1.0);
    let paper = PathProblem::new(
        PathConfig {
            cost_model: CostModel::Paper,
            ..cfg
        },
        dem,
    )
    .unwrap();
    let q = paper.evaluate_polyline(&nodes).unwrap();
    // The paper model counts per segment: A from both legs that touch (300, 100) and B from
    // both legs meeting near it: 6 + 6 + 1 + 1.
    assert!(close(q.objectives[1], 14.0), "{:?}", q.objectives);
}

/// F3 is the arc-length mean at 128 path-wide samples of the true AGL over a plane (where the
/// bilinear ground is exact), computed here independently; F5 the horizontal-length-weighted
/// mean of |Δφ|; the climb group length-weighted.
#[test]
fn altitude_wind_and_climb_of_a_path_over_a_plane() {
    let (h0, gx, gy) = (50.0, 0.1, 0.05);
    let dem = plane(100, 10.0, h0, gx, gy);
    let h = |x: f64, y: f64| h0 + gx * x + gy * y;
    let start = PlanPoint::new(100.0, 100.0, 150.0);
    let node = PlanPoint::new(500.0, 300.0, 110.0);
    let goal = PlanPoint::new(800.0, 700.0, 190.0);
    let wind = WindVector {
        east_mps: 4.0,
        north_mps: -3.0,
    };
    let cfg = PathConfig {
        n_nodes: 1,
        wind: WindField::uniform(wind),
        ..PathConfig::new(start, goal)
    };
    let p = PathProblem::new(cfg, dem).unwrap();
    let e = p.evaluate_polyline(&[node]).unwrap();
    let pts: Vec<[f64; 3]> = [start, node, goal]
        .iter()
        .map(|q| [q.x, q.y, q.agl_m + h(q.x, q.y)])
        .collect();
    let seg = |k: usize| {
        let (a, b) = (pts[k], pts[k + 1]);
        ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2) + (b[2] - a[2]).powi(2)).sqrt()
    };
    let (l0, l1) = (seg(0), seg(1));
    let total = l0 + l1;
    assert!(close(e.objectives[0], total));
    let mut sum = 0.0;
    for i in 0..128 {
        let s = (i as f64 + 0.5) * total / 128.0;
        let (k, f) = if s <= l0 {
            (0, s / l0)
        } else {
            (1, (s - l0) / l1)
        };
        let (a, b) = (pts[k], pts[k + 1]);
        let q: Vec<f64> = (0..3).map(|d| a[d] + (b[d] - a[d]) * f).collect();
        sum += (q[2] - h(q[0], q[1]) - 150.0).abs();
    }
    assert!(
        close(e.objectives[2], sum / 128.0),
        "{} vs {}",
        e.objectives[2],
        sum / 128.0
    );
    // A node-based F3 (|110 − 150| = 40) is far from it.
    assert!((e.objectives[2] - 40.0).abs() > 1.0);
    // F5: one region, so each segment has one deviation; weights = horizontal lengths.
    let hl = |k: usize| {
        ((pts[k + 1][0] - pts[k][0]).powi(2) + (pts[k + 1][1] - pts[k][1]).powi(2)).sqrt()
    };
    let dev = |k: usize| {
        heading_deviation_rad(
            pts[k + 1][0] - pts[k][0],
            pts[k + 1][1] - pts[k][1],
            wind,
            15.0,
        )
        .abs()
    };
    let want = (hl(0) * dev(0) + hl(1) * dev(1)) / (hl(0) + hl(1));
    assert!(
        close(e.objectives[4], want),
        "{} vs {want}",
        e.objectives[4]
    );
    // F4: turn between the legs' headings + |γ1 − γ0|.
    let head = |k: usize| (pts[k + 1][1] - pts[k][1]).atan2(pts[k + 1][0] - pts[k][0]);
    let gamma = |k: usize| (pts[k + 1][2] - pts[k][2]).atan2(hl(k));
    let theta = (head(1) - head(0)).abs();
    let theta = if theta > PI { 2.0 * PI - theta } else { theta };
    assert!(close(e.objectives[3], theta + (gamma(1) - gamma(0)).abs()));
    // Climb group: both climbs well below 45° → 0.
    assert_eq!(e.breakdown.get("climb").unwrap().amount, 0.0);
}

/// A vertical run is skipped for turns (its turn counted once, between its neighbours) and
/// its climb angles are ±π/2; the climb group weighs each segment by its share of the length.
#[test]
fn vertical_segments() {
    let dem = Arc::new(Dem::new(60, 60, 10.0, 10.0, vec![0.0; 3600], None).unwrap());
    let start = PlanPoint::new(100.0, 100.0, 150.0);
    let goal = PlanPoint::new(300.0, 300.0, 190.0);
    let cfg = PathConfig {
        n_nodes: 2,
        band: AltitudeBand {
            h_min_m: 100.0,
            h_max_m: 200.0,
        },
        ..PathConfig::new(start, goal)
    };
    let p = PathProblem::new(cfg, dem).unwrap();
    // East 200 m, straight up 40 m, then north 200 m.
    let nodes = [
        PlanPoint::new(300.0, 100.0, 150.0),
        PlanPoint::new(300.0, 100.0, 190.0),
    ];
    let e = p.evaluate_polyline(&nodes).unwrap();
    assert_eq!(e.turn_angles_rad.len(), 1);
    assert!(close(e.turn_angles_rad[0], FRAC_PI_2));
    // Climb changes: 0 → π/2 → 0.
    assert!(close(e.objectives[3], FRAC_PI_2 + PI));
    // Climb group: the vertical 40 m of 440 m are 45° over the limit: (40/440)·(45°/45°).
    let climb = e.breakdown.get("climb").unwrap();
    assert!(close(climb.amount, 40.0 / 440.0), "{climb:?}");
    // Splitting the vertical segment changes nothing.
    let split = [nodes[0], PlanPoint::new(300.0, 100.0, 170.0), nodes[1]];
    assert!(differences(&e, &p.evaluate_polyline(&split).unwrap()).is_empty());
}

/// The clearance group uses the exact lowest AGL along a segment: a level segment over a
/// ridge that lies between two nodes (which a node-only check would miss).
#[test]
fn clearance_between_nodes_is_exact() {
    // Flat 0 m ground with one 200 m high row of cells (a ridge running north-south).
    let n = 40;
    let mut h = vec![0.0f32; n * n];
    for r in 0..n {
        h[r * n + 20] = 200.0;
    }
    let dem = Arc::new(Dem::new(n, n, 10.0, 10.0, h, None).unwrap());
    let start = PlanPoint::new(50.0, 200.0, 150.0);
    let goal = PlanPoint::new(350.0, 200.0, 150.0);
    let p = PathProblem::new(
        PathConfig {
            n_nodes: 1,
            ..PathConfig::new(start, goal)
        },
        dem,
    )
    .unwrap();
    let e = p
        .evaluate_polyline(&[PlanPoint::new(100.0, 200.0, 150.0)])
        .unwrap();
    // The ridge peaks at its pixel centre x = 205 m: AGL 150 − 200 = −50 m.
    assert!(close(e.min_clearance_m, -50.0), "{}", e.min_clearance_m);
    let c = e.breakdown.get("clearance").unwrap();
    assert!(close(c.raw, 60.0) && close(c.amount, 6.0), "{c:?}");
}

/// Over a DEM whose voids stay no-fly, revision 2 adds the `void` group: the horizontal length
/// flown over void cells divided by the cell size; the clearance walk leaves void cells out.
/// The paper model still refuses a DEM with voids.
#[test]
fn void_cells_are_a_no_fly_group_under_revision_2() {
    // 40 × 40 cells of 10 m at 50 m; a void block of columns 18..=21 (x 180–220 m), rows
    // 10..=29 from the north (y 100–300 m).
    let n = 40;
    let mut h = vec![50.0f32; n * n];
    for r in 10..30 {
        for c in 18..22 {
            h[r * n + c] = -9999.0;
        }
    }
    let dem = Arc::new(Dem::new(n, n, 10.0, 10.0, h, Some(-9999.0)).unwrap());
    let start = PlanPoint::new(50.0, 200.0, 150.0);
    let goal = PlanPoint::new(350.0, 200.0, 150.0);
    let cfg = PathConfig {
        n_nodes: 1,
        ..PathConfig::new(start, goal)
    };
    let p = PathProblem::new(cfg.clone(), dem.clone()).unwrap();
    let groups: Vec<&str> = p.constraint_names().iter().map(String::as_str).collect();
    assert_eq!(
        groups,
        ["threat", "clearance", "turn", "climb", "wind", "void"]
    );
    // Straight across: 40 m over the void (x 180–220) → 4 cells.
    let across = p
        .evaluate_polyline(&[PlanPoint::new(200.0, 200.0, 150.0)])
        .unwrap();
    let v = across.breakdown.get("void").unwrap();
    assert!(close(v.raw, 40.0) && close(v.amount, 4.0), "{v:?}");
    assert!(!across.is_feasible());
    // Around it to the north (y 330 m): no void, and the clearance is measured on real ground.
    let around = p
        .evaluate_polyline(&[PlanPoint::new(200.0, 330.0, 150.0)])
        .unwrap();
    assert_eq!(around.breakdown.get("void").unwrap().amount, 0.0);
    assert_eq!(around.breakdown.get("clearance").unwrap().amount, 0.0);
    // The paper model keeps refusing voids.
    let paper = PathConfig {
        cost_model: CostModel::Paper,
        ..cfg
    };
    assert!(PathProblem::new(paper, dem).is_err());
}
