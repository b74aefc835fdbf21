//! The path problems the engine optimizes (spec `uav-model.md` §2–§7, `algorithms.md` §3.6):
//! [`PathProblem`] (multi-objective: F1–F5 of the firepath model, or J1, J2_fin, J3, J4 of the
//! SPSO parity model) and [`ScalarPathProblem`] (one objective, the scalar cost of §7 / §5, for
//! single-objective Jellyfish Search; compared as (violation, cost) by the engine's constrained
//! domination). The scalar cost is the paper's fitness Eq. (10) with the fixed scales of spec §7.
//!
//! Evaluation is allocation-free: the buffers live in a thread-local scratch, sized on first use
//! per thread. [`PathProblem::evaluate_detailed`] gives everything a report or the CLI needs.

use crate::config::{CostModel, PathConfig, PlanPoint, TimedPath, TimedPoint};
use crate::constraints::{
    firepath_groups, normalize, parity_groups, ConstraintBreakdown, GroupAmount,
};
use crate::encoding::{AzimuthCentre, ClampBox, SphericalEncoding};
use crate::flown_path::FlownScratch;
use crate::objectives::{ClearanceMethod, FirepathScratch, ModelParts, SegmentData};
use crate::seeding::{seeds_for, SeedReport, SeedingMode};
use crate::separation::closest_approach;
use crate::spso_parity::{ParityModel, ParityScratch, SpsoTerms};
use crate::wind::WindMap;
use crate::ModelError;
use moo::{Bounds, Evaluation, Problem};
use std::cell::RefCell;
use std::f64::consts::PI;
use std::sync::{Arc, Mutex, Weak};
use terrain::clearance::MaxPyramid;
use terrain::Dem;

/// Objective names of the firepath model (units in the names).
pub const FIREPATH_OBJECTIVES: [&str; 5] = [
    "F1_length_m",
    "F2_threat_m",
    "F3_altitude_m",
    "F4_smoothness_rad",
    "F5_wind_deviation_rad",
];
/// Objective names of the SPSO parity model.
pub const PARITY_OBJECTIVES: [&str; 4] = [
    "J1_length",
    "J2_threat_fin",
    "J3_altitude_m",
    "J4_smoothness_deg",
];

/// Most constraint groups a problem declares (five + void + separation).
const MAX_GROUPS: usize = 7;

