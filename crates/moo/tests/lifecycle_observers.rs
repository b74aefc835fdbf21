//! The executor owns the lifecycle (issue 12 item 4): `tell` reports a [`Step`], the
//! [`Context`] counts; `pareto_set` borrows an archive; observers run as their
//! [`ObserverMode`] says and can stop a run ([`StopReason::Observer`]).

use std::borrow::Cow;

use moo::algorithms::moead::{Moead, MoeadParams};
use moo::algorithms::pvde_mojs::{PvdeMojs, PvdeMojsParams};
use moo::algorithms::random_search::RandomSearch;
use moo::algorithms::registry::{by_name, AlgorithmOptions};
use moo::executor::evaluate_batch;
use moo::observer::Progress;
use moo::rng::RngStreams;
use moo::testing::{BinhKorn, Schaffer2};
use moo::{
    Algorithm, Context, Executor, MooError, Observer, ObserverMode, Step, StopReason, Termination,
};

/// Records the iteration of every `on_iteration` call and the ideal point it was shown.
#[derive(Default)]
struct Calls {
    starts: usize,
    iterations: Vec<usize>,
    ideals: Vec<Vec<f64>>,
    finishes: usize,
}

fn ideal(p: &Progress<'_>) -> Vec<f64> {
    moo::executor::ideal_point(p.pareto_set, p.pareto_set[0].objectives.len())
}

impl Observer for Calls {
    fn on_start(&mut self, _p: &Progress<'_>) {
        self.starts += 1;
    }
    fn on_iteration(&mut self, p: &Progress<'_>) {
        self.iterations.push(p.iteration);
        self.ideals.push(ideal(p));
    }
    fn on_finish(&mut self, _r: &moo::RunResult) {
        self.finishes += 1;
    }
}

fn run_with(mode: ObserverMode, iterations: usize) -> (Calls, moo::RunResult) {
    let problem = Schaffer2::new(2);
    let mut calls = Calls::default();
    let r = Executor::new(&problem, RandomSearch::new(10))
        .seed(5)
        .termination(Termination::MaxIterations(iterations))
        .observe_with(&mut calls, mode)
        .run()
        .unwrap();
    (calls, r)
}

#[test]
fn observer_modes_choose_the_iterations_an_observer_sees() {
    let (always, r) = run_with(ObserverMode::Always, 10);
    assert_eq!(always.iterations, (1..=10).collect::<Vec<_>>());
    assert_eq!((always.starts, always.finishes), (1, 1));
    let (every, _) = run_with(ObserverMode::Every(3), 10);
    assert_eq!(every.iterations, vec![3, 6, 9]);
    assert_eq!((every.starts, every.finishes), (1, 1));
    let (never, _) = run_with(ObserverMode::Never, 10);
    assert!(never.iterations.is_empty());
    assert_eq!((never.starts, never.finishes), (1, 1));
    // NewBest: exactly the iterations whose ideal point beats the last one shown (the start's
    // first), read off the history the executor records anyway
    let (best, _) = run_with(ObserverMode::NewBest, 30);
    let (_, long) = run_with(ObserverMode::Always, 30);
    let mut shown = long.history[0].ideal_point.clone();
    let mut expected = Vec::new();
    for row in &long.history[1..] {
        if row.ideal_point.iter().zip(&shown).any(|(a, b)| a < b) {
            expected.push(row.iteration);
            shown = row.ideal_point.clone();
        }
    }
    assert!(!expected.is_empty() && expected.len() < 30, "{expected:?}");
    assert_eq!(best.iterations, expected);
    // the mode changes who is called, never the run
    assert_eq!(r.pareto_set, run_with(ObserverMode::Never, 10).1.pareto_set);
}

#[test]
fn every_zero_is_refused_with_a_message() {
    let problem = Schaffer2::new(2);
    let mut calls = Calls::default();
    let e = Executor::new(&problem, RandomSearch::new(10))
        .observe_with(&mut calls, ObserverMode::Every(0))
        .run()
        .unwrap_err();
    assert!(matches!(e, MooError::InvalidParameter { .. }));
    assert!(e.to_string().contains("Every(0)"), "{e}");
}

/// Stops once the Pareto set holds `size` members, or at iteration `at`.
struct StopWhen {
    size: usize,
    at: usize,
    stop: bool,
}

impl Observer for StopWhen {
    fn on_start(&mut self, p: &Progress<'_>) {
        self.stop = p.pareto_set.len() >= self.size;
    }
    fn on_iteration(&mut self, p: &Progress<'_>) {
        self.stop = p.pareto_set.len() >= self.size || p.iteration >= self.at;
    }
    fn should_stop(&self) -> bool {
        self.stop
    }
}

