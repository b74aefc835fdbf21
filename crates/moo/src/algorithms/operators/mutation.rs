//! Mutation operators: Coello's decaying one-coordinate mutation (MOPSO) and
//! Deb's bounded polynomial mutation (NSGA-II).
//!
//! **Coello mutation** (`algorithms.md` §4 step 4; Coello, Pulido, Lechuga
//! 2004, Fig. 4 [recalled]; the Yarpiz MOPSO form): with probability `p(t)`
//! one uniformly chosen coordinate d is re-drawn uniformly from
//! `[max(lb_d, x_d − p(t)Δ_d), min(ub_d, x_d + p(t)Δ_d)]`, `Δ_d = ub_d − lb_d`,
//! so both the chance and the reach of the mutation shrink with `p(t)`. No
//! acceptance test, no extra evaluation. Two schedules use it:
//!
//! - MOPSO (§4): `p(t) = (1 − t/T)^{5/r_mut}` with `t = 0..T−1`
//!   ([`mopso_mutation_probability`]; `r_mut = 0.5` gives Yarpiz's exponent
//!   `1/μ = 10`);
//! - "optimized MOJS" (§2.1): `p(t) = (1 − (t−1)/(T−1))^{1/μ_m}` with
//!   `t = 1..T` ([`mojs_mutation_probability`]; T = 1 uses the start value 1,
//!   §0.1).
//!
//! Choice: the spec's range assumes `x_d` inside the box, but MOPSO mutates
//! *before* its boundary step (§4 steps 4–5), so `x_d` may lie outside and
//! the clipped range could be empty. We centre the range on `x_d` clamped
//! into the box; for `x_d` in the box this is exactly the spec's range, and
//! the re-drawn coordinate is always inside the box. A non-finite `x_d` has
//! no meaningful centre: ±∞ is clamped to the nearer bound like any other
//! outside value, and NaN uses the box midpoint.
//!
//! **Polynomial mutation** (Deb & Goyal 1996; the bounded form of Deb's
//! NSGA-II reference code and pymoo's `PM`, `η_m = 20`, per-variable
//! probability `1/D` by default): for each variable with probability `p_m`,
//! with `δ1 = (x − lb)/Δ`, `δ2 = (ub − x)/Δ`, `u ~ U(0,1)`:
//! `δ_q = [2u + (1 − 2u)(1 − δ1)^{η+1}]^{1/(η+1)} − 1` if `u < 0.5`, else
//! `δ_q = 1 − [2(1 − u) + 2(u − 0.5)(1 − δ2)^{η+1}]^{1/(η+1)}`;
//! `x ← clamp(x + δ_q Δ)`. The `δ1, δ2` terms shrink the perturbation near a
//! bound so that the child rarely needs clipping. Variables with `Δ = 0` are
//! skipped.
//!
//! ```
//! use moo::algorithms::operators::mutation::{coello_mutation, mopso_mutation_probability};
//! use moo::rng::{Purpose, RngStreams};
//! use moo::Bounds;
//! let b = Bounds::uniform(4, 0.0, 1.0).unwrap();
//! let p = mopso_mutation_probability(0, 100, 0.5);
//! assert_eq!(p, 1.0); // first iteration: always mutate, over the whole range
//! let mut x = vec![0.5; 4];
//! let mut rng = RngStreams::new(3).stream(1, 0, Purpose::Mutation);
//! let d = coello_mutation(&mut x, &b, p, &mut rng).unwrap();
//! assert!(b.contains(&x));
//! assert_eq!(x.iter().filter(|&&v| v != 0.5).count(), 1);
//! assert_ne!(x[d], 0.5);
//! ```

use rand::Rng;

use crate::algorithms::operators::boundary::uniform_in;
use crate::problem::Bounds;

/// MOPSO's mutation probability `p(t) = (1 − t/T)^{5/r_mut}` for the 0-based
/// iteration `t ∈ 0..T` (`algorithms.md` §4 step 4). `p(0) = 1`; `p → 0` as
/// `t → T`. `t ≥ T` gives 0 and `T = 0` the start value 1. `rate` must be
/// positive (the caller validates it).
pub fn mopso_mutation_probability(t: usize, t_max: usize, rate: f64) -> f64 {
    if t_max == 0 {
        return 1.0;
    }
    let progress = (t as f64 / t_max as f64).min(1.0);
    (1.0 - progress).powf(5.0 / rate)
}

/// "Optimized MOJS" mutation probability `p(t) = (1 − (t−1)/(T−1))^{1/μ_m}`
/// for the 1-based iteration `t ∈ 1..=T` (`algorithms.md` §2.1). `p(1) = 1`,
/// `p(T) = 0`; `T ≤ 1` gives the start value 1 (§0.1). `rate` (μ_m) must be
/// positive.
pub fn mojs_mutation_probability(t: usize, t_max: usize, rate: f64) -> f64 {
    if t_max <= 1 {
        return 1.0;
    }
    let progress = (t.saturating_sub(1) as f64 / (t_max - 1) as f64).min(1.0);
    (1.0 - progress).powf(1.0 / rate)
}

