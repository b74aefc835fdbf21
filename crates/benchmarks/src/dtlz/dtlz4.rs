//! DTLZ4: DTLZ2 with every position variable mapped `x_i → x_i^α`,
//! α = 100, which crowds solutions towards the `f_M`–`f_1` plane. Front:
//! the unit-sphere orthant, sampled as DTLZ2's.

/// The bias exponent of the original definition.
pub(super) const ALPHA: f64 = 100.0;

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let (position, distance) = x.split_at(f.len() - 1);
    super::spherical(position, |p| p.powf(ALPHA), super::sphere_g(distance), f);
}
