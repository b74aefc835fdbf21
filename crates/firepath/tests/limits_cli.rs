//! Resource limits on the command line (issue #6): flags that ask for absurd sizes are refused
//! at once with one line naming the flag and the limit that bounds it (they used to hang or
//! allocate gigabytes), `--limit NAME=N` raises a limit anywhere on the command line, and the
//! README's table is what `firepath limits` prints.

mod common;

use std::path::Path;

use common::{assert_error, firepath_in, ok};

fn write(dir: &Path, name: &str, text: &str) -> String {
    std::fs::write(dir.join(name), text).unwrap();
    name.to_string()
}

#[test]
fn oversized_flags_are_refused_at_once_naming_flag_and_limit() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let x = write(d, "x.csv", "0.5,0.5,0.5\n");
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (
            vec![
                "evaluate",
                "--problem",
                "UF1",
                "--n-var",
                "1000000000",
                "--input",
                &x,
            ],
            vec![
                "n_var = 1000000000",
                "limit of 100000",
                "`--limit variables=N`",
            ],
        ),
        (
            vec!["evaluate", "--problem", "DTLZ2:1000000000", "--input", &x],
            vec![
                "n_obj = 1000000000",
                "limit of 100",
                "`--limit objectives=N`",
            ],
        ),
        (
            vec![
                "bench",
                "--problems",
                "ZDT1",
                "--algorithms",
                "nsga2",
                "--runs",
                "1000000000",
                "--evaluations",
                "100",
                "--out",
                "camp",
            ],
            vec![
                "--runs 1000000000",
                "limit `runs` = 10000",
                "`--limit runs=N`",
            ],
        ),
        (
            vec![
                "bench",
                "--problems",
                "DTLZ2:1000000000",
                "--algorithms",
                "nsga2",
                "--runs",
                "2",
                "--evaluations",
                "100",
                "--out",
                "camp",
            ],
            vec!["n_obj = 1000000000", "`--limit objectives=N`"],
        ),
        (
            vec![
                "bench",
                "--problems",
                "ZDT1",
                "--algorithms",
                "nsga2",
                "--runs",
                "2",
                "--evaluations",
                "100",
                "--jobs",
                "1000000",
                "--out",
                "camp",
            ],
            vec!["--jobs 1000000", "limit `threads` = 1024"],
        ),
        (
            vec![
                "bench",
                "--problems",
                "ZDT1",
                "--algorithms",
                "nsga2",
                "--runs",
                "2",
                "--evaluations",
                "5",
                "--out",
                "camp",
            ],
            vec!["--evaluations 5", "at least the population size 100"],
        ),
        (
            vec!["plan", "--population", "1000000000", "--out", "plan"],
            vec!["--population 1000000000", "limit `population` = 100000"],
        ),
        (
            vec!["plan", "--threads", "1000000", "--out", "plan"],
            vec!["--threads 1000000", "`--limit threads=N`"],
        ),
        (
            vec!["plan", "--iterations", "0", "--out", "plan"],
            vec!["--iterations 0: expected at least 1 iteration"],
        ),
        (
            vec![
                "plan",
                "--compare",
                "nsga2,mopso",
                "--runs",
                "1000000000",
                "--out",
                "plan",
            ],
            vec!["--runs 1000000000", "limit `runs` = 10000"],
        ),
        (
            vec!["limits", "--limit", "drones=5"],
            vec!["unknown limit `drones`", "known limits: raster_cells"],
        ),
        (
            vec!["--limit", "runs=-1", "limits"],
            vec!["`-1` is not a valid limit"],
        ),
    ];
    for (args, fragments) in cases {
        let run = firepath_in(d, &args);
        assert_error(&run, &fragments);
        assert!(
            !d.join("camp").exists() && !d.join("plan").exists(),
            "{args:?}"
        );
    }
}

