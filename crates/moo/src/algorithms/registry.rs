//! The algorithm catalogue: one descriptor per algorithm (name, one-line
//! summary, single- or multi-objective, parameters with their defaults, build
//! function), from which every list is derived — `firepath bench`,
//! `firepath plan --algorithm` and its `--help`, scenario validation and the
//! fleet's factory (issue 12 item 2). Adding an algorithm is one file plus one
//! row of [`CATALOGUE`].
//!
//! Unknown names get [`MooError::UnknownAlgorithm`] with a "did you mean"
//! suggestion: the catalogue name at the smallest case-insensitive
//! Levenshtein distance, offered when that distance is at most a third of the
//! longer name (at least 2), or when one name contains the other.

use std::path::PathBuf;

use crate::algorithm::Algorithm;
use crate::algorithms::jellyfish::{JellyfishParams, JellyfishSearch};
use crate::algorithms::js_moead::{js_moead, JsMoeadParams, LargePopulation, Operator, Selection};
use crate::algorithms::moead::{Moead, MoeadParams};
use crate::algorithms::mojs::{Mojs, MojsParams};
use crate::algorithms::mopso::{Mopso, MopsoParams};
use crate::algorithms::nsga2::{Nsga2, Nsga2Params};
use crate::algorithms::nsga3::{Nsga3, Nsga3Params};
use crate::algorithms::pvde_mojs::{
    BoundaryMode, DeMode, Leader, PvdeMojs, PvdeMojsParams, SelectionCrowding,
};
use crate::algorithms::random_search::RandomSearch;
use crate::algorithms::sms_emoa::{SmsEmoa, SmsEmoaParams};
use crate::algorithms::spea2::{Spea2, Spea2Params};
use crate::error::MooError;

/// How many objectives an algorithm optimizes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Objectives {
    /// One objective: a multi-objective problem must be scalarised first
    /// (the fleet plans with the scalar path cost).
    Single,
    /// Any number of objectives.
    Multi,
}

/// One parameter of an algorithm as the catalogue documents it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct ParameterInfo {
    /// Name as the algorithm's parameter list reports it.
    pub name: &'static str,
    /// Default value (`N` is the population size, `n` the variable count).
    pub default: &'static str,
    /// What it does.
    pub meaning: &'static str,
}

/// What a caller decides for every algorithm alike.
#[derive(Debug, Clone, PartialEq)]
pub struct AlgorithmOptions {
    /// Population (swarm) size N.
    pub population: usize,
    /// Archive (repository) capacity (`None`: each algorithm's own default —
    /// 100 for PVDE-MOJS and MOPSO, N for MOJS).
    pub archive_capacity: Option<usize>,
    /// Weights of PVDE-MOJS's weighted-sum leader (`None`: 1/M each).
    pub leader_weights: Option<Vec<f64>>,
    /// MOPSO velocity clamp as a fraction of each range (`None`: off).
    pub velocity_clamp: Option<f64>,
    /// Folder of MOEA/D weight-vector files `W{M}D_{N}.dat` (the CEC 2009
    /// competition's, e.g. `../shared/data/moead-weights`); a file matching
    /// the run's M and N is read at run time, otherwise weights are generated.
    pub weights_dir: Option<PathBuf>,
}

impl Default for AlgorithmOptions {
    /// The paper's settings: N = 100, archive 100.
    fn default() -> Self {
        Self {
            population: 100,
            archive_capacity: Some(100),
            leader_weights: None,
            velocity_clamp: None,
            weights_dir: None,
        }
    }
}

/// Builds an algorithm from the common options.
pub type BuildFn = fn(&AlgorithmOptions) -> Result<Box<dyn Algorithm>, MooError>;

/// One row of the catalogue.
#[derive(Debug, Clone, Copy)]
pub struct AlgorithmDescriptor {
    /// Canonical name (lower case, as scenario files and the CLI spell it).
    pub name: &'static str,
    /// One-line summary with its source.
    pub summary: &'static str,
    /// Single- or multi-objective.
    pub objectives: Objectives,
    /// Its parameters and their defaults.
    pub parameters: &'static [ParameterInfo],
    /// The population it wants for an evaluation budget and objective count,
    /// when that differs from the caller's (MOEA/D-DRA's CEC 2009 N = 600 / 1000
    /// at 300,000 evaluations); `None`: the caller's.
    pub budget_population: fn(usize, usize) -> Option<usize>,
    /// Builds it.
    pub build: BuildFn,
}

