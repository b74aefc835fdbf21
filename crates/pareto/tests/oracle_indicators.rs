//! Indicator values against the peer-tool oracles of
//! `shared/oracles/indicators/` (moocore 0.3.2, numpy, scipy; see the oracle
//! README for definitions and tolerances):
//! HV relative 1e-9 (absolute 1e-12 when the oracle is 0); IGD, IGD+, GD,
//! GD_p2, GD+ and spacing relative 1e-12 (absolute 1e-14 when 0).

use pareto::indicators::{self, QualityIndicator};
use serde_json::Value;
use std::path::Path;

const HV_REL: f64 = 1e-9;
const HV_ABS_AT_ZERO: f64 = 1e-12;
const DIST_REL: f64 = 1e-12;
const DIST_ABS_AT_ZERO: f64 = 1e-14;

fn load(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn matrix(v: &Value, what: &str, id: &str) -> Vec<Vec<f64>> {
    v.as_array()
        .unwrap_or_else(|| panic!("{id}: {what} is not an array"))
        .iter()
        .map(|row| {
            row.as_array()
                .unwrap_or_else(|| panic!("{id}: a row of {what} is not an array"))
                .iter()
                .map(|x| {
                    x.as_f64()
                        .unwrap_or_else(|| panic!("{id}: {what} holds {x}"))
                })
                .collect()
        })
        .collect()
}

fn vector(v: &Value, what: &str, id: &str) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("{id}: {what} is not an array"))
        .iter()
        .map(|x| {
            x.as_f64()
                .unwrap_or_else(|| panic!("{id}: {what} holds {x}"))
        })
        .collect()
}

/// Every row of a reference-front CSV (no header, comma separated),
/// duplicates included.
fn read_front_csv(path: &Path) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(n, l)| {
            l.split(',')
                .map(|x| {
                    x.trim().parse::<f64>().unwrap_or_else(|e| {
                        panic!("{}:{}: {x:?} is not a number: {e}", path.display(), n + 1)
                    })
                })
                .collect()
        })
        .collect()
}

/// Records a mismatch (instead of stopping at the first) so one run shows
/// every failing case.
struct Checker {
    failures: Vec<String>,
    checked: usize,
    /// Largest relative difference seen per field (non-zero oracles only).
    worst: std::collections::BTreeMap<String, f64>,
}

impl Checker {
    fn new() -> Self {
        Self {
            failures: Vec::new(),
            checked: 0,
            worst: Default::default(),
        }
    }

    fn close(&mut self, id: &str, field: &str, got: f64, want: f64, rel: f64, abs_at_zero: f64) {
        self.checked += 1;
        if want != 0.0 {
            let w = self.worst.entry(field.to_string()).or_insert(0.0);
            *w = w.max(((got - want) / want).abs());
        }
        let ok = if want == 0.0 {
            got.abs() <= abs_at_zero
        } else {
            (got - want).abs() <= rel * want.abs()
        };
        if !ok {
            self.failures.push(format!(
                "{id} {field}: got {got:e}, oracle {want:e} (rel diff {:e})",
                ((got - want) / want).abs()
            ));
        }
    }

    fn expected(&mut self, case: &Value, id: &str, field: &str) -> f64 {
        case[field]
            .as_f64()
            .unwrap_or_else(|| panic!("{id}: field {field} missing or not a number"))
    }

    fn finish(self, what: &str) {
        assert!(
            self.failures.is_empty(),
            "{what}: {} of {} values outside tolerance:\n{}",
            self.failures.len(),
            self.checked,
            self.failures.join("\n")
        );
        eprintln!(
            "{what}: {} values within tolerance; largest relative differences {:?}",
            self.checked, self.worst
        );
    }
}

fn check_distance_indicators(
    c: &mut Checker,
    case: &Value,
    id: &str,
    a: &[Vec<f64>],
    z: &[Vec<f64>],
) {
    let pairs: [(&str, f64); 5] = [
        ("igd", indicators::igd(a, z)),
        ("igd_plus", indicators::igd_plus(a, z)),
        ("gd_p1", indicators::gd(a, z)),
        ("gd_p2_vv", indicators::gd_p2(a, z)),
        ("gd_plus", indicators::gd_plus(a, z)),
    ];
    for (field, got) in pairs {
        let want = c.expected(case, id, field);
        c.close(id, field, got, want, DIST_REL, DIST_ABS_AT_ZERO);
    }
}

