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
//! "Vectorised" in the paper's sense (matrix operations instead of nested
//! pairwise loops): the objectives are copied column-major, and a row word
//! is the AND over objectives of 64-wide `≤` comparison masks, which the
//! compiler emits as SIMD compares.

use super::ObjectiveTable;
use rayon::prelude::*;

/// Rows per parallel task. 64 rows of N comparisons each keep the rayon
/// overhead negligible once N is in the hundreds.
const ROWS_PER_TASK: usize = 64;

/// Below this N the matrix is built on the calling thread: the whole build
/// then takes less than a rayon task hand-off.
const PARALLEL_MIN_N: usize = 256;

/// Bit `t` set iff `a <= block[t]`, and bit `t` set iff `block[t] <= a`,
/// over one 64-wide column block. Fixed trip count and no branches, so the
/// compiler turns it into SIMD compares and mask moves.
#[inline(always)]
fn compare_masks(a: f64, block: &[f64; 64]) -> (u64, u64) {
    let mut le = 0u64;
    let mut ge = 0u64;
    for (t, &v) in block.iter().enumerate() {
        le |= u64::from(a <= v) << t;
        ge |= u64::from(v <= a) << t;
    }
    (le, ge)
}

/// Objective columns, each padded with NaN to a multiple of 64 points. NaN
/// compares false both ways, so padding never sets a bit.
#[derive(Debug)]
struct Columns {
    padded_len: usize,
    values: Vec<f64>,
}

impl Columns {
    fn new(table: &ObjectiveTable) -> Self {
        let padded_len = table.len().div_ceil(64) * 64;
        let mut values = vec![f64::NAN; padded_len * table.n_obj()];
        for i in 0..table.len() {
            for (k, &v) in table.row(i).iter().enumerate() {
                values[k * padded_len + i] = v;
            }
        }
        Self { padded_len, values }
    }

    fn block(&self, k: usize, w: usize) -> &[f64; 64] {
        let start = k * self.padded_len + w * 64;
        self.values[start..start + 64]
            .try_into()
            .expect("block of 64")
    }
}

/// Fills the matrix rows `first_row..` held in `rows` (and their degrees):
/// for row `i` and each 64-point block, `i` weakly dominates the block's
/// points where every objective's `≤` mask is set, and vice versa; `a ≺ b`
/// is "a weakly dominates b and not the reverse".
fn fill_rows(
    table: &ObjectiveTable,
    columns: &Columns,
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
        let a = table.row(first_row + k);
        let mut dominated_by = 0u32;
        for (w, word) in row.iter_mut().enumerate() {
            let mut a_le = !0u64;
            let mut b_le = !0u64;
            for (obj, &a_obj) in a.iter().enumerate() {
                let (le, ge) = compare_masks(a_obj, columns.block(obj, w));
                a_le &= le;
                b_le &= ge;
                if a_le == 0 && b_le == 0 {
                    break;
                }
            }
            *word = a_le & !b_le;
            dominated_by += (b_le & !a_le).count_ones();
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
        let columns = Columns::new(table);
        if n < PARALLEL_MIN_N {
            fill_rows(table, &columns, words_per_row, 0, &mut bits, &mut degree);
        } else {
            bits.par_chunks_mut(words_per_row * ROWS_PER_TASK)
                .zip(degree.par_chunks_mut(ROWS_PER_TASK))
                .enumerate()
                .for_each(|(task, (rows, degrees))| {
                    let first_row = task * ROWS_PER_TASK;
                    fill_rows(table, &columns, words_per_row, first_row, rows, degrees);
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
