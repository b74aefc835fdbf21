//! Reproducible random streams (normative scheme of `architecture.md`,
//! Conventions).
//!
//! The run seed is the key of a `ChaCha8Rng`; every stochastic site draws from
//! its own stream `set_stream(mix(iteration, who, purpose))`, where `who` is the
//! individual's index or [`POPULATION`] for draws made once per iteration. A
//! draw therefore never depends on which thread made it, or in which order,
//! and a run is bit-identical for 1 or 64 threads.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// `who` for draws made once per iteration for the whole population
/// (time control `c(t)`, leader roulette, opposition coin, boundary coin).
pub const POPULATION: u64 = u64::MAX;

/// Every kind of random decision an algorithm makes. One list for the whole
/// engine, so two sites can never share a stream by accident.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u64)]
pub enum Purpose {
    /// Initial population (uniform or chaotic seeds).
    Init = 1,
    /// Position update (ocean current, passive/active motion, PSO velocity).
    Move = 2,
    /// Mutation (Coello/Yarpiz, polynomial, Lévy).
    Mutation = 3,
    /// Crossover (binomial DE, SBX).
    Crossover = 4,
    /// Parent or partner selection (tournaments, DE partners, active-motion j).
    Selection = 5,
    /// Replacement decisions (elite coin flips, pbest updates).
    Replacement = 6,
    /// Breaking exact ties.
    TieBreak = 7,
    /// Leader choice (archive roulette).
    Leader = 8,
    /// Time-control draw `c(t)`.
    TimeControl = 9,
    /// Opposition-based jumping coin.
    Opposition = 10,
    /// Boundary-mode coin and re-draws of non-finite coordinates.
    Boundary = 11,
    /// Archive maintenance (random deletion in crowded grid cells).
    Archive = 12,
    /// Initial constraint-driven elimination (PVDE-MOJS §3.3).
    Elimination = 13,
    /// Anything a problem or experiment needs outside an algorithm.
    Auxiliary = 14,
}

/// SplitMix64 finalizer: a fixed, well-mixed 64-bit bijection.
pub fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The stream number of `(iteration, who, purpose)`.
pub fn mix(iteration: u64, who: u64, purpose: Purpose) -> u64 {
    let h = splitmix64(purpose as u64);
    let h = splitmix64(h ^ who);
    splitmix64(h ^ iteration)
}

/// Factory of per-site random streams for one run.
///
/// ```
/// use moo::rng::{Purpose, RngStreams};
/// use rand::Rng;
/// let streams = RngStreams::new(42);
/// let a: f64 = streams.stream(3, 7, Purpose::Move).random();
/// let b: f64 = streams.stream(3, 7, Purpose::Move).random();
/// let c: f64 = streams.stream(3, 8, Purpose::Move).random();
/// assert_eq!(a, b);
/// assert_ne!(a, c);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RngStreams {
    seed: u64,
}

impl RngStreams {
    /// Streams keyed by the run seed.
    pub fn new(seed: u64) -> Self {
        Self { seed }
    }

    /// The run seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// A fresh generator for one stochastic site. Iteration 0 is the
    /// initialisation; iterations of the main loop are numbered from 1.
    pub fn stream(&self, iteration: u64, who: u64, purpose: Purpose) -> ChaCha8Rng {
        let mut key = [0u8; 32];
        key[..8].copy_from_slice(&self.seed.to_le_bytes());
        let mut rng = ChaCha8Rng::from_seed(key);
        rng.set_stream(mix(iteration, who, purpose));
        rng
    }

    /// The once-per-iteration stream of `purpose` (`who` = [`POPULATION`]).
    pub fn population(&self, iteration: u64, purpose: Purpose) -> ChaCha8Rng {
        self.stream(iteration, POPULATION, purpose)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    #[test]
    fn streams_are_distinct_and_repeatable() {
        let s = RngStreams::new(1);
        let mut seen = std::collections::HashSet::new();
        for it in 0..20u64 {
            for who in 0..20u64 {
                for p in [Purpose::Init, Purpose::Move, Purpose::Crossover] {
                    let v: u64 = s.stream(it, who, p).random();
                    assert!(seen.insert(v), "collision at {it} {who} {p:?}");
                }
            }
        }
        let a: u64 = RngStreams::new(5).population(2, Purpose::Leader).random();
        let b: u64 = RngStreams::new(5).population(2, Purpose::Leader).random();
        let c: u64 = RngStreams::new(6).population(2, Purpose::Leader).random();
        assert_eq!(a, b);
        assert_ne!(a, c);
    }
}
