//! ZDT and DTLZ: objective values worked out by hand, Pareto-optimal
//! decision vectors mapping onto the analytic front, the front samples
//! (counts, equations, mutual non-dominance), the boxes, and the errors
//! for too few variables or objectives.

use benchmarks::sampling::simplex_lattice_count;
use benchmarks::{BenchmarkError, Dtlz, DtlzId, Zdt, ZdtId};
use moo::dominance::dominates;
use moo::{Evaluation, Problem};
use proptest::prelude::*;

fn eval(p: &dyn Problem, x: &[f64]) -> Vec<f64> {
    let mut e = Evaluation::new(p.n_obj(), 0);
    moo::evaluate_checked(p, x, &mut e).unwrap();
    e.objectives
}

fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

fn zdt_shape(id: ZdtId, f1: f64) -> f64 {
    match id {
        ZdtId::Zdt1 | ZdtId::Zdt4 => 1.0 - f1.sqrt(),
        ZdtId::Zdt2 | ZdtId::Zdt6 => 1.0 - f1 * f1,
        ZdtId::Zdt3 => 1.0 - f1.sqrt() - f1 * (10.0 * std::f64::consts::PI * f1).sin(),
    }
}

#[test]
fn zdt_values_at_hand_computed_points() {
    let ten_minus_root_ten = 10.0 - 10f64.sqrt();
    let ones30 = vec![1.0; 30];
    // g = 1 + 9·29/29 = 10, f1 = 1.
    let z1 = Zdt::standard(ZdtId::Zdt1);
    assert!(close(
        &eval(&z1, &ones30),
        &[1.0, ten_minus_root_ten],
        1e-14
    ));
    let z2 = Zdt::standard(ZdtId::Zdt2);
    assert!(close(&eval(&z2, &ones30), &[1.0, 9.9], 1e-14));
    // sin(10π) is 0 up to rounding.
    let z3 = Zdt::standard(ZdtId::Zdt3);
    assert!(close(
        &eval(&z3, &ones30),
        &[1.0, ten_minus_root_ten],
        1e-13
    ));
    // ZDT4: x_i = 0 gives x² − 10cos(0) = −10 each: g = 1 + 90 − 90 = 1.
    let z4 = Zdt::standard(ZdtId::Zdt4);
    let mut x = vec![0.0; 10];
    x[0] = 0.25;
    assert!(close(&eval(&z4, &x), &[0.25, 0.5], 1e-14));
    // x_i = 0.5: 0.25 − 10cos(2π) = −9.75 each: g = 91 − 87.75 = 3.25.
    let mut x = vec![0.5; 10];
    x[0] = 1.0;
    let g: f64 = 3.25;
    assert!(close(&eval(&z4, &x), &[1.0, g - g.sqrt()], 1e-13));
    // ZDT6 at x = 1: sin(6π) ≈ 0 so f1 = 1; g = 1 + 9 = 10.
    let z6 = Zdt::standard(ZdtId::Zdt6);
    assert!(close(&eval(&z6, &[1.0; 10]), &[1.0, 9.9], 1e-13));
    // x1 = 0: f1 = 1 − 1·0 = 1, g = 1, f2 = 0.
    let mut x = vec![0.0; 10];
    x[0] = 0.0;
    assert!(close(&eval(&z6, &x), &[1.0, 0.0], 1e-15));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn zdt_pareto_set_maps_onto_the_front(x1 in 0.0f64..=1.0) {
        for id in ZdtId::ALL {
            let p = Zdt::standard(id);
            let mut x = vec![0.0; p.n_var()];
            x[0] = x1;
            let f = eval(&p, &x);
            prop_assert!((f[1] - zdt_shape(id, f[0])).abs() < 1e-14, "{} {:?}", id.name(), f);
        }
    }

    #[test]
    fn dtlz_pareto_set_maps_onto_the_front(
        position in proptest::collection::vec(0.0f64..=1.0, 4),
        n_obj in 2usize..=5,
    ) {
        for id in DtlzId::ALL {
            let p = Dtlz::with_default_n_var(id, n_obj).unwrap();
            let mut x = vec![0.5; p.n_var()];
            x[..n_obj - 1].copy_from_slice(&position[..n_obj - 1]);
            let f = eval(&p, &x);
            prop_assert_eq!(f.len(), n_obj);
            prop_assert!(f.iter().all(|&v| v >= 0.0));
            if id == DtlzId::Dtlz1 {
                let sum: f64 = f.iter().sum();
                prop_assert!((sum - 0.5).abs() < 1e-14, "{:?}", f);
            } else {
                let r2: f64 = f.iter().map(|v| v * v).sum();
                prop_assert!((r2 - 1.0).abs() < 1e-14, "{} {:?}", id.name(), f);
            }
        }
    }
}

