//! Quality indicators of a point set (`algorithms.md` §6.1–6.5): hypervolume,
//! IGD, IGD+, GD (p = 1 and Van Veldhuizen's p = 2), GD+ and spacing, each in
//! its own module, plus the [`QualityIndicator`] trait so that an experiment
//! can hold a list of indicators.
//!
//! Conventions (oracle README): all objectives are minimised; nothing is
//! normalised; A is measured exactly as given (dominated points, duplicates
//! and points beyond r are kept for the distance indicators).
//!
//! Each indicator has an unchecked form that returns `NaN` (spacing:
//! `Some(NaN)`) on invalid input and a checked `try_*` form that returns the
//! [`IndicatorError`] saying why. Neither panics. Values at the edges:
//!
//! | indicator | empty A | empty Z | fewer than 2 points |
//! |---|---|---|---|
//! | IGD, IGD+ | `+∞` | error (mean over Z) | — |
//! | GD, GD_p2, GD+ | error (mean over A) | `+∞` | — |
//! | spacing | `None` / `TooFewPoints` | — | `None` / `TooFewPoints` |
//! | HV | 0 | — | — |

mod distance;
mod gd;
mod gd_plus;
pub mod hypervolume;
mod igd;
mod igd_plus;
mod normalized_hv;
mod quality;
mod spacing;

pub use crate::error::IndicatorError;
pub use gd::{gd, gd_p2, try_gd, try_gd_p2};
pub use gd_plus::{gd_plus, try_gd_plus};
pub use hypervolume::{hypervolume, hypervolume_work, try_hypervolume};
pub use igd::{igd, try_igd};
pub use igd_plus::{igd_plus, try_igd_plus};
pub use normalized_hv::{normalized_hypervolume, Normalization, REFERENCE_POINT};
pub use quality::{Gd, GdP2, GdPlus, Hypervolume, Igd, IgdPlus, QualityIndicator, Spacing};
pub use spacing::{spacing, spacing_n, try_spacing, try_spacing_n};
