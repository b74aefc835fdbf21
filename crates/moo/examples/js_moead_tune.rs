//! Design sweep for `js-moead`'s frame at the paper budget (N = 100, 5,100
//! evaluations): median IGD over 5 seeds on UF1–UF10 for a few (T, nr, DRA)
//! settings. `cargo run --release -p moo --example js_moead_tune`.

use moo::algorithms::js_moead::{js_moead, JsMoeadParams};
use moo::algorithms::moead::MoeadParams;
use moo::{Executor, Termination};

fn main() {
    let variants: Vec<(&str, Option<usize>, Option<usize>, bool)> = vec![
        ("T10 nr1 dra", None, None, true),
        ("T20 nr5 nodra", Some(20), Some(5), false),
        ("T20 nr10 nodra", Some(20), Some(10), false),
        ("T30 nr5 nodra", Some(30), Some(5), false),
        ("T20 nr5 dra", Some(20), Some(5), true),
        ("T10 nr5 nodra", Some(10), Some(5), false),
    ];
    for (label, t, nr, dra) in variants {
        let mut line = format!("{label:16}");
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