#[test]
fn dtlz_values_at_hand_computed_points() {
    // DTLZ1, M = 3, k = 5, x = 0: each distance term 0.25 − cos(−10π) =
    // −0.75, g = 100(5 − 3.75) = 125; only f3 = ½(1 − 0)(126) survives.
    let d1 = Dtlz::with_default_n_var(DtlzId::Dtlz1, 3).unwrap();
    assert!(close(&eval(&d1, &[0.0; 7]), &[0.0, 0.0, 63.0], 1e-12));
    // x1 = x2 = 1/2 with g = 0: (1/8, 1/8, 1/4).
    assert!(close(&eval(&d1, &[0.5; 7]), &[0.125, 0.125, 0.25], 1e-15));
    // DTLZ2, M = 3, k = 10, x = 1: g = 10/4; the angles are π/2.
    let d2 = Dtlz::with_default_n_var(DtlzId::Dtlz2, 3).unwrap();
    assert!(close(&eval(&d2, &[1.0; 12]), &[0.0, 0.0, 3.5], 1e-14));
    // DTLZ3, x = 0: g = 100(10 − 7.5) = 250, angles 0: (251, 0, 0).
    let d3 = Dtlz::with_default_n_var(DtlzId::Dtlz3, 3).unwrap();
    assert!(close(&eval(&d3, &[0.0; 12]), &[251.0, 0.0, 0.0], 1e-11));
    // DTLZ4 at x = 1/2: 0.5^100 ≈ 8e-31, so the point sits at (1, 0, 0),
    // where DTLZ2 would give (1/2, 1/2, √2/2).
    let d4 = Dtlz::with_default_n_var(DtlzId::Dtlz4, 3).unwrap();
    assert!(close(&eval(&d4, &[0.5; 12]), &[1.0, 0.0, 0.0], 1e-15));
    let half = std::f64::consts::FRAC_1_SQRT_2;
    assert!(close(&eval(&d2, &[0.5; 12]), &[0.5, 0.5, half], 1e-15));
}

#[test]
fn zdt_fronts_have_n_points_on_the_curve_and_are_non_dominated() {
    for id in ZdtId::ALL {
        let p = Zdt::standard(id);
        for n in [0, 1, 2, 10, 1000] {
            let front = p.reference_front(n).unwrap();
            assert_eq!(front.len(), n, "{}", id.name());
            for q in &front {
                assert!((q[1] - zdt_shape(id, q[0])).abs() < 1e-15);
            }
        }
        let front = p.reference_front(300).unwrap();
        for a in &front {
            for b in &front {
                assert!(!dominates(a, b), "{}: {a:?} dominates {b:?}", id.name());
            }
        }
    }
    // ZDT6 starts at the minimum of f1 and ends at (1, 0).
    let z6 = Zdt::standard(ZdtId::Zdt6).reference_front(5).unwrap();
    assert_eq!(z6[0][0], benchmarks::zdt::zdt6_f1_min());
    assert_eq!(z6[4], vec![1.0, 0.0]);
}

#[test]
fn zdt3_front_is_the_non_dominated_part_of_a_dense_curve() {
    // Brute force, independent of the piece computation: the running
    // minimum of h over a fine grid marks the non-dominated samples.
    let steps = 200_000;
    let mut best = f64::INFINITY;
    let mut in_front = Vec::new();
    for i in 0..=steps {
        let t = i as f64 / steps as f64;
        let v = zdt_shape(ZdtId::Zdt3, t);
        if v < best {
            best = v;
            in_front.push(t);
        }
    }
    // Every point of our sample lies within one grid step of a brute-force
    // non-dominated sample.
    let front = Zdt::standard(ZdtId::Zdt3).reference_front(1000).unwrap();
    for q in &front {
        let nearest = in_front
            .iter()
            .map(|t| (t - q[0]).abs())
            .fold(f64::INFINITY, f64::min);
        assert!(nearest <= 1.0 / steps as f64, "{q:?} is off the front");
    }
    // …and all five pieces are represented.
    let pieces = benchmarks::zdt::zdt3_front_pieces();
    assert_eq!(pieces.len(), 5);
    for (a, b) in pieces {
        assert!(front.iter().any(|q| q[0] > a && q[0] <= b));
    }
}

