//! Resource limits of the command line (issue #6): every size that a file or a flag can ask for
//! has a documented ceiling, checked before any large allocation, so a hostile or mistyped input
//! is refused with a message instead of hanging or exhausting memory. `--limit NAME=N` (before
//! or after the subcommand, repeatable) raises or lowers one; `firepath limits` lists them.
//!
//! The libraries own their limits (`terrain::ReadLimits`, `uav::scenario::ScenarioLimits`,
//! `pareto::csv_matrix::CsvLimits`, `benchmarks::ProblemLimits`, `lab::CampaignLimits`) and
//! their messages name the limit as spelt here; this module only maps names to fields.

use anyhow::{bail, Context as _};
use benchmarks::ProblemLimits;
use lab::CampaignLimits;
use pareto::csv_matrix::CsvLimits;
use terrain::ReadLimits;
use uav::scenario::ScenarioLimits;

/// Every limit the program enforces.
#[derive(Debug, Clone, PartialEq)]
pub struct Limits {
    /// DEM files (`dem info`, scenarios' `dem`, `--dem`).
    pub raster: ReadLimits,
    /// Scenario files (its `raster` is kept equal to [`Limits::raster`]).
    pub scenario: ScenarioLimits,
    /// CSV inputs of `evaluate` and `metrics`.
    pub csv: CsvLimits,
    /// Benchmark problems named on the command line or in a campaign.
    pub problems: ProblemLimits,
    /// `bench` campaigns and `plan --compare` runs.
    pub max_runs: usize,
    /// `--threads` and `--jobs`.
    pub max_threads: usize,
    /// Work estimate of `metrics --hv-reference` ([`pareto::indicators::hypervolume_work`]).
    pub hv_work: u64,
}

impl Default for Limits {
    fn default() -> Self {
        let raster = ReadLimits::default();
        Self {
            raster,
            scenario: ScenarioLimits {
                raster,
                ..ScenarioLimits::default()
            },
            csv: CsvLimits::default(),
            problems: ProblemLimits::default(),
            max_runs: CampaignLimits::default().max_runs,
            max_threads: 1024,
            // M = 4: 316 k points; M = 5: 4.6 k; M = 6: 562 (measured on sphere fronts,
            // `pareto/examples/large_front_timing.rs hv`: well under a minute at the limit)
            hv_work: 100_000_000_000,
        }
    }
}

/// One named limit: how to read and set it.
struct Entry {
    name: &'static str,
    what: &'static str,
    get: fn(&Limits) -> u64,
    set: fn(&mut Limits, u64),
}

/// An [`Entry`] for the field `$($field).+` of [`Limits`], stored as `$ty` (`u64` or `usize`;
/// a `usize` limit above `usize::MAX` saturates).
macro_rules! limit {
    ($name:literal, $ty:ident, $($field:ident).+, $what:literal) => {
        Entry {
            name: $name,
            what: $what,
            get: |l| l.$($field).+ as u64,
            set: |l, v| l.$($field).+ = $ty::try_from(v).unwrap_or($ty::MAX),
        }
    };
}

const ENTRIES: &[Entry] = &[
    limit!(
        "raster_cells",
        u64,
        raster.max_cells,
        "cells of a DEM file (rows x columns)"
    ),
    limit!(
        "raster_side",
        u64,
        raster.max_side,
        "rows or columns of a DEM file"
    ),
    limit!(
        "scenario_bytes",
        u64,
        scenario.max_file_bytes,
        "size of a scenario file, bytes"
    ),
    limit!(
        "uavs",
        usize,
        scenario.max_uavs,
        "[[uav]] entries of a scenario"
    ),
    limit!(
        "nodes_per_uav",
        usize,
        scenario.max_nodes_per_uav,
        "free path nodes of one UAV"
    ),
    limit!(
        "threats",
        usize,
        scenario.max_threats,
        "[[threat]] entries of a scenario"
    ),
    limit!(
        "wind_regions",
        usize,
        scenario.max_wind_regions,
        "wind regions of a scenario (rows x columns)"
    ),
    limit!(
        "synthetic_cells",
        usize,
        scenario.max_synthetic_cells,
        "cells of a synthetic terrain (rows x cols)"
    ),
    limit!(
        "synthetic_work",
        usize,
        scenario.max_synthetic_work,
        "synthetic terrain work, rows x cols x (hills + octaves + ridge + valley)"
    ),
    limit!(
        "population",
        usize,
        scenario.max_population,
        "optimizer population (scenario or --population)"
    ),
    limit!(
        "csv_bytes",
        u64,
        csv.max_bytes,
        "size of a CSV input of evaluate or metrics, bytes"
    ),
    limit!(
        "variables",
        usize,
        problems.max_n_var,
        "decision variables of a benchmark problem (--n-var)"
    ),
    limit!(
        "objectives",
        usize,
        problems.max_n_obj,
        "objectives of a benchmark problem (DTLZ2:M)"
    ),
    limit!(
        "hv_work",
        u64,
        hv_work,
        "hypervolume work of metrics --hv-reference: n log n (M <= 3), n^2 (M = 4), n^3 (M = 5), n^(M-2) (M >= 6) for n points"
    ),
    limit!(
        "runs",
        usize,
        max_runs,
        "runs per algorithm and problem (bench --runs, plan --runs)"
    ),
    limit!(
        "threads",
        usize,
        max_threads,
        "threads of plan --threads and bench --jobs"
    ),
];