#[derive(Debug, Default)]
struct Scratch {
    nodes: Vec<PlanPoint>,
    flown: FlownScratch,
    fire: FirepathScratch,
    parity: ParityScratch,
    timed: Vec<TimedPoint>,
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// What a problem derives from its whole DEM: the max-height pyramid (firepath model) and the
/// DEM maximum. Each costs a pass over every cell (about 5 ms together on the SPSO DEM, more
/// than a fleet's optimizer overhead), and a fleet builds one problem per UAV on the same
/// `Arc<Dem>`, so they are kept per DEM (by `Arc` identity; a `Weak` never keeps a DEM alive
/// and a dropped DEM's entry is removed) and shared. The values are exactly what a fresh
/// computation gives: the DEM behind an `Arc` is immutable.
struct TerrainAux {
    dem: Weak<Dem>,
    pyramid: Option<Arc<MaxPyramid>>,
    max_m: f64,
}

static TERRAIN_AUX: Mutex<Vec<TerrainAux>> = Mutex::new(Vec::new());

fn terrain_aux(dem: &Arc<Dem>, want_pyramid: bool) -> (Option<Arc<MaxPyramid>>, f64) {
    // A panic elsewhere while holding the lock leaves the list consistent (entries are pushed
    // whole), so a poisoned lock is still usable.
    let mut cache = TERRAIN_AUX.lock().unwrap_or_else(|e| e.into_inner());
    cache.retain(|e| e.dem.strong_count() > 0);
    let index = match cache
        .iter()
        .position(|e| e.dem.upgrade().is_some_and(|d| Arc::ptr_eq(&d, dem)))
    {
        Some(i) => i,
        None => {
            cache.push(TerrainAux {
                dem: Arc::downgrade(dem),
                pyramid: None,
                max_m: dem.stats().max_m,
            });
            cache.len() - 1
        }
    };
    let entry = &mut cache[index];
    if want_pyramid && entry.pyramid.is_none() {
        entry.pyramid = Some(Arc::new(MaxPyramid::new(dem)));
    }
    let pyramid = if want_pyramid {
        entry.pyramid.clone()
    } else {
        None
    };
    (pyramid, entry.max_m)
}

/// Result of the shared evaluation core (fixed-size, no allocation).
#[derive(Debug, Clone, Copy, Default)]
struct Core {
    objectives: [f64; 5],
    amounts: [f64; MAX_GROUPS],
    raw: [f64; MAX_GROUPS],
    scalar_cost: f64,
    spso: Option<SpsoTerms>,
}

/// One UAV's path problem over a terrain: spherical encoding (§2) and the cost model chosen by
/// [`PathConfig::cost_model`].
///
/// ```
/// use std::sync::Arc;
/// use moo::{Evaluation, Problem};
/// use terrain::Dem;
/// use uav::{PathConfig, PathProblem, PlanPoint};
/// // A flat 40 × 40 DEM of 25 m cells (1 km²) at 50 m above the datum.
/// let dem = Arc::new(Dem::new(40, 40, 25.0, 25.0, vec![50.0; 1600], None).unwrap());
/// let cfg = PathConfig {
///     n_nodes: 4,
///     ..PathConfig::new(PlanPoint::new(100.0, 100.0, 150.0), PlanPoint::new(900.0, 900.0, 150.0))
/// };
/// let problem = PathProblem::new(cfg, dem).unwrap();
/// assert_eq!(problem.n_var(), 12);
/// assert_eq!(problem.constraint_names().len(), 5);
/// let x = problem.bounds().lower().to_vec();
/// let mut out = Evaluation::for_problem(&problem);
/// problem.evaluate(&x, &mut out);
/// assert!(out.objectives.iter().all(|f| f.is_finite()));
/// ```
#[derive(Debug, Clone)]
pub struct PathProblem {
    config: PathConfig,
    dem: Arc<Dem>,
    dem_max_m: f64,
    pyramid: Option<Arc<MaxPyramid>>,
    clearance: ClearanceMethod,
    encoding: SphericalEncoding,
    bounds: Bounds,
    constraint_names: Vec<String>,
    /// `(x, y, R)` per threat, problem frame.
    threats: Vec<(f64, f64, f64)>,
    wind: WindMap,
    /// Denominators of F̂1..F̂5 (spec §7).
    scales: [f64; 5],
    /// Revision 2 over a DEM with no-fly voids: the `void` group exists.
    has_voids: bool,
    /// Which seeds [`Problem::seeds`] offers (issue 14).
    seeding: SeedingMode,
    /// What the last [`Problem::seeds`] call did.
    seed_report: Arc<Mutex<Option<SeedReport>>>,
}

impl PathProblem {
    /// Validates `config` against `terrain` ([`PathConfig::validate`]) and builds the problem
    /// (for the firepath model this includes the terrain's max-height pyramid).
    pub fn new(config: PathConfig, terrain: Arc<Dem>) -> Result<Self, ModelError> {
        config.validate(&terrain)?;
        let parity = config.cost_model == CostModel::SpsoParity;
        if parity && config.band.h_min_m < 0.0 {
            return Err(ModelError::field(
                "band.h_min_m",
                config.band.h_min_m,
                "≥ 0 m AGL in the SPSO parity model (MyCost assumes nodes above ground)",
            ));
        }
        if !parity {
            for (name, p) in [("start", config.start), ("goal", config.goal)] {
                if p.agl_m < config.uav.min_clearance_m {
                    return Err(ModelError::field(
                        format!("{name}.agl_m"),
                        p.agl_m,
                        format!(
                            "≥ uav.min_clearance_m = {} m (the clearance group would be \
                             violated there whatever the path)",
                            config.uav.min_clearance_m
                        ),
                    ));
                }
            }
        }
        let (clamp, centre) = if parity {
            (
                ClampBox {
                    x_min: 1.0,
                    x_max: terrain.cols() as f64,
                    y_min: 1.0,
                    y_max: terrain.rows() as f64,
                },
                AzimuthCentre::SpsoMiscentred,
            )
        } else {
            let e = terrain.extent_m();
            let hw = terrain.cell_width_m() / 2.0;
            let hh = terrain.cell_height_m() / 2.0;
            (
                ClampBox {
                    x_min: hw,
                    x_max: e.max.x_m - hw,
                    y_min: hh,
                    y_max: e.max.y_m - hh,
                },
                AzimuthCentre::TrueBearing,
            )
        };
        let encoding = SphericalEncoding::new(
            config.start,
            config.goal,
            config.n_nodes,
            clamp,
            config.band,
            centre,
        )
        .with_azimuth_half_width(config.azimuth_half_width_deg.to_radians());
        let bounds = encoding.bounds()?;
        let with_sep = !config.earlier_paths.is_empty();
        let constraint_names = if parity {
            parity_groups(with_sep)
        } else {
            firepath_groups(
                config.cost_model == CostModel::Firepath && terrain.first_nodata_cell().is_some(),
                with_sep,
            )
        };
        let threats = config
            .threats
            .iter()
            .map(|t| (t.x, t.y, t.radius_m))
            .collect();
        let e = terrain.extent_m();
        let wind = WindMap::new(config.wind.clone(), e.width_m(), e.height_m());
        let n = config.n_nodes as f64;
        let (dx, dy) = (
            config.goal.x - config.start.x,
            config.goal.y - config.start.y,
        );
        let dz = config.goal.agl_m - config.start.agl_m;
        let unit = |v: f64| if v > 0.0 { v } else { 1.0 };
        let direct = unit((dx * dx + dy * dy + dz * dz).sqrt());
        let half_band = (config.band.h_max_m - config.band.h_min_m) / 2.0;
        let scales = match config.cost_model {
            // Spec §3a "Scales": per path, not per node.
            CostModel::Firepath => [
                direct,
                unit(config.uav.safety_distance_m * config.threats.len().max(1) as f64),
                unit(half_band),
                PI,
                PI,
            ],
            // Spec §7 (revision 1).
            CostModel::Paper | CostModel::SpsoParity => [
                direct,
                unit(config.uav.safety_distance_m * (n + 1.0)),
                unit(n * half_band),
                PI * n,
                PI * (n + 1.0),
            ],
        };
        let (pyramid, dem_max_m) = terrain_aux(&terrain, !parity);
        let config_has_voids =
            config.cost_model == CostModel::Firepath && terrain.first_nodata_cell().is_some();
        Ok(Self {
            config,
            dem: terrain,
            dem_max_m,
            pyramid,
            clearance: ClearanceMethod::Pyramid,
            encoding,
            bounds,
            constraint_names,
            threats,
            wind,
            scales,
            has_voids: config_has_voids,
            seeding: SeedingMode::None,
            seed_report: Arc::new(Mutex::new(None)),
        })
    }

