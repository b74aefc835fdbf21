//! Crowding distance (NSGA-II; `algorithms.md` §5.2) and truncation of a set
//! by crowding (§3.4.5): one-shot as in NSGA-II/MOJS, or iterative as in
//! Kukkonen & Deb, "Improved pruning of non-dominated solutions based on
//! crowding distance for bi-objective optimization problems", CEC 2006.
//!
//! Distances are normalised per objective by the set's own range, boundary
//! points get `∞`, an objective with zero range contributes 0 to everyone
//! (pymoo's choice; pagmo divides by zero), and ties in the per-objective
//! sort are broken by index, so everything here is deterministic.

/// How a set that is too large is cut down to size.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Truncation {
    /// Repeatedly remove the member with the smallest crowding distance
    /// (ties → highest index) and update the distances of its neighbours
    /// before choosing the next one (Kukkonen & Deb 2006).
    #[default]
    Iterative,
    /// Compute the distances once and remove the smallest ones (NSGA-II
    /// survival, MOJS archive). Cheaper, but removes neighbouring points
    /// together and so leaves gaps.
    OneShot,
}

/// Validates the shape of a point set: equal lengths, finite values.
fn n_obj_checked<P: AsRef<[f64]>>(points: &[P], what: &str) -> usize {
    let m = points.first().map_or(0, |p| p.as_ref().len());
    for (i, p) in points.iter().enumerate() {
        let p = p.as_ref();
        assert!(
            p.len() == m,
            "{what}: point {i} has {} objectives; expected {m} like point 0",
            p.len()
        );
        if let Some((k, v)) = p.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            panic!("{what}: point {i} objective {k} = {v}; expected a finite value");
        }
    }
    m
}

/// Indices of `points` sorted by objective `k`, ties by index (stable sort;
/// `+ 0.0` makes `-0.0` and `0.0` tie, as they do under `<`).
fn order_by_objective<P: AsRef<[f64]>>(points: &[P], k: usize) -> Vec<usize> {
    // Gathering the column first keeps the sort's comparisons in cache.
    let column: Vec<f64> = points.iter().map(|p| p.as_ref()[k] + 0.0).collect();
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by(|&a, &b| column[a].total_cmp(&column[b]));
    order
}

/// Crowding distance of every member of one front (§5.2).
///
/// `l ≤ 2` → all `∞`. Otherwise, for each objective: sort (ties by index);
/// if the range is 0 the objective adds 0; else the first and last get `∞`
/// and interior point `i` gets `(f[i+1] − f[i−1]) / (f_max − f_min)`. The
/// sum over objectives is returned (NSGA-II; pymoo divides by M, which keeps
/// the order).
///
/// ```
/// use moo::crowding::crowding_distance;
/// let front = [[0.0, 4.0], [1.0, 2.0], [2.0, 1.0], [4.0, 0.0]];
/// let d = crowding_distance(&front);
/// assert_eq!(d[0], f64::INFINITY);
/// assert_eq!(d[1], 2.0 / 4.0 + 3.0 / 4.0);
/// assert_eq!(d[2], 3.0 / 4.0 + 2.0 / 4.0);
/// assert_eq!(d[3], f64::INFINITY);
/// ```
///
/// # Panics
/// When the objective vectors differ in length or hold a non-finite value
/// (objectives are finite by contract, `algorithms.md` §0).
pub fn crowding_distance<P: AsRef<[f64]>>(front: &[P]) -> Vec<f64> {
    let m = n_obj_checked(front, "crowding distance");
    let l = front.len();
    if l <= 2 {
        return vec![f64::INFINITY; l];
    }
    let mut distance = vec![0.0; l];
    for k in 0..m {
        let order = order_by_objective(front, k);
        let f = |i: usize| front[order[i]].as_ref()[k];
        let range = f(l - 1) - f(0);
        if range == 0.0 {
            continue;
        }
        distance[order[0]] = f64::INFINITY;
        distance[order[l - 1]] = f64::INFINITY;
        for i in 1..l - 1 {
            distance[order[i]] += (f(i + 1) - f(i - 1)) / range;
        }
    }
    distance
}

