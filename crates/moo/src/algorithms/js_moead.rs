//! `js-moead`, firepath's flagship (issue 13 item 3): the jellyfish family
//! inside the MOEA/D-DRA frame ([`moead`](crate::algorithms::moead):
//! Tchebycheff subproblems, neighbourhood mating with δ = 0.9, at most nr
//! replacements per child, dynamic resource allocation, one child at a time),
//! with each child made by one operator of a pool chosen by the
//! fitness-rate-rank multi-armed bandit FRRMAB (Li, Fialho, Kwong & Zhang,
//! "Adaptive operator selection with bandits for a multiobjective
//! evolutionary algorithm based on decomposition", IEEE TEVC 18(1):114–130,
//! 2014 — which improved MOEA/D-DRA on UF).
//!
//! The pool (x = the subproblem's solution, a, b, … distinct partners from
//! the mating pool, `F = 0.5`, `K ∈ U(0,1)`, `r⃗` per coordinate):
//! - DE/rand/1: `x + F(a − b)`;
//! - DE/rand/2: `x + F(a − b) + F(c − d)`;
//! - DE/current-to-rand/1: `x + K(a − x) + F(b − c)`;
//! - jellyfish ocean current (JS Eqs. 9–11, `algorithms.md` §1) towards the
//!   mating pool's best on this subproblem's Tchebycheff value:
//!   `x + r⃗ ⊙ (x* − β r μ)`, `β = 3`, μ the pool's mean;
//! - jellyfish passive motion (JS Eq. 12) `x + γ r⃗ (ub − lb)`, `γ = 0.1`,
//!   here with `r⃗ ∈ U(−1, 1)` per coordinate (a symmetric local step; JS's
//!   scalar `r ∈ [0, 1)` only moves up);
//! - jellyfish active motion (JS Eqs. 13–16): towards a partner that is
//!   better on this subproblem, away from one that is worse, `x + r⃗ ⊙ dir`;
//! - SBX (Deb & Agrawal 1995; η = 20, per-variable probability 0.5) with one
//!   partner, first child — added because measurements showed it (see below).
//!
//! Every child is then clamped into the box and gets polynomial mutation
//! (η = 5, p = 1/n).
//!
//! FRRMAB: a sliding window of the last W = 0.5·N (operator, FIR) pairs,
//! FIR = Σ over replaced solutions of `(g_old − g_new)/g_old`; the reward of
//! an operator is its FIR sum in the window, ranked (decay D = 1) and
//! normalised to FRR; an operator absent from the window is chosen first
//! (uniformly among such), otherwise the largest
//! `FRR_k + C √(2 ln Σn / n_k)` with C = 0.5 (the paper's W and D; its
//! C = 5 is the ablation `js-moead-c5`).
//!
//! **Design changed by measurement** (issue 13 allows it; `docs/results.md`,
//! section "Decomposition"; sweep: `examples/js_moead_tune.rs`, on tuning
//! seeds 101–120 / 101–103, not the campaigns' seeds). The settings depend
//! on the population size N, which the catalogue takes from the evaluation
//! budget (N = 100 at the paper budget, 600 / 1000 at 300,000 evaluations):
//! - N < 300: T = nr = 0.3·N (every neighbour the child improves is
//!   replaced, up to 0.3·N), δ = 0.8, DRA — a greedy frame for short runs;
//! - N ≥ 300 ([`LargePopulation::REPORT`]): the CEC 2009 report's
//!   T = 0.1·N, nr = 0.01·N, δ = 0.9, DRA — the greedy frame was too greedy
//!   for 300,000 evaluations;
//! - at every N: polynomial mutation η = 5 (not 20), FRRMAB C = 0.5 (not the
//!   paper's 5: more exploitation of the best operator), SBX in the pool.
//!
//! Ablations in the catalogue (each one choice changed): `js-moead-v1` (the
//! previous design: T = nr = 0.2·N, δ = 0.9, η = 20, C = 5 at every N),
//! `js-moead-fixed` (no large-N switch), `js-moead-report` (the report's
//! frame at every N), `js-moead-t20` (T = nr = 0.2·N at small N),
//! `js-moead-delta9` (δ = 0.9 at small N), `js-moead-eta20` (η = 20),
//! `js-moead-c5` (C = 5), `js-moead-uniform` (no bandit: uniform choice),
//! `js-moead-de` (DE operators only), `js-moead-nodra` (no DRA),
//! `js-moead-nosbx` (the pool, no SBX).

