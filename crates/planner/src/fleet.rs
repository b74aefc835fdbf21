//! Fleets: several UAVs planned in priority order (spec `uav-model.md` §6, paper Table 3).
//! (Moved here from `uav::fleet`, issue #12 item 1: `uav` keeps the model only.)
//!
//! UAV k (file order) is optimized with the `separation` constraint against the **chosen**
//! paths of UAVs 1..k−1: all depart at t = 0, fly their path at their airspeed, and hover at
//! their goal once arrived; the model ([`uav::separation::closest_approach`]) computes the
//! exact closest approach between breakpoints. This module only orchestrates: it builds each
//! UAV's [`PathProblem`] from the [`Scenario`] with the earlier timed paths, runs the caller's
//! algorithm on the engine's [`Executor`], lets the caller's rule choose one member of the final
//! Pareto set, and finally reports the minimum separation achieved by every pair.
//!
//! Refinement (issue 14 item 4, [`RefineOptions`]): the chosen member of each UAV is refined by
//! `uav::refine::refine` (a bounded direct search on `(violation, scalar cost)`, spec
//! `uav-model.md` §7: node-by-node Cartesian moves re-encoded inside the bounds, then a compass
//! search in the decision space with what they leave) with at most `share` × the evaluations its run spent, **in addition to**
//! the run (so the run and its Pareto set are the same with refinement on or off; the run's
//! evaluations plus the refinement's are at most (1 + share) × the run's). The refined path is
//! the one flown: later UAVs keep away from it. Sequential and draw-free, so it gives the same
//! bits whatever the thread count.
//!
//! Seeds: UAV k runs with [`uav_seed`]`(run_seed, k)`, a fixed SplitMix64 derivation, so a fleet
//! plan is reproducible from the run seed alone and independent of the thread count.

use moo::algorithms::registry;
use moo::observer::Observer;
use moo::rng::splitmix64;
use moo::{Algorithm, Executor, MooError, Problem, RunResult, Solution, Termination};

use uav::scenario::{Scenario, ScenarioError, UavSpec};
use uav::separation::closest_approach;
use uav::{CostModel, PathEvaluation, PathProblem, ScalarPathProblem, TimedPath};

/// Why a fleet could not be planned.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FleetError {
    /// The scenario could not be turned into a UAV's problem.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// The engine refused the algorithm or the run failed.
    #[error("UAV `{uav}`: {source}")]
    Run {
        /// The UAV being planned.
        uav: String,
        /// The engine's error.
        #[source]
        source: MooError,
    },
    /// The run was cancelled ([`FleetOptions::cancel`]) before it finished.
    #[error("UAV `{uav}`: cancelled before the optimization finished")]
    Cancelled {
        /// The UAV being planned.
        uav: String,
    },
    /// The run ended with an empty Pareto set, so there is no path to choose.
    #[error("UAV `{uav}`: the optimizer returned no solution; expected a non-empty Pareto set")]
    NoSolution {
        /// The UAV being planned.
        uav: String,
    },
    /// The choice rule returned an index outside the Pareto set.
    #[error("UAV `{uav}`: chosen index {index} is outside the Pareto set of {len} solutions")]
    BadChoice {
        /// The UAV being planned.
        uav: String,
        /// The returned index.
        index: usize,
        /// The Pareto-set size.
        len: usize,
    },
}

/// How a fleet is planned.
#[derive(Debug, Clone, PartialEq)]
pub struct FleetOptions {
    /// The run seed; UAV k uses [`uav_seed`]`(seed, k)`.
    pub seed: u64,
    /// Evaluation threads (`None`: rayon's global pool).
    pub threads: Option<usize>,
    /// Budget of **each** UAV's run.
    pub termination: Termination,
    /// Optimize the scalar cost ([`ScalarPathProblem`], for single-objective algorithms such as
    /// `js`) instead of the multi-objective problem.
    pub scalar: bool,
    /// Stop at the next safe point once cancelled ([`moo::CancelToken`]); the fleet plan then
    /// fails with [`FleetError::Cancelled`].
    pub cancel: Option<moo::CancelToken>,
    /// Refine each chosen path (`None`: fly the chosen member as it is).
    pub refine: Option<RefineOptions>,
}