fn synthetic_file(m: usize) {
    let rel = format!("oracles/indicators/hv_igd_m{m}.json");
    let path = testkit::require_shared!(&rel);
    let doc = load(&path);
    assert_eq!(doc["n_obj"].as_u64(), Some(m as u64), "{rel}: n_obj");
    let cases = doc["cases"].as_array().expect("cases array");
    assert_eq!(
        cases.len() as u64,
        doc["n_cases"].as_u64().unwrap(),
        "{rel}: n_cases"
    );
    let mut c = Checker::new();
    for case in cases {
        let id = case["id"].as_str().expect("case id");
        let a = matrix(&case["points"], "points", id);
        let z = matrix(&case["reference_set"], "reference_set", id);
        let r = vector(&case["hv_reference_point"], "hv_reference_point", id);
        assert_eq!(
            a.len() as u64,
            case["n_points"].as_u64().unwrap(),
            "{id}: n_points"
        );
        assert!(
            a.iter().chain(&z).all(|p| p.len() == m) && r.len() == m,
            "{id}: dimension"
        );

        let want_hv = c.expected(case, id, "hypervolume");
        c.close(
            id,
            "hypervolume",
            indicators::hypervolume(&a, &r),
            want_hv,
            HV_REL,
            HV_ABS_AT_ZERO,
        );
        check_distance_indicators(&mut c, case, id, &a, &z);

        for (field, got) in [
            ("spacing_schott", indicators::spacing(&a)),
            ("spacing_n", indicators::spacing_n(&a)),
        ] {
            match (case[field].as_f64(), got) {
                (Some(want), Some(got)) => {
                    c.close(id, field, got, want, DIST_REL, DIST_ABS_AT_ZERO)
                }
                (None, None) if case[field].is_null() => c.checked += 1,
                (want, got) => c
                    .failures
                    .push(format!("{id} {field}: got {got:?}, oracle {want:?}")),
            }
        }
    }
    c.finish(&rel);
}

#[test]
fn synthetic_sets_m2() {
    synthetic_file(2);
}

#[test]
fn synthetic_sets_m3() {
    synthetic_file(3);
}

#[test]
fn synthetic_sets_m4() {
    synthetic_file(4);
}

#[test]
fn synthetic_sets_m5() {
    synthetic_file(5);
}

/// The pure-WFG route (2-D base case, no 3-D sweep) must also meet the HV
/// tolerance on every synthetic case up to 4 objectives.
#[test]
fn synthetic_hypervolume_by_pure_wfg() {
    for m in 2..=4 {
        let rel = format!("oracles/indicators/hv_igd_m{m}.json");
        let path = testkit::require_shared!(&rel);
        let doc = load(&path);
        let mut c = Checker::new();
        for case in doc["cases"].as_array().expect("cases array") {
            let id = case["id"].as_str().expect("case id");
            let a = matrix(&case["points"], "points", id);
            let r = vector(&case["hv_reference_point"], "hv_reference_point", id);
            let got = indicators::hypervolume::hypervolume_wfg(&a, &r).expect("valid case");
            let want = c.expected(case, id, "hypervolume");
            c.close(
                id,
                "hypervolume (pure WFG)",
                got,
                want,
                HV_REL,
                HV_ABS_AT_ZERO,
            );
        }
        c.finish(&rel);
    }
}

