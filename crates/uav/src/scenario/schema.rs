//! The scenario file format (TOML), as serde types: exactly what a file may contain, with
//! `deny_unknown_fields` everywhere so a misspelt key is an error, never silently ignored.
//!
//! These are the *raw* values as written; [`crate::scenario::validate`] checks them and turns
//! them into a [`crate::scenario::Scenario`] in the model frame (spec `uav-model.md` §1, §8).
//! Optional fields are `Option` so validation can tell "absent" (take the spec default) from
//! "given".
//!
//! # Reference (defaults in parentheses)
//!
//! | key | meaning |
//! |---|---|
//! | `name`, `description` | labels (file stem / none) |
//! | `cost_model` | `"firepath"` (default) or `"spso-parity"` (§5) |
//! | `coordinates` | `"metres"` (default): x east, y north of the DEM's south-west corner; `"raster"`: x = column, y = row, 1-based pixel centres, row 1 north; lengths without `_m` are then cells |
//! | `[terrain] dem` | DEM file (GeoTIFF, `.asc`, `.hgt`) relative to the scenario file; replaced by `--dem`, else `FIREPATH_DEM` |
//! | `[terrain.synthetic]` | instead of `dem`: `seed` (1), `rows` (200), `cols` (200), `cell_m` (5), `base_height_m` (60), `relief_m` (220), `hills` (5), `ridge` (true), `valley` (true), `detail_m` (12), `detail_wavelength_m` (250), `octaves` (5), `persistence` (0.5), `origin = { lat_deg, lon_deg }` (south-west corner) (none) |
//! | `[terrain] cell_size_m` | overrides the cell size, metres (the DEM's) |
//! | `[terrain] geographic` | keep the DEM's georeference for lat/lon exports (true) |
//! | `[terrain] nodata` | NoData rule: `"fill"` (interior voids ≤ 16 cells across interpolated, the rest no-fly), `"no-fly"`, `"error"`; replaced by `--nodata` ("fill") |
//! | `[altitude]` | `h_min_m` (100), `h_max_m` (200) (AGL band of the free nodes), `min_clearance_m` (10) |
//! | `[[threat]]` | `x`, `y`, `radius` (file units) or `radius_m`, `height_m` (drawing only), `name` |
//! | `[wind] regions_mps` | rows × cols of `[east_mps, north_mps]`, row 1 north (calm) |
//! | `[vehicle]` | `diameter_m` (1), `safety_distance_m` (10), `airspeed_mps` (15), `max_turn_deg` (45), `max_climb_deg` (45), `max_wind_deviation_deg` (30), `separation_m` (30) or `separation` (file units) |
//! | `[[uav]]` | `id` (unique), `start`/`goal` = `{ x, y, agl_m }`, `nodes` (12), `airspeed_mps` (vehicle's); priority = file order |
//! | `[weights]` | `length` (0.25), `threat` (0.25), `altitude` (0.15), `smoothness` (0.15), `wind` (0.20) |
//! | `[smoothness]` | `turn` a1 (1), `climb` a2 (1) |
//! | `[optimizer]` | `algorithm` (`pvde-mojs`) (`mojs`, `mojs-tuned`, `mopso`, `nsga2`, `js`), `population` (100), `iterations` (50) or `evaluations`, `seed` (1), `seeding` (`graph`; `line`, `none`), `refine` (true: refine each chosen path), `refine_share` (0.05 of the run's evaluations, at most 0.5) |
//! | `[encoding]` | `azimuth_half_width_deg` (45, at most 90) |
//! | `[mission]` | `end` (`rtl`; `land`, `loiter`, `none`): the mission files' last item; `dji_drone` (`m30t`; `m30`, `m300-rtk`, `m350-rtk`, `m3e`, `m3t`): the aircraft of the DJI `.kmz` (checked by the `planner`, which writes the files) |

use serde::{Deserialize, Serialize};
pub use terrain::synthetic::SyntheticParams;

