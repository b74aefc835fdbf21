//! Property tests of the exact hypervolume (`algorithms.md` §6.5, §7):
//! monotonicity, invariance to order and duplicates, agreement with two
//! brute-force computations (inclusion–exclusion and a compressed grid) in
//! 2–7 objectives, and agreement between the production sweeps (3-D, 4-D,
//! 5-D, WFG above) and pure WFG (2-D base).
//!
//! Coordinates are drawn on the grid `{0, 1/64, …, 1}` so that ties,
//! duplicates and points on the boundary of the reference box are common,
//! and every non-empty HV increment is at least `64^-M` — far above rounding.

use pareto::indicators::hypervolume::hypervolume_wfg;
use pareto::indicators::{gd, gd_plus, hypervolume, igd, igd_plus};
use proptest::prelude::*;

/// Relative agreement of two HV values (absolute near 0).
fn assert_close(a: f64, b: f64, what: &str) {
    let scale = a.abs().max(b.abs()).max(1e-300);
    assert!(
        (a - b).abs() <= 1e-12 * scale.max(1e-3),
        "{what}: {a:e} vs {b:e} (diff {:e})",
        (a - b).abs()
    );
}

fn grid_point(m: usize) -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec((0u32..=64).prop_map(|k| f64::from(k) / 64.0), m)
}

/// A dimension, a set of up to `max_n` grid points and a reference point on
/// the grid between 40/64 and 1 (so some points lie beyond it or on it).
fn set_and_reference(max_n: usize) -> impl Strategy<Value = (Vec<Vec<f64>>, Vec<f64>)> {
    (2usize..=5).prop_flat_map(move |m| {
        (
            prop::collection::vec(grid_point(m), 0..=max_n),
            prop::collection::vec((40u32..=64).prop_map(|k| f64::from(k) / 64.0), m),
        )
    })
}

/// A set, the same set with up to 10 rows repeated and everything shuffled,
/// and a reference point.
fn shuffled_with_duplicates() -> impl Strategy<Value = (Vec<Vec<f64>>, Vec<Vec<f64>>, Vec<f64>)> {
    (
        set_and_reference(40),
        prop::collection::vec(any::<prop::sample::Index>(), 0..10),
    )
        .prop_flat_map(|((points, r), picks)| {
            let mut more = points.clone();
            if !points.is_empty() {
                for pick in &picks {
                    more.push(points[pick.index(points.len())].clone());
                }
            }
            (Just(points), Just(more).prop_shuffle(), Just(r))
        })
}

fn strictly_dominates(p: &[f64], r: &[f64]) -> bool {
    p.iter().zip(r).all(|(a, b)| a < b)
}

/// HV by inclusion–exclusion over all non-empty subsets of the points that
/// strictly dominate r: `Σ_S (−1)^{|S|+1} Π_k (r_k − max_{p ∈ S} p_k)`.
fn inclusion_exclusion(points: &[Vec<f64>], r: &[f64]) -> f64 {
    let pts: Vec<&Vec<f64>> = points.iter().filter(|p| strictly_dominates(p, r)).collect();
    let n = pts.len();
    let mut total = 0.0;
    for mask in 1u32..(1 << n) {
        let mut corner = vec![f64::NEG_INFINITY; r.len()];
        for (i, p) in pts.iter().enumerate() {
            if mask & (1 << i) != 0 {
                for (c, v) in corner.iter_mut().zip(p.iter()) {
                    *c = c.max(*v);
                }
            }
        }
        let volume: f64 = corner.iter().zip(r).map(|(c, r)| r - c).product();
        total += if mask.count_ones() % 2 == 1 {
            volume
        } else {
            -volume
        };
    }
    total
}

