//! Helpers shared by the `firepath` end-to-end tests: run the built binary (with
//! `FIREPATH_DEM` removed, so the developer's environment cannot change a result) and capture
//! what it printed; write CSV inputs.

#![allow(dead_code)] // each test binary uses its own subset

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// What one invocation of the binary did.
pub struct Run {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

impl From<Output> for Run {
    fn from(out: Output) -> Self {
        Run {
            code: out.status.code().expect("exited, not killed by a signal"),
            stdout: String::from_utf8(out.stdout).unwrap(),
            stderr: String::from_utf8(out.stderr).unwrap(),
        }
    }
}

/// The binary as a `Command`, without `FIREPATH_DEM`.
pub fn command() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_firepath"));
    c.env_remove("FIREPATH_DEM");
    c
}

/// Runs `firepath ARGS` in the test's working folder.
pub fn firepath(args: &[&str]) -> Run {
    command()
        .args(args)
        .output()
        .expect("the firepath binary runs")
        .into()
}

/// Runs `firepath ARGS` in `cwd`.
pub fn firepath_in(cwd: &Path, args: &[&str]) -> Run {
    firepath_with_env(cwd, args, &[])
}

/// Runs `firepath ARGS` in `cwd` with extra environment variables.
pub fn firepath_with_env(cwd: &Path, args: &[&str], env: &[(&str, &str)]) -> Run {
    let mut c = command();
    c.args(args).current_dir(cwd);
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().expect("the firepath binary runs").into()
}

/// Asserts a successful exit, showing both streams otherwise.
pub fn ok(run: Run) -> Run {
    assert_eq!(
        run.code, 0,
        "stderr: {}\nstdout: {}",
        run.stderr, run.stdout
    );
    run
}

/// Asserts one clean error: exit code 2, nothing on stdout, no panic, and a single
/// `error: …` line holding every fragment.
pub fn assert_error(run: &Run, fragments: &[&str]) {
    assert_eq!(run.code, 2, "stderr: {}", run.stderr);
    assert!(run.stdout.is_empty(), "stdout: {}", run.stdout);
    assert!(!run.stderr.contains("panicked"), "{}", run.stderr);
    let lines: Vec<&str> = run.stderr.lines().collect();
    assert_eq!(lines.len(), 1, "one error line expected: {}", run.stderr);
    assert!(lines[0].starts_with("error: "), "{}", lines[0]);
    for f in fragments {
        assert!(lines[0].contains(f), "`{f}` missing from: {}", lines[0]);
    }
}

/// A path as `&str` for an argument list.
pub fn p(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// Writes `rows` to `dir/name` as a numeric CSV (shortest round-trip values).
pub fn write_rows(dir: &Path, name: &str, rows: &[Vec<f64>]) -> PathBuf {
    let path = dir.join(name);
    let text: String = rows
        .iter()
        .map(|r| {
            let cells: Vec<String> = r.iter().map(|v| format!("{v:?}")).collect();
            cells.join(",") + "\n"
        })
        .collect();
    std::fs::write(&path, text).unwrap();
    path
}
