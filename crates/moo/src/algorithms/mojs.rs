//! Multi-Objective Jellyfish Search (MOJS) as Chou & Truong define it —
//! "Multiobjective optimization inspired by behavior of jellyfish for solving
//! structural design problems", *Chaos, Solitons & Fractals* 135:109738
//! (2020) — following `algorithms.md` §2 (equation numbers are those of the
//! authors' code comments), plus the "tuned MOJS" baseline of Zeng, Luo, Liu
//! (2025) §4.4 as reconstructed in `algorithms.md` §2.1.
//!
//! State: the candidate positions `POS`, the **elite population** `ELI`
//! (per-individual memory, initialised to the logistic-map initial
//! population, [`logistic_init`](crate::algorithms::operators::chaotic::logistic_init)) and the archive `A` (size `Nr`, = N by
//! default as in the authors' demo) with its hypercube grid.
//!
//! Per iteration `t = 1..T`:
//! 1. leader `X*` (Eq. 16): one per iteration, roulette over the occupied
//!    hypercubes of `A` with `P(c) ∝ 1/n_c` ([`Grid::select_leader`], MOJS's
//!    linspace-edge rule, `ngrid` = 20 as in PlatEMO);
//! 2. time control (Eq. 15) `c = |(1 − t/T)(2r − 1)|`, one draw per iteration;
//! 3. moves, all from `ELI` (`L⃗` = Mantegna Lévy vector, β_L = 1.5, scale
//!    0.01, [`Levy`]):
//!    - `c ≥ C0` ocean current (Eqs. 19–20):
//!      `POS_i = ELI_i + L⃗ ⊙ (X* − β e_c r⃗ ⊙ μ)`, `μ = mean(ELI)`;
//!    - else per individual, `r < 1 − c` → type B (Eqs. 22, 24): `j ≠ i`,
//!      `step = ELI_i − ELI_j`, reversed if `ELI_j ≺_c ELI_i`,
//!      `POS_i = X* + r⃗ ⊙ step`;
//!    - otherwise type A (Eq. 21): `POS_i = X* + L⃗ ⊙ (ELI_i − X*)`;
//! 4. opposition-based jumping (Eq. 26): with probability `t/T` (one draw)
//!    the whole `POS` becomes `lb + ub − POS` ([`opposite_point`]);
//! 5. boundary: one draw per iteration, periodic wrap or clamp with
//!    probability 0.5 each;
//! 6. (tuned variant only) Coello mutation, see below;
//! 7. evaluate; elite update: `POS_i ≺_c ELI_i` replaces, `ELI_i ≺_c POS_i`
//!    keeps, otherwise replace with probability 0.5;
//! 8. archive `A ← ND_c(A ∪ ELI)` (only the elite population is offered),
//!    one-shot crowding truncation to `Nr` (Eq. 18) via the shared
//!    [`Archive`].
//!
//! Choices and deviations (all from `algorithms.md` §2):
//! - constraints use constrained domination `≺_c` everywhere (§0) instead of
//!   the demo's penalty `f + 100·max g`;
//! - the author-code quirks q1–q5 are **not** reproduced: every single elite
//!   improvement counts (q1), dominance is exact for any set size (q2), a lone
//!   archive member is never overwritten (q3), `ngrid` = 20 (q4); type-B
//!   ties (`ELI_j` not dominating) go "away" as in the code (q5 is the
//!   documented rule, so kept);
//! - the crowding distance is the shared one (zero-range objective
//!   contributes 0) instead of the code's NaN → ∞ (q6);
//! - the archive is seeded with `ND_c` of the initial elite population.
//!
//! # Tuned MOJS (§2.1)
//! [`MojsParams::tuned`] sets the attraction factor `e_c = 0.5` (it multiplies
//! the mean term of the ocean current, where the 2025 paper's Eq. 19 puts it)
//! and the mutation rate `μ_m = 0.15`, read as the Coello/Yarpiz MOPSO
//! mutation applied after the boundary step: with probability
//! `p(t) = (1 − (t−1)/(T−1))^{1/μ_m}` one uniformly chosen coordinate is
//! redrawn uniformly in `[x_d − p(t)Δ_d, x_d + p(t)Δ_d] ∩ [lb_d, ub_d]`, no
//! extra evaluation. [`MojsParams::untuned`] (the default) has `e_c = 1` and no
//! mutation.
//!
//! Randomness: leader `(t, POPULATION, Leader)`, time control
//! `(t, POPULATION, TimeControl)`, opposition coin `(t, POPULATION,
//! Opposition)`, boundary-mode coin `(t, POPULATION, Boundary)`; per
//! individual i: moves `(t, i, Move)`, partner `(t, i, Selection)`, non-finite
//! re-draws `(t, i, Boundary)`, mutation `(t, i, Mutation)`, elite coin
//! `(t, i, Replacement)`; initial logistic sequence `(0, POPULATION, Init)`.

