//! Running a resolved plan and what comes back (spec `uav-model.md` §6–§8): every UAV's
//! problem, run, detailed Pareto-set evaluation, chosen path and convergence curve, the pair
//! separations, the timings, and the summary a front end prints.

use std::fmt::Write as _;
use std::time::{Duration, Instant};

use moo::{RunResult, Solution};
use uav::scenario::Scenario;
use uav::{PathEvaluation, PathProblem, TimedPath};

use crate::convergence::{convergence_curve, Curve, Recorder};
use crate::fleet::{choose_by_rule, plan_fleet, FleetOptions, PairSeparation, RefineReport};
use crate::georef::path_length;
use crate::observe::{PerUav, PlanObserver};
use crate::{PlanError, PlanSettings, ResolvedPlan};

/// One UAV's results.
#[derive(Debug, Clone)]
pub struct UavOutcome {
    /// The UAV's id.
    pub id: String,
    /// The seed its run used ([`crate::fleet::uav_seed`]).
    pub seed: u64,
    /// Its multi-objective problem (with the earlier UAVs' chosen paths): the fleet's own.
    pub problem: PathProblem,
    /// The whole run (final population, Pareto set, history).
    pub run: RunResult,
    /// Detailed evaluation of each member of the final Pareto set, in archive order.
    pub members: Vec<PathEvaluation>,
    /// Index of the chosen member in `run.pareto_set` and `members`.
    pub chosen: usize,
    /// The chosen member (before refinement).
    pub chosen_solution: Solution,
    /// What refinement did (`None` when it is off; `--refine`).
    pub refinement: Option<RefineReport>,
    /// Detailed evaluation of the path flown: the refined one when refinement is on, else
    /// `members[chosen]`.
    pub flown: PathEvaluation,
    /// The chosen path as flown (what later UAVs keep away from).
    pub path: TimedPath,
    /// The convergence curve of the run.
    pub convergence: Curve,
}

impl UavOutcome {
    /// The detailed evaluation of the path to fly: the chosen member's, refined when
    /// refinement is on.
    pub fn chosen_evaluation(&self) -> &PathEvaluation {
        &self.flown
    }

    /// The decision vector flown: the refined one, else the chosen member's.
    pub fn flown_x(&self) -> &[f64] {
        self.refinement
            .as_ref()
            .map_or(&self.chosen_solution.x, |r| &r.x)
    }

    /// True when the chosen path violates no constraint.
    pub fn is_feasible(&self) -> bool {
        self.chosen_evaluation().is_feasible()
    }
}

/// Wall times of a plan.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Timings {
    /// Loading and resolving the scenario (set by the front end that measured it).
    pub load_scenario: Duration,
    /// The whole fleet planning (problem building and member evaluation included).
    pub plan_fleet: Duration,
}

/// A planned fleet with everything the outputs need.
#[derive(Debug, Clone)]
pub struct PlanOutcome {
    /// The scenario as planned (its optimizer section holds the settings).
    pub scenario: Scenario,
    /// The settings.
    pub settings: PlanSettings,
    /// Per UAV, in priority order.
    pub uavs: Vec<UavOutcome>,
    /// Every pair (i < j in priority order) with its closest approach.
    pub pairs: Vec<PairSeparation>,
    /// Wall times.
    pub timings: Timings,
}

