//! Observers of `firepath plan` (issue #7; `architecture.md` "observers"): a progress display
//! per UAV and a recorder of the per-iteration data the convergence figure needs.
//!
//! [`plan_fleet`](uav::fleet::plan_fleet) runs the UAVs one after the other with the same
//! observers, so both observers move to the next UAV when a run finishes (`on_finish`).
//!
//! - [`FleetProgress`]: an `indicatif` bar per UAV (iterations, evaluations, archive size, ETA)
//!   when stderr is a terminal; otherwise plain log lines at the start, every tenth of the
//!   budget and the end, so a log file stays short.
//! - [`Recorder`]: after initialisation and after every iteration, the objective vectors of the
//!   **feasible** archive members (multi-objective runs) or the best scalar cost (single
//!   objective `js`). Copying the archive is cheap next to an iteration (N evaluations); the
//!   hypervolume itself is computed after the run ([`convergence_curve`]), so it does not
//!   inflate the measured optimization time.

use std::io::IsTerminal as _;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use moo::observer::{Observer, Progress};
use moo::RunResult;

/// Progress display for a fleet run: one bar (or log lines) per UAV, in priority order.
#[derive(Debug)]
pub struct FleetProgress {
    ids: Vec<String>,
    current: usize,
    bar: Option<ProgressBar>,
    terminal: bool,
    /// Last tenth of the budget logged (plain mode).
    logged_tenth: usize,
    /// Prefix of every line (e.g. the algorithm and run in comparison mode).
    label: String,
    quiet: bool,
}

impl FleetProgress {
    /// A display for the UAVs `ids` (priority order); bars when stderr is a terminal.
    pub fn new(ids: Vec<String>, label: impl Into<String>) -> Self {
        Self {
            ids,
            current: 0,
            bar: None,
            terminal: std::io::stderr().is_terminal(),
            logged_tenth: 0,
            label: label.into(),
            quiet: false,
        }
    }

    /// A display that shows nothing (comparison mode logs per run instead).
    pub fn quiet(mut self) -> Self {
        self.quiet = true;
        self
    }

    fn uav(&self) -> &str {
        self.ids.get(self.current).map_or("?", String::as_str)
    }

    fn prefix(&self) -> String {
        if self.label.is_empty() {
            self.uav().to_string()
        } else {
            format!("{} {}", self.label, self.uav())
        }
    }
}

fn status(p: &Progress<'_>) -> String {
    format!(
        "{} evaluations, archive {}",
        p.evaluations,
        p.pareto_set.len()
    )
}

impl Observer for FleetProgress {
    fn on_start(&mut self, p: &Progress<'_>) {
        if self.quiet {
            return;
        }
        self.logged_tenth = 0;
        if self.terminal {
            let bar = ProgressBar::with_draw_target(
                Some(p.max_iterations as u64),
                ProgressDrawTarget::stderr(),
            );
            // A fixed template: it cannot fail to parse, and the default style is a fine fallback.
            let style = ProgressStyle::with_template(
                "{prefix:>12} [{bar:30}] {pos}/{len} it  {msg}  ETA {eta}",
            )
            .map(|s| s.progress_chars("=> "))
            .unwrap_or_else(|_| ProgressStyle::default_bar());
            bar.set_style(style);
            bar.set_prefix(self.prefix());
            bar.set_message(status(p));
            self.bar = Some(bar);
        } else {
            eprintln!(
                "{}: {} on {}, {} iterations planned, {}",
                self.prefix(),
                p.algorithm,
                p.problem,
                p.max_iterations,
                status(p)
            );
        }
    }

    fn on_iteration(&mut self, p: &Progress<'_>) {
        if self.quiet {
            return;
        }
        if let Some(bar) = &self.bar {
            bar.set_position(p.iteration as u64);
            bar.set_message(status(p));
        } else if !self.terminal {
            let tenth = (p.fraction * 10.0).floor() as usize;
            if tenth > self.logged_tenth && tenth < 10 {
                self.logged_tenth = tenth;
                eprintln!(
                    "{}: iteration {}/{}, {}, {:.2} s",
                    self.prefix(),
                    p.iteration,
                    p.max_iterations,
                    status(p),
                    p.elapsed.as_secs_f64()
                );
            }
        }
    }

    fn on_finish(&mut self, r: &RunResult) {
        if !self.quiet {
            let msg = format!(
                "{} evaluations, Pareto set {}, {:.3} s",
                r.evaluations,
                r.pareto_set.len(),
                r.elapsed.as_secs_f64()
            );
            match self.bar.take() {
                Some(bar) => {
                    bar.set_position(r.iterations as u64);
                    bar.finish_with_message(msg);
                }
                None => eprintln!(
                    "{}: done, {} iterations, {msg}",
                    self.prefix(),
                    r.iterations
                ),
            }
        }
        self.current += 1;
    }
}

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
/// feasible archive's range (`(f − ideal)/(nadir − ideal)`, a zero range taken as 1) with the
/// reference point 1.1 in every objective (`pareto::indicators::hypervolume`). An iteration
/// with no feasible member has hypervolume 0.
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
    let (ideal, nadir) = if last.is_empty() {
        (Vec::new(), Vec::new())
    } else {
        pareto::decision::ideal_nadir(last)
    };
    let values = snapshots
        .iter()
        .map(|s| normalized_hv(&s.feasible, &ideal, &nadir))
        .collect();
    Curve {
        iterations: snapshots.iter().map(|s| s.iteration).collect(),
        values,
        what: "hypervolume (normalised, r = 1.1)",
    }
}

/// Hypervolume of `points` normalised by `(ideal, nadir)` with reference point 1.1.
pub fn normalized_hv(points: &[Vec<f64>], ideal: &[f64], nadir: &[f64]) -> f64 {
    if points.is_empty() || ideal.is_empty() {
        return 0.0;
    }
    let norm: Vec<Vec<f64>> = points.iter().map(|p| normalize(p, ideal, nadir)).collect();
    let r = vec![1.1; ideal.len()];
    let hv = pareto::indicators::hypervolume(&norm, &r);
    if hv.is_finite() {
        hv
    } else {
        0.0
    }
}

/// `(f − ideal)/(nadir − ideal)` per objective, a zero range taken as 1.
pub fn normalize(p: &[f64], ideal: &[f64], nadir: &[f64]) -> Vec<f64> {
    p.iter()
        .zip(ideal.iter().zip(nadir))
        .map(|(f, (lo, hi))| {
            let range = hi - lo;
            if range > 0.0 {
                (f - lo) / range
            } else {
                f - lo
            }
        })
        .collect()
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