/// Parses a limit value: a positive integer, with optional `_` separators or in exponent form
/// (`1e9`, `4.5e6`) when that is a whole number.
fn parse_value(text: &str) -> Option<u64> {
    let cleaned: String = text.trim().chars().filter(|&c| c != '_').collect();
    if let Ok(v) = cleaned.parse::<u64>() {
        return Some(v);
    }
    let f: f64 = cleaned.parse().ok()?;
    // 2^64 is exactly representable; anything at or above it does not fit.
    (f.is_finite() && f >= 0.0 && f.fract() == 0.0 && f < 18_446_744_073_709_551_616.0)
        .then_some(f as u64)
}

impl Limits {
    /// The defaults with every `NAME=N` of `specs` applied in order.
    pub fn from_specs(specs: &[String]) -> anyhow::Result<Self> {
        let mut limits = Self::default();
        for spec in specs {
            let (name, value) = spec.split_once('=').with_context(|| {
                format!("--limit {spec}: expected NAME=N (see `firepath limits`)")
            })?;
            let name = name.trim();
            let Some(entry) = ENTRIES.iter().find(|e| e.name.eq_ignore_ascii_case(name)) else {
                bail!(
                    "--limit {spec}: unknown limit `{name}`; known limits: {}",
                    ENTRIES
                        .iter()
                        .map(|e| e.name)
                        .collect::<Vec<_>>()
                        .join(", ")
                );
            };
            let v = match parse_value(value) {
                Some(v) if v > 0 => v,
                _ => bail!(
                    "--limit {spec}: `{}` is not a valid limit; expected a positive whole \
                     number such as 5000, 5_000 or 5e3",
                    value.trim()
                ),
            };
            (entry.set)(&mut limits, v);
        }
        limits.scenario.raster = limits.raster;
        Ok(limits)
    }

    /// The limits of a campaign.
    pub fn campaign(&self) -> CampaignLimits {
        CampaignLimits {
            max_runs: self.max_runs,
            problems: self.problems,
        }
    }

    /// Refuses `value` of the command-line option `flag` above the limit `name`.
    pub fn check(&self, flag: &str, value: usize, name: &str) -> anyhow::Result<()> {
        let entry = ENTRIES
            .iter()
            .find(|e| e.name == name)
            .expect("check is called with a limit name from ENTRIES");
        let limit = (entry.get)(self);
        if value as u64 > limit {
            bail!("{flag} {value}: exceeds the limit `{name}` = {limit}; raise it with `--limit {name}=N`");
        }
        Ok(())
    }

    /// The limits as a Markdown table (`firepath limits`, README).
    pub fn table(&self) -> String {
        let mut out = String::from("| limit | value | what it bounds |\n|---|---|---|\n");
        for e in ENTRIES {
            out.push_str(&format!(
                "| `{}` | {} | {} |\n",
                e.name,
                (e.get)(self),
                e.what
            ));
        }
        out
    }
}

/// List the resource limits and their values (after any `--limit NAME=N`).
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `firepath limits`.
pub fn run(_args: Args, limits: &Limits) -> anyhow::Result<()> {
    print!("{}", limits.table());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn specs(items: &[&str]) -> Vec<String> {
        items.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn values_parse_in_every_documented_form() {
        assert_eq!(parse_value("5000"), Some(5000));
        assert_eq!(parse_value(" 5_000 "), Some(5000));
        assert_eq!(parse_value("5e3"), Some(5000));
        assert_eq!(parse_value("4.5e6"), Some(4_500_000));
        assert_eq!(parse_value("1.5"), None);
        assert_eq!(parse_value("-3"), None);
        assert_eq!(parse_value("1e30"), None);
        assert_eq!(parse_value("NaN"), None);
        assert_eq!(parse_value("lots"), None);
    }

    #[test]
    fn every_limit_is_settable_by_name_and_reaches_its_library() {
        for (k, e) in ENTRIES.iter().enumerate() {
            let value = 7_000 + k as u64;
            let l = Limits::from_specs(&specs(&[&format!("{}={value}", e.name)])).unwrap();
            assert_eq!((e.get)(&l), value, "{}", e.name);
            // Nothing else moved.
            for other in ENTRIES.iter().filter(|o| o.name != e.name) {
                assert_eq!(
                    (other.get)(&l),
                    (other.get)(&Limits::default()),
                    "{}",
                    other.name
                );
            }
        }
        let l =
            Limits::from_specs(&specs(&["raster_cells=10", "RUNS=3", "objectives=500"])).unwrap();
        assert_eq!(l.scenario.raster.max_cells, 10);
        assert_eq!(l.campaign().max_runs, 3);
        assert_eq!(l.campaign().problems.max_n_obj, 500);
    }

    #[test]
    fn bad_specs_name_what_was_expected() {
        let e = Limits::from_specs(&specs(&["uavs"]))
            .unwrap_err()
            .to_string();
        assert!(e.contains("--limit uavs: expected NAME=N"), "{e}");
        let e = Limits::from_specs(&specs(&["drones=5"]))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("unknown limit `drones`") && e.contains("uavs, nodes_per_uav"),
            "{e}"
        );
        let e = Limits::from_specs(&specs(&["uavs=0"]))
            .unwrap_err()
            .to_string();
        assert!(e.contains("`0` is not a valid limit"), "{e}");
        let e = Limits::from_specs(&specs(&["uavs=many"]))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("`many` is not a valid limit; expected a positive whole"),
            "{e}"
        );
    }

    #[test]
    fn check_names_the_flag_the_value_and_the_way_to_raise_it() {
        let l = Limits::default();
        assert!(l.check("--runs", 10_000, "runs").is_ok());
        let e = l.check("--runs", 10_001, "runs").unwrap_err().to_string();
        assert_eq!(
            e,
            "--runs 10001: exceeds the limit `runs` = 10000; raise it with `--limit runs=N`"
        );
    }
}