use std::collections::VecDeque;

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use crate::algorithm::parameters_of;
use crate::algorithms::moead::{tchebycheff, Mating, Moead, MoeadParams, Reproduction};
use crate::algorithms::operators::boundary::uniform_in;
use crate::algorithms::operators::mutation::polynomial_mutation;
use crate::algorithms::operators::sbx::sbx;
use crate::error::MooError;

/// One variation operator of the pool.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Operator {
    /// `x + F(a − b)`.
    DeRand1,
    /// `x + F(a − b) + F(c − d)`.
    DeRand2,
    /// `x + K(a − x) + F(b − c)`.
    DeCurrentToRand1,
    /// Ocean current towards the mating pool's best.
    OceanCurrent,
    /// Passive motion (local step).
    Passive,
    /// Active motion relative to a partner.
    Active,
    /// Deb's SBX (η = 20, per-variable probability 0.5) with one partner,
    /// first child.
    Sbx,
}

impl Operator {
    /// The whole pool.
    pub const ALL: [Operator; 7] = [
        Operator::DeRand1,
        Operator::DeRand2,
        Operator::DeCurrentToRand1,
        Operator::OceanCurrent,
        Operator::Passive,
        Operator::Active,
        Operator::Sbx,
    ];
    /// The pool without SBX (ablation: the original pool).
    pub const NO_SBX: [Operator; 6] = [
        Operator::DeRand1,
        Operator::DeRand2,
        Operator::DeCurrentToRand1,
        Operator::OceanCurrent,
        Operator::Passive,
        Operator::Active,
    ];
    /// The DE operators only (ablation).
    pub const DE: [Operator; 3] = [
        Operator::DeRand1,
        Operator::DeRand2,
        Operator::DeCurrentToRand1,
    ];

    /// Name for manifests.
    pub fn name(self) -> &'static str {
        match self {
            Operator::DeRand1 => "de-rand-1",
            Operator::DeRand2 => "de-rand-2",
            Operator::DeCurrentToRand1 => "de-current-to-rand-1",
            Operator::OceanCurrent => "js-ocean-current",
            Operator::Passive => "js-passive",
            Operator::Active => "js-active",
            Operator::Sbx => "sbx",
        }
    }
}

/// How an operator is picked per child.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Selection {
    /// FRRMAB (Li et al. 2014).
    Frrmab,
    /// Uniformly at random (ablation).
    Uniform,
}

/// The settings `js-moead` switches to at large populations (the catalogue
/// takes N from the evaluation budget: N = 100 at the paper budget, 600 / 1000
/// at 300,000 evaluations, so this is a budget rule): at N ≥ `threshold` they
/// replace the frame's fractions, δ and DRA (an explicit
/// `neighbourhood_size` / `max_replacements` is kept).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct LargePopulation {
    /// Smallest N that gets these settings.
    pub threshold: usize,
    /// T / N.
    pub neighbourhood_fraction: f64,
    /// nr / N.
    pub replacement_fraction: f64,
    /// δ.
    pub neighbourhood_probability: f64,
    /// DRA on.
    pub dra: bool,
}

impl LargePopulation {
    /// The CEC 2009 report's frame (T = 0.1·N, nr = 0.01·N, δ = 0.9, DRA)
    /// from N = 300 on.
    pub const REPORT: LargePopulation = LargePopulation {
        threshold: 300,
        neighbourhood_fraction: 0.1,
        replacement_fraction: 0.01,
        neighbourhood_probability: 0.9,
        dra: true,
    };
}