/// Coello's mutation: with probability `p` re-draws one uniformly chosen
/// coordinate in the window of half-width `p·Δ_d` around it, clipped to the
/// box. Returns the mutated coordinate, or `None` when the coin said no (or
/// `x` is empty).
///
/// Draw order (fixed, so streams are reproducible): the coin, then the
/// coordinate, then the value.
pub fn coello_mutation<R: Rng + ?Sized>(
    x: &mut [f64],
    bounds: &Bounds,
    p: f64,
    rng: &mut R,
) -> Option<usize> {
    debug_assert_eq!(x.len(), bounds.len());
    if x.is_empty() || rng.random::<f64>() >= p {
        return None;
    }
    let d = rng.random_range(0..x.len());
    let (lb, ub) = (bounds.lower()[d], bounds.upper()[d]);
    let reach = p.clamp(0.0, 1.0) * (ub - lb);
    let centre = if x[d].is_nan() {
        0.5 * (lb + ub)
    } else {
        x[d].clamp(lb, ub)
    };
    let lo = (centre - reach).max(lb);
    let hi = (centre + reach).min(ub);
    x[d] = uniform_in(lo, hi, rng);
    Some(d)
}

/// Deb's bounded polynomial mutation with distribution index `eta` (20 in
/// NSGA-II) and per-variable probability `prob_var` (usually `1/D`).
/// Returns how many variables were perturbed. Coordinates end in the box.
///
/// ```
/// use moo::algorithms::operators::mutation::polynomial_mutation;
/// use moo::rng::{Purpose, RngStreams};
/// use moo::Bounds;
/// let b = Bounds::uniform(3, -1.0, 1.0).unwrap();
/// let mut x = vec![0.0, 0.9, -1.0];
/// let mut rng = RngStreams::new(5).stream(1, 0, Purpose::Mutation);
/// assert_eq!(polynomial_mutation(&mut x, &b, 20.0, 1.0, &mut rng), 3);
/// assert!(b.contains(&x));
/// ```
pub fn polynomial_mutation<R: Rng + ?Sized>(
    x: &mut [f64],
    bounds: &Bounds,
    eta: f64,
    prob_var: f64,
    rng: &mut R,
) -> usize {
    debug_assert_eq!(x.len(), bounds.len());
    let mut mutated = 0;
    let power = 1.0 / (eta + 1.0);
    for (d, v) in x.iter_mut().enumerate() {
        // One coin per variable, drawn whether or not Δ = 0, so the stream
        // does not depend on the shape of the box.
        if rng.random::<f64>() >= prob_var {
            continue;
        }
        let (lb, ub) = (bounds.lower()[d], bounds.upper()[d]);
        let width = ub - lb;
        if width <= 0.0 {
            continue;
        }
        let y = if v.is_finite() {
            v.clamp(lb, ub)
        } else {
            0.5 * (lb + ub)
        };
        let delta1 = (y - lb) / width;
        let delta2 = (ub - y) / width;
        let u: f64 = rng.random();
        let delta_q = if u < 0.5 {
            let val = 2.0 * u + (1.0 - 2.0 * u) * (1.0 - delta1).powf(eta + 1.0);
            val.powf(power) - 1.0
        } else {
            let val = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * (1.0 - delta2).powf(eta + 1.0);
            1.0 - val.powf(power)
        };
        *v = (y + delta_q * width).clamp(lb, ub);
        mutated += 1;
    }
    mutated
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{Purpose, RngStreams};

    #[test]
    fn schedules_hit_their_endpoints() {
        assert_eq!(mopso_mutation_probability(0, 50, 0.5), 1.0);
        assert_eq!(mopso_mutation_probability(50, 50, 0.5), 0.0);
        let mid = mopso_mutation_probability(25, 50, 0.5);
        assert!((mid - 0.5f64.powi(10)).abs() < 1e-15);
        assert_eq!(mopso_mutation_probability(0, 0, 0.5), 1.0);
        assert_eq!(mojs_mutation_probability(1, 50, 0.15), 1.0);
        assert_eq!(mojs_mutation_probability(50, 50, 0.15), 0.0);
        assert_eq!(mojs_mutation_probability(1, 1, 0.15), 1.0);
        let m = mojs_mutation_probability(25, 49, 0.1);
        assert!((m - 0.5f64.powi(10)).abs() < 1e-15);
    }

    #[test]
    fn coello_window_shrinks_with_p() {
        let b = Bounds::uniform(1, 0.0, 10.0).unwrap();
        for k in 0..500u64 {
            let mut rng = RngStreams::new(k).stream(1, 0, Purpose::Mutation);
            let mut x = vec![5.0];
            // p = 0.1: window [4, 6]; the coin passes with prob 0.1
            if coello_mutation(&mut x, &b, 0.1, &mut rng).is_some() {
                assert!((4.0..=6.0).contains(&x[0]), "{}", x[0]);
            } else {
                assert_eq!(x[0], 5.0);
            }
            // outside the box: centred on the clamped value, lands inside
            let mut y = vec![25.0];
            coello_mutation(&mut y, &b, 1.0, &mut rng);
            assert!((0.0..=10.0).contains(&y[0]));
        }
        // p = 0 never mutates
        let mut rng = RngStreams::new(1).stream(1, 0, Purpose::Mutation);
        let mut x = vec![5.0];
        assert_eq!(coello_mutation(&mut x, &b, 0.0, &mut rng), None);
    }
}
