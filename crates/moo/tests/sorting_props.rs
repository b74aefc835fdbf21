//! Every sorting method equals the constrained-domination definition
//! (`moo::sorting::naive::reference_ranks`) on random inputs with ties,
//! duplicates and shared violations; plus fixed edge cases
//! (`algorithms.md` §5.1, §5.3; `architecture.md`, "Sorting under
//! constraints").

use moo::dominance::{constrained_dominance, Dominance};
use moo::sorting::naive::reference_ranks;
use moo::sorting::{fronts, nondominated, rank, rank_with, SortMethod};
use proptest::prelude::*;
use proptest::sample::Index;

const METHODS: [SortMethod; 5] = [
    SortMethod::Auto,
    SortMethod::DominanceMatrix,
    SortMethod::Sweep2d,
    SortMethod::EnsBs,
    SortMethod::Naive,
];

/// Ranks by literal peeling: front r is every remaining point that no other
/// remaining point constrained-dominates. Independent of the fast
/// non-dominated sort bookkeeping; used to check the reference itself.
fn peel_ranks(points: &[Vec<f64>], violations: Option<&[f64]>) -> Vec<usize> {
    let l = |i: usize| violations.map_or(0.0, |v| v[i]);
    let mut ranks = vec![usize::MAX; points.len()];
    let mut remaining: Vec<usize> = (0..points.len()).collect();
    let mut r = 0;
    while !remaining.is_empty() {
        let (front, rest): (Vec<usize>, Vec<usize>) = remaining.iter().partition(|&&j| {
            !remaining.iter().any(|&i| {
                constrained_dominance(&points[i], l(i), &points[j], l(j)) == Dominance::Dominates
            })
        });
        for &j in &front {
            ranks[j] = r;
        }
        remaining = rest;
        r += 1;
    }
    ranks
}

/// Point sets with M objectives: continuous values, a coarse integer grid
/// (many ties and duplicates) or a two-level grid (massive ties); some
/// points are copied over others to force exact duplicates.
fn point_set(
    m: std::ops::RangeInclusive<usize>,
    max_n: usize,
) -> impl Strategy<Value = Vec<Vec<f64>>> {
    (m, 0..=max_n, 0u8..4).prop_flat_map(|(m, n, kind)| {
        let value = match kind {
            0 => (0.0..1.0f64).boxed(),
            1 => (0u8..5).prop_map(f64::from).boxed(),
            2 => (0u8..2).prop_map(|v| f64::from(v) * 0.5).boxed(),
            // Negative values and -0.0 next to 0.0.
            _ => prop_oneof![Just(-0.0), Just(0.0), Just(-1.0), Just(3.5)].boxed(),
        };
        (
            prop::collection::vec(prop::collection::vec(value, m), n),
            prop::collection::vec((any::<Index>(), any::<Index>()), 0..=n / 3 + 1),
        )
            .prop_map(|(mut pts, copies)| {
                if !pts.is_empty() {
                    for (from, to) in copies {
                        let (f, t) = (from.index(pts.len()), to.index(pts.len()));
                        pts[t] = pts[f].clone();
                    }
                }
                pts
            })
    })
}

/// Violations for `n` points: mostly feasible, a few shared positive
/// values (so several infeasible points share a front), some arbitrary.
fn violations(n: usize) -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(
        prop_oneof![
            4 => Just(0.0),
            1 => Just(0.25),
            1 => Just(1.0),
            1 => 1e-9..5.0f64,
        ],
        n,
    )
}

fn with_optional_violations(
    m: std::ops::RangeInclusive<usize>,
    max_n: usize,
) -> impl Strategy<Value = (Vec<Vec<f64>>, Option<Vec<f64>>)> {
    point_set(m, max_n).prop_flat_map(|pts| {
        let n = pts.len();
        (Just(pts), prop::option::of(violations(n)))
    })
}

