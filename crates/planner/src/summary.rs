//! The end of a run as a terminal shows it (issue #17, "The end of a run"): the settings, the
//! per-UAV tables fitted to the terminal's width (column groups of at most `width` characters,
//! units in the headers), the notes and warnings, the output folder and the next steps with
//! paths (`open …/report.html`, `fly: uav1/uav1.plan (QGroundControl) · …`).
//!
//! A run "looks unconverged" ([`PlanOutcome::convergence_warnings`]) when the last 20 % of its
//! iterations still improved the convergence curve (`convergence.csv`: the normalised
//! hypervolume, or the best scalar cost for single-objective runs) by more than 2 % of its
//! final value; the warning gives the command line with four times the budget.
//!
//! Prose lines (notes, warnings) are word-wrapped with a hanging indent when a width is given
//! (a terminal), and a command line is broken with shell continuations (` \`) so it can still
//! be pasted; without a width (a pipe, a log file) they stay one line each, for `grep`.

use std::fmt::Write as _;
use std::path::Path;
use std::time::Duration;

use crate::artefacts::mission::{dji_kmz_possible, return_leg};
use crate::georef::path_length;
use crate::{Artefact, PlanOutcome};

/// Share of the iterations the convergence check looks at (the last 20 %).
pub const TAIL_FRACTION: f64 = 0.2;
/// Relative improvement over that tail above which a run looks unconverged (2 %).
pub const IMPROVEMENT_THRESHOLD: f64 = 0.02;
/// Budget factor of the suggested command.
pub const BUDGET_FACTOR: usize = 4;

/// Widest table when no width is given.
const DEFAULT_WIDTH: usize = 80;

