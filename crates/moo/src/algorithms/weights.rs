//! Weight vectors for decomposition-based algorithms (MOEA/D, MOEA/D-DRA,
//! `js-moead`; issue 13 items 1 and 7).
//!
//! - **From a file**: the CEC 2009 competition's sets `W2D_600.dat` /
//!   `W3D_1000.dat` (Zhang, Liu & Li, "The performance of a new version of
//!   MOEA/D on CEC09 unconstrained MOP test instances", CEC 2009), one vector
//!   per line, read at run time from a folder the caller names
//!   (`W{M}D_{N}.dat`); never copied into the repository.
//! - **Generated, for any N ≥ M**: M = 2 gives the uniform set
//!   `λ_i = (i/(N−1), 1 − i/(N−1))`. M ≥ 3 takes the Das–Dennis simplex
//!   lattice (Das & Dennis, SIAM J. Optim. 8(3), 1998) `{k/H : Σk = H}` of the
//!   smallest H with `C(H+M−1, M−1) ≥ N`, and when it holds more than N points
//!   thins it by greedy maximin selection: start from the M axis vectors, then
//!   repeatedly add the lattice point farthest (Euclidean) from those chosen,
//!   ties to the lowest lattice index. Deterministic; the M extreme vectors are
//!   always present, first.

use std::path::Path;

use crate::error::MooError;

/// The weight vectors of `n` subproblems for `m` objectives: read from
/// `dir/W{m}D_{n}.dat` when `dir` holds that file, otherwise generated.
///
/// ```
/// use moo::algorithms::weights::weight_vectors;
/// let w = weight_vectors(5, 100, None, "moead").unwrap();
/// assert_eq!(w.len(), 100);
/// assert!(w.iter().all(|v| (v.iter().sum::<f64>() - 1.0).abs() < 1e-12));
/// assert!(weight_vectors(3, 2, None, "moead").is_err());
/// ```
pub fn weight_vectors(
    m: usize,
    n: usize,
    dir: Option<&Path>,
    algorithm: &str,
) -> Result<Vec<Vec<f64>>, MooError> {
    if m == 0 || n < m {
        return Err(MooError::PopulationTooSmall {
            algorithm: algorithm.into(),
            needed: m.max(1),
            got: n,
        });
    }
    if let Some(dir) = dir {
        let path = dir.join(format!("W{m}D_{n}.dat"));
        if path.is_file() {
            return read_weight_file(&path, m, n, algorithm);
        }
    }
    Ok(generate(m, n))
}

/// Reads and checks a weight file: `n` lines of `m` non-negative numbers
/// summing to 1 (within 1e-4, the files print 6 decimals).
pub fn read_weight_file(
    path: &Path,
    m: usize,
    n: usize,
    algorithm: &str,
) -> Result<Vec<Vec<f64>>, MooError> {
    let bad = |value: String, expected: String| MooError::InvalidParameter {
        algorithm: algorithm.into(),
        name: format!("weights file {}", path.display()),
        value,
        expected,
    };
    let text =
        std::fs::read_to_string(path).map_err(|e| bad(e.to_string(), "a readable file".into()))?;
    let mut rows = Vec::with_capacity(n);
    for (line_no, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let row: Result<Vec<f64>, _> = line.split_whitespace().map(str::parse::<f64>).collect();
        let row = row.map_err(|_| {
            bad(
                format!("line {}: {line:?}", line_no + 1),
                format!("{m} numbers per line"),
            )
        })?;
        let sum: f64 = row.iter().sum();
        if row.len() != m
            || row.iter().any(|w| !w.is_finite() || *w < 0.0)
            || (sum - 1.0).abs() > 1e-4
        {
            return Err(bad(
                format!("line {}: {line:?}", line_no + 1),
                format!("{m} non-negative weights summing to 1"),
            ));
        }
        rows.push(row);
    }
    if rows.len() != n {
        return Err(bad(
            format!("{} vectors", rows.len()),
            format!("{n} vectors (the population size)"),
        ));
    }
    Ok(rows)
}

/// Generated weights (see the module notes).
pub fn generate(m: usize, n: usize) -> Vec<Vec<f64>> {
    if m == 1 {
        return vec![vec![1.0]; n];
    }
    if m == 2 {
        let step = if n > 1 { 1.0 / (n - 1) as f64 } else { 0.0 };
        return (0..n)
            .map(|i| {
                let a = if n > 1 { i as f64 * step } else { 0.5 };
                vec![a, 1.0 - a]
            })
            .collect();
    }
    let mut h = 1;
    while binomial(h + m - 1, m - 1) < n {
        h += 1;
    }
    let lattice = das_dennis(m, h);
    if lattice.len() == n {
        return lattice;
    }
    maximin(&lattice, m, n)
}

