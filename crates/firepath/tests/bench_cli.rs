//! End-to-end tests of `firepath bench` on the built binary (issue #4): the
//! jMetal-style file layout, resumption after a deleted run (only that run
//! is recomputed, the summary is unchanged), shards 1/2 + 2/2 + a merge
//! giving the unsharded summary, and bad arguments (one `error:` line, exit 2).

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Output;

mod common;
use common::command;

const PROBLEMS: &str = "ZDT1,UF8";
const ALGORITHMS: &str = "nsga2,random-search";
const RUNS: usize = 3;

/// A tiny campaign: 2 problems × 2 algorithms × 3 runs of 300 evaluations.
fn bench(out: &Path, extra: &[&str]) -> Output {
    command()
        .args(["bench", "--problems", PROBLEMS, "--algorithms", ALGORITHMS])
        .args(["--runs", &RUNS.to_string(), "--evaluations", "300"])
        .args(["--jobs", "2", "--seed", "7", "--out"])
        .arg(out)
        .args(extra)
        .output()
        .unwrap()
}

fn ok(out: &Output) -> String {
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "{stderr}");
    stderr
}

/// The summary's rows without the (non-reproducible) `seconds` indicator.
fn summary_without_seconds(dir: &Path) -> Vec<String> {
    fs::read_to_string(dir.join("summary.csv"))
        .unwrap()
        .lines()
        .filter(|l| !l.contains(",seconds,"))
        .map(String::from)
        .collect()
}

fn run_files(dir: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    for a in ALGORITHMS.split(',') {
        for p in PROBLEMS.split(',') {
            for r in 0..RUNS {
                files.push(
                    dir.join("data")
                        .join(a)
                        .join(p)
                        .join(format!("RUN{r}.json")),
                );
            }
        }
    }
    files
}

#[test]
fn writes_the_layout_and_resumes_recomputing_only_the_missing_run() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("campaign");
    let stderr = ok(&bench(&out, &[]));
    assert!(stderr.contains("12 of 12 runs to compute"), "{stderr}");

    for a in ALGORITHMS.split(',') {
        for p in PROBLEMS.split(',') {
            let cell = out.join("data").join(a).join(p);
            for r in 0..RUNS {
                let fun = fs::read_to_string(cell.join(format!("FUN{r}.csv"))).unwrap();
                let var = fs::read_to_string(cell.join(format!("VAR{r}.csv"))).unwrap();
                assert!(fun.lines().count() > 0, "{a} {p} {r}: empty front");
                assert_eq!(fun.lines().count(), var.lines().count());
                let m = if p == "UF8" { 3 } else { 2 };
                assert!(fun.lines().all(|l| l.split(',').count() == m));
                let rec: serde_json::Value = serde_json::from_str(
                    &fs::read_to_string(cell.join(format!("RUN{r}.json"))).unwrap(),
                )
                .unwrap();
                assert_eq!(rec["evaluations"], 300, "{a} {p} {r}");
                assert_eq!(rec["points"], fun.lines().count(), "{a} {p} {r}");
            }
        }
    }
    let summary = summary_without_seconds(&out);
    assert_eq!(summary[0], "algorithm,problem,run,seed,indicator,value");
    // 12 runs × IGD, IGD+, HV, spacing, evaluations (seconds filtered out)
    assert_eq!(summary.len(), 1 + 12 * 5);
    for indicator in ["IGD", "IGD+", "HV", "spacing", "evaluations"] {
        let n = summary
            .iter()
            .filter(|l| l.split(',').nth(4) == Some(indicator))
            .count();
        assert_eq!(n, 12, "{indicator}");
    }
    let tables = fs::read_to_string(out.join("tables.md")).unwrap();
    assert!(tables.contains("## IGD (lower is better)"), "{tables}");
    assert!(
        tables.contains("| problem | nsga2 | random-search |"),
        "{tables}"
    );
    assert!(tables.contains("| UF8 |"), "{tables}");

    // every RUN file's bytes (its `seconds` field makes a recomputed run
    // differ); delete one and rerun
    let files = run_files(&out);
    let before: Vec<String> = files
        .iter()
        .map(|f| fs::read_to_string(f).unwrap())
        .collect();
    let victim = 7;
    fs::remove_file(&files[victim]).unwrap();
    let stderr = ok(&bench(&out, &[]));
    assert!(stderr.contains("1 of 12 runs to compute"), "{stderr}");
    assert!(
        stderr.contains("computed 1 runs, 11 were already finished"),
        "{stderr}"
    );
    for (i, f) in files.iter().enumerate() {
        let now = fs::read_to_string(f).unwrap();
        if i == victim {
            let old: serde_json::Value = serde_json::from_str(&before[i]).unwrap();
            let new: serde_json::Value = serde_json::from_str(&now).unwrap();
            for field in ["seed", "igd", "igd_plus", "hv", "points"] {
                assert_eq!(old[field], new[field], "{field}");
            }
        } else {
            assert_eq!(before[i], now, "{} was recomputed", f.display());
        }
    }
    assert_eq!(summary_without_seconds(&out), summary);

    // a third invocation has nothing to do
    let stderr = ok(&bench(&out, &[]));
    assert!(stderr.contains("0 of 12 runs to compute"), "{stderr}");
    assert_eq!(summary_without_seconds(&out), summary);
}

