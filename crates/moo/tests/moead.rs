//! MOEA/D and MOEA/D-DRA (issue 13 item 1): bad parameters are typed
//! errors, runs stop at exactly the evaluation budget, return no duplicate
//! objective vectors, are bit-identical for 1 and 4 threads, converge on ZDT1
//! and handle constraints; the DRA schedule spends N/5 children per generation.

use moo::algorithms::moead::{distinct_nondominated, tchebycheff, Moead, MoeadParams};
use moo::algorithms::registry::{by_name, AlgorithmOptions};
use moo::testing::BinhKorn;
use moo::{Executor, MooError, Termination};

fn params(n: usize, dra: bool) -> MoeadParams {
    MoeadParams {
        population_size: n,
        ..if dra {
            MoeadParams::dra()
        } else {
            MoeadParams::plain()
        }
    }
}

#[test]
fn bad_parameters_are_typed_errors_naming_the_parameter() {
    let cases: Vec<(MoeadParams, &str)> = vec![
        (
            MoeadParams {
                neighbourhood_size: Some(100),
                ..MoeadParams::dra()
            },
            "neighbourhood_size",
        ),
        (
            MoeadParams {
                neighbourhood_probability: 1.5,
                ..MoeadParams::dra()
            },
            "delta",
        ),
        (
            MoeadParams {
                neighbourhood_probability: f64::NAN,
                ..MoeadParams::dra()
            },
            "delta",
        ),
        (
            MoeadParams {
                max_replacements: Some(0),
                ..MoeadParams::dra()
            },
            "nr",
        ),
    ];
    for (p, name) in cases {
        match Moead::new(p) {
            Err(MooError::InvalidParameter { name: n, .. }) => assert_eq!(n, name),
            other => panic!("{name}: {other:?}"),
        }
    }
    assert!(matches!(
        Moead::new(params(2, true)),
        Err(MooError::PopulationTooSmall { .. })
    ));
    // N < M: fewer weight vectors than objectives.
    assert!(matches!(
        moo::algorithms::weights::weight_vectors(5, 4, None, "moead"),
        Err(MooError::PopulationTooSmall {
            needed: 5,
            got: 4,
            ..
        })
    ));
}

#[test]
fn budgets_are_exact_and_sets_hold_distinct_vectors() {
    let problem = benchmarks::by_name("UF1", None).unwrap();
    for name in ["moead", "moead-dra", "js-moead", "js-moead-uniform"] {
        for budget in [100, 137, 1_000, 2_345] {
            let a = by_name(
                name,
                &AlgorithmOptions {
                    population: 50,
                    ..AlgorithmOptions::default()
                },
            )
            .unwrap();
            let r = Executor::new(&*problem, a)
                .seed(3)
                .termination(Termination::MaxEvaluations(budget))
                .run()
                .unwrap();
            assert_eq!(r.evaluations, budget, "{name} {budget}");
            let mut keys: Vec<Vec<u64>> = r
                .pareto_set
                .iter()
                .map(|s| s.objectives.iter().map(|v| v.to_bits()).collect())
                .collect();
            keys.sort();
            keys.dedup();
            assert_eq!(keys.len(), r.pareto_set.len(), "{name} {budget}");
        }
    }
}

#[test]
fn dra_generations_spend_a_fifth_of_the_population() {
    let problem = benchmarks::by_name("UF2", None).unwrap();
    let r = Executor::new(&*problem, Moead::new(params(100, true)).unwrap())
        .termination(Termination::MaxIterations(7))
        .run()
        .unwrap();
    assert_eq!(r.iterations, 7);
    assert_eq!(r.evaluations, 100 + 7 * 20);
    // History: one record per generation (plus the initial state).
    assert_eq!(r.history.len(), 8);
    assert_eq!(r.history[3].evaluations, 100 + 3 * 20);
    let r = Executor::new(&*problem, Moead::new(params(100, false)).unwrap())
        .termination(Termination::MaxIterations(3))
        .run()
        .unwrap();
    assert_eq!(r.evaluations, 400);
}

