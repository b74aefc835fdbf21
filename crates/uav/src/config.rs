//! Configuration of one UAV's path problem: what a scenario file is converted into
//! (spec `uav-model.md` §1–§7). Plain Rust structs; the scenario loader (`scenario/`) builds
//! them, [`crate::PathProblem::new`] validates them.
//!
//! # Frames
//! The horizontal coordinates of [`PlanPoint`], [`Threat`] and [`TimedPoint`] are in the
//! **problem frame** chosen by [`PathConfig::cost_model`]:
//! - [`CostModel::Firepath`] and [`CostModel::Paper`]: the **model frame** (`uav-model.md` §1) — metres, x east, y north,
//!   origin at the DEM's south-west corner (the frame of [`terrain::LocalPoint`]). A scenario
//!   written with `coordinates = "raster"` is converted on load:
//!   `x_m = (col − 0.5)·cell_w`, `y_m = (rows − row + 0.5)·cell_h` (see [`PlanPoint::from_raster`]),
//!   and raster lengths (radii, separation) are multiplied by the cell size.
//! - [`CostModel::SpsoParity`]: **SPSO's raster frame** (`uav-model.md` §5) — x = column,
//!   y = row, both 1-based pixel centres, row 1 = north edge (y grows southward), one unit per
//!   cell whatever the DEM's cell size; heights (AGL) stay in metres. The parity model takes
//!   these raster coordinates **directly** (no conversion, so SPSO's tables are reproduced bit
//!   for bit); threat radii and `separation_m` are then in cells. The DEM's cell size is ignored.
//!
//! Heights are always metres above ground level (AGL) for start, goal and the altitude band;
//! [`TimedPoint::z_abs_m`] is an absolute altitude (AGL + ground height).

use terrain::Dem;

/// Which cost model a problem evaluates (spec `uav-model.md`, introduction).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CostModel {
    /// Revision 2 (§3a): five objectives and hard constraint groups **of the flown path**, in
    /// real metres, invariant to how the path's nodes are spaced along it.
    #[default]
    Firepath,
    /// The paper's five objectives as literally written, summed over nodes and segments (§3–§4;
    /// revision 1 of the firepath model), kept frozen to reproduce the paper's runs.
    Paper,
    /// SPSO's `MyCost.m` reproduced bit for bit (§5): raster frame, nearest sampling, J1–J4.
    SpsoParity,
}

impl CostModel {
    /// Every model, in the order error messages list them.
    pub const ALL: [CostModel; 3] = [CostModel::Firepath, CostModel::Paper, CostModel::SpsoParity];

    /// The scenario-file spelling: `"firepath"`, `"paper"` or `"spso-parity"`.
    pub fn as_str(self) -> &'static str {
        match self {
            CostModel::Firepath => "firepath",
            CostModel::Paper => "paper",
            CostModel::SpsoParity => "spso-parity",
        }
    }

    /// The model's revision: 2 for `firepath` (§3a), 1 for the frozen `paper` and
    /// `spso-parity` models.
    pub fn revision(self) -> u32 {
        match self {
            CostModel::Firepath => 2,
            CostModel::Paper | CostModel::SpsoParity => 1,
        }
    }

    /// `"firepath revision 2"` and the like, for reports.
    pub fn label(self) -> String {
        format!("{} revision {}", self.as_str(), self.revision())
    }

    /// The model of a scenario-file spelling (case-insensitive).
    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|m| m.as_str().eq_ignore_ascii_case(name.trim()))
    }

    /// True for SPSO's raster frame (one unit per cell); the other models use metres.
    pub fn is_raster_frame(self) -> bool {
        self == CostModel::SpsoParity
    }
}

/// A fixed path point: horizontal position in the problem frame (see the module docs) and
/// height above ground level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanPoint {
    /// East (model frame, metres) or column (parity raster frame, 1-based cells).
    pub x: f64,
    /// North (model frame, metres) or row (parity raster frame, 1-based cells, 1 = north).
    pub y: f64,
    /// Height above ground level, metres.
    pub agl_m: f64,
}

impl PlanPoint {
    /// A point at `(x, y)` in the problem frame, `agl_m` metres above ground.
    pub const fn new(x: f64, y: f64, agl_m: f64) -> Self {
        Self { x, y, agl_m }
    }