    /// Chooses how the clearance group samples the terrain (default: pyramid). The two give the
    /// same amounts; [`ClearanceMethod::Naive`] is the slower reference.
    pub fn with_clearance_method(mut self, method: ClearanceMethod) -> Self {
        self.clearance = method;
        self
    }

    /// Chooses the seeds the problem offers the optimizer ([`crate::seeding`]; default
    /// [`SeedingMode::None`], the unseeded run).
    pub fn with_seeding(mut self, mode: SeedingMode) -> Self {
        self.seeding = mode;
        self
    }

    /// The seeding mode.
    pub fn seeding(&self) -> SeedingMode {
        self.seeding
    }

    /// What the last [`Problem::seeds`] call did (graph paths, seeds kept, time, warning).
    pub fn seed_report(&self) -> Option<SeedReport> {
        self.seed_report.lock().map(|r| r.clone()).unwrap_or(None)
    }

    /// The validated configuration.
    pub fn config(&self) -> &PathConfig {
        &self.config
    }
    /// The terrain.
    pub fn dem(&self) -> &Arc<Dem> {
        &self.dem
    }
    /// The cost model.
    pub fn cost_model(&self) -> CostModel {
        self.config.cost_model
    }
    /// The spherical encoding (bounds, φ0, ρ_max, decode/encode).
    pub fn encoding(&self) -> &SphericalEncoding {
        &self.encoding
    }
    /// Objective names (units in the names), one per objective.
    pub fn objective_names(&self) -> &'static [&'static str] {
        match self.config.cost_model {
            CostModel::Firepath | CostModel::Paper => &FIREPATH_OBJECTIVES,
            CostModel::SpsoParity => &PARITY_OBJECTIVES,
        }
    }

