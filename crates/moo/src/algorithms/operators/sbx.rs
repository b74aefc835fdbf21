//! Simulated binary crossover (SBX), bounded form.
//!
//! Deb & Agrawal, "Simulated binary crossover for continuous search space",
//! Complex Systems 9:115–148 (1995); the bounded variant is the one of Deb's
//! NSGA-II reference code and pymoo's `SBX` (`algorithms.md` §5, NSGA-II
//! essentials; NSGA-II uses `η_c = 15` in pymoo, 20 in Deb 2002).
//!
//! For each variable, with probability `prob_var` (0.5), and only when the
//! parents differ by more than `1e-14` there: let `y1 ≤ y2` be the parent
//! values, `u ~ U(0,1)` one draw shared by both children, and for each side
//! `β = 1 + 2(y1 − lb)/(y2 − y1)` (lower child) or `β = 1 + 2(ub − y2)/(y2 − y1)`
//! (upper child), `α = 2 − β^{−(η+1)}`,
//! `β_q = (uα)^{1/(η+1)}` if `u ≤ 1/α`, else `(1/(2 − uα))^{1/(η+1)}`;
//! children `c1 = ½[(y1 + y2) − β_q(y2 − y1)]`, `c2 = ½[(y1 + y2) + β_q(y2 − y1)]`,
//! clipped to the box, then swapped between the two offspring with
//! probability 0.5. The β terms truncate the spread distribution at the
//! bounds, so children far from a bound are spread symmetrically about the
//! parents' mean, and near a bound the distribution is squeezed instead of
//! piling up on the bound. Variables left alone copy the parents.
//!
//! The per-pair crossover probability (`p_c = 0.9` in NSGA-II) is the
//! caller's coin; this function always performs the variable-wise recombination.
//!
//! Draw order per variable (fixed): the variable coin; if it passes and the
//! parents differ, `u` and then the swap coin.
//!
//! ```
//! use moo::algorithms::operators::sbx::sbx;
//! use moo::rng::{Purpose, RngStreams};
//! use moo::Bounds;
//! let b = Bounds::uniform(3, 0.0, 1.0).unwrap();
//! let mut rng = RngStreams::new(1).stream(1, 0, Purpose::Crossover);
//! let (c1, c2) = sbx(&[0.2, 0.5, 0.9], &[0.4, 0.5, 0.1], &b, 20.0, 0.5, &mut rng);
//! assert!(b.contains(&c1) && b.contains(&c2));
//! assert_eq!((c1[1], c2[1]), (0.5, 0.5)); // equal parent values are copied
//! ```

use rand::Rng;

use crate::problem::Bounds;

/// Parents closer than this in a variable are copied there (Deb's `EPS`).
pub const SBX_EPSILON: f64 = 1e-14;

/// Bounded SBX of two parents with distribution index `eta` and per-variable
/// probability `prob_var`; returns the two children.
pub fn sbx<R: Rng + ?Sized>(
    parent1: &[f64],
    parent2: &[f64],
    bounds: &Bounds,
    eta: f64,
    prob_var: f64,
    rng: &mut R,
) -> (Vec<f64>, Vec<f64>) {
    debug_assert_eq!(parent1.len(), bounds.len());
    debug_assert_eq!(parent2.len(), bounds.len());
    let mut child1 = parent1.to_vec();
    let mut child2 = parent2.to_vec();
    let power = 1.0 / (eta + 1.0);
    // `β^{−(η+1)}` is the hot spot of a whole NSGA-II run; the usual indices
    // (15, 20) are integers, for which `powi` is exact enough and far cheaper.
    let inverse_power = |beta: f64| match integer_exponent(eta + 1.0) {
        Some(k) => beta.powi(k).recip(),
        None => beta.powf(-(eta + 1.0)),
    };
    for d in 0..parent1.len() {
        if rng.random::<f64>() >= prob_var {
            continue;
        }
        let (a, b) = (parent1[d], parent2[d]);
        if (a - b).abs() <= SBX_EPSILON {
            continue;
        }
        let (lb, ub) = (bounds.lower()[d], bounds.upper()[d]);
        let (y1, y2) = if a < b { (a, b) } else { (b, a) };
        let gap = y2 - y1;
        let u: f64 = rng.random();
        let spread = |beta: f64| {
            let alpha = 2.0 - inverse_power(beta);
            if u <= 1.0 / alpha {
                (u * alpha).powf(power)
            } else {
                (1.0 / (2.0 - u * alpha)).powf(power)
            }
        };
        let beta_q_low = spread(1.0 + 2.0 * (y1 - lb).max(0.0) / gap);
        let beta_q_high = spread(1.0 + 2.0 * (ub - y2).max(0.0) / gap);
        let c1 = (0.5 * ((y1 + y2) - beta_q_low * gap)).clamp(lb, ub);
        let c2 = (0.5 * ((y1 + y2) + beta_q_high * gap)).clamp(lb, ub);
        if rng.random::<f64>() < 0.5 {
            child1[d] = c2;
            child2[d] = c1;
        } else {
            child1[d] = c1;
            child2[d] = c2;
        }
    }
    (child1, child2)
}

/// `Some(k)` when `e` is a small non-negative integer (then `x^e = x.powi(k)`).
pub(crate) fn integer_exponent(e: f64) -> Option<i32> {
    (e.fract() == 0.0 && (0.0..=64.0).contains(&e)).then_some(e as i32)
}