impl ResolvedPlan {
    /// Plans the fleet in priority order ([`crate::fleet::plan_fleet`] with the scenario's
    /// optimizer and the settings' choice rule) and evaluates every Pareto-set member in
    /// detail on the fleet's own problems. `observer` sees every UAV's run.
    ///
    /// ```
    /// let mut request = planner::PlanRequest::new("default");
    /// request.population = Some(10);
    /// request.evaluations = Some(20);
    /// let outcome = request.resolve().unwrap().run(&mut planner::NoObserver).unwrap();
    /// assert_eq!(outcome.uavs.len(), 2);
    /// assert_eq!(outcome.pairs.len(), 1);
    /// ```
    pub fn run(&self, observer: &mut dyn PlanObserver) -> Result<PlanOutcome, PlanError> {
        let scenario = &self.scenario;
        let options = FleetOptions {
            threads: self.settings.threads,
            cancel: self.cancel.clone(),
            // The scenario's [optimizer] refine, overridden by `--refine` in `ResolvedPlan::new`.
            ..FleetOptions::from_scenario(scenario)
        };
        let mut recorder = Recorder::default();
        let mut per_uav = PerUav {
            inner: observer,
            ids: scenario.uavs.iter().map(|u| u.id.clone()).collect(),
            current: 0,
        };
        let started = Instant::now();
        let plan = plan_fleet(
            scenario,
            |_, _| crate::fleet::algorithm_for(scenario),
            choose_by_rule(self.settings.rule()?),
            &options,
            &mut [&mut per_uav, &mut recorder],
        )?;
        let uavs = plan
            .uavs
            .into_iter()
            .zip(recorder.runs)
            .map(|(p, snapshots)| {
                let members = p
                    .run
                    .pareto_set
                    .iter()
                    .map(|s| p.problem.evaluate_detailed(&s.x))
                    .collect();
                UavOutcome {
                    id: p.uav_id,
                    seed: p.seed,
                    members,
                    chosen: p.chosen_index,
                    chosen_solution: p.chosen,
                    refinement: p.refinement,
                    flown: p.evaluation,
                    path: p.path,
                    convergence: convergence_curve(&snapshots),
                    run: p.run,
                    problem: p.problem,
                }
            })
            .collect();
        Ok(PlanOutcome {
            scenario: scenario.clone(),
            settings: self.settings.clone(),
            uavs,
            pairs: plan.pairs,
            timings: Timings {
                load_scenario: Duration::ZERO,
                plan_fleet: started.elapsed(),
            },
        })
    }
}

/// The per-UAV summary table (the CLI prints it; the report shows it).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SummaryTable {
    /// Column names.
    pub header: Vec<String>,
    /// One row per UAV, in priority order.
    pub rows: Vec<Vec<String>>,
}

impl PlanOutcome {
    /// True when exports can place the scenario on the globe.
    pub fn is_geographic(&self) -> bool {
        self.scenario.is_geographic()
    }

    /// The summary table: header and one row per UAV.
    pub fn summary_table(&self) -> SummaryTable {
        let Some(first) = self.uavs.first() else {
            return SummaryTable::default();
        };
        let mut header = vec!["UAV".to_string(), "Pareto".to_string()];
        header.extend(
            first
                .problem
                .objective_names()
                .iter()
                .map(|s| s.to_string()),
        );
        header.extend(["feasible", "length", "min_clear_m", "min_sep", "opt_ms"].map(String::from));
        let rows = self
            .uavs
            .iter()
            .map(|u| {
                let e = u.chosen_evaluation();
                let mut row = vec![u.id.clone(), u.run.pareto_set.len().to_string()];
                row.extend(e.objectives.iter().map(|f| format!("{f:.2}")));
                let sep = self
                    .pairs
                    .iter()
                    .filter(|q| q.first == u.id || q.second == u.id)
                    .map(|q| q.min_distance)
                    .fold(f64::INFINITY, f64::min);
                row.push(if e.is_feasible() { "yes" } else { "NO" }.to_string());
                row.push(format!("{:.1}", path_length(e)));
                row.push(format!("{:.1}", e.min_clearance_m));
                row.push(if sep.is_finite() {
                    format!("{sep:.1}")
                } else {
                    "-".to_string()
                });
                row.push(format!("{:.1}", u.run.elapsed.as_secs_f64() * 1e3));
                row
            })
            .collect();
        SummaryTable { header, rows }
    }