#[test]
fn an_observer_stops_a_run_reproducibly_at_an_iteration_boundary() {
    let problem = BinhKorn::new();
    for name in ["nsga2", "pvde-mojs", "moead-dra", "js-moead"] {
        let options = AlgorithmOptions {
            population: 20,
            ..AlgorithmOptions::default()
        };
        let mut stop = StopWhen {
            size: usize::MAX,
            at: 4,
            stop: false,
        };
        let stopped = Executor::new(&problem, by_name(name, &options).unwrap())
            .seed(9)
            .termination(Termination::MaxIterations(50))
            .observe(&mut stop)
            .run()
            .unwrap();
        assert_eq!(stopped.stopped_by, StopReason::Observer, "{name}");
        assert_eq!(stopped.iterations, 4, "{name}");
        assert!(stopped.reproducible, "{name}");
        assert_eq!(stopped.history.last().unwrap().iteration, 4, "{name}");
        // deterministic: a second run stops at the same place with the same bits
        let again = Executor::new(&problem, by_name(name, &options).unwrap())
            .seed(9)
            .termination(Termination::MaxIterations(50))
            .observe(&mut StopWhen {
                size: usize::MAX,
                at: 4,
                stop: false,
            })
            .run()
            .unwrap();
        assert_eq!(stopped.pareto_set, again.pareto_set, "{name}");
        assert_eq!(stopped.evaluations, again.evaluations, "{name}");
    }
    // a stop asked at the start ends the run before the first iteration
    let mut at_once = StopWhen {
        size: 0,
        at: 0,
        stop: false,
    };
    let r = Executor::new(&problem, RandomSearch::new(10))
        .observe(&mut at_once)
        .run()
        .unwrap();
    assert_eq!(
        (r.stopped_by, r.iterations, r.evaluations),
        (StopReason::Observer, 0, 10)
    );
    // an observer in Every(5) mode is only asked after the iterations it sees
    let mut late = StopWhen {
        size: usize::MAX,
        at: 2,
        stop: false,
    };
    let r = Executor::new(&problem, RandomSearch::new(10))
        .termination(Termination::MaxIterations(50))
        .observe_with(&mut late, ObserverMode::Every(5))
        .run()
        .unwrap();
    assert_eq!((r.stopped_by, r.iterations), (StopReason::Observer, 5));
}

#[test]
fn moead_tells_partial_steps_until_its_generation_completes() {
    let problem = Schaffer2::new(3);
    let n = 12;
    let mut alg = Moead::new(MoeadParams {
        population_size: n,
        ..MoeadParams::plain()
    })
    .unwrap();
    alg.validate(&problem).unwrap();
    let mut ctx = Context::new(&problem, RngStreams::new(3), 10);
    let evaluated = evaluate_batch(&problem, alg.ask(&ctx)).unwrap();
    assert_eq!(alg.tell(&ctx, evaluated), Step::Complete);
    assert!(ctx.advance(Step::Complete) && ctx.initialized && ctx.iteration == 0);
    // plain MOEA/D's generation visits every subproblem once: N one-child batches
    let mut steps = Vec::new();
    while ctx.iteration == 0 {
        let batch = alg.ask(&ctx);
        assert_eq!(batch.len(), 1);
        let step = alg.tell(&ctx, evaluate_batch(&problem, batch).unwrap());
        steps.push(step);
        ctx.advance(step);
    }
    assert_eq!(steps.len(), n);
    assert!(steps[..n - 1].iter().all(|s| *s == Step::Partial));
    assert_eq!(steps[n - 1], Step::Complete);
}

#[test]
fn archive_algorithms_lend_their_pareto_set() {
    let problem = BinhKorn::new();
    let mut alg = PvdeMojs::new(PvdeMojsParams {
        population_size: 10,
        archive_size: 10,
        ..Default::default()
    })
    .unwrap();
    let mut ctx = Context::new(&problem, RngStreams::new(1), 3);
    while !ctx.initialized || ctx.iteration < 3 {
        let batch = alg.ask(&ctx);
        let step = alg.tell(&ctx, evaluate_batch(&problem, batch).unwrap());
        ctx.advance(step);
    }
    let set = alg.pareto_set();
    assert!(matches!(set, Cow::Borrowed(_)));
    assert_eq!(&*set, alg.archive().members());
    assert!(!set.is_empty());
}
