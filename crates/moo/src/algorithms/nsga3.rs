//! NSGA-III (Deb & Jain, "An evolutionary many-objective optimization
//! algorithm using reference-point-based nondominated sorting approach,
//! Part I", IEEE TEVC 18(4):577–601, 2014) with the constraint handling of
//! Part II (Jain & Deb, IEEE TEVC 18(4):602–622, 2014). Section numbers below
//! are those of Part I.
//!
//! Per generation (issue 13, item 2; conventions of `algorithms.md` §0):
//! 1. **Mating (Part II §III):** each parent is the winner of a binary
//!    tournament between two distinct members drawn uniformly: a feasible
//!    member beats an infeasible one, of two infeasible members the smaller
//!    violation wins, and two feasible members are a fair coin. For an
//!    unconstrained problem this is Part I's random mating selection.
//! 2. **Variation:** bounded SBX ([`sbx`], `η_c = 30`, crossover
//!    probability 1, per-variable probability 0.5) and bounded polynomial
//!    mutation ([`polynomial_mutation`], `η_m = 20`, `p_m = 1/D`) — Part I
//!    Table II. An odd N drops the very last child: N evaluations per
//!    generation.
//! 3. **Survival (§IV):** `R = P ∪ Q` ranked by constrained domination
//!    ([`crate::sorting::rank`] with the violations: feasible fronts first,
//!    then one front per violation value); whole fronts enter `S_t` until
//!    `|S_t| ≥ N`. If the last front `F_l` does not fit, the members of
//!    `S_t` are normalised ([`normalize`], §IV-C), associated with the
//!    reference directions ([`associate`], §IV-D) and `F_l` is thinned by
//!    niche-preserving selection ([`niching`], §IV-E, Algorithm 4).
//!
//! **Normalisation (§IV-C, [`normalize`]).** Ideal point `z*`: the minimum
//! of each objective over every feasible member seen so far
//! (`∪_{τ≤t} S_τ`; the feasible members of `S_t` only while none has been
//! seen). Extreme point of axis i: the member of `S_t` minimising the
//! achievement scalarising function `ASF(x, wⁱ) = max_j f'_j(x)/wⁱ_j`
//! (`f' = f − z*`, `wⁱ = eᵢ` with 10⁻⁶ elsewhere). The M extreme points span
//! a hyperplane whose axis intercepts `a_i` normalise `f^n_i = f'_i / a_i`.
//! Fallbacks when the hyperplane is degenerate (singular system — e.g. two
//! axes share an extreme point — a residual above 10⁻⁹, or an intercept
//! that is not finite or ≤ 10⁻⁶): `a_i` is the largest `f'_i` of the first
//! front (the nadir estimate); an `a_i` still ≤ 10⁻⁶ takes the largest
//! `f'_i` over `S_t` (the worst point), and one still ≤ 10⁻⁶ (all members
//! equal in that objective) is 1. Part I does not spell the degenerate case
//! out; this fallback (worst of the first front, then worst of the
//! population) is the one of pymoo's NSGA-III survival (`get_nadir_point`,
//! read at `anyoptimization/pymoo:pymoo/algorithms/moo/nsga3.py`). In a constrained run the
//! extreme points and the nadir/worst fallbacks are taken from the feasible
//! members of `S_t` when there are any (infeasible members are still
//! normalised with them and niched).
//!
//! **Reference directions ([`reference_directions`]).** Das & Dennis's
//! simplex-lattice ("Normal-boundary intersection", SIAM J. Optim. 8(3),
//! 1998): all `w ≥ 0` with `Σ w = 1` and every `w_i` a multiple of `1/p`,
//! `H = C(p+M−1, M−1)` points. [`Divisions::Auto`] picks the lattice from N
//! so that `H ≤ N`:
//! - M < 5: one layer, the largest p with `H ≤ N` (M = 3, N = 100: p = 12,
//!   H = 91 — Part I's 91/92; M = 2, N = 100: p = 99, H = 100);
//! - M ≥ 5: two layers (§V, "for higher-dimensional problems"): a boundary
//!   layer `p₁` and an inner layer `p₂ ≤ p₁` shrunk towards the centroid,
//!   `w = (1 − τ)/M + τ·w'` with `τ = ½`, choosing the pair with the largest
//!   `H₁ + H₂ ≤ N` (ties: larger p₁). **The 5-objective UAV problem with
//!   N = 100 gets p₁ = 4 (70 directions) + p₂ = 2 (15), H = 85;** N = 40 gets
//!   (3, 1), 35 + 5 = 40. (Part I runs M = 5 with one layer p = 6, H = 210,
//!   N = 212; [`Divisions::Layers`] reproduces that when N is chosen so.)
//!
//! **How N relates to H.** Any N ≥ M works. Part I sets N to the smallest
//! multiple of four ≥ H; here N is the user's and the directions adapt (H ≤ N
//! with [`Divisions::Auto`]). When H < N a niche holds several members
//! (Algorithm 4 hands out the surplus one per least-crowded niche), when
//! explicit [`Divisions::Layers`] give H > N some niches stay empty — both are
//! what Algorithm 4 does for `K ≠ H`.
//!
//! [`Algorithm::pareto_set`] is the population's rank-0 members.
//!
//! Randomness: offspring pair k of generation g draws its tournaments from
//! `stream(g, k, Selection)` and its crossover from `stream(g, k, Crossover)`;
//! child j is mutated from `stream(g, j, Mutation)`; the niching draws of
//! generation g come from `population(g, TieBreak)`; initial individual i
//! from `stream(0, i, Init)`. Nothing depends on evaluation order or threads.
//!
//! ```
//! use moo::algorithms::nsga3::{Nsga3, Nsga3Params};
//! use moo::testing::Schaffer2;
//! use moo::{Executor, Termination};
//! let params = Nsga3Params { population_size: 20, ..Nsga3Params::default() };
//! let r = Executor::new(&Schaffer2::new(2), Nsga3::new(params))
//!     .seed(1)
//!     .termination(Termination::MaxEvaluations(410))
//!     .run()
//!     .unwrap();
//! assert_eq!(r.population.len(), 20);
//! assert_eq!(r.evaluations, 410);
//! ```