#[test]
fn shards_then_a_merge_give_the_unsharded_summary() {
    let dir = tempfile::tempdir().unwrap();
    let whole = dir.path().join("whole");
    ok(&bench(&whole, &[]));
    let expected = summary_without_seconds(&whole);

    let parts = dir.path().join("parts");
    let stderr = ok(&bench(&parts, &["--shard", "1/2"]));
    assert!(stderr.contains("6 of 12 runs to compute"), "{stderr}");
    // a shard's summary covers only the runs present
    let first = summary_without_seconds(&parts);
    assert_eq!(first.len(), 1 + 6 * 5);
    assert!(first.iter().all(|l| expected.contains(l)));
    let stderr = ok(&bench(&parts, &["--shard", "2/2"]));
    assert!(stderr.contains("6 of 12 runs to compute"), "{stderr}");
    let stderr = ok(&bench(&parts, &[]));
    assert!(stderr.contains("0 of 12 runs to compute"), "{stderr}");
    assert_eq!(summary_without_seconds(&parts), expected);
    assert_eq!(
        fs::read_to_string(parts.join("campaign.json")).unwrap(),
        fs::read_to_string(whole.join("campaign.json")).unwrap()
    );
}

#[test]
fn shards_running_at_the_same_time_in_one_folder_merge_cleanly() {
    let dir = tempfile::tempdir().unwrap();
    let whole = dir.path().join("whole");
    ok(&bench(&whole, &[]));
    let parts = dir.path().join("parts");
    // as GNU parallel or a job array would start them: together, one folder
    let children: Vec<_> = ["1/3", "2/3", "3/3"]
        .iter()
        .map(|shard| {
            command()
                .args(["bench", "--problems", PROBLEMS, "--algorithms", ALGORITHMS])
                .args(["--runs", &RUNS.to_string(), "--evaluations", "300"])
                .args(["--jobs", "1", "--seed", "7", "--shard", shard, "--out"])
                .arg(&parts)
                .stdout(std::process::Stdio::piped())
                .stderr(std::process::Stdio::piped())
                .spawn()
                .unwrap()
        })
        .collect();
    for child in children {
        ok(&child.wait_with_output().unwrap());
    }
    let stderr = ok(&bench(&parts, &[]));
    assert!(stderr.contains("0 of 12 runs to compute"), "{stderr}");
    assert_eq!(
        summary_without_seconds(&parts),
        summary_without_seconds(&whole)
    );
}

/// One `error:` line naming `needle`, exit code 2.
fn assert_error(out: &Output, needle: &str) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 1, "expected one line, got: {stderr}");
    assert!(lines[0].starts_with("error: "), "{stderr}");
    assert!(lines[0].contains(needle), "{needle:?} not in {stderr}");
}

#[test]
fn bad_arguments_are_one_clear_error_line() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("c");
    assert_error(&bench(&out, &["--shard", "3/2"]), "--shard = 3/2");
    let bad_runs = command()
        .args(["bench", "--problems", "ZDT1", "--algorithms", "nsga2"])
        .args(["--runs", "0", "--evaluations", "300", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert_error(&bad_runs, "--runs = 0");
    let unknown_problem = command()
        .args(["bench", "--problems", "ZDT1,UF99", "--algorithms", "nsga2"])
        .args(["--runs", "1", "--evaluations", "300", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert_error(&unknown_problem, "UF99");
    let unknown_algorithm = command()
        .args([
            "bench",
            "--problems",
            "ZDT1",
            "--algorithms",
            "nsga2,simplex",
        ])
        .args(["--runs", "1", "--evaluations", "300", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert_error(&unknown_algorithm, "unknown algorithm \"simplex\"");
    let no_budget = command()
        .args([
            "bench",
            "--problems",
            "ZDT1",
            "--algorithms",
            "nsga2",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert_error(&no_budget, "--budget");
    let bad_budget = command()
        .args(["bench", "--problems", "ZDT1", "--algorithms", "nsga2"])
        .args(["--budget", "lots", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert_error(&bad_budget, "--budget lots");
    // nothing was written by the refused invocations
    assert!(!out.exists());

    // a folder below a regular file cannot be created, even by root
    let file = dir.path().join("plain-file");
    fs::write(&file, "not a folder").unwrap();
    let unwritable = file.join("campaign");
    assert_error(&bench(&unwritable, &[]), "plain-file");
}
