//! Helpers shared by the `firepath plan` end-to-end tests: run the built
//! binary in a folder and capture what it printed.

#![allow(dead_code)] // each test binary uses its own subset

use std::path::Path;
use std::process::Command;

/// What one invocation of the binary did.
pub struct Run {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

/// Runs `firepath ARGS` in `cwd`, with `FIREPATH_DEM` removed so the
/// developer's environment cannot change the result.
pub fn firepath_in(cwd: &Path, args: &[&str]) -> Run {
    let out = Command::new(env!("CARGO_BIN_EXE_firepath"))
        .args(args)
        .current_dir(cwd)
        .env_remove("FIREPATH_DEM")
        .output()
        .expect("the firepath binary runs");
    Run {
        code: out.status.code().expect("exited, not killed by a signal"),
        stdout: String::from_utf8(out.stdout).unwrap(),
        stderr: String::from_utf8(out.stderr).unwrap(),
    }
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
