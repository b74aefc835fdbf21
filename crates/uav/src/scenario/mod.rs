//! Scenarios: a TOML file (or a bundled one) describing the terrain, the threats, the wind, the
//! UAV parameters, the fleet and the optimizer settings of a mission (spec `uav-model.md` §1,
//! §6, §8; `architecture.md` data flow `scenario.toml ──► uav::Scenario ──► uav::PathProblem`).
//!
//! - [`schema`]: the file format as serde types (`deny_unknown_fields` everywhere);
//! - [`validate`]: checks every field (file, field, value and what was expected in each
//!   message), refuses oversized inputs before allocating, loads the terrain and converts
//!   raster input coordinates to the model frame (§1);
//! - [`bundled`]: the scenarios shipped inside the binary (§8);
//! - [`input`]: decision-vector / waypoint rows for `firepath evaluate --scenario`;
//! - [`report`]: the per-row evaluation report of `firepath evaluate --scenario`.
//!
//! A validated [`Scenario`] keeps every horizontal position in **both** frames: the model frame
//! (metres, [`LocalPoint`]) for the firepath cost model and SPSO's 1-based raster frame
//! ([`RasterPos`]) for the parity model, which must see raster inputs exactly as written so the
//! oracles are reproduced bit for bit. [`Scenario::path_config`] picks the right one.

pub mod bundled;
mod error;
pub mod input;
pub mod report;
pub mod schema;
pub mod validate;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use terrain::{Dem, LocalPoint};

pub use error::ScenarioError;
pub use schema::{Coordinates, CostModelName, ScenarioFile};
pub use validate::{LoadOptions, ScenarioLimits};

use crate::config::{
    AltitudeBand, CostModel, ObjectiveWeights, PathConfig, PlanPoint, Threat, TimedPath, UavParams,
    WindField,
};

/// The environment variable that supplies a DEM file to scenarios whose terrain is a file
/// (`--dem PATH` takes precedence).
pub const DEM_ENV_VAR: &str = "FIREPATH_DEM";

/// The optimizer of a scenario whose `[optimizer]` names none (and so of `firepath plan` on
/// `default`, `christmas-island` and the hard scenarios): the best median normalised HV over
/// the bundled UAV scenarios in a lab campaign (issue #13 item 7; 20 algorithms × 10 seeds,
/// paper budget, graph seeding — the numbers and the command are in `docs/results-uav.md`).
/// `paper-run-*` and `spso` name `pvde-mojs` themselves.
pub const DEFAULT_ALGORITHM: &str = "nsga3";

/// A horizontal position in SPSO's raster frame: 1-based column and row of pixel centres,
/// row 1 at the north edge (fractional values allowed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RasterPos {
    /// Column, 1 = centre of the western column.
    pub col: f64,
    /// Row, 1 = centre of the northern row.
    pub row: f64,
}

impl RasterPos {
    /// The model-frame point of this raster position on `dem`
    /// (`x_m = (col − 0.5)·cell_w`, `y_m = (rows − row + 0.5)·cell_h`, spec §1).
    ///
    /// ```
    /// use terrain::Dem;
    /// use uav::scenario::RasterPos;
    /// let dem = Dem::new(879, 1045, 5.0, 5.0, vec![0.0; 879 * 1045], None).unwrap();
    /// let p = RasterPos { col: 1.0, row: 879.0 }.to_local(&dem);
    /// assert_eq!((p.x_m, p.y_m), (2.5, 2.5)); // the south-west pixel centre
    /// ```
    pub fn to_local(self, dem: &Dem) -> LocalPoint {
        LocalPoint::new(
            (self.col - 0.5) * dem.cell_width_m(),
            (dem.rows() as f64 - self.row + 0.5) * dem.cell_height_m(),
        )
    }

    /// The raster position of a model-frame point (inverse of [`RasterPos::to_local`]).
    pub fn from_local(p: LocalPoint, dem: &Dem) -> Self {
        Self {
            col: p.x_m / dem.cell_width_m() + 0.5,
            row: dem.rows() as f64 - p.y_m / dem.cell_height_m() + 0.5,
        }
    }
}

