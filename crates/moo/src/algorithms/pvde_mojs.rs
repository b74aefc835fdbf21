//! PVDE-MOJS — Zeng, Luo, Liu, "UAV Path Planning for Forest Firefighting
//! Using Optimized Multi-Objective Jellyfish Search Algorithm",
//! *Mathematics* 13(17):2745 (2025) — implemented as the normative
//! reconstruction of `algorithms.md` §3.3–3.5 (the paper's own text is
//! garbled in places, §3.2).
//!
//! ```text
//! init: logistic sequence (paper Eqs. 11–13, §1 of the spec), evaluate;
//!       constraint-driven elimination (§3.3): each entering individual is
//!       eliminated with probability k_i/K and replaced by the next logistic
//!       iterate, until none is eliminated or 10·N replacements were made;
//!       A ← truncate(ND_c(P), A_max)
//! for t = 1..T:
//!   μ ← mean(P); X* ← leader(A); c ← |(1 − t/T)(2r − 1)| (one draw); F_t
//!   for each i:
//!     c ≥ C0:        Y_i ← P_i + r⃗ ⊙ (X* − β r e_c μ)      ocean current, Eqs. 18–23
//!     elif r > 1−c:  Y_i ← P_i + γ r (ub − lb)              passive, Eq. 24
//!     else:          Y_i ← DE/rand/1/bin(i, P, F_t, CR)     Eqs. 27–28 (de_mode)
//!     Y_i ← periodic_wrap(Y_i)                              Eq. 17 read as JS Eq. 19
//!   evaluate all Y (parallel)
//!   P_i ← select(P_i, Y_i; A_t)                             Eq. 29, §3.4.4
//!   A ← truncate(ND_c(A ∪ Y), A_max)                        §3.4.5
//! ```
//!
//! Components:
//! - **time control** (§3.4.1): one draw per iteration by default
//!   ([`TimeControlMode::PerIteration`]); JS's per-individual draw is the
//!   alternative of §3.5 decision 2;
//! - **leader** (§3.4.2, decision 10): [`Leader::WeightedSum`] (default)
//!   `argmin_a Σ_k b_k F̂_k(a) + p·L(a)` with archive-normalised objectives
//!   (zero range → 0), ties → lowest index; [`Leader::Grid`]: MOJS's
//!   hypercube roulette (`ngrid` divisions, [`Grid::select_leader`]);
//!   [`Leader::CrowdingTournament`]: binary tournament on the archive's
//!   crowding distance (two uniform members, the larger distance wins, ties
//!   → the first drawn);
//! - **DE** (decision 3, [`DeMode`]): `ReplaceActive` (default) replaces
//!   active motion by DE/rand/1/bin with target `P_i`; `AfterActive` crosses
//!   the donor with the active-motion point `B_i = P_i + r⃗ ⊙ O_p`;
//!   `Both` evaluates the active-motion candidate and the DE trial (two
//!   evaluations; the selection is applied to the active candidate first,
//!   then to the DE trial against the possibly replaced `P_i`); `Off` is pure
//!   active motion anchored at `P_i`. The active-motion direction is towards
//!   `P_j` if `P_j ≺_c P_i`, away otherwise (the MOJS rule; §3.3);
//! - **F schedule** (decision 11): `F_t = 0.9 − 0.8 (t−1)/(T−1)`, 0.9 for T = 1
//!   ([`f_schedule`]); CR = 0.9; partners distinct and `≠ i` (N ≥ 4);
//! - **crowding `H`** (§3.4.3, decisions 5–6): archive-referenced and
//!   range-normalised, [`ArchiveCrowding`], `O(M log |A|)` per query on the
//!   archive frozen at the start of the iteration;
//! - **selection** (§3.4.4, decision 7): [`takes_trial`] — a `≺_c`-dominating
//!   trial is taken, a dominated one rejected, identical objective vectors
//!   keep the target, mutually non-dominated pairs take the trial iff
//!   `H(Y) > H(P_i)` strictly (∞ vs ∞ keeps the target);
//! - **archive** (§3.4.5, decisions 8–9): all evaluated trials are offered;
//!   duplicates removed; iterative crowding truncation ([`Archive`] with
//!   [`Truncation::Iterative`]);
//! - **constraints** (decision 13): constrained domination with the total
//!   violation `L`; the penalty `p·L` only enters the weighted-sum leader.
//!
//! Generational semantics (§3.4.7): every candidate of iteration t is built
//! from `P_t`, `μ_t`, `X*_t`, `A_t`; every draw comes from its own stream, so
//! a run is bit-identical for any thread count. Streams: time control
//! `(t, POPULATION | i, TimeControl)`, leader `(t, POPULATION, Leader)`; per
//! individual i: behaviour switch and motion vectors `(t, i, Move)`, active
//! partner `j` and DE partners `(t, i, Selection)`, crossover
//! `(t, i, Crossover)`, non-finite re-draws `(t, i, Boundary)`; the logistic
//! sequence `(0, POPULATION, Init)` (one serial stream continued through the
//! replacements); elimination of the e-th individual ever entered
//! `(0, e, Elimination)`.
//!
//! Budget: under an iteration budget, `N(T+1)` evaluations plus the initial
//! replacements ([`PvdeMojs::initial_replacements`] reports them). Under an
//! evaluation budget E the replacements count against E and the run spends
//! exactly E: the executor cuts the batch that would overshoot (the last
//! iteration, or a replacement batch, after which the initialisation ends).
//! With `DeMode::Both`, an iteration costs between N and 2N evaluations; the
//! algorithm declares 2N per iteration so that T can never overrun E, and a
//! run may then end after T iterations with fewer than E evaluations.
//!
//! Extension outside the paper: [`BoundaryMode::Clamp`] replaces the periodic
//! wrap. The wrap is the normative rule and stays the default, but it sends
//! every overshoot past a bound to the far side of the box, which cripples
//! the search when the optimum lies on a bound (ZDT: `x_2..n = 0`); see
//! `tests/zdt1_quality.rs` for the measured effect.
//!
//! Known weakness of the normative selection (reported, not changed): the
//! archive-referenced `H` is ∞ for every point outside the archive's
//! objective range, dominated points included, so most targets of a
//! population that lags behind the archive hold `H = ∞` and can only be
//! replaced by a trial that dominates them. [`SelectionCrowding::DominatedZero`]
//! (outside the spec, off by default) gives archive-dominated points `H = 0`
//! instead; with [`BoundaryMode::Clamp`] it turns ZDT1 at 20,000 evaluations
//! from IGD ≈ 0.06–0.15 into ≈ 0.004 (`tests/zdt1_quality.rs`). Its cost is
//! one scan of the archive per `H` query, `O(|A| M)`.
//!
//! Not implemented (they do not change results, §3.4.7): the paper's batch
//! size (Eq. 15) and CPU-load delay controller (Eq. 16). Lévy flights and
//! opposition jumps are off in PVDE-MOJS (decision 15) and not offered here.