    /// Converts SPSO-style raster input (1-based column/row of pixel centres, row 1 = north) to
    /// the **model frame** of `dem` (for firepath scenarios written with
    /// `coordinates = "raster"`, `uav-model.md` §1).
    ///
    /// ```
    /// use terrain::Dem;
    /// use uav::PlanPoint;
    /// let dem = Dem::new(10, 20, 5.0, 5.0, vec![0.0; 200], None).unwrap();
    /// let p = PlanPoint::from_raster(1.0, 10.0, 150.0, &dem);
    /// assert_eq!((p.x, p.y, p.agl_m), (2.5, 2.5, 150.0)); // south-west pixel centre
    /// ```
    pub fn from_raster(col: f64, row: f64, agl_m: f64, dem: &Dem) -> Self {
        Self {
            x: (col - 0.5) * dem.cell_width_m(),
            y: (dem.rows() as f64 - row + 0.5) * dem.cell_height_m(),
            agl_m,
        }
    }
}

/// The altitude band of the free nodes, metres AGL (spec §2–§3, \[100, 200\]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AltitudeBand {
    /// Lowest allowed height above ground, metres.
    pub h_min_m: f64,
    /// Highest allowed height above ground, metres.
    pub h_max_m: f64,
}

impl AltitudeBand {
    /// The band's midpoint `(h_min + h_max)/2`, the F3 / J3 target (metres AGL).
    pub fn mid_m(&self) -> f64 {
        (self.h_max_m + self.h_min_m) / 2.0
    }
}

impl Default for AltitudeBand {
    fn default() -> Self {
        Self {
            h_min_m: 100.0,
            h_max_m: 200.0,
        }
    }
}

/// A threat: an infinitely tall vertical no-fly cylinder (spec §3 F2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Threat {
    /// Centre east / column in the problem frame (see the module docs).
    pub x: f64,
    /// Centre north / row in the problem frame.
    pub y: f64,
    /// Radius R: metres (firepath) or cells (parity). Must be finite and ≥ 0.
    pub radius_m: f64,
    /// Height for drawing only (metres); never enters the cost.
    pub height_m: Option<f64>,
}

/// One wind vector: the direction the air moves, geographic east/north components in m/s
/// (whatever the input coordinates; spec §3 F5).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WindVector {
    /// Eastward air speed, m/s.
    pub east_mps: f64,
    /// Northward air speed, m/s.
    pub north_mps: f64,
}

/// A grid of `rows × cols` rectangular regions over the DEM's extent, each with a constant wind
/// (spec §3 F5, paper §2.3). Row 0 is the **north**ern band of regions, column 0 the western.
#[derive(Debug, Clone, PartialEq)]
pub struct WindField {
    /// Number of region rows (north to south), ≥ 1.
    pub rows: usize,
    /// Number of region columns (west to east), ≥ 1.
    pub cols: usize,
    /// Row-major vectors, `rows · cols` of them, row 0 north.
    pub vectors: Vec<WindVector>,
}

impl WindField {
    /// Calm air: one region, no wind (F5 is then 0).
    pub fn calm() -> Self {
        Self::uniform(WindVector::default())
    }

    /// One region with a constant wind.
    pub fn uniform(v: WindVector) -> Self {
        Self {
            rows: 1,
            cols: 1,
            vectors: vec![v],
        }
    }

    /// The vector of region (row, col), row 0 north; `None` outside the grid.
    pub fn get(&self, row: usize, col: usize) -> Option<WindVector> {
        if row < self.rows && col < self.cols {
            self.vectors.get(row * self.cols + col).copied()
        } else {
            None
        }
    }
}

impl Default for WindField {
    fn default() -> Self {
        Self::calm()
    }
}

/// Physical parameters of the UAV and its hard limits (spec §3–§4; defaults in brackets there).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UavParams {
    /// UAV diameter D, metres \[1\] (cells in the parity model, where it is fixed to 1).
    pub diameter_m: f64,
    /// Safety distance S around threats, metres \[10\] (parity: fixed to 10 cells).
    pub safety_distance_m: f64,
    /// Airspeed, m/s \[15\]: flight time of segments (F5) and of timed paths (separation).
    pub airspeed_mps: f64,
    /// Minimum terrain clearance along every segment, metres AGL \[10\] (clearance group).
    pub min_clearance_m: f64,
    /// Largest allowed turning angle θ_max at a node, radians \[45°\] (turn group).
    pub max_turn_rad: f64,
    /// Largest allowed |climb angle| γ_max of a segment, radians \[45°\] (climb group).
    pub max_climb_rad: f64,
    /// Largest allowed wind heading deviation Δφ_max per segment, radians \[30°\] (wind group).
    pub max_wind_deviation_rad: f64,
}

