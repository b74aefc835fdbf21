//! Every output file of a plan, in memory first (ripgrep keeps its output formats in a
//! library, `crates/printer/src/lib.rs`; spec `uav-model.md` §8):
//!
//! ```text
//! run.json                 manifest: version, settings (to rerun), resolved scenario,
//!                          algorithm parameters, seeds, threads, evaluations, timings
//! <uav>/front.csv          every Pareto-set member: objectives, scalar cost, violation
//! <uav>/paths.csv          every member's flown path (start, free nodes, goal)
//! <uav>/chosen.json        the chosen member in detail (spso object in the parity model)
//! <uav>/<uav>.plan         QGroundControl plan (geographic scenarios only)
//! <uav>/<uav>.waypoints    QGC WPL 110 (geographic scenarios only)
//! <uav>/<uav>.kmz          DJI WPML waylines for Pilot 2 / FlightHub 2 (geographic, 1–15 m/s)
//! <uav>/front.svg          Pareto-front projections (paper Fig. 14)
//! mission.kml, mission.geojson   the fleet (geographic scenarios only)
//! convergence.csv          per UAV and iteration, the normalised HV (or best cost)
//! figures/{3d,top,side,convergence}.svg   paper Figs. 11–13 and convergence
//! report.html              the interactive report
//! ```
//!
//! Flight-plan files (`.plan`, `.waypoints`, `.kmz`) are withheld for a UAV whose chosen path is
//! infeasible unless the settings allow it (`allow_infeasible`); KML/GeoJSON show every path.
//! [`write_artefacts`] writes each file atomically (`outfile`).

pub mod chosen;
mod figures;
pub mod manifest;
pub mod mission;
pub mod tables;

use std::path::{Path, PathBuf};

use crate::{PlanError, PlanOutcome};

/// One output file: its path relative to the output folder and its bytes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Artefact {
    /// Relative path (`uav1/front.csv`).
    pub path: PathBuf,
    /// Contents.
    pub bytes: Vec<u8>,
}

impl Artefact {
    /// A file at `path` with `bytes`.
    pub fn new(path: impl Into<PathBuf>, bytes: impl Into<Vec<u8>>) -> Self {
        Self {
            path: path.into(),
            bytes: bytes.into(),
        }
    }
}

/// Which static figures to produce.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Figures {
    /// SVG figures (and report.html).
    Svg,
    /// PNG figures (and report.html).
    Png,
    /// No figures and no report.
    None,
}

fn json_bytes<T: serde::Serialize>(name: &str, value: &T) -> Result<Vec<u8>, PlanError> {
    let err = |source| PlanError::Json {
        name: name.to_string(),
        source,
    };
    // Through `Value`: its maps keep keys sorted, the layout of every manifest.
    let v = serde_json::to_value(value).map_err(err)?;
    serde_json::to_vec_pretty(&v).map_err(err)
}

impl PlanOutcome {
    /// Every UAV's flight plan in WGS84, in priority order; `None` when the scenario is not
    /// geographic.
    pub fn flight_plans(&self) -> Result<Option<Vec<::mission::FlightPlan>>, PlanError> {
        if !self.is_geographic() {
            return Ok(None);
        }
        self.uavs
            .iter()
            .zip(&self.scenario.uavs)
            .map(|(u, spec)| {
                mission::flight_plan(
                    &self.scenario,
                    &u.id,
                    u.chosen_evaluation(),
                    spec.airspeed_mps,
                )
                .ok_or_else(|| PlanError::NoWgs84 { uav: u.id.clone() })
            })
            .collect::<Result<Vec<_>, _>>()
            .map(Some)
    }

