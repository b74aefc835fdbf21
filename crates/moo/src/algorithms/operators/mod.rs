//! Variation and repair operators shared by the jellyfish family (JS, MOJS,
//! PVDE-MOJS) and the other optimizers (`algorithms.md` §7 checklist).
//!
//! - [`boundary`]: periodic wrap (JS Eq. 19, `algorithms.md` §1) and clamp.
//! - [`chaotic`]: logistic-map initialisation (JS Eq. 18; paper Eqs. 11–13).
//! - [`levy`]: Mantegna's Lévy-flight steps (MOJS, `algorithms.md` §2).
//! - [`genetic`]: uniform initial population, tournament + SBX + polynomial-mutation offspring
//!   (NSGA-II, NSGA-III).
//! - [`de`]: DE/rand/1/bin and the decaying F schedule (paper Eqs. 27–28,
//!   `algorithms.md` §3.3).
//!
//! Every operator takes its random generator from the caller, who draws it
//! from [`RngStreams`](crate::rng::RngStreams) for one (iteration,
//! individual, purpose): operators never own randomness.

pub mod boundary;
pub mod chaotic;
pub mod de;
pub mod genetic;
pub mod levy;
pub mod mutation;
pub mod sbx;