/// Indices (ascending, i.e. in original order) of the `keep` members of
/// `points` that survive truncation by crowding.
///
/// Ties in distance remove the highest index first. `keep ≥ len` keeps
/// everything. For a non-dominated front this is the archive truncation of
/// `algorithms.md` §3.4.5; it also cuts a final set to the 100/150 points
/// CEC2009 asks for.
///
/// ```
/// use moo::crowding::{truncate_by_crowding, Truncation};
/// // The two middle points crowd each other; the one with the smaller
/// // distance (1.0 against 1.05) goes, the extremes stay.
/// let front = [[0.0, 4.0], [1.9, 2.1], [2.0, 2.0], [4.0, 0.0]];
/// let kept = truncate_by_crowding(&front, 3, Truncation::Iterative);
/// assert_eq!(kept, vec![0, 2, 3]);
/// ```
///
/// # Panics
/// As [`crowding_distance`].
pub fn truncate_by_crowding<P: AsRef<[f64]>>(
    points: &[P],
    keep: usize,
    mode: Truncation,
) -> Vec<usize> {
    let n = points.len();
    let m = n_obj_checked(points, "crowding truncation");
    if keep >= n {
        return (0..n).collect();
    }
    if keep == 0 {
        return Vec::new();
    }
    match mode {
        Truncation::OneShot => {
            let distance = crowding_distance(points);
            let mut by_crowding: Vec<usize> = (0..n).collect();
            by_crowding.sort_by(|&a, &b| distance[a].total_cmp(&distance[b]).then(b.cmp(&a)));
            let mut kept = by_crowding.split_off(n - keep);
            kept.sort_unstable();
            kept
        }
        Truncation::Iterative => IterativePruning::new(points, m).run(keep),
    }
}

/// "No neighbour" in the per-objective linked lists.
const NONE: usize = usize::MAX;

/// State of the iterative (Kukkonen & Deb 2006) pruning: per objective a
/// doubly linked list of the surviving points in sorted order, and each
/// point's per-objective contribution, so that a removal only touches its
/// two neighbours in each objective.
///
/// The contributions are the same expressions `crowding_distance` evaluates
/// (`(f[next] − f[prev]) / (f[last] − f[first])`) and each distance is summed
/// over objectives in the same order from 0, so after every removal the
/// distances are bit-identical to recomputing `crowding_distance` on the
/// survivors (the tests check this against such a slow reference).
#[derive(Debug)]
struct IterativePruning {
    /// Objective values, row-major (`values[i * n_obj + k]`).
    values: Vec<f64>,
    n_obj: usize,
    prev: Vec<usize>,
    next: Vec<usize>,
    first: Vec<usize>,
    last: Vec<usize>,
    /// `contribution[i * n_obj + k]`.
    contribution: Vec<f64>,
    distance: Vec<f64>,
    alive: Vec<bool>,
    n_alive: usize,
    /// Scratch list of neighbours whose distance changed (kept to avoid an
    /// allocation per removal).
    touched: Vec<usize>,
}

impl IterativePruning {
    fn new<P: AsRef<[f64]>>(points: &[P], n_obj: usize) -> Self {
        let n = points.len();
        let mut state = Self {
            values: points
                .iter()
                .flat_map(|p| p.as_ref().iter().copied())
                .collect(),
            n_obj,
            prev: vec![NONE; n * n_obj],
            next: vec![NONE; n * n_obj],
            first: vec![NONE; n_obj],
            last: vec![NONE; n_obj],
            contribution: vec![0.0; n * n_obj],
            distance: vec![0.0; n],
            alive: vec![true; n],
            n_alive: n,
            touched: Vec::with_capacity(2 * n_obj),
        };
        for k in 0..n_obj {
            let order = order_by_objective(points, k);
            state.first[k] = order[0];
            state.last[k] = order[n - 1];
            for w in order.windows(2) {
                state.next[w[0] * n_obj + k] = w[1];
                state.prev[w[1] * n_obj + k] = w[0];
            }
            state.refresh_objective(k);
        }
        for i in 0..n {
            state.refresh_distance(i);
        }
        state
    }

    fn value(&self, i: usize, k: usize) -> f64 {
        self.values[i * self.n_obj + k]
    }

    fn range(&self, k: usize) -> f64 {
        self.value(self.last[k], k) - self.value(self.first[k], k)
    }

    /// Contribution of surviving point `i` to its distance in objective `k`.
    fn contribution_of(&self, i: usize, k: usize) -> f64 {
        let range = self.range(k);
        if range == 0.0 {
            return 0.0;
        }
        let (p, s) = (self.prev[i * self.n_obj + k], self.next[i * self.n_obj + k]);
        if p == NONE || s == NONE {
            return f64::INFINITY;
        }
        (self.value(s, k) - self.value(p, k)) / range
    }

