//! The documented edge-case conventions of the distance indicators and
//! spacing (empty sets, too few points, mismatched dimensions, non-finite
//! values), plus small hand-computed values.

use pareto::indicators::*;
use pareto::{IndicatorError, PointSetRole};

const Z: [[f64; 2]; 2] = [[0.0, 1.0], [1.0, 0.0]];

#[test]
fn hand_values() {
    let a = [[0.0, 2.0], [0.5, 0.5]];
    // IGD: z=(0,1) → min(1, √0.5); z=(1,0) → min(√5, √0.5)
    assert_eq!(igd(&a, &Z), (0.5f64.sqrt() + 0.5f64.sqrt()) / 2.0);
    // IGD+: z=(0,1) → d⁺ to (0.5,0.5) = 0.5; z=(1,0) → 0.5
    assert_eq!(igd_plus(&a, &Z), 0.5);
    // GD: (0,2) → 1, (0.5,0.5) → √0.5
    assert_eq!(gd(&a, &Z), (1.0 + 0.5f64.sqrt()) / 2.0);
    assert_eq!(gd_p2(&a, &Z), (1.0f64 + 0.5).sqrt() / 2.0);
    assert_eq!(gd_plus(&a, &Z), (1.0 + 0.5) / 2.0);
    // spacing: Manhattan nearest distances 2, 2 → 0
    assert_eq!(spacing(&a), Some(0.0));
    // d = (1, 1, 3): mean 5/3; Σ(d − d̄)² = 8/3
    let line = [[0.0], [1.0], [4.0]];
    let schott = spacing(&line).unwrap();
    assert!((schott - (4.0f64 / 3.0).sqrt()).abs() < 1e-15, "{schott}");
    let n = spacing_n(&line).unwrap();
    assert!((n - (8.0f64 / 9.0).sqrt()).abs() < 1e-15, "{n}");
    // duplicates give d_i = 0
    assert_eq!(spacing(&[[1.0, 1.0], [1.0, 1.0]]), Some(0.0));
}

#[test]
fn empty_sets() {
    let none: [[f64; 2]; 0] = [];
    assert_eq!(igd(&none, &Z), f64::INFINITY);
    assert_eq!(igd_plus(&none, &Z), f64::INFINITY);
    assert_eq!(gd(&Z, &none), f64::INFINITY);
    assert_eq!(gd_p2(&Z, &none), f64::INFINITY);
    assert_eq!(gd_plus(&Z, &none), f64::INFINITY);
    assert!(igd(&Z, &none).is_nan());
    assert!(gd(&none, &Z).is_nan());
    assert_eq!(
        try_igd(&Z, &none),
        Err(IndicatorError::EmptySet {
            indicator: "IGD",
            role: PointSetRole::ReferenceSet
        })
    );
    assert_eq!(
        try_gd_plus(&none, &Z),
        Err(IndicatorError::EmptySet {
            indicator: "GD+",
            role: PointSetRole::Front
        })
    );
    assert_eq!(spacing(&none), None);
    assert_eq!(spacing_n(&[[1.0, 2.0]]), None);
    assert!(matches!(
        try_spacing(&[[1.0, 2.0]]),
        Err(IndicatorError::TooFewPoints {
            needed: 2,
            found: 1,
            ..
        })
    ));
}

#[test]
fn invalid_input_is_an_error_or_nan_never_a_panic() {
    let ragged = vec![vec![0.0, 1.0], vec![1.0]];
    let err = try_igd(&ragged, &Z).unwrap_err();
    assert_eq!(
        err,
        IndicatorError::DimensionMismatch {
            indicator: "IGD",
            role: PointSetRole::Front,
            index: 1,
            expected: 2,
            found: 1
        }
    );
    assert_eq!(
        err.to_string(),
        "IGD: point 1 of the front has 1 objectives, expected 2"
    );
    // the reference set must match the front's dimension
    assert!(matches!(
        try_gd(&[[0.0, 0.0, 0.0]], &Z),
        Err(IndicatorError::DimensionMismatch {
            role: PointSetRole::ReferenceSet,
            ..
        })
    ));
    let nan = [[0.0, f64::NAN]];
    assert!(matches!(
        try_igd_plus(&nan, &Z),
        Err(IndicatorError::NonFinite {
            role: PointSetRole::Front,
            index: 0,
            objective: 1,
            ..
        })
    ));
    assert!(igd(&nan, &Z).is_nan());
    assert!(gd_p2(&Z, &[[f64::INFINITY, 0.0]]).is_nan());
    assert!(spacing(&[[0.0, f64::NAN], [1.0, 1.0]]).unwrap().is_nan());
    let zero_dim: Vec<Vec<f64>> = vec![vec![]];
    assert!(matches!(
        try_igd(&zero_dim, &zero_dim),
        Err(IndicatorError::NoObjectives { .. })
    ));
}

#[test]
fn mixed_point_types() {
    // the front and the reference set may be different types
    let front: Vec<&[f64]> = vec![&[0.0, 1.0], &[1.0, 0.0]];
    let reference = vec![vec![0.0, 1.0], vec![1.0, 0.0]];
    assert_eq!(igd(&front, &reference), 0.0);
    assert_eq!(gd_plus(&reference, &front), 0.0);
}