impl AlgorithmDescriptor {
    /// Builds the algorithm.
    pub fn build(&self, options: &AlgorithmOptions) -> Result<Box<dyn Algorithm>, MooError> {
        (self.build)(options)
    }

    /// True for single-objective algorithms.
    pub fn is_single_objective(&self) -> bool {
        self.objectives == Objectives::Single
    }
}

const fn p(name: &'static str, default: &'static str, meaning: &'static str) -> ParameterInfo {
    ParameterInfo {
        name,
        default,
        meaning,
    }
}

const PVDE_PARAMS: &[ParameterInfo] = &[
    p("population_size", "100", "N"),
    p("archive_size", "100", "external archive capacity"),
    p("weights", "1/M each", "weighted-sum leader weights"),
];
const MOJS_PARAMS: &[ParameterInfo] = &[
    p("population_size", "100", "N"),
    p("archive_size", "N", "external archive capacity"),
];
const MOPSO_PARAMS: &[ParameterInfo] = &[
    p("swarm_size", "100", "N"),
    p("repository_size", "100", "repository capacity"),
    p("velocity_clamp", "off", "fraction of each range"),
];
const NSGA3_PARAMS: &[ParameterInfo] = &[
    p("population_size", "100", "N"),
    p(
        "reference_directions",
        "Das-Dennis from N (two layers for M >= 5)",
        "the reference directions of niching",
    ),
    p(
        "crossover",
        "SBX eta 30, p 1",
        "Deb's simulated binary crossover",
    ),
    p(
        "mutation",
        "polynomial eta 20, p 1/n",
        "Deb's polynomial mutation",
    ),
];

const NSGA2_PARAMS: &[ParameterInfo] = &[
    p("population_size", "100", "N"),
    p(
        "crossover",
        "SBX eta 20, p 0.9",
        "Deb's simulated binary crossover",
    ),
    p(
        "mutation",
        "polynomial eta 20, p 1/n",
        "Deb's polynomial mutation",
    ),
];
const SMS_EMOA_PARAMS: &[ParameterInfo] = &[
    p(
        "population_size",
        "100",
        "mu (and mu children a generation)",
    ),
    p(
        "samples",
        "20000",
        "Monte Carlo samples of the contributions (M >= 3)",
    ),
    p(
        "crossover",
        "SBX eta 20, p 0.9",
        "Deb's simulated binary crossover",
    ),
    p(
        "mutation",
        "polynomial eta 20, p 1/n",
        "Deb's polynomial mutation",
    ),
];
const MOEAD_PARAMS: &[ParameterInfo] = &[
    p(
        "population_size",
        "100 (600 / 1000 at 300,000 evaluations, M = 2 / 3)",
        "N subproblems",
    ),
    p("T", "0.1 N", "neighbourhood size"),
    p("delta", "0.9", "probability of mating in the neighbourhood"),
    p("nr", "0.01 N (at least 1)", "most replacements per child"),
    p("DE", "rand/1, F 0.5, CR 1.0", "variation"),
    p("mutation", "polynomial eta 20, p 1/n", "after DE"),
    p(
        "weights",
        "W{M}D_{N}.dat from the weights folder, else generated",
        "Tchebycheff weights",
    ),
];
const MOEAD_DRA_PARAMS: &[ParameterInfo] = &[
    p(
        "population_size",
        "100 (600 / 1000 at 300,000 evaluations, M = 2 / 3)",
        "N subproblems",
    ),
    p("T", "0.1 N", "neighbourhood size"),
    p("delta", "0.9", "probability of mating in the neighbourhood"),
    p("nr", "0.01 N (at least 1)", "most replacements per child"),
    p("DE", "rand/1, F 0.5, CR 1.0", "variation"),
    p("mutation", "polynomial eta 20, p 1/n", "after DE"),
    p(
        "utility_period",
        "50",
        "generations between utility updates",
    ),
    p("tournament_size", "10", "DRA selection of N/5 subproblems"),
    p(
        "weights",
        "W{M}D_{N}.dat from the weights folder, else generated",
        "Tchebycheff weights",
    ),
];
const JS_MOEAD_PARAMS: &[ParameterInfo] = &[
    p(
        "population_size",
        "100 (600 / 1000 at 300,000 evaluations, M = 2 / 3)",
        "N subproblems",
    ),
    p(
        "frame",
        "MOEA/D-DRA: T 0.3 N, delta 0.8, nr 0.3 N; from N = 300 on the report's T 0.1 N, delta 0.9, nr 0.01 N",
        "decomposition frame (js-moead's; ablations differ as their summary says)",
    ),
    p(
        "operators",
        "DE/rand/1, DE/rand/2, DE/current-to-rand/1, JS ocean current, passive, active, SBX",
        "pool",
    ),
    p(
        "selection",
        "FRRMAB C 0.5, D 1, window 0.5 N",
        "operator choice per child",
    ),
    p("F / beta / gamma", "0.5 / 3 / 0.1", "operator constants"),
    p(
        "mutation",
        "polynomial eta 5, p 1/n; clamp at the bounds",
        "after each operator",
    ),
];
const JS_PARAMS: &[ParameterInfo] = &[p("population_size", "100", "N")];
const RANDOM_PARAMS: &[ParameterInfo] = &[p("population_size", "100", "points per iteration")];

