//! A small synthetic scene shared by the integration tests and the `sample_figures` example:
//! seeded synthetic terrain, the paper's five threats (Table 1), two UAVs with Pareto sets,
//! a 2 × 2 wind grid, a front, convergence curves and a three-algorithm comparison.
#![allow(dead_code)]

use terrain::synthetic::{generate, SyntheticParams};
use terrain::{Dem, LocalPoint};
use viz::*;

/// Objective names with units (spec `uav-model.md` §3).
pub fn objective_names() -> Vec<String> {
    [
        "F1 length (m)",
        "F2 threat (m)",
        "F3 altitude (m)",
        "F4 smoothness (rad)",
        "F5 wind (rad)",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

/// Synthetic terrain: `side × side` cells of `cell_m`.
pub fn dem(side: usize, cell_m: f64) -> Dem {
    generate(&SyntheticParams {
        rows: side,
        cols: side,
        cell_m,
        ..SyntheticParams::default()
    })
    .unwrap()
}

/// A wavy path from `a` to `b` flying `agl_m` above the ground.
pub fn path(dem: &Dem, a: (f64, f64), b: (f64, f64), wiggle: f64, agl_m: f64) -> Vec<[f64; 3]> {
    let n = 13;
    (0..=n)
        .map(|k| {
            let t = k as f64 / n as f64;
            let (dx, dy) = (b.0 - a.0, b.1 - a.1);
            let off = wiggle * (std::f64::consts::PI * t).sin() * (3.0 * t).cos();
            let len = dx.hypot(dy);
            let (x, y) = (a.0 + t * dx - off * dy / len, a.1 + t * dy + off * dx / len);
            let g = dem.sample_bilinear(LocalPoint::new(x, y)).unwrap();
            [x, y, g + agl_m + 30.0 * (5.0 * t).sin()]
        })
        .collect()
}

/// Two UAVs' Pareto sets over `dem` (extent `w` metres square), `n` solutions each.
pub fn path_sets(dem: &Dem, n: usize) -> Vec<PathSet> {
    let w = dem.extent_m().width_m();
    let ends = [((0.06, 0.06), (0.94, 0.9)), ((0.08, 0.9), (0.93, 0.1))];
    ends.iter()
        .enumerate()
        .map(|(u, &(a, b))| {
            let a = (a.0 * w, a.1 * w);
            let b = (b.0 * w, b.1 * w);
            let paths: Vec<Vec<[f64; 3]>> = (0..n)
                .map(|k| {
                    path(
                        dem,
                        a,
                        b,
                        (k as f64 - n as f64 / 2.0) * 0.03 * w,
                        120.0 + 5.0 * k as f64,
                    )
                })
                .collect();
            let objectives = (0..n)
                .map(|k| {
                    let t = k as f64 / (n.max(2) - 1) as f64;
                    vec![
                        1.3 * w + 0.4 * w * t,
                        40.0 * (1.0 - t).powi(2),
                        300.0 + 200.0 * (t * 7.0).sin().abs(),
                        2.0 + 3.0 * (1.0 - t),
                        0.5 + t * t,
                    ]
                })
                .collect();
            let feasible: Vec<bool> = (0..n).map(|k| k % 7 != 3).collect();
            let members = paths
                .iter()
                .zip(&feasible)
                .map(|(p, &ok)| member(dem, p, ok, u > 0))
                .collect();
            PathSet {
                uav_label: format!("UAV {}", u + 1),
                paths,
                objectives,
                feasible,
                chosen: n / 3,
                members,
                speed_mps: 12.0,
            }
        })
        .collect()
}

/// A fake WGS84 position of a model-frame point: 50° N, 10° E at the south-west corner.
pub fn wgs84(x_m: f64, y_m: f64, alt_m: f64) -> [f64; 3] {
    let lat = 50.0 + y_m / 111_320.0;
    let lon = 10.0 + x_m / (111_320.0 * 50f64.to_radians().cos());
    [lat, lon, alt_m]
}

/// The detail of one member: its length, lowest AGL, a separation for later drones, the
/// constraint groups and a mission in fake WGS84.
pub fn member(dem: &Dem, p: &[[f64; 3]], feasible: bool, later: bool) -> MemberInfo {
    let length_m = p
        .windows(2)
        .map(|w| {
            ((w[1][0] - w[0][0]).powi(2)
                + (w[1][1] - w[0][1]).powi(2)
                + (w[1][2] - w[0][2]).powi(2))
            .sqrt()
        })
        .sum();
    let agl = |q: &[f64; 3]| q[2] - dem.sample_bilinear(LocalPoint::new(q[0], q[1])).unwrap();
    let min_clearance_m = p.iter().map(agl).fold(f64::INFINITY, f64::min);
    let ground0 = p[0][2] - agl(&p[0]);
    MemberInfo {
        length_m,
        min_clearance_m,
        min_separation_m: later.then_some(84.5),
        constraints: vec![
            ConstraintStatus {
                name: "threat".into(),
                amount: if feasible { 0.0 } else { 0.25 },
                binding: !feasible,
                note: if feasible {
                    String::new()
                } else {
                    "inside T2 by 12.0 m".into()
                },
            },
            ConstraintStatus {
                name: "clearance".into(),
                amount: 0.0,
                binding: min_clearance_m < 12.0,
                note: format!("min clearance {min_clearance_m:.1} m against 10 m"),
            },
        ],
        home_wgs84: Some(wgs84(p[0][0], p[0][1], ground0)),
        waypoints_wgs84: p.iter().map(|q| wgs84(q[0], q[1], q[2])).collect(),
        // return to launch: MAV_CMD_NAV_RETURN_TO_LAUNCH, no position
        mission_end: Some(viz::MissionEndItem {
            command: 20,
            plan_frame: 2,
            wpl_frame: 3,
            position_wgs84: None,
        }),
    }
}

/// The scene over `dem` whose paths are the chosen members of `sets`.
pub fn scene<'a>(dem: &'a Dem, sets: &[PathSet]) -> Scene<'a> {
    let s = dem.extent_m().width_m() / 1000.0;
    Scene {
        title: "Synthetic terrain — two UAVs".into(),
        terrain: dem,
        threats: [
            (60.0, 350.0, 500.0),
            (70.0, 600.0, 200.0),
            (80.0, 500.0, 350.0),
            (70.0, 350.0, 200.0),
            (70.0, 700.0, 550.0),
        ]
        .iter()
        .map(|&(r, x, y)| ThreatCylinder {
            center_x_m: x * s,
            center_y_m: y * s,
            radius_m: r * s,
            height_m: 520.0,
            margin_m: 11.0,
        })
        .collect(),
        paths: sets
            .iter()
            .map(|ps| PathLine {
                label: ps.uav_label.clone(),
                points: ps.paths[ps.chosen].clone(),
                band_agl: AglBand {
                    min_m: 100.0,
                    max_m: 200.0,
                    clearance_m: 10.0,
                },
            })
            .collect(),
        wind: Some(WindGrid {
            rows: 2,
            cols: 2,
            vectors: vec![
                WindVector {
                    east_mps: 4.0,
                    north_mps: 1.0,
                },
                WindVector {
                    east_mps: 2.0,
                    north_mps: -3.0,
                },
                WindVector {
                    east_mps: -1.0,
                    north_mps: 2.5,
                },
                WindVector {
                    east_mps: 3.0,
                    north_mps: 3.0,
                },
            ],
        }),
    }
}

