//! DTLZ3: DTLZ2's spherical shape with DTLZ1's multimodal `g`
//! (3^k − 1 local fronts in the original's wording). Front: the unit
//! sphere orthant, sampled as DTLZ2's.

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let (position, distance) = x.split_at(f.len() - 1);
    super::spherical(position, |p| p, super::rastrigin_g(distance), f);
}