/// How a chosen path is refined (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RefineOptions {
    /// The refinement's evaluation budget as a share of the evaluations the UAV's run spent.
    pub share: f64,
    /// The first step: a share of `ρ_max` (horizontal) and of the altitude band (vertical) for
    /// node moves; the compass search starts at a fifth of it, as a share of each variable's
    /// range (`uav::refine`).
    pub initial_step: f64,
}

impl RefineOptions {
    /// The default first step: 5 % (of `ρ_max` and of the band for node moves).
    pub const DEFAULT_INITIAL_STEP: f64 = 0.05;

    /// Refinement with `share` of the run's evaluations and the default first step.
    pub fn with_share(share: f64) -> Self {
        Self {
            share,
            initial_step: Self::DEFAULT_INITIAL_STEP,
        }
    }

    /// The scenario's `[optimizer] refine` / `refine_share` (`None` when refinement is off).
    pub fn from_scenario(scenario: &Scenario) -> Option<Self> {
        let o = &scenario.optimizer;
        o.refine.then(|| Self::with_share(o.refine_share))
    }

    /// The evaluation budget after a run that spent `run_evaluations`:
    /// ⌊share × run_evaluations⌋.
    ///
    /// ```
    /// let r = planner::fleet::RefineOptions::with_share(0.05);
    /// assert_eq!(r.budget(5100), 255);
    /// assert_eq!(r.budget(10), 0);
    /// ```
    pub fn budget(&self, run_evaluations: usize) -> usize {
        let b = (self.share * run_evaluations as f64).floor();
        if b.is_finite() && b > 0.0 {
            b as usize
        } else {
            0
        }
    }
}

/// What refinement did for one UAV: `(violation, scalar cost)` before and after (the after key
/// is never lexicographically worse), the evaluations it spent and its budget.
#[derive(Debug, Clone, PartialEq)]
pub struct RefineReport {
    /// The refined decision vector (inside the bounds): the path flown.
    pub x: Vec<f64>,
    /// `(violation, scalar cost)` of the chosen member.
    pub before: (f64, f64),
    /// `(violation, scalar cost)` of the refined vector.
    pub after: (f64, f64),
    /// Evaluations spent (the start's re-evaluation included; 0 when the budget was below 2).
    pub evaluations: usize,
    /// The budget ([`RefineOptions::budget`] of the run's evaluations).
    pub budget: usize,
    /// Wall time of the refinement.
    pub elapsed: std::time::Duration,
}

impl RefineReport {
    /// True when the refined key is strictly better than the chosen member's.
    pub fn improved(&self) -> bool {
        let (a, b) = (self.after, self.before);
        a.0 < b.0 || (a.0 == b.0 && a.1 < b.1)
    }
}

impl FleetOptions {
    /// The scenario's own optimizer settings: its seed and budget, multi-objective unless the
    /// algorithm is single-objective (`js`).
    pub fn from_scenario(scenario: &Scenario) -> Self {
        Self {
            seed: scenario.optimizer.seed,
            threads: None,
            termination: scenario.optimizer.budget.termination(),
            scalar: is_single_objective(scenario),
            cancel: None,
            refine: RefineOptions::from_scenario(scenario),
        }
    }
}

/// The seed of the UAV at `index` (0-based priority) for a fleet run seeded with `run_seed`.
///
/// ```
/// use planner::fleet::uav_seed;
/// assert_eq!(uav_seed(7, 1), uav_seed(7, 1));
/// assert_ne!(uav_seed(7, 0), uav_seed(7, 1));
/// assert_ne!(uav_seed(7, 0), uav_seed(8, 0));
/// ```
pub fn uav_seed(run_seed: u64, index: usize) -> u64 {
    splitmix64(splitmix64(run_seed) ^ (index as u64).wrapping_add(1))
}