#[test]
fn dtlz_fronts_follow_the_count_rule() {
    for id in DtlzId::ALL {
        for n_obj in [2, 3, 5] {
            let p = Dtlz::with_default_n_var(id, n_obj).unwrap();
            for n in [1, 3, 10, 100, 500] {
                let front = p.reference_front(n).unwrap();
                let expected = (1..)
                    .map(|h| simplex_lattice_count(n_obj, h))
                    .take_while(|&c| c <= n)
                    .last()
                    .unwrap_or(n_obj);
                assert_eq!(front.len(), expected, "{} M {n_obj} n {n}", id.name());
                for q in &front {
                    assert!(q.iter().all(|&v| v >= 0.0));
                    if id == DtlzId::Dtlz1 {
                        assert!((q.iter().sum::<f64>() - 0.5).abs() < 1e-14);
                    } else {
                        assert!((q.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-14);
                    }
                }
                for (i, a) in front.iter().enumerate() {
                    for b in &front[i + 1..] {
                        assert!(!dominates(a, b) && !dominates(b, a) && a != b);
                    }
                }
            }
            assert!(p.reference_front(0).unwrap().is_empty());
        }
    }
    // M = 2 gives exactly n points; M = 3 and n = 91 is the 12-division set.
    let d2 = Dtlz::with_default_n_var(DtlzId::Dtlz2, 2).unwrap();
    assert_eq!(d2.reference_front(37).unwrap().len(), 37);
    let d1 = Dtlz::with_default_n_var(DtlzId::Dtlz1, 3).unwrap();
    assert_eq!(d1.reference_front(91).unwrap().len(), 91);
}

#[test]
fn boxes_are_the_usual_ones() {
    let z4 = Zdt::standard(ZdtId::Zdt4);
    assert_eq!(z4.n_var(), 10);
    assert_eq!((z4.bounds().lower()[0], z4.bounds().upper()[0]), (0.0, 1.0));
    for d in 1..10 {
        assert_eq!(
            (z4.bounds().lower()[d], z4.bounds().upper()[d]),
            (-5.0, 5.0)
        );
    }
    for id in [ZdtId::Zdt1, ZdtId::Zdt2, ZdtId::Zdt3, ZdtId::Zdt6] {
        let p = Zdt::standard(id);
        assert_eq!(p.n_var(), id.default_n_var());
        assert!(p.bounds().lower().iter().all(|&v| v == 0.0));
        assert!(p.bounds().upper().iter().all(|&v| v == 1.0));
    }
    assert_eq!(Zdt::standard(ZdtId::Zdt1).n_var(), 30);
    assert_eq!(Zdt::standard(ZdtId::Zdt6).n_var(), 10);
    let d = Dtlz::new(DtlzId::Dtlz3, 4, 9).unwrap();
    assert_eq!((d.n_obj(), d.n_var()), (4, 9));
    assert!(d.bounds().lower().iter().all(|&v| v == 0.0));
    assert!(d.bounds().upper().iter().all(|&v| v == 1.0));
}

#[test]
fn too_few_variables_or_objectives_are_errors() {
    assert_eq!(
        Zdt::new(ZdtId::Zdt1, 1).unwrap_err(),
        BenchmarkError::TooFewVariables {
            problem: "ZDT1".into(),
            n_var: 1,
            min: 2
        }
    );
    assert!(Zdt::new(ZdtId::Zdt4, 2).is_ok());
    let err = Dtlz::new(DtlzId::Dtlz2, 1, 10).unwrap_err();
    assert!(matches!(
        err,
        BenchmarkError::TooFewObjectives {
            n_obj: 1,
            min: 2,
            ..
        }
    ));
    let err = Dtlz::new(DtlzId::Dtlz2, 4, 3).unwrap_err();
    assert!(err
        .to_string()
        .contains("n_var = 3 is too small; expected n_var >= 4"));
    assert!(Dtlz::new(DtlzId::Dtlz2, 4, 4).is_ok());
    for id in benchmarks::UfId::ALL {
        let min = id.min_n_var();
        assert!(benchmarks::Uf::new(id, min - 1).is_err());
        assert!(benchmarks::Uf::new(id, min).is_ok());
    }
}