/// A fixed path point of a scenario, in both frames, with its height above ground.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScenarioPoint {
    /// Model frame (metres).
    pub local: LocalPoint,
    /// SPSO raster frame (exactly as written when the file uses raster coordinates).
    pub raster: RasterPos,
    /// Height above ground level, metres.
    pub agl_m: f64,
}

/// A threat cylinder in both frames.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioThreat {
    /// Label (`threat 1`, … when the file gives none).
    pub name: String,
    /// Centre in the model frame.
    pub centre: LocalPoint,
    /// Centre in the raster frame.
    pub centre_raster: RasterPos,
    /// Radius in metres (model frame).
    pub radius_m: f64,
    /// Radius in cells (raster frame; exactly as written in a raster file).
    pub radius_cells: f64,
    /// Drawing height, metres.
    pub height_m: Option<f64>,
}

/// One UAV of the fleet.
#[derive(Debug, Clone, PartialEq)]
pub struct UavSpec {
    /// Unique identifier.
    pub id: String,
    /// Fixed start.
    pub start: ScenarioPoint,
    /// Fixed goal.
    pub goal: ScenarioPoint,
    /// Number of free nodes n.
    pub n_nodes: usize,
    /// Airspeed, m/s.
    pub airspeed_mps: f64,
}

/// The optimizer's budget: iterations T or evaluations E (`algorithms.md` §0.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OptimizerBudget {
    /// Main-loop iterations T.
    Iterations(usize),
    /// Evaluations E, initial population included.
    Evaluations(usize),
}

impl OptimizerBudget {
    /// The engine's termination criterion for this budget.
    pub fn termination(self) -> moo::Termination {
        match self {
            OptimizerBudget::Iterations(t) => moo::Termination::MaxIterations(t),
            OptimizerBudget::Evaluations(e) => moo::Termination::MaxEvaluations(e),
        }
    }
}

/// Validated optimizer settings.
#[derive(Debug, Clone, PartialEq)]
pub struct OptimizerSettings {
    /// A name of the engine's algorithm catalogue ([`moo::algorithms::registry`]), canonical
    /// (lower case).
    pub algorithm: String,
    /// Population size N.
    pub population: usize,
    /// Budget.
    pub budget: OptimizerBudget,
    /// Run seed.
    pub seed: u64,
    /// Seeds offered to the optimizer (issue 14; default [`crate::SeedingMode::Graph`]).
    pub seeding: crate::SeedingMode,
    /// Refine each chosen path ([`crate::refine`], issue 14 item 4; default on).
    pub refine: bool,
    /// The refinement's evaluation budget as a share of the evaluations the UAV's run spent
    /// (default [`OptimizerSettings::DEFAULT_REFINE_SHARE`], in (0, 0.5]).
    pub refine_share: f64,
}

impl OptimizerSettings {
    /// The default refinement share: 5 % of the run's evaluations (issue 14 item 4).
    pub const DEFAULT_REFINE_SHARE: f64 = 0.05;
    /// The largest refinement share a scenario may ask for.
    pub const MAX_REFINE_SHARE: f64 = 0.5;
}

/// Where the terrain came from.
#[derive(Debug, Clone, PartialEq)]
pub enum TerrainSource {
    /// A DEM file (the resolved path that was read).
    File(PathBuf),
    /// `terrain`'s synthetic generator.
    Synthetic(schema::SyntheticParams),
}

/// Where the scenario came from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ScenarioOrigin {
    /// A file on disk.
    File(PathBuf),
    /// A scenario bundled in the binary ([`bundled`]).
    Bundled(&'static str),
    /// Text given in memory, resolved against a base folder.
    Text(PathBuf),
}