/// `C(a, b)`, saturating.
fn binomial(a: usize, b: usize) -> usize {
    let b = b.min(a - b);
    let mut r: usize = 1;
    for i in 0..b {
        r = r.saturating_mul(a - i) / (i + 1);
    }
    r
}

/// Every vector `k/H` with non-negative integers `k` summing to H.
fn das_dennis(m: usize, h: usize) -> Vec<Vec<f64>> {
    fn rec(m: usize, left: usize, h: usize, prefix: &mut Vec<usize>, out: &mut Vec<Vec<f64>>) {
        if prefix.len() == m - 1 {
            prefix.push(left);
            out.push(prefix.iter().map(|&k| k as f64 / h as f64).collect());
            prefix.pop();
            return;
        }
        for k in (0..=left).rev() {
            prefix.push(k);
            rec(m, left - k, h, prefix, out);
            prefix.pop();
        }
    }
    let mut out = Vec::new();
    rec(m, h, h, &mut Vec::with_capacity(m), &mut out);
    out
}

/// Greedy maximin thinning of `lattice` to `n` points, starting from the axes.
fn maximin(lattice: &[Vec<f64>], m: usize, n: usize) -> Vec<Vec<f64>> {
    let dist2 =
        |a: &[f64], b: &[f64]| -> f64 { a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum() };
    let mut chosen: Vec<usize> = (0..m)
        .map(|axis| {
            lattice
                .iter()
                .position(|v| v[axis] == 1.0)
                .expect("the lattice holds every axis vector")
        })
        .collect();
    let mut nearest: Vec<f64> = lattice
        .iter()
        .map(|v| {
            chosen
                .iter()
                .map(|&c| dist2(v, &lattice[c]))
                .fold(f64::INFINITY, f64::min)
        })
        .collect();
    while chosen.len() < n {
        let mut best = 0;
        for (i, &d) in nearest.iter().enumerate() {
            if d > nearest[best] {
                best = i;
            }
        }
        chosen.push(best);
        for (i, v) in lattice.iter().enumerate() {
            nearest[i] = nearest[i].min(dist2(v, &lattice[best]));
        }
    }
    chosen.into_iter().map(|i| lattice[i].clone()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generated_sets_have_the_size_asked_distinct_vectors_and_the_extremes() {
        for (m, n) in [
            (2, 2),
            (2, 100),
            (3, 3),
            (3, 91),
            (3, 100),
            (3, 1000),
            (5, 40),
            (5, 100),
            (5, 5),
        ] {
            let w = generate(m, n);
            assert_eq!(w.len(), n, "{m} {n}");
            for v in &w {
                assert_eq!(v.len(), m);
                assert!((v.iter().sum::<f64>() - 1.0).abs() < 1e-12);
                assert!(v.iter().all(|&x| x >= 0.0));
            }
            for axis in 0..m {
                assert!(w.iter().any(|v| v[axis] == 1.0), "{m} {n} axis {axis}");
            }
            for i in 0..n {
                for j in 0..i {
                    assert_ne!(w[i], w[j], "{m} {n}");
                }
            }
        }
        assert_eq!(das_dennis(3, 12).len(), 91);
        assert_eq!(binomial(14, 2), 91);
    }

    #[test]
    fn files_are_read_and_checked() {
        let dir = std::env::temp_dir().join(format!("moo-weights-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("W2D_3.dat"), "1 0\n0 1\n0.5 0.5\n").unwrap();
        let w = weight_vectors(2, 3, Some(&dir), "moead").unwrap();
        assert_eq!(w, vec![vec![1.0, 0.0], vec![0.0, 1.0], vec![0.5, 0.5]]);
        // No file for N = 4: generated.
        assert_eq!(weight_vectors(2, 4, Some(&dir), "moead").unwrap().len(), 4);
        std::fs::write(
            dir.join("W2D_5.dat"),
            "1 0\n0 1\n0.5 0.6\n0.2 0.8\n0.3 0.7\n",
        )
        .unwrap();
        let e = weight_vectors(2, 5, Some(&dir), "moead")
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 3") && e.contains("summing to 1"), "{e}");
        std::fs::write(dir.join("W2D_6.dat"), "1 0\n0 1\n").unwrap();
        let e = weight_vectors(2, 6, Some(&dir), "moead")
            .unwrap_err()
            .to_string();
        assert!(e.contains("2 vectors") && e.contains("6 vectors"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
