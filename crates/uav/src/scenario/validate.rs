//! Validation of a parsed scenario file into a [`Scenario`] (spec `uav-model.md` §1–§8).
//!
//! Order matters for safety: the text size is checked before parsing, and the counts that drive
//! allocations (UAVs, nodes per UAV, threats, wind regions, synthetic raster size) are checked
//! against [`ScenarioLimits`] before anything is built. Then every scalar is checked (finite,
//! in range), the terrain is loaded (DEM override → `FIREPATH_DEM` → path relative to the
//! scenario file), raster input coordinates are converted to the model frame (§1:
//! `x_m = (col − 0.5)·cell`, `y_m = (rows − row + 0.5)·cell`, lengths without `_m` × cell), and
//! finally the geometry is checked against the map (start and goal inside the pixel-centre
//! extent, outside every threat's collision radius `R + D`, start ≠ goal).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use terrain::{Dem, LocalPoint};

use super::error::ScenarioError;
use super::schema::{
    Coordinates, CostModelName, PointSpec, ScenarioFile, SyntheticParams, ThreatSpec, UavEntry,
};
use super::{
    OptimizerBudget, OptimizerSettings, RasterPos, Scenario, ScenarioOrigin, ScenarioPoint,
    ScenarioThreat, TerrainSource, UavSpec, DEM_ENV_VAR,
};
use crate::config::{AltitudeBand, CostModel, ObjectiveWeights, UavParams, WindField, WindVector};
use crate::reachability::{Disk, Reachability, ThreatMap};

/// Documented size limits, checked before any large allocation. Raise them explicitly (in code,
/// or with the CLI's `--limit NAME=N`) for unusually large missions. An exceeded limit is a
/// [`ScenarioError::Limit`] naming the field and the limit's name as the CLI spells it (`uavs`,
/// `nodes_per_uav`, `threats`, `wind_regions`, `synthetic_cells`, `synthetic_work`,
/// `scenario_bytes`, `population`; the DEM's are `raster_side` and `raster_cells`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ScenarioLimits {
    /// Largest scenario file, bytes (4 MiB).
    pub max_file_bytes: u64,
    /// Most UAVs in the fleet (100).
    pub max_uavs: usize,
    /// Most free nodes per UAV (1000).
    pub max_nodes_per_uav: usize,
    /// Most threats (10 000).
    pub max_threats: usize,
    /// Most wind regions (rows × cols) (10 000).
    pub max_wind_regions: usize,
    /// Most cells of a synthetic terrain (16 777 216 = 4096²).
    pub max_synthetic_cells: usize,
    /// Largest `optimizer.population` (100 000).
    pub max_population: usize,
    /// Most term evaluations of a synthetic terrain, rows × cols × (hills + octaves + ridge +
    /// valley) (`terrain::synthetic::MAX_TERM_EVALUATIONS`, 2²⁸).
    pub max_synthetic_work: usize,
    /// Limits of the DEM file the scenario names (`terrain::ReadLimits`).
    pub raster: terrain::ReadLimits,
}

impl Default for ScenarioLimits {
    fn default() -> Self {
        Self {
            max_file_bytes: 4 << 20,
            max_uavs: 100,
            max_nodes_per_uav: 1000,
            max_threats: 10_000,
            max_wind_regions: 10_000,
            max_synthetic_cells: 4096 * 4096,
            max_population: 100_000,
            max_synthetic_work: terrain::synthetic::MAX_TERM_EVALUATIONS,
            raster: terrain::ReadLimits::default(),
        }
    }
}

/// How to load a scenario: DEM overrides and limits.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LoadOptions {
    /// `--dem PATH`: replaces the scenario's terrain, file or synthetic.
    pub dem_override: Option<PathBuf>,
    /// `FIREPATH_DEM`: replaces the DEM file of scenarios whose terrain is a file (a synthetic
    /// terrain is kept, so a global setting cannot silently change the `default` scenario).
    pub env_dem: Option<PathBuf>,
    /// `--nodata RULE`: replaces the scenario's `[terrain] nodata`.
    pub nodata: Option<terrain::NodataRule>,
    /// `--band N`: the band of a multi-band DEM file (1-based; default 1).
    pub band: Option<usize>,
    /// Size limits.
    pub limits: ScenarioLimits,
}

impl LoadOptions {
    /// Default limits, no `--dem`, and `FIREPATH_DEM` from the environment (when non-empty).
    pub fn from_env() -> Self {
        Self {
            env_dem: std::env::var_os(DEM_ENV_VAR)
                .filter(|v| !v.is_empty())
                .map(PathBuf::from),
            ..Self::default()
        }
    }

    /// Sets `--dem PATH`.
    pub fn with_dem(mut self, dem: impl Into<PathBuf>) -> Self {
        self.dem_override = Some(dem.into());
        self
    }
}

