//! The convergence record of a plan (`architecture.md` "observers"; the paper's convergence
//! figure): [`Recorder`] keeps, after initialisation and after every iteration, the objective
//! vectors of the **feasible** archive members (multi-objective runs) or the best scalar cost
//! (single-objective `js`). Copying the archive is cheap next to an iteration (N evaluations);
//! the hypervolume itself is computed after the run ([`convergence_curve`]), so it does not
//! inflate the measured optimization time.

use moo::observer::{Observer, Progress};
use moo::RunResult;
use pareto::indicators::Normalization;

/// One recorded state of a run's archive.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    /// Completed iterations (0 = after initialisation).
    pub iteration: usize,
    /// Evaluations so far.
    pub evaluations: usize,
    /// Archive size (feasible or not).
    pub archive_size: usize,
    /// Objective vectors of the feasible archive members.
    pub feasible: Vec<Vec<f64>>,
    /// Single-objective runs: the best member's cost and whether it is feasible.
    pub best_scalar: Option<(f64, bool)>,
}

/// Records every UAV's archive after each iteration (see the module docs).
#[derive(Debug, Default)]
pub struct Recorder {
    /// Per UAV (priority order), the snapshots of its run.
    pub runs: Vec<Vec<Snapshot>>,
    current: Vec<Snapshot>,
}

impl Recorder {
    fn record(&mut self, p: &Progress<'_>) {
        let set = p.pareto_set;
        let single = set.first().is_some_and(|s| s.objectives.len() == 1);
        let best_scalar = if single {
            set.iter()
                .min_by(|a, b| {
                    a.violation
                        .total_cmp(&b.violation)
                        .then(a.objectives[0].total_cmp(&b.objectives[0]))
                })
                .map(|s| (s.objectives[0], s.is_feasible()))
        } else {
            None
        };
        self.current.push(Snapshot {
            iteration: p.iteration,
            evaluations: p.evaluations,
            archive_size: set.len(),
            feasible: if single {
                Vec::new()
            } else {
                set.iter()
                    .filter(|s| s.is_feasible())
                    .map(|s| s.objectives.clone())
                    .collect()
            },
            best_scalar,
        });
    }
}

impl Observer for Recorder {
    fn on_start(&mut self, p: &Progress<'_>) {
        self.current.clear();
        self.record(p);
    }
    fn on_iteration(&mut self, p: &Progress<'_>) {
        self.record(p);
    }
    fn on_finish(&mut self, _r: &RunResult) {
        self.runs.push(std::mem::take(&mut self.current));
    }
}

/// A convergence curve: `(iteration, value)` pairs and what the value is.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// Iterations.
    pub iterations: Vec<usize>,
    /// Values (hypervolume or best cost).
    pub values: Vec<f64>,
    /// What the values are, with their normalisation.
    pub what: &'static str,
}

/// The convergence curve of one run: for single-objective runs the best scalar cost per
/// iteration; otherwise the hypervolume of the feasible archive normalised by the **final**
/// feasible archive's ideal and nadir points with the reference point 1.1 in every objective
/// ([`pareto::indicators::Normalization`], whose zero-range rule is the workspace's one). An
/// iteration with no feasible member, or a run whose final archive has none, has hypervolume 0.
pub fn convergence_curve(snapshots: &[Snapshot]) -> Curve {
    if snapshots.iter().any(|s| s.best_scalar.is_some()) {
        let (iterations, values) = snapshots
            .iter()
            .filter_map(|s| s.best_scalar.map(|(c, _)| (s.iteration, c)))
            .unzip();
        return Curve {
            iterations,
            values,
            what: "best scalar cost",
        };
    }
    let last = snapshots
        .last()
        .map(|s| s.feasible.as_slice())
        .unwrap_or(&[]);
    let norm = Normalization::of(last);
    let values = snapshots
        .iter()
        .map(|s| norm.as_ref().map_or(0.0, |n| n.hypervolume(&s.feasible)))
        .collect();
    Curve {
        iterations: snapshots.iter().map(|s| s.iteration).collect(),
        values,
        what: "hypervolume (normalised, r = 1.1)",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn snap(iteration: usize, feasible: Vec<Vec<f64>>) -> Snapshot {
        Snapshot {
            iteration,
            evaluations: 0,
            archive_size: feasible.len(),
            feasible,
            best_scalar: None,
        }
    }

    #[test]
    fn curve_normalises_by_the_final_front() {
        // Final front (0,1), (1,0): normalised, each point covers 1.1 × 0.1, union
        // 1.1·1.1 − 1·1 = 0.21.
        let s = vec![
            snap(0, vec![]),
            snap(1, vec![vec![2.0, 2.0]]),
            snap(2, vec![vec![0.0, 1.0], vec![1.0, 0.0]]),
        ];
        let c = convergence_curve(&s);
        assert_eq!(c.iterations, vec![0, 1, 2]);
        assert_eq!(c.values[0], 0.0);
        assert_eq!(c.values[1], 0.0, "(2, 2) lies beyond the reference point");
        assert!((c.values[2] - 0.21).abs() < 1e-12, "{}", c.values[2]);
    }

    #[test]
    fn single_objective_curve_is_the_best_cost() {
        let mut a = snap(0, vec![]);
        a.best_scalar = Some((3.0, false));
        let mut b = snap(1, vec![]);
        b.best_scalar = Some((2.5, true));
        let c = convergence_curve(&[a, b]);
        assert_eq!(c.values, vec![3.0, 2.5]);
        assert_eq!(c.what, "best scalar cost");
    }
}
