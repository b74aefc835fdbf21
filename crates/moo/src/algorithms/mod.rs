//! The optimizers, one per file, all ask/tell on the shared executor.
//!
//! - [`random_search`]: uniform sampling with a non-dominated set (a floor
//!   every other algorithm must beat, and the executor's test vehicle).
//! - [`grid`]: the hypercube grid of MOPSO/MOJS (leader roulette, crowded-cell
//!   deletion).

pub mod grid;
pub mod random_search;