use std::borrow::Cow;

use rand::Rng;

use crate::algorithm::{parameters_of, Algorithm, Context, Step};
use crate::algorithms::grid::{Grid, GridRule};
use crate::algorithms::jellyfish::{invalid, mean_position, time_control, JellyfishConstants};
use crate::algorithms::operators::boundary::{clamp, periodic_wrap};
use crate::algorithms::operators::chaotic::LogisticSequence;
use crate::algorithms::operators::de::{de_rand_1_bin, f_schedule, pick_partners};
use crate::archive::{Archive, Truncation};
use crate::crowding::crowding_distance;
use crate::dominance::{compare, Dominance};
use crate::error::MooError;
use crate::problem::Problem;
use crate::rng::Purpose;
use crate::solution::Solution;

const NAME: &str = "pvde-mojs";

/// Where DE/rand/1/bin sits in the intra-population movement (§3.5
/// decision 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DeMode {
    /// DE/rand/1/bin replaces type-B (active) motion (the normative choice).
    #[default]
    ReplaceActive,
    /// The DE donor is crossed with the active-motion point instead of `P_i`.
    AfterActive,
    /// Active motion and DE trial both evaluated (two evaluations).
    Both,
    /// No DE: pure JS-style active motion (ablation).
    Off,
}

/// How the ocean current's leader `X*` is chosen (§3.5 decision 10).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Leader {
    /// Archive member minimizing the normalised weighted sum plus penalty.
    #[default]
    WeightedSum,
    /// MOJS's hypercube roulette (`P(cell) ∝ 1/n_c`).
    Grid,
    /// Binary tournament on the archive's crowding distance.
    CrowdingTournament,
}

/// Whether `c(t)` is drawn once per iteration or per individual (§3.5
/// decision 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TimeControlMode {
    /// One draw for the whole population (MOJS; the normative choice).
    #[default]
    PerIteration,
    /// A fresh draw per individual (JS).
    PerIndividual,
}

