//! Bad inputs to `firepath plan` (issue #7 item 1): one clear `error:` line naming the value
//! or limit, exit code 2, and no output folder (or file) left behind.

mod common;

use common::firepath_in;

/// Runs `args` in a fresh folder and checks the error contract; `out` (if any) must not exist
/// afterwards, and no `firepath-out` folder may appear.
fn assert_error(args: &[&str], fragments: &[&str]) {
    let tmp = tempfile::tempdir().unwrap();
    let run = firepath_in(tmp.path(), args);
    assert_eq!(run.code, 2, "{args:?}: stderr: {}", run.stderr);
    assert!(run.stdout.is_empty(), "{args:?}: stdout: {}", run.stdout);
    assert!(!run.stderr.contains("panicked"), "{}", run.stderr);
    let lines: Vec<&str> = run.stderr.lines().collect();
    assert_eq!(
        lines.len(),
        1,
        "{args:?}: one error line expected: {}",
        run.stderr
    );
    assert!(lines[0].starts_with("error: "), "{}", lines[0]);
    for f in fragments {
        assert!(lines[0].contains(f), "`{f}` missing from: {}", lines[0]);
    }
    let left: Vec<_> = std::fs::read_dir(tmp.path()).unwrap().collect();
    assert!(left.is_empty(), "{args:?} left {left:?} behind");
}

#[test]
fn zero_threads_is_refused() {
    assert_error(&["plan", "--threads", "0"], &["--threads 0", "at least 1"]);
}

#[test]
fn a_population_too_small_for_the_algorithm_is_refused() {
    assert_error(
        &["plan", "--population", "3", "--algorithm", "pvde-mojs"],
        &["--population 3", "pvde-mojs"],
    );
}

#[test]
fn an_unknown_scenario_names_the_bundled_ones() {
    assert_error(
        &["plan", "no-such-scenario"],
        &["no-such-scenario", "paper-run-1"],
    );
}

#[test]
fn a_missing_dem_is_reported() {
    // paper-run-1 needs ChrismasTerrain.tif: not in the empty folder, no FIREPATH_DEM.
    assert_error(&["plan", "paper-run-1"], &["ChrismasTerrain.tif"]);
    assert_error(
        &["plan", "--dem", "missing/terrain.tif"],
        &["--dem", "missing/terrain.tif"],
    );
}

#[test]
fn an_unwritable_output_folder_fails_before_planning() {
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("a-file");
    std::fs::write(&file, "x").unwrap();
    let out = file.join("out");
    let run = firepath_in(tmp.path(), &["plan", "--out", out.to_str().unwrap()]);
    assert_eq!(run.code, 2, "{}", run.stderr);
    assert_eq!(run.stderr.lines().count(), 1, "{}", run.stderr);
    assert!(
        run.stderr.starts_with("error: output folder"),
        "{}",
        run.stderr
    );
    assert!(run.stderr.contains("a-file/out"), "{}", run.stderr);
    // Nothing planned (no progress lines) and nothing written.
    assert!(run.stdout.is_empty());
    assert_eq!(std::fs::read(&file).unwrap(), b"x");
}

#[test]
fn a_non_empty_output_folder_is_left_untouched() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("keep.txt"), "mine").unwrap();
    let run = firepath_in(tmp.path(), &["plan", "--out", out.to_str().unwrap()]);
    assert_eq!(run.code, 2, "{}", run.stderr);
    assert!(run.stderr.contains("is not empty"), "{}", run.stderr);
    let left: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left, vec![std::ffi::OsString::from("keep.txt")]);
}

#[test]
fn an_evaluation_budget_below_one_population_is_refused() {
    assert_error(
        &[
            "plan",
            "--population",
            "20",
            "--evaluations",
            "10",
            "--out",
            "o",
        ],
        &["--evaluations 10", "20"],
    );
}

#[test]
fn unknown_flags_and_values_are_refused_by_the_parser() {
    for args in [
        &["plan", "--frobnicate"][..],
        &["plan", "--algorithm", "simplex"][..],
        &["plan", "--select", "best"][..],
        &["plan", "--refine", "maybe"][..],
        &["plan", "--threads", "-1"][..],
        &["plan", "--sed", "3"][..],
        &["plan", "--iterations", "5", "--evaluations", "9"][..],
        &["nonsense"][..],
        &[][..],
    ] {
        // One line, like every other error (clap prints a tip, a usage block and a pointer
        // to --help on separate lines).
        assert_error(args, &[]);
    }
    assert_error(
        &["plan", "--sed", "3"],
        &[
            "'--sed'",
            "tip: a similar argument exists: '--seed'",
            "usage: firepath plan",
        ],
    );
}

#[test]
fn misspelt_scenarios_get_a_did_you_mean() {
    assert_error(
        &["plan", "cristmas-island"],
        &[
            "unknown scenario `cristmas-island`",
            "(did you mean `christmas-island`?)",
        ],
    );
    assert_error(&["plan", "Default"], &["(did you mean `default`?)"]);
}

#[test]
fn a_bad_mission_end_is_refused_by_the_flag() {
    assert_error(
        &["plan", "--mission-end", "hover"],
        &["\"hover\"", "rtl, land, loiter, none"],
    );
}
