//! Executor behaviour: budgets, observers, errors and bit-identical results
//! across thread counts.

use moo::algorithms::random_search::RandomSearch;
use moo::observer::{Observer, Progress};
use moo::testing::{BinhKorn, Schaffer2};
use moo::{Bounds, Evaluation, Executor, MooError, Problem, RunResult, StopReason, Termination};

fn bits(result: &RunResult) -> Vec<u64> {
    result
        .pareto_set
        .iter()
        .flat_map(|s| s.x.iter().chain(&s.objectives).chain([&s.violation]))
        .map(|v| v.to_bits())
        .collect()
}

#[test]
fn one_and_four_threads_give_identical_bits() {
    let problem = BinhKorn::new();
    let run = |threads| {
        Executor::new(&problem, RandomSearch::new(64))
            .seed(99)
            .threads(Some(threads))
            .termination(Termination::MaxIterations(15))
            .run()
            .unwrap()
    };
    let a = run(1);
    let b = run(4);
    assert_eq!(a.threads, 1);
    assert_eq!(b.threads, 4);
    assert!(a.pareto_set.len() > 5);
    assert_eq!(bits(&a), bits(&b));
    // a different seed gives a different set
    let c = Executor::new(&problem, RandomSearch::new(64))
        .seed(100)
        .termination(Termination::MaxIterations(15))
        .run()
        .unwrap();
    assert_ne!(bits(&a), bits(&c));
}

#[test]
fn evaluation_budget_fixes_iterations() {
    let problem = Schaffer2::new(3);
    let r = Executor::new(&problem, RandomSearch::new(100))
        .termination(Termination::MaxEvaluations(5100))
        .run()
        .unwrap();
    assert_eq!(r.max_iterations, 50);
    assert_eq!(r.iterations, 50);
    assert_eq!(r.evaluations, 5100);
    assert_eq!(r.stopped_by, StopReason::MaxEvaluations);
    assert!(r.reproducible);
    assert_eq!(r.history.len(), 51);
    assert_eq!(r.history[0].evaluations, 100);
    assert_eq!(r.history[50].iteration, 50);
    // the ideal point can only improve
    for w in r.history.windows(2) {
        for (a, b) in w[0].ideal_point.iter().zip(&w[1].ideal_point) {
            assert!(b <= a);
        }
    }
    // a budget that is not N + k·N is spent exactly: T = ⌈950/100⌉ = 10,
    // the last iteration evaluates the 50 points left
    let r = Executor::new(&problem, RandomSearch::new(100))
        .termination(Termination::MaxEvaluations(1050))
        .run()
        .unwrap();
    assert_eq!(r.evaluations, 1050);
    assert_eq!(r.max_iterations, 10);
    assert_eq!(r.iterations, 10);
    assert_eq!(r.history[9].evaluations, 1000);
    assert_eq!(r.history[10].evaluations, 1050);
    // a budget smaller than N evaluates only what it allows
    let r = Executor::new(&problem, RandomSearch::new(100))
        .termination(Termination::MaxEvaluations(60))
        .run()
        .unwrap();
    assert_eq!((r.evaluations, r.iterations), (60, 0));
}

#[derive(Default)]
struct Recorder {
    starts: usize,
    fractions: Vec<f64>,
    finished: usize,
}

impl Observer for Recorder {
    fn on_start(&mut self, p: &Progress<'_>) {
        self.starts += 1;
        assert_eq!(p.iteration, 0);
    }
    fn on_iteration(&mut self, p: &Progress<'_>) {
        assert!(!p.pareto_set.is_empty());
        self.fractions.push(p.fraction);
    }
    fn on_finish(&mut self, r: &RunResult) {
        self.finished += 1;
        assert_eq!(r.iterations, 4);
    }
}

#[test]
fn observers_see_every_iteration_and_progress_reaches_one() {
    let problem = Schaffer2::new(2);
    let mut rec = Recorder::default();
    Executor::new(&problem, RandomSearch::new(10))
        .termination(Termination::MaxIterations(4))
        .observe(&mut rec)
        .run()
        .unwrap();
    assert_eq!(rec.starts, 1);
    assert_eq!(rec.finished, 1);
    assert_eq!(rec.fractions, vec![0.25, 0.5, 0.75, 1.0]);
}

#[test]
fn wall_time_stop_is_marked_non_reproducible() {
    let problem = Schaffer2::new(2);
    let r = Executor::new(&problem, RandomSearch::new(10))
        .termination(Termination::Any(vec![
            Termination::MaxIterations(1_000_000_000),
            Termination::WallTime(std::time::Duration::from_millis(30)),
        ]))
        .run()
        .unwrap();
    assert_eq!(r.stopped_by, StopReason::WallTime);
    assert!(!r.reproducible);
    assert_eq!(r.max_iterations, 1_000_000_000);
}

struct Nan {
    bounds: Bounds,
}
impl Problem for Nan {
    fn name(&self) -> &str {
        "nan"
    }
    fn n_obj(&self) -> usize {
        2
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
        out.objectives[0] = x[0];
        out.objectives[1] = if x[0] > 0.9 { f64::NAN } else { 1.0 - x[0] };
    }
}