pub(crate) fn load_file(path: &Path, options: &LoadOptions) -> Result<Scenario, ScenarioError> {
    let io = |source| ScenarioError::Io {
        path: path.to_path_buf(),
        error: source,
    };
    // A device reports length 0 and never ends (/dev/zero), a FIFO blocks in open: only regular
    // files are read, and never more than the limit even if the file grows meanwhile.
    if let Some(problem) = outfile::regular_file_problem(path) {
        return Err(ScenarioError::BadPath {
            prefix: String::new(),
            path: path.to_path_buf(),
            from: "the scenario argument".into(),
            problem,
            expected: "a scenario TOML file",
        });
    }
    let meta = std::fs::metadata(path).map_err(io)?;
    let label = path.display().to_string();
    let too_large = |len: u64| ScenarioError::Limit {
        file: label.clone(),
        field: "file size".into(),
        value: format!("{len} bytes"),
        limit: format!("{} bytes", options.limits.max_file_bytes),
        limit_name: "scenario_bytes",
    };
    if meta.len() > options.limits.max_file_bytes {
        return Err(too_large(meta.len()));
    }
    let mut text = String::new();
    {
        use std::io::Read as _;
        std::fs::File::open(path)
            .map_err(io)?
            .take(options.limits.max_file_bytes.saturating_add(1))
            .read_to_string(&mut text)
            .map_err(io)?;
    }
    if text.len() as u64 > options.limits.max_file_bytes {
        return Err(too_large(text.len() as u64));
    }
    let base = path
        .parent()
        .map(Path::to_path_buf)
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or_else(|| PathBuf::from("."));
    let mut scenario = from_text(
        &text,
        ScenarioOrigin::File(path.to_path_buf()),
        label,
        &base,
        options,
    )?;
    if scenario.file.name.is_none() {
        if let Some(stem) = path.file_stem() {
            scenario.name = stem.to_string_lossy().into_owned();
        }
    }
    Ok(scenario)
}

pub(crate) fn from_text(
    text: &str,
    origin: ScenarioOrigin,
    label: String,
    base_dir: &Path,
    options: &LoadOptions,
) -> Result<Scenario, ScenarioError> {
    let limits = &options.limits;
    if text.len() as u64 > limits.max_file_bytes {
        return Err(ScenarioError::Limit {
            file: label,
            field: "file size".into(),
            value: format!("{} bytes", text.len()),
            limit: format!("{} bytes", limits.max_file_bytes),
            limit_name: "scenario_bytes",
        });
    }
    let file: ScenarioFile = toml::from_str(text).map_err(|e| ScenarioError::Parse {
        file: label.clone(),
        message: toml_message(text, &e),
    })?;
    let v = Validator {
        label: &label,
        raster: file.coordinates == Coordinates::Raster,
        limits,
    };
    v.check_limits(&file, limits)?;
    v.check_origin_keys(text)?;

    let band = v.band(&file)?;
    let vehicle = v.vehicle(&file)?;
    let weights = v.weights(&file)?;
    let optimizer = v.optimizer(&file)?;
    let azimuth_half_width_deg = match file.encoding.azimuth_half_width_deg {
        None => crate::config::DEFAULT_AZIMUTH_HALF_WIDTH_DEG,
        Some(w) if w > 0.0 && w <= crate::config::MAX_AZIMUTH_HALF_WIDTH_DEG => w,
        Some(w) => {
            return Err(v.err(
                "encoding.azimuth_half_width_deg",
                w,
                "a half-width in (0, 90] degrees (45 is the paper's cone)",
            ))
        }
    };
    v.uav_ids(&file.uavs)?;
    let (dem, terrain_source, nodata) = v.terrain(&file, base_dir, options)?;
    let cell = dem.cell_width_m();

    // Lengths in the file's units → metres and cells.
    let (separation_m, separation_cells) = v.length_pair(
        "vehicle",
        "separation",
        file.vehicle.separation,
        file.vehicle.separation_m,
        30.0,
        cell,
    )?;
    let threats = file
        .threats
        .iter()
        .enumerate()
        .map(|(i, t)| v.threat(i, t, &dem))
        .collect::<Result<Vec<_>, _>>()?;
    let wind = v.wind(&file)?;
    let threat_map = threat_map(&dem, &threats);
    let mut uavs = Vec::with_capacity(file.uavs.len());
    for (i, u) in file.uavs.iter().enumerate() {
        uavs.push(v.uav(i, u, &dem, &threats, &threat_map, &vehicle)?);
    }
    let name = file.name.clone().unwrap_or_else(|| match &origin {
        ScenarioOrigin::Bundled(n) => (*n).to_string(),
        _ => "scenario".to_string(),
    });
    let scenario = Scenario {
        name,
        origin,
        label,
        cost_model: match file.cost_model {
            CostModelName::Firepath => CostModel::Firepath,
            CostModelName::Paper => CostModel::Paper,
            CostModelName::SpsoParity => CostModel::SpsoParity,
        },
        coordinates: file.coordinates,
        terrain_source,
        nodata,
        dem: Arc::new(dem),
        band,
        threats,
        wind,
        vehicle,
        separation_m,
        separation_cells,
        uavs,
        weights,
        optimizer,
        azimuth_half_width_deg,
        file,
        warnings: Vec::new(),
    };
    let mut scenario = scenario;
    scenario.warnings = implausible(&scenario);
    // Backstop: every UAV's model configuration must pass the path model's own checks now,
    // so nothing the checks above missed can fail once the optimization has started.
    for spec in &scenario.uavs {
        scenario
            .path_config(spec, Vec::new())
            .validate(&scenario.dem)
            .map_err(|e| ScenarioError::Model {
                file: scenario.label.clone(),
                uav: spec.id.clone(),
                message: e.to_string(),
            })?;
    }
    Ok(scenario)
}