/// How candidates are brought back into the box.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BoundaryMode {
    /// Periodic wrap (JS Eq. 19; the paper's Eq. 17 as read in §3.2) — the
    /// normative rule.
    #[default]
    Periodic,
    /// Clamp to the box (an ablation outside the paper, for problems whose
    /// optimum lies on a bound, e.g. ZDT).
    Clamp,
}

/// Which `H` the Pareto-crowding selection compares.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SelectionCrowding {
    /// The archive-referenced `H` of §3.4.3 (normative).
    #[default]
    Archive,
    /// As `Archive`, but a point that some archive member `≺_c`-dominates gets
    /// `H = 0`: "sparseness" of the front is only credited to points on it.
    /// An ablation outside the spec (see the module docs).
    DominatedZero,
}

/// Parameters of [`PvdeMojs`] (`algorithms.md` §3.3 table).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PvdeMojsParams {
    /// Population size N (≥ 4: DE needs three distinct partners).
    pub population_size: usize,
    /// Archive capacity A_max.
    pub archive_size: usize,
    /// Ocean-current distribution coefficient β, time-control threshold C0,
    /// logistic-map coefficient η.
    #[serde(flatten)]
    pub jellyfish: JellyfishConstants,
    /// Passive-motion coefficient γ (the paper's τ).
    pub gamma: f64,
    /// `F` at iteration 1.
    pub f_start: f64,
    /// `F` at iteration T.
    pub f_end: f64,
    /// Binomial crossover rate CR.
    pub cr: f64,
    /// Attraction factor `e_c` on the ocean current's mean term.
    pub attraction: f64,
    /// Where DE sits.
    pub de_mode: DeMode,
    /// How the leader is chosen.
    pub leader: Leader,
    /// Grid divisions per objective for [`Leader::Grid`].
    pub ngrid: usize,
    /// Weights `b_k` of the weighted-sum leader; `None` = `1/M` each.
    pub weights: Option<Vec<f64>>,
    /// Static penalty `p` on the violation in the weighted-sum leader.
    pub penalty: f64,
    /// Cap on initial replacements; `None` = `10·N`.
    pub init_resample_cap: Option<usize>,
    /// Per-iteration or per-individual time control.
    pub time_control: TimeControlMode,
    /// Boundary handling of every candidate.
    pub boundary: BoundaryMode,
    /// Which `H` the selection rule uses.
    pub selection_crowding: SelectionCrowding,
}

impl Default for PvdeMojsParams {
    fn default() -> Self {
        Self {
            population_size: 100,
            archive_size: 100,
            jellyfish: JellyfishConstants::default(),
            gamma: 0.1,
            f_start: 0.9,
            f_end: 0.1,
            cr: 0.9,
            attraction: 1.0,
            de_mode: DeMode::ReplaceActive,
            leader: Leader::WeightedSum,
            ngrid: 20,
            weights: None,
            penalty: 100.0,
            init_resample_cap: None,
            time_control: TimeControlMode::PerIteration,
            boundary: BoundaryMode::Periodic,
            selection_crowding: SelectionCrowding::Archive,
        }
    }
}

impl PvdeMojsParams {
    /// The replacement cap actually used.
    pub fn resample_cap(&self) -> usize {
        self.init_resample_cap.unwrap_or(10 * self.population_size)
    }

    /// Checks every parameter's range (the weights' length is checked against
    /// the problem by [`Algorithm::validate`]).
    pub fn validate(&self) -> Result<(), MooError> {
        if self.population_size < 4 {
            return Err(MooError::PopulationTooSmall {
                algorithm: NAME.into(),
                needed: 4,
                got: self.population_size,
            });
        }
        if self.archive_size == 0 {
            return Err(invalid(NAME, "archive_size", 0.0, "at least 1"));
        }
        let finite_nonneg = |name: &str, v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(invalid(NAME, name, v, "a finite number >= 0"))
            }
        };
        self.jellyfish.validate(NAME)?;
        finite_nonneg("gamma", self.gamma)?;
        finite_nonneg("attraction", self.attraction)?;
        finite_nonneg("penalty", self.penalty)?;
        for (name, f) in [("f_start", self.f_start), ("f_end", self.f_end)] {
            if !(f > 0.0 && f <= 2.0) {
                return Err(invalid(NAME, name, f, "a DE scale factor in (0, 2]"));
            }
        }
        if !(0.0..=1.0).contains(&self.cr) {
            return Err(invalid(NAME, "cr", self.cr, "a crossover rate in [0, 1]"));
        }
        if self.ngrid == 0 {
            return Err(invalid(NAME, "ngrid", 0.0, "at least 1 division"));
        }
        if let Some(w) = &self.weights {
            if let Some(&bad) = w.iter().find(|v| !(v.is_finite() && **v >= 0.0)) {
                return Err(invalid(NAME, "weights", bad, "finite weights >= 0"));
            }
        }
        Ok(())
    }
}

