//! Refinement of a chosen path (issue 14, item 4): a bounded direct search on the lexicographic
//! key `(violation, scalar cost)` of spec `uav-model.md` §7, staying inside the problem's bounds.
//!
//! Two phases share the evaluation budget ([`Strategy`]):
//! 1. **node moves** — a coordinate search over the decoded nodes' Cartesian coordinates
//!    `(x, y, AGL)` in the problem frame: node `j` is moved by `±h_{j,a}` along axis `a` with the
//!    other nodes fixed, and the moved path is re-encoded with the spherical encoding's inverse
//!    (spec §2, [`crate::encoding::SphericalEncoding::encode`]). In the spherical decision space
//!    one coordinate moves every later node; a node move changes only the two segments next to
//!    the node, which is what the separable terms of the cost (length, altitude, threat and
//!    smoothness per segment or node) reward. Each coordinate has its own step, expanded ×2
//!    after a success and contracted ×½ after both signs failed (the rule of Rosenbrock 1960,
//!    "An automatic method for finding the greatest or least value of a function", Comput. J.
//!    3(3), with his factors 3 and ½ replaced by 2 and ½; capped at half the scale). A trial whose re-encoded vector leaves the bounds (a step
//!    longer than `ρ_max`, a heading outside the azimuth cone, a climb beyond ±45°) is dropped
//!    without being evaluated, so the result is always inside the bounds.
//! 2. **compass search** in the decision space — Kolda, Lewis & Torczon 2003, "Optimization by
//!    direct search: new perspectives on some classical and modern methods", SIAM Review 45(3),
//!    §3 (compass search, Algorithm 3.2) — from the node phase's result with the remaining
//!    budget.
//!
//! Every trial evaluated is one counted evaluation; the search stops when the budget is spent or
//! every step has shrunk below `1e-6` of its scale. Deterministic: no random draws; nodes, axes
//! and signs are polled in order.

use moo::{Bounds, Evaluation, Problem};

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

/// How [`refine_with`] splits its budget between the two phases (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Strategy {
    /// Compass search in the decision space only (the first version of refinement).
    Compass,
    /// Node moves with up to `node_share` of the budget, then compass search with the rest
    /// (first step `compass_step_factor` × the node phase's first step).
    Nodes {
        /// Share of the budget the node phase may use (it stops earlier when it converges).
        node_share: f64,
        /// The compass phase's first step relative to `initial_step`.
        compass_step_factor: f64,
    },
}

impl Strategy {
    /// The default: node moves with up to half the budget, then the compass search with the
    /// rest and a first step a fifth of theirs (measured against the other variants on seeds
    /// 1–20 of six scenarios: `docs/results-uav.md`, "Refinement, node moves").
    pub const DEFAULT: Strategy = Strategy::Nodes {
        node_share: 0.5,
        compass_step_factor: 0.2,
    };
}

fn better(a: (f64, f64), b: (f64, f64)) -> bool {
    a.0 < b.0 || (a.0 == b.0 && a.1 < b.1)
}

struct Search<'a> {
    problem: &'a PathProblem,
    bounds: &'a Bounds,
    x: Vec<f64>,
    best: (f64, f64),
    evaluations: usize,
    out: Evaluation,
}