    /// The n free nodes `x` decodes to (problem frame, AGL), after repair.
    pub fn decode(&self, x: &[f64]) -> Vec<PlanPoint> {
        self.encoding.decode(x)
    }

    /// The decision vector of the given free nodes, where defined (see
    /// [`SphericalEncoding::encode`]).
    pub fn encode(&self, nodes: &[PlanPoint]) -> Result<Vec<f64>, ModelError> {
        self.encoding.encode(nodes)
    }

    /// The scalar cost of an objective vector of this problem (spec §7 for firepath,
    /// `5·J1 + J2_fin + 10·J3 + J4` for parity).
    pub fn scalar_cost(&self, objectives: &[f64]) -> f64 {
        match self.config.cost_model {
            CostModel::Firepath | CostModel::Paper => objectives
                .iter()
                .zip(self.scales)
                .zip(self.config.weights.b)
                .map(|((f, s), b)| b * f / s)
                .sum(),
            CostModel::SpsoParity => {
                let w = crate::spso_parity::WEIGHTS;
                w[0] * objectives[0]
                    + w[1] * objectives[1]
                    + w[2] * objectives[2]
                    + w[3] * objectives[3]
            }
        }
    }

    /// The decoded path of `x` as a timed polyline (start at t = 0, airspeed along the 3-D
    /// length with absolute altitudes): what the next UAV of a fleet must keep away from (§6).
    pub fn timed_path(&self, uav_id: &str, x: &[f64]) -> TimedPath {
        let mut s = Scratch::default();
        self.core(x, &mut s, self.clearance, true);
        TimedPath {
            uav_id: uav_id.to_string(),
            points: s.timed.clone(),
        }
    }

    fn core(
        &self,
        x: &[f64],
        s: &mut Scratch,
        clearance: ClearanceMethod,
        want_timed: bool,
    ) -> Core {
        let mut nodes = std::mem::take(&mut s.nodes);
        nodes.resize(self.config.n_nodes, self.config.start);
        self.encoding.decode_into(x, &mut nodes);
        let c = self.core_nodes(&nodes, s, clearance, want_timed);
        s.nodes = nodes;
        c
    }

