//! End-to-end tests of `firepath evaluate` and `firepath metrics` on the
//! built binary: objective values against the pygmo UF oracle, indicators
//! against the moocore/numpy oracles (`shared/oracles/indicators/`), and
//! every error case's one-line message and exit code 2.

use std::path::Path;

use serde_json::Value;

mod common;
use common::{assert_error, firepath, p, write_rows};

fn parse_rows(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .map(|l| l.split(',').map(|c| c.parse::<f64>().unwrap()).collect())
        .collect()
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn matrix(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().unwrap().iter().map(numbers).collect()
}

fn read_json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn evaluate_reproduces_the_uf_oracle() {
    let dir = tempfile::tempdir().unwrap();
    for k in 1..=10 {
        let name = format!("UF{k}");
        let oracle = read_json(&testkit::require_shared!(&format!(
            "oracles/uf/{name}.json"
        )));
        let cases = oracle["cases"].as_array().unwrap();
        let xs: Vec<Vec<f64>> = cases.iter().map(|c| numbers(&c["x"])).collect();
        let input = write_rows(dir.path(), &format!("{name}-x.csv"), &xs);
        // Lower-case name: the registry is case-insensitive.
        let run = firepath(&[
            "evaluate",
            "--problem",
            &name.to_lowercase(),
            "--n-var",
            "30",
            "--input",
            p(&input),
        ]);
        assert_eq!(run.code, 0, "{name}: {}", run.stderr);
        let got = parse_rows(&run.stdout);
        assert_eq!(
            got.len(),
            cases.len(),
            "{name}: one output row per input row"
        );
        for (case, row) in cases.iter().zip(&got) {
            let want = numbers(&case["f"]);
            assert_eq!(row.len(), want.len());
            for (g, w) in row.iter().zip(&want) {
                assert!(
                    (g - w).abs() <= 1e-12 * w.abs().max(1.0),
                    "{}: {g} vs oracle {w}",
                    case["id"]
                );
            }
        }
    }
}

#[test]
fn evaluate_writes_the_output_file_with_round_trip_digits() {
    let oracle = read_json(&testkit::require_shared!("oracles/uf/UF8.json"));
    let dir = tempfile::tempdir().unwrap();
    let cases = oracle["cases"].as_array().unwrap();
    let xs: Vec<Vec<f64>> = cases.iter().take(5).map(|c| numbers(&c["x"])).collect();
    // Blank lines in the input are skipped.
    let input = dir.path().join("x.csv");
    let mut text = String::from("\n");
    for x in &xs {
        let cells: Vec<String> = x.iter().map(|v| format!("{v:?}")).collect();
        text += &(cells.join(", ") + "\n\n");
    }
    std::fs::write(&input, text).unwrap();
    let output = dir.path().join("F.csv");
    std::fs::write(&output, "stale\n").unwrap();
    let run = firepath(&[
        "evaluate",
        "--problem",
        "UF8",
        "--input",
        p(&input),
        "--output",
        p(&output),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(run.stdout.is_empty());
    let got = parse_rows(&std::fs::read_to_string(&output).unwrap());
    assert_eq!(got.len(), 5);
    for (case, row) in cases.iter().zip(&got) {
        let want = numbers(&case["f"]);
        for (g, w) in row.iter().zip(&want) {
            assert!((g - w).abs() <= 1e-12 * w.abs().max(1.0));
        }
    }
    // Only the input and the output remain: the temporary file was renamed.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
}

#[test]
fn metrics_match_the_uf_subsample_oracle() {
    let oracle = read_json(&testkit::require_shared!("oracles/indicators/uf_igd.json"));
    let dir = tempfile::tempdir().unwrap();
    let rel =
        |got: f64, want: f64, tol: f64, abs: f64| (got - want).abs() <= (tol * want.abs()).max(abs);
    let mut checked = 0;
    for case in oracle["cases"].as_array().unwrap() {
        if case["kind"] != "subsample" {
            continue;
        }
        let id = case["id"].as_str().unwrap();
        let problem = case["problem"].as_str().unwrap();
        let front = write_rows(dir.path(), &format!("{id}.csv"), &matrix(&case["points"]));
        let reference = testkit::require_shared!(case["reference_front"].as_str().unwrap());
        let r: Vec<String> = numbers(&case["hv_reference_point"])
            .iter()
            .map(|v| format!("{v:?}"))
            .collect();
        let r = r.join(",");

        // Against the shipped file: the oracle's tolerances (relative 1e-12,
        // absolute 1e-14 when 0; HV relative 1e-9).
        let run = firepath(&[
            "metrics",
            "--front",
            p(&front),
            "--reference",
            p(&reference),
            "--hv-reference",
            &r,
        ]);
        assert_eq!(run.code, 0, "{id}: {}", run.stderr);
        let got: Value = serde_json::from_str(run.stdout.trim()).unwrap();
        for (key, field) in [
            ("igd", "igd"),
            ("igd_plus", "igd_plus"),
            ("gd", "gd_p1"),
            ("gd_p2", "gd_p2_vv"),
        ] {
            let (g, w) = (got[key].as_f64().unwrap(), case[field].as_f64().unwrap());
            assert!(rel(g, w, 1e-12, 1e-14), "{id} {key}: {g} vs {w}");
        }
        let (g, w) = (
            got["hypervolume"].as_f64().unwrap(),
            case["hypervolume"].as_f64().unwrap(),
        );
        assert!(rel(g, w, 1e-9, 1e-12), "{id} hypervolume: {g} vs {w}");
        assert!(got["spacing"].as_f64().unwrap() >= 0.0);

        // Against the generated analytic front: it differs from the file by
        // up to 5e-11 per coordinate (the file's 10-digit rounding), so the
        // distances agree to about that, not to 1e-12.
        let run = firepath(&["metrics", "--front", p(&front), "--problem", problem]);
        assert_eq!(run.code, 0, "{id}: {}", run.stderr);
        let analytic: Value = serde_json::from_str(run.stdout.trim()).unwrap();
        for (key, field) in [("igd", "igd"), ("igd_plus", "igd_plus"), ("gd", "gd_p1")] {
            let (g, w) = (
                analytic[key].as_f64().unwrap(),
                case[field].as_f64().unwrap(),
            );
            assert!((g - w).abs() <= 1e-9, "{id} {key} (--problem): {g} vs {w}");
        }
        assert!(
            analytic.get("hypervolume").is_none(),
            "HV only with --hv-reference"
        );
        assert_eq!(analytic["spacing"], got["spacing"]);
        checked += 1;
    }
    assert!(checked >= 4, "only {checked} subsample cases found");
}

#[test]
fn metrics_match_the_synthetic_two_objective_oracle() {
    let oracle = read_json(&testkit::require_shared!(
        "oracles/indicators/hv_igd_m2.json"
    ));
    let dir = tempfile::tempdir().unwrap();
    for case in oracle["cases"].as_array().unwrap() {
        let id = case["id"].as_str().unwrap();
        let front = write_rows(dir.path(), &format!("{id}-a.csv"), &matrix(&case["points"]));
        let reference = write_rows(
            dir.path(),
            &format!("{id}-z.csv"),
            &matrix(&case["reference_set"]),
        );
        let r: Vec<String> = numbers(&case["hv_reference_point"])
            .iter()
            .map(|v| format!("{v:?}"))
            .collect();
        let run = firepath(&[
            "metrics",
            "--front",
            p(&front),
            "--reference",
            p(&reference),
            "--hv-reference",
            &r.join(","),
        ]);
        assert_eq!(run.code, 0, "{id}: {}", run.stderr);
        let got: Value = serde_json::from_str(run.stdout.trim()).unwrap();
        for (key, field, tol) in [
            ("igd", "igd", 1e-12),
            ("igd_plus", "igd_plus", 1e-12),
            ("gd", "gd_p1", 1e-12),
            ("gd_p2", "gd_p2_vv", 1e-12),
            ("hypervolume", "hypervolume", 1e-9),
        ] {
            let (g, w) = (got[key].as_f64().unwrap(), case[field].as_f64().unwrap());
            assert!(
                (g - w).abs() <= (tol * w.abs()).max(1e-14),
                "{id} {key}: {g} vs {w}"
            );
        }
        match case["spacing_schott"].as_f64() {
            None => assert!(got["spacing"].is_null(), "{id}: spacing of < 2 points"),
            Some(w) => {
                let g = got["spacing"].as_f64().unwrap();
                assert!(
                    (g - w).abs() <= (1e-12 * w).max(1e-14),
                    "{id} spacing: {g} vs {w}"
                );
            }
        }
    }
}

#[test]
fn evaluate_errors_are_one_clear_line_with_exit_code_2() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let good_row = |n: usize| vec![0.5; n];
    let ok = write_rows(d, "ok.csv", &[good_row(30)]);

    // Wrong dimension: line 2 has 29 values.
    let short = write_rows(d, "short.csv", &[good_row(30), good_row(29)]);
    let run = firepath(&["evaluate", "--problem", "UF1", "--input", p(&short)]);
    assert_error(
        &run,
        &["short.csv", "line 2 has 29 values", "expected 30", "UF1"],
    );

    // --n-var changes the expected width.
    let run = firepath(&[
        "evaluate",
        "--problem",
        "UF1",
        "--n-var",
        "10",
        "--input",
        p(&ok),
    ]);
    assert_error(&run, &["ok.csv", "line 1 has 30 values", "expected 10"]);

    // Empty and blank files.
    let empty = d.join("empty.csv");
    std::fs::write(&empty, "").unwrap();
    let run = firepath(&["evaluate", "--problem", "UF1", "--input", p(&empty)]);
    assert_error(&run, &["empty.csv", "no data rows"]);
    std::fs::write(&empty, "\n  \n").unwrap();
    let run = firepath(&["evaluate", "--problem", "UF1", "--input", p(&empty)]);
    assert_error(&run, &["empty.csv", "no data rows"]);

    // Non-numeric and NaN cells name line, column and the cell.
    let mut row: Vec<String> = vec!["0.5".into(); 30];
    row[6] = "abc".into();
    let bad = d.join("bad.csv");
    std::fs::write(
        &bad,
        format!("{}\n\n{}\n", vec!["0.5"; 30].join(","), row.join(",")),
    )
    .unwrap();
    let run = firepath(&["evaluate", "--problem", "UF1", "--input", p(&bad)]);
    assert_error(
        &run,
        &["bad.csv", "line 3, column 7", "`abc` is not a number"],
    );
    row[6] = "NaN".into();
    std::fs::write(&bad, row.join(",") + "\n").unwrap();
    let run = firepath(&["evaluate", "--problem", "UF1", "--input", p(&bad)]);
    assert_error(
        &run,
        &["bad.csv", "line 1, column 7", "`NaN` is not finite"],
    );

    // Outside the box: rejected with the bound.
    let mut outside = good_row(30);
    outside[0] = -0.25;
    let out = write_rows(d, "outside.csv", &[good_row(30), outside]);
    let run = firepath(&["evaluate", "--problem", "UF1", "--input", p(&out)]);
    assert_error(
        &run,
        &[
            "outside.csv",
            "line 2, column 1",
            "-0.25 is outside the bounds [0, 1]",
            "x1 of UF1",
        ],
    );

    // Unknown problem, bad n_var, no problem, missing file.
    let run = firepath(&["evaluate", "--problem", "UF11", "--input", p(&ok)]);
    assert_error(
        &run,
        &["unknown benchmark problem `UF11`", "UF10", "ZDT1", "DTLZ4"],
    );
    let run = firepath(&[
        "evaluate",
        "--problem",
        "UF8",
        "--n-var",
        "4",
        "--input",
        p(&ok),
    ]);
    assert_error(&run, &["UF8", "n_var = 4", "expected n_var >= 5"]);
    let run = firepath(&["evaluate", "--input", p(&ok)]);
    assert_error(&run, &["no problem given", "--problem"]);
    let missing = d.join("missing.csv");
    let run = firepath(&["evaluate", "--problem", "UF1", "--input", p(&missing)]);
    assert_error(&run, &["cannot read", "missing.csv"]);

    // A failed run leaves no output file behind.
    let output = d.join("never.csv");
    let run = firepath(&[
        "evaluate",
        "--problem",
        "UF1",
        "--input",
        p(&short),
        "--output",
        p(&output),
    ]);
    assert_eq!(run.code, 2);
    assert!(!output.exists());
}

#[test]
fn metrics_errors_are_one_clear_line_with_exit_code_2() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let front = write_rows(d, "F.csv", &[vec![0.1, 0.9], vec![0.5, 0.5]]);
    let z3 = write_rows(d, "Z3.csv", &[vec![0.0, 0.0, 1.0], vec![1.0, 0.0, 0.0]]);

    let run = firepath(&["metrics", "--front", p(&front), "--reference", p(&z3)]);
    assert_error(
        &run,
        &["F.csv", "line 1 has 2 values", "expected 3", "Z3.csv"],
    );
    let run = firepath(&["metrics", "--front", p(&front), "--problem", "UF8"]);
    assert_error(&run, &["F.csv", "line 1 has 2 values", "expected 3", "UF8"]);
    let run = firepath(&["metrics", "--front", p(&front), "--problem", "nope"]);
    assert_error(&run, &["unknown benchmark problem `nope`"]);
    let run = firepath(&[
        "metrics",
        "--front",
        p(&front),
        "--problem",
        "UF1",
        "--hv-reference",
        "1.1",
    ]);
    assert_error(&run, &["--hv-reference has 1 value;", "expected 2"]);
    // Coordinates whose squared distances overflow are an error, not `null`.
    let huge = d.join("huge.csv");
    std::fs::write(&huge, "1e200,0.9\n0.5,0.5\n").unwrap();
    let run = firepath(&["metrics", "--front", p(&huge), "--problem", "ZDT1"]);
    assert_error(&run, &["gd of ", "huge.csv", "overflows to inf"]);
    // A reference so far away that the volume overflows is an error, not `null`.
    let run = firepath(&[
        "metrics",
        "--front",
        p(&front),
        "--problem",
        "UF1",
        "--hv-reference=1e308,1e308",
    ]);
    assert_error(
        &run,
        &["--hv-reference 1e308,1e308", "overflows to inf", "F.csv"],
    );

    let ragged = d.join("ragged.csv");
    std::fs::write(&ragged, "0,1\n1,0,5\n").unwrap();
    let run = firepath(&["metrics", "--front", p(&front), "--reference", p(&ragged)]);
    assert_error(
        &run,
        &["ragged.csv", "line 2 has 3 values", "expected 2", "line 1"],
    );
    let text = d.join("text.csv");
    std::fs::write(&text, "f1,f2\n0,1\n").unwrap();
    let run = firepath(&["metrics", "--front", p(&text), "--problem", "UF1"]);
    assert_error(
        &run,
        &["text.csv", "line 1, column 1", "`f1` is not a number"],
    );
    let empty = d.join("empty.csv");
    std::fs::write(&empty, "").unwrap();
    let run = firepath(&["metrics", "--front", p(&empty), "--problem", "UF1"]);
    assert_error(&run, &["empty.csv", "no data rows"]);

    // Neither or both reference sources: clap's usage error, exit code 2.
    let run = firepath(&["metrics", "--front", p(&front)]);
    assert_eq!(run.code, 2);
    assert!(run.stderr.contains("--reference") && !run.stderr.contains("panicked"));
    let run = firepath(&[
        "metrics",
        "--front",
        p(&front),
        "--reference",
        p(&z3),
        "--problem",
        "UF1",
    ]);
    assert_eq!(run.code, 2);
    assert!(run.stderr.contains("cannot be used with"));
}

#[test]
fn metrics_of_a_benchmark_front_against_itself_are_zero() {
    // ZDT3's generated front as the measured set, the same problem as Z.
    let dir = tempfile::tempdir().unwrap();
    let front = benchmarks::lookup("ZDT3", None)
        .unwrap()
        .natural_reference_front();
    let path = write_rows(dir.path(), "zdt3.csv", &front);
    let run = firepath(&["metrics", "--front", p(&path), "--problem", "zdt3"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let got: Value = serde_json::from_str(run.stdout.trim()).unwrap();
    for key in ["igd", "igd_plus", "gd", "gd_p2"] {
        assert_eq!(got[key].as_f64().unwrap(), 0.0, "{key}");
    }
}
