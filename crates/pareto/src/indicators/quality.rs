//! The [`QualityIndicator`] trait: one interface over every indicator of this
//! crate (`algorithms.md` §6), so an experiment can keep a
//! `Vec<Box<dyn QualityIndicator>>` and report each by name.
//!
//! The trait is generic over the point type (`P = Vec<f64>` by default), so
//! `dyn QualityIndicator` measures `Vec<Vec<f64>>` fronts and
//! `dyn QualityIndicator<moo::Solution>` measures populations directly.

use crate::error::IndicatorError;

/// An indicator that maps a front to one number.
///
/// ```
/// use pareto::indicators::{Hypervolume, Igd, QualityIndicator};
/// let z = vec![vec![0.0, 1.0], vec![1.0, 0.0]];
/// let list: Vec<Box<dyn QualityIndicator>> = vec![
///     Box::new(Igd::new(&z)),
///     Box::new(Hypervolume::new(&[2.0, 2.0])),
/// ];
/// let front = vec![vec![0.0, 1.0], vec![1.0, 0.0]];
/// let values: Vec<(&str, f64)> = list.iter().map(|i| (i.name(), i.compute(&front))).collect();
/// assert_eq!(values, vec![("IGD", 0.0), ("HV", 3.0)]);
/// ```
pub trait QualityIndicator<P: AsRef<[f64]> = Vec<f64>> {
    /// Short name for tables (`"IGD"`, `"IGD+"`, `"GD"`, `"GD_p2"`, `"GD+"`,
    /// `"Spacing"`, `"HV"`).
    fn name(&self) -> &'static str;
    /// True when smaller values mean a better front (false only for HV).
    fn lower_is_better(&self) -> bool;
    /// The value, or the reason it is undefined for this front.
    fn try_compute(&self, front: &[P]) -> Result<f64, IndicatorError>;
    /// The value, or `NaN` where [`QualityIndicator::try_compute`] fails.
    fn compute(&self, front: &[P]) -> f64 {
        self.try_compute(front).unwrap_or(f64::NAN)
    }
}

fn owned<Q: AsRef<[f64]>>(set: &[Q]) -> Vec<Vec<f64>> {
    set.iter().map(|p| p.as_ref().to_vec()).collect()
}

/// Implements the trait for a struct holding a reference set, plus inherent
/// `name`/`lower_is_better` so that calls on a concrete struct need no
/// point-type annotation.
macro_rules! reference_set_indicator {
    ($(#[$doc:meta])* $ty:ident, $name:literal, $func:path) => {
        $(#[$doc])*
        #[derive(Debug, Clone, PartialEq)]
        pub struct $ty {
            /// The reference set Z (a sample of the true front).
            pub reference: Vec<Vec<f64>>,
        }

        impl $ty {
            /// The indicator against a copy of `reference`.
            pub fn new<Q: AsRef<[f64]>>(reference: &[Q]) -> Self {
                Self { reference: owned(reference) }
            }
            /// See [`QualityIndicator::name`].
            pub fn name(&self) -> &'static str {
                $name
            }
            /// See [`QualityIndicator::lower_is_better`].
            pub fn lower_is_better(&self) -> bool {
                true
            }
        }

        impl<P: AsRef<[f64]>> QualityIndicator<P> for $ty {
            fn name(&self) -> &'static str {
                $name
            }
            fn lower_is_better(&self) -> bool {
                true
            }
            fn try_compute(&self, front: &[P]) -> Result<f64, IndicatorError> {
                $func(front, &self.reference)
            }
        }
    };
}

reference_set_indicator!(
    /// IGD against a reference set ([`super::igd`]).
    Igd,
    "IGD",
    super::try_igd
);
reference_set_indicator!(
    /// IGD+ against a reference set ([`super::igd_plus`]).
    IgdPlus,
    "IGD+",
    super::try_igd_plus
);
reference_set_indicator!(
    /// GD, the plain mean of nearest distances ([`super::gd`]).
    Gd,
    "GD",
    super::try_gd
);
reference_set_indicator!(
    /// Van Veldhuizen's GD with p = 2 ([`super::gd_p2`]).
    GdP2,
    "GD_p2",
    super::try_gd_p2
);
reference_set_indicator!(
    /// GD+ against a reference set ([`super::gd_plus`]).
    GdPlus,
    "GD+",
    super::try_gd_plus
);

