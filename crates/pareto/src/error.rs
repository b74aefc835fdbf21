//! Typed errors of the checked entry points (`try_*`).
//!
//! The unchecked functions (`igd`, `hypervolume`, …) never panic either: on
//! the inputs that make a `try_*` function fail they return `NaN` (indicators)
//! or `None` (decision rules), as each one documents.

use thiserror::Error;

/// Which input of an indicator a problem was found in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PointSetRole {
    /// The set A being measured.
    Front,
    /// The reference set Z (P*) of IGD / GD.
    ReferenceSet,
    /// The reference point r of the hypervolume.
    ReferencePoint,
}

impl std::fmt::Display for PointSetRole {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            PointSetRole::Front => "front",
            PointSetRole::ReferenceSet => "reference set",
            PointSetRole::ReferencePoint => "reference point",
        })
    }
}

/// Why an indicator could not be computed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum IndicatorError {
    /// A point has a different number of objectives than the first point seen.
    #[error(
        "{indicator}: point {index} of the {role} has {found} objectives, expected {expected}"
    )]
    DimensionMismatch {
        /// Indicator name.
        indicator: &'static str,
        /// Which input.
        role: PointSetRole,
        /// Row index within that input (0 for the reference point).
        index: usize,
        /// Objective count of the first point seen.
        expected: usize,
        /// Objective count of this point.
        found: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("{indicator}: objective {objective} of point {index} of the {role} is {value}, expected a finite number")]
    NonFinite {
        /// Indicator name.
        indicator: &'static str,
        /// Which input.
        role: PointSetRole,
        /// Row index within that input (0 for the reference point).
        index: usize,
        /// Objective index.
        objective: usize,
        /// The offending value.
        value: f64,
    },
    /// Points with zero objectives.
    #[error("{indicator}: points have no objectives")]
    NoObjectives {
        /// Indicator name.
        indicator: &'static str,
    },
    /// The set the indicator averages over is empty, so its mean is undefined.
    #[error("{indicator}: the {role} is empty, but the indicator averages over it")]
    EmptySet {
        /// Indicator name.
        indicator: &'static str,
        /// Which input is empty.
        role: PointSetRole,
    },
    /// Too few points for the indicator to be defined (spacing needs 2).
    #[error("{indicator}: needs at least {needed} points, the front has {found}")]
    TooFewPoints {
        /// Indicator name.
        indicator: &'static str,
        /// Minimum size.
        needed: usize,
        /// Actual size.
        found: usize,
    },
}

/// Why a decision rule could not choose.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DecisionError {
    /// A point has a different number of objectives than the first one.
    #[error("{rule}: point {index} has {found} objectives, expected {expected} (as point 0)")]
    DimensionMismatch {
        /// Rule name.
        rule: &'static str,
        /// Row index.
        index: usize,
        /// Objective count of point 0.
        expected: usize,
        /// Objective count of this point.
        found: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("{rule}: objective {objective} of point {index} is {value}, expected a finite number")]
    NonFinite {
        /// Rule name.
        rule: &'static str,
        /// Row index.
        index: usize,
        /// Objective index.
        objective: usize,
        /// The offending value.
        value: f64,
    },
    /// Points with zero objectives.
    #[error("{rule}: points have no objectives")]
    NoObjectives {
        /// Rule name.
        rule: &'static str,
    },
    /// The weight vector does not have one weight per objective.
    #[error("{rule}: {found} weights given for {expected} objectives")]
    WeightCount {
        /// Rule name.
        rule: &'static str,
        /// Objective count.
        expected: usize,
        /// Weight count.
        found: usize,
    },
    /// A weight is negative, NaN or infinite.
    #[error("{rule}: weight {index} is {value}, expected a finite number >= 0")]
    BadWeight {
        /// Rule name.
        rule: &'static str,
        /// Weight index.
        index: usize,
        /// The offending value.
        value: f64,
    },
}

/// An unknown decision-rule name given to `DecisionRule::from_str`.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("unknown decision rule {0:?}, expected one of \"weighted\", \"topsis\", \"knee\"")]
pub struct UnknownRule(pub String);
