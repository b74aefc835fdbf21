//! The paper's vectorised non-dominated sort (`algorithms.md` §3.4.6; paper
//! §3.2.5, Eqs. 30–31): build the dominance matrix `D_ij = [x_i ≺ x_j]`, then
//! rank by dominance degree.
//!
//! Row `i` of `D` is stored bit-packed (`⌈N/64⌉` `u64` words). Row blocks
//! are independent and computed in parallel with rayon; while building row
//! `i` we also count `n_i = Σ_j D_ji` (how many points dominate `i`), since
//! the comparison of `i` with `j` yields both directions. Every row and count
//! depends only on the input, so the result is the same for any thread
//! count. Front 0 is `{j : n_j = 0}`; each later front is peeled by
//! decrementing `n_j` along the set bits of the rows just removed (the
//! dominance-degree scheme of Zhou, Chen, Zhang, IEEE TEVC 21(1), 2017).
//! `Θ(MN²)` time, `N²` bits of memory.
//!
//! Each pair is compared once per row with a branch-free loop whose length is
//! fixed at compile time for M = 2..5. (A column-major variant that ANDs
//! 64-wide `≤` masks per objective was measured 1.2–4× slower on x86-64
//! without AVX2 target features: the mask packing does not vectorise.)

use super::ObjectiveTable;
use rayon::prelude::*;

/// Rows per parallel task. 64 rows of N comparisons each keep the rayon
/// overhead negligible once N is in the hundreds.
const ROWS_PER_TASK: usize = 64;

/// Below this N the matrix is built on the calling thread: the whole build
/// then takes less than a rayon task hand-off.
const PARALLEL_MIN_N: usize = 256;

/// `(a ≺ b, b ≺ a)` for two objective vectors, without early exit so the
/// loop stays branch-free for the small M of interest. `M > 0` fixes the
/// length at compile time (unrolled, no bounds checks); `M = 0` reads it
/// from the slices.
#[inline(always)]
fn dominance_pair<const M: usize>(a: &[f64], b: &[f64]) -> (bool, bool) {
    let (a, b) = if M > 0 { (&a[..M], &b[..M]) } else { (a, b) };
    let mut a_le = true;
    let mut b_le = true;
    for (x, y) in a.iter().zip(b) {
        a_le &= x <= y;
        b_le &= y <= x;
    }
    (a_le && !b_le, b_le && !a_le)
}

/// Signature of [`fill_rows`] for one M.
type FillRows = fn(&[f64], usize, usize, usize, &mut [u64], &mut [u32]);

/// Fills the matrix rows `first_row..` held in `rows` (and their degrees)
/// from the row-major `values` with `n_obj` objectives per point.
fn fill_rows<const M: usize>(
    values: &[f64],
    n_obj: usize,
    words_per_row: usize,
    first_row: usize,
    rows: &mut [u64],
    degrees: &mut [u32],
) {
    for (k, (row, deg)) in rows
        .chunks_exact_mut(words_per_row)
        .zip(degrees.iter_mut())
        .enumerate()
    {
        let i = first_row + k;
        let a = &values[i * n_obj..(i + 1) * n_obj];
        let mut dominated_by = 0u32;
        for (word, block) in row.iter_mut().zip(values.chunks(64 * n_obj)) {
            let mut acc = 0u64;
            for (bit, b) in block.chunks_exact(n_obj).enumerate() {
                let (a_dom, b_dom) = dominance_pair::<M>(a, b);
                acc |= u64::from(a_dom) << bit;
                dominated_by += u32::from(b_dom);
            }
            *word = acc;
        }
        *deg = dominated_by;
    }
}

/// The bit-packed dominance matrix and dominance degrees of a point set.
#[derive(Debug)]
struct DominanceMatrix {
    words_per_row: usize,
    bits: Vec<u64>,
    /// `n_j`: number of points dominating `j`.
    degree: Vec<u32>,
}