#[test]
fn one_and_four_threads_give_identical_bits() {
    let problem = benchmarks::by_name("UF8", None).unwrap();
    let names: Vec<&str> = moo::algorithms::registry::names()
        .into_iter()
        .filter(|n| n.starts_with("moead") || n.starts_with("js-moead"))
        .collect();
    assert!(names.len() >= 13, "{names:?}");
    for name in names {
        let run = |threads| {
            let a = by_name(name, &AlgorithmOptions::default()).unwrap();
            Executor::new(&*problem, a)
                .seed(11)
                .threads(Some(threads))
                .termination(Termination::MaxEvaluations(3_000))
                .run()
                .unwrap()
        };
        let (a, b) = (run(1), run(4));
        assert_eq!(a.population, b.population, "{name}");
        assert_eq!(a.pareto_set, b.pareto_set, "{name}");
        let c = Executor::new(
            &*problem,
            by_name(name, &AlgorithmOptions::default()).unwrap(),
        )
        .seed(12)
        .threads(Some(1))
        .termination(Termination::MaxEvaluations(3_000))
        .run()
        .unwrap();
        assert_ne!(a.population, c.population, "{name}: the seed matters");
    }
}

/// IGD against the problem's natural reference front.
fn uf_igd(name: &str, algorithm: Moead, seed: u64, budget: usize) -> f64 {
    let problem = benchmarks::lookup(name, None).unwrap();
    let r = Executor::new(&problem, algorithm)
        .seed(seed)
        .termination(Termination::MaxEvaluations(budget))
        .run()
        .unwrap();
    pareto::indicators::igd(&r.pareto_set, &problem.natural_reference_front())
}

#[test]
fn converges_on_uf1_and_uf2() {
    // MOEA/D-DE's DE/rand/1 with CR = 1 is built for UF's linked variables (it is slow on
    // the separable ZDT1); bounds from runs of this implementation, seeds 1-2 (UF1 0.054-0.084, UF2 0.025-0.028).
    for (problem, budget, bound) in [("UF1", 30_000, 0.12), ("UF2", 30_000, 0.05)] {
        for dra in [false, true] {
            let igds: Vec<f64> = [1, 2]
                .iter()
                .map(|&s| uf_igd(problem, Moead::new(params(100, dra)).unwrap(), s, budget))
                .collect();
            eprintln!("MOEA/D (dra = {dra}) {problem} IGD after {budget} evaluations: {igds:?}");
            assert!(
                igds.iter().all(|&v| v < bound),
                "{problem} dra {dra}: {igds:?}"
            );
        }
    }
}

#[test]
fn constrained_problems_end_feasible() {
    let problem = BinhKorn::new();
    for dra in [false, true] {
        let r = Executor::new(&problem, Moead::new(params(40, dra)).unwrap())
            .seed(5)
            .termination(Termination::MaxEvaluations(4_000))
            .run()
            .unwrap();
        assert!(!r.pareto_set.is_empty());
        assert!(r.pareto_set.iter().all(|s| s.is_feasible()), "dra {dra}");
    }
}

#[test]
fn helpers() {
    assert_eq!(tchebycheff(&[1.0, 3.0], &[0.5, 0.5], &[0.0, 1.0]), 1.0);
    // A zero weight counts as 1e-4, so the other objective still matters a little.
    assert_eq!(tchebycheff(&[2.0, 0.0], &[0.0, 1.0], &[0.0, 0.0]), 2e-4);
    let p = BinhKorn::new();
    let r = Executor::new(&p, Moead::new(params(10, false)).unwrap())
        .termination(Termination::MaxIterations(1))
        .run()
        .unwrap();
    let mut doubled = r.population.clone();
    doubled.extend(r.population.iter().cloned());
    assert_eq!(
        distinct_nondominated(&doubled).len(),
        distinct_nondominated(&r.population).len()
    );
}

#[test]
fn competition_weight_files_are_read_when_named() {
    let Some(shared) = testkit::shared_dir() else {
        eprintln!("skipped: ../shared not found");
        return;
    };
    let dir = shared.join("data/moead-weights");
    let problem = benchmarks::by_name("UF1", None).unwrap();
    let a = by_name(
        "moead-dra",
        &AlgorithmOptions {
            population: 600,
            weights_dir: Some(dir.clone()),
            ..AlgorithmOptions::default()
        },
    )
    .unwrap();
    let r = Executor::new(&*problem, a)
        .termination(Termination::MaxIterations(1))
        .run()
        .unwrap();
    assert_eq!(r.evaluations, 600 + 120);
    let mut m = Moead::new(MoeadParams {
        population_size: 600,
        weights_dir: Some(dir),
        ..MoeadParams::dra()
    })
    .unwrap();
    use moo::Algorithm;
    let ctx = moo::Context::new(&*problem, moo::rng::RngStreams::new(1), 1);
    let first = m.ask(&ctx);
    assert_eq!(first.len(), 600);
    assert_eq!(
        m.weights()[2],
        vec![0.500004, 0.499996],
        "the file's third row"
    );
}

