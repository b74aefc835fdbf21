//! Refinement of a chosen path (issue 14, item 4): a bounded compass (coordinate pattern)
//! search in the decision space — Kolda, Lewis & Torczon 2003, "Optimization by direct search:
//! new perspectives on some classical and modern methods", SIAM Review 45(3), §3 (compass
//! search, Algorithm 3.2) — on the lexicographic key `(violation, scalar cost)` of spec
//! `uav-model.md` §7, staying inside the problem's bounds.
//!
//! Every trial is one counted evaluation; the search stops when the evaluation budget is spent or
//! every step has shrunk below `1e-6` of its variable's range. Deterministic: no random draws, the
//! coordinates are polled in order `+e_0, −e_0, +e_1, …`.

use moo::{Evaluation, Problem};

use crate::problem::PathProblem;

/// The outcome of [`refine`].
#[derive(Debug, Clone, PartialEq)]
pub struct Refinement {
    /// The refined decision vector (inside the bounds).
    pub x: Vec<f64>,
    /// `(violation, scalar cost)` of the starting vector.
    pub before: (f64, f64),
    /// `(violation, scalar cost)` of the refined vector (never worse than `before`).
    pub after: (f64, f64),
    /// Evaluations spent (the start's included).
    pub evaluations: usize,
}

fn better(a: (f64, f64), b: (f64, f64)) -> bool {
    a.0 < b.0 || (a.0 == b.0 && a.1 < b.1)
}

fn key(problem: &PathProblem, x: &[f64], out: &mut Evaluation) -> (f64, f64) {
    problem.evaluate(x, out);
    (out.violation(), problem.scalar_cost(&out.objectives))
}

/// Compass search from `x0` (clamped into the bounds) with at most `max_evaluations`
/// evaluations (at least 1: the start). Initial step: `initial_step` of each variable's range
/// (e.g. 0.05).
pub fn refine(
    problem: &PathProblem,
    x0: &[f64],
    max_evaluations: usize,
    initial_step: f64,
) -> Refinement {
    let bounds = problem.bounds();
    let (lo, hi) = (bounds.lower(), bounds.upper());
    let mut x: Vec<f64> = x0
        .iter()
        .zip(lo.iter().zip(hi))
        .map(|(v, (l, h))| v.clamp(*l, *h))
        .collect();
    let mut out = Evaluation::for_problem(problem);
    let before = key(problem, &x, &mut out);
    let mut best = before;
    let mut evaluations = 1usize;
    let mut step: Vec<f64> = (0..x.len())
        .map(|d| initial_step.abs() * (hi[d] - lo[d]))
        .collect();
    let tiny: Vec<f64> = (0..x.len()).map(|d| 1e-6 * (hi[d] - lo[d])).collect();
    'search: while evaluations < max_evaluations {
        let mut improved = false;
        for d in 0..x.len() {
            if step[d] <= tiny[d] {
                continue;
            }
            for sign in [1.0, -1.0] {
                if evaluations >= max_evaluations {
                    break 'search;
                }
                let old = x[d];
                let trial = (old + sign * step[d]).clamp(lo[d], hi[d]);
                if trial == old {
                    continue;
                }
                x[d] = trial;
                let k = key(problem, &x, &mut out);
                evaluations += 1;
                if better(k, best) {
                    best = k;
                    improved = true;
                    break;
                }
                x[d] = old;
            }
        }
        if !improved {
            for (s, t) in step.iter_mut().zip(&tiny) {
                if *s > *t {
                    *s *= 0.5;
                }
            }
            if step.iter().zip(&tiny).all(|(s, t)| s <= t) {
                break;
            }
        }
    }
    Refinement {
        x,
        before,
        after: best,
        evaluations,
    }
}
