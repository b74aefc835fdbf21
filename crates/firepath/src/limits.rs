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

fn to_usize(v: u64) -> usize {
    usize::try_from(v).unwrap_or(usize::MAX)
}

const ENTRIES: &[Entry] = &[
    Entry {
        name: "raster_cells",
        what: "cells of a DEM file (rows x columns)",
        get: |l| l.raster.max_cells,
        set: |l, v| l.raster.max_cells = v,
    },
    Entry {
        name: "raster_side",
        what: "rows or columns of a DEM file",
        get: |l| l.raster.max_side,
        set: |l, v| l.raster.max_side = v,
    },
    Entry {
        name: "scenario_bytes",
        what: "size of a scenario file, bytes",
        get: |l| l.scenario.max_file_bytes,
        set: |l, v| l.scenario.max_file_bytes = v,
    },
    Entry {
        name: "uavs",
        what: "[[uav]] entries of a scenario",
        get: |l| l.scenario.max_uavs as u64,
        set: |l, v| l.scenario.max_uavs = to_usize(v),
    },
    Entry {
        name: "nodes_per_uav",
        what: "free path nodes of one UAV",
        get: |l| l.scenario.max_nodes_per_uav as u64,
        set: |l, v| l.scenario.max_nodes_per_uav = to_usize(v),
    },
    Entry {
        name: "threats",
        what: "[[threat]] entries of a scenario",
        get: |l| l.scenario.max_threats as u64,
        set: |l, v| l.scenario.max_threats = to_usize(v),
    },
    Entry {
        name: "wind_regions",
        what: "wind regions of a scenario (rows x columns)",
        get: |l| l.scenario.max_wind_regions as u64,
        set: |l, v| l.scenario.max_wind_regions = to_usize(v),
    },
    Entry {
        name: "synthetic_cells",
        what: "cells of a synthetic terrain (rows x cols)",
        get: |l| l.scenario.max_synthetic_cells as u64,
        set: |l, v| l.scenario.max_synthetic_cells = to_usize(v),
    },
    Entry {
        name: "synthetic_work",
        what: "synthetic terrain work, rows x cols x (hills + octaves + ridge + valley)",
        get: |l| l.scenario.max_synthetic_work as u64,
        set: |l, v| l.scenario.max_synthetic_work = to_usize(v),
    },
    Entry {
        name: "population",
        what: "optimizer population (scenario or --population)",
        get: |l| l.scenario.max_population as u64,
        set: |l, v| l.scenario.max_population = to_usize(v),
    },
    Entry {
        name: "csv_bytes",
        what: "size of a CSV input of evaluate or metrics, bytes",
        get: |l| l.csv.max_bytes,
        set: |l, v| l.csv.max_bytes = v,
    },
    Entry {
        name: "variables",
        what: "decision variables of a benchmark problem (--n-var)",
        get: |l| l.problems.max_n_var as u64,
        set: |l, v| l.problems.max_n_var = to_usize(v),
    },
    Entry {
        name: "objectives",
        what: "objectives of a benchmark problem (DTLZ2:M)",
        get: |l| l.problems.max_n_obj as u64,
        set: |l, v| l.problems.max_n_obj = to_usize(v),
    },
    Entry {
        name: "runs",
        what: "runs per algorithm and problem (bench --runs, plan --runs)",
        get: |l| l.max_runs as u64,
        set: |l, v| l.max_runs = to_usize(v),
    },
    Entry {
        name: "threads",
        what: "threads of plan --threads and bench --jobs",
        get: |l| l.max_threads as u64,
        set: |l, v| l.max_threads = to_usize(v),
    },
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