/// The archive-referenced crowding `H` of `algorithms.md` §3.4.3, built once
/// per iteration from the frozen archive.
///
/// For a query x, `S = A ∪ {x}` with x's own copy removed if x is an archive
/// member (matched by objective vector); `|S| ≤ 2` → ∞; per objective m with
/// range `[lo, hi]` over S: zero range adds 0, `f_m(x)` at or beyond an
/// extreme → ∞, otherwise add `(succ − pred)/(hi − lo)` with `pred`/`succ`
/// the nearest archive values `≤`/`≥ f_m(x)` (other than x's own).
///
/// ```
/// use moo::algorithms::pvde_mojs::ArchiveCrowding;
/// let archive = [[0.0, 4.0], [1.0, 2.0], [4.0, 0.0]];
/// let h = ArchiveCrowding::new(&archive);
/// assert_eq!(h.h(&[0.0, 4.0]), f64::INFINITY);            // an extreme
/// assert_eq!(h.h(&[1.0, 2.0]), 4.0 / 4.0 + 4.0 / 4.0);     // member: neighbours 0 and 4
/// assert_eq!(h.h(&[2.0, 1.0]), 3.0 / 4.0 + 2.0 / 4.0);     // newcomer between 1 and 4
/// ```
#[derive(Debug, Clone)]
pub struct ArchiveCrowding {
    n_obj: usize,
    /// Per objective, the archive's values in ascending order.
    sorted: Vec<Vec<f64>>,
    /// The archive's objective vectors in lexicographic order (membership).
    members: Vec<Vec<f64>>,
}

fn lex_cmp(a: &[f64], b: &[f64]) -> std::cmp::Ordering {
    for (x, y) in a.iter().zip(b) {
        match x.partial_cmp(y) {
            Some(std::cmp::Ordering::Equal) | None => continue,
            Some(o) => return o,
        }
    }
    std::cmp::Ordering::Equal
}

impl ArchiveCrowding {
    /// Sorts the archive's objective vectors once per objective.
    pub fn new<P: AsRef<[f64]>>(archive: &[P]) -> Self {
        let n_obj = archive.first().map_or(0, |p| p.as_ref().len());
        let sorted = (0..n_obj)
            .map(|m| {
                let mut v: Vec<f64> = archive.iter().map(|p| p.as_ref()[m]).collect();
                v.sort_by(f64::total_cmp);
                // -0.0 and 0.0 compare equal under `<`, which the queries use
                v
            })
            .collect();
        let mut members: Vec<Vec<f64>> = archive.iter().map(|p| p.as_ref().to_vec()).collect();
        members.sort_by(|a, b| lex_cmp(a, b));
        Self {
            n_obj,
            sorted,
            members,
        }
    }

    /// Number of archive members.
    pub fn len(&self) -> usize {
        self.members.len()
    }

    /// True when built from an empty archive.
    pub fn is_empty(&self) -> bool {
        self.members.is_empty()
    }

    /// True when an archive member has exactly these objectives.
    pub fn contains(&self, f: &[f64]) -> bool {
        self.members.binary_search_by(|m| lex_cmp(m, f)).is_ok()
    }

    /// `H(x)` for the objective vector `f` of x.
    pub fn h(&self, f: &[f64]) -> f64 {
        debug_assert!(self.members.is_empty() || f.len() == self.n_obj);
        let member = self.contains(f);
        let size = self.members.len() + usize::from(!member);
        if size <= 2 {
            return f64::INFINITY;
        }
        let mut total = 0.0;
        for (vals, &v) in self.sorted.iter().zip(f) {
            let (first, last) = (vals[0], vals[vals.len() - 1]);
            let (lo, hi) = if member {
                (first, last)
            } else {
                (first.min(v), last.max(v))
            };
            if hi == lo {
                continue;
            }
            if v <= lo || v >= hi {
                return f64::INFINITY;
            }
            let below = vals.partition_point(|&a| a < v);
            let upto = vals.partition_point(|&a| a <= v);
            let equal_others = upto - below - usize::from(member);
            let (pred, succ) = if equal_others > 0 {
                (v, v)
            } else {
                (vals[below - 1], vals[upto])
            };
            total += (succ - pred) / (hi - lo);
        }
        total
    }
}