/// The Pareto front of the first path set.
pub fn front(set: &PathSet) -> ParetoFront {
    ParetoFront {
        title: format!("{} — Pareto front", set.uav_label),
        objective_names: objective_names(),
        points: set.objectives.clone(),
        feasible: set.feasible.clone(),
        chosen: Some(set.chosen),
        color_index: 0,
    }
}

/// Three convergence curves.
pub fn curves() -> Vec<Convergence> {
    ["PVDE-MOJS", "MOJS", "MOPSO"]
        .iter()
        .enumerate()
        .map(|(a, name)| Convergence {
            label: name.to_string(),
            x: (0..=200).map(f64::from).collect(),
            y: (0..=200)
                .map(|i| {
                    0.9 - 0.1 * a as f64 - 0.6 * (-(f64::from(i)) / (30.0 + 20.0 * a as f64)).exp()
                })
                .collect(),
            y_label: "hypervolume (normalised)".into(),
        })
        .collect()
}

/// Three algorithms' fronts.
pub fn comparison(sets: &[PathSet]) -> FrontComparison {
    let shifted = |d: f64| -> Vec<Vec<f64>> {
        sets[0]
            .objectives
            .iter()
            .map(|o| o.iter().map(|v| v * (1.0 + 0.05 * d) + d).collect())
            .collect()
    };
    FrontComparison {
        title: "Pareto fronts of three algorithms".into(),
        objective_names: objective_names(),
        algorithms: vec![
            ("PVDE-MOJS".into(), shifted(0.0)),
            ("MOJS".into(), shifted(1.0)),
            ("MOPSO".into(), shifted(2.5)),
        ],
    }
}

/// The report for `scene` and `sets`.
pub fn report<'a>(scene: &'a Scene<'a>, sets: Vec<PathSet>) -> Report<'a> {
    let rows = sets
        .iter()
        .map(|ps| {
            let o = &ps.objectives[ps.chosen];
            vec![
                ps.uav_label.clone(),
                format!("{:.1}", o[0]),
                format!("{:.2}", o[1]),
                format!("{}", ps.paths.len()),
                "yes <b>".into(),
            ]
        })
        .collect();
    Report {
        scene,
        path_sets: sets,
        objective_names: objective_names(),
        summary_header: vec![
            "UAV".into(),
            "F1 length (m)".into(),
            "F2 threat (m)".into(),
            "Pareto set size".into(),
            "feasible".into(),
        ],
        summary_rows: rows,
        notes: vec!["seed 1; synthetic terrain".into()],
        geofence_wgs84: scene
            .threats
            .iter()
            .map(|t| {
                let w = wgs84(t.center_x_m, t.center_y_m, 0.0);
                [w[0], w[1], t.radius_m]
            })
            .collect(),
    }
}
