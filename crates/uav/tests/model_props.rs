//! Property tests of the firepath path model (spec `uav-model.md` §2–§4, §6) on synthetic DEMs
//! built here with `terrain::Dem::new`: encoding round trips, F1 of a straight path, F2 far from
//! threats, F5 in calm air, "violation > 0 iff a constraint is broken" group by group, the
//! pyramid clearance equal to the naive one, and the exact closest approach of timed polylines
//! against dense sampling.

use moo::{Evaluation, Problem};
use proptest::prelude::*;
use std::sync::Arc;
use terrain::Dem;
use uav::separation::closest_approach;
use uav::{
    AltitudeBand, ClearanceMethod, PathConfig, PathProblem, PlanPoint, ScalarPathProblem, Threat,
    TimedPath, TimedPoint, WindField, WindVector,
};

fn flat(rows: usize, cols: usize, cell_m: f64, h_m: f32) -> Arc<Dem> {
    Arc::new(Dem::new(rows, cols, cell_m, cell_m, vec![h_m; rows * cols], None).unwrap())
}

/// A tilted plane `h = h0 + gx·x + gy·y` sampled at pixel centres (bilinear is exact on it).
fn plane(rows: usize, cols: usize, cell_m: f64, h0: f64, gx: f64, gy: f64) -> Arc<Dem> {
    let mut h = Vec::with_capacity(rows * cols);
    for r in 0..rows {
        for c in 0..cols {
            let x = (c as f64 + 0.5) * cell_m;
            let y = (rows as f64 - r as f64 - 0.5) * cell_m;
            h.push((h0 + gx * x + gy * y) as f32);
        }
    }
    Arc::new(Dem::new(rows, cols, cell_m, cell_m, h, None).unwrap())
}

/// Rough deterministic terrain (sums of sines) for clearance comparisons.
fn rough(rows: usize, cols: usize, cell_m: f64) -> Arc<Dem> {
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
    Arc::new(Dem::new(rows, cols, cell_m, cell_m, h, None).unwrap())
}

fn eval(p: &PathProblem, x: &[f64]) -> Evaluation {
    let mut e = Evaluation::for_problem(p);
    moo::problem::evaluate_checked(p, x, &mut e).expect("finite objectives and amounts");
    e
}

