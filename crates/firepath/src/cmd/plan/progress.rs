//! The progress display of `firepath plan` (issue #7; `architecture.md` "observers"): a
//! [`planner::PlanObserver`] that draws an `indicatif` bar per UAV (iterations, evaluations,
//! archive size, ETA) when stderr is a terminal; otherwise plain log lines at the start, every
//! tenth of the budget and the end, so a log file stays short. A bar fits the terminal's
//! width (`wide_bar` takes what the text leaves, issue #17) and names the UAVs still waiting
//! for their turn (the fleet is planned in priority order).

use std::io::IsTerminal as _;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use moo::observer::Progress;
use moo::RunResult;
use planner::PlanObserver;

/// Progress display for a fleet run: one bar (or log lines) per UAV, in priority order.
#[derive(Debug)]
pub struct FleetProgress {
    bar: Option<ProgressBar>,
    terminal: bool,
    /// Last tenth of the budget logged (plain mode).
    logged_tenth: usize,
    /// The fleet's ids in priority order.
    ids: Vec<String>,
    /// Index of the UAV being planned.
    current: usize,
}

impl FleetProgress {
    /// A display for the fleet `ids` (priority order) with bars when stderr is a terminal.
    pub fn new(ids: Vec<String>) -> Self {
        Self {
            bar: None,
            terminal: std::io::stderr().is_terminal(),
            logged_tenth: 0,
            ids,
            current: 0,
        }
    }

    /// The bar's message: the archive size and who waits (`uav2 waits`, `2 UAVs wait`).
    fn short_status(&self, p: &Progress<'_>) -> String {
        let waiting = self.ids.len().saturating_sub(self.current + 1);
        let waits = match waiting {
            0 => String::new(),
            1 => format!(", {} waits", self.ids[self.current + 1]),
            n => format!(", {n} UAVs wait"),
        };
        format!("archive {}{waits}", p.pareto_set.len())
    }
}

fn status(p: &Progress<'_>) -> String {
    format!(
        "{} evaluations, archive {}",
        p.evaluations,
        p.pareto_set.len()
    )
}

impl PlanObserver for FleetProgress {
    fn on_uav_start(&mut self, index: usize, uav: &str, p: &Progress<'_>) {
        self.logged_tenth = 0;
        self.current = index;
        if self.terminal {
            // A fixed template: it cannot fail to parse, and the default style is a fine fallback.
            let style = ProgressStyle::with_template(
                "{prefix} [{wide_bar}] {pos}/{len} it, {msg}, ETA {eta}",
            )
            .map(|s| s.progress_chars("=> "))
            .unwrap_or_else(|_| ProgressStyle::default_bar());
            let of = self.ids.len().max(index + 1);
            // Styled while hidden, then shown: the first frame already has the template (a
            // default-styled frame would be drawn full width after the cursor).
            let bar = ProgressBar::hidden()
                .with_style(style)
                .with_prefix(format!("{uav} ({}/{of})", index + 1))
                .with_message(self.short_status(p));
            bar.set_length(p.max_iterations as u64);
            bar.set_draw_target(ProgressDrawTarget::stderr());
            self.bar = Some(bar);
        } else {
            eprintln!(
                "{uav}: {} on {}, {} iterations planned, {}",
                p.algorithm,
                p.problem,
                p.max_iterations,
                status(p)
            );
        }
    }

    fn on_uav_iteration(&mut self, _index: usize, uav: &str, p: &Progress<'_>) {
        if let Some(bar) = &self.bar {
            bar.set_position(p.iteration as u64);
            bar.set_message(self.short_status(p));
        } else if !self.terminal {
            let tenth = (p.fraction * 10.0).floor() as usize;
            if tenth > self.logged_tenth && tenth < 10 {
                self.logged_tenth = tenth;
                eprintln!(
                    "{uav}: iteration {}/{}, {}, {:.2} s",
                    p.iteration,
                    p.max_iterations,
                    status(p),
                    p.elapsed.as_secs_f64()
                );
            }
        }
    }

    fn on_uav_finish(&mut self, _index: usize, uav: &str, r: &RunResult) {
        let msg = format!(
            "{} evaluations, Pareto set {}, {:.3} s",
            r.evaluations,
            r.pareto_set.len(),
            r.elapsed.as_secs_f64()
        );
        match self.bar.take() {
            Some(bar) => {
                bar.set_position(r.iterations as u64);
                // A finished bar keeps the short form: it must still fit the terminal.
                bar.set_style(
                    ProgressStyle::with_template("{prefix} [{wide_bar}] {pos}/{len} it, {msg}")
                        .map(|s| s.progress_chars("=> "))
                        .unwrap_or_else(|_| ProgressStyle::default_bar()),
                );
                bar.finish_with_message(format!(
                    "Pareto set {}, {:.2} s",
                    r.pareto_set.len(),
                    r.elapsed.as_secs_f64()
                ));
                // indicatif leaves the cursor on the finished bar: end its line so the next
                // UAV's bar (or the summary) starts below it instead of overwriting it.
                eprintln!();
            }
            None => eprintln!("{uav}: done, {} iterations, {msg}", r.iterations),
        }
    }
}
