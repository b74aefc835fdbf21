//! Watching a plan (`architecture.md` "observers"): a [`PlanObserver`] sees every UAV's run in
//! priority order — its start, every iteration and its end — with the UAV's index and id, so a
//! front end can draw one progress bar per UAV (the CLI does) or stream progress (a server).

use moo::observer::{Observer, Progress};
use moo::RunResult;

/// Receives the progress of each UAV's run in priority order. Every method has an empty
/// default.
pub trait PlanObserver {
    /// UAV `index` (priority order) with id `uav` starts (after its initial population).
    fn on_uav_start(&mut self, _index: usize, _uav: &str, _progress: &Progress<'_>) {}
    /// UAV `index` finished an iteration.
    fn on_uav_iteration(&mut self, _index: usize, _uav: &str, _progress: &Progress<'_>) {}
    /// UAV `index`'s run ended.
    fn on_uav_finish(&mut self, _index: usize, _uav: &str, _run: &RunResult) {}
}

/// An observer that ignores everything.
#[derive(Debug, Default, Clone, Copy)]
pub struct NoObserver;

impl PlanObserver for NoObserver {}

/// Adapts a [`PlanObserver`] to the engine's per-run [`Observer`], counting the runs.
pub(crate) struct PerUav<'a> {
    pub(crate) inner: &'a mut dyn PlanObserver,
    pub(crate) ids: Vec<String>,
    pub(crate) current: usize,
}

impl PerUav<'_> {
    fn id(&self) -> &str {
        self.ids.get(self.current).map_or("?", String::as_str)
    }
}

impl Observer for PerUav<'_> {
    fn on_start(&mut self, p: &Progress<'_>) {
        let id = self.id().to_string();
        self.inner.on_uav_start(self.current, &id, p);
    }
    fn on_iteration(&mut self, p: &Progress<'_>) {
        let id = self.id().to_string();
        self.inner.on_uav_iteration(self.current, &id, p);
    }
    fn on_finish(&mut self, r: &RunResult) {
        let id = self.id().to_string();
        self.inner.on_uav_finish(self.current, &id, r);
        self.current += 1;
    }
}