#[test]
fn uf_reference_fronts() {
    let rel = "oracles/indicators/uf_igd.json";
    let path = testkit::require_shared!(rel);
    let doc = load(&path);
    let cases = doc["cases"].as_array().expect("cases array");
    assert_eq!(
        cases.len() as u64,
        doc["n_cases"].as_u64().unwrap(),
        "n_cases"
    );
    let mut c = Checker::new();
    let mut fronts: std::collections::HashMap<String, Vec<Vec<f64>>> = Default::default();
    for case in cases {
        let id = case["id"].as_str().expect("case id");
        let front_rel = case["reference_front"].as_str().expect("reference_front");
        let z = fronts
            .entry(front_rel.to_string())
            .or_insert_with(|| {
                let p = testkit::shared_file(front_rel)
                    .unwrap_or_else(|| panic!("{id}: {front_rel} is missing"));
                read_front_csv(&p)
            })
            .clone();
        assert_eq!(
            z.len() as u64,
            case["reference_front_rows"].as_u64().unwrap(),
            "{id}: rows of {front_rel}"
        );
        let a = if case["points"].is_null() {
            assert_eq!(case["kind"].as_str(), Some("self"), "{id}: null points");
            z.clone()
        } else {
            matrix(&case["points"], "points", id)
        };
        assert_eq!(
            a.len() as u64,
            case["n_points"].as_u64().unwrap(),
            "{id}: n_points"
        );
        let r = vector(&case["hv_reference_point"], "hv_reference_point", id);
        let want_hv = c.expected(case, id, "hypervolume");
        c.close(
            id,
            "hypervolume",
            indicators::hypervolume(&a, &r),
            want_hv,
            HV_REL,
            HV_ABS_AT_ZERO,
        );
        check_distance_indicators(&mut c, case, id, &a, &z);
    }
    c.finish(rel);
}

/// The trait objects give the same numbers as the free functions on an
/// oracle case, for owned rows and for borrowed rows alike.
#[test]
fn trait_objects_on_an_oracle_case() {
    let path = testkit::require_shared!("oracles/indicators/hv_igd_m3.json");
    let doc = load(&path);
    let case = &doc["cases"][3];
    let id = case["id"].as_str().unwrap();
    let a = matrix(&case["points"], "points", id);
    let z = matrix(&case["reference_set"], "reference_set", id);
    let r = vector(&case["hv_reference_point"], "hv_reference_point", id);
    let list: Vec<Box<dyn QualityIndicator>> = vec![
        Box::new(indicators::Igd::new(&z)),
        Box::new(indicators::IgdPlus::new(&z)),
        Box::new(indicators::Gd::new(&z)),
        Box::new(indicators::GdP2::new(&z)),
        Box::new(indicators::GdPlus::new(&z)),
        Box::new(indicators::Hypervolume::new(&r)),
    ];
    let fields = [
        "igd",
        "igd_plus",
        "gd_p1",
        "gd_p2_vv",
        "gd_plus",
        "hypervolume",
    ];
    let mut c = Checker::new();
    for (ind, field) in list.iter().zip(fields) {
        let want = c.expected(case, id, field);
        c.close(
            id,
            field,
            ind.compute(&a),
            want,
            DIST_REL.max(HV_REL),
            DIST_ABS_AT_ZERO,
        );
    }
    let borrowed = pareto::rows(&a);
    let hv: &dyn QualityIndicator<&[f64]> = &indicators::Hypervolume::new(&r);
    assert_eq!(hv.compute(&borrowed), indicators::hypervolume(&a, &r));
    c.finish(id);
}

/// `pareto_rank` (moocore, 0-based) against `moo::sorting::rank`, for every
/// case that carries it (all synthetic cases, the NSGA-II populations of the
/// UF file), plus `n_nondominated`.
#[test]
fn pareto_ranks_match_moo_sorting() {
    let mut checked = 0;
    let mut files: Vec<String> = (2..=5)
        .map(|m| format!("oracles/indicators/hv_igd_m{m}.json"))
        .collect();
    files.push("oracles/indicators/uf_igd.json".into());
    for rel in &files {
        let path = testkit::require_shared!(rel);
        let doc = load(&path);
        for case in doc["cases"].as_array().expect("cases array") {
            let Some(want) = case.get("pareto_rank").and_then(Value::as_array) else {
                continue;
            };
            let id = case["id"].as_str().expect("case id");
            let want: Vec<usize> = want
                .iter()
                .map(|r| r.as_u64().unwrap_or_else(|| panic!("{id}: rank {r}")) as usize)
                .collect();
            let a = matrix(&case["points"], "points", id);
            let got = moo::sorting::rank(&a, None);
            assert_eq!(got, want, "{id}: pareto_rank");
            let front0 = got.iter().filter(|&&r| r == 0).count() as u64;
            assert_eq!(
                Some(front0),
                case["n_nondominated"].as_u64(),
                "{id}: n_nondominated"
            );
            checked += 1;
        }
    }
    assert!(checked >= 100 + 6, "only {checked} cases with pareto_rank");
}