fn rel_close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(1.0)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Nodes inside the box and band encode to a vector that decodes back to them; a vector in
    /// the bounds whose decoding needs no repair encodes back to itself.
    #[test]
    fn encode_decode_round_trip(
        seed_nodes in prop::collection::vec((300.0..3700.0f64, 300.0..3700.0f64, 100.0..200.0f64), 1..10),
        raw in prop::collection::vec((0.01..1.0f64, -1.0..1.0f64, -1.0..1.0f64), 1..10),
    ) {
        let dem = flat(200, 200, 20.0, 30.0);
        // Nodes → x → nodes.
        let n = seed_nodes.len();
        let cfg = PathConfig {
            n_nodes: n,
            ..PathConfig::new(PlanPoint::new(2000.0, 2000.0, 150.0), PlanPoint::new(2600.0, 2500.0, 170.0))
        };
        let p = PathProblem::new(cfg, Arc::clone(&dem)).unwrap();
        let nodes: Vec<PlanPoint> = seed_nodes.iter().map(|&(x, y, z)| PlanPoint::new(x, y, z)).collect();
        let x = p.encode(&nodes).unwrap();
        let back = p.decode(&x);
        for (a, b) in nodes.iter().zip(&back) {
            prop_assert!((a.x - b.x).abs() < 1e-8 && (a.y - b.y).abs() < 1e-8 && (a.agl_m - b.agl_m).abs() < 1e-8,
                "{a:?} vs {b:?}");
        }
        // x (in bounds, no repair needed) → nodes → x.
        let n = raw.len();
        let cfg = PathConfig {
            n_nodes: n,
            band: AltitudeBand { h_min_m: -5000.0, h_max_m: 5000.0 },
            ..PathConfig::new(PlanPoint::new(2000.0, 2000.0, 150.0), PlanPoint::new(2300.0, 2250.0, 170.0))
        };
        let p = PathProblem::new(cfg, dem).unwrap();
        let b = p.bounds();
        let x: Vec<f64> = raw
            .iter()
            .enumerate()
            .flat_map(|(j, &(r, psi, phi))| {
                let d = 3 * j;
                let mid = |k: usize, u: f64| {
                    let (lo, hi) = (b.lower()[d + k], b.upper()[d + k]);
                    (lo + hi) / 2.0 + u * (hi - lo) / 2.0
                };
                [r * b.upper()[d], mid(1, psi * 0.999), mid(2, phi * 0.999)]
            })
            .collect();
        let nodes = p.decode(&x);
        let again = p.encode(&nodes).unwrap();
        for (i, (a, b)) in x.iter().zip(&again).enumerate() {
            prop_assert!((a - b).abs() < 1e-7, "variable {i}: {a} vs {b}");
        }
    }

    /// Nodes evenly spaced on the start–goal line over a planar DEM (absolute altitude linear
    /// along the line) give F1 = the 3-D distance, F4 = 0 and no turn/climb violation.
    #[test]
    fn straight_path_length_is_3d_distance(
        // Gradients that are multiples of 1/64 keep the f32-stored plane exact.
        ix in -12i32..12, iy in -12i32..12,
        sx in 100.0..900.0f64, sy in 100.0..900.0f64,
        gxp in 100.0..900.0f64, gyp in 100.0..900.0f64,
        agl_s in 100.0..200.0f64, agl_g in 100.0..200.0f64,
        n in 1usize..15,
    ) {
        prop_assume!((sx - gxp).hypot(sy - gyp) > 50.0);
        let (gx, gy) = (f64::from(ix) / 64.0, f64::from(iy) / 64.0);
        let dem = plane(100, 100, 10.0, 300.0, gx, gy);
        let start = PlanPoint::new(sx, sy, agl_s);
        let goal = PlanPoint::new(gxp, gyp, agl_g);
        let cfg = PathConfig { n_nodes: n, ..PathConfig::new(start, goal) };
        let p = PathProblem::new(cfg, Arc::clone(&dem)).unwrap();
        let nodes: Vec<PlanPoint> = (1..=n)
            .map(|j| {
                let u = j as f64 / (n + 1) as f64;
                PlanPoint::new(sx + (gxp - sx) * u, sy + (gyp - sy) * u, agl_s + (agl_g - agl_s) * u)
            })
            .collect();
        let x = p.encode(&nodes).unwrap();
        let e = eval(&p, &x);
        let h = |q: PlanPoint| 300.0 + gx * q.x + gy * q.y + q.agl_m;
        let want = (gxp - sx).hypot(gyp - sy).hypot(h(goal) - h(start));
        prop_assert!(rel_close(e.objectives[0], want, 1e-9), "F1 {} vs {want}", e.objectives[0]);
        prop_assert!(e.objectives[3].abs() < 1e-6, "F4 = {}", e.objectives[3]);
        prop_assert_eq!(e.constraints[2], 0.0); // turn
    }

    /// A path kept in the west half never pays for threats placed beyond R + D + S east of
    /// it; F5 is exactly 0 in calm air whatever the path.
    #[test]
    fn threats_far_away_cost_nothing_and_calm_air_has_no_deviation(
        x in prop::collection::vec(-2.0..2.0f64, 18),
        threats in prop::collection::vec((0.0..400.0f64, 0.0..1000.0f64, 0.0..80.0f64), 0..6),
    ) {
        let dem = rough(100, 100, 10.0);
        let cfg0 = PathConfig {
            n_nodes: 6,
            ..PathConfig::new(PlanPoint::new(100.0, 100.0, 150.0), PlanPoint::new(400.0, 900.0, 150.0))
        };
        // The map is 1000 m wide and nodes are clamped to its pixel centres (x ≤ 995 m), so a
        // threat centred east of x = 1000 + R + D + S is always farther than R + D + S.
        let mut cfg = cfg0.clone();
        cfg.threats = threats
            .iter()
            .map(|&(dx, y, r)| Threat { x: 1000.0 + dx + r + 11.0 + 1e-6, y, radius_m: r, height_m: None })
            .collect();
        let p = PathProblem::new(cfg, Arc::clone(&dem)).unwrap();
        let xs: Vec<f64> = x.iter().enumerate().map(|(i, v)| {
            let b = p.bounds();
            b.lower()[i] + (v + 2.0) / 4.0 * b.width(i) * 1.5 - 0.25 * b.width(i)
        }).collect();
        let e = eval(&p, &xs);
        prop_assert_eq!(e.objectives[1], 0.0);
        prop_assert_eq!(e.constraints[0], 0.0);
        prop_assert_eq!(e.objectives[4], 0.0);
        prop_assert_eq!(e.constraints[4], 0.0);
    }

    /// Pyramid clearance gives exactly the naive amounts.
    #[test]
    fn pyramid_clearance_equals_naive(x in prop::collection::vec(-1.0..2.0f64, 24), lo in 0.0..150.0f64) {
        let dem = rough(120, 90, 5.0);
        let cfg = PathConfig {
            n_nodes: 8,
            band: AltitudeBand { h_min_m: lo, h_max_m: lo + 60.0 },
            uav: uav::UavParams { min_clearance_m: 40.0, ..Default::default() },
            ..PathConfig::new(PlanPoint::new(30.0, 30.0, 150.0), PlanPoint::new(420.0, 560.0, 150.0))
        };
        let fast = PathProblem::new(cfg, dem).unwrap();
        let naive = fast.clone().with_clearance_method(ClearanceMethod::Naive);
        let b = fast.bounds().clone();
        let xs: Vec<f64> = x.iter().enumerate().map(|(i, v)| b.lower()[i] + v * b.width(i)).collect();
        let (a, c) = (eval(&fast, &xs), eval(&naive, &xs));
        prop_assert_eq!(a.constraints, c.constraints);
        prop_assert_eq!(a.objectives, c.objectives);
    }

    /// Each constraint group is positive exactly when the path is built to break it; the
    /// violation is positive iff any is broken (spec §4).
    #[test]
    fn violation_iff_a_constraint_is_broken(flags in 0u8..64, jitter in -20.0..20.0f64) {
        let broken = |k: u8| flags & (1 << k) != 0;
        let (threat, clearance, turn, climb, wind, separation) =
            (broken(0), broken(1), broken(2), broken(3), broken(4), broken(5));
        // 1.5 km × 1 km, 10 m cells; a wall 400 m high across x ∈ [740, 760] m if clearance.
        let (rows, cols, cell) = (100usize, 150usize, 10.0);
        let mut h = vec![0.0f32; rows * cols];
        if clearance {
            for r in 0..rows {
                h[r * cols + 74] = 400.0;
                h[r * cols + 75] = 400.0;
            }
        }
        let dem = Arc::new(Dem::new(rows, cols, cell, cell, h, None).unwrap());
        let y0 = 500.0 + jitter;
        let start = PlanPoint::new(100.0, y0, 150.0);
        let goal = PlanPoint::new(1300.0, y0, 150.0);
        let n = 11;
        let nodes: Vec<PlanPoint> = (1..=n)
            .map(|j| {
                let x = 100.0 + 100.0 * j as f64;
                let y = if turn && j == 4 { y0 + 150.0 } else { y0 };
                let agl = if climb && j == 2 { 290.0 } else { 150.0 };
                PlanPoint::new(x, y, agl)
            })
            .collect();
        let mut cfg = PathConfig {
            n_nodes: n,
            band: AltitudeBand { h_min_m: 100.0, h_max_m: 300.0 },
            threats: vec![Threat {
                x: 150.0,
                y: if threat { y0 } else { y0 + 400.0 },
                radius_m: 10.0,
                height_m: None,
            }],
            wind: if wind {
                WindField::uniform(WindVector { east_mps: 0.0, north_mps: -20.0 })
            } else {
                WindField::calm()
            },
            ..PathConfig::new(start, goal)
        };
        let alone = PathProblem::new(cfg.clone(), Arc::clone(&dem)).unwrap();
        let x = alone.encode(&nodes).unwrap();
        let own = alone.timed_path("self", &x);
        let shift = |dz: f64, dy: f64| TimedPath {
            uav_id: "earlier".into(),
            points: own.points.iter().map(|q| TimedPoint { z_abs_m: q.z_abs_m + dz, y: q.y + dy, ..*q }).collect(),
        };
        cfg.earlier_paths = vec![if separation { shift(10.0, 0.0) } else { shift(0.0, 500.0) }];
        let p = PathProblem::new(cfg, dem).unwrap();
        let e = eval(&p, &x);
        let names = p.constraint_names();
        let want = [threat, clearance, turn, climb, wind, separation];
        prop_assert_eq!(names.len(), 6);
        for (k, (&c, &w)) in e.constraints.iter().zip(&want).enumerate() {
            prop_assert_eq!(c > 0.0, w, "group {} amount {} (flags {:06b})", names[k], c, flags);
        }
        prop_assert_eq!(e.violation() > 0.0, flags != 0);
        // The detailed view agrees, and the scalar wrapper keeps the same groups.
        let d = p.evaluate_detailed(&x);
        prop_assert_eq!(d.is_feasible(), flags == 0);
        prop_assert_eq!(&d.objectives, &e.objectives);
        if clearance {
            prop_assert!(d.min_clearance_m < 10.0);
        } else {
            prop_assert!((d.min_clearance_m - 150.0).abs() < 1e-9, "{}", d.min_clearance_m);
        }
        let s = ScalarPathProblem::new(p);
        let mut se = Evaluation::for_problem(&s);
        s.evaluate(&x, &mut se);
        prop_assert_eq!(se.constraints, e.constraints);
        prop_assert!(se.objectives[0].is_finite());
    }

    /// The exact closest approach equals dense sampling of the two timed polylines (and is
    /// never above it), and the reported time reproduces the distance.
    #[test]
    fn closest_approach_matches_dense_sampling(
        a in prop::collection::vec((-100.0..100.0f64, -100.0..100.0f64, -50.0..50.0f64, 0.0..10.0f64), 1..6),
        b in prop::collection::vec((-100.0..100.0f64, -100.0..100.0f64, -50.0..50.0f64, 0.0..10.0f64), 1..6),
    ) {
        let timed = |v: &[(f64, f64, f64, f64)]| -> Vec<TimedPoint> {
            let mut t = 0.0;
            v.iter().enumerate().map(|(i, &(x, y, z, dt))| {
                if i > 0 { t += dt; }
                TimedPoint { x, y, z_abs_m: z, t_s: t }
            }).collect()
        };
        let (pa, pb) = (timed(&a), timed(&b));
        let at = |p: &[TimedPoint], t: f64| -> [f64; 3] {
            let last = p[p.len() - 1];
            if t >= last.t_s { return [last.x, last.y, last.z_abs_m]; }
            let k = p.iter().rposition(|q| q.t_s <= t).unwrap();
            let (q0, q1) = (p[k], p[k + 1]);
            let u = (t - q0.t_s) / (q1.t_s - q0.t_s);
            [q0.x + (q1.x - q0.x) * u, q0.y + (q1.y - q0.y) * u, q0.z_abs_m + (q1.z_abs_m - q0.z_abs_m) * u]
        };
        let dist = |t: f64| {
            let (u, v) = (at(&pa, t), at(&pb, t));
            ((u[0] - v[0]).powi(2) + (u[1] - v[1]).powi(2) + (u[2] - v[2]).powi(2)).sqrt()
        };
        let c = closest_approach(&pa, &pb);
        let t_end = pa.last().unwrap().t_s.max(pb.last().unwrap().t_s);
        let steps = 20_000;
        let mut dense = f64::INFINITY;
        for i in 0..=steps {
            dense = dense.min(dist(t_end * i as f64 / steps as f64));
        }
        // Max relative speed bounds the sampling error: |Δd| ≤ v_max · Δt / 2.
        let speed = |p: &[TimedPoint]| p.windows(2).filter(|w| w[1].t_s > w[0].t_s).map(|w| {
            ((w[1].x - w[0].x).powi(2) + (w[1].y - w[0].y).powi(2) + (w[1].z_abs_m - w[0].z_abs_m).powi(2)).sqrt()
                / (w[1].t_s - w[0].t_s)
        }).fold(0.0, f64::max);
        let slack = (speed(&pa) + speed(&pb)) * t_end / steps as f64 + 1e-9;
        prop_assert!(c.distance <= dense + 1e-9, "exact {} above sampled {dense}", c.distance);
        prop_assert!(dense - c.distance <= slack, "exact {} vs sampled {dense} (slack {slack})", c.distance);
        prop_assert!((dist(c.t_s) - c.distance).abs() < 1e-6, "at t = {}: {} vs {}", c.t_s, dist(c.t_s), c.distance);
    }
}