use std::borrow::Cow;

use rand::Rng;

use crate::algorithm::{parameters_of, Algorithm, Context, Step};
use crate::algorithms::grid::{Grid, GridRule};
use crate::algorithms::jellyfish::{invalid, mean_position, time_control, JellyfishConstants};
use crate::algorithms::operators::boundary::{clamp, periodic_wrap};
use crate::algorithms::operators::levy::Levy;
use crate::algorithms::operators::mutation::{coello_mutation, mojs_mutation_probability};
use crate::archive::{Archive, Truncation};
use crate::dominance::{compare, Dominance};
use crate::error::MooError;
use crate::problem::{Bounds, Problem};
use crate::rng::Purpose;
use crate::solution::Solution;

const NAME: &str = "mojs";

/// Opposition-based jumping of one point (MOJS Eq. 26): `x ← lb + ub − x`.
///
/// ```
/// use moo::algorithms::mojs::opposite_point;
/// use moo::Bounds;
/// let b = Bounds::new(vec![0.0, -1.0], vec![1.0, 3.0]).unwrap();
/// let mut x = vec![0.25, 0.0];
/// opposite_point(&mut x, &b);
/// assert_eq!(x, vec![0.75, 2.0]);
/// ```
pub fn opposite_point(x: &mut [f64], bounds: &Bounds) {
    for ((v, &lo), &hi) in x.iter_mut().zip(bounds.lower()).zip(bounds.upper()) {
        *v = lo + hi - *v;
    }
}

/// Parameters of [`Mojs`] (`algorithms.md` §2 table and §2.1).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MojsParams {
    /// Population size Np (≥ 2: type-B motion needs a partner `j ≠ i`).
    pub population_size: usize,
    /// Archive size Nr; `None` means `Nr = Np` (the authors' demo).
    pub archive_size: Option<usize>,
    /// Hypercube divisions per objective (PlatEMO's 20; the demo's `nVar` is
    /// quirk q4).
    pub ngrid: usize,
    /// Ocean-current distribution coefficient β (3), time-control threshold
    /// C0 (0.5), logistic-map coefficient η (4).
    #[serde(flatten)]
    pub jellyfish: JellyfishConstants,
    /// Lévy stability index β_L (1.5).
    pub levy_beta: f64,
    /// Lévy step scale (0.01).
    pub levy_scale: f64,
    /// Attraction control factor `e_c` on the ocean current's mean term
    /// (1 = Chou & Truong; 0.5 = tuned, §2.1).
    pub attraction: f64,
    /// Coello-mutation rate `μ_m` (`None` = Chou & Truong, no mutation;
    /// 0.15 = tuned, §2.1).
    pub mutation_rate: Option<f64>,
}

impl Default for MojsParams {
    fn default() -> Self {
        Self::untuned()
    }
}

impl MojsParams {
    /// MOJS exactly as Chou & Truong define it (§2): `e_c = 1`, no mutation.
    pub fn untuned() -> Self {
        Self {
            population_size: 100,
            archive_size: None,
            ngrid: 20,
            jellyfish: JellyfishConstants::default(),
            levy_beta: 1.5,
            levy_scale: 0.01,
            attraction: 1.0,
            mutation_rate: None,
        }
    }

    /// The 2025 paper's grid-tuned MOJS baseline (§2.1): `e_c = 0.5`, Coello
    /// mutation with rate 0.15.
    pub fn tuned() -> Self {
        Self {
            attraction: 0.5,
            mutation_rate: Some(0.15),
            ..Self::untuned()
        }
    }

    /// The archive capacity Nr.
    pub fn archive_capacity(&self) -> usize {
        self.archive_size.unwrap_or(self.population_size)
    }