    /// The evaluation core on given free nodes (any number of them): the cost model's
    /// objectives and amounts, the own timed polyline (for separation and reports).
    fn core_nodes(
        &self,
        nodes: &[PlanPoint],
        s: &mut Scratch,
        clearance: ClearanceMethod,
        want_timed: bool,
    ) -> Core {
        let (start, goal) = (self.config.start, self.config.goal);
        let mut c = Core::default();
        // The metric models' parts (unused by parity, which reads the raster directly).
        let parts = ModelParts {
            dem: &self.dem,
            pyramid: self.pyramid.as_deref(),
            clearance,
            threats: &self.threats,
            wind: &self.wind,
            uav: &self.config.uav,
            band_mid_m: self.config.band.mid_m(),
            turn_a1: self.config.weights.turn_a1,
            climb_a2: self.config.weights.climb_a2,
        };
        let pts: &[[f64; 3]] = match self.config.cost_model {
            CostModel::Firepath => {
                let t = parts.evaluate_flown(start, nodes, goal, self.dem_max_m, &mut s.flown);
                c.objectives = t.f;
                c.raw[..5].copy_from_slice(&t.raw);
                c.amounts[..5].copy_from_slice(&t.amounts);
                if self.has_voids {
                    c.raw[5] = t.void_m;
                    c.amounts[5] = t.void_m / self.dem.cell_width_m().min(self.dem.cell_height_m());
                }
                c.scalar_cost = self.scalar_cost(&t.f);
                &s.flown.flown
            }
            CostModel::Paper => {
                let t = parts.evaluate_paper(start, nodes, goal, self.dem_max_m, &mut s.fire);
                let u = &self.config.uav;
                c.objectives = t.f;
                c.raw[..5].copy_from_slice(&[
                    t.threat_raw_m,
                    t.clearance_raw_m,
                    t.turn_raw_rad,
                    t.climb_raw_rad,
                    t.wind_raw_rad,
                ]);
                c.amounts[..5].copy_from_slice(&[
                    t.threat_norm,
                    normalize(t.clearance_raw_m, u.min_clearance_m),
                    normalize(t.turn_raw_rad, u.max_turn_rad),
                    normalize(t.climb_raw_rad, u.max_climb_rad),
                    normalize(t.wind_raw_rad, u.max_wind_deviation_rad),
                ]);
                c.scalar_cost = self.scalar_cost(&t.f);
                &s.fire.pts
            }
            CostModel::SpsoParity => {
                let model = ParityModel {
                    heights: self.dem.heights(),
                    cols: self.dem.cols(),
                    threats: &self.threats,
                    band_mid_m: self.config.band.mid_m(),
                };
                let t = model.evaluate(start, nodes, goal, &mut s.parity);
                c.objectives[..4].copy_from_slice(&[t.j1, t.j2_fin, t.j3, t.j4]);
                c.raw[0] = t.violation;
                c.amounts[0] = t.violation;
                c.scalar_cost = t.scalar_cost;
                c.spso = Some(t);
                &s.parity.pts
            }
        };
        // Own timed polyline (the flown path under revision 2): for separation,
        // `timed_path` and reports only.
        s.timed.clear();
        let with_sep = !self.config.earlier_paths.is_empty();
        if with_sep || want_timed {
            timed_points(pts, self.config.uav.airspeed_mps, &mut s.timed);
        }
        if with_sep {
            let sep = self.config.separation_m;
            let deficit: f64 = self
                .config
                .earlier_paths
                .iter()
                .map(|e| (sep - closest_approach(&s.timed, &e.points).distance).max(0.0))
                .sum();
            let g = self.constraint_names.len() - 1;
            c.raw[g] = deficit;
            c.amounts[g] = match self.config.cost_model {
                CostModel::Firepath | CostModel::Paper => normalize(deficit, sep),
                CostModel::SpsoParity => deficit,
            };
        }
        c
    }

    /// Everything about one decision vector, for reports and the CLI (allocates; not for the
    /// optimizer's hot loop). Uses the exact clearance (no pyramid) so `min_clearance_m` is the
    /// exact minimum.
    pub fn evaluate_detailed(&self, x: &[f64]) -> PathEvaluation {
        self.detailed(&self.decode(x))
    }

