//! Deterministic samplers shared by the reference fronts: evenly spaced
//! values (numpy's `linspace` rule, so the UF samples match
//! `shared/data/pf/README.md` point for point) and the Das–Dennis
//! simplex lattice (Das & Dennis, SIAM J. Optim. 8(3), 1998) used for the
//! DTLZ fronts.

/// `num` evenly spaced values from `start` to `stop`, both included.
///
/// Value `i` is `start + i·(stop − start)/(num − 1)` and the last one is
/// exactly `stop`, the rule numpy's `linspace` follows. `num = 1` gives
/// `[start]`, `num = 0` nothing.
///
/// ```
/// use benchmarks::sampling::linspace;
/// assert_eq!(linspace(0.0, 1.0, 5), vec![0.0, 0.25, 0.5, 0.75, 1.0]);
/// assert_eq!(linspace(2.0, 3.0, 1), vec![2.0]);
/// assert!(linspace(0.0, 1.0, 0).is_empty());
/// ```
pub fn linspace(start: f64, stop: f64, num: usize) -> Vec<f64> {
    match num {
        0 => Vec::new(),
        1 => vec![start],
        _ => {
            let step = (stop - start) / (num - 1) as f64;
            (0..num)
                .map(|i| {
                    if i + 1 == num {
                        stop
                    } else {
                        start + i as f64 * step
                    }
                })
                .collect()
        }
    }
}

/// The largest `s` with `s·s ≤ n` (side of the square grid that fits in `n`).
pub(crate) fn isqrt(n: usize) -> usize {
    let mut s = (n as f64).sqrt() as usize;
    while s * s > n {
        s -= 1;
    }
    while (s + 1) * (s + 1) <= n {
        s += 1;
    }
    s
}

/// Number of points of the simplex lattice with `divisions` steps in
/// `n_obj` dimensions: `C(divisions + n_obj − 1, n_obj − 1)`, saturating at
/// `usize::MAX`.
pub fn simplex_lattice_count(n_obj: usize, divisions: usize) -> usize {
    if n_obj == 0 {
        return 0;
    }
    // C(h + m − 1, m − 1) built incrementally; each partial product is itself
    // a binomial coefficient, so the integer division is exact.
    let mut count: u128 = 1;
    for i in 1..n_obj as u128 {
        count = count * (divisions as u128 + i) / i;
        if count > usize::MAX as u128 {
            return usize::MAX;
        }
    }
    count as usize
}

/// The number of divisions used for a request of `n` points: the largest
/// `H ≥ 1` whose lattice has at most `n` points, or `H = 1` (the `n_obj`
/// corners) when even that exceeds `n`.
pub fn simplex_lattice_divisions(n_obj: usize, n: usize) -> usize {
    let mut divisions = 1;
    while simplex_lattice_count(n_obj, divisions + 1) <= n {
        divisions += 1;
    }
    divisions
}

/// All points `w` with `w_k = i_k / divisions`, `i_k ≥ 0` integers and
/// `Σ_k i_k = divisions`, in lexicographic order of `(i_1, …, i_M)`.
///
/// ```
/// use benchmarks::sampling::simplex_lattice;
/// let w = simplex_lattice(3, 2);
/// assert_eq!(w.len(), 6);
/// assert_eq!(w[0], vec![0.0, 0.0, 1.0]);
/// assert_eq!(w[5], vec![1.0, 0.0, 0.0]);
/// ```
pub fn simplex_lattice(n_obj: usize, divisions: usize) -> Vec<Vec<f64>> {
    let mut out = Vec::with_capacity(simplex_lattice_count(n_obj, divisions).min(1 << 20));
    if n_obj == 0 {
        return out;
    }
    let mut parts = vec![0usize; n_obj];
    fill_lattice(&mut parts, 0, divisions, divisions, &mut out);
    out
}

fn fill_lattice(
    parts: &mut [usize],
    position: usize,
    remaining: usize,
    divisions: usize,
    out: &mut Vec<Vec<f64>>,
) {
    if position + 1 == parts.len() {
        parts[position] = remaining;
        let h = divisions.max(1) as f64;
        out.push(parts.iter().map(|&p| p as f64 / h).collect());
        return;
    }
    for value in 0..=remaining {
        parts[position] = value;
        fill_lattice(parts, position + 1, remaining - value, divisions, out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn isqrt_is_the_floor_root() {
        for n in 0..2000 {
            let s = isqrt(n);
            assert!(s * s <= n && (s + 1) * (s + 1) > n, "n = {n}");
        }
        assert_eq!(isqrt(10_000), 100);
    }

    #[test]
    fn lattice_count_matches_enumeration() {
        for m in 1..6 {
            for h in 0..7 {
                let pts = simplex_lattice(m, h);
                assert_eq!(pts.len(), simplex_lattice_count(m, h), "m {m} h {h}");
                for p in &pts {
                    let s: f64 = p.iter().sum();
                    assert!(h == 0 || (s - 1.0).abs() < 1e-12);
                }
            }
        }
        // C(12 + 2, 2) = 91, the usual 3-objective set of 12 divisions.
        assert_eq!(simplex_lattice_count(3, 12), 91);
    }

    #[test]
    fn divisions_fit_the_request() {
        assert_eq!(simplex_lattice_divisions(3, 91), 12);
        assert_eq!(simplex_lattice_divisions(3, 104), 12);
        assert_eq!(simplex_lattice_divisions(3, 105), 13);
        assert_eq!(simplex_lattice_divisions(2, 100), 99);
        assert_eq!(simplex_lattice_divisions(5, 1), 1);
    }

    #[test]
    fn linspace_matches_numpy_rule() {
        let v = linspace(0.25, 0.5, 333);
        assert_eq!(v[0], 0.25);
        assert_eq!(v[332], 0.5);
        assert_eq!(v[1], 0.25 + 0.25 / 332.0);
    }
}