/// A whole scenario file.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Short name for reports (the file stem).
    pub name: Option<String>,
    /// Free text.
    pub description: Option<String>,
    /// `"firepath"` (default, revision 2, spec §3a), `"paper"` (§3–§4) or `"spso-parity"` (§5).
    #[serde(default)]
    pub cost_model: CostModelName,
    /// Frame of every horizontal coordinate in the file: `"metres"` (default) or `"raster"`.
    #[serde(default)]
    pub coordinates: Coordinates,
    /// Where the ground heights come from.
    pub terrain: TerrainSpec,
    /// Altitude band and clearance.
    #[serde(default)]
    pub altitude: AltitudeSpec,
    /// Threat cylinders (`[[threat]]`).
    #[serde(default, rename = "threat")]
    pub threats: Vec<ThreatSpec>,
    /// Wind regions; absent means calm air.
    pub wind: Option<WindSpec>,
    /// UAV physical parameters and hard limits shared by the fleet.
    #[serde(default)]
    pub vehicle: VehicleSpec,
    /// The fleet (`[[uav]]`), in priority order.
    #[serde(default, rename = "uav")]
    pub uavs: Vec<UavEntry>,
    /// Scalar-cost weights `b` (spec §7).
    #[serde(default)]
    pub weights: WeightsSpec,
    /// F4 weights `a1`, `a2` (spec §3).
    #[serde(default)]
    pub smoothness: SmoothnessSpec,
    /// Optimizer settings.
    #[serde(default)]
    pub optimizer: OptimizerSpec,
    /// `[encoding]`: the decision-vector encoding's options.
    #[serde(default)]
    pub encoding: EncodingSpec,
    /// `[mission]`: how the mission files end and which DJI aircraft they are for.
    #[serde(default, skip_serializing_if = "MissionSpec::is_empty")]
    pub mission: MissionSpec,
}

/// `[mission]`: options of the written mission files (issue #17). The names are checked
/// where the files are written (the `planner` crate, before the optimization starts).
#[derive(Debug, Clone, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct MissionSpec {
    /// What the drone does after the goal: `rtl` (default), `land`, `loiter` or `none`.
    pub end: Option<String>,
    /// The DJI aircraft of the `.kmz` waylines (`m30t` default).
    pub dji_drone: Option<String>,
}

impl MissionSpec {
    /// True when nothing is set (the section is then not written back).
    pub fn is_empty(&self) -> bool {
        self.end.is_none() && self.dji_drone.is_none()
    }
}

/// `cost_model = "firepath" | "paper" | "spso-parity"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum CostModelName {
    /// Revision 2: objectives of the flown path, in real metres (spec §3a).
    #[default]
    Firepath,
    /// The paper's node-summed objectives (spec §3–§4, revision 1).
    Paper,
    /// SPSO's `MyCost.m`, bit for bit.
    SpsoParity,
}

/// `coordinates = "metres" | "raster"` (spec §1 "Input coordinates").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Coordinates {
    /// Model frame: metres east/north of the DEM's south-west corner.
    #[default]
    Metres,
    /// x = column, y = row, 1-based pixel centres, row 1 = north; lengths without `_m` in
    /// cells.
    Raster,
}

/// `[terrain]`: exactly one of `dem` and `[terrain.synthetic]`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct TerrainSpec {
    /// DEM file (GeoTIFF, `.asc`, `.hgt`), relative to the scenario file's folder.
    pub dem: Option<String>,
    /// Seeded synthetic terrain instead of a file: the fields of
    /// [`terrain::synthetic::SyntheticParams`] (`seed`, `rows`, `cols`, `cell_m`, …, `origin`),
    /// each defaulting to the generator's default.
    pub synthetic: Option<SyntheticParams>,
    /// Overrides the DEM's cell size (metres, both directions) in the model frame.
    pub cell_size_m: Option<f64>,
    /// Keep the DEM's georeference for lat/lon exports (true). `false` drops it (the paper
    /// runs, whose 1 m cells are not the DEM's true 5 m).
    pub geographic: Option<bool>,
    /// What to do with NoData cells: `"fill"` (default: interior voids at most 16 cells
    /// across interpolated, the rest no-fly), `"no-fly"` or `"error"`
    /// ([`terrain::NodataRule`]); `--nodata` replaces it.
    pub nodata: Option<terrain::NodataRule>,
}

/// `[altitude]`: band of the free nodes (AGL) and terrain clearance.
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct AltitudeSpec {
    /// Lowest allowed height above ground, metres (100).
    pub h_min_m: Option<f64>,
    /// Highest allowed height above ground, metres (200).
    pub h_max_m: Option<f64>,
    /// Minimum terrain clearance along segments, metres (10).
    pub min_clearance_m: Option<f64>,
}