    /// Everything about a waypoint path given as its free nodes (any number of them, problem
    /// frame, AGL) between the problem's start and goal, **without** decoding or repair: the
    /// polyline is evaluated as given (spec §3a: the waypoint-path interface). Errors name the
    /// node whose coordinates are not finite or lie off the map.
    pub fn evaluate_polyline(
        &self,
        free_nodes: &[PlanPoint],
    ) -> Result<PathEvaluation, ModelError> {
        let b = self.encoding.clamp_box();
        for (i, p) in free_nodes.iter().enumerate() {
            for (what, v) in [("x", p.x), ("y", p.y), ("agl_m", p.agl_m)] {
                if !v.is_finite() {
                    return Err(ModelError::field(
                        format!("node[{}].{what}", i + 1),
                        v,
                        "a finite number",
                    ));
                }
            }
            if !(b.x_min..=b.x_max).contains(&p.x) || !(b.y_min..=b.y_max).contains(&p.y) {
                return Err(ModelError::field(
                    format!("node[{}]", i + 1),
                    format!("({}, {})", p.x, p.y),
                    format!(
                        "inside the map's pixel-centre extent x [{}, {}], y [{}, {}]",
                        b.x_min, b.x_max, b.y_min, b.y_max
                    ),
                ));
            }
        }
        Ok(self.detailed(free_nodes))
    }

    fn detailed(&self, nodes: &[PlanPoint]) -> PathEvaluation {
        let mut s = Scratch::default();
        let c = self.core_nodes(nodes, &mut s, ClearanceMethod::Naive, true);
        let n_obj = self.n_obj();
        let k = self.constraint_names.len();
        let breakdown = ConstraintBreakdown {
            groups: (0..k)
                .map(|g| GroupAmount {
                    name: self.constraint_names[g].clone(),
                    raw: c.raw[g],
                    amount: c.amounts[g],
                })
                .collect(),
        };
        let all = || {
            std::iter::once(&self.config.start)
                .chain(nodes)
                .chain(std::iter::once(&self.config.goal))
        };
        let (ground, abs): (Vec<f64>, Vec<[f64; 3]>) = match self.config.cost_model {
            CostModel::Firepath => (s.flown.ground.clone(), s.flown.pts.clone()),
            CostModel::Paper => (s.fire.ground.clone(), s.fire.pts.clone()),
            CostModel::SpsoParity => {
                let m = ParityModel {
                    heights: self.dem.heights(),
                    cols: self.dem.cols(),
                    threats: &self.threats,
                    band_mid_m: 0.0,
                };
                (
                    all().map(|p| f64::from(m.height(p.x, p.y))).collect(),
                    s.parity.pts.clone(),
                )
            }
        };
        // Arrival times of every decoded point along the path (duplicates share a time).
        let mut every = Vec::new();
        timed_points(&abs, self.config.uav.airspeed_mps, &mut every);
        let points: Vec<PathNode> = all()
            .zip(&every)
            .zip(&ground)
            .map(|((p, t), &g)| PathNode {
                x: p.x,
                y: p.y,
                agl_m: p.agl_m,
                ground_m: g,
                z_abs_m: t.z_abs_m,
                t_s: t.t_s,
            })
            .collect();
        let flown: Vec<PathNode> = match self.config.cost_model {
            CostModel::Firepath => s.flown.kept.iter().map(|&i| points[i]).collect(),
            CostModel::Paper | CostModel::SpsoParity => points.clone(),
        };
        let segments: Vec<SegmentData> = match self.config.cost_model {
            CostModel::Firepath => s.flown.seg.clone(),
            CostModel::Paper => s.fire.seg.clone(),
            CostModel::SpsoParity => points
                .windows(2)
                .map(|w| {
                    let (dx, dy) = (w[1].x - w[0].x, w[1].y - w[0].y);
                    let dz = w[1].z_abs_m - w[0].z_abs_m;
                    let h = (dx * dx + dy * dy).sqrt();
                    SegmentData {
                        horizontal_m: h,
                        length_m: (dx * dx + dy * dy + dz * dz).sqrt(),
                        climb_rad: dz.atan2(h),
                        min_agl_m: w[0].agl_m.min(w[1].agl_m),
                        ..SegmentData::default()
                    }
                })
                .collect(),
        };
        let min_clearance_m = segments
            .iter()
            .map(|sg| sg.min_agl_m)
            .fold(f64::INFINITY, f64::min);
        let separations = self
            .config
            .earlier_paths
            .iter()
            .map(|e| {
                let a = closest_approach(&s.timed, &e.points);
                SeparationReport {
                    uav_id: e.uav_id.clone(),
                    min_distance: a.distance,
                    at_t_s: a.t_s,
                }
            })
            .collect();
        PathEvaluation {
            cost_model: self.config.cost_model,
            objective_names: self.objective_names().to_vec(),
            objectives: c.objectives[..n_obj].to_vec(),
            scalar_cost: c.scalar_cost,
            violation: breakdown.violation(),
            breakdown,
            turn_angles_rad: match self.config.cost_model {
                CostModel::Firepath => s.flown.turn.clone(),
                CostModel::Paper => s.fire.turn.clone(),
                CostModel::SpsoParity => Vec::new(),
            },
            last_segment_length: segments.last().map_or(0.0, |sg| sg.length_m),
            min_clearance_m,
            points,
            flown,
            segments,
            separations,
            spso: c.spso,
        }
    }