/// The optimizer a scenario's `[optimizer]` settings name, built from the engine's algorithm
/// catalogue ([`moo::algorithms::registry`]) and sized by its `population`. The PVDE-MOJS
/// family's weighted-sum leader uses the scenario's weights `b` (the SPSO parity weights under
/// that cost model); archives keep each algorithm's default capacity. Single-objective
/// algorithms (`js`) plan with [`FleetOptions::scalar`], as [`FleetOptions::from_scenario`] does.
/// Every other parameter is the algorithm's default.
///
/// ```
/// use planner::fleet::algorithm_for;
/// use uav::scenario::{LoadOptions, Scenario};
/// let s = Scenario::bundled_with("default", &LoadOptions::default()).unwrap();
/// let a = algorithm_for(&s).unwrap();
/// assert_eq!(a.name(), uav::scenario::DEFAULT_ALGORITHM);
/// assert_eq!(a.population_size(), 100);
/// ```
pub fn algorithm_for(scenario: &Scenario) -> Result<Box<dyn Algorithm>, MooError> {
    let options = registry::AlgorithmOptions {
        population: scenario.optimizer.population,
        archive_capacity: None,
        leader_weights: Some(match scenario.cost_model {
            CostModel::Firepath | CostModel::Paper => scenario.weights.b.to_vec(),
            CostModel::SpsoParity => uav::spso_parity::WEIGHTS.to_vec(),
        }),
        ..registry::AlgorithmOptions::default()
    };
    registry::by_name(&scenario.optimizer.algorithm, &options)
}

/// True when the scenario's algorithm optimizes one objective (the catalogue's kind), so the
/// fleet plans on the scalar path cost.
pub fn is_single_objective(scenario: &Scenario) -> bool {
    registry::lookup(&scenario.optimizer.algorithm).is_ok_and(|d| d.is_single_objective())
}

/// The plan of one UAV.
#[derive(Debug, Clone)]
pub struct UavPlan {
    /// The UAV's id.
    pub uav_id: String,
    /// The seed its run used.
    pub seed: u64,
    /// The whole run (final population, Pareto set, history).
    pub run: RunResult,
    /// Index of the chosen member in `run.pareto_set`.
    pub chosen_index: usize,
    /// The chosen member (before refinement).
    pub chosen: Solution,
    /// Detailed evaluation of the path flown — the refined one when refinement is on —
    /// (objectives, breakdown, decoded nodes, closest approach to each earlier UAV).
    pub evaluation: PathEvaluation,
    /// The chosen path as flown (start at t = 0, at airspeed): what later UAVs keep away from.
    pub path: TimedPath,
    /// The UAV's multi-objective problem (with the earlier UAVs' chosen paths), the one its
    /// run optimized (through the scalar view for single-objective runs): front ends evaluate
    /// Pareto-set members on it instead of building it again.
    pub problem: PathProblem,
    /// What seeding did for this UAV (`None` when the optimizer did not ask for seeds).
    pub seeding: Option<uav::SeedReport>,
    /// What refinement did (`None` when it is off).
    pub refinement: Option<RefineReport>,
}

impl UavPlan {
    /// The decision vector flown: the refined one, else the chosen member's.
    pub fn flown_x(&self) -> &[f64] {
        self.refinement.as_ref().map_or(&self.chosen.x, |r| &r.x)
    }

    /// True when the chosen path violates no constraint.
    pub fn is_feasible(&self) -> bool {
        self.evaluation.is_feasible()
    }
}

/// The closest approach of two planned UAVs.
#[derive(Debug, Clone, PartialEq)]
pub struct PairSeparation {
    /// The earlier UAV (priority order).
    pub first: String,
    /// The later UAV.
    pub second: String,
    /// Smallest 3-D distance over the whole flight (metres; frame units in the parity model).
    pub min_distance: f64,
    /// When it happens, seconds after the common departure.
    pub at_t_s: f64,
    /// The required separation.
    pub required: f64,
}

impl PairSeparation {
    /// True when the pair keeps the required separation at all times.
    pub fn is_satisfied(&self) -> bool {
        self.min_distance >= self.required
    }
}

/// A planned fleet.
#[derive(Debug, Clone)]
pub struct FleetPlan {
    /// One plan per UAV, in priority order.
    pub uavs: Vec<UavPlan>,
    /// Every pair (i < j in priority order) with its minimum separation.
    pub pairs: Vec<PairSeparation>,
}

impl FleetPlan {
    /// The pair of these two UAVs (in either order).
    pub fn pair(&self, a: &str, b: &str) -> Option<&PairSeparation> {
        self.pairs
            .iter()
            .find(|p| (p.first == a && p.second == b) || (p.first == b && p.second == a))
    }
}