impl DominanceMatrix {
    fn build(table: &ObjectiveTable) -> Self {
        let n = table.len();
        let words_per_row = n.div_ceil(64);
        let mut bits = vec![0u64; n * words_per_row];
        let mut degree = vec![0u32; n];
        let n_obj = table.n_obj();
        if n == 0 || n_obj == 0 {
            // Without objectives all points are equal: nobody dominates.
            return Self {
                words_per_row,
                bits,
                degree,
            };
        }
        let fill: FillRows = match n_obj {
            2 => fill_rows::<2>,
            3 => fill_rows::<3>,
            4 => fill_rows::<4>,
            5 => fill_rows::<5>,
            _ => fill_rows::<0>,
        };
        let values = &table.values;
        if n < PARALLEL_MIN_N {
            fill(values, n_obj, words_per_row, 0, &mut bits, &mut degree);
        } else {
            bits.par_chunks_mut(words_per_row * ROWS_PER_TASK)
                .zip(degree.par_chunks_mut(ROWS_PER_TASK))
                .enumerate()
                .for_each(|(task, (rows, degrees))| {
                    let first_row = task * ROWS_PER_TASK;
                    fill(values, n_obj, words_per_row, first_row, rows, degrees);
                });
        }
        Self {
            words_per_row,
            bits,
            degree,
        }
    }

    fn row(&self, i: usize) -> &[u64] {
        &self.bits[i * self.words_per_row..(i + 1) * self.words_per_row]
    }
}

/// Pareto ranks of the table by dominance-degree peeling.
pub(super) fn rank(table: &ObjectiveTable) -> Vec<usize> {
    let n = table.len();
    let mut matrix = DominanceMatrix::build(table);
    let mut degree = std::mem::take(&mut matrix.degree);
    let mut ranks = vec![0; n];
    let mut front: Vec<usize> = (0..n).filter(|&j| degree[j] == 0).collect();
    let mut r = 0;
    while !front.is_empty() {
        let mut next = Vec::new();
        for &i in &front {
            ranks[i] = r;
            for (w, &word) in matrix.row(i).iter().enumerate() {
                let mut word = word;
                while word != 0 {
                    let j = w * 64 + word.trailing_zeros() as usize;
                    word &= word - 1;
                    degree[j] -= 1;
                    if degree[j] == 0 {
                        next.push(j);
                    }
                }
            }
        }
        front = next;
        r += 1;
    }
    ranks
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(rows: &[&[f64]]) -> ObjectiveTable {
        ObjectiveTable {
            values: rows.iter().flat_map(|r| r.iter().copied()).collect(),
            n_obj: rows.first().map_or(0, |r| r.len()),
            len: rows.len(),
        }
    }

    #[test]
    fn matrix_bits_match_the_definition() {
        let t = table(&[
            &[1.0, 1.0],
            &[2.0, 2.0],
            &[1.0, 1.0],
            &[0.0, 3.0],
            &[3.0, 3.0],
        ]);
        let d = DominanceMatrix::build(&t);
        let bit = |i: usize, j: usize| d.row(i)[j / 64] >> (j % 64) & 1 == 1;
        for i in 0..t.len() {
            for j in 0..t.len() {
                assert_eq!(
                    bit(i, j),
                    crate::dominance::dominates(t.row(i), t.row(j)),
                    "D[{i}][{j}]"
                );
            }
        }
        assert_eq!(d.degree, vec![0, 2, 0, 0, 4]);
    }

    #[test]
    fn parallel_build_equals_serial_build_across_word_boundaries() {
        // n ≥ PARALLEL_MIN_N goes through rayon; compare against the
        // definition on a grid with many ties and a ragged last word.
        let n = PARALLEL_MIN_N + 77;
        let rows: Vec<Vec<f64>> = (0..n)
            .map(|i| vec![(i * 7 % 11) as f64, (i * 5 % 13) as f64, (i % 3) as f64])
            .collect();
        let refs: Vec<&[f64]> = rows.iter().map(|r| r.as_slice()).collect();
        let t = table(&refs);
        let ranks = rank(&t);
        assert_eq!(ranks, super::super::naive::rank(&t));
    }
}