    /// Checks every parameter's range.
    pub fn validate(&self) -> Result<(), MooError> {
        if self.population_size < 2 {
            return Err(MooError::PopulationTooSmall {
                algorithm: NAME.into(),
                needed: 2,
                got: self.population_size,
            });
        }
        if self.archive_capacity() == 0 {
            return Err(invalid(NAME, "archive_size", 0.0, "at least 1"));
        }
        if self.ngrid == 0 {
            return Err(invalid(NAME, "ngrid", 0.0, "at least 1 division"));
        }
        self.jellyfish.validate(NAME)?;
        Levy::new(self.levy_beta, self.levy_scale).map_err(|e| match e {
            MooError::InvalidParameter {
                name,
                value,
                expected,
                ..
            } => MooError::InvalidParameter {
                algorithm: NAME.into(),
                name: format!("levy_{name}"),
                value,
                expected,
            },
            other => other,
        })?;
        if !(self.attraction.is_finite() && self.attraction >= 0.0) {
            return Err(invalid(
                NAME,
                "attraction",
                self.attraction,
                "a finite number >= 0",
            ));
        }
        if let Some(rate) = self.mutation_rate {
            if !(rate > 0.0 && rate <= 1.0) {
                return Err(invalid(NAME, "mutation_rate", rate, "a rate in (0, 1]"));
            }
        }
        Ok(())
    }
}

/// MOJS on the ask/tell executor.
///
/// ```
/// use moo::algorithms::mojs::{Mojs, MojsParams};
/// use moo::testing::Schaffer2;
/// use moo::{Executor, Termination};
/// let p = Schaffer2::new(2);
/// let alg = Mojs::new(MojsParams { population_size: 20, ..MojsParams::untuned() }).unwrap();
/// let r = Executor::new(&p, alg).termination(Termination::MaxIterations(10)).run().unwrap();
/// assert!(!r.pareto_set.is_empty() && r.pareto_set.len() <= 20);
/// ```
#[derive(Debug, Clone)]
pub struct Mojs {
    params: MojsParams,
    levy: Levy,
    elite: Vec<Solution>,
    archive: Archive,
}