fn check_all_methods(pts: &[Vec<f64>], v: Option<&[f64]>) -> Result<(), TestCaseError> {
    let expected = reference_ranks(pts, v);
    for method in METHODS {
        let got = rank_with(method, pts, v);
        prop_assert_eq!(&got, &expected, "method {:?}", method);
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn every_method_equals_the_definition((pts, v) in with_optional_violations(2..=5, 300)) {
        check_all_methods(&pts, v.as_deref())?;
    }

    #[test]
    fn two_objectives_sweep_equals_the_definition((pts, v) in with_optional_violations(2..=2, 300)) {
        check_all_methods(&pts, v.as_deref())?;
    }

    #[test]
    fn one_objective_equals_the_definition((pts, v) in with_optional_violations(1..=1, 60)) {
        check_all_methods(&pts, v.as_deref())?;
    }

    #[test]
    fn reference_equals_literal_peeling((pts, v) in with_optional_violations(1..=4, 40)) {
        prop_assert_eq!(reference_ranks(&pts, v.as_deref()), peel_ranks(&pts, v.as_deref()));
    }

    #[test]
    fn fronts_partition_the_indices((pts, v) in with_optional_violations(2..=4, 80)) {
        let ranks = rank(&pts, v.as_deref());
        let fr = fronts(&ranks);
        let mut seen = vec![false; pts.len()];
        for (r, f) in fr.iter().enumerate() {
            prop_assert!(!f.is_empty());
            prop_assert!(f.windows(2).all(|w| w[0] < w[1]), "front {} not ascending", r);
            for &i in f {
                prop_assert_eq!(ranks[i], r);
                prop_assert!(!seen[i]);
                seen[i] = true;
            }
        }
        prop_assert!(seen.iter().all(|&s| s));
        let nd = nondominated(&pts, v.as_deref());
        prop_assert_eq!(nd, fr.first().cloned().unwrap_or_default());
    }
}

#[test]
fn empty_and_single_point() {
    let empty: Vec<Vec<f64>> = Vec::new();
    for method in METHODS {
        assert!(rank_with(method, &empty, None).is_empty());
        assert!(rank_with(method, &empty, Some(&[])).is_empty());
        assert_eq!(rank_with(method, &[[0.3, 0.1, 2.0]], None), vec![0]);
        assert_eq!(rank_with(method, &[[0.3, 0.1]], Some(&[4.0])), vec![0]);
    }
    assert!(fronts(&[]).is_empty());
    assert!(nondominated(&empty, None).is_empty());
}

#[test]
fn identical_points_share_front_zero() {
    for m in 1..=5 {
        let pts = vec![vec![0.5; m]; 70];
        for method in METHODS {
            assert_eq!(
                rank_with(method, &pts, None),
                vec![0; 70],
                "{method:?} M={m}"
            );
        }
    }
}

#[test]
fn all_infeasible_one_front_per_distinct_violation() {
    // Objectives are ignored among infeasible points: (0,0) with violation 2
    // comes after (9,9) with violation 1.
    let pts = [
        [0.0, 0.0],
        [9.0, 9.0],
        [5.0, 1.0],
        [1.0, 5.0],
        [0.0, 0.0],
        [3.0, 3.0],
    ];
    let v = [2.0, 1.0, 1.0, 3.0, 2.0, 1.0];
    let expected = vec![1, 0, 0, 2, 1, 0];
    for method in METHODS {
        assert_eq!(rank_with(method, &pts, Some(&v)), expected, "{method:?}");
    }
    assert_eq!(reference_ranks(&pts, Some(&v)), expected);
}

#[test]
fn infeasible_fronts_follow_every_feasible_front() {
    // Feasible: (0,2) ≺ (1,3) ≺ (2,4) → ranks 0, 1, 2; infeasible follow.
    let pts = [[2.0, 4.0], [0.0, 0.0], [0.0, 2.0], [1.0, 3.0], [0.0, 0.0]];
    let v = [0.0, 0.5, 0.0, 0.0, 0.1];
    for method in METHODS {
        assert_eq!(
            rank_with(method, &pts, Some(&v)),
            vec![2, 4, 0, 1, 3],
            "{method:?}"
        );
    }
}

#[test]
fn large_input_crosses_the_auto_threshold_and_parallel_rows() {
    // Deterministic grid with many ties: N = 700 exercises the parallel
    // matrix build and ENS-BS through Auto.
    let pts: Vec<Vec<f64>> = (0..700u32)
        .map(|i| {
            vec![
                f64::from(i * 37 % 23),
                f64::from(i * 11 % 17),
                f64::from(i * 7 % 13),
            ]
        })
        .collect();
    let v: Vec<f64> = (0..700u32)
        .map(|i| if i % 9 == 0 { f64::from(i % 4) } else { 0.0 })
        .collect();
    let expected = reference_ranks(&pts, Some(&v));
    for method in METHODS {
        assert_eq!(rank_with(method, &pts, Some(&v)), expected, "{method:?}");
    }
}

#[test]
fn dominance_matrix_is_thread_count_independent() {
    let pts: Vec<Vec<f64>> = (0..600u32)
        .map(|i| {
            vec![
                f64::from(i * 13 % 29),
                f64::from(i * 17 % 31),
                f64::from(i % 7),
            ]
        })
        .collect();
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| rank_with(SortMethod::DominanceMatrix, &pts, None))
    };
    assert_eq!(run(1), run(4));
}