use std::borrow::Cow;

use rand::Rng;

use crate::algorithm::{parameters_of, Algorithm, Context, Step};
use crate::algorithms::operators::genetic::{uniform_population, GeneticVariation};
use crate::error::MooError;
use crate::problem::Problem;
use crate::rng::Purpose;
use crate::solution::Solution;
use crate::sorting::{fronts, rank};

const NAME: &str = "nsga3";

/// Weight of the non-axis objectives in the extreme-point ASF (§IV-C).
pub const ASF_EPSILON: f64 = 1e-6;

/// Intercepts at or below this are degenerate (pymoo's threshold).
pub const MIN_INTERCEPT: f64 = 1e-6;

/// Shrink factor τ of the inner layer of two-layer directions (§V).
pub const INNER_LAYER_SHRINK: f64 = 0.5;

/// Most reference directions an explicit lattice may generate.
pub const MAX_DIRECTIONS: usize = 100_000;

/// Which simplex lattice gives the reference directions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Divisions {
    /// Chosen from N and M (module documentation): one layer for M < 5,
    /// two for M ≥ 5, as many directions as fit in N.
    #[default]
    Auto,
    /// `outer` divisions on the boundary layer and `inner` on the shrunk
    /// inner layer (`inner = 0`: one layer only).
    Layers {
        /// Boundary-layer divisions p₁ (≥ 1).
        outer: usize,
        /// Inner-layer divisions p₂ (0 = no inner layer).
        inner: usize,
    },
}

/// NSGA-III parameters.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Nsga3Params {
    /// Population size N (≥ 2 and ≥ M).
    pub population_size: usize,
    /// Reference-direction lattice.
    pub divisions: Divisions,
    /// Probability that a parent pair is recombined (in [0, 1]; 1).
    pub crossover_probability: f64,
    /// SBX distribution index `η_c` (finite, ≥ 0; 30 in Part I).
    pub crossover_eta: f64,
    /// SBX per-variable probability (in [0, 1]; 0.5).
    pub crossover_variable_probability: f64,
    /// Polynomial-mutation distribution index `η_m` (finite, ≥ 0; 20).
    pub mutation_eta: f64,
    /// Per-variable mutation probability in [0, 1]; `None` = `1/D`.
    pub mutation_probability: Option<f64>,
}

impl Default for Nsga3Params {
    /// Part I Table II: N = 100, SBX `p_c = 1`, `η_c = 30`, polynomial
    /// mutation `p_m = 1/D`, `η_m = 20`; automatic directions.
    fn default() -> Self {
        Self {
            population_size: 100,
            divisions: Divisions::Auto,
            crossover_probability: 1.0,
            crossover_eta: 30.0,
            crossover_variable_probability: 0.5,
            mutation_eta: 20.0,
            mutation_probability: None,
        }
    }
}

impl Nsga3Params {
    /// The SBX and polynomial-mutation settings of the generation step.
    pub fn variation(&self) -> GeneticVariation {
        GeneticVariation {
            crossover_probability: self.crossover_probability,
            crossover_eta: self.crossover_eta,
            crossover_variable_probability: self.crossover_variable_probability,
            mutation_eta: self.mutation_eta,
            mutation_probability: self.mutation_probability,
        }
    }

    /// Checks every parameter for an `n_obj`-objective problem; the error
    /// names the parameter and the range.
    pub fn validate(&self, n_obj: usize) -> Result<(), MooError> {
        let needed = n_obj.max(2);
        if self.population_size < needed {
            return Err(MooError::PopulationTooSmall {
                algorithm: NAME.into(),
                needed,
                got: self.population_size,
            });
        }
        let invalid = |name: &str, value: String, expected: &str| MooError::InvalidParameter {
            algorithm: NAME.into(),
            name: name.into(),
            value,
            expected: expected.into(),
        };
        self.variation().validate(NAME)?;
        if let Divisions::Layers { outer, inner } = self.divisions {
            if outer == 0 {
                return Err(invalid(
                    "divisions.outer",
                    "0".into(),
                    "at least 1 division on the boundary layer",
                ));
            }
            let h = lattice_size(n_obj, outer).saturating_add(if inner > 0 {
                lattice_size(n_obj, inner)
            } else {
                0
            });
            if h > MAX_DIRECTIONS {
                return Err(invalid(
                    "divisions",
                    format!("({outer}, {inner}) = {h} directions for {n_obj} objectives"),
                    &format!("at most {MAX_DIRECTIONS} reference directions"),
                ));
            }
        }
        Ok(())
    }
}