#[test]
fn invalid_configurations_are_errors_naming_the_field() {
    let dem = flat(50, 50, 10.0, 0.0);
    let base = PathConfig::new(
        PlanPoint::new(50.0, 50.0, 150.0),
        PlanPoint::new(400.0, 400.0, 150.0),
    );
    let err = |cfg: PathConfig| {
        PathProblem::new(cfg, Arc::clone(&dem))
            .unwrap_err()
            .to_string()
    };
    let same = PathConfig {
        goal: base.start,
        ..base.clone()
    };
    assert!(err(same).contains("start = goal"));
    assert!(err(PathConfig {
        n_nodes: 0,
        ..base.clone()
    })
    .contains("n_nodes = 0"));
    let band = PathConfig {
        band: AltitudeBand {
            h_min_m: 200.0,
            h_max_m: 100.0,
        },
        ..base.clone()
    };
    assert!(err(band).contains("h_min_m = 200"));
    let neg = PathConfig {
        threats: vec![Threat {
            x: 1.0,
            y: 1.0,
            radius_m: -3.0,
            height_m: None,
        }],
        ..base.clone()
    };
    assert!(err(neg).contains("threats[0].radius_m = -3"));
    let nan = PathConfig {
        start: PlanPoint::new(f64::NAN, 50.0, 150.0),
        ..base.clone()
    };
    assert!(err(nan).contains("start.x = NaN"));
    let off = PathConfig {
        goal: PlanPoint::new(4000.0, 50.0, 150.0),
        ..base.clone()
    };
    assert!(err(off).contains("goal.x = 4000"));
    let wind = PathConfig {
        wind: WindField {
            rows: 2,
            cols: 2,
            vectors: vec![],
        },
        ..base.clone()
    };
    assert!(err(wind).contains("wind.vectors"));
    let speed = PathConfig {
        uav: uav::UavParams {
            airspeed_mps: 0.0,
            ..Default::default()
        },
        ..base.clone()
    };
    assert!(err(speed).contains("uav.airspeed_mps = 0"));
    let mut h = vec![0.0f32; 2500];
    h[77] = -9999.0;
    let voids = Arc::new(Dem::new(50, 50, 10.0, 10.0, h, Some(-9999.0)).unwrap());
    // The paper model refuses voids; revision 2 makes them a no-fly `void` group.
    let paper = PathConfig {
        cost_model: uav::CostModel::Paper,
        ..base.clone()
    };
    let e = PathProblem::new(paper, voids.clone())
        .unwrap_err()
        .to_string();
    assert!(e.contains("NoData at row 1, column 27"), "{e}");
    let p = PathProblem::new(base, voids).unwrap();
    assert_eq!(
        p.constraint_names().last().map(String::as_str),
        Some("void")
    );
}

