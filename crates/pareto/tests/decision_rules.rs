//! Decision rules (`algorithms.md` §6.7) on small fronts whose answers were
//! worked out by hand (the arithmetic is in the comments).

use pareto::decision::{
    knee_point, normalize_front, topsis, topsis_closeness, try_knee_point, try_topsis,
    try_weighted_sum, weighted_sum, DecisionError, DecisionRule,
};

/// Four routes with two costs (e.g. length, risk).
/// Ideal (10, 20), nadir (50, 100) → normalised
/// (0, 1), (0.25, 0.25), (0.5, 0.125), (1, 0).
const ROUTES: [[f64; 2]; 4] = [[10.0, 100.0], [20.0, 40.0], [30.0, 30.0], [50.0, 20.0]];

#[test]
fn normalisation_by_own_ideal_and_nadir() {
    let f = normalize_front(&ROUTES);
    assert_eq!(
        f,
        vec![
            vec![0.0, 1.0],
            vec![0.25, 0.25],
            vec![0.5, 0.125],
            vec![1.0, 0.0]
        ]
    );
    // zero range → 0; negative values are fine
    let f = normalize_front(&[[-3.0, 2.0], [-1.0, 2.0]]);
    assert_eq!(f, vec![vec![0.0, 0.0], vec![1.0, 0.0]]);
    assert!(normalize_front::<[f64; 2]>(&[]).is_empty());
}

#[test]
fn weighted_sum_by_hand() {
    // b = (0.7, 0.3): sums 0.3, 0.25, 0.3875, 0.7 → route 1
    assert_eq!(weighted_sum(&ROUTES, &[0.7, 0.3]), Some(1));
    // b = (0, 1): only the second cost counts → route 3
    assert_eq!(weighted_sum(&ROUTES, &[0.0, 1.0]), Some(3));
    // b = (0.2, 0.8): sums 0.8, 0.25, 0.1 + 0.1 = 0.2, 0.2 + 0 = 0.2 — an
    // exact tie between routes 2 and 3, broken by the smaller first cost
    assert_eq!(weighted_sum(&ROUTES, &[0.2, 0.8]), Some(2));
}

#[test]
fn weighted_sum_ties_go_to_smaller_first_objective_then_lower_index() {
    // b = (1, 1): every point scores 1
    let f = [[2.0, 0.0], [0.0, 2.0], [0.0, 2.0]];
    assert_eq!(weighted_sum(&f, &[1.0, 1.0]), Some(1));
    let f = [[1.0, 1.0], [1.0, 1.0]];
    assert_eq!(weighted_sum(&f, &[0.5, 0.5]), Some(0));
}

#[test]
fn topsis_by_hand() {
    // b = (0.7, 0.3): v = (0, 0.3), (0.175, 0.075), (0.35, 0.0375), (0.7, 0);
    // A⁺ = (0, 0), A⁻ = (0.7, 0.3).
    // route 0: S⁺ = 0.3, S⁻ = 0.7 → C = 0.7
    // route 1: v − A⁻ = (−0.525, −0.225) = −3 (0.175, 0.075) → S⁻ = 3 S⁺ → C = 0.75
    // route 2: S⁺ = 0.35200, S⁻ = 0.4375 → C = 0.55415
    // route 3: S⁺ = 0.7, S⁻ = 0.3 → C = 0.3
    let c = topsis_closeness(&ROUTES, &[0.7, 0.3]).unwrap();
    let want = [0.7, 0.75, 0.554_145_951_798_586_5, 0.3];
    for (got, want) in c.iter().zip(want) {
        assert!((got - want).abs() < 1e-12, "{c:?}");
    }
    assert_eq!(topsis(&ROUTES, &[0.7, 0.3]), Some(1));
    // all weight on the first cost: C = 1 − F̂1 → route 0
    assert_eq!(topsis(&ROUTES, &[1.0, 0.0]), Some(0));
}

#[test]
fn topsis_identical_points_tie_to_lower_index() {
    let f = [[3.0, 3.0], [3.0, 3.0], [3.0, 3.0]];
    assert_eq!(topsis_closeness(&f, &[0.5, 0.5]).unwrap(), vec![0.0; 3]);
    assert_eq!(topsis(&f, &[0.5, 0.5]), Some(0));
}

#[test]
fn knee_two_objectives() {
    // obvious knee at (1, 1) on a convex front, raw scales differing by 100×
    let f = [
        [0.0, 1000.0],
        [0.5, 400.0],
        [1.0, 100.0],
        [4.0, 50.0],
        [10.0, 0.0],
    ];
    // normalised: (0,1), (.05,.4), (.1,.1), (.4,.05), (1,0); line x + y = 1;
    // distances (1 − x − y)/√2 = 0, .55/√2, .8/√2, .55/√2, 0
    assert_eq!(knee_point(&f), Some(2));
}

#[test]
fn knee_ties_and_concave_fronts() {
    // symmetric knees (dyadic, so the tie is exact): distances 0.5/√2 both;
    // the smaller first objective wins although it has the higher index
    let f = [[0.0, 1.0], [0.375, 0.125], [0.125, 0.375], [1.0, 0.0]];
    assert_eq!(knee_point(&f), Some(2));
    // concave front: interior points lie on the far side (negative distance),
    // the extremes tie at 0 and the smaller first objective wins
    let f = [[0.5, 0.9], [0.0, 1.0], [0.9, 0.5], [1.0, 0.0]];
    assert_eq!(knee_point(&f), Some(1));
}

