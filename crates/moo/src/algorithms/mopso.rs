//! MOPSO: multi-objective particle swarm optimization with an external
//! repository and an adaptive hypercube grid (Coello, Pulido, Lechuga,
//! "Handling multiple objectives with particle swarm optimization", IEEE
//! TEVC 8(3):256–279, 2004), exactly as `algorithms.md` §4 fixes it.
//!
//! Per run (`t = 0..T−1` for the schedule; random streams use the 1-based
//! main-loop iteration, iteration 0 being the initialisation):
//!
//! 1. Uniform positions, `v = 0`, `pbest = x`; evaluate;
//!    `REP = ND_c(swarm)`; build the grid (ndiv divisions, [`GridRule::Floor`]).
//! 2. Each particle i draws its own leader `h` by the grid roulette
//!    (`P(cell) ∝ 1/n_cell`, uniform member; [`Grid::select_leader`]) —
//!    per particle, as in Coello 2004 (MOJS draws one per iteration).
//! 3. `v ← W v + c1 r⃗1 ⊙ (pbest − x) + c2 r⃗2 ⊙ (REP_h − x)`, optionally
//!    clamped to `±fraction·(ub − lb)` (off for UF; 0.5 on the UAV spherical
//!    encoding, SPSO-style); `x ← x + v`.
//! 4. Coello mutation ([`coello_mutation`]) with
//!    `p(t) = (1 − t/T)^{5/r_mut}` (r_mut = 0.5), before evaluation, no
//!    acceptance test. Yarpiz's variant (evaluate the mutant separately and
//!    accept it if it dominates) costs extra evaluations per iteration and
//!    is **not** offered: the engine's iteration has a fixed batch.
//! 5. Boundary: clamp to the box and reverse that velocity component
//!    ([`clamp_and_reverse`]).
//! 6. Evaluate; `REP ← ND_c(REP ∪ swarm)` (via [`Archive`], which also drops
//!    exact objective duplicates — `algorithms.md` §3.4.5, so a particle
//!    parked on a repository point cannot fill the repository with copies);
//!    rebuild the grid from the repository's bounds; while `|REP| > cap`,
//!    delete a uniform member of a most-crowded cell (ties uniform),
//!    decrementing its count ([`Grid::prune_most_crowded`]).
//! 7. pbest: new `≺_c` pbest → replace; pbest `≺_c` new → keep; otherwise
//!    (mutually non-dominated or equal) replace with probability 0.5.
//!
//! Defaults are the 2025 paper's tuned values (W = 0.6, c1 = c2 = 1.2) with
//! Coello's N = 100, repository 100, 30 divisions and r_mut = 0.5;
//! [`MopsoParams::coello2004`] gives Coello's W = 0.4, c1 = c2 = 1. The grid
//! is rebuilt every iteration from the repository (the spec treats this as
//! equivalent to PAES's re-grid-on-escape; Yarpiz's 10 % inflation is
//! available as [`MopsoParams::grid_inflation`], off by default). With M = 5 and 30 divisions nearly every member has its own
//! cell and the roulette degenerates to uniform; `ndiv = 10` (PlatEMO's
//! default) is the sensitivity setting the spec asks to report for the UAV
//! problem.
//!
//! Randomness: particle i uses `stream(k, i, Leader)`, `stream(k, i, Move)`,
//! `stream(k, i, Mutation)` and `stream(k, i, Replacement)` in main-loop
//! iteration k, so its candidate never depends on another particle's draws;
//! the repository deletion uses `population(k, Archive)`; initial positions
//! `stream(0, i, Init)`.
//!
//! ```
//! use moo::algorithms::mopso::{Mopso, MopsoParams};
//! use moo::testing::Schaffer2;
//! use moo::{Executor, Termination};
//! let params = MopsoParams { swarm_size: 20, repository_size: 20, ..MopsoParams::default() };
//! let r = Executor::new(&Schaffer2::new(2), Mopso::new(params))
//!     .seed(1)
//!     .termination(Termination::MaxIterations(20))
//!     .run()
//!     .unwrap();
//! assert!(!r.pareto_set.is_empty() && r.pareto_set.len() <= 20);
//! ```

use std::borrow::Cow;

use rand::Rng;

