//! The UF formulas and the UF fronts agree: points of each problem's
//! analytic Pareto set (CEC 2009 report CES-487) evaluate to objective
//! vectors on the analytic front, and the distance terms vanish exactly
//! there. Complements the pygmo oracle with a check of the front shapes.

use std::f64::consts::PI;

use benchmarks::{Uf, UfId};
use moo::{Evaluation, Problem};
use proptest::prelude::*;

/// The Pareto-set point of UF`id` with free parameters `t1` (= x1) and,
/// for UF8–UF10, `t2` (= x2).
fn pareto_point(id: UfId, n: usize, t1: f64, t2: f64) -> Vec<f64> {
    let nf = n as f64;
    let mut x = vec![0.0; n];
    x[0] = t1;
    let three = matches!(id, UfId::Uf8 | UfId::Uf9 | UfId::Uf10);
    if three {
        x[1] = t2;
    }
    let start = if three { 3 } else { 2 };
    for j in start..=n {
        let jf = j as f64;
        x[j - 1] = match id {
            UfId::Uf2 => {
                let a = 0.3 * t1 * t1 * (24.0 * PI * t1 + 4.0 * jf * PI / nf).cos() + 0.6 * t1;
                let phase = 6.0 * PI * t1 + jf * PI / nf;
                if j % 2 == 0 {
                    a * phase.sin()
                } else {
                    a * phase.cos()
                }
            }
            UfId::Uf3 => t1.powf(0.5 * (1.0 + 3.0 * (jf - 2.0) / (nf - 2.0))),
            UfId::Uf8 | UfId::Uf9 | UfId::Uf10 => 2.0 * t2 * (2.0 * PI * t1 + jf * PI / nf).sin(),
            _ => (6.0 * PI * t1 + jf * PI / nf).sin(),
        };
    }
    x
}

fn objectives(p: &Uf, x: &[f64]) -> Vec<f64> {
    let mut e = Evaluation::for_problem(p);
    moo::evaluate_checked(p, x, &mut e).unwrap();
    e.objectives
}

/// How far `f` is from UF`id`'s analytic front equation.
fn front_residual(id: UfId, f: &[f64]) -> f64 {
    match id {
        UfId::Uf1 | UfId::Uf2 | UfId::Uf3 => (f[1] - (1.0 - f[0].sqrt())).abs(),
        UfId::Uf4 => (f[1] - (1.0 - f[0] * f[0])).abs(),
        UfId::Uf5 | UfId::Uf6 | UfId::Uf7 => (f[1] - (1.0 - f[0])).abs(),
        UfId::Uf8 | UfId::Uf10 => (f.iter().map(|v| v * v).sum::<f64>() - 1.0).abs(),
        UfId::Uf9 => (f.iter().sum::<f64>() - 1.0).abs(),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn pareto_set_maps_onto_the_front(
        t1 in 0.0f64..=1.0,
        t2 in 0.0f64..=1.0,
        i in 0usize..=20,
        n in prop_oneof![Just(30usize), 5usize..40],
    ) {
        for id in UfId::ALL {
            // x1 is restricted where the front is disconnected.
            let x1 = match id {
                UfId::Uf5 => i as f64 / 20.0,
                UfId::Uf6 if t1 < 0.1 => 0.0,
                UfId::Uf6 if t1 < 0.55 => 0.25 + 0.25 * (t1 - 0.1) / 0.45,
                UfId::Uf6 => 0.75 + 0.25 * (t1 - 0.55) / 0.45,
                UfId::Uf9 => if t1 < 0.5 { t1 / 2.0 } else { 0.5 + t1 / 2.0 },
                _ => t1,
            };
            let x1 = x1.min(1.0);
            let p = Uf::new(id, n).unwrap();
            let x = pareto_point(id, n, x1, t2);
            prop_assert!(p.bounds().contains(&x), "{} x outside the box", id.name());
            let f = objectives(&p, &x);
            // sin(2Nπ·i/20) and the cosine products are 0 or 1 only up to
            // rounding, hence a few ulps of slack.
            let residual = front_residual(id, &f);
            prop_assert!(residual < 1e-13, "{} x1 {x1} t2 {t2}: f {f:?}, residual {residual:e}", id.name());
            prop_assert!(f.iter().all(|&v| v > -1e-15 && v < 1.0 + 1e-13), "{} {f:?}", id.name());
        }
    }
}

#[test]
fn off_the_pareto_set_every_objective_is_worse() {
    // Moving one distance variable away from the Pareto set raises the
    // objective of its index group and leaves the others unchanged.
    let n = 30;
    for id in UfId::ALL {
        let p = Uf::new(id, n).unwrap();
        let x = pareto_point(id, n, 0.3, 0.6);
        let on = objectives(&p, &x);
        let mut moved = x.clone();
        let j = 12; // 1-based: even (J2) for 2 objectives, j ≡ 0 (J3) for 3.
        moved[j - 1] += 0.05;
        let off = objectives(&p, &moved);
        let group = if p.n_obj() == 2 { 1 } else { 2 };
        for k in 0..p.n_obj() {
            if k == group {
                assert!(
                    off[k] > on[k] + 1e-6,
                    "{}: f{} {} vs {}",
                    id.name(),
                    k + 1,
                    off[k],
                    on[k]
                );
            } else {
                assert_eq!(off[k], on[k], "{}: f{} changed", id.name(), k + 1);
            }
        }
    }
}