/// HV by coordinate compression: the distinct coordinates of the qualifying
/// points (and r) cut the box into cells; a cell counts when some point
/// weakly dominates its lower corner.
fn grid_volume(points: &[Vec<f64>], r: &[f64]) -> f64 {
    let pts: Vec<&Vec<f64>> = points.iter().filter(|p| strictly_dominates(p, r)).collect();
    let m = r.len();
    let cuts: Vec<Vec<f64>> = (0..m)
        .map(|k| {
            let mut c: Vec<f64> = pts.iter().map(|p| p[k]).chain([r[k]]).collect();
            c.sort_by(f64::total_cmp);
            c.dedup();
            c
        })
        .collect();
    let mut index = vec![0usize; m];
    let mut total = 0.0;
    if cuts.iter().any(|c| c.len() < 2) {
        return 0.0;
    }
    loop {
        let lower: Vec<f64> = (0..m).map(|k| cuts[k][index[k]]).collect();
        if pts
            .iter()
            .any(|p| p.iter().zip(&lower).all(|(a, b)| a <= b))
        {
            total += (0..m)
                .map(|k| cuts[k][index[k] + 1] - cuts[k][index[k]])
                .product::<f64>();
        }
        // odometer over cells
        let mut k = 0;
        loop {
            index[k] += 1;
            if index[k] + 1 < cuts[k].len() {
                break;
            }
            index[k] = 0;
            k += 1;
            if k == m {
                return total;
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn matches_inclusion_exclusion_and_grid((points, r) in set_and_reference(8)) {
        let hv = hypervolume(&points, &r);
        assert_close(hv, inclusion_exclusion(&points, &r), "inclusion-exclusion");
        assert_close(hv, grid_volume(&points, &r), "grid");
        assert_close(hypervolume_wfg(&points, &r).unwrap(), hv, "pure WFG");
    }

    #[test]
    fn adding_a_point_never_decreases_and_an_undominated_one_increases(
        (points, r) in set_and_reference(10),
        seed in prop::collection::vec(0u32..=64, 5),
    ) {
        let m = r.len();
        let p: Vec<f64> = seed[..m].iter().map(|&k| f64::from(k) / 64.0).collect();
        let before = hypervolume(&points, &r);
        let mut more = points.clone();
        more.push(p.clone());
        let after = hypervolume(&more, &r);
        prop_assert!(after >= before - 1e-12 * before.abs(), "{after} < {before}");
        let weakly_dominated = points.iter().any(|q| q.iter().zip(&p).all(|(a, b)| a <= b));
        if !weakly_dominated && strictly_dominates(&p, &r) {
            // the smallest possible increment on this grid is 64^-M
            prop_assert!(after - before >= 0.5 * 64f64.powi(-(m as i32)),
                "undominated point inside r: {before} -> {after}");
        }
        if weakly_dominated || !strictly_dominates(&p, &r) {
            assert_close(after, before, "dominated or outside point");
        }
    }

    #[test]
    fn invariant_to_order_and_duplicates((points, shuffled, r) in shuffled_with_duplicates()) {
        assert_close(hypervolume(&shuffled, &r), hypervolume(&points, &r), "shuffled with duplicates");
    }

    #[test]
    fn sweep_and_wfg_bases_agree_on_larger_sets((points, r) in set_and_reference(60)) {
        assert_close(hypervolume(&points, &r), hypervolume_wfg(&points, &r).unwrap(), "3-D base vs 2-D base");
    }

    #[test]
    fn six_and_seven_objectives_match_inclusion_exclusion(
        (points, r) in (6usize..=7).prop_flat_map(|m| (
            prop::collection::vec(grid_point(m), 0..=7),
            prop::collection::vec((40u32..=64).prop_map(|k| f64::from(k) / 64.0), m),
        )),
    ) {
        let hv = hypervolume(&points, &r);
        assert_close(hv, inclusion_exclusion(&points, &r), "6/7-D inclusion-exclusion");
        assert_close(hv, hypervolume_wfg(&points, &r).unwrap(), "6/7-D pure WFG");
    }

    #[test]
    fn three_d_sweep_equals_pure_wfg(
        points in prop::collection::vec(prop::collection::vec(-1.0f64..1.0, 3), 0..80),
        r in prop::collection::vec(0.0f64..1.5, 3),
    ) {
        assert_close(hypervolume(&points, &r), hypervolume_wfg(&points, &r).unwrap(), "hv3d vs WFG");
    }

    #[test]
    fn distance_indicators_of_a_set_against_itself_are_zero(
        points in (1usize..=6).prop_flat_map(|m|
            prop::collection::vec(prop::collection::vec(-10.0f64..10.0, m), 1..60)),
    ) {
        prop_assert_eq!(igd(&points, &points), 0.0);
        prop_assert_eq!(igd_plus(&points, &points), 0.0);
        prop_assert_eq!(gd(&points, &points), 0.0);
        prop_assert_eq!(gd_plus(&points, &points), 0.0);
    }
}

#[test]
fn brute_force_helpers_agree_on_a_hand_case() {
    // Guards the test oracles themselves: three unit-corner boxes, HV 0.5.
    let p = vec![
        vec![0.0, 0.5, 0.5],
        vec![0.5, 0.0, 0.5],
        vec![0.5, 0.5, 0.0],
    ];
    let r = [1.0, 1.0, 1.0];
    assert_eq!(inclusion_exclusion(&p, &r), 0.5);
    assert_eq!(grid_volume(&p, &r), 0.5);
    assert_eq!(hypervolume(&p, &r), 0.5);
}

#[test]
fn edge_cases() {
    let empty: Vec<Vec<f64>> = Vec::new();
    assert_eq!(hypervolume(&empty, &[1.0, 1.0]), 0.0);
    // a point equal to r, or on its boundary, contributes nothing
    assert_eq!(hypervolume(&[[1.0, 1.0], [0.5, 1.0]], &[1.0, 1.0]), 0.0);
    assert_eq!(hypervolume(&[[0.25], [0.5]], &[1.0]), 0.75);
    assert_eq!(hypervolume(&[[0.5; 6]], &[1.0; 6]), 0.5f64.powi(6));
    // negative coordinates are fine
    assert_eq!(hypervolume(&[[-1.0, -1.0, -1.0, -1.0]], &[0.0; 4]), 1.0);
    // errors are typed in the checked form, NaN in the plain one
    use pareto::indicators::try_hypervolume;
    use pareto::IndicatorError;
    assert!(matches!(
        try_hypervolume(&[[0.0, 0.0, 0.0]], &[1.0, 1.0]),
        Err(IndicatorError::DimensionMismatch {
            index: 0,
            expected: 2,
            found: 3,
            ..
        })
    ));
    assert!(matches!(
        try_hypervolume(&[[0.0, f64::NAN]], &[1.0, 1.0]),
        Err(IndicatorError::NonFinite { objective: 1, .. })
    ));
    assert!(matches!(
        try_hypervolume(&empty, &[]),
        Err(IndicatorError::NoObjectives { .. })
    ));
    assert!(matches!(
        try_hypervolume(&empty, &[1.0, f64::INFINITY]),
        Err(IndicatorError::NonFinite { .. })
    ));
    assert!(hypervolume(&[[0.0, 0.0, 0.0]], &[1.0, 1.0]).is_nan());
}

#[test]
fn moo_solutions_are_point_sets() {
    let s = |f: Vec<f64>| moo::Solution {
        x: vec![0.0],
        objectives: f,
        constraints: vec![],
        violation: 0.0,
    };
    let pop = vec![s(vec![1.0, 3.0]), s(vec![2.0, 2.0]), s(vec![3.0, 1.0])];
    assert_eq!(hypervolume(&pop, &[4.0, 4.0]), 6.0);
    let reference = vec![vec![1.0, 3.0], vec![3.0, 1.0]];
    assert_eq!(gd(&pop, &reference), 2f64.sqrt() / 3.0);
}
