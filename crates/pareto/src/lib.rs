//! # pareto — quality indicators and choosing one solution from a Pareto set
//!
//! Implements `algorithms.md` §6 and knows nothing of drones: every function
//! takes point sets as `&[P]` with `P: AsRef<[f64]>` (`Vec<Vec<f64>>`,
//! `Vec<&[f64]>`, arrays, or `moo::Solution`, whose `AsRef` gives its
//! objectives). All objectives are minimised.
//!
//! - [`indicators`]: exact hypervolume in any dimension, IGD, IGD+, GD (two
//!   forms), GD+, spacing (two divisors), and the [`indicators::QualityIndicator`]
//!   trait.
//! - [`csv_matrix`]: reading and writing point sets and decision vectors as
//!   numeric CSV files (errors name file, line and column).
//! - [`decision`]: weighted sum, TOPSIS and knee point on the normalised
//!   front, and [`decision::DecisionRule`] to pick one by name.
//!
//! ```
//! use pareto::{decision, indicators};
//! let front = vec![vec![0.0, 1.0], vec![0.3, 0.3], vec![1.0, 0.0]];
//! assert!((indicators::hypervolume(&front, &[1.1, 1.1]) - 0.70).abs() < 1e-12);
//! assert_eq!(decision::knee_point(&front), Some(1));
//! ```

pub mod csv_matrix;
pub mod decision;
pub mod error;
pub mod indicators;
mod kd_tree;
mod points;

pub use error::{DecisionError, IndicatorError, PointSetRole};
pub use points::rows;