/// The Pareto-crowding rule (paper Eq. 29, `algorithms.md` §3.4.4) given the
/// constrained-dominance relation of the trial to the target and their `H`.
///
/// ```
/// use moo::algorithms::pvde_mojs::crowding_rule;
/// use moo::dominance::Dominance;
/// assert!(crowding_rule(Dominance::Dominates, 0.0, 1.0));
/// assert!(!crowding_rule(Dominance::Dominated, 0.0, 1.0));
/// assert!(!crowding_rule(Dominance::Equal, 0.0, 1.0));
/// assert!(crowding_rule(Dominance::NonDominated, 0.5, f64::INFINITY));
/// assert!(!crowding_rule(Dominance::NonDominated, f64::INFINITY, f64::INFINITY));
/// ```
pub fn crowding_rule(trial_vs_target: Dominance, h_target: f64, h_trial: f64) -> bool {
    match trial_vs_target {
        Dominance::Dominates => true,
        Dominance::Dominated | Dominance::Equal => false,
        Dominance::NonDominated => h_trial > h_target,
    }
}

/// True when the trial `Y` replaces the target `P_i` (Eq. 29, §3.4.4), with
/// `H` computed against the frozen archive.
pub fn takes_trial(target: &Solution, trial: &Solution, crowding: &ArchiveCrowding) -> bool {
    takes_trial_by(target, trial, &|x: &Solution| crowding.h(&x.objectives))
}

/// [`takes_trial`] with any crowding measure `h` (only evaluated for
/// mutually non-dominated pairs).
pub fn takes_trial_by(target: &Solution, trial: &Solution, h: &dyn Fn(&Solution) -> f64) -> bool {
    let relation = compare(trial, target);
    match relation {
        // Identical objective vectors with equal violation are `Equal` (kept
        // by the rule); with different violations one of them dominates.
        Dominance::NonDominated => crowding_rule(relation, h(target), h(trial)),
        other => crowding_rule(other, 0.0, 0.0),
    }
}

/// Index of the weighted-sum leader (§3.4.2) among `members`: minimizes
/// `Σ_k b_k F̂_k + p·L` with `F̂` normalised by the members' own ideal and
/// nadir (zero range → 0); ties → lowest index. `None` for no members.
pub fn weighted_sum_leader(members: &[Solution], weights: &[f64], penalty: f64) -> Option<usize> {
    let first = members.first()?;
    let m = first.objectives.len();
    let mut lo = first.objectives.clone();
    let mut hi = first.objectives.clone();
    for s in members {
        for k in 0..m {
            lo[k] = lo[k].min(s.objectives[k]);
            hi[k] = hi[k].max(s.objectives[k]);
        }
    }
    // A missing weight counts as 0 (the algorithm validates the length).
    let score = |s: &Solution| {
        let mut total = penalty * s.violation;
        for (k, &w) in weights.iter().enumerate().take(m) {
            let range = hi[k] - lo[k];
            if range > 0.0 {
                total += w * (s.objectives[k] - lo[k]) / range;
            }
        }
        total
    };
    let mut best = 0;
    let mut best_score = score(first);
    for (i, s) in members.iter().enumerate().skip(1) {
        let sc = score(s);
        if sc < best_score {
            best = i;
            best_score = sc;
        }
    }
    Some(best)
}

/// What one asked candidate is, so `tell` can apply the right selection.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Slot {
    individual: usize,
}

/// Progress of the constraint-driven initial elimination (§3.3).
#[derive(Debug, Clone)]
struct InitState {
    sequence: Option<LogisticSequence>,
    /// Population slots whose occupant is being (re)placed by the pending batch.
    pending: Vec<usize>,
    /// Individuals that entered the population so far (keys the
    /// elimination streams).
    entered: u64,
    replacements: usize,
    eliminated: usize,
}

