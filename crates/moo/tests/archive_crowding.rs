//! Crowding distance (`algorithms.md` §5.2), truncation by crowding and the
//! bounded archive (§3.4.5): hand-computed distances, invariances, archive
//! invariants, and iterative truncation against a slow reference that
//! recomputes every distance after each removal.

use moo::archive::Archive;
use moo::crowding::{crowding_distance, truncate_by_crowding, Truncation};
use moo::dominance::{compare, constrained_dominance, Dominance};
use moo::sorting::naive::reference_ranks;
use moo::{Evaluation, Solution};
use proptest::prelude::*;

const INF: f64 = f64::INFINITY;

fn sol(f: &[f64], violation: f64) -> Solution {
    Solution::new(
        f.to_vec(),
        Evaluation {
            objectives: f.to_vec(),
            constraints: vec![violation],
        },
    )
}

// ---------------------------------------------------------------- crowding

#[test]
fn crowding_hand_computed_with_a_zero_range_objective() {
    // f3 is constant: it adds 0 and gives no boundary ∞.
    let front = [
        [0.0, 5.0, 1.0],
        [1.0, 3.0, 1.0],
        [3.0, 1.0, 1.0],
        [4.0, 0.0, 1.0],
    ];
    let d = crowding_distance(&front);
    assert_eq!(
        d,
        vec![INF, 3.0 / 4.0 + 4.0 / 5.0, 3.0 / 4.0 + 3.0 / 5.0, INF]
    );
}

#[test]
fn crowding_ties_are_broken_by_index() {
    // f1 = 0, 0, 1, 2: index 0 is the f1 boundary, index 1 interior with
    // (1 − 0)/2. f2 = 2, 2, 1, 0 sorted: 3, 2, 0, 1 → index 1 is the f2
    // boundary (∞), index 0 interior with (2 − 1)/2.
    let front = [[0.0, 2.0], [0.0, 2.0], [1.0, 1.0], [2.0, 0.0]];
    assert_eq!(
        crowding_distance(&front),
        vec![INF, INF, 2.0 / 2.0 + 2.0 / 2.0, INF]
    );
    // Reversing the duplicates' roles: the boundaries follow the index order.
    let front = [[1.0, 1.0], [0.0, 2.0], [0.0, 2.0], [2.0, 0.0], [0.5, 1.5]];
    let d = crowding_distance(&front);
    // f1 sorted: 1(0), 2(0), 4(0.5), 0(1), 3(2); range 2.
    // f2 sorted: 3(0), 0(1), 4(1.5), 1(2), 2(2); range 2.
    assert_eq!(d[1], INF);
    assert_eq!(d[2], INF);
    assert_eq!(d[3], INF);
    assert_eq!(d[0], (2.0 - 0.5) / 2.0 + (1.5 - 0.0) / 2.0);
    assert_eq!(d[4], (1.0 - 0.0) / 2.0 + (2.0 - 1.0) / 2.0);
}

#[test]
fn crowding_of_small_and_degenerate_fronts() {
    assert!(crowding_distance::<Vec<f64>>(&[]).is_empty());
    assert_eq!(crowding_distance(&[[3.0, 1.0]]), vec![INF]);
    assert_eq!(crowding_distance(&[[3.0, 1.0], [3.0, 1.0]]), vec![INF, INF]);
    // All identical: every range is 0, so every distance is 0.
    assert_eq!(crowding_distance(&[[1.0, 1.0]; 4]), vec![0.0; 4]);
}

#[test]
#[should_panic(expected = "point 1 objective 0 = NaN")]
fn crowding_rejects_non_finite_objectives() {
    crowding_distance(&[[0.0, 1.0], [f64::NAN, 0.0], [1.0, 0.0]]);
}