#[test]
fn out_of_bounds_and_non_finite_decision_values_are_repaired() {
    let dem = rough(60, 60, 10.0);
    let cfg = PathConfig {
        n_nodes: 4,
        ..PathConfig::new(
            PlanPoint::new(50.0, 50.0, 150.0),
            PlanPoint::new(500.0, 500.0, 150.0),
        )
    };
    let p = PathProblem::new(cfg, dem).unwrap();
    let x = [
        1e9,
        3.0,
        -7.0,
        f64::NAN,
        0.0,
        0.0,
        f64::INFINITY,
        1.0,
        1.0,
        -5.0,
        f64::NEG_INFINITY,
        2.0,
    ];
    let e = eval(&p, &x);
    assert!(e.objectives.iter().all(|f| f.is_finite()));
    for node in p.decode(&x) {
        assert!(
            (5.0..=595.0).contains(&node.x) && (5.0..=595.0).contains(&node.y),
            "{node:?}"
        );
        assert!((100.0..=200.0).contains(&node.agl_m), "{node:?}");
    }
}

/// The scalar wrapper's objective is `Σ b_k F̂_k` with the fixed scales — spec §7's for the
/// paper model, §3a's (per path, not per node) for revision 2 — and it keeps the inner
/// problem's constraint groups.
#[test]
fn scalar_cost_uses_the_fixed_scales_of_spec_section_7() {
    for model in [uav::CostModel::Paper, uav::CostModel::Firepath] {
        scalar_cost_scales(model);
    }
}