impl Default for UavParams {
    fn default() -> Self {
        Self {
            diameter_m: 1.0,
            safety_distance_m: 10.0,
            airspeed_mps: 15.0,
            min_clearance_m: 10.0,
            max_turn_rad: 45f64.to_radians(),
            max_climb_rad: 45f64.to_radians(),
            max_wind_deviation_rad: 30f64.to_radians(),
        }
    }
}

/// Weights `b` of the scalar cost `Σ b_k F̂_k` (spec §7) and of the F4 terms (spec §3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjectiveWeights {
    /// `b1..b5` for F̂1..F̂5 \[0.25, 0.25, 0.15, 0.15, 0.20\]; dimensionless, each ≥ 0.
    pub b: [f64; 5],
    /// `a1`, weight of the turning angles in F4 \[1\], dimensionless.
    pub turn_a1: f64,
    /// `a2`, weight of the climb-angle changes in F4 \[1\], dimensionless.
    pub climb_a2: f64,
}

impl Default for ObjectiveWeights {
    fn default() -> Self {
        Self {
            b: [0.25, 0.25, 0.15, 0.15, 0.20],
            turn_a1: 1.0,
            climb_a2: 1.0,
        }
    }
}

/// A point of a timed polyline: where a UAV is at time `t_s` (spec §6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimedPoint {
    /// East (metres) / column (parity) in the problem frame.
    pub x: f64,
    /// North (metres) / row (parity) in the problem frame.
    pub y: f64,
    /// Absolute altitude (AGL + ground height), metres.
    pub z_abs_m: f64,
    /// Time since the common departure at t = 0, seconds (non-decreasing along the path).
    pub t_s: f64,
}

/// The already-planned path of an earlier UAV: linear motion between its points; it hovers at
/// its last point after its last time (spec §6).
#[derive(Debug, Clone, PartialEq)]
pub struct TimedPath {
    /// Identifier of the UAV that flies it (for reports).
    pub uav_id: String,
    /// At least one point, times non-decreasing, the first at t = 0.
    pub points: Vec<TimedPoint>,
}

/// Everything that defines one UAV's path problem (spec `uav-model.md` §1–§7).
///
/// Build it with struct-update syntax from [`PathConfig::new`] and pass it to
/// [`crate::PathProblem::new`], which validates every field.
///
/// ```
/// use uav::{PathConfig, PlanPoint};
/// let cfg = PathConfig {
///     n_nodes: 8,
///     ..PathConfig::new(PlanPoint::new(50.0, 50.0, 150.0), PlanPoint::new(900.0, 800.0, 150.0))
/// };
/// assert_eq!(cfg.separation_m, 30.0);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PathConfig {
    /// Name for reports and [`moo::Problem::name`] (e.g. `"default/uav1"`).
    pub name: String,
    /// Cost model; also fixes the frame of every horizontal coordinate (module docs).
    pub cost_model: CostModel,
    /// Fixed start P0 (problem frame, AGL in metres).
    pub start: PlanPoint,
    /// Fixed goal P(n+1) (problem frame, AGL in metres); must differ from the start.
    pub goal: PlanPoint,
    /// Number of free nodes n \[12\]; the decision vector has 3n variables.
    pub n_nodes: usize,
    /// Altitude band of the free nodes, metres AGL \[100, 200\].
    pub band: AltitudeBand,
    /// Threat cylinders.
    pub threats: Vec<Threat>,
    /// Wind regions over the DEM extent (firepath only; ignored by the parity model).
    pub wind: WindField,
    /// UAV parameters and hard limits (the parity model uses only `airspeed_mps`, for
    /// separation timing, and fixes D = 1, S = 10 as `MyCost.m` does).
    pub uav: UavParams,
    /// Scalar-cost and F4 weights (firepath only).
    pub weights: ObjectiveWeights,
    /// Required 3-D distance to every earlier UAV at all times \[30\]: metres (firepath) or
    /// problem-frame units (parity: cells horizontally, metres vertically, as SPSO mixes them).
    pub separation_m: f64,
    /// Chosen paths of UAVs planned earlier (priority order); the `separation` constraint group
    /// exists only when this is non-empty.
    pub earlier_paths: Vec<TimedPath>,
    /// Half-width of the azimuth cone `φ ∈ [φ0 − w, φ0 + w]`, degrees (spec §2: 45; scenario
    /// `[encoding] azimuth_half_width_deg`, in `(0, 90]`).
    pub azimuth_half_width_deg: f64,
}

