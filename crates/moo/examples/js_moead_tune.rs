//! Design sweep for `js-moead` (issue 13; `docs/results.md`, section
//! "Decomposition"): median (and mean) IGD per UF problem for a few frame and
//! pool settings, on **tuning seeds** that differ from the campaigns' (the lab
//! derives its run seeds from base seed 1 by hashing; this sweep uses the raw
//! seeds given, 101–105 by default), with the count of problems at or below
//! issue 13's best peer median and, at the CEC budget, below the published
//! MOEA/D-DRA mean.
//!
//! ```sh
//! cargo run --release -p moo --example js_moead_tune -- paper [first_seed runs]
//! cargo run --release -p moo --example js_moead_tune -- cec ../shared/data/moead-weights [first_seed runs]
//! ```
//!
//! `paper`: N = 100, exactly 5,100 evaluations, no final cut. `cec`: 300,000
//! evaluations, N = 600 (M = 2) / 1000 (M = 3) with the competition's weights,
//! the final set cut to 100 / 150 by iterative crowding (the lab's rule).

use std::path::PathBuf;

use moo::algorithms::js_moead::{js_moead, JsMoeadParams, Selection};
use moo::crowding::{truncate_by_crowding, Truncation};
use moo::{Executor, Termination};

/// Issue 13's best peer medians at the paper budget, UF1–UF10.
const PEER_PAPER: [f64; 10] = [
    0.133, 0.083, 0.325, 0.080, 1.051, 0.601, 0.212, 0.285, 0.397, 0.765,
];
/// Issue 13's best peer medians at 300,000 evaluations.
const PEER_CEC: [f64; 10] = [
    0.0066, 0.0130, 0.0082, 0.0455, 0.271, 0.175, 0.0085, 0.100, 0.163, 0.315,
];
/// Published MOEA/D-DRA means (CEC 2009).
const DRA_MEAN: [f64; 10] = [
    0.00435, 0.00679, 0.00742, 0.0639, 0.181, 0.00587, 0.00444, 0.0584, 0.0790, 0.474,
];