/// Every algorithm firepath offers, in the order lists show them.
pub const CATALOGUE: &[AlgorithmDescriptor] = &[
    AlgorithmDescriptor {
        name: "pvde-mojs",
        summary: "PVDE-MOJS, the paper-faithful reconstruction (algorithms.md §3.3)",
        objectives: Objectives::Multi,
        budget_population: caller_population,
        parameters: PVDE_PARAMS,
        build: |o| {
            pvde(
                o,
                DeMode::ReplaceActive,
                Leader::WeightedSum,
                BoundaryMode::Periodic,
                SelectionCrowding::Archive,
            )
        },
    },
    AlgorithmDescriptor {
        name: "pvde-mojs-grid",
        summary: "PVDE-MOJS with MOJS's grid-roulette leader (§3.5 item 10 ablation)",
        objectives: Objectives::Multi,
        budget_population: caller_population,
        parameters: PVDE_PARAMS,
        build: |o| {
            pvde(
                o,
                DeMode::ReplaceActive,
                Leader::Grid,
                BoundaryMode::Periodic,
                SelectionCrowding::Archive,
            )
        },
    },
    AlgorithmDescriptor {
        name: "pvde-mojs-off",
        summary: "PVDE-MOJS with DE off (ablation of what DE buys)",
        objectives: Objectives::Multi,
        budget_population: caller_population,
        parameters: PVDE_PARAMS,
        build: |o| {
            pvde(
                o,
                DeMode::Off,
                Leader::WeightedSum,
                BoundaryMode::Periodic,
                SelectionCrowding::Archive,
            )
        },
    },
    AlgorithmDescriptor {
        name: "pvde-mojs-clamp",
        summary: "PVDE-MOJS with clamping instead of the periodic wrap (ablation)",
        objectives: Objectives::Multi,
        budget_population: caller_population,
        parameters: PVDE_PARAMS,
        build: |o| {
            pvde(
                o,
                DeMode::ReplaceActive,
                Leader::WeightedSum,
                BoundaryMode::Clamp,
                SelectionCrowding::Archive,
            )
        },
    },
    AlgorithmDescriptor {
        name: "pvde-mojs-plus",
        summary: "firepath's PVDE-MOJS: clamping, H = 0 for archive-dominated trials",
        objectives: Objectives::Multi,
        budget_population: caller_population,
        parameters: PVDE_PARAMS,
        build: |o| {
            pvde(
                o,
                DeMode::ReplaceActive,
                Leader::WeightedSum,
                BoundaryMode::Clamp,
                SelectionCrowding::DominatedZero,
            )
        },
    },
    AlgorithmDescriptor {
        name: "mojs",
        summary: "MOJS as Chou & Truong define it (algorithms.md §2)",
        objectives: Objectives::Multi,
        budget_population: caller_population,
        parameters: MOJS_PARAMS,
        build: |o| mojs(o, MojsParams::untuned()),
    },
    AlgorithmDescriptor {
        name: "mojs-tuned",
        summary: "the 2025 paper's grid-tuned MOJS baseline (§2.1)",
        objectives: Objectives::Multi,
        budget_population: caller_population,
        parameters: MOJS_PARAMS,
        build: |o| mojs(o, MojsParams::tuned()),
    },
    AlgorithmDescriptor {
        name: "mopso",
        summary: "MOPSO with the paper's tuned W = 0.6, c1 = c2 = 1.2 (§4)",
        objectives: Objectives::Multi,
        budget_population: caller_population,
        parameters: MOPSO_PARAMS,
        build: |o| mopso(o, MopsoParams::default()),
    },
    AlgorithmDescriptor {
        name: "mopso-coello",
        summary: "MOPSO with Coello 2004's W = 0.4, c1 = c2 = 1",
        objectives: Objectives::Multi,
        budget_population: caller_population,
        parameters: MOPSO_PARAMS,
        build: |o| mopso(o, MopsoParams::coello2004()),
    },
    AlgorithmDescriptor {
        name: "nsga2",
        summary: "NSGA-II (Deb et al. 2002; algorithms.md §5)",
        objectives: Objectives::Multi,
        budget_population: caller_population,
        parameters: NSGA2_PARAMS,
        build: |o| {
            Ok(Box::new(Nsga2::new(Nsga2Params {
                population_size: o.population,
                ..Nsga2Params::default()
            })))
        },
    },
    AlgorithmDescriptor {
        name: "spea2",
        summary: "SPEA2 (Zitzler, Laumanns & Thiele 2001), archive N, NSGA-II's variation",
        objectives: Objectives::Multi,
        budget_population: caller_population,
        parameters: NSGA2_PARAMS,
        build: |o| {
            Ok(Box::new(Spea2::new(Spea2Params {
                population_size: o.population,
                ..Spea2Params::default()
            })))
        },
    },
    AlgorithmDescriptor {
        name: "sms-emoa",
        summary: "SMS-EMOA (Beume et al. 2007), (mu + mu), HV contributions (Monte Carlo for M >= 3)",
        objectives: Objectives::Multi,
        budget_population: caller_population,
        parameters: SMS_EMOA_PARAMS,
        build: |o| {
            Ok(Box::new(SmsEmoa::new(SmsEmoaParams {
                population_size: o.population,
                ..SmsEmoaParams::default()
            })))
        },
    },
    AlgorithmDescriptor {
        name: "nsga3",
        summary: "NSGA-III (Deb & Jain 2014; constrained version Jain & Deb 2014)",
        objectives: Objectives::Multi,
        budget_population: caller_population,
        parameters: NSGA3_PARAMS,
        build: |o| {
            Ok(Box::new(Nsga3::new(Nsga3Params {
                population_size: o.population,
                ..Nsga3Params::default()
            })))
        },
    },
    AlgorithmDescriptor {
        name: "js",
        summary: "single-objective Jellyfish Search (§1); plans on the scalar cost",
        objectives: Objectives::Single,
        budget_population: caller_population,
        parameters: JS_PARAMS,
        build: |o| {
            Ok(Box::new(JellyfishSearch::new(JellyfishParams {
                population_size: o.population,
                ..JellyfishParams::default()
            })?))
        },
    },
    AlgorithmDescriptor {
        name: "moead-dra",
        summary: "MOEA/D-DRA, the CEC 2009 winner (Zhang, Liu & Li 2009), one child at a time",
        objectives: Objectives::Multi,
        budget_population: cec2009_population,
        parameters: MOEAD_DRA_PARAMS,
        build: |o| moead(o, MoeadParams::dra()),
    },
    AlgorithmDescriptor {
        name: "moead",
        summary: "MOEA/D with MOEA/D-DRA's settings but no DRA (its ablation)",
        objectives: Objectives::Multi,
        budget_population: cec2009_population,
        parameters: MOEAD_PARAMS,
        build: |o| moead(o, MoeadParams::plain()),
    },
    AlgorithmDescriptor {
        name: "js-moead",
        summary:
            "firepath's flagship: MOEA/D-DRA frame, DE + jellyfish + SBX operators picked by FRRMAB",
        objectives: Objectives::Multi,
        budget_population: cec2009_population,
        parameters: JS_MOEAD_PARAMS,
        build: |o| js(o, "js-moead", JsMoeadParams::default()),
    },
    AlgorithmDescriptor {
        name: "js-moead-v1",
        summary: "js-moead's previous design: T = nr = 0.2 N, delta 0.9, eta 20, C 5 at every N (ablation)",
        objectives: Objectives::Multi,
        budget_population: cec2009_population,
        parameters: JS_MOEAD_PARAMS,
        build: |o| js(o, "js-moead-v1", JsMoeadParams::v1()),
    },
    AlgorithmDescriptor {
        name: "js-moead-nosbx",
        summary: "js-moead without SBX in the pool (ablation: the issue's original pool)",
        objectives: Objectives::Multi,
        budget_population: cec2009_population,
        parameters: JS_MOEAD_PARAMS,
        build: |o| js(o, "js-moead-nosbx", JsMoeadParams {
                operators: Operator::NO_SBX.to_vec(),
                ..JsMoeadParams::default()
            }),
    },
    AlgorithmDescriptor {
        name: "js-moead-report",
        summary: "js-moead with the CEC 2009 report's T = 0.1 N, nr = 0.01 N, delta 0.9 at every N (ablation)",
        objectives: Objectives::Multi,
        budget_population: cec2009_population,
        parameters: JS_MOEAD_PARAMS,
        build: |o| js(o, "js-moead-report", JsMoeadParams {
                frame: MoeadParams::dra(),
                ..JsMoeadParams::default()
            }),
    },
    AlgorithmDescriptor {
        name: "js-moead-fixed",
        summary: "js-moead with its small-N frame at every N: no large-population switch (ablation)",
        objectives: Objectives::Multi,
        budget_population: cec2009_population,
        parameters: JS_MOEAD_PARAMS,
        build: |o| js(o, "js-moead-fixed", JsMoeadParams {
                large_population: None,
                ..JsMoeadParams::default()
            }),
    },
    AlgorithmDescriptor {
        name: "js-moead-uniform",
        summary: "js-moead without the bandit: operators chosen uniformly (ablation)",
        objectives: Objectives::Multi,
        budget_population: cec2009_population,
        parameters: JS_MOEAD_PARAMS,
        build: |o| js(o, "js-moead-uniform", JsMoeadParams {
                selection: Selection::Uniform,
                ..JsMoeadParams::default()
            }),
    },
    AlgorithmDescriptor {
        name: "js-moead-de",
        summary: "js-moead with the DE operators only, no jellyfish moves (ablation)",
        objectives: Objectives::Multi,
        budget_population: cec2009_population,
        parameters: JS_MOEAD_PARAMS,
        build: |o| js(o, "js-moead-de", JsMoeadParams {
                operators: Operator::DE.to_vec(),
                ..JsMoeadParams::default()
            }),
    },
    AlgorithmDescriptor {
        name: "js-moead-nodra",
        summary: "js-moead without DRA: every subproblem every generation, at every N (ablation)",
        objectives: Objectives::Multi,
        budget_population: cec2009_population,
        parameters: JS_MOEAD_PARAMS,
        build: |o| js(o, "js-moead-nodra", no_dra()),
    },
    AlgorithmDescriptor {
        name: "js-moead-eta20",
        summary: "js-moead with polynomial mutation eta 20 (ablation)",
        objectives: Objectives::Multi,
        budget_population: cec2009_population,
        parameters: JS_MOEAD_PARAMS,
        build: |o| js(o, "js-moead-eta20", JsMoeadParams {
                    eta_m: 20.0,
                    ..JsMoeadParams::default()
                }),
    },
    AlgorithmDescriptor {
        name: "js-moead-c5",
        summary: "js-moead with FRRMAB's published C = 5 (ablation)",
        objectives: Objectives::Multi,
        budget_population: cec2009_population,
        parameters: JS_MOEAD_PARAMS,
        build: |o| js(o, "js-moead-c5", JsMoeadParams {
                c: 5.0,
                ..JsMoeadParams::default()
            }),
    },
    AlgorithmDescriptor {
        name: "js-moead-delta9",
        summary: "js-moead with delta 0.9 at small N (ablation)",
        objectives: Objectives::Multi,
        budget_population: cec2009_population,
        parameters: JS_MOEAD_PARAMS,
        build: |o| js(o, "js-moead-delta9", with_frame(|f| f.neighbourhood_probability = 0.9)),
    },
    AlgorithmDescriptor {
        name: "js-moead-t20",
        summary: "js-moead with T = nr = 0.2 N at small N (ablation)",
        objectives: Objectives::Multi,
        budget_population: cec2009_population,
        parameters: JS_MOEAD_PARAMS,
        build: |o| js(o, "js-moead-t20", with_frame(|f| {
                f.neighbourhood_fraction = 0.2;
                f.replacement_fraction = 0.2;
            })),
    },
    AlgorithmDescriptor {
        name: "random-search",
        summary: "uniform sampling with a non-dominated set (a floor)",
        objectives: Objectives::Multi,
        budget_population: caller_population,
        parameters: RANDOM_PARAMS,
        build: |o| Ok(Box::new(RandomSearch::new(o.population))),
    },
];