impl Search<'_> {
    fn key(&mut self, x: &[f64]) -> (f64, f64) {
        self.problem.evaluate(x, &mut self.out);
        self.evaluations += 1;
        (
            self.out.violation(),
            self.problem.scalar_cost(&self.out.objectives),
        )
    }

    /// Phase 1 (module docs) until `limit` evaluations in all.
    fn nodes(&mut self, limit: usize, initial_step: f64) {
        let enc = self.problem.encoding();
        let n = enc.n_nodes();
        let c = enc.clamp_box();
        let band = enc.band();
        let scale = [enc.rho_max(), enc.rho_max(), band.h_max_m - band.h_min_m];
        let mut step: Vec<f64> = (0..3 * n)
            .map(|k| initial_step.abs() * scale[k % 3])
            .collect();
        let tiny: Vec<f64> = (0..3 * n).map(|k| 1e-6 * scale[k % 3]).collect();
        let cap: Vec<f64> = (0..3 * n).map(|k| 0.5 * scale[k % 3]).collect();
        let mut nodes = enc.decode(&self.x);
        'search: while self.evaluations < limit {
            let mut active = false;
            for k in 0..3 * n {
                if step[k] <= tiny[k] {
                    continue;
                }
                active = true;
                let (j, axis) = (k / 3, k % 3);
                let mut success = false;
                for sign in [1.0, -1.0] {
                    if self.evaluations >= limit {
                        break 'search;
                    }
                    let old = nodes[j];
                    let mut p = old;
                    match axis {
                        0 => p.x = (p.x + sign * step[k]).clamp(c.x_min, c.x_max),
                        1 => p.y = (p.y + sign * step[k]).clamp(c.y_min, c.y_max),
                        _ => p.agl_m = (p.agl_m + sign * step[k]).clamp(band.h_min_m, band.h_max_m),
                    }
                    if p == old {
                        continue;
                    }
                    nodes[j] = p;
                    let trial = enc.encode(&nodes).ok().filter(|t| self.bounds.contains(t));
                    nodes[j] = old;
                    let Some(trial) = trial else { continue };
                    let key = self.key(&trial);
                    if better(key, self.best) {
                        self.best = key;
                        nodes = enc.decode(&trial);
                        self.x = trial;
                        success = true;
                        break;
                    }
                }
                step[k] = if success {
                    (2.0 * step[k]).min(cap[k])
                } else {
                    0.5 * step[k]
                };
            }
            if !active {
                break;
            }
        }
    }

    /// Phase 2 (module docs) until `limit` evaluations in all.
    fn compass(&mut self, limit: usize, initial_step: f64) {
        let (lo, hi) = (self.bounds.lower().to_vec(), self.bounds.upper().to_vec());
        let d_max = self.x.len();
        let mut step: Vec<f64> = (0..d_max)
            .map(|d| initial_step.abs() * (hi[d] - lo[d]))
            .collect();
        let tiny: Vec<f64> = (0..d_max).map(|d| 1e-6 * (hi[d] - lo[d])).collect();
        let mut x = self.x.clone();
        'search: while self.evaluations < limit {
            let mut improved = false;
            for d in 0..d_max {
                if step[d] <= tiny[d] {
                    continue;
                }
                for sign in [1.0, -1.0] {
                    if self.evaluations >= limit {
                        break 'search;
                    }
                    let old = x[d];
                    let trial = (old + sign * step[d]).clamp(lo[d], hi[d]);
                    if trial == old {
                        continue;
                    }
                    x[d] = trial;
                    let k = self.key(&x);
                    if better(k, self.best) {
                        self.best = k;
                        self.x.clone_from(&x);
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
    }
}

/// [`refine_with`] with [`Strategy::DEFAULT`].
pub fn refine(
    problem: &PathProblem,
    x0: &[f64],
    max_evaluations: usize,
    initial_step: f64,
) -> Refinement {
    refine_with(
        problem,
        x0,
        max_evaluations,
        initial_step,
        Strategy::DEFAULT,
    )
}

/// Refinement from `x0` (clamped into the bounds) with at most `max_evaluations` evaluations
/// (at least 1: the start). `initial_step` (e.g. 0.05) is the first step as a share of each
/// scale: `ρ_max` horizontally and the altitude band vertically for node moves, each variable's
/// range for the compass search.
pub fn refine_with(
    problem: &PathProblem,
    x0: &[f64],
    max_evaluations: usize,
    initial_step: f64,
    strategy: Strategy,
) -> Refinement {
    let bounds = problem.bounds();
    let x: Vec<f64> = x0
        .iter()
        .zip(bounds.lower().iter().zip(bounds.upper()))
        .map(|(v, (l, h))| v.clamp(*l, *h))
        .collect();
    let mut s = Search {
        problem,
        bounds,
        x: Vec::new(),
        best: (0.0, 0.0),
        evaluations: 0,
        out: Evaluation::for_problem(problem),
    };
    s.best = s.key(&x);
    s.x = x;
    let before = s.best;
    let max_evaluations = max_evaluations.max(1);
    match strategy {
        Strategy::Compass => s.compass(max_evaluations, initial_step),
        Strategy::Nodes {
            node_share,
            compass_step_factor,
        } => {
            let share = if node_share.is_finite() {
                node_share.clamp(0.0, 1.0)
            } else {
                1.0
            };
            let node_limit = 1 + ((max_evaluations - 1) as f64 * share).floor() as usize;
            s.nodes(node_limit.min(max_evaluations), initial_step);
            s.compass(max_evaluations, initial_step * compass_step_factor);
        }
    }
    Refinement {
        x: s.x,
        before,
        after: s.best,
        evaluations: s.evaluations,
    }
}