/// A validated scenario: every value checked, the terrain loaded, positions in both frames.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// Name (the file's `name`, else the file stem or the bundled name).
    pub name: String,
    /// Where it came from.
    pub origin: ScenarioOrigin,
    /// How messages name it (the path, or `bundled scenario "…"`).
    pub label: String,
    /// The cost model.
    pub cost_model: CostModel,
    /// The frame the file was written in.
    pub coordinates: Coordinates,
    /// Where the terrain came from.
    pub terrain_source: TerrainSource,
    /// The terrain (cell-size override applied, georeference dropped when
    /// `geographic = false`).
    pub dem: Arc<Dem>,
    /// The NoData rule applied to the terrain and what it did.
    pub nodata: (terrain::NodataRule, terrain::VoidReport),
    /// Altitude band of the free nodes.
    pub band: AltitudeBand,
    /// Threats.
    pub threats: Vec<ScenarioThreat>,
    /// Wind regions (calm when the file has none).
    pub wind: WindField,
    /// Vehicle parameters shared by the fleet (`airspeed_mps` is the fleet default).
    pub vehicle: UavParams,
    /// Required UAV–UAV distance in metres (model frame).
    pub separation_m: f64,
    /// The same in cells (raster frame).
    pub separation_cells: f64,
    /// The fleet in priority order.
    pub uavs: Vec<UavSpec>,
    /// Scalar-cost and F4 weights.
    pub weights: ObjectiveWeights,
    /// Optimizer settings.
    pub optimizer: OptimizerSettings,
    /// Azimuth cone half-width of the encoding, degrees (`[encoding]`, default 45).
    pub azimuth_half_width_deg: f64,
    /// The file as parsed.
    pub file: ScenarioFile,
    /// Physically implausible but legal settings, one sentence each naming the file and the
    /// field (an altitude band above 10 km, wind faster than a UAV's airspeed, two UAVs with
    /// identical start and goal). Front ends print them as `warning:` lines and continue.
    pub warnings: Vec<String>,
}