/// The caller's population for every budget.
fn caller_population(_evaluations: usize, _n_obj: usize) -> Option<usize> {
    None
}

/// The CEC 2009 report's populations at its 300,000-evaluation budget:
/// N = 600 (M = 2), 1000 (M = 3).
fn cec2009_population(evaluations: usize, n_obj: usize) -> Option<usize> {
    match n_obj {
        2 if evaluations >= 300_000 => Some(600),
        3 if evaluations >= 300_000 => Some(1000),
        _ => None,
    }
}

fn moead(o: &AlgorithmOptions, base: MoeadParams) -> Result<Box<dyn Algorithm>, MooError> {
    Ok(Box::new(Moead::new(MoeadParams {
        population_size: o.population,
        weights_dir: o.weights_dir.clone(),
        ..base
    })?))
}

/// `js-moead` with DRA off at every N.
fn no_dra() -> JsMoeadParams {
    let d = JsMoeadParams::default();
    JsMoeadParams {
        frame: MoeadParams {
            dra: false,
            ..d.frame.clone()
        },
        large_population: d
            .large_population
            .map(|l| LargePopulation { dra: false, ..l }),
        ..d
    }
}

/// `js-moead` with one change to its small-N frame.
fn with_frame(change: fn(&mut MoeadParams)) -> JsMoeadParams {
    let mut d = JsMoeadParams::default();
    change(&mut d.frame);
    d
}