/// Plans every UAV of the scenario in priority order.
///
/// - `make_algorithm(uav, problem)` builds the optimizer for one UAV (e.g. from the scenario's
///   `[optimizer]` settings); it receives the problem so it can size itself.
/// - `choose(problem, run)` returns the index in `run.pareto_set` of the path to fly (see
///   [`choose_by_rule`]).
/// - `observers` see every UAV's run in turn.
///
/// ```
/// use moo::algorithms::random_search::RandomSearch;
/// use moo::Termination;
/// use planner::fleet::{choose_by_rule, plan_fleet, FleetOptions};
/// use uav::scenario::{LoadOptions, Scenario};
/// let s = Scenario::bundled_with("default", &LoadOptions::default()).unwrap();
/// let options = FleetOptions {
///     termination: Termination::MaxEvaluations(40),
///     ..FleetOptions::from_scenario(&s)
/// };
/// let plan = plan_fleet(
///     &s,
///     |_, _| Ok(RandomSearch::new(20)),
///     choose_by_rule(pareto::decision::DecisionRule::Weighted),
///     &options,
///     &mut [],
/// )
/// .unwrap();
/// assert_eq!(plan.uavs.len(), 2);
/// assert_eq!(plan.pairs.len(), 1);
/// ```
pub fn plan_fleet<A, M, C>(
    scenario: &Scenario,
    mut make_algorithm: M,
    choose: C,
    options: &FleetOptions,
    observers: &mut [&mut dyn Observer],
) -> Result<FleetPlan, FleetError>
where
    A: Algorithm,
    M: FnMut(&UavSpec, &PathProblem) -> Result<A, MooError>,
    C: Fn(&PathProblem, &RunResult) -> Option<usize>,
{
    let mut plans: Vec<UavPlan> = Vec::with_capacity(scenario.uavs.len());
    for (k, uav) in scenario.uavs.iter().enumerate() {
        let earlier: Vec<TimedPath> = plans.iter().map(|p| p.path.clone()).collect();
        let config = scenario.path_config(uav, earlier);
        let problem = PathProblem::new(config, scenario.dem.clone())
            .map_err(|e| ScenarioError::Model {
                file: scenario.label.clone(),
                uav: uav.id.clone(),
                message: e.to_string(),
            })?
            .with_seeding(scenario.optimizer.seeding);
        let run_err = |source| FleetError::Run {
            uav: uav.id.clone(),
            source,
        };
        let algorithm = make_algorithm(uav, &problem).map_err(run_err)?;
        let seed = uav_seed(options.seed, k);
        // The scalar view owns its problem; keep reading through it afterwards.
        let (holder, run) = if options.scalar {
            let scalar = ScalarPathProblem::new(problem);
            let run = run_one(&scalar, algorithm, seed, options, observers).map_err(run_err)?;
            (Holder::Scalar(scalar), run)
        } else {
            let run = run_one(&problem, algorithm, seed, options, observers).map_err(run_err)?;
            (Holder::Multi(problem), run)
        };
        if run.stopped_by == moo::StopReason::Cancelled {
            return Err(FleetError::Cancelled {
                uav: uav.id.clone(),
            });
        }
        let problem = holder.into_problem();
        if run.pareto_set.is_empty() {
            return Err(FleetError::NoSolution {
                uav: uav.id.clone(),
            });
        }
        let index = choose(&problem, &run).ok_or_else(|| FleetError::NoSolution {
            uav: uav.id.clone(),
        })?;
        let chosen = run
            .pareto_set
            .get(index)
            .cloned()
            .ok_or(FleetError::BadChoice {
                uav: uav.id.clone(),
                index,
                len: run.pareto_set.len(),
            })?;
        let refinement = options
            .refine
            .map(|r| refine_chosen(&problem, &chosen, r, run.evaluations));
        let flown = refinement.as_ref().map_or(&chosen.x, |r| &r.x);
        let evaluation = problem.evaluate_detailed(flown);
        let path = problem.timed_path(&uav.id, flown);
        let seeding = problem.seed_report();
        if let Some(w) = seeding.as_ref().and_then(|r| r.warning.as_ref()) {
            eprintln!("warning: {w}");
        }
        plans.push(UavPlan {
            seeding,
            refinement,
            uav_id: uav.id.clone(),
            seed,
            run,
            chosen_index: index,
            chosen,
            evaluation,
            path,
            problem,
        });
    }
    let required = if scenario.cost_model == CostModel::SpsoParity {
        scenario.separation_cells
    } else {
        scenario.separation_m
    };
    let mut pairs = Vec::new();
    for i in 0..plans.len() {
        for j in i + 1..plans.len() {
            let a = closest_approach(&plans[i].path.points, &plans[j].path.points);
            pairs.push(PairSeparation {
                first: plans[i].uav_id.clone(),
                second: plans[j].uav_id.clone(),
                min_distance: a.distance,
                at_t_s: a.t_s,
                required,
            });
        }
    }
    Ok(FleetPlan { uavs: plans, pairs })
}