/// `C(p + M − 1, M − 1)`: the size of the simplex lattice with p divisions
/// in M objectives (saturating at `usize::MAX`).
///
/// ```
/// use moo::algorithms::nsga3::lattice_size;
/// assert_eq!(lattice_size(3, 12), 91);
/// assert_eq!(lattice_size(5, 4), 70);
/// assert_eq!(lattice_size(2, 99), 100);
/// ```
pub fn lattice_size(n_obj: usize, divisions: usize) -> usize {
    if n_obj == 0 {
        return 0;
    }
    let k = (n_obj - 1).min(divisions);
    let n = divisions + n_obj - 1;
    let mut c: u128 = 1;
    for i in 0..k {
        c = c * (n - i) as u128 / (i + 1) as u128;
        if c > usize::MAX as u128 {
            return usize::MAX;
        }
    }
    c as usize
}

/// The Das–Dennis lattice: every `w ≥ 0` with `Σ w = 1` whose components
/// are multiples of `1/p`, in lexicographically decreasing order of
/// `(w_1, w_2, …)`.
pub fn das_dennis(n_obj: usize, divisions: usize) -> Vec<Vec<f64>> {
    let mut out = Vec::with_capacity(lattice_size(n_obj, divisions).min(MAX_DIRECTIONS));
    if n_obj == 0 {
        return out;
    }
    let mut current = vec![0usize; n_obj];
    fn fill(m: usize, left: usize, p: usize, current: &mut Vec<usize>, out: &mut Vec<Vec<f64>>) {
        let last = current.len() - 1;
        if m == last {
            current[m] = left;
            out.push(current.iter().map(|&c| c as f64 / p as f64).collect());
            return;
        }
        for v in (0..=left).rev() {
            current[m] = v;
            fill(m + 1, left - v, p, current, out);
        }
    }
    if divisions == 0 {
        out.push(vec![1.0 / n_obj as f64; n_obj]);
        return out;
    }
    fill(0, divisions, divisions, &mut current, &mut out);
    out
}

/// The `(p₁, p₂)` [`Divisions::Auto`] picks for N and M (`p₂ = 0`: one layer).
///
/// ```
/// use moo::algorithms::nsga3::auto_divisions;
/// assert_eq!(auto_divisions(3, 100), (12, 0));
/// assert_eq!(auto_divisions(5, 100), (4, 2)); // 70 + 15 = 85
/// assert_eq!(auto_divisions(5, 40), (3, 1)); // 35 + 5 = 40
/// ```
pub fn auto_divisions(n_obj: usize, population: usize) -> (usize, usize) {
    if n_obj <= 1 {
        return (1, 0);
    }
    let mut p1 = 1;
    while lattice_size(n_obj, p1 + 1) <= population {
        p1 += 1;
    }
    if n_obj < 5 {
        return (p1, 0);
    }
    // Two layers: the largest H₁ + H₂ ≤ N with 1 ≤ p₂ ≤ p₁ (ties: larger p₁).
    let mut best = (p1, 0, lattice_size(n_obj, p1));
    for outer in (1..=p1).rev() {
        let h1 = lattice_size(n_obj, outer);
        for inner in (1..=outer).rev() {
            let h = h1.saturating_add(lattice_size(n_obj, inner));
            if h <= population && h > best.2 {
                best = (outer, inner, h);
            }
        }
    }
    (best.0, best.1)
}

/// The reference directions for `divisions`, N and M (module documentation).
///
/// ```
/// use moo::algorithms::nsga3::{reference_directions, Divisions};
/// let w = reference_directions(Divisions::Auto, 5, 100);
/// assert_eq!(w.len(), 85);
/// assert!(w.iter().all(|v| (v.iter().sum::<f64>() - 1.0).abs() < 1e-12));
/// ```
pub fn reference_directions(
    divisions: Divisions,
    n_obj: usize,
    population: usize,
) -> Vec<Vec<f64>> {
    let (outer, inner) = match divisions {
        Divisions::Auto => auto_divisions(n_obj, population),
        Divisions::Layers { outer, inner } => (outer, inner),
    };
    let mut w = das_dennis(n_obj, outer);
    if inner > 0 {
        let centre = (1.0 - INNER_LAYER_SHRINK) / n_obj as f64;
        w.extend(das_dennis(n_obj, inner).into_iter().map(|v| {
            v.into_iter()
                .map(|x| centre + INNER_LAYER_SHRINK * x)
                .collect::<Vec<f64>>()
        }));
    }
    w
}