fn js(
    o: &AlgorithmOptions,
    name: &str,
    base: JsMoeadParams,
) -> Result<Box<dyn Algorithm>, MooError> {
    Ok(Box::new(js_moead(
        name,
        JsMoeadParams {
            frame: MoeadParams {
                population_size: o.population,
                weights_dir: o.weights_dir.clone(),
                ..base.frame.clone()
            },
            ..base
        },
    )?))
}

fn pvde(
    o: &AlgorithmOptions,
    de_mode: DeMode,
    leader: Leader,
    boundary: BoundaryMode,
    selection_crowding: SelectionCrowding,
) -> Result<Box<dyn Algorithm>, MooError> {
    let d = PvdeMojsParams::default();
    Ok(Box::new(PvdeMojs::new(PvdeMojsParams {
        population_size: o.population,
        archive_size: o.archive_capacity.unwrap_or(d.archive_size),
        de_mode,
        leader,
        boundary,
        selection_crowding,
        weights: o.leader_weights.clone(),
        ..d
    })?))
}

fn mojs(o: &AlgorithmOptions, base: MojsParams) -> Result<Box<dyn Algorithm>, MooError> {
    Ok(Box::new(Mojs::new(MojsParams {
        population_size: o.population,
        archive_size: o.archive_capacity.or(base.archive_size),
        ..base
    })?))
}

