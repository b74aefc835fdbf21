//! `firepath evaluate --scenario S --uav uavK` is honest about separation (issue #12 item 5):
//! with `--plan DIR` the earlier UAVs' chosen paths are read from a plan folder and the
//! `separation` constraint is evaluated; without it one `note:` line on stderr says it is not,
//! and stdout stays pure JSON / CSV.

mod common;

use std::path::{Path, PathBuf};

use common::{assert_error, firepath, ok, p, write_rows};
use serde_json::Value;

/// The bundled default with uav2 flying uav1's start and goal, so a decision vector that is
/// uav1's chosen one makes the two UAVs coincide.
fn twin_scenario(dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../uav/scenarios/default.toml"),
    )
    .unwrap();
    let twin = text
        .replace(
            "start = { x = 380.0, y = 855.0, agl_m = 150.0 }",
            "start = { x = 142.5, y = 760.0, agl_m = 150.0 }",
        )
        .replace(
            "goal = { x = 855.0, y = 427.5, agl_m = 150.0 }",
            "goal = { x = 760.0, y = 190.0, agl_m = 150.0 }",
        );
    assert_ne!(
        text, twin,
        "the default scenario's uav2 line moved: update this test"
    );
    let path = dir.join("twin.toml");
    std::fs::write(&path, twin).unwrap();
    path
}

fn plan(scenario: &str, out: &Path) {
    ok(firepath(&[
        "plan",
        scenario,
        "--population",
        "10",
        "--evaluations",
        "30",
        "--seed",
        "5",
        "--figures",
        "none",
        "--out",
        p(out),
    ]));
}

fn chosen(out: &Path, uav: &str) -> Value {
    serde_json::from_slice(&std::fs::read(out.join(uav).join("chosen.json")).unwrap()).unwrap()
}

fn decision_vector(c: &Value) -> Vec<f64> {
    c["decision_vector"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect()
}

fn separation_raw(report: &Value) -> Option<f64> {
    report["constraints"]
        .as_array()
        .unwrap()
        .iter()
        .find(|g| g["group"] == "separation")
        .map(|g| g["raw"].as_f64().unwrap())
}

#[test]
fn plan_folder_makes_a_later_uav_keep_its_separation() {
    let d = tempfile::tempdir().unwrap();
    let scenario = twin_scenario(d.path());
    let out = d.path().join("plan");
    plan(p(&scenario), &out);
    // uav1's own chosen path flown by uav2 (same start and goal): they coincide all the way.
    let x = decision_vector(&chosen(&out, "uav1"));
    let input = write_rows(d.path(), "x.csv", &[x]);
    let args = [
        "evaluate",
        "--scenario",
        p(&scenario),
        "--uav",
        "uav2",
        "--input",
        p(&input),
    ];

    let with = ok(firepath(&[&args[..], &["--plan", p(&out)]].concat()));
    // (The twin UAVs share start and goal, which the loader warns about.)
    assert!(
        !with.stderr.contains("note:"),
        "no note when separation is evaluated: {}",
        with.stderr
    );
    let report: Value = serde_json::from_str(&with.stdout).unwrap();
    let raw = separation_raw(&report[0]).expect("a separation group");
    assert!(
        raw > 29.0,
        "coinciding paths miss the 30 m separation by about 30 m: {raw}"
    );
    assert_eq!(report[0]["feasible"], false);

    let without = ok(firepath(&args));
    let report: Value = serde_json::from_str(&without.stdout).expect("stdout is pure JSON");
    assert!(separation_raw(&report[0]).unwrap_or(0.0) == 0.0);
    let notes: Vec<&str> = without
        .stderr
        .lines()
        .filter(|l| !l.starts_with("warning: "))
        .collect();
    assert_eq!(notes.len(), 1, "one note line: {}", without.stderr);
    assert!(
        notes[0].starts_with("note: separation against the earlier UAVs (uav1) is not evaluated"),
        "{}",
        without.stderr
    );
    assert!(without.stderr.contains("--plan DIR"));
}

#[test]
fn plan_folder_reproduces_the_plans_own_violation_and_csv_stays_pure() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("plan");
    plan("default", &out);
    let c2 = chosen(&out, "uav2");
    let input = write_rows(d.path(), "x.csv", &[decision_vector(&c2)]);
    let run = ok(firepath(&[
        "evaluate",
        "--scenario",
        "default",
        "--uav",
        "uav2",
        "--input",
        p(&input),
        "--plan",
        p(&out),
    ]));
    let report: Value = serde_json::from_str(&run.stdout).unwrap();
    assert_eq!(
        report[0]["violation"], c2["violation"],
        "the plan's own value"
    );
    assert_eq!(report[0]["objectives"][0], c2["objectives"]["F1_length_m"]);

    let csv = ok(firepath(&[
        "evaluate",
        "--scenario",
        "default",
        "--uav",
        "uav2",
        "--input",
        p(&input),
        "--format",
        "csv",
    ]));
    assert!(
        !csv.stdout.contains("note"),
        "the note never goes to stdout"
    );
    assert!(csv.stderr.starts_with("note: "), "{}", csv.stderr);
    // The first UAV has no earlier UAV: no note.
    let first = ok(firepath(&[
        "evaluate",
        "--scenario",
        "default",
        "--uav",
        "uav1",
        "--input",
        p(&write_rows(
            d.path(),
            "x1.csv",
            &[decision_vector(&chosen(&out, "uav1"))],
        )),
    ]));
    assert_eq!(first.stderr, "");
}

#[test]
fn a_wrong_plan_folder_is_one_clear_error() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("plan");
    plan("default", &out);
    let input = write_rows(d.path(), "x.csv", &[decision_vector(&chosen(&out, "uav2"))]);
    let base = |dir: &Path| {
        firepath(&[
            "evaluate",
            "--scenario",
            "default",
            "--uav",
            "uav2",
            "--input",
            p(&input),
            "--plan",
            p(dir),
        ])
    };
    // Not a plan folder at all.
    assert_error(
        &base(&d.path().join("nowhere")),
        &[
            "run.json",
            "cannot be read",
            "expected a folder written by `firepath plan`",
        ],
    );
    // A plan of another scenario.
    let twin = twin_scenario(d.path());
    let other = d.path().join("other");
    plan(p(&twin), &other);
    let mut run: Value =
        serde_json::from_slice(&std::fs::read(other.join("run.json")).unwrap()).unwrap();
    run["scenario"]["name"] = Value::from("elsewhere");
    std::fs::write(other.join("run.json"), serde_json::to_vec(&run).unwrap()).unwrap();
    assert_error(
        &base(&other),
        &[
            "run.json",
            "plans scenario \"elsewhere\"",
            "expected a plan of \"default\"",
        ],
    );
    // A truncated decision vector.
    let c1 = out.join("uav1/chosen.json");
    let mut v: Value = serde_json::from_slice(&std::fs::read(&c1).unwrap()).unwrap();
    v["decision_vector"].as_array_mut().unwrap().pop();
    std::fs::write(&c1, serde_json::to_vec(&v).unwrap()).unwrap();
    assert_error(
        &base(&out),
        &["uav1", "chosen.json", "decision_vector has", "expected"],
    );
}