/// `ASF(f', wⁱ) = max_j f'_j / wⁱ_j` with `wⁱ = eᵢ` and [`ASF_EPSILON`]
/// elsewhere (§IV-C, Eq. 4).
pub fn asf(translated: &[f64], axis: usize) -> f64 {
    translated
        .iter()
        .enumerate()
        .map(|(j, &v)| if j == axis { v } else { v / ASF_EPSILON })
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The result of [`normalize`].
#[derive(Debug, Clone, PartialEq)]
pub struct Normalization {
    /// The ideal point `z*` used for the translation.
    pub ideal: Vec<f64>,
    /// Index (into the points) of the extreme point of each axis.
    pub extremes: Vec<usize>,
    /// The intercepts `a_i` (after any fallback).
    pub intercepts: Vec<f64>,
    /// True when the hyperplane was degenerate and the nadir/worst fallback
    /// gave the intercepts.
    pub degenerate: bool,
}

impl Normalization {
    /// `f^n = (f − z*) / a`.
    pub fn apply(&self, f: &[f64]) -> Vec<f64> {
        f.iter()
            .zip(&self.ideal)
            .zip(&self.intercepts)
            .map(|((v, z), a)| (v - z) / a)
            .collect()
    }
}

/// Solves `A x = b` (M × M, row-major) by Gaussian elimination with partial
/// pivoting; `None` when a pivot is below `1e-12` times the largest entry.
fn solve(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    let scale = a
        .iter()
        .flatten()
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(f64::MIN_POSITIVE);
    for col in 0..n {
        let pivot = (col..n).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[pivot][col].abs() <= 1e-12 * scale {
            return None;
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        let (upper, lower) = a.split_at_mut(col + 1);
        let pivot_row = &upper[col];
        for (offset, row) in lower.iter_mut().enumerate() {
            let factor = row[col] / pivot_row[col];
            for (x, p) in row[col..].iter_mut().zip(&pivot_row[col..]) {
                *x -= factor * p;
            }
            b[col + 1 + offset] -= factor * b[col];
        }
    }
    let mut x = vec![0.0; n];
    for row in (0..n).rev() {
        let s: f64 = (row + 1..n).map(|k| a[row][k] * x[k]).sum();
        x[row] = (b[row] - s) / a[row][row];
    }
    Some(x)
}

/// Normalisation of §IV-C (module documentation). `points` are the
/// objective vectors of `S_t`, `ideal` the ideal point `z*`, `reference`
/// the indices whose extremes and nadir/worst count (the feasible members,
/// or all), and `first_front` the indices of the first front among them.
///
/// ```
/// use moo::algorithms::nsga3::normalize;
/// // z* = (1, 1); extremes (3, 1) and (1, 5): intercepts 2 and 4.
/// let pts = [vec![3.0, 1.0], vec![1.0, 5.0], vec![2.0, 2.0]];
/// let n = normalize(&pts, &[1.0, 1.0], &[0, 1, 2], &[0, 1, 2]);
/// assert_eq!(n.extremes, vec![0, 1]);
/// assert!((n.intercepts[0] - 2.0).abs() < 1e-12 && (n.intercepts[1] - 4.0).abs() < 1e-12);
/// assert!(!n.degenerate);
/// ```
pub fn normalize<P: AsRef<[f64]>>(
    points: &[P],
    ideal: &[f64],
    reference: &[usize],
    first_front: &[usize],
) -> Normalization {
    let m = ideal.len();
    let translated = |i: usize| -> Vec<f64> {
        points[i]
            .as_ref()
            .iter()
            .zip(ideal)
            .map(|(v, z)| v - z)
            .collect()
    };
    let mut extremes = Vec::with_capacity(m);
    for axis in 0..m {
        let mut best: Option<(usize, f64)> = None;
        for &i in reference {
            let s = asf(&translated(i), axis);
            if best.is_none_or(|(_, b)| s < b) {
                best = Some((i, s));
            }
        }
        if let Some((i, _)) = best {
            extremes.push(i);
        }
    }
    let hyperplane = (extremes.len() == m)
        .then(|| {
            let rows: Vec<Vec<f64>> = extremes.iter().map(|&i| translated(i)).collect();
            let b = solve(rows.clone(), vec![1.0; m])?;
            // the plane must really pass through the extremes
            let residual_ok = rows.iter().all(|r| {
                let s: f64 = r.iter().zip(&b).map(|(x, y)| x * y).sum();
                (s - 1.0).abs() <= 1e-9
            });
            let intercepts: Vec<f64> = b.iter().map(|v| 1.0 / v).collect();
            (residual_ok
                && intercepts
                    .iter()
                    .all(|a| a.is_finite() && *a > MIN_INTERCEPT))
            .then_some(intercepts)
        })
        .flatten();
    let degenerate = hyperplane.is_none();
    let intercepts = hyperplane.unwrap_or_else(|| {
        let max_over = |set: &[usize], k: usize| {
            set.iter()
                .map(|&i| points[i].as_ref()[k] - ideal[k])
                .fold(f64::NEG_INFINITY, f64::max)
        };
        (0..m)
            .map(|k| {
                let nadir = max_over(first_front, k);
                if nadir > MIN_INTERCEPT {
                    return nadir;
                }
                let worst = max_over(reference, k);
                if worst > MIN_INTERCEPT {
                    worst
                } else {
                    1.0
                }
            })
            .collect()
    });
    Normalization {
        ideal: ideal.to_vec(),
        extremes,
        intercepts,
        degenerate,
    }
}

/// Association of §IV-D: for each normalised point the reference direction
/// whose line through the origin is nearest (perpendicular distance; ties
/// by lower index) and that distance.
///
/// ```
/// use moo::algorithms::nsga3::associate;
/// let dirs = [vec![1.0, 0.0], vec![0.5, 0.5], vec![0.0, 1.0]];
/// let a = associate(&[vec![1.0, 1.0], vec![2.0, 0.1]], &dirs);
/// assert_eq!(a[0].0, 1);
/// assert!(a[0].1.abs() < 1e-12);
/// assert_eq!(a[1].0, 0);
/// assert!((a[1].1 - 0.1).abs() < 1e-12);
/// ```
pub fn associate<P: AsRef<[f64]>, W: AsRef<[f64]>>(
    normalized: &[P],
    directions: &[W],
) -> Vec<(usize, f64)> {
    let units: Vec<(Vec<f64>, f64)> = directions
        .iter()
        .map(|w| {
            let w = w.as_ref();
            let norm2: f64 = w.iter().map(|v| v * v).sum();
            (w.to_vec(), norm2)
        })
        .collect();
    normalized
        .iter()
        .map(|f| {
            let f = f.as_ref();
            let f2: f64 = f.iter().map(|v| v * v).sum();
            let mut best = (0usize, f64::INFINITY);
            for (j, (w, w2)) in units.iter().enumerate() {
                let dot: f64 = f.iter().zip(w).map(|(a, b)| a * b).sum();
                let d2 = (f2 - dot * dot / w2).max(0.0);
                if d2 < best.1 {
                    best = (j, d2);
                }
            }
            (best.0, best.1.sqrt())
        })
        .collect()
}

/// Niche-preserving selection of §IV-E (Algorithm 4): picks `k` members of
/// the last front. `niche_counts[j]` is ρ_j over the members already
/// accepted, `candidates` are `(reference index, distance)` of each
/// last-front member. Among the directions with the smallest ρ that still
/// have unpicked candidates one is drawn uniformly; if its ρ is 0 the
/// closest candidate is taken (ties: lower index), otherwise a uniform one.
/// Returns positions into `candidates`, in the order picked.
///
/// ```
/// use moo::algorithms::nsga3::niching;
/// use moo::rng::{Purpose, RngStreams};
/// // direction 0 already holds one member; the last front has two members
/// // on direction 0 and two on direction 1 (distances 0.3 and 0.1).
/// let cands = [(0, 0.0), (0, 0.1), (1, 0.3), (1, 0.1)];
/// let mut rng = RngStreams::new(1).population(1, Purpose::TieBreak);
/// let picked = niching(&[1, 0], &cands, 1, &mut rng);
/// assert_eq!(picked, vec![3]); // the empty niche 1, its closest member
/// ```
pub fn niching<R: Rng + ?Sized>(
    niche_counts: &[usize],
    candidates: &[(usize, f64)],
    k: usize,
    rng: &mut R,
) -> Vec<usize> {
    let h = niche_counts.len();
    let mut rho = niche_counts.to_vec();
    // members of each niche, closest first
    let mut members: Vec<Vec<usize>> = vec![Vec::new(); h];
    for (i, &(j, _)) in candidates.iter().enumerate() {
        members[j].push(i);
    }
    for list in &mut members {
        list.sort_by(|&a, &b| candidates[a].1.total_cmp(&candidates[b].1));
    }
    let mut active: Vec<usize> = (0..h).filter(|&j| !members[j].is_empty()).collect();
    let mut picked = Vec::with_capacity(k);
    while picked.len() < k && !active.is_empty() {
        let min = active.iter().map(|&j| rho[j]).min().expect("non-empty");
        let lowest: Vec<usize> = active.iter().copied().filter(|&j| rho[j] == min).collect();
        let j = lowest[rng.random_range(0..lowest.len())];
        let list = &mut members[j];
        let at = if rho[j] == 0 {
            0
        } else {
            rng.random_range(0..list.len())
        };
        picked.push(list.remove(at));
        rho[j] += 1;
        if list.is_empty() {
            active.retain(|&a| a != j);
        }
    }
    picked
}

/// The NSGA-III optimizer (see the module documentation).
#[derive(Debug, Clone)]
pub struct Nsga3 {
    params: Nsga3Params,
    population: Vec<Solution>,
    ranks: Vec<usize>,
    directions: Vec<Vec<f64>>,
    /// Running ideal point over the feasible members seen so far.
    ideal: Option<Vec<f64>>,
}

impl Nsga3 {
    /// An NSGA-III with the given parameters (checked by
    /// [`Algorithm::validate`] before the run).
    pub fn new(params: Nsga3Params) -> Self {
        Self {
            params,
            population: Vec::new(),
            ranks: Vec::new(),
            directions: Vec::new(),
            ideal: None,
        }
    }

    /// The parameters.
    pub fn params(&self) -> &Nsga3Params {
        &self.params
    }

    /// The reference directions in use (empty before the run starts).
    pub fn directions(&self) -> &[Vec<f64>] {
        &self.directions
    }

    /// Rank (0-based) of each population member.
    pub fn ranks(&self) -> &[usize] {
        &self.ranks
    }

    /// Constrained binary tournament of Part II (feasible beats infeasible,
    /// smaller violation beats larger, otherwise a coin).
    fn tournament<R: Rng + ?Sized>(&self, rng: &mut R) -> usize {
        let n = self.population.len();
        let a = rng.random_range(0..n);
        let mut b = rng.random_range(0..n - 1);
        if b >= a {
            b += 1;
        }
        let coin = rng.random::<f64>() < 0.5;
        let (va, vb) = (self.population[a].violation, self.population[b].violation);
        match (va > 0.0, vb > 0.0) {
            (false, true) => a,
            (true, false) => b,
            (true, true) if va != vb => {
                if va < vb {
                    a
                } else {
                    b
                }
            }
            _ => {
                if coin {
                    a
                } else {
                    b
                }
            }
        }
    }

    fn update_ideal(&mut self, solutions: &[Solution]) {
        for s in solutions.iter().filter(|s| s.is_feasible()) {
            let ideal = self
                .ideal
                .get_or_insert_with(|| vec![f64::INFINITY; s.objectives.len()]);
            for (z, v) in ideal.iter_mut().zip(&s.objectives) {
                *z = z.min(*v);
            }
        }
    }

    /// Survival of §IV: indices of the N survivors of `combined` and their
    /// ranks.
    fn survive(
        &self,
        ctx: &Context<'_>,
        combined: &[Solution],
        generation: u64,
    ) -> Vec<(usize, usize)> {
        let n = self.params.population_size;
        let constrained = ctx.problem.n_constraints() > 0;
        let violations: Option<Vec<f64>> =
            constrained.then(|| combined.iter().map(|s| s.violation).collect());
        let ranks = rank(combined, violations.as_deref());
        let mut accepted: Vec<(usize, usize)> = Vec::with_capacity(n);
        let mut last: Vec<usize> = Vec::new();
        let mut last_rank = 0;
        for (r, front) in fronts(&ranks).into_iter().enumerate() {
            if accepted.len() + front.len() <= n {
                accepted.extend(front.iter().map(|&i| (i, r)));
                if accepted.len() == n {
                    break;
                }
            } else {
                last = front;
                last_rank = r;
                break;
            }
        }
        if last.is_empty() {
            return accepted;
        }
        // S_t = accepted ∪ last; normalise and associate all of it.
        let members: Vec<usize> = accepted
            .iter()
            .map(|&(i, _)| i)
            .chain(last.iter().copied())
            .collect();
        let points: Vec<&[f64]> = members
            .iter()
            .map(|&i| combined[i].objectives.as_slice())
            .collect();
        let feasible: Vec<usize> = (0..members.len())
            .filter(|&k| combined[members[k]].is_feasible())
            .collect();
        let reference: Vec<usize> = if feasible.is_empty() {
            (0..members.len()).collect()
        } else {
            feasible
        };
        let ideal = match &self.ideal {
            Some(z) => z.clone(),
            None => {
                let m = ctx.problem.n_obj();
                let mut z = vec![f64::INFINITY; m];
                for &k in &reference {
                    for (zk, v) in z.iter_mut().zip(points[k]) {
                        *zk = zk.min(*v);
                    }
                }
                z
            }
        };
        let best_rank = reference
            .iter()
            .map(|&k| ranks[members[k]])
            .min()
            .expect("S_t is not empty");
        let first_front: Vec<usize> = reference
            .iter()
            .copied()
            .filter(|&k| ranks[members[k]] == best_rank)
            .collect();
        let norm = normalize(&points, &ideal, &reference, &first_front);
        let normalized: Vec<Vec<f64>> = points.iter().map(|p| norm.apply(p)).collect();
        let assoc = associate(&normalized, &self.directions);
        let mut rho = vec![0usize; self.directions.len()];
        for &(j, _) in &assoc[..accepted.len()] {
            rho[j] += 1;
        }
        let candidates = &assoc[accepted.len()..];
        let mut rng = ctx.streams.population(generation, Purpose::TieBreak);
        let k = n - accepted.len();
        for pos in niching(&rho, candidates, k, &mut rng) {
            accepted.push((last[pos], last_rank));
        }
        accepted
    }

    fn adopt(&mut self, combined: Vec<Solution>, survivors: Vec<(usize, usize)>) {
        let mut slots: Vec<Option<Solution>> = combined.into_iter().map(Some).collect();
        self.population = Vec::with_capacity(survivors.len());
        self.ranks = Vec::with_capacity(survivors.len());
        for (i, r) in survivors {
            self.population
                .push(slots[i].take().expect("survival picks each index once"));
            self.ranks.push(r);
        }
    }
}

impl Algorithm for Nsga3 {
    fn name(&self) -> &str {
        NAME
    }

    fn population_size(&self) -> usize {
        self.params.population_size
    }

    fn validate(&self, problem: &dyn Problem) -> Result<(), MooError> {
        self.params.validate(problem.n_obj())
    }

    fn ask(&mut self, ctx: &Context<'_>) -> Vec<Vec<f64>> {
        let bounds = ctx.problem.bounds();
        let n = self.params.population_size;
        if !ctx.initialized {
            self.directions = reference_directions(self.params.divisions, ctx.problem.n_obj(), n);
            return uniform_population(&ctx.streams, bounds, n);
        }
        self.params
            .variation()
            .offspring(ctx, &self.population, n, |rng| self.tournament(rng))
    }

    fn tell(&mut self, ctx: &Context<'_>, evaluated: Vec<Solution>) -> Step {
        self.update_ideal(&evaluated);
        let mut combined = std::mem::take(&mut self.population);
        combined.extend(evaluated);
        let generation = if ctx.initialized {
            ctx.iteration as u64 + 1
        } else {
            0
        };
        let survivors = self.survive(ctx, &combined, generation);
        self.adopt(combined, survivors);
        Step::Complete
    }

    fn population(&self) -> &[Solution] {
        &self.population
    }

    fn pareto_set(&self) -> Cow<'_, [Solution]> {
        Cow::Owned(crate::algorithms::nsga2::first_front(
            &self.population,
            &self.ranks,
        ))
    }

    fn parameters(&self) -> serde_json::Value {
        parameters_of(&self.params)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::RngStreams;

    #[test]
    fn lattices_have_the_binomial_size_and_sum_to_one() {
        for (m, p) in [(2, 4), (3, 12), (5, 4), (5, 2), (4, 1), (3, 1)] {
            let w = das_dennis(m, p);
            assert_eq!(w.len(), lattice_size(m, p), "M = {m}, p = {p}");
            for v in &w {
                assert_eq!(v.len(), m);
                assert!((v.iter().sum::<f64>() - 1.0).abs() < 1e-12);
                assert!(v.iter().all(|&x| x >= 0.0));
            }
            let mut keys: Vec<Vec<u64>> = w
                .iter()
                .map(|v| v.iter().map(|x| (x * p as f64).round() as u64).collect())
                .collect();
            keys.sort();
            keys.dedup();
            assert_eq!(keys.len(), w.len(), "distinct points");
        }
        assert_eq!(
            das_dennis(2, 2),
            vec![vec![1.0, 0.0], vec![0.5, 0.5], vec![0.0, 1.0]]
        );
        assert_eq!(lattice_size(100, 1000), usize::MAX, "saturates");
        assert_eq!(lattice_size(15, 2), 120);
    }

    #[test]
    fn automatic_directions_fit_the_population() {
        for (m, n, h) in [
            (2, 100, 100),
            (3, 100, 91),
            (3, 92, 91),
            (3, 90, 78),
            (5, 100, 85),
            (5, 40, 40),
            (5, 5, 5),
            (5, 10, 10),
            (4, 4, 4),
        ] {
            let w = reference_directions(Divisions::Auto, m, n);
            assert_eq!(w.len(), h, "M = {m}, N = {n}");
            assert!(w.len() <= n);
        }
        // the inner layer is shrunk towards the centroid: no zero component
        let w = reference_directions(Divisions::Layers { outer: 4, inner: 2 }, 5, 100);
        assert!(w[70..].iter().all(|v| v.iter().all(|&x| x >= 0.1 - 1e-12)));
        assert!(w[70..].iter().any(|v| (v[0] - 0.6).abs() < 1e-12));
    }

    #[test]
    fn normalisation_finds_extremes_and_intercepts_in_three_objectives() {
        // z* = (1, 1, 1); extremes at +2, +4, +5 on the axes, plus interior points.
        let pts = [
            vec![1.5, 2.0, 2.0],
            vec![3.0, 1.0, 1.0],
            vec![1.0, 5.0, 1.0],
            vec![1.0, 1.0, 6.0],
            vec![2.0, 2.0, 2.0],
        ];
        let all: Vec<usize> = (0..pts.len()).collect();
        let n = normalize(&pts, &[1.0, 1.0, 1.0], &all, &all);
        assert_eq!(n.extremes, vec![1, 2, 3]);
        for (a, e) in n.intercepts.iter().zip([2.0, 4.0, 5.0]) {
            assert!((a - e).abs() < 1e-12, "{:?}", n.intercepts);
        }
        assert!(!n.degenerate);
        let f = n.apply(&pts[4]);
        assert!(
            (f[0] - 0.5).abs() < 1e-12 && (f[1] - 0.25).abs() < 1e-12 && (f[2] - 0.2).abs() < 1e-12
        );
        // a tilted plane: extremes (2,1,0),(0,3,0),(0,0,4) → plane
        // x/a + y/b + z/c = 1 through them: b = 3, c = 4, 2/a + 1/3 = 1 → a = 3.
        let pts = [
            vec![2.0, 1.0, 0.0],
            vec![0.0, 3.0, 0.0],
            vec![0.0, 0.0, 4.0],
        ];
        let n = normalize(&pts, &[0.0; 3], &[0, 1, 2], &[0, 1, 2]);
        assert_eq!(n.extremes, vec![0, 1, 2]);
        for (a, e) in n.intercepts.iter().zip([3.0, 3.0, 4.0]) {
            assert!((a - e).abs() < 1e-12, "{:?}", n.intercepts);
        }
    }

    #[test]
    fn degenerate_hyperplanes_fall_back_to_the_nadir_then_the_worst() {
        // One point is the extreme of both axes: singular system.
        let pts = [vec![1.0, 1.0], vec![2.0, 3.0], vec![4.0, 2.0]];
        let n = normalize(&pts, &[1.0, 1.0], &[0, 1, 2], &[0]);
        assert!(n.degenerate);
        // first front is {(1, 1)}: nadir − z* = 0 → the worst over S_t (3, 2)
        assert_eq!(n.intercepts, vec![3.0, 2.0]);
        // with the first front {(2, 3), (4, 2)} its nadir − z* = (3, 2) is used
        let n = normalize(&pts, &[1.0, 1.0], &[0, 1, 2], &[1, 2]);
        assert!(n.degenerate);
        assert_eq!(n.intercepts, vec![3.0, 2.0]);
        let n = normalize(&pts, &[0.0, 0.0], &[0, 1, 2], &[1]);
        assert_eq!(n.intercepts, vec![2.0, 3.0], "nadir of the front (2, 3)");
        // two distinct extremes (4, 0.5), (0.5, 4): the line x + y = 4.5
        let pts = [vec![4.0, 0.5], vec![0.5, 4.0], vec![3.0, 3.0]];
        let n = normalize(&pts, &[0.0, 0.0], &[0, 1, 2], &[0, 1, 2]);
        assert!(!n.degenerate);
        assert!(n.intercepts.iter().all(|a| (a - 4.5).abs() < 1e-12));
        // all members equal in objective 2 → intercept 1
        let pts = [vec![0.0, 7.0], vec![1.0, 7.0]];
        let n = normalize(&pts, &[0.0, 7.0], &[0, 1], &[0, 1]);
        assert!(n.degenerate);
        assert_eq!(n.intercepts, vec![1.0, 1.0]);
    }

    #[test]
    fn association_takes_the_nearest_line() {
        let dirs = das_dennis(3, 2); // (1,0,0) (.5,.5,0) (.5,0,.5) (0,1,0) (0,.5,.5) (0,0,1)
        let pts = [
            vec![0.9, 0.1, 0.0],
            vec![0.2, 0.2, 0.0],
            vec![0.0, 0.0, 3.0],
            vec![0.0, 0.4, 0.6],
        ];
        let a = associate(&pts, &dirs);
        let idx: Vec<usize> = a.iter().map(|x| x.0).collect();
        assert_eq!(idx, vec![0, 1, 5, 4]);
        assert!((a[0].1 - 0.1).abs() < 1e-12);
        assert!(a[1].1.abs() < 1e-12 && a[2].1.abs() < 1e-12);
        assert!((a[3].1 - (0.02f64).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn niching_fills_empty_niches_first_and_never_picks_twice() {
        let streams = RngStreams::new(3);
        // ρ = (2, 0, 1, 0); candidates: niche 0 ×2, niche 1 ×2, niche 2 ×1; niche 3 none.
        let cands = [(0, 0.1), (1, 0.5), (1, 0.2), (2, 0.0), (0, 0.3)];
        for seed in 0..20 {
            let mut rng = streams.population(seed, Purpose::TieBreak);
            let picked = niching(&[2, 0, 1, 0], &cands, 3, &mut rng);
            // first pick: niche 1 (ρ = 0, niche 3 has no candidate) → its closest member 2
            assert_eq!(picked[0], 2);
            // then ρ = (2, 1, 1): niches 1 and 2 tie; both get one before niche 0
            let mut rest = picked[1..].to_vec();
            rest.sort();
            assert!(rest == vec![1, 3], "{picked:?}");
        }
        let mut rng = streams.population(0, Purpose::TieBreak);
        let all = niching(&[0; 4], &cands, 10, &mut rng);
        let mut sorted = all.clone();
        sorted.sort();
        assert_eq!(
            sorted,
            vec![0, 1, 2, 3, 4],
            "each candidate once, stops when none left"
        );
    }

    #[test]
    fn parameter_errors_are_typed() {
        let p = Nsga3Params {
            population_size: 4,
            ..Nsga3Params::default()
        };
        assert_eq!(
            p.validate(5),
            Err(MooError::PopulationTooSmall {
                algorithm: "nsga3".into(),
                needed: 5,
                got: 4
            })
        );
        assert!(p.validate(3).is_ok());
        let bad = Nsga3Params {
            crossover_probability: 1.5,
            ..Nsga3Params::default()
        };
        assert!(bad
            .validate(3)
            .unwrap_err()
            .to_string()
            .contains("crossover_probability"));
        let bad = Nsga3Params {
            mutation_eta: f64::NAN,
            ..Nsga3Params::default()
        };
        assert!(bad
            .validate(3)
            .unwrap_err()
            .to_string()
            .contains("mutation_eta"));
        let bad = Nsga3Params {
            divisions: Divisions::Layers { outer: 0, inner: 0 },
            ..Nsga3Params::default()
        };
        assert!(bad
            .validate(3)
            .unwrap_err()
            .to_string()
            .contains("divisions.outer"));
        let huge = Nsga3Params {
            divisions: Divisions::Layers {
                outer: 60,
                inner: 0,
            },
            ..Nsga3Params::default()
        };
        assert!(huge
            .validate(10)
            .unwrap_err()
            .to_string()
            .contains("at most 100000"));
    }
}