/// Schott's spacing with divisor `|A| − 1` ([`super::spacing`]); fronts of
/// fewer than 2 points give `TooFewPoints` (`compute`: `NaN`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Spacing;

impl Spacing {
    /// See [`QualityIndicator::name`].
    pub fn name(&self) -> &'static str {
        "Spacing"
    }
    /// See [`QualityIndicator::lower_is_better`].
    pub fn lower_is_better(&self) -> bool {
        true
    }
}

impl<P: AsRef<[f64]>> QualityIndicator<P> for Spacing {
    fn name(&self) -> &'static str {
        "Spacing"
    }
    fn lower_is_better(&self) -> bool {
        true
    }
    fn try_compute(&self, front: &[P]) -> Result<f64, IndicatorError> {
        super::try_spacing(front)
    }
}

/// Hypervolume with respect to a fixed reference point
/// ([`super::hypervolume()`]); higher is better.
#[derive(Debug, Clone, PartialEq)]
pub struct Hypervolume {
    /// The reference point r.
    pub reference_point: Vec<f64>,
}

impl Hypervolume {
    /// HV with respect to a copy of `reference_point`.
    pub fn new(reference_point: &[f64]) -> Self {
        Self {
            reference_point: reference_point.to_vec(),
        }
    }
    /// See [`QualityIndicator::name`].
    pub fn name(&self) -> &'static str {
        "HV"
    }
    /// See [`QualityIndicator::lower_is_better`].
    pub fn lower_is_better(&self) -> bool {
        false
    }
}

impl<P: AsRef<[f64]>> QualityIndicator<P> for Hypervolume {
    fn name(&self) -> &'static str {
        "HV"
    }
    fn lower_is_better(&self) -> bool {
        false
    }
    fn try_compute(&self, front: &[P]) -> Result<f64, IndicatorError> {
        super::try_hypervolume(front, &self.reference_point)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_directions() {
        let z = vec![vec![0.0, 1.0]];
        assert_eq!(Igd::new(&z).name(), "IGD");
        assert_eq!(GdPlus::new(&z).name(), "GD+");
        assert!(Gd::new(&z).lower_is_better());
        assert!(!Hypervolume::new(&[1.0, 1.0]).lower_is_better());
        assert!(Spacing.lower_is_better());
    }

    #[test]
    fn compute_matches_free_functions_and_reports_errors() {
        let z = vec![vec![0.0, 1.0], vec![1.0, 0.0]];
        let a = vec![vec![0.2, 0.9], vec![0.9, 0.3], vec![0.5, 0.5]];
        let list: Vec<Box<dyn QualityIndicator>> = vec![
            Box::new(Igd::new(&z)),
            Box::new(IgdPlus::new(&z)),
            Box::new(Gd::new(&z)),
            Box::new(GdP2::new(&z)),
            Box::new(GdPlus::new(&z)),
            Box::new(Spacing),
            Box::new(Hypervolume::new(&[1.1, 1.1])),
        ];
        let got: Vec<f64> = list.iter().map(|i| i.compute(&a)).collect();
        let want = [
            super::super::igd(&a, &z),
            super::super::igd_plus(&a, &z),
            super::super::gd(&a, &z),
            super::super::gd_p2(&a, &z),
            super::super::gd_plus(&a, &z),
            super::super::spacing(&a).unwrap(),
            super::super::hypervolume(&a, &[1.1, 1.1]),
        ];
        assert_eq!(got, want);
        let one = vec![vec![0.0, 0.0]];
        assert!(matches!(
            QualityIndicator::<Vec<f64>>::try_compute(&Spacing, &one),
            Err(IndicatorError::TooFewPoints { found: 1, .. })
        ));
        let bad = vec![vec![0.0, 0.0, 0.0]];
        assert!(list[0].compute(&bad).is_nan());
    }
}
