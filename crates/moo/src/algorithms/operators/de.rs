//! Differential evolution: DE/rand/1/bin (Storn & Price 1997) with the
//! linearly decaying scale factor of PVDE-MOJS (paper Eqs. 27–28;
//! `algorithms.md` §3.3).
//!
//! - Schedule (§3.3 table and §3.5 decision 11): `F_t = F_0 − (F_0 − F_T)
//!   (t−1)/(T−1)` for `t = 1..T`, so iteration 1 uses exactly 0.9 and
//!   iteration T exactly 0.1; `F = F_0` when `T = 1`.
//! - Partners `a, b, c`: distinct, all different from the target `i`, uniform
//!   over the population (needs N ≥ 4).
//! - Donor `V = P_a + F (P_b − P_c)`; binomial crossover with `j_rand`: trial
//!   `U_d = V_d` if `r_d ≤ CR` or `d = j_rand`, else the target's `x_d`.
//!   The crossover draws are taken as `r_d = 1 − U[0,1) ∈ (0, 1]`, so that
//!   `CR = 0` keeps exactly the `j_rand` coordinate and `CR = 1` takes the
//!   whole donor, with no measure-zero exception at `r_d = 0`.

use rand::Rng;

/// The paper's start value of F (iteration 1).
pub const F_START: f64 = 0.9;
/// The paper's end value of F (iteration T).
pub const F_END: f64 = 0.1;

/// `F_t` for iteration `t ∈ 1..=T`, decaying linearly from `start` to `end`.
/// `t` outside `1..=T` is clamped into it.
///
/// ```
/// use moo::algorithms::operators::de::{f_schedule, F_END, F_START};
/// assert_eq!(f_schedule(1, 50, F_START, F_END), 0.9);
/// assert_eq!(f_schedule(50, 50, F_START, F_END), 0.1);
/// assert_eq!(f_schedule(1, 1, F_START, F_END), 0.9);
/// ```
pub fn f_schedule(t: usize, t_max: usize, start: f64, end: f64) -> f64 {
    if t_max <= 1 {
        return start;
    }
    let t = t.clamp(1, t_max);
    if t == t_max {
        // exact end value, whatever the rounding of the interpolation
        return end;
    }
    start - (start - end) * (t - 1) as f64 / (t_max - 1) as f64
}

/// Three distinct partner indices in `0..n`, all different from `i`; `None`
/// when `n < 4` (or `i ≥ n`).
///
/// ```
/// use moo::algorithms::operators::de::pick_partners;
/// use moo::rng::{Purpose, RngStreams};
/// let mut rng = RngStreams::new(1).stream(1, 2, Purpose::Selection);
/// let [a, b, c] = pick_partners(2, 4, &mut rng).unwrap();
/// let mut all = [a, b, c, 2];
/// all.sort();
/// assert_eq!(all, [0, 1, 2, 3]);
/// assert!(pick_partners(0, 3, &mut rng).is_none());
/// ```
pub fn pick_partners<R: Rng + ?Sized>(i: usize, n: usize, rng: &mut R) -> Option<[usize; 3]> {
    if n < 4 || i >= n {
        return None;
    }
    // Draw from the n − 1 non-target indices by skipping i, rejecting repeats:
    // at most a handful of extra draws even for n = 4.
    let draw = |rng: &mut R| {
        let k = rng.random_range(0..n - 1);
        if k >= i {
            k + 1
        } else {
            k
        }
    };
    let a = draw(rng);
    let b = loop {
        let b = draw(rng);
        if b != a {
            break b;
        }
    };
    let c = loop {
        let c = draw(rng);
        if c != a && c != b {
            break c;
        }
    };
    Some([a, b, c])
}

/// DE/rand/1/bin: writes the trial vector into `out` and returns how many of
/// its coordinates came from the donor (≥ 1: `j_rand`).
///
/// `target`, `a`, `b`, `c` and `out` have the same length D ≥ 1. The draws
/// are `j_rand` first, then one `r_d` per coordinate.
///
/// ```
/// use moo::algorithms::operators::de::de_rand_1_bin;
/// use moo::rng::{Purpose, RngStreams};
/// let mut rng = RngStreams::new(1).stream(1, 0, Purpose::Crossover);
/// let mut out = [0.0; 3];
/// let n = de_rand_1_bin(&[0.0; 3], &[1.0; 3], &[3.0; 3], &[1.0; 3], 0.5, 1.0, &mut rng, &mut out);
/// assert_eq!(n, 3);
/// assert_eq!(out, [2.0; 3]); // V = 1 + 0.5 (3 − 1)
/// ```
#[allow(clippy::too_many_arguments)]
pub fn de_rand_1_bin<R: Rng + ?Sized>(
    target: &[f64],
    a: &[f64],
    b: &[f64],
    c: &[f64],
    f: f64,
    cr: f64,
    rng: &mut R,
    out: &mut [f64],
) -> usize {
    let d = target.len();
    debug_assert!(d >= 1 && a.len() == d && b.len() == d && c.len() == d && out.len() == d);
    let j_rand = rng.random_range(0..d);
    let mut from_donor = 0;
    for k in 0..d {
        let r = 1.0 - rng.random::<f64>();
        if r <= cr || k == j_rand {
            out[k] = a[k] + f * (b[k] - c[k]);
            from_donor += 1;
        } else {
            out[k] = target[k];
        }
    }
    from_donor
}
