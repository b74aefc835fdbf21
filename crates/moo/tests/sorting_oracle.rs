//! Pareto ranks against the moocore `pareto_rank` oracle (cross-checked with
//! pygmo's fast non-dominated sort; `shared/oracles/README.md`): every case
//! of `indicators/hv_igd_m{2,3,4,5}.json` and the `nsga2_population` cases of
//! `indicators/uf_igd.json`, with every sorting method. Exact match.

use moo::sorting::{nondominated, rank_with, SortMethod};
use serde_json::Value;

const METHODS: [SortMethod; 5] = [
    SortMethod::Auto,
    SortMethod::DominanceMatrix,
    SortMethod::Sweep2d,
    SortMethod::EnsBs,
    SortMethod::Naive,
];

fn load(relative: &str) -> Option<Value> {
    let path = testkit::shared_file(relative)?;
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("reading {}: {e}", path.display()));
    Some(serde_json::from_str(&text).unwrap_or_else(|e| panic!("parsing {}: {e}", path.display())))
}

fn points(case: &Value, id: &str) -> Vec<Vec<f64>> {
    case["points"]
        .as_array()
        .unwrap_or_else(|| panic!("{id}: `points` is not an array"))
        .iter()
        .map(|p| {
            p.as_array()
                .unwrap_or_else(|| panic!("{id}: a point is not an array"))
                .iter()
                .map(|v| {
                    v.as_f64()
                        .unwrap_or_else(|| panic!("{id}: {v} is not a number"))
                })
                .collect()
        })
        .collect()
}

fn ranks(case: &Value, id: &str) -> Vec<usize> {
    case["pareto_rank"]
        .as_array()
        .unwrap_or_else(|| panic!("{id}: `pareto_rank` is not an array"))
        .iter()
        .map(|r| {
            r.as_u64()
                .unwrap_or_else(|| panic!("{id}: rank {r} is not an integer")) as usize
        })
        .collect()
}

/// Checks every case that has `pareto_rank`; returns how many were checked.
fn check_file(relative: &str) -> Option<usize> {
    let doc = load(relative)?;
    let cases = doc["cases"]
        .as_array()
        .unwrap_or_else(|| panic!("{relative}: no `cases` array"));
    let mut checked = 0;
    for case in cases {
        if case.get("pareto_rank").is_none() || case["points"].is_null() {
            continue;
        }
        let id = case["id"].as_str().unwrap_or("?").to_string();
        let pts = points(case, &id);
        let expected = ranks(case, &id);
        assert_eq!(
            pts.len(),
            expected.len(),
            "{relative} {id}: ranks per point"
        );
        for method in METHODS {
            assert_eq!(
                rank_with(method, &pts, None),
                expected,
                "{relative} {id} {method:?}"
            );
        }
        if let Some(n) = case.get("n_nondominated").and_then(Value::as_u64) {
            assert_eq!(nondominated(&pts, None).len() as u64, n, "{relative} {id}");
        }
        checked += 1;
    }
    Some(checked)
}

#[test]
fn ranks_match_moocore_on_synthetic_sets() {
    for m in 2..=5 {
        let file = format!("oracles/indicators/hv_igd_m{m}.json");
        let Some(n) = check_file(&file) else { return };
        assert_eq!(n, 25, "{file}: expected 25 cases with pareto_rank");
    }
}

#[test]
fn ranks_match_moocore_on_nsga2_populations() {
    let Some(n) = check_file("oracles/indicators/uf_igd.json") else {
        return;
    };
    assert!(n >= 6, "uf_igd.json: only {n} cases with pareto_rank");
}