    /// Every output file of the plan, in memory (module docs), run.json last.
    pub fn artefacts(&self, figures: Figures) -> Result<Vec<Artefact>, PlanError> {
        let scenario = &self.scenario;
        let geographic = self.is_geographic();
        let plans = self.flight_plans()?;
        let mut files: Vec<Artefact> = Vec::new();
        for (k, u) in self.uavs.iter().enumerate() {
            let dir = PathBuf::from(&u.id);
            let names = u.problem.objective_names();
            files.push(Artefact::new(
                dir.join("front.csv"),
                tables::front_csv(names, &u.members, u.chosen),
            ));
            files.push(Artefact::new(
                dir.join("paths.csv"),
                tables::paths_csv(scenario, &u.members, geographic),
            ));
            files.push(Artefact::new(
                dir.join("chosen.json"),
                json_bytes("chosen.json", &self.chosen_manifest(u))?,
            ));
            if let Some(plans) = &plans {
                let fp = &plans[k];
                let name = |ext: &str| dir.join(format!("{}.{ext}", u.id));
                // KML/GeoJSON show every path (for review); only flyable ones become flight
                // plans.
                if u.is_feasible() || self.settings.allow_infeasible {
                    files.push(Artefact::new(
                        name("plan"),
                        ::mission::qgc_plan::to_qgc_plan(fp)?,
                    ));
                    files.push(Artefact::new(
                        name("waypoints"),
                        ::mission::wpl::to_wpl(fp)?,
                    ));
                    // DJI Pilot 2 / FlightHub 2 waylines, when the speed is one WPML allows.
                    if mission::dji_kmz_possible(fp) {
                        let (_, drone) = mission::mission_options(scenario)?;
                        files.push(Artefact::new(
                            name("kmz"),
                            ::mission::dji_kmz::to_dji_kmz(fp, drone)?,
                        ));
                    }
                }
            }
        }
        if let Some(plans) = &plans {
            files.push(Artefact::new(
                "mission.kml",
                ::mission::kml::to_kml(&scenario.name, plans)?,
            ));
            files.push(Artefact::new(
                "mission.geojson",
                ::mission::geojson::to_geojson(plans)?,
            ));
        }
        files.push(Artefact::new(
            "convergence.csv",
            tables::convergence_csv(self.uavs.iter().map(|u| (u.id.as_str(), &u.convergence))),
        ));
        let format = match figures {
            Figures::Svg => Some(viz::Format::Svg),
            Figures::Png => Some(viz::Format::Png),
            Figures::None => None,
        };
        if let Some(format) = format {
            files.extend(self.figure_artefacts(format)?);
        }
        let mut names: Vec<String> = files.iter().map(|f| f.path.display().to_string()).collect();
        names.push("run.json".to_string());
        let manifest = json_bytes("run.json", &self.manifest(names)?)?;
        files.push(Artefact::new("run.json", manifest));
        Ok(files)
    }
}

/// Writes every file under `dir` (creating sub-folders), each atomically (`outfile`: temp
/// file, sync, rename), so a crash never leaves a half-written file.
pub fn write_artefacts(dir: &Path, files: &[Artefact]) -> Result<(), PlanError> {
    for f in files {
        let path = dir.join(&f.path);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(|source| PlanError::Io {
                path: parent.to_path_buf(),
                what: "cannot create the folder",
                source,
            })?;
        }
        outfile::write_atomic(&path, &f.bytes).map_err(|source| PlanError::Io {
            path: path.clone(),
            what: "cannot write",
            source,
        })?;
    }
    Ok(())
}

/// The current UTC time as `YYYYMMDDTHHMMSSZ`.
pub fn utc_timestamp() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    format_utc(secs)
}

/// `secs` since the Unix epoch as `YYYYMMDDTHHMMSSZ` (proleptic Gregorian calendar; Howard
/// Hinnant's `civil_from_days`).
pub fn format_utc(secs: u64) -> String {
    let days = (secs / 86_400) as i64;
    let rem = secs % 86_400;
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}{m:02}{d:02}T{:02}{:02}{:02}Z",
        rem / 3600,
        rem / 60 % 60,
        rem % 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn utc_format_matches_known_dates() {
        assert_eq!(format_utc(0), "19700101T000000Z");
        // 2026-12-13 23:15:00 UTC
        assert_eq!(format_utc(1_797_203_700), "20261213T231500Z");
        // 2000-02-29 12:34:56 UTC (leap day)
        assert_eq!(format_utc(951_827_696), "20000229T123456Z");
    }
}