use crate::algorithm::{parameters_of, Algorithm, Context, Step};
use crate::algorithms::grid::{Grid, GridRule};
use crate::algorithms::operators::genetic::uniform_population;
use crate::algorithms::operators::mutation::{coello_mutation, mopso_mutation_probability};
use crate::archive::{Archive, Truncation};
use crate::dominance::{compare, Dominance};
use crate::error::MooError;
use crate::problem::{Bounds, Problem};
use crate::rng::Purpose;
use crate::solution::Solution;

const NAME: &str = "mopso";

/// MOPSO parameters (`algorithms.md` §4 table).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MopsoParams {
    /// Swarm size N (≥ 2).
    pub swarm_size: usize,
    /// Repository capacity (≥ 1).
    pub repository_size: usize,
    /// Grid divisions per objective (≥ 1).
    pub ndiv: usize,
    /// Cell index rule of the grid ([`GridRule::Floor`] is MOPSO's).
    pub grid_rule: GridRule,
    /// Widening of the grid's box by this fraction of the range on each
    /// side (0 = PlatEMO/Coello; Yarpiz uses 0.1). Finite, ≥ 0.
    pub grid_inflation: f64,
    /// Inertia weight W (finite, ≥ 0).
    pub inertia: f64,
    /// Cognitive coefficient c1 (finite, ≥ 0).
    pub c1: f64,
    /// Social coefficient c2 (finite, ≥ 0).
    pub c2: f64,
    /// Mutation rate r_mut of `p(t) = (1 − t/T)^{5/r_mut}`; `None` disables
    /// the mutation (PlatEMO's 2002-style MOPSO). Must be finite and > 0.
    pub mutation_rate: Option<f64>,
    /// Velocity clamp as a fraction of each variable's range,
    /// `|v_d| ≤ fraction·(ub_d − lb_d)`; `None` = no clamp (UF problems).
    pub velocity_clamp: Option<f64>,
}

impl Default for MopsoParams {
    /// The 2025 paper's tuned MOPSO: N = 100, repository 100, 30 divisions,
    /// W = 0.6, c1 = c2 = 1.2, r_mut = 0.5, no velocity clamp.
    fn default() -> Self {
        Self {
            swarm_size: 100,
            repository_size: 100,
            ndiv: 30,
            grid_rule: GridRule::Floor,
            grid_inflation: 0.0,
            inertia: 0.6,
            c1: 1.2,
            c2: 1.2,
            mutation_rate: Some(0.5),
            velocity_clamp: None,
        }
    }
}

impl MopsoParams {
    /// Coello, Pulido & Lechuga 2004: W = 0.4, c1 = c2 = 1 (the rest as the
    /// default).
    pub fn coello2004() -> Self {
        Self {
            inertia: 0.4,
            c1: 1.0,
            c2: 1.0,
            ..Self::default()
        }
    }

    /// Checks every parameter; the error names the parameter and the range.
    pub fn validate(&self) -> Result<(), MooError> {
        if self.swarm_size < 2 {
            return Err(MooError::PopulationTooSmall {
                algorithm: NAME.into(),
                needed: 2,
                got: self.swarm_size,
            });
        }
        let invalid = |name: &str, value: String, expected: &str| MooError::InvalidParameter {
            algorithm: NAME.into(),
            name: name.into(),
            value,
            expected: expected.into(),
        };
        if self.repository_size == 0 {
            return Err(invalid("repository_size", "0".into(), "at least 1"));
        }
        if self.ndiv == 0 {
            return Err(invalid("ndiv", "0".into(), "at least 1 division"));
        }
        for (name, v) in [
            ("inertia", self.inertia),
            ("c1", self.c1),
            ("c2", self.c2),
            ("grid_inflation", self.grid_inflation),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(invalid(name, v.to_string(), "a finite number >= 0"));
            }
        }
        if let Some(r) = self.mutation_rate {
            if !(r.is_finite() && r > 0.0) {
                return Err(invalid(
                    "mutation_rate",
                    r.to_string(),
                    "a finite number > 0 (or no mutation)",
                ));
            }
        }
        if let Some(f) = self.velocity_clamp {
            if !(f.is_finite() && f > 0.0) {
                return Err(invalid(
                    "velocity_clamp",
                    f.to_string(),
                    "a finite fraction of the range > 0 (or no clamp)",
                ));
            }
        }
        Ok(())
    }
}

