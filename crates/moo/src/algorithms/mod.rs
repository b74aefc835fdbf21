//! The optimizers, one per file, all ask/tell on the shared executor.
//!
//! - [`random_search`]: uniform sampling with a non-dominated set (a floor
//!   every other algorithm must beat, and the executor's test vehicle).
//! - [`grid`]: the hypercube grid of MOPSO/MOJS (leader roulette, crowded-cell
//!   deletion).
//! - [`mopso`]: MOPSO (Coello, Pulido, Lechuga 2004; `algorithms.md` §4).
//! - [`nsga2`]: NSGA-II (Deb et al. 2002; `algorithms.md` §5).
//! - [`spea2`]: SPEA2 (Zitzler, Laumanns & Thiele 2001).
//! - [`sms_emoa`]: SMS-EMOA (Beume, Naujoks & Emmerich 2007), generational, Monte Carlo
//!   hypervolume contributions for M ≥ 3.
//! - [`nsga3`]: NSGA-III (Deb & Jain 2014; Jain & Deb 2014 for constraints).
//! - [`jellyfish`]: single-objective Jellyfish Search (`algorithms.md` §1).
//! - [`mojs`]: MOJS (Chou & Truong 2020) and the tuned baseline (§2, §2.1).
//! - [`pvde_mojs`]: PVDE-MOJS (Zeng, Luo, Liu 2025), §3.3–3.5 reconstruction.
//! - [`moead`]: MOEA/D and MOEA/D-DRA (Zhang, Liu & Li, CEC 2009).
//! - [`js_moead`]: firepath's flagship, jellyfish + DE operators by FRRMAB in MOEA/D-DRA.
//! - [`weights`]: weight vectors of decomposition (files or Das–Dennis + maximin).
//! - [`registry`]: the algorithm catalogue (every algorithm by name).
//! - [`operators`]: boundary, chaotic init, Lévy, DE shared by the family.

pub mod grid;
pub mod jellyfish;
pub mod js_moead;
pub mod moead;
pub mod mojs;
pub mod mopso;
pub mod nsga2;
pub mod nsga3;
pub mod operators;
pub mod pvde_mojs;
pub mod random_search;
pub mod registry;
pub mod sms_emoa;
pub mod spea2;
pub mod weights;