/// Highest altitude band top a mission plausibly uses, metres above ground (10 km: above any
/// firefighting drone's service ceiling).
const PLAUSIBLE_BAND_TOP_M: f64 = 10_000.0;

/// The warnings of a valid scenario ([`Scenario::warnings`]).
fn implausible(s: &Scenario) -> Vec<String> {
    let mut out = Vec::new();
    let file = &s.label;
    if s.band.h_max_m > PLAUSIBLE_BAND_TOP_M {
        out.push(format!(
            "{file}: field `altitude.h_max_m` = {}: an altitude band above {} km above ground \
             is implausible for a drone; planning anyway",
            fmt_f(s.band.h_max_m),
            PLAUSIBLE_BAND_TOP_M / 1000.0
        ));
    }
    let (mut fastest, mut at) = (0.0f64, (0, 0));
    for r in 0..s.wind.rows {
        for c in 0..s.wind.cols {
            let w = &s.wind.vectors[r * s.wind.cols + c];
            let speed = w.east_mps.hypot(w.north_mps);
            if speed > fastest {
                (fastest, at) = (speed, (r + 1, c + 1));
            }
        }
    }
    for (i, u) in s.uavs.iter().enumerate() {
        if fastest > u.airspeed_mps {
            out.push(format!(
                "{file}: field `wind.regions_mps[{}][{}]` = {} m/s is faster than uav[{}] \
                 (`{}`)'s airspeed {} m/s: it cannot make headway against that wind; planning \
                 anyway",
                at.0,
                at.1,
                fmt_f(fastest),
                i + 1,
                u.id,
                fmt_f(u.airspeed_mps)
            ));
        }
        if let Some(j) = s.uavs[..i]
            .iter()
            .position(|w| w.start == u.start && w.goal == u.goal)
        {
            out.push(format!(
                "{file}: uav[{}] (`{}`) has the same start and goal as uav[{}] (`{}`): two \
                 UAVs take off from one point, so their separation cannot hold at the start; \
                 planning anyway",
                i + 1,
                u.id,
                j + 1,
                s.uavs[j].id
            ));
        }
    }
    out
}

/// The parser's message on one line, prefixed with the line and column it points at (the
/// multi-line caret drawing of `toml`'s `Display` is dropped).
fn toml_message(text: &str, e: &toml::de::Error) -> String {
    let message = e.message().trim().replace('\n', " ");
    match e.span() {
        Some(span) => {
            let before = &text[..span.start.min(text.len())];
            let line = before.matches('\n').count() + 1;
            let line_start = before.rfind('\n').map_or(0, |i| i + 1);
            let column = before.len() - line_start + 1;
            // Quote the offending line: it names the key even when the message does not.
            let source_line: String = text[line_start..]
                .lines()
                .next()
                .unwrap_or("")
                .trim()
                .chars()
                .take(80)
                .collect();
            format!("line {line}, column {column} (`{source_line}`): {message}")
        }
        None => message,
    }
}

/// Where a DEM path came from, for messages.
#[derive(Clone, Copy)]
enum DemFrom {
    /// `--dem PATH` ([`LoadOptions::dem_override`]).
    Flag,
    /// `FIREPATH_DEM`.
    Env,
    /// The scenario's `[terrain] dem`.
    Scenario,
}

struct Validator<'a> {
    label: &'a str,
    raster: bool,
    limits: &'a ScenarioLimits,
}

/// The scenario's threats as disks on the map's pixel-centre extent (where path nodes are
/// clamped, spec §2), prepared once for every UAV's reachability check.
fn threat_map(dem: &Dem, threats: &[ScenarioThreat]) -> ThreatMap {
    let (cw, ch) = (dem.cell_width_m(), dem.cell_height_m());
    let min = LocalPoint::new(0.5 * cw, 0.5 * ch);
    let max = LocalPoint::new(
        (dem.cols() as f64 - 0.5) * cw,
        (dem.rows() as f64 - 0.5) * ch,
    );
    let disks: Vec<Disk> = threats
        .iter()
        .map(|t| Disk {
            centre: t.centre,
            radius_m: t.radius_m,
        })
        .collect();
    ThreatMap::new(min, max, &disks)
}