fn mopso(o: &AlgorithmOptions, base: MopsoParams) -> Result<Box<dyn Algorithm>, MooError> {
    Ok(Box::new(Mopso::new(MopsoParams {
        swarm_size: o.population,
        repository_size: o.archive_capacity.unwrap_or(base.repository_size),
        velocity_clamp: o.velocity_clamp,
        ..base
    })))
}

/// Every catalogue name, in catalogue order.
pub fn names() -> Vec<&'static str> {
    CATALOGUE.iter().map(|d| d.name).collect()
}

/// The descriptor of `name` (case-insensitive, surrounding spaces ignored),
/// or [`MooError::UnknownAlgorithm`] with the closest name as a suggestion.
///
/// ```
/// use moo::algorithms::registry::lookup;
/// assert_eq!(lookup(" NSGA2 ").unwrap().name, "nsga2");
/// let e = lookup("pvde-moj").unwrap_err().to_string();
/// assert!(e.contains("did you mean `pvde-mojs`"), "{e}");
/// ```
pub fn lookup(name: &str) -> Result<&'static AlgorithmDescriptor, MooError> {
    let wanted = name.trim().to_ascii_lowercase();
    CATALOGUE
        .iter()
        .find(|d| d.name == wanted)
        .ok_or_else(|| MooError::UnknownAlgorithm {
            name: name.to_string(),
            suggestion: suggest(&wanted).map(str::to_string),
            known: names().join(", "),
        })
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
    lookup(name)?.build(options)
}