/// Fronts of `l` points with M objectives on an integer grid.
fn grid_front() -> impl Strategy<Value = Vec<Vec<f64>>> {
    (2usize..=4, 0usize..=30).prop_flat_map(|(m, l)| {
        prop::collection::vec(prop::collection::vec((0u8..20).prop_map(f64::from), m), l)
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    #[test]
    fn crowding_invariant_to_exact_translation_and_scaling(
        front in grid_front(),
        k in 0usize..4,
        shift in -50i32..50,
        power in -3i32..6,
    ) {
        // Scaling by a power of two and shifting by an integer is exact on
        // grid values, so the distances must be bit-identical.
        let m = front.first().map_or(0, Vec::len);
        let k = k % m.max(1);
        let scale = 2f64.powi(power);
        let moved: Vec<Vec<f64>> = front
            .iter()
            .map(|p| {
                let mut q = p.clone();
                if m > 0 {
                    q[k] = q[k] * scale + f64::from(shift);
                }
                q
            })
            .collect();
        prop_assert_eq!(crowding_distance(&front), crowding_distance(&moved));
    }

    #[test]
    fn crowding_invariant_to_general_affine_maps(
        front in grid_front(),
        scale in 0.01f64..100.0,
        shift in -1e3f64..1e3,
    ) {
        let moved: Vec<Vec<f64>> = front
            .iter()
            .map(|p| p.iter().map(|v| v * scale + shift).collect())
            .collect();
        let (a, b) = (crowding_distance(&front), crowding_distance(&moved));
        for (x, y) in a.iter().zip(&b) {
            if x.is_infinite() {
                prop_assert!(y.is_infinite());
            } else {
                prop_assert!((x - y).abs() <= 1e-9 * x.abs().max(1.0), "{} vs {}", x, y);
            }
        }
    }
}

// -------------------------------------------------------------- truncation

/// Smallest distance, ties → highest index.
fn most_crowded(distance: &[f64]) -> usize {
    let mut best = 0;
    for (i, &d) in distance.iter().enumerate() {
        if d <= distance[best] {
            best = i;
        }
    }
    best
}

/// Iterative truncation the slow way: recompute all distances after every
/// removal.
fn slow_iterative(points: &[Vec<f64>], keep: usize) -> Vec<usize> {
    let mut alive: Vec<usize> = (0..points.len()).collect();
    while alive.len() > keep {
        let subset: Vec<&Vec<f64>> = alive.iter().map(|&i| &points[i]).collect();
        let d = crowding_distance(&subset);
        alive.remove(most_crowded(&d));
    }
    alive
}

/// One-shot truncation the slow way: distances computed once, then remove
/// the most crowded survivor (ties → highest index) until `keep` are left.
fn slow_one_shot(points: &[Vec<f64>], keep: usize) -> Vec<usize> {
    let d = crowding_distance(points);
    let mut alive: Vec<usize> = (0..points.len()).collect();
    while alive.len() > keep {
        let ds: Vec<f64> = alive.iter().map(|&i| d[i]).collect();
        alive.remove(most_crowded(&ds));
    }
    alive
}

/// Non-dominated 2-D fronts (distinct points on a convex curve with random
/// spacing), 3-D fronts on the simplex, or arbitrary grid sets with ties and
/// duplicates.
fn truncation_input() -> impl Strategy<Value = Vec<Vec<f64>>> {
    prop_oneof![
        prop::collection::btree_set(0u32..10_000, 1..120).prop_map(|xs| {
            xs.into_iter()
                .map(|x| {
                    let t = f64::from(x) / 10_000.0;
                    vec![t, 1.0 - t.sqrt()]
                })
                .collect()
        }),
        prop::collection::vec((0.0..1.0f64, 0.0..1.0f64), 1..120).prop_map(|uv| {
            uv.into_iter()
                .map(|(u, v)| {
                    let (a, b) = if u + v > 1.0 {
                        (1.0 - u, 1.0 - v)
                    } else {
                        (u, v)
                    };
                    vec![a, b, 1.0 - a - b]
                })
                .collect()
        }),
        grid_front(),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    #[test]
    fn iterative_truncation_equals_slow_reference(points in truncation_input(), frac in 0.0f64..1.0) {
        let keep = (frac * points.len() as f64) as usize;
        prop_assert_eq!(
            truncate_by_crowding(&points, keep, Truncation::Iterative),
            slow_iterative(&points, keep)
        );
    }

    #[test]
    fn one_shot_truncation_equals_slow_reference(points in truncation_input(), frac in 0.0f64..1.0) {
        let keep = (frac * points.len() as f64) as usize;
        prop_assert_eq!(
            truncate_by_crowding(&points, keep, Truncation::OneShot),
            slow_one_shot(&points, keep)
        );
    }
}

#[test]
fn iterative_spreads_better_than_one_shot_on_an_even_front() {
    // 17 points spaced exactly 1/16 apart, cut to 9. One-shot sees 15 equal
    // interior distances and removes the 8 highest indices, leaving a gap of
    // 9/16; iterative pruning re-evaluates after each removal (each removal
    // makes its neighbours less crowded) and keeps every other point.
    let pts: Vec<Vec<f64>> = (0..=16)
        .map(|i| {
            let x = f64::from(i) / 16.0;
            vec![x, 1.0 - x]
        })
        .collect();
    let it = truncate_by_crowding(&pts, 9, Truncation::Iterative);
    let os = truncate_by_crowding(&pts, 9, Truncation::OneShot);
    assert_eq!(it, (0..=16).step_by(2).collect::<Vec<_>>());
    assert_eq!(os, (0..8).chain([16]).collect::<Vec<_>>());
}

// ----------------------------------------------------------------- archive

#[test]
fn zero_capacity_is_an_error() {
    let e = Archive::new(0, Truncation::Iterative).unwrap_err();
    assert!(e.to_string().contains("capacity"), "{e}");
    assert_eq!(Truncation::default(), Truncation::Iterative);
}

#[test]
fn empty_archive() {
    let a = Archive::new(3, Truncation::OneShot).unwrap();
    assert!(a.is_empty());
    assert_eq!(a.len(), 0);
    assert_eq!(a.ideal_point(), None);
    assert_eq!(a.objectives().count(), 0);
    assert!(a.into_members().is_empty());
}

#[test]
fn feasible_candidate_evicts_every_infeasible_member() {
    let mut a = Archive::new(10, Truncation::Iterative).unwrap();
    a.insert_all([
        sol(&[0.0, 0.0], 1.0),
        sol(&[-1.0, 5.0], 1.0),
        sol(&[5.0, -1.0], 1.0),
    ]);
    assert_eq!(a.len(), 3);
    a.insert_all([sol(&[9.0, 9.0], 0.0)]);
    assert_eq!(a.len(), 1);
    assert_eq!(a.members()[0].objectives, vec![9.0, 9.0]);
    // An infeasible candidate never enters an archive with a feasible member.
    a.insert_all([sol(&[-9.0, -9.0], 1e-12)]);
    assert_eq!(a.len(), 1);
}

#[test]
fn all_infeasible_keeps_only_the_minimum_violation() {
    let mut a = Archive::new(10, Truncation::Iterative).unwrap();
    a.insert_all([
        sol(&[0.0, 1.0], 3.0),
        sol(&[1.0, 0.0], 2.0),
        sol(&[5.0, 5.0], 2.0),
        sol(&[5.0, 5.0], 2.0),
        sol(&[0.0, 0.0], 4.0),
    ]);
    let kept: Vec<(Vec<f64>, f64)> = a
        .members()
        .iter()
        .map(|s| (s.objectives.clone(), s.violation))
        .collect();
    // Same violation: neither dominates, the exact duplicate is dropped.
    assert_eq!(kept, vec![(vec![1.0, 0.0], 2.0), (vec![5.0, 5.0], 2.0)]);
}

#[test]
fn duplicate_keeps_the_existing_member() {
    let mut a = Archive::new(10, Truncation::Iterative).unwrap();
    let mut first = sol(&[1.0, 2.0], 0.0);
    first.x = vec![1.0];
    let mut second = sol(&[1.0, 2.0], 0.0);
    second.x = vec![2.0];
    a.insert_all([first]);
    a.insert_all([second]);
    assert_eq!(a.len(), 1);
    assert_eq!(a.members()[0].x, vec![1.0]);
}

#[test]
fn truncation_keeps_both_extremes_of_a_2d_front() {
    for mode in [Truncation::Iterative, Truncation::OneShot] {
        for cap in [2, 3, 7, 50] {
            let mut a = Archive::new(cap, mode).unwrap();
            // 200 points on a concave front, inserted in a scrambled order.
            let cands: Vec<Solution> = (0..200u32)
                .map(|i| {
                    let t = f64::from(i * 73 % 200) / 199.0;
                    sol(&[t, 1.0 - t * t], 0.0)
                })
                .collect();
            a.insert_all(cands);
            assert_eq!(a.len(), cap);
            let has = |f: [f64; 2]| a.objectives().any(|o| o == f);
            assert!(has([0.0, 1.0]) && has([1.0, 0.0]), "{mode:?} cap {cap}");
            assert_eq!(a.ideal_point(), Some(vec![0.0, 0.0]));
        }
    }
}

/// Batches of candidates: 2–3 objectives on a coarse grid (many duplicates
/// and ties) or continuous, some infeasible with shared violations.
fn batches() -> impl Strategy<Value = Vec<Vec<(Vec<f64>, f64)>>> {
    (2usize..=3, any::<bool>()).prop_flat_map(|(m, grid)| {
        let value = if grid {
            (0u8..6).prop_map(f64::from).boxed()
        } else {
            (0.0..1.0f64).boxed()
        };
        let violation = prop_oneof![6 => Just(0.0), 1 => Just(0.5), 1 => Just(2.0)];
        prop::collection::vec(
            prop::collection::vec((prop::collection::vec(value, m), violation), 0..60),
            1..5,
        )
    })
}

fn assert_archive_invariants(a: &Archive) -> Result<(), TestCaseError> {
    prop_assert!(a.len() <= a.capacity());
    let ms = a.members();
    for i in 0..ms.len() {
        for j in 0..ms.len() {
            if i != j {
                let rel = compare(&ms[i], &ms[j]);
                prop_assert!(
                    rel == Dominance::NonDominated,
                    "members {} and {}: {:?}",
                    i,
                    j,
                    rel
                );
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn unbounded_archive_is_the_nondominated_set_of_everything_inserted(bs in batches()) {
        let mut a = Archive::new(usize::MAX, Truncation::Iterative).unwrap();
        let mut seen: Vec<(Vec<f64>, f64)> = Vec::new();
        for batch in bs {
            a.insert_all(batch.iter().map(|(f, v)| sol(f, *v)));
            seen.extend(batch);
            assert_archive_invariants(&a)?;
            // Expected: rank-0 points of everything seen, first copy of each
            // duplicate, survivors of older batches before newer ones —
            // which is the order of first appearance.
            let pts: Vec<&Vec<f64>> = seen.iter().map(|(f, _)| f).collect();
            let vs: Vec<f64> = seen.iter().map(|(_, v)| *v).collect();
            let ranks = reference_ranks(&pts, Some(&vs));
            let mut expected: Vec<(Vec<f64>, f64)> = Vec::new();
            for (i, (f, v)) in seen.iter().enumerate() {
                let dup = expected.iter().any(|(g, w)| {
                    constrained_dominance(f, *v, g, *w) == Dominance::Equal
                });
                if ranks[i] == 0 && !dup {
                    expected.push((f.clone(), *v));
                }
            }
            let got: Vec<(Vec<f64>, f64)> =
                a.members().iter().map(|s| (s.objectives.clone(), s.violation)).collect();
            prop_assert_eq!(got, expected);
        }
    }

    #[test]
    fn bounded_archive_invariants(bs in batches(), cap in 1usize..25, one_shot in any::<bool>()) {
        let mode = if one_shot { Truncation::OneShot } else { Truncation::Iterative };
        let mut a = Archive::new(cap, mode).unwrap();
        let mut any_feasible = false;
        let mut min_violation = f64::INFINITY;
        for batch in bs {
            let before: Vec<Solution> = a.members().to_vec();
            a.insert_all(batch.iter().map(|(f, v)| sol(f, *v)));
            assert_archive_invariants(&a)?;
            any_feasible |= batch.iter().any(|(_, v)| *v == 0.0);
            min_violation = batch.iter().map(|(_, v)| *v).fold(min_violation, f64::min);
            if any_feasible {
                prop_assert!(a.members().iter().all(Solution::is_feasible));
            } else if !a.is_empty() {
                prop_assert!(a.members().iter().all(|s| s.violation == min_violation));
            }
            // The result equals truncating ND_c(before ∪ batch) directly.
            let mut unbounded = Archive::new(usize::MAX, mode).unwrap();
            unbounded.insert_all(before.into_iter().chain(batch.iter().map(|(f, v)| sol(f, *v))));
            let nd: Vec<Solution> = unbounded.into_members();
            let kept = truncate_by_crowding(&nd, cap, mode);
            let expected: Vec<&[f64]> = kept.iter().map(|&i| nd[i].objectives.as_slice()).collect();
            let got: Vec<&[f64]> = a.objectives().collect();
            prop_assert_eq!(got, expected);
        }
    }
}