impl JsMoeadParams {
    /// The previous default design (kept as the ablation `js-moead-v1`):
    /// T = nr = 0.2·N, δ = 0.9, polynomial mutation η = 20, FRRMAB C = 5 at
    /// every N.
    pub fn v1() -> JsMoeadParams {
        JsMoeadParams {
            frame: MoeadParams {
                neighbourhood_fraction: 0.2,
                replacement_fraction: 0.2,
                ..MoeadParams::dra()
            },
            large_population: None,
            eta_m: 20.0,
            c: 5.0,
            ..JsMoeadParams::default()
        }
    }

    /// These parameters with the large-population settings applied when N
    /// reaches their threshold (what [`js_moead`] runs).
    pub fn resolved(&self) -> JsMoeadParams {
        let mut out = self.clone();
        if let Some(l) = self.large_population {
            if self.frame.population_size >= l.threshold {
                out.frame.neighbourhood_fraction = l.neighbourhood_fraction;
                out.frame.replacement_fraction = l.replacement_fraction;
                out.frame.neighbourhood_probability = l.neighbourhood_probability;
                out.frame.dra = l.dra;
            }
        }
        out
    }
}

/// Parameters of `js-moead`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct JsMoeadParams {
    /// The MOEA/D frame (DRA on by default).
    pub frame: MoeadParams,
    /// Settings for large N ([`JsMoeadParams::resolved`]; `None`: the
    /// same settings at every N).
    pub large_population: Option<LargePopulation>,
    /// The operator pool.
    pub operators: Vec<Operator>,
    /// Operator selection.
    pub selection: Selection,
    /// DE scale factor F.
    pub f: f64,
    /// Ocean-current β.
    pub beta: f64,
    /// Passive-motion γ.
    pub gamma: f64,
    /// Polynomial mutation η.
    pub eta_m: f64,
    /// Polynomial mutation's per-variable probability is `mutation_scale / n`.
    pub mutation_scale: f64,
    /// FRRMAB scaling factor C.
    pub c: f64,
    /// FRRMAB decay D.
    pub decay: f64,
    /// FRRMAB window as a fraction of N.
    pub window_fraction: f64,
}

impl Default for JsMoeadParams {
    fn default() -> Self {
        Self {
            frame: MoeadParams {
                neighbourhood_fraction: 0.3,
                replacement_fraction: 0.3,
                neighbourhood_probability: 0.8,
                ..MoeadParams::dra()
            },
            large_population: Some(LargePopulation::REPORT),
            operators: Operator::ALL.to_vec(),
            selection: Selection::Frrmab,
            f: 0.5,
            beta: 3.0,
            gamma: 0.1,
            eta_m: 5.0,
            mutation_scale: 1.0,
            c: 0.5,
            decay: 1.0,
            window_fraction: 0.5,
        }
    }
}