/// The catalogue as a plain-text table (name, objectives, summary, then the
/// parameters with defaults), for `--help` and documentation.
pub fn help_table() -> String {
    let width = CATALOGUE.iter().map(|d| d.name.len()).max().unwrap_or(0);
    let mut out = String::new();
    for d in CATALOGUE {
        let kind = match d.objectives {
            Objectives::Single => "single",
            Objectives::Multi => "multi ",
        };
        out += &format!("{:width$}  {kind}  {}\n", d.name, d.summary);
        let params: Vec<String> = d
            .parameters
            .iter()
            .map(|p| format!("{} = {}", p.name, p.default))
            .collect();
        out += &format!("{:width$}          [{}]\n", "", params.join("; "));
    }
    out
}

/// The catalogue name closest to `name` when it is a plausible typo of one
/// (the "did you mean" of [`MooError::UnknownAlgorithm`]).
pub fn suggestion(name: &str) -> Option<&'static str> {
    suggest(&name.trim().to_ascii_lowercase())
}

/// The closest catalogue name to `wanted` (already lower case), if close
/// enough to be a plausible typo.
fn suggest(wanted: &str) -> Option<&'static str> {
    if wanted.is_empty() {
        return None;
    }
    let (best, distance) = CATALOGUE
        .iter()
        .map(|d| (d.name, levenshtein(wanted, d.name)))
        .min_by_key(|&(_, dist)| dist)?;
    let longer = wanted.chars().count().max(best.len());
    if distance <= (longer / 3).max(2) {
        return Some(best);
    }
    CATALOGUE
        .iter()
        .map(|d| d.name)
        .find(|n| n.contains(wanted) || wanted.contains(n))
}

/// Levenshtein edit distance over characters (public for the other "did you mean"s of the
/// workspace, e.g. bundled scenario names).
pub fn edit_distance(a: &str, b: &str) -> usize {
    levenshtein(a, b)
}

/// Levenshtein edit distance over characters.
fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut previous = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let substitute = previous + usize::from(ca != cb);
            previous = row[j + 1];
            row[j + 1] = substitute.min(row[j] + 1).min(previous + 1);
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_builds_and_reports_itself() {
        for d in CATALOGUE {
            let a = d.build(&AlgorithmOptions::default()).unwrap();
            assert_eq!(a.population_size(), 100, "{}", d.name);
            assert!(!a.name().is_empty(), "{}", d.name);
            assert_eq!(lookup(&d.name.to_uppercase()).unwrap().name, d.name);
        }
        let small = AlgorithmOptions {
            population: 3,
            ..AlgorithmOptions::default()
        };
        assert!(by_name("pvde-mojs", &small).is_err(), "DE needs N >= 4");
    }

    #[test]
    fn names_are_unique_lower_case_and_listed_in_help() {
        let all = names();
        let unique: std::collections::BTreeSet<_> = all.iter().collect();
        assert_eq!(unique.len(), all.len());
        let help = help_table();
        for d in CATALOGUE {
            assert_eq!(d.name, d.name.to_ascii_lowercase());
            assert!(
                !d.summary.is_empty() && !d.parameters.is_empty(),
                "{}",
                d.name
            );
            assert!(help.contains(d.name) && help.contains(d.summary));
        }
    }

    #[test]
    fn unknown_names_suggest_the_closest() {
        let cases = [
            ("NSGA-2", Some("nsga2")),
            ("mopsoo", Some("mopso")),
            ("pvde_mojs_plus", Some("pvde-mojs-plus")),
            ("Random", Some("random-search")),
            ("simplex-downhill-method", None),
        ];
        for (given, expected) in cases {
            let Err(MooError::UnknownAlgorithm {
                name,
                suggestion,
                known,
            }) = lookup(given)
            else {
                panic!("{given} is not an algorithm");
            };
            assert_eq!(name, given);
            assert_eq!(suggestion.as_deref(), expected, "{given}");
            assert!(known.contains("pvde-mojs") && known.contains("nsga2"));
        }
        let text = lookup("mopsoo").unwrap_err().to_string();
        assert!(
            text.contains("`mopsoo`") && text.contains("did you mean `mopso`"),
            "{text}"
        );
    }

    #[test]
    fn edit_distance() {
        assert_eq!(levenshtein("", "abc"), 3);
        assert_eq!(levenshtein("kitten", "sitting"), 3);
        assert_eq!(levenshtein("nsga2", "nsga2"), 0);
    }
}