/// Refines `chosen` on `problem` with [`RefineOptions::budget`] of `run_evaluations`.
fn refine_chosen(
    problem: &PathProblem,
    chosen: &Solution,
    options: RefineOptions,
    run_evaluations: usize,
) -> RefineReport {
    let started = std::time::Instant::now();
    let budget = options.budget(run_evaluations);
    if budget < 2 {
        // Not even one trial beyond the start: fly the member as it is.
        let e = problem.evaluate_detailed(&chosen.x);
        let key = (e.violation, e.scalar_cost);
        return RefineReport {
            x: chosen.x.clone(),
            before: key,
            after: key,
            evaluations: 0,
            budget,
            elapsed: started.elapsed(),
        };
    }
    let r = uav::refine::refine(problem, &chosen.x, budget, options.initial_step);
    RefineReport {
        x: r.x,
        before: r.before,
        after: r.after,
        evaluations: r.evaluations,
        budget,
        elapsed: started.elapsed(),
    }
}

enum Holder {
    Multi(PathProblem),
    Scalar(ScalarPathProblem),
}

impl Holder {
    fn into_problem(self) -> PathProblem {
        match self {
            Holder::Multi(p) => p,
            Holder::Scalar(s) => s.into_inner(),
        }
    }
}

fn run_one<A: Algorithm>(
    problem: &dyn Problem,
    algorithm: A,
    seed: u64,
    options: &FleetOptions,
    observers: &mut [&mut dyn Observer],
) -> Result<RunResult, MooError> {
    let mut exec = Executor::new(problem, algorithm)
        .seed(seed)
        .termination(options.termination.clone())
        .threads(options.threads);
    if let Some(token) = &options.cancel {
        exec = exec.cancel_on(token.clone());
    }
    for o in observers.iter_mut() {
        exec = exec.observe(&mut **o);
    }
    exec.run()
}

/// A choice rule for [`plan_fleet`] (spec §7): among the **feasible** members of the Pareto set,
/// the one `rule` picks on the range-normalized objectives with the scenario's weights `b`
/// (SPSO's (5, 1, 10, 1) in the parity model; the knee rule ignores weights); a run whose
/// objective is the scalar cost takes the cheapest feasible member. When no member is feasible
/// it returns the least-violating one (ties: lower scalar cost, then lower index) and the
/// plan's [`UavPlan::is_feasible`] says so.
pub fn choose_by_rule(
    rule: pareto::decision::DecisionRule,
) -> impl Fn(&PathProblem, &RunResult) -> Option<usize> {
    move |problem, run| {
        let set = &run.pareto_set;
        let feasible: Vec<usize> = (0..set.len()).filter(|&i| set[i].is_feasible()).collect();
        if feasible.is_empty() {
            return (0..set.len()).min_by(|&a, &b| {
                set[a]
                    .violation
                    .total_cmp(&set[b].violation)
                    .then(scalar_of(problem, &set[a]).total_cmp(&scalar_of(problem, &set[b])))
                    .then(a.cmp(&b))
            });
        }
        if set[feasible[0]].objectives.len() == 1 {
            return feasible.iter().copied().min_by(|&a, &b| {
                set[a].objectives[0]
                    .total_cmp(&set[b].objectives[0])
                    .then(a.cmp(&b))
            });
        }
        let points: Vec<&[f64]> = feasible
            .iter()
            .map(|&i| set[i].objectives.as_slice())
            .collect();
        let weights: Vec<f64> = match problem.cost_model() {
            CostModel::Firepath | CostModel::Paper => problem.config().weights.b.to_vec(),
            CostModel::SpsoParity => uav::spso_parity::WEIGHTS.to_vec(),
        };
        rule.choose(&points, &weights).map(|k| feasible[k])
    }
}

fn scalar_of(problem: &PathProblem, s: &Solution) -> f64 {
    if s.objectives.len() == 1 {
        s.objectives[0]
    } else {
        problem.scalar_cost(&s.objectives)
    }
}