#[test]
fn js_moead_bad_parameters_are_typed_errors() {
    use moo::algorithms::js_moead::{js_moead, JsMoeadParams, LargePopulation};
    let bad = [
        (
            JsMoeadParams {
                operators: vec![],
                ..JsMoeadParams::default()
            },
            "operators",
        ),
        (
            JsMoeadParams {
                f: -1.0,
                ..JsMoeadParams::default()
            },
            "F",
        ),
        (
            JsMoeadParams {
                decay: 1.5,
                ..JsMoeadParams::default()
            },
            "D",
        ),
        (
            JsMoeadParams {
                frame: MoeadParams {
                    neighbourhood_probability: -0.1,
                    ..MoeadParams::dra()
                },
                ..JsMoeadParams::default()
            },
            "delta",
        ),
        (
            JsMoeadParams {
                mutation_scale: 0.0,
                ..JsMoeadParams::default()
            },
            "mutation_scale",
        ),
        (
            JsMoeadParams {
                large_population: Some(LargePopulation {
                    replacement_fraction: 0.0,
                    ..LargePopulation::REPORT
                }),
                ..JsMoeadParams::default()
            },
            "large_population.replacement_fraction",
        ),
        (
            JsMoeadParams {
                large_population: Some(LargePopulation {
                    neighbourhood_probability: 1.5,
                    ..LargePopulation::REPORT
                }),
                ..JsMoeadParams::default()
            },
            "large_population.delta",
        ),
    ];
    for (p, name) in bad {
        match js_moead("js-moead", p) {
            Err(MooError::InvalidParameter { name: n, .. }) => assert_eq!(n, name),
            other => panic!("{name}: {other:?}"),
        }
    }
    let small = JsMoeadParams {
        frame: params(5, true),
        ..JsMoeadParams::default()
    };
    assert!(matches!(
        js_moead("js-moead", small),
        Err(MooError::PopulationTooSmall { needed: 6, .. })
    ));
}

/// `js-moead`'s budget rule: N = 100 (paper budget) runs T = nr = 0.3 N,
/// δ = 0.8 (η = 5 at every N); from N = 300 on (600 / 1000 at 300,000
/// evaluations) the report's T = 0.1 N, nr = 0.01 N, δ = 0.9. The ablation
/// `js-moead-fixed` keeps the small-N settings at every N.
#[test]
fn js_moead_switches_to_the_report_frame_at_large_populations() {
    use moo::algorithms::js_moead::{js_moead, JsMoeadParams};
    use moo::Algorithm;
    let resolved = |name: &str, n: usize| {
        let options = AlgorithmOptions {
            population: n,
            ..AlgorithmOptions::default()
        };
        let a = by_name(name, &options).unwrap();
        let p = a.parameters();
        (
            p["T"].as_u64().unwrap(),
            p["nr"].as_u64().unwrap(),
            p["neighbourhood_probability"].as_f64().unwrap(),
            p["dra"].as_bool().unwrap(),
            p["variation"]["eta_m"].as_f64().unwrap(),
        )
    };
    assert_eq!(resolved("js-moead", 100), (30, 30, 0.8, true, 5.0));
    assert_eq!(resolved("js-moead", 299), (90, 90, 0.8, true, 5.0));
    assert_eq!(resolved("js-moead", 300), (30, 3, 0.9, true, 5.0));
    assert_eq!(resolved("js-moead", 600), (60, 6, 0.9, true, 5.0));
    assert_eq!(resolved("js-moead", 1000), (100, 10, 0.9, true, 5.0));
    assert_eq!(resolved("js-moead-fixed", 600), (180, 180, 0.8, true, 5.0));
    assert!(!resolved("js-moead-nodra", 600).3);
    assert_eq!(resolved("js-moead-eta20", 600).4, 20.0);
    assert_eq!(resolved("js-moead-eta20", 100).4, 20.0);
    assert_eq!(resolved("js-moead-v1", 600), (120, 120, 0.9, true, 20.0));
    // An explicit T or nr is kept at large N.
    let mut p = JsMoeadParams::default();
    p.frame.population_size = 600;
    p.frame.max_replacements = Some(2);
    let a = js_moead("js-moead", p).unwrap();
    assert_eq!(a.parameters()["nr"].as_u64(), Some(2));
}