fn scalar_cost_scales(model: uav::CostModel) {
    let dem = rough(80, 80, 10.0);
    let (start, goal) = (
        PlanPoint::new(40.0, 60.0, 120.0),
        PlanPoint::new(700.0, 650.0, 180.0),
    );
    let n = 6;
    let cfg = PathConfig {
        cost_model: model,
        n_nodes: n,
        threats: vec![Threat {
            x: 400.0,
            y: 350.0,
            radius_m: 60.0,
            height_m: None,
        }],
        wind: WindField::uniform(WindVector {
            east_mps: 3.0,
            north_mps: -2.0,
        }),
        ..PathConfig::new(start, goal)
    };
    let p = PathProblem::new(cfg, dem).unwrap();
    let s = ScalarPathProblem::new(p.clone());
    assert_eq!(s.n_obj(), 1);
    assert_eq!(s.constraint_names(), p.constraint_names());
    let b = p.bounds().clone();
    for k in 0..20 {
        let x: Vec<f64> = (0..p.n_var())
            .map(|d| b.lower()[d] + b.width(d) * ((k * 7 + d * 3) % 11) as f64 / 10.0)
            .collect();
        let e = eval(&p, &x);
        let f = &e.objectives;
        let d3 = (660.0f64 * 660.0 + 590.0 * 590.0 + 60.0 * 60.0).sqrt();
        let nf = n as f64;
        let pi = std::f64::consts::PI;
        let want = if model == uav::CostModel::Paper {
            0.25 * f[0] / d3
                + 0.25 * f[1] / (10.0 * (nf + 1.0))
                + 0.15 * f[2] / (nf * 50.0)
                + 0.15 * f[3] / (pi * nf)
                + 0.20 * f[4] / (pi * (nf + 1.0))
        } else {
            // One threat: S · 1; half band 50 m; π for F4 and F5.
            0.25 * f[0] / d3
                + 0.25 * f[1] / 10.0
                + 0.15 * f[2] / 50.0
                + 0.15 * f[3] / pi
                + 0.20 * f[4] / pi
        };
        let mut se = Evaluation::for_problem(&s);
        s.evaluate(&x, &mut se);
        assert!(
            rel_close(se.objectives[0], want, 1e-12),
            "{} vs {want}",
            se.objectives[0]
        );
        assert_eq!(se.constraints, e.constraints);
        let d = p.evaluate_detailed(&x);
        assert!(rel_close(d.scalar_cost, want, 1e-12));
        assert_eq!(d.points.len(), n + 2);
        assert_eq!(d.segments.len(), d.flown.len() - 1);
        if model == uav::CostModel::Paper {
            assert_eq!(d.flown.len(), n + 2);
        }
        assert_eq!(
            d.last_segment_length,
            d.segments[d.segments.len() - 1].length_m
        );
        // Absolute altitude = AGL + ground, and the time runs at airspeed along the 3-D length.
        for w in d.points.windows(2) {
            assert!((w[1].z_abs_m - w[1].agl_m - w[1].ground_m).abs() < 1e-9);
            let len = ((w[1].x - w[0].x).powi(2)
                + (w[1].y - w[0].y).powi(2)
                + (w[1].z_abs_m - w[0].z_abs_m).powi(2))
            .sqrt();
            assert!(rel_close(w[1].t_s - w[0].t_s, len / 15.0, 1e-9));
        }
        let groups: Vec<&str> = d.breakdown.groups.iter().map(|g| g.name.as_str()).collect();
        assert_eq!(groups, ["threat", "clearance", "turn", "climb", "wind"]);
        let clear = d.breakdown.get("clearance").unwrap();
        assert!(rel_close(clear.amount, clear.raw / 10.0, 1e-12));
    }
}

