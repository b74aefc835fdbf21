//! Boundary handling: periodic wrap and clamp.
//!
//! Periodic wrap is JS's Eq. 19 (Chou & Truong 2021) as `algorithms.md` §1
//! states it: a coordinate that left `[lb_d, ub_d]` re-enters from the
//! opposite side by the amount it overshot, repeated until it is inside,
//! which is `x_d ← lb_d + rem_euclid(x_d − lb_d, ub_d − lb_d)`. The paper's
//! Eq. 17 is read as this rule (`algorithms.md` §3.2). Coordinates already
//! inside the box are left untouched (so the wrap is the identity on the
//! box, including both bounds), and a non-finite coordinate (an overflowing
//! step, a NaN from the problem-independent arithmetic) is replaced by a
//! fresh uniform value, as the spec requires.
//!
//! [`clamp`] is MOJS's alternative boundary mode (`algorithms.md` §2 step 5).
//! It treats non-finite coordinates the same way (fresh uniform value): a
//! NaN has no side to be clamped to, and ±∞ coming out of a heavy-tailed
//! Lévy step carries no more information than a NaN.

use rand::Rng;

use crate::problem::Bounds;

/// A uniform value in `[lo, hi]`, written as a convex combination so that a
/// box wider than `f64::MAX` cannot overflow.
pub fn uniform_in<R: Rng + ?Sized>(lo: f64, hi: f64, rng: &mut R) -> f64 {
    let r: f64 = rng.random();
    (lo * (1.0 - r) + hi * r).clamp(lo, hi)
}

/// Periodic wrap of one value into `[lo, hi]`; `None` when `v` is not finite
/// or the arithmetic overflowed (the caller then draws a fresh value).
///
/// ```
/// use moo::algorithms::operators::boundary::wrap_value;
/// assert_eq!(wrap_value(0.5, 0.0, 1.0), Some(0.5));
/// assert_eq!(wrap_value(1.25, 0.0, 1.0), Some(0.25));
/// assert_eq!(wrap_value(-0.25, 0.0, 1.0), Some(0.75));
/// assert_eq!(wrap_value(7.5, 0.0, 2.0), Some(1.5));
/// assert_eq!(wrap_value(f64::NAN, 0.0, 1.0), None);
/// ```
pub fn wrap_value(v: f64, lo: f64, hi: f64) -> Option<f64> {
    if !v.is_finite() {
        return None;
    }
    if v >= lo && v <= hi {
        return Some(v);
    }
    let width = hi - lo;
    if width == 0.0 {
        return Some(lo);
    }
    let wrapped = lo + (v - lo).rem_euclid(width);
    // `lo + r` with `r < width` can round to just above `hi`; the clamp only
    // absorbs that last-ulp rounding, it never moves a point by more.
    wrapped.is_finite().then(|| wrapped.clamp(lo, hi))
}

/// Wraps every coordinate of `x` periodically into `bounds` (JS Eq. 19);
/// non-finite coordinates get a fresh uniform value drawn from `rng`.
///
/// ```
/// use moo::algorithms::operators::boundary::periodic_wrap;
/// use moo::rng::{Purpose, RngStreams};
/// use moo::Bounds;
/// let b = Bounds::uniform(3, -1.0, 1.0).unwrap();
/// let mut x = vec![1.5, -3.5, f64::INFINITY];
/// periodic_wrap(&mut x, &b, &mut RngStreams::new(1).stream(1, 0, Purpose::Boundary));
/// assert_eq!(&x[..2], &[-0.5, 0.5]);
/// assert!(b.contains(&x));
/// ```
pub fn periodic_wrap<R: Rng + ?Sized>(x: &mut [f64], bounds: &Bounds, rng: &mut R) {
    debug_assert_eq!(x.len(), bounds.len());
    for ((v, &lo), &hi) in x.iter_mut().zip(bounds.lower()).zip(bounds.upper()) {
        *v = match wrap_value(*v, lo, hi) {
            Some(w) => w,
            None => uniform_in(lo, hi, rng),
        };
    }
}

/// Clamps every coordinate of `x` into `bounds`; non-finite coordinates get
/// a fresh uniform value drawn from `rng`.
///
/// ```
/// use moo::algorithms::operators::boundary::clamp;
/// use moo::rng::{Purpose, RngStreams};
/// use moo::Bounds;
/// let b = Bounds::uniform(2, 0.0, 1.0).unwrap();
/// let mut x = vec![1.5, -3.5];
/// clamp(&mut x, &b, &mut RngStreams::new(1).stream(1, 0, Purpose::Boundary));
/// assert_eq!(x, vec![1.0, 0.0]);
/// ```
pub fn clamp<R: Rng + ?Sized>(x: &mut [f64], bounds: &Bounds, rng: &mut R) {
    debug_assert_eq!(x.len(), bounds.len());
    for ((v, &lo), &hi) in x.iter_mut().zip(bounds.lower()).zip(bounds.upper()) {
        *v = if v.is_finite() {
            v.clamp(lo, hi)
        } else {
            uniform_in(lo, hi, rng)
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_is_identity_on_the_box_and_handles_degenerate_widths() {
        assert_eq!(wrap_value(0.0, 0.0, 1.0), Some(0.0));
        assert_eq!(wrap_value(1.0, 0.0, 1.0), Some(1.0));
        assert_eq!(wrap_value(3.0, 2.0, 2.0), Some(2.0));
        assert_eq!(wrap_value(-1e300, 2.0, 2.0), Some(2.0));
        assert_eq!(wrap_value(f64::NEG_INFINITY, 0.0, 1.0), None);
        // overflow of `v - lo` is reported, not turned into NaN
        assert_eq!(wrap_value(f64::MAX, -f64::MAX, 0.0), None);
    }
}