/// Clamps `x` into the box and reverses the velocity component of every
/// coordinate that had left it (`algorithms.md` §4 step 5). A non-finite
/// coordinate (only an overflowing velocity can make one) is put at the
/// box centre with zero velocity. Returns how many coordinates were out.
///
/// ```
/// use moo::algorithms::mopso::clamp_and_reverse;
/// use moo::Bounds;
/// let b = Bounds::uniform(3, 0.0, 1.0).unwrap();
/// let (mut x, mut v) = (vec![1.3, 0.5, -0.2], vec![0.4, 0.1, -0.3]);
/// assert_eq!(clamp_and_reverse(&mut x, &mut v, &b), 2);
/// assert_eq!(x, vec![1.0, 0.5, 0.0]);
/// assert_eq!(v, vec![-0.4, 0.1, 0.3]);
/// ```
pub fn clamp_and_reverse(x: &mut [f64], v: &mut [f64], bounds: &Bounds) -> usize {
    let mut out = 0;
    for d in 0..x.len() {
        let (lb, ub) = (bounds.lower()[d], bounds.upper()[d]);
        if !x[d].is_finite() {
            x[d] = 0.5 * (lb + ub);
            v[d] = 0.0;
            out += 1;
        } else if x[d] < lb {
            x[d] = lb;
            v[d] = -v[d];
            out += 1;
        } else if x[d] > ub {
            x[d] = ub;
            v[d] = -v[d];
            out += 1;
        }
    }
    out
}

/// The MOPSO optimizer (see the module documentation).
#[derive(Debug, Clone)]
pub struct Mopso {
    params: MopsoParams,
    swarm: Vec<Solution>,
    velocities: Vec<Vec<f64>>,
    pbest: Vec<Solution>,
    repository: Vec<Solution>,
    grid: Option<Grid>,
}

impl Mopso {
    /// A MOPSO with the given parameters (checked by
    /// [`Algorithm::validate`] before the run).
    pub fn new(params: MopsoParams) -> Self {
        Self {
            params,
            swarm: Vec::new(),
            velocities: Vec::new(),
            pbest: Vec::new(),
            repository: Vec::new(),
            grid: None,
        }
    }

    /// The parameters.
    pub fn params(&self) -> &MopsoParams {
        &self.params
    }

    /// Current velocities, one per particle (empty before initialisation).
    pub fn velocities(&self) -> &[Vec<f64>] {
        &self.velocities
    }

    /// Personal bests, one per particle.
    pub fn personal_bests(&self) -> &[Solution] {
        &self.pbest
    }

    /// The repository (the run's Pareto-set approximation).
    pub fn repository(&self) -> &[Solution] {
        &self.repository
    }

    fn build_grid(&self, members: &[Solution]) -> Result<Grid, MooError> {
        let p = &self.params;
        Grid::build_inflated(members, p.ndiv, p.grid_rule, p.grid_inflation)
    }

    /// `REP ← ND_c(REP ∪ candidates)`, then grid deletion down to the
    /// capacity; rebuilds the grid for the next leader roulette.
    fn update_repository(&mut self, candidates: &[Solution], ctx: &Context<'_>, iteration: u64) {
        // An archive without capacity limit: it only merges, deduplicates
        // and filters by ≺_c; the capacity is enforced by the grid below.
        let mut merged =
            Archive::new(usize::MAX, Truncation::OneShot).expect("a non-zero capacity is valid");
        merged.insert_all(std::mem::take(&mut self.repository));
        merged.insert_all(candidates.iter().cloned());
        let mut members = merged.into_members();
        let mut grid = self
            .build_grid(&members)
            .expect("validated ndiv and inflation; solutions hold finite objectives of one length");
        if members.len() > self.params.repository_size {
            let mut rng = ctx.streams.population(iteration, Purpose::Archive);
            let removed = grid.prune_most_crowded(self.params.repository_size, &mut rng);
            let mut keep = vec![true; members.len()];
            for i in removed {
                keep[i] = false;
            }
            let mut flags = keep.into_iter();
            members.retain(|_| flags.next().unwrap_or(true));
            grid = self.build_grid(&members).expect(
                "validated ndiv and inflation; solutions hold finite objectives of one length",
            );
        }
        self.repository = members;
        self.grid = Some(grid);
    }