/// A value as the messages show it: plain decimals for everyday magnitudes, exponent form
/// beyond (`1e308`, not a 309-digit number).
fn fmt_f(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || !a.is_finite() || (1e-4..1e15).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// Largest magnitude of any number in a scenario. Far beyond every physical quantity it holds
/// (map coordinates in UTM metres are below 1e7), and small enough that squares, sums over
/// nodes and weights × objectives stay finite: `1e308` reached the engine as an infinite
/// objective or bound, reported without the field's name.
const MAX_MAGNITUDE: f64 = 1e9;

impl Validator<'_> {
    fn err(
        &self,
        field: impl Into<String>,
        value: impl std::fmt::Display,
        expected: impl Into<String>,
    ) -> ScenarioError {
        ScenarioError::invalid(self.label, field, value, expected)
    }

    fn limit(
        &self,
        field: impl Into<String>,
        value: usize,
        limit: usize,
        limit_name: &'static str,
    ) -> Result<(), ScenarioError> {
        if value > limit {
            return Err(ScenarioError::Limit {
                file: self.label.to_string(),
                field: field.into(),
                value: value.to_string(),
                limit: limit.to_string(),
                limit_name,
            });
        }
        Ok(())
    }

    fn check_limits(
        &self,
        file: &ScenarioFile,
        limits: &ScenarioLimits,
    ) -> Result<(), ScenarioError> {
        self.limit(
            "uav (number of [[uav]] entries)",
            file.uavs.len(),
            limits.max_uavs,
            "uavs",
        )?;
        for (i, u) in file.uavs.iter().enumerate() {
            if let Some(n) = u.nodes {
                self.limit(
                    format!("uav[{}].nodes", i + 1),
                    n,
                    limits.max_nodes_per_uav,
                    "nodes_per_uav",
                )?;
            }
        }
        self.limit(
            "threat (number of [[threat]] entries)",
            file.threats.len(),
            limits.max_threats,
            "threats",
        )?;
        if let Some(w) = &file.wind {
            let cols = w.regions_mps.first().map_or(0, Vec::len);
            self.limit(
                "wind.regions_mps (rows x cols)",
                w.regions_mps.len().saturating_mul(cols),
                limits.max_wind_regions,
                "wind_regions",
            )?;
        }
        if let Some(population) = file.optimizer.population {
            self.limit(
                "optimizer.population",
                population,
                limits.max_population,
                "population",
            )?;
        }
        if let Some(s) = &file.terrain.synthetic {
            self.limit(
                "terrain.synthetic (rows x cols)",
                s.rows.saturating_mul(s.cols),
                limits.max_synthetic_cells,
                "synthetic_cells",
            )?;
        }
        Ok(())
    }

    /// `terrain.synthetic.origin` is `terrain::LatLon`, which accepts unknown keys; refuse them
    /// here so a misspelt `lat` is an error like everywhere else.
    fn check_origin_keys(&self, text: &str) -> Result<(), ScenarioError> {
        let Ok(table) = text.parse::<toml::Table>() else {
            return Ok(());
        };
        let origin = table
            .get("terrain")
            .and_then(|t| t.get("synthetic"))
            .and_then(|s| s.get("origin"))
            .and_then(toml::Value::as_table);
        if let Some(origin) = origin {
            if let Some(k) = origin
                .keys()
                .find(|k| !["lat_deg", "lon_deg"].contains(&k.as_str()))
            {
                return Err(self.err(
                    "terrain.synthetic.origin",
                    format!("unknown field `{k}`"),
                    "only lat_deg and lon_deg",
                ));
            }
        }
        Ok(())
    }

    fn finite(&self, field: &str, v: f64) -> Result<f64, ScenarioError> {
        if !v.is_finite() {
            Err(self.err(field, fmt_f(v), "a finite number"))
        } else if v.abs() > MAX_MAGNITUDE {
            Err(self.err(field, fmt_f(v), "a number within ±1e9"))
        } else {
            Ok(v)
        }
    }

    /// A finite value `> 0` (`strict`) or `≥ 0`.
    fn non_negative(&self, field: &str, v: f64, strict: bool) -> Result<f64, ScenarioError> {
        if v.is_finite() && (v < 0.0 || (strict && v == 0.0)) {
            let what = if strict {
                "a finite number > 0"
            } else {
                "a finite number >= 0"
            };
            return Err(self.err(field, fmt_f(v), what));
        }
        self.finite(field, v)
    }

    fn angle_deg(
        &self,
        field: &str,
        v: Option<f64>,
        default_deg: f64,
    ) -> Result<f64, ScenarioError> {
        let d = v.unwrap_or(default_deg);
        self.finite(field, d)?;
        if !(d > 0.0 && d <= 180.0) {
            return Err(self.err(field, fmt_f(d), "an angle in degrees in (0, 180]"));
        }
        Ok(d.to_radians())
    }

    fn band(&self, file: &ScenarioFile) -> Result<AltitudeBand, ScenarioError> {
        let a = &file.altitude;
        let h_min = self.non_negative("altitude.h_min_m", a.h_min_m.unwrap_or(100.0), false)?;
        let h_max = self.finite("altitude.h_max_m", a.h_max_m.unwrap_or(200.0))?;
        if h_min >= h_max {
            return Err(self.err(
                "altitude.h_min_m",
                format!("{h_min} (h_max_m = {h_max})"),
                "h_min_m < h_max_m",
            ));
        }
        Ok(AltitudeBand {
            h_min_m: h_min,
            h_max_m: h_max,
        })
    }

    fn vehicle(&self, file: &ScenarioFile) -> Result<UavParams, ScenarioError> {
        let s = &file.vehicle;
        let d = UavParams::default();
        Ok(UavParams {
            diameter_m: self.non_negative(
                "vehicle.diameter_m",
                s.diameter_m.unwrap_or(d.diameter_m),
                false,
            )?,
            safety_distance_m: self.non_negative(
                "vehicle.safety_distance_m",
                s.safety_distance_m.unwrap_or(d.safety_distance_m),
                false,
            )?,
            airspeed_mps: self.non_negative(
                "vehicle.airspeed_mps",
                s.airspeed_mps.unwrap_or(d.airspeed_mps),
                true,
            )?,
            min_clearance_m: self.non_negative(
                "altitude.min_clearance_m",
                file.altitude.min_clearance_m.unwrap_or(d.min_clearance_m),
                true,
            )?,
            max_turn_rad: self.angle_deg("vehicle.max_turn_deg", s.max_turn_deg, 45.0)?,
            max_climb_rad: self.angle_deg("vehicle.max_climb_deg", s.max_climb_deg, 45.0)?,
            max_wind_deviation_rad: self.angle_deg(
                "vehicle.max_wind_deviation_deg",
                s.max_wind_deviation_deg,
                30.0,
            )?,
        })
    }

    fn weights(&self, file: &ScenarioFile) -> Result<ObjectiveWeights, ScenarioError> {
        let d = ObjectiveWeights::default();
        let w = &file.weights;
        let given = [w.length, w.threat, w.altitude, w.smoothness, w.wind];
        let names = [
            "weights.length",
            "weights.threat",
            "weights.altitude",
            "weights.smoothness",
            "weights.wind",
        ];
        let mut b = d.b;
        for k in 0..5 {
            b[k] = self.non_negative(names[k], given[k].unwrap_or(d.b[k]), false)?;
        }
        if b.iter().all(|&x| x == 0.0) {
            return Err(self.err("weights", "all zero", "at least one weight > 0"));
        }
        Ok(ObjectiveWeights {
            b,
            turn_a1: self.non_negative(
                "smoothness.turn",
                file.smoothness.turn.unwrap_or(d.turn_a1),
                false,
            )?,
            climb_a2: self.non_negative(
                "smoothness.climb",
                file.smoothness.climb.unwrap_or(d.climb_a2),
                false,
            )?,
        })
    }

    fn optimizer(&self, file: &ScenarioFile) -> Result<OptimizerSettings, ScenarioError> {
        let o = &file.optimizer;
        let algorithm = o
            .algorithm
            .clone()
            .unwrap_or_else(|| super::DEFAULT_ALGORITHM.to_string());
        let algorithm = match moo::algorithms::registry::lookup(&algorithm) {
            Ok(d) => d.name.to_string(),
            Err(_) => {
                let known = moo::algorithms::registry::names().join(", ");
                let hint = moo::algorithms::registry::suggestion(&algorithm)
                    .map(|s| format!(" (did you mean \"{s}\"?)"))
                    .unwrap_or_default();
                return Err(self.err(
                    "optimizer.algorithm",
                    format!("\"{algorithm}\""),
                    format!("one of {known}{hint}"),
                ));
            }
        };
        let population = o.population.unwrap_or(100);
        if population == 0 {
            return Err(self.err("optimizer.population", 0, "at least 1"));
        }
        let budget = match (o.iterations, o.evaluations) {
            (Some(_), Some(_)) => {
                return Err(self.err(
                    "optimizer.evaluations",
                    "given together with optimizer.iterations",
                    "at most one of iterations and evaluations",
                ))
            }
            (Some(0), None) => return Err(self.err("optimizer.iterations", 0, "at least 1")),
            (Some(t), None) => OptimizerBudget::Iterations(t),
            (None, Some(0)) => return Err(self.err("optimizer.evaluations", 0, "at least 1")),
            (None, Some(e)) => OptimizerBudget::Evaluations(e),
            (None, None) => OptimizerBudget::Iterations(50),
        };
        let seeding = match o.seeding.as_deref() {
            None => crate::SeedingMode::Graph,
            Some(name) => crate::SeedingMode::parse(name).ok_or_else(|| {
                self.err(
                    "optimizer.seeding",
                    format!("\"{}\"", name.chars().take(80).collect::<String>()),
                    format!("one of {}", crate::SeedingMode::NAMES.join(", ")),
                )
            })?,
        };
        let refine_share = o
            .refine_share
            .unwrap_or(OptimizerSettings::DEFAULT_REFINE_SHARE);
        if !(refine_share > 0.0 && refine_share <= OptimizerSettings::MAX_REFINE_SHARE) {
            return Err(self.err(
                "optimizer.refine_share",
                refine_share,
                format!(
                    "a share of the run's evaluations in (0, {}]",
                    OptimizerSettings::MAX_REFINE_SHARE
                ),
            ));
        }
        Ok(OptimizerSettings {
            algorithm,
            population,
            budget,
            seed: o.seed.unwrap_or(1),
            seeding,
            refine: o.refine.unwrap_or(true),
            refine_share,
        })
    }

    fn uav_ids(&self, uavs: &[UavEntry]) -> Result<(), ScenarioError> {
        if uavs.is_empty() {
            return Err(self.err(
                "uav",
                "no [[uav]] entries",
                "at least one [[uav]] with id, start and goal",
            ));
        }
        // Ids become folder and file names (`<out>/<id>/front.csv`, `<id>.plan`): one rule for
        // all of them (`outfile::check_name`), checked here so a bad id never reaches a writer.
        for (i, u) in uavs.iter().enumerate() {
            if let Err(why) = outfile::check_name(&u.id) {
                return Err(self.err(
                    format!("uav[{}].id", i + 1),
                    format!("{:?}", u.id.chars().take(80).collect::<String>()),
                    format!("an id of {} ({why})", outfile::NAME_RULE),
                ));
            }
        }
        if let Some((j, i)) =
            outfile::case_collision(&uavs.iter().map(|u| &u.id[..]).collect::<Vec<_>>())
        {
            let expected = if uavs[i].id == uavs[j].id {
                format!("an id not already used (uav[{}] has it)", j + 1)
            } else {
                format!(
                    "an id that differs from uav[{}]'s \"{}\" in more than letter case (ids \
                     become file names, and file systems may ignore case)",
                    j + 1,
                    uavs[j].id
                )
            };
            return Err(self.err(
                format!("uav[{}].id", i + 1),
                format!("\"{}\"", uavs[i].id),
                expected,
            ));
        }
        Ok(())
    }

    /// A length given in the file's units (`unit_field`) or in metres (`unit_field_m`):
    /// returns (metres, cells).
    fn length_pair(
        &self,
        section: &str,
        name: &str,
        in_units: Option<f64>,
        in_m: Option<f64>,
        default_m: f64,
        cell_m: f64,
    ) -> Result<(f64, f64), ScenarioError> {
        match (in_units, in_m) {
            (Some(_), Some(_)) => Err(self.err(
                format!("{section}.{name}"),
                format!("given together with {name}_m"),
                format!("at most one of {name} and {name}_m"),
            )),
            (Some(u), None) => {
                let u = self.non_negative(&format!("{section}.{name}"), u, false)?;
                Ok(if self.raster {
                    (u * cell_m, u)
                } else {
                    (u, u / cell_m)
                })
            }
            (None, m) => {
                let m = self.non_negative(
                    &format!("{section}.{name}_m"),
                    m.unwrap_or(default_m),
                    false,
                )?;
                Ok((m, m / cell_m))
            }
        }
    }

    fn position(
        &self,
        field: &str,
        x: f64,
        y: f64,
        dem: &Dem,
        on_map: bool,
    ) -> Result<(LocalPoint, RasterPos), ScenarioError> {
        // A point that must lie on the map gets the map-extent check later, which says more
        // than the magnitude cap.
        for (axis, v) in [("x", x), ("y", y)] {
            let name = format!("{field}.{axis}");
            if on_map {
                if !v.is_finite() {
                    return Err(self.err(name, fmt_f(v), "a finite number"));
                }
            } else {
                self.finite(&name, v)?;
            }
        }
        Ok(if self.raster {
            let r = RasterPos { col: x, row: y };
            (r.to_local(dem), r)
        } else {
            let p = LocalPoint::new(x, y);
            (p, RasterPos::from_local(p, dem))
        })
    }

    fn threat(&self, i: usize, t: &ThreatSpec, dem: &Dem) -> Result<ScenarioThreat, ScenarioError> {
        let field = format!("threat[{}]", i + 1);
        let (centre, centre_raster) = self.position(&field, t.x, t.y, dem, false)?;
        let cell = dem.cell_width_m();
        let (radius_m, radius_cells) = match (t.radius, t.radius_m) {
            (None, None) => {
                return Err(self.err(
                    format!("{field}.radius"),
                    "missing",
                    "one of radius (file units) or radius_m (metres)",
                ))
            }
            (r, m) => self.length_pair(&field, "radius", r, m, f64::NAN, cell)?,
        };
        // A zero radius is no threat at all, and the mission exporters refuse a zero-radius
        // exclusion zone: refused here, naming the key as written, not after the optimization.
        if radius_m == 0.0 {
            let key = if t.radius.is_some() {
                "radius"
            } else {
                "radius_m"
            };
            return Err(self.err(format!("{field}.{key}"), 0, "a finite number > 0"));
        }
        if let Some(h) = t.height_m {
            self.non_negative(&format!("{field}.height_m"), h, false)?;
        }
        Ok(ScenarioThreat {
            name: t
                .name
                .clone()
                .unwrap_or_else(|| format!("threat {}", i + 1)),
            centre,
            centre_raster,
            radius_m,
            radius_cells,
            height_m: t.height_m,
        })
    }

    fn wind(&self, file: &ScenarioFile) -> Result<WindField, ScenarioError> {
        let Some(w) = &file.wind else {
            return Ok(WindField::calm());
        };
        let rows = w.regions_mps.len();
        let cols = w.regions_mps.first().map_or(0, Vec::len);
        if rows == 0 || cols == 0 {
            return Err(self.err(
                "wind.regions_mps",
                "an empty grid",
                "at least one row of at least one [east_mps, north_mps] pair",
            ));
        }
        let mut vectors = Vec::with_capacity(rows * cols);
        for (r, row) in w.regions_mps.iter().enumerate() {
            if row.len() != cols {
                return Err(self.err(
                    format!("wind.regions_mps[{}]", r + 1),
                    format!("{} regions", row.len()),
                    format!("{cols} regions, like the first row"),
                ));
            }
            for (c, &[e, n]) in row.iter().enumerate() {
                let f = format!("wind.regions_mps[{}][{}]", r + 1, c + 1);
                self.finite(&f, e)?;
                self.finite(&f, n)?;
                vectors.push(WindVector {
                    east_mps: e,
                    north_mps: n,
                });
            }
        }
        Ok(WindField {
            rows,
            cols,
            vectors,
        })
    }

    fn point(
        &self,
        field: &str,
        p: &PointSpec,
        dem: &Dem,
        threats: &[ScenarioThreat],
        diameter_m: f64,
    ) -> Result<ScenarioPoint, ScenarioError> {
        let (local, raster) = self.position(field, p.x, p.y, dem, true)?;
        let agl_m = self.non_negative(&format!("{field}.agl_m"), p.agl_m, false)?;
        // Inside the pixel-centre extent: the box decoding clamps nodes into (§2).
        let (cw, ch) = (dem.cell_width_m(), dem.cell_height_m());
        let (x_lo, x_hi) = (0.5 * cw, (dem.cols() as f64 - 0.5) * cw);
        let (y_lo, y_hi) = (0.5 * ch, (dem.rows() as f64 - 0.5) * ch);
        let tol = 1e-9 * (x_hi + y_hi);
        let inside = local.x_m >= x_lo - tol
            && local.x_m <= x_hi + tol
            && local.y_m >= y_lo - tol
            && local.y_m <= y_hi + tol;
        if !inside {
            let expected = if self.raster {
                format!(
                    "a position on the map: x (column) in [1, {}], y (row) in [1, {}]",
                    dem.cols(),
                    dem.rows()
                )
            } else {
                format!("a position on the map: x in [{x_lo}, {x_hi}] m, y in [{y_lo}, {y_hi}] m")
            };
            return Err(self.err(field, format!("(x, y) = ({}, {})", p.x, p.y), expected));
        }
        for t in threats {
            let d =
                ((local.x_m - t.centre.x_m).powi(2) + (local.y_m - t.centre.y_m).powi(2)).sqrt();
            let collide = t.radius_m + diameter_m;
            if d < collide {
                return Err(self.err(
                    field,
                    format!("(x, y) = ({}, {})", p.x, p.y),
                    format!(
                        "a point outside {} (centre ({}, {}), radius {} m): its distance {:.3} m \
                         is below R + D = {} m",
                        t.name, t.centre.x_m, t.centre.y_m, t.radius_m, d, collide
                    ),
                ));
            }
        }
        Ok(ScenarioPoint {
            local,
            raster,
            agl_m,
        })
    }

    /// Refuses a goal that the threat disks cut off from the start (`crate::reachability`).
    fn reachable(
        &self,
        f: &str,
        start: &ScenarioPoint,
        goal: &ScenarioPoint,
        goal_in_file: (f64, f64),
        map: &ThreatMap,
        threats: &[ScenarioThreat],
    ) -> Result<(), ScenarioError> {
        match map.separating(start.local, goal.local) {
            Reachability::Separated(around) => {
                let names: Vec<&str> = around.iter().map(|&k| threats[k].name.as_str()).collect();
                Err(self.err(
                    format!("{f}.goal"),
                    format!(
                        "(x, y) = ({}, {})",
                        fmt_f(goal_in_file.0),
                        fmt_f(goal_in_file.1)
                    ),
                    format!(
                        "a goal reachable from {f}.start within the map: the threat circles of \
                         {} wall one of them off, so every path would cross a threat",
                        names.join(", ")
                    ),
                ))
            }
            Reachability::NoBarrierFound | Reachability::NotChecked => Ok(()),
        }
    }

    fn uav(
        &self,
        i: usize,
        u: &UavEntry,
        dem: &Dem,
        threats: &[ScenarioThreat],
        threat_map: &ThreatMap,
        vehicle: &UavParams,
    ) -> Result<UavSpec, ScenarioError> {
        let f = format!("uav[{}]", i + 1);
        let n_nodes = u.nodes.unwrap_or(12);
        if n_nodes == 0 {
            return Err(self.err(format!("{f}.nodes"), 0, "at least 1 free node"));
        }
        let airspeed_mps = match u.airspeed_mps {
            Some(a) => self.non_negative(&format!("{f}.airspeed_mps"), a, true)?,
            None => vehicle.airspeed_mps,
        };
        let start = self.point(
            &format!("{f}.start"),
            &u.start,
            dem,
            threats,
            vehicle.diameter_m,
        )?;
        let goal = self.point(
            &format!("{f}.goal"),
            &u.goal,
            dem,
            threats,
            vehicle.diameter_m,
        )?;
        if start.local == goal.local && start.agl_m == goal.agl_m {
            return Err(self.err(
                format!("{f}.goal"),
                format!(
                    "({}, {}, {}) (same as the start)",
                    u.goal.x, u.goal.y, u.goal.agl_m
                ),
                "a goal different from the start",
            ));
        }
        self.reachable(&f, &start, &goal, (u.goal.x, u.goal.y), threat_map, threats)?;
        Ok(UavSpec {
            id: u.id.clone(),
            start,
            goal,
            n_nodes,
            airspeed_mps,
        })
    }

    fn terrain(
        &self,
        file: &ScenarioFile,
        base_dir: &Path,
        options: &LoadOptions,
    ) -> Result<
        (
            Dem,
            TerrainSource,
            (terrain::NodataRule, terrain::VoidReport),
        ),
        ScenarioError,
    > {
        let t = &file.terrain;
        let dem_err = |source| ScenarioError::Dem {
            file: self.label.to_string(),
            error: source,
        };
        let (mut dem, source) = match (&t.dem, &t.synthetic, &options.dem_override) {
            (Some(_), Some(_), _) => {
                return Err(self.err(
                    "terrain",
                    "both dem and [terrain.synthetic]",
                    "exactly one of dem = \"FILE\" and [terrain.synthetic]",
                ))
            }
            (None, None, None) => {
                return Err(self.err(
                    "terrain",
                    "neither dem nor [terrain.synthetic]",
                    "exactly one of dem = \"FILE\" and [terrain.synthetic]",
                ))
            }
            (_, _, Some(over)) => (
                self.open_dem(over, over, DemFrom::Flag, options.band)?,
                TerrainSource::File(over.clone()),
            ),
            (Some(named), None, None) => {
                let path = match &options.env_dem {
                    Some(env) => env.clone(),
                    None => {
                        let p = Path::new(named);
                        if p.is_absolute() {
                            p.to_path_buf()
                        } else {
                            base_dir.join(p)
                        }
                    }
                };
                let from = if options.env_dem.is_some() {
                    DemFrom::Env
                } else {
                    DemFrom::Scenario
                };
                (
                    self.open_dem(Path::new(named), &path, from, options.band)?,
                    TerrainSource::File(path),
                )
            }
            (None, Some(s), None) => (self.synthetic(s)?, TerrainSource::Synthetic(s.clone())),
        };
        // NoData rule: `--nodata`, else the scenario's, else fill. Errors name the DEM file
        // and where its path came from.
        let (rule, rule_from) = match (options.nodata, t.nodata) {
            (Some(r), _) => (r, "--nodata"),
            (None, Some(r)) => (r, "[terrain] nodata"),
            (None, None) => (terrain::NodataRule::default(), "the default NoData rule"),
        };
        let (dem_applied, voids) = dem.apply_nodata_rule(rule).map_err(|error| {
            let dem_from = match (&options.dem_override, &options.env_dem, &source) {
                (Some(p), _, _) => format!("DEM {} (from --dem)", p.display()),
                (None, Some(p), TerrainSource::File(_)) => {
                    format!("DEM {} (from {DEM_ENV_VAR})", p.display())
                }
                (None, _, TerrainSource::File(p)) => {
                    format!("DEM {} (from [terrain] dem)", p.display())
                }
                (None, _, TerrainSource::Synthetic(_)) => "synthetic DEM".to_string(),
            };
            ScenarioError::Dem {
                file: format!("{}: {dem_from}, NoData rule from {rule_from}", self.label),
                error,
            }
        })?;
        dem = dem_applied;
        if let Some(c) = t.cell_size_m {
            self.non_negative("terrain.cell_size_m", c, true)?;
            dem = dem.with_cell_size_m(c).map_err(dem_err)?;
        }
        if t.geographic == Some(false) && dem.georef().is_some() {
            // Rebuild without the georeference: exports then carry no lat/lon (spec §8).
            dem = Dem::new(
                dem.rows(),
                dem.cols(),
                dem.cell_width_m(),
                dem.cell_height_m(),
                dem.heights().to_vec(),
                dem.nodata(),
            )
            .map_err(dem_err)?;
        }
        Ok((dem, source, (rule, voids)))
    }

    fn open_dem(
        &self,
        named: &Path,
        path: &Path,
        from: DemFrom,
        band: Option<usize>,
    ) -> Result<Dem, ScenarioError> {
        let from_text = match from {
            DemFrom::Flag => "--dem".to_string(),
            DemFrom::Env => DEM_ENV_VAR.to_string(),
            DemFrom::Scenario => "the scenario's [terrain] dem".to_string(),
        };
        // A missing file gets the hint how to supply it; any other kind of path is named
        // exactly (folder, FIFO, device, unreadable) without opening it, so a FIFO cannot block.
        if !path.exists() {
            let file_name = named.file_name().map_or_else(
                || named.display().to_string(),
                |n| n.to_string_lossy().into_owned(),
            );
            return Err(ScenarioError::DemMissing {
                file: self.label.to_string(),
                dem: named.display().to_string(),
                file_name,
                tried: format!("{} (from {from_text})", path.display()),
            });
        }
        if let Some(problem) = outfile::regular_file_problem(path) {
            return Err(ScenarioError::BadPath {
                prefix: format!("{}: terrain file ", self.label),
                path: path.to_path_buf(),
                from: from_text,
                problem,
                expected: "a GeoTIFF, Esri ASCII grid or SRTM .hgt DEM file",
            });
        }
        Dem::open_band(path, &self.limits.raster, band.unwrap_or(1)).map_err(|source| {
            ScenarioError::Dem {
                file: self.label.to_string(),
                error: source,
            }
        })
    }

    fn synthetic(&self, s: &SyntheticParams) -> Result<Dem, ScenarioError> {
        if s.rows == 0 || s.cols == 0 {
            return Err(self.err(
                "terrain.synthetic.rows",
                format!("{} rows x {} cols", s.rows, s.cols),
                "at least one row and one column",
            ));
        }
        self.non_negative("terrain.synthetic.cell_m", s.cell_m, true)?;
        if let Some(o) = s.origin {
            if !(o.lat_deg.is_finite() && (-90.0..=90.0).contains(&o.lat_deg)) {
                return Err(self.err(
                    "terrain.synthetic.origin.lat_deg",
                    fmt_f(o.lat_deg),
                    "degrees in [-90, 90]",
                ));
            }
            if !(o.lon_deg.is_finite() && (-180.0..=180.0).contains(&o.lon_deg)) {
                return Err(self.err(
                    "terrain.synthetic.origin.lon_deg",
                    fmt_f(o.lon_deg),
                    "degrees in [-180, 180]",
                ));
            }
        }
        terrain::synthetic::generate_with_limit(s, self.limits.max_synthetic_work).map_err(
            |source| ScenarioError::Dem {
                file: self.label.to_string(),
                error: source,
            },
        )
    }
}