impl PathConfig {
    /// A firepath configuration between two points with every other field at its spec default.
    pub fn new(start: PlanPoint, goal: PlanPoint) -> Self {
        Self {
            name: "uav".to_string(),
            cost_model: CostModel::Firepath,
            start,
            goal,
            n_nodes: 12,
            band: AltitudeBand::default(),
            threats: Vec::new(),
            wind: WindField::calm(),
            uav: UavParams::default(),
            weights: ObjectiveWeights::default(),
            separation_m: 30.0,
            earlier_paths: Vec::new(),
            azimuth_half_width_deg: DEFAULT_AZIMUTH_HALF_WIDTH_DEG,
        }
    }
}

/// The paper's azimuth cone half-width `φ0 ± 45°` (spec §2).
pub const DEFAULT_AZIMUTH_HALF_WIDTH_DEG: f64 = 45.0;
/// The widest azimuth cone half-width a scenario may ask for.
pub const MAX_AZIMUTH_HALF_WIDTH_DEG: f64 = 90.0;

/// `Err` naming `field` unless `v` is finite.
fn finite(field: &str, v: f64) -> Result<f64, crate::ModelError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(crate::ModelError::field(field, v, "a finite number"))
    }
}

/// `Err` naming `field` unless `v` is finite and ≥ 0.
fn non_negative(field: &str, v: f64, unit: &str) -> Result<f64, crate::ModelError> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(crate::ModelError::field(
            field,
            v,
            format!("a finite non-negative number of {unit}"),
        ))
    }
}

/// `Err` naming `field` unless `v` is finite and > 0.
fn positive(field: &str, v: f64, unit: &str) -> Result<f64, crate::ModelError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(crate::ModelError::field(
            field,
            v,
            format!("a finite positive number of {unit}"),
        ))
    }
}

