//! Design sweep for `js-moead`'s frame at the paper budget (N = 100, 5,100
//! evaluations): median IGD over 5 seeds on UF1–UF10 for a few (T, nr, DRA,
//! pool) settings; the numbers that chose `js-moead`'s design (docs/results.md). `cargo run --release -p moo --example js_moead_tune`.

use moo::algorithms::js_moead::{js_moead, JsMoeadParams, Operator};
use moo::algorithms::moead::MoeadParams;
use moo::{Executor, Termination};

/// (label, T, nr, DRA, pool).
type Variant = (
    &'static str,
    Option<usize>,
    Option<usize>,
    bool,
    Vec<Operator>,
);

fn main() {
    let all = Operator::ALL.to_vec();
    let no_sbx = Operator::NO_SBX.to_vec();
    // (label, T, nr, DRA, pool); the last row is `js-moead`.
    let variants: Vec<Variant> = vec![
        ("T10 nr1 dra", Some(10), Some(1), true, no_sbx.clone()),
        ("T20 nr2 nodra", Some(20), Some(2), false, no_sbx.clone()),
        ("T20 nr10 nodra", Some(20), Some(10), false, no_sbx.clone()),
        ("T20 nr10 +sbx", Some(20), Some(10), false, all.clone()),
        ("T20 nr20 +sbx", Some(20), Some(20), false, all.clone()),
        ("T30 nr30 +sbx", Some(30), Some(30), false, all.clone()),
        ("T20 nr20 +sbx dra", Some(20), Some(20), true, all.clone()),
    ];
    for (label, t, nr, dra, operators) in variants {
        let mut line = format!("{label:18}");
        for p in 1..=10 {
            let name = format!("UF{p}");
            let problem = benchmarks::lookup(&name, None).unwrap();
            let reference = problem.natural_reference_front();
            let mut igds: Vec<f64> = (1..=5)
                .map(|seed| {
                    let frame = MoeadParams {
                        population_size: 100,
                        neighbourhood_size: t,
                        max_replacements: nr,
                        dra,
                        ..MoeadParams::dra()
                    };
                    let a = js_moead(
                        "js-moead",
                        JsMoeadParams {
                            frame,
                            operators: operators.clone(),
                            ..JsMoeadParams::default()
                        },
                    )
                    .unwrap();
                    let r = Executor::new(&problem, a)
                        .seed(seed)
                        .threads(Some(1))
                        .termination(Termination::MaxEvaluations(5_100))
                        .run()
                        .unwrap();
                    pareto::indicators::igd(&r.pareto_set, &reference)
                })
                .collect();
            igds.sort_by(f64::total_cmp);
            line += &format!(" {:.3}", igds[2]);
        }
        println!("{line}");
    }
}