/// PVDE-MOJS on the ask/tell executor.
///
/// ```
/// use moo::algorithms::pvde_mojs::{PvdeMojs, PvdeMojsParams};
/// use moo::testing::Schaffer2;
/// use moo::{Executor, Termination};
/// let p = Schaffer2::new(3);
/// let alg = PvdeMojs::new(PvdeMojsParams { population_size: 20, archive_size: 20, ..Default::default() }).unwrap();
/// let r = Executor::new(&p, alg).termination(Termination::MaxIterations(10)).run().unwrap();
/// assert_eq!(r.evaluations, 20 * 11);
/// assert!(r.pareto_set.len() <= 20);
/// ```
#[derive(Debug, Clone)]
pub struct PvdeMojs {
    params: PvdeMojsParams,
    init: InitState,
    population: Vec<Solution>,
    archive: Archive,
    slots: Vec<Slot>,
}

impl PvdeMojs {
    /// A PVDE-MOJS optimizer; rejects invalid parameters.
    pub fn new(params: PvdeMojsParams) -> Result<Self, MooError> {
        params.validate()?;
        let archive = Archive::new(params.archive_size, Truncation::Iterative)?;
        Ok(Self {
            params,
            init: InitState {
                sequence: None,
                pending: Vec::new(),
                entered: 0,
                replacements: 0,
                eliminated: 0,
            },
            population: Vec::new(),
            archive,
            slots: Vec::new(),
        })
    }

    /// The parameters.
    pub fn params(&self) -> &PvdeMojsParams {
        &self.params
    }

    /// The archive.
    pub fn archive(&self) -> &Archive {
        &self.archive
    }

    /// Extra evaluations spent replacing eliminated initial individuals.
    pub fn initial_replacements(&self) -> usize {
        self.init.replacements
    }

    /// Initial individuals eliminated (≥ replacements when the cap stopped
    /// the process).
    pub fn initial_eliminations(&self) -> usize {
        self.init.eliminated
    }

    fn weights(&self, n_obj: usize) -> Vec<f64> {
        self.params
            .weights
            .clone()
            .unwrap_or_else(|| vec![1.0 / n_obj as f64; n_obj])
    }

    fn leader(&self, ctx: &Context<'_>, t: u64) -> Vec<f64> {
        let members = self.archive.members();
        let idx = match self.params.leader {
            Leader::WeightedSum => {
                let w = self.weights(ctx.problem.n_obj());
                weighted_sum_leader(members, &w, self.params.penalty)
            }
            Leader::Grid => Grid::build(members, self.params.ngrid, GridRule::LinspaceEdges)
                .ok()
                .and_then(|g| g.select_leader(&mut ctx.streams.population(t, Purpose::Leader))),
            Leader::CrowdingTournament => {
                let mut rng = ctx.streams.population(t, Purpose::Leader);
                let d = crowding_distance(members);
                let a = rng.random_range(0..members.len());
                let b = rng.random_range(0..members.len());
                Some(if d[b] > d[a] { b } else { a })
            }
        };
        members[idx.unwrap_or(0)].x.clone()
    }

    /// Eliminates entering individuals with probability `k_i/K` and decides
    /// which slots get a replacement next.
    fn eliminate(&mut self, ctx: &Context<'_>, entering: &[usize]) {
        let groups = ctx.problem.n_constraints();
        let mut eliminated = Vec::new();
        for &slot in entering {
            let who = self.init.entered;
            self.init.entered += 1;
            if groups == 0 {
                continue;
            }
            let k = self.population[slot].violated_groups();
            if k == 0 {
                continue;
            }
            let r: f64 = ctx.streams.stream(0, who, Purpose::Elimination).random();
            if r < k as f64 / groups as f64 {
                eliminated.push(slot);
            }
        }
        self.init.eliminated += eliminated.len();
        let room = self.params.resample_cap() - self.init.replacements;
        eliminated.truncate(room);
        self.init.replacements += eliminated.len();
        self.init.pending = eliminated;
    }

    fn finish_init(&mut self) {
        self.archive.insert_all(self.population.iter().cloned());
        self.init.sequence = None;
    }

    /// Active-motion direction point `P_i + r⃗ ⊙ O_p`, towards `P_j` if
    /// `P_j ≺_c P_i`, away otherwise.
    fn active_point<R: Rng>(&self, i: usize, j: usize, rng: &mut R) -> Vec<f64> {
        let towards = compare(&self.population[j], &self.population[i]) == Dominance::Dominates;
        let (xi, xj) = (&self.population[i].x, &self.population[j].x);
        xi.iter()
            .zip(xj)
            .map(|(&a, &b)| {
                let dir = if towards { b - a } else { a - b };
                a + rng.random::<f64>() * dir
            })
            .collect()
    }