    /// The notes of a plan: the rerun line first, then what a reader must know (no
    /// geographic reference, infeasible chosen paths, pairs too close).
    pub fn notes(&self) -> Vec<String> {
        let geographic = self.is_geographic();
        let settings = &self.settings;
        let mut n = vec![format!("rerun: {}", settings.command_line())];
        let (rule, voids) = &self.scenario.nodata;
        if voids.void_cells > 0 {
            n.push(format!(
                "terrain NoData (rule {rule}): {}",
                voids.describe()
            ));
        }
        if !geographic {
            n.push(format!(
                "scenario \"{}\" has no geographic reference (e.g. cell_size_m = 1 or \
                 geographic = false): local-metre CSV/JSON only, no mission files",
                self.scenario.name
            ));
        }
        for u in &self.uavs {
            if !u.is_feasible() {
                let files = if !geographic {
                    ""
                } else if settings.allow_infeasible {
                    "; its flight-plan files were written anyway (--allow-infeasible)"
                } else {
                    "; no flight-plan files (.plan, .waypoints) were written for it (pass \
                     --allow-infeasible to write them)"
                };
                n.push(format!(
                    "{}: no feasible path in the Pareto set; the least-violating one is \
                     reported (violation {}){files}",
                    u.id,
                    u.chosen_evaluation().violation
                ));
            }
        }
        for q in &self.pairs {
            if !q.is_satisfied() {
                n.push(format!(
                    "{} / {}: closest approach {:.1} below the required {:.1}",
                    q.first, q.second, q.min_distance, q.required
                ));
            }
        }
        n
    }

    /// The text a front end prints after a plan: the settings line, the per-UAV table, the
    /// timings (`outputs`: the time spent building the files) and the notes (without the
    /// rerun line), one per line, newline-terminated.
    pub fn summary(&self, outputs: Duration) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "{}", self.settings_line());
        let SummaryTable { header, rows } = self.summary_table();
        let widths: Vec<usize> = (0..header.len())
            .map(|c| {
                rows.iter()
                    .map(|r| r[c].len())
                    .chain(std::iter::once(header[c].len()))
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let line = |cells: &[String]| {
            cells
                .iter()
                .zip(&widths)
                .map(|(c, w)| format!("{c:>w$}"))
                .collect::<Vec<_>>()
                .join("  ")
        };
        let _ = writeln!(s, "{}", line(&header));
        for r in &rows {
            let _ = writeln!(s, "{}", line(r));
        }
        let total: f64 = self.uavs.iter().map(|u| u.run.elapsed.as_secs_f64()).sum();
        let _ = writeln!(
            s,
            "optimization {:.1} ms in total (opt_ms per UAV; problem building {:.1} ms, outputs \
             {:.1} ms)",
            total * 1e3,
            (self.timings.plan_fleet.as_secs_f64() - total) * 1e3,
            outputs.as_secs_f64() * 1e3
        );
        for line in self.refinement_lines() {
            let _ = writeln!(s, "{line}");
        }
        for n in self.notes().iter().skip(1) {
            let _ = writeln!(s, "note: {n}");
        }
        s
    }

    /// `scenario "NAME" (MODEL model), ALGORITHM, N = …, BUDGET, seed …, T thread(s)`: the
    /// first line of [`PlanOutcome::summary`] and of the end of a run.
    pub(crate) fn settings_line(&self) -> String {
        let settings = &self.settings;
        format!(
            "scenario \"{}\" ({} model), {}, N = {}, {}, seed {}, {} thread(s)",
            self.scenario.name,
            self.scenario.cost_model.label(),
            settings.algorithm,
            settings.population,
            match (settings.iterations, settings.evaluations) {
                (_, Some(e)) => format!("{e} evaluations per UAV"),
                (Some(t), None) => format!("{t} iterations per UAV"),
                (None, None) => "scenario budget".to_string(),
            },
            settings.seed,
            self.uavs.first().map_or(0, |u| u.run.threads),
        )
    }

    /// One line per refined UAV (none when refinement is off): `(violation, scalar cost)`
    /// before → after and the evaluations spent of the budget.
    pub fn refinement_lines(&self) -> Vec<String> {
        self.uavs
            .iter()
            .filter_map(|u| {
                let r = u.refinement.as_ref()?;
                let change = if r.before.1 != 0.0 && r.before.0 == r.after.0 {
                    format!(
                        " ({:+.2} %)",
                        100.0 * (r.after.1 - r.before.1) / r.before.1.abs()
                    )
                } else {
                    String::new()
                };
                Some(format!(
                    "refine {}: violation {} -> {}, cost {:.4} -> {:.4}{change}, {} of {} \
                     evaluations ({:.1} ms)",
                    u.id,
                    r.before.0,
                    r.after.0,
                    r.before.1,
                    r.after.1,
                    r.evaluations,
                    r.budget,
                    r.elapsed.as_secs_f64() * 1e3
                ))
            })
            .collect()
    }
}