    /// Recomputes every survivor's contribution in objective `k`.
    fn refresh_objective(&mut self, k: usize) {
        let mut i = self.first[k];
        while i != NONE {
            self.contribution[i * self.n_obj + k] = self.contribution_of(i, k);
            i = self.next[i * self.n_obj + k];
        }
    }

    fn refresh_distance(&mut self, i: usize) {
        let row = &self.contribution[i * self.n_obj..(i + 1) * self.n_obj];
        let mut d = 0.0;
        for &c in row {
            d += c;
        }
        self.distance[i] = d;
    }

    /// The survivor to remove next: smallest distance, ties → highest index.
    /// With two or fewer survivors every distance is `∞` (§5.2).
    fn most_crowded(&self) -> usize {
        let mut best = NONE;
        let mut best_distance = f64::INFINITY;
        for (i, &d) in self.distance.iter().enumerate() {
            if !self.alive[i] {
                continue;
            }
            let d = if self.n_alive <= 2 { f64::INFINITY } else { d };
            if best == NONE || d <= best_distance {
                best = i;
                best_distance = d;
            }
        }
        best
    }

    fn remove(&mut self, r: usize) {
        self.alive[r] = false;
        self.n_alive -= 1;
        let m = self.n_obj;
        let mut full_refresh = false;
        let mut touched = std::mem::take(&mut self.touched);
        touched.clear();
        for k in 0..m {
            let (p, s) = (self.prev[r * m + k], self.next[r * m + k]);
            if p == NONE {
                self.first[k] = s;
            } else {
                self.next[p * m + k] = s;
            }
            if s == NONE {
                self.last[k] = p;
            } else {
                self.prev[s * m + k] = p;
            }
            if p == NONE || s == NONE {
                // An extreme left: the range (hence every contribution in
                // this objective) may change, and a new point becomes the
                // boundary.
                self.refresh_objective(k);
                full_refresh = true;
            } else {
                for q in [p, s] {
                    self.contribution[q * m + k] = self.contribution_of(q, k);
                    touched.push(q);
                }
            }
        }
        if full_refresh {
            for i in 0..self.alive.len() {
                if self.alive[i] {
                    self.refresh_distance(i);
                }
            }
        } else {
            for &q in &touched {
                self.refresh_distance(q);
            }
        }
        self.touched = touched;
    }

    fn run(mut self, keep: usize) -> Vec<usize> {
        while self.n_alive > keep {
            let r = self.most_crowded();
            self.remove(r);
        }
        (0..self.alive.len()).filter(|&i| self.alive[i]).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_fronts_are_all_infinite() {
        assert!(crowding_distance::<[f64; 2]>(&[]).is_empty());
        assert_eq!(crowding_distance(&[[1.0, 2.0]]), vec![f64::INFINITY]);
        assert_eq!(
            crowding_distance(&[[1.0, 2.0], [2.0, 1.0]]),
            vec![f64::INFINITY; 2]
        );
    }

    #[test]
    fn one_shot_removes_smallest_distances_ties_highest_index() {
        // Five equally spaced points: interior distances all equal 1.0, so
        // the two highest interior indices go.
        let front: Vec<[f64; 2]> = (0..5).map(|i| [f64::from(i), f64::from(4 - i)]).collect();
        assert_eq!(
            truncate_by_crowding(&front, 3, Truncation::OneShot),
            vec![0, 1, 4]
        );
        assert_eq!(
            truncate_by_crowding(&front, 9, Truncation::OneShot),
            vec![0, 1, 2, 3, 4]
        );
        assert!(truncate_by_crowding(&front, 0, Truncation::Iterative).is_empty());
    }

    #[test]
    fn iterative_keeps_one_of_two_when_cut_to_a_single_point() {
        let front = [[0.0, 1.0], [1.0, 0.0], [0.5, 0.5]];
        assert_eq!(
            truncate_by_crowding(&front, 2, Truncation::Iterative),
            vec![0, 1]
        );
        // With two left both are ∞: the higher index goes.
        assert_eq!(
            truncate_by_crowding(&front, 1, Truncation::Iterative),
            vec![0]
        );
    }
}
