//! UF1–UF10 objective values against pygmo 2.20.0's `cec2009`
//! (`shared/oracles/uf/UF*.json`, 80 cases each, n = 30), within the
//! oracle's tolerance `|f − f_oracle| ≤ 1e-12 · max(1, |f_oracle|)`.
//! Also checks that our bounds equal the file's official box.

use benchmarks::{Uf, UfId};
use moo::{Evaluation, Problem};
use serde_json::Value;

fn numbers(value: &Value, what: &str) -> Vec<f64> {
    value
        .as_array()
        .unwrap_or_else(|| panic!("{what} is not an array"))
        .iter()
        .map(|v| {
            v.as_f64()
                .unwrap_or_else(|| panic!("{what}: {v} is not a number"))
        })
        .collect()
}

fn check(id: UfId) {
    let path = testkit::require_shared!(&format!("oracles/uf/{}.json", id.name()));
    let text = std::fs::read_to_string(&path).unwrap();
    let oracle: Value = serde_json::from_str(&text).unwrap();
    let n_var = oracle["n_var"].as_u64().unwrap() as usize;
    let problem = Uf::new(id, n_var).unwrap();
    assert_eq!(problem.n_obj() as u64, oracle["n_obj"].as_u64().unwrap());
    assert_eq!(
        problem.bounds().lower(),
        numbers(&oracle["lower_bounds"], "lower_bounds").as_slice()
    );
    assert_eq!(
        problem.bounds().upper(),
        numbers(&oracle["upper_bounds"], "upper_bounds").as_slice()
    );

    let cases = oracle["cases"].as_array().unwrap();
    assert_eq!(cases.len() as u64, oracle["n_cases"].as_u64().unwrap());
    assert_eq!(cases.len(), 80);
    let mut out = Evaluation::for_problem(&problem);
    let mut worst = 0.0_f64;
    for case in cases {
        let case_id = case["id"].as_str().unwrap();
        let x = numbers(&case["x"], case_id);
        let expected = numbers(&case["f"], case_id);
        moo::evaluate_checked(&problem, &x, &mut out).unwrap();
        assert_eq!(out.objectives.len(), expected.len(), "{case_id}");
        for (k, (&got, &want)) in out.objectives.iter().zip(&expected).enumerate() {
            let scaled = (got - want).abs() / want.abs().max(1.0);
            worst = worst.max(scaled);
            assert!(
                scaled <= 1e-12,
                "{case_id} ({}): f{} = {got:e}, oracle {want:e}, scaled diff {scaled:e}",
                case["kind"],
                k + 1
            );
        }
    }
    eprintln!("{}: 80 cases, worst scaled difference {worst:e}", id.name());
}

#[test]
fn uf1() {
    check(UfId::Uf1);
}
#[test]
fn uf2() {
    check(UfId::Uf2);
}
#[test]
fn uf3() {
    check(UfId::Uf3);
}
#[test]
fn uf4() {
    check(UfId::Uf4);
}
#[test]
fn uf5() {
    check(UfId::Uf5);
}
#[test]
fn uf6() {
    check(UfId::Uf6);
}
#[test]
fn uf7() {
    check(UfId::Uf7);
}
#[test]
fn uf8() {
    check(UfId::Uf8);
}
#[test]
fn uf9() {
    check(UfId::Uf9);
}
#[test]
fn uf10() {
    check(UfId::Uf10);
}