    fn de_trial(
        &self,
        ctx: &Context<'_>,
        t: u64,
        i: usize,
        target: &[f64],
        f: f64,
        selection: &mut impl Rng,
    ) -> Vec<f64> {
        let n = self.population.len();
        let [a, b, c] = pick_partners(i, n, selection).expect("validated N >= 4");
        let mut out = vec![0.0; target.len()];
        de_rand_1_bin(
            target,
            &self.population[a].x,
            &self.population[b].x,
            &self.population[c].x,
            f,
            self.params.cr,
            &mut ctx.streams.stream(t, i as u64, Purpose::Crossover),
            &mut out,
        );
        out
    }

    /// The candidates of individual i (one, or two with `DeMode::Both`).
    #[allow(clippy::too_many_arguments)]
    fn candidates(
        &self,
        ctx: &Context<'_>,
        t: usize,
        i: usize,
        c_iteration: f64,
        leader: &[f64],
        mean: &[f64],
        f: f64,
        out: &mut Vec<Vec<f64>>,
    ) -> usize {
        let p = &self.params;
        let bounds = ctx.problem.bounds();
        let t64 = t as u64;
        let who = i as u64;
        let c = match p.time_control {
            TimeControlMode::PerIteration => c_iteration,
            TimeControlMode::PerIndividual => time_control(
                t,
                ctx.max_iterations,
                ctx.streams.stream(t64, who, Purpose::TimeControl).random(),
            ),
        };
        let x = &self.population[i].x;
        let mut rng = ctx.streams.stream(t64, who, Purpose::Move);
        let start = out.len();
        if c >= p.jellyfish.c0 {
            let r: f64 = rng.random();
            let pull = p.jellyfish.beta * r * p.attraction;
            out.push(
                x.iter()
                    .zip(leader)
                    .zip(mean)
                    .map(|((&xd, &ld), &md)| xd + rng.random::<f64>() * (ld - pull * md))
                    .collect(),
            );
        } else if rng.random::<f64>() > 1.0 - c {
            let r: f64 = rng.random();
            out.push(
                x.iter()
                    .zip(bounds.lower().iter().zip(bounds.upper()))
                    .map(|(&xd, (&lo, &hi))| xd + p.gamma * r * (hi - lo))
                    .collect(),
            );
        } else {
            let mut selection = ctx.streams.stream(t64, who, Purpose::Selection);
            let n = self.population.len();
            let partner = |sel: &mut rand_chacha::ChaCha8Rng| {
                let k = sel.random_range(0..n - 1);
                if k >= i {
                    k + 1
                } else {
                    k
                }
            };
            match p.de_mode {
                DeMode::ReplaceActive => {
                    out.push(self.de_trial(ctx, t64, i, x, f, &mut selection));
                }
                DeMode::AfterActive => {
                    let j = partner(&mut selection);
                    let b = self.active_point(i, j, &mut rng);
                    out.push(self.de_trial(ctx, t64, i, &b, f, &mut selection));
                }
                DeMode::Both => {
                    let j = partner(&mut selection);
                    out.push(self.active_point(i, j, &mut rng));
                    out.push(self.de_trial(ctx, t64, i, x, f, &mut selection));
                }
                DeMode::Off => {
                    let j = partner(&mut selection);
                    out.push(self.active_point(i, j, &mut rng));
                }
            }
        }
        let mut boundary = ctx.streams.stream(t64, who, Purpose::Boundary);
        for y in &mut out[start..] {
            match p.boundary {
                BoundaryMode::Periodic => periodic_wrap(y, bounds, &mut boundary),
                BoundaryMode::Clamp => clamp(y, bounds, &mut boundary),
            }
        }
        out.len() - start
    }
}

impl Algorithm for PvdeMojs {
    fn name(&self) -> &str {
        NAME
    }

    fn population_size(&self) -> usize {
        self.params.population_size
    }

    fn evaluations_per_iteration(&self) -> usize {
        match self.params.de_mode {
            DeMode::Both => 2 * self.params.population_size,
            _ => self.params.population_size,
        }
    }

    fn validate(&self, problem: &dyn Problem) -> Result<(), MooError> {
        self.params.validate()?;
        if let Some(w) = &self.params.weights {
            if w.len() != problem.n_obj() {
                return Err(MooError::InvalidParameter {
                    algorithm: NAME.into(),
                    name: "weights".into(),
                    value: format!("{} weights", w.len()),
                    expected: format!(
                        "one weight per objective of `{}` ({})",
                        problem.name(),
                        problem.n_obj()
                    ),
                });
            }
        }
        Ok(())
    }