    /// Evaluates into plain slices (objectives of length `n_obj`, constraints of length K) and
    /// returns the scalar cost; shared by both problem types.
    fn evaluate_into(&self, x: &[f64], objectives: &mut [f64], constraints: &mut [f64]) -> f64 {
        SCRATCH.with(|cell| {
            let mut s = cell.borrow_mut();
            let c = self.core(x, &mut s, self.clearance, false);
            let n_obj = objectives.len().min(self.n_obj());
            objectives[..n_obj].copy_from_slice(&c.objectives[..n_obj]);
            let k = constraints.len().min(self.constraint_names.len());
            constraints[..k].copy_from_slice(&c.amounts[..k]);
            c.scalar_cost
        })
    }
}

/// Timed points of a polyline with absolute altitudes flown from t = 0 at `airspeed_mps`.
fn timed_points(pts: &[[f64; 3]], airspeed_mps: f64, out: &mut Vec<TimedPoint>) {
    out.clear();
    let mut t_s = 0.0;
    for (k, p) in pts.iter().enumerate() {
        if k > 0 {
            let q = pts[k - 1];
            let (dx, dy, dz) = (p[0] - q[0], p[1] - q[1], p[2] - q[2]);
            t_s += (dx * dx + dy * dy + dz * dz).sqrt() / airspeed_mps;
        }
        out.push(TimedPoint {
            x: p[0],
            y: p[1],
            z_abs_m: p[2],
            t_s,
        });
    }
}

impl Problem for PathProblem {
    fn name(&self) -> &str {
        &self.config.name
    }
    fn n_obj(&self) -> usize {
        match self.config.cost_model {
            CostModel::Firepath | CostModel::Paper => 5,
            CostModel::SpsoParity => 4,
        }
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
        self.evaluate_into(x, &mut out.objectives, &mut out.constraints);
    }
    fn constraint_names(&self) -> &[String] {
        &self.constraint_names
    }
    fn seeds(&self) -> Vec<Vec<f64>> {
        let (seeds, report) = seeds_for(self, self.seeding);
        if let Ok(mut slot) = self.seed_report.lock() {
            *slot = Some(report);
        }
        seeds
    }
}

/// One point of an evaluated path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathNode {
    /// East (m) / column (parity) in the problem frame.
    pub x: f64,
    /// North (m) / row (parity) in the problem frame.
    pub y: f64,
    /// Height above ground (m).
    pub agl_m: f64,
    /// Ground height under the point (m): bilinear (firepath) or SPSO's nearest `H`.
    pub ground_m: f64,
    /// Absolute altitude (m); single-precision-formed in the parity model, as SPSO.
    pub z_abs_m: f64,
    /// Time of arrival from the start at airspeed (s).
    pub t_s: f64,
}

