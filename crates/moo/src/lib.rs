//! # moo — firepath's multi-objective optimization engine
//!
//! The engine knows nothing of drones: it optimizes any [`Problem`]. The UAV
//! model, the CEC2009 benchmarks and any user problem are peers.
//!
//! Layout (`architecture.md`): problems and evaluations ([`problem`]),
//! evaluated individuals ([`solution`]), dominance ([`dominance`]),
//! reproducible random streams ([`rng`]), non-dominated sorting
//! ([`sorting`]), crowding ([`crowding`]), archives ([`archive`]), the
//! ask/tell algorithm interface and the executor that evaluates in parallel
//! ([`algorithm`], [`executor`], [`termination`], [`observer`]), and the
//! algorithms ([`algorithms`]).

pub mod algorithm;
pub mod algorithms;
pub mod archive;
pub mod cancel;
pub mod crowding;
pub mod dominance;
pub mod error;
pub mod executor;
pub mod observer;
pub mod problem;
pub mod rng;
pub mod solution;
pub mod sorting;
pub mod termination;
pub mod testing;

/// The Rust tutorial, `docs/tutorials/rust-api.md`: a custom problem, a one-call run, an
/// observer that stops it, cancellation. Its code blocks run as doc tests, so it cannot rot.
#[doc = include_str!("../../../docs/tutorials/rust-api.md")]
pub mod tutorial {}

pub use algorithm::{Algorithm, Context, Step};
pub use cancel::CancelToken;
pub use error::MooError;
pub use executor::{Executor, RunResult};
pub use observer::{Observer, ObserverMode, Progress};
pub use problem::{evaluate_checked, validate_problem, Bounds, Evaluation, Problem};
pub use solution::Solution;
pub use termination::{StopReason, Termination};

/// The Rust tutorial (`docs/tutorials/rust-custom-problem.md`: a custom problem and an observer
/// that cancels the run), compiled and run as a doc test so that it cannot go stale.
#[cfg(doctest)]
#[doc = include_str!("../../../docs/tutorials/rust-custom-problem.md")]
pub struct TutorialRustCustomProblem;
