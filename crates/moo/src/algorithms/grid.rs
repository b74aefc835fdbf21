//! Adaptive hypercube grid over an archive's objective vectors: leader
//! roulette and crowded-cell deletion.
//!
//! The grid of Coello's MOPSO (Coello, Pulido, Lechuga 2004, after PAES) and
//! of MOJS (Chou & Truong 2020, whose code inherits Martínez-Cagigal's MOPSO
//! grid). `algorithms.md` §4 (grid, leader, deletion) and §2 (MOJS grid).
//!
//! Each objective m of the archive is split into `ndiv` divisions between the
//! archive minimum `lo_m` and maximum `hi_m` (the grid is rebuilt from the
//! current archive every time, which the spec deems equivalent to Coello's
//! re-grid-on-escape). Two index rules give the per-objective cell
//! coordinate, 0-based in `0..ndiv`:
//!
//! - [`GridRule::Floor`] (MOPSO, PlatEMO `UpdateArchive.m`, §4):
//!   `w_m = (hi_m − lo_m)/ndiv`, `g_m = ⌊(f_m − lo_m)/w_m⌋` clamped to
//!   `[0, ndiv − 1]`, and `g_m = 0` when `w_m = 0`. Cells are
//!   `[lo + j·w, lo + (j+1)·w)`; the maximum falls in the last cell.
//! - [`GridRule::LinspaceEdges`] (MOJS, §2): edges
//!   `linspace(lo_m, hi_m, ndiv + 1)`; the 1-based cell is "first edge index
//!   with `f_m ≤ edge`, minus 1, clamped to `[1, ndiv]`". In 0-based terms a
//!   point in `(edge_{j}, edge_{j+1}]` is in cell j and the minimum is in
//!   cell 0, so the two rules differ only for points exactly on an interior
//!   edge (Floor puts them in the upper cell, LinspaceEdges in the lower).
//!
//! Yarpiz's MOPSO widens the grid's box by 10 % of the range on each side
//! before dividing it; [`Grid::build_inflated`] offers that (the spec lists
//! it as an option; MOPSO's default is no inflation, as in PlatEMO).
//!
//! Cells are identified by their coordinate tuple through a hash map, so only
//! occupied cells exist: memory is `O(|A|·M)`, never `ndiv^M`. Cells are
//! numbered in order of first appearance (by member index), which makes every
//! roulette deterministic for a given random stream — the hash map is only
//! used for look-ups, never iterated.
//!
//! Random choices (§4 steps 2 and 6, §2 step 1):
//! - [`Grid::select_leader`]: roulette over the occupied cells with
//!   `P(c) ∝ 1/n_c` (Coello's `x/n_c` with `x = 10`; the constant cancels),
//!   then a uniform member of the chosen cell;
//! - [`Grid::most_crowded_member`] / [`Grid::prune_most_crowded`]: a uniform
//!   member of a most-crowded cell (ties between cells uniform), the MOPSO
//!   repository deletion rule; pruning decrements the cell count after every
//!   deletion.
//!
//! ```
//! use moo::algorithms::grid::{Grid, GridRule};
//! use moo::rng::{Purpose, RngStreams};
//! let archive = [[0.0, 1.0], [0.1, 0.9], [0.5, 0.5], [1.0, 0.0]];
//! let grid = Grid::build(&archive, 2, GridRule::Floor).unwrap();
//! assert_eq!(grid.cell_of(0), &[0, 1]);
//! assert_eq!(grid.cell_of(2), &[1, 1]);
//! assert_eq!(grid.occupied_cells(), 3); // points 0 and 1 share a cell
//! let mut rng = RngStreams::new(1).population(1, Purpose::Leader);
//! let leader = grid.select_leader(&mut rng).unwrap();
//! assert!(leader < archive.len());
//! let victim = grid.most_crowded_member(&mut rng).unwrap();
//! assert!(victim == 0 || victim == 1);
//! ```

use std::collections::HashMap;

use rand::Rng;

use crate::error::MooError;

/// How an objective value is mapped to its cell coordinate (see the module
/// documentation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum GridRule {
    /// `⌊(f − lo)/w⌋` clamped to `[0, ndiv − 1]` (MOPSO, PlatEMO).
    #[default]
    Floor,
    /// First `linspace(lo, hi, ndiv + 1)` edge with `f ≤ edge`, minus one,
    /// clamped (MOJS / Martínez-Cagigal), reported 0-based.
    LinspaceEdges,
}