#[test]
fn bad_configurations_are_typed_errors() {
    let problem = Schaffer2::new(2);
    let err = Executor::new(&problem, RandomSearch::new(10))
        .threads(Some(0))
        .run()
        .unwrap_err();
    assert!(err.to_string().contains("threads"));
    let err = Executor::new(&problem, RandomSearch::new(0))
        .run()
        .unwrap_err();
    assert!(matches!(err, MooError::PopulationTooSmall { .. }));
    let err = Executor::new(&problem, RandomSearch::new(5))
        .termination(Termination::WallTime(std::time::Duration::from_secs(1)))
        .run()
        .unwrap_err();
    assert!(matches!(err, MooError::InvalidTermination(_)));
    let nan = Nan {
        bounds: Bounds::uniform(1, 0.0, 1.0).unwrap(),
    };
    let err = Executor::new(&nan, RandomSearch::new(50))
        .termination(Termination::MaxIterations(20))
        .run()
        .unwrap_err();
    assert!(
        matches!(err, MooError::NonFiniteObjective { index: 1, .. }),
        "{err}"
    );
}

#[test]
fn boxed_algorithms_run_like_concrete_ones() {
    let problem = Schaffer2::new(2);
    let boxed: Box<dyn moo::Algorithm> = Box::new(RandomSearch::new(16));
    let a = Executor::new(&problem, boxed)
        .seed(3)
        .termination(Termination::MaxIterations(5))
        .run()
        .unwrap();
    let b = Executor::new(&problem, RandomSearch::new(16))
        .seed(3)
        .termination(Termination::MaxIterations(5))
        .run()
        .unwrap();
    assert_eq!(a.algorithm, "random-search");
    assert_eq!(bits(&a), bits(&b));
}

/// Cancels its token after `at` iterations.
struct CancelAfter {
    at: usize,
    token: moo::CancelToken,
}

impl Observer for CancelAfter {
    fn on_iteration(&mut self, p: &Progress<'_>) {
        if p.iteration == self.at {
            self.token.cancel();
        }
    }
}

/// A cancelled token stops the run at the next safe point (before the next batch): the
/// iterations done so far are kept, the reason is `Cancelled`, the result not reproducible.
#[test]
fn a_cancelled_token_stops_the_run_between_iterations() {
    let problem = Schaffer2::new(2);
    for at in [1, 3, 7] {
        let token = moo::CancelToken::new();
        let mut obs = CancelAfter {
            at,
            token: token.clone(),
        };
        let r = Executor::new(&problem, RandomSearch::new(10))
            .termination(Termination::MaxIterations(50))
            .cancel_on(token)
            .observe(&mut obs)
            .run()
            .unwrap();
        assert_eq!(r.stopped_by, StopReason::Cancelled);
        assert_eq!(r.iterations, at);
        assert_eq!(r.evaluations, 10 * (at + 1));
        assert!(!r.reproducible);
        assert!(!r.pareto_set.is_empty());
    }
    // Cancelled before it starts: nothing is evaluated.
    let token = moo::CancelToken::new();
    token.cancel();
    let r = Executor::new(&problem, RandomSearch::new(10))
        .cancel_on(token)
        .run()
        .unwrap();
    assert_eq!((r.stopped_by, r.evaluations), (StopReason::Cancelled, 0));
    // An uncancelled token changes nothing.
    let plain = Executor::new(&problem, RandomSearch::new(10))
        .seed(3)
        .run()
        .unwrap();
    let with = Executor::new(&problem, RandomSearch::new(10))
        .seed(3)
        .cancel_on(moo::CancelToken::new())
        .run()
        .unwrap();
    assert_eq!(plain.stopped_by, with.stopped_by);
    assert_eq!(plain.pareto_set, with.pareto_set);
}

/// Cancelled from another thread at seeded random moments: every run ends, with `Cancelled`
/// or its budget, and never with a partial iteration.
#[test]
fn cancelling_from_another_thread_at_random_moments_always_ends_cleanly() {
    let problem = Schaffer2::new(2);
    let mut state = 15u64;
    for _ in 0..20 {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let delay = std::time::Duration::from_micros((state >> 33) % 3000);
        let token = moo::CancelToken::new();
        let remote = token.clone();
        let canceller = std::thread::spawn(move || {
            std::thread::sleep(delay);
            remote.cancel();
        });
        let r = Executor::new(&problem, RandomSearch::new(20))
            .termination(Termination::MaxIterations(2000))
            .cancel_on(token)
            .run()
            .unwrap();
        canceller.join().unwrap();
        assert!(matches!(
            r.stopped_by,
            StopReason::Cancelled | StopReason::MaxIterations
        ));
        // Whole batches only: the initial population plus one batch per finished iteration
        // (or nothing, when cancelled before the first batch).
        if r.evaluations > 0 {
            assert_eq!(r.evaluations, 20 * (r.iterations + 1));
        }
    }
}