/// A labelled variant: its parameters for population N.
type Variant = (&'static str, Box<dyn Fn(usize) -> JsMoeadParams>);

/// `js-moead` as registered, and its previous design (`js-moead-v1`:
/// T = nr = 0.2·N, δ = 0.9, η = 20, C = 5 at every N).
fn variants() -> Vec<Variant> {
    vec![
        ("js-moead", Box::new(|_n| JsMoeadParams::default())),
        ("js-moead-v1", Box::new(|_n| JsMoeadParams::v1())),
    ]
}

/// Variants from `TUNE_SPECS`: `label:key=value,…;…`, each `js-moead`'s
/// small-population settings at every N (no large-population switch) with
/// these keys changed: t (T/N), nr (nr/N), dra (0/1), eta, f, gamma, c,
/// delta, period, pm (mutation probability × n), unif (uniform choice),
/// drop (an operator's name; repeatable).
fn spec_variants() -> Vec<Variant> {
    let Ok(specs) = std::env::var("TUNE_SPECS") else {
        return Vec::new();
    };
    specs
        .split(';')
        .filter(|s| !s.is_empty())
        .map(|spec| {
            let (label, keys) = spec.split_once(':').unwrap_or((spec, ""));
            let label: &'static str = Box::leak(label.to_string().into_boxed_str());
            let keys: Vec<(String, String)> = keys
                .split(',')
                .filter(|k| !k.is_empty())
                .map(|k| {
                    let (a, b) = k.split_once('=').expect("key=value");
                    (a.to_string(), b.to_string())
                })
                .collect();
            let v: Variant = (
                label,
                Box::new(move |_n| {
                    let mut p = JsMoeadParams {
                        large_population: None,
                        ..JsMoeadParams::default()
                    };
                    for (k, v) in &keys {
                        let x = || v.parse::<f64>().expect("number");
                        match k.as_str() {
                            "t" => p.frame.neighbourhood_fraction = x(),
                            "nr" => p.frame.replacement_fraction = x(),
                            "dra" => p.frame.dra = v == "1",
                            "eta" => p.eta_m = x(),
                            "f" => p.f = x(),
                            "gamma" => p.gamma = x(),
                            "c" => p.c = x(),
                            "delta" => p.frame.neighbourhood_probability = x(),
                            "period" => p.frame.utility_period = x() as usize,
                            "pm" => p.mutation_scale = x(),
                            "unif" => p.selection = Selection::Uniform,
                            "drop" => p.operators.retain(|o| o.name() != v),
                            _ => panic!("unknown key {k}"),
                        }
                    }
                    p
                }),
            );
            v
        })
        .collect()
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let k = v.len();
    if k % 2 == 1 {
        v[k / 2]
    } else {
        0.5 * (v[k / 2 - 1] + v[k / 2])
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let cec = args.first().map(String::as_str) == Some("cec");
    let mut rest = args.iter().skip(1);
    let weights_dir = if cec {
        Some(PathBuf::from(
            rest.next().expect("cec needs the weights folder"),
        ))
    } else {
        None
    };
    let first: u64 = rest.next().map_or(101, |s| s.parse().expect("first seed"));
    let runs: u64 = rest.next().map_or(5, |s| s.parse().expect("runs"));
    let only: Option<String> = std::env::var("TUNE_ONLY").ok();
    let problems: Vec<usize> = std::env::var("TUNE_PROBLEMS")
        .ok()
        .map(|s| s.split(',').map(|p| p.parse().expect("problem")).collect())
        .unwrap_or_else(|| (1..=10).collect());
    let (evaluations, peer) = if cec {
        (300_000, PEER_CEC)
    } else {
        (5_100, PEER_PAPER)
    };
    println!("seeds {first}..{} budget {evaluations}", first + runs - 1);
    let chosen = variants().into_iter().filter(|(label, _)| {
        only.as_deref()
            .is_none_or(|o| o.split(',').any(|x| x == *label))
    });
    for (label, make) in chosen.chain(spec_variants()) {
        let mut line = format!("{label:18}");
        let (mut at_peer, mut below_dra) = (0, 0);
        let start = std::time::Instant::now();
        for &p in &problems {
            let problem = benchmarks::lookup(&format!("UF{p}"), None).unwrap();
            let reference = problem.natural_reference_front();
            let m = reference[0].len();
            let n = match (cec, m) {
                (true, 2) => 600,
                (true, _) => 1000,
                _ => 100,
            };
            let mut igds: Vec<f64> = (first..first + runs)
                .map(|seed| {
                    let mut params = make(n);
                    params.frame.population_size = n;
                    params.frame.weights_dir = weights_dir.clone();
                    let a = js_moead("js-moead", params).unwrap();
                    let r = Executor::new(&problem, a)
                        .seed(seed)
                        .threads(Some(1))
                        .termination(Termination::MaxEvaluations(evaluations))
                        .run()
                        .unwrap();
                    assert_eq!(r.evaluations, evaluations);
                    let mut set: Vec<Vec<f64>> =
                        r.pareto_set.iter().map(|s| s.objectives.clone()).collect();
                    let cap = if m == 2 { 100 } else { 150 };
                    if cec && set.len() > cap {
                        let keep = truncate_by_crowding(&set, cap, Truncation::Iterative);
                        set = keep.into_iter().map(|i| set[i].clone()).collect();
                    }
                    pareto::indicators::igd(&set, &reference)
                })
                .collect();
            let mean = igds.iter().sum::<f64>() / igds.len() as f64;
            let med = median(&mut igds);
            if med <= peer[p - 1] {
                at_peer += 1;
            }
            if mean < DRA_MEAN[p - 1] {
                below_dra += 1;
            }
            line += &if cec {
                format!(" {med:.4}/{mean:.4}")
            } else {
                format!(" {med:.3}")
            };
        }
        line += &format!("  peer {at_peer}");
        if cec {
            line += &format!(" dra {below_dra}");
        }
        line += &format!("  {:.0}s", start.elapsed().as_secs_f64());
        println!("{line}");
    }
}