/// Builds `js-moead` (or an ablation) under `name`.
pub fn js_moead(name: &str, params: JsMoeadParams) -> Result<Moead, MooError> {
    let invalid = |param: &str, value: String, expected: &str| MooError::InvalidParameter {
        algorithm: name.into(),
        name: param.into(),
        value,
        expected: expected.into(),
    };
    if params.operators.is_empty() {
        return Err(invalid("operators", "[]".into(), "at least one operator"));
    }
    for (param, v) in [
        ("F", params.f),
        ("beta", params.beta),
        ("gamma", params.gamma),
        ("C", params.c),
        ("window_fraction", params.window_fraction),
        ("mutation_scale", params.mutation_scale),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(invalid(param, v.to_string(), "a finite number > 0"));
        }
    }
    if !(params.decay.is_finite() && params.decay > 0.0 && params.decay <= 1.0) {
        return Err(invalid("D", params.decay.to_string(), "0 < D <= 1"));
    }
    if !(params.eta_m.is_finite() && params.eta_m >= 0.0) {
        return Err(invalid(
            "eta_m",
            params.eta_m.to_string(),
            "a finite number >= 0",
        ));
    }
    if let Some(l) = params.large_population {
        for (param, v) in [
            (
                "large_population.neighbourhood_fraction",
                l.neighbourhood_fraction,
            ),
            (
                "large_population.replacement_fraction",
                l.replacement_fraction,
            ),
        ] {
            if !(v.is_finite() && v > 0.0 && v < 1.0) {
                return Err(invalid(param, v.to_string(), "a fraction in (0, 1)"));
            }
        }
        if !(0.0..=1.0).contains(&l.neighbourhood_probability) {
            return Err(invalid(
                "large_population.delta",
                l.neighbourhood_probability.to_string(),
                "a probability in [0, 1]",
            ));
        }
    }
    let params = params.resolved();
    if params.frame.population_size < 6 {
        return Err(MooError::PopulationTooSmall {
            algorithm: name.into(),
            needed: 6,
            got: params.frame.population_size,
        });
    }
    let window =
        ((params.window_fraction * params.frame.population_size as f64).round() as usize).max(1);
    let reproduction = Pool {
        window: VecDeque::with_capacity(window),
        window_size: window,
        last: None,
        params: params.clone(),
    };
    Moead::with_reproduction(name, params.frame, Box::new(reproduction))
}

/// The operator pool with its bandit.
#[derive(Debug, Clone)]
struct Pool {
    params: JsMoeadParams,
    window: VecDeque<(usize, f64)>,
    window_size: usize,
    last: Option<usize>,
}

impl Pool {
    fn choose(&self, rng: &mut ChaCha8Rng) -> usize {
        let k = self.params.operators.len();
        if self.params.selection == Selection::Uniform || k == 1 {
            return rng.random_range(0..k);
        }
        let mut count = vec![0usize; k];
        let mut reward = vec![0.0f64; k];
        for &(op, fir) in &self.window {
            count[op] += 1;
            reward[op] += fir;
        }
        let unused: Vec<usize> = (0..k).filter(|&op| count[op] == 0).collect();
        if !unused.is_empty() {
            return unused[rng.random_range(0..unused.len())];
        }
        // Rank by reward (descending, ties by index), decay D^rank.
        let mut order: Vec<usize> = (0..k).collect();
        order.sort_by(|&a, &b| reward[b].total_cmp(&reward[a]).then(a.cmp(&b)));
        let mut decayed = vec![0.0; k];
        for (rank, &op) in order.iter().enumerate() {
            decayed[op] = self.params.decay.powi(rank as i32) * reward[op];
        }
        let total: f64 = decayed.iter().sum();
        let n_total: usize = count.iter().sum();
        let mut best = 0;
        let mut best_value = f64::NEG_INFINITY;
        for op in 0..k {
            let frr = if total > 0.0 {
                decayed[op] / total
            } else {
                0.0
            };
            let value =
                frr + self.params.c * (2.0 * (n_total as f64).ln() / count[op] as f64).sqrt();
            if value > best_value {
                best_value = value;
                best = op;
            }
        }
        best
    }
}

