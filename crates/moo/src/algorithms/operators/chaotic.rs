//! Logistic-map (chaotic) initialisation: JS Eq. 18 (Chou & Truong 2021),
//! MOJS's `initialchaos`, PVDE-MOJS Eqs. 11–13 (Zeng et al. 2025), in the
//! form `algorithms.md` §1 step 1 fixes:
//!
//! 1. draw the seed `z_1 ~ U(0,1)^D`; re-draw every component within
//!    [`FORBIDDEN_TOLERANCE`] of the forbidden set {0, 0.25, 0.5, 0.75, 1}
//!    (fixed points of `4z(1−z)` and their pre-images; the paper's list
//!    misses 0.5, which maps to 1 and then to the fixed point 0);
//! 2. iterate `z_{k+1} = η z_k ⊙ (1 − z_k)` and map `x_k = lb + z_k ⊙ (ub − lb)`;
//! 3. guard: a component of an iterate that falls within [`COLLAPSE_GUARD`]
//!    of 0 or 1 (rounding can collapse the orbit, e.g. `z ≈ 0.5 → 1 → 0`) is
//!    re-seeded with a fresh `U(0,1)` draw (itself re-drawn if forbidden).
//!
//! The sequence is *continued on demand*: PVDE-MOJS replaces eliminated
//! initial individuals by the next iterates (`algorithms.md` §3.3), so
//! [`LogisticSequence`] keeps its state and its own random stream. The
//! sequence is inherently serial (each iterate depends on the previous one),
//! so it draws from one stream for the whole population, which keeps it
//! independent of thread counts.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use crate::problem::Bounds;

/// Seed values that the logistic map with η = 4 sends to a fixed point.
pub const FORBIDDEN: [f64; 5] = [0.0, 0.25, 0.5, 0.75, 1.0];
/// Distance to a [`FORBIDDEN`] value below which a seed component is re-drawn.
pub const FORBIDDEN_TOLERANCE: f64 = 1e-9;
/// Distance to 0 or 1 below which an iterate component is re-seeded.
pub const COLLAPSE_GUARD: f64 = 1e-12;

/// True when `z` is within [`FORBIDDEN_TOLERANCE`] of a forbidden seed.
pub fn is_forbidden(z: f64) -> bool {
    !z.is_finite()
        || FORBIDDEN
            .iter()
            .any(|f| (z - f).abs() <= FORBIDDEN_TOLERANCE)
}

fn collapsed(z: f64) -> bool {
    !(z > COLLAPSE_GUARD && z < 1.0 - COLLAPSE_GUARD)
}

fn fresh_seed(rng: &mut ChaCha8Rng) -> f64 {
    loop {
        let z: f64 = rng.random();
        if !is_forbidden(z) {
            return z;
        }
    }
}

/// A logistic-map sequence of points in the unit cube, continued on demand.
///
/// ```
/// use moo::algorithms::operators::chaotic::LogisticSequence;
/// use moo::rng::{Purpose, RngStreams};
/// let rng = RngStreams::new(3).population(0, Purpose::Init);
/// let mut seq = LogisticSequence::new(4, 4.0, rng);
/// let z1 = seq.next_unit().to_vec();
/// let z2 = seq.next_unit().to_vec();
/// for (a, b) in z1.iter().zip(&z2) {
///     assert!((b - 4.0 * a * (1.0 - a)).abs() < 1e-15);
/// }
/// ```
#[derive(Debug, Clone)]
pub struct LogisticSequence {
    z: Vec<f64>,
    eta: f64,
    /// False until the first iterate (the seed) has been returned.
    started: bool,
    /// True when `z` already holds a sanitised seed (see [`Self::with_seed`]).
    seed_given: bool,
    rng: ChaCha8Rng,
}

impl LogisticSequence {
    /// A sequence in `dim` dimensions with coefficient `eta` (4 in every
    /// jellyfish paper); the seed `z_1` is drawn from `rng` on the first call.
    pub fn new(dim: usize, eta: f64, rng: ChaCha8Rng) -> Self {
        Self {
            z: vec![0.0; dim],
            eta,
            started: false,
            seed_given: false,
            rng,
        }
    }

    /// A sequence whose first iterate is `seed` after sanitising it (forbidden
    /// or collapsed components re-drawn from `rng`).
    pub fn with_seed(seed: Vec<f64>, eta: f64, rng: ChaCha8Rng) -> Self {
        let mut s = Self {
            z: seed,
            eta,
            started: false,
            seed_given: true,
            rng,
        };
        for k in 0..s.z.len() {
            if is_forbidden(s.z[k]) || collapsed(s.z[k]) {
                s.z[k] = fresh_seed(&mut s.rng);
            }
        }
        s
    }

    /// The next iterate `z_k ∈ (0, 1)^D`.
    pub fn next_unit(&mut self) -> &[f64] {
        if !self.started {
            self.started = true;
            if !self.seed_given {
                for k in 0..self.z.len() {
                    self.z[k] = fresh_seed(&mut self.rng);
                }
            }
            return &self.z;
        }
        for k in 0..self.z.len() {
            let z = self.z[k];
            let next = self.eta * z * (1.0 - z);
            self.z[k] = if collapsed(next) {
                fresh_seed(&mut self.rng)
            } else {
                next
            };
        }
        &self.z
    }

    /// The next iterate mapped into `bounds` (`x = lb + z ⊙ (ub − lb)`).
    pub fn next_point(&mut self, bounds: &Bounds) -> Vec<f64> {
        let z = self.next_unit();
        z.iter()
            .zip(bounds.lower().iter().zip(bounds.upper()))
            .map(|(&z, (&lo, &hi))| (lo + z * (hi - lo)).clamp(lo, hi))
            .collect()
    }
}

/// `n` points of a fresh logistic sequence mapped into `bounds`, plus the
/// sequence itself for continuing it.
pub fn logistic_init(
    n: usize,
    bounds: &Bounds,
    eta: f64,
    rng: ChaCha8Rng,
) -> (Vec<Vec<f64>>, LogisticSequence) {
    let mut seq = LogisticSequence::new(bounds.len(), eta, rng);
    let points = (0..n).map(|_| seq.next_point(bounds)).collect();
    (points, seq)
}