/// A parity problem gains a `separation` group (frame units) only with earlier paths.
#[test]
fn parity_separation_group_only_with_earlier_paths() {
    let dem = flat(100, 120, 5.0, 50.0);
    let cfg = PathConfig {
        cost_model: uav::CostModel::SpsoParity,
        n_nodes: 5,
        ..PathConfig::new(
            PlanPoint::new(10.0, 90.0, 150.0),
            PlanPoint::new(110.0, 10.0, 150.0),
        )
    };
    let alone = PathProblem::new(cfg.clone(), Arc::clone(&dem)).unwrap();
    assert_eq!(alone.constraint_names(), ["threat"]);
    assert_eq!(alone.n_obj(), 4);
    let nodes: Vec<PlanPoint> = (1..=5)
        .map(|j| {
            let u = j as f64 / 6.0;
            PlanPoint::new(10.0 + 100.0 * u, 90.0 - 80.0 * u, 150.0)
        })
        .collect();
    let x = alone.encode(&nodes).unwrap();
    let mut path = alone.timed_path("a", &x);
    for q in &mut path.points {
        q.z_abs_m += 12.0;
    }
    let with = PathProblem::new(
        PathConfig {
            earlier_paths: vec![path],
            ..cfg
        },
        dem,
    )
    .unwrap();
    assert_eq!(with.constraint_names(), ["threat", "separation"]);
    let e = eval(&with, &x);
    // Same timing, 12 m above: the deficit is 30 − 12 = 18 (not normalized in parity).
    assert!(
        (e.constraints[1] - 18.0).abs() < 1e-9,
        "{:?}",
        e.constraints
    );
    let d = with.evaluate_detailed(&x);
    assert!((d.separations[0].min_distance - 12.0).abs() < 1e-9);
    assert_eq!(
        d.spso.unwrap().cost_display(),
        format!("{}", d.spso.unwrap().cost)
    );
}