impl Reproduction for Pool {
    fn parameters(&self) -> serde_json::Value {
        /// The operator pool's settings (the frame's are the MOEA/D report's).
        #[derive(serde::Serialize)]
        struct Report<'a> {
            large_population: Option<LargePopulation>,
            operators: &'a [Operator],
            selection: Selection,
            #[serde(rename = "F")]
            f: f64,
            beta: f64,
            gamma: f64,
            eta_m: f64,
            mutation_scale: f64,
            #[serde(rename = "C")]
            c: f64,
            #[serde(rename = "D")]
            decay: f64,
            window: usize,
        }
        let p = &self.params;
        parameters_of(&Report {
            large_population: p.large_population,
            operators: &p.operators,
            selection: p.selection,
            f: p.f,
            beta: p.beta,
            gamma: p.gamma,
            eta_m: p.eta_m,
            mutation_scale: p.mutation_scale,
            c: p.c,
            decay: p.decay,
            window: self.window_size,
        })
    }

    fn offspring(&mut self, mate: &Mating<'_>, rng: &mut ChaCha8Rng) -> Vec<f64> {
        let slot = self.choose(rng);
        self.last = Some(slot);
        let pop = mate.population;
        let x = &pop[mate.subproblem].x;
        let n = x.len();
        let f = self.params.f;
        let bounds = mate.bounds;
        let mut y: Vec<f64> = match self.params.operators[slot] {
            Operator::DeRand1 => {
                let p = mate.partners(2, rng);
                let (a, b) = (&pop[p[0]].x, &pop[p[1]].x);
                (0..n).map(|d| x[d] + f * (a[d] - b[d])).collect()
            }
            Operator::DeRand2 => {
                let p = mate.partners(4, rng);
                let (a, b, c, e) = (&pop[p[0]].x, &pop[p[1]].x, &pop[p[2]].x, &pop[p[3]].x);
                (0..n)
                    .map(|d| x[d] + f * (a[d] - b[d]) + f * (c[d] - e[d]))
                    .collect()
            }
            Operator::DeCurrentToRand1 => {
                let p = mate.partners(3, rng);
                let (a, b, c) = (&pop[p[0]].x, &pop[p[1]].x, &pop[p[2]].x);
                let k: f64 = rng.random();
                (0..n)
                    .map(|d| x[d] + k * (a[d] - x[d]) + f * (b[d] - c[d]))
                    .collect()
            }
            Operator::OceanCurrent => {
                let lambda = &mate.weights[mate.subproblem];
                let best = *mate
                    .pool
                    .iter()
                    .min_by(|&&a, &&b| {
                        tchebycheff(&pop[a].objectives, lambda, mate.ideal)
                            .total_cmp(&tchebycheff(&pop[b].objectives, lambda, mate.ideal))
                            .then(a.cmp(&b))
                    })
                    .unwrap_or(&mate.subproblem);
                let mut mean = vec![0.0; n];
                for &j in mate.pool {
                    for (m, v) in mean.iter_mut().zip(&pop[j].x) {
                        *m += v;
                    }
                }
                let len = mate.pool.len().max(1) as f64;
                let r: f64 = rng.random();
                let star = &pop[best].x;
                (0..n)
                    .map(|d| {
                        let trend = star[d] - self.params.beta * r * mean[d] / len;
                        x[d] + rng.random::<f64>() * trend
                    })
                    .collect()
            }
            Operator::Passive => (0..n)
                .map(|d| {
                    let r = 2.0 * rng.random::<f64>() - 1.0;
                    x[d] + self.params.gamma * r * bounds.width(d)
                })
                .collect(),
            Operator::Sbx => {
                let j = mate.partners(1, rng)[0];
                sbx(x, &pop[j].x, bounds, 20.0, 0.5, rng).0
            }
            Operator::Active => {
                let j = mate.partners(1, rng)[0];
                let better = mate.scalar(j) < mate.scalar(mate.subproblem);
                let other = &pop[j].x;
                (0..n)
                    .map(|d| {
                        let dir = if better {
                            other[d] - x[d]
                        } else {
                            x[d] - other[d]
                        };
                        x[d] + rng.random::<f64>() * dir
                    })
                    .collect()
            }
        };
        for (d, v) in y.iter_mut().enumerate() {
            let (lo, hi) = (bounds.lower()[d], bounds.upper()[d]);
            *v = if v.is_finite() {
                v.clamp(lo, hi)
            } else {
                uniform_in(lo, hi, rng)
            };
        }
        let pm = (self.params.mutation_scale / n as f64).min(1.0);
        polynomial_mutation(&mut y, bounds, self.params.eta_m, pm, rng);
        y
    }

    fn feedback(&mut self, improvement: f64) {
        if let Some(op) = self.last.take() {
            if self.window.len() == self.window_size {
                self.window.pop_front();
            }
            self.window.push_back((op, improvement));
        }
    }
}