#[test]
fn a_raised_limit_accepts_what_the_default_refuses_and_a_lowered_one_refuses() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // DTLZ2 with 150 objectives has 159 variables.
    let x = write(d, "x.csv", &format!("{}\n", vec!["0.5"; 159].join(",")));
    let args = ["evaluate", "--problem", "DTLZ2:150", "--input", &x];
    assert_error(&firepath_in(d, &args), &["n_obj = 150", "limit of 100"]);
    // Before or after the subcommand, and repeated: the last value wins.
    let mut raised = vec!["--limit", "objectives=120", "--limit", "objectives=2e2"];
    raised.extend(args);
    let out = ok(firepath_in(d, &raised));
    let row = out.stdout.lines().next().unwrap();
    assert_eq!(row.split(',').count(), 150, "{row}");
    // A lowered CSV limit refuses the input file, naming it.
    let mut lowered = raised.clone();
    lowered.extend(["--limit", "csv_bytes=100"]);
    assert_error(
        &firepath_in(d, &lowered),
        &[
            "x.csv: file is larger than the limit of 100 bytes",
            "`--limit csv_bytes=N`",
        ],
    );
    // A lowered scenario limit reaches the bundled scenario's loader (it has two UAVs).
    assert_error(
        &firepath_in(d, &["--limit", "uavs=1", "plan", "--out", "p"]),
        &[
            "bundled scenario \"default\"",
            "limit of 1",
            "`--limit uavs=N`",
        ],
    );
    assert!(!d.join("p").exists());
    // The synthetic terrain's work bound is a limit too (the default map needs 480,000).
    assert_error(
        &firepath_in(d, &["--limit", "synthetic_work=1000", "plan", "--out", "p"]),
        &[
            "synthetic terrain work",
            "200 x 200 x (5 + 5 + 1 + 1) = 480000",
            "`--limit synthetic_work=N`",
        ],
    );
    assert!(!d.join("p").exists());
}

#[test]
fn hypervolume_work_is_bounded_by_the_limit_hv_work() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // 200 points of a 6-objective front (each strictly dominates 2,…,2): work 200^4 = 1.6e9
    let rows: String = (0..200)
        .map(|i| {
            let t = i as f64 / 199.0;
            format!("{t},{},0.5,0.5,0.5,0.5\n", 1.0 - t)
        })
        .collect();
    let front = write(d, "f.csv", &rows);
    let base = [
        "metrics",
        "--front",
        &front,
        "--reference",
        &front,
        "--hv-reference",
        "2,2,2,2,2,2",
    ];
    let out = ok(firepath_in(d, &base));
    assert!(out.stdout.contains("\"hypervolume\""), "{}", out.stdout);
    let mut lowered = vec!["--limit", "hv_work=1e9"];
    lowered.extend(base);
    assert_error(
        &firepath_in(d, &lowered),
        &[
            "f.csv: the hypervolume of 200 points in 6 objectives",
            "1.6e9",
            "limit `hv_work` = 1000000000",
            "`--limit hv_work=N`",
        ],
    );
    // points that do not strictly dominate the reference point are not counted
    let mut raised_ref = lowered.clone();
    *raised_ref.last_mut().unwrap() = "2,2,2,2,2,0.5";
    let out = ok(firepath_in(d, &raised_ref));
    assert!(out.stdout.contains("\"hypervolume\":0"), "{}", out.stdout);
}

#[test]
fn dem_info_reads_under_the_raster_limits() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let mut grid = String::from("ncols 4\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 30\n");
    for _ in 0..3 {
        grid.push_str("10 20 30 40\n");
    }
    let dem = write(d, "g.asc", &grid);
    ok(firepath_in(d, &["dem", "info", &dem]));
    assert_error(
        &firepath_in(d, &["dem", "info", &dem, "--limit", "raster_cells=11"]),
        &["g.asc", "4 columns x 3 rows", "`--limit raster_cells=N`"],
    );
    assert_error(
        &firepath_in(d, &["--limit", "raster_side=3", "dem", "info", &dem]),
        &["g.asc", "at most 3 per side"],
    );
}

#[test]
fn the_readme_lists_the_limits_firepath_prints() {
    let dir = tempfile::tempdir().unwrap();
    let table = ok(firepath_in(dir.path(), &["limits"])).stdout;
    assert!(table.lines().count() > 10, "{table}");
    let readme =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../README.md"))
            .unwrap();
    assert!(
        readme.contains(&table),
        "README.md must contain the output of `firepath limits` verbatim:\n{table}"
    );
}