    fn ask(&mut self, ctx: &Context<'_>) -> Vec<Vec<f64>> {
        let bounds = ctx.problem.bounds();
        if !ctx.initialized {
            let n = self.params.population_size;
            let eta = self.params.jellyfish.eta;
            let seq = self.init.sequence.get_or_insert_with(|| {
                LogisticSequence::new(bounds.len(), eta, ctx.streams.population(0, Purpose::Init))
            });
            if self.population.is_empty() {
                self.init.pending = (0..n).collect();
            }
            return self
                .init
                .pending
                .iter()
                .map(|_| seq.next_point(bounds))
                .collect();
        }
        let t = ctx.iteration + 1;
        let t64 = t as u64;
        let mean = mean_position(&self.population, bounds.len());
        let leader = self.leader(ctx, t64);
        let c = time_control(
            t,
            ctx.max_iterations,
            ctx.streams.population(t64, Purpose::TimeControl).random(),
        );
        let f = f_schedule(
            t,
            ctx.max_iterations,
            self.params.f_start,
            self.params.f_end,
        );
        let mut batch = Vec::with_capacity(self.evaluations_per_iteration());
        self.slots.clear();
        for i in 0..self.population.len() {
            let k = self.candidates(ctx, t, i, c, &leader, &mean, f, &mut batch);
            self.slots
                .extend(std::iter::repeat_n(Slot { individual: i }, k));
        }
        batch
    }

    fn tell(&mut self, ctx: &Context<'_>, evaluated: Vec<Solution>) -> Step {
        if !ctx.initialized {
            let mut entering = std::mem::take(&mut self.init.pending);
            // A short batch means the evaluation budget is spent (the
            // executor cuts the batch that would overshoot): the slots told
            // enter, the others keep their (eliminated) individual, and the
            // initialisation ends here.
            let budget_spent = evaluated.len() < entering.len();
            entering.truncate(evaluated.len());
            if self.population.is_empty() {
                self.population = evaluated;
            } else {
                for (&slot, s) in entering.iter().zip(evaluated) {
                    self.population[slot] = s;
                }
            }
            if budget_spent {
                self.init.entered += entering.len() as u64;
                self.finish_init();
                return Step::Complete;
            }
            self.eliminate(ctx, &entering);
            if self.init.pending.is_empty() {
                self.finish_init();
                return Step::Complete;
            }
            return Step::Partial;
        }
        let crowding = ArchiveCrowding::new(self.archive.members());
        let members = self.archive.members();
        let h = |x: &Solution| match self.params.selection_crowding {
            SelectionCrowding::Archive => crowding.h(&x.objectives),
            SelectionCrowding::DominatedZero => {
                if members
                    .iter()
                    .any(|a| compare(a, x) == Dominance::Dominates)
                {
                    0.0
                } else {
                    crowding.h(&x.objectives)
                }
            }
        };
        // The winner of each individual so far (an index into `evaluated`):
        // with `DeMode::Both` the DE trial meets the winner of the active
        // candidate's selection, i.e. the selections apply in order.
        let mut winner: Vec<Option<usize>> = vec![None; self.population.len()];
        for (k, (slot, trial)) in self.slots.iter().zip(&evaluated).enumerate() {
            let i = slot.individual;
            let target = winner[i].map_or(&self.population[i], |j| &evaluated[j]);
            if takes_trial_by(target, trial, &h) {
                winner[i] = Some(k);
            }
        }
        for (i, chosen) in winner.into_iter().enumerate() {
            if let Some(k) = chosen {
                self.population[i] = evaluated[k].clone();
            }
        }
        self.archive.insert_all(evaluated);
        Step::Complete
    }

    fn population(&self) -> &[Solution] {
        &self.population
    }

    fn pareto_set(&self) -> Cow<'_, [Solution]> {
        Cow::Borrowed(self.archive.members())
    }

    fn parameters(&self) -> serde_json::Value {
        /// The parameters and how many initial members the constraint-driven
        /// elimination replaced in this run.
        #[derive(serde::Serialize)]
        struct Report<'a> {
            #[serde(flatten)]
            params: &'a PvdeMojsParams,
            initial_replacements: usize,
        }
        parameters_of(&Report {
            params: &self.params,
            initial_replacements: self.init.replacements,
        })
    }
}