impl Scenario {
    /// Loads and validates a scenario file, taking a DEM override from `FIREPATH_DEM` when set.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, ScenarioError> {
        Self::load_with(path, &LoadOptions::from_env())
    }

    /// Loads and validates a scenario file with explicit options.
    pub fn load_with(path: impl AsRef<Path>, options: &LoadOptions) -> Result<Self, ScenarioError> {
        validate::load_file(path.as_ref(), options)
    }

    /// Parses and validates scenario text; relative DEM paths are resolved against `base_dir`.
    /// Takes a DEM override from `FIREPATH_DEM` when set.
    pub fn from_toml_str(text: &str, base_dir: impl AsRef<Path>) -> Result<Self, ScenarioError> {
        Self::from_toml_str_with(text, base_dir, &LoadOptions::from_env())
    }

    /// [`Scenario::from_toml_str`] with explicit options.
    pub fn from_toml_str_with(
        text: &str,
        base_dir: impl AsRef<Path>,
        options: &LoadOptions,
    ) -> Result<Self, ScenarioError> {
        let base = base_dir.as_ref().to_path_buf();
        validate::from_text(
            text,
            ScenarioOrigin::Text(base.clone()),
            "<scenario text>".to_string(),
            &base,
            options,
        )
    }

    /// A bundled scenario by name ([`bundled::NAMES`]); DEM-based ones need `FIREPATH_DEM` or
    /// the DEM in the current folder.
    pub fn bundled(name: &str) -> Result<Self, ScenarioError> {
        Self::bundled_with(name, &LoadOptions::from_env())
    }

    /// [`Scenario::bundled`] with explicit options.
    pub fn bundled_with(name: &str, options: &LoadOptions) -> Result<Self, ScenarioError> {
        let (name, text) = bundled::get(name).ok_or_else(|| ScenarioError::UnknownScenario {
            name: name.to_string(),
            available: bundled::NAMES.join(", "),
            hint: bundled::did_you_mean(name),
        })?;
        validate::from_text(
            text,
            ScenarioOrigin::Bundled(name),
            format!("bundled scenario \"{name}\""),
            Path::new("."),
            options,
        )
    }

    /// A bundled name, else a file path.
    pub fn resolve(name_or_path: &str) -> Result<Self, ScenarioError> {
        Self::resolve_with(name_or_path, &LoadOptions::from_env())
    }

    /// [`Scenario::resolve`] with explicit options: an existing file at that path first,
    /// otherwise a bundled name, otherwise an error naming what the path is (folder, FIFO, …)
    /// or, when nothing is there, listing the bundled names.
    pub fn resolve_with(name_or_path: &str, options: &LoadOptions) -> Result<Self, ScenarioError> {
        let path = Path::new(name_or_path);
        if path.is_file() {
            return Self::load_with(path, options);
        }
        if bundled::get(name_or_path).is_some() {
            return Self::bundled_with(name_or_path, options);
        }
        // It exists but is no regular file (a folder, a FIFO, a device, unreadable): say so.
        if std::fs::symlink_metadata(path).is_ok() {
            return Self::load_with(path, options);
        }
        Err(ScenarioError::UnknownScenario {
            name: name_or_path.to_string(),
            available: bundled::NAMES.join(", "),
            hint: bundled::did_you_mean(name_or_path),
        })
    }

    /// The UAV with this id.
    pub fn uav(&self, id: &str) -> Result<&UavSpec, ScenarioError> {
        self.uavs
            .iter()
            .find(|u| u.id == id)
            .ok_or_else(|| ScenarioError::UnknownUav {
                file: self.label.clone(),
                id: id.to_string(),
                available: self
                    .uavs
                    .iter()
                    .map(|u| u.id.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            })
    }

    /// The same scenario under another cost model. Positions are kept in both frames, so the
    /// switch is exact: e.g. a paper run evaluated with SPSO's parity cost sees its raster
    /// coordinates exactly as written.
    pub fn with_cost_model(mut self, cost_model: CostModel) -> Self {
        self.cost_model = cost_model;
        self
    }

    /// True when exports can give WGS84 positions for this scenario's terrain: the DEM has a
    /// georeference **and** it converts the terrain's centre to WGS84 (a georeference whose
    /// map projection cannot be inverted does not place the scenario on the globe). The one
    /// definition every output (CSV columns, mission files, notes) asks.
    pub fn is_geographic(&self) -> bool {
        let extent = self.dem.extent_m();
        self.dem.georef().is_some()
            && self
                .dem
                .to_wgs84(terrain::LocalPoint::new(
                    extent.width_m() / 2.0,
                    extent.height_m() / 2.0,
                ))
                .is_some()
    }

    /// The model configuration of one UAV, in the frame its cost model needs (model frame for
    /// firepath, raster frame for parity — see [`crate::config`]), with the given paths of
    /// earlier UAVs for the separation constraint.
    pub fn path_config(&self, uav: &UavSpec, earlier_paths: Vec<TimedPath>) -> PathConfig {
        let parity = self.cost_model == CostModel::SpsoParity;
        let point = |p: &ScenarioPoint| {
            if parity {
                PlanPoint::new(p.raster.col, p.raster.row, p.agl_m)
            } else {
                PlanPoint::new(p.local.x_m, p.local.y_m, p.agl_m)
            }
        };
        let threats = self
            .threats
            .iter()
            .map(|t| {
                if parity {
                    Threat {
                        x: t.centre_raster.col,
                        y: t.centre_raster.row,
                        radius_m: t.radius_cells,
                        height_m: t.height_m,
                    }
                } else {
                    Threat {
                        x: t.centre.x_m,
                        y: t.centre.y_m,
                        radius_m: t.radius_m,
                        height_m: t.height_m,
                    }
                }
            })
            .collect();
        PathConfig {
            name: format!("{}/{}", self.name, uav.id),
            cost_model: self.cost_model,
            start: point(&uav.start),
            goal: point(&uav.goal),
            n_nodes: uav.n_nodes,
            band: self.band,
            threats,
            wind: self.wind.clone(),
            uav: UavParams {
                airspeed_mps: uav.airspeed_mps,
                ..self.vehicle
            },
            weights: self.weights,
            separation_m: if parity {
                self.separation_cells
            } else {
                self.separation_m
            },
            earlier_paths,
            azimuth_half_width_deg: self.azimuth_half_width_deg,
        }
    }
}