impl PathConfig {
    /// Checks every field against its domain (spec §2–§7) and the terrain: finite numbers,
    /// start ≠ goal, both inside the map, n ≥ 1, `h_min < h_max`, non-negative radii and
    /// distances, positive airspeed and limits, a well-formed wind grid and timed paths, a DEM
    /// without NoData. Errors name the field and the value.
    pub fn validate(&self, dem: &Dem) -> Result<(), crate::ModelError> {
        use crate::ModelError as E;
        let parity = self.cost_model == CostModel::SpsoParity;
        let w = self.azimuth_half_width_deg;
        if !(w > 0.0 && w <= MAX_AZIMUTH_HALF_WIDTH_DEG) {
            return Err(E::field(
                "encoding.azimuth_half_width_deg",
                w,
                format!("a half-width in (0, {MAX_AZIMUTH_HALF_WIDTH_DEG}] degrees"),
            ));
        }
        // Horizontal box of the problem frame: pixel centres.
        let (x_lo, x_hi, y_lo, y_hi, unit) = if parity {
            (1.0, dem.cols() as f64, 1.0, dem.rows() as f64, "cells")
        } else {
            let e = dem.extent_m();
            let hw = dem.cell_width_m() / 2.0;
            let hh = dem.cell_height_m() / 2.0;
            (hw, e.max.x_m - hw, hh, e.max.y_m - hh, "metres")
        };
        for (name, p) in [("start", self.start), ("goal", self.goal)] {
            let x = finite(&format!("{name}.x"), p.x)?;
            let y = finite(&format!("{name}.y"), p.y)?;
            finite(&format!("{name}.agl_m"), p.agl_m)?;
            if !(x_lo..=x_hi).contains(&x) {
                return Err(E::field(
                    format!("{name}.x"),
                    x,
                    format!("inside the map's pixel-centre extent [{x_lo}, {x_hi}] {unit}"),
                ));
            }
            if !(y_lo..=y_hi).contains(&y) {
                return Err(E::field(
                    format!("{name}.y"),
                    y,
                    format!("inside the map's pixel-centre extent [{y_lo}, {y_hi}] {unit}"),
                ));
            }
        }
        if self.start == self.goal {
            return Err(E::StartEqualsGoal {
                x: self.start.x,
                y: self.start.y,
                agl_m: self.start.agl_m,
            });
        }
        if self.n_nodes == 0 {
            return Err(E::field("n_nodes", 0, "at least 1 free node"));
        }
        let h_min = finite("band.h_min_m", self.band.h_min_m)?;
        let h_max = finite("band.h_max_m", self.band.h_max_m)?;
        if h_min >= h_max {
            return Err(E::field(
                "band",
                format!("[h_min_m = {h_min}, h_max_m = {h_max}]"),
                "h_min_m < h_max_m",
            ));
        }
        for (i, t) in self.threats.iter().enumerate() {
            finite(&format!("threats[{i}].x"), t.x)?;
            finite(&format!("threats[{i}].y"), t.y)?;
            non_negative(&format!("threats[{i}].radius_m"), t.radius_m, unit)?;
            if let Some(h) = t.height_m {
                non_negative(&format!("threats[{i}].height_m"), h, "metres")?;
            }
        }
        if self.wind.rows == 0 || self.wind.cols == 0 {
            return Err(E::field(
                "wind",
                format!("{} rows x {} cols", self.wind.rows, self.wind.cols),
                "at least one region row and column",
            ));
        }
        if self.wind.vectors.len() != self.wind.rows * self.wind.cols {
            return Err(E::field(
                "wind.vectors",
                format!("{} vectors", self.wind.vectors.len()),
                format!(
                    "rows x cols = {} x {} = {} vectors",
                    self.wind.rows,
                    self.wind.cols,
                    self.wind.rows * self.wind.cols
                ),
            ));
        }
        for (i, w) in self.wind.vectors.iter().enumerate() {
            finite(&format!("wind.vectors[{i}].east_mps"), w.east_mps)?;
            finite(&format!("wind.vectors[{i}].north_mps"), w.north_mps)?;
        }
        let u = &self.uav;
        non_negative("uav.diameter_m", u.diameter_m, "metres")?;
        non_negative("uav.safety_distance_m", u.safety_distance_m, "metres")?;
        positive("uav.airspeed_mps", u.airspeed_mps, "metres per second")?;
        positive("uav.min_clearance_m", u.min_clearance_m, "metres")?;
        positive("uav.max_turn_rad", u.max_turn_rad, "radians")?;
        positive("uav.max_climb_rad", u.max_climb_rad, "radians")?;
        positive(
            "uav.max_wind_deviation_rad",
            u.max_wind_deviation_rad,
            "radians",
        )?;
        for (k, &b) in self.weights.b.iter().enumerate() {
            non_negative(&format!("weights.b[{k}]"), b, "(dimensionless)")?;
        }
        non_negative("weights.turn_a1", self.weights.turn_a1, "(dimensionless)")?;
        non_negative("weights.climb_a2", self.weights.climb_a2, "(dimensionless)")?;
        non_negative("separation_m", self.separation_m, unit)?;
        for (i, p) in self.earlier_paths.iter().enumerate() {
            if p.points.is_empty() {
                return Err(E::field(
                    format!("earlier_paths[{i}] ({})", p.uav_id),
                    "no points",
                    "at least one timed point",
                ));
            }
            let mut prev_t = 0.0;
            for (j, q) in p.points.iter().enumerate() {
                let f = |c: &str| format!("earlier_paths[{i}].points[{j}].{c}");
                finite(&f("x"), q.x)?;
                finite(&f("y"), q.y)?;
                finite(&f("z_abs_m"), q.z_abs_m)?;
                let t = non_negative(&f("t_s"), q.t_s, "seconds")?;
                if t < prev_t {
                    return Err(E::field(
                        f("t_s"),
                        t,
                        format!("a time ≥ the previous point's {prev_t} s"),
                    ));
                }
                prev_t = t;
            }
        }
        // The path may need the ground height anywhere on the map: the paper and parity models
        // allow no voids; revision 2 treats them as no-fly cells (the `void` group, §3a).
        if self.cost_model == CostModel::Firepath {
            return Ok(());
        }
        if let Some(cell) = dem.first_nodata_cell() {
            let c = dem.cell_centre(cell);
            return Err(E::TerrainNoData {
                row: cell.row,
                col: cell.col,
                x_m: c.x_m,
                y_m: c.y_m,
            });
        }
        Ok(())
    }
}