/// A table of right-aligned cells, printed in column groups that fit `width` (the first
/// column, the row label, repeated in every group).
fn fit_table(header: &[String], rows: &[Vec<String>], width: usize) -> String {
    let widths: Vec<usize> = (0..header.len())
        .map(|c| {
            rows.iter()
                .map(|r| r[c].chars().count())
                .chain(std::iter::once(header[c].chars().count()))
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut current: Vec<usize> = Vec::new();
    let mut used = widths.first().copied().unwrap_or(0);
    for c in 1..header.len() {
        if !current.is_empty() && used + 2 + widths[c] > width {
            groups.push(std::mem::take(&mut current));
            used = widths[0];
        }
        used += 2 + widths[c];
        current.push(c);
    }
    if !current.is_empty() {
        groups.push(current);
    }
    let mut s = String::new();
    for g in groups {
        let line = |cells: &[String]| {
            let mut l = format!("{:<w$}", cells[0], w = widths[0]);
            for &c in &g {
                let _ = write!(l, "  {:>w$}", cells[c], w = widths[c]);
            }
            l
        };
        let _ = writeln!(s, "{}", line(header));
        for r in rows {
            let _ = writeln!(s, "{}", line(r));
        }
    }
    s
}

/// Word-wraps `text` to `width` columns; lines after the first start with `indent` spaces.
/// A word longer than a line (a path) stays whole.
pub fn wrap(text: &str, width: Option<usize>, indent: usize) -> String {
    let Some(width) = width else {
        return format!("{text}\n");
    };
    let mut out = String::new();
    let mut line = String::new();
    for word in text.split(' ').filter(|w| !w.is_empty()) {
        let len = line.chars().count();
        if len > indent && len + 1 + word.chars().count() > width {
            let _ = writeln!(out, "{}", line.trim_end());
            line = " ".repeat(indent);
        } else if !line.trim().is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    let _ = writeln!(out, "{}", line.trim_end());
    out
}

/// A shell command broken into lines of at most `width` columns with ` \` continuations
/// (each line after the first indented by `indent + 2`); one line without a width.
pub fn wrap_command(command: &str, width: Option<usize>, indent: usize) -> String {
    let pad = " ".repeat(indent);
    let Some(width) = width else {
        return format!("{pad}{command}\n");
    };
    let mut out = String::new();
    let mut line = pad.clone();
    for word in command.split(' ').filter(|w| !w.is_empty()) {
        let len = line.chars().count();
        // Room for " word \" on this line.
        if len > indent + 2 && len + 1 + word.chars().count() + 2 > width {
            let _ = writeln!(out, "{line} \\");
            line = format!("{pad}  ");
        } else if line.chars().count() > indent && !line.ends_with(' ') {
            line.push(' ');
        }
        line.push_str(word);
    }
    let _ = writeln!(out, "{line}");
    out
}

impl PlanOutcome {
    /// Every UAV whose run looks unconverged (module docs) with its relative gain over the
    /// tail of the run (0.034 = 3.4 %).
    pub fn unconverged(&self) -> Vec<(String, f64)> {
        self.uavs
            .iter()
            .filter_map(|u| {
                let c = &u.convergence;
                let (&last_it, &last) = (c.iterations.last()?, c.values.last()?);
                let from = (last_it as f64 * (1.0 - TAIL_FRACTION)).floor() as usize;
                let k = c.iterations.iter().position(|&i| i >= from)?;
                let before = c.values[k];
                let scale = if c.what.starts_with("best") {
                    before.abs()
                } else {
                    last.abs()
                };
                if !(scale > 0.0 && last.is_finite() && before.is_finite()) {
                    return None;
                }
                // Hypervolume grows, a best cost shrinks.
                let gain = if c.what.starts_with("best") {
                    (before - last) / scale
                } else {
                    (last - before) / scale
                };
                (gain > IMPROVEMENT_THRESHOLD).then(|| (u.id.clone(), gain))
            })
            .collect()
    }

    /// The `warning:` sentences of an unconverged run and the command with
    /// [`BUDGET_FACTOR`] times the budget (`None` when the run looks converged).
    pub fn convergence_warnings(&self) -> Option<(Vec<String>, String)> {
        let slow = self.unconverged();
        if slow.is_empty() {
            return None;
        }
        let mut more = self.settings.clone();
        match (more.iterations, more.evaluations) {
            (_, Some(e)) => more.evaluations = Some(e.saturating_mul(BUDGET_FACTOR)),
            (Some(t), None) => more.iterations = Some(t.saturating_mul(BUDGET_FACTOR)),
            (None, None) => {}
        }
        let what = self.uavs.first().map_or("", |u| u.convergence.what);
        let lines = slow
            .iter()
            .map(|(id, gain)| {
                format!(
                    "{id} looks unconverged: the last {:.0} % of its iterations still improved \
                     its {what} by {:.1} % (more than {:.0} %)",
                    TAIL_FRACTION * 100.0,
                    gain * 100.0,
                    IMPROVEMENT_THRESHOLD * 100.0
                )
            })
            .collect();
        Some((lines, more.command_line()))
    }

    /// Mission-file notes of the end of a run: a `.kmz` not written (speed outside WPML's
    /// range), a return to launch whose straight line crosses a threat.
    fn mission_notes(&self, files: &[Artefact]) -> Vec<String> {
        let mut n = Vec::new();
        let Ok(Some(plans)) = self.flight_plans() else {
            return n;
        };
        for (u, fp) in self.uavs.iter().zip(&plans) {
            let has = |ext: &str| {
                files
                    .iter()
                    .any(|f| f.path == Path::new(&u.id).join(format!("{}.{ext}", u.id)))
            };
            if !has("plan") {
                continue;
            }
            if !dji_kmz_possible(fp) {
                let (lo, hi) = mission::dji_kmz::SPEED_RANGE_MPS;
                n.push(format!(
                    "{}: no DJI .kmz: airspeed {} m/s is outside the {lo}–{hi} m/s DJI \
                     waylines accept",
                    u.id, fp.speed_mps
                ));
            }
            if fp.end == mission::MissionEnd::Rtl {
                let leg = return_leg(&self.scenario, u.chosen_evaluation());
                if !leg.crosses.is_empty() {
                    n.push(format!(
                        "{}: return to launch flies straight home over {} (no-fly; the \
                         autopilot does not avoid it): check the return, or use \
                         --mission-end land or loiter",
                        u.id,
                        leg.crosses.join(", ")
                    ));
                }
            }
        }
        n
    }

    /// What a terminal shows at the end of a run (module docs): settings, tables fitted to
    /// `width` (80 columns without one), timings, notes, warnings, the output folder
    /// `out_dir` and the next steps for the files written (`files`). `width` `None` keeps
    /// every prose line whole.
    pub fn end_of_run(
        &self,
        files: &[Artefact],
        outputs: Duration,
        out_dir: &Path,
        width: Option<usize>,
    ) -> String {
        let table_width = width.unwrap_or(DEFAULT_WIDTH);
        let mut s = String::new();
        s += &wrap(&self.settings_line(), Some(table_width), 2);
        // The chosen paths: what a pilot checks first.
        let header: Vec<String> = [
            "UAV",
            "Pareto",
            "feasible",
            "length m",
            "min clear m",
            "min sep m",
            "opt s",
        ]
        .map(String::from)
        .to_vec();
        let rows: Vec<Vec<String>> = self
            .uavs
            .iter()
            .map(|u| {
                let e = u.chosen_evaluation();
                let sep = self
                    .pairs
                    .iter()
                    .filter(|q| q.first == u.id || q.second == u.id)
                    .map(|q| q.min_distance)
                    .fold(f64::INFINITY, f64::min);
                vec![
                    u.id.clone(),
                    u.run.pareto_set.len().to_string(),
                    if e.is_feasible() { "yes" } else { "NO" }.to_string(),
                    format!("{:.1}", path_length(e)),
                    format!("{:.1}", e.min_clearance_m),
                    if sep.is_finite() {
                        format!("{sep:.1}")
                    } else {
                        "-".to_string()
                    },
                    format!("{:.2}", u.run.elapsed.as_secs_f64()),
                ]
            })
            .collect();
        s += &fit_table(&header, &rows, table_width);
        if let Some(first) = self.uavs.first() {
            let _ = writeln!(s, "chosen paths' objectives (minimised):");
            let mut header = vec!["UAV".to_string()];
            // The names of front.csv's columns, units included (`F1_length_m`).
            header.extend(
                first
                    .problem
                    .objective_names()
                    .iter()
                    .map(|n| n.to_string()),
            );
            let rows: Vec<Vec<String>> = self
                .uavs
                .iter()
                .map(|u| {
                    let mut r = vec![u.id.clone()];
                    r.extend(
                        u.chosen_evaluation()
                            .objectives
                            .iter()
                            .map(|f| format!("{f:.2}")),
                    );
                    r
                })
                .collect();
            s += &fit_table(&header, &rows, table_width);
        }
        let total: f64 = self.uavs.iter().map(|u| u.run.elapsed.as_secs_f64()).sum();
        s += &wrap(
            &format!(
                "optimization {:.2} s (problem building {:.2} s, outputs {:.2} s)",
                total,
                (self.timings.plan_fleet.as_secs_f64() - total).max(0.0),
                outputs.as_secs_f64()
            ),
            width,
            2,
        );
        for line in self.refinement_lines() {
            s += &wrap(&line, width, 2);
        }
        let mut notes: Vec<String> = self.notes().into_iter().skip(1).collect();
        notes.extend(self.mission_notes(files));
        for n in notes {
            s += &wrap(&format!("note: {n}"), width, 6);
        }
        if let Some((lines, command)) = self.convergence_warnings() {
            for l in lines {
                s += &wrap(&format!("warning: {l}"), width, 9);
            }
            s += &wrap(
                &format!(
                    "warning: for {BUDGET_FACTOR}× the budget (about {BUDGET_FACTOR}× the \
                     optimization time), run:"
                ),
                width,
                9,
            );
            s += &wrap_command(&command, width, 4);
        }
        s += &wrap(&format!("wrote {}", out_dir.display()), width, 6);
        s += &self.next_steps(files, out_dir, width);
        s
    }

    /// `next:` lines: the report to open and, per UAV, the files to fly with their programs.
    fn next_steps(&self, files: &[Artefact], out_dir: &Path, width: Option<usize>) -> String {
        let has = |p: &Path| files.iter().any(|f| f.path == p);
        let mut s = String::new();
        if has(Path::new("report.html")) {
            s += &wrap(
                &format!("open {}", out_dir.join("report.html").display()),
                width,
                5,
            );
        }
        for u in &self.uavs {
            let items: Vec<String> = [
                ("plan", "QGroundControl"),
                ("waypoints", "Mission Planner"),
                ("kmz", "DJI Pilot 2"),
            ]
            .iter()
            .filter_map(|(ext, program)| {
                let p = Path::new(&u.id).join(format!("{}.{ext}", u.id));
                has(&p).then(|| format!("{} ({program})", p.display()))
            })
            .collect();
            if items.is_empty() {
                continue;
            }
            // Items never split: each wrapped line starts with "· ".
            let mut line = String::from("fly:");
            for (k, item) in items.iter().enumerate() {
                let sep = if k == 0 { " " } else { " · " };
                let room = width.unwrap_or(usize::MAX);
                if k > 0 && line.chars().count() + sep.len() + item.chars().count() > room {
                    let _ = writeln!(s, "{line}");
                    line = format!("     · {item}");
                } else {
                    line += sep;
                    line += item;
                }
            }
            let _ = writeln!(s, "{line}");
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_split_into_groups_that_fit() {
        let header: Vec<String> = [
            "UAV",
            "alpha long name",
            "beta long name",
            "gamma long name",
        ]
        .map(String::from)
        .to_vec();
        let rows = vec![vec![
            "uav1".into(),
            "1.0".into(),
            "22.0".into(),
            "333.0".into(),
        ]];
        let t = fit_table(&header, &rows, 40);
        assert!(t.lines().all(|l| l.chars().count() <= 40), "{t}");
        assert_eq!(t.lines().count(), 4, "two groups of header + row: {t}");
        assert!(t.lines().filter(|l| l.starts_with("uav1")).count() == 2);
        let one = fit_table(&header, &rows, 200);
        assert_eq!(one.lines().count(), 2);
    }

    #[test]
    fn prose_wraps_with_a_hanging_indent_and_keeps_long_words() {
        let text = "note: uav1: no feasible path in the Pareto set; the least-violating one is \
                    reported (violation 3.5)";
        let w = wrap(text, Some(40), 6);
        assert!(w.lines().all(|l| l.chars().count() <= 40), "{w}");
        assert!(w.lines().skip(1).all(|l| l.starts_with("      ")), "{w}");
        let joined: Vec<&str> = w.split_whitespace().collect();
        assert_eq!(joined, text.split_whitespace().collect::<Vec<_>>());
        assert_eq!(wrap(text, None, 6), format!("{text}\n"));
        let long = wrap(
            "open /a/very/long/path/that/cannot/be/split/report.html",
            Some(20),
            5,
        );
        // "open" and the path stay together (a path is pasted whole).
        assert_eq!(long.lines().count(), 1, "{long}");
        assert!(long.contains("/a/very/long/path/that/cannot/be/split/report.html"));
    }

    #[test]
    fn commands_break_with_shell_continuations() {
        let cmd = "firepath plan christmas-island --dem ChrismasTerrain.tif --algorithm \
                   pvde-mojs --seed 1 --population 100 --iterations 200 --select weighted";
        let w = wrap_command(cmd, Some(60), 4);
        assert!(w.lines().all(|l| l.chars().count() <= 60), "{w}");
        let n = w.lines().count();
        assert!(n >= 2, "{w}");
        assert!(w.lines().take(n - 1).all(|l| l.ends_with(" \\")), "{w}");
        let rejoined = w.replace(" \\\n", " ");
        assert_eq!(
            rejoined.split_whitespace().collect::<Vec<_>>(),
            cmd.split_whitespace().collect::<Vec<_>>()
        );
    }
}