/// Closest approach to one earlier UAV (spec §6).
#[derive(Debug, Clone, PartialEq)]
pub struct SeparationReport {
    /// The earlier UAV.
    pub uav_id: String,
    /// Smallest 3-D distance over the flight (m; frame units in parity).
    pub min_distance: f64,
    /// When it happens (s).
    pub at_t_s: f64,
}

/// A detailed evaluation of one decision vector (for reports, exports and the CLI).
#[derive(Debug, Clone, PartialEq)]
pub struct PathEvaluation {
    /// Which model produced it.
    pub cost_model: CostModel,
    /// Names of the objectives (units in the names).
    pub objective_names: Vec<&'static str>,
    /// Objective values, as the engine sees them.
    pub objectives: Vec<f64>,
    /// Scalar cost (spec §7, or the finite parity scalar of §5).
    pub scalar_cost: f64,
    /// Per group: raw (m / rad) and dimensionless amounts.
    pub breakdown: ConstraintBreakdown,
    /// Total violation L (0 = feasible).
    pub violation: f64,
    /// Start, the n free nodes and the goal, as decoded (n + 2 points).
    pub points: Vec<PathNode>,
    /// The flown path: `points` with consecutive points closer than 1 mm merged (spec §3a;
    /// what mission files list). The paper and parity models keep every point.
    pub flown: Vec<PathNode>,
    /// The segments between consecutive `flown` points (firepath and paper: full data;
    /// parity: geometry only).
    pub segments: Vec<SegmentData>,
    /// Turning angle θ at each counted joint (rad): revision 2's joints of the flown path
    /// (vertical runs skipped), the paper model's n free nodes; empty for parity.
    pub turn_angles_rad: Vec<f64>,
    /// Length of the last segment, into the goal (m; frame units in parity).
    pub last_segment_length: f64,
    /// Lowest AGL along the whole path (m): the exact minimum over the bilinear ground in
    /// revision 2, the sampled terrain clearance in the paper model, the nodes' AGL in parity
    /// (SPSO checks only the nodes).
    pub min_clearance_m: f64,
    /// Closest approach to each earlier UAV.
    pub separations: Vec<SeparationReport>,
    /// SPSO's J1–J4 and cost (parity model only).
    pub spso: Option<SpsoTerms>,
}

impl PathEvaluation {
    /// True when no constraint group is violated.
    pub fn is_feasible(&self) -> bool {
        self.violation == 0.0
    }
}

/// Single-objective view of a [`PathProblem`]: the one objective is the scalar cost (spec §7
/// for firepath, `5·J1 + J2_fin + 10·J3 + J4` for parity); the constraint groups are the
/// inner problem's, so the engine compares `(violation, cost)` lexicographically.
#[derive(Debug, Clone)]
pub struct ScalarPathProblem {
    inner: PathProblem,
    name: String,
}

impl ScalarPathProblem {
    /// Wraps `inner`.
    pub fn new(inner: PathProblem) -> Self {
        let name = format!("{}/scalar", inner.config.name);
        Self { inner, name }
    }
    /// The wrapped multi-objective problem (decode, detailed evaluation, …).
    pub fn inner(&self) -> &PathProblem {
        &self.inner
    }
    /// The wrapped multi-objective problem, by value.
    pub fn into_inner(self) -> PathProblem {
        self.inner
    }
}

impl Problem for ScalarPathProblem {
    fn name(&self) -> &str {
        &self.name
    }
    fn n_obj(&self) -> usize {
        1
    }
    fn bounds(&self) -> &Bounds {
        &self.inner.bounds
    }
    fn seeds(&self) -> Vec<Vec<f64>> {
        self.inner.seeds()
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
        let mut objectives = [0.0; 5];
        let n_obj = self.inner.n_obj();
        out.objectives[0] =
            self.inner
                .evaluate_into(x, &mut objectives[..n_obj], &mut out.constraints);
    }
    fn constraint_names(&self) -> &[String] {
        &self.inner.constraint_names
    }
}