    /// One particle's move (§4 steps 2–5); returns the new position and
    /// stores the new velocity.
    fn move_particle(&mut self, i: usize, ctx: &Context<'_>, iteration: u64) -> Vec<f64> {
        let bounds = ctx.problem.bounds();
        let streams = ctx.streams;
        let leader_index = {
            let grid = self.grid.as_ref().expect("grid is built at initialisation");
            let mut rng = streams.stream(iteration, i as u64, Purpose::Leader);
            grid.select_leader(&mut rng)
                .expect("the repository of a non-empty swarm is non-empty")
        };
        let leader = &self.repository[leader_index].x;
        let pbest = &self.pbest[i].x;
        let mut x = self.swarm[i].x.clone();
        let v = &mut self.velocities[i];
        let mut rng = streams.stream(iteration, i as u64, Purpose::Move);
        let p = &self.params;
        for d in 0..x.len() {
            let r1: f64 = rng.random();
            let r2: f64 = rng.random();
            let mut vd =
                p.inertia * v[d] + p.c1 * r1 * (pbest[d] - x[d]) + p.c2 * r2 * (leader[d] - x[d]);
            if let Some(fraction) = p.velocity_clamp {
                let vmax = fraction * bounds.width(d);
                vd = vd.clamp(-vmax, vmax);
            }
            v[d] = vd;
            x[d] += vd;
        }
        if let Some(rate) = p.mutation_rate {
            let prob = mopso_mutation_probability(ctx.iteration, ctx.max_iterations, rate);
            let mut rng = streams.stream(iteration, i as u64, Purpose::Mutation);
            coello_mutation(&mut x, bounds, prob, &mut rng);
        }
        clamp_and_reverse(&mut x, v, bounds);
        x
    }
}

impl Algorithm for Mopso {
    fn name(&self) -> &str {
        NAME
    }

    fn population_size(&self) -> usize {
        self.params.swarm_size
    }

    fn validate(&self, _problem: &dyn Problem) -> Result<(), MooError> {
        self.params.validate()
    }

    fn ask(&mut self, ctx: &Context<'_>) -> Vec<Vec<f64>> {
        let bounds = ctx.problem.bounds();
        if !ctx.initialized {
            return uniform_population(&ctx.streams, bounds, self.params.swarm_size);
        }
        let iteration = ctx.iteration as u64 + 1;
        (0..self.params.swarm_size)
            .map(|i| self.move_particle(i, ctx, iteration))
            .collect()
    }

    fn tell(&mut self, ctx: &Context<'_>, evaluated: Vec<Solution>) -> Step {
        if !ctx.initialized {
            self.velocities = vec![vec![0.0; ctx.problem.n_var()]; evaluated.len()];
            self.pbest = evaluated.clone();
            self.update_repository(&evaluated, ctx, 0);
            self.swarm = evaluated;
            return Step::Complete;
        }
        let iteration = ctx.iteration as u64 + 1;
        self.update_repository(&evaluated, ctx, iteration);
        for (i, new) in evaluated.iter().enumerate() {
            let replace = match compare(new, &self.pbest[i]) {
                Dominance::Dominates => true,
                Dominance::Dominated => false,
                Dominance::Equal | Dominance::NonDominated => {
                    let mut rng = ctx
                        .streams
                        .stream(iteration, i as u64, Purpose::Replacement);
                    rng.random::<f64>() < 0.5
                }
            };
            if replace {
                self.pbest[i] = new.clone();
            }
        }
        // The last batch of an exact evaluation budget may be a prefix of the
        // swarm: the particles not evaluated keep their last evaluated state.
        for (i, new) in evaluated.into_iter().enumerate() {
            self.swarm[i] = new;
        }
        Step::Complete
    }

    fn population(&self) -> &[Solution] {
        &self.swarm
    }

    fn pareto_set(&self) -> Cow<'_, [Solution]> {
        Cow::Borrowed(&self.repository)
    }

    fn parameters(&self) -> serde_json::Value {
        parameters_of(&self.params)
    }
}