/// `[[threat]]`: a vertical no-fly cylinder.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ThreatSpec {
    /// Label for reports.
    pub name: Option<String>,
    /// Centre east (metres) or column (raster).
    pub x: f64,
    /// Centre north (metres) or row (raster).
    pub y: f64,
    /// Radius in the file's units (metres, or cells in a raster file). Exactly one of
    /// `radius` and `radius_m`.
    pub radius: Option<f64>,
    /// Radius in metres, whatever the coordinates.
    pub radius_m: Option<f64>,
    /// Drawing height, metres (never enters the cost).
    pub height_m: Option<f64>,
}

/// `[wind]`: a grid of regions over the map.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct WindSpec {
    /// `rows × cols` vectors `[east_mps, north_mps]` (the direction the air moves), row 0 at
    /// the north; every row must have the same length.
    pub regions_mps: Vec<Vec<[f64; 2]>>,
}

/// `[vehicle]`: UAV parameters shared by the fleet.
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSpec {
    /// UAV diameter D, metres (1).
    pub diameter_m: Option<f64>,
    /// Safety distance S around threats, metres (10).
    pub safety_distance_m: Option<f64>,
    /// Default airspeed, m/s (15) (a `[[uav]]` may override it).
    pub airspeed_mps: Option<f64>,
    /// Largest turning angle at a node, degrees (45).
    pub max_turn_deg: Option<f64>,
    /// Largest |climb angle| of a segment, degrees (45).
    pub max_climb_deg: Option<f64>,
    /// Largest wind heading deviation per segment, degrees (30).
    pub max_wind_deviation_deg: Option<f64>,
    /// Required UAV–UAV distance in the file's units (cells in a raster file). Exclusive with
    /// `separation_m`.
    pub separation: Option<f64>,
    /// Required UAV–UAV distance in metres (30).
    pub separation_m: Option<f64>,
}

/// `[[uav]]`: one drone of the fleet.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct UavEntry {
    /// Unique identifier (used by `--uav`).
    pub id: String,
    /// Fixed start point.
    pub start: PointSpec,
    /// Fixed goal point.
    pub goal: PointSpec,
    /// Number of free nodes n (12).
    pub nodes: Option<usize>,
    /// Airspeed, m/s (the vehicle's).
    pub airspeed_mps: Option<f64>,
}

/// `{ x = …, y = …, agl_m = … }`: a fixed path point.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct PointSpec {
    /// East (metres) or column (raster).
    pub x: f64,
    /// North (metres) or row (raster).
    pub y: f64,
    /// Height above ground level, metres.
    pub agl_m: f64,
}

/// `[weights]`: the scalar-cost weights `b1..b5` (spec §7).
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct WeightsSpec {
    /// b1, path length (0.25).
    pub length: Option<f64>,
    /// b2, threat cost (0.25).
    pub threat: Option<f64>,
    /// b3, altitude cost (0.15).
    pub altitude: Option<f64>,
    /// b4, smoothness (0.15).
    pub smoothness: Option<f64>,
    /// b5, wind heading deviation (0.20).
    pub wind: Option<f64>,
}

/// `[smoothness]`: F4 weights.
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SmoothnessSpec {
    /// a1, weight of the turning angles (1).
    pub turn: Option<f64>,
    /// a2, weight of the climb-angle changes (1).
    pub climb: Option<f64>,
}

/// `[encoding]`: options of the spherical encoding (spec §2).
#[derive(Debug, Clone, PartialEq, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct EncodingSpec {
    /// Half-width of the azimuth cone around the goal bearing, degrees (45, the paper's; at
    /// most 90).
    pub azimuth_half_width_deg: Option<f64>,
}

/// `[optimizer]`: how the fleet is planned.
#[derive(Debug, Clone, PartialEq, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct OptimizerSpec {
    /// One of `pvde-mojs` (default), `mojs`, `mojs-tuned`, `mopso`, `nsga2`, `js`.
    pub algorithm: Option<String>,
    /// Population (swarm) size N (100).
    pub population: Option<usize>,
    /// Main-loop iterations T [50 when `evaluations` is absent].
    pub iterations: Option<usize>,
    /// Evaluation budget E (exclusive with `iterations`).
    pub evaluations: Option<usize>,
    /// Run seed (1).
    pub seed: Option<u64>,
    /// Initial seeds offered to the optimizer: `none`, `line` or `graph` (default `graph`).
    pub seeding: Option<String>,
    /// Refine each chosen path by a bounded local search (default true; `--refine`). Left out
    /// of run.json's echo of the file when absent, so plans that do not set it keep their bytes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub refine: Option<bool>,
    /// The refinement's budget as a share of the run's evaluations (default 0.05, in (0, 0.5]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub refine_share: Option<f64>,
}