/// One occupied hypercube.
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    /// Per-objective cell coordinates, each in `0..ndiv`.
    pub coords: Vec<usize>,
    /// Indices (into the points the grid was built from) of the live members.
    pub members: Vec<usize>,
}

/// A hypercube grid over a point set (see the module documentation).
#[derive(Debug, Clone)]
pub struct Grid {
    ndiv: usize,
    rule: GridRule,
    n_obj: usize,
    lower: Vec<f64>,
    upper: Vec<f64>,
    /// Row-major `n × n_obj` cell coordinates of every point.
    coords: Vec<usize>,
    /// Cell number of every point, `None` once pruned.
    cell_of_member: Vec<Option<usize>>,
    cells: Vec<Cell>,
    live: usize,
}

impl Grid {
    /// Builds the grid over `points` (objective vectors) with `ndiv`
    /// divisions per objective.
    ///
    /// Errors ([`MooError::InvalidParameter`]) when `ndiv` is 0, when the
    /// vectors have different lengths or when a value is not finite. An empty
    /// point set gives an empty grid.
    pub fn build<P: AsRef<[f64]>>(
        points: &[P],
        ndiv: usize,
        rule: GridRule,
    ) -> Result<Self, MooError> {
        Self::build_inflated(points, ndiv, rule, 0.0)
    }

    /// As [`Grid::build`], with the grid's box widened by `inflation` times
    /// the range on each side of every objective (Yarpiz's MOPSO uses 0.1),
    /// so the extreme members are not pinned to the outermost cells.
    /// `inflation` must be finite and ≥ 0; 0 is [`Grid::build`].
    ///
    /// ```
    /// use moo::algorithms::grid::{Grid, GridRule};
    /// let pts = [[0.0], [0.15], [1.0]];
    /// let plain = Grid::build(&pts, 6, GridRule::Floor).unwrap();
    /// let wide = Grid::build_inflated(&pts, 6, GridRule::Floor, 0.1).unwrap();
    /// assert_eq!(plain.cell_of(1), &[0]); // 0.15 / (1/6) = 0.9
    /// assert_eq!(wide.cell_of(1), &[1]); // (0.15 + 0.1) / 0.2 = 1.25
    /// assert_eq!(wide.lower(), &[-0.1]);
    /// ```
    pub fn build_inflated<P: AsRef<[f64]>>(
        points: &[P],
        ndiv: usize,
        rule: GridRule,
        inflation: f64,
    ) -> Result<Self, MooError> {
        let invalid = |name: &str, value: String, expected: &str| MooError::InvalidParameter {
            algorithm: "grid".into(),
            name: name.into(),
            value,
            expected: expected.into(),
        };
        if ndiv == 0 {
            return Err(invalid("ndiv", "0".into(), "at least 1 division"));
        }
        if !(inflation.is_finite() && inflation >= 0.0) {
            return Err(invalid(
                "inflation",
                inflation.to_string(),
                "a finite fraction of the range >= 0",
            ));
        }
        let n_obj = points.first().map_or(0, |p| p.as_ref().len());
        let mut lower = vec![f64::INFINITY; n_obj];
        let mut upper = vec![f64::NEG_INFINITY; n_obj];
        for (i, p) in points.iter().enumerate() {
            let p = p.as_ref();
            if p.len() != n_obj {
                return Err(invalid(
                    &format!("points[{i}]"),
                    format!("{} objectives", p.len()),
                    &format!("{n_obj} objectives like points[0]"),
                ));
            }
            for (m, &v) in p.iter().enumerate() {
                if !v.is_finite() {
                    return Err(invalid(
                        &format!("points[{i}][{m}]"),
                        v.to_string(),
                        "a finite objective value",
                    ));
                }
                lower[m] = lower[m].min(v);
                upper[m] = upper[m].max(v);
            }
        }
        if inflation > 0.0 {
            for (lo, hi) in lower.iter_mut().zip(upper.iter_mut()) {
                let margin = inflation * (*hi - *lo);
                *lo -= margin;
                *hi += margin;
            }
        }
        let edges: Vec<Vec<f64>> = match rule {
            GridRule::Floor => Vec::new(),
            GridRule::LinspaceEdges => (0..n_obj)
                .map(|m| linspace(lower[m], upper[m], ndiv + 1))
                .collect(),
        };
        let n = points.len();
        let mut coords = Vec::with_capacity(n * n_obj);
        for p in points {
            for (m, &v) in p.as_ref().iter().enumerate() {
                let g = match rule {
                    GridRule::Floor => floor_index(v, lower[m], upper[m], ndiv),
                    GridRule::LinspaceEdges => edge_index(v, &edges[m]),
                };
                coords.push(g);
            }
        }
        let mut lookup: HashMap<&[usize], usize> = HashMap::with_capacity(n);
        let mut cells: Vec<Cell> = Vec::new();
        let mut cell_of_member = Vec::with_capacity(n);
        for i in 0..n {
            let key = &coords[i * n_obj..(i + 1) * n_obj];
            let c = *lookup.entry(key).or_insert_with(|| {
                cells.push(Cell {
                    coords: key.to_vec(),
                    members: Vec::new(),
                });
                cells.len() - 1
            });
            cells[c].members.push(i);
            cell_of_member.push(Some(c));
        }
        drop(lookup);
        Ok(Self {
            ndiv,
            rule,
            n_obj,
            lower,
            upper,
            coords,
            cell_of_member,
            cells,
            live: n,
        })
    }

