//! Hostile inputs to every `firepath` subcommand (issue #6, hardening): each one must end the
//! program with exactly one `error: …` line on stderr naming the file and what was wrong, exit
//! code 2, no panic, nothing on stdout and no output file or folder left behind.
//!
//! The cases live in `tests/data/bad/`: an input file `NAME.<ext>` and a sidecar `NAME.expect`
//! whose first line is the command's arguments (`{file}` = the input's path, `{out}` = an
//! output path that must not exist afterwards) and whose other lines are substrings the error
//! line must contain. Inputs that cannot be stored as text (invalid UTF-8) are written by the
//! test itself, with their expectations inline.

use std::path::{Path, PathBuf};

mod common;

fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/bad")
}

/// One hostile input: the file, the argument template and the required substrings.
struct Case {
    name: String,
    input: PathBuf,
    args: String,
    fragments: Vec<String>,
}

/// The cases of `tests/data/bad/`, sorted by name.
fn stored_cases() -> Vec<Case> {
    let dir = data_dir();
    let mut names: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    names.sort();
    let mut cases = Vec::new();
    for expect in names
        .iter()
        .filter(|p| p.extension().is_some_and(|e| e == "expect"))
    {
        let stem = expect.file_stem().unwrap().to_str().unwrap().to_string();
        let inputs: Vec<&PathBuf> = names
            .iter()
            .filter(|p| {
                p.file_stem().is_some_and(|s| s == stem.as_str())
                    && p.extension().is_some_and(|e| e != "expect")
            })
            .collect();
        assert_eq!(
            inputs.len(),
            1,
            "{stem}.expect needs exactly one input file next to it, found {inputs:?}"
        );
        let text = std::fs::read_to_string(expect).unwrap();
        let mut lines = text.lines();
        let args = lines.next().expect("an argument line").to_string();
        let fragments = lines
            .filter(|l| !l.is_empty())
            .map(str::to_string)
            .collect();
        cases.push(Case {
            name: stem,
            input: inputs[0].clone(),
            args,
            fragments,
        });
    }
    // Every input has its expectation (no case silently skipped).
    for p in names
        .iter()
        .filter(|p| p.extension().is_some_and(|e| e != "expect"))
    {
        let stem = p.file_stem().unwrap().to_str().unwrap();
        assert!(
            cases.iter().any(|c| c.name == stem),
            "{} has no {stem}.expect",
            p.display()
        );
    }
    cases
}

/// Runs one case in a fresh working folder and returns the failures (empty: passed).
fn check(case: &Case) -> Vec<String> {
    let cwd = tempfile::tempdir().unwrap();
    let out = cwd.path().join("out");
    let input = case.input.to_str().unwrap();
    let args: Vec<String> = case
        .args
        .split_whitespace()
        .map(|a| {
            a.replace("{file}", input)
                .replace("{out}", out.to_str().unwrap())
        })
        .collect();
    let run = common::command()
        .args(&args)
        .current_dir(cwd.path())
        .env("RUST_BACKTRACE", "1")
        .output()
        .expect("the firepath binary runs");
    let stderr = String::from_utf8_lossy(&run.stderr);
    let mut failures = Vec::new();
    let mut fail = |what: String| failures.push(format!("{}: {what}", case.name));
    if run.status.code() != Some(2) {
        fail(format!("exit status {:?}, expected 2", run.status));
    }
    if !run.stdout.is_empty() {
        fail(format!(
            "stdout not empty: {}",
            String::from_utf8_lossy(&run.stdout)
        ));
    }
    if stderr.contains("panicked") || stderr.contains("RUST_BACKTRACE") {
        fail(format!("panicked: {stderr}"));
    }
    let lines: Vec<&str> = stderr.lines().collect();
    if lines.len() != 1 || !lines[0].starts_with("error: ") {
        fail(format!("expected one `error: ` line, got: {stderr}"));
    }
    let file_name = case.input.file_name().unwrap().to_str().unwrap();
    if !stderr.contains(file_name) {
        fail(format!(
            "error does not name the file {file_name}: {stderr}"
        ));
    }
    for f in &case.fragments {
        if !stderr.contains(f.as_str()) {
            fail(format!("`{f}` missing from: {stderr}"));
        }
    }
    if out.exists() {
        fail(format!("left {} behind", out.display()));
    }
    let left: Vec<_> = std::fs::read_dir(cwd.path()).unwrap().collect();
    if !left.is_empty() {
        fail(format!("left {left:?} in the working folder"));
    }
    failures
}

fn assert_all(cases: &[Case]) {
    let failures: Vec<String> = cases.iter().flat_map(check).collect();
    assert!(
        failures.is_empty(),
        "{} failure(s):\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn every_stored_bad_input_fails_with_one_clear_line() {
    let cases = stored_cases();
    // Guard against an emptied or misnamed folder making the test vacuous.
    assert!(cases.len() >= 40, "only {} cases found", cases.len());
    for kind in [
        "plan ",
        "evaluate --problem",
        "evaluate --scenario",
        "metrics ",
        "dem info",
    ] {
        assert!(
            cases.iter().any(|c| c.args.starts_with(kind)),
            "no case for `{kind}`"
        );
    }
    assert_all(&cases);
}

#[test]
fn invalid_utf8_inputs_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, bytes: &[u8]| {
        let p = dir.path().join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    };
    let cases = [
        (
            write("bad_utf8.toml", b"name = \"\xff\xfe\"\n"),
            "plan {file} --out {out} --figures none",
            "valid UTF-8",
        ),
        (
            write("bad_utf8_uf1.csv", b"0.5,\xff\n"),
            "evaluate --problem UF1 --input {file} --output {out}",
            "valid UTF-8",
        ),
        (
            // a valid first row (36 values: the rows stream, so line 1 is checked first),
            // then invalid UTF-8 on line 2
            write(
                "bad_utf8_scenario.csv",
                &[vec!["100"; 36].join(",").as_bytes(), b"\n\xc3\x28\n"].concat(),
            ),
            "evaluate --scenario default --input {file}",
            "valid UTF-8",
        ),
        (
            write("bad_utf8_front.csv", b"0.1,0.9\n\xe2\x82\n"),
            "metrics --front {file} --problem UF1",
            "valid UTF-8",
        ),
    ];
    let cases: Vec<Case> = cases
        .into_iter()
        .map(|(input, args, fragment)| Case {
            name: input.file_name().unwrap().to_str().unwrap().to_string(),
            input,
            args: args.to_string(),
            fragments: vec![fragment.to_string()],
        })
        .collect();
    assert_all(&cases);
}