impl Mojs {
    /// A MOJS optimizer; rejects invalid parameters.
    pub fn new(params: MojsParams) -> Result<Self, MooError> {
        params.validate()?;
        let levy = Levy::new(params.levy_beta, params.levy_scale)?;
        let archive = Archive::new(params.archive_capacity(), Truncation::OneShot)?;
        Ok(Self {
            params,
            levy,
            elite: Vec::new(),
            archive,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &MojsParams {
        &self.params
    }

    /// The archive.
    pub fn archive(&self) -> &Archive {
        &self.archive
    }

    fn leader(&self, ctx: &Context<'_>, t: u64) -> Vec<f64> {
        let members = self.archive.members();
        let grid = Grid::build(members, self.params.ngrid, GridRule::LinspaceEdges)
            .expect("archive objectives are finite and ngrid >= 1");
        let idx = grid
            .select_leader(&mut ctx.streams.population(t, Purpose::Leader))
            .unwrap_or(0);
        members[idx].x.clone()
    }

    #[allow(clippy::too_many_arguments)]
    fn candidate(
        &self,
        ctx: &Context<'_>,
        t: u64,
        i: usize,
        c: f64,
        leader: &[f64],
        mean: &[f64],
    ) -> Vec<f64> {
        let p = &self.params;
        let eli = &self.elite[i].x;
        let mut rng = ctx.streams.stream(t, i as u64, Purpose::Move);
        if c >= p.jellyfish.c0 {
            let pull = p.jellyfish.beta * p.attraction;
            return eli
                .iter()
                .zip(leader)
                .zip(mean)
                .map(|((&e, &l), &m)| {
                    let step = self.levy.step(&mut rng);
                    let r: f64 = rng.random();
                    e + step * (l - pull * r * m)
                })
                .collect();
        }
        if rng.random::<f64>() < 1.0 - c {
            let n = self.elite.len();
            let k = ctx
                .streams
                .stream(t, i as u64, Purpose::Selection)
                .random_range(0..n - 1);
            let j = if k >= i { k + 1 } else { k };
            let towards = compare(&self.elite[j], &self.elite[i]) == Dominance::Dominates;
            let ej = &self.elite[j].x;
            eli.iter()
                .zip(ej)
                .zip(leader)
                .map(|((&e, &f), &l)| {
                    let step = if towards { f - e } else { e - f };
                    l + rng.random::<f64>() * step
                })
                .collect()
        } else {
            eli.iter()
                .zip(leader)
                .map(|(&e, &l)| l + self.levy.step(&mut rng) * (e - l))
                .collect()
        }
    }
}

impl Algorithm for Mojs {
    fn name(&self) -> &str {
        if self.params.mutation_rate.is_some() || self.params.attraction != 1.0 {
            "mojs-tuned"
        } else {
            NAME
        }
    }

    fn population_size(&self) -> usize {
        self.params.population_size
    }

    fn validate(&self, _problem: &dyn Problem) -> Result<(), MooError> {
        self.params.validate()
    }

    fn ask(&mut self, ctx: &Context<'_>) -> Vec<Vec<f64>> {
        let bounds = ctx.problem.bounds();
        if !ctx.initialized {
            return self
                .params
                .jellyfish
                .chaotic_population(self.params.population_size, ctx);
        }
        let t = ctx.iteration + 1;
        let t64 = t as u64;
        let t_max = ctx.max_iterations.max(1);
        let leader = self.leader(ctx, t64);
        let r_tc: f64 = ctx.streams.population(t64, Purpose::TimeControl).random();
        let c = time_control(t, t_max, r_tc);
        let mean = mean_position(&self.elite, bounds.len());
        let mut batch: Vec<Vec<f64>> = (0..self.elite.len())
            .map(|i| self.candidate(ctx, t64, i, c, &leader, &mean))
            .collect();
        let jump: f64 = ctx.streams.population(t64, Purpose::Opposition).random();
        if jump < t as f64 / t_max as f64 {
            for x in &mut batch {
                opposite_point(x, bounds);
            }
        }
        let wrap = ctx
            .streams
            .population(t64, Purpose::Boundary)
            .random::<f64>()
            < 0.5;
        for (i, x) in batch.iter_mut().enumerate() {
            let mut rng = ctx.streams.stream(t64, i as u64, Purpose::Boundary);
            if wrap {
                periodic_wrap(x, bounds, &mut rng);
            } else {
                clamp(x, bounds, &mut rng);
            }
        }
        if let Some(rate) = self.params.mutation_rate {
            mutate_batch(ctx, t, rate, &mut batch);
        }
        batch
    }

    fn tell(&mut self, ctx: &Context<'_>, evaluated: Vec<Solution>) -> Step {
        if !ctx.initialized {
            self.elite = evaluated;
            self.archive.insert_all(self.elite.iter().cloned());
            return Step::Complete;
        }
        let t = (ctx.iteration + 1) as u64;
        for (i, candidate) in evaluated.into_iter().enumerate() {
            let replace = match compare(&candidate, &self.elite[i]) {
                Dominance::Dominates => true,
                Dominance::Dominated => false,
                Dominance::Equal | Dominance::NonDominated => {
                    ctx.streams
                        .stream(t, i as u64, Purpose::Replacement)
                        .random::<f64>()
                        < 0.5
                }
            };
            if replace {
                self.elite[i] = candidate;
            }
        }
        self.archive.insert_all(self.elite.iter().cloned());
        Step::Complete
    }

    fn population(&self) -> &[Solution] {
        &self.elite
    }

    fn pareto_set(&self) -> Cow<'_, [Solution]> {
        Cow::Borrowed(self.archive.members())
    }

    fn parameters(&self) -> serde_json::Value {
        parameters_of(&self.params)
    }
}

/// The tuned variant's Coello mutation (§2.1): each candidate, with
/// probability `p(t) = (1 − (t−1)/(T−1))^{1/μ_m}`, gets one coordinate
/// re-drawn in the shrinking window around it, from its own stream.
fn mutate_batch(ctx: &Context<'_>, t: usize, rate: f64, batch: &mut [Vec<f64>]) {
    let p = mojs_mutation_probability(t, ctx.max_iterations, rate);
    let bounds = ctx.problem.bounds();
    for (i, x) in batch.iter_mut().enumerate() {
        let mut rng = ctx.streams.stream(t as u64, i as u64, Purpose::Mutation);
        coello_mutation(x, bounds, p, &mut rng);
    }
}