    /// Divisions per objective.
    pub fn ndiv(&self) -> usize {
        self.ndiv
    }

    /// The index rule the grid was built with.
    pub fn rule(&self) -> GridRule {
        self.rule
    }

    /// The grid's lower corner: per-objective minimum of the points, minus
    /// the inflation margin.
    pub fn lower(&self) -> &[f64] {
        &self.lower
    }

    /// The grid's upper corner: per-objective maximum of the points, plus
    /// the inflation margin.
    pub fn upper(&self) -> &[f64] {
        &self.upper
    }

    /// Number of points the grid was built from (pruned ones included).
    pub fn len(&self) -> usize {
        self.cell_of_member.len()
    }

    /// True when the grid was built from no points.
    pub fn is_empty(&self) -> bool {
        self.cell_of_member.is_empty()
    }

    /// Number of points not pruned yet.
    pub fn live(&self) -> usize {
        self.live
    }

    /// Cell coordinates of point `i` (each in `0..ndiv`), also after it was
    /// pruned.
    ///
    /// # Panics
    /// When `i` is not a point index.
    pub fn cell_of(&self, i: usize) -> &[usize] {
        &self.coords[i * self.n_obj..(i + 1) * self.n_obj]
    }

    /// The occupied cells, in order of first appearance. A cell emptied by
    /// pruning stays listed with no members.
    pub fn cells(&self) -> &[Cell] {
        &self.cells
    }

    /// Number of cells with at least one live member.
    pub fn occupied_cells(&self) -> usize {
        self.cells.iter().filter(|c| !c.members.is_empty()).count()
    }

    /// Number of live members sharing point `i`'s cell (0 once `i` is pruned).
    pub fn crowding_of(&self, i: usize) -> usize {
        self.cell_of_member[i].map_or(0, |c| self.cells[c].members.len())
    }

    /// Leader roulette (`algorithms.md` §4 step 2, §2 step 1): an occupied
    /// cell with probability `∝ 1/n_cell`, then a uniform live member of it.
    /// `None` when no point is live.
    pub fn select_leader<R: Rng + ?Sized>(&self, rng: &mut R) -> Option<usize> {
        let total: f64 = self
            .cells
            .iter()
            .filter(|c| !c.members.is_empty())
            .map(|c| 1.0 / c.members.len() as f64)
            .sum();
        if total <= 0.0 {
            return None;
        }
        let target = rng.random::<f64>() * total;
        let mut acc = 0.0;
        let mut chosen = None;
        for cell in self.cells.iter().filter(|c| !c.members.is_empty()) {
            chosen = Some(cell);
            acc += 1.0 / cell.members.len() as f64;
            if target < acc {
                break;
            }
        }
        // Rounding can leave `target` a hair above the last partial sum; the
        // last occupied cell then takes it, which is what the loop leaves in
        // `chosen`.
        let cell = chosen?;
        Some(cell.members[rng.random_range(0..cell.members.len())])
    }

    /// A uniform live member of a most-crowded cell (ties between cells
    /// broken uniformly): the MOPSO repository deletion victim (§4 step 6).
    /// `None` when no point is live.
    pub fn most_crowded_member<R: Rng + ?Sized>(&self, rng: &mut R) -> Option<usize> {
        let c = self.most_crowded_cell(rng)?;
        let members = &self.cells[c].members;
        Some(members[rng.random_range(0..members.len())])
    }

