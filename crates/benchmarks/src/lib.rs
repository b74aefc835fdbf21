//! # benchmarks — test problems with known Pareto fronts
//!
//! Every problem is a [`moo::Problem`] whose `reference_front(n)` returns a
//! sample of its analytic Pareto front (`architecture.md`, `benchmarks/`;
//! `algorithms.md` §6.1, §6.6):
//!
//! - [`uf`]: CEC 2009 UF1–UF10 (Zhang et al., Tech. Rep. CES-487, 2009),
//!   whose fronts reproduce `shared/data/pf/UF*.csv` row for row;
//! - [`zdt`]: ZDT1–ZDT4, ZDT6 (Zitzler, Deb, Thiele 2000);
//! - [`dtlz`]: DTLZ1–DTLZ4 with any `M ≥ 2` (Deb, Thiele, Laumanns, Zitzler 2005);
//! - [`registry`]: look a problem up by name ([`by_name`], [`lookup`], [`names`]).
//!
//! ```
//! use moo::{Evaluation, Problem};
//! let uf3 = benchmarks::by_name("uf3", None).unwrap();
//! assert_eq!((uf3.n_var(), uf3.n_obj()), (30, 2));
//! let front = uf3.reference_front(1000).unwrap();
//! assert_eq!(front.len(), 1000);
//! assert!(benchmarks::by_name("UF11", None).is_err());
//! ```

pub mod dtlz;
pub mod error;
pub mod registry;
pub mod sampling;
pub mod uf;
pub mod zdt;

pub use dtlz::{Dtlz, DtlzId};
pub use error::BenchmarkError;
pub use registry::{by_name, by_name_with, lookup, lookup_with, names, Benchmark, ProblemLimits};
pub use uf::{Uf, UfId};
pub use zdt::{Zdt, ZdtId};