#[test]
fn knee_two_objectives_degenerate_falls_back_to_ideal() {
    // (0, 0) is both extremes: no line; nearest to the ideal point wins
    let f = [[1.0, 0.5], [0.0, 0.0], [0.5, 1.0]];
    assert_eq!(knee_point(&f), Some(1));
    assert_eq!(knee_point(&[[4.0, 2.0]]), Some(0));
}

#[test]
fn knee_three_objectives() {
    // normalised points: the unit simplex corners, (.2,.2,.2) (distance
    // 0.4/√3 to x + y + z = 1, the knee), (.5,.5,.5) (far side) and
    // (.6,.1,.1) (0.2/√3). Raw objectives are scaled and shifted per axis.
    let scale = [10.0, 100.0, 0.5];
    let shift = [-5.0, 7.0, 0.0];
    let unit = [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.6, 0.1, 0.1],
        [0.5, 0.5, 0.5],
        [0.2, 0.2, 0.2],
    ];
    let raw: Vec<Vec<f64>> = unit
        .iter()
        .map(|p| (0..3).map(|k| p[k] * scale[k] + shift[k]).collect())
        .collect();
    assert_eq!(knee_point(&raw), Some(5));
    // four objectives, same construction
    let f = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [0.2, 0.2, 0.2, 0.1],
        [0.3, 0.3, 0.3, 0.3],
    ];
    assert_eq!(knee_point(&f), Some(4));
}

#[test]
fn knee_singular_hyperplane_falls_back_to_ideal() {
    // the third objective is constant: its normalised column is 0, the
    // extreme-point matrix is singular; nearest to the ideal (squared norms
    // 1, 1, 0.18, 0.37) is index 2
    let f = [
        [0.0, 1.0, 5.0],
        [1.0, 0.0, 5.0],
        [0.3, 0.3, 5.0],
        [0.6, 0.1, 5.0],
    ];
    assert_eq!(knee_point(&f), Some(2));
}

#[test]
fn empty_sets_and_errors() {
    let empty: Vec<Vec<f64>> = Vec::new();
    assert_eq!(weighted_sum(&empty, &[]), None);
    assert_eq!(topsis(&empty, &[1.0]), None);
    assert_eq!(knee_point(&empty), None);
    assert_eq!(try_knee_point(&empty), Ok(None));
    assert!(matches!(
        try_weighted_sum(&ROUTES, &[1.0]),
        Err(DecisionError::WeightCount {
            expected: 2,
            found: 1,
            ..
        })
    ));
    assert!(matches!(
        try_topsis(&ROUTES, &[1.0, -0.5]),
        Err(DecisionError::BadWeight { index: 1, .. })
    ));
    assert!(matches!(
        try_weighted_sum(&ROUTES, &[f64::NAN, 1.0]),
        Err(DecisionError::BadWeight { index: 0, .. })
    ));
    let ragged = vec![vec![1.0, 2.0], vec![1.0]];
    assert!(matches!(
        try_knee_point(&ragged),
        Err(DecisionError::DimensionMismatch {
            index: 1,
            expected: 2,
            found: 1,
            ..
        })
    ));
    let nan = vec![vec![1.0, 2.0], vec![f64::NAN, 1.0]];
    assert!(matches!(
        try_topsis(&nan, &[0.5, 0.5]),
        Err(DecisionError::NonFinite {
            index: 1,
            objective: 0,
            ..
        })
    ));
    assert_eq!(weighted_sum(&ROUTES, &[1.0]), None);
    let msg = try_weighted_sum(&ROUTES, &[1.0]).unwrap_err().to_string();
    assert!(msg.contains("1 weights given for 2 objectives"), "{msg}");
}

#[test]
fn rule_enum_dispatches_and_parses() {
    let w = [0.7, 0.3];
    for rule in DecisionRule::ALL {
        let parsed: DecisionRule = rule.to_string().parse().unwrap();
        assert_eq!(parsed, rule);
    }
    assert_eq!(
        DecisionRule::Weighted.choose(&ROUTES, &w),
        weighted_sum(&ROUTES, &w)
    );
    assert_eq!(
        DecisionRule::Topsis.choose(&ROUTES, &w),
        topsis(&ROUTES, &w)
    );
    assert_eq!(DecisionRule::Knee.choose(&ROUTES, &[]), knee_point(&ROUTES));
    let err = "Knee".parse::<DecisionRule>().unwrap_err();
    assert!(err.to_string().contains("\"Knee\""));
}

#[test]
fn solutions_can_be_chosen_from() {
    let s = |f: [f64; 2]| moo::Solution {
        x: vec![],
        objectives: f.to_vec(),
        constraints: vec![],
        violation: 0.0,
    };
    let pop: Vec<moo::Solution> = ROUTES.iter().map(|&f| s(f)).collect();
    assert_eq!(weighted_sum(&pop, &[0.7, 0.3]), Some(1));
    assert_eq!(topsis(&pop, &[0.7, 0.3]), Some(1));
}