    /// Deletes most-crowded-cell members one at a time (each a fresh
    /// [`Grid::most_crowded_member`] draw, the cell count decremented after
    /// every deletion) until at most `keep` points are live. Returns the
    /// deleted indices in deletion order.
    pub fn prune_most_crowded<R: Rng + ?Sized>(&mut self, keep: usize, rng: &mut R) -> Vec<usize> {
        let mut removed = Vec::with_capacity(self.live.saturating_sub(keep));
        while self.live > keep {
            let Some(c) = self.most_crowded_cell(rng) else {
                break;
            };
            let members = &mut self.cells[c].members;
            let victim = members.swap_remove(rng.random_range(0..members.len()));
            self.cell_of_member[victim] = None;
            self.live -= 1;
            removed.push(victim);
        }
        removed
    }

    fn most_crowded_cell<R: Rng + ?Sized>(&self, rng: &mut R) -> Option<usize> {
        let max = self.cells.iter().map(|c| c.members.len()).max()?;
        if max == 0 {
            return None;
        }
        let tied: Vec<usize> = (0..self.cells.len())
            .filter(|&c| self.cells[c].members.len() == max)
            .collect();
        Some(if tied.len() == 1 {
            tied[0]
        } else {
            tied[rng.random_range(0..tied.len())]
        })
    }
}

/// PlatEMO's floor rule; a zero-width objective puts everyone in cell 0
/// (their `NaN → 0`).
fn floor_index(v: f64, lo: f64, hi: f64, ndiv: usize) -> usize {
    let width = (hi - lo) / ndiv as f64;
    if width <= 0.0 || !width.is_finite() {
        return 0;
    }
    let g = ((v - lo) / width).floor();
    if g <= 0.0 {
        0
    } else {
        (g as usize).min(ndiv - 1)
    }
}

/// MATLAB `linspace(lo, hi, n)`: `lo + j·(hi − lo)/(n − 1)` with the last
/// edge set to `hi` exactly.
fn linspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let step = (hi - lo) / (n - 1) as f64;
    let mut edges: Vec<f64> = (0..n).map(|j| lo + j as f64 * step).collect();
    edges[n - 1] = hi;
    edges
}

/// The MOJS rule in 0-based form: `k` = first edge index with `v ≤ edge`
/// (`n_edges` when none, which cannot happen for a point of the archive);
/// 1-based cell `k` clamped to `[1, ndiv]`, minus one.
fn edge_index(v: f64, edges: &[f64]) -> usize {
    let ndiv = edges.len() - 1;
    let k = edges.partition_point(|&e| e < v);
    k.clamp(1, ndiv) - 1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn index_rules_on_edges() {
        // lo = 0, hi = 1, ndiv = 4: edges 0, .25, .5, .75, 1
        assert_eq!(floor_index(0.0, 0.0, 1.0, 4), 0);
        assert_eq!(floor_index(0.25, 0.0, 1.0, 4), 1);
        assert_eq!(floor_index(0.3, 0.0, 1.0, 4), 1);
        assert_eq!(floor_index(1.0, 0.0, 1.0, 4), 3);
        assert_eq!(floor_index(0.7, 0.7, 0.7, 4), 0);
        let e = linspace(0.0, 1.0, 5);
        assert_eq!(e, vec![0.0, 0.25, 0.5, 0.75, 1.0]);
        assert_eq!(edge_index(0.0, &e), 0);
        assert_eq!(edge_index(0.25, &e), 0);
        assert_eq!(edge_index(0.3, &e), 1);
        assert_eq!(edge_index(1.0, &e), 3);
        assert_eq!(edge_index(0.7, &linspace(0.7, 0.7, 5)), 0);
    }

    #[test]
    fn bad_input_is_an_error() {
        assert!(Grid::build(&[[0.0, 1.0]], 0, GridRule::Floor).is_err());
        let e = Grid::build(&[[0.0, f64::NAN]], 3, GridRule::Floor).unwrap_err();
        assert!(e.to_string().contains("points[0][1]"), "{e}");
        let ragged: Vec<Vec<f64>> = vec![vec![0.0, 1.0], vec![0.0]];
        let e = Grid::build(&ragged, 3, GridRule::Floor).unwrap_err();
        assert!(e.to_string().contains("points[1]"), "{e}");
        let empty: [[f64; 2]; 0] = [];
        let g = Grid::build(&empty, 3, GridRule::Floor).unwrap();
        let mut rng = crate::rng::RngStreams::new(0).population(0, crate::rng::Purpose::Leader);
        assert_eq!(g.select_leader(&mut rng), None);
        assert_eq!(g.most_crowded_member(&mut rng), None);
    }
}
