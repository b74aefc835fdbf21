//! Algorithms by name, for the command line, the lab and scenario files.
//!
//! | name | algorithm |
//! |---|---|
//! | `pvde-mojs` | PVDE-MOJS, the paper-faithful reconstruction (§3.3; `de_mode` ReplaceActive, leader WeightedSum) |
//! | `pvde-mojs-grid` | PVDE-MOJS with MOJS's grid-roulette leader (§3.5 item 10 ablation) |
//! | `pvde-mojs-off` | PVDE-MOJS with DE off (pure active motion; ablation of what DE buys) |
//! | `pvde-mojs-clamp` | PVDE-MOJS with clamping instead of the periodic wrap (ablation) |
//! | `pvde-mojs-plus` | firepath's improved PVDE-MOJS: clamping, and `H = 0` for trials the archive dominates (beyond the paper) |
//! | `mojs` | MOJS as Chou & Truong define it (§2) |
//! | `mojs-tuned` | the 2025 paper's grid-tuned MOJS baseline (§2.1) |
//! | `mopso` | MOPSO with the paper's tuned W = 0.6, c1 = c2 = 1.2 (§4) |
//! | `mopso-coello` | MOPSO with Coello 2004's W = 0.4, c1 = c2 = 1 |
//! | `nsga2` | NSGA-II (Deb et al. 2002) |
//! | `nsga3` | NSGA-III (Deb & Jain 2014; constrained version Jain & Deb 2014) |
//! | `js` | single-objective Jellyfish Search (§1); the problem must have one objective |
//! | `random-search` | uniform sampling (a floor) |

use crate::algorithm::Algorithm;
use crate::algorithms::jellyfish::{JellyfishParams, JellyfishSearch};
use crate::algorithms::mojs::{Mojs, MojsParams};
use crate::algorithms::mopso::{Mopso, MopsoParams};
use crate::algorithms::nsga2::{Nsga2, Nsga2Params};
use crate::algorithms::nsga3::{Nsga3, Nsga3Params};
use crate::algorithms::pvde_mojs::{
    BoundaryMode, DeMode, Leader, PvdeMojs, PvdeMojsParams, SelectionCrowding,
};
use crate::algorithms::random_search::RandomSearch;
use crate::error::MooError;

/// Every name [`by_name`] knows.
pub const NAMES: [&str; 13] = [
    "pvde-mojs",
    "pvde-mojs-grid",
    "pvde-mojs-off",
    "pvde-mojs-clamp",
    "pvde-mojs-plus",
    "mojs",
    "mojs-tuned",
    "mopso",
    "mopso-coello",
    "nsga2",
    "nsga3",
    "js",
    "random-search",
];

/// What a caller decides for every algorithm alike.
#[derive(Debug, Clone, PartialEq)]
pub struct AlgorithmOptions {
    /// Population (swarm) size N.
    pub population: usize,
    /// Archive (repository) capacity.
    pub archive_capacity: usize,
    /// Weights of PVDE-MOJS's weighted-sum leader (`None`: 1/M each).
    pub leader_weights: Option<Vec<f64>>,
    /// MOPSO velocity clamp as a fraction of each range (`None`: off).
    pub velocity_clamp: Option<f64>,
}

impl Default for AlgorithmOptions {
    /// The paper's settings: N = 100, archive 100.
    fn default() -> Self {
        Self {
            population: 100,
            archive_capacity: 100,
            leader_weights: None,
            velocity_clamp: None,
        }
    }
}

/// Builds an algorithm by name (case-insensitive).
///
/// ```
/// use moo::algorithms::registry::{by_name, AlgorithmOptions};
/// let a = by_name("PVDE-MOJS", &AlgorithmOptions::default()).unwrap();
/// assert_eq!(a.name(), "pvde-mojs");
/// assert!(by_name("simplex", &AlgorithmOptions::default()).is_err());
/// ```
pub fn by_name(name: &str, options: &AlgorithmOptions) -> Result<Box<dyn Algorithm>, MooError> {
    let n = options.population;
    let pvde = |de_mode: DeMode,
                leader: Leader,
                boundary: BoundaryMode,
                selection_crowding: SelectionCrowding|
     -> Result<Box<dyn Algorithm>, MooError> {
        Ok(Box::new(PvdeMojs::new(PvdeMojsParams {
            population_size: n,
            archive_size: options.archive_capacity,
            de_mode,
            leader,
            boundary,
            selection_crowding,
            weights: options.leader_weights.clone(),
            ..PvdeMojsParams::default()
        })?))
    };
    let (periodic, clamp) = (BoundaryMode::Periodic, BoundaryMode::Clamp);
    let (archive_h, dominated_zero) =
        (SelectionCrowding::Archive, SelectionCrowding::DominatedZero);
    match name.trim().to_ascii_lowercase().as_str() {
        "pvde-mojs" => pvde(
            DeMode::ReplaceActive,
            Leader::WeightedSum,
            periodic,
            archive_h,
        ),
        "pvde-mojs-grid" => pvde(DeMode::ReplaceActive, Leader::Grid, periodic, archive_h),
        "pvde-mojs-off" => pvde(DeMode::Off, Leader::WeightedSum, periodic, archive_h),
        "pvde-mojs-clamp" => pvde(DeMode::ReplaceActive, Leader::WeightedSum, clamp, archive_h),
        "pvde-mojs-plus" => pvde(
            DeMode::ReplaceActive,
            Leader::WeightedSum,
            clamp,
            dominated_zero,
        ),
        "mojs" | "mojs-tuned" => {
            let base = if name.trim().eq_ignore_ascii_case("mojs") {
                MojsParams::untuned()
            } else {
                MojsParams::tuned()
            };
            Ok(Box::new(Mojs::new(MojsParams {
                population_size: n,
                archive_size: Some(options.archive_capacity),
                ..base
            })?))
        }
        "mopso" | "mopso-coello" => {
            let base = if name.trim().eq_ignore_ascii_case("mopso") {
                MopsoParams::default()
            } else {
                MopsoParams::coello2004()
            };
            Ok(Box::new(Mopso::new(MopsoParams {
                swarm_size: n,
                repository_size: options.archive_capacity,
                velocity_clamp: options.velocity_clamp,
                ..base
            })))
        }
        "nsga2" => Ok(Box::new(Nsga2::new(Nsga2Params {
            population_size: n,
            ..Nsga2Params::default()
        }))),
        "nsga3" => Ok(Box::new(Nsga3::new(Nsga3Params {
            population_size: n,
            ..Nsga3Params::default()
        }))),
        "js" => Ok(Box::new(JellyfishSearch::new(JellyfishParams {
            population_size: n,
            ..JellyfishParams::default()
        })?)),
        "random-search" => Ok(Box::new(RandomSearch::new(n))),
        _ => Err(MooError::InvalidParameter {
            algorithm: "registry".into(),
            name: "algorithm".into(),
            value: name.to_string(),
            expected: format!("one of {}", NAMES.join(", ")),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_builds_and_reports_itself() {
        for name in NAMES {
            let a = by_name(name, &AlgorithmOptions::default()).unwrap();
            assert_eq!(a.population_size(), 100, "{name}");
        }
        let Err(e) = by_name("simplex", &AlgorithmOptions::default()) else {
            panic!("simplex is not a known algorithm")
        };
        assert!(e.to_string().contains("pvde-mojs"));
        let small = AlgorithmOptions {
            population: 3,
            ..AlgorithmOptions::default()
        };
        assert!(by_name("pvde-mojs", &small).is_err(), "DE needs N >= 4");
    }
}
